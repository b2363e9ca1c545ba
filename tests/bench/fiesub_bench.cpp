// One FIESUB call for one direction, as a solver makes them, and for a rubber direction the
// minimal kernel of the same arithmetic beside it (tests/adams/fiesub_kernel.hpp; the
// kernel's forces equal the library's, tests/adams/fiesub_kernel_test.cpp). Figures are
// reported, never asserted.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

#include "../adams/fiesub_kernel.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/export/adams.hpp"
#include "fiesub.h"

using namespace bushing::core;
using test::FiesubCall;
using test::FiesubKernel;
using test::FiesubSteps;

namespace {

std::vector<double> parList(const DirectionDesign& r) {
    return encodeParList(calibrate(r).parameters, r.routine, Direction::X, UnitSystem::MmNS,
                         r.type);
}
DirectionDesign defaultX() {
    return defaultDesign().directions.at(Direction::X);
}

// The calls of a step pattern (fiesub_kernel.hpp), replayed cyclically: 4080 calls (whole
// cycles of the patterns' 3 calls per step and 17 step sizes), a table that stays in the
// cache; time runs on.
constexpr std::size_t kPatternCalls = 4080;

// How a caller's clock runs: t += dt (a host adding its step), or t = t0 + n h with n the
// steps so far (a host that counts its steps: the steps it hands over differ in their last
// bits, at t = 1000 s between two sizes 1.1e-10 apart, mixed). Added to a t of 1000 s, 1 ms
// rounds to one and the same step while t stays in [512, 1024) s and again in [1024, 2048) s;
// 2^-10 s is exact at any t below 2^43 s.
enum class Clock { Accumulated, Counted };

// One caller of the library or of the kernel along a pattern: its own clock and position.
template <class Call>
struct Caller {
    const std::vector<FiesubCall>& calls;
    Call callee;
    double t0 = 0.0;
    Clock clock = Clock::Accumulated;
    double t = t0;
    double steps = 0.0;  // Counted: steps so far (exact in a double)
    std::size_t k = 0;
    double disp[6] = {}, velo[6] = {}, field[6] = {}, dfd[36] = {}, dfv[36] = {};
    void operator()() {
        const FiesubCall& c = calls[k];
        k = (k + 1) % kPatternCalls;
        if (clock == Clock::Counted) {
            steps += c.dtS > 0.0 ? 1.0 : 0.0;
            t = t0 + steps * c.dtS;  // Fixed pattern: every dt is the same h
        } else {
            t += c.dtS;
        }
        disp[0] = c.xMm;
        velo[0] = c.vMmPerS;
        callee(t, disp, velo, field, dfd, dfv);
        benchmark::DoNotOptimize(field[0]);
        benchmark::DoNotOptimize(dfd[0]);
    }
};

struct LibraryCall {
    sAdamsField fie;
    void operator()(double t, double* disp, double* velo, double* field, double* dfd,
                    double* dfv) const {
        Fiesub(&fie, t, disp, velo, 1, 0, field, dfd, dfv);
    }
};
// The kernel's call kept out of line: a solver calls its routine, it does not inline it.
__attribute__((noinline)) void kernelCall(FiesubKernel& k, double t, const double* disp,
                                          const double* velo, double* field, double* dfd,
                                          double* dfv) {
    k.call(t, disp[0], velo[0], field, dfd, dfv);
}
struct KernelCall {
    FiesubKernel* kernel;
    void operator()(double t, double* disp, double* velo, double* field, double* dfd,
                    double* dfv) const {
        kernelCall(*kernel, t, disp, velo, field, dfd, dfv);
    }
};

// Median ns per call over blocks of calls, the library's and the kernel's blocks taken in
// turn, so that both see the same machine (a block a neighbour's process interrupted is an
// outlier the median leaves out).
template <class A, class B>
std::pair<double, double> interleavedNsPerCall(A& a, B& b) {
    constexpr int kBlocks = 101, kBlockCalls = 512;
    std::vector<double> ta, tb;
    const auto time = [](auto& caller) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < kBlockCalls; ++i) caller();
        return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0)
                   .count() /
               kBlockCalls;
    };
    for (int n = 0; n < kBlocks; ++n) {
        ta.push_back(time(a));
        tb.push_back(time(b));
    }
    const auto median = [](std::vector<double>& v) {
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    return {median(ta), median(tb)};
}

// The time grid of a fixed-step case: its step, clock and start.
struct TimeGrid {
    double stepS = 1e-3;
    Clock clock = Clock::Accumulated;
    double t0S = 0.0;
};
// The minimal kernel's grid in the fixed-step cases: an exact one (2^-10 s from 1000 s), on
// which its decays are computed once; the library is held to the kernel there whatever
// grid it runs on (issue 23: on t = 1000 s + k 1e-3 s at most 1.6x the kernel).
constexpr TimeGrid kExactGrid{0x1.0p-10, Clock::Accumulated, 1000.0};

