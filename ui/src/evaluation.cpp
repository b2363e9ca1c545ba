#include "bushing/ui/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "bushing/core/berg_friction.hpp"
#include "bushing/core/elastic.hpp"
#include "bushing/core/units.hpp"

namespace bushing::ui {

namespace {

constexpr int kCurveSamples = 401;  // static curve (odd: includes 0)

double niceCeil(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
        if (v <= m * p * (1.0 + 1e-12)) return m * p;
    return 10.0 * p;
}

// The straight main spring of a linear or hydro direction [N/mm].
double springStiffnessNPerMm(const core::DirectionDesign& d) {
    return d.type == core::BushingType::Linear ? d.linear.kNPerMm : d.hydro.kStaticNPerMm;
}

StaticCurveData staticCurve(const core::DirectionDesign& d) {
    StaticCurveData out;
    if (d.type != core::BushingType::Rubber) {
        out.rubber = false;
        out.capStartMm = std::numeric_limits<double>::infinity();
        const double range = staticCurveRangeMm(d);
        out.displacementMm = core::linSpace(-range, range, kCurveSamples);
        const double k = springStiffnessNPerMm(d);
        for (double x : out.displacementMm)
            out.elasticForceN.push_back(std::isfinite(k) ? k * x : 0.0);
        return out;
    }
    const core::ElasticCurve curve(d.elastic);
    out.capStartMm = curve.capStartMm();
    const double range = staticCurveRangeMm(d);
    out.displacementMm = core::linSpace(-range, range, kCurveSamples);
    out.elasticForceN.reserve(out.displacementMm.size());
    for (double x : out.displacementMm) out.elasticForceN.push_back(curve.forceN(x));
    return out;
}

AmplitudeSweep amplitudeSweep(const core::Model& model, double frequencyHz,
                              const std::vector<double>& amplitudesMm) {
    AmplitudeSweep s;
    s.frequencyHz = frequencyHz;
    s.amplitudeMm = amplitudesMm;
    const double w = core::hzToRadPerS(frequencyHz);
    for (double a : amplitudesMm) {
        const std::complex<double> k = model.equivalentStiffnessNPerMm(w, a);
        s.kDynNPerMm.push_back(std::abs(k));
        s.lossAngleDeg.push_back(core::lossAngleDeg(k));
    }
    return s;
}

// The sweep frequencies: log-spaced over sweepRangeHz, plus the direction's own
// frequencies (f_qs, f_cal, the loss-angle peak) as exact samples, so a peak or a target
// is never missed between two samples.
std::vector<double> sweepFrequencies(const core::DirectionDesign& d) {
    const auto [fLo, fHi] = sweepRangeHz(d);
    std::vector<double> f = core::logSpace(fLo, fHi, kSweepPoints);
    const auto add = [&](double v) {
        if (std::isfinite(v) && v >= fLo && v <= fHi) f.push_back(v);
    };
    switch (d.type) {
        case core::BushingType::Rubber:
            add(d.calibration.qsFrequencyHz);
            add(d.calibration.frequencyHz);
            break;
        case core::BushingType::Linear:
            add(d.linear.frequencyHz);
            break;
        case core::BushingType::Hydro:
            add(d.hydro.peakFrequencyHz);
            break;
    }
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end(),
                        [](double a, double b) { return std::abs(a - b) <= 1e-12 * b; }),
            f.end());
    return f;
}

// The two frequencies of the amplitude plot: the quasi-static one, then the dynamic one.
std::pair<double, double> amplitudeSweepFrequenciesHz(const core::DirectionDesign& d) {
    if (d.type == core::BushingType::Rubber)
        return {d.calibration.qsFrequencyHz, d.calibration.frequencyHz};
    return {kLowFrequencyHz, characteristicFrequencyHz(d)};
}

ModelCurves modelCurves(const core::Model& model, const core::DirectionDesign& design,
                        const PlotOptions& options) {
    ModelCurves out;
    out.routine = design.routine;
    const double f = plotLoopFrequencyHz(options, design);
    const std::vector<double> frequencies = sweepFrequencies(design);
    for (double a : options.amplitudesMm) {
        if (!(a > 0.0) || !std::isfinite(a)) continue;
        out.loops.push_back(core::simulateSteadyLoop(model, a, f, kLoopPointsPerCycle));
        out.sweeps.push_back(core::frequencySweep(model, a, frequencies));
    }
    const auto [aLo, aHi] = amplitudeRangeMm(design);
    const std::vector<double> amplitudes = core::logSpace(aLo, aHi, kAmplitudePoints);
    const auto [fQs, fDyn] = amplitudeSweepFrequenciesHz(design);
    out.amplitudeSweeps.push_back(amplitudeSweep(model, fQs, amplitudes));
    out.amplitudeSweeps.push_back(amplitudeSweep(model, fDyn, amplitudes));
    return out;
}

