#include "bushing/ui/plot_view.hpp"

#include <qcustomplot.h>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMenu>
#include <QMessageBox>
#include <QResizeEvent>
#include <QSvgGenerator>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "bushing/ui/curve_csv.hpp"
#include "bushing/ui/plot_decimation.hpp"

namespace bushing::ui {

namespace {

struct Bounds {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v, bool positiveOnly) {
        if (!std::isfinite(v) || (positiveOnly && !(v > 0.0))) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool valid() const { return lo <= hi; }
};

// Range with a margin (and `headroom` of the span above); a flat or empty range still
// gets a visible span.
QCPRange padded(Bounds b, bool log, bool symmetric, bool fromZero, double headroom = 0.0) {
    if (!b.valid()) return log ? QCPRange(0.1, 100.0) : QCPRange(-1.0, 1.0);
    if (log) return QCPRange(b.lo / 1.15, b.hi * 1.15);
    if (symmetric) {
        const double m = std::max(std::abs(b.lo), std::abs(b.hi));
        b.lo = -m;
        b.hi = m;
    }
    if (fromZero) b.lo = std::min(0.0, b.lo);
    double span = b.hi - b.lo;
    if (span <= 0.0) span = std::max(1.0, std::abs(b.hi));
    const double margin = 0.06 * span;
    return QCPRange(fromZero && b.lo == 0.0 ? 0.0 : b.lo - margin, b.hi + margin + headroom * span);
}

Qt::PenStyle penStyle(LineStyle s) {
    switch (s) {
        case LineStyle::Solid:
            return Qt::SolidLine;
        case LineStyle::Dashed:
            return Qt::DashLine;
        case LineStyle::Dotted:
            return Qt::DotLine;
        case LineStyle::DashDot:
            return Qt::DashDotLine;
        case LineStyle::None:
            return Qt::NoPen;
    }
    return Qt::SolidLine;
}

// Scatter style of a measured-data marker shape (Default handled by the caller).
QCPScatterStyle measuredScatter(MarkerShape shape, const QColor& color, double sizePx) {
    const double size = sizePx > 0.0 ? sizePx : 5.0;
    QPen pen(color, 1.2);
    switch (shape) {
        case MarkerShape::Disc:
            return QCPScatterStyle(QCPScatterStyle::ssDisc, QPen(color, 0.0), QBrush(color), size);
        case MarkerShape::Circle:
            return QCPScatterStyle(QCPScatterStyle::ssCircle, pen, QBrush(Qt::white), size);
        case MarkerShape::Square:
            return QCPScatterStyle(QCPScatterStyle::ssSquare, pen, QBrush(Qt::white), size);
        case MarkerShape::Triangle:
            return QCPScatterStyle(QCPScatterStyle::ssTriangle, pen, QBrush(Qt::white), size);
        case MarkerShape::Cross:
            return QCPScatterStyle(QCPScatterStyle::ssCross, pen, Qt::NoBrush, size);
        case MarkerShape::Default:
            break;
    }
    return QCPScatterStyle(QCPScatterStyle::ssDisc, QPen(color, 0.0), QBrush(color), size);
}

QVector<double> toQVector(const std::vector<double>& v, std::size_t n) {
    return QVector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
}

QVector<double> picked(const std::vector<double>& v, const std::vector<std::size_t>& indices) {
    QVector<double> out;
    out.reserve(static_cast<qsizetype>(indices.size()));
    for (std::size_t i : indices) out.push_back(v[i]);
    return out;
}

void styleAxis(QCPAxis* axis, const QFont& labelFont, const QFont& tickFont) {
    axis->setLabelFont(labelFont);
    axis->setTickLabelFont(tickFont);
    axis->setBasePen(QPen(QColor(90, 90, 90)));
    axis->setTickPen(QPen(QColor(90, 90, 90)));
    axis->setSubTickPen(QPen(QColor(140, 140, 140)));
    axis->setLabelColor(QColor(40, 40, 40));
    axis->setTickLabelColor(QColor(60, 60, 60));
    axis->grid()->setPen(QPen(QColor(225, 225, 225), 1.0, Qt::SolidLine));
    axis->grid()->setSubGridPen(QPen(QColor(240, 240, 240), 1.0, Qt::SolidLine));
    axis->grid()->setZeroLinePen(QPen(QColor(185, 185, 185), 1.0));
    axis->setLabelPadding(3);
}

}  // namespace

QColor staleColor() {
    return QColor(178, 178, 178);
}

QColor paletteColor(int index) {
    static const QColor colors[] = {
        QColor(0, 114, 178), QColor(213, 94, 0),   QColor(0, 158, 115), QColor(204, 121, 167),
        QColor(230, 159, 0), QColor(86, 180, 233), QColor(0, 0, 0)};
    const int n = static_cast<int>(std::size(colors));
    return colors[((index % n) + n) % n];
}

PlotView::PlotView(PlotAxes axes, QWidget* parent)
    : QWidget(parent), axes_(std::move(axes)), plot_(new QCustomPlot(this)), title_(nullptr) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    setMinimumSize(260, 130);  // two rows beside the findings and a dock at 1280x720

