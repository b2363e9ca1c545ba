#include "bushing/core/curves.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/core/csv.hpp"
#include "bushing/core/simulation.hpp"
#include "bushing/core/units.hpp"

namespace bushing::core {

std::vector<Curve> designCurves(const DirectionDesign& d, const CurveOptions& o) {
    std::vector<Curve> out;
    const CalibrationResult c = calibrate(d);
    if (!c.ok()) return out;
    const Model m(c.parameters);
    const double floop = o.loopFrequencyHz > 0.0 ? o.loopFrequencyHz : d.calibration.frequencyHz;
    for (double a : o.amplitudesMm) {
        const LoopResult l = simulateSteadyLoop(m, a, floop, o.loopPoints);
        out.push_back({"loop x0=" + formatNumber(a) + "mm f=" + formatNumber(floop) + "Hz",
                       "displacement [mm]", "force [N]", l.displacementMm, l.forceN});
    }
    const auto freqs = logSpace(o.fMinHz, o.fMaxHz, o.sweepPoints);
    for (double a : o.amplitudesMm) {
        Curve k{"k_dyn x0=" + formatNumber(a) + "mm",
                "frequency [Hz]",
                "dynamic stiffness [N/mm]",
                {},
                {}};
        Curve p{"loss_angle x0=" + formatNumber(a) + "mm",
                "frequency [Hz]",
                "loss angle [deg]",
                {},
                {}};
        for (const SweepPoint& s : frequencySweep(m, a, freqs)) {
            k.x.push_back(s.frequencyHz);
            k.y.push_back(s.kDynNPerMm);
            p.x.push_back(s.frequencyHz);
            p.y.push_back(s.lossAngleDeg);
        }
        out.push_back(std::move(k));
        out.push_back(std::move(p));
    }
    const double travel = 1.25 * std::max(3.0, d.elastic.x2Mm);
    Curve el{"static elastic", "deflection [mm]", "force [N]", {}, {}};
    Curve bb{"static elastic+friction backbone", "deflection [mm]", "force [N]", {}, {}};
    const ElasticCurve e(c.parameters.elastic);
    for (double x : linSpace(-travel, travel, 201)) {
        el.x.push_back(x);
        el.y.push_back(e.forceN(x));
        bb.x.push_back(x);
        bb.y.push_back(e.forceN(x) + bergForceN(c.parameters.friction, 0.0, 0.0, x));
    }
    out.push_back(std::move(el));
    out.push_back(std::move(bb));
    Curve ka{"k_dyn vs amplitude f=" + formatNumber(d.calibration.frequencyHz) + "Hz",
             "amplitude [mm]",
             "dynamic stiffness [N/mm]",
             {},
             {}};
    Curve pa{"loss_angle vs amplitude f=" + formatNumber(d.calibration.frequencyHz) + "Hz",
             "amplitude [mm]",
             "loss angle [deg]",
             {},
             {}};
    const double w = hzToRadPerS(d.calibration.frequencyHz);
    for (double a : logSpace(0.02, 3.0, 100)) {
        const auto k = m.equivalentStiffnessNPerMm(w, a);
        ka.x.push_back(a);
        ka.y.push_back(std::abs(k));
        pa.x.push_back(a);
        pa.y.push_back(lossAngleDeg(k));
    }
    out.push_back(std::move(ka));
    out.push_back(std::move(pa));
    return out;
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
