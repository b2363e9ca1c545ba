// Six directions in the designer (issue 6 part 1-2) and files that must never hurt
// (issue 7 part 4): presenter-level behaviour, then the window.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QKeySequence>
#include <QLineEdit>
#include <QPushButton>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "bushing/core/support/units.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/direction_selector.hpp"
#include "bushing/ui/input_panel.hpp"
#include "bushing/ui/issue_list.hpp"
#include "bushing/ui/main_window.hpp"
#include "bushing/ui/parameter_row.hpp"
#include "bushing/ui/plot_panel.hpp"
#include "bushing/ui/plot_view.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::savedAndReadBack;
using test::ShownWindow;
using test::showsThePlots;
using test::waitForEvaluation;
using test::waitUntil;

const std::string kKDyn = "calibration.k_dyn";

// The default design: x rubber, y = x, z rubber, rx linear, ry = rx, rz linear.
TEST(Directions, SwitchingDirectionChangesTheInputsAndTheEvaluatedData) {
    DesignPresenter p;
    ASSERT_TRUE(waitForEvaluation(p));
    const auto x = p.latest();
    EXPECT_EQ(x->direction, core::Direction::X);
    EXPECT_EQ(x->design.calibration.kDynNPerMm, 1100.0);
    p.setCurrentDirection(core::Direction::Z);
    EXPECT_EQ(p.undoStack()->count(), 0);  // window state, not an edit
    EXPECT_EQ(p.value(kKDyn), 470.0);
    ASSERT_TRUE(waitForEvaluation(p));
    const auto z = p.latest();
    EXPECT_EQ(z->direction, core::Direction::Z);
    ASSERT_TRUE(z->ok());
    ASSERT_FALSE(z->loops.empty());
    EXPECT_LT(z->loops[kCalLoopIndex].harmonic.kDynNPerMm,
              0.6 * x->loops[kCalLoopIndex].harmonic.kDynNPerMm);
    EXPECT_FALSE(z->units.rotational);

    p.setCurrentDirection(core::Direction::Rx);
    ASSERT_TRUE(waitForEvaluation(p));
    const auto rx = p.latest();
    EXPECT_EQ(rx->design.type, core::BushingType::Linear);
    EXPECT_TRUE(rx->units.rotational);
    EXPECT_EQ(rx->units.displacement, "deg");
    EXPECT_EQ(rx->units.force, "N*mm");
    EXPECT_EQ(p.value("linear.k"), 12000.0);
}

TEST(Directions, UndoOfAnEditInAnotherDirectionShowsThatDirection) {
    DesignPresenter p;
    p.setValue(kKDyn, 1300.0);
    p.finishEdit();
    p.setCurrentDirection(core::Direction::Z);
    p.setValue(kKDyn, 500.0);
    p.finishEdit();
    p.setCurrentDirection(core::Direction::Rx);
    p.undoStack()->undo();
    EXPECT_EQ(p.direction(), core::Direction::Z);
    EXPECT_EQ(p.value(kKDyn), 470.0);
    p.undoStack()->undo();
    EXPECT_EQ(p.direction(), core::Direction::X);
    EXPECT_EQ(p.value(kKDyn), 1100.0);
    p.undoStack()->redo();
    EXPECT_EQ(p.direction(), core::Direction::X);
    EXPECT_EQ(p.value(kKDyn), 1300.0);
}

