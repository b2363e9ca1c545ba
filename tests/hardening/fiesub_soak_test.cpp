// FIESUB soak: libbushing_fiesub.so, loaded with dlopen, driven through 10^7 calls
// (BUSHING_SOAK_CALLS overrides the count) as a variable-step solver drives it:
//  - three FIELDs (x, y, z: routines exact, qs-phase and exact on a softer bushing), each
//    called at every function evaluation, the y field through the FORTRAN entry;
//  - step sizes log-uniform over four decades (1e-6 .. 1e-2 s), a predictor call and
//    1-3 corrector calls per step converging on the solution, the Jacobian (dflag) on the
//    first, dependency passes with iflag != 0 at unrelated displacements, steps tried at
//    a later time and rejected (retried smaller), and now and then a restart a few
//    accepted steps back (within the library's documented 16);
//  - a road-like displacement per direction: a random multisine (0.3-25 Hz, amplitude
//    falling with frequency, 30 % of the travel limit) plus occasional strokes (smooth
//    pulses of 20-200 ms, about every 0.5 s) to 30-100 % of the travel limit at
//    mid-stroke, a third of them to the limit itself; the travel limit is the range of the
//    static curve in the .bus export, 1.25 max(3 mm, x2, x0);
//  - after every 0.2 s or more (1.2 s on average) of road, a closed displacement cycle:
//    1-3 periods of a sine (0.2-40 Hz, at least 200 steps per period) about the current
//    position, amplitude up to what is left of the travel; its ends are sample times.
// Checks:
//  - every call: field and partials finite, other components 0, dF/dv = cv, and the
//    force within the bound that holds for any history (elastic force at the largest
//    |x| seen + Ffmax + sum k_i x (range of x seen) + cv max |v| seen);
//  - every accepted step: the library's force equals the core's Model::step simulation of
//    the accepted history (same model, built from the designer's calibration);
//  - the core's states stay bounded: |branch force| <= k_i x range, |Ffs| <= Ffmax;
//  - every closed cycle dissipates: the work done on the bushing over the cycle,
//    W = closed integral of F dx (trapezoidal, over the library's forces), minus the rise
//    of the energy stored in the Maxwell springs (sum F_i^2 / 2k_i, from the core's
//    state), is never negative. (The correction is needed because a cycle that starts
//    with loaded springs, after a stroke, can get work back out of them: W alone can be
//    negative for a passive bushing: 10 % of the cycles do. The elastic part is
//    conservative and friction and dampers only dissipate. The trapezoidal error at 200
//    samples per period is far below the 1e-4 of (force range x displacement range)
//    allowed; the smallest dissipation seen is 4 % of it.)
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "../adams/adams_test_support.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/support/units.hpp"
#include "fiesub.h"

using namespace bushing::core;

namespace {

using test::FiesubLibrary;

long long soakCalls() {
    if (const char* s = std::getenv("BUSHING_SOAK_CALLS")) {
        const long long n = std::atoll(s);
        if (n > 0) return n;
    }
    return 10'000'000;
}

double logUniform(std::mt19937_64& g, double lo, double hi) {
    return lo * std::pow(hi / lo, std::uniform_real_distribution<double>(0.0, 1.0)(g));
}

// ---- excitation -------------------------------------------------------------------------

// Road-like displacement of one direction as a function of "road time" (solver time with
// the closed-cycle blocks taken out): a multisine plus stroke pulses. Deterministic in
// time, so a solver may evaluate it at any time, in any order.
class Road {
  public:
    Road(double travelMm, std::uint64_t seed) : travel_(travelMm), g_(seed) {
        const double base = 0.3 * travel_;
        double sum = 0.0;
        for (int i = 0; i < 12; ++i) {
            const double f = logUniform(g_, 0.3, 25.0);
            tones_.push_back(
                {2 * kPi * f, 1.0 / f, std::uniform_real_distribution<double>(0.0, 2 * kPi)(g_)});
            sum += 1.0 / f;
        }
        for (Tone& t : tones_) t.amplitude *= base / sum;  // |multisine| <= 30 % of travel
        nextStroke_ = 0.2;
    }

