#pragma once
// Units used at every interface of the core (translational directions):
//   length       mm        (names end in Mm)
//   force        N         (names end in N)
//   time         s         (names end in S)
//   frequency    Hz        (names end in Hz); angular frequency rad/s (RadPerS)
//   angle        degrees at interfaces (names end in Deg); radians only inside formulas
//   stiffness    N/mm      (NPerMm)
//   damping      N*s/mm    (NsPerMm)
//   energy       N*mm      (Nmm)
// Conversions happen only at the edges (file readers, exporters, UI) through the
// helpers below, each of which is tested.
#include <numbers>

namespace bushing::core {

inline constexpr double kPi = std::numbers::pi;

constexpr double degToRad(double deg) {
    return deg * kPi / 180.0;
}
constexpr double radToDeg(double rad) {
    return rad * 180.0 / kPi;
}
constexpr double hzToRadPerS(double hz) {
    return 2.0 * kPi * hz;
}
constexpr double radPerSToHz(double w) {
    return w / (2.0 * kPi);
}

// Length conversions for importers/exporters (m-N-s export, measured data in m).
constexpr double mToMm(double m) {
    return m * 1000.0;
}
constexpr double mmToM(double mm) {
    return mm / 1000.0;
}
// Stiffness: 1 N/mm = 1000 N/m.
constexpr double nPerMToNPerMm(double k) {
    return k / 1000.0;
}
// Force: 1 kN = 1000 N.
constexpr double kNToN(double f) {
    return f * 1000.0;
}

}  // namespace bushing::core
