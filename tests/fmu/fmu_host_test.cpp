// A host of the project's own, written from the FMI 2.0 text: exports an FMU with
// writeFmu, unzips it (libzip), reads modelDescription.xml (tinyxml2), loads
// binaries/linux64/NAME.so with dlopen and runs Co-Simulation with fixed and varying
// communication steps on a sine about a preload, a run-in from rest and a random broadband
// history; the forces must follow `bushing-cli simulate` on the same history within 0.1 %
// of peak. Also: the model description against the schema rules a host relies on, a
// changed calibration parameter against the same change in the design, an invalid
// parameter failing initialisation through the logger, two instances in one process, and
// instantiate -> terminate -> free 10^4 times (scripts/setup.sh runs it under ASan too).
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <unistd.h>
#include <zip.h>

#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/support/errors.hpp"
#include "bushing/core/support/units.hpp"
#include "bushing/fmu/fmu_export.hpp"
#include "fmi2_api.h"
#include "fmu_test_support.hpp"

#if defined(BUSHING_HAVE_CVODE)
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#endif

namespace fs = std::filesystem;
using namespace bushing;

namespace {

// One folder per test and process: another build's run of the same suite (another worktree)
// removing or rewriting a binary this process has loaded would crash it. Removed when the
// suite ends.
std::vector<fs::path>& madeDirs() {
    static std::vector<fs::path> dirs;
    return dirs;
}
struct RemoveMadeDirs : ::testing::Environment {
    void TearDown() override {
        std::error_code ec;
        for (const fs::path& p : madeDirs()) fs::remove_all(p, ec);
    }
};
[[maybe_unused]] ::testing::Environment* const kRemoveMadeDirs =
    ::testing::AddGlobalTestEnvironment(new RemoveMadeDirs);

fs::path freshDir(const std::string& name) {
    const fs::path p =
        fs::path(::testing::TempDir()) / ("bushing_fmu_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    madeDirs().push_back(p);
    return p;
}

// Unzips `fmu` into `dir` (what a host does before loading the binary).
void unzip(const fs::path& fmu, const fs::path& dir) {
    int err = 0;
    zip_t* z = zip_open(fmu.c_str(), ZIP_RDONLY, &err);
    ASSERT_NE(z, nullptr) << "libzip error " << err;
    const zip_int64_t n = zip_get_num_entries(z, 0);
    for (zip_int64_t i = 0; i < n; ++i) {
        zip_stat_t st;
        zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st);
        std::string data(static_cast<std::size_t>(st.size), '\0');
        zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
        ASSERT_NE(f, nullptr);
        ASSERT_EQ(zip_fread(f, data.data(), st.size), static_cast<zip_int64_t>(st.size));
        zip_fclose(f);
        const fs::path out = dir / st.name;
        fs::create_directories(out.parent_path());
        std::ofstream(out, std::ios::binary) << data;
    }
    zip_close(z);
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The FMI functions a Co-Simulation host calls, from the unzipped binary.
struct Binary {
    void* handle = nullptr;
    decltype(&fmi2Instantiate) instantiate = nullptr;
    decltype(&fmi2FreeInstance) freeInstance = nullptr;
    decltype(&fmi2SetupExperiment) setupExperiment = nullptr;
    decltype(&fmi2EnterInitializationMode) enterInit = nullptr;
    decltype(&fmi2ExitInitializationMode) exitInit = nullptr;
    decltype(&fmi2Terminate) terminate = nullptr;
    decltype(&fmi2SetReal) setReal = nullptr;
    decltype(&fmi2GetReal) getReal = nullptr;
    decltype(&fmi2DoStep) doStep = nullptr;
    decltype(&fmi2GetVersion) version = nullptr;
    // Model Exchange
    decltype(&fmi2SetTime) setTime = nullptr;
    decltype(&fmi2SetContinuousStates) setStates = nullptr;
    decltype(&fmi2GetContinuousStates) getStates = nullptr;
    decltype(&fmi2GetDerivatives) getDerivatives = nullptr;
    decltype(&fmi2GetEventIndicators) getEventIndicators = nullptr;
    decltype(&fmi2EnterEventMode) enterEventMode = nullptr;
    decltype(&fmi2NewDiscreteStates) newDiscreteStates = nullptr;
    decltype(&fmi2EnterContinuousTimeMode) enterContinuousTimeMode = nullptr;
    decltype(&fmi2CompletedIntegratorStep) completedIntegratorStep = nullptr;

    explicit Binary(const fs::path& so) {
        handle = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) return;
        auto sym = [&](auto& f, const char* name) {
            f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(dlsym(handle, name));
        };
        sym(instantiate, "fmi2Instantiate");
        sym(freeInstance, "fmi2FreeInstance");
        sym(setupExperiment, "fmi2SetupExperiment");
        sym(enterInit, "fmi2EnterInitializationMode");
        sym(exitInit, "fmi2ExitInitializationMode");
        sym(terminate, "fmi2Terminate");
        sym(setReal, "fmi2SetReal");
        sym(getReal, "fmi2GetReal");
        sym(doStep, "fmi2DoStep");
        sym(version, "fmi2GetVersion");
        sym(setTime, "fmi2SetTime");
        sym(setStates, "fmi2SetContinuousStates");
        sym(getStates, "fmi2GetContinuousStates");
        sym(getDerivatives, "fmi2GetDerivatives");
        sym(getEventIndicators, "fmi2GetEventIndicators");
        sym(enterEventMode, "fmi2EnterEventMode");
        sym(newDiscreteStates, "fmi2NewDiscreteStates");
        sym(enterContinuousTimeMode, "fmi2EnterContinuousTimeMode");
        sym(completedIntegratorStep, "fmi2CompletedIntegratorStep");
    }
    ~Binary() {
        if (handle) dlclose(handle);
    }
};

std::vector<std::string>& loggedErrors() {
    static std::vector<std::string> v;
    return v;
}
void logger(fmi2ComponentEnvironment, fmi2String, fmi2Status status, fmi2String, fmi2String message,
            ...) {
    char buffer[4096];
    va_list args;
    va_start(args, message);
    std::vsnprintf(buffer, sizeof buffer, message, args);
    va_end(args);
    if (status >= fmi2Error) loggedErrors().push_back(buffer);
}
const fmi2CallbackFunctions kCallbacks = {logger, nullptr, nullptr, nullptr, nullptr};

// An exported, unzipped FMU and what its model description says.
struct Fmu {
    fs::path dir;
    std::string xml, guid, identifier;
    std::map<std::string, fmi2ValueReference> vr;  // by name
    std::unique_ptr<Binary> binary;