    void at(double t, double& x, double& v) {
        base(t, x, v);
        while (nextStroke_ < t + 1.0) addStroke();
        // the last stroke starting at or before t
        auto it = std::upper_bound(strokes_.begin(), strokes_.end(), t,
                                   [](double tt, const Stroke& s) { return tt < s.start; });
        if (it != strokes_.begin()) {
            const Stroke& s = *(it - 1);
            const double u = t - s.start;
            if (u < s.duration) {
                const double w = 2 * kPi / s.duration;
                x += s.amplitude * 0.5 * (1.0 - std::cos(w * u));
                v += s.amplitude * 0.5 * w * std::sin(w * u);
            }
        }
    }

    double travel() const { return travel_; }

  private:
    struct Tone {
        double omega, amplitude, phase;
    };
    struct Stroke {
        double start, duration, amplitude;
    };
    void base(double t, double& x, double& v) const {
        x = v = 0.0;
        for (const Tone& tone : tones_) {
            const double ph = tone.omega * t + tone.phase;
            x += tone.amplitude * std::sin(ph);
            v += tone.amplitude * tone.omega * std::cos(ph);
        }
    }
    void addStroke() {
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        const double duration = logUniform(g_, 0.02, 0.2);
        // the displacement at mid-stroke: a third of the strokes reach the travel limit
        const double reach = u01(g_) < 0.35 ? 1.0 : 0.3 + 0.7 * u01(g_);
        const double sign = u01(g_) < 0.5 ? -1.0 : 1.0;
        double xb, vb;
        base(nextStroke_ + 0.5 * duration, xb, vb);
        strokes_.push_back({nextStroke_, duration, sign * reach * travel_ - xb});
        nextStroke_ += duration + std::exponential_distribution<double>(2.0)(g_);  // ~ every 0.5 s
    }

    double travel_;
    std::mt19937_64 g_;
    std::vector<Tone> tones_;
    std::vector<Stroke> strokes_;
    double nextStroke_;
};

// The solver-time schedule shared by every direction: road segments and closed-cycle
// blocks. Segment boundaries are sample times (the stepper lands on them), and the
// displacement at a boundary is the same number from both sides, so a cycle closes
// exactly.
struct Segment {
    double t0 = 0.0, t1 = 0.0;  // [t0, t1)
    bool cycle = false;
    double roadTime0 = 0.0;                 // road time at t0 (road segments)
    double omega = 0.0;                     // cycle blocks
    std::vector<double> center, amplitude;  // per direction
};

class Excitation {
  public:
    Excitation(std::vector<Road> roads, std::uint64_t seed) : roads_(std::move(roads)), g_(seed) {
        Segment s;
        s.t1 = std::exponential_distribution<double>(1.0)(g_) + 0.2;
        segments_.push_back(s);
    }

    std::size_t directions() const { return roads_.size(); }

    // Index of the segment containing t (generating segments as needed).
    std::size_t segmentAt(double t) {
        while (segments_.back().t1 <= t) addSegment();
        std::size_t i = segments_.size() - 1;
        while (i > 0 && segments_[i].t0 > t) --i;
        return i;
    }
    const Segment& segment(std::size_t i) const { return segments_[i]; }

    void at(std::size_t dir, double t, double& x, double& v) {
        const Segment& s = segments_[segmentAt(t)];
        if (!s.cycle) {
            roads_[dir].at(s.roadTime0 + (t - s.t0), x, v);
            return;
        }
        const double ph = s.omega * (t - s.t0);
        x = s.center[dir] + s.amplitude[dir] * std::sin(ph);
        v = s.amplitude[dir] * s.omega * std::cos(ph);
    }

