#include "bushing/core/export/datasheet.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/display_number.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {

// A quoted input: the significant digits the designer's sliders round to.
std::string n(double v) {
    return displayNumber(v, 6);
}

std::string sig(double v, int digits) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string fixed(double v, int decimals) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

// The Maxwell branches the solver realises (as `bushing-cli calibrate` lists them): the
// fractional-kv spring-pot runs as the realisation of its law in the solver.
ViscousNetwork solverNetwork(const ModelParameters& p, Routine r) {
    if (r == Routine::FractionalKelvinVoigt)
        return realizeFractionalLaw(p.viscousLaw, p.realization);
    return p.viscous;
}

}  // namespace

DerivedParameters derivedParameters(Direction direction, const DirectionDesign& d) {
    DerivedParameters out;
    const CalibrationResult c = calibrate(d);
    if (!c.ok()) return out;
    const bool rot = isRotational(direction);
    const DirectionUnits u = directionUnitsFor(rot, UnitText::Unicode);
    const std::string& xu = u.displacement;
    const std::string& ku = u.stiffness;
    const std::string cubic = unitLabel(UnitKind::Cubic, rot, UnitText::Unicode);
    const ModelParameters& p = c.parameters;
    auto& lines = out.lines;
    if (d.type == BushingType::Linear) {
        const LinearInputs& l = d.linear;
        const double cd = l.dampingNsPerMm();
        const double w = hzToRadPerS(l.frequencyHz);
        lines.push_back("linear: k = " + n(l.kNPerMm) + " " + ku + ", c = " + sig(cd, 6) + " " +
                        u.damping +
                        (l.byLossAngle ? " (from a loss angle of " + n(l.lossAngleDeg) +
                                             "\u00b0 at " + n(l.frequencyHz) + " Hz)"
                                       : std::string()));
        lines.push_back("K*(\u03c9) = k + i\u03c9c: |K*| = " +
                        sig(std::abs(std::complex<double>(l.kNPerMm, w * cd)), 6) + " " + ku +
                        ", loss angle " + fixed(radToDeg(std::atan2(w * cd, l.kNPerMm)), 4) +
                        "\u00b0 at " + n(l.frequencyHz) + " Hz");
        return out;
    }
    if (d.type == BushingType::Hydro) {
        const HydroInputs& h = d.hydro;
        const std::string mass = u.force + "\u00b7s\u00b2/" + xu;
        lines.push_back("hydro: k<sub>static</sub> = " + n(h.kStaticNPerMm) + " " + ku +
                        ", k<sub>high</sub> = " + n(h.kHighNPerMm) + " " + ku + ", peak " +
                        n(h.peakLossAngleDeg) + "\u00b0 at " + n(h.peakFrequencyHz) + " Hz");
        lines.push_back("fluid: k<sub>b</sub> = " + sig(p.hydro.kBulgeNPerMm, 6) + " " + ku +
                        ", track mass m = " + sig(p.hydro.massNs2PerMm, 6) + " " + mass +
                        ", damping c = " + sig(p.hydro.dampingNsPerMm, 6) + " " + u.damping);
        double fHz = 0.0, deg = 0.0;
        hydroLossPeak(h.kStaticNPerMm, p.hydro, fHz, deg);
        lines.push_back("reproduced loss-angle peak: " + fixed(deg, 4) + "\u00b0 at " +
                        sig(fHz, 6) + " Hz");
        return out;
    }
    const CalibrationInputs& in = d.calibration;
    const ElasticParameters& e = p.elastic;
    if (e.kind == ElasticKind::Table) {
        const ElasticCurve curve(e);
        lines.push_back("elastic: table of " + std::to_string(e.table.size()) + " points from " +
                        n(e.table.front().deflectionMm) + " to " + n(e.table.back().deflectionMm) +
                        " " + xu + ", F(0) = " + n(curve.forceN(0.0)) + " " + u.force +
                        ", tangent at 0 = " + n(curve.tangentNPerMm(0.0)) + " " + ku +
                        ", side scales " + n(e.scalePos) + " (positive side), " + n(e.scaleNeg) +
                        " (negative side)");
        std::string points;
        for (const ElasticPoint& pt : e.table)
            points += (points.empty() ? "" : ", ") + n(pt.deflectionMm) + " " + xu + ": " +
                      n(pt.forceN) + " " + u.force;
        lines.push_back("table (before the side scales): " + points);
    } else {
        auto side = [&](double x1, double x2, double c1, double c2, double kmax) {
            return "x<sub>1</sub> = " + n(x1) + " " + xu + ", x<sub>2</sub> = " + n(x2) + " " + xu +
                   ", c<sub>1</sub> = " + n(c1) + " " + cubic + ", c<sub>2</sub> = " + n(c2) + " " +
                   cubic + ", K<sub>max</sub> = " + n(kmax) + " " + ku;
        };
        const std::string pos = side(e.x1Mm, e.x2Mm, e.c1NPerMm3, e.c2NPerMm3, e.kmaxNPerMm);
        if (e.kind == ElasticKind::PolynomialAsymmetric) {
            lines.push_back("elastic: K = " + n(e.kNPerMm) + " " + ku + "; positive side: " + pos);
            lines.push_back(
                "elastic, negative side (on |x|): " +
                side(e.x1NegMm, e.x2NegMm, e.c1NegNPerMm3, e.c2NegNPerMm3, e.kmaxNegNPerMm));
        } else {
            lines.push_back("elastic: K = " + n(e.kNPerMm) + " " + ku + ", " + pos);
        }
    }
    lines.push_back("K<sub>e</sub> at x<sub>0</sub> = " + fixed(c.elasticStiffnessNPerMm, 3) + " " +
                    ku);
    lines.push_back("friction: F<sub>f,max</sub> = " + fixed(p.friction.ffmaxN, 4) + " " + u.force +
                    ", x<sub>2</sub> = " + fixed(p.friction.x2Mm, 6) + " " + xu);
    lines.push_back("viscous: K<sub>v</sub>(\u03c9) = b (i\u03c9)^\u03b1 with \u03b1 = " +
                    fixed(p.viscousLaw.alpha, 6) + ", b = " + fixed(p.viscousLaw.bNsAlphaPerMm, 6) +
                    " " + u.force + "\u00b7s^\u03b1/" + xu);
    const ViscousNetwork net = solverNetwork(p, d.routine);
    const int count = p.realization.branchCount;
    const std::string band = n(p.realization.fLowHz) + "\u2013" + n(p.realization.fHighHz) +
                             " Hz (exact at " + n(p.realization.anchorHz) + " Hz)";
    if (p.variableFrequency) {
        lines.push_back(
            "variable frequency: one Maxwell branch following the excitation "
            "frequency (from f<sub>cal</sub> = " +
            n(p.vfInitialFrequencyHz) + " Hz); the FIELD carries " + std::to_string(count) +
            " branches and the band " + band + ", which this routine does not use");
    } else {
        std::string r = "realised by " + std::to_string(count) + " Maxwell branches over " + band;
        if (net.branches.size() != static_cast<std::size_t>(count))
            r += "; " + std::to_string(net.branches.size()) +
                 " carry weight, the others are dropped";
        lines.push_back(r + "; c<sub>v</sub> = " + sig(net.cvNsPerMm, 6) + " " + u.damping);
        if (d.routine == Routine::FractionalKelvinVoigt)
            lines.push_back(
                "(the designer evaluates the spring-pot exactly; the solver runs this "
                "network)");
        out.branches.push_back({"i", "k [" + ku + "]", "c [" + u.damping + "]", "\u03c4 [s]"});
        for (std::size_t i = 0; i < net.branches.size(); ++i) {
            const MaxwellBranch& b = net.branches[i];
            out.branches.push_back(
                {std::to_string(i + 1), sig(b.kNPerMm, 6), sig(b.cNsPerMm, 6), sig(b.tauS(), 4)});
        }
    }
    const Model m(p);
    const LoopResult qs = simulateSteadyLoop(m, in.amplitudeMm, in.qsFrequencyHz);
    const LoopResult dy = simulateSteadyLoop(m, in.amplitudeMm, in.frequencyHz);
    lines.push_back("reproduced by time-domain loops at x<sub>0</sub> = " + n(in.amplitudeMm) +
                    " " + xu + ": f<sub>qs</sub> = " + n(in.qsFrequencyHz) +
                    " Hz: K = " + fixed(qs.harmonic.kDynNPerMm, 3) + " " + ku + ", loss angle " +
                    fixed(qs.harmonic.lossAngleDeg, 4) + "\u00b0; f<sub>cal</sub> = " +
                    n(in.frequencyHz) + " Hz: K = " + fixed(dy.harmonic.kDynNPerMm, 3) + " " + ku +
                    ", loss angle " + fixed(dy.harmonic.lossAngleDeg, 4) + "\u00b0");
    return out;
}

