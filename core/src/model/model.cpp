#include "bushing/core/model/model.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/core/support/units.hpp"

namespace bushing::core {

Model::Model(ModelParameters p) : p_(std::move(p)), elastic_(p_.elastic) {}

ModelState Model::initialState(double t0S, double x0Mm) const {
    ModelState s;
    s.branchForceN.assign(p_.viscous.branches.size(), 0.0);
    relaxAt(x0Mm, s.friction, s.branchForceN.data(), s.extra);
    s.timeS = t0S;
    s.xMm = x0Mm;
    return s;
}

void Model::relaxAt(double x0Mm, BergState& friction, double* branchForceN,
                    ExtraState& extra) const {
    friction = BergState{};
    friction.xsMm = friction.lastXMm = x0Mm;
    std::fill_n(branchForceN, branchCount(), 0.0);
    extra = ExtraState{};
    extra.hydroYMm = x0Mm;  // the fluid column at rest where the preload put it
    extra.vfTracker = frequencyTrackerAt(x0Mm);
}

void Model::computeDecays(double hS, double* decays) const {
    const auto& br = p_.viscous.branches;
    for (std::size_t i = 0; i < br.size(); ++i)
        decays[i] = std::exp(-hS * br[i].kNPerMm / br[i].cNsPerMm);
}

StepCoefficients Model::stepCoefficients(double hS, double* decays) const {
    StepCoefficients c;
    c.hS = hS;
    c.decays = decays;
    computeDecays(hS, decays);
    const auto& br = p_.viscous.branches;
    double kv = 0.0;
    for (std::size_t i = 0; i < br.size(); ++i) kv += br[i].cNsPerMm * (1.0 - decays[i]);
    c.networkTangentNPerMm = kv / hS;
    if (hasHydro()) c.hydro = hydroStep(hS);
    return c;
}

double Model::stepInPlace(BergState& friction, const double* branchPrevN, double* branchNextN,
                          ExtraState& extra, double xPrevMm, double xMm, double velocityMmPerS,
                          const StepCoefficients* c, double* dFdx) const {
    const double dx = xMm - xPrevMm;
    const double hS = c ? c->hS : 0.0;
    double fv = 0.0, kv = 0.0;
    const auto& br = p_.viscous.branches;
    const std::size_t n = br.size();
    if (c) {
        const double v = dx / hS;
        const double* decays = c->decays;
        for (std::size_t i = 0; i < n; ++i) {
            branchNextN[i] = maxwellUpdate(branchPrevN[i], decays[i], br[i].cNsPerMm, v);
            fv += branchNextN[i];
        }
        kv = c->networkTangentNPerMm;
    } else {
        // instantaneous move: every branch spring takes it (limit h -> 0)
        for (std::size_t i = 0; i < n; ++i) {
            branchNextN[i] = branchPrevN[i] + br[i].kNPerMm * dx;
            fv += branchNextN[i];
            kv += br[i].kNPerMm;
        }
    }
    double fh = 0.0;
    if (hasHydro()) {
        const double kb = p_.hydro.kBulgeNPerMm;
        if (c) {
            const HydroStep& hydro = c->hydro;
            const double v = dx / hS, y = extra.hydroYMm, yd = extra.hydroYdMmPerS;
            extra.hydroYMm =
                hydro.phi[0] * y + hydro.phi[1] * yd + hydro.g0[0] * xPrevMm + hydro.g1[0] * v;
            extra.hydroYdMmPerS =
                hydro.phi[2] * y + hydro.phi[3] * yd + hydro.g0[1] * xPrevMm + hydro.g1[1] * v;
            kv += kb * (1.0 - hydro.g1[0] / hS);
        } else {
            kv += kb;  // the column does not move in an instant
        }
        fh = kb * (xMm - extra.hydroYMm);
    }
    if (p_.variableFrequency) {
        double& w = extra.vfOmegaRadPerS;
        if (!(w > 0.0)) w = hzToRadPerS(p_.vfInitialFrequencyHz);
        if (hS > 0.0)
            w = trackFrequencyRadPerS(extra.vfTracker, hS, xPrevMm, xMm, w,
                                      hzToRadPerS(p_.realization.fLowHz),
                                      hzToRadPerS(p_.realization.fHighHz));
        const MaxwellBranch b = maxwellMatchingLaw(p_.viscousLaw, w);
        double& fb = extra.vfBranchForceN;
        if (hS > 0.0 && b.kNPerMm > 0.0) {
            const double decay = std::exp(-hS / b.tauS());
            fb = maxwellUpdate(fb, decay, b.cNsPerMm, dx / hS);
            kv += b.cNsPerMm * (1.0 - decay) / hS;
        } else if (hS > 0.0) {
            fb = b.cNsPerMm * dx / hS;  // alpha = 1: a pure damper
            kv += b.cNsPerMm / hS;
        } else {
            fb += b.kNPerMm * dx;
            kv += b.kNPerMm;
        }
        fv += fb;
    }
    double elasticTangent = 0.0, frictionTangent = 0.0;
    const double ff = bergStep(p_.friction, friction, xMm, dFdx ? &frictionTangent : nullptr);
    const double fe = dFdx ? elastic_.forceN(xMm, elasticTangent) : elastic_.forceN(xMm);
    if (dFdx) *dFdx = elasticTangent + frictionTangent + kv;
    return fe + ff + fv + fh + p_.viscous.cvNsPerMm * velocityMmPerS;
}

double Model::step(ModelState& s, double tS, double xMm, double velocityMmPerS) const {
    const double h = tS > s.timeS ? tS - s.timeS : 0.0;
    double decays[64];
    std::vector<double> heap;
    double* d = decays;
    if (branchCount() > 64) {
        heap.resize(branchCount());
        d = heap.data();
    }
    StepCoefficients c;
    if (h > 0.0) c = stepCoefficients(h, d);
    double* branches = s.branchForceN.data();
    const double f = stepInPlace(s.friction, branches, branches, s.extra, s.xMm, xMm,
                                 velocityMmPerS, h > 0.0 ? &c : nullptr, nullptr);
    s.timeS = tS > s.timeS ? tS : s.timeS;
    s.xMm = xMm;
    return f;
}

std::complex<double> Model::rateIndependentStiffnessNPerMm(double amplitudeMm) const {
    return elasticFirstHarmonicNPerMm(elastic_, amplitudeMm) +
           bergFirstHarmonicNPerMm(p_.friction, amplitudeMm);
}

FrequencyTracker frequencyTrackerAt(double xMm) {
    FrequencyTracker s;
    s.extremeMm = s.oppositeMm = xMm;
    return s;
}

namespace {
// Time of the vertex of the parabola through three samples, the middle one the extreme;
// the extreme sample's own time when a neighbour is missing or the parabola is flat.
double vertexTimeS(const FrequencyTracker& s) {
    const double t0 = s.beforeS, t1 = s.extremeS, t2 = s.afterS;
    if (!(t0 >= 0.0) || !(t2 > t1) || !(t1 > t0)) return t1;
    const double d1 = (s.extremeMm - s.beforeMm) / (t1 - t0);
    const double d2 = (s.afterMm - s.extremeMm) / (t2 - t1);
    const double a = (d2 - d1) / (t2 - t0);
    if (!(a != 0.0)) return t1;
    const double tv = 0.5 * (t0 + t1) - d1 / (2.0 * a);
    return std::isfinite(tv) ? std::clamp(tv, t0, t2) : t1;
}

void setExtreme(FrequencyTracker& s, double xMm, double tS, double xPrevMm, double tPrevS) {
    s.extremeMm = xMm;
    s.extremeS = tS;
    s.beforeMm = xPrevMm;
    s.beforeS = tPrevS;
    s.afterS = -1.0;
}
}  // namespace

double trackFrequencyRadPerS(FrequencyTracker& s, double hS, double xPrevMm, double xMm,
                             double previous, double wMin, double wMax) {
    const double tPrev = s.clockS;
    s.clockS += hS;
    const double t = s.clockS;
    if (s.direction == 0) {
        if (xMm == s.extremeMm) return previous;  // not moved yet
        s.direction = xMm > s.extremeMm ? 1 : -1;
        setExtreme(s, xMm, t, xPrevMm, tPrev);
        return previous;
    }
    const double d = static_cast<double>(s.direction);
    if ((xMm - s.extremeMm) * d > 0.0) {  // further on: a new running extreme
        setExtreme(s, xMm, t, xPrevMm, tPrev);
        return previous;
    }
    if (!(s.afterS > s.extremeS)) {
        s.afterMm = xMm;
        s.afterS = t;
    }
    const double retreat = (s.extremeMm - xMm) * d;
    const double swing = (s.extremeMm - s.oppositeMm) * d;
    const bool reversal = retreat > FrequencyTracker::kReversalHysteresis * swing;
    const bool faded = retreat > 0.0 && previous > 0.0 && t - s.extremeS > 2.0 * kPi / previous;
    if (!reversal && !faded) return previous;
    // a turning point at the extreme
    double w = previous;
    const double turn = vertexTimeS(s);
    if (s.turnS >= 0.0) {
        const double half = turn - s.turnS;
        if (half > 0.0) {
            const double period = s.halfS > 0.0 ? half + s.halfS : 2.0 * half;
            const double wNew = 2.0 * kPi / period;
            if (std::isfinite(wNew) && wNew >= wMin && wNew <= wMax) w = wNew;
            s.halfS = half;
        }
    }
    s.turnS = turn;
    s.oppositeMm = s.extremeMm;
    s.direction = -s.direction;
    setExtreme(s, xMm, t, xPrevMm, tPrev);
    return w;
}

MaxwellBranch maxwellMatchingLaw(const FractionalLaw& law, double w) {
    // branch phase atan(1 / (w tau)) = pi alpha / 2, |K| = k w tau / sqrt(1 + (w tau)^2)
    const double mag = law.bNsAlphaPerMm * std::pow(w, law.alpha);
    if (law.alpha >= 1.0 - 1e-9) return {0.0, mag / w};  // a pure damper, c = b
    const double wt = 1.0 / std::tan(law.alpha * kPi / 2.0);
    const double k = mag * std::sqrt(1.0 + wt * wt) / wt;
    return {k, k * wt / w};
}

std::complex<double> Model::viscousStiffnessNPerMm(double omegaRadPerS) const {
    std::complex<double> k =
        (p_.variableFrequency ? fractionalLawNPerMm(p_.viscousLaw, omegaRadPerS)
                              : core::viscousStiffnessNPerMm(p_.viscous, omegaRadPerS)) +
        hydroBranchStiffnessNPerMm(p_.hydro, omegaRadPerS);
    if (p_.springPot.bNsAlphaPerMm > 0.0) k += springPotStiffnessNPerMm(p_.springPot, omegaRadPerS);
    return k;
}

std::complex<double> Model::equivalentStiffnessNPerMm(double omegaRadPerS,
                                                      double amplitudeMm) const {
    return rateIndependentStiffnessNPerMm(amplitudeMm) + viscousStiffnessNPerMm(omegaRadPerS);
}

}  // namespace bushing::core
