#pragma once
// Harmonic analysis of one steady cycle: first-harmonic complex stiffness, loss angle and
// dissipated energy of a sampled loop.
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace bushing::core {

struct HarmonicResult {
    std::complex<double> kStarNPerMm;  // K* = F1 / X1 (complex first harmonics)
    double kDynNPerMm = 0.0;           // |K*|
    double lossAngleDeg = 0.0;         // delta = atan2(Im K*, Re K*)
    double energyNmm = 0.0;            // W = closed-loop integral of F dx
    double amplitudeMm = 0.0;          // |X1|
};

// Samples (t_k, x_k, F_k), k = 0..N, covering exactly one period 1/f (t_N = t_0 + 1/f;
// sample N closes the loop). Trapezoidal quadrature; times need not be uniform.
HarmonicResult analyseCycle(const std::vector<double>& timeS,
                            const std::vector<double>& displacementMm,
                            const std::vector<double>& forceN, double frequencyHz);
// The same on views (a window of a longer record, not copied).
HarmonicResult analyseCycleView(std::span<const double> timeS,
                                std::span<const double> displacementMm,
                                std::span<const double> forceN, double frequencyHz);

// The phasor recurrence of the harmonic quadratures (analyseCycle, the measured period's
// Fourier series): e^{-i w t} of a sample is the previous one's times a nominal step's
// phasor, corrected to first order for steps that differ from the nominal one by round-off
// (the correction errs by the square of that phase, below 1e-16 for phases under
// kPhasorCorrectionMaxRad); exact (a sincos) every kPhasorBlockSamples samples and after a
// step whose phase differs by more. The ~64 roundings it adds lie below the rounding of
// w t itself in a direct sincos at a long record's times.
inline constexpr std::size_t kPhasorBlockSamples = 64;
inline constexpr double kPhasorCorrectionMaxRad = 1e-8;

// Summary numbers of a complex stiffness.
double lossAngleDeg(std::complex<double> kStar);

}  // namespace bushing::core
