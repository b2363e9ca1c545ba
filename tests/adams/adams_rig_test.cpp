// The single-bushing test rig (export --format adams-rig): the dataset read back with the
// project's strict dataset reader (every marker referenced is defined on an existing part,
// every statement complete, END last), the FIELD's par-list, the MOTION and the .acf as
// asked, the default cycle count reaching the designer's steady loop when the solver
// library is driven as the rig drives it, and the pair written both or neither.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "adams_test_support.hpp"
#include "bushing/core/design/calibration.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"
#include "fiesub.h"

using namespace bushing::core;
namespace fs = std::filesystem;

namespace {

struct RigCase {
    const char* name;
    Direction direction;
    UnitSystem units;
    double amplitude;  // mm or deg
    double frequencyHz;
};
void PrintTo(const RigCase& c, std::ostream* os) {
    *os << c.name;
}

RigExportOptions optionsFor(const RigCase& c) {
    RigExportOptions o;
    o.direction = c.direction;
    o.amplitudeMm = c.amplitude;
    o.frequencyHz = c.frequencyHz;
    o.field.units = c.units;
    o.field.fieldId = 40;
    o.field.iMarker = 1001;
    o.field.jMarker = 1002;
    o.field.timestamp = "2026-01-01T00:00:00Z";
    o.baseName = "rig";
    return o;
}

const AdmStatement& find(const AdmDataset& ds, const std::string& name, int id) {
    for (const AdmStatement& st : ds.statements)
        if (st.name == name && st.id == id) return st;
    throw std::runtime_error(name + "/" + std::to_string(id) + " not in the dataset");
}

int integer(const std::string& s) {
    std::size_t used = 0;
    const int v = std::stoi(s, &used);
    if (used != s.size()) throw std::runtime_error("not an integer: '" + s + "'");
    return v;
}

// The z-axis of a marker with REULER = psi, theta, phi (body 3-1-3, "90D" in degrees):
// Rz(psi) Rx(theta) Rz(phi) e_z.
std::array<double, 3> zAxis(const AdmStatement& marker) {
    const auto it = marker.arguments.find("REULER");
    if (it == marker.arguments.end()) return {0.0, 0.0, 1.0};
    std::vector<double> a;
    std::stringstream parts(it->second);
    std::string v;
    while (std::getline(parts, v, ',')) {
        const bool deg = !v.empty() && (v.back() == 'D' || v.back() == 'd');
        if (deg) v.pop_back();
        a.push_back(deg ? degToRad(std::stod(v)) : std::stod(v));
    }
    EXPECT_EQ(a.size(), 3u);
    const double psi = a.at(0), theta = a.at(1);
    return {std::sin(psi) * std::sin(theta), -std::cos(psi) * std::sin(theta), std::cos(theta)};
}

class AdamsRigDataset : public ::testing::TestWithParam<RigCase> {};

}  // namespace

