// The support layer on its own: atomic file writing (a failed write leaves the previous
// file and no temporary), the text reader's refusals, and the unit conversions against
// their definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <functional>
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/errors.hpp"
#include "bushing/core/support/units.hpp"

#include <unistd.h>

namespace fs = std::filesystem;
using namespace bushing::core;

namespace {

fs::path tempDir() {
    return fs::temp_directory_path() / ("bushing-support-test-" + std::to_string(::getpid()));
}

int regularFiles(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
    return n;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(AtomicFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
    const fs::path dir = tempDir() / "support_atomic";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string path = (dir / "a.txt").string();
    writeFileAtomically(path, "first\n");
    writeFileAtomically(path, std::string(100000, 'x'));
    EXPECT_EQ(readTextFile(path), std::string(100000, 'x'));
    EXPECT_EQ(regularFiles(dir), 1);

    // a missing folder: refused with the path named, nothing written anywhere
    const std::string missing = (dir / "no" / "a.txt").string();
    EXPECT_NE(messageOf([&] { writeFileAtomically(missing, "x"); }).find("a.txt"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "no"));
    // a directory as the target: refused, the directory stays a directory
    fs::create_directories(dir / "d");
    EXPECT_THROW(writeFileAtomically((dir / "d").string(), "x"), InputError);
    EXPECT_TRUE(fs::is_directory(dir / "d"));
    EXPECT_EQ(readTextFile(path).size(), 100000u);
    EXPECT_EQ(regularFiles(dir), 1);
    fs::remove_all(dir);
}

TEST(TextFile, RefusesWhatIsNotAUtf8TextFileAndSaysWhy) {
    const fs::path dir = tempDir() / "support_text";
    fs::remove_all(dir);
    fs::create_directories(dir);
    struct Case {
        const char* name;
        std::string bytes;
        const char* said;  // in the message
    };
    const Case cases[] = {
        {"nul.csv", std::string("a,b\n1,2\n3,\0\n", 12), "nul.csv:3:"},
        {"utf16.csv",
         std::string("\xFF\xFE"
                     "a\0,\0b\0",
                     8),
         "UTF-8"},
    };
    for (const Case& c : cases) {
        const fs::path p = dir / c.name;
        std::ofstream(p, std::ios::binary) << c.bytes;
        const std::string msg = messageOf([&] { readTextFile(p.string()); });
        EXPECT_NE(msg.find(c.said), std::string::npos) << c.name << ": " << msg;
        EXPECT_NE(msg.find(c.name), std::string::npos) << c.name << ": " << msg;
    }
    EXPECT_FALSE(messageOf([&] { readTextFile((dir / "none.csv").string()); }).empty());
    EXPECT_FALSE(messageOf([&] { readTextFile(dir.string()); }).empty());
    std::ofstream(dir / "big.csv") << std::string(2000, 'x');
    EXPECT_FALSE(messageOf([&] { readTextFile((dir / "big.csv").string(), 1000); }).empty());
    EXPECT_EQ(readTextFile((dir / "big.csv").string(), 4000).size(), 2000u);
    fs::remove_all(dir);
}

TEST(Units, ConversionsFollowTheirDefinitions) {
    EXPECT_DOUBLE_EQ(degToRad(180.0), kPi);
    EXPECT_DOUBLE_EQ(radToDeg(kPi / 2), 90.0);
    EXPECT_DOUBLE_EQ(hzToRadPerS(1.0), 2 * kPi);
    EXPECT_DOUBLE_EQ(radPerSToHz(2 * kPi * 15.0), 15.0);
    EXPECT_DOUBLE_EQ(mToMm(0.0005), 0.5);
    EXPECT_DOUBLE_EQ(mmToM(500.0), 0.5);
    EXPECT_DOUBLE_EQ(nPerMToNPerMm(1.0e6), 1000.0);  // 1 N/m = 1e-3 N/mm
    EXPECT_DOUBLE_EQ(kNToN(2.5), 2500.0);
    for (double x : {0.001, 1.0, 37.5, 1.0e6}) {
        EXPECT_NEAR(radToDeg(degToRad(x)), x, 1e-12 * x);
        EXPECT_NEAR(mToMm(mmToM(x)), x, 1e-12 * x);
    }
}
