// Measured-data import and fitting (figures reported, never asserted).
#include <benchmark/benchmark.h>

#include <cstdio>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/fit/start_design.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/measured/synthetic.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"

using namespace bushing::core;

// 10^6 rows of a 5 Hz sine test sampled at 1 kHz (200 s).
static const std::string& millionRowCsv() {
    static const std::string csv = [] {
        std::string s = "time_s,displacement_mm,force_n\n";
        s.reserve(40u << 20);
        char buf[96];
        for (int k = 0; k < 1000000; ++k) {
            const double t = k * 1e-3, x = 0.5 * std::sin(2 * 3.141592653589793 * 5.0 * t);
            std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.4f\n", t, x,
                          1100.0 * x + 30.0 * std::cos(31.41592653589793 * t));
            s += buf;
        }
        return s;
    }();
    return csv;
}

// The whole import: parse and analysis.
static void BM_ImportMillionRows(benchmark::State& state) {
    const std::string& csv = millionRowCsv();
    for (auto _ : state) benchmark::DoNotOptimize(importMeasured(csv, "million.csv"));
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * csv.size()));
}
BENCHMARK(BM_ImportMillionRows)->Unit(benchmark::kMillisecond)->Iterations(5);

// The same from a file (importMeasuredFile: the read included), as the designer and the CLI
// import it.
static void BM_ImportMillionRowsFile(benchmark::State& state) {
    const std::string path =
        (std::filesystem::temp_directory_path() / "bushing_bench_million.csv").string();
    writeFileAtomically(path, millionRowCsv());
    for (auto _ : state) benchmark::DoNotOptimize(importMeasuredFile(path));
    std::filesystem::remove(path);
}
BENCHMARK(BM_ImportMillionRowsFile)->Unit(benchmark::kMillisecond)->Iterations(5);

// Its analysis part alone (analyseMeasuredLoop on the parsed columns): the import's figure
// minus this one is the parse.
static void BM_AnalyseMillionRowLoop(benchmark::State& state) {
    const MeasuredLoop parsed = importMeasured(millionRowCsv(), "million.csv").loops.at(0);
    MeasuredLoop raw;
    raw.name = parsed.name;
    for (auto _ : state) {
        state.PauseTiming();
        raw.timeS = parsed.timeS;
        raw.displacementMm = parsed.displacementMm;
        raw.forceN = parsed.forceN;
        state.ResumeTiming();
        analyseMeasuredLoop(raw, "million.csv");
        benchmark::DoNotOptimize(raw);
    }
}
BENCHMARK(BM_AnalyseMillionRowLoop)->Unit(benchmark::kMillisecond)->Iterations(5);

// The same 10^6-row test in other forms rigs and spreadsheets write (argument): 0 German
// Excel (';', decimal comma, kN), 1 every cell quoted, 2 numbers with 17 significant digits
// and CRLF line ends (beyond the plain decimals' fast path: std::from_chars).
static void BM_ImportMillionRowsForm(benchmark::State& state) {
    const int form = static_cast<int>(state.range(0));
    const std::string csv = [form] {
        std::string s = form == 0   ? "Zeit [s];Weg [mm];Kraft [kN]\n"
                        : form == 1 ? "\"time_s\",\"displacement_mm\",\"force_n\"\n"
                                    : "time_s,displacement_mm,force_n\r\n";
        s.reserve(64u << 20);
        char buf[128];
        for (int k = 0; k < 1000000; ++k) {
            const double t = k * 1e-3, x = 0.5 * std::sin(2 * 3.141592653589793 * 5.0 * t);
            const double f = 1100.0 * x + 30.0 * std::cos(31.41592653589793 * t);
            if (form == 0) {
                std::snprintf(buf, sizeof buf, "%.6f;%.6f;%.6f\n", t, x, f / 1000.0);
                for (char* c = buf; *c; ++c)
                    if (*c == '.') *c = ',';
            } else if (form == 1) {
                std::snprintf(buf, sizeof buf, "\"%.6f\",\"%.6f\",\"%.4f\"\n", t, x, f);
            } else {
                std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g\r\n", t, x, f);
            }
            s += buf;
        }
        return s;
    }();
    for (auto _ : state) benchmark::DoNotOptimize(importMeasured(csv, "form.csv"));
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * csv.size()));
    state.SetLabel(form == 0   ? "German Excel: ';', decimal comma, kN"
                   : form == 1 ? "every cell quoted"
                               : "17 significant digits, CRLF");
}
BENCHMARK(BM_ImportMillionRowsForm)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(5);

