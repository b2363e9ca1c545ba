#pragma once
// The inputs of one direction as the designer gives them: its type, the calibration
// routine and the numbers each type reads. Plain value types; what each number means,
// its unit, range and design-file key are declared once in inputs.hpp.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/hydro.hpp"

namespace bushing::core {

enum class Routine {
    Exact,     // ours (default): loops reproduce all four calibration numbers
    QsPhase,   // thesis §5.2, eqs 5.2, 5.3 with 4.4, 4.5
    Kmax,      // thesis §5.1, eq 5.1
    Original,  // reconstruction of the original RADBUS routine (§4.1.4)
    // Thesis ch. 7: one viscous branch follows the on-line frequency estimate. Deviation:
    // §7.1 keeps the qs-phase routine's friction (same quasi-static loops); here the viscous
    // law goes through both calibration points exactly (as fractional-kv) and friction gets
    // what the law leaves at f_qs, so its quasi-static loops match K_qs and phi_qs instead.
    VariableFrequency,
    // Thesis §4.2.2: elastic + friction + spring-pot b D^alpha. Deviation: §4.2.2 takes K_qs,
    // K_dyn, phi_dyn and Ffmax; this routine takes K_qs, phi_qs, K_dyn and phi_dyn (b and
    // alpha exactly through both points, friction from the remainder at f_qs), so all rubber
    // routines but kmax and original share one set of calibration points.
    FractionalKelvinVoigt,
};

std::string_view routineName(Routine r);  // "exact", "qs-phase", ...
std::optional<Routine> routineFromName(std::string_view s);
std::vector<Routine> allRoutines();

// Calibration points of one direction. Defaults: a front lower-control-arm bushing at
// the thesis calibration point (15 Hz, 0.5 mm).
struct CalibrationInputs {
    double frequencyHz = 15.0;           // f_cal: calibration frequency, > f_qs
    double qsFrequencyHz = 0.03;         // f_qs: quasi-static test frequency, > 0
    double amplitudeMm = 0.5;            // x0: calibration amplitude, > 0
    double kQsNPerMm = 900.0;            // K_qs: dynamic stiffness |K*| at (f_qs, x0)
    double phaseQsDeg = 4.0;             // phi_qs: loss angle at (f_qs, x0)
    double kDynNPerMm = 1100.0;          // K_dyn: |K*| at (f_cal, x0), > K_qs
    double phaseDynDeg = 9.0;            // phi_dyn: loss angle at (f_cal, x0), > phi_qs
    double ffmaxN = 680.0;               // Ffmax: friction force limit (kmax, original)
    double kmaxFrictionNPerMm = 1010.0;  // Kmax: max tangent stiffness of the loop (kmax)
};

enum class BushingType { Rubber, Linear, Hydro };
std::string_view bushingTypeName(BushingType t);  // "rubber", "linear", "hydro"
std::optional<BushingType> bushingTypeFromName(std::string_view s);

// Linear bushing: stiffness plus damping, the damping given as a coefficient or as a
// loss angle at a frequency (c = k tan(delta) / w).
struct LinearInputs {
    double kNPerMm = 1000.0;  // k, > 0
    double cNsPerMm = 0.0;    // c, >= 0 (used when byLossAngle is false)
    bool byLossAngle = false;
    double lossAngleDeg = 5.0;      // delta in [0, 90)
    double frequencyHz = 15.0;      // where delta holds, > 0
    double dampingNsPerMm() const;  // c, either way
};

// Where an input's value came from, so that what the data did not say stays visible.
enum class InputOrigin {
    Entered,      // typed by the user (the default: an input without a record)
    ReadOffData,  // read off measured data (the start design of a fit)
    Fitted,       // freed by a fit and changed by it
    Assumed,      // the data do not inform it: kept at a value taken from elsewhere
};
std::string_view inputOriginName(InputOrigin o);  // "entered", "read-off-data", "fitted", ...
std::optional<InputOrigin> inputOriginFromName(std::string_view s);
struct InputProvenance {
    InputOrigin origin = InputOrigin::Entered;
    // One short sentence: why (Assumed: what the value is taken from and which test would
    // inform it; Fitted: the start value). May be empty.
    std::string note;
};

// One direction as designed, whatever its type: the type's inputs are read, the others
// kept (so switching a direction's type and back loses nothing).
struct DirectionDesign {
    BushingType type = BushingType::Rubber;
    Routine routine = Routine::Exact;
    CalibrationInputs calibration;
    ElasticParameters elastic;
    int viscousBranches = 16;  // Maxwell branches realising the viscous law (range: inputs.hpp)
    LinearInputs linear;       // type linear
    HydroInputs hydro;         // type hydro (main spring: linear, k_static)
    // Where inputs came from, by key path (inputs.hpp): only inputs not Entered are listed.
    std::map<std::string, InputProvenance> origins;

    InputOrigin originOf(const std::string& key) const;
    const InputProvenance* provenanceOf(const std::string& key) const;  // nullptr: Entered
    // Entered removes the record.
    void setOrigin(const std::string& key, InputOrigin origin, std::string note = {});
};

}  // namespace bushing::core