TEST(Directions, SameAsShowsTheTargetAndMakeIndependentIsOneUndoStep) {
    DesignPresenter p;
    p.setCurrentDirection(core::Direction::Y);
    EXPECT_EQ(p.directionState(), DirectionState::SameAs);
    EXPECT_EQ(p.sameAsTarget(core::Direction::Y), core::Direction::X);
    EXPECT_EQ(p.value(kKDyn), 1100.0);  // x's inputs
    p.setValue(kKDyn, 1500.0);          // a follower is not edited directly
    EXPECT_EQ(p.undoStack()->count(), 0);
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_EQ(p.latest()->direction, core::Direction::Y);
    EXPECT_TRUE(p.latest()->ok());

    p.makeIndependent();
    EXPECT_EQ(p.directionState(), DirectionState::Modelled);
    EXPECT_EQ(p.undoStack()->count(), 1);
    p.setValue(kKDyn, 1500.0);
    p.finishEdit();
    EXPECT_EQ(p.design().directions.at(core::Direction::X).calibration.kDynNPerMm,
              1100.0);  // a copy
    EXPECT_EQ(p.design().directions.at(core::Direction::Y).calibration.kDynNPerMm, 1500.0);
    p.undoStack()->undo();
    p.undoStack()->undo();
    EXPECT_EQ(p.directionState(core::Direction::Y), DirectionState::SameAs);

    // same_as again, from a modelled direction: one step; candidates of the same kind only
    p.setCurrentDirection(core::Direction::Z);
    EXPECT_EQ(p.sameAsCandidates(core::Direction::Z),
              (std::vector<core::Direction>{core::Direction::X}));
    EXPECT_EQ(p.sameAsCandidates(core::Direction::Rz),
              (std::vector<core::Direction>{core::Direction::Rx}));
    p.setSameAs(core::Direction::Rx);  // another kind: refused
    EXPECT_EQ(p.directionState(core::Direction::Z), DirectionState::Modelled);
    p.setSameAs(core::Direction::X);
    EXPECT_EQ(p.directionState(core::Direction::Z), DirectionState::SameAs);
    EXPECT_EQ(p.value(kKDyn), 1100.0);
    p.undoStack()->undo();
    EXPECT_EQ(p.directionState(core::Direction::Z), DirectionState::Modelled);
    EXPECT_EQ(p.value(kKDyn), 470.0);
}

TEST(Directions, ModelAndRemoveAreOneUndoStepEach) {
    DesignPresenter p;
    p.setCurrentDirection(core::Direction::Rz);
    p.removeDirection();
    EXPECT_EQ(p.directionState(), DirectionState::NotModelled);
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_FALSE(p.latest()->modelled);
    EXPECT_TRUE(p.latest()->loops.empty());
    // The design file says so: no rz, and the validity warning of core.
    EXPECT_EQ(p.design().directions.count(core::Direction::Rz), 0u);
    p.modelDirection();
    EXPECT_EQ(p.directionState(), DirectionState::Modelled);
    EXPECT_EQ(p.rubber().type, core::BushingType::Linear);  // the default's rz
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_TRUE(p.latest()->ok());
    EXPECT_EQ(p.undoStack()->count(), 2);
    p.undoStack()->undo();
    EXPECT_EQ(p.directionState(core::Direction::Rz), DirectionState::NotModelled);
    p.undoStack()->undo();
    EXPECT_EQ(p.directionState(core::Direction::Rz), DirectionState::Modelled);

    // Removing a direction others follow gives the followers their own copy.
    p.setCurrentDirection(core::Direction::X);
    p.removeDirection();
    EXPECT_EQ(p.directionState(core::Direction::X), DirectionState::NotModelled);
    EXPECT_EQ(p.directionState(core::Direction::Y), DirectionState::Modelled);
    EXPECT_EQ(p.design().directions.at(core::Direction::Y).calibration.kDynNPerMm, 1100.0);
    EXPECT_NO_THROW(core::parseDesign(core::designToJson(p.design()), "after remove"));
    p.undoStack()->undo();
    EXPECT_EQ(p.directionState(core::Direction::Y), DirectionState::SameAs);
    // A same_as direction is removed by dropping the reference.
    p.setCurrentDirection(core::Direction::Ry);
    p.removeDirection();
    EXPECT_EQ(p.directionState(core::Direction::Ry), DirectionState::NotModelled);
    p.undoStack()->undo();
    EXPECT_EQ(p.directionState(core::Direction::Ry), DirectionState::SameAs);
}

