#pragma once
// The static force-deflection curve: the elastic element (always current: it needs no
// calibration) and the elastic element plus the friction backbone, with x1, x2 and the
// start of the Kmax cap marked (each side's for a polynomial-asymmetric curve), and a table
// curve's points as markers on it.
#include "bushing/core/model/elastic.hpp"
#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

class StaticCurvePlot : public PlotView {
    Q_OBJECT
  public:
    explicit StaticCurvePlot(QWidget* parent = nullptr);
    // Axis titles of the shown direction (deflection, force).
    void setTitles(const AxisTitles& titles);
    // `curve` gives the elastic part; `backbone` (may be null) gives the friction backbone,
    // drawn grey under `invalidMessage` when that is not empty (the last valid model's).
    void setCurve(const StaticCurveData& curve, const core::ElasticParameters& p,
                  const StaticCurveData* backbone, const QString& invalidMessage = {});
};

}  // namespace bushing::ui
