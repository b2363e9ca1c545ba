#pragma once
// The columns of a measured-data CSV file: the roles the importer gives them, and how a
// user names a role's column and its unit (kept in the design file for each reference,
// so the design header needs this and not the importer).
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace bushing::core {

// What a column of a measured-data file holds. Loops: time, displacement, force (test
// tells several tests of one file apart); stiffness tables: frequency, stiffness, loss
// angle (amplitude optional).
enum class ColumnRole {
    Time,
    Displacement,
    Force,
    Frequency,
    Amplitude,
    Stiffness,
    LossAngle,
    Test
};
inline constexpr std::array<ColumnRole, 8> kColumnRoles = {
    ColumnRole::Time,      ColumnRole::Displacement, ColumnRole::Force,     ColumnRole::Frequency,
    ColumnRole::Amplitude, ColumnRole::Stiffness,    ColumnRole::LossAngle, ColumnRole::Test};

// What a file's tests move, as its columns say: lengths and forces (mm, m, N, kN, N/mm, ...)
// make a translational test; angles and torques (deg, rad, N*mm, N*m, N*m/deg, ..., or
// columns named "angle", "rotation", "twist", "torque", "moment") a rotational one. A file
// whose columns say neither (no units, names like "disp" and "force") is read in the units
// of the direction it is used with: mm and N, or deg and N*mm.
enum class MeasuredMotion { Unstated, Translational, Rotational };

// The role's name in the importer's messages and in DetectedColumn::role: "time",
// "displacement", "force", "frequency", "amplitude", "stiffness", "loss_angle", "test".
std::string_view columnRoleKey(ColumnRole r);

// Explicit columns: a header cell as written or its name without the unit ("Position
// Feedback" for "Position Feedback [mm]"), or "#N" for the N-th column (1-based, for a
// header whose names say nothing); empty = found by name or unit.
struct ColumnMapping {
    std::string time, displacement, force;                   // loops
    std::string frequency, amplitude, stiffness, lossAngle;  // tables
    std::string test;                                        // tells tests apart in one file

    std::string& operator[](ColumnRole r);
    const std::string& operator[](ColumnRole r) const;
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
    // The override of a role; nullptr for the test id, which has no unit.
    std::string* operator[](ColumnRole r);
    const std::string* operator[](ColumnRole r) const;
};

}  // namespace bushing::core
