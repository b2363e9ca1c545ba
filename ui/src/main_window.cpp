#include "bushing/ui/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <filesystem>
#include <memory>

#include "bushing/core/export/adams.hpp"
#include "bushing/core/export/datasheet.hpp"
#if defined(BUSHING_UI_FMU)
#include "bushing/fmu/fmu_export.hpp"
#endif

#include "bushing/ui/adams_export_dialog.hpp"
#include "bushing/ui/application.hpp"
#include "bushing/ui/curve_csv.hpp"
#include "bushing/ui/datasheet.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/desktop_habits.hpp"
#include "bushing/ui/deviation_table_window.hpp"
#include "bushing/ui/fit_dialog.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/input_panel.hpp"
#include "bushing/ui/issue_list.hpp"
#include "bushing/ui/loop_plot.hpp"
#include "bushing/ui/measured_data.hpp"
#include "bushing/ui/measured_import_dialog.hpp"
#include "bushing/ui/measured_panel.hpp"
#include "bushing/ui/model_summary.hpp"
#include "bushing/ui/plot_options_bar.hpp"
#include "bushing/ui/plot_panel.hpp"
#include "bushing/ui/plot_view.hpp"
#include "bushing/ui/runin_window.hpp"

namespace bushing::ui {

namespace {

const char* kRecentKey = "recentFiles";
constexpr int kMaxRecent = 8;
const QString kDesignFilter = QStringLiteral("Bushing designs (*.json);;All files (*)");

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      presenter_(new DesignPresenter(this)),
      inputs_(new InputPanel(presenter_)),
      plots_(new PlotPanel),
      issues_(new IssueList),
      summary_(new ModelSummary),
      status_(new QLabel) {
    setWindowIcon(applicationIcon());

    auto* scroll = new QScrollArea;
    scroll->setWidget(inputs_);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumWidth(inputs_->sizeHint().width() +
                            scroll->verticalScrollBar()->sizeHint().width());

    auto* bottom = new QSplitter(Qt::Horizontal);
    bottom->addWidget(issues_);
    bottom->addWidget(summary_);
    bottom->setStretchFactor(0, 3);
    bottom->setStretchFactor(1, 2);
    bottom->setChildrenCollapsible(false);

    auto* plotArea = new QWidget;
    auto* plotLayout = new QVBoxLayout(plotArea);
    plotLayout->setContentsMargins(0, 0, 0, 0);
    plotLayout->setSpacing(2);
    plotLayout->addWidget(new PlotOptionsBar(presenter_));
    plotLayout->addWidget(plots_, 1);

    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(plotArea);
    right->addWidget(bottom);
    right->setStretchFactor(0, 1);
    right->setStretchFactor(1, 0);
    right->setChildrenCollapsible(false);
    // The findings and summary strip starts at about six lines; the plots get the rest.
    right->setSizes({10 * fontMetrics().lineSpacing() * 6, fontMetrics().lineSpacing() * 6});

    auto* main = new QSplitter(Qt::Horizontal);
    main->addWidget(scroll);
    main->addWidget(right);
    main->setStretchFactor(0, 0);
    main->setStretchFactor(1, 1);
    main->setChildrenCollapsible(false);
    setCentralWidget(main);

    statusBar()->addWidget(status_, 1);
    createActions();
    createMenus();
    createMeasuredUi();
    createStaticCurveUi();

    connect(presenter_, &DesignPresenter::evaluated, this, &MainWindow::onEvaluated);
    connect(presenter_, &DesignPresenter::documentChanged, this, &MainWindow::updateTitle);
    connect(presenter_, &DesignPresenter::designChanged, this, &MainWindow::updateTitle);
    connect(issues_, &IssueList::inputActivated, inputs_, &InputPanel::focusInput);
    // The open file changed on disk: ask before reloading (tests inject the answer).
    presenter_->setReloadPrompt([this](const QString& path, bool unsaved) {
        return QMessageBox::question(
                   this, QStringLiteral("Design changed on disk"),
                   QStringLiteral("%1 was changed by another program.%2\n\nReload it from disk?")
                       .arg(QDir::toNativeSeparators(path),
                            unsaved ? QStringLiteral(" Reloading discards your unsaved changes.")
                                    : QString()),
                   QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
    });
    connect(presenter_, &DesignPresenter::fileReloadFailed, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });

    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray())) {
        const QSize available = screen() ? screen()->availableSize() : QSize(1400, 900);
        resize(std::min(1400, available.width() * 95 / 100),
               std::min(900, available.height() * 95 / 100));
    }
    updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
    QStyle* s = style();
    newAction_ = new QAction(s->standardIcon(QStyle::SP_FileIcon), QStringLiteral("&New"), this);
    newAction_->setShortcuts(QKeySequence::New);
    newAction_->setToolTip(QStringLiteral("New design from the defaults"));
    connect(newAction_, &QAction::triggered, this, &MainWindow::newDesign);

