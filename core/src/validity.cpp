#include "bushing/core/validity.hpp"

#include <cmath>

#include "bushing/core/units.hpp"

namespace bushing::core {

std::vector<Issue> validate(const DirectionDesign& d) {
    return calibrate(d).issues;
}

double qsPhaseMaxPhaseQsDeg(double kQs, double ke) {
    const double s = 4.0 * (kQs - ke) / (kPi * kQs);
    if (s >= 1.0) return 90.0;
    if (s <= 0.0) return 0.0;
    return radToDeg(std::asin(s));
}

double originalMinFfmaxN(double kQs, double phaseDynDeg, double amplitudeMm) {
    return kPi * amplitudeMm * kQs * std::sin(degToRad(phaseDynDeg)) / 4.0;
}

}  // namespace bushing::core
