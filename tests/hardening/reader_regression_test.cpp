// Regression tests for what fuzzing the readers found (tests/fuzz). Each test is an input
// that once crashed, gave NaN or broke an invariant, reduced by hand, and checks the
// outcome the reader now gives.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/elastic.hpp"
#include "field_instance.hpp"

using namespace bushing::core;
using bushing::adams::FieldInstance;

namespace {

std::vector<double> defaultParList() {
    const DirectionDesign r = defaultDesign().directions.at(Direction::X);
    return encodeParList(calibrate(r).parameters, r.routine, Direction::X, UnitSystem::MmNS);
}

// Moves the FIELD through a few steps (x in mm, 1 ms apart) and returns the last force,
// failing on any non-finite force or partial on the way.
double forceAfterSteps(FieldInstance& f, const std::vector<double>& xs) {
    double t = 0.0, disp[6] = {}, velo[6] = {}, field[6], dfddis[36], dfdvel[36];
    double force = 0.0;
    for (double x : xs) {
        velo[0] = (x - disp[0]) / 1e-3;
        disp[0] = x;
        t += 1e-3;
        f.evaluate(t, disp, velo, true, 0, field, dfddis, dfdvel);
        EXPECT_TRUE(std::isfinite(field[0])) << "x = " << x;
        EXPECT_TRUE(std::isfinite(dfddis[0])) << "x = " << x;
        EXPECT_TRUE(std::isfinite(dfdvel[0])) << "x = " << x;
        force = -field[0];
    }
    return force;
}

std::string admError(const std::string& text) {
    try {
        parseAdm(text, "f.adm");
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

}  // namespace

// fuzz_parlist: USER(15) = 0 (viscous law b = 0, allowed as "no viscous part") realised
// 16 branches with k = c = 0, so tau = 0/0 and the FIELD returned NaN from its first step.
TEST(ParListRegression, ZeroViscousLawGivesNoBranchesAndFiniteForces) {
    std::vector<double> par = defaultParList();
    par[14] = 0.0;
    const ParList p = decodeParList(par.data(), static_cast<int>(par.size()));
    EXPECT_TRUE(p.modelUnits.values.viscous.branches.empty());
    EXPECT_EQ(p.modelUnits.values.viscous.cvNsPerMm, 0.0);
    FieldInstance f(par.data(), static_cast<int>(par.size()));
    // without a viscous part the force on a virgin monotonic path is elastic + friction
    const double force = forceAfterSteps(f, {0.0, 0.1, 0.2, 0.3});  // virgin at x = 0
    const ModelParameters& m = p.modelUnits.values;  // mm-N-s list: the design's units
    const double expected =
        ElasticCurve(m.elastic).forceN(0.3) + bergForceN(m.friction, 0.0, 0.0, 0.3);
    EXPECT_NEAR(force, expected, 1e-9 * std::abs(expected));
}

// fuzz_parlist: a friction x2 of 1.78e-307 mm (and any constant near the ends of the
// double range) decoded, and the friction tangent Ffmax/x2 overflowed to an infinite
// Jacobian. Constants must now lie within 1e-30 .. 1e30 (or be 0 where 0 is allowed).
TEST(ParListRegression, ConstantsBeyondTheEvaluableRangeAreRefusedByIndex) {
    const std::vector<double> good = defaultParList();
    for (int index : {6, 8, 11, 12, 13, 15, 17, 20}) {
        for (double v : {1.7800590868058433e-307, 1e-31, 1e31, 1e300}) {
            std::vector<double> par = good;
            par[static_cast<std::size_t>(index - 1)] = v;
            try {
                decodeParList(par.data(), static_cast<int>(par.size()));
                ADD_FAILURE() << "USER(" << index << ") = " << v << " accepted";
            } catch (const InputError& e) {
                EXPECT_EQ(e.key, "USER(" + std::to_string(index) + ")") << e.what();
            }
        }
    }
}

TEST(ParListRegression, SmallestAcceptedFrictionX2GivesFinitePartials) {
    std::vector<double> par = defaultParList();
    par[12] = 1e-30;  // friction x2 [mm]
    FieldInstance f(par.data(), static_cast<int>(par.size()));
    forceAfterSteps(f, {0.0, 0.0, 1e-31, 0.5, 0.5, -0.5, -0.5});
}

// fuzz_parlist: a hydro FIELD (model code 3) whose track mass was 1e-25 of the exported
// one (track resonance 5e13 Hz) decoded, and the exact step's matrix exponential gave NaN
// forces. Track resonances above 1 MHz are now refused; up to it the step is finite.
TEST(ParListRegression, HydroTrackResonanceAboveOneMegahertzIsRefused) {
    const Design d = parseDesign(R"({"format": "bushing-design", "version": 1, "directions": {
        "x": {"type": "hydro", "hydro": {"k_static": 250, "peak_frequency_hz": 11,
                                         "peak_loss_angle_deg": 45, "k_high": 600}}}})",
                                 "hydro.json");
    FieldExportOptions o;
    o.timestamp = "2026-01-01T00:00:00Z";
    const std::vector<double> good =
        parseAdm(exportFieldStatements(d, o), "hydro.adm").at(0).userConstants;
    ASSERT_EQ(good.size(), 9u);
    ASSERT_EQ(good[1], 3.0);  // model code: hydro
    std::vector<double> par = good;
    par[7] *= 1e-25;  // USER(8): track mass
    try {
        decodeParList(par.data(), static_cast<int>(par.size()));
        ADD_FAILURE() << "a track resonating at 5e13 Hz was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.key, "USER(8)") << e.what();
    }
    // a track at about 0.9 MHz still decodes and steps finitely, even at large steps
    const double kb = good[6];
    par[7] = kb / std::pow(2.0 * 3.141592653589793 * 0.9e6, 2);
    FieldInstance f(par.data(), static_cast<int>(par.size()));
    forceAfterSteps(f, {0.0, 0.5, -0.5, 1.0, 1.0});
}

// fuzz_adm: "/1" and "FI>LD/1" were read as statements with the names "" and "FI>LD".
TEST(AdmRegression, StatementNameMustBeAWord) {
    EXPECT_NE(admError("FIELD/1\n, I = 1\n/2\n, J = 2\n").find("f.adm:3"), std::string::npos);
    EXPECT_NE(admError("FI>LD/1\n, 1bD/\n").find("is not a word"), std::string::npos);
    EXPECT_NE(admError(" /7\n").find("is not a word"), std::string::npos);
    // a blank before the slash is tolerated and not part of the name
    const auto st = parseAdm("field /3, I = 1\n", "f.adm");
    ASSERT_EQ(st.size(), 1u);
    EXPECT_EQ(st[0].name, "FIELD");
    EXPECT_EQ(st[0].id, 3);
}

TEST(ReaderRegression, DefaultDesignRoundTrips) {
    const Design d = parseDesign(defaultDesignJson(), "default.json");
    // the writer gives the shipped text back: every value the file holds was read (a
    // write-read-write fixed point alone passes when the reader drops a key)
    EXPECT_EQ(designToJson(d), defaultDesignJson());
    EXPECT_EQ(designToJson(parseDesign(designToJson(d), "again.json")), designToJson(d));
}
