// The loop from rest, as a solver runs it (issue 13): the first cycles from the relaxed,
// virgin state against closed forms (Maxwell transients, Berg's virgin curve), the last
// cycle against the steady analysis, and the count of cycles until K_dyn is steady.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "bushing/core/evaluation/runin.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

namespace {

// A linear spring with no hardening and no friction.
ElasticParameters linearSpring(double kNPerMm) {
    return {kNPerMm, 1.0, 2.5, 0.0, 0.0, 10.0 * kNPerMm};
}

struct Branch {
    double kNPerMm, tauS;
};

ModelParameters elasticViscous(double ke, const std::vector<Branch>& branches) {
    ModelParameters p;
    p.elastic = linearSpring(ke);
    p.friction.ffmaxN = 0.0;
    for (const Branch& b : branches) p.viscous.branches.push_back({b.kNPerMm, b.kNPerMm * b.tauS});
    return p;
}

// Closed form of a linear spring ke with Maxwell branches (k_i, tau_i) driven by
// x = x0 sin(w t) from rest: each branch force is its steady response minus the steady
// response's value at t = 0 decaying as exp(-t / tau_i) (dF/dt = k x' - F / tau, F(0) = 0):
//   F_i(t) = Im(K_i x0 e^{iwt}) - x0 Im(K_i) e^{-t/tau_i},  K_i = k_i i w tau_i / (1 + i w tau_i).
// The first harmonic of cycle n, (2/T) int_{(n-1)T}^{nT} F e^{-iwt} dt over X1 = -i x0, is
//   K(n) = K_ss + sum_i Im(K_i) (2/T) e^{-(n-1)T/tau_i} (1 - e^{-T/tau_i}) / (1/tau_i + i w) / i.
struct ClosedForm {
    std::complex<double> steady;
    std::vector<std::complex<double>> branchK;
    double ke, w, period;
    std::vector<Branch> branches;

