// The input table (inputs.hpp) drives the design-file reader and writer, the range checks
// and the fit: each row is checked here against an independent statement of which field a
// key names, and against what the reader, the writer and validate() do with it.
#include "bushing/core/design/inputs.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <limits>
#include <map>
#include <set>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/design/validity.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

// Written independently of the table: which field each file key must land in.
const std::map<std::string, std::function<double(const DirectionDesign&)>> kExpectedField = {
    {"calibration.frequency_hz",
     [](const DirectionDesign& d) { return d.calibration.frequencyHz; }},
    {"calibration.qs_frequency_hz",
     [](const DirectionDesign& d) { return d.calibration.qsFrequencyHz; }},
    {"calibration.amplitude", [](const DirectionDesign& d) { return d.calibration.amplitudeMm; }},
    {"calibration.k_qs", [](const DirectionDesign& d) { return d.calibration.kQsNPerMm; }},
    {"calibration.phase_qs_deg", [](const DirectionDesign& d) { return d.calibration.phaseQsDeg; }},
    {"calibration.k_dyn", [](const DirectionDesign& d) { return d.calibration.kDynNPerMm; }},
    {"calibration.phase_dyn_deg",
     [](const DirectionDesign& d) { return d.calibration.phaseDynDeg; }},
    {"calibration.ffmax", [](const DirectionDesign& d) { return d.calibration.ffmaxN; }},
    {"calibration.kmax_friction",
     [](const DirectionDesign& d) { return d.calibration.kmaxFrictionNPerMm; }},
    {"elastic.k", [](const DirectionDesign& d) { return d.elastic.kNPerMm; }},
    {"elastic.x1", [](const DirectionDesign& d) { return d.elastic.x1Mm; }},
    {"elastic.x2", [](const DirectionDesign& d) { return d.elastic.x2Mm; }},
    {"elastic.c1", [](const DirectionDesign& d) { return d.elastic.c1NPerMm3; }},
    {"elastic.c2", [](const DirectionDesign& d) { return d.elastic.c2NPerMm3; }},
    {"elastic.kmax", [](const DirectionDesign& d) { return d.elastic.kmaxNPerMm; }},
    {"elastic.x1_neg", [](const DirectionDesign& d) { return d.elastic.x1NegMm; }},
    {"elastic.x2_neg", [](const DirectionDesign& d) { return d.elastic.x2NegMm; }},
    {"elastic.c1_neg", [](const DirectionDesign& d) { return d.elastic.c1NegNPerMm3; }},
    {"elastic.c2_neg", [](const DirectionDesign& d) { return d.elastic.c2NegNPerMm3; }},
    {"elastic.kmax_neg", [](const DirectionDesign& d) { return d.elastic.kmaxNegNPerMm; }},
    {"elastic.scale_pos", [](const DirectionDesign& d) { return d.elastic.scalePos; }},
    {"elastic.scale_neg", [](const DirectionDesign& d) { return d.elastic.scaleNeg; }},
    {"viscous.branches", [](const DirectionDesign& d) { return double(d.viscousBranches); }},
    {"linear.k", [](const DirectionDesign& d) { return d.linear.kNPerMm; }},
    {"linear.c", [](const DirectionDesign& d) { return d.linear.cNsPerMm; }},
    {"linear.loss_angle_deg", [](const DirectionDesign& d) { return d.linear.lossAngleDeg; }},
    {"linear.frequency_hz", [](const DirectionDesign& d) { return d.linear.frequencyHz; }},
    {"hydro.k_static", [](const DirectionDesign& d) { return d.hydro.kStaticNPerMm; }},
    {"hydro.peak_frequency_hz", [](const DirectionDesign& d) { return d.hydro.peakFrequencyHz; }},
    {"hydro.peak_loss_angle_deg",
     [](const DirectionDesign& d) { return d.hydro.peakLossAngleDeg; }},
    {"hydro.k_high", [](const DirectionDesign& d) { return d.hydro.kHighNPerMm; }},
};

// A value inside the input's range that differs from its default.
double otherValue(const InputDef& in) {
    const double d = in.defaultValue();
    const double v = in.range.integer ? d + 3.0 : d * 0.9 + 0.05;
    EXPECT_TRUE(in.range.contains(v)) << in.key;
    return v;
}

