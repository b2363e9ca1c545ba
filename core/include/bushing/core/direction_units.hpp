#pragma once
// Unit labels of one direction as the designer, the CLI and the exports show them.
// Translational directions (x, y, z): mm and N. Rotational directions (rx, ry, rz): the
// same numbers read as deg and N*mm (adams.cpp converts deg -> rad at export), so a
// "stiffness" is N*mm/deg and a "displacement" is an angle. Header-only, additive: the
// core computes in one set of numbers either way, only the labels differ.
#include <string>

namespace bushing::core {

struct DirectionUnits {
    bool rotational = false;
    std::string displacement = "mm";       // x, x0, x1, x2
    std::string force = "N";               // F, Ffmax
    std::string stiffness = "N/mm";        // K, K_qs, K_dyn, k
    std::string damping = "N*s/mm";        // c of a linear direction
    std::string cubic = "N/mm^3";          // elastic c1, c2
    std::string displacementSymbol = "x";  // axis symbols
    std::string forceSymbol = "F";
    std::string displacementName = "Displacement";
    std::string forceName = "Force";
};

inline DirectionUnits directionUnits(bool rotational) {
    if (!rotational) return {};
    return {.rotational = true,
            .displacement = "deg",
            .force = "N*mm",
            .stiffness = "N*mm/deg",
            .damping = "N*mm*s/deg",
            .cubic = "N*mm/deg^3",
            .displacementSymbol = "theta",
            .forceSymbol = "T",
            .displacementName = "Rotation",
            .forceName = "Torque"};
}

// "rx", "ry", "rz" are rotational (core::isRotational); everything else translational.
inline DirectionUnits directionUnits(const std::string& direction) {
    return directionUnits(direction.size() == 2 && direction[0] == 'r');
}

}  // namespace bushing::core
