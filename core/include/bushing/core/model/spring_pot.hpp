#pragma once
// Fractional spring-pot F = b * D^alpha x (thesis §2.5.3, eqs 2.2-2.4).
// Frequency domain: K(w) = b*(i*w)^alpha.
// Time domain: Grunwald-Letnikov sum on a uniform step h (eq 2.2),
//   D^alpha x_n ~ h^-alpha * sum_{j=0}^{n} w_j x_{n-j},  w_0 = 1, w_j = w_{j-1}*(1 - (1+alpha)/j)
// (w_j = Gamma(j-alpha)/(Gamma(-alpha)*Gamma(j+1))).
// Memory truncation ("short memory principle"): only the last L samples are kept. For
// bounded |x| <= X the truncation error is at most b*h^-alpha*X*sum_{j>L}|w_j|. For large j,
// |w_j| ~ alpha*j^(-1-alpha)/Gamma(1-alpha), so sum_{j>L}|w_j| ~ L^-alpha / Gamma(1-alpha);
// memoryTailWeight() returns that sum exactly so the error bound can be reported.
#include <complex>
#include <cstddef>
#include <vector>

namespace bushing::core {

struct SpringPotParameters {
    double bNsAlphaPerMm = 0.0;  // b [N*s^alpha/mm], 0 disables the element
    double alpha = 0.5;          // order, 0 < alpha < 1
};

std::complex<double> springPotStiffnessNPerMm(const SpringPotParameters& p, double omegaRadPerS);

class GrunwaldLetnikov {
  public:
    // memory: number of past samples kept (>= 1).
    GrunwaldLetnikov(const SpringPotParameters& p, double stepS, std::size_t memory);
    // Pushes x_n and returns F_n = b * D^alpha x at t_n.
    double step(double xMm);
    // sum_{j > memory} |w_j|: the truncated weight (error bound per unit displacement).
    double memoryTailWeight() const;

  private:
    SpringPotParameters p_;
    double scale_;              // b * h^-alpha
    std::vector<double> w_;     // w_0..w_{L}
    std::vector<double> hist_;  // ring buffer of the last L+1 samples
    std::size_t head_ = 0;
    std::size_t count_ = 0;
};

}  // namespace bushing::core
