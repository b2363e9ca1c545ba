#pragma once
// Non-linear elastic element (thesis §4.1.1, Table 4.1), in three kinds.
//
// polynomial (the thesis's, the default). Documented reading of the thesis's Figure 4.2
// (not in the text):
//   F_e(x) = sgn(x) * g(|x|)
//   g(u)   = K*u + c1*<u - x1>^3 + c2*<u - x2>^3,   <v> = max(v, 0)
// The tangent g'(u) = K + 3*c1*<u-x1>^2 + 3*c2*<u-x2>^2 grows monotonically; from the
// deflection u_cap at which it reaches Kmax the curve continues as a straight line of
// slope Kmax, so value and slope are continuous everywhere.
//
// polynomial-asymmetric: the same g on each side with its own x1, x2, c1, c2 and Kmax (the
// negative side's read on |x|); K is shared, so the curve is C1 at zero:
//   F_e(x) = g_pos(x) for x >= 0,   F_e(x) = -g_neg(-x) for x < 0.
//
// table: deflection-force points (a slow force-deflection test), interpolated by Steffen's
// monotone C1 cubic (M. Steffen, "A simple method for monotonic interpolation in one
// dimension", Astron. Astrophys. 239, 1990): monotone data give a monotone curve without
// overshoot, and value and slope are continuous. Beyond the first and last points the curve
// continues as straight lines with the end slopes. The force at zero deflection need not be
// zero (a preloaded mounting). Each side may be scaled about the zero point:
//   F_e(x) = T(0) + s_pos * (T(x) - T(0)) for x >= 0, with s_neg for x < 0.
// (Steffen's method is written here rather than taken from GSL's gsl_interp_steffen: the
// FIESUB library, its Windows DLL and the FMU binaries link nothing beyond the C++ runtime;
// the tests check this implementation against GSL's.)
#include <optional>
#include <string_view>
#include <vector>

namespace bushing::core {

enum class ElasticKind { Polynomial, PolynomialAsymmetric, Table };
std::string_view elasticKindName(ElasticKind k);  // "polynomial", "polynomial-asymmetric", "table"
std::optional<ElasticKind> elasticKindFromName(std::string_view s);

// One point of a tabulated static curve.
struct ElasticPoint {
    double deflectionMm = 0.0;  // x [mm] (rotational: deg)
    double forceN = 0.0;        // F_e(x) [N] (rotational: N*mm)
    bool operator==(const ElasticPoint&) const = default;
};

struct ElasticParameters {
    double kNPerMm = 600.0;      // K: linear stiffness around zero, > 0
    double x1Mm = 1.0;           // x1: onset of the first cubic hardening term, >= 0
    double x2Mm = 2.5;           // x2: onset of the second cubic term, > x1
    double c1NPerMm3 = 20.0;     // c1: first cubic coefficient, >= 0 [N/mm^3]
    double c2NPerMm3 = 150.0;    // c2: second cubic coefficient, >= 0 [N/mm^3]
    double kmaxNPerMm = 3000.0;  // Kmax: tangent stiffness cap, >= K
    ElasticKind kind = ElasticKind::Polynomial;
    // polynomial-asymmetric: the negative side's inputs (the ones above hold for x >= 0),
    // onsets read on |x|
    double x1NegMm = 1.0;
    double x2NegMm = 2.5;
    double c1NegNPerMm3 = 20.0;
    double c2NegNPerMm3 = 150.0;
    double kmaxNegNPerMm = 3000.0;
    // table: the points, strictly increasing in deflection and force (validity.hpp), and
    // the side scales about the zero point
    std::vector<ElasticPoint> table{};
    double scalePos = 1.0;
    double scaleNeg = 1.0;
};

// The curve's one side of the polynomial kinds, as |x| goes up.
struct ElasticSide {
    double x1Mm, x2Mm, c1NPerMm3, c2NPerMm3, kmaxNPerMm;
};
ElasticSide positiveSide(const ElasticParameters& p);
ElasticSide negativeSide(const ElasticParameters& p);  // = positiveSide for polynomial

// Evaluates the elastic curve; construction precomputes where the Kmax caps start and the
// table's cubic pieces.
class ElasticCurve {
  public:
    explicit ElasticCurve(const ElasticParameters& p);

    double forceN(double xMm) const;         // F_e(x)
    double tangentNPerMm(double xMm) const;  // dF_e/dx
    // F_e(x), and dF_e/dx into `tangentNPerMm`: one call for a solver's step with partials.
    double forceN(double xMm, double& tangentNPerMm) const;
    // |x| from which the tangent equals Kmax on the positive (negative) side; +infinity if the
    // cap is never reached or the curve is a table.
    double capStartMm() const { return pos_.capStartMm; }
    double capStartNegMm() const { return neg_.capStartMm; }
    // Where the curve's second derivative may jump (hardening onsets, cap starts, table
    // points), in increasing order: quadrature splits its integrals there.
    const std::vector<double>& kinksMm() const { return kinks_; }
    const ElasticParameters& parameters() const { return p_; }

  private:
    struct Side {
        double x1Mm, x2Mm, c1, c2, kmax;
        double capStartMm, capForceN;
    };
    static Side makeSide(double k, const ElasticSide& s);
    double unscaledTableForceN(double xMm, double& tangent) const;  // T(x), T'(x)
    double tableForceN(double xMm, double& tangent) const;          // with the side scales

    ElasticParameters p_;
    double k_;
    Side pos_{}, neg_{};
    bool table_ = false;
    // table: knots and per-interval cubic a + b t + c t^2 + d t^3, t = x - x_i
    std::vector<double> tx_, ta_, tb_, tc_, td_;
    double t0_ = 0.0;  // T(0)
    std::vector<double> kinks_;
};

// Steffen's slopes at the points (x strictly increasing, at least 2 points): exposed for the
// tests, which check them against GSL's gsl_interp_steffen.
std::vector<double> steffenSlopes(const std::vector<double>& x, const std::vector<double>& y);

// First-harmonic (in-phase) stiffness of the elastic element for x = x0*sin(wt) [N/mm]:
// K1 = (1/(pi x0)) * int_0^2pi F_e(x0 sin t) sin t dt, the static part of a loop's |K*|.
// The element is memoryless, so its first harmonic is real; a force offset (a table's F(0))
// does not enter. Computed by Gauss-Legendre quadrature split at the curve's kinks
// (accurate to ~1e-12 relative).
double elasticFirstHarmonicNPerMm(const ElasticCurve& curve, double amplitudeMm);

}  // namespace bushing::core
