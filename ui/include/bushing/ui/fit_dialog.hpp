#pragma once
// Measured > Fit to Measured Data, with the defaults of `bushing-cli fit`: start from the
// current design (core::defaultFreeInputs; Fit to Measured Data) or from the data
// (core::startDesignFromData: its notes, the inputs it frees with their data bounds, what the
// data do not inform; New Design from Measured Data), the Combined objective. The inputs as
// a checklist with editable bounds, labelled as the input panel labels them (name, symbol,
// unit); Fit (core::fitDesign off the GUI thread, a progress bar, Cancel): nothing runs
// until the user presses it. The status says how the fit ended in FitOutcome's words (the
// tolerance that ended it, the budget, cancelled, failed), the starts that reached the
// optimum, the inputs held by a bound and what the start broke. The deviation tables before
// (at once) and after, each with both figures of every loop test (the steady loop, weighed,
// and the run from rest, reported: core::LoopFitFigures); per freed input start, fitted,
// standard error, bounds, at-bound marks; the correlated pairs, the family limits; the
// measured loop of a chosen test with the start's and the fit's steady loops. Apply: the
// fitted direction (with where its inputs came from, core::InputOrigin) replaces the edited
// one as one undo step, or, for New Design from Measured Data, becomes the new design's only
// direction. Also the fractional Kelvin-Voigt fit (K, b, alpha) of eq 4.9 to the imported
// stiffness points, off the GUI thread, which can be applied as a fractional-kv direction.
#include <QDialog>
#include <QFutureWatcher>
#include <QTimer>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/fit/fit.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QPlainTextEdit;

namespace bushing::ui {

class MeasuredController;
class DeviationTableView;
class PlotView;

// Where a fit starts: the direction being edited (the default) or the design read off the
// measured data (as `bushing-cli fit` without --design; New Design from Measured Data).
enum class FitStart { Data, Current };

// The designer's ProgressSink: written by the fit thread, read by the dialog's timer.
class FitProgress : public core::ProgressSink {
  public:
    void progress(double fraction, const std::string& stage) override;
    bool cancelRequested() override { return cancel_.load(); }
    void requestCancel() { cancel_.store(true); }
    double fraction() const { return fraction_.load(); }
    std::string stage() const;

  private:
    std::atomic<bool> cancel_{false};
    std::atomic<double> fraction_{0.0};
    mutable std::mutex mutex_;
    std::string stage_;
};

// One loop test before and after a fit, for the loop plot: its steady measured samples, the
// start's and the fitted design's steady loops at its excitation. (Its figures:
// core::LoopFitFigures.)
struct FitLoopComparison {
    QString test;
    std::vector<double> measuredX, measuredF;
    std::vector<double> periodX, startF, fittedF;
};

// The start of a fit, prepared off the GUI thread: the start design, what it frees, and
// the deviation table of the start (shown before the fit runs).
struct FitStartOutcome {
    FitStart from = FitStart::Current;
    core::DirectionDesign design;
    std::vector<core::FreeInput> free;
    std::vector<std::string> notInformed, notes;
    // The data start's own problem (StartDesign::problem: the second stages, the table's
    // correction to its loop, the polynomial fitted alongside); the dialog sets its start,
    // free inputs, objective and budget. Default for the current-design start.
    core::FitProblem problem;
    core::DeviationTable before;
    std::vector<core::LoopFitFigures> figures;  // the start's, as FitResult::loopsBefore
    std::vector<FitLoopComparison> loops;       // the start's side
    QString error;                              // the start cannot be read off the data / compared
    bool ok() const { return error.isEmpty(); }
};

// What a fit run returns to the dialog: the result, or the core's message.
struct FitOutcome {
    core::FitResult result;
    std::vector<FitLoopComparison> loops;
    QString error;
    bool ok() const { return error.isEmpty(); }
};

// A Kelvin-Voigt fit and the fractional-kv direction it gives (or why not).
struct KelvinVoigtOutcome {
    std::optional<core::KelvinVoigtFit> fit;
    std::optional<core::DirectionDesign> applied;
    std::string note;
    QString error, applyError;
};

class FitDialog : public QDialog {
    Q_OBJECT
  public:
    explicit FitDialog(MeasuredController* controller, QWidget* parent = nullptr);
    ~FitDialog() override;  // cancels and waits for a running fit