    std::string resources() const { return "file://" + (dir / "resources").string(); }
    fmi2Component instantiate(const std::string& name = "bushing",
                              fmi2Type type = fmi2CoSimulation) const {
        return binary->instantiate(name.c_str(), type, guid.c_str(), resources().c_str(),
                                   &kCallbacks, fmi2False, fmi2False);
    }
};

Fmu exportFmu(const core::Design& d, const std::string& name,
              core::UnitSystem units = core::UnitSystem::MNS) {
    Fmu f;
    f.dir = freshDir(name);
    fmu::FmuOptions o;
    o.units = units;
    o.timestamp = "2026-12-24T00:00:00Z";
    const fs::path file = f.dir / (name + ".fmu");
    fmu::writeFmu(d, o, file.string());
    unzip(file, f.dir);
    f.xml = readFile(f.dir / "modelDescription.xml");
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.Parse(f.xml.c_str()), tinyxml2::XML_SUCCESS);
    const tinyxml2::XMLElement* root = doc.RootElement();
    f.guid = root->Attribute("guid");
    f.identifier = root->FirstChildElement("CoSimulation")->Attribute("modelIdentifier");
    for (const auto* v = root->FirstChildElement("ModelVariables")->FirstChildElement(); v;
         v = v->NextSiblingElement())
        f.vr[v->Attribute("name")] = v->UnsignedAttribute("valueReference");
    f.binary = std::make_unique<Binary>(f.dir / "binaries" / "linux64" / (f.identifier + ".so"));
    return f;
}

// A displacement history [mm] and its velocity [mm/s].
struct History {
    std::string name;
    std::function<double(double)> x, v;
};

