#include "bushing/core/evaluation/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <exception>
#include <limits>
#include <string>

#include "bushing/core/design/validity.hpp"
#include "bushing/core/model/berg_friction.hpp"
#include "bushing/core/model/elastic.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {

double niceCeil(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
        if (v <= m * p * (1.0 + 1e-12)) return m * p;
    return 10.0 * p;
}

// The straight main spring of a linear or hydro direction [N/mm].
double springStiffnessNPerMm(const DirectionDesign& d) {
    return d.type == BushingType::Linear ? d.linear.kNPerMm : d.hydro.kStaticNPerMm;
}

bool allFinite(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

AmplitudeSweep amplitudeSweep(const Model& model, double frequencyHz,
                              const std::vector<double>& amplitudesMm) {
    AmplitudeSweep s;
    s.frequencyHz = frequencyHz;
    s.amplitudeMm = amplitudesMm;
    const double w = hzToRadPerS(frequencyHz);
    for (double a : amplitudesMm) {
        const std::complex<double> k = model.equivalentStiffnessNPerMm(w, a);
        s.kDynNPerMm.push_back(std::abs(k));
        s.lossAngleDeg.push_back(lossAngleDeg(k));
    }
    return s;
}

// The two frequencies of the amplitude plot: the quasi-static one, then the dynamic one.
std::pair<double, double> amplitudeSweepFrequenciesHz(const DirectionDesign& d) {
    if (d.type == BushingType::Rubber)
        return {d.calibration.qsFrequencyHz, d.calibration.frequencyHz};
    return {kLowFrequencyHz, characteristicFrequencyHz(d)};
}

// What the measured tests of the evaluated direction put on the plots (issue 25): the
// frequency and amplitude axes reach past each test (by kTestMargin) and the amplitude plot
// gets a sweep at each test frequency that is not about f_qs or f_cal.
struct TestSpans {
    std::pair<double, double> frequencyRangeHz;
    std::pair<double, double> amplitudeRangeMm;
    std::vector<double> frequenciesHz;  // every test frequency (sampled exactly), increasing
    std::vector<double> extraAmplitudeSweepHz;  // at most kMaxTestSweeps, increasing
};
constexpr double kTestMargin = 1.25;         // a ratio on the log axes
constexpr double kSameFrequencyRatio = 1.1;  // within 10 %: the same frequency
constexpr std::size_t kMaxTestSweeps = 2;

bool usable(double v) {
    return v > 0.0 && std::isfinite(v) && v > 1e-6 && v < 1e6;
}

bool nearAny(double f, const std::vector<double>& others) {
    return std::any_of(others.begin(), others.end(), [f](double o) {
        return o > 0.0 && std::abs(std::log(f / o)) < std::log(kSameFrequencyRatio);
    });
}

ModelCurves modelCurves(const Model& model, const DirectionDesign& design,
                        const PlotOptions& options, const TestSpans& spans) {
    ModelCurves out;
    out.routine = design.routine;
    const double f = plotLoopFrequencyHz(options, design);
    std::vector<double> frequencies = sweepFrequenciesHz(design);
    if (spans.frequencyRangeHz != sweepRangeHz(design) || !spans.frequenciesHz.empty()) {
        // the axis widened to the tests: sampled over it, the tests' own frequencies exactly
        const auto [lo, hi] = spans.frequencyRangeHz;
        for (double v : logSpace(lo, hi, kSweepPoints)) frequencies.push_back(v);
        for (double v : spans.frequenciesHz) frequencies.push_back(v);
        std::sort(frequencies.begin(), frequencies.end());
        frequencies.erase(
            std::unique(frequencies.begin(), frequencies.end(),
                        [](double a, double b) { return std::abs(a - b) <= 1e-9 * b; }),
            frequencies.end());
    }
    for (double a : options.amplitudesMm) {
        if (!(a > 0.0) || !std::isfinite(a)) continue;
        out.loops.push_back(simulateSteadyLoop(model, a, f, kLoopPointsPerCycle));
        out.sweeps.push_back(frequencySweep(model, a, frequencies));
    }
    const auto [aLo, aHi] = spans.amplitudeRangeMm;
    const std::vector<double> amplitudes = logSpace(aLo, aHi, kAmplitudePoints);
    const auto [fQs, fDyn] = amplitudeSweepFrequenciesHz(design);
    // the tests' frequencies first: f_qs and f_cal stay the last two
    for (double ft : spans.extraAmplitudeSweepHz)
        out.amplitudeSweeps.push_back(amplitudeSweep(model, ft, amplitudes));
    out.amplitudeSweeps.push_back(amplitudeSweep(model, fQs, amplitudes));
    out.amplitudeSweeps.push_back(amplitudeSweep(model, fDyn, amplitudes));
    return out;
}

// A model that calibrated can still overflow for extreme inputs (1e300): no curve with a
// NaN or an infinity reaches a plot or an export; the evaluation reports it instead.
bool curvesFinite(const ModelCurves& m) {
    for (const LoopResult& l : m.loops)
        if (!allFinite(l.forceN) || !allFinite(l.displacementMm)) return false;
    for (const auto& sweep : m.sweeps)
        for (const SweepPoint& p : sweep)
            if (!std::isfinite(p.kDynNPerMm) || !std::isfinite(p.lossAngleDeg)) return false;
    for (const AmplitudeSweep& a : m.amplitudeSweeps)
        if (!allFinite(a.kDynNPerMm) || !allFinite(a.lossAngleDeg)) return false;
    return true;
}

// [lo, hi] widened to include f when it is a usable frequency.
void widen(std::pair<double, double>& range, double f) {
    if (!(f > 0.0) || !std::isfinite(f) || f < 1e-6 || f > 1e6) return;  // nonsense: ignored
    range.first = std::min(range.first, f);
    range.second = std::max(range.second, f);
}

TestSpans testSpans(const DirectionDesign& design, const PlotOptions& options) {
    TestSpans t;
    t.frequencyRangeHz = sweepRangeHz(design);
    t.amplitudeRangeMm = amplitudeRangeMm(design);
    std::vector<double> amplitudes;
    for (const std::shared_ptr<const MeasuredData>& data : options.measured) {
        if (!data || !measuredMotionMismatch(*data, options.direction).empty()) continue;
        for (const MeasuredLoop& l : data->loops) {
            if (usable(l.frequencyHz)) t.frequenciesHz.push_back(l.frequencyHz);
            if (usable(l.amplitudeMm)) amplitudes.push_back(l.amplitudeMm);
        }
        for (const StiffnessPoint& p : data->table) {
            if (usable(p.frequencyHz)) t.frequenciesHz.push_back(p.frequencyHz);
            if (usable(p.amplitudeMm)) amplitudes.push_back(p.amplitudeMm);
        }
    }
    std::sort(t.frequenciesHz.begin(), t.frequenciesHz.end());
    for (double f : t.frequenciesHz) {
        widen(t.frequencyRangeHz, f / kTestMargin);
        widen(t.frequencyRangeHz, f * kTestMargin);
    }
    for (double a : amplitudes) {
        t.amplitudeRangeMm.first = std::min(t.amplitudeRangeMm.first, a / kTestMargin);
        t.amplitudeRangeMm.second = std::max(t.amplitudeRangeMm.second, a * kTestMargin);
    }
    const auto [fQs, fDyn] = amplitudeSweepFrequenciesHz(design);
    std::vector<double> taken{fQs, fDyn};
    for (double f : t.frequenciesHz) {
        if (t.extraAmplitudeSweepHz.size() >= kMaxTestSweeps) break;
        if (nearAny(f, taken)) continue;
        t.extraAmplitudeSweepHz.push_back(f);
        taken.push_back(f);
    }
    return t;
}

// The model at the measured tests and the deviation table (e calibrated and finite).
void evaluateMeasured(Evaluation& e, const Model& model) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<MeasuredData> all;
    std::string mismatch;  // the first file whose tests move otherwise than the direction
    for (const std::shared_ptr<const MeasuredData>& data : e.options.measured) {
        if (!data) continue;
        MeasuredModel m;
        m.data = data;
        if (const std::string why = measuredMotionMismatch(*data, e.options.direction);
            !why.empty()) {
            // no model at its tests (its numbers are not this direction's), no table
            m.loops.assign(data->loops.size(), ModelLoopResponse{});
            e.measured.push_back(std::move(m));
            if (mismatch.empty()) mismatch = data->source + ": " + why;
            continue;
        }
        for (const MeasuredLoop& l : data->loops)
            m.loops.push_back(l.periodDisplacementMm.empty() ? ModelLoopResponse{}
                                                             : modelResponse(model, l));
        e.measured.push_back(std::move(m));
        all.push_back(*data);
    }
    e.measuredComputeMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!mismatch.empty()) {
        e.deviationError = mismatch;
        return;
    }
    try {
        e.deviation =
            compareWithMeasured(e.calibration.parameters, e.design.calibration.amplitudeMm, all);
    } catch (const std::exception& x) {
        e.deviationError = x.what();
    }
}