TEST(Directions, TypeChangesRubberLinearHydroAreUndoable) {
    DesignPresenter p;
    ASSERT_TRUE(waitForEvaluation(p));
    p.setDirectionType(core::BushingType::Linear);
    EXPECT_EQ(p.rubber().type, core::BushingType::Linear);
    // Seeded from the rubber point: in-phase K_dyn and phi_dyn at f_cal.
    EXPECT_NEAR(p.value("linear.k"), 1100.0 * std::cos(core::degToRad(9.0)), 1e-9);
    EXPECT_EQ(p.value("linear.loss_angle_deg"), 9.0);
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_TRUE(p.latest()->ok());
    EXPECT_EQ(p.latest()->design.type, core::BushingType::Linear);
    p.setDirectionType(core::BushingType::Hydro);
    EXPECT_EQ(p.rubber().type, core::BushingType::Hydro);
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_TRUE(p.latest()->ok()) << (p.latest()->calibration.issues.empty()
                                          ? std::string()
                                          : p.latest()->calibration.issues.front().message);
    EXPECT_EQ(p.undoStack()->count(), 2);
    p.setValue("hydro.peak_frequency_hz", 9.0);
    EXPECT_EQ(p.design().directions.at(core::Direction::X).hydro.peakFrequencyHz, 9.0);
    p.undoStack()->undo();
    p.undoStack()->undo();
    EXPECT_EQ(p.rubber().type, core::BushingType::Linear);
    p.undoStack()->undo();
    EXPECT_EQ(p.rubber().type, core::BushingType::Rubber);
    EXPECT_FALSE(p.isModified());
}

TEST(Directions, LinearDampingFormConvertsWithoutChangingTheBushing) {
    DesignPresenter p;
    p.setCurrentDirection(core::Direction::Rz);  // k 2500, 5 deg at 15 Hz
    const double c = p.rubber().linear.dampingNsPerMm();
    p.setLinearByLossAngle(false);
    EXPECT_FALSE(p.rubber().linear.byLossAngle);
    EXPECT_NEAR(p.value("linear.c"), c, 1e-12);
    p.setValue("linear.c", 2.0 * c);
    p.finishEdit();
    p.setLinearByLossAngle(true);
    EXPECT_NEAR(std::tan(core::degToRad(p.value("linear.loss_angle_deg"))),
                2.0 * std::tan(core::degToRad(5.0)), 1e-9);
    p.undoStack()->undo();
    p.undoStack()->undo();
    p.undoStack()->undo();
    EXPECT_TRUE(p.rubber().linear.byLossAngle);
    EXPECT_EQ(p.value("linear.loss_angle_deg"), 5.0);
}

// ---- files that must never hurt (issue 7, part 4) ----

QString writeBytes(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
    return path;
}

