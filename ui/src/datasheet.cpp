#include "bushing/ui/datasheet.hpp"

#include <QApplication>
#include <QBuffer>
#include <QFont>
#include <QFontMetricsF>
#include <QHashFunctions>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QPicture>
#include <QWidget>
#include <algorithm>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/errors.hpp"
#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/measured_data.hpp"
#include "bushing/ui/plot_panel.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

namespace {

constexpr double kLeft = kDatasheetMarginPt;
constexpr double kRight = kDatasheetPageWidthPt - kDatasheetMarginPt;
constexpr double kTop = kDatasheetMarginPt;
constexpr double kBottom = kDatasheetPageHeightPt - kDatasheetBodyBottomPt;
constexpr double kWidth = kRight - kLeft;
// The plots are laid out as on a screen this many times their size on paper (their fonts
// and lines shrink by as much): the designer's look at a datasheet's scale.
constexpr double kPlotZoom = 1.4;

const QColor kBlack(0, 0, 0);
const QColor kGrey(90, 90, 90);
const QColor kHeadingColor(0, 60, 110);
const QColor kErrorColor(190, 20, 20);
const QColor kWarningColor(170, 100, 0);

enum class Face { Sans, Bold, Mono };

struct Style {
    Face face = Face::Sans;
    double sizePt = 7.0;
    QColor color = kBlack;
};
const Style kBody{Face::Sans, 7.0, kBlack};
const Style kBold{Face::Bold, 7.0, kBlack};
const Style kHeading{Face::Bold, 9.5, kHeadingColor};
const Style kNote{Face::Sans, 6.5, kGrey};

// The painter draws in points; a font of `pt` points is asked for in the device's pixels
// (the painter scales them once more).
class Fonts {
  public:
    explicit Fonts(double dpi) : dpi_(dpi), device_(&sink_) {
        device_.setResolution(static_cast<int>(dpi));
    }
    QFont font(Face face, double pt) const {
        QFont f(face == Face::Mono ? QStringLiteral("DejaVu Sans Mono")
                                   : QStringLiteral("DejaVu Sans"));
        f.setStyleHint(face == Face::Mono ? QFont::Monospace : QFont::SansSerif);
        f.setBold(face == Face::Bold);
        f.setHintingPreference(QFont::PreferNoHinting);
        f.setKerning(false);
        f.setStyleStrategy(QFont::PreferNoShaping);  // no ligatures: "fi" reads back as "fi"
        f.setPointSizeF(pt * 72.0 / dpi_);
        return f;
    }
    QFont font(const Style& s) const { return font(s.face, s.sizePt); }
    // Metrics in points (the logical pixels of a device of `dpi` at the font asked for).
    QFontMetricsF metrics(const QFont& f) const { return QFontMetricsF(f, &device_); }
    double width(const std::string& text, const Style& s) const;  // markup aware
    double lineHeight(const Style& s) const { return metrics(font(s)).height(); }

  private:
    double dpi_;
    QBuffer sink_;  // the measuring device's output: never written
    mutable QPdfWriter device_;
};

// Runs of text: plain, or a subscript (<sub>...</sub>).
struct Run {
    QString text;
    bool sub = false;
};
std::vector<Run> runsOf(const std::string& text) {
    std::vector<Run> out;
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t open = text.find("<sub>", i);
        if (open == std::string::npos) {
            out.push_back({QString::fromStdString(text.substr(i)), false});
            break;
        }
        if (open > i) out.push_back({QString::fromStdString(text.substr(i, open - i)), false});
        const std::size_t close = text.find("</sub>", open);
        const std::size_t end = close == std::string::npos ? text.size() : close;
        out.push_back({QString::fromStdString(text.substr(open + 5, end - open - 5)), true});
        i = close == std::string::npos ? text.size() : close + 6;
    }
    return out;
}
constexpr double kSubScale = 0.72;

double Fonts::width(const std::string& text, const Style& s) const {
    double w = 0.0;
    for (const Run& r : runsOf(text))
        w += metrics(font(s.face, r.sub ? s.sizePt * kSubScale : s.sizePt))
                 .horizontalAdvance(r.text);
    return w;
}

using Op = std::function<void(QPainter&)>;

struct PageDraft {
    std::vector<Op> ops;
    DatasheetPageBoxes boxes;
};