History sineAboutPreload() {
    return {"sine about a 1 mm preload",
            [](double t) { return 1.0 + 0.8 * std::sin(2 * core::kPi * 5.0 * t); },
            [](double t) { return 0.8 * 2 * core::kPi * 5.0 * std::cos(2 * core::kPi * 5.0 * t); }};
}
History runInFromRest() {
    return {
        "run-in from rest", [](double t) { return 0.8 * std::sin(2 * core::kPi * 10.0 * t); },
        [](double t) { return 0.8 * 2 * core::kPi * 10.0 * std::cos(2 * core::kPi * 10.0 * t); }};
}
History broadband() {
    std::mt19937 g(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::array<double, 3>> tones;  // amplitude, frequency, phase
    for (int i = 0; i < 24; ++i)
        tones.push_back({0.08 * u(g), 0.5 + 59.5 * u(g), 2 * core::kPi * u(g)});
    return {"random broadband",
            [tones](double t) {
                double x = 0.0;
                for (const auto& [a, f, p] : tones) x += a * std::sin(2 * core::kPi * f * t + p);
                return x;
            },
            [tones](double t) {
                double v = 0.0;
                for (const auto& [a, f, p] : tones)
                    v += a * 2 * core::kPi * f * std::cos(2 * core::kPi * f * t + p);
                return v;
            }};
}

// The communication points: t += h as a host computes them, fixed or varying.
std::vector<double> times(bool varying, double end) {
    std::vector<double> t = {0.0};
    std::mt19937 g(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    while (t.back() < end) t.push_back(t.back() + (varying ? 2e-4 + 3.8e-3 * u(g) : 1e-3));
    return t;
}

// bushing-cli simulate on the same samples: the force [N] of `direction` at each time.
std::vector<double> cliForces(const core::Design& d, const std::string& direction,
                              const std::vector<double>& t, const std::vector<double>& xMm,
                              const fs::path& dir) {
    core::saveDesign(d, (dir / "design.json").string());
    {
        std::ofstream csv(dir / "disp.csv");
        // mm, or for rx, ry, rz degrees
        csv << "time [s]," << (direction[0] == 'r' ? "angle [deg]" : "displacement [mm]") << "\n";
        csv.precision(17);
        for (std::size_t i = 0; i < t.size(); ++i) csv << t[i] << "," << xMm[i] << "\n";
    }
    const std::string cmd =
        std::string(BUSHING_CLI_PATH) + " simulate " + (dir / "design.json").string() +
        " --direction " + direction + " --input " + (dir / "disp.csv").string() + " --out " +
        (dir / "force.csv").string() + " > " + (dir / "cli.log").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << readFile(dir / "cli.log");
    std::vector<double> f;
    std::ifstream in(dir / "force.csv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("time", 0) == 0) continue;
        f.push_back(std::stod(line.substr(line.rfind(',') + 1)));
    }
    return f;
}

struct Deviation {
    double worst = 0.0, peak = 0.0;
};

// Co-Simulation of direction x on `h`, the inputs of each communication point set before
// its fmi2DoStep and the outputs read after; against the CLI.
Deviation coSimulate(const Fmu& f, const core::Design& d, const History& h, bool varying,
                     double mmPerModelLength) {
    const std::vector<double> t = times(varying, 1.0);
    std::vector<double> x(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) x[i] = h.x(t[i]);
    const std::vector<double> ref = cliForces(d, "x", t, x, f.dir);
    EXPECT_EQ(ref.size(), t.size());

    fmi2Component c = f.instantiate();
    EXPECT_NE(c, nullptr);
    const fmi2ValueReference in[2] = {f.vr.at("dx"), f.vr.at("vx")}, out = f.vr.at("Fx");
    EXPECT_EQ(f.binary->setupExperiment(c, fmi2False, 0.0, t.front(), fmi2False, 0.0), fmi2OK);
    EXPECT_EQ(f.binary->enterInit(c), fmi2OK);
    fmi2Real u0[2] = {x[0] / mmPerModelLength, h.v(t[0]) / mmPerModelLength};
    EXPECT_EQ(f.binary->setReal(c, in, 2, u0), fmi2OK);
    EXPECT_EQ(f.binary->exitInit(c), fmi2OK);
    Deviation dev;
    for (std::size_t i = 0; i < t.size() && i < ref.size(); ++i) {
        if (i > 0) {
            EXPECT_EQ(f.binary->doStep(c, t[i - 1], t[i] - t[i - 1], fmi2True), fmi2OK);
            const fmi2Real u[2] = {x[i] / mmPerModelLength, h.v(t[i]) / mmPerModelLength};
            EXPECT_EQ(f.binary->setReal(c, in, 2, u), fmi2OK);
        }
        fmi2Real force = 0.0;
        EXPECT_EQ(f.binary->getReal(c, &out, 1, &force), fmi2OK);
        // the output is the FIELD's: restoring, -F of the designer's sign
        dev.worst = std::max(dev.worst, std::abs(-force - ref[i]));
        dev.peak = std::max(dev.peak, std::abs(ref[i]));
    }
    EXPECT_EQ(f.binary->terminate(c), fmi2OK);
    f.binary->freeInstance(c);
    return dev;
}

}  // namespace

TEST(FmuExport, ModelDescriptionFollowsTheSchemaRules) {
    const Fmu f = exportFmu(core::defaultDesign(), "rules");
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(f.xml.c_str()), tinyxml2::XML_SUCCESS);
    const auto* root = doc.RootElement();
    EXPECT_STREQ(root->Name(), "fmiModelDescription");
    EXPECT_STREQ(root->Attribute("fmiVersion"), "2.0");
    std::set<unsigned> refs;
    std::vector<const tinyxml2::XMLElement*> vars;
    std::set<std::size_t> outputs, calculated;
    std::map<std::size_t, std::size_t> derivatives;  // derivative index -> state index
    std::set<std::string> units;
    for (const auto* u = root->FirstChildElement("UnitDefinitions")->FirstChildElement("Unit"); u;
         u = u->NextSiblingElement("Unit"))
        units.insert(u->Attribute("name"));
    for (const auto* v = root->FirstChildElement("ModelVariables")->FirstChildElement(); v;
         v = v->NextSiblingElement()) {
        vars.push_back(v);
        const std::size_t index = vars.size();
        EXPECT_TRUE(refs.insert(v->UnsignedAttribute("valueReference")).second)
            << "value reference of " << v->Attribute("name") << " not unique";
        const std::string causality = v->Attribute("causality");
        const std::string variability = v->Attribute("variability");
        const char* initial = v->Attribute("initial");
        const auto* type = v->FirstChildElement();
        ASSERT_NE(type, nullptr);
        // FMI 2.0 table of causality x variability: input and output continuous here,
        // parameters fixed or tunable with initial exact and a start value
        if (causality == "input") {
            EXPECT_EQ(variability, "continuous");
            EXPECT_NE(type->Attribute("start"), nullptr) << "an input needs a start value";
        } else if (causality == "output") {
            EXPECT_EQ(variability, "continuous");
            EXPECT_EQ(type->Attribute("start"), nullptr);  // calculated: no start
            outputs.insert(index);
        } else if (causality == "local") {
            // Model Exchange's states and derivatives: continuous, calculated
            EXPECT_EQ(variability, "continuous");
            EXPECT_STREQ(initial, "calculated");
            EXPECT_EQ(type->Attribute("start"), nullptr);
            if (type->Attribute("derivative"))
                derivatives[index] = type->UnsignedAttribute("derivative");
        } else {
            EXPECT_EQ(causality, "parameter");
            EXPECT_TRUE(variability == "fixed" || variability == "tunable");
            EXPECT_STREQ(initial, "exact");
            EXPECT_NE(type->Attribute("start"), nullptr);
        }
        if (initial && std::string(initial) == "calculated") calculated.insert(index);
        if (const char* unit = type->Attribute("unit")) {
            EXPECT_TRUE(units.count(unit)) << unit << " is not in UnitDefinitions";
        }
    }
    const auto* ms = root->FirstChildElement("ModelStructure");
    std::set<std::size_t> listed, initialListed;
    for (const auto* u = ms->FirstChildElement("Outputs")->FirstChildElement("Unknown"); u;
         u = u->NextSiblingElement("Unknown")) {
        listed.insert(u->UnsignedAttribute("index"));
        std::istringstream deps(u->Attribute("dependencies"));
        for (std::size_t k; deps >> k;) {
            ASSERT_GE(k, 1u);
            ASSERT_LE(k, vars.size());
            // an input, or a state (a variable some derivative names)
            const std::string dep = vars[k - 1]->Attribute("causality");
            bool isState = false;
            for (const auto& [der, state] : derivatives) isState = isState || state == k;
            EXPECT_TRUE(dep == "input" || isState) << "output depends on " << k;
        }
    }
    EXPECT_EQ(listed, outputs) << "every output in Outputs, nothing else";
    for (const auto* u = ms->FirstChildElement("InitialUnknowns")->FirstChildElement("Unknown"); u;
         u = u->NextSiblingElement("Unknown"))
        initialListed.insert(u->UnsignedAttribute("index"));
    EXPECT_EQ(initialListed, calculated) << "every calculated variable in InitialUnknowns";
    // Model Exchange: every state's derivative in Derivatives, each naming a local state
    EXPECT_NE(root->FirstChildElement("ModelExchange"), nullptr);
    EXPECT_EQ(root->UnsignedAttribute("numberOfEventIndicators"), outputs.size());
    std::set<std::size_t> derivativeListed, expected;
    for (const auto& [der, state] : derivatives) {
        expected.insert(der);
        ASSERT_LE(state, vars.size());
        EXPECT_STREQ(vars[state - 1]->Attribute("causality"), "local");
    }
    EXPECT_FALSE(derivatives.empty());
    for (const auto* u = ms->FirstChildElement("Derivatives")->FirstChildElement("Unknown"); u;
         u = u->NextSiblingElement("Unknown"))
        derivativeListed.insert(u->UnsignedAttribute("index"));
    EXPECT_EQ(derivativeListed, expected);
    // the files of the FMU
    for (const char* p :
         {"resources/design.json", "resources/model.txt", "documentation/index.html"})
        EXPECT_TRUE(fs::exists(f.dir / p)) << p;
    EXPECT_EQ(core::designToJson(
                  core::parseDesign(readFile(f.dir / "resources/design.json"), "design.json")),
              core::designToJson(core::defaultDesign()));
}

