// Benchmarks of the core (figures are reported, never asserted).
#include <benchmark/benchmark.h>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/model/simulation.hpp"

using namespace bushing::core;

namespace {
DirectionDesign rubber(Routine r) {
    DirectionDesign d = defaultDesign().directions.at(Direction::X);
    d.routine = r;
    return d;
}
}  // namespace

// Calibration of the default rubber direction by every routine (argument: index into
// allRoutines()), then of a linear and a hydro direction.
static void BM_Calibrate(benchmark::State& state) {
    const DirectionDesign d = rubber(allRoutines().at(static_cast<std::size_t>(state.range(0))));
    for (auto _ : state) benchmark::DoNotOptimize(calibrate(d));
    state.SetLabel(std::string(routineName(d.routine)));
}
BENCHMARK(BM_Calibrate)
    ->DenseRange(0, static_cast<int>(allRoutines().size()) - 1)
    ->Unit(benchmark::kMicrosecond);

static void BM_CalibrateType(benchmark::State& state) {
    DirectionDesign d;
    d.type = state.range(0) == 0 ? BushingType::Linear : BushingType::Hydro;
    d.linear.byLossAngle = true;
    for (auto _ : state) benchmark::DoNotOptimize(calibrate(d));
    state.SetLabel(std::string(bushingTypeName(d.type)));
}
BENCHMARK(BM_CalibrateType)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

// What one slider move asks of the core once calibrated: steady loops at 4 amplitudes
// x 1024 points plus a 200-point frequency sweep.
static void BM_SliderMovePlots(benchmark::State& state) {
    const Model m(calibrate(rubber(Routine::Exact)).parameters);
    const auto freqs = logSpace(0.1, 100.0, 200);
    for (auto _ : state) {
        for (double a : {0.2, 0.5, 1.0, 1.5})
            benchmark::DoNotOptimize(simulateSteadyLoop(m, a, 15.0, 1024));
        benchmark::DoNotOptimize(frequencySweep(m, 0.5, freqs));
    }
}
BENCHMARK(BM_SliderMovePlots)->Unit(benchmark::kMicrosecond);

// The same including the calibration (the full recompute of a slider move).
static void BM_SliderMoveWithCalibration(benchmark::State& state) {
    const DirectionDesign d = rubber(Routine::Exact);
    const auto freqs = logSpace(0.1, 100.0, 200);
    for (auto _ : state) {
        const Model m(calibrate(d).parameters);
        for (double a : {0.2, 0.5, 1.0, 1.5})
            benchmark::DoNotOptimize(simulateSteadyLoop(m, a, 15.0, 1024));
        benchmark::DoNotOptimize(frequencySweep(m, 0.5, freqs));
    }
}
BENCHMARK(BM_SliderMoveWithCalibration)->Unit(benchmark::kMicrosecond);

static void BM_SteadyLoop1024(benchmark::State& state) {
    const Model m(calibrate(rubber(Routine::Exact)).parameters);
    for (auto _ : state) benchmark::DoNotOptimize(simulateSteadyLoop(m, 0.5, 15.0, 1024));
}
BENCHMARK(BM_SteadyLoop1024)->Unit(benchmark::kMicrosecond);

static void BM_ModelStep(benchmark::State& state) {
    const Model m(calibrate(rubber(Routine::Exact)).parameters);
    ModelState s = m.initialState();
    double t = 0.0;
    for (auto _ : state) {
        t += 1e-3;
        benchmark::DoNotOptimize(m.step(s, t, 0.5 * std::sin(94.0 * t), 47.0 * std::cos(94.0 * t)));
    }
}
BENCHMARK(BM_ModelStep);

BENCHMARK_MAIN();
