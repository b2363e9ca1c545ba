// The findings list in the units of the direction each finding concerns: a rotational
// direction's message reads deg and N*mm, as the CLI and the datasheet write it.
#include <gtest/gtest.h>

#include "bushing/core/support/issue.hpp"
#include "bushing/ui/issue_list.hpp"

using namespace bushing;
using namespace bushing::ui;

namespace {
core::Issue warning(const std::string& message, std::vector<std::string> inputs) {
    core::Issue i;
    i.severity = core::Severity::Warning;
    i.message = message;
    i.inputs = std::move(inputs);
    return i;
}
}  // namespace

TEST(IssueUnits, FindingsReadInTheUnitsOfTheirDirection) {
    struct Row {
        core::Direction shown;
        const char* expected;
        const char* absent;
    };
    const std::string message = "the friction run-in at x0 of 5 mm takes more than 20 cycles";
    for (const Row& r : {Row{core::Direction::Rz, "x0 of 5 deg", "5 mm"},
                         Row{core::Direction::Rx, "x0 of 5 deg", "5 mm"},
                         Row{core::Direction::X, "x0 of 5 mm", "5 deg"}}) {
        IssueList list;
        list.showIssues({warning(message, {})}, {}, r.shown);
        ASSERT_EQ(list.issueCount(), 1);
        const QString text = list.issueText(0);
        EXPECT_TRUE(text.contains(QString::fromUtf8(r.expected))) << text.toStdString();
        EXPECT_FALSE(text.contains(QString::fromUtf8(r.absent))) << text.toStdString();
    }
    // another direction's finding in that direction's units, whichever is shown
    IssueList list;
    list.showIssues({}, {warning("ry: x0 of 5 mm is large", {"directions.ry.calibration.x0"})},
                    core::Direction::X);
    ASSERT_EQ(list.issueCount(), 1);
    EXPECT_TRUE(list.issueText(0).contains(QStringLiteral("5 deg")))
        << list.issueText(0).toStdString();
}
