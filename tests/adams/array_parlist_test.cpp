// The ARRAY layout of the par-list (FieldExportOptions::parListInArray, --layout array):
// no continuation inside USER(...), the ARRAY's NUMBERS are the par-list exactly, and the
// library, reading the ARRAY through c_gtaray as it does inside Adams, gives the same
// forces bit for bit as from the USER list. This test executable exports its own
// c_gtaray (ENABLE_EXPORTS), as the Adams solver does, serving the ARRAYs it parsed.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "adams_test_support.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/support/units.hpp"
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
