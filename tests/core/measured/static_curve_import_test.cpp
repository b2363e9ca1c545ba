// A static curve read off a test file (issue 24): a loop's centre line recovers the elastic
// curve under a friction offset and noise; a single branch gives its points; the measured
// importer's column rules (aliases, units, units rows, decimal commas) hold.
#include "bushing/core/measured/static_curve_import.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "bushing/core/model/elastic.hpp"
#include "bushing/core/support/errors.hpp"

using namespace bushing::core;

namespace {

ElasticCurve knownCurve() {
    ElasticParameters p;
    p.kind = ElasticKind::PolynomialAsymmetric;
    p.kNPerMm = 500.0;
    p.x1Mm = 1.0;
    p.x2Mm = 2.0;
    p.c1NPerMm3 = 30.0;
    p.c2NPerMm3 = 80.0;
    p.x1NegMm = 0.5;
    p.x2NegMm = 1.5;
    p.c1NegNPerMm3 = 60.0;
    p.c2NegNPerMm3 = 200.0;
    p.kmaxNPerMm = p.kmaxNegNPerMm = 1e9;
    return ElasticCurve(p);
}

// x = A sin(2 pi t) over `cycles`, F = curve(x) +- friction (the sign of the velocity) + noise
struct Record {
    std::vector<double> x, f;
};
Record syntheticLoop(const ElasticCurve& c, double amplitudeMm, double frictionN, double noiseN,
                     int cycles = 3, int perCycle = 600) {
    std::mt19937 rng(24);
    std::normal_distribution<double> noise(0.0, noiseN);
    Record r;
    for (int i = 0; i <= cycles * perCycle; ++i) {
        const double phase = 2.0 * std::numbers::pi * i / perCycle;
        const double x = amplitudeMm * std::sin(phase);
        const double v = std::cos(phase);
        r.x.push_back(x + noise(rng) * 1e-5);
        r.f.push_back(c.forceN(x) + (v >= 0.0 ? frictionN : -frictionN) + noise(rng));
    }
    return r;
}

double peak(const ElasticCurve& c, double a) {
    return std::max(std::abs(c.forceN(a)), std::abs(c.forceN(-a)));
}

void expectStrictlyIncreasing(const std::vector<ElasticPoint>& t) {
    for (std::size_t i = 1; i < t.size(); ++i) {
        EXPECT_GT(t[i].deflectionMm, t[i - 1].deflectionMm) << "row " << i + 1;
        EXPECT_GT(t[i].forceN, t[i - 1].forceN) << "row " << i + 1;
    }
}

std::string csv(const Record& r, const std::string& header, double xScale = 1.0,
                double fScale = 1.0) {
    std::ostringstream s;
    s.precision(10);
    s << header << '\n';
    for (std::size_t i = 0; i < r.x.size(); ++i)
        s << r.x[i] * xScale << ',' << r.f[i] * fScale << '\n';
    return s.str();
}

}  // namespace

TEST(StaticCurveImport, LoopCentreLineRecoversTheCurveUnderFrictionAndNoise) {
    const ElasticCurve c = knownCurve();
    const double a = 3.0;
    const double fp = peak(c, a);
    // friction 10 % of peak: a table read off one branch would be off by that much
    const Record r = syntheticLoop(c, a, 0.10 * fp, 0.005 * fp);
    const std::vector<ElasticPoint> t = loopCentreLine(r.x, r.f);
    ASSERT_EQ(t.size(), static_cast<std::size_t>(kStaticTablePoints));
    EXPECT_NEAR(t.front().deflectionMm, -a, 0.05);
    EXPECT_NEAR(t.back().deflectionMm, a, 0.05);
    expectStrictlyIncreasing(t);
    for (const ElasticPoint& p : t)
        EXPECT_NEAR(p.forceN, c.forceN(p.deflectionMm), 0.01 * fp) << "at x = " << p.deflectionMm;
}

