#include "field_instance.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace bushing::adams {

using core::InputError;

FieldInstance::FieldInstance(const double* par, int npar)
    : FieldInstance(core::decodeParList(par, npar)) {}

// The model runs on the par-list's numbers as they are (the model is unit-covariant):
// converting them to mm-N-s and the solver's displacements with them would change the
// library's forces in the last bit.
namespace {

std::string summaryOf(const core::ParList& p) {
    const core::ModelParameters& m = p.modelUnits.values;
    const bool rot = core::isRotational(p.direction);
    const bool mm = p.units == core::UnitSystem::MmNS;
    const std::string L = rot ? "rad" : mm ? "mm" : "m";
    const std::string F = rot ? (mm ? "N*mm" : "N*m") : "N";
    std::ostringstream o;
    o.precision(6);
    o << core::bushingTypeName(p.type) << " model";
    if (p.type == core::BushingType::Rubber) o << ", routine " << core::routineName(p.routine);
    o << ", direction " << core::directionName(p.direction) << ", units "
      << core::unitSystemName(p.units) << " (" << F << ", " << L << ", s): ";
    switch (p.type) {
        case core::BushingType::Linear:
            o << "k " << m.elastic.kNPerMm << " " << F << "/" << L << ", c " << m.viscous.cvNsPerMm
              << " " << F << " s/" << L;
            break;
        case core::BushingType::Hydro:
            o << "k_static " << m.elastic.kNPerMm << " " << F << "/" << L << ", k_bulge "
              << m.hydro.kBulgeNPerMm << " " << F << "/" << L << ", track mass "
              << m.hydro.massNs2PerMm << " " << F << " s^2/" << L << ", track damping "
              << m.hydro.dampingNsPerMm << " " << F << " s/" << L;
            break;
        default:
            if (m.elastic.kind == core::ElasticKind::Table)
                o << "elastic table of " << m.elastic.table.size() << " points"
                  << (p.splineId > 0 ? " (SPLINE/" + std::to_string(p.splineId) + ")" : "")
                  << ", Ffmax " << m.friction.ffmaxN;
            else
                o << (m.elastic.kind == core::ElasticKind::PolynomialAsymmetric ? "asymmetric, "
                                                                                : "")
                  << "K " << m.elastic.kNPerMm << " " << F << "/" << L << ", Kmax "
                  << m.elastic.kmaxNPerMm << " " << F << "/" << L << ", Ffmax "
                  << m.friction.ffmaxN;
            o << " " << F << ", friction x2 " << m.friction.x2Mm << " " << L << ", alpha "
              << m.viscousLaw.alpha << ", "
              << (m.variableFrequency
                      ? std::string("variable-frequency branch")
                      : std::to_string(m.viscous.branches.size()) + " Maxwell branches");
            break;
    }
    return o.str();
}

// Saved-state header: a tag, the format, the layout checks, then the scheme's counters.
constexpr int kStateTag = 0x42555348;  // "BUSH"
constexpr int kStateFormat = 1;
constexpr int kHeaderInts = 9;

}  // namespace

FieldInstance::FieldInstance(core::ParList decoded)
    : summary_(summaryOf(decoded)),
      splineId_(decoded.splineId),
      model_(std::move(decoded.modelUnits.values)),
      direction_(core::directionIndex(decoded.direction)),
      branches_(static_cast<int>(model_.branchCount())) {
    if (model_.branchCount() > static_cast<std::size_t>(kMaxBranches))
        throw InputError("", 0, 0, "USER(19)", "too many Maxwell branches for the solver library");
    const auto& br = model_.parameters().viscous.branches;
    for (std::size_t i = 0; i < br.size(); ++i) decayRates_[i] = br[i].kNPerMm / br[i].cNsPerMm;
    if (model_.hasHydro()) stepTolerance_ = 0.0;
    usesExtra_ = model_.hasHydro() || model_.parameters().variableFrequency;
}