bool allFinite(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// A model that calibrated can still overflow for extreme inputs (1e300): no curve with a
// NaN or an infinity reaches a plot or an export; the evaluation reports it instead.
bool curvesFinite(const ModelCurves& m) {
    for (const core::LoopResult& l : m.loops)
        if (!allFinite(l.forceN) || !allFinite(l.displacementMm)) return false;
    for (const auto& sweep : m.sweeps)
        for (const core::SweepPoint& p : sweep)
            if (!std::isfinite(p.kDynNPerMm) || !std::isfinite(p.lossAngleDeg)) return false;
    for (const AmplitudeSweep& a : m.amplitudeSweeps)
        if (!allFinite(a.kDynNPerMm) || !allFinite(a.lossAngleDeg)) return false;
    return true;
}

}  // namespace

double plotLoopFrequencyHz(const PlotOptions& o, const core::CalibrationInputs& c) {
    return o.loopFrequencyHz > 0.0 && std::isfinite(o.loopFrequencyHz) ? o.loopFrequencyHz
                                                                       : c.frequencyHz;
}

AxisTitles axisTitles(const core::DirectionUnits& units) {
    if (!units.rotational) return {};
    return {.displacement = "Rotation \u03b8 [deg]",
            .deflection = "Rotation \u03b8 [deg]",
            .force = "Torque T [N\u00b7mm]",
            .stiffness = "|K*| [N\u00b7mm/deg]",
            .amplitude = "Amplitude \u03b8\u2080 [deg]",
            .displacementUnit = "deg"};
}

double characteristicFrequencyHz(const core::DirectionDesign& d) {
    switch (d.type) {
        case core::BushingType::Rubber:
            return d.calibration.frequencyHz;
        case core::BushingType::Linear:
            return d.linear.frequencyHz;
        case core::BushingType::Hydro:
            return d.hydro.peakFrequencyHz;
    }
    return d.calibration.frequencyHz;
}

double plotLoopFrequencyHz(const PlotOptions& o, const core::DirectionDesign& d) {
    return o.loopFrequencyHz > 0.0 && std::isfinite(o.loopFrequencyHz)
               ? o.loopFrequencyHz
               : characteristicFrequencyHz(d);
}

double referenceAmplitudeMm(const core::DirectionDesign& d) {
    return d.type == core::BushingType::Rubber ? d.calibration.amplitudeMm : 0.5;
}

std::vector<LoopPoint> loopPoints(const core::CalibrationInputs& c) {
    const double x0 = c.amplitudeMm;
    return {{x0, c.qsFrequencyHz},
            {0.5 * x0, c.frequencyHz},
            {x0, c.frequencyHz},
            {2.0 * x0, c.frequencyHz}};
}

std::vector<CalibrationTarget> calibrationTargets(const core::DirectionDesign& d) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (d.type == core::BushingType::Linear) {
        const core::LinearInputs& l = d.linear;
        const double f = l.frequencyHz;
        const std::complex<double> k(l.kNPerMm, core::hzToRadPerS(f) * l.dampingNsPerMm());
        const CalibrationTarget t{f, std::abs(k), core::lossAngleDeg(k)};
        if (!std::isfinite(t.frequencyHz) || !std::isfinite(t.kDynNPerMm) ||
            !std::isfinite(t.lossAngleDeg))
            return {};
        return {t};
    }
    if (d.type == core::BushingType::Hydro) {
        if (!std::isfinite(d.hydro.peakFrequencyHz) || !std::isfinite(d.hydro.peakLossAngleDeg))
            return {};
        return {{d.hydro.peakFrequencyHz, nan, d.hydro.peakLossAngleDeg}};
    }
    const auto uses = [&](const char* key) {
        for (const std::string& k : core::routineInputs(d.routine))
            if (k == key) return true;
        return false;
    };
    const core::CalibrationInputs& c = d.calibration;
    std::vector<CalibrationTarget> out;
    // Not a point to mark (the amplitude plot puts the targets at x0): an input is not a
    // finite number, which the validity panel reports.
    if (!std::isfinite(c.amplitudeMm) || !std::isfinite(c.qsFrequencyHz) ||
        !std::isfinite(c.frequencyHz))
        return out;
    const CalibrationTarget qs{c.qsFrequencyHz, uses("calibration.k_qs") ? c.kQsNPerMm : nan,
                               uses("calibration.phase_qs_deg") ? c.phaseQsDeg : nan};
    if (std::isfinite(qs.kDynNPerMm) || std::isfinite(qs.lossAngleDeg)) out.push_back(qs);
    out.push_back({c.frequencyHz, c.kDynNPerMm, c.phaseDynDeg});
    return out;
}

double staticCurveRangeMm(const core::DirectionDesign& d) {
    if (d.type != core::BushingType::Rubber)
        return niceCeil(std::max(2.0 * referenceAmplitudeMm(d), 1.0));
    const core::ElasticCurve curve(d.elastic);
    double range = std::max({1.5 * d.elastic.x2Mm, 2.0 * d.calibration.amplitudeMm, 1.0});
    const double cap = curve.capStartMm();
    if (std::isfinite(cap) && cap < 4.0 * range) range = std::max(range, 1.25 * cap);
    return niceCeil(range);
}

