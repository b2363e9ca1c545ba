#include "bushing/core/measured/measured.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <string_view>

#include "bushing/core/measured/csv.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"
#include "column_words.hpp"
#include "support/csv_tokenizer.hpp"
#include "support/decimal_parse.hpp"
#include "support/huge_pages.hpp"
#include "support/text.hpp"

namespace bushing::core {

namespace {

using detail::lower;
using detail::trim;
using detail::trimView;

// What a column measures: it decides the units the column may be written in.
enum class Quantity { Time, Length, Force, Frequency, Stiffness, Angle, Text };

// One row per column role: its key, what it measures, and the mapping and unit override
// fields that name its column. The words a header names a role by are the vocabulary of
// column_words.cpp.
// The physical quantity of each role's column (the roles' keys and their fields of the
// design file's mapping are design/measured_columns.cpp's table).
Quantity roleQuantity(ColumnRole r) {
    switch (r) {
        case ColumnRole::Time:
            return Quantity::Time;
        case ColumnRole::Displacement:
            return Quantity::Length;
        case ColumnRole::Force:
            return Quantity::Force;
        case ColumnRole::Frequency:
            return Quantity::Frequency;
        case ColumnRole::Amplitude:
            return Quantity::Length;
        case ColumnRole::Stiffness:
            return Quantity::Stiffness;
        case ColumnRole::LossAngle:
            return Quantity::Angle;
        case ColumnRole::Test:
            return Quantity::Text;
    }
    return Quantity::Text;
}

// The units a column may be written in, with the factor to the core unit. Spellings are
// matched without case; `listed` ones are offered in the designer, the others are
// accepted spellings of the same units. Lengths, forces and stiffnesses come in a
// translational and a `rotational` kind: a rotational direction's core units are deg,
// N*mm and N*mm/deg, which its numbers are read in (the same numbers as mm, N, N/mm).
struct UnitRow {
    Quantity quantity;
    std::string_view spelling;
    double toCoreUnit;
    bool listed = true;
    bool rotational = false;
};

const std::vector<UnitRow>& unitTable() {
    static const std::vector<UnitRow> rows = {
        {Quantity::Time, "s", 1.0},
        {Quantity::Time, "ms", 1e-3},
        {Quantity::Time, "min", 60.0},
        {Quantity::Time, "sec", 1.0, false},
        {Quantity::Length, "mm", 1.0},
        {Quantity::Length, "m", mToMm(1.0)},
        {Quantity::Length, "\u00B5m", 1e-3},
        {Quantity::Length, "cm", 10.0},
        {Quantity::Length, "in", 25.4},
        {Quantity::Length, "um", 1e-3, false},  // the ASCII spelling of a header
        {Quantity::Length, "deg", 1.0, true, true},
        {Quantity::Length, "rad", radToDeg(1.0), true, true},
        {Quantity::Length, "mrad", radToDeg(1e-3), true, true},
        {Quantity::Length, "\u00B0", 1.0, false, true},
        {Quantity::Length, "degree", 1.0, false, true},
        {Quantity::Length, "degrees", 1.0, false, true},
        {Quantity::Force, "N", 1.0},
        {Quantity::Force, "kN", kNToN(1.0)},
        {Quantity::Force, "lbf", 4.4482216152605},
        {Quantity::Force, "N\u00B7mm", 1.0, true, true},
        {Quantity::Force, "N\u00B7m", mToMm(1.0), true, true},
        {Quantity::Force, "Nmm", 1.0, false, true},
        {Quantity::Force, "N*mm", 1.0, false, true},
        {Quantity::Force, "N.mm", 1.0, false, true},
        {Quantity::Force, "N-mm", 1.0, false, true},
        {Quantity::Force, "Nm", mToMm(1.0), false, true},
        {Quantity::Force, "N*m", mToMm(1.0), false, true},
        {Quantity::Force, "N.m", mToMm(1.0), false, true},
        {Quantity::Force, "N-m", mToMm(1.0), false, true},
        {Quantity::Frequency, "Hz", 1.0},
        {Quantity::Frequency, "rad/s", radPerSToHz(1.0)},
        {Quantity::Stiffness, "N/mm", 1.0},
        {Quantity::Stiffness, "kN/mm", kNToN(1.0)},
        {Quantity::Stiffness, "N/m", nPerMToNPerMm(1.0)},
        {Quantity::Stiffness, "kN/m", 1.0, false},
        {Quantity::Stiffness, "N\u00B7mm/deg", 1.0, true, true},
        {Quantity::Stiffness, "N\u00B7m/deg", mToMm(1.0), true, true},
        {Quantity::Stiffness, "N\u00B7m/rad", mToMm(degToRad(1.0)), true, true},
        {Quantity::Stiffness, "Nmm/deg", 1.0, false, true},
        {Quantity::Stiffness, "N*mm/deg", 1.0, false, true},
        {Quantity::Stiffness, "Nm/deg", mToMm(1.0), false, true},
        {Quantity::Stiffness, "N*m/deg", mToMm(1.0), false, true},
        {Quantity::Stiffness, "Nm/rad", mToMm(degToRad(1.0)), false, true},
        {Quantity::Stiffness, "N*m/rad", mToMm(degToRad(1.0)), false, true},
        {Quantity::Angle, "deg", 1.0},
        {Quantity::Angle, "rad", radToDeg(1.0)},
        {Quantity::Angle, "\u00B0", 1.0, false},
        {Quantity::Angle, "degree", 1.0, false},
        {Quantity::Angle, "degrees", 1.0, false},
    };
    return rows;
}

// The row of a unit a role's column may be written in; null if unknown (or none given, or a
// role without units). Blanks are ignored, '_' reads as '/' and "per" between two units as
// '/' ("kn_per_mm" = "kN/mm").
const UnitRow* findUnit(ColumnRole role, const std::string& unitIn) {
    const Quantity q = roleQuantity(role);
    std::string u = lower(unitIn);
    u.erase(std::remove(u.begin(), u.end(), ' '), u.end());
    if (u.empty() || q == Quantity::Text) return nullptr;
    if (u == "_per_mm") u = "n/mm";
    std::replace(u.begin(), u.end(), '_', '/');
    for (auto at = u.find("/per/"); at != std::string::npos; at = u.find("/per/"))
        u.replace(at, 5, "/");
    for (const UnitRow& row : unitTable())
        if (row.quantity == q && lower(std::string(row.spelling)) == u) return &row;
    return nullptr;
}

// Scale of a unit to the core unit of a role (1 for none); NaN if unknown.
double unitScale(ColumnRole role, const std::string& unitIn) {
    std::string u = unitIn;
    u.erase(std::remove(u.begin(), u.end(), ' '), u.end());
    if (u.empty() || roleQuantity(role) == Quantity::Text) return 1.0;
    const UnitRow* row = findUnit(role, unitIn);
    return row ? row->toCoreUnit : std::nan("");
}

// A header cell's name (case kept, its unit removed) and unit text: "Force [kN]", "Disp (mm)",
// "Tensile strain (Extension) (%)" (the last group), "time_s", "force_kn" (a unit suffix).
struct CellName {
    std::string name, unit;
};
CellName nameAndUnit(const std::string& cell) {
    std::string s = trim(cell), unit;
    for (auto [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
        const auto a = s.find(open);
        const auto b = s.rfind(close);
        if (a != std::string::npos && b != std::string::npos && b > a) {
            unit = trim(s.substr(a + 1, b - a - 1));
            // several groups: the unit is the last
            if (unit.find_first_of("[]()") != std::string::npos) {
                const auto last = s.rfind(open, b);
                unit = trim(s.substr(last + 1, b - last - 1));
            }
            s = trim(s.substr(0, a));
            break;
        }
    }
    // unit suffixes written into the name: time_s, force_kn, displacement_mm, ...
    static const char* suffixes[] = {
        "_n_per_mm", "_kn_per_mm", "_n_per_m", "_nmm_per_deg", "_nm_per_deg", "_nm_per_rad",
        "_s",        "_ms",        "_mm",      "_m",           "_um",         "_n",
        "_kn",       "_nmm",       "_nm",      "_hz",          "_deg",        "_rad"};
    if (unit.empty()) {
        std::string n = lower(s);
        for (char& c : n)
            if (c == ' ' || c == '-') c = '_';
        for (const char* suf : suffixes) {
            const std::string sfx(suf);
            if (n.size() > sfx.size() && n.compare(n.size() - sfx.size(), sfx.size(), sfx) == 0) {
                unit = sfx.substr(1);
                s = s.substr(0, s.size() - sfx.size());
                break;
            }
        }
    }
    return {s, unit};
}

bool parseCell(std::string_view cell, bool decimalComma, double& v) {
    char buf[64];
    if (decimalComma && cell.find(',') != std::string_view::npos) {
        if (cell.size() >= sizeof buf) return false;
        std::copy(cell.begin(), cell.end(), buf);
        std::replace(buf, buf + cell.size(), ',', '.');
        cell = std::string_view(buf, cell.size());
    }
    if (cell.empty()) return false;
    const char* b = cell.data();
    const char* e = b + cell.size();
    if (*b == '+' && ++b != e && (*b == '-' || *b == '+')) return false;  // "+-1" is no number
    auto r = std::from_chars(b, e, v);
    return r.ec == std::errc() && r.ptr == e;
}

// parseCell, the plain decimals' fast path first (the same value: decimal_parse.hpp).
bool parseNumber(std::string_view cell, bool decimalComma, double& v) {
    const char* e = cell.data() + cell.size();
    return detail::parsePlainDecimal(cell.data(), e, decimalComma, v) == e ||
           parseCell(cell, decimalComma, v);
}

}  // namespace

std::vector<std::string_view> columnRoleUnits(ColumnRole r) {
    std::vector<std::string_view> out;
    const Quantity q = roleQuantity(r);
    for (const UnitRow& u : unitTable())
        if (u.quantity == q && u.listed) out.push_back(u.spelling);
    return out;
}

namespace {

// A value beyond this magnitude in the core unit (N, mm, s, Hz, N/mm, deg) is no
// measurement: 10^15 N or mm; it would overflow the sums of the analysis.
constexpr double kMaxMagnitude = 1e15;
// Preview cells longer than this are cut (the preview is for reading, not for the import).
constexpr std::size_t kPreviewCellChars = 200;
// Columns shown by the preview.
constexpr std::size_t kPreviewColumns = 256;

using RoleColumns = std::array<int, kColumnRoles.size()>;  // by role: 0-based column, -1 if none

// How strongly a header says a column's role, weakest first: by its unit alone ("Channel 1
// [mm]", a units row's "mm"), by a word of its name ("Axial Force"), by its whole name being
// one of the importer's names ("force": the first such column takes the role), by the mapping.
enum class Evidence { None, Unit, Word, Alias, Mapping };

// What one header cell says of its column without a mapping.
struct ColumnReading {
    std::optional<ColumnRole> role;
    Evidence evidence = Evidence::None;
    MeasuredMotion nameMotion = MeasuredMotion::Unstated;  // what the name says ("torque")
    std::string unit;  // the header's, else the units row's; "" for none
};

// The roles a name-less column's unit may say: a time, a length or angle, a force or torque.
constexpr std::array<ColumnRole, 3> kUnitRoles = {ColumnRole::Time, ColumnRole::Displacement,
                                                  ColumnRole::Force};

// `rowUnit`: the column's cell of the units row under the header ("" for none). A name's
// word counts only when the unit, if any, is one of the role's ("Displacement Rate [mm/s]"
// is no displacement); a whole-name alias is read as always (a wrong unit is refused).
ColumnReading readColumn(const std::string& cell, const std::string& rowUnit) {
    const CellName cn = nameAndUnit(cell);
    ColumnReading c;
    c.unit = cn.unit.empty() ? rowUnit : cn.unit;
    const detail::NameReading n = detail::readName(cn.name);
    if (n.evidence == detail::NameEvidence::Alias) {
        c.role = n.role;
        c.evidence = Evidence::Alias;
        c.nameMotion = n.motion;
    } else if (n.evidence == detail::NameEvidence::Word) {
        if (c.unit.empty() || findUnit(*n.role, c.unit)) {
            c.role = n.role;
            c.evidence = Evidence::Word;
            c.nameMotion = n.motion;
        }
    } else if (n.evidence == detail::NameEvidence::None && !c.unit.empty()) {
        for (ColumnRole r : kUnitRoles)
            if (findUnit(r, c.unit)) {
                c.role = r;
                c.evidence = Evidence::Unit;
                break;
            }
    }
    return c;
}

// The 1-based column number of a mapping "#N"; 0 for "#0"; nullopt for a column name.
std::optional<std::size_t> mappedNumber(const std::string& mapped) {
    const std::string m = trim(mapped);
    if (m.size() < 2 || m.front() != '#' ||
        !std::all_of(m.begin() + 1, m.end(), [](char ch) { return ch >= '0' && ch <= '9'; }) ||
        m.size() > 10)
        return std::nullopt;
    return static_cast<std::size_t>(std::stoul(m.substr(1)));
}

// Whether the mapping's name `mapped` names header cell `cell`: the cell as written, or its
// name without the unit ("Position Feedback" for "Position Feedback [mm]"), blanks, case and
// '_' aside.
bool mappingNames(const std::string& mapped, const std::string& cell) {
    if (lower(trim(mapped)) == lower(trim(cell))) return true;
    const std::vector<std::string> words = detail::nameWords(nameAndUnit(cell).name);
    return !words.empty() && words == detail::nameWords(nameAndUnit(mapped).name);
}

// The columns of a header row's roles: by the mapping where it names one, else the column
// with the strongest evidence. Two columns with the same evidence below an alias are not
// guessed: the role gets none and `candidates` names them.
struct RoleAssignment {
    RoleColumns columnOf;  // -1: no column (or several candidates)
    std::array<std::vector<int>, kColumnRoles.size()> candidates;  // when ambiguous
    std::vector<ColumnReading> readings;                           // by column

