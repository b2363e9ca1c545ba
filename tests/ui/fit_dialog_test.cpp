// The fit dialog (issues 5, 12): core::fitDesign runs off the GUI thread with progress and
// cancel, Apply is one undo step, the start read off the data (the defaults of
// `bushing-cli fit`) fits a rig loop, and the fractional Kelvin-Voigt fit.
#include "bushing/ui/fit_dialog.hpp"

#include <gtest/gtest.h>

#include <QDir>
#include <QImage>
#include <QThread>
#include <QUndoStack>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>

#include "bushing/core/calibration.hpp"
#include "bushing/core/model.hpp"
#include "bushing/core/units.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/deviation_table_window.hpp"
#include "bushing/ui/main_window.hpp"
#include "bushing/ui/measured_data.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::example;
using test::savedAndReadBack;
using test::showsItsTables;
using test::waitForEvaluation;
using test::waitUntil;

// The shown main window with the example loops loaded.
struct Window : test::ShownWindow {
    Window() {
        measured()->addFile(example("synthetic_loops.csv"), {});
        EXPECT_TRUE(waitForEvaluation(*w.presenter()));
    }
};

// The examples were made from the default design: a design whose K_dyn is 25 % off is
// fitted back, off the GUI thread (the GUI keeps processing events meanwhile), and Apply
// is one undo step that undo takes back.
TEST(FitDialog, FitsOffThreadAndApplyIsOneUndoStep) {
    Window s;
    DesignPresenter* p = s.w.presenter();
    const double truth = p->rubber().calibration.kDynNPerMm;
    p->setValue("calibration.k_dyn", truth * 1.25);
    p->finishEdit();
    ASSERT_TRUE(waitForEvaluation(*p));
    const double start = p->rubber().calibration.kDynNPerMm;

    FitDialog d(s.w.measuredController());
    d.setStart(FitStart::Current);
    ASSERT_TRUE(waitUntil([&] { return d.startReady(); }, 60000));
    d.setObjective(core::FitObjective::ComplexStiffness);
    d.setFreeKeys({"calibration.k_dyn"});
    ASSERT_EQ(d.freeInputs().size(), 1u);
    EXPECT_NEAR(d.freeInputs()[0].lower, start / 2.0, 1e-6 * start);
    d.setMaxEvaluations(60);
    ASSERT_TRUE(d.run());
    EXPECT_TRUE(d.isRunning());
    int ticks = 0;  // the event loop runs while the fit does
    ASSERT_TRUE(waitUntil(
        [&] {
            ++ticks;
            return !d.isRunning();
        },
        60000));
    EXPECT_GT(ticks, 1);
    ASSERT_TRUE(d.outcome());
    ASSERT_TRUE(d.outcome()->ok()) << d.outcome()->error.toStdString();
    const core::FitResult& r = d.outcome()->result;
    ASSERT_TRUE(r.ok) << r.status;
    EXPECT_LT(r.objectiveEnd, r.objectiveStart);
    EXPECT_NEAR(r.design.calibration.kDynNPerMm, truth, 0.03 * truth);
    EXPECT_EQ(r.before.rows.size(), 6u)
        << r.status << (r.startNotes.empty() ? "" : r.startNotes.front());
    EXPECT_EQ(r.after.rows.size(), 6u);

    d.resize(1300, 760);
    d.show();
    waitUntil([] { return false; }, 100);
    // the image shows the inputs and the fitted changes, at the dialog's size
    const QImage png = savedAndReadBack(d.grab().toImage(), QStringLiteral("fit_dialog.png"));
    ASSERT_EQ(png.size(), QSize(1300, 760));
    EXPECT_TRUE(showsItsTables(png, d));

    const int steps = p->undoStack()->count();
    ASSERT_TRUE(d.apply());
    EXPECT_EQ(p->undoStack()->count(), steps + 1);
    EXPECT_NEAR(p->rubber().calibration.kDynNPerMm, r.design.calibration.kDynNPerMm, 1e-9);
    EXPECT_EQ(p->design().measured.size(), 1u);  // the references stay
    p->undoStack()->undo();
    EXPECT_DOUBLE_EQ(p->rubber().calibration.kDynNPerMm, start);
}

