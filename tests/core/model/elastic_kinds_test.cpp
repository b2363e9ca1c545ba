// The elastic curve's asymmetric and tabulated kinds: Steffen's interpolation against GSL's,
// the closed forms of an asymmetric cubic (first harmonic, loop mean force), a table sampled
// from a polynomial against the polynomial (curve, calibration and loops), and the design
// file and validity rules of the kinds.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include <cmath>
#include <random>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/design/validity.hpp"
#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

namespace {

// The polynomial curve sampled at n points over [-range, range].
std::vector<ElasticPoint> sampled(const ElasticParameters& p, double range, int n) {
    const ElasticCurve c(p);
    std::vector<ElasticPoint> t;
    for (int i = 0; i < n; ++i) {
        const double x = -range + 2.0 * range * i / (n - 1);
        t.push_back({x, c.forceN(x)});
    }
    return t;
}

ElasticParameters table(std::vector<ElasticPoint> points) {
    ElasticParameters p;
    p.kind = ElasticKind::Table;
    p.table = std::move(points);
    return p;
}

// A measured-looking curve: soft towards the voids (x < 0), stiff the other way, a preload.
std::vector<ElasticPoint> voidedCurve() {
    return {{-6.0, -2900.0}, {-4.0, -1500.0}, {-2.5, -820.0}, {-1.0, -300.0}, {0.0, 40.0},
            {0.8, 420.0},    {2.0, 1150.0},   {3.0, 2050.0},  {4.0, 3600.0},  {5.0, 6400.0}};
}

}  // namespace

// Steffen's slopes and values agree with GSL's gsl_interp_steffen (an implementation
// written independently) on irregular monotone data, inside the table.
TEST(ElasticTable, MatchesGslSteffen) {
    std::mt19937 g(24);
    for (int trial = 0; trial < 20; ++trial) {
        const int n = 3 + trial % 12;
        std::vector<double> x(n), y(n);
        double xi = -5.0, yi = -3000.0;
        for (int i = 0; i < n; ++i) {
            xi += std::uniform_real_distribution<double>(0.05, 2.0)(g);
            yi += std::uniform_real_distribution<double>(1.0, 900.0)(g);
            x[i] = xi;
            y[i] = yi;
        }
        std::vector<ElasticPoint> pts;
        for (int i = 0; i < n; ++i) pts.push_back({x[i], y[i]});
        const ElasticCurve c(table(pts));
        gsl_interp* gi = gsl_interp_alloc(gsl_interp_steffen, static_cast<std::size_t>(n));
        ASSERT_EQ(gsl_interp_init(gi, x.data(), y.data(), static_cast<std::size_t>(n)),
                  GSL_SUCCESS);
        gsl_interp_accel* acc = gsl_interp_accel_alloc();
        for (int k = 0; k <= 400; ++k) {
            const double xs = std::min(x.front() + (x.back() - x.front()) * k / 400.0, x.back());
            const double scale = std::abs(y.back()) + std::abs(y.front());
            EXPECT_NEAR(c.forceN(xs), gsl_interp_eval(gi, x.data(), y.data(), xs, acc),
                        1e-12 * scale)
                << "trial " << trial << " x " << xs;
            EXPECT_NEAR(c.tangentNPerMm(xs), gsl_interp_eval_deriv(gi, x.data(), y.data(), xs, acc),
                        1e-9 * scale)
                << "trial " << trial << " x " << xs;
        }
        gsl_interp_accel_free(acc);
        gsl_interp_free(gi);
    }
}

// Through the points, monotone between them (no overshoot), C1 everywhere, straight lines
// with the end slopes beyond the ends.
TEST(ElasticTable, MonotoneC1AndExtrapolatedWithTheEndSlopes) {
    const std::vector<ElasticPoint> pts = voidedCurve();
    const ElasticCurve c(table(pts));
    for (const ElasticPoint& p : pts) EXPECT_NEAR(c.forceN(p.deflectionMm), p.forceN, 1e-9);
    double prev = c.forceN(-8.0);
    for (int k = 1; k <= 4000; ++k) {
        const double x = -8.0 + 15.0 * k / 4000.0;
        const double f = c.forceN(x);
        EXPECT_GT(f, prev) << x;
        EXPECT_GT(c.tangentNPerMm(x), 0.0) << x;
        prev = f;
    }
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {  // C1 at every knot
        const double x = pts[i].deflectionMm, e = 1e-7;
        EXPECT_NEAR(c.tangentNPerMm(x - e), c.tangentNPerMm(x + e), 1e-3) << x;
    }
    const double sLeft =
        (pts[1].forceN - pts[0].forceN) / (pts[1].deflectionMm - pts[0].deflectionMm);
    const std::size_t n = pts.size();
    const double sRight = (pts[n - 1].forceN - pts[n - 2].forceN) /
                          (pts[n - 1].deflectionMm - pts[n - 2].deflectionMm);
    EXPECT_NEAR(c.forceN(-7.0), pts[0].forceN - sLeft, 1e-9);
    EXPECT_NEAR(c.forceN(6.5), pts[n - 1].forceN + 1.5 * sRight, 1e-9);
    EXPECT_NEAR(c.tangentNPerMm(-20.0), sLeft, 1e-9);
    EXPECT_NEAR(c.tangentNPerMm(20.0), sRight, 1e-9);
}