// Read back strictly; every reference resolves; the driven FIELD, MOTION, joint, REQUESTs
// and the .acf say what was asked, in the units asked.
TEST_P(AdamsRigDataset, IsCompleteAndSaysWhatWasAsked) {
    const RigCase& c = GetParam();
    const Design d = defaultDesign();  // x, y, z rubber, rx, ry, rz linear
    const RigExportOptions o = optionsFor(c);
    const AdamsRig rig = exportAdamsRig(d, o);
    const AdmDataset ds = parseAdmDataset(rig.adm, "rig.adm");
    EXPECT_NE(ds.title.find(directionName(c.direction)), std::string::npos) << ds.title;
    ASSERT_EQ(ds.statements.back().name, "END");

    // parts and markers: every MARKER on a defined PART, ground among them
    std::map<int, const AdmStatement*> parts, markers;
    for (const AdmStatement& st : ds.statements) {
        if (st.name == "PART") parts[st.id] = &st;
        if (st.name == "MARKER") markers[st.id] = &st;
    }
    ASSERT_EQ(parts.size(), 2u);
    int ground = 0;
    for (const auto& [id, p] : parts)
        if (p->arguments.count("GROUND")) ground = id;
    ASSERT_NE(ground, 0) << "no ground part";
    auto partOf = [&](int marker) {
        const auto m = markers.find(marker);
        if (m == markers.end()) throw std::runtime_error("marker " + std::to_string(marker));
        const int p = integer(m->second->arguments.at("PART"));
        EXPECT_TRUE(parts.count(p)) << "MARKER/" << marker << " on undefined PART/" << p;
        return p;
    };
    for (const auto& [id, m] : markers) partOf(id);
    for (const auto& [id, p] : parts)
        if (id != ground) {
            EXPECT_TRUE(p->arguments.count("MASS") && p->arguments.count("IP"));
            EXPECT_EQ(partOf(integer(p->arguments.at("CM"))), id) << "CM marker of PART/" << id;
        }

    // the FIELDs: I on the moving part, J on ground; the driven one decodes to the design
    const auto modelled = modelledDirections(d);
    std::set<int> fieldIds;
    const AdmStatement* driven = nullptr;
    for (const AdmStatement& st : ds.statements) {
        if (st.name != "FIELD") continue;
        fieldIds.insert(st.id);
        EXPECT_EQ(integer(st.arguments.at("I")), o.field.iMarker);
        EXPECT_EQ(integer(st.arguments.at("J")), o.field.jMarker);
        EXPECT_NE(partOf(o.field.iMarker), ground);
        EXPECT_EQ(partOf(o.field.jMarker), ground);
        if (st.userConstants.at(3) == directionIndex(c.direction) + 1) driven = &st;
    }
    EXPECT_EQ(fieldIds.size(), modelled.size());
    ASSERT_NE(driven, nullptr);
    const ParList pl =
        decodeParList(driven->userConstants.data(), static_cast<int>(driven->userConstants.size()));
    EXPECT_EQ(pl.direction, c.direction);
    EXPECT_EQ(pl.units, c.units);
    const ModelParameters back = designUnitParameters(pl);
    const ModelParameters asked =
        calibrate(d.directions.count(c.direction) ? d.directions.at(c.direction)
                                                  : d.directions.at(d.sameAs.at(c.direction)))
            .parameters;
    EXPECT_NEAR(back.elastic.kNPerMm, asked.elastic.kNPerMm, 1e-12 * asked.elastic.kNPerMm);
    EXPECT_NEAR(back.viscous.cvNsPerMm, asked.viscous.cvNsPerMm,
                1e-12 * std::abs(asked.viscous.cvNsPerMm) + 1e-300);
    EXPECT_NEAR(back.friction.ffmaxN, asked.friction.ffmaxN, 1e-12 * asked.friction.ffmaxN);

    // the joint: its kind, its markers on the two parts, their z-axes along the direction
    const bool rot = isRotational(c.direction);
    const AdmStatement& joint = find(ds, "JOINT", 1);
    EXPECT_TRUE(joint.arguments.count(rot ? "REVOLUTE" : "TRANSLATIONAL"));
    const int ji = integer(joint.arguments.at("I")), jj = integer(joint.arguments.at("J"));
    EXPECT_NE(partOf(ji), ground);
    EXPECT_EQ(partOf(jj), ground);
    for (int m : {ji, jj}) {
        const auto z = zAxis(*markers.at(m));
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(z[k], k == directionIndex(c.direction) % 3 ? 1.0 : 0.0, 1e-12)
                << "MARKER/" << m << " z-axis component " << k;
    }

    // the MOTION drives that joint at the amplitude and frequency asked, in the units asked
    const AdmStatement& motion = find(ds, "MOTION", 1);
    EXPECT_EQ(integer(motion.arguments.at("JOINT")), 1);
    EXPECT_TRUE(motion.arguments.count(rot ? "ROTATION" : "TRANSLATION"));
    std::smatch m;
    const std::string fn = motion.arguments.at("FUNCTION");
    ASSERT_TRUE(std::regex_match(
        fn, m, std::regex(R"(([-0-9.E+]+)(\*DTOR)?\*SIN\(2\*PI\*([-0-9.E+]+)\*TIME\))")))
        << fn;
    EXPECT_EQ(m[2].matched, rot);  // degrees through DTOR
    const double lengthScale = !rot && c.units == UnitSystem::MNS ? 1000.0 : 1.0;
    EXPECT_DOUBLE_EQ(std::stod(m[1]) * lengthScale, c.amplitude);
    EXPECT_DOUBLE_EQ(std::stod(m[3]), c.frequencyHz);
    EXPECT_EQ(find(ds, "UNITS", 0).arguments.at("LENGTH"),
              c.units == UnitSystem::MNS ? "METER" : "MILLIMETER");

    // REQUESTs between the bushing's markers; the overlay's F3 is the driven FIELD's own
    // component, measured in J's axes
    for (int id : {1, 2}) {
        const AdmStatement& r = find(ds, "REQUEST", id);
        EXPECT_EQ(integer(r.arguments.at("I")), o.field.iMarker);
        EXPECT_EQ(integer(r.arguments.at("J")), o.field.jMarker);
        EXPECT_EQ(integer(r.arguments.at("RM")), o.field.jMarker);
    }
    const AdmStatement& overlay = find(ds, "REQUEST", 3);
    const char axis = "XYZ"[directionIndex(c.direction) % 3];
    const std::string I = std::to_string(o.field.iMarker), J = std::to_string(o.field.jMarker);
    EXPECT_EQ(overlay.arguments.at("F2"),
              rot ? "RTOD*A" + std::string(1, axis) + "(" + I + "," + J + ")"
                  : "D" + std::string(1, axis) + "(" + I + "," + J + "," + J + ")");
    EXPECT_EQ(overlay.arguments.at("F3"),
              "-FIELD(" + std::to_string(driven->id) + ",0," +
                  std::to_string((rot ? 6 : 2) + directionIndex(c.direction) % 3) + "," + J + ")");
    EXPECT_TRUE(fieldIds.count(driven->id));

    // the command file: this model, N cycles, at least 100 output steps a cycle, STOP last
    std::vector<std::string> lines;
    std::istringstream acf(rig.acf);
    for (std::string l; std::getline(acf, l);) lines.push_back(l);
    ASSERT_GE(lines.size(), 3u);
    EXPECT_EQ(lines.front(), "FILE/MODEL=rig.adm, OUTPUT_PREFIX=rig");
    EXPECT_EQ(lines.back(), "STOP");
    std::smatch sim;
    ASSERT_TRUE(
        std::regex_match(lines[lines.size() - 2], sim,
                         std::regex(R"(SIMULATE/TRANSIENT, END=([0-9.E+-]+), STEPS=(\d+))")))
        << lines[lines.size() - 2];
    EXPECT_NEAR(std::stod(sim[1]), rig.cycles / c.frequencyHz, 1e-12 * rig.cycles);
    EXPECT_GE(std::stoi(sim[2]), 100 * rig.cycles);
    EXPECT_GE(rig.cycles, 2);
}