std::vector<Issue> otherDirectionIssues(const std::vector<OtherDirection>& others) {
    std::vector<Issue> out;
    for (const OtherDirection& o : others) {
        // all its findings: validate()'s and the routine's
        for (Issue& i : directionIssues(o.direction, o.design ? &*o.design : nullptr)) {
            if (o.design)
                i.message =
                    std::string("direction ") + directionName(o.direction) + ": " + i.message;
            else
                i.inputs.clear();  // nothing to edit here: the panel names no input
            out.push_back(std::move(i));
        }
    }
    return out;
}

}  // namespace

std::vector<double> staticBackboneForceN(const ModelParameters& p,
                                         const std::vector<double>& displacementMm) {
    const ElasticCurve elastic(p.elastic);
    std::vector<double> f;
    f.reserve(displacementMm.size());
    for (double x : displacementMm)
        f.push_back(elastic.forceN(x) + bergForceN(p.friction, 0.0, 0.0, x));
    return f;
}

StaticCurveData staticCurve(const DirectionDesign& d, const ModelParameters* calibrated,
                            int samples) {
    StaticCurveData out;
    const double range = staticCurveRangeMm(d);
    out.displacementMm = linSpace(-range, range, samples);
    if (d.type != BushingType::Rubber) {
        out.rubber = false;
        out.capStartMm = std::numeric_limits<double>::infinity();
        const double k = springStiffnessNPerMm(d);
        for (double x : out.displacementMm)
            out.elasticForceN.push_back(std::isfinite(k) ? k * x : 0.0);
    } else {
        const ElasticCurve curve(d.elastic);
        out.capStartMm = curve.capStartMm();
        out.elasticForceN.reserve(out.displacementMm.size());
        for (double x : out.displacementMm) out.elasticForceN.push_back(curve.forceN(x));
        if (calibrated) out.backboneForceN = staticBackboneForceN(*calibrated, out.displacementMm);
    }
    if (!allFinite(out.elasticForceN) || !allFinite(out.displacementMm)) {
        out.displacementMm.clear();  // nothing rather than a NaN on the plot
        out.elasticForceN.clear();
        out.backboneForceN.clear();
    }
    return out;
}

