// Records with repeated time stamps, as testing machines write them: a universal testing
// machine's compression test logs each turning point twice with the same time, the force
// relaxing between the two rows; a fast logger's rounded time stamps give several rows one
// time. Consecutive rows of one time are one sample (their mean), the import says how many
// rows it merged, and a time that goes backwards is still refused at its line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/simulation.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

struct Row {
    double t, x, f;
};

// Four steady cycles of the default model at 1 mm, 5 Hz, in compression (x <= 0).
const std::vector<Row>& steadyLoop() {
    static const std::vector<Row> rows = [] {
        const Model m(calibrate(test::defaultRubber()).parameters);
        const LoopResult l = simulateSteadyLoop(m, 1.0, 5.0, 256);
        std::vector<Row> out;
        for (int cycle = 0; cycle < 4; ++cycle)
            for (std::size_t k = 0; k + 1 < l.timeS.size(); ++k)
                out.push_back({cycle * 0.2 + l.timeS[k], l.displacementMm[k], l.forceN[k]});
        return out;
    }();
    return rows;
}

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string csvOf(const std::vector<Row>& rows, const std::string& header = "time,disp,force") {
    std::string s = header + "\n";
    for (const Row& r : rows) s += number(r.t) + "," + number(r.x) + "," + number(r.f) + "\n";
    return s;
}

// The loop with each turning point (a sample at the largest or smallest displacement of its
// half cycle) logged twice with the same time stamp, the force relaxed by 1.1 % in the second
// row (-161.44 N to -159.64 N in the record); `turns`: how many rows were added.
std::vector<Row> withTurningPointsTwice(int& turns) {
    const std::vector<Row>& s = steadyLoop();
    std::vector<Row> out;
    turns = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
        out.push_back(s[k]);
        const bool turn = k > 0 && k + 1 < s.size() &&
                          ((s[k].x >= s[k - 1].x && s[k].x > s[k + 1].x) ||
                           (s[k].x <= s[k - 1].x && s[k].x < s[k + 1].x));
        if (!turn) continue;
        out.push_back({s[k].t, s[k].x, s[k].f * (159.64 / 161.44)});
        ++turns;
    }
    return out;
}

}  // namespace

TEST(RepeatedTimeStamps, ATurningPointLoggedTwiceIsOneSampleOfTheMean) {
    int turns = 0;
    const std::vector<Row> rows = withTurningPointsTwice(turns);
    ASSERT_GE(turns, 8);  // two per cycle
    const MeasuredData d = importMeasured(csvOf(rows), "utm.csv");
    EXPECT_EQ(d.mergedRows, static_cast<std::size_t>(turns));
    ASSERT_EQ(d.loops.size(), 1u);
    const MeasuredLoop& l = d.loops[0];
    ASSERT_EQ(l.timeS.size(), steadyLoop().size());
    for (std::size_t k = 1; k < l.timeS.size(); ++k) ASSERT_GT(l.timeS[k], l.timeS[k - 1]);
    // at each turning point the mean of the two rows
    std::size_t checked = 0;
    for (std::size_t k = 0, i = 0; k + 1 < rows.size(); ++k, ++i) {
        if (rows[k + 1].t != rows[k].t) continue;
        EXPECT_DOUBLE_EQ(l.forceN[i], 0.5 * (rows[k].f + rows[k + 1].f));
        EXPECT_DOUBLE_EQ(l.displacementMm[i], rows[k].x);
        ++k;  // the second row of the pair is no sample of its own
        ++checked;
    }
    EXPECT_EQ(checked, static_cast<std::size_t>(turns));
    // the analysis and the comparison run on the merged record: the loop of the model itself
    const MeasuredData plain = importMeasured(csvOf(steadyLoop()), "plain.csv");
    EXPECT_NEAR(l.frequencyHz, 5.0, 1e-6);
    EXPECT_TRUE(test::relNear(l.harmonic.kDynNPerMm, plain.loops[0].harmonic.kDynNPerMm, 0.01));
    const DeviationTable t = compareWithMeasured(test::defaultRubber(), {d});
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_LT(std::abs(t.rows[0].kDynDeviationPct), 1.0);
}