    QFont base = font();
    QFont tickFont = base;
    QFont labelFont = base;
    QFont titleFont = base;
    titleFont.setBold(true);
    titleFont.setPointSizeF(base.pointSizeF() + 1.0);

    plot_->setBackground(QBrush(Qt::white));
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->setNoAntialiasingOnDrag(true);
    plot_->setContextMenuPolicy(Qt::NoContextMenu);
    plot_->plotLayout()->insertRow(0);
    title_ = new QCPTextElement(plot_, axes_.title, titleFont);
    title_->setTextColor(QColor(30, 30, 30));
    title_->setMargins(QMargins(0, 4, 0, 0));
    plot_->plotLayout()->addElement(0, 0, title_);

    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis, plot_->yAxis2})
        styleAxis(a, labelFont, tickFont);
    plot_->xAxis->setLabel(axes_.xLabel);
    plot_->yAxis->setLabel(axes_.yLabel);
    plot_->xAxis->grid()->setSubGridVisible(axes_.xLog);
    if (axes_.xLog) {
        plot_->xAxis->setScaleType(QCPAxis::stLogarithmic);
        auto ticker = QSharedPointer<QCPAxisTickerLog>::create();
        ticker->setSubTickCount(8);
        plot_->xAxis->setTicker(ticker);
        plot_->xAxis->setNumberFormat("gb");
    }
    if (!axes_.y2Label.isEmpty()) {
        plot_->yAxis2->setVisible(true);
        plot_->yAxis2->setLabel(axes_.y2Label);
        plot_->yAxis2->grid()->setVisible(false);
    }
    plot_->axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    plot_->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);

    QFont legendFont = base;
    legendFont.setPointSizeF(std::max(7.0, base.pointSizeF() - 1.0));
    plot_->legend->setVisible(true);
    plot_->legend->setFont(legendFont);
    plot_->legend->setBrush(QBrush(QColor(255, 255, 255, 215)));
    plot_->legend->setBorderPen(QPen(QColor(200, 200, 200)));
    plot_->legend->setRowSpacing(-2);
    plot_->legend->setMargins(QMargins(5, 3, 5, 3));
    plot_->legend->setIconSize(22, 10);
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, axes_.legendCorner);
    if (axes_.legendColumns > 1) {
        plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
        plot_->legend->setWrap(axes_.legendColumns);
        plot_->legend->setColumnSpacing(8);
    }
    legendColumnsInUse_ = std::max(1, axes_.legendColumns);

    // a change made while a replot runs queues the next one
    connect(plot_, &QCustomPlot::beforeReplot, this, [this] { replotPending_ = false; });
    connect(plot_, &QCustomPlot::afterReplot, this, &PlotView::redrawn);
    // after the layout, before drawing: the legend fits the axis rect just laid out (then
    // the legend is laid out again), and the lines are decimated for its pixels
    connect(plot_, &QCustomPlot::afterLayout, this, [this] {
        fitFontsToSize();
        if (exporting_) return;
        updateDrawnData();
        drawnInDraft_ = draft_;
    });
    connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });
    // a range change that applyRanges() did not make is the user's zoom or drag
    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis, plot_->yAxis2})
        connect(a, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this] {
            if (!settingRanges_) userView_ = true;
        });
}

PlotView::~PlotView() = default;

void PlotView::setContent(PlotContent content) {
    if (built_ && content == content_) return;  // nothing changed: no replot
    content_ = std::move(content);
    rebuild();
    if (!userView_) applyRanges();
    queueReplot();
}

