// Fitting by least squares (Ceres): recovery of known inputs from noisy simulated loops,
// honest outcomes (converged by a tolerance, the budget, cancel, failure), and the
// fractional Kelvin-Voigt fit of eq 4.9. The recovery over whole test matrices is in
// fit_recovery_test.cpp.
#include "bushing/core/fit/fit.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "bushing/core/measured/synthetic.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

namespace {
MeasuredData noisyLoops(const DirectionDesign& truth, unsigned seed) {
    SyntheticLoopSpec s;  // 3 amplitudes x 2 frequencies, 1 % noise
    s.noise = 0.01;
    s.seed = seed;
    return importMeasured(synthesizeLoopCsv(truth, s), "truth.csv");
}

struct CancelAfter : ProgressSink {
    int calls = 0, limit;
    double last = 0.0;
    explicit CancelAfter(int n) : limit(n) {}
    void progress(double f, const std::string&) override {
        ++calls;
        last = f;
    }
    bool cancelRequested() override { return calls >= limit; }
};
}  // namespace

TEST(Fit, RecoversFreedCalibrationInputsWithinThreePercent) {
    DirectionDesign truth = test::defaultRubber();
    truth.calibration.kQsNPerMm = 950.0;
    truth.calibration.phaseQsDeg = 5.0;
    truth.calibration.kDynNPerMm = 1180.0;
    truth.calibration.phaseDynDeg = 10.5;
    const MeasuredData data = noisyLoops(truth, 7);
    FitProblem p;
    p.start = test::defaultRubber();  // 900 / 4 / 1100 / 9
    p.free = {{"calibration.k_qs", 0, 0},
              {"calibration.phase_qs_deg", 0, 0},
              {"calibration.k_dyn", 0, 0},
              {"calibration.phase_dyn_deg", 0, 0}};
    const auto t0 = std::chrono::steady_clock::now();
    const FitResult r = fitDesign(p, {data});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(r.ok) << r.status;
    EXPECT_TRUE(r.converged) << r.status;
    EXPECT_EQ(r.optimiserError, "");
    EXPECT_TRUE(relNear(r.design.calibration.kQsNPerMm, 950.0, 0.03));
    EXPECT_TRUE(relNear(r.design.calibration.phaseQsDeg, 5.0, 0.03));
    EXPECT_TRUE(relNear(r.design.calibration.kDynNPerMm, 1180.0, 0.03));
    EXPECT_TRUE(relNear(r.design.calibration.phaseDynDeg, 10.5, 0.03));
    EXPECT_LT(r.objectiveEnd, r.objectiveStart);
    EXPECT_TRUE(calibrate(r.design).ok());
    std::printf("fit: %d evaluations, %.2f s, objective %.3g -> %.3g\n", r.evaluations, seconds,
                r.objectiveStart, r.objectiveEnd);
    RecordProperty("fit_seconds", std::to_string(seconds));
}

TEST(Fit, RecoversAnElasticInputToo) {
    // (elastic K above the default's: with K = 560 N/mm the routine's friction needs 23
    // cycles from a turning point to settle, which the fit refuses: kMaxFrictionRunInCycles)
    DirectionDesign truth = test::defaultRubber();
    truth.elastic.kNPerMm = 640.0;
    truth.calibration.kDynNPerMm = 1150.0;
    const MeasuredData data = noisyLoops(truth, 11);
    FitProblem p;
    p.start = test::defaultRubber();
    p.free = {{"elastic.k", 400.0, 800.0}, {"calibration.k_dyn", 0, 0}};
    const FitResult r = fitDesign(p, {data});
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(relNear(r.design.elastic.kNPerMm, 640.0, 0.03));
    EXPECT_TRUE(relNear(r.design.calibration.kDynNPerMm, 1150.0, 0.03));
}

TEST(Fit, CancelStopsEarlyAndKeepsAValidDesign) {
    const MeasuredData data = noisyLoops(test::defaultRubber(), 3);
    FitProblem p;
    p.start = test::defaultRubber();
    p.start.calibration.kDynNPerMm = 1200.0;
    const FitResult full = fitDesign(p, {data});
    CancelAfter sink(4);
    const FitResult r = fitDesign(p, {data}, &sink);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.outcome, FitOutcome::Cancelled);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.optimiserError, "") << "a cancel is not a failure";
    EXPECT_NE(r.status.find("cancelled"), std::string::npos) << r.status;
    EXPECT_LT(r.evaluations, full.evaluations / 2) << full.status;
    EXPECT_TRUE(r.ok);
    EXPECT_LE(r.objectiveEnd, r.objectiveStart);
}

