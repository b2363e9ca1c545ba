#pragma once
// Validity of one direction's inputs: every finding with the inputs it names and what to
// change. Errors block calibration and export; warnings do not.
//
// validate() decides what the inputs alone decide: each input in its range (inputs.hpp),
// the rules between inputs, what each routine needs that has a closed form (the Berg
// loop's energy bound, eq 5.1's Kmax > Ke, ...), the per-type rules of linear and hydro
// directions, and the usual-range warnings. calibrate() runs it first and adds only what
// the routine itself finds (the realised viscous network leaves friction no damping).
// This module does not depend on the calibration.
#include <vector>

#include "bushing/core/direction_design.hpp"
#include "bushing/core/issue.hpp"

namespace bushing::core {

std::vector<Issue> validate(const DirectionDesign& d);

// Ke used by the routines: first-harmonic stiffness of the elastic element at x0
// (equals K when x0 <= x1).
double calibrationElasticStiffness(const DirectionDesign& d);

// Individual bounds, exposed for messages and tests.
// qs-phase: a Berg loop dissipates less than 4*Ff0*x0, so
//   pi*K_qs*sin(phi_qs) < 4*(K_qs - Ke); the largest admissible phi_qs [deg] (90 if none).
double qsPhaseMaxPhaseQsDeg(double kQs, double ke);
// original: the friction energy pi*x0^2*K_qs*sin(phi_dyn) must stay below 4*Ffmax*x0;
// the smallest admissible Ffmax [N].
double originalMinFfmaxN(double kQs, double phaseDynDeg, double amplitudeMm);

}  // namespace bushing::core
