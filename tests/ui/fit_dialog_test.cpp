// The fit dialog (issues 5, 12): core::fitDesign runs off the GUI thread with progress and
// cancel, Apply is one undo step, the start read off the data (the defaults of
// `bushing-cli fit`) fits a rig loop, and the fractional Kelvin-Voigt fit.
#include "bushing/ui/fit_dialog.hpp"

#include <gtest/gtest.h>

#include <QDir>
#include <QImage>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QThread>
#include <QUndoStack>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/support/units.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/deviation_table_window.hpp"
#include "bushing/ui/input_panel.hpp"
#include "bushing/ui/main_window.hpp"
#include "bushing/ui/measured_data.hpp"
#include "bushing/ui/parameter_row.hpp"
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
    d.setStart(FitStart::Data);
    ASSERT_TRUE(waitUntil([&] { return d.startReady(); }, 60000));
    d.setMaxEvaluations(20000);
    ASSERT_TRUE(d.run());
    // at once: the fit of these loops from the data start may end within a fraction of a
    // second (the fit checks the request at every evaluation)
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

// Issues 12 and 22: the shipped rig file (one recorded quasi-static loop, semicolon and
// decimal comma, kN) fitted as Measured > New Design from Measured Data does it, with the
// defaults of `bushing-cli fit`: the start read off the data, the Combined objective. The
// dialog waits for Fit, says how the fit ended, shows both figures of the loop test before
// and after, and applies nothing until Apply as New Design, which makes a design of the one
// fitted direction whose assumed inputs the calibration panel marks.
TEST(FitDialog, RigLoopFitsFromTheDataStart) {
    test::ShownWindow s;
    DesignPresenter* p = s.w.presenter();
    s.measured()->addFile(example("rig/subframe_qs_single_loop.csv"), {});
    ASSERT_TRUE(waitForEvaluation(*p));
    ASSERT_EQ(s.measured()->activeData().size(), 1u);
    const std::size_t directions = p->design().directions.size();
    ASSERT_GT(directions, 1u);
    FitDialog d(s.w.measuredController());
    // Fit to Measured Data starts from the design that is open
    EXPECT_EQ(d.start(), FitStart::Current);
    d.setNewDesignMode(true);  // New Design from Measured Data: the data start
    EXPECT_EQ(d.start(), FitStart::Data);
    EXPECT_EQ(d.applyButton()->text(), QStringLiteral("Apply as New Design"));
    ASSERT_TRUE(waitUntil([&] { return d.startReady(); }, 120000));
    ASSERT_TRUE(d.startOutcome()->ok()) << d.startOutcome()->error.toStdString();
    // ... and waits: no fit runs until the user presses Fit
    waitUntil([] { return false; }, 300);
    EXPECT_FALSE(d.isRunning());
    EXPECT_FALSE(d.outcome());
    EXPECT_FALSE(d.applyButton()->isEnabled());
    EXPECT_TRUE(d.statusText().contains(QStringLiteral("press Fit")))
        << d.statusText().toStdString();
    // the elastic curve is freed (read off the loop as a table: its side scales), labelled as
    // the input panel labels it (name, symbol, unit)
    const QStringList labels = d.inputLabels();
    ASSERT_FALSE(labels.isEmpty());
    EXPECT_EQ(labels.filter(QStringLiteral("table scale")).size(), 2)
        << labels.join(", ").toStdString();
    EXPECT_TRUE(labels.filter(QStringLiteral("[N/mm]")).size() >= 1)
        << labels.join(", ").toStdString();
    for (const QString& l : labels) EXPECT_FALSE(l.contains(QLatin1Char('.'))) << l.toStdString();
    // the before table at once: the one loop test, compared with the start's loop, with both
    // of its figures
    ASSERT_EQ(d.startOutcome()->before.rows.size(), 1u);
    ASSERT_EQ(d.startOutcome()->loops.size(), 1u);
    EXPECT_FALSE(d.startOutcome()->loops[0].startF.empty());
    ASSERT_EQ(d.loopFiguresTable(false)->rowCount(), 1);
    EXPECT_TRUE(d.loopFiguresTable(false)->item(0, 1)->text().endsWith(QStringLiteral("%")));
    EXPECT_TRUE(d.loopFiguresTable(false)->item(0, 2)->text().endsWith(QStringLiteral("%")));

    ASSERT_TRUE(d.run());
    EXPECT_TRUE(d.isRunning());
    ASSERT_TRUE(waitUntil([&] { return !d.isRunning(); }, 900000));
    ASSERT_TRUE(d.outcome());
    ASSERT_TRUE(d.outcome()->ok()) << d.outcome()->error.toStdString();
    const core::FitResult& r = d.outcome()->result;
    ASSERT_TRUE(r.ok) << r.status;
    // the status in FitOutcome's words, the starts at the optimum
    const QString status = d.statusText();
    EXPECT_TRUE(status.contains(QStringLiteral("Converged by the ")) ||
                status.contains(QStringLiteral("Stopped at the evaluation budget (not converged)")))
        << status.toStdString();
    // the tolerance named ("step tolerance", ...)
    if (r.converged) {
        EXPECT_TRUE(status.contains(
            QStringLiteral("Converged by the ") +
            QString::fromStdString(r.stopCriterion.substr(0, r.stopCriterion.find(" (")))))
            << status.toStdString();
    }
    EXPECT_TRUE(status.contains(QStringLiteral("%1 of %2 starts reached the same optimum")
                                    .arg(r.startsAtOptimum)
                                    .arg(r.starts)))
        << status.toStdString();
    // both figures before and after, as the fit reports them
    ASSERT_EQ(r.loopsBefore.size(), 1u);
    ASSERT_EQ(r.loopsAfter.size(), 1u);
    ASSERT_EQ(d.loopFiguresTable(true)->rowCount(), 1);
    EXPECT_EQ(d.loopFiguresTable(true)->item(0, 1)->text(),
              QStringLiteral("%1 %").arg(QString::number(r.loopsAfter[0].steadyRmsPct, 'g', 3)));
    EXPECT_EQ(d.loopFiguresTable(true)->item(0, 2)->text(),
              QStringLiteral("%1 %").arg(QString::number(r.loopsAfter[0].fromRestRmsPct, 'g', 3)));
    EXPECT_LE(r.loopsAfter[0].steadyRmsPct, r.loopsBefore[0].steadyRmsPct);
    EXPECT_LE(r.loopsAfter[0].fromRestRmsPct, 3.0);
    // the data start's own problem (the table corrected to its loop): as the CLI's fit
    EXPECT_LE(r.loopsAfter[0].steadyRmsPct, 1.0);
    ASSERT_EQ(d.outcome()->loops.size(), 1u);
    const FitLoopComparison& loop = d.outcome()->loops[0];
    // the fitted steady loop spans the measured force range (a loop, not a line)
    const auto [fMin, fMax] = std::minmax_element(loop.fittedF.begin(), loop.fittedF.end());
    const auto [mMin, mMax] = std::minmax_element(loop.measuredF.begin(), loop.measuredF.end());
    EXPECT_NEAR(*fMax - *fMin, *mMax - *mMin, 0.1 * (*mMax - *mMin));
    EXPECT_EQ(r.determination.size(), r.free.size());
    EXPECT_TRUE(d.reportText().contains(QStringLiteral("from rest")));
    EXPECT_EQ(d.loopPlot()->content().series.size(), 3u);  // measured, start, fitted
    // nothing applied behind the user's back: Apply as New Design is offered
    waitUntil([] { return false; }, 300);
    EXPECT_EQ(p->design().directions.size(), directions);
    EXPECT_TRUE(d.applyButton()->isEnabled());
    std::printf(
        "designer fit of the rig loop: steady %.2f %% (start %.2f %%), from rest %.2f %% "
        "(start %.2f %%)\n",
        r.loopsAfter[0].steadyRmsPct, r.loopsBefore[0].steadyRmsPct, r.loopsAfter[0].fromRestRmsPct,
        r.loopsBefore[0].fromRestRmsPct);

    d.resize(1500, 900);
    d.show();
    waitUntil([] { return false; }, 300);
    const QImage shot = d.grab().toImage();
    shot.save(QDir::temp().filePath(QStringLiteral("fitdlg_shot.png")));
    const QImage png = savedAndReadBack(shot, QStringLiteral("fit_dialog_rig.png"));
    EXPECT_TRUE(showsItsTables(png, d));

    // applied as the new design: the fitted direction alone, modified and unsaved, one step
    const int steps = p->undoStack()->count();
    d.applyButton()->click();
    EXPECT_EQ(p->undoStack()->count(), steps + 1);
    EXPECT_FALSE(d.applyButton()->isEnabled());
    ASSERT_EQ(p->design().directions.size(), 1u);
    EXPECT_TRUE(p->design().sameAs.empty());
    EXPECT_TRUE(p->isModified());
    EXPECT_NEAR(p->rubber().calibration.kQsNPerMm, r.design.calibration.kQsNPerMm,
                1e-9 * r.design.calibration.kQsNPerMm);
    // where its inputs came from: K_dyn assumed (the panel marks it), the moved ones fitted
    EXPECT_EQ(p->rubber().originOf("calibration.k_dyn"), core::InputOrigin::Assumed);
    ASSERT_TRUE(waitForEvaluation(*p));
    ParameterRow* kDyn = s.w.inputPanel()->row("calibration.k_dyn");
    EXPECT_EQ(kDyn->origin(), core::InputOrigin::Assumed);
    EXPECT_FALSE(kDyn->originTag()->isHidden());
    bool anyFitted = false;
    for (const core::FreeInput& f : r.free)
        anyFitted =
            anyFitted || s.w.inputPanel()->row(f.key)->origin() == core::InputOrigin::Fitted;
    EXPECT_TRUE(anyFitted);
    s.settle();
    savedAndReadBack(s.w.grab().toImage(), QStringLiteral("fitted_design_origins.png"));
}

