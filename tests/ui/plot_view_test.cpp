#include "bushing/ui/plot_view.hpp"

#include <gtest/gtest.h>

#include <QClipboard>
#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <cmath>
#include <map>
#include <numbers>

#include "bushing/core/design/design.hpp"
#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/loop_plot.hpp"
#include "bushing/ui/plot_panel.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::waitUntil;

PlotAxes symmetricAxes() {
    PlotAxes a;
    a.title = QStringLiteral("t");
    a.symmetricX = true;
    a.symmetricY = true;
    return a;
}

TEST(PlotView, FitsSymmetricRangesAroundTheDataAndReplotsOnce) {
    PlotView view(symmetricAxes());
    view.resize(400, 300);
    view.show();
    waitUntil([] { return false; }, 30);  // the first show replots by itself
    QSignalSpy redrawn(&view, &PlotView::redrawn);
    PlotContent c;
    Series s;
    s.x = {-1.0, 2.0};
    s.y = {-10.0, 40.0};
    c.series.push_back(s);
    view.setContent(c);
    ASSERT_TRUE(waitUntil([&] { return redrawn.count() >= 1; }));
    const auto [x0, x1] = view.xRange();
    const auto [y0, y1] = view.yRange();
    EXPECT_DOUBLE_EQ(x0, -x1);
    EXPECT_GT(x1, 2.0);
    EXPECT_LT(x1, 2.5);
    EXPECT_DOUBLE_EQ(y0, -y1);
    EXPECT_GT(y1, 40.0);
    EXPECT_EQ(view.drawnCurveCount(), 1);
    waitUntil([] { return false; }, 30);
    EXPECT_EQ(redrawn.count(), 1);
}

TEST(PlotView, LogAxisIgnoresNonPositiveValuesAndEmptySeriesAreNotDrawn) {
    PlotAxes a;
    a.xLog = true;
    PlotView view(a);
    PlotContent c;
    Series s;
    s.x = {0.0, 0.01, 450.0};
    s.y = {1.0, 2.0, 3.0};
    c.series.push_back(s);
    c.series.push_back(Series{});
    view.setContent(c);
    const auto [lo, hi] = view.xRange();
    EXPECT_GT(lo, 0.0);
    EXPECT_LT(lo, 0.01);
    EXPECT_GT(hi, 450.0);
    EXPECT_EQ(view.drawnCurveCount(), 1);
}

TEST(PlotView, StaleContentIsGreyAndSaysWhy) {
    PlotContent c;
    Series s;
    s.name = QStringLiteral("15 Hz, 0.5 mm");
    s.x = {0.0};
    s.y = {0.0};
    s.color = Qt::blue;
    s.markers = true;
    c.series.push_back(s);
    c.lines.push_back({false, 1.0, QStringLiteral("limit"), Qt::green});
    makeStale(c, QStringLiteral("No valid model"));
    EXPECT_TRUE(c.series[0].stale);
    EXPECT_FALSE(c.series[0].markers);
    EXPECT_EQ(c.series[0].name, QStringLiteral("15 Hz, 0.5 mm"));  // the legend stays short
    EXPECT_EQ(c.lines[0].color, staleColor());
    EXPECT_EQ(c.message, QStringLiteral("No valid model"));
}

TEST(PlotView, SavesPngPdfSvgAndCopiesItsDataAsCsv) {
    PlotView view(symmetricAxes());
    view.resize(400, 300);
    view.show();  // as in the window (a plot never laid out writes its 100x30 default)
    waitUntil([] { return false; }, 30);
    PlotContent c;
    Series s;
    s.name = QStringLiteral("model");
    s.x = {-1.0, 0.0, 1.0};
    s.y = {-2.0, 0.5, 2.0};
    s.color = Qt::blue;
    c.series.push_back(s);
    view.setContent(c);
    QTemporaryDir dir;
    for (const char* name : {"p.png", "p.pdf", "p.svg"}) {
        const QString path = dir.filePath(QString::fromLatin1(name));
        ASSERT_TRUE(view.saveImage(path)) << name;
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << name;
        const QByteArray head = f.read(4096);
        const QByteArray magic = path.endsWith(QStringLiteral(".png"))   ? QByteArray("\x89PNG")
                                 : path.endsWith(QStringLiteral(".pdf")) ? QByteArray("%PDF")
                                                                         : QByteArray("<svg");
        EXPECT_TRUE(head.contains(magic)) << name;
    }
    // The PNG is the plot at twice the widget's size, and shows the curve: blue pixels in
    // the upper right quarter, where the line rises to (1, 2) and the (top left) legend is
    // not, and none in the lower right one, where no data is.
    const QImage png(dir.filePath(QStringLiteral("p.png")), "PNG");
    ASSERT_EQ(png.size(), QSize(800, 600));
    const QRect upperRight(png.width() / 2 + 20, 60, png.width() / 2 - 80, png.height() / 2 - 80);
    const QRect lowerRight(png.width() / 2 + 20, png.height() / 2 + 20, png.width() / 2 - 80,
                           png.height() / 2 - 100);
    EXPECT_GT(test::pixelsShowing(png, upperRight, QColor(Qt::blue)), 100);
    EXPECT_EQ(test::pixelsShowing(png, lowerRight, QColor(Qt::blue)), 0);
    EXPECT_GT(test::distinctColours(png), 5);
    QFile svg(dir.filePath(QStringLiteral("p.svg")));
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    EXPECT_TRUE(svg.readAll().toLower().contains("#0000ff"));  // the curve's stroke
    const QString csv = view.curvesCsv();
    EXPECT_TRUE(csv.startsWith(QStringLiteral("curve,x_label,y_label,x,y"))) << csv.toStdString();
    EXPECT_EQ(csv.count(QStringLiteral("t: model,")), 3);
    EXPECT_TRUE(csv.contains(QStringLiteral(",0.5")));
    view.copyCurvesToClipboard();
    EXPECT_EQ(QGuiApplication::clipboard()->text(), csv);
}

