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
#include <QFile>
#include <QImage>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>
#include <algorithm>
#include <complex>
#include <string>
#include <utility>

#include "bushing/core/fit/fit.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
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

using test::darkPixels;
using test::distinctColours;
using test::example;
using test::rectInImage;
using test::savedAndReadBack;
using test::ShownWindow;
using test::showsItsTables;
using test::showsThePlots;
using test::waitForEvaluation;
using test::waitUntil;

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

// A torsion test written to `dir`: 3 cycles of a 1 Hz, 1.5 deg sine, torque `kNmmPerDeg`
// times the angle, under `header` (angle then torque, in the units the header gives:
// `torqueFactor` per N*mm).
QString writeTorsionFile(const QTemporaryDir& dir, const std::string& header, double torqueFactor) {
    const QString path = dir.filePath(QStringLiteral("torsion.csv"));
    std::string csv = header + "\n";
    for (int k = 0; k <= 600; ++k) {
        const double t = k / 200.0, a = 1.5 * std::sin(2 * 3.141592653589793 * t);
        csv += std::to_string(t) + "," + std::to_string(a) + "," +
               std::to_string(2000.0 * a * torqueFactor) + "\n";
    }
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write(csv.data(), static_cast<qint64>(csv.size()));
    return path;
}

// A torsion rig's file: the detection reads its amplitudes in deg whatever the direction,
// and says it is not compared with a translational one.
TEST(MeasuredImport, DetectionOfATorsionTestReadsDegreesAndNamesTheDirectionsItFits) {
    QTemporaryDir tmp;
    const QString path = writeTorsionFile(tmp, "time [s],angle [deg],torque [N*m]", 1e-3);
    ASSERT_FALSE(path.isEmpty());
    MeasuredImportModel m;
    ASSERT_TRUE(m.load(path));
    ASSERT_TRUE(m.ok()) << m.error().toStdString();
    // the dialog: its torque read into N*mm; Import only for a rotational direction
    for (core::Direction d : {core::Direction::X, core::Direction::Rx}) {
        MeasuredImportDialog dialog(nullptr, d);
        ASSERT_TRUE(dialog.load(path));
        EXPECT_EQ(dialog.model().detectedUnit(ColumnRole::Force, d),
                  QStringLiteral("N*m \u2192 \u00d71000 N\u00b7mm"));
        EXPECT_EQ(dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled(),
                  core::isRotational(d));
    }
    for (core::Direction d : {core::Direction::X, core::Direction::Rx}) {
        const QString text = m.detectionText(d);
        EXPECT_TRUE(text.contains(QStringLiteral("\u03b8\u2080 = 1.5 deg"))) << text.toStdString();
        EXPECT_TRUE(text.contains(QStringLiteral("Rotational test"))) << text.toStdString();
        EXPECT_EQ(text.contains(QStringLiteral("Not compared with direction x")),
                  d == core::Direction::X)
            << text.toStdString();
    }
}

// File > Import through its modal dialog, answered by a timer as a user would: the import
// dialog's Import button clicked when it is enabled (else Cancel, counted), a message box
// recorded and closed.
struct ModalAnswers {
    QStringList messageBoxes;
    int importDialogs = 0;
    int importRefused = 0;  // import dialogs whose Import button was disabled
    QTimer timer;
    ModalAnswers() {
        timer.setInterval(20);
        QObject::connect(&timer, &QTimer::timeout, [this] {
            QWidget* w = QApplication::activeModalWidget();
            if (auto* box = qobject_cast<QMessageBox*>(w)) {
                messageBoxes << box->text();
                box->done(QMessageBox::Ok);
            } else if (auto* dialog = qobject_cast<MeasuredImportDialog*>(w)) {
                ++importDialogs;
                QPushButton* ok =
                    dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
                if (ok->isEnabled()) {
                    ok->click();
                } else {
                    ++importRefused;
                    dialog->reject();
                }
            }
        });
        timer.start();
    }
};