// The parse alone on a file of the same size and number format: 10^6 rows of a stiffness
// table (3 numbers a row, no loop analysis).
static void BM_ImportMillionRowTable(benchmark::State& state) {
    static const std::string csv = [] {
        std::string s = "frequency_hz,stiffness_n_per_mm,loss_angle_deg\n";
        s.reserve(40u << 20);
        char buf[96];
        for (int k = 0; k < 1000000; ++k) {
            const double f = 0.1 + k * 1e-4;
            std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.4f\n", f, 1000.0 + 10.0 * std::log(f),
                          8.0 + std::sin(1e-3 * k));
            s += buf;
        }
        return s;
    }();
    for (auto _ : state) benchmark::DoNotOptimize(importMeasured(csv, "table.csv"));
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * csv.size()));
}
BENCHMARK(BM_ImportMillionRowTable)->Unit(benchmark::kMillisecond)->Iterations(5);

// The fit of the recovery test: 4 free inputs, 6 noisy loops (3 amplitudes x 2 frequencies).
static void BM_FitFourInputsSixLoops(benchmark::State& state) {
    DirectionDesign truth = defaultDesign().directions.at(Direction::X);
    truth.calibration.kQsNPerMm = 950.0;
    truth.calibration.kDynNPerMm = 1180.0;
    SyntheticLoopSpec s;
    const MeasuredData data = importMeasured(synthesizeLoopCsv(truth, s), "synthetic.csv");
    FitProblem p;
    p.start = defaultDesign().directions.at(Direction::X);
    p.free = {{"calibration.k_qs", 0, 0},
              {"calibration.phase_qs_deg", 0, 0},
              {"calibration.k_dyn", 0, 0},
              {"calibration.phase_dyn_deg", 0, 0}};
    for (auto _ : state) benchmark::DoNotOptimize(fitDesign(p, {data}));
}
BENCHMARK(BM_FitFourInputsSixLoops)->Unit(benchmark::kMillisecond)->Iterations(2);

// The default fit of `bushing-cli fit FILES...` (no --design): the start design read off the
// data, the inputs it frees with its bounds, the Combined objective. Argument 0: the shipped
// rig loop alone (one quasi-static loop, 200 samples); 1: the 7-test set (that loop and six
// 0.5 mm sine tests, 1-40 Hz).
static void BM_DefaultFitRigData(benchmark::State& state) {
    const std::string dir = std::string(BUSHING_SOURCE_DIR) + "/resources/examples/rig/";
    std::vector<MeasuredData> data{importMeasuredFile(dir + "subframe_qs_single_loop.csv")};
    if (state.range(0) == 1)
        for (const char* hz : {"1", "5", "10", "15", "25", "40"})
            data.push_back(
                importMeasuredFile(dir + "subframe_sine_0.5mm_" + std::string(hz) + "Hz.csv"));
    for (auto _ : state) {
        benchmark::DoNotOptimize(fitDesign(startDesignFromData(data).problem(), data));
    }
    state.SetLabel(state.range(0) == 0 ? "one 200-sample rig loop" : "7-test set");
}
BENCHMARK(BM_DefaultFitRigData)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

