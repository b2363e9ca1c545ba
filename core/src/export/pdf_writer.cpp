#include "pdf_writer.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bushing::core::pdf {

namespace {

// Advance widths (1/1000 em) of WinAnsi codes 32..255, from Adobe's AFM files of the
// base-14 fonts (0: no glyph at that code).
constexpr std::array<short, 224> kHelveticaWidths = {
    278,  278, 355, 556, 556,  889, 667, 191, 333, 333, 389, 584,  278, 333,  278,  278,  556, 556,
    556,  556, 556, 556, 556,  556, 556, 556, 278, 278, 584, 584,  584, 556,  1015, 667,  667, 722,
    722,  667, 611, 778, 722,  278, 500, 667, 556, 833, 722, 778,  667, 778,  722,  667,  611, 722,
    667,  944, 667, 667, 611,  278, 278, 278, 469, 556, 333, 556,  556, 500,  556,  556,  278, 556,
    556,  222, 222, 500, 222,  833, 556, 556, 556, 556, 333, 500,  278, 556,  500,  722,  500, 500,
    500,  334, 260, 334, 584,  0,   556, 0,   222, 556, 333, 1000, 556, 556,  333,  1000, 667, 333,
    1000, 0,   611, 0,   0,    222, 222, 333, 333, 350, 556, 1000, 333, 1000, 500,  333,  944, 0,
    500,  667, 278, 333, 556,  556, 556, 556, 260, 556, 333, 737,  370, 556,  584,  333,  737, 333,
    400,  584, 333, 333, 333,  578, 537, 278, 333, 333, 365, 556,  834, 834,  834,  611,  667, 667,
    667,  667, 667, 667, 1000, 722, 667, 667, 667, 667, 278, 278,  278, 278,  722,  722,  778, 778,
    778,  778, 778, 584, 778,  722, 722, 722, 722, 667, 667, 611,  556, 556,  556,  556,  556, 556,
    889,  500, 556, 556, 556,  556, 278, 278, 278, 278, 556, 556,  556, 556,  556,  556,  556, 584,
    611,  556, 556, 556, 556,  500, 556, 500,
};
constexpr std::array<short, 224> kHelveticaBoldWidths = {
    278,  333, 474, 556, 556,  889, 722, 238, 333, 333, 389, 584,  278, 333,  278, 278,  556, 556,
    556,  556, 556, 556, 556,  556, 556, 556, 333, 333, 584, 584,  584, 611,  975, 722,  722, 722,
    722,  667, 611, 778, 722,  278, 556, 722, 611, 833, 722, 778,  667, 778,  722, 667,  611, 722,
    667,  944, 667, 667, 611,  333, 278, 333, 584, 556, 333, 556,  611, 556,  611, 556,  333, 611,
    611,  278, 278, 556, 278,  889, 611, 611, 611, 611, 389, 556,  333, 611,  556, 778,  556, 556,
    500,  389, 280, 389, 584,  0,   556, 0,   278, 556, 500, 1000, 556, 556,  333, 1000, 667, 333,
    1000, 0,   611, 0,   0,    278, 278, 500, 500, 350, 556, 1000, 333, 1000, 556, 333,  944, 0,
    500,  667, 278, 333, 556,  556, 556, 556, 280, 556, 333, 737,  370, 556,  584, 333,  737, 333,
    400,  584, 333, 333, 333,  611, 556, 278, 333, 333, 365, 556,  834, 834,  834, 611,  722, 722,
    722,  722, 722, 722, 1000, 722, 667, 667, 667, 667, 278, 278,  278, 278,  722, 722,  778, 778,
    778,  778, 778, 584, 778,  722, 722, 722, 722, 667, 667, 611,  556, 556,  556, 556,  556, 556,
    889,  556, 556, 556, 556,  556, 278, 278, 278, 278, 611, 611,  611, 611,  611, 611,  611, 584,
    611,  611, 611, 611, 611,  556, 611, 556,
};

// Unicode -> WinAnsi code of the characters 0x80..0x9F hold.
struct CodeMap {
    char32_t unicode;
    unsigned char code;
    short symbolWidth;  // Symbol font only
};
constexpr CodeMap kWinAnsiSpecials[] = {
    {0x20AC, 0x80, 0}, {0x201A, 0x82, 0}, {0x0192, 0x83, 0}, {0x201E, 0x84, 0}, {0x2026, 0x85, 0},
    {0x2020, 0x86, 0}, {0x2021, 0x87, 0}, {0x02C6, 0x88, 0}, {0x2030, 0x89, 0}, {0x0160, 0x8A, 0},
    {0x2039, 0x8B, 0}, {0x0152, 0x8C, 0}, {0x017D, 0x8E, 0}, {0x2018, 0x91, 0}, {0x2019, 0x92, 0},
    {0x201C, 0x93, 0}, {0x201D, 0x94, 0}, {0x2022, 0x95, 0}, {0x2013, 0x96, 0}, {0x2014, 0x97, 0},
    {0x02DC, 0x98, 0}, {0x2122, 0x99, 0}, {0x0161, 0x9A, 0}, {0x203A, 0x9B, 0}, {0x0153, 0x9C, 0},
    {0x017E, 0x9E, 0}, {0x0178, 0x9F, 0},
};
// Unicode -> the Symbol font's code and width: the Greek letters and signs the datasheet's
// texts use (the core's messages and axis titles).
constexpr CodeMap kSymbolChars[] = {
    {0x03B1, 'a', 631},  {0x03B2, 'b', 549},  {0x03B3, 'g', 411},  {0x03B4, 'd', 494},
    {0x03B5, 'e', 439},  {0x03B7, 'h', 603},  {0x03B8, 'q', 521},  {0x03BB, 'l', 549},
    {0x03BC, 'm', 576},  {0x03C0, 'p', 549},  {0x03C1, 'r', 549},  {0x03C3, 's', 603},
    {0x03C4, 't', 439},  {0x03C6, 'f', 521},  {0x03C7, 'c', 549},  {0x03C8, 'y', 686},
    {0x03C9, 'w', 686},  {0x0394, 'D', 612},  {0x03A6, 'F', 763},  {0x03A9, 'W', 768},
    {0x2264, 0xA3, 549}, {0x2265, 0xB3, 549}, {0x221E, 0xA5, 713}, {0x2248, 0xBB, 549},
    {0x2212, 0x2D, 549}, {0x2192, 0xAE, 987},
};

constexpr double kSubScale = 0.72;  // subscript size
constexpr double kSubRise = -0.22;  // subscript baseline shift, in em

struct Glyph {
    Font font;
    unsigned char code;
    bool sub;
    short width;  // 1/1000 em
};

short winAnsiWidth(Font f, unsigned char code) {
    if (f == Font::Courier) return 600;
    const auto& table = f == Font::HelveticaBold ? kHelveticaBoldWidths : kHelveticaWidths;
    return code >= 32 ? table[code - 32] : 0;
}

// Decodes one UTF-8 character at s[i] (advancing i); U+FFFD for a malformed sequence.
char32_t nextChar(std::string_view s, std::size_t& i) {
    const auto b = static_cast<unsigned char>(s[i++]);
    if (b < 0x80) return b;
    int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : -1;
    if (extra < 0) return 0xFFFD;
    char32_t c = b & (0x3F >> extra);
    for (; extra > 0; --extra) {
        if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return 0xFFFD;
        c = (c << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
    }
    return c;
}

// The glyphs of a marked-up UTF-8 text in `base` (Symbol for what WinAnsi lacks).
std::vector<Glyph> glyphsOf(std::string_view s, Font base, int* unencodable) {
    std::vector<Glyph> out;
    bool sub = false;
    const Font text = base == Font::Symbol ? Font::Helvetica : base;
    std::size_t i = 0;
    while (i < s.size()) {
        if (s.substr(i, 5) == "<sub>") {
            sub = true;
            i += 5;
            continue;
        }
        if (s.substr(i, 6) == "</sub>") {
            sub = false;
            i += 6;
            continue;
        }
        char32_t c = nextChar(s, i);
        if (c == '\t' || c == '\n' || c == '\r') c = ' ';
        if ((c >= 0x20 && c <= 0x7E) || (c >= 0xA0 && c <= 0xFF)) {
            const auto code = static_cast<unsigned char>(c);
            out.push_back({text, code, sub, winAnsiWidth(text, code)});
            continue;
        }
        if (c >= 0x2080 && c <= 0x2089) {  // subscript digits
            const auto code = static_cast<unsigned char>('0' + (c - 0x2080));
            out.push_back({text, code, true, winAnsiWidth(text, code)});
            continue;
        }
        bool found = false;
        for (const CodeMap& m : kWinAnsiSpecials)
            if (m.unicode == c) {
                out.push_back({text, m.code, sub, winAnsiWidth(text, m.code)});
                found = true;
            }
        for (const CodeMap& m : kSymbolChars)
            if (!found && m.unicode == c) {
                out.push_back({Font::Symbol, m.code, sub, m.symbolWidth});
                found = true;
            }
        if (!found) {
            out.push_back({text, '?', sub, winAnsiWidth(text, '?')});
            if (unencodable) ++*unencodable;
        }
    }
    return out;
}

// A number in a content stream: fixed point, at most `decimals` decimals, no trailing
// zeros, independent of the locale.
std::string num(double v, int decimals = 2) {
    if (!std::isfinite(v)) v = 0.0;
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    std::string s(buf, r.ptr);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

const char* fontResource(Font f) {
    switch (f) {
        case Font::Helvetica:
            return "/F1";
        case Font::HelveticaBold:
            return "/F2";
        case Font::Courier:
            return "/F3";
        case Font::Symbol:
            return "/F4";
    }
    return "/F1";
}

std::string color(const Rgb& c, const char* op) {
    return num(c.r, 3) + " " + num(c.g, 3) + " " + num(c.b, 3) + " " + op + "\n";
}

// A PDF text string: UTF-16BE with a byte-order mark, as hex (any character survives).
std::string textString(std::string_view utf8) {
    std::string hex = "<FEFF";
    char buf[8];
    std::size_t i = 0;
    const auto unit = [&](unsigned u) {
        std::snprintf(buf, sizeof buf, "%04X", u & 0xFFFFu);
        hex += buf;
    };
    while (i < utf8.size()) {
        const char32_t c = nextChar(utf8, i);
        if (c >= 0x10000) {
            const char32_t v = c - 0x10000;
            unit(0xD800 + (v >> 10));
            unit(0xDC00 + (v & 0x3FF));
        } else {
            unit(c);
        }
    }
    return hex + ">";
}

}  // namespace

double textWidth(std::string_view text, const TextStyle& style) {
    double w = 0.0;
    for (const Glyph& g : glyphsOf(text, style.font, nullptr))
        w += g.width / 1000.0 * style.sizePt * (g.sub ? kSubScale : 1.0);
    return w;
}

void Page::textAt(const std::string& matrix, std::string_view text, const TextStyle& style) {
    const std::vector<Glyph> glyphs = glyphsOf(text, style.font, &unencodable_);
    if (glyphs.empty()) return;
    content_ += "BT\n" + color(style.color, "rg") + matrix + " Tm\n";
    std::size_t i = 0;
    bool risen = false;
    while (i < glyphs.size()) {
        const Font f = glyphs[i].font;
        const bool sub = glyphs[i].sub;
        std::string run;
        for (; i < glyphs.size() && glyphs[i].font == f && glyphs[i].sub == sub; ++i) {
            const unsigned char c = glyphs[i].code;
            if (c == '(' || c == ')' || c == '\\') {
                run += '\\';
                run += static_cast<char>(c);
            } else if (c < 32 || c > 126) {
                char oct[8];
                std::snprintf(oct, sizeof oct, "\\%03o", c);
                run += oct;
            } else {
                run += static_cast<char>(c);
            }
        }
        const double size = style.sizePt * (sub ? kSubScale : 1.0);
        content_ += std::string(fontResource(f)) + " " + num(size) + " Tf\n";
        if (sub != risen) {
            content_ += num(sub ? kSubRise * style.sizePt : 0.0) + " Ts\n";
            risen = sub;
        }
        content_ += "(" + run + ") Tj\n";
    }
    content_ += "ET\n";
}

void Page::text(double x, double y, std::string_view text, const TextStyle& style, Align align) {
    const double w = align == Align::Left ? 0.0 : textWidth(text, style);
    const double left = align == Align::Left ? x : align == Align::Center ? x - w / 2 : x - w;
    textAt("1 0 0 1 " + num(left) + " " + num(y), text, style);
}

void Page::textVertical(double x, double y, std::string_view text, const TextStyle& style) {
    const double w = textWidth(text, style);
    textAt("0 1 -1 0 " + num(x) + " " + num(y - w / 2), text, style);
}

void Page::setStroke(const Stroke& s) {
    content_ += num(s.widthPt) + " w\n" + color(s.color, "RG");
    switch (s.dash) {
        case Dash::Solid:
            content_ += "[] 0 d\n";
            break;
        case Dash::Dashed:
            content_ += "[" + num(4 * s.widthPt + 1.5) + " " + num(2 * s.widthPt + 1.5) + "] 0 d\n";
            break;
        case Dash::Dotted:
            content_ += "[" + num(s.widthPt) + " " + num(1.6 * s.widthPt + 0.8) + "] 0 d\n";
            break;
    }
}

void Page::line(double x0, double y0, double x1, double y1, const Stroke& s) {
    setStroke(s);
    content_ += num(x0) + " " + num(y0) + " m " + num(x1) + " " + num(y1) + " l S\n";
}

void Page::polyline(const std::vector<double>& x, const std::vector<double>& y, const Stroke& s) {
    setStroke(s);
    content_ += "1 J 1 j\n";  // round caps and joins: dotted lines are dots
    bool open = false;
    std::string last;
    const std::size_t n = std::min(x.size(), y.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
            if (open) content_ += "S\n";
            open = false;
            continue;
        }
        const std::string p = num(x[i]) + " " + num(y[i]);
        if (open && p == last && i + 1 < n) continue;  // same point at this resolution
        content_ += p + (open ? " l\n" : " m\n");
        open = true;
        last = p;
    }
    if (open) content_ += "S\n";
    content_ += "0 J 0 j\n";
}

void Page::rect(double x, double y, double w, double h, const Stroke& s) {
    setStroke(s);
    content_ += num(x) + " " + num(y) + " " + num(w) + " " + num(h) + " re S\n";
}

void Page::fillRect(double x, double y, double w, double h, const Rgb& fill) {
    content_ += color(fill, "rg") + num(x) + " " + num(y) + " " + num(w) + " " + num(h) + " re f\n";
}

void Page::dot(double x, double y, double r, const Rgb& fill) {
    dots({x}, {y}, r, fill);
}

void Page::dots(const std::vector<double>& x, const std::vector<double>& y, double r,
                const Rgb& fill) {
    // a zero-length line with round caps is a filled circle of the line's width (PDF 1.4,
    // 8.5.3.2): a few bytes a marker
    content_ += num(2 * r) + " w\n" + color(fill, "RG") + "[] 0 d\n1 J\n";
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
        const std::string p = num(x[i]) + " " + num(y[i]);
        content_ += p + " m " + p + " l\n";
    }
    content_ += "S\n0 J\n";
}