    openAction_ = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton),
                              QStringLiteral("&Open\u2026"), this);
    openAction_->setShortcuts(QKeySequence::Open);
    connect(openAction_, &QAction::triggered, this, &MainWindow::openDialog);

    saveAction_ =
        new QAction(s->standardIcon(QStyle::SP_DialogSaveButton), QStringLiteral("&Save"), this);
    saveAction_->setShortcuts(QKeySequence::Save);
    connect(saveAction_, &QAction::triggered, this, &MainWindow::save);

    saveAsAction_ = new QAction(QStringLiteral("Save &As\u2026"), this);
    saveAsAction_->setShortcuts(QKeySequence::SaveAs);
    if (saveAsAction_->shortcuts().isEmpty())  // the platform has none (plain X11): the usual
        saveAsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    connect(saveAsAction_, &QAction::triggered, this, &MainWindow::saveAs);

    undoAction_ = presenter_->undoStack()->createUndoAction(this, QStringLiteral("&Undo"));
    undoAction_->setShortcuts(QKeySequence::Undo);
    undoAction_->setIcon(s->standardIcon(QStyle::SP_ArrowBack));
    redoAction_ = presenter_->undoStack()->createRedoAction(this, QStringLiteral("&Redo"));
    // Ctrl+Shift+Z and Ctrl+Y on every platform (the platform's own first, when it has others)
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    for (const QKeySequence& k :
         {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)})
        if (!redoKeys.contains(k)) redoKeys << k;
    redoAction_->setShortcuts(redoKeys);
    redoAction_->setIcon(s->standardIcon(QStyle::SP_ArrowForward));

    exportAllAction_ = new QAction(s->standardIcon(QStyle::SP_DriveHDIcon),
                                   QStringLiteral("All Plotted Curves (CSV)\u2026"), this);
    exportAllAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    exportAllAction_->setToolTip(QStringLiteral("Write every plotted curve into one CSV file"));
    connect(exportAllAction_, &QAction::triggered, this, &MainWindow::exportAllDialog);

    fieldExportAction_ = new QAction(QStringLiteral("Adams FIELD statements (.adm)\u2026"), this);
    fieldExportAction_->setToolTip(QStringLiteral(
        "FIELD statements with the USER par-list for the bushing_fiesub library, one per "
        "modelled direction, with a preview"));
    connect(fieldExportAction_, &QAction::triggered, this, [this] { exportAdamsDialog(true); });
    busExportAction_ = new QAction(QStringLiteral("Adams/Car bushing file (.bus)\u2026"), this);
    busExportAction_->setToolTip(QStringLiteral(
        "TeimOrbit property file: static curves and equivalent damping, with a preview"));
    connect(busExportAction_, &QAction::triggered, this, [this] { exportAdamsDialog(false); });
    rigExportAction_ = new QAction(QStringLiteral("Adams test rig (.adm + .acf)\u2026"), this);
    rigExportAction_->setObjectName(QStringLiteral("action:exportRig"));
    rigExportAction_->setToolTip(QStringLiteral(
        "The bushing alone in Adams: a dataset and a command file that drive the shown direction "
        "at the first plotted amplitude and the loop frequency (as bushing-cli export --format "
        "adams-rig)"));
    connect(rigExportAction_, &QAction::triggered, this, &MainWindow::exportRigDialog);
}

QString MainWindow::designFileStem() const {
    return fileStemFromName(presenter_->design().name);
}

void MainWindow::exportRigDialog() {
    QString path = QFileDialog::getSaveFileName(
        this, QStringLiteral("Export Adams test rig"),
        suggestedSavePath(presenter_->filePath(), designFileStem(), QStringLiteral("_rig.adm")),
        QStringLiteral("Adams datasets (*.adm);;All files (*)"));
    if (path.isEmpty()) return;
    if (path.endsWith(QStringLiteral(".adm"), Qt::CaseInsensitive)) path.chop(4);
    core::RigExportOptions o;
    o.direction = presenter_->direction();
    const PlotOptions& plotted = presenter_->plotOptions();
    o.amplitudeMm = plotted.amplitudesMm.empty() ? core::referenceAmplitudeMm(presenter_->rubber())
                                                 : plotted.amplitudesMm.front();
    o.frequencyHz = plotLoopFrequencyHz(plotted, presenter_->rubber());
    o.baseName = QFileInfo(path).fileName().toStdString();
    o.field.timestamp = core::utcTimestampNow();
    const core::Design design = presenter_->design();
    const std::string base = QDir::toNativeSeparators(path).toStdString();
    auto* watcher = new QFutureWatcher<QString>(this);
    connect(watcher, &QFutureWatcher<QString>::finished, this, [this, watcher, path] {
        const QString error = watcher->result();
        watcher->deleteLater();
        if (!error.isEmpty())
            QMessageBox::critical(this, QStringLiteral("Test rig not written"), error);
        else
            statusBar()->showMessage(
                QStringLiteral("Wrote %1.adm and .acf").arg(QDir::toNativeSeparators(path)), 6000);
    });
    statusBar()->showMessage(QStringLiteral("Writing the test rig\u2026"));
    // the run-in count simulates the solver's model: off the GUI thread
    watcher->setFuture(QtConcurrent::run([design, o, base]() -> QString {
        try {
            core::writeAdamsRig(base, core::exportAdamsRig(design, o));
            return {};
        } catch (const std::exception& e) {
            return QString::fromUtf8(e.what());
        }
    }));
}

