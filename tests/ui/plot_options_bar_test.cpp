#include "bushing/ui/plot_options_bar.hpp"

#include <gtest/gtest.h>

namespace bushing::ui {
namespace {

TEST(PlotOptionsBar, ParsesAmplitudeListsWithAnySeparator) {
    EXPECT_EQ(parseAmplitudeList(QStringLiteral("0.2, 0.5 1;1.5")),
              (std::vector<double>{0.2, 0.5, 1.0, 1.5}));
    EXPECT_EQ(parseAmplitudeList(QStringLiteral(" 2 ")), (std::vector<double>{2.0}));
    for (const char* bad :
         {"", " , ", "0.2, 0", "0.2, -1", "0.2, x", "nan", "inf", "1 2 3 4 5 6 7 8 9"})
        EXPECT_FALSE(parseAmplitudeList(QString::fromLatin1(bad)).has_value()) << bad;
    EXPECT_EQ(formatAmplitudeList({0.2, 0.5, 1.0, 1.5}), QStringLiteral("0.2, 0.5, 1, 1.5"));
    EXPECT_EQ(parseAmplitudeList(formatAmplitudeList({0.125, 3.0})),
              (std::vector<double>{0.125, 3.0}));
}

}  // namespace
}  // namespace bushing::ui
