#pragma once
// The one wrapper around QCustomPlot. A PlotView shows plain data (Series: x/y vectors
// with a style) under fixed axes; the typed plots (LoopPlot, SweepPlot, ...) turn core
// results into Series and nothing else in the window touches QCustomPlot.
#include <QColor>
#include <QPicture>
#include <QSize>
#include <QString>
#include <QWidget>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

class QCustomPlot;
class QCPAbstractPlottable;
class QCPTextElement;
class QContextMenuEvent;
class QResizeEvent;

namespace bushing::ui {

enum class LineStyle { Solid, Dashed, Dotted, DashDot, None };

// Marker of a series with `markers`: Default is the calibration-target style (white
// filled diamond on graphs, circle on parametric curves); the others are for measured
// points, drawn at `markerSizePx` (0: 5 px).
enum class MarkerShape { Default, Disc, Circle, Square, Triangle, Cross };

struct Series {
    QString name{};         // legend text (and CSV curve name)
    std::vector<double> x;  // in the unit of the plot's x axis
    std::vector<double> y;  // in the unit of the axis it is drawn against
    QColor color;
    LineStyle line = LineStyle::Solid;
    double widthPx = 2.0;
    bool markers = false;  // draw every sample as a marker (calibration targets)
    MarkerShape markerShape = MarkerShape::Default;  // with `markers`
    double markerSizePx = 0.0;                       // 0: the shape's default size
    bool parametric = false;  // keep sample order (closed loops); otherwise x increases
    bool rightAxis = false;   // against the right value axis
    bool stale = false;       // from the last valid model: drawn light grey
    bool inLegend = true;

    bool operator==(const Series&) const = default;
};

// An annotation line across the whole plot: inside the axis ranges, not exported.
struct ReferenceLine {
    bool vertical = true;  // at x = value; else at y = value (left axis)
    double value = 0.0;
    QString label;
    QColor color;

    bool operator==(const ReferenceLine&) const = default;
};

struct PlotContent {
    std::vector<Series> series;
    std::vector<ReferenceLine> lines;
    std::optional<std::pair<double, double>> xSpan;  // x range to show besides the data
    QString placeholder;  // shown low in the middle, in grey, when not empty (nothing to show)
    QString message;      // when not empty, shown in red after the title: "Loss angle - <message>"

    bool operator==(const PlotContent&) const = default;
};

struct PlotAxes {
    QString title{};
    QString exportName{};  // file stem for exports: "hysteresis_loops"
    QString xLabel{};      // with units: "Displacement x [mm]"
    QString yLabel{};
    QString y2Label{};  // right axis (shown when not empty; it starts at zero)
    bool xLog = false;
    bool symmetricX = false;  // ranges symmetric about zero
    bool symmetricY = false;
    bool yFromZero = false;  // left axis starts at zero
    Qt::Alignment legendCorner = Qt::AlignTop | Qt::AlignLeft;
    int legendColumns = 1;
    double headroom = 0.0;  // extra space above the data, as a fraction of its span (legend)
};

// Neutral grey for stale series and a colour-blind safe palette (Okabe-Ito) for the rest.
QColor staleColor();
QColor paletteColor(int index);

class PlotView : public QWidget {
    Q_OBJECT
  public:
    explicit PlotView(PlotAxes axes, QWidget* parent = nullptr);
    ~PlotView() override;

