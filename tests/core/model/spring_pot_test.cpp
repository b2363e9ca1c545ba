// Fractional spring-pot: Grunwald-Letnikov against closed forms.
#include "bushing/core/model/spring_pot.hpp"

#include <cmath>
#include <vector>

#include "bushing/core/model/harmonic.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

class SpringPotRamp : public ::testing::TestWithParam<double> {};

TEST_P(SpringPotRamp, DerivativeOfARampIsClosedForm) {
    // D^alpha t = t^(1-alpha) / Gamma(2-alpha)
    const double alpha = GetParam(), b = 2.0, h = 1e-4;
    const int n = 10000;
    GrunwaldLetnikov gl({b, alpha}, h, n);
    double f = 0.0;
    for (int k = 0; k <= n; ++k) f = gl.step(k * h);
    const double t = n * h;
    EXPECT_TRUE(relNear(f, b * std::pow(t, 1.0 - alpha) / std::tgamma(2.0 - alpha), 1e-3));
}

INSTANTIATE_TEST_SUITE_P(Orders, SpringPotRamp, ::testing::Values(0.1, 0.3, 0.5, 0.8));

TEST(SpringPot, LongSineSettlesOnBTimesIOmegaToTheAlpha) {
    const SpringPotParameters p{5.0, 0.4};
    const double f = 2.0, x0 = 1.0;
    const int n = 256, cycles = 40;
    GrunwaldLetnikov gl(p, 1.0 / (f * n), static_cast<std::size_t>(n * cycles + 1));
    std::vector<double> t, x, force;
    for (int k = 0; k <= n * cycles; ++k) {
        const double xx = x0 * std::sin(2.0 * kPi * k / n);
        const double ff = gl.step(xx);
        if (k >= n * (cycles - 1)) {
            t.push_back(k / (f * n));
            x.push_back(xx);
            force.push_back(ff);
        }
    }
    const HarmonicResult h = analyseCycle(t, x, force, f);
    const auto k = springPotStiffnessNPerMm(p, hzToRadPerS(f));
    EXPECT_TRUE(relNear(h.kDynNPerMm, std::abs(k), 1e-2));
    EXPECT_NEAR(h.lossAngleDeg, 0.4 * 90.0, 0.3);
    // the steady loop uses the infinite-memory steady state of the same operator
    ModelParameters mp;
    mp.elastic = {1e-12, 1.0, 2.0, 0.0, 0.0, 1e-12};
    mp.springPot = p;
    const LoopResult l = simulateSteadyLoop(Model(mp), x0, f, n);
    EXPECT_TRUE(relNear(l.harmonic.kDynNPerMm, h.kDynNPerMm, 1e-2));
    EXPECT_NEAR(l.harmonic.lossAngleDeg, h.lossAngleDeg, 0.3);
}

TEST(SpringPot, MemoryTailWeightBoundsTheTruncationAndShrinks) {
    const SpringPotParameters p{1.0, 0.5};
    const double tail100 = GrunwaldLetnikov(p, 1e-3, 100).memoryTailWeight();
    const double tail10000 = GrunwaldLetnikov(p, 1e-3, 10000).memoryTailWeight();
    EXPECT_GT(tail100, tail10000);
    // sum_{j>L}|w_j| ~ L^-alpha / Gamma(1-alpha) for large L
    EXPECT_TRUE(relNear(tail10000, std::pow(10000.0, -0.5) / std::tgamma(0.5), 0.02));
}

TEST(SpringPot, TruncatedMemoryErrorAgainstTheExactLawIsBoundedByTheTailWeight) {
    // steady sine through a memory of L samples: the first-harmonic error against
    // b (i w)^alpha shrinks with L and stays below b h^-alpha x0 * tail(L) (+ the
    // discretisation error of the full sum)
    const SpringPotParameters p{5.0, 0.4};
    const double f = 2.0, x0 = 1.0, h = 1.0 / (f * 256);
    const auto exact = springPotStiffnessNPerMm(p, hzToRadPerS(f));
    double lastErr = 1e300;
    for (std::size_t L : {64u, 512u, 4096u}) {
        GrunwaldLetnikov gl(p, h, L);
        std::vector<double> t, x, force;
        const int n = 256, cycles = 60;
        for (int k = 0; k <= n * cycles; ++k) {
            const double xx = x0 * std::sin(2.0 * kPi * k / n);
            const double ff = gl.step(xx);
            if (k >= n * (cycles - 1)) {
                t.push_back(k * h);
                x.push_back(xx);
                force.push_back(ff);
            }
        }
        const HarmonicResult hr = analyseCycle(t, x, force, f);
        const double err = std::abs(hr.kStarNPerMm - exact);
        const double bound = p.bNsAlphaPerMm * std::pow(h, -p.alpha) * gl.memoryTailWeight() * 2.0 +
                             0.02 * std::abs(exact);
        EXPECT_LT(err, bound) << "L = " << L;
        EXPECT_LT(err, lastErr) << "L = " << L;
        std::printf("GL memory %zu samples: |K - b(iw)^a| / |b(iw)^a| = %.3g (tail weight %.3g)\n",
                    L, err / std::abs(exact), gl.memoryTailWeight());
        lastErr = err;
    }
}
