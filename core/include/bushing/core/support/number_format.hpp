#pragma once
// Numbers as text that reads back exactly: the CSV writers, the exports and messages.
#include <string>

namespace bushing::core {

// Shortest text that reads back to the same double ("%.17g" trimmed).
std::string formatNumber(double v);

}  // namespace bushing::core
