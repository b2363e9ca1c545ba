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

Branches loopBranches(const MeasuredLoop& l) {
    Branches b;
    const auto& px = l.periodDisplacementMm;
    const std::size_t np = px.size() - 1;
    const auto [pmn, pmx] = std::minmax_element(px.begin(), px.end());
    b.loopCentreMm = 0.5 * (*pmn + *pmx);
    b.amplitudeMm = 0.5 * (*pmx - *pmn);
    std::vector<double> ux, uf, dx, df;
    const double period = 1.0 / l.frequencyHz;
    for (std::size_t k = l.steadyBegin; k <= l.steadyEnd && k < l.timeS.size(); ++k) {
        double ph = std::fmod(l.timeS[k] - l.steadyBeginS, period) / period;
        if (ph < 0.0) ph += 1.0;
        const std::size_t i =
            std::min(static_cast<std::size_t>(ph * static_cast<double>(np)), np - 1);
        // the direction of motion from the reconstructed (noise-free) excitation
        const double slope = px[(i + 1) % np] - px[i == 0 ? np - 1 : i - 1];
        (slope >= 0.0 ? ux : dx).push_back(l.displacementMm[k]);
        (slope >= 0.0 ? uf : df).push_back(l.forceN[k]);
    }
    const double lo = *pmn, hi = *pmx, w = (hi - lo) / kBins;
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

// F(x) = sgn(x) (K|x| + c1 <|x| - x1>^3 + c2 <|x| - x2>^3) fitted to (x, e) by non-negative
// least squares in (K, c1, c2) for each (x1, x2) on a grid (K > 0 always in the set).
ElasticParameters fitElastic(const std::vector<double>& x, const std::vector<double>& e,
                             double umax) {
    const std::size_t n = x.size();
    auto cube = [](double v) { return v > 0.0 ? v * v * v : 0.0; };
    ElasticParameters best;
    double bestE = HUGE_VAL;
    for (int i1 = 1; i1 <= 19; ++i1) {
        const double x1 = umax * 0.05 * i1;
        for (int i2 = 1; i2 <= 20; ++i2) {
            const double x2 = x1 + (1.3 * umax - x1) * 0.05 * i2;
            Eigen::MatrixXd a(static_cast<Eigen::Index>(n), 3);
            Eigen::VectorXd y(static_cast<Eigen::Index>(n));
            for (std::size_t k = 0; k < n; ++k) {
                const double s = x[k] < 0.0 ? -1.0 : 1.0, u = std::abs(x[k]);
                const auto r = static_cast<Eigen::Index>(k);
                a(r, 0) = x[k];
                a(r, 1) = s * cube(u - x1);
                a(r, 2) = s * cube(u - x2);
                y(r) = e[k];
            }
            for (int mask = 1; mask < 8; mask += 2) {  // K always in
                std::vector<Eigen::Index> cols;
                for (int c = 0; c < 3; ++c)
                    if (mask & (1 << c)) cols.push_back(c);
                Eigen::MatrixXd as(a.rows(), static_cast<Eigen::Index>(cols.size()));
                for (std::size_t c = 0; c < cols.size(); ++c)
                    as.col(static_cast<Eigen::Index>(c)) = a.col(cols[c]);
                const Eigen::VectorXd sol = as.colPivHouseholderQr().solve(y);
                if ((sol.array() < 0.0).any() || !(sol(0) > 0.0)) continue;
                const double err = (as * sol - y).squaredNorm();
                if (err < bestE) {
                    bestE = err;
                    double coef[3] = {0.0, 0.0, 0.0};
                    for (std::size_t c = 0; c < cols.size(); ++c)
                        coef[cols[c]] = sol(static_cast<Eigen::Index>(c));
                    best.kNPerMm = coef[0];
                    best.x1Mm = x1;
                    best.x2Mm = x2;
                    best.c1NPerMm3 = coef[1];
                    best.c2NPerMm3 = coef[2];
                }
            }
        }
    }
    const auto tangent = [&](double u) {
        return best.kNPerMm + 3.0 * best.c1NPerMm3 * std::pow(std::max(u - best.x1Mm, 0.0), 2) +
               3.0 * best.c2NPerMm3 * std::pow(std::max(u - best.x2Mm, 0.0), 2);
    };
    best.kmaxNPerMm = kKmaxMargin * std::max(tangent(umax), best.kNPerMm);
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
// curve's force at its reach (the largest displacement) that is hardening.
struct ElasticReading {
    ElasticParameters elastic;
    FrictionParameters friction;
    double reachMm = 0.0, hardening = 0.0;
};
ElasticReading readElastic(const Branches& br) {
    ElasticReading out;
    out.friction = fitFriction(br);
    std::vector<double> ex, ef;
    for (std::size_t i = 0; i < br.xMm.size(); ++i) {
        ex.push_back(br.xMm[i]);
        ef.push_back(
            br.centreN[i] -
            out.friction.ffmaxN *
                bergShares(out.friction.x2Mm, br.amplitudeMm, br.xMm[i] - br.loopCentreMm).odd);
    }
    for (double v : ex) out.reachMm = std::max(out.reachMm, std::abs(v));
    out.elastic = fitElastic(ex, ef, out.reachMm);
    const ElasticCurve curve(out.elastic);
    out.hardening = out.reachMm > 0.0 ? 1.0 - out.elastic.kNPerMm * out.reachMm /
                                                  std::max(curve.forceN(out.reachMm), 1e-300)
                                      : 0.0;
    return out;
}

FreeInput spanning(const std::string& key, double lo, double hi, double start) {
    if (start > 0.0) {
        lo = std::min(lo, start / kStartSpan);
        hi = std::max(hi, start * kStartSpan);
    }
    return {key, lo, hi};
}

}  // namespace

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
    const auto notFreed = [&](const char* key) {
        return std::find(notInformed.begin(), notInformed.end(), key) != notInformed.end();
    };
    const double a = largestAmplitudeMm, k = design.elastic.kNPerMm;
    if (a > 0.0 && k > 0.0 && notFreed("elastic.x1") && notFreed("elastic.c1") &&
        notFreed("elastic.x2") && notFreed("elastic.c2")) {
        const double q = k / (a * a), c1 = 0.02 * k * a / std::pow(0.4 * a, 3.0);
        p.optionalFree = {{"elastic.x1", kLengthLow * a, kLengthHigh * a},
                          {"elastic.c1", kCubicLow * q, kCubicHigh * q},
                          {"elastic.x2", kLengthLow * a, 2.0 * kLengthHigh * a},
                          {"elastic.c2", kCubicLow * q, kCubicHigh * q},
                          {"elastic.kmax", k, kStiffnessSpan * kOptionalKmax * k}};
        p.optionalStart = {0.6 * a, c1, 0.9 * a, c1, kOptionalKmax * k};
    }
    return p;
}

