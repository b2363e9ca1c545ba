// Adams export: golden text, the .adm reader recovering the par-list exactly, the Adams
// dataset limits, and the .bus property file.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "adams_test_support.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"

using namespace bushing::core;

namespace {

const char* kStamp = "2026-01-01T00:00:00Z";

std::string golden(const std::string& name, const std::string& actual) {
    const std::string path = std::string(BUSHING_SOURCE_DIR) + "/tests/adams/golden/" + name;
    if (std::getenv("BUSHING_UPDATE_GOLDEN")) writeFileAtomically(path, actual);
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Golden comparison: the same text, numbers equal to 1e-9 relative (the last digits of
// computed values may differ between optimisation levels and sanitizer builds).
::testing::AssertionResult sameAsGolden(const std::string& actual, const std::string& expected) {
    auto tokens = [](const std::string& s) {
        std::vector<std::string> out;
        std::string cur;
        auto isNum = [](char c) {
            return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' ||
                   c == '+' || c == 'E' || c == 'e';
        };
        for (char c : s) {
            if (!cur.empty() && isNum(c) != isNum(cur.back())) {
                out.push_back(cur);
                cur.clear();
            }
            cur += c;
        }
        if (!cur.empty()) out.push_back(cur);
        return out;
    };
    const auto a = tokens(actual), e = tokens(expected);
    if (a.size() != e.size())
        return ::testing::AssertionFailure() << "token counts differ:\n" << actual;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] == e[i]) continue;
        char* endA = nullptr;
        char* endE = nullptr;
        const double x = std::strtod(a[i].c_str(), &endA), y = std::strtod(e[i].c_str(), &endE);
        if (*endA || *endE || std::abs(x - y) > 1e-9 * std::max(std::abs(x), std::abs(y)))
            return ::testing::AssertionFailure()
                   << "token " << i << ": '" << a[i] << "' vs golden '" << e[i] << "'";
    }
    return ::testing::AssertionSuccess();
}

// The default design reduced to its x direction.
Design xOnly() {
    Design d = defaultDesign();
    d.sameAs.clear();
    d.directions = {{Direction::X, d.directions.at(Direction::X)}};
    return d;
}

}  // namespace

TEST(AdamsField, GoldenTextOfTheDefaultDesign) {
    FieldExportOptions o;
    o.timestamp = kStamp;
    o.fieldId = 100;
    o.iMarker = 1001;
    o.jMarker = 1002;
    const std::string text = exportFieldStatements(defaultDesign(), o);
    EXPECT_TRUE(sameAsGolden(text, golden("default.adm", text)));
}

// A USER list broken across lines is read right under the expression rule (the reader's,
// docs/guide.md section 5) and, read as a value list (each leading comma a separator),
// holds an empty constant at every break: no reading merges two numbers or drops one.
TEST(AdamsField, BrokenUserListsFailLoudlyUnderTheValueListRule) {
    FieldExportOptions o;
    o.timestamp = kStamp;
    const std::string text = exportFieldStatements(test::threeDirectionDesign(), o);
    const auto statements = parseAdm(text, "export.adm");
    std::istringstream lines(text);
    std::string line, user;
    bool inUser = false;
    std::size_t st = 0, breaks = 0;
    while (std::getline(lines, line)) {
        if (line.rfind(", FUNCTION = USER(", 0) == 0) {
            inUser = true;
            user = line.substr(line.find('(') + 1);
        } else if (inUser) {
            user += line;  // the value-list reading keeps the leading comma
            ++breaks;
        }
        if (inUser && line.find(')') != std::string::npos) {
            inUser = false;
            user = user.substr(0, user.find(')'));
            std::vector<std::string> values;
            std::stringstream parts(user);
            std::string v;
            while (std::getline(parts, v, ',')) values.push_back(v);
            const auto empty = std::count_if(values.begin(), values.end(), [](const auto& x) {
                return x.find_first_not_of(' ') == std::string::npos;
            });
            ASSERT_LT(st, statements.size());
            EXPECT_EQ(values.size(), statements[st].userConstants.size() + breaks);
            EXPECT_EQ(static_cast<std::size_t>(empty), breaks);
            ++st;
            breaks = 0;
        }
    }
    EXPECT_EQ(st, statements.size());
}