// The common path's helpers are inline: the library is position-independent, where GCC
// inlines no function with external linkage.
inline const FieldInstance::State& FieldInstance::baseFor(double t) {
    // drop accepted states at or after t (the solver went back), keeping at least one
    while (ringCount_ > 1 && ring_[ringHead_].timeS >= t) {
        ringHead_ = previousSlot(ringHead_);
        --ringCount_;
    }
    return ring_[ringHead_];
}

// The coefficients of a step of length h: the cached ones when h is their step size; to
// first order about them when h is within the tolerance (kStepTolerance, the header says
// why that is exact to round-off), kept for the next step of the same size (a grid's
// rounding alternates between two sizes, and a t that crossed a power of two between two
// others: two are kept, the older replaced); else computed afresh and cached.
inline const core::StepCoefficients& FieldInstance::coefficientsFor(double h) {
    // this instance's own storage, should it be a copy
    cached_.decays = cachedDecays_.data();
    near_[0].decays = nearDecays_[0].data();
    near_[1].decays = nearDecays_[1].data();
    // chosen without a branch: on a grid the sizes come in no pattern a branch predictor
    // learns (a mispredicted branch on one call in five cost 2 ns a call); an index, not a
    // conditional, which GCC compiles to a branch
    const core::StepCoefficients* const kept3[3] = {&cached_, &near_[0], &near_[1]};
    const core::StepCoefficients* kept =
        kept3[static_cast<int>(h == near_[0].hS) + 2 * static_cast<int>(h == near_[1].hS)];
    if (h == kept->hS) [[likely]]
        return *kept;
    const double dh = h - cached_.hS;
    if (!(std::abs(dh) <= stepTolerance_ * cached_.hS)) [[unlikely]] {
        cached_ = model_.stepCoefficients(h, cachedDecays_.data());
        cached_.decays = cachedDecays_.data();
        nearReady_ = false;
        for (int k = 0; k < 2; ++k) {
            near_[k] = cached_;
            near_[k].hS = 0.0;  // none yet
            near_[k].decays = nearDecays_[k].data();
        }
        return cached_;
    }
    if (!nearReady_) [[unlikely]]
        prepareNear();
    const int k = olderNear_;
    olderNear_ = 1 - k;
    double* decays = nearDecays_[k].data();
    for (int i = 0; i < branches_; ++i)
        decays[i] = decayBases_[i] + (decayOffsets_[i] - decaySlopes_[i] * dh);
    near_[k].hS = h;
    near_[k].networkTangentNPerMm = cached_.networkTangentNPerMm + tangentSlope_ * dh;
    return near_[k];
}

// The first-order coefficients about cached_.hS: -d decay_i/dh = decay_i / tau_i,
// d tangent/dh = (sum_i k_i decay_i - tangent) / h. A decay near 1 is taken as
// 1 + (expm1 - slope dh): a slow branch's update F d + c v (1 - d) turns an ulp of d into
// c v 1.1e-16 (its c v is the largest force of the network), so its first-order decay is
// rounded once, from an exact offset, as exp rounds the decay itself; a decay below 1/2 as
// d - slope dh.
void FieldInstance::prepareNear() {
    const double h = cached_.hS;
    double kd = 0.0;
    const auto& br = model_.parameters().viscous.branches;
    for (int i = 0; i < branches_; ++i) {
        decaySlopes_[i] = cachedDecays_[i] * decayRates_[i];
        const bool nearOne = cachedDecays_[i] >= 0.5;
        decayBases_[i] = nearOne ? 1.0 : 0.0;
        decayOffsets_[i] = nearOne ? std::expm1(-h * br[i].kNPerMm / br[i].cNsPerMm)  // as exp's
                                   : cachedDecays_[i];
        kd += br[i].kNPerMm * cachedDecays_[i];
    }
    tangentSlope_ = (kd - cached_.networkTangentNPerMm) / h;
    nearReady_ = true;
}

