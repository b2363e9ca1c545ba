// Design file: round trip, defaults, and errors that name the key path or line.
#include "bushing/core/design/design.hpp"

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bushing/core/support/atomic_file.hpp"
#include "test_support.hpp"

using namespace bushing::core;
namespace fs = std::filesystem;

namespace {
std::string errorOf(const std::string& text) {
    try {
        parseDesign(text, "d.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const std::string kMinimal =
    R"({"format": "bushing-design", "version": 1, "directions": {"x": {}}})";

std::string withCalibration(const std::string& inner) {
    return R"({"format": "bushing-design", "version": 1, "directions": {"x": {"calibration": {)" +
           inner + "}}}}";
}

fs::path tempDir() {
    fs::path p = fs::temp_directory_path() / ("bushing-design-test-" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
}
}  // namespace

TEST(DesignFile, RoundTripKeepsEveryInput) {
    Design d = test::designWith(test::defaultRubber());
    DirectionDesign& x = d.directions.at(Direction::X);
    x.routine = Routine::Kmax;
    x.calibration.kQsNPerMm = 912.345678901234;
    x.calibration.phaseDynDeg = 9.87654321;
    x.elastic.c2NPerMm3 = 0.1 + 0.2;  // not exactly representable in short decimal
    x.viscousBranches = 20;
    d.directions[Direction::Y] = x;
    d.name = "round \"trip\" ü";
    const Design r = parseDesign(designToJson(d), "mem");
    EXPECT_EQ(r.name, d.name);
    ASSERT_EQ(r.directions.size(), 2u);
    const DirectionDesign& y = r.directions.at(Direction::X);
    EXPECT_EQ(y.routine, Routine::Kmax);
    EXPECT_EQ(y.calibration.kQsNPerMm, x.calibration.kQsNPerMm);
    EXPECT_EQ(y.calibration.phaseDynDeg, x.calibration.phaseDynDeg);
    EXPECT_EQ(y.elastic.c2NPerMm3, x.elastic.c2NPerMm3);
    EXPECT_EQ(y.viscousBranches, 20);
    EXPECT_EQ(designToJson(r), designToJson(d));
}

// A user's comments survive a load and a save, where they were and as they were written
// (a string, or any other JSON value).
TEST(DesignFile, CommentsAreKeptThroughASave) {
    const std::string text = R"({"format": "bushing-design", "version": 1, "name": "c",
        "comment": "supplier data of 2026-11",
        "directions": {"x": {"comment": ["rig A", 2], "calibration": {"k_qs": 900}},
                       "y": {"same_as": "x", "comment": "radial symmetry"}}})";
    const Design d = parseDesign(text, "comments.json");
    const std::string saved = designToJson(d);
    const auto j = nlohmann::json::parse(saved);
    EXPECT_EQ(j["comment"], "supplier data of 2026-11");
    EXPECT_EQ(j["directions"]["x"]["comment"], nlohmann::json::parse(R"(["rig A", 2])"));
    EXPECT_EQ(j["directions"]["y"]["comment"], "radial symmetry");
    EXPECT_EQ(designToJson(parseDesign(saved, "again.json")), saved);
}

// The defaults as the README's design-file table documents them (numbers written here, not
// read from the struct the reader fills from).
TEST(DesignFile, MissingOptionalKeysTakeTheDocumentedDefaults) {
    const Design d = parseDesign(kMinimal, "mem");
    const DirectionDesign& x = d.directions.at(Direction::X);
    EXPECT_EQ(x.routine, Routine::Exact);
    const CalibrationInputs& c = x.calibration;
    EXPECT_EQ(c.frequencyHz, 15.0);
    EXPECT_EQ(c.qsFrequencyHz, 0.03);
    EXPECT_EQ(c.amplitudeMm, 0.5);
    EXPECT_EQ(c.kQsNPerMm, 900.0);
    EXPECT_EQ(c.phaseQsDeg, 4.0);
    EXPECT_EQ(c.kDynNPerMm, 1100.0);
    EXPECT_EQ(c.phaseDynDeg, 9.0);
    EXPECT_EQ(c.ffmaxN, 680.0);
    EXPECT_EQ(c.kmaxFrictionNPerMm, 1010.0);
    EXPECT_EQ(x.elastic.kNPerMm, 600.0);
    EXPECT_EQ(x.elastic.x1Mm, 1.0);
    EXPECT_EQ(x.elastic.x2Mm, 2.5);
    EXPECT_EQ(x.elastic.c1NPerMm3, 20.0);
    EXPECT_EQ(x.elastic.c2NPerMm3, 150.0);
    EXPECT_EQ(x.elastic.kmaxNPerMm, 3000.0);
    EXPECT_EQ(x.viscousBranches, 16);
    EXPECT_TRUE(calibrate(x).ok());  // "a plausible bushing that passes every check"
}

TEST(DesignFile, BuiltInDefaultEqualsResourceFileAndStructDefaults) {
    std::ifstream in(std::string(BUSHING_SOURCE_DIR) + "/resources/default_design.json");
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), defaultDesignJson());
    // a file with no optional keys means the same bushing as the default file
    const DirectionDesign fromFile = defaultDesign().directions.at(Direction::X);
    const DirectionDesign fromStruct;
    EXPECT_EQ(designToJson(test::designWith(fromFile)), designToJson(test::designWith(fromStruct)));
}