void PlotView::queueReplot() {
    // Several changes before it: one replot. Not QCustomPlot's rpQueuedReplot, which
    // repaints the window at once from each plot's replot: the plot's buffer is redrawn
    // and the window repaints once for all the plots (and other widgets) that changed.
    if (replotPending_) return;
    replotPending_ = true;
    QMetaObject::invokeMethod(
        this,
        [this] {
            if (replotPending_) plot_->replot(QCustomPlot::rpQueuedRefresh);
        },
        Qt::QueuedConnection);
}

void PlotView::setDraftQuality(bool draft) {
    if (draft == draft_) return;
    draft_ = draft;
    applyQuality();
    if (!draft_ && drawnInDraft_) queueReplot();
}

void PlotView::applyQuality() {
    plot_->setPlottingHint(QCP::phFastPolylines, draft_);
    for (const Drawn& d : drawn_) applyStyle(d);
}

void PlotView::applyStyle(const Drawn& d) const {
    const Series& s = content_.series[d.series];
    QPen pen(s.stale ? staleColor() : s.color, s.widthPx, penStyle(s.line));
    // Round ends and joins at rest. In draft, square ends: fast polylines draw a solid line
    // as separate segments, which the raster engine fills directly without a stroker.
    pen.setCapStyle(draft_ ? Qt::SquareCap : Qt::RoundCap);
    pen.setJoinStyle(draft_ ? Qt::BevelJoin : Qt::RoundJoin);
    d.plottable->setPen(pen);
    d.plottable->setAntialiased(!draft_);
    d.plottable->setAntialiasedScatters(!draft_);
}

std::size_t PlotView::drawnPointCount() const {
    std::size_t n = 0;
    for (const Drawn& d : drawn_) {
        if (auto* curve = qobject_cast<QCPCurve*>(d.plottable))
            n += static_cast<std::size_t>(curve->dataCount());
        else if (auto* graph = qobject_cast<QCPGraph*>(d.plottable))
            n += static_cast<std::size_t>(graph->dataCount());
    }
    return n;
}

void PlotView::updateDrawnData(bool full) {
    const QRect r = plot_->axisRect()->rect();
    const bool decimate = !full && r.width() >= 40 && r.height() >= 40;  // laid out
    std::vector<double> scale;
    if (decimate) {
        scale = {double(r.left()), double(r.top()), double(r.width()), double(r.height())};
        for (const QCPAxis* a : {plot_->xAxis, plot_->yAxis, plot_->yAxis2}) {
            scale.push_back(a->range().lower);
            scale.push_back(a->range().upper);
        }
    }
    if (dataScale_ == scale) return;
    dataScale_ = scale;
    std::vector<double> px, py;
    for (const Drawn& d : drawn_) {
        const Series& s = content_.series[d.series];
        const std::size_t n = std::min(s.x.size(), s.y.size());
        std::vector<std::size_t> keep;
        if (decimate && s.line != LineStyle::None && !s.markers) {  // markers: every one
            const QCPAxis* valueAxis = s.rightAxis ? plot_->yAxis2 : plot_->yAxis;
            px.resize(n);
            py.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                px[i] = plot_->xAxis->coordToPixel(s.x[i]);
                py[i] = valueAxis->coordToPixel(s.y[i]);
            }
            keep = displayPointIndices(px, py, kDisplayTolerancePx);
        }
        const bool all = keep.empty() || keep.size() == n;
        const QVector<double> x = all ? toQVector(s.x, n) : picked(s.x, keep);
        const QVector<double> y = all ? toQVector(s.y, n) : picked(s.y, keep);
        if (auto* curve = qobject_cast<QCPCurve*>(d.plottable))
            curve->setData(x, y);
        else if (auto* graph = qobject_cast<QCPGraph*>(d.plottable))
            graph->setData(x, y, true);
    }
}

void PlotView::setAxisLabels(const QString& xLabel, const QString& yLabel, const QString& y2Label) {
    if (xLabel == axes_.xLabel && yLabel == axes_.yLabel &&
        (axes_.y2Label.isEmpty() || y2Label.isEmpty() || y2Label == axes_.y2Label))
        return;
    axes_.xLabel = xLabel;
    axes_.yLabel = yLabel;
    plot_->xAxis->setLabel(xLabel);
    plot_->yAxis->setLabel(yLabel);
    if (!axes_.y2Label.isEmpty() && !y2Label.isEmpty()) {
        axes_.y2Label = y2Label;
        plot_->yAxis2->setLabel(y2Label);
    }
    queueReplot();
}

int PlotView::drawnCurveCount() const {
    return plot_->plottableCount();
}

