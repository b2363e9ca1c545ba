// Issue 22 item 8: where each input came from (entered, read off the data, fitted, assumed)
// is kept by the design file, set by the start design and the fit, and said by the FIELD
// comment and the datasheet.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/export/datasheet.hpp"
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/fit/start_design.hpp"
#include "bushing/core/measured/measured.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

// The default design with K_dyn and phi_dyn of x assumed, K_qs fitted and x0 read off data.
Design withOrigins() {
    Design d = defaultDesign();
    DirectionDesign& x = d.directions.at(Direction::X);
    x.setOrigin("calibration.k_dyn", InputOrigin::Assumed, "from the built-in design");
    x.setOrigin("calibration.phase_dyn_deg", InputOrigin::Assumed, "from the built-in design");
    x.setOrigin("calibration.k_qs", InputOrigin::Fitted, "start 850");
    x.setOrigin("calibration.amplitude", InputOrigin::ReadOffData);
    return d;
}

std::vector<MeasuredData> quasiStaticRigLoop() {
    return {importMeasuredFile(std::string(BUSHING_SOURCE_DIR) +
                               "/resources/examples/rig/subframe_qs_single_loop.csv")};
}

struct OriginCase {
    std::string key;
    InputOrigin origin;
    std::string note;
};

class OriginRoundTrip : public ::testing::TestWithParam<OriginCase> {};

TEST_P(OriginRoundTrip, SaveThenLoadKeepsTheOriginAndItsNote) {
    const OriginCase& c = GetParam();
    const Design read = parseDesign(designToJson(withOrigins()), "saved.json");
    const DirectionDesign& x = read.directions.at(Direction::X);
    EXPECT_EQ(x.originOf(c.key), c.origin) << c.key;
    const InputProvenance* p = x.provenanceOf(c.key);
    if (c.origin == InputOrigin::Entered) {
        EXPECT_EQ(p, nullptr);
    } else {
        ASSERT_NE(p, nullptr);
        EXPECT_EQ(p->note, c.note);
    }
    // y is the same bushing as x: it reads x's origins
    for (const auto& [dir, design] : modelledDirections(read)) {
        if (dir == Direction::Y) {
            EXPECT_EQ(design.originOf(c.key), c.origin);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    EveryOrigin, OriginRoundTrip,
    ::testing::Values(OriginCase{"calibration.k_dyn", InputOrigin::Assumed,
                                 "from the built-in design"},
                      OriginCase{"calibration.k_qs", InputOrigin::Fitted, "start 850"},
                      OriginCase{"calibration.amplitude", InputOrigin::ReadOffData, ""},
                      OriginCase{"calibration.phase_qs_deg", InputOrigin::Entered, ""}));

TEST(InputOrigins, FilesWithoutOriginsReadAsEnteredAndWriteNone) {
    // the shipped default file has no "origins": every input entered, and none written back
    const Design d = defaultDesign();
    for (const auto& [dir, design] : d.directions) {
        EXPECT_TRUE(design.origins.empty()) << directionName(dir);
        for (const InputDef& in : designInputs())
            EXPECT_EQ(design.originOf(std::string(in.key)), InputOrigin::Entered);
    }
    EXPECT_EQ(designToJson(d).find("origins"), std::string::npos);
    // an explicit "entered" reads as no record
    const Design e = parseDesign(
        R"({"format": "bushing-design", "version": 1, "directions": {"x": {"origins":
            {"calibration.k_dyn": {"origin": "entered"}}}}})",
        "e.json");
    EXPECT_TRUE(e.directions.at(Direction::X).origins.empty());
}

struct BadOrigin {
    std::string origins, where;
};
class BadOrigins : public ::testing::TestWithParam<BadOrigin> {};