    int column(ColumnRole r) const { return columnOf[static_cast<std::size_t>(r)]; }
    bool ambiguous(ColumnRole r) const { return !candidates[static_cast<std::size_t>(r)].empty(); }
};

// `unitsRow`: the cells of a units row under the header (empty: none). `minimum`: the
// weakest evidence that counts (the header search reads a row holding numbers by its names
// only).
RoleAssignment assignRoles(const std::vector<std::string>& cells,
                           const std::vector<std::string>& unitsRow, const ColumnMapping& mapping,
                           Evidence minimum = Evidence::Unit) {
    RoleAssignment a;
    a.columnOf.fill(-1);
    std::vector<bool> taken(cells.size(), false);
    for (std::size_t c = 0; c < cells.size(); ++c)
        a.readings.push_back(
            readColumn(cells[c], unitsRow.size() == cells.size() ? unitsRow[c] : std::string()));
    for (ColumnRole role : kColumnRoles) {
        const std::string& mapped = mapping[role];
        if (mapped.empty()) continue;
        int& column = a.columnOf[static_cast<std::size_t>(role)];
        if (const std::optional<std::size_t> n = mappedNumber(mapped)) {
            if (*n >= 1 && *n <= cells.size()) column = static_cast<int>(*n - 1);
        } else {
            for (std::size_t c = 0; c < cells.size() && column < 0; ++c)
                if (mappingNames(mapped, cells[c])) column = static_cast<int>(c);
        }
        if (column >= 0) taken[static_cast<std::size_t>(column)] = true;
    }
    for (ColumnRole role : kColumnRoles) {
        if (!mapping[role].empty()) continue;
        Evidence best = Evidence::None;
        std::vector<int> found;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const ColumnReading& r = a.readings[c];
            if (taken[c] || r.role != role || r.evidence < minimum || r.evidence < best) continue;
            if (r.evidence > best) found.clear();
            best = r.evidence;
            found.push_back(static_cast<int>(c));
        }
        if (found.empty()) continue;
        if (found.size() == 1 || best == Evidence::Alias)
            a.columnOf[static_cast<std::size_t>(role)] = found.front();
        else
            a.candidates[static_cast<std::size_t>(role)] = found;
    }
    return a;
}

// The roles a time series needs, and those a stiffness table needs.
constexpr std::array<ColumnRole, 3> kLoopRoles = {ColumnRole::Time, ColumnRole::Displacement,
                                                  ColumnRole::Force};
constexpr std::array<ColumnRole, 3> kTableRoles = {ColumnRole::Frequency, ColumnRole::Stiffness,
                                                   ColumnRole::LossAngle};

// The roles of `roles` a header names (one column, or several candidates).
int countNamed(const RoleAssignment& a, const std::array<ColumnRole, 3>& roles) {
    int n = 0;
    for (ColumnRole r : roles) n += a.column(r) >= 0 || a.ambiguous(r);
    return n;
}

// A unit as a units row writes it: "kN", "[kN]", "(kN)"; "" and "-" for none.
std::string unitCell(std::string_view cell) {
    std::string u = trim(std::string(cell));
    if (u.size() >= 2 &&
        ((u.front() == '[' && u.back() == ']') || (u.front() == '(' && u.back() == ')')))
        u = trim(u.substr(1, u.size() - 2));
    return u == "-" ? std::string() : u;
}

// Whether a cell holds a number (either decimal separator).
bool holdsNumber(std::string_view cell) {
    double v = 0.0;
    const std::string_view c = detail::trimBlanks(cell);
    return parseCell(c, false, v) || parseCell(c, true, v);
}

// The units of a row under a header, if it is a units row as rigs write one ("s,mm,N",
// "(sec),(mm),(N)"): no cell a number, one at least a unit of a time, length or force.
// Empty otherwise.
std::vector<std::string> unitsRowOf(const std::vector<std::string>& cells) {
    bool unit = false;
    for (const std::string& c : cells) {
        if (holdsNumber(c)) return {};
        const std::string u = unitCell(c);
        for (ColumnRole r : kUnitRoles) unit = unit || (!u.empty() && findUnit(r, u));
    }
    if (!unit) return {};
    std::vector<std::string> out;
    for (const std::string& c : cells) out.push_back(unitCell(c));
    return out;
}

// Where the header is: its line, where that line starts, its delimiter and cells, the
// units row under it (if the next line is one), and the lines before it.
struct HeaderLocation {
    bool found = false;  // a row names the roles (or the options give the line)
    int line = 0;        // 0: the text has no non-blank line
    std::size_t offset = 0;
    char delimiter = ',';
    std::vector<std::string> cells;
    std::vector<std::string> unitsRow;                  // empty: none
    std::vector<std::pair<int, std::string>> preamble;  // line, text
};

// The header: the options' line, else the first of the first kHeaderSearchLines lines
// whose cells (with the units row under them) name all roles of a time series or a table.
// Not found: the line naming the most roles, else the first non-blank line (for the
// message, or the preview).
HeaderLocation locateHeader(std::string_view text, std::size_t start, const ImportOptions& o) {
    HeaderLocation best;
    int bestNamed = -1;
    std::vector<std::pair<int, std::string>> before;
    detail::LineScanner lines(text);
    // the next non-blank line's content after `pos` (a scanner of its own: they only go
    // forward)
    detail::LineScanner ahead(text);
    const auto nextContent = [&](std::size_t pos) {
        while (pos < text.size()) {
            const detail::TextLine l = ahead.at(pos);
            const std::string_view content = detail::lineContent(text, l);
            if (!content.empty()) return content;
            pos = l.next;
        }
        return std::string_view();
    };
    int lineNo = 1;
    for (std::size_t pos = start;
         pos < text.size() && lineNo <= std::max(o.headerLine, kHeaderSearchLines); ++lineNo) {
        const detail::TextLine l = lines.at(pos);
        pos = l.next;
        const std::string_view content = detail::lineContent(text, l);
        if (content.empty()) continue;
        if (o.headerLine > 0 && lineNo != o.headerLine) {
            if (lineNo < o.headerLine) before.emplace_back(lineNo, std::string(content));
            continue;
        }
        HeaderLocation here;
        here.line = lineNo;
        here.offset = l.begin;
        here.delimiter = detail::detectDelimiter(content);
        here.preamble = before;
        if (content.front() != '#' || o.headerLine > 0) {
            here.cells = detail::tokeniseLine(content, here.delimiter);
            const std::string_view next = nextContent(pos);
            if (!next.empty() && next.front() != '#')
                here.unitsRow = unitsRowOf(detail::tokeniseLine(next, here.delimiter));
            // a row holding numbers (a data row, "Gauge length [mm],50") names roles by its
            // names only, never by its units
            const bool numbers = std::any_of(here.cells.begin(), here.cells.end(),
                                             [](const std::string& c) { return holdsNumber(c); });
            const RoleAssignment roles = assignRoles(here.cells, here.unitsRow, o.mapping,
                                                     numbers ? Evidence::Alias : Evidence::Unit);
            const int named =
                std::max(countNamed(roles, kLoopRoles), countNamed(roles, kTableRoles));
            if (named == 3 || o.headerLine > 0) {
                here.found = true;
                return here;
            }
            if (named > bestNamed) {
                bestNamed = named;
                best = std::move(here);
            }
        }
        before.emplace_back(lineNo, std::string(content));
    }
    if (bestNamed == 0) best.preamble.clear();  // nothing like a header: the first line is it
    return best;
}

// The header of a measured-data file as the importer reads it.
struct ImportHeader {
    int line = 0;
    std::vector<std::string> cells;
    std::vector<std::string> keys;  // the cells as message keys (short excerpts)
    RoleColumns columnOf;
    std::vector<double> scales;  // by column: factor to the core unit
    // What a data row is read for: the roles of the file's kind that it has columns for (a
    // loop file's test id with them), in role order; and by column, the role read there
    // (index in kColumnRoles), -1 for a column no row is read at.
    std::vector<ColumnRole> readRoles;
    std::vector<int> roleOfColumn;
    std::vector<MeasuredMotion> nameMotion;  // by column: what its name says ("torque")