namespace {

// A direction with inputs of its own and the directions that are the same bushing.
struct Group {
    Direction direction = Direction::X;
    std::vector<Direction> members;  // direction first, then its same_as followers
    const DirectionDesign* design = nullptr;
};

std::vector<Group> groupsOf(const Design& d) {
    std::vector<Group> out;
    for (Direction dir : kAllDirections) {
        const auto it = d.directions.find(dir);
        if (it == d.directions.end()) continue;
        Group g{dir, {dir}, &it->second};
        for (Direction other : kAllDirections) {
            const auto s = d.sameAs.find(other);
            if (s != d.sameAs.end() && s->second == dir) g.members.push_back(other);
        }
        out.push_back(g);
    }
    return out;
}

std::string memberNames(const Group& g) {
    std::string s;
    for (Direction m : g.members) s += (s.empty() ? "" : " = ") + std::string(directionName(m));
    return s;
}

std::string typeText(const DirectionDesign& d) {
    std::string s(bushingTypeName(d.type));
    if (d.type == BushingType::Rubber) s += ", routine " + std::string(routineName(d.routine));
    return s;
}

// One direction's inputs: symbol, value (the spin boxes' rounding, 4 significant digits),
// unit per row.
std::vector<DatasheetInput> inputsOf(const Group& g) {
    std::vector<DatasheetInput> rows;
    const DirectionDesign& d = *g.design;
    const bool rot = isRotational(g.direction);
    for (const InputDef& in : designInputs()) {
        if (in.type != d.type || !inputUsed(d, in)) continue;
        const double v = in.get(d);
        rows.push_back({std::string(in.symbolHtml),
                        in.count ? std::to_string(static_cast<int>(v)) : n(v),
                        unitLabel(in.unit, rot, UnitText::Unicode),
                        d.originOf(std::string(in.key)) == InputOrigin::Assumed});
    }
    return rows;
}

}  // namespace