TEST(FitDialog, CancelStopsTheFitEarly) {
    Window s;
    FitDialog d(s.w.measuredController());
    ASSERT_TRUE(waitUntil([&] { return d.startReady(); }, 60000));
    d.setMaxEvaluations(20000);
    ASSERT_TRUE(d.run());
    waitUntil([] { return false; }, 150);
    d.cancel();
    // the fit stops early: cancelled after far fewer evaluations than allowed (the time it
    // takes is not asserted; the wait is a hang guard)
    ASSERT_TRUE(waitUntil([&] { return !d.isRunning(); }, 60000));
    ASSERT_TRUE(d.outcome());
    ASSERT_TRUE(d.outcome()->ok()) << d.outcome()->error.toStdString();
    EXPECT_TRUE(d.outcome()->result.cancelled);
    EXPECT_LT(d.outcome()->result.evaluations, 20000);
    EXPECT_TRUE(d.statusText().contains(QStringLiteral("Cancelled")));
}

TEST(FitDialog, BadBoundsAreRefusedWithAReason) {
    Window s;
    FitDialog d(s.w.measuredController());
    ASSERT_TRUE(waitUntil([&] { return d.startReady(); }, 60000));
    d.setFreeKeys({});
    EXPECT_FALSE(d.run());
    EXPECT_TRUE(d.statusText().contains(QStringLiteral("at least one")));
}

// Eq 4.9 on the example stiffness table at 0.5 mm: the fractional law fits the points
// closely, and applying it gives a fractional-kv design that reproduces them.
TEST(FitDialog, FractionalKelvinVoigtFitAndApply) {
    MainWindow w;
    ASSERT_TRUE(waitForEvaluation(*w.presenter()));
    w.measuredController()->addFile(example("synthetic_stiffness_table.csv"), {});
    ASSERT_TRUE(waitForEvaluation(*w.presenter()));
    FitDialog d(w.measuredController());
    // a table alone: the start is the current design
    EXPECT_EQ(d.start(), FitStart::Current);
    ASSERT_TRUE(d.fitKelvinVoigt());
    // the fit runs on a pool thread: its result arrives through the event loop, which
    // keeps processing meanwhile (nothing is there when the call returns)
    EXPECT_FALSE(d.kelvinVoigt());
    int ticks = 0;
    ASSERT_TRUE(waitUntil(
        [&] {
            ++ticks;
            return !d.isKelvinVoigtRunning() && d.kelvinVoigt().has_value();
        },
        60000));
    EXPECT_GE(ticks, 1);
    ASSERT_TRUE(d.kelvinVoigt());
    const core::KelvinVoigtFit& kv = *d.kelvinVoigt();
    EXPECT_GT(kv.kNPerMm, 0.0);
    EXPECT_GT(kv.alpha, 0.0);
    EXPECT_LT(kv.alpha, 1.0);
    EXPECT_GE(kv.points, 10);
    EXPECT_LT(kv.residual / kv.points, 1e-3);  // ~1 % noise per point
    const int steps = w.presenter()->undoStack()->count();
    ASSERT_TRUE(d.applyKelvinVoigt());
    EXPECT_EQ(w.presenter()->undoStack()->count(), steps + 1);
    EXPECT_EQ(w.presenter()->rubber().routine, core::Routine::FractionalKelvinVoigt);
    ASSERT_TRUE(waitForEvaluation(*w.presenter()));
    EXPECT_TRUE(w.presenter()->latest()->ok());
    // The applied design reproduces the fitted law K + b (i w)^alpha (closed form here) and
    // the table's points at the fitted amplitude, over its calibration band.
    const core::DirectionDesign& applied = w.presenter()->rubber();
    const core::CalibrationResult c = core::calibrate(applied);
    ASSERT_TRUE(c.ok());
    const core::Model m(c.parameters);
    const auto data = w.measuredController()->activeData();
    ASSERT_EQ(data.size(), 1u);
    int compared = 0;
    for (const core::StiffnessPoint& p : data[0].table) {
        if (std::abs(p.amplitudeMm / kv.amplitudeMm - 1.0) > 0.05) continue;
        if (p.frequencyHz < applied.calibration.qsFrequencyHz ||
            p.frequencyHz > applied.calibration.frequencyHz)
            continue;
        const double omega = 2.0 * core::kPi * p.frequencyHz;
        const std::complex<double> law =
            kv.kNPerMm + kv.bNsAlphaPerMm * std::pow(std::complex<double>(0.0, omega), kv.alpha);
        const std::complex<double> model = m.equivalentStiffnessNPerMm(omega, kv.amplitudeMm);
        EXPECT_NEAR(std::abs(model), std::abs(law), 0.02 * std::abs(law)) << p.frequencyHz;
        EXPECT_NEAR(std::abs(model), p.kDynNPerMm, 0.04 * p.kDynNPerMm) << p.frequencyHz;
        ++compared;
    }
    EXPECT_GE(compared, 3);
    w.presenter()->newDesign();
}

