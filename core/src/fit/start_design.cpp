#include "bushing/core/fit/start_design.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/model/berg_friction.hpp"
#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/support/units.hpp"
#include "line_search.hpp"
#include "support/issue_text.hpp"
#include "support/text.hpp"

namespace bushing::core {

namespace {

using detail::num;

// A loop test below this frequency counts as quasi-static (the reference for the elastic
// curve and friction).
constexpr double kQuasiStaticMaxHz = 1.0;
// Sine tests above this frequency, and table rows, inform the dynamic calibration points.
constexpr double kDynamicMinHz = 2.0;
// Bins over the reference loop's displacement range in which both branches are sampled.
constexpr int kBins = 24;
// Kmax: this factor above the steepest tangent reached within the measured range.
constexpr double kKmaxMargin = 1.25;
// The elastic curve is freed when its hardening carries more than this share of the force
// at the largest measured displacement (the test goes beyond the linear part).
constexpr double kHardeningShare = 0.01;
// The cap a second-stage hardening starts from, in units of the elastic K.
constexpr double kOptionalKmax = 4.0;
// Onsets of a hardening the data do not inform, in units of the largest test amplitude.
constexpr double kUninformedOnset1 = 1.5, kUninformedOnset2 = 3.0;
// A loop faster than the reference is read for hardening when it reaches this factor farther.
constexpr double kFartherReach = 1.2;
// Default bounds: stiffnesses from a tenth to ten times the reference loop's secant,
// lengths from 1 % to 3 times its amplitude, cubic coefficients from 1e-4 to 100 times
// secant / amplitude^2; each widened to hold a third to three times the start value.
constexpr double kStiffnessSpan = 10.0;
constexpr double kLengthLow = 0.01, kLengthHigh = 3.0;
constexpr double kCubicLow = 1e-4, kCubicHigh = 100.0;
constexpr double kStartSpan = 3.0;
// A table's side scales are fitted within this factor of 1.
constexpr double kTableScaleSpan = 2.0;

// The quasi-static reference: of the loop tests at the lowest frequencies (within a factor
// kSameRateSpan of the lowest), the largest-amplitude one. Its viscous forces are the
// smallest of the data's, so its centre line is the elastic curve's best view.
constexpr double kSameRateSpan = 3.0;
const MeasuredLoop* referenceLoop(const std::vector<MeasuredData>& data, std::string& why) {
    double lowest = HUGE_VAL;
    for (const MeasuredData& d : data)
        for (const MeasuredLoop& l : d.loops) lowest = std::min(lowest, l.frequencyHz);
    const MeasuredLoop* best = nullptr;
    for (const MeasuredData& d : data)
        for (const MeasuredLoop& l : d.loops)
            if (l.frequencyHz <= kSameRateSpan * lowest &&
                (!best || l.amplitudeMm > best->amplitudeMm))
                best = &l;
    const bool qs = best && best->frequencyHz < kQuasiStaticMaxHz;
    why = qs ? "the largest-amplitude loop test at the lowest frequencies"
             : "the lowest-frequency loop test (no test below " + num(kQuasiStaticMaxHz) +
                   " Hz: its viscous forces are read as friction and elastic)";
    return best;
}

// The largest-amplitude loop test of all (it may be faster than the reference): where the
// data reach farthest into the elastic curve's hardening.
const MeasuredLoop* largestLoop(const std::vector<MeasuredData>& data) {
    const MeasuredLoop* best = nullptr;
    for (const MeasuredData& d : data)
        for (const MeasuredLoop& l : d.loops)
            if (!best || l.amplitudeMm > best->amplitudeMm) best = &l;
    return best;
}

// The reference loop's branches at bin centres: centre line (mean of loading and unloading)
// and half-width (half their difference). Each branch at a bin centre is the local linear
// regression of its samples within one bin width, so noise averages out.
struct Branches {
    std::vector<double> xMm, centreN, halfN;
    double loopCentreMm = 0.0, amplitudeMm = 0.0;
};

// A loop's steady samples split into its loading (x rising) and unloading branches, by the
// direction of motion of the reconstructed (noise-free) excitation.
struct BranchSamples {
    std::vector<double> ux, uf, dx, df;
    double lo = 0.0, hi = 0.0;  // the excitation's extremes
};
BranchSamples splitBranches(const MeasuredLoop& l) {
    BranchSamples b;
    const auto& px = l.periodDisplacementMm;
    const std::size_t np = px.size() - 1;
    const auto [pmn, pmx] = std::minmax_element(px.begin(), px.end());
    b.lo = *pmn;
    b.hi = *pmx;
    const double period = 1.0 / l.frequencyHz;
    for (std::size_t k = l.steadyBegin; k <= l.steadyEnd && k < l.timeS.size(); ++k) {
        double ph = std::fmod(l.timeS[k] - l.steadyBeginS, period) / period;
        if (ph < 0.0) ph += 1.0;
        const std::size_t i =
            std::min(static_cast<std::size_t>(ph * static_cast<double>(np)), np - 1);
        const double slope = px[(i + 1) % np] - px[i == 0 ? np - 1 : i - 1];
        (slope >= 0.0 ? b.ux : b.dx).push_back(l.displacementMm[k]);
        (slope >= 0.0 ? b.uf : b.df).push_back(l.forceN[k]);
    }
    return b;
}

Branches loopBranches(const MeasuredLoop& l) {
    Branches b;
    const BranchSamples bs = splitBranches(l);
    const std::vector<double>&ux = bs.ux, &uf = bs.uf, &dx = bs.dx, &df = bs.df;
    const double lo = bs.lo, hi = bs.hi, w = (hi - lo) / kBins;
    b.loopCentreMm = 0.5 * (lo + hi);
    b.amplitudeMm = 0.5 * (hi - lo);
    auto at = [&](const std::vector<double>& xs, const std::vector<double>& fs, double xc,
                  double& out) {
        double s0 = 0, s1 = 0, s2 = 0, t0 = 0, t1 = 0;
        for (std::size_t k = 0; k < xs.size(); ++k) {
            const double u = xs[k] - xc;
            if (std::abs(u) > w) continue;
            s0 += 1;
            s1 += u;
            s2 += u * u;
            t0 += fs[k];
            t1 += u * fs[k];
        }
        if (s0 < 2) return false;
        const double det = s0 * s2 - s1 * s1;
        out = det > 1e-12 * s0 * s2 ? (s2 * t0 - s1 * t1) / det : t0 / s0;
        return true;
    };
    for (int j = 0; j < kBins; ++j) {
        const double xc = lo + (j + 0.5) * w;
        double fu = 0, fd = 0;
        if (!at(ux, uf, xc, fu) || !at(dx, df, xc, fd)) continue;
        b.xMm.push_back(xc);
        b.centreN.push_back(0.5 * (fu + fd));
        b.halfN.push_back(0.5 * (fu - fd));
    }
    return b;
}

// Berg's steady loop at amplitude a for Ffmax = 1: half-width and odd part (its share of the
// centre line) at u (from the loop centre).
struct BergShares {
    double half = 0.0, odd = 0.0;
};
BergShares bergShares(double x2Mm, double a, double u) {
    const FrictionParameters p{1.0, x2Mm};
    const BergState s = bergSteadyStateAscending(p, a);
    const double up = bergForceN(p, s.xsMm, s.ffsN, u);
    const double upMirror = bergForceN(p, s.xsMm, s.ffsN, -u);
    return {0.5 * (up + upMirror), 0.5 * (up - upMirror)};
}

FrictionParameters fitFriction(const Branches& b) {
    const double a = b.amplitudeMm;
    auto solve = [&](double x2, double& ffmax) {
        double shh = 0, sh = 0;
        for (std::size_t i = 0; i < b.xMm.size(); ++i) {
            const double u = b.xMm[i] - b.loopCentreMm;
            if (std::abs(u) > 0.95 * a) continue;
            const double h = bergShares(x2, a, u).half;
            shh += h * h;
            sh += h * b.halfN[i];
        }
        ffmax = shh > 0.0 ? std::max(sh / shh, 0.0) : 0.0;
        double e = 0.0;
        for (std::size_t i = 0; i < b.xMm.size(); ++i) {
            const double u = b.xMm[i] - b.loopCentreMm;
            if (std::abs(u) > 0.95 * a) continue;
            const double r = ffmax * bergShares(x2, a, u).half - b.halfN[i];
            e += r * r;
        }
        return e;
    };
    double ff = 0.0;
    const double lo = std::log(0.002 * a), hi = std::log(10.0 * a);
    const double bestLog = detail::minimiseOnGrid(
        [&](double lx) { return solve(std::exp(lx), ff); }, lo, hi, 80, 0, lo, 40);
    FrictionParameters p{0.0, std::exp(bestLog)};
    solve(p.x2Mm, p.ffmaxN);
    return p;
}

// One side of the polynomial, g(u) = K u + c1 <u - x1>^3 + c2 <u - x2>^3 for u = |x| >= 0,
// fitted to (u, g) by non-negative least squares in (K, c1, c2) for each (x1, x2) on a grid
// (K > 0 always in the set); with kFixed > 0, K is held there and only (c1, c2) are fitted.
// Kmax 25 % above the steepest tangent reached within u <= umax.
struct SideFit {
    double k = 0.0;
    ElasticSide side{};
};
SideFit fitSide(const std::vector<double>& u, const std::vector<double>& g, double umax,
                double kFixed = 0.0) {
    const std::size_t n = u.size();
    auto cube = [](double v) { return v > 0.0 ? v * v * v : 0.0; };
    SideFit best;
    best.k = kFixed;
    best.side = {umax * 1.5, umax * 3.0, 0.0, 0.0, 0.0};
    double bestE = HUGE_VAL;
    const bool fixedK = kFixed > 0.0;
    for (int i1 = 1; i1 <= 19; ++i1) {
        const double x1 = umax * 0.05 * i1;
        for (int i2 = 1; i2 <= 20; ++i2) {
            const double x2 = x1 + (1.3 * umax - x1) * 0.05 * i2;
            Eigen::MatrixXd a(static_cast<Eigen::Index>(n), 3);
            Eigen::VectorXd y(static_cast<Eigen::Index>(n));
            for (std::size_t k = 0; k < n; ++k) {
                const auto r = static_cast<Eigen::Index>(k);
                a(r, 0) = u[k];
                a(r, 1) = cube(u[k] - x1);
                a(r, 2) = cube(u[k] - x2);
                y(r) = g[k] - (fixedK ? kFixed * u[k] : 0.0);
            }
            for (int mask = fixedK ? 0 : 1; mask < 8; mask += 2) {  // K in unless held
                std::vector<Eigen::Index> cols;
                for (int c = 0; c < 3; ++c)
                    if (mask & (1 << c)) cols.push_back(c);
                double coef[3] = {kFixed, 0.0, 0.0};
                double err = y.squaredNorm();
                if (!cols.empty()) {
                    Eigen::MatrixXd as(a.rows(), static_cast<Eigen::Index>(cols.size()));
                    for (std::size_t c = 0; c < cols.size(); ++c)
                        as.col(static_cast<Eigen::Index>(c)) = a.col(cols[c]);
                    const Eigen::VectorXd sol = as.colPivHouseholderQr().solve(y);
                    if ((sol.array() < 0.0).any()) continue;
                    if (!fixedK && !(sol(0) > 0.0)) continue;
                    err = (as * sol - y).squaredNorm();
                    for (std::size_t c = 0; c < cols.size(); ++c)
                        coef[cols[c]] = sol(static_cast<Eigen::Index>(c));
                }
                if (err < bestE) {
                    bestE = err;
                    best.k = fixedK ? kFixed : coef[0];
                    best.side = {x1, x2, coef[1], coef[2], 0.0};
                }
            }
        }
    }
    const ElasticSide& b = best.side;
    const double tangent = best.k + 3.0 * b.c1NPerMm3 * std::pow(std::max(umax - b.x1Mm, 0.0), 2) +
                           3.0 * b.c2NPerMm3 * std::pow(std::max(umax - b.x2Mm, 0.0), 2);
    best.side.kmaxNPerMm = kKmaxMargin * std::max(tangent, best.k);
    return best;
}

void setPositive(ElasticParameters& p, const ElasticSide& s) {
    p.x1Mm = s.x1Mm;
    p.x2Mm = s.x2Mm;
    p.c1NPerMm3 = s.c1NPerMm3;
    p.c2NPerMm3 = s.c2NPerMm3;
    p.kmaxNPerMm = s.kmaxNPerMm;
}
void setNegative(ElasticParameters& p, const ElasticSide& s) {
    p.x1NegMm = s.x1Mm;
    p.x2NegMm = s.x2Mm;
    p.c1NegNPerMm3 = s.c1NPerMm3;
    p.c2NegNPerMm3 = s.c2NPerMm3;
    p.kmaxNegNPerMm = s.kmaxNPerMm;
}

// F(x) = sgn(x) (K|x| + c1 <|x| - x1>^3 + c2 <|x| - x2>^3) fitted to (x, e), symmetrised
// (both sides' points on |x|); asymmetric: K from that fit, then each side's hardening
// fitted to its own points with K held (a side with fewer than 3 points keeps the
// symmetric fit's).
ElasticParameters fitElastic(const std::vector<double>& x, const std::vector<double>& e,
                             double umax, bool asymmetric) {
    std::vector<double> u, g;
    for (std::size_t k = 0; k < x.size(); ++k) {
        u.push_back(std::abs(x[k]));
        g.push_back(x[k] < 0.0 ? -e[k] : e[k]);
    }
    const SideFit sym = fitSide(u, g, umax);
    ElasticParameters best;
    best.kNPerMm = sym.k;
    setPositive(best, sym.side);
    setNegative(best, sym.side);
    if (!asymmetric) return best;
    best.kind = ElasticKind::PolynomialAsymmetric;
    for (const int sign : {1, -1}) {
        std::vector<double> us, gs;
        double reach = 0.0;
        for (std::size_t k = 0; k < x.size(); ++k)
            if ((sign > 0) == (x[k] >= 0.0)) {
                us.push_back(u[k]);
                gs.push_back(g[k]);
                reach = std::max(reach, u[k]);
            }
        if (us.size() < 3 || !(reach > 0.0)) continue;
        const SideFit side = fitSide(us, gs, reach, sym.k);
        (sign > 0 ? setPositive : setNegative)(best, side.side);
    }
    return best;
}

// A spring-pot b (i w)^alpha fitted to the viscous shares dK (weights 1/|K_meas|^2); b >= 0.
struct SpringPotFit {
    double b = 0.0, alpha = 0.0;
    int points = 0;
};
SpringPotFit fitSpringPot(const std::vector<double>& omega,
                          const std::vector<std::complex<double>>& dk,
                          const std::vector<double>& weight) {
    SpringPotFit out;
    out.points = static_cast<int>(omega.size());
    if (omega.empty()) return out;
    auto solve = [&](double alpha, double& b) {
        double num = 0, den = 0;
        for (std::size_t i = 0; i < omega.size(); ++i) {
            const std::complex<double> g =
                std::pow(omega[i], alpha) * std::polar(1.0, alpha * kPi / 2.0);
            num += weight[i] * std::real(std::conj(g) * dk[i]);
            den += weight[i] * std::norm(g);
        }
        b = std::max(num / den, 0.0);
        double e = 0.0;
        for (std::size_t i = 0; i < omega.size(); ++i)
            e += weight[i] *
                 std::norm(b * std::pow(omega[i], alpha) * std::polar(1.0, alpha * kPi / 2.0) -
                           dk[i]);
        return e;
    };
    double b = 0.0;
    out.alpha =
        detail::minimiseOnGrid([&](double a) { return solve(a, b); }, 0.0, 1.0, 100, 1, 1e-3, 40);
    solve(out.alpha, out.b);
    return out;
}

// The elastic curve and friction read off one loop's branches, and the share of the
// curve's force at its reach (the largest displacement on each side) that is hardening.
struct ElasticReading {
    ElasticParameters elastic;
    FrictionParameters friction;
    double reachMm = 0.0, hardening = 0.0;
    double hardeningPos = 0.0, hardeningNeg = 0.0;  // per side (polynomial-asymmetric)
};
ElasticReading readElastic(const Branches& br, bool asymmetric) {
    ElasticReading out;
    out.friction = fitFriction(br);
    std::vector<double> ex, ef;
    double reachPos = 0.0, reachNeg = 0.0;
    for (std::size_t i = 0; i < br.xMm.size(); ++i) {
        ex.push_back(br.xMm[i]);
        ef.push_back(
            br.centreN[i] -
            out.friction.ffmaxN *
                bergShares(out.friction.x2Mm, br.amplitudeMm, br.xMm[i] - br.loopCentreMm).odd);
        (br.xMm[i] >= 0.0 ? reachPos : reachNeg) =
            std::max(br.xMm[i] >= 0.0 ? reachPos : reachNeg, std::abs(br.xMm[i]));
    }
    out.reachMm = std::max(reachPos, reachNeg);
    out.elastic = fitElastic(ex, ef, out.reachMm, asymmetric);
    const ElasticCurve curve(out.elastic);
    const auto share = [&](double reach, double sign) {
        return reach > 0.0 ? 1.0 - out.elastic.kNPerMm * reach /
                                       std::max(sign * curve.forceN(sign * reach), 1e-300)
                           : 0.0;
    };
    out.hardening = share(out.reachMm, 1.0);
    out.hardeningPos = asymmetric ? share(reachPos, 1.0) : out.hardening;
    out.hardeningNeg = asymmetric ? share(reachNeg, -1.0) : out.hardening;
    if (asymmetric) out.hardening = std::max(out.hardeningPos, out.hardeningNeg);
    return out;
}

// The weighted (tricube) local quadratic regression of the samples (xs, fs) within h of xc,
// at xc; linear with fewer than 5 samples there, false with fewer than 2.
bool localQuadratic(const std::vector<double>& xs, const std::vector<double>& fs, double xc,
                    double h, double& out) {
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        const double t = (xs[k] - xc) / h;
        if (std::abs(t) >= 1.0) continue;
        const double w = std::pow(1.0 - std::pow(std::abs(t), 3.0), 3.0);
        const Eigen::Vector3d b(1.0, t, t * t);
        a += w * b * b.transpose();
        y += w * fs[k] * b;
        ++n;
    }
    if (n < 2) return false;
    if (n >= 5) {
        const Eigen::Vector3d c = a.ldlt().solve(y);
        if (c.allFinite()) {
            out = c(0);
            return true;
        }
    }
    const Eigen::Vector2d c = a.topLeftCorner<2, 2>().ldlt().solve(y.head<2>());
    if (!c.allFinite()) return false;
    out = c(0);
    return true;
}

// Pool-adjacent-violators: the non-decreasing sequence nearest to f in least squares.
std::vector<double> isotonic(const std::vector<double>& f) {
    std::vector<double> level, weight;
    std::vector<std::size_t> count;
    for (double v : f) {
        level.push_back(v);
        weight.push_back(1.0);
        count.push_back(1);
        while (level.size() > 1 && level[level.size() - 2] >= level.back()) {
            const std::size_t j = level.size() - 2;
            level[j] =
                (level[j] * weight[j] + level.back() * weight.back()) / (weight[j] + weight.back());
            weight[j] += weight.back();
            count[j] += count.back();
            level.pop_back();
            weight.pop_back();
            count.pop_back();
        }
    }
    std::vector<double> out;
    for (std::size_t j = 0; j < level.size(); ++j) out.insert(out.end(), count[j], level[j]);
    return out;
}

// A loop's centre line (the mean of its branches) at deflection x: the local quadratic
// regression of each branch's samples within h (at least ~7 samples a branch, so noise
// averages out, and a quadratic does not flatten the steep ends as a local line would); at a
// turning point (`tip`), where the branches meet, the mean of its own samples (those within
// a quarter sample spacing, else the nearest), whose mean deflection goes to xOut.
struct CentreLine {
    const BranchSamples& bs;
    double ds = 0.0;  // sample spacing on a branch
    explicit CentreLine(const BranchSamples& b) : bs(b) {
        const std::size_t perBranch =
            std::max<std::size_t>(std::min(bs.ux.size(), bs.dx.size()), 1);
        ds = (bs.hi - bs.lo) / static_cast<double>(perBranch);
    }
    bool at(double x, double spacing, double& out) const {
        const double h = std::max(0.6 * spacing, 3.5 * ds);
        double fu = 0.0, fd = 0.0;
        if (!localQuadratic(bs.ux, bs.uf, x, h, fu) || !localQuadratic(bs.dx, bs.df, x, h, fd))
            return false;
        out = 0.5 * (fu + fd);
        return true;
    }
    double tip(double xt, double& xOut) const {
        double sx = 0.0, sf = 0.0, nearest = HUGE_VAL, nx = xt, nf = 0.0;
        int count = 0;
        for (int branch = 0; branch < 2; ++branch) {
            const std::vector<double>& xs = branch ? bs.dx : bs.ux;
            const std::vector<double>& fs = branch ? bs.df : bs.uf;
            for (std::size_t k = 0; k < xs.size(); ++k) {
                const double d = std::abs(xs[k] - xt);
                if (d <= 0.25 * ds) {
                    sx += xs[k];
                    sf += fs[k];
                    ++count;
                }
                if (d < nearest) nearest = d, nx = xs[k], nf = fs[k];
            }
        }
        xOut = count ? sx / count : nx;
        return count ? sf / count : nf;
    }
};

// Points made a table: deflections strictly increasing (a turning point's mean deflection
// may lie inside its neighbour), then the forces made strictly increasing by isotonic
// regression, points it pools merged into one at their mean deflection.
std::vector<ElasticPoint> monotoneTable(const std::vector<double>& px,
                                        const std::vector<double>& pf) {
    std::vector<double> qx, qf;
    const double span = px.empty() ? 0.0 : std::abs(px.back() - px.front());
    for (std::size_t k = 0; k < px.size(); ++k)
        if (qx.empty() || px[k] > qx.back() + 1e-9 * span) {
            qx.push_back(px[k]);
            qf.push_back(pf[k]);
        }
    const std::vector<double> mono = isotonic(qf);
    std::vector<ElasticPoint> out;
    for (std::size_t k = 0; k < qx.size();) {
        std::size_t e = k;
        double sx = 0.0;
        while (e < qx.size() && mono[e] == mono[k]) sx += qx[e++];
        out.push_back({sx / static_cast<double>(e - k), mono[k]});
        k = e;
    }
    return out;
}

// The reference loop's centre line less the friction element's share of it, as a table:
// kStartTablePoints deflections over the loop's range, half uniform and half Chebyshev
// spacing (denser towards the turning points, where a bump stop bends the curve most), the
// turning points' own samples at the ends (CentreLine), made strictly increasing
// (monotoneTable).
std::vector<ElasticPoint> centreLineTable(const MeasuredLoop& l, const FrictionParameters& fr) {
    const BranchSamples bs = splitBranches(l);
    const CentreLine centre(bs);
    const double lo = bs.lo, hi = bs.hi, c = 0.5 * (lo + hi), a = 0.5 * (hi - lo);
    constexpr int n = kStartTablePoints;
    std::vector<double> xs(n);
    for (int j = 0; j < n; ++j) {
        const double t = static_cast<double>(j) / (n - 1);
        xs[static_cast<std::size_t>(j)] = c + a * 0.5 * ((2.0 * t - 1.0) - std::cos(kPi * t));
    }
    const auto friction = [&](double x) {
        const double u = std::clamp(x - c, -a, a);
        return fr.ffmaxN > 0.0 ? fr.ffmaxN * bergShares(fr.x2Mm, a, u).odd : 0.0;
    };
    std::vector<double> px, pf;
    for (int j = 0; j < n; ++j) {
        const auto J = static_cast<std::size_t>(j);
        double x = xs[J], f = 0.0;
        if (j == 0 || j == n - 1) {
            f = centre.tip(xs[J], x);
        } else if (!centre.at(x, xs[J + 1] - xs[J - 1], f)) {
            continue;
        }
        px.push_back(x);
        pf.push_back(f - friction(x));
    }
    return monotoneTable(px, pf);
}

FreeInput spanning(const std::string& key, double lo, double hi, double start) {
    if (start > 0.0) {
        lo = std::min(lo, start / kStartSpan);
        hi = std::max(hi, start * kStartSpan);
    }
    return {key, lo, hi};
}

}  // namespace

