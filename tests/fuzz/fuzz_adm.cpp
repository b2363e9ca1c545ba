// Fuzz target: the .adm fragment reader (parseAdm).
// Invariants of an accepted fragment: every statement has a name (an upper-case word) and
// a positive id, at
// most 30 USER constants, all finite, statements in line order within the text, and every
// line of the text at most 80 characters (the reader refuses longer ones).
#include <cctype>
#include <cmath>

#include "bushing/core/export/adams.hpp"
#include "fuzz_support.hpp"

using namespace bushing::core;
using bushing::fuzz::violated;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = bushing::fuzz::asText(data, size);
    std::vector<AdmStatement> statements;
    try {
        statements = parseAdm(text, "fuzz.adm");
    } catch (const InputError&) {
        return 0;
    }
    int lines = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i <= text.size(); ++i) {
        if (i == text.size() || text[i] == '\n') {
            std::size_t len = i - lineStart;
            if (len > 0 && text[i - 1] == '\r') --len;
            if (len > 80)
                violated("fuzz_adm", "accepted a line of " + std::to_string(len) + " characters");
            if (i < text.size()) ++lines;
            lineStart = i + 1;
        }
    }
    int previousLine = 0;
    for (const AdmStatement& st : statements) {
        if (st.name.empty() || !std::isalpha(static_cast<unsigned char>(st.name[0])))
            violated("fuzz_adm", "statement without a name at line " + std::to_string(st.line));
        for (char c : st.name)
            if (!(std::isupper(static_cast<unsigned char>(c)) ||
                  std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
                violated("fuzz_adm", "statement name '" + st.name + "' is not an upper-case word");
        if (st.id <= 0) violated("fuzz_adm", "non-positive id accepted");
        if (st.line <= previousLine || st.line > lines)
            violated("fuzz_adm", "statement line out of order");
        previousLine = st.line;
        if (st.userConstants.size() > static_cast<std::size_t>(kMaxUserConstants))
            violated("fuzz_adm",
                     "accepted " + std::to_string(st.userConstants.size()) + " USER constants");
        for (double v : st.userConstants)
            if (!std::isfinite(v)) violated("fuzz_adm", "accepted a non-finite USER constant");
        if (!st.userConstants.empty() && !st.arguments.count("FUNCTION"))
            violated("fuzz_adm", "USER constants without a FUNCTION argument");
    }
    return 0;
}