TEST(MeasuredImport, ATorsionFileIsRefusedForXAndTurnsANewDesignToRx) {
    QTemporaryDir tmp;
    const QString path = writeTorsionFile(tmp, "time_s,angle_deg,torque_nmm", 1.0);
    ASSERT_FALSE(path.isEmpty());
    {
        // into a shown x: Import is not offered (the detection says why); nothing imported
        ShownWindow s;
        ModalAnswers answers;
        s.w.importMeasuredDialog(path);
        EXPECT_EQ(answers.importDialogs, 1);
        EXPECT_EQ(answers.importRefused, 1);
        EXPECT_TRUE(answers.messageBoxes.isEmpty());
        EXPECT_TRUE(s.w.presenter()->design().measured.empty());
    }
    {
        // the first file of a new design from measured data: the design is made in rx
        ShownWindow s;
        ModalAnswers answers;
        s.w.importMeasuredDialog(path, true);
        EXPECT_EQ(answers.importDialogs, 1);
        EXPECT_EQ(answers.importRefused, 0);
        EXPECT_TRUE(answers.messageBoxes.isEmpty()) << answers.messageBoxes.join(' ').toStdString();
        EXPECT_EQ(s.w.presenter()->direction(), core::Direction::Rx);
        // (the built-in rx is linear: the fit that follows makes it a rubber direction)
        ASSERT_EQ(s.w.measuredController()->activeData().size(), 1u);
        EXPECT_EQ(core::measuredMotionMismatch(s.w.measuredController()->activeData()[0],
                                               s.w.presenter()->direction()),
                  "");
    }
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
    // the image shows the preview rows and the detection text, at the dialog's size
    const QImage png =
        savedAndReadBack(d.grab().toImage(), QStringLiteral("measured_import_dialog.png"));
    ASSERT_EQ(png.size(), d.size());
    EXPECT_TRUE(showsItsTables(png, d));
    auto* detection = d.findChild<QPlainTextEdit*>();
    ASSERT_TRUE(detection);
    EXPECT_FALSE(detection->toPlainText().isEmpty());
    EXPECT_GT(
        darkPixels(png, rectInImage(detection->viewport(), detection->viewport()->rect(), &d, png)),
        30);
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
    ShownWindow s;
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
    // frequency plots: 6 loop tests + 65 table points; the amplitude plot shows those near
    // the frequencies of its sweeps only (f_qs, f_cal and the first tests' own, issue 25)
    EXPECT_EQ(pointCount(seriesNamed(s.plot("plot:stiffness"), loops)), 6u);
    EXPECT_EQ(pointCount(seriesNamed(s.plot("plot:stiffness"), table)), 65u);
    EXPECT_EQ(pointCount(seriesNamed(s.plot("plot:loss_angle"), table)), 65u);
    EXPECT_GT(pointCount(seriesNamed(s.plot("plot:amplitude"), loops)), 0u);
    // 10 Hz is a loop test's frequency, swept; 17.8 Hz is neither f_cal nor a test's
    const std::size_t atSweeps = pointCount(seriesNamed(s.plot("plot:amplitude"), table));
    EXPECT_GT(atSweeps, 0u);
    EXPECT_LT(atSweeps, 65u);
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
    ShownWindow s;
    s.measured()->addFile(example("synthetic_loops.csv"), {});
    s.settle();
    s.w.presenter()->setValue("calibration.phase_dyn_deg", 3.0);  // below phi_qs: error
    s.settle();
    ASSERT_FALSE(s.w.presenter()->latest()->ok());
    // one file: its loop points are "measured" (the frequency plots name the file)
    const auto points = seriesNamed(s.plot("plot:loops"), QStringLiteral("measured"));
    const auto model =
        seriesNamed(s.plot("plot:loops"), QStringLiteral("model at the measured tests"));
    ASSERT_EQ(points.size(), 6u);
    ASSERT_EQ(model.size(), 6u);
    for (const Series* p : points) EXPECT_FALSE(p->stale);
    for (const Series* m : model) EXPECT_TRUE(m->stale);
}

