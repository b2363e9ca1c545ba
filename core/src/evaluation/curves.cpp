#include "bushing/core/evaluation/curves.hpp"

#include "bushing/core/measured/csv.hpp"

namespace bushing::core {

namespace {

constexpr const char* kFrequencyLabel = "Frequency f [Hz]";
constexpr const char* kLossAngleLabel = "Loss angle \u03b4 [deg]";

}  // namespace

std::vector<Curve> evaluationCurves(const Evaluation& e) {
    std::vector<Curve> out;
    if (!e.ok()) return out;
    const AxisTitles& t = e.titles;
    const std::string& unit = t.displacementUnit;
    const auto loop = [&](const LoopResult& l, const std::string& suffix) {
        out.push_back({"loop x0=" + formatNumber(l.amplitudeMm) + unit +
                           " f=" + formatNumber(l.frequencyHz) + "Hz" + suffix,
                       t.displacement, t.force, l.displacementMm, l.forceN});
    };
    if (e.loops.size() > kQsLoopIndex) loop(e.loops[kQsLoopIndex], " (quasi-static)");
    for (const LoopResult& l : e.curves.loops) loop(l, "");
    for (std::size_t i = 0; i < e.curves.sweeps.size() && i < e.curves.loops.size(); ++i) {
        const std::string x0 = " x0=" + formatNumber(e.curves.loops[i].amplitudeMm) + unit;
        Curve k{"k_dyn" + x0, kFrequencyLabel, t.stiffness, {}, {}};
        Curve p{"loss_angle" + x0, kFrequencyLabel, kLossAngleLabel, {}, {}};
        for (const SweepPoint& s : e.curves.sweeps[i]) {
            k.x.push_back(s.frequencyHz);
            k.y.push_back(s.kDynNPerMm);
            p.x.push_back(s.frequencyHz);
            p.y.push_back(s.lossAngleDeg);
        }
        out.push_back(std::move(k));
        out.push_back(std::move(p));
    }
    const StaticCurveData& sc = e.staticCurve;
    out.push_back({"static elastic", t.deflection, t.force, sc.displacementMm, sc.elasticForceN});
    if (!sc.backboneForceN.empty())
        out.push_back({"static elastic+friction backbone", t.deflection, t.force, sc.displacementMm,
                       sc.backboneForceN});
    for (const AmplitudeSweep& a : e.curves.amplitudeSweeps) {
        const std::string f = " vs amplitude f=" + formatNumber(a.frequencyHz) + "Hz";
        out.push_back({"k_dyn" + f, t.amplitude, t.stiffness, a.amplitudeMm, a.kDynNPerMm});
        out.push_back(
            {"loss_angle" + f, t.amplitude, kLossAngleLabel, a.amplitudeMm, a.lossAngleDeg});
    }
    return out;
}

std::vector<Curve> designCurves(const DirectionDesign& d, const PlotOptions& o) {
    return evaluationCurves(evaluate(d, o));
}

namespace {
// RFC 4180: a field holding a comma, a quote or a line break is quoted, quotes doubled
// (curve names such as "loop x0=0.5mm, f=15Hz" or a file name with a comma).
std::string csvField(const std::string& v) {
    if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
    std::string q = "\"";
    for (char ch : v) {
        if (ch == '"') q += '"';
        q += ch;
    }
    return q + "\"";
}
}  // namespace

std::string curvesToCsv(const std::vector<Curve>& curves) {
    std::string s = "curve,x_label,y_label,x,y\n";
    for (const Curve& c : curves) {
        const std::string head =
            csvField(c.name) + "," + csvField(c.xLabel) + "," + csvField(c.yLabel) + ",";
        for (std::size_t i = 0; i < c.x.size(); ++i)
            s += head + formatNumber(c.x[i]) + "," + formatNumber(c.y[i]) + "\n";
    }
    return s;
}

}  // namespace bushing::core
