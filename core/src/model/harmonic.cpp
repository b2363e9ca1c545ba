#include "bushing/core/model/harmonic.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/core/support/units.hpp"

namespace bushing::core {

double lossAngleDeg(std::complex<double> kStar) {
    return radToDeg(std::atan2(kStar.imag(), kStar.real()));
}

HarmonicResult analyseCycle(const std::vector<double>& timeS,
                            const std::vector<double>& displacementMm,
                            const std::vector<double>& forceN, double frequencyHz) {
    return analyseCycleView(std::span<const double>(timeS), std::span<const double>(displacementMm),
                            std::span<const double>(forceN), frequencyHz);
}

HarmonicResult analyseCycleView(std::span<const double> t, std::span<const double> x,
                                std::span<const double> f, double frequencyHz) {
    // X1 = (2/T) int x e^{-i w t} dt, F1 likewise (trapezoid); K* = F1 / X1.
    HarmonicResult r;
    const std::size_t n = std::min({t.size(), x.size(), f.size()});
    if (n < 3 || !(frequencyHz > 0.0)) return r;
    const double w = hzToRadPerS(frequencyHz);
    std::complex<double> x1{0.0, 0.0}, f1{0.0, 0.0};
    double energy = 0.0;
    // e^{-i w t} at the step's end is the next step's start. It is advanced by the step's
    // phasor s = e^{-i w h0} (h0: the step after the last exact one), corrected to first
    // order for a step differing from h0 by round-off; exact (one sincos) every
    // kPhasorBlockSamples steps and after a step off h0 by more (see harmonic.hpp).
    double e0r = std::cos(w * t[0]), e0i = -std::sin(w * t[0]);
    double sr = 1.0, si = 0.0, h0 = 0.0;
    std::size_t blockStep = kPhasorBlockSamples;
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const double h = t[k + 1] - t[k];
        const double c = -w * (h - h0);
        double e1r, e1i;
        if (blockStep >= kPhasorBlockSamples || !(std::abs(c) < kPhasorCorrectionMaxRad)) {
            e1r = std::cos(w * t[k + 1]);
            e1i = -std::sin(w * t[k + 1]);
            h0 = k + 2 < n ? t[k + 2] - t[k + 1] : 0.0;
            sr = std::cos(w * h0);
            si = -std::sin(w * h0);
            blockStep = 0;
        } else {
            const double ar = e0r * sr - e0i * si, ai = e0r * si + e0i * sr;
            e1r = ar - c * ai;
            e1i = ai + c * ar;
            ++blockStep;
        }
        const double hh = 0.5 * h;
        x1 += std::complex<double>{hh * (x[k] * e0r + x[k + 1] * e1r),
                                   hh * (x[k] * e0i + x[k + 1] * e1i)};
        f1 += std::complex<double>{hh * (f[k] * e0r + f[k + 1] * e1r),
                                   hh * (f[k] * e0i + f[k + 1] * e1i)};
        energy += 0.5 * (f[k] + f[k + 1]) * (x[k + 1] - x[k]);
        e0r = e1r;
        e0i = e1i;
    }
    const double period = t[n - 1] - t[0];
    x1 *= 2.0 / period;
    f1 *= 2.0 / period;
    r.kStarNPerMm = f1 / x1;
    r.kDynNPerMm = std::abs(r.kStarNPerMm);
    r.lossAngleDeg = lossAngleDeg(r.kStarNPerMm);
    r.energyNmm = energy;
    r.amplitudeMm = std::abs(x1);
    return r;
}

}  // namespace bushing::core