TEST(StaticCurveImport, RunsSplitAtReversalsNotAtNoise) {
    const ElasticCurve c = knownCurve();
    const Record r = syntheticLoop(c, 2.0, 50.0, 1.0, 2, 400);
    // 2 cycles from 0: up, down, up, down, up
    const auto runs = deflectionRuns(r.x, 0.04);
    ASSERT_EQ(runs.size(), 5u);
    EXPECT_TRUE(runs[0].increasing);
    EXPECT_FALSE(runs[1].increasing);
    EXPECT_EQ(runs.back().end, r.x.size());
    for (std::size_t i = 1; i < runs.size(); ++i) EXPECT_EQ(runs[i].begin, runs[i - 1].end);
}

TEST(StaticCurveImport, CsvLoopGivesTheCentreLineAsTable) {
    const ElasticCurve c = knownCurve();
    const double fp = peak(c, 3.0);
    const Record r = syntheticLoop(c, 3.0, 0.1 * fp, 0.002 * fp);
    // metres and kilonewtons in the header, a time column the import does not need
    const StaticCurveImport im =
        importStaticCurve("# rig 7\n" + csv(r, "Weg [m],Kraft [kN]", 1e-3, 1e-3), "loop.csv");
    EXPECT_EQ(im.shape, StaticCurveImport::Shape::Loop);
    EXPECT_EQ(im.samples, r.x.size());
    EXPECT_EQ(im.motion, MeasuredMotion::Translational);
    ASSERT_EQ(im.points.size(), static_cast<std::size_t>(kStaticTablePoints));
    for (const ElasticPoint& p : im.points)
        EXPECT_NEAR(p.forceN, c.forceN(p.deflectionMm), 0.01 * fp) << "at x = " << p.deflectionMm;
}

TEST(StaticCurveImport, SlowTestBranchGivesItsPoints) {
    const ElasticCurve c = knownCurve();
    std::string text = "deflection;force\nmm;N\n";
    std::vector<double> xs;
    for (int i = 0; i <= 12; ++i) {
        const double x = -3.0 + 0.5 * i;
        xs.push_back(x);
        std::string row = std::to_string(x) + ";" + std::to_string(c.forceN(x));
        for (char& ch : row)
            if (ch == '.') ch = ',';  // decimal commas with ';'
        text += row + "\n";
    }
    const StaticCurveImport im = importStaticCurve(text, "slow.csv");
    EXPECT_EQ(im.shape, StaticCurveImport::Shape::Branch);
    ASSERT_EQ(im.points.size(), xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
        EXPECT_NEAR(im.points[i].deflectionMm, xs[i], 1e-5);
        EXPECT_NEAR(im.points[i].forceN, c.forceN(xs[i]), 1e-3);
    }
}

TEST(StaticCurveImport, LongNoisyBranchIsAveragedOntoTheTable) {
    const ElasticCurve c = knownCurve();
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 5.0);
    Record r;
    for (int i = 0; i <= 2000; ++i) {  // unloading from +3 to -3 mm
        const double x = 3.0 - 6.0 * i / 2000.0;
        r.x.push_back(x);
        r.f.push_back(c.forceN(x) + noise(rng));
    }
    const StaticCurveImport im = importStaticCurve(csv(r, "disp,force"), "noisy.csv");
    EXPECT_EQ(im.shape, StaticCurveImport::Shape::Branch);
    ASSERT_EQ(im.points.size(), static_cast<std::size_t>(kStaticTablePoints));
    expectStrictlyIncreasing(im.points);
    for (const ElasticPoint& p : im.points)
        EXPECT_NEAR(p.forceN, c.forceN(p.deflectionMm), 0.005 * peak(c, 3.0));
}

TEST(StaticCurveImport, RefusesWhatIsNoCurve) {
    const auto message = [](const std::string& text) {
        try {
            importStaticCurve(text, "bad.csv");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message("time,disp\n0,1\n1,2\n2,3\n").find("displacement and a force"),
              std::string::npos);
    EXPECT_NE(message("disp,force\n0,1\n1,x\n2,3\n").find("bad.csv:3:2:"), std::string::npos);
    EXPECT_NE(message("disp,force\n0,1\n1,2\n").find("at least 3"), std::string::npos);
    EXPECT_NE(message("disp,force\n0,3\n1,2\n2,1\n").find("falls"), std::string::npos);
}
