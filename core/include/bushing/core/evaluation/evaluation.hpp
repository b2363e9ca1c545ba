#pragma once
// What is plotted for one direction (rubber, linear or hydro), computed in one pass from
// the design and the plot options: the designer's plots, its Export CSV and the CLI's
// `export --format csv` (curves.hpp) all show this one evaluation. A pure function (safe
// to run off the GUI thread). Rotational directions use the same numbers read as deg and
// N*mm: `units` and `titles` carry the labels the axes get.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/direction.hpp"
#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/simulation.hpp"

namespace bushing::core {

// A steady loop that is plotted: amplitude x0 [mm] at frequency f [Hz].
struct LoopPoint {
    double amplitudeMm = 0.0;
    double frequencyHz = 0.0;
};

// The loops plotted for a calibration point, in this order: the quasi-static loop at
// (x0, f_qs), then f_cal at x0/2, x0 and 2*x0 (amplitude dependence at the dynamic point).
std::vector<LoopPoint> loopPoints(const CalibrationInputs& c);
// The same for any direction type: linear and hydro take x0 = referenceAmplitudeMm(d),
// kLowFrequencyHz for the quasi-static loop and characteristicFrequencyHz(d) for the rest.
std::vector<LoopPoint> loopPoints(const DirectionDesign& d);
inline constexpr std::size_t kQsLoopIndex = 0;   // (x0, f_qs)
inline constexpr std::size_t kCalLoopIndex = 2;  // (x0, f_cal)

// The static force-deflection curve: the elastic element alone (from the inputs, needs
// no calibration) and with the calibrated friction element's virgin curve added (Berg's
// backbone from the state (0, 0)), the curve an Adams .bus file carries.
struct StaticCurveData {
    std::vector<double> displacementMm;  // symmetric about 0, increasing
    std::vector<double> elasticForceN;   // F_e(x)
    std::vector<double> backboneForceN;  // F_e(x) + F_f(x) from (0, 0); empty unless calibrated
    double capStartMm = 0.0;             // |x| where the Kmax cap starts (inf: never)
    double capStartNegMm = 0.0;          // the same on the negative side (= capStartMm unless
                                         // the curve is polynomial-asymmetric)
    // A table curve's points as the curve passes through them (the side scales applied):
    // the static plot marks them. Empty for the polynomial kinds.
    std::vector<ElasticPoint> tablePoints;
    bool rubber = true;  // false (linear, hydro): a straight spring, no x1/x2/cap marks
};

// Equivalent-linear |K*| and loss angle against amplitude at one frequency (thesis §6.3).
struct AmplitudeSweep {
    double frequencyHz = 0.0;
    std::vector<double> amplitudeMm;  // log-spaced over amplitudeRangeMm
    std::vector<double> kDynNPerMm;
    std::vector<double> lossAngleDeg;
};

// Another direction of the design whose findings come with the evaluation of the one
// shown: `design` is validated; without one the direction is not modelled (a warning).
struct OtherDirection {
    Direction direction = Direction::X;
    std::optional<DirectionDesign> design;
};

// What is chosen to be plotted besides the design (not saved in the design file).
struct PlotOptions {
    // Amplitudes [mm] of the plotted loops and of the frequency sweeps, each > 0.
    std::vector<double> amplitudesMm{0.2, 0.5, 1.0, 1.5};
    double loopFrequencyHz = 0.0;  // frequency of the plotted loops [Hz]; <= 0: f_cal
    // A second routine drawn dashed on the same plots (same inputs, other calibration).
    std::optional<Routine> compareRoutine;
    // The direction shown: it gives the axis units; one that is not modelled evaluates to
    // a message instead of curves.
    Direction direction = Direction::X;
    bool directionModelled = true;
    // Measured data of the direction: the model is run at each loop test (its periodic
    // response) and the deviation table is made; the data is shared, not copied.
    std::vector<std::shared_ptr<const MeasuredData>> measured;
    // The design's other directions to validate with this evaluation; null: not asked.
    std::optional<std::vector<OtherDirection>> otherDirections;
};
// The loop frequency in use: options.loopFrequencyHz, or f_cal when it is not positive.
double plotLoopFrequencyHz(const PlotOptions& o, const CalibrationInputs& c);
// The same for any direction type: f_cal (rubber), the loss-angle frequency (linear), the
// loss-angle peak (hydro) unless the options give one.
double plotLoopFrequencyHz(const PlotOptions& o, const DirectionDesign& d);
// The frequency that characterises a direction (the default loop frequency above).
double characteristicFrequencyHz(const DirectionDesign& d);

// Axis titles with units (UTF-8) for the plots of a direction: translational
// "Displacement x [mm]", "Force F [N]", "|K*| [N/mm]"; rotational "Rotation \u03b8 [deg]",
// "Torque T [N\u00b7mm]", "|K*| [N\u00b7mm/deg]". `displacementUnit` labels amplitudes in
// legends and curve names ("15 Hz, 0.5 deg").
struct AxisTitles {
    std::string displacement = "Displacement x [mm]";
    std::string deflection = "Deflection x [mm]";  // static curve
    std::string force = "Force F [N]";
    std::string stiffness = "|K*| [N/mm]";
    std::string amplitude = "Amplitude x\u2080 [mm]";
    std::string displacementUnit = "mm";
    std::string amplitudeSymbol = "x\u2080";  // in legends and prompts: x0, y0, theta0
};
// Of a translational or rotational direction, from its unit labels (direction.hpp).
AxisTitles axisTitles(bool rotational);
// Of one direction, with its own symbol: "Displacement y [mm]", "Amplitude y\u2080 [mm]" on
// y; rotational directions read theta ("Rotation \u03b8 [deg]").
AxisTitles axisTitles(Direction d);
// From Unicode unit labels (directionUnitsFor / directionUnits with UnitText::Unicode).
AxisTitles axisTitles(const DirectionUnits& unicodeUnits);

// The model curves of one routine that follow the plot options.
struct ModelCurves {
    Routine routine = Routine::Exact;
    std::vector<LoopResult> loops;                // one per amplitude, at the loop frequency
    std::vector<std::vector<SweepPoint>> sweeps;  // one per amplitude, at sweepFrequenciesHz
    // at the measured tests' own frequencies that are not within 10 % of f_qs or f_cal (at
    // most two, PlotOptions::measured), then f_qs, then f_cal: f_cal is always the last
    std::vector<AmplitudeSweep> amplitudeSweeps;
};

// A calibration point the routine fits, for the sweep plots: the inputs at one frequency.
// NaN where the routine does not take the number as an input.
struct CalibrationTarget {
    double frequencyHz = 0.0;
    double kDynNPerMm = 0.0;    // |K*| target
    double lossAngleDeg = 0.0;  // loss-angle target
};
// Rubber: (f_qs: K_qs, phi_qs) and (f_cal: K_dyn, phi_dyn), each number only if the
// routine uses it. Linear: the loss angle at its frequency and |K*| = k / cos(delta) there
// (with c: the |K*| and angle c gives at the loss-angle frequency). Hydro: the loss-angle
// peak (peak frequency, peak angle; no |K*|).
std::vector<CalibrationTarget> calibrationTargets(const DirectionDesign& d);

// The model at the loop tests of one measured file (PlotOptions::measured).
struct MeasuredModel {
    std::shared_ptr<const MeasuredData> data;  // the file
    // One per data->loops[i]: the model's periodic response at the test's own excitation
    // (ModelLoopResponse::periodForceN at MeasuredLoop::periodDisplacementMm).
    std::vector<ModelLoopResponse> loops;
};

struct Evaluation {
    DirectionDesign design;         // the inputs evaluated
    CalibrationResult calibration;  // parameters valid only if ok()
    std::vector<LoopResult> loops;  // one per loopPoints(design); empty unless ok()
    std::vector<SweepPoint> sweep;  // at the reference amplitude; empty unless ok()
    StaticCurveData staticCurve;
    std::vector<AmplitudeSweep> amplitudeSweeps;  // curves.amplitudeSweeps; empty unless ok()
    PlotOptions options;                          // what the curves below follow
    ModelCurves curves;  // the design's routine at options' amplitudes; empty unless ok()
    // The compare routine's curves; null without one, and when it does not calibrate
    // (compareIssues then holds why).
    std::optional<ModelCurves> compare;
    std::vector<Issue> compareIssues;
    // What is shown: the direction, whether it is modelled, and its unit labels. The plot
    // axes follow `units` (rotational: "Rotation theta [deg]", "Torque T [N*mm]").
    Direction direction = Direction::X;
    bool modelled = true;
    DirectionUnits units;
    AxisTitles titles;  // axisTitles(direction)
    // Axis spans of the frequency and amplitude plots (sweepRangeHz(design),
    // amplitudeRangeMm(design), widened to 1.25 times past every measured test of
    // options.measured, over which the curves are sampled) and the amplitude at which the
    // targets are marked.
    std::pair<double, double> frequencyRangeHz{0.1, 100.0};
    std::pair<double, double> amplitudeRangeMm{0.02, 3.0};
    double referenceAmplitudeMm = 0.5;
    // The calibration inputs marked on the plots (calibrationTargets(design)); none for a
    // direction that is not modelled (it fits nothing).
    std::vector<CalibrationTarget> targets;
    // The model at the measured tests, one per options.measured (empty unless ok()), and
    // the deviation table of the model against all of them (null: no data, or no model:
    // deviationError says why).
    std::vector<MeasuredModel> measured;
    std::optional<DeviationTable> deviation;
    std::string deviationError;
    double measuredComputeMs = 0.0;  // wall time of `measured` (informational only)
    // Findings of options.otherDirections, in their order: validate()'s issues with the
    // message prefixed "direction z: " and the inputs "directions.z.<key>", and a warning
    // per direction that is not modelled. Null when not asked.
    std::optional<std::vector<Issue>> otherDirectionIssues;

