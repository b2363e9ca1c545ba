// Drives libbushing_fiesub.so as a solver would: loaded with dlopen, par-list parsed from
// the exporter's text, several trial calls per step, small and large steps, rejected
// steps retried smaller, set-up calls with iflag != 0. The force history must equal the
// core's simulation of the accepted history, and the partials finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "adams_test_support.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/support/units.hpp"
#include "fiesub.h"

using namespace bushing::core;

namespace {

test::FiesubLibrary& lib() {
    return test::fiesubLibrary();
}

struct Field {
    int id;
    std::vector<double> par;
    int direction;
};

std::vector<Field> exportedFields(const Design& d, UnitSystem u) {
    FieldExportOptions o;
    o.units = u;
    o.fieldId = 40;
    o.timestamp = "2026-01-01T00:00:00Z";
    std::vector<Field> out;
    for (const auto& st : parseAdm(exportFieldStatements(d, o), "export.adm"))
        out.push_back({st.id, st.userConstants, static_cast<int>(st.userConstants.at(3)) - 1});
    return out;
}

// Road-like displacement [mm]: two tones plus occasional large strokes.
double road(double t, int dir) {
    const double p = 0.37 * dir;
    double x = 0.6 * std::sin(2 * kPi * 1.3 * t + p) + 0.25 * std::sin(2 * kPi * 11.0 * t + 2 * p) +
               0.05 * std::sin(2 * kPi * 47.0 * t);
    const double stroke = std::fmod(t, 0.7);
    if (stroke < 0.05) x += 2.0 * std::sin(kPi * stroke / 0.05);
    return x;
}
double roadVelocity(double t, int dir) {
    const double e = 1e-7;
    return (road(t + e, dir) - road(t - e, dir)) / (2 * e);
}

struct Accepted {
    double t, x, v, force;
};

// One solver run for one field; returns the accepted samples with the forces the library
// returned at the final (accepted) call of each step.
std::vector<Accepted> runSolver(const Field& f, double scale, bool fortran, std::mt19937& g) {
    sAdamsField fie{f.id, static_cast<int>(f.par.size()), f.par.data(), 1, 2};
    const int npar = static_cast<int>(f.par.size());
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    auto call = [&](double t, double x, double v, int iflag) {
        for (int i = 0; i < 6; ++i) disp[i] = velo[i] = 0.0;
        disp[f.direction] = x * scale;
        velo[f.direction] = v * scale;
        if (fortran) {
            const int dflag = 1;
            lib().f(&f.id, &t, f.par.data(), &npar, disp, velo, &dflag, &iflag, field, dfd, dfv);
        } else {
            lib().c(&fie, t, disp, velo, 1, iflag, field, dfd, dfv);
        }
        for (int i = 0; i < 6; ++i) {
            if (i != f.direction) {
                EXPECT_EQ(field[i], 0.0);
            }
        }
        return -field[f.direction];
    };
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<Accepted> acc;
    double t = 0.0;
    call(t, road(t, f.direction), roadVelocity(t, f.direction), 1);  // set-up pass
    acc.push_back({t, road(t, f.direction), roadVelocity(t, f.direction),
                   call(t, road(t, f.direction), roadVelocity(t, f.direction), 0)});
    while (t < 2.0) {
        double h = 1e-5 * std::pow(10.0, 3.0 * u01(g));  // 1e-5 .. 1e-2 s
        if (u01(g) < 0.1) {
            // a step tried (two stage times, as a multi-stage or predictor pass would),
            // then rejected and retried smaller
            for (double stage : {2.0, 4.0}) {
                const double tt = t + stage * h;
                for (int k = 0; k < 3; ++k)
                    call(tt, road(tt, f.direction) + 0.3 * u01(g), roadVelocity(tt, f.direction),
                         0);
            }
        }
        const double tn = t + h;
        const double xn = road(tn, f.direction), vn = roadVelocity(tn, f.direction);
        // corrector iterations converging on the solution, a dependency pass in between
        for (int k = 0; k < 3; ++k) call(tn, xn + 0.1 * std::pow(0.1, k) * (u01(g) - 0.5), vn, 0);
        call(tn, 100.0 * u01(g), 0.0, 1);
        acc.push_back({tn, xn, vn, call(tn, xn, vn, 0)});
        t = tn;
    }
    return acc;
}

}  // namespace