    int column(ColumnRole r) const { return columnOf[static_cast<std::size_t>(r)]; }
    bool has(ColumnRole r) const { return column(r) >= 0; }
};

std::string roleList(const std::vector<ColumnRole>& roles) {
    std::string s;
    for (std::size_t i = 0; i < roles.size(); ++i)
        s += (i == 0                  ? ""
              : i + 1 == roles.size() ? " and "
                                      : ", ") +
             std::string(columnRoleKey(roles[i]));
    return s;
}

// The mapping a message suggests for column `c` of role `role`: its name without the unit
// when that names no other column, else its number.
std::string suggestedMapping(const std::vector<std::string>& cells, std::size_t c,
                             ColumnRole role) {
    const std::string name = nameAndUnit(cells[c]).name;
    bool unique = !detail::nameWords(name).empty();
    for (std::size_t k = 0; k < cells.size() && unique; ++k)
        unique = k == c || !mappingNames(name, cells[k]);
    const std::string value = unique && name.find_first_of("\",=") == std::string::npos
                                  ? (name.find(' ') == std::string::npos ? name : '"' + name + '"')
                                  : std::to_string(c + 1);
    return std::string(columnRoleKey(role)) + "=" + value;
}

// InputError at the header for a mapping that names no column or one column twice, and for
// two or more candidates of one of `needed` roles (the columns named, with the mapping that
// picks one).
void checkAssignment(const RoleAssignment& a, const std::vector<std::string>& cells,
                     const std::vector<std::string>& keys, const ColumnMapping& mapping,
                     const std::vector<ColumnRole>& needed, const std::string& src, int line) {
    for (ColumnRole role : kColumnRoles) {
        const std::string& mapped = mapping[role];
        const std::string key(columnRoleKey(role));
        if (mapped.empty()) continue;
        if (a.column(role) < 0) {
            const std::optional<std::size_t> n = mappedNumber(mapped);
            throw InputError(
                src, line, 0, detail::excerpt(mapped),
                !n ? "the mapping names column '" + detail::excerpt(mapped) + "' for " + key +
                         ", but the header has no such column"
                : *n == 0
                    ? "the mapping names column 0 for " + key + ": columns count from 1"
                    : "the mapping names column " + std::to_string(*n) + " for " + key +
                          ", but the header has " + std::to_string(cells.size()) + " columns");
        }
        for (ColumnRole other : kColumnRoles)
            if (other < role && !mapping[other].empty() && a.column(other) == a.column(role)) {
                const auto c = static_cast<std::size_t>(a.column(role));
                throw InputError(src, line, a.column(role) + 1, keys[c],
                                 "the mapping names column '" + keys[c] + "' for both " +
                                     std::string(columnRoleKey(other)) + " and " + key);
            }
    }
    for (ColumnRole role : needed) {
        const std::vector<int>& cs = a.candidates[static_cast<std::size_t>(role)];
        if (cs.empty()) continue;
        std::string list;
        for (std::size_t i = 0; i < cs.size(); ++i)
            list += std::string(i == 0               ? ""
                                : i + 1 == cs.size() ? " and "
                                                     : ", ") +
                    "'" + keys[static_cast<std::size_t>(cs[i])] + "' (column " +
                    std::to_string(cs[i] + 1) + ")";
        const std::string key(columnRoleKey(role));
        throw InputError(src, line, cs.front() + 1, keys[static_cast<std::size_t>(cs.front())],
                         std::to_string(cs.size()) + " columns could be the " + key + ", " + list +
                             ": pick one with a column mapping, e.g. --columns " +
                             suggestedMapping(cells, static_cast<std::size_t>(cs.back()), role) +
                             " on the command line, or in the import dialog's columns");
    }
}

// Reads the header row (with the units row under it, if any): each column's role and unit,
// the file's kind and decimal separator (into `d`, whose delimiter is set).
ImportHeader readHeader(const std::vector<std::string_view>& cells,
                        const std::vector<std::string>& unitsRow, int lineNo,
                        const std::string& src, const ImportOptions& o, MeasuredData& d) {
    ImportHeader h;
    h.line = lineNo;
    for (std::string_view c : cells) {
        h.cells.emplace_back(trim(std::string(c)));
        h.keys.push_back(detail::excerpt(h.cells.back()));
    }
    const RoleAssignment roles = assignRoles(h.cells, unitsRow, o.mapping);
    h.columnOf = roles.columnOf;
    for (const ColumnReading& r : roles.readings) h.nameMotion.push_back(r.nameMotion);
    h.scales.assign(h.cells.size(), 1.0);
    d.columns.clear();
    for (std::size_t c = 0; c < h.cells.size(); ++c) {
        DetectedColumn dc{h.cells[c], "", nameAndUnit(h.cells[c]).unit, 1.0};
        for (ColumnRole role : kColumnRoles) {
            if (h.column(role) != static_cast<int>(c)) continue;
            const std::string key(columnRoleKey(role));
            dc.role = key;
            const std::string* unitOverride = o.units[role];
            const bool overridden = unitOverride && !unitOverride->empty();
            if (overridden) dc.unit = *unitOverride;
            dc.scale = unitScale(role, dc.unit);
            if (std::isnan(dc.scale))
                throw InputError(src, lineNo, static_cast<int>(c) + 1, h.keys[c],
                                 "unknown unit '" + detail::excerpt(dc.unit) + "' for " + key +
                                     (overridden ? " (unit override)" : ""));
            h.scales[c] = dc.scale;
        }
        d.columns.push_back(dc);
    }
    const bool loops = countNamed(roles, kLoopRoles) == 3;
    const bool table = !loops && countNamed(roles, kTableRoles) == 3;
    std::vector<ColumnRole> needed;
    if (loops || table) {
        const auto& kindRoles = loops ? kLoopRoles : kTableRoles;
        needed.assign(kindRoles.begin(), kindRoles.end());
        needed.push_back(loops ? ColumnRole::Test : ColumnRole::Amplitude);  // optional
    }
    checkAssignment(roles, h.cells, h.keys, o.mapping, needed, src, lineNo);
    if (!loops && !table) {
        // name what is missing of the kind the row comes closest to
        const bool nearLoops = countNamed(roles, kLoopRoles) >= countNamed(roles, kTableRoles);
        const auto& kindRoles = nearLoops ? kLoopRoles : kTableRoles;
        std::vector<ColumnRole> named, missing;
        for (ColumnRole r : kindRoles)
            (h.has(r) || roles.ambiguous(r) ? named : missing).push_back(r);
        std::string row;
        for (const std::string& c : h.cells) row += (row.empty() ? "" : " | ") + c;
        const std::string message =
            named.empty()
                ? "header names neither a time series (time, displacement, force) nor a "
                  "stiffness table (frequency, stiffness, loss angle)" +
                      (o.headerLine > 0 ? std::string()
                                        : ", nor does any row of the first " +
                                              std::to_string(kHeaderSearchLines) + " lines") +
                      "; this row reads '" + detail::excerpt(row, 80) +
                      "' (--header-line and --columns pick them)"
                : "header names " + roleList(named) + " but no " + roleList(missing) +
                      " column (a " + (nearLoops ? "time series" : "stiffness table") + " needs " +
                      roleList({kindRoles.begin(), kindRoles.end()}) +
                      "; name it with a column mapping, e.g. --columns " +
                      std::string(columnRoleKey(missing.front())) +
                      "=NAME|NUMBER on the command line or in the import dialog)";
        throw InputError(src, lineNo, 0, "", message);
    }
    d.kind = loops ? MeasuredData::Kind::Loops : MeasuredData::Kind::Table;
    // a semicolon or tab file may use decimal commas
    d.decimalComma = d.delimiter != ',';
    const auto reads = [loops](ColumnRole r) {
        using R = ColumnRole;
        return loops ? r == R::Time || r == R::Displacement || r == R::Force || r == R::Test
                     : r == R::Frequency || r == R::Amplitude || r == R::Stiffness ||
                           r == R::LossAngle;
    };
    h.roleOfColumn.assign(h.cells.size(), -1);
    for (ColumnRole role : kColumnRoles) {
        if (!reads(role) || !h.has(role)) continue;
        h.readRoles.push_back(role);
        h.roleOfColumn[static_cast<std::size_t>(h.column(role))] = static_cast<int>(role);
    }
    return h;
}

// The row under the header, if it is a units row (no role's cell holds a number, one
// holds text): the units of the columns whose header names none. False for a data row.
bool readUnitsRow(const detail::CsvRecord& r, ImportHeader& h, const ImportOptions& o,
                  MeasuredData& d, const std::string& src) {
    bool text = false;
    for (ColumnRole role : kColumnRoles) {
        const int c = h.column(role);
        if (c < 0 || role == ColumnRole::Test) continue;
        if (static_cast<std::size_t>(c) >= r.cells.size()) return false;
        double v = 0.0;
        if (parseCell(r.cells[static_cast<std::size_t>(c)], d.decimalComma, v)) return false;
        text = text || !r.cells[static_cast<std::size_t>(c)].empty();
    }
    if (!text || r.cells.size() != h.cells.size()) return false;
    for (ColumnRole role : kColumnRoles) {
        const int c = h.column(role);
        const std::string* unitOverride = o.units[role];
        if (c < 0 || !unitOverride || !unitOverride->empty()) continue;  // the override wins
        const auto col = static_cast<std::size_t>(c);
        const std::string unit = unitCell(r.cells[col]);
        if (unit.empty()) continue;
        DetectedColumn& dc = d.columns[col];
        const double scale = unitScale(role, unit);
        if (std::isnan(scale))
            throw InputError(src, r.line, c + 1, h.keys[col],
                             "unknown unit '" + detail::excerpt(unit) + "' for " +
                                 std::string(columnRoleKey(role)) + " (units row)");
        if (!dc.unit.empty() && scale != dc.scale)
            throw InputError(
                src, r.line, c + 1, h.keys[col],
                "the header gives the unit '" + dc.unit + "', the units row '" + unit + "'");
        dc.unit = unit;
        dc.scale = h.scales[col] = scale;
    }
    d.unitsLine = r.line;
    return true;
}

// A data row's values in the core units, by role (0 where the file has no such column), its
// test id and its line.
struct RowValues {
    std::array<double, kColumnRoles.size()> byRole{};
    std::string_view test;
    int line = 0;
    double operator[](ColumnRole r) const { return byRole[static_cast<std::size_t>(r)]; }
};

// InputError at the cell of `role` on `line`.
[[noreturn]] void failAt(const ImportHeader& h, const std::string& src, int line, ColumnRole role,
                         const std::string& message) {
    const int c = h.column(role);
    throw InputError(src, line, c + 1, h.keys[static_cast<std::size_t>(c)], message);
}

// One data row, split, with the header it is read by.
struct ImportRow {
    const ImportHeader& header;
    const std::vector<std::string_view>& cells;
    int line;
    bool decimalComma;
    const std::string& src;

