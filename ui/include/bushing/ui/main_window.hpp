#pragma once
// The designer window: input panel (left), the five plots, and below them the validity
// findings and the calibrated model. File and export commands live here; all design
// state lives in the DesignPresenter.
#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <utility>
#include <vector>

#include "bushing/core/evaluation/curves.hpp"

#include "bushing/ui/evaluation.hpp"

class QAction;
class QLabel;
class QMenu;

namespace bushing::ui {

class DesignPresenter;
class DeviationTableWindow;
class InputPanel;
class MeasuredController;
class MeasuredPanel;
class IssueList;
class ModelSummary;
class PlotPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    DesignPresenter* presenter() const { return presenter_; }
    InputPanel* inputPanel() const { return inputs_; }
    PlotPanel* plotPanel() const { return plots_; }
    IssueList* issueList() const { return issues_; }
    ModelSummary* modelSummary() const { return summary_; }
    // Measured data (issue 5): the files, their dock, and the deviation-table window.
    MeasuredController* measuredController() const { return measured_; }
    MeasuredPanel* measuredPanel() const { return measuredPanel_; }
    DeviationTableWindow* deviationTableWindow();
    // Imports a measured-data file through the import dialog (shown with exec()).
    // `newDesign`: the first file of "New Design from Measured Data", whose tests choose the
    // kind of direction (a torsion test's design is made in rx).
    void importMeasuredDialog(const QString& path = {}, bool newDesign = false);

    // File > Import Static Curve (issue 24): reads a force-deflection file with the measured
    // importer's column rules (core::importStaticCurve) and makes the shown rubber
    // direction's elastic curve a table of it, in one undo step. A slow test's branch is
    // taken as it is; for a quasi-static loop its centre line is offered (a question). An
    // empty path asks for one. False (with a message box) when nothing was imported.
    bool importStaticCurve(const QString& path = {});
    QAction* importStaticCurveAction() const { return importStaticCurveAction_; }

    // Opens a design; on failure shows the error (file, line, column, key) and keeps the
    // current design.
    bool openFile(const QString& path);
    // Export actions (for tests): all plotted curves (CSV), FIELD (.adm), .bus.
    QAction* exportAllAction() const { return exportAllAction_; }
    QAction* fieldExportAction() const { return fieldExportAction_; }
    QAction* busExportAction() const { return busExportAction_; }
    QAction* rigExportAction() const { return rigExportAction_; }
    QAction* redoAction() const { return redoAction_; }
    // The stem save dialogs propose: the design's name made a file name
    // ("front_lower_control_arm"), fileStemFromName.
    QString designFileStem() const;
    // Every curve of the five plots as shown, for Export > All Plotted Curves.
    std::vector<core::Curve> allPlottedCurves() const;
    // File > Close: closes the document (asking to save unsaved changes) and shows a new
    // default design; the window stays (File > Quit ends the application).
    void closeDocument();

    // Help > User's Guide: the guide installed beside the program (share/doc/...) or in
    // the source tree the program was built in; empty when there is none.
    static QString userGuidePath();

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void createActions();
    void createMenus();
    void onEvaluated(const std::shared_ptr<const Evaluation>& e);
    void updateTitle();
    bool maybeSave();
    bool save();
    bool saveAs();
    void newDesign();
    void openDialog();
    void exportAllDialog();
    void exportPlotDialog(int plotIndex);
    void exportAdamsDialog(bool field);
    void exportRigDialog();
    // Export > FMU: the design as an FMI 2.0 FMU, as bushing-cli export --format fmu writes
    // it (where the build has the FMU export, fmu/).
    void exportFmuDialog();
    // Enables the export actions, or disables them with the first error as the reason.
    void updateExportActions(const std::vector<core::Issue>& issues);
    void about();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void createMeasuredUi();
    // The static curve's table beside the plot and File > Import Static Curve
    // (main_window_static_curve.cpp).
    void createStaticCurveUi();
    void showStaticTable();  // the editor from the presenter's design
    void showMeasuredOnPlots();
    void fitDialog();
    // Measured > New Design from Measured Data: import, start from the data, fit.
    void newDesignFromMeasured();

    DesignPresenter* presenter_;
    InputPanel* inputs_;
    PlotPanel* plots_;
    IssueList* issues_;
    ModelSummary* summary_;
    QLabel* status_;
    QMenu* recentMenu_ = nullptr;
    QAction* newAction_ = nullptr;
    QAction* openAction_ = nullptr;
    QAction* saveAction_ = nullptr;
    QAction* saveAsAction_ = nullptr;
    QAction* undoAction_ = nullptr;
    QAction* redoAction_ = nullptr;
    QAction* exportAllAction_ = nullptr;
    QAction* fieldExportAction_ = nullptr;
    QAction* busExportAction_ = nullptr;
    QAction* rigExportAction_ = nullptr;
    QAction* importStaticCurveAction_ = nullptr;
    // Every export action with its tooltip when enabled.
    std::vector<std::pair<QAction*, QString>> exportActions_;
    // The first error of the design (any direction) while it has one: the exports refuse
    // with it; empty when the design is valid.
    QString exportError_;
    MeasuredController* measured_ = nullptr;
    MeasuredPanel* measuredPanel_ = nullptr;
    DeviationTableWindow* deviation_ = nullptr;
};

}  // namespace bushing::ui
