// The datasheet's pages (ui/datasheet.hpp), read back as a PDF reader reads them (poppler's
// pdftotext, tests/pdf_text.hpp): two A4 pages, the facts as searchable text (the name,
// the inputs with the digits their quantity deserves, the five plots' titles, the
// deviation table, every line of the FIELD statements), the same bytes for the same
// design, and a layout in which no text overlaps another, leaves its column or the page
// (issue 25 item 3), at the default design, a fitted one, a six-direction one, with
// measured data and with errors.
#include <gtest/gtest.h>

#include <QPainter>
#include <QPdfWriter>
#include <QTemporaryDir>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/export/datasheet.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/support/errors.hpp"
#include "bushing/ui/datasheet.hpp"
#include "pdf_text.hpp"

namespace bushing::ui::test {
namespace {

namespace fs = std::filesystem;
namespace pdf = bushing::test::pdf;
using core::Direction;

const char* kIssued = "2026-12-18T22:50:00Z";

core::DatasheetOptions dated() {
    core::DatasheetOptions o;
    o.issued = kIssued;
    return o;
}

core::DirectionDesign defaultRubber() {
    return core::defaultDesign().directions.at(Direction::X);
}

// A fitted design: inputs with every digit the fit found (issue 25's rig record).
core::Design fittedDesign() {
    core::Design d = core::defaultDesign();
    d.name = "Rig record fit (one loop at 3.475 mm, 0.012 Hz)";
    core::DirectionDesign& x = d.directions.at(Direction::X);
    x.calibration.qsFrequencyHz = 0.011993139923963492;
    x.calibration.kQsNPerMm = 4008.7753105309307;
    x.calibration.kDynNPerMm = 4903.1234567890123;
    x.calibration.phaseQsDeg = 4.1234567890123;
    x.calibration.amplitudeMm = 3.475;
    x.elastic.kNPerMm = 2703.9876543210987;
    x.elastic.x1Mm = 1.2345678901234;
    x.elastic.c1NPerMm3 = 21.098765432109876;
    x.elastic.kmaxNPerMm = 13000.123456789;
    return d;
}

// Six directions, each with inputs of its own.
core::Design sixDirections() {
    core::Design d;
    d.name =
        "Six-direction subframe mount with a long name that wraps in the footer and "
        "in the title of the sheet when it is printed";
    for (Direction dir : core::kAllDirections) d.directions[dir] = defaultRubber();
    return d;
}

core::Design withErrors() {
    core::DirectionDesign bad = defaultRubber();
    bad.calibration.kDynNPerMm = 800.0;  // below K_qs: an error
    core::Design d;
    d.name = "n";
    d.directions[Direction::X] = bad;
    return d;
}

core::DatasheetOptions withMeasured() {
    core::DatasheetOptions o = dated();
    o.plot.measured.push_back(std::make_shared<const core::MeasuredData>(core::importMeasuredFile(
        std::string(BUSHING_UI_SOURCE_DIR) + "/resources/examples/synthetic_loops.csv")));
    return o;
}

struct Written {
    QTemporaryDir dir;
    std::string path;
    std::vector<std::string> lines;  // the text of every page
};

std::unique_ptr<Written> written(const core::Design& d, const core::DatasheetOptions& o) {
    auto w = std::make_unique<Written>();
    w->path = w->dir.filePath(QStringLiteral("sheet.pdf")).toStdString();
    writeDatasheetPdf(d, o, w->path);
    w->lines = pdf::lines(pdf::text(w->path));
    return w;
}

bool containsText(const std::vector<std::string>& lines, const std::string& text) {
    for (const std::string& l : lines)
        if (l.find(text) != std::string::npos) return true;
    return false;
}

// Every line of the FIELD statements, as the adams-field export writes them, is a line of
// the sheet.
void expectFieldStatements(const Written& w, const core::Design& d,
                           const core::DatasheetOptions& o) {
    core::FieldExportOptions fo = o.field;
    fo.timestamp = o.issued;
    const std::string field = core::exportFieldStatements(d, fo);
    std::size_t lines = 0;
    for (std::size_t b = 0; b < field.size();) {
        const std::size_t e = field.find('\n', b);
        const std::string line = field.substr(b, e - b);
        b = e + 1;
        ++lines;
        if (line.empty()) continue;
        EXPECT_TRUE(pdf::hasLine(w.lines, line)) << "FIELD line missing: " << line;
    }
    EXPECT_GT(lines, 10u);
}

TEST(DatasheetPdf, DefaultDesignIsTwoA4PagesWithTheFacts) {
    const core::Design d = core::defaultDesign();
    const core::DatasheetOptions o = dated();
    const auto w = written(d, o);
    std::vector<pdf::Page> pages;
    pdf::words(w->path, &pages);
    ASSERT_EQ(pages.size(), 2u);
    EXPECT_EQ(pdf::pageCount(w->path), 2);
    for (const pdf::Page& p : pages) {
        EXPECT_NEAR(p.width, 595.0, 1.0);
        EXPECT_NEAR(p.height, 842.0, 1.0);
    }
    EXPECT_TRUE(pdf::hasLine(w->lines, d.name));
    // inputs: K_qs = 900 N/mm of x, K_qs of z, the rotational stiffness of rx in N*mm/deg
    EXPECT_TRUE(pdf::hasLine(w->lines, "Kqs 900 N/mm"));
    EXPECT_TRUE(pdf::hasLine(w->lines, "Kqs 380 N/mm"));
    EXPECT_TRUE(pdf::hasLine(w->lines, "k 12000 N\u00b7mm/deg"));
    EXPECT_TRUE(pdf::hasLine(w->lines, "x = y rubber, routine exact"));  // y is x's bushing
    EXPECT_TRUE(
        pdf::hasLine(w->lines, "No findings: every modelled direction passes every check."));
    for (const char* title : {"Hysteresis loops (steady state)", "Static curve",
                              "Dynamic stiffness", "Loss angle", "Amplitude dependence"})
        EXPECT_TRUE(pdf::hasLine(w->lines, title)) << title;
    // the plots' own text: axis titles and legends, as the designer draws them
    EXPECT_TRUE(pdf::hasLine(w->lines, "Deflection x [mm]"));
    EXPECT_TRUE(containsText(w->lines, "15 Hz, 0.5 mm"));
    EXPECT_TRUE(containsText(w->lines, "friction: Ff,max"));
    EXPECT_TRUE(containsText(w->lines, "Maxwell branches"));
    EXPECT_TRUE(containsText(w->lines, "page 1 of 2"));
    EXPECT_TRUE(containsText(w->lines, "page 2 of 2"));
    expectFieldStatements(*w, d, o);
    EXPECT_NE(
        pdf::commandOutput("pdfinfo -isodates " + pdf::quoted(w->path)).find("2026-12-18T22:50:00"),
        std::string::npos);
}

TEST(DatasheetPdf, IsTheSameBytesForTheSameContent) {
    const core::DatasheetContent c = core::datasheetContent(core::defaultDesign(), dated());
    EXPECT_EQ(renderDatasheet(c).bytes, renderDatasheet(c).bytes);
    EXPECT_EQ(datasheetPdf(core::defaultDesign(), dated()), renderDatasheet(c).bytes);
}

TEST(DatasheetPdf, RotationalDirectionIsPlottedInDegreesAndNewtonMillimetres) {
    core::Design d;
    d.name = "Strut mount (torsion)";
    d.directions[Direction::X] = defaultRubber();
    d.directions[Direction::Rz] = defaultRubber();
    core::DatasheetOptions o = dated();
    o.plot.direction = Direction::Rz;
    const auto w = written(d, o);
    EXPECT_TRUE(pdf::hasLine(w->lines, "Strut mount (torsion)"));
    EXPECT_TRUE(containsText(w->lines, "Plots of direction rz"));
    EXPECT_TRUE(pdf::hasLine(w->lines, "Rotation \u03b8 [deg]"));
    // the vertical axis title reads back word by word
    std::string words;
    for (const pdf::Word& word : pdf::words(w->path)) words += word.text + " ";
    EXPECT_NE(words.find("Torque T [N\u00b7mm]"), std::string::npos);
    EXPECT_NE(words.find("|K*| [N\u00b7mm/deg]"), std::string::npos);
    expectFieldStatements(*w, d, o);
}

TEST(DatasheetPdf, MeasuredDataGivesTheDeviationTable) {
    const core::Design d = core::defaultDesign();
    const core::DatasheetOptions o = withMeasured();
    const auto w = written(d, o);
    EXPECT_EQ(pdf::pageCount(w->path), 2);
    EXPECT_TRUE(pdf::hasLine(w->lines, "Measured data: deviation of the model, direction x"));
    const std::string table = core::formatDeviationTable(
        core::compareWithMeasured(d.directions.at(Direction::X), {*o.plot.measured.front()}));
    EXPECT_TRUE(pdf::hasLine(w->lines, table.substr(0, table.find('\n'))));
    int rows = 0;
    for (const std::string& l : w->lines) rows += l.find(" sine ") != std::string::npos;
    EXPECT_EQ(rows, static_cast<int>(o.plot.measured.front()->loops.size()));
    EXPECT_TRUE(pdf::hasLine(w->lines, "average per amplitude (thesis Table 6.1 style):"));
    EXPECT_TRUE(containsText(w->lines, "measured: synthetic_loops"));  // the plots' legend
    expectFieldStatements(*w, d, o);
}

TEST(DatasheetPdf, DesignWithErrorsListsThemAndExportsNoField) {
    const auto w = written(withErrors(), dated());
    EXPECT_TRUE(containsText(w->lines, "Error [directions.x.calibration.k_dyn]"));
    EXPECT_TRUE(containsText(w->lines, "Not exported: the design has errors"));
    EXPECT_FALSE(containsText(w->lines, "FIELD/1"));
}

// Issue 25 item 3: no 17-digit values on the first page (the FIELD statements on page 2
// carry every digit on purpose).
TEST(DatasheetPdf, FittedInputsReadWithTheirDigits) {
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("fitted.pdf")).toStdString();
    writeDatasheetPdf(fittedDesign(), dated(), path);
    const std::vector<std::string> page1 = pdf::lines(pdf::text(path, 1, 1));
    EXPECT_TRUE(pdf::hasLine(page1, "fqs 0.01199 Hz"));
    EXPECT_TRUE(pdf::hasLine(page1, "Kqs 4009 N/mm"));
    EXPECT_TRUE(pdf::hasLine(page1, "K 2704 N/mm"));
    const std::regex longNumber("[0-9]{8,}|[0-9]*\\.[0-9]{7,}");
    for (const std::string& l : page1) EXPECT_FALSE(std::regex_search(l, longNumber)) << l;
}

TEST(DatasheetPdf, NoModelledDirectionIsRefused) {
    EXPECT_THROW(datasheetPdf(core::Design{}, dated()), core::InputError);
}

TEST(DatasheetPdf, UnwritablePathLeavesNoFile) {
    QTemporaryDir dir;
    const fs::path out = fs::path(dir.path().toStdString()) / "missing-folder" / "sheet.pdf";
    EXPECT_THROW(writeDatasheetPdf(core::defaultDesign(), dated(), out), core::InputError);
    EXPECT_FALSE(fs::exists(out));
}

// ---- the layout ----

struct LayoutCase {
    const char* name;
    core::Design design;
    core::DatasheetOptions options;
    int pages;  // expected page count
};

class DatasheetLayout : public ::testing::TestWithParam<LayoutCase> {};

bool overlap(const QRectF& a, const QRectF& b) {
    return a.intersects(b) && a.intersected(b).width() > 0.05 && a.intersected(b).height() > 0.05;
}

// The layout's own boxes: every line of text inside the margins, on no other line and
// on no plot.
TEST_P(DatasheetLayout, NoTextOverlapsOrLeavesThePage) {
    const DatasheetPdf sheet =
        renderDatasheet(core::datasheetContent(GetParam().design, GetParam().options));
    ASSERT_EQ(static_cast<int>(sheet.pages.size()), GetParam().pages);
    const QRectF inside(kDatasheetMarginPt - 0.01, kDatasheetMarginPt - 0.01,
                        kDatasheetPageWidthPt - 2 * kDatasheetMarginPt + 0.02,
                        kDatasheetPageHeightPt - kDatasheetMarginPt);
    for (std::size_t p = 0; p < sheet.pages.size(); ++p) {
        const DatasheetPageBoxes& page = sheet.pages[p];
        EXPECT_GT(page.text.size(), 5u);
        for (std::size_t i = 0; i < page.text.size(); ++i) {
            const QRectF& a = page.text[i];
            EXPECT_TRUE(inside.contains(a))
                << "page " << p + 1 << " box " << i << " at " << a.x() << "," << a.y() << " "
                << a.width() << "x" << a.height();
            for (std::size_t j = i + 1; j < page.text.size(); ++j)
                EXPECT_FALSE(overlap(a, page.text[j]))
                    << "page " << p + 1 << ": boxes " << i << " and " << j << " at " << a.x() << ","
                    << a.y() << " and " << page.text[j].x() << "," << page.text[j].y();
            for (const QRectF& plot : page.plots)
                EXPECT_FALSE(overlap(a, plot)) << "page " << p + 1 << " box " << i << " on a plot";
        }
        for (const QRectF& plot : page.plots) EXPECT_TRUE(inside.contains(plot));
    }
}

// A word's box is its font's full line height: the glyphs are in the middle of it.
QRectF glyphs(const pdf::Word& w) {
    const double h = w.yMax - w.yMin;
    return QRectF(w.xMin + 0.2, w.yMin + 0.22 * h, w.xMax - w.xMin - 0.4, 0.56 * h);
}

// The check below sees text drawn over text (a 17-digit value over its label, as the old
// sheet had it): two strings drawn 3 pt apart on one line read back as overlapping words.
TEST(DatasheetLayoutCheck, SeesTextOnText) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("overlap.pdf"));
    {
        QPdfWriter writer(path);
        writer.setResolution(72);
        QPainter p(&writer);
        QFont f(QStringLiteral("DejaVu Sans"));
        f.setPointSizeF(7.0);
        p.setFont(f);
        p.drawText(QPointF(100, 100), QStringLiteral("K_qs"));
        p.drawText(QPointF(103, 100), QStringLiteral("4008.7753105309307"));
        p.drawText(QPointF(100, 200), QStringLiteral("apart"));
        p.drawText(QPointF(200, 200), QStringLiteral("apart"));
    }
    const std::vector<pdf::Word> words = pdf::words(path.toStdString());
    ASSERT_EQ(words.size(), 4u);
    EXPECT_TRUE(overlap(glyphs(words[0]), glyphs(words[1])));
    EXPECT_FALSE(overlap(glyphs(words[2]), glyphs(words[3])));
}

