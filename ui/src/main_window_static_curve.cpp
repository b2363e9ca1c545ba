// The designer's static-curve table (issue 24): the editor beside the static plot, filled from
// the presenter's design, and File > Import Static Curve.
#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTableWidget>

#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/measured/static_curve_import.hpp"
#include "bushing/core/support/errors.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/issue_list.hpp"
#include "bushing/ui/main_window.hpp"
#include "bushing/ui/plot_panel.hpp"
#include "bushing/ui/static_table_editor.hpp"

namespace bushing::ui {

void MainWindow::createStaticCurveUi() {
    StaticTableEditor* editor = plots_->tableEditor();
    connect(presenter_, &DesignPresenter::designChanged, this, &MainWindow::showStaticTable);
    connect(editor, &StaticTableEditor::tableEdited, this,
            [this](const std::vector<core::ElasticPoint>& points, const QString& text) {
                presenter_->setElasticTable(points, text);
            });
    // a finding about the table: to the table, at the row core::validate names ("elastic
    // table row 7: ...")
    connect(issues_, &IssueList::inputActivated, this, [this](const std::string& key) {
        StaticTableEditor* table = plots_->tableEditor();
        if (key != "elastic.table" || !table->isVisible()) return;
        table->table()->setFocus();
        const auto latest = presenter_->latest();
        if (!latest) return;
        static const QRegularExpression row(QStringLiteral("\\brow (\\d+)\\b"));
        for (const core::Issue& issue : latest->calibration.issues) {
            if (issue.inputs.empty() || issue.inputs.front() != key) continue;
            const QRegularExpressionMatch m = row.match(QString::fromStdString(issue.message));
            if (m.hasMatch()) table->showRow(m.captured(1).toInt());
            return;
        }
    });

    importStaticCurveAction_ = new QAction(QStringLiteral("Import &Static Curve\u2026"), this);
    importStaticCurveAction_->setObjectName(QStringLiteral("action:importStaticCurve"));
    importStaticCurveAction_->setToolTip(QStringLiteral(
        "Make the elastic curve a table read off a force-deflection file: a slow test's points, "
        "or a quasi-static loop's centre line"));
    connect(importStaticCurveAction_, &QAction::triggered, this, [this] { importStaticCurve(); });
    QMenu* file = menuBar()->actions().isEmpty() ? nullptr : menuBar()->actions().front()->menu();
    if (file) {
        QAction* after = nullptr;  // after Import Measured Data
        const QList<QAction*> actions = file->actions();
        for (qsizetype i = 0; i + 1 < actions.size(); ++i)
            if (actions[i]->objectName() == QStringLiteral("action:importMeasured"))
                after = actions[i + 1];
        file->insertAction(after, importStaticCurveAction_);
    }
    showStaticTable();
}

void MainWindow::showStaticTable() {
    const core::DirectionDesign& d = presenter_->rubber();
    const DirectionState state = presenter_->directionState();
    const bool table = state != DirectionState::NotModelled &&
                       d.type == core::BushingType::Rubber &&
                       d.elastic.kind == core::ElasticKind::Table;
    StaticTableEditor* editor = plots_->tableEditor();
    if (table) {
        const core::AxisTitles titles = core::axisTitles(presenter_->direction());
        editor->setTable(d.elastic.table, QString::fromStdString(titles.deflection),
                         QString::fromStdString(titles.force), state == DirectionState::Modelled);
    }
    editor->setVisible(table);
    importStaticCurveAction_->setEnabled(state == DirectionState::Modelled &&
                                         d.type == core::BushingType::Rubber);
}

bool MainWindow::importStaticCurve(const QString& given) {
    const core::DirectionDesign& d = presenter_->rubber();
    const QString direction = directionTitle(presenter_->direction());
    if (presenter_->directionState() != DirectionState::Modelled ||
        d.type != core::BushingType::Rubber) {
        QMessageBox::information(
            this, QStringLiteral("Import static curve"),
            QStringLiteral("Direction %1 has no elastic curve of its own: a static curve is "
                           "imported into a modelled rubber direction.")
                .arg(direction));
        return false;
    }
    QString path = given;
    if (path.isEmpty())
        path = QFileDialog::getOpenFileName(
            this, QStringLiteral("Import static curve"), QFileInfo(presenter_->filePath()).path(),
            QStringLiteral("CSV files (*.csv *.txt *.tsv);;All files (*)"));
    if (path.isEmpty()) return false;
    core::StaticCurveImport im;
    try {
        im = core::importStaticCurveFile(path.toStdString());
    } catch (const std::exception& e) {
        QMessageBox::critical(this, QStringLiteral("Cannot import static curve"),
                              QString::fromUtf8(e.what()));
        return false;
    }
    const std::string mismatch =
        core::motionMismatch(im.motion, im.motionColumn, presenter_->direction());
    if (!mismatch.empty()) {
        QMessageBox::critical(
            this, QStringLiteral("Cannot import static curve"),
            QStringLiteral("%1 is not for direction %2: %3.")
                .arg(QFileInfo(path).fileName(), direction, QString::fromStdString(mismatch)));
        return false;
    }
    const QString name = QFileInfo(path).fileName();
    if (im.shape == core::StaticCurveImport::Shape::Loop &&
        QMessageBox::question(
            this, QStringLiteral("Import static curve"),
            QStringLiteral("%1 is a loop (%2 samples, %3 branches between reversals), not a "
                           "single force-deflection branch.\n\nUse its centre line as the "
                           "static curve of direction %4? That is the mean of the loading "
                           "and unloading branches at equal deflection, %5 points; it is "
                           "the elastic curve where the friction is symmetric about it.")
                .arg(name)
                .arg(im.samples)
                .arg(im.branches)
                .arg(direction)
                .arg(im.points.size()),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) != QMessageBox::Yes)
        return false;
    presenter_->setElasticTable(std::move(im.points),
                                QStringLiteral("import static curve %1").arg(name), true);
    statusBar()->showMessage(
        QStringLiteral("Direction %1's elastic curve is now the table of %2").arg(direction, name),
        6000);
    return true;
}

}  // namespace bushing::ui
