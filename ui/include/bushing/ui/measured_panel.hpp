#pragma once
// The list of imported measured-data files (a dock): each file with a check box
// (visible), its tests below it, and Import / Remove / Reload buttons. A file that
// cannot be read is listed with the importer's message in red.
#include <QWidget>

class QTreeWidget;
class QTreeWidgetItem;
class QPushButton;

namespace bushing::ui {

class MeasuredController;

class MeasuredPanel : public QWidget {
    Q_OBJECT
  public:
    explicit MeasuredPanel(MeasuredController* controller, QWidget* parent = nullptr);
    QTreeWidget* tree() const { return tree_; }
    // Index (Design::measured) of the selected file, or -1.
    int selectedFile() const;

  signals:
    void importRequested();

  private:
    void rebuild();

    MeasuredController* controller_;
    QTreeWidget* tree_;
    QPushButton* remove_;
    bool filling_ = false;
};

}  // namespace bushing::ui
