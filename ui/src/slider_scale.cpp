#include "bushing/ui/slider_scale.hpp"

#include <algorithm>
#include <cmath>

namespace bushing::ui {

SliderScale::SliderScale(double min, double max, bool logarithmic, int positions)
    : min_(min), max_(max), log_(logarithmic && min > 0.0), positions_(std::max(1, positions)) {}

int SliderScale::position(double value) const {
    if (!std::isfinite(value) || value <= min_) return 0;
    if (value >= max_) return positions_;
    const double t =
        log_ ? std::log(value / min_) / std::log(max_ / min_) : (value - min_) / (max_ - min_);
    return static_cast<int>(std::lround(t * positions_));
}

double SliderScale::value(int position) const {
    const double t = static_cast<double>(std::clamp(position, 0, positions_)) / positions_;
    return log_ ? min_ * std::pow(max_ / min_, t) : min_ + t * (max_ - min_);
}

SliderScale sliderScaleAround(double value, bool logarithmic, double linearFloor, int positions,
                              double stepFraction) {
    const int n = std::max(2, positions);
    const double half = 0.5 * n;
    if (!std::isfinite(value)) value = 0.0;
    if (logarithmic && value > 0.0) {
        const double ratio = std::pow(1.0 + stepFraction, half);
        return SliderScale(value / ratio, value * ratio, true, n);
    }
    double step = stepFraction * std::max(std::abs(value), std::abs(linearFloor));
    if (!(step > 0.0) || !std::isfinite(step)) step = stepFraction;
    return SliderScale(value - half * step, value + half * step, false, n);
}

}  // namespace bushing::ui
