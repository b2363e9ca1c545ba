#pragma once
// A single-bushing test rig for Adams: the .adm dataset and .acf command file that drive
// one direction of the design through the FIELD export.
#include <string>

#include "bushing/core/design/design.hpp"
#include "bushing/core/export/field_export.hpp"

namespace bushing::core {

// ---- single-bushing test rig (.adm dataset + .acf command file) ----
// Ground (PART/1) holds the bushing's J marker, a moving part (PART/2) its I marker; a
// joint of the driven direction's kind (translational for x, y, z, revolute for rx, ry,
// rz; its markers' z-axis along the direction) leaves only that freedom, and a MOTION on
// the joint drives it as amplitude * sin(2 pi f t) from rest. The FIELD statements are
// exportFieldStatements' text. REQUESTs: the displacement and force of I relative to J (in
// J's axes) and one with F2 = the deflection, F3 = the bushing force in the driven
// direction (the designer's sign: the force that deforms the bushing).
inline constexpr int kRigStepsPerCycle = 200;        // output steps per cycle (>= 100)
inline constexpr int kRigMaxCycles = 500;            // default-cycles search limit
inline constexpr double kRigSteadyTolerance = 0.01;  // of the steady loop's peak force
struct RigExportOptions {
    FieldExportOptions field;            // FIELD ids, markers I and J, routine, units, timestamp
    Direction direction = Direction::X;  // the driven direction (modelled in the design)
    double amplitudeMm = 1.0;  // mm, or deg for rx, ry, rz (the design's units, as `loop`)
    double frequencyHz = 1.0;
    int cycles = 0;                // cycles to simulate; 0: rigSteadyCycles (the run-in plus one)
    std::string baseName = "rig";  // BASE: the .acf names BASE.adm and the output prefix BASE
};
struct AdamsRig {
    std::string adm;  // BASE.adm
    std::string acf;  // BASE.acf
    int cycles = 0;   // cycles the .acf simulates; the last is the steady loop
};
// Cycles from rest (the solver's start: relaxed, virgin, at x = 0) until a cycle of the
// solver's model (the par-list as the library decodes it) lies within kRigSteadyTolerance
// of the steady loop's peak force of simulateSteadyLoop at every output step
// (kRigStepsPerCycle a cycle), plus one; kRigMaxCycles + 1 if none does by then.
// InputError for an unmodelled direction or a non-positive amplitude or frequency.
int rigSteadyCycles(const Design& d, Direction direction, double amplitudeMm, double frequencyHz);
// InputError for an unmodelled direction, a non-positive amplitude or frequency, equal
// markers, a base name Adams cannot take (empty, a path, blanks, ! ; , & or longer than 60
// characters) or a design with errors.
AdamsRig exportAdamsRig(const Design& d, const RigExportOptions& o);
// Writes BASE.adm and BASE.acf (basePath: BASE with its folder) both or neither: on any
// failure the previous files are left as they were and InputError says why.
void writeAdamsRig(const std::string& basePath, const AdamsRig& rig);

}  // namespace bushing::core
