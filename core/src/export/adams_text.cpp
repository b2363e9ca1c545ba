#include "adams_text.hpp"

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/support/errors.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "bushing/core/support/number_format.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

// Fortran-readable shortest round-trip form: digits, '.', 'E'.
std::string fortranNumber(double v) {
    if (!std::isfinite(v))
        throw InputError("", 0, 0, "",
                         "a model constant is not a finite number: the design cannot be exported "
                         "(check its inputs)");
    std::string s = formatNumber(v);
    for (char& c : s)
        if (c == 'e') c = 'E';
    return s;
}

// Comment lines ("! text"), word-wrapped to at most 80 characters.
std::string commentBlock(const std::string& text) {
    std::string out, line = "!";
    std::istringstream words(text);
    std::string w;
    while (words >> w) {
        if (w.size() > 76) w = w.substr(0, 73) + "...";
        if (line.size() + 1 + w.size() > 80) {
            out += line + "\n";
            line = "!  ";
        }
        line += (line.size() > 1 && line != "!  " ? " " : (line == "!" ? " " : "")) + w;
    }
    return out + line + "\n";
}

const char* const kCurveNames[6] = {"FX", "FY", "FZ", "TX", "TY", "TZ"};

std::string calibrationErrors(const Design& d) {
    std::string msg;
    for (const auto& [dir, r] : modelledDirections(d)) {
        const CalibrationResult c = calibrate(r);
        for (const auto& i : c.issues)
            if (i.severity == Severity::Error)
                msg += (msg.empty() ? "" : "; ") + std::string("directions.") + directionName(dir) +
                       ": " + formatIssue(i);
    }
    return msg;
}

}  // namespace bushing::core
