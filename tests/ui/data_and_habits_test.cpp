// Issue 25: plots that follow the measured tests (the shipped one-loop rig record), sliders
// a designer can steer, and the desktop's habits (redo keys, the Export menu, file names
// from the design, window sizes at 1280x720, the validity panel beside the dock, plurals,
// colour-blind-safe loops in the Fit dialog).
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMouseEvent>
#include <QScreen>
#include <QSlider>
#include <QStyle>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>
#include <cmath>
#include <memory>

#include "bushing/ui/adams_export_dialog.hpp"
#include "bushing/ui/desktop_habits.hpp"
#include "bushing/ui/deviation_table_window.hpp"
#include "bushing/ui/fit_dialog.hpp"
#include "bushing/ui/issue_list.hpp"
#include "bushing/ui/measured_import_dialog.hpp"
#include "bushing/ui/parameter_row.hpp"
#include "bushing/ui/plot_options_bar.hpp"
#include "bushing/ui/runin_window.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::example;
using test::savedAndReadBack;
using test::ShownWindow;
using test::waitForEvaluation;
using test::waitUntil;

const char* kRig = "rig/subframe_qs_single_loop.csv";
const std::string kKQs = "calibration.k_qs";

// The shipped rig record (one quasi-static loop, about +-3.475 mm at 0.012 Hz) loaded into
// the default design, as File > Import Measured Data does it.
const core::MeasuredLoop& loadRig(ShownWindow& s) {
    s.measured()->addFile(example(kRig), {});
    EXPECT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    const std::vector<core::MeasuredData> data = s.measured()->activeData();
    EXPECT_EQ(data.size(), 1u);
    static core::MeasuredLoop loop;
    loop = data.front().loops.front();
    return loop;
}

// Each marker of `view` lies inside its axes by at least half its size in pixels: none is
// cut by an edge.
::testing::AssertionResult noMarkerClipped(const PlotView& view) {
    const QSize px = view.axisRectSize();
    if (px.width() < 50 || px.height() < 50) return ::testing::AssertionFailure() << "not laid out";
    const auto [x0, x1] = view.xRange();
    const auto fraction = [&](double v, double lo, double hi, bool log) {
        return log ? std::log(v / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
    };
    int checked = 0;
    for (const Series& s : view.content().series) {
        if (!s.markers) continue;
        const double half = 0.5 * (s.markerSizePx > 0.0 ? s.markerSizePx : 7.0) + 0.5;
        const auto [y0, y1] = s.rightAxis ? view.y2Range() : view.yRange();
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            const double fx = fraction(s.x[i], x0, x1, view.axes().xLog);
            const double fy = fraction(s.y[i], y0, y1, false);
            const double mx = half / px.width(), my = half / px.height();
            if (fx < mx || fx > 1.0 - mx || fy < my || fy > 1.0 - my)
                return ::testing::AssertionFailure()
                       << view.objectName().toStdString() << ": " << s.name.toStdString()
                       << " marker at (" << s.x[i] << ", " << s.y[i] << ") is clipped";
            ++checked;
        }
    }
    return ::testing::AssertionSuccess() << checked << " markers";
}

bool hasMeasuredLegend(const PlotView& view) {
    for (const Series& s : view.content().series)
        if (s.markers && s.inLegend && s.name.startsWith(QStringLiteral("measured"))) return true;
    return false;
}

// ---- 1. plots that follow the data ----

