#pragma once
// A validity finding: what is wrong, which inputs (design-file key paths relative to the
// direction, e.g. "calibration.k_qs"), and in the designer's words what to change.
#include <string>
#include <vector>

namespace bushing::core {

enum class Severity { Error, Warning };

struct Issue {
    Severity severity = Severity::Error;
    std::vector<std::string> inputs;  // key paths, first is the main one
    std::string message;
};

bool hasErrors(const std::vector<Issue>& issues);
std::string formatIssue(const Issue& issue);  // "error [calibration.k_qs]: message"

}  // namespace bushing::core
