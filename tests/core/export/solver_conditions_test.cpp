// The models under the conditions a vehicle solver imposes (issue 13): a static preload,
// a start from rest at the first sample's displacement, and time columns that are only
// strictly increasing (rig-style rounded, jittering time stamps).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/harmonic.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "field_instance.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::adams::FieldInstance;
using bushing::core::test::relNear;

namespace {

// The static force of a design at x from rest: the elastic curve (friction is virgin, the
// rate-dependent elements relaxed), for linear k x, for hydro k_static x.
double staticForceN(const DirectionDesign& d, double xMm) {
    switch (d.type) {
        case BushingType::Linear:
            return d.linear.kNPerMm * xMm;
        case BushingType::Hydro:
            return d.hydro.kStaticNPerMm * xMm;
        case BushingType::Rubber:
            break;
    }
    return ElasticCurve(d.elastic).forceN(xMm);
}

}  // namespace

TEST(SolverConditions, EveryModelHeldAtAPreloadFromTheFirstSampleGivesTheStaticForce) {
    // held at 1 mm from the first sample for 2 s at 1 kHz: the static force from the start
    // (the hydro fluid column relaxed, not k_high x relaxing), in the core and the library
    for (const test::ModelKind& k : test::everyModel()) {
        const CalibrationResult c = calibrate(k.design);
        ASSERT_TRUE(c.ok()) << k.label;
        const Model m(c.parameters);
        const double x = 1.0, expected = staticForceN(k.design, x);
        std::vector<double> t, xs;
        for (int i = 0; i <= 2000; ++i) {
            t.push_back(0.3 + i * 1e-3);
            xs.push_back(x);
        }
        const auto f = simulateHistory(m, t, xs);
        double worst = 0.0;
        for (double fk : f) worst = std::max(worst, std::abs(fk - expected));
        EXPECT_LT(worst, 1e-9 * std::abs(expected)) << k.label << ": static " << expected << " N";
        const auto par = encodeParList(c.parameters, k.design.routine, Direction::X,
                                       UnitSystem::MmNS, k.design.type);
        FieldInstance fi(par.data(), static_cast<int>(par.size()));
        double disp[6] = {x}, velo[6] = {}, field[6], dfd[36], dfv[36], libWorst = 0.0;
        for (double tk : t) {
            fi.evaluate(tk, disp, velo, false, 0, field, dfd, dfv);
            libWorst = std::max(libWorst, std::abs(-field[0] - expected));
        }
        EXPECT_LT(libWorst, 1e-9 * std::abs(expected)) << k.label << " (library)";
    }
    // the hydro numbers of the issue: 400 N at 1 mm, not 1,100 N relaxing
    EXPECT_NEAR(staticForceN(test::everyModel().back().design, 1.0), 400.0, 1e-12);
}

namespace {
// Last of `cycles` cycles of x = c + a sin(2 pi f t) from rest at c, 400 samples per cycle.
HarmonicResult historyLoop(const Model& m, double c, double a, double f, int cycles = 6) {
    const int n = 400;
    std::vector<double> t, x;
    for (int k = 0; k <= cycles * n; ++k) {
        t.push_back(k / (f * n));
        x.push_back(c + a * std::sin(2.0 * kPi * k / n));
    }
    const auto force = simulateHistory(m, t, x);
    const auto s0 = static_cast<std::ptrdiff_t>((cycles - 1) * n);
    return analyseCycle({t.begin() + s0, t.end()}, {x.begin() + s0, x.end()},
                        {force.begin() + s0, force.end()}, f);
}
}  // namespace

