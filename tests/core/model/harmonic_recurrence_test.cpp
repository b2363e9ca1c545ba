// The phasor recurrence of the harmonic quadratures against a direct sincos per sample, on
// uniform, text-rounded and irregular time grids; the measured analysis's in-place windows
// leave the record as it was.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/harmonic.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

enum class Grid { Uniform, PrintedSixDecimals, Jittered };

struct GridCase {
    const char* name;
    Grid grid;
    double startS;  // first sample's time (a late start: large w t)
};

// One period 1/f sampled on the grid: the last sample at exactly start + 1/f.
std::vector<double> gridTimesS(const GridCase& c, double frequencyHz, int steps) {
    std::vector<double> t(static_cast<std::size_t>(steps) + 1);
    const double h = 1.0 / (frequencyHz * steps);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    for (int k = 0; k <= steps; ++k) {
        double s = c.startS + k * h;
        if (c.grid == Grid::PrintedSixDecimals) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.6f", s);
            s = std::stod(buf);
        } else if (c.grid == Grid::Jittered && k > 0 && k < steps) {
            s += jitter(rng) * h;
        }
        t[static_cast<std::size_t>(k)] = s;
    }
    t.back() = c.startS + 1.0 / frequencyHz;
    return t;
}

// The trapezoidal first harmonics with one std::polar per sample (the reference).
std::complex<double> directStiffness(const std::vector<double>& t, const std::vector<double>& x,
                                     const std::vector<double>& f, double frequencyHz) {
    const double w = hzToRadPerS(frequencyHz);
    std::complex<double> x1, f1;
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
        const double h = t[k + 1] - t[k];
        const auto e0 = std::polar(1.0, -w * t[k]), e1 = std::polar(1.0, -w * t[k + 1]);
        x1 += 0.5 * h * (x[k] * e0 + x[k + 1] * e1);
        f1 += 0.5 * h * (f[k] * e0 + f[k + 1] * e1);
    }
    return f1 / x1;
}

class RecurrenceGrids : public ::testing::TestWithParam<GridCase> {};

TEST_P(RecurrenceGrids, AnalyseCycleAgreesWithADirectSincosPerSample) {
    const double fHz = 0.05;  // one 20 s period: 2x10^5 samples, ~3000 blocks
    const int steps = 200000;
    const std::vector<double> t = gridTimesS(GetParam(), fHz, steps);
    std::vector<double> x(t.size()), f(t.size());
    const double w = hzToRadPerS(fHz);
    for (std::size_t k = 0; k < t.size(); ++k) {
        x[k] = 0.7 * std::sin(w * t[k] + 0.4) + 0.05 * std::cos(3.0 * w * t[k]);
        f[k] = 900.0 * x[k] + 150.0 * std::cos(w * t[k] + 0.4);
    }
    const HarmonicResult r = analyseCycle(t, x, f, fHz);
    const std::complex<double> ref = directStiffness(t, x, f, fHz);
    // Agreement to round-off: 0.4-2.6e-15 here; without the first-order step correction the
    // text-rounded and jittered grids differ by 1e-14 and 8e-14.
    EXPECT_LT(std::abs(r.kStarNPerMm - ref) / std::abs(ref), 5e-15) << GetParam().name;
    EXPECT_NEAR(r.kDynNPerMm, std::abs(ref), 5e-15 * std::abs(ref));
}

INSTANTIATE_TEST_SUITE_P(Harmonic, RecurrenceGrids,
                         ::testing::Values(GridCase{"uniform", Grid::Uniform, 0.0},
                                           GridCase{"printed %.6f, late start",
                                                    Grid::PrintedSixDecimals, 1234.5},
                                           GridCase{"jittered 30 %", Grid::Jittered, 17.0}));

// A record of x = 0.5 sin + 0.1 sin 3 (5 Hz, 1 kHz), times as a rig file prints them
// (optionally jittered by a fraction of the step).
MeasuredLoop sineRecord(int samples, double phase, double jitterFraction = 0.0) {
    MeasuredLoop m;
    m.name = "recurrence";
    const double w = hzToRadPerS(5.0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-jitterFraction, jitterFraction);
    for (int k = 0; k < samples; ++k) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.6f", (k + (k > 0 ? jitter(rng) : 0.0)) * 1e-3);
        const double t = std::stod(buf);
        const double x = 0.5 * std::sin(w * t + phase) + 0.1 * std::sin(3.0 * (w * t + phase));
        m.timeS.push_back(t);
        m.displacementMm.push_back(x);
        m.forceN.push_back(1100.0 * x + 30.0 * std::cos(w * t + phase));
    }
    return m;
}

TEST(MeasuredRecurrence, ReconstructedPeriodOfALongRecordIsItsFourierSeries) {
    MeasuredLoop m = sineRecord(100001, 0.0);  // 500 cycles
    analyseMeasuredLoop(m, "recurrence.csv");
    ASSERT_EQ(m.periodDisplacementMm.size(), 1025u);
    const double w = hzToRadPerS(5.0);
    double worst = 0.0;
    for (std::size_t k = 0; k < m.periodTimeS.size(); ++k) {
        const double th = w * m.periodTimeS[k];
        worst = std::max(worst, std::abs(m.periodDisplacementMm[k] -
                                         (0.5 * std::sin(th) + 0.1 * std::sin(3.0 * th))));
    }
    // the window's interpolated ends and the crossings' interpolation err by ~1e-9 mm
    EXPECT_LT(worst, 1e-6);
    EXPECT_NEAR(m.frequencyHz, 5.0, 1e-9);
}