// The step from `base` to (t, x) into `next` (base itself for a set-up pass's relaxed
// state; else another slot, which the branch forces are written to without a copy first).
inline double FieldInstance::stepFrom(const State& base, State& next, double t, double x, double v,
                                      bool dflag, double& dFdx) {
    const double h = t > base.timeS ? t - base.timeS : 0.0;
    const double baseX = base.x;
    const core::StepCoefficients* c = h > 0.0 ? &coefficientsFor(h) : nullptr;
    if (&next != &base) {
        next.friction = base.friction;
        if (usesExtra_) next.extra = base.extra;  // else stepInPlace leaves it alone
    }
    const double f = model_.stepInPlace(next.friction, base.branch.data(), next.branch.data(),
                                        next.extra, baseX, x, v, c, dflag ? &dFdx : nullptr);
    next.timeS = std::max(t, base.timeS);
    next.x = x;
    if (spline_) [[unlikely]]
        return f + splineCorrection(x, dflag, dFdx);
    return f;
}

// The SPLINE's elastic force in place of the model's own (the rest of the step is the
// model's): their difference, and the tangents' into dFdx.
double FieldInstance::splineCorrection(double x, bool dflag, double& dFdx) const {
    double ownTangent = 0.0;
    const double own = dflag ? model_.elastic().forceN(x, ownTangent) : model_.elastic().forceN(x);
    double value[3] = {}, slope[3] = {};
    int err = 0;
    spline_(x, 0.0, splineId_, 0, value, &err);
    if (dflag && err == 0) spline_(x, 0.0, splineId_, 1, slope, &err);
    if (err != 0) return std::numeric_limits<double>::quiet_NaN();  // never a silent number
    if (dflag) dFdx += slope[0] - ownTangent;
    return value[0] - own;
}

void FieldInstance::readElasticFromSpline(SplineUtility akispl) {
    if (splineId_ <= 0 || !akispl) return;
    double value[3] = {};
    int err = 0;
    akispl(0.0, 0.0, splineId_, 0, value, &err);
    if (err != 0 || !std::isfinite(value[0]))
        throw std::runtime_error("SPLINE/" + std::to_string(splineId_) +
                                 " (the elastic table's) cannot be read through c_akispl: is "
                                 "it in the dataset?");
    spline_ = akispl;
    summary_ += ", elastic force from SPLINE/" + std::to_string(splineId_) + " (c_akispl)";
}

void FieldInstance::saveOne(const StateSink& sink, const State& s) const {
    static_assert(std::is_trivially_copyable_v<State>);
    double words[kStateWords] = {};
    std::memcpy(words, &s, sizeof(State));
    sink.doubles(words, kStateWords);
}

void FieldInstance::loadOne(const StateSource& source, State& s) const {
    double words[kStateWords] = {};
    source.doubles(words, kStateWords);
    std::memcpy(&s, words, sizeof(State));
}

void FieldInstance::saveState(const StateSink& sink) const {
    const int header[kHeaderInts] = {kStateTag,  kStateFormat, kStateWords,
                                     branches_,  direction_,   initialised_ ? 1 : 0,
                                     ringCount_, ringHead_,    hasPending_ ? 1 : 0};
    sink.integers(header, kHeaderInts);
    for (int n = 0; n < ringCount_; ++n)
        saveOne(sink, ring_[(ringHead_ + kSlots - n) % kSlots]);  // newest first
    if (hasPending_) saveOne(sink, ring_[pendingSlot()]);
}