// Pages filled from the top; a block that does not fit starts a new page. Every text drawn
// is measured and its box kept (the layout tests read them).
class Sheet {
  public:
    explicit Sheet(Fonts& fonts) : fonts_(fonts) { newPage(); }

    double y() const { return y_; }
    void down(double h) { y_ += h; }
    void need(double h) {
        if (y_ + h > kBottom) newPage();
    }
    void newPage() {
        pages_.emplace_back();
        y_ = kTop;
    }
    std::vector<PageDraft>& pages() { return pages_; }
    Fonts& fonts() { return fonts_; }

    // One line of text (markup aware) with its top left at (x, top); returns its width.
    double text(double x, double top, const std::string& text, const Style& s,
                Qt::Alignment align = Qt::AlignLeft) {
        if (text.empty()) return 0.0;  // (a count's unit) nothing drawn, no box
        const double w = fonts_.width(text, s);
        const QFontMetricsF m = fonts_.metrics(fonts_.font(s));
        if (align & Qt::AlignRight) x -= w;
        PageDraft& page = pages_.back();
        page.boxes.text.push_back(QRectF(x, top, w, m.height()));
        const double baseline = top + m.ascent();
        const Fonts& f = fonts_;
        page.ops.push_back([=, &f](QPainter& p) {
            p.setPen(s.color);
            double at = x;
            for (const Run& r : runsOf(text)) {
                const QFont font = f.font(s.face, r.sub ? s.sizePt * kSubScale : s.sizePt);
                p.setFont(font);
                p.drawText(QPointF(at, baseline + (r.sub ? 0.2 * s.sizePt : 0.0)), r.text);
                at += f.metrics(font).horizontalAdvance(r.text);
            }
        });
        return w;
    }
    void rule(double x0, double x1, double y, const QColor& c) {
        pages_.back().ops.push_back([=](QPainter& p) {
            p.setPen(QPen(c, 0.4));
            p.drawLine(QPointF(x0, y), QPointF(x1, y));
        });
    }
    void picture(const QRectF& frame, QPicture picture, QSize logical) {
        pages_.back().boxes.plots.push_back(frame);
        auto pic = std::make_shared<QPicture>(std::move(picture));
        pages_.back().ops.push_back([=](QPainter& p) {
            p.save();
            p.translate(frame.topLeft());
            p.scale(frame.width() / logical.width(), frame.height() / logical.height());
            p.setClipRect(QRectF(0, 0, logical.width(), logical.height()));
            p.drawPicture(0, 0, *pic);
            p.restore();
        });
    }

    void heading(const std::string& title) {
        need(40.0);
        down(6.0);
        text(kLeft, y_, title, kHeading);
        down(fonts_.lineHeight(kHeading) + 1.0);
        rule(kLeft, kRight, y_, kHeadingColor);
        down(4.0);
    }
    // Wrapped text from x over `width`; the cursor moves below it.
    void paragraph(const std::string& t, const Style& s, double x = kLeft, double width = kWidth) {
        const double lead = fonts_.lineHeight(s);
        for (const std::string& l : wrap(t, s, width)) {
            need(lead);
            text(x, y_, l, s);
            y_ += lead;
        }
    }
    // Lines of at most `width` points: broken at blanks, a word longer than a line at any
    // character (markup is kept whole).
    std::vector<std::string> wrap(const std::string& t, const Style& s, double width) const {
        std::vector<std::string> lines;
        std::string line;
        std::size_t i = 0;
        while (i < t.size()) {
            std::size_t j = t.find(' ', i);
            if (j == std::string::npos) j = t.size();
            const std::string word = t.substr(i, j - i);
            i = j + 1;
            const std::string candidate = line.empty() ? word : line + " " + word;
            if (fonts_.width(candidate, s) <= width || line.empty()) {
                line = candidate;
            } else {
                lines.push_back(line);
                line = word;
            }
            while (fonts_.width(line, s) > width && line.size() > 1) {
                std::size_t cut = line.size();
                while (cut > 1 && fonts_.width(line.substr(0, cut), s) > width) {
                    --cut;
                    while (cut > 1 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;
                }
                lines.push_back(line.substr(0, cut));
                line = line.substr(cut);
            }
        }
        if (!line.empty() || lines.empty()) lines.push_back(line);
        return lines;
    }

  private:
    Fonts& fonts_;
    std::vector<PageDraft> pages_;
    double y_ = kTop;
};

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    for (std::size_t p = 0; p < text.size();) {
        std::size_t e = text.find('\n', p);
        if (e == std::string::npos) e = text.size();
        lines.push_back(text.substr(p, e - p));
        p = e + 1;
    }
    return lines;
}

