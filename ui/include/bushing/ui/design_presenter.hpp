#pragma once
// Owns the design being edited and is the only part of the window that talks to the core:
// widgets call the edit slots, listen to designChanged() / evaluated(), and never touch
// the design directly. Every edit is an undo step; consecutive edits of one input within
// one interaction (a slider drag, typing into a spin box) merge into a single step.
#include <QByteArray>
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/ui/evaluation.hpp"

class QFileSystemWatcher;

namespace bushing::ui {

class EvaluationRunner;

// How a direction stands in the design: its own inputs, the same bushing as another
// direction (radial symmetry), or absent (exported as zero stiffness).
enum class DirectionState { Modelled, SameAs, NotModelled };

class DesignPresenter : public QObject {
    Q_OBJECT
  public:
    explicit DesignPresenter(QObject* parent = nullptr);
    ~DesignPresenter() override;

    const core::Design& design() const { return design_; }
    // The direction shown and edited: after new/open x, or the first modelled direction of
    // the file. Choosing it is window state, not an undo step; an undo or redo of an edit
    // in another direction switches to that direction.
    core::Direction direction() const { return direction_; }
    // The inputs shown: the direction's own, its same_as target's, or (not modelled) the
    // default the "Model this direction" action would add.
    const core::DirectionDesign& rubber() const;
    double value(const std::string& key) const;
    DirectionState directionState(core::Direction direction) const;
    DirectionState directionState() const { return directionState(direction_); }
    // The same_as target of a direction; none unless it is SameAs.
    std::optional<core::Direction> sameAsTarget(core::Direction direction) const;
    // Directions a direction may be made the same as (file order): modelled, of the same
    // kind (translational / rotational), not itself, and not following another.
    std::vector<core::Direction> sameAsCandidates(core::Direction direction) const;
    // Findings of the directions not shown (core validity, inputs as "directions.z.<key>",
    // messages starting "direction z: "), and a warning per direction that is not
    // modelled. Export needs all of them free of errors. Asked of the evaluation (off the
    // GUI thread) when another direction is shown or the design is replaced, never per
    // slider step (an edit changes only the direction shown, whose findings come with its
    // evaluation); they are current once that evaluation is delivered.
    const std::vector<core::Issue>& otherDirectionIssues() const { return otherIssues_; }
    // What "Model this direction" adds for a direction: the default design's own entry
    // for it when it has one, else a default of the direction's kind.
    static core::DirectionDesign defaultDirection(core::Direction direction);

    // What the plots show besides the design (amplitudes, loop frequency, compare
    // routine). Window state: not an undo step, not saved in the design file. With measured
    // tests shown (setMeasuredData) the amplitudes and the loop frequency follow them
    // (dataPlotOptions) until the user chooses their own: a setPlotOptions that changes the
    // amplitudes (or the frequency) makes them the user's from then on.
    const PlotOptions& plotOptions() const { return plotOptions_; }
    void setPlotOptions(PlotOptions options);
    bool userChoseAmplitudes() const { return userAmplitudes_; }
    bool userChoseLoopFrequency() const { return userFrequency_; }
    // The measured data shown with the direction (the visible files of it): the evaluation
    // runs the model at its tests and makes the deviation table. Window state, like the
    // plot options; a change is re-evaluated.
    void setMeasuredData(std::vector<std::shared_ptr<const core::MeasuredData>> data);
    const std::vector<std::shared_ptr<const core::MeasuredData>>& measuredData() const {
        return measured_;
    }

    // Points of the table a polynomial curve switched to a table starts from.
    static constexpr int kTableSamples = 21;

    QUndoStack* undoStack() { return &undo_; }
    QString filePath() const { return filePath_; }  // empty: never saved
    bool isModified() const { return !undo_.isClean(); }

    // Newest evaluation of the current design, and the last one that calibrated
    // (either may be null before the first result).
    std::shared_ptr<const Evaluation> latest() const { return latest_; }
    std::shared_ptr<const Evaluation> lastValid() const { return lastValid_; }
    // True until the current design's evaluation has been delivered.
    bool evaluationPending() const;

    // File operations. On failure they leave the design unchanged and return false with
    // a message fit for the user in *error. openFile refuses, before reading, a path that
    // is a directory, an empty file, an unreadable one and one larger than kMaxDesignBytes.
    void newDesign();
    bool openFile(const QString& path, QString* error);
    bool saveFile(const QString& path, QString* error);  // QSaveFile: all or nothing
    static constexpr qint64 kMaxDesignBytes = 64ll * 1024 * 1024;

    // The open file is watched: when it changes on disk (another program saved it) and
    // differs from what the designer last read or wrote, `reloadPrompt` is asked (the
    // window shows a question; tests inject the answer) and on true the file is
    // re-opened. On false, or when it cannot be read, the design shown stays; it is then
    // marked modified so that saving writes it back. A deleted file is only reported.
    using ReloadPrompt = std::function<bool(const QString& path, bool hasUnsavedChanges)>;
    void setReloadPrompt(ReloadPrompt prompt) { reloadPrompt_ = std::move(prompt); }
    // Checks the watched file now (the watcher calls it; tests may too).
    void checkFileOnDisk();

    // Export texts of the current design (core/adams.hpp). Empty with the core's message
    // (the validity errors) in *error when the design cannot be exported.
    QString adamsFieldText(const core::FieldExportOptions& options, QString* error) const;
    QString adamsBusText(const core::BusExportOptions& options, QString* error) const;
    // The same as jobs that hold a copy of the design, to run off the GUI thread (the export
    // calibrates every direction): text, or an error message.
    struct ExportText {
        QString text;
        QString error;
    };
    std::function<ExportText()> adamsFieldJob(const core::FieldExportOptions& options) const;
    std::function<ExportText()> adamsBusJob(const core::BusExportOptions& options) const;
    // Writes `text` (UTF-8) through QSaveFile: all or nothing.
    static bool writeTextFile(const QString& path, const QString& text, QString* error);

