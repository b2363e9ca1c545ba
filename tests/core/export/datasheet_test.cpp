// What the datasheet says (core/datasheet.hpp), before the UI lays it out: the inputs of
// every direction with the digits their quantity deserves (the sliders' rounding), the
// findings in their direction's units, the plotted direction, the deviation table, the
// derived parameters as `bushing-cli calibrate` prints them and the FIELD statements as
// the adams-field export writes them. The pages themselves: tests/ui/datasheet_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/export/datasheet.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/support/display_number.hpp"
#include "bushing/core/support/errors.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

const char* kIssued = "2026-12-18T22:50:00Z";

DatasheetOptions dated() {
    DatasheetOptions o;
    o.issued = kIssued;
    return o;
}

const DatasheetDirection* directionOf(const DatasheetContent& c, Direction d) {
    for (const DatasheetDirection& x : c.directions)
        if (x.direction == d) return &x;
    return nullptr;
}

std::string valueOf(const DatasheetDirection& d, const std::string& symbolHtml) {
    for (const DatasheetInput& in : d.inputs)
        if (in.symbolHtml == symbolHtml) return in.value;
    return "(none)";
}

TEST(Datasheet, DefaultDesignSaysTheFacts) {
    const Design d = defaultDesign();
    const DatasheetOptions o = dated();
    const DatasheetContent c = datasheetContent(d, o);
    EXPECT_EQ(c.title, d.name);
    EXPECT_NE(c.subtitle.find(kIssued), std::string::npos);
    // x = y, z, rx = ry, rz: the directions with inputs of their own
    ASSERT_EQ(c.directions.size(), 4u);
    EXPECT_EQ(c.directions[0].members, "x = y");
    EXPECT_EQ(c.directions[0].type, "rubber, routine exact");
    EXPECT_EQ(valueOf(c.directions[0], "K<sub>qs</sub>"), "900");
    EXPECT_EQ(valueOf(*directionOf(c, Direction::Z), "K<sub>qs</sub>"), "380");
    const DatasheetDirection* rx = directionOf(c, Direction::Rx);
    ASSERT_NE(rx, nullptr);
    EXPECT_EQ(valueOf(*rx, "k"), "12000");
    EXPECT_EQ(rx->inputs.front().unit, "N\u00b7mm/deg");
    EXPECT_TRUE(c.findings.empty());
    EXPECT_EQ(c.plotsHeading, "Plots of direction x = y, rubber, routine exact");
    EXPECT_TRUE(c.evaluation.ok());
    EXPECT_TRUE(c.deviationHeading.empty());
    FieldExportOptions fo = o.field;
    fo.timestamp = kIssued;
    EXPECT_EQ(c.fieldText, exportFieldStatements(d, fo));
    EXPECT_TRUE(c.fieldMessage.empty());
    EXPECT_NE(c.footer.find(d.name), std::string::npos);
}

// Issue 25 item 3: a fitted design's inputs read as the designer's sliders round them,
// never with 17 digits.
TEST(Datasheet, InputsHaveTheDigitsTheirQuantityDeserves) {
    DirectionDesign x = test::defaultRubber();
    x.calibration.qsFrequencyHz = 0.011993139923963492;
    x.calibration.kQsNPerMm = 4008.7753105309307;
    x.calibration.kDynNPerMm = 4608.123456789;
    x.elastic.x1Mm = 1.23456789;
    const DatasheetContent c = datasheetContent(test::designWith(x), dated());
    const DatasheetDirection& d = c.directions.front();
    EXPECT_EQ(valueOf(d, "f<sub>qs</sub>"), "0.01199");
    EXPECT_EQ(valueOf(d, "K<sub>qs</sub>"), "4009");
    EXPECT_EQ(valueOf(d, "K<sub>dyn</sub>"), "4608");
    EXPECT_EQ(valueOf(d, "x<sub>1</sub>"), "1.235");
    for (const DatasheetInput& in : d.inputs) EXPECT_LE(in.value.size(), 7u) << in.value;
}

TEST(DisplayNumber, RoundsAsTheSlidersDo) {
    EXPECT_EQ(displayNumber(0.011993139923963492, 6), "0.01199");
    EXPECT_EQ(displayNumber(4008.7753105309307, 6), "4009");
    EXPECT_EQ(displayNumber(12000.0, 6), "12000");
    EXPECT_EQ(displayNumber(123456.7, 6), "123500");
    EXPECT_EQ(displayNumber(2.5, 6), "2.5");
    EXPECT_EQ(displayNumber(-0.5, 6), "-0.5");
    EXPECT_EQ(displayNumber(0.0, 6), "0");
    EXPECT_EQ(displayNumber(0.031234, 4), "0.0312");  // the decimals limit
    EXPECT_EQ(displayNumber(1096.478, 1), "1096");
    EXPECT_EQ(displayNumber(-0.00001, 2), "0");
    EXPECT_DOUBLE_EQ(roundForDisplay(1096.478, 1), 1096.0);
    EXPECT_DOUBLE_EQ(roundForDisplay(0.031234, 6), 0.03123);
}

