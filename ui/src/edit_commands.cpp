#include "edit_commands.hpp"

#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/input_catalog.hpp"

namespace bushing::ui {

SetInputCommand::SetInputCommand(DesignPresenter* p, core::Direction direction, std::string key,
                                 double before, double after, int session,
                                 std::optional<core::InputProvenance> beforeOrigin)
    : presenter_(p),
      direction_(direction),
      key_(std::move(key)),
      before_(before),
      after_(after),
      session_(session),
      beforeOrigin_(std::move(beforeOrigin)) {
    const InputSpec* spec = findInput(key_);
    setText(QStringLiteral("change %1 %2")
                .arg(directionTitle(direction_),
                     spec ? spec->symbolText : QString::fromStdString(key_)));
}

void SetInputCommand::redo() {
    presenter_->applyValue(direction_, key_, after_, std::nullopt);
}
void SetInputCommand::undo() {
    presenter_->applyValue(direction_, key_, before_, beforeOrigin_);
}

bool SetInputCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetInputCommand*>(other);
    if (o->key_ != key_ || o->session_ != session_ || o->direction_ != direction_) return false;
    after_ = o->after_;
    // back to the value it had: nothing changed, where it came from included
    setObsolete(after_ == before_ && !beforeOrigin_);
    return true;
}

SetRoutineCommand::SetRoutineCommand(DesignPresenter* p, core::Direction direction,
                                     core::Routine before, core::Routine after)
    : presenter_(p), direction_(direction), before_(before), after_(after) {
    setText(QStringLiteral("change %1 routine to %2")
                .arg(directionTitle(direction_), routineTitle(after)));
}

void SetRoutineCommand::redo() {
    presenter_->applyRoutine(direction_, after_);
}
void SetRoutineCommand::undo() {
    presenter_->applyRoutine(direction_, before_);
}

SetNameCommand::SetNameCommand(DesignPresenter* p, std::string before, std::string after,
                               int session)
    : presenter_(p), before_(std::move(before)), after_(std::move(after)), session_(session) {
    setText(QStringLiteral("rename bushing"));
}

void SetNameCommand::redo() {
    presenter_->applyName(after_);
}
void SetNameCommand::undo() {
    presenter_->applyName(before_);
}

bool SetNameCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetNameCommand*>(other);
    if (o->session_ != session_) return false;
    after_ = o->after_;
    setObsolete(after_ == before_);
    return true;
}

SetDesignCommand::SetDesignCommand(DesignPresenter* p, core::Design before, core::Design after,
                                   const QString& text, core::Direction direction)
    : presenter_(p), direction_(direction), before_(std::move(before)), after_(std::move(after)) {
    setText(text);
}

void SetDesignCommand::redo() {
    presenter_->applyDesign(after_, direction_);
}
void SetDesignCommand::undo() {
    presenter_->applyDesign(before_, direction_);
}

}  // namespace bushing::ui
