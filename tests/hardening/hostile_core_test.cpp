// The hostile corpus (hostile_files.hpp) through the core readers: each file refused with
// a short message naming the file once, a line and the reason.
#include <gtest/gtest.h>

#include "bushing/core/design/design.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/measured/measured.hpp"
#include "hostile_files.hpp"

using namespace bushing::core;
using namespace bushing::test::hostile;

namespace {

class HostileCore : public ::testing::TestWithParam<HostileFile> {};

TEST_P(HostileCore, RefusedWithFileLineAndReason) {
    const HostileFile& f = GetParam();
    const std::string text = f.content();
    try {
        switch (f.reader) {
            case Reader::Design:
                (void)parseDesign(text, f.name);
                break;
            case Reader::Measured:
                (void)importMeasured(text, f.name);
                break;
            case Reader::Displacement:
                (void)parseDisplacementCsv(text, f.name);
                break;
        }
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(checkRefusal(e.what(), f), "") << e.what();
    }
}

// The import preview never throws and never floods: it shows a refusal's reason, or cells
// cut to a readable size.
class HostilePreview : public ::testing::TestWithParam<HostileFile> {};

TEST_P(HostilePreview, StaysShort) {
    const HostileFile& f = GetParam();
    const CsvPreview p = previewMeasured(f.content(), 30);
    EXPECT_LE(p.header.size(), 256u);
    for (const auto& c : p.header) EXPECT_LE(c.size(), 260u);
    for (const auto& r : p.rows)
        for (const auto& c : r) EXPECT_LE(c.size(), 260u);
    EXPECT_LE(p.problem.size(), 400u);
}

// The nesting limit: 100 levels of arrays and objects read, 101 refused at the bracket too deep.
TEST(HostileDesign, NestingLimitIsOneHundredLevels) {
    const std::string head = R"({"format":"bushing-design","version":1,"directions":{"x":{}},)"
                             "\n\"comment\": ";
    EXPECT_NO_THROW((void)parseDesign(head + repeat("[", 99) + repeat("]", 99) + "}", "ok.json"));
    try {
        (void)parseDesign(head + repeat("[", 100) + repeat("]", 100) + "}", "deep.json");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line, 2);
        EXPECT_EQ(e.column, 12 + 99);  // the 100th bracket, 101st level
    }
    // brackets inside strings do not count
    EXPECT_NO_THROW((void)parseDesign(head + "\"" + repeat("[{", 500) + "\\\"\"}", "strings.json"));
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileCore, ::testing::ValuesIn(corpus()),
                         [](const auto& p) { return testName(p.param.name); });
INSTANTIATE_TEST_SUITE_P(Corpus, HostilePreview, ::testing::ValuesIn(corpusOf({Reader::Measured})),
                         [](const auto& p) { return testName(p.param.name); });

}  // namespace