TEST(MeasuredOverlay, OnlyTheEditedDirectionsDataIsShown) {
    ShownWindow s;
    core::Design d = s.w.presenter()->design();
    core::Design::MeasuredReference ref;
    ref.path = example("synthetic_loops.csv").toStdString();
    ref.direction = core::Direction::Y;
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
        ShownWindow s;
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
    ShownWindow s;
    ASSERT_TRUE(s.w.openFile(design));
    s.settle();
    ASSERT_EQ(s.measured()->files().size(), 1u);
    ASSERT_TRUE(s.measured()->files()[0].ok()) << s.measured()->files()[0].error.toStdString();
    EXPECT_EQ(s.measured()->files()[0].data->loops.size(), 6u);
    EXPECT_EQ(s.measured()->files()[0].reference.units.force, "N");
    EXPECT_EQ(seriesNamed(s.plot("plot:loops"), QStringLiteral("measured")).size(), 6u);
    EXPECT_FALSE(seriesNamed(s.plot("plot:stiffness"), QStringLiteral("measured: rig")).empty());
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
        ShownWindow s;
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
        ShownWindow s;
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
    ShownWindow s;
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
    ShownWindow s;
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

// Independent numbers for the deviation table: the measured values straight from the
// example files (parsed here; the loops' first harmonic and energy by Fourier and
// trapezoidal sums over their last three periods), the model's from its steady loop at
// the test's amplitude and frequency (core::simulateSteadyLoop, analysed here), then the
// table's deviations as (model - measured) of those.
struct Reference {
    std::string test;  // loops: the test id; table points: empty
    double amplitudeMm = 0.0, frequencyHz = 0.0;
    double measuredKDynNPerMm = 0.0, measuredLossDeg = 0.0, measuredEnergyNmm = 0.0;
    double modelKDynNPerMm = 0.0, modelLossDeg = 0.0, modelEnergyNmm = 0.0;
};

std::vector<std::vector<std::string>> csvRows(const QString& path) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    std::vector<std::vector<std::string>> rows;
    bool header = true;
    for (const QByteArray& line : f.readAll().split('\n')) {
        if (line.trimmed().isEmpty() || line.startsWith('#')) continue;
        if (std::exchange(header, false)) continue;
        std::vector<std::string> cells;
        for (const QByteArray& c : line.trimmed().split(',')) cells.push_back(c.toStdString());
        rows.push_back(cells);
    }
    return rows;
}

// First harmonic F1/X1 of uniformly sampled whole periods (no repeated end sample), by
// direct Fourier sums; and the energy of the loop per period, closed integral of F dx.
struct Harmonic {
    std::complex<double> kStar;
    double energyPerCycleNmm = 0.0;
};
Harmonic harmonicOf(const std::vector<double>& x, const std::vector<double>& f, int periods) {
    const std::size_t n = x.size();
    std::complex<double> fx, xx;
    for (std::size_t k = 0; k < n; ++k) {
        const std::complex<double> e = std::polar(
            1.0, -2.0 * core::kPi * periods * static_cast<double>(k) / static_cast<double>(n));
        fx += f[k] * e;
        xx += x[k] * e;
    }
    double w = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t j = (k + 1) % n;
        w += 0.5 * (f[k] + f[j]) * (x[j] - x[k]);
    }
    return {fx / xx, w / periods};
}

double lossDeg(std::complex<double> k) {
    return core::radToDeg(std::arg(k));
}

void addModel(Reference& r, const core::Model& m) {
    const core::LoopResult l = core::simulateSteadyLoop(m, r.amplitudeMm, r.frequencyHz, 2048);
    const std::vector<double> x(l.displacementMm.begin(), l.displacementMm.end() - 1);
    const std::vector<double> f(l.forceN.begin(), l.forceN.end() - 1);
    const Harmonic h = harmonicOf(x, f, 1);
    r.modelKDynNPerMm = std::abs(h.kStar);
    r.modelLossDeg = lossDeg(h.kStar);
    r.modelEnergyNmm = h.energyPerCycleNmm;
}

// The example loops: each test is a run-in period and three steady ones, 256 samples per
// period; its nominal amplitude and frequency are in its id ("x0=0.5mm_f=15Hz").
std::vector<Reference> referenceLoops(const core::Model& m) {
    std::vector<Reference> out;
    std::vector<double> t, x, f;
    const auto flush = [&](const std::string& id) {
        if (id.empty()) return;
        EXPECT_EQ(t.size(), 4u * 256u + 1u) << id;
        const std::vector<double> xs(x.begin() + 256, x.begin() + 4 * 256);
        const std::vector<double> fs(f.begin() + 256, f.begin() + 4 * 256);
        const Harmonic h = harmonicOf(xs, fs, 3);
        Reference r;
        r.test = id;
        r.frequencyHz = 1.0 / (256.0 * (t[1] - t[0]));
        r.amplitudeMm = std::stod(id.substr(3, id.find("mm") - 3));
        r.measuredKDynNPerMm = std::abs(h.kStar);
        r.measuredLossDeg = lossDeg(h.kStar);
        r.measuredEnergyNmm = h.energyPerCycleNmm;
        addModel(r, m);
        out.push_back(r);
        t.clear();
        x.clear();
        f.clear();
    };
    std::string id;
    for (const auto& row : csvRows(example("synthetic_loops.csv"))) {
        if (row.at(0) != id) {
            flush(id);
            id = row.at(0);
        }
        t.push_back(std::stod(row.at(1)));
        x.push_back(std::stod(row.at(2)));
        f.push_back(std::stod(row.at(3)));
    }
    flush(id);
    return out;
}

