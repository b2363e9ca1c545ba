// The datasheet PDF (issue 14 item 7), read back as a PDF reader reads it: the header, the
// xref table's byte offsets (each points at "N 0 obj"), the trailer, the page tree's count
// and A4 media boxes, and the text the content streams draw (the name, input values, the
// findings, the deviation table, every line of the FIELD statements). Plus the PDF
// writer's own rules: round tick values, text widths from the fonts' metrics, characters
// outside WinAnsi drawn from Symbol.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/export/datasheet.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/support/errors.hpp"
#include "export/pdf_writer.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace bushing::core;

namespace {

const char* kIssued = "2026-12-18T22:50:00Z";

// A PDF file as far as the tests read it.
struct ParsedPdf {
    std::vector<std::size_t> offsets;  // of objects 1..n (xref)
    std::string trailer;
    int pageCount = 0;                   // /Count of the page tree
    int pageObjects = 0;                 // /Type /Page objects
    int a4MediaBoxes = 0;                // /MediaBox [0 0 595 842]
    std::vector<std::string> textLines;  // the strings of each BT..ET block, joined
};

// Reads the structure; a gtest failure for every rule broken.
ParsedPdf parsePdf(const std::string& pdf) {
    ParsedPdf p;
    EXPECT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u) << "header";
    const auto sx = pdf.rfind("startxref\n");
    EXPECT_NE(sx, std::string::npos);
    if (sx == std::string::npos) return p;
    EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");
    const std::size_t xref = std::stoul(pdf.substr(sx + 10));
    EXPECT_EQ(pdf.compare(xref, 7, "xref\n0 "), 0) << "startxref points at the xref table";
    const std::size_t countEnd = pdf.find('\n', xref + 7);
    const int count = std::stoi(pdf.substr(xref + 7, countEnd - xref - 7));
    std::size_t at = countEnd + 1;
    EXPECT_EQ(pdf.substr(at, 20), "0000000000 65535 f \n");
    for (int i = 1; i < count; ++i) {
        const std::string entry = pdf.substr(at + 20 * static_cast<std::size_t>(i), 20);
        EXPECT_TRUE(std::regex_match(entry, std::regex("[0-9]{10} 00000 n \n"))) << entry;
        const std::size_t off = std::stoul(entry.substr(0, 10));
        p.offsets.push_back(off);
        const std::string head = std::to_string(i) + " 0 obj";
        EXPECT_EQ(pdf.compare(off, head.size(), head), 0) << "xref entry " << i;
    }
    at += 20 * static_cast<std::size_t>(count);
    p.trailer = pdf.substr(at, sx - at);
    EXPECT_EQ(p.trailer.rfind("trailer\n", 0), 0u);
    EXPECT_NE(p.trailer.find("/Size " + std::to_string(count)), std::string::npos);
    EXPECT_NE(p.trailer.find("/Root 1 0 R"), std::string::npos);

    std::smatch m;
    if (std::regex_search(pdf, m, std::regex(R"(/Type /Pages /Kids \[[^\]]*\] /Count ([0-9]+))")))
        p.pageCount = std::stoi(m[1]);
    const std::regex page(R"(/Type /Page /)");
    p.pageObjects = static_cast<int>(
        std::distance(std::sregex_iterator(pdf.begin(), pdf.end(), page), std::sregex_iterator()));
    const std::regex a4(R"(/MediaBox \[0 0 595 842\])");
    p.a4MediaBoxes = static_cast<int>(
        std::distance(std::sregex_iterator(pdf.begin(), pdf.end(), a4), std::sregex_iterator()));

