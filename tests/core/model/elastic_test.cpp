// Elastic element: closed forms for the linear and cubic pieces, continuity at the
// Kmax cap, and the first harmonic against an independent brute-force integral.
#include "bushing/core/model/elastic.hpp"

#include <cmath>

#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

TEST(Elastic, LinearWhenNoHardening) {
    ElasticParameters p{500.0, 1.0, 2.0, 0.0, 0.0, 500.0};
    ElasticCurve c(p);
    for (double x : {-3.0, -0.2, 0.0, 0.7, 4.0}) EXPECT_NEAR(c.forceN(x), 500.0 * x, 1e-9);
    EXPECT_TRUE(relNear(elasticFirstHarmonicNPerMm(c, 2.5), 500.0, 1e-12));
}

TEST(Elastic, CubicTermsFollowTheDocumentedReading) {
    ElasticParameters p{600.0, 1.0, 2.5, 20.0, 150.0, 1e9};
    ElasticCurve c(p);
    // g(u) = K u + c1 <u-x1>^3 + c2 <u-x2>^3, odd in x
    EXPECT_NEAR(c.forceN(0.8), 480.0, 1e-9);
    EXPECT_NEAR(c.forceN(2.0), 1200.0 + 20.0 * 1.0, 1e-9);
    EXPECT_NEAR(c.forceN(3.0), 1800.0 + 20.0 * 8.0 + 150.0 * 0.125, 1e-9);
    EXPECT_NEAR(c.forceN(-3.0), -c.forceN(3.0), 1e-9);
    EXPECT_GT(c.capStartMm(), 20.0);  // Kmax = 1e9 is reached only far out
}

TEST(Elastic, KmaxCapContinuesWithContinuousValueAndSlope) {
    ElasticParameters p{600.0, 1.0, 2.5, 20.0, 150.0, 3000.0};
    ElasticCurve c(p);
    const double u = c.capStartMm();
    ASSERT_TRUE(std::isfinite(u));
    ASSERT_GT(u, p.x2Mm);
    // the uncapped tangent reaches Kmax exactly there
    const double tangent = p.kNPerMm + 3.0 * p.c1NPerMm3 * std::pow(u - p.x1Mm, 2) +
                           3.0 * p.c2NPerMm3 * std::pow(u - p.x2Mm, 2);
    EXPECT_TRUE(relNear(tangent, p.kmaxNPerMm, 1e-12));
    const double e = 1e-7;
    EXPECT_NEAR(c.forceN(u + e) - c.forceN(u - e), 2 * e * p.kmaxNPerMm, 1e-6);
    EXPECT_NEAR(c.tangentNPerMm(u + 1.0), p.kmaxNPerMm, 1e-12);
    EXPECT_NEAR(c.forceN(u + 1.0) - c.forceN(u), p.kmaxNPerMm, 1e-9);
}

TEST(Elastic, FirstHarmonicOfACubicIsClosedForm) {
    // g = K u + c u^3 (x1 = 0): first harmonic K + (3/4) c x0^2
    ElasticParameters p{400.0, 0.0, 100.0, 30.0, 0.0, 1e12};
    ElasticCurve c(p);
    for (double x0 : {0.2, 1.0, 3.0})
        EXPECT_TRUE(
            relNear(elasticFirstHarmonicNPerMm(c, x0), 400.0 + 0.75 * 30.0 * x0 * x0, 1e-12));
}

class ElasticHarmonic : public ::testing::TestWithParam<double> {};

TEST_P(ElasticHarmonic, MatchesBruteForceIntegral) {
    ElasticParameters p{600.0, 1.0, 2.5, 20.0, 150.0, 3000.0};
    ElasticCurve c(p);
    const double x0 = GetParam();
    const int n = 200000;
    double s = 0.0;
    for (int k = 0; k < n; ++k) {
        const double t = 2.0 * kPi * (k + 0.5) / n;
        s += c.forceN(x0 * std::sin(t)) * std::sin(t);
    }
    const double brute = s * (2.0 * kPi / n) / (kPi * x0);
    EXPECT_TRUE(relNear(elasticFirstHarmonicNPerMm(c, x0), brute, 1e-8));
}

INSTANTIATE_TEST_SUITE_P(Amplitudes, ElasticHarmonic,
                         ::testing::Values(0.5, 1.2, 2.0, 3.0, 5.0, 8.0));

TEST(Units, ConversionsRoundTrip) {
    EXPECT_DOUBLE_EQ(degToRad(180.0), kPi);
    EXPECT_DOUBLE_EQ(radToDeg(kPi / 2), 90.0);
    EXPECT_DOUBLE_EQ(hzToRadPerS(1.0), 2.0 * kPi);
    EXPECT_DOUBLE_EQ(radPerSToHz(hzToRadPerS(15.0)), 15.0);
    EXPECT_DOUBLE_EQ(mToMm(0.0025), 2.5);
    EXPECT_DOUBLE_EQ(mmToM(2.5), 0.0025);
    EXPECT_DOUBLE_EQ(nPerMToNPerMm(600000.0), 600.0);
    EXPECT_DOUBLE_EQ(kNToN(1.5), 1500.0);
}