TEST(DesignFiles, BadFilesAreRefusedWithAMessageAndTheDesignStays) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    DesignPresenter p;
    p.setValue(kKDyn, 1234.0);
    const auto check = [&](const QString& path, const QString& expected) {
        QString error;
        EXPECT_FALSE(p.openFile(path, &error)) << path.toStdString();
        EXPECT_TRUE(error.contains(expected, Qt::CaseInsensitive))
            << error.toStdString() << " (expected " << expected.toStdString() << ")";
        EXPECT_TRUE(error.contains(QFileInfo(path).fileName())) << error.toStdString();
        EXPECT_EQ(p.value(kKDyn), 1234.0);
        EXPECT_TRUE(p.isModified());
    };
    check(writeBytes(dir.filePath(QStringLiteral("empty.json")), {}), QStringLiteral("empty"));
    QDir(dir.path()).mkdir(QStringLiteral("folder.json"));
    check(dir.filePath(QStringLiteral("folder.json")), QStringLiteral("folder"));
    check(dir.filePath(QStringLiteral("missing.json")), QStringLiteral("no such file"));
    // Huge: refused by its size, before reading (a sparse file: no disk space used).
    const QString huge = dir.filePath(QStringLiteral("huge.json"));
    {
        QFile f(huge);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        ASSERT_TRUE(f.resize(DesignPresenter::kMaxDesignBytes + 1));
    }
    check(huge, QStringLiteral("larger"));
    // Random bytes: the parser's message.
    QByteArray noise(4096, '\0');
    for (int i = 0; i < noise.size(); ++i) noise[i] = static_cast<char>((i * 7919 + 13) % 256);
    {
        QString error;
        EXPECT_FALSE(
            p.openFile(writeBytes(dir.filePath(QStringLiteral("noise.json")), noise), &error));
        EXPECT_FALSE(error.isEmpty());
        EXPECT_EQ(p.value(kKDyn), 1234.0);
    }
    // Unreadable (root reads anything: then there is nothing to test).
    const QString locked = writeBytes(dir.filePath(QStringLiteral("locked.json")),
                                      QByteArray::fromStdString(core::defaultDesignJson()));
    QFile::setPermissions(locked, QFileDevice::Permissions());
    if (::access(locked.toLocal8Bit().constData(), R_OK) != 0)
        check(locked, QStringLiteral("locked.json"));
    QFile::setPermissions(locked, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
}

TEST(DesignFiles, SavingIntoAReadOnlyFolderFailsAndKeepsThePreviousFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    DesignPresenter p;
    const QString path = dir.filePath(QStringLiteral("design.json"));
    QString error;
    ASSERT_TRUE(p.saveFile(path, &error)) << error.toStdString();
    QFile before(path);
    ASSERT_TRUE(before.open(QIODevice::ReadOnly));
    const QByteArray original = before.readAll();
    before.close();
    QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner |
                                          QFileDevice::ReadGroup | QFileDevice::ExeGroup |
                                          QFileDevice::ReadOther | QFileDevice::ExeOther);  // 0555
    const bool writable = ::access(dir.path().toLocal8Bit().constData(), W_OK) == 0;
    if (!writable) {
        p.setValue(kKDyn, 1500.0);
        EXPECT_FALSE(p.saveFile(path, &error));
        EXPECT_TRUE(error.contains(QStringLiteral("design.json"))) << error.toStdString();
        EXPECT_TRUE(error.contains(QStringLiteral("unchanged"))) << error.toStdString();
        EXPECT_TRUE(p.isModified());
        QFile after(path);
        ASSERT_TRUE(after.open(QIODevice::ReadOnly));
        EXPECT_EQ(after.readAll(), original);
        EXPECT_FALSE(p.saveFile(dir.filePath(QStringLiteral("other.json")), &error));
    }
    QFile::setPermissions(dir.path(),
                          QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    if (writable) GTEST_SKIP() << "running with rights that make a 0555 folder writable (root)";
}