    bool ok() const { return calibration.ok(); }
};

inline constexpr int kLoopPointsPerCycle = 1024;
inline constexpr int kSweepPoints = 200;
inline constexpr int kAmplitudePoints = 100;
inline constexpr int kStaticCurveSamples = 401;  // odd: includes 0
// Frequency of the "quasi-static" curves of linear and hydro directions [Hz].
inline constexpr double kLowFrequencyHz = 0.1;

// (No default for the options: the UI's evaluate(design) is found beside this one.)
Evaluation evaluate(const DirectionDesign& design, const PlotOptions& options);

// Berg's backbone: F_e(x) + F_f(x), the friction element's virgin curve from the state
// (x_s, F_fs) = (0, 0) (eqs 4.2, 4.3) added to the elastic element, at each deflection.
// The static curve of calibrated parameters (plots, CSV and the Adams .bus export).
std::vector<double> staticBackboneForceN(const ModelParameters& p,
                                         const std::vector<double>& displacementMm);
// The static curve of a direction over +-staticCurveRangeMm(d) in `samples` points: the
// elastic element from the inputs (a straight spring for linear and hydro), the backbone
// from `calibrated` (rubber only; null: none). Non-finite curves come back empty.
StaticCurveData staticCurve(const DirectionDesign& d, const ModelParameters* calibrated,
                            int samples = kStaticCurveSamples);
// Deflection range [mm] of the static curve (plots, CSV and the .bus export): past 1.5*x2
// and 2*x0 (at least 1 mm), and past the start of the Kmax cap when it is within 4 times
// that, so that the curve ends on its straight Kmax part and extrapolating beyond the end
// continues the model; rounded up to a 1-1.5-2-2.5-3-4-5-6-8 step. Linear and hydro: 1 mm.
double staticCurveRangeMm(const DirectionDesign& d);
// Frequency range [Hz] of the sweeps and of the frequency axes: 0.1-100 Hz (issue 3),
// widened only to include f_qs and f_cal.
std::pair<double, double> sweepRangeHz(const CalibrationInputs& c);
// Per direction type: rubber as above; linear 0.1-100 Hz widened to its loss-angle
// frequency; hydro widened to the loss-angle peak.
std::pair<double, double> sweepRangeHz(const DirectionDesign& d);
// The sweep frequencies: kSweepPoints log-spaced over sweepRangeHz(d), plus the direction's
// own frequencies (f_qs, f_cal; the loss-angle frequency; the peak) as exact samples, so a
// peak or a target is never missed between two samples. Increasing.
std::vector<double> sweepFrequenciesHz(const DirectionDesign& d);
// Amplitude range [mm] of the amplitude sweeps: 0.02-3 mm (the usual range), widened to
// x0/5 .. 4*x0.
std::pair<double, double> amplitudeRangeMm(const CalibrationInputs& c);
std::pair<double, double> amplitudeRangeMm(const DirectionDesign& d);
// The amplitude of a direction's reference loop and targets: x0 (rubber), else 0.5.
double referenceAmplitudeMm(const DirectionDesign& d);

}  // namespace bushing::core
