#pragma once
// A small PDF 1.4 writer (internal): A4 pages of text in the base-14 fonts and line
// drawings, enough for a datasheet. No fonts are embedded: Helvetica, Helvetica-Bold and
// Courier with WinAnsiEncoding, and Symbol for the Greek letters and signs WinAnsi lacks
// (so "phi" and "delta" are real glyphs, never a garbled byte). Content streams are not
// compressed, numbers are written with a fixed precision, and nothing depends on the clock
// or the locale: the same document gives the same bytes.
//
// Coordinates are PDF points (1/72 in) from the bottom left of the page.
#include <deque>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bushing::core::pdf {

inline constexpr double kA4WidthPt = 595.0;
inline constexpr double kA4HeightPt = 842.0;

enum class Font { Helvetica, HelveticaBold, Courier, Symbol };

struct Rgb {
    double r = 0.0, g = 0.0, b = 0.0;  // each 0..1
};
// From 0..255 components.
constexpr Rgb rgb255(int r, int g, int b) {
    return {r / 255.0, g / 255.0, b / 255.0};
}

enum class Align { Left, Center, Right };
enum class Dash { Solid, Dashed, Dotted };

struct TextStyle {
    Font font = Font::Helvetica;
    double sizePt = 8.0;
    Rgb color;
};

struct Stroke {
    double widthPt = 0.5;
    Rgb color;
    Dash dash = Dash::Solid;
};

// Text is UTF-8 with one piece of markup: <sub>...</sub> (a subscript), as the input
// table's symbols are written ("K<sub>qs</sub>"). Unicode subscript digits are drawn as
// subscripts too. Characters neither WinAnsi nor the Symbol map hold are drawn as '?' and
// counted (Document::unencodable), so a test can insist there are none.

// Width [pt] of a text as text() draws it.
double textWidth(std::string_view text, const TextStyle& style);

// The drawing commands of one page (its content stream).
class Page {
  public:
    // Baseline at y; x is the left end, the centre or the right end per `align`.
    void text(double x, double y, std::string_view text, const TextStyle& style,
              Align align = Align::Left);
    // Turned 90 degrees counter-clockwise (reads bottom to top), centred on (x, y)
    // along its length; y is the centre, x the baseline.
    void textVertical(double x, double y, std::string_view text, const TextStyle& style);
    void line(double x0, double y0, double x1, double y1, const Stroke& s);
    // A polyline through (x[i], y[i]); points that are not finite break it.
    void polyline(const std::vector<double>& x, const std::vector<double>& y, const Stroke& s);
    void rect(double x, double y, double w, double h, const Stroke& s);
    void fillRect(double x, double y, double w, double h, const Rgb& fill);
    // Small filled circles (data markers) of radius r; points that are not finite are
    // skipped.
    void dot(double x, double y, double r, const Rgb& fill);
    void dots(const std::vector<double>& x, const std::vector<double>& y, double r,
              const Rgb& fill);
    // Everything drawn until endClip() is clipped to the rectangle.
    void beginClip(double x, double y, double w, double h);
    void endClip();

    const std::string& content() const { return content_; }
    int unencodable() const { return unencodable_; }

  private:
    void setStroke(const Stroke& s);
    void textAt(const std::string& matrix, std::string_view text, const TextStyle& style);
    std::string content_;
    int unencodable_ = 0;
};

struct DocumentInfo {
    std::string title;     // UTF-8
    std::string producer;  // UTF-8
    // PDF date string ("D:20260101000000Z"); empty: no CreationDate (the output then
    // depends on nothing but the pages).
    std::string creationDate;
};

class Document {
  public:
    Page& addPage();  // A4 portrait; the reference stays valid as pages are added
    std::size_t pageCount() const { return pages_.size(); }
    Page& page(std::size_t i) { return pages_.at(i); }
    // Characters drawn as '?' on all pages.
    int unencodable() const;
    // The whole file: header, objects, xref table with the byte offset of every object,
    // trailer, startxref.
    std::string bytes(const DocumentInfo& info) const;

  private:
    std::deque<Page> pages_;
};

// ---- plots ----

struct PlotSeries {
    std::string name;  // legend text (markup as text()); empty: not in the legend
    std::vector<double> x, y;
    Stroke stroke;
    bool line = true;      // false: markers only
    bool markers = false;  // a dot at each point
    bool rightAxis = false;
};

// A vertical marker line at x with a label at its top.
struct PlotMarkLine {
    double x = 0.0;
    std::string label;
    Rgb color = rgb255(120, 120, 120);
};

enum class LegendCorner { TopLeft, TopRight, BottomRight, TopCenter };

struct PlotSpec {
    double x = 0.0, y = 0.0, w = 200.0, h = 150.0;  // the whole cell, labels included
    std::string title, xLabel, yLabel, y2Label;
    bool xLog = false;
    bool symmetricX = false, symmetricY = false;  // ranges symmetric about 0
    bool yFromZero = false;                       // the y axis starts at 0 (non-negative data)
    // Fixed x range (both > 0 on a log axis); lo >= hi: from the data.
    std::pair<double, double> xSpan{0.0, 0.0};
    double headroom = 0.0;  // extra space above the data, as a fraction of its span (legend)
    std::vector<PlotSeries> series;
    std::vector<PlotMarkLine> marks;
    LegendCorner legend = LegendCorner::TopLeft;
    std::string message;  // drawn in the plot box when there is nothing to plot
};

// Round tick values covering [lo, hi]: steps of 1, 2 or 5 times a power of ten, about
// `target` of them (linear); decades, with 2 and 5 between over at most 2.5 decades (log).
std::vector<double> linearTicks(double lo, double hi, int target = 5);
std::vector<double> logTicks(double lo, double hi);
// A tick label: the shortest of %g forms that shows the step ("0.5", "1000", "1e+04").
std::string tickLabel(double v, double step);

// Axes, grid, ticks and their labels, axis titles, the series clipped to the plot box,
// the marker lines and a legend in its corner.
void drawPlot(Page& page, const PlotSpec& plot);

}  // namespace bushing::core::pdf
