#pragma once
// The six directions of a bushing and the units their numbers are read in.
// Translational directions (x, y, z): mm and N. Rotational directions (rx, ry, rz): the
// same numbers read as deg and N*mm (the Adams export converts deg -> rad), so a
// "stiffness" is N*mm/deg and a "displacement" is an angle. The core computes in one set
// of numbers either way; only the labels differ.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace bushing::core {

enum class Direction { X, Y, Z, Rx, Ry, Rz };

// File order: x, y, z, rx, ry, rz.
inline constexpr std::array<Direction, 6> kAllDirections = {
    Direction::X, Direction::Y, Direction::Z, Direction::Rx, Direction::Ry, Direction::Rz};
// The directions' names in file order (the design file's keys under "directions").
inline constexpr const char* kDirectionNames[] = {"x", "y", "z", "rx", "ry", "rz"};

// "x" .. "rz": the design file's key, the par-list's and the designer's name of it.
// Directions travel as Direction; names are made and read only at the edges (files,
// command line, messages, the designer's tabs).
constexpr const char* directionName(Direction d) {
    return kDirectionNames[static_cast<int>(d)];
}
// The direction a name denotes; nullopt for anything but "x" .. "rz".
constexpr std::optional<Direction> directionFromName(std::string_view name) {
    for (Direction d : kAllDirections)
        if (std::string_view(directionName(d)) == name) return d;
    return std::nullopt;
}
// Index 0..5 (the par-list's direction code minus one).
constexpr int directionIndex(Direction d) {
    return static_cast<int>(d);
}

// rx, ry, rz.
constexpr bool isRotational(Direction d) {
    return d >= Direction::Rx;
}

// What an input or a plotted number measures.
enum class UnitKind {
    None,       // a count
    Frequency,  // Hz
    Angle,      // phase or loss angle, deg
    Length,     // displacement: mm, rotational deg
    Force,      // N, rotational N*mm
    Stiffness,  // N/mm, rotational N*mm/deg
    Cubic,      // N/mm^3, rotational N*mm/deg^3
    Damping,    // N*s/mm, rotational N*mm*s/deg
};
// Ascii for terminals and files ("N*mm/deg^3"), Unicode for the designer ("N·mm/deg³").
enum class UnitText { Ascii, Unicode };

// The one unit-label function: the unit of `kind` in a translational or rotational
// direction. Empty for None.
std::string unitLabel(UnitKind kind, bool rotational, UnitText text = UnitText::Ascii);

// Labels of one direction as the designer, the CLI and the exports show them.
struct DirectionUnits {
    bool rotational = false;
    std::string displacement = "mm";       // x, x0, x1, x2
    std::string force = "N";               // F, Ffmax
    std::string stiffness = "N/mm";        // K, K_qs, K_dyn, k
    std::string damping = "N*s/mm";        // c of a linear direction
    std::string displacementSymbol = "x";  // axis symbols
    std::string forceSymbol = "F";
    std::string displacementName = "Displacement";
    std::string forceName = "Force";
};
// Of a translational or a rotational direction.
DirectionUnits directionUnitsFor(bool rotational, UnitText text = UnitText::Ascii);
inline DirectionUnits directionUnits(Direction d, UnitText text = UnitText::Ascii) {
    return directionUnitsFor(isRotational(d), text);
}

}  // namespace bushing::core
