#include "bushing/ui/evaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "bushing/core/support/units.hpp"
#include "bushing/ui/input_catalog.hpp"

#include "bushing/core/design/design.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/measured/synthetic.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::relativeError;

core::DirectionDesign defaultRubber() {
    return core::defaultDesign().directions.at(core::Direction::X);
}

bool findInputKey(const std::string& key) {
    return findInput(key) != nullptr;
}

void expectAllFinite(const std::vector<double>& v, const std::string& what) {
    for (double x : v) {
        if (!std::isfinite(x)) {
            ADD_FAILURE() << what << ": non-finite value";
            return;
        }
    }
}

// Every number a plot or an export would take from the evaluation is finite.
void expectFinite(const Evaluation& e, const std::string& what) {
    for (const core::LoopResult& l : e.loops) expectAllFinite(l.forceN, what + " loop");
    for (const core::LoopResult& l : e.curves.loops) expectAllFinite(l.forceN, what + " loop");
    for (const auto& s : e.curves.sweeps)
        for (const core::SweepPoint& p : s)
            if (!std::isfinite(p.kDynNPerMm) || !std::isfinite(p.lossAngleDeg))
                ADD_FAILURE() << what << ": non-finite sweep";
    for (const AmplitudeSweep& a : e.amplitudeSweeps) {
        expectAllFinite(a.kDynNPerMm, what + " amplitude");
        expectAllFinite(a.lossAngleDeg, what + " amplitude");
    }
    expectAllFinite(e.staticCurve.elasticForceN, what + " static");
    expectAllFinite(e.staticCurve.displacementMm, what + " static");
    expectAllFinite(e.staticCurve.backboneForceN, what + " backbone");
    const bool hasCurves = !e.loops.empty();
    EXPECT_TRUE(e.ok() || !hasCurves) << what;
}

TEST(Evaluation, PlotOptionsChooseTheLoopsAndSweepsAndTheLoopAtX0HitsKDyn) {
    const core::DirectionDesign d = defaultRubber();
    const Evaluation e = evaluate(d);
    ASSERT_TRUE(e.ok());
    ASSERT_EQ(e.curves.loops.size(), 4u);
    ASSERT_EQ(e.curves.sweeps.size(), 4u);
    const double amplitudes[] = {0.2, 0.5, 1.0, 1.5};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(e.curves.loops[i].amplitudeMm, amplitudes[i]);
        EXPECT_EQ(e.curves.loops[i].frequencyHz, d.calibration.frequencyHz);  // default f_cal
    }
    // 0.5 mm at f_cal is the calibration point of the exact routine.
    EXPECT_LT(relativeError(e.curves.loops[1].harmonic.kDynNPerMm, d.calibration.kDynNPerMm), 1e-3);
    EXPECT_FALSE(e.compare.has_value());

    PlotOptions o;
    o.amplitudesMm = {0.3, -1.0, 2.0};  // non-positive amplitudes are skipped
    o.loopFrequencyHz = 40.0;
    o.compareRoutine = core::Routine::QsPhase;
    const Evaluation f = evaluate(d, 1, o);
    ASSERT_EQ(f.curves.loops.size(), 2u);
    EXPECT_EQ(f.curves.loops[0].frequencyHz, 40.0);
    EXPECT_EQ(f.curves.loops[1].amplitudeMm, 2.0);
    ASSERT_TRUE(f.compare.has_value());
    EXPECT_EQ(f.compare->routine, core::Routine::QsPhase);
    EXPECT_EQ(f.compare->loops.size(), 2u);
    EXPECT_NE(f.compare->loops[0].harmonic.kDynNPerMm, f.curves.loops[0].harmonic.kDynNPerMm);
}