void MainWindow::exportFmuDialog() {
#if defined(BUSHING_UI_FMU)
    if (!exportError_.isEmpty()) {  // the action is disabled then; its shortcut or a script
        QMessageBox::warning(
            this, QStringLiteral("FMU not written"),
            QStringLiteral("The design has errors, no FMU written: %1").arg(exportError_));
        return;
    }
    // the units of the FMU's inputs and outputs, as bushing-cli's --units: a filter each
    const QString siUnits = QStringLiteral("FMU, SI units: m, N, s (*.fmu)");
    const QString mmUnits = QStringLiteral("FMU, mm, N, s (*.fmu)");
    QString units = siUnits;
    QString path = QFileDialog::getSaveFileName(
        this, QStringLiteral("Export FMU"),
        suggestedSavePath(presenter_->filePath(), designFileStem(), QStringLiteral(".fmu")),
        siUnits + QStringLiteral(";;") + mmUnits, &units);
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".fmu");
    fmu::FmuOptions fmuOptions;
    fmuOptions.units = units == mmUnits ? core::UnitSystem::MmNS : core::UnitSystem::MNS;
    // documentation/datasheet.pdf: the sheet as Export > Datasheet draws it
    core::DatasheetOptions sheet;
    if (const auto shown = presenter_->latest()) sheet.plot = shown->options;  // as plotted
    sheet.plot.direction = presenter_->direction();
    sheet.plot.otherDirections.reset();
    sheet.issued = core::utcTimestampNow();
    sheet.source = QFileInfo(presenter_->filePath()).fileName().toStdString();
    const core::Design design = presenter_->design();
    const std::string target = QDir::toNativeSeparators(path).toStdString();
    const auto done = [this, path](const QString& error) {
        if (!error.isEmpty())
            QMessageBox::critical(this, QStringLiteral("FMU not written"), error);
        else
            statusBar()->showMessage(
                QStringLiteral("Wrote FMU %1").arg(QDir::toNativeSeparators(path)), 6000);
    };
    // the datasheet's content (every direction calibrated) in a worker, its pages here (the
    // designer's plot classes), then the FMU (calibrations, the binaries, the zip) in a
    // worker again; writeFmu writes it atomically
    using Content = std::pair<std::shared_ptr<core::DatasheetContent>, QString>;
    auto* contentWatcher = new QFutureWatcher<Content>(this);
    connect(
        contentWatcher, &QFutureWatcherBase::finished, this,
        [this, contentWatcher, design, fmuOptions, target, done]() mutable {
            const auto [content, failed] = contentWatcher->result();
            contentWatcher->deleteLater();
            if (!content) return done(failed);
            try {
                const QByteArray pdf = renderDatasheet(*content).bytes;
                fmuOptions.datasheetPdf.assign(pdf.constData(),
                                               static_cast<std::size_t>(pdf.size()));
            } catch (const std::exception& e) {
                return done(QString::fromUtf8(e.what()));
            }
            auto* writeWatcher = new QFutureWatcher<QString>(this);
            connect(writeWatcher, &QFutureWatcherBase::finished, this, [writeWatcher, done] {
                done(writeWatcher->result());
                writeWatcher->deleteLater();
            });
            writeWatcher->setFuture(QtConcurrent::run([design, fmuOptions, target]() -> QString {
                try {
                    fmu::writeFmu(design, fmuOptions, target);
                    return {};
                } catch (const std::exception& e) {
                    return QString::fromUtf8(e.what());
                }
            }));
        });
    statusBar()->showMessage(QStringLiteral("Writing the FMU\u2026"));
    contentWatcher->setFuture(QtConcurrent::run([design, sheet]() -> Content {
        try {
            return {std::make_shared<core::DatasheetContent>(core::datasheetContent(design, sheet)),
                    {}};
        } catch (const std::exception& e) {
            return {nullptr, QString::fromUtf8(e.what())};
        }
    }));
