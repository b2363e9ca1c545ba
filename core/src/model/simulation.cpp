#include "bushing/core/model/simulation.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {
// The branches a periodic response at frequency f sees: the network, or for the
// variable-frequency model the one branch matched to the law at f (its estimate of a
// steady periodic excitation is f itself). A matched pure damper comes back as cv.
std::vector<MaxwellBranch> periodicBranches(const ModelParameters& p, double frequencyHz,
                                            double& cv) {
    cv = p.viscous.cvNsPerMm;
    if (!p.variableFrequency) return p.viscous.branches;
    const MaxwellBranch b = maxwellMatchingLaw(p.viscousLaw, hzToRadPerS(frequencyHz));
    if (b.kNPerMm > 0.0) return {b};
    cv += b.cNsPerMm;
    return {};
}

// Fluid column of a hydro-bushing at the periodic solution of its exact update:
// z_N = P z_0 + S with P the product of the step matrices, so z_0 = (I - P)^{-1} S.
void addHydroPeriodic(const Model& model, const std::vector<double>& t,
                      const std::vector<double>& x, std::vector<double>& f) {
    if (!model.hasHydro()) return;
    const double kb = model.parameters().hydro.kBulgeNPerMm;
    const std::size_t n = t.size();
    auto run = [&](double y0, double v0, bool add, double& yN, double& vN) {
        double y = y0, yd = v0;
        double lastH = -1.0;
        HydroStep s{};
        if (add) f[0] += kb * (x[0] - y);
        for (std::size_t k = 1; k < n; ++k) {
            const double h = t[k] - t[k - 1];
            if (h != lastH) {
                s = model.hydroStep(h);
                lastH = h;
            }
            const double v = (x[k] - x[k - 1]) / h;
            const double y1 = s.phi[0] * y + s.phi[1] * yd + s.g0[0] * x[k - 1] + s.g1[0] * v;
            const double v1 = s.phi[2] * y + s.phi[3] * yd + s.g0[1] * x[k - 1] + s.g1[1] * v;
            y = y1;
            yd = v1;
            if (add) f[k] += kb * (x[k] - y);
        }
        yN = y;
        vN = yd;
    };
    // S from zero, and the columns of P from unit initial states
    double sy, sv, p00, p10, p01, p11;
    run(0.0, 0.0, false, sy, sv);
    double ay, av, by, bv;
    run(1.0, 0.0, false, ay, av);
    run(0.0, 1.0, false, by, bv);
    p00 = ay - sy;
    p10 = av - sv;
    p01 = by - sy;
    p11 = bv - sv;
    const double a = 1.0 - p00, b = -p01, c = -p10, d = 1.0 - p11, det = a * d - b * c;
    const double y0 = (d * sy - b * sv) / det, v0 = (-c * sy + a * sv) / det;
    double yN, vN;
    run(y0, v0, true, yN, vN);
}
// Whether times (at least 2) are uniform to 1e-6 of the step: what the Grunwald-Letnikov
// sum needs (times written with ten significant digits are, jittering rig clocks are not).
bool isUniform(const std::vector<double>& t) {
    const std::size_t m = t.size() - 1;
    const double h = (t[m] - t[0]) / static_cast<double>(m);
    for (std::size_t k = 1; k <= m; ++k)
        if (std::abs((t[k] - t[k - 1]) - h) > 1e-6 * h) return false;
    return true;
}
// The step of uniformly sampled times; periodic responses need it (simulatePeriodic).
double uniformStepS(const std::vector<double>& t) {
    if (!isUniform(t))
        throw std::invalid_argument(
            "the periodic response of a fractional spring-pot needs uniformly sampled time");
    return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

// Spring-pot at the periodic steady state of the Grunwald-Letnikov operator (infinite
// memory): each harmonic q of the period's m uniform samples is multiplied by the
// operator's transfer b h^-alpha (1 - e^{-i 2 pi q / m})^alpha, the same transfer the
// steady loop uses at its fundamental. Needs uniform steps, as the GL sum does.
void addSpringPotPeriodic(const SpringPotParameters& sp, const std::vector<double>& t,
                          const std::vector<double>& x, std::vector<double>& f) {
    if (!(sp.bNsAlphaPerMm > 0.0)) return;
    const std::size_t m = t.size() - 1;
    const double h = uniformStepS(t);
    Eigen::FFT<double> fft;
    const std::vector<double> period(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(m));
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, period);  // full length m
    const double scale = sp.bNsAlphaPerMm * std::pow(h, -sp.alpha);
    for (std::size_t q = 0; q < m; ++q) {
        const double th = 2.0 * kPi * static_cast<double>(q) / static_cast<double>(m);
        // (1 - e^{-i th})^alpha on the principal branch; conjugate-symmetric in q
        spectrum[q] *= scale * std::pow(1.0 - std::polar(1.0, -th), sp.alpha);
    }
    spectrum[0] = 0.0;
    if (m % 2 == 0) spectrum[m / 2] = std::real(spectrum[m / 2]);  // keep the Nyquist term real
    std::vector<double> out;
    fft.inv(out, spectrum);
    for (std::size_t k = 0; k < m; ++k) f[k] += out[k];
    f[m] += out[0];
}