// The period's Fourier series summed directly: the steady window (interpolated ends), one
// std::polar per sample and harmonic, the harmonic count by the analysis's rule (25 at most,
// 4 samples a period of the highest).
std::vector<double> directPeriodMm(const MeasuredLoop& m) {
    const auto lerpAt = [&](const std::vector<double>& y, double s) {
        const auto it = std::upper_bound(m.timeS.begin(), m.timeS.end(), s);
        const std::size_t i = std::clamp<std::size_t>(
            static_cast<std::size_t>(it - m.timeS.begin()), 1, m.timeS.size() - 1);
        const double u = (s - m.timeS[i - 1]) / (m.timeS[i] - m.timeS[i - 1]);
        return y[i - 1] + u * (y[i] - y[i - 1]);
    };
    std::vector<double> t{m.steadyBeginS}, x{lerpAt(m.displacementMm, m.steadyBeginS)};
    for (std::size_t k = 0; k < m.timeS.size(); ++k)
        if (m.timeS[k] > m.steadyBeginS && m.timeS[k] < m.steadyEndS) {
            t.push_back(m.timeS[k]);
            x.push_back(m.displacementMm[k]);
        }
    t.push_back(m.steadyEndS);
    x.push_back(lerpAt(m.displacementMm, m.steadyEndS));
    const int steady = m.totalCycles - m.skippedCycles;
    const int harmonics =
        std::max(1, std::min(25, static_cast<int>(static_cast<double>(t.size()) / steady / 4.0)));
    const double w = hzToRadPerS(m.frequencyHz);
    std::vector<std::complex<double>> c(static_cast<std::size_t>(harmonics) + 1);
    for (std::size_t q = 0; q < c.size(); ++q) {
        for (std::size_t j = 0; j + 1 < t.size(); ++j) {
            const double ph = -w * static_cast<double>(q);
            c[q] += 0.5 * (t[j + 1] - t[j]) *
                    (x[j] * std::polar(1.0, ph * (t[j] - m.steadyBeginS)) +
                     x[j + 1] * std::polar(1.0, ph * (t[j + 1] - m.steadyBeginS)));
        }
        c[q] /= m.steadyEndS - m.steadyBeginS;
    }
    std::vector<double> v;
    for (std::size_t k = 0; k < m.periodTimeS.size(); ++k) {
        const double th = 2.0 * kPi * static_cast<double>(k) / 1024.0;
        double s = c[0].real();
        for (std::size_t q = 1; q < c.size(); ++q)
            s += 2.0 * std::real(c[q] * std::polar(1.0, static_cast<double>(q) * th));
        v.push_back(s);
    }
    return v;
}

struct PeriodCase {
    const char* name;
    int samples;
    double jitterFraction;  // of the 1 ms step: an irregular logger leaves the nominal step
};

class PeriodSeries : public ::testing::TestWithParam<PeriodCase> {};

TEST_P(PeriodSeries, ReconstructedPeriodAgreesWithADirectSum) {
    MeasuredLoop m = sineRecord(GetParam().samples, 0.0, GetParam().jitterFraction);
    analyseMeasuredLoop(m, "recurrence.csv");
    const std::vector<double> ref = directPeriodMm(m);
    ASSERT_EQ(ref.size(), m.periodDisplacementMm.size());
    double worst = 0.0;
    for (std::size_t k = 0; k + 1 < ref.size(); ++k)
        worst = std::max(worst, std::abs(m.periodDisplacementMm[k] - ref[k]));
    // round-off of sums over 10^5 samples of a 0.5 mm signal
    EXPECT_LT(worst, 1e-13) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(Measured, PeriodSeries,
                         ::testing::Values(PeriodCase{"times printed %.6f", 100001, 0.0},
                                           PeriodCase{"jittered 30 %", 20001, 0.3}));

struct RecordCase {
    const char* name;
    int samples;
    double phase;  // a one-loop record one sample short of closing: its window is a copy
};

class InPlaceWindows : public ::testing::TestWithParam<RecordCase> {};

TEST_P(InPlaceWindows, AnalysisLeavesTheRecordAsItWas) {
    MeasuredLoop m = sineRecord(GetParam().samples, GetParam().phase);
    const MeasuredLoop before = m;
    analyseMeasuredLoop(m, "recurrence.csv");
    EXPECT_GE(m.totalCycles, 1) << GetParam().name;
    // bit for bit: the samples patched with a window's ends are put back
    EXPECT_EQ(m.timeS, before.timeS) << GetParam().name;
    EXPECT_EQ(m.displacementMm, before.displacementMm) << GetParam().name;
    EXPECT_EQ(m.forceN, before.forceN) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(Measured, InPlaceWindows,
                         ::testing::Values(RecordCase{"twenty cycles", 4001, 0.0},
                                           RecordCase{"one loop, closed by extrapolation", 200,
                                                      0.3}));

}  // namespace