TEST(Datasheet, RotationalDirectionIsPlottedInItsUnits) {
    Design d = test::designWith(test::defaultRubber());
    d.name = "Strut mount (torsion)";
    d.directions[Direction::Rz] = test::defaultRubber();
    DatasheetOptions o = dated();
    o.plot.direction = Direction::Rz;
    const DatasheetContent c = datasheetContent(d, o);
    EXPECT_EQ(c.plotsHeading.rfind("Plots of direction rz", 0), 0u);
    EXPECT_EQ(c.evaluation.direction, Direction::Rz);
    EXPECT_EQ(c.evaluation.titles.force, "Torque T [N\u00b7mm]");
}

TEST(Datasheet, MeasuredDataGivesTheDeviationTable) {
    const Design d = defaultDesign();
    DatasheetOptions o = dated();
    const std::string file =
        std::string(BUSHING_SOURCE_DIR) + "/resources/examples/synthetic_loops.csv";
    auto data = std::make_shared<const MeasuredData>(importMeasuredFile(file));
    ASSERT_FALSE(data->loops.empty());
    o.plot.measured.push_back(data);
    const DatasheetContent c = datasheetContent(d, o);
    EXPECT_EQ(c.deviationHeading, "Measured data: deviation of the model, direction x");
    EXPECT_TRUE(c.deviationIsTable);
    const std::string table =
        formatDeviationTable(compareWithMeasured(d.directions.at(Direction::X), {*data}));
    EXPECT_EQ(c.deviation.substr(0, c.deviation.find('\n')), table.substr(0, table.find('\n')));
    EXPECT_NE(c.deviationFiles.find(data->source), std::string::npos);
}

TEST(Datasheet, DesignWithErrorsListsThemAndExportsNoField) {
    DirectionDesign bad = test::defaultRubber();
    bad.calibration.kDynNPerMm = 800.0;  // below K_qs: the dynamic point adds no stiffness
    const DatasheetContent c = datasheetContent(test::designWith(bad), dated());
    ASSERT_FALSE(c.findings.empty());
    EXPECT_TRUE(c.findings.front().error);
    EXPECT_TRUE(c.fieldText.empty());
    EXPECT_EQ(c.fieldMessage.rfind("Not exported: the design has errors", 0), 0u);
    EXPECT_FALSE(c.evaluation.ok());
}

TEST(Datasheet, FindingsOfARotationalDirectionReadItsUnits) {
    DirectionDesign bad = test::defaultRubber();
    bad.calibration.kDynNPerMm = 800.0;
    Design d = test::designWith(test::defaultRubber());
    d.directions[Direction::Rz] = bad;
    const DatasheetContent c = datasheetContent(d, dated());
    std::string all;
    for (const DatasheetFinding& f : c.findings) all += f.text + "\n";
    EXPECT_NE(all.find("[directions.rz.calibration.k_dyn]"), std::string::npos) << all;
    EXPECT_NE(all.find("(800 N*mm/deg)"), std::string::npos) << all;
    EXPECT_EQ(all.find("(800 N/mm)"), std::string::npos) << all;
}

struct UnitCase {
    Direction direction;
    std::string core, shown;
};
class DirectionText : public ::testing::TestWithParam<UnitCase> {};

TEST_P(DirectionText, FollowTheDirection) {
    EXPECT_EQ(inDirectionUnits(GetParam().core, GetParam().direction), GetParam().shown);
}

INSTANTIATE_TEST_SUITE_P(Texts, DirectionText,
                         ::testing::Values(UnitCase{Direction::X, "x0 of 5 mm", "x0 of 5 mm"},
                                           UnitCase{Direction::Rz, "x0 of 5 mm", "x0 of 5 deg"},
                                           UnitCase{Direction::Rx, "K_qs (900 N/mm) and 20 N/mm^3",
                                                    "K_qs (900 N*mm/deg) and 20 N*mm/deg^3"},
                                           UnitCase{Direction::Ry, "Ffmax 680 N, c 2 N*s/mm",
                                                    "Ffmax 680 N*mm, c 2 N*mm*s/deg"},
                                           UnitCase{Direction::Rz, "in mm (no number)",
                                                    "in mm (no number)"}));

TEST(DirectionText, TheDirectionComesFromTheFirstInput) {
    EXPECT_EQ(issueDirection({Severity::Error, {"directions.rz.calibration.k_qs"}, ""}),
              Direction::Rz);
    EXPECT_EQ(issueDirection({Severity::Error, {"calibration.k_qs"}, ""}), Direction::X);
    EXPECT_EQ(issueDirection({Severity::Warning, {}, ""}), Direction::X);
}

