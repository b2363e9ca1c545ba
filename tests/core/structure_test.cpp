// The build keeps core/ free of Qt; this test keeps its sources free of Qt headers too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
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

// Issue 27 item 3: the datasheet is drawn by Qt with the designer's plots
// (ui/src/datasheet.cpp); no PDF writer of the project's own, no font tables remain.
TEST(Structure, NoHandWrittenPdfWriter) {
    const std::regex pdfSyntax(R"(%PDF-|/Type /Font|Helvetica|startxref|BT\\n|\) Tj)");
    int files = 0;
    for (const char* folder : {"core", "ui", "app", "adams"}) {
        const fs::path root = fs::path(BUSHING_SOURCE_DIR) / folder;
        for (const auto& e : fs::recursive_directory_iterator(root)) {
            const auto ext = e.path().extension().string();
            if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
            ++files;
            EXPECT_EQ(e.path().filename().string().find("pdf_writer"), std::string::npos)
                << e.path();
            std::ifstream in(e.path());
            const std::string text{std::istreambuf_iterator<char>(in), {}};
            EXPECT_FALSE(std::regex_search(text, pdfSyntax)) << e.path() << " writes PDF syntax";
        }
    }
    EXPECT_GT(files, 40);
}

// The README's table of core folders names exactly the folders of core/src (and the tests
// mirror them): a folder added or renamed without its line, or a line for a folder that is
// gone, fails here.
TEST(Structure, TheReadmeFolderTableMatchesCoreSrc) {
    const fs::path root(BUSHING_SOURCE_DIR);
    std::set<std::string> folders;
    for (const auto& e : fs::directory_iterator(root / "core/src"))
        if (e.is_directory()) folders.insert(e.path().filename().string());
    ASSERT_GE(folders.size(), 5u);

    std::ifstream readme(root / "README.md");
    ASSERT_TRUE(readme) << "README.md";
    const std::regex row(R"(^\| `core/src/([a-z_]+)/` \|)");
    std::set<std::string> rows;
    std::string line;
    std::smatch m;
    while (std::getline(readme, line))
        if (std::regex_search(line, m, row)) rows.insert(m[1]);
    EXPECT_EQ(rows, folders) << "README.md's table of core folders against ls core/src";

    for (const std::string& f : folders) {
        EXPECT_TRUE(fs::is_directory(root / "core/include/bushing/core" / f))
            << "core/include/bushing/core/" << f;
        EXPECT_TRUE(fs::is_directory(root / "tests/core" / f)) << "tests/core/" << f;
    }
}
