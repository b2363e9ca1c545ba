// The ARRAY layout of the par-list (FieldExportOptions::parListInArray, --layout array):
// no continuation inside USER(...), the ARRAY's NUMBERS are the par-list exactly, and the
// library, reading the ARRAY through c_gtaray as it does inside Adams, gives the same
// forces bit for bit as from the USER list. This test executable exports its own
// c_gtaray (ENABLE_EXPORTS), as the Adams solver does, serving the ARRAYs it parsed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "adams_test_support.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/support/units.hpp"
#include "elastic_kinds_support.hpp"
#include "fiesub.h"

using namespace bushing::core;

namespace {

std::map<int, std::vector<double>>& arrays() {  // ARRAY/id -> NUMBERS, as the solver holds them
    static std::map<int, std::vector<double>> a;
    return a;
}

std::vector<double> numbers(const std::string& text) {
    std::vector<double> out;
    std::stringstream parts(text);
    for (std::string v; std::getline(parts, v, ',');) out.push_back(std::stod(v));
    return out;
}

}  // namespace

// The Adams utility (slv_c_utils.h): the values of ARRAY/id; istat != 0 for no such ARRAY.
extern "C" __attribute__((visibility("default"))) void c_gtaray(int id, double* array, int* number,
                                                                int* istat) {
    const auto it = arrays().find(id);
    if (it == arrays().end()) {
        *number = 0;
        *istat = -1;
        return;
    }
    for (std::size_t k = 0; k < it->second.size(); ++k) array[k] = it->second[k];
    *number = static_cast<int>(it->second.size());
    *istat = 0;
}

TEST(ParListArray, NoContinuationInsideUserAndTheArrayIsTheParList) {
    for (UnitSystem u : {UnitSystem::MmNS, UnitSystem::MNS}) {
        const Design d = test::threeDirectionDesign();
        FieldExportOptions o;
        o.units = u;
        o.fieldId = 70;
        o.parListInArray = true;
        o.timestamp = "2026-01-01T00:00:00Z";
        const std::string text = exportFieldStatements(d, o);
        // every FUNCTION = USER(...) is complete on its own line
        std::istringstream lines(text);
        for (std::string l; std::getline(lines, l);)
            if (l.rfind(", FUNCTION", 0) == 0) {
                EXPECT_NE(l.find(")\\"), std::string::npos) << l;
            }
        const auto statements = parseAdm(text, "array.adm");
        const auto modelled = modelledDirections(d);
        std::size_t fields = 0;
        for (const AdmStatement& st : statements) {
            if (st.name != "FIELD") continue;
            ASSERT_EQ(st.userConstants, (std::vector<double>{kParListInArray, double(st.id)}));
            const AdmStatement* array = nullptr;
            for (const AdmStatement& a : statements)
                if (a.name == "ARRAY" && a.id == st.id) array = &a;
            ASSERT_NE(array, nullptr) << "no ARRAY/" << st.id;
            EXPECT_TRUE(array->arguments.count("IC"));
            const auto& [direction, r] = modelled.at(fields);
            const std::vector<double> par =
                encodeParList(calibrate(r).parameters, r.routine, direction, u, r.type);
            EXPECT_EQ(numbers(array->arguments.at("NUMBERS")), par);  // bit for bit
            EXPECT_EQ(std::stoi(array->arguments.at("SIZE")), static_cast<int>(par.size()));
            ++fields;
        }
        EXPECT_EQ(fields, modelled.size());
    }
}

TEST(ParListArray, LibraryReadsTheArrayAndMatchesTheUserListBitForBit) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    const Design d = test::threeDirectionDesign();
    FieldExportOptions o;
    o.timestamp = "2026-01-01T00:00:00Z";
    o.fieldId = 80;
    o.parListInArray = true;
    const auto viaArray = parseAdm(exportFieldStatements(d, o), "array.adm");
    o.fieldId = 90;
    o.parListInArray = false;
    const auto viaUser = parseAdm(exportFieldStatements(d, o), "user.adm");
    arrays().clear();
    std::vector<const AdmStatement*> arrayFields;
    for (const AdmStatement& st : viaArray) {
        if (st.name == "ARRAY") arrays()[st.id] = numbers(st.arguments.at("NUMBERS"));
        if (st.name == "FIELD") arrayFields.push_back(&st);
    }
    ASSERT_EQ(arrayFields.size(), viaUser.size());
    lib.reset();
    for (std::size_t f = 0; f < viaUser.size(); ++f) {
        const AdmStatement& a = *arrayFields[f];
        const AdmStatement& u = viaUser[f];
        const int dir = static_cast<int>(u.userConstants.at(3)) - 1;
        sAdamsField fa{a.id, static_cast<int>(a.userConstants.size()), a.userConstants.data(), 1,
                       2};
        sAdamsField fu{u.id, static_cast<int>(u.userConstants.size()), u.userConstants.data(), 1,
                       2};
        double disp[6] = {}, velo[6] = {}, outA[6], outU[6], dA[36], dU[36], vA[36], vU[36];
        for (int k = 0; k <= 400; ++k) {
            const double t = k * 1e-3;
            disp[dir] = 1.5 * std::sin(2 * kPi * 7.0 * t);
            velo[dir] = 1.5 * 2 * kPi * 7.0 * std::cos(2 * kPi * 7.0 * t);
            lib.c(&fa, t, disp, velo, 1, 0, outA, dA, vA);
            lib.c(&fu, t, disp, velo, 1, 0, outU, dU, vU);
            ASSERT_EQ(outA[dir], outU[dir]) << "FIELD/" << a.id << " step " << k;
            ASSERT_EQ(dA[dir * 6 + dir], dU[dir * 6 + dir]);
        }
        EXPECT_NE(outA[dir], 0.0);
        EXPECT_STREQ(lib.lastError(a.id), "");
    }
}

