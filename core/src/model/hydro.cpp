#include "bushing/core/model/hydro.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {

// Loss angle [rad] of 1 + r G(W, z), G = (-W^2 + 2 i z W) / (1 - W^2 + 2 i z W).
double lossAt(double r, double zeta, double w) {
    const std::complex<double> num(-w * w, 2.0 * zeta * w), den(1.0 - w * w, 2.0 * zeta * w);
    const std::complex<double> k = 1.0 + r * num / den;
    return std::atan2(k.imag(), k.real());
}

// Peak over W of the loss angle: log grid then golden refinement.
void peakOf(double r, double zeta, double& wPeak, double& angle) {
    double best = -1e9, bw = 1.0;
    const int n = 600;
    for (int i = 0; i <= n; ++i) {
        const double w = std::pow(10.0, -3.0 + 6.0 * i / n);
        const double a = lossAt(r, zeta, w);
        if (a > best) {
            best = a;
            bw = w;
        }
    }
    double lo = std::log(bw) - 6.0 * std::log(10.0) / n,
           hi = std::log(bw) + 6.0 * std::log(10.0) / n;
    for (int it = 0; it < 100; ++it) {
        const double m1 = lo + (hi - lo) * 0.381966, m2 = lo + (hi - lo) * 0.618034;
        if (lossAt(r, zeta, std::exp(m1)) > lossAt(r, zeta, std::exp(m2)))
            hi = m2;
        else
            lo = m1;
    }
    wPeak = std::exp(0.5 * (lo + hi));
    angle = lossAt(r, zeta, wPeak);
}

}  // namespace

std::complex<double> hydroBranchStiffnessNPerMm(const HydroParameters& p, double w) {
    if (!(p.kBulgeNPerMm > 0.0)) return {0.0, 0.0};
    const std::complex<double> a(-p.massNs2PerMm * w * w, p.dampingNsPerMm * w);
    return p.kBulgeNPerMm * a / (p.kBulgeNPerMm + a);
}

double hydroMinPeakLossAngleDeg(double ks, double kh) {
    const double r = kh / ks - 1.0;
    if (!(r > 0.0)) return 0.0;
    return radToDeg(std::atan(r / (2.0 * std::sqrt(1.0 + r))));
}

void hydroLossPeak(double ks, const HydroParameters& p, double& fHz, double& deg) {
    const double r = p.kBulgeNPerMm / ks;
    const double wb = std::sqrt(p.kBulgeNPerMm / p.massNs2PerMm);
    const double zeta = p.dampingNsPerMm / (2.0 * std::sqrt(p.kBulgeNPerMm * p.massNs2PerMm));
    double w = 0, a = 0;
    peakOf(r, zeta, w, a);
    fHz = radPerSToHz(w * wb);
    deg = radToDeg(a);
}

HydroCalibration calibrateHydro(const HydroInputs& in) {
    HydroCalibration out;
    const double r = in.kHighNPerMm / in.kStaticNPerMm - 1.0;
    const double target = degToRad(in.peakLossAngleDeg);
    // the peak angle falls monotonically as the track damping ratio rises
    double lo = std::log(1e-4), hi = std::log(1e4);
    for (int it = 0; it < 200; ++it) {
        const double m = 0.5 * (lo + hi);
        double w = 0, a = 0;
        peakOf(r, std::exp(m), w, a);
        if (a > target)
            lo = m;
        else
            hi = m;
    }
    const double zeta = std::exp(0.5 * (lo + hi));
    double wPeak = 0, a = 0;
    peakOf(r, zeta, wPeak, a);
    const double wb = hzToRadPerS(in.peakFrequencyHz) / wPeak;
    HydroParameters& p = out.parameters;
    p.kBulgeNPerMm = in.kHighNPerMm - in.kStaticNPerMm;
    p.massNs2PerMm = p.kBulgeNPerMm / (wb * wb);
    p.dampingNsPerMm = 2.0 * zeta * std::sqrt(p.kBulgeNPerMm * p.massNs2PerMm);
    hydroLossPeak(in.kStaticNPerMm, p, out.achievedPeakFrequencyHz, out.achievedPeakLossAngleDeg);
    return out;
}

HydroStep hydroStepMatrices(const HydroParameters& p, double h) {
    // augmented state (y, y', x, v): exact for x linear over the step
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 1) = 1.0;
    m(1, 0) = -p.kBulgeNPerMm / p.massNs2PerMm;
    m(1, 1) = -p.dampingNsPerMm / p.massNs2PerMm;
    m(1, 2) = p.kBulgeNPerMm / p.massNs2PerMm;
    m(2, 3) = 1.0;
    const Eigen::Matrix4d e = (m * h).exp();
    HydroStep s;
    s.phi[0] = e(0, 0);
    s.phi[1] = e(0, 1);
    s.phi[2] = e(1, 0);
    s.phi[3] = e(1, 1);
    s.g0[0] = e(0, 2);
    s.g0[1] = e(1, 2);
    s.g1[0] = e(0, 3);
    s.g1[1] = e(1, 3);
    return s;
}

}  // namespace bushing::core