// A table sampled from a polynomial curve follows it to interpolation accuracy (cubic
// Hermite with second-order slopes: O(h^3)), and so does its first harmonic.
TEST(ElasticTable, SampledPolynomialFollowsThePolynomial) {
    const ElasticParameters poly{600.0, 1.0, 2.5, 20.0, 150.0, 3000.0};
    const ElasticCurve pc(poly);
    for (int n : {41, 81, 161}) {
        const ElasticCurve tc(table(sampled(poly, 8.0, n)));
        const double h = 16.0 / (n - 1), peak = pc.forceN(8.0);
        double worst = 0.0;
        for (int k = 0; k <= 2000; ++k) {
            const double x = -8.0 + 16.0 * k / 2000.0;
            worst = std::max(worst, std::abs(tc.forceN(x) - pc.forceN(x)));
        }
        EXPECT_LT(worst / peak, 2.0 * h * h * h / 64.0) << n << " points";
        for (double x0 : {0.3, 0.5, 1.5, 3.0, 6.0})
            EXPECT_TRUE(relNear(elasticFirstHarmonicNPerMm(tc, x0),
                                elasticFirstHarmonicNPerMm(pc, x0), 2e-3 * h))
                << n << " points, x0 " << x0;
    }
}

// A preload (T(0) != 0) leaves the first harmonic alone; side scales act about T(0).
TEST(ElasticTable, PreloadAndSideScales) {
    std::vector<ElasticPoint> pts = voidedCurve();
    ElasticParameters p = table(pts);
    const ElasticCurve c(p);
    std::vector<ElasticPoint> shifted = pts;
    for (ElasticPoint& q : shifted) q.forceN += 500.0;
    const ElasticCurve cs(table(shifted));
    for (double x0 : {0.2, 0.5, 2.0, 5.5})
        EXPECT_NEAR(elasticFirstHarmonicNPerMm(cs, x0), elasticFirstHarmonicNPerMm(c, x0),
                    1e-9 * elasticFirstHarmonicNPerMm(c, x0));
    p.scalePos = 1.3;
    p.scaleNeg = 0.7;
    const ElasticCurve scaled(p);
    const double t0 = c.forceN(0.0);
    EXPECT_NEAR(scaled.forceN(0.0), t0, 1e-9);
    for (double x : {-7.0, -3.0, -0.4, 0.4, 2.2, 6.0}) {
        const double s = x < 0.0 ? 0.7 : 1.3;
        EXPECT_NEAR(scaled.forceN(x), t0 + s * (c.forceN(x) - t0), 1e-9) << x;
        EXPECT_NEAR(scaled.tangentNPerMm(x), s * c.tangentNPerMm(x), 1e-9) << x;
    }
}

// polynomial-asymmetric with equal sides is the polynomial; each side follows its own
// cubic; the curve is C1 at zero.
TEST(ElasticAsymmetric, SidesFollowTheirOwnTerms) {
    ElasticParameters p{600.0, 1.0, 2.5, 20.0, 150.0, 3000.0};
    const ElasticCurve sym(p);
    p.kind = ElasticKind::PolynomialAsymmetric;
    const ElasticCurve same(p);
    for (double x : {-6.0, -2.0, -0.3, 0.0, 0.7, 3.0, 9.0})
        EXPECT_EQ(same.forceN(x), sym.forceN(x)) << x;
    p.x1NegMm = 0.5;
    p.x2NegMm = 1.5;
    p.c1NegNPerMm3 = 40.0;
    p.c2NegNPerMm3 = 0.0;
    p.kmaxNegNPerMm = 1e9;
    const ElasticCurve a(p);
    // negative side: -(K u + 40 <u - 0.5>^3), u = |x|
    for (double u : {0.3, 1.0, 2.0, 3.5})
        EXPECT_NEAR(a.forceN(-u), -(600.0 * u + 40.0 * std::pow(std::max(u - 0.5, 0.0), 3)), 1e-9)
            << u;
    for (double x : {0.3, 2.0, 3.0, 7.0}) EXPECT_EQ(a.forceN(x), sym.forceN(x)) << x;
    EXPECT_NEAR(a.tangentNPerMm(-1e-12), a.tangentNPerMm(1e-12), 1e-9);
    EXPECT_NEAR(a.capStartMm(), sym.capStartMm(), 0.0);
    EXPECT_FALSE(std::isfinite(a.capStartNegMm()) && a.capStartNegMm() < 100.0);
}