TEST(SolverConditions, LoopsAboutAPreloadEqualTheUnloadedLoopsForEveryModel) {
    // 0.5 mm loops about 0.25 and 0.5 mm: inside the linear part of the elastic curve
    // (x1 = 1 mm), where nothing of the model may depend on the offset
    for (const test::ModelKind& k : test::everyModel()) {
        const Model m(calibrate(k.design).parameters);
        for (double f : {5.0, 15.0}) {
            const HarmonicResult unloaded = historyLoop(m, 0.0, 0.5, f);
            for (double c : {0.25, 0.5}) {
                const HarmonicResult loaded = historyLoop(m, c, 0.5, f);
                EXPECT_TRUE(relNear(loaded.kDynNPerMm, unloaded.kDynNPerMm, 0.01))
                    << k.label << " " << f << " Hz about " << c << " mm";
                EXPECT_NEAR(loaded.lossAngleDeg, unloaded.lossAngleDeg, 0.2)
                    << k.label << " " << f << " Hz about " << c << " mm";
                std::printf("%-18s %4.1f Hz about %.2f mm: K_dyn %+.1e, loss angle %+.1e deg\n",
                            k.label, f, c, loaded.kDynNPerMm / unloaded.kDynNPerMm - 1.0,
                            loaded.lossAngleDeg - unloaded.lossAngleDeg);
            }
        }
    }
}

namespace {
// A rig's time column: 1 kHz nominal, each stamp jittered by up to +-`jitter` of the step,
// written with ten significant digits.
std::vector<double> rigTimes(int n, double jitter, unsigned seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::vector<double> t;
    for (int k = 0; k < n; ++k) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.10g", 1.234 + (k + u(g)) * 1e-3);
        t.push_back(std::stod(buf));
    }
    return t;
}
}  // namespace

TEST(SolverConditions, EveryModelTakesRigStyleTimeColumns) {
    // 5 Hz, 0.5 mm for 2 s on rounded and on jittering stamps: every model runs, and its
    // last cycle is the loop on exact uniform time (the spring-pot of fractional-kv by its
    // Maxwell realisation on jittering stamps, within the realisation's accuracy)
    const int n = 2001;
    const double f = 5.0, a = 0.5;
    const std::vector<double> exact = [&] {
        std::vector<double> t;
        for (int k = 0; k < n; ++k) t.push_back(1.234 + k * 1e-3);
        return t;
    }();
    for (const test::ModelKind& k : test::everyModel()) {
        const Model m(calibrate(k.design).parameters);
        auto lastCycle = [&](const std::vector<double>& t) {
            std::vector<double> x;
            for (double tk : t) x.push_back(a * std::sin(2.0 * kPi * f * (tk - t[0])));
            const auto force = simulateHistory(m, t, x);
            for (double fk : force) EXPECT_TRUE(std::isfinite(fk)) << k.label;
            // the cycle from t_end - 1/f (the samples nearest to it)
            std::size_t s0 = 0;
            while (t[s0] < t.back() - 1.0 / f) ++s0;
            std::vector<double> tc(t.begin() + static_cast<std::ptrdiff_t>(s0), t.end());
            std::vector<double> xc(x.begin() + static_cast<std::ptrdiff_t>(s0), x.end());
            std::vector<double> fc(force.begin() + static_cast<std::ptrdiff_t>(s0), force.end());
            return analyseCycle(tc, xc, fc, 1.0 / (tc.back() - tc.front()));
        };
        const HarmonicResult ref = lastCycle(exact);
        const std::vector<double> rounded = rigTimes(n, 0.0, 1), jittered = rigTimes(n, 0.2, 2);
        const bool springPot = k.design.routine == Routine::FractionalKelvinVoigt &&
                               k.design.type == BushingType::Rubber;
        EXPECT_EQ(springPotMethodFor(m, rounded),
                  springPot ? SpringPotMethod::GrunwaldLetnikov : SpringPotMethod::None);
        EXPECT_EQ(springPotMethodFor(m, jittered),
                  springPot ? SpringPotMethod::MaxwellNetwork : SpringPotMethod::None);
        const HarmonicResult r = lastCycle(rounded), j = lastCycle(jittered);
        EXPECT_TRUE(relNear(r.kDynNPerMm, ref.kDynNPerMm, 1e-4)) << k.label;
        EXPECT_NEAR(r.lossAngleDeg, ref.lossAngleDeg, 0.01) << k.label;
        EXPECT_TRUE(relNear(j.kDynNPerMm, ref.kDynNPerMm, 0.01)) << k.label;
        EXPECT_NEAR(j.lossAngleDeg, ref.lossAngleDeg, 0.2) << k.label;
        std::printf("%-18s jittering stamps: K_dyn %+.1e, loss angle %+.3f deg\n", k.label,
                    j.kDynNPerMm / ref.kDynNPerMm - 1.0, j.lossAngleDeg - ref.lossAngleDeg);
    }
}