namespace {

// [lo, hi] widened to include f when it is a usable frequency.
void widen(std::pair<double, double>& range, double f) {
    if (!(f > 0.0) || !std::isfinite(f) || f < 1e-6 || f > 1e6) return;  // nonsense: ignored
    range.first = std::min(range.first, f);
    range.second = std::max(range.second, f);
}

}  // namespace

std::pair<double, double> sweepRangeHz(const core::CalibrationInputs& c) {
    std::pair<double, double> range{0.1, 100.0};
    widen(range, c.qsFrequencyHz);
    widen(range, c.frequencyHz);
    return range;
}

std::pair<double, double> sweepRangeHz(const core::DirectionDesign& d) {
    if (d.type == core::BushingType::Rubber) return sweepRangeHz(d.calibration);
    std::pair<double, double> range{0.1, 100.0};
    widen(range, characteristicFrequencyHz(d));
    return range;
}

std::pair<double, double> amplitudeRangeMm(const core::CalibrationInputs& c) {
    const double x0 = std::isfinite(c.amplitudeMm) && c.amplitudeMm > 0.0 && c.amplitudeMm < 1e6
                          ? c.amplitudeMm
                          : 0.5;
    return {std::min(0.02, x0 / 5.0), std::max(3.0, 4.0 * x0)};
}

std::pair<double, double> amplitudeRangeMm(const core::DirectionDesign& d) {
    if (d.type == core::BushingType::Rubber) return amplitudeRangeMm(d.calibration);
    return {0.02, 3.0};
}

Evaluation evaluate(const core::DirectionDesign& design, std::uint64_t sequence,
                    const PlotOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Evaluation e;
    e.sequence = sequence;
    e.design = design;
    e.options = options;
    e.direction = options.direction;
    e.modelled = options.directionModelled;
    e.units = core::directionUnits(options.direction);
    e.titles = axisTitles(e.units);
    e.frequencyRangeHz = sweepRangeHz(design);
    e.amplitudeRangeMm = amplitudeRangeMm(design);
    e.referenceAmplitudeMm = referenceAmplitudeMm(design);
    if (!options.directionModelled) {
        e.calibration.issues.push_back(
            {core::Severity::Error,
             {},
             "direction " + options.direction +
                 " is not modelled: it is exported as zero stiffness. Use \"Model this "
                 "direction\" to give it inputs."});
        e.computeMs = 0.0;
        return e;
    }
    e.calibration = core::calibrate(design);
    e.staticCurve = staticCurve(design);
    if (e.ok()) {
        const core::ModelParameters& p = e.calibration.parameters;
        const core::Model model(p);
        const double x0 = referenceAmplitudeMm(design);
        const std::vector<LoopPoint> points =
            design.type == core::BushingType::Rubber
                ? loopPoints(design.calibration)
                : std::vector<LoopPoint>{{x0, kLowFrequencyHz},
                                         {0.5 * x0, characteristicFrequencyHz(design)},
                                         {x0, characteristicFrequencyHz(design)},
                                         {2.0 * x0, characteristicFrequencyHz(design)}};
        for (const LoopPoint& lp : points)
            e.loops.push_back(core::simulateSteadyLoop(model, lp.amplitudeMm, lp.frequencyHz,
                                                       kLoopPointsPerCycle));
        e.sweep = core::frequencySweep(model, x0, sweepFrequencies(design));
        e.curves = modelCurves(model, design, options);
        e.amplitudeSweeps = e.curves.amplitudeSweeps;
        StaticCurveData& sc = e.staticCurve;
        if (design.type == core::BushingType::Rubber)
            for (std::size_t i = 0; i < sc.displacementMm.size(); ++i)
                sc.backboneForceN.push_back(
                    sc.elasticForceN[i] +
                    core::bergForceN(p.friction, 0.0, 0.0, sc.displacementMm[i]));
        bool finite = curvesFinite(e.curves) && allFinite(sc.backboneForceN);
        for (const core::LoopResult& l : e.loops) finite = finite && allFinite(l.forceN);
        if (!finite) {
            e.calibration.issues.push_back(
                {core::Severity::Error,
                 {},
                 "the model's forces overflow (not finite) for these inputs: bring the "
                 "inputs back to a physical size."});
            e.loops.clear();
            e.sweep.clear();
            e.curves = {};
            e.amplitudeSweeps.clear();
            sc.backboneForceN.clear();
        }
    }
    if (!allFinite(e.staticCurve.elasticForceN) || !allFinite(e.staticCurve.displacementMm)) {
        e.staticCurve.displacementMm.clear();  // nothing rather than a NaN on the plot
        e.staticCurve.elasticForceN.clear();
        e.staticCurve.backboneForceN.clear();
    }
    if (options.compareRoutine && *options.compareRoutine != design.routine &&
        design.type == core::BushingType::Rubber) {
        core::DirectionDesign other = design;
        other.routine = *options.compareRoutine;
        core::CalibrationResult r = core::calibrate(other);
        if (r.ok()) {
            ModelCurves m = modelCurves(core::Model(r.parameters), other, options);
            if (curvesFinite(m)) e.compare = std::move(m);
        } else {
            e.compareIssues = std::move(r.issues);
        }
    }
    e.computeMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return e;
}

}  // namespace bushing::ui
