// Measured data in the designer (issue 5): import through the dialog's model, overlays on
// the plots, the file list (toggle, remove, undo), persistence by path, missing files,
// and the deviation-table window.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>
#include <algorithm>
#include <cstdio>

#include "bushing/core/fit.hpp"
#include "bushing/core/measured.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/deviation_table_window.hpp"
#include "bushing/ui/main_window.hpp"
#include "bushing/ui/measured_data.hpp"
#include "bushing/ui/measured_import_dialog.hpp"
#include "bushing/ui/measured_panel.hpp"
#include "bushing/ui/plot_panel.hpp"
#include "bushing/ui/plot_view.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::example;
using test::waitForEvaluation;
using test::waitUntil;

struct Window {
    MainWindow w;
    Window() {
        w.resize(1400, 900);
        w.show();
        EXPECT_TRUE(waitForEvaluation(*w.presenter()));
    }
    ~Window() { w.presenter()->newDesign(); }
    void settle() {
        waitForEvaluation(*w.presenter());
        waitUntil([] { return false; }, 60);
    }
    PlotView* plot(const char* name) { return w.findChild<PlotView*>(QString::fromLatin1(name)); }
    MeasuredController* measured() { return w.measuredController(); }
};

// Series of `plot` whose legend name starts with `prefix` (all of a file's groups).
std::vector<const Series*> seriesNamed(const PlotView* plot, const QString& prefix) {
    std::vector<const Series*> out;
    for (const Series& s : plot->content().series)
        if (s.name.startsWith(prefix) && !s.x.empty()) out.push_back(&s);
    return out;
}

std::size_t pointCount(const std::vector<const Series*>& s) {
    std::size_t n = 0;
    for (const Series* x : s) n += x->x.size();
    return n;
}

TEST(MeasuredImport, ModelDetectsTheExampleLoopsAndReRunsOnMappingEdits) {
    MeasuredImportModel m;
    ASSERT_TRUE(m.load(example("synthetic_loops.csv")));
    ASSERT_TRUE(m.ok()) << m.error().toStdString();
    EXPECT_EQ(m.preview().header.size(), 4u);
    EXPECT_GE(m.preview().rows.size(), 10u);
    EXPECT_EQ(m.detectedColumn(ColumnRole::Time), "time_s");
    EXPECT_EQ(m.detectedColumn(ColumnRole::Force), "force_n");
    EXPECT_EQ(m.detectedColumn(ColumnRole::Test), "test");
    ASSERT_EQ(m.data()->loops.size(), 6u);
    // detected from the signal: the tests are at 0.2 / 0.5 / 1 mm and 0.03 / 15 Hz
    std::vector<double> amplitudes;
    for (const core::MeasuredLoop& l : m.data()->loops) {
        amplitudes.push_back(l.amplitudeMm);
        EXPECT_TRUE(std::abs(l.frequencyHz - 0.03) < 0.002 || std::abs(l.frequencyHz - 15.0) < 0.2)
            << l.frequencyHz;
    }
    EXPECT_NEAR(*std::min_element(amplitudes.begin(), amplitudes.end()), 0.2, 0.01);
    EXPECT_NEAR(*std::max_element(amplitudes.begin(), amplitudes.end()), 1.0, 0.02);
    EXPECT_TRUE(m.detectionText().contains(QStringLiteral("run-in skipped")));

    // time mapped to the force column (unit N): the importer says why, with file, line
    // and column of the header cell
    m.setColumn(ColumnRole::Time, "force_n");
    EXPECT_FALSE(m.ok());
    EXPECT_TRUE(m.error().contains(QStringLiteral("synthetic_loops.csv:2:4")))
        << m.error().toStdString();
    m.setColumn(ColumnRole::Time, "");
    EXPECT_TRUE(m.ok());
}

