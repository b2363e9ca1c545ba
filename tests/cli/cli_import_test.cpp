// bushing-cli on testing-machine exports: --columns and --header-line read a rig file whose
// channel names say nothing, the same as the core's ImportOptions (the import dialog's
// mapping) on the same file; an ambiguous header is refused naming both columns and the
// option; a record with repeated time stamps compares and fits and says how many rows it
// merged.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/measured/measured.hpp"
#include "cli_test_support.hpp"

using namespace bushing::test::cli_support;
using namespace bushing::core;

namespace {

// A time series' mapping: time, displacement, force.
ColumnMapping loopColumns(const char* time, const char* displacement, const char* force) {
    ColumnMapping m;
    m.time = time;
    m.displacement = displacement;
    m.force = force;
    return m;
}

std::string write(const std::string& name, const std::string& text) {
    const auto p = dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

std::string design() {
    static const std::string p = write("import_design.json", cli("new").out);
    return p;
}

// One test of `bushing-cli synthesize --kind loops` (1 mm, 15 Hz) as rows "t,x,F".
const std::vector<std::vector<std::string>>& loopRows() {
    static const std::vector<std::vector<std::string>> rows = [] {
        const std::string file = (dir() / "import_synthetic.csv").string();
        EXPECT_EQ(cli("synthesize " + design() + " --kind loops --out " + file).code, 0);
        std::vector<std::vector<std::string>> out;
        std::istringstream in(slurp(file));
        for (std::string line; std::getline(in, line);) {
            if (line.rfind("x0=1mm_f=15Hz,", 0) != 0) continue;
            std::vector<std::string> cells;
            std::istringstream cs(line);
            for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
            out.push_back({cells[1], cells[2], cells[3]});
        }
        return out;
    }();
    return rows;
}

// The loop under `header`, its columns in the order `order` (indices into t, x, F; one may
// come twice).
std::string rigFile(const std::string& name, const std::string& header,
                    std::vector<int> order = {0, 1, 2}, const std::string& before = "") {
    std::string text = before + header + "\n";
    for (const auto& r : loopRows()) {
        for (std::size_t i = 0; i < order.size(); ++i)
            text += (i == 0 ? "" : ",") + r[static_cast<std::size_t>(order[i])];
        text += "\n";
    }
    return write(name, text);
}

double measuredKDyn(const std::string& json) {
    return nlohmann::json::parse(json).at("rows").at(0).at("k_dyn_measured").get<double>();
}

}  // namespace

// The "done when": a header that names nothing, force and displacement swapped.
TEST(CliImport, FitReadsAHeaderThatNamesNothingByColumnNumbers) {
    const std::string file = rigFile("channels.csv", "Ch1,Ch2,Ch3", {0, 2, 1});
    CliRun r = cli("fit " + file + " --columns time=1,displacement=3,force=2");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("f = 15.00"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("RMS force error"), std::string::npos) << r.out;
    // without the mapping: refused, the option named
    r = cli("fit " + file);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("channels.csv:1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--columns"), std::string::npos) << r.err;
}

// --columns by number and by name read what ImportOptions::mapping reads on the same file.
TEST(CliImport, ColumnsOptionReadsAsTheCoreMapping) {
    struct Case {
        std::string header, columns;
        ColumnMapping mapping;
    };
    const std::vector<Case> cases = {
        {"Ch1,Ch2,Ch3", "time=1,displacement=3,force=2", loopColumns("#1", "#3", "#2")},
        {"Time [s],Channel A,Channel B", "'displacement=Channel B,force=Channel A'",
         loopColumns("", "Channel B", "Channel A")},
        {"Zeit [s],Kanal 1,Kanal 2", "'force=Kanal 1,displacement=3'",
         loopColumns("", "#3", "Kanal 1")},
    };
    for (const Case& c : cases) {
        const std::string file = rigFile("mapped.csv", c.header, {0, 2, 1});
        const CliRun r = cli("compare " + design() + " " + file + " --json --columns " + c.columns);
        ASSERT_EQ(r.code, 0) << c.header << ": " << r.err;
        ImportOptions o;
        o.mapping = c.mapping;
        const MeasuredData d = importMeasuredFile(file, o);
        const DeviationTable t =
            compareWithMeasured(loadDesign(design()).directions.at(Direction::X), {d});
        EXPECT_DOUBLE_EQ(measuredKDyn(r.out), t.rows.at(0).measuredKDynNPerMm) << c.header;
    }
}

// --header-line picks the header below lines a header search would take for one.
TEST(CliImport, HeaderLineOptionReadsAsTheCoreHeaderLine) {
    const std::string file =
        rigFile("late_header.csv", "Ch1,Ch2,Ch3", {0, 1, 2}, "Rig,MTS 831,Channel map\n");
    const CliRun r = cli("compare " + design() + " " + file +
                         " --json --header-line 2 --columns time=1,displacement=2,force=3");
    ASSERT_EQ(r.code, 0) << r.err;
    ImportOptions o;
    o.headerLine = 2;
    o.mapping = loopColumns("#1", "#2", "#3");
    const DeviationTable t = compareWithMeasured(loadDesign(design()).directions.at(Direction::X),
                                                 {importMeasuredFile(file, o)});
    EXPECT_DOUBLE_EQ(measuredKDyn(r.out), t.rows.at(0).measuredKDynNPerMm);
}

