#include "bushing/core/export/adams.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "bushing/core/design/inputs.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {

// Scales from design units (mm or deg; N or N*mm) to the export's model units. The length
// scale is held as design units per model unit (1000 mm per m is exact in binary, 0.001 m
// per mm is not: dividing by it would print 1e9 N/m^3 as 999999999.9999999).
struct Scales {
    double perModelLength;  // displacement: design units per model unit (1000, 180/pi or 1)
    double f;               // force or torque: model units per design unit
};

Scales scalesFor(Direction direction, UnitSystem u) {
    const double mmToModelLength = u == UnitSystem::MNS ? mmToM(1.0) : 1.0;
    if (isRotational(direction)) return {radToDeg(1.0), mmToModelLength};  // rad; N*mm or N*m
    return {u == UnitSystem::MNS ? 1000.0 : 1.0, 1.0};
}

// `p` with every dimensional constant divided by its scale (model units -> design units).
// Dimensionless constants (alpha, the band, the branch count) stay.
ModelParameters toDesignUnits(ModelParameters p, const Scales& s) {
    const double n = s.perModelLength;
    const double k = s.f * n, c3 = s.f * n * n * n;
    ElasticParameters& e = p.elastic;
    e.kNPerMm /= k;
    e.x1Mm *= n;
    e.x2Mm *= n;
    e.c1NPerMm3 /= c3;
    e.c2NPerMm3 /= c3;
    e.kmaxNPerMm /= k;
    p.friction.ffmaxN /= s.f;
    p.friction.x2Mm *= n;
    p.viscousLaw.bNsAlphaPerMm /= k;
    for (MaxwellBranch& b : p.viscous.branches) {
        b.kNPerMm /= k;
        b.cNsPerMm /= k;
    }
    p.viscous.cvNsPerMm /= k;
    p.springPot.bNsAlphaPerMm /= k;
    p.hydro.kBulgeNPerMm /= k;
    p.hydro.massNs2PerMm /= k;
    p.hydro.dampingNsPerMm /= k;
    return p;
}

// Fortran-readable shortest round-trip form: digits, '.', 'E'.
std::string fortranNumber(double v) {
    if (!std::isfinite(v))
        throw InputError("", 0, 0, "",
                         "a model constant is not a finite number: the design cannot be exported "
                         "(check its inputs)");
    std::string s = formatNumber(v);
    for (char& c : s)
        if (c == 'e') c = 'E';
    return s;
}

// Comment lines ("! text"), word-wrapped to at most 80 characters.
std::string commentBlock(const std::string& text) {
    std::string out, line = "!";
    std::istringstream words(text);
    std::string w;
    while (words >> w) {
        if (w.size() > 76) w = w.substr(0, 73) + "...";
        if (line.size() + 1 + w.size() > 80) {
            out += line + "\n";
            line = "!  ";
        }
        line += (line.size() > 1 && line != "!  " ? " " : (line == "!" ? " " : "")) + w;
    }
    return out + line + "\n";
}

const char* kCurveNames[] = {"FX", "FY", "FZ", "TX", "TY", "TZ"};

std::string calibrationErrors(const Design& d) {
    std::string msg;
    for (const auto& [dir, r] : modelledDirections(d)) {
        const CalibrationResult c = calibrate(r);
        for (const auto& i : c.issues)
            if (i.severity == Severity::Error)
                msg += (msg.empty() ? "" : "; ") + std::string("directions.") + directionName(dir) +
                       ": " + formatIssue(i);
    }
    return msg;
}

}  // namespace

std::string utcTimestampNow() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

std::optional<UnitSystem> unitSystemFromName(const std::string& s) {
    if (s == "mm-N-s") return UnitSystem::MmNS;
    if (s == "m-N-s") return UnitSystem::MNS;
    return std::nullopt;
}
std::string unitSystemName(UnitSystem u) {
    return u == UnitSystem::MNS ? "m-N-s" : "mm-N-s";
}

std::vector<double> encodeParList(const ModelParameters& p, Routine routine, Direction direction,
                                  UnitSystem units, BushingType type) {
    const Scales s = scalesFor(direction, units);
    const double n = s.perModelLength;
    const double k = s.f * n, c3 = s.f * n * n * n;
    const double directionCode = static_cast<double>(directionIndex(direction) + 1);
    const double head[] = {static_cast<double>(kParListVersion), 0.0, 0.0, directionCode,
                           static_cast<double>(static_cast<int>(units))};
    if (type == BushingType::Linear)
        return {
            head[0], 2.0, 0.0, head[3], head[4], p.elastic.kNPerMm * k, p.viscous.cvNsPerMm * k};
    if (type == BushingType::Hydro)
        return {head[0],
                3.0,
                0.0,
                head[3],
                head[4],
                p.elastic.kNPerMm * k,
                p.hydro.kBulgeNPerMm * k,
                p.hydro.massNs2PerMm * k,
                p.hydro.dampingNsPerMm * k};
    const double routineCode = static_cast<double>(static_cast<int>(routine) + 1);
    return {static_cast<double>(kParListVersion),
            1.0,
            routineCode,
            directionCode,
            static_cast<double>(static_cast<int>(units)),
            p.elastic.kNPerMm * k,
            p.elastic.x1Mm / n,
            p.elastic.x2Mm / n,
            p.elastic.c1NPerMm3 * c3,
            p.elastic.c2NPerMm3 * c3,
            p.elastic.kmaxNPerMm * k,
            p.friction.ffmaxN * s.f,
            p.friction.x2Mm / n,
            p.viscousLaw.alpha,
            p.viscousLaw.bNsAlphaPerMm * k,
            p.realization.fLowHz,
            p.realization.fHighHz,
            p.realization.anchorHz,
            static_cast<double>(p.realization.branchCount),
            p.realization.tauMargin};
}

