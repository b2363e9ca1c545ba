#include "csv_tokenizer.hpp"

#include <csv.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <utility>

#include "bushing/core/support/errors.hpp"

namespace bushing::core::detail {

namespace {

int lineOfByte(std::string_view text, std::size_t byte) {
    LineScanner lines(text);
    int line = 1;
    for (std::size_t pos = 0; pos < text.size() && pos <= byte; ++line) {
        const TextLine l = lines.at(pos);
        if (byte < l.next) return line;
        pos = l.next;
    }
    return line;
}

// libcsv's parser, freed on every way out.
struct Parser {
    csv_parser p{};
    explicit Parser(unsigned char options, char delimiter) {
        csv_init(&p, options);
        csv_set_delim(&p, static_cast<unsigned char>(delimiter));
    }
    ~Parser() { csv_free(&p); }
    // libcsv grows its cell buffer by a fixed block (128 bytes by default), copying it each
    // time: a 20 MB cell would take 160,000 copies. Fed `n` bytes at a time, one block of n
    // holds any cell the feed can add to.
    void growBy(std::size_t n) { csv_set_blk_size(&p, std::max<std::size_t>(128, n + 1)); }
    Parser(const Parser&) = delete;
    Parser& operator=(const Parser&) = delete;
};

}  // namespace

std::size_t checkTextEncoding(std::string_view text, const std::string& src) {
    const auto starts = [&](std::string_view bom) { return text.substr(0, bom.size()) == bom; };
    using namespace std::string_view_literals;
    const char* wide = nullptr;
    if (starts("\xFF\xFE\0\0"sv))
        wide = "UTF-32 (little-endian)";
    else if (starts("\0\0\xFE\xFF"sv))
        wide = "UTF-32 (big-endian)";
    else if (starts("\xFF\xFE"sv))
        wide = "UTF-16 (little-endian)";
    else if (starts("\xFE\xFF"sv))
        wide = "UTF-16 (big-endian)";
    else if (text.size() >= 4 && text[0] != '\0' && text[1] == '\0' && text[2] != '\0' &&
             text[3] == '\0')
        wide = "UTF-16 (little-endian, no byte-order mark)";
    else if (text.size() >= 4 && text[0] == '\0' && text[1] != '\0' && text[2] == '\0' &&
             text[3] != '\0')
        wide = "UTF-16 (big-endian, no byte-order mark)";
    if (wide)
        throw InputError(src, 1, 0, "",
                         std::string("the file is ") + wide +
                             " text: save it as UTF-8 (in Excel: \"CSV UTF-8\") and read it again");
    if (const auto nul = text.find('\0'); nul != std::string_view::npos)
        throw InputError(
            src, lineOfByte(text, nul), 0, "",
            "NUL byte: binary content, not a text file (byte " + std::to_string(nul + 1) + ")");
    return starts("\xEF\xBB\xBF") ? 3 : 0;
}

std::string excerpt(std::string_view s, std::size_t maxChars) {
    if (s.size() <= maxChars) return std::string(s);
    std::size_t cut = maxChars;
    // do not split a UTF-8 sequence: back up over continuation bytes
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return std::string(s.substr(0, cut)) + "... (" + std::to_string(s.size()) + " characters)";
}

TextLine LineScanner::at(std::size_t pos) {
    constexpr auto npos = std::string_view::npos;
    if (!lfKnown_ || (nextLf_ != npos && nextLf_ < pos)) {
        nextLf_ = text_.find('\n', pos);
        lfKnown_ = true;
    }
    if (!crKnown_ || (nextCr_ != npos && nextCr_ < pos)) {
        nextCr_ = text_.find('\r', pos);
        crKnown_ = true;
    }
    const std::size_t end = std::min({nextLf_, nextCr_, text_.size()});
    std::size_t next = end;
    if (end < text_.size()) {
        next = end + 1;
        if (text_[end] == '\r' && next < text_.size() && text_[next] == '\n') ++next;  // CRLF
    }
    return {pos, end, next};
}

std::string_view trimBlanks(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

char detectDelimiter(std::string_view header) {
    std::size_t semicolons = 0, commas = 0, tabs = 0;
    bool quoted = false;
    for (char c : header) {
        if (c == '"') quoted = !quoted;
        if (quoted) continue;
        semicolons += c == ';';
        commas += c == ',';
        tabs += c == '\t';
    }
    if (semicolons > 0 && semicolons >= commas && semicolons >= tabs) return ';';
    return tabs > commas ? '\t' : ',';
}

std::vector<std::string> tokeniseLine(std::string_view line, char delimiter) {
    struct Out {
        std::vector<std::string> cells;
        bool ended = false;
    } out;
    Parser parser(0, delimiter);
    parser.growBy(line.size());
    const auto cell = [](void* s, std::size_t n, void* data) {
        auto* o = static_cast<Out*>(data);
        if (o->cells.size() < kMaxCsvCells)
            o->cells.emplace_back(trimBlanks(std::string_view(static_cast<char*>(s), n)));
    };
    const auto row = [](int, void* data) { static_cast<Out*>(data)->ended = true; };
    csv_parse(&parser.p, line.data(), line.size(), cell, row, &out);
    csv_fini(&parser.p, cell, row, &out);
    if (out.cells.empty()) out.cells.emplace_back();
    return out.cells;
}

namespace {

// The state the libcsv callbacks fill: the cells of the record being read (copied out of
// libcsv's buffer, which the next cell overwrites).
struct RecordBuilder {
    const std::string& src;
    const std::function<bool(const CsvRecord&)>& f;
    std::string arena;
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    CsvRecord record;
    int line = 0;  // the line being fed
    bool stop = false;
    std::exception_ptr error;

    static void cell(void* s, std::size_t n, void* data) {
        auto* b = static_cast<RecordBuilder*>(data);
        if (b->stop) return;
        if (b->spans.size() >= kMaxCsvCells) {
            b->fail(InputError(b->src, b->record.line, 0, "",
                               "more than " + std::to_string(kMaxCsvCells) +
                                   " cells in one row: not a table of measurements"));
            return;
        }
        const std::string_view v = trimBlanks(std::string_view(static_cast<char*>(s), n));
        b->spans.emplace_back(b->arena.size(), v.size());
        b->arena.append(v);
    }
    static void row(int, void* data) {
        auto* b = static_cast<RecordBuilder*>(data);
        if (b->stop) return;
        b->record.cells.clear();
        for (const auto& [at, n] : b->spans) b->record.cells.emplace_back(b->arena.data() + at, n);
        try {
            if (!b->f(b->record)) b->stop = true;
        } catch (...) {
            b->error = std::current_exception();
            b->stop = true;
        }
        b->arena.clear();
        b->spans.clear();
    }
    void fail(const InputError& e) {
        error = std::make_exception_ptr(e);
        stop = true;
    }
};

}  // namespace

void forEachCsvRecord(std::string_view text, std::size_t begin, int firstLine, char delimiter,
                      const std::string& src, const std::function<bool(const CsvRecord&)>& f,
                      const PlainLineReader& plain) {
    // strict: a quote inside a quoted cell must be doubled, or the rest of the file would
    // read as one cell; STRICT_FINI: a quoted cell still open at the end is an error
    Parser parser(CSV_STRICT | CSV_STRICT_FINI, delimiter);
    RecordBuilder b{src, f, {}, {}, {}, firstLine, false, nullptr};
    LineScanner lines(text);
    // Fed one physical line at a time, libcsv is between records when it holds no cell
    // of the current one (its `quoted` and `entry_pos` are part of its public struct).
    const auto betweenRecords = [&] {
        return parser.p.quoted == 0 && parser.p.entry_pos == 0 && b.spans.empty();
    };
    std::size_t nextQuote = text.find('"', begin);  // searched once per quote, not per line
    for (std::size_t pos = begin; pos < text.size() && !b.stop; ++b.line) {
        const TextLine l = lines.at(pos);
        if (betweenRecords()) {
            const std::string_view content = lineContent(text, l);
            pos = l.next;
            if (content.empty() || content.front() == '#') continue;
            b.record.line = b.line;
            if (plain && plain(content, b.line)) continue;
            // A line without a quote is one record whose cells lie between its delimiters:
            // split here, as libcsv would, at half its cost per byte (the bulk of a rig file).
            if (nextQuote != std::string_view::npos && nextQuote < l.begin)
                nextQuote = text.find('"', l.begin);
            if (nextQuote >= l.end) {
                b.record.cells.clear();
                for (std::size_t at = 0;;) {
                    const std::size_t d = content.find(delimiter, at);
                    if (b.record.cells.size() == kMaxCsvCells)
                        throw InputError(src, b.line, 0, "",
                                         "more than " + std::to_string(kMaxCsvCells) +
                                             " cells in one row: not a table of measurements");
                    b.record.cells.push_back(trimBlanks(content.substr(at, d - at)));
                    if (d == std::string_view::npos) break;
                    at = d + 1;
                }
                if (!f(b.record)) return;
                continue;
            }
            pos = l.begin;
        }
        const std::size_t n = l.next - l.begin;
        parser.growBy(n);
        if (csv_parse(&parser.p, text.data() + l.begin, n, RecordBuilder::cell, RecordBuilder::row,
                      &b) != n &&
            !b.stop)
            throw InputError(src, b.line, 0, "",
                             "malformed quoting: a quote inside a quoted cell must be doubled "
                             "(\"\"), and a quoted cell must end at a delimiter or line end");
        pos = l.next;
    }
    if (b.error) std::rethrow_exception(b.error);
    if (b.stop) return;
    if (csv_fini(&parser.p, RecordBuilder::cell, RecordBuilder::row, &b) != 0)
        throw InputError(src, b.record.line, 0, "",
                         "a quoted cell opened on this line is never closed");
    if (b.error) std::rethrow_exception(b.error);
}

}  // namespace bushing::core::detail