TEST(DesignFiles, AFileChangedOnDiskAsksAndReloads) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    DesignPresenter p;
    int asked = 0;
    bool answer = true;
    bool sawUnsaved = false;
    p.setReloadPrompt([&](const QString&, bool unsaved) {
        ++asked;
        sawUnsaved = unsaved;
        return answer;
    });
    const QString path = dir.filePath(QStringLiteral("watched.json"));
    QString error;
    ASSERT_TRUE(p.saveFile(path, &error));
    waitUntil([] { return false; }, 150);
    EXPECT_EQ(asked, 0);  // our own save is not a change

    core::Design other = core::defaultDesign();
    other.name = "Changed by another program";
    writeBytes(path, QByteArray::fromStdString(core::designToJson(other)));
    ASSERT_TRUE(waitUntil([&] { return asked > 0; }, 3000)) << "the watcher did not notice";
    EXPECT_EQ(asked, 1);
    EXPECT_FALSE(sawUnsaved);
    EXPECT_EQ(p.design().name, "Changed by another program");
    EXPECT_FALSE(p.isModified());

    // Declined: the design shown stays and counts as modified (saving writes it back).
    p.setValue(kKDyn, 1400.0);
    answer = false;
    other.name = "Changed again";
    writeBytes(path, QByteArray::fromStdString(core::designToJson(other)));
    ASSERT_TRUE(waitUntil([&] { return asked > 1; }, 3000));
    EXPECT_TRUE(sawUnsaved);
    EXPECT_EQ(p.design().name, "Changed by another program");
    EXPECT_EQ(p.value(kKDyn), 1400.0);
    EXPECT_TRUE(p.isModified());
    p.checkFileOnDisk();  // the same contents: not asked again
    EXPECT_EQ(asked, 2);

    // A broken file on disk cannot be reloaded: reported, the design stays.
    answer = true;
    QStringList failures;
    QObject::connect(&p, &DesignPresenter::fileReloadFailed,
                     [&](const QString& m) { failures << m; });
    writeBytes(path, "{ not json");
    ASSERT_TRUE(waitUntil([&] { return asked > 2; }, 3000));
    EXPECT_EQ(failures.size(), 1);
    EXPECT_EQ(p.value(kKDyn), 1400.0);
}

// ---- the window ----

bool allFinite(const PlotContent& c) {
    for (const Series& s : c.series)
        for (std::size_t i = 0; i < s.x.size(); ++i)
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) return false;
    return true;
}

TEST(DirectionsWindow, TabsSwitchTheInputsTheUnitsAndThePlots) {
    ShownWindow s;
    QTabBar* tabs = s.selector()->tabs();
    ASSERT_EQ(tabs->count(), 6);
    EXPECT_TRUE(s.selector()->tabText(core::Direction::Y).contains(QStringLiteral("= x")));
    EXPECT_TRUE(s.selector()->tabText(core::Direction::Rx).contains(QStringLiteral("linear")));
    EXPECT_TRUE(s.w.inputPanel()->isRowShown(kKDyn));
    EXPECT_FALSE(s.w.inputPanel()->isRowShown("linear.k"));
    EXPECT_EQ(s.w.inputPanel()->row(kKDyn)->unit(), QStringLiteral("N/mm"));
    const std::vector<double> xForce = s.plot("plot:loops")->content().series.back().y;

    s.showTab(3);  // rx: linear, rotational
    EXPECT_EQ(s.w.presenter()->direction(), core::Direction::Rx);
    EXPECT_FALSE(s.w.inputPanel()->isRowShown(kKDyn));
    EXPECT_TRUE(s.w.inputPanel()->isRowShown("linear.k"));
    EXPECT_FALSE(s.w.inputPanel()->routineBox()->isVisibleTo(s.w.inputPanel()));
    ParameterRow* k = s.w.inputPanel()->row("linear.k");
    EXPECT_EQ(k->unit(), QStringLiteral("N\u00b7mm/deg"));
    EXPECT_TRUE(k->spinBox()->suffix().contains(QStringLiteral("N\u00b7mm/deg")));
    EXPECT_EQ(k->spinBox()->value(), 12000.0);
    EXPECT_TRUE(s.w.inputPanel()->row("linear.loss_angle_deg")->isUsed());
    EXPECT_FALSE(s.w.inputPanel()->row("linear.c")->isUsed());
    EXPECT_EQ(s.w.presenter()->latest()->units.displacement, "deg");
    const std::vector<double> rxForce = s.plot("plot:loops")->content().series.back().y;
    ASSERT_FALSE(rxForce.empty());
    EXPECT_NE(rxForce, xForce);
    // The rubber inputs show rotational units too on a rotational rubber direction.
    s.w.presenter()->setDirectionType(core::BushingType::Rubber);
    EXPECT_EQ(s.w.inputPanel()->row("calibration.amplitude")->unit(), QStringLiteral("deg"));
    EXPECT_EQ(s.w.inputPanel()->row("calibration.ffmax")->unit(), QStringLiteral("N\u00b7mm"));
    s.w.presenter()->undoStack()->undo();

    s.showTab(4);  // ry = rx: read only, with the way to the target
    EXPECT_TRUE(s.selector()->editTargetButton()->isVisibleTo(s.selector()));
    EXPECT_TRUE(s.selector()->independentButton()->isVisibleTo(s.selector()));
    EXPECT_FALSE(s.w.inputPanel()->row("linear.k")->spinBox()->isEnabled());
    s.selector()->editTargetButton()->click();
    EXPECT_EQ(s.w.presenter()->direction(), core::Direction::Rx);
    EXPECT_EQ(tabs->currentIndex(), 3);
}

