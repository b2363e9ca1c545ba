#pragma once
// Hydro-bushing: a main spring in parallel with a fluid branch. Documented lumped model:
// the bulge stiffness k_b acts between the outer displacement x and the fluid column y,
// which has inertia-track mass m and track damping c:
//   m y'' + c y' = k_b (x - y),        F_fluid = k_b (x - y)
// so K_fluid(w) = k_b (-m w^2 + i c w) / (k_b - m w^2 + i c w). With the main spring k_s:
//   K(0) = k_s (the track flows freely),   K(inf) = k_s + k_b (the column is locked).
// The loss angle peaks near the track resonance w_b = sqrt(k_b / m).
#include <complex>

namespace bushing::core {

// Designer inputs (design-file keys under "hydro").
struct HydroInputs {
    double kStaticNPerMm = 400.0;    // k_static: static (low-frequency) stiffness
    double peakFrequencyHz = 12.0;   // frequency of the loss-angle peak
    double peakLossAngleDeg = 35.0;  // peak loss angle
    double kHighNPerMm = 1100.0;     // k_high: high-frequency dynamic stiffness, > k_static
};

struct HydroParameters {
    double kBulgeNPerMm = 0.0;    // k_b = k_high - k_static (0: no fluid branch)
    double massNs2PerMm = 0.0;    // m [N s^2 / mm] (1 N s^2/mm = 1000 kg)
    double dampingNsPerMm = 0.0;  // c [N s / mm]
};

std::complex<double> hydroBranchStiffnessNPerMm(const HydroParameters& p, double omegaRadPerS);

// Smallest peak loss angle the model reaches for a stiffness ratio (a fully damped track:
// the standard linear solid, atan(r / (2 sqrt(1 + r))), r = k_high / k_static - 1).
double hydroMinPeakLossAngleDeg(double kStaticNPerMm, double kHighNPerMm);

struct HydroCalibration {
    HydroParameters parameters;
    double achievedPeakFrequencyHz = 0.0;
    double achievedPeakLossAngleDeg = 0.0;
};
// Solves the track damping ratio for the peak angle and the track mass for the peak
// frequency. The inputs must have passed validate() (k_high > k_static, a reachable peak
// angle, a peak frequency in its range).
HydroCalibration calibrateHydro(const HydroInputs& in);

// Peak of the loss angle of K(w) = k_s + K_fluid(w): frequency [Hz] and angle [deg].
void hydroLossPeak(double kStaticNPerMm, const HydroParameters& p, double& fHz, double& deg);

// Exact update of the fluid column over a step h with x linear in time:
//   z1 = Phi z0 + G0 x0 + G1 v,  z = (y, y').
struct HydroStep {
    double phi[4];  // row-major 2x2
    double g0[2];
    double g1[2];
};
HydroStep hydroStepMatrices(const HydroParameters& p, double hS);

}  // namespace bushing::core
