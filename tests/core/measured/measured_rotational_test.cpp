// Measured files of rotational tests (a torsion rig's angle and torque): what the importer
// reads off the columns' units and names, the factors to a rotational direction's units
// (deg, N*mm, N*mm/deg), a loop of known torsional stiffness recovered through them, and the
// refusal to use such a file with a translational direction (or the reverse).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/measured/synthetic.hpp"
#include "bushing/core/support/errors.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

// 3 cycles of a 1 Hz sine, 400 samples a cycle, in the header's columns: displacement
// `x0` and force `k * x` (+ a small 90-degree part, so the loop is a loop), both written
// already in the header's units (the test converts, the importer must convert back).
std::string loopCsv(const std::string& header, double x0, double k, char delim = ',') {
    std::string s = header + "\n";
    for (int i = 0; i <= 1200; ++i) {
        const double t = i / 400.0, w = 2 * std::numbers::pi;
        const double x = x0 * std::sin(w * t), f = k * x + 0.05 * k * x0 * std::cos(w * t);
        char buf[128];
        std::snprintf(buf, sizeof buf, "%.6f%c%.9g%c%.9g\n", t, delim, x, delim, f);
        s += buf;
    }
    return s;
}

struct MotionCase {
    const char* name;
    std::string header;
    MeasuredMotion motion;
    double x0InFile, kInFile;     // amplitude and stiffness in the file's units
    double amplitude, stiffness;  // what the import must read: deg / mm, N*mm/deg / N/mm
};

void PrintTo(const MotionCase& c, std::ostream* os) {
    *os << c.name;
}

}  // namespace

class MeasuredMotionCases : public ::testing::TestWithParam<MotionCase> {};

TEST_P(MeasuredMotionCases, MotionAndTheValuesInTheDirectionsUnits) {
    const MotionCase& c = GetParam();
    const MeasuredData d = importMeasured(loopCsv(c.header, c.x0InFile, c.kInFile), "rig.csv");
    EXPECT_EQ(d.motion, c.motion);
    ASSERT_EQ(d.loops.size(), 1u);
    EXPECT_NEAR(d.loops[0].amplitudeMm, c.amplitude, 1e-4 * c.amplitude);
    // |K*| of k x + 0.05 k x0 cos: k sqrt(1 + 0.05^2)
    EXPECT_NEAR(d.loops[0].harmonic.kDynNPerMm, c.stiffness * std::sqrt(1.0025),
                1e-4 * c.stiffness);
}

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

