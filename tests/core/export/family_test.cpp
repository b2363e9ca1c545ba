// The bushing family: linear and hydro types, six directions with same_as, and the
// Adams export of every type.
#include <cmath>

#include "bushing/core/design/validity.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "field_instance.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::adams::FieldInstance;
using bushing::core::test::relNear;

namespace {
DirectionDesign hydro(double ks, double fp, double dp, double kh) {
    DirectionDesign d;
    d.type = BushingType::Hydro;
    d.hydro = {ks, fp, dp, kh};
    return d;
}
}  // namespace

TEST(Linear, StiffnessAndDampingByCoefficientOrLossAngle) {
    DirectionDesign d;
    d.type = BushingType::Linear;
    d.linear.kNPerMm = 800.0;
    d.linear.cNsPerMm = 0.5;
    CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    const Model m(c.parameters);
    const auto k = m.equivalentStiffnessNPerMm(hzToRadPerS(10.0), 1.0);
    EXPECT_NEAR(k.real(), 800.0, 1e-9);
    EXPECT_NEAR(k.imag(), hzToRadPerS(10.0) * 0.5, 1e-9);
    // by loss angle: tan(delta) = c w / k at the given frequency, in time-domain loops too
    d.linear.byLossAngle = true;
    d.linear.lossAngleDeg = 6.0;
    d.linear.frequencyHz = 15.0;
    c = calibrate(d);
    ASSERT_TRUE(c.ok());
    const LoopResult l = simulateSteadyLoop(Model(c.parameters), 0.5, 15.0);
    EXPECT_NEAR(l.harmonic.lossAngleDeg, 6.0, 0.01);
    EXPECT_TRUE(relNear(l.harmonic.kStarNPerMm.real(), 800.0, 1e-4));
    d.linear.kNPerMm = -5.0;
    EXPECT_FALSE(calibrate(d).ok());
}

struct HydroCase {
    double ks, fp, dp, kh;
};
void PrintTo(const HydroCase& h, std::ostream* os) {
    *os << h.ks << "_" << h.fp << "Hz_" << h.dp << "deg_" << h.kh;
}
class Hydro : public ::testing::TestWithParam<HydroCase> {};

TEST_P(Hydro, ReproducesPeakFrequencyAndAngleInSweepAndLoops) {
    const HydroCase h = GetParam();
    const CalibrationResult c = calibrate(hydro(h.ks, h.fp, h.dp, h.kh));
    ASSERT_TRUE(c.ok()) << formatIssue(c.issues.at(0));
    const Model m(c.parameters);
    // locate the peak on a fine equivalent-linear sweep (independent of the calibration's search)
    double bestF = 0, bestD = -1e9;
    for (double f : logSpace(h.fp / 10.0, h.fp * 10.0, 20001)) {
        const double dd = frequencySweep(m, 1.0, {f})[0].lossAngleDeg;
        if (dd > bestD) {
            bestD = dd;
            bestF = f;
        }
    }
    EXPECT_TRUE(relNear(bestF, h.fp, 0.01)) << bestF;
    EXPECT_NEAR(bestD, h.dp, 0.2);
    // static and high-frequency stiffness
    EXPECT_TRUE(relNear(frequencySweep(m, 1.0, {h.fp / 1000.0})[0].kDynNPerMm, h.ks, 1e-3));
    EXPECT_TRUE(relNear(frequencySweep(m, 1.0, {h.fp * 1000.0})[0].kDynNPerMm, h.kh, 2e-3));
    // the time-domain loop at the peak shows the same angle
    const LoopResult l = simulateSteadyLoop(m, 1.0, h.fp, 2048);
    EXPECT_NEAR(l.harmonic.lossAngleDeg, h.dp, 0.2);
    EXPECT_LT(l.closureErrorN, 1e-6 * l.peakForceN);
}

INSTANTIATE_TEST_SUITE_P(Designs, Hydro,
                         ::testing::Values(HydroCase{400, 12, 35, 1100},
                                           HydroCase{300, 8, 55, 1500},
                                           HydroCase{1000, 20, 20, 1600},
                                           HydroCase{500, 3, 70, 2000}));