// A design file with one direction x of `in`'s type, the block holding `value` for `in`.
std::string fileWith(const InputDef& in, const std::string& value) {
    const std::string block(in.block()), name(in.fileName());
    std::string dir = "\"" + block + "\": {\"" + name + "\": " + value;
    if (in.type == BushingType::Linear) {
        // the damping is given as c, or as a loss angle with its frequency
        if (name == "k") dir += ", \"c\": 0.5";
        if (name == "loss_angle_deg") dir += ", \"frequency_hz\": 15";
        if (name == "frequency_hz") dir += ", \"loss_angle_deg\": 5";
    }
    // the elastic curve's kind that reads the input (version 2 files)
    const bool table = elasticKindReads(ElasticKind::Table, in.key);
    const bool asymmetric =
        !table && in.block() == "elastic" && !elasticKindReads(ElasticKind::Polynomial, in.key);
    if (table) dir += R"(, "kind": "table", "table": [[-2, -1500], [0, 0], [2, 1500]])";
    if (asymmetric) dir += R"(, "kind": "polynomial-asymmetric")";
    dir += "}";
    if (in.type != BushingType::Rubber)
        dir = "\"type\": \"" + std::string(bushingTypeName(in.type)) + "\", " + dir;
    return R"({"format": "bushing-design", "version": )" +
           std::string(table || asymmetric ? "2" : "1") + R"(, "directions": {"x": {)" + dir +
           "}}}";
}

// The value as a design file writes it (counts as integers).
std::string json(const InputDef& in, double v) {
    return in.range.integer ? std::to_string(static_cast<long long>(v)) : nlohmann::json(v).dump();
}