INSTANTIATE_TEST_SUITE_P(
    Cases, MeasuredMotionCases,
    ::testing::Values(
        // 1.5 deg, 2 N*m/deg = 2000 N*mm/deg
        MotionCase{"angle_deg_torque_Nm", "time [s],angle [deg],torque [N*m]",
                   MeasuredMotion::Rotational, 1.5, 2.0, 1.5, 2000.0},
        // the same test in rad and N*m: 1.5 deg = 0.02618 rad, 2 N*m/deg = 114.59 N*m/rad
        MotionCase{"angle_rad_torque_Nm", "time [s],angle [rad],torque [N m]",
                   MeasuredMotion::Rotational, 1.5 * kRadPerDeg, 2.0 / kRadPerDeg, 1.5, 2000.0},
        MotionCase{"suffixes", "time_s,angle_deg,torque_nmm", MeasuredMotion::Rotational, 1.5,
                   2000.0, 1.5, 2000.0},
        MotionCase{"names_without_units", "time,twist,moment", MeasuredMotion::Rotational, 1.5,
                   2000.0, 1.5, 2000.0},
        MotionCase{"displacement_in_deg", "time [s],displacement [deg],force [N*mm]",
                   MeasuredMotion::Rotational, 1.5, 2000.0, 1.5, 2000.0},
        MotionCase{"translational", "time [s],displacement [m],force [kN]",
                   MeasuredMotion::Translational, 0.5e-3, 1.1e3, 0.5, 1100.0},
        MotionCase{"unstated", "time,disp,force", MeasuredMotion::Unstated, 0.5, 1100.0, 0.5,
                   1100.0}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(MeasuredMotion, GermanTorsionRigFile) {
    std::string csv = loopCsv("Zeit [s];Verdrehwinkel [\u00b0];Drehmoment [Nm]", 1.5, 2.0, ';');
    for (std::size_t p = csv.find('\n'); p < csv.size(); ++p)
        if (csv[p] == '.') csv[p] = ',';
    const MeasuredData d = importMeasured(csv, "torsion.csv");
    EXPECT_EQ(d.motion, MeasuredMotion::Rotational);
    EXPECT_TRUE(d.decimalComma);
    EXPECT_NEAR(d.loops.at(0).harmonic.kDynNPerMm, 2000.0 * std::sqrt(1.0025), 0.2);
}

TEST(MeasuredMotion, AUnitsRowSaysItToo) {
    std::string csv = loopCsv("time,angle,torque", 1.5, 2.0);
    csv.insert(csv.find('\n') + 1, "s,deg,N*m\n");
    const MeasuredData d = importMeasured(csv, "units_row.csv");
    EXPECT_EQ(d.motion, MeasuredMotion::Rotational);
    EXPECT_EQ(d.unitsLine, 2);
    EXPECT_NEAR(d.loops.at(0).harmonic.kDynNPerMm, 2000.0 * std::sqrt(1.0025), 0.2);
}

TEST(MeasuredMotion, ARotationalStiffnessTable) {
    const std::string csv =
        "frequency [Hz],amplitude [deg],stiffness [N*m/rad],loss angle [deg]\n"
        "1,0.5,100,5\n15,0.5,120,8\n";
    const MeasuredData d = importMeasured(csv, "table.csv");
    EXPECT_EQ(d.motion, MeasuredMotion::Rotational);
    ASSERT_EQ(d.table.size(), 2u);
    // 120 N*m/rad = 120,000 N*mm per 57.2958 deg
    EXPECT_NEAR(d.table[1].kDynNPerMm, 120000.0 * kRadPerDeg, 1e-9);
    EXPECT_DOUBLE_EQ(d.table[1].amplitudeMm, 0.5);
}

TEST(MeasuredMotion, ColumnsOfBothKindsAreRefusedAtTheHeader) {
    for (const char* header :
         {"time [s],angle [deg],force [N]", "time [s],displacement [mm],torque [N*m]",
          "time,displacement [mm],moment"}) {
        try {
            importMeasured(loopCsv(header, 1.0, 1.0), "mixed.csv");
            FAIL() << header << ": accepted";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("mixed.csv:1:"), std::string::npos) << what;
            EXPECT_NE(what.find("units of one kind"), std::string::npos) << what;
        }
    }
}

TEST(MeasuredMotion, AFileIsUsedOnlyWithItsKindOfDirection) {
    const MeasuredData rot =
        importMeasured(loopCsv("time,angle [deg],torque [N*m]", 1.5, 2.0), "t.csv");
    const MeasuredData tra = importMeasured(loopCsv("time,x [mm],force [N]", 0.5, 1100), "x.csv");
    const MeasuredData any = importMeasured(loopCsv("time,disp,force", 0.5, 1100), "u.csv");
    for (Direction d : kAllDirections) {
        EXPECT_EQ(measuredMotionMismatch(rot, d).empty(), isRotational(d)) << directionName(d);
        EXPECT_EQ(measuredMotionMismatch(tra, d).empty(), !isRotational(d)) << directionName(d);
        EXPECT_EQ(measuredMotionMismatch(any, d), "") << directionName(d);
    }
    const std::string why = measuredMotionMismatch(rot, Direction::X);
    EXPECT_NE(why.find("angle [deg]"), std::string::npos) << why;
    EXPECT_NE(why.find("rx, ry or rz"), std::string::npos) << why;
    EXPECT_NE(measuredMotionMismatch(tra, Direction::Rz).find("x, y or z"), std::string::npos);
}

TEST(MeasuredMotion, SyntheticFilesOfARotationalDirectionSayTheyAre) {
    SyntheticLoopSpec s;
    s.rotational = true;
    s.amplitudesMm = {0.5};
    s.frequenciesHz = {5.0};
    const DirectionDesign rubber = test::defaultRubber();
    EXPECT_EQ(importMeasured(synthesizeLoopCsv(rubber, s), "l").motion, MeasuredMotion::Rotational);
    EXPECT_EQ(
        importMeasured(synthesizeTriangleCsv(rubber, 1.0, 10.0, 2, 5.0, 0.0, 1, true), "t").motion,
        MeasuredMotion::Rotational);
    EXPECT_EQ(
        importMeasured(synthesizeStiffnessTableCsv(rubber, {0.5}, {1.0, 10.0}, 0.0, 1, true), "k")
            .motion,
        MeasuredMotion::Rotational);
    s.rotational = false;
    EXPECT_EQ(importMeasured(synthesizeLoopCsv(rubber, s), "l").motion,
              MeasuredMotion::Translational);
}

// The designer's evaluation: a torsion file is compared with rx and not with x, where the
// deviation table is replaced by the reason (no model run at its tests).
TEST(MeasuredMotion, TheEvaluationComparesOnlyTheDirectionsKind) {
    const auto torsion = std::make_shared<const MeasuredData>(
        importMeasured(loopCsv("time,angle [deg],torque [N*m]", 0.5, 1.0), "torsion.csv"));
    PlotOptions o;
    o.measured = {torsion};
    o.direction = Direction::Rx;
    const Evaluation rx = evaluate(test::defaultRubber(), o);
    ASSERT_TRUE(rx.deviation.has_value()) << rx.deviationError;
    EXPECT_EQ(rx.deviation->rows.size(), 1u);
    o.direction = Direction::X;
    const Evaluation x = evaluate(test::defaultRubber(), o);
    EXPECT_FALSE(x.deviation.has_value());
    EXPECT_NE(x.deviationError.find("torsion.csv: its column 'angle [deg]'"), std::string::npos)
        << x.deviationError;
    ASSERT_EQ(x.measured.size(), 1u);
    EXPECT_TRUE(x.measured[0].loops.at(0).periodForceN.empty());
}
