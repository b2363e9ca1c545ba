// The plots follow the shown direction (units, axis spans, calibration markers) and keep
// the user's zoom while the design changes underneath.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QDir>
#include <QDoubleSpinBox>
#include <QPixmap>
#include <QSlider>
#include <QTest>
#include <QWheelEvent>

#include "bushing/ui/main_window.hpp"
#include "bushing/ui/plot_panel.hpp"
#include "bushing/ui/plot_view.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::savedAndReadBack;
using test::ShownWindow;
using test::showsThePlots;
using test::waitForEvaluation;
using test::waitUntil;

const std::string kKDyn = "calibration.k_dyn";

bool isCalibrationMarker(const Series& s) {
    return s.markers && s.markerShape == MarkerShape::Default;
}

// A translational unit in a label or legend name ("[mm]", "[N]", "N/mm", " mm").
bool hasTranslationalUnit(const QString& text) {
    return text.contains(QStringLiteral("[mm]")) || text.contains(QStringLiteral("[N]")) ||
           text.contains(QStringLiteral("N/mm")) || text.contains(QStringLiteral(" mm"));
}

TEST(PlotDirections, RotationalRubberDirectionShowsDegAndNmmEverywhere) {
    ShownWindow s;
    s.showDirection(core::Direction::Rx);
    s.w.presenter()->setDirectionType(core::BushingType::Rubber);
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    const auto e = s.w.presenter()->latest();
    ASSERT_TRUE(e->ok());
    ASSERT_TRUE(e->units.rotational);

    PlotView* loops = s.plot("plot:loops");
    EXPECT_EQ(loops->axes().xLabel, QStringLiteral("Rotation \u03b8 [deg]"));
    EXPECT_EQ(loops->axes().yLabel, QStringLiteral("Torque T [N\u00b7mm]"));
    EXPECT_EQ(s.plot("plot:stiffness")->axes().yLabel, QStringLiteral("|K*| [N\u00b7mm/deg]"));
    EXPECT_EQ(s.plot("plot:static")->axes().yLabel, QStringLiteral("Torque T [N\u00b7mm]"));
    EXPECT_TRUE(s.plot("plot:static")->axes().xLabel.contains(QStringLiteral("[deg]")));
    EXPECT_TRUE(s.plot("plot:amplitude")->axes().xLabel.contains(QStringLiteral("[deg]")));
    EXPECT_EQ(s.plot("plot:amplitude")->axes().yLabel, QStringLiteral("|K*| [N\u00b7mm/deg]"));
    int degLegends = 0;
    for (PlotView* p : s.w.plotPanel()->plots()) {
        for (const QString& label : {p->axes().xLabel, p->axes().yLabel, p->axes().y2Label})
            EXPECT_FALSE(hasTranslationalUnit(label)) << label.toStdString();
        for (const Series& series : p->content().series) {
            EXPECT_FALSE(hasTranslationalUnit(series.name)) << series.name.toStdString();
            degLegends += series.name.contains(QStringLiteral(" deg"));
        }
    }
    // the quasi-static loop, four loops and four sweeps on each of the two frequency plots
    EXPECT_GE(degLegends, 13);
    bool loopLegend = false;
    for (const Series& series : loops->content().series)
        loopLegend = loopLegend || series.name.endsWith(QStringLiteral(", 0.5 deg"));
    EXPECT_TRUE(loopLegend);

    const QImage png =
        savedAndReadBack(s.w.grab().toImage(), QStringLiteral("plots_rotational_rubber.png"));
    ASSERT_EQ(png.size(), QSize(1400, 900));
    EXPECT_TRUE(showsThePlots(png, s.w));

    const std::vector<core::Curve> curves = s.w.allPlottedCurves();
    ASSERT_FALSE(curves.empty());
    for (const core::Curve& c : curves) {
        EXPECT_FALSE(hasTranslationalUnit(QString::fromStdString(c.name))) << c.name;
        EXPECT_FALSE(hasTranslationalUnit(QString::fromStdString(c.xLabel))) << c.xLabel;
        EXPECT_FALSE(hasTranslationalUnit(QString::fromStdString(c.yLabel))) << c.yLabel;
    }
    const std::string csv = core::curvesToCsv(curves);
    EXPECT_NE(csv.find("Rotation \u03b8 [deg]"), std::string::npos);
    EXPECT_NE(csv.find("Torque T [N\u00b7mm]"), std::string::npos);

    // back on a translational direction the titles are mm and N again
    s.showDirection(core::Direction::X);
    EXPECT_EQ(loops->axes().xLabel, QStringLiteral("Displacement x [mm]"));
    EXPECT_EQ(s.plot("plot:stiffness")->axes().yLabel, QStringLiteral("|K*| [N/mm]"));
}

