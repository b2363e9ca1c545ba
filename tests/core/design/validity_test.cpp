// Every validity rule has a passing and a failing case; suggested fixes are checked
// to actually fix the design.
#include "bushing/core/design/validity.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <regex>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/model/berg_friction.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

bool hasIssue(const std::vector<Issue>& issues, Severity sev, const std::string& input) {
    for (const auto& i : issues)
        if (i.severity == sev &&
            std::find(i.inputs.begin(), i.inputs.end(), input) != i.inputs.end())
            return true;
    return false;
}

std::string messages(const std::vector<Issue>& issues) {
    std::string s;
    for (const auto& i : issues) s += formatIssue(i) + "\n";
    return s;
}

// First number after `prefix` in the issue messages.
double numberAfter(const std::vector<Issue>& issues, const std::string& prefix) {
    const std::regex re(prefix + R"(\s*([0-9.eE+-]+))");
    for (const auto& i : issues) {
        std::smatch m;
        if (std::regex_search(i.message, m, re)) return std::stod(m[1]);
    }
    return std::numeric_limits<double>::quiet_NaN();
}

struct Rule {
    const char* name;
    Routine routine;
    std::function<void(DirectionDesign&)> breakIt;
    const char* input;  // an input the error must name
};

void PrintTo(const Rule& r, std::ostream* os) {
    *os << r.name;
}

}  // namespace

TEST(Validity, DefaultDesignPassesEveryCheckInEveryRoutine) {
    for (Routine r : allRoutines()) {
        DirectionDesign d = test::defaultRubber();
        d.routine = r;
        const auto issues = validate(d);
        EXPECT_TRUE(issues.empty()) << routineName(r) << ":\n" << messages(issues);
    }
}

class Rules : public ::testing::TestWithParam<Rule> {};

