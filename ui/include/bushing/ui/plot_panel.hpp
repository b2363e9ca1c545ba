#pragma once
// The five plots of the designer in one grid: hysteresis loops (large), |K*| and loss
// angle against frequency, the static curve, and the amplitude dependence.
#include <QWidget>
#include <string>
#include <vector>

#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/measured_data.hpp"

class QTimer;

namespace bushing::ui {

class PlotView;
class LoopPlot;
class SweepPlot;
class StaticCurvePlot;
class StaticTableEditor;
class AmplitudePlot;

class PlotPanel : public QWidget {
    Q_OBJECT
  public:
    explicit PlotPanel(QWidget* parent = nullptr);

    // Shows an evaluation: all five plots are updated, and those whose curves changed
    // replot once each (queued). When `e` has no valid model, the model curves come from
    // `lastValid` (may be null), greyed under a message; the elastic curve and the
    // calibration targets stay current. Evaluations shown less than kSettleMs apart (a
    // slider dragged, a key held) are drawn in draft quality (PlotView::setDraftQuality);
    // kSettleMs after the last one the plots drawn in draft replot at full quality.
    void showEvaluation(const Evaluation& e, const Evaluation* lastValid);
    static constexpr int kSettleMs = 200;
    // True while a plot has a change that is not yet replotted.
    bool replotPending() const;

    // Autoscales every plot again, dropping the user's zoom (a direction or direction type
    // change does this by itself; connect a document change here).
    void resetViews();

    // The table of a table elastic curve, beside the static plot (hidden for the other
    // kinds; the window fills it from the presenter's design).
    StaticTableEditor* tableEditor() const { return table_; }

    // All plots in display order (for exports and tests).
    std::vector<PlotView*> plots() const;

    // Measured data drawn with the model from the next showEvaluation() on (the visible
    // files of the edited direction; empty: none).
    void setMeasured(std::vector<MeasuredFile> files);
    const std::vector<MeasuredFile>& measured() const { return measured_; }
    // Time the evaluation shown spent on the model at the measured tests (off the GUI thread).
    double measuredComputeMs() const { return measuredComputeMs_; }

  private:
    LoopPlot* loops_;
    SweepPlot* stiffness_;
    SweepPlot* phase_;
    StaticCurvePlot* static_;
    AmplitudePlot* amplitude_;
    StaticTableEditor* table_;
    std::vector<MeasuredFile> measured_;
    double measuredComputeMs_ = 0.0;
    std::string shownView_;  // direction and type of the last evaluation shown
    QTimer* settle_;         // runs for kSettleMs after each evaluation shown
};

}  // namespace bushing::ui
