#pragma once
// Measured > Deviation Table: per imported test, model against measurement (|K*| in %,
// loss angle in degrees, energy per cycle in %, loop RMS force error in % of peak), with
// the per-amplitude averages of thesis Table 6.1. Updated with each evaluation;
// Ctrl+C copies the selection and "Copy All" the whole table as tab-separated text.
#include <QString>
#include <QWidget>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/direction.hpp"

class QLabel;
class QTableWidget;

namespace bushing::ui {

class MeasuredController;

// The two tables (tests, per-amplitude averages) of one core::DeviationTable.
class DeviationTableView : public QWidget {
    Q_OBJECT
  public:
    // `compact`: test, x0, f and the four deviations only (side by side in the fit dialog).
    explicit DeviationTableView(QWidget* parent = nullptr, bool compact = false);
    void setTable(const core::DeviationTable& t);
    // Headers in the units of a direction (x0 [mm], |K*| [N/mm]; rotational deg, N*mm/deg).
    void setDirection(core::Direction d);
    const core::DeviationTable& table() const { return table_; }
    QTableWidget* rowsTable() const { return rows_; }
    QTableWidget* averagesTable() const { return averages_; }
    // Both tables with their headers, tab-separated, one row a line.
    QString allText() const;
    // The selected cells of the focused table (or of the tests table), tab-separated.
    QString selectionText() const;

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    core::DeviationTable table_;
    QTableWidget* rows_;
    QTableWidget* averages_;
};

// Tab-separated text of a table's cells (with the header row); `selectedOnly`: the
// bounding rows and columns of the selection.
QString tableText(const QTableWidget* t, bool selectedOnly);

class Throttle;

class DeviationTableWindow : public QWidget {
    Q_OBJECT
  public:
    explicit DeviationTableWindow(MeasuredController* controller, QWidget* parent = nullptr);
    DeviationTableView* view() const { return view_; }
    // Shows the table of the presenter's latest evaluation (which carries the active files).
    void refresh();
    QString message() const;
    // While evaluations stream in (a slider drag), the table follows every kRefreshMs: a
    // 70-row table's refresh costs about 7 ms, half a frame; showing the window, a file
    // toggled and message() refresh at once.
    static constexpr int kRefreshMs = 250;

  protected:
    void keyPressEvent(QKeyEvent* event) override;  // Escape closes the window
    void showEvent(QShowEvent* event) override;

  private:
    MeasuredController* controller_;
    DeviationTableView* view_;
    QLabel* status_;
    Throttle* refreshLater_;  // evaluations streaming in refresh the table every kRefreshMs
};

}  // namespace bushing::ui