TEST(DirectionsWindow, ModelRemoveAndTypeFromTheSelector) {
    ShownWindow s;
    s.showTab(5);  // rz
    s.selector()->removeButton()->click();
    EXPECT_EQ(s.w.presenter()->directionState(), DirectionState::NotModelled);
    EXPECT_TRUE(s.selector()->tabText(core::Direction::Rz).contains(QStringLiteral("\u2014")));
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    EXPECT_TRUE(s.selector()->modelButton()->isVisibleTo(s.selector()));
    EXPECT_FALSE(s.w.inputPanel()->isRowShown("linear.k"));
    EXPECT_TRUE(s.w.fieldExportAction()->isEnabled());  // the other directions still export
    {  // the image shows the plots' "not modelled" placeholders, no model curve
        const QImage png =
            savedAndReadBack(s.w.grab().toImage(), QStringLiteral("main_window_not_modelled.png"));
        ASSERT_EQ(png.size(), QSize(1400, 900));
        EXPECT_TRUE(showsThePlots(png, s.w));
    }
    s.selector()->modelButton()->click();
    EXPECT_EQ(s.w.presenter()->directionState(), DirectionState::Modelled);
    QComboBox* type = s.selector()->typeBox();
    type->setCurrentIndex(2);
    emit type->activated(2);  // hydro
    EXPECT_EQ(s.w.presenter()->rubber().type, core::BushingType::Hydro);
    EXPECT_TRUE(s.w.inputPanel()->isRowShown("hydro.peak_frequency_hz"));
    EXPECT_EQ(s.w.inputPanel()->row("hydro.k_static")->unit(), QStringLiteral("N\u00b7mm/deg"));
    EXPECT_EQ(s.w.presenter()->undoStack()->count(), 3);
}

// A hydro direction on screen: the loss-angle plot peaks at the input peak frequency and
// the peak is marked; the frequency axes span 0.1-100 Hz.
TEST(DirectionsWindow, HydroDirectionPlotsThePeakAndFrequencyAxesSpanTheDecades) {
    ShownWindow s;
    s.showTab(2);  // z
    s.w.presenter()->setDirectionType(core::BushingType::Hydro);
    s.w.presenter()->setValue("hydro.peak_frequency_hz", 10.0);
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    const PlotContent& phase = s.plot("plot:loss_angle")->content();
    ASSERT_GE(phase.series.size(), 2u);
    const Series& curve = phase.series.front();
    const auto peak = std::max_element(curve.y.begin(), curve.y.end()) - curve.y.begin();
    EXPECT_NEAR(curve.x[static_cast<std::size_t>(peak)], 10.0, 0.1);
    const Series& target = phase.series.back();
    ASSERT_EQ(target.x.size(), 1u);
    EXPECT_EQ(target.x.front(), 10.0);
    EXPECT_EQ(target.y.front(), 35.0);
    for (const char* name : {"plot:stiffness", "plot:loss_angle"}) {
        EXPECT_TRUE(allFinite(s.plot(name)->content())) << name;
        const auto [lo, hi] = s.plot(name)->xRange();
        EXPECT_GT(lo, 0.02) << name;  // at most the plot's margin below 0.03..0.1 Hz
        EXPECT_LE(lo, 0.1) << name;
        EXPECT_GE(hi, 100.0) << name;
        EXPECT_LT(hi, 130.0) << name;
    }
    const QImage png =
        savedAndReadBack(s.w.grab().toImage(), QStringLiteral("main_window_hydro.png"));
    ASSERT_EQ(png.size(), QSize(1400, 900));
    EXPECT_TRUE(showsThePlots(png, s.w));
}