std::string_view startElasticName(StartElastic e) {
    switch (e) {
        case StartElastic::Auto:
            return "auto";
        case StartElastic::Table:
            return "table";
        case StartElastic::Polynomial:
            return "polynomial";
        case StartElastic::PolynomialAsymmetric:
            return "polynomial-asymmetric";
    }
    return "auto";
}

std::optional<StartElastic> startElasticFromName(std::string_view s) {
    for (StartElastic e : {StartElastic::Auto, StartElastic::Table, StartElastic::Polynomial,
                           StartElastic::PolynomialAsymmetric})
        if (s == startElasticName(e)) return e;
    return std::nullopt;
}

FitProblem StartDesign::problem() const {
    FitProblem p;
    p.start = design;
    p.free = free;
    p.objective = FitObjective::Combined;
    // A hardening the loops did not show (their centre lines bend by less than 1 %) may
    // still be in the amplitude dependence of the whole matrix: the fit tries the hardening
    // (x1, c1, x2, c2 and the cap Kmax) in a second stage, from onsets at 0.6 and 0.9 of the
    // largest amplitude with 2 % of the force there and the cap at kOptionalKmax K, and keeps
    // it only when it pays (kOptionalGain).
    const auto notFreed = [&](const std::string& key) {
        return std::find(notInformed.begin(), notInformed.end(), key) != notInformed.end();
    };
    p.label = std::string(elasticKindName(design.elastic.kind)) + " curve";
    p.otherStarts = otherStarts;
    p.symmetricFirst = design.elastic.kind == ElasticKind::PolynomialAsymmetric;
    if (design.elastic.kind == ElasticKind::Table) {
        p.tableLoop = referenceTest;
        // the table's shape is the reference loop's alone and the fit can only scale it; the
        // polynomial read off the same loop is fitted too, whole, and the lower objective
        // kept: where the other tests (other amplitudes, rates) ask for a curve the table
        // cannot take, the polynomial can follow them (see alternativeStart)
        if (alternative) {
            StartDesign poly = *alternative;
            poly.alternative.reset();
            p.alternatives.push_back(poly.problem());
        }
    }
    const double a = largestAmplitudeMm, k = design.elastic.kNPerMm;
    if (!(a > 0.0 && k > 0.0) || design.elastic.kind == ElasticKind::Table) return p;
    const double q = k / (a * a), c1 = 0.02 * k * a / std::pow(0.4 * a, 3.0);
    // polynomial-asymmetric: each side whose hardening the loops did not show, the negative
    // side's keys after the positive side's
    for (const std::string& suffix : {std::string(), std::string("_neg")}) {
        if (!suffix.empty() && design.elastic.kind != ElasticKind::PolynomialAsymmetric) break;
        const std::string x1 = "elastic.x1" + suffix, c1k = "elastic.c1" + suffix,
                          x2 = "elastic.x2" + suffix, c2k = "elastic.c2" + suffix,
                          kmax = "elastic.kmax" + suffix;
        if (!(notFreed(x1) && notFreed(c1k) && notFreed(x2) && notFreed(c2k))) continue;
        const std::vector<FreeInput> side = {{x1, kLengthLow * a, kLengthHigh * a},
                                             {c1k, kCubicLow * q, kCubicHigh * q},
                                             {x2, kLengthLow * a, 2.0 * kLengthHigh * a},
                                             {c2k, kCubicLow * q, kCubicHigh * q},
                                             {kmax, k, kStiffnessSpan * kOptionalKmax * k}};
        p.optionalFree.insert(p.optionalFree.end(), side.begin(), side.end());
        for (double v : {0.6 * a, c1, 0.9 * a, c1, kOptionalKmax * k}) p.optionalStart.push_back(v);
    }
    return p;
}

