#pragma once
// Small text helpers shared by the CSV readers (internal).
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace bushing::core::detail {

// Without surrounding blanks, CR/LF and double quotes.
inline std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n\"");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r\n\"");
    return s.substr(b, e - b + 1);
}

inline std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Cells of a line, trimmed; a delimiter inside double quotes does not split.
inline std::vector<std::string> splitCells(const std::string& line, char delim) {
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false;
    for (char c : line) {
        if (c == '"') quoted = !quoted;
        if (c == delim && !quoted) {
            out.push_back(trim(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(trim(cur));
    return out;
}

// Without surrounding blanks, CR and double quotes (a view into `s`).
inline std::string_view trimView(std::string_view s) {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '"' || c == '\r'; };
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

// The delimiter of a CSV file, from its header line: ';' when the line has at least as
// many semicolons as commas and tabs (a semicolon file writes decimal commas), else a tab
// when it has more tabs than commas, else ','.
inline char detectDelimiter(std::string_view header) {
    const auto count = [&](char c) { return std::count(header.begin(), header.end(), c); };
    if (count(';') > 0 && count(';') >= count(',') && count(';') >= count('\t')) return ';';
    return count('\t') > count(',') ? '\t' : ',';
}

// Calls f(lineNumber, line) for every line of a CSV text that holds something: after a
// UTF-8 byte-order mark, blank lines and '#' comment lines skipped, each line trimmed
// (trimView). Line numbers are 1-based. Stops early when f returns false.
template <class F>
void forEachCsvLine(std::string_view text, F&& f) {
    std::size_t pos = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    int lineNo = 0;
    while (pos < text.size()) {
        std::size_t nl = text.find('\n', pos);
        if (nl == std::string_view::npos) nl = text.size();
        const std::string_view line = trimView(text.substr(pos, nl - pos));
        pos = nl + 1;
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        if (!f(lineNo, line)) return;
    }
}

}  // namespace bushing::core::detail