// The PDF read back: every word (the plots' tick labels, legends and titles too) inside
// the page with a margin, and no two words on top of each other.
TEST_P(DatasheetLayout, WordsReadBackApartAndOnThePage) {
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("sheet.pdf")).toStdString();
    writeDatasheetPdf(GetParam().design, GetParam().options, path);
    std::vector<pdf::Page> pages;
    const std::vector<pdf::Word> words = pdf::words(path, &pages);
    ASSERT_EQ(static_cast<int>(pages.size()), GetParam().pages);
    ASSERT_GT(words.size(), 200u);
    for (std::size_t i = 0; i < words.size(); ++i) {
        const pdf::Word& w = words[i];
        const pdf::Page& page = pages[static_cast<std::size_t>(w.page - 1)];
        EXPECT_TRUE(w.xMin >= 20.0 && w.xMax <= page.width - 20.0 && w.yMin >= 20.0 &&
                    w.yMax <= page.height - 10.0)
            << "'" << w.text << "' on page " << w.page << " at " << w.xMin << "," << w.yMin;
        for (std::size_t j = i + 1; j < words.size() && words[j].page == w.page; ++j)
            EXPECT_FALSE(overlap(glyphs(w), glyphs(words[j])))
                << "'" << w.text << "' and '" << words[j].text << "' on page " << w.page << " at "
                << w.xMin << "," << w.yMin << " and " << words[j].xMin << "," << words[j].yMin;
    }
}

INSTANTIATE_TEST_SUITE_P(Designs, DatasheetLayout,
                         ::testing::Values(LayoutCase{"Default", core::defaultDesign(), dated(), 2},
                                           LayoutCase{"Fitted", fittedDesign(), dated(), 2},
                                           LayoutCase{"SixDirections", sixDirections(), dated(), 3},
                                           LayoutCase{"Measured", core::defaultDesign(),
                                                      withMeasured(), 2},
                                           LayoutCase{"Errors", withErrors(), dated(), 2}),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace bushing::ui::test