TEST(Evaluation, LoopPointsAreTheCalibrationPointAndItsAmplitudeNeighbours) {
    const core::CalibrationInputs c;
    const auto p = loopPoints(c);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p[kQsLoopIndex].frequencyHz, c.qsFrequencyHz);
    EXPECT_EQ(p[kQsLoopIndex].amplitudeMm, c.amplitudeMm);
    EXPECT_EQ(p[kCalLoopIndex].frequencyHz, c.frequencyHz);
    EXPECT_EQ(p[kCalLoopIndex].amplitudeMm, c.amplitudeMm);
    EXPECT_EQ(p[1].amplitudeMm, 0.5 * c.amplitudeMm);
    EXPECT_EQ(p[3].amplitudeMm, 2.0 * c.amplitudeMm);
}

// The exact routine's loops reproduce all four calibration numbers (thesis Table 4.4
// inputs), and the frequency-domain sweep agrees with them at f_qs and f_cal.
TEST(Evaluation, DefaultDesignReproducesItsCalibrationPoint) {
    const core::DirectionDesign d = defaultRubber();
    const Evaluation e = evaluate(d, 7);
    ASSERT_TRUE(e.ok());
    EXPECT_EQ(e.sequence, 7u);
    ASSERT_EQ(e.loops.size(), 4u);
    for (const core::LoopResult& l : e.loops) {
        EXPECT_EQ(l.displacementMm.size(), static_cast<std::size_t>(kLoopPointsPerCycle) + 1);
        EXPECT_LT(l.closureErrorN, 1e-6 * l.peakForceN);
    }
    const auto& qs = e.loops[kQsLoopIndex].harmonic;
    const auto& cal = e.loops[kCalLoopIndex].harmonic;
    EXPECT_LT(relativeError(qs.kDynNPerMm, d.calibration.kQsNPerMm), 1e-3);
    EXPECT_NEAR(qs.lossAngleDeg, d.calibration.phaseQsDeg, 0.01);
    EXPECT_LT(relativeError(cal.kDynNPerMm, d.calibration.kDynNPerMm), 1e-3);
    EXPECT_NEAR(cal.lossAngleDeg, d.calibration.phaseDynDeg, 0.01);

    // 0.1-100 Hz widened to f_qs = 0.03 Hz, with f_qs and f_cal as exact samples.
    ASSERT_GE(e.sweep.size(), static_cast<std::size_t>(kSweepPoints));
    EXPECT_NEAR(e.sweep.front().frequencyHz, d.calibration.qsFrequencyHz, 1e-12);
    EXPECT_NEAR(e.sweep.back().frequencyHz, 100.0, 1e-9);
    EXPECT_TRUE(std::any_of(e.sweep.begin(), e.sweep.end(), [&](const core::SweepPoint& p) {
        return p.frequencyHz == d.calibration.frequencyHz;
    }));
    // Stiffness rises with frequency (a positive viscous law).
    for (std::size_t i = 1; i < e.sweep.size(); ++i)
        EXPECT_GT(e.sweep[i].kDynNPerMm, e.sweep[i - 1].kDynNPerMm);
}

TEST(Evaluation, ElasticCurveIsOddWithSlopeKAtZeroAndCappedAtKmax) {
    const core::DirectionDesign d = defaultRubber();
    const Evaluation e = evaluate(d);
    const StaticCurveData& c = e.staticCurve;
    ASSERT_EQ(c.displacementMm.size(), c.elasticForceN.size());
    ASSERT_GT(c.displacementMm.size(), 100u);
    const std::size_t n = c.elasticForceN.size();
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_NEAR(c.elasticForceN[i], -c.elasticForceN[n - 1 - i], 1e-9);
    const auto mid = n / 2;
    EXPECT_DOUBLE_EQ(c.displacementMm[mid], 0.0);
    const auto slope = [&](std::size_t i) {
        return (c.elasticForceN[i + 1] - c.elasticForceN[i]) /
               (c.displacementMm[i + 1] - c.displacementMm[i]);
    };
    EXPECT_NEAR(slope(mid), d.elastic.kNPerMm, 1e-9 * d.elastic.kNPerMm);  // x <= x1: linear
    // The plot reaches past the cap, where the slope is Kmax.
    ASSERT_TRUE(std::isfinite(c.capStartMm));
    EXPECT_GT(c.displacementMm.back(), c.capStartMm);
    EXPECT_NEAR(slope(n - 2), d.elastic.kmaxNPerMm, 1e-6 * d.elastic.kmaxNPerMm);
    EXPECT_DOUBLE_EQ(c.displacementMm.back(), staticCurveRangeMm(d));
}

