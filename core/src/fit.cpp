#include "bushing/core/fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <nlopt.hpp>

#include "bushing/core/elastic.hpp"
#include "bushing/core/inputs.hpp"

#include "bushing/core/simulation.hpp"
#include "bushing/core/units.hpp"

namespace bushing::core {

namespace {

// Angles are searched linearly, everything else (positive) on a log scale.
bool isPhase(const std::string& key) {
    const InputDef* in = findInput(key);
    return in && in->unit == UnitKind::Angle;
}

struct Context {
    const FitProblem* problem = nullptr;
    const std::vector<MeasuredData>* data = nullptr;
    std::vector<FreeInput> free;
    ProgressSink* sink = nullptr;
    int evaluations = 0;
    int budget = 1;
    std::string stage;
    DirectionDesign best;
    double bestValue = HUGE_VAL;
    std::string objectiveError;  // what the objective threw (NLopt reports only "failure")
};

double toSearch(const std::string& key, double v) {
    return isPhase(key) ? v : std::log(v);
}
double fromSearch(const std::string& key, double u) {
    return isPhase(key) ? u : std::exp(u);
}

DirectionDesign designAt(const Context& c, const std::vector<double>& u) {
    DirectionDesign d = c.problem->start;
    for (std::size_t i = 0; i < c.free.size(); ++i)
        *designInput(d, c.free[i].key) = fromSearch(c.free[i].key, u[i]);
    return d;
}

double objectiveOf(const DirectionDesign& d, const std::vector<MeasuredData>& data,
                   FitObjective obj) {
    const CalibrationResult cal = calibrate(d);
    if (!cal.ok()) return HUGE_VAL;
    const Model m(cal.parameters);
    double sum = 0.0;
    for (const MeasuredData& md : data) {
        for (const MeasuredLoop& l : md.loops) {
            if (obj == FitObjective::ComplexStiffness && l.shape == LoopShape::Sine) {
                const auto k =
                    m.equivalentStiffnessNPerMm(hzToRadPerS(l.frequencyHz), l.amplitudeMm);
                sum += std::norm(k - l.harmonic.kStarNPerMm) / std::norm(l.harmonic.kStarNPerMm);
            } else {
                const double rms = modelResponse(m, l).rmsForceErrorPct / 100.0;
                sum += rms * rms;
            }
        }
        for (const StiffnessPoint& p : md.table) {
            const double a = p.amplitudeMm > 0.0 ? p.amplitudeMm : d.calibration.amplitudeMm;
            const auto k = m.equivalentStiffnessNPerMm(hzToRadPerS(p.frequencyHz), a);
            const auto km = std::polar(p.kDynNPerMm, degToRad(p.lossAngleDeg));
            sum += std::norm(k - km) / std::norm(km);
        }
    }
    return sum;
}

double nloptObjective(const std::vector<double>& u, std::vector<double>& /*grad*/, void* data) {
    Context& c = *static_cast<Context*>(data);
    // a cancelled fit evaluates nothing more (some NLopt algorithms finish their
    // current population before they look at the stop flag)
    if (c.sink && c.sink->cancelRequested()) throw nlopt::forced_stop();
    ++c.evaluations;
    try {
        if (c.sink)
            c.sink->progress(std::min(1.0, static_cast<double>(c.evaluations) / c.budget), c.stage);
        const DirectionDesign d = designAt(c, u);
        const double v = objectiveOf(d, *c.data, c.problem->objective);
        if (v < c.bestValue) {
            c.bestValue = v;
            c.best = d;
        }
        // a finite penalty keeps the search away from invalid corners
        return std::isfinite(v) ? v : 1e30;
    } catch (const std::exception& e) {
        // NLopt stops the pass and rethrows it as a bare "nlopt failure": keep the reason
        c.objectiveError = e.what();
        throw;
    }
}

// Runs one pass (`run` sets the optimiser up and calls optimize); "" when it ended by a
// stopping criterion or was cancelled, else why it failed. `what` names the pass.
template <class Run>
std::string runPass(Context& c, const std::string& what, Run&& run) {
    c.stage = what;
    c.objectiveError.clear();
    try {
        const nlopt::result r = run();
        // the C++ interface throws for NLopt's negative codes; this guards against a
        // version that returns them instead
        if (r < 0) return what + " failed (NLopt code " + std::to_string(r) + ")";
        return "";
    } catch (const nlopt::forced_stop&) {
        return "";  // cancelled: reported as such, not as a failure
    } catch (const nlopt::roundoff_limited&) {
        return what + " failed: roundoff errors limited the progress";
    } catch (const std::exception& e) {
        return what + " failed: " + (c.objectiveError.empty() ? e.what() : c.objectiveError);
    }
}

}  // namespace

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
        if (key == "calibration.frequency_hz" || key == "calibration.qs_frequency_hz" ||
            key == "calibration.amplitude")
            continue;
        if (key == "elastic.x1" || key == "elastic.x2" || key == "elastic.c1" ||
            key == "elastic.c2" || key == "elastic.kmax")
            continue;
        out.push_back({key, 0.0, 0.0});
    }
    return out;
}

