// The minimal kernel of the FIESUB benchmark (fiesub_kernel.hpp) computes what the library
// computes: driven through the same calls, its field and partials equal the dlopen'ed
// library's to round-off, so the benchmark's ratio compares the same arithmetic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "adams_test_support.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/export/adams.hpp"
#include "fiesub.h"
#include "fiesub_kernel.hpp"

using namespace bushing::core;

namespace {

struct Worst {
    double force = 0.0, peakForce = 0.0;            // field
    double tangent = 0.0, peakTangent = 0.0;        // dfddis
    double velocityTerm = 0.0, peakVelocity = 0.0;  // dfdvel
    int offDiagonal = 0;                            // entries that should be zero and are not
    double peakX = 0.0;
};

// Drives the library (FIELD `id`) and the kernel through the same calls; displacements and
// velocities of the pattern times `scale` (model length per mm of the pattern).
Worst compare(const std::vector<double>& par, int id, test::FiesubSteps steps, double scale) {
    auto& lib = test::fiesubLibrary();
    const ParList decoded = decodeParList(par.data(), static_cast<int>(par.size()));
    test::FiesubKernel kernel(decoded.modelUnits.values);
    const sAdamsField fie{id, static_cast<int>(par.size()), par.data(), 1, 2};
    Worst w;
    double t = 0.0;
    for (const test::FiesubCall& c : test::fiesubCallPattern(steps, 3000)) {
        t += c.dtS;
        double disp[6] = {c.xMm * scale}, velo[6] = {c.vMmPerS * scale};
        double field[6], dfd[36], dfv[36], kField[6], kDfd[36], kDfv[36];
        lib.c(&fie, t, disp, velo, 1, 0, field, dfd, dfv);
        kernel.call(t, disp[0], velo[0], kField, kDfd, kDfv);
        w.force = std::max(w.force, std::abs(field[0] - kField[0]));
        w.peakForce = std::max(w.peakForce, std::abs(field[0]));
        w.tangent = std::max(w.tangent, std::abs(dfd[0] - kDfd[0]));
        w.peakTangent = std::max(w.peakTangent, std::abs(dfd[0]));
        w.velocityTerm = std::max(w.velocityTerm, std::abs(dfv[0] - kDfv[0]));
        w.peakVelocity = std::max(w.peakVelocity, std::abs(dfv[0]));
        w.peakX = std::max(w.peakX, std::abs(disp[0]));
        for (int i = 1; i < 6; ++i) w.offDiagonal += field[i] != 0.0 || kField[i] != 0.0;
        for (int i = 1; i < 36; ++i)
            w.offDiagonal += dfd[i] != 0.0 || kDfd[i] != 0.0 || dfv[i] != 0.0 || kDfv[i] != 0.0;
    }
    return w;
}

struct Case {
    const char* name;
    Direction design;  // which direction of the three-direction test design
    UnitSystem units;
};
void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name;
}

using Param = std::tuple<Case, test::FiesubSteps, double>;
class FiesubKernel : public ::testing::TestWithParam<Param> {};

std::string caseName(const ::testing::TestParamInfo<Param>& info) {
    static const char* const kSteps[] = {"fixed", "correctors", "new_size_every_call"};
    return std::string(std::get<0>(info.param).name) + "_" +
           kSteps[static_cast<int>(std::get<1>(info.param))] +
           (std::get<2>(info.param) > 1.0 ? "_5mm" : "_0_5mm");
}

}  // namespace

TEST_P(FiesubKernel, FieldAndPartialsEqualTheLibrarysToRoundOff) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    const auto [c, steps, amplitudeScale] = GetParam();
    const DirectionDesign r = test::threeDirectionDesign().directions.at(c.design);
    const std::vector<double> par =
        encodeParList(calibrate(r).parameters, r.routine, Direction::X, c.units, r.type);
    const double perMm = c.units == UnitSystem::MNS ? 1e-3 : 1.0;
    lib.reset();
    const Worst w = compare(par, 900, steps, amplitudeScale * perMm);
    // round-off: the same operations in the same order leave nothing, a reordered sum a
    // few ulps of the largest term
    EXPECT_LE(w.force, 1e-12 * w.peakForce) << "peak " << w.peakForce;
    EXPECT_LE(w.tangent, 1e-12 * w.peakTangent) << "peak " << w.peakTangent;
    EXPECT_LE(w.velocityTerm, 1e-12 * w.peakVelocity);
    EXPECT_EQ(w.offDiagonal, 0);
    EXPECT_GT(w.peakForce, 0.0);
    EXPECT_NEAR(w.peakX, 0.5 * amplitudeScale * perMm, 0.05 * amplitudeScale * perMm);
}

INSTANTIATE_TEST_SUITE_P(
    DesignsPatternsAmplitudes, FiesubKernel,
    ::testing::Combine(::testing::Values(Case{"x_exact", Direction::X, UnitSystem::MmNS},
                                         Case{"x_exact_m_N_s", Direction::X, UnitSystem::MNS},
                                         Case{"y_qs_phase", Direction::Y, UnitSystem::MmNS},
                                         Case{"z_soft", Direction::Z, UnitSystem::MmNS}),
                       ::testing::Values(test::FiesubSteps::Fixed, test::FiesubSteps::Correctors,
                                         test::FiesubSteps::NewSizeEveryCall),
                       // 0.5 mm: the cubic terms asleep; 5 mm: both cubic terms and the cap
                       ::testing::Values(1.0, 10.0)),
    caseName);