TEST(MeasuredImport, DialogShowsUnitsAndDisablesImportOnError) {
    MeasuredImportDialog d;
    ASSERT_TRUE(d.load(example("synthetic_static_triangle.csv")));
    ASSERT_TRUE(d.model().ok()) << d.model().error().toStdString();
    EXPECT_TRUE(d.model().detectedUnit(ColumnRole::Force).contains(QStringLiteral("kN")));
    EXPECT_TRUE(d.model().detectedUnit(ColumnRole::Force).contains(QStringLiteral("1000")));
    EXPECT_EQ(d.model().data()->loops.at(0).shape, core::LoopShape::Triangle);
    auto* ok = d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    EXPECT_TRUE(ok->isEnabled());
    QComboBox* time = d.roleCombo(ColumnRole::Time);
    time->setCurrentIndex(time->findText(QStringLiteral("force [kN]")));
    EXPECT_FALSE(d.model().ok());
    EXPECT_FALSE(ok->isEnabled());
    time->setCurrentIndex(0);
    EXPECT_TRUE(d.model().ok());
    EXPECT_TRUE(ok->isEnabled());
    d.show();
    waitUntil([] { return false; }, 60);
    QDir().mkpath(QStringLiteral(BUSHING_UI_SHOT_DIR));
    EXPECT_TRUE(
        d.grab().toImage().save(QDir(QStringLiteral(BUSHING_UI_SHOT_DIR))
                                    .filePath(QStringLiteral("measured_import_dialog.png"))));
}

// A unit override scales the column: force read as kN gives 1000x the stiffness.
TEST(MeasuredImport, UnitOverrideScalesTheColumn) {
    MeasuredImportDialog d;
    ASSERT_TRUE(d.load(example("synthetic_loops.csv")));
    ASSERT_TRUE(d.model().ok());
    const double kN = d.model().data()->loops.at(0).harmonic.kDynNPerMm;
    QComboBox* force = d.unitCombo(ColumnRole::Force);
    force->setCurrentIndex(force->findText(QStringLiteral("kN")));
    ASSERT_TRUE(d.model().ok()) << d.model().error().toStdString();
    EXPECT_EQ(d.model().units().force, "kN");
    EXPECT_NEAR(d.model().data()->loops.at(0).harmonic.kDynNPerMm, 1000.0 * kN, 1e-6 * kN);
    EXPECT_TRUE(d.model().detectedUnit(ColumnRole::Force).contains(QStringLiteral("1000")));
    force->setCurrentIndex(0);
    EXPECT_NEAR(d.model().data()->loops.at(0).harmonic.kDynNPerMm, kN, 1e-9 * kN);
}

TEST(MeasuredImport, UnreadableFileGivesTheMessage) {
    MeasuredImportModel m;
    EXPECT_FALSE(m.load(QStringLiteral("/nonexistent/rig.csv")));
    EXPECT_TRUE(m.error().contains(QStringLiteral("rig.csv")));
}