// F = K x + c_pos x^3 (x > 0), K x + c_neg x^3 (x < 0): first harmonic
// K + (3/8)(c_pos + c_neg) x0^2, and a steady loop's mean force (2/(3 pi))(c_pos - c_neg) x0^3
// (friction and viscous branches add none on a steady loop).
TEST(ElasticAsymmetric, ClosedFormsOfAnAsymmetricCubic) {
    struct Case {
        double cPos, cNeg, x0;
    };
    const Case cases[] = {{30.0, 0.0, 1.0}, {5.0, 60.0, 2.0}, {80.0, 10.0, 0.5}, {0.0, 0.0, 1.5}};
    for (const Case& k : cases) {
        ElasticParameters p{400.0, 0.0, 100.0, k.cPos, 0.0, 1e12};
        p.kind = ElasticKind::PolynomialAsymmetric;
        p.x1NegMm = 0.0;
        p.x2NegMm = 100.0;
        p.c1NegNPerMm3 = k.cNeg;
        p.c2NegNPerMm3 = 0.0;
        p.kmaxNegNPerMm = 1e12;
        const ElasticCurve c(p);
        EXPECT_TRUE(relNear(elasticFirstHarmonicNPerMm(c, k.x0),
                            400.0 + 0.375 * (k.cPos + k.cNeg) * k.x0 * k.x0, 1e-12))
            << k.cPos << " " << k.cNeg;
        // the loop of the default design's friction and viscous network on this curve
        ModelParameters mp = calibrate(test::defaultRubber()).parameters;
        mp.elastic = p;
        const LoopResult loop = simulateSteadyLoop(Model(mp), k.x0, 1.0, 4096);
        double mean = 0.0;  // samples 0..N-1 of one period, evenly spaced
        for (std::size_t i = 0; i + 1 < loop.forceN.size(); ++i) mean += loop.forceN[i];
        mean /= static_cast<double>(loop.forceN.size() - 1);
        const double expected = 2.0 / (3.0 * kPi) * (k.cPos - k.cNeg) * std::pow(k.x0, 3);
        EXPECT_NEAR(mean, expected, 1e-3 * loop.peakForceN) << k.cPos << " " << k.cNeg;
        // the loss angle: the symmetric curve of the mean cubic has the same first harmonic
        ElasticParameters s{400.0, 0.0, 100.0, 0.5 * (k.cPos + k.cNeg), 0.0, 1e12};
        mp.elastic = s;
        const LoopResult sym = simulateSteadyLoop(Model(mp), k.x0, 1.0, 4096);
        EXPECT_NEAR(loop.harmonic.lossAngleDeg, sym.harmonic.lossAngleDeg, 1e-3);
        EXPECT_TRUE(relNear(loop.harmonic.kDynNPerMm, sym.harmonic.kDynNPerMm, 1e-5));
    }
}

// Every routine calibrates with a table sampled from the default polynomial, to the same
// parameters within interpolation accuracy, and its loops reproduce the calibration points.
TEST(ElasticTable, EveryRoutineCalibratesWithATable) {
    for (Routine r : allRoutines()) {
        DirectionDesign d = test::defaultRubber();
        d.routine = r;
        const CalibrationResult poly = calibrate(d);
        ASSERT_TRUE(poly.ok()) << routineName(r);
        d.elastic = table(sampled(d.elastic, 8.0, 161));
        EXPECT_FALSE(hasErrors(validate(d))) << routineName(r);
        const CalibrationResult tab = calibrate(d);
        ASSERT_TRUE(tab.ok()) << routineName(r);
        EXPECT_TRUE(relNear(tab.parameters.friction.ffmaxN, poly.parameters.friction.ffmaxN, 1e-3))
            << routineName(r);
        EXPECT_TRUE(relNear(tab.parameters.friction.x2Mm, poly.parameters.friction.x2Mm, 1e-3))
            << routineName(r);
        const Model m(tab.parameters);
        const HarmonicResult dyn =
            simulateSteadyLoop(m, d.calibration.amplitudeMm, d.calibration.frequencyHz).harmonic;
        EXPECT_TRUE(relNear(dyn.kDynNPerMm, d.calibration.kDynNPerMm, 1e-3)) << routineName(r);
        EXPECT_NEAR(dyn.lossAngleDeg, d.calibration.phaseDynDeg, 0.02) << routineName(r);
    }
}