struct Bad {
    const char* name;
    std::string text;
    const char* mustContain;
};

void PrintTo(const Bad& b, std::ostream* os) {
    *os << b.name;
}

class BadFiles : public ::testing::TestWithParam<Bad> {};

TEST_P(BadFiles, ErrorNamesWhereAndWhat) {
    const std::string e = errorOf(GetParam().text);
    EXPECT_NE(e.find(GetParam().mustContain), std::string::npos) << "message: " << e;
    EXPECT_EQ(e.rfind("d.json", 0), 0u) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadFiles,
    ::testing::Values(
        Bad{"syntax", "{\n  \"format\": \"bushing-design\",\n  \"version\": 1,,\n}", "d.json:3:"},
        Bad{"empty", "", "empty"}, Bad{"not_object", "[1, 2]", "must be a JSON object"},
        Bad{"unknown_key", withCalibration(R"("k_qss": 900)"),
            "directions.x.calibration.k_qss: unknown key"},
        Bad{"wrong_type", withCalibration(R"("k_qs": "900")"),
            "directions.x.calibration.k_qs: must be a number"},
        Bad{"negative", withCalibration(R"("k_qs": -900)"),
            "directions.x.calibration.k_qs: must be positive"},
        Bad{"phase_range", withCalibration(R"("phase_dyn_deg": 120)"),
            "directions.x.calibration.phase_dyn_deg"},
        Bad{"huge", withCalibration(R"("amplitude": 1e999)"),
            "d.json:1:94: invalid JSON: number out of range"},
        Bad{"duplicate", withCalibration(R"("k_qs": 900, "k_qs": 950)"),
            "directions.x.calibration.k_qs: duplicate key"},
        Bad{"format", R"({"format": "other", "version": 1, "directions": {"x": {}}})", "format"},
        Bad{"version", R"({"format": "bushing-design", "version": 3, "directions": {"x": {}}})",
            "version 3"},
        Bad{"no_directions", R"({"format": "bushing-design", "version": 1})",
            "directions: missing"},
        Bad{"bad_direction",
            R"({"format": "bushing-design", "version": 1, "directions": {"w": {}}})",
            "directions.w: unknown key"},
        Bad{"routine",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {"routine": "magic"}}})",
            "directions.x.routine"},
        Bad{"type",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {"type": "magnetic"}}})",
            "directions.x.type"},
        Bad{"hydro_block",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {"type": "hydro"}}})",
            "directions.x.hydro: missing"},
        Bad{"linear_both",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {"type": "linear", "linear": {"k": 1, "c": 1, "loss_angle_deg": 3}}}})",
            "directions.x.linear: give either"},
        Bad{"same_as_missing",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {}, "y": {"same_as": "z"}}})",
            "directions.y.same_as"},
        Bad{"same_as_not_a_direction",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {}, "y": {"same_as": "q"}}})",
            "directions.y.same_as: 'q' is not a direction"},
        Bad{"same_as_itself",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {}, "y": {"same_as": "y"}}})",
            "directions.y.same_as: a direction cannot be the same as itself"},
        Bad{"same_as_kind",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {}, "rx": {"same_as": "x"}}})",
            "differ in kind"},
        Bad{"same_as_extra",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {}, "y": {"same_as": "x", "routine": "kmax"}}})",
            "directions.y.routine"},
        Bad{"branches",
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {"viscous": {"branches": 2.5}}}})",
            "directions.x.viscous.branches"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(DesignFile, LoadReportsMissingFileDirectoryAndBinary) {
    const fs::path dir = tempDir();
    EXPECT_THROW(loadDesign((dir / "nope.json").string()), InputError);
    EXPECT_THROW(loadDesign(dir.string()), InputError);
    std::ofstream((dir / "bin.json").string(), std::ios::binary) << std::string("{\0\x01", 3);
    try {
        loadDesign((dir / "bin.json").string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("binary"), std::string::npos);
    }
    fs::remove_all(dir);
}