double plotLoopFrequencyHz(const PlotOptions& o, const CalibrationInputs& c) {
    return o.loopFrequencyHz > 0.0 && std::isfinite(o.loopFrequencyHz) ? o.loopFrequencyHz
                                                                       : c.frequencyHz;
}

AxisTitles axisTitles(bool rotational) {
    return axisTitles(directionUnitsFor(rotational, UnitText::Unicode));
}

AxisTitles axisTitles(Direction d) {
    DirectionUnits u = directionUnits(d, UnitText::Unicode);
    if (!u.rotational) u.displacementSymbol = directionName(d);  // x, y or z
    return axisTitles(u);
}

AxisTitles axisTitles(const DirectionUnits& u) {
    const bool rotational = u.rotational;
    const std::string x = u.displacementSymbol + " [" + u.displacement + "]";
    return {.displacement = u.displacementName + " " + x,
            // translational: the static curve's abscissa is a deflection
            .deflection = (rotational ? u.displacementName : std::string("Deflection")) + " " + x,
            .force = u.forceName + " " + u.forceSymbol + " [" + u.force + "]",
            .stiffness = "|K*| [" + u.stiffness + "]",
            .amplitude = "Amplitude " + u.displacementSymbol + "\u2080 [" + u.displacement + "]",
            .displacementUnit = u.displacement,
            .amplitudeSymbol = u.displacementSymbol + "\u2080"};
}

double characteristicFrequencyHz(const DirectionDesign& d) {
    switch (d.type) {
        case BushingType::Rubber:
            return d.calibration.frequencyHz;
        case BushingType::Linear:
            return d.linear.frequencyHz;
        case BushingType::Hydro:
            return d.hydro.peakFrequencyHz;
    }
    return d.calibration.frequencyHz;
}

double plotLoopFrequencyHz(const PlotOptions& o, const DirectionDesign& d) {
    return o.loopFrequencyHz > 0.0 && std::isfinite(o.loopFrequencyHz)
               ? o.loopFrequencyHz
               : characteristicFrequencyHz(d);
}

double referenceAmplitudeMm(const DirectionDesign& d) {
    return d.type == BushingType::Rubber ? d.calibration.amplitudeMm : 0.5;
}

std::vector<LoopPoint> loopPoints(const CalibrationInputs& c) {
    const double x0 = c.amplitudeMm;
    return {{x0, c.qsFrequencyHz},
            {0.5 * x0, c.frequencyHz},
            {x0, c.frequencyHz},
            {2.0 * x0, c.frequencyHz}};
}