TEST(FiesubHarness, LibraryLoadsWithBothEntryPoints) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    EXPECT_NE(lib().c, nullptr);
    EXPECT_NE(lib().f, nullptr);
    EXPECT_NE(dlsym(lib().handle, "FIESUB"), nullptr);
}

class Harness : public ::testing::TestWithParam<std::tuple<UnitSystem, bool>> {};

TEST_P(Harness, ForceHistoryEqualsTheCoreSimulationOfTheAcceptedSteps) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    const auto [units, fortran] = GetParam();
    lib().reset();
    const Design d = test::threeDirectionDesign();
    const double scale = units == UnitSystem::MNS ? 1e-3 : 1.0;  // mm -> model length
    std::mt19937 g(42);
    for (const Field& f : exportedFields(d, units)) {
        const auto acc = runSolver(f, scale, fortran, g);
        // the core's simulation of the same accepted history, in mm
        const DirectionDesign& r =
            d.directions.at(kAllDirections[static_cast<std::size_t>(f.direction)]);
        const Model m(calibrate(r).parameters);
        ModelState s = m.initialState(acc[0].t, acc[0].x);  // relaxed where the solver starts
        double peak = 0.0, worst = 0.0;
        for (const auto& a : acc) {
            const double ref = m.step(s, a.t, a.x, a.v);
            peak = std::max(peak, std::abs(ref));
            worst = std::max(worst, std::abs(ref - a.force));
        }
        EXPECT_LT(worst, 1e-3 * peak)
            << "direction " << f.direction << ": worst " << worst << " N of peak " << peak;
        EXPECT_GT(acc.size(), 500u);
    }
}

INSTANTIATE_TEST_SUITE_P(
    UnitsAndEntries, Harness,
    ::testing::Combine(::testing::Values(UnitSystem::MmNS, UnitSystem::MNS), ::testing::Bool()),
    [](const auto& p) {
        return std::string(std::get<0>(p.param) == UnitSystem::MNS ? "m_N_s" : "mm_N_s") +
               (std::get<1>(p.param) ? "_fortran" : "_c");
    });

TEST(FiesubHarness, PartialsMatchFiniteDifferences) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    lib().reset();
    const Field f = exportedFields(defaultDesign(), UnitSystem::MmNS).front();
    sAdamsField fie{f.id, static_cast<int>(f.par.size()), f.par.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    // move up for a while so the state is mid-loop, then probe a step
    double t = 0.0;
    for (int i = 0; i <= 200; ++i) {
        t = i * 1e-3;
        disp[0] = 0.8 * std::sin(2 * kPi * 2.0 * t);
        velo[0] = 0.8 * 2 * kPi * 2.0 * std::cos(2 * kPi * 2.0 * t);
        lib().c(&fie, t, disp, velo, 0, 0, field, dfd, dfv);
    }
    for (double dx : {0.01, -0.01, 0.1}) {
        const double tn = t + 1e-3, x = disp[0] + dx, v = velo[0];
        double d0[6] = {x, 0, 0, 0, 0, 0}, v0[6] = {v, 0, 0, 0, 0, 0};
        lib().c(&fie, tn, d0, v0, 1, 0, field, dfd, dfv);
        const double jx = dfd[0], jv = dfv[0];
        for (int i = 1; i < 36; ++i) {
            EXPECT_EQ(dfd[i], 0.0);
            EXPECT_EQ(dfv[i], 0.0);
        }
        const double e = 1e-6;
        double fp[6], fm[6], scratch[36], scratch2[36];
        double dp[6] = {x + e, 0, 0, 0, 0, 0}, dm[6] = {x - e, 0, 0, 0, 0, 0};
        lib().c(&fie, tn, dp, v0, 0, 1, fp, scratch, scratch2);
        lib().c(&fie, tn, dm, v0, 0, 1, fm, scratch, scratch2);
        EXPECT_NEAR(jx, (fp[0] - fm[0]) / (2 * e), 1e-4 * std::abs(jx)) << "dx " << dx;
        double vp[6] = {v + e, 0, 0, 0, 0, 0}, vm[6] = {v - e, 0, 0, 0, 0, 0};
        lib().c(&fie, tn, d0, vp, 0, 1, fp, scratch, scratch2);
        lib().c(&fie, tn, d0, vm, 0, 1, fm, scratch, scratch2);
        EXPECT_NEAR(jv, (fp[0] - fm[0]) / (2 * e), 1e-6 + 1e-6 * std::abs(jv));
        EXPECT_LT(jx, 0.0);  // restoring: the field falls as the displacement grows
    }
}