bool dataInformDynamics(const std::vector<MeasuredData>& data) {
    for (const MeasuredData& d : data) {
        if (!d.table.empty()) return true;
        for (const MeasuredLoop& l : d.loops)
            if (l.shape == LoopShape::Sine && l.frequencyHz > kDynamicMinHz) return true;
    }
    return false;
}

StartDesign startDesignFromData(const std::vector<MeasuredData>& data) {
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

    // friction from the half-width, then the elastic curve from the centre line less the
    // friction element's share of it
    const ElasticReading ref0 = readElastic(br);
    const FrictionParameters fr = ref0.friction;
    DirectionDesign& d = out.design;
    d.type = BushingType::Rubber;
    d.routine = Routine::Exact;
    d.elastic = ref0.elastic;
    double hardening = ref0.hardening;
    out.notes.push_back("elastic curve from the loop's centre line: K = " + num(d.elastic.kNPerMm) +
                        " N/mm, hardening from x1 = " + num(d.elastic.x1Mm) + " mm (c1 = " +
                        num(d.elastic.c1NPerMm3) + " N/mm^3) and x2 = " + num(d.elastic.x2Mm) +
                        " mm (c2 = " + num(d.elastic.c2NPerMm3) +
                        " N/mm^3), Kmax = " + num(d.elastic.kmaxNPerMm) + " N/mm");
    out.notes.push_back("friction from the loop's half-width: Ffmax = " + num(fr.ffmaxN) +
                        " N, x2 = " + num(fr.x2Mm) + " mm (Berg's law)");
    // a faster test that reaches farther: its centre line's bending (relative, so its viscous
    // stiffening cancels) gives the hardening beyond the reference's reach
    if (const MeasuredLoop* big = largestLoop(data);
        big && big != ref && big->amplitudeMm > kFartherReach * br.amplitudeMm) {
        const Branches bb = loopBranches(*big);
        if (bb.xMm.size() >= 6) {
            const ElasticReading far = readElastic(bb);
            if (far.hardening > std::max(hardening, kHardeningShare) && far.elastic.kNPerMm > 0.0) {
                const double scale = d.elastic.kNPerMm / far.elastic.kNPerMm;
                d.elastic.x1Mm = far.elastic.x1Mm;
                d.elastic.x2Mm = far.elastic.x2Mm;
                d.elastic.c1NPerMm3 = far.elastic.c1NPerMm3 * scale;
                d.elastic.c2NPerMm3 = far.elastic.c2NPerMm3 * scale;
                d.elastic.kmaxNPerMm =
                    std::max(far.elastic.kmaxNPerMm * scale, kKmaxMargin * d.elastic.kNPerMm);
                hardening = far.hardening;
                out.notes.push_back("hardening from the largest loop, " + big->name + " (x0 = " +
                                    num(big->amplitudeMm) + " mm): x1 = " + num(d.elastic.x1Mm) +
                                    " mm (c1 = " + num(d.elastic.c1NPerMm3) + " N/mm^3), x2 = " +
                                    num(d.elastic.x2Mm) + " mm (c2 = " + num(d.elastic.c2NPerMm3) +
                                    " N/mm^3), scaled to the reference's K");
            }
        }
    }
    const bool beyondLinear = hardening > kHardeningShare;
    if (!beyondLinear) {
        // the hardening is not informed: its onsets go beyond the tests (the curve is linear
        // where the data are), not at the grid's first onsets inside them, where x0 would
        // "reach the hardening" of a curve that has none
        // (and none: its coefficients, under 1 % of the force where the data are, zero)
        const double reach = std::max(out.largestAmplitudeMm, br.amplitudeMm);
        d.elastic.x1Mm = std::max(d.elastic.x1Mm, kUninformedOnset1 * reach);
        d.elastic.x2Mm = std::max(d.elastic.x2Mm, kUninformedOnset2 * reach);
        d.elastic.c1NPerMm3 = 0.0;
        d.elastic.c2NPerMm3 = 0.0;
        d.elastic.kmaxNPerMm = std::max(d.elastic.kmaxNPerMm, kKmaxMargin * d.elastic.kNPerMm);
    }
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
    stiff("elastic.k");
    if (beyondLinear) {
        length("elastic.x1");
        length("elastic.x2");
        cubic("elastic.c1");
        cubic("elastic.c2");
        stiff("elastic.kmax");
    }
    for (const std::string& key : routineInputs(d.routine)) {
        if (isTestCondition(key)) continue;
        const bool freed = std::any_of(out.free.begin(), out.free.end(),
                                       [&](const FreeInput& f) { return f.key == key; });
        if (!freed) out.notInformed.push_back(key);
    }
    if (!beyondLinear)
        out.notes.push_back("the tests stay in the linear part of the elastic curve (hardening " +
                            num(100.0 * hardening) +
                            " % of the force at the largest displacement): its hardening is not "
                            "informed");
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
    return out;
}

}  // namespace bushing::core
