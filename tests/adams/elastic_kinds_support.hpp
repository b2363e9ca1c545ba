#pragma once
// Shared by the tests of the elastic curve kinds in the exports (array_parlist_test.cpp,
// without an Adams spline utility; fiesub_spline_test.cpp, with one): the table and the
// asymmetric designs, the exported statements as a solver holds them, and the library driven
// through a displacement history against the core's own model on the same history.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "adams_test_support.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core::test {

// A measured-looking static curve: soft towards the voids (x < 0), stiff the other way,
// preloaded (F(0) = 40 N), scaled per side.
inline Design tableDesign() {
    Design d;
    d.name = "table curve";
    DirectionDesign x = defaultDesign().directions.at(Direction::X);
    x.elastic.kind = ElasticKind::Table;
    x.elastic.table = {{-6.0, -2900.0}, {-4.0, -1500.0}, {-2.5, -820.0}, {-1.0, -300.0},
                       {0.0, 40.0},     {0.8, 420.0},    {2.0, 1150.0},  {3.0, 2050.0},
                       {4.0, 3600.0},   {5.0, 6400.0}};
    x.elastic.scalePos = 1.1;
    x.elastic.scaleNeg = 0.9;
    d.directions[Direction::X] = x;
    return d;
}

// The asymmetric polynomial: the negative side softer, later and capped lower.
inline Design asymmetricDesign() {
    Design d;
    d.name = "asymmetric curve";
    DirectionDesign x = defaultDesign().directions.at(Direction::X);
    x.elastic.kind = ElasticKind::PolynomialAsymmetric;
    x.elastic.x1NegMm = 1.5;
    x.elastic.x2NegMm = 3.5;
    x.elastic.c1NegNPerMm3 = 8.0;
    x.elastic.c2NegNPerMm3 = 60.0;
    x.elastic.kmaxNegNPerMm = 1800.0;
    d.directions[Direction::X] = x;
    return d;
}

inline std::vector<double> valueList(const std::string& text) {
    std::vector<double> out;
    std::stringstream parts(text);
    for (std::string v; std::getline(parts, v, ',');) out.push_back(std::stod(v));
    return out;
}

// What a solver holds of an exported fragment: the FIELDs, the ARRAYs' NUMBERS and the
// SPLINEs' X and Y by id.
struct ExportedStatements {
    std::vector<AdmStatement> statements;
    std::map<int, std::vector<double>> arrays;
    std::map<int, std::pair<std::vector<double>, std::vector<double>>> splines;
    const AdmStatement& field() const {
        for (const AdmStatement& st : statements)
            if (st.name == "FIELD") return st;
        throw std::runtime_error("no FIELD");
    }
};

inline ExportedStatements exported(const Design& d, UnitSystem units, int fieldId) {
    FieldExportOptions o;
    o.units = units;
    o.fieldId = fieldId;
    o.timestamp = "2026-01-01T00:00:00Z";
    ExportedStatements e;
    e.statements = parseAdm(exportFieldStatements(d, o), "kinds.adm");
    for (const AdmStatement& st : e.statements) {
        if (st.name == "ARRAY") e.arrays[st.id] = valueList(st.arguments.at("NUMBERS"));
        if (st.name == "SPLINE")
            e.splines[st.id] = {valueList(st.arguments.at("X")), valueList(st.arguments.at("Y"))};
    }
    return e;
}

// The library's force (N) on FIELD `field` along x(t) = offset + amplitude sin(2 pi f t),
// 3 cycles of 400 steps from rest, against the core's model (the designer's calibration and
// Model::step, mm-N-s) on the same history: the worst difference as a fraction of the peak.
inline double worstLibraryVsCore(const Design& d, const AdmStatement& field, UnitSystem units,
                                 double offsetMm, double amplitudeMm, double frequencyHz,
                                 double* peakOut = nullptr) {
    auto& lib = fiesubLibrary();
    const Model model(calibrate(d.directions.at(Direction::X)).parameters);
    ModelState s = model.initialState(0.0, offsetMm);
    const double perMm = units == UnitSystem::MNS ? 1e-3 : 1.0;
    sAdamsField fie{field.id, static_cast<int>(field.userConstants.size()),
                    field.userConstants.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, out[6], dfd[36], dfv[36];
    const double w = hzToRadPerS(frequencyHz);
    double worst = 0.0, peak = 0.0;
    const int steps = 3 * 400;
    for (int k = 0; k <= steps; ++k) {
        const double t = k / (400.0 * frequencyHz);
        const double x = offsetMm + amplitudeMm * std::sin(w * t);
        const double v = amplitudeMm * w * std::cos(w * t);
        disp[0] = x * perMm;
        velo[0] = v * perMm;
        lib.c(&fie, t, disp, velo, 1, 0, out, dfd, dfv);
        const double core = model.step(s, t, x, v);
        worst = std::max(worst, std::abs(-out[0] - core));
        peak = std::max(peak, std::abs(core));
        if (!std::isfinite(out[0])) return INFINITY;
    }
    if (peakOut) *peakOut = peak;
    return worst / peak;
}

}  // namespace bushing::core::test