  private:
    void addSegment() {
        const Segment& last = segments_.back();
        Segment s;
        s.t0 = last.t1;
        if (last.cycle) {
            // the road resumes where it was paused
            const Segment& road = segments_[segments_.size() - 2];
            s.roadTime0 = road.roadTime0 + (road.t1 - road.t0);
            s.t1 = s.t0 + std::exponential_distribution<double>(1.0)(g_) + 0.2;
        } else {
            s.cycle = true;
            const double f = logUniform(g_, 0.2, 40.0);
            const int periods = std::uniform_int_distribution<int>(1, 3)(g_);
            s.omega = 2 * kPi * f;
            s.t1 = s.t0 + periods / f;
            for (std::size_t d = 0; d < roads_.size(); ++d) {
                double x, v;
                roads_[d].at(last.roadTime0 + (s.t0 - last.t0), x,
                             v);  // as the road segment gives it at t0
                s.center.push_back(x);
                const double room = std::max(0.01, roads_[d].travel() - std::abs(x));
                s.amplitude.push_back(logUniform(g_, 0.005, room));
            }
        }
        segments_.push_back(std::move(s));
    }

    std::vector<Road> roads_;
    std::mt19937_64 g_;
    std::vector<Segment> segments_;
};

// ---- one FIELD: the library side and the core's reference ----------------------------

struct AcceptedStep {
    double t = 0.0, x = 0.0, v = 0.0;
    double forceN = 0.0;  // the library's
    ModelState reference;
};

struct Field {
    int id = 0;
    int direction = 0;
    bool fortran = false;
    std::vector<double> par;  // USER(...) constants, as the FIELD statement carries them
    Model model;
    ElasticCurve elastic;
    double sumK = 0.0;                // sum of branch springs [N/mm]
    std::deque<AcceptedStep> recent;  // newest last; the last is the library's pending state

    // envelope of everything passed to the library
    double xMin = 0.0, xMax = 0.0, vMaxAbs = 0.0;
    double acceptedMaxAbsX = 0.0;
    // statistics and findings
    long long calls = 0, accepted = 0, nonFinite = 0, outOfBound = 0, badPartials = 0,
              referenceUnbounded = 0;
    double worstDiffN = 0.0, peakN = 0.0;
    std::string firstProblem;
    // closed cycle in progress
    bool inCycle = false;
    std::size_t cycleSegment = 0;
    double cycleWork = 0.0, cycleStored0 = 0.0, cycleFMin = 0.0, cycleFMax = 0.0, cycleXMin = 0.0,
           cycleXMax = 0.0;
    long long cycles = 0, cyclesNegativeW = 0, cyclesNegativeD = 0;
    double worstRelativeD = 1e300;  // min over cycles of D / scale

    double travelMm = 0.0;

    Field(int id_, int dir, bool fortran_, std::vector<double> par_, const ModelParameters& p,
          double travel)
        : id(id_),
          direction(dir),
          fortran(fortran_),
          par(std::move(par_)),
          model(p),
          elastic(p.elastic),
          travelMm(travel) {
        for (const auto& b : p.viscous.branches) sumK += b.kNPerMm;
    }

    void problem(const std::string& what) {
        if (firstProblem.empty()) firstProblem = what;
    }

    double storedEnergy(const ModelState& s) const {
        double e = 0.0;
        const auto& br = model.parameters().viscous.branches;
        for (std::size_t i = 0; i < br.size(); ++i)
            e += s.branchForceN[i] * s.branchForceN[i] / (2.0 * br[i].kNPerMm);
        return e;
    }
};

class Solver {
  public:
    Solver(FiesubLibrary& lib, std::vector<Field>& fields, Excitation& ex, std::uint64_t seed)
        : lib_(lib), fields_(fields), ex_(ex), g_(seed) {}

    long long calls() const { return calls_; }
    double time() const { return t_; }
    long long steps = 0, rejected = 0, restarts = 0, dependencyCalls = 0;

    void start() {
        for (std::size_t i = 0; i < fields_.size(); ++i) {
            Field& f = fields_[i];
            double x, v;
            ex_.at(i, 0.0, x, v);
            f.xMin = f.xMax = x;
            call(f, 0.0, x, v, false, 1);  // set-up pass: initialises the FIELD
            AcceptedStep a;
            a.t = 0.0;
            a.x = x;
            a.v = v;
            a.reference = f.model.initialState(0.0, x);  // relaxed where the FIELD starts
            a.forceN = call(f, 0.0, x, v, true, 0);
            accept(f, a);
        }
    }

