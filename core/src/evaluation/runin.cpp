#include "bushing/core/evaluation/runin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/validity.hpp"
#include "bushing/core/support/units.hpp"
#include "support/issue_text.hpp"

namespace bushing::core {

namespace {

// Samples of a cycle as simulateSteadyLoop takes them: a multiple of 4, at least 16.
int roundedPointsPerCycle(int pointsPerCycle) {
    return std::max(16, (pointsPerCycle + 3) / 4 * 4);
}

// x0 sin(2 pi k / n) with the turning points and the zeros exact, as the steady loop has them
// (so that the cycles from rest and the steady loop are sampled alike).
double sineSampleMm(double x0, int k, int n) {
    const int phase = k % n;
    if (phase == 0 || 2 * phase == n) return 0.0;
    if (4 * phase == n) return x0;
    if (4 * phase == 3 * n) return -x0;
    return x0 * std::sin(2.0 * kPi * phase / n);
}

// What the solver library runs: a spring-pot as its Maxwell realisation (exact at any
// step, O(1) per step; the Grunwald-Letnikov sum from rest would be O(n^2) over the run).
Model asTheSolverRunsIt(const Model& model, std::string& note) {
    if (!(model.parameters().springPot.bNsAlphaPerMm > 0.0)) return model;
    note = springPotMethodNote(SpringPotMethod::MaxwellNetwork) +
           ", in the cycles from rest and in the steady loop they are compared with";
    return withSpringPotRealised(model);
}

}  // namespace

std::pair<std::size_t, std::size_t> RunIn::cycleSamples(int number) const {
    const auto n = static_cast<std::size_t>(pointsPerCycle);
    const auto c = static_cast<std::size_t>(std::max(number, 1));
    return {(c - 1) * n, c * n};
}

std::optional<double> RunIn::timeToSteadyS() const {
    if (!cyclesToSteady || !(frequencyHz > 0.0)) return std::nullopt;
    return *cyclesToSteady / frequencyHz;
}

const char* runInStartName(RunInStart s) {
    return s == RunInStart::Centre ? "centre" : "turning-point";
}

std::optional<RunInStart> runInStartFromName(std::string_view name) {
    for (RunInStart s : {RunInStart::Centre, RunInStart::TurningPoint})
        if (name == runInStartName(s)) return s;
    return std::nullopt;
}

std::optional<double> RunIn::loopTimeToSteadyS() const {
    if (!loopCyclesToSteady || !(frequencyHz > 0.0)) return std::nullopt;
    return *loopCyclesToSteady / frequencyHz;
}

RunIn runInFromRest(const Model& given, double amplitudeMm, double frequencyHz, int cycles,
                    int pointsPerCycle, RunInStart start) {
    if (!(amplitudeMm > 0.0) || !std::isfinite(amplitudeMm))
        throw std::invalid_argument("the run-in's amplitude must be positive");
    if (!(frequencyHz > 0.0) || !std::isfinite(frequencyHz))
        throw std::invalid_argument("the run-in's frequency must be positive");
    if (cycles < 1 || cycles > kMaxRunInCycles)
        throw std::invalid_argument("the run-in needs 1 to " + std::to_string(kMaxRunInCycles) +
                                    " cycles, got " + std::to_string(cycles));
    if (pointsPerCycle < 16) throw std::invalid_argument("the run-in needs 16 points per cycle");

    RunIn r;
    const Model model = asTheSolverRunsIt(given, r.note);
    const int n = roundedPointsPerCycle(pointsPerCycle);
    r.amplitudeMm = amplitudeMm;
    r.frequencyHz = frequencyHz;
    r.pointsPerCycle = n;
    r.start = start;
    // -x0 cos(th) = x0 sin(th - pi/2): a quarter cycle behind, 3n/4 samples ahead
    const int shift = start == RunInStart::Centre ? 0 : 3 * n / 4;
    const double h = 1.0 / (frequencyHz * n);
    // One sample past the last cycle, so that the parallel damper's 3-point derivative at the
    // record's end is a central one (as everywhere else in it); dropped after the run.
    const std::size_t samples = static_cast<std::size_t>(cycles) * n + 1;
    r.timeS.resize(samples + 1);
    r.displacementMm.resize(samples + 1);
    for (std::size_t k = 0; k <= samples; ++k) {
        r.timeS[k] = static_cast<double>(k) * h;
        r.displacementMm[k] = sineSampleMm(amplitudeMm, static_cast<int>(k % n) + shift, n);
    }
    r.forceN = simulateHistory(model, r.timeS, r.displacementMm);
    r.timeS.pop_back();
    r.displacementMm.pop_back();
    r.forceN.pop_back();

    r.steady = simulateSteadyLoop(model, amplitudeMm, frequencyHz, n);
    const double kSteady = r.steady.harmonic.kDynNPerMm;
    for (int c = 1; c <= cycles; ++c) {
        const auto [first, last] = r.cycleSamples(c);
        const auto from = static_cast<std::ptrdiff_t>(first),
                   to = static_cast<std::ptrdiff_t>(last) + 1;
        RunInCycle cycle;
        cycle.number = c;
        cycle.harmonic =
            analyseCycle({r.timeS.begin() + from, r.timeS.begin() + to},
                         {r.displacementMm.begin() + from, r.displacementMm.begin() + to},
                         {r.forceN.begin() + from, r.forceN.begin() + to}, frequencyHz);
        double area = 0.0;  // trapezoid mean over the cycle
        for (std::size_t k = first; k < last; ++k)
            area += 0.5 * (r.forceN[k] + r.forceN[k + 1]) * (r.timeS[k + 1] - r.timeS[k]);
        cycle.meanForceN = area * frequencyHz;
        for (std::size_t k = first; k <= last; ++k) {
            const std::size_t phase = (k - first + static_cast<std::size_t>(shift)) % n;
            cycle.forceDifferenceN =
                std::max(cycle.forceDifferenceN, std::abs(r.forceN[k] - r.steady.forceN[phase]));
        }
        cycle.kDynDeviation = cycle.harmonic.kDynNPerMm / kSteady - 1.0;
        cycle.lossAngleDifferenceDeg = cycle.harmonic.lossAngleDeg - r.steady.harmonic.lossAngleDeg;
        r.cycles.push_back(cycle);
    }
    // the first cycle of the last unbroken run of steady cycles
    auto firstOfLastRun = [&](auto steady) {
        std::optional<int> first;
        for (int c = cycles; c >= 1 && steady(r.cycles[static_cast<std::size_t>(c - 1)]); --c)
            first = c;
        return first;
    };
    r.cyclesToSteady = firstOfLastRun(
        [&](const RunInCycle& c) { return std::abs(c.kDynDeviation) <= r.tolerance; });
    r.loopCyclesToSteady = firstOfLastRun([&](const RunInCycle& c) {
        return c.forceDifferenceN <= r.tolerance * r.steady.peakForceN;
    });
    const ModelParameters& p = model.parameters();
    const int friction =
        frictionCyclesToSteady(p.friction, p.elastic, amplitudeMm, kFrictionRunInTolerance, cycles);
    r.frictionOnlyCycles = friction > cycles ? std::nullopt : std::optional<int>(friction);
    return r;
}

RunIn runInFromRest(const DirectionDesign& design, const RunInRequest& request) {
    RunIn r;
    const double x0 =
        request.amplitudeMm > 0.0 ? request.amplitudeMm : referenceAmplitudeMm(design);
    const double f =
        request.frequencyHz > 0.0 ? request.frequencyHz : characteristicFrequencyHz(design);
    if (!std::isfinite(x0) || !std::isfinite(f))
        r.issues.push_back(
            detail::error({}, "the run-in's amplitude and frequency must be finite"));
    if (request.cycles < 1 || request.cycles > kMaxRunInCycles)
        r.issues.push_back(detail::error(
            {}, "the run-in simulates 1 to " + std::to_string(kMaxRunInCycles) + " cycles, not " +
                    std::to_string(request.cycles) + ": ask for fewer cycles"));
    if (request.pointsPerCycle < 16)
        r.issues.push_back(detail::error({}, "the run-in needs at least 16 points per cycle, not " +
                                                 std::to_string(request.pointsPerCycle)));
    const CalibrationResult c = calibrate(design);
    for (const Issue& i : c.issues)
        if (i.severity == Severity::Error) r.issues.push_back(i);
    if (!r.ok()) return r;
    std::vector<Issue> issues = std::move(r.issues);
    r = runInFromRest(Model(c.parameters), x0, f, request.cycles, request.pointsPerCycle,
                      request.start);
    r.issues = std::move(issues);
    r.units = directionUnits(request.direction);
    r.titles = axisTitles(request.direction);
    return r;
}

}  // namespace bushing::core
