#include "support.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bushing/core/design/validity.hpp"
#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::cli {

using namespace bushing::core;

std::optional<std::string> Args::opt(const std::string& k) const {
    auto it = options.find(k);
    if (it == options.end()) return std::nullopt;
    return it->second;
}

double Args::number(const std::string& k, std::optional<double> def, bool positive) const {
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

int Args::integer(const std::string& k, int def, int lo, int hi) const {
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

std::string csvHeader(const std::vector<std::pair<std::string, std::string>>& columns) {
    std::string h;
    for (const auto& [name, unit] : columns)
        h += (h.empty() ? "" : ",") + name + (unit.empty() ? "" : " [" + unit + "]");
    return h + "\n";
}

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

std::string percent(double v) {
    char b[48];
    std::snprintf(b, sizeof b, std::abs(v) >= 10.0 ? "%.0f" : "%.2g", v);
    return b;
}

std::string sig(double v, int digits) {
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
const char* const kEnergyUnit = "N*mm";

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

namespace {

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

}  // namespace

ImportOptions importOptions(const Args& a) {
    ImportOptions o;
    if (auto c = a.opt("columns")) o.mapping = parseColumns(*c);
    o.headerLine = a.integer("header-line", 0, 1, 100000000);
    return o;
}

std::vector<MeasuredData> importAll(const std::vector<std::string>& paths, const Args& a) {
    const ImportOptions o = importOptions(a);
    std::vector<MeasuredData> out;
    for (const auto& p : paths) out.push_back(importMeasuredFile(p, o));
    return out;
}

void checkMotion(const std::vector<MeasuredData>& data, Direction dir, const std::string& hint) {
    for (const MeasuredData& d : data)
        if (const std::string why = measuredMotionMismatch(d, dir); !why.empty())
            throw InputError(d.source, d.headerLine, 0, "", why + hint);
}

void describeImports(const std::vector<MeasuredData>& data, std::ostream& out, Direction dir) {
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

OptionSpec directionOption() {
    return {"direction", "D",
            "x, y, z, rx, ry or rz (default: x, or the first direction in the file)"};
}

OptionSpec routineOption() {
    return {"routine", "R",
            "the calibration routine: exact, qs-phase, kmax, original, variable-frequency\n"
            "or fractional-kv (default: the design's)"};
}

OptionSpec jsonOption() {
    return {"json", "", "the result as JSON on stdout"};
}

OptionSpec columnsOption() {
    return {"columns", "ROLE=NAME|N,...",
            "the measured columns by name or number (from 1): roles time, displacement,\n"
            "force, frequency, amplitude, stiffness, loss_angle, test; for every file"};
}

OptionSpec headerLineOption() {
    return {"header-line", "N", "the measured files' header row (from 1)"};
}

}  // namespace bushing::cli
