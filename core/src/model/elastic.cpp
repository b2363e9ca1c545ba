#include "bushing/core/model/elastic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "quadrature.hpp"

namespace bushing::core {

std::string_view elasticKindName(ElasticKind k) {
    switch (k) {
        case ElasticKind::Polynomial:
            return "polynomial";
        case ElasticKind::PolynomialAsymmetric:
            return "polynomial-asymmetric";
        case ElasticKind::Table:
            return "table";
    }
    return "polynomial";
}

std::optional<ElasticKind> elasticKindFromName(std::string_view s) {
    for (ElasticKind k :
         {ElasticKind::Polynomial, ElasticKind::PolynomialAsymmetric, ElasticKind::Table})
        if (elasticKindName(k) == s) return k;
    return std::nullopt;
}

ElasticSide positiveSide(const ElasticParameters& p) {
    return {p.x1Mm, p.x2Mm, p.c1NPerMm3, p.c2NPerMm3, p.kmaxNPerMm};
}

ElasticSide negativeSide(const ElasticParameters& p) {
    if (p.kind != ElasticKind::PolynomialAsymmetric) return positiveSide(p);
    return {p.x1NegMm, p.x2NegMm, p.c1NegNPerMm3, p.c2NegNPerMm3, p.kmaxNegNPerMm};
}

// The curve's formulas, written once, with internal linkage: the core is compiled
// position-independent, where GCC inlines no function with external linkage (it could be
// interposed), and the solver library's step calls these on every FIESUB call.
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double pos(double v) {
    return v > 0.0 ? v : 0.0;
}
struct SideTerms {
    double k, x1, x2, c1, c2;
};
inline double gOf(const SideTerms& s, double u) {
    const double a = pos(u - s.x1), b = pos(u - s.x2);
    return s.k * u + s.c1 * a * a * a + s.c2 * b * b * b;
}
inline double gTangentOf(const SideTerms& s, double u) {
    const double a = pos(u - s.x1), b = pos(u - s.x2);
    return s.k + 3.0 * s.c1 * a * a + 3.0 * s.c2 * b * b;
}
}  // namespace

ElasticCurve::Side ElasticCurve::makeSide(double k, const ElasticSide& in) {
    Side s{};
    s.x1Mm = in.x1Mm;
    s.x2Mm = std::max(in.x2Mm, in.x1Mm);
    s.c1 = std::max(in.c1NPerMm3, 0.0);
    s.c2 = std::max(in.c2NPerMm3, 0.0);
    s.kmax = in.kmaxNPerMm;
    const double kmax = in.kmaxNPerMm, c1 = s.c1, c2 = s.c2, x1 = s.x1Mm, x2 = s.x2Mm;
    double u = kInf;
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
    s.capStartMm = u;
    s.capForceN = std::isfinite(u) ? gOf({k, s.x1Mm, s.x2Mm, s.c1, s.c2}, u) : 0.0;
    return s;
}

std::vector<double> steffenSlopes(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = x.size();
    std::vector<double> d(n, 0.0);
    if (n < 2) return d;
    auto secant = [&](std::size_t i) { return (y[i + 1] - y[i]) / (x[i + 1] - x[i]); };
    // the ends: the "simplest possibility" of Steffen's §2.2, the secant of the end interval
    // (also GSL's choice)
    d[0] = secant(0);
    d[n - 1] = secant(n - 2);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
        const double sl = secant(i - 1), sr = secant(i);
        const double p = (sl * hr + sr * hl) / (hl + hr);  // the parabola's slope, eq 7
        d[i] = (std::copysign(1.0, sl) + std::copysign(1.0, sr)) *
               std::min({std::abs(sl), std::abs(sr), 0.5 * std::abs(p)});  // eq 11
    }
    return d;
}

ElasticCurve::ElasticCurve(const ElasticParameters& p) : p_(p), k_(p.kNPerMm) {
    if (p.kind == ElasticKind::Table && p.table.size() >= 2) {
        table_ = true;
        const std::size_t n = p.table.size();
        std::vector<double> y(n);
        tx_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            tx_[i] = p.table[i].deflectionMm;
            y[i] = p.table[i].forceN;
        }
        const std::vector<double> d = steffenSlopes(tx_, y);
        ta_ = y;
        tb_ = d;
        tc_.assign(n, 0.0);
        td_.assign(n, 0.0);
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const double h = tx_[i + 1] - tx_[i], s = (y[i + 1] - y[i]) / h;
            tc_[i] = (3.0 * s - 2.0 * d[i] - d[i + 1]) / h;
            td_[i] = (d[i] + d[i + 1] - 2.0 * s) / (h * h);
        }
        // the unscaled table at zero: the point the sides scale about
        double unused = 0.0;
        t0_ = unscaledTableForceN(0.0, unused);
        k_ = d.empty() ? 0.0 : tangentNPerMm(0.0);
        pos_ = neg_ = Side{0.0, 0.0, 0.0, 0.0, 0.0, kInf, 0.0};
        kinks_ = tx_;
        kinks_.push_back(0.0);  // the side scales meet there
    } else {
        pos_ = makeSide(k_, positiveSide(p));
        neg_ = makeSide(k_, negativeSide(p));
        kinks_ = {-neg_.capStartMm, -neg_.x2Mm, -neg_.x1Mm,     0.0,
                  pos_.x1Mm,        pos_.x2Mm,  pos_.capStartMm};
    }
    kinks_.erase(
        std::remove_if(kinks_.begin(), kinks_.end(), [](double v) { return !std::isfinite(v); }),
        kinks_.end());
    std::sort(kinks_.begin(), kinks_.end());
    kinks_.erase(std::unique(kinks_.begin(), kinks_.end()), kinks_.end());
}

