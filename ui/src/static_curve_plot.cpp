#include "bushing/ui/static_curve_plot.hpp"

#include <cmath>

#include "bushing/ui/loop_plot.hpp"

namespace bushing::ui {

StaticCurvePlot::StaticCurvePlot(QWidget* parent)
    : PlotView({.title = QStringLiteral("Static curve"),
                .exportName = QStringLiteral("static_curve"),
                .xLabel = QStringLiteral("Deflection x [mm]"),
                .yLabel = QStringLiteral("Force F [N]"),
                .symmetricX = true,
                .symmetricY = true,
                // an odd curve runs from the bottom left to the top right (x1, x2 and the
                // cap are marked at positive deflections): the top left stays free for a
                // legend of short names
                .legendCorner = Qt::AlignTop | Qt::AlignLeft},
               parent) {}

void StaticCurvePlot::setTitles(const AxisTitles& titles) {
    setAxisLabels(QString::fromStdString(titles.deflection), QString::fromStdString(titles.force));
}

void StaticCurvePlot::setCurve(const StaticCurveData& curve, const core::ElasticParameters& p,
                               const StaticCurveData* backbone, const QString& invalidMessage) {
    PlotContent c;
    if (backbone && !backbone->backboneForceN.empty()) {
        Series b;
        b.name = QStringLiteral("elastic + friction");  // the backbone; short: a narrow legend
        b.x = backbone->displacementMm;
        b.y = backbone->backboneForceN;
        b.color = paletteColor(2);
        b.widthPx = 2.2;
        b.stale = !invalidMessage.isEmpty();
        c.series.push_back(std::move(b));
    }
    c.message = invalidMessage;
    Series force;
    force.name = QStringLiteral("elastic");
    force.x = curve.displacementMm;
    force.y = curve.elasticForceN;
    force.color = paletteColor(0);
    force.widthPx = 1.6;
    if (!curve.rubber) {  // a straight spring: no hardening onsets, no cap
        force.name = QStringLiteral("spring");
        c.series.push_back(std::move(force));
        setContent(std::move(c));
        return;
    }
    c.series.push_back(std::move(force));
    const double range = curve.displacementMm.empty() ? 0.0 : curve.displacementMm.back();
    if (p.kind == core::ElasticKind::Table) {  // the points the curve passes through
        Series points;
        points.name = QStringLiteral("table points");
        for (const core::ElasticPoint& pt : curve.tablePoints) {
            points.x.push_back(pt.deflectionMm);
            points.y.push_back(pt.forceN);
        }
        points.color = paletteColor(0);
        points.line = LineStyle::None;
        points.markers = true;
        points.markerShape = MarkerShape::Circle;
        points.markerSizePx = 6.0;
        if (!points.x.empty()) c.series.push_back(std::move(points));
        setContent(std::move(c));
        return;
    }
    const QColor marker(120, 120, 120);
    const bool asymmetric = p.kind == core::ElasticKind::PolynomialAsymmetric;
    // the onsets and the cap of each side where it has its own (a symmetric curve's are
    // marked at positive deflections only)
    c.lines.push_back({true, p.x1Mm, QStringLiteral("x\u2081"), marker});
    c.lines.push_back({true, p.x2Mm, QStringLiteral("x\u2082"), marker});
    if (std::isfinite(curve.capStartMm) && curve.capStartMm < range)
        c.lines.push_back({true, curve.capStartMm, QStringLiteral("Kmax cap"), paletteColor(1)});
    if (asymmetric) {
        c.lines.push_back({true, -p.x1NegMm, QStringLiteral("x\u2081\u207b"), marker});
        c.lines.push_back({true, -p.x2NegMm, QStringLiteral("x\u2082\u207b"), marker});
        if (std::isfinite(curve.capStartNegMm) && curve.capStartNegMm < range)
            c.lines.push_back(
                {true, -curve.capStartNegMm, QStringLiteral("Kmax\u207b cap"), paletteColor(1)});
    }
    setContent(std::move(c));
}

}  // namespace bushing::ui