// A fit stopped by its evaluation budget is not converged, and says so.
TEST(Fit, AStopAtTheBudgetIsNotCalledConverged) {
    const MeasuredData data = noisyLoops(test::defaultRubber(), 3);
    FitProblem p;
    p.start = test::defaultRubber();
    p.start.calibration.kDynNPerMm = 1300.0;
    p.maxEvaluations = 30;
    const FitResult r = fitDesign(p, {data});
    EXPECT_EQ(r.outcome, FitOutcome::Budget) << r.status;
    EXPECT_FALSE(r.converged);
    EXPECT_FALSE(r.cancelled);
    EXPECT_EQ(r.stopCriterion, "");
    EXPECT_NE(r.status.find("not converged"), std::string::npos) << r.status;
    EXPECT_EQ(r.status.rfind("converged", 0), std::string::npos) << r.status;
    EXPECT_LE(r.objectiveEnd, r.objectiveStart);
}

// A converged fit names the tolerance that ended it.
TEST(Fit, AConvergedFitNamesItsTolerance) {
    DirectionDesign truth = test::defaultRubber();
    truth.calibration.kDynNPerMm = 1180.0;
    const MeasuredData data = noisyLoops(truth, 5);
    FitProblem p;
    p.start = test::defaultRubber();
    p.free = {{"calibration.k_dyn", 0, 0}};
    const FitResult r = fitDesign(p, {data});
    ASSERT_EQ(r.outcome, FitOutcome::Converged) << r.status;
    EXPECT_TRUE(r.stopCriterion.rfind("function tolerance", 0) == 0 ||
                r.stopCriterion.rfind("gradient tolerance", 0) == 0 ||
                r.stopCriterion.rfind("step tolerance", 0) == 0)
        << r.stopCriterion;
    EXPECT_NE(r.status.find(r.stopCriterion), std::string::npos) << r.status;
    EXPECT_GE(r.starts, 1);
    EXPECT_GE(r.startsAtOptimum, 1);
}

// A bound that holds an input is named.
TEST(Fit, ABoundThatHoldsAnInputIsNamed) {
    DirectionDesign truth = test::defaultRubber();
    truth.calibration.kDynNPerMm = 1250.0;
    const MeasuredData data = noisyLoops(truth, 9);
    FitProblem p;
    p.start = test::defaultRubber();
    p.free = {{"calibration.k_dyn", 1000.0, 1150.0}};
    const FitResult r = fitDesign(p, {data});
    ASSERT_TRUE(r.ok) << r.status;
    ASSERT_EQ(r.heldByBound.size(), 1u) << r.status;
    EXPECT_EQ(r.heldByBound.front(), "calibration.k_dyn");
    EXPECT_NE(r.status.find("held by a bound"), std::string::npos) << r.status;
    EXPECT_NEAR(r.design.calibration.kDynNPerMm, 1150.0, 2.0);
}

// An exception while evaluating (here from the progress sink, in the least-squares runs
// only) ends the fit with the exception's own message, the best design so far kept and not
// converged.
TEST(Fit, AnExceptionInTheObjectiveIsReportedWithItsMessage) {
    struct ThrowInLeastSquares : ProgressSink {
        void progress(double, const std::string& stage) override {
            if (stage.rfind("least squares", 0) == 0)
                throw std::runtime_error("rig database offline");
        }
        bool cancelRequested() override { return false; }
    } sink;
    const MeasuredData data = noisyLoops(test::defaultRubber(), 3);
    FitProblem p;
    p.start = test::defaultRubber();
    p.start.calibration.kDynNPerMm = 1200.0;  // the data say 1100
    p.free = {{"calibration.k_dyn", 0, 0}};
    const FitResult r = fitDesign(p, {data}, &sink);
    EXPECT_FALSE(r.converged);
    EXPECT_FALSE(r.cancelled);
    EXPECT_EQ(r.outcome, FitOutcome::Failed) << r.status;
    EXPECT_NE(r.optimiserError.find("failed: rig database offline"), std::string::npos)
        << r.optimiserError;
    ASSERT_TRUE(r.ok) << r.status;
    EXPECT_NE(r.status.find("best design so far kept"), std::string::npos) << r.status;
    EXPECT_LE(r.objectiveEnd, r.objectiveStart);
}

// A start the fit cannot use (it cannot be calibrated) is moved inside, and the report says
// what it broke; the fit still ends at the data's design.
TEST(Fit, AnInvalidStartIsMovedInsideAndSaysWhy) {
    DirectionDesign truth = test::defaultRubber();
    const MeasuredData data = noisyLoops(truth, 13);
    FitProblem p;
    p.start = test::defaultRubber();
    p.start.calibration.kDynNPerMm = 880.0;  // below K_qs: not a valid design
    p.free = {{"calibration.k_dyn", 600.0, 2000.0}};
    const FitResult r = fitDesign(p, {data});
    EXPECT_FALSE(std::isfinite(r.objectiveStart));
    ASSERT_FALSE(r.startNotes.empty());
    EXPECT_NE(r.startNotes.front().find("not admitted"), std::string::npos) << r.startNotes.front();
    EXPECT_NE(r.startNotes.front().find("calibration.k_dyn"), std::string::npos)
        << r.startNotes.front();
    ASSERT_TRUE(r.ok) << r.status;
    EXPECT_TRUE(relNear(r.design.calibration.kDynNPerMm, 1100.0, 0.02))
        << r.design.calibration.kDynNPerMm;
}