// USER(0, id) naming an ARRAY the solver does not have stops the FIELD with a message.
TEST(ParListArray, AMissingArrayIsALoudError) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    arrays().clear();
    lib.reset();
    const double par[] = {kParListInArray, 123.0};
    sAdamsField f{55, 2, par, 1, 2};
    double disp[6] = {}, velo[6] = {}, out[6], dfd[36], dfv[36];
    lib.c(&f, 0.0, disp, velo, 1, 0, out, dfd, dfv);
    EXPECT_TRUE(std::isnan(out[0]));
    EXPECT_NE(std::string(lib.lastError(55)).find("ARRAY/123 cannot be read"), std::string::npos)
        << lib.lastError(55);
}

// ---- the elastic curve kinds (par-list layout 2), without an Adams spline utility ----
// (this executable exports c_gtaray only: the library interpolates a table's points itself)

// A table: the par-list (the points, the scales, the SPLINE id) is longer than USER(...)
// takes, so the FIELD is in the ARRAY form even when not asked; the SPLINE is written beside
// it with the FIELD's id; the library's forces equal the core's on the same history to
// round-off (its own Steffen interpolation of the par-list's points is the designer's).
TEST(ElasticKindsExport, TableWithoutTheSplineUtilityIsTheCoresCurve) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    const Design d = test::tableDesign();
    for (UnitSystem u : {UnitSystem::MmNS, UnitSystem::MNS}) {
        SCOPED_TRACE(unitSystemName(u));
        const test::ExportedStatements e = test::exported(d, u, 140);
        const AdmStatement& field = e.field();
        ASSERT_EQ(field.userConstants, (std::vector<double>{kParListInArray, 140.0}));
        ASSERT_TRUE(e.splines.count(140)) << "no SPLINE/140";
        const std::vector<double>& par = e.arrays.at(140);
        EXPECT_EQ(par[0], kParListVersionKinds);
        EXPECT_EQ(par[20], 3.0);    // kind: table
        EXPECT_EQ(par[21], 140.0);  // the SPLINE's id
        EXPECT_EQ(par[24], 10.0);   // points
        EXPECT_EQ(par.size(), static_cast<std::size_t>(kParListTableHead + 20));
        const ParList decoded = decodeParList(par.data(), static_cast<int>(par.size()));
        EXPECT_EQ(decoded.splineId, 140);
        const ElasticParameters back = designUnitParameters(decoded).elastic;
        EXPECT_EQ(back.kind, ElasticKind::Table);
        EXPECT_EQ(back.scalePos, 1.1);
        EXPECT_EQ(back.scaleNeg, 0.9);
        for (std::size_t i = 0; i < back.table.size(); ++i) {
            const ElasticPoint& want = d.directions.at(Direction::X).elastic.table[i];
            EXPECT_NEAR(back.table[i].deflectionMm, want.deflectionMm, 1e-15 * 6.0);
            EXPECT_NEAR(back.table[i].forceN, want.forceN, 1e-15 * 6400.0);
        }
        arrays() = e.arrays;
        lib.reset();
        double peak = 0.0;
        // through the preloaded zero, past the table's last point (its end-slope line)
        const double worst = test::worstLibraryVsCore(d, field, u, 0.5, 6.0, 3.0, &peak);
        EXPECT_LE(worst, u == UnitSystem::MmNS ? 1e-15 : 1e-12) << "peak " << peak << " N";
        RecordProperty(u == UnitSystem::MmNS ? "worst_mm" : "worst_m", std::to_string(worst));
        std::cout << "table, no c_akispl, " << unitSystemName(u)
                  << ": worst |library - core| = " << worst << " of the peak " << peak << " N\n";
        EXPECT_GT(peak, 6000.0);  // the stiff side was reached
        EXPECT_STREQ(lib.lastError(140), "");
    }
}

