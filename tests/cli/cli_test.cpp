// bushing-cli end to end: every subcommand on the default design, and bad input giving
// exit code 2 with a message, without partial output files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/evaluation/runin.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/fit/start_design.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/hydro.hpp"
#include "cli_test_support.hpp"

namespace fs = std::filesystem;

using namespace bushing::test::cli_support;

namespace {

std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir() / name;
    std::ofstream(p) << text;
    return p.string();
}

std::string defaultDesign() {
    static const std::string p = [] {
        const CliRun r = cli("new");
        return write("default.json", r.out);
    }();
    return p;
}

int countLines(const std::string& s) {
    return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

// A CSV the tool wrote without its leading '#' lines (units, notes).
std::string withoutComments(const std::string& csv) {
    std::size_t p = 0;
    while (p < csv.size() && csv[p] == '#') p = csv.find('\n', p) + 1;
    return csv.substr(p);
}

}  // namespace

TEST(Cli, NewPrintsTheDefaultDesign) {
    const CliRun r = cli("new");
    EXPECT_EQ(r.code, 0);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "bushing-design");
    EXPECT_EQ(j["directions"]["x"]["calibration"]["k_qs"], 900.0);
}

TEST(Cli, CheckPassesOnDefaultAndFailsWithExit1) {
    CliRun r = cli("check " + defaultDesign());
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("ok: the design passes every check"), std::string::npos) << r.out;
    auto j = nlohmann::json::parse(slurp(defaultDesign()));
    j["directions"]["x"]["calibration"]["phase_dyn_deg"] = 3.0;
    r = cli("check " + write("bad-phase.json", j.dump()));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.out.find("calibration.phase_dyn_deg"), std::string::npos) << r.out;
}

TEST(Cli, CalibrateJsonReproducesTheCalibrationPoints) {
    const CliRun r = cli("calibrate " + defaultDesign() + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["reproduced"]["k_qs"].get<double>(), 900.0, 0.9);
    EXPECT_NEAR(j["reproduced"]["phase_dyn_deg"].get<double>(), 9.0, 0.02);
    EXPECT_GT(j["parameters"]["friction"]["ffmax_n"].get<double>(), 0.0);
    EXPECT_GE(j["parameters"]["viscous"]["branches"].size(), 8u);
    for (const char* routine : {"qs-phase", "kmax", "original"}) {
        const CliRun t = cli("calibrate " + defaultDesign() + " --routine " + routine);
        EXPECT_EQ(t.code, 0) << routine << t.err;
        EXPECT_NE(t.out.find("friction: Ffmax"), std::string::npos);
    }
}