namespace {
// The FIELD text with each SPLINE's X and Y values summarised: a table curve's SPLINE holds
// about a thousand samples (field_export.cpp), pages of numbers a datasheet's reader does not
// read; the statement, its id and the count stay, the export file has the values.
std::string withSplinesSummarised(const std::string& text) {
    std::istringstream in(text);
    std::string out, line;
    bool inSpline = false;
    std::size_t values = 0;
    auto close = [&] {
        if (!inSpline) return;
        out += "! (" + std::to_string(values / 2) +
               " X and Y samples: see the file bushing-cli export --format adams-field writes)\n";
        inSpline = false;
    };
    while (std::getline(in, line)) {
        if (inSpline && !line.empty() && line.front() == ',') {
            // one comma before each value (", X = a, b" holds two)
            values += static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
            continue;
        }
        close();
        out += line + "\n";
        if (line.rfind("SPLINE/", 0) == 0) {
            inSpline = true;
            values = 0;
        }
    }
    close();
    return out;
}
}  // namespace

DatasheetContent datasheetContent(const Design& design, const DatasheetOptions& options) {
    const auto modelled = modelledDirections(design);
    if (modelled.empty())
        throw InputError("", 0, 0, "directions",
                         "the design models no direction: there is nothing to put on a datasheet");
    // the plotted direction: the one asked for when the design models it
    std::size_t shown = 0;
    for (std::size_t i = 0; i < modelled.size(); ++i)
        if (modelled[i].first == options.plot.direction) shown = i;
    PlotOptions po = options.plot;
    po.direction = modelled[shown].first;
    po.directionModelled = true;
    DatasheetContent c;
    c.evaluation = evaluate(modelled[shown].second, po);
    const Evaluation& e = c.evaluation;
    const std::string issued = options.issued.empty() ? "not dated" : options.issued;
    c.issued = options.issued;
    c.title = design.name;
    c.subtitle = "Bushing datasheet  \u00b7  issued " + issued;
    if (!options.source.empty()) c.subtitle += "  \u00b7  design file " + options.source;
    c.unitsNote =
        "Units: translational directions mm, N, N/mm; rotational directions (rx, ry, rz) deg, "
        "N\u00b7mm, N\u00b7mm/deg; frequencies Hz, loss angles deg.";
    c.creator = std::string("Bushing Designer ") + BUSHING_VERSION;
    c.footer = design.name + "  \u00b7  " + c.creator + " datasheet";

    const std::vector<Group> groups = groupsOf(design);
    for (const Group& g : groups) {
        c.directions.push_back({g.direction, memberNames(g), typeText(*g.design), inputsOf(g),
                                derivedParameters(g.direction, *g.design)});
        if (g.direction == po.direction)
            c.plotsHeading = "Plots of direction " + memberNames(g) + ", " + typeText(*g.design);
    }
    // what the data did not say, by direction
    for (const Group& g : groups)
        if (const std::string assumed = assumedInputsText(*g.design, isRotational(g.direction));
            !assumed.empty())
            c.notes.push_back(memberNames(g) + ": " + assumed + ".");
    std::string notModelled;
    for (Direction dir : kAllDirections)
        if (!design.directions.count(dir) && !design.sameAs.count(dir))
            notModelled += (notModelled.empty() ? "" : ", ") + std::string(directionName(dir));
    if (!notModelled.empty())
        c.notes.push_back("Not modelled: " + notModelled + " (exported as zero stiffness).");

    const std::vector<Issue> findings = validateDesign(design);
    c.noFindings = "No findings: every modelled direction passes every check.";
    for (const Issue& i : findings) {
        // the message in the units of its direction (rotational: deg, N*mm)
        std::string text = inDirectionUnits(i.message, issueDirection(i));
        if (!i.inputs.empty()) text = "[" + i.inputs.front() + "] " + text;
        c.findings.push_back({i.severity == Severity::Error, text});
    }

    if (!po.measured.empty()) {
        c.deviationHeading = "Measured data: deviation of the model, direction " +
                             std::string(directionName(po.direction));
        std::string files;
        for (const auto& m : po.measured)
            if (m) files += (files.empty() ? "" : ", ") + m->source;
        c.deviationFiles = "Files: " + files;
        c.deviationIsTable = e.deviation.has_value();
        c.deviation = e.deviation
                          ? deviationTableIn(*e.deviation, po.direction)
                          : (e.deviationError.empty() ? kNotComparableMessage : e.deviationError);
    }

    c.derivedHeading = "Derived parameters (as bushing-cli calibrate prints them)";
    c.fieldHeading =
        "Adams FIELD statements (as bushing-cli export --format adams-field writes them)";
    FieldExportOptions fo = options.field;
    fo.timestamp = issued;
    if (hasErrors(findings)) {
        c.fieldMessage = "Not exported: the design has errors (see the validity findings).";
    } else {
        try {
            c.fieldText = withSplinesSummarised(exportFieldStatements(design, fo));
        } catch (const InputError& err) {
            c.fieldMessage = "Not exported: " + err.detail;
        }
    }
    return c;
}

}  // namespace bushing::core
