// The build keeps core/ free of Qt; this test keeps its sources free of Qt headers too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace fs = std::filesystem;

TEST(Structure, CoreIsQtFree) {
    const fs::path core = fs::path(BUSHING_SOURCE_DIR) / "core";
    ASSERT_TRUE(fs::is_directory(core));
    const std::regex qtInclude(
        R"(#\s*include\s*[<"](Q[A-Za-z]+|qcustomplot|Qt[A-Za-z]*/)[^>"]*[>"])");
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(core)) {
        if (!e.is_regular_file()) continue;
        const auto ext = e.path().extension().string();
        if (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".in" && ext != ".txt")
            continue;
        ++files;
        std::ifstream in(e.path());
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            EXPECT_FALSE(std::regex_search(line, qtInclude))
                << e.path() << ":" << n << ": " << line;
            if (ext == ".txt") {
                EXPECT_EQ(line.find("Qt6"), std::string::npos)
                    << e.path() << ":" << n << " links Qt";
            }
        }
    }
    EXPECT_GT(files, 10);
}
