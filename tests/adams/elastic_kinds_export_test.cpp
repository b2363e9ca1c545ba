// The elastic curve kinds in the .bus file and in the adams-rig dataset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/export/rig_export.hpp"
#include "elastic_kinds_support.hpp"

using namespace bushing::core;

namespace {

struct Curve {
    std::vector<double> x, f;
    double at(double xv) const {
        for (std::size_t i = 0; i < x.size(); ++i)
            if (x[i] == xv) return f[i];
        return NAN;
    }
};

// The rows of a curve block ('$' lines are comments), up to the next block.
Curve busCurve(const std::string& text, const std::string& block) {
    Curve c;
    std::istringstream rows(text.substr(text.find("[" + block + "]")));
    std::string line;
    std::getline(rows, line);  // [FX_CURVE]
    std::getline(rows, line);  // { x  fx }
    while (std::getline(rows, line)) {
        if (line.empty() || line[0] == '$') {
            if (line.rfind("$-", 0) == 0) break;  // the next block's rule
            continue;
        }
        std::istringstream r(line);
        double xv = 0, fv = 0;
        if (!(r >> xv >> fv)) break;
        c.x.push_back(xv);
        c.f.push_back(fv);
    }
    return c;
}

}  // namespace

// A table's force-deflection block: through each of its points inside the travel (side
// scales applied), through its preload at zero, and the designer's backbone (elastic curve +
// friction) at every row.
TEST(ElasticKindsBus, TableCurveCarriesItsPointsScalesAndPreload) {
    const Design d = test::tableDesign();
    const std::string text = exportBusFile(d, {});
    const Curve c = busCurve(text, "FX_CURVE");
    ASSERT_GT(c.x.size(), 41u);
    EXPECT_TRUE(std::is_sorted(c.x.begin(), c.x.end()));
    const ModelParameters p = calibrate(d.directions.at(Direction::X)).parameters;
    const std::vector<double> want = staticBackboneForceN(p, c.x);
    for (std::size_t i = 0; i < c.x.size(); ++i)
        EXPECT_NEAR(c.f[i], want[i], 1e-12 * 1e4) << "x = " << c.x[i];
    // the points, scaled about T(0) = 40 N: F = 40 + s (T - 40), plus the friction backbone
    const double ff = bergForceN(p.friction, 0.0, 0.0, 4.0);
    EXPECT_NEAR(c.at(4.0), 40.0 + 1.1 * (3600.0 - 40.0) + ff, 1e-9);
    const double ffn = bergForceN(p.friction, 0.0, 0.0, -4.0);
    EXPECT_NEAR(c.at(-4.0), 40.0 + 0.9 * (-1500.0 - 40.0) + ffn, 1e-9);
    EXPECT_NEAR(c.at(0.0), 40.0, 1e-12);  // the preload (friction is zero at zero)
    EXPECT_NE(text.find("a preload"), std::string::npos);
}

// The asymmetric polynomial's block: each side its own (the negative side softer here).
TEST(ElasticKindsBus, AsymmetricCurveHasItsOwnSides) {
    const Design d = test::asymmetricDesign();
    const Curve c = busCurve(exportBusFile(d, {}), "FX_CURVE");
    const ModelParameters p = calibrate(d.directions.at(Direction::X)).parameters;
    const std::vector<double> want = staticBackboneForceN(p, c.x);
    bool asymmetric = false;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        EXPECT_NEAR(c.f[i], want[i], 1e-12 * std::max(1.0, std::abs(want[i])));
        const std::size_t mirror = c.x.size() - 1 - i;
        asymmetric = asymmetric || std::abs(c.f[i] + c.f[mirror]) > 0.05 * std::abs(c.f[i]);
    }
    EXPECT_TRUE(asymmetric);
}

// The adams-rig dataset of a table design: the SPLINE, the ARRAY with the par-list, the
// FIELD naming it; read back strictly as a dataset.
TEST(ElasticKindsRig, TableDesignsDatasetHoldsTheSplineAndTheArray) {
    const Design d = test::tableDesign();
    RigExportOptions o;
    o.amplitudeMm = 2.0;
    o.frequencyHz = 5.0;
    o.field.fieldId = 40;
    o.field.iMarker = 1001;
    o.field.jMarker = 1002;
    o.field.timestamp = "2026-01-01T00:00:00Z";
    const AdamsRig rig = exportAdamsRig(d, o);
    const AdmDataset ds = parseAdmDataset(rig.adm, "rig.adm");
    const AdmStatement *spline = nullptr, *array = nullptr, *field = nullptr;
    for (const AdmStatement& st : ds.statements) {
        if (st.name == "SPLINE" && st.id == 40) spline = &st;
        if (st.name == "ARRAY" && st.id == 40) array = &st;
        if (st.name == "FIELD" && st.id == 40) field = &st;
    }
    ASSERT_NE(spline, nullptr);
    ASSERT_NE(array, nullptr);
    ASSERT_NE(field, nullptr);
    const std::vector<double> x = test::valueList(spline->arguments.at("X")),
                              y = test::valueList(spline->arguments.at("Y"));
    EXPECT_EQ(x.size(), y.size());
    EXPECT_GT(x.size(), 100u);
    const std::vector<double> par = test::valueList(array->arguments.at("NUMBERS"));
    EXPECT_EQ(par.at(21), 40.0);  // the SPLINE named in the par-list
    EXPECT_EQ(field->userConstants, (std::vector<double>{kParListInArray, 40.0}));
}