ParList decodeParList(const double* par, int npar) {
    auto fail = [](int index, const std::string& msg) -> void {
        throw InputError("", 0, 0, "USER(" + std::to_string(index) + ")", msg);
    };
    if (npar < 5)
        fail(0, "expected " + std::to_string(kParListLength) +
                    " constants (layout version 1), got " + std::to_string(npar));
    for (int i = 0; i < npar; ++i)
        if (!std::isfinite(par[i])) fail(i + 1, "not a finite number");
    // magnitudes the model evaluates without overflow (tangents such as Ffmax/x2, cubic
    // terms over the travel, relaxation times from the band): 0 or 1e-30 .. 1e30
    for (int i = 0; i < npar; ++i)
        if (par[i] != 0.0 && !(std::abs(par[i]) >= 1e-30 && std::abs(par[i]) <= 1e30))
            fail(i + 1, "magnitude outside 1e-30 .. 1e30");
    const int model = par[1] == 2.0 ? 2 : par[1] == 3.0 ? 3 : 1;
    const int expected = model == 2   ? kParListLengthLinear
                         : model == 3 ? kParListLengthHydro
                                      : kParListLength;
    if (npar != expected)
        fail(0, "expected " + std::to_string(expected) + " constants for model code " +
                    std::to_string(model) + " (layout version 1), got " + std::to_string(npar));
    auto integer = [&](int i, int lo, int hi) {
        const double v = par[i - 1];
        if (v != std::floor(v) || v < lo || v > hi)
            fail(i, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
        return static_cast<int>(v);
    };
    if (integer(1, 1, 1000) != kParListVersion)
        fail(1, "layout version " + fortranNumber(par[0]) +
                    " is not readable by this library (it reads 1)");
    integer(2, 1, 3);
    ParList out;
    out.direction = kAllDirections[static_cast<std::size_t>(integer(4, 1, 6) - 1)];
    out.units = static_cast<UnitSystem>(integer(5, 1, 2));
    auto positive = [&](int i) {
        if (!(par[i - 1] > 0.0)) fail(i, "must be positive");
        return par[i - 1];
    };
    auto nonNegative = [&](int i) {
        if (par[i - 1] < 0.0) fail(i, "must not be negative");
        return par[i - 1];
    };
    ModelParameters& p = out.modelUnits.values;
    if (model != 1) {
        integer(3, 0, 0);
        const double ks = positive(6);
        p.elastic = {ks, 0.0, 1.0, 0.0, 0.0, ks};
        p.friction = {0.0, 1.0};
        if (model == 2) {
            out.type = BushingType::Linear;
            p.viscous.cvNsPerMm = nonNegative(7);
            p.viscousLaw = {1.0, p.viscous.cvNsPerMm};
        } else {
            out.type = BushingType::Hydro;
            p.hydro = {positive(7), positive(8), positive(9)};
            // the exact step's matrix exponential is accurate to track resonances of about
            // 1e7 Hz (NaN from 1e8 Hz on): refuse a track mass that puts it beyond 1 MHz
            if (!(std::sqrt(p.hydro.kBulgeNPerMm / p.hydro.massNs2PerMm) <= hzToRadPerS(1e6)))
                fail(8, "track mass too small: the track would resonate above 1 MHz");
            p.viscousLaw = {1.0, 0.0};
        }
        return out;
    }
    out.routine = static_cast<Routine>(integer(3, 1, 6) - 1);
    p.elastic = {positive(6),    nonNegative(7),  positive(8),
                 nonNegative(9), nonNegative(10), positive(11)};
    if (!(p.elastic.x1Mm < p.elastic.x2Mm)) fail(7, "x1 must be below x2");
    if (p.elastic.kmaxNPerMm < p.elastic.kNPerMm) fail(11, "Kmax must not be below K");
    p.friction = {positive(12), positive(13)};
    p.viscousLaw = {positive(14), nonNegative(15)};
    if (p.viscousLaw.alpha > 1.0) fail(14, "alpha must not exceed 1");
    p.realization.fLowHz = positive(16);
    p.realization.fHighHz = positive(17);
    p.realization.anchorHz = positive(18);
    if (!(p.realization.fLowHz < p.realization.anchorHz &&
          p.realization.anchorHz < p.realization.fHighHz))
        fail(18, "band must satisfy low < anchor < high");
    const InputRange& branches = findInput("viscous.branches")->range;  // the design's range
    p.realization.branchCount =
        integer(19, static_cast<int>(branches.min), static_cast<int>(branches.max));
    p.realization.tauMargin = positive(20);
    if (out.routine == Routine::VariableFrequency) {
        p.variableFrequency = true;
        p.vfInitialFrequencyHz = p.realization.anchorHz;
    } else {
        // the fractional Kelvin-Voigt routine's spring-pot is realised as the same Maxwell
        // network in the solver (Grunwald-Letnikov needs uniform steps)
        p.viscous = realizeFractionalLaw(p.viscousLaw, p.realization);
    }
    return out;
}

ModelParameters designUnitParameters(const ParList& p) {
    return toDesignUnits(p.modelUnits.values, scalesFor(p.direction, p.units));
}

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
        const std::vector<double> par =
            encodeParList(cal.parameters, r.routine, direction, o.units, r.type);
        if (o.parListInArray) {
            // a value list: a break leaves the line without its comma, the next line's
            // leading comma separates the values (the ARRAY statement's NUMBERS=r1[,r2,...])
            out << "ARRAY/" << id << ", IC, SIZE = " << par.size() << "\n";
            std::string line = ", NUMBERS = ";
            for (std::size_t i = 0; i < par.size(); ++i) {
                const std::string tok = fortranNumber(par[i]);
                if (line.size() + 2 + tok.size() > 80) {
                    out << line << "\n";
                    line = ", " + tok;
                } else {
                    line += (line.back() == ' ' ? "" : ", ") + tok;
                }
            }
            out << line << "\nFIELD/" << id << "\n, I = " << o.iMarker << "\n, J = " << o.jMarker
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

namespace {

// ---- reading .adm fragments: lines to tokens, tokens to statements ----

// A token of an .adm fragment: a run of text (a name, a number, "lib::Routine") or one
// punctuation character.
struct AdmToken {
    enum class Kind { Text, Slash, Comma, Equals, Open, Close, Backslash } kind;
    std::string text;
    int line = 0, column = 0;  // 1-based, where the token starts
    bool startsLine = false;   // the first token of its line
};

constexpr std::size_t kMaxAdmLineLength = 80;  // Adams reads no more of a line

std::optional<AdmToken::Kind> punctuation(char c) {
    using K = AdmToken::Kind;
    switch (c) {
        case '/':
            return K::Slash;
        case ',':
            return K::Comma;
        case '=':
            return K::Equals;
        case '(':
            return K::Open;
        case ')':
            return K::Close;
        case '\\':
            return K::Backslash;
        default:
            return std::nullopt;
    }
}

// Tokens of the whole text: lines of at most 80 characters (CR LF accepted), blanks
// between tokens, '!' starting a comment to the end of its line. With `title`, line 1 is a
// dataset's title: checked for length, not read as tokens.
std::vector<AdmToken> tokeniseAdm(const std::string& text, const std::string& src,
                                  bool title = false) {
    std::vector<AdmToken> out;
    std::istringstream in(text);
    std::string raw;
    int lineNo = 0;
    while (std::getline(in, raw)) {
        ++lineNo;
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        if (raw.size() > kMaxAdmLineLength)
            throw InputError(src, lineNo, static_cast<int>(kMaxAdmLineLength) + 1, "",
                             "line longer than 80 characters");
        if (title && lineNo == 1) continue;
        const auto blank = [](char c) { return c == ' ' || c == '\t'; };
        bool first = true;
        std::size_t i = 0;
        while (i < raw.size() && raw[i] != '!') {
            if (blank(raw[i])) {
                ++i;
                continue;
            }
            AdmToken t{AdmToken::Kind::Text, "", lineNo, static_cast<int>(i) + 1, first};
            if (const auto k = punctuation(raw[i])) {
                t.kind = *k;
                t.text = std::string(1, raw[i++]);
            } else {
                const std::size_t start = i;
                while (i < raw.size() && !blank(raw[i]) && raw[i] != '!' && !punctuation(raw[i]))
                    ++i;
                t.text = raw.substr(start, i - start);
            }
            out.push_back(std::move(t));
            first = false;
        }
    }
    return out;
}

using AdmTokens = std::vector<AdmToken>;
using TokenIt = AdmTokens::const_iterator;

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// The text of tokens [b, e): adjacent runs of text separated by one blank, punctuation
// without blanks ("USER(1,2,3)"); backslashes left out.
std::string joined(TokenIt b, TokenIt e) {
    std::string s;
    bool lastText = false;
    for (; b != e; ++b) {
        if (b->kind == AdmToken::Kind::Backslash) continue;
        const bool text = b->kind == AdmToken::Kind::Text;
        if (text && lastText) s += ' ';
        s += b->text;
        lastText = text;
    }
    return s;
}

// The statements' tokens: a statement starts on a line whose first token is not a comma;
// a line starting with a comma continues the statement before it.
std::vector<AdmTokens> statementTokens(const AdmTokens& tokens, const std::string& src) {
    std::vector<AdmTokens> out;
    for (const AdmToken& t : tokens) {
        if (t.startsLine && t.kind != AdmToken::Kind::Comma) out.emplace_back();
        if (out.empty())
            throw InputError(src, t.line, t.column, "", "continuation line without a statement");
        out.back().push_back(t);
    }
    return out;
}

// A Fortran real ("1.5", "2.5D+0", "3E-2"); nullopt if the text is not one.
std::optional<double> fortranReal(std::string s) {
    for (char& c : s)
        if (c == 'D' || c == 'd') c = 'E';  // Fortran double exponent
    double x = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(x))
        return std::nullopt;
    return x;
}

// FUNCTION = USER(r1, ..., rN): the constants of `value` (the tokens after '='), at most
// kMaxUserConstants. `at` locates errors when the value is empty.
std::vector<double> userConstants(TokenIt b, TokenIt e, const AdmToken& at,
                                  const std::string& src) {
    using K = AdmToken::Kind;
    // the expression rule: a continuation line's leading comma inside USER(...) only marks
    // the continuation, the constants are separated by the commas that end the lines
    std::vector<AdmToken> v;
    for (; b != e; ++b)
        if (b->kind != K::Backslash && !(b->startsLine && b->kind == K::Comma)) v.push_back(*b);
    if (v.size() < 3 || v[0].kind != K::Text || upper(v[0].text) != "USER" ||
        v[1].kind != K::Open || v.back().kind != K::Close)
        throw InputError(src, v.empty() ? at.line : v[0].line, v.empty() ? at.column : v[0].column,
                         "FUNCTION", "expected USER(r1, ..., rN)");
    std::vector<double> out;
    auto element = v.cbegin() + 2;
    const auto end = v.cend() - 1;  // the closing parenthesis
    for (;;) {
        const auto comma =
            std::find_if(element, end, [](const AdmToken& t) { return t.kind == K::Comma; });
        const std::optional<double> x = fortranReal(joined(element, comma));
        if (!x) {
            const AdmToken& where = element != comma ? *element : *(element - 1);
            throw InputError(src, where.line, where.column, "FUNCTION",
                             "USER constant " + std::to_string(out.size() + 1) +
                                 " is not a number: '" + joined(element, comma) + "'");
        }
        out.push_back(*x);
        if (comma == end) break;
        element = comma + 1;
    }
    if (out.size() > static_cast<std::size_t>(kMaxUserConstants))
        throw InputError(src, v[0].line, v[0].column, "FUNCTION",
                         "more than 30 constants in USER()");
    return out;
}

// Dataset statements that take no id (NAME/ then the arguments).
constexpr const char* kStatementsWithoutId[] = {
    "ACCGRAV", "DEBUG",  "EQUILIBRIUM", "IC",      "INTEGRATOR", "KINEMATICS",
    "LSOLVER", "OUTPUT", "PREFERENCES", "RESULTS", "UNITS"};

// An argument whose value is a function expression (FUNCTION, F1 .. F8 of a REQUEST):
// it must be the last argument or be followed by a backslash.
bool expressionArgument(const std::string& key) {
    return key == "FUNCTION" ||
           (key.size() == 2 && key[0] == 'F' && key[1] >= '1' && key[1] <= '8');
}

// NAME/id, then arguments KEY = value separated by commas outside parentheses. `dataset`
// adds what a whole dataset holds: END, statements without id, expression arguments.
AdmStatement readStatement(const AdmTokens& toks, const std::string& src, bool dataset) {
    using K = AdmToken::Kind;
    AdmStatement st;
    st.line = toks.front().line;
    const auto slash = std::find_if(toks.begin(), toks.end(),
                                    [](const AdmToken& t) { return t.kind == K::Slash; });
    if (dataset && toks.front().kind == K::Text && upper(toks.front().text) == "END" &&
        (toks.size() == 1 || toks[1].kind == K::Comma)) {
        if (toks.size() > 1)
            throw InputError(src, toks[1].line, toks[1].column, "END",
                             "END takes no arguments (a continuation line after END)");
        st.name = "END";
        return st;
    }
    if (slash == toks.end())
        throw InputError(src, st.line, toks.front().column, "", "statement without NAME/id");
    st.name = upper(joined(toks.begin(), slash));
    // a statement name is a word: "/1" or "FI>LD/1" is not a statement
    const bool word = !st.name.empty() && std::isalpha(static_cast<unsigned char>(st.name[0])) &&
                      std::all_of(st.name.begin(), st.name.end(), [](char c) {
                          return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                      });
    if (!word)
        throw InputError(src, st.line, toks.front().column, "",
                         "statement name '" + st.name + "' is not a word (expected NAME/id)");
    auto it = slash + 1;
    const bool withoutId =
        dataset && std::any_of(std::begin(kStatementsWithoutId), std::end(kStatementsWithoutId),
                               [&](const char* n) { return st.name == n; });
    const std::string idText = it != toks.end() && it->kind == K::Text ? it->text : "";
    const auto r = std::from_chars(idText.data(), idText.data() + idText.size(), st.id);
    if (withoutId) {
        st.id = 0;
    } else {
        if (idText.empty() || r.ec != std::errc() || r.ptr != idText.data() + idText.size() ||
            st.id <= 0)
            throw InputError(src, slash->line, slash->column + 1, st.name,
                             "identifier '" + idText + "' is not a positive integer");
        ++it;
    }
    std::string lastKey;  // the argument a value list (QP = 0, 0, 0) continues
    while (it != toks.end()) {
        // one argument: up to the next comma outside parentheses
        auto end = it;
        int depth = 0;
        bool backslash = false;
        for (; end != toks.end() && !(depth == 0 && end->kind == K::Comma); ++end) {
            if (end->kind == K::Open) ++depth;
            if (end->kind == K::Close) --depth;
            if (end->kind == K::Backslash) backslash = true;
        }
        const bool empty =
            std::all_of(it, end, [](const AdmToken& t) { return t.kind == K::Backslash; });
        if (!empty) {
            const auto eq =
                std::find_if(it, end, [](const AdmToken& t) { return t.kind == K::Equals; });
            const std::string key = upper(joined(it, eq));
            const std::string value = eq == end ? "" : joined(eq + 1, end);
            // a number (or an angle in degrees, 90D) after KEY = v1 is the list's next value
            auto listValue = [](std::string v) {
                if (!v.empty() && (v.back() == 'D' || v.back() == 'd')) v.pop_back();
                return fortranReal(v).has_value();
            };
            if (eq == end && !lastKey.empty() && listValue(key)) {
                st.arguments[lastKey] += "," + joined(it, end);
                it = end == toks.end() ? end : end + 1;
                continue;
            }
            lastKey = eq == end ? "" : key;
            if (st.arguments.count(key))
                throw InputError(
                    src, it->line, it->column, key,
                    "argument given twice in " + st.name + "/" + std::to_string(st.id));
            st.arguments[key] = value;
            const bool user = upper(value).rfind("USER(", 0) == 0;
            if (key == "FUNCTION" && (user || !dataset)) {
                st.userConstants = userConstants(eq == end ? end : eq + 1, end, *it, src);
                // FUNCTION = USER(...) must be the last argument or be followed by a backslash
                if (end != toks.end() && !backslash)
                    throw InputError(
                        src, it->line, it->column, "FUNCTION",
                        "USER(...) must be the last argument or be followed by a backslash");
            } else if (dataset && expressionArgument(key)) {
                if (value.empty())
                    throw InputError(src, it->line, it->column, key, "expression missing");
                if (end != toks.end() && !backslash)
                    throw InputError(src, it->line, it->column, key,
                                     "an expression must be the last argument or be followed "
                                     "by a backslash");
            }
        }
        it = end == toks.end() ? end : end + 1;
    }
    return st;
}

}  // namespace

std::vector<AdmStatement> parseAdm(const std::string& text, const std::string& src) {
    std::vector<AdmStatement> out;
    for (const AdmTokens& statement : statementTokens(tokeniseAdm(text, src), src))
        out.push_back(readStatement(statement, src, false));
    return out;
}

AdmDataset parseAdmDataset(const std::string& text, const std::string& src) {
    AdmDataset out;
    out.title = text.substr(0, text.find('\n'));
    if (!out.title.empty() && out.title.back() == '\r') out.title.pop_back();
    std::map<std::pair<std::string, int>, int> seen;  // NAME/id -> line
    for (const AdmTokens& statement : statementTokens(tokeniseAdm(text, src, true), src)) {
        if (!out.statements.empty() && out.statements.back().name == "END")
            throw InputError(src, statement.front().line, statement.front().column, "",
                             "statement after END (END ends the dataset)");
        AdmStatement st = readStatement(statement, src, true);
        if (st.id > 0) {
            const auto [at, fresh] = seen.emplace(std::make_pair(st.name, st.id), st.line);
            if (!fresh)
                throw InputError(src, st.line, statement.front().column, st.name,
                                 st.name + "/" + std::to_string(st.id) +
                                     " defined twice (first on line " + std::to_string(at->second) +
                                     ")");
        }
        out.statements.push_back(std::move(st));
    }
    if (out.statements.empty() || out.statements.back().name != "END")
        throw InputError(src, 0, 0, "", "no END statement: the dataset is incomplete");
    return out;
}

namespace {

// Text inside a TeimOrbit '...' string: a quote would end the string early and a line
// break would end the line, so ' becomes ` and control characters become blanks.
std::string busQuotedText(std::string s) {
    for (char& c : s) {
        if (c == '\'') c = '`';
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    }
    return s;
}

}  // namespace

std::string exportBusFile(const Design& d, const BusExportOptions& o) {
    if (const std::string errs = calibrationErrors(d); !errs.empty())
        throw InputError("", 0, 0, "", "the design has errors, export refused: " + errs);
    const int points = std::max(3, o.points | 1);
    std::ostringstream out;
    const std::string stamp = o.timestamp.empty() ? utcTimestampNow() : o.timestamp;
    out << "$---------------------------------------------------------------------MDI_HEADER\n"
        << "[MDI_HEADER]\n FILE_TYPE     =  'bus'\n FILE_VERSION  =  2.0\n FILE_FORMAT   =  "
           "'ASCII'\n"
        << "(COMMENTS)\n{comment_string}\n'" << busQuotedText(d.name) << "'\n"
        << "'Bushing Designer " << BUSHING_VERSION << ", exported " << stamp << "'\n"
        << "$ Static curves: elastic element plus friction backbone (virgin curve from 0).\n"
        << "$ Damping: equivalent linear c = Im K*(w_cal, x0) / w_cal of the dynamic calibration "
           "point.\n"
        << "$--------------------------------------------------------------------------UNITS\n"
        << "[UNITS]\n LENGTH = 'mm'\n FORCE  = 'newton'\n ANGLE  = 'degrees'\n MASS   = 'kg'\n "
           "TIME   = 'second'\n";
    struct Dir {
        bool modelled = false;
        ModelParameters p;
        double damping = 0.0;
        double travel = 0.0;
    };
    Dir dirs[6];
    for (const auto& [direction, r] : modelledDirections(d)) {
        const int i = directionIndex(direction);
        const CalibrationResult c = calibrate(r);
        Dir& dd = dirs[i];
        dd.modelled = true;
        dd.p = c.parameters;
        const Model m(c.parameters);
        // equivalent linear damping at the design's characteristic point: f_cal and x0
        // (rubber), the loss-angle peak (hydro); a linear bushing's own c
        const double f = r.type == BushingType::Hydro    ? r.hydro.peakFrequencyHz
                         : r.type == BushingType::Linear ? 1.0
                                                         : r.calibration.frequencyHz;
        const double w = hzToRadPerS(f);
        dd.damping = r.type == BushingType::Linear
                         ? r.linear.dampingNsPerMm()
                         : m.equivalentStiffnessNPerMm(w, r.calibration.amplitudeMm).imag() / w;
        const bool rot = isRotational(direction);
        const double asked = rot ? o.travelDeg : o.travelMm;
        dd.travel = asked > 0.0 ? asked
                                : std::max(staticCurveRangeMm(r),
                                           rot ? kBusDefaultTravelDeg : kBusDefaultTravelMm);
    }
    // an unmodelled direction is no free degree of freedom: a stiff linear default of
    // kBusUnmodelledStiffnessFactor x the stiffest modelled tangent of its kind (Kmax),
    // or the fixed default where no direction of its kind is modelled
    double stiffest[2] = {0.0, 0.0};  // translational N/mm, rotational N*mm/deg
    for (int i = 0; i < 6; ++i)
        if (dirs[i].modelled)
            stiffest[i < 3 ? 0 : 1] =
                std::max(stiffest[i < 3 ? 0 : 1], dirs[i].p.elastic.kmaxNPerMm);
    const double stiffDefault[2] = {stiffest[0] > 0.0 ? kBusUnmodelledStiffnessFactor * stiffest[0]
                                                      : kBusUnmodelledStiffnessNPerMm,
                                    stiffest[1] > 0.0 ? kBusUnmodelledStiffnessFactor * stiffest[1]
                                                      : kBusUnmodelledStiffnessNmmPerDeg};
    out << "$------------------------------------------------------------------------DAMPING\n["
           "DAMPING]\n";
    for (int i = 0; i < 6; ++i) {
        out << " " << kCurveNames[i] << "_DAMPING = " << fortranNumber(dirs[i].damping);
        if (!dirs[i].modelled) out << "   $ not modelled";
        out << "\n";
    }
    for (int i = 0; i < 6; ++i) {
        const std::string n = kCurveNames[i];
        out << "$" << std::string(std::max<std::size_t>(1, 79 - (n.size() + 6)), '-') << n
            << "_CURVE\n[" << n << "_CURVE]\n";
        const bool rot = isRotational(kAllDirections[static_cast<std::size_t>(i)]);
        const std::string xcol = rot ? std::string("a") + static_cast<char>('x' + (i - 3))
                                     : std::string(1, static_cast<char>('x' + i));
        out << " { " << xcol << "  " << static_cast<char>(std::tolower(n[0]))
            << static_cast<char>(std::tolower(n[1])) << " }\n";
        if (!dirs[i].modelled) {
            const double k = stiffDefault[rot ? 1 : 0];
            const double travel = rot ? (o.travelDeg > 0.0 ? o.travelDeg : kBusDefaultTravelDeg)
                                      : (o.travelMm > 0.0 ? o.travelMm : kBusDefaultTravelMm);
            out << "$ WARNING: direction " << kDirectionNames[i]
                << " is not modelled: stiff linear default k = " << fortranNumber(k)
                << (rot ? " N*mm/deg" : " N/mm") << " ("
                << fortranNumber(kBusUnmodelledStiffnessFactor) << " x the stiffest modelled "
                << (rot ? "rotational" : "translational") << " Kmax, or "
                << fortranNumber(rot ? kBusUnmodelledStiffnessNmmPerDeg
                                     : kBusUnmodelledStiffnessNPerMm)
                << " if none), no damping\n";
            for (double x : {-1.0, 0.0, 1.0})
                out << " " << fortranNumber(x * travel) << "  "
                    << fortranNumber(x == 0.0 ? 0.0 : k * x * travel) << "\n";
            continue;
        }
        const std::vector<double> xs = linSpace(-dirs[i].travel, dirs[i].travel, points);
        const std::vector<double> fs = staticBackboneForceN(dirs[i].p, xs);
        for (std::size_t k = 0; k < xs.size(); ++k)
            out << " " << fortranNumber(xs[k]) << "  " << fortranNumber(fs[k] == 0.0 ? 0.0 : fs[k])
                << "\n";
    }
    return out.str();
}

namespace {

// The driven direction's kind and axis: the joint, its MOTION keyword, the Euler angles
// (body 3-1-3, REULER) that turn the joint markers' z-axis onto the direction, the
// REQUEST's deflection function and the FIELD function's force component.
struct RigAxis {
    const char* joint;       // JOINT/ type
    const char* motion;      // MOTION on a joint: TRANSLATION or ROTATION
    const char* reuler;      // z-axis along x, y or z ("" for z: the markers' own z)
    const char* deflection;  // DX, DY, DZ or AX, AY, AZ
    int forceComponent;      // FIELD(id, 0, comp, rm): 2..4 force, 6..8 torque
};
RigAxis rigAxis(Direction d) {
    const int i = directionIndex(d) % 3;
    // Rz(psi) Rx(theta) e_z: (90, 90) -> +x, (180, 90) -> +y
    const char* reuler[] = {"90D, 90D, 0D", "180D, 90D, 0D", ""};
    const char* deflection[2][3] = {{"DX", "DY", "DZ"}, {"AX", "AY", "AZ"}};
    const bool rot = isRotational(d);
    return {rot ? "REVOLUTE" : "TRANSLATIONAL", rot ? "ROTATION" : "TRANSLATION", reuler[i],
            deflection[rot ? 1 : 0][i], (rot ? 6 : 2) + i};
}

// The design of a modelled direction (its own inputs or those it is the same as) and its
// position among modelledDirections (the FIELD ids count in that order).
DirectionDesign modelledDirection(const Design& d, Direction direction, int* index) {
    const auto all = modelledDirections(d);
    for (std::size_t k = 0; k < all.size(); ++k)
        if (all[k].first == direction) {
            if (index) *index = static_cast<int>(k);
            return all[k].second;
        }
    std::string names;
    for (const auto& [dir, r] : all)
        names += (names.empty() ? "" : ", ") + std::string(directionName(dir));
    throw InputError("", 0, 0, "direction",
                     std::string("'") + directionName(direction) +
                         "' is not modelled in this design (modelled: " + names + ")");
}

// The model the solver library runs for a direction: the par-list as it decodes it, in
// the design's units (mm or deg).
Model solverModel(const DirectionDesign& r, Direction direction) {
    const std::vector<double> par =
        encodeParList(calibrate(r).parameters, r.routine, direction, UnitSystem::MmNS, r.type);
    return Model(designUnitParameters(decodeParList(par.data(), static_cast<int>(par.size()))));
}

std::string rigTitle(const Design& d, const RigExportOptions& o) {
    std::string name = d.name;
    for (char& c : name)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    std::string t = "Bushing Designer rig: " + name + ", " + directionName(o.direction) + " " +
                    formatNumber(o.amplitudeMm) + (isRotational(o.direction) ? " deg" : " mm") +
                    " at " + formatNumber(o.frequencyHz) + " Hz";
    return t.size() > 80 ? t.substr(0, 77) + "..." : t;
}

}  // namespace

int rigSteadyCycles(const Design& d, Direction direction, double amplitudeMm, double frequencyHz) {
    if (!(amplitudeMm > 0.0) || !std::isfinite(amplitudeMm))
        throw InputError("", 0, 0, "amplitude", "must be a positive number");
    if (!(frequencyHz > 0.0) || !std::isfinite(frequencyHz))
        throw InputError("", 0, 0, "frequency", "must be a positive number");
    const Model m = solverModel(modelledDirection(d, direction, nullptr), direction);
    const LoopResult steady = simulateSteadyLoop(m, amplitudeMm, frequencyHz, kRigStepsPerCycle);
    const std::size_t n = steady.timeS.size() - 1;  // samples a cycle
    const double tolerance = kRigSteadyTolerance * steady.peakForceN;
    const double w = hzToRadPerS(frequencyHz);
    ModelState s = m.initialState(0.0, 0.0);
    for (int cycle = 1; cycle <= kRigMaxCycles; ++cycle) {
        double worst = 0.0;
        for (std::size_t k = 1; k <= n; ++k) {
            const double t = (cycle - 1) / frequencyHz + steady.timeS[k];
            const double f = m.step(s, t, steady.displacementMm[k],
                                    amplitudeMm * w * std::cos(w * steady.timeS[k]));
            worst = std::max(worst, std::abs(f - steady.forceN[k]));
        }
        if (worst <= tolerance) return cycle + 1;
    }
    return kRigMaxCycles + 1;
}

AdamsRig exportAdamsRig(const Design& d, const RigExportOptions& o) {
    const FieldExportOptions& f = o.field;
    int index = 0;
    modelledDirection(d, o.direction, &index);
    if (!(o.amplitudeMm > 0.0) || !std::isfinite(o.amplitudeMm))
        throw InputError("", 0, 0, "amplitude", "must be a positive number");
    if (!(o.frequencyHz > 0.0) || !std::isfinite(o.frequencyHz))
        throw InputError("", 0, 0, "frequency", "must be a positive number");
    if (f.iMarker == f.jMarker || f.iMarker <= 0 || f.jMarker <= 0)
        throw InputError("", 0, 0, "markers", "I and J must be two different positive marker ids");
    const std::string& base = o.baseName;
    if (base.empty() || base.size() > 60 || base.find_first_of("/\\ \t!;,&") != std::string::npos)
        throw InputError("", 0, 0, "out",
                         "the rig's base name '" + base +
                             "' must be a file name of at most 60 characters without blanks, "
                             "'/', '\\', '!', ';', ',' or '&' (the .acf names it in FILE/MODEL)");
    const std::string fieldText = exportFieldStatements(d, f);  // refuses a design with errors
    AdamsRig rig;
    rig.cycles =
        o.cycles > 0 ? o.cycles : rigSteadyCycles(d, o.direction, o.amplitudeMm, o.frequencyHz);
    const RigAxis axis = rigAxis(o.direction);
    const bool rot = isRotational(o.direction);
    const bool metres = f.units == UnitSystem::MNS;
    const int drivenField = f.fieldId + index;
    const int base0 = std::max(f.iMarker, f.jMarker);
    const int cm = base0 + 1, jointI = base0 + 2, jointJ = base0 + 3;
    const std::string I = std::to_string(f.iMarker), J = std::to_string(f.jMarker);
    // amplitude in the dataset's units: mm or m (design mm per model unit, exact), or deg
    // through DTOR for rotations
    const std::string amplitude =
        rot ? fortranNumber(o.amplitudeMm) + "*DTOR"
            : fortranNumber(metres ? o.amplitudeMm / 1000.0 : o.amplitudeMm);
    const std::string length = metres ? "m" : "mm";
    const std::string xUnit = rot ? "deg" : length;
    const std::string fUnit = rot ? (metres ? "N*m" : "N*mm") : "N";

    std::ostringstream a;
    a << rigTitle(d, o) << "\n";
    a << commentBlock("Single-bushing test rig written by Bushing Designer " +
                      std::string(BUSHING_VERSION) +
                      ": ground (PART/1) holds the bushing's J marker " + J +
                      ", the moving PART/2 its I marker " + I + "; JOINT/1 (" + axis.joint +
                      ") leaves only the " + directionName(o.direction) +
                      " freedom and MOTION/1 drives it as " + formatNumber(o.amplitudeMm) + " " +
                      (rot ? "deg" : "mm") + " * sin(2 pi " + formatNumber(o.frequencyHz) +
                      " Hz t) from rest. Run " + base + ".acf (" + std::to_string(rig.cycles) +
                      " cycles, the last one the steady loop) with the user library of ROUTINE " +
                      f.library + "::" + f.routine + " (docs/guide.md section 5).");
    a << commentBlock("REQUEST/3: F2 deflection [" + xUnit + "], F3 bushing force [" + fUnit +
                      "] (the force that deforms the bushing, as the designer's loop), " +
                      directionName(o.direction) + " in the axes of marker " + J + ".");
    a << "!\nUNITS/\n, FORCE = NEWTON\n, MASS = KILOGRAM\n, LENGTH = "
      << (metres ? "METER" : "MILLIMETER") << "\n, TIME = SECOND\n!\n";
    a << "PART/1, GROUND\nMARKER/" << J << ", PART = 1\nMARKER/" << jointJ << ", PART = 1";
    if (*axis.reuler) a << "\n, REULER = " << axis.reuler;
    a << "\n!\n";
    // mass and inertia only make the part valid: the motion prescribes it (no gravity)
    a << "PART/2, MASS = 1, CM = " << cm << ", IP = 1, 1, 1\nMARKER/" << I << ", PART = 2\nMARKER/"
      << cm << ", PART = 2\nMARKER/" << jointI << ", PART = 2";
    if (*axis.reuler) a << "\n, REULER = " << axis.reuler;
    a << "\n!\n";
    a << "JOINT/1, " << axis.joint << "\n, I = " << jointI << ", J = " << jointJ << "\n";
    a << "MOTION/1, JOINT = 1, " << axis.motion << "\n, FUNCTION = " << amplitude << "*SIN(2*PI*"
      << fortranNumber(o.frequencyHz) << "*TIME)\n!\n";
    a << fieldText << "!\n";
    a << "REQUEST/1, DISPLACEMENT, I = " << I << ", J = " << J << ", RM = " << J << "\n";
    a << "REQUEST/2, FORCE, I = " << I << ", J = " << J << ", RM = " << J << "\n";
    a << "REQUEST/3\n, F2 = " << (rot ? "RTOD*" : "") << axis.deflection << "(" << I << "," << J
      << (rot ? "" : "," + J) << ")\\\n, F3 = -FIELD(" << drivenField << ",0,"
      << axis.forceComponent << "," << J << ")\n";
    a << "OUTPUT/\n, REQSAVE\nEND\n";
    rig.adm = a.str();

    const double period = 1.0 / o.frequencyHz;
    std::ostringstream c;
    c << "FILE/MODEL=" << base << ".adm, OUTPUT_PREFIX=" << base << "\n"
      << "OUTPUT/NOSEPARATOR\n"
      << "INTEGRATOR/GSTIFF, ERROR=1.0E-05, HMAX=" << fortranNumber(period / kRigStepsPerCycle)
      << "\n"
      << "SIMULATE/TRANSIENT, END=" << fortranNumber(rig.cycles * period)
      << ", STEPS=" << rig.cycles * kRigStepsPerCycle << "\n"
      << "STOP\n";
    rig.acf = c.str();
    return rig;
}

void writeAdamsRig(const std::string& basePath, const AdamsRig& rig) {
    namespace fs = std::filesystem;
    const fs::path adm = basePath + ".adm", acf = basePath + ".acf";
    const fs::path admNew = basePath + ".adm.rig-new", acfNew = basePath + ".acf.rig-new",
                   admOld = basePath + ".adm.rig-old";
    std::error_code ec;
    auto cleanUp = [&] {
        fs::remove(admNew, ec);
        fs::remove(acfNew, ec);
        fs::remove(admOld, ec);
    };
    try {
        // both files complete on disk before either replaces anything
        writeFileAtomically(admNew.string(), rig.adm);
        writeFileAtomically(acfNew.string(), rig.acf);
    } catch (...) {
        cleanUp();
        throw;
    }
    const bool hadAdm = fs::is_regular_file(adm, ec);
    if (hadAdm) {
        fs::remove(admOld, ec);
        fs::create_hard_link(adm, admOld, ec);  // the previous .adm, to put back
        if (ec) {
            const std::string why = ec.message();
            cleanUp();
            throw InputError(
                adm.string(), 0, 0, "",
                "cannot keep the previous file while replacing it (" + why + "); nothing written");
        }
    }
    fs::rename(admNew, adm, ec);
    if (ec) {
        const std::string why = ec.message();
        cleanUp();
        throw InputError(adm.string(), 0, 0, "",
                         "cannot replace the file (" + why + "); previous files kept");
    }
    fs::rename(acfNew, acf, ec);
    if (ec) {
        const std::string why = ec.message();
        std::error_code back;
        if (hadAdm)
            fs::rename(admOld, adm, back);  // the previous .adm again
        else
            fs::remove(adm, back);
        cleanUp();
        throw InputError(acf.string(), 0, 0, "",
                         "cannot replace the file (" + why + "); previous files kept");
    }
    fs::remove(admOld, ec);
}

}  // namespace bushing::core
