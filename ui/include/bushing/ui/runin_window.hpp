#pragma once
// View > Run-in from Rest: the loop of the shown direction as a vehicle solver starts it
// (issue 13), from rest at x = 0 with virgin friction and a relaxed network, over its first
// cycles (each a shade darker) next to the steady loop the designer plots; the number of
// cycles until K_dyn is within 1 % of steady, and K_dyn and the loss angle of every cycle.
// The core's runInFromRest computes it off the GUI thread (the newest request wins); the
// window follows the design, the direction and the plot's loop frequency while it is open.
#include <QFutureWatcher>
#include <QString>
#include <QWidget>
#include <optional>

#include "bushing/core/evaluation/runin.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace bushing::ui {

class DesignPresenter;
class PlotView;

class RunInWindow : public QWidget {
    Q_OBJECT
  public:
    explicit RunInWindow(DesignPresenter* presenter, QWidget* parent = nullptr);
    ~RunInWindow() override;

    // Cycles drawn (1 .. kMaxShownCycles) and simulated (at least the drawn ones).
    static constexpr int kMaxShownCycles = 20;
    static constexpr int kDefaultShownCycles = 5;
    void setShownCycles(int cycles);
    void setSimulatedCycles(int cycles);
    int shownCycles() const;
    // Where the motion starts from rest: the centre (default) or a turning point.
    void setStart(core::RunInStart start);
    // Any amplitude (mm, deg on rotational directions) and frequency [Hz]; 0 (the default,
    // "auto"): the first measured loop test's shown with the direction, else the direction's
    // reference amplitude and the plot bar's loop frequency.
    void setAmplitude(double amplitudeMm);
    void setFrequency(double frequencyHz);

    // What is asked of the core for the design shown (its direction, the plot's loop
    // frequency, the reference amplitude).
    core::RunInRequest request() const;
    // The result shown (null before the first one, and for a direction not modelled).
    const std::optional<core::RunIn>& result() const { return result_; }
    // True from a request until its result is shown.
    bool isComputing() const { return running_ || pending_; }
    QString summary() const;  // the "K_dyn within 1 % of steady after n cycles" line
    PlotView* plot() const { return plot_; }
    QTableWidget* table() const { return table_; }

  public slots:
    // Asks for the run-in of the current design (the newest request wins).
    void refresh();

  protected:
    void showEvent(QShowEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;  // Escape closes the window

  private:
    void start();
    void onFinished();
    void display(const core::RunIn& r);
    void showMessage(const QString& text, bool error);
    void drawLoops();

    DesignPresenter* presenter_;
    QSpinBox* shown_;
    QSpinBox* simulated_;
    QComboBox* start_;
    QDoubleSpinBox* amplitude_;
    QDoubleSpinBox* frequency_;
    QLabel* point_;
    QLabel* summary_;
    QLabel* details_;
    PlotView* plot_;
    QTableWidget* table_;
    QFutureWatcher<core::RunIn> watcher_;
    bool running_ = false;  // a run was started and its result is not shown yet
    bool pending_ = false;  // a request came while one was running
    std::optional<core::RunIn> result_;
};

}  // namespace bushing::ui