// The first data row is read split (the units-row check), the rest straight from its text:
// a time stamp repeated across the two paths, and in rows of quoted cells, merges the same.
TEST(RepeatedTimeStamps, MergedTheSameOnTheSplitAndTheFastPath) {
    std::vector<Row> rows = steadyLoop();
    rows.insert(rows.begin() + 1, {rows[0].t, rows[0].x + 0.002, rows[0].f - 2.0});
    const MeasuredData d = importMeasured(csvOf(rows), "rig.csv");
    EXPECT_EQ(d.mergedRows, 1u);
    EXPECT_DOUBLE_EQ(d.loops[0].forceN[0], rows[0].f - 1.0);
    EXPECT_DOUBLE_EQ(d.loops[0].displacementMm[0], rows[0].x + 0.001);
    std::string quoted = "\"time\",\"disp\",\"force\"\n";
    for (const Row& r : rows)
        quoted += "\"" + number(r.t) + "\",\"" + number(r.x) + "\",\"" + number(r.f) + "\"\n";
    const MeasuredData q = importMeasured(quoted, "quoted.csv");
    EXPECT_EQ(q.mergedRows, 1u);
    EXPECT_EQ(q.loops[0].forceN, d.loops[0].forceN);
    EXPECT_EQ(q.loops[0].displacementMm, d.loops[0].displacementMm);
}

// A fast logger's time rounded to 1 ms at 2560 samples/s: runs of two or three rows share a
// stamp; each run is one sample and the loop reads at its frequency.
TEST(RepeatedTimeStamps, RoundedTimeStampsOfAFastLogger) {
    const Model m(calibrate(test::defaultRubber()).parameters);
    const LoopResult l = simulateSteadyLoop(m, 1.0, 5.0, 512);
    std::vector<Row> rows;
    for (int cycle = 0; cycle < 4; ++cycle)
        for (std::size_t k = 0; k + 1 < l.timeS.size(); ++k)
            rows.push_back({std::round((cycle * 0.2 + l.timeS[k]) * 1000.0) / 1000.0,
                            l.displacementMm[k], l.forceN[k]});
    const MeasuredData d = importMeasured(csvOf(rows, "time [s],disp [mm],force [N]"), "fast.csv");
    EXPECT_GT(d.mergedRows, rows.size() / 3);
    EXPECT_EQ(d.loops[0].timeS.size() + d.mergedRows, rows.size());
    EXPECT_NEAR(d.loops[0].frequencyHz, 5.0, 0.05);
}

// Tests of one file keep their own last time: a stamp repeated in another test's rows is no
// repeat, and a repeat inside one test merges there.
TEST(RepeatedTimeStamps, EachTestMergesItsOwnRows) {
    const std::vector<Row>& s = steadyLoop();
    std::string csv = "test,time,disp,force\n";
    for (std::size_t k = 0; k < s.size(); ++k)
        for (const char* id : {"a", "b"}) {
            const std::string row = std::string(id) + "," + number(s[k].t) + "," + number(s[k].x) +
                                    "," + number(s[k].f) + "\n";
            csv += row;
            if (k == 10 && id[0] == 'b') csv += row;  // test b logs one row twice
        }
    const MeasuredData d = importMeasured(csv, "two.csv");
    EXPECT_EQ(d.mergedRows, 1u);
    ASSERT_EQ(d.loops.size(), 2u);
    EXPECT_EQ(d.loops[0].timeS.size(), s.size());
    EXPECT_EQ(d.loops[1].timeS.size(), s.size());
}

// A time going backwards is refused at its line and column, on either path.
TEST(RepeatedTimeStamps, ATimeGoingBackwardsIsRefusedAtItsLine) {
    for (bool quoted : {false, true}) {
        std::vector<Row> rows = steadyLoop();
        rows[41].t = rows[39].t;  // line 43 (header line 1)
        std::string csv = csvOf(rows);
        if (quoted) {
            csv = "time,disp,force\n";
            for (const Row& r : rows)
                csv += "\"" + number(r.t) + "\"," + number(r.x) + "," + number(r.f) + "\n";
        }
        try {
            importMeasured(csv, "rig.csv");
            ADD_FAILURE() << "read a time going backwards";
        } catch (const InputError& e) {
            EXPECT_EQ(e.line, 43) << e.what();
            EXPECT_EQ(e.column, 1) << e.what();
            EXPECT_NE(std::string(e.what()).find("time goes backwards"), std::string::npos)
                << e.what();
        }
    }
}