// ---- the Adams utilities as a harness provides them (bushing_fiesub_set_host) ----
namespace {

struct HostRecord {
    std::vector<int> ints;  // the SAVE tape
    std::vector<double> doubles;
    std::size_t intAt = 0, doubleAt = 0;  // RELOAD read positions
    std::vector<std::string> errors, infos;
    std::vector<std::string> errorEnds;
};
HostRecord gRec;

BushingFiesubHost recordingHost() {
    BushingFiesubHost h{};
    h.errmes = [](int errflg, const char* m, int, const char* endflg) {
        if (errflg) {
            gRec.errors.emplace_back(m);
            gRec.errorEnds.emplace_back(endflg);
        }
    };
    h.usrmes = [](int, const char* m, int, const char*) { gRec.infos.emplace_back(m); };
    h.serializeIntegers = [](const int* d, int n) { gRec.ints.insert(gRec.ints.end(), d, d + n); };
    h.serializeDoubles = [](const double* d, int n) {
        gRec.doubles.insert(gRec.doubles.end(), d, d + n);
    };
    h.unserializeIntegers = [](int* d, int n) {
        for (int i = 0; i < n; ++i) d[i] = gRec.ints.at(gRec.intAt++);
    };
    h.unserializeDoubles = [](double* d, int n) {
        for (int i = 0; i < n; ++i) d[i] = gRec.doubles.at(gRec.doubleAt++);
    };
    return h;
}

// Installs the recording host for a test and removes it after.
struct HostScope {
    explicit HostScope(bool install = true) {
        gRec = HostRecord{};
        const BushingFiesubHost h = recordingHost();
        lib().setHost(install ? &h : nullptr);
    }
    ~HostScope() { lib().setHost(nullptr); }
};

// A solver's calls on several FIELDs from time t for `steps` steps: variable steps, three
// corrector calls each, a dependency pass, now and then a step tried, rejected and retried
// smaller. Returns every force the library returned, in call order.
std::vector<double> drive(const std::vector<Field>& fields, double& t, int steps, unsigned seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<double> out;
    double disp[6], velo[6], field[6], dfd[36], dfv[36];
    auto call = [&](const Field& f, double tt, double x, double v, int iflag, int dflag) {
        for (int i = 0; i < 6; ++i) disp[i] = velo[i] = 0.0;
        disp[f.direction] = x;
        velo[f.direction] = v;
        sAdamsField fie{f.id, static_cast<int>(f.par.size()), f.par.data(), 1, 2};
        lib().c(&fie, tt, disp, velo, dflag, iflag, field, dfd, dfv);
        out.push_back(field[f.direction]);
        if (dflag) out.push_back(dfd[f.direction * 7]);
    };
    for (int n = 0; n < steps; ++n) {
        const double h = 1e-4 * std::pow(10.0, 2.0 * u01(g));  // 1e-4 .. 1e-2 s
        const bool reject = u01(g) < 0.15;
        for (const Field& f : fields) {
            if (reject)
                for (int k = 0; k < 2; ++k)
                    call(f, t + 3 * h, road(t + 3 * h, f.direction) + 0.2 * u01(g), 0.0, 0, k == 0);
            const double tn = t + h, xn = road(tn, f.direction), vn = roadVelocity(tn, f.direction);
            for (int k = 0; k < 3; ++k)
                call(f, tn, xn + 0.05 * std::pow(0.1, k) * (u01(g) - 0.5), vn, 0, k == 0);
            call(f, tn, 10.0 * u01(g), 0.0, 3, 0);  // dependency pass: changes nothing
            call(f, tn, xn, vn, 0, 0);
        }
        t += h;
    }
    return out;
}

void callAll(const std::vector<Field>& fields, double t, int iflag) {
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    for (const Field& f : fields) {
        sAdamsField fie{f.id, static_cast<int>(f.par.size()), f.par.data(), 1, 2};
        lib().c(&fie, t, disp, velo, 0, iflag, field, dfd, dfv);
        for (double v : field) EXPECT_EQ(v, 0.0) << "iflag " << iflag;
    }
}

bool bitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

}  // namespace

