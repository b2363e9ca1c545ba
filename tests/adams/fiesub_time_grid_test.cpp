// The FIESUB evaluator (adams/field_instance.hpp: the Adams library's and the FMU's
// Co-Simulation step) on a solver's time grid. A host stepping with a fixed h hands over
// steps that differ from h in their last bits (t = 1000 s + k 1e-3 s: two step sizes
// 1.1e-10 apart, mixed); the evaluator keys its step coefficients on the step size to a
// relative tolerance (FieldInstance::kStepTolerance) and takes a nearby step to first order
// about the cached one. Here its forces and tangents over long runs are compared with a
// reference that computes every step's coefficients afresh (Model::stepCoefficients and
// stepInPlace, what the evaluator did before): equal to 1e-12 of peak on the grid and with
// steps spread over the whole tolerance, and bit for bit when the steps differ by more.
// (Measured: 1.7e-16 of peak on both grids. Sharing the cached decays as they are gives
// 3.5e-12 on the grid and, at a tolerance of 1e-8, 1.6e-9 across it; the first-order
// decays without the expm1 offset of a slow branch 2.5e-13 and 7e-12: both fail here.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/export/par_list.hpp"
#include "bushing/core/model/model.hpp"
#include "field_instance.hpp"

using namespace bushing::core;
using bushing::adams::FieldInstance;

namespace {

enum class Grid {
    Rounded,          // t = 1000 s + k 1e-3 s: the rounding of t alone
    WithinTolerance,  // steps h (1 + s tolerance), s = -0.45, 0 or 0.45 at random
    BeyondTolerance,  // steps h (1 -+ 3 tolerance) in turn: no two may share coefficients
};

struct Case {
    const char* name;
    DirectionDesign design;
    UnitSystem units;
};
void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name;
}

DirectionDesign defaultX() {
    return defaultDesign().directions.at(Direction::X);
}
DirectionDesign withRoutine(Routine r) {
    DirectionDesign d = defaultX();
    d.routine = r;
    return d;
}
DirectionDesign hydro() {
    DirectionDesign d = defaultX();
    d.type = BushingType::Hydro;
    return d;
}
DirectionDesign linear() {
    DirectionDesign d = defaultX();
    d.type = BushingType::Linear;
    d.linear.cNsPerMm = 1.5;
    return d;
}

struct Worst {
    double force = 0.0, peakForce = 0.0;
    double tangent = 0.0, peakTangent = 0.0;
    bool bitwise = true;
};