    // text: the (...) Tj strings of each BT..ET block, unescaped (WinAnsi bytes)
    for (std::size_t bt = pdf.find("BT\n"); bt != std::string::npos;
         bt = pdf.find("BT\n", bt + 3)) {
        const std::size_t et = pdf.find("ET\n", bt);
        std::string line;
        for (std::size_t i = bt; i < et; ++i) {
            if (pdf[i] != '(') continue;
            for (++i; i < et && pdf[i] != ')'; ++i) {
                if (pdf[i] == '\\') {
                    ++i;
                    if (pdf[i] >= '0' && pdf[i] <= '7') {
                        line += static_cast<char>(std::stoi(pdf.substr(i, 3), nullptr, 8));
                        i += 2;
                    } else {
                        line += pdf[i];
                    }
                } else {
                    line += pdf[i];
                }
            }
        }
        p.textLines.push_back(line);
    }
    return p;
}

bool hasLine(const ParsedPdf& p, const std::string& text) {
    for (const std::string& l : p.textLines)
        if (l == text) return true;
    return false;
}

bool containsText(const ParsedPdf& p, const std::string& text) {
    for (const std::string& l : p.textLines)
        if (l.find(text) != std::string::npos) return true;
    return false;
}

DatasheetOptions dated() {
    DatasheetOptions o;
    o.issued = kIssued;
    return o;
}

// Every line of the FIELD statements, as the adams-field export writes them, is a line
// of the sheet.
void expectFieldStatements(const ParsedPdf& p, const Design& d, const DatasheetOptions& o) {
    FieldExportOptions fo = o.field;
    fo.timestamp = o.issued;
    const std::string field = exportFieldStatements(d, fo);
    std::size_t lines = 0;
    for (std::size_t b = 0; b < field.size();) {
        const std::size_t e = field.find('\n', b);
        const std::string line = field.substr(b, e - b);
        b = e + 1;
        ++lines;
        EXPECT_TRUE(hasLine(p, line)) << "FIELD line missing: " << line;
    }
    EXPECT_GT(lines, 10u);
}

TEST(Datasheet, DefaultDesignIsAWellFormedA4PdfWithTheFacts) {
    const Design d = defaultDesign();
    const DatasheetOptions o = dated();
    const std::string pdf = datasheetPdf(d, o);
    const ParsedPdf p = parsePdf(pdf);
    EXPECT_GE(p.pageCount, 1);
    EXPECT_LE(p.pageCount, 2);  // one page if it fits legibly, two allowed
    EXPECT_EQ(p.pageObjects, p.pageCount);
    EXPECT_EQ(p.a4MediaBoxes, p.pageCount);
    EXPECT_TRUE(hasLine(p, d.name));
    EXPECT_NE(pdf.find("/CreationDate (D:20261218225000Z)"), std::string::npos);
    // inputs: K_qs = 900 N/mm of x, K_qs of z, the rotational stiffness of rx in N*mm/deg
    EXPECT_TRUE(hasLine(p, "900"));
    EXPECT_TRUE(hasLine(p, "380"));
    EXPECT_TRUE(hasLine(p, "12000"));
    EXPECT_TRUE(hasLine(p, "N\xB7mm/deg"));  // WinAnsi middle dot
    EXPECT_TRUE(hasLine(p, "x = y"));        // y is the same bushing as x
    // findings, plots, derived parameters, FIELD statements
    EXPECT_TRUE(hasLine(p, "No findings: every modelled direction passes every check."));
    for (const char* title : {"Hysteresis loops (steady state)", "Static curve",
                              "Dynamic stiffness", "Loss angle", "Amplitude dependence"})
        EXPECT_TRUE(hasLine(p, title)) << title;
    EXPECT_TRUE(containsText(p, "friction: F"));
    EXPECT_TRUE(containsText(p, "Maxwell branches"));
    expectFieldStatements(p, d, o);
    // nothing was drawn as '?': every character had a glyph
    EXPECT_FALSE(containsText(p, "?"));
}

TEST(Datasheet, IsDeterministicAndUndatedWithoutADate) {
    const Design d = defaultDesign();
    EXPECT_EQ(datasheetPdf(d, dated()), datasheetPdf(d, dated()));
    const std::string undated = datasheetPdf(d, {});
    EXPECT_EQ(undated.find("/CreationDate"), std::string::npos);
    EXPECT_EQ(undated, datasheetPdf(d, {}));
}