// Maxwell branches at the periodic solution of the exact update: each branch's force y
// follows y_k = d y_{k-1} + c (1 - d) v_k (d = e^{-h/tau}, v_k the step's mean velocity), and
// the periodic start is y_0 = S / (1 - e^{-T/tau}) with S the end of a pass from y = 0; the
// periodic pass is then the pass from 0 plus y_0 d^k. On steps of one length (to 1e-9, as a
// reconstructed period's k / (n f) are to round-off; one decay then differs from a step's own
// by less than 1e-9 h / tau) every branch advances in the same loop over the samples,
// branches in the inner loop (independent recurrences the compiler vectorises); otherwise
// branch by branch with each step's own decay.
void addMaxwellPeriodic(const std::vector<MaxwellBranch>& branches, const std::vector<double>& t,
                        const std::vector<double>& x, std::vector<double>& f) {
    const std::size_t n = t.size();
    const double period = t[n - 1] - t[0];
    const double h = period / static_cast<double>(n - 1);
    bool uniform = true;
    for (std::size_t k = 1; k < n && uniform; ++k)
        uniform = std::abs((t[k] - t[k - 1]) - h) <= 1e-9 * h;
    if (!uniform) {
        for (const auto& b : branches) {
            const double tau = b.tauS();
            double y = 0.0;
            for (int pass = 0; pass < 2; ++pass) {
                for (std::size_t k = 1; k < n; ++k) {
                    const double hk = t[k] - t[k - 1];
                    y = maxwellUpdate(y, std::exp(-hk / tau), b.cNsPerMm, (x[k] - x[k - 1]) / hk);
                    if (pass == 1) f[k] += y;
                }
                if (pass == 0) {
                    y = y / -std::expm1(-period / tau);  // F_0 = S / (1 - e^{-T/tau})
                    f[0] += y;
                }
            }
        }
        return;
    }
    const std::size_t nb = branches.size();
    std::vector<double> decay(nb), gain(nb), y(nb, 0.0), power(nb, 1.0), start(nb);
    for (std::size_t b = 0; b < nb; ++b) {
        const double tau = branches[b].tauS();
        decay[b] = std::exp(-h / tau);
        gain[b] = branches[b].cNsPerMm * (1.0 - decay[b]) / h;  // times the step's dx
    }
    // the pass from y = 0 (its sum over branches into f)
    for (std::size_t k = 1; k < n; ++k) {
        const double dx = x[k] - x[k - 1];
        double sum = 0.0;
        for (std::size_t b = 0; b < nb; ++b) {
            y[b] = y[b] * decay[b] + gain[b] * dx;
            sum += y[b];
        }
        f[k] += sum;
    }
    double sum0 = 0.0;
    for (std::size_t b = 0; b < nb; ++b) {
        start[b] = y[b] / -std::expm1(-period / branches[b].tauS());
        sum0 += start[b];
    }
    f[0] += sum0;
    // plus each branch's periodic start decaying along the period
    for (std::size_t k = 1; k < n; ++k) {
        double sum = 0.0;
        for (std::size_t b = 0; b < nb; ++b) {
            power[b] *= decay[b];
            sum += start[b] * power[b];
        }
        f[k] += sum;
    }
}

}  // namespace

