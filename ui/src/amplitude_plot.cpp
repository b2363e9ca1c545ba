#include "bushing/ui/amplitude_plot.hpp"

#include <cmath>

#include "bushing/ui/loop_plot.hpp"

namespace bushing::ui {

AmplitudePlot::AmplitudePlot(QWidget* parent)
    : PlotView({.title = QStringLiteral("Amplitude dependence"),
                .exportName = QStringLiteral("amplitude_dependence"),
                .xLabel = QStringLiteral("Amplitude x\u2080 [mm]"),
                .yLabel = QStringLiteral("|K*| [N/mm]"),
                .y2Label = QStringLiteral("Loss angle \u03b4 [deg]"),
                .xLog = true,
                .yFromZero = true,
                .legendCorner = Qt::AlignTop | Qt::AlignHCenter,
                .legendColumns = 2,
                .headroom = 0.5},
               parent) {}

void AmplitudePlot::setTitles(const AxisTitles& titles) {
    setAxisLabels(QString::fromStdString(titles.amplitude),
                  QString::fromStdString(titles.stiffness));
}

void AmplitudePlot::setSweeps(const std::vector<AmplitudeSweep>& sweeps, double amplitudeMm,
                              const std::vector<CalibrationTarget>& targets,
                              std::pair<double, double> rangeMm, const QString& invalidMessage,
                              const ModelCurves* compare, std::vector<Series> overlay) {
    PlotContent c;
    c.xSpan = rangeMm;
    for (std::size_t i = sweeps.size(); i-- > 0;) {  // f_cal first in the legend
        const AmplitudeSweep& s = sweeps[i];
        // the last two are f_qs (dotted) and f_cal (solid); any before them are at the
        // measured tests' own frequencies (dash-dot)
        const LineStyle style = i + 1 == sweeps.size()   ? LineStyle::Solid
                                : i + 2 == sweeps.size() ? LineStyle::Dotted
                                                         : LineStyle::DashDot;
        const QString f = QString::number(s.frequencyHz, 'g', 4) + QStringLiteral(" Hz");
        Series k;
        k.name = QStringLiteral("|K*|, %1").arg(f);
        k.x = s.amplitudeMm;
        k.y = s.kDynNPerMm;
        k.color = paletteColor(0);
        k.line = style;
        Series d;
        d.name = QStringLiteral("\u03b4, %1 (right)").arg(f);
        d.x = s.amplitudeMm;
        d.y = s.lossAngleDeg;
        d.color = paletteColor(1);
        d.line = style;
        d.rightAxis = true;
        if (sweeps.size() > 2) {
            // with the tests' frequencies the legend would fill the plot: one entry says the
            // loss angles follow the |K*| curves' dashes
            d.inLegend = i + 1 == sweeps.size();
            d.name = QStringLiteral("\u03b4, same dashes (right)");
        }
        c.series.push_back(std::move(k));
        c.series.push_back(std::move(d));
    }
    if (compare) {
        // f_cal only: the compare routine differs in what it puts at f_cal.
        const AmplitudeSweep& s = compare->amplitudeSweeps.back();
        const QString name = QStringLiteral("dashed: %1").arg(routineLabel(compare->routine));
        Series k;
        k.name = name;
        k.x = s.amplitudeMm;
        k.y = s.kDynNPerMm;
        k.color = paletteColor(0);
        k.line = LineStyle::Dashed;
        k.widthPx = 1.4;
        Series d = k;
        d.y = s.lossAngleDeg;
        d.color = paletteColor(1);
        d.rightAxis = true;
        d.inLegend = false;
        c.series.push_back(std::move(k));
        c.series.push_back(std::move(d));
    }
    if (!invalidMessage.isEmpty()) makeStale(c, invalidMessage);
    for (Series& s : overlay) c.series.push_back(std::move(s));
    Series tk;
    tk.name = QStringLiteral("calibration inputs");
    // beside sweeps at the tests' frequencies the legend is long: the diamonds are named in
    // the frequency plots' legends next to this one
    tk.inLegend = sweeps.size() <= 2;
    Series td;
    td.name = QStringLiteral("calibration input \u03b4");
    td.rightAxis = true;
    td.inLegend = false;
    for (Series* t : {&tk, &td}) {
        t->color = t == &tk ? paletteColor(0) : paletteColor(1);
        t->line = LineStyle::None;
        t->markers = true;
    }
    for (const CalibrationTarget& t : targets) {
        if (std::isfinite(t.kDynNPerMm)) {
            tk.x.push_back(amplitudeMm);
            tk.y.push_back(t.kDynNPerMm);
        }
        if (std::isfinite(t.lossAngleDeg)) {
            td.x.push_back(amplitudeMm);
            td.y.push_back(t.lossAngleDeg);
        }
    }
    for (Series* t : {&tk, &td})
        if (!t->x.empty()) c.series.push_back(std::move(*t));
    setContent(std::move(c));
}

}  // namespace bushing::ui
