#include "bushing/ui/curve_csv.hpp"

#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/ui/main_window.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

std::vector<std::vector<std::string>> parseRows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells(1);
        for (char c : line) {
            if (c == ',')
                cells.emplace_back();
            else
                cells.back() += c;
        }
        rows.push_back(cells);
    }
    return rows;
}

PlotAxes axes() {
    PlotAxes a;
    a.title = QStringLiteral("Static curve");
    a.xLabel = QStringLiteral("Deflection x [mm]");
    a.yLabel = QStringLiteral("Force F [N]");
    a.y2Label = QStringLiteral("Tangent stiffness [N/mm]");
    return a;
}

// The project's curve layout, numbers bit-exact, names that cannot break the columns.
TEST(CurveCsv, NumbersReadBackExactlyInTheProjectLayout) {
    PlotContent c;
    Series s;
    s.name = QStringLiteral("15 Hz, 0.5 mm\n(calibration)");
    s.x = {-0.5, 0.1 + 0.2, 1.0 / 3.0, 1e-300};
    s.y = {-123.456, 0.0, 6.02214076e23, -2.5e-7};
    c.series.push_back(s);
    const auto rows = parseRows(core::curvesToCsv(plottedCurves(axes(), c)));
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"curve", "x_label", "y_label", "x", "y"}));
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        ASSERT_EQ(rows[i + 1].size(), 5u) << i;
        EXPECT_EQ(rows[i + 1][0], "Static curve: 15 Hz; 0.5 mm (calibration)");
        EXPECT_EQ(rows[i + 1][1], "Deflection x [mm]");
        EXPECT_EQ(rows[i + 1][2], "Force F [N]");
        EXPECT_EQ(std::stod(rows[i + 1][3]), s.x[i]);  // bit-exact
        EXPECT_EQ(std::stod(rows[i + 1][4]), s.y[i]);
    }
}

TEST(CurveCsv, RightAxisSeriesCarryTheRightAxisLabel) {
    PlotContent c;
    Series force;
    force.name = QStringLiteral("elastic");
    force.x = {0.0, 1.0};
    force.y = {0.0, 600.0};
    Series tangent = force;
    tangent.name = QStringLiteral("tangent");
    tangent.y = {600.0, 600.0};
    tangent.rightAxis = true;
    c.series = {force, tangent};
    const auto curves = plottedCurves(axes(), c);
    ASSERT_EQ(curves.size(), 2u);
    EXPECT_EQ(curves[0].yLabel, "Force F [N]");
    EXPECT_EQ(curves[1].yLabel, "Tangent stiffness [N/mm]");
    EXPECT_EQ(curves[1].y, tangent.y);
}

TEST(CurveCsv, StaleSeriesAreMarkedAsTheLastValidModel) {
    PlotContent c;
    Series s;
    s.name = QStringLiteral("elastic + friction backbone");
    s.x = {0.0};
    s.y = {0.0};
    s.stale = true;
    c.series.push_back(s);
    EXPECT_EQ(plottedCurves(axes(), c).front().name,
              "Static curve: elastic + friction backbone (last valid model)");
}

TEST(CurveCsv, WritesThroughQSaveFile) {
    QTemporaryDir dir;
    PlotContent c;
    Series s;
    s.name = QStringLiteral("a");
    s.x = {1.0};
    s.y = {2.0};
    c.series.push_back(s);
    const QString path = dir.filePath(QStringLiteral("a.csv"));
    QString error;
    ASSERT_TRUE(writeCurvesCsv(path, plottedCurves(axes(), c), &error)) << error.toStdString();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll().toStdString(),
              "curve,x_label,y_label,x,y\nStatic curve: a,Deflection x [mm],Force F [N],1,2\n");
    EXPECT_FALSE(writeCurvesCsv(dir.filePath(QStringLiteral("missing/a.csv")),
                                plottedCurves(axes(), c), &error));
    EXPECT_FALSE(error.isEmpty());
}

// ---- the designer's Export CSV and `bushing-cli export --format csv` ----

struct ParsedCurve {
    std::string xLabel, yLabel;
    std::vector<double> x, y;
};

// One record of the curve layout (RFC 4180: quoted fields, doubled quotes).
std::vector<std::string> splitRecord(const std::string& line) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
            cells.back() += '"';
            ++i;
        } else if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            cells.emplace_back();
        } else {
            cells.back() += c;
        }
    }
    return cells;
}

// curve name -> its points, from a file in the curve layout.
std::map<std::string, ParsedCurve> readCurves(const QString& path) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    std::istringstream in(f.readAll().toStdString());
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "curve,x_label,y_label,x,y");
    std::map<std::string, ParsedCurve> out;
    while (std::getline(in, line)) {
        const std::vector<std::string> cells = splitRecord(line);
        EXPECT_EQ(cells.size(), 5u) << line;
        if (cells.size() != 5) continue;
        ParsedCurve& c = out[cells[0]];
        c.xLabel = cells[1];
        c.yLabel = cells[2];
        c.x.push_back(std::stod(cells[3]));
        c.y.push_back(std::stod(cells[4]));
    }
    return out;
}