LoopResult simulateSteadyLoop(const Model& model, double amplitudeMm, double frequencyHz,
                              int pointsPerCycle) {
    const ModelParameters& p = model.parameters();
    const int n = std::max(16, (pointsPerCycle + 3) / 4 * 4);
    const double period = 1.0 / frequencyHz;
    const double h = period / n;
    const double w = hzToRadPerS(frequencyHz);
    const double x0 = amplitudeMm;

    LoopResult r;
    r.amplitudeMm = x0;
    r.frequencyHz = frequencyHz;
    r.timeS.resize(n + 1);
    r.displacementMm.resize(n + 1);
    r.forceN.assign(n + 1, 0.0);
    std::vector<double> vel(n + 1);
    for (int k = 0; k <= n; ++k) {
        const double th = 2.0 * kPi * k / n;
        r.timeS[k] = k * h;
        r.displacementMm[k] = x0 * std::sin(th);
        vel[k] = x0 * w * std::cos(th);
    }
    // exact turning points and closure
    r.displacementMm[n / 4] = x0;
    r.displacementMm[3 * n / 4] = -x0;
    r.displacementMm[0] = r.displacementMm[n / 2] = r.displacementMm[n] = 0.0;

    // elastic + friction (friction starts on its steady loop, eq 4.4)
    double cv = 0.0;
    const std::vector<MaxwellBranch> branches = periodicBranches(p, frequencyHz, cv);
    BergState fs = bergSteadyStateAscending(p.friction, x0);
    for (int k = 0; k <= n; ++k) {
        const double ff = k == 0 ? fs.lastForceN : bergStep(p.friction, fs, r.displacementMm[k]);
        r.forceN[k] = model.elastic().forceN(r.displacementMm[k]) + ff + cv * vel[k];
    }
    // Maxwell branches at the periodic solution of their exact discrete update
    for (const auto& b : branches) {
        const double tau = b.tauS();
        const double decay = std::exp(-h / tau);
        const double gain = -std::expm1(-h / tau) * b.cNsPerMm / h;  // times dx
        double y = 0.0;
        for (int k = 1; k <= n; ++k)
            y = y * decay + gain * (r.displacementMm[k] - r.displacementMm[k - 1]);
        y = y / -std::expm1(-period / tau);  // F_0 = S / (1 - e^{-T/tau})
        r.forceN[0] += y;
        for (int k = 1; k <= n; ++k) {
            y = y * decay + gain * (r.displacementMm[k] - r.displacementMm[k - 1]);
            r.forceN[k] += y;
        }
    }
    addHydroPeriodic(model, r.timeS, r.displacementMm, r.forceN);
    // spring-pot: steady state of the Grunwald-Letnikov operator, transfer
    // b h^-alpha (1 - e^{-i w h})^alpha
    if (p.springPot.bNsAlphaPerMm > 0.0) {
        const std::complex<double> hgl = p.springPot.bNsAlphaPerMm *
                                         std::pow(h, -p.springPot.alpha) *
                                         std::pow(1.0 - std::polar(1.0, -w * h), p.springPot.alpha);
        for (int k = 0; k <= n; ++k)
            r.forceN[k] += std::imag(hgl * x0 * std::polar(1.0, 2.0 * kPi * k / n));
    }
    r.harmonic = analyseCycle(r.timeS, r.displacementMm, r.forceN, frequencyHz);
    r.closureErrorN = std::abs(r.forceN[n] - r.forceN[0]);
    for (double f : r.forceN) r.peakForceN = std::max(r.peakForceN, std::abs(f));
    return r;
}

