#include "bushing/core/export/rig_export.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "adams_text.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {

// The driven direction's kind and axis: the joint, its MOTION keyword, the Euler angles
// (body 3-1-3, REULER) that turn the joint markers' z-axis onto the direction, the
// REQUEST's deflection function and the FIELD function's force component.
struct RigAxis {
    const char* joint;       // JOINT/ type
    const char* motion;      // MOTION on a joint: TRANSLATION or ROTATION
    const char* reuler;      // z-axis along x, y or z ("" for z: the markers' own z)
    const char* deflection;  // DX, DY, DZ or AX, AY, AZ
    int forceComponent;      // FIELD(id, 0, comp, rm): 2..4 force, 6..8 torque
};
RigAxis rigAxis(Direction d) {
    const int i = directionIndex(d) % 3;
    // Rz(psi) Rx(theta) e_z: (90, 90) -> +x, (180, 90) -> +y
    const char* reuler[] = {"90D, 90D, 0D", "180D, 90D, 0D", ""};
    const char* deflection[2][3] = {{"DX", "DY", "DZ"}, {"AX", "AY", "AZ"}};
    const bool rot = isRotational(d);
    return {rot ? "REVOLUTE" : "TRANSLATIONAL", rot ? "ROTATION" : "TRANSLATION", reuler[i],
            deflection[rot ? 1 : 0][i], (rot ? 6 : 2) + i};
}

// The design of a modelled direction (its own inputs or those it is the same as) and its
// position among modelledDirections (the FIELD ids count in that order).
DirectionDesign modelledDirection(const Design& d, Direction direction, int* index) {
    const auto all = modelledDirections(d);
    for (std::size_t k = 0; k < all.size(); ++k)
        if (all[k].first == direction) {
            if (index) *index = static_cast<int>(k);
            return all[k].second;
        }
    std::string names;
    for (const auto& [dir, r] : all)
        names += (names.empty() ? "" : ", ") + std::string(directionName(dir));
    throw InputError("", 0, 0, "direction",
                     std::string("'") + directionName(direction) +
                         "' is not modelled in this design (modelled: " + names + ")");
}

// The model the solver library runs for a direction: the par-list as it decodes it, in
// the design's units (mm or deg).
Model solverModel(const DirectionDesign& r, Direction direction) {
    const std::vector<double> par =
        encodeParList(calibrate(r).parameters, r.routine, direction, UnitSystem::MmNS, r.type);
    return Model(designUnitParameters(decodeParList(par.data(), static_cast<int>(par.size()))));
}

std::string rigTitle(const Design& d, const RigExportOptions& o) {
    std::string name = d.name;
    for (char& c : name)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    std::string t = "Bushing Designer rig: " + name + ", " + directionName(o.direction) + " " +
                    formatNumber(o.amplitudeMm) + (isRotational(o.direction) ? " deg" : " mm") +
                    " at " + formatNumber(o.frequencyHz) + " Hz";
    return t.size() > 80 ? t.substr(0, 77) + "..." : t;
}

}  // namespace

int rigSteadyCycles(const Design& d, Direction direction, double amplitudeMm, double frequencyHz) {
    if (!(amplitudeMm > 0.0) || !std::isfinite(amplitudeMm))
        throw InputError("", 0, 0, "amplitude", "must be a positive number");
    if (!(frequencyHz > 0.0) || !std::isfinite(frequencyHz))
        throw InputError("", 0, 0, "frequency", "must be a positive number");
    const Model m = solverModel(modelledDirection(d, direction, nullptr), direction);
    const LoopResult steady = simulateSteadyLoop(m, amplitudeMm, frequencyHz, kRigStepsPerCycle);
    const std::size_t n = steady.timeS.size() - 1;  // samples a cycle
    const double tolerance = kRigSteadyTolerance * steady.peakForceN;
    const double w = hzToRadPerS(frequencyHz);
    ModelState s = m.initialState(0.0, 0.0);
    for (int cycle = 1; cycle <= kRigMaxCycles; ++cycle) {
        double worst = 0.0;
        for (std::size_t k = 1; k <= n; ++k) {
            const double t = (cycle - 1) / frequencyHz + steady.timeS[k];
            const double f = m.step(s, t, steady.displacementMm[k],
                                    amplitudeMm * w * std::cos(w * steady.timeS[k]));
            worst = std::max(worst, std::abs(f - steady.forceN[k]));
        }
        if (worst <= tolerance) return cycle + 1;
    }
    return kRigMaxCycles + 1;
}

