#include "bushing/core/export/adm_reader.hpp"
#include "bushing/core/export/par_list.hpp"
#include "bushing/core/support/errors.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "bushing/core/support/units.hpp"

namespace bushing::core {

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

}  // namespace bushing::core
