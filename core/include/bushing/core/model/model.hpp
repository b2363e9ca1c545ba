#pragma once
// The rubber bushing model of one direction (thesis Figure 4.1): elastic, friction and
// viscous elements in parallel, plus an optional fractional spring-pot.
//   F(t) = F_elastic(x) + F_friction(x, history) + F_viscous(history) [+ b*D^alpha x]
#include <complex>
#include <vector>

#include "bushing/core/model/berg_friction.hpp"
#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/hydro.hpp"
#include "bushing/core/model/spring_pot.hpp"
#include "bushing/core/model/viscous.hpp"

namespace bushing::core {

// Everything the solver needs for one direction. `viscous` is the realisation of
// `viscousLaw` with `realization` (realizeFractionalLaw), so an exporter may carry the
// law and the spec instead of the branches.
struct ModelParameters {
    ElasticParameters elastic;
    FrictionParameters friction;
    FractionalLaw viscousLaw;
    RealizationSpec realization;
    ViscousNetwork viscous;
    SpringPotParameters springPot;  // b = 0: not part of the model (rubber routines)
    HydroParameters hydro;          // k_b = 0: no fluid branch (all but hydro-bushings)
    // Variable-frequency model (thesis ch. 7): instead of the Maxwell network, one Maxwell
    // branch whose spring and damper follow the excitation frequency estimated on line,
    // so that at that frequency it has exactly the viscous law's stiffness.
    bool variableFrequency = false;
    double vfInitialFrequencyHz = 15.0;  // estimate before the first sound one (f_cal)
};

// On-line excitation frequency of the variable-frequency model, from the times between
// reversals of the motion (turning points of x). The thesis (ch. 7) estimates it from two
// successive samples as w^2 = (v2^2 - v1^2) / (x1^2 - x2^2), which assumes an oscillation
// about zero (a static preload biases it) and takes differences of squares of small
// step-to-step changes (noise on the velocity shows amplified). The turning-point times do
// not depend on a static offset, nor on the velocity at all:
//  - a reversal is a retreat from the running extreme by more than kReversalHysteresis of
//    the swing since the previous turning point (ripple of a smaller, faster component
//    is not a reversal: the estimate follows the dominant motion, thesis Figures 7.1-7.2);
//  - its time is the vertex of the parabola through the extreme sample and its two
//    neighbours (any step sizes), so the estimate is exact to O(h^3) on a sampled sine;
//  - w = 2 pi / (the last two half-periods), from the second turning point on;
//  - a swing that has faded (a preload ramp, then a small vibration about it: the retreats
//    never reach the hysteresis of the ramp's swing) is re-based when the extreme is older
//    than one period of the current estimate and the motion has retreated from it: the
//    extreme counts as a turning point and the hysteresis restarts at the new scale.
// As in the thesis, the previous estimate is held where none is sound: before the second
// turning point, at rest, and when the new value lies outside [wMin, wMax].
struct FrequencyTracker {
    static constexpr double kReversalHysteresis = 0.3;
    double clockS = 0.0;                     // time since the first sample
    int direction = 0;                       // +1 rising, -1 falling, 0 not moved yet
    double extremeMm = 0.0, extremeS = 0.0;  // running extreme since the last reversal
    double beforeMm = 0.0, beforeS = -1.0;   // the sample before it (beforeS < 0: none)
    double afterMm = 0.0, afterS = -1.0;     // the sample after it (afterS <= extremeS: none)
    double oppositeMm = 0.0;                 // the previous turning point (the start at first)
    double turnS = -1.0;                     // time of the previous turning point (< 0: none)
    double halfS = 0.0;                      // the previous half-period (0: none)
};
// Relaxed tracker at displacement x (the start is no turning point).
FrequencyTracker frequencyTrackerAt(double xMm);
// Advances the tracker by a step of length h > 0 from xPrev to x and returns the estimate
// (`previous` where no new one is sound).
double trackFrequencyRadPerS(FrequencyTracker& s, double hS, double xPrevMm, double xMm,
                             double previous, double wMin, double wMax);
// The Maxwell branch (k, c) whose complex stiffness at w equals the law's.
MaxwellBranch maxwellMatchingLaw(const FractionalLaw& law, double omegaRadPerS);

// State of the fluid column and of the variable-frequency branch: plain values, so that a
// solver library keeps it in fixed storage and copies it at will.
struct ExtraState {
    double hydroYMm = 0.0;        // fluid column y (relaxed: y = x)
    double hydroYdMmPerS = 0.0;   // y'
    double vfOmegaRadPerS = 0.0;  // frequency estimate (0: the initial frequency)
    double vfBranchForceN = 0.0;  // the variable branch's force
    FrequencyTracker vfTracker;
};

// What a step of length h > 0 needs that depends on h alone (Model::stepCoefficients): a
// solver that keeps the step size keeps them, and then computes no exponential.
struct StepCoefficients {
    double hS = 0.0;                    // the step length, > 0
    const double* decays = nullptr;     // exp(-h/tau_i), one per Maxwell branch
    double networkTangentNPerMm = 0.0;  // sum_i c_i (1 - decays[i]) / h: the network's dF/dx
    HydroStep hydro{};                  // the fluid column's update (hydro-bushings)
};

// Time-domain state of the rate-dependent and history-dependent elements.
struct ModelState {
    BergState friction;
    std::vector<double> branchForceN;  // one per Maxwell branch
    ExtraState extra;
    double timeS = 0.0;
    double xMm = 0.0;
};

// Precomputed evaluator; value state goes in and out, so a solver can keep, copy and
// restore states at will (trial calls, rejected steps).
class Model {
  public:
    explicit Model(ModelParameters p);