    void step() {
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        const Segment& seg = ex_.segment(ex_.segmentAt(t_));
        double h = logUniform(g_, 1e-6, 1e-2);
        if (seg.cycle) h = std::min(h, 2 * kPi / seg.omega / 200.0);  // resolve the cycle
        double tn = t_ + h;
        if (tn >= seg.t1 || seg.t1 - tn < 1e-9) tn = seg.t1;  // land on the segment boundary
        bool restart = false;
        if (!seg.cycle && u01(g_) < 0.002) {
            // The solver goes back k accepted steps (never into a closed cycle) and
            // restarts from step j: its next call lies in (t_j, t_j+1], so the library
            // drops the accepted states from t_j+1 on and the pending one.
            const auto& rec = fields_.front().recent;
            const std::size_t k = std::uniform_int_distribution<std::size_t>(1, 4)(g_);
            if (rec.size() > k + 1) {
                const std::size_t j = rec.size() - 1 - k;
                const double tj = rec[j].t, tj1 = rec[j + 1].t;
                const double restartAt = std::min(tj1, tj + (tj1 - tj) * std::max(u01(g_), 1e-3));
                if (tj > seg.t0 && restartAt > tj) {
                    for (Field& f : fields_) f.recent.resize(j + 1);
                    t_ = tj;
                    tn = restartAt;
                    restart = true;
                    ++restarts;
                }
            }
        }
        if (!restart && u01(g_) < 0.08) {
            // a larger step tried first: predictor and correctors at a later time, rejected
            const double tt = t_ + (tn - t_) * (2.0 + 6.0 * u01(g_));
            const int tries = 1 + static_cast<int>(3 * u01(g_));
            for (std::size_t i = 0; i < fields_.size(); ++i) {
                Field& f = fields_[i];
                const AcceptedStep& last = f.recent.back();
                double x, v;
                ex_.at(i, tt, x, v);
                const double pred = last.x + last.v * (tt - last.t);
                for (int k = 0; k < tries; ++k)
                    call(f, tt, pred + (x - pred) * (k + 1.0) / (tries + 1.0), v, k == 0, 0);
            }
            ++rejected;
        }
        // the step that will be accepted: predictor, correctors converging on the solution
        // (the Jacobian on the first), sometimes a dependency pass, the final call
        const int correctors = 1 + static_cast<int>(3 * u01(g_));
        const double noise = 0.1 * (u01(g_) - 0.5);
        const bool dependency = u01(g_) < 0.3;
        for (std::size_t i = 0; i < fields_.size(); ++i) {
            Field& f = fields_[i];
            const AcceptedStep& last = f.recent.back();
            double x, v;
            ex_.at(i, tn, x, v);
            call(f, tn, last.x + last.v * (tn - last.t), v, true, 0);
            for (int k = 0; k < correctors; ++k)
                call(f, tn, x + noise * std::pow(0.1, k), v, false, 0);
            if (dependency) {
                call(f, tn, x + 0.5 * (u01(g_) - 0.5), 0.0, true, 1);
                ++dependencyCalls;
            }
            AcceptedStep a;
            a.t = tn;
            a.x = x;
            a.v = v;
            a.reference = last.reference;
            a.forceN = call(f, tn, x, v, false, 0);
            accept(f, a);
        }
        t_ = tn;
        ++steps;
    }