// The example stiffness table: frequency, amplitude, |K*|, loss angle per line.
std::vector<Reference> referenceTable(const core::Model& m) {
    std::vector<Reference> out;
    for (const auto& row : csvRows(example("synthetic_stiffness_table.csv"))) {
        Reference r;
        r.frequencyHz = std::stod(row.at(0));
        r.amplitudeMm = std::stod(row.at(1));
        r.measuredKDynNPerMm = std::stod(row.at(2));
        r.measuredLossDeg = std::stod(row.at(3));
        addModel(r, m);
        out.push_back(r);
    }
    return out;
}

// The rows shown for the example files against the independent references.
void expectRowsMatch(const core::DeviationTable& shown, const core::DirectionDesign& design,
                     const char* when) {
    SCOPED_TRACE(when);
    const core::CalibrationResult c = core::calibrate(design);
    ASSERT_TRUE(c.ok());
    const core::Model m(c.parameters);
    const std::vector<Reference> loops = referenceLoops(m);
    const std::vector<Reference> table = referenceTable(m);
    ASSERT_EQ(loops.size(), 6u);
    ASSERT_EQ(table.size(), 65u);
    ASSERT_EQ(shown.rows.size(), loops.size() + table.size());
    for (std::size_t i = 0; i < shown.rows.size(); ++i) {
        const core::DeviationRow& row = shown.rows[i];
        const bool isLoop = i < loops.size();
        const Reference& r = isLoop ? loops[i] : table[i - loops.size()];
        SCOPED_TRACE(row.test);
        EXPECT_EQ(row.timeSeries, isLoop);
        if (isLoop) {
            EXPECT_NE(row.test.find(r.test), std::string::npos) << r.test;
            // the measured loop, analysed over its steady cycles (1 % noise)
            EXPECT_NEAR(row.amplitudeMm, r.amplitudeMm, 0.02 * r.amplitudeMm);
            EXPECT_NEAR(row.frequencyHz, r.frequencyHz, 1e-3 * r.frequencyHz);
            EXPECT_NEAR(row.measuredKDynNPerMm, r.measuredKDynNPerMm, 5e-3 * r.measuredKDynNPerMm);
            EXPECT_NEAR(row.measuredLossDeg, r.measuredLossDeg, 0.1);
            EXPECT_NEAR(row.measuredEnergyNmm, r.measuredEnergyNmm, 0.02 * r.measuredEnergyNmm);
            // the model at the test's (reconstructed, hence slightly different) excitation
            EXPECT_NEAR(row.modelKDynNPerMm, r.modelKDynNPerMm, 0.015 * r.modelKDynNPerMm);
            EXPECT_NEAR(row.modelLossDeg, r.modelLossDeg, 0.2);
            EXPECT_NEAR(row.modelEnergyNmm, r.modelEnergyNmm, 0.04 * r.modelEnergyNmm);
            EXPECT_NEAR(row.energyDeviationPct,
                        100.0 * (r.modelEnergyNmm - r.measuredEnergyNmm) / r.measuredEnergyNmm,
                        5.0);
        } else {
            // a table point is taken as written, the model at its frequency and amplitude
            EXPECT_EQ(row.frequencyHz, r.frequencyHz);
            EXPECT_EQ(row.amplitudeMm, r.amplitudeMm);
            EXPECT_EQ(row.measuredKDynNPerMm, r.measuredKDynNPerMm);
            EXPECT_EQ(row.measuredLossDeg, r.measuredLossDeg);
            EXPECT_NEAR(row.modelKDynNPerMm, r.modelKDynNPerMm, 2e-3 * r.modelKDynNPerMm);
            EXPECT_NEAR(row.modelLossDeg, r.modelLossDeg, 0.02);
        }
        const double tolPct = isLoop ? 2.0 : 0.25;
        EXPECT_NEAR(row.kDynDeviationPct,
                    100.0 * (r.modelKDynNPerMm - r.measuredKDynNPerMm) / r.measuredKDynNPerMm,
                    tolPct);
        EXPECT_NEAR(row.lossDifferenceDeg, r.modelLossDeg - r.measuredLossDeg, isLoop ? 0.3 : 0.03);
    }
}