TEST(FiesubHarness, SetUpPassesBeforeTheFirstEvaluationNeitherInitialiseNorMoveTheState) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    lib().reset();
    for (const Field& base : exportedFields(test::threeDirectionDesign(), UnitSystem::MmNS)) {
        Field plain = base, withSetUp = base;
        withSetUp.id = base.id + 100;  // same par-list, a FIELD of its own
        double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
        sAdamsField fie{withSetUp.id, static_cast<int>(base.par.size()), base.par.data(), 1, 2};
        // set-up passes at the start, far from where the solver then starts
        disp[base.direction] = 3.0;
        lib().c(&fie, 0.0, disp, velo, 1, 1, field, dfd, dfv);
        const double setUpForce = field[base.direction];
        disp[base.direction] = -2.0;
        lib().c(&fie, 0.0, disp, velo, 0, 3, field, dfd, dfv);
        // a set-up pass returns the relaxed, virgin force at its displacement: what a FIELD
        // whose first evaluation is at that displacement returns
        {
            sAdamsField probe{base.id + 200, static_cast<int>(base.par.size()), base.par.data(), 1,
                              2};
            double d[6] = {}, v[6] = {}, f[6];
            d[base.direction] = 3.0;
            lib().c(&probe, 0.0, d, v, 0, 0, f, dfd, dfv);
            EXPECT_EQ(setUpForce, f[base.direction]);
            EXPECT_LT(setUpForce, 0.0);  // restoring
        }
        double t1 = 0.0, t2 = 0.0;
        const auto a = drive({plain}, t1, 300, 7);
        const auto b = drive({withSetUp}, t2, 300, 7);
        EXPECT_TRUE(bitIdentical(a, b)) << "direction " << base.direction;
    }
}

TEST(FiesubHarness, SaveContinueReloadRepeatsTheSameStepsBitIdentically) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    ASSERT_NE(lib().setHost, nullptr);
    for (UnitSystem units : {UnitSystem::MmNS, UnitSystem::MNS}) {
        HostScope scope;
        lib().reset();
        const auto fields = exportedFields(test::threeDirectionDesign(), units);
        double t = 0.0;
        drive(fields, t, 400, 1);  // mid-run: a loaded history, a pending state
        callAll(fields, t, BUSHING_FIESUB_IFLAG_SAVE);
        ASSERT_FALSE(gRec.ints.empty());
        ASSERT_FALSE(gRec.doubles.empty());
        const double tSaved = t;
        const auto first = drive(fields, t, 300, 2);
        // RELOAD in the same run: back to the saved states, the same steps again
        t = tSaved;
        callAll(fields, t, BUSHING_FIESUB_IFLAG_RELOAD);
        EXPECT_EQ(gRec.intAt, gRec.ints.size());
        EXPECT_EQ(gRec.doubleAt, gRec.doubles.size());
        const auto again = drive(fields, t, 300, 2);
        EXPECT_TRUE(bitIdentical(first, again));
        // RELOAD into a library that has forgotten every FIELD (a new solver process)
        lib().reset();
        gRec.intAt = gRec.doubleAt = 0;
        t = tSaved;
        callAll(fields, t, BUSHING_FIESUB_IFLAG_RELOAD);
        const auto fresh = drive(fields, t, 300, 2);
        EXPECT_TRUE(bitIdentical(first, fresh));
        EXPECT_TRUE(gRec.errors.empty()) << gRec.errors.front();
        // and the continuation is not a trivial one: a run without the history differs
        lib().reset();
        t = tSaved;
        EXPECT_FALSE(bitIdentical(first, drive(fields, t, 300, 2)));
    }
}