// The validity module names the row of a table that is not increasing, and the count.
TEST(ElasticTable, ValidityNamesTheRow) {
    struct Case {
        std::vector<ElasticPoint> points;
        const char* mustContain;
    };
    const Case cases[] = {
        {{{-1.0, -500.0}, {1.0, 500.0}}, "needs at least 3"},
        {{{-1.0, -500.0}, {0.0, 0.0}, {0.0, 100.0}, {1.0, 500.0}}, "row 3: deflection"},
        {{{-1.0, -500.0}, {0.0, 0.0}, {0.5, 300.0}, {1.0, 250.0}}, "row 4: force 250"},
        {{{-2.0, -500.0}, {0.0, 0.0}, {-1.0, 100.0}}, "row 3: deflection -1"},
    };
    for (const Case& k : cases) {
        DirectionDesign d = test::defaultRubber();
        d.elastic = table(k.points);
        const std::vector<Issue> issues = validate(d);
        ASSERT_TRUE(hasErrors(issues));
        const Issue& e = issues.front();
        EXPECT_EQ(e.inputs.front(), "elastic.table");
        EXPECT_NE(e.message.find(k.mustContain), std::string::npos) << e.message;
        EXPECT_FALSE(calibrate(d).ok());
    }
    DirectionDesign d = test::defaultRubber();
    d.elastic = table({{-0.2, -120.0}, {0.0, 0.0}, {0.2, 120.0}});  // shorter than x0 = 0.5
    const std::vector<Issue> issues = validate(d);
    EXPECT_FALSE(hasErrors(issues));
    bool warned = false;
    for (const Issue& i : issues)
        warned = warned || i.message.find("beyond the elastic table") != std::string::npos;
    EXPECT_TRUE(warned);
}

// Design files: kinds round-trip through version 2; a polynomial design stays version 1;
// version 1 files refuse the new keys; the reader names a malformed row.
TEST(ElasticKindsFile, RoundTripAndVersions) {
    Design d = defaultDesign();
    EXPECT_NE(designToJson(d).find("\"version\": 1"), std::string::npos);
    DirectionDesign& x = d.directions.at(Direction::X);
    x.elastic.kind = ElasticKind::Table;
    x.elastic.table = voidedCurve();
    x.elastic.scaleNeg = 0.9;
    const std::string text = designToJson(d);
    EXPECT_NE(text.find("\"version\": 2"), std::string::npos);
    const Design back = parseDesign(text, "t.json");
    const ElasticParameters& e = back.directions.at(Direction::X).elastic;
    EXPECT_EQ(e.kind, ElasticKind::Table);
    EXPECT_EQ(e.table, voidedCurve());
    EXPECT_EQ(e.scaleNeg, 0.9);
    x.elastic.kind = ElasticKind::PolynomialAsymmetric;
    x.elastic.c1NegNPerMm3 = 33.0;
    const Design back2 = parseDesign(designToJson(d), "t.json");
    EXPECT_EQ(back2.directions.at(Direction::X).elastic.kind, ElasticKind::PolynomialAsymmetric);
    EXPECT_EQ(back2.directions.at(Direction::X).elastic.c1NegNPerMm3, 33.0);
    EXPECT_EQ(back2.directions.at(Direction::X).elastic.table, voidedCurve());

    // a polynomial curve that keeps a table (switched back from the table kind) keeps it
    x.elastic.kind = ElasticKind::Polynomial;
    const std::string kept = designToJson(d);
    EXPECT_NE(kept.find("\"version\": 2"), std::string::npos);
    EXPECT_EQ(parseDesign(kept, "t.json").directions.at(Direction::X).elastic.table, voidedCurve());

    auto error = [](const std::string& s) {
        try {
            parseDesign(s, "t.json");
        } catch (const InputError& err) {
            return std::string(err.what());
        }
        return std::string();
    };
    const std::string head = R"({"format": "bushing-design", "version": )";
    EXPECT_NE(error(head + R"(1, "directions": {"x": {"elastic": {"kind": "table"}}}})")
                  .find("needs \"version\": 2"),
              std::string::npos);
    EXPECT_NE(error(head + R"(2, "directions": {"x": {"elastic": {"kind": "table"}}}})")
                  .find("directions.x.elastic.table: missing"),
              std::string::npos);
    EXPECT_NE(
        error(head +
              R"(2, "directions": {"x": {"elastic": {"kind": "table", "table": [[0, 0], [1]]}}}})")
            .find("directions.x.elastic.table[1]"),
        std::string::npos);
    EXPECT_NE(error(head + R"(2, "directions": {"x": {"elastic": {"kind": "spline"}}}})")
                  .find("directions.x.elastic.kind"),
              std::string::npos);
}
