#pragma once
// Force-displacement loops of the calibrated model at the plotted amplitudes
// (Evaluation::curves), measured loops beneath them.
#include <vector>

#include "bushing/core/model/simulation.hpp"
#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

// Colour of the plotted amplitude with index i of PlotOptions::amplitudesMm (the same in
// the loop, sweep and measured-data series).
QColor amplitudeColor(std::size_t index);

// The routine's name as in the design file: "qs-phase".
QString routineLabel(core::Routine r);

// Legend text of a loop: "15 Hz, 0.5 mm" (`unit`: the direction's displacement unit,
// "deg" on a rotational direction).
QString loopName(double frequencyHz, double amplitudeMm,
                 const QString& unit = QStringLiteral("mm"));

// Greys every series and line of `c` and sets the message: how a model plot shows the
// last valid model while the design has none (with no series, a placeholder says so).
void makeStale(PlotContent& c, const QString& message);

class LoopPlot : public PlotView {
    Q_OBJECT
  public:
    explicit LoopPlot(QWidget* parent = nullptr);
    // Axis titles and the legend's amplitude unit of the shown direction (from the next
    // setModelLoops() on for the legend).
    void setTitles(const AxisTitles& titles);
    // The loops of the plot options (one colour per amplitude), the compare routine's
    // loops dashed in the same colours (may be null), and the quasi-static loop at
    // (x0, f_qs) dotted (may be null). `underlay` (measured points) is drawn beneath.
    void setModelLoops(const ModelCurves& curves, const ModelCurves* compare,
                       const core::LoopResult* quasiStatic, std::vector<Series> underlay = {},
                       const QString& invalidMessage = {});

  private:
    QString unit_ = QStringLiteral("mm");
};

}  // namespace bushing::ui