TEST(Datasheet, RotationalDirectionIsPlottedInDegreesAndNewtonMillimetres) {
    Design d = test::designWith(test::defaultRubber());
    d.name = "Strut mount (torsion)";
    d.directions[Direction::Rz] = test::defaultRubber();
    DatasheetOptions o = dated();
    o.plot.direction = Direction::Rz;
    const ParsedPdf p = parsePdf(datasheetPdf(d, o));
    EXPECT_TRUE(hasLine(p, "Strut mount (torsion)"));
    EXPECT_TRUE(containsText(p, "Plots of direction rz"));
    // axis titles: "Rotation theta [deg]" (theta from Symbol: 'q') and "Torque T [N*mm]"
    EXPECT_TRUE(hasLine(p, "Rotation q [deg]"));
    EXPECT_TRUE(hasLine(p, "Torque T [N\xB7mm]"));
    EXPECT_TRUE(hasLine(p, "|K*| [N\xB7mm/deg]"));
    expectFieldStatements(p, d, o);
    EXPECT_FALSE(containsText(p, "?"));
}

TEST(Datasheet, MeasuredDataGivesTheDeviationTable) {
    const Design d = defaultDesign();
    DatasheetOptions o = dated();
    const std::string file =
        std::string(BUSHING_SOURCE_DIR) + "/resources/examples/synthetic_loops.csv";
    auto data = std::make_shared<const MeasuredData>(importMeasuredFile(file));
    ASSERT_FALSE(data->loops.empty());
    o.plot.measured.push_back(data);
    const ParsedPdf p = parsePdf(datasheetPdf(d, o));
    EXPECT_LE(p.pageCount, 2);
    EXPECT_TRUE(containsText(p, "Measured data: deviation of the model, direction x"));
    // the table as formatDeviationTable writes it: its header and one row per test
    const std::string table =
        formatDeviationTable(compareWithMeasured(d.directions.at(Direction::X), {*data}));
    EXPECT_TRUE(hasLine(p, table.substr(0, table.find('\n'))));
    int rows = 0;
    for (const std::string& l : p.textLines) rows += l.find("  sine ") != std::string::npos;
    EXPECT_EQ(rows, static_cast<int>(data->loops.size()));
    EXPECT_TRUE(hasLine(p, "average per amplitude (thesis Table 6.1 style):"));
    expectFieldStatements(p, d, o);
}

TEST(Datasheet, DesignWithErrorsListsThemAndExportsNoField) {
    DirectionDesign bad = test::defaultRubber();
    bad.calibration.kDynNPerMm = 800.0;  // below K_qs: the dynamic point adds no stiffness
    const Design d = test::designWith(bad);
    const ParsedPdf p = parsePdf(datasheetPdf(d, dated()));
    EXPECT_TRUE(hasLine(p, "Error"));
    EXPECT_TRUE(containsText(p, "Not exported: the design has errors"));
    EXPECT_TRUE(containsText(p, "no model: see the validity findings"));
    EXPECT_FALSE(containsText(p, "FIELD/1"));
}

TEST(Datasheet, FindingsOfARotationalDirectionReadItsUnits) {
    DirectionDesign bad = test::defaultRubber();
    bad.calibration.kDynNPerMm = 800.0;
    Design d = test::designWith(test::defaultRubber());
    d.directions[Direction::Rz] = bad;
    const ParsedPdf p = parsePdf(datasheetPdf(d, dated()));
    EXPECT_TRUE(containsText(p, "[directions.rz.calibration.k_dyn]"));
    EXPECT_TRUE(containsText(p, "(800 N*mm/deg)"));
    EXPECT_FALSE(containsText(p, "(800 N/mm)"));
}

struct UnitCase {
    Direction direction;
    std::string core, shown;
};
class DirectionText : public ::testing::TestWithParam<UnitCase> {};

TEST_P(DirectionText, FollowTheDirection) {
    EXPECT_EQ(inDirectionUnits(GetParam().core, GetParam().direction), GetParam().shown);
}