// The monospaced size at which the longest of `lines` fits `width`, at most `maxPt`.
double monoSize(Fonts& fonts, const std::vector<std::string>& lines, double width, double maxPt) {
    double widest = 0.0;
    for (const std::string& l : lines)
        widest = std::max(widest, fonts.width(l, {Face::Mono, 10.0}));
    return widest <= 0.0 ? maxPt : std::min(maxPt, 10.0 * width / widest * 0.995);
}

void drawTitle(Sheet& sheet, const core::DatasheetContent& c) {
    const Style title{Face::Bold, 15.0, kBlack};
    for (const std::string& l : sheet.wrap(c.title, title, kWidth)) {
        sheet.text(kLeft, sheet.y(), l, title);
        sheet.down(sheet.fonts().lineHeight(title));
    }
    sheet.down(2.0);
    sheet.paragraph(c.subtitle, kNote);
    sheet.paragraph(c.unitsNote, kNote);
}

// One direction's inputs in a column at x of width w; returns the height used.
double drawInputs(Sheet& sheet, double x, double top, double w, const core::DatasheetDirection& d,
                  bool draw) {
    Fonts& f = sheet.fonts();
    const double lead = f.lineHeight(kBody) + 0.6;
    double y = top;
    if (draw) {
        const double nameW = sheet.text(x, y, d.members, kBold);
        const double typeX = x + nameW + f.width("  ", kBold);
        // the type shrinks to its column when it is long
        Style s = kNote;
        while (f.width(d.type, s) > x + w - typeX && s.sizePt > 4.5) s.sizePt -= 0.25;
        sheet.text(typeX, y + (f.lineHeight(kBold) - f.lineHeight(s)) * 0.75, d.type, s);
    }
    y += f.lineHeight(kBold) + 1.5;
    double symbolW = 0.0, valueW = 0.0;
    for (const core::DatasheetInput& in : d.inputs) {
        symbolW = std::max(symbolW, f.width(in.symbolHtml, kBody));
        valueW = std::max(valueW, f.width(in.value, kBody));
    }
    const double valueRight = x + symbolW + 6.0 + valueW;
    for (const core::DatasheetInput& in : d.inputs) {
        if (draw) {
            sheet.text(x, y, in.symbolHtml, kBody);
            sheet.text(valueRight, y, in.value, kBody, Qt::AlignRight);
            const double unitW = sheet.text(valueRight + 3.0, y + 0.4, in.unit, kNote);
            if (in.assumed)
                sheet.text(valueRight + 3.0 + unitW + f.width("  ", kNote), y + 0.4, "assumed",
                           kNote);
        }
        y += lead;
    }
    return y - top;
}

void drawInputTables(Sheet& sheet, const core::DatasheetContent& c) {
    const std::size_t perRow = 4;
    const double colW = kWidth / static_cast<double>(perRow);
    for (std::size_t r = 0; r < c.directions.size(); r += perRow) {
        double tallest = 0.0;
        const std::size_t end = std::min(c.directions.size(), r + perRow);
        for (std::size_t i = r; i < end; ++i)
            tallest =
                std::max(tallest, drawInputs(sheet, 0, 0, colW - 8.0, c.directions[i], false));
        sheet.need(tallest);
        for (std::size_t i = r; i < end; ++i)
            drawInputs(sheet, kLeft + colW * static_cast<double>(i - r), sheet.y(), colW - 8.0,
                       c.directions[i], true);
        sheet.down(tallest + 3.0);
    }
    for (const std::string& n : c.notes) sheet.paragraph(n, kNote);
}

void drawFindings(Sheet& sheet, const core::DatasheetContent& c) {
    if (c.findings.empty()) {
        sheet.paragraph(c.noFindings, kBody);
        return;
    }
    const double tagW = std::max(sheet.fonts().width("Warning", kBold), 0.0) + 6.0;
    for (const core::DatasheetFinding& i : c.findings) {
        sheet.need(sheet.fonts().lineHeight(kBody));
        sheet.text(kLeft, sheet.y(), i.error ? "Error" : "Warning",
                   {Face::Bold, 7.0, i.error ? kErrorColor : kWarningColor});
        sheet.paragraph(i.text, kBody, kLeft + tagW, kWidth - tagW);
    }
}

