// The fit dialog (issue 5): core::fitDesign runs off the GUI thread with progress and
// cancel, Apply is one undo step, and the fractional Kelvin-Voigt fit.
#include "bushing/ui/fit_dialog.hpp"

#include <gtest/gtest.h>

#include <QDir>
#include <QImage>
#include <QThread>
#include <QUndoStack>
#include <atomic>
#include <cmath>
#include <complex>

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
    EXPECT_EQ(r.before.rows.size(), 6u);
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
    ASSERT_TRUE(d.fitKelvinVoigt());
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

}  // namespace
}  // namespace bushing::ui
