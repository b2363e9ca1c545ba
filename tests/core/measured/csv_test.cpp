// Displacement-history CSV reader: accepted forms and errors with line and column.
#include "bushing/core/measured/csv.hpp"

#include "bushing/core/evaluation/curves.hpp"

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/support/errors.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;

TEST(Csv, ReadsHeaderCommentsBomAndDelimiters) {
    const auto h = parseDisplacementCsv(
        "\xEF\xBB\xBF# rig export\ntime_s,displacement\n0,0\n0.01,0.1\n\n0.02,-0.2\n", "a.csv");
    ASSERT_EQ(h.timeS.size(), 3u);
    EXPECT_DOUBLE_EQ(h.displacementMm[2], -0.2);
    const auto s = parseDisplacementCsv("t;x\r\n0;1\r\n1;2\r\n", "b.csv");
    EXPECT_EQ(s.timeS.size(), 2u);
    const auto r = parseDisplacementCsv("displacement,time_s\n5,0\n6,1\n", "c.csv");
    EXPECT_DOUBLE_EQ(r.displacementMm[1], 6.0);
    EXPECT_DOUBLE_EQ(r.timeS[1], 1.0);
}

struct BadCsv {
    const char* name;
    const char* text;
    const char* where;
};

void PrintTo(const BadCsv& b, std::ostream* os) {
    *os << b.name;
}

class BadCsvFiles : public ::testing::TestWithParam<BadCsv> {};

TEST_P(BadCsvFiles, ErrorSaysFileLineAndColumn) {
    try {
        parseDisplacementCsv(GetParam().text, "in.csv");
        FAIL() << "accepted " << GetParam().name;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(GetParam().where), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadCsvFiles,
    ::testing::Values(BadCsv{"non_numeric", "time_s,displacement\n0,0\n0.1,abc\n", "in.csv:3:2"},
                      BadCsv{"ragged", "time_s,displacement\n0,0\n0.1\n", "in.csv:3"},
                      BadCsv{"nan", "time_s,displacement\n0,0\n0.1,nan\n", "in.csv:3:2"},
                      BadCsv{"inf", "time_s,displacement\n0,inf\n", "in.csv:2:2"},
                      BadCsv{"time_back", "time_s,displacement\n0,0\n0.2,1\n0.1,2\n", "in.csv:4:1"},
                      BadCsv{"empty", "", "empty"},
                      BadCsv{"header_only", "time_s,displacement\n", "at least 2"},
                      BadCsv{"no_time", "when,displacement\n0,0\n", "time"},
                      BadCsv{"no_disp", "time_s,force\n0,0\n", "displacement"},
                      BadCsv{"trailing_junk", "time_s,displacement\n0,0\n1,2x\n", "in.csv:3:2"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(Csv, BinaryContentIsRefused) {
    EXPECT_THROW(parseDisplacementCsv(std::string("time_s,displacement\n0,\0\n", 24), "b.csv"),
                 InputError);
}

TEST(Csv, FormatNumberRoundTrips) {
    for (double v : {0.1, 1.0 / 3.0, 1e-300, -123456.789, 0.0})
        EXPECT_EQ(std::stod(formatNumber(v)), v);
}

// Curve export: names with commas or quotes are quoted (RFC 4180), so every row splits
// into exactly the five columns of the header.
std::vector<std::string> splitRfc4180(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char ch = line[i];
        if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"')
            out.back() += '"', ++i;
        else if (ch == '"')
            quoted = !quoted;
        else if (ch == ',' && !quoted)
            out.emplace_back();
        else
            out.back() += ch;
    }
    return out;
}

TEST(Csv, CurveNamesWithCommasAndQuotesStayInTheirColumn) {
    const std::vector<Curve> curves = {
        {"loop x0=0.5mm, f=15Hz", "x [mm]", "F [N]", {0.0, 1.0}, {2.0, 3.0}},
        {"rig \"A\", run 2", "f [Hz]", "K [N/mm]", {5.0}, {900.5}}};
    const std::string csv = curvesToCsv(curves);
    std::vector<std::vector<std::string>> rows;
    std::size_t start = 0;
    for (std::size_t end; (end = csv.find('\n', start)) != std::string::npos; start = end + 1)
        rows.push_back(splitRfc4180(csv.substr(start, end - start)));
    ASSERT_EQ(rows.size(), 4u);
    for (const auto& r : rows) ASSERT_EQ(r.size(), 5u);
    EXPECT_EQ(rows[1][0], "loop x0=0.5mm, f=15Hz");
    EXPECT_EQ(rows[3][0], "rig \"A\", run 2");
    EXPECT_EQ(rows[3][4], "900.5");
}

// A rotational direction's displacement history: an angle column read in deg (rad
// converted), said to be rotational; a length column translational; a bare one unstated.
TEST(Csv, AngleHistoriesAreReadInDegreesAndSaySo) {
    struct Case {
        const char* header;
        double factor;  // file value -> deg or mm
        MeasuredMotion motion;
    };
    for (const Case& c : {Case{"time_s,angle_deg", 1.0, MeasuredMotion::Rotational},
                          Case{"time [s],angle [rad]", 180.0 / kPi, MeasuredMotion::Rotational},
                          Case{"time,twist", 1.0, MeasuredMotion::Rotational},
                          Case{"time,displacement [deg]", 1.0, MeasuredMotion::Rotational},
                          Case{"time,displacement [m]", 1000.0, MeasuredMotion::Translational},
                          Case{"time,disp", 1.0, MeasuredMotion::Unstated}}) {
        const DisplacementHistory h =
            parseDisplacementCsv(std::string(c.header) + "\n0,0\n0.01,0.02\n", "h.csv");
        EXPECT_EQ(h.motion, c.motion) << c.header;
        ASSERT_EQ(h.displacementMm.size(), 2u);
        EXPECT_DOUBLE_EQ(h.displacementMm[1], 0.02 * c.factor) << c.header;
        EXPECT_EQ(h.displacementColumn, 2);
        EXPECT_EQ(motionMismatch(h.motion, h.motionColumn, Direction::X).empty(),
                  c.motion != MeasuredMotion::Rotational)
            << c.header;
    }
}