std::pair<double, double> PlotView::xRange() const {
    return {plot_->xAxis->range().lower, plot_->xAxis->range().upper};
}

std::pair<double, double> PlotView::yRange() const {
    return {plot_->yAxis->range().lower, plot_->yAxis->range().upper};
}

std::pair<double, double> PlotView::y2Range() const {
    return {plot_->yAxis2->range().lower, plot_->yAxis2->range().upper};
}

QSize PlotView::axisRectSize() const {
    return plot_->axisRect()->rect().size();
}

void PlotView::rebuild() {
    plot_->clearPlottables();
    plot_->clearItems();
    drawn_.clear();
    dataScale_.reset();  // the new plottables get their samples after the next layout
    built_ = true;
    for (std::size_t index = 0; index < content_.series.size(); ++index) {
        const Series& s = content_.series[index];
        const std::size_t n = std::min(s.x.size(), s.y.size());
        if (n == 0) continue;
        QCPAxis* valueAxis = s.rightAxis ? plot_->yAxis2 : plot_->yAxis;
        const QColor color = s.stale ? staleColor() : s.color;
        QCPAbstractPlottable* plottable = nullptr;
        if (s.parametric) {
            auto* curve = new QCPCurve(plot_->xAxis, valueAxis);
            if (s.line == LineStyle::None) curve->setLineStyle(QCPCurve::lsNone);
            if (s.markers && s.markerShape != MarkerShape::Default)
                curve->setScatterStyle(measuredScatter(s.markerShape, color, s.markerSizePx));
            else if (s.markers)
                curve->setScatterStyle(
                    QCPScatterStyle(QCPScatterStyle::ssCircle, color, Qt::white, 8));
            plottable = curve;
        } else {
            QCPGraph* graph = plot_->addGraph(plot_->xAxis, valueAxis);
            if (s.line == LineStyle::None) graph->setLineStyle(QCPGraph::lsNone);
            if (s.markers && s.markerShape != MarkerShape::Default) {
                graph->setScatterStyle(measuredScatter(s.markerShape, color, s.markerSizePx));
            } else if (s.markers) {
                QPen markerPen(color, 2.0);
                graph->setScatterStyle(
                    QCPScatterStyle(QCPScatterStyle::ssDiamond, markerPen, QBrush(Qt::white), 11));
            }
            plottable = graph;
        }
        plottable->setName(s.name);
        if (!s.inLegend) plottable->removeFromLegend();
        drawn_.push_back({plottable, index});
        applyStyle(drawn_.back());
    }
    QFont small = font();
    small.setPointSizeF(std::max(7.0, small.pointSizeF() - 1.0));
    for (const ReferenceLine& r : content_.lines) {
        auto* line = new QCPItemStraightLine(plot_);
        line->setPen(QPen(r.color, 1.0, Qt::DashLine));
        line->setClipToAxisRect(true);
        if (r.vertical) {
            line->point1->setCoords(r.value, 0.0);
            line->point2->setCoords(r.value, 1.0);
        } else {
            line->point1->setCoords(0.0, r.value);
            line->point2->setCoords(1.0, r.value);
        }
        if (r.label.isEmpty()) continue;
        auto* label = new QCPItemText(plot_);
        label->setText(r.label);
        label->setFont(small);
        label->setColor(r.color);
        label->setClipToAxisRect(true);
        label->setPadding(QMargins(2, 1, 2, 1));
        if (r.vertical) {  // written down along the line from the top: labels never collide
            label->position->setTypeX(QCPItemPosition::ptPlotCoords);
            label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
            label->position->setCoords(r.value, 0.0);
            label->setRotation(90.0);
            label->setPositionAlignment(Qt::AlignTop | Qt::AlignLeft);
        } else {
            label->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
            label->position->setTypeY(QCPItemPosition::ptPlotCoords);
            label->position->setCoords(1.0, r.value);
            label->setPositionAlignment(Qt::AlignBottom | Qt::AlignRight);
        }
    }
    if (!content_.placeholder.isEmpty()) {
        auto* text = new QCPItemText(plot_);
        text->setText(content_.placeholder);
        text->setFont(font());
        text->setColor(QColor(120, 120, 120));
        text->position->setType(QCPItemPosition::ptAxisRectRatio);
        text->position->setCoords(0.5, 0.8);  // low: targets sit higher up
        text->setPositionAlignment(Qt::AlignCenter);
        text->setTextAlignment(Qt::AlignCenter);
    }
    plot_->legend->setVisible(plot_->legend->itemCount() > 0);
    if (content_.message.isEmpty()) {
        title_->setText(axes_.title);
        title_->setTextColor(QColor(30, 30, 30));
    } else {
        title_->setText(axes_.title + QStringLiteral(" \u2014 ") + content_.message);
        title_->setTextColor(QColor(176, 0, 32));
    }
}