TEST(DeviationTable, NumbersFollowTheMeasuredFilesAndTheModelsOwnLoops) {
    ShownWindow s;
    s.measured()->addFile(example("synthetic_loops.csv"), {});
    s.measured()->addFile(example("synthetic_stiffness_table.csv"), {});
    s.settle();
    DeviationTableWindow* w = s.w.deviationTableWindow();
    w->show();
    w->refresh();
    const core::DeviationTable& shown = w->view()->table();
    expectRowsMatch(shown, s.w.presenter()->rubber(), "default design");
    // The examples are the default design plus 1 % noise: its model deviates little.
    for (const core::DeviationRow& r : shown.rows) {
        EXPECT_LT(std::abs(r.kDynDeviationPct), 3.0) << r.test;
        EXPECT_LT(std::abs(r.lossDifferenceDeg), 1.0) << r.test;
        if (r.timeSeries) {
            EXPECT_LT(r.rmsForceErrorPct, 4.0) << r.test;
        }
    }
    // averages by amplitude (thesis Table 6.1): 0.2, 0.5, 1, 1.5, 2 mm
    ASSERT_EQ(shown.byAmplitude.size(), 5u);
    int counted = 0;
    for (const core::AmplitudeAverage& a : shown.byAmplitude) {
        double sum = 0.0;
        int n = 0;
        for (const core::DeviationRow& r : shown.rows)
            if (std::abs(r.amplitudeMm / a.amplitudeMm - 1.0) < 0.03) {
                sum += std::abs(r.kDynDeviationPct);
                ++n;
            }
        EXPECT_EQ(a.count, n) << a.amplitudeMm;
        EXPECT_NEAR(a.meanAbsKDynDeviationPct, sum / n, 1e-9) << a.amplitudeMm;
        counted += n;
    }
    EXPECT_EQ(counted, 71);
    QTableWidget* rows = w->view()->rowsTable();
    EXPECT_EQ(rows->rowCount(), 71);
    for (int i = 0; i < rows->rowCount(); ++i)
        EXPECT_NEAR(rows->item(i, 6)->text().toDouble(), shown.rows[i].kDynDeviationPct, 0.005)
            << i;
    EXPECT_EQ(w->view()->averagesTable()->rowCount(), static_cast<int>(shown.byAmplitude.size()));

    // copy: all (both tables, tab-separated) and a selection
    QPushButton* copyAll = w->findChild<QPushButton*>(QStringLiteral("copyAll"));
    ASSERT_TRUE(copyAll);
    copyAll->click();
    const QStringList lines =
        QGuiApplication::clipboard()->text().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    EXPECT_EQ(lines.size(), 1 + 71 + 1 + static_cast<int>(shown.byAmplitude.size()));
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

    // a 10 % stiffer design: the table follows it (measured unchanged), and the dynamic
    // tests' K_dyn deviation grows
    const double before = shown.rows[3].kDynDeviationPct;
    s.w.presenter()->setValue("calibration.k_dyn",
                              s.w.presenter()->rubber().calibration.kDynNPerMm * 1.1);
    s.settle();
    EXPECT_GT(w->view()->table().rows[3].kDynDeviationPct, before + 3.0);
    expectRowsMatch(w->view()->table(), s.w.presenter()->rubber(), "K_dyn + 10 %");
    w->resize(1000, 560);
    waitUntil([] { return false; }, 60);
    const QImage png = savedAndReadBack(w->grab().toImage(), QStringLiteral("deviation_table.png"));
    ASSERT_EQ(png.size(), QSize(1000, 560));
    EXPECT_TRUE(showsItsTables(png, *w));
    w->close();
}

// The main window with the example loops and stiffness table overlaid, for looking at.
TEST(MeasuredOverlay, ScreenshotAt1400x900) {
    ShownWindow s;
    s.measured()->addFile(example("synthetic_loops.csv"), {});
    s.measured()->addFile(example("synthetic_stiffness_table.csv"), {});
    s.settle();
    waitUntil([] { return false; }, 150);
    const QImage png =
        savedAndReadBack(s.w.grab().toImage(), QStringLiteral("designer_measured.png"));
    ASSERT_EQ(png.size(), QSize(1400, 900));
    EXPECT_GT(distinctColours(png), 50);
    // the measured points and the model's loops at the tests are drawn in their colours
    ASSERT_FALSE(seriesNamed(s.plot("plot:loops"), QStringLiteral("measured:")).empty());
    EXPECT_TRUE(showsThePlots(png, s.w));
}

}  // namespace
}  // namespace bushing::ui