#endif
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
    file->addAction(newAction_);
    file->addAction(openAction_);
    recentMenu_ = file->addMenu(QStringLiteral("Open &Recent"));
    connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
    file->addSeparator();
    file->addAction(saveAction_);
    file->addAction(saveAsAction_);
    file->addSeparator();
    // Export > Datasheet: the same sheet as `bushing-cli datasheet` (ui/datasheet.hpp), its
    // content off the GUI thread since it calibrates every direction
    auto* datasheet = new QAction(QStringLiteral("&Datasheet (PDF)\u2026"), this);
    connect(datasheet, &QAction::triggered, this, [this] {
        const QString start = suggestedSavePath(presenter_->filePath(), designFileStem(),
                                                QStringLiteral("_datasheet.pdf"));
        QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Export datasheet"), start,
                                                    QStringLiteral("PDF files (*.pdf)"));
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".pdf");
        core::DatasheetOptions o;
        if (const auto shown = presenter_->latest()) o.plot = shown->options;  // as plotted
        o.plot.direction = presenter_->direction();
        o.plot.otherDirections.reset();
        o.issued = core::utcTimestampNow();
        o.source = QFileInfo(presenter_->filePath()).fileName().toStdString();
        const core::Design design = presenter_->design();
        const std::filesystem::path target = QDir::toNativeSeparators(path).toStdString();
        // the content (every direction calibrated) in a worker; the pages, drawn by the
        // designer's plot classes, and the file on the GUI thread
        using Content = std::pair<std::shared_ptr<core::DatasheetContent>, QString>;
        auto* watcher = new QFutureWatcher<Content>(this);
        connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, path, target] {
            const auto [content, failed] = watcher->result();
            watcher->deleteLater();
            QString error = failed;
            try {
                if (content) writeDatasheetPdf(renderDatasheet(*content), target);
            } catch (const std::exception& e) {
                error = QString::fromUtf8(e.what());
            }
            if (!error.isEmpty())
                QMessageBox::critical(this, QStringLiteral("Datasheet not written"), error);
            else
                statusBar()->showMessage(
                    QStringLiteral("Wrote datasheet %1").arg(QDir::toNativeSeparators(path)), 6000);
        });
        statusBar()->showMessage(QStringLiteral("Writing the datasheet\u2026"));
        watcher->setFuture(QtConcurrent::run([design, o]() -> Content {
            try {
                return {std::make_shared<core::DatasheetContent>(core::datasheetContent(design, o)),
                        {}};
            } catch (const std::exception& e) {
                return {nullptr, QString::fromUtf8(e.what())};
            }
        }));
    });
    datasheet->setObjectName(QStringLiteral("action:exportDatasheet"));
    datasheet->setToolTip(QStringLiteral(
        "One A4 PDF to hand on: inputs, findings, the five plots, derived parameters, the "
        "deviation table of the measured data shown and the FIELD statements"));
    exportActions_.emplace_back(datasheet, datasheet->toolTip());
    // Close closes the document (asking about unsaved changes first), Quit the application.
    QAction* closeDocument =
        file->addAction(QStringLiteral("&Close"), this, &MainWindow::closeDocument);
    closeDocument->setObjectName(QStringLiteral("action:close"));
    closeDocument->setShortcuts(QKeySequence::Close);
    closeDocument->setToolTip(QStringLiteral("Close the design and start from the defaults"));
    QAction* quit = file->addAction(QStringLiteral("&Quit"), this, &QWidget::close);
    quit->setObjectName(QStringLiteral("action:quit"));
    quit->setShortcuts(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(QStringLiteral("&Edit"));
    edit->addAction(undoAction_);
    edit->addAction(redoAction_);

    // View > Run-in from Rest: the shown direction's first cycles from rest (issue 13)
    QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
    QAction* runIn = view->addAction(QStringLiteral("&Run-in from Rest\u2026"), this, [this] {
        auto* w = findChild<RunInWindow*>();
        if (!w) w = new RunInWindow(presenter_, this);
        w->show();
        w->raise();
    });
    runIn->setObjectName(QStringLiteral("action:runIn"));

    QMenu* exportMenu = menuBar()->addMenu(QStringLiteral("E&xport"));
    exportMenu->setToolTipsVisible(true);
    exportMenu->addAction(fieldExportAction_);
    exportMenu->addAction(busExportAction_);
    exportMenu->addAction(rigExportAction_);
#if defined(BUSHING_UI_FMU)
    // Export > FMU: the design in any FMI 2.0 tool (issue 23)
    QAction* fmu = exportMenu->addAction(QStringLiteral("&FMU (FMI 2.0)\u2026"), this,
                                         &MainWindow::exportFmuDialog);
    fmu->setObjectName(QStringLiteral("action:exportFmu"));
    fmu->setToolTip(QStringLiteral(
        "One FMI 2.0 FMU (Model Exchange and Co-Simulation) of every modelled direction, for "
        "Simulink, Amesim, Dymola, Simpack, MotionSolve or Adams (as bushing-cli export "
        "--format fmu)"));
    exportActions_.emplace_back(fmu, fmu->toolTip());
#endif
    exportMenu->addSeparator();
    exportMenu->addAction(datasheet);
    exportMenu->addSeparator();
    exportMenu->addAction(exportAllAction_);
    exportMenu->addSeparator();
    const std::vector<PlotView*> plots = plots_->plots();
    for (std::size_t i = 0; i < plots.size(); ++i) {
        const int index = static_cast<int>(i);
        QAction* a =
            exportMenu->addAction(QStringLiteral("%1 (CSV)\u2026").arg(plots[i]->axes().title),
                                  this, [this, index] { exportPlotDialog(index); });
        a->setToolTip(QStringLiteral("Write the curves of this plot into a CSV file"));
        exportActions_.emplace_back(a, a->toolTip());
    }

    QMenu* help = menuBar()->addMenu(QStringLiteral("&Help"));
    QAction* guide = help->addAction(QStringLiteral("User's &Guide"), this, [this] {
        const QString path = userGuidePath();
        if (path.isEmpty() || !QDesktopServices::openUrl(QUrl::fromLocalFile(path)))
            QMessageBox::information(
                this, QStringLiteral("User's Guide"),
                path.isEmpty()
                    ? QStringLiteral("The user's guide (guide.md) is not installed with this "
                                     "program. It is docs/guide.md in the source tree.")
                    : QStringLiteral("No program opens %1: open it in a text editor or a "
                                     "Markdown viewer.")
                          .arg(QDir::toNativeSeparators(path)));
    });
    guide->setObjectName(QStringLiteral("action:guide"));
    guide->setShortcuts(QKeySequence::HelpContents);
    help->addSeparator();
    help->addAction(QStringLiteral("&About Bushing Designer"), this, &MainWindow::about);

    QToolBar* tools = addToolBar(QStringLiteral("Main"));
    tools->setObjectName(QStringLiteral("toolbar:main"));
    tools->setMovable(false);
    tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tools->setIconSize(QSize(18, 18));
    tools->addAction(newAction_);
    tools->addAction(openAction_);
    tools->addAction(saveAction_);
    tools->addSeparator();
    // Fixed texts in the toolbar (the menu shows what will be undone), so it never resizes.
    QUndoStack* stack = presenter_->undoStack();
    QAction* undoTool =
        tools->addAction(undoAction_->icon(), QStringLiteral("Undo"), stack, &QUndoStack::undo);
    QAction* redoTool =
        tools->addAction(redoAction_->icon(), QStringLiteral("Redo"), stack, &QUndoStack::redo);
    undoTool->setEnabled(stack->canUndo());
    redoTool->setEnabled(stack->canRedo());
    connect(stack, &QUndoStack::canUndoChanged, undoTool, &QAction::setEnabled);
    connect(stack, &QUndoStack::canRedoChanged, redoTool, &QAction::setEnabled);
    connect(stack, &QUndoStack::undoTextChanged, undoTool, [undoTool](const QString& t) {
        undoTool->setToolTip(t.isEmpty() ? QStringLiteral("Undo")
                                         : QStringLiteral("Undo %1").arg(t));
    });
    connect(stack, &QUndoStack::redoTextChanged, redoTool, [redoTool](const QString& t) {
        redoTool->setToolTip(t.isEmpty() ? QStringLiteral("Redo")
                                         : QStringLiteral("Redo %1").arg(t));
    });
    tools->addSeparator();
    QAction* exportTool = tools->addAction(exportAllAction_->icon(), QStringLiteral("Export CSV"));
    exportTool->setToolTip(exportAllAction_->toolTip());
    connect(exportTool, &QAction::triggered, exportAllAction_, &QAction::trigger);
    for (QAction* a :
         {exportAllAction_, fieldExportAction_, busExportAction_, rigExportAction_, exportTool})
        exportActions_.emplace_back(a, a->toolTip());
}