  private:
    double call(Field& f, double t, double x, double v, bool dflag, int iflag) {
        double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
        disp[f.direction] = x;
        velo[f.direction] = v;
        f.xMin = std::min(f.xMin, x);
        f.xMax = std::max(f.xMax, x);
        f.vMaxAbs = std::max(f.vMaxAbs, std::abs(v));
        const int npar = static_cast<int>(f.par.size());
        if (f.fortran) {
            const int df = dflag ? 1 : 0;
            lib_.f(&f.id, &t, f.par.data(), &npar, disp, velo, &df, &iflag, field, dfd, dfv);
        } else {
            const sAdamsField fie{f.id, npar, f.par.data(), 1, 2};
            lib_.c(&fie, t, disp, velo, dflag ? 1 : 0, iflag, field, dfd, dfv);
        }
        ++calls_;
        ++f.calls;
        const double force = -field[f.direction];
        for (int i = 0; i < 6; ++i) {
            if (i != f.direction && field[i] != 0.0) {
                ++f.badPartials;
                f.problem("field component " + std::to_string(i) + " not zero");
            }
        }
        if (!std::isfinite(force)) {
            ++f.nonFinite;
            f.problem("non-finite force at t = " + std::to_string(t));
            return force;
        }
        const ModelParameters& p = f.model.parameters();
        const double bound = f.elastic.forceN(std::max(std::abs(f.xMin), std::abs(f.xMax))) +
                             p.friction.ffmaxN + f.sumK * (f.xMax - f.xMin) +
                             p.viscous.cvNsPerMm * f.vMaxAbs;
        if (std::abs(force) > bound * (1.0 + 1e-12) + 1e-9) {
            ++f.outOfBound;
            f.problem("force " + std::to_string(force) + " N beyond the bound " +
                      std::to_string(bound) + " N");
        }
        if (dflag) {
            const int d = f.direction * 6 + f.direction;
            if (!std::isfinite(dfd[d]) || dfv[d] != -p.viscous.cvNsPerMm) {
                ++f.badPartials;
                f.problem("partials: dfddis " + std::to_string(dfd[d]) + ", dfdvel " +
                          std::to_string(dfv[d]));
            }
        }
        return force;
    }

    void accept(Field& f, AcceptedStep& a) {
        // the core's simulation of the accepted history
        const double ref = f.model.step(a.reference, a.t, a.x, a.v);
        f.peakN = std::max(f.peakN, std::abs(ref));
        f.worstDiffN = std::max(f.worstDiffN, std::abs(ref - a.forceN));
        // the core's state stays within what any history allows
        const ModelParameters& p = f.model.parameters();
        const double range = f.xMax - f.xMin;
        for (std::size_t i = 0; i < p.viscous.branches.size(); ++i)
            if (!(std::abs(a.reference.branchForceN[i]) <=
                  p.viscous.branches[i].kNPerMm * range * (1 + 1e-12) + 1e-9))
                ++f.referenceUnbounded;
        if (!(std::abs(a.reference.friction.ffsN) <= p.friction.ffmaxN * (1 + 1e-12)))
            ++f.referenceUnbounded;
        // closed cycles
        const std::size_t seg = ex_.segmentAt(a.t);
        if (f.inCycle) {
            const AcceptedStep& prev = f.recent.back();
            f.cycleWork += 0.5 * (prev.forceN + a.forceN) * (a.x - prev.x);
            f.cycleFMin = std::min(f.cycleFMin, a.forceN);
            f.cycleFMax = std::max(f.cycleFMax, a.forceN);
            f.cycleXMin = std::min(f.cycleXMin, a.x);
            f.cycleXMax = std::max(f.cycleXMax, a.x);
            if (seg != f.cycleSegment) {  // a.t is the block's end: x is back where it started
                const double d = f.cycleWork - (f.storedEnergy(a.reference) - f.cycleStored0);
                const double scale = (f.cycleFMax - f.cycleFMin) * (f.cycleXMax - f.cycleXMin);
                ++f.cycles;
                if (f.cycleWork < 0.0) ++f.cyclesNegativeW;
                // trapezoidal error with >= 200 samples per period: far below 1e-4 of the scale
                if (d < -1e-4 * scale) {
                    ++f.cyclesNegativeD;
                    f.problem("closed cycle at t = " + std::to_string(a.t) + " dissipates " +
                              std::to_string(d) + " N mm");
                }
                if (scale > 0.0) f.worstRelativeD = std::min(f.worstRelativeD, d / scale);
                f.inCycle = false;
            }
        }
        if (!f.inCycle && ex_.segment(seg).cycle && ex_.segment(seg).t0 == a.t) {
            f.inCycle = true;
            f.cycleSegment = seg;
            f.cycleWork = 0.0;
            f.cycleStored0 = f.storedEnergy(a.reference);
            f.cycleFMin = f.cycleFMax = a.forceN;
            f.cycleXMin = f.cycleXMax = a.x;
        }
        f.acceptedMaxAbsX = std::max(f.acceptedMaxAbsX, std::abs(a.x));
        f.recent.push_back(std::move(a));
        if (f.recent.size() > 8) f.recent.pop_front();
        ++f.accepted;
    }