void Page::beginClip(double x, double y, double w, double h) {
    content_ += "q\n" + num(x) + " " + num(y) + " " + num(w) + " " + num(h) + " re W n\n";
}

void Page::endClip() {
    content_ += "Q\n";
}

Page& Document::addPage() {
    pages_.emplace_back();
    return pages_.back();
}

int Document::unencodable() const {
    int n = 0;
    for (const Page& p : pages_) n += p.unencodable();
    return n;
}

std::string Document::bytes(const DocumentInfo& info) const {
    // objects: 1 catalog, 2 page tree, 3 info, 4-7 fonts, then a page and its content
    std::vector<std::string> objects;
    std::string kids;
    for (std::size_t i = 0; i < pages_.size(); ++i)
        kids += (i ? " " : "") + std::to_string(8 + 2 * i) + " 0 R";
    objects.push_back("<< /Type /Catalog /Pages 2 0 R >>");
    objects.push_back("<< /Type /Pages /Kids [" + kids + "] /Count " +
                      std::to_string(pages_.size()) + " >>");
    std::string infoDict =
        "<< /Title " + textString(info.title) + " /Producer " + textString(info.producer);
    if (!info.creationDate.empty()) infoDict += " /CreationDate (" + info.creationDate + ")";
    objects.push_back(infoDict + " >>");
    for (const char* base : {"Helvetica", "Helvetica-Bold", "Courier"})
        objects.push_back(std::string("<< /Type /Font /Subtype /Type1 /BaseFont /") + base +
                          " /Encoding /WinAnsiEncoding >>");
    objects.push_back("<< /Type /Font /Subtype /Type1 /BaseFont /Symbol >>");
    for (std::size_t i = 0; i < pages_.size(); ++i) {
        objects.push_back("<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + num(kA4WidthPt) + " " +
                          num(kA4HeightPt) +
                          "] /Resources << /Font << /F1 4 0 R /F2 5 0 R /F3 6 0 R /F4 7 0 R >> "
                          ">> /Contents " +
                          std::to_string(9 + 2 * i) + " 0 R >>");
        const std::string& c = pages_[i].content();
        objects.push_back("<< /Length " + std::to_string(c.size()) + " >>\nstream\n" + c +
                          "endstream");
    }
    std::string out = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";
    std::vector<std::size_t> offsets;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        offsets.push_back(out.size());
        out += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
    }
    const std::size_t xref = out.size();
    out += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
    for (std::size_t o : offsets) {
        char entry[32];
        std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", o);
        out += entry;
    }
    out += "trailer\n<< /Size " + std::to_string(objects.size() + 1) +
           " /Root 1 0 R /Info 3 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
    return out;
}

