#pragma once
// One FIELD's state as the Adams FIESUB library keeps it (solver-independent; the library
// and the tests that drive it without dlopen link it as bushing_field).
//
// State scheme. The solver calls many times per step with trial values and may step
// back. The instance keeps the states it knows to be accepted (a ring of the last
// kHistory) and one pending state, the result of the latest call:
//  - a call at time t later than the pending state's time accepts the pending state
//    (the solver has moved past it) and computes a new pending state from it;
//  - a call at a time at or before the pending time discards it and recomputes from the
//    newest accepted state earlier than t; accepted states at or after t are dropped
//    (the solver went back), so a rejected step retried smaller starts from the right
//    state;
//  - calls with iflag != 0 (set-up and dependency passes) compute from that state but
//    never store anything; before the first iflag = 0 call they compute from a relaxed
//    state at their own displacement, and the state is still not initialised.
// Limit: the solver can go back at most kHistory accepted steps; beyond that the oldest
// kept state is used. The first iflag = 0 call initialises a relaxed, virgin state at its
// own time and displacement (core::Model::relaxAt: a preload held from the first call gives
// the static force).
#include <array>
#include <string>

#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/model.hpp"

namespace bushing::adams {

class FieldInstance {
  public:
    static constexpr int kMaxBranches = 41;
    static constexpr int kHistory = 16;

    // The step coefficients are keyed on the step size to a relative tolerance. A host on
    // a grid t0 + k h hands over steps that differ in their last bits (t = 1000 s + k 1e-3 s:
    // two sizes 1.1e-10 apart, mixed), and recomputing every exponential for those doubles
    // the cost of a call. A step h = h_c + dh within kStepTolerance of the cached size h_c
    // takes each branch decay d = exp(-h/tau) to first order about the cached one,
    //   d(h) = d(h_c) (1 - dh/tau) + r,   |r| <= d(h_c) (dh/tau)^2 / 2,
    // the network tangent likewise, and its own h in the velocity dx/h. The force's
    // sensitivity to the decay is dF_i/dd = F_i - c_i v, so a step errs by
    // (F_i - c_i v) r <= (|F_i| x + k_i |dx|) x d 1e-14 / 2 (x = h/tau, |dh| <= 1e-7 h),
    // at most 3e-15 of the branch's force (x^2 e^-x <= 0.54) and of its spring's force
    // change, and a slow branch's (x << 1) builds up over 1/x steps to x of that: far below
    // 1e-12 of peak. The decay itself is rounded once, from an exact offset (expm1 for a
    // decay near 1), as exp rounds it: a slow branch's c v is the largest force of the
    // network (5e5 N at tau = 1600 s in the default design), and an ulp of its decay would
    // otherwise add up (tests/adams/fiesub_time_grid_test.cpp: 1.7e-16 of peak from fresh
    // coefficients over 2e5 steps, on the grid and across the tolerance; sharing the decays
    // as they are gives 3.5e-12 on the grid). A grid's steps differ by up to 2 ulp(t) <=
    // 4.4e-16 t, so 1e-7 covers t up to 2.3e8 h (63 hours at h = 1 ms, 2300 s at 10 us); a
    // step further off is computed afresh. A hydro-bushing's fluid-column matrices are
    // keyed exactly (tolerance 0).
    static constexpr double kStepTolerance = 1e-7;

    // Throws InputError for a bad par-list.
    FieldInstance(const double* par, int npar);

    // FIESUB: disp, velo are the 6 components of I relative to J in J's axes (model
    // units); field receives the 6 forces/torques on I (restoring: -F); dfddis/dfdvel
    // are 6x6 column-major (d field_i / d disp_j at [j*6+i]), filled when dflag.
    void evaluate(double timeS, const double* disp, const double* velo, bool dflag, int iflag,
                  double* field, double* dfddis, double* dfdvel);

    // SAVE / RELOAD: the whole state (accepted ring, pending state, flags) through a sink
    // and a source of integers and doubles (the Adams serialisation utilities), bit for
    // bit. loadState throws InputError when the saved state is not one of this par-list's
    // (format, branch count or direction differ); the instance is then unchanged.
    struct StateSink {
        void (*integers)(const int* data, int count);
        void (*doubles)(const double* data, int count);
    };
    struct StateSource {
        void (*integers)(int* data, int count);
        void (*doubles)(double* data, int count);
    };
    void saveState(const StateSink& sink) const;
    void loadState(const StateSource& source);

