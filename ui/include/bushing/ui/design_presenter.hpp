#pragma once
// Owns the design being edited and is the only part of the window that talks to the core:
// widgets call the edit slots, listen to designChanged() / evaluated(), and never touch
// the design directly. Every edit is an undo step; consecutive edits of one input within
// one interaction (a slider drag, typing into a spin box) merge into a single step.
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <string>

#include "bushing/core/adams.hpp"
#include "bushing/core/design.hpp"
#include "bushing/ui/evaluation.hpp"

namespace bushing::ui {

class EvaluationRunner;

class DesignPresenter : public QObject {
    Q_OBJECT
  public:
    explicit DesignPresenter(QObject* parent = nullptr);
    ~DesignPresenter() override;

    const core::Design& design() const { return design_; }
    // The direction being edited: "x", or the first rubber direction of the file; the
    // other directions are kept as they are and saved back unchanged.
    const std::string& directionName() const { return direction_; }
    const core::RubberDesign& rubber() const;
    double value(const std::string& key) const;

    // What the plots show besides the design (amplitudes, loop frequency, compare
    // routine). Window state: not an undo step, not saved in the design file.
    const PlotOptions& plotOptions() const { return plotOptions_; }
    void setPlotOptions(PlotOptions options);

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
    // a message fit for the user in *error.
    void newDesign();
    bool openFile(const QString& path, QString* error);
    bool saveFile(const QString& path, QString* error);  // QSaveFile: all or nothing

    // Export texts of the current design (core/adams.hpp). Empty with the core's message
    // (the validity errors) in *error when the design cannot be exported.
    QString adamsFieldText(const core::FieldExportOptions& options, QString* error) const;
    QString adamsBusText(const core::BusExportOptions& options, QString* error) const;
    // Writes `text` (UTF-8) through QSaveFile: all or nothing.
    static bool writeTextFile(const QString& path, const QString& text, QString* error);

  public slots:
    void setValue(const std::string& key, double value);
    // Ends the current interaction: the next edit starts a new undo step.
    void finishEdit();
    void setRoutine(bushing::core::Routine routine);
    void setName(const QString& name);
    // Replaces the whole design in one undo step named `undoText` (a fit applied, the
    // measured-data references changed). The edited direction stays if `design` still
    // has it as an editable direction.
    void setDesign(bushing::core::Design design, const QString& undoText);

  signals:
    void designChanged();    // any input, the routine or the name changed
    void plotOptionsChanged();
    void documentChanged();  // file path or modified state changed
    void evaluated(std::shared_ptr<const bushing::ui::Evaluation> result);

  private:
    friend class SetInputCommand;
    friend class SetRoutineCommand;
    friend class SetNameCommand;
    friend class SetDesignCommand;

    core::RubberDesign& editableRubber();
    void applyValue(const std::string& key, double value);
    void applyRoutine(core::Routine routine);
    void applyName(const std::string& name);
    void applyDesign(const core::Design& design);
    void replaceDesign(core::Design design, const QString& path);
    void changed();
    void onEvaluated(std::shared_ptr<const Evaluation> result);

    core::Design design_;
    std::string direction_;
    QString filePath_;
    QUndoStack undo_;
    int editSession_ = 0;  // bumped by finishEdit(); merging needs equal sessions
    PlotOptions plotOptions_;
    EvaluationRunner* runner_;
    std::uint64_t requested_ = 0;        // sequence of the newest request
    std::uint64_t firstOfDocument_ = 0;  // first request after new/open
    std::shared_ptr<const Evaluation> latest_;
    std::shared_ptr<const Evaluation> lastValid_;
};

// The direction the designer edits: "x" if it is a rubber direction, else the first rubber
// direction in file order; empty if there is none.
std::string editedDirection(const core::Design& d);

}  // namespace bushing::ui
