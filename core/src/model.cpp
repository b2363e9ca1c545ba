#include "bushing/core/model.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/core/units.hpp"

namespace bushing::core {

Model::Model(ModelParameters p) : p_(std::move(p)), elastic_(p_.elastic) {}

ModelState Model::initialState(double t0S) const {
    ModelState s;
    s.branchForceN.assign(p_.viscous.branches.size(), 0.0);
    s.timeS = t0S;
    return s;
}

void Model::computeDecays(double hS, double* decays) const {
    const auto& br = p_.viscous.branches;
    for (std::size_t i = 0; i < br.size(); ++i)
        decays[i] = std::exp(-hS * br[i].kNPerMm / br[i].cNsPerMm);
}

double Model::stepInPlace(BergState& friction, double* branchForceN, double* hydroState, double hS,
                          double xPrevMm, double xMm, double velocityMmPerS, const double* decays,
                          const HydroStep* hydro, double* dFdx) const {
    const double dx = xMm - xPrevMm;
    double fv = 0.0, kv = 0.0;
    const auto& br = p_.viscous.branches;
    if (hS > 0.0) {
        const double v = dx / hS;
        for (std::size_t i = 0; i < br.size(); ++i) {
            branchForceN[i] = maxwellUpdate(branchForceN[i], decays[i], br[i].cNsPerMm, v);
            fv += branchForceN[i];
            kv += br[i].cNsPerMm * (1.0 - decays[i]);
        }
        kv /= hS;
    } else {
        // instantaneous move: every branch spring takes it (limit h -> 0)
        for (std::size_t i = 0; i < br.size(); ++i) {
            branchForceN[i] += br[i].kNPerMm * dx;
            fv += branchForceN[i];
            kv += br[i].kNPerMm;
        }
    }
    double fh = 0.0;
    if (hasHydro()) {
        const double kb = p_.hydro.kBulgeNPerMm;
        if (hS > 0.0 && hydro) {
            const double v = dx / hS, y = hydroState[0], yd = hydroState[1];
            hydroState[0] =
                hydro->phi[0] * y + hydro->phi[1] * yd + hydro->g0[0] * xPrevMm + hydro->g1[0] * v;
            hydroState[1] =
                hydro->phi[2] * y + hydro->phi[3] * yd + hydro->g0[1] * xPrevMm + hydro->g1[1] * v;
            kv += kb * (1.0 - hydro->g1[0] / hS);
        } else {
            kv += kb;  // the column does not move in an instant
        }
        fh = kb * (xMm - hydroState[0]);
    }
    if (p_.variableFrequency) {
        // hydroState[2..4]: frequency estimate, previous velocity, the branch force
        double& w = hydroState[2];
        if (!(w > 0.0)) w = hzToRadPerS(p_.vfInitialFrequencyHz);
        w = estimateFrequencyRadPerS(xPrevMm, hydroState[3], xMm, velocityMmPerS, w,
                                     hzToRadPerS(p_.realization.fLowHz),
                                     hzToRadPerS(p_.realization.fHighHz));
        const MaxwellBranch b = maxwellMatchingLaw(p_.viscousLaw, w);
        double& fb = hydroState[4];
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
        hydroState[3] = velocityMmPerS;
        fv += fb;
    }
    const double ff = bergStep(p_.friction, friction, xMm);
    if (dFdx)
        *dFdx = elastic_.tangentNPerMm(xMm) +
                bergTangentNPerMm(p_.friction, friction.xsMm, friction.ffsN, xMm) + kv;
    return elastic_.forceN(xMm) + ff + fv + fh + p_.viscous.cvNsPerMm * velocityMmPerS;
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
    if (h > 0.0) computeDecays(h, d);
    HydroStep hs{};
    if (h > 0.0 && hasHydro()) hs = hydroStep(h);
    const double f = stepInPlace(s.friction, s.branchForceN.data(), s.extra, h, s.xMm, xMm,
                                 velocityMmPerS, d, &hs, nullptr);
    s.timeS = tS > s.timeS ? tS : s.timeS;
    s.xMm = xMm;
    return f;
}

std::complex<double> Model::rateIndependentStiffnessNPerMm(double amplitudeMm) const {
    return elasticFirstHarmonicNPerMm(elastic_, amplitudeMm) +
           bergFirstHarmonicNPerMm(p_.friction, amplitudeMm);
}

double estimateFrequencyRadPerS(double x1, double v1, double x2, double v2, double previous,
                                double wMin, double wMax) {
    const double dx2 = x1 * x1 - x2 * x2;
    const double scale = std::max(x1 * x1, x2 * x2);
    if (!(std::abs(dx2) > 1e-3 * scale) || !(scale > 0.0)) return previous;
    const double w2 = (v2 * v2 - v1 * v1) / dx2;
    if (!(w2 > 0.0) || !std::isfinite(w2)) return previous;
    const double w = std::sqrt(w2);
    return w >= wMin && w <= wMax ? w : previous;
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
