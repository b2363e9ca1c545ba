#pragma once
// Undo commands of DesignPresenter. Each stores values, not widgets; redo() applies
// `after`, undo() applies `before`, and both go through the presenter so every change
// reaches designChanged() and a recompute. Each remembers the direction it was made in:
// undoing or redoing it shows that direction again.
#include <QUndoCommand>
#include <optional>
#include <string>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"

namespace bushing::ui {

class DesignPresenter;

class SetInputCommand : public QUndoCommand {
  public:
    // An edit makes the input entered; undo restores its value and where it came from
    // (`beforeOrigin`, nullopt: it was entered).
    SetInputCommand(DesignPresenter* p, core::Direction direction, std::string key, double before,
                    double after, int session,
                    std::optional<core::InputProvenance> beforeOrigin = std::nullopt);
    void redo() override;
    void undo() override;
    int id() const override { return 1; }
    // Same input, same interaction: keeps the first `before`, takes the new `after`.
    bool mergeWith(const QUndoCommand* other) override;

  private:
    DesignPresenter* presenter_;
    core::Direction direction_;
    std::string key_;
    double before_;
    double after_;
    int session_;
    std::optional<core::InputProvenance> beforeOrigin_;
};

class SetRoutineCommand : public QUndoCommand {
  public:
    SetRoutineCommand(DesignPresenter* p, core::Direction direction, core::Routine before,
                      core::Routine after);
    void redo() override;
    void undo() override;

  private:
    DesignPresenter* presenter_;
    core::Direction direction_;
    core::Routine before_;
    core::Routine after_;
};

class SetNameCommand : public QUndoCommand {
  public:
    SetNameCommand(DesignPresenter* p, std::string before, std::string after, int session);
    void redo() override;
    void undo() override;
    int id() const override { return 2; }
    bool mergeWith(const QUndoCommand* other) override;

  private:
    DesignPresenter* presenter_;
    std::string before_;
    std::string after_;
    int session_;
};

// Replaces the whole design (a fit applied, measured-data references changed, a direction
// modelled, removed, made the same as another or given another type): one undo step
// whatever it changed.
class SetDesignCommand : public QUndoCommand {
  public:
    SetDesignCommand(DesignPresenter* p, core::Design before, core::Design after,
                     const QString& text, core::Direction direction);
    void redo() override;
    void undo() override;

  private:
    DesignPresenter* presenter_;
    core::Direction direction_;
    core::Design before_;
    core::Design after_;
};

}  // namespace bushing::ui