// Issue 22 item 8: the calibration panel marks an assumed input (a tag, a tint, a tooltip
// saying why and what test would inform it); editing it makes it entered again, in the same
// undo step as the edit.
TEST(InputOrigins, PanelMarksAssumedInputsAndAnEditClearsTheMark) {
    test::ShownWindow s;
    DesignPresenter* p = s.w.presenter();
    core::Design d = p->design();
    d.directions.at(core::Direction::X)
        .setOrigin("calibration.k_dyn", core::InputOrigin::Assumed,
                   "no sine test above 2 Hz: a sine test at f_cal = 15 Hz would inform it");
    d.directions.at(core::Direction::X)
        .setOrigin("calibration.k_qs", core::InputOrigin::Fitted, "start 850");
    p->setDesign(d, QStringLiteral("fit"));
    ASSERT_TRUE(waitForEvaluation(*p));
    ParameterRow* kDyn = s.w.inputPanel()->row("calibration.k_dyn");
    ParameterRow* kQs = s.w.inputPanel()->row("calibration.k_qs");
    ParameterRow* phi = s.w.inputPanel()->row("calibration.phase_dyn_deg");
    EXPECT_EQ(kDyn->origin(), core::InputOrigin::Assumed);
    EXPECT_FALSE(kDyn->originTag()->isHidden());
    EXPECT_EQ(kDyn->originTag()->text(), QStringLiteral("assumed"));
    EXPECT_TRUE(kDyn->spinBox()->toolTip().contains(QStringLiteral("Assumed")));
    EXPECT_TRUE(kDyn->spinBox()->toolTip().contains(QStringLiteral("sine test")));
    EXPECT_NE(kDyn->spinBox()->palette().color(QPalette::Base),
              phi->spinBox()->palette().color(QPalette::Base));  // tinted
    EXPECT_EQ(kQs->originTag()->text(), QStringLiteral("fitted"));
    EXPECT_TRUE(phi->originTag()->isHidden());  // entered: no tag
    s.settle();
    savedAndReadBack(s.w.grab().toImage(), QStringLiteral("assumed_input.png"));

    const int steps = p->undoStack()->count();
    p->setValue("calibration.k_dyn", p->rubber().calibration.kDynNPerMm + 50.0);
    p->finishEdit();
    EXPECT_EQ(p->undoStack()->count(), steps + 1);  // one step: the value and its origin
    EXPECT_EQ(p->rubber().originOf("calibration.k_dyn"), core::InputOrigin::Entered);
    EXPECT_EQ(kDyn->origin(), core::InputOrigin::Entered);
    EXPECT_TRUE(kDyn->originTag()->isHidden());
    EXPECT_FALSE(kDyn->spinBox()->toolTip().contains(QStringLiteral("Assumed")));
    EXPECT_EQ(kQs->origin(), core::InputOrigin::Fitted);  // the others keep theirs
    p->undoStack()->undo();
    EXPECT_EQ(p->rubber().originOf("calibration.k_dyn"), core::InputOrigin::Assumed);
    EXPECT_EQ(kDyn->origin(), core::InputOrigin::Assumed);
    // saved and read back, the mark stays
    const core::Design back = core::parseDesign(core::designToJson(p->design()), "saved.json");
    EXPECT_EQ(back.directions.at(core::Direction::X).originOf("calibration.k_dyn"),
              core::InputOrigin::Assumed);
}

}  // namespace
}  // namespace bushing::ui
