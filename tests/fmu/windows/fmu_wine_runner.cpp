// The FMU's win64 binary (binaries/win64/NAME.dll) against its linux64 binary: a
// Co-Simulation host that loads the DLL with LoadLibrary, replays the communication points
// and inputs of a cases file that tests/fmu/fmu_wine_cases.cpp wrote by running the
// linux64 binary, and compares the outputs. Runs under Wine (tests/fmu/windows/run.sh).
//   fmu_wine_runner.exe NAME.dll RESOURCE_URI cases.txt
// Exit status 0: within the tolerance; 1: a deviation or an FMI call failing; 2: bad files.
//
// Cases file (text, 17 significant digits):
//   bushing-fmu-cases 1 TOLERANCE GUID
//   run NAME NPOINTS NIN NOUT
//   vr_in1 .. vr_inNIN vr_out1 .. vr_outNOUT
//   t u1 .. uNIN y1 .. yNOUT      NPOINTS lines: the point, its inputs, the linux64 outputs
//   merun NAME NPOINTS NIN NOUT NX NZ      Model Exchange, function by function:
//   vr_in1 .. vr_inNIN vr_out1 .. vr_outNOUT
//   t u1 .. uNIN x1 .. xNX event y1 .. yNOUT der1 .. derNX z1 .. zNZ
//                                 NPOINTS lines: time, inputs, states, whether to run an
//                                 event iteration, and the linux64 outputs, derivatives and
//                                 event indicators
#include <windows.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "fmi2_api.h"

namespace {

void logger(fmi2ComponentEnvironment, fmi2String instance, fmi2Status status, fmi2String,
            fmi2String message, ...) {
    va_list args;
    va_start(args, message);
    std::fprintf(stderr, "[%s, status %d] ", instance, static_cast<int>(status));
    std::vfprintf(stderr, message, args);
    std::fprintf(stderr, "\n");
    va_end(args);
}

template <class F>
F entry(HMODULE lib, const char* name) {
    F f = nullptr;
    if (FARPROC p = GetProcAddress(lib, name)) std::memcpy(&f, &p, sizeof(f));
    if (!f) std::fprintf(stderr, "FAIL: the DLL does not export %s\n", name);
    return f;
}

double number(std::ifstream& in) {
    std::string token;
    in >> token;
    return std::strtod(token.c_str(), nullptr);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s NAME.dll RESOURCE_URI cases.txt\n", argv[0]);
        return 2;
    }
    HMODULE lib = LoadLibraryA(argv[1]);
    if (!lib) {
        std::fprintf(stderr, "FAIL: LoadLibrary(%s): error %lu\n", argv[1], GetLastError());
        return 1;
    }
    const auto instantiate = entry<decltype(&fmi2Instantiate)>(lib, "fmi2Instantiate");
    const auto freeInstance = entry<decltype(&fmi2FreeInstance)>(lib, "fmi2FreeInstance");
    const auto setup = entry<decltype(&fmi2SetupExperiment)>(lib, "fmi2SetupExperiment");
    const auto enter =
        entry<decltype(&fmi2EnterInitializationMode)>(lib, "fmi2EnterInitializationMode");
    const auto exit =
        entry<decltype(&fmi2ExitInitializationMode)>(lib, "fmi2ExitInitializationMode");
    const auto terminate = entry<decltype(&fmi2Terminate)>(lib, "fmi2Terminate");
    const auto setReal = entry<decltype(&fmi2SetReal)>(lib, "fmi2SetReal");
    const auto getReal = entry<decltype(&fmi2GetReal)>(lib, "fmi2GetReal");
    const auto doStep = entry<decltype(&fmi2DoStep)>(lib, "fmi2DoStep");
    const auto setTime = entry<decltype(&fmi2SetTime)>(lib, "fmi2SetTime");
    const auto setStates =
        entry<decltype(&fmi2SetContinuousStates)>(lib, "fmi2SetContinuousStates");
    const auto getDerivatives = entry<decltype(&fmi2GetDerivatives)>(lib, "fmi2GetDerivatives");
    const auto getIndicators =
        entry<decltype(&fmi2GetEventIndicators)>(lib, "fmi2GetEventIndicators");
    const auto enterEvent = entry<decltype(&fmi2EnterEventMode)>(lib, "fmi2EnterEventMode");
    const auto newDiscrete = entry<decltype(&fmi2NewDiscreteStates)>(lib, "fmi2NewDiscreteStates");
    const auto enterContinuous =
        entry<decltype(&fmi2EnterContinuousTimeMode)>(lib, "fmi2EnterContinuousTimeMode");
    if (!instantiate || !freeInstance || !setup || !enter || !exit || !terminate || !setReal ||
        !getReal || !doStep || !setTime || !setStates || !getDerivatives || !getIndicators ||
        !enterEvent || !newDiscrete || !enterContinuous)
        return 1;

