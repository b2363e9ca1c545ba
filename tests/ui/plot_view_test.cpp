#include "bushing/ui/plot_view.hpp"

#include <gtest/gtest.h>

#include <QClipboard>
#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "bushing/ui/loop_plot.hpp"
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

}  // namespace
}  // namespace bushing::ui