  public slots:
    // An edit: the input becomes entered (core::InputOrigin), in the same undo step.
    void setValue(const std::string& key, double value);
    // Ends the current interaction: the next edit starts a new undo step.
    void finishEdit();
    void setRoutine(bushing::core::Routine routine);
    void setName(const QString& name);
    // Replaces the whole design in one undo step named `undoText` (a fit applied, the
    // measured-data references changed). The direction shown stays.
    void setDesign(bushing::core::Design design, const QString& undoText);

    // Shows another direction. Not an undo step.
    void setCurrentDirection(bushing::core::Direction direction);
    // Structural edits of the current direction, each one undo step:
    void setDirectionType(bushing::core::BushingType type);  // rubber / linear / hydro
    void modelDirection();                                   // not modelled -> defaultDirection()
    void removeDirection();  // -> not modelled; directions following it get copies
    void setSameAs(bushing::core::Direction target);  // -> same as target (sameAsCandidates)
    void makeIndependent();  // same_as -> its own copy of the target's inputs
    // Linear: damping entered as loss angle + frequency (true) or as c; the other form is
    // converted so the bushing itself does not change.
    void setLinearByLossAngle(bool byLossAngle);
    // Rubber: the kind of the elastic curve (issue 24), one undo step. A switch to a table
    // that has no points starts it from the curve shown: kTableSamples points of the
    // polynomial over the static plot's range (kTableSamples).
    void setElasticKind(bushing::core::ElasticKind kind);
    // Rubber: the table replaced, one undo step named `undoText`; `makeTable` makes the
    // curve a table in the same step (an imported static curve).
    void setElasticTable(std::vector<bushing::core::ElasticPoint> table, const QString& undoText,
                         bool makeTable = false);

  signals:
    void designChanged();     // any input, the routine, the name or the direction changed
    void directionChanged();  // another direction is shown
    void plotOptionsChanged();
    void documentChanged();  // file path or modified state changed
    void evaluated(std::shared_ptr<const bushing::ui::Evaluation> result);
    // The open file changed on disk and was not reloaded (or could not be): the message.
    void fileReloadFailed(const QString& message);

  private:
    friend class SetInputCommand;
    friend class SetRoutineCommand;
    friend class SetNameCommand;
    friend class SetDesignCommand;

    // The current direction's own inputs, or null when it is not Modelled.
    core::DirectionDesign* editableRubber();
    // Sets the value and where it came from (nullopt: entered).
    void applyValue(core::Direction direction, const std::string& key, double value,
                    const std::optional<core::InputProvenance>& origin);
    void applyRoutine(core::Direction direction, core::Routine routine);
    void applyName(const std::string& name);
    void applyDesign(const core::Design& design, core::Direction direction);
    void pushDesign(core::Design after, const QString& text);
    void showDirection(core::Direction direction);  // no recompute, no signal
    void replaceDesign(core::Design design, const QString& path);
    void watch(const QString& path, const QByteArray& contents);
    void updateOtherIssues();
    void changed();
    void requestEvaluation();
    void onEvaluated(std::shared_ptr<const Evaluation> result);

    core::Design design_;
    core::Direction direction_ = core::Direction::X;
    core::DirectionDesign shownDefault_;  // what a not-modelled direction shows
    std::vector<core::Issue> otherIssues_;
    QString filePath_;
    QFileSystemWatcher* watcher_;
    QByteArray diskContents_;  // the file as last read or written
    ReloadPrompt reloadPrompt_;
    bool checkingDisk_ = false;
    bool viewChanged_ = true;  // the next request starts a new view (document, direction)
    QUndoStack undo_;
    int editSession_ = 0;      // bumped by finishEdit(); merging needs equal sessions
    void applyPlotDefaults();  // plotOptions_ from chosen_ and the measured tests
    PlotOptions plotOptions_;  // in use
    PlotOptions chosen_;       // the user's (the defaults until chosen)
    bool userAmplitudes_ = false;
    bool userFrequency_ = false;
    std::vector<std::shared_ptr<const core::MeasuredData>> measured_;
    // The other directions' findings are asked of every request from the one numbered
    // othersFrom_ on until a result that carries them arrives.
    bool othersPending_ = false;
    std::uint64_t othersFrom_ = 0;
    EvaluationRunner* runner_;
    std::uint64_t requested_ = 0;        // sequence of the newest request
    std::uint64_t firstOfDocument_ = 0;  // first request after new/open
    std::shared_ptr<const Evaluation> latest_;
    std::shared_ptr<const Evaluation> lastValid_;
};

// The plot amplitudes and loop frequency the measured tests ask for (issue 25): each loop
// test's amplitude and each table point's (those within 3 % of another once, increasing, at
// most 8) and the frequency of the first loop test, to 4 significant digits; nullopt where
// the data give none.
struct DataPlotDefaults {
    std::optional<std::vector<double>> amplitudesMm;
    std::optional<double> loopFrequencyHz;
};
DataPlotDefaults dataPlotDefaults(
    const std::vector<std::shared_ptr<const core::MeasuredData>>& data);

// The direction the designer shows first: x if it is modelled (or same_as), else the
// first such direction in file order; x if there is none.
core::Direction editedDirection(const core::Design& d);

}  // namespace bushing::ui
