#pragma once
// Calibration routines: designer inputs (calibration points) -> model parameters
// (thesis Table 4.4 as modified in §5.2).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/design/validity.hpp"
#include "bushing/core/model/direction.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/support/issue.hpp"

namespace bushing::core {

struct Design;  // design.hpp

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

// Every finding of a whole design, as calibrate() reports them for each modelled
// direction (inputs prefixed "directions.<d>."), plus a warning for each direction that
// is not modelled (exported as zero stiffness).
std::vector<Issue> validateDesign(const Design& d);
// One direction's part of that: calibrate()'s findings with the inputs prefixed
// "directions.<name>.", or (null design) the warning that it is not modelled.
std::vector<Issue> directionIssues(Direction direction, const DirectionDesign* d);

}  // namespace bushing::core
