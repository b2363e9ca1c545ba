#pragma once
// Fitting a design's inputs to measured data as a nonlinear least-squares problem: the
// objective is the sum of squares of a residual vector (relative complex-stiffness errors,
// steady-loop force samples, table rows, smooth penalties for the physical limits), solved
// by Ceres Solver's bounded trust-region Levenberg-Marquardt from several starts (the given
// start, further given starts, the best points of a small space-filling set inside the
// bounds). Positive inputs are searched on a log scale, phases linearly; the Jacobian is by
// central differences, its columns evaluated in parallel on the machine's cores.
#include <string>
#include <string_view>
#include <vector>

#include "bushing/core/design/inputs.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/support/progress.hpp"

namespace bushing::core {

struct FreeInput {
    std::string key;                  // design key path, e.g. "calibration.k_qs" or "elastic.k"
    double lower = 0.0, upper = 0.0;  // bounds in the input's unit; 0, 0: default bounds
};

enum class FitObjective {
    // Thesis eq 4.9 weighted: sum |K_model - K_meas|^2 / |K_meas|^2 (triangle tests by loop
    // force). Deviation from the thesis: its eq 4.9 sums |K_m - K_s|^2 unweighted, which
    // lets the stiffest test points (high frequency, small amplitude) outweigh the rest; the
    // 1/|K_meas|^2 weight makes every point count by its relative error.
    ComplexStiffness,
    LoopForce,  // sum of (RMS loop force error / peak force)^2 over loop tests (tables by eq 4.9)
    // All of them: every loop test by its RMS loop force error of the steady loop (the
    // loop's whole shape: hardening, friction, phase), every sine test also by its complex
    // stiffness (eq 4.9 weighted), every table row by eq 4.9. Each term is a relative error
    // squared, so each test weighs the same whatever its force level.
    // The design simulated from rest over the whole record (as a solver runs it) is
    // reported (FitResult::loopsBefore/After), not weighed: a rig record usually starts in the
    // state of a test that ran before (at a turning point of a pre-cycled test), which no
    // virgin friction state can match in its first half cycle, and weighing that trades the
    // steady loop away; and the run from rest is driven by the measured displacement, whose
    // sensor noise reverses Berg's friction at every sample (the steady loop is driven by the
    // reconstructed, noise-free excitation). A design whose friction runs in for many cycles
    // is refused by the physical limits instead (kMaxFrictionRunInCycles).
    Combined,
};

// Ranges a fitted design's derived friction must stay in (0: from the data, see
// physicalLimitsFor). Outside them the friction element is degenerate: with x2 many times
// the largest test amplitude it is a spring in disguise whose loop from rest drifts for many
// cycles. A design whose friction loop from rest needs more than kMaxFrictionRunInCycles to
// come within 1 % of its steady loop (validity.hpp) at the largest test amplitude is refused
// as well (read there, not at the design's x0: the same bushing written down at a smaller
// x0 would otherwise be refused; the validity panel's warning stays at x0).
// In the fit, x2 and Ffmax beyond their limits are smooth penalties (the solver sees them);
// the run-in is a hard limit (a design beyond it is not evaluated).
struct PhysicalLimits {
    double maxFrictionX2Mm = 0.0;  // default: kMaxFrictionX2PerAmplitude x largest test amplitude
    double maxFfmaxN = 0.0;        // default: kMaxFfmaxPerPeakForce x largest measured |force|
    // default: kMinFrictionX2PerAmplitude x smallest test amplitude. Below it the friction is
    // a Coulomb step the data cannot resolve (a displacement sensor's noise reverses it at
    // every sample) and a solver must take steps of microns through its tangent Ffmax / x2.
    double minFrictionX2Mm = 0.0;
};
inline constexpr double kMaxFrictionX2PerAmplitude = 5.0;
inline constexpr double kMinFrictionX2PerAmplitude = 0.01;
inline constexpr double kMaxFfmaxPerPeakForce = 3.0;
PhysicalLimits physicalLimitsFor(const std::vector<MeasuredData>& data);

// How well the fit determines one freed input: an approximate standard error from the
// curvature of the objective at the optimum (Gauss-Newton: covariance s^2 (J^T J)^-1 of the
// weighted residuals, s^2 = their sum of squares / (residuals - inputs)), as curve-fitting
// tools report it.
struct InputDetermination {
    std::string key;
    double value = 0.0;
    double standardError = 0.0;  // in the input's unit; +inf: not determined by the data
    bool atLowerBound = false, atUpperBound = false;
};
struct InputCorrelation {
    std::string first, second;
    double correlation = 0.0;
};

struct FitProblem {
    DirectionDesign start;
    std::vector<FreeInput> free;  // empty: defaultFreeInputs(start)
    FitObjective objective = FitObjective::ComplexStiffness;
    PhysicalLimits limits;  // 0: physicalLimitsFor(data)
    // Further starts (e.g. the user's design beside the one read off the data): only their
    // freed inputs are read (the rest is `start`'s).
    std::vector<DirectionDesign> otherStarts;
    // Points of a space-filling (Latin hypercube) set inside the bounds evaluated before the
    // least-squares runs; the best kSpaceFillingStarts valid ones become further starts.
    int spaceFillingPoints = 12;
    unsigned seed = 20261223;  // of the space-filling set (the same problem, the same fit)
    // Evaluations of the objective (one residual vector each) over all starts; the fit stops
    // at this budget and says so (FitOutcome::Budget).
    int maxEvaluations = 4000;
    // Inputs freed in a second stage, from `optionalStart` (their values, in this order),
    // after the fit of `free` has ended: kept only when they lower the objective by more
    // than kOptionalGain (e.g. a hardening onset the start could not see in the loops).
    std::vector<FreeInput> optionalFree;
    std::vector<double> optionalStart;
    // A table curve read off a loop (the name of that loop test; "" for none): after the fit
    // of `free` has ended, the table is corrected to the loop (start_design.hpp
    // tableCorrectedToLoop: the centre line of the fitted model's steady-loop force error
    // taken off its points) and the fit run again from there, up to kTableRefinements
    // times while each lowers the objective by more than kTableRefinementGain. The table
    // is read off the loop's centre line with the start's friction; the fit moves the
    // friction, whose share of the centre line then changes, and the correction gives it
    // back to the table.
    std::string tableLoop;
    // Other problems on the same data, fitted as well (e.g. the start with a parametric
    // elastic curve beside the one with a tabulated curve): the result with the lowest
    // objective is returned, its status naming what was tried. Each is fitted with this
    // problem's objective, limits, budget (each its own) and space-filling settings.
    std::vector<FitProblem> alternatives;
    std::string label;  // what this problem is, for that status (e.g. "table curve")
    // A polynomial-asymmetric start: the symmetric curve is fitted first (the _neg inputs
    // held equal to the positive side's: not freed, copied after), and its optimum joins
    // the starts. The per-side problem has twice the hardening inputs, strongly correlated
    // (x1 with c1); from the per-side reading alone the solver may settle in a worse basin
    // than the symmetric fit's.
    bool symmetricFirst = false;
};
inline constexpr double kOptionalGain = 0.02;
inline constexpr int kTableRefinements = 4;
inline constexpr double kTableRefinementGain = 0.01;
inline constexpr int kSpaceFillingStarts = 2;

// How a fit ended. Converged only when a tolerance of the solver ended the best start's
// run (FitResult::stopCriterion names it); a run stopped at the evaluation budget is not
// converged, whatever its objective.
enum class FitOutcome {
    Converged,
    Budget,        // the evaluation budget ran out before a tolerance was met
    Cancelled,     // by the ProgressSink
    Failed,        // the solver or the objective failed (optimiserError says why)
    NoValidDesign  // no start could be made valid
};
std::string_view fitOutcomeName(FitOutcome o);  // "converged", "stopped at the budget", ...

// One loop test's two figures (RMS force error, % of the record's peak |force|): the steady
// loop (weighed by the objective) and the design simulated from rest over the whole record
// (reported only, see FitObjective::Combined).
struct LoopFitFigures {
    std::string test;
    double steadyRmsPct = 0.0, fromRestRmsPct = 0.0;
};
// The figures of every loop test of `data` for design d (data order; empty when d does not
// calibrate): what FitResult::loopsBefore / loopsAfter hold, for a design before a fit runs.
std::vector<LoopFitFigures> loopFitFigures(const DirectionDesign& d,
                                           const std::vector<MeasuredData>& data);

struct FitResult {
    // The best design found (the start if nothing better). Its origins are the start's, the
    // freed inputs the fit changed Fitted (note: the start value).
    DirectionDesign design;
    bool ok = false;  // `design` passes the validity checks
    FitOutcome outcome = FitOutcome::Failed;
    bool cancelled = false;  // outcome == Cancelled
    bool converged = false;  // outcome == Converged (a tolerance, never the budget)
    // The tolerance that ended the best start's run: "function tolerance", "gradient
    // tolerance" or "step tolerance" (with Ceres's figures); "" unless converged.
    std::string stopCriterion;
    // What went wrong in the optimiser ("" if nothing): the solver's message or the
    // exception thrown while evaluating the objective. The fit keeps the best design found
    // before it.
    std::string optimiserError;
    std::string status;  // human-readable: the outcome, the criterion, starts, bounds
    int evaluations = 0;
    double objectiveStart = 0.0, objectiveEnd = 0.0;  // objectiveStart: +inf for an invalid start
    // Starts run (given, further given, space-filling) and how many of them ended within
    // 1 % of the best objective.
    int starts = 0, startsAtOptimum = 0;
    // What the start broke and how it was moved inside (one sentence each, with figures):
    // a start that cannot be calibrated or whose friction runs in too long is moved towards
    // a valid point of the space-filling set; a friction x2 or Ffmax beyond the physical
    // limits is pulled inside by the penalty.
    std::vector<std::string> startNotes;
    // Freed inputs that end at a bound (the optimum may lie beyond it).
    std::vector<std::string> heldByBound;
    // Derived friction figures that end at a physical limit (within 2 %), one sentence each.
    std::vector<std::string> heldByLimit;
    // The second stage (FitProblem::optionalFree): "" when there was none, else what it did.
    std::string optionalStage;
    // The table refinements (FitProblem::tableLoop): "" when there were none, else how many
    // were kept and what the objective did.
    std::string tableStage;
    // FitProblem::alternatives: "" when there were none, else each problem's objective and
    // which was kept.
    std::string alternativesStage;
    DeviationTable before, after;
    std::vector<LoopFitFigures> loopsBefore, loopsAfter;  // one per loop test, data order
    std::vector<FreeInput> free;                          // with the bounds used
    PhysicalLimits limits;                                // as used
    // One per freed input, in `free`'s order (empty when the fit found no valid design).
    std::vector<InputDetermination> determination;
    // Pairs of freed inputs whose estimates correlate by more than 0.95 in magnitude.
    std::vector<InputCorrelation> correlations;
    // Features of the data the model family cannot follow (modelFamilyLimits).
    std::vector<std::string> familyLimits;
};

// Features of the data no rubber routine can follow, one sentence each with the figures:
// a loss angle or a stiffness that falls with frequency at one amplitude (every routine's
// viscous law raises both between f_qs and f_cal: K_dyn > K_qs, phi_dyn > phi_qs). A trend
// counts when its least-squares change over the tested range (against log frequency) exceeds
// 0.5 deg or 1 %.
std::vector<std::string> modelFamilyLimits(const std::vector<MeasuredData>& data);

// `key` with the default bounds around d's value: phases 0.2..45 deg, everything else
// x/2..2x. Bounds 0, 0 when the key names no number of the design.
FreeInput withDefaultBounds(const DirectionDesign& d, const std::string& key);
// The inputs a routine uses that a fit frees by default: its calibration points (not the
// test frequencies and amplitude, nor the elastic curve), bounds 0, 0 (= default).
std::vector<FreeInput> defaultFreeInputs(const DirectionDesign& d);

// Whether two test amplitudes count as the same amplitude (within 5 % of the first): one
// rule for the Kelvin-Voigt fit, its amplitude choice in the designer and the CLI.
bool sameAmplitude(double firstMm, double otherMm);
// (designInput, the field a key names: inputs.hpp)

// Throws InputError for unknown keys, bad bounds (0 < lower < upper, finite), no tests. A
// start that fails validation is moved inside (FitResult::startNotes); when no valid design
// is found the result says so (outcome NoValidDesign, ok false).
FitResult fitDesign(const FitProblem& problem, const std::vector<MeasuredData>& data,
                    ProgressSink* progress = nullptr);
// The objective `problem` gives design d (its objective, physical limits from the data
// unless set, penalties included): +inf when d is not admitted. What a fit's objectiveEnd
// is compared with (e.g. a hidden design's in a recovery test).
double fitObjective(const FitProblem& problem, const DirectionDesign& d,
                    const std::vector<MeasuredData>& data);

// Fractional Kelvin-Voigt viscous part by eq 4.9 (thesis §4.2.1): K_s(w) = K + b (i w)^alpha
// fitted to measured complex stiffness points (all at one amplitude), minimising
// sum |K_s - K_m|^2 / |K_m|^2 (eq 4.9 weighted by 1/|K_m|^2, see FitObjective).
//   Pure:         K real, the model of eq 4.9 as the thesis writes it (elastic + spring-pot).
//   WithFriction: K = K' + i K'' complex and rate independent: the elastic element plus
//                 the friction element's equivalent stiffness at the test amplitude (a
//                 friction loop gives the same out-of-phase stiffness at every rate). This
//                 is the form the fractional-kv routine (elastic + friction + spring-pot)
//                 can take: see applyKelvinVoigtFit.
enum class KelvinVoigtForm { Pure, WithFriction };
struct KelvinVoigtFit {
    double kNPerMm = 0.0, bNsAlphaPerMm = 0.0, alpha = 0.0;
    double lossNPerMm = 0.0;   // K'' (WithFriction), >= 0; 0 for Pure
    double residual = 0.0;     // sum |K_s - K_m|^2 / |K_m|^2
    double amplitudeMm = 0.0;  // mean of the points' (0 if the table has none)
    int points = 0;
};
// Throws InputError for fewer than two points (three for WithFriction), points whose
// amplitudes differ by more than 5 %, or non-positive frequencies or stiffnesses.
KelvinVoigtFit fitFractionalKelvinVoigt(const std::vector<StiffnessPoint>& points,
                                        KelvinVoigtForm form = KelvinVoigtForm::Pure);
// The stiffness points a data set gives: table rows as they are, each loop test by its
// first-harmonic K_dyn and loss angle (the same analysis as the model).
std::vector<StiffnessPoint> stiffnessPoints(const std::vector<MeasuredData>& data);

// `start` turned into a fractional-kv direction whose model reproduces the fitted law:
// x0 = the fit's amplitude (start's x0 if 0), the calibration points K_qs, phi_qs at f_qs
// and K_dyn, phi_dyn at f_cal read off K_s(w) = K + i K'' + b (i w)^alpha. The routine's
// exact step (alpha = 2 arg(dK)/pi, b = |dK| / (w_cal^alpha - w_qs^alpha)) then returns
// the fitted b and alpha, and friction gets K + i K'' - Ke. The elastic curve (K, c1, c2,
// Kmax together) is scaled to Ke = 0.6 K when Ke would leave less than 20 % of K for
// friction; `note` says so.
// Throws InputError when the fit has no loss left for friction (K'' = 0: use the
// WithFriction form) or K <= 0.
DirectionDesign applyKelvinVoigtFit(const DirectionDesign& start, const KelvinVoigtFit& fit,
                                    std::string* note = nullptr);

}  // namespace bushing::core