// Backbone = elastic + Berg's virgin curve (eqs 4.2/4.3 from (0, 0)): at x2 the friction
// force is half of Ffmax, and far out it approaches Ffmax.
TEST(Evaluation, BackboneAddsBergsVirginCurve) {
    const Evaluation e = evaluate(defaultRubber());
    ASSERT_TRUE(e.ok());
    const StaticCurveData& c = e.staticCurve;
    ASSERT_EQ(c.backboneForceN.size(), c.displacementMm.size());
    const core::FrictionParameters& f = e.calibration.parameters.friction;
    for (std::size_t i = 0; i < c.displacementMm.size(); ++i) {
        const double x = c.displacementMm[i];
        const double friction = c.backboneForceN[i] - c.elasticForceN[i];
        EXPECT_NEAR(friction, f.ffmaxN * x / (f.x2Mm + std::abs(x)), 1e-9 * f.ffmaxN) << x;
    }
}

// Equivalent-linear amplitude sweeps agree with the time-domain loops at x0.
TEST(Evaluation, AmplitudeSweepsPassThroughTheCalibrationLoops) {
    const core::DirectionDesign d = defaultRubber();
    const Evaluation e = evaluate(d);
    ASSERT_TRUE(e.ok());
    ASSERT_EQ(e.amplitudeSweeps.size(), 2u);
    EXPECT_EQ(e.amplitudeSweeps[0].frequencyHz, d.calibration.qsFrequencyHz);
    EXPECT_EQ(e.amplitudeSweeps[1].frequencyHz, d.calibration.frequencyHz);
    const auto [lo, hi] = amplitudeRangeMm(d.calibration);
    EXPECT_LT(lo, d.calibration.amplitudeMm);
    EXPECT_GT(hi, 2.0 * d.calibration.amplitudeMm);
    for (std::size_t k = 0; k < 2; ++k) {
        const AmplitudeSweep& s = e.amplitudeSweeps[k];
        ASSERT_EQ(s.amplitudeMm.size(), static_cast<std::size_t>(kAmplitudePoints));
        EXPECT_NEAR(s.amplitudeMm.front(), lo, 1e-12);
        EXPECT_NEAR(s.amplitudeMm.back(), hi, 1e-9);
        // interpolate at x0 (log-spaced samples) and compare with the loop
        const core::HarmonicResult& loop = e.loops[k == 0 ? kQsLoopIndex : kCalLoopIndex].harmonic;
        const std::size_t j =
            static_cast<std::size_t>(std::lower_bound(s.amplitudeMm.begin(), s.amplitudeMm.end(),
                                                      d.calibration.amplitudeMm) -
                                     s.amplitudeMm.begin());
        ASSERT_GT(j, 0u);
        const double t = std::log(d.calibration.amplitudeMm / s.amplitudeMm[j - 1]) /
                         std::log(s.amplitudeMm[j] / s.amplitudeMm[j - 1]);
        const double kAtX0 = s.kDynNPerMm[j - 1] + t * (s.kDynNPerMm[j] - s.kDynNPerMm[j - 1]);
        EXPECT_LT(relativeError(kAtX0, loop.kDynNPerMm), 5e-3) << k;
    }
    // Friction softens the bushing with amplitude (below the elastic hardening at x1).
    const AmplitudeSweep& cal = e.amplitudeSweeps[1];
    EXPECT_GT(cal.kDynNPerMm.front(), cal.kDynNPerMm[kAmplitudePoints / 2]);
}

