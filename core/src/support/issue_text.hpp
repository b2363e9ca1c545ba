#pragma once
// What the validity checks and the calibration routines share to word their findings
// (internal): the key paths of the inputs they name and the number format.
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "bushing/core/support/issue.hpp"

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

// Viscous law through a target at f_cal; error issues if not realisable with
// non-negative k_i, c_i (0 < arg T <= 90 deg).
inline bool checkViscousTarget(std::complex<double> tv, const std::string& source,
                               std::vector<std::string> inputs, const std::string& remedyStiffness,
                               const std::string& remedyDamping, std::vector<Issue>& out) {
    bool ok = true;
    if (!(tv.imag() > 0.0)) {
        out.push_back(
            error(inputs, "no damping is left for the viscous network at f_cal: " + source +
                              " already gives " + num(-tv.imag() + 0.0) +
                              " N/mm more out-of-phase stiffness than the dynamic point has. " +
                              remedyDamping));
        ok = false;
    }
    if (!(tv.real() >= 0.0)) {
        out.push_back(error(
            inputs,
            "the viscous network would need negative in-phase stiffness at f_cal (" +
                num(tv.real()) + " N/mm), which no spring-damper network has: " + source +
                " already exceeds the dynamic point's in-phase stiffness K_dyn*cos(phi_dyn). " +
                remedyStiffness));
        ok = false;
    }
    return ok;
}

}  // namespace bushing::core::detail
