// Variable-frequency model (thesis ch. 7): the on-line frequency estimate and the
// viscous branch that follows it.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "field_instance.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::adams::FieldInstance;
using bushing::core::test::relNear;

namespace {
ModelParameters vfParameters() {
    ModelParameters p = calibrate(test::defaultRubber()).parameters;
    p.variableFrequency = true;
    p.vfInitialFrequencyHz = 15.0;
    p.viscous.branches.clear();
    p.viscous.cvNsPerMm = 0.0;
    return p;
}
}  // namespace

// Runs a tracker over x(t) sampled at `times` and returns the estimates after each sample.
template <class X>
std::vector<double> track(const std::vector<double>& times, X x, double initial) {
    FrequencyTracker tr = frequencyTrackerAt(x(times[0]));
    std::vector<double> out{initial};
    double w = initial;
    for (std::size_t k = 1; k < times.size(); ++k) {
        w = trackFrequencyRadPerS(tr, times[k] - times[k - 1], x(times[k - 1]), x(times[k]), w,
                                  hzToRadPerS(0.01), hzToRadPerS(450.0));
        out.push_back(w);
    }
    return out;
}

struct SineCase {
    double frequencyHz, amplitudeMm, offsetMm;
};
class FrequencyTrackerSine : public ::testing::TestWithParam<SineCase> {};

TEST_P(FrequencyTrackerSine, ExactOnASampledSineAboutAnyOffsetWithJitteringSteps) {
    // 200 samples per cycle, each step jittered by up to +-20 %: from the second turning
    // point on, the estimate is the sine's frequency (parabolic turning times: O(h^3))
    const auto [f, a, c] = GetParam();
    std::mt19937 g(7);
    std::uniform_real_distribution<double> jitter(0.8, 1.2);
    std::vector<double> t{0.0};
    while (t.back() < 4.0 / f) t.push_back(t.back() + jitter(g) / (200.0 * f));
    const double w = hzToRadPerS(f);
    const auto est = track(
        t, [&](double s) { return c + a * std::sin(w * s + 0.4); }, 1.0);
    double worst = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] > 1.5 / f) worst = std::max(worst, std::abs(est[k] / w - 1.0));
    EXPECT_LT(worst, 1e-4) << f << " Hz, " << a << " mm about " << c << " mm";
}

INSTANTIATE_TEST_SUITE_P(Cases, FrequencyTrackerSine,
                         ::testing::Values(SineCase{0.5, 0.05, 0.0}, SineCase{0.5, 2.0, 3.0},
                                           SineCase{5.0, 0.5, 0.5}, SineCase{15.0, 0.5, 2.0},
                                           SineCase{80.0, 0.05, 3.0}, SineCase{80.0, 2.0, -1.0},
                                           SineCase{200.0, 1e-4, 1e3}));

TEST(FrequencyTracker, HoldsThePreviousEstimateWhereNoneIsSound) {
    const double prev = 42.0;
    std::vector<double> t;
    for (int k = 0; k <= 400; ++k) t.push_back(k * 1e-3);
    // at rest (a held preload): nothing to estimate from
    for (double e : track(
             t, [](double) { return 2.0; }, prev))
        EXPECT_EQ(e, prev);
    // a monotonic ramp (the preload being applied): no turning point
    for (double e : track(
             t, [](double s) { return 3.0 * s; }, prev))
        EXPECT_EQ(e, prev);
    // one turning point only: no half-period yet
    for (double e : track(
             t, [](double s) { return std::sin(kPi * s / 0.4); }, prev))
        EXPECT_EQ(e, prev);
    // a sine outside the band [0.01, 450] Hz: held
    std::vector<double> fine;
    for (int k = 0; k <= 4000; ++k) fine.push_back(k * 2e-5);
    for (double e : track(
             fine, [](double s) { return std::sin(2.0 * kPi * 1000.0 * s); }, prev))
        EXPECT_EQ(e, prev);
}

TEST(FrequencyTracker, FindsAVibrationAboutAPreloadAppliedByARamp) {
    // 2 mm applied over 0.2 s, then a 0.05 mm, 12 Hz vibration about it: the retreats never
    // reach the hysteresis of the ramp's swing, the faded swing is re-based
    const double w = hzToRadPerS(12.0);
    std::vector<double> t;
    for (int k = 0; k <= 3000; ++k) t.push_back(k * 2.5e-4);
    auto x = [&](double s) { return s < 0.2 ? 10.0 * s : 2.0 + 0.05 * std::sin(w * (s - 0.2)); };
    const auto est = track(t, x, hzToRadPerS(30.0));
    EXPECT_TRUE(relNear(est.back(), w, 1e-3)) << radPerSToHz(est.back()) << " Hz";
}

