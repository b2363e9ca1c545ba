#pragma once
// Shared by the Adams tests (tests/adams) and the FIESUB soak test (tests/hardening): the
// FIESUB library loaded with dlopen as a solver loads it, and the three-direction design
// the exports and the library are driven with.
#include <dlfcn.h>

#include "bushing/core/design/design.hpp"
#include "fiesub.h"

namespace bushing::core::test {

// libbushing_fiesub.so (BUSHING_FIESUB_PATH), opened once per process; `handle` is null
// when dlopen failed (dlerror() says why), an entry point is null when it is missing.
struct FiesubLibrary {
    using FiesubC = void (*)(const sAdamsField*, double, double*, double*, int, int, double*,
                             double*, double*);
    using FiesubF = void (*)(const int*, const double*, const double*, const int*, const double*,
                             const double*, const int*, const int*, double*, double*, double*);
    using ResetFn = void (*)();
    using ErrorFn = const char* (*)(int);
    using SetHostFn = void (*)(const BushingFiesubHost*);

    void* handle = nullptr;
    FiesubC c = nullptr;          // Fiesub: the C entry point
    FiesubF f = nullptr;          // fiesub_: the FORTRAN entry point
    ResetFn reset = nullptr;      // bushing_fiesub_reset: forgets every field's state
    ErrorFn lastError = nullptr;  // bushing_fiesub_last_error(field id)
    SetHostFn setHost = nullptr;  // bushing_fiesub_set_host: the Adams utilities it calls

    FiesubLibrary() {
        handle = dlopen(BUSHING_FIESUB_PATH, RTLD_NOW | RTLD_LOCAL);
        if (!handle) return;
        c = reinterpret_cast<FiesubC>(dlsym(handle, "Fiesub"));
        f = reinterpret_cast<FiesubF>(dlsym(handle, "fiesub_"));
        reset = reinterpret_cast<ResetFn>(dlsym(handle, "bushing_fiesub_reset"));
        lastError = reinterpret_cast<ErrorFn>(dlsym(handle, "bushing_fiesub_last_error"));
        setHost = reinterpret_cast<SetHostFn>(dlsym(handle, "bushing_fiesub_set_host"));
    }
};

inline FiesubLibrary& fiesubLibrary() {
    static FiesubLibrary l;
    return l;
}

// Three modelled rubber directions: x the default design's (exact routine); y the same on
// the qs-phase routine at 0.8 mm, with inputs whose par-list values need all 17 digits; z a
// softer bushing (exact routine, elastic K 300 N/mm, x2 4 mm).
inline Design threeDirectionDesign() {
    Design d;
    d.name = "three directions";
    d.directions[Direction::X] = defaultDesign().directions.at(Direction::X);
    DirectionDesign y = d.directions.at(Direction::X);
    y.routine = Routine::QsPhase;
    y.calibration.amplitudeMm = 0.8;
    y.calibration.kQsNPerMm = 1.0 / 3.0 * 2700.0 + 1e-9;  // digits that need the full 17
    y.calibration.kDynNPerMm = 1234.5678901234567;
    y.calibration.phaseDynDeg = 10.123456789012345;
    DirectionDesign z = d.directions.at(Direction::X);
    z.elastic.kNPerMm = 300.0;
    z.elastic.kmaxNPerMm = 2500.0;
    z.elastic.x2Mm = 4.0;
    z.calibration.kQsNPerMm = 450.0;
    z.calibration.kDynNPerMm = 560.0;
    d.directions[Direction::Y] = y;
    d.directions[Direction::Z] = z;
    return d;
}

}  // namespace bushing::core::test
