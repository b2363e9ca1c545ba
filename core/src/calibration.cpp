#include "bushing/core/calibration.hpp"

#include <cmath>
#include <cstdio>
#include <functional>

#include "bushing/core/units.hpp"
#include "bushing/core/validity.hpp"

namespace bushing::core {

namespace {

using cplx = std::complex<double>;

const char* kFcal = "calibration.frequency_hz";
const char* kFqs = "calibration.qs_frequency_hz";
const char* kAmp = "calibration.amplitude";
const char* kKqs = "calibration.k_qs";
const char* kPqs = "calibration.phase_qs_deg";
const char* kKdyn = "calibration.k_dyn";
const char* kPdyn = "calibration.phase_dyn_deg";
const char* kFfmax = "calibration.ffmax";
const char* kKmaxF = "calibration.kmax_friction";
const char* kEk = "elastic.k";
const char* kEx1 = "elastic.x1";
const char* kEx2 = "elastic.x2";
const char* kEc1 = "elastic.c1";
const char* kEc2 = "elastic.c2";
const char* kEkmax = "elastic.kmax";
const char* kBranches = "viscous.branches";

std::string num(double v, int digits = 4) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

Issue error(std::vector<std::string> inputs, std::string msg) {
    return {Severity::Error, std::move(inputs), std::move(msg)};
}
Issue warning(std::vector<std::string> inputs, std::string msg) {
    return {Severity::Warning, std::move(inputs), std::move(msg)};
}

bool uses(Routine r, const std::string& key) {
    for (const auto& k : routineInputs(r))
        if (k == key) return true;
    return false;
}

// Root of a monotonically increasing g(s) = target on s in [lo, hi] (log bisection).
double solveLogMonotone(const std::function<double(double)>& g, double target, double lo = 1e-9,
                        double hi = 1e9) {
    double a = std::log(lo), b = std::log(hi);
    for (int i = 0; i < 200 && b - a > 1e-15 * std::max(1.0, std::abs(a)); ++i) {
        const double m = 0.5 * (a + b);
        if (g(std::exp(m)) < target)
            a = m;
        else
            b = m;
    }
    return std::exp(0.5 * (a + b));
}

// Basic range checks: every input the routine uses positive and finite, and the rules
// that need no model.
void checkInputs(const DirectionDesign& d, std::vector<Issue>& out) {
    const CalibrationInputs& c = d.calibration;
    const ElasticParameters& e = d.elastic;
    struct Pos {
        const char* key;
        double v;
        const char* what;
    };
    const Pos positives[] = {
        {kFcal, c.frequencyHz, "calibration frequency f_cal"},
        {kFqs, c.qsFrequencyHz, "quasi-static frequency f_qs"},
        {kAmp, c.amplitudeMm, "calibration amplitude x0"},
        {kKqs, c.kQsNPerMm, "quasi-static stiffness K_qs"},
        {kKdyn, c.kDynNPerMm, "dynamic stiffness K_dyn"},
        {kFfmax, c.ffmaxN, "maximum friction force Ffmax"},
        {kKmaxF, c.kmaxFrictionNPerMm, "friction Kmax"},
        {kEk, e.kNPerMm, "elastic stiffness K"},
        {kEx2, e.x2Mm, "elastic x2"},
        {kEkmax, e.kmaxNPerMm, "elastic Kmax"},
    };
    for (const auto& p : positives) {
        if (!uses(d.routine, p.key)) continue;
        if (!std::isfinite(p.v))
            out.push_back(
                error({p.key}, std::string(p.what) + " is not a finite number: enter a value."));
        else if (!(p.v > 0.0))
            out.push_back(error({p.key}, std::string(p.what) + " must be positive (it is " +
                                             num(p.v) + "): raise it."));
    }
    struct NonNeg {
        const char* key;
        double v;
        const char* what;
    };
    const NonNeg nonneg[] = {{kEx1, e.x1Mm, "elastic x1"},
                             {kEc1, e.c1NPerMm3, "elastic c1"},
                             {kEc2, e.c2NPerMm3, "elastic c2"}};
    for (const auto& p : nonneg) {
        if (!std::isfinite(p.v))
            out.push_back(
                error({p.key}, std::string(p.what) + " is not a finite number: enter a value."));
        else if (p.v < 0.0)
            out.push_back(error({p.key}, std::string(p.what) + " must not be negative (it is " +
                                             num(p.v) + "): raise it to 0 or more."));
    }
    for (auto [key, v, what] : {std::tuple{kPqs, c.phaseQsDeg, "quasi-static phase phi_qs"},
                                std::tuple{kPdyn, c.phaseDynDeg, "dynamic phase phi_dyn"}}) {
        if (!uses(d.routine, key)) continue;
        if (!std::isfinite(v))
            out.push_back(
                error({key}, std::string(what) + " is not a finite number: enter a value."));
        else if (!(v > 0.0 && v < 90.0))
            out.push_back(error({key}, std::string(what) +
                                           " must lie between 0 and 90 deg (it is " + num(v) +
                                           "): change it."));
    }
    if (d.viscousBranches < 2 || d.viscousBranches > 40)
        out.push_back(
            error({kBranches}, "the viscous network needs 2 to 40 Maxwell branches (it has " +
                                   std::to_string(d.viscousBranches) + ")."));
    if (hasErrors(out)) return;

    if (!(c.qsFrequencyHz < c.frequencyHz))
        out.push_back(
            error({kFqs, kFcal}, "quasi-static frequency f_qs (" + num(c.qsFrequencyHz) +
                                     " Hz) must be below the calibration frequency f_cal (" +
                                     num(c.frequencyHz) + " Hz): lower f_qs or raise f_cal."));
    if (!(e.x1Mm < e.x2Mm))
        out.push_back(error({kEx1, kEx2}, "elastic x1 (" + num(e.x1Mm) +
                                              " mm) must be below elastic x2 (" + num(e.x2Mm) +
                                              " mm): lower x1 or raise x2."));
    if (e.kmaxNPerMm < e.kNPerMm)
        out.push_back(
            error({kEkmax, kEk}, "elastic Kmax (" + num(e.kmaxNPerMm) +
                                     " N/mm) must not be below the elastic stiffness K (" +
                                     num(e.kNPerMm) + " N/mm): raise Kmax to at least " +
                                     num(e.kNPerMm) + " N/mm."));
    const bool usesQsPhase = uses(d.routine, kPqs);
    const bool usesKqs = uses(d.routine, kKqs);
    if (usesQsPhase && !(c.phaseDynDeg > c.phaseQsDeg))
        out.push_back(
            error({kPdyn, kPqs},
                  "dynamic phase phi_dyn (" + num(c.phaseDynDeg) +
                      " deg) must exceed the quasi-static phase phi_qs (" + num(c.phaseQsDeg) +
                      " deg): the dynamic point must add damping. Raise phi_dyn or lower phi_qs."));
    if (usesKqs && !(c.kDynNPerMm > c.kQsNPerMm))
        out.push_back(
            error({kKdyn, kKqs},
                  "dynamic stiffness K_dyn (" + num(c.kDynNPerMm) +
                      " N/mm) must exceed the quasi-static stiffness K_qs (" + num(c.kQsNPerMm) +
                      " N/mm): the dynamic point must add stiffness. Raise K_dyn or lower K_qs."));
}

// Viscous law through a target at f_cal; error issues if not realisable with
// non-negative k_i, c_i (0 < arg T <= 90 deg).
bool checkViscousTarget(cplx tv, const std::string& source, std::vector<std::string> inputs,
                        const std::string& remedyStiffness, const std::string& remedyDamping,
                        std::vector<Issue>& out) {
    bool ok = true;
    if (!(tv.imag() > 0.0)) {
        out.push_back(
            error(inputs, "no damping is left for the viscous network at f_cal: " + source +
                              " already gives " + num(-tv.imag() + 0.0) +
                              " N/mm more out-of-phase stiffness than the dynamic point has. " +
                              remedyDamping));
        ok = false;
    }
    if (!(tv.real() >= 0.0)) {
        out.push_back(error(
            inputs,
            "the viscous network would need negative in-phase stiffness at f_cal (" +
                num(tv.real()) + " N/mm), which no spring-damper network has: " + source +
                " already exceeds the dynamic point's in-phase stiffness K_dyn*cos(phi_dyn). " +
                remedyStiffness));
        ok = false;
    }
    return ok;
}

ModelParameters realise(const DirectionDesign& d, const FractionalLaw& law) {
    ModelParameters mp;
    mp.elastic = d.elastic;
    mp.viscousLaw = law;
    mp.realization = defaultRealization(d.calibration.qsFrequencyHz, d.calibration.frequencyHz);
    mp.realization.branchCount = d.viscousBranches;
    mp.viscous = realizeFractionalLaw(law, mp.realization);
    return mp;
}

// Pure power-law estimate of the viscous stiffness at f_qs that the exact routine's
// dynamic point implies: K_v(qs) = dK * r / (1 - r), r = (f_qs/f_cal)^alpha.
cplx lawViscousAtQs(const CalibrationInputs& c, double phaseDynDeg, double kDyn) {
    const cplx kq = std::polar(c.kQsNPerMm, degToRad(c.phaseQsDeg));
    const cplx dk = std::polar(kDyn, degToRad(phaseDynDeg)) - kq;
    const double alpha = 2.0 * std::arg(dk) / kPi;
    const double r = std::pow(c.qsFrequencyHz / c.frequencyHz, alpha);
    return dk * r / (1.0 - r);
}

// Exact routine: suggestions for the dynamic point that leave room for friction.
std::string exactRemedy(const CalibrationInputs& c, double ke) {
    auto feasible = [&](double phaseDyn, double kDyn) {
        const cplx kq = std::polar(c.kQsNPerMm, degToRad(c.phaseQsDeg));
        const cplx dk = std::polar(kDyn, degToRad(phaseDyn)) - kq;
        if (!(dk.imag() > 0.0 && dk.real() > 0.0)) return false;
        const cplx tf = kq - ke - lawViscousAtQs(c, phaseDyn, kDyn);
        return tf.real() > 0.0 && tf.imag() > 0.0;
    };
    std::string s;
    // smallest phi_dyn (scan then bisect)
    double lo = c.phaseDynDeg, hi = -1.0;
    for (double p = c.phaseDynDeg; p < 89.9; p += 0.25) {
        if (feasible(p, c.kDynNPerMm)) {
            hi = p;
            break;
        }
        lo = p;
    }
    if (hi > 0.0) {
        for (int i = 0; i < 40; ++i) {
            const double m = 0.5 * (lo + hi);
            (feasible(m, c.kDynNPerMm) ? hi : lo) = m;
        }
        s += "raise phi_dyn to at least " + num(hi * 1.01 + 0.05, 3) + " deg";
    }
    // largest K_dyn below the current one
    double khi = c.kDynNPerMm, klo = -1.0;
    for (int i = 1; i <= 400; ++i) {
        const double k = c.kDynNPerMm - (c.kDynNPerMm - c.kQsNPerMm) * i / 400.0;
        if (k <= c.kQsNPerMm) break;
        if (feasible(c.phaseDynDeg, k)) {
            klo = k;
            break;
        }
        khi = k;
    }
    if (klo > 0.0) {
        for (int i = 0; i < 40; ++i) {
            const double m = 0.5 * (klo + khi);
            (feasible(c.phaseDynDeg, m) ? klo : khi) = m;
        }
        if (!s.empty()) s += ", or ";
        s += "lower K_dyn to at most " + num(klo - 0.01 * (klo - c.kQsNPerMm), 4) + " N/mm";
    }
    if (s.empty())
        s = "raise phi_qs or K_qs, or bring the dynamic point closer to the quasi-static one";
    return s;
}

// Friction from what the quasi-static point leaves it, kvq being the viscous stiffness
// at f_qs: the loop's shape depends on s = x0/x2 only and its angle rises monotonically
// with s, so a 1-D root fixes x2 and the magnitude Ffmax. False (with an issue) if
// nothing is left.
bool frictionFromRemainder(const DirectionDesign& d, double ke, cplx kvq, ModelParameters& mp,
                           CalibrationResult& res) {
    const CalibrationInputs& c = d.calibration;
    const cplx kq = std::polar(c.kQsNPerMm, degToRad(c.phaseQsDeg));
    const cplx tf = kq - ke - kvq;
    res.frictionTargetNPerMm = tf;
    if (!(tf.imag() > 0.0)) {
        res.issues.push_back(
            error({kPdyn, kKdyn, kPqs},
                  "no damping is left for friction at the quasi-static point: the viscous network "
                  "the dynamic point needs "
                  "already gives " +
                      num(kvq.imag()) +
                      " N/mm of out-of-phase stiffness at f_qs, more than K_qs*sin(phi_qs) = " +
                      num(kq.imag()) +
                      " N/mm (a power law of loss angle delta keeps delta at every frequency and "
                      "rises by (f_cal/f_qs)^(2 delta/pi), "
                      "so a large rise with a small dynamic phase is impossible). To fix it, " +
                      exactRemedy(c, ke) + "."));
        return false;
    }
    if (!(tf.real() > 0.0)) {
        res.issues.push_back(
            error({kPdyn, kKdyn, kEk},
                  "no stiffness is left for friction at the quasi-static point: Ke (" + num(ke) +
                      " N/mm) plus the viscous stiffness at f_qs (" + num(kvq.real()) +
                      " N/mm) exceed K_qs*cos(phi_qs) = " + num(kq.real()) + " N/mm. To fix it, " +
                      exactRemedy(c, ke) + ", or lower the elastic K."));
        return false;
    }
    const double x0 = c.amplitudeMm;
    const double s =
        solveLogMonotone([](double v) { return std::arg(bergShape(v)); }, std::arg(tf));
    mp.friction.x2Mm = x0 / s;
    mp.friction.ffmaxN = std::abs(tf) * x0 / std::abs(bergShape(s));
    return true;
}

// Variable-frequency and fractional Kelvin-Voigt routines: the viscous part is the pure
// law through both points, dK = b e^{i pi alpha/2} (w_cal^alpha - w_qs^alpha), so
// alpha = 2 arg(dK)/pi and b = |dK| / (w_cal^alpha - w_qs^alpha) exactly; friction gets
// what is left at f_qs.
void calibratePureLaw(const DirectionDesign& d, double ke, CalibrationResult& res) {
    const CalibrationInputs& c = d.calibration;
    const double wq = hzToRadPerS(c.qsFrequencyHz), wc = hzToRadPerS(c.frequencyHz);
    const cplx dk = std::polar(c.kDynNPerMm, degToRad(c.phaseDynDeg)) -
                    std::polar(c.kQsNPerMm, degToRad(c.phaseQsDeg));
    if (!checkViscousTarget(dk, "the quasi-static point", {kKdyn, kPdyn, kPqs, kKqs},
                            "Raise K_dyn or lower phi_dyn.",
                            "Raise phi_dyn or K_dyn, or lower phi_qs.", res.issues))
        return;
    FractionalLaw law;
    law.alpha = 2.0 * std::arg(dk) / kPi;
    law.bNsAlphaPerMm = std::abs(dk) / (std::pow(wc, law.alpha) - std::pow(wq, law.alpha));
    ModelParameters mp;
    mp.elastic = d.elastic;
    mp.viscousLaw = law;
    mp.realization = defaultRealization(c.qsFrequencyHz, c.frequencyHz);
    mp.realization.branchCount = d.viscousBranches;
    if (d.routine == Routine::VariableFrequency) {
        mp.variableFrequency = true;
        mp.vfInitialFrequencyHz = c.frequencyHz;
    } else {
        mp.springPot = {law.bNsAlphaPerMm, law.alpha};
    }
    res.viscousTargetNPerMm = fractionalLawNPerMm(law, wc);
    if (frictionFromRemainder(d, ke, fractionalLawNPerMm(law, wq), mp, res)) res.parameters = mp;
}

void calibrateExact(const DirectionDesign& d, double ke, CalibrationResult& res) {
    const CalibrationInputs& c = d.calibration;
    const double wq = hzToRadPerS(c.qsFrequencyHz), wc = hzToRadPerS(c.frequencyHz);
    const cplx kq = std::polar(c.kQsNPerMm, degToRad(c.phaseQsDeg));
    const cplx kd = std::polar(c.kDynNPerMm, degToRad(c.phaseDynDeg));
    const cplx dk = kd - kq;  // = K_v(cal) - K_v(qs): elastic and friction are rate independent
    const double minKdyn = kq.real() / std::cos(degToRad(c.phaseDynDeg));
    const double minKdynForLoss = kq.imag() / std::sin(degToRad(c.phaseDynDeg));
    if (!checkViscousTarget(
            dk, "the quasi-static point", {kKdyn, kPdyn, kPqs, kKqs},
            "Raise K_dyn to above " + num(minKdyn) + " N/mm, or lower phi_dyn to below " +
                num(radToDeg(std::acos(std::min(1.0, kq.real() / c.kDynNPerMm)))) + " deg.",
            "Raise K_dyn to above " + num(minKdynForLoss) + " N/mm or phi_dyn, or lower phi_qs.",
            res.issues))
        return;
    // Fixed point: T_v = dK + K_v,realised(qs); the realisation's stiffness at f_qs is
    // (f_qs/f_cal)^alpha of that at f_cal, so the passes converge fast.
    // Solve F(k) = G(k) - k = 0 (k = K_v at f_qs, G = the realisation's value for the law
    // through dK + k) by Broyden's method in the plane, from the pure power law's value;
    // a pass costs one realisation. Tolerance 1e-12 |dK|: far below what the loops resolve.
    cplx kvq = lawViscousAtQs(c, c.phaseDynDeg, c.kDynNPerMm);
    ModelParameters mp;
    auto residual = [&](cplx k) {
        mp = realise(d, fractionalLawThrough(dk + k, wc));
        return viscousStiffnessNPerMm(mp.viscous, wq) - k;
    };
    cplx fk = residual(kvq);
    double j00 = -0.5, j01 = 0.0, j10 = 0.0, j11 = -0.5;  // dF/dk, gain ~ 0.5
    for (int it = 0; it < 40 && std::abs(fk) > 1e-12 * std::abs(dk); ++it) {
        const double det = j00 * j11 - j01 * j10;
        const double dx = -(j11 * fk.real() - j01 * fk.imag()) / det;
        const double dy = -(-j10 * fk.real() + j00 * fk.imag()) / det;
        const cplx knext = kvq + cplx(dx, dy);
        const cplx fnext = residual(knext);
        const double ux = fnext.real() - fk.real() - (j00 * dx + j01 * dy);
        const double uy = fnext.imag() - fk.imag() - (j10 * dx + j11 * dy);
        const double nn = dx * dx + dy * dy;
        if (nn > 0.0) {
            j00 += ux * dx / nn;
            j01 += ux * dy / nn;
            j10 += uy * dx / nn;
            j11 += uy * dy / nn;
        }
        if (!(std::abs(fnext) < 10.0 * std::abs(fk))) {
            // a bad secant step: fall back to a plain pass
            kvq = kvq + fk;
            fk = residual(kvq);
            j00 = j11 = -0.5;
            j01 = j10 = 0.0;
            continue;
        }
        kvq = knext;
        fk = fnext;
    }
    mp = realise(d, fractionalLawThrough(dk + kvq, wc));
    kvq = viscousStiffnessNPerMm(mp.viscous, wq);
    res.viscousTargetNPerMm = viscousStiffnessNPerMm(mp.viscous, wc);
    if (frictionFromRemainder(d, ke, kvq, mp, res)) res.parameters = mp;
}

// Viscous part shared by qs-phase, kmax and original: T_v = K_dyn* - Ke - K_f(x0) at f_cal.
void finishWithViscous(const DirectionDesign& d, double ke, const FrictionParameters& fp,
                       const std::string& frictionInputs, std::vector<std::string> inputs,
                       CalibrationResult& res) {
    const CalibrationInputs& c = d.calibration;
    const cplx kf = bergFirstHarmonicNPerMm(fp, c.amplitudeMm);
    res.frictionTargetNPerMm = kf;
    const cplx tv = std::polar(c.kDynNPerMm, degToRad(c.phaseDynDeg)) - ke - kf;
    if (!checkViscousTarget(
            tv,
            "the elastic element (Ke = " + num(ke) + " N/mm) with the friction element at x0 (" +
                num(kf.real()) + " + " + num(kf.imag()) + "i N/mm)",
            std::move(inputs), "Raise K_dyn, or lower " + frictionInputs + " or the elastic K.",
            "Raise phi_dyn or lower " + frictionInputs + ".", res.issues))
        return;
    res.viscousTargetNPerMm = tv;
    ModelParameters mp = realise(d, fractionalLawThrough(tv, hzToRadPerS(c.frequencyHz)));
    mp.friction = fp;
    res.parameters = mp;
}

void calibrateQsPhase(const DirectionDesign& d, double ke, CalibrationResult& res) {
    const CalibrationInputs& c = d.calibration;
    const double x0 = c.amplitudeMm;
    if (!(c.kQsNPerMm > ke)) {
        res.issues.push_back(error(
            {kKqs, kEk}, "Ke (" + num(ke) +
                             " N/mm) must be below the quasi-static stiffness K_qs (" +
                             num(c.kQsNPerMm) + " N/mm): raise K_qs or lower the elastic K."));
        return;
    }
    const double ff0 = (c.kQsNPerMm - ke) * x0;                                        // eq 5.2
    const double ef = kPi * x0 * x0 * c.kQsNPerMm * std::sin(degToRad(c.phaseQsDeg));  // eq 5.3
    const double ratio = ef / (ff0 * x0);
    if (!(ratio < 4.0)) {
        res.issues.push_back(
            error({kPqs, kKqs}, "quasi-static phase phi_qs (" + num(c.phaseQsDeg) +
                                    " deg) asks for more friction energy than a Berg loop can "
                                    "dissipate (less than 4*Ff0*x0 with Ff0 = (K_qs - Ke)*x0): "
                                    "lower phi_qs to below " +
                                    num(qsPhaseMaxPhaseQsDeg(c.kQsNPerMm, ke)) +
                                    " deg, or raise K_qs or lower the elastic K."));
        return;
    }
    // x2 such that Ef from eq 4.5 (with Ffmax from eq 4.4) equals eq 5.3: W/(Ff0 x0)
    // rises monotonically with s = x0/x2, so the closest x2 is the root.
    const double s = solveLogMonotone(bergEnergyRatio, ratio);
    FrictionParameters fp{ff0 / bergPeakRatio(s), x0 / s};
    finishWithViscous(d, ke, fp, "phi_qs or K_qs", {kPdyn, kKdyn, kPqs, kKqs}, res);
}

void calibrateKmax(const DirectionDesign& d, double ke, CalibrationResult& res) {
    const CalibrationInputs& c = d.calibration;
    if (!(c.kmaxFrictionNPerMm > ke)) {
        res.issues.push_back(
            error({kKmaxF, kEk}, "friction Kmax (" + num(c.kmaxFrictionNPerMm) +
                                     " N/mm) must exceed Ke (" + num(ke) +
                                     " N/mm), eq 5.1: raise Kmax or lower the elastic K."));
        return;
    }
    FrictionParameters fp{c.ffmaxN, c.ffmaxN / (c.kmaxFrictionNPerMm - ke)};  // eq 5.1
    finishWithViscous(d, ke, fp, "Ffmax", {kPdyn, kKdyn, kFfmax, kKmaxF}, res);
}

void calibrateOriginal(const DirectionDesign& d, double ke, CalibrationResult& res) {
    // Reconstruction (the thesis does not spell the original out): the only phase input
    // is the dynamic one, and it sets the friction energy of the quasi-static loop,
    //   Ef = pi x0^2 K_qs sin(phi_dyn),
    // with Ffmax given; x2 follows from eqs 4.4-4.5. This is the coupling the thesis
    // criticises: dynamic inputs move the friction (amplitude) parameters.
    const CalibrationInputs& c = d.calibration;
    const double x0 = c.amplitudeMm;
    const double ef = kPi * x0 * x0 * c.kQsNPerMm * std::sin(degToRad(c.phaseDynDeg));
    const double target = ef / (c.ffmaxN * x0);
    if (!(target < 4.0)) {
        res.issues.push_back(error(
            {kFfmax, kPdyn},
            "maximum friction force Ffmax (" + num(c.ffmaxN) +
                " N) is too small for the friction energy the original routine takes from K_qs and "
                "phi_dyn (a Berg loop dissipates less than 4*Ffmax*x0): "
                "raise Ffmax to above " +
                num(originalMinFfmaxN(c.kQsNPerMm, c.phaseDynDeg, x0)) + " N or lower phi_dyn."));
        return;
    }
    const double s =
        solveLogMonotone([](double v) { return bergPeakRatio(v) * bergEnergyRatio(v); }, target);
    FrictionParameters fp{c.ffmaxN, x0 / s};
    finishWithViscous(d, ke, fp, "Ffmax", {kPdyn, kKdyn, kFfmax, kKqs}, res);
}

void addWarnings(const DirectionDesign& d, std::vector<Issue>& out) {
    const CalibrationInputs& c = d.calibration;
    if (d.viscousBranches >= 2 && d.viscousBranches < 16 &&
        d.routine != Routine::VariableFrequency && d.routine != Routine::FractionalKelvinVoigt)
        out.push_back(warning(
            {kBranches},
            "with " + std::to_string(d.viscousBranches) +
                " Maxwell branches the network may deviate from the viscous law by more than 1 % "
                "between f_cal and the band edges (16 keep it within 0.5 %; the thesis element has "
                "2 plus a damper)."));
    if (uses(d.routine, kPqs) && c.phaseQsDeg > 30.0)
        out.push_back(warning(
            {kPqs}, "quasi-static phase phi_qs of " + num(c.phaseQsDeg) +
                        " deg is outside the usual 0-30 deg of rubber bushings: check the value."));
    if (c.phaseDynDeg > 30.0)
        out.push_back(
            warning({kPdyn}, "dynamic phase phi_dyn of " + num(c.phaseDynDeg) +
                                 " deg is outside the usual 0-30 deg of rubber bushings (a "
                                 "hydro-bushing peak is modelled separately): check the value."));
    if (c.frequencyHz < 5.0 || c.frequencyHz > 30.0)
        out.push_back(warning(
            {kFcal},
            "calibration frequency f_cal of " + num(c.frequencyHz) +
                " Hz is outside the usual 5-30 Hz (suspension work calibrates near 15 Hz)."));
    if (c.amplitudeMm < 0.05 || c.amplitudeMm > 3.0)
        out.push_back(
            warning({kAmp}, "calibration amplitude x0 of " + num(c.amplitudeMm) +
                                " mm is outside the usual 0.05-3 mm (0.5 mm is typical)."));
    if (c.amplitudeMm > d.elastic.x1Mm)
        out.push_back(warning(
            {kAmp, kEx1}, "calibration amplitude x0 (" + num(c.amplitudeMm) +
                              " mm) reaches the hardening part of the elastic curve (x1 = " +
                              num(d.elastic.x1Mm) +
                              " mm): Ke is taken as the curve's first-harmonic stiffness at x0."));
}

}  // namespace

std::string_view routineName(Routine r) {
    switch (r) {
        case Routine::Exact:
            return "exact";
        case Routine::QsPhase:
            return "qs-phase";
        case Routine::Kmax:
            return "kmax";
        case Routine::Original:
            return "original";
        case Routine::VariableFrequency:
            return "variable-frequency";
        case Routine::FractionalKelvinVoigt:
            return "fractional-kv";
    }
    return "exact";
}

std::optional<Routine> routineFromName(std::string_view s) {
    for (Routine r : allRoutines())
        if (routineName(r) == s) return r;
    return std::nullopt;
}

std::vector<Routine> allRoutines() {
    return {Routine::Exact,    Routine::QsPhase,           Routine::Kmax,
            Routine::Original, Routine::VariableFrequency, Routine::FractionalKelvinVoigt};
}

std::vector<std::string> routineInputs(Routine r) {
    std::vector<std::string> v{kFcal, kFqs, kAmp};
    switch (r) {
        case Routine::Exact:
        case Routine::QsPhase:
        case Routine::VariableFrequency:
        case Routine::FractionalKelvinVoigt:
            v.insert(v.end(), {kKqs, kPqs, kKdyn, kPdyn});
            break;
        case Routine::Kmax:
            v.insert(v.end(), {kKdyn, kPdyn, kFfmax, kKmaxF});
            break;
        case Routine::Original:
            v.insert(v.end(), {kKqs, kKdyn, kPdyn, kFfmax});
            break;
    }
    v.insert(v.end(), {kEk, kEx1, kEx2, kEc1, kEc2, kEkmax});
    return v;
}

double calibrationElasticStiffness(const DirectionDesign& d) {
    return elasticFirstHarmonicNPerMm(ElasticCurve(d.elastic), d.calibration.amplitudeMm);
}

std::string_view bushingTypeName(BushingType t) {
    switch (t) {
        case BushingType::Rubber:
            return "rubber";
        case BushingType::Linear:
            return "linear";
        case BushingType::Hydro:
            return "hydro";
    }
    return "rubber";
}

double LinearInputs::dampingNsPerMm() const {
    return byLossAngle ? kNPerMm * std::tan(degToRad(lossAngleDeg)) / hzToRadPerS(frequencyHz)
                       : cNsPerMm;
}

namespace {
// Linear and hydro directions: elastic main spring, no friction, damper or fluid branch.
CalibrationResult calibrateLinearOrHydro(const DirectionDesign& d) {
    CalibrationResult res;
    ModelParameters& mp = res.parameters;
    mp.friction = {0.0, 1.0};
    if (d.type == BushingType::Linear) {
        const LinearInputs& l = d.linear;
        if (!std::isfinite(l.kNPerMm) || !(l.kNPerMm > 0.0))
            res.issues.push_back(error({"linear.k"}, "stiffness k must be positive (it is " +
                                                         num(l.kNPerMm) + "): raise it."));
        if (l.byLossAngle) {
            if (!std::isfinite(l.lossAngleDeg) || l.lossAngleDeg < 0.0 || l.lossAngleDeg >= 90.0)
                res.issues.push_back(error(
                    {"linear.loss_angle_deg"},
                    "loss angle must lie in 0 to 90 deg (it is " + num(l.lossAngleDeg) + ")."));
            if (!std::isfinite(l.frequencyHz) || !(l.frequencyHz > 0.0))
                res.issues.push_back(error({"linear.frequency_hz"},
                                           "frequency of the loss angle must be positive (it is " +
                                               num(l.frequencyHz) + ")."));
        } else if (!std::isfinite(l.cNsPerMm) || l.cNsPerMm < 0.0) {
            res.issues.push_back(error(
                {"linear.c"}, "damping c must not be negative (it is " + num(l.cNsPerMm) + ")."));
        }
        if (hasErrors(res.issues)) return res;
        mp.elastic = {l.kNPerMm, 0.0, 1.0, 0.0, 0.0, l.kNPerMm};
        mp.viscous.cvNsPerMm = l.dampingNsPerMm();
        mp.viscousLaw = {1.0, mp.viscous.cvNsPerMm};  // b (i w)^1 = i w c
        res.elasticStiffnessNPerMm = l.kNPerMm;
        if (l.byLossAngle && l.lossAngleDeg > 45.0)
            res.issues.push_back(
                warning({"linear.loss_angle_deg"},
                        "loss angle " + num(l.lossAngleDeg) +
                            " deg is unusually high for a bushing: check the value."));
        return res;
    }
    const HydroCalibration h = calibrateHydro(d.hydro);
    res.issues = h.issues;
    if (hasErrors(res.issues)) return res;
    mp.elastic = {d.hydro.kStaticNPerMm, 0.0, 1.0, 0.0, 0.0, d.hydro.kStaticNPerMm};
    mp.hydro = h.parameters;
    mp.viscousLaw = {1.0, 0.0};
    res.elasticStiffnessNPerMm = d.hydro.kStaticNPerMm;
    return res;
}
}  // namespace

CalibrationResult calibrate(const DirectionDesign& d) {
    if (d.type != BushingType::Rubber) return calibrateLinearOrHydro(d);
    CalibrationResult res;
    checkInputs(d, res.issues);
    if (!hasErrors(res.issues)) {
        const double ke = calibrationElasticStiffness(d);
        res.elasticStiffnessNPerMm = ke;
        const CalibrationInputs& c = d.calibration;
        if (uses(d.routine, kPqs) && !(ke < c.kQsNPerMm * std::cos(degToRad(c.phaseQsDeg)))) {
            res.issues.push_back(error(
                {kEk, kKqs, kPqs},
                "Ke (" + num(ke) +
                    " N/mm) must be below the in-phase quasi-static stiffness K_qs*cos(phi_qs) = " +
                    num(c.kQsNPerMm * std::cos(degToRad(c.phaseQsDeg))) +
                    " N/mm: lower the elastic K or raise K_qs."));
        } else {
            switch (d.routine) {
                case Routine::Exact:
                    calibrateExact(d, ke, res);
                    break;
                case Routine::QsPhase:
                    calibrateQsPhase(d, ke, res);
                    break;
                case Routine::Kmax:
                    calibrateKmax(d, ke, res);
                    break;
                case Routine::Original:
                    calibrateOriginal(d, ke, res);
                    break;
                case Routine::VariableFrequency:
                case Routine::FractionalKelvinVoigt:
                    calibratePureLaw(d, ke, res);
                    break;
            }
        }
    }
    addWarnings(d, res.issues);
    return res;
}

// ---- issue.hpp ----
bool hasErrors(const std::vector<Issue>& issues) {
    for (const auto& i : issues)
        if (i.severity == Severity::Error) return true;
    return false;
}

std::string formatIssue(const Issue& issue) {
    std::string s = issue.severity == Severity::Error ? "error" : "warning";
    s += " [";
    for (std::size_t k = 0; k < issue.inputs.size(); ++k) s += (k ? ", " : "") + issue.inputs[k];
    s += "]: " + issue.message;
    return s;
}

}  // namespace bushing::core