INSTANTIATE_TEST_SUITE_P(
    Directions, AdamsRigDataset,
    ::testing::Values(RigCase{"x_mm", Direction::X, UnitSystem::MmNS, 1.0, 10.0},
                      RigCase{"y_same_as_x_m", Direction::Y, UnitSystem::MNS, 0.5, 15.0},
                      RigCase{"z_m", Direction::Z, UnitSystem::MNS, 1.25, 3.0},
                      RigCase{"rx_mm", Direction::Rx, UnitSystem::MmNS, 2.5, 5.0},
                      RigCase{"ry_m", Direction::Ry, UnitSystem::MNS, 1.0, 20.0},
                      RigCase{"rz_mm", Direction::Rz, UnitSystem::MmNS, 0.75, 8.0}),
    [](const auto& p) { return std::string(p.param.name); });

// The rig's default cycle count is the run-in the solver sees: the library, driven from
// rest as the rig's kinematic run drives it (one call per output step), ends on the
// designer's steady loop within the stated tolerance, and its first cycle does not (so
// the run-in is real and the count is not padding). Rubber directions, both unit systems.
TEST(AdamsRig, DefaultCyclesEndOnTheDesignersSteadyLoopInTheLibrary) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    ASSERT_NE(lib.c, nullptr);
    const Design d = test::threeDirectionDesign();
    for (const RigCase& c : {RigCase{"x", Direction::X, UnitSystem::MmNS, 1.0, 10.0},
                             RigCase{"y", Direction::Y, UnitSystem::MNS, 0.8, 15.0},
                             RigCase{"z", Direction::Z, UnitSystem::MmNS, 2.0, 2.0}}) {
        SCOPED_TRACE(c.name);
        const AdamsRig rig = exportAdamsRig(d, optionsFor(c));
        const AdmDataset ds = parseAdmDataset(rig.adm, "rig.adm");
        const AdmStatement* field = nullptr;
        for (const AdmStatement& st : ds.statements)
            if (st.name == "FIELD" && st.userConstants.at(3) == directionIndex(c.direction) + 1)
                field = &st;
        ASSERT_NE(field, nullptr);
        const double perMm = c.units == UnitSystem::MNS ? 1e-3 : 1.0;  // model length per mm
        const Model model(calibrate(d.directions.at(c.direction)).parameters);
        const LoopResult steady =
            simulateSteadyLoop(model, c.amplitude, c.frequencyHz, kRigStepsPerCycle);
        const std::size_t n = steady.timeS.size() - 1;
        ASSERT_EQ(n, static_cast<std::size_t>(kRigStepsPerCycle));
        lib.reset();
        const int dir = directionIndex(c.direction);
        sAdamsField fie{field->id, static_cast<int>(field->userConstants.size()),
                        field->userConstants.data(), 1001, 1002};
        double disp[6] = {}, velo[6] = {}, out[6], dfd[36], dfv[36];
        const double w = hzToRadPerS(c.frequencyHz);
        velo[dir] = c.amplitude * w * perMm;
        lib.c(&fie, 0.0, disp, velo, 0, 0, out, dfd, dfv);  // the first call, at rest
        std::vector<double> deviation;                      // per cycle, of the steady peak force
        for (int cycle = 0; cycle < rig.cycles; ++cycle) {
            double worst = 0.0;
            for (std::size_t k = 1; k <= n; ++k) {
                const double t = cycle / c.frequencyHz + steady.timeS[k];
                disp[dir] = steady.displacementMm[k] * perMm;
                velo[dir] = c.amplitude * w * std::cos(w * steady.timeS[k]) * perMm;
                lib.c(&fie, t, disp, velo, 0, 0, out, dfd, dfv);
                worst = std::max(worst, std::abs(-out[dir] - steady.forceN[k]));
            }
            deviation.push_back(worst / steady.peakForceN);
        }
        EXPECT_LE(deviation.back(), kRigSteadyTolerance)
            << "the last of " << rig.cycles << " cycles is not the steady loop";
        EXPECT_GT(deviation.front(), kRigSteadyTolerance) << "no run-in to wait for";
        EXPECT_LT(rig.cycles, kRigMaxCycles);
    }
}