void PlotView::applyRanges() {
    Bounds x, y, y2;
    for (const Series& s : content_.series) {
        const std::size_t n = std::min(s.x.size(), s.y.size());
        for (std::size_t i = 0; i < n; ++i) {
            x.add(s.x[i], axes_.xLog);
            (s.rightAxis ? y2 : y).add(s.y[i], false);
        }
    }
    for (const ReferenceLine& r : content_.lines)
        (r.vertical ? x : y).add(r.value, r.vertical && axes_.xLog);
    if (content_.xSpan) {
        x.add(content_.xSpan->first, axes_.xLog);
        x.add(content_.xSpan->second, axes_.xLog);
    }
    settingRanges_ = true;
    plot_->xAxis->setRange(padded(x, axes_.xLog, axes_.symmetricX, false));
    headroomInUse_ = legendHeadroom();
    plot_->yAxis->setRange(padded(y, false, axes_.symmetricY, axes_.yFromZero, headroomInUse_));
    if (plot_->yAxis2->visible())
        plot_->yAxis2->setRange(padded(y2, false, false, true, headroomInUse_));
    settingRanges_ = false;
}

void PlotView::resetView() {
    userView_ = false;
    applyRanges();
    queueReplot();
}

QSize PlotView::imageSize() const {
    // a plot never shown (or squeezed below its minimum) has no useful size of its own
    const QSize shown = plot_->size();
    if (isVisible() && shown.width() >= minimumWidth() && shown.height() >= minimumHeight())
        return shown;
    return kDefaultImageSize;
}

bool PlotView::saveImage(const QString& path) {
    // a file gets every sample at full quality; the screen's decimated data follows at the
    // next layout (the plot is drawn with every sample until then)
    exporting_ = true;
    const bool draft = draft_;
    draft_ = false;
    if (draft) applyQuality();
    updateDrawnData(true);
    const bool ok = writeImage(path);
    draft_ = draft;
    if (draft) applyQuality();
    exporting_ = false;
    return ok;
}

QPicture PlotView::picture(const QSize& size) {
    exporting_ = true;
    const bool draft = draft_;
    draft_ = false;
    if (draft) applyQuality();
    updateDrawnData(true);
    const auto record = [&] {
        QPicture picture;
        QCPPainter painter;
        if (painter.begin(&picture)) {
            painter.setMode(QCPPainter::pmVectorized);
            plot_->toPainter(&painter, size.width(), size.height());
            painter.end();
        }
        return picture;
    };
    // the first drawing lays the plot out at `size` (the legend fits it), the ranges follow
    record();
    if (!userView_) applyRanges();
    updateDrawnData(true);
    QPicture picture = record();
    draft_ = draft;
    if (draft) applyQuality();
    exporting_ = false;
    return picture;
}

bool PlotView::writeImage(const QString& path) {
    const QSize size = imageSize();
    if (path.endsWith(QStringLiteral(".pdf"), Qt::CaseInsensitive))
        return plot_->savePdf(path, size.width(), size.height());
    if (path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(axes_.title);
        QCPPainter painter;
        if (!painter.begin(&svg)) return false;
        plot_->toPainter(&painter, size.width(), size.height());
        return painter.end() && QFileInfo(path).size() > 0;
    }
    return plot_->savePng(path, size.width(), size.height(), 2.0);
}

QString PlotView::curvesCsv() const {
    return QString::fromStdString(core::curvesToCsv(plottedCurves(axes_, content_)));
}

void PlotView::copyCurvesToClipboard() const {
    QGuiApplication::clipboard()->setText(curvesCsv());
}

void PlotView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    queueReplot();  // lays out at the new size, fits the legend
}