TEST(VariableFrequency, EstimateWithinOnePercentAfterOneCycleOnPureSines) {
    const Model m(vfParameters());
    for (double f : {0.5, 5.0, 30.0, 80.0}) {
        ModelState s = m.initialState(0.0);
        const int n = 400;  // samples per cycle
        for (int k = 1; k <= n; ++k) {
            const double t = k / (f * n);
            m.step(s, t, 0.5 * std::sin(2 * kPi * f * t),
                   0.5 * 2 * kPi * f * std::cos(2 * kPi * f * t));
        }
        EXPECT_TRUE(relNear(radPerSToHz(s.extra.vfOmegaRadPerS), f, 0.01))
            << f << " Hz: estimate " << radPerSToHz(s.extra.vfOmegaRadPerS);
    }
}

TEST(VariableFrequency, FollowsTheDominantFrequencyOfATwoToneDisturbance) {
    // like thesis Figures 7.1-7.2: a 2 Hz signal with a 25 % component at 9 Hz
    const Model m(vfParameters());
    ModelState s = m.initialState(0.0);
    std::vector<double> est;
    const double h = 1e-3;
    for (int k = 1; k <= 4000; ++k) {
        const double t = k * h;
        const double x = 1.0 * std::sin(2 * kPi * 2.0 * t) + 0.25 * std::sin(2 * kPi * 9.0 * t);
        const double v = 2 * kPi * 2.0 * std::cos(2 * kPi * 2.0 * t) +
                         0.25 * 2 * kPi * 9.0 * std::cos(2 * kPi * 9.0 * t);
        m.step(s, t, x, v);
        if (t > 0.5) est.push_back(radPerSToHz(s.extra.vfOmegaRadPerS));
    }
    std::sort(est.begin(), est.end());
    const double median = est[est.size() / 2];
    EXPECT_GT(median, 1.5);
    EXPECT_LT(median, 4.0);  // the dominant 2 Hz, not the 9 Hz ripple
}

TEST(VariableFrequency, SteadyLoopHasTheLawsStiffnessAtEveryFrequency) {
    const ModelParameters p = vfParameters();
    const Model m(p);
    for (double f : {0.03, 1.0, 15.0, 51.0}) {
        const LoopResult l = simulateSteadyLoop(m, 0.5, f);
        const auto k = m.equivalentStiffnessNPerMm(hzToRadPerS(f), 0.5);
        EXPECT_TRUE(relNear(l.harmonic.kDynNPerMm, std::abs(k), 1e-3)) << f;
        EXPECT_NEAR(l.harmonic.lossAngleDeg, lossAngleDeg(k), 0.02) << f;
        EXPECT_LT(l.closureErrorN, 1e-3 * l.peakForceN);
    }
    // and the law passes through the dynamic calibration point
    const auto kd = m.equivalentStiffnessNPerMm(hzToRadPerS(15.0), 0.5);
    EXPECT_NEAR(std::abs(kd), 1100.0, 2.0);
}

TEST(VariableFrequency, RoutineReproducesAllFourCalibrationNumbersAndRunsInTheSolverLibrary) {
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::VariableFrequency;
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    const Model m(c.parameters);
    for (auto [f, k, ph] : {std::tuple{0.03, 900.0, 4.0}, std::tuple{15.0, 1100.0, 9.0}}) {
        const LoopResult l = simulateSteadyLoop(m, 0.5, f);
        EXPECT_TRUE(relNear(l.harmonic.kDynNPerMm, k, 1e-3));
        EXPECT_NEAR(l.harmonic.lossAngleDeg, ph, 0.02);
    }
    // exported par-list (routine code 5) in the solver library equals the core model
    const auto par = encodeParList(c.parameters, d.routine, Direction::X, UnitSystem::MmNS);
    FieldInstance fi(par.data(), static_cast<int>(par.size()));
    ModelState s = m.initialState(0.0);
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36], worst = 0.0;
    for (int k = 0; k <= 3000; ++k) {
        const double t = k * 1e-3;
        disp[0] = 0.5 * std::sin(2 * kPi * 3.0 * t) + 0.1 * std::sin(2 * kPi * 17.0 * t);
        velo[0] = 0.5 * 2 * kPi * 3.0 * std::cos(2 * kPi * 3.0 * t) +
                  0.1 * 2 * kPi * 17.0 * std::cos(2 * kPi * 17.0 * t);
        fi.evaluate(t, disp, velo, false, 0, field, dfd, dfv);
        worst = std::max(worst, std::abs(-field[0] - m.step(s, t, disp[0], velo[0])));
    }
    EXPECT_LT(worst, 1e-9);
}

TEST(VariableFrequency, RunInFromRestReachesTheSteadyLoop) {
    const Model m(vfParameters());
    const double f = 5.0, a = 0.5;
    const int n = 400, cycles = 20;
    std::vector<double> t, x;
    for (int i = 0; i <= cycles * n; ++i) {
        t.push_back(i / (f * n));
        x.push_back(a * std::sin(2 * kPi * i / n));
    }
    const auto force = simulateHistory(m, t, x);
    const std::size_t s0 = static_cast<std::size_t>((cycles - 1) * n);
    const HarmonicResult h = analyseCycle({t.begin() + s0, t.end()}, {x.begin() + s0, x.end()},
                                          {force.begin() + s0, force.end()}, f);
    const LoopResult l = simulateSteadyLoop(m, a, f, n);
    EXPECT_TRUE(relNear(h.kDynNPerMm, l.harmonic.kDynNPerMm, 5e-3));
    EXPECT_NEAR(h.lossAngleDeg, l.harmonic.lossAngleDeg, 0.1);
}

