#pragma once
// The table of a table elastic curve (issue 24), beside the static plot: one row per point,
// deflection and force in the direction's units. It only displays: every edit (a cell, a
// row added or removed) goes out as the whole new table in tableEdited(), which the window
// hands to the presenter as one undo step; what it shows comes back through setTable().
// Whether the table is valid (increasing, at least 3 points) is core::validate's to say.
#include <QString>
#include <QWidget>
#include <vector>

#include "bushing/core/model/elastic.hpp"

class QLabel;
class QPushButton;
class QTableWidget;

namespace bushing::ui {

class StaticTableEditor : public QWidget {
    Q_OBJECT
  public:
    explicit StaticTableEditor(QWidget* parent = nullptr);

    // Shows `points` under column titles with units ("Deflection x [mm]", "Force F [N]"),
    // editable or read-only (a direction that follows another). Emits nothing.
    void setTable(const std::vector<core::ElasticPoint>& points, const QString& deflectionTitle,
                  const QString& forceTitle, bool editable);
    const std::vector<core::ElasticPoint>& points() const { return points_; }
    QTableWidget* table() const { return table_; }
    QPushButton* addButton() const { return add_; }
    QPushButton* removeButton() const { return remove_; }
    // Selects a row (1-based, as the validity messages name them) and scrolls to it.
    void showRow(int row);

  signals:
    void tableEdited(const std::vector<core::ElasticPoint>& points, const QString& undoText);

  private:
    void cellEdited(int row, int column);
    void addRow();
    void removeRow();
    void fill();

    std::vector<core::ElasticPoint> points_;
    QTableWidget* table_;
    QPushButton* add_;
    QPushButton* remove_;
    QLabel* title_;
    bool filling_ = false;  // fill() is writing the cells: not an edit
};

// A cell's text as a number: '.' or ',' as the decimal separator, blanks around it
// ignored; NaN for anything else (text, inf, nan).
double parseTableNumber(const QString& text);

}  // namespace bushing::ui