TEST_P(Rules, FailingCaseIsAnErrorNamingTheInputAndTheDefaultPasses) {
    const Rule& rule = GetParam();
    DirectionDesign good = test::defaultRubber();
    good.routine = rule.routine;
    EXPECT_FALSE(hasErrors(calibrate(good).issues));
    DirectionDesign bad = good;
    rule.breakIt(bad);
    // what the user sees: validate()'s findings and the routine's own
    const auto issues = calibrate(bad).issues;
    EXPECT_TRUE(hasIssue(issues, Severity::Error, rule.input)) << rule.name << ":\n"
                                                               << messages(issues);
    EXPECT_FALSE(calibrate(bad).ok());
    for (const auto& i : issues) EXPECT_FALSE(i.message.empty());
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(
    AllRules, Rules,
    ::testing::Values(
        Rule{"fcal_positive", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.frequencyHz = -15.0; },
             "calibration.frequency_hz"},
        Rule{"fqs_finite", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.qsFrequencyHz = kNaN; },
             "calibration.qs_frequency_hz"},
        Rule{"amplitude_positive", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.amplitudeMm = 0.0; }, "calibration.amplitude"},
        Rule{"kqs_positive", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.kQsNPerMm = -1.0; }, "calibration.k_qs"},
        Rule{"kdyn_finite", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.kDynNPerMm = INFINITY; }, "calibration.k_dyn"},
        Rule{"phase_range", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.phaseQsDeg = 95.0; },
             "calibration.phase_qs_deg"},
        Rule{"ffmax_positive", Routine::Kmax,
             [](DirectionDesign& d) { d.calibration.ffmaxN = 0.0; }, "calibration.ffmax"},
        Rule{"kmaxf_positive", Routine::Kmax,
             [](DirectionDesign& d) { d.calibration.kmaxFrictionNPerMm = kNaN; },
             "calibration.kmax_friction"},
        Rule{"elastic_k_positive", Routine::Exact,
             [](DirectionDesign& d) { d.elastic.kNPerMm = 0.0; }, "elastic.k"},
        Rule{"c1_nonnegative", Routine::Exact,
             [](DirectionDesign& d) { d.elastic.c1NPerMm3 = -2.0; }, "elastic.c1"},
        Rule{"fqs_below_fcal", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.qsFrequencyHz = 20.0; },
             "calibration.qs_frequency_hz"},
        Rule{"x1_below_x2", Routine::Exact, [](DirectionDesign& d) { d.elastic.x1Mm = 3.0; },
             "elastic.x1"},
        Rule{"kmax_at_least_k", Routine::Exact,
             [](DirectionDesign& d) { d.elastic.kmaxNPerMm = 500.0; }, "elastic.kmax"},
        Rule{"phase_dyn_above_qs", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.phaseDynDeg = 3.0; },
             "calibration.phase_dyn_deg"},
        Rule{"phase_dyn_above_qs_qsphase", Routine::QsPhase,
             [](DirectionDesign& d) { d.calibration.phaseDynDeg = 3.0; },
             "calibration.phase_qs_deg"},
        Rule{"kdyn_above_kqs", Routine::Exact,
             [](DirectionDesign& d) { d.calibration.kDynNPerMm = 850.0; }, "calibration.k_dyn"},
        Rule{"kdyn_above_kqs_original", Routine::Original,
             [](DirectionDesign& d) { d.calibration.kDynNPerMm = 850.0; }, "calibration.k_qs"},
        Rule{"ke_below_inphase_kqs", Routine::Exact,
             [](DirectionDesign& d) {
                 d.elastic.kNPerMm = 899.0;
                 d.elastic.kmaxNPerMm = 3000.0;
             },
             "elastic.k"},
        Rule{"qsphase_friction_bound", Routine::QsPhase,
             [](DirectionDesign& d) {
                 d.elastic.kNPerMm = 850.0;
                 d.calibration.phaseQsDeg = 5.0;
             },
             "calibration.phase_qs_deg"},
        Rule{"original_ffmax_bound", Routine::Original,
             [](DirectionDesign& d) { d.calibration.ffmaxN = 40.0; }, "calibration.ffmax"},
        Rule{"kmax_friction_above_ke", Routine::Kmax,
             [](DirectionDesign& d) { d.calibration.kmaxFrictionNPerMm = 590.0; },
             "calibration.kmax_friction"},
        Rule{"kmax_friction_leaves_room", Routine::Kmax,
             [](DirectionDesign& d) {
                 d.calibration.ffmaxN = 5000.0;
                 d.calibration.kmaxFrictionNPerMm = 5000.0;
             },
             "calibration.ffmax"},
        Rule{"exact_leaves_room", Routine::Exact,
             [](DirectionDesign& d) {
                 d.calibration.kDynNPerMm = 1500.0;
                 d.calibration.phaseDynDeg = 4.6;
             },
             "calibration.phase_dyn_deg"},
        Rule{"viscous_realisable", Routine::Exact,
             [](DirectionDesign& d) {
                 d.calibration.kDynNPerMm = 910.0;
                 d.calibration.phaseDynDeg = 30.0;
             },
             "calibration.k_dyn"},
        Rule{"branches_range", Routine::Exact, [](DirectionDesign& d) { d.viscousBranches = 1; },
             "viscous.branches"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(Validity, QsPhaseBoundIsExactAndReported) {
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::QsPhase;
    d.elastic.kNPerMm = 850.0;
    const double ke = calibrationElasticStiffness(d);
    const double bound = qsPhaseMaxPhaseQsDeg(d.calibration.kQsNPerMm, ke);
    // pi K sin(phi) = 4 (K - Ke) at the bound
    EXPECT_NEAR(kPi * 900.0 * std::sin(degToRad(bound)), 4.0 * (900.0 - ke), 1e-9);
    d.calibration.phaseQsDeg = bound * 1.001;
    auto issues = validate(d);
    EXPECT_TRUE(hasIssue(issues, Severity::Error, "calibration.phase_qs_deg"));
    EXPECT_NEAR(numberAfter(issues, "to below"), bound, 1e-3 * bound);
    d.calibration.phaseQsDeg = bound * 0.98;
    d.calibration.phaseDynDeg = 9.0;
    EXPECT_FALSE(hasIssue(validate(d), Severity::Error, "calibration.phase_qs_deg"))
        << messages(validate(d));
}

namespace {

// Friction energy per cycle of a Berg element driven through x = x0 sin(wt) from the
// virgin state: closed integral of F dx over the last of `cycles` periods (trapezoidal).
double bergLoopEnergyNmm(const FrictionParameters& p, double x0, int cycles = 10) {
    const int n = 20000;
    BergState s;
    double w = 0.0, lastX = 0.0, lastF = bergStep(p, s, 0.0);
    for (int c = 0; c < cycles; ++c)
        for (int k = 1; k <= n; ++k) {
            const double x = x0 * std::sin(2.0 * kPi * k / n);
            const double f = bergStep(p, s, x);
            if (c == cycles - 1) w += 0.5 * (f + lastF) * (x - lastX);
            lastX = x;
            lastF = f;
        }
    return w;
}

}  // namespace

// The original routine takes the friction energy of the quasi-static loop from K_qs and
// phi_dyn, Ef = pi x0^2 K_qs sin(phi_dyn); a Berg loop dissipates less than 4 Ffmax x0
// (the rigid-plastic limit), so Ffmax must exceed Ef / (4 x0) = pi x0 K_qs sin(phi_dyn) / 4.
TEST(Validity, OriginalFfmaxBoundIsReportedAndSufficient) {
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::Original;
    const double x0 = d.calibration.amplitudeMm;
    const double ef =
        kPi * x0 * x0 * d.calibration.kQsNPerMm * std::sin(d.calibration.phaseDynDeg * kPi / 180.0);
    const double bound = ef / (4.0 * x0);  // closed form, 55.3 N for the default design
    ASSERT_NEAR(bound, kPi * 0.5 * 900.0 * std::sin(9.0 * kPi / 180.0) / 4.0, 1e-9);

    // Below the bound no Berg loop reaches Ef, whatever x2 (integrated loops, x2 from
    // nearly rigid-plastic to soft): the error is right, and it reports the bound.
    d.calibration.ffmaxN = 0.98 * bound;
    for (double x2 : {1e-4, 1e-2, 0.1, 1.0, 10.0}) {
        const double w = bergLoopEnergyNmm({d.calibration.ffmaxN, x2}, x0);
        EXPECT_GT(w, 0.0) << x2;
        EXPECT_LT(w, 4.0 * d.calibration.ffmaxN * x0) << x2;
        EXPECT_LT(w, ef) << x2;
    }
    // a nearly rigid-plastic loop comes close to the limit: the bound is not loose
    EXPECT_GT(bergLoopEnergyNmm({d.calibration.ffmaxN, 1e-5}, x0),
              0.99 * 4.0 * d.calibration.ffmaxN * x0);
    const auto issues = validate(d);
    EXPECT_TRUE(hasIssue(issues, Severity::Error, "calibration.ffmax")) << messages(issues);
    EXPECT_NEAR(numberAfter(issues, "above"), bound, 0.01 * bound) << messages(issues);
    EXPECT_FALSE(calibrate(d).ok());

    // Just above the bound the design calibrates, and its friction loop, integrated, has
    // the energy the routine promises.
    d.calibration.ffmaxN = 1.05 * bound;
    EXPECT_FALSE(hasIssue(validate(d), Severity::Error, "calibration.ffmax"))
        << messages(validate(d));
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok()) << messages(c.issues);
    EXPECT_EQ(c.parameters.friction.ffmaxN, d.calibration.ffmaxN);
    const double w = bergLoopEnergyNmm(c.parameters.friction, x0);
    EXPECT_TRUE(test::relNear(w, ef, 1e-3)) << w << " vs " << ef;
    EXPECT_LT(w, 4.0 * d.calibration.ffmaxN * x0);
}