class FmuCoSimulation : public ::testing::TestWithParam<std::tuple<int, bool>> {};

// The binaries are looked for beside the running program's installation first
// (bin/../lib/.../bushing-designer/fmu/linux64), then in the build tree; without one the
// export names every path it looked at and writes nothing.
TEST(FmuBinaries, AreLookedForInTheInstallationThenTheBuildTree) {
    const std::vector<std::string> paths = fmu::FmuOptions::linux64SearchPaths();
    ASSERT_EQ(paths.size(), 2u);
    const fs::path exe = fs::read_symlink("/proc/self/exe");
    EXPECT_EQ(paths[0].rfind(exe.parent_path().parent_path().string() + "/", 0), 0u) << paths[0];
    EXPECT_NE(paths[0].find("/bushing-designer/fmu/linux64/bushing_fmu.so"), std::string::npos)
        << paths[0];
    EXPECT_TRUE(fs::is_regular_file(paths[1])) << paths[1];        // the build's own
    EXPECT_EQ(fmu::FmuOptions::defaultLinux64Binary(), paths[1]);  // nothing installed here
}

TEST(FmuBinaries, AMissingBinaryIsRefusedNamingThePathsSearched) {
    const fs::path dir = freshDir("missing");
    fmu::FmuOptions o;
    o.linux64Binary.clear();  // as defaultLinux64Binary() where neither path has one
    const fs::path file = dir / "missing.fmu";
    try {
        fmu::writeFmu(core::defaultDesign(), o, file.string());
        FAIL() << "written without a binary";
    } catch (const core::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("linux64 binary"), std::string::npos) << what;
        for (const std::string& p : fmu::FmuOptions::linux64SearchPaths())
            EXPECT_NE(what.find(p), std::string::npos) << what;
    }
    EXPECT_FALSE(fs::exists(file));
}

TEST_P(FmuCoSimulation, FollowsTheCliSimulationOfTheSameHistory) {
    const auto [which, varying] = GetParam();
    const History h = which == 0 ? sineAboutPreload() : which == 1 ? runInFromRest() : broadband();
    const core::Design d = core::defaultDesign();
    const Fmu f = exportFmu(d, "cs" + std::to_string(which) + (varying ? "v" : "f"));
    ASSERT_NE(f.binary->handle, nullptr) << dlerror();
    const Deviation dev = coSimulate(f, d, h, varying, 1000.0);  // SI: m
    EXPECT_LT(dev.worst, 1e-3 * dev.peak)
        << h.name << (varying ? ", varying" : ", fixed") << " steps: worst " << dev.worst
        << " N of peak " << dev.peak;
    std::printf("%s, %s steps: worst deviation %.3g of peak %.1f N\n", h.name.c_str(),
                varying ? "varying" : "fixed", dev.worst / dev.peak, dev.peak);
}

std::string historyCaseName(const ::testing::TestParamInfo<std::tuple<int, bool>>& info) {
    static const char* const kNames[3] = {"SineAboutPreload", "RunInFromRest", "Broadband"};
    return std::string(kNames[std::get<0>(info.param)]) +
           (std::get<1>(info.param) ? "_VaryingSteps" : "_FixedSteps");
}

INSTANTIATE_TEST_SUITE_P(Histories, FmuCoSimulation,
                         ::testing::Combine(::testing::Values(0, 1, 2), ::testing::Bool()),
                         historyCaseName);

