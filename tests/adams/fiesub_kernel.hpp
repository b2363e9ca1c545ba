#pragma once
// The minimal kernel one FIESUB call is measured against (issue 15), and the step patterns
// of the calls. The kernel is the arithmetic of one call for a rubber direction written out
// flat (core/src/model/model.cpp, elastic.cpp, berg_friction.cpp):
//   F = F_e(x) + F_f(x, reference) + sum_i F_i + cv v,   F_i = F_i e^{-h/tau_i} + c_i v (1 -
//   e^{-h/tau_i}) dF/dx = F_e'(x) + F_f'(x) + sum_i c_i (1 - e^{-h/tau_i}) / h,   dF/dv = cv
// with what any solver library needs and nothing more: one accepted state and one pending
// state (corrector calls recompute from the accepted one), the decay factors recomputed
// only when the step size changes, the field and both 6x6 partials written on every call.
// It takes the parameters the core decodes from the par-list (decodeParList), so that its
// forces equal the library's to round-off (fiesub_kernel_test.cpp) and the benchmark
// (tests/bench/fiesub_bench.cpp) compares the library with the same arithmetic.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/model.hpp"

namespace bushing::core::test {

class FiesubKernel {
  public:
    static constexpr std::size_t kMaxBranches = 64;

    // `p`: a rubber direction's model in the par-list's units (no fluid branch, no
    // variable-frequency branch, no spring-pot: what the kernel computes); `direction`:
    // the component 0 .. 5 of the FIESUB arrays it writes, as the library's FIELD does.
    explicit FiesubKernel(const ModelParameters& p, int direction = 0) : direction_(direction) {
        if (p.hydro.kBulgeNPerMm > 0.0 || p.variableFrequency || p.springPot.bNsAlphaPerMm > 0.0 ||
            p.viscous.branches.size() > kMaxBranches)
            throw std::invalid_argument(
                "FiesubKernel: rubber directions with a Maxwell network only");
        const ElasticParameters& e = p.elastic;
        k_ = e.kNPerMm;
        x1_ = e.x1Mm;
        x2_ = e.x2Mm;
        c1_ = std::max(e.c1NPerMm3, 0.0);
        c2_ = std::max(e.c2NPerMm3, 0.0);
        kmax_ = e.kmaxNPerMm;
        capStart_ = ElasticCurve(e).capStartMm();  // the core's root of g'(u) = Kmax
        capForce_ = std::isfinite(capStart_) ? g(capStart_) : 0.0;
        ffmax_ = p.friction.ffmaxN;
        fx2_ = p.friction.x2Mm;
        n_ = p.viscous.branches.size();
        for (std::size_t i = 0; i < n_; ++i) {
            bk_[i] = p.viscous.branches[i].kNPerMm;
            bc_[i] = p.viscous.branches[i].cNsPerMm;
        }
        cv_ = p.viscous.cvNsPerMm;
    }

