#include "cli.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "bushing/core/adams.hpp"
#include "bushing/core/atomic_file.hpp"
#include "bushing/core/calibration.hpp"
#include "bushing/core/csv.hpp"
#include "bushing/core/curves.hpp"
#include "bushing/core/datasheet.hpp"
#include "bushing/core/design.hpp"
#include "bushing/core/direction_text.hpp"
#include "bushing/core/evaluation.hpp"
#include "bushing/core/fit.hpp"
#include "bushing/core/measured.hpp"
#include "bushing/core/runin.hpp"
#include "bushing/core/simulation.hpp"
#include "bushing/core/start_design.hpp"
#include "bushing/core/synthetic.hpp"
#include "bushing/core/units.hpp"
#include "bushing/core/validity.hpp"

namespace bushing::cli {

using namespace bushing::core;

namespace {

using ojson = nlohmann::ordered_json;

// Each subcommand's usage: `bushing-cli CMD --help` prints its own entry, `--help` all of them.
struct CommandUsage {
    const char* name;
    const char* text;
};
const CommandUsage kCommands[] = {
    {"new", "  new                                   print the default design (JSON)\n"},
    {"check",
     "  check DESIGN [--direction D] [--routine R]   list validity issues; exit 1 on errors\n"},
    {"calibrate",
     "  calibrate DESIGN [--direction D] [--routine R] [--json]\n"
     "              the direction's derived model: rubber (elastic, friction, viscous\n"
     "              branches), linear (k, c) or hydro (k_b, track mass, damping, peak)\n"},
    {"loop",
     "  loop DESIGN --amplitude X0 --frequency HZ [--routine R] [--cycles N] [--points N]\n"
     "              [--out FILE.csv|-] [--json]   steady loop; energy per cycle in N*mm\n"},
    {"sweep",
     "  sweep DESIGN --amplitude X0 --fmin HZ --fmax HZ [--points N]\n"
     "              [--method frequency|time] [--routine R] [--out FILE.csv|-]\n"},
    {"simulate",
     "  simulate DESIGN --input DISP.csv [--out FORCE.csv|-] [--routine R]\n"
     "              [--columns time=NAME|N,displacement=NAME|N] [--header-line N]\n"
     "              (the input's header as the measured importer reads it: time and\n"
     "              displacement columns with units, e.g. 'time [ms]', 'displacement [m]')\n"},
    {"runin",
     "  runin DESIGN [--amplitude X0] [--frequency HZ] [--cycles N] [--start "
     "centre|turning-point]\n"
     "              [--out FILE.csv|-] [--json]   the first N cycles (default 20) from rest,\n"
     "              as a solver starts: K_dyn, loss angle and mean force per cycle, and the\n"
     "              cycles until K_dyn is within 1 % of the steady loop's; --out writes the\n"
     "              force record from rest (defaults: the direction's reference loop)\n"},
    {"export",
     "  export DESIGN --format adams-field|adams-bus|adams-rig|csv --out FILE|-\n"
     "              [--field-id N] [--i-marker N] [--j-marker N] [--library NAME]\n"
     "              [--routine NAME] [--units mm-N-s|m-N-s] [--direction D]\n"
     "              [--travel MM[,DEG]] [--amplitude X0] [--frequency HZ] [--cycles N]\n"
     "              [--layout user|array]\n"
     "              (--routine here is the Adams routine name, default Fiesub; --units\n"
     "              applies to adams-field and adams-rig, adams-bus is written in mm-N-s;\n"
     "              I and J markers must differ; --travel: the adams-bus curves' range,\n"
     "              default 10 mm and 30 deg; adams-rig writes the test rig BASE.adm and\n"
     "              BASE.acf (--out BASE) driving --direction (default: the first\n"
     "              modelled) at X0 (mm or deg) and HZ for N cycles, default the run-in\n"
     "              to the steady loop plus one; X0 and HZ default to the direction's\n"
     "              reference loop, as runin's; --layout array puts each par-list in an\n"
     "              ARRAY the FIELD's USER(0, id) names)\n"},
    {"compare",
     "  compare DESIGN MEASURED.csv... [--direction D] [--routine R] [--json] [--out FILE|-]\n"
     "              [--columns ROLE=NAME|N,...] [--header-line N]\n"
     "              deviation table, model vs measurement (also the tool's own loop output)\n"},
    {"fit",
     "  fit MEASURED.csv... [--design START.json] [--free KEY[=LO:HI],...] [--routine R]\n"
     "              [--objective combined|stiffness|force|kv] [--amplitude X0]\n"
     "              [--direction D] [--max-evaluations N] [--out DESIGN.json]\n"
     "              [--columns ROLE=NAME|N,...] [--header-line N]\n"
     "              (least squares from several starts; says converged only when a\n"
     "              tolerance ended it, else stopped at the budget N, default 4000)\n"
     "              (--free names inputs the routine reads; a key it ignores is refused;\n"
     "              kv: fractional Kelvin-Voigt law by eq 4.9 with friction, applied as\n"
     "              routine fractional-kv; the stiffness points at one amplitude, --amplitude\n"
     "              picks it)\n"},
    {"compare-routines",
     "  compare-routines DESIGN [--direction D] [--json]   K_dyn and loss angle of every\n"
     "              routine on the thesis grid\n"},
    {"synthesize",
     "  synthesize DESIGN --kind loops|triangle|table --out FILE [--noise F] [--seed N]\n"
     "              (SYNTHETIC example data from the model plus noise)\n"},
    {"datasheet",
     "  datasheet DESIGN [--measured FILE...] --out FILE.pdf [--direction D] [--date ISO]\n"
     "              [--columns ROLE=NAME|N,...] [--header-line N]\n"
     "              A4 PDF to hand on: inputs, derived parameters, findings, the five plots of\n"
     "              direction D, the deviation table of the measured files (tests in D) and\n"
     "              the FIELD statements (export defaults); --date: the issue date printed\n"
     "              (default now, UTC; the same date gives the same file); exit 1 when the\n"
     "              design has errors (the sheet is written and lists them)\n"},
};
const char* kUsageFooter =
    "Common: --direction x|y|z|rx|ry|rz (default: x, or the first direction in the file);\n"
    "        COMMAND --help prints the command's usage.\n"
    "Measured files: columns are found by name (\"Axial Force [kN]\", \"Standardweg\") or, for\n"
    "        a name that says nothing, by unit; --columns time=NAME|N,displacement=...,\n"
    "        force=... names them (N: the column's number from 1; roles also frequency,\n"
    "        amplitude, stiffness, loss_angle, test), --header-line N the header row (from 1),\n"
    "        for every file of the command.\n"
    "Units: translational directions mm, N, N/mm; rotational (rx, ry, rz) deg, N*mm,\n"
    "N*mm/deg; s, Hz, loss angles in degrees; energies in N*mm.\n"
    "Exit codes: 0 ok, 1 check found errors, 2 bad input.\n";

std::string usage() {
    std::string u = "usage: bushing-cli COMMAND [ARGS]\n";
    for (const CommandUsage& c : kCommands) u += c.text;
    return u + kUsageFooter;
}

// The usage of `command`; nullptr for an unknown one.
const char* commandUsage(const std::string& command) {
    for (const CommandUsage& c : kCommands)
        if (command == c.name) return c.text;
    return nullptr;
}

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Args {
    std::string command;
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    std::map<std::string, bool> flags;

    bool flag(const std::string& f) const { return flags.count(f) > 0; }
    std::optional<std::string> opt(const std::string& k) const {
        auto it = options.find(k);
        if (it == options.end()) return std::nullopt;
        return it->second;
    }
    double number(const std::string& k, std::optional<double> def, bool positive = true) const {
        auto v = opt(k);
        if (!v) {
            if (!def) throw UsageError("missing --" + k);
            return *def;
        }
        double x = 0.0;
        const char* b = v->data();
        auto r = std::from_chars(b, b + v->size(), x);
        if (v->empty() || r.ec != std::errc() || r.ptr != b + v->size() || !std::isfinite(x))
            throw UsageError("--" + k + ": not a number: '" + *v + "'");
        if (positive && !(x > 0.0)) throw UsageError("--" + k + ": must be positive, got " + *v);
        return x;
    }
    int integer(const std::string& k, int def, int lo, int hi) const {
        auto v = opt(k);
        if (!v) return def;
        int x = 0;
        const char* b = v->data();
        auto r = std::from_chars(b, b + v->size(), x);
        if (v->empty() || r.ec != std::errc() || r.ptr != b + v->size())
            throw UsageError("--" + k + ": not an integer: '" + *v + "'");
        if (x < lo || x > hi)
            throw UsageError("--" + k + ": must lie between " + std::to_string(lo) + " and " +
                             std::to_string(hi) + ", got " + *v);
        return x;
    }
};

Args parseArgs(const std::vector<std::string>& a, const std::vector<std::string>& valueOptions,
               const std::vector<std::string>& flagOptions) {
    Args r;
    r.command = a.empty() ? "" : a[0];
    for (std::size_t i = 1; i < a.size(); ++i) {
        const std::string& s = a[i];
        if (s.rfind("--", 0) == 0) {
            std::string name = s.substr(2), value;
            const auto eq = name.find('=');
            bool hasValue = false;
            if (eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
                hasValue = true;
            }
            bool isValue = false, isFlag = false;
            for (const auto& v : valueOptions) isValue = isValue || v == name;
            for (const auto& f : flagOptions) isFlag = isFlag || f == name;
            if (isFlag && !hasValue) {
                r.flags[name] = true;
            } else if (isValue) {
                if (!hasValue) {
                    if (i + 1 >= a.size()) throw UsageError("--" + name + " needs a value");
                    value = a[++i];
                }
                if (r.options.count(name)) throw UsageError("--" + name + " given twice");
                r.options[name] = value;
            } else {
                throw UsageError("unknown option '" + s + "' for '" + r.command + "'");
            }
        } else {
            r.positional.push_back(s);
        }
    }
    return r;
}

struct Loaded {
    Design design;
    Direction direction = Direction::X;
    DirectionDesign rubber;
};

// The direction --direction names, or without the option the design's first direction with
// inputs of its own (x when it has them; file order). A usage error for a name that is not a
// direction or one without inputs of its own in `d` (`where`: "this design").
Direction ownDirectionOption(const Args& a, const Design& d, const std::string& where) {
    const auto name = a.opt("direction");
    if (!name) return d.directions.begin()->first;  // a design has at least one
    const std::optional<Direction> dir = directionFromName(*name);
    if (!dir)
        throw UsageError("--direction: unknown direction '" + *name +
                         "' (expected x, y, z, rx, ry or rz)");
    if (!d.directions.count(*dir))
        throw UsageError("--direction: '" + *name + "' is not modelled in " + where);
    return *dir;
}

Loaded loadFor(const Args& args) {
    if (args.positional.size() != 1)
        throw UsageError(args.positional.empty()
                             ? "missing DESIGN file"
                             : "expected one DESIGN file, got " +
                                   std::to_string(args.positional.size()) + " arguments");
    Loaded l;
    l.design = loadDesign(args.positional[0]);
    const auto modelled = modelledDirections(l.design);
    if (auto d = args.opt("direction")) {
        const std::optional<Direction> known = directionFromName(*d);
        if (!known)
            throw UsageError("--direction: unknown direction '" + *d +
                             "' (expected x, y, z, rx, ry or rz)");
        l.direction = *known;
    } else {
        l.direction = modelled.front().first;
    }
    bool found = false;
    for (const auto& [direction, r] : modelled)
        if (direction == l.direction) {
            l.rubber = r;
            found = true;
        }
    if (!found)
        throw InputError(args.positional[0], 0, 0,
                         std::string("directions.") + directionName(l.direction),
                         "direction is not modelled in this design");
    if (auto r = args.opt("routine")) {
        auto routine = routineFromName(*r);
        if (!routine)
            throw UsageError("--routine: unknown routine '" + *r +
                             "' (expected exact, qs-phase, kmax or original)");
        l.rubber.routine = *routine;
    }
    return l;
}

// Findings are printed in the units of their direction: formatIssueIn and issueDirection
// (core/direction_text.hpp).

// Calibrates or reports the errors (exit 2 path).
ModelParameters calibrated(const Loaded& l, const std::string& file) {
    CalibrationResult c = calibrate(l.rubber);
    if (!c.ok()) {
        std::string msg = "design cannot be calibrated with routine '" +
                          std::string(routineName(l.rubber.routine)) + "'";
        for (const auto& i : c.issues)
            if (i.severity == Severity::Error) msg += "; " + formatIssueIn(i, l.direction);
        throw InputError(file, 0, 0, std::string("directions.") + directionName(l.direction), msg);
    }
    return c.parameters;
}

// `--out -` is standard output, as no --out.
bool toStdout(const std::optional<std::string>& path) {
    return !path || *path == "-";
}

void writeOutput(const std::optional<std::string>& path, const std::string& text,
                 std::ostream& out) {
    if (toStdout(path))
        out << text;
    else
        writeFileAtomically(*path, text);
}

// The header of a CSV the tool writes: each column's name with its unit in brackets, in the
// measured importer's vocabulary (core column words), so the tool's files read back and
// other programs (pandas, spreadsheets) take the first line as the header. No comment line:
// what a file's numbers are about (direction, amplitude, notes) goes to the summary.
std::string csvHeader(const std::vector<std::pair<std::string, std::string>>& columns) {
    std::string h;
    for (const auto& [name, unit] : columns)
        h += (h.empty() ? "" : ",") + name + (unit.empty() ? "" : " [" + unit + "]");
    return h + "\n";
}

// A force record: time [s], then displacement [mm] and force [N], or for a rotational
// direction angle [deg] and torque [N*mm].
std::string recordCsvHeader(Direction dir) {
    const bool rot = isRotational(dir);
    const DirectionUnits u = directionUnits(dir);
    return csvHeader({{"time", "s"},
                      {rot ? "angle" : "displacement", u.displacement},
                      {rot ? "torque" : "force", u.force}});
}

std::string n(double v) {
    return formatNumber(v);
}

// A relative figure in percent: two significant digits, whole percent from 10 % up.
std::string percent(double v) {
    char b[48];
    std::snprintf(b, sizeof b, std::abs(v) >= 10.0 ? "%.0f" : "%.2g", v);
    return b;
}

// A reported figure to `digits` significant digits (a fit's estimates, errors, limits).
std::string sig(double v, int digits = 4) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string fixed(double v, int prec) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(prec);
    s << v;
    return s.str();
}

int cmdNew(const Args& a, std::ostream& out) {
    if (!a.positional.empty()) throw UsageError("'new' takes no arguments");
    out << defaultDesignJson();
    return 0;
}

int cmdCheck(const Args& a, std::ostream& out) {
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

// The labels of one direction's numbers in every output (direction.hpp is the one source):
// translational mm, N, N/mm; rotational deg, N*mm, N*mm/deg. The core's numbers are read in
// these units either way; an energy (force x displacement) of a rotational direction is
// N*mm*deg and is converted to N*mm (energyFactor).
struct Units {
    DirectionUnits d;
    std::string cubic, law, mass;
    double energyFactor = 1.0;  // core energy -> N*mm
};
Units unitsOf(Direction dir) {
    Units u;
    const bool rot = isRotational(dir);
    u.d = directionUnits(dir);
    u.cubic = unitLabel(UnitKind::Cubic, rot);
    u.law = u.d.force + "*s^alpha/" + u.d.displacement;
    u.mass = u.d.force + "*s^2/" + u.d.displacement;
    u.energyFactor = rot ? degToRad(1.0) : 1.0;
    return u;
}
// Energy is N*mm in both kinds of direction (N*mm*rad = N*mm for a rotational one).
const char* kEnergyUnit = "N*mm";

// The JSON "units" object of a direction's output.
ojson unitsJson(const Units& u) {
    return {{"displacement", u.d.displacement},
            {"force", u.d.force},
            {"stiffness", u.d.stiffness},
            {"damping", u.d.damping},
            {"time", "s"},
            {"frequency", "Hz"},
            {"angle", "deg"},
            {"energy", kEnergyUnit}};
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

ojson parametersJson(const ModelParameters& p, Routine routine) {
    ojson branches = ojson::array();
    const ViscousNetwork net = solverNetwork(p, routine);
    for (const auto& b : net.branches)
        branches.push_back(
            {{"k_n_per_mm", b.kNPerMm}, {"c_ns_per_mm", b.cNsPerMm}, {"tau_s", b.tauS()}});
    return {
        {"elastic",
         {{"k", p.elastic.kNPerMm},
          {"x1", p.elastic.x1Mm},
          {"x2", p.elastic.x2Mm},
          {"c1", p.elastic.c1NPerMm3},
          {"c2", p.elastic.c2NPerMm3},
          {"kmax", p.elastic.kmaxNPerMm}}},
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

int cmdCalibrate(const Args& a, std::ostream& out) {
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
        out << "elastic:  K = " << n(p.elastic.kNPerMm) << " " << ku
            << ", x1 = " << n(p.elastic.x1Mm) << " " << xu << ", x2 = " << n(p.elastic.x2Mm) << " "
            << xu << ", c1 = " << n(p.elastic.c1NPerMm3) << " " << u.cubic
            << ", c2 = " << n(p.elastic.c2NPerMm3) << " " << u.cubic
            << ", Kmax = " << n(p.elastic.kmaxNPerMm) << " " << ku << "\n";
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

int cmdLoop(const Args& a, std::ostream& out, std::ostream& err) {
    const Loaded l = loadFor(a);
    const Units u = unitsOf(l.direction);
    const double amp = a.number("amplitude", std::nullopt);
    const double freq = a.number("frequency", std::nullopt);
    const int cycles = a.integer("cycles", 1, 1, 1000);
    const int points = a.integer("points", 1024, 16, 1 << 20);
    const Model m(calibrated(l, a.positional[0]));
    const LoopResult r = simulateSteadyLoop(m, amp, freq, points);
    std::string csv = recordCsvHeader(l.direction);
    const std::size_t np = r.timeS.size() - 1;
    for (int c = 0; c < cycles; ++c) {
        for (std::size_t k = (c == 0 ? 0 : 1); k <= np; ++k)
            csv += n(r.timeS[k] + c / freq) + "," + n(r.displacementMm[k]) + "," + n(r.forceN[k]) +
                   "\n";
    }
    const auto outPath = a.opt("out");
    const bool csvToStdout = outPath && *outPath == "-";
    if (outPath && !csvToStdout) writeFileAtomically(*outPath, csv);
    const double energy = r.harmonic.energyNmm * u.energyFactor;  // N*mm
    if (a.flag("json")) {
        if (csvToStdout) throw UsageError("--json and --out - both write to standard output");
        ojson j = {{"direction", directionName(l.direction)},
                   {"amplitude", amp},
                   {"frequency_hz", freq},
                   {"k_dyn", r.harmonic.kDynNPerMm},
                   {"loss_angle_deg", r.harmonic.lossAngleDeg},
                   {"energy", energy},
                   {"k_storage", r.harmonic.kStarNPerMm.real()},
                   {"k_loss", r.harmonic.kStarNPerMm.imag()},
                   {"peak_force", r.peakForceN},
                   {"closure_error", r.closureErrorN},
                   {"points", static_cast<int>(np)},
                   {"units", unitsJson(u)}};
        out << j.dump(2) << "\n";
    } else {
        if (!outPath || csvToStdout) out << csv;
        (outPath && !csvToStdout ? out : err)
            << "# loop at x0 = " << n(amp) << " " << u.d.displacement << ", f = " << n(freq)
            << " Hz: K_dyn = " << fixed(r.harmonic.kDynNPerMm, 3) << " " << u.d.stiffness
            << ", loss angle = " << fixed(r.harmonic.lossAngleDeg, 4)
            << " deg, energy = " << fixed(energy, 4) << " " << kEnergyUnit
            << ", peak force = " << fixed(r.peakForceN, 3) << " " << u.d.force << "\n";
    }
    return 0;
}

// A sweep's frequencies: log-spaced, each rounded to 12 significant digits so the file
// shows 1 Hz and not 0.9999999999999999 (the model is evaluated at the printed value).
std::vector<double> sweepFrequencies(double fmin, double fmax, int points) {
    std::vector<double> f = logSpace(fmin, fmax, points);
    for (double& v : f) {
        char b[32];
        std::snprintf(b, sizeof b, "%.12g", v);
        v = std::strtod(b, nullptr);
    }
    return f;
}

int cmdSweep(const Args& a, std::ostream& out, std::ostream& err) {
    const Loaded l = loadFor(a);
    const Units u = unitsOf(l.direction);
    const double amp = a.number("amplitude", std::nullopt);
    const double fmin = a.number("fmin", std::nullopt);
    const double fmax = a.number("fmax", std::nullopt);
    if (!(fmax > fmin)) throw UsageError("--fmax must exceed --fmin");
    const int points = a.integer("points", 50, 2, 100000);
    const std::string method = a.opt("method").value_or("frequency");
    if (method != "frequency" && method != "time")
        throw UsageError("--method: expected 'frequency' or 'time', got '" + method + "'");
    const Model m(calibrated(l, a.positional[0]));
    const auto freqs = sweepFrequencies(fmin, fmax, points);
    const auto pts =
        method == "time" ? frequencySweepTimeDomain(m, amp, freqs) : frequencySweep(m, amp, freqs);
    // the amplitude a column of its own: the file is a stiffness table the importer reads
    std::string csv = csvHeader({{"amplitude", u.d.displacement},
                                 {"frequency", "Hz"},
                                 {"k_dyn", u.d.stiffness},
                                 {"loss_angle", "deg"}});
    for (const auto& p : pts)
        csv += n(amp) + "," + n(p.frequencyHz) + "," + n(p.kDynNPerMm) + "," + n(p.lossAngleDeg) +
               "\n";
    writeOutput(a.opt("out"), csv, out);
    (toStdout(a.opt("out")) ? err : out)
        << "# sweep of direction " << directionName(l.direction) << " at x0 = " << n(amp) << " "
        << u.d.displacement << ", " << points << " frequencies from " << n(fmin) << " to "
        << n(fmax) << " Hz (" << method << " domain)\n";
    return 0;
}

// "time, displacement, ... or test" for a message.
std::string roleKeys() {
    std::string s;
    for (std::size_t i = 0; i < kColumnRoles.size(); ++i)
        s += std::string(i == 0                         ? ""
                         : i + 1 == kColumnRoles.size() ? " or "
                                                        : ", ") +
             std::string(columnRoleKey(kColumnRoles[i]));
    return s;
}

// --columns ROLE=NAME|NUMBER,...: the import dialog's column mapping. A name is a header cell
// (its unit may be left out; it may hold commas); a number is the column's, counted from 1.
ColumnMapping parseColumns(const std::string& list) {
    const auto roleAt = [&](std::size_t at) -> std::optional<ColumnRole> {
        const auto eq = list.find('=', at);
        if (eq == std::string::npos) return std::nullopt;
        std::string key = list.substr(at, eq - at);
        key.erase(0, key.find_first_not_of(' '));
        key.erase(key.find_last_not_of(' ') + 1);
        for (ColumnRole r : kColumnRoles)
            if (key == columnRoleKey(r)) return r;
        return std::nullopt;
    };
    // the items: split at the commas a ROLE= follows (a column name may hold commas)
    std::vector<std::string> items;
    std::size_t from = 0;
    for (std::size_t i = 0; i <= list.size(); ++i)
        if (i == list.size() || (list[i] == ',' && roleAt(i + 1))) {
            items.push_back(list.substr(from, i - from));
            from = i + 1;
        }
    ColumnMapping m;
    for (const std::string& item : items) {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            throw UsageError("--columns: expected ROLE=NAME or ROLE=NUMBER, got '" + item +
                             "' (roles: " + roleKeys() + ")");
        std::string key = item.substr(0, eq), value = item.substr(eq + 1);
        for (std::string* t : {&key, &value}) {
            t->erase(0, t->find_first_not_of(' '));
            t->erase(t->find_last_not_of(' ') + 1);
        }
        if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
            value = value.substr(1, value.size() - 2);
        std::optional<ColumnRole> r;
        for (ColumnRole k : kColumnRoles)
            if (key == columnRoleKey(k)) r = k;
        if (!r)
            throw UsageError("--columns: unknown role '" + key + "' (expected " + roleKeys() + ")");
        if (value.empty()) throw UsageError("--columns: " + key + "= names no column");
        if (!m[*r].empty()) throw UsageError("--columns: " + key + " given twice");
        const bool number = value.find_first_not_of("0123456789") == std::string::npos;
        if (number && value.find_first_not_of('0') == std::string::npos)
            throw UsageError("--columns: " + key + "=" + value + ": columns count from 1");
        if (number && value.size() > 9)
            throw UsageError("--columns: " + key + "=" + value + ": no such column");
        m[*r] = number ? "#" + value : value;  // "#N": the core's column number
    }
    return m;
}

// The import options of --columns and --header-line (the same for every file of a command).
ImportOptions importOptions(const Args& a) {
    ImportOptions o;
    if (auto c = a.opt("columns")) o.mapping = parseColumns(*c);
    o.headerLine = a.integer("header-line", 0, 1, 100000000);
    return o;
}

int cmdSimulate(const Args& a, std::ostream& out, std::ostream& err) {
    const Loaded l = loadFor(a);
    const auto input = a.opt("input");
    if (!input) throw UsageError("missing --input DISP.csv");
    const ImportOptions imports = importOptions(a);
    const DisplacementHistory h = readDisplacementCsv(*input, imports.mapping, imports.headerLine);
    if (const std::string why = motionMismatch(h.motion, h.motionColumn, l.direction); !why.empty())
        throw InputError(*input, h.headerLine, h.displacementColumn, "", why);
    const Model m(calibrated(l, a.positional[0]));
    const auto f = simulateHistory(m, h.timeS, h.displacementMm);
    std::string csv = recordCsvHeader(l.direction);
    for (std::size_t k = 0; k < f.size(); ++k)
        csv += n(h.timeS[k]) + "," + n(h.displacementMm[k]) + "," + n(f[k]) + "\n";
    writeOutput(a.opt("out"), csv, out);
    // how the spring-pot ran (core springPotMethodNote), beside the file rather than in it
    if (const std::string note = springPotMethodNote(springPotMethodFor(m, h.timeS)); !note.empty())
        (toStdout(a.opt("out")) ? err : out) << "# " << note << "\n";
    return 0;
}

// The loop `runin` drives when --amplitude and --frequency are left out (RunInRequest):
// the direction's reference amplitude and characteristic frequency; zeros for a direction
// the design does not model (exportAdamsRig then names it).
struct ReferenceLoop {
    double amplitudeMm = 0.0;  // mm, or deg for a rotational direction
    double frequencyHz = 0.0;
};
ReferenceLoop referenceLoopOf(const Design& d, Direction dir) {
    for (const auto& [direction, r] : modelledDirections(d))
        if (direction == dir) return {referenceAmplitudeMm(r), characteristicFrequencyHz(r)};
    return {};
}

int cmdExport(const Args& a, std::ostream& out) {
    if (a.positional.size() != 1) throw UsageError("expected one DESIGN file");
    const auto format = a.opt("format");
    if (!format) throw UsageError("missing --format adams-field|adams-bus|adams-rig|csv");
    const auto outPath = a.opt("out");
    if (!outPath) throw UsageError("missing --out FILE");
    if (*format != "adams-rig")
        for (const char* o : {"amplitude", "frequency", "cycles"})
            if (a.opt(o))
                throw UsageError(std::string("--") + o + " applies to --format adams-rig, not " +
                                 *format);
    const Design d = loadDesign(a.positional[0]);
    // the FIELD options adams-field and adams-rig share
    auto fieldOptions = [&a] {
        FieldExportOptions o;
        o.fieldId = a.integer("field-id", 1, 1, 99999999);
        o.iMarker = a.integer("i-marker", 1, 1, 99999999);
        o.jMarker = a.integer("j-marker", 2, 1, 99999999);
        if (o.iMarker == o.jMarker)
            throw UsageError("--i-marker and --j-marker are both " + std::to_string(o.iMarker) +
                             ": a bushing acts between two different markers");
        o.library = a.opt("library").value_or(o.library);
        o.routine = a.opt("routine").value_or(o.routine);
        const std::string units = a.opt("units").value_or("mm-N-s");
        const auto u = unitSystemFromName(units);
        if (!u) throw UsageError("--units: expected mm-N-s or m-N-s, got '" + units + "'");
        o.units = *u;
        const std::string layout = a.opt("layout").value_or("user");
        if (layout != "user" && layout != "array")
            throw UsageError("--layout: expected user or array, got '" + layout + "'");
        o.parListInArray = layout == "array";
        return o;
    };
    std::string text;
    std::optional<AdamsRig> rig;  // adams-rig: the pair, written after the checks below
    std::string rigBase;
    Direction rigDirection = Direction::X;
    ReferenceLoop rigDefaults;  // the values taken for a left-out --amplitude, --frequency
    try {
        if (*format == "adams-rig") {
            if (*outPath == "-")
                throw UsageError("--out -: adams-rig writes two files, BASE.adm and BASE.acf");
            RigExportOptions o;
            o.field = fieldOptions();
            if (const auto name = a.opt("direction")) {
                const auto dir = directionFromName(*name);
                if (!dir)
                    throw UsageError("--direction: unknown direction '" + *name +
                                     "' (expected x, y, z, rx, ry or rz)");
                o.direction = *dir;
            } else {
                o.direction = modelledDirections(d).front().first;
            }
            // left out: the direction's reference loop, as runin takes it (RunInRequest)
            rigDefaults = referenceLoopOf(d, o.direction);
            o.amplitudeMm = a.number("amplitude", rigDefaults.amplitudeMm);
            o.frequencyHz = a.number("frequency", rigDefaults.frequencyHz);
            rigDefaults.amplitudeMm = a.opt("amplitude") ? 0.0 : o.amplitudeMm;
            rigDefaults.frequencyHz = a.opt("frequency") ? 0.0 : o.frequencyHz;
            o.cycles = a.integer("cycles", 0, 1, 100000);
            // BASE, or BASE.adm / BASE.acf naming one of the pair
            rigBase = *outPath;
            for (const char* ext : {".adm", ".acf"})
                if (rigBase.size() > 4 && rigBase.compare(rigBase.size() - 4, 4, ext) == 0)
                    rigBase.resize(rigBase.size() - 4);
            o.baseName = std::filesystem::path(rigBase).filename().string();
            rig = exportAdamsRig(d, o);
            rigDirection = o.direction;
        } else if (*format == "adams-field") {
            text = exportFieldStatements(d, fieldOptions());
        } else if (*format == "adams-bus") {
            // the .bus property file is written in mm-N-s (its [UNITS] block says so); other
            // unit systems are refused rather than ignored, as are the FIELD-only options
            if (auto units = a.opt("units"); units && *units != "mm-N-s")
                throw UsageError("--units " + *units +
                                 ": adams-bus is written in mm-N-s only (its [UNITS] block "
                                 "declares them, Adams converts); use adams-field for m-N-s");
            for (const char* o :
                 {"field-id", "i-marker", "j-marker", "library", "routine", "layout"})
                if (a.opt(o))
                    throw UsageError(std::string("--") + o +
                                     " applies to --format adams-field, not adams-bus");
            BusExportOptions o;  // --travel MM[,DEG]: the curves' range (README)
            if (const auto t = a.opt("travel")) {
                const auto comma = t->find(',');
                Args one;
                one.options["travel"] = t->substr(0, comma);
                o.travelMm = one.number("travel", std::nullopt);
                if (comma != std::string::npos) {
                    one.options["travel"] = t->substr(comma + 1);
                    o.travelDeg = one.number("travel", std::nullopt);
                }
            }
            text = exportBusFile(d, o);
        } else if (*format == "csv") {
            for (const char* o :
                 {"field-id", "i-marker", "j-marker", "library", "routine", "units", "layout"})
                if (a.opt(o))
                    throw UsageError(std::string("--") + o +
                                     " applies to --format adams-field, not csv");
            const Direction direction = ownDirectionOption(a, d, "this design");
            PlotOptions o;  // the designer's defaults: its Export CSV writes the same curves
            o.direction = direction;
            const Evaluation e = evaluate(d.directions.at(direction), o);
            if (!e.ok()) throw InputError("", 0, 0, "", "the design has errors, export refused");
            text = curvesToCsv(evaluationCurves(e));
        } else {
            throw UsageError("--format: expected adams-field, adams-bus, adams-rig or csv, got '" +
                             *format + "'");
        }
    } catch (const InputError& e) {
        throw InputError(a.positional[0], 0, 0, e.key, e.detail);
    }
    if (rig) {
        writeAdamsRig(rigBase, *rig);
        out << "wrote " << rigBase << ".adm and " << rigBase << ".acf (adams-rig, "
            << directionName(rigDirection) << ", " << rig->cycles << " cycles)\n";
        const std::string unit = unitLabel(UnitKind::Length, isRotational(rigDirection));
        if (rigDefaults.amplitudeMm > 0.0 || rigDefaults.frequencyHz > 0.0)
            out << "the direction's reference loop (as runin): "
                << (rigDefaults.amplitudeMm > 0.0
                        ? "x0 = " + n(rigDefaults.amplitudeMm) + " " + unit
                        : std::string())
                << (rigDefaults.amplitudeMm > 0.0 && rigDefaults.frequencyHz > 0.0 ? ", " : "")
                << (rigDefaults.frequencyHz > 0.0 ? "f = " + n(rigDefaults.frequencyHz) + " Hz"
                                                  : std::string())
                << "\n";
        return 0;
    }
    if (*outPath == "-") {
        out << text;
        return 0;
    }
    writeFileAtomically(*outPath, text);
    out << "wrote " << *outPath << " (" << *format << ")\n";
    return 0;
}

// The deviation table as JSON, in the direction's units (its `units` object; energies
// N*mm in both kinds of direction); a number that is not one (a deviation from a zero
// measurement) is null.
ojson deviationJson(const DeviationTable& t, Direction direction) {
    const Units u = unitsOf(direction);
    ojson rows = ojson::array();
    for (const auto& r : t.rows) {
        ojson j = {{"test", r.test},
                   {"kind", !r.timeSeries                ? "table"
                            : r.shape == LoopShape::Sine ? "sine"
                                                         : "triangle"},
                   {"amplitude", r.amplitudeMm},
                   {"frequency_hz", r.frequencyHz},
                   {"k_dyn_measured", r.measuredKDynNPerMm},
                   {"k_dyn_model", r.modelKDynNPerMm},
                   {"k_dyn_deviation_pct", r.kDynDeviationPct},
                   {"loss_angle_measured_deg", r.measuredLossDeg},
                   {"loss_angle_model_deg", r.modelLossDeg},
                   {"loss_angle_difference_deg", r.lossDifferenceDeg}};
        if (r.timeSeries) {
            j["energy_measured"] = r.measuredEnergyNmm * u.energyFactor;
            j["energy_model"] = r.modelEnergyNmm * u.energyFactor;
            j["energy_deviation_pct"] = r.energyDeviationPct;
            j["rms_force_error_pct_of_peak"] = r.rmsForceErrorPct;
            j["secant_stiffness_measured"] = r.measuredSecantNPerMm;
            j["secant_stiffness_model"] = r.modelSecantNPerMm;
        }
        rows.push_back(j);
    }
    ojson avg = ojson::array();
    for (const auto& a : t.byAmplitude)
        avg.push_back({{"amplitude", a.amplitudeMm},
                       {"tests", a.count},
                       {"mean_abs_k_dyn_deviation_pct", a.meanAbsKDynDeviationPct},
                       {"mean_abs_loss_angle_difference_deg", a.meanAbsLossDifferenceDeg}});
    return {{"direction", directionName(direction)},
            {"units", unitsJson(u)},
            {"rows", rows},
            {"by_amplitude", avg}};
}

std::vector<MeasuredData> importAll(const std::vector<std::string>& paths, const Args& a) {
    const ImportOptions o = importOptions(a);
    std::vector<MeasuredData> out;
    for (const auto& p : paths) out.push_back(importMeasuredFile(p, o));
    return out;
}

// InputError at the header of a file whose tests move otherwise than direction `dir`
// (core measuredMotionMismatch), `hint` added to its message.
void checkMotion(const std::vector<MeasuredData>& data, Direction dir,
                 const std::string& hint = "") {
    for (const MeasuredData& d : data)
        if (const std::string why = measuredMotionMismatch(d, dir); !why.empty())
            throw InputError(d.source, d.headerLine, 0, "", why + hint);
}

void describeImports(const std::vector<MeasuredData>& data, std::ostream& out,
                     Direction dir = Direction::X) {
    for (const auto& d : data) {
        if (const std::string merged = mergedRowsNote(d); !merged.empty())
            out << "# " << d.source << ": " << merged << "\n";
        if (d.kind == MeasuredData::Kind::Table) {
            out << "# " << d.source << ": stiffness table, " << d.table.size() << " points\n";
            continue;
        }
        for (const auto& l : d.loops)
            out << "# " << l.name << ": "
                << (l.shape == LoopShape::Sine ? "sine" : "constant-speed (triangle)")
                << ", f = " << fixed(l.frequencyHz, 4) << " Hz, x0 = " << fixed(l.amplitudeMm, 4)
                << " " << unitLabel(UnitKind::Length, isRotational(dir)) << ", "
                << l.totalCycles - l.skippedCycles << " steady cycles (" << l.skippedCycles
                << " run-in skipped)\n";
    }
}

// deviationTableIn: the table in the direction's units (core/direction_text.hpp).
int cmdCompare(const Args& a, std::ostream& out) {
    if (a.positional.size() < 2) throw UsageError("expected DESIGN and at least one MEASURED.csv");
    Args da = a;
    da.positional = {a.positional[0]};
    const Loaded l = loadFor(da);
    (void)calibrated(l, a.positional[0]);
    const auto data = importAll({a.positional.begin() + 1, a.positional.end()}, a);
    checkMotion(data, l.direction);
    const DeviationTable t = compareWithMeasured(l.rubber, data);
    std::ostringstream text;
    if (a.flag("json")) {
        text << deviationJson(t, l.direction).dump(2) << "\n";
    } else {
        describeImports(data, text, l.direction);
        text << deviationTableIn(t, l.direction);
    }
    writeOutput(a.opt("out"), text.str(), out);
    return 0;
}

std::vector<FreeInput> parseFree(const std::string& list) {
    std::vector<FreeInput> out;
    std::size_t p = 0;
    while (p <= list.size()) {
        const auto comma = list.find(',', p);
        std::string item =
            list.substr(p, comma == std::string::npos ? std::string::npos : comma - p);
        p = comma == std::string::npos ? list.size() + 1 : comma + 1;
        if (item.empty()) continue;
        FreeInput f;
        const auto eq = item.find('=');
        f.key = item.substr(0, eq);
        if (f.key.find('.') == std::string::npos) f.key = "calibration." + f.key;
        if (eq != std::string::npos) {
            const std::string range = item.substr(eq + 1);
            const auto colon = range.find(':');
            if (colon == std::string::npos)
                throw UsageError("--free: bounds of '" + f.key + "' must read LO:HI");
            try {
                std::size_t used = 0;
                f.lower = std::stod(range.substr(0, colon), &used);
                f.upper = std::stod(range.substr(colon + 1), &used);
            } catch (const std::exception&) {
                throw UsageError("--free: bounds of '" + f.key + "' are not numbers: '" + range +
                                 "'");
            }
        }
        DirectionDesign probe;
        if (!designInput(probe, f.key))
            throw UsageError("--free: '" + f.key +
                             "' is not a design input (e.g. k_qs, phase_dyn_deg, elastic.k)");
        out.push_back(f);
    }
    return out;
}

struct StderrProgress : ProgressSink {
    std::ostream& err;
    int last = -1;
    explicit StderrProgress(std::ostream& e) : err(e) {}
    void progress(double f, const std::string& stage) override {
        const int pct = static_cast<int>(f * 100.0);
        if (pct / 10 != last / 10) err << "# fit: " << pct << " % (" << stage << ")\n";
        last = pct;
    }
    bool cancelRequested() override { return false; }
};

// fit --objective kv: eq 4.9 with the friction element's rate-independent loss, applied
// as a fractional-kv direction (fit.hpp applyKelvinVoigtFit).
int fitKelvinVoigt(const Args& a, Design& design, const std::string& designName,
                   Direction direction, const DirectionDesign& start, std::ostream& out) {
    if (a.opt("free"))
        throw UsageError("--free does not apply to --objective kv (it fits K, K'', b and alpha)");
    const auto data = importAll(a.positional, a);
    describeImports(data, out, direction);
    std::vector<StiffnessPoint> all = stiffnessPoints(data), points;
    if (auto am = a.opt("amplitude")) {
        const double x0 = a.number("amplitude", std::nullopt);
        for (const StiffnessPoint& p : all)
            if (sameAmplitude(x0, p.amplitudeMm)) points.push_back(p);
        if (points.empty())
            throw UsageError("--amplitude: no stiffness point within 5 % of " + *am + " mm");
    } else {
        points = all;
    }
    const KelvinVoigtFit fit = fitFractionalKelvinVoigt(points, KelvinVoigtForm::WithFriction);
    out << "start design: " << designName << ", direction " << directionName(direction) << "\n";
    out << "fractional Kelvin-Voigt fit (eq 4.9, K complex) to " << fit.points << " points at "
        << formatNumber(fit.amplitudeMm) << " mm:\n  K' = " << formatNumber(fit.kNPerMm)
        << " N/mm, K'' = " << formatNumber(fit.lossNPerMm)
        << " N/mm, b = " << formatNumber(fit.bNsAlphaPerMm)
        << " N*s^alpha/mm, alpha = " << formatNumber(fit.alpha) << ", residual "
        << formatNumber(fit.residual) << "\n";
    std::string note;
    const DirectionDesign fitted = applyKelvinVoigtFit(start, fit, &note);
    if (!note.empty()) out << "note: " << note << "\n";
    const std::vector<MeasuredData> used{[&] {
        MeasuredData m;
        m.source = "points";
        m.kind = MeasuredData::Kind::Table;
        m.table = points;
        return m;
    }()};
    out << "\nbefore (" << routineName(start.routine) << "):\n"
        << deviationTableIn(compareWithMeasured(start, used), direction);
    out << "\nafter (fractional-kv):\n"
        << deviationTableIn(compareWithMeasured(fitted, used), direction);
    const CalibrationInputs& c = fitted.calibration;
    out << "\ncalibration points of the fitted law: x0 " << formatNumber(c.amplitudeMm)
        << " mm, K_qs " << formatNumber(c.kQsNPerMm) << " N/mm, phi_qs "
        << formatNumber(c.phaseQsDeg) << " deg at " << formatNumber(c.qsFrequencyHz)
        << " Hz, K_dyn " << formatNumber(c.kDynNPerMm) << " N/mm, phi_dyn "
        << formatNumber(c.phaseDynDeg) << " deg at " << formatNumber(c.frequencyHz) << " Hz\n";
    if (auto o = a.opt("out")) {
        design.directions[direction] = fitted;
        design.name = design.name + " (fractional-kv fit)";
        saveDesign(design, *o);
        out << "wrote " << *o << "\n";
    }
    return 0;
}

// The fit's report on each freed input: start and fitted value, standard error, bounds.
void printDetermination(const FitProblem& prob, const FitResult& r, std::ostream& out) {
    DirectionDesign start = prob.start;
    out << "  input                         start        fitted   std. error        bounds\n";
    for (std::size_t i = 0; i < r.free.size(); ++i) {
        const FreeInput& f = r.free[i];
        const InputDetermination* d = i < r.determination.size() ? &r.determination[i] : nullptr;
        DirectionDesign fitted = r.design;
        std::string se = "-";
        if (d) {
            se = std::isfinite(d->standardError)
                     ? sig(d->standardError) +
                           (d->value != 0.0
                                ? " (" + percent(100.0 * d->standardError / std::abs(d->value)) +
                                      " %)"
                                : "")
                     : "not determined";
        }
        char line[256];
        std::snprintf(line, sizeof line, "  %-26s %12s  %12s  %-18s  %s .. %s%s\n", f.key.c_str(),
                      sig(*designInput(start, f.key)).c_str(),
                      sig(*designInput(fitted, f.key)).c_str(), se.c_str(), sig(f.lower).c_str(),
                      sig(f.upper).c_str(),
                      d && d->atLowerBound   ? "  [at lower bound]"
                      : d && d->atUpperBound ? "  [at upper bound]"
                                             : "");
        out << line;
    }
    for (const InputCorrelation& c : r.correlations)
        out << "  strongly correlated: " << c.first << " and " << c.second << " ("
            << sig(c.correlation, 3) << "): the data fix a combination of them, not each\n";
}

int cmdFit(const Args& a, std::ostream& out, std::ostream& err) {
    if (a.positional.empty()) throw UsageError("expected at least one MEASURED.csv");
    const auto data = importAll(a.positional, a);
    const std::optional<Direction> named =
        a.opt("direction") ? directionFromName(*a.opt("direction")) : std::nullopt;
    describeImports(data, out, named.value_or(Direction::X));
    Design design = defaultDesign();
    std::string designName = "built-in default design";
    std::vector<std::string> notInformed;
    FitProblem prob;
    const std::string objective = a.opt("objective").value_or("combined");
    bool hasLoops = false;
    for (const MeasuredData& md : data) hasLoops = hasLoops || !md.loops.empty();
    // a stiffness table alone does not give the elastic curve, and the kv fit reads its law
    // off the table: both start from the built-in design
    const bool fromData = !a.opt("design") && hasLoops && objective != "kv";
    if (!a.opt("design") && !fromData)
        out << "start design: the built-in design ("
            << (hasLoops ? "the kv fit reads its law off the stiffness points"
                         : "a stiffness table alone does not give the elastic curve")
            << ")\n";
    Direction direction = Direction::X;
    if (fromData) {
        if (auto name = a.opt("direction")) {
            const std::optional<Direction> dir = directionFromName(*name);
            if (!dir)
                throw UsageError("--direction: unknown direction '" + *name +
                                 "' (expected x, y, z, rx, ry or rz)");
            direction = *dir;
        }
        const StartDesign s = startDesignFromData(data);
        design.directions.clear();
        design.sameAs.clear();
        design.directions[direction] = s.design;
        design.name = "fitted to " + a.positional.front();
        designName = "read off the data";
        prob = s.problem();
        notInformed = s.notInformed;
        out << "start design read off the data:\n";
        for (const std::string& n : s.notes) out << "  " << n << "\n";
    } else {
        if (auto p = a.opt("design")) {
            design = loadDesign(*p);
            designName = *p;
        }
        direction = ownDirectionOption(a, design, "the start design");
        prob.start = design.directions.at(direction);
        // the design read off the data is a further start beside the given one (the fit
        // keeps the best; the report says how many starts reached it)
        if (hasLoops && objective != "kv") {
            try {
                prob.otherStarts.push_back(startDesignFromData(data).design);
            } catch (const InputError&) {
                // (data a start cannot be read off: the given design alone)
            }
        }
    }
    checkMotion(data, direction,
                fromData && !a.opt("direction") ? " (the fit reads the data into x unless "
                                                  "--direction names another)"
                                                : "");
    if (auto r = a.opt("routine")) {
        auto routine = routineFromName(*r);
        if (!routine) throw UsageError("--routine: unknown routine '" + *r + "'");
        prob.start.routine = *routine;
        if (fromData) {
            // the data's free inputs the routine reads, plus its own with default bounds
            std::vector<FreeInput> kept;
            for (const FreeInput& f : prob.free)
                if (inputUsed(prob.start, f.key)) kept.push_back(f);
            for (const FreeInput& f : defaultFreeInputs(prob.start)) {
                const bool have = std::any_of(kept.begin(), kept.end(),
                                              [&](const FreeInput& k) { return k.key == f.key; });
                if (!have) kept.push_back(f);
            }
            prob.free = kept;
        }
    }
    if (auto f = a.opt("free")) {
        prob.free = parseFree(*f);
        notInformed.clear();
    }
    if (objective == "kv") return fitKelvinVoigt(a, design, designName, direction, prob.start, out);
    if (objective != "stiffness" && objective != "force" && objective != "combined")
        throw UsageError("--objective: expected combined, stiffness, force or kv");
    prob.objective = objective == "force"       ? FitObjective::LoopForce
                     : objective == "stiffness" ? FitObjective::ComplexStiffness
                                                : FitObjective::Combined;
    if (auto m = a.opt("max-evaluations")) {
        char* end = nullptr;
        const long v = std::strtol(m->c_str(), &end, 10);
        if (end == m->c_str() || *end != '\0' || v < 1 || v > 10000000)
            throw UsageError(
                "--max-evaluations: expected a whole number from 1 to 10000000, got '" + *m + "'");
        prob.maxEvaluations = static_cast<int>(v);
    }
    StderrProgress progress(err);
    const FitResult r = fitDesign(prob, data, &progress);
    out << "\nstart design: " << designName << ", direction " << directionName(direction)
        << ", routine " << routineName(prob.start.routine) << "\n";
    out << "\nbefore:\n" << deviationTableIn(r.before, direction);
    out << "\nafter:\n" << deviationTableIn(r.after, direction);
    if (!r.loopsBefore.empty() || !r.loopsAfter.empty()) {
        // the two figures of each loop test: the steady loop (weighed by the objective) and
        // the run from rest over the record (reported, not weighed)
        out << "\nloop tests, RMS force error [% of peak]:  steady loop (weighed)   from rest "
               "(reported)\n";
        out << "  test                                    before   after         before   after\n";
        for (std::size_t i = 0; i < std::max(r.loopsBefore.size(), r.loopsAfter.size()); ++i) {
            const LoopFitFigures* b = i < r.loopsBefore.size() ? &r.loopsBefore[i] : nullptr;
            const LoopFitFigures* f = i < r.loopsAfter.size() ? &r.loopsAfter[i] : nullptr;
            const std::string name = (b ? b->test : f->test);
            auto cell = [](const LoopFitFigures* l, double LoopFitFigures::*m) {
                char buf[32];
                std::snprintf(buf, sizeof buf, "%8s", l ? sig(l->*m, 3).c_str() : "n/a");
                return std::string(buf);
            };
            char line[256];
            std::snprintf(line, sizeof line, "  %-38s %s %s       %s %s\n",
                          (name.size() > 38 ? name.substr(0, 35) + "..." : name).c_str(),
                          cell(b, &LoopFitFigures::steadyRmsPct).c_str(),
                          cell(f, &LoopFitFigures::steadyRmsPct).c_str(),
                          cell(b, &LoopFitFigures::fromRestRmsPct).c_str(),
                          cell(f, &LoopFitFigures::fromRestRmsPct).c_str());
            out << line;
        }
    }
    for (const std::string& n : r.startNotes) out << "\nstart: " << n;
    if (!r.startNotes.empty()) out << "\n";
    out << "\nfit " << r.status << "; " << r.evaluations << " evaluations; objective "
        << (std::isfinite(r.objectiveStart) ? sig(r.objectiveStart)
                                            : std::string("n/a (start not admitted)"))
        << " -> " << sig(r.objectiveEnd) << "\n";
    printDetermination(prob, r, out);
    if (!notInformed.empty()) {
        out << "  not informed by the data, kept at the start value:";
        for (const std::string& k : notInformed) out << " " << k;
        out << "\n";
    }
    out << "  physical limits: friction " << sig(r.limits.minFrictionX2Mm)
        << " mm <= x2 <= " << sig(r.limits.maxFrictionX2Mm)
        << " mm, Ffmax <= " << sig(r.limits.maxFfmaxN)
        << " N, friction loop from rest steady within " << kMaxFrictionRunInCycles << " cycles\n";
    for (const std::string& l : r.familyLimits)
        out << "  the model cannot follow the data here: " << l << "\n";
    if (!r.ok) throw InputError("", 0, 0, "", "the fit found no valid design");
    if (auto o = a.opt("out")) {
        // r.design carries where its inputs came from (start read off the data: read off /
        // assumed; the inputs the fit moved: fitted); the file keeps it
        design.directions[direction] = r.design;
        if (!fromData) design.name = design.name + " (fitted)";
        saveDesign(design, *o);
        std::string fitted;
        for (const auto& [key, p] : r.design.origins)
            if (p.origin == InputOrigin::Fitted) fitted += " " + key;
        if (!fitted.empty()) out << "  fitted:" << fitted << "\n";
        if (const std::string assumed = assumedInputsText(r.design, isRotational(direction));
            !assumed.empty())
            out << "  " << assumed << "\n";
        out << "wrote " << *o << "\n";
    }
    return 0;
}

int cmdCompareRoutines(const Args& a, std::ostream& out) {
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

int cmdSynthesize(const Args& a, std::ostream& out) {
    const Loaded l = loadFor(a);
    (void)calibrated(l, a.positional[0]);
    const auto kind = a.opt("kind");
    if (!kind) throw UsageError("missing --kind loops|triangle|table");
    const auto outPath = a.opt("out");
    if (!outPath) throw UsageError("missing --out FILE");
    const double noise = a.number("noise", 0.01, false);
    if (noise < 0.0 || noise > 0.5) throw UsageError("--noise must lie between 0 and 0.5");
    const unsigned seed = static_cast<unsigned>(a.integer("seed", 1, 0, 1 << 30));
    std::string text;
    if (*kind == "loops") {
        SyntheticLoopSpec s;
        s.noise = noise;
        s.seed = seed;
        s.rotational = isRotational(l.direction);
        text = synthesizeLoopCsv(l.rubber, s);
    } else if (*kind == "triangle") {
        text = synthesizeTriangleCsv(l.rubber, 3.5, 10.0, 2, 5.0, noise, seed,
                                     isRotational(l.direction));
    } else if (*kind == "table") {
        text = synthesizeStiffnessTableCsv(l.rubber, {0.2, 0.5, 1.0, 1.5, 2.0},
                                           logSpace(0.1, 100.0, 13), noise, seed,
                                           isRotational(l.direction));
    } else {
        throw UsageError("--kind: expected loops, triangle or table");
    }
    writeFileAtomically(*outPath, text);
    out << "wrote " << *outPath << " (SYNTHETIC " << *kind << " data)\n";
    return 0;
}

// `runin`: the loop from rest (core/runin.hpp), per cycle and summed up.
// (Its texts say "1 %": the core's tolerances of the run-in and of the friction check.)
static_assert(kRunInKDynTolerance == 0.01 && kFrictionRunInTolerance == 0.01);
int cmdRunIn(const Args& a, std::ostream& out, std::ostream& err) {
    const Loaded l = loadFor(a);
    const Units u = unitsOf(l.direction);
    RunInRequest q;
    q.direction = l.direction;
    q.amplitudeMm = a.number("amplitude", 0.0, false);
    q.frequencyHz = a.number("frequency", 0.0, false);
    if (a.opt("amplitude") && !(q.amplitudeMm > 0.0))
        throw UsageError("--amplitude: must be positive");
    if (a.opt("frequency") && !(q.frequencyHz > 0.0))
        throw UsageError("--frequency: must be positive");
    q.cycles = a.integer("cycles", kDefaultRunInCycles, 1, kMaxRunInCycles);
    if (const auto s = a.opt("start")) {
        const std::optional<RunInStart> start = runInStartFromName(*s);
        if (!start)
            throw UsageError("--start: expected 'centre' or 'turning-point', got '" + *s + "'");
        q.start = *start;
    }
    const RunIn r = runInFromRest(l.rubber, q);
    if (!r.ok()) {
        (void)calibrated(l,
                         a.positional[0]);  // the calibration's errors, as every command has them
        std::string msg;
        for (const Issue& i : r.issues)
            msg += (msg.empty() ? "" : "; ") + formatIssueIn(i, l.direction);
        throw UsageError(msg);
    }
    const auto outPath = a.opt("out");
    const bool recordToStdout = outPath && *outPath == "-";
    if (recordToStdout && a.flag("json"))
        throw UsageError("--json and --out - both write to standard output");
    if (outPath) {
        std::string csv = recordCsvHeader(l.direction);
        for (std::size_t k = 0; k < r.timeS.size(); ++k)
            csv += n(r.timeS[k]) + "," + n(r.displacementMm[k]) + "," + n(r.forceN[k]) + "\n";
        writeOutput(outPath, csv, out);
    }
    const std::string motion =
        (r.start == RunInStart::Centre ? "x = " + n(r.amplitudeMm) + " sin(2 pi f t)"
                                       : "x = -" + n(r.amplitudeMm) + " cos(2 pi f t)") +
        " " + u.d.displacement + ", f = " + n(r.frequencyHz) + " Hz";
    std::string summary;
    if (r.cyclesToSteady)
        summary = "K_dyn within 1 % of steady after " + std::to_string(*r.cyclesToSteady) +
                  (*r.cyclesToSteady == 1 ? " cycle (" : " cycles (") + sig(*r.timeToSteadyS(), 3) +
                  " s at " + n(r.frequencyHz) + " Hz)";
    else
        summary = "K_dyn not within 1 % of steady in " + std::to_string(r.cycles.size()) +
                  " cycles: run more (--cycles)";
    const std::string peak = fixed(r.steady.peakForceN, 1) + " " + u.d.force;
    const std::string loop = r.loopCyclesToSteady
                                 ? "the loop itself within 1 % of the steady peak force (" + peak +
                                       ") after " + std::to_string(*r.loopCyclesToSteady) +
                                       (*r.loopCyclesToSteady == 1 ? " cycle (" : " cycles (") +
                                       sig(*r.loopTimeToSteadyS(), 3) + " s)"
                                 : "the loop itself not within 1 % of the steady peak force (" +
                                       peak + ") in " + std::to_string(r.cycles.size()) +
                                       " cycles (it still drifts: mean force)";
    std::string friction;
    if (r.frictionOnlyCycles && *r.frictionOnlyCycles > 0)
        friction =
            "the friction element alone, from rest at a turning point: within 1 % of its "
            "steady peak force after " +
            std::to_string(*r.frictionOnlyCycles) + " cycles";
    else if (!r.frictionOnlyCycles)
        friction =
            "the friction element alone, from rest at a turning point: not within 1 % of "
            "its steady peak force in " +
            std::to_string(r.cycles.size()) + " cycles";
    if (a.flag("json")) {
        ojson cycles = ojson::array();
        for (const RunInCycle& c : r.cycles)
            cycles.push_back({{"cycle", c.number},
                              {"k_dyn", c.harmonic.kDynNPerMm},
                              {"k_dyn_deviation_pct", 100.0 * c.kDynDeviation},
                              {"loss_angle_deg", c.harmonic.lossAngleDeg},
                              {"loss_angle_difference_deg", c.lossAngleDifferenceDeg},
                              {"mean_force", c.meanForceN},
                              {"max_force_difference", c.forceDifferenceN},
                              {"energy", c.harmonic.energyNmm * u.energyFactor}});
        ojson j = {
            {"direction", directionName(l.direction)},
            {"start", runInStartName(r.start)},
            {"amplitude", r.amplitudeMm},
            {"frequency_hz", r.frequencyHz},
            {"points_per_cycle", r.pointsPerCycle},
            {"tolerance_pct", 100.0 * r.tolerance},
            {"cycles_to_steady", r.cyclesToSteady ? ojson(*r.cyclesToSteady) : ojson()},
            {"time_to_steady_s", r.cyclesToSteady ? ojson(*r.timeToSteadyS()) : ojson()},
            {"loop_cycles_to_steady",
             r.loopCyclesToSteady ? ojson(*r.loopCyclesToSteady) : ojson()},
            {"friction_only_cycles", r.frictionOnlyCycles ? ojson(*r.frictionOnlyCycles) : ojson()},
            {"steady",
             {{"k_dyn", r.steady.harmonic.kDynNPerMm},
              {"loss_angle_deg", r.steady.harmonic.lossAngleDeg},
              {"peak_force", r.steady.peakForceN}}},
            {"cycles", cycles},
            {"units", unitsJson(u)}};
        if (!r.note.empty()) j["note"] = r.note;
        out << j.dump(2) << "\n";
        return 0;
    }
    std::ostream& table = recordToStdout ? err : out;
    table << "# run-in from rest at the "
          << (r.start == RunInStart::Centre ? "centre" : "turning point") << ", direction "
          << directionName(l.direction) << ", routine " << routineName(l.rubber.routine) << ": "
          << motion << "\n";
    if (!r.note.empty()) table << "# " << r.note << "\n";
    table << "# direction " << directionName(l.direction) << ": k_dyn in " << u.d.stiffness
          << ", dk in %, loss angle and its difference in deg, mean force and max force "
             "difference in "
          << u.d.force << "\n"
          << "cycle,k_dyn,dk_pct,loss_angle_deg,d_loss_deg,mean_force,max_force_difference\n";
    for (const RunInCycle& c : r.cycles)
        table << c.number << "," << fixed(c.harmonic.kDynNPerMm, 3) << ","
              << fixed(100.0 * c.kDynDeviation, 3) << "," << fixed(c.harmonic.lossAngleDeg, 4)
              << "," << fixed(c.lossAngleDifferenceDeg, 4) << "," << fixed(c.meanForceN, 3) << ","
              << fixed(c.forceDifferenceN, 3) << "\n";
    table << "steady," << fixed(r.steady.harmonic.kDynNPerMm, 3) << ",,"
          << fixed(r.steady.harmonic.lossAngleDeg, 4) << ",,,\n";
    table << "# " << summary << "\n# " << loop << "\n";
    if (!friction.empty()) table << "# " << friction << "\n";
    return 0;
}

// datasheet DESIGN [--measured FILE...] --out FILE.pdf: the files after --measured are
// the positional arguments after DESIGN.
int cmdDatasheet(const Args& a, std::ostream& out) {
    if (a.positional.empty()) throw UsageError("missing DESIGN file");
    if (a.positional.size() > 1 && !a.flag("measured"))
        throw UsageError("expected one DESIGN file, got " + std::to_string(a.positional.size()) +
                         " arguments (measured files follow --measured)");
    if (a.flag("measured") && a.positional.size() < 2)
        throw UsageError("--measured needs at least one FILE");
    const auto outPath = a.opt("out");
    if (!outPath || *outPath == "-") throw UsageError("missing --out FILE.pdf");
    const std::string& designPath = a.positional[0];
    const Design design = loadDesign(designPath);
    DatasheetOptions o;
    o.plot.direction = ownDirectionOption(a, design, "this design");
    const ImportOptions imports = importOptions(a);
    for (std::size_t i = 1; i < a.positional.size(); ++i)
        o.plot.measured.push_back(
            std::make_shared<const MeasuredData>(importMeasuredFile(a.positional[i], imports)));
    o.issued = a.opt("date").value_or(utcTimestampNow());
    o.source = designPath;
    writeDatasheetPdf(design, o, *outPath);
    const std::vector<Issue> issues = validateDesign(design);
    out << "wrote " << *outPath << " (datasheet of '" << design.name << "', plots of direction "
        << directionName(o.plot.direction) << ")\n";
    if (!hasErrors(issues)) return 0;
    out << "the design has errors: the sheet lists them, without the FIELD statements (and "
           "without model curves where the plotted direction has them)\n";
    return 1;
}

}  // namespace

int run(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
    try {
        if (argv.empty() || argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help") {
            (argv.empty() ? err : out) << usage();
            return argv.empty() ? 2 : 0;
        }
        if (argv[0] == "--version") {
            out << "bushing-cli " << BUSHING_VERSION << "\n";
            return 0;
        }
        const std::string& cmd = argv[0];
        if (const char* u = commandUsage(cmd)) {
            for (std::size_t i = 1; i < argv.size(); ++i)
                if (argv[i] == "--help" || argv[i] == "-h") {
                    out << "usage: bushing-cli\n" << u << kUsageFooter;
                    return 0;
                }
        }
        const std::vector<std::string> common{"direction", "routine"};
        auto with = [&](std::vector<std::string> v) {
            v.insert(v.end(), common.begin(), common.end());
            return v;
        };
        if (cmd == "new") return cmdNew(parseArgs(argv, {}, {}), out);
        if (cmd == "check") return cmdCheck(parseArgs(argv, with({}), {}), out);
        if (cmd == "calibrate") return cmdCalibrate(parseArgs(argv, with({}), {"json"}), out);
        if (cmd == "loop")
            return cmdLoop(
                parseArgs(argv, with({"amplitude", "frequency", "cycles", "points", "out"}),
                          {"json"}),
                out, err);
        if (cmd == "sweep")
            return cmdSweep(
                parseArgs(argv, with({"amplitude", "fmin", "fmax", "points", "method", "out"}), {}),
                out, err);
        if (cmd == "export")
            return cmdExport(parseArgs(argv,
                                       {"format", "out", "field-id", "i-marker", "j-marker",
                                        "library", "routine", "units", "direction", "travel",
                                        "amplitude", "frequency", "cycles", "layout"},
                                       {}),
                             out);
        if (cmd == "compare")
            return cmdCompare(parseArgs(argv, with({"out", "columns", "header-line"}), {"json"}),
                              out);
        if (cmd == "fit")
            return cmdFit(parseArgs(argv,
                                    {"design", "free", "routine", "out", "objective", "direction",
                                     "amplitude", "max-evaluations", "columns", "header-line"},
                                    {}),
                          out, err);
        if (cmd == "compare-routines")
            return cmdCompareRoutines(parseArgs(argv, {"direction"}, {"json"}), out);
        if (cmd == "synthesize")
            return cmdSynthesize(parseArgs(argv, with({"kind", "out", "noise", "seed"}), {}), out);
        if (cmd == "datasheet")
            return cmdDatasheet(
                parseArgs(argv, {"out", "direction", "date", "columns", "header-line"},
                          {"measured"}),
                out);
        if (cmd == "simulate")
            return cmdSimulate(
                parseArgs(argv, with({"input", "out", "columns", "header-line"}), {}), out, err);
        if (cmd == "runin")
            return cmdRunIn(
                parseArgs(argv, with({"amplitude", "frequency", "cycles", "start", "out"}),
                          {"json"}),
                out, err);
        throw UsageError("unknown command '" + cmd +
                         "' (expected new, check, calibrate, loop, sweep, simulate, runin, export, "
                         "compare, compare-routines, fit, synthesize or datasheet)");
    } catch (const UsageError& e) {
        err << "bushing-cli: " << e.what() << "\n"
            << "run 'bushing-cli --help' for usage\n";
        return 2;
    } catch (const InputError& e) {
        err << "bushing-cli: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        err << "bushing-cli: " << e.what() << "\n";
        return 2;
    }
}

}  // namespace bushing::cli
