#pragma once
// The left-hand panel: bushing name, the direction selector (x .. rz with their state and
// type), the calibration routine (rubber) or the damping form (linear), and one row per
// input of the direction's type. It shows the presenter's design and sends every edit to
// the presenter.
#include <QWidget>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bushing/ui/evaluation.hpp"

class QComboBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QLineEdit;

namespace bushing::ui {

class DesignPresenter;
class DirectionSelector;
class ParameterRow;

class InputPanel : public QWidget {
    Q_OBJECT
  public:
    explicit InputPanel(DesignPresenter* presenter, QWidget* parent = nullptr);

    // nullptr for an unknown key.
    ParameterRow* row(const std::string& key) const;
    // Moves keyboard focus to the input's spin box (from the issue list).
    void focusInput(const std::string& key);
    QComboBox* routineBox() const { return routine_; }
    QComboBox* linearDampingBox() const { return damping_; }
    // The elastic curve's kind (polynomial, polynomial-asymmetric, table), in the "Elastic
    // curve" group; the group shows the rows the kind reads (core::elasticKindReads).
    QComboBox* elasticKindBox() const { return elasticKind_; }
    DirectionSelector* directionSelector() const { return selector_; }
    // Whether the row of an input is shown (its group belongs to the direction's type).
    bool isRowShown(const std::string& key) const;

  private:
    void refresh();
    void showIssues(const Evaluation& e);

    DesignPresenter* presenter_;
    QLineEdit* name_;
    DirectionSelector* selector_;
    QFormLayout* form_;
    QComboBox* routine_;
    QLabel* routineHelp_;
    QComboBox* damping_;
    QComboBox* elasticKind_;
    std::vector<ParameterRow*> rows_;
    std::vector<std::pair<QGroupBox*, core::BushingType>> groups_;
};

}  // namespace bushing::ui