INSTANTIATE_TEST_SUITE_P(Texts, DirectionText,
                         ::testing::Values(UnitCase{Direction::X, "x0 of 5 mm", "x0 of 5 mm"},
                                           UnitCase{Direction::Rz, "x0 of 5 mm", "x0 of 5 deg"},
                                           UnitCase{Direction::Rx, "K_qs (900 N/mm) and 20 N/mm^3",
                                                    "K_qs (900 N*mm/deg) and 20 N*mm/deg^3"},
                                           UnitCase{Direction::Ry, "Ffmax 680 N, c 2 N*s/mm",
                                                    "Ffmax 680 N*mm, c 2 N*mm*s/deg"},
                                           UnitCase{Direction::Rz, "in mm (no number)",
                                                    "in mm (no number)"}));

TEST(DirectionText, TheDirectionComesFromTheFirstInput) {
    EXPECT_EQ(issueDirection({Severity::Error, {"directions.rz.calibration.k_qs"}, ""}),
              Direction::Rz);
    EXPECT_EQ(issueDirection({Severity::Error, {"calibration.k_qs"}, ""}), Direction::X);
    EXPECT_EQ(issueDirection({Severity::Warning, {}, ""}), Direction::X);
}

TEST(DirectionText, DeviationTableHeadsAmplitudesInTheDirectionsUnit) {
    const DeviationTable none;
    const std::string x = deviationTableIn(none, Direction::X);
    const std::string rz = deviationTableIn(none, Direction::Rz);
    EXPECT_NE(x.find("x0[mm]"), std::string::npos);
    EXPECT_NE(rz.find("x0[deg]"), std::string::npos);
    EXPECT_NE(rz.find("x0 [deg]"), std::string::npos);
    EXPECT_NE(rz.find("|K*| [N*mm/deg]"), std::string::npos);
    EXPECT_NE(x.find("|K*| [N/mm]"), std::string::npos);
    for (const char* translational : {"[mm]", "[N/mm]", " mm"})
        EXPECT_EQ(rz.find(translational), std::string::npos) << translational;
    // same width: the columns stay aligned
    EXPECT_EQ(x.find('\n'), rz.find('\n'));
}

TEST(Datasheet, NoModelledDirectionIsRefused) {
    Design d;
    EXPECT_THROW(datasheetPdf(d, dated()), InputError);
}

TEST(Datasheet, UnwritablePathLeavesNoFile) {
    const fs::path dir = fs::temp_directory_path() / "bushing-datasheet-test-missing-folder";
    fs::remove_all(dir);
    const fs::path out = dir / "sheet.pdf";
    EXPECT_THROW(writeDatasheetPdf(defaultDesign(), dated(), out.string()), InputError);
    EXPECT_FALSE(fs::exists(out));
}

TEST(Datasheet, DerivedParametersAreCalibrateSummary) {
    const DerivedParameters rubber = derivedParameters(Direction::X, test::defaultRubber());
    ASSERT_FALSE(rubber.lines.empty());
    EXPECT_EQ(rubber.lines.front().rfind("elastic: K = 600 N/mm", 0), 0u);
    ASSERT_GT(rubber.branches.size(), 1u);
    EXPECT_EQ(rubber.branches.front().size(), 4u);
    // the reproduction line: the exact routine reproduces K_qs and K_dyn
    EXPECT_NE(rubber.lines.back().find("K = 900.00"), std::string::npos) << rubber.lines.back();
    EXPECT_NE(rubber.lines.back().find("K = 1100.0"), std::string::npos) << rubber.lines.back();
    DirectionDesign lin;
    lin.type = BushingType::Linear;
    lin.linear.kNPerMm = 2500.0;
    const DerivedParameters rot = derivedParameters(Direction::Rz, lin);
    ASSERT_FALSE(rot.lines.empty());
    EXPECT_EQ(rot.lines.front().rfind("linear: k = 2500 N\u00b7mm/deg", 0), 0u)
        << rot.lines.front();
    EXPECT_TRUE(rot.branches.empty());
}

// ---- the writer ----

struct TickCase {
    double lo, hi;
};
class LinearTicks : public ::testing::TestWithParam<TickCase> {};

