// bushing-cli's design commands: new, check, calibrate, compare-routines.
#include <complex>
#include <cstdio>
#include <sstream>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/design/validity.hpp"
#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "command.hpp"
#include "support.hpp"

namespace bushing::cli {

using namespace bushing::core;

namespace {

int cmdNew(const Args& a, std::ostream& out, std::ostream&) {
    if (!a.positional.empty()) throw UsageError("'new' takes no arguments");
    out << defaultDesignJson();
    return 0;
}

int cmdCheck(const Args& a, std::ostream& out, std::ostream&) {
    const Loaded l = loadFor(a);
    if (a.opt("direction") || a.opt("routine")) {
        const auto issues = validate(l.rubber);
        for (const auto& i : issues) out << formatIssueIn(i, l.direction) << "\n";
        if (issues.empty())
            out << "ok: direction " << directionName(l.direction) << " passes every check ("
                << bushingTypeName(l.rubber.type)
                << (l.rubber.type == BushingType::Rubber
                        ? ", routine " + std::string(routineName(l.rubber.routine))
                        : std::string())
                << ")\n";
        return hasErrors(issues) ? 1 : 0;
    }
    // the whole design: every direction, and the ones not modelled
    const auto issues = validateDesign(l.design);
    for (const auto& i : issues) out << formatIssueIn(i, issueDirection(i)) << "\n";
    if (!hasErrors(issues)) {
        std::string dirs;
        for (const auto& [direction, r] : modelledDirections(l.design))
            dirs += (dirs.empty() ? "" : ", ") + std::string(directionName(direction));
        out << "ok: the design " << (issues.empty() ? "passes every check" : "has no errors")
            << " (modelled directions: " << dirs << ")\n";
    }
    return hasErrors(issues) ? 1 : 0;
}

// The Maxwell branches the solver realises from the par-list: the FIELD carries the
// design's count (viscous.branches); NNLS may leave some at zero weight, which are dropped.
// Fractional-kv's spring-pot is realised as the same network in the solver; the
// variable-frequency routine carries the count but follows one branch on line.
ViscousNetwork solverNetwork(const ModelParameters& p, Routine r) {
    if (r == Routine::FractionalKelvinVoigt)
        return realizeFractionalLaw(p.viscousLaw, p.realization);
    return p.viscous;
}

// The elastic curve as its kind holds it (the keys of the design file's elastic block).
ojson elasticJson(const ElasticParameters& e) {
    ojson j = {{"kind", std::string(elasticKindName(e.kind))}};
    if (e.kind == ElasticKind::Table) {
        ojson rows = ojson::array();
        for (const ElasticPoint& pt : e.table)
            rows.push_back(ojson::array({pt.deflectionMm, pt.forceN}));
        j["table"] = rows;
        j["scale_pos"] = e.scalePos;
        j["scale_neg"] = e.scaleNeg;
        return j;
    }
    j.update({{"k", e.kNPerMm},
              {"x1", e.x1Mm},
              {"x2", e.x2Mm},
              {"c1", e.c1NPerMm3},
              {"c2", e.c2NPerMm3},
              {"kmax", e.kmaxNPerMm}});
    if (e.kind == ElasticKind::PolynomialAsymmetric)
        j.update({{"x1_neg", e.x1NegMm},
                  {"x2_neg", e.x2NegMm},
                  {"c1_neg", e.c1NegNPerMm3},
                  {"c2_neg", e.c2NegNPerMm3},
                  {"kmax_neg", e.kmaxNegNPerMm}});
    return j;
}

ojson parametersJson(const ModelParameters& p, Routine routine) {
    ojson branches = ojson::array();
    const ViscousNetwork net = solverNetwork(p, routine);
    for (const auto& b : net.branches)
        branches.push_back(
            {{"k_n_per_mm", b.kNPerMm}, {"c_ns_per_mm", b.cNsPerMm}, {"tau_s", b.tauS()}});
    return {
        {"elastic", elasticJson(p.elastic)},
        {"friction", {{"ffmax_n", p.friction.ffmaxN}, {"x2_mm", p.friction.x2Mm}}},
        {"viscous",
         {{"alpha", p.viscousLaw.alpha},
          {"b_n_s_alpha_per_mm", p.viscousLaw.bNsAlphaPerMm},
          {"band_low_hz", p.realization.fLowHz},
          {"band_high_hz", p.realization.fHighHz},
          {"anchor_hz", p.realization.anchorHz},
          {"branch_count", p.realization.branchCount},
          {"nonzero_branches", net.branches.size()},
          {"variable_frequency", p.variableFrequency},
          {"cv_ns_per_mm", p.viscous.cvNsPerMm},
          {"branches", branches}}},
    };
}

// calibrate on a linear direction: k and c, and the loss angle they give at the
// calibration frequency.
void printLinear(const DirectionDesign& r, const Units& u, std::ostream& out) {
    const LinearInputs& l = r.linear;
    const double c = l.dampingNsPerMm();
    out << "linear:   k = " << n(l.kNPerMm) << " " << u.d.stiffness << ", c = " << sig(c, 6) << " "
        << u.d.damping
        << (l.byLossAngle ? " (from a loss angle of " + n(l.lossAngleDeg) + " deg at " +
                                n(l.frequencyHz) + " Hz)"
                          : std::string())
        << "\n";
    out << "          K*(w) = k + i w c: |K*| = "
        << sig(std::abs(std::complex<double>(l.kNPerMm, hzToRadPerS(l.frequencyHz) * c)), 6) << " "
        << u.d.stiffness << ", loss angle = "
        << fixed(radToDeg(std::atan2(hzToRadPerS(l.frequencyHz) * c, l.kNPerMm)), 4) << " deg at "
        << n(l.frequencyHz) << " Hz\n";
}

// calibrate on a hydro direction: the fluid branch derived from the peak, and the peak
// the derived branch reproduces.
void printHydro(const DirectionDesign& r, const ModelParameters& p, const Units& u,
                std::ostream& out) {
    const HydroInputs& h = r.hydro;
    out << "hydro:    k_static = " << n(h.kStaticNPerMm) << " " << u.d.stiffness
        << ", k_high = " << n(h.kHighNPerMm) << " " << u.d.stiffness << ", peak "
        << n(h.peakLossAngleDeg) << " deg at " << n(h.peakFrequencyHz) << " Hz\n";
    out << "fluid:    k_b = " << sig(p.hydro.kBulgeNPerMm, 6) << " " << u.d.stiffness
        << ", track mass m = " << sig(p.hydro.massNs2PerMm, 6) << " " << u.mass
        << ", damping c = " << sig(p.hydro.dampingNsPerMm, 6) << " " << u.d.damping << "\n";
    double fHz = 0.0, deg = 0.0;
    hydroLossPeak(h.kStaticNPerMm, p.hydro, fHz, deg);
    out << "reproduced loss-angle peak: " << fixed(deg, 4) << " deg at " << sig(fHz, 6) << " Hz\n";
}

int cmdCalibrate(const Args& a, std::ostream& out, std::ostream&) {
    const Loaded l = loadFor(a);
    const CalibrationResult c = calibrate(l.rubber);
    if (!c.ok()) (void)calibrated(l, a.positional[0]);  // throws with the errors
    const ModelParameters& p = c.parameters;
    const Model m(p);
    const Units u = unitsOf(l.direction);
    const CalibrationInputs& in = l.rubber.calibration;
    const BushingType type = l.rubber.type;
    if (a.flag("json")) {
        ojson j = {{"direction", directionName(l.direction)},
                   {"type", std::string(bushingTypeName(type))}};
        if (type == BushingType::Rubber) {
            // Reproduction check on time-domain loops (harmonic analysis of steady cycles).
            const LoopResult qs = simulateSteadyLoop(m, in.amplitudeMm, in.qsFrequencyHz);
            const LoopResult dy = simulateSteadyLoop(m, in.amplitudeMm, in.frequencyHz);
            j["routine"] = std::string(routineName(l.rubber.routine));
            j["parameters"] = parametersJson(p, l.rubber.routine);
            j["elastic_stiffness_at_amplitude_n_per_mm"] = c.elasticStiffnessNPerMm;
            j["reproduced"] = {{"k_qs", qs.harmonic.kDynNPerMm},
                               {"phase_qs_deg", qs.harmonic.lossAngleDeg},
                               {"k_dyn", dy.harmonic.kDynNPerMm},
                               {"phase_dyn_deg", dy.harmonic.lossAngleDeg}};
        } else if (type == BushingType::Linear) {
            j["linear"] = {{"k", l.rubber.linear.kNPerMm}, {"c", l.rubber.linear.dampingNsPerMm()}};
        } else {
            double fHz = 0.0, deg = 0.0;
            hydroLossPeak(l.rubber.hydro.kStaticNPerMm, p.hydro, fHz, deg);
            j["hydro"] = {{"k_static", l.rubber.hydro.kStaticNPerMm},
                          {"k_b", p.hydro.kBulgeNPerMm},
                          {"track_mass", p.hydro.massNs2PerMm},
                          {"damping", p.hydro.dampingNsPerMm},
                          {"reproduced_peak_frequency_hz", fHz},
                          {"reproduced_peak_loss_angle_deg", deg}};
        }
        ojson units = unitsJson(u);
        units["cubic"] = u.cubic;
        units["track_mass"] = u.mass;
        j["units"] = units;
        ojson warnings = ojson::array();
        for (const auto& i : c.issues) warnings.push_back(formatIssueIn(i, l.direction));
        j["warnings"] = warnings;
        out << j.dump(2) << "\n";
        return 0;
    }
    out << "direction " << directionName(l.direction) << ", " << bushingTypeName(type)
        << (type == BushingType::Rubber ? ", routine " + std::string(routineName(l.rubber.routine))
                                        : std::string())
        << "\n";
    if (type == BushingType::Linear) {
        printLinear(l.rubber, u, out);
    } else if (type == BushingType::Hydro) {
        printHydro(l.rubber, p, u, out);
    } else {
        const LoopResult qs = simulateSteadyLoop(m, in.amplitudeMm, in.qsFrequencyHz);
        const LoopResult dy = simulateSteadyLoop(m, in.amplitudeMm, in.frequencyHz);
        const std::string& xu = u.d.displacement;
        const std::string& ku = u.d.stiffness;
        const ElasticParameters& e = p.elastic;
        if (e.kind == ElasticKind::Table) {
            const ElasticCurve curve(e);
            out << "elastic:  table of " << e.table.size() << " points from "
                << n(e.table.front().deflectionMm) << " to " << n(e.table.back().deflectionMm)
                << " " << xu << " (Steffen, end slopes beyond), F(0) = " << n(curve.forceN(0.0))
                << " " << u.d.force << ", tangent at 0 = " << n(curve.tangentNPerMm(0.0)) << " "
                << ku << ", side scales " << n(e.scalePos) << " (x > 0), " << n(e.scaleNeg)
                << " (x < 0)\n";
        } else {
            const bool asym = e.kind == ElasticKind::PolynomialAsymmetric;
            out << "elastic:  K = " << n(e.kNPerMm) << " " << ku << (asym ? "; x > 0:" : ",")
                << " x1 = " << n(e.x1Mm) << " " << xu << ", x2 = " << n(e.x2Mm) << " " << xu
                << ", c1 = " << n(e.c1NPerMm3) << " " << u.cubic << ", c2 = " << n(e.c2NPerMm3)
                << " " << u.cubic << ", Kmax = " << n(e.kmaxNPerMm) << " " << ku << "\n";
            if (asym)
                out << "          x < 0: x1 = " << n(e.x1NegMm) << " " << xu
                    << ", x2 = " << n(e.x2NegMm) << " " << xu << ", c1 = " << n(e.c1NegNPerMm3)
                    << " " << u.cubic << ", c2 = " << n(e.c2NegNPerMm3) << " " << u.cubic
                    << ", Kmax = " << n(e.kmaxNegNPerMm) << " " << ku << " (on |x|)\n";
        }
        out << "          Ke at x0 = " << fixed(c.elasticStiffnessNPerMm, 3) << " " << ku << "\n";
        out << "friction: Ffmax = " << fixed(p.friction.ffmaxN, 4) << " " << u.d.force
            << ", x2 = " << fixed(p.friction.x2Mm, 6) << " " << xu << "\n";
        out << "viscous:  K_v(w) = b (i w)^alpha with alpha = " << fixed(p.viscousLaw.alpha, 6)
            << ", b = " << fixed(p.viscousLaw.bNsAlphaPerMm, 6) << " " << u.law << "\n";
        const ViscousNetwork net = solverNetwork(p, l.rubber.routine);
        const int count = p.realization.branchCount;
        const std::string band = n(p.realization.fLowHz) + "-" + n(p.realization.fHighHz) +
                                 " Hz (exact at " + n(p.realization.anchorHz) + " Hz)";
        if (p.variableFrequency) {
            out << "          variable frequency: one Maxwell branch following the excitation\n"
                << "          frequency (from f_cal = " << n(p.vfInitialFrequencyHz)
                << " Hz); the FIELD carries viscous.branches = " << count << "\n"
                << "          and the band " << band << ", which this routine does not use\n";
        } else {
            out << "          realised by " << count
                << " Maxwell branches (viscous.branches, as the FIELD carries)\n"
                << "          over " << band << "\n";
            if (net.branches.size() != static_cast<std::size_t>(count))
                out << "          " << net.branches.size() << " carry weight, "
                    << count - static_cast<int>(net.branches.size())
                    << " come out at zero weight and are dropped (in the solver too)\n";
            if (l.rubber.routine == Routine::FractionalKelvinVoigt)
                out << "          (the designer evaluates the spring-pot exactly; the solver runs "
                       "this network)\n";
            out << "          cv = " << sig(net.cvNsPerMm, 6) << " " << u.d.damping << "\n";
            out << "          i     k [" << ku << "]"
                << std::string(ku.size() < 12 ? 12 - ku.size() : 0, ' ') << "c [" << u.d.damping
                << "]" << std::string(u.d.damping.size() < 12 ? 12 - u.d.damping.size() : 0, ' ')
                << "tau [s]\n";
            for (std::size_t i = 0; i < net.branches.size(); ++i) {
                const auto& b = net.branches[i];
                char buf[160];
                std::snprintf(buf, sizeof buf, "          %-4zu  %-16.9g  %-16.9g  %.6g\n", i + 1,
                              b.kNPerMm, b.cNsPerMm, b.tauS());
                out << buf;
            }
        }
        out << "reproduced by time-domain loops at x0 = " << n(in.amplitudeMm) << " " << xu
            << ":\n";
        out << "  f_qs  = " << n(in.qsFrequencyHz)
            << " Hz: K = " << fixed(qs.harmonic.kDynNPerMm, 3) << " " << ku
            << ", loss angle = " << fixed(qs.harmonic.lossAngleDeg, 4) << " deg\n";
        out << "  f_cal = " << n(in.frequencyHz) << " Hz: K = " << fixed(dy.harmonic.kDynNPerMm, 3)
            << " " << ku << ", loss angle = " << fixed(dy.harmonic.lossAngleDeg, 4) << " deg\n";
    }
    for (const auto& i : c.issues) out << formatIssueIn(i, l.direction) << "\n";
    return 0;
}

int cmdCompareRoutines(const Args& a, std::ostream& out, std::ostream&) {
    const Loaded l = loadFor(a);
    if (l.rubber.type != BushingType::Rubber)
        throw UsageError("compare-routines needs a rubber direction");
    const double amps[] = {0.2, 0.5, 1.0, 1.5, 2.0};
    const double freqs[] = {0.03, 5.0, 15.0, 51.0};
    ojson j = ojson::object();
    std::ostringstream text;
    const Units u = unitsOf(l.direction);
    j["units"] = {{"amplitude", u.d.displacement}, {"k_dyn", u.d.stiffness}, {"loss_angle", "deg"}};
    text << "direction " << directionName(l.direction) << ": K_dyn [" << u.d.stiffness
         << "] / loss angle [deg] from steady time-domain loops\n";
    for (Routine r : allRoutines()) {
        DirectionDesign d = l.rubber;
        d.routine = r;
        const CalibrationResult c = calibrate(d);
        const std::string name(routineName(r));
        text << "\nroutine " << name << (c.ok() ? "" : ": cannot be calibrated") << "\n";
        if (!c.ok()) {
            for (const auto& i : c.issues)
                if (i.severity == Severity::Error)
                    text << "  " << formatIssueIn(i, l.direction) << "\n";
            j[name] = nullptr;
            continue;
        }
        const Model m(c.parameters);
        char buf[64];
        std::snprintf(buf, sizeof buf, "  %-8s", ("x0 [" + u.d.displacement + "]").c_str());
        text << buf;
        for (double f : freqs) {
            std::snprintf(buf, sizeof buf, " | %16s", (formatNumber(f) + " Hz").c_str());
            text << buf;
        }
        text << "\n";
        ojson rows = ojson::array();
        for (double a0 : amps) {
            std::snprintf(buf, sizeof buf, "  %7.2f ", a0);
            text << buf;
            for (double f : freqs) {
                const LoopResult lr = simulateSteadyLoop(m, a0, f, 1024);
                std::snprintf(buf, sizeof buf, " | %8.1f / %5.2f", lr.harmonic.kDynNPerMm,
                              lr.harmonic.lossAngleDeg);
                text << buf;
                rows.push_back({{"amplitude", a0},
                                {"frequency_hz", f},
                                {"k_dyn", lr.harmonic.kDynNPerMm},
                                {"loss_angle_deg", lr.harmonic.lossAngleDeg}});
            }
            text << "\n";
        }
        j[name] = rows;
    }
    out << (a.flag("json") ? j.dump(2) + "\n" : text.str());
    return 0;
}

}  // namespace

std::vector<CommandSpec> designCommands() {
    return {
        {"new", "", "", "print the default design (JSON)", {}, cmdNew},
        {"check",
         "DESIGN",
         "the design file (bushing-design JSON)",
         "list validity issues, one per line; exit 1 on errors (without --direction and\n"
         "--routine: every direction of the design)",
         {directionOption(), routineOption()},
         cmdCheck},
        {"calibrate",
         "DESIGN",
         "the design file (bushing-design JSON)",
         "the direction's derived model: rubber (elastic, friction, viscous branches),\n"
         "linear (k, c) or hydro (k_b, track mass, damping, peak)",
         {directionOption(), routineOption(), jsonOption()},
         cmdCalibrate},
        {"compare-routines",
         "DESIGN",
         "the design file (bushing-design JSON)",
         "K_dyn and loss angle of every routine on the thesis grid (amplitudes 0.2 to\n"
         "2 mm, 0.03 to 51 Hz) from steady time-domain loops",
         {directionOption(), jsonOption()},
         cmdCompareRoutines},
    };
}

}  // namespace bushing::cli
