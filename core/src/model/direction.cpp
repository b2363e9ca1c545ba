#include "bushing/core/model/direction.hpp"

namespace bushing::core {

std::string unitLabel(UnitKind kind, bool rotational, UnitText text) {
    const bool u = text == UnitText::Unicode;
    const std::string dot = u ? "\u00b7" : "*";
    const std::string cube = u ? "\u00b3" : "^3";
    const std::string moment = "N" + dot + "mm";  // N*mm
    switch (kind) {
        case UnitKind::None:
            return {};
        case UnitKind::Frequency:
            return "Hz";
        case UnitKind::Angle:
            return "deg";
        case UnitKind::Length:
            return rotational ? "deg" : "mm";
        case UnitKind::Force:
            return rotational ? moment : "N";
        case UnitKind::Stiffness:
            return rotational ? moment + "/deg" : "N/mm";
        case UnitKind::Cubic:
            return rotational ? moment + "/deg" + cube : "N/mm" + cube;
        case UnitKind::Damping:
            return rotational ? moment + dot + "s/deg" : "N" + dot + "s/mm";
    }
    return {};
}

DirectionUnits directionUnitsFor(bool rotational, UnitText text) {
    DirectionUnits u;
    u.rotational = rotational;
    u.displacement = unitLabel(UnitKind::Length, rotational, text);
    u.force = unitLabel(UnitKind::Force, rotational, text);
    u.stiffness = unitLabel(UnitKind::Stiffness, rotational, text);
    u.damping = unitLabel(UnitKind::Damping, rotational, text);
    if (rotational) {
        u.displacementSymbol = text == UnitText::Unicode ? "\u03b8" : "theta";
        u.forceSymbol = "T";
        u.displacementName = "Rotation";
        u.forceName = "Torque";
    }
    return u;
}

}  // namespace bushing::core