AdamsRig exportAdamsRig(const Design& d, const RigExportOptions& o) {
    const FieldExportOptions& f = o.field;
    int index = 0;
    modelledDirection(d, o.direction, &index);
    if (!(o.amplitudeMm > 0.0) || !std::isfinite(o.amplitudeMm))
        throw InputError("", 0, 0, "amplitude", "must be a positive number");
    if (!(o.frequencyHz > 0.0) || !std::isfinite(o.frequencyHz))
        throw InputError("", 0, 0, "frequency", "must be a positive number");
    if (f.iMarker == f.jMarker || f.iMarker <= 0 || f.jMarker <= 0)
        throw InputError("", 0, 0, "markers", "I and J must be two different positive marker ids");
    const std::string& base = o.baseName;
    if (base.empty() || base.size() > 60 || base.find_first_of("/\\ \t!;,&") != std::string::npos)
        throw InputError("", 0, 0, "out",
                         "the rig's base name '" + base +
                             "' must be a file name of at most 60 characters without blanks, "
                             "'/', '\\', '!', ';', ',' or '&' (the .acf names it in FILE/MODEL)");
    const std::string fieldText = exportFieldStatements(d, f);  // refuses a design with errors
    AdamsRig rig;
    rig.cycles =
        o.cycles > 0 ? o.cycles : rigSteadyCycles(d, o.direction, o.amplitudeMm, o.frequencyHz);
    const RigAxis axis = rigAxis(o.direction);
    const bool rot = isRotational(o.direction);
    const bool metres = f.units == UnitSystem::MNS;
    const int drivenField = f.fieldId + index;
    const int base0 = std::max(f.iMarker, f.jMarker);
    const int cm = base0 + 1, jointI = base0 + 2, jointJ = base0 + 3;
    const std::string I = std::to_string(f.iMarker), J = std::to_string(f.jMarker);
    // amplitude in the dataset's units: mm or m (design mm per model unit, exact), or deg
    // through DTOR for rotations
    const std::string amplitude =
        rot ? fortranNumber(o.amplitudeMm) + "*DTOR"
            : fortranNumber(metres ? o.amplitudeMm / 1000.0 : o.amplitudeMm);
    const std::string length = metres ? "m" : "mm";
    const std::string xUnit = rot ? "deg" : length;
    const std::string fUnit = rot ? (metres ? "N*m" : "N*mm") : "N";

    std::ostringstream a;
    a << rigTitle(d, o) << "\n";
    a << commentBlock("Single-bushing test rig written by Bushing Designer " +
                      std::string(BUSHING_VERSION) +
                      ": ground (PART/1) holds the bushing's J marker " + J +
                      ", the moving PART/2 its I marker " + I + "; JOINT/1 (" + axis.joint +
                      ") leaves only the " + directionName(o.direction) +
                      " freedom and MOTION/1 drives it as " + formatNumber(o.amplitudeMm) + " " +
                      (rot ? "deg" : "mm") + " * sin(2 pi " + formatNumber(o.frequencyHz) +
                      " Hz t) from rest. Run " + base + ".acf (" + std::to_string(rig.cycles) +
                      " cycles, the last one the steady loop) with the user library of ROUTINE " +
                      f.library + "::" + f.routine + " (docs/guide.md section 5).");
    a << commentBlock("REQUEST/3: F2 deflection [" + xUnit + "], F3 bushing force [" + fUnit +
                      "] (the force that deforms the bushing, as the designer's loop), " +
                      directionName(o.direction) + " in the axes of marker " + J + ".");
    a << "!\nUNITS/\n, FORCE = NEWTON\n, MASS = KILOGRAM\n, LENGTH = "
      << (metres ? "METER" : "MILLIMETER") << "\n, TIME = SECOND\n!\n";
    a << "PART/1, GROUND\nMARKER/" << J << ", PART = 1\nMARKER/" << jointJ << ", PART = 1";
    if (*axis.reuler) a << "\n, REULER = " << axis.reuler;
    a << "\n!\n";
    // mass and inertia only make the part valid: the motion prescribes it (no gravity)
    a << "PART/2, MASS = 1, CM = " << cm << ", IP = 1, 1, 1\nMARKER/" << I << ", PART = 2\nMARKER/"
      << cm << ", PART = 2\nMARKER/" << jointI << ", PART = 2";
    if (*axis.reuler) a << "\n, REULER = " << axis.reuler;
    a << "\n!\n";
    a << "JOINT/1, " << axis.joint << "\n, I = " << jointI << ", J = " << jointJ << "\n";
    a << "MOTION/1, JOINT = 1, " << axis.motion << "\n, FUNCTION = " << amplitude << "*SIN(2*PI*"
      << fortranNumber(o.frequencyHz) << "*TIME)\n!\n";
    a << fieldText << "!\n";
    a << "REQUEST/1, DISPLACEMENT, I = " << I << ", J = " << J << ", RM = " << J << "\n";
    a << "REQUEST/2, FORCE, I = " << I << ", J = " << J << ", RM = " << J << "\n";
    a << "REQUEST/3\n, F2 = " << (rot ? "RTOD*" : "") << axis.deflection << "(" << I << "," << J
      << (rot ? "" : "," + J) << ")\\\n, F3 = -FIELD(" << drivenField << ",0,"
      << axis.forceComponent << "," << J << ")\n";
    a << "OUTPUT/\n, REQSAVE\nEND\n";
    rig.adm = a.str();

    const double period = 1.0 / o.frequencyHz;
    std::ostringstream c;
    c << "FILE/MODEL=" << base << ".adm, OUTPUT_PREFIX=" << base << "\n"
      << "OUTPUT/NOSEPARATOR\n"
      << "INTEGRATOR/GSTIFF, ERROR=1.0E-05, HMAX=" << fortranNumber(period / kRigStepsPerCycle)
      << "\n"
      << "SIMULATE/TRANSIENT, END=" << fortranNumber(rig.cycles * period)
      << ", STEPS=" << rig.cycles * kRigStepsPerCycle << "\n"
      << "STOP\n";
    rig.acf = c.str();
    return rig;
}