    // The role's value in the core unit (0 if the file has no such column); InputError
    // naming the cell for text, a number out of range or a non-finite number.
    double value(ColumnRole role) const {
        const int c = header.column(role);
        if (c < 0) return 0.0;
        const auto col = static_cast<std::size_t>(c);
        double v = 0.0;
        if (!parseCell(cells[col], decimalComma, v))
            throw InputError(src, line, c + 1, header.keys[col],
                             "not a number: '" + detail::excerpt(cells[col]) + "'");
        if (!std::isfinite(v))
            throw InputError(src, line, c + 1, header.keys[col], "NaN or infinite value");
        v *= header.scales[col];
        if (!(std::abs(v) <= kMaxMagnitude))
            throw InputError(src, line, c + 1, header.keys[col],
                             "'" + detail::excerpt(cells[col]) +
                                 "' is beyond any measured value (" +
                                 std::string(columnRoleUnits(role).front()) + " above 1e15)");
        return v;
    }
    // The values of the header's read roles, in role order (the first bad cell in that
    // order is the one named).
    RowValues values() const {
        RowValues v;
        v.line = line;
        for (ColumnRole role : header.readRoles) {
            if (role == ColumnRole::Test)
                v.test = cells[static_cast<std::size_t>(header.column(role))];
            else
                v.byRole[static_cast<std::size_t>(role)] = value(role);
        }
        return v;
    }
};

// Reads a data row straight from its text (`content`: no line end, no blanks around), each
// cell where it lies: for every row it takes, the values ImportRow gives the same row split
// (a number of the plain form read by parsePlainDecimal, any other through parseCell). A
// cell may be quoted ("1.5", blanks around the quotes) when the quotes hold no quote: the
// cell is what lies between them, as RFC 4180 reads it. False, `out` then unspecified, for a
// row it does not take (a cell that is no number or beyond range, a row of another width,
// quoting of any other kind): the split path reads that one and says what is wrong.
bool readPlainRow(std::string_view content, const ImportHeader& h, char delimiter,
                  bool decimalComma, RowValues& out) {
    const char* p = content.data();
    const char* const end = p + content.size();
    // the blanks around a cell, as trimBlanks drops them (a tab is a delimiter in a tab file)
    const auto blank = [delimiter](char c) { return c == ' ' || (c == '\t' && delimiter != '\t'); };
    const auto cellEnd = [&](const char* from) {
        const void* at = std::memchr(from, delimiter, static_cast<std::size_t>(end - from));
        return at ? static_cast<const char*>(at) : end;
    };
    const auto span = [](const char* b, const char* e) {
        return std::string_view(b, static_cast<std::size_t>(e - b));
    };
    // a quote inside an unquoted cell is malformed (the split path says so)
    const bool quotes = std::memchr(p, '"', content.size()) != nullptr;
    const auto quoteIn = [&](const char* b, const char* e) {
        return quotes && std::memchr(b, '"', static_cast<std::size_t>(e - b)) != nullptr;
    };
    // a number read at column c for `role`, in the core unit; false beyond any measurement
    // (NaN and infinities too)
    const auto store = [&](int role, std::size_t c, double v) {
        v *= h.scales[c];
        out.byRole[static_cast<std::size_t>(role)] = v;
        return std::abs(v) <= kMaxMagnitude;
    };
    const std::size_t columns = h.cells.size();
    for (std::size_t c = 0; c < columns; ++c) {
        const int role = h.roleOfColumn[c];
        const char* stop = nullptr;
        const char* q = p;
        while (q != end && blank(*q)) ++q;
        if (q != end && *q == '"') {
            // a quoted cell: its text up to the next quote, then blanks and a delimiter (a
            // doubled quote, a line break inside: not ours)
            const void* close = std::memchr(q + 1, '"', static_cast<std::size_t>(end - q - 1));
            if (!close) return false;
            const char* inner = q + 1;
            stop = static_cast<const char*>(close) + 1;
            const std::string_view cell = detail::trimBlanks(span(inner, stop - 1));
            while (stop != end && blank(*stop)) ++stop;
            if (stop != end && *stop != delimiter) return false;
            if (role == static_cast<int>(ColumnRole::Test)) {
                out.test = cell;
            } else if (role >= 0) {
                double v = 0.0;
                if (!parseNumber(cell, decimalComma, v) || !store(role, c, v)) return false;
            }
        } else if (role < 0) {
            stop = cellEnd(p);
            if (quoteIn(p, stop)) return false;
        } else if (role == static_cast<int>(ColumnRole::Test)) {
            stop = cellEnd(p);
            if (quoteIn(p, stop)) return false;
            out.test = detail::trimBlanks(span(p, stop));
        } else {
            double v = 0.0;
            stop = detail::parsePlainDecimal(q, end, decimalComma, v);
            if (!stop && !decimalComma && q != end && *q != '+') {
                // more digits than the fast path takes: std::from_chars where the cell starts
                const auto r = std::from_chars(q, end, v);
                if (r.ec == std::errc()) stop = r.ptr;
            }
            if (stop) {
                while (stop != end && blank(*stop)) ++stop;
                if (stop != end && *stop != delimiter) stop = nullptr;
            }
            if (!stop) {
                stop = cellEnd(p);
                if (!parseCell(detail::trimBlanks(span(p, stop)), decimalComma, v)) return false;
            }
            if (!store(role, c, v)) return false;
        }
        if ((stop == end) != (c + 1 == columns)) return false;  // fewer or more cells
        if (stop != end) p = stop + 1;
    }
    return true;
}

// The data rows a file of this size would hold if every row were as long as the first
// after the header: the columns' reservation, not a limit (at most one row per 16 bytes, so
// an odd first row, a short units row, reserves at most 1.5 times the text's size for the
// samples; trimFill gives back what a wrong guess left over).
std::size_t expectedRows(std::string_view text, std::size_t headerOffset) {
    detail::LineScanner lines(text);
    const detail::TextLine header = lines.at(headerOffset);
    if (header.next >= text.size()) return 0;
    const detail::TextLine first = lines.at(header.next);
    const std::size_t bytes = std::max<std::size_t>(first.next - first.begin, 16);
    return (text.size() - header.next) / bytes + 16;
}

// A reserved vector filled to less than 3/4 of its capacity gives back the rest.
template <class T>
void trimFill(std::vector<T>& v) {
    if (v.size() < v.capacity() / 4 * 3) v.shrink_to_fit();
}

// The loop tests of a time-series file in the order they first appear; rows of one test
// need not be contiguous. The samples are read into three file-long columns (reserved for
// the rows the file's size suggests) and a test index per row; a file of one test (the
// usual) hands its columns to that test without a copy.
class LoopGroups {
  public:
    explicit LoopGroups(const std::string& src) : src_(src) {}
    void reserve(std::size_t rows) {
        detail::reserveOnHugePages(timeS_, rows);
        detail::reserveOnHugePages(displacementMm_, rows);
        detail::reserveOnHugePages(forceN_, rows);
    }

