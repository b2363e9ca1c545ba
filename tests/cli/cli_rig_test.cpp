// bushing-cli export --format adams-rig: the pair of files as a user gets them, read back
// with the project's dataset reader, and the refusals (exit 2, previous files kept).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "bushing/core/design/design.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/measured/csv.hpp"
#include "cli_test_support.hpp"

namespace fs = std::filesystem;
using namespace bushing::test::cli_support;

namespace {

std::string rigDesign() {
    static const std::string p = [] {
        const fs::path d = dir() / "rig-default.json";
        std::ofstream(d) << cli("new").out;
        return d.string();
    }();
    return p;
}

}  // namespace

TEST(CliRig, WritesTheDatasetAndTheCommandFile) {
    const fs::path base = dir() / "rig-x";
    CliRun r = cli("export " + rigDesign() + " --format adams-rig --amplitude 1 --frequency 10 " +
                   "--field-id 7 --out " + base.string());
    ASSERT_EQ(r.code, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(\(adams-rig, x, (\d+) cycles\))")))
        << r.out;
    const int cycles = std::stoi(m[1]);
    const auto ds =
        bushing::core::parseAdmDataset(slurp(base.string() + ".adm"), base.string() + ".adm");
    EXPECT_EQ(ds.statements.back().name, "END");
    int fields = 0;
    for (const auto& st : ds.statements)
        if (st.name == "FIELD") {
            EXPECT_EQ(st.id, 7 + fields++);
        }
    EXPECT_EQ(fields, 6);  // every modelled direction of the default design
    const std::string acf = slurp(base.string() + ".acf");
    EXPECT_EQ(acf.rfind("FILE/MODEL=rig-x.adm, OUTPUT_PREFIX=rig-x\n", 0), 0u) << acf;
    EXPECT_NE(acf.find("SIMULATE/TRANSIENT, END=" + bushing::core::formatNumber(cycles / 10.0) +
                       ", STEPS=" + std::to_string(cycles * bushing::core::kRigStepsPerCycle)),
              std::string::npos)
        << acf;

    // --out BASE.adm names the pair too; rotational direction, metres, cycles asked
    r = cli("export " + rigDesign() +
            " --format adams-rig --direction rz --amplitude 0.5 --frequency 4 --cycles 3 " +
            "--units m-N-s --out " + (dir() / "rig-rz.adm").string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("(adams-rig, rz, 3 cycles)"), std::string::npos) << r.out;
    const std::string adm = slurp(dir() / "rig-rz.adm");
    EXPECT_NE(adm.find("LENGTH = METER"), std::string::npos);
    EXPECT_NE(adm.find("FUNCTION = 0.5*DTOR*SIN(2*PI*4*TIME)"), std::string::npos);
    EXPECT_NE(slurp(dir() / "rig-rz.acf").find("END=0.75, STEPS=600"), std::string::npos);
}

TEST(CliRig, RefusalsExitTwoAndKeepThePreviousFiles) {
    struct Bad {
        std::string args, message;
    };
    const std::string out = " --out " + (dir() / "never").string();
    for (const Bad& b : {
             Bad{"--amplitude 1 --frequency 10 --out -", "writes two files"},
             Bad{"--amplitude 0 --frequency 10" + out, "--amplitude: must be positive"},
             Bad{"--amplitude 1 --frequency 10 --cycles 0" + out, "--cycles"},
             Bad{"--amplitude 1 --frequency 10 --direction q" + out, "unknown direction 'q'"},
             Bad{"--amplitude 1 --frequency 10 --i-marker 3 --j-marker 3" + out, "markers"},
         }) {
        const CliRun r = cli("export " + rigDesign() + " --format adams-rig " + b.args);
        EXPECT_EQ(r.code, 2) << b.args;
        EXPECT_NE(r.err.find(b.message), std::string::npos) << b.args << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir() / "never.adm"));
    EXPECT_FALSE(fs::exists(dir() / "never.acf"));
    // the rig's options are refused by the other formats rather than ignored
    CliRun r = cli("export " + rigDesign() + " --format adams-field --amplitude 1 --out -");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--amplitude applies to --format adams-rig"), std::string::npos);

    // the .acf cannot be written: the previous .adm is kept
    const fs::path base = dir() / "kept";
    std::ofstream(base.string() + ".adm") << "previous\n";
    fs::create_directories(base.string() + ".acf");
    r = cli("export " + rigDesign() + " --format adams-rig --amplitude 1 --frequency 10 --out " +
            base.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("kept.acf"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(base.string() + ".adm"), "previous\n");
}

// Without --amplitude and --frequency the rig drives the loop runin takes by default: the
// direction's reference loop (its amplitude and characteristic frequency), either left out
// on its own.
TEST(CliRig, LeftOutAmplitudeAndFrequencyAreTheReferenceLoopOfRunIn) {
    for (const std::string name : {"x", "rz"}) {
        const CliRun runin = cli("runin " + rigDesign() + " --direction " + name + " --json");
        ASSERT_EQ(runin.code, 0) << runin.err;
        const auto j = nlohmann::json::parse(runin.out);
        const double x0 = j["amplitude"].get<double>(), f = j["frequency_hz"].get<double>();
        ASSERT_GT(x0, 0.0);
        ASSERT_GT(f, 0.0);
        const fs::path base = dir() / ("rig-default-" + name);
        CliRun r = cli("export " + rigDesign() + " --format adams-rig --direction " + name +
                       " --out " + base.string());
        ASSERT_EQ(r.code, 0) << r.err;
        const bushing::core::Design d = bushing::core::loadDesign(rigDesign());
        const auto direction = *bushing::core::directionFromName(name);
        const int cycles = bushing::core::rigSteadyCycles(d, direction, x0, f);
        EXPECT_NE(r.out.find("(adams-rig, " + name + ", " + std::to_string(cycles) + " cycles)"),
                  std::string::npos)
            << r.out;
        EXPECT_NE(r.out.find("reference loop"), std::string::npos) << r.out;
        // the same pair as with the reference loop written out
        const fs::path given = dir() / ("rig-given-" + name);
        r = cli("export " + rigDesign() + " --format adams-rig --direction " + name +
                " --amplitude " + bushing::core::formatNumber(x0) + " --frequency " +
                bushing::core::formatNumber(f) + " --out " + given.string());
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_EQ(r.out.find("reference loop"), std::string::npos) << r.out;
        const auto body = [](const std::string& text, const std::string& file) {
            std::string s = text;  // the names of the pair differ
            for (auto p = s.find(file); p != std::string::npos; p = s.find(file))
                s.erase(p, file.size());
            return s;
        };
        // the motion statement: FUNCTION = X0*SIN(2*PI*F*TIME) (rotational: X0*DTOR*...)
        const auto motion = [](const std::string& adm) {
            const auto p = adm.find("*SIN(2*PI*");
            return p == std::string::npos ? std::string() : adm.substr(adm.rfind('=', p), 40);
        };
        EXPECT_EQ(body(slurp(base.string() + ".acf"), base.filename().string()),
                  body(slurp(given.string() + ".acf"), given.filename().string()));
        EXPECT_FALSE(motion(slurp(base.string() + ".adm")).empty());
        EXPECT_EQ(motion(slurp(base.string() + ".adm")), motion(slurp(given.string() + ".adm")));
        // one left out: the given one kept, the other the reference loop's
        r = cli("export " + rigDesign() + " --format adams-rig --direction " + name +
                " --frequency 4 --cycles 2 --out " + (dir() / "rig-half").string());
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_NE(r.out.find("x0 = " + bushing::core::formatNumber(x0)), std::string::npos)
            << r.out;
        EXPECT_EQ(r.out.find("f = "), std::string::npos) << r.out;
    }
}

TEST(CliRig, HelpNamesTheRig) {
    const CliRun r = cli("export --help");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("adams-rig"), std::string::npos);
    EXPECT_NE(r.out.find("--cycles N"), std::string::npos);
}

