#include "bushing/core/support/display_number.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bushing::core {

double roundForDisplay(double value, int decimals, int significant) {
    if (!std::isfinite(value) || value == 0.0) return value;
    const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(value))));
    const int places = std::min(decimals, significant - 1 - magnitude);
    const double scale = std::pow(10.0, places);
    return std::round(value * scale) / scale;
}

std::string displayNumber(double value, int decimals, int significant) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    const double r = roundForDisplay(value, decimals, significant);
    int places = 0;
    if (r != 0.0) {
        const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(r))));
        places = std::clamp(std::min(decimals, significant - 1 - magnitude), 0, 17);
    }
    char b[400];
    std::snprintf(b, sizeof b, "%.*f", places, r);
    std::string s = b;
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

}  // namespace bushing::core