TEST(Evaluation, PhiDynBelowPhiQsIsAnErrorNamingBothAndNoModelCurves) {
    core::DirectionDesign d = defaultRubber();
    d.calibration.phaseDynDeg = 3.0;  // phi_qs = 4
    const Evaluation e = evaluate(d);
    EXPECT_FALSE(e.ok());
    bool named = false;
    for (const core::Issue& i : e.calibration.issues) {
        if (i.severity != core::Severity::Error) continue;
        const bool dyn = std::find(i.inputs.begin(), i.inputs.end(), "calibration.phase_dyn_deg") !=
                         i.inputs.end();
        const bool qs = std::find(i.inputs.begin(), i.inputs.end(), "calibration.phase_qs_deg") !=
                        i.inputs.end();
        named = named || (dyn && qs);
    }
    EXPECT_TRUE(named);
    EXPECT_TRUE(e.loops.empty());
    EXPECT_TRUE(e.sweep.empty());
    EXPECT_TRUE(e.amplitudeSweeps.empty());
    EXPECT_TRUE(e.staticCurve.backboneForceN.empty());
    EXPECT_FALSE(e.staticCurve.elasticForceN.empty());  // the elastic curve needs no calibration
}

// The model at measured tests runs with the evaluation (off the GUI thread). Data made by
// the design's own model: the model's loop at each test has the test's peak force and
// first harmonic, the deviation table is ~0, and the measured |K*| at (x0, f_cal) is the
// design's K_dyn input. Without a model there is nothing at the tests and the table says why.
TEST(Evaluation, TheModelAtMeasuredTestsComesWithItAndReproducesItsOwnData) {
    core::DirectionDesign d = defaultRubber();
    core::SyntheticLoopSpec spec;
    spec.amplitudesMm = {d.calibration.amplitudeMm, 1.0};
    spec.frequenciesHz = {d.calibration.frequencyHz};
    spec.noise = 0.002;
    const auto data = std::make_shared<const core::MeasuredData>(
        core::importMeasured(core::synthesizeLoopCsv(d, spec), "synthetic.csv"));
    ASSERT_EQ(data->loops.size(), 2u);
    PlotOptions o;
    o.measured = {data};
    const Evaluation e = evaluate(d, 0, o);
    ASSERT_TRUE(e.ok());
    ASSERT_EQ(e.measured.size(), 1u);
    EXPECT_EQ(e.measured[0].data, data);  // shared, not copied
    ASSERT_EQ(e.measured[0].loops.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const core::MeasuredLoop& l = data->loops[i];
        const core::ModelLoopResponse& m = e.measured[0].loops[i];
        ASSERT_EQ(m.periodForceN.size(), l.periodDisplacementMm.size());
        double peak = 0.0;
        for (double f : m.periodForceN) peak = std::max(peak, std::abs(f));
        EXPECT_LT(relativeError(peak, l.peakForceN), 0.02) << i;
        EXPECT_LT(relativeError(m.harmonic.kDynNPerMm, l.harmonic.kDynNPerMm), 0.01) << i;
    }
    ASSERT_TRUE(e.deviation.has_value());
    ASSERT_EQ(e.deviation->rows.size(), 2u);
    for (const core::DeviationRow& r : e.deviation->rows) {
        EXPECT_LT(std::abs(r.kDynDeviationPct), 1.0) << r.test;
        EXPECT_LT(std::abs(r.lossDifferenceDeg), 0.3) << r.test;
    }
    const core::DeviationRow& cal =
        e.deviation->rows[0].amplitudeMm < e.deviation->rows[1].amplitudeMm ? e.deviation->rows[0]
                                                                            : e.deviation->rows[1];
    EXPECT_LT(relativeError(cal.measuredKDynNPerMm, d.calibration.kDynNPerMm), 0.01);

    d.calibration.phaseDynDeg = 3.0;  // below phi_qs: no model
    const Evaluation bad = evaluate(d, 0, o);
    ASSERT_FALSE(bad.ok());
    EXPECT_TRUE(bad.measured.empty());
    EXPECT_FALSE(bad.deviation.has_value());
    EXPECT_FALSE(bad.deviationError.empty());
    // no data: no table and no message
    const Evaluation none = evaluate(defaultRubber());
    EXPECT_FALSE(none.deviation.has_value());
    EXPECT_TRUE(none.deviationError.empty());
}