TEST(PlotsFollowTheData, RigRecordSetsTheLoopsAndWidensTheAxes) {
    ShownWindow s;
    const core::MeasuredLoop& test = loadRig(s);
    EXPECT_NEAR(test.amplitudeMm, 3.475, 0.05);
    EXPECT_NEAR(test.frequencyHz, 0.012, 0.002);
    // the plot bar follows the test, without a change by hand
    const PlotOptions& o = s.w.presenter()->plotOptions();
    // the test's amplitude, and the design's x0 at which its calibration points are marked
    ASSERT_EQ(o.amplitudesMm.size(), 2u);
    EXPECT_EQ(o.amplitudesMm.front(), 0.5);
    EXPECT_NEAR(o.amplitudesMm.back(), test.amplitudeMm, 5e-4 * test.amplitudeMm);
    EXPECT_NEAR(o.loopFrequencyHz, test.frequencyHz, 5e-4 * test.frequencyHz);
    auto* bar = s.w.findChild<PlotOptionsBar*>();
    ASSERT_NE(bar, nullptr);
    EXPECT_EQ(parseAmplitudeList(bar->amplitudeEdit()->text()), o.amplitudesMm);
    EXPECT_EQ(bar->frequencySpin()->text(), QString::number(o.loopFrequencyHz, 'g', 4))
        << bar->frequencySpin()->text().toStdString();
    // the loop plot draws the model's loop at the test's amplitude beside its points
    const std::shared_ptr<const Evaluation> e = s.w.presenter()->latest();
    ASSERT_TRUE(e && e->ok());
    ASSERT_EQ(e->curves.loops.size(), 2u);
    EXPECT_DOUBLE_EQ(e->curves.loops.back().amplitudeMm, o.amplitudesMm.back());
    EXPECT_DOUBLE_EQ(e->curves.loops.back().frequencyHz, o.loopFrequencyHz);
    // the frequency and amplitude axes include the test
    for (const char* name : {"plot:stiffness", "plot:loss_angle"}) {
        const auto [lo, hi] = s.plot(name)->xRange();
        EXPECT_LT(lo, test.frequencyHz) << name;
        EXPECT_GT(hi, 15.0) << name;  // and still f_cal
    }
    EXPECT_GT(s.plot("plot:amplitude")->xRange().second, test.amplitudeMm);
    // a sweep at the test's own frequency in the amplitude plot, f_qs and f_cal the last two
    ASSERT_EQ(e->amplitudeSweeps.size(), 3u);
    EXPECT_NEAR(e->amplitudeSweeps.front().frequencyHz, test.frequencyHz, 1e-9);
    // markers: none clipped, each plot's in its legend
    for (const char* name : {"plot:loops", "plot:stiffness", "plot:loss_angle", "plot:amplitude"}) {
        EXPECT_TRUE(noMarkerClipped(*s.plot(name))) << name;
        EXPECT_TRUE(hasMeasuredLegend(*s.plot(name))) << name;
    }
    EXPECT_TRUE(noMarkerClipped(*s.plot("plot:static")));
    const QImage shot = savedAndReadBack(s.w.grab().toImage(), QStringLiteral("designer_rig.png"));
    EXPECT_FALSE(shot.isNull());
}

TEST(PlotsFollowTheData, TheUsersChoiceWins) {
    ShownWindow s;
    DesignPresenter* p = s.w.presenter();
    loadRig(s);
    PlotOptions o = p->plotOptions();
    o.amplitudesMm = {0.5, 1.0};
    p->setPlotOptions(o);
    EXPECT_TRUE(p->userChoseAmplitudes());
    EXPECT_FALSE(p->userChoseLoopFrequency());
    // the data shown again (a file hidden and shown): the user's amplitudes stay
    s.measured()->setVisible(0, false);
    s.settle();
    s.measured()->setVisible(0, true);
    s.settle();
    EXPECT_EQ(p->plotOptions().amplitudesMm, (std::vector<double>{0.5, 1.0}));
    EXPECT_NEAR(p->plotOptions().loopFrequencyHz, 0.012, 0.002);  // still the test's
    // without data the defaults come back for what the user did not choose
    s.measured()->setVisible(0, false);
    s.settle();
    EXPECT_EQ(p->plotOptions().loopFrequencyHz, 0.0);
    EXPECT_EQ(p->plotOptions().amplitudesMm, (std::vector<double>{0.5, 1.0}));
}

