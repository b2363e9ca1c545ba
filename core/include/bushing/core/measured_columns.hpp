#pragma once
// The columns of a measured-data CSV file: how a user names a role's column and its unit (kept in
// the design file for each reference, so the design header needs this and not the importer).
#include <string>

namespace bushing::core {

// Explicit column names (header text without unit); empty = find by alias.
struct ColumnMapping {
    std::string time, displacement, force;                   // loops
    std::string frequency, amplitude, stiffness, lossAngle;  // tables
    std::string test;                                        // tells tests apart in one file
};

// Units to read a column in instead of its header's (a rig that writes force in kN
// without saying so); empty = the header's unit, or the core unit when it names none.
// Same spellings as in headers: "ms", "m", "kN", "kN/mm", "rad", ...
struct ColumnUnits {
    std::string time, displacement, force;
    std::string frequency, amplitude, stiffness, lossAngle;
    bool empty() const {
        return time.empty() && displacement.empty() && force.empty() && frequency.empty() &&
               amplitude.empty() && stiffness.empty() && lossAngle.empty();
    }
};

}  // namespace bushing::core