std::vector<LoopPoint> loopPoints(const DirectionDesign& d) {
    if (d.type == BushingType::Rubber) return loopPoints(d.calibration);
    const double x0 = referenceAmplitudeMm(d);
    const double f = characteristicFrequencyHz(d);
    return {{x0, kLowFrequencyHz}, {0.5 * x0, f}, {x0, f}, {2.0 * x0, f}};
}

std::vector<CalibrationTarget> calibrationTargets(const DirectionDesign& d) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (d.type == BushingType::Linear) {
        const LinearInputs& l = d.linear;
        const double f = l.frequencyHz;
        const std::complex<double> k(l.kNPerMm, hzToRadPerS(f) * l.dampingNsPerMm());
        const CalibrationTarget t{f, std::abs(k), lossAngleDeg(k)};
        if (!std::isfinite(t.frequencyHz) || !std::isfinite(t.kDynNPerMm) ||
            !std::isfinite(t.lossAngleDeg))
            return {};
        return {t};
    }
    if (d.type == BushingType::Hydro) {
        if (!std::isfinite(d.hydro.peakFrequencyHz) || !std::isfinite(d.hydro.peakLossAngleDeg))
            return {};
        return {{d.hydro.peakFrequencyHz, nan, d.hydro.peakLossAngleDeg}};
    }
    // a target where the routine takes the number as an input
    const auto target = [&](const char* key) {
        return inputUsed(d, key) ? findInput(key)->get(d) : nan;
    };
    const CalibrationInputs& c = d.calibration;
    std::vector<CalibrationTarget> out;
    // Not a point to mark (the amplitude plot puts the targets at x0): an input is not a
    // finite number, which the validity panel reports.
    if (!std::isfinite(c.amplitudeMm) || !std::isfinite(c.qsFrequencyHz) ||
        !std::isfinite(c.frequencyHz))
        return out;
    const CalibrationTarget qs{c.qsFrequencyHz, target("calibration.k_qs"),
                               target("calibration.phase_qs_deg")};
    if (std::isfinite(qs.kDynNPerMm) || std::isfinite(qs.lossAngleDeg)) out.push_back(qs);
    out.push_back({c.frequencyHz, c.kDynNPerMm, c.phaseDynDeg});
    return out;
}

// The one range rule of the static curve. The CLI's CSV (1.25 * max(3, x2)) and the .bus
// export (1.25 * max(3, x2, x0)) used to stop short of the Kmax cap of typical designs (the
// default design's starts at 4.45 mm, their curves ended at 3.75 mm): a table that ends
// before the cap says nothing about the end stop, and continuing it beyond its end with its
// end slope (what a spline of the table does) under-predicts the force; past the cap the
// curve is the straight Kmax line and such a continuation is the model.
double staticCurveRangeMm(const DirectionDesign& d) {
    if (d.type != BushingType::Rubber)
        return niceCeil(std::max(2.0 * referenceAmplitudeMm(d), 1.0));
    const ElasticParameters& e = d.elastic;
    if (e.kind == ElasticKind::Table && !e.table.empty()) {
        // the table's own span (a little beyond, to show the end slopes), the loop about zero
        const double span =
            std::max(std::abs(e.table.front().deflectionMm), std::abs(e.table.back().deflectionMm));
        return niceCeil(std::max({1.1 * span, 2.0 * d.calibration.amplitudeMm, 1.0}));
    }
    const ElasticCurve curve(e);
    const bool asym = e.kind == ElasticKind::PolynomialAsymmetric;
    double range = std::max(
        {1.5 * e.x2Mm, asym ? 1.5 * e.x2NegMm : 0.0, 2.0 * d.calibration.amplitudeMm, 1.0});
    for (double cap : {curve.capStartMm(), curve.capStartNegMm()})
        if (std::isfinite(cap) && cap < 4.0 * range) range = std::max(range, 1.25 * cap);
    return niceCeil(range);
}

std::pair<double, double> sweepRangeHz(const CalibrationInputs& c) {
    std::pair<double, double> range{0.1, 100.0};
    widen(range, c.qsFrequencyHz);
    widen(range, c.frequencyHz);
    return range;
}

std::pair<double, double> sweepRangeHz(const DirectionDesign& d) {
    if (d.type == BushingType::Rubber) return sweepRangeHz(d.calibration);
    std::pair<double, double> range{0.1, 100.0};
    widen(range, characteristicFrequencyHz(d));
    return range;
}