TEST(MeasuredOverlay, VisibleFileIsOnEveryPlotAndHiddenFileOnNone) {
    Window s;
    s.measured()->addFile(example("synthetic_loops.csv"), {});
    s.measured()->addFile(example("synthetic_stiffness_table.csv"), {});
    s.settle();
    ASSERT_EQ(s.measured()->files().size(), 2u);
    ASSERT_TRUE(s.measured()->files()[0].ok());
    const QString loops = QStringLiteral("measured: synthetic_loops");
    const QString table = QStringLiteral("measured: synthetic_stiffness_table");

    // loop plot: the measured points first (beneath), then the model
    const PlotContent& c = s.plot("plot:loops")->content();
    const auto points = seriesNamed(s.plot("plot:loops"), loops);
    ASSERT_EQ(points.size(), 6u);  // one point cloud per test
    EXPECT_TRUE(points[0]->markers);
    EXPECT_EQ(points[0]->line, LineStyle::None);
    EXPECT_EQ(&c.series.front(), points[0]);
    const auto model =
        seriesNamed(s.plot("plot:loops"), QStringLiteral("model at the measured tests"));
    ASSERT_EQ(model.size(), 6u);
    // each model loop is the model at the test's own amplitude: its peak displacement and
    // force match the measured loop's within the noise
    for (std::size_t i = 0; i < 6; ++i) {
        const auto [xmin, xmax] = std::minmax_element(model[i]->x.begin(), model[i]->x.end());
        const auto [pxmin, pxmax] = std::minmax_element(points[i]->x.begin(), points[i]->x.end());
        EXPECT_NEAR(*xmax - *xmin, *pxmax - *pxmin, 0.06 * (*pxmax - *pxmin));
        const auto fmax = std::max_element(model[i]->y.begin(), model[i]->y.end());
        const auto pfmax = std::max_element(points[i]->y.begin(), points[i]->y.end());
        EXPECT_NEAR(*fmax, *pfmax, 0.08 * std::abs(*pfmax));
    }
    EXPECT_LT(s.w.plotPanel()->measuredComputeMs(), 33.0);
    std::printf("model loops at 6 measured tests: %.2f ms\n", s.w.plotPanel()->measuredComputeMs());
    // frequency plots: 6 loop tests + 65 table points; the amplitude plot shows those near
    // f_qs and f_cal only
    EXPECT_EQ(pointCount(seriesNamed(s.plot("plot:stiffness"), loops)), 6u);
    EXPECT_EQ(pointCount(seriesNamed(s.plot("plot:stiffness"), table)), 65u);
    EXPECT_EQ(pointCount(seriesNamed(s.plot("plot:loss_angle"), table)), 65u);
    EXPECT_GT(pointCount(seriesNamed(s.plot("plot:amplitude"), loops)), 0u);
    EXPECT_EQ(pointCount(seriesNamed(s.plot("plot:amplitude"), table)),
              0u);  // 10, 17.8 Hz: not f_cal
    // one legend entry per file and plot
    int legend = 0;
    for (const Series& x : s.plot("plot:stiffness")->content().series)
        legend += x.inLegend && x.name == table;
    EXPECT_EQ(legend, 1);

    // hidden: gone from every plot (one undo step), back on undo
    const int steps = s.w.presenter()->undoStack()->count();
    s.measured()->setVisible(0, false);
    s.settle();
    EXPECT_EQ(s.w.presenter()->undoStack()->count(), steps + 1);
    for (const char* p : {"plot:loops", "plot:stiffness", "plot:loss_angle", "plot:amplitude"})
        EXPECT_TRUE(seriesNamed(s.plot(p), loops).empty()) << p;
    EXPECT_FALSE(seriesNamed(s.plot("plot:stiffness"), table).empty());
    s.w.presenter()->undoStack()->undo();
    s.settle();
    EXPECT_EQ(seriesNamed(s.plot("plot:loops"), loops).size(), 6u);

    // the list's check box is the same switch
    QTreeWidget* tree = s.w.measuredPanel()->tree();
    tree->topLevelItem(0)->setCheckState(0, Qt::Unchecked);
    s.settle();
    EXPECT_FALSE(s.measured()->files()[0].reference.visible);
    EXPECT_FALSE(s.w.presenter()->design().measured[0].visible);
    EXPECT_TRUE(seriesNamed(s.plot("plot:loops"), loops).empty());
    s.w.presenter()->undoStack()->undo();
    s.settle();
    EXPECT_EQ(tree->topLevelItem(0)->checkState(0), Qt::Checked);

    // removed: off the list and the plots; undo brings it back
    tree->setCurrentItem(tree->topLevelItem(0));
    EXPECT_EQ(s.w.measuredPanel()->selectedFile(), 0);
    s.measured()->removeFile(0);
    s.settle();
    ASSERT_EQ(s.measured()->files().size(), 1u);
    EXPECT_EQ(s.measured()->files()[0].fileName(), QStringLiteral("synthetic_stiffness_table.csv"));
    EXPECT_TRUE(seriesNamed(s.plot("plot:loops"), loops).empty());
    EXPECT_EQ(s.w.measuredPanel()->tree()->topLevelItemCount(), 1);
    s.w.presenter()->undoStack()->undo();
    s.settle();
    EXPECT_EQ(s.measured()->files().size(), 2u);
    EXPECT_EQ(s.w.measuredPanel()->tree()->topLevelItemCount(), 2);
}

// Without a valid model the measured points stay (they are data) and the model's loops
// at the tests are the last valid model's, grey like the other model curves.
TEST(MeasuredOverlay, InvalidDesignGreysTheModelLoopsNotTheData) {
    Window s;
    s.measured()->addFile(example("synthetic_loops.csv"), {});
    s.settle();
    s.w.presenter()->setValue("calibration.phase_dyn_deg", 3.0);  // below phi_qs: error
    s.settle();
    ASSERT_FALSE(s.w.presenter()->latest()->ok());
    const auto points =
        seriesNamed(s.plot("plot:loops"), QStringLiteral("measured: synthetic_loops"));
    const auto model =
        seriesNamed(s.plot("plot:loops"), QStringLiteral("model at the measured tests"));
    ASSERT_EQ(points.size(), 6u);
    ASSERT_EQ(model.size(), 6u);
    for (const Series* p : points) EXPECT_FALSE(p->stale);
    for (const Series* m : model) EXPECT_TRUE(m->stale);
}