// ---- plots ----

std::vector<double> linearTicks(double lo, double hi, int target) {
    std::vector<double> t;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
    const double raw = (hi - lo) / std::max(target, 1);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    double step = p;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * p >= raw) {
            step = m * p;
            break;
        }
    const double first = std::ceil(lo / step - 1e-9);
    for (double k = first; k * step <= hi + step * 1e-9; k += 1.0) {
        const double v = k * step;
        t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    }
    return t;
}

std::vector<double> logTicks(double lo, double hi) {
    std::vector<double> t;
    if (!(lo > 0.0) || !(hi > lo)) return t;
    const int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const int d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    const bool fine = hi / lo <= 500.0;  // up to about two and a half decades: 1, 2, 5
    for (int d = d0; d <= d1; ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            if (m != 1.0 && !fine) continue;
            const double v = m * std::pow(10.0, d);
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
        }
    return t;
}

std::string tickLabel(double v, double step) {
    if (v == 0.0) return "0";
    char buf[48];
    const double tolerance = std::abs(step) * 1e-6;
    if (std::abs(v) >= 1e-4 && std::abs(v) < 1e6) {
        for (int decimals = 0; decimals <= 8; ++decimals) {
            std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
            if (std::abs(std::strtod(buf, nullptr) - v) <= tolerance) return buf;
        }
    }
    for (int digits = 1; digits <= 12; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::abs(std::strtod(buf, nullptr) - v) <= tolerance) break;
    }
    return buf;
}