TEST(Fit, RejectsBadProblems) {
    const MeasuredData data = noisyLoops(test::defaultRubber(), 3);
    FitProblem p;
    p.start = test::defaultRubber();
    p.free = {{"calibration.nonsense", 0, 0}};
    EXPECT_THROW(fitDesign(p, {data}), InputError);
    p.free = {{"calibration.k_qs", 1000.0, 500.0}};
    EXPECT_THROW(fitDesign(p, {data}), InputError);
    p.free = {{"calibration.k_dyn", 500.0, HUGE_VAL}};
    EXPECT_THROW(fitDesign(p, {data}), InputError);
    p.free = {};
    EXPECT_THROW(fitDesign(p, {}), InputError);
}

TEST(KelvinVoigt, RecoversKBAndAlphaFromComplexStiffness) {
    std::vector<StiffnessPoint> pts;
    for (double f : logSpace(0.1, 100.0, 12)) {
        const std::complex<double> k =
            700.0 + 45.0 * std::pow(hzToRadPerS(f), 0.3) * std::polar(1.0, 0.3 * kPi / 2);
        pts.push_back({f, 0.5, std::abs(k), radToDeg(std::arg(k)), 0});
    }
    const KelvinVoigtFit r = fitFractionalKelvinVoigt(pts);
    EXPECT_TRUE(relNear(r.kNPerMm, 700.0, 1e-4));
    EXPECT_TRUE(relNear(r.bNsAlphaPerMm, 45.0, 1e-3));
    EXPECT_NEAR(r.alpha, 0.3, 1e-4);
    EXPECT_LT(r.residual, 1e-10);
}

// K_s(w) = K' + i K'' + b (i w)^alpha sampled at 0.1-100 Hz is fitted back: the
// rate-independent loss K'' (the friction element at one amplitude) included.
struct KvCase {
    double k, loss, b, alpha;
};
class KelvinVoigtWithFriction : public ::testing::TestWithParam<KvCase> {};

std::vector<StiffnessPoint> kvPoints(const KvCase& c, double amplitudeMm) {
    std::vector<StiffnessPoint> pts;
    for (double f : logSpace(0.1, 100.0, 10)) {
        const std::complex<double> k =
            std::complex<double>(c.k, c.loss) +
            c.b * std::pow(hzToRadPerS(f), c.alpha) * std::polar(1.0, c.alpha * kPi / 2);
        pts.push_back({f, amplitudeMm, std::abs(k), radToDeg(std::arg(k)), 0});
    }
    return pts;
}

TEST_P(KelvinVoigtWithFriction, RecoversTheRateIndependentLossToo) {
    const KvCase c = GetParam();
    const KelvinVoigtFit r =
        fitFractionalKelvinVoigt(kvPoints(c, 0.5), KelvinVoigtForm::WithFriction);
    EXPECT_TRUE(relNear(r.kNPerMm, c.k, 1e-4)) << r.kNPerMm;
    EXPECT_TRUE(relNear(r.lossNPerMm, c.loss, 1e-3)) << r.lossNPerMm;
    EXPECT_TRUE(relNear(r.bNsAlphaPerMm, c.b, 1e-3)) << r.bNsAlphaPerMm;
    EXPECT_NEAR(r.alpha, c.alpha, 1e-4);
    EXPECT_DOUBLE_EQ(r.amplitudeMm, 0.5);
}

// The fitted law applied as a fractional-kv direction: the routine's exact step returns
// the fitted b and alpha, and the calibrated model's equivalent-linear stiffness at x0
// follows K_s(w) at frequencies between and beyond the two calibration points.
TEST_P(KelvinVoigtWithFriction, AppliedAsFractionalKvTheModelFollowsTheLaw) {
    const KvCase c = GetParam();
    const KelvinVoigtFit fit =
        fitFractionalKelvinVoigt(kvPoints(c, 0.8), KelvinVoigtForm::WithFriction);
    std::string note;
    const DirectionDesign d = applyKelvinVoigtFit(test::defaultRubber(), fit, &note);
    EXPECT_EQ(d.routine, Routine::FractionalKelvinVoigt);
    EXPECT_DOUBLE_EQ(d.calibration.amplitudeMm, 0.8);
    const CalibrationResult cal = calibrate(d);
    ASSERT_TRUE(cal.ok()) << (cal.issues.empty() ? "" : cal.issues.front().message);
    EXPECT_TRUE(relNear(cal.parameters.springPot.bNsAlphaPerMm, fit.bNsAlphaPerMm, 1e-6));
    EXPECT_NEAR(cal.parameters.springPot.alpha, fit.alpha, 1e-9);
    const Model model(cal.parameters);
    for (const SweepPoint& p : frequencySweep(model, 0.8, {0.3, 2.0, 15.0, 60.0})) {
        const std::complex<double> law = std::complex<double>(fit.kNPerMm, fit.lossNPerMm) +
                                         fit.bNsAlphaPerMm *
                                             std::pow(hzToRadPerS(p.frequencyHz), fit.alpha) *
                                             std::polar(1.0, fit.alpha * kPi / 2);
        EXPECT_LT(std::abs(p.kStarNPerMm - law) / std::abs(law), 1e-3) << p.frequencyHz << " Hz";
    }
}