    const PlotAxes& axes() const { return axes_; }
    const PlotContent& content() const { return content_; }
    // Replaces what is drawn and queues one replot (none when it equals what is drawn).
    // Rescales to the data unless the user has zoomed or dragged the view (userView()):
    // that view is kept until resetView(). On screen a line is drawn through the samples
    // that change it by more than kDisplayTolerancePx (plot_decimation.hpp); content(), the
    // CSV export and the saved images keep every sample.
    void setContent(PlotContent content);
    // Draft quality while values stream in (a slider dragged): no antialiasing of the
    // curves and markers, QCustomPlot's fast polylines and square line ends. Back to full
    // quality, a plot drawn in draft replots (queued).
    void setDraftQuality(bool draft);
    bool draftQuality() const { return draft_; }
    // True from a change of what is drawn until the replot that shows it.
    bool replotPending() const { return replotPending_; }
    // Samples handed to QCustomPlot for the curves on screen (after display decimation).
    std::size_t drawnPointCount() const;
    // Replaces the axis titles (with units) after construction: the plot, its CSV export
    // and its image follow. `y2Label` only applies to a plot that has a right axis.
    void setAxisLabels(const QString& xLabel, const QString& yLabel, const QString& y2Label = {});
    // Number of curves currently drawn (series with data).
    int drawnCurveCount() const;
    // Current axis ranges [lower, upper] in axis units (for tests and exports).
    std::pair<double, double> xRange() const;
    std::pair<double, double> yRange() const;
    std::pair<double, double> y2Range() const;  // the right axis (when it has one)
    // Size of the area the axes span, in pixels.
    QSize axisRectSize() const;

    // Writes the plot as it is shown: PDF for a ".pdf" suffix, SVG for ".svg", PNG
    // (at twice the pixel size) otherwise. A plot not on screen (never shown, hidden) is
    // drawn at kDefaultImageSize.
    bool saveImage(const QString& path);
    static constexpr QSize kDefaultImageSize{800, 560};
    // The plot as saveImage() draws it (every sample, full quality), laid out at `size`
    // logical pixels and recorded as vector commands (searchable text): the datasheet
    // places the designer's plots on its pages with this.
    QPicture picture(const QSize& size);
    // The size saveImage() draws at: the widget's while it is shown, else the default.
    QSize imageSize() const;
    // The drawn curves as curve CSV text (curve_csv.hpp), put on the clipboard by the
    // context menu's "Copy data as CSV".
    QString curvesCsv() const;
    void copyCurvesToClipboard() const;
    // True once the user zoomed or dragged the view; autoscaling is off until resetView().
    bool userView() const { return userView_; }
    // Restores the ranges that fit the data (after zooming / dragging; double-click) and
    // autoscales again from then on.
    void resetView();

  signals:
    void redrawn();  // after each completed replot

  protected:
    void contextMenuEvent(QContextMenuEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    struct Drawn {
        QCPAbstractPlottable* plottable;
        std::size_t series;  // index in content_.series
    };
    void queueReplot();
    bool writeImage(const QString& path);
    void rebuild();
    void applyStyle(const Drawn& d) const;
    void applyQuality();
    // Hands the plottables their samples for the current axis rect and ranges: every sample
    // for an export (`full`), else display-decimated lines; nothing when that is already so.
    void updateDrawnData(bool full = false);
    void applyRanges();
    void fitFontsToSize();
    double legendHeadroom() const;  // headroom that keeps the data under a top legend

    PlotAxes axes_;
    PlotContent content_;
    QCustomPlot* plot_;
    QCPTextElement* title_;
    bool userView_ = false;       // the user zoomed or dragged: keep the ranges
    bool settingRanges_ = false;  // applyRanges() is changing them (not the user)
    double fontScale_ = 0.0;      // legend font size [pt] in use (fitFontsToSize)
    double headroomInUse_ = 0.0;  // headroom of the last applyRanges()
    int legendColumnsInUse_ = 0;  // legend columns in use (fitFontsToSize; 0: as constructed)
    bool built_ = false;          // rebuild() ran: content_ is what the plottables show
    bool draft_ = false;          // setDraftQuality()
    bool drawnInDraft_ = false;   // the last replot drew in draft quality
    bool replotPending_ = false;
    bool exporting_ = false;  // saveImage() is drawing: every sample, full quality
    std::vector<Drawn> drawn_;
    // Axis rect and ranges (x, y, y2) the plottables' data was decimated for (empty: every
    // sample); none while they hold no data.
    std::optional<std::vector<double>> dataScale_;
};

}  // namespace bushing::ui