namespace {

struct Axis {
    double lo = 0.0, hi = 1.0;
    bool log = false;
    double map(double v, double a, double b) const {
        if (log) {
            if (!(v > 0.0)) return std::numeric_limits<double>::quiet_NaN();
            return a +
                   (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) * (b - a);
        }
        return a + (v - lo) / (hi - lo) * (b - a);
    }
};

// The data range of the series on one side; nullopt-like (lo > hi) when empty.
std::pair<double, double> dataRange(const PlotSpec& p, bool xAxis, bool right) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const PlotSeries& s : p.series) {
        if (!xAxis && s.rightAxis != right) continue;
        const std::vector<double>& v = xAxis ? s.x : s.y;
        for (double d : v)
            if (std::isfinite(d) && (!xAxis || !p.xLog || d > 0.0)) {
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
    }
    return {lo, hi};
}

Axis valueAxis(std::pair<double, double> r, bool symmetric, bool fromZero, double headroom) {
    Axis a;
    if (!(r.second >= r.first)) return a;  // no data: 0..1
    double lo = r.first, hi = r.second;
    if (fromZero && lo >= 0.0) lo = 0.0;
    if (symmetric) {
        const double m = std::max(std::abs(lo), std::abs(hi));
        lo = -m;
        hi = m;
    }
    if (hi - lo <= 0.0) {
        const double d = hi != 0.0 ? std::abs(hi) * 0.1 : 1.0;
        lo -= d;
        hi += d;
    }
    const double span = hi - lo;
    hi += span * (0.04 + headroom);
    if (!(fromZero && lo == 0.0)) lo -= span * 0.04;
    if (symmetric) lo = -hi;
    a.lo = lo;
    a.hi = hi;
    return a;
}