TEST(AdamsField, ReaderRecoversTheParListExactlyAndRespectsTheLimits) {
    for (UnitSystem u : {UnitSystem::MmNS, UnitSystem::MNS}) {
        const Design d = test::threeDirectionDesign();
        FieldExportOptions o;
        o.timestamp = kStamp;
        o.units = u;
        o.fieldId = 7;
        const std::string text = exportFieldStatements(d, o);
        std::istringstream lines(text);
        std::string line;
        while (std::getline(lines, line)) EXPECT_LE(line.size(), 80u) << line;
        const auto statements = parseAdm(text, "export.adm");
        ASSERT_EQ(statements.size(), 3u);
        int dir = 0;
        for (const auto& st : statements) {
            EXPECT_EQ(st.name, "FIELD");
            EXPECT_EQ(st.id, 7 + dir);
            EXPECT_EQ(st.arguments.at("I"), "1");
            EXPECT_EQ(st.arguments.at("J"), "2");
            EXPECT_EQ(st.arguments.at("ROUTINE"), "bushing_fiesub::Fiesub");
            EXPECT_LE(st.userConstants.size(), 30u);
            const Direction direction = kAllDirections[static_cast<std::size_t>(dir)];
            const DirectionDesign& r = d.directions.at(direction);
            const std::vector<double> expected =
                encodeParList(calibrate(r).parameters, r.routine, direction, u);
            ASSERT_EQ(st.userConstants.size(), expected.size());
            for (std::size_t i = 0; i < expected.size(); ++i)
                EXPECT_EQ(st.userConstants[i], expected[i]) << "constant " << i + 1;
            ++dir;
        }
    }
}

// m-N-s constants carry no conversion noise where the exact value is a double: the default
// design's c1 = 20 N/mm^3 is 2e10 N/m^3 and K = 600 N/mm is 6e5 N/m, not 19999999999.999996
// (dividing by 0.001^3, which binary cannot hold, instead of multiplying by 1000^3).
TEST(AdamsField, MetreParListHasNoConversionNoise) {
    const DirectionDesign r = defaultDesign().directions.at(Direction::X);
    const ModelParameters p = calibrate(r).parameters;
    const auto si = encodeParList(p, r.routine, Direction::X, UnitSystem::MNS);
    EXPECT_EQ(si.at(5), p.elastic.kNPerMm * 1000.0);              // K [N/m]
    EXPECT_EQ(si.at(6), p.elastic.x1Mm / 1000.0);                 // x1 [m]
    EXPECT_EQ(si.at(8), p.elastic.c1NPerMm3 * 1e9);               // c1 [N/m^3]
    EXPECT_EQ(formatNumber(si.at(8)), formatNumber(20.0 * 1e9));  // prints as 2e+10
}

TEST(AdamsField, ParListRoundTripsThroughDecodeWithUnitConversion) {
    const DirectionDesign r = defaultDesign().directions.at(Direction::X);
    const ModelParameters p = calibrate(r).parameters;
    const auto mm = decodeParList(
        encodeParList(p, r.routine, Direction::X, UnitSystem::MmNS).data(), kParListLength);
    const ModelParameters& mmValues = mm.modelUnits.values;
    EXPECT_EQ(mmValues.friction.ffmaxN, p.friction.ffmaxN);
    EXPECT_EQ(mmValues.viscous.branches.size(), p.viscous.branches.size());
    for (std::size_t i = 0; i < p.viscous.branches.size(); ++i) {
        EXPECT_EQ(mmValues.viscous.branches[i].kNPerMm,
                  p.viscous.branches[i].kNPerMm);  // bit for bit
        EXPECT_EQ(mmValues.viscous.branches[i].cNsPerMm, p.viscous.branches[i].cNsPerMm);
    }
    const auto si = decodeParList(encodeParList(p, r.routine, Direction::X, UnitSystem::MNS).data(),
                                  kParListLength);
    // the par-list's own numbers are m-N-s: N/m, N/m^3, m
    const ModelParameters& siValues = si.modelUnits.values;
    EXPECT_DOUBLE_EQ(siValues.elastic.kNPerMm, p.elastic.kNPerMm * 1000.0);
    EXPECT_DOUBLE_EQ(siValues.elastic.c2NPerMm3, p.elastic.c2NPerMm3 * 1e9);
    EXPECT_DOUBLE_EQ(siValues.friction.x2Mm, p.friction.x2Mm / 1000.0);
    // same physics in SI: K* at 15 Hz, 0.5 mm = 5e-4 m
    const auto kmm = Model(mmValues).equivalentStiffnessNPerMm(hzToRadPerS(15.0), 0.5);
    const auto ksi = Model(siValues).equivalentStiffnessNPerMm(hzToRadPerS(15.0), 5e-4);
    EXPECT_NEAR(std::abs(ksi) / 1000.0, std::abs(kmm), 1e-9 * std::abs(kmm));
    // back in design units, the m-N-s par-list gives what was exported
    const ModelParameters back = designUnitParameters(si);
    EXPECT_DOUBLE_EQ(back.elastic.kNPerMm, p.elastic.kNPerMm);
    EXPECT_DOUBLE_EQ(back.elastic.c1NPerMm3, p.elastic.c1NPerMm3);
    EXPECT_DOUBLE_EQ(back.elastic.x2Mm, p.elastic.x2Mm);
    EXPECT_DOUBLE_EQ(back.friction.x2Mm, p.friction.x2Mm);
    EXPECT_DOUBLE_EQ(back.viscousLaw.bNsAlphaPerMm, p.viscousLaw.bNsAlphaPerMm);
    ASSERT_EQ(back.viscous.branches.size(), p.viscous.branches.size());
    for (std::size_t i = 0; i < p.viscous.branches.size(); ++i)
        EXPECT_NEAR(back.viscous.branches[i].kNPerMm, p.viscous.branches[i].kNPerMm,
                    1e-9 * p.viscous.branches[i].kNPerMm);
}

