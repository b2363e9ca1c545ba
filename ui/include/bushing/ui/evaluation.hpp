#pragma once
// Everything the designer window shows for one direction: the core's evaluation
// (core/evaluation.hpp: curves, static curve, targets, ranges, the model at the measured
// tests, the deviation table, the other directions' findings) plus the request number and
// the time it took. Computed off the GUI thread (EvaluationRunner); widgets only display it.
#include <cstdint>

#include "bushing/core/evaluation/evaluation.hpp"

namespace bushing::ui {

// The core's plotted-data types and rules, under the names the UI has always used.
using core::AmplitudeSweep;
using core::AxisTitles;
using core::CalibrationTarget;
using core::LoopPoint;
using core::ModelCurves;
using core::PlotOptions;
using core::StaticCurveData;

using core::amplitudeRangeMm;
using core::axisTitles;
using core::calibrationTargets;
using core::characteristicFrequencyHz;
using core::loopPoints;
using core::plotLoopFrequencyHz;
using core::referenceAmplitudeMm;
using core::staticCurveRangeMm;
using core::sweepRangeHz;

using core::kAmplitudePoints;
using core::kCalLoopIndex;
using core::kLoopPointsPerCycle;
using core::kLowFrequencyHz;
using core::kQsLoopIndex;
using core::kSweepPoints;

// A value struct that extends the core's with what only the window needs; it is the core
// struct (not a member) so the plots read `e.curves`, `e.staticCurve`, ... directly.
struct Evaluation : core::Evaluation {
    std::uint64_t sequence = 0;  // request number; newer requests are larger
    double computeMs = 0.0;      // wall time of evaluate()
};

// core::evaluate(design, options), numbered and timed.
Evaluation evaluate(const core::DirectionDesign& design, std::uint64_t sequence = 0,
                    const PlotOptions& options = {});

}  // namespace bushing::ui
