// What the designer needs from the measured-data core: the import preview, the model's
// loop at a test's excitation, and the direction / relative path of a data reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/measured/synthetic.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

TEST(MeasuredPreview, SplitsLikeTheImporterAndSkipsComments) {
    const std::string text =
        "\xEF\xBB\xBF# rig export\n\ntime [s];disp (m);force [kN]\n0;0,001;0,5\n# "
        "pause\n0,1;0,002;0,7;9\n";
    const CsvPreview p = previewMeasured(text, 10);
    EXPECT_EQ(p.delimiter, ';');
    ASSERT_EQ(p.header.size(), 3u);
    EXPECT_EQ(p.header[1], "disp (m)");
    ASSERT_EQ(p.rows.size(), 2u);
    EXPECT_EQ(p.rows[0][1], "0,001");
    EXPECT_EQ(p.rows[1].size(), 4u);  // ragged rows are shown as they are
    EXPECT_EQ(p.lines[0], 4);
    EXPECT_EQ(p.lines[1], 6);
    EXPECT_EQ(previewMeasured("a,b\n1,2\n3,4\n5,6\n", 2).rows.size(), 2u);
    EXPECT_TRUE(previewMeasured("", 5).header.empty());
}

// The model's periodic force at the test's excitation reproduces the model's own loop:
// the loops of a noiseless synthetic test are matched sample by sample.
TEST(MeasuredPreview, ModelResponseCarriesTheModelLoopAtTheTestExcitation) {
    const DirectionDesign d = test::defaultRubber();
    SyntheticLoopSpec s;
    s.amplitudesMm = {0.5};
    s.frequenciesHz = {15.0};
    s.runInCycles = 1;
    s.steadyCycles = 2;
    s.noise = 0.0;
    const MeasuredData data = importMeasured(synthesizeLoopCsv(d, s), "synth");
    const MeasuredLoop& l = data.loops.at(0);
    const CalibrationResult c = calibrate(d);
    ASSERT_TRUE(c.ok());
    const ModelLoopResponse r = modelResponse(c.parameters, l);
    ASSERT_EQ(r.periodForceN.size(), l.periodDisplacementMm.size());
    double peak = 0.0;
    for (double f : r.periodForceN) peak = std::max(peak, std::abs(f));
    EXPECT_NEAR(peak, l.peakForceN, 0.03 * l.peakForceN);
    EXPECT_LT(r.rmsForceErrorPct, 2.0);
}

TEST(MeasuredReference, DirectionRoundTripsAndIsWrittenOnlyWhenNotX) {
    Design d = defaultDesign();
    Design::MeasuredReference a;
    a.path = "a.csv";
    Design::MeasuredReference b;
    b.path = "b.csv";
    b.direction = Direction::Rz;
    d.measured = {a, b};
    const std::string json = designToJson(d);
    EXPECT_EQ(json.find("\"direction\": \"x\""), std::string::npos);
    const Design r = parseDesign(json, "mem");
    ASSERT_EQ(r.measured.size(), 2u);
    EXPECT_EQ(r.measured[0].direction, Direction::X);
    EXPECT_EQ(r.measured[1].direction, Direction::Rz);
    try {
        parseDesign(
            R"({"format": "bushing-design", "version": 1, "directions": {"x": {}}, "measured": [{"path": "a.csv", "direction": "q"}]})",
            "mem");
        FAIL() << "an unknown direction must be rejected";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("measured[0].direction"), std::string::npos)
            << e.what();
    }
}

TEST(MeasuredReference, PathIsRelativeToTheDesignFolderWhenPossible) {
    EXPECT_EQ(measuredReferencePath("/home/a/designs/b.json", "/home/a/designs/data/rig.csv"),
              "data/rig.csv");
    EXPECT_EQ(measuredReferencePath("/home/a/designs/b.json", "/home/a/tests/rig.csv"),
              "../tests/rig.csv");
    EXPECT_EQ(measuredReferencePath("", "/home/a/tests/rig.csv"), "/home/a/tests/rig.csv");
    EXPECT_EQ(measuredReferencePath("/home/a/designs/b.json", "/srv/rig.csv"), "/srv/rig.csv");
    // what is stored resolves back to the file
    EXPECT_EQ(resolveMeasuredPath(
                  "/home/a/designs/b.json",
                  measuredReferencePath("/home/a/designs/b.json", "/home/a/tests/rig.csv")),
              "/home/a/tests/rig.csv");
}

