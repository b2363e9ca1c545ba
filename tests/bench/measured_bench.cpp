// Measured-data import and fitting (figures reported, never asserted).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "bushing/core/design.hpp"
#include "bushing/core/fit.hpp"
#include "bushing/core/synthetic.hpp"

using namespace bushing::core;

// 10^6 rows of a 5 Hz sine test sampled at 1 kHz (200 s).
static void BM_ImportMillionRows(benchmark::State& state) {
    std::string csv = "time_s,displacement_mm,force_n\n";
    csv.reserve(40u << 20);
    char buf[96];
    for (int k = 0; k < 1000000; ++k) {
        const double t = k * 1e-3, x = 0.5 * std::sin(2 * 3.141592653589793 * 5.0 * t);
        std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.4f\n", t, x,
                      1100.0 * x + 30.0 * std::cos(31.41592653589793 * t));
        csv += buf;
    }
    for (auto _ : state) benchmark::DoNotOptimize(importMeasured(csv, "million.csv"));
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * csv.size()));
}
BENCHMARK(BM_ImportMillionRows)->Unit(benchmark::kMillisecond)->Iterations(3);

// The fit of the recovery test: 4 free inputs, 6 noisy loops (3 amplitudes x 2 frequencies).
static void BM_FitFourInputsSixLoops(benchmark::State& state) {
    DirectionDesign truth = defaultDesign().directions.at("x");
    truth.calibration.kQsNPerMm = 950.0;
    truth.calibration.kDynNPerMm = 1180.0;
    SyntheticLoopSpec s;
    const MeasuredData data = importMeasured(synthesizeLoopCsv(truth, s), "synthetic.csv");
    FitProblem p;
    p.start = defaultDesign().directions.at("x");
    p.free = {{"calibration.k_qs", 0, 0},
              {"calibration.phase_qs_deg", 0, 0},
              {"calibration.k_dyn", 0, 0},
              {"calibration.phase_dyn_deg", 0, 0}};
    for (auto _ : state) benchmark::DoNotOptimize(fitDesign(p, {data}));
}
BENCHMARK(BM_FitFourInputsSixLoops)->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