// The designer's five plots of the evaluation: the loops wide beside the static curve,
// then the two sweeps and the amplitude dependence.
void drawPlots(Sheet& sheet, const core::DatasheetContent& c, double reserveBelow) {
    // the plots are the designer's own, fed as the window feeds them; their fonts (from
    // the parent) draw no ligatures, so their text reads back letter for letter
    QWidget holder;
    QFont unshaped = holder.font();
    unshaped.setStyleStrategy(QFont::PreferNoShaping);
    holder.setFont(unshaped);
    auto& panel = *new PlotPanel(&holder);
    std::vector<MeasuredFile> files;
    for (std::size_t i = 0; i < c.evaluation.options.measured.size(); ++i) {
        const auto& data = c.evaluation.options.measured[i];
        if (!data) continue;
        MeasuredFile f;
        f.reference.path = data->source;
        f.reference.direction = c.evaluation.direction;
        f.resolvedPath = QString::fromStdString(data->source);
        f.data = data;
        f.index = static_cast<int>(i);
        files.push_back(std::move(f));
    }
    panel.setMeasured(std::move(files));
    Evaluation e;
    static_cast<core::Evaluation&>(e) = c.evaluation;
    panel.showEvaluation(e, nullptr);
    const std::vector<PlotView*> plots = panel.plots();  // loops, |K*|, delta, static, amplitude

    const double plotsH = std::clamp(kBottom - sheet.y() - reserveBelow, 340.0, 480.0);
    sheet.need(plotsH);
    const double top = sheet.y(), rowTop = plotsH * 0.53, rowBottom = plotsH - rowTop;
    const double w = kWidth, gap = 6.0;
    const QRectF cells[5] = {{kLeft, top, w * 0.6, rowTop},                         // loops
                             {kLeft, top + rowTop, w / 3, rowBottom},               // |K*|
                             {kLeft + w / 3, top + rowTop, w / 3, rowBottom},       // loss angle
                             {kLeft + w * 0.6, top, w * 0.4, rowTop},               // static curve
                             {kLeft + 2 * w / 3, top + rowTop, w / 3, rowBottom}};  // amplitude
    for (std::size_t i = 0; i < 5; ++i) {
        const QRectF frame = cells[i].adjusted(i == 0 || i == 1 ? 0 : gap / 2, 0,
                                               i == 3 || i == 4 ? 0 : -gap / 2, -4.0);
        const QSize logical(static_cast<int>(frame.width() * kPlotZoom * 96.0 / 72.0),
                            static_cast<int>(frame.height() * kPlotZoom * 96.0 / 72.0));
        sheet.picture(frame, plots[i]->picture(logical), logical);
    }
    sheet.down(plotsH);
}

void drawMono(Sheet& sheet, const std::vector<std::string>& lines, double size) {
    const Style s{Face::Mono, size, kBlack};
    const double lead = sheet.fonts().lineHeight(s);  // the lines touch, never overlap
    for (const std::string& l : lines) {
        sheet.need(lead);
        if (!l.empty()) sheet.text(kLeft, sheet.y(), l, s);
        sheet.down(lead);
    }
}

// Monospaced lines in two columns, the left filled first on each page (balanced when all
// fit); the size is the largest up to `maxSize` at which the longest line fits a column.
void drawMonoColumns(Sheet& sheet, const std::vector<std::string>& lines, double maxSize) {
    const double gap = 12.0, colW = (kWidth - gap) / 2;
    const double size = monoSize(sheet.fonts(), lines, colW, maxSize);
    const Style s{Face::Mono, size, kBlack};
    const double lead = sheet.fonts().lineHeight(s);
    std::size_t next = 0;
    while (next < lines.size()) {
        sheet.need(2 * lead);
        const auto fit = static_cast<std::size_t>((kBottom - sheet.y()) / lead);
        const std::size_t left = std::min(fit, lines.size() - next);
        const std::size_t perColumn =
            lines.size() - next <= 2 * fit ? (lines.size() - next + 1) / 2 : left;
        double used = 0.0;
        for (int col = 0; col < 2 && next < lines.size(); ++col) {
            double y = sheet.y();
            for (std::size_t k = 0; k < perColumn && next < lines.size(); ++k, ++next) {
                if (!lines[next].empty()) sheet.text(kLeft + col * (colW + gap), y, lines[next], s);
                y += lead;
            }
            used = std::max(used, y - sheet.y());
        }
        sheet.down(used);
        if (next < lines.size()) sheet.newPage();
    }
}