TEST(SolverConditions, SpringPotOnJitteringStampsIsTheLibrarysMaxwellRealisation) {
    // the fractional-kv history on a jittering time column equals the FIESUB library's
    // forces on the same history (both run the Maxwell realisation of the law)
    DirectionDesign d = test::defaultRubber();
    d.routine = Routine::FractionalKelvinVoigt;
    const CalibrationResult c = calibrate(d);
    const Model m(c.parameters);
    const std::vector<double> t = rigTimes(3000, 0.3, 3);
    std::vector<double> x;
    for (double tk : t)
        x.push_back(0.4 + 0.5 * std::sin(2.0 * kPi * 7.0 * (tk - t[0])) +
                    0.1 * std::sin(2.0 * kPi * 31.0 * (tk - t[0])));
    const auto f = simulateHistory(m, t, x);
    const auto par = encodeParList(c.parameters, d.routine, Direction::X, UnitSystem::MmNS);
    FieldInstance fi(par.data(), static_cast<int>(par.size()));
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36], worst = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        // the velocity simulateHistory gives the parallel damper: 3-point, one-sided at ends
        const std::size_t km = k == 0 ? 0 : k - 1, kp = k + 1 == t.size() ? k : k + 1;
        if (k == 0 || kp == k) {
            velo[0] = (x[kp] - x[km]) / (t[kp] - t[km]);
        } else {
            const double hm = t[k] - t[km], hp = t[kp] - t[k];
            velo[0] = ((x[kp] - x[k]) / hp * hm + (x[k] - x[km]) / hm * hp) / (hm + hp);
        }
        disp[0] = x[k];
        fi.evaluate(t[k], disp, velo, false, 0, field, dfd, dfv);
        worst = std::max(worst, std::abs(-field[0] - f[k]));
        peak = std::max(peak, std::abs(f[k]));
    }
    EXPECT_LT(worst, 1e-9 * peak);
    EXPECT_FALSE(springPotMethodNote(SpringPotMethod::MaxwellNetwork).empty());
}

TEST(SolverConditions, PeriodicResponseTakesAJitteringPeriodForEveryModel) {
    // one period of a 5 Hz, 0.5 mm sine on uniform and on jittering stamps (the measured
    // comparisons run rig cycles through simulatePeriodic): the same loop
    const double f = 5.0, a = 0.5;
    const int m = 200;
    std::mt19937 g(5);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    std::vector<double> tu, tj;
    for (int k = 0; k <= m; ++k) {
        tu.push_back(k / (f * m));
        tj.push_back((k + (k == 0 || k == m ? 0.0 : u(g))) / (f * m));
    }
    for (const test::ModelKind& k : test::everyModel()) {
        const Model model(calibrate(k.design).parameters);
        auto loop = [&](const std::vector<double>& t) {
            std::vector<double> x;
            for (double tk : t) x.push_back(a * std::sin(2.0 * kPi * f * tk));
            x.back() = x.front();
            return analyseCycle(t, x, simulatePeriodic(model, t, x), f);
        };
        const HarmonicResult ru = loop(tu), rj = loop(tj);
        EXPECT_TRUE(relNear(rj.kDynNPerMm, ru.kDynNPerMm, 0.01)) << k.label;
        EXPECT_NEAR(rj.lossAngleDeg, ru.lossAngleDeg, 0.2) << k.label;
    }
}
