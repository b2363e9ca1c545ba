#pragma once
// What the Adams writers (FIELD, dataset, .bus) share: numbers and comments as Adams reads
// them, the curve names of the six directions, and the refusal of a design with errors.
#include <string>

#include "bushing/core/design/design.hpp"

namespace bushing::core {

// Fortran-readable shortest round-trip form: digits, '.', 'E'. InputError if not finite.
std::string fortranNumber(double v);
// Comment lines ("! text"), word-wrapped to at most 80 characters.
std::string commentBlock(const std::string& text);
// FX, FY, FZ, TX, TY, TZ: the .bus curve of each direction (directionIndex order).
extern const char* const kCurveNames[6];
// The validity errors of every modelled direction, "; "-separated (empty: none).
std::string calibrationErrors(const Design& d);

}  // namespace bushing::core