    void add(const RowValues& row, const ImportHeader& header) {
        const std::string_view id = row.test;
        if (groups_.empty() || id != groups_[current_].id) {
            auto [it, fresh] = indexOf_.try_emplace(std::string(id), groups_.size());
            if (fresh) {
                if (groups_.size() == 1) testOfRow_.assign(timeS_.size(), 0);  // a second test
                groups_.push_back({std::string(id), row.line, 0.0, 0});
            }
            current_ = it->second;
        }
        Group& g = groups_[current_];
        const double t = row[ColumnRole::Time], x = row[ColumnRole::Displacement],
                     f = row[ColumnRole::Force];
        if (g.rows > 0 && t == g.lastTimeS) {
            // the same time stamp as the test's sample before (a turning point logged twice, a
            // rounded time stamp): one sample, the mean of the rows
            const double n = static_cast<double>(++g.sameTimeRows);
            double& xm = displacementMm_[g.lastRow];
            double& fm = forceN_[g.lastRow];
            xm += (x - xm) / n;
            fm += (f - fm) / n;
            ++merged_;
            return;
        }
        if (g.rows > 0 && !(t > g.lastTimeS))
            failAt(header, src_, row.line, ColumnRole::Time,
                   "time goes backwards (" + formatNumber(t) + " after " +
                       formatNumber(g.lastTimeS) + ")");
        g.lastTimeS = t;
        g.lastRow = timeS_.size();
        g.sameTimeRows = 1;
        ++g.rows;
        timeS_.push_back(t);
        displacementMm_.push_back(x);
        forceN_.push_back(f);
        if (groups_.size() > 1) testOfRow_.push_back(current_);
    }
    bool empty() const { return groups_.empty(); }
    // Rows merged into the sample before them (the same time stamp), over all tests.
    std::size_t mergedRows() const { return merged_; }
    // Analyses every test (analyseMeasuredLoop) into `out`; a test that cannot be analysed
    // is refused at the line of its first row (the file named once, the test by its id).
    void analyseInto(std::vector<MeasuredLoop>& out) {
        std::vector<MeasuredLoop> loops(groups_.size());
        for (std::size_t k = 0; k < groups_.size(); ++k) {
            const std::string& id = groups_[k].id;
            loops[k].name = id.empty() ? src_ : src_ + " [" + detail::excerpt(id) + "]";
        }
        if (groups_.size() == 1) {
            loops[0].timeS = std::move(timeS_);
            loops[0].displacementMm = std::move(displacementMm_);
            loops[0].forceN = std::move(forceN_);
            trimFill(loops[0].timeS);
            trimFill(loops[0].displacementMm);
            trimFill(loops[0].forceN);
        } else {
            for (std::size_t k = 0; k < groups_.size(); ++k) {
                detail::reserveOnHugePages(loops[k].timeS, groups_[k].rows);
                detail::reserveOnHugePages(loops[k].displacementMm, groups_[k].rows);
                detail::reserveOnHugePages(loops[k].forceN, groups_[k].rows);
            }
            for (std::size_t i = 0; i < testOfRow_.size(); ++i) {
                MeasuredLoop& l = loops[testOfRow_[i]];
                l.timeS.push_back(timeS_[i]);
                l.displacementMm.push_back(displacementMm_[i]);
                l.forceN.push_back(forceN_[i]);
            }
        }
        for (std::size_t k = 0; k < groups_.size(); ++k) {
            const std::string& id = groups_[k].id;
            try {
                analyseMeasuredLoop(loops[k], src_);
            } catch (const InputError& e) {
                throw InputError(src_, groups_[k].firstLine, 0,
                                 id.empty() ? "" : "test " + detail::excerpt(id), e.detail);
            }
            out.push_back(std::move(loops[k]));
        }
    }