TEST(Hydro, UnreachablePeakAndOrderErrors) {
    // k_high / k_static = 2: a fully damped track already peaks at atan(1 / (2 sqrt 2)) = 19.47 deg
    EXPECT_NEAR(hydroMinPeakLossAngleDeg(500, 1000),
                radToDeg(std::atan(1.0 / (2.0 * std::sqrt(2.0)))), 1e-9);
    auto issues = validate(hydro(500, 10, 15, 1000));
    ASSERT_TRUE(hasErrors(issues));
    EXPECT_NE(issues[0].message.find("unreachable"), std::string::npos) << issues[0].message;
    EXPECT_FALSE(hasErrors(validate(hydro(500, 10, 25, 1000))));
    issues = validate(hydro(500, 10, 25, 400));
    ASSERT_TRUE(hasErrors(issues));
    EXPECT_EQ(issues[0].inputs[0], "hydro.k_high");
}

TEST(Hydro, TimeDomainHistoryAgreesWithTheSteadyLoop) {
    const Model m(calibrate(hydro(400, 12, 35, 1100)).parameters);
    const double f = 12.0, a = 0.8;
    const int n = 512, cycles = 30;
    std::vector<double> t, x;
    for (int i = 0; i <= cycles * n; ++i) {
        t.push_back(i / (f * n));
        x.push_back(a * std::sin(2 * kPi * i / n));
    }
    const auto force = simulateHistory(m, t, x);
    const std::size_t s0 = static_cast<std::size_t>((cycles - 1) * n);
    const HarmonicResult h = analyseCycle({t.begin() + s0, t.end()}, {x.begin() + s0, x.end()},
                                          {force.begin() + s0, force.end()}, f);
    const LoopResult l = simulateSteadyLoop(m, a, f, n);
    EXPECT_TRUE(relNear(h.kDynNPerMm, l.harmonic.kDynNPerMm, 1e-3));
    EXPECT_NEAR(h.lossAngleDeg, l.harmonic.lossAngleDeg, 0.05);
}

TEST(SixDirections, SameAsAndAbsentDirectionsAndRoundTrip) {
    Design d = test::designWith(test::defaultRubber());
    d.sameAs[Direction::Y] = Direction::X;
    DirectionDesign rz;
    rz.type = BushingType::Linear;
    rz.linear = {2500.0, 0.0, true, 5.0, 15.0};
    d.directions[Direction::Rz] = rz;
    d.directions[Direction::Z] = hydro(400, 12, 35, 1100);
    const Design r = parseDesign(designToJson(d), "mem");
    EXPECT_EQ(designToJson(r), designToJson(d));
    const auto dirs = modelledDirections(r);
    ASSERT_EQ(dirs.size(), 4u);
    EXPECT_EQ(dirs[1].first, Direction::Y);
    EXPECT_EQ(designToJson(test::designWith(dirs[1].second)),
              designToJson(test::designWith(r.directions.at(Direction::X))));
    const auto issues = validateDesign(r);
    int absent = 0;
    for (const auto& i : issues) {
        EXPECT_EQ(i.severity, Severity::Warning) << formatIssue(i);
        absent += i.message.find("not modelled") != std::string::npos;
    }
    EXPECT_EQ(absent, 2);  // rx, ry
}

