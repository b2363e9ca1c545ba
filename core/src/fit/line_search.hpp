#pragma once
// One-dimensional minimisation for the fits' inner searches (an exponent alpha, a friction
// x2 on a log scale): a grid, then golden-section refinement around its best point.
#include <algorithm>
#include <cmath>

namespace bushing::core::detail {

// The argument in [lo, hi] that minimises f: f at lo + (hi - lo) i / steps for i = first ..
// steps, then golden-section search (`iterations` steps) over one grid step either side of
// the best grid point, kept within [floor, hi]; the better of the refined point and the grid
// point. Non-finite values of f count as worse than any finite one.
template <class F>
double minimiseOnGrid(F&& f, double lo, double hi, int steps, int first, double floor,
                      int iterations) {
    const double step = (hi - lo) / steps;
    double best = lo + step * first, bestValue = HUGE_VAL;
    for (int i = first; i <= steps; ++i) {
        const double x = lo + step * i;
        const double v = f(x);
        if (v < bestValue) bestValue = v, best = x;
    }
    double a = std::max(floor, best - step), b = std::min(hi, best + step);
    for (int it = 0; it < iterations; ++it) {
        const double m1 = a + 0.382 * (b - a), m2 = a + 0.618 * (b - a);
        if (f(m1) < f(m2))
            b = m2;
        else
            a = m1;
    }
    const double refined = 0.5 * (a + b);
    return f(refined) < bestValue ? refined : best;
}

}  // namespace bushing::core::detail