namespace {
// The last of `cycles` cycles of x = c + a sin(2 pi f t) from rest at x = c (a held
// preload, then the vibration), 400 samples per cycle, velocity with 0.1 % noise (of its
// amplitude), run through `stepper(t, x, v)`.
template <class Step>
HarmonicResult loopAbout(double c, double a, double f, Step stepper, int cycles = 8) {
    const int n = 400;
    std::mt19937 g(11);
    std::normal_distribution<double> noise(0.0, 1e-3 * a * hzToRadPerS(f));
    std::vector<double> t, x, force;
    for (int k = 0; k <= cycles * n; ++k) {
        const double tk = k / (f * n), th = 2.0 * kPi * k / n;
        const double xk = c + a * std::sin(th), vk = a * hzToRadPerS(f) * std::cos(th) + noise(g);
        const double fk = stepper(tk, xk, vk);
        if (k >= (cycles - 1) * n) {
            t.push_back(tk);
            x.push_back(xk);
            force.push_back(fk);
        }
    }
    return analyseCycle(t, x, force, f);
}

// The variable-frequency model with its elastic curve kept linear, so that nothing but the
// frequency estimate could depend on the offset (friction and the branch are translation
// invariant from a relaxed start).
ModelParameters linearVf() {
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::VariableFrequency;
    ModelParameters p = calibrate(d).parameters;
    p.elastic.c1NPerMm3 = p.elastic.c2NPerMm3 = 0.0;
    p.elastic.kmaxNPerMm = p.elastic.kNPerMm;
    return p;
}

struct PreloadCase {
    double offsetMm, amplitudeMm, frequencyHz;
};
}  // namespace

class VariableFrequencyPreload : public ::testing::TestWithParam<PreloadCase> {};

TEST_P(VariableFrequencyPreload, LoopAboutAnOffsetEqualsTheUnloadedLoopInCoreAndLibrary) {
    const auto [c, a, f] = GetParam();
    const ModelParameters p = linearVf();
    const Model m(p);
    auto coreLoop = [&](double offset) {
        ModelState s = m.initialState(0.0, offset);
        return loopAbout(offset, a, f,
                         [&](double t, double x, double v) { return m.step(s, t, x, v); });
    };
    const auto par = encodeParList(p, Routine::VariableFrequency, Direction::X, UnitSystem::MmNS);
    auto libraryLoop = [&](double offset) {
        FieldInstance fi(par.data(), static_cast<int>(par.size()));
        double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
        return loopAbout(offset, a, f, [&](double t, double x, double v) {
            disp[0] = x;
            velo[0] = v;
            fi.evaluate(t, disp, velo, false, 0, field, dfd, dfv);
            return -field[0];
        });
    };
    const HarmonicResult unloaded = coreLoop(0.0), loaded = coreLoop(c);
    const HarmonicResult libUnloaded = libraryLoop(0.0), libLoaded = libraryLoop(c);
    // and both are the steady loop of the branch matched at f
    const LoopResult steady = simulateSteadyLoop(m, a, f, 400);
    const double dk = loaded.kDynNPerMm / unloaded.kDynNPerMm - 1.0;
    const double dphi = loaded.lossAngleDeg - unloaded.lossAngleDeg;
    std::printf(
        "offset %.2f mm, %.2f mm, %5.1f Hz: K_dyn %+.2e, loss angle %+.4f deg (steady "
        "%+.2e, %+.4f deg)\n",
        c, a, f, dk, dphi, unloaded.kDynNPerMm / steady.harmonic.kDynNPerMm - 1.0,
        unloaded.lossAngleDeg - steady.harmonic.lossAngleDeg);
    EXPECT_TRUE(relNear(loaded.kDynNPerMm, unloaded.kDynNPerMm, 0.01));
    EXPECT_NEAR(loaded.lossAngleDeg, unloaded.lossAngleDeg, 0.2);
    EXPECT_TRUE(relNear(unloaded.kDynNPerMm, steady.harmonic.kDynNPerMm, 0.01));
    EXPECT_NEAR(unloaded.lossAngleDeg, steady.harmonic.lossAngleDeg, 0.2);
    EXPECT_TRUE(relNear(libLoaded.kDynNPerMm, loaded.kDynNPerMm, 1e-9));
    EXPECT_NEAR(libLoaded.lossAngleDeg, loaded.lossAngleDeg, 1e-9);
    EXPECT_TRUE(relNear(libUnloaded.kDynNPerMm, unloaded.kDynNPerMm, 1e-9));
}

INSTANTIATE_TEST_SUITE_P(Table, VariableFrequencyPreload, ::testing::ValuesIn([] {
                             std::vector<PreloadCase> v;
                             for (double c : {0.5, 2.0, 3.0})
                                 for (double a : {0.05, 0.5, 2.0})
                                     for (double f : {0.5, 5.0, 15.0, 80.0}) v.push_back({c, a, f});
                             return v;
                         }()));
