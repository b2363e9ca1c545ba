// Harmonic analysis and simulation: energy identity, loop closure, time-domain loops
// against the equivalent-linear sweep, and a run-in from rest converging on the steady loop.
#include "bushing/core/model/harmonic.hpp"

#include <cmath>

#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

namespace {
const Model& defaultModel() {
    static const Model m(calibrate(test::defaultRubber()).parameters);
    return m;
}
}  // namespace

TEST(Harmonic, LinearSpringAndDashpotIsClosedForm) {
    // F = k x + c xdot: K* = k + i w c, W = pi x0^2 w c
    const double k = 700.0, c = 1.5, f = 8.0, x0 = 0.3, w = hzToRadPerS(f);
    const int n = 1000;
    std::vector<double> t, x, force;
    for (int i = 0; i <= n; ++i) {
        t.push_back(i / (f * n));
        x.push_back(x0 * std::sin(w * t.back()));
        force.push_back(k * x.back() + c * x0 * w * std::cos(w * t.back()));
    }
    const HarmonicResult h = analyseCycle(t, x, force, f);
    EXPECT_TRUE(relNear(h.kStarNPerMm.real(), k, 1e-9));
    EXPECT_TRUE(relNear(h.kStarNPerMm.imag(), w * c, 1e-9));
    EXPECT_TRUE(relNear(h.energyNmm, kPi * x0 * x0 * w * c, 1e-4));
    EXPECT_TRUE(relNear(h.amplitudeMm, x0, 1e-9));
}

struct Case {
    double amplitudeMm;
    double frequencyHz;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << "x0=" << c.amplitudeMm << "mm f=" << c.frequencyHz << "Hz";
}

class LoopCases : public ::testing::TestWithParam<Case> {};

TEST_P(LoopCases, EnergyIdentityHoldsAndLoopCloses) {
    const auto [x0, f] = GetParam();
    const LoopResult l = simulateSteadyLoop(defaultModel(), x0, f);
    const HarmonicResult& h = l.harmonic;
    EXPECT_TRUE(relNear(h.energyNmm,
                        kPi * x0 * x0 * h.kDynNPerMm * std::sin(degToRad(h.lossAngleDeg)), 1e-3));
    EXPECT_LT(l.closureErrorN, 1e-3 * l.peakForceN);
}

TEST_P(LoopCases, TimeDomainLoopAgreesWithEquivalentLinearSweep) {
    const auto [x0, f] = GetParam();
    const LoopResult l = simulateSteadyLoop(defaultModel(), x0, f);
    const SweepPoint s = frequencySweep(defaultModel(), x0, {f}).front();
    EXPECT_TRUE(relNear(l.harmonic.kDynNPerMm, s.kDynNPerMm, 1e-3));
    EXPECT_NEAR(l.harmonic.lossAngleDeg, s.lossAngleDeg, 0.02);
}

INSTANTIATE_TEST_SUITE_P(AmplitudesAndFrequencies, LoopCases,
                         ::testing::Values(Case{0.05, 0.03}, Case{0.2, 1.0}, Case{0.5, 15.0},
                                           Case{1.0, 5.0}, Case{1.5, 15.0}, Case{2.0, 40.0},
                                           Case{3.0, 100.0}, Case{0.5, 0.1}, Case{4.0, 2.0},
                                           Case{0.1, 200.0}));

TEST(Simulation, RunInFromRestConvergesOnTheSteadyLoop) {
    // independent of the steady loop's periodic initialisation: 40 cycles from the
    // virgin, relaxed state through the general history simulator
    const double x0 = 0.8, f = 15.0;
    const int n = 512, cycles = 40;
    std::vector<double> t, x;
    for (int i = 0; i <= cycles * n; ++i) {
        t.push_back(i / (f * n));
        x.push_back(x0 * std::sin(2.0 * kPi * i / n));
    }
    const auto force = simulateHistory(defaultModel(), t, x);
    const std::size_t s0 = static_cast<std::size_t>((cycles - 1) * n);
    const HarmonicResult h = analyseCycle({t.begin() + s0, t.end()}, {x.begin() + s0, x.end()},
                                          {force.begin() + s0, force.end()}, f);
    const LoopResult l = simulateSteadyLoop(defaultModel(), x0, f, n);
    EXPECT_TRUE(relNear(h.kDynNPerMm, l.harmonic.kDynNPerMm, 5e-3));
    EXPECT_NEAR(h.lossAngleDeg, l.harmonic.lossAngleDeg, 0.1);
}

TEST(Simulation, LoopPointCountIsRoundedToMultipleOfFour) {
    const LoopResult l = simulateSteadyLoop(defaultModel(), 0.5, 15.0, 1001);
    EXPECT_EQ(l.timeS.size(), 1005u);
    EXPECT_DOUBLE_EQ(*std::max_element(l.displacementMm.begin(), l.displacementMm.end()), 0.5);
    EXPECT_DOUBLE_EQ(*std::min_element(l.displacementMm.begin(), l.displacementMm.end()), -0.5);
}

TEST(Simulation, HistoryRejectsNonIncreasingTime) {
    EXPECT_THROW(simulateHistory(defaultModel(), {0.0, 0.1, 0.1}, {0.0, 0.1, 0.2}),
                 std::invalid_argument);
}

TEST(Sweep, StiffnessRisesAndFrictionSoftensWithAmplitude) {
    const auto sweep = frequencySweep(defaultModel(), 0.5, logSpace(0.1, 100.0, 50));
    for (std::size_t i = 1; i < sweep.size(); ++i)
        EXPECT_GT(sweep[i].kDynNPerMm, sweep[i - 1].kDynNPerMm);
    // friction: secant stiffness falls with amplitude (Payne-like effect)
    const double small = frequencySweep(defaultModel(), 0.1, {15.0})[0].kDynNPerMm;
    const double large = frequencySweep(defaultModel(), 1.5, {15.0})[0].kDynNPerMm;
    EXPECT_GT(small, large);
}