DirectionDesign tableCorrectedToLoop(const DirectionDesign& d, const MeasuredLoop& loop) {
    if (d.elastic.kind != ElasticKind::Table || d.elastic.table.size() < 3) return d;
    const CalibrationResult cal = calibrate(d);
    if (!cal.ok()) return d;
    std::vector<double> err;
    modelResponse(Model(cal.parameters), loop, &err);
    MeasuredLoop e = loop;  // the loop with its steady samples' force error for force
    for (std::size_t k = e.steadyBegin, i = 0; k <= e.steadyEnd && k < e.timeS.size(); ++k, ++i)
        e.forceN[k] = i < err.size() ? err[i] : 0.0;
    const BranchSamples bs = splitBranches(e);
    const CentreLine centre(bs);
    const ElasticCurve curve(d.elastic);
    const std::vector<ElasticPoint>& t = d.elastic.table;
    std::vector<double> px, pf;
    for (std::size_t j = 0; j < t.size(); ++j) {
        const double x = t[j].deflectionMm;
        double corr = 0.0, xt = x;
        if (std::abs(x - bs.lo) <= centre.ds || std::abs(x - bs.hi) <= centre.ds) {
            corr = centre.tip(std::abs(x - bs.lo) < std::abs(x - bs.hi) ? bs.lo : bs.hi, xt);
        } else if (x > bs.lo && x < bs.hi) {
            const double spacing =
                t[std::min(j + 1, t.size() - 1)].deflectionMm - t[j == 0 ? 0 : j - 1].deflectionMm;
            if (!centre.at(x, spacing, corr)) corr = 0.0;
        }
        px.push_back(x);
        pf.push_back(curve.forceN(x) - corr);
    }
    DirectionDesign out = d;
    out.elastic.table = monotoneTable(px, pf);
    out.elastic.scalePos = out.elastic.scaleNeg = 1.0;
    if (out.elastic.table.size() < 3) return d;
    return out;
}

