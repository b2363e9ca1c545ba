#pragma once
// A PDF read back as a reader reads it, with poppler's pdftotext (Debian poppler-utils,
// scripts/setup.sh installs it): the text of each page, its lines, and the box of every word.
#include <cstdio>
#include <memory>
#include <regex>
#include <string>
#include <vector>

namespace bushing::test::pdf {

// Standard output of a shell command ("" when it cannot run).
inline std::string commandOutput(const std::string& command) {
    std::string out;
    std::unique_ptr<FILE, int (*)(FILE*)> p(popen(command.c_str(), "r"), pclose);
    if (!p) return out;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p.get())) > 0;)
        out.append(buffer, n);
    return out;
}

inline std::string quoted(const std::string& path) {
    std::string q = "'";
    for (char c : path) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// The text of pages first..last (0: to the end) in drawing order (pdftotext -raw), UTF-8.
inline std::string text(const std::string& path, int first = 1, int last = 0) {
    std::string cmd = "pdftotext -q -raw -enc UTF-8 -f " + std::to_string(first);
    if (last > 0) cmd += " -l " + std::to_string(last);
    return commandOutput(cmd + " " + quoted(path) + " -");
}

// Runs of blanks as one blank, no blanks at the ends.
inline std::string squeezed(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == ' ' || c == '\t') {
            if (!out.empty() && out.back() != ' ') out += ' ';
        } else {
            out += c;
        }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

// The lines of the text (form feeds between pages dropped), blanks squeezed.
inline std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::string line;
    for (char c : text) {
        if (c == '\n') {
            out.push_back(squeezed(line));
            line.clear();
        } else if (c != '\f') {
            line += c;
        }
    }
    if (!line.empty()) out.push_back(squeezed(line));
    return out;
}

inline bool hasLine(const std::vector<std::string>& lines, const std::string& line) {
    const std::string want = squeezed(line);
    for (const std::string& l : lines)
        if (l == want) return true;
    return false;
}

struct Word {
    int page = 0;                                   // 1-based
    double xMin = 0, yMin = 0, xMax = 0, yMax = 0;  // points from the page's top left
    std::string text;
};
struct Page {
    double width = 0, height = 0;  // points
};

// Every word with its box (pdftotext -bbox), and the pages' sizes.
inline std::vector<Word> words(const std::string& path, std::vector<Page>* pages = nullptr) {
    const std::string html = commandOutput("pdftotext -q -bbox " + quoted(path) + " -");
    std::vector<Word> out;
    const std::regex page(R"re(<page width="([0-9.]+)" height="([0-9.]+)">)re");
    const std::regex word(
        R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
    int number = 0;
    std::size_t at = 0;
    while (at < html.size()) {
        std::smatch m;
        const std::string rest = html.substr(at);
        const bool isPage = std::regex_search(rest, m, page);
        const std::size_t pageAt = isPage ? static_cast<std::size_t>(m.position(0)) : rest.size();
        const std::string body = rest.substr(0, pageAt);
        for (std::sregex_iterator w(body.begin(), body.end(), word), end; w != end; ++w)
            out.push_back({number, std::stod((*w)[1]), std::stod((*w)[2]), std::stod((*w)[3]),
                           std::stod((*w)[4]), (*w)[5]});
        if (!isPage) break;
        ++number;
        if (pages) pages->push_back({std::stod(m[1]), std::stod(m[2])});
        at += pageAt + static_cast<std::size_t>(m.length(0));
    }
    return out;
}

inline int pageCount(const std::string& path) {
    const std::string info = commandOutput("pdfinfo " + quoted(path) + " 2>/dev/null");
    std::smatch m;
    return std::regex_search(info, m, std::regex(R"(Pages:\s+([0-9]+))")) ? std::stoi(m[1]) : 0;
}

}  // namespace bushing::test::pdf
