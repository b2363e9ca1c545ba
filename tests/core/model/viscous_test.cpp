// Viscous network: Maxwell branch energy per cycle, the exact exponential update at
// coarse steps, and the realisation of a fractional law by Maxwell branches.
#include "bushing/core/model/viscous.hpp"

#include <cmath>

#include "bushing/core/model/harmonic.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

namespace {
Model maxwellOnly(double k, double c, double cv = 0.0) {
    ModelParameters p;
    p.elastic = {1e-15, 1.0, 2.0, 0.0, 0.0, 1e-15};  // negligible spring
    p.friction = {0.0, 1.0};
    p.viscous.branches = {{k, c}};
    p.viscous.cvNsPerMm = cv;
    return Model(p);
}
}  // namespace

class MaxwellEnergy : public ::testing::TestWithParam<double> {};

TEST_P(MaxwellEnergy, TimeDomainLoopFromRestDissipatesPiX0SquaredImKv) {
    const double wt = GetParam();  // omega * tau
    const double k = 300.0, tau = 0.01, c = k * tau;
    const double w = wt / tau, f = radPerSToHz(w), x0 = 0.4;
    const Model m = maxwellOnly(k, c);
    // simulate from rest long enough for the transient to decay (>= 12 tau)
    const int n = 1024;
    const int cycles = std::max(3, static_cast<int>(std::ceil(12.0 * tau * f)) + 2);
    std::vector<double> t, x;
    for (int i = 0; i <= cycles * n; ++i) {
        t.push_back(i / (f * n));
        x.push_back(x0 * std::sin(2.0 * kPi * i / n));
    }
    const auto force = simulateHistory(m, t, x);
    const std::size_t s0 = static_cast<std::size_t>((cycles - 1) * n);
    const std::vector<double> tt(t.begin() + s0, t.end()), xx(x.begin() + s0, x.end()),
        ff(force.begin() + s0, force.end());
    const HarmonicResult h = analyseCycle(tt, xx, ff, f);
    const std::complex<double> kv = viscousStiffnessNPerMm(ViscousNetwork{{{k, c}}, 0.0}, w);
    EXPECT_TRUE(relNear(h.energyNmm, kPi * x0 * x0 * kv.imag(), 2e-3));
    EXPECT_TRUE(relNear(h.kStarNPerMm.real(), kv.real(), 2e-3));
    // the steady loop (periodic initial state) gives the same and closes
    const LoopResult l = simulateSteadyLoop(m, x0, f, n);
    EXPECT_TRUE(relNear(l.harmonic.energyNmm, kPi * x0 * x0 * kv.imag(), 2e-3));
    EXPECT_LT(l.closureErrorN, 1e-9 * l.peakForceN);
}

INSTANTIATE_TEST_SUITE_P(OmegaTau, MaxwellEnergy, ::testing::Values(0.05, 0.3, 1.0, 3.0, 20.0));

TEST(Maxwell, ExactUpdateIsStableAndExactForARampAtAnyStep) {
    // constant velocity from rest: F(t) = c v (1 - e^{-t/tau}), exact for any step
    const double k = 1000.0, c = 2.0, tau = c / k, v = 3.0;
    const Model m = maxwellOnly(k, c);
    for (double h : {0.1 * tau, tau, 10.0 * tau, 1000.0 * tau}) {
        ModelState s = m.initialState();
        for (int i = 1; i <= 50; ++i) {
            const double t = i * h;
            const double f = m.step(s, t, v * t, v);
            EXPECT_NEAR(f, c * v * (1.0 - std::exp(-t / tau)), 1e-9 * c * v)
                << "h/tau = " << h / tau;
        }
    }
}

TEST(Maxwell, ParallelDamperGivesPureLoss) {
    ViscousNetwork n;
    n.cvNsPerMm = 0.5;
    const auto k = viscousStiffnessNPerMm(n, 100.0);
    EXPECT_DOUBLE_EQ(k.real(), 0.0);
    EXPECT_DOUBLE_EQ(k.imag(), 50.0);
}

TEST(FractionalLaw, ThroughTargetRoundTrips) {
    // a loss angle of 30 deg is alpha * 90 deg
    const std::complex<double> t = std::polar(250.0, degToRad(30.0));
    const FractionalLaw law = fractionalLawThrough(t, 94.0);
    EXPECT_NEAR(law.alpha, 30.0 / 90.0, 1e-14);
    EXPECT_NEAR(std::abs(fractionalLawNPerMm(law, 94.0) - t), 0.0, 1e-10);
}