// A rotational direction: the par-list is in rad and N*mm (mm-N-s) or N*m (m-N-s), the
// design in deg and N*mm.
TEST(AdamsField, RotationalParListIsInRadiansAndConvertsBackToDegrees) {
    const DirectionDesign r = defaultDesign().directions.at(Direction::X);
    const ModelParameters p = calibrate(r).parameters;
    const double degPerRad = 180.0 / 3.141592653589793;
    for (UnitSystem u : {UnitSystem::MmNS, UnitSystem::MNS}) {
        const double torque = u == UnitSystem::MNS ? 1e-3 : 1.0;  // N*mm -> model torque
        const ParList rx =
            decodeParList(encodeParList(p, r.routine, Direction::Rx, u).data(), kParListLength);
        EXPECT_EQ(rx.direction, Direction::Rx);
        EXPECT_NEAR(rx.modelUnits.values.elastic.kNPerMm, p.elastic.kNPerMm * degPerRad * torque,
                    1e-12 * p.elastic.kNPerMm * degPerRad * torque);
        EXPECT_NEAR(rx.modelUnits.values.elastic.x2Mm, p.elastic.x2Mm / degPerRad,
                    1e-12 * p.elastic.x2Mm);
        const ModelParameters back = designUnitParameters(rx);
        EXPECT_DOUBLE_EQ(back.elastic.kNPerMm, p.elastic.kNPerMm);
        EXPECT_DOUBLE_EQ(back.friction.ffmaxN, p.friction.ffmaxN);
        EXPECT_DOUBLE_EQ(back.friction.x2Mm, p.friction.x2Mm);
    }
}

TEST(AdamsField, ExportRefusesADesignWithErrors) {
    Design d = defaultDesign();
    d.directions.at(Direction::X).calibration.phaseDynDeg = 3.0;
    try {
        exportFieldStatements(d, {});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("phase_dyn_deg"), std::string::npos) << e.what();
    }
    EXPECT_THROW(exportBusFile(d, {}), InputError);
}

TEST(AdamsField, DecodeRejectsBadParLists) {
    const DirectionDesign r = defaultDesign().directions.at(Direction::X);
    std::vector<double> par =
        encodeParList(calibrate(r).parameters, r.routine, Direction::X, UnitSystem::MmNS);
    EXPECT_THROW(decodeParList(par.data(), 19), InputError);
    auto bad = par;
    bad[0] = 2.0;
    EXPECT_THROW(decodeParList(bad.data(), kParListLength), InputError);
    bad = par;
    bad[5] = -1.0;
    EXPECT_THROW(decodeParList(bad.data(), kParListLength), InputError);
    bad = par;
    bad[13] = std::nan("");
    EXPECT_THROW(decodeParList(bad.data(), kParListLength), InputError);
    bad = par;
    bad[3] = 7.0;
    EXPECT_THROW(decodeParList(bad.data(), kParListLength), InputError);
}

struct BadAdm {
    const char* name;
    std::string text;
    const char* mustContain;
};
void PrintTo(const BadAdm& b, std::ostream* os) {
    *os << b.name;
}
class AdmReaderErrors : public ::testing::TestWithParam<BadAdm> {};

