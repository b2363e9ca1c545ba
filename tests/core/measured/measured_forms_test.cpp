// Rig and spreadsheet files as they come: one steady loop of the model written in each form
// other programs write (every field quoted, German Excel, CR-only lines, a metadata
// preamble, a units row, tab separated, ...) reads to the same K_dyn and loss angle as the
// plain CSV, within 0.01 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

// Four steady cycles of the default model at 1 mm, 5 Hz: samples (t [s], x [mm], F [N]).
struct Samples {
    std::vector<double> t, x, f;
};
const Samples& steadyLoop() {
    static const Samples s = [] {
        const Model m(calibrate(test::defaultRubber()).parameters);
        const LoopResult l = simulateSteadyLoop(m, 1.0, 5.0, 256);
        Samples out;
        const double period = 1.0 / 5.0;
        for (int cycle = 0; cycle < 4; ++cycle)
            for (std::size_t k = 0; k + 1 < l.timeS.size(); ++k) {
                out.t.push_back(cycle * period + l.timeS[k]);
                out.x.push_back(l.displacementMm[k]);
                out.f.push_back(l.forceN[k]);
            }
        return out;
    }();
    return s;
}

std::string number(double v, bool decimalComma = false) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    std::string s(buf);
    if (decimalComma)
        for (char& c : s)
            if (c == '.') c = ',';
    return s;
}

// One file form: its text (preamble, header, units row, rows as the form writes them).
struct Form {
    const char* name;
    std::function<std::string(const Samples&)> write;
    int expectedPreambleLines = 0;
    bool expectUnitsRow = false;
};
void PrintTo(const Form& f, std::ostream* os) {
    *os << f.name;
}

// Rows "t<d>x<d>F<eol>" with each value through `cell`.
std::string rows(const Samples& s, const std::string& d, const std::string& eol,
                 const std::function<std::string(double, int)>& cell) {
    std::string out;
    for (std::size_t k = 0; k < s.t.size(); ++k)
        out += cell(s.t[k], 0) + d + cell(s.x[k], 1) + d + cell(s.f[k], 2) + eol;
    return out;
}

std::string plain(const Samples& s) {
    return "time_s,displacement_mm,force_n\n" +
           rows(s, ",", "\n", [](double v, int) { return number(v); });
}

const std::vector<Form>& forms() {
    static const std::vector<Form> f = {
        {"every_field_quoted",
         [](const Samples& s) {
             return "\"time_s\",\"displacement\",\"force\"\r\n" +
                    rows(s, ",", "\r\n", [](double v, int) { return "\"" + number(v) + "\""; });
         }},
        {"german_excel_bom_decimal_comma_kN",
         [](const Samples& s) {
             return "\xEF\xBB\xBF\"Zeit [s]\";\"Weg [mm]\";\"Kraft [kN]\"\r\n" +
                    rows(s, ";", "\r\n", [](double v, int col) {
                        return number(col == 2 ? v / kNToN(1.0) : v, true);
                    });
         }},
        {"cr_only_line_ends",
         [](const Samples& s) {
             return "time_s,displacement_mm,force_n\r" +
                    rows(s, ",", "\r", [](double v, int) { return number(v); });
         }},
        {"metadata_preamble",
         [](const Samples& s) {
             return "Rig: servo-hydraulic, 25 kN actuator\n"
                    "Specimen: bushing B-12; lot 7\n"
                    "Date: 2026-03-04\n"
                    "Temperature: 23 \xC2\xB0"
                    "C\n"
                    "Sampling: 1280 Hz, \"anti-alias\" filter on\n"
                    "\n" +
                    plain(s);
         },
         5},
        {"units_row_tab_separated",
         [](const Samples& s) {
             return "Time\tDisplacement\tForce\ns\tmm\tN\n" +
                    rows(s, "\t", "\n", [](double v, int) { return number(v); });
         },
         0, true},
        {"units_in_parentheses_metres",
         [](const Samples& s) {
             return "\"time (s)\",\"disp (m)\",\"load (N)\"\n" +
                    rows(s, ",", "\n",
                         [](double v, int col) { return number(col == 1 ? v / mToMm(1.0) : v); });
         }},
        {"quoted_note_with_delimiter_and_line_break",
         [](const Samples& s) {
             std::string out = "time_s,displacement_mm,force_n,note\n";
             for (std::size_t k = 0; k < s.t.size(); ++k)
                 out += number(s.t[k]) + "," + number(s.x[k]) + "," + number(s.f[k]) +
                        (k == 3 ? ",\"operator: \"\"A, B\"\"\nsecond line\"\n" : ",\n");
             return out;
         }},
        {"mixed_line_ends",
         [](const Samples& s) {
             std::string out = "time_s,displacement_mm,force_n\r\n";
             const char* eol[] = {"\n", "\r\n", "\r"};
             for (std::size_t k = 0; k < s.t.size(); ++k)
                 out += number(s.t[k]) + "," + number(s.x[k]) + "," + number(s.f[k]) + eol[k % 3];
             return out;
         }},
    };
    return f;
}

class MeasuredForms : public ::testing::TestWithParam<Form> {};

