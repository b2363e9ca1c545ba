#pragma once
// One quantity of the equivalent-linear frequency sweeps (|K*| or loss angle against
// frequency, log axis) at the plotted amplitudes, with the routine's calibration targets
// and measured points as markers.
#include <vector>

#include "bushing/core/model/simulation.hpp"
#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

class SweepPlot : public PlotView {
    Q_OBJECT
  public:
    enum class Quantity { DynamicStiffness, LossAngle };

    explicit SweepPlot(Quantity q, QWidget* parent = nullptr);
    Quantity quantity() const { return quantity_; }
    // Axis titles and the legend's amplitude unit of the shown direction.
    void setTitles(const AxisTitles& titles);

    // One sweep per plotted amplitude (colours as the loops), the compare routine's dashed
    // (may be null), `overlay` (measured points) on top, and the calibration targets.
    // `amplitudeIndependent` (linear and hydro directions: a linear model, every amplitude
    // gives the same sweep): one sweep, named as standing for all amplitudes.
    void setModelSweeps(const ModelCurves& curves, const ModelCurves* compare,
                        const std::vector<double>& amplitudesMm,
                        const std::vector<CalibrationTarget>& targets,
                        std::pair<double, double> rangeHz, std::vector<Series> overlay = {},
                        const QString& invalidMessage = {}, bool amplitudeIndependent = false);

  private:
    Quantity quantity_;
    QString unit_ = QStringLiteral("mm");
    QString symbol_ = QStringLiteral("x\u2080");
};

}  // namespace bushing::ui
