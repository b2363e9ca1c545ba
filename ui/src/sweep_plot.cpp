#include "bushing/ui/sweep_plot.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/ui/loop_plot.hpp"

namespace bushing::ui {

namespace {

PlotAxes sweepAxes(SweepPlot::Quantity q) {
    const bool k = q == SweepPlot::Quantity::DynamicStiffness;
    return {.title = k ? QStringLiteral("Dynamic stiffness") : QStringLiteral("Loss angle"),
            .exportName = k ? QStringLiteral("dynamic_stiffness") : QStringLiteral("loss_angle"),
            .xLabel = QStringLiteral("Frequency f [Hz]"),
            .yLabel = k ? QStringLiteral("|K*| [N/mm]") : QStringLiteral("Loss angle \u03b4 [deg]"),
            .xLog = true,
            .yFromZero = true,
            // the legend above the data (the headroom grows with it), so that no marker is
            // under it at any plot size: |K*| rises to the right, the legend is top left
            // there; the loss angle starts low at low frequency: top left as well
            .legendCorner = Qt::AlignTop | Qt::AlignLeft,
            .headroom = 0.55};
}

}  // namespace

SweepPlot::SweepPlot(Quantity q, QWidget* parent) : PlotView(sweepAxes(q), parent), quantity_(q) {}

void SweepPlot::setTitles(const AxisTitles& titles) {
    if (quantity_ == Quantity::DynamicStiffness)
        setAxisLabels(axes().xLabel, QString::fromStdString(titles.stiffness));
    unit_ = QString::fromStdString(titles.displacementUnit);
    symbol_ = QString::fromStdString(titles.amplitudeSymbol);
}

void SweepPlot::setModelSweeps(const ModelCurves& curves, const ModelCurves* compare,
                               const std::vector<double>& amplitudesMm,
                               const std::vector<CalibrationTarget>& targets,
                               std::pair<double, double> rangeHz, std::vector<Series> overlay,
                               const QString& invalidMessage, bool amplitudeIndependent) {
    PlotContent c;
    c.xSpan = rangeHz;
    const bool k = quantity_ == Quantity::DynamicStiffness;
    const auto add = [&](const ModelCurves& m, bool dashed) {
        std::size_t index = 0;
        const std::size_t count =
            amplitudeIndependent ? std::min<std::size_t>(1, m.sweeps.size()) : m.sweeps.size();
        for (std::size_t i = 0; i < count; ++i) {
            const double a = i < amplitudesMm.size() ? amplitudesMm[i] : 0.0;
            Series s;
            s.name =
                dashed ? QStringLiteral("dashed: %1").arg(routineLabel(m.routine))
                : amplitudeIndependent
                    ? QStringLiteral("every %1 (linear model: one sweep)").arg(symbol_)
                    : QStringLiteral("%1 = %2 %3").arg(symbol_, QString::number(a, 'g', 4), unit_);
            s.color = amplitudeColor(index++);
            s.line = dashed ? LineStyle::Dashed : LineStyle::Solid;
            s.widthPx = dashed ? 1.6 : 2.0;
            s.inLegend = !dashed || i == 0;
            for (const core::SweepPoint& p : m.sweeps[i]) {
                s.x.push_back(p.frequencyHz);
                s.y.push_back(k ? p.kDynNPerMm : p.lossAngleDeg);
            }
            c.series.push_back(std::move(s));
        }
    };
    add(curves, false);
    if (compare) add(*compare, true);
    if (!invalidMessage.isEmpty()) makeStale(c, invalidMessage);
    for (Series& s : overlay) c.series.push_back(std::move(s));
    Series t;
    t.name = QStringLiteral("calibration inputs");
    t.color = paletteColor(1);
    t.line = LineStyle::None;
    t.markers = true;
    for (const CalibrationTarget& target : targets) {
        const double v = k ? target.kDynNPerMm : target.lossAngleDeg;
        if (!std::isfinite(v)) continue;
        t.x.push_back(target.frequencyHz);
        t.y.push_back(v);
    }
    if (!t.x.empty()) c.series.push_back(std::move(t));
    setContent(std::move(c));
}

}  // namespace bushing::ui