TEST(PlotsFollowTheData, RunInTakesAnyAmplitudeAndFrequencyAndStartsAtTheTest) {
    ShownWindow s;
    const core::MeasuredLoop& test = loadRig(s);
    RunInWindow w(s.w.presenter(), &s.w);
    EXPECT_DOUBLE_EQ(w.request().amplitudeMm, test.amplitudeMm);
    EXPECT_DOUBLE_EQ(w.request().frequencyHz, test.frequencyHz);
    w.setAmplitude(2.2);
    w.setFrequency(7.0);
    EXPECT_DOUBLE_EQ(w.request().amplitudeMm, 2.2);
    EXPECT_DOUBLE_EQ(w.request().frequencyHz, 7.0);
}

// ---- 2. sliders ----

// Presses the slider's handle, moves the pointer `steps` times by `dx` pixels (Shift held
// when `fine`), and returns the largest relative change of the value in one step.
struct Drag {
    double maxStep = 0.0;
    double total = 0.0;  // relative change over the whole drag
};

QPoint handleCentre(const QSlider* slider) {
    const int len = slider->style()->pixelMetric(QStyle::PM_SliderLength, nullptr, slider);
    const int x = QStyle::sliderPositionFromValue(slider->minimum(), slider->maximum(),
                                                  slider->value(), slider->width() - len);
    return {x + len / 2, slider->height() / 2};
}

void sendMouse(QSlider* slider, QEvent::Type type, QPointF at, Qt::KeyboardModifiers mods) {
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    const Qt::MouseButtons buttons =
        type == QEvent::MouseButtonRelease ? Qt::MouseButtons() : Qt::MouseButtons(Qt::LeftButton);
    QMouseEvent event(type, at, slider->mapToGlobal(at), button, buttons, mods);
    QCoreApplication::sendEvent(slider, &event);
}

Drag drag(ShownWindow& s, QSlider* slider, int steps, int dx, bool fine) {
    DesignPresenter* p = s.w.presenter();
    const Qt::KeyboardModifiers mods = fine ? Qt::ShiftModifier : Qt::NoModifier;
    QPointF at = handleCentre(slider);
    sendMouse(slider, QEvent::MouseButtonPress, at, mods);
    EXPECT_TRUE(slider->isSliderDown());
    const double start = p->value(kKQs);
    double before = start;
    Drag d;
    for (int i = 0; i < steps; ++i) {
        at += QPointF(dx, 0.0);
        sendMouse(slider, QEvent::MouseMove, at, mods);
        const double now = p->value(kKQs);
        d.maxStep = std::max(d.maxStep, std::abs(now / before - 1.0));
        before = now;
    }
    sendMouse(slider, QEvent::MouseButtonRelease, at, mods);
    d.total = before / start - 1.0;
    return d;
}

TEST(Sliders, OnePixelMovesTheValueByAtMostHalfAPercent) {
    ShownWindow s;
    ParameterRow* row = s.w.inputPanel()->row(kKQs);
    ASSERT_NE(row, nullptr);
    QSlider* slider = row->slider();
    const double start = s.w.presenter()->value(kKQs);
    const Drag coarse = drag(s, slider, 30, 1, false);
    EXPECT_LE(coarse.maxStep, 0.0051);
    EXPECT_GT(coarse.total, 0.05);  // it moves
    EXPECT_LE(coarse.total, 0.15);  // a 30-pixel drag: at most 15 %
    // re-centred when the drag ends: the handle in the middle of a span about the new value
    EXPECT_NEAR(slider->value(), slider->maximum() / 2, 1);
    EXPECT_NEAR(row->sliderScale().value(slider->value()), s.w.presenter()->value(kKQs),
                1e-3 * s.w.presenter()->value(kKQs));
    // Shift: finer
    const Drag fine = drag(s, slider, 30, 1, true);
    EXPECT_LT(std::abs(fine.total), 0.25 * coarse.total);
    EXPECT_GT(std::abs(fine.total), 0.0);
    // back by hand, then the keys: arrows 0.5 %, PgUp/PgDn 5 %
    s.w.presenter()->setValue(kKQs, start);
    s.w.presenter()->finishEdit();
    slider->setFocus();
    const auto keyStep = [&](Qt::Key key) {
        const double before = s.w.presenter()->value(kKQs);
        QTest::keyClick(slider, key);
        return s.w.presenter()->value(kKQs) / before - 1.0;
    };
    EXPECT_NEAR(keyStep(Qt::Key_Right), 0.005, 0.0012);
    EXPECT_NEAR(keyStep(Qt::Key_Left), -0.005, 0.0012);
    EXPECT_NEAR(keyStep(Qt::Key_PageUp), 0.05, 0.004);
    EXPECT_NEAR(keyStep(Qt::Key_PageDown), -0.05, 0.004);
    // typed values are not held by the slider's span
    row->spinBox()->setValue(20000.0);
    EXPECT_EQ(s.w.presenter()->value(kKQs), 20000.0);
}