TEST_P(AdmReaderErrors, NameTheLine) {
    try {
        parseAdm(GetParam().text, "f.adm");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(GetParam().mustContain), std::string::npos)
            << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, AdmReaderErrors,
    ::testing::Values(
        BadAdm{"too_long", "FIELD/1\n, I = 1" + std::string(80, ' ') + "\n", "f.adm:2:81"},
        BadAdm{"thirty_one",
               [] {
                   std::string s = "FIELD/1\n, FUNCTION = USER(1";
                   for (int i = 2; i <= 31; ++i)
                       s += (i % 10 == 0 ? ",\n, " : ", ") + std::to_string(i);
                   return s + ")\n";
               }(),
               "more than 30"},
        BadAdm{"no_backslash", "FIELD/1\n, FUNCTION = USER(1, 2)\n, ROUTINE = a::b\n", "backslash"},
        BadAdm{"bad_number", "FIELD/1\n, FUNCTION = USER(1, x2)\n", "not a number"},
        BadAdm{"bad_id", "FIELD/one\n, I = 1\n", "f.adm:1"},
        BadAdm{"orphan", ", I = 1\n", "f.adm:1:1"},
        // errors name the token's own line and column, also on a continuation line
        BadAdm{"bad_number_on_continuation", "FIELD/1\n, FUNCTION = USER(1,\n, x2)\n", "f.adm:3:3"},
        // the value-list reading of a break (no comma ending the line) runs two constants
        // together under the expression rule: refused, never merged into one number
        BadAdm{"break_without_trailing_comma", "FIELD/1\n, FUNCTION = USER(1, 16\n, 100)\n",
               "not a number: '16 100'"},
        BadAdm{"twice", "FIELD/1\n, I = 1\n, i = 2\n", "f.adm:3:3"}),
    [](const auto& p) { return std::string(p.param.name); });

// '!' starts a comment anywhere on a line (Adams' rule), not only at its start.
TEST(AdamsField, ReaderSkipsTrailingComments) {
    const auto st = parseAdm(
        "FIELD/4 ! the x direction\n, I = 11 ! marker on the arm\n! a comment line\n"
        ", FUNCTION = USER(1.5, 2.5D+0)\\ ! two constants\n, ROUTINE = lib::Fiesub\n",
        "c.adm");
    ASSERT_EQ(st.size(), 1u);
    EXPECT_EQ(st[0].id, 4);
    EXPECT_EQ(st[0].arguments.at("I"), "11");
    EXPECT_EQ(st[0].arguments.at("ROUTINE"), "lib::Fiesub");
    EXPECT_EQ(st[0].userConstants, (std::vector<double>{1.5, 2.5}));
}

TEST(AdamsBus, GoldenTextOfTheDefaultDesign) {
    BusExportOptions o;
    o.timestamp = kStamp;
    const std::string text = exportBusFile(defaultDesign(), o);
    EXPECT_TRUE(sameAsGolden(text, golden("default.bus", text)));
}