void MainWindow::onEvaluated(const std::shared_ptr<const Evaluation>& e) {
    const std::shared_ptr<const Evaluation> lastValid = presenter_->lastValid();
    plots_->showEvaluation(*e, lastValid.get());
    issues_->showIssues(e->calibration.issues, presenter_->otherDirectionIssues(), e->direction);
    summary_->showEvaluation(*e);
    summary_->setVisible(e->ok());  // without a model the findings get the whole width
    int errors = 0;
    for (const core::Issue& i : e->calibration.issues)
        errors += i.severity == core::Severity::Error;
    QString text =
        e->ok() ? QStringLiteral("Model calibrated and simulated in %1 ms")
                      .arg(QString::number(e->computeMs, 'f', 1))
                : QStringLiteral("No valid model: %1 error%2 \u2014 export disabled until fixed")
                      .arg(errors)
                      .arg(errors == 1 ? "" : "s");
    if (e->ok() && e->options.compareRoutine && !e->compare)
        text +=
            QStringLiteral("; %1 (compare) does not calibrate this design: %2")
                .arg(routineLabel(*e->options.compareRoutine),
                     e->compareIssues.empty() ? QString()
                                              : panelNotation(e->compareIssues.front().message));
    if (!e->modelled)
        text = QStringLiteral("Direction %1 is not modelled (exported as zero stiffness)")
                   .arg(directionTitle(e->direction));
    status_->setText(text);
    // Export needs every modelled direction free of errors; the direction shown being
    // not modelled does not block exporting the others.
    std::vector<core::Issue> exportIssues =
        e->modelled ? e->calibration.issues : std::vector<core::Issue>{};
    const std::vector<core::Issue>& others = presenter_->otherDirectionIssues();
    exportIssues.insert(exportIssues.end(), others.begin(), others.end());
    updateExportActions(exportIssues);
}