TEST(MeasuredOverlay, OnlyTheEditedDirectionsDataIsShown) {
    Window s;
    core::Design d = s.w.presenter()->design();
    core::Design::MeasuredReference ref;
    ref.path = example("synthetic_loops.csv").toStdString();
    ref.direction = "y";
    d.measured.push_back(ref);
    s.w.presenter()->setDesign(d, QStringLiteral("add"));
    s.settle();
    ASSERT_EQ(s.measured()->files().size(), 1u);
    EXPECT_TRUE(s.measured()->files()[0].ok());
    EXPECT_TRUE(s.measured()->activeFiles().empty());
    EXPECT_TRUE(seriesNamed(s.plot("plot:loops"), QStringLiteral("measured:")).empty());
}

TEST(MeasuredPersistence, SavedByRelativePathAndReReadOnOpen) {
    QTemporaryDir dir;
    ASSERT_TRUE(QDir(dir.path()).mkpath(QStringLiteral("data")));
    const QString csv = dir.filePath(QStringLiteral("data/rig.csv"));
    ASSERT_TRUE(QFile::copy(example("synthetic_loops.csv"), csv));
    const QString design = dir.filePath(QStringLiteral("bushing.json"));
    {
        Window s;
        QString error;
        ASSERT_TRUE(s.w.presenter()->saveFile(design, &error)) << error.toStdString();
        core::ColumnUnits units;
        units.force = "N";  // as the header says: the same data, remembered with the file
        s.measured()->addFile(csv, {}, units);
        s.settle();
        ASSERT_TRUE(s.w.presenter()->saveFile(design, &error)) << error.toStdString();
    }
    QFile f(design);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray json = f.readAll();
    EXPECT_TRUE(json.contains("\"path\": \"data/rig.csv\"")) << json.toStdString();
    Window s;
    ASSERT_TRUE(s.w.openFile(design));
    s.settle();
    ASSERT_EQ(s.measured()->files().size(), 1u);
    ASSERT_TRUE(s.measured()->files()[0].ok()) << s.measured()->files()[0].error.toStdString();
    EXPECT_EQ(s.measured()->files()[0].data->loops.size(), 6u);
    EXPECT_EQ(s.measured()->files()[0].reference.units.force, "N");
    EXPECT_EQ(seriesNamed(s.plot("plot:loops"), QStringLiteral("measured: rig")).size(), 6u);
}

// Save As into another folder: the reference is rewritten relative to the new folder (or
// absolute), the data is still found on reopening, and undo across the save keeps it.
TEST(MeasuredPersistence, SaveAsIntoAnotherFolderKeepsTheFilesFound) {
    QTemporaryDir dir;
    ASSERT_TRUE(QDir(dir.path()).mkpath(QStringLiteral("a/data")));
    ASSERT_TRUE(QDir(dir.path()).mkpath(QStringLiteral("b/deep")));
    const QString csv = dir.filePath(QStringLiteral("a/data/rig.csv"));
    ASSERT_TRUE(QFile::copy(example("synthetic_loops.csv"), csv));
    const QString first = dir.filePath(QStringLiteral("a/bushing.json"));
    const QString second = dir.filePath(QStringLiteral("b/deep/copy.json"));
    {
        Window s;
        QString error;
        ASSERT_TRUE(s.w.presenter()->saveFile(first, &error)) << error.toStdString();
        s.measured()->addFile(csv, {}, {});
        s.settle();
        ASSERT_TRUE(s.w.presenter()->saveFile(first, &error)) << error.toStdString();
        ASSERT_TRUE(s.w.presenter()->saveFile(second, &error)) << error.toStdString();
        s.settle();
        ASSERT_EQ(s.measured()->files().size(), 1u);
        EXPECT_TRUE(s.measured()->files()[0].ok()) << s.measured()->files()[0].error.toStdString();
        s.w.presenter()->undoStack()->undo();  // the add, made before the Save As
        s.w.presenter()->undoStack()->redo();
        s.settle();
        ASSERT_EQ(s.measured()->files().size(), 1u);
        EXPECT_TRUE(s.measured()->files()[0].ok()) << s.measured()->files()[0].error.toStdString();
    }
    for (const auto& [design, expected] :
         {std::pair{first, QByteArray("\"path\": \"data/rig.csv\"")},
          std::pair{second, QByteArray("\"path\": \"../../a/data/rig.csv\"")}}) {
        QFile f(design);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        const QByteArray json = f.readAll();
        EXPECT_TRUE(json.contains(expected)) << design.toStdString() << "\n" << json.toStdString();
        Window s;
        ASSERT_TRUE(s.w.openFile(design));
        s.settle();
        ASSERT_EQ(s.measured()->files().size(), 1u);
        EXPECT_TRUE(s.measured()->files()[0].ok())
            << design.toStdString() << ": " << s.measured()->files()[0].error.toStdString();
    }
}

