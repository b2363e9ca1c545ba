#include "bushing/core/design/validity.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "bushing/core/design/inputs.hpp"
#include "bushing/core/model/berg_friction.hpp"
#include "bushing/core/model/elastic.hpp"
#include "bushing/core/model/hydro.hpp"
#include "bushing/core/support/units.hpp"
#include "support/issue_text.hpp"

namespace bushing::core {

namespace {

using namespace detail;

// Every input the direction reads is a finite number in its range (inputs.hpp). Units are
// labelled as in a translational direction: the numbers are the same either way.
void checkRanges(const DirectionDesign& d, std::vector<Issue>& out) {
    for (const InputDef& in : designInputs()) {
        if (!inputUsed(d, in)) continue;
        const double v = in.get(d);
        const std::string key(in.key);
        if (!std::isfinite(v)) {
            out.push_back(error({key}, in.label() + " is not a finite number: enter a value."));
            continue;
        }
        if (in.range.contains(v)) continue;
        const std::string unit = unitLabel(in.unit, false);
        const bool low = v <= in.range.min;
        std::string msg = in.label() + " must " + in.range.describe(unit) + " (it is " + num(v) +
                          (unit.empty() ? "" : " " + unit) + ")";
        if (!in.rangeReason.empty()) msg += ": " + std::string(in.rangeReason);
        msg += low ? ". Raise it."
               : in.range.integer && v > in.range.min && v < in.range.max
                   ? ". Enter a whole number."
                   : ". Lower it.";
        out.push_back(error({key}, msg));
    }
}

// A tabulated curve: at least 3 points, deflection and force strictly increasing (a
// bushing's static curve has a positive stiffness everywhere); rows are numbered from 1.
void checkTable(const ElasticParameters& e, std::vector<Issue>& out) {
    const std::string key = "elastic.table";
    const auto& t = e.table;
    if (t.size() < 3) {
        out.push_back(error({key}, "the elastic table has " + std::to_string(t.size()) +
                                       (t.size() == 1 ? " point" : " points") +
                                       ": it needs at least 3 (deflection, force) points. Add "
                                       "points or choose a polynomial curve."));
        return;
    }
    // magnitudes the interpolation's slopes and cubic terms evaluate without overflow
    // (and a step between rows the slopes divide by)
    constexpr double kMaxDeflection = 1e6, kMaxForce = 1e12, kMinStep = 1e-6;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (!(std::abs(t[i].deflectionMm) <= kMaxDeflection &&
              std::abs(t[i].forceN) <= kMaxForce)) {
            out.push_back(error({key}, "elastic table row " + std::to_string(i + 1) +
                                           ": deflection " + num(t[i].deflectionMm) + ", force " +
                                           num(t[i].forceN) +
                                           " must be finite numbers (|deflection| up to 1e6, "
                                           "|force| up to 1e12). Correct the row."));
            return;
        }
    for (std::size_t i = 1; i < t.size(); ++i) {
        const std::string row = std::to_string(i + 1), prev = std::to_string(i);
        if (!(t[i].deflectionMm >= t[i - 1].deflectionMm + kMinStep) &&
            t[i].deflectionMm > t[i - 1].deflectionMm) {
            out.push_back(error(
                {key}, "elastic table row " + row + ": deflection " + num(t[i].deflectionMm) +
                           " mm is within 1e-6 mm of row " + prev + "'s: merge the two rows."));
            return;
        }
        if (!(t[i].deflectionMm > t[i - 1].deflectionMm)) {
            out.push_back(error({key}, "elastic table row " + row + ": deflection " +
                                           num(t[i].deflectionMm) + " mm must be above row " +
                                           prev + "'s " + num(t[i - 1].deflectionMm) +
                                           " mm (deflections strictly increasing): sort the "
                                           "rows or remove the repeated one."));
            return;
        }
        if (!(t[i].forceN > t[i - 1].forceN)) {
            out.push_back(error({key}, "elastic table row " + row + ": force " + num(t[i].forceN) +
                                           " N must be above row " + prev + "'s " +
                                           num(t[i - 1].forceN) +
                                           " N: a static curve's force rises with deflection "
                                           "(a positive stiffness everywhere). Correct the row."));
            return;
        }
    }
}

// Rubber: the rules between inputs and the routines' closed-form bounds.
void checkRubber(const DirectionDesign& d, std::vector<Issue>& out) {
    const CalibrationInputs& c = d.calibration;
    const ElasticParameters& e = d.elastic;
    if (!(c.qsFrequencyHz < c.frequencyHz))
        out.push_back(
            error({kFqs, kFcal}, "quasi-static frequency f_qs (" + num(c.qsFrequencyHz) +
                                     " Hz) must be below the calibration frequency f_cal (" +
                                     num(c.frequencyHz) + " Hz): lower f_qs or raise f_cal."));
    if (e.kind == ElasticKind::Table) {
        checkTable(e, out);
    } else {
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
    }
    if (e.kind == ElasticKind::PolynomialAsymmetric) {
        if (!(e.x1NegMm < e.x2NegMm))
            out.push_back(error({"elastic.x1_neg", "elastic.x2_neg"},
                                "negative-side x1_neg (" + num(e.x1NegMm) +
                                    " mm) must be below x2_neg (" + num(e.x2NegMm) +
                                    " mm): lower x1_neg or raise x2_neg."));
        if (e.kmaxNegNPerMm < e.kNPerMm)
            out.push_back(error({"elastic.kmax_neg", kEk},
                                "negative-side Kmax_neg (" + num(e.kmaxNegNPerMm) +
                                    " N/mm) must not be below the elastic stiffness K (" +
                                    num(e.kNPerMm) + " N/mm): raise Kmax_neg to at least " +
                                    num(e.kNPerMm) + " N/mm."));
    }
    if (inputUsed(d, kPqs) && !(c.phaseDynDeg > c.phaseQsDeg))
        out.push_back(
            error({kPdyn, kPqs},
                  "dynamic phase phi_dyn (" + num(c.phaseDynDeg) +
                      " deg) must exceed the quasi-static phase phi_qs (" + num(c.phaseQsDeg) +
                      " deg): the dynamic point must add damping. Raise phi_dyn or lower phi_qs."));
    if (inputUsed(d, kKqs) && !(c.kDynNPerMm > c.kQsNPerMm))
        out.push_back(
            error({kKdyn, kKqs},
                  "dynamic stiffness K_dyn (" + num(c.kDynNPerMm) +
                      " N/mm) must exceed the quasi-static stiffness K_qs (" + num(c.kQsNPerMm) +
                      " N/mm): the dynamic point must add stiffness. Raise K_dyn or lower K_qs."));
    if (hasErrors(out)) return;

    // What the routines need of Ke, the elastic element's share at x0.
    const double ke = calibrationElasticStiffness(d);
    const ElasticStiffnessInput es = elasticStiffnessInput(d);
    const double x0 = c.amplitudeMm;
    if (inputUsed(d, kPqs) && !(ke < c.kQsNPerMm * std::cos(degToRad(c.phaseQsDeg)))) {
        out.push_back(error(
            {es.key, kKqs, kPqs},
            "Ke (" + num(ke) +
                " N/mm) must be below the in-phase quasi-static stiffness K_qs*cos(phi_qs) = " +
                num(c.kQsNPerMm * std::cos(degToRad(c.phaseQsDeg))) + " N/mm: lower " + es.phrase +
                " or raise K_qs."));
        return;
    }
    switch (d.routine) {
        case Routine::QsPhase: {
            // eqs 5.2, 5.3: Ff0 = (K_qs - Ke) x0 and Ef = pi x0^2 K_qs sin(phi_qs); a Berg
            // loop dissipates less than 4 Ff0 x0
            const double ff0 = (c.kQsNPerMm - ke) * x0;
            const double ef = kPi * x0 * x0 * c.kQsNPerMm * std::sin(degToRad(c.phaseQsDeg));
            if (!(ef / (ff0 * x0) < 4.0))
                out.push_back(
                    error({kPqs, kKqs}, "quasi-static phase phi_qs (" + num(c.phaseQsDeg) +
                                            " deg) asks for more friction energy than a Berg loop "
                                            "can dissipate (less than 4*Ff0*x0 with Ff0 = (K_qs - "
                                            "Ke)*x0): lower phi_qs to below " +
                                            num(qsPhaseMaxPhaseQsDeg(c.kQsNPerMm, ke)) +
                                            " deg, or raise K_qs or lower " + es.phrase + "."));
            break;
        }
        case Routine::Kmax:
            if (!(c.kmaxFrictionNPerMm > ke))  // eq 5.1: x2 = Ffmax / (Kmax - Ke)
                out.push_back(error({kKmaxF, es.key},
                                    "friction Kmax (" + num(c.kmaxFrictionNPerMm) +
                                        " N/mm) must exceed Ke (" + num(ke) +
                                        " N/mm), eq 5.1: raise Kmax or lower " + es.phrase + "."));
            break;
        case Routine::Original: {
            const double ef = kPi * x0 * x0 * c.kQsNPerMm * std::sin(degToRad(c.phaseDynDeg));
            if (!(ef / (c.ffmaxN * x0) < 4.0))
                out.push_back(error(
                    {kFfmax, kPdyn},
                    "maximum friction force Ffmax (" + num(c.ffmaxN) +
                        " N) is too small for the friction energy the original routine takes "
                        "from K_qs and phi_dyn (a Berg loop dissipates less than 4*Ffmax*x0): "
                        "raise Ffmax to above " +
                        num(originalMinFfmaxN(c.kQsNPerMm, c.phaseDynDeg, x0)) +
                        " N or lower phi_dyn."));
            break;
        }
        case Routine::Exact:
        case Routine::VariableFrequency:
        case Routine::FractionalKelvinVoigt: {
            // elastic and friction are rate independent, so the rise dK from the quasi-static
            // to the dynamic point is the viscous network's alone: it must be realisable.
            // Whether the realised law leaves friction room at f_qs only calibrate() can tell.
            const std::complex<double> kq = std::polar(c.kQsNPerMm, degToRad(c.phaseQsDeg));
            const double minKdyn = kq.real() / std::cos(degToRad(c.phaseDynDeg));
            const double minKdynForLoss = kq.imag() / std::sin(degToRad(c.phaseDynDeg));
            checkViscousTarget(
                std::polar(c.kDynNPerMm, degToRad(c.phaseDynDeg)) - kq, "the quasi-static point",
                {kKdyn, kPdyn, kPqs, kKqs},
                "Raise K_dyn to above " + num(minKdyn) + " N/mm, or lower phi_dyn to below " +
                    num(radToDeg(std::acos(std::min(1.0, kq.real() / c.kDynNPerMm)))) + " deg.",
                "Raise K_dyn to above " + num(minKdynForLoss) +
                    " N/mm or phi_dyn, or lower phi_qs.",
                out);
            break;
        }
    }
}

void rubberWarnings(const DirectionDesign& d, std::vector<Issue>& out) {
    const CalibrationInputs& c = d.calibration;
    if (d.viscousBranches >= 2 && d.viscousBranches < 16 &&
        d.routine != Routine::VariableFrequency && d.routine != Routine::FractionalKelvinVoigt)
        out.push_back(warning(
            {kBranches},
            "with " + std::to_string(d.viscousBranches) +
                " Maxwell branches the network may deviate from the viscous law by more than 1 % "
                "between f_cal and the band edges (16 keep it within 0.5 %; the thesis element has "
                "2 plus a damper)."));
    const ElasticParameters& e = d.elastic;
    if (e.kind == ElasticKind::Table) {
        if (e.table.size() >= 3 && (-c.amplitudeMm < e.table.front().deflectionMm ||
                                    c.amplitudeMm > e.table.back().deflectionMm))
            out.push_back(warning(
                {kAmp, "elastic.table"},
                "the calibration loop (x0 = " + num(c.amplitudeMm) +
                    " mm) reaches beyond the elastic table's points (" +
                    num(e.table.front().deflectionMm) + " to " + num(e.table.back().deflectionMm) +
                    " mm): there the curve continues with the end slopes. Add points "
                    "covering -x0 to x0."));
    } else {
        const bool negFirst = e.kind == ElasticKind::PolynomialAsymmetric && e.x1NegMm < e.x1Mm;
        const double x1 = negFirst ? e.x1NegMm : e.x1Mm;
        if (c.amplitudeMm > x1)
            out.push_back(
                warning({kAmp, negFirst ? "elastic.x1_neg" : kEx1},
                        "calibration amplitude x0 (" + num(c.amplitudeMm) +
                            " mm) reaches the hardening part of the elastic curve (" +
                            (negFirst ? "x1_neg" : "x1") + " = " + num(x1) +
                            " mm): Ke is taken as the curve's first-harmonic stiffness at x0."));
    }
}

void checkHydro(const DirectionDesign& d, std::vector<Issue>& out) {
    if (hasErrors(out)) return;
    const HydroInputs& in = d.hydro;
    if (!(in.kHighNPerMm > in.kStaticNPerMm)) {
        out.push_back(error(
            {"hydro.k_high", "hydro.k_static"},
            "the high-frequency stiffness k_high (" + num(in.kHighNPerMm) +
                " N/mm) must exceed the static stiffness k_static (" + num(in.kStaticNPerMm) +
                " N/mm): the locked fluid column adds stiffness. Raise k_high or lower k_static."));
        return;
    }
    const double minDeg = hydroMinPeakLossAngleDeg(in.kStaticNPerMm, in.kHighNPerMm);
    if (!(in.peakLossAngleDeg > minDeg * 1.0005)) {
        out.push_back(error({"hydro.peak_loss_angle_deg", "hydro.k_high"},
                            "a peak loss angle of " + num(in.peakLossAngleDeg) +
                                " deg is unreachable for k_high/k_static = " +
                                num(in.kHighNPerMm / in.kStaticNPerMm) +
                                ": even a fully damped inertia track peaks at " + num(minDeg) +
                                " deg. Raise the peak loss angle above " + num(minDeg * 1.001) +
                                " deg, or lower k_high towards k_static."));
        return;
    }
}

// Inputs in range but outside the usual values of bushings (inputs.hpp usual*).
void usualRangeWarnings(const DirectionDesign& d, std::vector<Issue>& out) {
    for (const InputDef& in : designInputs()) {
        if (!inputUsed(d, in)) continue;
        const double v = in.get(d);
        if (!in.range.contains(v) || (v >= in.usualMin && v <= in.usualMax)) continue;
        const std::string unit = unitLabel(in.unit, false), u = unit.empty() ? "" : " " + unit;
        std::string usual = std::isinf(in.usualMin) ? "below " + num(in.usualMax) + u
                            : std::isinf(in.usualMax)
                                ? "above " + num(in.usualMin) + u
                                : num(in.usualMin) + "-" + num(in.usualMax) + u;
        out.push_back(
            warning({std::string(in.key)},
                    in.label() + " of " + num(v) + u + " is outside the usual " + usual +
                        (in.usualNote.empty() ? "" : " (" + std::string(in.usualNote) + ")") +
                        ": check the value."));
    }
}

}  // namespace

std::vector<Issue> validate(const DirectionDesign& d) {
    std::vector<Issue> out;
    checkRanges(d, out);
    switch (d.type) {
        case BushingType::Rubber:
            if (!hasErrors(out)) checkRubber(d, out);
            rubberWarnings(d, out);
            break;
        case BushingType::Linear:
            break;  // its rules are the ranges
        case BushingType::Hydro:
            checkHydro(d, out);
            break;
    }
    usualRangeWarnings(d, out);
    return out;
}

ElasticStiffnessInput elasticStiffnessInput(const DirectionDesign& d) {
    if (d.elastic.kind == ElasticKind::Table)
        return {"elastic.scale_pos", "the elastic table's forces (scale_pos, scale_neg)"};
    return {kEk, "the elastic K"};
}

double calibrationElasticStiffness(const DirectionDesign& d) {
    return elasticFirstHarmonicNPerMm(ElasticCurve(d.elastic), d.calibration.amplitudeMm);
}

double qsPhaseMaxPhaseQsDeg(double kQs, double ke) {
    const double s = 4.0 * (kQs - ke) / (kPi * kQs);
    if (s >= 1.0) return 90.0;
    if (s <= 0.0) return 0.0;
    return radToDeg(std::asin(s));
}

double originalMinFfmaxN(double kQs, double phaseDynDeg, double amplitudeMm) {
    return kPi * amplitudeMm * kQs * std::sin(degToRad(phaseDynDeg)) / 4.0;
}

int frictionCyclesToSteady(const FrictionParameters& p, const ElasticParameters& elastic,
                           double amplitudeMm, double tolerance, int maxCycles) {
    if (!(p.ffmaxN > 0.0) || !(amplitudeMm > 0.0)) return 0;
    const double ff0 = bergSteadyPeakForceN(p, amplitudeMm);
    if (!(ff0 > 0.0)) return 0;
    const double reference = ElasticCurve(elastic).forceN(amplitudeMm) + ff0;
    // from rest at -x0 (virgin: reference (-x0, 0)) up to x0; then one cycle = down and up
    double top = bergForceN(p, -amplitudeMm, 0.0, amplitudeMm);
    for (int n = 1; n <= maxCycles; ++n) {
        const double bottom = bergForceN(p, amplitudeMm, top, -amplitudeMm);
        top = bergForceN(p, -amplitudeMm, bottom, amplitudeMm);
        if (std::max(std::abs(bottom + ff0), std::abs(top - ff0)) <= tolerance * reference)
            return n;
    }
    return maxCycles + 1;
}

}  // namespace bushing::core