// A closed loop of 1,024 samples (first = last) and a cloud of measured points.
PlotContent loopAndPoints(double scale = 1.0) {
    PlotContent c;
    Series loop;
    loop.name = QStringLiteral("loop");
    loop.color = Qt::blue;
    loop.parametric = true;
    for (int i = 0; i <= 1024; ++i) {
        const double phase = 2.0 * std::numbers::pi * i / 1024;
        loop.x.push_back(std::sin(phase));
        loop.y.push_back(scale * (100.0 * std::sin(phase) + 30.0 * std::cos(phase)));
    }
    Series points;
    points.name = QStringLiteral("points");
    points.color = Qt::red;
    points.line = LineStyle::None;
    points.markers = true;
    points.markerShape = MarkerShape::Disc;
    points.parametric = true;
    for (int i = 0; i < 300; ++i) {
        points.x.push_back(std::sin(0.1 * i));
        points.y.push_back(90.0 * std::sin(0.1 * i + 0.2));
    }
    c.series = {loop, points};
    return c;
}

// On screen a line gets the samples that shape it at the plot's size, the markers every
// one; the content, its CSV and a saved image keep every sample.
TEST(PlotView, DrawsLinesWithFewerPointsAndExportsEverySample) {
    PlotView view(symmetricAxes());
    view.resize(500, 400);
    view.show();
    waitUntil([] { return false; }, 30);
    view.setContent(loopAndPoints());
    ASSERT_TRUE(waitUntil([&] { return !view.replotPending(); }));
    EXPECT_GT(view.drawnPointCount(), 300u + 8u);
    EXPECT_LT(view.drawnPointCount(), 300u + 1025u / 4u);  // the markers: all 300
    EXPECT_EQ(view.content().series[0].x.size(), 1025u);
    const QString csv = view.curvesCsv();
    EXPECT_EQ(csv.count(QStringLiteral("t: loop,")), 1025);
    EXPECT_EQ(csv.count(QStringLiteral("t: points,")), 300);
    QTemporaryDir dir;
    ASSERT_TRUE(view.saveImage(dir.filePath(QStringLiteral("p.svg"))));
    EXPECT_EQ(view.drawnPointCount(), 1025u + 300u);  // the file got every sample
}

// What is drawn already is not replotted; a change is, once.
TEST(PlotView, TheSameContentAgainDoesNotReplot) {
    PlotView view(symmetricAxes());
    view.resize(400, 300);
    view.show();
    waitUntil([] { return false; }, 30);
    QSignalSpy redrawn(&view, &PlotView::redrawn);
    view.setContent(loopAndPoints());
    ASSERT_TRUE(waitUntil([&] { return redrawn.count() >= 1 && !view.replotPending(); }));
    view.setContent(loopAndPoints());
    EXPECT_FALSE(view.replotPending());
    waitUntil([] { return false; }, 50);
    EXPECT_EQ(redrawn.count(), 1);
    view.setContent(loopAndPoints(1.01));
    EXPECT_TRUE(view.replotPending());
    ASSERT_TRUE(waitUntil([&] { return redrawn.count() >= 2; }));
    waitUntil([] { return false; }, 50);
    EXPECT_EQ(redrawn.count(), 2);
}

