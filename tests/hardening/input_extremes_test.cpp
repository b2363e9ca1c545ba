// Inputs that must never hurt (issue 7 part 4): every numeric input of every bushing type
// and routine set to 0, -1, 1e300, 1e-300, NaN and +inf, and every file reader given a
// 0-byte file, a directory, a missing path, an unreadable file, random bytes and a 1 GB
// file. Each case ends in a validity error that names an input (or an InputError naming
// the file), or in a model whose curves and export hold only finite numbers.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/errors.hpp"

using namespace bushing::core;
namespace fs = std::filesystem;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const double kExtremes[] = {0.0, -1.0, 1e300, 1e-300, kNaN, kInf};

struct Field {
    std::string key;
    std::function<double*(DirectionDesign&)> at;
};

// Every number a direction of the given type reads.
std::vector<Field> fieldsOf(const DirectionDesign& d) {
    std::vector<Field> out;
    if (d.type == BushingType::Linear) {
        out.push_back({"linear.k", [](DirectionDesign& r) { return &r.linear.kNPerMm; }});
        if (d.linear.byLossAngle) {
            out.push_back({"linear.loss_angle_deg",
                           [](DirectionDesign& r) { return &r.linear.lossAngleDeg; }});
            out.push_back(
                {"linear.frequency_hz", [](DirectionDesign& r) { return &r.linear.frequencyHz; }});
        } else {
            out.push_back({"linear.c", [](DirectionDesign& r) { return &r.linear.cNsPerMm; }});
        }
        return out;
    }
    if (d.type == BushingType::Hydro) {
        out.push_back(
            {"hydro.k_static", [](DirectionDesign& r) { return &r.hydro.kStaticNPerMm; }});
        out.push_back({"hydro.peak_frequency_hz",
                       [](DirectionDesign& r) { return &r.hydro.peakFrequencyHz; }});
        out.push_back({"hydro.peak_loss_angle_deg",
                       [](DirectionDesign& r) { return &r.hydro.peakLossAngleDeg; }});
        out.push_back({"hydro.k_high", [](DirectionDesign& r) { return &r.hydro.kHighNPerMm; }});
        return out;  // the main spring is linear (k_static): the rubber inputs are not read
    }
    for (const std::string& key : routineInputs(d.routine))
        if (inputUsed(d, key))  // those of the elastic curve's kind
            out.push_back({key, [key](DirectionDesign& r) { return designInput(r, key); }});
    if (d.elastic.kind == ElasticKind::Table)  // the table's points, one at a time
        for (std::size_t i = 0; i < d.elastic.table.size(); ++i) {
            out.push_back({"elastic.table[" + std::to_string(i) + "].x",
                           [i](DirectionDesign& r) { return &r.elastic.table[i].deflectionMm; }});
            out.push_back({"elastic.table[" + std::to_string(i) + "].force",
                           [i](DirectionDesign& r) { return &r.elastic.table[i].forceN; }});
        }
    return out;
}

std::string shortNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