TEST(Cli, LoopWritesCsvAndJsonSummary) {
    const fs::path out = dir() / "loop.csv";
    const CliRun r =
        cli("loop " + defaultDesign() +
            " --amplitude 0.5 --frequency 15 --points 256 --cycles 2 --json --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["k_dyn"].get<double>(), 1100.0, 1.1);
    EXPECT_NEAR(j["loss_angle_deg"].get<double>(), 9.0, 0.05);
    const double w = j["energy"].get<double>();
    EXPECT_NEAR(w, 3.14159265 * 0.25 * 1100.0 * std::sin(9.0 * 3.14159265 / 180.0), 0.01 * w);
    const std::string csv = withoutComments(slurp(out));
    EXPECT_EQ(csv.rfind("time [s],displacement [mm],force [N]\n", 0), 0u);
    EXPECT_EQ(countLines(csv), 1 + 2 * 256 + 1);
}

TEST(Cli, SweepWritesCsvInBothMethods) {
    for (const char* method : {"frequency", "time"}) {
        const CliRun r =
            cli("sweep " + defaultDesign() +
                " --amplitude 0.5 --fmin 0.1 --fmax 100 --points 12 --method " + method);
        ASSERT_EQ(r.code, 0) << r.err;
        const std::string csv = withoutComments(r.out);
        EXPECT_EQ(csv.rfind("amplitude [mm],frequency [Hz],k_dyn [N/mm],loss_angle [deg]\n", 0),
                  0u);
        EXPECT_EQ(countLines(csv), 13);
    }
}

TEST(Cli, SimulateArbitraryHistory) {
    std::string csv = "time_s,displacement\n";
    for (int i = 0; i <= 200; ++i)
        csv += std::to_string(i * 0.001) + "," + std::to_string(0.5 * std::sin(i * 0.1)) + "\n";
    const std::string in = write("disp.csv", csv);
    const fs::path out = dir() / "force.csv";
    const CliRun r =
        cli("simulate " + defaultDesign() + " --input " + in + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string f = withoutComments(slurp(out));
    EXPECT_EQ(f.rfind("time [s],displacement [mm],force [N]\n", 0), 0u);
    EXPECT_EQ(countLines(f), 202);
}

TEST(Cli, ExportWritesEveryFormat) {
    const fs::path adm = dir() / "b.adm", bus = dir() / "b.bus", csv = dir() / "curves.csv";
    CliRun r = cli("export " + defaultDesign() +
                   " --format adams-field --field-id 5 --i-marker 11 --j-marker 12 --library mylib "
                   "--routine Fsub --units m-N-s --out " +
                   adm.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const auto st = bushing::core::parseAdm(slurp(adm), adm.string());
    // one FIELD per modelled direction, ids counting up
    const auto modelled =
        bushing::core::modelledDirections(bushing::core::loadDesign(defaultDesign()));
    ASSERT_EQ(st.size(), modelled.size());
    for (std::size_t i = 0; i < st.size(); ++i) {
        EXPECT_EQ(st[i].id, 5 + static_cast<int>(i));
        // the par-list's direction code: 1 .. 6 for x .. rz
        EXPECT_EQ(st[i].userConstants.at(3),
                  bushing::core::directionIndex(modelled[i].first) + 1.0);
    }
    EXPECT_EQ(st[0].arguments.at("I"), "11");
    EXPECT_EQ(st[0].arguments.at("ROUTINE"), "mylib::Fsub");
    EXPECT_EQ(st[0].userConstants.at(4), 2.0);       // m-N-s
    EXPECT_EQ(st[0].userConstants.at(5), 600000.0);  // K in N/m
    r = cli("export " + defaultDesign() + " --format adams-bus --out " + bus.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(bus).find("[FX_CURVE]"), std::string::npos);
    r = cli("export " + defaultDesign() + " --format csv --out " + csv.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(slurp(csv).rfind("curve,x_label,y_label,x,y\n", 0), 0u);
    EXPECT_NE(slurp(csv).find("loop x0=0.5mm f=15Hz"), std::string::npos);
}

// Without --direction the curve CSV is of the design's first direction with inputs of its own
// in file order (x, y, z, rx, ry, rz): here y, a translational one, not rx (the first
// name in alphabetical order). A name that is not a direction is a usage error naming it.
TEST(Cli, CsvExportTakesTheFirstDirectionInFileOrder) {
    const bushing::core::Design d = bushing::core::loadDesign(defaultDesign());
    bushing::core::Design yAndRx;
    yAndRx.directions[bushing::core::Direction::Y] = d.directions.at(bushing::core::Direction::X);
    yAndRx.directions[bushing::core::Direction::Rx] = d.directions.at(bushing::core::Direction::Rx);
    const std::string design = (dir() / "y_and_rx.json").string();
    bushing::core::saveDesign(yAndRx, design);
    const fs::path csv = dir() / "first.csv";
    CliRun r = cli("export " + design + " --format csv --out " + csv.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(csv).find("Displacement y [mm]"), std::string::npos);
    EXPECT_EQ(slurp(csv).find("Rotation"), std::string::npos);
    r = cli("export " + design + " --format csv --direction rx --out " + csv.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(csv).find("Rotation"), std::string::npos);
    r = cli("export " + design + " --format csv --direction q --out " + csv.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("unknown direction 'q'"), std::string::npos) << r.err;
    r = cli("export " + design + " --format csv --direction z --out " + csv.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("'z' is not modelled"), std::string::npos) << r.err;
}

// The rows under "[<block>]" of a .bus file up to the next block: (x, F) pairs.
std::vector<std::pair<double, double>> busCurve(const std::string& bus, const std::string& block) {
    std::istringstream in(bus.substr(bus.find("[" + block + "]")));
    std::string line;
    std::getline(in, line);  // [FX_CURVE]
    std::getline(in, line);  // { x  fx }
    std::vector<std::pair<double, double>> out;
    while (std::getline(in, line) && !line.empty() && line[0] == ' ') {
        std::istringstream row(line);
        double x = 0, f = 0;
        if (row >> x >> f) out.emplace_back(x, f);
    }
    return out;
}

// The static curve's range is one rule for the .bus export and the curve CSV: both end at
// the same deflection, and that end lies on the elastic element's straight Kmax part (past
// the cap start, where K + 3 c1 (u - x1)^2 + 3 c2 (u - x2)^2 reaches Kmax), so continuing
// the table beyond its end with its end slope continues the model. The two
// earlier rules (1.25 max(3, x2[, x0]) = 3.75 mm) ended before the default design's cap.
TEST(Cli, BusCurveAndCsvStaticCurveEndOnTheKmaxLine) {
    const fs::path bus = dir() / "range.bus", csv = dir() / "range.csv";
    ASSERT_EQ(cli("export " + defaultDesign() + " --format adams-bus --out " + bus.string()).code,
              0);
    ASSERT_EQ(cli("export " + defaultDesign() + " --format csv --out " + csv.string()).code, 0);
    const bushing::core::ElasticParameters e = bushing::core::loadDesign(defaultDesign())
                                                   .directions.at(bushing::core::Direction::X)
                                                   .elastic;
    double lo = e.x2Mm, hi = 100.0;  // the tangent grows monotonically past x2
    const auto tangent = [&](double u) {
        return e.kNPerMm + 3.0 * e.c1NPerMm3 * (u - e.x1Mm) * (u - e.x1Mm) +
               3.0 * e.c2NPerMm3 * (u - e.x2Mm) * (u - e.x2Mm);
    };
    for (int i = 0; i < 200; ++i)
        (tangent(0.5 * (lo + hi)) < e.kmaxNPerMm ? lo : hi) = 0.5 * (lo + hi);
    const double capStartMm = lo;
    EXPECT_NEAR(capStartMm, 4.45, 0.05);  // the default design's

    const auto curve = busCurve(slurp(bus), "FX_CURVE");
    ASSERT_EQ(curve.size(), 41u);
    const double endMm = curve.back().first;
    EXPECT_EQ(curve.front().first, -endMm);
    EXPECT_GT(endMm, capStartMm);
    // last segment: slope Kmax plus the friction backbone's small tangent there
    const auto& [x1, f1] = curve[curve.size() - 2];
    const auto& [x2, f2] = curve.back();
    ASSERT_GT(x1, capStartMm);
    const double slope = (f2 - f1) / (x2 - x1);
    EXPECT_GT(slope, e.kmaxNPerMm);
    EXPECT_LT(slope, 1.02 * e.kmaxNPerMm);

    // the CSV's static curves end at the same deflection
    std::istringstream rows(slurp(csv));
    std::string line;
    double csvEndMm = 0.0;
    int staticRows = 0;
    while (std::getline(rows, line)) {
        if (line.rfind("static elastic", 0) != 0) continue;
        ++staticRows;
        csvEndMm = std::max(
            csvEndMm, std::stod(line.substr(line.find_last_of(',', line.rfind(',') - 1) + 1)));
    }
    EXPECT_GT(staticRows, 0);
    // the .bus spans at least a vehicle's travel (Adams extrapolates beyond the table)
    EXPECT_EQ(endMm, std::max(csvEndMm, bushing::core::kBusDefaultTravelMm));
}

TEST(Cli, CompareAndFitTheShippedExampleData) {
    const std::string ex = std::string(BUSHING_SOURCE_DIR) + "/resources/examples/";
    CliRun r = cli("compare " + defaultDesign() + " " + ex + "synthetic_loops.csv " + ex +
                   "synthetic_static_triangle.csv " + ex + "synthetic_stiffness_table.csv --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["rows"].size(), 6u + 1u + 65u);
    for (const auto& row : j["rows"])
        EXPECT_LT(std::abs(row["k_dyn_deviation_pct"].get<double>()), 3.0) << row.dump();
    EXPECT_GE(j["by_amplitude"].size(), 5u);
    const fs::path out = dir() / "fitted.json";
    r = cli("fit " + ex + "synthetic_loops.csv --design " + defaultDesign() +
            " --free k_dyn=800:1500,phase_dyn_deg --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("before:"), std::string::npos);
    EXPECT_NE(r.out.find("after:"), std::string::npos);
    EXPECT_EQ(cli("check " + out.string()).code, 0);
}

// The fit says how it ended, in the words of FitOutcome: "converged (<tolerance>..." only
// when a tolerance ended it, "stopped at the evaluation budget (not converged)" when the
// budget did; both with the starts that reached the optimum, and the loop tests' steady and
// from-rest figures before and after.
TEST(Cli, FitSaysConvergedOnlyWhenAToleranceEndedIt) {
    const std::string ex = std::string(BUSHING_SOURCE_DIR) + "/resources/examples/";
    CliRun r = cli("fit " + ex + "synthetic_loops.csv");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::size_t at = r.out.find("\nfit converged (");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
    EXPECT_TRUE(line.find("function tolerance") != std::string::npos ||
                line.find("gradient tolerance") != std::string::npos ||
                line.find("step tolerance") != std::string::npos)
        << line;
    EXPECT_NE(line.find("starts reached the same optimum"), std::string::npos) << line;
    EXPECT_NE(r.out.find("steady loop (weighed)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("from rest (reported)"), std::string::npos) << r.out;

    r = cli("fit " + ex + "synthetic_loops.csv --max-evaluations 25");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.find("fit converged"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("fit stopped at the evaluation budget (not converged)"), std::string::npos)
        << r.out;

    r = cli("fit " + ex + "synthetic_loops.csv --max-evaluations many");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--max-evaluations"), std::string::npos) << r.err;
}

// Issue 22 item 8: a fit to a quasi-static test alone writes a design that says what the data
// did not: K_dyn and phi_dyn assumed (and why), the freed inputs the fit moved fitted, the
// rest of the start read off the data; the FIELD export of that file names the assumed ones.
TEST(Cli, FitOfAQuasiStaticTestWritesWhereEachInputCameFrom) {
    namespace core = bushing::core;
    const std::string loop =
        std::string(BUSHING_SOURCE_DIR) + "/resources/examples/rig/subframe_qs_single_loop.csv";
    const fs::path out = dir() / "qs-fitted.json";
    CliRun r = cli("fit " + loop + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("assumed, not informed by the measured data: K_dyn = "), std::string::npos)
        << r.out;
    const core::Design d = core::loadDesign(out.string());
    const core::DirectionDesign& x = d.directions.at(core::Direction::X);
    EXPECT_EQ(x.originOf("calibration.k_dyn"), core::InputOrigin::Assumed);
    EXPECT_EQ(x.originOf("calibration.phase_dyn_deg"), core::InputOrigin::Assumed);
    // the inputs the data start frees: each fitted when the fit moved it, else read off
    const core::StartDesign s = core::startDesignFromData({core::importMeasuredFile(loop)});
    core::DirectionDesign start = s.design, fitted = x;
    int moved = 0;
    for (const core::FreeInput& f : s.free) {
        const bool changed = *core::designInput(start, f.key) != *core::designInput(fitted, f.key);
        EXPECT_EQ(x.originOf(f.key),
                  changed ? core::InputOrigin::Fitted : core::InputOrigin::ReadOffData)
            << f.key;
        moved += changed;
    }
    EXPECT_GT(moved, 0);
    EXPECT_EQ(x.originOf("calibration.amplitude"), core::InputOrigin::ReadOffData);
    // the loop informs the curve: the default start reads its centre line as a table
    EXPECT_EQ(x.elastic.kind, core::ElasticKind::Table);

    // (the FIELD export does not carry a table yet: the parametric curve's fit is exported)
    const fs::path poly = dir() / "qs-fitted-polynomial.json";
    r = cli("fit " + loop + " --elastic polynomial --out " + poly.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(core::loadDesign(poly.string()).directions.at(core::Direction::X).elastic.kind,
              core::ElasticKind::Polynomial);
    const fs::path adm = dir() / "qs-fitted.adm";
    r = cli("export " + poly.string() + " --format adams-field --out " + adm.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string field = slurp(adm);
    EXPECT_NE(field.find("! ASSUMED, not informed by the measured data: K_dyn = "),
              std::string::npos)
        << field;
    EXPECT_NE(field.find("phi_dyn ="), std::string::npos);
}

// A design with a table curve fitted again from it (fit --design): the table's points come
// back unchanged (the fit scales its sides), the kind stays, and the file checks. --elastic
// names a kind only where the curve is read off the data, and an unknown kind is refused.
TEST(Cli, TableDesignRoundTripsThroughFitDesign) {
    namespace core = bushing::core;
    const std::string loop =
        std::string(BUSHING_SOURCE_DIR) + "/resources/examples/rig/subframe_qs_single_loop.csv";
    const fs::path first = dir() / "table-first.json", second = dir() / "table-second.json";
    CliRun r = cli("fit " + loop + " --elastic table --out " + first.string());
    ASSERT_EQ(r.code, 0) << r.err;
    r = cli("fit " + loop + " --design " + first.string() + " --out " + second.string());
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_EQ(cli("check " + second.string()).code, 0);
    const core::ElasticParameters a =
        core::loadDesign(first.string()).directions.at(core::Direction::X).elastic;
    const core::ElasticParameters b =
        core::loadDesign(second.string()).directions.at(core::Direction::X).elastic;
    ASSERT_EQ(b.kind, core::ElasticKind::Table);
    EXPECT_EQ(a.table, b.table);
    EXPECT_GT(b.scalePos, 0.0);
    EXPECT_GT(b.scaleNeg, 0.0);
    r = cli("fit " + loop + " --design " + first.string() + " --elastic polynomial");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find("--elastic"), std::string::npos) << r.err;
    r = cli("fit " + loop + " --elastic spline");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find("expected table, polynomial or polynomial-asymmetric"), std::string::npos)
        << r.err;
}

// fit --objective kv: eq 4.9 (with friction) on the shipped table's 0.5 mm points, applied
// as a fractional-kv direction that passes check and reproduces the table within 2 %.
TEST(Cli, FitsTheFractionalKelvinVoigtLawAndWritesAFractionalKvDesign) {
    const std::string ex = std::string(BUSHING_SOURCE_DIR) + "/resources/examples/";
    const fs::path out = dir() / "kv.json";
    CliRun r =
        cli("fit " + ex + "synthetic_stiffness_table.csv --objective kv --amplitude 0.5 --out " +
            out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("alpha = "), std::string::npos) << r.out;
    ASSERT_EQ(cli("check " + out.string()).code, 0);
    const auto j = nlohmann::json::parse(slurp(out));
    EXPECT_EQ(j["directions"]["x"]["routine"], "fractional-kv");
    r = cli("compare " + out.string() + " " + ex + "synthetic_stiffness_table.csv --json");
    ASSERT_EQ(r.code, 0) << r.err;
    int checked = 0;
    const auto compared = nlohmann::json::parse(r.out);
    for (const auto& row : compared["rows"]) {
        if (std::abs(row["amplitude"].get<double>() - 0.5) > 1e-9) continue;
        EXPECT_LT(std::abs(row["k_dyn_deviation_pct"].get<double>()), 2.0) << row.dump();
        ++checked;
    }
    EXPECT_GT(checked, 5);
    // points at several amplitudes without --amplitude: refused with the reason
    r = cli("fit " + ex + "synthetic_stiffness_table.csv --objective kv");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("one amplitude"), std::string::npos) << r.err;
}

TEST(Cli, CompareRoutinesOnTheThesisGrid) {
    const CliRun r = cli("compare-routines " + defaultDesign() + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* name : {"exact", "qs-phase", "kmax", "original"}) {
        ASSERT_TRUE(j.contains(name)) << name;
        ASSERT_EQ(j[name].size(), 20u);  // 5 amplitudes x 4 frequencies
    }
    // exact reproduces its calibration point at 0.5 mm and 15 Hz
    int found = 0;
    for (const auto& row : j["exact"]) {
        if (row["amplitude"] == 0.5 && row["frequency_hz"] == 15.0) {
            EXPECT_NEAR(row["k_dyn"].get<double>(), 1100.0, 1.1);
            ++found;
        }
    }
    EXPECT_EQ(found, 1);
}

TEST(Cli, SynthesizeWritesLabelledData) {
    const fs::path out = dir() / "synth.csv";
    const CliRun r =
        cli("synthesize " + defaultDesign() + " --kind table --noise 0 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(slurp(out).rfind("# SYNTHETIC", 0), 0u);
}

struct BadRun {
    const char* name;
    std::string args;
    const char* mustContain;
};

void PrintTo(const BadRun& b, std::ostream* os) {
    *os << b.name;
}

class CliErrors : public ::testing::TestWithParam<BadRun> {};

TEST_P(CliErrors, ExitTwoWithAMessageAndNoOutputFile) {
    const fs::path out = dir() / (std::string(GetParam().name) + ".out");
    fs::remove(out);
    std::string args = GetParam().args;
    const auto pos = args.find("@DESIGN");
    if (pos != std::string::npos) args.replace(pos, 7, defaultDesign());
    const CliRun r = cli(args + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(GetParam().mustContain), std::string::npos) << r.err;
    EXPECT_EQ(countLines(r.err) >= 1, true);
    EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliErrors,
    ::testing::Values(
        BadRun{"malformed_json",
               "loop " +
                   write("broken.json",
                         "{\n \"format\": \"bushing-design\",\n \"version\": 1\n \"x\": 2}") +
                   " --amplitude 0.5 --frequency 15",
               "broken.json:4:"},
        BadRun{"missing_file", "loop /nonexistent/d.json --amplitude 0.5 --frequency 15",
               "/nonexistent/d.json"},
        BadRun{
            "bad_key",
            "loop " +
                write(
                    "badkey.json",
                    R"({"format":"bushing-design","version":1,"directions":{"x":{"elastic":{"kk":1}}}})") +
                " --amplitude 0.5 --frequency 15",
            "directions.x.elastic.kk"},
        BadRun{"ragged_csv",
               "simulate @DESIGN --input " + write("ragged.csv", "time_s,displacement\n0,0\n0.1\n"),
               "ragged.csv:3"},
        BadRun{"bad_number_arg", "loop @DESIGN --amplitude abc --frequency 15", "--amplitude"},
        BadRun{"missing_arg", "loop @DESIGN --frequency 15", "--amplitude"},
        BadRun{"unknown_option", "sweep @DESIGN --amplitude 0.5 --fmin 1 --fmax 10 --colour red",
               "--colour"},
        BadRun{"bad_routine", "loop @DESIGN --amplitude 0.5 --frequency 15 --routine magic",
               "magic"},
        BadRun{
            "export_errors",
            "export " +
                write(
                    "infeasible2.json",
                    R"({"format":"bushing-design","version":1,"directions":{"x":{"calibration":{"phase_dyn_deg":3}}}})") +
                " --format adams-field",
            "export refused"},
        BadRun{"export_units", "export @DESIGN --format adams-field --units inch", "--units"},
        BadRun{"export_format", "export @DESIGN --format nastran", "--format"},
        BadRun{"compare_bad_csv",
               "compare @DESIGN " + write("bad-loop.csv", "time,disp,force\n0,0,0\n0.1,zz,1\n"),
               "bad-loop.csv:3:2"},
        BadRun{"fit_bad_free",
               "fit " + std::string(BUSHING_SOURCE_DIR) +
                   "/resources/examples/synthetic_stiffness_table.csv --free nonsense",
               "nonsense"},
        BadRun{"synth_kind", "synthesize @DESIGN --kind music", "--kind"},
        BadRun{
            "infeasible",
            "loop " +
                write(
                    "infeasible.json",
                    R"({"format":"bushing-design","version":1,"directions":{"x":{"calibration":{"phase_dyn_deg":3}}}})") +
                " --amplitude 0.5 --frequency 15",
            "phase_dyn_deg"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(Cli, FailedRunKeepsAnExistingOutputFile) {
    const std::string out = write("keep.csv", "previous\n");
    const CliRun r = cli("simulate " + defaultDesign() + " --input " +
                         write("nan.csv", "time_s,displacement\n0,nan\n") + " --out " + out);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(slurp(out), "previous\n");
}

TEST(Cli, UnknownCommandAndNoArguments) {
    EXPECT_EQ(cli("frobnicate").code, 2);
    EXPECT_EQ(cli("").code, 2);
    EXPECT_EQ(cli("--help").code, 0);
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// The default design with a rubber rz (x's inputs read as deg, N*mm) and a hydro y.
std::string rotationalDesign() {
    static const std::string p = [] {
        bushing::core::Design d = bushing::core::loadDesign(defaultDesign());
        d.sameAs.clear();
        d.directions[bushing::core::Direction::Rz] = d.directions.at(bushing::core::Direction::X);
        bushing::core::DirectionDesign hydro;
        hydro.type = bushing::core::BushingType::Hydro;
        d.directions[bushing::core::Direction::Y] = hydro;
        const std::string path = (dir() / "rotational.json").string();
        bushing::core::saveDesign(d, path);
        return path;
    }();
    return p;
}

bool has(const std::string& text, const std::string& what) {
    return text.find(what) != std::string::npos;
}

}  // namespace

// A rotational loop's energy per cycle is the loop area T x theta [N*mm*deg] converted to
// N*mm: pi theta0^2 |K*| sin(delta) * pi/180, theta0 in deg, |K*| in N*mm/deg.
struct RotationalLoop {
    double amplitudeDeg, frequencyHz;
};
class CliRotationalLoop : public ::testing::TestWithParam<RotationalLoop> {};
TEST_P(CliRotationalLoop, EnergyIsTheLoopAreaInNmm) {
    const auto [amp, freq] = GetParam();
    const CliRun r = cli("loop " + rotationalDesign() + " --direction rz --amplitude " +
                         std::to_string(amp) + " --frequency " + std::to_string(freq) + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const double k = j["k_dyn"].get<double>(), delta = j["loss_angle_deg"].get<double>();
    const double expected = kPi * amp * amp * k * std::sin(delta * kPi / 180.0) * kPi / 180.0;
    EXPECT_NEAR(j["energy"].get<double>(), expected, 1e-3 * expected);
    EXPECT_EQ(j["units"]["displacement"], "deg");
    EXPECT_EQ(j["units"]["force"], "N*mm");
    EXPECT_EQ(j["units"]["stiffness"], "N*mm/deg");
    EXPECT_EQ(j["units"]["energy"], "N*mm");
    // the same loop in x (translational: no conversion)
    const CliRun x = cli("loop " + rotationalDesign() + " --direction x --amplitude " +
                         std::to_string(amp) + " --frequency " + std::to_string(freq) + " --json");
    const auto jx = nlohmann::json::parse(x.out);
    EXPECT_NEAR(jx["energy"].get<double>() * kPi / 180.0, j["energy"].get<double>(),
                1e-9 * jx["energy"].get<double>());
}
INSTANTIATE_TEST_SUITE_P(Cases, CliRotationalLoop,
                         ::testing::Values(RotationalLoop{0.5, 15.0}, RotationalLoop{2.0, 15.0},
                                           RotationalLoop{1.0, 0.5}),
                         [](const auto& p) {
                             return "x0_" +
                                    std::to_string(static_cast<int>(p.param.amplitudeDeg * 10)) +
                                    "_tenths_deg_f_" +
                                    std::to_string(static_cast<int>(p.param.frequencyHz * 10)) +
                                    "_tenths_hz";
                         });

// Every output on a rotational direction names deg, N*mm and N*mm/deg, never mm or N/mm.
TEST(Cli, RotationalDirectionIsLabelledInEveryOutput) {
    const std::string d = rotationalDesign();
    CliRun r = cli("calibrate " + d + " --direction rz");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "K = 600 N*mm/deg")) << r.out;
    EXPECT_TRUE(has(r.out, "x1 = 1 deg")) << r.out;
    EXPECT_TRUE(has(r.out, " N*mm/deg^3")) << r.out;
    EXPECT_TRUE(has(r.out, "Ffmax = ") && has(r.out, " N*mm, x2 = ")) << r.out;
    EXPECT_FALSE(has(r.out, " N/mm") || has(r.out, " mm,") || has(r.out, " mm:")) << r.out;
    r = cli("loop " + d + " --direction rz --amplitude 2 --frequency 15");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "time [s],angle [deg],torque [N*mm]\n")) << r.out.substr(0, 200);
    EXPECT_TRUE(has(r.err, "x0 = 2 deg") && has(r.err, "N*mm/deg")) << r.err;
    r = cli("sweep " + d + " --direction rz --amplitude 2 --fmin 1 --fmax 10 --points 3");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "amplitude [deg],") && has(r.out, "k_dyn [N*mm/deg]")) << r.out;
    EXPECT_TRUE(has(r.err, "x0 = 2 deg")) << r.err;
    r = cli("compare-routines " + d + " --direction rz");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "K_dyn [N*mm/deg]") && has(r.out, "x0 [deg]")) << r.out;
    EXPECT_FALSE(has(r.out, "[mm]") || has(r.out, "[N/mm]")) << r.out;
    r = cli("export " + d + " --direction rz --format csv --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "[deg]") && has(r.out, "N·mm")) << r.out.substr(0, 300);
    EXPECT_FALSE(has(r.out, "[mm]")) << r.out.substr(0, 300);
    // check's warnings: x0 beyond x1 warns, in deg
    auto j = nlohmann::json::parse(slurp(d));
    j["directions"]["rz"]["calibration"]["amplitude"] = 2.0;
    const std::string warned = write("rz-warned.json", j.dump());
    for (const std::string& args : {"check " + warned + " --direction rz", "check " + warned}) {
        r = cli(args);
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_TRUE(has(r.out, "x0 (2 deg)") && has(r.out, "x1 = 1 deg")) << r.out;
        EXPECT_FALSE(has(r.out, " mm")) << r.out;
    }
}

// calibrate shows each type's own derived numbers: linear k and c = k tan(delta) / w; hydro
// k_b = k_high - k_static, the track mass in N*s^2/mm, its damping and the reproduced peak.
TEST(Cli, CalibratePrintsEachTypesOwnModel) {
    const std::string d = rotationalDesign();
    CliRun r = cli("calibrate " + d + " --direction y --json");
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    const bushing::core::HydroInputs h;  // the defaults the design holds
    EXPECT_EQ(j["type"], "hydro");
    EXPECT_NEAR(j["hydro"]["k_b"].get<double>(), h.kHighNPerMm - h.kStaticNPerMm, 1e-9);
    EXPECT_NEAR(j["hydro"]["reproduced_peak_frequency_hz"].get<double>(), h.peakFrequencyHz,
                0.01 * h.peakFrequencyHz);
    EXPECT_NEAR(j["hydro"]["reproduced_peak_loss_angle_deg"].get<double>(), h.peakLossAngleDeg,
                0.2);
    EXPECT_EQ(j["units"]["track_mass"], "N*s^2/mm");
    EXPECT_FALSE(j.contains("parameters"));
    r = cli("calibrate " + d + " --direction y");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "track mass m = ") && has(r.out, "N*s^2/mm")) << r.out;
    EXPECT_TRUE(has(r.out, "reproduced loss-angle peak")) << r.out;
    EXPECT_FALSE(has(r.out, "Ffmax") || has(r.out, "alpha")) << r.out;

    // rx of the default design is linear, given by a loss angle at a frequency
    const auto lin = bushing::core::loadDesign(d).directions.at(bushing::core::Direction::Rx);
    ASSERT_EQ(lin.type, bushing::core::BushingType::Linear);
    r = cli("calibrate " + d + " --direction rx --json");
    ASSERT_EQ(r.code, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    const double c = lin.linear.byLossAngle
                         ? lin.linear.kNPerMm * std::tan(lin.linear.lossAngleDeg * kPi / 180.0) /
                               (2.0 * kPi * lin.linear.frequencyHz)
                         : lin.linear.cNsPerMm;
    EXPECT_NEAR(j["linear"]["k"].get<double>(), lin.linear.kNPerMm, 1e-9);
    EXPECT_NEAR(j["linear"]["c"].get<double>(), c, 1e-9 * c + 1e-12);
    EXPECT_EQ(j["units"]["damping"], "N*mm*s/deg");
    r = cli("calibrate " + d + " --direction rx");
    EXPECT_TRUE(has(r.out, "N*mm*s/deg") && has(r.out, "linear:")) << r.out;
    EXPECT_FALSE(has(r.out, "Ffmax") || has(r.out, "routine exact")) << r.out;

    // rubber: the branch count as the design and the FIELD carry it
    r = cli("calibrate " + d + " --direction x");
    EXPECT_TRUE(has(r.out, "realised by 16 Maxwell branches")) << r.out;
    for (const char* routine : {"variable-frequency", "fractional-kv"}) {
        r = cli("calibrate " + d + " --direction x --routine " + routine);
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_TRUE(has(r.out, "16")) << r.out;
        EXPECT_FALSE(has(r.out, "0 Maxwell branches")) << r.out;
    }
}

TEST(Cli, EverySubcommandHasItsOwnHelp) {
    for (const char* cmd : {"new", "check", "calibrate", "loop", "sweep", "simulate", "export",
                            "compare", "fit", "compare-routines", "synthesize"}) {
        const CliRun r = cli(std::string(cmd) + " --help");
        EXPECT_EQ(r.code, 0) << cmd << r.err;
        EXPECT_EQ(r.out.rfind(std::string("Usage: bushing-cli ") + cmd, 0), 0u) << cmd << r.out;
        EXPECT_TRUE(r.err.empty()) << cmd << r.err;
    }
}

// The tool's own files read back through its own readers.
TEST(Cli, OwnOutputFilesReadBack) {
    const std::string d = defaultDesign();
    // loop --out (one period) -> compare: the model against its own loop
    const fs::path loop = dir() / "own-loop.csv";
    ASSERT_EQ(cli("loop " + d + " --amplitude 0.5 --frequency 15 --out " + loop.string()).code, 0);
    CliRun r = cli("compare " + d + " " + loop.string() + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["rows"].size(), 1u);
    EXPECT_NEAR(j["rows"][0]["amplitude"].get<double>(), 0.5, 1e-6);
    EXPECT_NEAR(j["rows"][0]["frequency_hz"].get<double>(), 15.0, 1e-6);
    EXPECT_LT(std::abs(j["rows"][0]["k_dyn_deviation_pct"].get<double>()), 0.05);
    EXPECT_LT(std::abs(j["rows"][0]["loss_angle_difference_deg"].get<double>()), 0.01);
    // simulate output -> simulate --input and the measured importer
    const fs::path sim = dir() / "own-sim.csv", sim2 = dir() / "own-sim2.csv";
    ASSERT_EQ(cli("simulate " + d + " --input " + loop.string() + " --out " + sim.string()).code,
              0);
    r = cli("simulate " + d + " --input " + sim.string() + " --out " + sim2.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(countLines(withoutComments(slurp(sim2))), countLines(withoutComments(slurp(sim))));
    r = cli("compare " + d + " " + sim.string() + " --json");
    EXPECT_EQ(r.code, 0) << r.err;
    // export csv -> every row has five cells and numeric x, y
    r = cli("export " + d + " --format csv --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream rows(r.out);
    std::string line;
    std::getline(rows, line);
    EXPECT_EQ(line, "curve,x_label,y_label,x,y");
    int n = 0;
    while (std::getline(rows, line)) {
        const auto last = line.rfind(','), before = line.rfind(',', last - 1);
        ASSERT_NE(before, std::string::npos) << line;
        std::size_t used = 0;
        std::stod(line.substr(before + 1, last - before - 1), &used);
        EXPECT_EQ(used, last - before - 1) << line;
        EXPECT_TRUE(std::isfinite(std::stod(line.substr(last + 1)))) << line;
        ++n;
    }
    EXPECT_GT(n, 100);
    // --out - writes to standard output and creates no file named "-"
    const fs::path cwd = fs::current_path();
    fs::current_path(dir());
    r = cli("sweep " + d + " --amplitude 0.5 --fmin 0.1 --fmax 100 --points 4 --out -");
    fs::current_path(cwd);
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(has(r.out, "frequency [Hz],k_dyn [N/mm]"));
    EXPECT_FALSE(fs::exists(dir() / "-"));
    // decade points print as decades, not 0.9999999999999999
    EXPECT_TRUE(has(r.out, ",1,") && has(r.out, ",10,") && has(r.out, ",100,")) << r.out;
}

// The headers carry the units (no comment line): a sweep reads back as a stiffness table,
// and a rotational direction's loop as a rotational test (angle, torque), refused for x.
TEST(Cli, UnitsInTheHeaderReadBackByTheImporter) {
    const std::string d = defaultDesign();
    const fs::path sweep = dir() / "own-sweep.csv", loop = dir() / "own-loop-rz.csv";
    CliRun r = cli("sweep " + d + " --amplitude 0.5 --fmin 1 --fmax 50 --points 4 --out " +
                   sweep.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "# sweep of direction x at x0 = 0.5 mm")) << r.out;
    EXPECT_NE(slurp(sweep)[0], '#');
    r = cli("compare " + d + " " + sweep.string() + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["rows"].size(), 4u);
    for (const auto& row : j["rows"]) {
        EXPECT_EQ(row["kind"], "table");
        EXPECT_NEAR(row["amplitude"].get<double>(), 0.5, 1e-12);
        EXPECT_LT(std::abs(row["k_dyn_deviation_pct"].get<double>()), 1e-6) << row.dump();
    }
    ASSERT_EQ(
        cli("loop " + d + " --direction rz --amplitude 0.5 --frequency 15 --out " + loop.string())
            .code,
        0);
    EXPECT_EQ(slurp(loop).rfind("time [s],angle [deg],torque [N*mm]\n", 0), 0u);
    r = cli("compare " + d + " " + loop.string() + " --direction rz --json");
    ASSERT_EQ(r.code, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["rows"].size(), 1u);
    EXPECT_LT(std::abs(j["rows"][0]["k_dyn_deviation_pct"].get<double>()), 0.05);
    r = cli("compare " + d + " " + loop.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "use it with rx, ry or rz")) << r.err;
}

// simulate --input reads headers and units as the measured importer does: the same history
// in m and ms gives the same forces as in mm and s.
TEST(Cli, SimulateReadsTheImportersUnits) {
    std::string mm = "time_s,displacement\n", m = "time [ms];displacement [m]\n";
    for (int i = 0; i <= 100; ++i) {
        const double t = i * 0.002, x = 0.5 * std::sin(2 * kPi * 5 * t);
        char b[128];
        std::snprintf(b, sizeof b, "%.17g,%.17g\n", t, x);
        mm += b;
        std::snprintf(b, sizeof b, "%.17g;%.17g\n", t * 1000.0, x / 1000.0);
        std::string row = b;
        std::replace(row.begin(), row.end(), '.', ',');  // decimal comma with ';'
        m += row;
    }
    const CliRun a = cli("simulate " + defaultDesign() + " --input " + write("h-mm.csv", mm));
    const CliRun b = cli("simulate " + defaultDesign() + " --input " + write("h-m.csv", m));
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    std::istringstream ra(withoutComments(a.out)), rb(withoutComments(b.out));
    std::string la, lb;
    int rows = 0;
    while (std::getline(ra, la) && std::getline(rb, lb)) {
        if (rows++ == 0) continue;
        const double fa = std::stod(la.substr(la.rfind(',') + 1)),
                     fb = std::stod(lb.substr(lb.rfind(',') + 1));
        EXPECT_NEAR(fa, fb, 1e-6 * (1.0 + std::abs(fa))) << la << " / " << lb;
    }
    EXPECT_EQ(rows, 102);
    const CliRun bad = cli("simulate " + defaultDesign() + " --input " +
                           write("h-bad.csv", "time_s,displacement [furlong]\n0,0\n1,1\n"));
    EXPECT_EQ(bad.code, 2);
    EXPECT_TRUE(has(bad.err, "furlong")) << bad.err;
}

TEST(Cli, ExportRefusesEqualMarkersAndBusUnits) {
    CliRun r = cli("export " + defaultDesign() +
                   " --format adams-field --i-marker 2001 --j-marker 2001 --out -");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "2001")) << r.err;
    r = cli("export " + defaultDesign() + " --format adams-bus --units m-N-s --out -");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "mm-N-s")) << r.err;
    r = cli("export " + defaultDesign() + " --format adams-field --units m-N-s --out -");
    EXPECT_EQ(r.code, 0) << r.err;
}