    const ModelParameters& parameters() const { return p_; }
    const ElasticCurve& elastic() const { return elastic_; }

    // Relaxed, virgin state at time t0 and displacement x0, as a solver starts (a preload
    // held from the first sample gives the static force): every Maxwell branch and the
    // variable branch at zero force, the fluid column at y = x0 at rest, friction virgin
    // with its reference at (x0, 0), the frequency tracker with no turning point yet.
    ModelState initialState(double t0S = 0.0, double x0Mm = 0.0) const;
    // The same for caller-owned storage (the solver library's fixed-size states).
    void relaxAt(double x0Mm, BergState& friction, double* branchForceN, ExtraState& extra) const;

    // Advances `s` to (t, x) with displacement taken linear in time over the step, and
    // returns the total force. `velocityMmPerS` is used by the parallel damper only.
    // t must not be earlier than s.timeS; a zero-length step changes nothing but the
    // friction/elastic evaluation at x.
    double step(ModelState& s, double tS, double xMm, double velocityMmPerS) const;

    // Low-level step on caller-owned storage (used by the solver library, which keeps
    // fixed-size states and calls it on every FIESUB call). Advances from the previous
    // sample (xPrev) to x over a step of length c->hS with the coefficients of that length
    // (stepCoefficients), or with c null over no time (an instantaneous move). The friction
    // state and `extra` are advanced in place; the branch forces are read from
    // `branchPrevN` and written to `branchNextN` (the same array or two that do not
    // overlap), so that a solver computes a trial state from an accepted one without
    // copying it. Returns the total force; when `dFdx` is not null it receives the tangent
    // dF/dx of this step (elastic tangent + friction tangent + the network's
    // sum c_i (1 - e^{-h/tau_i}) / h), and dF/dv = cv.
    std::size_t branchCount() const { return p_.viscous.branches.size(); }
    bool hasHydro() const { return p_.hydro.kBulgeNPerMm > 0.0; }
    // Branch decays exp(-h/tau_i), branchCount() of them.
    void computeDecays(double hS, double* decays) const;
    HydroStep hydroStep(double hS) const { return hydroStepMatrices(p_.hydro, hS); }
    // The coefficients of a step of length h > 0, the decays written to `decays`
    // (branchCount() of them, caller storage that must outlive the result).
    StepCoefficients stepCoefficients(double hS, double* decays) const;
    double stepInPlace(BergState& friction, const double* branchPrevN, double* branchNextN,
                       ExtraState& extra, double xPrevMm, double xMm, double velocityMmPerS,
                       const StepCoefficients* c, double* dFdx) const;

    // Frequency-domain pieces.
    std::complex<double> rateIndependentStiffnessNPerMm(
        double amplitudeMm) const;                                           // elastic + friction
    std::complex<double> viscousStiffnessNPerMm(double omegaRadPerS) const;  // network + spring-pot
    // Equivalent-linear complex stiffness at (w, x0) (thesis §6.3).
    std::complex<double> equivalentStiffnessNPerMm(double omegaRadPerS, double amplitudeMm) const;

  private:
    ModelParameters p_;
    ElasticCurve elastic_;
};

}  // namespace bushing::core