void writeAdamsRig(const std::string& basePath, const AdamsRig& rig) {
    namespace fs = std::filesystem;
    const fs::path adm = basePath + ".adm", acf = basePath + ".acf";
    const fs::path admNew = basePath + ".adm.rig-new", acfNew = basePath + ".acf.rig-new",
                   admOld = basePath + ".adm.rig-old";
    std::error_code ec;
    auto cleanUp = [&] {
        fs::remove(admNew, ec);
        fs::remove(acfNew, ec);
        fs::remove(admOld, ec);
    };
    try {
        // both files complete on disk before either replaces anything
        writeFileAtomically(admNew.string(), rig.adm);
        writeFileAtomically(acfNew.string(), rig.acf);
    } catch (...) {
        cleanUp();
        throw;
    }
    const bool hadAdm = fs::is_regular_file(adm, ec);
    if (hadAdm) {
        fs::remove(admOld, ec);
        fs::create_hard_link(adm, admOld, ec);  // the previous .adm, to put back
        if (ec) {
            const std::string why = ec.message();
            cleanUp();
            throw InputError(
                adm.string(), 0, 0, "",
                "cannot keep the previous file while replacing it (" + why + "); nothing written");
        }
    }
    fs::rename(admNew, adm, ec);
    if (ec) {
        const std::string why = ec.message();
        cleanUp();
        throw InputError(adm.string(), 0, 0, "",
                         "cannot replace the file (" + why + "); previous files kept");
    }
    fs::rename(acfNew, acf, ec);
    if (ec) {
        const std::string why = ec.message();
        std::error_code back;
        if (hadAdm)
            fs::rename(admOld, adm, back);  // the previous .adm again
        else
            fs::remove(adm, back);
        cleanUp();
        throw InputError(acf.string(), 0, 0, "",
                         "cannot replace the file (" + why + "); previous files kept");
    }
    fs::remove(admOld, ec);
}

}  // namespace bushing::core
