// Measured-data import: CSV dialects, bad files, detection of the excitation and the
// steady cycles from the signal, and the deviation table.
#include "bushing/core/measured/measured.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "bushing/core/measured/csv.hpp"
#include "bushing/core/measured/synthetic.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;
using bushing::core::test::relNear;

namespace {

// A sine test from the default model, with optional run-in and noise, as CSV text.
std::string sineCsv(double a, double f, int runIn, int steady, double noise,
                    const std::string& header = "time_s,displacement_mm,force_n", char delim = ',',
                    double timeScale = 1.0, double dispScale = 1.0, double forceScale = 1.0) {
    SyntheticLoopSpec s;
    s.amplitudesMm = {a};
    s.frequenciesHz = {f};
    s.runInCycles = runIn;
    s.steadyCycles = steady;
    s.noise = noise;
    const MeasuredData d = importMeasured(synthesizeLoopCsv(test::defaultRubber(), s), "synth");
    const MeasuredLoop& l = d.loops.at(0);
    std::string out = "# rig export\n" + header + "\n";
    for (std::size_t k = 0; k < l.timeS.size(); ++k) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%.12g%c%.12g%c%.12g\n", l.timeS[k] * timeScale, delim,
                      l.displacementMm[k] * dispScale, delim, l.forceN[k] * forceScale);
        out += buf;
    }
    return out;
}

}  // namespace

TEST(MeasuredImport, DetectsFrequencyAmplitudeAndRunInWithTwoPercentNoise) {
    for (auto [a, f] : {std::pair{0.5, 15.0}, std::pair{1.5, 0.03}, std::pair{0.2, 5.0}}) {
        SyntheticLoopSpec s;
        s.amplitudesMm = {a};
        s.frequenciesHz = {f};
        s.runInCycles = 2;
        s.steadyCycles = 4;
        s.noise = 0.02;
        const MeasuredData d =
            importMeasured(synthesizeLoopCsv(test::defaultRubber(), s), "noisy.csv");
        ASSERT_EQ(d.loops.size(), 1u);
        const MeasuredLoop& l = d.loops[0];
        EXPECT_TRUE(relNear(l.frequencyHz, f, 0.01)) << l.frequencyHz;
        EXPECT_TRUE(relNear(l.amplitudeMm, a, 0.02)) << l.amplitudeMm;
        EXPECT_GE(l.skippedCycles, 1) << "run-in not skipped";
        EXPECT_LE(l.totalCycles - l.skippedCycles, 4);
        EXPECT_GE(l.totalCycles - l.skippedCycles, 2);
        EXPECT_EQ(l.shape, LoopShape::Sine);
        // the analysed stiffness is the model's at (a, f)
        const Model m(calibrate(test::defaultRubber()).parameters);
        const auto k = m.equivalentStiffnessNPerMm(hzToRadPerS(f), a);
        EXPECT_TRUE(relNear(l.harmonic.kDynNPerMm, std::abs(k), 0.02));
        EXPECT_NEAR(l.harmonic.lossAngleDeg, lossAngleDeg(k), 1.0);
    }
}

TEST(MeasuredImport, DialectsAndUnitsGiveTheSameTest) {
    const MeasuredData base = importMeasured(sineCsv(0.5, 15.0, 1, 3, 0.0), "a.csv");
    struct Dialect {
        std::string text;
    };
    const std::string semicolonComma = [&] {
        std::string s =
            sineCsv(0.5, 15.0, 1, 3, 0.0, "Time [ms];Disp (m);Force [kN]", ';', 1000.0, 1e-3, 1e-3);
        // decimal commas in the data rows only
        std::string out;
        bool header = true;
        for (char c : s) {
            if (c == '\n') header = false;
            out += (!header && c == '.') ? ',' : c;
        }
        return "\xEF\xBB\xBF" + out;
    }();
    const std::string tabs = sineCsv(0.5, 15.0, 1, 3, 0.0, "t\tx\tF", '\t');
    for (const std::string& text : {semicolonComma, tabs}) {
        const MeasuredData d = importMeasured(text, "b.csv");
        ASSERT_EQ(d.loops.size(), 1u);
        EXPECT_TRUE(
            relNear(d.loops[0].harmonic.kDynNPerMm, base.loops[0].harmonic.kDynNPerMm, 1e-6));
        EXPECT_TRUE(relNear(d.loops[0].frequencyHz, 15.0, 1e-3));
        EXPECT_TRUE(relNear(d.loops[0].amplitudeMm, 0.5, 1e-3));
    }
}

