#pragma once
// What the validity checks and the calibration routines share to word their findings
// (internal): the key paths of the inputs they name and the number format.
#include <cstdio>
#include <string>
#include <vector>

#include "bushing/core/issue.hpp"

namespace bushing::core::detail {

inline constexpr const char* kFcal = "calibration.frequency_hz";
inline constexpr const char* kFqs = "calibration.qs_frequency_hz";
inline constexpr const char* kAmp = "calibration.amplitude";
inline constexpr const char* kKqs = "calibration.k_qs";
inline constexpr const char* kPqs = "calibration.phase_qs_deg";
inline constexpr const char* kKdyn = "calibration.k_dyn";
inline constexpr const char* kPdyn = "calibration.phase_dyn_deg";
inline constexpr const char* kFfmax = "calibration.ffmax";
inline constexpr const char* kKmaxF = "calibration.kmax_friction";
inline constexpr const char* kEk = "elastic.k";
inline constexpr const char* kEx1 = "elastic.x1";
inline constexpr const char* kEx2 = "elastic.x2";
inline constexpr const char* kEkmax = "elastic.kmax";
inline constexpr const char* kBranches = "viscous.branches";

// A number in a message: 4 significant digits unless told.
inline std::string num(double v, int digits = 4) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

inline Issue error(std::vector<std::string> inputs, std::string msg) {
    return {Severity::Error, std::move(inputs), std::move(msg)};
}
inline Issue warning(std::vector<std::string> inputs, std::string msg) {
    return {Severity::Warning, std::move(inputs), std::move(msg)};
}

}  // namespace bushing::core::detail