void MainWindow::updateExportActions(const std::vector<core::Issue>& issues) {
    const auto error = std::find_if(issues.begin(), issues.end(), [](const core::Issue& i) {
        return i.severity == core::Severity::Error;
    });
    exportError_ = error == issues.end() ? QString() : QString::fromStdString(error->message);
    for (const auto& [action, tip] : exportActions_) {
        action->setEnabled(error == issues.end());
        action->setToolTip(
            error == issues.end()
                ? tip
                : QStringLiteral("Export is disabled while the design has errors: %1")
                      .arg(QString::fromStdString(error->message)));
    }
}

void MainWindow::exportAdamsDialog(bool field) {
    AdamsExportDialog dialog(
        presenter_, field ? AdamsExportDialog::Format::Field : AdamsExportDialog::Format::Bus,
        this);
    if (dialog.exec() == QDialog::Accepted)
        statusBar()->showMessage(
            QStringLiteral("Exported %1").arg(QDir::toNativeSeparators(dialog.savedPath())), 4000);
}

void MainWindow::updateTitle() {
    const QString path = presenter_->filePath();
    const QString file = path.isEmpty() ? QStringLiteral("Untitled") : QFileInfo(path).fileName();
    setWindowTitle(QStringLiteral("%1[*] \u2014 %2 \u2014 Bushing Designer")
                       .arg(file, QString::fromStdString(presenter_->design().name)));
    setWindowModified(presenter_->isModified());
}