// The fit of a supplier's test matrix (issue 22): 13 tests of a hidden design (exact routine,
// hardening from 0.6 mm) with 0.5 % noise, 0.1 / 0.3 / 1 / 1.5 mm at 1 / 10 / 25 Hz and a
// 1 mm quasi-static loop at 0.05 Hz, fitted as `bushing-cli fit FILES` does with no option.
// Wall time (the Jacobian runs on both cores); the label gives the evaluations and the
// objective against the hidden design's on the same data.
static void BM_FitTestMatrix13(benchmark::State& state) {
    DirectionDesign truth = defaultDesign().directions.at(Direction::X);
    truth.calibration.kQsNPerMm = 1500.0;
    truth.calibration.phaseQsDeg = 6.0;
    truth.calibration.kDynNPerMm = 1900.0;
    truth.calibration.phaseDynDeg = 12.0;
    truth.elastic = {900.0, 0.6, 1.2, 300.0, 800.0, 6000.0};
    SyntheticLoopSpec grid;
    grid.amplitudesMm = {0.1, 0.3, 1.0, 1.5};
    grid.frequenciesHz = {1.0, 10.0, 25.0};
    grid.noise = 0.005;
    grid.seed = 11;
    grid.runInCycles = 3;
    grid.pointsPerCycle = 512;
    SyntheticLoopSpec qs = grid;
    qs.amplitudesMm = {1.0};
    qs.frequenciesHz = {0.05};
    qs.seed = 12;
    const std::vector<MeasuredData> data{importMeasured(synthesizeLoopCsv(truth, grid), "m.csv"),
                                         importMeasured(synthesizeLoopCsv(truth, qs), "q.csv")};
    FitResult r;
    FitProblem problem;
    for (auto _ : state) {
        problem = startDesignFromData(data).problem();
        r = fitDesign(problem, data);
        benchmark::DoNotOptimize(r);
    }
    char label[160];
    std::snprintf(label, sizeof label, "%d evaluations, objective %.4g, hidden design's %.4g",
                  r.evaluations, r.objectiveEnd, fitObjective(problem, truth, data));
    state.SetLabel(label);
}
BENCHMARK(BM_FitTestMatrix13)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// The one-loop rig record alone (the shipped subframe loop), fitted with no option: wall
// time, evaluations and the steady loop's RMS error before and after (issue 22's goal 1.6 %).
static void BM_FitRigRecord(benchmark::State& state) {
    const std::string dir = std::string(BUSHING_SOURCE_DIR) + "/resources/examples/rig/";
    const std::vector<MeasuredData> data{importMeasuredFile(dir + "subframe_qs_single_loop.csv")};
    FitResult r;
    for (auto _ : state) {
        r = fitDesign(startDesignFromData(data).problem(), data);
        benchmark::DoNotOptimize(r);
    }
    char label[160];
    std::snprintf(label, sizeof label, "%d evaluations, steady loop %.2f %% -> %.2f %% RMS",
                  r.evaluations, r.loopsBefore.at(0).steadyRmsPct, r.loopsAfter.at(0).steadyRmsPct);
    state.SetLabel(label);
}
BENCHMARK(BM_FitRigRecord)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// The designer's measured data, as the shipped examples: 6 loop tests (0.2 / 0.5 / 1 mm at
// 0.03 and 15 Hz, 1 % noise) and a 65-point stiffness table (5 amplitudes x 13
// frequencies, 0.1-100 Hz), all made from the default design.
static std::vector<MeasuredData> exampleData(const DirectionDesign& d) {
    const MeasuredData loops = importMeasured(synthesizeLoopCsv(d, SyntheticLoopSpec{}), "loops");
    const MeasuredData table =
        importMeasured(synthesizeStiffnessTableCsv(d, {0.2, 0.5, 1.0, 1.5, 2.0},
                                                   logSpace(0.1, 100.0, 13), 0.01, 2),
                       "table");
    return {loops, table};
}

// The model's loops at the 6 measured tests, drawn over the measured points on every
// evaluation (was asserted below 33 ms in the UI tests).
static void BM_ModelLoopsAtSixMeasuredTests(benchmark::State& state) {
    const DirectionDesign d = defaultDesign().directions.at(Direction::X);
    const std::vector<MeasuredData> data = exampleData(d);
    const ModelParameters p = calibrate(d).parameters;
    for (auto _ : state)
        for (const MeasuredLoop& l : data[0].loops) benchmark::DoNotOptimize(modelResponse(p, l));
}
BENCHMARK(BM_ModelLoopsAtSixMeasuredTests)->Unit(benchmark::kMillisecond);

// The deviation table of 6 loops and 65 table points, recomputed on every evaluation while
// its window is open (was asserted below 100 ms in the UI tests).
static void BM_DeviationTableSixLoops65Points(benchmark::State& state) {
    const DirectionDesign d = defaultDesign().directions.at(Direction::X);
    const std::vector<MeasuredData> data = exampleData(d);
    const ModelParameters p = calibrate(d).parameters;
    for (auto _ : state)
        benchmark::DoNotOptimize(compareWithMeasured(p, d.calibration.amplitudeMm, data));
}
BENCHMARK(BM_DeviationTableSixLoops65Points)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
