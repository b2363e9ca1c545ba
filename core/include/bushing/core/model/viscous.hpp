#pragma once
// Frequency-dependent viscous network: N Maxwell branches (spring k_i in series with a
// damper c_i) in parallel with a damper cv (thesis §4.1.3; N = 2 with cv is the
// Dzierzek-style element of eqs 4.6-4.8).
//   K_v(w) = sum_i k_i * i*w*tau_i / (1 + i*w*tau_i) + i*w*cv,    tau_i = c_i / k_i
#include <complex>
#include <vector>

namespace bushing::core {

struct MaxwellBranch {
    double kNPerMm = 0.0;   // branch spring, >= 0
    double cNsPerMm = 0.0;  // branch damper, > 0
    double tauS() const { return cNsPerMm / kNPerMm; }
};

struct ViscousNetwork {
    std::vector<MaxwellBranch> branches;
    double cvNsPerMm = 0.0;  // parallel damper, >= 0
};

std::complex<double> viscousStiffnessNPerMm(const ViscousNetwork& n, double omegaRadPerS);

// The fractional law the network realises: K_v(w) = b * (i*w)^alpha.
struct FractionalLaw {
    double alpha = 0.3;          // order, 0 < alpha <= 1
    double bNsAlphaPerMm = 0.0;  // b [N*s^alpha/mm], >= 0
};
std::complex<double> fractionalLawNPerMm(const FractionalLaw& law, double omegaRadPerS);
// The law through a complex target at w: alpha = 2*arg(T)/pi, b = |T| / w^alpha.
FractionalLaw fractionalLawThrough(std::complex<double> targetNPerMm, double omegaRadPerS);

// How a fractional law is realised as Maxwell branches. Relaxation times are
// log-spaced from 1/(2*pi*fHigh*tauMargin) to tauMargin/(2*pi*fLow); the weights are
// non-negative least squares on the relative complex error at log-spaced frequencies
// in [fLow, fHigh], with the anchor frequency matched exactly.
struct RealizationSpec {
    double fLowHz = 0.01;      // lower band edge (default f_qs / 3)
    double fHighHz = 450.0;    // upper band edge (default 30 * f_cal)
    double anchorHz = 15.0;    // matched exactly (f_cal)
    int branchCount = 16;      // number of Maxwell branches
    double tauMargin = 100.0;  // relaxation times reach this factor beyond each band edge
};

// Default band and branch count for a calibration pair: [f_qs/3, 30*f_cal], anchor
// f_cal, 16 branches, relaxation times reaching two decades beyond each band edge.
// Measured (tests/core/model/viscous_test.cpp, Realisation): worst deviation from the law over
// the band 0.43 % for any 0 < alpha <= 1 on the default band. One decade of margin is
// not enough for small alpha (7.5 % at alpha = 0.02): the flat relaxation spectrum of a
// nearly elastic law must continue well beyond the band, or the last branch's loss shows.
RealizationSpec defaultRealization(double qsFrequencyHz, double calFrequencyHz);

// Deterministic: the same law and spec give bit-identical branches (the Adams library
// rebuilds the network from (alpha, b, spec) with this function).
ViscousNetwork realizeFractionalLaw(const FractionalLaw& law, const RealizationSpec& spec);

// realizeFractionalLaw for many laws on one spec (the exact calibration's fixed-point passes),
// reusing what does not change between them: the relaxation times, the fitting frequencies
// and the law-independent part of the design matrix, and the last fit's set of non-zero
// branches as the start of the next (nearby laws keep it, so a pass is one solve instead of
// one per branch). The networks are those of realizeFractionalLaw, bit for bit (the final
// weights are the least-squares solution on that set either way;
// tests/core/model/viscous_test.cpp). A value to use within one thread (one per calibration), not
// shared.
class FractionalLawRealizer {
  public:
    explicit FractionalLawRealizer(const RealizationSpec& spec);
    ViscousNetwork realize(const FractionalLaw& law);

  private:
    RealizationSpec spec_;
    int branches_ = 0;                  // Maxwell branches; column `branches_` is the damper
    std::vector<double> tauS_;          // relaxation time of each branch
    double tauCvS_ = 0.0;               // the damper column is i*w*tauCv
    std::vector<double> omegaRadPerS_;  // fitting frequencies, the anchor last
    std::vector<double> columns_;       // unscaled design matrix, column-major: row 2r (2r+1) is
                                        // the real (imaginary) part at omega_r
    std::vector<bool> lastPassive_;     // the last fit's non-zero weights (empty before the first)
};

// Exact update of one Maxwell branch over a step of length h with displacement linear
// in time (velocity v): F1 = F0*e^{-h/tau} + c*v*(1 - e^{-h/tau}). Stable at any step.
inline double maxwellUpdate(double forceN, double decay, double cNsPerMm, double velocityMmPerS) {
    return forceN * decay + cNsPerMm * velocityMmPerS * (1.0 - decay);
}

}  // namespace bushing::core
