// The boundaries between targets, enforced: the core's public headers include only the
// standard library and each other (Eigen, nlohmann_json and Ceres are linked privately, so
// a consumer of bushing_core cannot use them through it), and the design header does not
// pull in the measured-data importer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kPublicHeaders = fs::path(BUSHING_SOURCE_DIR) / "core/include/bushing/core";

// Header ("folder/name.hpp") -> the targets of its #include lines, as written.
std::map<std::string, std::vector<std::string>> publicIncludes() {
    std::map<std::string, std::vector<std::string>> out;
    const std::regex include(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
    for (const auto& e : fs::recursive_directory_iterator(kPublicHeaders)) {
        if (!e.is_regular_file() || e.path().extension() != ".hpp") continue;
        std::ifstream in(e.path());
        std::vector<std::string>& targets =
            out[fs::relative(e.path(), kPublicHeaders).generic_string()];
        std::string line;
        std::smatch m;
        while (std::getline(in, line))
            if (std::regex_search(line, m, include)) targets.push_back(m[1]);
    }
    return out;
}

// The public headers `header` includes, directly or through others.
std::set<std::string> closure(const std::string& header) {
    const auto all = publicIncludes();
    std::set<std::string> seen;
    std::vector<std::string> todo{header};
    while (!todo.empty()) {
        const std::string h = todo.back();
        todo.pop_back();
        const auto it = all.find(h);
        if (it == all.end()) continue;
        for (const std::string& target : it->second) {
            const std::string prefix = "bushing/core/";
            if (target.rfind(prefix, 0) != 0) continue;
            const std::string name = target.substr(prefix.size());
            if (seen.insert(name).second) todo.push_back(name);
        }
    }
    return seen;
}

}  // namespace

TEST(Boundary, PublicCoreHeadersIncludeOnlyTheStandardLibraryAndEachOther) {
    const auto all = publicIncludes();
    ASSERT_GT(all.size(), 20u);
    // standard headers are single words (<vector>, <complex>); third-party ones are not
    // (<Eigen/Dense>, <nlohmann/json.hpp>, <ceres/ceres.h>)
    const std::regex standard(R"([a-z_]+)");
    for (const auto& [header, targets] : all) {
        for (const std::string& t : targets) {
            const bool own = t.rfind("bushing/core/", 0) == 0 && all.count(t.substr(13));
            EXPECT_TRUE(own || std::regex_match(t, standard)) << header << " includes " << t;
        }
    }
}

TEST(Boundary, InternalHeadersStayInternal) {
    const auto all = publicIncludes();
    for (const char* internal : {"nnls.hpp", "text.hpp", "quadrature.hpp", "adams_text.hpp",
                                 "csv_tokenizer.hpp", "column_words.hpp", "line_search.hpp"})
        for (const auto& [header, targets] : all)
            EXPECT_NE(fs::path(header).filename(), internal) << header;
    // the CLI and the FIESUB evaluator live with their executables, not in the core
    for (const char* moved : {"cli.hpp", "fiesub_instance.hpp"})
        for (const auto& [header, targets] : all)
            EXPECT_NE(fs::path(header).filename(), moved) << header;
}

TEST(Boundary, TheDesignHeaderDoesNotPullInTheImporter) {
    const std::set<std::string> design = closure("design/design.hpp");
    EXPECT_TRUE(design.count("design/measured_columns.hpp"));
    EXPECT_FALSE(design.count("measured/measured.hpp"));
    EXPECT_FALSE(design.count("measured/csv.hpp"));
}