// A rig that writes force in kN and displacement in m without saying so: the unit
// overrides give the same test as a file in N and mm.
TEST(MeasuredUnits, OverridesConvertUnlabelledColumns) {
    const DirectionDesign d = test::defaultRubber();
    SyntheticLoopSpec s;
    s.amplitudesMm = {0.5};
    s.frequenciesHz = {15.0};
    s.noise = 0.0;
    const MeasuredData ref = importMeasured(synthesizeLoopCsv(d, s), "synth");
    const MeasuredLoop& l = ref.loops.at(0);
    std::string text = "time,disp,force\n";
    for (std::size_t k = 0; k < l.timeS.size(); ++k) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%.12g,%.12g,%.12g\n", l.timeS[k],
                      l.displacementMm[k] / 1000.0, l.forceN[k] / 1000.0);
        text += buf;
    }
    ImportOptions o;
    o.units.displacement = "m";
    o.units.force = "kN";
    const MeasuredData m = importMeasured(text, "rig.csv", o);
    ASSERT_EQ(m.loops.size(), 1u);
    EXPECT_NEAR(m.loops[0].amplitudeMm, l.amplitudeMm, 1e-6 * l.amplitudeMm);
    EXPECT_NEAR(m.loops[0].harmonic.kDynNPerMm, l.harmonic.kDynNPerMm,
                1e-6 * l.harmonic.kDynNPerMm);
    EXPECT_EQ(m.columns[2].unit, "kN");
    EXPECT_DOUBLE_EQ(m.columns[2].scale, 1000.0);
    // without the overrides the same file reads as a 1000x smaller test
    EXPECT_NEAR(importMeasured(text, "rig.csv").loops[0].amplitudeMm, l.amplitudeMm / 1000.0,
                1e-6 * l.amplitudeMm);
    o.units.force = "furlong";
    try {
        importMeasured(text, "rig.csv", o);
        FAIL() << "an unknown override unit must be rejected";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("rig.csv:1:3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("unit override"), std::string::npos) << e.what();
    }
}

TEST(MeasuredUnits, OverridesRoundTripInTheDesignFile) {
    Design d = defaultDesign();
    Design::MeasuredReference m;
    m.path = "a.csv";
    m.units.force = "kN";
    m.units.lossAngle = "rad";
    d.measured = {m};
    const Design r = parseDesign(designToJson(d), "mem");
    ASSERT_EQ(r.measured.size(), 1u);
    EXPECT_EQ(r.measured[0].units.force, "kN");
    EXPECT_EQ(r.measured[0].units.lossAngle, "rad");
    EXPECT_TRUE(r.measured[0].units.time.empty());
    Design::MeasuredReference plain;
    plain.path = "b.csv";
    d.measured = {plain};
    EXPECT_EQ(designToJson(d).find("\"units\""), std::string::npos);
}

// Saving a design elsewhere keeps every reference pointing at the same file.
TEST(MeasuredReference, RebaseKeepsTheFiles) {
    Design d = defaultDesign();
    Design::MeasuredReference rel, abs;
    rel.path = "data/rig.csv";
    abs.path = "/srv/tests/table.csv";
    d.measured = {rel, abs};
    const Design moved =
        rebaseMeasuredReferences(d, "/home/a/designs/b.json", "/home/a/other/c.json");
    EXPECT_EQ(moved.measured[0].path, "../designs/data/rig.csv");
    EXPECT_EQ(resolveMeasuredPath("/home/a/other/c.json", moved.measured[0].path),
              "/home/a/designs/data/rig.csv");
    EXPECT_EQ(moved.measured[1].path, "/srv/tests/table.csv");  // only the root in common: absolute
    // a first save: absolute paths become relative to the new folder
    Design fresh = defaultDesign();
    Design::MeasuredReference a;
    a.path = "/home/a/designs/data/rig.csv";
    fresh.measured = {a};
    EXPECT_EQ(rebaseMeasuredReferences(fresh, "", "/home/a/designs/b.json").measured[0].path,
              "data/rig.csv");
}

}  // namespace
