#pragma once
// Validity checks of one rubber direction: every finding with the inputs it names and
// what to change. Errors block calibration and export; warnings do not.
#include <vector>

#include "bushing/core/calibration.hpp"

namespace bushing::core {

std::vector<Issue> validate(const DirectionDesign& d);

// Individual bounds, exposed for messages and tests.
// qs-phase: a Berg loop dissipates less than 4*Ff0*x0, so
//   pi*K_qs*sin(phi_qs) < 4*(K_qs - Ke); the largest admissible phi_qs [deg] (90 if none).
double qsPhaseMaxPhaseQsDeg(double kQs, double ke);
// original: the friction energy pi*x0^2*K_qs*sin(phi_dyn) must stay below 4*Ffmax*x0;
// the smallest admissible Ffmax [N].
double originalMinFfmaxN(double kQs, double phaseDynDeg, double amplitudeMm);

}  // namespace bushing::core