// Draft quality is what the screen shows while values stream in; back at full quality the
// plot replots once, and a saved image is at full quality either way.
TEST(PlotView, DraftIsRedrawnAtFullQualityAndImagesAreAlwaysFullQuality) {
    PlotView view(symmetricAxes());
    view.resize(500, 400);
    view.show();
    waitUntil([] { return false; }, 30);
    view.setContent(loopAndPoints());
    ASSERT_TRUE(waitUntil([&] { return !view.replotPending(); }));
    const QImage full = view.grab().toImage();
    QTemporaryDir dir;
    ASSERT_TRUE(view.saveImage(dir.filePath(QStringLiteral("full.png"))));

    QSignalSpy redrawn(&view, &PlotView::redrawn);
    view.setDraftQuality(true);
    EXPECT_FALSE(view.replotPending());  // nothing drawn in draft yet: nothing to redo
    view.setContent(loopAndPoints(1.01));
    view.setContent(loopAndPoints());  // back to the first: one replot for both
    ASSERT_TRUE(waitUntil([&] { return !view.replotPending(); }));
    EXPECT_EQ(redrawn.count(), 1);
    const QImage draft = view.grab().toImage();
    EXPECT_NE(draft, full);  // no antialiasing: other pixels
    EXPECT_GT(test::pixelsShowing(draft, draft.rect(), QColor(Qt::blue), 30), 200);
    ASSERT_TRUE(view.saveImage(dir.filePath(QStringLiteral("draft.png"))));
    EXPECT_EQ(QImage(dir.filePath(QStringLiteral("draft.png"))),
              QImage(dir.filePath(QStringLiteral("full.png"))));

    view.setDraftQuality(false);
    EXPECT_TRUE(view.replotPending());
    ASSERT_TRUE(waitUntil([&] { return !view.replotPending(); }));
    EXPECT_EQ(redrawn.count(), 2);
    EXPECT_EQ(view.grab().toImage(), full);
}

// Two evaluations shown back to back are a stream (a slider dragged): the second is drawn
// in draft, and once the stream has settled every plot is redrawn at full quality.
TEST(PlotPanel, AStreamOfEvaluationsIsDrawnInDraftAndSettlesAtFullQuality) {
    PlotPanel panel;
    panel.resize(1200, 700);
    panel.show();
    waitUntil([] { return false; }, 30);
    core::DirectionDesign d = core::defaultDesign().directions.at(core::Direction::X);
    const Evaluation a = evaluate(d, 1);
    d.calibration.kDynNPerMm *= 1.02;
    const Evaluation b = evaluate(d, 2);
    ASSERT_TRUE(a.ok() && b.ok());
    std::map<PlotView*, int> redrawn;
    for (PlotView* p : panel.plots())
        QObject::connect(p, &PlotView::redrawn, &panel, [&redrawn, p] { ++redrawn[p]; });

    panel.showEvaluation(a, nullptr);  // after a pause: full quality
    for (PlotView* p : panel.plots()) EXPECT_FALSE(p->draftQuality());
    panel.showEvaluation(b, nullptr);  // right after it
    for (PlotView* p : panel.plots()) EXPECT_TRUE(p->draftQuality());
    ASSERT_TRUE(waitUntil([&] {
        const auto plots = panel.plots();
        return !panel.replotPending() &&
               std::none_of(plots.begin(), plots.end(), [](auto* p) { return p->draftQuality(); });
    }));
    ASSERT_TRUE(waitUntil([&] { return !panel.replotPending(); }));
    for (PlotView* p : panel.plots())  // a's and b's changes in one replot, then full quality
        EXPECT_EQ(redrawn[p], 2) << p->axes().title.toStdString();
}

// Only the plots whose curves change replot: another loop frequency changes the loops,
// not the sweeps, the static curve or the amplitude dependence.
TEST(PlotPanel, OnlyThePlotsWhoseCurvesChangeReplot) {
    PlotPanel panel;
    panel.resize(1200, 700);
    panel.show();
    waitUntil([] { return false; }, 30);
    const core::DirectionDesign d = core::defaultDesign().directions.at(core::Direction::X);
    PlotOptions o;
    const Evaluation a = evaluate(d, 1, o);
    o.loopFrequencyHz = 2.0 * core::plotLoopFrequencyHz(PlotOptions{}, d);
    const Evaluation b = evaluate(d, 2, o);
    panel.showEvaluation(a, nullptr);
    ASSERT_TRUE(waitUntil([&] { return !panel.replotPending(); }));
    std::map<QString, int> redrawn;
    for (PlotView* p : panel.plots())
        QObject::connect(p, &PlotView::redrawn, &panel,
                         [&redrawn, p] { ++redrawn[p->objectName()]; });
    panel.showEvaluation(b, nullptr);
    ASSERT_TRUE(waitUntil([&] { return !panel.replotPending(); }));
    waitUntil([] { return false; }, PlotPanel::kSettleMs + 100);  // and the full-quality replot
    EXPECT_GE(redrawn[QStringLiteral("plot:loops")], 1);
    for (const char* unchanged :
         {"plot:stiffness", "plot:loss_angle", "plot:static", "plot:amplitude"})
        EXPECT_EQ(redrawn[QString::fromLatin1(unchanged)], 0) << unchanged;
}

}  // namespace
}  // namespace bushing::ui