// ---- 4. desktop habits ----

TEST(DesktopHabits25, CtrlYAndCtrlShiftZRedo) {
    ShownWindow s;
    const QList<QKeySequence> keys = s.w.redoAction()->shortcuts();
    EXPECT_TRUE(keys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
    EXPECT_TRUE(keys.contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
    DesignPresenter* p = s.w.presenter();
    QDoubleSpinBox* spin = s.w.inputPanel()->row(kKQs)->spinBox();
    s.w.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&s.w));
    const double before = p->value(kKQs);
    for (const QKeyCombination redo :
         {QKeyCombination(Qt::ControlModifier, Qt::Key_Y),
          QKeyCombination(Qt::ControlModifier | Qt::ShiftModifier, Qt::Key_Z)}) {
        spin->setFocus();
        ASSERT_TRUE(waitUntil([&] { return spin->hasFocus(); }, 1000));
        spin->setValue(before + 25.0);
        p->finishEdit();
        QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier);
        EXPECT_EQ(p->value(kKQs), before);
        QTest::keyClick(spin, redo.key(), redo.keyboardModifiers());
        EXPECT_EQ(p->value(kKQs), before + 25.0) << redo.toCombined();
        p->undoStack()->undo();
    }
}

TEST(DesktopHabits25, EveryExportIsUnderExport) {
    ShownWindow s;
    QMenu* file = s.w.menuBar()->actions().front()->menu();
    QMenu* exportMenu = nullptr;
    for (QAction* m : s.w.menuBar()->actions())
        if (m->text() == QStringLiteral("E&xport")) exportMenu = m->menu();
    ASSERT_TRUE(file && exportMenu);
    auto* datasheet = s.w.findChild<QAction*>(QStringLiteral("action:exportDatasheet"));
    for (QAction* a : {s.w.fieldExportAction(), s.w.busExportAction(), s.w.rigExportAction(),
                       datasheet, s.w.exportAllAction()}) {
        ASSERT_NE(a, nullptr);
        EXPECT_TRUE(exportMenu->actions().contains(a)) << a->text().toStdString();
        EXPECT_FALSE(file->actions().contains(a)) << a->text().toStdString();
    }
}

// Export > Adams test rig: the save dialog proposes <design>_rig.adm; BASE.adm and BASE.acf are
// written off the GUI thread for the shown direction at the plotted amplitude.
TEST(DesktopHabits25, RigExportWritesTheDatasetAndCommandFile) {
    ShownWindow s;
    s.w.presenter()->setName(QStringLiteral("Front lower control arm"));
    QTemporaryDir dir;
    const QString base = dir.filePath(QStringLiteral("arm_rig"));
    QString proposed;
    QTimer answer;
    answer.setInterval(20);
    int tries = 0;
    QObject::connect(&answer, &QTimer::timeout, [&] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            auto* d = qobject_cast<QFileDialog*>(w);
            if (!d || !d->isVisible() ||
                d->windowTitle() != QStringLiteral("Export Adams test rig"))
                continue;
            auto* name = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            if (++tries > 200 || !name) {
                static_cast<QDialog*>(d)->reject();
                continue;
            }
            proposed = name->text();
            name->setText(base + QStringLiteral(".adm"));
            static_cast<QDialog*>(d)->accept();
        }
    });
    answer.start();
    s.w.rigExportAction()->trigger();
    answer.stop();
    ASSERT_LE(tries, 200) << "the save dialog was not answered";
    EXPECT_EQ(proposed, QStringLiteral("front_lower_control_arm_rig.adm"))
        << proposed.toStdString();
    ASSERT_TRUE(waitUntil(
        [&] {
            return QFile::exists(base + QStringLiteral(".adm")) &&
                   QFile::exists(base + QStringLiteral(".acf"));
        },
        60000));
    QFile acf(base + QStringLiteral(".acf"));
    ASSERT_TRUE(acf.open(QIODevice::ReadOnly));
    EXPECT_TRUE(acf.readAll().contains("arm_rig"));
}