double ElasticCurve::unscaledTableForceN(double xMm, double& tangent) const {
    const std::size_t n = tx_.size();
    double t, f;
    if (xMm <= tx_[0]) {
        t = tb_[0];
        f = ta_[0] + t * (xMm - tx_[0]);
    } else if (xMm >= tx_[n - 1]) {
        t = tb_[n - 1];
        f = ta_[n - 1] + t * (xMm - tx_[n - 1]);
    } else {
        const std::size_t i =
            static_cast<std::size_t>(std::upper_bound(tx_.begin(), tx_.end(), xMm) - tx_.begin()) -
            1;
        const double h = xMm - tx_[i];
        f = ta_[i] + h * (tb_[i] + h * (tc_[i] + h * td_[i]));
        t = tb_[i] + h * (2.0 * tc_[i] + 3.0 * h * td_[i]);
    }
    tangent = t;
    return f;
}

double ElasticCurve::tableForceN(double xMm, double& tangent) const {
    double t;
    const double f = unscaledTableForceN(xMm, t);
    const double s = xMm < 0.0 ? p_.scaleNeg : p_.scalePos;
    tangent = s * t;
    return t0_ + s * (f - t0_);
}

double ElasticCurve::forceN(double xMm) const {
    double unused;
    return forceN(xMm, unused);
}

double ElasticCurve::tangentNPerMm(double xMm) const {
    double t;
    forceN(xMm, t);
    return t;
}

double ElasticCurve::forceN(double xMm, double& tangentNPerMm) const {
    if (table_) return tableForceN(xMm, tangentNPerMm);
    const bool negative = xMm < 0.0;
    const Side& s = negative ? neg_ : pos_;
    const double u = std::abs(xMm);
    double g;
    if (u < s.capStartMm) {
        const SideTerms terms{k_, s.x1Mm, s.x2Mm, s.c1, s.c2};
        g = gOf(terms, u);
        tangentNPerMm = gTangentOf(terms, u);
    } else {
        g = s.capForceN + s.kmax * (u - s.capStartMm);
        tangentNPerMm = s.kmax;
    }
    return negative ? -g : g;
}

double elasticFirstHarmonicNPerMm(const ElasticCurve& curve, double amplitudeMm) {
    const double x0 = amplitudeMm;
    if (!(x0 > 0.0)) return curve.tangentNPerMm(0.0);
    const auto& gl = detail::gauss24();
    if (curve.parameters().kind == ElasticKind::Polynomial) {
        // an odd curve: K1 = (4 / (pi x0)) * int_0^{pi/2} g(x0 sin t) sin t dt, split where
        // x0 sin t crosses a kink (x1, x2, cap start) so each piece is smooth
        std::vector<double> cuts{0.0, kPi / 2.0};
        for (double knot : curve.kinksMm())
            if (knot > 0.0 && knot < x0) cuts.push_back(std::asin(knot / x0));
        std::sort(cuts.begin(), cuts.end());
        double s = 0.0;
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
            s +=
                gl.integrate([&](double t) { return curve.forceN(x0 * std::sin(t)) * std::sin(t); },
                             cuts[i], cuts[i + 1]);
        return 4.0 * s / (kPi * x0);
    }
    // any curve: x0 sin t over (pi/2, 3pi/2) retraces (-pi/2, pi/2), so
    // K1 = (2 / (pi x0)) * int_{-pi/2}^{pi/2} F(x0 sin t) sin t dt
    std::vector<double> cuts{-kPi / 2.0, kPi / 2.0};
    for (double knot : curve.kinksMm())
        if (knot > -x0 && knot < x0) cuts.push_back(std::asin(knot / x0));
    std::sort(cuts.begin(), cuts.end());
    double s = 0.0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
        s += gl.integrate([&](double t) { return curve.forceN(x0 * std::sin(t)) * std::sin(t); },
                          cuts[i], cuts[i + 1]);
    return 2.0 * s / (kPi * x0);
}

}  // namespace bushing::core