// The validity findings of linear and hydro directions mark the rows they name.
TEST(DirectionsWindow, LinearAndHydroIssuesMarkTheirInputs) {
    ShownWindow s;
    s.showTab(3);  // rx linear
    s.w.presenter()->setValue("linear.k", -5.0);
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    EXPECT_EQ(s.w.inputPanel()->row("linear.k")->issue(), core::Severity::Error);
    EXPECT_FALSE(s.w.exportAllAction()->isEnabled());
    s.w.presenter()->undoStack()->undo();
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    EXPECT_FALSE(s.w.inputPanel()->row("linear.k")->issue().has_value());
    s.showTab(2);  // z -> hydro with a peak angle the stiffness ratio cannot reach
    s.w.presenter()->setDirectionType(core::BushingType::Hydro);
    s.w.presenter()->setValue("hydro.peak_loss_angle_deg", 2.0);
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    EXPECT_FALSE(s.w.presenter()->latest()->ok());
    EXPECT_TRUE(s.w.inputPanel()->row("hydro.peak_loss_angle_deg")->issue().has_value());
}

// Errors in a direction not shown block export (with the reason) and are listed; their
// entry leads to that direction.
TEST(DirectionsWindow, ErrorsOfOtherDirectionsBlockExportAndLeadThere) {
    ShownWindow s;
    s.showTab(2);                                                 // z
    s.w.presenter()->setValue("calibration.phase_dyn_deg", 3.0);  // below phi_qs
    s.w.presenter()->finishEdit();
    s.showTab(0);  // x: valid itself
    EXPECT_TRUE(s.w.presenter()->latest()->ok());
    ASSERT_FALSE(s.w.presenter()->otherDirectionIssues().empty());
    EXPECT_FALSE(s.w.fieldExportAction()->isEnabled());
    EXPECT_TRUE(s.w.fieldExportAction()->toolTip().contains(QStringLiteral("direction z")))
        << s.w.fieldExportAction()->toolTip().toStdString();
    EXPECT_TRUE(s.w.issueList()->summary().contains(QStringLiteral("other directions")));
    EXPECT_TRUE(s.w.issueList()->summary().contains(QStringLiteral("Valid model")));
    s.w.inputPanel()->focusInput("directions.z.calibration.phase_dyn_deg");
    EXPECT_EQ(s.w.presenter()->direction(), core::Direction::Z);
    s.w.presenter()->undoStack()->undo();
    s.showTab(0);
    EXPECT_TRUE(s.w.presenter()->otherDirectionIssues().empty());
    EXPECT_TRUE(s.w.fieldExportAction()->isEnabled());
}

TEST(DirectionsWindow, RotationalLinearScreenshot) {
    ShownWindow s;
    s.showTab(3);
    const QImage png =
        savedAndReadBack(s.w.grab().toImage(), QStringLiteral("main_window_rx_linear.png"));
    ASSERT_EQ(png.size(), QSize(1400, 900));
    EXPECT_TRUE(showsThePlots(png, s.w));
}