TEST_P(LinearTicks, AreRoundAndCoverTheRange) {
    const auto [lo, hi] = GetParam();
    const std::vector<double> t = pdf::linearTicks(lo, hi, 5);
    ASSERT_GE(t.size(), 3u);
    ASSERT_LE(t.size(), 11u);
    const double step = t[1] - t[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 2.5) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << "step " << step;
    for (double v : t) {
        EXPECT_GE(v, lo - step * 1e-9);
        EXPECT_LE(v, hi + step * 1e-9);
        EXPECT_NEAR(v / step, std::round(v / step), 1e-6) << v;
    }
    EXPECT_LT(t.front() - lo, step * (1 + 1e-9));
    EXPECT_LT(hi - t.back(), step * (1 + 1e-9));
}

INSTANTIATE_TEST_SUITE_P(Ranges, LinearTicks,
                         ::testing::Values(TickCase{0, 1}, TickCase{-1.56, 1.56}, TickCase{0, 1234},
                                           TickCase{-10400, 10400}, TickCase{0.0, 0.0173},
                                           TickCase{2.4, 17.9}, TickCase{898, 1203}));

TEST(PdfWriter, LogTicksAreDecadesWithTwoAndFiveWhenFew) {
    EXPECT_EQ(pdf::logTicks(0.1, 100.0), (std::vector<double>{0.1, 1, 10, 100}));
    const std::vector<double> few = pdf::logTicks(0.02, 3.0);
    const std::vector<double> expected{0.02, 0.05, 0.1, 0.2, 0.5, 1, 2};
    ASSERT_EQ(few.size(), expected.size());
    for (std::size_t i = 0; i < few.size(); ++i) EXPECT_NEAR(few[i], expected[i], 1e-12);
}

TEST(PdfWriter, TickLabelsArePlainNumbers) {
    EXPECT_EQ(pdf::tickLabel(1000, 500), "1000");
    EXPECT_EQ(pdf::tickLabel(-10000, 5000), "-10000");
    EXPECT_EQ(pdf::tickLabel(0.25, 0.25), "0.25");
    EXPECT_EQ(pdf::tickLabel(0.1, 0.1), "0.1");
    EXPECT_EQ(pdf::tickLabel(2.5, 2.5), "2.5");
    EXPECT_EQ(pdf::tickLabel(0.0, 1.0), "0");
}

TEST(PdfWriter, TextWidthFollowsTheFontMetrics) {
    // Helvetica: H 722, e 556, l 222, o 556 (Adobe AFM); Courier: 600 each
    EXPECT_NEAR(pdf::textWidth("Hello", {pdf::Font::Helvetica, 10.0, {}}), 22.78, 1e-9);
    EXPECT_NEAR(pdf::textWidth("Hello", {pdf::Font::Courier, 10.0, {}}), 30.0, 1e-9);
    // a subscript is smaller than the same text on the line
    EXPECT_LT(pdf::textWidth("K<sub>qs</sub>", {pdf::Font::Helvetica, 10.0, {}}),
              pdf::textWidth("Kqs", {pdf::Font::Helvetica, 10.0, {}}));
}

TEST(PdfWriter, GreekAndUnitSignsHaveGlyphsOthersAreCounted) {
    pdf::Page page;
    page.text(10, 10,
              "\u03c6 \u03b4 \u03b1 \u03c9 \u03b8 \u00b0 \u00b7 \u00b2 \u00b3 \u00b5 x\u2080 "
              "\u2264 \u2013",
              {});
    EXPECT_EQ(page.unencodable(), 0);
    EXPECT_NE(page.content().find("/F4"), std::string::npos);  // Symbol
    page.text(10, 20, "\u4e2d", {});
    EXPECT_EQ(page.unencodable(), 1);
    // parentheses and backslashes are escaped in the string
    page.text(10, 30, "(a\\b)", {});
    EXPECT_NE(page.content().find("(\\(a\\\\b\\)) Tj"), std::string::npos);
}

}  // namespace
