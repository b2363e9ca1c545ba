// Writes the runs the FMU's win64 binary is checked with under Wine
// (tests/fmu/windows/fmu_wine_runner.cpp documents the file): exports the default design
// and the six-direction design as FMUs (with both binaries), unzips each, runs its linux64
// binary in Co-Simulation with varying communication steps on a broadband history of every
// modelled direction, and stores the points, inputs and outputs with 17 digits.
//   fmu_wine_cases WORK_DIR TOLERANCE    writes WORK_DIR/NAME/ (unzipped) and NAME.cases
#include <dlfcn.h>
#include <tinyxml2.h>
#include <zip.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bushing/core/support/units.hpp"
#include "bushing/fmu/fmu_export.hpp"
#include "fmi2_api.h"
#include "fmu_test_support.hpp"

namespace fs = std::filesystem;
using namespace bushing;

namespace {

bool unzip(const fs::path& fmu, const fs::path& dir) {
    int err = 0;
    zip_t* z = zip_open(fmu.c_str(), ZIP_RDONLY, &err);
    if (!z) return false;
    for (zip_int64_t i = 0; i < zip_get_num_entries(z, 0); ++i) {
        zip_stat_t st;
        zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st);
        std::string data(static_cast<std::size_t>(st.size), '\0');
        zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
        if (!f || zip_fread(f, data.data(), st.size) != static_cast<zip_int64_t>(st.size))
            return false;
        zip_fclose(f);
        fs::create_directories((dir / st.name).parent_path());
        std::ofstream(dir / st.name, std::ios::binary) << data;
    }
    zip_close(z);
    return true;
}

template <class F>
F symbol(void* h, const char* name) {
    return reinterpret_cast<F>(dlsym(h, name));
}