TEST(SixDirections, EveryTypeExportsAndRunsInTheSolverLibrary) {
    Design d = test::designWith(test::defaultRubber());
    d.sameAs[Direction::Y] = Direction::X;
    d.directions[Direction::Z] = hydro(400, 12, 35, 1100);
    DirectionDesign rz;
    rz.type = BushingType::Linear;
    rz.linear = {2500.0, 0.0, true, 5.0, 15.0};  // N*mm/deg
    d.directions[Direction::Rz] = rz;
    for (UnitSystem u : {UnitSystem::MmNS, UnitSystem::MNS}) {
        FieldExportOptions o;
        o.units = u;
        o.timestamp = "2026-01-01T00:00:00Z";
        const auto st = parseAdm(exportFieldStatements(d, o), "six.adm");
        ASSERT_EQ(st.size(), 4u);
        // each FIELD against the core model of its direction at a steady sine (model units)
        for (const auto& s : st) {
            FieldInstance fi(s.userConstants.data(), static_cast<int>(s.userConstants.size()));
            const int dir = fi.direction();
            const DirectionDesign r = modelledDirections(d)[static_cast<std::size_t>(&s - &st[0])]
                                          .second;  // a copy: the list is a temporary
            const Model m(calibrate(r).parameters);
            // design units -> model units
            const double sx = dir >= 3 ? kPi / 180.0 : (u == UnitSystem::MNS ? 1e-3 : 1.0);
            const double sf = dir >= 3 && u == UnitSystem::MNS ? 1e-3 : 1.0;
            double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
            ModelState ms = m.initialState(0.0);
            double worst = 0, peak = 0;
            for (int k = 0; k <= 2000; ++k) {
                const double t = k * 1e-3, x = 0.7 * std::sin(2 * kPi * 7.0 * t),
                             v = 0.7 * 2 * kPi * 7.0 * std::cos(2 * kPi * 7.0 * t);
                disp[dir] = x * sx;
                velo[dir] = v * sx;
                fi.evaluate(t, disp, velo, false, 0, field, dfd, dfv);
                const double ref = m.step(ms, t, x, v);
                worst = std::max(worst, std::abs(-field[dir] / sf - ref));
                peak = std::max(peak, std::abs(ref));
            }
            EXPECT_LT(worst, 1e-6 * peak)
                << "direction " << dir << " units " << static_cast<int>(u);
        }
    }
    const std::string bus = exportBusFile(d, {});
    EXPECT_NE(bus.find("direction rx is not modelled"), std::string::npos);
}

// simulatePeriodic (the deviation table's and the fit's model response) on one period of
// a sine equals the steady loop of simulateSteadyLoop for every model: friction on its
// steady loop, Maxwell branches, hydro fluid column and the spring-pot (GL steady state,
// applied per harmonic) all at their periodic solutions.
struct PeriodicCase {
    const char* name;
    BushingType type;
    Routine routine;
    double amplitudeMm, frequencyHz;
};
class PeriodicResponse : public ::testing::TestWithParam<PeriodicCase> {};

TEST_P(PeriodicResponse, EqualsTheSteadyLoopOnASine) {
    const PeriodicCase c = GetParam();
    DirectionDesign d = test::defaultRubber();
    d.type = c.type;
    d.routine = c.routine;
    d.linear.cNsPerMm = 1.2;
    const CalibrationResult cal = calibrate(d);
    ASSERT_TRUE(cal.ok());
    const Model m(cal.parameters);
    const LoopResult loop = simulateSteadyLoop(m, c.amplitudeMm, c.frequencyHz, 512);
    const std::vector<double> f = simulatePeriodic(m, loop.timeS, loop.displacementMm);
    ASSERT_EQ(f.size(), loop.forceN.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < f.size(); ++k)
        worst = std::max(worst, std::abs(f[k] - loop.forceN[k]));
    EXPECT_LT(worst, 2e-4 * loop.peakForceN) << c.name << ": worst difference " << worst << " N";
}

INSTANTIATE_TEST_SUITE_P(
    Models, PeriodicResponse,
    ::testing::Values(PeriodicCase{"exact", BushingType::Rubber, Routine::Exact, 0.5, 15.0},
                      PeriodicCase{"exact_qs", BushingType::Rubber, Routine::Exact, 1.0, 0.03},
                      PeriodicCase{"fractional_kv", BushingType::Rubber,
                                   Routine::FractionalKelvinVoigt, 0.5, 15.0},
                      PeriodicCase{"fractional_kv_slow", BushingType::Rubber,
                                   Routine::FractionalKelvinVoigt, 0.2, 0.5},
                      PeriodicCase{"linear", BushingType::Linear, Routine::Exact, 0.5, 15.0},
                      PeriodicCase{"hydro", BushingType::Hydro, Routine::Exact, 0.5, 12.0}),
    [](const ::testing::TestParamInfo<PeriodicCase>& i) { return std::string(i.param.name); });