TEST(FiesubHarness, ReloadOfAnotherParListsStateStopsTheRun) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    HostScope scope;
    lib().reset();
    const auto fields = exportedFields(test::threeDirectionDesign(), UnitSystem::MmNS);
    double t = 0.0;
    drive({fields[0]}, t, 50, 3);
    callAll({fields[0]}, t, BUSHING_FIESUB_IFLAG_SAVE);
    Field linear{fields[1].id,
                 encodeParList(calibrate(defaultDesign().directions.at(Direction::X)).parameters,
                               Routine::Exact, Direction::Y, UnitSystem::MmNS, BushingType::Linear),
                 1};
    callAll({linear}, t, BUSHING_FIESUB_IFLAG_RELOAD);
    ASSERT_EQ(gRec.errors.size(), 1u);
    EXPECT_EQ(gRec.errorEnds.front(), "STOP");
    EXPECT_NE(gRec.errors.front().find("another par-list"), std::string::npos)
        << gRec.errors.front();
}

TEST(FiesubHarness, BadParListStopsTheRunOnStderrStandalone) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    HostScope scope(false);  // no Adams utilities: stderr
    lib().reset();
    std::vector<double> par(12, 1.0);
    sAdamsField fie{99, 12, par.data(), 1, 2};
    double disp[6] = {1, 1, 1, 1, 1, 1}, velo[6] = {}, field[6] = {5, 5, 5, 5, 5, 5}, dfd[36],
           dfv[36];
    ::testing::internal::CaptureStderr();
    lib().c(&fie, 0.0, disp, velo, 1, 0, field, dfd, dfv);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("FIELD/99"), std::string::npos) << err;
    EXPECT_NE(err.find("expected 20 constants"), std::string::npos) << err;
    EXPECT_NE(err.find("cannot go on"), std::string::npos) << err;
    // not silent: NaN, which no integrator accepts, in every output
    for (double v : field) EXPECT_TRUE(std::isnan(v));
    for (double v : dfd) EXPECT_TRUE(std::isnan(v));
    EXPECT_NE(std::string(lib().lastError(99)).find("expected 20 constants"), std::string::npos)
        << lib().lastError(99);
    // reported once, not on every call
    ::testing::internal::CaptureStderr();
    lib().c(&fie, 1e-3, disp, velo, 0, 0, field, dfd, dfv);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    EXPECT_TRUE(std::isnan(field[0]));
}

TEST(FiesubHarness, BadParListGoesToTheAdamsErrorUtilityWithStop) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    HostScope scope;
    lib().reset();
    std::vector<double> par = exportedFields(defaultDesign(), UnitSystem::MmNS).front().par;
    par[3] = 7.0;  // direction code out of 1 .. 6
    sAdamsField fie{41, static_cast<int>(par.size()), par.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    lib().c(&fie, 0.0, disp, velo, 0, 0, field, dfd, dfv);
    ASSERT_EQ(gRec.errors.size(), 1u);
    EXPECT_EQ(gRec.errorEnds.front(), "STOP");
    EXPECT_NE(gRec.errors.front().find("USER(4)"), std::string::npos) << gRec.errors.front();
    EXPECT_TRUE(gRec.infos.empty());
    EXPECT_TRUE(std::isnan(field[0]));
}

TEST(FiesubHarness, FirstCallOfEachFieldReportsWhatItDecoded) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    HostScope scope;
    lib().reset();
    const Design d = test::threeDirectionDesign();
    const auto fields = exportedFields(d, UnitSystem::MNS);
    double t = 0.0;
    drive(fields, t, 5, 4);
    ASSERT_EQ(gRec.infos.size(), fields.size());  // one line per FIELD, on its first call
    for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string& line = gRec.infos[i];
        const Direction dir = kAllDirections[static_cast<std::size_t>(fields[i].direction)];
        EXPECT_NE(line.find("FIELD/" + std::to_string(fields[i].id)), std::string::npos) << line;
        EXPECT_NE(line.find("rubber model"), std::string::npos) << line;
        EXPECT_NE(line.find(std::string("routine ") +
                            std::string(routineName(d.directions.at(dir).routine))),
                  std::string::npos)
            << line;
        EXPECT_NE(line.find(std::string("direction ") + directionName(dir)), std::string::npos)
            << line;
        EXPECT_NE(line.find("m-N-s"), std::string::npos) << line;
        // K in the par-list's units: N/mm of the design -> N/m
        std::ostringstream k;
        k.precision(6);
        k << "K " << calibrate(d.directions.at(dir)).parameters.elastic.kNPerMm * 1e3 << " N/m";
        EXPECT_NE(line.find(k.str()), std::string::npos) << line << " / " << k.str();
    }
    EXPECT_TRUE(gRec.errors.empty());
}