  private:
    struct Group {
        std::string id;
        int firstLine = 0;  // line of its first row
        double lastTimeS = 0.0;
        std::size_t rows = 0;          // samples (merged rows count once)
        std::size_t lastRow = 0;       // index of its last sample in the file-long columns
        std::size_t sameTimeRows = 1;  // rows averaged into that sample
    };
    const std::string& src_;
    std::vector<Group> groups_;  // in the order they first appear
    std::map<std::string, std::size_t> indexOf_;
    std::size_t current_ = 0;  // the group of the last row
    std::vector<double> timeS_, displacementMm_, forceN_;
    std::vector<std::size_t> testOfRow_;  // by row: its group (once a second test appears)
    std::size_t merged_ = 0;
};

StiffnessPoint readStiffnessPoint(const RowValues& row, const ImportHeader& h,
                                  const std::string& src) {
    using R = ColumnRole;
    const StiffnessPoint p{row[R::Frequency], row[R::Amplitude], row[R::Stiffness],
                           row[R::LossAngle], row.line};
    const auto fail = [&](R role, const char* message) { failAt(h, src, row.line, role, message); };
    if (!(p.frequencyHz > 0.0)) fail(R::Frequency, "frequency must be positive");
    if (!(p.kDynNPerMm > 0.0)) fail(R::Stiffness, "stiffness must be positive");
    if (h.has(R::Amplitude) && !(p.amplitudeMm > 0.0))
        fail(R::Amplitude, "amplitude must be positive");
    if (!(p.lossAngleDeg > -90.0 && p.lossAngleDeg < 90.0))
        fail(R::LossAngle, "loss angle must lie between -90 and 90 degrees");
    return p;
}

// What the file's test moves (MeasuredData::motion), read off the units and names of the
// columns a row is read at: a length, force or stiffness unit is translational or
// rotational, and so is a name like "angle" or "torque". InputError at the header for a file
// whose columns say both.
void readMotion(const ImportHeader& h, MeasuredData& d, const std::string& src) {
    for (ColumnRole role : h.readRoles) {
        const Quantity q = roleQuantity(role);
        if (q != Quantity::Length && q != Quantity::Force && q != Quantity::Stiffness) continue;
        const auto c = static_cast<std::size_t>(h.column(role));
        MeasuredMotion m = MeasuredMotion::Unstated;
        if (const UnitRow* u = findUnit(role, d.columns[c].unit))
            m = u->rotational ? MeasuredMotion::Rotational : MeasuredMotion::Translational;
        else
            m = h.nameMotion[c];
        if (m == MeasuredMotion::Unstated) continue;
        const std::string column =
            h.keys[c] +
            (d.columns[c].unit.empty() || h.cells[c].find(d.columns[c].unit) != std::string::npos
                 ? ""
                 : " [" + d.columns[c].unit + "]");
        if (d.motion == MeasuredMotion::Unstated) {
            d.motion = m;
            d.motionColumn = column;
        } else if (m != d.motion) {
            const bool rotational = m == MeasuredMotion::Rotational;
            throw InputError(
                src, h.line, static_cast<int>(c) + 1, h.keys[c],
                "'" + column + "' is " + (rotational ? "rotational" : "translational") + " and '" +
                    d.motionColumn + "' " + (rotational ? "translational" : "rotational") +
                    ": a test moves along its axis (mm, N) or about it (deg, N\u00B7mm); "
                    "give the columns the units of one kind");
        }
    }
}

}  // namespace

std::string measuredMotionMismatch(const MeasuredData& data, Direction d) {
    return motionMismatch(data.motion, data.motionColumn, d);
}

std::string motionMismatch(MeasuredMotion motion, const std::string& column, Direction d) {
    const bool rotational = motion == MeasuredMotion::Rotational;
    if (motion == MeasuredMotion::Unstated || rotational == isRotational(d)) return "";
    return "its column '" + column + "' makes it a " +
           (rotational ? "rotational test (deg, N\u00B7mm)" : "translational test (mm, N)") +
           ", and direction " + directionName(d) + " is " +
           (rotational ? "translational" : "rotational") + ": use it with " +
           (rotational ? "rx, ry or rz" : "x, y or z");
}

CsvPreview previewMeasured(const std::string& text, std::size_t maxRows, const ImportOptions& o) {
    CsvPreview p;
    std::size_t start = 0;
    try {
        start = detail::checkTextEncoding(text, "");
    } catch (const InputError& e) {
        p.problem = e.what();
        return p;
    }
    HeaderLocation loc = locateHeader(text, start, o);
    if (loc.line == 0) return p;
    const auto shown = [](std::vector<std::string> cells) {
        if (cells.size() > kPreviewColumns) cells.resize(kPreviewColumns);
        for (std::string& c : cells) c = detail::excerpt(c, kPreviewCellChars);
        return cells;
    };
    p.delimiter = loc.delimiter;
    p.headerLine = loc.line;
    p.headerFound = loc.found;
    p.header = shown(std::move(loc.cells));
    for (auto& [line, content] : loc.preamble) {
        p.preambleLines.push_back(line);
        p.preamble.push_back(detail::excerpt(content, kPreviewCellChars));
    }
    detail::LineScanner lines(text);
    int lineNo = loc.line;
    for (std::size_t pos = loc.offset; pos < text.size() && p.rows.size() < maxRows; ++lineNo) {
        const detail::TextLine l = lines.at(pos);
        pos = l.next;
        const std::string_view content = detail::lineContent(text, l);
        if (lineNo == loc.line || content.empty() || content.front() == '#') continue;
        p.rows.push_back(shown(detail::tokeniseLine(content, p.delimiter)));
        p.lines.push_back(lineNo);
    }
    return p;
}

MeasuredData importMeasured(const std::string& text, const std::string& src,
                            const ImportOptions& o) {
    if (text.size() > o.maxBytes)
        throw InputError(src, 0, 0, "",
                         "file too large (" + std::to_string(text.size()) + " bytes)");
    const std::size_t start = detail::checkTextEncoding(text, src);
    const HeaderLocation loc = locateHeader(text, start, o);
    if (loc.line == 0 && o.headerLine == 0)
        throw InputError(src, 0, 0, "", "empty file: expected a header row and data rows");
    if (o.headerLine > 0 && !loc.found)
        throw InputError(src, o.headerLine, 0, "",
                         "the header line is beyond the file's end or blank");
    MeasuredData d;
    d.source = src;
    d.delimiter = loc.delimiter;
    d.headerLine = loc.line;
    for (const auto& line : loc.preamble) d.preamble.push_back(line.second);
    std::optional<ImportHeader> header;
    bool unitsRowChecked = false;
    const std::size_t rows = expectedRows(text, loc.offset);
    LoopGroups groups(src);
    const auto take = [&](const RowValues& row) {
        if (d.kind == MeasuredData::Kind::Loops)
            groups.add(row, *header);
        else
            d.table.push_back(readStiffnessPoint(row, *header, src));
    };
    // the data rows without quotes, read straight from their text once the header and the
    // row under it are known; any other row split into cells
    const auto plainRow = [&](std::string_view content, int line) {
        if (!unitsRowChecked) return false;
        RowValues row;
        row.line = line;
        if (!readPlainRow(content, *header, d.delimiter, d.decimalComma, row)) return false;
        take(row);
        return true;
    };
    detail::forEachCsvRecord(
        text, loc.offset, loc.line, d.delimiter, src,
        [&](const detail::CsvRecord& r) {
            if (!header) {
                header = readHeader(r.cells, loc.unitsRow, r.line, src, o, d);
                if (d.kind == MeasuredData::Kind::Loops)
                    groups.reserve(rows);
                else
                    detail::reserveOnHugePages(d.table, rows);
                return true;
            }
            if (!unitsRowChecked) {
                unitsRowChecked = true;
                if (readUnitsRow(r, *header, o, d, src)) return true;
            }
            if (r.cells.size() != header->cells.size())
                throw InputError(src, r.line, 0, "",
                                 "ragged row: " + std::to_string(r.cells.size()) +
                                     " cells, the header has " +
                                     std::to_string(header->cells.size()));
            take(ImportRow{*header, r.cells, r.line, d.decimalComma, src}.values());
            return true;
        },
        plainRow);
    trimFill(d.table);
    if (header) readMotion(*header, d, src);
    const bool noRows = d.kind == MeasuredData::Kind::Table ? d.table.empty() : groups.empty();
    if (noRows) throw InputError(src, d.headerLine, 0, "", "no data rows after the header");
    d.mergedRows = groups.mergedRows();
    groups.analyseInto(d.loops);
    return d;
}

std::string mergedRowsNote(const MeasuredData& d) {
    if (d.mergedRows == 0) return "";
    return std::to_string(d.mergedRows) + (d.mergedRows == 1 ? " row" : " rows") +
           " with the time stamp of the row before merged into it (the mean)";
}

MeasuredData importMeasuredFile(const std::string& path, const ImportOptions& o) {
    return importMeasured(readTextFile(path, o.maxBytes), path, o);
}

namespace {
// Column `c`'s unit, its scale to `role`'s core unit and the motion it says, as `role`.
HeaderColumn readAs(ColumnRole role, const ColumnReading& r) {
    HeaderColumn h;
    h.role = role;
    h.unit = r.unit;
    h.scale = unitScale(role, r.unit);
    if (const UnitRow* row = findUnit(role, r.unit))
        h.motion = row->rotational ? MeasuredMotion::Rotational : MeasuredMotion::Translational;
    else
        h.motion = r.nameMotion;
    return h;
}
}  // namespace

HeaderColumn readHeaderCell(const std::string& cell) {
    const ColumnReading r = readColumn(cell, "");
    if (r.role) return readAs(*r.role, r);
    HeaderColumn h;
    h.unit = r.unit;
    return h;
}

HeaderRoles readHeaderRoles(const std::vector<std::string>& cells, const ColumnMapping& mapping,
                            const std::vector<ColumnRole>& needed, const std::string& src,
                            int line) {
    const RoleAssignment a = assignRoles(cells, {}, mapping);
    std::vector<std::string> keys;
    for (const std::string& c : cells) keys.push_back(detail::excerpt(c));
    checkAssignment(a, cells, keys, mapping, needed, src, line);
    HeaderRoles out;
    out.column = a.columnOf;
    for (ColumnRole role : kColumnRoles)
        if (const int c = a.column(role); c >= 0)
            out.read[static_cast<std::size_t>(role)] =
                readAs(role, a.readings[static_cast<std::size_t>(c)]);
    return out;
}

}  // namespace bushing::core
