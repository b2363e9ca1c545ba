#pragma once
// Everything the designer window shows for one direction (rubber, linear or hydro),
// computed in one pass from the design alone (a pure function: safe to run off the GUI
// thread). Rotational directions use the same numbers read as deg and N*mm: `units`
// carries the labels the plots put on their axes.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bushing/core/calibration.hpp"
#include "bushing/core/direction.hpp"
#include "bushing/core/simulation.hpp"

namespace bushing::ui {

// A steady loop the window plots: amplitude x0 [mm] at frequency f [Hz].
struct LoopPoint {
    double amplitudeMm = 0.0;
    double frequencyHz = 0.0;
};

// The loops plotted for a calibration point, in this order: the quasi-static loop at
// (x0, f_qs), then f_cal at x0/2, x0 and 2*x0 (amplitude dependence at the dynamic point).
std::vector<LoopPoint> loopPoints(const core::CalibrationInputs& c);
inline constexpr std::size_t kQsLoopIndex = 0;   // (x0, f_qs)
inline constexpr std::size_t kCalLoopIndex = 2;  // (x0, f_cal)

// The static force-deflection curve: the elastic element alone (from the inputs, needs
// no calibration) and with the calibrated friction element's virgin curve added (Berg's
// backbone from the state (0, 0)), the curve an Adams .bus file carries.
struct StaticCurveData {
    std::vector<double> displacementMm;  // symmetric about 0, increasing
    std::vector<double> elasticForceN;   // F_e(x)
    std::vector<double> backboneForceN;  // F_e(x) + F_f(x) from (0, 0); empty unless ok()
    double capStartMm = 0.0;             // |x| where the Kmax cap starts (inf: never)
    bool rubber = true;  // false (linear, hydro): a straight spring, no x1/x2/cap marks
};

// Equivalent-linear |K*| and loss angle against amplitude at one frequency (thesis §6.3).
struct AmplitudeSweep {
    double frequencyHz = 0.0;
    std::vector<double> amplitudeMm;  // log-spaced
    std::vector<double> kDynNPerMm;
    std::vector<double> lossAngleDeg;
};

// What the window chooses to plot besides the design (not saved in the design file).
struct PlotOptions {
    // Amplitudes [mm] of the plotted loops and of the frequency sweeps, each > 0.
    std::vector<double> amplitudesMm{0.2, 0.5, 1.0, 1.5};
    double loopFrequencyHz = 0.0;  // frequency of the plotted loops [Hz]; <= 0: f_cal
    // A second routine drawn dashed on the same plots (same inputs, other calibration).
    std::optional<core::Routine> compareRoutine;
    // The direction shown (set by the presenter): its name gives the axis units; one that
    // is not modelled evaluates to a message instead of curves.
    std::string direction = "x";
    bool directionModelled = true;
};
// The loop frequency in use: options.loopFrequencyHz, or f_cal when it is not positive.
double plotLoopFrequencyHz(const PlotOptions& o, const core::CalibrationInputs& c);
// The same for any direction type: f_cal (rubber), the loss-angle frequency (linear), the
// loss-angle peak (hydro) unless the options give one.
double plotLoopFrequencyHz(const PlotOptions& o, const core::DirectionDesign& d);
// The frequency that characterises a direction (the default loop frequency above).
double characteristicFrequencyHz(const core::DirectionDesign& d);

// Axis titles with units (UTF-8) for the plots of a direction: translational
// "Displacement x [mm]", "Force F [N]", "|K*| [N/mm]"; rotational "Rotation \u03b8 [deg]",
// "Torque T [N\u00b7mm]", "|K*| [N\u00b7mm/deg]". `displacementUnit` labels amplitudes in
// legends ("15 Hz, 0.5 deg").
struct AxisTitles {
    std::string displacement = "Displacement x [mm]";
    std::string deflection = "Deflection x [mm]";  // static curve
    std::string force = "Force F [N]";
    std::string stiffness = "|K*| [N/mm]";
    std::string amplitude = "Amplitude x\u2080 [mm]";
    std::string displacementUnit = "mm";
};
AxisTitles axisTitles(const core::DirectionUnits& units);

// The model curves of one routine that follow the plot options.
struct ModelCurves {
    core::Routine routine = core::Routine::Exact;
    std::vector<core::LoopResult> loops;                // one per amplitude, at the loop frequency
    std::vector<std::vector<core::SweepPoint>> sweeps;  // one per amplitude, over sweepRangeHz
    std::vector<AmplitudeSweep> amplitudeSweeps;        // at f_qs, then f_cal
};

struct Evaluation {
    std::uint64_t sequence = 0;           // request number; newer requests are larger
    core::DirectionDesign design;         // the inputs evaluated
    core::CalibrationResult calibration;  // parameters valid only if ok()
    std::vector<core::LoopResult> loops;  // one per loopPoints(); empty unless ok()
    std::vector<core::SweepPoint> sweep;  // at x0 over the realisation band; empty unless ok()
    StaticCurveData staticCurve;
    std::vector<AmplitudeSweep> amplitudeSweeps;  // at f_qs, then f_cal; empty unless ok()
    PlotOptions options;                          // what the curves below follow
    ModelCurves curves;  // the design's routine at options' amplitudes; empty unless ok()
    // The compare routine's curves; null without one, and when it does not calibrate
    // (compareIssues then holds why).
    std::optional<ModelCurves> compare;
    std::vector<core::Issue> compareIssues;
    double computeMs = 0.0;  // wall time of evaluate()
    // What is shown: the direction, whether it is modelled, and its unit labels. The plot
    // axes follow `units` (rotational: "Rotation theta [deg]", "Torque T [N*mm]").
    std::string direction = "x";
    bool modelled = true;
    core::DirectionUnits units;
    AxisTitles titles;  // axisTitles(units)
    // Axis spans of the frequency and amplitude plots (sweepRangeHz(design),
    // amplitudeRangeMm(design)) and the amplitude at which the targets are marked.
    std::pair<double, double> frequencyRangeHz{0.1, 100.0};
    std::pair<double, double> amplitudeRangeMm{0.02, 3.0};
    double referenceAmplitudeMm = 0.5;

