// View > Run-in from Rest (issue 13): the window shows the core's run from rest of the
// direction shown, its count of cycles to steady and a row per cycle, and follows the
// design and the direction while it is open.
#include <QAction>
#include <QHeaderView>
#include <QSpinBox>
#include <QTableWidget>

#include "bushing/core/evaluation/runin.hpp"
#include "bushing/ui/runin_window.hpp"
#include "ui_test_support.hpp"

using namespace bushing;
using namespace bushing::ui;
using namespace bushing::ui::test;

namespace {

RunInWindow* openRunIn(ShownWindow& s) {
    auto* action = s.w.findChild<QAction*>(QStringLiteral("action:runIn"));
    EXPECT_NE(action, nullptr);
    if (!action) return nullptr;
    action->trigger();
    auto* window = s.w.findChild<RunInWindow*>();
    EXPECT_NE(window, nullptr);
    if (window) {
        EXPECT_TRUE(waitUntil([&] { return !window->isComputing() && window->result(); }, 20000));
    }
    return window;
}

void settleRunIn(ShownWindow& s, RunInWindow* w) {
    s.settle();
    EXPECT_TRUE(waitUntil([&] { return !w->isComputing(); }, 20000));
}

}  // namespace

TEST(RunInWindow, ShowsTheCoresCountOfCyclesToSteadyForTheDefaultDesign) {
    ShownWindow s;
    RunInWindow* w = openRunIn(s);
    ASSERT_NE(w, nullptr);
    ASSERT_TRUE(w->result().has_value());
    // the same request of the core, directly: the same count, the same cycles
    const core::RunIn expected = core::runInFromRest(s.w.presenter()->rubber(), w->request());
    ASSERT_TRUE(expected.ok());
    ASSERT_TRUE(expected.cyclesToSteady.has_value());
    EXPECT_EQ(w->result()->cyclesToSteady, expected.cyclesToSteady);
    const int n = *expected.cyclesToSteady;
    EXPECT_TRUE(
        w->summary().contains(QStringLiteral("K_dyn within 1 % of steady after %1 cycle").arg(n)))
        << w->summary().toStdString();
    EXPECT_TRUE(w->summary().contains(QStringLiteral("at 15 Hz"))) << w->summary().toStdString();
    // one row per simulated cycle and the steady one; K_dyn as the core has it
    QTableWidget* t = w->table();
    ASSERT_EQ(t->rowCount(), core::kDefaultRunInCycles + 1);
    for (int row = 0; row < core::kDefaultRunInCycles; ++row)
        EXPECT_EQ(t->item(row, 1)->text(),
                  QString::number(
                      expected.cycles[static_cast<std::size_t>(row)].harmonic.kDynNPerMm, 'f', 1));
    EXPECT_EQ(t->item(core::kDefaultRunInCycles, 0)->text(), QStringLiteral("steady"));
    EXPECT_EQ(t->horizontalHeaderItem(1)->text(), QStringLiteral("K_dyn [N/mm]"));
    // the first cycles drawn and the steady loop
    EXPECT_EQ(w->plot()->drawnCurveCount(), RunInWindow::kDefaultShownCycles + 1);
    w->setShownCycles(3);
    EXPECT_TRUE(waitUntil([&] { return w->plot()->drawnCurveCount() == 4; }));
    EXPECT_EQ(w->plot()->content().series.front().name, QStringLiteral("cycle 1 from rest"));
    EXPECT_EQ(w->plot()->content().series.back().name, QStringLiteral("steady loop"));
    // the steady loop drawn is the one the main window's hysteresis plot shows at x0
    const auto latest = s.w.presenter()->latest();
    ASSERT_TRUE(latest && latest->ok());
    EXPECT_NEAR(w->result()->steady.harmonic.kDynNPerMm,
                latest->loops[kCalLoopIndex].harmonic.kDynNPerMm, 1e-9);

    // from a turning point: the core's count again, and the picture of the guide
    w->setStart(core::RunInStart::TurningPoint);
    w->setShownCycles(RunInWindow::kDefaultShownCycles);
    settleRunIn(s, w);
    ASSERT_TRUE(w->result().has_value());
    EXPECT_EQ(w->result()->start, core::RunInStart::TurningPoint);
    const core::RunIn turning = core::runInFromRest(s.w.presenter()->rubber(), w->request());
    ASSERT_TRUE(turning.cyclesToSteady.has_value());
    EXPECT_TRUE(
        w->summary().contains(QStringLiteral("after %1 cycle").arg(*turning.cyclesToSteady)))
        << w->summary().toStdString();
    EXPECT_EQ(w->table()->item(0, 5)->text(),
              (turning.cycles[0].meanForceN >= 0 ? QStringLiteral("+") : QString()) +
                  QString::number(turning.cycles[0].meanForceN, 'f', 1));
    // a cycle with the steady K_dyn whose loop still drifts: green in the K_dyn columns,
    // not in the loop's (mean force, max |dF|)
    const QColor green(0, 110, 60);
    int drifting = 0;
    for (const core::RunInCycle& c : turning.cycles) {
        const int row = c.number - 1;
        const bool kSteady = c.number >= *turning.cyclesToSteady;
        const bool loopSteady =
            turning.loopCyclesToSteady && c.number >= *turning.loopCyclesToSteady;
        EXPECT_EQ(w->table()->item(row, 1)->foreground().color() == green, kSteady) << row;
        EXPECT_EQ(w->table()->item(row, 5)->foreground().color() == green, loopSteady) << row;
        EXPECT_NE(w->table()->item(row, 3)->foreground().color(), green) << row;  // no count
        drifting += kSteady && !loopSteady;
    }
    EXPECT_GT(drifting, 0) << "the default design's loop from a turning point drifts";
    EXPECT_EQ(w->plot()->drawnCurveCount(), RunInWindow::kDefaultShownCycles + 1);
    w->resize(1300, 760);
    waitUntil([] { return false; }, 100);
    // every column of the table in view
    EXPECT_LE(w->table()->horizontalHeader()->length(), w->table()->viewport()->width());
    const QImage shot = savedAndReadBack(w->grab().toImage(), QStringLiteral("runin_window.png"));
    ASSERT_FALSE(shot.isNull());
    EXPECT_GT(distinctColours(shot), 20);
    w->close();
}

