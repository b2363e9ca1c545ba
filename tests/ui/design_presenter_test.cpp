#include "bushing/ui/design_presenter.hpp"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <cmath>
#include <memory>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/measured/synthetic.hpp"

#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::waitForEvaluation;

const std::string kKDyn = "calibration.k_dyn";
const std::string kPhiDyn = "calibration.phase_dyn_deg";

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
    const QString path = dir.filePath(name);
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return path;
}

TEST(DesignPresenter, StartsWithTheDefaultDesignEvaluated) {
    DesignPresenter p;
    EXPECT_EQ(p.direction(), core::Direction::X);
    EXPECT_FALSE(p.isModified());
    EXPECT_TRUE(p.filePath().isEmpty());
    ASSERT_TRUE(waitForEvaluation(p));
    ASSERT_TRUE(p.latest());
    EXPECT_TRUE(p.latest()->ok());
    EXPECT_EQ(p.lastValid(), p.latest());
}

TEST(DesignPresenter, AnEditChangesTheDesignAndIsReEvaluated) {
    DesignPresenter p;
    ASSERT_TRUE(waitForEvaluation(p));
    QSignalSpy changed(&p, &DesignPresenter::designChanged);
    p.setValue(kKDyn, 1250.0);
    EXPECT_EQ(p.rubber().calibration.kDynNPerMm, 1250.0);
    EXPECT_EQ(changed.count(), 1);
    EXPECT_TRUE(p.isModified());
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_EQ(p.latest()->design.calibration.kDynNPerMm, 1250.0);
    p.setValue(kKDyn, 1250.0);  // no change: no undo step, no signal
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(p.undoStack()->count(), 1);
}

// The measured data shown is window state: setting it re-evaluates (no undo step) and the
// evaluation carries the model at its tests and the deviation table; data of the design's
// own model deviates by ~0.
TEST(DesignPresenter, MeasuredDataIsEvaluatedWithTheDesign) {
    DesignPresenter p;
    ASSERT_TRUE(waitForEvaluation(p));
    core::SyntheticLoopSpec spec;
    spec.amplitudesMm = {0.5};
    spec.frequenciesHz = {15.0};
    spec.noise = 0.002;
    const auto data = std::make_shared<const core::MeasuredData>(
        core::importMeasured(core::synthesizeLoopCsv(p.rubber(), spec), "synthetic.csv"));
    p.setMeasuredData({data});
    EXPECT_TRUE(p.evaluationPending());
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_EQ(p.undoStack()->count(), 0);
    ASSERT_EQ(p.latest()->measured.size(), 1u);
    ASSERT_TRUE(p.latest()->deviation.has_value());
    ASSERT_EQ(p.latest()->deviation->rows.size(), 1u);
    EXPECT_LT(std::abs(p.latest()->deviation->rows[0].kDynDeviationPct), 1.0);
    // a stiffer design: the model's |K*| rises by the same 10 %, the data stays
    p.setValue(kKDyn, p.rubber().calibration.kDynNPerMm * 1.1);
    ASSERT_TRUE(waitForEvaluation(p));
    ASSERT_TRUE(p.latest()->deviation.has_value());
    EXPECT_NEAR(p.latest()->deviation->rows[0].kDynDeviationPct, 10.0, 1.0);
    p.setMeasuredData({});
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_TRUE(p.latest()->measured.empty());
    EXPECT_FALSE(p.latest()->deviation.has_value());
}

// Tiled-style merging: one slider drag (many values, one interaction) is one undo step.
TEST(DesignPresenter, ADragIsOneUndoStepAndUndoRestoresTheValue) {
    DesignPresenter p;
    const double before = p.value(kKDyn);
    for (int i = 1; i <= 30; ++i) p.setValue(kKDyn, before + 5.0 * i);
    p.finishEdit();
    EXPECT_EQ(p.undoStack()->count(), 1);
    p.setValue(kKDyn, 2000.0);  // a second interaction
    p.finishEdit();
    EXPECT_EQ(p.undoStack()->count(), 2);
    p.undoStack()->undo();
    EXPECT_EQ(p.value(kKDyn), before + 150.0);
    p.undoStack()->undo();
    EXPECT_EQ(p.value(kKDyn), before);
    EXPECT_FALSE(p.isModified());
    p.undoStack()->redo();
    EXPECT_EQ(p.value(kKDyn), before + 150.0);
}

