#pragma once
#include <string>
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

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/support/issue.hpp"

namespace bushing::core {

std::vector<Issue> validate(const DirectionDesign& d);

// Ke used by the routines: first-harmonic stiffness of the elastic element at x0
// (equals K when x0 <= x1).
double calibrationElasticStiffness(const DirectionDesign& d);
// The input that sets Ke, for messages: its key ("elastic.k"; a table: "elastic.scale_pos")
// and how a remedy names it ("the elastic K"; "the elastic table's forces (scale_pos,
// scale_neg)").
struct ElasticStiffnessInput {
    std::string key;
    std::string phrase;
};
ElasticStiffnessInput elasticStiffnessInput(const DirectionDesign& d);

// Individual bounds, exposed for messages and tests.
// qs-phase: a Berg loop dissipates less than 4*Ff0*x0, so
//   pi*K_qs*sin(phi_qs) < 4*(K_qs - Ke); the largest admissible phi_qs [deg] (90 if none).
double qsPhaseMaxPhaseQsDeg(double kQs, double ke);
// original: the friction energy pi*x0^2*K_qs*sin(phi_dyn) must stay below 4*Ffmax*x0;
// the smallest admissible Ffmax [N].
double originalMinFfmaxN(double kQs, double phaseDynDeg, double amplitudeMm);

// Cycles of x = -x0 cos(w t) from rest at the turning point -x0 (virgin friction there: a
// record or a solver run that starts at a peak displacement, the worst start for a loop of
// amplitude x0, whose steady loop is centred half a stroke away) until the friction
// element's loop comes within `tolerance` of its steady loop at x0: the largest force
// difference of a cycle's loop from the steady one (at its reversal points, where they
// differ most) relative to the bushing's rate-independent peak force there (the elastic
// force at x0 plus Ff0, eq 4.4). Berg's law is rate independent, so the cycles follow in
// closed form from reversal to reversal. Returns maxCycles + 1 when not reached by then, 0
// for a disabled element (Ffmax = 0).
struct FrictionParameters;
int frictionCyclesToSteady(const FrictionParameters& p, const ElasticParameters& elastic,
                           double amplitudeMm, double tolerance = 0.01, int maxCycles = 1000);
// Cycles from rest beyond which calibrate() warns (and a fit refuses the design): a solver
// starts from rest and would see a different bushing for that long.
inline constexpr int kMaxFrictionRunInCycles = 20;
inline constexpr double kFrictionRunInTolerance = 0.01;

}  // namespace bushing::core