// Issue 12: the shipped rig file (one recorded quasi-static loop, semicolon and decimal
// comma, kN) fitted as Measured > New Design from Measured Data does it, with the defaults
// of `bushing-cli fit`: the start read off the data, the Combined objective. The fitted
// design simulated from rest on the measured record follows it within 3 % of the peak force
// (the criterion), and it becomes the new design's only direction.
TEST(FitDialog, RigLoopFitsFromTheDataStart) {
    test::ShownWindow s;
    DesignPresenter* p = s.w.presenter();
    s.measured()->addFile(example("rig/subframe_qs_single_loop.csv"), {});
    ASSERT_TRUE(waitForEvaluation(*p));
    ASSERT_EQ(s.measured()->activeData().size(), 1u);
    FitDialog d(s.w.measuredController());
    EXPECT_EQ(d.start(), FitStart::Data);  // a loop test: the data start, as the CLI
    ASSERT_TRUE(waitUntil([&] { return d.startReady(); }, 120000));
    ASSERT_TRUE(d.startOutcome()->ok()) << d.startOutcome()->error.toStdString();
    // the elastic curve is freed, labelled as the input panel labels it (name, symbol, unit)
    const QStringList labels = d.inputLabels();
    ASSERT_FALSE(labels.isEmpty());
    EXPECT_TRUE(labels.filter(QStringLiteral("[N/mm]")).size() >= 2)
        << labels.join(", ").toStdString();
    for (const QString& l : labels) EXPECT_FALSE(l.contains(QLatin1Char('.'))) << l.toStdString();
    // the before table at once: the one loop test, compared with the start's loop
    ASSERT_EQ(d.startOutcome()->before.rows.size(), 1u);
    ASSERT_EQ(d.startOutcome()->loops.size(), 1u);
    EXPECT_FALSE(d.startOutcome()->loops[0].startF.empty());

    d.setNewDesignMode(true);  // runs the fit now that the start is ready
    EXPECT_TRUE(d.isRunning());
    ASSERT_TRUE(waitUntil([&] { return !d.isRunning(); }, 900000));
    ASSERT_TRUE(d.outcome());
    ASSERT_TRUE(d.outcome()->ok()) << d.outcome()->error.toStdString();
    const core::FitResult& r = d.outcome()->result;
    ASSERT_TRUE(r.ok) << r.status;
    ASSERT_EQ(d.outcome()->loops.size(), 1u);
    const FitLoopComparison& loop = d.outcome()->loops[0];
    EXPECT_LE(loop.fromRestFittedPct, 3.0);
    EXPECT_LT(loop.fromRestFittedPct, loop.fromRestStartPct);
    // the fitted steady loop spans the measured force range (a loop, not a line)
    const auto [fMin, fMax] = std::minmax_element(loop.fittedF.begin(), loop.fittedF.end());
    const auto [mMin, mMax] = std::minmax_element(loop.measuredF.begin(), loop.measuredF.end());
    EXPECT_NEAR(*fMax - *fMin, *mMax - *mMin, 0.1 * (*mMax - *mMin));
    EXPECT_EQ(r.determination.size(), r.free.size());
    EXPECT_TRUE(d.reportText().contains(QStringLiteral("from rest")));
    EXPECT_EQ(d.loopPlot()->content().series.size(), 3u);  // measured, start, fitted
    // applied as the new design: the fitted direction alone, modified and unsaved
    EXPECT_EQ(p->design().directions.size(), 1u);
    EXPECT_TRUE(p->isModified());
    EXPECT_NEAR(p->rubber().calibration.kQsNPerMm, r.design.calibration.kQsNPerMm,
                1e-9 * r.design.calibration.kQsNPerMm);
    std::printf("designer fit of the rig loop: %.2f %% from rest (start %.2f %%)\n",
                loop.fromRestFittedPct, loop.fromRestStartPct);

    d.resize(1500, 900);
    d.show();
    waitUntil([] { return false; }, 300);
    const QImage shot = d.grab().toImage();
    shot.save(QDir::temp().filePath(QStringLiteral("fitdlg_shot.png")));
    const QImage png = savedAndReadBack(shot, QStringLiteral("fit_dialog_rig.png"));
    EXPECT_TRUE(showsItsTables(png, d));
}

}  // namespace
}  // namespace bushing::ui