// A measured file changed on disk while the designer shows it is re-read: broken, then
// deleted, then restored (each noticed without a click, never fatal).
TEST(MeasuredPersistence, AFileChangedOnDiskIsReRead) {
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("rig.csv"));
    ASSERT_TRUE(QFile::copy(example("synthetic_loops.csv"), csv));
    QFile::setPermissions(csv, QFile::ReadOwner | QFile::WriteOwner);
    QFile original(csv);
    ASSERT_TRUE(original.open(QIODevice::ReadOnly));
    const QByteArray good = original.readAll();
    original.close();
    Window s;
    s.measured()->addFile(csv, {}, {});
    s.settle();
    ASSERT_EQ(s.measured()->files().size(), 1u);
    ASSERT_TRUE(s.measured()->files()[0].ok());
    const auto write = [&](const QByteArray& bytes) {
        QFile f(csv);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(bytes);
    };
    write("time,displacement,force\n0,0,0\n0.1,abc,1\n");
    EXPECT_TRUE(waitUntil([&] { return !s.measured()->files()[0].ok(); }, 5000))
        << "a broken file not noticed";
    EXPECT_TRUE(s.measured()->files()[0].error.contains(QStringLiteral("rig.csv:3:2")))
        << s.measured()->files()[0].error.toStdString();
    write(good);
    EXPECT_TRUE(waitUntil([&] { return s.measured()->files()[0].ok(); }, 5000))
        << "the fixed file not re-read";
    ASSERT_TRUE(QFile::remove(csv));
    EXPECT_TRUE(waitUntil([&] { return !s.measured()->files()[0].ok(); }, 5000))
        << "a deleted file not noticed";
    EXPECT_EQ(s.measured()->files().size(), 1u);  // still listed, with the reason
}

TEST(MeasuredPersistence, MissingOrMalformedFileIsListedNotFatal) {
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.csv"));
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("time,displacement,force\n0,0,0\n0.1,abc,1\n");
    }
    core::Design d = core::defaultDesign();
    for (const char* name : {"missing.csv", "bad.csv"}) {
        core::Design::MeasuredReference ref;
        ref.path = name;
        d.measured.push_back(ref);
    }
    const QString design = dir.filePath(QStringLiteral("bushing.json"));
    {
        QFile f(design);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray::fromStdString(core::designToJson(d)));
    }
    Window s;
    ASSERT_TRUE(s.w.openFile(design));
    s.settle();
    ASSERT_EQ(s.measured()->files().size(), 2u);
    EXPECT_FALSE(s.measured()->files()[0].ok());
    EXPECT_TRUE(s.measured()->files()[0].error.contains(QStringLiteral("missing.csv")));
    EXPECT_FALSE(s.measured()->files()[1].ok());
    EXPECT_TRUE(s.measured()->files()[1].error.contains(QStringLiteral("bad.csv:3:2")))
        << s.measured()->files()[1].error.toStdString();
    // listed in red with the message; the model is still evaluated and plotted
    QTreeWidget* tree = s.w.measuredPanel()->tree();
    ASSERT_EQ(tree->topLevelItemCount(), 2);
    EXPECT_TRUE(tree->topLevelItem(1)->text(1).contains(QStringLiteral("abc")));
    EXPECT_EQ(tree->topLevelItem(1)->foreground(1).color(), QColor(176, 0, 32));
    ASSERT_TRUE(s.w.presenter()->latest());
    EXPECT_TRUE(s.w.presenter()->latest()->ok());
    EXPECT_GT(s.plot("plot:loops")->drawnCurveCount(), 0);
}

