// One FIESUB call for one direction, as a solver makes them (figures reported, never asserted).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bushing/core/adams.hpp"
#include "bushing/core/design.hpp"
#include "fiesub.h"

using namespace bushing::core;

namespace {
std::vector<double> defaultParList() {
    const RubberDesign r = defaultDesign().directions.at("x");
    return encodeParList(calibrate(r).parameters, r.routine, 0, UnitSystem::MmNS);
}
}  // namespace

// Fixed step, one call per step (the decay factors are reused from the previous step).
static void BM_FiesubFixedStep(benchmark::State& state) {
    bushing_fiesub_reset();
    const std::vector<double> par = defaultParList();
    const sAdamsField fie{1, static_cast<int>(par.size()), par.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    double t = 0.0;
    for (auto _ : state) {
        t += 1e-3;
        disp[0] = 0.5 * std::sin(94.2 * t);
        velo[0] = 47.1 * std::cos(94.2 * t);
        Fiesub(&fie, t, disp, velo, 0, 0, field, dfd, dfv);
        benchmark::DoNotOptimize(field[0]);
    }
}
BENCHMARK(BM_FiesubFixedStep);

// Variable step with three corrector calls per step and the Jacobian on the first.
static void BM_FiesubVariableStepWithTrials(benchmark::State& state) {
    bushing_fiesub_reset();
    const std::vector<double> par = defaultParList();
    const sAdamsField fie{2, static_cast<int>(par.size()), par.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    double t = 0.0;
    int k = 0;
    for (auto _ : state) {
        if (k % 3 == 0) t += 1e-4 * (1.0 + (k / 3) % 17);
        disp[0] = 0.5 * std::sin(94.2 * t) + 1e-4 * (k % 3);
        velo[0] = 47.1 * std::cos(94.2 * t);
        Fiesub(&fie, t, disp, velo, k % 3 == 0, 0, field, dfd, dfv);
        benchmark::DoNotOptimize(field[0]);
        ++k;
    }
}
BENCHMARK(BM_FiesubVariableStepWithTrials);

// Every call a new, different step size (worst case: decay factors recomputed).
static void BM_FiesubNewStepSizeEveryCall(benchmark::State& state) {
    bushing_fiesub_reset();
    const std::vector<double> par = defaultParList();
    const sAdamsField fie{3, static_cast<int>(par.size()), par.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    double t = 0.0;
    int k = 0;
    for (auto _ : state) {
        t += 1e-4 * (1.0 + (k++ % 17));
        disp[0] = 0.5 * std::sin(94.2 * t);
        velo[0] = 47.1 * std::cos(94.2 * t);
        Fiesub(&fie, t, disp, velo, 0, 0, field, dfd, dfv);
        benchmark::DoNotOptimize(field[0]);
    }
}
BENCHMARK(BM_FiesubNewStepSizeEveryCall);

// The variable-frequency model: one estimated-frequency branch instead of the network.
static void BM_FiesubVariableFrequencyVariableStepWithTrials(benchmark::State& state) {
    bushing_fiesub_reset();
    RubberDesign r = defaultDesign().directions.at("x");
    r.routine = Routine::VariableFrequency;
    const std::vector<double> par = encodeParList(calibrate(r).parameters, r.routine, 0, UnitSystem::MmNS);
    const sAdamsField fie{4, static_cast<int>(par.size()), par.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    double t = 0.0;
    int k = 0;
    for (auto _ : state) {
        if (k % 3 == 0) t += 1e-4 * (1.0 + (k / 3) % 17);
        disp[0] = 0.5 * std::sin(94.2 * t) + 1e-4 * (k % 3);
        velo[0] = 47.1 * std::cos(94.2 * t);
        Fiesub(&fie, t, disp, velo, k % 3 == 0, 0, field, dfd, dfv);
        benchmark::DoNotOptimize(field[0]);
        ++k;
    }
}
BENCHMARK(BM_FiesubVariableFrequencyVariableStepWithTrials);

// One fixed-step call for each model the library runs: 0 fractional-kv (spring-pot by
// Grunwald-Letnikov with its bounded memory), 1 linear, 2 hydro.
static void BM_FiesubModel(benchmark::State& state) {
    bushing_fiesub_reset();
    RubberDesign r = defaultDesign().directions.at("x");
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
    const std::vector<double> par = encodeParList(calibrate(r).parameters, r.routine, 0, UnitSystem::MmNS, r.type);
    const sAdamsField fie{5 + static_cast<int>(state.range(0)), static_cast<int>(par.size()), par.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    double t = 0.0;
    for (auto _ : state) {
        t += 1e-3;
        disp[0] = 0.5 * std::sin(94.2 * t);
        velo[0] = 47.1 * std::cos(94.2 * t);
        Fiesub(&fie, t, disp, velo, 0, 0, field, dfd, dfv);
        benchmark::DoNotOptimize(field[0]);
    }
    state.SetLabel(label);
}
BENCHMARK(BM_FiesubModel)->DenseRange(0, 2);

BENCHMARK_MAIN();
