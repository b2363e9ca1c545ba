#include "bushing/core/design/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "bushing/core/design/design.hpp"
#include "bushing/core/design/validity.hpp"
#include "bushing/core/support/units.hpp"
#include "support/issue_text.hpp"

namespace bushing::core {

namespace {

using cplx = std::complex<double>;

using namespace detail;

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

// The band and branch count a direction's viscous law is realised on.
RealizationSpec realizationOf(const DirectionDesign& d) {
    RealizationSpec s = defaultRealization(d.calibration.qsFrequencyHz, d.calibration.frequencyHz);
    s.branchCount = d.viscousBranches;
    return s;
}

// The parameters with the viscous law realised by `realizer` (made for realizationOf(d)).
ModelParameters realise(const DirectionDesign& d, const FractionalLaw& law,
                        FractionalLawRealizer& realizer) {
    ModelParameters mp;
    mp.elastic = d.elastic;
    mp.viscousLaw = law;
    mp.realization = realizationOf(d);
    mp.viscous = realizer.realize(law);
    return mp;
}

ModelParameters realise(const DirectionDesign& d, const FractionalLaw& law) {
    FractionalLawRealizer realizer(realizationOf(d));
    return realise(d, law, realizer);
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
    // The boundary between an infeasible `bad` and a feasible `good` value of one input.
    const auto boundary = [](double bad, double good, const auto& ok) {
        for (int i = 0; i < 40; ++i) {
            const double m = 0.5 * (bad + good);
            (ok(m) ? good : bad) = m;
        }
        return good;
    };
    const auto okPhase = [&](double p) { return feasible(p, c.kDynNPerMm); };
    const auto okStiffness = [&](double k) { return feasible(c.phaseDynDeg, k); };
    std::string s;
    // smallest phi_dyn (scan then bisect)
    double lo = c.phaseDynDeg, hi = -1.0;
    for (double p = c.phaseDynDeg; p < 89.9; p += 0.25) {
        if (okPhase(p)) {
            hi = p;
            break;
        }
        lo = p;
    }
    if (hi > 0.0)
        s +=
            "raise phi_dyn to at least " + num(boundary(lo, hi, okPhase) * 1.01 + 0.05, 3) + " deg";
    // largest K_dyn below the current one
    double khi = c.kDynNPerMm, klo = -1.0;
    for (int i = 1; i <= 400; ++i) {
        const double k = c.kDynNPerMm - (c.kDynNPerMm - c.kQsNPerMm) * i / 400.0;
        if (k <= c.kQsNPerMm) break;
        if (okStiffness(k)) {
            klo = k;
            break;
        }
        khi = k;
    }
    if (klo > 0.0) {
        klo = boundary(khi, klo, okStiffness);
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
            error({kPdyn, kKdyn, elasticStiffnessInput(d).key},
                  "no stiffness is left for friction at the quasi-static point: Ke (" + num(ke) +
                      " N/mm) plus the viscous stiffness at f_qs (" + num(kvq.real()) +
                      " N/mm) exceed K_qs*cos(phi_qs) = " + num(kq.real()) + " N/mm. To fix it, " +
                      exactRemedy(c, ke) + ", or lower " + elasticStiffnessInput(d).phrase + "."));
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
    // validate() has checked that dK is realisable (0 < arg dK <= 90 deg)
    FractionalLaw law;
    law.alpha = 2.0 * std::arg(dk) / kPi;
    law.bNsAlphaPerMm = std::abs(dk) / (std::pow(wc, law.alpha) - std::pow(wq, law.alpha));
    ModelParameters mp;
    mp.elastic = d.elastic;
    mp.viscousLaw = law;
    mp.realization = realizationOf(d);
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
    // validate() has checked that dK is realisable (0 < arg dK <= 90 deg)
    // Fixed point: T_v = dK + K_v,realised(qs); the realisation's stiffness at f_qs is
    // (f_qs/f_cal)^alpha of that at f_cal, so the passes converge fast.
    // Solve F(k) = G(k) - k = 0 (k = K_v at f_qs, G = the realisation's value for the law
    // through dK + k) by Broyden's method in the plane, from the pure power law's value;
    // a pass costs one realisation. Tolerance 1e-12 |dK|: far below what the loops resolve.
    // The passes share one realizer: same band and count, nearly the same law.
    cplx kvq = lawViscousAtQs(c, c.phaseDynDeg, c.kDynNPerMm);
    ModelParameters mp;  // always the realisation at kvq's law
    FractionalLawRealizer realizer(realizationOf(d));
    auto residual = [&](cplx k) {
        mp = realise(d, fractionalLawThrough(dk + k, wc), realizer);
        return viscousStiffnessNPerMm(mp.viscous, wq) - k;
    };
    // Broyden starts from the Jacobian dF/dk of the pure power law's F (central differences
    // of its closed form: no realisation), which the realised network's differs from by
    // its small deviation from the law: two passes fewer than from a guessed -0.5.
    const auto pureResidual = [&](cplx k) {
        return fractionalLawNPerMm(fractionalLawThrough(dk + k, wc), wq) - k;
    };
    const double h = 1e-5 * std::abs(dk);
    const cplx dFdx = (pureResidual(kvq + h) - pureResidual(kvq - h)) / (2.0 * h);
    const cplx dFdy =
        (pureResidual(kvq + cplx(0.0, h)) - pureResidual(kvq - cplx(0.0, h))) / (2.0 * h);
    const double lawDet = dFdx.real() * dFdy.imag() - dFdy.real() * dFdx.imag();
    const bool lawJacobian = std::isfinite(lawDet) && lawDet != 0.0;
    const auto startJacobian = [&](double& a00, double& a01, double& a10, double& a11) {
        if (!lawJacobian) {  // (not seen) the guess of a gain of 0.5
            a00 = a11 = -0.5;
            a01 = a10 = 0.0;
            return;
        }
        a00 = dFdx.real();
        a01 = dFdy.real();
        a10 = dFdx.imag();
        a11 = dFdy.imag();
    };
    double j00, j01, j10, j11;  // dF/dk
    startJacobian(j00, j01, j10, j11);
    cplx fk = residual(kvq);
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
            startJacobian(j00, j01, j10, j11);
            continue;
        }
        kvq = knext;
        fk = fnext;
    }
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
    if (!checkViscousTarget(tv,
                            "the elastic element (Ke = " + num(ke) +
                                " N/mm) with the friction element at x0 (" + num(kf.real()) +
                                " + " + num(kf.imag()) + "i N/mm)",
                            std::move(inputs),
                            "Raise K_dyn, or lower " + frictionInputs + " or " +
                                elasticStiffnessInput(d).phrase + ".",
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
    const double ff0 = (c.kQsNPerMm - ke) * x0;                                        // eq 5.2
    const double ef = kPi * x0 * x0 * c.kQsNPerMm * std::sin(degToRad(c.phaseQsDeg));  // eq 5.3
    const double ratio = ef / (ff0 * x0);
    // validate() has checked ratio < 4 (the Berg loop's energy bound)
    // x2 such that Ef from eq 4.5 (with Ffmax from eq 4.4) equals eq 5.3: W/(Ff0 x0)
    // rises monotonically with s = x0/x2, so the closest x2 is the root.
    const double s = solveLogMonotone(bergEnergyRatio, ratio);
    FrictionParameters fp{ff0 / bergPeakRatio(s), x0 / s};
    finishWithViscous(d, ke, fp, "phi_qs or K_qs", {kPdyn, kKdyn, kPqs, kKqs}, res);
}

void calibrateKmax(const DirectionDesign& d, double ke, CalibrationResult& res) {
    const CalibrationInputs& c = d.calibration;
    // validate() has checked Kmax > Ke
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
    // validate() has checked target < 4 (Ffmax above originalMinFfmaxN)
    const double s =
        solveLogMonotone([](double v) { return bergPeakRatio(v) * bergEnergyRatio(v); }, target);
    FrictionParameters fp{c.ffmaxN, x0 / s};
    finishWithViscous(d, ke, fp, "Ffmax", {kPdyn, kKdyn, kFfmax, kKqs}, res);
}

}  // namespace

namespace {
// Linear and hydro directions: elastic main spring, no friction, damper or fluid branch.
void calibrateLinearOrHydro(const DirectionDesign& d, CalibrationResult& res) {
    ModelParameters& mp = res.parameters;
    mp.friction = {0.0, 1.0};
    if (d.type == BushingType::Linear) {
        const LinearInputs& l = d.linear;
        mp.elastic = {l.kNPerMm, 0.0, 1.0, 0.0, 0.0, l.kNPerMm};
        mp.viscous.cvNsPerMm = l.dampingNsPerMm();
        mp.viscousLaw = {1.0, mp.viscous.cvNsPerMm};  // b (i w)^1 = i w c
        res.elasticStiffnessNPerMm = l.kNPerMm;
        return;
    }
    mp.elastic = {d.hydro.kStaticNPerMm, 0.0, 1.0, 0.0, 0.0, d.hydro.kStaticNPerMm};
    mp.hydro = calibrateHydro(d.hydro).parameters;
    mp.viscousLaw = {1.0, 0.0};
    res.elasticStiffnessNPerMm = d.hydro.kStaticNPerMm;
}
}  // namespace

CalibrationResult calibrate(const DirectionDesign& d) {
    CalibrationResult res;
    res.issues = validate(d);
    if (hasErrors(res.issues)) return res;
    if (d.type != BushingType::Rubber) {
        calibrateLinearOrHydro(d, res);
        return res;
    }
    const double ke = calibrationElasticStiffness(d);
    res.elasticStiffnessNPerMm = ke;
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
    if (!hasErrors(res.issues)) {
        const int cycles = frictionCyclesToSteady(
            res.parameters.friction, res.parameters.elastic, d.calibration.amplitudeMm,
            kFrictionRunInTolerance, 10 * kMaxFrictionRunInCycles);
        if (cycles > kMaxFrictionRunInCycles)
            res.issues.push_back(warning(
                {kKqs, kPqs},
                "the friction element's loop from rest at a turning point needs " +
                    (cycles > 10 * kMaxFrictionRunInCycles
                         ? "more than " + std::to_string(10 * kMaxFrictionRunInCycles)
                         : std::to_string(cycles)) +
                    " cycles at x0 to come within 1 % of the steady loop's peak force (its x2 = " +
                    num(res.parameters.friction.x2Mm) + " mm is " +
                    num(res.parameters.friction.x2Mm / d.calibration.amplitudeMm) +
                    " times x0: nearly a spring that drifts with its reversal points). A solver "
                    "starts from rest and sees a different bushing for that long than the "
                    "designer's steady loops: raise phi_qs or lower K_qs (the friction element's "
                    "loss angle is too small for its share of the stiffness)"));
    }
    // the routine's findings are errors: shown before validate()'s warnings
    std::stable_partition(res.issues.begin(), res.issues.end(),
                          [](const Issue& i) { return i.severity == Severity::Error; });
    return res;
}

std::vector<Issue> directionIssues(Direction direction, const DirectionDesign* d) {
    const std::string name = directionName(direction);
    const std::string prefix = "directions." + name;
    if (!d)
        return {{Severity::Warning,
                 {prefix},
                 "direction " + name + " is not modelled: it is exported as zero stiffness"}};
    std::vector<Issue> out = calibrate(*d).issues;
    for (Issue& i : out)
        for (auto& k : i.inputs) k = prefix + "." + k;
    return out;
}

std::vector<Issue> validateDesign(const Design& d) {
    std::vector<Issue> out;
    for (Direction dir : kAllDirections) {
        const auto it = d.directions.find(dir);
        if (it == d.directions.end() && d.sameAs.count(dir)) continue;  // its target's
        for (Issue& i : directionIssues(dir, it == d.directions.end() ? nullptr : &it->second))
            out.push_back(std::move(i));
    }
    return out;
}

}  // namespace bushing::core