bool allFinite(const std::vector<double>& v) {
    for (double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

// What a design that calibrates must give: finite loops, sweeps and FIELD text.
void expectFiniteOutputs(const DirectionDesign& d, const CalibrationResult& cal,
                         const std::string& what) {
    const Model model(cal.parameters);
    const double x0 = d.type == BushingType::Rubber ? d.calibration.amplitudeMm : 0.5;
    const double f = d.type == BushingType::Rubber ? d.calibration.frequencyHz : 15.0;
    const LoopResult loop = simulateSteadyLoop(model, x0, f, 256);
    EXPECT_TRUE(allFinite(loop.forceN)) << what << ": loop force not finite";
    EXPECT_TRUE(std::isfinite(loop.harmonic.kDynNPerMm) &&
                std::isfinite(loop.harmonic.lossAngleDeg))
        << what;
    for (const SweepPoint& p : frequencySweep(model, x0, logSpace(0.1, 100.0, 15)))
        EXPECT_TRUE(std::isfinite(p.kDynNPerMm) && std::isfinite(p.lossAngleDeg))
            << what << " at " << p.frequencyHz << " Hz";
    Design design;
    design.directions = {{Direction::X, d}};
    std::string text;
    try {
        text = exportFieldStatements(design, FieldExportOptions{});
    } catch (const InputError&) {
        return;  // refused with a message (e.g. a constant beyond the par-list range)
    } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": export failed without a message naming the input: " << e.what();
        return;
    }
    for (const char* bad : {"nan", "NaN", "inf", "INF"})
        EXPECT_EQ(text.find(bad), std::string::npos) << what << ": export holds " << bad << "\n"
                                                     << text;
}

struct TypeCase {
    const char* name;
    DirectionDesign design;
};

std::vector<TypeCase> typeCases() {
    std::vector<TypeCase> out;
    for (Routine r : allRoutines()) {
        DirectionDesign d;
        d.routine = r;
        out.push_back({"rubber", d});
    }
    for (Routine r : {Routine::Exact, Routine::Kmax, Routine::Original}) {
        DirectionDesign d;
        d.routine = r;
        d.elastic.kind = ElasticKind::PolynomialAsymmetric;
        d.elastic.x1NegMm = 0.6;
        d.elastic.c1NegNPerMm3 = 60.0;
        out.push_back({"rubber-asymmetric", d});
        d.elastic.kind = ElasticKind::Table;
        d.elastic.table = {
            {-4.0, -2600.0}, {-1.0, -560.0}, {0.0, 10.0}, {1.5, 900.0}, {5.0, 4800.0}};
        out.push_back({"rubber-table", d});
    }
    DirectionDesign lin;
    lin.type = BushingType::Linear;
    lin.linear.cNsPerMm = 2.0;
    out.push_back({"linear-c", lin});
    lin.linear.byLossAngle = true;
    out.push_back({"linear-loss", lin});
    DirectionDesign hy;
    hy.type = BushingType::Hydro;
    out.push_back({"hydro", hy});
    return out;
}

}  // namespace

TEST(InputExtremes, EveryInputOfEveryTypeGivesAMessageOrFiniteNumbers) {
    int errors = 0, finite = 0;
    for (const TypeCase& tc : typeCases()) {
        ASSERT_TRUE(calibrate(tc.design).ok()) << tc.name << " " << routineName(tc.design.routine);
        for (const Field& field : fieldsOf(tc.design)) {
            for (double v : kExtremes) {
                DirectionDesign d = tc.design;
                double* p = field.at(d);
                ASSERT_NE(p, nullptr) << field.key;
                *p = v;
                const std::string what = std::string(tc.name) + "/" +
                                         std::string(routineName(d.routine)) + " " + field.key +
                                         " = " + shortNumber(v);
                CalibrationResult cal;
                ASSERT_NO_THROW(cal = calibrate(d)) << what;
                if (!cal.ok()) {
                    ++errors;
                    bool named = false;
                    for (const Issue& i : cal.issues)
                        if (i.severity == Severity::Error && !i.message.empty() &&
                            !i.inputs.empty())
                            named = true;
                    EXPECT_TRUE(named) << what << ": an error that names no input";
                    continue;
                }
                ++finite;
                EXPECT_TRUE(std::isfinite(v)) << what << ": a non-finite input was accepted";
                expectFiniteOutputs(d, cal, what);
            }
        }
    }
    EXPECT_GT(errors, 100);  // the table above is not vacuous either way
    EXPECT_GT(finite, 10);
}

// The same numbers written into a design file: JSON has no NaN or Infinity literal, so
// those are syntax errors with line and column; the others reach validation.
TEST(InputExtremes, DesignFileNumbersAreRefusedWithTheKeyOrValidated) {
    const std::string base = designToJson(defaultDesign());
    for (const char* literal : {"NaN", "Infinity", "-Infinity", "1e400"}) {
        std::string text = base;
        const auto pos = text.find("\"k_qs\": ");
        ASSERT_NE(pos, std::string::npos);
        const auto end = text.find_first_of(",\n}", pos + 8);
        text.replace(pos + 8, end - pos - 8, literal);
        try {
            const Design d = parseDesign(text, "extreme.json");
            const auto issues = validateDesign(d);
            EXPECT_TRUE(hasErrors(issues)) << literal << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("extreme.json"), std::string::npos) << e.what();
        }
    }
}