std::vector<double> sweepFrequenciesHz(const DirectionDesign& d) {
    // (a pair, not a structured binding: C++20 lets lambdas capture those, clang 14 not yet)
    const std::pair<double, double> range = sweepRangeHz(d);
    const double fLo = range.first, fHi = range.second;
    std::vector<double> f = logSpace(fLo, fHi, kSweepPoints);
    const auto add = [&](double v) {
        if (std::isfinite(v) && v >= fLo && v <= fHi) f.push_back(v);
    };
    switch (d.type) {
        case BushingType::Rubber:
            add(d.calibration.qsFrequencyHz);
            add(d.calibration.frequencyHz);
            break;
        case BushingType::Linear:
            add(d.linear.frequencyHz);
            break;
        case BushingType::Hydro:
            add(d.hydro.peakFrequencyHz);
            break;
    }
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end(),
                        [](double a, double b) { return std::abs(a - b) <= 1e-12 * b; }),
            f.end());
    return f;
}

std::pair<double, double> amplitudeRangeMm(const CalibrationInputs& c) {
    const double x0 = std::isfinite(c.amplitudeMm) && c.amplitudeMm > 0.0 && c.amplitudeMm < 1e6
                          ? c.amplitudeMm
                          : 0.5;
    return {std::min(0.02, x0 / 5.0), std::max(3.0, 4.0 * x0)};
}

std::pair<double, double> amplitudeRangeMm(const DirectionDesign& d) {
    if (d.type == BushingType::Rubber) return amplitudeRangeMm(d.calibration);
    return {0.02, 3.0};
}

Evaluation evaluate(const DirectionDesign& design, const PlotOptions& options) {
    Evaluation e;
    e.design = design;
    e.options = options;
    e.direction = options.direction;
    e.modelled = options.directionModelled;
    e.units = directionUnits(options.direction);
    e.titles = axisTitles(options.direction);
    const TestSpans spans = testSpans(design, options);
    e.frequencyRangeHz = spans.frequencyRangeHz;
    e.amplitudeRangeMm = spans.amplitudeRangeMm;
    e.referenceAmplitudeMm = referenceAmplitudeMm(design);
    if (options.otherDirections)
        e.otherDirectionIssues = otherDirectionIssues(*options.otherDirections);
    if (!options.directionModelled) {
        e.calibration.issues.push_back(
            {Severity::Error,
             {},
             std::string("direction ") + directionName(options.direction) +
                 " is not modelled: it is exported as zero stiffness. Use \"Model this "
                 "direction\" to give it inputs."});
        if (!options.measured.empty())
            e.deviationError =
                std::string("direction ") + directionName(options.direction) + " is not modelled";
        return e;
    }
    e.targets = calibrationTargets(design);
    e.calibration = calibrate(design);
    e.staticCurve = staticCurve(design, e.ok() ? &e.calibration.parameters : nullptr);
    if (e.ok()) {
        const Model model(e.calibration.parameters);
        for (const LoopPoint& lp : loopPoints(design))
            e.loops.push_back(
                simulateSteadyLoop(model, lp.amplitudeMm, lp.frequencyHz, kLoopPointsPerCycle));
        e.sweep = frequencySweep(model, referenceAmplitudeMm(design), sweepFrequenciesHz(design));
        e.curves = modelCurves(model, design, options, spans);
        e.amplitudeSweeps = e.curves.amplitudeSweeps;
        StaticCurveData& sc = e.staticCurve;
        bool finite = curvesFinite(e.curves) && allFinite(sc.backboneForceN);
        for (const LoopResult& l : e.loops) finite = finite && allFinite(l.forceN);
        if (!finite) {
            e.calibration.issues.push_back(
                {Severity::Error,
                 {},
                 "the model's forces overflow (not finite) for these inputs: bring the "
                 "inputs back to a physical size."});
            e.loops.clear();
            e.sweep.clear();
            e.curves = {};
            e.amplitudeSweeps.clear();
            sc.backboneForceN.clear();
        } else if (!options.measured.empty()) {
            evaluateMeasured(e, model);
        }
    }
    if (!e.ok() && !options.measured.empty()) e.deviationError = kNotComparableMessage;
    if (options.compareRoutine && *options.compareRoutine != design.routine &&
        design.type == BushingType::Rubber) {
        DirectionDesign other = design;
        other.routine = *options.compareRoutine;
        CalibrationResult r = calibrate(other);
        if (r.ok()) {
            ModelCurves m = modelCurves(Model(r.parameters), other, options, spans);
            if (curvesFinite(m)) e.compare = std::move(m);
        } else {
            e.compareIssues = std::move(r.issues);
        }
    }
    return e;
}

}  // namespace bushing::core