    ClosedForm(double keIn, const std::vector<Branch>& b, double frequencyHz)
        : ke(keIn), w(hzToRadPerS(frequencyHz)), period(1.0 / frequencyHz), branches(b) {
        steady = ke;
        for (const Branch& br : branches) {
            const std::complex<double> i(0.0, 1.0);
            const std::complex<double> k = br.kNPerMm * i * w * br.tauS / (1.0 + i * w * br.tauS);
            branchK.push_back(k);
            steady += k;
        }
    }
    // The transient part of branch `j` in K(n).
    std::complex<double> transient(std::size_t j, int n) const {
        const std::complex<double> i(0.0, 1.0);
        const double tau = branches[j].tauS;
        return branchK[j].imag() * (2.0 / period) * std::exp(-(n - 1) * period / tau) *
               -std::expm1(-period / tau) / (1.0 / tau + i * w) / i;
    }
    std::complex<double> kStar(int n) const {
        std::complex<double> k = steady;
        for (std::size_t j = 0; j < branches.size(); ++j) k += transient(j, n);
        return k;
    }
    double deviation(int n) const { return std::abs(kStar(n)) / std::abs(steady) - 1.0; }
    // The first cycle from which every cycle up to `cycles` is within the tolerance.
    int cyclesToSteady(int cycles) const {
        int first = cycles + 1;
        for (int n = cycles; n >= 1 && std::abs(deviation(n)) <= kRunInKDynTolerance; --n)
            first = n;
        return first;
    }
};

struct ViscousCase {
    const char* label;
    double keNPerMm;
    std::vector<Branch> branches;  // the last one is the slowest
    double frequencyHz, amplitudeMm;
};

class RunInElasticViscous : public ::testing::TestWithParam<ViscousCase> {};

TEST_P(RunInElasticViscous, EachCycleFollowsTheMaxwellTransientsClosedForm) {
    const ViscousCase& c = GetParam();
    const int cycles = 80;
    const Model m(elasticViscous(c.keNPerMm, c.branches));
    const RunIn r = runInFromRest(m, c.amplitudeMm, c.frequencyHz, cycles);
    const ClosedForm cf(c.keNPerMm, c.branches, c.frequencyHz);
    ASSERT_EQ(r.cycles.size(), static_cast<std::size_t>(cycles));
    // the steady loop is the closed form's steady K* (exact discrete update: O(h^2))
    EXPECT_TRUE(relNear(r.steady.harmonic.kDynNPerMm, std::abs(cf.steady), 1e-4));
    for (const RunInCycle& cy : r.cycles) {
        EXPECT_NEAR(std::abs(cy.harmonic.kStarNPerMm - cf.kStar(cy.number)), 0.0,
                    2e-4 * std::abs(cf.steady))
            << c.label << ", cycle " << cy.number;
        EXPECT_NEAR(cy.kDynDeviation, cf.deviation(cy.number), 2e-4)
            << c.label << ", cycle " << cy.number;
    }
    const int expected = cf.cyclesToSteady(cycles);
    ASSERT_LE(expected, cycles) << c.label << ": the case must reach steady state";
    ASSERT_TRUE(r.cyclesToSteady.has_value()) << c.label;
    EXPECT_EQ(*r.cyclesToSteady, expected) << c.label;
    EXPECT_DOUBLE_EQ(*r.timeToSteadyS(), expected / c.frequencyHz);
    // ... which is the slowest branch's exponential: its first-order share of the K_dyn
    // deviation, D e^{-(n-1) T / tau}, falls to 1 % after 1 + f tau ln(|D| / 0.01) cycles
    const std::size_t slow = c.branches.size() - 1;
    const double d1 =
        std::real(cf.transient(slow, 1) * std::conj(cf.steady)) / std::norm(cf.steady);
    const double estimate =
        1.0 + c.frequencyHz * c.branches[slow].tauS * std::log(std::abs(d1) / kRunInKDynTolerance);
    EXPECT_NEAR(*r.cyclesToSteady, std::max(1.0, std::ceil(estimate)), 1.0)
        << c.label << ": estimate " << estimate;
    // from rest: no branch force at the start
    EXPECT_EQ(r.forceN.front(), 0.0);
    EXPECT_EQ(r.frictionOnlyCycles, std::optional<int>(0)) << "no friction, no friction run-in";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RunInElasticViscous,
    ::testing::Values(ViscousCase{"tau 0.2 s at 5 Hz", 600.0, {{300.0, 0.2}}, 5.0, 0.5},
                      ViscousCase{"tau 1 s at 2 Hz", 400.0, {{250.0, 1.0}}, 2.0, 1.0},
                      ViscousCase{"tau 0.5 s at 15 Hz", 600.0, {{2000.0, 0.5}}, 15.0, 0.2},
                      ViscousCase{"fast and slow", 500.0, {{800.0, 0.01}, {600.0, 0.4}}, 3.0, 0.5}),
    [](const auto& param) { return "case" + std::to_string(param.index); });

struct FrictionCase {
    double ffmaxN, x2Mm, amplitudeMm, frequencyHz;
};
class RunInFriction : public ::testing::TestWithParam<FrictionCase> {};

TEST_P(RunInFriction, TheFirstQuarterCycleIsTheElasticPlusBergsVirginCurve) {
    // elastic (hardening) + friction, no rate-dependent element: from rest at x = 0 the first
    // quarter cycle loads the virgin friction element, F = F_e(x) + F_f(x; reference (0, 0))
    // (eqs 4.2, 4.3), and the loop settles on the steady one (eq 4.4)
    const FrictionCase& c = GetParam();
    ModelParameters p;
    p.elastic = ElasticParameters{};
    p.friction = {c.ffmaxN, c.x2Mm};
    const Model m(p);
    const RunIn r = runInFromRest(m, c.amplitudeMm, c.frequencyHz, 30, 512);
    const ElasticCurve elastic(p.elastic);
    for (std::size_t k = 0; k <= static_cast<std::size_t>(r.pointsPerCycle / 4); ++k) {
        const double x = r.displacementMm[k];
        const double expected = elastic.forceN(x) + bergForceN(p.friction, 0.0, 0.0, x);
        EXPECT_NEAR(r.forceN[k], expected, 1e-9 * (std::abs(expected) + c.ffmaxN))
            << "sample " << k;
    }
    // rate independent: the last cycle's loop is the steady loop, sample by sample
    const auto [first, last] = r.cycleSamples(30);
    for (std::size_t k = first; k <= last; ++k)
        EXPECT_NEAR(r.forceN[k], r.steady.forceN[k - first], 1e-6 * r.steady.peakForceN);
    EXPECT_TRUE(r.cyclesToSteady.has_value());
    // the friction element's own count (from a turning point, validity.hpp) comes with it
    const int friction = frictionCyclesToSteady(p.friction, p.elastic, c.amplitudeMm);
    ASSERT_LE(friction, 30);
    EXPECT_EQ(r.frictionOnlyCycles, std::optional<int>(friction));

    // from rest held at the turning point -x0: the first half cycle up to x0 is the virgin
    // curve from (-x0, 0), and the last cycle the steady loop a quarter cycle on
    const RunIn t =
        runInFromRest(m, c.amplitudeMm, c.frequencyHz, 30, 512, RunInStart::TurningPoint);
    EXPECT_EQ(t.displacementMm.front(), -c.amplitudeMm);
    for (std::size_t k = 0; k <= static_cast<std::size_t>(t.pointsPerCycle / 2); ++k) {
        const double x = t.displacementMm[k];
        const double expected = elastic.forceN(x) + bergForceN(p.friction, -c.amplitudeMm, 0.0, x);
        EXPECT_NEAR(t.forceN[k], expected, 1e-9 * (std::abs(expected) + c.ffmaxN))
            << "sample " << k;
    }
    const std::size_t n = static_cast<std::size_t>(t.pointsPerCycle);
    const auto [tFirst, tLast] = t.cycleSamples(30);
    for (std::size_t k = tFirst; k <= tLast; ++k)
        EXPECT_NEAR(t.forceN[k], t.steady.forceN[(k - tFirst + 3 * n / 4) % n],
                    1e-6 * t.steady.peakForceN);
    EXPECT_EQ(t.frictionOnlyCycles, r.frictionOnlyCycles);
    // the loop's own count is the closed form's (validity.hpp: the force difference at the
    // reversals, relative to the peak force, which for elastic + friction is the steady
    // loop's peak): the record's cycle n ends one up-stroke earlier than the closed form's,
    // so it may take one more
    ASSERT_TRUE(t.loopCyclesToSteady.has_value());
    EXPECT_GE(*t.loopCyclesToSteady, friction);
    EXPECT_LE(*t.loopCyclesToSteady, friction + 1);
}

INSTANTIATE_TEST_SUITE_P(Cases, RunInFriction,
                         ::testing::Values(FrictionCase{300.0, 0.3, 0.5, 15.0},
                                           FrictionCase{680.0, 0.1, 1.0, 1.0},
                                           FrictionCase{150.0, 0.25, 0.2, 30.0},
                                           FrictionCase{400.0, 0.2, 2.0, 5.0}));

TEST(RunIn, TheLastCycleIsTheSteadyAnalysisForEveryModel) {
    // 100 cycles from rest at the direction's reference point: the last one's K_dyn and loss
    // angle are the steady loop's, which is the designer's steady loop (for a spring-pot: its
    // Maxwell realisation, within the realisation's accuracy of the law)
    for (const test::ModelKind& k : test::everyModel()) {
        RunInRequest q;
        q.cycles = 100;
        const RunIn r = runInFromRest(k.design, q);
        ASSERT_TRUE(r.ok()) << k.label;
        const double x0 = referenceAmplitudeMm(k.design), f = characteristicFrequencyHz(k.design);
        EXPECT_EQ(r.amplitudeMm, x0);
        EXPECT_EQ(r.frequencyHz, f);
        const RunInCycle& last = r.cycles.back();
        EXPECT_TRUE(relNear(last.harmonic.kDynNPerMm, r.steady.harmonic.kDynNPerMm, 1e-3))
            << k.label;
        EXPECT_NEAR(last.harmonic.lossAngleDeg, r.steady.harmonic.lossAngleDeg, 0.05) << k.label;
        ASSERT_TRUE(r.cyclesToSteady.has_value()) << k.label;
        const Model designer(calibrate(k.design).parameters);
        const LoopResult shown = simulateSteadyLoop(designer, x0, f, kLoopPointsPerCycle);
        const bool springPot = designer.parameters().springPot.bNsAlphaPerMm > 0.0;
        EXPECT_TRUE(relNear(r.steady.harmonic.kDynNPerMm, shown.harmonic.kDynNPerMm,
                            springPot ? 5e-3 : 1e-12))
            << k.label;
        EXPECT_NEAR(r.steady.harmonic.lossAngleDeg, shown.harmonic.lossAngleDeg,
                    springPot ? 0.05 : 1e-9)
            << k.label;
        EXPECT_EQ(r.note.empty(), !springPot) << k.label;
        // the record starts from rest at x = 0: no spring force, no branch force, only the
        // parallel damper's at the start's velocity (the one-sided difference)
        EXPECT_EQ(r.displacementMm.front(), 0.0);
        const Model run = springPot ? withSpringPotRealised(designer) : designer;
        const double v0 = r.displacementMm[1] / r.timeS[1];
        EXPECT_NEAR(r.forceN.front(), run.parameters().viscous.cvNsPerMm * v0, 1e-9) << k.label;
        std::printf("%-22s cycles to steady %d, loop %d, friction alone %d\n", k.label,
                    *r.cyclesToSteady, r.loopCyclesToSteady.value_or(-1),
                    r.frictionOnlyCycles.value_or(-1));
        EXPECT_EQ(r.timeS.size(), 100u * static_cast<std::size_t>(r.pointsPerCycle) + 1u);
    }
}

TEST(RunIn, TheCountIsTheFirstCycleOfTheLastUnbrokenRunWithinOnePercent) {
    // the default design: every cycle from the count on is within 1 %, the one before is not
    RunInRequest q;
    q.cycles = 40;
    const RunIn r = runInFromRest(test::defaultRubber(), q);
    ASSERT_TRUE(r.ok());
    ASSERT_TRUE(r.cyclesToSteady.has_value());
    const int n = *r.cyclesToSteady;
    for (const RunInCycle& c : r.cycles)
        if (c.number >= n) {
            EXPECT_LE(std::abs(c.kDynDeviation), kRunInKDynTolerance) << c.number;
        }
    if (n > 1) {
        EXPECT_GT(std::abs(r.cycles[static_cast<std::size_t>(n - 2)].kDynDeviation),
                  kRunInKDynTolerance);
    }
    // fewer cycles than it needs: not steady within them
    if (n > 1) {
        q.cycles = n - 1;
        EXPECT_FALSE(runInFromRest(test::defaultRubber(), q).cyclesToSteady.has_value());
    }
}

TEST(RunIn, FromATurningPointTheLoopDriftsWhileItsKDynIsSteady) {
    // the worst start (validity.hpp): held at -x0, friction virgin there, the steady loop
    // centred half a stroke away; from the centre the virgin curve is close to the loop
    RunInRequest q;
    q.cycles = 60;
    const RunIn centre = runInFromRest(test::defaultRubber(), q);
    q.start = RunInStart::TurningPoint;
    const RunIn turning = runInFromRest(test::defaultRubber(), q);
    ASSERT_TRUE(centre.cyclesToSteady && turning.cyclesToSteady);
    // K_dyn (the first harmonic) settles as fast: what drifts is where the loop sits, its mean
    // force, from about the friction force Ff0 towards the steady loop's zero
    const double ff0 =
        bergSteadyPeakForceN(calibrate(test::defaultRubber()).parameters.friction, 0.5);
    EXPECT_GT(std::abs(turning.cycles.front().meanForceN), 0.1 * ff0);
    EXPECT_LT(std::abs(centre.cycles.front().meanForceN),
              std::abs(turning.cycles.front().meanForceN));
    // (friction within a few cycles, the slow Maxwell branches, which took the stroke from
    // -x0 to the centre, with their relaxation times of seconds)
    EXPECT_LT(std::abs(turning.cycles.back().meanForceN),
              0.1 * std::abs(turning.cycles[0].meanForceN));
    // ... so the loop itself is steady later than its K_dyn
    EXPECT_GT(turning.loopCyclesToSteady.value_or(q.cycles + 1), *turning.cyclesToSteady);
    for (const RunInCycle& c : turning.cycles)
        EXPECT_GE(c.forceDifferenceN, std::abs(c.meanForceN) - 1e-9) << c.number;
    EXPECT_EQ(turning.start, RunInStart::TurningPoint);
    // one steady state, whatever the start
    EXPECT_TRUE(relNear(turning.cycles.back().harmonic.kDynNPerMm,
                        centre.cycles.back().harmonic.kDynNPerMm, 1e-3));
    std::printf(
        "default design: K_dyn %d cycles from the centre, %d from a turning point; loop %d, "
        "%d; mean force %.2f, %.2f, %.3f N (cycles 1, 2, 60), Ff0 %.1f N\n",
        *centre.cyclesToSteady, *turning.cyclesToSteady, centre.loopCyclesToSteady.value_or(-1),
        turning.loopCyclesToSteady.value_or(-1), turning.cycles[0].meanForceN,
        turning.cycles[1].meanForceN, turning.cycles.back().meanForceN, ff0);
    for (RunInStart s : {RunInStart::Centre, RunInStart::TurningPoint})
        EXPECT_EQ(runInStartFromName(runInStartName(s)), s);
    EXPECT_FALSE(runInStartFromName("middle"));
}

TEST(RunIn, ARotationalDirectionRunsInItsUnits) {
    // a rubber torsion direction in deg and N*mm/deg: the same numbers as a translational
    // one (units are labels), K_dyn of the steady loop the calibration's K_dyn (exact routine)
    DirectionDesign d = test::defaultRubber();
    d.calibration.amplitudeMm = 2.0;  // deg
    RunInRequest q;
    q.direction = Direction::Rz;
    q.cycles = 30;
    const RunIn r = runInFromRest(d, q);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.units.stiffness, "N*mm/deg");
    EXPECT_EQ(r.units.displacement, "deg");
    EXPECT_EQ(r.titles.displacement, axisTitles(Direction::Rz).displacement);
    EXPECT_EQ(r.amplitudeMm, 2.0);
    EXPECT_TRUE(relNear(r.steady.harmonic.kDynNPerMm, d.calibration.kDynNPerMm, 1e-3));
    q.direction = Direction::X;
    const RunIn x = runInFromRest(d, q);
    EXPECT_EQ(x.units.stiffness, "N/mm");
    EXPECT_EQ(x.cyclesToSteady, r.cyclesToSteady);
    EXPECT_EQ(x.cycles.back().harmonic.kDynNPerMm, r.cycles.back().harmonic.kDynNPerMm);
}

TEST(RunIn, BadRequestsSayWhatToChange) {
    RunInRequest q;
    q.cycles = 0;
    RunIn r = runInFromRest(test::defaultRubber(), q);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.issues.front().message.find("cycles"), std::string::npos);
    EXPECT_TRUE(r.cycles.empty());
    q.cycles = 5;
    DirectionDesign broken = test::defaultRubber();
    broken.calibration.kDynNPerMm = 100.0;  // below K_qs: does not calibrate
    r = runInFromRest(broken, q);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.timeS.empty());
    const Model m(calibrate(test::defaultRubber()).parameters);
    EXPECT_THROW(runInFromRest(m, 0.0, 15.0, 5), std::invalid_argument);
    EXPECT_THROW(runInFromRest(m, 0.5, -1.0, 5), std::invalid_argument);
    EXPECT_THROW(runInFromRest(m, 0.5, 15.0, kMaxRunInCycles + 1), std::invalid_argument);
}

}  // namespace