// The other directions' findings are made by the evaluation when asked, named after their
// direction: an error of z names z's inputs, a direction not modelled is a warning.
TEST(Evaluation, OtherDirectionsAreValidatedWhenAskedAndNamed) {
    const core::DirectionDesign d = defaultRubber();
    EXPECT_FALSE(evaluate(d).otherDirectionIssues.has_value());  // not asked
    core::DirectionDesign z = d;
    z.calibration.phaseDynDeg = 3.0;  // below phi_qs
    PlotOptions o;
    o.otherDirections = std::vector<core::OtherDirection>{
        {core::Direction::Z, z}, {core::Direction::Y, d}, {core::Direction::Ry, std::nullopt}};
    const Evaluation e = evaluate(d, 0, o);
    EXPECT_TRUE(e.ok());  // the direction shown is not affected
    ASSERT_TRUE(e.otherDirectionIssues.has_value());
    const std::vector<core::Issue>& issues = *e.otherDirectionIssues;
    ASSERT_GE(issues.size(), 2u);
    bool zNamed = false;
    for (const core::Issue& i : issues) {
        EXPECT_FALSE(i.severity == core::Severity::Error && i.message.rfind("direction y", 0) == 0)
            << i.message;
        if (i.message.rfind("direction z: ", 0) != 0) continue;
        for (const std::string& k : i.inputs) EXPECT_EQ(k.rfind("directions.z.", 0), 0u) << k;
        zNamed = zNamed || (i.severity == core::Severity::Error &&
                            std::find(i.inputs.begin(), i.inputs.end(),
                                      "directions.z.calibration.phase_dyn_deg") != i.inputs.end());
    }
    EXPECT_TRUE(zNamed);
    EXPECT_EQ(issues.back().severity, core::Severity::Warning);
    EXPECT_EQ(issues.back().message.rfind("direction ry is not modelled", 0), 0u)
        << issues.back().message;
}

TEST(Evaluation, TargetsFollowTheRoutineInputs) {
    core::DirectionDesign d = defaultRubber();
    auto t = calibrationTargets(d);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].frequencyHz, d.calibration.qsFrequencyHz);
    EXPECT_EQ(t[0].kDynNPerMm, d.calibration.kQsNPerMm);
    EXPECT_EQ(t[1].lossAngleDeg, d.calibration.phaseDynDeg);
    d.routine = core::Routine::Kmax;  // no quasi-static inputs
    t = calibrationTargets(d);
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].frequencyHz, d.calibration.frequencyHz);
    d.routine = core::Routine::Original;  // K_qs but not phi_qs
    t = calibrationTargets(d);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].kDynNPerMm, d.calibration.kQsNPerMm);
    EXPECT_TRUE(std::isnan(t[0].lossAngleDeg));
}