    // Changes the start (prepared off the GUI thread; Run waits for it).
    void setStart(FitStart from);
    FitStart start() const;
    bool startReady() const { return startOutcome_.has_value() && !startWatcher_.isRunning(); }
    const std::optional<FitStartOutcome>& startOutcome() const { return startOutcome_; }
    // Apply ("Apply as New Design") replaces the whole design by one direction, the fitted
    // one (New Design from Measured Data); the start is the data's. The fit waits for Fit.
    void setNewDesignMode(bool on);
    QPushButton* applyButton() const { return apply_; }
    // The loop tests' figures before (the start) or after the fit: test, steady loop,
    // from rest [% of peak], one row per loop test.
    QTableWidget* loopFiguresTable(bool after) const {
        return after ? figuresAfter_ : figuresBefore_;
    }

    // The checked inputs with the bounds in the table.
    std::vector<core::FreeInput> freeInputs() const;
    // Checks exactly the inputs named (the others unchecked).
    void setFreeKeys(const std::vector<std::string>& keys);
    void setObjective(core::FitObjective o);
    void setMaxEvaluations(int n);

    // Starts the fit on a pool thread; false (and the reason shown) if it cannot start.
    bool run();
    void cancel();
    bool isRunning() const { return watcher_.isRunning() || running_; }
    const std::optional<FitOutcome>& outcome() const { return outcome_; }
    // Applies the fitted direction to the design (one undo step); false without a result.
    bool apply();

    // Fractional Kelvin-Voigt fit at the chosen amplitude of the stiffness points, on a pool
    // thread: false if it cannot start; kelvinVoigtFinished() when done.
    bool fitKelvinVoigt();
    bool isKelvinVoigtRunning() const { return kvWatcher_.isRunning(); }
    const std::optional<core::KelvinVoigtFit>& kelvinVoigt() const { return kv_; }
    bool applyKelvinVoigt();
    QString statusText() const;
    // The text of the report after a fit (the determination, correlations, limits, from rest).
    QString reportText() const;
    // The header texts of the inputs table rows (labels with units), for tests.
    QStringList inputLabels() const;
    PlotView* loopPlot() const { return loopPlot_; }

  signals:
    void finished();  // a run ended (done, cancelled or failed)
    void startPrepared();
    void kelvinVoigtFinished();

  private:
    void prepareStart();
    void onStartPrepared();
    void fillInputs();
    void refreshCurrentValues();
    void showLoop();
    void onKelvinVoigtFinished();
    QString inputLabel(const std::string& key) const;
    void onFinished();
    void showResult();
    void pollProgress();
    void fillKvAmplitudes();
    void showLoopFigures(QTableWidget* table, const std::vector<core::LoopFitFigures>& figures);
    QString outcomeText(const core::FitResult& r) const;
    // The direction whose inputs the fit replaces (the same_as target, if any).
    core::Direction inputsDirection(const core::Design& d) const;

    MeasuredController* controller_;
    QComboBox* startFrom_;
    QLabel* startNotes_;
    QTableWidget* inputs_;
    QComboBox* objective_;
    QSpinBox* maxEvaluations_;
    QPushButton* run_;
    QPushButton* cancel_;
    QPushButton* apply_;
    QProgressBar* progress_;
    QLabel* status_;
    DeviationTableView* before_;
    DeviationTableView* after_;
    QTableWidget* figuresBefore_;
    QTableWidget* figuresAfter_;
    QTableWidget* changes_;
    QLabel* report_;
    QComboBox* loopTest_;
    PlotView* loopPlot_;
    QComboBox* kvAmplitude_;
    QComboBox* kvForm_;
    QLabel* kvResult_;
    QPushButton* kvApply_;
    QTimer poll_;
    QFutureWatcher<FitOutcome> watcher_;
    QFutureWatcher<FitStartOutcome> startWatcher_;
    QFutureWatcher<KelvinVoigtOutcome> kvWatcher_;
    std::optional<FitStartOutcome> startOutcome_;
    std::vector<FitLoopComparison> loops_;  // shown in the loop plot
    std::vector<core::MeasuredData> data_;
    bool newDesignMode_ = false;
    std::shared_ptr<FitProgress> sink_;
    std::optional<FitOutcome> outcome_;
    core::DirectionDesign current_;  // the edited direction's inputs
    core::Direction direction_ = core::Direction::X;
    std::optional<core::KelvinVoigtFit> kv_;
    std::optional<KelvinVoigtOutcome> kvOutcome_;
    std::vector<core::StiffnessPoint> kvPoints_;
    bool running_ = false;
};

}  // namespace bushing::ui