TEST_P(BadOrigins, AreRefusedNamingTheKeyPath) {
    const std::string text =
        R"({"format": "bushing-design", "version": 1, "directions": {"x": {"origins": )" +
        GetParam().origins + "}}}";
    try {
        parseDesign(text, "bad.json");
        FAIL() << "accepted: " << GetParam().origins;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(GetParam().where), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadOrigins,
    ::testing::Values(BadOrigin{R"({"calibration.nope": {"origin": "fitted"}})",
                                "directions.x.origins.calibration.nope"},
                      BadOrigin{R"({"calibration.k_dyn": {"origin": "guessed"}})",
                                "directions.x.origins.calibration.k_dyn.origin"},
                      BadOrigin{R"({"calibration.k_dyn": {"origin": "fitted", "note": 3}})",
                                "directions.x.origins.calibration.k_dyn.note"},
                      BadOrigin{R"({"calibration.k_dyn": "assumed"})",
                                "directions.x.origins.calibration.k_dyn"},
                      BadOrigin{R"([1])", "directions.x.origins"}));

// A quasi-static test alone: the start reads the static curve, friction and x0 off the data
// and assumes K_dyn and phi_dyn (saying which test would inform them); the fit marks what it
// moved, and the assumed points stay assumed.
TEST(InputOrigins, StartAndFitOfAQuasiStaticTestSayWhatTheDataDidNotInform) {
    const auto data = quasiStaticRigLoop();
    const StartDesign s = startDesignFromData(data);
    EXPECT_EQ(s.design.originOf("calibration.k_dyn"), InputOrigin::Assumed);
    EXPECT_EQ(s.design.originOf("calibration.phase_dyn_deg"), InputOrigin::Assumed);
    EXPECT_NE(s.design.provenanceOf("calibration.k_dyn")->note.find("sine test"),
              std::string::npos);
    EXPECT_EQ(s.design.originOf("calibration.k_qs"), InputOrigin::ReadOffData);
    EXPECT_EQ(s.design.originOf("calibration.amplitude"), InputOrigin::ReadOffData);
    // (a table curve: its side scales; K is the polynomial's)
    EXPECT_EQ(s.design.originOf(s.design.elastic.kind == ElasticKind::Table ? "elastic.scale_pos"
                                                                            : "elastic.k"),
              InputOrigin::ReadOffData);
    EXPECT_EQ(s.design.originOf("calibration.frequency_hz"), InputOrigin::Entered);

    const FitResult r = fitDesign(s.problem(), data);
    ASSERT_TRUE(r.ok) << r.status;
    int fitted = 0;
    DirectionDesign start = s.design, end = r.design;
    for (const FreeInput& f : r.free) {
        const bool moved = *designInput(start, f.key) != *designInput(end, f.key);
        EXPECT_EQ(r.design.originOf(f.key) == InputOrigin::Fitted, moved) << f.key;
        fitted += moved;
    }
    EXPECT_GT(fitted, 0);
    EXPECT_EQ(r.design.originOf("calibration.k_dyn"), InputOrigin::Assumed);
    EXPECT_EQ(r.design.originOf("calibration.phase_dyn_deg"), InputOrigin::Assumed);
}

TEST(InputOrigins, FieldCommentAndDatasheetNameTheAssumedInputs) {
    const Design d = withOrigins();
    FieldExportOptions fo;
    fo.timestamp = "2026-12-18T22:50:00Z";
    const std::string field = exportFieldStatements(d, fo);
    // x and y (same as x) both say it, z (nothing assumed) does not
    const std::string said = "! ASSUMED, not informed by the measured data: K_dyn = 1100";
    const std::size_t first = field.find(said);
    ASSERT_NE(first, std::string::npos) << field;
    EXPECT_NE(field.find(said, first + 1), std::string::npos) << field;
    EXPECT_NE(field.find("phi_dyn = 9 deg"), std::string::npos) << field;
    // the FIELD statements still parse (the comment is a comment)
    EXPECT_EQ(parseAdm(field, "x.adm").size(), modelledDirections(d).size());
    EXPECT_EQ(exportFieldStatements(defaultDesign(), fo).find("ASSUMED"), std::string::npos);

    DatasheetOptions o;
    o.issued = "2026-12-18T22:50:00Z";
    const DatasheetContent sheet = datasheetContent(d, o);
    std::string notes;
    for (const std::string& n : sheet.notes) notes += n + "\n";
    EXPECT_NE(notes.find("x = y: assumed, not informed by the measured data: K_dyn = 1100 N/mm"),
              std::string::npos)
        << notes;
    // the tag beside the value
    bool tagged = false;
    for (const DatasheetInput& in : sheet.directions.front().inputs)
        tagged |= in.symbolHtml == "K<sub>dyn</sub>" && in.assumed;
    EXPECT_TRUE(tagged);
    for (const std::string& n : datasheetContent(defaultDesign(), o).notes)
        EXPECT_EQ(n.find("not informed by the measured data"), std::string::npos) << n;
}

}  // namespace