    // One call at time t with displacement x and velocity v in the kernel's direction:
    // field (6), dfddis and dfdvel (6x6) written as the library writes them.
    // A call later than the pending state accepts it; the first call starts relaxed at x.
    void call(double tS, double xMm, double vMmPerS, double* field, double* dfddis,
              double* dfdvel) {
        if (!started_) {
            State& s = states_[0];
            s = State{};
            s.tS = tS;
            s.xMm = s.xsMm = xMm;
            accepted_ = 0;
            started_ = true;
        } else if (hasPending_ && states_[1 - accepted_].tS < tS) {
            accepted_ = 1 - accepted_;
        }
        const State& a = states_[accepted_];
        State& n = states_[1 - accepted_];
        const double h = tS > a.tS ? tS - a.tS : 0.0;
        const double dx = xMm - a.xMm;
        // Maxwell branches
        double fv = 0.0, kv = 0.0;
        if (h > 0.0) {
            if (h != cachedH_) {
                double sum = 0.0;
                for (std::size_t i = 0; i < n_; ++i) {
                    decay_[i] = std::exp(-h * bk_[i] / bc_[i]);
                    sum += bc_[i] * (1.0 - decay_[i]);
                }
                networkTangent_ = sum / h;
                cachedH_ = h;
            }
            const double v = dx / h;
            for (std::size_t i = 0; i < n_; ++i) {
                n.branch[i] = a.branch[i] * decay_[i] + bc_[i] * v * (1.0 - decay_[i]);
                fv += n.branch[i];
            }
            kv = networkTangent_;
        } else {
            for (std::size_t i = 0; i < n_; ++i) {
                n.branch[i] = a.branch[i] + bk_[i] * dx;  // an instantaneous move
                fv += n.branch[i];
                kv += bk_[i];
            }
        }
        // Berg step: a reversal makes the last sample the reference (eqs 4.1-4.3)
        n.xsMm = a.xsMm;
        n.ffsN = a.ffsN;
        n.direction = a.direction;
        if (dx != 0.0) {
            const int dir = dx > 0.0 ? 1 : -1;
            if (n.direction != 0 && dir != n.direction) {
                n.xsMm = a.xMm;
                n.ffsN = a.lastFrictionN;
            }
            n.direction = dir;
        }
        double ff = 0.0, ft = 0.0;
        if (ffmax_ > 0.0) {
            const double alpha = std::clamp(n.ffsN / ffmax_, -1.0, 1.0);
            const double d = xMm - n.xsMm;
            if (d >= 0.0) {
                const double r = fx2_ * (1.0 - alpha);
                ff = d == 0.0 ? n.ffsN : n.ffsN + d / (r + d) * (ffmax_ - n.ffsN);
                ft = r / ((r + d) * (r + d)) * (ffmax_ - n.ffsN);
            } else {
                const double r = fx2_ * (1.0 + alpha);
                ff = n.ffsN + d / (r - d) * (ffmax_ + n.ffsN);
                ft = r / ((r - d) * (r - d)) * (ffmax_ + n.ffsN);
            }
        }
        n.lastFrictionN = ff;
        // elastic cubic with the Kmax cap
        const double u = std::abs(xMm);
        double ge, et;
        if (u < capStart_) {
            const double p = u > x1_ ? u - x1_ : 0.0, q = u > x2_ ? u - x2_ : 0.0;
            ge = k_ * u + c1_ * p * p * p + c2_ * q * q * q;
            et = k_ + 3.0 * c1_ * p * p + 3.0 * c2_ * q * q;
        } else {
            ge = capForce_ + kmax_ * (u - capStart_);
            et = kmax_;
        }
        const double fe = xMm < 0.0 ? -ge : ge;
        n.tS = std::max(tS, a.tS);
        n.xMm = xMm;
        hasPending_ = true;
        const double force = fe + ff + fv + cv_ * vMmPerS;
        for (int i = 0; i < 6; ++i) field[i] = 0.0;
            // vector stores, not rep stos (as the library writes them)
#pragma GCC unroll 36
        for (int i = 0; i < 36; ++i) dfddis[i] = 0.0;
#pragma GCC unroll 36
        for (int i = 0; i < 36; ++i) dfdvel[i] = 0.0;
        field[direction_] = -force;
        dfddis[direction_ * 6 + direction_] = -(et + ft + kv);
        dfdvel[direction_ * 6 + direction_] = -cv_;
    }

  private:
    double g(double u) const {
        const double p = u > x1_ ? u - x1_ : 0.0, q = u > x2_ ? u - x2_ : 0.0;
        return k_ * u + c1_ * p * p * p + c2_ * q * q * q;
    }

    struct State {
        double tS = 0.0, xMm = 0.0;
        double xsMm = 0.0, ffsN = 0.0, lastFrictionN = 0.0;  // friction reference, last force
        int direction = 0;
        std::array<double, kMaxBranches> branch{};
    };
    int direction_;
    State states_[2];
    int accepted_ = 0;
    bool started_ = false, hasPending_ = false;
    double cachedH_ = -1.0, networkTangent_ = 0.0;
    std::array<double, kMaxBranches> decay_{};

    double k_, x1_, x2_, c1_, c2_, kmax_, capStart_, capForce_;
    double ffmax_, fx2_;
    std::size_t n_;
    std::array<double, kMaxBranches> bk_{}, bc_{};
    double cv_;
};

// How a solver calls, on a 15 Hz, 0.5 mm sine in x (precomputed, so that a benchmark times
// the calls and not the sine):
//  - Fixed: one call per step of `fixedStepS` (1 ms unless given);
//  - Correctors: three calls per step at the step's time, the first two with trial
//    displacements off the solution, the step size changing every step (0.1 .. 1.7 ms);
//  - NewSizeEveryCall: one call per step, a new step size on every call (0.1 .. 1.7 ms).
// The partials are asked for on every call.
enum class FiesubSteps { Fixed, Correctors, NewSizeEveryCall };
struct FiesubCall {
    double dtS;  // time since the previous call (0: another call of the same step)
    double xMm, vMmPerS;
};
inline std::vector<FiesubCall> fiesubCallPattern(FiesubSteps steps, int count,
                                                 double fixedStepS = 1e-3) {
    std::vector<FiesubCall> calls;
    calls.reserve(static_cast<std::size_t>(count));
    double t = 0.0;
    for (int k = 0; k < count; ++k) {
        double dt = 0.0, trial = 0.0;
        switch (steps) {
            case FiesubSteps::Fixed:
                dt = fixedStepS;
                break;
            case FiesubSteps::Correctors:
                dt = k % 3 == 0 ? 1e-4 * (1.0 + (k / 3) % 17) : 0.0;
                trial = 1e-4 * (2 - k % 3);
                break;
            case FiesubSteps::NewSizeEveryCall:
                dt = 1e-4 * (1.0 + k % 17);
                break;
        }
        t += dt;
        calls.push_back({dt, 0.5 * std::sin(94.2 * t) + trial, 47.1 * std::cos(94.2 * t)});
    }
    return calls;
}

}  // namespace bushing::core::test