// The frequency axes of a linear and a hydro direction span 0.1-100 Hz (not the hidden
// rubber inputs' 0.03 Hz).
TEST(PlotDirections, LinearAndHydroFrequencyAxesSpanPointOneToHundredHz) {
    ShownWindow s;
    const auto checkSpan = [&](const char* what) {
        for (const char* name : {"plot:stiffness", "plot:loss_angle"}) {
            const auto [lo, hi] = s.plot(name)->xRange();
            EXPECT_GT(lo, 0.08) << what << " " << name;
            EXPECT_LT(lo, 0.1) << what << " " << name;
            EXPECT_GT(hi, 100.0) << what << " " << name;
            EXPECT_LT(hi, 130.0) << what << " " << name;
        }
    };
    s.showDirection(core::Direction::Rx);  // linear in the default design
    ASSERT_EQ(s.w.presenter()->latest()->design.type, core::BushingType::Linear);
    checkSpan("linear");
    s.showDirection(core::Direction::Z);
    s.w.presenter()->setDirectionType(core::BushingType::Hydro);
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    ASSERT_EQ(s.w.presenter()->latest()->design.type, core::BushingType::Hydro);
    checkSpan("hydro");
    const QImage png = savedAndReadBack(s.w.grab().toImage(), QStringLiteral("plots_hydro.png"));
    ASSERT_EQ(png.size(), QSize(1400, 900));
    EXPECT_TRUE(showsThePlots(png, s.w));
}

TEST(PlotDirections, NotModelledDirectionShowsNoCalibrationMarkers) {
    ShownWindow s;
    s.showDirection(core::Direction::Z);
    int markers = 0;
    for (PlotView* p : s.w.plotPanel()->plots())
        for (const Series& series : p->content().series) markers += isCalibrationMarker(series);
    ASSERT_GT(markers, 0);  // a modelled rubber direction marks its inputs
    s.w.presenter()->removeDirection();
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    ASSERT_EQ(s.w.presenter()->directionState(), DirectionState::NotModelled);
    for (PlotView* p : s.w.plotPanel()->plots())
        for (const Series& series : p->content().series)
            EXPECT_FALSE(isCalibrationMarker(series))
                << p->axes().title.toStdString() << ": " << series.name.toStdString();
}

void wheel(QCustomPlot* plot, int steps) {
    const QPointF at(plot->axisRect()->center());
    QWheelEvent event(at, plot->mapToGlobal(at), QPoint(), QPoint(0, 120 * steps), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(plot, &event);
}

TEST(PlotDirections, UserZoomSurvivesASliderMoveAndDoubleClickResetsIt) {
    ShownWindow s;
    PlotView* view = s.plot("plot:stiffness");
    auto* plot = view->findChild<QCustomPlot*>();
    auto* slider =
        s.w.findChild<QSlider*>(QStringLiteral("slider:") + QString::fromStdString(kKDyn));
    ASSERT_TRUE(plot && slider);

    // untouched: a slider move rescales the |K*| axis to the new data
    const auto y0 = view->yRange();
    slider->setValue(slider->maximum());  // the end of the span about the value (+40 %)
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    const auto fitted = view->yRange();
    EXPECT_GT(fitted.second, 1.1 * y0.second);
    const auto fittedX = view->xRange();

    wheel(plot, 2);  // zoom in
    s.settle();
    ASSERT_TRUE(view->userView());
    const auto zoomedX = view->xRange();
    const auto zoomedY = view->yRange();
    EXPECT_LT(zoomedX.second / zoomedX.first, 0.9 * fittedX.second / fittedX.first);

    slider->setValue(slider->minimum());  // re-centred on the new value: back
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    EXPECT_LT(s.w.presenter()->value(kKDyn), 1.05 * 1100.0);
    EXPECT_EQ(view->xRange(), zoomedX);
    EXPECT_EQ(view->yRange(), zoomedY);
    EXPECT_TRUE(view->userView());

    QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, plot->axisRect()->center());
    s.settle();
    EXPECT_FALSE(view->userView());
    EXPECT_NEAR(view->xRange().first, fittedX.first, 1e-9);
    EXPECT_NEAR(view->xRange().second, fittedX.second, 1e-9);
    EXPECT_NEAR(view->yRange().second, y0.second, 0.03 * y0.second);  // fits k_dyn ~ 1100 again

    // a zoom is forgotten when another direction is shown
    wheel(plot, 2);
    s.settle();
    ASSERT_TRUE(view->userView());
    s.showDirection(core::Direction::Z);
    EXPECT_FALSE(view->userView());
}

}  // namespace
}  // namespace bushing::ui
