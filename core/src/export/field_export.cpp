#include "bushing/core/export/field_export.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "adams_text.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

std::string utcTimestampNow() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

namespace {

// A value list (ARRAY's NUMBERS, SPLINE's X and Y): a break leaves the line without its
// comma, the next line's leading comma separates the values (NUMBERS=r1[,r2,...]).
void writeValueList(std::ostream& out, const std::string& head, const std::vector<double>& v) {
    std::string line = head;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string tok = fortranNumber(v[i]);
        if (line.size() + 2 + tok.size() > 80) {
            out << line << "\n";
            line = ", " + tok;
        } else {
            line += (line.back() == ' ' ? "" : ", ") + tok;
        }
    }
    out << line << "\n";
}

}  // namespace

std::string exportFieldStatements(const Design& d, const FieldExportOptions& o) {
    if (const std::string errs = calibrationErrors(d); !errs.empty())
        throw InputError("", 0, 0, "", "the design has errors, export refused: " + errs);
    if (o.library.empty() || o.routine.empty() ||
        o.library.find_first_of(" ,:!\\") != std::string::npos ||
        o.routine.find_first_of(" ,:!\\") != std::string::npos)
        throw InputError("", 0, 0, "",
                         "library and routine names must be non-empty words without spaces, "
                         "commas, colons or backslashes");
    std::ostringstream out;
    const std::string stamp = o.timestamp.empty() ? utcTimestampNow() : o.timestamp;
    out << commentBlock(std::string("Bushing Designer ") + BUSHING_VERSION +
                        ": FIELD statements for bushing '" + d.name + "'");
    out << commentBlock("exported " + stamp + "; units " + unitSystemName(o.units) +
                        (o.units == UnitSystem::MNS
                             ? " (length m, force N, torque N*m, time s, angle rad)"
                             : " (length mm, force N, torque N*mm, time s, angle rad)"));
    out << commentBlock(
        "One FIELD per modelled direction between markers I = " + std::to_string(o.iMarker) +
        " and J = " + std::to_string(o.jMarker) + "; each returns only its own component.");
    if (o.parListInArray)
        out << commentBlock(
            "Each FIELD's par-list is the NUMBERS of the ARRAY with the FIELD's id; the FIELD's "
            "USER(0, id) names that ARRAY (the library reads it with the Adams utility "
            "c_gtaray).");
    // the layout of each type the file holds (README, par-list table)
    bool holds[3] = {false, false, false};
    for (const auto& [direction, r] : modelledDirections(d)) holds[static_cast<int>(r.type)] = true;
    const std::string layout = "USER par-list layout v" + std::to_string(kParListVersion) + ", ";
    if (holds[static_cast<int>(BushingType::Rubber)])
        out << commentBlock(
            layout +
            "rubber (model 1): version, model, routine, direction, units, K, x1, x2, c1, c2, "
            "Kmax, Ffmax, friction x2, alpha, b, band low, band high, anchor, branches, tau "
            "margin. Routine codes: 1 exact, 2 qs-phase, 3 kmax, 4 original, 6 fractional-kv "
            "(a record: the network is realised from alpha, b and the band), 5 "
            "variable-frequency (one branch following the on-line frequency estimate)");
    if (holds[static_cast<int>(BushingType::Linear)])
        out << commentBlock(layout +
                            "linear (model 2): version, model, routine 0, direction, units, k, c");
    if (holds[static_cast<int>(BushingType::Hydro)])
        out << commentBlock(layout +
                            "hydro (model 3): version, model, routine 0, direction, units, "
                            "k_static, k_b, track mass m (N*s^2 per length unit; kg in m-N-s), "
                            "track damping c");
    int id = o.fieldId;
    for (const auto& [direction, r] : modelledDirections(d)) {
        const std::string name = directionName(direction);
        const CalibrationResult cal = calibrate(r);
        const CalibrationInputs& c = r.calibration;
        const std::string xu = unitLabel(UnitKind::Length, isRotational(direction)),
                          fu = unitLabel(UnitKind::Force, isRotational(direction));
        const auto target = d.sameAs.find(direction);
        const std::string same = target != d.sameAs.end() ? std::string(" (same as ") +
                                                                directionName(target->second) + ")"
                                                          : "";
        if (r.type != BushingType::Rubber) {
            out << "!\n"
                << commentBlock("direction " + name + same + ": " +
                                std::string(bushingTypeName(r.type)));
            if (r.type == BushingType::Linear)
                out << commentBlock("k = " + formatNumber(r.linear.kNPerMm) + " " + fu + "/" + xu +
                                    ", c = " + formatNumber(r.linear.dampingNsPerMm()) + " " + fu +
                                    "*s/" + xu);
            else
                out << commentBlock("k_static = " + formatNumber(r.hydro.kStaticNPerMm) +
                                    ", k_high = " + formatNumber(r.hydro.kHighNPerMm) + " " + fu +
                                    "/" + xu + ", loss-angle peak " +
                                    formatNumber(r.hydro.peakLossAngleDeg) + " deg at " +
                                    formatNumber(r.hydro.peakFrequencyHz) + " Hz");
        } else {
            out << "!\n"
                << commentBlock("direction " + name + same + ": rubber, routine " +
                                std::string(routineName(r.routine)));
            out << commentBlock("calibration: f_cal = " + formatNumber(c.frequencyHz) +
                                " Hz, f_qs = " + formatNumber(c.qsFrequencyHz) +
                                " Hz, x0 = " + formatNumber(c.amplitudeMm) + " " + xu +
                                ", K_qs = " + formatNumber(c.kQsNPerMm) + " " + fu + "/" + xu +
                                ", phi_qs = " + formatNumber(c.phaseQsDeg) +
                                " deg, K_dyn = " + formatNumber(c.kDynNPerMm) + " " + fu + "/" +
                                xu + ", phi_dyn = " + formatNumber(c.phaseDynDeg) + " deg");
            if (r.routine == Routine::Kmax || r.routine == Routine::Original)
                out << commentBlock("Ffmax = " + formatNumber(c.ffmaxN) + " " + fu +
                                    ", friction Kmax = " + formatNumber(c.kmaxFrictionNPerMm) +
                                    " " + fu + "/" + xu);
        }
        // what the data did not say (a fit to a quasi-static test: the dynamic points)
        if (const std::string assumed = assumedInputsText(r, isRotational(direction));
            !assumed.empty())
            out << commentBlock("ASSUMED" + assumed.substr(std::string("assumed").size()));
        // a table curve: its SPLINE statement (the FIELD's id) beside the FIELD
        const bool table = r.type == BushingType::Rubber && r.elastic.kind == ElasticKind::Table;
        const std::vector<double> par =
            encodeParList(cal.parameters, r.routine, direction, o.units, r.type, table ? id : 0);
        // a list longer than USER(...) takes (a table) goes in the ARRAY form
        const bool inArray =
            o.parListInArray || par.size() > static_cast<std::size_t>(kMaxUserConstants);
        if (r.type == BushingType::Rubber && r.elastic.kind != ElasticKind::Polynomial)
            out << commentBlock(
                "elastic curve " + std::string(elasticKindName(r.elastic.kind)) +
                (table ? ": " + std::to_string(r.elastic.table.size()) +
                             " points (USER par-list layout v2: kind 3, SPLINE id, scales, the "
                             "points); SPLINE/" +
                             std::to_string(id) +
                             " is the same curve sampled densely (read through c_akispl in "
                             "Adams); the par-list is in ARRAY/" +
                             std::to_string(id) + " (more than 30 constants)"
                       : " (USER par-list layout v2: kind 2, then x1, x2, c1, c2, Kmax of the "
                         "negative side)"));
        if (table) {
            const SplineSamples sp = tableSplineSamples(cal.parameters.elastic, direction, o.units);
            out << "SPLINE/" << id << "\n";
            writeValueList(out, ", X = ", sp.x);
            writeValueList(out, ", Y = ", sp.y);
        }
        if (inArray) {
            out << "ARRAY/" << id << ", IC, SIZE = " << par.size() << "\n";
            writeValueList(out, ", NUMBERS = ", par);
            out << "FIELD/" << id << "\n, I = " << o.iMarker << "\n, J = " << o.jMarker
                << "\n, FUNCTION = USER(" << fortranNumber(kParListInArray) << ", " << id
                << ")\\\n, ROUTINE = " << o.library << "::" << o.routine << "\n";
            ++id;
            continue;
        }
        out << "FIELD/" << id++ << "\n, I = " << o.iMarker << "\n, J = " << o.jMarker << "\n";
        std::string line = ", FUNCTION = USER(";
        for (std::size_t i = 0; i < par.size(); ++i) {
            const std::string tok = fortranNumber(par[i]) + (i + 1 < par.size() ? "," : ")\\");
            if (line.size() + 1 + tok.size() > 80) {
                // the line keeps its trailing comma: inside FUNCTION = USER(...) the next
                // line's leading comma only marks the continuation (the expression rule,
                // docs/guide.md section 5); read as a value list, the pair is an empty
                // constant, which Adams and the library refuse instead of merging numbers
                out << line << "\n";
                line = ", " + tok;
            } else {
                line += (line.back() == '(' ? "" : " ") + tok;
            }
        }
        out << line << "\n, ROUTINE = " << o.library << "::" << o.routine << "\n";
    }
    return out.str();
}

}  // namespace bushing::core
