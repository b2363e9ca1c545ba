#pragma once
// What the FMU is, declared once for the exporter (modelDescription.xml, fmu_export.cpp)
// and the FMU's binary (fmu_binary.cpp): its variables with their value references, and
// the resource file that carries the modelled directions' inputs into the binary.
#include <string>
#include <utility>
#include <vector>

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/export/par_list.hpp"

namespace bushing::fmu {

// The modelled directions of a design (same_as resolved) and the unit system of the
// FMU's inputs and outputs (SI: m-N-s; --units mm-N-s: mm, N, N.mm).
// Model Exchange's continuous states of a direction: its Maxwell branch forces (as many
// as the calibration at export realised; the binary's calibration at initialisation must
// not need more) and, for a hydro-bushing, the fluid column's y and y'.
struct DirectionStates {
    int branches = 0;
    bool hydro = false;
};

struct FmuModel {
    core::UnitSystem units = core::UnitSystem::MNS;
    std::vector<std::pair<core::Direction, core::DirectionDesign>> directions;
    std::vector<DirectionStates> states;  // one per direction
    // Model Exchange is offered unless a direction runs the variable-frequency routine
    // (its frequency estimate is a sampled tracker, no differential equation).
    bool modelExchange() const;
    int stateCount() const;
};

enum class VariableKind {
    Displacement,  // input: dx .. az, marker I relative to J in J's axes
    Velocity,      // input: vx .. wz
    Force,         // output: Fx .. Tz on I (the FIELD export's sign: restoring, -F)
    Parameter,     // a design input of a direction (design units), fixed after init
    State,         // Model Exchange: a continuous state (local)
    Derivative,    // Model Exchange: its time derivative (local)
};

struct FmuVariable {
    unsigned valueReference = 0;
    std::string name;  // "dx", "Fx", "x.calibration.k_qs"
    VariableKind kind = VariableKind::Parameter;
    bool integer = false;  // a count (fmi2Integer); else fmi2Real
    std::string unit;      // "" for none
    double start = 0.0;    // inputs: 0; parameters: the design's value
    std::string description;
    int direction = 0;                      // 0 .. 5 (x .. rz)
    std::size_t designDirection = 0;        // index into FmuModel::directions
    const core::InputDef* input = nullptr;  // parameters: the row of the inputs table
    int state = -1;  // states and derivatives: the index in the continuous-state vector
};

// Value references: displacement 0 + d, velocity 6 + d, force 12 + d (d = 0 .. 5, the
// modelled directions only), parameters from 100 on in direction and table order.
// States from 1000 and their derivatives from 2000 (in the order of the continuous-state
// vector). Counts (the branch count) are not parameters: the states are laid out when the
// FMU is written.
constexpr unsigned kDisplacementVr = 0, kVelocityVr = 6, kForceVr = 12, kFirstParameterVr = 100,
                   kFirstStateVr = 1000, kFirstDerivativeVr = 2000;

// Every variable, in the order of modelDescription.xml's ModelVariables.
std::vector<FmuVariable> fmuVariables(const FmuModel& m);

// resources/model.txt: format line, units, each direction's type, routine, flags and
// every input of the table with 17 digits. The binary reads it back (exact round trip);
// InputError for a file it cannot read.
std::string modelResourceText(const FmuModel& m);
FmuModel parseModelResource(const std::string& text);

// The FMU's GUID: a hash of the resource text, as {8-4-4-4-12} hex digits; the binary
// checks the GUID it is instantiated with against the one of the resource it finds.
std::string fmuGuid(const std::string& modelResource);

// Names: the inputs and outputs of direction d ("dx", "vx", "Fx"; rx: "ax", "wx", "Tx").
std::string displacementName(int d);
std::string velocityName(int d);
std::string forceName(int d);

}  // namespace bushing::fmu