TEST(FmuCoSimulation, MillimetreUnitsGiveTheSameForces) {
    const core::Design d = core::defaultDesign();
    const Fmu f = exportFmu(d, "mm", core::UnitSystem::MmNS);
    const Deviation dev = coSimulate(f, d, sineAboutPreload(), true, 1.0);
    EXPECT_LT(dev.worst, 1e-3 * dev.peak);
}

// Elastic curve kinds (issue 24): a table (preloaded, scaled per side) and an asymmetric
// polynomial travel in resources/model.txt (format 2) and simulate as the CLI does; the
// table's side scales are the FMU's parameters.
TEST(FmuCoSimulation, TableAndAsymmetricCurvesFollowTheCli) {
    core::Design table;
    table.name = "table";
    core::DirectionDesign x = core::defaultDesign().directions.at(core::Direction::X);
    x.elastic.kind = core::ElasticKind::Table;
    x.elastic.table = {{-6.0, -2900.0}, {-4.0, -1500.0}, {-2.5, -820.0}, {-1.0, -300.0},
                       {0.0, 40.0},     {0.8, 420.0},    {2.0, 1150.0},  {3.0, 2050.0},
                       {4.0, 3600.0},   {5.0, 6400.0}};
    x.elastic.scalePos = 1.1;
    x.elastic.scaleNeg = 0.9;
    table.directions[core::Direction::X] = x;
    core::Design asym = table;
    asym.name = "asymmetric";
    core::DirectionDesign& a = asym.directions.at(core::Direction::X);
    a.elastic.kind = core::ElasticKind::PolynomialAsymmetric;
    a.elastic.x1NegMm = 1.5;
    a.elastic.c2NegNPerMm3 = 60.0;
    a.elastic.kmaxNegNPerMm = 1800.0;
    for (const core::Design* d : {&table, &asym}) {
        SCOPED_TRACE(d->name);
        const Fmu f = exportFmu(*d, "kinds_" + d->name);
        ASSERT_NE(f.binary->handle, nullptr) << dlerror();
        const std::string model = readFile(f.dir / "resources/model.txt");
        EXPECT_NE(model.find("bushing-fmu-model 2\n"), std::string::npos);
        EXPECT_NE(
            model.find("elastic-kind " + std::string(core::elasticKindName(
                                             d->directions.at(core::Direction::X).elastic.kind))),
            std::string::npos);
        const Deviation dev = coSimulate(f, *d, sineAboutPreload(), true, 1000.0);
        EXPECT_LT(dev.worst, 1e-3 * dev.peak) << "worst " << dev.worst << " N of " << dev.peak;
        std::printf("%s curve: worst deviation %.3g of peak %.1f N\n", d->name.c_str(),
                    dev.worst / dev.peak, dev.peak);
    }
}

TEST(FmuCoSimulation, ACalibrationParameterActsAsTheSameChangeInTheDesign) {
    core::Design changed = core::defaultDesign();
    changed.directions.at(core::Direction::X).calibration.kDynNPerMm *= 1.2;
    const Fmu f = exportFmu(core::defaultDesign(), "parameter");
    const History h = sineAboutPreload();
    const std::vector<double> t = times(false, 0.5);
    std::vector<double> x(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) x[i] = h.x(t[i]);
    const std::vector<double> ref = cliForces(changed, "x", t, x, f.dir);

    fmi2Component c = f.instantiate();
    ASSERT_NE(c, nullptr);
    const fmi2ValueReference k = f.vr.at("x.calibration.k_dyn");
    fmi2Real kDyn = 0.0;
    ASSERT_EQ(f.binary->getReal(c, &k, 1, &kDyn), fmi2OK);
    EXPECT_EQ(kDyn, core::defaultDesign().directions.at(core::Direction::X).calibration.kDynNPerMm);
    kDyn *= 1.2;
    f.binary->setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    f.binary->enterInit(c);
    ASSERT_EQ(f.binary->setReal(c, &k, 1, &kDyn), fmi2OK);
    ASSERT_EQ(f.binary->exitInit(c), fmi2OK);
    const fmi2ValueReference in[2] = {f.vr.at("dx"), f.vr.at("vx")}, out = f.vr.at("Fx");
    double worst = 0.0, peak = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (i > 0) f.binary->doStep(c, t[i - 1], t[i] - t[i - 1], fmi2True);
        const fmi2Real u[2] = {x[i] / 1000.0, h.v(t[i]) / 1000.0};
        f.binary->setReal(c, in, 2, u);
        fmi2Real force = 0.0;
        f.binary->getReal(c, &out, 1, &force);
        worst = std::max(worst, std::abs(-force - ref[i]));
        peak = std::max(peak, std::abs(ref[i]));
    }
    EXPECT_LT(worst, 1e-3 * peak);
    // fixed: not settable once initialised
    EXPECT_EQ(f.binary->setReal(c, &k, 1, &kDyn), fmi2Error);
    f.binary->terminate(c);
    f.binary->freeInstance(c);
}

TEST(FmuCoSimulation, AnInvalidParameterFailsInitialisationWithTheValidityMessage) {
    const Fmu f = exportFmu(core::defaultDesign(), "invalid");
    fmi2Component c = f.instantiate();
    ASSERT_NE(c, nullptr);
    const fmi2ValueReference k = f.vr.at("x.calibration.k_dyn");
    const fmi2Real tooSoft = 10.0;  // below K_qs: no valid calibration
    f.binary->enterInit(c);
    ASSERT_EQ(f.binary->setReal(c, &k, 1, &tooSoft), fmi2OK);
    loggedErrors().clear();
    EXPECT_EQ(f.binary->exitInit(c), fmi2Error);
    ASSERT_FALSE(loggedErrors().empty());
    EXPECT_NE(loggedErrors().front().find("calibration.k_dyn"), std::string::npos)
        << loggedErrors().front();
    f.binary->freeInstance(c);
}