std::string readError(const std::string& text) {
    try {
        parseDesign(text, "t.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

}  // namespace

TEST(InputTable, EveryRowIsKnownAndEachKeyOnce) {
    std::set<std::string> keys;
    for (const InputDef& in : designInputs()) {
        EXPECT_TRUE(keys.insert(std::string(in.key)).second) << "duplicate " << in.key;
        EXPECT_TRUE(kExpectedField.count(std::string(in.key))) << in.key;
        EXPECT_NE(in.field == nullptr, in.count == nullptr) << in.key;
        EXPECT_FALSE(in.symbol.empty()) << in.key;
        EXPECT_FALSE(in.name.empty()) << in.key;
        EXPECT_EQ(findInput(in.key), &in);
    }
    EXPECT_EQ(keys.size(), kExpectedField.size());
    EXPECT_EQ(findInput("calibration.nonsense"), nullptr);
    for (Routine r : allRoutines())
        for (const std::string& k : routineInputs(r)) EXPECT_TRUE(findInput(k)) << k;
}

// What the designer's spin box accepts, the file reader accepts: [editMin, editMax] lies
// in the range, and so do the default and the slider's usual span.
TEST(InputTable, EditSpanAndDefaultLieInTheRange) {
    for (const InputDef& in : designInputs()) {
        EXPECT_TRUE(in.range.contains(in.editMin)) << in.key << " " << in.editMin;
        EXPECT_TRUE(in.range.contains(in.editMax)) << in.key << " " << in.editMax;
        EXPECT_TRUE(in.range.contains(in.defaultValue())) << in.key;
        EXPECT_LE(in.editMin, in.typicalMin) << in.key;
        EXPECT_GE(in.editMax, in.typicalMax) << in.key;
        EXPECT_LT(in.typicalMin, in.typicalMax) << in.key;
        if (in.logScale) {
            EXPECT_GT(in.typicalMin, 0.0) << in.key;
        }
    }
}

// The file key lands in the field it names (checked against kExpectedField, not the
// table), nothing else changes, and the writer writes it back under the same key.
TEST(InputTable, FileKeyLandsInItsFieldAndIsWrittenBack) {
    for (const InputDef& in : designInputs()) {
        const double v = otherValue(in);
        const Design d = parseDesign(fileWith(in, json(in, v)), "t.json");
        const DirectionDesign& x = d.directions.at(Direction::X);
        EXPECT_EQ(kExpectedField.at(std::string(in.key))(x), v) << in.key;
        const DirectionDesign fresh{};
        for (const auto& [key, read] : kExpectedField) {
            if (key == in.key) continue;
            // the linear rows given with it in fileWith
            if (in.type == BushingType::Linear && key.rfind("linear.", 0) == 0) continue;
            EXPECT_EQ(read(x), read(fresh)) << in.key << " also changed " << key;
        }
        const auto j = nlohmann::json::parse(designToJson(d));
        const auto& block = j["directions"]["x"][std::string(in.block())];
        ASSERT_TRUE(block.contains(std::string(in.fileName()))) << in.key;
        EXPECT_EQ(block[std::string(in.fileName())].get<double>(), v) << in.key;
    }
}

// Out of range: the reader refuses the file naming the key path, and validate() refuses
// the same value set in memory (the designer, a fit) naming the key.
TEST(InputTable, OutOfRangeIsRefusedByTheReaderAndByValidate) {
    for (const InputDef& in : designInputs()) {
        std::vector<double> bad = {in.range.min - 1.0};
        if (std::isfinite(in.range.max)) bad.push_back(in.range.max + 1.0);
        if (!in.range.minIncluded) bad.push_back(in.range.min);
        for (double v : bad) {
            const std::string err = readError(fileWith(in, json(in, v)));
            EXPECT_NE(err.find("directions.x." + std::string(in.key)), std::string::npos)
                << in.key << " = " << v << ": " << err;
            DirectionDesign d;
            d.type = in.type;
            if (in.key == "linear.loss_angle_deg" || in.key == "linear.frequency_hz")
                d.linear.byLossAngle = true;
            if (elasticKindReads(ElasticKind::Table, in.key)) {
                d.elastic.kind = ElasticKind::Table;
                d.elastic.table = {{-2.0, -1500.0}, {0.0, 0.0}, {2.0, 1500.0}};
            } else if (in.block() == "elastic" &&
                       !elasticKindReads(ElasticKind::Polynomial, in.key)) {
                d.elastic.kind = ElasticKind::PolynomialAsymmetric;
            }
            for (Routine r : allRoutines())  // one that reads the input
                if (!inputUsed(d, in.key)) d.routine = r;
            in.set(d, v);
            const auto issues = validate(d);
            bool named = false;
            for (const Issue& i : issues)
                named = named || (i.severity == Severity::Error && !i.inputs.empty() &&
                                  i.inputs.front() == in.key);
            EXPECT_TRUE(named) << in.key << " = " << v;
            EXPECT_FALSE(calibrate(d).ok()) << in.key << " = " << v;
        }
    }
}

// The one right answer where copies had drifted: the hydro peak loss angle's range is the
// one the hydro calibration solves, (0, 85) deg (the reader used to accept up to 90), and
// a single Maxwell branch is refused everywhere (the par-list reader accepted 1).
TEST(InputTable, DriftedRangesHaveOneAnswer) {
    const InputDef* peak = findInput("hydro.peak_loss_angle_deg");
    ASSERT_TRUE(peak);
    EXPECT_NE(readError(fileWith(*peak, "87")).find("hydro.peak_loss_angle_deg"),
              std::string::npos);
    EXPECT_EQ(readError(fileWith(*peak, "60")), "");
    const InputDef* branches = findInput("viscous.branches");
    ASSERT_TRUE(branches);
    EXPECT_FALSE(branches->range.contains(1.0));
    EXPECT_TRUE(branches->range.contains(2.0));
    EXPECT_TRUE(branches->range.contains(40.0));
    EXPECT_FALSE(branches->range.contains(41.0));
    EXPECT_FALSE(branches->range.contains(16.5));
    EXPECT_NE(readError(fileWith(*branches, "16.5")).find("must be an integer"), std::string::npos);
}

TEST(InputTable, DesignInputIsTheNumberTheKeyNames) {
    DirectionDesign d;
    for (const InputDef& in : designInputs()) {
        double* p = designInput(d, in.key);
        if (in.count) {
            EXPECT_EQ(p, nullptr) << in.key;
            continue;
        }
        ASSERT_NE(p, nullptr) << in.key;
        *p = 123.25;
        EXPECT_EQ(kExpectedField.at(std::string(in.key))(d), 123.25) << in.key;
    }
    EXPECT_EQ(designInput(d, "nonsense"), nullptr);
}

TEST(InputTable, CountsAreRoundedAndUnroundableValuesIgnored) {
    const InputDef& b = *findInput("viscous.branches");
    DirectionDesign d;
    b.set(d, 11.6);
    EXPECT_EQ(d.viscousBranches, 12);
    b.set(d, std::numeric_limits<double>::quiet_NaN());
    EXPECT_EQ(d.viscousBranches, 12);
    b.set(d, 1e300);
    EXPECT_EQ(d.viscousBranches, 12);
}

TEST(InputTable, InputUsedFollowsTypeRoutineAndDampingForm) {
    DirectionDesign d;
    d.routine = Routine::Kmax;
    EXPECT_TRUE(inputUsed(d, "calibration.ffmax"));
    EXPECT_FALSE(inputUsed(d, "calibration.k_qs"));
    EXPECT_TRUE(inputUsed(d, "viscous.branches"));
    EXPECT_FALSE(inputUsed(d, "linear.k"));
    d.type = BushingType::Linear;
    EXPECT_FALSE(inputUsed(d, "calibration.k_dyn"));
    EXPECT_TRUE(inputUsed(d, "linear.c"));
    EXPECT_FALSE(inputUsed(d, "linear.frequency_hz"));
    d.linear.byLossAngle = true;
    EXPECT_FALSE(inputUsed(d, "linear.c"));
    EXPECT_TRUE(inputUsed(d, "linear.loss_angle_deg"));
    d.type = BushingType::Hydro;
    EXPECT_TRUE(inputUsed(d, "hydro.k_high"));
    EXPECT_FALSE(inputUsed(d, "viscous.branches"));
}

TEST(Directions, NamesRotationAndUnitLabels) {
    // the design file's keys, in file order, and which of them turn
    const struct {
        const char* name;
        Direction direction;
        bool rotational;
    } names[] = {{"x", Direction::X, false},  {"y", Direction::Y, false},
                 {"z", Direction::Z, false},  {"rx", Direction::Rx, true},
                 {"ry", Direction::Ry, true}, {"rz", Direction::Rz, true}};
    ASSERT_EQ(std::size(names), kAllDirections.size());
    for (std::size_t i = 0; i < kAllDirections.size(); ++i) {
        EXPECT_EQ(kAllDirections[i], names[i].direction);
        EXPECT_STREQ(directionName(names[i].direction), names[i].name);
        EXPECT_EQ(directionFromName(names[i].name), names[i].direction);
        EXPECT_EQ(directionIndex(names[i].direction), static_cast<int>(i));
        EXPECT_EQ(isRotational(names[i].direction), names[i].rotational) << names[i].name;
    }
    for (const char* notADirection : {"rq", "r", "", "X", " x"})
        EXPECT_FALSE(directionFromName(notADirection)) << notADirection;
    struct Row {
        UnitKind kind;
        const char *translational, *rotational, *rotationalUnicode;
    };
    const Row rows[] = {
        {UnitKind::None, "", "", ""},
        {UnitKind::Frequency, "Hz", "Hz", "Hz"},
        {UnitKind::Angle, "deg", "deg", "deg"},
        {UnitKind::Length, "mm", "deg", "deg"},
        {UnitKind::Force, "N", "N*mm", "N\u00b7mm"},
        {UnitKind::Stiffness, "N/mm", "N*mm/deg", "N\u00b7mm/deg"},
        {UnitKind::Cubic, "N/mm^3", "N*mm/deg^3", "N\u00b7mm/deg\u00b3"},
        {UnitKind::Damping, "N*s/mm", "N*mm*s/deg", "N\u00b7mm\u00b7s/deg"},
    };
    for (const Row& r : rows) {
        EXPECT_EQ(unitLabel(r.kind, false), r.translational);
        EXPECT_EQ(unitLabel(r.kind, true), r.rotational);
        EXPECT_EQ(unitLabel(r.kind, true, UnitText::Unicode), r.rotationalUnicode);
    }
    EXPECT_EQ(directionUnits(Direction::Ry).stiffness, "N*mm/deg");
    EXPECT_EQ(directionUnits(Direction::Y).stiffness, "N/mm");
    EXPECT_EQ(directionUnits(Direction::Rz).force, "N*mm");
    EXPECT_EQ(directionUnitsFor(true).displacement, "deg");
    // the plots' axis titles are built from the same labels
    const AxisTitles t = axisTitles(false), r = axisTitles(true), defaults{};
    EXPECT_EQ(t.displacement, defaults.displacement);
    EXPECT_EQ(t.deflection, defaults.deflection);
    EXPECT_EQ(t.force, defaults.force);
    EXPECT_EQ(t.stiffness, defaults.stiffness);
    EXPECT_EQ(t.amplitude, defaults.amplitude);
    EXPECT_EQ(t.displacementUnit, "mm");
    EXPECT_EQ(r.displacement, "Rotation \u03b8 [deg]");
    EXPECT_EQ(r.deflection, "Rotation \u03b8 [deg]");
    EXPECT_EQ(r.force, "Torque T [N\u00b7mm]");
    EXPECT_EQ(r.stiffness, "|K*| [N\u00b7mm/deg]");
    EXPECT_EQ(r.amplitude, "Amplitude \u03b8\u2080 [deg]");
}
