#include "bushing/core/fit/fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <future>
#include <mutex>
#include <numeric>
#include <random>
#include <set>
#include <thread>

#include "bushing/core/design/inputs.hpp"
#include "bushing/core/design/validity.hpp"
#include "bushing/core/fit/start_design.hpp"
#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "line_search.hpp"
#include "support/issue_text.hpp"

namespace bushing::core {

namespace {

using detail::num;

// Angles are searched linearly, everything else (positive) on a log scale.
bool isPhase(const std::string& key) {
    const InputDef* in = findInput(key);
    return in && in->unit == UnitKind::Angle;
}
double toSearch(const std::string& key, double v) {
    return isPhase(key) ? v : std::log(v);
}
double fromSearch(const std::string& key, double u) {
    return isPhase(key) ? u : std::exp(u);
}

// Weight of a penalty residual: log(value / limit) beyond a physical limit, so that 10 %
// beyond costs as much as a 10 % stiffness error at ten tests.
constexpr double kPenaltyWeight = 3.0;
// Central-difference steps in the search space: 1e-4 in ln(value) (0.01 %), 1e-3 deg.
double differenceStep(const std::string& key) {
    return isPhase(key) ? 1e-3 : 1e-4;
}
// Starts whose objectives end within this fraction of the best count as the same optimum.
constexpr double kSameOptimum = 0.01;
// The space-filling box: the start +- the bounds' span / this, inside the bounds.
constexpr double kSpaceFillingShare = 6.0;
// A space-filling start is probed for this many iterations and run on only when its
// objective has come within this factor of the best run's.
constexpr int kProbeIterations = 12;
constexpr double kProbeFactor = 3.0;
constexpr int kMaxIterations = 500;  // per run; the evaluation budget is what usually limits

// Why a design is not admitted ("" if it is): its calibration's first error or the
// friction run-in from rest beyond kMaxFrictionRunInCycles at `runInAmplitudeMm`.
std::string inadmissible(const CalibrationResult& cal, double runInAmplitudeMm) {
    if (!cal.ok()) {
        for (const Issue& i : cal.issues)
            if (i.severity == Severity::Error) return formatIssue(i);
        return "it cannot be calibrated";
    }
    const ModelParameters& p = cal.parameters;
    if (p.friction.ffmaxN > 0.0 &&
        frictionCyclesToSteady(p.friction, p.elastic, runInAmplitudeMm, kFrictionRunInTolerance,
                               kMaxFrictionRunInCycles) > kMaxFrictionRunInCycles)
        return "its friction loop from rest needs more than " +
               std::to_string(kMaxFrictionRunInCycles) + " cycles at " + num(runInAmplitudeMm) +
               " (the largest test amplitude) to come within 1 % of steady";
    return "";
}

// The problem as the solver sees it: a point u of the search space -> design -> residuals.
// Const and free of shared state, so residual vectors are evaluated on several threads.
struct Residuals {
    const FitProblem* problem = nullptr;
    const std::vector<MeasuredData>* data = nullptr;
    std::vector<FreeInput> free;
    PhysicalLimits limits;
    // Where the run-in limit is read: the largest test amplitude, a figure of the data (at
    // the design's x0 the same bushing would be admitted or not by how it is written down).
    double runInAmplitudeMm = 0.0;

    std::size_t size() const { return free.size(); }

    DirectionDesign designAt(const double* u) const {
        DirectionDesign d = problem->start;
        for (std::size_t i = 0; i < free.size(); ++i)
            *designInput(d, free[i].key) = fromSearch(free[i].key, u[i]);
        return d;
    }
    std::vector<double> pointOf(const DirectionDesign& d) const {
        DirectionDesign probe = d;
        std::vector<double> u;
        for (const FreeInput& f : free)
            u.push_back(toSearch(f.key, std::clamp(*designInput(probe, f.key), f.lower, f.upper)));
        return u;
    }