TEST(DeviationTable, NumbersAreTheCoresAndFollowTheDesign) {
    Window s;
    s.measured()->addFile(example("synthetic_loops.csv"), {});
    s.measured()->addFile(example("synthetic_stiffness_table.csv"), {});
    s.settle();
    DeviationTableWindow* w = s.w.deviationTableWindow();
    w->show();
    QElapsedTimer timer;
    timer.start();
    w->refresh();
    const double refreshMs = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    std::printf("deviation table refresh (6 loops, 65 points): %.1f ms\n", refreshMs);
    EXPECT_LT(refreshMs, 100.0);  // recomputed on every evaluation while the window is open
    const core::DeviationTable expected =
        core::compareWithMeasured(s.w.presenter()->rubber(), s.measured()->activeData());
    const core::DeviationTable& shown = w->view()->table();
    ASSERT_EQ(shown.rows.size(), expected.rows.size());
    ASSERT_EQ(shown.rows.size(), 6u + 65u);
    for (std::size_t i = 0; i < shown.rows.size(); ++i) {
        EXPECT_DOUBLE_EQ(shown.rows[i].kDynDeviationPct, expected.rows[i].kDynDeviationPct);
        EXPECT_DOUBLE_EQ(shown.rows[i].lossDifferenceDeg, expected.rows[i].lossDifferenceDeg);
        EXPECT_DOUBLE_EQ(shown.rows[i].rmsForceErrorPct, expected.rows[i].rmsForceErrorPct);
    }
    ASSERT_EQ(shown.byAmplitude.size(), expected.byAmplitude.size());
    QTableWidget* rows = w->view()->rowsTable();
    EXPECT_EQ(rows->rowCount(), 71);
    EXPECT_EQ(rows->item(0, 6)->text().toDouble(),
              std::round(expected.rows[0].kDynDeviationPct * 100.0) / 100.0);
    EXPECT_EQ(w->view()->averagesTable()->rowCount(),
              static_cast<int>(expected.byAmplitude.size()));

    // copy: all (both tables, tab-separated) and a selection
    QPushButton* copyAll = w->findChild<QPushButton*>(QStringLiteral("copyAll"));
    ASSERT_TRUE(copyAll);
    copyAll->click();
    const QStringList lines =
        QGuiApplication::clipboard()->text().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    EXPECT_EQ(lines.size(), 1 + 71 + 1 + static_cast<int>(expected.byAmplitude.size()));
    EXPECT_EQ(lines[1].count(QLatin1Char('\t')), 11);
    rows->setRangeSelected(QTableWidgetSelectionRange(2, 4, 3, 6), true);
    const QStringList sel = w->view()->selectionText().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(sel.size(), 3);  // header + 2 rows
    EXPECT_EQ(sel[1].split(QLatin1Char('\t')).size(), 3);
    EXPECT_EQ(sel[1].split(QLatin1Char('\t'))[2], rows->item(2, 6)->text());
    // Ctrl+C in the table copies the selection, not just the current cell
    QGuiApplication::clipboard()->clear();
    w->activateWindow();
    rows->setFocus();
    QTest::keyClick(rows, Qt::Key_C, Qt::ControlModifier);
    EXPECT_EQ(QGuiApplication::clipboard()->text(), w->view()->selectionText());

    // a 10 % stiffer design: every K_dyn deviation grows (measured unchanged)
    const double before = shown.rows[3].kDynDeviationPct;
    s.w.presenter()->setValue("calibration.k_dyn",
                              s.w.presenter()->rubber().calibration.kDynNPerMm * 1.1);
    s.settle();
    EXPECT_GT(w->view()->table().rows[3].kDynDeviationPct, before + 3.0);
    w->resize(1000, 560);
    waitUntil([] { return false; }, 60);
    QDir().mkpath(QStringLiteral(BUSHING_UI_SHOT_DIR));
    EXPECT_TRUE(w->grab().toImage().save(
        QDir(QStringLiteral(BUSHING_UI_SHOT_DIR)).filePath(QStringLiteral("deviation_table.png"))));
    w->close();
}

// The main window with the example loops and stiffness table overlaid, for looking at.
TEST(MeasuredOverlay, ScreenshotAt1400x900) {
    Window s;
    s.measured()->addFile(example("synthetic_loops.csv"), {});
    s.measured()->addFile(example("synthetic_stiffness_table.csv"), {});
    s.settle();
    waitUntil([] { return false; }, 150);
    const QImage shot = s.w.grab().toImage();
    EXPECT_EQ(shot.size(), QSize(1400, 900));
    QDir().mkpath(QStringLiteral(BUSHING_UI_SHOT_DIR));
    EXPECT_TRUE(shot.save(QDir(QStringLiteral(BUSHING_UI_SHOT_DIR))
                              .filePath(QStringLiteral("designer_measured.png"))));
}

}  // namespace
}  // namespace bushing::ui