TEST(DesignPresenter, EditsOfDifferentInputsAreSeparateSteps) {
    DesignPresenter p;
    p.setValue(kKDyn, 1200.0);
    p.setValue(kPhiDyn, 10.0);
    p.setValue(kKDyn, 1300.0);
    EXPECT_EQ(p.undoStack()->count(), 3);
}

TEST(DesignPresenter, DraggingBackToTheStartLeavesNoUndoStep) {
    DesignPresenter p;
    const double before = p.value(kKDyn);
    p.setValue(kKDyn, before + 10.0);
    p.setValue(kKDyn, before);
    p.finishEdit();
    EXPECT_EQ(p.undoStack()->count(), 0);
    EXPECT_FALSE(p.isModified());
}

TEST(DesignPresenter, RoutineAndNameAreUndoable) {
    DesignPresenter p;
    p.setRoutine(core::Routine::Kmax);
    EXPECT_EQ(p.rubber().routine, core::Routine::Kmax);
    p.setName(QStringLiteral("Rear trailing arm"));
    p.setName(QStringLiteral("Rear trailing arm bushing"));  // typing: merged
    EXPECT_EQ(p.design().name, "Rear trailing arm bushing");
    EXPECT_EQ(p.undoStack()->count(), 2);
    p.undoStack()->undo();
    EXPECT_EQ(p.design().name, core::defaultDesign().name);
    p.undoStack()->undo();
    EXPECT_EQ(p.rubber().routine, core::Routine::Exact);
}

TEST(DesignPresenter, ErrorStateKeepsTheLastValidEvaluation) {
    DesignPresenter p;
    ASSERT_TRUE(waitForEvaluation(p));
    const auto valid = p.latest();
    p.setValue(kPhiDyn, 3.0);  // below phi_qs = 4
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_FALSE(p.latest()->ok());
    EXPECT_EQ(p.lastValid(), valid);
}

TEST(DesignPresenter, SaveThenOpenRoundTripsTheDesign) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    DesignPresenter p;
    p.setValue(kKDyn, 1234.5);
    p.setRoutine(core::Routine::QsPhase);
    p.setName(QStringLiteral("Saved bushing"));
    const QString path = dir.filePath(QStringLiteral("saved.json"));
    QString error;
    ASSERT_TRUE(p.saveFile(path, &error)) << error.toStdString();
    EXPECT_FALSE(p.isModified());
    EXPECT_EQ(QFileInfo(p.filePath()), QFileInfo(path));
    // The file is the core's format: it loads with the core's reader.
    const core::Design loaded = core::loadDesign(path.toStdString());
    EXPECT_EQ(loaded.name, "Saved bushing");
    EXPECT_EQ(loaded.directions.at(core::Direction::X).calibration.kDynNPerMm, 1234.5);
    EXPECT_EQ(loaded.directions.at(core::Direction::X).routine, core::Routine::QsPhase);

    DesignPresenter q;
    ASSERT_TRUE(q.openFile(path, &error)) << error.toStdString();
    EXPECT_EQ(core::designToJson(q.design()), core::designToJson(p.design()));
    EXPECT_FALSE(q.isModified());
    EXPECT_EQ(q.undoStack()->count(), 0);
}

TEST(DesignPresenter, SavingIsAllOrNothing) {
    QTemporaryDir dir;
    DesignPresenter p;
    QString error;
    const QString missing = dir.filePath(QStringLiteral("no/such/dir/design.json"));
    EXPECT_FALSE(p.saveFile(missing, &error));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_FALSE(QFile::exists(missing));
    EXPECT_TRUE(p.filePath().isEmpty());
}

TEST(DesignPresenter, OpenReportsSyntaxErrorsWithLineAndColumnAndKeepsTheDesign) {
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("broken.json"),
                                   "{\n  \"format\": \"bushing-design\",\n  \"version\": 1,,\n}\n");
    DesignPresenter p;
    p.setValue(kKDyn, 1300.0);
    QString error;
    EXPECT_FALSE(p.openFile(path, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("broken.json"))) << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("broken.json:3:"))) << error.toStdString();  // line 3
    EXPECT_EQ(p.value(kKDyn), 1300.0);
    EXPECT_TRUE(p.isModified());
}

