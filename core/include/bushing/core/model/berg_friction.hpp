#pragma once
// Berg's smooth Coulomb friction element (thesis §4.1.2, eqs 4.1-4.5).
#include <complex>

namespace bushing::core {

struct FrictionParameters {
    double ffmaxN = 0.0;  // Ffmax: asymptotic friction force, > 0 (0 disables the element)
    double x2Mm = 1.0;    // x2: displacement from a reversal at which Ff reaches
                          //     half of the way to Ffmax (from the virgin state), > 0
};

// State of the element: the reference point (xs, Ffs) taken at the last reversal of the
// direction of motion, and the direction since then. Virgin state: (0, 0).
struct BergState {
    double xsMm = 0.0;     // reference displacement
    double ffsN = 0.0;     // reference force
    int direction = 0;     // +1 moving up, -1 moving down, 0 not moved yet
    double lastXMm = 0.0;  // displacement at the last accepted sample
    double lastForceN = 0.0;
};

// Friction force for displacement x from reference (xs, Ffs), eqs 4.1-4.3 exactly.
double bergForceN(const FrictionParameters& p, double xsMm, double ffsN, double xMm);

// dFf/dx of eqs 4.2/4.3 at x for reference (xs, Ffs) [N/mm]; at x = xs the tangent of
// the ascending branch (Ffmax - Ffs) / (x2 (1 - alpha)).
double bergTangentNPerMm(const FrictionParameters& p, double xsMm, double ffsN, double xMm);

// Advances the state to displacement x and returns the friction force. A reversal
// (a change of the direction of motion) makes the previous sample the new reference
// point. Zero-length moves keep the direction. When `tangentNPerMm` is not null it
// receives dFf/dx at x from the new reference (bergTangentNPerMm), for a solver's partials.
double bergStep(const FrictionParameters& p, BergState& s, double xMm,
                double* tangentNPerMm = nullptr);

// Steady-state peak force of the loop at amplitude x0, eq 4.4.
double bergSteadyPeakForceN(const FrictionParameters& p, double amplitudeMm);
// Energy dissipated per steady cycle at amplitude x0, eq 4.5 [N*mm].
double bergSteadyEnergyNmm(const FrictionParameters& p, double amplitudeMm);

// State of the steady loop at x = 0 moving up (x = x0*sin(wt) at t = 0): reference at
// the last lower turning point (-x0, -Ff0).
BergState bergSteadyStateAscending(const FrictionParameters& p, double amplitudeMm);

// Complex first-harmonic stiffness F1/X1 of the steady loop at amplitude x0 [N/mm],
// in closed form (derivation in berg_friction.cpp; rate independent).
std::complex<double> bergFirstHarmonicNPerMm(const FrictionParameters& p, double amplitudeMm);

// Dimensionless shape of the steady loop: K_f = (Ffmax/x0) * h(s), s = x0/x2.
// arg h(s) rises monotonically from 0 (s -> 0) to 90 deg (s -> infinity).
std::complex<double> bergShape(double s);
// Ratio W/(Ff0*x0) of the steady loop, monotonic in s from 0 to 4 (from eqs 4.4, 4.5).
double bergEnergyRatio(double s);
// Ff0/Ffmax of the steady loop at s = x0/x2 (eq 4.4 divided by Ffmax).
double bergPeakRatio(double s);

}  // namespace bushing::core