TEST(MeasuredImport, SeveralTestsInOneFileByTestColumn) {
    SyntheticLoopSpec s;  // 3 amplitudes x 2 frequencies
    const MeasuredData d = importMeasured(synthesizeLoopCsv(test::defaultRubber(), s), "six.csv");
    ASSERT_EQ(d.loops.size(), 6u);
    EXPECT_NE(d.loops[0].name.find("[x0=0.2mm_f=0.03Hz]"), std::string::npos) << d.loops[0].name;
}

// Rows of one test need not be contiguous: the six tests with their rows dealt out in turn
// read as the same six tests, sample for sample, in the order they first appear.
TEST(MeasuredImport, InterleavedTestsReadAsTheContiguousOnes) {
    const std::string text = synthesizeLoopCsv(test::defaultRubber(), SyntheticLoopSpec{});
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t nl = std::min(text.find('\n', at), text.size());
        lines.push_back(text.substr(at, nl - at));
        at = nl + 1;
    }
    std::size_t headerAt = 0;
    while (lines[headerAt].empty() || lines[headerAt][0] == '#') ++headerAt;
    std::size_t testColumn = 0;
    {
        const std::string& h = lines[headerAt];
        for (std::size_t at = 0, c = 0; at <= h.size(); ++c) {
            const std::size_t comma = std::min(h.find(',', at), h.size());
            if (h.substr(at, comma - at).rfind("test", 0) == 0) testColumn = c;
            at = comma + 1;
        }
    }
    const auto testOf = [&](const std::string& row) {
        std::size_t at = 0;
        for (std::size_t c = 0; c < testColumn; ++c) at = row.find(',', at) + 1;
        return row.substr(at, row.find(',', at) - at);
    };
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::string>> rows;
    for (std::size_t i = headerAt + 1; i < lines.size(); ++i) {
        if (lines[i].empty()) continue;
        const std::string id = testOf(lines[i]);
        if (!rows.count(id)) order.push_back(id);
        rows[id].push_back(lines[i]);
    }
    ASSERT_EQ(order.size(), 6u);
    std::string dealt;
    for (std::size_t i = 0; i <= headerAt; ++i) dealt += lines[i] + "\n";
    for (std::size_t k = 0;; ++k) {
        bool any = false;
        for (const std::string& id : order)
            if (k < rows[id].size()) {
                dealt += rows[id][k] + "\n";
                any = true;
            }
        if (!any) break;
    }
    const MeasuredData a = importMeasured(text, "six.csv"), b = importMeasured(dealt, "six.csv");
    ASSERT_EQ(a.loops.size(), 6u);
    ASSERT_EQ(b.loops.size(), 6u);
    for (std::size_t k = 0; k < 6; ++k) {
        EXPECT_EQ(a.loops[k].name, b.loops[k].name);
        EXPECT_EQ(a.loops[k].timeS, b.loops[k].timeS);
        EXPECT_EQ(a.loops[k].displacementMm, b.loops[k].displacementMm);
        EXPECT_EQ(a.loops[k].forceN, b.loops[k].forceN);
        EXPECT_EQ(a.loops[k].harmonic.kDynNPerMm, b.loops[k].harmonic.kDynNPerMm);
    }
}

TEST(MeasuredImport, ExplicitMappingAndMissingMappedColumn) {
    const std::string full = sineCsv(0.5, 15.0, 0, 2, 0.0);
    const std::string text =
        "a,b,c\n" + full.substr(full.find('\n', full.find('\n') + 1) + 1);  // new header
    ImportOptions o;
    o.mapping.time = "a";
    o.mapping.displacement = "b";
    o.mapping.force = "c";
    EXPECT_EQ(importMeasured(text, "m.csv", o).loops.size(), 1u);
    o.mapping.force = "load_cell";
    try {
        importMeasured(text, "m.csv", o);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("load_cell"), std::string::npos) << e.what();
    }
}