TEST(DesignFile, SaveIsAtomicAndNeverDestroysThePreviousFile) {
    const fs::path dir = tempDir() / "save";
    fs::create_directories(dir);
    const std::string path = (dir / "b.json").string();
    Design d = defaultDesign();
    saveDesign(d, path);
    d.name = "second";
    saveDesign(d, path);
    EXPECT_EQ(loadDesign(path).name, "second");
    // read-only folder: the save fails with a message and the previous file survives
    if (::geteuid() != 0) {
        ::chmod(dir.c_str(), 0555);
        d.name = "third";
        EXPECT_THROW(saveDesign(d, path), InputError);
        ::chmod(dir.c_str(), 0755);
        EXPECT_EQ(loadDesign(path).name, "second");
    }
    // a path that is a directory is refused
    EXPECT_THROW(saveDesign(d, dir.string()), InputError);
    // a missing folder is refused and leaves nothing behind
    EXPECT_THROW(saveDesign(d, (dir / "no" / "b.json").string()), InputError);
    int files = 0;
    for (auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1);
    fs::remove_all(dir.parent_path());
}

TEST(DesignFile, MeasuredDataReferencesRoundTripAndResolve) {
    Design d = defaultDesign();
    Design::MeasuredReference m;
    m.path = "data/rig.csv";
    m.mapping.force = "Kraft";
    m.visible = false;
    d.measured.push_back(m);
    const Design r = parseDesign(designToJson(d), "mem");
    ASSERT_EQ(r.measured.size(), 1u);
    EXPECT_EQ(r.measured[0].path, "data/rig.csv");
    EXPECT_EQ(r.measured[0].mapping.force, "Kraft");
    EXPECT_FALSE(r.measured[0].visible);
    EXPECT_EQ(resolveMeasuredPath("/home/a/designs/b.json", "data/rig.csv"),
              "/home/a/designs/data/rig.csv");
    EXPECT_EQ(resolveMeasuredPath("/home/a/designs/b.json", "/abs/rig.csv"), "/abs/rig.csv");
    EXPECT_NE(
        errorOf(
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {}}, "measured": [{"visible": true}]})")
            .find("measured[0].path"),
        std::string::npos);
    EXPECT_NE(
        errorOf(
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {}}, "measured": [{"path": "a.csv", "mapping": {"speed": "v"}}]})")
            .find("measured[0].mapping.speed"),
        std::string::npos);
}