namespace {

struct Reader {
    const char* name;
    std::function<void(const std::string&)> read;
};

const Reader kReaders[] = {
    {"design", [](const std::string& p) { (void)loadDesign(p); }},
    {"measured", [](const std::string& p) { (void)importMeasuredFile(p); }},
    {"displacement", [](const std::string& p) { (void)readDisplacementCsv(p); }},
};

fs::path scratch() {
    static const fs::path d = [] {
        fs::path p = fs::temp_directory_path() / ("bushing-extremes-" + std::to_string(::getpid()));
        fs::create_directories(p);
        return p;
    }();
    return d;
}

// The reader throws InputError whose message names the file; never anything else.
void expectRefused(const Reader& r, const fs::path& path, const std::string& reason) {
    try {
        r.read(path.string());
        ADD_FAILURE() << r.name << ": " << reason << " accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos)
            << r.name << " " << reason << ": " << e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << r.name << " " << reason << ": not an InputError: " << e.what();
    }
}

}  // namespace

TEST(ReaderExtremes, EmptyFilesDirectoriesMissingAndRandomBytes) {
    const fs::path empty = scratch() / "empty.csv";
    std::ofstream(empty).close();
    const fs::path dirPath = scratch() / "a-directory.csv";
    fs::create_directories(dirPath);
    const fs::path random = scratch() / "random.bin";
    {
        std::mt19937 rng(7);
        std::ofstream out(random, std::ios::binary);
        for (int i = 0; i < (1 << 20); ++i) out.put(static_cast<char>(rng() & 0xff));
    }
    const fs::path text = scratch() / "text-noise.csv";  // printable, no NUL: reaches the parser
    {
        std::mt19937 rng(11);
        std::ofstream out(text, std::ios::binary);
        for (int i = 0; i < (1 << 16); ++i) out.put(static_cast<char>(32 + rng() % 95));
    }
    for (const Reader& r : kReaders) {
        expectRefused(r, empty, "0-byte file");
        expectRefused(r, dirPath, "directory");
        expectRefused(r, scratch() / "missing.csv", "missing file");
        expectRefused(r, random, "1 MB of random bytes");
        expectRefused(r, text, "64 kB of printable noise");
    }
}

TEST(ReaderExtremes, UnreadableFileIsRefusedWithTheReason) {
    const fs::path p = scratch() / "unreadable.json";
    std::ofstream(p) << designToJson(defaultDesign());
    ::chmod(p.c_str(), 0);
    if (::access(p.c_str(), R_OK) == 0) {
        ::chmod(p.c_str(), 0644);
        GTEST_SKIP() << "running with permission to read mode-000 files (root)";
    }
    for (const Reader& r : kReaders) expectRefused(r, p, "unreadable file");
    ::chmod(p.c_str(), 0644);
}

// A 1 GB (sparse) file: refused by its size before a byte is read, so this takes
// milliseconds rather than the seconds and the gigabyte of memory reading would.
TEST(ReaderExtremes, OneGigabyteFileIsRefusedBySize) {
    const fs::path p = scratch() / "huge.csv";
    {
        std::ofstream out(p, std::ios::binary);
        out << "time_s,displacement_mm,force_n\n";
    }
    std::error_code ec;
    fs::resize_file(p, std::uintmax_t{1} << 30, ec);
    if (ec) GTEST_SKIP() << "cannot create a sparse 1 GB file here: " << ec.message();
    for (const Reader& r : kReaders) {
        try {
            r.read(p.string());
            ADD_FAILURE() << r.name << " read a 1 GB file";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("bytes"), std::string::npos)
                << r.name << ": " << e.what();
        }
    }
    fs::remove(p);
}

TEST(ReaderExtremes, SavingIntoAReadOnlyFolderKeepsThePreviousFile) {
    const fs::path dir = scratch() / "read-only";
    fs::create_directories(dir);
    const fs::path p = dir / "design.json";
    Design d = defaultDesign();
    saveDesign(d, p.string());
    const std::string before = readTextFile(p.string());
    ::chmod(dir.c_str(), 0555);
    if (::access(dir.c_str(), W_OK) == 0) {
        ::chmod(dir.c_str(), 0755);
        GTEST_SKIP() << "running with permission to write into mode-555 folders (root)";
    }
    d.name = "changed";
    EXPECT_THROW(saveDesign(d, p.string()), InputError);
    ::chmod(dir.c_str(), 0755);
    EXPECT_EQ(readTextFile(p.string()), before);
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename(), "design.json") << "left behind: " << e.path();
}
