// Calibration routines: reproduction of the calibration points by time-domain loops,
// the thesis equations each routine follows, and recovery of known parameters.
#include "bushing/core/design/calibration.hpp"

#include <cmath>
#include <random>

#include "bushing/core/design/validity.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

namespace {

struct Reproduced {
    HarmonicResult qs, dyn;
};

Reproduced reproduce(const DirectionDesign& d, const ModelParameters& p) {
    const Model m(p);
    return {simulateSteadyLoop(m, d.calibration.amplitudeMm, d.calibration.qsFrequencyHz).harmonic,
            simulateSteadyLoop(m, d.calibration.amplitudeMm, d.calibration.frequencyHz).harmonic};
}

double u(std::mt19937& g, double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(g);
}

}  // namespace

TEST(Exact, ReproducesTheDefaultDesignsFourCalibrationNumbers) {
    const DirectionDesign d = test::defaultRubber();
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    const Reproduced r = reproduce(d, c.parameters);
    EXPECT_TRUE(relNear(r.qs.kDynNPerMm, d.calibration.kQsNPerMm, 1e-3));
    EXPECT_NEAR(r.qs.lossAngleDeg, d.calibration.phaseQsDeg, 0.02);
    EXPECT_TRUE(relNear(r.dyn.kDynNPerMm, d.calibration.kDynNPerMm, 1e-3));
    EXPECT_NEAR(r.dyn.lossAngleDeg, d.calibration.phaseDynDeg, 0.02);
}

TEST(Exact, ReproducesFourNumbersOnFiftyRandomValidDesigns) {
    std::mt19937 g(20261213);
    int valid = 0, tried = 0;
    double worstK = 0.0, worstPhase = 0.0;
    while (valid < 50 && tried < 2000) {
        ++tried;
        DirectionDesign d;
        d.elastic.kNPerMm = u(g, 100.0, 3000.0);
        d.elastic.x1Mm = u(g, 0.3, 3.0);
        d.elastic.x2Mm = d.elastic.x1Mm + u(g, 0.2, 3.0);
        d.elastic.c1NPerMm3 = u(g, 0.0, 100.0);
        d.elastic.c2NPerMm3 = u(g, 0.0, 500.0);
        d.elastic.kmaxNPerMm = d.elastic.kNPerMm * u(g, 1.0, 8.0);
        CalibrationInputs& c = d.calibration;
        c.frequencyHz = u(g, 5.0, 30.0);
        c.qsFrequencyHz = u(g, 0.01, 0.1);
        c.amplitudeMm = u(g, 0.1, 2.0);
        c.kQsNPerMm = d.elastic.kNPerMm * u(g, 1.15, 2.5);
        c.phaseQsDeg = u(g, 1.0, 12.0);
        c.kDynNPerMm = c.kQsNPerMm * u(g, 1.05, 1.8);
        c.phaseDynDeg = c.phaseQsDeg + u(g, 1.0, 15.0);
        const CalibrationResult res = calibrate(d);
        if (!res.ok()) continue;
        ++valid;
        // the passes reuse one realizer; the network is still the one the Adams library
        // rebuilds from (alpha, b, band) alone
        const ModelParameters& p = res.parameters;
        const ViscousNetwork rebuilt = realizeFractionalLaw(p.viscousLaw, p.realization);
        ASSERT_EQ(p.viscous.branches.size(), rebuilt.branches.size());
        for (std::size_t i = 0; i < rebuilt.branches.size(); ++i) {
            EXPECT_EQ(p.viscous.branches[i].kNPerMm, rebuilt.branches[i].kNPerMm);
            EXPECT_EQ(p.viscous.branches[i].cNsPerMm, rebuilt.branches[i].cNsPerMm);
        }
        EXPECT_EQ(p.viscous.cvNsPerMm, rebuilt.cvNsPerMm);
        const Reproduced r = reproduce(d, res.parameters);
        for (auto [got, want] :
             {std::pair{r.qs.kDynNPerMm, c.kQsNPerMm}, std::pair{r.dyn.kDynNPerMm, c.kDynNPerMm}}) {
            EXPECT_TRUE(relNear(got, want, 1e-3));
            worstK = std::max(worstK, std::abs(got / want - 1.0));
        }
        for (auto [got, want] : {std::pair{r.qs.lossAngleDeg, c.phaseQsDeg},
                                 std::pair{r.dyn.lossAngleDeg, c.phaseDynDeg}}) {
            EXPECT_NEAR(got, want, 0.02);
            worstPhase = std::max(worstPhase, std::abs(got - want));
        }
    }
    EXPECT_EQ(valid, 50) << "only " << valid << " valid designs in " << tried;
    RecordProperty("worst_stiffness_rel_error", std::to_string(worstK));
    RecordProperty("worst_phase_error_deg", std::to_string(worstPhase));
    std::printf("exact over %d designs: worst stiffness error %.3g, worst phase error %.3g deg\n",
                valid, worstK, worstPhase);
}