    FiesubLibrary& lib_;
    std::vector<Field>& fields_;
    Excitation& ex_;
    std::mt19937_64 g_;
    double t_ = 0.0;
    long long calls_ = 0;
};

}  // namespace

TEST(FiesubSoak, TenMillionSolverCallsStayFiniteBoundedDissipativeAndEqualToTheCore) {
    FiesubLibrary& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    ASSERT_NE(lib.c, nullptr);
    ASSERT_NE(lib.f, nullptr);
    lib.reset();
    const Design d = test::threeDirectionDesign();
    FieldExportOptions o;
    o.fieldId = 70;
    o.timestamp = "2026-01-01T00:00:00Z";
    std::vector<Field> fields;
    std::vector<Road> roads;
    std::uint64_t seed = 20260101;
    for (const AdmStatement& st : parseAdm(exportFieldStatements(d, o), "soak.adm")) {
        const int dir = static_cast<int>(st.userConstants.at(3)) - 1;
        const DirectionDesign& r = d.directions.at(kAllDirections[static_cast<std::size_t>(dir)]);
        const CalibrationResult c = calibrate(r);
        ASSERT_TRUE(c.ok()) << kDirectionNames[dir];
        const double travel = staticCurveRangeMm(r);  // the travel the .bus curves span
        fields.emplace_back(st.id, dir, dir == 1, st.userConstants, c.parameters, travel);
        roads.emplace_back(travel, seed++);  // road i drives fields[i]
    }
    ASSERT_EQ(fields.size(), 3u);
    Excitation ex(std::move(roads), seed++);
    Solver solver(lib, fields, ex, seed++);

    const long long target = soakCalls();
    const auto t0 = std::chrono::steady_clock::now();
    solver.start();
    while (solver.calls() < target) solver.step();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::printf(
        "[ soak     ] %lld calls in %.1f s (%.0f ns per call incl. the reference), %.0f s "
        "simulated, "
        "%lld steps, %lld rejected, %lld restarts, %lld dependency passes\n",
        solver.calls(), seconds, 1e9 * seconds / static_cast<double>(solver.calls()), solver.time(),
        solver.steps, solver.rejected, solver.restarts, solver.dependencyCalls);
    for (const Field& f : fields) {
        std::printf(
            "[ soak     ] FIELD/%d (%s): %lld calls, %lld accepted, |x| up to %.3f mm (travel "
            "%.3f), peak %.0f N, "
            "worst difference to the core %.3g N, %lld closed cycles (%lld with W < 0 before the "
            "stored-energy "
            "correction), min dissipation / scale %.3g\n",
            f.id, kDirectionNames[f.direction], f.calls, f.accepted, f.acceptedMaxAbsX, f.travelMm,
            f.peakN, f.worstDiffN, f.cycles, f.cyclesNegativeW, f.worstRelativeD);
        SCOPED_TRACE("FIELD/" + std::to_string(f.id) + ": " + f.firstProblem);
        EXPECT_EQ(f.nonFinite, 0);
        EXPECT_EQ(f.outOfBound, 0);
        EXPECT_EQ(f.badPartials, 0);
        EXPECT_EQ(f.referenceUnbounded, 0);
        EXPECT_EQ(f.cyclesNegativeD, 0);
        // the library runs the core's code on the same parameters: equal to round-off
        EXPECT_LE(f.worstDiffN, 1e-9 * f.peakN);
        // the run did what it claims: strokes to the travel limit, closed cycles
        EXPECT_GT(f.acceptedMaxAbsX, 0.95 * f.travelMm);
        EXPECT_LT(f.acceptedMaxAbsX, 1.1 * f.travelMm);
        EXPECT_GE(f.cycles, std::min<long long>(10, target / 200'000));
        EXPECT_GT(f.accepted, target / 100);
    }
    EXPECT_GT(solver.rejected, 0);
    EXPECT_GT(solver.restarts, 0);
}