    // The weighted residuals (FitObjective) and the penalties of the physical limits, always
    // the same count for the same data; false (and `why`, when given) when the design is
    // not admitted.
    bool operator()(const DirectionDesign& d, std::vector<double>& r,
                    std::string* why = nullptr) const {
        r.clear();
        const CalibrationResult cal = calibrate(d);
        const std::string bad = inadmissible(cal, runInAmplitudeMm);
        if (!bad.empty()) {
            if (why) *why = bad;
            return false;
        }
        const FitObjective obj = problem->objective;
        const Model m(cal.parameters);
        std::vector<double> err;
        auto stiffness = [&](std::complex<double> k, std::complex<double> km) {
            const std::complex<double> e = (k - km) / std::abs(km);
            r.push_back(e.real());
            r.push_back(e.imag());
        };
        for (const MeasuredData& md : *data) {
            for (const MeasuredLoop& l : md.loops) {
                const bool sine = l.shape == LoopShape::Sine;
                if (sine && obj != FitObjective::LoopForce)
                    stiffness(
                        m.equivalentStiffnessNPerMm(hzToRadPerS(l.frequencyHz), l.amplitudeMm),
                        l.harmonic.kStarNPerMm);
                auto loopForce = [&](std::size_t from) {
                    const std::size_t count = err.size() > from ? err.size() - from : 0;
                    const double w =
                        1.0 / (std::max(l.peakForceN, 1e-300) *
                               std::sqrt(static_cast<double>(std::max<std::size_t>(count, 1))));
                    for (std::size_t k = from; k < err.size(); ++k) r.push_back(err[k] * w);
                };
                if (!sine || obj != FitObjective::ComplexStiffness) {
                    err.clear();
                    modelResponse(m, l, &err);
                    loopForce(0);
                }
            }
            for (const StiffnessPoint& p : md.table) {
                const double a = p.amplitudeMm > 0.0 ? p.amplitudeMm : d.calibration.amplitudeMm;
                stiffness(m.equivalentStiffnessNPerMm(hzToRadPerS(p.frequencyHz), a),
                          std::polar(p.kDynNPerMm, degToRad(p.lossAngleDeg)));
            }
        }
        // the physical limits as smooth penalties (zero inside, C1 at the limit)
        const FrictionParameters& fr = cal.parameters.friction;
        const bool friction = fr.ffmaxN > 0.0;
        auto beyond = [&](double v, double limit) {
            return friction && limit > 0.0 && v > limit ? kPenaltyWeight * std::log(v / limit)
                                                        : 0.0;
        };
        r.push_back(beyond(fr.x2Mm, limits.maxFrictionX2Mm));
        r.push_back(beyond(fr.ffmaxN, limits.maxFfmaxN));
        r.push_back(friction && fr.x2Mm > 0.0 ? beyond(limits.minFrictionX2Mm, fr.x2Mm) : 0.0);
        for (double v : r)
            if (!std::isfinite(v)) {
                if (why) *why = "its model gives a force that is not finite";
                return false;
            }
        return true;
    }
    bool at(const double* u, std::vector<double>& r) const { return (*this)(designAt(u), r); }
};

// The residuals of a problem: free inputs (default ones if none), limits from the data
// where the problem sets none, the run-in amplitude.
Residuals residualsFor(const FitProblem& problem, const std::vector<MeasuredData>& data) {
    Residuals res;
    res.problem = &problem;
    res.data = &data;
    res.free = problem.free.empty() ? defaultFreeInputs(problem.start) : problem.free;
    const PhysicalLimits fromData = physicalLimitsFor(data);
    res.limits = problem.limits;
    if (!(res.limits.maxFrictionX2Mm > 0.0)) res.limits.maxFrictionX2Mm = fromData.maxFrictionX2Mm;
    if (!(res.limits.maxFfmaxN > 0.0)) res.limits.maxFfmaxN = fromData.maxFfmaxN;
    if (!(res.limits.minFrictionX2Mm > 0.0)) res.limits.minFrictionX2Mm = fromData.minFrictionX2Mm;
    for (const MeasuredData& md : data) {
        for (const MeasuredLoop& l : md.loops)
            res.runInAmplitudeMm = std::max(res.runInAmplitudeMm, l.amplitudeMm);
        for (const StiffnessPoint& p : md.table)
            res.runInAmplitudeMm = std::max(res.runInAmplitudeMm, p.amplitudeMm);
    }
    if (!(res.runInAmplitudeMm > 0.0)) res.runInAmplitudeMm = problem.start.calibration.amplitudeMm;
    return res;
}

double sumOfSquares(const std::vector<double>& r) {
    double s = 0.0;
    for (double v : r) s += v * v;
    return s;
}

// Runs body(i) for i in [0, n) on the machine's cores; the first exception is rethrown.
template <class Body>
void parallelFor(std::size_t n, Body&& body) {
    const std::size_t workers =
        std::min<std::size_t>(n, std::max(1u, std::thread::hardware_concurrency()));
    if (workers <= 1) {
        for (std::size_t i = 0; i < n; ++i) body(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto work = [&] {
        for (std::size_t i = next++; i < n; i = next++) {
            try {
                body(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::vector<std::future<void>> others;
    for (std::size_t w = 1; w < workers; ++w)
        others.push_back(std::async(std::launch::async, work));
    work();
    for (auto& f : others) f.get();
    if (failure) std::rethrow_exception(failure);
}

// The Jacobian of the residuals r0 at u in the search space (m x n): central differences
// (one-sided where one side is not admitted, zero where neither is), the 2n residual vectors
// evaluated in parallel on the machine's cores. `everyColumn` (optional): false when some
// input had no admitted side.
Eigen::MatrixXd jacobianAt(const Residuals& res, const std::vector<double>& u,
                           const std::vector<double>& r0, bool* everyColumn = nullptr) {
    const std::size_t n = res.size(), m = r0.size();
    std::vector<std::vector<double>> side(2 * n);
    std::vector<char> ok(2 * n, 0);
    parallelFor(2 * n, [&](std::size_t k) {
        std::vector<double> v = u;
        v[k / 2] += (k % 2 == 0 ? 1.0 : -1.0) * differenceStep(res.free[k / 2].key);
        ok[k] = res.at(v.data(), side[k]) && side[k].size() == m;
    });
    Eigen::MatrixXd j(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
    if (everyColumn) *everyColumn = true;
    for (std::size_t i = 0; i < n; ++i) {
        const double h = differenceStep(res.free[i].key);
        const bool p = ok[2 * i], q = ok[2 * i + 1];
        const auto col = static_cast<Eigen::Index>(i);
        for (std::size_t k = 0; k < m; ++k)
            j(static_cast<Eigen::Index>(k), col) =
                p && q ? (side[2 * i][k] - side[2 * i + 1][k]) / (2 * h)
                : p    ? (side[2 * i][k] - r0[k]) / h
                : q    ? (r0[k] - side[2 * i + 1][k]) / h
                       : 0.0;
        if (everyColumn && !p && !q) *everyColumn = false;
    }
    return j;
}

// What the runs share: the evaluation count and budget, the best point, progress, cancel.
struct Search {
    const Residuals* residuals = nullptr;
    ProgressSink* sink = nullptr;
    int budget = 1;
    std::atomic<int> evaluations{0};
    bool budgetHit = false, cancelled = false;
    std::string stage;
    std::string objectiveError;  // what an evaluation threw
    std::vector<double> bestU;
    double bestValue = HUGE_VAL;
    std::mutex bestMutex;

    void offer(const std::vector<double>& u, double value) {
        const std::lock_guard<std::mutex> lock(bestMutex);
        if (value < bestValue) {
            bestValue = value;
            bestU = u;
        }
    }
    // called on the fit's own thread only (the sink may be a GUI's)
    bool stopRequested() {
        if (sink && sink->cancelRequested()) cancelled = true;
        if (evaluations.load() >= budget) budgetHit = true;
        return cancelled || budgetHit;
    }
    void report() {
        if (sink)
            sink->progress(std::min(1.0, static_cast<double>(evaluations.load()) / budget), stage);
    }
};

// The bounds as a smooth change of variables (as MINUIT does): u = lb + (ub - lb)(1 + sin z)/2
// keeps every point the solver tries inside the box, so Ceres solves an unconstrained
// problem (its bounded mode adds a line search whose every step costs a Jacobian).
struct BoxMap {
    std::vector<double> lb, ub;
    double u(std::size_t i, double z) const {
        return lb[i] + (ub[i] - lb[i]) * 0.5 * (1.0 + std::sin(z));
    }
    double dudz(std::size_t i, double z) const { return (ub[i] - lb[i]) * 0.5 * std::cos(z); }
    // a point a hair inside the bounds (at a bound exactly, du/dz would vanish)
    double z(std::size_t i, double u) const {
        const double span = ub[i] - lb[i];
        const double t = std::clamp((u - lb[i]) / span, 1e-3, 1.0 - 1e-3);
        return std::asin(2.0 * t - 1.0);
    }
};

// The residual vector and its Jacobian for Ceres, in the box variables z: central
// differences in the search space u (one-sided where one side is not admitted), the 2n
// residual vectors in parallel, then the chain rule.
class ResidualCost final : public ceres::CostFunction {
  public:
    ResidualCost(Search& s, const BoxMap& box, int residualCount) : s_(s), box_(box) {
        set_num_residuals(residualCount);
        mutable_parameter_block_sizes()->push_back(static_cast<int>(s.residuals->size()));
    }
    bool Evaluate(double const* const* parameters, double* residuals,
                  double** jacobians) const override {
        const Residuals& res = *s_.residuals;
        const std::size_t n = res.size();
        const auto m = static_cast<std::size_t>(num_residuals());
        std::vector<double> u(n);
        for (std::size_t i = 0; i < n; ++i) u[i] = box_.u(i, parameters[0][i]);
        s_.report();
        std::vector<double> r0;
        ++s_.evaluations;
        if (!res.at(u.data(), r0) || r0.size() != m) return false;
        std::copy(r0.begin(), r0.end(), residuals);
        s_.offer(u, sumOfSquares(r0));
        if (!jacobians || !jacobians[0]) return true;
        const Eigen::MatrixXd j = jacobianAt(res, u, r0);
        s_.evaluations += static_cast<int>(2 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const double chain = box_.dudz(i, parameters[0][i]);
            for (std::size_t k = 0; k < m; ++k)
                jacobians[0][k * n + i] =
                    chain * j(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i));
        }
        return true;
    }

  private:
    Search& s_;
    const BoxMap& box_;
};

// Cancel and budget (abort), and a tolerance of our own beside Ceres's: the objective fell
// by less than kStallTolerance (relative) over the last kStallIterations successful steps. A
// solver creeping along a direction the data hardly inform (an input pressed against its
// bound through the box map, a hardening onset beyond the tests) would otherwise spend the
// budget on digits that change no prediction.
constexpr int kStallIterations = 10;
constexpr double kStallTolerance = 1e-6;
class StopCallback final : public ceres::IterationCallback {
  public:
    explicit StopCallback(Search& s) : s_(s) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
        if (s_.stopRequested()) return ceres::SOLVER_ABORT;
        if (!it.step_is_successful) return ceres::SOLVER_CONTINUE;  // (its cost is the last one)
        costs_.push_back(it.cost);
        const std::size_t k = costs_.size();
        if (k > static_cast<std::size_t>(kStallIterations)) {
            const double before = costs_[k - 1 - kStallIterations], now = costs_[k - 1];
            if (before - now <= kStallTolerance * now) {
                stalled = true;
                return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
            }
        }
        return ceres::SOLVER_CONTINUE;
    }
    bool stalled = false;

  private:
    Search& s_;
    std::vector<double> costs_;
};

struct RunResult {
    std::vector<double> u;
    double value = HUGE_VAL;
    FitOutcome outcome = FitOutcome::Failed;
    std::string criterion, error;
};

// "function tolerance" etc. from Ceres's termination message
std::string criterionOf(const std::string& message) {
    static const std::pair<const char*, const char*> names[] = {
        {"Function tolerance", "function tolerance"},
        {"Gradient tolerance", "gradient tolerance"},
        {"Parameter tolerance", "step tolerance"}};
    for (const auto& [ceresName, ours] : names)
        if (message.rfind(ceresName, 0) == 0) {
            const std::size_t colon = message.find(':');
            return std::string(ours) +
                   (colon == std::string::npos ? "" : " (" + message.substr(colon + 2) + ")");
        }
    return message;
}

// One bounded Levenberg-Marquardt run from u.
RunResult leastSquares(Search& s, std::vector<double> u, const std::vector<double>& lb,
                       const std::vector<double>& ub, int residualCount, int maxIterations) {
    const BoxMap box{lb, ub};
    std::vector<double> z(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) z[i] = box.z(i, u[i]);
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    problem.AddResidualBlock(new ResidualCost(s, box, residualCount), nullptr, z.data());
    ceres::Solver::Options o;
    o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    o.linear_solver_type = ceres::DENSE_QR;
    o.max_num_iterations = maxIterations;
    o.function_tolerance = 1e-7;
    o.gradient_tolerance = 1e-12;
    o.parameter_tolerance = 1e-8;
    o.logging_type = ceres::SILENT;
    o.minimizer_progress_to_stdout = false;
    o.num_threads = 1;  // the cost function parallelises its own differences
    StopCallback stop(s);
    o.callbacks.push_back(&stop);
    o.update_state_every_iteration = false;
    ceres::Solver::Summary summary;
    RunResult out;
    try {
        ceres::Solve(o, &problem, &summary);
    } catch (const std::exception& e) {
        s.objectiveError = e.what();
        out.outcome = FitOutcome::Failed;
        out.error = e.what();
        return out;
    }
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = box.u(i, z[i]);
    out.u = u;  // Ceres leaves the last accepted point in z
    std::vector<double> r;
    out.value = s.residuals->at(u.data(), r) ? sumOfSquares(r) : HUGE_VAL;
    ++s.evaluations;
    if (summary.termination_type == ceres::CONVERGENCE) {
        out.outcome = FitOutcome::Converged;
        out.criterion = criterionOf(summary.message);
    } else if (summary.termination_type == ceres::USER_SUCCESS && stop.stalled) {
        out.outcome = FitOutcome::Converged;
        out.criterion = "function tolerance (the objective fell by less than " +
                        num(kStallTolerance) + " of itself over the last " +
                        std::to_string(kStallIterations) + " steps)";
    } else if (s.cancelled) {
        out.outcome = FitOutcome::Cancelled;
    } else if (s.budgetHit || summary.termination_type == ceres::NO_CONVERGENCE) {
        // (NO_CONVERGENCE: the iteration limit, a budget too)
        out.outcome = FitOutcome::Budget;
    } else {
        out.outcome = FitOutcome::Failed;
        out.error = summary.message;
    }
    return out;
}

// Standard errors and correlations of the freed inputs at the optimum (InputDetermination).
void determine(const Residuals& res, FitResult& out, const std::vector<double>& lb,
               const std::vector<double>& ub) {
    const std::size_t n = res.size();
    const std::vector<double> u0 = res.pointOf(out.design);
    std::vector<double> r0;
    if (!res.at(u0.data(), r0) || n == 0) return;
    const auto m = static_cast<Eigen::Index>(r0.size());
    bool usable = true;
    const Eigen::MatrixXd jac = jacobianAt(res, u0, r0, &usable);
    const double dof = std::max<double>(static_cast<double>(m) - static_cast<double>(n), 1.0);
    const double s2 = sumOfSquares(r0) / dof;
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jtj);
    const double lmax = std::max(eig.eigenvalues().maxCoeff(), 0.0);
    Eigen::MatrixXd pinv = Eigen::MatrixXd::Zero(jtj.rows(), jtj.cols());
    std::vector<bool> undetermined(n, !usable);
    for (Eigen::Index k = 0; k < eig.eigenvalues().size(); ++k) {
        const double l = eig.eigenvalues()(k);
        const Eigen::VectorXd v = eig.eigenvectors().col(k);
        if (l > 1e-12 * lmax && l > 0.0) {
            pinv += v * v.transpose() / l;
        } else {
            // an input with a share of a direction the data do not constrain
            for (std::size_t i = 0; i < n; ++i)
                if (std::abs(v(static_cast<Eigen::Index>(i))) > 0.1) undetermined[i] = true;
        }
    }
    const Eigen::MatrixXd cov = s2 * pinv;
    for (std::size_t i = 0; i < n; ++i) {
        const auto ii = static_cast<Eigen::Index>(i);
        InputDetermination det;
        det.key = res.free[i].key;
        DirectionDesign probe = out.design;
        det.value = *designInput(probe, det.key);
        const double seU = std::sqrt(std::max(cov(ii, ii), 0.0));
        det.standardError = undetermined[i]    ? HUGE_VAL
                            : isPhase(det.key) ? seU
                                               : det.value * seU;  // d value = value d ln(value)
        const double span = ub[i] - lb[i];
        det.atLowerBound = u0[i] <= lb[i] + 1e-3 * span;
        det.atUpperBound = u0[i] >= ub[i] - 1e-3 * span;
        out.determination.push_back(det);
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
            if (undetermined[i] || undetermined[j]) continue;
            const double d = std::sqrt(cov(ii, ii) * cov(jj, jj));
            if (!(d > 0.0)) continue;
            const double rho = cov(ii, jj) / d;
            if (std::abs(rho) > 0.95)
                out.correlations.push_back({res.free[i].key, res.free[j].key, rho});
        }
}

// A Latin hypercube of `count` points in the box [lb, ub] (search space).
std::vector<std::vector<double>> latinHypercube(const std::vector<double>& lb,
                                                const std::vector<double>& ub, int count,
                                                unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<std::vector<double>> pts(static_cast<std::size_t>(count),
                                         std::vector<double>(lb.size()));
    for (std::size_t i = 0; i < lb.size(); ++i) {
        std::vector<int> perm(static_cast<std::size_t>(count));
        std::iota(perm.begin(), perm.end(), 0);
        std::shuffle(perm.begin(), perm.end(), rng);
        for (std::size_t k = 0; k < pts.size(); ++k)
            pts[k][i] = lb[i] + (ub[i] - lb[i]) * (perm[k] + unit(rng)) / count;
    }
    return pts;
}

}  // namespace

std::string_view fitOutcomeName(FitOutcome o) {
    switch (o) {
        case FitOutcome::Converged:
            return "converged";
        case FitOutcome::Budget:
            return "stopped at the evaluation budget (not converged)";
        case FitOutcome::Cancelled:
            return "cancelled";
        case FitOutcome::Failed:
            return "failed";
        case FitOutcome::NoValidDesign:
            return "no valid design found";
    }
    return "failed";
}

std::vector<LoopFitFigures> loopFitFigures(const DirectionDesign& d,
                                           const std::vector<MeasuredData>& data) {
    std::vector<LoopFitFigures> out;
    const CalibrationResult cal = calibrate(d);
    if (!cal.ok()) return out;
    const Model m(cal.parameters);
    for (const MeasuredData& md : data)
        for (const MeasuredLoop& l : md.loops)
            out.push_back(
                {l.name, modelResponse(m, l).rmsForceErrorPct, fromRestRmsForceErrorPct(m, l)});
    return out;
}

PhysicalLimits physicalLimitsFor(const std::vector<MeasuredData>& data) {
    double amplitude = 0.0, smallest = HUGE_VAL, force = 0.0;
    for (const MeasuredData& md : data) {
        for (const MeasuredLoop& l : md.loops) {
            amplitude = std::max(amplitude, l.amplitudeMm);
            if (l.amplitudeMm > 0.0) smallest = std::min(smallest, l.amplitudeMm);
            force = std::max(force, l.peakForceN);
        }
        for (const StiffnessPoint& p : md.table) {
            amplitude = std::max(amplitude, p.amplitudeMm);
            if (p.amplitudeMm > 0.0) smallest = std::min(smallest, p.amplitudeMm);
            force = std::max(force, p.kDynNPerMm * p.amplitudeMm);
        }
    }
    return {kMaxFrictionX2PerAmplitude * amplitude, kMaxFfmaxPerPeakForce * force,
            std::isfinite(smallest) ? kMinFrictionX2PerAmplitude * smallest : 0.0};
}

std::vector<std::string> modelFamilyLimits(const std::vector<MeasuredData>& data) {
    using detail::num;
    std::vector<StiffnessPoint> pts = stiffnessPoints(data);
    std::vector<std::string> out;
    std::vector<bool> used(pts.size(), false);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (used[i]) continue;
        std::vector<StiffnessPoint> g;
        for (std::size_t j = i; j < pts.size(); ++j)
            if (!used[j] && sameAmplitude(pts[i].amplitudeMm, pts[j].amplitudeMm) &&
                pts[j].frequencyHz > 0.0 && pts[j].kDynNPerMm > 0.0) {
                used[j] = true;
                g.push_back(pts[j]);
            }
        if (g.size() < 3) continue;
        std::sort(g.begin(), g.end(), [](const StiffnessPoint& a, const StiffnessPoint& b) {
            return a.frequencyHz < b.frequencyHz;
        });
        const double span = std::log(g.back().frequencyHz / g.front().frequencyHz);
        if (!(span > std::log(3.0))) continue;
        // least-squares slopes against ln f
        double sx = 0, sxx = 0, sp = 0, sxp = 0, sk = 0, sxk = 0;
        const double n = static_cast<double>(g.size());
        for (const StiffnessPoint& p : g) {
            const double x = std::log(p.frequencyHz);
            sx += x;
            sxx += x * x;
            sp += p.lossAngleDeg;
            sxp += x * p.lossAngleDeg;
            sk += std::log(p.kDynNPerMm);
            sxk += x * std::log(p.kDynNPerMm);
        }
        const double den = n * sxx - sx * sx;
        if (!(den > 0.0)) continue;
        const double phaseChange = (n * sxp - sx * sp) / den * span;
        const double stiffnessChange = std::expm1((n * sxk - sx * sk) / den * span);
        const std::string where = "at x0 = " + num(g.front().amplitudeMm, 3) + " mm (" +
                                  std::to_string(g.size()) + " tests, " +
                                  num(g.front().frequencyHz, 3) + " to " +
                                  num(g.back().frequencyHz, 3) + " Hz)";
        if (phaseChange < -0.5)
            out.push_back("the measured loss angle falls with frequency " + where + " by " +
                          num(-phaseChange, 2) +
                          " deg over the range (trend): every rubber routine's viscous law raises "
                          "the loss angle with frequency (phi_dyn > phi_qs), so the fit can at "
                          "best hold it about constant");
        if (stiffnessChange < -0.01)
            out.push_back("the measured stiffness falls with frequency " + where + " by " +
                          num(-100.0 * stiffnessChange, 2) +
                          " % over the range (trend): a viscous network only stiffens with "
                          "frequency (K_dyn > K_qs); check the rig's dynamic correction");
    }
    return out;
}

bool sameAmplitude(double firstMm, double otherMm) {
    return std::abs(otherMm - firstMm) <= 0.05 * std::max(firstMm, 1e-12);
}

FreeInput withDefaultBounds(const DirectionDesign& d, const std::string& key) {
    DirectionDesign probe = d;
    const double* v = designInput(probe, key);
    if (!v) return {key, 0.0, 0.0};
    if (isPhase(key)) return {key, 0.2, 45.0};
    return {key, *v / 2.0, *v * 2.0};
}

std::vector<FreeInput> defaultFreeInputs(const DirectionDesign& d) {
    std::vector<FreeInput> out;
    for (const std::string& key : routineInputs(d.routine)) {
        if (isTestCondition(key) || !inputUsed(d, key)) continue;
        // the hardening (either side) is freed by the second stage where the loops show it
        static const std::set<std::string> hardening = {
            "elastic.x1",     "elastic.x2",      "elastic.c1",     "elastic.c2",
            "elastic.kmax",   "elastic.x1_neg",  "elastic.x2_neg", "elastic.c1_neg",
            "elastic.c2_neg", "elastic.kmax_neg"};
        if (hardening.count(key)) continue;
        out.push_back({key, 0.0, 0.0});
    }
    return out;
}

double fitObjective(const FitProblem& problem, const DirectionDesign& d,
                    const std::vector<MeasuredData>& data) {
    const Residuals res = residualsFor(problem, data);
    std::vector<double> r;
    return res(d, r) ? sumOfSquares(r) : HUGE_VAL;
}

namespace {
// A later stage's result (r2) reported as the continuation of the first (out): its
// evaluations added to the first's, and the first's start, before-figures, start notes and
// start count, which the later stage (started from the first's optimum) does not know.
void keepFirstStage(const FitResult& out, FitResult& r2) {
    r2.evaluations += out.evaluations;
    r2.objectiveStart = out.objectiveStart;
    r2.before = out.before;
    r2.loopsBefore = out.loopsBefore;
    r2.startNotes.insert(r2.startNotes.begin(), out.startNotes.begin(), out.startNotes.end());
    r2.starts = out.starts;
    r2.startsAtOptimum = out.startsAtOptimum;
}

FitResult fitOne(const FitProblem& problem, const std::vector<MeasuredData>& data,
                 ProgressSink* sink);
}  // namespace

FitResult fitDesign(const FitProblem& problem, const std::vector<MeasuredData>& data,
                    ProgressSink* sink) {
    if (problem.symmetricFirst && problem.start.elastic.kind == ElasticKind::PolynomialAsymmetric) {
        FitProblem sym = problem;
        sym.symmetricFirst = false;
        sym.alternatives.clear();
        sym.optionalFree.clear();
        sym.optionalStart.clear();
        sym.start.elastic.kind = ElasticKind::Polynomial;
        for (DirectionDesign& o : sym.otherStarts) o.elastic.kind = ElasticKind::Polynomial;
        sym.free.clear();
        for (const FreeInput& f : problem.free)
            if (!f.key.ends_with("_neg")) sym.free.push_back(f);
        FitProblem main = problem;
        main.symmetricFirst = false;
        int symEvaluations = 0;
        if (!sym.free.empty()) {
            const FitResult r = fitOne(sym, data, sink);
            symEvaluations = r.evaluations;
            if (r.ok) {
                DirectionDesign both = r.design;
                both.elastic.kind = ElasticKind::PolynomialAsymmetric;
                const ElasticSide pos = positiveSide(both.elastic);
                both.elastic.x1NegMm = pos.x1Mm;
                both.elastic.x2NegMm = pos.x2Mm;
                both.elastic.c1NegNPerMm3 = pos.c1NPerMm3;
                both.elastic.c2NegNPerMm3 = pos.c2NPerMm3;
                both.elastic.kmaxNegNPerMm = pos.kmaxNPerMm;
                main.otherStarts.push_back(both);
            }
        }
        FitResult out = fitDesign(main, data, sink);
        out.evaluations += symEvaluations;
        out.startNotes.push_back(
            "the symmetric curve was fitted first; its optimum, both sides "
            "alike, is one of the starts");
        return out;
    }
    if (problem.alternatives.empty()) return fitOne(problem, data, sink);
    FitProblem main = problem;
    main.alternatives.clear();
    std::vector<const FitProblem*> all = {&main};
    for (const FitProblem& a : problem.alternatives) all.push_back(&a);
    FitResult best;
    bool have = false;
    int evaluations = 0;
    std::string tried;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const FitProblem* p = all[i];
        // (the first runs whatever was requested: it reports the cancel with its design)
        if (i > 0 && sink && sink->cancelRequested()) break;
        FitProblem one = *p;
        one.alternatives.clear();
        // the same objective, limits and search settings as the problem (else the objectives
        // would not compare)
        one.objective = problem.objective;
        one.limits = problem.limits;
        one.maxEvaluations = problem.maxEvaluations;
        one.spaceFillingPoints = problem.spaceFillingPoints;
        one.seed = problem.seed;
        FitResult r = fitOne(one, data, sink);
        evaluations += r.evaluations;
        const std::string name = p->label.empty() ? "problem " + std::to_string(i + 1) : p->label;
        tried += (tried.empty() ? "" : ", ") + name + " " +
                 (r.ok ? "objective " + num(r.objectiveEnd) : std::string("no valid design"));
        const bool better = !have || (r.ok && (!best.ok || r.objectiveEnd < best.objectiveEnd));
        if (better) {
            best = std::move(r);
            best.alternativesStage = name;
            have = true;
        }
        if (best.cancelled) break;
    }
    best.alternativesStage = "tried " + tried + ": kept the " + best.alternativesStage;
    best.status += "; " + best.alternativesStage;
    best.evaluations = evaluations;
    return best;
}

namespace {
FitResult fitOne(const FitProblem& problem, const std::vector<MeasuredData>& data,
                 ProgressSink* sink) {
    std::size_t tests = 0;
    for (const auto& d : data) tests += d.loops.size() + d.table.size();
    if (tests == 0) throw InputError("", 0, 0, "", "no measured tests to fit");
    Residuals res = residualsFor(problem, data);
    FitResult out;
    DirectionDesign probe = problem.start;
    std::vector<double> lb, ub;
    for (FreeInput& f : res.free) {
        double* v = designInput(probe, f.key);
        if (!v) throw InputError("", 0, 0, f.key, "not a design input that can be fitted");
        // an input the direction does not read would be searched over without effect
        if (!inputUsed(problem.start, f.key))
            throw InputError(
                "", 0, 0, f.key,
                "not read by " +
                    (problem.start.type == BushingType::Rubber
                         ? "routine " + std::string(routineName(problem.start.routine))
                         : "a " + std::string(bushingTypeName(problem.start.type)) + " direction") +
                    ", so fitting it changes nothing: leave it out of the free inputs");
        if (f.lower == 0.0 && f.upper == 0.0) f = withDefaultBounds(problem.start, f.key);
        if (!(f.lower > 0.0 && f.upper > f.lower) || !std::isfinite(f.upper))
            throw InputError("", 0, 0, f.key,
                             "bounds must be finite and satisfy 0 < lower < upper");
        if (*v < f.lower || *v > f.upper)
            out.startNotes.push_back(
                f.key + " = " + num(*v) + " lies outside its bounds " + num(f.lower) + " .. " +
                num(f.upper) + ": the fit starts from " + num(std::clamp(*v, f.lower, f.upper)));
        lb.push_back(toSearch(f.key, f.lower));
        ub.push_back(toSearch(f.key, f.upper));
    }
    const std::size_t n = res.free.size();
    out.free = res.free;
    out.limits = res.limits;
    out.familyLimits = modelFamilyLimits(data);

    Search s;
    s.residuals = &res;
    s.sink = sink;
    s.budget = std::max(problem.maxEvaluations, 1);

    // the start's objective, and what it breaks
    std::vector<double> rStart;
    std::string startWhy;
    const bool startAdmitted = res(problem.start, rStart, &startWhy);
    ++s.evaluations;
    out.objectiveStart = startAdmitted ? sumOfSquares(rStart) : HUGE_VAL;
    if (!startAdmitted) out.startNotes.push_back("the start design is not admitted: " + startWhy);
    // the start's tables whenever it can be calibrated (admitted or not)
    out.before =
        calibrate(problem.start).ok() ? compareWithMeasured(problem.start, data) : DeviationTable{};
    out.loopsBefore = loopFitFigures(problem.start, data);
    if (startAdmitted) {
        const FrictionParameters fr = calibrate(problem.start).parameters.friction;
        if (fr.ffmaxN > 0.0 && fr.x2Mm > res.limits.maxFrictionX2Mm)
            out.startNotes.push_back("the start's friction x2 = " + num(fr.x2Mm) +
                                     " mm is beyond the limit " + num(res.limits.maxFrictionX2Mm) +
                                     " mm (by " +
                                     num(100.0 * (fr.x2Mm / res.limits.maxFrictionX2Mm - 1.0), 3) +
                                     " %): a penalty pulls the fit inside");
        if (fr.ffmaxN > 0.0 && fr.x2Mm < res.limits.minFrictionX2Mm)
            out.startNotes.push_back("the start's friction x2 = " + num(fr.x2Mm) +
                                     " mm is below the limit " + num(res.limits.minFrictionX2Mm) +
                                     " mm: a penalty pulls the fit inside");
        if (fr.ffmaxN > res.limits.maxFfmaxN)
            out.startNotes.push_back("the start's friction Ffmax = " + num(fr.ffmaxN) +
                                     " N is beyond the limit " + num(res.limits.maxFfmaxN) +
                                     " N (by " +
                                     num(100.0 * (fr.ffmaxN / res.limits.maxFfmaxN - 1.0), 3) +
                                     " %): a penalty pulls the fit inside");
    }

    // the given starts, then the best points of a space-filling set inside the bounds
    struct Start {
        std::vector<double> u;
        double value = HUGE_VAL;
        std::string what;
    };
    std::vector<Start> given;
    given.push_back({res.pointOf(problem.start), HUGE_VAL, "the start design"});
    for (std::size_t k = 0; k < problem.otherStarts.size(); ++k) {
        DirectionDesign d = problem.start;
        DirectionDesign other = problem.otherStarts[k];
        for (const FreeInput& f : res.free) *designInput(d, f.key) = *designInput(other, f.key);
        given.push_back({res.pointOf(d), HUGE_VAL, "further start " + std::to_string(k + 1)});
    }
    std::vector<Start> filling;
    std::string residualCountWhy;
    int residualCount = startAdmitted ? static_cast<int>(rStart.size()) : 0;
    {
        s.stage = "space-filling starts";
        s.report();
        // the set fills the box of a sixth of each bound's span either side of the start (a
        // factor of about 2 for the default stiffness bounds), inside the bounds
        std::vector<double> slo(n), shi(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double half = (ub[i] - lb[i]) / kSpaceFillingShare;
            slo[i] = std::max(lb[i], given.front().u[i] - half);
            shi[i] = std::min(ub[i], given.front().u[i] + half);
        }
        std::vector<std::vector<double>> pts =
            latinHypercube(slo, shi, std::max(problem.spaceFillingPoints, 0), problem.seed);
        // inputs the validity checks keep in order (x1 < x2, K <= Kmax, K_qs < K_dyn,
        // phi_qs < phi_dyn) are put in order in each point, so that the set is not wasted on
        // designs refused for it
        static const std::pair<const char*, const char*> ordered[] = {
            {"elastic.x1", "elastic.x2"},
            {"elastic.k", "elastic.kmax"},
            {"calibration.k_qs", "calibration.k_dyn"},
            {"calibration.phase_qs_deg", "calibration.phase_dyn_deg"}};
        auto indexOf = [&](const char* key) {
            for (std::size_t i = 0; i < n; ++i)
                if (res.free[i].key == key) return i;
            return n;
        };
        for (std::vector<double>& pt : pts)
            for (const auto& [low, high] : ordered) {
                const std::size_t a = indexOf(low), b = indexOf(high);
                if (a == n || b == n || fromSearch(low, pt[a]) < fromSearch(high, pt[b])) continue;
                const double va = fromSearch(low, pt[a]), vb = fromSearch(high, pt[b]);
                pt[a] = std::clamp(toSearch(low, vb), lb[a], ub[a]);
                pt[b] = std::clamp(toSearch(high, va), lb[b], ub[b]);
            }
        std::vector<double> values(pts.size(), HUGE_VAL);
        std::vector<std::size_t> sizes(pts.size(), 0);
        parallelFor(pts.size() + given.size(), [&](std::size_t k) {
            std::vector<double> r;
            if (k < given.size()) {
                if (res.at(given[k].u.data(), r)) given[k].value = sumOfSquares(r);
                return;
            }
            const std::size_t j = k - given.size();
            if (res.at(pts[j].data(), r)) {
                values[j] = sumOfSquares(r);
                sizes[j] = r.size();
            }
        });
        s.evaluations += static_cast<int>(pts.size() + given.size());
        for (std::size_t j = 0; j < pts.size(); ++j)
            if (std::isfinite(values[j])) {
                filling.push_back({pts[j], values[j], "space-filling point"});
                if (residualCount == 0) residualCount = static_cast<int>(sizes[j]);
            }
        std::sort(filling.begin(), filling.end(),
                  [](const Start& a, const Start& b) { return a.value < b.value; });
    }
    for (const Start& g : given)
        if (std::isfinite(g.value)) {
            std::vector<double> r;
            res.at(g.u.data(), r);
            if (residualCount == 0) residualCount = static_cast<int>(r.size());
            s.offer(g.u, g.value);
        }
    for (const Start& f : filling) s.offer(f.u, f.value);
    // a given start that is not admitted is moved towards the best admitted point found:
    // the admitted point nearest to it on that segment (bisection)
    const Start* anchor = nullptr;
    for (const Start& g : given)
        if (std::isfinite(g.value) && (!anchor || g.value < anchor->value)) anchor = &g;
    if (!anchor && !filling.empty()) anchor = &filling.front();
    std::vector<Start> starts;
    for (Start& g : given) {
        if (std::isfinite(g.value)) {
            starts.push_back(g);
            continue;
        }
        if (!anchor) continue;
        double inside = 1.0, outside = 0.0;
        std::vector<double> u(n), r;
        for (int it = 0; it < 12; ++it) {
            const double t = 0.5 * (inside + outside);
            for (std::size_t i = 0; i < n; ++i) u[i] = g.u[i] + t * (anchor->u[i] - g.u[i]);
            ++s.evaluations;
            (res.at(u.data(), r) ? inside : outside) = t;
        }
        for (std::size_t i = 0; i < n; ++i) u[i] = g.u[i] + inside * (anchor->u[i] - g.u[i]);
        ++s.evaluations;
        if (!res.at(u.data(), r)) continue;
        Start moved{u, sumOfSquares(r), g.what + " (moved inside)"};
        s.offer(moved.u, moved.value);
        out.startNotes.push_back(g.what + " moved " + num(100.0 * inside, 3) +
                                 " % of the way (in the search space) towards " + anchor->what +
                                 " to be admitted");
        starts.push_back(moved);
    }
    for (std::size_t k = 0; k < filling.size() && k < static_cast<std::size_t>(kSpaceFillingStarts);
         ++k)
        starts.push_back(filling[k]);

    // each given start runs to a tolerance (or the budget); a space-filling start first for
    // kProbeIterations, and on only when it has come within kProbeFactor of the best run
    std::vector<RunResult> runs;
    std::vector<std::string> failures;
    const std::size_t givenCount =
        starts.size() - std::min<std::size_t>(filling.size(), kSpaceFillingStarts);
    for (std::size_t k = 0; k < starts.size() && residualCount > 0; ++k) {
        if (s.stopRequested()) break;
        s.stage = "least squares from start " + std::to_string(k + 1) + " of " +
                  std::to_string(starts.size());
        s.objectiveError.clear();
        const bool probing = k >= givenCount;
        RunResult r = leastSquares(s, starts[k].u, lb, ub, residualCount,
                                   probing ? kProbeIterations : kMaxIterations);
        double bestRun = HUGE_VAL;
        for (const RunResult& o : runs) bestRun = std::min(bestRun, o.value);
        if (probing && r.outcome == FitOutcome::Budget && !s.budgetHit &&
            r.value <= kProbeFactor * bestRun)
            r = leastSquares(s, r.u, lb, ub, residualCount, kMaxIterations);
        if (r.outcome == FitOutcome::Failed)
            failures.push_back(
                s.stage + " failed: " + (s.objectiveError.empty() ? r.error : s.objectiveError));
        if (std::isfinite(r.value)) s.offer(r.u, r.value);
        // a probe left far from the best run counts as a start that did not reach it
        if (probing && r.outcome == FitOutcome::Budget && !s.budgetHit)
            r.outcome = FitOutcome::Converged;  // (its status is not the fit's: a worse run)
        runs.push_back(r);
    }
    out.starts = static_cast<int>(runs.size());
    out.evaluations = s.evaluations.load();
    const bool found = std::isfinite(s.bestValue);
    if (found) {
        out.design = res.designAt(s.bestU.data());
        out.objectiveEnd = s.bestValue;
    } else {
        out.design = problem.start;
        out.objectiveEnd = out.objectiveStart;
    }
    // never worse than the start
    if (startAdmitted && !(out.objectiveEnd < out.objectiveStart)) {
        out.design = problem.start;
        out.objectiveEnd = out.objectiveStart;
    }
    {
        std::vector<double> r;
        out.ok = res(out.design, r);
    }
    const RunResult* bestRun = nullptr;
    for (const RunResult& r : runs) {
        if (std::isfinite(r.value) && r.value <= out.objectiveEnd * (1.0 + kSameOptimum) + 1e-300)
            ++out.startsAtOptimum;
        if (std::isfinite(r.value) && (!bestRun || r.value < bestRun->value)) bestRun = &r;
    }
    for (const std::string& f : failures)
        out.optimiserError += (out.optimiserError.empty() ? "" : "; ") + f;
    out.outcome = !out.ok                                                ? FitOutcome::NoValidDesign
                  : s.cancelled                                          ? FitOutcome::Cancelled
                  : bestRun && bestRun->outcome == FitOutcome::Converged ? FitOutcome::Converged
                  : !failures.empty()                                    ? FitOutcome::Failed
                  : bestRun                                              ? bestRun->outcome
                  : s.budgetHit                                          ? FitOutcome::Budget
                                                                         : FitOutcome::Failed;
    out.cancelled = s.cancelled;
    out.converged = out.outcome == FitOutcome::Converged;
    if (out.converged) out.stopCriterion = bestRun->criterion;
    out.after = out.ok ? compareWithMeasured(out.design, data) : out.before;
    out.loopsAfter = loopFitFigures(out.design, data);
    if (out.ok) determine(res, out, lb, ub);
    for (const InputDetermination& d : out.determination)
        if (d.atLowerBound || d.atUpperBound) out.heldByBound.push_back(d.key);
    // where the inputs came from: the start's record, the freed inputs the fit moved fitted
    {
        DirectionDesign start = problem.start;
        out.design.origins = start.origins;
        for (const FreeInput& f : res.free) {
            const double before = *designInput(start, f.key),
                         after = *designInput(out.design, f.key);
            if (after != before)
                out.design.setOrigin(f.key, InputOrigin::Fitted, "start " + num(before));
        }
    }

    std::string status(fitOutcomeName(out.outcome));
    if (out.converged) status += " (" + out.stopCriterion + ")";
    if (out.outcome == FitOutcome::Budget)
        status += " after " + std::to_string(s.budget) +
                  " evaluations: the best design so far is kept; raise the budget to go on";
    if (out.outcome == FitOutcome::Failed)
        status += " (" + (out.optimiserError.empty() ? std::string("no run") : out.optimiserError) +
                  "); " + (out.ok ? "best design so far kept" : "no valid design found");
    if (out.outcome == FitOutcome::Cancelled) status += "; best design so far kept";
    if (out.starts > 0)
        status += "; " + std::to_string(out.startsAtOptimum) + " of " + std::to_string(out.starts) +
                  " starts reached the same optimum";
    if (!out.heldByBound.empty()) {
        status += "; held by a bound (the optimum may lie beyond, widen it):";
        for (const std::string& k : out.heldByBound) status += " " + k;
    }
    // a derived friction figure pressed against a physical limit (the penalty holds it)
    if (out.ok) {
        const FrictionParameters fr = calibrate(out.design).parameters.friction;
        auto near = [](double v, double limit) {
            return limit > 0.0 && std::abs(v / limit - 1.0) < 0.02;
        };
        if (fr.ffmaxN > 0.0 && near(fr.x2Mm, res.limits.minFrictionX2Mm))
            out.heldByLimit.push_back("friction x2 at its lower limit " +
                                      num(res.limits.minFrictionX2Mm) +
                                      " mm (the data ask for a sharper friction step than a "
                                      "solver should take)");
        if (fr.ffmaxN > 0.0 && near(fr.x2Mm, res.limits.maxFrictionX2Mm))
            out.heldByLimit.push_back("friction x2 at its upper limit " +
                                      num(res.limits.maxFrictionX2Mm) + " mm");
        if (near(fr.ffmaxN, res.limits.maxFfmaxN))
            out.heldByLimit.push_back("friction Ffmax at its limit " + num(res.limits.maxFfmaxN) +
                                      " N");
        for (const std::string& h : out.heldByLimit) status += "; held by a physical limit: " + h;
    }
    out.status = status;

    // the table refinements: the table corrected to its loop, the fit run again from there
    const MeasuredLoop* tableLoop = nullptr;
    if (!problem.tableLoop.empty())
        for (const MeasuredData& md : data)
            for (const MeasuredLoop& l : md.loops)
                if (l.name == problem.tableLoop && !tableLoop) tableLoop = &l;
    if (tableLoop && out.ok && out.outcome == FitOutcome::Converged &&
        out.design.elastic.kind == ElasticKind::Table) {
        int kept = 0;
        bool stillFalling = false;  // the last correction kept still lowered it by the gain
        const double first = out.objectiveEnd;
        for (int i = 0; i < kTableRefinements; ++i) {
            FitProblem again = problem;
            again.start = tableCorrectedToLoop(out.design, *tableLoop);
            again.tableLoop.clear();
            again.optionalFree.clear();
            again.optionalStart.clear();
            again.otherStarts.clear();
            again.free = res.free;
            again.maxEvaluations = problem.maxEvaluations - out.evaluations;
            if (again.maxEvaluations < 1) break;
            FitResult r2 = fitDesign(again, data, sink);
            const bool better =
                r2.ok && r2.objectiveEnd < (1.0 - kTableRefinementGain) * out.objectiveEnd;
            const bool last =
                r2.ok && r2.objectiveEnd < out.objectiveEnd && r2.outcome == FitOutcome::Converged;
            if (!better && !last) {
                out.evaluations += r2.evaluations;
                break;
            }
            keepFirstStage(out, r2);
            out = std::move(r2);
            ++kept;
            stillFalling = better;
            if (!better || out.outcome != FitOutcome::Converged) break;
        }
        out.tableStage =
            "table corrected to " + problem.tableLoop + " " + std::to_string(kept) +
            " time(s), the fit run again from each" +
            (kept ? ": the objective fell from " + num(first) + " to " + num(out.objectiveEnd)
                  : std::string(": no correction lowered the objective")) +
            (stillFalling && kept == kTableRefinements
                 ? " (stopped at " + std::to_string(kTableRefinements) +
                       " corrections, the last still lowering it by more than " +
                       num(100.0 * kTableRefinementGain) + " %)"
                 : std::string());
        out.status += "; " + out.tableStage;
    }
    // the second stage: the optional inputs freed too, from the first stage's design
    if (!problem.optionalFree.empty() && out.ok && out.outcome == FitOutcome::Converged) {
        FitProblem second = problem;
        second.start = out.design;
        for (std::size_t i = 0; i < problem.optionalFree.size(); ++i)
            if (i < problem.optionalStart.size())
                *designInput(second.start, problem.optionalFree[i].key) = problem.optionalStart[i];
        second.free = res.free;
        for (const FreeInput& f : problem.optionalFree) second.free.push_back(f);
        second.optionalFree.clear();
        second.otherStarts.clear();
        second.spaceFillingPoints = problem.spaceFillingPoints;
        second.maxEvaluations = std::max(problem.maxEvaluations - out.evaluations, 1);
        FitResult r2 = fitDesign(second, data, sink);
        std::string names;
        for (const FreeInput& f : problem.optionalFree)
            names += (names.empty() ? "" : ", ") + f.key;
        if (r2.ok && r2.objectiveEnd < (1.0 - kOptionalGain) * out.objectiveEnd) {
            r2.optionalStage = "freed " + names + ": the objective fell from " +
                               num(out.objectiveEnd) + " to " + num(r2.objectiveEnd);
            keepFirstStage(out, r2);
            r2.status += "; " + r2.optionalStage;
            out = std::move(r2);
        } else {
            out.evaluations += r2.evaluations;
            out.optionalStage = "tried " + names +
                                ": kept at the start value (the objective fell " + "by less than " +
                                num(100.0 * kOptionalGain) + " %)";
            out.status += "; " + out.optionalStage;
        }
    }
    if (sink) sink->progress(1.0, "done");
    return out;
}
}  // namespace

KelvinVoigtFit fitFractionalKelvinVoigt(const std::vector<StiffnessPoint>& points,
                                        KelvinVoigtForm form) {
    const bool withLoss = form == KelvinVoigtForm::WithFriction;
    const std::size_t minPoints = withLoss ? 3 : 2;
    if (points.size() < minPoints)
        throw InputError("", 0, 0, "",
                         "the fractional Kelvin-Voigt fit needs at least " +
                             std::to_string(minPoints) + " stiffness points (frequencies), got " +
                             std::to_string(points.size()));
    for (const StiffnessPoint& p : points) {
        if (!(p.frequencyHz > 0.0) || !(p.kDynNPerMm > 0.0) || !std::isfinite(p.lossAngleDeg))
            throw InputError(
                "", p.line, 0, "",
                "the fractional Kelvin-Voigt fit needs positive frequencies and stiffnesses");
        if (!sameAmplitude(points.front().amplitudeMm, p.amplitudeMm))
            throw InputError(
                "", p.line, 0, "",
                "the fractional Kelvin-Voigt fit takes points at one amplitude; this point is at " +
                    std::to_string(p.amplitudeMm) + " mm, the first at " +
                    std::to_string(points.front().amplitudeMm) + " mm (select one amplitude)");
    }
    // For fixed alpha the model is linear in (K', K'', b): weighted linear least squares
    // in the real and imaginary parts, then a 1-D search over alpha (eq 4.9, relative
    // weights). K'' < 0 (a loss no friction element gives) falls back to K'' = 0.
    struct Trial {
        double k = 0, loss = 0, b = 0, e = HUGE_VAL;
    };
    auto solve = [&](double alpha, bool loss) {
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        Eigen::Vector3d r = Eigen::Vector3d::Zero();
        for (const auto& p : points) {
            const std::complex<double> km = std::polar(p.kDynNPerMm, degToRad(p.lossAngleDeg));
            const double w2 = 1.0 / std::norm(km);
            const std::complex<double> g =
                std::pow(hzToRadPerS(p.frequencyHz), alpha) * std::polar(1.0, alpha * kPi / 2);
            const Eigen::Vector3d re(1.0, 0.0, g.real()), im(0.0, loss ? 1.0 : 0.0, g.imag());
            a += w2 * (re * re.transpose() + im * im.transpose());
            r += w2 * (re * km.real() + im * km.imag());
        }
        if (!loss) a(1, 1) = 1.0;  // K'' pinned at 0
        const Eigen::Vector3d x = a.ldlt().solve(r);
        Trial t{x(0), loss ? x(1) : 0.0, x(2), 0.0};
        for (const auto& p : points) {
            const std::complex<double> km = std::polar(p.kDynNPerMm, degToRad(p.lossAngleDeg));
            const std::complex<double> ks = std::complex<double>(t.k, t.loss) +
                                            t.b * std::pow(hzToRadPerS(p.frequencyHz), alpha) *
                                                std::polar(1.0, alpha * kPi / 2);
            t.e += std::norm(ks - km) / std::norm(km);
        }
        if (!std::isfinite(t.e)) t.e = HUGE_VAL;
        return t;
    };
    auto trial = [&](double alpha) {
        Trial t = solve(alpha, withLoss);
        if (withLoss && t.loss < 0.0) t = solve(alpha, false);
        if (t.b < 0.0) t.e = HUGE_VAL;
        return t;
    };
    const double bestAlpha =
        detail::minimiseOnGrid([&](double a) { return trial(a).e; }, 0.0, 1.0, 200, 1, 1e-4, 60);
    const Trial best = trial(bestAlpha);
    if (!std::isfinite(best.e))
        throw InputError("", 0, 0, "",
                         "the fractional Kelvin-Voigt fit found no law with b >= 0 (the stiffness "
                         "falls with frequency)");
    KelvinVoigtFit out;
    out.kNPerMm = best.k;
    out.lossNPerMm = best.loss;
    out.bNsAlphaPerMm = best.b;
    out.alpha = bestAlpha;
    out.residual = best.e;
    double sum = 0.0;
    for (const auto& p : points) sum += p.amplitudeMm;
    out.amplitudeMm =
        sum / static_cast<double>(points.size());  // a rig's amplitudes scatter a little
    out.points = static_cast<int>(points.size());
    return out;
}

std::vector<StiffnessPoint> stiffnessPoints(const std::vector<MeasuredData>& data) {
    std::vector<StiffnessPoint> out;
    for (const MeasuredData& m : data) {
        if (m.kind == MeasuredData::Kind::Table) {
            out.insert(out.end(), m.table.begin(), m.table.end());
            continue;
        }
        for (const MeasuredLoop& l : m.loops) {
            if (l.shape != LoopShape::Sine) continue;  // a triangle test has no single frequency
            out.push_back(
                {l.frequencyHz, l.amplitudeMm, l.harmonic.kDynNPerMm, l.harmonic.lossAngleDeg, 0});
        }
    }
    return out;
}

DirectionDesign applyKelvinVoigtFit(const DirectionDesign& start, const KelvinVoigtFit& fit,
                                    std::string* note) {
    if (!(fit.kNPerMm > 0.0) || !(fit.bNsAlphaPerMm >= 0.0) ||
        !(fit.alpha > 0.0 && fit.alpha <= 1.0))
        throw InputError(
            "", 0, 0, "",
            "the fractional Kelvin-Voigt fit has no positive K, b and alpha in (0, 1] to apply");
    if (!(fit.lossNPerMm > 0.0))
        throw InputError("", 0, 0, "",
                         "the fitted law has no rate-independent loss (K'' = 0), so nothing is "
                         "left for the friction element of "
                         "the fractional-kv routine: fit with friction (the WithFriction form) or "
                         "use a linear direction");
    DirectionDesign d = start;
    d.type = BushingType::Rubber;
    d.routine = Routine::FractionalKelvinVoigt;
    CalibrationInputs& c = d.calibration;
    if (fit.amplitudeMm > 0.0) c.amplitudeMm = fit.amplitudeMm;
    const std::complex<double> kc(fit.kNPerMm, fit.lossNPerMm);
    auto law = [&](double hz) {
        return kc + fit.bNsAlphaPerMm * std::pow(hzToRadPerS(hz), fit.alpha) *
                        std::polar(1.0, fit.alpha * kPi / 2);
    };
    const std::complex<double> kq = law(c.qsFrequencyHz), kd = law(c.frequencyHz);
    c.kQsNPerMm = std::abs(kq);
    c.phaseQsDeg = radToDeg(std::arg(kq));
    c.kDynNPerMm = std::abs(kd);
    c.phaseDynDeg = radToDeg(std::arg(kd));
    // Friction takes K + iK'' - Ke: keep at least 20 % of K for it.
    const double ke = elasticFirstHarmonicNPerMm(ElasticCurve(d.elastic), c.amplitudeMm);
    if (ke > 0.8 * fit.kNPerMm) {
        // K, c1, c2 and Kmax scaled together: the whole curve, so Ke scales exactly
        const double scale = 0.6 * fit.kNPerMm / ke;
        d.elastic.kNPerMm *= scale;
        d.elastic.c1NPerMm3 *= scale;
        d.elastic.c2NPerMm3 *= scale;
        d.elastic.kmaxNPerMm *= scale;
        d.elastic.c1NegNPerMm3 *= scale;
        d.elastic.c2NegNPerMm3 *= scale;
        d.elastic.kmaxNegNPerMm *= scale;
        d.elastic.scalePos *= scale;  // a table: both sides about its force at zero
        d.elastic.scaleNeg *= scale;
        if (note)
            *note = d.elastic.kind == ElasticKind::Table
                        ? "elastic table's forces scaled by " + std::to_string(scale) +
                              " so that the friction element keeps 40 % of the fitted K"
                        : "elastic K lowered from " + std::to_string(start.elastic.kNPerMm) +
                              " to " + std::to_string(d.elastic.kNPerMm) +
                              " N/mm (c1, c2 and Kmax in proportion) so that the friction element "
                              "keeps 40 % of the fitted K";
    }
    return d;
}

}  // namespace bushing::core
