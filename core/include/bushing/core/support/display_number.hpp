#pragma once
// Numbers as a designer reads and types them: the designer's sliders and the datasheet
// round with the same rule, so a value reads the same in the window and on the sheet.
#include <string>

namespace bushing::core {

// Rounds to at most `decimals` places and no more than `significant` significant digits
// (1096.48 -> 1096 at 4 digits; 0.031234 -> 0.0312 at 4 decimals). Zero and non-finite
// values come back unchanged.
double roundForDisplay(double value, int decimals, int significant = 4);

// The text of roundForDisplay(value, decimals, significant) without trailing zeros and
// without an exponent: "4009", "0.01199", "2.5", "-0.5"; "nan" / "inf" as such.
std::string displayNumber(double value, int decimals, int significant = 4);

}  // namespace bushing::core