TEST(FmuCoSimulation, AWrongGuidIsRefused) {
    const Fmu f = exportFmu(core::defaultDesign(), "guid");
    loggedErrors().clear();
    EXPECT_EQ(f.binary->instantiate("x", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}",
                                    f.resources().c_str(), &kCallbacks, fmi2False, fmi2False),
              nullptr);
    EXPECT_FALSE(loggedErrors().empty());
}

TEST(FmuCoSimulation, TwoInstancesInOneProcessAndManyInstantiations) {
    const Fmu f = exportFmu(core::defaultDesign(), "instances");
    const fmi2ValueReference in[2] = {f.vr.at("dx"), f.vr.at("vx")}, out = f.vr.at("Fx");
    fmi2Component a = f.instantiate("a"), b = f.instantiate("b");
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    for (fmi2Component c : {a, b}) {
        f.binary->setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
        f.binary->enterInit(c);
        ASSERT_EQ(f.binary->exitInit(c), fmi2OK);
    }
    // a runs a sine, b stays at rest: neither sees the other's state
    double fa = 0.0, fb = 0.0;
    for (int i = 0; i <= 200; ++i) {
        const double t = i * 1e-3;
        if (i > 0) {
            f.binary->doStep(a, t - 1e-3, 1e-3, fmi2True);
            f.binary->doStep(b, t - 1e-3, 1e-3, fmi2True);
        }
        const fmi2Real u[2] = {1e-3 * std::sin(2 * core::kPi * 5 * t), 0.0}, rest[2] = {0.0, 0.0};
        f.binary->setReal(a, in, 2, u);
        f.binary->setReal(b, in, 2, rest);
        f.binary->getReal(a, &out, 1, &fa);
        f.binary->getReal(b, &out, 1, &fb);
    }
    EXPECT_NE(fa, 0.0);
    EXPECT_NEAR(fb, 0.0, 1.0);
    f.binary->freeInstance(a);
    f.binary->freeInstance(b);
    for (int i = 0; i < 10000; ++i) {
        fmi2Component c = f.instantiate();
        ASSERT_NE(c, nullptr);
        f.binary->terminate(c);
        f.binary->freeInstance(c);
    }
}

