// Measured data as the way into the tool: every way a rig records a loop is read, a start
// design read off the data recovers a known bushing, the default fit of a rig file reaches
// the issue's figure judged from rest, standard errors behave as standard errors, and the
// fit never returns a degenerate friction element.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bushing/core/design/validity.hpp"
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/fit/start_design.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/measured/synthetic.hpp"
#include "bushing/core/model/berg_friction.hpp"
#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

namespace bushing::core {
namespace {

constexpr int kSamplesPerLoop = 200;

// x(phase): phase 0 at the centre rising, 0.25 the positive peak, 0.75 the negative peak.
double excitation(double phase, bool triangle, double a) {
    const double p = phase - std::floor(phase);
    if (!triangle) return a * std::sin(2.0 * kPi * p);
    if (p < 0.25) return 4.0 * a * p;
    if (p < 0.75) return a * (2.0 - 4.0 * p);
    return a * (4.0 * p - 4.0);
}

// The model driven from rest, recorded from `startLoops` for `lengthLoops` (200 samples a
// loop), written as a rig file.
std::string record(const Model& m, double periodS, double a, bool triangle, double startLoops,
                   double lengthLoops) {
    const int first = static_cast<int>(std::lround(startLoops * kSamplesPerLoop));
    const int count = static_cast<int>(std::lround(lengthLoops * kSamplesPerLoop));
    std::vector<double> t, x;
    for (int k = 0; k < first + count; ++k) {
        t.push_back(k * periodS / kSamplesPerLoop);
        x.push_back(excitation(static_cast<double>(k) / kSamplesPerLoop, triangle, a));
    }
    const std::vector<double> f = simulateHistory(m, t, x);
    std::ostringstream s;
    s.precision(12);
    s << "time_s,displacement_mm,force_n\n";
    for (int k = first; k < first + count; ++k)
        s << t[static_cast<std::size_t>(k)] - t[static_cast<std::size_t>(first)] << ","
          << x[static_cast<std::size_t>(k)] << "," << f[static_cast<std::size_t>(k)] << "\n";
    return s.str();
}

struct RecordForm {
    const char* name;
    double startLoops, lengthLoops;
};

class RecordFormTest : public ::testing::TestWithParam<bool> {};

// One steady loop, however the record cuts it, has the K_dyn and loss angle of the steady
// loop of a long record (crossings of the centre, run-in skipped).
TEST_P(RecordFormTest, EveryWayARigRecordsALoopGivesTheSteadyLoop) {
    const bool triangle = GetParam();
    const Model m(calibrate(test::defaultRubber()).parameters);
    const double a = 2.0, period = triangle ? 4.0 * a / (10.0 / 60.0) : 10.0;
    const MeasuredData ref = importMeasured(record(m, period, a, triangle, 0.0, 8.0), "ref.csv");
    ASSERT_EQ(ref.loops.size(), 1u);
    const HarmonicResult& h0 = ref.loops[0].harmonic;
    const RecordForm forms[] = {
        {"one loop from the negative peak", 3.75, 1.0},
        {"one loop from the positive peak", 3.25, 1.0},
        {"one loop from the centre", 3.0, 1.0},
        {"one loop from anywhere", 3.1, 1.0},
        {"part of a loop and a full one", 2.6, 1.6},
        {"one loop and its closing sample", 3.75, 1.005},
        {"several loops with a run-in from rest", 0.0, 4.0},
    };
    for (const RecordForm& f : forms) {
        SCOPED_TRACE(f.name);
        const MeasuredData d =
            importMeasured(record(m, period, a, triangle, f.startLoops, f.lengthLoops), "rig.csv");
        ASSERT_EQ(d.loops.size(), 1u);
        const MeasuredLoop& l = d.loops[0];
        EXPECT_EQ(l.shape, triangle ? LoopShape::Triangle : LoopShape::Sine);
        EXPECT_TRUE(test::relNear(l.frequencyHz, 1.0 / period, 0.01));
        EXPECT_TRUE(test::relNear(l.harmonic.kDynNPerMm, h0.kDynNPerMm, 0.01));
        EXPECT_NEAR(l.harmonic.lossAngleDeg, h0.lossAngleDeg, 0.2);
    }
}
INSTANTIATE_TEST_SUITE_P(TriangleAndSine, RecordFormTest, ::testing::Values(true, false));

// Less than one loop is refused, saying what is missing, and the message names the file once.
TEST(RecordForms, LessThanOneLoopIsRefusedWithWhatIsMissing) {
    const Model m(calibrate(test::defaultRubber()).parameters);
    const double a = 3.5, period = 84.0;
    for (double length : {0.5, 0.8, 0.97}) {
        SCOPED_TRACE(length);
        try {
            importMeasured(record(m, period, a, true, 3.75, length), "short.csv");
            ADD_FAILURE() << "a record of " << length << " loop was accepted";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("less than one complete cycle"), std::string::npos) << what;
            EXPECT_NE(what.find("record at least one whole loop"), std::string::npos) << what;
            EXPECT_EQ(what.find("short.csv"), what.rfind("short.csv")) << what;
        }
    }
}

// A quasi-static loop of a known bushing (the tool's own model: a recovery test) gives back
// its elastic curve and friction element in the start design.
class StartKindTest : public ::testing::TestWithParam<StartElastic> {};

// Each kind of curve the start reads off the loop: the table (the default here: the loop is
// quasi-static and the only test), the polynomial and the asymmetric polynomial (which on a
// symmetric bushing gives both sides alike).
TEST_P(StartKindTest, RecoversTheElasticCurveAndFrictionOfAKnownBushing) {
    DirectionDesign truth = test::defaultRubber();
    truth.elastic = {1500.0, 1.2, 2.2, 300.0, 2000.0, 20000.0};
    truth.calibration.kQsNPerMm = 2000.0;
    truth.calibration.kDynNPerMm = 2450.0;
    const CalibrationResult cal = calibrate(truth);
    ASSERT_TRUE(cal.ok());
    const Model m(cal.parameters);
    const double a = 3.0, period = 4.0 * a / (10.0 / 60.0);
    const MeasuredData d = importMeasured(record(m, period, a, true, 3.75, 1.0), "qs.csv");
    const StartDesign s = startDesignFromData({d}, {GetParam()});
    const ElasticKind want = GetParam() == StartElastic::Polynomial ? ElasticKind::Polynomial
                             : GetParam() == StartElastic::PolynomialAsymmetric
                                 ? ElasticKind::PolynomialAsymmetric
                                 : ElasticKind::Table;
    EXPECT_EQ(s.design.elastic.kind, want);
    EXPECT_FALSE(hasErrors(validate(s.design)));
    // the centre line holds the elastic curve plus the viscous network's storage stiffness
    // at the test's rate (the start design neglects viscous forces in a quasi-static loop)
    const double w = hzToRadPerS(1.0 / period);
    const double storage = m.equivalentStiffnessNPerMm(w, a).real() -
                           elasticFirstHarmonicNPerMm(ElasticCurve(truth.elastic), a) -
                           bergFirstHarmonicNPerMm(cal.parameters.friction, a).real();
    const ElasticCurve got(s.design.elastic), curve(truth.elastic);
    for (double u : {0.5, 1.5, 2.0, 2.5, 2.9, 3.0}) {
        SCOPED_TRACE(u);
        EXPECT_TRUE(test::relNear(got.forceN(u), curve.forceN(u) + storage * u, 0.02));
        EXPECT_TRUE(test::relNear(got.forceN(-u), curve.forceN(-u) - storage * u, 0.02));
    }
    // friction recovered through the calibration points read off the start model
    const CalibrationResult startCal = calibrate(s.design);
    ASSERT_TRUE(startCal.ok());
    EXPECT_TRUE(test::relNear(bergSteadyPeakForceN(startCal.parameters.friction, a),
                              bergSteadyPeakForceN(cal.parameters.friction, a), 0.1));
    // only a quasi-static test: the dynamic points are not informed and not freed
    const auto freed = [&](const std::string& k) {
        for (const FreeInput& f : s.free)
            if (f.key == k) return true;
        return false;
    };
    EXPECT_FALSE(freed("calibration.k_dyn"));
    EXPECT_FALSE(freed("calibration.phase_dyn_deg"));
    // the loop goes beyond the linear part: the polynomials free their hardening, a table
    // its side scales (and nothing it does not read)
    EXPECT_EQ(freed("elastic.c2"), want != ElasticKind::Table);
    EXPECT_EQ(freed("elastic.c2_neg"), want == ElasticKind::PolynomialAsymmetric);
    EXPECT_EQ(freed("elastic.scale_pos"), want == ElasticKind::Table);
    EXPECT_EQ(freed("elastic.scale_neg"), want == ElasticKind::Table);
    EXPECT_EQ(freed("elastic.k"), want != ElasticKind::Table);
    for (const FreeInput& f : s.free) EXPECT_TRUE(inputUsed(s.design, f.key)) << f.key;
    EXPECT_NE(std::find(s.notInformed.begin(), s.notInformed.end(), "calibration.k_dyn"),
              s.notInformed.end());
}
INSTANTIATE_TEST_SUITE_P(Kinds, StartKindTest,
                         ::testing::Values(StartElastic::Auto, StartElastic::Polynomial,
                                           StartElastic::PolynomialAsymmetric));

// The centre line of an asymmetric bushing's loop (soft towards x < 0, hardening late
// there): the table follows each side, and so does the asymmetric polynomial, which frees
// each side's hardening; the symmetric polynomial cannot.
TEST(StartDesign, AsymmetricCurveIsReadPerSide) {
    DirectionDesign truth = test::defaultRubber();
    truth.elastic = {1500.0, 1.2, 2.2, 300.0, 2000.0, 20000.0};
    truth.elastic.kind = ElasticKind::PolynomialAsymmetric;
    truth.elastic.x1NegMm = 2.0;
    truth.elastic.x2NegMm = 2.6;
    truth.elastic.c1NegNPerMm3 = 100.0;
    truth.elastic.c2NegNPerMm3 = 500.0;
    truth.elastic.kmaxNegNPerMm = 20000.0;
    truth.calibration.kQsNPerMm = 2000.0;
    truth.calibration.kDynNPerMm = 2450.0;
    const CalibrationResult cal = calibrate(truth);
    ASSERT_TRUE(cal.ok()) << (cal.issues.empty() ? "" : formatIssue(cal.issues.front()));
    const Model m(cal.parameters);
    const double a = 3.0, period = 4.0 * a / (10.0 / 60.0);
    const MeasuredData d = importMeasured(record(m, period, a, true, 3.75, 1.0), "qs.csv");
    const double w = hzToRadPerS(1.0 / period);
    const double storage = m.equivalentStiffnessNPerMm(w, a).real() -
                           elasticFirstHarmonicNPerMm(ElasticCurve(truth.elastic), a) -
                           bergFirstHarmonicNPerMm(cal.parameters.friction, a).real();
    const ElasticCurve curve(truth.elastic);
    auto worst = [&](const ElasticCurve& got) {
        double e = 0.0;
        for (double u : {1.0, 2.0, 2.5, 2.8, -1.0, -2.0, -2.5, -2.8})
            e = std::max(e, std::abs(got.forceN(u) / (curve.forceN(u) + storage * u) - 1.0));
        return e;
    };
    const StartDesign table = startDesignFromData({d});
    const StartDesign asym = startDesignFromData({d}, {StartElastic::PolynomialAsymmetric});
    const StartDesign sym = startDesignFromData({d}, {StartElastic::Polynomial});
    ASSERT_EQ(table.design.elastic.kind, ElasticKind::Table);
    ASSERT_EQ(asym.design.elastic.kind, ElasticKind::PolynomialAsymmetric);
    std::printf(
        "asymmetric curve: worst relative force error table %.4f, asymmetric %.4f, "
        "symmetric %.4f\n",
        worst(ElasticCurve(table.design.elastic)), worst(ElasticCurve(asym.design.elastic)),
        worst(ElasticCurve(sym.design.elastic)));
    EXPECT_LT(worst(ElasticCurve(table.design.elastic)), 0.02);
    EXPECT_LT(worst(ElasticCurve(asym.design.elastic)), 0.03);
    EXPECT_GT(worst(ElasticCurve(sym.design.elastic)), 0.05);
    const auto freed = [&](const StartDesign& s, const std::string& k) {
        return std::any_of(s.free.begin(), s.free.end(),
                           [&](const FreeInput& f) { return f.key == k; });
    };
    EXPECT_TRUE(freed(asym, "elastic.c1_neg"));
    EXPECT_TRUE(freed(asym, "elastic.kmax_neg"));
    EXPECT_TRUE(freed(asym, "elastic.c2"));
}

// A bushing whose static curve is a table (the tool's own model, so a perfect answer
// exists): its quasi-static loop read and fitted with no option keeps a table and follows
// the loop to a small fraction of the polynomial's error, and the correction to the loop is
// a fixed point of the true design on its own noise-free loop.
TEST(StartDesign, TableBushingsLoopIsFittedWithATable) {
    DirectionDesign truth = test::defaultRubber();
    ElasticParameters poly{1500.0, 1.2, 2.2, 300.0, 2000.0, 20000.0};
    poly.kind = ElasticKind::PolynomialAsymmetric;
    poly.x1NegMm = 2.0;
    poly.x2NegMm = 2.6;
    poly.c1NegNPerMm3 = 100.0;
    poly.c2NegNPerMm3 = 500.0;
    const ElasticCurve sampled(poly);
    truth.elastic.kind = ElasticKind::Table;
    for (int i = -16; i <= 16; ++i)
        truth.elastic.table.push_back({0.25 * i, 40.0 + sampled.forceN(0.25 * i)});  // preload
    truth.calibration.kQsNPerMm = 2000.0;
    truth.calibration.kDynNPerMm = 2450.0;
    const CalibrationResult cal = calibrate(truth);
    ASSERT_TRUE(cal.ok()) << (cal.issues.empty() ? "" : formatIssue(cal.issues.front()));
    const Model m(cal.parameters);
    const double a = 3.0, period = 4.0 * a / (10.0 / 60.0);
    const std::vector<MeasuredData> data = {
        importMeasured(record(m, period, a, true, 3.75, 1.0), "qs.csv")};
    const MeasuredLoop& loop = data[0].loops.at(0);

    // (the steady loop the objective weighs is the model's at the reconstructed excitation,
    // whose smoothed turning points leave the true design 0.47 % here: the correction moves
    // the table towards that objective's optimum, not onto the truth)
    const StartDesign s = startDesignFromData(data);
    ASSERT_EQ(s.design.elastic.kind, ElasticKind::Table);
    const FitProblem problem = s.problem();
    const double truthObjective = fitObjective(problem, truth, data);
    const DirectionDesign corrected = tableCorrectedToLoop(truth, loop);
    EXPECT_LT(fitObjective(problem, corrected, data), truthObjective);
    const ElasticCurve t(truth.elastic), c(corrected.elastic);
    for (double x = -2.9; x <= 2.9; x += 0.1)
        EXPECT_LT(std::abs(c.forceN(x) - t.forceN(x)), 0.01 * loop.peakForceN) << x;

    const FitResult r = fitDesign(problem, data);
    ASSERT_TRUE(r.ok) << r.status;
    ASSERT_EQ(r.loopsAfter.size(), 1u);
    const FitResult p =
        fitDesign(startDesignFromData(data, {StartElastic::Polynomial}).problem(), data);
    ASSERT_TRUE(p.ok) << p.status;
    std::printf(
        "table bushing: steady loop %.3f %% of peak with the table, %.3f %% with the "
        "polynomial; %s\n",
        r.loopsAfter[0].steadyRmsPct, p.loopsAfter[0].steadyRmsPct, r.status.c_str());
    EXPECT_EQ(r.design.elastic.kind, ElasticKind::Table);
    EXPECT_LE(r.objectiveEnd, truthObjective);
    EXPECT_LT(r.loopsAfter[0].steadyRmsPct, 0.5);
    EXPECT_LT(r.loopsAfter[0].steadyRmsPct, 0.5 * p.loopsAfter[0].steadyRmsPct);
    std::printf("polynomial: %s; before %.3f %%\n", p.status.c_str(),
                p.loopsBefore[0].steadyRmsPct);
}

// The table read off a noisy rig loop: within the issue's resolution, strictly increasing
// in deflection and force (what validity requires), over the loop's whole range, and the
// start design it gives is valid and calibrates.
TEST(StartDesign, TableFromARigLoopIsMonotoneAndSpansTheLoop) {
    const auto data = importMeasuredFile(std::string(BUSHING_SOURCE_DIR) +
                                         "/resources/examples/rig/subframe_qs_single_loop.csv");
    const StartDesign s = startDesignFromData({data});
    const ElasticParameters& e = s.design.elastic;
    ASSERT_EQ(e.kind, ElasticKind::Table);
    ASSERT_GE(e.table.size(), 15u);
    ASSERT_LE(e.table.size(), 40u);
    for (std::size_t k = 1; k < e.table.size(); ++k) {
        EXPECT_GT(e.table[k].deflectionMm, e.table[k - 1].deflectionMm) << k;
        EXPECT_GT(e.table[k].forceN, e.table[k - 1].forceN) << k;
    }
    const MeasuredLoop& l = data.loops.at(0);
    const auto [mn, mx] = std::minmax_element(l.displacementMm.begin(), l.displacementMm.end());
    EXPECT_LT(std::abs(e.table.front().deflectionMm - *mn), 0.02 * (*mx - *mn));
    EXPECT_LT(std::abs(e.table.back().deflectionMm - *mx), 0.02 * (*mx - *mn));
    EXPECT_FALSE(hasErrors(validate(s.design)));
    EXPECT_TRUE(calibrate(s.design).ok());
}

std::vector<MeasuredData> rigFiles(const std::vector<std::string>& names) {
    std::vector<MeasuredData> out;
    for (const std::string& n : names)
        out.push_back(
            importMeasuredFile(std::string(BUSHING_SOURCE_DIR) + "/resources/examples/rig/" + n));
    return out;
}

void expectPhysical(const FitResult& r) {
    ASSERT_TRUE(r.ok) << r.status;
    const ModelParameters p = calibrate(r.design).parameters;
    EXPECT_LE(p.friction.x2Mm, r.limits.maxFrictionX2Mm);
    EXPECT_LE(p.friction.ffmaxN, r.limits.maxFfmaxN);
    EXPECT_LE(frictionCyclesToSteady(p.friction, p.elastic, r.design.calibration.amplitudeMm),
              kMaxFrictionRunInCycles);
}

// The issue's case: one recorded quasi-static loop (synthetic, from a model that is not the
// tool's: tabulated asymmetric static curve, Iwan friction), fitted with every default and
// judged by simulating the fitted design from rest on the measured displacement.
TEST(StartDesign, DefaultFitOfARigLoopReachesOnePercentOnItsSteadyLoop) {
    const auto data = rigFiles({"subframe_qs_single_loop.csv"});
    const StartDesign s = startDesignFromData(data);
    const FitResult r = fitDesign(s.problem(), data);
    expectPhysical(r);
    const double fromRest =
        fromRestRmsForceErrorPct(Model(calibrate(r.design).parameters), data[0].loops[0]);
    std::printf("rig loop: RMS force error from rest %.2f %% of peak (steady %.2f %%)\n", fromRest,
                r.after.rows.at(0).rmsForceErrorPct);
    EXPECT_LE(fromRest, 1.7);  // 1.55 % (the polynomial's: 1.92 %)
    // the steady loop (what the fit weighs) no worse than the start's, and within the issue's
    // 1.0 % (0.914 % with the loop's centre line as a table, scaled and corrected to the
    // loop; the symmetric polynomial's fit: 1.21 %)
    ASSERT_EQ(r.loopsBefore.size(), 1u);
    ASSERT_EQ(r.loopsAfter.size(), 1u);
    EXPECT_LE(r.loopsAfter[0].steadyRmsPct, r.loopsBefore[0].steadyRmsPct);
    EXPECT_LE(r.loopsAfter[0].steadyRmsPct, 0.95);
    EXPECT_EQ(r.design.elastic.kind, ElasticKind::Table) << r.status;
    EXPECT_TRUE(r.converged) << r.status;
    // a friction x2 that ends at a physical limit is named as held there
    const double x2 = calibrate(r.design).parameters.friction.x2Mm;
    const bool atLimit = std::abs(x2 / r.limits.minFrictionX2Mm - 1.0) < 0.02 ||
                         std::abs(x2 / r.limits.maxFrictionX2Mm - 1.0) < 0.02;
    EXPECT_EQ(atLimit, !r.heldByLimit.empty()) << x2 << " mm; " << r.status;
    // nothing in a quasi-static test informs the dynamic points: they stay at the start
    EXPECT_EQ(r.design.calibration.kDynNPerMm, s.design.calibration.kDynNPerMm);
    EXPECT_EQ(r.design.calibration.phaseDynDeg, s.design.calibration.phaseDynDeg);
    ASSERT_EQ(r.determination.size(), r.free.size());
}

// The rig loop with the asymmetric polynomial asked for (fit --elastic
// polynomial-asymmetric): each side's hardening freed, the symmetric fit first and its
// optimum one of the starts, so the per-side curve ends no worse than the symmetric one
// (0.931 % steady against 1.21 %) and its _neg inputs move.
TEST(StartDesign, AsymmetricPolynomialFitOfARigLoopBeatsTheSymmetricOne) {
    const auto data = rigFiles({"subframe_qs_single_loop.csv"});
    const StartDesign a = startDesignFromData(data, {StartElastic::PolynomialAsymmetric});
    const StartDesign s = startDesignFromData(data, {StartElastic::Polynomial});
    ASSERT_EQ(a.design.elastic.kind, ElasticKind::PolynomialAsymmetric);
    const FitResult ra = fitDesign(a.problem(), data);
    const FitResult rs = fitDesign(s.problem(), data);
    expectPhysical(ra);
    ASSERT_TRUE(rs.ok) << rs.status;
    std::printf("rig loop, asymmetric polynomial: steady %.3f %% (symmetric %.3f %%)\n",
                ra.loopsAfter.at(0).steadyRmsPct, rs.loopsAfter.at(0).steadyRmsPct);
    EXPECT_EQ(ra.design.elastic.kind, ElasticKind::PolynomialAsymmetric);
    EXPECT_LE(ra.objectiveEnd, rs.objectiveEnd);
    EXPECT_LE(ra.loopsAfter.at(0).steadyRmsPct, 1.0);
    EXPECT_NE(ra.design.elastic.c2NegNPerMm3, a.design.elastic.c2NegNPerMm3);
}

// Seven tests at once (the loop and six 0.5 mm sine tests): the fit follows the dynamic
// tests and says where the model family cannot follow (this bushing's loss angle falls with
// frequency, which no rubber routine's viscous law does).
TEST(StartDesign, SevenTestSetIsFittedAndTheFamilyLimitReported) {
    const auto data = rigFiles({"subframe_qs_single_loop.csv", "subframe_sine_0.5mm_1Hz.csv",
                                "subframe_sine_0.5mm_5Hz.csv", "subframe_sine_0.5mm_10Hz.csv",
                                "subframe_sine_0.5mm_15Hz.csv", "subframe_sine_0.5mm_25Hz.csv",
                                "subframe_sine_0.5mm_40Hz.csv"});
    const StartDesign s = startDesignFromData(data);
    // the loop informs the curve (a table); Ke at x0 = 0.5 mm from the table, the start valid
    EXPECT_EQ(s.design.elastic.kind, ElasticKind::Table);
    EXPECT_FALSE(hasErrors(validate(s.design)));
    const FitResult r = fitDesign(s.problem(), data);
    expectPhysical(r);
    double meanDk = 0.0, meanDd = 0.0;
    int sines = 0;
    for (const DeviationRow& row : r.after.rows)
        if (row.frequencyHz > 0.5) {
            meanDk += std::abs(row.kDynDeviationPct);
            meanDd += std::abs(row.lossDifferenceDeg);
            ++sines;
        }
    ASSERT_EQ(sines, 6);
    std::printf("7-test set: mean |dK| %.2f %%, mean |dd| %.2f deg over the sine tests\n",
                meanDk / sines, meanDd / sines);
    EXPECT_LT(meanDk / sines, 2.0);
    EXPECT_LT(meanDd / sines, 1.0);
    // The steady loops: 0.84 to 1.49 % RMS of peak (the table's fit kept, objective 0.00191
    // against the polynomial's 0.00199), not within the files' noise (0.3 % of peak): the
    // family limit below (a loss angle falling with frequency, which no routine's viscous law
    // follows) holds the sine tests there. The bound catches a regression, not the issue's
    // goal.
    ASSERT_EQ(r.loopsAfter.size(), 7u);
    double worst = 0.0;
    for (const LoopFitFigures& l : r.loopsAfter) worst = std::max(worst, l.steadyRmsPct);
    std::printf("7-test set: worst steady loop %.2f %% of peak; %s\n", worst,
                r.alternativesStage.c_str());
    EXPECT_LE(worst, 1.6);
    bool reported = false;
    for (const std::string& l : r.familyLimits)
        reported = reported || l.find("loss angle falls with frequency") != std::string::npos;
    EXPECT_TRUE(reported);
}

// Berg's element from rest at a turning point, sampled on x = -x0 cos(w t) with its own step
// function, reaches its steady loop after the number of cycles the closed-form count says
// (the count is independent of rate: samples per cycle only resolve the reversal points).
TEST(FrictionRunIn, ClosedFormCountMatchesASampledSimulation) {
    const double x0 = 0.5;
    for (double ratio : {0.2, 1.0, 4.0, 15.0}) {
        SCOPED_TRACE(ratio);
        const FrictionParameters p{500.0, ratio * x0};
        const ElasticParameters elastic{800.0, 1.0, 2.0, 0.0, 0.0, 800.0};
        const int closed = frictionCyclesToSteady(p, elastic, x0);
        const double ff0 = bergSteadyPeakForceN(p, x0);
        const double reference = 800.0 * x0 + ff0;  // elastic force at x0 plus Ff0
        BergState st;
        st.xsMm = -x0;
        st.lastXMm = -x0;
        int sampled = -1;
        const int perCycle = 400;
        double lo = 0.0, hi = 0.0;
        for (int k = 1; k <= 2000 * perCycle && sampled < 0; ++k) {
            const double f = bergStep(p, st, -x0 * std::cos(2.0 * kPi * k / perCycle));
            if (k % perCycle == perCycle / 2) hi = f;
            if (k % perCycle == 0) lo = f;
            if (k % perCycle == perCycle / 2 && k > perCycle &&
                std::max(std::abs(hi - ff0), std::abs(lo + ff0)) <= 0.01 * reference)
                sampled = (k - perCycle / 2) / perCycle;
        }
        EXPECT_NEAR(closed, sampled, 1);
    }
    // the degenerate friction of the issue: a spring in disguise, whose loop from a turning
    // point stays centred there
    EXPECT_GT(frictionCyclesToSteady({2.9e10, 2e7}, {1800.0, 1.0, 2.0, 0.0, 0.0, 1800.0}, x0),
              kMaxFrictionRunInCycles);
}

// calibrate() warns exactly when the routine's friction needs more than 20 cycles from rest.
TEST(FrictionRunIn, CalibrationWarnsWhenTheFrictionLoopDriftsFromRest) {
    int warned = 0;
    for (double phase : {0.3, 0.6, 1.0, 2.0, 4.0}) {
        DirectionDesign d = test::defaultRubber();
        d.calibration.phaseQsDeg = phase;
        d.calibration.phaseDynDeg = phase + 5.0;
        const CalibrationResult c = calibrate(d);
        if (!c.ok()) continue;
        const bool drifts =
            frictionCyclesToSteady(c.parameters.friction, c.parameters.elastic,
                                   d.calibration.amplitudeMm) > kMaxFrictionRunInCycles;
        bool warning = false;
        for (const Issue& i : c.issues)
            warning = warning || i.message.find("loop from rest at a turning point needs") !=
                                     std::string::npos;
        EXPECT_EQ(warning, drifts) << "phi_qs " << phase;
        warned += warning;
    }
    EXPECT_GT(warned, 0);  // the table reaches the degenerate side
}

// The standard errors are those of least squares: proportional to the noise, and the truth
// within a few of them.
TEST(FitDetermination, StandardErrorsScaleWithNoiseAndCoverTheTruth) {
    const DirectionDesign truth = test::defaultRubber();
    double se[2] = {0.0, 0.0};
    const double noise[2] = {0.004, 0.016};
    for (int i = 0; i < 2; ++i) {
        SyntheticLoopSpec spec;
        spec.noise = noise[i];
        spec.seed = 7;
        const MeasuredData d = importMeasured(synthesizeLoopCsv(truth, spec), "noisy.csv");
        FitProblem prob;
        prob.start = truth;
        prob.start.calibration.kQsNPerMm *= 1.2;
        prob.free = {{"calibration.k_qs", 0.0, 0.0}, {"calibration.phase_qs_deg", 0.0, 0.0}};
        prob.objective = FitObjective::LoopForce;
        const FitResult r = fitDesign(prob, {d});
        ASSERT_TRUE(r.ok);
        ASSERT_EQ(r.determination.size(), 2u);
        const InputDetermination& k = r.determination[0];
        ASSERT_TRUE(std::isfinite(k.standardError));
        se[i] = k.standardError;
        EXPECT_LT(std::abs(k.value - truth.calibration.kQsNPerMm), 4.0 * k.standardError + 1e-9)
            << "noise " << noise[i];
    }
    EXPECT_GT(se[1] / se[0], 2.5);
    EXPECT_LT(se[1] / se[0], 6.0);
}

// An input whose truth lies beyond its bound ends at the bound and is marked so.
TEST(FitDetermination, InputsAtABoundAreMarked) {
    const DirectionDesign truth = test::defaultRubber();
    SyntheticLoopSpec spec;
    spec.noise = 0.005;
    const MeasuredData d = importMeasured(synthesizeLoopCsv(truth, spec), "b.csv");
    FitProblem prob;
    prob.start = truth;
    prob.start.calibration.kQsNPerMm = 0.95 * truth.calibration.kQsNPerMm;
    prob.free = {{"calibration.k_qs", 0.9 * truth.calibration.kQsNPerMm,
                  0.97 * truth.calibration.kQsNPerMm}};
    const FitResult r = fitDesign(prob, {d});
    ASSERT_EQ(r.determination.size(), 1u);
    EXPECT_TRUE(r.determination[0].atUpperBound);
    EXPECT_FALSE(r.determination[0].atLowerBound);
    EXPECT_LE(r.design.calibration.kQsNPerMm, prob.free[0].upper);  // not a hair beyond
    EXPECT_NE(r.status.find("held by a bound"), std::string::npos) << r.status;
    ASSERT_EQ(r.heldByBound.size(), 1u);
    EXPECT_EQ(r.heldByBound.front(), "calibration.k_qs");
}

MeasuredData tableOf(const std::vector<std::array<double, 3>>& rows) {
    MeasuredData d;
    d.kind = MeasuredData::Kind::Table;
    int line = 2;
    for (const auto& r : rows) d.table.push_back({r[0], 0.5, r[1], r[2], line++});
    return d;
}

// What no rubber routine can follow is said, with the figures; what it can is not.
TEST(ModelFamilyLimits, FallingLossAngleOrStiffnessIsReported) {
    struct Case {
        const char* name;
        std::vector<std::array<double, 3>> rows;  // f [Hz], K [N/mm], loss angle [deg]
        bool phase, stiffness;
    };
    const Case cases[] = {
        {"rising", {{1, 1000, 6}, {10, 1100, 8}, {50, 1200, 10}}, false, false},
        {"loss angle falls", {{1, 1000, 10}, {10, 1100, 9}, {50, 1200, 8}}, true, false},
        {"stiffness falls", {{1, 1200, 6}, {10, 1100, 8}, {50, 1000, 10}}, false, true},
        {"flat within noise", {{1, 1000, 8}, {10, 1002, 7.9}, {50, 1001, 8.1}}, false, false},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const auto notes = modelFamilyLimits({tableOf(c.rows)});
        bool phase = false, stiffness = false;
        for (const std::string& n : notes) {
            phase = phase || n.find("loss angle falls") != std::string::npos;
            stiffness = stiffness || n.find("stiffness falls") != std::string::npos;
        }
        EXPECT_EQ(phase, c.phase);
        EXPECT_EQ(stiffness, c.stiffness);
    }
}

}  // namespace
}  // namespace bushing::core
