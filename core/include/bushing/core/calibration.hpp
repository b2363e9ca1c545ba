#pragma once
// Calibration routines: designer inputs (calibration points) -> model parameters
// (thesis Table 4.4 as modified in §5.2).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bushing/core/elastic.hpp"
#include "bushing/core/hydro.hpp"
#include "bushing/core/issue.hpp"
#include "bushing/core/model.hpp"

namespace bushing::core {

enum class Routine {
    Exact,                  // ours (default): loops reproduce all four calibration numbers
    QsPhase,                // thesis §5.2, eqs 5.2, 5.3 with 4.4, 4.5
    Kmax,                   // thesis §5.1, eq 5.1
    Original,               // reconstruction of the original RADBUS routine (§4.1.4)
    VariableFrequency,      // thesis ch. 7: viscous branch follows the on-line frequency estimate
    FractionalKelvinVoigt,  // thesis §4.2.2: elastic + friction + spring-pot b D^alpha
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

// One direction as designed, whatever its type: the type's inputs are read, the others
// kept (so switching a direction's type and back loses nothing).
struct DirectionDesign {
    BushingType type = BushingType::Rubber;
    Routine routine = Routine::Exact;
    CalibrationInputs calibration;
    ElasticParameters elastic;
    int viscousBranches = 16;  // Maxwell branches realising the viscous law (2..40; < 16 warns)
    LinearInputs linear;       // type linear
    HydroInputs hydro;         // type hydro (main spring: linear, k_static)
};

// Inputs (key paths) the routine reads.
std::vector<std::string> routineInputs(Routine r);

struct CalibrationResult {
    ModelParameters parameters;
    std::vector<Issue> issues;  // errors mean `parameters` must not be used
    bool ok() const { return !hasErrors(issues); }
    // Diagnostics: the targets the routine split the calibration points into.
    std::complex<double> frictionTargetNPerMm;  // friction first harmonic at x0
    std::complex<double> viscousTargetNPerMm;   // viscous stiffness at f_cal
    double elasticStiffnessNPerMm = 0.0;        // Ke: elastic first harmonic at x0
};

// Never throws for bad numbers: impossible inputs come back as error issues.
CalibrationResult calibrate(const DirectionDesign& d);

// Ke used by the routines: first-harmonic stiffness of the elastic element at x0
// (equals K when x0 <= x1).
double calibrationElasticStiffness(const DirectionDesign& d);

}  // namespace bushing::core