TEST(MeasuredImport, TriangleStaticTest) {
    const std::string csv =
        synthesizeTriangleCsv(test::defaultRubber(), 3.5, 10.0, 2, 5.0, 0.005, 3);
    const MeasuredData d = importMeasured(csv, "static.csv");
    ASSERT_EQ(d.loops.size(), 1u);
    const MeasuredLoop& l = d.loops[0];
    EXPECT_EQ(l.shape, LoopShape::Triangle);
    EXPECT_TRUE(relNear(l.amplitudeMm, 3.5, 0.02)) << l.amplitudeMm;
    EXPECT_TRUE(relNear(1.0 / l.frequencyHz, 4 * 3.5 / (10.0 / 60.0), 0.01));  // 84 s per cycle
    EXPECT_GT(l.secantStiffnessNPerMm, 0.0);
}

TEST(MeasuredImport, StiffnessTable) {
    const std::string csv =
        "# table\nFrequency [Hz],Amplitude [mm],Stiffness [kN/mm],Phase "
        "[rad]\n1,0.5,0.95,0.1\n15,0.5,1.1,0.157\n";
    const MeasuredData d = importMeasured(csv, "t.csv");
    ASSERT_EQ(d.kind, MeasuredData::Kind::Table);
    ASSERT_EQ(d.table.size(), 2u);
    EXPECT_DOUBLE_EQ(d.table[1].kDynNPerMm, 1100.0);
    EXPECT_NEAR(d.table[1].lossAngleDeg, radToDeg(0.157), 1e-12);
}

struct BadMeasured {
    const char* name;
    std::string text;
    const char* where;
};
void PrintTo(const BadMeasured& b, std::ostream* os) {
    *os << b.name;
}
class BadMeasuredFiles : public ::testing::TestWithParam<BadMeasured> {};

// A 3 s, 1 Hz sine test in which `row` is the third data row (line 4): a file refused for
// that row alone (the bulk of its rows are read by the importer's fast path).
std::string rigFileWithRow(const char* row) {
    std::string csv = "time [s],displacement [mm],force [N]\n0,0,0\n0.001,0.003,3.1\n";
    csv += std::string(row) + "\n";
    for (int k = 3; k < 3000; ++k)
        csv +=
            std::to_string(k * 1e-3) + "," + std::to_string(std::sin(2 * kPi * k * 1e-3)) + ",1\n";
    return csv;
}