TEST(DesktopHabits25, SaveDialogsAreNamedAfterTheDesign) {
    EXPECT_EQ(fileStemFromName("Front lower control arm"),
              QStringLiteral("front_lower_control_arm"));
    EXPECT_EQ(fileStemFromName("  Subframe (rear, LH) #2 "), QStringLiteral("subframe_rear_lh_2"));
    EXPECT_EQ(fileStemFromName("\xc3\xa9\xc3\xa9"), QStringLiteral("bushing"));
    EXPECT_EQ(fileStemFromName(std::string(200, 'a')).size(), 60);
    EXPECT_EQ(
        QFileInfo(suggestedSavePath({}, QStringLiteral("arm"), QStringLiteral(".adm"))).fileName(),
        QStringLiteral("arm.adm"));
    EXPECT_EQ(suggestedSavePath(QStringLiteral("/tmp/designs/x.json"), QStringLiteral("arm"),
                                QStringLiteral(".bus")),
              QStringLiteral("/tmp/designs/arm.bus"));
    ShownWindow s;
    s.w.presenter()->setName(QStringLiteral("Front lower control arm"));
    EXPECT_EQ(s.w.designFileStem(), QStringLiteral("front_lower_control_arm"));
}

// At 1280x720 every window of the designer opens inside the main window and the screen.
TEST(DesktopHabits25, WindowsOpenNoLargerThanTheMainWindow) {
    ShownWindow s;
    s.w.resize(1280, 720);
    loadRig(s);
    const QSize main = s.w.size();
    const QSize screen = s.w.screen()->availableSize();
    const auto fits = [&](QWidget* w, const char* name) {
        EXPECT_LE(w->width(), main.width()) << name;
        EXPECT_LE(w->height(), main.height()) << name;
        EXPECT_LE(w->width(), std::max(screen.width(), w->minimumSizeHint().width())) << name;
        EXPECT_LE(w->height(), std::max(screen.height(), w->minimumSizeHint().height())) << name;
        // and it can be that small: the designer opens at 95 % of a 1280x720 screen
        EXPECT_LE(w->minimumSizeHint().width(), 1216) << name;
        EXPECT_LE(w->minimumSizeHint().height(), 684) << name;
    };
    {
        FitDialog d(s.w.measuredController(), &s.w);
        fits(&d, "fit");
        EXPECT_EQ(d.start(), FitStart::Current);  // Fit to Measured Data: the open design
        // as it opens beside a designer at 95 % of a 1280x720 screen (the offscreen screen
        // is smaller): a picture to look at
        d.resize(1216, 684);
        d.show();
        waitUntil([&] { return d.startReady(); }, 60000);
        waitUntil([] { return false; }, 200);
        savedAndReadBack(d.grab().toImage(), QStringLiteral("fit_dialog_1216x684.png"));
    }
    {
        RunInWindow w(s.w.presenter(), &s.w);
        fits(&w, "run-in");
    }
    {
        MeasuredImportDialog d(&s.w, core::Direction::X);
        fits(&d, "import");
    }
    fits(s.w.deviationTableWindow(), "deviation table");
    {
        AdamsExportDialog d(s.w.presenter(), AdamsExportDialog::Format::Field, &s.w);
        d.adjustSize();
        fits(&d, "FIELD export");
    }
    EXPECT_EQ(fittedWindowSize(QSize(1500, 900), nullptr, &s.w),
              QSize(1280, 720).boundedTo(screen));
}

