#pragma once
// Plain decimal numbers as test rigs write them, read in one pass over their characters
// (internal; the measured-data importer's fast path).
#include <cstdint>

namespace bushing::core::detail {

// Reads the number at [p, end) if it has the plain form [+|-] digits [point digits]
// [(e|E) [+|-] digits] and its value is m * 10^k with an integer m <= 2^53 (at most 19
// digits written) and |k| <= 22: then m and 10^k are exact doubles and one IEEE multiply
// or divide rounds their product or quotient correctly (Clinger's fast path), the value
// std::from_chars gives. Returns the end of the number and sets `v`; nullptr (v untouched)
// for anything else (".5", "1.", "1e", 17 significant digits, "1e300", "inf"), which the
// caller reads with std::from_chars. The point is '.', or also ',' when `commaToo` (the
// importer's decimal-comma files, which read either).
inline const char* parsePlainDecimal(const char* p, const char* end, bool commaToo, double& v) {
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const auto digit = [](char c) { return static_cast<unsigned char>(c - '0') < 10; };
    bool negative = false;
    if (p != end && (*p == '-' || *p == '+')) negative = *p++ == '-';
    std::uint64_t m = 0;  // wraps for more than 19 digits, which are refused below
    const char* first = p;
    while (p != end && digit(*p)) m = m * 10 + static_cast<unsigned>(*p++ - '0');
    const auto intDigits = p - first;
    long fracDigits = 0;
    if (p != end && (*p == '.' || (commaToo && *p == ','))) {
        const char* f = ++p;
        while (p != end && digit(*p)) m = m * 10 + static_cast<unsigned>(*p++ - '0');
        fracDigits = p - f;
        if (fracDigits == 0) return nullptr;
    }
    if (intDigits == 0 || intDigits + fracDigits > 19) return nullptr;
    long exponent = 0;
    if (p != end && (*p == 'e' || *p == 'E')) {
        ++p;
        bool negativeExponent = false;
        if (p != end && (*p == '-' || *p == '+')) negativeExponent = *p++ == '-';
        const char* e = p;
        while (p != end && digit(*p) && p - e < 4) exponent = exponent * 10 + (*p++ - '0');
        if (p == e || (p != end && digit(*p))) return nullptr;
        if (negativeExponent) exponent = -exponent;
    }
    if (m > (std::uint64_t{1} << 53)) return nullptr;
    const long k = exponent - fracDigits;
    if (k < -22 || k > 22) return nullptr;
    const double x =
        k < 0 ? static_cast<double>(m) / kPow10[-k] : static_cast<double>(m) * kPow10[k];
    v = negative ? -x : x;
    return p;
}

}  // namespace bushing::core::detail