TEST(AdamsBus, CurvesAndDampingFollowTheModel) {
    Design d = xOnly();
    DirectionDesign rx = d.directions.at(Direction::X);  // rotational direction in deg and N*mm
    rx.elastic.kNPerMm = 2.0e4;
    rx.elastic.kmaxNPerMm = 1.0e5;
    rx.elastic.x1Mm = 3.0;
    rx.elastic.x2Mm = 6.0;
    rx.calibration.amplitudeMm = 1.0;
    rx.calibration.kQsNPerMm = 3.0e4;
    rx.calibration.kDynNPerMm = 3.6e4;
    d.directions[Direction::Rx] = rx;
    ASSERT_TRUE(calibrate(rx).ok());
    const std::string text = exportBusFile(d, {});
    for (const char* block : {"[MDI_HEADER]", "[UNITS]", "[DAMPING]", "[FX_CURVE]", "[FY_CURVE]",
                              "[FZ_CURVE]", "[TX_CURVE]", "[TY_CURVE]", "[TZ_CURVE]"})
        EXPECT_NE(text.find(std::string("\n") + block + "\n"), std::string::npos) << block;
    EXPECT_NE(text.find(" ANGLE  = 'degrees'"), std::string::npos);
    // damping: c = Im K*(w_cal, x0) / w_cal
    const DirectionDesign& x = d.directions.at(Direction::X);
    const double w = hzToRadPerS(15.0);
    const double c = Model(calibrate(x).parameters).equivalentStiffnessNPerMm(w, 0.5).imag() / w;
    const auto at = text.find("FX_DAMPING = ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_NEAR(std::stod(text.substr(at + 13)), c, 1e-12 * c);
    // Im K* / w equals K_dyn sin(phi_dyn) / w for the exact routine
    EXPECT_NEAR(c, 1100.0 * std::sin(degToRad(9.0)) / w, 1e-3 * c);
    // the TX curve is in degrees and N*mm: at 1 deg it carries the elastic 2e4 N*mm/deg
    const auto tx = text.find("[TX_CURVE]");
    std::istringstream rows(text.substr(tx));
    std::string line;
    std::getline(rows, line);
    std::getline(rows, line);
    double xv = 0, fv = 0, xPrev = -1e9;
    int n = 0;
    while (rows >> xv >> fv) {
        EXPECT_GT(xv, xPrev);
        xPrev = xv;
        ++n;
    }
    EXPECT_EQ(n, 41);
    EXPECT_NE(text.find("direction y is not modelled"), std::string::npos);
}

namespace {

// The (x, y) rows of a .bus curve block.
std::vector<std::pair<double, double>> busCurve(const std::string& text, const std::string& name) {
    std::vector<std::pair<double, double>> out;
    const auto at = text.find("[" + name + "_CURVE]");
    if (at == std::string::npos) return out;
    std::istringstream rows(text.substr(at));
    std::string line;
    std::getline(rows, line);  // [..._CURVE]
    while (std::getline(rows, line)) {
        if (line.empty() || line[0] == '$') {
            if (line.rfind("$ WARNING", 0) == 0) continue;
            break;
        }
        if (line.find('{') != std::string::npos) continue;  // column labels
        std::istringstream r(line);
        double x = 0, y = 0;
        if (!(r >> x >> y)) break;
        out.emplace_back(x, y);
    }
    return out;
}

}  // namespace

TEST(AdamsBus, NameWithAQuoteStaysInsideItsString) {
    Design d = xOnly();
    d.name = "Tom's front bush\nsecond line";
    const std::string text = exportBusFile(d, {});
    const auto at = text.find("{comment_string}\n");
    ASSERT_NE(at, std::string::npos);
    std::istringstream rest(text.substr(at));
    std::string line;
    std::getline(rest, line);
    std::getline(rest, line);
    ASSERT_GE(line.size(), 2u);
    EXPECT_EQ(line.front(), '\'');
    EXPECT_EQ(line.back(), '\'');
    EXPECT_EQ(std::count(line.begin(), line.end(), '\''), 2) << line;  // one string
    EXPECT_NE(line.find("Tom`s front bush second line"), std::string::npos) << line;
}

TEST(AdamsBus, CurvesSpanAVehicleTravelByDefaultAndTheTravelAsked) {
    const Design d = xOnly();
    const auto fx = busCurve(exportBusFile(d, {}), "FX");
    ASSERT_EQ(fx.size(), 41u);
    EXPECT_LE(fx.front().first, -kBusDefaultTravelMm);
    EXPECT_GE(fx.back().first, kBusDefaultTravelMm);
    // the backbone is odd (virgin curve from 0) and restoring
    EXPECT_NEAR(fx.front().second, -fx.back().second, 1e-9 * std::abs(fx.back().second));
    EXPECT_GT(fx.back().second, 0.0);
    const auto tx = busCurve(exportBusFile(d, {}), "TX");
    ASSERT_FALSE(tx.empty());
    EXPECT_LE(tx.front().first, -kBusDefaultTravelDeg);
    BusExportOptions o;
    o.travelMm = 25.0;
    o.travelDeg = 45.0;
    const std::string asked = exportBusFile(d, o);
    EXPECT_EQ(busCurve(asked, "FX").front().first, -25.0);
    EXPECT_EQ(busCurve(asked, "FX").back().first, 25.0);
    EXPECT_EQ(busCurve(asked, "TX").back().first, 45.0);
}

TEST(AdamsBus, UnmodelledDirectionsGetAStatedStiffDefaultNotAFreeDof) {
    const Design d = xOnly();
    const std::string text = exportBusFile(d, {});
    const double kmax = calibrate(d.directions.at(Direction::X)).parameters.elastic.kmaxNPerMm;
    // y: ten times the stiffest modelled translational tangent, linear through 0
    const auto fy = busCurve(text, "FY");
    ASSERT_EQ(fy.size(), 3u);
    EXPECT_EQ(fy[1].second, 0.0);
    const double k = fy[2].second / fy[2].first;
    EXPECT_NEAR(k, kBusUnmodelledStiffnessFactor * kmax, 1e-9 * k);
    EXPECT_NEAR(fy[0].second / fy[0].first, k, 1e-9 * k);
    // rx: no rotational direction modelled, the fixed default in N*mm/deg
    const auto tx = busCurve(text, "TX");
    ASSERT_EQ(tx.size(), 3u);
    EXPECT_NEAR(tx[2].second / tx[2].first, kBusUnmodelledStiffnessNmmPerDeg, 1e-3);
    EXPECT_NE(text.find("direction y is not modelled: stiff linear default"), std::string::npos);
}
