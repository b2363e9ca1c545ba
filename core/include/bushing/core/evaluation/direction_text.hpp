#pragma once
// The core's texts in the units of the direction they concern. The validity checks, the
// routines and the deviation table word their texts in translational units (mm, N, N/mm,
// N/mm^3, N*s/mm); a rotational direction reads the same numbers as deg and N*mm
// (direction.hpp), so its texts are shown with those labels: by the CLI and on the
// datasheet.
#include <string>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/direction.hpp"
#include "bushing/core/support/issue.hpp"

namespace bushing::core {

// A core text in the units of `direction`: in a rotational direction each unit that
// follows a number is replaced by the direction's label (unitLabel, ASCII), so "x0 of 5 mm"
// reads "x0 of 5 deg" on rz. Translational directions: the text as it is.
std::string inDirectionUnits(const std::string& coreText, Direction direction);
// formatIssue ("error [key]: message") in the units of `direction`.
std::string formatIssueIn(const Issue& issue, Direction direction);
// The direction an issue of validateDesign names by its first input
// ("directions.rz.calibration.k_qs" -> rz); x when it names none.
Direction issueDirection(const Issue& issue);
// formatDeviationTable in `direction`'s units (a rotational direction's amplitudes are
// degrees, its stiffnesses N*mm/deg; the columns as wide).
std::string deviationTableIn(const DeviationTable& t, Direction direction);

}  // namespace bushing::core