// Issue 3: the frequency axes span exactly 0.1-100 Hz, widened only for f_qs, f_cal and
// (hydro) the loss-angle peak.
TEST(Evaluation, FrequencyRangeIsPointOneToOneHundredHzWidenedOnlyForTheInputs) {
    core::CalibrationInputs c;
    c.qsFrequencyHz = 0.5;
    c.frequencyHz = 15.0;
    EXPECT_EQ(sweepRangeHz(c), std::make_pair(0.1, 100.0));
    c.qsFrequencyHz = 0.03;
    EXPECT_EQ(sweepRangeHz(c), std::make_pair(0.03, 100.0));
    c.frequencyHz = 150.0;
    EXPECT_EQ(sweepRangeHz(c), std::make_pair(0.03, 150.0));
    c.frequencyHz = std::numeric_limits<double>::quiet_NaN();  // nonsense does not widen
    EXPECT_EQ(sweepRangeHz(c), std::make_pair(0.03, 100.0));
    core::DirectionDesign h;
    h.type = core::BushingType::Hydro;
    EXPECT_EQ(sweepRangeHz(h), std::make_pair(0.1, 100.0));
    h.hydro.peakFrequencyHz = 160.0;
    h.hydro.kHighNPerMm = 2000.0;
    EXPECT_EQ(sweepRangeHz(h), std::make_pair(0.1, 160.0));
    core::DirectionDesign rubber = defaultRubber();
    rubber.calibration.qsFrequencyHz = 0.2;
    const Evaluation e = evaluate(rubber);
    ASSERT_TRUE(e.ok());
    EXPECT_EQ(e.frequencyRangeHz, std::make_pair(0.1, 100.0));
    for (const auto& sweep : e.curves.sweeps) {
        EXPECT_DOUBLE_EQ(sweep.front().frequencyHz, 0.1);
        EXPECT_DOUBLE_EQ(sweep.back().frequencyHz, 100.0);
    }
}

core::DirectionDesign linearDirection(bool byLossAngle) {
    core::DirectionDesign d;
    d.type = core::BushingType::Linear;
    d.linear.kNPerMm = 1500.0;
    d.linear.byLossAngle = byLossAngle;
    d.linear.lossAngleDeg = 7.0;
    d.linear.frequencyHz = 20.0;
    d.linear.cNsPerMm = 0.9;
    return d;
}

// Physical check of a linear direction: every loop is an ellipse F = k x + c x', so its
// in-phase stiffness is k and its loss angle at the loss-angle frequency is the input;
// |K*| = k / cos(delta). The stiffness curve rises as sqrt(k^2 + (w c)^2).
TEST(Evaluation, LinearDirectionLoopIsAnEllipseWithTheInputStiffnessAndLossAngle) {
    const core::DirectionDesign d = linearDirection(true);
    PlotOptions o;
    o.direction = core::Direction::Rx;
    const Evaluation e = evaluate(d, 1, o);
    ASSERT_TRUE(e.ok());
    EXPECT_TRUE(e.units.rotational);
    EXPECT_EQ(e.units.stiffness, "N*mm/deg");
    EXPECT_EQ(e.titles.force, "Torque T [N\u00b7mm]");
    EXPECT_EQ(e.titles.displacementUnit, "deg");
    EXPECT_EQ(evaluate(d).titles.force, "Force F [N]");  // x: translational
    ASSERT_EQ(e.loops.size(), 4u);
    const core::LoopResult& loop = e.loops[kCalLoopIndex];
    EXPECT_DOUBLE_EQ(loop.frequencyHz, d.linear.frequencyHz);
    const double delta = core::degToRad(d.linear.lossAngleDeg);
    EXPECT_LT(relativeError(loop.harmonic.kDynNPerMm, d.linear.kNPerMm / std::cos(delta)), 1e-3);
    EXPECT_NEAR(loop.harmonic.lossAngleDeg, d.linear.lossAngleDeg, 0.01);
    // Ellipse: every sample satisfies F = k x + c v with v = x0 w cos(w t).
    const double w = core::hzToRadPerS(loop.frequencyHz);
    const double c = d.linear.dampingNsPerMm();
    double worst = 0.0;
    for (std::size_t i = 0; i < loop.timeS.size(); ++i) {
        const double v = loop.amplitudeMm * w * std::cos(w * loop.timeS[i]);
        worst = std::max(
            worst, std::abs(loop.forceN[i] - (d.linear.kNPerMm * loop.displacementMm[i] + c * v)));
    }
    EXPECT_LT(worst, 0.01 * loop.peakForceN);
    // The plotted targets sit on the curves.
    const std::vector<CalibrationTarget> t = calibrationTargets(d);
    ASSERT_EQ(t.size(), 1u);
    EXPECT_NEAR(t[0].lossAngleDeg, d.linear.lossAngleDeg, 1e-9);
    const auto& sweep = e.curves.sweeps.front();
    const auto at = std::find_if(sweep.begin(), sweep.end(), [&](const core::SweepPoint& p) {
        return p.frequencyHz == d.linear.frequencyHz;
    });
    ASSERT_NE(at, sweep.end());
    EXPECT_NEAR(at->lossAngleDeg, d.linear.lossAngleDeg, 1e-6);
    EXPECT_LT(relativeError(at->kDynNPerMm, t[0].kDynNPerMm), 1e-9);
    // Amplitude independent; a straight static spring.
    const AmplitudeSweep& a = e.amplitudeSweeps.back();
    EXPECT_DOUBLE_EQ(a.frequencyHz, d.linear.frequencyHz);
    EXPECT_LT(relativeError(a.kDynNPerMm.front(), a.kDynNPerMm.back()), 1e-9);
    EXPECT_FALSE(e.staticCurve.rubber);
    const StaticCurveData& sc = e.staticCurve;
    EXPECT_NEAR(sc.elasticForceN.back() / sc.displacementMm.back(), d.linear.kNPerMm, 1e-9);
    EXPECT_TRUE(sc.backboneForceN.empty());
    // Damping entered as c: the same physics.
    const Evaluation byC = evaluate(linearDirection(false));
    ASSERT_TRUE(byC.ok());
    const core::HarmonicResult& h = byC.loops[kCalLoopIndex].harmonic;
    EXPECT_NEAR(std::tan(core::degToRad(h.lossAngleDeg)), core::hzToRadPerS(20.0) * 0.9 / 1500.0,
                1e-4);
}