// The asymmetric polynomial: 26 constants, in USER(...) itself (at most 30); the library's
// forces equal the core's to round-off, and differ from the symmetric curve's on the
// negative side (the negative constants are read, not the positive ones mirrored).
TEST(ElasticKindsExport, AsymmetricPolynomialInTheUserListIsTheCoresCurve) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    const Design d = test::asymmetricDesign();
    for (UnitSystem u : {UnitSystem::MmNS, UnitSystem::MNS}) {
        SCOPED_TRACE(unitSystemName(u));
        const test::ExportedStatements e = test::exported(d, u, 150);
        const AdmStatement& field = e.field();
        ASSERT_EQ(field.userConstants.size(), static_cast<std::size_t>(kParListLengthAsymmetric));
        EXPECT_LE(kParListLengthAsymmetric, kMaxUserConstants);
        EXPECT_TRUE(e.arrays.empty());
        EXPECT_TRUE(e.splines.empty());
        EXPECT_EQ(field.userConstants[0], kParListVersionKinds);
        EXPECT_EQ(field.userConstants[20], 2.0);
        const ModelParameters back = designUnitParameters(
            decodeParList(field.userConstants.data(), kParListLengthAsymmetric));
        const ElasticParameters& want = d.directions.at(Direction::X).elastic;
        EXPECT_EQ(back.elastic.kind, ElasticKind::PolynomialAsymmetric);
        EXPECT_NEAR(back.elastic.x1NegMm, want.x1NegMm, 1e-15);
        EXPECT_NEAR(back.elastic.c2NegNPerMm3, want.c2NegNPerMm3, 1e-13);
        EXPECT_NEAR(back.elastic.kmaxNegNPerMm, want.kmaxNegNPerMm, 1e-12);
        lib.reset();
        const double worst = test::worstLibraryVsCore(d, field, u, 0.0, 4.0, 5.0);
        EXPECT_LE(worst, u == UnitSystem::MmNS ? 1e-15 : 1e-12);
        std::cout << "asymmetric, " << unitSystemName(u) << ": worst |library - core| = " << worst
                  << " of the peak\n";
        EXPECT_STREQ(lib.lastError(150), "");
    }
    // the symmetric design's loop is another: the asymmetric one is not mirrored
    Design sym = d;
    sym.directions.at(Direction::X).elastic.kind = ElasticKind::Polynomial;
    const test::ExportedStatements e = test::exported(d, UnitSystem::MmNS, 151);
    lib.reset();
    EXPECT_GT(test::worstLibraryVsCore(sym, e.field(), UnitSystem::MmNS, 0.0, 4.0, 5.0), 0.05);
}

// Layout 2's checks: a kind code, a point count, the table's order; layout 1 as before.
TEST(ElasticKindsExport, DecodeRejectsBadLayoutTwoLists) {
    const DirectionDesign r = test::tableDesign().directions.at(Direction::X);
    const std::vector<double> par = encodeParList(calibrate(r).parameters, r.routine, Direction::X,
                                                  UnitSystem::MmNS, BushingType::Rubber, 7);
    EXPECT_NO_THROW(decodeParList(par.data(), static_cast<int>(par.size())));
    auto expectRefused = [](std::vector<double> bad, const std::string& key) {
        try {
            decodeParList(bad.data(), static_cast<int>(bad.size()));
            ADD_FAILURE() << "accepted, expected an error at " << key;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    };
    auto bad = par;
    bad[20] = 4.0;  // no such kind
    expectRefused(bad, "USER(21)");
    bad = par;
    bad[24] = 11.0;  // a point count the list does not hold
    expectRefused(bad, "USER(0)");
    bad = par;
    std::swap(bad[kParListTableHead + 2], bad[kParListTableHead + 3]);  // deflections out of order
    expectRefused(bad, "USER(" + std::to_string(kParListTableHead + 4) + ")");
    bad = par;
    bad[kParListTableHead + 10 + 5] = bad[kParListTableHead + 10 + 4];  // a flat force
    expectRefused(bad, "USER(" + std::to_string(kParListTableHead + 10 + 6) + ")");
    bad = par;
    bad[22] = 0.0;  // a scale
    expectRefused(bad, "USER(23)");
    bad = par;
    bad.resize(kParListLength);  // version 2 without its kind
    expectRefused(bad, "USER(0)");
    // a symmetric polynomial is still layout 1, 20 constants
    const DirectionDesign poly = defaultDesign().directions.at(Direction::X);
    const std::vector<double> v1 =
        encodeParList(calibrate(poly).parameters, poly.routine, Direction::X, UnitSystem::MmNS);
    EXPECT_EQ(v1.size(), static_cast<std::size_t>(kParListLength));
    EXPECT_EQ(v1[0], kParListVersion);
}