std::vector<double> simulateHistory(const Model& model, const std::vector<double>& t,
                                    const std::vector<double>& x) {
    if (t.size() != x.size()) throw std::invalid_argument("time and displacement differ in length");
    const std::size_t n = t.size();
    std::vector<double> f(n, 0.0);
    if (n == 0) return f;
    for (std::size_t k = 1; k < n; ++k)
        if (!(t[k] > t[k - 1])) throw std::invalid_argument("time must increase strictly");
    // 3-point derivative for the parallel damper (one-sided at the ends)
    std::vector<double> v(n, 0.0);
    for (std::size_t k = 0; k < n && n > 1; ++k) {
        if (k == 0) {
            v[k] = (x[1] - x[0]) / (t[1] - t[0]);
        } else if (k == n - 1) {
            v[k] = (x[k] - x[k - 1]) / (t[k] - t[k - 1]);
        } else {
            const double hm = t[k] - t[k - 1], hp = t[k + 1] - t[k];
            v[k] = ((x[k + 1] - x[k]) / hp * hm + (x[k] - x[k - 1]) / hm * hp) / (hm + hp);
        }
    }
    const SpringPotParameters& sp = model.parameters().springPot;
    const SpringPotMethod method = springPotMethodFor(model, t);
    if (method == SpringPotMethod::MaxwellNetwork)
        return simulateHistory(withSpringPotRealised(model), t, x);
    ModelState s = model.initialState(t[0], x[0]);
    for (std::size_t k = 0; k < n; ++k) f[k] = model.step(s, t[k], x[k], v[k]);
    if (method == SpringPotMethod::GrunwaldLetnikov && n > 1) {
        GrunwaldLetnikov gl(sp, (t[n - 1] - t[0]) / static_cast<double>(n - 1), n);
        for (std::size_t k = 0; k < n; ++k) f[k] += gl.step(x[k] - x[0]);
    }
    return f;
}

SpringPotMethod springPotMethodFor(const Model& model, const std::vector<double>& timeS) {
    if (!(model.parameters().springPot.bNsAlphaPerMm > 0.0)) return SpringPotMethod::None;
    if (timeS.size() < 2) return SpringPotMethod::GrunwaldLetnikov;
    return isUniform(timeS) ? SpringPotMethod::GrunwaldLetnikov : SpringPotMethod::MaxwellNetwork;
}

std::string springPotMethodNote(SpringPotMethod m) {
    switch (m) {
        case SpringPotMethod::None:
            return "";
        case SpringPotMethod::GrunwaldLetnikov:
            return "spring-pot b*D^alpha x by the Grunwald-Letnikov sum (uniform time steps)";
        case SpringPotMethod::MaxwellNetwork:
            return "spring-pot b*D^alpha x by its Maxwell-branch realisation, as the solver "
                   "library runs it (non-uniform time steps)";
    }
    return "";
}

Model withSpringPotRealised(const Model& model) {
    ModelParameters q = model.parameters();
    const SpringPotParameters& sp = q.springPot;
    const ViscousNetwork net = realizeFractionalLaw({sp.alpha, sp.bNsAlphaPerMm}, q.realization);
    q.viscous.branches.insert(q.viscous.branches.end(), net.branches.begin(), net.branches.end());
    q.viscous.cvNsPerMm += net.cvNsPerMm;
    q.springPot.bNsAlphaPerMm = 0.0;
    return Model(std::move(q));
}

std::string springPotHeaderLine(SpringPotMethod m) {
    const std::string note = springPotMethodNote(m);
    return note.empty() ? std::string() : "# " + note + "\n";
}

