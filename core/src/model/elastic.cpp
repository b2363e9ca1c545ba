#include "bushing/core/model/elastic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "quadrature.hpp"

namespace bushing::core {

// The curve's formulas, written once, with internal linkage: the core is compiled
// position-independent, where GCC inlines no function with external linkage (it could be
// interposed), and the solver library's step calls these on every FIESUB call.
namespace {
double pos(double v) {
    return v > 0.0 ? v : 0.0;
}
inline double gOf(const ElasticParameters& p, double u) {
    const double a = pos(u - p.x1Mm), b = pos(u - p.x2Mm);
    return p.kNPerMm * u + std::max(p.c1NPerMm3, 0.0) * a * a * a +
           std::max(p.c2NPerMm3, 0.0) * b * b * b;
}
inline double gTangentOf(const ElasticParameters& p, double u) {
    const double a = pos(u - p.x1Mm), b = pos(u - p.x2Mm);
    return p.kNPerMm + 3.0 * std::max(p.c1NPerMm3, 0.0) * a * a +
           3.0 * std::max(p.c2NPerMm3, 0.0) * b * b;
}
}  // namespace

ElasticCurve::ElasticCurve(const ElasticParameters& p) : p_(p) {
    const double k = p.kNPerMm, kmax = p.kmaxNPerMm;
    const double c1 = std::max(p.c1NPerMm3, 0.0), c2 = std::max(p.c2NPerMm3, 0.0);
    const double x1 = p.x1Mm, x2 = std::max(p.x2Mm, p.x1Mm);
    double u = std::numeric_limits<double>::infinity();
    if (!(kmax > k)) {
        u = 0.0;
    } else if (c1 > 0.0 && k + 3.0 * c1 * (x2 - x1) * (x2 - x1) >= kmax) {
        u = x1 + std::sqrt((kmax - k) / (3.0 * c1));
    } else if (c1 + c2 > 0.0) {
        // 3(c1+c2)u^2 - 6(c1 x1 + c2 x2)u + 3c1 x1^2 + 3c2 x2^2 + K - Kmax = 0, larger root
        const double a = 3.0 * (c1 + c2);
        const double b = -6.0 * (c1 * x1 + c2 * x2);
        const double c = 3.0 * c1 * x1 * x1 + 3.0 * c2 * x2 * x2 + k - kmax;
        const double disc = b * b - 4.0 * a * c;
        u = (-b + std::sqrt(std::max(disc, 0.0))) / (2.0 * a);
        u = std::max(u, x2);
    }
    capStartMm_ = u;
    capForceN_ = std::isfinite(u) ? gOf(p_, u) : 0.0;
}

double ElasticCurve::forceN(double xMm) const {
    const double u = std::abs(xMm);
    const double g = u < capStartMm_ ? gOf(p_, u) : capForceN_ + p_.kmaxNPerMm * (u - capStartMm_);
    return xMm < 0.0 ? -g : g;
}

double ElasticCurve::tangentNPerMm(double xMm) const {
    const double u = std::abs(xMm);
    return u < capStartMm_ ? gTangentOf(p_, u) : p_.kmaxNPerMm;
}

double ElasticCurve::forceN(double xMm, double& tangentNPerMm) const {
    const double u = std::abs(xMm);
    double g;
    if (u < capStartMm_) {
        g = gOf(p_, u);
        tangentNPerMm = gTangentOf(p_, u);
    } else {
        g = capForceN_ + p_.kmaxNPerMm * (u - capStartMm_);
        tangentNPerMm = p_.kmaxNPerMm;
    }
    return xMm < 0.0 ? -g : g;
}

double elasticFirstHarmonicNPerMm(const ElasticCurve& curve, double amplitudeMm) {
    // K1 = (4 / (pi x0)) * int_0^{pi/2} g(x0 sin t) sin t dt, split where x0 sin t
    // crosses a kink (x1, x2, cap start) so each piece is smooth.
    const double x0 = amplitudeMm;
    if (!(x0 > 0.0)) return curve.tangentNPerMm(0.0);
    std::vector<double> cuts{0.0, kPi / 2.0};
    for (double knot : {curve.parameters().x1Mm, curve.parameters().x2Mm, curve.capStartMm()}) {
        if (knot > 0.0 && knot < x0) cuts.push_back(std::asin(knot / x0));
    }
    std::sort(cuts.begin(), cuts.end());
    const auto& gl = detail::gauss24();
    double s = 0.0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        s += gl.integrate([&](double t) { return curve.forceN(x0 * std::sin(t)) * std::sin(t); },
                          cuts[i], cuts[i + 1]);
    }
    return 4.0 * s / (kPi * x0);
}

}  // namespace bushing::core