    std::ifstream in(argv[3]);
    std::string magic, guid, word;
    int format = 0;
    in >> magic >> format;
    const double tolerance = number(in);
    in >> guid;
    if (!in || magic != "bushing-fmu-cases" || format != 1) {
        std::fprintf(stderr, "FAIL: %s is not a cases file of format 1\n", argv[3]);
        return 2;
    }
    const fmi2CallbackFunctions callbacks = {logger, nullptr, nullptr, nullptr, nullptr};
    int failed = 0, runs = 0;
    double worstAll = 0.0;
    while (in >> word) {
        std::string name;
        std::size_t points = 0, nin = 0, nout = 0;
        in >> name >> points >> nin >> nout;
        if (word == "merun") {
            std::size_t nx = 0, nz = 0;
            in >> nx >> nz;
            std::vector<fmi2ValueReference> vin(nin), vout(nout);
            for (auto& v : vin) in >> v;
            for (auto& v : vout) in >> v;
            const std::size_t width = 1 + nin + nx + 1 + nout + nx + nz;
            std::vector<double> rows(points * width);
            for (double& r : rows) r = number(in);
            if (!in) {
                std::fprintf(stderr, "FAIL: %s ends inside run %s\n", argv[3], name.c_str());
                return 2;
            }
            // peaks per column of the reference (outputs, derivatives, indicators)
            const std::size_t first = 1 + nin + nx + 1, nref = nout + nx + nz;
            std::vector<double> peak(nref, 0.0);
            for (std::size_t i = 0; i < points; ++i)
                for (std::size_t k = 0; k < nref; ++k)
                    peak[k] = std::max(peak[k], std::abs(rows[i * width + first + k]));
            fmi2Component c = instantiate(name.c_str(), fmi2ModelExchange, guid.c_str(), argv[2],
                                          &callbacks, fmi2False, fmi2False);
            bool ok = c != nullptr && setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK &&
                      enter(c) == fmi2OK && exit(c) == fmi2OK;
            fmi2EventInfo info{};
            if (ok) {
                newDiscrete(c, &info);
                enterContinuous(c);
            }
            double w = 0.0;
            std::vector<double> got(nref);
            for (std::size_t i = 0; ok && i < points; ++i) {
                const double* row = &rows[i * width];
                setTime(c, row[0]);
                ok = setReal(c, vin.data(), nin, row + 1) == fmi2OK &&
                     setStates(c, row + 1 + nin, nx) == fmi2OK &&
                     getIndicators(c, got.data() + nout + nx, nz) == fmi2OK;
                if (ok && row[1 + nin + nx] != 0.0) {
                    enterEvent(c);
                    newDiscrete(c, &info);
                    enterContinuous(c);
                }
                ok = ok && getReal(c, vout.data(), nout, got.data()) == fmi2OK &&
                     getDerivatives(c, got.data() + nout, nx) == fmi2OK;
                for (std::size_t k = 0; ok && k < nref; ++k)
                    w = std::max(
                        w, std::abs(got[k] - row[first + k]) / (peak[k] > 0.0 ? peak[k] : 1.0));
            }
            if (c) freeInstance(c);
            std::printf(
                "Model Exchange run %s (%zu points, %zu states, %zu indicators): %s, worst "
                "deviation %.3g of peak\n",
                name.c_str(), points, nx, nz, ok ? "ran" : "an FMI call failed", w);
            failed += ok && w <= tolerance ? 0 : 1;
            worstAll = std::max(worstAll, w);
            ++runs;
            continue;
        }
        if (word != "run" || !in) {
            std::fprintf(stderr, "FAIL: bad run header in %s\n", argv[3]);
            return 2;
        }
        std::vector<fmi2ValueReference> vin(nin), vout(nout);
        for (auto& v : vin) in >> v;
        for (auto& v : vout) in >> v;
        std::vector<double> t(points), u(points * nin), y(points * nout);
        for (std::size_t i = 0; i < points; ++i) {
            t[i] = number(in);
            for (std::size_t k = 0; k < nin; ++k) u[i * nin + k] = number(in);
            for (std::size_t k = 0; k < nout; ++k) y[i * nout + k] = number(in);
        }
        if (!in) {
            std::fprintf(stderr, "FAIL: %s ends inside run %s\n", argv[3], name.c_str());
            return 2;
        }
        std::vector<double> peak(nout, 0.0), worst(nout, 0.0);
        for (std::size_t i = 0; i < points; ++i)
            for (std::size_t k = 0; k < nout; ++k)
                peak[k] = std::max(peak[k], std::abs(y[i * nout + k]));
        fmi2Component c = instantiate(name.c_str(), fmi2CoSimulation, guid.c_str(), argv[2],
                                      &callbacks, fmi2False, fmi2False);
        bool ok = c != nullptr && setup(c, fmi2False, 0.0, t[0], fmi2False, 0.0) == fmi2OK &&
                  enter(c) == fmi2OK && exit(c) == fmi2OK;
        std::vector<double> out(nout);
        for (std::size_t i = 0; ok && i < points; ++i) {
            if (i > 0) ok = doStep(c, t[i - 1], t[i] - t[i - 1], fmi2True) == fmi2OK;
            ok = ok && setReal(c, vin.data(), nin, &u[i * nin]) == fmi2OK &&
                 getReal(c, vout.data(), nout, out.data()) == fmi2OK;
            for (std::size_t k = 0; ok && k < nout; ++k)
                worst[k] = std::max(
                    worst[k], std::abs(out[k] - y[i * nout + k]) / (peak[k] > 0.0 ? peak[k] : 1.0));
        }
        if (c) {
            terminate(c);
            freeInstance(c);
        }
        const double w = *std::max_element(worst.begin(), worst.end());
        std::printf("run %s (%zu points, %zu outputs): %s, worst deviation %.3g of peak\n",
                    name.c_str(), points, nout, ok ? "ran" : "an FMI call failed", w);
        failed += ok && w <= tolerance ? 0 : 1;
        worstAll = std::max(worstAll, w);
        ++runs;
    }
    std::printf(
        "%d runs: worst deviation from the linux64 binary %.3g of peak (tolerance "
        "%.3g); %d failed\n",
        runs, worstAll, tolerance, failed);
    return runs > 0 && failed == 0 ? 0 : 1;
}