TEST(RunInWindow, FollowsTheDesignAndTheDirection) {
    ShownWindow s;
    RunInWindow* w = openRunIn(s);
    ASSERT_NE(w, nullptr);
    const double before = w->result()->steady.harmonic.kDynNPerMm;
    // an edit: the window's run follows it
    s.w.presenter()->setValue("calibration.k_dyn", 1200.0);
    settleRunIn(s, w);
    ASSERT_TRUE(w->result().has_value());
    EXPECT_NEAR(w->result()->steady.harmonic.kDynNPerMm, 1200.0, 1.0);
    EXPECT_GT(w->result()->steady.harmonic.kDynNPerMm, before);
    // another amplitude of the plot bar's: the core's run at it
    w->setAmplitude(1.5);
    settleRunIn(s, w);
    ASSERT_TRUE(w->result().has_value());
    EXPECT_EQ(w->result()->amplitudeMm, 1.5);
    EXPECT_EQ(w->request().amplitudeMm, 1.5);
    const core::RunIn atAmplitude = core::runInFromRest(s.w.presenter()->rubber(), w->request());
    EXPECT_EQ(w->result()->cyclesToSteady, atAmplitude.cyclesToSteady);
    EXPECT_EQ(w->result()->loopCyclesToSteady, atAmplitude.loopCyclesToSteady);
    w->setAmplitude(0.5);
    settleRunIn(s, w);
    // more cycles simulated than drawn: the table and the count cover them
    w->setSimulatedCycles(30);
    settleRunIn(s, w);
    EXPECT_EQ(w->table()->rowCount(), 31);
    EXPECT_EQ(w->result()->cycles.size(), 30u);
    // a rotational (linear) direction: its units, and no run-in to speak of (a spring and a
    // damper have no state: cycle 1 is steady)
    s.showDirection(core::Direction::Rz);
    settleRunIn(s, w);
    ASSERT_TRUE(w->result().has_value());
    EXPECT_EQ(w->table()->horizontalHeaderItem(1)->text(), QStringLiteral("K_dyn [N\u00b7mm/deg]"));
    EXPECT_EQ(w->result()->cyclesToSteady, std::optional<int>(1));
    EXPECT_EQ(w->plot()->drawnCurveCount(), RunInWindow::kDefaultShownCycles + 1);
    EXPECT_TRUE(w->summary().contains(QStringLiteral("after 1 cycle (")))
        << w->summary().toStdString();
    // a design that does not calibrate: the reason, in place of a run
    s.showDirection(core::Direction::X);
    s.w.presenter()->setValue("calibration.k_dyn", 500.0);  // below K_qs
    settleRunIn(s, w);
    EXPECT_FALSE(w->result().has_value());
    EXPECT_EQ(w->table()->rowCount(), 0);
    EXPECT_EQ(w->plot()->drawnCurveCount(), 0);
    w->close();
}
