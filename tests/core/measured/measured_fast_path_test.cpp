// The importer's fast path (rows without quotes read straight from their text, plain
// decimals read by Clinger's fast path): every value it gives is the one glibc's strtod gives
// for the cell's text (an independent, correctly rounded reader). The rows it does not take
// are refused with the split path's message: BadMeasuredFiles (measured_test.cpp) holds
// them, each in an otherwise importable file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bushing/core/measured/measured.hpp"
#include "support/decimal_parse.hpp"

using namespace bushing::core;

namespace {

// strtod of a cell, decimal comma read as a point.
double strtodCell(std::string cell) {
    for (char& c : cell)
        if (c == ',') c = '.';
    return std::strtod(cell.c_str(), nullptr);
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

struct DecimalCase {
    const char* text;
    bool commaToo;
    bool taken;  // by the fast path (else nullptr: the caller's std::from_chars reads it)
};

}  // namespace

TEST(PlainDecimal, FormsTakenAndLeftToFromChars) {
    const DecimalCase cases[] = {
        {"0", false, true},
        {"-0", false, true},  // negative zero, as strtod
        {"+1", false, true},
        {"123.456000", false, true},
        {"-0.000001", false, true},
        {"1e5", false, true},
        {"1.5E-03", false, true},
        {"-2.5e+07", false, true},
        {"0.1", false, true},
        {"1e22", false, true},
        {"9007199254740992", false, true},       // 2^53: exact
        {"1,5", true, true},                     // decimal comma
        {"1.5", true, true},                     // a point is read in a decimal-comma file too
        {"1,5", false, false},                   // stops at the comma: not the whole cell
        {"9007199254740993", false, false},      // m > 2^53
        {"12345678901234567890", false, false},  // 20 digits
        {"1e23", false, false},                  // 10^23 is not an exact double
        {"1e-23", false, false},
        {"1e300", false, false},
        {".5", false, false},
        {"1.", false, false},
        {"1e", false, false},
        {"1e+", false, false},
        {"1e12345", false, false},
        {"inf", false, false},
        {"nan", false, false},
        {"-", false, false},
        {"", false, false},
    };
    for (const DecimalCase& c : cases) {
        const char* b = c.text;
        const char* e = b + std::strlen(b);
        double v = -123.0;
        const char* end = bushing::core::detail::parsePlainDecimal(b, e, c.commaToo, v);
        if (!c.taken) {
            // "1,5" without commaToo reads "1" and stops at the comma (the row reader then
            // finds no delimiter there and reads the cell with from_chars)
            EXPECT_TRUE(end == nullptr || end != e) << c.text;
            continue;
        }
        ASSERT_EQ(end, e) << c.text;
        EXPECT_TRUE(sameBits(v, strtodCell(c.text))) << c.text << ": " << v;
    }
}

TEST(PlainDecimal, RandomNumbersMatchStrtodBitForBit) {
    std::mt19937_64 rng(20261223);
    std::uniform_real_distribution<double> decade(-9.0, 9.0);
    struct Format {
        const char* printf;
        double takenAtLeast;  // fraction the fast path must take (it is the fast path)
    };
    const Format formats[] = {{"%.6f", 0.999}, {"%.4f", 0.999}, {"%.6e", 0.999}, {"%.3E", 0.999},
                              {"%.9g", 0.999}, {"%.15g", 0.0},  {"%.17g", 0.0}};
    for (const Format& f : formats) {
        int taken = 0, n = 40000;
        for (int k = 0; k < n; ++k) {
            const double x = (rng() & 1 ? -1.0 : 1.0) * std::pow(10.0, decade(rng));
            char buf[64];
            std::snprintf(buf, sizeof buf, f.printf, x);
            const char* e = buf + std::strlen(buf);
            double v = 0.0;
            const char* end = bushing::core::detail::parsePlainDecimal(buf, e, false, v);
            if (!end) continue;
            ++taken;
            ASSERT_EQ(end, e) << buf;
            ASSERT_TRUE(sameBits(v, std::strtod(buf, nullptr))) << buf << " read as " << v;
        }
        EXPECT_GE(taken, f.takenAtLeast * n) << f.printf;
    }
}

namespace {

// A loop test (3 cycles of a 1 Hz sine, 600 rows) whose cells are written in rotating forms:
// plain decimals, 17 significant digits, exponents, blanks around cells, a leading '+',
// quoted cells (the split path) and decimal commas in a ';' file; a text column no row is
// read at. Kept with it: every cell of the three read columns as written.
struct WrittenLoop {
    std::string csv;
    std::vector<std::vector<std::string>> cells;  // by row: time, displacement, force
};

WrittenLoop writtenLoop(char delimiter) {
    const bool comma = delimiter != ',';
    WrittenLoop w;
    w.csv = std::string("time [ms]") + delimiter + "displacement [mm]" + delimiter + "note" +
            delimiter + "force [kN]\n";
    const char* forms[] = {"%.6f", "%.17g", "%.6e", " %.4f ", "%+.5f", "%.3E", "%.9g"};
    const std::size_t nForms = sizeof forms / sizeof *forms;
    for (int k = 0; k < 600; ++k) {
        const double t = k * 5.0, x = 0.5 * std::sin(2 * std::numbers::pi * t * 1e-3),
                     fkN = 1.1 * x + 0.03 * std::cos(2 * std::numbers::pi * t * 1e-3) +
                           1e-4 * (k % 7);
        std::vector<std::string> row;
        for (std::size_t c = 0; c < 3; ++c) {
            char buf[64];
            std::snprintf(buf, sizeof buf, forms[(k + 3 * c) % nForms],
                          c == 0   ? t
                          : c == 1 ? x
                                   : fkN);
            std::string cell = buf;
            if (comma && k % 2 == 0)
                for (char& ch : cell)
                    if (ch == '.') ch = ',';
            row.push_back(cell);
        }
        const bool quoted = k % 11 == 5;
        const auto cellText = [&](const std::string& s) { return quoted ? '"' + s + '"' : s; };
        w.csv += cellText(row[0]) + delimiter + cellText(row[1]) + delimiter +
                 (k % 3 == 0 ? "rig note " + std::to_string(k) : "") + delimiter +
                 cellText(row[2]) + (k % 13 == 0 ? "\r\n" : "\n");
        w.cells.push_back(row);
    }
    return w;
}

}  // namespace

TEST(MeasuredImportFastPath, EveryValueIsStrtodOfItsCellTimesTheUnitFactor) {
    for (char delimiter : {',', ';', '\t'}) {
        const WrittenLoop w = writtenLoop(delimiter);
        const MeasuredData d = importMeasured(w.csv, "forms.csv");
        ASSERT_EQ(d.loops.size(), 1u);
        const MeasuredLoop& l = d.loops[0];
        ASSERT_EQ(l.timeS.size(), w.cells.size());
        for (std::size_t k = 0; k < w.cells.size(); ++k) {
            // the documented reading: the cell's number times the unit's factor to the core
            // unit (ms: 1e-3 s, kN: 1e3 N)
            const double t = strtodCell(w.cells[k][0]) * 1e-3, x = strtodCell(w.cells[k][1]),
                         f = strtodCell(w.cells[k][2]) * 1e3;
            ASSERT_TRUE(sameBits(l.timeS[k], t)) << "row " << k << " '" << w.cells[k][0] << "'";
            ASSERT_TRUE(sameBits(l.displacementMm[k], x))
                << "row " << k << " '" << w.cells[k][1] << "'";
            ASSERT_TRUE(sameBits(l.forceN[k], f)) << "row " << k << " '" << w.cells[k][2] << "'";
        }
        EXPECT_NEAR(l.frequencyHz, 1.0, 1e-3) << delimiter;
    }
}

TEST(MeasuredImportFastPath, TestIdsOfPlainRowsGroupTheRows) {
    std::string csv = "test,time,displacement,force\n";
    std::map<std::string, int> rows;
    for (int k = 0; k < 400; ++k)
        for (const char* id : {"A", " B "}) {
            const double t = k * 0.01,
                         x = (id[0] == 'A' ? 0.5 : 1.0) * std::sin(2 * std::numbers::pi * t);
            char buf[96];
            std::snprintf(buf, sizeof buf, "%s,%.4f,%.6f,%.3f\n", id, t, x, 1000.0 * x);
            csv += buf;
            ++rows[id[0] == 'A' ? "A" : "B"];
        }
    const MeasuredData d = importMeasured(csv, "two.csv");
    ASSERT_EQ(d.loops.size(), 2u);
    EXPECT_EQ(d.loops[0].name, "two.csv [A]");
    EXPECT_EQ(d.loops[1].name, "two.csv [B]");  // blanks around the id dropped, as when split
    EXPECT_EQ(d.loops[0].timeS.size(), static_cast<std::size_t>(rows["A"]));
    EXPECT_NEAR(d.loops[0].amplitudeMm, 0.5, 1e-3);
    EXPECT_NEAR(d.loops[1].amplitudeMm, 1.0, 1e-3);
}