// With the Measured Data dock open at 1280x720, the validity panel keeps the errors and the
// first warning in view.
TEST(DesktopHabits25, ValidityPanelKeepsItsErrorsAndFirstWarningBesideTheDock) {
    ShownWindow s;
    s.w.resize(1280, 720);
    loadRig(s);
    auto* dock = s.w.findChild<QDockWidget*>(QStringLiteral("dock:measured"));
    ASSERT_TRUE(dock && dock->isVisible());
    IssueList* issues = s.w.issueList();
    const std::vector<core::Issue> shown = {
        {core::Severity::Error, {"calibration.k_dyn"}, "K_dyn must exceed K_qs: the first error."},
        {core::Severity::Warning,
         {"calibration.phase_qs_deg"},
         "calibration amplitude x0 (0.5 mm) reaches the hardening part of the elastic curve "
         "(x1 = 0.4 mm)."},
        {core::Severity::Warning, {"elastic.k"}, "a second warning"},
        {core::Severity::Warning, {"elastic.k"}, "a third warning"}};
    issues->showIssues(shown);
    waitUntil([] { return false; }, 100);
    auto* list = issues->findChild<QListWidget*>(QStringLiteral("list:issues"));
    ASSERT_NE(list, nullptr);
    ASSERT_EQ(list->count(), 4);
    for (int i = 0; i < 2; ++i) {
        const QRect r = list->visualItemRect(list->item(i));
        EXPECT_TRUE(list->viewport()->rect().contains(r))
            << i << " is cut: row " << r.top() << "-" << r.bottom() << " of "
            << list->viewport()->height();
    }
    EXPECT_LE(s.w.height(), 720);  // and the window still fits the screen
    savedAndReadBack(s.w.grab().toImage(), QStringLiteral("designer_1280x720_dock.png"));
}

TEST(DesktopHabits25, PluralsAreRight) {
    EXPECT_EQ(countText(1, QStringLiteral("cycle")), QStringLiteral("1 cycle"));
    EXPECT_EQ(countText(0, QStringLiteral("cycle")), QStringLiteral("0 cycles"));
    EXPECT_EQ(countText(3, QStringLiteral("stiffness point")),
              QStringLiteral("3 stiffness points"));
    ShownWindow s;
    loadRig(s);
    auto* tree = s.w.findChild<QTreeWidget*>();
    ASSERT_NE(tree, nullptr);
    QStringList texts;
    for (QTreeWidgetItemIterator it(tree); *it; ++it) texts << (*it)->text(1);
    const QString all = texts.join(QLatin1Char('\n'));
    EXPECT_TRUE(all.contains(QStringLiteral("1 cycle ("))) << all.toStdString();
    EXPECT_FALSE(all.contains(QStringLiteral("1 cycles"))) << all.toStdString();
}

// The Fit dialog's start and fitted loops differ in colour and in dash, the measured points
// are markers: told apart without colour vision.
TEST(DesktopHabits25, FitLoopsDifferInColourAndDash) {
    ShownWindow s;
    loadRig(s);
    FitDialog d(s.w.measuredController(), &s.w);
    ASSERT_TRUE(waitUntil([&] { return d.startReady(); }, 120000));
    const Series* start = nullptr;
    const Series* measured = nullptr;
    for (const Series& series : d.loopPlot()->content().series) {
        if (series.name == QStringLiteral("start")) start = &series;
        if (series.name == QStringLiteral("measured")) measured = &series;
    }
    ASSERT_TRUE(start && measured);
    EXPECT_EQ(start->line, LineStyle::Dashed);
    EXPECT_TRUE(measured->markers);
    EXPECT_EQ(measured->line, LineStyle::None);
    // the fitted loop's colour (drawn once a fit ran) is the palette's vermillion, the start's
    // its blue: far apart in hue and in lightness for every kind of colour vision
    EXPECT_EQ(start->color, paletteColor(0));
    const int hueApart = std::abs(paletteColor(0).hue() - paletteColor(1).hue());
    EXPECT_GT(std::min(hueApart, 360 - hueApart), 120);
}

}  // namespace
}  // namespace bushing::ui
