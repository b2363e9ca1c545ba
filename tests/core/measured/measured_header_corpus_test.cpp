// Testing-machine and rig exports as they come: header lines as universal testing machines
// (Zwick testXpert, Instron Bluehill, MTS TestSuite), servo-hydraulic elastomer rigs and
// torsion rigs write them, English and German, units in brackets, parentheses or a units
// row, over the rows of one steady loop of the model. Each reads with the right roles and
// units (the loop's K_dyn and loss angle as from the plain file) or is refused with a
// message that names both columns of an ambiguous role and the mapping that picks one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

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

// Four steady cycles of the default model at 1 mm, 5 Hz: samples (t [s], x [mm], F [N]).
struct Samples {
    std::vector<double> t, x, f;
};
const Samples& steadyLoop() {
    static const Samples s = [] {
        const Model m(calibrate(test::defaultRubber()).parameters);
        const LoopResult l = simulateSteadyLoop(m, 1.0, 5.0, 256);
        Samples out;
        for (int cycle = 0; cycle < 4; ++cycle)
            for (std::size_t k = 0; k + 1 < l.timeS.size(); ++k) {
                out.t.push_back(cycle * 0.2 + l.timeS[k]);
                out.x.push_back(l.displacementMm[k]);
                out.f.push_back(l.forceN[k]);
            }
        return out;
    }();
    return s;
}

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// One header as a program writes it, and what the importer must read from it.
struct HeaderCase {
    const char* name;
    const char* header;  // the lines before the data rows (a preamble, a units row)
    // 1-based columns of time, displacement and force; all 0: refused as ambiguous
    int time, displacement, force;
    // the file's units to the core units (s, mm or deg, N or N*mm)
    double timeScale = 1.0, displacementScale = 1.0, forceScale = 1.0;
    MeasuredMotion motion = MeasuredMotion::Unstated;
    // refused: the two columns the message must name
    const char* first = "";
    const char* second = "";
    int headerLine = 1;  // the line of the header row in `header`
};
void PrintTo(const HeaderCase& c, std::ostream* os) {
    *os << c.name;
}

constexpr MeasuredMotion kTrans = MeasuredMotion::Translational;
constexpr MeasuredMotion kRot = MeasuredMotion::Rotational;
const double kRad = radToDeg(1.0);
constexpr double kLbf = 4.4482216152605;

HeaderCase ambiguous(const char* name, const char* header, const char* first, const char* second) {
    HeaderCase c{name, header, 0, 0, 0};
    c.first = first;
    c.second = second;
    return c;
}