void drawDerived(Sheet& sheet, const core::DatasheetDirection& d) {
    Fonts& f = sheet.fonts();
    const core::DerivedParameters& dp = d.derived;
    const double lead = f.lineHeight(kBody);
    const Style cell{Face::Sans, 6.3, kBlack};
    const Style head{Face::Bold, 6.3, kBlack};
    const double rowH = f.lineHeight(cell) + 0.3;
    const std::size_t rows = dp.branches.empty() ? 0 : dp.branches.size() - 1;
    const std::size_t half = (rows + 1) / 2;
    // the block stays on one page: its header, lines and branch table
    double height = f.lineHeight(kBold) + 2.0 + lead;
    for (const std::string& l : dp.lines)
        height += lead * static_cast<double>(sheet.wrap(l, kBody, kWidth - 10.0).size());
    if (rows > 0) height += rowH * static_cast<double>(half + 1) + 2.0;
    sheet.need(height);
    const double nameW = sheet.text(kLeft, sheet.y(), d.members, kBold);
    sheet.text(kLeft + nameW + f.width("  ", kBold), sheet.y() + 0.5, d.type, kNote);
    sheet.down(f.lineHeight(kBold) + 1.0);
    if (dp.lines.empty()) {
        sheet.paragraph("does not calibrate: see the validity findings", kBody, kLeft + 10.0);
        sheet.down(3.0);
        return;
    }
    for (const std::string& l : dp.lines) sheet.paragraph(l, kBody, kLeft + 10.0, kWidth - 10.0);
    if (rows > 0) {
        // the Maxwell branches in two halves side by side, right-aligned columns
        const double halfW = (kWidth - 10.0) / 2;
        const double colRight[] = {0.06, 0.38, 0.72, 0.95};
        for (int side = 0; side < 2; ++side) {
            const double x0 = kLeft + 10.0 + side * halfW;
            double y = sheet.y();
            for (std::size_t col = 0; col < 4; ++col)
                sheet.text(x0 + colRight[col] * halfW, y, dp.branches[0][col], head,
                           Qt::AlignRight);
            y += rowH;
            for (std::size_t r = side * half; r < std::min(rows, (side + 1) * half); ++r) {
                for (std::size_t col = 0; col < 4; ++col)
                    sheet.text(x0 + colRight[col] * halfW, y, dp.branches[r + 1][col], cell,
                               Qt::AlignRight);
                y += rowH;
            }
        }
        sheet.down(rowH * static_cast<double>(half + 1));
    }
    sheet.down(4.0);
}

// The date as the PDF's CreationDate wants it: "2026-12-18T22:50:00Z" -> "20261218225000".
QByteArray pdfDigits(const std::string& iso) {
    QByteArray digits;
    for (char ch : iso)
        if (ch >= '0' && ch <= '9') digits += ch;
    if (digits.size() < 8) return {};
    digits = digits.left(14);
    while (digits.size() < 14) digits += '0';
    return digits;
}

}  // namespace

