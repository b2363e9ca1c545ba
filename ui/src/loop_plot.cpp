#include "bushing/ui/loop_plot.hpp"

#include "bushing/ui/evaluation.hpp"

namespace bushing::ui {

QColor amplitudeColor(std::size_t index) {
    static const int order[] = {5, 0, 2, 1, 3, 4, 6};  // light blue, blue, green, orange, ...
    return paletteColor(order[index % std::size(order)]);
}

QString routineLabel(core::Routine r) {
    const std::string_view name = core::routineName(r);
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

QString loopName(double frequencyHz, double amplitudeMm, const QString& unit) {
    return QStringLiteral("%1 Hz, %2 %3")
        .arg(QString::number(frequencyHz, 'g', 4), QString::number(amplitudeMm, 'g', 4), unit);
}

void makeStale(PlotContent& c, const QString& message) {
    for (Series& s : c.series) {
        s.stale = true;
        s.markers = false;
    }
    for (ReferenceLine& l : c.lines) l.color = staleColor();
    c.message = message;
    if (c.series.empty())
        c.placeholder = QStringLiteral("No valid model yet:\nfix the errors below.");
}

LoopPlot::LoopPlot(QWidget* parent)
    : PlotView({.title = QStringLiteral("Hysteresis loops (steady state)"),
                .exportName = QStringLiteral("hysteresis_loops"),
                .xLabel = QStringLiteral("Displacement x [mm]"),
                .yLabel = QStringLiteral("Force F [N]"),
                .symmetricX = true,
                .symmetricY = true},
               parent) {}

void LoopPlot::setTitles(const AxisTitles& titles) {
    setAxisLabels(QString::fromStdString(titles.displacement),
                  QString::fromStdString(titles.force));
    unit_ = QString::fromStdString(titles.displacementUnit);
}

void LoopPlot::setModelLoops(const ModelCurves& curves, const ModelCurves* compare,
                             const core::LoopResult* quasiStatic, std::vector<Series> underlay,
                             const QString& invalidMessage) {
    PlotContent c;
    c.series = std::move(underlay);
    const std::size_t firstModel = c.series.size();
    if (quasiStatic) {
        Series s;
        s.name = loopName(quasiStatic->frequencyHz, quasiStatic->amplitudeMm, unit_) +
                 QStringLiteral(" (quasi-static)");
        s.x = quasiStatic->displacementMm;
        s.y = quasiStatic->forceN;
        s.color = QColor(60, 60, 60);
        s.line = LineStyle::Dotted;
        s.widthPx = 1.6;
        s.parametric = true;
        c.series.push_back(std::move(s));
    }
    for (std::size_t i = 0; i < curves.loops.size(); ++i) {
        const core::LoopResult& l = curves.loops[i];
        Series s;
        s.name = loopName(l.frequencyHz, l.amplitudeMm, unit_);
        s.x = l.displacementMm;
        s.y = l.forceN;
        s.color = amplitudeColor(i);
        s.widthPx = 2.0;
        s.parametric = true;
        c.series.push_back(std::move(s));
    }
    if (compare) {
        for (std::size_t i = 0; i < compare->loops.size(); ++i) {
            const core::LoopResult& l = compare->loops[i];
            Series s;
            s.name = QStringLiteral("dashed: %1").arg(routineLabel(compare->routine));
            s.x = l.displacementMm;
            s.y = l.forceN;
            s.color = amplitudeColor(i);
            s.line = LineStyle::Dashed;
            s.widthPx = 1.6;
            s.parametric = true;
            s.inLegend = i == 0;
            c.series.push_back(std::move(s));
        }
    }
    if (!invalidMessage.isEmpty()) {
        PlotContent model;
        model.series.assign(
            std::make_move_iterator(c.series.begin() + static_cast<std::ptrdiff_t>(firstModel)),
            std::make_move_iterator(c.series.end()));
        makeStale(model, invalidMessage);
        c.series.resize(firstModel);
        c.series.insert(c.series.end(), std::make_move_iterator(model.series.begin()),
                        std::make_move_iterator(model.series.end()));
        c.message = model.message;
        c.placeholder = model.placeholder;
    }
    setContent(std::move(c));
}

}  // namespace bushing::ui
