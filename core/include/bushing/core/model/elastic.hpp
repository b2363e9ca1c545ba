#pragma once
// Non-linear elastic element (thesis §4.1.1, Table 4.1).
//
// Documented reading of the thesis's Figure 4.2 (not in the text):
//   F_e(x) = sgn(x) * g(|x|)
//   g(u)   = K*u + c1*<u - x1>^3 + c2*<u - x2>^3,   <v> = max(v, 0)
// The tangent g'(u) = K + 3*c1*<u-x1>^2 + 3*c2*<u-x2>^2 grows monotonically; from the
// deflection u_cap at which it reaches Kmax the curve continues as a straight line of
// slope Kmax, so value and slope are continuous everywhere.

namespace bushing::core {

struct ElasticParameters {
    double kNPerMm = 600.0;      // K: linear stiffness around zero, > 0
    double x1Mm = 1.0;           // x1: onset of the first cubic hardening term, >= 0
    double x2Mm = 2.5;           // x2: onset of the second cubic term, > x1
    double c1NPerMm3 = 20.0;     // c1: first cubic coefficient, >= 0 [N/mm^3]
    double c2NPerMm3 = 150.0;    // c2: second cubic coefficient, >= 0 [N/mm^3]
    double kmaxNPerMm = 3000.0;  // Kmax: tangent stiffness cap, >= K
};

// Evaluates the elastic curve; construction precomputes where the Kmax cap starts.
class ElasticCurve {
  public:
    explicit ElasticCurve(const ElasticParameters& p);

    double forceN(double xMm) const;         // F_e(x)
    double tangentNPerMm(double xMm) const;  // dF_e/dx
    // F_e(x), and dF_e/dx into `tangentNPerMm`: one call for a solver's step with partials.
    double forceN(double xMm, double& tangentNPerMm) const;
    // |x| from which the tangent equals Kmax; +infinity if the cap is never reached.
    double capStartMm() const { return capStartMm_; }
    const ElasticParameters& parameters() const { return p_; }

  private:
    ElasticParameters p_;
    double capStartMm_;
    double capForceN_;
};

// First-harmonic (in-phase) stiffness of the elastic element for x = x0*sin(wt) [N/mm].
// The element is memoryless and odd, so its first harmonic is real. Computed by
// Gauss-Legendre quadrature split at the curve's kinks (accurate to ~1e-12 relative).
double elasticFirstHarmonicNPerMm(const ElasticCurve& curve, double amplitudeMm);

}  // namespace bushing::core