DatasheetPdf renderDatasheet(const core::DatasheetContent& c) {
    const double dpi = QPicture().logicalDpiY();  // the plots' pictures are recorded at it
    Fonts fonts(dpi);
    Sheet sheet(fonts);

    drawTitle(sheet, c);
    sheet.heading("Inputs (calibration points)");
    drawInputTables(sheet, c);
    sheet.heading("Validity findings");
    drawFindings(sheet, c);

    sheet.heading(c.plotsHeading);
    const std::vector<std::string> deviation = linesOf(c.deviation);
    const double devSize =
        c.deviationIsTable ? monoSize(fonts, deviation, kWidth, 5.8) : kBody.sizePt;
    const double deviationH = c.deviationHeading.empty()
                                  ? 0.0
                                  : 34.0 + static_cast<double>(deviation.size()) *
                                               fonts.lineHeight({Face::Mono, devSize, kBlack});
    drawPlots(sheet, c, deviationH);
    if (!c.deviationHeading.empty()) {
        sheet.heading(c.deviationHeading);
        sheet.paragraph(c.deviationFiles, kNote);
        if (c.deviationIsTable)
            drawMono(sheet, deviation, devSize);
        else
            sheet.paragraph(c.deviation, kBody);
    }

    // page 2: the model and the FIELD statements
    sheet.newPage();
    sheet.heading(c.derivedHeading);
    for (const core::DatasheetDirection& d : c.directions) drawDerived(sheet, d);
    sheet.heading(c.fieldHeading);
    if (c.fieldText.empty())
        sheet.paragraph(c.fieldMessage, kBody);
    else
        drawMonoColumns(sheet, linesOf(c.fieldText), 6.2);

    // footers: the name cut to leave room for the page number
    std::vector<PageDraft>& pages = sheet.pages();
    const double footerTop =
        kDatasheetPageHeightPt - kDatasheetFooterPt - fonts.metrics(fonts.font(kNote)).ascent();
    for (std::size_t i = 0; i < pages.size(); ++i) {
        const std::string number =
            "page " + std::to_string(i + 1) + " of " + std::to_string(pages.size());
        const double numberW = fonts.width(number, kNote);
        const std::string name = sheet.wrap(c.footer, kNote, kWidth - numberW - 24.0).front();
        for (const auto& [text, x, align] :
             {std::tuple{name, kLeft, Qt::AlignLeft}, std::tuple{number, kRight, Qt::AlignRight}}) {
            const double w = fonts.width(text, kNote);
            const double left = align == Qt::AlignRight ? x - w : x;
            pages[i].boxes.text.push_back(
                QRectF(left, footerTop, w, fonts.metrics(fonts.font(kNote)).height()));
            const QFont font = fonts.font(kNote);
            const double baseline = footerTop + fonts.metrics(font).ascent();
            const QString t = QString::fromStdString(text);
            pages[i].ops.push_back([=](QPainter& p) {
                p.setPen(kNote.color);
                p.setFont(font);
                p.drawText(QPointF(left, baseline), t);
            });
        }
    }

    DatasheetPdf out;
    QBuffer buffer(&out.bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setResolution(static_cast<int>(dpi));
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                         QMarginsF(0, 0, 0, 0), QPageLayout::Point));
        writer.setTitle(QString::fromStdString(c.title));
        writer.setCreator(QString::fromStdString(c.creator));
        QPainter painter(&writer);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setRenderHint(QPainter::TextAntialiasing);
        for (std::size_t i = 0; i < pages.size(); ++i) {
            if (i > 0) writer.newPage();
            painter.save();
            painter.scale(dpi / 72.0, dpi / 72.0);
            for (const Op& op : pages[i].ops) op(painter);
            painter.restore();
            out.pages.push_back(pages[i].boxes);
        }
        painter.end();
    }
    buffer.close();
    // the same content gives the same bytes: Qt dates the file now; the sheet's date (or
    // none) replaces it, digit for digit, so the cross-reference offsets stay right
    const QByteArray digits = pdfDigits(c.issued);
    for (const char* key : {"/CreationDate (D:", "/ModDate (D:"}) {
        const qsizetype at = out.bytes.indexOf(key);
        if (at < 0) continue;
        const qsizetype start = at + static_cast<qsizetype>(std::strlen(key));
        for (qsizetype i = 0; i < 14 && start + i < out.bytes.size(); ++i)
            out.bytes[start + i] = digits.isEmpty() ? '0' : digits[i];
    }
    return out;
}

QByteArray datasheetPdf(const core::Design& design, const core::DatasheetOptions& options) {
    return renderDatasheet(core::datasheetContent(design, options)).bytes;
}

void writeDatasheetPdf(const DatasheetPdf& sheet, const std::filesystem::path& path) {
    core::writeFileAtomically(path.string(), sheet.bytes.toStdString());
}

void writeDatasheetPdf(const core::Design& design, const core::DatasheetOptions& options,
                       const std::filesystem::path& path) {
    writeDatasheetPdf(renderDatasheet(core::datasheetContent(design, options)), path);
}

struct OffscreenApplication::State {
    int argc = 1;
    char name[12] = "bushing-cli";
    char* argv[2] = {name, nullptr};
    std::unique_ptr<QApplication> app;
};

OffscreenApplication::OffscreenApplication() {
    if (QCoreApplication::instance()) return;
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    // one hash order: the PDF's font subsets are named and ordered alike on every run, so
    // the same sheet gives the same bytes
    if (!qEnvironmentVariableIsSet("QT_HASH_SEED")) QHashSeed::setDeterministicGlobalSeed();
    state_ = std::make_unique<State>();
    state_->app = std::make_unique<QApplication>(state_->argc, state_->argv);
}

OffscreenApplication::~OffscreenApplication() = default;

}  // namespace bushing::ui