class Realisation : public ::testing::TestWithParam<double> {};

TEST_P(Realisation, StaysWithinOnePercentOfTheLawAcrossTheBandAndIsExactAtTheAnchor) {
    const FractionalLaw law{GetParam(), 80.0};
    for (auto [fqs, fcal] : {std::pair{0.03, 15.0}, std::pair{0.01, 30.0}, std::pair{0.1, 5.0}}) {
        const RealizationSpec spec = defaultRealization(fqs, fcal);
        const ViscousNetwork n = realizeFractionalLaw(law, spec);
        for (const auto& b : n.branches) {
            EXPECT_GT(b.kNPerMm, 0.0);
            EXPECT_GT(b.cNsPerMm, 0.0);
        }
        EXPECT_GE(n.cvNsPerMm, 0.0);
        double worst = 0.0;
        for (double f : logSpace(spec.fLowHz, spec.fHighHz, 400)) {
            const auto w = hzToRadPerS(f);
            const double e = std::abs(viscousStiffnessNPerMm(n, w) - fractionalLawNPerMm(law, w)) /
                             std::abs(fractionalLawNPerMm(law, w));
            worst = std::max(worst, e);
        }
        EXPECT_LT(worst, 0.01) << "alpha " << law.alpha << " band " << spec.fLowHz << "-"
                               << spec.fHighHz;
        const double wa = hzToRadPerS(spec.anchorHz);
        EXPECT_LT(std::abs(viscousStiffnessNPerMm(n, wa) - fractionalLawNPerMm(law, wa)),
                  1e-10 * std::abs(fractionalLawNPerMm(law, wa)));
    }
}

INSTANTIATE_TEST_SUITE_P(Alphas, Realisation,
                         ::testing::Values(0.02, 0.1, 0.2, 0.33, 0.5, 0.7, 0.85, 0.95, 1.0));

TEST(Realisation, IsDeterministicBitForBit) {
    const FractionalLaw law{0.3343, 54.5};
    const RealizationSpec spec = defaultRealization(0.03, 15.0);
    const ViscousNetwork a = realizeFractionalLaw(law, spec), b = realizeFractionalLaw(law, spec);
    ASSERT_EQ(a.branches.size(), b.branches.size());
    for (std::size_t i = 0; i < a.branches.size(); ++i) {
        EXPECT_EQ(a.branches[i].kNPerMm, b.branches[i].kNPerMm);
        EXPECT_EQ(a.branches[i].cNsPerMm, b.branches[i].cNsPerMm);
    }
    EXPECT_EQ(a.cvNsPerMm, b.cvNsPerMm);
}

namespace {
void expectSameNetwork(const ViscousNetwork& a, const ViscousNetwork& b) {
    ASSERT_EQ(a.branches.size(), b.branches.size());
    for (std::size_t i = 0; i < a.branches.size(); ++i) {
        EXPECT_EQ(a.branches[i].kNPerMm, b.branches[i].kNPerMm);
        EXPECT_EQ(a.branches[i].cNsPerMm, b.branches[i].cNsPerMm);
    }
    EXPECT_EQ(a.cvNsPerMm, b.cvNsPerMm);
}
}  // namespace

// The realizer reuses the last fit's set of branches as the start of the next: whatever the
// laws before, each network is realizeFractionalLaw's bit for bit (the Adams library rebuilds
// the network from (alpha, b, spec) alone). Laws near each other (a fixed point's passes),
// far apart (the set changes), and branch counts from 2 to 40.
TEST(Realisation, ReusedRealizerGivesTheNetworksOfFreshRealisations) {
    for (int branches : {2, 5, 16, 40}) {
        RealizationSpec spec = defaultRealization(0.03, 15.0);
        spec.branchCount = branches;
        FractionalLawRealizer realizer(spec);
        for (double alpha : {0.3343, 0.33431, 0.3342999, 0.02, 0.95, 1.0, 0.5, 0.5000001, 0.1}) {
            SCOPED_TRACE("branches " + std::to_string(branches) + ", alpha " +
                         std::to_string(alpha));
            const FractionalLaw law{alpha, 54.5};
            expectSameNetwork(realizer.realize(law), realizeFractionalLaw(law, spec));
        }
    }
}
