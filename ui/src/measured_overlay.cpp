#include "bushing/ui/measured_overlay.hpp"

#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "bushing/ui/loop_plot.hpp"

namespace bushing::ui {

namespace {

constexpr std::size_t kMaxLoopMarkers = 160;  // per test: a readable cloud, not a smear
const QColor kUnmatched(90, 90, 90);

// Index of the plotted amplitude within 3 % of `a`, or -1.
int amplitudeIndex(const std::vector<double>& amplitudesMm, double a) {
    for (std::size_t i = 0; i < amplitudesMm.size(); ++i)
        if (std::abs(a - amplitudesMm[i]) <= 0.03 * amplitudesMm[i]) return static_cast<int>(i);
    return -1;
}

QColor pointColor(const std::vector<double>& amplitudesMm, double a) {
    const int i = amplitudeIndex(amplitudesMm, a);
    return i < 0 ? kUnmatched : amplitudeColor(static_cast<std::size_t>(i));
}

QColor withAlpha(QColor c, int alpha) {
    c.setAlpha(alpha);
    return c;
}

// A measured point and the number that picks its colour or filter: the amplitude on
// the frequency plots, the frequency on the amplitude plot.
struct Point {
    double x, y, key;
};

// Marker series of `points`, one per colour group, sorted by x; the first in the legend.
void addMarkerGroups(std::vector<Series>& out, std::vector<Point> points, const QString& name,
                     MarkerShape shape, const std::vector<double>& amplitudesMm, bool rightAxis,
                     bool legend, const QColor* fixedColor = nullptr) {
    std::stable_sort(points.begin(), points.end(),
                     [](const Point& a, const Point& b) { return a.x < b.x; });
    std::vector<Series> groups;
    for (const Point& p : points) {
        const QColor color = fixedColor ? *fixedColor : pointColor(amplitudesMm, p.key);
        auto it = std::find_if(groups.begin(), groups.end(),
                               [&](const Series& s) { return s.color == color; });
        if (it == groups.end()) {
            Series s;
            s.name = name;
            s.color = color;
            s.line = LineStyle::None;
            s.markers = true;
            s.markerShape = shape;
            s.markerSizePx = 6.0;
            s.rightAxis = rightAxis;
            s.inLegend = false;
            groups.push_back(std::move(s));
            it = groups.end() - 1;
        }
        it->x.push_back(p.x);
        it->y.push_back(p.y);
    }
    if (!groups.empty()) groups.front().inLegend = legend;
    for (Series& s : groups) out.push_back(std::move(s));
}

}  // namespace

MarkerShape measuredMarker(int index) {
    static const MarkerShape shapes[] = {MarkerShape::Circle, MarkerShape::Square,
                                         MarkerShape::Triangle, MarkerShape::Cross};
    return shapes[static_cast<std::size_t>(std::max(index, 0)) % std::size(shapes)];
}

MeasuredOverlay measuredOverlay(const std::vector<MeasuredFile>& files,
                                const std::vector<core::MeasuredModel>& model,
                                const std::vector<double>& amplitudesMm,
                                const core::CalibrationInputs& c,
                                const std::vector<double>& amplitudePlotHz) {
    MeasuredOverlay o;
    bool modelInLegend = false;
    for (const MeasuredFile& f : files) {
        if (!f.data) continue;
        const auto fileModel =
            std::find_if(model.begin(), model.end(),
                         [&](const core::MeasuredModel& m) { return m.data == f.data; });
        const std::vector<core::ModelLoopResponse>* responses =
            fileModel == model.end() ? nullptr : &fileModel->loops;
        // the file name without its suffix keeps the small plots' legends short
        const QString name =
            QStringLiteral("measured: %1").arg(QFileInfo(f.fileName()).completeBaseName());
        const MarkerShape shape = measuredMarker(f.index);
        std::vector<Point> k, d, ampK, ampD;
        // loops: points beneath, the model's loop at the test's excitation on top
        bool loopLegend = true;
        for (std::size_t li = 0; li < f.data->loops.size(); ++li) {
            const core::MeasuredLoop& l = f.data->loops[li];
            Series pts;
            // one file: "measured" keeps the legend clear of the loop's corners (the
            // frequency plots name the file)
            pts.name = files.size() == 1 ? QStringLiteral("measured") : name;
            pts.color = withAlpha(pointColor(amplitudesMm, l.amplitudeMm), 140);
            pts.line = LineStyle::None;
            pts.markers = true;
            pts.markerShape = MarkerShape::Disc;
            pts.markerSizePx = 3.0;
            pts.parametric = true;
            pts.inLegend = loopLegend;
            loopLegend = false;
            const std::size_t begin = l.steadyBegin;
            const std::size_t end = std::min(l.steadyEnd + 1, l.displacementMm.size());
            const std::size_t n = end > begin ? end - begin : 0;
            const std::size_t stride =
                std::max<std::size_t>(1, (n + kMaxLoopMarkers - 1) / kMaxLoopMarkers);
            for (std::size_t i = begin; i < end; i += stride) {
                pts.x.push_back(l.displacementMm[i]);
                pts.y.push_back(l.forceN[i]);
            }
            o.loops.push_back(std::move(pts));
            const core::ModelLoopResponse* r =
                responses && li < responses->size() ? &(*responses)[li] : nullptr;
            if (r && !l.periodDisplacementMm.empty() &&
                r->periodForceN.size() == l.periodDisplacementMm.size()) {
                Series m;
                m.name = QStringLiteral("model at the measured tests");
                m.x = l.periodDisplacementMm;
                m.y = r->periodForceN;
                m.color = QColor(30, 30, 30);
                m.widthPx = 1.1;
                m.parametric = true;
                m.inLegend = !modelInLegend;
                modelInLegend = true;
                o.loops.push_back(std::move(m));
            }
            k.push_back({l.frequencyHz, l.harmonic.kDynNPerMm, l.amplitudeMm});
            d.push_back({l.frequencyHz, l.harmonic.lossAngleDeg, l.amplitudeMm});
            ampK.push_back({l.amplitudeMm, l.harmonic.kDynNPerMm, l.frequencyHz});
            ampD.push_back({l.amplitudeMm, l.harmonic.lossAngleDeg, l.frequencyHz});
        }
        for (const core::StiffnessPoint& p : f.data->table) {
            const double a = p.amplitudeMm > 0.0 ? p.amplitudeMm : c.amplitudeMm;
            k.push_back({p.frequencyHz, p.kDynNPerMm, a});
            d.push_back({p.frequencyHz, p.lossAngleDeg, a});
            ampK.push_back({a, p.kDynNPerMm, p.frequencyHz});
            ampD.push_back({a, p.lossAngleDeg, p.frequencyHz});
        }
        addMarkerGroups(o.stiffness, k, name, shape, amplitudesMm, false, true);
        addMarkerGroups(o.lossAngle, d, name, shape, amplitudesMm, false, true);
        // amplitude plot: points at (about) the frequencies of its sweeps only
        const auto nearPlotted = [&](const Point& p) {
            for (double hz : amplitudePlotHz)
                if (hz > 0.0 && std::abs(std::log(p.key / hz)) < std::log(1.1)) return true;
            return false;
        };
        std::vector<Point> kk, dd;
        for (const Point& p : ampK)
            if (nearPlotted(p)) kk.push_back(p);
        for (const Point& p : ampD)
            if (nearPlotted(p)) dd.push_back(p);
        const QColor kColor = paletteColor(0), dColor = paletteColor(1);
        // the |K*| markers in the legend (the loss angle's share their shape), short: the
        // amplitude plot is small and its legend has two columns
        // one entry for all files (the frequency plots beside name each file by its shape)
        addMarkerGroups(o.amplitude, kk, QStringLiteral("measured"), shape, amplitudesMm, false,
                        &f == &files.front(), &kColor);
        addMarkerGroups(o.amplitude, dd, name, shape, amplitudesMm, true, false, &dColor);
    }
    return o;
}

}  // namespace bushing::ui