TEST_P(BadMeasuredFiles, ErrorNamesFileLineAndColumn) {
    ImportOptions o;
    if (std::string(GetParam().name) == "mapping_missing") o.mapping.force = "kraft";
    try {
        importMeasured(GetParam().text, "rig.csv", o);
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(GetParam().where), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadMeasuredFiles,
    ::testing::Values(
        BadMeasured{"non_numeric", "time,disp,force\n0,0,0\n0.1,x,1\n", "rig.csv:3:2"},
        BadMeasured{"ragged", "time,disp,force\n0,0,0\n0.1,1\n", "rig.csv:3"},
        BadMeasured{"empty", "", "empty"},
        BadMeasured{"too_few", "time,disp,force\n0,0,0\n0.1,1,1\n0.2,0,0\n", "too few samples"},
        BadMeasured{"no_cycle",
                    [] {
                        std::string s = "time,disp,force\n";
                        for (int k = 0; k < 50; ++k)
                            s += std::to_string(k * 0.01) + "," +
                                 std::to_string(std::sin(k * 0.05)) + ",1\n";
                        return s;
                    }(),
                    "less than one complete cycle"},
        BadMeasured{"time_back", "time,disp,force\n0,0,0\n0.2,1,1\n0.1,0,0\n", "rig.csv:4:1"},
        BadMeasured{"nan", "time,disp,force\n0,0,0\n0.1,nan,1\n", "rig.csv:3:2"},
        BadMeasured{"inf", "time,disp,force\n0,0,inf\n", "rig.csv:2:3"},
        BadMeasured{"binary", std::string("time,disp,force\n0,0,\0\n", 22), "binary"},
        BadMeasured{"unknown_unit", "time [fortnight],disp,force\n0,0,0\n", "unknown unit"},
        BadMeasured{"no_roles", "a,b\n1,2\n", "neither a time series"},
        BadMeasured{"mapping_missing", "time,disp,force\n0,0,0\n", "kraft"},
        // rows the fast path leaves to the split path, in a file otherwise read by it
        BadMeasured{"row_text", rigFileWithRow("0.002,abc,3"), "rig.csv:4:2"},
        BadMeasured{"row_text_after_number", rigFileWithRow("0.002,1.5x,3"),
                    "not a number: '1.5x'"},
        BadMeasured{"row_empty_cell", rigFileWithRow("0.002,,3"), "rig.csv:4:2"},
        BadMeasured{"row_too_few_cells", rigFileWithRow("0.002,1"),
                    "ragged row: 2 cells, the header has 3"},
        BadMeasured{"row_too_many_cells", rigFileWithRow("0.002,1,2,3"),
                    "ragged row: 4 cells, the header has 3"},
        BadMeasured{"row_infinite", rigFileWithRow("0.002,1,inf"), "NaN or infinite value"},
        BadMeasured{"row_out_of_double_range", rigFileWithRow("0.002,1,1e400"),
                    "not a number: '1e400'"},
        BadMeasured{"row_beyond_any_measurement", rigFileWithRow("0.002,1e16,3"),
                    "beyond any measured value"},
        BadMeasured{"row_time_going_backwards", rigFileWithRow("0.0005,1,3"),
                    "rig.csv:4:1: time [s]: time goes backwards"},
        BadMeasured{"row_two_points", rigFileWithRow("0.002,1.2.3,3"), "not a number: '1.2.3'"},
        BadMeasured{"row_two_signs", rigFileWithRow("0.002,+-1,3"), "not a number: '+-1'"},
        BadMeasured{"row_quoted_text", rigFileWithRow("0.002,\"abc\",3"), "not a number: 'abc'"},
        BadMeasured{"row_quoted_empty", rigFileWithRow("0.002,\"\",3"), "rig.csv:4:2"},
        BadMeasured{"row_quoted_then_text", rigFileWithRow("0.002,\"1\"x,3"), "malformed quoting"},
        BadMeasured{"row_stray_quote", rigFileWithRow("0.002,1\"5,3"), "malformed quoting"},
        BadMeasured{"row_quoted_cell_never_closed", rigFileWithRow("0.002,\"1,3"), "never closed"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(Deviation, ModelAgainstItsOwnSteadyLoopsIsNearZero) {
    // "measurements" = three periods of the model's own steady loop at each (x0, f)
    const DirectionDesign d = test::defaultRubber();
    const Model model(calibrate(d).parameters);
    std::string csv = "test,time_s,displacement_mm,force_n\n";
    for (double f : {0.03, 15.0})
        for (double a : {0.2, 0.5, 1.0}) {
            const LoopResult l = simulateSteadyLoop(model, a, f, 512);
            for (int c = 0; c < 3; ++c)
                for (std::size_t k = (c == 0 ? 0 : 1); k < l.timeS.size(); ++k)
                    csv += std::to_string(a) + "_" + std::to_string(f) + "," +
                           formatNumber(l.timeS[k] + c / f) + "," +
                           formatNumber(l.displacementMm[k]) + "," + formatNumber(l.forceN[k]) +
                           "\n";
        }
    const MeasuredData m = importMeasured(csv, "self.csv");
    const DeviationTable t = compareWithMeasured(d, {m});
    ASSERT_EQ(t.rows.size(), 6u);
    for (const auto& r : t.rows) {
        EXPECT_LT(std::abs(r.kDynDeviationPct), 0.01) << r.test;
        EXPECT_LT(std::abs(r.lossDifferenceDeg), 0.005) << r.test;
        EXPECT_LT(std::abs(r.energyDeviationPct), 0.05) << r.test;
        EXPECT_LT(r.rmsForceErrorPct, 0.05) << r.test;
        EXPECT_NEAR(r.modelSecantNPerMm, r.measuredSecantNPerMm, 1e-3 * r.measuredSecantNPerMm)
            << r.test;
    }
    EXPECT_EQ(t.byAmplitude.size(), 3u);
    EXPECT_EQ(t.byAmplitude[0].count, 2);
}

TEST(Deviation, NoisyRigLikeDataOfTheModelDeviatesOnlyByTheNoise) {
    SyntheticLoopSpec s;  // 1 % noise, one run-in cycle, three steady cycles
    const DirectionDesign d = test::defaultRubber();
    const DeviationTable t =
        compareWithMeasured(d, {importMeasured(synthesizeLoopCsv(d, s), "rig.csv")});
    for (const auto& r : t.rows) {
        EXPECT_LT(std::abs(r.kDynDeviationPct), 0.5) << r.test;
        EXPECT_LT(std::abs(r.lossDifferenceDeg), 0.3) << r.test;
        EXPECT_LT(r.rmsForceErrorPct, 4.0)
            << r.test;  // ~ the 1 % force noise plus 1 % displacement noise
    }
}

TEST(Deviation, AnotherRoutineShowsItsKnownBias) {
    // qs-phase ignores the viscous part at f_qs, so it overestimates K at 0.03 Hz
    SyntheticLoopSpec s;
    s.noise = 0.0;
    s.amplitudesMm = {0.5};
    DirectionDesign exact = test::defaultRubber();
    const MeasuredData m = importMeasured(synthesizeLoopCsv(exact, s), "exact.csv");
    DirectionDesign qs = exact;
    qs.routine = Routine::QsPhase;
    const DeviationTable t = compareWithMeasured(qs, {m});
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_GT(t.rows[0].kDynDeviationPct, 1.0);  // 0.03 Hz
    // 15 Hz: both match the dynamic point (up to the run-in transient of the short record)
    EXPECT_LT(std::abs(t.rows[1].kDynDeviationPct), 0.3);
    EXPECT_FALSE(formatDeviationTable(t).empty());
}

TEST(MeasuredColumns, RolesNameTheirMappingAndUnitFields) {
    ColumnMapping m;
    ColumnUnits u;
    for (ColumnRole r : kColumnRoles) {
        m[r] = "col_" + std::string(columnRoleKey(r));
        if (std::string* unit = u[r]) *unit = "unit_" + std::string(columnRoleKey(r));
    }
    EXPECT_EQ(m.time, "col_time");
    EXPECT_EQ(m.displacement, "col_displacement");
    EXPECT_EQ(m.force, "col_force");
    EXPECT_EQ(m.frequency, "col_frequency");
    EXPECT_EQ(m.amplitude, "col_amplitude");
    EXPECT_EQ(m.stiffness, "col_stiffness");
    EXPECT_EQ(m.lossAngle, "col_loss_angle");
    EXPECT_EQ(m.test, "col_test");
    EXPECT_EQ(u.force, "unit_force");
    EXPECT_EQ(u.lossAngle, "unit_loss_angle");
    EXPECT_EQ(u[ColumnRole::Test], nullptr);  // a test id has no unit
}

// The units offered for a role are read with the factor the unit means.
TEST(MeasuredColumns, EveryListedUnitIsReadWithItsFactor) {
    const std::map<std::string, double> factor = {{"s", 1.0},
                                                  {"ms", 1e-3},
                                                  {"min", 60.0},
                                                  {"mm", 1.0},
                                                  {"m", 1000.0},
                                                  {"um", 1e-3},
                                                  {"cm", 10.0},
                                                  {"in", 25.4},
                                                  {"N", 1.0},
                                                  {"kN", 1000.0},
                                                  {"lbf", 4.4482216152605},
                                                  {"\u00B5m", 1e-3},
                                                  {"Hz", 1.0},
                                                  {"rad/s", 1.0 / (2.0 * kPi)},
                                                  {"N/mm", 1.0},
                                                  {"kN/mm", 1e3},
                                                  {"N/m", 1e-3},
                                                  {"deg", 1.0},
                                                  {"rad", 180.0 / kPi},
                                                  // a rotational direction's: deg, N*mm
                                                  {"mrad", 0.18 / kPi},
                                                  {"N\u00B7mm", 1.0},
                                                  {"N\u00B7m", 1000.0},
                                                  {"N\u00B7mm/deg", 1.0},
                                                  {"N\u00B7m/deg", 1000.0},
                                                  {"N\u00B7m/rad", 1000.0 * kPi / 180.0}};
    const std::map<ColumnRole, std::string> header = {
        {ColumnRole::Time, "time,displacement,force\n"},
        {ColumnRole::Displacement, "time,displacement,force\n"},
        {ColumnRole::Force, "time,displacement,force\n"},
        {ColumnRole::Frequency, "frequency,amplitude,stiffness,loss_angle\n"},
        {ColumnRole::Amplitude, "frequency,amplitude,stiffness,loss_angle\n"},
        {ColumnRole::Stiffness, "frequency,amplitude,stiffness,loss_angle\n"},
        {ColumnRole::LossAngle, "frequency,amplitude,stiffness,loss_angle\n"}};
    const std::string loopRows = [] {
        std::string rows;
        for (int k = 0; k <= 64; ++k)
            rows += std::to_string(k / 32.0) + "," + std::to_string(std::sin(kPi * k / 16.0)) +
                    "," + std::to_string(500.0 * std::sin(kPi * k / 16.0)) + "\n";
        return rows;
    }();
    for (const auto& [role, head] : header) {
        const std::vector<std::string_view> units = columnRoleUnits(role);
        ASSERT_FALSE(units.empty()) << columnRoleKey(role);
        for (std::string_view unit : units) {
            ImportOptions o;
            *o.units[role] = std::string(unit);
            const bool loops = head[0] == 't';
            const std::string text = head + (loops ? loopRows : "15,0.5,1100,0.1\n");
            const MeasuredData d = importMeasured(text, "u.csv", o);
            const auto column = std::find_if(d.columns.begin(), d.columns.end(), [&](auto& c) {
                return c.role == columnRoleKey(role);
            });
            ASSERT_NE(column, d.columns.end());
            ASSERT_TRUE(factor.count(std::string(unit))) << unit;
            EXPECT_DOUBLE_EQ(column->scale, factor.at(std::string(unit))) << unit;
        }
    }
    EXPECT_TRUE(columnRoleUnits(ColumnRole::Test).empty());
}

// The importer, its preview and the displacement-history reader detect the delimiter alike.
TEST(MeasuredColumns, OneDelimiterDetectionForImportPreviewAndHistories) {
    struct Case {
        std::string header;
        char delimiter;
    };
    for (const Case& c :
         {Case{"time;displacement;force", ';'}, Case{"time,displacement,force", ','},
          Case{"time\tdisplacement\tforce", '\t'}, Case{"\"time; s\",displacement,force", ','}}) {
        std::string text = "# rig\n" + c.header + "\n";
        for (int k = 0; k <= 64; ++k) {
            const std::string row[] = {std::to_string(k), std::to_string(std::sin(kPi * k / 16.0)),
                                       std::to_string(100.0 * std::sin(kPi * k / 16.0))};
            text += row[0] + c.delimiter + row[1] + c.delimiter + row[2] + "\n";
        }
        EXPECT_EQ(previewMeasured(text).delimiter, c.delimiter) << c.header;
        if (c.header[0] == '"') continue;  // a quoted ';' does not count; no such role
        EXPECT_EQ(importMeasured(text, "d.csv").delimiter, c.delimiter) << c.header;
        EXPECT_EQ(parseDisplacementCsv(text, "h.csv").timeS.size(), 65u) << c.header;
    }
}

// A deviation table never prints inf or nan: a value that is not finite reads "n/a", in the
// column's width.
TEST(Deviation, TableShowsNotAvailableForNonFiniteValues) {
    DeviationTable t;
    DeviationRow r;
    r.test = "rig.csv";
    r.amplitudeMm = 1.0;
    r.frequencyHz = 5.0;
    r.measuredKDynNPerMm = 0.0;
    r.modelKDynNPerMm = 1100.0;
    r.kDynDeviationPct = std::numeric_limits<double>::infinity();
    r.lossDifferenceDeg = std::nan("");
    r.energyDeviationPct = -std::numeric_limits<double>::infinity();
    t.rows.push_back(r);
    t.byAmplitude.push_back({1.0, 1, std::nan(""), 0.5});
    const std::string text = formatDeviationTable(t);
    for (const char* bad : {"inf", "nan", "INF", "NAN"})
        EXPECT_EQ(text.find(bad), std::string::npos) << text;
    EXPECT_NE(text.find("n/a"), std::string::npos);
    // the columns stay aligned: the row is as long as one of finite numbers
    DeviationTable finite = t;
    finite.rows[0].kDynDeviationPct = finite.rows[0].lossDifferenceDeg =
        finite.rows[0].energyDeviationPct = 1.0;
    const auto secondLine = [](const std::string& s) {
        const auto a = s.find('\n') + 1;
        return s.substr(a, s.find('\n', a) - a);
    };
    EXPECT_EQ(secondLine(text).size(), secondLine(formatDeviationTable(finite)).size()) << text;
}