int writeRuns(const core::Design& d, const std::string& name, const fs::path& work,
              const char* tolerance) {
    const fs::path dir = work / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    fmu::FmuOptions o;
    o.modelIdentifier = name;
    o.timestamp = "2026-12-24T00:00:00Z";
    if (o.win64Binary.empty()) {
        std::fprintf(stderr, "no win64 FMU binary in this build\n");
        return 1;
    }
    fmu::writeFmu(d, o, (work / (name + ".fmu")).string());
    if (!unzip(work / (name + ".fmu"), dir)) return 1;
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile((dir / "modelDescription.xml").c_str()) != tinyxml2::XML_SUCCESS) return 1;
    const std::string guid = doc.RootElement()->Attribute("guid");
    std::map<std::string, fmi2ValueReference> vr;
    for (const auto* v =
             doc.RootElement()->FirstChildElement("ModelVariables")->FirstChildElement();
         v; v = v->NextSiblingElement())
        vr[v->Attribute("name")] = v->UnsignedAttribute("valueReference");
    std::vector<fmi2ValueReference> vin, vout;
    std::vector<int> dirs;
    const char* const disp[6] = {"dx", "dy", "dz", "ax", "ay", "az"};
    const char* const velo[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    const char* const outs[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
    for (int k = 0; k < 6; ++k)
        if (vr.count(disp[k])) {
            dirs.push_back(k);
            vin.push_back(vr.at(disp[k]));
            vin.push_back(vr.at(velo[k]));
            vout.push_back(vr.at(outs[k]));
        }

    void* h =
        dlopen((dir / "binaries" / "linux64" / (name + ".so")).c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        std::fprintf(stderr, "%s\n", dlerror());
        return 1;
    }
    const auto instantiate = symbol<decltype(&fmi2Instantiate)>(h, "fmi2Instantiate");
    const auto setup = symbol<decltype(&fmi2SetupExperiment)>(h, "fmi2SetupExperiment");
    const auto enter =
        symbol<decltype(&fmi2EnterInitializationMode)>(h, "fmi2EnterInitializationMode");
    const auto exitInit =
        symbol<decltype(&fmi2ExitInitializationMode)>(h, "fmi2ExitInitializationMode");
    const auto setReal = symbol<decltype(&fmi2SetReal)>(h, "fmi2SetReal");
    const auto getReal = symbol<decltype(&fmi2GetReal)>(h, "fmi2GetReal");
    const auto doStep = symbol<decltype(&fmi2DoStep)>(h, "fmi2DoStep");
    const auto freeInstance = symbol<decltype(&fmi2FreeInstance)>(h, "fmi2FreeInstance");
    const fmi2CallbackFunctions cb = {nullptr, nullptr, nullptr, nullptr, nullptr};
    const std::string uri = "file://" + (dir / "resources").string();
    fmi2Component c = instantiate(name.c_str(), fmi2CoSimulation, guid.c_str(), uri.c_str(), &cb,
                                  fmi2False, fmi2False);
    if (!c || setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK || enter(c) != fmi2OK ||
        exitInit(c) != fmi2OK) {
        std::fprintf(stderr, "the linux64 binary does not initialise\n");
        return 1;
    }
    // broadband, per direction its own tones (m or rad), varying steps 2e-4 .. 4e-3 s
    std::mt19937 g(3);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<std::vector<std::array<double, 3>>> tones(6);
    for (auto& tk : tones)
        for (int i = 0; i < 12; ++i)
            tk.push_back({1e-4 * u01(g), 0.5 + 59.5 * u01(g), 2 * core::kPi * u01(g)});
    std::ofstream out(work / (name + ".cases"));
    out.precision(17);
    out << "bushing-fmu-cases 1 " << tolerance << " " << guid << "\n";
    std::vector<double> t = {0.0};
    while (t.back() < 0.8) t.push_back(t.back() + 2e-4 + 3.8e-3 * u01(g));
    out << "run " << name << " " << t.size() << " " << vin.size() << " " << vout.size() << "\n";
    for (auto v : vin) out << v << " ";
    for (auto v : vout) out << v << " ";
    out << "\n";
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (i > 0 && doStep(c, t[i - 1], t[i] - t[i - 1], fmi2True) != fmi2OK) return 1;
        std::vector<double> u;
        for (int k : dirs) {
            double x = 0.0, v = 0.0;
            for (const auto& [a, f, p] : tones[static_cast<std::size_t>(k)]) {
                x += a * std::sin(2 * core::kPi * f * t[i] + p);
                v += a * 2 * core::kPi * f * std::cos(2 * core::kPi * f * t[i] + p);
            }
            u.push_back(x);
            u.push_back(v);
        }
        std::vector<double> y(vout.size());
        if (setReal(c, vin.data(), vin.size(), u.data()) != fmi2OK ||
            getReal(c, vout.data(), vout.size(), y.data()) != fmi2OK)
            return 1;
        out << t[i];
        for (double x : u) out << " " << x;
        for (double x : y) out << " " << x;
        out << "\n";
    }
    freeInstance(c);

    // Model Exchange: at each point the time, the inputs and a state vector (drawn at
    // random: the functions are checked, not a trajectory), an event iteration where a
    // velocity changed sign since the last point; the outputs, derivatives and indicators
    std::size_t nx = 0;
    for (const auto* u = doc.RootElement()
                             ->FirstChildElement("ModelStructure")
                             ->FirstChildElement("Derivatives")
                             ->FirstChildElement("Unknown");
         u; u = u->NextSiblingElement("Unknown"))
        ++nx;
    const std::size_t nz = doc.RootElement()->UnsignedAttribute("numberOfEventIndicators");
    const auto setTime = symbol<decltype(&fmi2SetTime)>(h, "fmi2SetTime");
    const auto setStates = symbol<decltype(&fmi2SetContinuousStates)>(h, "fmi2SetContinuousStates");
    const auto getDerivatives = symbol<decltype(&fmi2GetDerivatives)>(h, "fmi2GetDerivatives");
    const auto getIndicators =
        symbol<decltype(&fmi2GetEventIndicators)>(h, "fmi2GetEventIndicators");
    const auto enterEvent = symbol<decltype(&fmi2EnterEventMode)>(h, "fmi2EnterEventMode");
    const auto newDiscrete = symbol<decltype(&fmi2NewDiscreteStates)>(h, "fmi2NewDiscreteStates");
    const auto enterContinuous =
        symbol<decltype(&fmi2EnterContinuousTimeMode)>(h, "fmi2EnterContinuousTimeMode");
    c = instantiate(name.c_str(), fmi2ModelExchange, guid.c_str(), uri.c_str(), &cb, fmi2False,
                    fmi2False);
    if (!c || nx == 0 || setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
        enter(c) != fmi2OK || exitInit(c) != fmi2OK) {
        std::fprintf(stderr, "the linux64 binary does not initialise for Model Exchange\n");
        return 1;
    }
    fmi2EventInfo info{};
    newDiscrete(c, &info);
    enterContinuous(c);
    out << "merun " << name << " " << t.size() << " " << vin.size() << " " << vout.size() << " "
        << nx << " " << nz << "\n";
    for (auto v : vin) out << v << " ";
    for (auto v : vout) out << v << " ";
    out << "\n";
    std::uniform_real_distribution<double> state(-200.0, 200.0);
    std::vector<double> lastZ(nz, 0.0);
    for (std::size_t i = 0; i < t.size(); ++i) {
        std::vector<double> u, x(nx), y(vout.size()), der(nx), z(nz);
        for (int k : dirs) {
            double xx = 0.0, v = 0.0;
            for (const auto& [a, f, p] : tones[static_cast<std::size_t>(k)]) {
                xx += a * std::sin(2 * core::kPi * f * t[i] + p);
                v += a * 2 * core::kPi * f * std::cos(2 * core::kPi * f * t[i] + p);
            }
            u.push_back(xx);
            u.push_back(v);
        }
        for (double& s : x) s = state(g);
        setTime(c, t[i]);
        setReal(c, vin.data(), vin.size(), u.data());
        setStates(c, x.data(), nx);
        getIndicators(c, z.data(), nz);
        bool event = false;
        for (std::size_t k = 0; k < nz; ++k) event = event || (z[k] > 0.0) != (lastZ[k] > 0.0);
        lastZ = z;
        if (event) {
            enterEvent(c);
            newDiscrete(c, &info);
            enterContinuous(c);
        }
        if (getReal(c, vout.data(), vout.size(), y.data()) != fmi2OK ||
            getDerivatives(c, der.data(), nx) != fmi2OK)
            return 1;
        out << t[i];
        for (double v : u) out << " " << v;
        for (double v : x) out << " " << v;
        out << " " << (event ? 1 : 0);
        for (double v : y) out << " " << v;
        for (double v : der) out << " " << v;
        for (double v : z) out << " " << v;
        out << "\n";
    }
    freeInstance(c);
    dlclose(h);
    std::printf("%s: %zu points of %zu directions, %zu states\n", name.c_str(), t.size(),
                dirs.size(), nx);
    return out ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s WORK_DIR TOLERANCE\n", argv[0]);
        return 2;
    }
    try {
        return writeRuns(core::defaultDesign(), "BushingDefault", argv[1], argv[2]) ||
               writeRuns(test::sixDirectionDesign(), "BushingSix", argv[1], argv[2]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
