#include "bushing/core/support/number_format.hpp"

#include <charconv>

namespace bushing::core {

std::string formatNumber(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace bushing::core