bool dataInformDynamics(const std::vector<MeasuredData>& data) {
    for (const MeasuredData& d : data) {
        if (!d.table.empty()) return true;
        for (const MeasuredLoop& l : d.loops)
            if (l.shape == LoopShape::Sine && l.frequencyHz > kDynamicMinHz) return true;
    }
    return false;
}

StartDesign startDesignFromData(const std::vector<MeasuredData>& data,
                                const StartDesignOptions& options) {
    StartDesign out;
    std::string why;
    const MeasuredLoop* ref = referenceLoop(data, why);
    if (!ref)
        throw InputError("", 0, 0, "",
                         "a start design needs at least one loop test (a force-displacement time "
                         "series): a stiffness table alone does not give the elastic curve");
    for (const MeasuredData& d : data) {
        for (const MeasuredLoop& l : d.loops) {
            out.peakForceN = std::max(out.peakForceN, l.peakForceN);
            out.largestAmplitudeMm = std::max(out.largestAmplitudeMm, l.amplitudeMm);
        }
        for (const StiffnessPoint& p : d.table)
            out.largestAmplitudeMm = std::max(out.largestAmplitudeMm, p.amplitudeMm);
    }
    const Branches br = loopBranches(*ref);
    if (br.xMm.size() < 6)
        throw InputError("", 0, 0, ref->name,
                         "the reference loop has too few samples on its loading and unloading "
                         "branches to read a start design from (" +
                             std::to_string(br.xMm.size()) + " of " + std::to_string(kBins) +
                             " displacement bins hold both branches)");
    out.referenceTest = ref->name;
    // the importer's amplitude of the test (the same figure the import dialog, the tables and
    // the dock show), not the binned branches' extent
    out.referenceAmplitudeMm = ref->amplitudeMm;
    out.referenceSecantNPerMm =
        ref->secantStiffnessNPerMm > 0.0 ? ref->secantStiffnessNPerMm : ref->harmonic.kDynNPerMm;
    out.notes.push_back("reference loop: " + ref->name + " (" + why + "), x0 = " +
                        num(ref->amplitudeMm) + " mm, " + num(ref->frequencyHz) + " Hz");

    // the kind of curve: a table when the quasi-static reference reaches as far as the tests
    // do (beyond its ends a table continues as straight lines), else the polynomial, whose
    // hardening a larger loop informs
    const bool quasiStatic = ref->frequencyHz < kQuasiStaticMaxHz;
    const bool coversTests = out.largestAmplitudeMm <= kFartherReach * br.amplitudeMm;
    StartElastic kind = options.elastic;
    if (kind == StartElastic::Auto)
        kind = quasiStatic && coversTests ? StartElastic::Table : StartElastic::Polynomial;
    const bool table = kind == StartElastic::Table;
    const bool asymmetric = kind == StartElastic::PolynomialAsymmetric;

    // friction from the half-width, then the elastic curve from the centre line less the
    // friction element's share of it
    const ElasticReading ref0 = readElastic(br, asymmetric);
    const FrictionParameters fr = ref0.friction;
    DirectionDesign& d = out.design;
    d.type = BushingType::Rubber;
    d.routine = Routine::Exact;
    d.elastic = ref0.elastic;
    double hardening = ref0.hardening;
    double hardeningPos = ref0.hardeningPos, hardeningNeg = ref0.hardeningNeg;
    if (table) {
        d.elastic.kind = ElasticKind::Table;
        d.elastic.table = centreLineTable(*ref, fr);
        d.elastic.scalePos = d.elastic.scaleNeg = 1.0;
        const ElasticPoint &first = d.elastic.table.front(), &last = d.elastic.table.back();
        out.notes.push_back(
            "elastic curve: the loop's centre line as a table of " +
            std::to_string(d.elastic.table.size()) + " points from " + num(first.deflectionMm) +
            " mm (" + num(first.forceN) + " N) to " + num(last.deflectionMm) + " mm (" +
            num(last.forceN) + " N), the fit scales each side" +
            (quasiStatic ? std::string()
                         : " (the reference loop is not quasi-static: its viscous stiffening is "
                           "in the table)") +
            (coversTests ? std::string()
                         : "; beyond the loop's range the table continues as straight lines, "
                           "where larger tests reach"));
    } else if (asymmetric) {
        out.notes.push_back(
            "elastic curve from the loop's centre line (polynomial-asymmetric): K = " +
            num(d.elastic.kNPerMm) + " N/mm; x > 0: x1 = " + num(d.elastic.x1Mm) +
            " mm (c1 = " + num(d.elastic.c1NPerMm3) + " N/mm^3), x2 = " + num(d.elastic.x2Mm) +
            " mm (c2 = " + num(d.elastic.c2NPerMm3) + " N/mm^3), Kmax = " +
            num(d.elastic.kmaxNPerMm) + " N/mm; x < 0: x1 = " + num(d.elastic.x1NegMm) +
            " mm (c1 = " + num(d.elastic.c1NegNPerMm3) + " N/mm^3), x2 = " +
            num(d.elastic.x2NegMm) + " mm (c2 = " + num(d.elastic.c2NegNPerMm3) +
            " N/mm^3), Kmax = " + num(d.elastic.kmaxNegNPerMm) + " N/mm");
    } else {
        out.notes.push_back(
            "elastic curve from the loop's centre line: K = " + num(d.elastic.kNPerMm) +
            " N/mm, hardening from x1 = " + num(d.elastic.x1Mm) +
            " mm (c1 = " + num(d.elastic.c1NPerMm3) + " N/mm^3) and x2 = " + num(d.elastic.x2Mm) +
            " mm (c2 = " + num(d.elastic.c2NPerMm3) +
            " N/mm^3), Kmax = " + num(d.elastic.kmaxNPerMm) + " N/mm");
    }
    out.notes.push_back("friction from the loop's half-width: Ffmax = " + num(fr.ffmaxN) +
                        " N, x2 = " + num(fr.x2Mm) + " mm (Berg's law)");
    // a faster test that reaches farther: its centre line's bending (relative, so its viscous
    // stiffening cancels) gives the hardening beyond the reference's reach
    if (const MeasuredLoop* big = largestLoop(data);
        !table && big && big != ref && big->amplitudeMm > kFartherReach * br.amplitudeMm) {
        const Branches bb = loopBranches(*big);
        if (bb.xMm.size() >= 6) {
            const ElasticReading far = readElastic(bb, asymmetric);
            if (far.hardening > std::max(hardening, kHardeningShare) && far.elastic.kNPerMm > 0.0) {
                const double scale = d.elastic.kNPerMm / far.elastic.kNPerMm;
                const double k = d.elastic.kNPerMm;
                auto scaled = [&](ElasticSide sd) {
                    sd.c1NPerMm3 *= scale;
                    sd.c2NPerMm3 *= scale;
                    sd.kmaxNPerMm = std::max(sd.kmaxNPerMm * scale, kKmaxMargin * k);
                    return sd;
                };
                setPositive(d.elastic, scaled(positiveSide(far.elastic)));
                setNegative(d.elastic, scaled(negativeSide(far.elastic)));
                hardening = far.hardening;
                hardeningPos = far.hardeningPos;
                hardeningNeg = far.hardeningNeg;
                out.notes.push_back("hardening from the largest loop, " + big->name + " (x0 = " +
                                    num(big->amplitudeMm) + " mm): x1 = " + num(d.elastic.x1Mm) +
                                    " mm (c1 = " + num(d.elastic.c1NPerMm3) + " N/mm^3), x2 = " +
                                    num(d.elastic.x2Mm) + " mm (c2 = " + num(d.elastic.c2NPerMm3) +
                                    " N/mm^3)" + (asymmetric ? " on x > 0 (and x < 0 alike)" : "") +
                                    ", scaled to the reference's K");
            }
        }
    }
    const double reach = std::max(out.largestAmplitudeMm, br.amplitudeMm);
    // the hardening is not informed: its onsets go beyond the tests (the curve is linear
    // where the data are), not at the grid's first onsets inside them, where x0 would
    // "reach the hardening" of a curve that has none (and none: its coefficients, under 1 %
    // of the force where the data are, zero)
    const auto uninformed = [&](ElasticSide sd) {
        sd.x1Mm = std::max(sd.x1Mm, kUninformedOnset1 * reach);
        sd.x2Mm = std::max(sd.x2Mm, kUninformedOnset2 * reach);
        sd.c1NPerMm3 = 0.0;
        sd.c2NPerMm3 = 0.0;
        sd.kmaxNPerMm = std::max(sd.kmaxNPerMm, kKmaxMargin * d.elastic.kNPerMm);
        return sd;
    };
    const bool beyondLinear = !table && !asymmetric && hardening > kHardeningShare;
    const bool beyondLinearPos = asymmetric && hardeningPos > kHardeningShare;
    const bool beyondLinearNeg = asymmetric && hardeningNeg > kHardeningShare;
    if (!table && !asymmetric && !beyondLinear) {
        setPositive(d.elastic, uninformed(positiveSide(d.elastic)));
        setNegative(d.elastic, positiveSide(d.elastic));
    }
    if (asymmetric && !beyondLinearPos) setPositive(d.elastic, uninformed(positiveSide(d.elastic)));
    if (asymmetric && !beyondLinearNeg) setNegative(d.elastic, uninformed(negativeSide(d.elastic)));
    const ElasticCurve curve(d.elastic);

    // the viscous law from what sine tests and table rows have beyond elastic + friction
    auto rateIndependent = [&](double a) {
        return std::complex<double>(elasticFirstHarmonicNPerMm(curve, a), 0.0) +
               (fr.ffmaxN > 0.0 ? bergFirstHarmonicNPerMm(fr, a) : std::complex<double>());
    };
    std::vector<double> om, wt, amps;
    std::vector<std::complex<double>> dk;
    for (const StiffnessPoint& p : stiffnessPoints(data)) {
        if (p.line == 0 && p.frequencyHz < kQuasiStaticMaxHz) continue;  // quasi-static loops
        const double a = p.amplitudeMm > 0.0 ? p.amplitudeMm : d.calibration.amplitudeMm;
        const std::complex<double> km = std::polar(p.kDynNPerMm, degToRad(p.lossAngleDeg));
        om.push_back(hzToRadPerS(p.frequencyHz));
        dk.push_back(km - rateIndependent(a));
        wt.push_back(1.0 / std::norm(km));
        amps.push_back(a);
    }
    const bool dynamic = !om.empty() && dataInformDynamics(data);
    CalibrationInputs& c = d.calibration;
    const CalibrationInputs defaults;
    c.qsFrequencyHz =
        ref->frequencyHz < kQuasiStaticMaxHz ? ref->frequencyHz : defaults.qsFrequencyHz;
    if (dynamic) {
        // x0: of the amplitudes most dynamic tests share, the one nearest (on a log scale)
        // to the usual calibration amplitude (the default 0.5 mm)
        std::size_t bestCount = 0;
        double bestDistance = HUGE_VAL;
        for (double a : amps) {
            std::size_t count = 0;
            double sum = 0.0;
            for (double b : amps)
                if (sameAmplitude(a, b)) ++count, sum += b;
            const double mean = sum / static_cast<double>(count);
            const double distance = std::abs(std::log(mean / defaults.amplitudeMm));
            if (count > bestCount || (count == bestCount && distance < bestDistance)) {
                bestCount = count;
                bestDistance = distance;
                c.amplitudeMm = mean;
            }
        }
        const SpringPotFit sp = fitSpringPot(om, dk, wt);
        auto law = [&](double hz) {
            return sp.b * std::pow(hzToRadPerS(hz), sp.alpha) *
                   std::polar(1.0, sp.alpha * kPi / 2.0);
        };
        const std::complex<double> kq = rateIndependent(c.amplitudeMm) + law(c.qsFrequencyHz);
        const std::complex<double> kd = rateIndependent(c.amplitudeMm) + law(c.frequencyHz);
        c.kQsNPerMm = std::abs(kq);
        c.phaseQsDeg = radToDeg(std::arg(kq));
        c.kDynNPerMm = std::abs(kd);
        c.phaseDynDeg = radToDeg(std::arg(kd));
        out.notes.push_back("viscous law from " + std::to_string(sp.points) +
                            " dynamic test(s): b = " + num(sp.b) +
                            " N*s^alpha/mm, alpha = " + num(sp.alpha));
    } else {
        // x0 at the reference loop's amplitude: the quasi-static points are then read where
        // the data are, not extrapolated to the default 0.5 mm
        c.amplitudeMm = ref->amplitudeMm;
        // The viscous law is assumed: the built-in design's, scaled by the stiffness. Both
        // calibration points are read off elastic + friction + that law, so the routine
        // gives the friction back as read off the loop (the law's share at f_qs included).
        const std::complex<double> ri = rateIndependent(c.amplitudeMm);
        const CalibrationResult builtIn = calibrate(DirectionDesign{});
        const double scale = std::abs(ri) / defaults.kQsNPerMm;
        std::complex<double> kq = ri, kd = ri * defaults.kDynNPerMm / defaults.kQsNPerMm;
        if (builtIn.ok()) {
            const Model law(builtIn.parameters);
            kq = ri + scale * law.viscousStiffnessNPerMm(hzToRadPerS(c.qsFrequencyHz));
            kd = ri + scale * law.viscousStiffnessNPerMm(hzToRadPerS(c.frequencyHz));
        }
        c.kQsNPerMm = std::abs(kq);
        c.phaseQsDeg = radToDeg(std::arg(kq));
        c.kDynNPerMm = std::abs(kd);
        c.phaseDynDeg = radToDeg(std::arg(kd));
        out.notes.push_back(
            "no sine test above " + num(kDynamicMinHz) +
            " Hz and no stiffness table: K_dyn and phi_dyn are not informed by the data; they "
            "are ASSUMED from the built-in design's viscous law scaled to this bushing's "
            "stiffness (x " +
            num(scale) + "): review them");
    }
    c.phaseQsDeg = std::max(c.phaseQsDeg, 0.2);  // the fit's lower phase bound
    out.notes.push_back(
        "calibration points read off the start model at x0 = " + num(c.amplitudeMm) +
        " mm: K_qs = " + num(c.kQsNPerMm) + " N/mm, phi_qs = " + num(c.phaseQsDeg) + " deg at " +
        num(c.qsFrequencyHz) + " Hz; K_dyn = " + num(c.kDynNPerMm) +
        " N/mm, phi_dyn = " + num(c.phaseDynDeg) + " deg at " + num(c.frequencyHz) + " Hz");

    // what a fit frees, with bounds from the data
    const double s = out.referenceSecantNPerMm, a = br.amplitudeMm;
    auto stiff = [&](const std::string& key) {
        DirectionDesign probe = d;
        out.free.push_back(
            spanning(key, s / kStiffnessSpan, s * kStiffnessSpan, *designInput(probe, key)));
    };
    auto length = [&](const std::string& key) {
        DirectionDesign probe = d;
        out.free.push_back(
            spanning(key, kLengthLow * a, kLengthHigh * a, *designInput(probe, key)));
    };
    auto cubic = [&](const std::string& key) {
        DirectionDesign probe = d;
        const double q = s / (a * a);
        out.free.push_back(spanning(key, kCubicLow * q, kCubicHigh * q, *designInput(probe, key)));
    };
    stiff("calibration.k_qs");
    out.free.push_back({"calibration.phase_qs_deg", 0.2, 45.0});
    if (dynamic) {
        stiff("calibration.k_dyn");
        out.free.push_back({"calibration.phase_dyn_deg", 0.2, 45.0});
    }
    if (table) {
        // the table is the data's own curve: the fit scales each side by a factor within
        // kTableScaleSpan of 1 (a load cell's or the friction's share of the centre line
        // mis-read by more than that is not a scale)
        out.free.push_back({"elastic.scale_pos", 1.0 / kTableScaleSpan, kTableScaleSpan});
        out.free.push_back({"elastic.scale_neg", 1.0 / kTableScaleSpan, kTableScaleSpan});
    } else {
        stiff("elastic.k");
    }
    const auto freeSide = [&](const std::string& suffix) {
        length("elastic.x1" + suffix);
        length("elastic.x2" + suffix);
        cubic("elastic.c1" + suffix);
        cubic("elastic.c2" + suffix);
        stiff("elastic.kmax" + suffix);
    };
    if (beyondLinear || beyondLinearPos) freeSide("");
    if (beyondLinearNeg) freeSide("_neg");
    for (const std::string& key : routineInputs(d.routine)) {
        if (isTestCondition(key) || !inputUsed(d, key)) continue;
        const bool freed = std::any_of(out.free.begin(), out.free.end(),
                                       [&](const FreeInput& f) { return f.key == key; });
        if (!freed) out.notInformed.push_back(key);
    }
    if (!table && !beyondLinear && !beyondLinearPos && !beyondLinearNeg)
        out.notes.push_back("the tests stay in the linear part of the elastic curve (hardening " +
                            num(100.0 * hardening) +
                            " % of the force at the largest displacement): its hardening is not "
                            "informed");
    else if (asymmetric && beyondLinearPos != beyondLinearNeg)
        out.notes.push_back(std::string("the tests stay in the linear part of the elastic curve "
                                        "on the ") +
                            (beyondLinearPos ? "negative" : "positive") +
                            " side: its hardening there is not informed");
    // where each input came from: read off the data, except the calibration frequency (where
    // the dynamic points are stated, as entered) and what the data do not inform (assumed)
    const std::string dynamicNote =
        "no sine test above " + num(kDynamicMinHz) +
        " Hz and no stiffness table: from the built-in design's viscous law scaled to this "
        "bushing's stiffness; a sine test at f_cal = " +
        num(c.frequencyHz) + " Hz would inform it";
    for (const InputDef& in : designInputs()) {
        const std::string key(in.key);
        if (in.count || !inputUsed(d, in) || key == "calibration.frequency_hz") continue;
        const bool informed =
            std::find(out.notInformed.begin(), out.notInformed.end(), key) == out.notInformed.end();
        if (informed)
            d.setOrigin(key, InputOrigin::ReadOffData);
        else
            d.setOrigin(key, InputOrigin::Assumed,
                        key == "calibration.k_dyn" || key == "calibration.phase_dyn_deg"
                            ? dynamicNote
                            : "not informed by the measured data: the start value is kept");
    }
    if (asymmetric) {
        DirectionDesign both = startDesignFromData(data, {StartElastic::Polynomial}).design;
        both.elastic.kind = ElasticKind::PolynomialAsymmetric;  // (its sides alike)
        out.otherStarts.push_back(both);
    }
    if (options.elastic == StartElastic::Auto && table) {
        out.alternative = std::make_shared<const StartDesign>(
            startDesignFromData(data, {StartElastic::Polynomial}));
        out.notes.push_back(
            "the fit tries the polynomial curve read off the same loop as well "
            "and keeps the lower objective");
    }
    return out;
}

}  // namespace bushing::core
