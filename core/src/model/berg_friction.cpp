#include "bushing/core/model/berg_friction.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/core/support/units.hpp"

namespace bushing::core {
namespace {

// z - log(1 + z), accurate for small z.
double zMinusLog1p(double z) {
    if (std::abs(z) < 1e-3) {
        const double z2 = z * z;
        return z2 * (0.5 - z / 3.0 + z2 / 4.0 - z2 * z / 5.0 + z2 * z2 / 6.0);
    }
    return z - std::log1p(z);
}

// 1/sqrt(1 - q^2) - 1 without cancellation.
double invSqrtOneMinusQ2MinusOne(double q) {
    const double r = std::sqrt(1.0 - q * q);
    return q * q / (r * (1.0 + r));
}

struct SteadyLoop {
    double ff0;  // peak force, eq 4.4
    double a;    // x2 (1 + alpha0), alpha0 = Ff0/Ffmax
    double amp;  // Ffmax (1 + alpha0)
};

SteadyLoop steady(double ffmax, double x2, double x0) {
    const double r = bergPeakRatio(x0 / x2);
    return {ffmax * r, x2 * (1.0 + r), ffmax * (1.0 + r)};
}

}  // namespace

// eqs 4.1-4.3 and their tangent, written once with internal linkage (see elastic.cpp: the
// solver library's step inlines them).
namespace {

inline double forceFrom(const FrictionParameters& p, double xsMm, double ffsN, double xMm) {
    const double fmax = p.ffmaxN;
    if (!(fmax > 0.0)) return 0.0;
    const double alpha = std::clamp(ffsN / fmax, -1.0, 1.0);
    const double d = xMm - xsMm;
    if (d == 0.0) return ffsN;                                                    // eq 4.1
    if (d > 0.0) return ffsN + d / (p.x2Mm * (1.0 - alpha) + d) * (fmax - ffsN);  // eq 4.2
    return ffsN + d / (p.x2Mm * (1.0 + alpha) - d) * (fmax + ffsN);               // eq 4.3
}

inline double tangentFrom(const FrictionParameters& p, double xsMm, double ffsN, double xMm) {
    const double fmax = p.ffmaxN;
    if (!(fmax > 0.0)) return 0.0;
    const double alpha = std::clamp(ffsN / fmax, -1.0, 1.0);
    const double d = xMm - xsMm;
    if (d >= 0.0) {
        const double a = p.x2Mm * (1.0 - alpha);
        return a / ((a + d) * (a + d)) * (fmax - ffsN);
    }
    const double a = p.x2Mm * (1.0 + alpha);
    return a / ((a - d) * (a - d)) * (fmax + ffsN);
}

}  // namespace

double bergForceN(const FrictionParameters& p, double xsMm, double ffsN, double xMm) {
    return forceFrom(p, xsMm, ffsN, xMm);
}

double bergTangentNPerMm(const FrictionParameters& p, double xsMm, double ffsN, double xMm) {
    return tangentFrom(p, xsMm, ffsN, xMm);
}

double bergStep(const FrictionParameters& p, BergState& s, double xMm, double* tangentNPerMm) {
    const double dx = xMm - s.lastXMm;
    if (dx != 0.0) {
        const int dir = dx > 0.0 ? 1 : -1;
        if (s.direction != 0 && dir != s.direction) {
            // reversal: the last sample becomes the reference state
            s.xsMm = s.lastXMm;
            s.ffsN = s.lastForceN;
        }
        s.direction = dir;
    }
    const double f = forceFrom(p, s.xsMm, s.ffsN, xMm);
    if (tangentNPerMm) *tangentNPerMm = tangentFrom(p, s.xsMm, s.ffsN, xMm);
    s.lastXMm = xMm;
    s.lastForceN = f;
    return f;
}

double bergPeakRatio(double s) {
    // eq 4.4 / Ffmax = (sqrt(1 + 6s + s^2) - 1 - s) / 2, rationalised for small s
    if (!(s > 0.0)) return 0.0;
    if (std::isinf(s)) return 1.0;
    return 2.0 * s / (std::sqrt(1.0 + 6.0 * s + s * s) + 1.0 + s);
}

double bergSteadyPeakForceN(const FrictionParameters& p, double amplitudeMm) {
    if (!(p.ffmaxN > 0.0)) return 0.0;
    return p.ffmaxN * bergPeakRatio(amplitudeMm / p.x2Mm);
}

double bergSteadyEnergyNmm(const FrictionParameters& p, double amplitudeMm) {
    // eq 4.5: Ef = 2 Ffmax (2 x0 - x2 (1+a0)^2 ln((x2 (1+a0) + 2 x0) / (x2 (1+a0))))
    //            = 2 (-2 x0 Ff0 + A a (z - ln(1+z))),  z = 2 x0 / a   (same expression)
    if (!(p.ffmaxN > 0.0) || !(amplitudeMm > 0.0)) return 0.0;
    const SteadyLoop l = steady(p.ffmaxN, p.x2Mm, amplitudeMm);
    const double z = 2.0 * amplitudeMm / l.a;
    // 4 x0 Ffmax - 2 A a ln(1+z) rewritten as 2 A a (z - ln(1+z)) - 4 x0 Ff0 (since
    // A a z = 2 x0 (Ffmax + Ff0)), which keeps its precision for small loops.
    return 2.0 * l.amp * l.a * zMinusLog1p(z) - 4.0 * amplitudeMm * l.ff0;
}

BergState bergSteadyStateAscending(const FrictionParameters& p, double amplitudeMm) {
    BergState s;
    const double ff0 = bergSteadyPeakForceN(p, amplitudeMm);
    s.xsMm = -amplitudeMm;
    s.ffsN = -ff0;
    s.direction = 1;
    s.lastXMm = 0.0;
    s.lastForceN = bergForceN(p, s.xsMm, s.ffsN, 0.0);
    return s;
}

std::complex<double> bergFirstHarmonicNPerMm(const FrictionParameters& p, double amplitudeMm) {
    // Closed form of the first harmonic of the steady loop x = x0 sin(t).
    // Ascending branch F(u) = -Ff0 + A u/(a+u), u = x0 (1 + sin t), t in [-pi/2, pi/2];
    // the descending branch is its point reflection, so
    //   a1 = (2/pi) int F sin t dt = (2 A a / x0) * ((a+x0)/sqrt(a(a+2x0)) - 1)
    //   b1 = (2/pi) int F cos t dt = (2/(pi x0)) * (-2 x0 Ff0 + A a (z - ln(1+z))), z = 2x0/a
    // and K_f = (a1 + i b1) / x0. (b1 = W / (pi x0) with W from eq 4.5.)
    const double x0 = amplitudeMm;
    if (!(p.ffmaxN > 0.0) || !(x0 > 0.0)) return {0.0, 0.0};
    const SteadyLoop l = steady(p.ffmaxN, p.x2Mm, x0);
    const double a1 = 2.0 * l.amp * l.a / x0 * invSqrtOneMinusQ2MinusOne(x0 / (l.a + x0));
    const double inner = l.amp * l.a * zMinusLog1p(2.0 * x0 / l.a) - 2.0 * x0 * l.ff0;
    const double b1 = 2.0 / (kPi * x0) * inner;
    return {a1 / x0, b1 / x0};
}

std::complex<double> bergShape(double s) {
    // Ffmax = 1, x2 = 1, x0 = s: K_f * x0 / Ffmax
    return bergFirstHarmonicNPerMm({1.0, 1.0}, s) * s;
}

double bergEnergyRatio(double s) {
    if (!(s > 0.0)) return 0.0;
    const FrictionParameters p{1.0, 1.0};
    return bergSteadyEnergyNmm(p, s) / (bergSteadyPeakForceN(p, s) * s);
}

}  // namespace bushing::core