TEST(Exact, RecoversKnownModelParameters) {
    // forward: a known model -> its four calibration numbers -> calibrate -> same model
    DirectionDesign d = test::defaultRubber();
    ModelParameters truth;
    truth.elastic = d.elastic;
    truth.friction = {420.0, 0.9};
    truth.viscousLaw = {0.27, 70.0};
    truth.realization = defaultRealization(d.calibration.qsFrequencyHz, d.calibration.frequencyHz);
    truth.viscous = realizeFractionalLaw(truth.viscousLaw, truth.realization);
    const Reproduced r = reproduce(d, truth);
    d.calibration.kQsNPerMm = r.qs.kDynNPerMm;
    d.calibration.phaseQsDeg = r.qs.lossAngleDeg;
    d.calibration.kDynNPerMm = r.dyn.kDynNPerMm;
    d.calibration.phaseDynDeg = r.dyn.lossAngleDeg;
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    EXPECT_TRUE(relNear(c.parameters.friction.ffmaxN, 420.0, 2e-3));
    EXPECT_TRUE(relNear(c.parameters.friction.x2Mm, 0.9, 2e-3));
    EXPECT_NEAR(c.parameters.viscousLaw.alpha, 0.27, 2e-4);
    EXPECT_TRUE(relNear(c.parameters.viscousLaw.bNsAlphaPerMm, 70.0, 2e-3));
}

TEST(QsPhase, FrictionFollowsEquations52And53) {
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::QsPhase;
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    const CalibrationInputs& in = d.calibration;
    const double ke = calibrationElasticStiffness(d);
    const FrictionParameters& f = c.parameters.friction;
    const double x0 = in.amplitudeMm;
    // eq 4.4 with the found Ffmax, x2 equals eq 5.2; eq 4.5 equals eq 5.3
    const double ff0 = f.ffmaxN / (2 * f.x2Mm) *
                       (std::sqrt(f.x2Mm * f.x2Mm + x0 * x0 + 6 * f.x2Mm * x0) - f.x2Mm - x0);
    EXPECT_TRUE(relNear(ff0, (in.kQsNPerMm - ke) * x0, 1e-9));
    EXPECT_TRUE(relNear(bergSteadyEnergyNmm(f, x0),
                        kPi * x0 * x0 * in.kQsNPerMm * std::sin(degToRad(in.phaseQsDeg)), 1e-9));
}

TEST(Kmax, X2FollowsEquation51) {
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::Kmax;
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    EXPECT_DOUBLE_EQ(c.parameters.friction.ffmaxN, d.calibration.ffmaxN);
    EXPECT_TRUE(relNear(
        c.parameters.friction.x2Mm,
        d.calibration.ffmaxN / (d.calibration.kmaxFrictionNPerMm - calibrationElasticStiffness(d)),
        1e-12));
}

TEST(Original, FrictionEnergyTakesTheDynamicPhase) {
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::Original;
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    const double x0 = d.calibration.amplitudeMm;
    EXPECT_TRUE(relNear(
        bergSteadyEnergyNmm(c.parameters.friction, x0),
        kPi * x0 * x0 * d.calibration.kQsNPerMm * std::sin(degToRad(d.calibration.phaseDynDeg)),
        1e-9));
    // the criticised coupling: raising the dynamic phase moves the friction parameters
    DirectionDesign d2 = d;
    d2.calibration.phaseDynDeg += 2.0;
    EXPECT_NE(calibrate(d2).parameters.friction.x2Mm, c.parameters.friction.x2Mm);
}

class EveryRoutine : public ::testing::TestWithParam<Routine> {};

TEST_P(EveryRoutine, ReproducesTheDynamicPointAtTheCalibrationFrequency) {
    DirectionDesign d = test::defaultRubber();
    d.routine = GetParam();
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    const Reproduced r = reproduce(d, c.parameters);
    EXPECT_TRUE(relNear(r.dyn.kDynNPerMm, d.calibration.kDynNPerMm, 1e-3));
    EXPECT_NEAR(r.dyn.lossAngleDeg, d.calibration.phaseDynDeg, 0.02);
    EXPECT_GT(c.parameters.friction.ffmaxN, 0.0);
    EXPECT_GT(c.parameters.friction.x2Mm, 0.0);
    EXPECT_GT(c.parameters.viscousLaw.alpha, 0.0);
    EXPECT_LE(c.parameters.viscousLaw.alpha, 1.0);
}

TEST_P(EveryRoutine, RoundTripsItsName) {
    EXPECT_EQ(routineFromName(routineName(GetParam())), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Routines, EveryRoutine,
                         ::testing::Values(Routine::Exact, Routine::QsPhase, Routine::Kmax,
                                           Routine::Original, Routine::VariableFrequency,
                                           Routine::FractionalKelvinVoigt),
                         [](const auto& p) {
                             std::string s(routineName(p.param));
                             for (char& ch : s)
                                 if (ch == '-') ch = '_';
                             return s;
                         });