std::vector<double> simulatePeriodic(const Model& model, const std::vector<double>& t,
                                     const std::vector<double>& x, int warmupCycles) {
    const std::size_t n = t.size();
    if (n < 3 || x.size() != n) throw std::invalid_argument("a period needs at least 3 samples");
    for (std::size_t k = 1; k < n; ++k)
        if (!(t[k] > t[k - 1])) throw std::invalid_argument("time must increase strictly");
    if (springPotMethodFor(model, t) == SpringPotMethod::MaxwellNetwork)
        return simulatePeriodic(withSpringPotRealised(model), t, x, warmupCycles);
    const ModelParameters& p = model.parameters();
    const double period = t[n - 1] - t[0];
    std::vector<double> f(n, 0.0);
    // friction: start at the lowest sample on the steady major loop of the period's range
    // (Berg's loop is point-symmetric, so its lower turning force is -Ff0(range / 2),
    // eq 4.4), then warm-up periods for the minor loops, then the returned one
    const std::size_t m = n - 1;  // samples per period (x[m] == x[0])
    std::size_t kmin = 0, kmax = 0;
    for (std::size_t k = 1; k < m; ++k) {
        if (x[k] < x[kmin]) kmin = k;
        if (x[k] > x[kmax]) kmax = k;
    }
    BergState fs;
    fs.xsMm = fs.lastXMm = x[kmin];
    fs.ffsN = fs.lastForceN = -bergSteadyPeakForceN(p.friction, 0.5 * (x[kmax] - x[kmin]));
    fs.direction = -1;
    for (int c = 0; c <= std::max(warmupCycles, 1); ++c)
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t k = (kmin + j) % m;
            const double ff = bergStep(p.friction, fs, x[k]);
            if (c == std::max(warmupCycles, 1)) f[k] = ff;
        }
    f[m] = f[0];
    // elastic and damper (periodic 3-point derivative)
    double cv = 0.0;
    const std::vector<MaxwellBranch> branches = periodicBranches(p, 1.0 / period, cv);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t km = k == 0 ? n - 2 : k - 1, kp = k == n - 1 ? 1 : k + 1;
        const double hm = k == 0 ? t[n - 1] - t[n - 2] : t[k] - t[k - 1];
        const double hp = k == n - 1 ? t[1] - t[0] : t[k + 1] - t[k];
        const double v = ((x[kp] - x[k]) / hp * hm + (x[k] - x[km]) / hm * hp) / (hm + hp);
        f[k] += model.elastic().forceN(x[k]) + cv * v;
    }
    addHydroPeriodic(model, t, x, f);
    addMaxwellPeriodic(branches, t, x, f);
    addSpringPotPeriodic(p.springPot, t, x, f);
    return f;
}

std::vector<SweepPoint> frequencySweep(const Model& model, double amplitudeMm,
                                       const std::vector<double>& frequenciesHz) {
    const std::complex<double> kri = model.rateIndependentStiffnessNPerMm(amplitudeMm);
    std::vector<SweepPoint> out;
    out.reserve(frequenciesHz.size());
    for (double f : frequenciesHz) {
        const std::complex<double> k = kri + model.viscousStiffnessNPerMm(hzToRadPerS(f));
        out.push_back({f, k, std::abs(k), lossAngleDeg(k)});
    }
    return out;
}

std::vector<SweepPoint> frequencySweepTimeDomain(const Model& model, double amplitudeMm,
                                                 const std::vector<double>& frequenciesHz,
                                                 int pointsPerCycle) {
    std::vector<SweepPoint> out;
    out.reserve(frequenciesHz.size());
    for (double f : frequenciesHz) {
        const LoopResult l = simulateSteadyLoop(model, amplitudeMm, f, pointsPerCycle);
        out.push_back({f, l.harmonic.kStarNPerMm, l.harmonic.kDynNPerMm, l.harmonic.lossAngleDeg});
    }
    return out;
}

std::vector<double> logSpace(double from, double to, int count) {
    std::vector<double> v;
    if (count <= 0) return v;
    if (count == 1) return {from};
    for (int i = 0; i < count; ++i)
        v.push_back(from * std::pow(to / from, static_cast<double>(i) / (count - 1)));
    return v;
}

std::vector<double> linSpace(double from, double to, int count) {
    std::vector<double> v;
    if (count <= 0) return v;
    if (count == 1) return {from};
    for (int i = 0; i < count; ++i) v.push_back(from + (to - from) * i / (count - 1));
    return v;
}

}  // namespace bushing::core
