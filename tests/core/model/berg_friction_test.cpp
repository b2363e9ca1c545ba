// Berg friction: eqs 4.1-4.3 by definition, and the steady loop reached from the virgin
// state in the time domain against the thesis's closed forms 4.4 and 4.5.
#include "bushing/core/model/berg_friction.hpp"

#include <cmath>
#include <vector>

#include "bushing/core/model/harmonic.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

namespace {
// eq 4.4 and eq 4.5 exactly as printed in the thesis.
double eq44(double ffmax, double x2, double x0) {
    return ffmax / (2.0 * x2) * (std::sqrt(x2 * x2 + x0 * x0 + 6.0 * x2 * x0) - x2 - x0);
}
double eq45(double ffmax, double x2, double x0) {
    const double a0 = eq44(ffmax, x2, x0) / ffmax;
    return 2.0 * ffmax *
           (2.0 * x0 - x2 * std::pow(1.0 + a0, 2) *
                           std::log((x2 * (1.0 + a0) + 2.0 * x0) / (x2 * (1.0 + a0))));
}
}  // namespace

TEST(Berg, VirginCurveReachesHalfFfmaxAtX2) {
    FrictionParameters p{300.0, 0.4};
    EXPECT_NEAR(bergForceN(p, 0.0, 0.0, 0.4), 150.0, 1e-12);
    EXPECT_NEAR(bergForceN(p, 0.0, 0.0, -0.4), -150.0, 1e-12);
    EXPECT_NEAR(bergForceN(p, 0.0, 0.0, 1e6), 300.0, 1e-3);
    EXPECT_DOUBLE_EQ(bergForceN(p, 0.3, 120.0, 0.3), 120.0);  // eq 4.1
}

TEST(Berg, BranchesFollowEquations42And43) {
    FrictionParameters p{200.0, 0.5};
    const double xs = 0.2, ffs = 50.0, alpha = ffs / p.ffmaxN;
    const double up = 0.7, down = -0.6;
    EXPECT_NEAR(bergForceN(p, xs, ffs, up),
                ffs + (up - xs) / (p.x2Mm * (1 - alpha) + (up - xs)) * (p.ffmaxN - ffs), 1e-12);
    EXPECT_NEAR(bergForceN(p, xs, ffs, down),
                ffs + (down - xs) / (p.x2Mm * (1 + alpha) - (down - xs)) * (p.ffmaxN + ffs), 1e-12);
}

TEST(Berg, ReversalSetsTheReferenceState) {
    FrictionParameters p{100.0, 0.2};
    BergState s;
    bergStep(p, s, 0.5);
    const double top = bergStep(p, s, 1.0);
    bergStep(p, s, 0.9);  // reversal at x = 1.0
    EXPECT_DOUBLE_EQ(s.xsMm, 1.0);
    EXPECT_DOUBLE_EQ(s.ffsN, top);
    EXPECT_EQ(s.direction, -1);
}

class BergSteady : public ::testing::TestWithParam<double> {};

TEST_P(BergSteady, TimeDomainLoopFromVirginStateMatchesEq44AndEq45) {
    const double ratio = GetParam();  // x0 / x2
    const FrictionParameters p{250.0, 0.5};
    const double x0 = ratio * p.x2Mm;
    const int n = 4096, cycles = 40;
    BergState s;
    std::vector<double> t, x, f;
    for (int c = 0; c < cycles; ++c) {
        for (int k = (c == 0 ? 0 : 1); k <= n; ++k) {
            const double xx = x0 * std::sin(2.0 * kPi * k / n);
            const double ff = bergStep(p, s, xx);
            if (c == cycles - 1) {
                t.push_back(static_cast<double>(k) / n);
                x.push_back(xx);
                f.push_back(ff);
            }
        }
    }
    double peak = 0.0;
    for (double v : f) peak = std::max(peak, v);
    const HarmonicResult h = analyseCycle(t, x, f, 1.0);
    EXPECT_TRUE(relNear(peak, eq44(p.ffmaxN, p.x2Mm, x0), 5e-3));
    EXPECT_TRUE(relNear(h.energyNmm, eq45(p.ffmaxN, p.x2Mm, x0), 5e-3));
    // and the library's closed forms agree with the printed equations
    EXPECT_TRUE(relNear(bergSteadyPeakForceN(p, x0), eq44(p.ffmaxN, p.x2Mm, x0), 1e-12));
    EXPECT_TRUE(relNear(bergSteadyEnergyNmm(p, x0), eq45(p.ffmaxN, p.x2Mm, x0), 1e-10));
    // closed-form first harmonic against the time-domain harmonic analysis
    const auto k = bergFirstHarmonicNPerMm(p, x0);
    EXPECT_TRUE(relNear(k.real(), h.kStarNPerMm.real(), 5e-3));
    EXPECT_TRUE(relNear(k.imag(), h.kStarNPerMm.imag(), 5e-3));
    // energy identity W = pi x0^2 Im K
    EXPECT_TRUE(relNear(kPi * x0 * x0 * k.imag(), bergSteadyEnergyNmm(p, x0), 1e-12));
}

INSTANTIATE_TEST_SUITE_P(AmplitudeRatios, BergSteady, ::testing::Values(0.3, 1.0, 4.0, 10.0));

TEST(Berg, SteadyStartLoopClosesAndMatchesClosedFormHarmonic) {
    for (double ratio : {0.01, 0.3, 1.0, 4.0, 10.0, 100.0}) {
        const FrictionParameters p{250.0, 0.5};
        const double x0 = ratio * p.x2Mm;
        BergState s = bergSteadyStateAscending(p, x0);
        const int n = 8192;
        std::vector<double> t, x, f;
        for (int k = 0; k <= n; ++k) {
            const double xx = k == n ? 0.0 : x0 * std::sin(2.0 * kPi * k / n);
            t.push_back(static_cast<double>(k) / n);
            x.push_back(xx);
            f.push_back(k == 0 ? s.lastForceN : bergStep(p, s, xx));
        }
        EXPECT_NEAR(f.back(), f.front(), 1e-9 * p.ffmaxN) << ratio;
        const HarmonicResult h = analyseCycle(t, x, f, 1.0);
        const auto k = bergFirstHarmonicNPerMm(p, x0);
        EXPECT_TRUE(relNear(std::abs(k), h.kDynNPerMm, 1e-4)) << ratio;
        EXPECT_NEAR(std::arg(k), std::arg(h.kStarNPerMm), 1e-4) << ratio;
    }
}

TEST(Berg, LoopShapeIsMonotonicInAmplitudeRatio) {
    double lastAngle = 0.0, lastEnergy = 0.0;
    for (double s = 1e-4; s < 1e5; s *= 1.5) {
        const double a = std::arg(bergShape(s));
        const double e = bergEnergyRatio(s);
        EXPECT_GT(a, lastAngle) << s;
        EXPECT_GT(e, lastEnergy) << s;
        EXPECT_LT(a, kPi / 2);
        EXPECT_LT(e, 4.0);
        lastAngle = a;
        lastEnergy = e;
    }
    EXPECT_GT(radToDeg(std::arg(bergShape(1e5))), 89.0);
    EXPECT_GT(bergEnergyRatio(1e5), 3.99);
    EXPECT_LT(bergEnergyRatio(1e-4), 1e-3);
}