void FieldInstance::loadState(const StateSource& source) {
    int h[kHeaderInts] = {};
    source.integers(h, kHeaderInts);
    const auto bad = [](const std::string& what) {
        return InputError("", 0, 0, "RELOAD", "saved FIELD state " + what);
    };
    if (h[0] != kStateTag || h[1] != kStateFormat || h[2] != kStateWords)
        throw bad("is not one of this library's (format " + std::to_string(h[1]) + ", expected " +
                  std::to_string(kStateFormat) + ")");
    if (h[3] != branches_ || h[4] != direction_)
        throw bad("is of another par-list (" + std::to_string(h[3]) + " branches, direction " +
                  std::to_string(h[4] + 1) + "; this FIELD has " + std::to_string(branches_) +
                  ", direction " + std::to_string(direction_ + 1) + ")");
    if (h[6] < 0 || h[6] > kHistory || (h[5] == 1 && h[6] < 1))
        throw bad("has a damaged history count " + std::to_string(h[6]));
    initialised_ = h[5] == 1;
    ringCount_ = h[6];
    ringHead_ = ringCount_ > 0 ? ringCount_ - 1 : 0;
    for (int n = 0; n < ringCount_; ++n) loadOne(source, ring_[ringHead_ - n]);
    hasPending_ = h[8] == 1;
    if (hasPending_) loadOne(source, ring_[pendingSlot()]);
}

// inlined: it runs on every call
__attribute__((always_inline)) inline void FieldInstance::writeOutputs(double f, double dFdx,
                                                                       bool dflag, double* field,
                                                                       double* dfddis,
                                                                       double* dfdvel) const {
    for (int i = 0; i < 6; ++i) field[i] = 0.0;
    field[direction_] = -f;
    if (dflag) {
        // unrolled, one matrix at a time: as plain loops GCC clears them with rep stos,
        // whose start-up cost more than the stores (half of this function's samples in the
        // profile), and in one loop with a scalar store per entry (the two could overlap)
#pragma GCC unroll 36
        for (int i = 0; i < 36; ++i) dfddis[i] = 0.0;
#pragma GCC unroll 36
        for (int i = 0; i < 36; ++i) dfdvel[i] = 0.0;
        dfddis[direction_ * 6 + direction_] = -dFdx;
        dfdvel[direction_ * 6 + direction_] = -model_.parameters().viscous.cvNsPerMm;
    }
}

void FieldInstance::evaluate(double t, const double* disp, const double* velo, bool dflag,
                             int iflag, double* field, double* dfddis, double* dfdvel) {
    const double x = disp[direction_], v = velo[direction_];
    double dFdx = 0.0;
    if (iflag != 0) {
        // a set-up or dependency pass: computed into the scratch state, stored nowhere;
        // before the first evaluation from the relaxed state at x
        const State* base = &scratch_;
        if (initialised_) {
            // the newest accepted state earlier than t (or the oldest kept one)
            int idx = ringHead_;
            for (int n = ringCount_; n > 1 && ring_[idx].timeS >= t; --n) idx = previousSlot(idx);
            base = &ring_[idx];
        } else {
            scratch_.timeS = t;
            scratch_.x = x;
            model_.relaxAt(x, scratch_.friction, scratch_.branch.data(), scratch_.extra);
        }
        const double f = stepFrom(*base, scratch_, t, x, v, dflag, dFdx);
        writeOutputs(f, dFdx, dflag, field, dfddis, dfdvel);
        return;
    }
    if (!initialised_) {
        State& s = ring_[0];
        s.timeS = t;
        s.x = x;
        model_.relaxAt(x, s.friction, s.branch.data(), s.extra);
        ringHead_ = 0;
        ringCount_ = 1;
        hasPending_ = false;
        initialised_ = true;
    }
    if (hasPending_) {
        const State& pending = ring_[pendingSlot()];
        if (pending.timeS < t) {
            // the solver moved past the pending state: accept it
            if (pending.timeS > ring_[ringHead_].timeS) {
                ringHead_ = pendingSlot();
                ringCount_ = std::min(ringCount_ + 1, kHistory);
            } else if (pending.timeS == ring_[ringHead_].timeS) {
                ring_[ringHead_] = pending;  // a re-evaluation at the accepted time (rare)
            }
        }
        hasPending_ = false;
    }
    // from the newest accepted state earlier than t (or the oldest kept one) into the
    // pending slot after it
    const State& base = baseFor(t);
    const double f = stepFrom(base, ring_[pendingSlot()], t, x, v, dflag, dFdx);
    hasPending_ = true;
    writeOutputs(f, dFdx, dflag, field, dfddis, dfdvel);
}

}  // namespace bushing::adams