// At a high scale factor (or in a small window) the plots get few logical pixels while
// the fonts keep their point size: the legend shrinks its font (a little), then gives up
// extra columns, then shrinks down to 6 pt until it fits inside the axis rect, never over
// the axes, their tick labels or titles.
void PlotView::fitFontsToSize() {
    QCPLegend* legend = plot_->legend;
    const QRect r = plot_->axisRect()->rect();
    if (legend->itemCount() == 0 || r.width() < 40 || r.height() < 40) return;  // not laid out
    const double base = std::max(7.0, font().pointSizeF() - 1.0);
    const double maxHeight = 0.62 * r.height();      // the curves keep the rest
    std::vector<std::pair<int, double>> candidates;  // (columns, font size [pt]), best first
    const int columns = std::max(1, axes_.legendColumns);
    for (double pt = base; pt >= base - 1.5 && pt >= 6.0; pt -= 0.5)
        candidates.emplace_back(columns, pt);
    for (int c = columns - 1; c >= 1; --c)
        for (double pt = base; pt >= 6.0; pt -= 0.5) candidates.emplace_back(c, pt);
    for (double pt = base - 2.0; pt >= 6.0; pt -= 0.5) candidates.emplace_back(columns, pt);
    const double beforePt = fontScale_;
    const int beforeColumns = legendColumnsInUse_;
    for (const auto& [c, pt] : candidates) {
        if (pt != fontScale_) {
            QFont f = font();
            f.setPointSizeF(pt);
            legend->setFont(f);
            const double scale = pt / base;
            legend->setIconSize(static_cast<int>(std::lround(22 * scale)),
                                static_cast<int>(std::lround(10 * scale)));
            fontScale_ = pt;
        }
        if (c != legendColumnsInUse_) {
            legend->setWrap(c > 1 ? c : 0);  // before the rearranging fill order
            legend->setFillOrder(c > 1 ? QCPLayoutGrid::foColumnsFirst
                                       : QCPLayoutGrid::foRowsFirst);
            legendColumnsInUse_ = c;
        }
        const QSize hint = legend->minimumOuterSizeHint();
        if (hint.width() <= r.width() - 8 && hint.height() <= maxHeight) break;
    }
    if (fontScale_ != beforePt || legendColumnsInUse_ != beforeColumns)
        plot_->axisRect()->insetLayout()->update(QCPLayoutElement::upLayout);
    // the room above the data follows the legend's height: redo the ranges once
    if (!userView_ && std::abs(legendHeadroom() - headroomInUse_) > 0.02) {
        applyRanges();
        queueReplot();
    }
}

double PlotView::legendHeadroom() const {
    const QCPLegend* legend = plot_->legend;
    const QRect r = plot_->axisRect()->rect();
    if (axes_.headroom <= 0.0 || !(axes_.legendCorner & Qt::AlignTop) || !legend->visible() ||
        r.height() < 40)
        return axes_.headroom;
    // top fraction f of the axis rect under the legend (and its inset margin); the data
    // (span s) is padded 6 % below and above, so the free top is (0.06 + h) / (1.12 + h)
    const double f = std::min(0.7, (legend->minimumOuterSizeHint().height() + 14.0) / r.height());
    return std::max(axes_.headroom, (1.12 * f - 0.06) / (1.0 - f));
}

void PlotView::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    menu.addAction(QStringLiteral("Copy data as CSV"), this, [this] { copyCurvesToClipboard(); });
    menu.addAction(QStringLiteral("Export curves as CSV\u2026"), this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, QStringLiteral("Export %1").arg(axes_.title), axes_.exportName + ".csv",
            QStringLiteral("CSV files (*.csv)"));
        if (path.isEmpty()) return;
        QString error;
        if (!writeCurvesCsv(path, plottedCurves(axes_, content_), &error))
            QMessageBox::warning(this, QStringLiteral("Export failed"), error);
    });
    menu.addAction(QStringLiteral("Save image (PNG, PDF, SVG)\u2026"), this, [this] {
        QString filter;
        QString path = QFileDialog::getSaveFileName(
            this, QStringLiteral("Save %1").arg(axes_.title), axes_.exportName + ".png",
            QStringLiteral("PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)"),
            &filter);
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty())
            path += filter.startsWith(QStringLiteral("PDF"))   ? QStringLiteral(".pdf")
                    : filter.startsWith(QStringLiteral("SVG")) ? QStringLiteral(".svg")
                                                               : QStringLiteral(".png");
        if (!saveImage(path))
            QMessageBox::warning(this, QStringLiteral("Save failed"),
                                 QStringLiteral("Cannot write %1").arg(path));
    });
    menu.addSeparator();
    menu.addAction(QStringLiteral("Reset view (double-click)"), this, [this] { resetView(); });
    menu.exec(event->globalPos());
}

}  // namespace bushing::ui