TEST(CliImport, AnAmbiguousHeaderIsRefusedNamingBothColumnsAndTheOption) {
    const std::string file =
        rigFile("two_positions.csv",
                "Time [s],Position Command [mm],Position Feedback [mm],Force [N]", {0, 1, 1, 2});
    const CliRun r = cli("compare " + design() + " " + file);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("two_positions.csv:1:2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'Position Command [mm]' (column 2)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'Position Feedback [mm]' (column 3)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--columns displacement=\"Position Feedback\""), std::string::npos)
        << r.err;
}

struct BadColumns {
    const char* name;
    const char* options;
    const char* says;
};
class CliImportRefusals : public ::testing::TestWithParam<BadColumns> {};
TEST_P(CliImportRefusals, ExitTwoWithTheReason) {
    const std::string file = rigFile("refusals.csv", "Ch1,Ch2,Ch3");
    const CliRun r = cli("compare " + design() + " " + file + " " + GetParam().options);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(GetParam().says), std::string::npos) << r.err;
}
INSTANTIATE_TEST_SUITE_P(
    Cases, CliImportRefusals,
    ::testing::Values(
        BadColumns{"unknown_role", "--columns tiem=1", "unknown role 'tiem'"},
        BadColumns{"no_value", "--columns time=", "time= names no column"},
        BadColumns{"no_equals", "--columns time", "expected ROLE=NAME or ROLE=NUMBER"},
        BadColumns{"twice", "--columns time=1,time=2", "time given twice"},
        BadColumns{"column_zero", "--columns time=0", "columns count from 1"},
        BadColumns{"beyond", "--columns time=1,displacement=9,force=3",
                   "refusals.csv:1: #9: the mapping names column 9 for displacement, but the "
                   "header has 3 columns"},
        BadColumns{"one_column_twice", "--columns time=1,displacement=1,force=3",
                   "for both time and displacement"},
        BadColumns{"no_such_name", "--columns time=1,displacement=Stroke,force=3",
                   "no such column"},
        BadColumns{"header_line_zero", "--header-line 0", "--header-line: must lie between"},
        BadColumns{"header_line_beyond", "--header-line 99999",
                   "the header line is beyond the file's end"}),
    [](const auto& p) { return std::string(p.param.name); });

// A compression test's turning points (each sample at a local extreme of displacement)
// logged twice, the force relaxing between the rows (-161.44 to -159.64 N in the issue's
// record): compare and fit read the merged record and say how many rows they merged.
TEST(CliImport, RepeatedTimeStampsCompareAndFitAndAreCounted) {
    std::string text = "Time [s],Stroke [mm],Load [N]\n";
    int repeated = 0;
    const auto& rows = loopRows();
    const auto x = [&](std::size_t k) { return std::stod(rows[k][1]); };
    for (std::size_t k = 0; k < rows.size(); ++k) {
        text += rows[k][0] + "," + rows[k][1] + "," + rows[k][2] + "\n";
        const bool turn =
            k > 0 && k + 1 < rows.size() &&
            ((x(k) >= x(k - 1) && x(k) > x(k + 1)) || (x(k) <= x(k - 1) && x(k) < x(k + 1)));
        if (!turn) continue;
        text += rows[k][0] + "," + rows[k][1] + "," +
                std::to_string(std::stod(rows[k][2]) * (159.64 / 161.44)) + "\n";
        ++repeated;
    }
    ASSERT_GT(repeated, 4);
    const std::string file = write("utm_turning_points.csv", text);
    const std::string said = std::to_string(repeated) + " rows with the time stamp";
    CliRun r = cli("compare " + design() + " " + file);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(said), std::string::npos) << r.out;
    r = cli("fit " + file);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(said), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("RMS force error"), std::string::npos) << r.out;
}

// simulate --input and datasheet --measured take the same options.
TEST(CliImport, SimulateAndDatasheetTakeTheOptions) {
    std::string history = "Ch1,Ch2\n";
    for (const auto& r : loopRows()) history += r[0] + "," + r[1] + "\n";
    const std::string in = write("history_channels.csv", history);
    CliRun r =
        cli("simulate " + design() + " --input " + in + " --columns time=1,displacement=2 --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("time [s],displacement [mm],force [N]"), std::string::npos);
    r = cli("simulate " + design() + " --input " + in);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--columns time="), std::string::npos) << r.err;
#ifdef BUSHING_CLI_DATASHEET  // drawn by the UI library (a build without it has none)
    const std::string file = rigFile("sheet_channels.csv", "Ch1,Ch2,Ch3", {0, 2, 1});
    const std::string pdf = (dir() / "import_sheet.pdf").string();
    r = cli("datasheet " + design() + " --measured " + file + " --out " + pdf +
            " --date 2026-01-01 --columns time=1,displacement=3,force=2");
    EXPECT_EQ(r.code, 0) << r.err;
#endif
    for (const char* command : {"compare", "fit", "simulate", "datasheet"}) {
        r = cli(std::string(command) + " --help");
        EXPECT_NE(r.out.find("--columns"), std::string::npos) << command;
        EXPECT_NE(r.out.find("--header-line"), std::string::npos) << command;
    }
}
