#pragma once
// The datasheet's A4 pages (core/datasheet.hpp says what is on them), laid out and drawn
// with Qt: text and tables by QPainter on a QPdfWriter (embedded fonts, searchable text),
// the five plots by the designer's own plot classes (PlotPanel, PlotView::picture()), so a
// change of a plot's look or content shows in the window and on the sheet alike.
// Needs a QApplication (widgets are made, offscreen) and runs on the GUI thread; the
// content (core::datasheetContent) may be computed in a worker beforehand.
#include <QByteArray>
#include <QRectF>
#include <filesystem>
#include <memory>
#include <vector>

#include "bushing/core/export/datasheet.hpp"

namespace bushing::ui {

// Where the layout put things on one page, in points from the page's top left corner.
struct DatasheetPageBoxes {
    std::vector<QRectF> text;   // every line of text drawn outside the plots
    std::vector<QRectF> plots;  // the plots' frames
};

struct DatasheetPdf {
    QByteArray bytes;                       // the PDF file (A4 portrait)
    std::vector<DatasheetPageBoxes> pages;  // one per page, in order
};

// Page geometry [pt]: A4 and the margins every text box stays inside.
inline constexpr double kDatasheetPageWidthPt = 595.276;
inline constexpr double kDatasheetPageHeightPt = 841.89;
inline constexpr double kDatasheetMarginPt = 36.0;    // left, right and top
inline constexpr double kDatasheetFooterPt = 14.0;    // page bottom to the footer's base
inline constexpr double kDatasheetBodyBottomPt = 40;  // page bottom to the body's end

// Lays out and draws the sheet of `content`.
DatasheetPdf renderDatasheet(const core::DatasheetContent& content);

// core::datasheetContent(design, options) drawn: the PDF file's bytes. Throws
// core::InputError when the design models no direction.
QByteArray datasheetPdf(const core::Design& design, const core::DatasheetOptions& options);

// The same written atomically to `path` (core::writeFileAtomically: the previous file
// survives any failure); core::InputError naming the path on failure.
void writeDatasheetPdf(const core::Design& design, const core::DatasheetOptions& options,
                       const std::filesystem::path& path);
// Writes a sheet already rendered (the designer computes the content off the GUI thread).
void writeDatasheetPdf(const DatasheetPdf& sheet, const std::filesystem::path& path);

// For a program without windows (bushing-cli datasheet): while it lives there is a
// QApplication, made on the offscreen platform unless QT_QPA_PLATFORM names another one;
// nothing is made when the program already has one.
class OffscreenApplication {
  public:
    OffscreenApplication();
    ~OffscreenApplication();
    OffscreenApplication(const OffscreenApplication&) = delete;
    OffscreenApplication& operator=(const OffscreenApplication&) = delete;

  private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace bushing::ui