const TextStyle kTickStyle{Font::Helvetica, 5.8, rgb255(60, 60, 60)};
const TextStyle kLabelStyle{Font::Helvetica, 6.5, rgb255(0, 0, 0)};
const TextStyle kTitleStyle{Font::HelveticaBold, 7.5, rgb255(0, 0, 0)};
const TextStyle kLegendStyle{Font::Helvetica, 5.6, rgb255(0, 0, 0)};
const Rgb kGrid = rgb255(225, 225, 225);

}  // namespace

void drawPlot(Page& page, const PlotSpec& p) {
    Axis x;
    x.log = p.xLog;
    if (p.xSpan.second > p.xSpan.first) {
        x.lo = p.xSpan.first;
        x.hi = p.xSpan.second;
    } else {
        const auto r = dataRange(p, true, false);
        if (p.xLog) {
            if (r.second > r.first) {
                x.lo = r.first;
                x.hi = r.second;
            } else {
                x.lo = 0.1;
                x.hi = 100.0;
            }
        } else {
            x = valueAxis(r, p.symmetricX, false, 0.0);
        }
    }
    const Axis y = valueAxis(dataRange(p, false, false), p.symmetricY, p.yFromZero, p.headroom);
    const bool hasRight = std::any_of(p.series.begin(), p.series.end(),
                                      [](const PlotSeries& s) { return s.rightAxis; });
    const Axis y2 = valueAxis(dataRange(p, false, true), false, p.yFromZero, p.headroom);

    const std::vector<double> xt = x.log ? logTicks(x.lo, x.hi) : linearTicks(x.lo, x.hi, 5);
    const std::vector<double> yt = linearTicks(y.lo, y.hi, 5);
    const std::vector<double> y2t = hasRight ? linearTicks(y2.lo, y2.hi, 5) : std::vector<double>{};
    const auto widestTick = [](const std::vector<double>& ticks) {
        double w = 0.0;
        for (double v : ticks)
            w = std::max(w, textWidth(tickLabel(v, ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0),
                                      kTickStyle));
        return w;
    };
    // the plot box inside the cell: room for the title, tick labels and axis titles
    const double left = p.x + 14.0 + widestTick(yt);
    const double right = p.x + p.w - (hasRight ? 14.0 + widestTick(y2t) : 6.0);
    const double bottom = p.y + 22.0, top = p.y + p.h - 13.0;
    page.text((left + right) / 2, p.y + p.h - 8.0, p.title, kTitleStyle, Align::Center);

    // grid and ticks
    const Stroke grid{0.3, kGrid, Dash::Solid};
    const Stroke axis{0.6, rgb255(0, 0, 0), Dash::Solid};
    for (double v : xt) {
        const double px = x.map(v, left, right);
        page.line(px, bottom, px, top, grid);
        page.line(px, bottom, px, bottom - 2.0, axis);
        const double step = x.log ? v : (xt.size() > 1 ? xt[1] - xt[0] : 1.0);
        page.text(px, bottom - 8.0, tickLabel(v, step), kTickStyle, Align::Center);
    }
    for (double v : yt) {
        const double py = y.map(v, bottom, top);
        page.line(left, py, right, py, grid);
        page.line(left - 2.0, py, left, py, axis);
        page.text(left - 3.0, py - 2.0, tickLabel(v, yt.size() > 1 ? yt[1] - yt[0] : 1.0),
                  kTickStyle, Align::Right);
    }
    if (hasRight) {
        for (double v : y2t) {
            const double py = y2.map(v, bottom, top);
            page.line(right, py, right + 2.0, py, axis);
            page.text(right + 3.0, py - 2.0, tickLabel(v, y2t.size() > 1 ? y2t[1] - y2t[0] : 1.0),
                      kTickStyle);
        }
        page.textVertical(p.x + p.w - 1.0, (bottom + top) / 2, p.y2Label, kLabelStyle);
    }
    page.text((left + right) / 2, p.y + 3.0, p.xLabel, kLabelStyle, Align::Center);
    page.textVertical(p.x + 6.0, (bottom + top) / 2, p.yLabel, kLabelStyle);

    // the curves, clipped to the box
    page.beginClip(left, bottom, right - left, top - bottom);
    if (!x.log || x.lo > 0.0) {
        // labels at the top of their lines, one row lower where they would overlap
        std::vector<std::pair<double, double>> placed;  // x extents of the labels by row
        for (const PlotMarkLine& m : p.marks) {
            const double px = x.map(m.x, left, right);
            page.line(px, bottom, px, top, {0.5, m.color, Dash::Dashed});
            const TextStyle ms{Font::Helvetica, 5.6, m.color};
            const double tw = textWidth(m.label, ms);
            const bool flip = px + 1.5 + tw > right - 1.0;
            const double x0 = flip ? px - 1.5 - tw : px + 1.5;
            std::size_t rowIndex = 0;
            while (rowIndex < placed.size() && x0 < placed[rowIndex].second + 2.0 &&
                   x0 + tw > placed[rowIndex].first - 2.0)
                ++rowIndex;
            if (rowIndex == placed.size())
                placed.emplace_back(x0, x0 + tw);
            else
                placed[rowIndex] = {std::min(placed[rowIndex].first, x0),
                                    std::max(placed[rowIndex].second, x0 + tw)};
            page.text(x0, top - 7.0 - 7.0 * static_cast<double>(rowIndex), m.label, ms);
        }
        for (const PlotSeries& s : p.series) {
            const Axis& ya = s.rightAxis ? y2 : y;
            std::vector<double> px(s.x.size()), py(s.y.size());
            for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
                px[i] = x.map(s.x[i], left, right);
                py[i] = ya.map(s.y[i], bottom, top);
            }
            if (s.line) page.polyline(px, py, s.stroke);
            if (s.markers) page.dots(px, py, s.line ? 1.0 : 1.3, s.stroke.color);
        }
    }
    page.endClip();
    page.rect(left, bottom, right - left, top - bottom, axis);
    if (p.series.empty() && !p.message.empty())
        page.text((left + right) / 2, (bottom + top) / 2, p.message, kLabelStyle, Align::Center);

    // legend: a white box in its corner, a line sample (or a dot) and the name per entry
    std::vector<const PlotSeries*> entries;
    double widest = 0.0;
    for (const PlotSeries& s : p.series)
        if (!s.name.empty()) {
            entries.push_back(&s);
            widest = std::max(widest, textWidth(s.name, kLegendStyle));
        }
    if (entries.empty()) return;
    const double row = 6.6, sample = 11.0;
    const double lw = widest + sample + 7.0, lh = row * static_cast<double>(entries.size()) + 3.0;
    double lx = left + 3.0, ly = top - 3.0 - lh;
    switch (p.legend) {
        case LegendCorner::TopLeft:
            break;
        case LegendCorner::TopRight:
            lx = right - 3.0 - lw;
            break;
        case LegendCorner::BottomRight:
            lx = right - 3.0 - lw;
            ly = bottom + 3.0;
            break;
        case LegendCorner::TopCenter:
            lx = (left + right - lw) / 2;
            break;
    }
    page.fillRect(lx, ly, lw, lh, rgb255(255, 255, 255));
    page.rect(lx, ly, lw, lh, {0.3, rgb255(170, 170, 170), Dash::Solid});
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const PlotSeries& s = *entries[i];
        const double ey = ly + lh - 1.5 - row * (static_cast<double>(i) + 1) + 1.8;
        if (s.line) {
            Stroke st = s.stroke;
            st.widthPt = std::min(st.widthPt, 1.2);
            page.line(lx + 2.0, ey + 1.6, lx + 2.0 + sample - 2.0, ey + 1.6, st);
        }
        if (s.markers || !s.line) page.dot(lx + 1.0 + sample / 2, ey + 1.6, 1.2, s.stroke.color);
        page.text(lx + sample + 3.0, ey, s.name, kLegendStyle);
    }
}

}  // namespace bushing::core::pdf