    bool ok() const { return calibration.ok(); }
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
std::vector<CalibrationTarget> calibrationTargets(const core::DirectionDesign& d);

inline constexpr int kLoopPointsPerCycle = 1024;
inline constexpr int kSweepPoints = 200;
inline constexpr int kAmplitudePoints = 100;

Evaluation evaluate(const core::DirectionDesign& design, std::uint64_t sequence = 0,
                    const PlotOptions& options = {});

// Deflection range [mm] of the static curve: past the cap start and x2, at least 2*x0,
// rounded up to a 1-1.5-2-2.5-3-4-5-6-8 step.
double staticCurveRangeMm(const core::DirectionDesign& d);
// Frequency range [Hz] of the sweeps and of the frequency axes: 0.1-100 Hz (issue 3),
// widened only to include f_qs and f_cal.
std::pair<double, double> sweepRangeHz(const core::CalibrationInputs& c);
// Per direction type: rubber as above; linear 0.1-100 Hz widened to its loss-angle
// frequency; hydro widened to the loss-angle peak.
std::pair<double, double> sweepRangeHz(const core::DirectionDesign& d);
// Amplitude range [mm] of the amplitude sweeps: 0.02-3 mm (the usual range), widened to
// x0/5 .. 4*x0.
std::pair<double, double> amplitudeRangeMm(const core::CalibrationInputs& c);
std::pair<double, double> amplitudeRangeMm(const core::DirectionDesign& d);
// The amplitude of a direction's reference loop and targets: x0 (rubber), else 0.5.
double referenceAmplitudeMm(const core::DirectionDesign& d);
// Frequency of the "quasi-static" curves of linear and hydro directions [Hz].
inline constexpr double kLowFrequencyHz = 0.1;

}  // namespace bushing::ui
