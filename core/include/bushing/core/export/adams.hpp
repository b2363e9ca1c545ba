#pragma once
// MSC Adams export: the USER(...) par-list of a FIELD statement, the .adm fragment that
// carries it, a small reader of such fragments, and the Adams/Car .bus property file.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/support/errors.hpp"

namespace bushing::core {

// Unit system of the exported numbers. Forces are N in both; lengths mm or m.
enum class UnitSystem { MmNS = 1, MNS = 2 };
std::optional<UnitSystem> unitSystemFromName(const std::string& s);  // "mm-N-s", "m-N-s"
std::string unitSystemName(UnitSystem u);

// ---- par-list layout, version 1 (documented in the README) ----
//  1 layout version (1)       2 model code (1 = rubber)     3 routine code (1 exact,
//  2 qs-phase, 3 kmax, 4 original, 6 fractional-kv: informational; 5 variable-frequency:
//  the solver runs the on-line-frequency branch instead of the network)   4 direction (1..6)
//  5 unit system (1 mm-N-s, 2 m-N-s)
//  6 K [N/L]   7 x1 [L]   8 x2 [L]   9 c1 [N/L^3]   10 c2 [N/L^3]   11 Kmax [N/L]
// 12 Ffmax [N]   13 friction x2 [L]
// 14 alpha [-]   15 b [N s^alpha / L]   16 band low [Hz]   17 band high [Hz]
// 18 anchor [Hz]   19 branch count   20 tau margin
// L is the length unit (mm or m). The library realises the Maxwell branches from
// 14-20 with realizeFractionalLaw, bit for bit as the designer does.
// Model code 2 (linear, 7 constants): 1-5 as above (routine 0), 6 k [N/L], 7 c [N s/L].
// Model code 3 (hydro, 9 constants): 1-5 (routine 0), 6 k_static [N/L], 7 k_bulge [N/L],
//   8 track mass [N s^2/L], 9 track damping [N s/L].
inline constexpr int kParListVersion = 1;
inline constexpr int kParListLength = 20;
inline constexpr int kParListLengthLinear = 7;
inline constexpr int kParListLengthHydro = 9;
inline constexpr int kMaxUserConstants = 30;

// Model parameters in a par-list's own unit system (ParList::units, the direction): length
// L = mm or m for x, y, z and rad for rx, ry, rz; force N, torque N*mm or N*m; time s. The
// fields keep ModelParameters' names (...Mm, ...NPerMm), which here stand for L and N/L (or
// the torque unit): a type of its own so that these numbers are never taken for the design's
// mm-N-s parameters. The solver library runs its Model on `values` as they are (the model
// is unit-covariant); converting them to mm and back would change its forces in the last bit.
struct ModelUnitParameters {
    ModelParameters values;
};

struct ParList {
    BushingType type = BushingType::Rubber;
    Routine routine = Routine::Exact;
    Direction direction = Direction::X;  // USER(4): 1 .. 6 for x .. rz
    UnitSystem units = UnitSystem::MmNS;
    ModelUnitParameters modelUnits;  // the constants as the par-list holds them, realised
};

// Converts design-unit model parameters (mm or deg, N or N*mm: calibrate()'s result) into
// `units` and lays them out.
std::vector<double> encodeParList(const ModelParameters& designParameters, Routine routine,
                                  Direction direction, UnitSystem units,
                                  BushingType type = BushingType::Rubber);
// Reads a par-list; InputError (key "USER(n)") for a wrong length, version, code or a
// value out of range. Realises the viscous network (in the par-list's units).
ParList decodeParList(const double* par, int npar);
// A decoded par-list's parameters in the design's units (mm or deg, N or N*mm): what
// encodeParList was given, to the rounding of the two conversions.
ModelParameters designUnitParameters(const ParList& p);

// Now, ISO 8601 UTC to the second ("2026-12-18T22:50:00Z"): the exports' timestamp when
// none is given, and the datasheet's issue date.
std::string utcTimestampNow();

// ---- FIELD statements (.adm fragment) ----
struct FieldExportOptions {
    int fieldId = 1;  // FIELD id of the first modelled direction; the others follow
    int iMarker = 1;
    int jMarker = 2;
    std::string library = "bushing_fiesub";
    std::string routine = "Fiesub";
    UnitSystem units = UnitSystem::MmNS;
    std::string timestamp;  // ISO 8601; empty: now (UTC)
    // false: the par-list in FUNCTION = USER(...) (continued across lines when long);
    // true: the par-list in ARRAY/id, IC, NUMBERS = ... (a value list, which continues on
    // comma lines by the value-list rule) with the FIELD's own id, and the FIELD carrying
    // only USER(0, id): kParListInArray, then the ARRAY's id (the library reads it with
    // the Adams utility c_gtaray)
    bool parListInArray = false;
};
inline constexpr double kParListInArray = 0.0;  // USER(1) of a FIELD whose list is an ARRAY

// One FIELD per modelled direction between the same markers. Throws InputError listing
// the validity errors if the design cannot be calibrated.
std::string exportFieldStatements(const Design& d, const FieldExportOptions& o);

// A statement of an .adm fragment as read back.
struct AdmStatement {
    std::string name;  // upper case, e.g. "FIELD"
    int id = 0;
    int line = 0;                                  // first line
    std::map<std::string, std::string> arguments;  // upper-case key -> raw value text
    std::vector<double> userConstants;             // FUNCTION = USER(...)
};
// Reads statements: NAME/id, continuation lines starting with ',', '!' comments,
// FUNCTION = USER(...) with up to 30 constants, lines of at most 80 characters.
// InputError with line (and column) on any violation.
std::vector<AdmStatement> parseAdm(const std::string& text, const std::string& sourceName);

// A whole dataset (.adm) as read back: the title line, then the statements up to END.
struct AdmDataset {
    std::string title;                     // line 1, as written (Adams reads it as the title)
    std::vector<AdmStatement> statements;  // in file order; the last one is END (id 0)
};
// Reads a complete dataset by the fragment rules above plus what a dataset has: line 1 is
// the title; the statements that take no id (UNITS/, OUTPUT/, ACCGRAV/ ...: id 0); a
// FUNCTION or F1..F8 that is an expression (kept as text, not only USER(...)), which must be
// the last argument or be followed by a backslash; END as the last statement, with nothing
// but comments after it; no NAME/id twice. InputError with line and column otherwise.
AdmDataset parseAdmDataset(const std::string& text, const std::string& sourceName);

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

// ---- Adams/Car bushing property file (.bus, TeimOrbit) ----
// Default curve range: what a vehicle model reaches (Adams extrapolates beyond the table).
inline constexpr double kBusDefaultTravelMm = 10.0;
inline constexpr double kBusDefaultTravelDeg = 30.0;
// Stiff default of a direction the design does not model (a free DOF is worse).
inline constexpr double kBusUnmodelledStiffnessFactor = 10.0;      // x the stiffest Kmax
inline constexpr double kBusUnmodelledStiffnessNPerMm = 1.0e5;     // none of its kind
inline constexpr double kBusUnmodelledStiffnessNmmPerDeg = 1.0e6;  // none of its kind
struct BusExportOptions {
    // curve range +-travel of translational [mm] and rotational [deg] directions; 0: the
    // larger of staticCurveRangeMm (evaluation.hpp) and kBusDefaultTravelMm / ...Deg
    double travelMm = 0.0;
    double travelDeg = 0.0;
    int points = 41;  // curve points (odd, so 0 is one of them)
    std::string timestamp;
};
// Static curve (elastic element + friction backbone, i.e. the virgin friction curve
// from (0, 0)) per modelled direction; equivalent linear damping c = Im K*(w_cal, x0) / w_cal.
// A direction that is not modelled gets the stiff linear default above, no damping, and
// a "$ WARNING" comment saying so (validateDesign warns of it too). The design name is
// written with ' as ` and control characters as blanks (TeimOrbit strings are '...').
std::string exportBusFile(const Design& d, const BusExportOptions& o);

}  // namespace bushing::core
