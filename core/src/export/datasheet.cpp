#include "bushing/core/export/datasheet.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"
#include "pdf_writer.hpp"

namespace bushing::core {

namespace {

using pdf::Align;
using pdf::Font;
using pdf::Page;
using pdf::Rgb;
using pdf::rgb255;
using pdf::TextStyle;

std::string n(double v) {
    return formatNumber(v);
}

std::string sig(double v, int digits) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string fixed(double v, int decimals) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

// The Maxwell branches the solver realises (as `bushing-cli calibrate` lists them): the
// fractional-kv spring-pot runs as the realisation of its law in the solver.
ViscousNetwork solverNetwork(const ModelParameters& p, Routine r) {
    if (r == Routine::FractionalKelvinVoigt)
        return realizeFractionalLaw(p.viscousLaw, p.realization);
    return p.viscous;
}

}  // namespace

DerivedParameters derivedParameters(Direction direction, const DirectionDesign& d) {
    DerivedParameters out;
    const CalibrationResult c = calibrate(d);
    if (!c.ok()) return out;
    const bool rot = isRotational(direction);
    const DirectionUnits u = directionUnitsFor(rot, UnitText::Unicode);
    const std::string& xu = u.displacement;
    const std::string& ku = u.stiffness;
    const std::string cubic = unitLabel(UnitKind::Cubic, rot, UnitText::Unicode);
    const ModelParameters& p = c.parameters;
    auto& lines = out.lines;
    if (d.type == BushingType::Linear) {
        const LinearInputs& l = d.linear;
        const double cd = l.dampingNsPerMm();
        const double w = hzToRadPerS(l.frequencyHz);
        lines.push_back("linear: k = " + n(l.kNPerMm) + " " + ku + ", c = " + sig(cd, 6) + " " +
                        u.damping +
                        (l.byLossAngle ? " (from a loss angle of " + n(l.lossAngleDeg) +
                                             "\u00b0 at " + n(l.frequencyHz) + " Hz)"
                                       : std::string()));
        lines.push_back("K*(\u03c9) = k + i\u03c9c: |K*| = " +
                        sig(std::abs(std::complex<double>(l.kNPerMm, w * cd)), 6) + " " + ku +
                        ", loss angle " + fixed(radToDeg(std::atan2(w * cd, l.kNPerMm)), 4) +
                        "\u00b0 at " + n(l.frequencyHz) + " Hz");
        return out;
    }
    if (d.type == BushingType::Hydro) {
        const HydroInputs& h = d.hydro;
        const std::string mass = u.force + "\u00b7s\u00b2/" + xu;
        lines.push_back("hydro: k<sub>static</sub> = " + n(h.kStaticNPerMm) + " " + ku +
                        ", k<sub>high</sub> = " + n(h.kHighNPerMm) + " " + ku + ", peak " +
                        n(h.peakLossAngleDeg) + "\u00b0 at " + n(h.peakFrequencyHz) + " Hz");
        lines.push_back("fluid: k<sub>b</sub> = " + sig(p.hydro.kBulgeNPerMm, 6) + " " + ku +
                        ", track mass m = " + sig(p.hydro.massNs2PerMm, 6) + " " + mass +
                        ", damping c = " + sig(p.hydro.dampingNsPerMm, 6) + " " + u.damping);
        double fHz = 0.0, deg = 0.0;
        hydroLossPeak(h.kStaticNPerMm, p.hydro, fHz, deg);
        lines.push_back("reproduced loss-angle peak: " + fixed(deg, 4) + "\u00b0 at " +
                        sig(fHz, 6) + " Hz");
        return out;
    }
    const CalibrationInputs& in = d.calibration;
    lines.push_back("elastic: K = " + n(p.elastic.kNPerMm) + " " + ku + ", x<sub>1</sub> = " +
                    n(p.elastic.x1Mm) + " " + xu + ", x<sub>2</sub> = " + n(p.elastic.x2Mm) + " " +
                    xu + ", c<sub>1</sub> = " + n(p.elastic.c1NPerMm3) + " " + cubic +
                    ", c<sub>2</sub> = " + n(p.elastic.c2NPerMm3) + " " + cubic +
                    ", K<sub>max</sub> = " + n(p.elastic.kmaxNPerMm) + " " + ku);
    lines.push_back("K<sub>e</sub> at x<sub>0</sub> = " + fixed(c.elasticStiffnessNPerMm, 3) + " " +
                    ku);
    lines.push_back("friction: F<sub>f,max</sub> = " + fixed(p.friction.ffmaxN, 4) + " " + u.force +
                    ", x<sub>2</sub> = " + fixed(p.friction.x2Mm, 6) + " " + xu);
    lines.push_back("viscous: K<sub>v</sub>(\u03c9) = b (i\u03c9)^\u03b1 with \u03b1 = " +
                    fixed(p.viscousLaw.alpha, 6) + ", b = " + fixed(p.viscousLaw.bNsAlphaPerMm, 6) +
                    " " + u.force + "\u00b7s^\u03b1/" + xu);
    const ViscousNetwork net = solverNetwork(p, d.routine);
    const int count = p.realization.branchCount;
    const std::string band = n(p.realization.fLowHz) + "\u2013" + n(p.realization.fHighHz) +
                             " Hz (exact at " + n(p.realization.anchorHz) + " Hz)";
    if (p.variableFrequency) {
        lines.push_back(
            "variable frequency: one Maxwell branch following the excitation "
            "frequency (from f<sub>cal</sub> = " +
            n(p.vfInitialFrequencyHz) + " Hz); the FIELD carries " + std::to_string(count) +
            " branches and the band " + band + ", which this routine does not use");
    } else {
        std::string r = "realised by " + std::to_string(count) + " Maxwell branches over " + band;
        if (net.branches.size() != static_cast<std::size_t>(count))
            r += "; " + std::to_string(net.branches.size()) +
                 " carry weight, the others are dropped";
        lines.push_back(r + "; c<sub>v</sub> = " + sig(net.cvNsPerMm, 6) + " " + u.damping);
        if (d.routine == Routine::FractionalKelvinVoigt)
            lines.push_back(
                "(the designer evaluates the spring-pot exactly; the solver runs this "
                "network)");
        out.branches.push_back({"i", "k [" + ku + "]", "c [" + u.damping + "]", "\u03c4 [s]"});
        for (std::size_t i = 0; i < net.branches.size(); ++i) {
            const MaxwellBranch& b = net.branches[i];
            out.branches.push_back(
                {std::to_string(i + 1), sig(b.kNPerMm, 6), sig(b.cNsPerMm, 6), sig(b.tauS(), 4)});
        }
    }
    const Model m(p);
    const LoopResult qs = simulateSteadyLoop(m, in.amplitudeMm, in.qsFrequencyHz);
    const LoopResult dy = simulateSteadyLoop(m, in.amplitudeMm, in.frequencyHz);
    lines.push_back("reproduced by time-domain loops at x<sub>0</sub> = " + n(in.amplitudeMm) +
                    " " + xu + ": f<sub>qs</sub> = " + n(in.qsFrequencyHz) +
                    " Hz: K = " + fixed(qs.harmonic.kDynNPerMm, 3) + " " + ku + ", loss angle " +
                    fixed(qs.harmonic.lossAngleDeg, 4) + "\u00b0; f<sub>cal</sub> = " +
                    n(in.frequencyHz) + " Hz: K = " + fixed(dy.harmonic.kDynNPerMm, 3) + " " + ku +
                    ", loss angle " + fixed(dy.harmonic.lossAngleDeg, 4) + "\u00b0");
    return out;
}

namespace {

// ---- layout ----

constexpr double kLeft = 36.0, kRight = pdf::kA4WidthPt - 36.0;
constexpr double kTop = pdf::kA4HeightPt - 36.0, kBottom = 40.0;
const Rgb kBlack = rgb255(0, 0, 0);
const Rgb kGrey = rgb255(90, 90, 90);
const TextStyle kBody{Font::Helvetica, 7.0, kBlack};
const TextStyle kBold{Font::HelveticaBold, 7.0, kBlack};
const TextStyle kHeading{Font::HelveticaBold, 9.5, rgb255(0, 60, 110)};
const TextStyle kNote{Font::Helvetica, 6.5, kGrey};

// Lines of at most `width` points: broken at blanks, a word longer than a line at any
// character (markup is kept whole).
std::vector<std::string> wrap(const std::string& text, const TextStyle& s, double width) {
    std::vector<std::string> lines;
    std::string line;
    std::size_t i = 0;
    while (i < text.size()) {
        std::size_t j = text.find(' ', i);
        if (j == std::string::npos) j = text.size();
        const std::string word = text.substr(i, j - i);
        i = j + 1;
        const std::string candidate = line.empty() ? word : line + " " + word;
        if (pdf::textWidth(candidate, s) <= width || line.empty()) {
            line = candidate;
        } else {
            lines.push_back(line);
            line = word;
        }
        // a single word wider than the line: cut it (UTF-8 sequences kept whole)
        while (pdf::textWidth(line, s) > width && line.size() > 1) {
            std::size_t cut = line.size();
            while (cut > 1 && pdf::textWidth(line.substr(0, cut), s) > width) {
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

// Pages filled from the top; a block that does not fit starts a new page.
class Sheet {
  public:
    explicit Sheet(std::string footer) : footer_(std::move(footer)) { newPage(); }

    Page& page() { return *page_; }
    double y() const { return y_; }
    void down(double h) { y_ -= h; }
    // Starts a new page unless `h` points fit below the cursor.
    void need(double h) {
        if (y_ - h < kBottom) newPage();
    }
    void newPage() {
        page_ = &doc_.addPage();
        y_ = kTop;
    }
    void heading(const std::string& text) {
        need(40.0);
        y_ -= 12.0;
        page_->text(kLeft, y_, text, kHeading);
        y_ -= 3.0;
        page_->line(kLeft, y_, kRight, y_, {0.4, kHeading.color, pdf::Dash::Solid});
        y_ -= 9.0;
    }
    // Wrapped text from x over `width`; the cursor moves below it.
    void paragraph(const std::string& text, const TextStyle& s, double x = kLeft,
                   double width = kRight - kLeft) {
        for (const std::string& l : wrap(text, s, width)) {
            need(s.sizePt * 1.3);
            page_->text(x, y_, l, s);
            y_ -= s.sizePt * 1.3;
        }
    }
    void mono(const std::string& text, double size) {
        const TextStyle s{Font::Courier, size, kBlack};
        std::size_t p = 0;
        while (p <= text.size()) {
            std::size_t e = text.find('\n', p);
            if (e == std::string::npos) e = text.size();
            const std::string line = text.substr(p, e - p);
            p = e + 1;
            if (line.empty() && p > text.size()) break;
            need(size * 1.18);
            page_->text(kLeft, y_, line, s);
            y_ -= size * 1.18;
        }
    }
    // Monospaced lines in two columns, the left filled first on each page; the size is
    // the largest up to `maxSize` at which the longest line fits a column.
    void monoColumns(const std::string& text, double maxSize) {
        std::vector<std::string> lines;
        std::size_t longest = 1;
        for (std::size_t p = 0; p < text.size();) {
            std::size_t e = text.find('\n', p);
            if (e == std::string::npos) e = text.size();
            lines.push_back(text.substr(p, e - p));
            longest = std::max(longest, e - p);
            p = e + 1;
        }
        const double gap = 12.0, colW = (kRight - kLeft - gap) / 2;
        const double size = std::min(maxSize, colW / (0.6 * static_cast<double>(longest)));
        const double lead = size * 1.18;
        const TextStyle s{Font::Courier, size, kBlack};
        std::size_t next = 0;
        while (next < lines.size()) {
            need(2 * lead);
            const auto fit = static_cast<std::size_t>((y_ - kBottom) / lead);
            const std::size_t left = std::min(fit, lines.size() - next);
            // balance the two columns when everything fits on this page
            const std::size_t perColumn =
                lines.size() - next <= 2 * fit ? (lines.size() - next + 1) / 2 : left;
            double used = 0.0;
            for (int col = 0; col < 2 && next < lines.size(); ++col) {
                double y = y_;
                for (std::size_t k = 0; k < perColumn && next < lines.size(); ++k, ++next) {
                    page_->text(kLeft + col * (colW + gap), y, lines[next], s);
                    y -= lead;
                }
                used = std::max(used, y_ - y);
            }
            y_ -= used;
            if (next < lines.size()) newPage();
        }
    }
    pdf::Document& finish() {
        const std::size_t count = doc_.pageCount();
        for (std::size_t i = 0; i < count; ++i) {
            Page& pg = doc_.page(i);
            // the footer's name cut to leave room for the page number
            pg.text(kLeft, 22.0, wrap(footer_, kNote, kRight - kLeft - 60.0).front(), kNote);
            pg.text(kRight, 22.0, "page " + std::to_string(i + 1) + " of " + std::to_string(count),
                    kNote, Align::Right);
        }
        return doc_;
    }

  private:
    pdf::Document doc_;
    Page* page_ = nullptr;
    double y_ = kTop;
    std::string footer_;
};

// ---- what the sheet shows ----

// A direction with inputs of its own and the directions that are the same bushing.
struct Group {
    Direction direction = Direction::X;
    std::vector<Direction> members;  // direction first, then its same_as followers
    const DirectionDesign* design = nullptr;
};

std::vector<Group> groupsOf(const Design& d) {
    std::vector<Group> out;
    for (Direction dir : kAllDirections) {
        const auto it = d.directions.find(dir);
        if (it == d.directions.end()) continue;
        Group g{dir, {dir}, &it->second};
        for (Direction other : kAllDirections) {
            const auto s = d.sameAs.find(other);
            if (s != d.sameAs.end() && s->second == dir) g.members.push_back(other);
        }
        out.push_back(g);
    }
    return out;
}

std::string memberNames(const Group& g) {
    std::string s;
    for (Direction m : g.members) s += (s.empty() ? "" : " = ") + std::string(directionName(m));
    return s;
}

std::string typeText(const DirectionDesign& d) {
    std::string s(bushingTypeName(d.type));
    if (d.type == BushingType::Rubber) s += ", routine " + std::string(routineName(d.routine));
    return s;
}

// One direction's inputs: symbol, value, unit per row. Returns the height used.
double drawInputs(Page& page, double x, double y, double w, const Group& g) {
    const DirectionDesign& d = *g.design;
    const bool rot = isRotational(g.direction);
    page.text(x, y, memberNames(g), kBold);
    page.text(x + pdf::textWidth(memberNames(g) + "  ", kBold), y, typeText(d), kNote);
    double row = y - 9.5;
    const double valueRight = x + std::min(0.5 * w, 62.0);
    for (const InputDef& in : designInputs()) {
        if (in.type != d.type || !inputUsed(d, in)) continue;
        page.text(x, row, std::string(in.symbolHtml), kBody);
        const double v = in.get(d);
        page.text(valueRight, row, in.count ? std::to_string(static_cast<int>(v)) : n(v), kBody,
                  Align::Right);
        const std::string unit = unitLabel(in.unit, rot, UnitText::Unicode);
        page.text(valueRight + 3.0, row, unit, kNote);
        if (d.originOf(std::string(in.key)) == InputOrigin::Assumed)
            page.text(valueRight + 3.0 + pdf::textWidth(unit + "  ", kNote), row, "assumed", kNote);
        row -= 8.6;
    }
    return y - row;
}

Rgb palette(int i) {
    static const Rgb colors[] = {rgb255(0, 114, 178),   rgb255(213, 94, 0),  rgb255(0, 158, 115),
                                 rgb255(204, 121, 167), rgb255(230, 159, 0), rgb255(86, 180, 233),
                                 rgb255(0, 0, 0)};
    return colors[((i % 7) + 7) % 7];
}
// The designer's colour of the i-th amplitude (loop_plot.cpp): light blue, blue, green, ...
Rgb amplitudeColor(std::size_t i) {
    static const int order[] = {5, 0, 2, 1, 3, 4, 6};
    return palette(order[i % 7]);
}

constexpr double kModelWidthPt = 0.9;
const Rgb kMeasuredColor = rgb255(120, 120, 120);

std::string loopName(double frequencyHz, double amplitude, const std::string& unit) {
    return sig(frequencyHz, 4) + " Hz, " + sig(amplitude, 4) + " " + unit;
}

// At most `count` evenly spread indices of [begin, end].
std::vector<std::size_t> thinned(std::size_t begin, std::size_t end, std::size_t count) {
    std::vector<std::size_t> out;
    if (end < begin) return out;
    const std::size_t total = end - begin + 1;
    const std::size_t stride = std::max<std::size_t>(1, (total + count - 1) / count);
    for (std::size_t i = begin; i <= end; i += stride) out.push_back(i);
    return out;
}

const char* kNoModel = "no model: see the validity findings";

pdf::PlotSpec loopPlot(const Evaluation& e) {
    pdf::PlotSpec p;
    p.title = "Hysteresis loops (steady state)";
    p.xLabel = e.titles.displacement;
    p.yLabel = e.titles.force;
    p.symmetricX = p.symmetricY = true;
    const std::string& unit = e.titles.displacementUnit;
    for (const MeasuredModel& mm : e.measured)
        for (std::size_t j = 0; j < mm.data->loops.size(); ++j) {
            const MeasuredLoop& l = mm.data->loops[j];
            pdf::PlotSeries s;
            s.name = p.series.empty() ? "measured (steady cycles)" : "";
            s.line = false;
            s.markers = true;
            s.stroke.color = kMeasuredColor;
            for (std::size_t k :
                 thinned(l.steadyBegin, std::min(l.steadyEnd, l.forceN.size() - 1), 240)) {
                s.x.push_back(l.displacementMm[k]);
                s.y.push_back(l.forceN[k]);
            }
            p.series.push_back(std::move(s));
            if (j < mm.loops.size()) {
                pdf::PlotSeries m;
                m.name = j == 0 ? "model at the tests" : "";
                m.x = l.periodDisplacementMm;
                m.y = mm.loops[j].periodForceN;
                m.stroke = {0.6, rgb255(0, 0, 0), pdf::Dash::Solid};
                p.series.push_back(std::move(m));
            }
        }
    if (!e.ok()) {
        p.message = kNoModel;
        return p;
    }
    if (e.loops.size() > kQsLoopIndex) {
        const LoopResult& q = e.loops[kQsLoopIndex];
        pdf::PlotSeries s;
        s.name = loopName(q.frequencyHz, q.amplitudeMm, unit) + " (quasi-static)";
        s.x = q.displacementMm;
        s.y = q.forceN;
        s.stroke = {0.8, rgb255(60, 60, 60), pdf::Dash::Dotted};
        p.series.push_back(std::move(s));
    }
    for (std::size_t i = 0; i < e.curves.loops.size(); ++i) {
        const LoopResult& l = e.curves.loops[i];
        pdf::PlotSeries s;
        s.name = loopName(l.frequencyHz, l.amplitudeMm, unit);
        s.x = l.displacementMm;
        s.y = l.forceN;
        s.stroke = {kModelWidthPt, amplitudeColor(i), pdf::Dash::Solid};
        p.series.push_back(std::move(s));
    }
    if (e.compare)
        for (std::size_t i = 0; i < e.compare->loops.size(); ++i) {
            const LoopResult& l = e.compare->loops[i];
            pdf::PlotSeries s;
            s.name = i == 0 ? "dashed: " + std::string(routineName(e.compare->routine)) : "";
            s.x = l.displacementMm;
            s.y = l.forceN;
            s.stroke = {0.7, amplitudeColor(i), pdf::Dash::Dashed};
            p.series.push_back(std::move(s));
        }
    return p;
}

// Measured |K*| or loss angle against frequency (x: false) or amplitude (x: true).
pdf::PlotSeries measuredPoints(const Evaluation& e, bool stiffness, bool byAmplitude) {
    pdf::PlotSeries s;
    s.name = "measured";
    s.line = false;
    s.markers = true;
    s.stroke.color = stiffness || !byAmplitude ? rgb255(80, 80, 80) : rgb255(170, 80, 40);
    const auto add = [&](double f, double a, double k, double delta) {
        s.x.push_back(byAmplitude ? a : f);
        s.y.push_back(stiffness ? k : delta);
    };
    for (const auto& data : e.options.measured) {
        if (!data) continue;
        for (const MeasuredLoop& l : data->loops)
            add(l.frequencyHz, l.amplitudeMm, l.harmonic.kDynNPerMm, l.harmonic.lossAngleDeg);
        for (const StiffnessPoint& t : data->table)
            add(t.frequencyHz, t.amplitudeMm > 0.0 ? t.amplitudeMm : e.referenceAmplitudeMm,
                t.kDynNPerMm, t.lossAngleDeg);
    }
    if (byAmplitude && !stiffness) {
        s.name.clear();
        s.rightAxis = true;
    }
    return s;
}

pdf::PlotSpec sweepPlot(const Evaluation& e, bool stiffness) {
    pdf::PlotSpec p;
    p.title = stiffness ? "Dynamic stiffness" : "Loss angle";
    p.xLabel = "Frequency f [Hz]";
    p.yLabel = stiffness ? e.titles.stiffness : "Loss angle \u03b4 [deg]";
    p.xLog = true;
    p.yFromZero = true;
    p.xSpan = e.frequencyRangeHz;
    p.legend = stiffness ? pdf::LegendCorner::BottomRight : pdf::LegendCorner::TopLeft;
    p.headroom = stiffness ? 0.0 : 0.55;
    if (e.ok()) {
        const bool linearModel = e.design.type != BushingType::Rubber;
        const auto add = [&](const ModelCurves& m, bool dashed) {
            const std::size_t count =
                linearModel ? std::min<std::size_t>(1, m.sweeps.size()) : m.sweeps.size();
            for (std::size_t i = 0; i < count; ++i) {
                const double a =
                    i < e.options.amplitudesMm.size() ? e.options.amplitudesMm[i] : 0.0;
                pdf::PlotSeries s;
                s.name = dashed ? (i == 0 ? "dashed: " + std::string(routineName(m.routine)) : "")
                         : linearModel ? "every " + e.titles.amplitudeSymbol + " (linear model)"
                                       : e.titles.amplitudeSymbol + " = " + sig(a, 4) + " " +
                                             e.titles.displacementUnit;
                s.stroke = {dashed ? 0.7 : kModelWidthPt, amplitudeColor(i),
                            dashed ? pdf::Dash::Dashed : pdf::Dash::Solid};
                for (const SweepPoint& pt : m.sweeps[i]) {
                    s.x.push_back(pt.frequencyHz);
                    s.y.push_back(stiffness ? pt.kDynNPerMm : pt.lossAngleDeg);
                }
                p.series.push_back(std::move(s));
            }
        };
        add(e.curves, false);
        if (e.compare) add(*e.compare, true);
    } else {
        p.message = kNoModel;
    }
    pdf::PlotSeries m = measuredPoints(e, stiffness, false);
    if (!m.x.empty()) p.series.push_back(std::move(m));
    pdf::PlotSeries t;
    t.name = "calibration inputs";
    t.line = false;
    t.markers = true;
    t.stroke.color = palette(1);
    for (const CalibrationTarget& c : e.targets) {
        const double v = stiffness ? c.kDynNPerMm : c.lossAngleDeg;
        if (!std::isfinite(v)) continue;
        t.x.push_back(c.frequencyHz);
        t.y.push_back(v);
    }
    if (!t.x.empty()) p.series.push_back(std::move(t));
    return p;
}

pdf::PlotSpec staticPlot(const Evaluation& e) {
    pdf::PlotSpec p;
    p.title = "Static curve";
    p.xLabel = e.titles.deflection;
    p.yLabel = e.titles.force;
    p.symmetricX = p.symmetricY = true;
    const StaticCurveData& c = e.staticCurve;
    if (!c.backboneForceN.empty()) {
        pdf::PlotSeries b;
        b.name = "elastic + friction";
        b.x = c.displacementMm;
        b.y = c.backboneForceN;
        b.stroke = {1.0, palette(2), pdf::Dash::Solid};
        p.series.push_back(std::move(b));
    }
    pdf::PlotSeries f;
    f.name = c.rubber ? "elastic" : "spring";
    f.x = c.displacementMm;
    f.y = c.elasticForceN;
    f.stroke = {0.7, palette(0), pdf::Dash::Solid};
    p.series.push_back(std::move(f));
    if (c.rubber) {
        p.marks.push_back({e.design.elastic.x1Mm, "x\u2081", rgb255(120, 120, 120)});
        p.marks.push_back({e.design.elastic.x2Mm, "x\u2082", rgb255(120, 120, 120)});
        const double range = c.displacementMm.empty() ? 0.0 : c.displacementMm.back();
        if (std::isfinite(c.capStartMm) && c.capStartMm < range)
            p.marks.push_back({c.capStartMm, "Kmax cap", palette(1)});
    }
    return p;
}

pdf::PlotSpec amplitudePlot(const Evaluation& e) {
    pdf::PlotSpec p;
    p.title = "Amplitude dependence";
    p.xLabel = e.titles.amplitude;
    p.yLabel = e.titles.stiffness;
    p.y2Label = "Loss angle \u03b4 [deg]";
    p.xLog = true;
    p.yFromZero = true;
    p.xSpan = e.amplitudeRangeMm;
    p.legend = pdf::LegendCorner::TopCenter;
    p.headroom = 0.6;
    for (std::size_t i = e.amplitudeSweeps.size(); i-- > 0;) {  // f_cal first in the legend
        const AmplitudeSweep& s = e.amplitudeSweeps[i];
        const bool quasiStatic = i + 1 < e.amplitudeSweeps.size();
        const std::string f = sig(s.frequencyHz, 4) + " Hz";
        const pdf::Dash dash = quasiStatic ? pdf::Dash::Dotted : pdf::Dash::Solid;
        pdf::PlotSeries k;
        k.name = "|K*|, " + f;
        k.x = s.amplitudeMm;
        k.y = s.kDynNPerMm;
        k.stroke = {kModelWidthPt, palette(0), dash};
        pdf::PlotSeries d;
        d.name = "\u03b4, " + f + " (right)";
        d.x = s.amplitudeMm;
        d.y = s.lossAngleDeg;
        d.stroke = {kModelWidthPt, palette(1), dash};
        d.rightAxis = true;
        p.series.push_back(std::move(k));
        p.series.push_back(std::move(d));
    }
    if (e.compare && !e.compare->amplitudeSweeps.empty()) {
        const AmplitudeSweep& s = e.compare->amplitudeSweeps.back();
        pdf::PlotSeries k;
        k.name = "dashed: " + std::string(routineName(e.compare->routine));
        k.x = s.amplitudeMm;
        k.y = s.kDynNPerMm;
        k.stroke = {0.7, palette(0), pdf::Dash::Dashed};
        pdf::PlotSeries d = k;
        d.name.clear();
        d.y = s.lossAngleDeg;
        d.stroke.color = palette(1);
        d.rightAxis = true;
        p.series.push_back(std::move(k));
        p.series.push_back(std::move(d));
    }
    if (!e.ok()) p.message = kNoModel;
    for (bool k : {true, false}) {
        pdf::PlotSeries m = measuredPoints(e, k, true);
        if (!m.x.empty()) p.series.push_back(std::move(m));
    }
    pdf::PlotSeries tk, td;
    tk.name = "calibration inputs";
    td.rightAxis = true;
    for (pdf::PlotSeries* t : {&tk, &td}) {
        t->line = false;
        t->markers = true;
        t->stroke.color = t == &tk ? palette(0) : palette(1);
    }
    for (const CalibrationTarget& t : e.targets) {
        if (std::isfinite(t.kDynNPerMm)) {
            tk.x.push_back(e.referenceAmplitudeMm);
            tk.y.push_back(t.kDynNPerMm);
        }
        if (std::isfinite(t.lossAngleDeg)) {
            td.x.push_back(e.referenceAmplitudeMm);
            td.y.push_back(t.lossAngleDeg);
        }
    }
    for (pdf::PlotSeries* t : {&tk, &td})
        if (!t->x.empty()) p.series.push_back(std::move(*t));
    return p;
}

// "2026-12-18T22:50:00Z" -> "D:20261218225000Z"; empty unless it reads so.
std::string pdfDate(const std::string& iso) {
    std::string digits;
    for (char c : iso)
        if (c >= '0' && c <= '9') digits += c;
    if (digits.size() < 8) return "";
    digits = digits.substr(0, 14);
    while (digits.size() < 14) digits += '0';
    return "D:" + digits + "Z";
}

void drawIssues(Sheet& sheet, const std::vector<Issue>& issues) {
    if (issues.empty()) {
        sheet.paragraph("No findings: every modelled direction passes every check.", kBody);
        return;
    }
    for (const Issue& i : issues) {
        const bool error = i.severity == Severity::Error;
        const TextStyle tag{Font::HelveticaBold, 7.0,
                            error ? rgb255(190, 20, 20) : rgb255(170, 100, 0)};
        const std::string label = error ? "Error" : "Warning";
        // the message in the units of its direction (rotational: deg, N*mm)
        std::string text = inDirectionUnits(i.message, issueDirection(i));
        if (!i.inputs.empty()) text = "[" + i.inputs.front() + "] " + text;
        sheet.need(9.0);
        sheet.page().text(kLeft, sheet.y(), label, tag);
        sheet.paragraph(text, kBody, kLeft + 34.0, kRight - kLeft - 34.0);
    }
}

void drawDerived(Sheet& sheet, const Group& g) {
    const DerivedParameters dp = derivedParameters(g.direction, *g.design);
    // the block stays on one page: its header, lines and branch table
    double height = 9.0 + kBody.sizePt * 1.3;
    for (const std::string& l : dp.lines)
        height +=
            kBody.sizePt * 1.3 * static_cast<double>(wrap(l, kBody, kRight - kLeft - 10.0).size());
    if (dp.branches.size() > 1) height += 7.4 * static_cast<double>(dp.branches.size() / 2 + 1);
    sheet.need(height);
    sheet.page().text(kLeft, sheet.y(), memberNames(g), kBold);
    sheet.page().text(kLeft + pdf::textWidth(memberNames(g) + "  ", kBold), sheet.y(),
                      typeText(*g.design), kNote);
    sheet.down(9.0);
    if (dp.lines.empty()) {
        sheet.paragraph("does not calibrate: see the validity findings", kBody, kLeft + 10.0);
        sheet.down(3.0);
        return;
    }
    for (const std::string& l : dp.lines)
        sheet.paragraph(l, kBody, kLeft + 10.0, kRight - kLeft - 10.0);
    if (dp.branches.size() > 1) {
        // the Maxwell branches in two halves side by side
        const std::size_t rows = dp.branches.size() - 1, half = (rows + 1) / 2;
        const double rowH = 7.4;
        sheet.need(rowH * static_cast<double>(half + 1) + 2.0);
        const TextStyle s{Font::Helvetica, 6.3, kBlack};
        const TextStyle head{Font::HelveticaBold, 6.3, kBlack};
        const double colRight[] = {12.0, 85.0, 160.0, 215.0};
        for (int side = 0; side < 2; ++side) {
            const double x0 = kLeft + 10.0 + side * 255.0;
            double y = sheet.y();
            for (int c = 0; c < 4; ++c)
                sheet.page().text(x0 + colRight[c], y, dp.branches[0][static_cast<std::size_t>(c)],
                                  head, Align::Right);
            y -= rowH;
            for (std::size_t r = side * half; r < std::min(rows, (side + 1) * half); ++r) {
                for (int c = 0; c < 4; ++c)
                    sheet.page().text(x0 + colRight[c], y,
                                      dp.branches[r + 1][static_cast<std::size_t>(c)], s,
                                      Align::Right);
                y -= rowH;
            }
        }
        sheet.down(rowH * static_cast<double>(half + 1));
    }
    sheet.down(4.0);
}

}  // namespace

std::string datasheetPdf(const Design& design, const DatasheetOptions& options) {
    const auto modelled = modelledDirections(design);
    if (modelled.empty())
        throw InputError("", 0, 0, "directions",
                         "the design models no direction: there is nothing to put on a datasheet");
    // the plotted direction: the one asked for when the design models it
    std::size_t shown = 0;
    for (std::size_t i = 0; i < modelled.size(); ++i)
        if (modelled[i].first == options.plot.direction) shown = i;
    PlotOptions po = options.plot;
    po.direction = modelled[shown].first;
    po.directionModelled = true;
    const Evaluation e = evaluate(modelled[shown].second, po);
    const std::string issued = options.issued.empty() ? "not dated" : options.issued;

    Sheet sheet(design.name + "  \u00b7  Bushing Designer " + BUSHING_VERSION + " datasheet");
    // the name, wrapped when it is longer than a line
    const TextStyle title{Font::HelveticaBold, 15.0, kBlack};
    sheet.down(12.0);
    for (const std::string& l : wrap(design.name, title, kRight - kLeft)) {
        sheet.page().text(kLeft, sheet.y(), l, title);
        sheet.down(17.0);
    }
    sheet.down(-5.0);
    std::string sub = "Bushing datasheet  \u00b7  issued " + issued;
    if (!options.source.empty()) sub += "  \u00b7  design file " + options.source;
    sheet.paragraph(sub, kNote);
    sheet.paragraph(
        "Units: translational directions mm, N, N/mm; rotational directions (rx, ry, "
        "rz) deg, N\u00b7mm, N\u00b7mm/deg; frequencies Hz, loss angles deg.",
        kNote);

    // inputs, four directions to a row
    sheet.heading("Inputs (calibration points)");
    const std::vector<Group> groups = groupsOf(design);
    const std::size_t perRow = 4;
    const double colW = (kRight - kLeft) / static_cast<double>(perRow);
    for (std::size_t r = 0; r < groups.size(); r += perRow) {
        double tallest = 0.0;
        for (std::size_t i = r; i < std::min(groups.size(), r + perRow); ++i) {
            std::size_t rows = 0;
            for (const InputDef& in : designInputs())
                rows += in.type == groups[i].design->type && inputUsed(*groups[i].design, in);
            tallest = std::max(tallest, 9.5 + 8.6 * static_cast<double>(rows));
        }
        sheet.need(tallest);
        for (std::size_t i = r; i < std::min(groups.size(), r + perRow); ++i)
            drawInputs(sheet.page(), kLeft + colW * static_cast<double>(i - r), sheet.y(),
                       colW - 8.0, groups[i]);
        sheet.down(tallest + 2.0);
    }
    // what the data did not say, by direction
    for (const Group& g : groups)
        if (const std::string assumed = assumedInputsText(*g.design, isRotational(g.direction));
            !assumed.empty())
            sheet.paragraph(memberNames(g) + ": " + assumed + ".", kNote);
    std::string notModelled;
    for (Direction dir : kAllDirections)
        if (!design.directions.count(dir) && !design.sameAs.count(dir))
            notModelled += (notModelled.empty() ? "" : ", ") + std::string(directionName(dir));
    if (!notModelled.empty())
        sheet.paragraph("Not modelled: " + notModelled + " (exported as zero stiffness).", kNote);

    sheet.heading("Validity findings");
    const std::vector<Issue> findings = validateDesign(design);
    drawIssues(sheet, findings);

    // the designer's five plots: the loops wide beside the static curve, then the sweeps
    std::string shownMembers;
    for (const Group& g : groups)
        if (g.direction == po.direction) shownMembers = memberNames(g) + ", " + typeText(*g.design);
    sheet.heading("Plots of direction " + shownMembers);
    // the deviation table under the plots when there is measured data
    std::string deviation;
    if (!po.measured.empty())
        deviation = e.deviation
                        ? deviationTableIn(*e.deviation, po.direction)
                        : (e.deviationError.empty() ? kNotComparableMessage : e.deviationError);
    const double deviationLines =
        deviation.empty()
            ? 0.0
            : static_cast<double>(std::count(deviation.begin(), deviation.end(), '\n') + 1);
    const double deviationH = deviation.empty() ? 0.0 : 34.0 + deviationLines * 5.8 * 1.18;
    // the plots fill what is left of the page (at least 340 pt, at most 480)
    const double plotsH = std::clamp(sheet.y() - kBottom - deviationH, 340.0, 480.0);
    const double rowTop = plotsH * 0.53, rowBottom = plotsH - rowTop;
    sheet.need(plotsH);
    const double w = kRight - kLeft;
    pdf::PlotSpec plots[5] = {loopPlot(e), staticPlot(e), sweepPlot(e, true), sweepPlot(e, false),
                              amplitudePlot(e)};
    const double cells[5][4] = {{kLeft, sheet.y() - rowTop, w * 0.6, rowTop},
                                {kLeft + w * 0.6, sheet.y() - rowTop, w * 0.4, rowTop},
                                {kLeft, sheet.y() - plotsH, w / 3, rowBottom},
                                {kLeft + w / 3, sheet.y() - plotsH, w / 3, rowBottom},
                                {kLeft + 2 * w / 3, sheet.y() - plotsH, w / 3, rowBottom}};
    for (int i = 0; i < 5; ++i) {
        plots[i].x = cells[i][0];
        plots[i].y = cells[i][1];
        plots[i].w = cells[i][2] - 6.0;
        plots[i].h = cells[i][3] - 4.0;
        pdf::drawPlot(sheet.page(), plots[i]);
    }
    sheet.down(plotsH);

    if (!po.measured.empty()) {
        sheet.heading("Measured data: deviation of the model, direction " +
                      std::string(directionName(po.direction)));
        std::string files;
        for (const auto& m : po.measured)
            if (m) files += (files.empty() ? "" : ", ") + m->source;
        sheet.paragraph("Files: " + files, kNote);
        if (e.deviation)
            sheet.mono(deviation, 5.8);
        else
            sheet.paragraph(deviation, kBody);
    }

    // page 2: the model and the FIELD statements
    sheet.newPage();
    sheet.heading("Derived parameters (as bushing-cli calibrate prints them)");
    for (const Group& g : groups) drawDerived(sheet, g);

    sheet.heading(
        "Adams FIELD statements (as bushing-cli export --format adams-field writes them)");
    FieldExportOptions fo = options.field;
    fo.timestamp = issued;
    if (hasErrors(findings)) {
        sheet.paragraph("Not exported: the design has errors (see the validity findings).", kBody);
    } else {
        try {
            sheet.monoColumns(exportFieldStatements(design, fo), 6.2);
        } catch (const InputError& err) {
            sheet.paragraph("Not exported: " + err.detail, kBody);
        }
    }

    pdf::Document& doc = sheet.finish();
    return doc.bytes(
        {design.name, std::string("Bushing Designer ") + BUSHING_VERSION, pdfDate(options.issued)});
}

void writeDatasheetPdf(const Design& design, const DatasheetOptions& options,
                       const std::string& path) {
    writeFileAtomically(path, datasheetPdf(design, options));
}

}  // namespace bushing::core