// Whatever is typed into a spin box (or set programmatically), no NaN or infinity reaches
// a plot or an export.
TEST(DirectionsWindow, NonFiniteAndExtremeValuesNeverReachAPlotOrAnExport) {
    ShownWindow s;
    const QStringList typed = {QStringLiteral("nan"),      QStringLiteral("inf"),
                               QStringLiteral("1e300"),    QStringLiteral("1e-300"),
                               QStringLiteral("0"),        QStringLiteral("-5"),
                               QStringLiteral("999999999")};
    const double set[] = {std::nan(""), INFINITY, -INFINITY, 1e300, 1e-300, 0.0, -5.0};
    const auto checkAll = [&](const std::string& what) {
        ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
        s.settle();
        for (PlotView* p : s.w.plotPanel()->plots())
            EXPECT_TRUE(allFinite(p->content())) << what << " in " << p->axes().title.toStdString();
        QString error;
        const QString field = s.w.presenter()->adamsFieldText({}, &error);
        EXPECT_FALSE(field.contains(QStringLiteral("nan"), Qt::CaseInsensitive)) << what;
        EXPECT_FALSE(field.contains(QStringLiteral("inf"), Qt::CaseInsensitive)) << what;
        const auto e = s.w.presenter()->latest();
        if (!e->ok()) {  // a validity message, not silence
            EXPECT_FALSE(e->calibration.issues.empty()) << what;
        }
    };
    for (const std::string key : {"calibration.k_dyn", "calibration.amplitude", "elastic.x2"}) {
        QDoubleSpinBox* spin = s.w.inputPanel()->row(key)->spinBox();
        for (const QString& t : typed) {
            spin->setFocus();
            spin->selectAll();
            QTest::keyClicks(spin, t);
            QTest::keyClick(spin, Qt::Key_Return);
            EXPECT_TRUE(std::isfinite(s.w.presenter()->value(key)));
            checkAll(key + " typed " + t.toStdString());
        }
        for (double v : set) {
            s.w.presenter()->setValue(key, v);
            s.w.presenter()->finishEdit();
            checkAll(key + " set to " + std::to_string(v));
        }
        s.w.presenter()->newDesign();
    }
}

// A burst of edits of one input (a slider drag without the press) ends as the last value
// everywhere: the design, the spin box, the evaluation shown, and one undo step. (How long
// the input side of one edit takes is reported by tests/bench/ui_bench.cpp.)
TEST(DirectionsWindow, ABurstOfEditsEndsAsTheLastValueAndOneUndoStep) {
    ShownWindow s;
    const int steps = s.w.presenter()->undoStack()->count();
    for (int i = 0; i < 200; ++i) s.w.presenter()->setValue(kKDyn, 1100.0 + i);
    s.w.presenter()->finishEdit();
    EXPECT_EQ(s.w.presenter()->value(kKDyn), 1299.0);
    EXPECT_EQ(s.w.inputPanel()->row(kKDyn)->spinBox()->value(), 1299.0);
    EXPECT_EQ(s.w.presenter()->undoStack()->count(), steps + 1);
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    EXPECT_EQ(s.w.presenter()->latest()->design.calibration.kDynNPerMm, 1299.0);
    const PlotContent& c = s.plot("plot:stiffness")->content();
    EXPECT_DOUBLE_EQ(c.series.back().y.back(), 1299.0);  // the K_dyn target marker
}

TEST(DirectionsWindow, PlatformStandardShortcuts) {
    MainWindow w;
    const QList<QAction*> actions = w.findChildren<QAction*>();
    for (QKeySequence::StandardKey key :
         {QKeySequence::New, QKeySequence::Open, QKeySequence::Save, QKeySequence::SaveAs,
          QKeySequence::Close, QKeySequence::Quit, QKeySequence::Undo, QKeySequence::Redo}) {
        const QList<QKeySequence> bindings = QKeySequence::keyBindings(key);
        if (bindings.isEmpty()) continue;  // none on this platform
        const bool found = std::any_of(actions.begin(), actions.end(), [&](const QAction* a) {
            return a->shortcuts() == bindings;
        });
        EXPECT_TRUE(found) << "no action has the bindings of standard key " << static_cast<int>(key)
                           << " (" << bindings.front().toString().toStdString() << ")";
    }
}

}  // namespace
}  // namespace bushing::ui