// A hydro direction: the plotted loss angle peaks at the input peak frequency (within
// 1 %) with the input peak angle (0.2 deg), the stiffness rises from k_static towards
// k_high, and the peak is the marked target.
TEST(Evaluation, HydroLossAnglePeaksAtTheInputPeakFrequency) {
    for (double peakHz : {8.0, 12.0, 30.0}) {
        core::DirectionDesign d;
        d.type = core::BushingType::Hydro;
        d.hydro.peakFrequencyHz = peakHz;
        const Evaluation e = evaluate(d);
        ASSERT_TRUE(e.ok()) << peakHz;
        for (const auto& sweep : e.curves.sweeps) {
            const auto peak = std::max_element(
                sweep.begin(), sweep.end(),
                [](const auto& a, const auto& b) { return a.lossAngleDeg < b.lossAngleDeg; });
            EXPECT_LT(relativeError(peak->frequencyHz, peakHz), 0.01) << peakHz;
            EXPECT_NEAR(peak->lossAngleDeg, d.hydro.peakLossAngleDeg, 0.2) << peakHz;
            EXPECT_LT(relativeError(sweep.front().kDynNPerMm, d.hydro.kStaticNPerMm), 0.05);
            // The stiffness rise: past the peak the column locks and |K*| nears k_high
            // (a lightly damped track overshoots it just above the peak).
            const auto stiffest = std::max_element(
                sweep.begin(), sweep.end(),
                [](const auto& a, const auto& b) { return a.kDynNPerMm < b.kDynNPerMm; });
            EXPECT_GT(stiffest->kDynNPerMm, 0.9 * d.hydro.kHighNPerMm);
            EXPECT_GT(stiffest->frequencyHz, peakHz);
            EXPECT_GT(sweep.back().kDynNPerMm, 2.0 * d.hydro.kStaticNPerMm);
        }
        const std::vector<CalibrationTarget> t = calibrationTargets(d);
        ASSERT_EQ(t.size(), 1u);
        EXPECT_EQ(t[0].frequencyHz, peakHz);
        EXPECT_EQ(t[0].lossAngleDeg, d.hydro.peakLossAngleDeg);
        EXPECT_TRUE(std::isnan(t[0].kDynNPerMm));
        EXPECT_DOUBLE_EQ(e.amplitudeSweeps.back().frequencyHz, peakHz);
    }
}