    // A table curve's SPLINE (par-list layout 2, USER(22)): from this call on the elastic
    // force and its tangent are SPLINE/splineId()'s, read through the Adams spline utility
    // (c_akispl's signature) at each evaluation, in place of the library's own interpolation
    // of the par-list's points (the designer's). Throws std::runtime_error when the utility
    // reports an error for the SPLINE; does nothing when the par-list names none. An error
    // at a later evaluation gives NaN outputs.
    using SplineUtility = void (*)(double xval, double zval, int id, int iord, double* array,
                                   int* errflg);
    void readElasticFromSpline(SplineUtility akispl);
    int splineId() const { return splineId_; }
    bool readsSpline() const { return spline_ != nullptr; }

    // One line of what the par-list decoded to: model, routine, direction, units and the
    // key numbers in the par-list's units (the library's first-call report).
    const std::string& summary() const { return summary_; }

    // 0 .. 5 (x .. rz): the one component of disp, velo and field it reads and writes.
    int direction() const { return direction_; }
    // The model the instance runs, in the par-list's unit system (see
    // core::ModelUnitParameters): the solver's displacements go in as they are.
    const core::ModelParameters& modelUnitParameters() const { return model_.parameters(); }

  private:
    // the par-list is decoded (and realised) once
    explicit FieldInstance(core::ParList decoded);

    struct State {
        double timeS = 0.0;
        double x = 0.0;
        core::BergState friction;
        core::ExtraState extra;
        std::array<double, kMaxBranches> branch{};
    };
    // The accepted states and the pending one share one ring: the pending state is the
    // slot after the newest accepted one, so that accepting it moves an index and copies
    // nothing.
    static constexpr int kSlots = kHistory + 1;
    static int nextSlot(int i) { return i + 1 == kSlots ? 0 : i + 1; }  // (no division)
    static int previousSlot(int i) { return i == 0 ? kSlots - 1 : i - 1; }
    int pendingSlot() const { return nextSlot(ringHead_); }
    const State& baseFor(double t);
    void writeOutputs(double f, double dFdx, bool dflag, double* field, double* dfddis,
                      double* dfdvel) const;
    const core::StepCoefficients& coefficientsFor(double h);
    double stepFrom(const State& base, State& next, double t, double x, double v, bool dflag,
                    double& dFdx);
    double splineCorrection(double x, bool dflag, double& dFdx) const;

    static constexpr int kStateWords = static_cast<int>((sizeof(State) + 7) / 8);
    void saveOne(const StateSink& sink, const State& s) const;
    void loadOne(const StateSource& source, State& s) const;

    std::string summary_;
    int splineId_ = 0;
    SplineUtility spline_ = nullptr;
    core::Model model_;
    int direction_;
    int branches_;
    bool initialised_ = false;
    std::array<State, kSlots> ring_{};
    int ringCount_ = 0;  // number of accepted states kept (at most kHistory)
    int ringHead_ = 0;   // index of the newest
    bool hasPending_ = false;
    State scratch_{};  // the state of a call that stores nothing (iflag != 0)
    // the coefficients computed at the step size cached_.hS (decays in cachedDecays_), the
    // decays' slopes -d decay/dh = decay / tau there and the network tangent's
    core::StepCoefficients cached_{};
    std::array<double, kMaxBranches> cachedDecays_{};
    std::array<double, kMaxBranches> decaySlopes_{};
    // decay_i = base_i + offset_i at the cached size: (1, expm1) near 1, else (0, decay)
    std::array<double, kMaxBranches> decayBases_{}, decayOffsets_{};
    double tangentSlope_ = 0.0;
    // whether the slopes and offsets above belong to cached_: made on the first step near a
    // newly computed size only (a solver that changes its step every step never pays their
    // expm1s; a grid pays them once)
    bool nearReady_ = false;
    void prepareNear();
    // what the last two step sizes near cached_.hS are handed (decays in nearDecays_; hS 0:
    // none), and the one a third replaces
    std::array<core::StepCoefficients, 2> near_{};
    std::array<std::array<double, kMaxBranches>, 2> nearDecays_{};
    int olderNear_ = 0;
    std::array<double, kMaxBranches> decayRates_{};  // 1/tau_i = k_i/c_i [1/s]
    double stepTolerance_ = kStepTolerance;          // 0 for a hydro-bushing
    // the model keeps a fluid column or a frequency estimate (State::extra): else a step
    // does not copy it
    bool usesExtra_ = false;
};

}  // namespace bushing::adams