TEST(DesignPresenter, OpenReportsTheOffendingKey) {
    QTemporaryDir dir;
    std::string text = core::defaultDesignJson();
    const auto at = text.find("\"k_qs\": 900.0");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 13, "\"k_qs\": -900.0");
    const QString path =
        writeFile(dir, QStringLiteral("negative.json"), QByteArray::fromStdString(text));
    DesignPresenter p;
    QString error;
    EXPECT_FALSE(p.openFile(path, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("k_qs"))) << error.toStdString();
}

// The default design reduced to its x direction, as JSON text.
std::string xOnlyJson() {
    core::Design d = core::defaultDesign();
    d.sameAs.clear();
    d.directions = {{core::Direction::X, d.directions.at(core::Direction::X)}};
    return core::designToJson(d);
}

TEST(DesignPresenter, OpenEditsTheFirstDirectionWhenThereIsNoX) {
    QTemporaryDir dir;
    std::string text = xOnlyJson();
    text.replace(text.find("\"x\": {"), 6, "\"z\": {");
    const QString path = writeFile(dir, QStringLiteral("z.json"), QByteArray::fromStdString(text));
    DesignPresenter p;
    QString error;
    ASSERT_TRUE(p.openFile(path, &error)) << error.toStdString();
    EXPECT_EQ(p.direction(), core::Direction::Z);
    p.setValue(kKDyn, 1500.0);
    EXPECT_EQ(p.design().directions.at(core::Direction::Z).calibration.kDynNPerMm, 1500.0);
}

// Every direction is shown and edited in turn; the ones not shown survive a save unchanged.
TEST(DesignPresenter, EditsOneDirectionAndKeepsTheOthers) {
    QTemporaryDir dir;
    std::string text = xOnlyJson();
    const auto at = text.find("\"x\": {");
    ASSERT_NE(at, std::string::npos);
    text.replace(
        at, 6,
        "\"x\": {\"type\": \"linear\", \"linear\": {\"k\": 1500.0, \"c\": 0.5}},\n    \"y\": {");
    const QString path =
        writeFile(dir, QStringLiteral("mixed.json"), QByteArray::fromStdString(text));
    DesignPresenter p;
    QString error;
    ASSERT_TRUE(p.openFile(path, &error)) << error.toStdString();
    EXPECT_EQ(p.direction(), core::Direction::X);
    EXPECT_EQ(p.rubber().type, core::BushingType::Linear);
    p.setCurrentDirection(core::Direction::Y);
    p.setValue(kKDyn, 1200.0);
    const QString saved = dir.filePath(QStringLiteral("saved.json"));
    ASSERT_TRUE(p.saveFile(saved, &error)) << error.toStdString();
    const core::Design back = core::loadDesign(saved.toStdString());
    EXPECT_EQ(back.directions.at(core::Direction::X).type, core::BushingType::Linear);
    EXPECT_EQ(back.directions.at(core::Direction::X).linear.kNPerMm, 1500.0);
    EXPECT_EQ(back.directions.at(core::Direction::Y).calibration.kDynNPerMm, 1200.0);
}

TEST(DesignPresenter, OpensADesignWithOnlyALinearDirection) {
    QTemporaryDir dir;
    const QString path =
        writeFile(dir, QStringLiteral("linear.json"),
                  "{\"format\": \"bushing-design\", \"version\": 1, \"directions\": "
                  "{\"x\": {\"type\": \"linear\", \"linear\": {\"k\": 1000.0, \"c\": 1.0}}}}");
    DesignPresenter p;
    QString error;
    ASSERT_TRUE(p.openFile(path, &error)) << error.toStdString();
    EXPECT_EQ(p.direction(), core::Direction::X);
    EXPECT_EQ(p.value("linear.k"), 1000.0);
    ASSERT_TRUE(waitForEvaluation(p));
    EXPECT_TRUE(p.latest()->ok());
    EXPECT_FALSE(p.latest()->loops.empty());
}

TEST(DesignPresenter, NewResetsToTheDefaults) {
    DesignPresenter p;
    p.setValue(kKDyn, 1500.0);
    p.newDesign();
    EXPECT_EQ(core::designToJson(p.design()), core::designToJson(core::defaultDesign()));
    EXPECT_FALSE(p.isModified());
    EXPECT_EQ(p.undoStack()->count(), 0);
}

}  // namespace
}  // namespace bushing::ui