// Drives the evaluator and the reference through `steps` steps of about 1 ms from t = 1000 s,
// a 15 Hz sine of 0.5 mm and a 40.5 Hz one of 0.15 mm about a 1 mm preload (times
// `lengthPerMm`, the par-list's length unit per mm), partials on every call.
Worst run(const Case& c, Grid grid, int steps) {
    const std::vector<double> par = encodeParList(calibrate(c.design).parameters, c.design.routine,
                                                  Direction::X, c.units, c.design.type);
    FieldInstance field(par.data(), static_cast<int>(par.size()));
    const Model model(decodeParList(par.data(), static_cast<int>(par.size())).modelUnits.values);
    const double scale = c.units == UnitSystem::MNS ? 1e-3 : 1.0;
    const double w = 2.0 * std::numbers::pi * 15.0;
    const auto xAt = [&](double tau) {
        return scale * (1.0 + 0.5 * std::sin(w * tau) + 0.15 * std::sin(2.7 * w * tau));
    };
    const auto vAt = [&](double tau) {
        return scale * w * (0.5 * std::cos(w * tau) + 0.405 * std::cos(2.7 * w * tau));
    };
    constexpr double t0 = 1000.0, h = 1e-3;
    // WithinTolerance: h (1 + s tolerance), s one of -0.45, 0, 0.45 at random (any two
    // within 0.9 tolerance of each other); BeyondTolerance: h (1 -+ 3 tolerance) in turn
    const double tolerance = FieldInstance::kStepTolerance;
    std::uint64_t seed = 0x9E3779B97F4A7C15ull;
    const auto nextStep = [&](int k) {
        switch (grid) {
            case Grid::WithinTolerance:
                seed = seed * 6364136223846793005ull + 1442695040888963407ull;
                return h * (1.0 + 0.45 * tolerance *
                                      static_cast<double>(static_cast<int>(seed >> 62) % 3 - 1));
            case Grid::BeyondTolerance:
                return h * (1.0 + (k % 2 ? 3.0 : -3.0) * tolerance);
            default:
                return 0.0;
        }
    };

    // the reference: the same model, every step's coefficients computed afresh
    BergState friction;
    std::vector<double> branch(model.branchCount()), decays(model.branchCount() + 1);
    ExtraState extra;
    double disp[6] = {}, velo[6] = {}, out[6], dfd[36], dfv[36];
    double t = t0, xPrev = xAt(0.0);
    model.relaxAt(xPrev, friction, branch.data(), extra);
    disp[0] = xPrev;
    field.evaluate(t, disp, velo, true, 0, out, dfd, dfv);  // the first call: relaxed at x

    Worst worst;
    for (int k = 1; k <= steps; ++k) {
        const double tNext =
            grid == Grid::Rounded ? t0 + static_cast<double>(k) * h : t + nextStep(k);
        const double hk = tNext - t;  // exact (Sterbenz), as the evaluator takes it
        t = tNext;
        const double x = xAt(t - t0), v = vAt(t - t0);
        disp[0] = x;
        velo[0] = v;
        field.evaluate(t, disp, velo, true, 0, out, dfd, dfv);
        const StepCoefficients fresh = model.stepCoefficients(hk, decays.data());
        double dFdx = 0.0;
        const double f = model.stepInPlace(friction, branch.data(), branch.data(), extra, xPrev, x,
                                           v, &fresh, &dFdx);
        xPrev = x;
        worst.force = std::max(worst.force, std::abs(-out[0] - f));
        worst.peakForce = std::max(worst.peakForce, std::abs(f));
        worst.tangent = std::max(worst.tangent, std::abs(-dfd[0] - dFdx));
        worst.peakTangent = std::max(worst.peakTangent, std::abs(dFdx));
        worst.bitwise = worst.bitwise && -out[0] == f && -dfd[0] == dFdx;
    }
    return worst;
}

class FiesubTimeGrid : public ::testing::TestWithParam<Case> {};

constexpr int kSteps = 200000;  // 200 s: 3000 cycles at 15 Hz

TEST_P(FiesubTimeGrid, RoundedGridEqualsFreshCoefficientsTo1e12OfPeak) {
    const Worst w = run(GetParam(), Grid::Rounded, kSteps);
    ASSERT_GT(w.peakForce, 0.0);
    EXPECT_LE(w.force, 1e-12 * w.peakForce) << "of peak " << w.peakForce;
    EXPECT_LE(w.tangent, 1e-12 * w.peakTangent) << "of peak " << w.peakTangent;
    RecordProperty("force_error_of_peak", std::to_string(w.force / w.peakForce));
}

// Steps anywhere within the tolerance of one another (90 times the rounding above): the
// first-order step is still exact to round-off, so the tolerance is not an accuracy knob.
TEST_P(FiesubTimeGrid, StepsAcrossTheToleranceEqualFreshCoefficientsTo1e12OfPeak) {
    const Worst w = run(GetParam(), Grid::WithinTolerance, kSteps);
    ASSERT_GT(w.peakForce, 0.0);
    EXPECT_LE(w.force, 1e-12 * w.peakForce) << "of peak " << w.peakForce;
    EXPECT_LE(w.tangent, 1e-12 * w.peakTangent) << "of peak " << w.peakTangent;
}

// Steps further apart than the tolerance share nothing: every step's coefficients are
// computed as the reference computes them, bit for bit.
TEST_P(FiesubTimeGrid, StepsBeyondTheToleranceAreComputedAfresh) {
    EXPECT_TRUE(run(GetParam(), Grid::BeyondTolerance, 20000).bitwise);
}

INSTANTIATE_TEST_SUITE_P(
    Models, FiesubTimeGrid,
    ::testing::Values(Case{"rubber_exact_mm", defaultX(), UnitSystem::MmNS},
                      Case{"rubber_exact_m", defaultX(), UnitSystem::MNS},
                      Case{"rubber_fractional_kv", withRoutine(Routine::FractionalKelvinVoigt),
                           UnitSystem::MmNS},
                      Case{"rubber_variable_frequency", withRoutine(Routine::VariableFrequency),
                           UnitSystem::MmNS},
                      Case{"hydro", hydro(), UnitSystem::MmNS},
                      Case{"linear", linear(), UnitSystem::MNS}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