INSTANTIATE_TEST_SUITE_P(Laws, KelvinVoigtWithFriction,
                         ::testing::Values(KvCase{700.0, 40.0, 45.0, 0.3},
                                           KvCase{400.0, 25.0, 12.0, 0.55},
                                           KvCase{1500.0, 120.0, 150.0, 0.12},
                                           KvCase{250.0, 8.0, 3.0, 0.85}));

TEST(KelvinVoigt, ApplyingALawWithoutLossSaysWhatToDo) {
    const KelvinVoigtFit pure = fitFractionalKelvinVoigt(kvPoints({700.0, 0.0, 45.0, 0.3}, 0.5));
    try {
        applyKelvinVoigtFit(test::defaultRubber(), pure);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("friction"), std::string::npos) << e.what();
    }
}

TEST(KelvinVoigt, RefusesPointsAtSeveralAmplitudes) {
    auto pts = kvPoints({700.0, 40.0, 45.0, 0.3}, 0.5);
    pts.back().amplitudeMm = 1.0;
    EXPECT_THROW(fitFractionalKelvinVoigt(pts, KelvinVoigtForm::WithFriction), InputError);
    EXPECT_THROW(fitFractionalKelvinVoigt({pts.front()}, KelvinVoigtForm::Pure), InputError);
}

// Recovery end to end: loops simulated from a fractional-kv design at one amplitude and
// five frequencies with 1 % noise, imported, fitted by eq 4.9 with friction and applied:
// the spring-pot comes back within a few per cent.
TEST(KelvinVoigt, RecoversTheSpringPotOfAFractionalKvDesignFromNoisyLoops) {
    DirectionDesign truth = test::defaultRubber();
    truth.routine = Routine::FractionalKelvinVoigt;
    const CalibrationResult t = calibrate(truth);
    ASSERT_TRUE(t.ok());
    SyntheticLoopSpec s;
    s.amplitudesMm = {truth.calibration.amplitudeMm};
    s.frequenciesHz = {0.1, 1.0, 5.0, 15.0, 40.0};
    s.noise = 0.01;
    const MeasuredData data = importMeasured(synthesizeLoopCsv(truth, s), "kv.csv");
    const KelvinVoigtFit fit =
        fitFractionalKelvinVoigt(stiffnessPoints({data}), KelvinVoigtForm::WithFriction);
    EXPECT_EQ(fit.points, 5);
    const DirectionDesign back = applyKelvinVoigtFit(truth, fit);
    const CalibrationResult r = calibrate(back);
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(r.parameters.springPot.alpha, t.parameters.springPot.alpha, 0.03);
    EXPECT_TRUE(
        relNear(r.parameters.springPot.bNsAlphaPerMm, t.parameters.springPot.bNsAlphaPerMm, 0.1));
    EXPECT_TRUE(relNear(back.calibration.kDynNPerMm, truth.calibration.kDynNPerMm, 0.02));
    EXPECT_NEAR(back.calibration.phaseDynDeg, truth.calibration.phaseDynDeg, 0.3);
}

// The deviation table of a fractional-kv design against its own simulated loops: the
// model response (simulatePeriodic) carries the spring-pot, so the design matches itself
// (before the fix the spring-pot was missing and K_dyn came out 20 % low at 15 Hz).
TEST(KelvinVoigt, AFractionalKvDesignMatchesItsOwnLoopsInTheDeviationTable) {
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::FractionalKelvinVoigt;
    SyntheticLoopSpec s;
    s.noise = 0.0;
    const MeasuredData data = importMeasured(synthesizeLoopCsv(d, s), "own.csv");
    const DeviationTable t = compareWithMeasured(d, {data});
    ASSERT_EQ(t.rows.size(), 6u);
    for (const DeviationRow& r : t.rows) {
        EXPECT_LT(std::abs(r.kDynDeviationPct), 0.5) << r.test;
        EXPECT_LT(std::abs(r.lossDifferenceDeg), 0.3) << r.test;
    }
}