// The validity issues of linear and hydro directions name the inputs the panel shows.
TEST(Evaluation, LinearAndHydroIssuesNameCatalogueInputs) {
    core::DirectionDesign l = linearDirection(true);
    l.linear.kNPerMm = -5.0;
    core::DirectionDesign h;
    h.type = core::BushingType::Hydro;
    h.hydro.kHighNPerMm = 300.0;  // below k_static
    for (const core::DirectionDesign& d : {l, h}) {
        const Evaluation e = evaluate(d);
        EXPECT_FALSE(e.ok());
        bool named = false;
        for (const core::Issue& i : e.calibration.issues)
            for (const std::string& k : i.inputs) named = named || findInputKey(k);
        EXPECT_TRUE(named);
        EXPECT_TRUE(e.loops.empty());
    }
}

// Extreme inputs never put a NaN or an infinity into a curve: an error instead.
TEST(Evaluation, ExtremeInputsGiveAnErrorNotANonFiniteCurve) {
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(),
                          1e300,
                          1e-300,
                          0.0,
                          -3.0};
    const std::vector<std::pair<core::BushingType, std::vector<std::string>>> cases = {
        {core::BushingType::Rubber,
         {"calibration.frequency_hz", "calibration.qs_frequency_hz", "calibration.amplitude",
          "calibration.k_qs", "calibration.phase_qs_deg", "calibration.k_dyn",
          "calibration.phase_dyn_deg", "elastic.k", "elastic.x1", "elastic.x2", "elastic.c1",
          "elastic.c2", "elastic.kmax"}},
        {core::BushingType::Linear, {"linear.k", "linear.loss_angle_deg", "linear.frequency_hz"}},
        {core::BushingType::Hydro,
         {"hydro.k_static", "hydro.peak_frequency_hz", "hydro.peak_loss_angle_deg",
          "hydro.k_high"}},
    };
    for (const auto& [type, keys] : cases) {
        for (const std::string& key : keys) {
            for (double v : bad) {
                core::DirectionDesign d =
                    type == core::BushingType::Rubber ? defaultRubber() : core::DirectionDesign{};
                d.type = type;
                d.linear.byLossAngle = true;
                setInputValue(d, key, v);
                const Evaluation e = evaluate(d);
                expectFinite(e, key + " = " + std::to_string(v));
                if (!std::isfinite(v)) {
                    EXPECT_FALSE(e.ok()) << key << " = " << v;
                }
            }
        }
    }
}

class EvaluationPerRoutine : public ::testing::TestWithParam<core::Routine> {};

// Every routine calibrates the default design and hits the dynamic point it is given.
TEST_P(EvaluationPerRoutine, HitsTheDynamicPoint) {
    core::DirectionDesign d = defaultRubber();
    d.routine = GetParam();
    const Evaluation e = evaluate(d);
    ASSERT_TRUE(e.ok()) << core::routineName(d.routine);
    const auto& cal = e.loops[kCalLoopIndex].harmonic;
    EXPECT_LT(relativeError(cal.kDynNPerMm, d.calibration.kDynNPerMm), 5e-3);
    EXPECT_NEAR(cal.lossAngleDeg, d.calibration.phaseDynDeg, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Routines, EvaluationPerRoutine, ::testing::ValuesIn(core::allRoutines()),
                         [](const auto& routine) {
                             std::string n(core::routineName(routine.param));
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

}  // namespace
}  // namespace bushing::ui