// --layout array: the par-lists in ARRAY statements, for adams-field and adams-rig only.
TEST(CliRig, LayoutArrayPutsTheParListsInArrays) {
    CliRun r = cli("export " + rigDesign() + " --format adams-field --layout array --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("ARRAY/1, IC, SIZE = 20\n, NUMBERS = 1, 1, 1, 1, 1, 600,"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(", FUNCTION = USER(0, 1)\\\n"), std::string::npos);
    const fs::path base = dir() / "rig-array";
    r = cli("export " + rigDesign() +
            " --format adams-rig --layout array --amplitude 1 --frequency 10 --out " +
            base.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NO_THROW(bushing::core::parseAdmDataset(slurp(base.string() + ".adm"), "rig.adm"));
    r = cli("export " + rigDesign() + " --format adams-field --layout list --out -");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--layout: expected user or array"), std::string::npos);
    r = cli("export " + rigDesign() + " --format adams-bus --layout array --out -");
    EXPECT_EQ(r.code, 2);
}

// A table curve (issue 24) through the CLI: adams-field writes the SPLINE and the ARRAY
// (forced: the list is longer than USER takes) even with --layout user; adams-bus and
// adams-rig take it.
TEST(CliRig, TableCurveExportsToFieldSplineBusAndRig) {
    const fs::path design = dir() / "rig-table.json";
    {
        bushing::core::Design d = bushing::core::defaultDesign();
        bushing::core::ElasticParameters& e = d.directions.at(bushing::core::Direction::X).elastic;
        e.kind = bushing::core::ElasticKind::Table;
        e.table = {{-4.0, -3000.0}, {-1.0, -620.0}, {0.0, 0.0}, {1.0, 610.0}, {4.0, 3300.0}};
        std::ofstream(design) << bushing::core::designToJson(d);
    }
    CliRun r = cli("export " + design.string() + " --format adams-field --layout user --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("\nSPLINE/1\n, X = "), std::string::npos);
    EXPECT_NE(r.out.find("\nARRAY/1, IC, SIZE = 35\n, NUMBERS = 2, 1, 1, 1, 1,"), std::string::npos)
        << r.out;
    // y is the same as x (the default design's): its own SPLINE; z is a symmetric
    // polynomial, layout 1 in USER as before
    EXPECT_NE(r.out.find("\nSPLINE/2\n, X = "), std::string::npos);
    EXPECT_NE(r.out.find("\nFIELD/3\n, I = 1\n, J = 2\n, FUNCTION = USER(1, 1, 1, 3,"),
              std::string::npos);
    r = cli("export " + design.string() + " --format adams-bus --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("$ elastic table of 5 points"), std::string::npos);
    const fs::path base = dir() / "rig-table";
    r = cli("export " + design.string() +
            " --format adams-rig --amplitude 1 --frequency 10 --out " + base.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(base.string() + ".adm").find("\nSPLINE/"), std::string::npos);
}
