#pragma once
// A start design read off measured data, so that a fit starts near the measured bushing
// instead of near an unrelated example, and frees what the data inform.
//
//   elastic curve  fitted to the centre line of the quasi-static reference loop (the mean of
//                  its loading and unloading branches, less the friction element's share of
//                  it), symmetrised about x = 0: for each pair of onsets (x1, x2) on a grid
//                  the curve is linear in (K, c1, c2) >= 0 (non-negative least squares);
//                  Kmax 25 % above the steepest tangent reached within the measured range;
//   friction       Berg's (Ffmax, x2) fitted to the loop's half-width (half the difference
//                  of the branches, where the elastic curve cancels), whose level at the
//                  centre sets Ffmax and whose closing towards the turning points sets x2;
//   viscous law    a spring-pot b (i w)^alpha fitted to what the sine tests and table rows
//                  have beyond the elastic and friction elements at their amplitude; with no
//                  such test the law is not informed and is the built-in design's (K_dyn /
//                  K_qs and phi_dyn - phi_qs of the default calibration points);
//   calibration    K_qs, phi_qs at f_qs (the reference loop's frequency) and K_dyn, phi_dyn
//                  at f_cal, read off that start model at x0 (the dynamic tests' amplitude, or
//                  the default 0.5 mm). The routine is exact.
//   origins        every number the design reads is ReadOffData, except f_cal (entered: where
//                  the dynamic points are stated) and the notInformed inputs (Assumed, with
//                  what they are taken from and which test would inform them).
// The quasi-static reference loop is the largest-amplitude loop test below 1 Hz (else the
// lowest-frequency loop). Viscous forces are neglected in it (documented choice: at rig
// speeds of a quasi-static test they are a few percent of the friction force).
#include <string>
#include <vector>

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/measured/measured.hpp"

namespace bushing::core {

struct StartDesign {
    DirectionDesign design;
    // The inputs the data inform, with bounds from the data (see defaultDataBounds): what a
    // fit frees by default.
    std::vector<FreeInput> free;
    // The routine's inputs the data do not inform (kept at their start value by a fit).
    std::vector<std::string> notInformed;
    // What was read from which test, one line each.
    std::vector<std::string> notes;
    // Figures of the reference loop.
    std::string referenceTest;
    double referenceAmplitudeMm = 0.0;
    double referenceSecantNPerMm = 0.0;
    double peakForceN = 0.0;          // the largest |force| of any loop test
    double largestAmplitudeMm = 0.0;  // of any test

    // The fit this start implies, as `bushing-cli fit` without --design runs it: this design,
    // the free inputs above, the Combined objective.
    FitProblem problem() const;
};

// Throws InputError when the data hold no loop test (a table alone cannot give the elastic
// curve) or the reference loop has too few samples on a branch.
StartDesign startDesignFromData(const std::vector<MeasuredData>& data);

// Whether the data inform the dynamic calibration points: a sine test at a frequency above
// 2 Hz or a stiffness-table row.
bool dataInformDynamics(const std::vector<MeasuredData>& data);

}  // namespace bushing::core
