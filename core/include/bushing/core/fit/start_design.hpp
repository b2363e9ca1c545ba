#pragma once
// A start design read off measured data, so that a fit starts near the measured bushing
// instead of near an unrelated example, and frees what the data inform.
//
//   elastic curve  the centre line of the quasi-static reference loop (the mean of its
//                  loading and unloading branches, less the friction element's share of it),
//                  in one of three kinds (StartDesignOptions::elastic):
//                  table: the centre line itself, sampled at kStartTablePoints deflections
//                  over the loop's range (denser towards its turning points, where a bump
//                  stop bends the curve most), each a local quadratic regression of each
//                  branch's samples, the turning points' own samples at the ends, made
//                  strictly increasing (isotonic regression); the fit scales each side
//                  (0.5..2), corrects the table to the loop (FitProblem::tableLoop) and,
//                  for an Auto start, fits the polynomial beside it (`alternative`);
//                  polynomial: symmetrised about x = 0, for each pair of onsets (x1, x2) on a
//                  grid the curve is linear in (K, c1, c2) >= 0 (non-negative least squares);
//                  Kmax 25 % above the steepest tangent reached within the measured range;
//                  polynomial-asymmetric: K from the symmetric fit, then each side's onsets,
//                  coefficients and cap fitted to that side alone with K held; the fit
//                  frees each side whose hardening the loop shows (the other side in the
//                  second stage) and starts from the symmetric fit's optimum as well
//                  (FitProblem::symmetricFirst).
//                  Auto (the default) takes the table when the reference loop is
//                  quasi-static and reaches as far as the tests do (no loop test goes more
//                  than kFartherReach farther, where a table would continue as a straight
//                  line); otherwise the symmetric polynomial, whose hardening a larger loop
//                  informs. Why: the slow test measures the static curve; a table keeps its
//                  asymmetry and bump stops as measured, where the thesis's polynomial
//                  forces a shape on it, but a table says nothing beyond the loop it was
//                  read off;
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
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/measured/measured.hpp"

namespace bushing::core {

// The kind of elastic curve a start design reads off the reference loop.
enum class StartElastic {
    Auto,                  // table or polynomial, by the data (see above)
    Table,                 // the loop's centre line as a table
    Polynomial,            // the thesis's symmetric polynomial
    PolynomialAsymmetric,  // the polynomial with each side's own hardening
};
// "auto", "table", "polynomial", "polynomial-asymmetric"
std::string_view startElasticName(StartElastic e);
std::optional<StartElastic> startElasticFromName(std::string_view s);

// Points of a table read off a loop's centre line (before monotone pooling merges any).
inline constexpr int kStartTablePoints = 35;

struct StartDesignOptions {
    StartElastic elastic = StartElastic::Auto;
};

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

    // A table start (StartElastic::Auto) keeps the polynomial start read off the same data
    // here: its fit runs beside the table's (FitProblem::alternatives).
    std::shared_ptr<const StartDesign> alternative;
    // Further starts of the same fit (FitProblem::otherStarts): for polynomial-asymmetric,
    // the symmetric polynomial's reading with both sides alike (the asymmetric reading's
    // per-side fits may start the solver in a worse basin than the symmetric one).
    std::vector<DirectionDesign> otherStarts;

    // The fit this start implies, as `bushing-cli fit` without --design runs it: this design,
    // the free inputs above, the Combined objective; a table's refinement to its loop and,
    // with `alternative`, the polynomial's fit beside it.
    FitProblem problem() const;
};

// Throws InputError when the data hold no loop test (a table alone cannot give the elastic
// curve) or the reference loop has too few samples on a branch.
StartDesign startDesignFromData(const std::vector<MeasuredData>& data,
                                const StartDesignOptions& options = {});

// A table design's curve corrected to a loop: each point's force less the centre line (the
// mean of the branches, as the table was read) of the design's steady-loop force error on
// `loop` (model - measured), so that the centre line the whole model draws (elastic, the
// friction's and the viscous network's shares) is the measured one; the side scales folded
// in (1 after). What the fit's table refinement applies (FitProblem::tableLoop). A design
// that is not a table or does not calibrate is returned as it is.
DirectionDesign tableCorrectedToLoop(const DirectionDesign& d, const MeasuredLoop& loop);

// Whether the data inform the dynamic calibration points: a sine test at a frequency above
// 2 Hz or a stiffness-table row.
bool dataInformDynamics(const std::vector<MeasuredData>& data);

}  // namespace bushing::core
