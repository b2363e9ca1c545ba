#pragma once
// Shared helpers for physics tests: relative tolerance and the default design.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"

namespace bushing::core::test {

inline ::testing::AssertionResult relNear(double actual, double expected, double relTol) {
    const double err = std::abs(actual - expected) / std::max(std::abs(expected), 1e-300);
    if (err <= relTol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "actual " << actual << " vs expected " << expected
                                         << ": relative error " << err << " > " << relTol;
}

inline DirectionDesign defaultRubber() {
    return defaultDesign().directions.at(Direction::X);
}

// Every model the designer and the library run: each rubber routine on the default rubber
// direction, then linear (c = 1.5 N*s/mm) and hydro.
struct ModelKind {
    const char* label;  // the routine's name, "linear" or "hydro"
    DirectionDesign design;
};
inline std::vector<ModelKind> everyModel() {
    std::vector<ModelKind> out;
    for (Routine r : allRoutines()) {
        DirectionDesign d = defaultRubber();
        d.routine = r;
        out.push_back({routineName(r).data(), d});
    }
    DirectionDesign lin = defaultRubber(), hydro = lin;
    lin.type = BushingType::Linear;
    lin.linear.cNsPerMm = 1.5;
    hydro.type = BushingType::Hydro;
    out.push_back({"linear", lin});
    out.push_back({"hydro", hydro});
    return out;
}

// A design with one direction x.
inline Design designWith(const DirectionDesign& x) {
    Design d;
    d.name = "n";
    d.directions[Direction::X] = x;
    return d;
}

}  // namespace bushing::core::test