TEST_P(MeasuredForms, ReadTheSameLoopAsThePlainCsv) {
    const Samples& s = steadyLoop();
    const MeasuredData ref = importMeasured(plain(s), "plain.csv");
    ASSERT_EQ(ref.loops.size(), 1u);
    const MeasuredData d = importMeasured(GetParam().write(s), std::string(GetParam().name));
    ASSERT_EQ(d.kind, MeasuredData::Kind::Loops);
    ASSERT_EQ(d.loops.size(), 1u);
    const HarmonicResult& a = d.loops[0].harmonic;
    const HarmonicResult& b = ref.loops[0].harmonic;
    EXPECT_TRUE(test::relNear(a.kDynNPerMm, b.kDynNPerMm, 1e-4));
    EXPECT_TRUE(test::relNear(a.lossAngleDeg, b.lossAngleDeg, 1e-4));
    EXPECT_EQ(d.loops[0].timeS.size(), s.t.size());
    EXPECT_EQ(d.preamble.size(), static_cast<std::size_t>(GetParam().expectedPreambleLines));
    EXPECT_EQ(d.unitsLine > 0, GetParam().expectUnitsRow);
}

INSTANTIATE_TEST_SUITE_P(Files, MeasuredForms, ::testing::ValuesIn(forms()),
                         [](const auto& p) { return std::string(p.param.name); });

// The preview shows what the importer skipped and where it found the header.
TEST(MeasuredForms, PreviewShowsThePreambleAndTheHeaderLine) {
    const std::string text = forms()[3].write(steadyLoop());
    const CsvPreview p = previewMeasured(text, 5);
    EXPECT_TRUE(p.headerFound);
    EXPECT_EQ(p.headerLine, 7);
    ASSERT_EQ(p.preamble.size(), 5u);
    EXPECT_EQ(p.preambleLines.front(), 1);
    EXPECT_EQ(p.preamble[1], "Specimen: bushing B-12; lot 7");
    ASSERT_EQ(p.header.size(), 3u);
    EXPECT_EQ(p.header[0], "time_s");
    EXPECT_EQ(p.lines.front(), 8);
}

// A header the detection cannot find (its names are the rig's own) is read at the line the
// user picks, with the mapping naming the columns.
TEST(MeasuredForms, HeaderAtAChosenLineWithAMapping) {
    const Samples& s = steadyLoop();
    const std::string text = "Kanal A;Kanal B;Kanal C\nCH1;CH2;CH3\n" +
                             rows(s, ";", "\n", [](double v, int) { return number(v, true); });
    EXPECT_FALSE(previewMeasured(text, 3).headerFound);
    ImportOptions o;
    o.headerLine = 2;
    o.mapping.time = "CH1";
    o.mapping.displacement = "CH2";
    o.mapping.force = "CH3";
    const MeasuredData d = importMeasured(text, "channels.csv", o);
    ASSERT_EQ(d.loops.size(), 1u);
    EXPECT_EQ(d.headerLine, 2);
    ASSERT_EQ(d.preamble.size(), 1u);
    const MeasuredData ref = importMeasured(plain(s), "plain.csv");
    EXPECT_TRUE(
        test::relNear(d.loops[0].harmonic.kDynNPerMm, ref.loops[0].harmonic.kDynNPerMm, 1e-4));
    // the mapping found, the header line is not needed
    o.headerLine = 0;
    EXPECT_EQ(importMeasured(text, "channels.csv", o).headerLine, 2);
}

// A units row that contradicts the header's unit, or names no unit of the role, is refused
// at its line and column.
TEST(MeasuredForms, UnitsRowContradictingTheHeaderIsRefused) {
    const std::string rowsText =
        rows(steadyLoop(), ",", "\n", [](double v, int) { return number(v); });
    for (const auto& [units, where] :
         {std::pair<std::string, std::string>{"s,mm,N\n", "f.csv:2:3"},
          std::pair<std::string, std::string>{"s,furlong,kN\n", "f.csv:2:2"}}) {
        try {
            importMeasured("time,disp,force [kN]\n" + units + rowsText, "f.csv");
            FAIL() << units;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
        }
    }
}

// The shipped example of each form (resources/examples/forms, synthetic) reads to the loop
// of its plain.csv.
TEST(MeasuredForms, ShippedExamplesReadTheirPlainLoop) {
    const std::string dir = std::string(BUSHING_SOURCE_DIR) + "/resources/examples/forms/";
    const MeasuredData ref = importMeasuredFile(dir + "plain.csv");
    ASSERT_EQ(ref.loops.size(), 1u);
    for (const char* name : {"quoted_header.csv", "german_excel_kN.csv", "cr_line_ends.csv",
                             "metadata_preamble.csv", "units_row_tab.csv"}) {
        const MeasuredData d = importMeasuredFile(dir + name);
        ASSERT_EQ(d.loops.size(), 1u) << name;
        EXPECT_TRUE(
            test::relNear(d.loops[0].harmonic.kDynNPerMm, ref.loops[0].harmonic.kDynNPerMm, 1e-4))
            << name;
        EXPECT_TRUE(test::relNear(d.loops[0].harmonic.lossAngleDeg,
                                  ref.loops[0].harmonic.lossAngleDeg, 1e-4))
            << name;
    }
}

}  // namespace
