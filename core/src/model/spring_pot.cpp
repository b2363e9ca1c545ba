#include "bushing/core/model/spring_pot.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/core/support/units.hpp"

namespace bushing::core {

std::complex<double> springPotStiffnessNPerMm(const SpringPotParameters& p, double omegaRadPerS) {
    // eq 2.3-2.4: (i w)^alpha = w^alpha * exp(i pi alpha / 2)
    return p.bNsAlphaPerMm * std::pow(omegaRadPerS, p.alpha) * std::polar(1.0, p.alpha * kPi / 2.0);
}

GrunwaldLetnikov::GrunwaldLetnikov(const SpringPotParameters& p, double stepS, std::size_t memory)
    : p_(p), scale_(p.bNsAlphaPerMm * std::pow(stepS, -p.alpha)) {
    const std::size_t L = std::max<std::size_t>(memory, 1);
    w_.resize(L + 1);
    w_[0] = 1.0;
    for (std::size_t j = 1; j <= L; ++j)
        w_[j] = w_[j - 1] * (1.0 - (1.0 + p.alpha) / static_cast<double>(j));
    hist_.assign(L + 1, 0.0);
}

double GrunwaldLetnikov::step(double xMm) {
    const std::size_t n = hist_.size();
    head_ = (head_ + n - 1) % n;  // newest sample at head_
    hist_[head_] = xMm;
    count_ = std::min(count_ + 1, n);
    double s = 0.0;
    for (std::size_t j = 0; j < count_; ++j) s += w_[j] * hist_[(head_ + j) % n];
    return scale_ * s;
}

double GrunwaldLetnikov::memoryTailWeight() const {
    // sum_{j>=0} w_j = (1 - 1)^alpha = 0 and w_j < 0 for j >= 1, so
    // sum_{j>L} |w_j| = sum_{j=0}^{L} w_j.
    double s = 0.0;
    for (double w : w_) s += w;
    return std::max(s, 0.0);
}

}  // namespace bushing::core