// Six modelled directions at once (translational and rotational, every type): each output
// follows the CLI's simulation of its own direction.
TEST(FmuCoSimulation, SixDirectionsFollowTheCliEachOnItsOwnHistory) {
    const core::Design d = test::sixDirectionDesign();
    const Fmu f = exportFmu(d, "six");
    ASSERT_NE(f.binary->handle, nullptr) << dlerror();
    const std::vector<double> t = times(true, 0.6);
    const char* const names[6] = {"x", "y", "z", "rx", "ry", "rz"};
    const char* const disp[6] = {"dx", "dy", "dz", "ax", "ay", "az"};
    const char* const velo[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    const char* const outs[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
    // direction k: a sine of its own frequency about its own offset (mm or deg)
    auto xk = [](int k, double tt) {
        return 0.2 * k + 0.6 * std::sin(2 * core::kPi * (3.0 + 2 * k) * tt);
    };
    auto vk = [](int k, double tt) {
        return 0.6 * 2 * core::kPi * (3.0 + 2 * k) * std::cos(2 * core::kPi * (3.0 + 2 * k) * tt);
    };
    std::vector<std::vector<double>> ref(6);
    for (int k = 0; k < 6; ++k) {
        std::vector<double> xs(t.size());
        for (std::size_t i = 0; i < t.size(); ++i) xs[i] = xk(k, t[i]);
        ref[k] = cliForces(d, names[k], t, xs, f.dir);
        ASSERT_EQ(ref[k].size(), t.size());
    }
    fmi2Component c = f.instantiate();
    ASSERT_NE(c, nullptr);
    f.binary->setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    f.binary->enterInit(c);
    ASSERT_EQ(f.binary->exitInit(c), fmi2OK);
    std::vector<double> worst(6, 0.0), peak(6, 0.0);
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (i > 0) {
            ASSERT_EQ(f.binary->doStep(c, t[i - 1], t[i] - t[i - 1], fmi2True), fmi2OK);
        }
        for (int k = 0; k < 6; ++k) {
            // SI: m and m/s; rotations in rad
            const double scale = k < 3 ? 1e-3 : core::kPi / 180.0;
            const fmi2ValueReference in[2] = {f.vr.at(disp[k]), f.vr.at(velo[k])};
            const fmi2Real u[2] = {xk(k, t[i]) * scale, vk(k, t[i]) * scale};
            ASSERT_EQ(f.binary->setReal(c, in, 2, u), fmi2OK);
        }
        for (int k = 0; k < 6; ++k) {
            const fmi2ValueReference out = f.vr.at(outs[k]);
            fmi2Real force = 0.0;
            ASSERT_EQ(f.binary->getReal(c, &out, 1, &force), fmi2OK);
            // torques: N.m out of the FMU, N*mm from the CLI
            const double cli = k < 3 ? ref[k][i] : ref[k][i] * 1e-3;
            worst[k] = std::max(worst[k], std::abs(-force - cli));
            peak[k] = std::max(peak[k], std::abs(cli));
        }
    }
    for (int k = 0; k < 6; ++k) {
        EXPECT_LT(worst[k], 1e-3 * peak[k])
            << names[k] << ": worst " << worst[k] << " of peak " << peak[k];
        std::printf("%s: worst deviation %.3g of peak %.4g\n", names[k], worst[k] / peak[k],
                    peak[k]);
    }
    f.binary->terminate(c);
    f.binary->freeInstance(c);
}

#if defined(BUSHING_HAVE_CVODE)
// ---- Model Exchange under SUNDIALS CVODE (BDF, rtol 1e-8, dense Newton), the event
// indicators (the velocities) as CVODE's root functions ----
namespace {

// One driven input pair: displacement and velocity value references, the history (mm or
// deg) and the factor to the FMU's units (SI: m or rad).
struct Drive {
    fmi2ValueReference x, v;
    History h;
    double scale;
};

struct MeRun {
    const Fmu* f;
    fmi2Component c;
    std::vector<Drive> drives;
    int nx = 0, nz = 0;
};

// the FMU at (t, y): time, inputs (SI: m, m/s) and states set
void setAt(MeRun& r, double t, N_Vector y) {
    r.f->binary->setTime(r.c, t);
    for (const Drive& d : r.drives) {
        const fmi2ValueReference vr[2] = {d.x, d.v};
        const fmi2Real u[2] = {d.h.x(t) * d.scale, d.h.v(t) * d.scale};
        r.f->binary->setReal(r.c, vr, 2, u);
    }
    r.f->binary->setStates(r.c, N_VGetArrayPointer(y), static_cast<size_t>(r.nx));
}

int rhs(double t, N_Vector y, N_Vector ydot, void* data) {
    MeRun& r = *static_cast<MeRun*>(data);
    setAt(r, t, y);
    return r.f->binary->getDerivatives(r.c, N_VGetArrayPointer(ydot), static_cast<size_t>(r.nx)) ==
                   fmi2OK
               ? 0
               : -1;
}

int roots(double t, N_Vector y, double* g, void* data) {
    MeRun& r = *static_cast<MeRun*>(data);
    setAt(r, t, y);
    return r.f->binary->getEventIndicators(r.c, g, static_cast<size_t>(r.nz)) == fmi2OK ? 0 : -1;
}

struct MeResult {
    Deviation dev;
    long steps = 0, events = 0;
};

// Model Exchange of the drives' directions under CVODE; each output against the CLI's
// simulation of its direction (`outputs`: the output names, `directions`: the CLI's names,
// `forceScale`: CLI units to the FMU's).
std::vector<MeResult> modelExchange(const Fmu& f, const core::Design& d,
                                    const std::vector<Drive>& drives,
                                    const std::vector<std::string>& outputs,
                                    const std::vector<std::string>& directions,
                                    const std::vector<double>& forceScale, double end) {
    // the CLI on a fine grid (its steps are exact for x linear over 50 us), compared every ms
    const double hCli = 5e-5;
    std::vector<double> t;
    for (int k = 0; k * hCli <= end + 1e-12; ++k) t.push_back(k * hCli);
    std::vector<std::vector<double>> ref;
    for (std::size_t j = 0; j < drives.size(); ++j) {
        std::vector<double> x;
        for (double tt : t) x.push_back(drives[j].h.x(tt));
        ref.push_back(cliForces(d, directions[j], t, x, f.dir));
        EXPECT_EQ(ref.back().size(), t.size());
        if (ref.back().size() != t.size()) return {};
    }
    std::vector<MeResult> res(drives.size());

    MeRun r{&f, f.instantiate("me", fmi2ModelExchange), drives};
    EXPECT_NE(r.c, nullptr);
    tinyxml2::XMLDocument doc;
    doc.Parse(f.xml.c_str());
    r.nz = static_cast<int>(doc.RootElement()->UnsignedAttribute("numberOfEventIndicators"));
    // the states: one per Unknown of Derivatives
    for (const auto* u = doc.RootElement()
                             ->FirstChildElement("ModelStructure")
                             ->FirstChildElement("Derivatives")
                             ->FirstChildElement("Unknown");
         u; u = u->NextSiblingElement("Unknown"))
        ++r.nx;
    f.binary->setupExperiment(r.c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    f.binary->enterInit(r.c);
    for (const Drive& dr : drives) {
        const fmi2ValueReference vr[2] = {dr.x, dr.v};
        const fmi2Real u0[2] = {dr.h.x(0.0) * dr.scale, dr.h.v(0.0) * dr.scale};
        f.binary->setReal(r.c, vr, 2, u0);
    }
    loggedErrors().clear();
    EXPECT_EQ(f.binary->exitInit(r.c), fmi2OK)
        << (loggedErrors().empty() ? "" : loggedErrors().back());
    fmi2EventInfo info{};
    f.binary->newDiscreteStates(r.c, &info);
    f.binary->enterContinuousTimeMode(r.c);

    SUNContext ctx;
    SUNContext_Create(nullptr, &ctx);
    N_Vector y = N_VNew_Serial(r.nx, ctx);
    f.binary->getStates(r.c, N_VGetArrayPointer(y), static_cast<size_t>(r.nx));
    void* mem = CVodeCreate(CV_BDF, ctx);
    CVodeInit(mem, rhs, 0.0, y);
    CVodeSStolerances(mem, 1e-8, 1e-8);
    CVodeSetUserData(mem, &r);
    CVodeSetMaxNumSteps(mem, 100000);
    CVodeSetMaxStep(mem, 1e-3);
    SUNMatrix a = SUNDenseMatrix(r.nx, r.nx, ctx);
    SUNLinearSolver ls = SUNLinSol_Dense(y, a, ctx);
    CVodeSetLinearSolver(mem, ls, a);
    CVodeRootInit(mem, r.nz, roots);
    long events = 0;
    const std::size_t every = 20;  // 1 ms
    for (std::size_t i = 0; i < t.size(); i += every) {
        double tr = t[i];
        if (i > 0) {
            int flag = CVode(mem, t[i], y, &tr, CV_NORMAL);
            while (flag == CV_ROOT_RETURN) {
                // an event: a velocity zero; the friction memory takes it
                setAt(r, tr, y);
                f.binary->enterEventMode(r.c);
                f.binary->newDiscreteStates(r.c, &info);
                f.binary->enterContinuousTimeMode(r.c);
                ++events;
                flag = CVode(mem, t[i], y, &tr, CV_NORMAL);
            }
            EXPECT_EQ(flag, CV_SUCCESS) << "at t = " << t[i];
            if (flag != CV_SUCCESS) break;
        }
        setAt(r, t[i], y);
        fmi2Boolean enter = fmi2False, stop = fmi2False;
        f.binary->completedIntegratorStep(r.c, fmi2True, &enter, &stop);
        for (std::size_t j = 0; j < drives.size(); ++j) {
            const fmi2ValueReference out = f.vr.at(outputs[j]);
            fmi2Real force = 0.0;
            f.binary->getReal(r.c, &out, 1, &force);
            const double cli = ref[j][i] * forceScale[j];
            res[j].dev.worst = std::max(res[j].dev.worst, std::abs(-force - cli));
            res[j].dev.peak = std::max(res[j].dev.peak, std::abs(cli));
        }
    }
    long steps = 0;
    CVodeGetNumSteps(mem, &steps);
    for (MeResult& m : res) {
        m.steps = steps;
        m.events = events;
    }
    CVodeFree(&mem);
    SUNLinSolFree(ls);
    SUNMatDestroy(a);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    f.binary->terminate(r.c);
    f.binary->freeInstance(r.c);
    return res;
}

}  // namespace

class FmuModelExchange : public ::testing::TestWithParam<int> {};

TEST_P(FmuModelExchange, UnderCvodeFollowsTheCliSimulation) {
    const int which = GetParam();
    const History h = which == 0 ? sineAboutPreload() : which == 1 ? runInFromRest() : broadband();
    const core::Design d = core::defaultDesign();
    const Fmu f = exportFmu(d, "me" + std::to_string(which));
    ASSERT_NE(f.binary->handle, nullptr) << dlerror();
    const std::vector<MeResult> rs =
        modelExchange(f, d, {{f.vr.at("dx"), f.vr.at("vx"), h, 1e-3}}, {"Fx"}, {"x"}, {1.0}, 0.5);
    ASSERT_EQ(rs.size(), 1u);
    const MeResult& r = rs.front();
    EXPECT_LT(r.dev.worst, 1e-3 * r.dev.peak)
        << h.name << ": worst " << r.dev.worst << " N of peak " << r.dev.peak;
    EXPECT_GT(r.events, 0);
    std::printf(
        "Model Exchange, %s: worst deviation %.3g of peak %.1f N (%ld CVODE steps, %ld "
        "events)\n",
        h.name.c_str(), r.dev.worst / r.dev.peak, r.dev.peak, r.steps, r.events);
}

INSTANTIATE_TEST_SUITE_P(Histories, FmuModelExchange, ::testing::Values(0, 1, 2));
#endif

#if defined(BUSHING_HAVE_CVODE)
// Six directions under CVODE: the hydro fluid column's states, the linear damper, the
// fractional law's branches and the rotational directions.
TEST(FmuModelExchange, SixDirectionsUnderCvodeFollowTheCli) {
    const core::Design d = test::sixDirectionDesign();
    const Fmu f = exportFmu(d, "mesix");
    ASSERT_NE(f.binary->handle, nullptr) << dlerror();
    const char* const names[6] = {"x", "y", "z", "rx", "ry", "rz"};
    const char* const disp[6] = {"dx", "dy", "dz", "ax", "ay", "az"};
    const char* const velo[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    const char* const outs[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
    std::vector<Drive> drives;
    std::vector<std::string> outputs, directions;
    std::vector<double> forceScale;
    for (int k = 0; k < 6; ++k) {
        const double hz = 3.0 + 2 * k, offset = 0.2 * k;
        History h{
            names[k], [=](double t) { return offset + 0.6 * std::sin(2 * core::kPi * hz * t); },
            [=](double t) { return 0.6 * 2 * core::kPi * hz * std::cos(2 * core::kPi * hz * t); }};
        drives.push_back({f.vr.at(disp[k]), f.vr.at(velo[k]), h, k < 3 ? 1e-3 : core::kPi / 180.0});
        outputs.push_back(outs[k]);
        directions.push_back(names[k]);
        forceScale.push_back(k < 3 ? 1.0 : 1e-3);  // N*mm -> N.m
    }
    const std::vector<MeResult> rs =
        modelExchange(f, d, drives, outputs, directions, forceScale, 0.4);
    ASSERT_EQ(rs.size(), 6u);
    for (int k = 0; k < 6; ++k) {
        EXPECT_LT(rs[k].dev.worst, 1e-3 * rs[k].dev.peak)
            << names[k] << ": worst " << rs[k].dev.worst << " of peak " << rs[k].dev.peak;
        std::printf("Model Exchange, six directions, %s: worst deviation %.3g of peak %.4g\n",
                    names[k], rs[k].dev.worst / rs[k].dev.peak, rs[k].dev.peak);
    }
}
#endif