TEST(DirectionText, DeviationTableHeadsAmplitudesInTheDirectionsUnit) {
    const DeviationTable none;
    const std::string x = deviationTableIn(none, Direction::X);
    const std::string rz = deviationTableIn(none, Direction::Rz);
    EXPECT_NE(x.find("x0[mm]"), std::string::npos);
    EXPECT_NE(rz.find("x0[deg]"), std::string::npos);
    EXPECT_NE(rz.find("x0 [deg]"), std::string::npos);
    EXPECT_NE(rz.find("|K*| [N*mm/deg]"), std::string::npos);
    EXPECT_NE(x.find("|K*| [N/mm]"), std::string::npos);
    for (const char* translational : {"[mm]", "[N/mm]", " mm"})
        EXPECT_EQ(rz.find(translational), std::string::npos) << translational;
    // same width: the columns stay aligned
    EXPECT_EQ(x.find('\n'), rz.find('\n'));
}

TEST(Datasheet, NoModelledDirectionIsRefused) {
    Design d;
    EXPECT_THROW(datasheetContent(d, dated()), InputError);
}

TEST(Datasheet, DerivedParametersAreCalibrateSummary) {
    const DerivedParameters rubber = derivedParameters(Direction::X, test::defaultRubber());
    ASSERT_FALSE(rubber.lines.empty());
    EXPECT_EQ(rubber.lines.front().rfind("elastic: K = 600 N/mm", 0), 0u);
    ASSERT_GT(rubber.branches.size(), 1u);
    EXPECT_EQ(rubber.branches.front().size(), 4u);
    // the reproduction line: the exact routine reproduces K_qs and K_dyn
    EXPECT_NE(rubber.lines.back().find("K = 900.00"), std::string::npos) << rubber.lines.back();
    EXPECT_NE(rubber.lines.back().find("K = 1100.0"), std::string::npos) << rubber.lines.back();
    DirectionDesign lin;
    lin.type = BushingType::Linear;
    lin.linear.kNPerMm = 2500.0;
    const DerivedParameters rot = derivedParameters(Direction::Rz, lin);
    ASSERT_FALSE(rot.lines.empty());
    EXPECT_EQ(rot.lines.front().rfind("linear: k = 2500 N\u00b7mm/deg", 0), 0u)
        << rot.lines.front();
    EXPECT_TRUE(rot.branches.empty());
}

}  // namespace

// A table curve: the derived parameters list its points; the FIELD text keeps the SPLINE
// statement with its sample count but not its thousand X and Y values (the export file has
// them), so the datasheet stays two pages.
TEST(Datasheet, TableCurveListsItsPointsAndSummarisesTheSpline) {
    DirectionDesign x = test::defaultRubber();
    x.elastic.kind = ElasticKind::Table;
    x.elastic.table = {{-6.0, -2900.0}, {-2.5, -820.0}, {0.0, 40.0}, {2.0, 1150.0}, {5.0, 6400.0}};
    const Design d = test::designWith(x);
    const DatasheetContent c = datasheetContent(d, dated());
    const DatasheetDirection* dx = directionOf(c, Direction::X);
    ASSERT_TRUE(dx);
    std::string derived;
    for (const std::string& l : dx->derived.lines) derived += l + "\n";
    EXPECT_NE(derived.find("table of 5 points"), std::string::npos) << derived;
    EXPECT_NE(derived.find("-2.5 mm: -820 N"), std::string::npos) << derived;
    EXPECT_EQ(derived.find("&gt;"), std::string::npos) << derived;  // no markup it cannot show
    ASSERT_TRUE(c.fieldMessage.empty()) << c.fieldMessage;
    EXPECT_NE(c.fieldText.find("SPLINE/1\n! ("), std::string::npos) << c.fieldText;
    EXPECT_NE(c.fieldText.find("X and Y samples"), std::string::npos);
    EXPECT_EQ(c.fieldText.find(", X = "), std::string::npos);
    // the full export keeps every sample: as many X as Y values, the count the summary says
    const std::string full = exportFieldStatements(d, FieldExportOptions{});
    const std::size_t at = full.find("SPLINE/1\n");
    ASSERT_NE(at, std::string::npos);
    const std::size_t end = full.find("\nARRAY/", at);
    const std::string spline = full.substr(at, end - at);
    const std::size_t commas =
        static_cast<std::size_t>(std::count(spline.begin(), spline.end(), ','));
    const std::size_t said = c.fieldText.find("! (");
    ASSERT_NE(said, std::string::npos);
    EXPECT_EQ(std::to_string(commas / 2),
              c.fieldText.substr(said + 3, c.fieldText.find(' ', said + 3) - said - 3));
}