// The issue's table: what a new user tried first.
const std::vector<HeaderCase>& issueTable() {
    static const std::vector<HeaderCase> cases = {
        {"mts_axial", "Time [s],Axial Displacement [mm],Axial Force [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"stroke_load", "Time [s],Stroke [mm],Load [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"crosshead", "Time [s],Crosshead [mm],Force [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"bluehill", "Time (s),Extension (mm),Load (N)", 1, 2, 3, 1, 1, 1, kTrans},
        {"testxpert", "Zeit [s],Standardweg [mm],Standardkraft [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"lvdt_load_cell", "Time [s],LVDT [mm],Load Cell [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"mts_running_time_kn", "Running Time (sec),Disp (mm),Force (kN)", 1, 2, 3, 1, 1, 1000.0,
         kTrans},
        {"position", "Time [s],Position [mm],Force [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"plain", "time,displacement,force", 1, 2, 3},
    };
    return cases;
}

// The corpus: more programs, more forms.
const std::vector<HeaderCase>& corpus() {
    static const std::vector<HeaderCase> cases = {
        // universal testing machines, English
        {"mts_kn", "Time [s],Axial Displacement [mm],Axial Force [kN]", 1, 2, 3, 1, 1, 1000.0,
         kTrans},
        {"mts_parentheses", "Running Time (sec),Axial Displacement (mm),Axial Force (kN)", 1, 2, 3,
         1, 1, 1000.0, kTrans},
        {"mts_with_counts_and_rate",
         "Axial Count (cycles),Running Time (sec),Axial Displacement (mm),Axial Force (N),"
         "Axial Displacement Rate (mm/s)",
         2, 3, 4, 1, 1, 1, kTrans},
        {"bluehill_units_row", "Time,Extension,Load\n(sec),(mm),(N)", 1, 2, 3, 1, 1, 1, kTrans},
        {"bluehill_units_row_kn", "Time,Extension,Load\n(s),(mm),(kN)", 1, 2, 3, 1, 1, 1000.0,
         kTrans},
        {"bluehill_strain_beside",
         "Time (sec),Extension (mm),Load (N),Tensile strain (Extension) (%)", 1, 2, 3, 1, 1, 1,
         kTrans},
        {"test_time_stroke", "Test Time [s],Stroke [mm],Load [kN]", 1, 2, 3, 1, 1, 1000.0, kTrans},
        {"elapsed_ms_crosshead", "Elapsed Time [ms],Crosshead [mm],Force [N]", 1, 2, 3, 1e-3, 1, 1,
         kTrans},
        {"minutes_lbf", "Time [min],Deflection [mm],Load [lbf]", 1, 2, 3, 60.0, 1, kLbf, kTrans},
        {"inch", "Time [s],Extension [in],Load [lbf]", 1, 2, 3, 1, 25.4, kLbf, kTrans},
        {"sample_column_metres", "Sample,Time [s],Displacement [m],Force [N]", 2, 3, 4, 1, 1000.0,
         1, kTrans},
        {"feedback_and_temperature",
         "Time [s],Position Feedback [mm],Force Feedback [kN],Temperature [\xC2\xB0"
         "C]",
         1, 2, 3, 1, 1, 1000.0, kTrans},
        {"camel_case", "elapsedTime [s],axialDisplacement [mm],axialForce [N]", 1, 2, 3, 1, 1, 1,
         kTrans},
        {"suffix_units_upper_case", "TIME_S,STROKE_MM,LOAD_KN", 1, 2, 3, 1, 1, 1000.0, kTrans},
        // servo-hydraulic elastomer rigs
        {"actuator_load_cell", "Time [s],Actuator Position [mm],Load Cell [kN]", 1, 2, 3, 1, 1,
         1000.0, kTrans},
        {"semicolon_position", "Time [s];Position [mm];Force [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"tab_lvdt", "Time [s]\tLVDT [mm]\tLoad Cell [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"channels_by_unit", "Time [s],Channel 1 [mm],Channel 2 [N]", 1, 2, 3, 1, 1, 1, kTrans},
        {"channels_units_row", "Time,Channel 1,Channel 2\ns,mm,kN", 1, 2, 3, 1, 1, 1000.0, kTrans},
        {"preamble_with_numbers",
         "Gauge length [mm],50,Preload [N],5,Duration [s],10\nTime [s],Stroke [mm],Load [N]", 1, 2,
         3, 1, 1, 1, kTrans, "", "", 2},
        // German
        {"testxpert_semicolon", "Zeit [s];Standardweg [mm];Standardkraft [N]", 1, 2, 3, 1, 1, 1,
         kTrans},
        {"testxpert_traverse",
         "Pr\xC3\xBC"
         "fzeit [s];Traversenweg absolut [mm];Standardkraft [kN]",
         1, 2, 3, 1, 1, 1000.0, kTrans},
        {"german_units_row", "Zeit;Weg;Kraft\ns;mm;kN", 1, 2, 3, 1, 1, 1000.0, kTrans},
        {"german_deformation",
         "Versuchszeit [s];Verformung [mm];Pr\xC3\xBC"
         "fkraft [N]",
         1, 2, 3, 1, 1, 1, kTrans},
        {"german_piston", "Zeit (s);Kolbenweg (mm);Axialkraft (kN)", 1, 2, 3, 1, 1, 1000.0, kTrans},
        {"german_stroke_tab", "Zeit [ms]\tHub [mm]\tKraft [kN]", 1, 2, 3, 1e-3, 1, 1000.0, kTrans},
        {"german_length_change", "Zeit [s];L\xC3\xA4ngen\xC3\xA4nderung [mm];Kraft [N]", 1, 2, 3, 1,
         1, 1, kTrans},
        // torsion rigs
        {"torsion_nm", "Time [s],Angle [deg],Torque [N*m]", 1, 2, 3, 1, 1, 1000.0, kRot},
        {"torsion_rad", "Time [s],Rotation [rad],Torque [Nmm]", 1, 2, 3, 1, kRad, 1, kRot},
        {"torsion_twist", "Running Time (sec),Rotary Twist (deg),Torque (N.m)", 1, 2, 3, 1, 1,
         1000.0, kRot},
        {"torsion_german", "Zeit [s];Drehwinkel [\xC2\xB0];Drehmoment [Nm]", 1, 2, 3, 1, 1, 1000.0,
         kRot},
        {"torsion_german_compounds", "Zeit [s];Torsionswinkel [deg];Torsionsmoment [N\xC2\xB7m]", 1,
         2, 3, 1, 1, 1000.0, kRot},
        {"torsion_units_row", "Time,Ch1,Ch2\ns,deg,N*m", 1, 2, 3, 1, 1, 1000.0, kRot},
        {"torsion_names_only", "Time,Angle,Torque", 1, 2, 3, 1, 1, 1, kRot},
        // two candidates for one role: not guessed
        ambiguous("command_and_feedback",
                  "Time [s],Position Command [mm],Position Feedback [mm],Force [N]",
                  "Position Command [mm]", "Position Feedback [mm]"),
        ambiguous("crosshead_and_extensometer",
                  "Time [s],Crosshead [mm],Extensometer [mm],Load [N]", "Crosshead [mm]",
                  "Extensometer [mm]"),
        ambiguous("sollweg_istweg", "Zeit [s];Sollweg [mm];Istweg [mm];Kraft [kN]", "Sollweg [mm]",
                  "Istweg [mm]"),
        ambiguous("two_load_cells", "Time [s],Load Cell 1 [kN],Load Cell 2 [kN],Stroke [mm]",
                  "Load Cell 1 [kN]", "Load Cell 2 [kN]"),
        ambiguous("two_length_channels", "Time [s],Channel 1 [mm],Channel 2 [mm],Channel 3 [N]",
                  "Channel 1 [mm]", "Channel 2 [mm]"),
        ambiguous("running_and_segment_time",
                  "Running Time (sec),Segment Time (sec),Disp (mm),Force (kN)",
                  "Running Time (sec)", "Segment Time (sec)"),
        ambiguous("angle_command_feedback",
                  "Time [s],Angle Command [deg],Angle Feedback [deg],Torque [N*m]",
                  "Angle Command [deg]", "Angle Feedback [deg]"),
    };
    return cases;
}

// The header line's cells (the delimiter as the importer detects it).
std::size_t cellsOf(const std::string& line, char& delimiter) {
    const auto count = [&](char c) { return std::count(line.begin(), line.end(), c); };
    delimiter = count(';') > 0 ? ';' : count('\t') > count(',') ? '\t' : ',';
    return static_cast<std::size_t>(count(delimiter)) + 1;
}

// The case's header over the loop's rows, each value in the file's unit at its column (0 in
// the columns no role is read at; an ambiguous case's two candidates both carry x).
std::string fileOf(const HeaderCase& c) {
    std::string header = c.header, headerRow = header;
    for (int k = 1; k < c.headerLine; ++k) headerRow = headerRow.substr(headerRow.find('\n') + 1);
    headerRow = headerRow.substr(0, headerRow.find('\n'));
    char d = ',';
    const std::size_t width = cellsOf(headerRow, d);
    const Samples& s = steadyLoop();
    std::string out = header + "\n";
    for (std::size_t k = 0; k < s.t.size(); ++k) {
        std::vector<std::string> cells(width, "0");
        if (c.time == 0) {
            // refused: any numbers do
            for (std::size_t i = 0; i < width; ++i)
                cells[i] = number(s.t[k] + static_cast<double>(i));
        } else {
            cells[static_cast<std::size_t>(c.time - 1)] = number(s.t[k] / c.timeScale);
            cells[static_cast<std::size_t>(c.displacement - 1)] =
                number(s.x[k] / c.displacementScale);
            cells[static_cast<std::size_t>(c.force - 1)] = number(s.f[k] / c.forceScale);
        }
        for (std::size_t i = 0; i < width; ++i) out += (i == 0 ? "" : std::string(1, d)) + cells[i];
        out += "\n";
    }
    return out;
}

const MeasuredData& reference() {
    static const MeasuredData d = importMeasured(fileOf({"ref", "t,x,f", 1, 2, 3}), "plain.csv");
    return d;
}

void expectRead(const HeaderCase& c) {
    const std::string text = fileOf(c);
    if (c.time == 0) {
        try {
            importMeasured(text, "rig.csv");
            ADD_FAILURE() << "read an ambiguous header";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(c.first), std::string::npos) << what;
            EXPECT_NE(what.find(c.second), std::string::npos) << what;
            EXPECT_NE(what.find("--columns"), std::string::npos) << what;
            EXPECT_EQ(e.line, c.headerLine) << what;
        }
        return;
    }
    MeasuredData d;
    try {
        d = importMeasured(text, "rig.csv");
    } catch (const InputError& e) {
        FAIL() << e.what();
    }
    ASSERT_EQ(d.kind, MeasuredData::Kind::Loops);
    ASSERT_EQ(d.loops.size(), 1u);
    EXPECT_EQ(d.headerLine, c.headerLine);
    const auto column = [&](int n) -> const DetectedColumn& {
        return d.columns.at(static_cast<std::size_t>(n - 1));
    };
    EXPECT_EQ(column(c.time).role, "time");
    EXPECT_EQ(column(c.displacement).role, "displacement");
    EXPECT_EQ(column(c.force).role, "force");
    EXPECT_TRUE(test::relNear(column(c.time).scale, c.timeScale, 1e-12));
    EXPECT_TRUE(test::relNear(column(c.displacement).scale, c.displacementScale, 1e-12));
    EXPECT_TRUE(test::relNear(column(c.force).scale, c.forceScale, 1e-12));
    int used = 0;
    for (const DetectedColumn& dc : d.columns) used += !dc.role.empty();
    EXPECT_EQ(used, 3) << "a column read that is none of the three";
    EXPECT_EQ(d.motion, c.motion);
    const HarmonicResult& a = d.loops[0].harmonic;
    const HarmonicResult& b = reference().loops[0].harmonic;
    EXPECT_TRUE(test::relNear(a.kDynNPerMm, b.kDynNPerMm, 1e-9));
    EXPECT_NEAR(a.lossAngleDeg, b.lossAngleDeg, 1e-9);
    EXPECT_NEAR(d.loops[0].frequencyHz, 5.0, 1e-6);
}

}  // namespace

class IssueHeaders : public ::testing::TestWithParam<HeaderCase> {};
TEST_P(IssueHeaders, ReadWithTheirRolesAndUnits) {
    expectRead(GetParam());
}
INSTANTIATE_TEST_SUITE_P(Table, IssueHeaders, ::testing::ValuesIn(issueTable()),
                         [](const auto& p) { return std::string(p.param.name); });

class HeaderCorpus : public ::testing::TestWithParam<HeaderCase> {};
TEST_P(HeaderCorpus, ReadWithTheirRolesAndUnitsOrRefusedNamingBoth) {
    expectRead(GetParam());
}
INSTANTIATE_TEST_SUITE_P(Programs, HeaderCorpus, ::testing::ValuesIn(corpus()),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(HeaderCorpus, HoldsThirtyHeadersOfBothLanguagesAndKinds) {
    int read = 0, refused = 0, rotational = 0, german = 0, unitsRows = 0;
    for (const HeaderCase& c : corpus()) {
        (c.time ? read : refused) += 1;
        rotational += c.motion == kRot;
        const std::string h = c.header;
        german += h.find("Zeit") != std::string::npos || h.find("zeit") != std::string::npos;
        unitsRows += c.headerLine == 1 && h.find('\n') != std::string::npos;
    }
    EXPECT_GE(read + refused, 30);
    EXPECT_GE(refused, 5);
    EXPECT_GE(rotational, 5);
    EXPECT_GE(german, 8);
    EXPECT_GE(unitsRows, 4);
}

// The mapping picks one of two candidates, by name (the unit may be left out) or number; the
// file then reads as the plain one.
TEST(HeaderMapping, PicksOneOfTwoCandidatesByNameOrNumber) {
    HeaderCase c = corpus()[0];
    c.header = "Time [s],Axial Displacement [mm],Axial Force [kN],Position Command [mm]";
    const std::string text = fileOf(c);
    ImportOptions byName;
    byName.mapping.displacement = "Axial Displacement";
    ImportOptions byNumber;
    byNumber.mapping.displacement = "#2";
    for (const ImportOptions& o : {byName, byNumber}) {
        const MeasuredData d = importMeasured(text, "rig.csv", o);
        EXPECT_EQ(d.columns[1].role, "displacement");
        EXPECT_TRUE(test::relNear(d.loops.at(0).harmonic.kDynNPerMm,
                                  reference().loops[0].harmonic.kDynNPerMm, 1e-9));
    }
    // unmapped, the two length columns are candidates: refused
    EXPECT_THROW(importMeasured(text, "rig.csv"), InputError);
}

// A header whose names say nothing, mapped by column numbers (force and displacement
// swapped), reads as the plain file.
TEST(HeaderMapping, ColumnNumbersReadAHeaderThatNamesNothing) {
    HeaderCase c{"channels", "Ch1,Ch2,Ch3", 1, 3, 2};
    ImportOptions o;
    o.mapping.time = "#1";
    o.mapping.displacement = "#3";
    o.mapping.force = "#2";
    const MeasuredData d = importMeasured(fileOf(c), "rig.csv", o);
    EXPECT_EQ(d.columns[2].role, "displacement");
    EXPECT_TRUE(test::relNear(d.loops.at(0).harmonic.kDynNPerMm,
                              reference().loops[0].harmonic.kDynNPerMm, 1e-9));
    try {
        importMeasured(fileOf(c), "rig.csv");
        ADD_FAILURE() << "read a header that names nothing";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--columns"), std::string::npos) << e.what();
    }
}

struct BadMapping {
    const char* name;
    ColumnMapping mapping;
    const char* says;
};
class HeaderMappingRefusals : public ::testing::TestWithParam<BadMapping> {};
TEST_P(HeaderMappingRefusals, NameTheHeaderLineAndTheMapping) {
    const std::string text = fileOf({"channels", "Ch1,Ch2,Ch3", 1, 2, 3});
    ImportOptions o;
    o.mapping = GetParam().mapping;
    try {
        importMeasured(text, "rig.csv", o);
        ADD_FAILURE() << "read a bad mapping";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line, 1);
        EXPECT_NE(std::string(e.what()).find(GetParam().says), std::string::npos) << e.what();
    }
}
INSTANTIATE_TEST_SUITE_P(
    Cases, HeaderMappingRefusals,
    ::testing::Values(BadMapping{"beyond_the_columns", loopColumns("#1", "#7", "#3"),
                                 "column 7 for displacement"},
                      BadMapping{"column_zero", loopColumns("#0", "#2", "#3"),
                                 "columns count from 1"},
                      BadMapping{"one_column_twice", loopColumns("#1", "#1", "#3"),
                                 "for both time and displacement"},
                      BadMapping{"no_such_name", loopColumns("#1", "Ch9", "#3"), "no such column"}),
    [](const auto& p) { return std::string(p.param.name); });
