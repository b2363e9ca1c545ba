#include "bushing/ui/input_catalog.hpp"

#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>

#include <cmath>
#include <set>
#include <utility>

#include "bushing/core/design/design.hpp"

namespace bushing::ui {
namespace {

TEST(InputCatalog, CoversEveryInputOfEveryRoutine) {
    for (core::Routine r : core::allRoutines())
        for (const std::string& key : core::routineInputs(r))
            EXPECT_NE(findInput(key), nullptr) << key << " has no editor";
    EXPECT_NE(findInput("viscous.branches"), nullptr);
    EXPECT_EQ(findInput("calibration.nonsense"), nullptr);
}

TEST(InputCatalog, KeysAreUniqueAndRangesSane) {
    std::set<std::string> keys;
    for (const InputSpec& s : inputCatalog()) {
        EXPECT_TRUE(keys.insert(s.key).second) << s.key;
        EXPECT_LT(s.sliderMin, s.sliderMax) << s.key;
        EXPECT_LE(s.editMin, s.sliderMin) << s.key;
        EXPECT_GE(s.editMax, s.sliderMax) << s.key;
        if (s.logSlider) {
            EXPECT_GT(s.sliderMin, 0.0) << s.key;
        }
        EXPECT_FALSE(s.symbolPlain.isEmpty()) << s.key;
    }
}

// Every default value lies inside the spin-box range (it would be clamped otherwise) and
// setInputValue writes exactly the field inputValue reads.
TEST(InputCatalog, ReadWriteRoundTripOnTheDefaultDesign) {
    const core::DirectionDesign base = core::defaultDesign().directions.at(core::Direction::X);
    for (const InputSpec& s : inputCatalog()) {
        const double v = inputValue(base, s.key);
        ASSERT_TRUE(std::isfinite(v)) << s.key;
        EXPECT_GE(v, s.editMin) << s.key;
        EXPECT_LE(v, s.editMax) << s.key;
        core::DirectionDesign d = base;
        const double changed = s.decimals == 0 ? v + 1.0 : v * 1.25 + 0.5;
        setInputValue(d, s.key, changed);
        EXPECT_DOUBLE_EQ(inputValue(d, s.key), changed) << s.key;
        for (const InputSpec& other : inputCatalog()) {  // nothing else moved
            if (other.key == s.key) continue;
            EXPECT_DOUBLE_EQ(inputValue(d, other.key), inputValue(base, other.key))
                << s.key << " changed " << other.key;
        }
    }
}

// What the catalogue writes for a key is what the design file holds at that key path
// (read here with Qt's JSON parser, not the core's reader): a key mapped to the wrong
// field by both inputValue and setInputValue would pass the round trip above, not this.
TEST(InputCatalog, EveryKeyIsTheDesignFilesKeyPath) {
    for (const InputSpec& s : inputCatalog()) {
        core::Design d = core::defaultDesign();
        core::DirectionDesign& x = d.directions.at(core::Direction::X);
        x.type = s.type;  // the block of the input's type is written
        x.linear.byLossAngle = s.key != "linear.c";
        // the elastic curve's kind that reads the key (a polynomial curve writes its own)
        if (core::elasticKindReads(core::ElasticKind::Table, s.key))
            x.elastic.kind = core::ElasticKind::Table;
        else if (s.key.starts_with("elastic.") &&
                 !core::elasticKindReads(core::ElasticKind::Polynomial, s.key))
            x.elastic.kind = core::ElasticKind::PolynomialAsymmetric;
        const double v = inputValue(x, s.key);
        const double changed = s.decimals == 0 ? std::round(v) + 1.0 : v * 1.25 + 0.5;
        setInputValue(x, s.key, changed);
        QJsonParseError error;
        const QJsonDocument doc =
            QJsonDocument::fromJson(QByteArray::fromStdString(core::designToJson(d)), &error);
        ASSERT_FALSE(doc.isNull()) << error.errorString().toStdString();
        QJsonValue node =
            doc.object().value(QStringLiteral("directions")).toObject().value(QStringLiteral("x"));
        for (const QString& part : QString::fromStdString(s.key).split(QLatin1Char('.')))
            node = node.toObject().value(part);
        ASSERT_TRUE(node.isDouble()) << s.key << " is not a number at its key path";
        EXPECT_DOUBLE_EQ(node.toDouble(), changed) << s.key;
    }
}

// Spin-box limits follow the design file: a design edited anywhere inside them saves and
// loads again.
TEST(InputCatalog, EditLimitsAreAcceptedByTheDesignFile) {
    for (const InputSpec& s : inputCatalog()) {
        for (double v : {s.editMin, s.editMax}) {
            core::Design d = core::defaultDesign();
            core::DirectionDesign& x = d.directions.at(core::Direction::X);
            x.type = s.type;  // the block of the input's type is written
            x.linear.byLossAngle = s.key != "linear.c";
            setInputValue(x, s.key, v);
            EXPECT_NO_THROW(core::parseDesign(core::designToJson(d), "edited"))
                << s.key << " = " << v;
        }
    }
}

TEST(InputCatalog, RoutineUsesFollowsTheCore) {
    EXPECT_TRUE(routineUses(core::Routine::Exact, "calibration.phase_qs_deg"));
    EXPECT_FALSE(routineUses(core::Routine::Exact, "calibration.ffmax"));
    EXPECT_FALSE(routineUses(core::Routine::Kmax, "calibration.k_qs"));
    EXPECT_TRUE(routineUses(core::Routine::Kmax, "calibration.kmax_friction"));
    EXPECT_FALSE(routineUses(core::Routine::Original, "calibration.phase_qs_deg"));
    for (core::Routine r : core::allRoutines()) EXPECT_TRUE(routineUses(r, "viscous.branches"));
}

// Issue 6: the linear inputs (k, and c or loss angle + frequency, as core LinearInputs) and
// the hydro inputs (core HydroInputs) have editors, with units, ranges and tooltips.
TEST(InputCatalog, CoversTheLinearAndHydroInputs) {
    const std::pair<const char*, core::BushingType> keys[] = {
        {"linear.k", core::BushingType::Linear},
        {"linear.c", core::BushingType::Linear},
        {"linear.loss_angle_deg", core::BushingType::Linear},
        {"linear.frequency_hz", core::BushingType::Linear},
        {"hydro.k_static", core::BushingType::Hydro},
        {"hydro.peak_frequency_hz", core::BushingType::Hydro},
        {"hydro.peak_loss_angle_deg", core::BushingType::Hydro},
        {"hydro.k_high", core::BushingType::Hydro},
    };
    for (const auto& [key, type] : keys) {
        const InputSpec* s = findInput(key);
        ASSERT_NE(s, nullptr) << key;
        EXPECT_EQ(s->type, type) << key;
        EXPECT_GT(s->description.size(), 40) << key;
        EXPECT_FALSE(s->unit.isEmpty()) << key;
    }
    // Every default of the design file lies inside the spin-box range.
    for (const auto& [direction, d] : core::modelledDirections(core::defaultDesign()))
        for (const InputSpec& s : inputCatalog())
            if (s.type == d.type && inputUsed(d, s.key)) {
                const char* name = core::directionName(direction);
                EXPECT_GE(inputValue(d, s.key), s.editMin) << name << " " << s.key;
                EXPECT_LE(inputValue(d, s.key), s.editMax) << name << " " << s.key;
            }
}

TEST(InputCatalog, InputUsedFollowsTheTypeAndTheDampingForm) {
    core::DirectionDesign d;
    EXPECT_TRUE(inputUsed(d, "calibration.k_dyn"));
    EXPECT_FALSE(inputUsed(d, "linear.k"));
    d.type = core::BushingType::Linear;
    EXPECT_FALSE(inputUsed(d, "calibration.k_dyn"));
    EXPECT_TRUE(inputUsed(d, "linear.k"));
    EXPECT_TRUE(inputUsed(d, "linear.c"));
    EXPECT_FALSE(inputUsed(d, "linear.loss_angle_deg"));
    d.linear.byLossAngle = true;
    EXPECT_FALSE(inputUsed(d, "linear.c"));
    EXPECT_TRUE(inputUsed(d, "linear.frequency_hz"));
    d.type = core::BushingType::Hydro;
    EXPECT_TRUE(inputUsed(d, "hydro.k_high"));
    EXPECT_FALSE(inputUsed(d, "linear.k"));
    EXPECT_FALSE(inputUsed(d, "viscous.branches"));
}

// Rotational directions: lengths in deg, forces in N*mm; angles and frequencies unchanged.
TEST(InputCatalog, RotationalUnits) {
    const auto unit = [](const char* key, bool rotational) {
        return inputUnit(*findInput(key), rotational);
    };
    EXPECT_EQ(unit("calibration.k_dyn", false), QStringLiteral("N/mm"));
    EXPECT_EQ(unit("calibration.k_dyn", true), QStringLiteral("N\u00b7mm/deg"));
    EXPECT_EQ(unit("calibration.amplitude", true), QStringLiteral("deg"));
    EXPECT_EQ(unit("calibration.ffmax", true), QStringLiteral("N\u00b7mm"));
    EXPECT_EQ(unit("elastic.c1", true), QStringLiteral("N\u00b7mm/deg\u00b3"));
    EXPECT_EQ(unit("linear.c", true), QStringLiteral("N\u00b7mm\u00b7s/deg"));
    EXPECT_EQ(unit("calibration.phase_dyn_deg", true), QStringLiteral("deg"));
    EXPECT_EQ(unit("hydro.peak_frequency_hz", true), QStringLiteral("Hz"));
    EXPECT_TRUE(unit("viscous.branches", true).isEmpty());
    for (const InputSpec& s : inputCatalog())  // translational units are the spec's own
        EXPECT_EQ(inputUnit(s, false), s.unit) << s.key;
}

TEST(InputCatalog, BranchCountIsWrittenAsAnInteger) {
    core::DirectionDesign d;
    setInputValue(d, "viscous.branches", 11.6);
    EXPECT_EQ(d.viscousBranches, 12);
}

}  // namespace
}  // namespace bushing::ui
