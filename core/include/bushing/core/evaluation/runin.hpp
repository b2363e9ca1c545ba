#pragma once
// The loop from rest, as a vehicle solver runs it (issue 13): the first cycles of a sine
// simulated from the relaxed, virgin state where it starts (Model::initialState: friction
// virgin with its reference there, every Maxwell branch at zero force, the fluid column at
// rest, the frequency estimate at its initial value), next to the steady loop the designer
// plots. Each cycle gets the steady analysis's own numbers (analyseCycle: first-harmonic K*,
// K_dyn = |K*|, loss angle, energy), its mean force and its largest force difference from
// the steady loop; the run-in is summed up as the number of cycles until K_dyn stays within
// 1 % of the steady K_dyn, and until the loop itself stays within 1 % of the steady peak force.
//
// The friction element alone has its own run-in figure (frictionCyclesToSteady, validity.hpp,
// which calibrate() warns with): from rest at a turning point (the worst start) to within 1 %
// of the steady peak force, in closed form from reversal to reversal. This one runs the whole
// model in the time domain; for elastic + friction from a turning point its loop count is that
// figure (or one more: its cycle ends one up-stroke earlier), and it reports that figure too.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/model/direction.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/issue.hpp"

namespace bushing::core {

// |K_dyn(cycle) / K_dyn(steady) - 1| below which a cycle counts as steady.
inline constexpr double kRunInKDynTolerance = 0.01;
// Cycles simulated: 1 .. kMaxRunInCycles; the designer and the CLI simulate
// kDefaultRunInCycles unless asked for another number.
inline constexpr int kMaxRunInCycles = 500;
inline constexpr int kDefaultRunInCycles = 20;

// Where the motion starts, at rest with virgin friction and a relaxed network:
//  - Centre: x = x0 sin(2 pi f t) from x = 0 (a vibration that sets in about the static
//    position, e.g. about a preload: friction loads its virgin curve from zero);
//  - TurningPoint: x = -x0 cos(2 pi f t) from rest held at x = -x0 (the first sample's
//    displacement, as a solver starts; the worst start for a loop of amplitude x0, whose
//    steady loop is centred half a stroke away: frictionCyclesToSteady's start).
enum class RunInStart { Centre, TurningPoint };

// One cycle of the run-in: samples (number - 1) * pointsPerCycle .. number * pointsPerCycle.
struct RunInCycle {
    int number = 0;                       // 1: the first cycle from rest
    HarmonicResult harmonic;              // K*, K_dyn, loss angle, energy of this cycle's samples
    double kDynDeviation = 0.0;           // K_dyn / K_dyn(steady) - 1 (0.01: 1 % stiffer)
    double lossAngleDifferenceDeg = 0.0;  // loss angle - steady loss angle [deg]
    // Mean force of the cycle [N; N*mm]: where the loop sits. The first harmonic does not
    // see it, so a loop that drifts (from a turning point: friction, and the slow Maxwell
    // branches, which took the step to the motion's centre) can have its steady K_dyn while
    // still offset from the steady loop (whose mean is ~0).
    double meanForceN = 0.0;
    // Largest |F - F_steady| over the cycle at the same phase [N; N*mm]: how far the loop
    // itself is from the steady one (offset, shape and stiffness together).
    double forceDifferenceN = 0.0;
};

struct RunIn {
    double amplitudeMm = 0.0;  // x0 [mm; rotational deg]
    double frequencyHz = 0.0;  // f [Hz]
    int pointsPerCycle = 0;    // samples per cycle (a multiple of 4, as the steady loop's)
    RunInStart start = RunInStart::Centre;
    // The record from rest: cycles.size() * pointsPerCycle + 1 samples from t_0 = 0 (x_0 = 0
    // from the centre, -x0 from a turning point).
    std::vector<double> timeS;
    std::vector<double> displacementMm;
    std::vector<double> forceN;  // [N; rotational N*mm]
    std::vector<RunInCycle> cycles;
    // The steady loop of the same model on the same samples (simulateSteadyLoop: it starts at
    // x = 0 moving up; from a turning point the record's sample k is its sample
    // (k + 3 pointsPerCycle / 4) mod pointsPerCycle).
    LoopResult steady;
    // First cycle n from which every simulated cycle m >= n has |kDynDeviation| <= tolerance;
    // null when the last simulated cycle is not within it (not steady within the cycles run).
    std::optional<int> cyclesToSteady;
    double tolerance = kRunInKDynTolerance;
    // The same for the loop itself: first cycle n from which every cycle has
    // forceDifferenceN <= tolerance * steady.peakForceN (null: not within the cycles run).
    // A loop that drifts (its mean force) with the steady K_dyn is steady only here.
    std::optional<int> loopCyclesToSteady;
    // The friction element's own run-in from a turning point (frictionCyclesToSteady: to
    // within 1 % of its steady peak force, whatever `start` is) within
    // the same number of cycles: 0 without friction, null when not within them.
    std::optional<int> frictionOnlyCycles = 0;
    // How the model was run where that is not the designer's steady loop (a spring-pot runs
    // as its Maxwell realisation, as the solver library runs it); empty otherwise.
    std::string note;
    // Design overload: calibration errors and bad request numbers (then nothing above is
    // filled), and the units the numbers are read in (rotational: deg, N*mm).
    std::vector<Issue> issues;
    DirectionUnits units;
    AxisTitles titles;

    bool ok() const { return !hasErrors(issues); }
    // Sample indices [first, last] of cycle `number` (1-based).
    std::pair<std::size_t, std::size_t> cycleSamples(int number) const;
    // Time [s] until the run-in is steady: cyclesToSteady / f (null with it).
    std::optional<double> timeToSteadyS() const;
    // Time [s] until the loop is steady: loopCyclesToSteady / f (null with it).
    std::optional<double> loopTimeToSteadyS() const;
};

// The first `cycles` cycles from rest at `start` (simulateHistory) and the steady loop
// (simulateSteadyLoop) on the same samples. A spring-pot runs as its Maxwell realisation
// (withSpringPotRealised) in both, as the solver library runs it. Throws std::invalid_argument
// for x0 <= 0, f <= 0, cycles outside 1..kMaxRunInCycles or pointsPerCycle < 16.
RunIn runInFromRest(const Model& model, double amplitudeMm, double frequencyHz, int cycles,
                    int pointsPerCycle = kLoopPointsPerCycle,
                    RunInStart start = RunInStart::Centre);

// What the designer and the CLI ask of a design.
struct RunInRequest {
    Direction direction = Direction::X;  // the units the result is read in
    double amplitudeMm = 0.0;            // <= 0: referenceAmplitudeMm(design)
    double frequencyHz = 0.0;            // <= 0: characteristicFrequencyHz(design)
    int cycles = kDefaultRunInCycles;    // 1 .. kMaxRunInCycles
    int pointsPerCycle = kLoopPointsPerCycle;
    RunInStart start = RunInStart::Centre;
};
// "centre", "turning-point" (the CLI's --start); nullopt for other names.
const char* runInStartName(RunInStart s);
std::optional<RunInStart> runInStartFromName(std::string_view name);
// Calibrates the design and runs it from rest. Never throws for bad numbers: a design that
// does not calibrate, or a request out of range, comes back with error issues.
RunIn runInFromRest(const DirectionDesign& design, const RunInRequest& request);

}  // namespace bushing::core
