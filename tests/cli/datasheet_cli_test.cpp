// bushing-cli datasheet: the sheet the designer's File > Export Datasheet writes (drawn by
// the UI library offscreen; tests/ui/datasheet_test.cpp reads its pages), read back with
// pdftotext: the same bytes for the same date, measured files, usage errors with exit 2,
// and no file left behind where the output cannot be written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "cli_test_support.hpp"
#include "pdf_text.hpp"

namespace fs = std::filesystem;
using namespace bushing::test::cli_support;
namespace pdf = bushing::test::pdf;

namespace {

const std::string kDate = "2026-12-18T22:50:00Z";

std::string writeFile(const std::string& name, const std::string& text) {
    const fs::path p = dir() / name;
    std::ofstream(p) << text;
    return p.string();
}

std::string defaultDesignFile() {
    static const std::string p = writeFile("datasheet_default.json", cli("new").out);
    return p;
}

std::string examplePath(const std::string& name) {
    return std::string(BUSHING_SOURCE_DIR) + "/resources/examples/" + name;
}

bool has(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(CliDatasheet, WritesTheSheetOfTheDesign) {
    const std::string design = defaultDesignFile();
    const fs::path out = dir() / "sheet.pdf";
    fs::remove(out);
    const CliRun r = cli("datasheet " + design + " --out " + out.string() + " --date " + kDate);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "wrote " + out.string())) << r.out;
    const std::string bytes = slurp(out);
    EXPECT_EQ(bytes.rfind("%PDF-1.4", 0), 0u);
    EXPECT_EQ(pdf::pageCount(out.string()), 2);
    const std::vector<std::string> lines = pdf::lines(pdf::text(out.string()));
    EXPECT_TRUE(pdf::hasLine(lines, "Front lower control arm bushing (default)"));
    EXPECT_TRUE(has(pdf::text(out.string()), "design file " + design));
    EXPECT_TRUE(pdf::hasLine(lines, "Plots of direction x = y, rubber, routine exact"));
    EXPECT_TRUE(pdf::hasLine(
        lines, "! exported " + kDate + "; units mm-N-s (length mm, force N, torque N*mm,"));
    // the same date: the same file
    ASSERT_EQ(cli("datasheet " + design + " --out " + out.string() + " --date " + kDate).code, 0);
    EXPECT_EQ(slurp(out), bytes);
}

TEST(CliDatasheet, MeasuredFilesGiveTheDeviationTableOfTheDirection) {
    const fs::path out = dir() / "sheet_measured.pdf";
    const std::string loops = examplePath("synthetic_loops.csv");
    const CliRun r = cli("datasheet " + defaultDesignFile() + " --measured " + loops + " --out " +
                         out.string() + " --date " + kDate);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> lines = pdf::lines(pdf::text(out.string()));
    EXPECT_TRUE(pdf::hasLine(lines, "Measured data: deviation of the model, direction x"));
    EXPECT_TRUE(pdf::hasLine(lines, "Files: " + loops));
    EXPECT_TRUE(pdf::hasLine(lines, "average per amplitude (thesis Table 6.1 style):"));
}

TEST(CliDatasheet, PlotsTheDirectionAsked) {
    const fs::path out = dir() / "sheet_z.pdf";
    const CliRun r = cli("datasheet " + defaultDesignFile() + " --direction z --out " +
                         out.string() + " --date " + kDate);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "plots of direction z"));
    EXPECT_TRUE(has(pdf::text(out.string()), "Plots of direction z, rubber, routine exact"));
}

struct UsageCase {
    const char* name;
    std::string args;
    std::string message;
};

class CliDatasheetUsage : public ::testing::TestWithParam<UsageCase> {};

// "@D" in the arguments stands for the default design's file.
TEST_P(CliDatasheetUsage, IsRefusedWithExit2AndAMessage) {
    std::string args = GetParam().args;
    for (auto p = args.find("@D"); p != std::string::npos; p = args.find("@D"))
        args.replace(p, 2, defaultDesignFile());
    const CliRun r = cli("datasheet " + args);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(has(r.err, GetParam().message)) << r.err;
    EXPECT_TRUE(has(r.err, "bushing-cli: ")) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliDatasheetUsage,
    ::testing::Values(
        UsageCase{"NoDesign", "--out x.pdf", "missing DESIGN file"},
        UsageCase{"NoOut", "@D", "missing --out FILE.pdf"},
        UsageCase{"OutToStdout", "@D --out -", "missing --out FILE.pdf"},
        UsageCase{"TwoDesigns", "@D @D --out x.pdf", "measured files follow --measured"},
        UsageCase{"MeasuredWithoutFiles", "@D --measured --out x.pdf",
                  "--measured needs at least one FILE"},
        UsageCase{"UnknownDirection", "@D --direction w --out x.pdf", "unknown direction 'w'"},
        UsageCase{"UnknownOption", "@D --colour red --out x.pdf", "unknown option '--colour'"},
        UsageCase{"MissingDesignFile", "/nonexistent/design.json --out x.pdf",
                  "/nonexistent/design.json"},
        UsageCase{"UnreadableMeasured", "@D --measured /nonexistent/rig.csv --out x.pdf",
                  "/nonexistent/rig.csv"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(CliDatasheet, UnwritablePathLeavesNoFileAndSaysWhere) {
    const fs::path folder = dir() / "no-such-folder";
    fs::remove_all(folder);
    const fs::path out = folder / "sheet.pdf";
    const CliRun r = cli("datasheet " + defaultDesignFile() + " --out " + out.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, out.string())) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(folder));
    // a folder where the file should be: refused, the folder stays a folder
    const CliRun d = cli("datasheet " + defaultDesignFile() + " --out " + dir().string());
    EXPECT_EQ(d.code, 2);
    EXPECT_TRUE(fs::is_directory(dir()));
}

TEST(CliDatasheet, FailedRunKeepsAnExistingFile) {
    const std::string out = writeFile("keep.pdf", "previous\n");
    const CliRun r =
        cli("datasheet " + defaultDesignFile() + " --measured " +
            writeFile("broken.csv", "time_s,displacement,force\n0,nan,1\n") + " --out " + out);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(slurp(out), "previous\n");
}

TEST(CliDatasheet, DesignWithErrorsIsWrittenWithExit1) {
    const std::string design = writeFile(
        "datasheet_bad.json",
        R"({"format":"bushing-design","version":1,"name":"bad","directions":{"x":{"calibration":{"k_dyn":800}}}})");
    const fs::path out = dir() / "sheet_bad.pdf";
    fs::remove(out);
    const CliRun r = cli("datasheet " + design + " --out " + out.string() + " --date " + kDate);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_TRUE(has(r.out, "the design has errors")) << r.out;
    EXPECT_TRUE(has(pdf::text(out.string()), "Not exported: the design has errors"));
}

TEST(CliDatasheet, HasItsOwnHelp) {
    const CliRun r = cli("datasheet --help");
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(
        has(r.out, "Usage: bushing-cli datasheet DESIGN [--measured FILE...] --out FILE.pdf"));
    EXPECT_TRUE(has(cli("--help").out, "  datasheet "));
}

}  // namespace