FitResult fitDesign(const FitProblem& problem, const std::vector<MeasuredData>& data,
                    ProgressSink* sink) {
    std::size_t tests = 0;
    for (const auto& d : data) tests += d.loops.size() + d.table.size();
    if (tests == 0) throw InputError("", 0, 0, "", "no measured tests to fit");
    const CalibrationResult startCal = calibrate(problem.start);
    if (!startCal.ok())
        throw InputError("", 0, 0, "", "the start design has errors; fix them before fitting");
    Context c;
    c.problem = &problem;
    c.data = &data;
    c.free = problem.free.empty() ? defaultFreeInputs(problem.start) : problem.free;
    c.sink = sink;
    DirectionDesign probe = problem.start;
    std::vector<double> lb, ub, u0;
    for (FreeInput& f : c.free) {
        double* v = designInput(probe, f.key);
        if (!v) throw InputError("", 0, 0, f.key, "not a design input that can be fitted");
        if (f.lower == 0.0 && f.upper == 0.0) f = withDefaultBounds(problem.start, f.key);
        if (!(f.lower > 0.0 && f.upper > f.lower))
            throw InputError("", 0, 0, f.key, "bounds must satisfy 0 < lower < upper");
        const double start = std::clamp(*v, f.lower, f.upper);
        lb.push_back(toSearch(f.key, f.lower));
        ub.push_back(toSearch(f.key, f.upper));
        u0.push_back(toSearch(f.key, start));
    }
    FitResult res;
    res.free = c.free;
    res.before = compareWithMeasured(problem.start, data);
    res.objectiveStart = objectiveOf(problem.start, data, problem.objective);
    c.best = problem.start;
    c.bestValue = res.objectiveStart;
    const unsigned n = static_cast<unsigned>(c.free.size());
    c.budget = std::max(problem.maxEvaluations, 20);
    const int globalEvals = c.budget * 2 / 5;
    // A failed pass keeps the best point found so far; the next pass (or the result)
    // starts from it, and the result reports the failure.
    std::vector<std::string> failures;
    const std::string global = runPass(c, "global search", [&] {
        nlopt::opt opt(nlopt::GN_CRS2_LM, n);
        opt.set_lower_bounds(lb);
        opt.set_upper_bounds(ub);
        opt.set_min_objective(nloptObjective, &c);
        opt.set_maxeval(globalEvals);
        opt.set_population(10 * (n + 1));
        nlopt::srand(20261213);
        std::vector<double> u = u0;
        double f = 0.0;
        return opt.optimize(u, f);
    });
    if (!global.empty()) failures.push_back(global);
    const bool cancelledEarly = sink && sink->cancelRequested();
    if (!cancelledEarly) {
        const std::string local = runPass(c, "local refinement", [&] {
            nlopt::opt opt(nlopt::LN_BOBYQA, n);
            opt.set_lower_bounds(lb);
            opt.set_upper_bounds(ub);
            opt.set_min_objective(nloptObjective, &c);
            opt.set_maxeval(c.budget - c.evaluations > 10 ? c.budget - c.evaluations : 10);
            opt.set_xtol_rel(1e-7);
            opt.set_ftol_rel(1e-10);
            std::vector<double> u;
            for (std::size_t i = 0; i < n; ++i)
                u.push_back(toSearch(c.free[i].key, *designInput(c.best, c.free[i].key)));
            double f = 0.0;
            return opt.optimize(u, f);
        });
        if (!local.empty()) failures.push_back(local);
    }
    res.cancelled = sink && sink->cancelRequested();
    res.evaluations = c.evaluations;
    res.design = c.best;
    res.objectiveEnd = c.bestValue;
    res.ok = calibrate(res.design).ok();
    for (const std::string& f : failures)
        res.optimiserError += (res.optimiserError.empty() ? "" : "; ") + f;
    res.converged = !res.cancelled && failures.empty();
    res.after = compareWithMeasured(res.ok ? res.design : problem.start, data);
    res.status = res.cancelled ? "cancelled; best design so far kept"
                 : !res.optimiserError.empty()
                     ? "optimiser failed (" + res.optimiserError + "); " +
                           (res.ok ? "best design so far kept" : "no valid design found")
                 : res.ok ? "converged"
                          : "no valid design found";
    if (sink) sink->progress(1.0, "done");
    return res;
}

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
    double bestAlpha = 0.0;
    Trial best;
    for (int i = 1; i <= 200; ++i) {
        const double alpha = i / 200.0;
        const Trial t = trial(alpha);
        if (t.e < best.e) best = t, bestAlpha = alpha;
    }
    if (!std::isfinite(best.e))
        throw InputError("", 0, 0, "",
                         "the fractional Kelvin-Voigt fit found no law with b >= 0 (the stiffness "
                         "falls with frequency)");
    // golden-section refinement around the grid optimum
    double lo = std::max(1e-4, bestAlpha - 0.005), hi = std::min(1.0, bestAlpha + 0.005);
    for (int it = 0; it < 60; ++it) {
        const double m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
        if (trial(m1).e < trial(m2).e)
            hi = m2;
        else
            lo = m1;
    }
    const double a = 0.5 * (lo + hi);
    const Trial t = trial(a);
    if (t.e < best.e) best = t, bestAlpha = a;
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
        if (note)
            *note = "elastic K lowered from " + std::to_string(start.elastic.kNPerMm) + " to " +
                    std::to_string(d.elastic.kNPerMm) +
                    " N/mm (c1, c2 and Kmax in proportion) so that the friction element keeps 40 % "
                    "of the fitted K";
    }
    return d;
}

}  // namespace bushing::core