TEST(AdamsRig, CyclesAskedAreTheCyclesSimulated) {
    RigExportOptions o = optionsFor({"x", Direction::X, UnitSystem::MmNS, 1.0, 4.0});
    o.cycles = 7;
    const AdamsRig rig = exportAdamsRig(defaultDesign(), o);
    EXPECT_EQ(rig.cycles, 7);
    EXPECT_NE(rig.acf.find("SIMULATE/TRANSIENT, END=1.75, STEPS=1400\n"), std::string::npos)
        << rig.acf;
}

TEST(AdamsRig, RefusesWhatAdamsCouldNotRun) {
    Design xOnly = defaultDesign();
    xOnly.sameAs.clear();
    xOnly.directions = {{Direction::X, xOnly.directions.at(Direction::X)}};
    auto refusal = [](const Design& d, RigExportOptions o) -> std::string {
        try {
            exportAdamsRig(d, o);
        } catch (const InputError& e) {
            return e.what();
        }
        return "accepted";
    };
    const RigExportOptions ok = optionsFor({"x", Direction::X, UnitSystem::MmNS, 1.0, 10.0});
    RigExportOptions o = ok;
    o.direction = Direction::Y;
    EXPECT_NE(refusal(xOnly, o).find("'y' is not modelled in this design (modelled: x)"),
              std::string::npos)
        << refusal(xOnly, o);
    o = ok;
    o.amplitudeMm = 0.0;
    EXPECT_NE(refusal(xOnly, o).find("amplitude"), std::string::npos);
    o = ok;
    o.frequencyHz = -1.0;
    EXPECT_NE(refusal(xOnly, o).find("frequency"), std::string::npos);
    for (const char* base : {"", "a b", "dir/rig", "x,y", "a&b"}) {
        o = ok;
        o.baseName = base;
        EXPECT_NE(refusal(xOnly, o).find("base name"), std::string::npos) << base;
    }
    o = ok;
    o.field.jMarker = o.field.iMarker;
    EXPECT_NE(refusal(xOnly, o).find("different"), std::string::npos);
}

// Both files or neither: a failure on the second file puts the first one back.
TEST(AdamsRig, WritesBothFilesOrNeither) {
    const fs::path dir = fs::temp_directory_path() / ("bushing-rig-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const AdamsRig rig = exportAdamsRig(
        defaultDesign(), optionsFor({"x", Direction::X, UnitSystem::MmNS, 1.0, 10.0}));
    auto slurp = [](const fs::path& p) { return readTextFile(p.string()); };
    const std::string base = (dir / "rig").string();
    writeAdamsRig(base, rig);
    EXPECT_EQ(slurp(dir / "rig.adm"), rig.adm);
    EXPECT_EQ(slurp(dir / "rig.acf"), rig.acf);

    // the .acf cannot be replaced (a folder of that name): the previous .adm stays
    writeFileAtomically((dir / "old.adm").string(), "previous dataset\n");
    fs::create_directories(dir / "old.acf");
    EXPECT_THROW(writeAdamsRig((dir / "old").string(), rig), InputError);
    EXPECT_EQ(slurp(dir / "old.adm"), "previous dataset\n");
    EXPECT_TRUE(fs::is_directory(dir / "old.acf"));
    // no .acf yet and none possible: no .adm is left behind either
    fs::create_directories(dir / "new.acf");
    EXPECT_THROW(writeAdamsRig((dir / "new").string(), rig), InputError);
    EXPECT_FALSE(fs::exists(dir / "new.adm"));
    // a folder that does not exist: nothing anywhere
    EXPECT_THROW(writeAdamsRig((dir / "missing" / "rig").string(), rig), InputError);
    EXPECT_FALSE(fs::exists(dir / "missing"));
    // no staging or backup file survives any of it
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
    EXPECT_EQ(names,
              (std::set<std::string>{"rig.adm", "rig.acf", "old.adm", "old.acf", "new.acf"}));
    fs::remove_all(dir);
}

