#pragma once
// Shared by the FMU host test and the Wine cases writer: the six-direction design.
#include "bushing/core/design/design.hpp"

namespace bushing::test {

// Every direction modelled, every type and several routines: x the default design's
// (exact), y qs-phase, z hydro, rx kmax, ry linear (c 2 N*mm*s/deg), rz fractional-kv; the
// rotational directions take the same numbers in their units (deg, N*mm).
inline core::Design sixDirectionDesign() {
    core::Design d = core::defaultDesign();
    const core::DirectionDesign x = d.directions.at(core::Direction::X);
    core::DirectionDesign y = x, z = x, rx = x, ry = x, rz = x;
    y.routine = core::Routine::QsPhase;
    z.type = core::BushingType::Hydro;
    rx.routine = core::Routine::Kmax;
    ry.type = core::BushingType::Linear;
    ry.linear.cNsPerMm = 2.0;
    rz.routine = core::Routine::FractionalKelvinVoigt;
    d.directions[core::Direction::Y] = y;
    d.directions[core::Direction::Z] = z;
    d.directions[core::Direction::Rx] = rx;
    d.directions[core::Direction::Ry] = ry;
    d.directions[core::Direction::Rz] = rz;
    return d;
}

}  // namespace bushing::test
