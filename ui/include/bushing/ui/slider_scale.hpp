#pragma once
// Maps an input's typical range onto the integer positions of a QSlider, linearly or
// logarithmically, so one slider step is a similar relative change across the range.
#include "bushing/core/support/display_number.hpp"

namespace bushing::ui {

class SliderScale {
  public:
    // min < max; a logarithmic scale needs min > 0. `positions` slider steps (>= 1).
    SliderScale(double min, double max, bool logarithmic, int positions = 1000);

    int positions() const { return positions_; }
    double min() const { return min_; }
    double max() const { return max_; }
    bool logarithmic() const { return log_; }

    // Nearest position for a value; values outside [min, max] pin to the ends.
    int position(double value) const;
    // Value at a position (0..positions()), unrounded.
    double value(int position) const;

  private:
    double min_;
    double max_;
    bool log_;
    int positions_;
};

// A slider's span centred on `value` (issue 25): `positions` steps (>= 2), each moving the
// value by `stepFraction` of itself: on a log scale (a positive value, `logarithmic`) a ratio
// of 1 + stepFraction a step; otherwise by stepFraction * max(|value|, linearFloor), so a
// value at or near zero still moves. position(value) is positions / 2.
SliderScale sliderScaleAround(double value, bool logarithmic, double linearFloor, int positions,
                              double stepFraction);

// Rounds a slider value to what a designer would type (core/display_number.hpp: the
// datasheet prints its numbers with the same rule).
using core::roundForDisplay;

}  // namespace bushing::ui