bool MainWindow::openFile(const QString& path) {
    QString error;
    if (!presenter_->openFile(path, &error)) {
        QMessageBox::critical(this, QStringLiteral("Cannot open design"), error);
        return false;
    }
    addRecentFile(presenter_->filePath());
    plots_->resetViews();  // another document: the user's zoom was for the old one
    statusBar()->showMessage(QStringLiteral("Opened %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

std::vector<core::Curve> MainWindow::allPlottedCurves() const {
    std::vector<core::Curve> all;
    for (const PlotView* plot : plots_->plots()) {
        std::vector<core::Curve> curves = plottedCurves(plot->axes(), plot->content());
        all.insert(all.end(), std::make_move_iterator(curves.begin()),
                   std::make_move_iterator(curves.end()));
    }
    return all;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings().setValue(QStringLiteral("window/geometry"), saveGeometry());
    event->accept();
}

bool MainWindow::maybeSave() {
    if (!presenter_->isModified()) return true;
    const auto answer = QMessageBox::warning(
        this, QStringLiteral("Unsaved changes"),
        QStringLiteral("The design has unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

bool MainWindow::save() {
    if (presenter_->filePath().isEmpty()) return saveAs();
    QString error;
    if (!presenter_->saveFile(presenter_->filePath(), &error)) {
        QMessageBox::critical(this, QStringLiteral("Cannot save design"), error);
        return false;
    }
    statusBar()->showMessage(
        QStringLiteral("Saved %1").arg(QDir::toNativeSeparators(presenter_->filePath())), 4000);
    return true;
}

bool MainWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(
        this, QStringLiteral("Save design"),
        presenter_->filePath().isEmpty()
            ? suggestedSavePath({}, designFileStem(), QStringLiteral(".json"))
            : presenter_->filePath(),
        kDesignFilter);
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
    QString error;
    if (!presenter_->saveFile(path, &error)) {
        QMessageBox::critical(this, QStringLiteral("Cannot save design"), error);
        return false;
    }
    addRecentFile(presenter_->filePath());
    statusBar()->showMessage(QStringLiteral("Saved %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

void MainWindow::newDesign() {
    if (!maybeSave()) return;
    presenter_->newDesign();
    plots_->resetViews();
}

void MainWindow::closeDocument() {
    newDesign();
}

QString MainWindow::userGuidePath() {
    const QDir bin(QCoreApplication::applicationDirPath());
    // installed: <prefix>/bin and <prefix>/<docdir> (the build's CMAKE_INSTALL_DOCDIR); not
    // installed: the build tree (build/app/designer, build/tests/ui, ...) inside the source tree
    QStringList candidates = {
        bin.filePath(QStringLiteral("../" BUSHING_INSTALL_DOCDIR "/guide.md"))};
    QDir up = bin;
    for (int level = 0; level < 5 && up.cdUp(); ++level)
        candidates << up.filePath(QStringLiteral("docs/guide.md"));
    for (const QString& c : candidates)
        if (QFileInfo(c).isFile()) return QFileInfo(c).canonicalFilePath();
    return {};
}

void MainWindow::openDialog() {
    if (!maybeSave()) return;
    const QString path =
        QFileDialog::getOpenFileName(this, QStringLiteral("Open design"),
                                     QFileInfo(presenter_->filePath()).path(), kDesignFilter);
    if (!path.isEmpty()) openFile(path);
}

void MainWindow::exportAllDialog() {
    const QString start =
        suggestedSavePath(presenter_->filePath(), designFileStem(), QStringLiteral("_curves.csv"));
    const QString path =
        QFileDialog::getSaveFileName(this, QStringLiteral("Export all plotted curves"), start,
                                     QStringLiteral("CSV files (*.csv)"));
    if (path.isEmpty()) return;
    const std::vector<core::Curve> curves = allPlottedCurves();
    QString error;
    if (!writeCurvesCsv(path, curves, &error)) {
        QMessageBox::critical(this, QStringLiteral("Export failed"), error);
        return;
    }
    statusBar()->showMessage(QStringLiteral("Wrote %1 curves to %2")
                                 .arg(curves.size())
                                 .arg(QDir::toNativeSeparators(path)),
                             6000);
}

void MainWindow::exportPlotDialog(int plotIndex) {
    const std::vector<PlotView*> plots = plots_->plots();
    if (plotIndex < 0 || plotIndex >= static_cast<int>(plots.size())) return;
    const PlotView* plot = plots[static_cast<std::size_t>(plotIndex)];
    const QString start =
        suggestedSavePath(presenter_->filePath(), designFileStem(),
                          QStringLiteral("_") + plot->axes().exportName + QStringLiteral(".csv"));
    const QString path =
        QFileDialog::getSaveFileName(this, QStringLiteral("Export %1").arg(plot->axes().title),
                                     start, QStringLiteral("CSV files (*.csv)"));
    if (path.isEmpty()) return;
    QString error;
    if (!writeCurvesCsv(path, plottedCurves(plot->axes(), plot->content()), &error))
        QMessageBox::critical(this, QStringLiteral("Export failed"), error);
    else
        statusBar()->showMessage(QStringLiteral("Wrote %1").arg(QDir::toNativeSeparators(path)),
                                 4000);
}

void MainWindow::createMeasuredUi() {
    measured_ = new MeasuredController(presenter_, this);
    measuredPanel_ = new MeasuredPanel(measured_);
    auto* dock = new QDockWidget(QStringLiteral("Measured Data"), this);
    dock->setObjectName(QStringLiteral("dock:measured"));
    dock->setWidget(measuredPanel_);
    dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                      QDockWidget::DockWidgetFloatable);
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    resizeDocks({dock}, {fontMetrics().lineSpacing() * 8}, Qt::Vertical);
    dock->setVisible(!presenter_->design().measured.empty());
    connect(measuredPanel_, &MeasuredPanel::importRequested, this,
            [this] { importMeasuredDialog(); });
    connect(measured_, &MeasuredController::filesChanged, this, [this, dock] {
        if (!measured_->files().empty()) dock->setVisible(true);
        const auto failed = std::count_if(measured_->files().begin(), measured_->files().end(),
                                          [](const MeasuredFile& f) { return !f.ok(); });
        if (failed > 0)
            statusBar()->showMessage(
                QStringLiteral("%1 measured-data file%2 could not be read: see Measured Data")
                    .arg(failed)
                    .arg(failed == 1 ? "" : "s"),
                8000);
        showMeasuredOnPlots();
    });

    QMenu* file = menuBar()->actions().isEmpty() ? nullptr : menuBar()->actions().front()->menu();
    auto* import = new QAction(QStringLiteral("Import &Measured Data…"), this);
    import->setObjectName(QStringLiteral("action:importMeasured"));
    import->setToolTip(
        QStringLiteral("Overlay test-rig loops or a stiffness table (CSV) on the model"));
    connect(import, &QAction::triggered, this, [this] { importMeasuredDialog(); });
    if (file)
        file->insertAction(file->actions().value(file->actions().indexOf(saveAsAction_) + 1),
                           import);

    QMenu* m = new QMenu(QStringLiteral("&Measured"), this);
    menuBar()->insertMenu(menuBar()->actions().value(menuBar()->actions().size() - 1), m);
    m->addAction(import);
    QAction* table = m->addAction(QStringLiteral("&Deviation Table"), this, [this] {
        deviationTableWindow()->show();
        deviationTableWindow()->raise();
    });
    table->setObjectName(QStringLiteral("action:deviationTable"));
    QAction* fit =
        m->addAction(QStringLiteral("&Fit to Measured Data…"), this, &MainWindow::fitDialog);
    fit->setObjectName(QStringLiteral("action:fit"));
    QAction* fromData = m->addAction(QStringLiteral("&New Design from Measured Data…"), this,
                                     &MainWindow::newDesignFromMeasured);
    fromData->setObjectName(QStringLiteral("action:newDesignFromMeasured"));
    fromData->setToolTip(QStringLiteral(
        "Import test-rig files, read a start design off them and fit it (as bushing-cli fit)"));
    m->addSeparator();
    m->addAction(dock->toggleViewAction());
    showMeasuredOnPlots();
}

DeviationTableWindow* MainWindow::deviationTableWindow() {
    if (!deviation_) deviation_ = new DeviationTableWindow(measured_, this);
    return deviation_;
}

void MainWindow::showMeasuredOnPlots() {
    const std::vector<MeasuredFile> files = measured_->activeFiles();
    // the evaluation runs the model at these tests (the points are drawn now, the model's
    // loops at them and the deviation table with the evaluation that follows)
    std::vector<std::shared_ptr<const core::MeasuredData>> shown;
    for (const MeasuredFile& f : files) shown.push_back(f.data);
    presenter_->setMeasuredData(std::move(shown));
    plots_->setMeasured(files);
    if (const auto latest = presenter_->latest())
        plots_->showEvaluation(*latest, presenter_->lastValid().get());
}

void MainWindow::importMeasuredDialog(const QString& given, bool newDesign) {
    QString path = given;
    if (path.isEmpty())
        path = QFileDialog::getOpenFileName(
            this, QStringLiteral("Import measured data"), QFileInfo(presenter_->filePath()).path(),
            QStringLiteral("CSV files (*.csv *.txt *.tsv);;All files (*)"));
    if (path.isEmpty()) return;
    MeasuredImportDialog dialog(this, presenter_->direction());
    if (!dialog.load(path)) {
        QMessageBox::critical(this, QStringLiteral("Cannot import"), dialog.model().error());
        return;
    }
    // the first file of a new design chooses its kind of direction (a torsion test: rx); the
    // dialog offers Import only for data of its direction's kind
    if (const auto loaded = dialog.model().data();
        newDesign && loaded && !core::measuredMotionMismatch(*loaded, dialog.direction()).empty())
        dialog.setDirection(loaded->motion == core::MeasuredMotion::Rotational
                                ? core::Direction::Rx
                                : core::Direction::X);
    if (dialog.exec() != QDialog::Accepted || !dialog.model().ok()) return;
    presenter_->setCurrentDirection(dialog.direction());  // a file belongs to its direction
    measured_->addFile(path, dialog.model().mapping(), dialog.model().units(),
                       dialog.model().data());
    statusBar()->showMessage(QStringLiteral("Imported %1").arg(QDir::toNativeSeparators(path)),
                             4000);
}

void MainWindow::fitDialog() {
    // The fit moves a rubber direction's inputs; say why there is nothing to fit otherwise.
    const QString name = directionTitle(presenter_->direction());
    if (presenter_->directionState() == DirectionState::NotModelled) {
        QMessageBox::information(this, QStringLiteral("Fit to measured data"),
                                 QStringLiteral("Direction %1 is not modelled: model it first "
                                                "(the button under the direction tabs).")
                                     .arg(name));
        return;
    }
    if (presenter_->rubber().type != core::BushingType::Rubber) {
        QMessageBox::information(
            this, QStringLiteral("Fit to measured data"),
            QStringLiteral("Direction %1 is a %2 direction; the fit moves the calibration "
                           "points of rubber directions. Change its type to rubber to fit it.")
                .arg(name,
                     QString::fromUtf8(core::bushingTypeName(presenter_->rubber().type).data())));
        return;
    }
    for (const MeasuredFile& f : measured_->activeFiles())
        if (const std::string why = core::measuredMotionMismatch(*f.data, presenter_->direction());
            !why.empty()) {
            QMessageBox::information(
                this, QStringLiteral("Fit to measured data"),
                QStringLiteral("%1: %2.").arg(
                    QDir::toNativeSeparators(QString::fromStdString(f.data->source)),
                    QString::fromStdString(why)));
            return;
        }
    FitDialog dialog(measured_, this);
    dialog.exec();
}

void MainWindow::newDesignFromMeasured() {
    if (!maybeSave()) return;
    const QStringList paths = QFileDialog::getOpenFileNames(
        this, QStringLiteral("New design from measured data"),
        QFileInfo(presenter_->filePath()).path(),
        QStringLiteral("CSV files (*.csv *.txt *.tsv);;All files (*)"));
    if (paths.isEmpty()) return;
    presenter_->newDesign();
    plots_->resetViews();
    for (const QString& path : paths) importMeasuredDialog(path, path == paths.front());
    if (measured_->activeData().empty()) return;
    // the same data start and fit as `bushing-cli fit MEASURED...`: the dialog opens with the
    // start read off the data and waits for Fit; Apply as New Design makes the fitted
    // direction the new (modified, unsaved) design
    FitDialog dialog(measured_, this);
    dialog.setNewDesignMode(true);
    dialog.exec();
}

void MainWindow::about() {
    QMessageBox::about(
        this, QStringLiteral("About Bushing Designer"),
        QStringLiteral("<h3>Bushing Designer %1</h3>"
                       "<p>Rubber bushing models for MSC Adams from calibration points: an elastic "
                       "curve, a Berg friction element and a fractional viscous law realised by "
                       "Maxwell branches.</p>"
                       "<p>Units: mm, N, s, Hz, degrees.</p>"
                       "<p>Plots: drag to pan, wheel to zoom, double-click to fit; right-click to "
                       "export a plot's curves or image.</p>")
            .arg(QApplication::applicationVersion()));
}

void MainWindow::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value(QString::fromLatin1(kRecentKey)).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent) files.removeLast();
    settings.setValue(QString::fromLatin1(kRecentKey), files);
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList files = QSettings().value(QString::fromLatin1(kRecentKey)).toStringList();
    for (const QString& f : files) {
        recentMenu_->addAction(QDir::toNativeSeparators(f), this, [this, f] {
            if (maybeSave()) openFile(f);
        });
    }
    if (files.isEmpty()) recentMenu_->addAction(QStringLiteral("(none)"))->setEnabled(false);
}

}  // namespace bushing::ui
