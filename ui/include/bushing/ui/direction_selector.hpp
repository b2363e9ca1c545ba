#pragma once
// The direction strip at the top of the input panel: one tab per direction (x .. rz)
// saying whether it is modelled (and of which type), the same as another direction, or
// not modelled, and the structural actions of the direction shown: its type, "same as",
// model / remove, edit the same_as target, make it independent. Everything goes to the
// presenter; the widget only shows the presenter's state.
#include <QWidget>
#include <string>

#include "bushing/core/model/direction.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QTabBar;

namespace bushing::ui {

class DesignPresenter;

class DirectionSelector : public QWidget {
    Q_OBJECT
  public:
    explicit DirectionSelector(DesignPresenter* presenter, QWidget* parent = nullptr);

    QTabBar* tabs() const { return tabs_; }
    QComboBox* typeBox() const { return type_; }
    QComboBox* sameAsBox() const { return sameAs_; }
    QPushButton* modelButton() const { return model_; }
    QPushButton* removeButton() const { return remove_; }
    QPushButton* editTargetButton() const { return editTarget_; }
    QPushButton* independentButton() const { return independent_; }
    QLabel* stateLabel() const { return state_; }
    // The tab text of a direction ("x\nrubber", "y\n= x", "rz\nnot modelled").
    QString tabText(core::Direction direction) const;

  private:
    void refresh();

    DesignPresenter* presenter_;
    QTabBar* tabs_;
    QLabel* state_;
    QLabel* typeLabel_;
    QComboBox* type_;
    QLabel* sameAsLabel_;
    QComboBox* sameAs_;
    QPushButton* model_;
    QPushButton* remove_;
    QPushButton* editTarget_;
    QPushButton* independent_;
};

}  // namespace bushing::ui
