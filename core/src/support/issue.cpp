#include "bushing/core/support/issue.hpp"

namespace bushing::core {

bool hasErrors(const std::vector<Issue>& issues) {
    for (const auto& i : issues)
        if (i.severity == Severity::Error) return true;
    return false;
}

std::string formatIssue(const Issue& issue) {
    std::string s = issue.severity == Severity::Error ? "error" : "warning";
    s += " [";
    for (std::size_t k = 0; k < issue.inputs.size(); ++k) s += (k ? ", " : "") + issue.inputs[k];
    s += "]: " + issue.message;
    return s;
}

}  // namespace bushing::core