class SameCurvesInBothExports : public ::testing::TestWithParam<const char*> {};

// The same design exported by the CLI and by the designer (Export > All Plotted Curves):
// every curve the CLI writes is one the designer writes, point for point, with the same
// axis labels, and every model curve the designer plots is one the CLI writes (the
// designer adds only the calibration inputs as markers). A rubber direction and a
// rotational linear one of the default design.
TEST_P(SameCurvesInBothExports, PointForPoint) {
    const std::string direction = GetParam();
    QTemporaryDir dir;
    const QString design = dir.filePath(QStringLiteral("design.json"));
    core::saveDesign(core::defaultDesign(), design.toStdString());
    const QString cliCsv = dir.filePath(QStringLiteral("cli.csv"));
    const auto quoted = [](const QString& path) { return "'" + path.toStdString() + "'"; };
    const std::string command = std::string(BUSHING_CLI_PATH) + " export " + quoted(design) +
                                " --format csv --direction " + direction + " --out " +
                                quoted(cliCsv) + " >/dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;

    MainWindow w;
    ASSERT_TRUE(w.openFile(design));
    w.presenter()->setCurrentDirection(*core::directionFromName(direction));
    ASSERT_TRUE(test::waitForEvaluation(*w.presenter()));
    ASSERT_TRUE(w.presenter()->latest()->ok());
    const QString designerCsv = dir.filePath(QStringLiteral("designer.csv"));
    QString error;
    ASSERT_TRUE(writeCurvesCsv(designerCsv, w.allPlottedCurves(), &error)) << error.toStdString();

    const std::map<std::string, ParsedCurve> cli = readCurves(cliCsv);
    const std::map<std::string, ParsedCurve> designer = readCurves(designerCsv);
    // loops: quasi-static + 4 amplitudes; sweeps: 2 x 4; static: elastic (+ backbone for
    // rubber); amplitude dependence: 2 x 2
    const bool rubber = direction == "x";
    // the curves carry the direction's units: degrees for a rotation
    const std::string unit = rubber ? "[mm]" : "[deg]";
    EXPECT_NE(cli.begin()->second.xLabel.find(unit), std::string::npos)
        << cli.begin()->second.xLabel;
    EXPECT_EQ(cli.size(), 5u + 8u + (rubber ? 2u : 1u) + 4u);
    // the same curves: equal as multisets of (labels, points), names aside; a linear
    // direction's sweeps at the four amplitudes coincide and the designer draws (and
    // exports) one of them per quantity: each of its curves is one of the CLI's
    using Points = std::tuple<std::string, std::string, std::vector<double>, std::vector<double>>;
    std::vector<Points> fromCli, fromDesigner;
    for (const auto& [name, c] : cli) fromCli.emplace_back(c.xLabel, c.yLabel, c.x, c.y);
    for (const auto& [name, d] : designer)
        if (name.find("calibration input") == std::string::npos)  // markers, not curves
            fromDesigner.emplace_back(d.xLabel, d.yLabel, d.x, d.y);
    std::sort(fromCli.begin(), fromCli.end());
    std::sort(fromDesigner.begin(), fromDesigner.end());
    if (!rubber) {
        ASSERT_EQ(fromDesigner.size(), fromCli.size() - 6u);  // 2 x (4 - 1) sweeps fewer
        for (const Points& d : fromDesigner)
            EXPECT_NE(std::find(fromCli.begin(), fromCli.end(), d), fromCli.end())
                << std::get<0>(d) << " / " << std::get<1>(d);
        return;
    }
    ASSERT_EQ(fromCli.size(), fromDesigner.size());
    for (std::size_t i = 0; i < fromCli.size(); ++i) {
        EXPECT_EQ(std::get<0>(fromCli[i]), std::get<0>(fromDesigner[i])) << i;
        EXPECT_EQ(std::get<1>(fromCli[i]), std::get<1>(fromDesigner[i])) << i;
        EXPECT_EQ(std::get<2>(fromCli[i]), std::get<2>(fromDesigner[i]))
            << i << " " << std::get<0>(fromCli[i]) << " / " << std::get<1>(fromCli[i]);
        EXPECT_EQ(std::get<3>(fromCli[i]), std::get<3>(fromDesigner[i]))
            << i << " " << std::get<0>(fromCli[i]) << " / " << std::get<1>(fromCli[i]);
    }
}

INSTANTIATE_TEST_SUITE_P(DefaultDesign, SameCurvesInBothExports, ::testing::Values("x", "rx"));

}  // namespace
}  // namespace bushing::ui
