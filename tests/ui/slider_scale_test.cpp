#include "bushing/ui/slider_scale.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bushing::ui {
namespace {

TEST(SliderScale, LinearEndsAndMiddle) {
    const SliderScale s(0.0, 30.0, false, 300);
    EXPECT_EQ(s.position(0.0), 0);
    EXPECT_EQ(s.position(30.0), 300);
    EXPECT_EQ(s.position(15.0), 150);
    EXPECT_DOUBLE_EQ(s.value(150), 15.0);
    EXPECT_EQ(s.position(-5.0), 0);  // below the range pins to the start
    EXPECT_EQ(s.position(1000.0), 300);
}

TEST(SliderScale, LogarithmicIsEvenInRatio) {
    const SliderScale s(1.0, 100.0, true, 1000);
    EXPECT_EQ(s.position(10.0), 500);  // the geometric middle
    EXPECT_NEAR(s.value(500), 10.0, 1e-12);
    // equal steps are equal ratios
    EXPECT_NEAR(s.value(200) / s.value(100), s.value(900) / s.value(800), 1e-12);
}

class SliderRoundTrip : public ::testing::TestWithParam<std::tuple<double, double, bool>> {};

TEST_P(SliderRoundTrip, PositionOfValueOfPositionIsIdentity) {
    const auto [lo, hi, log] = GetParam();
    const SliderScale s(lo, hi, log, 1000);
    for (int p = 0; p <= 1000; p += 7) EXPECT_EQ(s.position(s.value(p)), p) << p;
    // and values move monotonically with the position
    for (int p = 1; p <= 1000; ++p) EXPECT_GT(s.value(p), s.value(p - 1));
}

INSTANTIATE_TEST_SUITE_P(Ranges, SliderRoundTrip,
                         ::testing::Values(std::tuple{0.0, 30.0, false},
                                           std::tuple{0.001, 1.0, true},
                                           std::tuple{50.0, 20000.0, true},
                                           std::tuple{4.0, 40.0, false}));

// Issue 25: a span about the value, each step the same small ratio (log) or the same
// fraction of the value (linear; of the floor near zero).
TEST(SliderScaleAround, CentredWithEqualRelativeSteps) {
    const SliderScale log = sliderScaleAround(900.0, true, 10.0, 1000, 0.0005);
    EXPECT_TRUE(log.logarithmic());
    EXPECT_EQ(log.position(900.0), 500);
    EXPECT_NEAR(log.value(500), 900.0, 1e-9);
    for (int p : {1, 250, 700, 1000}) EXPECT_NEAR(log.value(p) / log.value(p - 1), 1.0005, 1e-9);
    const SliderScale lin = sliderScaleAround(-40.0, false, 1.0, 1000, 0.0005);
    EXPECT_FALSE(lin.logarithmic());
    EXPECT_EQ(lin.position(-40.0), 500);
    EXPECT_NEAR(lin.value(501) - lin.value(500), 0.02, 1e-9);
    const SliderScale zero = sliderScaleAround(0.0, true, 2.0, 1000, 0.0005);  // log needs > 0
    EXPECT_FALSE(zero.logarithmic());
    EXPECT_NEAR(zero.value(501) - zero.value(500), 0.001, 1e-12);
}

TEST(RoundForDisplay, KeepsFourSignificantDigitsAndTheDecimals) {
    EXPECT_DOUBLE_EQ(roundForDisplay(1096.478, 1), 1096.0);
    EXPECT_DOUBLE_EQ(roundForDisplay(9.0312, 2), 9.03);
    EXPECT_DOUBLE_EQ(roundForDisplay(0.031234, 4), 0.0312);   // the decimals limit
    EXPECT_DOUBLE_EQ(roundForDisplay(0.031234, 6), 0.03123);  // the significant digits
    EXPECT_DOUBLE_EQ(roundForDisplay(12.7, 0), 13.0);
    EXPECT_NEAR(roundForDisplay(12345.6, 1), 12350.0, 1e-9);
    EXPECT_DOUBLE_EQ(roundForDisplay(0.0, 2), 0.0);
    EXPECT_DOUBLE_EQ(roundForDisplay(-4.567, 1), -4.6);
}

}  // namespace
}  // namespace bushing::ui