TEST(Validity, ExactRoomSuggestionsActuallyFixTheDesign) {
    DirectionDesign d = test::defaultRubber();
    d.calibration.kDynNPerMm = 1500.0;
    d.calibration.phaseDynDeg = 4.6;
    // the realised network leaves friction no damping: only the routine can tell
    EXPECT_FALSE(hasErrors(validate(d)));
    const auto issues = calibrate(d).issues;
    ASSERT_TRUE(hasErrors(issues));
    const double phase = numberAfter(issues, "raise phi_dyn to at least");
    const double kdyn = numberAfter(issues, "lower K_dyn to at most");
    ASSERT_TRUE(std::isfinite(phase)) << messages(issues);
    ASSERT_TRUE(std::isfinite(kdyn)) << messages(issues);
    DirectionDesign byPhase = d;
    byPhase.calibration.phaseDynDeg = phase;
    EXPECT_FALSE(hasErrors(calibrate(byPhase).issues)) << messages(calibrate(byPhase).issues);
    DirectionDesign byStiffness = d;
    byStiffness.calibration.kDynNPerMm = kdyn;
    EXPECT_FALSE(hasErrors(calibrate(byStiffness).issues))
        << messages(calibrate(byStiffness).issues);
}

TEST(Validity, UsualRangeWarnings) {
    struct W {
        std::function<void(DirectionDesign&)> f;
        const char* input;
    };
    const W cases[] = {
        {[](DirectionDesign& d) {
             d.calibration.phaseDynDeg = 35.0;
             d.calibration.kDynNPerMm = 1300.0;
         },
         "calibration.phase_dyn_deg"},
        {[](DirectionDesign& d) { d.calibration.frequencyHz = 40.0; }, "calibration.frequency_hz"},
        {[](DirectionDesign& d) { d.calibration.frequencyHz = 4.0; }, "calibration.frequency_hz"},
        {[](DirectionDesign& d) { d.calibration.amplitudeMm = 0.03; }, "calibration.amplitude"},
    };
    for (const auto& c : cases) {
        DirectionDesign d = test::defaultRubber();
        EXPECT_FALSE(hasIssue(validate(d), Severity::Warning, c.input));
        c.f(d);
        EXPECT_TRUE(hasIssue(validate(d), Severity::Warning, c.input)) << c.input << "\n"
                                                                       << messages(validate(d));
    }
}