// --free of an input the routine does not read (ffmax under exact) is refused with the key.
TEST(Cli, FitRefusesFreeingAnInputTheRoutineIgnores) {
    const std::string ex = std::string(BUSHING_SOURCE_DIR) + "/resources/examples/";
    const CliRun r = cli("fit " + ex + "synthetic_loops.csv --design " + defaultDesign() +
                         " --free ffmax,k_dyn");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "calibration.ffmax") && has(r.err, "not read by routine exact"))
        << r.err;
}

// A long test name is cut in the middle in the compare table: the file's own name (its end)
// stays legible.
TEST(Cli, CompareTableKeepsTheEndOfLongNames) {
    const fs::path sub = dir() / "a_rather_long_directory_of_rig_records";
    fs::create_directories(sub);
    const fs::path loop = sub / "front_lca_run_0042.csv";
    ASSERT_EQ(
        cli("loop " + defaultDesign() + " --amplitude 0.5 --frequency 15 --out " + loop.string())
            .code,
        0);
    const CliRun r = cli("compare " + defaultDesign() + " " + loop.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "...") && has(r.out, "front_lca_run_0042.csv")) << r.out;
}

// `runin`: the first cycles from rest per cycle, with the count the core gives, the record
// from rest, JSON, the start from a turning point, a rotational direction's units, bad input.
TEST(Cli, RunInPrintsTheCyclesFromRestAndTheCountOfTheCore) {
    const fs::path record = dir() / "runin.csv";
    CliRun r = cli("runin " + defaultDesign() + " --cycles 12 --json --out " + record.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    bushing::core::RunInRequest q;
    q.cycles = 12;
    const bushing::core::RunIn core = bushing::core::runInFromRest(
        bushing::core::defaultDesign().directions.at(bushing::core::Direction::X), q);
    ASSERT_TRUE(core.cyclesToSteady.has_value());
    EXPECT_EQ(j["cycles_to_steady"].get<int>(), *core.cyclesToSteady);
    ASSERT_TRUE(core.loopCyclesToSteady.has_value());
    EXPECT_EQ(j["loop_cycles_to_steady"].get<int>(), *core.loopCyclesToSteady);
    EXPECT_EQ(j["start"], "centre");
    EXPECT_EQ(j["frequency_hz"].get<double>(), 15.0);
    EXPECT_EQ(j["amplitude"].get<double>(), 0.5);
    ASSERT_EQ(j["cycles"].size(), 12u);
    EXPECT_NEAR(j["cycles"][11]["k_dyn"].get<double>(), j["steady"]["k_dyn"].get<double>(),
                0.01 * j["steady"]["k_dyn"].get<double>());
    EXPECT_NEAR(j["steady"]["k_dyn"].get<double>(), 1100.0, 1.1);
    const std::string csv = withoutComments(slurp(record));
    EXPECT_EQ(csv.rfind("time [s],displacement [mm],force [N]\n", 0), 0u);
    EXPECT_EQ(countLines(csv), 1 + 12 * 1024 + 1);

    // the table: a row per cycle, the steady row and the count
    r = cli("runin " + defaultDesign() + " --cycles 12 --start turning-point");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(
        r.out, "cycle,k_dyn,dk_pct,loss_angle_deg,d_loss_deg,mean_force,max_force_difference\n"))
        << r.out;
    EXPECT_TRUE(has(r.out, "# the loop itself ")) << r.out;
    EXPECT_TRUE(has(r.out, "\n12,") && has(r.out, "\nsteady,")) << r.out;
    EXPECT_TRUE(has(r.out, "x = -0.5 cos(2 pi f t) mm")) << r.out;
    EXPECT_TRUE(has(r.out, "# K_dyn within 1 % of steady after ")) << r.out;
    EXPECT_TRUE(has(r.out, "friction element alone")) << r.out;

    // a rotational direction in its units
    r = cli("runin " + defaultDesign() + " --direction rz --cycles 3");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "k_dyn in N*mm/deg") && has(r.out, "max force difference in N*mm"))
        << r.out;
    EXPECT_TRUE(has(r.out, "after 1 cycle (")) << r.out;  // a spring and a damper: no run-in

    // bad input: exit 2 with what to change
    r = cli("runin " + defaultDesign() + " --start middle");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "--start")) << r.err;
    r = cli("runin " + defaultDesign() + " --cycles 0");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "--cycles")) << r.err;
    r = cli("runin " + defaultDesign() + " --amplitude -1");
    EXPECT_EQ(r.code, 2);
    r = cli("runin --help");
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(has(r.out, "Usage: bushing-cli runin ")) << r.out;
}