// Drives FIELD `id` along a pattern, partials on every call, on `grid` (its step taken by
// the Fixed pattern only). With `withKernel` (rubber only), the minimal kernel runs beside
// it (the Fixed pattern on kExactGrid, else the same calls): library_ns and kernel_ns per
// call, and their ratio ratio_to_kernel, as counters.
void drive(benchmark::State& state, const std::vector<double>& par, int id, FiesubSteps steps,
           bool withKernel, TimeGrid grid = {}) {
    bushing_fiesub_reset();
    const std::vector<FiesubCall> calls =
        test::fiesubCallPattern(steps, static_cast<int>(kPatternCalls), grid.stepS);
    Caller<LibraryCall> library{
        calls, {{id, static_cast<int>(par.size()), par.data(), 1, 2}}, grid.t0S, grid.clock};
    for (auto _ : state) library();
    if (!withKernel) return;
    const TimeGrid kernelGrid = steps == FiesubSteps::Fixed ? kExactGrid : grid;
    const std::vector<FiesubCall> kernelCalls =
        test::fiesubCallPattern(steps, static_cast<int>(kPatternCalls), kernelGrid.stepS);
    FiesubKernel kernel(decodeParList(par.data(), static_cast<int>(par.size())).modelUnits.values);
    Caller<KernelCall> minimal{kernelCalls, {&kernel}, kernelGrid.t0S, kernelGrid.clock};
    // both from their grid's start again with the same warm start, so that the figures are
    // those of the first minute from t0 (the loop above ran t on to 1e4 s and more, where a
    // counted grid's rounding takes more step sizes than the two of t = 1000 s)
    bushing_fiesub_reset();
    Caller<LibraryCall> restarted{
        calls, {{id, static_cast<int>(par.size()), par.data(), 1, 2}}, grid.t0S, grid.clock};
    for (std::size_t i = 0; i < kPatternCalls; ++i) {
        restarted();
        minimal();
    }
    const auto [libraryNs, kernelNs] = interleavedNsPerCall(restarted, minimal);
    state.counters["library_ns"] = libraryNs;
    state.counters["kernel_ns"] = kernelNs;
    state.counters["ratio_to_kernel"] = libraryNs / kernelNs;
}

}  // namespace

// The three step patterns of a rubber direction (default design, x, exact routine),
// partials on every call, each beside the minimal kernel. The fixed step as a solver's
// time grid has it: t = 1000 s + k 1e-3 s (the steps differ in their last bits); the same
// step added to t from 1000 s (t += h); and an exact grid, h = 2^-10 s from 1000 s.
static void BM_FiesubFixedStep(benchmark::State& state) {
    drive(state, parList(defaultX()), 1, FiesubSteps::Fixed, true, {1e-3, Clock::Counted, 1000.0});
}
BENCHMARK(BM_FiesubFixedStep);

static void BM_FiesubFixedStepAccumulated(benchmark::State& state) {
    drive(state, parList(defaultX()), 9, FiesubSteps::Fixed, true,
          {1e-3, Clock::Accumulated, 1000.0});
}
BENCHMARK(BM_FiesubFixedStepAccumulated);

static void BM_FiesubFixedStepExactGrid(benchmark::State& state) {
    drive(state, parList(defaultX()), 10, FiesubSteps::Fixed, true, kExactGrid);
}
BENCHMARK(BM_FiesubFixedStepExactGrid);

// The minimal kernel alone on the exact grid (the figure the library is held to).
static void BM_FiesubMinimalKernel(benchmark::State& state) {
    const std::vector<double> par = parList(defaultX());
    const std::vector<FiesubCall> calls = test::fiesubCallPattern(
        FiesubSteps::Fixed, static_cast<int>(kPatternCalls), kExactGrid.stepS);
    FiesubKernel kernel(decodeParList(par.data(), static_cast<int>(par.size())).modelUnits.values);
    Caller<KernelCall> minimal{calls, {&kernel}, kExactGrid.t0S, kExactGrid.clock};
    for (auto _ : state) minimal();
}
BENCHMARK(BM_FiesubMinimalKernel);

static void BM_FiesubVariableStepWithTrials(benchmark::State& state) {
    drive(state, parList(defaultX()), 2, FiesubSteps::Correctors, true);
}
BENCHMARK(BM_FiesubVariableStepWithTrials);

static void BM_FiesubNewStepSizeEveryCall(benchmark::State& state) {
    drive(state, parList(defaultX()), 3, FiesubSteps::NewSizeEveryCall, true);
}
BENCHMARK(BM_FiesubNewStepSizeEveryCall);

// The variable-frequency model: one estimated-frequency branch instead of the network.
static void BM_FiesubVariableFrequencyVariableStepWithTrials(benchmark::State& state) {
    DirectionDesign r = defaultX();
    r.routine = Routine::VariableFrequency;
    drive(state, parList(r), 4, FiesubSteps::Correctors, false);
}
BENCHMARK(BM_FiesubVariableFrequencyVariableStepWithTrials);

// One fixed-step call for each model the library runs: 0 fractional-kv (spring-pot by
// Grunwald-Letnikov with its bounded memory), 1 linear, 2 hydro.
static void BM_FiesubModel(benchmark::State& state) {
    DirectionDesign r = defaultX();
    const char* label = "";
    switch (state.range(0)) {
        case 0:
            r.routine = Routine::FractionalKelvinVoigt;
            label = "fractional-kv";
            break;
        case 1:
            r.type = BushingType::Linear;
            r.linear.cNsPerMm = 1.5;
            label = "linear";
            break;
        default:
            r.type = BushingType::Hydro;
            label = "hydro";
            break;
    }
    drive(state, parList(r), 5 + static_cast<int>(state.range(0)), FiesubSteps::Fixed, false);
    state.SetLabel(label);
}
BENCHMARK(BM_FiesubModel)->DenseRange(0, 2);

BENCHMARK_MAIN();
