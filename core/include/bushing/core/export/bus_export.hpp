#pragma once
// The Adams/Car bushing property file (.bus, TeimOrbit) of a design.
#include <string>

#include "bushing/core/design/design.hpp"

namespace bushing::core {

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