// The dataset reader: what a whole dataset may hold, as Adams writes it (an Adams View
// dataset's layout: title, UNITS/ continued, PART/01, GROUND, REULER in degrees,
// REQUEST expressions each followed by a backslash), and what it refuses.
TEST(AdmDatasetReader, ReadsAnAdamsWrittenLayout) {
    const AdmDataset ds = parseAdmDataset(
        "ADAMS/View model name: pendulum\n!\nUNITS/\n, FORCE = NEWTON\n, LENGTH = METER\n"
        "PART/01, GROUND\nMARKER/0101, PART = 01\nMARKER/0203, PART = 01\n"
        ", QP = 0, 0, 0\n, REULER = 90D, 90D, 0\nJOINT/1, TRANSLATIONAL\n, I = 0203, J = 0101\n"
        "REQUEST/05\n, F2=JOINT(1,0,2,0)\\\n, F3=JOINT(1,0,3,0)\nOUTPUT/\n, REQSAVE\nEND\n"
        "! after END: comments only\n",
        "pendulum.adm");
    EXPECT_EQ(ds.title, "ADAMS/View model name: pendulum");
    ASSERT_EQ(ds.statements.size(), 8u);
    EXPECT_EQ(ds.statements[0].name, "UNITS");
    EXPECT_EQ(ds.statements[0].id, 0);
    EXPECT_EQ(ds.statements[0].arguments.at("LENGTH"), "METER");
    EXPECT_EQ(ds.statements[1].id, 1);
    EXPECT_TRUE(ds.statements[1].arguments.count("GROUND"));
    EXPECT_EQ(ds.statements[3].arguments.at("REULER"), "90D,90D,0");
    EXPECT_EQ(ds.statements[5].arguments.at("F2"), "JOINT(1,0,2,0)");
    EXPECT_EQ(ds.statements.back().name, "END");
}

namespace {
struct BadDataset {
    const char* name;
    std::string text;
    const char* mustContain;
};
void PrintTo(const BadDataset& b, std::ostream* os) {
    *os << b.name;
}
class AdmDatasetErrors : public ::testing::TestWithParam<BadDataset> {};
}  // namespace

TEST_P(AdmDatasetErrors, NameTheLine) {
    try {
        parseAdmDataset(GetParam().text, "d.adm");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(GetParam().mustContain), std::string::npos)
            << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, AdmDatasetErrors,
    ::testing::Values(BadDataset{"no_end", "title\nPART/1, GROUND\n", "no END"},
                      BadDataset{"empty", "title\n", "no END"},
                      BadDataset{"after_end", "title\nPART/1, GROUND\nEND\nMARKER/1, PART = 1\n",
                                 "d.adm:4:1: statement after END"},
                      BadDataset{"twice", "title\nMARKER/1, PART = 1\nMARKER/1, PART = 1\nEND\n",
                                 "d.adm:3:1: MARKER: MARKER/1 defined twice (first on line 2)"},
                      BadDataset{"expression_without_backslash",
                                 "title\nREQUEST/1\n, F2 = DX(1,2)\n, F3 = DY(1,2)\nEND\n",
                                 "d.adm:3:3: F2"},
                      BadDataset{"empty_expression",
                                 "title\nMOTION/1, JOINT = 1\n, FUNCTION =\nEND\n",
                                 "expression missing"},
                      BadDataset{"long_title", std::string(81, 't') + "\nEND\n", "d.adm:1:81"},
                      BadDataset{"id_missing", "title\nPART/, GROUND\nEND\n", "d.adm:2"},
                      BadDataset{"dangling_continuation", "title\nEND\n, I = 1\n", "d.adm:3"}),
    [](const auto& p) { return std::string(p.param.name); });
