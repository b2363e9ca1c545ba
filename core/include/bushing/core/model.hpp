#pragma once
// The rubber bushing model of one direction (thesis Figure 4.1): elastic, friction and
// viscous elements in parallel, plus an optional fractional spring-pot.
//   F(t) = F_elastic(x) + F_friction(x, history) + F_viscous(history) [+ b*D^alpha x]
#include <complex>
#include <vector>

#include "bushing/core/berg_friction.hpp"
#include "bushing/core/elastic.hpp"
#include "bushing/core/hydro.hpp"
#include "bushing/core/spring_pot.hpp"
#include "bushing/core/viscous.hpp"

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

// Excitation frequency from two successive states of a sinusoid x = A sin(w t + p):
// x^2 + (v/w)^2 = A^2 at both, so w^2 = (v2^2 - v1^2) / (x1^2 - x2^2). Returns the previous
// estimate when that is numerically unsound (x1^2 ~ x2^2, around turning points and sign
// changes of symmetric pairs) or outside [wMin, wMax].
double estimateFrequencyRadPerS(double x1, double v1, double x2, double v2, double previous,
                                double wMin, double wMax);
// The Maxwell branch (k, c) whose complex stiffness at w equals the law's.
MaxwellBranch maxwellMatchingLaw(const FractionalLaw& law, double omegaRadPerS);

// Time-domain state of the rate-dependent and history-dependent elements.
struct ModelState {
    BergState friction;
    std::vector<double> branchForceN;  // one per Maxwell branch
    // extra[0], extra[1]: fluid column y [mm], y' [mm/s] (hydro); extra[2]: frequency
    // estimate [rad/s], extra[3]: velocity at the previous sample, extra[4]: the variable
    // branch's force [N] (variable-frequency model)
    double extra[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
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

    // Relaxed, virgin state at time t0 and displacement 0.
    ModelState initialState(double t0S = 0.0) const;

    // Advances `s` to (t, x) with displacement taken linear in time over the step, and
    // returns the total force. `velocityMmPerS` is used by the parallel damper only.
    // t must not be earlier than s.timeS; a zero-length step changes nothing but the
    // friction/elastic evaluation at x.
    double step(ModelState& s, double tS, double xMm, double velocityMmPerS) const;

    // Low-level step on caller-owned storage (used by the solver library, which keeps
    // fixed-size states). `decays[i]` = exp(-h/tau_i) from computeDecays(h). Advances the
    // friction state and the branch forces from the previous sample (xPrev) to x over a
    // step of length h (h = 0: an instantaneous move). Returns the total force; when
    // `dFdx` is not null it receives the tangent dF/dx of this step (elastic tangent +
    // friction tangent + sum c_i (1 - e^{-h/tau_i}) / h), and dF/dv = cv.
    std::size_t branchCount() const { return p_.viscous.branches.size(); }
    bool hasHydro() const { return p_.hydro.kBulgeNPerMm > 0.0; }
    // Step coefficients for a step length h: branch decays (branchCount() of them) and the
    // fluid column's exact update matrices.
    void computeDecays(double hS, double* decays) const;
    HydroStep hydroStep(double hS) const { return hydroStepMatrices(p_.hydro, hS); }
    double stepInPlace(BergState& friction, double* branchForceN, double* extraState, double hS,
                       double xPrevMm, double xMm, double velocityMmPerS, const double* decays,
                       const HydroStep* hydro, double* dFdx) const;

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
