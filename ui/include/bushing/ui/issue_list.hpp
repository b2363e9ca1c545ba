#pragma once
// The validity findings of the current design (core::validate via the evaluation), most
// severe first, with a one-line summary. Activating a finding asks for its main input.
#include <QWidget>
#include <string>
#include <vector>

#include "bushing/core/model/direction.hpp"
#include "bushing/core/support/issue.hpp"

class QLabel;
class QListWidget;

namespace bushing::ui {

class IssueList : public QWidget {
    Q_OBJECT
  public:
    explicit IssueList(QWidget* parent = nullptr);

    // `issues`: the direction shown (they decide "valid model"); `otherDirections`: the
    // findings of the directions not shown, listed after them (they block export only).
    // Each message reads in the units of its direction (rotational: deg, N*mm), as the
    // CLI and the datasheet write it (core direction_text.hpp).
    void showIssues(const std::vector<core::Issue>& issues,
                    const std::vector<core::Issue>& otherDirections = {},
                    core::Direction shown = core::Direction::X);
    int issueCount() const;
    QString issueText(int index) const;
    QString summary() const;

  protected:
    void resizeEvent(QResizeEvent* event) override;

  signals:
    // The main input (key path) of an activated finding.
    void inputActivated(const std::string& key);

  private:
    void updateMinimumHeight();

    int keptRows_ = 0;  // rows kept in view: the errors and the first warning
    QLabel* summary_;
    QListWidget* list_;
    std::vector<core::Issue> issues_;
};

}  // namespace bushing::ui
