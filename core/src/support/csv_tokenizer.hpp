#pragma once
// Tokenising of CSV text for the readers of outside files (internal). libcsv splits the
// records (RFC 4180 quoting: delimiters, quotes and line breaks inside quoted cells); this
// layer adds what the files of test rigs and spreadsheets need around it: the text
// encoding checks, physical line numbers for every record (LF, CRLF and CR-only line ends,
// mixed too), blank and '#' comment lines skipped, and messages that quote a cell in a
// short excerpt. The header, unit and dialect logic stays with the readers above.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace bushing::core::detail {

// The offset where the text starts (3 after a UTF-8 byte-order mark, else 0). InputError
// naming `src` for a UTF-16 or UTF-32 text (by its byte-order mark or, without one, its
// pattern of NUL bytes: "save as UTF-8") and for NUL bytes anywhere (binary content; the
// line of the first one).
std::size_t checkTextEncoding(std::string_view text, const std::string& src);

// At most `maxChars` bytes of `s` for a message, cut at a UTF-8 character boundary, with
// "... (N characters)" appended when cut.
std::string excerpt(std::string_view s, std::size_t maxChars = 40);

// One physical line: [begin, end) without its line end; `next` is where the next starts.
struct TextLine {
    std::size_t begin = 0, end = 0, next = 0;
};
// The line starting at `pos` (LF, CRLF or a lone CR ends it). LineScanner finds the line
// ends of a whole text in linear time (a CR-only file has no LF to search for).
class LineScanner {
  public:
    explicit LineScanner(std::string_view text) : text_(text) {}
    TextLine at(std::size_t pos);

  private:
    std::string_view text_;
    std::size_t nextLf_ = 0, nextCr_ = 0;  // positions found so far (npos: none left)
    bool lfKnown_ = false, crKnown_ = false;
};

// Without surrounding blanks (space, tab).
std::string_view trimBlanks(std::string_view s);
// The line's text without its line end and surrounding blanks (a view into `text`).
inline std::string_view lineContent(std::string_view text, const TextLine& l) {
    return trimBlanks(text.substr(l.begin, l.end - l.begin));
}

// The delimiter of a CSV file from its header line, counting outside double quotes: ';'
// when the line has at least as many semicolons as commas and tabs (a semicolon file writes
// decimal commas), else a tab when it has more tabs than commas, else ','.
char detectDelimiter(std::string_view headerLine);

// The cells of one line (quotes removed, blanks around unquoted cells dropped), leniently:
// for header search and previews; never throws.
std::vector<std::string> tokeniseLine(std::string_view line, char delimiter);

// One record: its cells (views valid during the callback only) and the 1-based line it
// starts on.
struct CsvRecord {
    int line = 0;
    std::vector<std::string_view> cells;
};

// The most cells a record may have: a wider one is refused (a file of a million columns is
// not a measurement, and would flood every table shown of it).
inline constexpr std::size_t kMaxCsvCells = 10000;

// Calls f(record) for each record of text[begin, end) (line numbering from `firstLine`),
// strictly RFC 4180 (a stray quote inside a quoted cell is an error, not the rest of the
// file swallowed). libcsv reads every record that holds a quote; a line without one is
// split at its delimiters directly (the same cells: measured, libcsv's per-byte state
// machine took twice the time of the split on the 10^6-row benchmark file). Stops when f returns
// false. InputError naming `src` and the line for malformed quoting, a quoted cell never closed, or
// a record wider than kMaxCsvCells; exceptions thrown by f pass through.
// `plain`, when given, sees each line that starts a record first (its text without line end
// and surrounding blanks, and its line number): when it returns true it has taken the line
// as one whole record, which is then neither split nor given to f (the importer reads the
// bulk of a rig file's rows straight from their text this way). It must not take a line
// whose quoting it does not read exactly as RFC 4180 does (a doubled quote, a quoted cell
// going on to the next line): refused, the line is read here.
using PlainLineReader = std::function<bool(std::string_view content, int line)>;
void forEachCsvRecord(std::string_view text, std::size_t begin, int firstLine, char delimiter,
                      const std::string& src, const std::function<bool(const CsvRecord&)>& f,
                      const PlainLineReader& plain = {});

}  // namespace bushing::core::detail
