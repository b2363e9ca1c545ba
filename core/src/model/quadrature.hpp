#pragma once
// Gauss-Legendre quadrature (internal).
#include <array>
#include <cmath>

#include "bushing/core/support/units.hpp"

namespace bushing::core::detail {

// P_N(z) and its derivative, by the three-term recurrence.
inline void legendre(int n, double z, double& p, double& dp) {
    double p0 = 1.0, p1 = z;
    for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    p = p1;
    dp = n * (z * p1 - p0) / (z * z - 1.0);
}

template <int N>
struct GaussLegendre {
    std::array<double, N> x{};
    std::array<double, N> w{};
    GaussLegendre() {
        for (int i = 0; i < N; ++i) {
            // Newton on P_N from Tricomi's estimate of the i-th root
            double z = std::cos(kPi * (i + 0.75) / (N + 0.5)), p = 0.0, dp = 1.0;
            for (int it = 0; it < 100; ++it) {
                legendre(N, z, p, dp);
                const double dz = p / dp;
                z -= dz;
                if (std::abs(dz) < 1e-16) break;
            }
            legendre(N, z, p, dp);  // the derivative at the converged node, for the weight
            x[i] = z;
            w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        }
    }
    // Integral of f over [a, b].
    template <class F>
    double integrate(F&& f, double a, double b) const {
        const double m = 0.5 * (a + b), h = 0.5 * (b - a);
        double s = 0.0;
        for (int i = 0; i < N; ++i) s += w[i] * f(m + h * x[i]);
        return s * h;
    }
};

inline const GaussLegendre<24>& gauss24() {
    static const GaussLegendre<24> g;
    return g;
}

}  // namespace bushing::core::detail
