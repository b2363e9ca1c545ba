#pragma once
// Amplitude dependence of the model: equivalent-linear |K*| (left axis) and loss angle
// (right axis) against amplitude at f_qs and f_cal, with the calibration points marked.
#include <vector>

#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

class AmplitudePlot : public PlotView {
    Q_OBJECT
  public:
    explicit AmplitudePlot(QWidget* parent = nullptr);
    // Axis titles of the shown direction (amplitude, |K*|; the loss angle stays).
    void setTitles(const AxisTitles& titles);
    // Sweeps (Evaluation::amplitudeSweeps: any at the tests' frequencies dash-dot, then f_qs
    // dotted, then f_cal solid) and the targets at the
    // calibration amplitude x0 [mm], over at least `rangeMm`. A non-empty
    // `invalidMessage` means the sweeps are the last valid model's: drawn grey under it,
    // targets in colour.
    // `compare` (may be null) is the compare routine's at f_cal, drawn dashed; `overlay`
    // (measured points) goes on top.
    void setSweeps(const std::vector<AmplitudeSweep>& sweeps, double amplitudeMm,
                   const std::vector<CalibrationTarget>& targets, std::pair<double, double> rangeMm,
                   const QString& invalidMessage = {}, const ModelCurves* compare = nullptr,
                   std::vector<Series> overlay = {});
};

}  // namespace bushing::ui