// A rotational direction's data: synthesize writes angle and torque columns, compare and
// fit take them for rx and refuse them for x with the file, the column and what to do.
TEST(Cli, RotationalMeasuredDataGoesWithARotationalDirection) {
    const fs::path csv = dir() / "rx_loops.csv";
    CliRun r = cli("synthesize " + defaultDesign() +
                   " --direction rx --kind loops --noise 0 --out " + csv.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(csv).find("test,time_s,angle_deg,torque_nmm\n"), std::string::npos);
    r = cli("compare " + defaultDesign() + " " + csv.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("rx_loops.csv:2: its column 'angle_deg'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("use it with rx, ry or rz"), std::string::npos) << r.err;
    r = cli("compare " + defaultDesign() + " " + csv.string() + " --direction rx --json");
    ASSERT_EQ(r.code, 0) << r.err;
    // the design's own rx direction made the data: it reproduces them
    const auto compared = nlohmann::json::parse(r.out);
    ASSERT_EQ(compared["rows"].size(), 6u);
    for (const auto& row : compared["rows"])
        EXPECT_LT(std::abs(row["k_dyn_deviation_pct"].get<double>()), 1.0) << row.dump();
    r = cli("fit " + csv.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("unless --direction names another"), std::string::npos) << r.err;
    // translational data for a rotational direction: refused the other way round
    const std::string ex = std::string(BUSHING_SOURCE_DIR) + "/resources/examples/";
    r = cli("compare " + defaultDesign() + " " + ex + "synthetic_loops.csv --direction ry");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("use it with x, y or z"), std::string::npos) << r.err;
}

// compare --json: the direction and its units with the rows; a rotational direction's
// energies in N*mm (the loop area in N*mm*deg converted by pi/180), as `loop` gives them.
TEST(Cli, CompareJsonCarriesTheDirectionsUnits) {
    const fs::path csv = dir() / "rz_loops.csv";
    ASSERT_EQ(cli("synthesize " + defaultDesign() +
                  " --direction rz --kind loops --noise 0 --out " + csv.string())
                  .code,
              0);
    const CliRun r =
        cli("compare " + defaultDesign() + " " + csv.string() + " --direction rz --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["direction"], "rz");
    EXPECT_EQ(j["units"]["stiffness"], "N*mm/deg");
    EXPECT_EQ(j["units"]["energy"], "N*mm");
    // the measured 0.5 deg, 15 Hz test's energy against the model's own loop there
    bool found = false;
    for (const auto& row : j["rows"]) {
        if (std::abs(row["amplitude"].get<double>() - 0.5) > 0.01 ||
            std::abs(row["frequency_hz"].get<double>() - 15.0) > 0.1)
            continue;
        found = true;
        const CliRun loop = cli("loop " + defaultDesign() +
                                " --direction rz --amplitude 0.5 --frequency 15 --json");
        ASSERT_EQ(loop.code, 0) << loop.err;
        const double energy = nlohmann::json::parse(loop.out)["energy"].get<double>();
        EXPECT_NEAR(row["energy_model"].get<double>(), energy, 0.02 * energy) << row.dump();
    }
    EXPECT_TRUE(found);
}

// simulate --input: an angle history goes with a rotational direction only.
TEST(Cli, SimulateTakesAnAngleHistoryForARotationalDirectionOnly) {
    std::string csv = "time_s,angle_deg\n";
    for (int k = 0; k <= 100; ++k)
        csv += std::to_string(k * 0.01) + "," + std::to_string(0.5 * std::sin(k * 0.3)) + "\n";
    const std::string path = write("angles.csv", csv);
    CliRun r = cli("simulate " + defaultDesign() + " --input " + path);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("angles.csv:1:2: its column 'angle_deg'"), std::string::npos) << r.err;
    r = cli("simulate " + defaultDesign() + " --direction rx --input " + path + " --out -");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("time [s],angle [deg],torque [N*mm]"), std::string::npos)
        << r.out.substr(0, 300);
}

// The help CLI11 writes from each command's rows: `help CMD` is `CMD --help`, every option
// the usage line names has its line in the option table, no line is wider than 79 columns
// (help2man and a terminal), and the top-level help lists every command.
TEST(CliHelp, EveryCommandsHelpIsGeneratedFromItsOptions) {
    const CliRun top = cli("--help");
    ASSERT_EQ(top.code, 0);
    for (const char* cmd :
         {"new", "check", "calibrate", "loop", "sweep", "simulate", "runin", "export", "compare",
          "fit", "compare-routines", "synthesize", "datasheet"}) {
        const CliRun r = cli(std::string(cmd) + " --help");
        ASSERT_EQ(r.code, 0) << cmd;
        EXPECT_EQ(cli(std::string("help ") + cmd).out, r.out) << cmd;
        EXPECT_TRUE(
            has(top.out, std::string("\n  ") + cmd + (std::string(cmd) == "new" ? "\n" : " ")))
            << cmd;
        std::istringstream lines(r.out);
        std::string line, usage;
        bool inUsage = true;
        while (std::getline(lines, line)) {
            EXPECT_LE(line.size(), 79u) << cmd << ": " << line;
            if (line.empty()) inUsage = false;
            if (inUsage) usage += line + " ";
        }
        for (std::size_t p = usage.find("--"); p != std::string::npos;
             p = usage.find("--", p + 2)) {
            const std::string option = usage.substr(p, usage.find_first_of(" ]", p) - p);
            EXPECT_TRUE(has(r.out, "\n  " + option + " ")) << cmd << ": " << option << "\n"
                                                           << r.out;
        }
    }
    std::istringstream lines(top.out);
    std::string line;
    while (std::getline(lines, line)) EXPECT_LE(line.size(), 79u) << line;
}

// CLI11's own parse errors: exit 2 as every usage error, the option named, the usage hint.
TEST(CliHelp, ParseErrorsNameTheOptionAndExitTwo) {
    const std::string d = defaultDesign();
    CliRun r = cli("loop " + d + " --frequency 15 --amplitude");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "--amplitude")) << r.err;
    EXPECT_TRUE(has(r.err, "run 'bushing-cli --help' for usage")) << r.err;
    r = cli("check " + d + " --routine kmax --routine exact");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "--routine given twice")) << r.err;
    r = cli("check " + d + " --colour=red");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "unknown option '--colour=red' for 'check'")) << r.err;
    r = cli("check " + d + " --direction=rz");  // --name=value as --name value
    EXPECT_EQ(r.code, 0) << r.err;
    r = cli("help frobnicate");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "unknown command 'frobnicate'")) << r.err;
    r = cli("--version");
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.out.rfind("bushing-cli ", 0), 0u) << r.out;
    r = cli("");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(has(r.err, "Usage: bushing-cli COMMAND")) << r.err;
}
