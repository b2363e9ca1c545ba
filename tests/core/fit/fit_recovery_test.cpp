// The fit on whole test matrices: hidden designs simulated into a supplier's test programme
// (sine tests at several amplitudes and frequencies plus a quasi-static loop) with noise,
// then fitted as `bushing-cli fit FILES` does with no option (start read off the data, its
// free inputs, the Combined objective). A perfect answer exists (the hidden design is in the
// model family), so the fit is judged by its distance from it:
//   - every tested point, the points between them and just beyond them: K_dyn and loss angle
//     of the fitted design against the hidden design's;
//   - the fitted objective against the hidden design's objective on the same data (a fit
//     that stops short of the optimum ends above it);
//   - the outcome: converged by a tolerance.
// Tolerances: the noise is 0.5 % of the peak force per sample (and of the amplitude on the
// displacement); over a test's 768 steady samples its first harmonic scatters by about
// 0.005 sqrt(2 / 768) = 0.026 % of |K*| (0.015 deg). The floors (0.5 % and 0.1 deg,
// 0.3 % and 0.05 deg for a matrix within the elastic curve's linear part) are 10-20 times
// that; beyond the tested range the hardening onsets are less determined, so points past the
// largest amplitude get twice the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/fit/start_design.hpp"
#include "bushing/core/measured/synthetic.hpp"
#include "bushing/core/support/units.hpp"
#include "test_support.hpp"

using namespace bushing::core;

namespace {

struct MatrixCase {
    const char* name;
    DirectionDesign truth;
    std::vector<double> amplitudesMm, frequenciesHz;   // the sine tests (a grid)
    double qsAmplitudeMm = 1.0, qsFrequencyHz = 0.05;  // the quasi-static loop
    bool rotational = false;
    bool rigFormat = false;  // written as a rig writes it: ';', decimal comma, kN
    double kTolerance = 0.005, lossToleranceDeg = 0.1;
};

DirectionDesign rubber(Routine routine, double kQs, double phiQs, double kDyn, double phiDyn,
                       ElasticParameters elastic) {
    DirectionDesign d = test::defaultRubber();
    d.routine = routine;
    d.calibration.kQsNPerMm = kQs;
    d.calibration.phaseQsDeg = phiQs;
    d.calibration.kDynNPerMm = kDyn;
    d.calibration.phaseDynDeg = phiDyn;
    d.elastic = elastic;
    return d;
}

// The synthetic loop CSV as a rig's software writes it: semicolons, decimal commas, the
// force in kN with the unit in the header.
std::string asRigWritesIt(const std::string& csv) {
    std::string out;
    std::size_t pos = 0;
    bool header = true;
    while (pos < csv.size()) {
        std::size_t end = csv.find('\n', pos);
        if (end == std::string::npos) end = csv.size();
        const std::string line = csv.substr(pos, end - pos);
        pos = end + 1;
        if (line.empty() || line[0] == '#') {
            out += line + "\n";
            continue;
        }
        if (header) {
            out += "Test;Time [s];Displacement [mm];Force [kN]\n";
            header = false;
            continue;
        }
        // test,time,displacement,force
        std::vector<std::string> cells;
        std::size_t a = 0;
        for (std::size_t b; (b = line.find(',', a)) != std::string::npos; a = b + 1)
            cells.push_back(line.substr(a, b - a));
        cells.push_back(line.substr(a));
        char force[64];
        std::snprintf(force, sizeof force, "%.6f", std::stod(cells.at(3)) / 1000.0);
        cells[3] = force;
        std::string row;
        for (std::size_t i = 0; i < cells.size(); ++i) {
            std::string c = cells[i];
            if (i > 0)
                for (char& ch : c)
                    if (ch == '.') ch = ',';
            row += (i ? ";" : "") + c;
        }
        out += row + "\n";
    }
    return out;
}

std::vector<MeasuredData> matrixOf(const MatrixCase& c) {
    SyntheticLoopSpec grid;
    grid.amplitudesMm = c.amplitudesMm;
    grid.frequenciesHz = c.frequenciesHz;
    grid.noise = 0.005;
    grid.seed = 11;
    grid.runInCycles = 3;  // pre-cycled, as a test programme does
    // The generator integrates the model in time; at 256 samples a cycle its step error
    // shifts a 15 Hz loss angle by about 0.04 deg from the model's own (a rig measures
    // without it); at 512 that is a tenth of the noise's scatter.
    grid.pointsPerCycle = 512;
    grid.rotational = c.rotational;
    SyntheticLoopSpec qs = grid;
    qs.amplitudesMm = {c.qsAmplitudeMm};
    qs.frequenciesHz = {c.qsFrequencyHz};
    qs.seed = 12;
    std::string g = synthesizeLoopCsv(c.truth, grid), q = synthesizeLoopCsv(c.truth, qs);
    if (c.rigFormat) {
        g = asRigWritesIt(g);
        q = asRigWritesIt(q);
    }
    return {importMeasured(g, "matrix.csv"), importMeasured(q, "quasi_static.csv")};
}

std::vector<double> withBetweenAndBeyond(std::vector<double> v, double beyond) {
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        out.push_back(v[i]);
        if (i + 1 < v.size()) out.push_back(std::sqrt(v[i] * v[i + 1]));
    }
    out.push_back(v.back() * beyond);
    return out;
}

class FitRecovery : public ::testing::TestWithParam<MatrixCase> {};

}  // namespace

TEST_P(FitRecovery, PredictsTheHiddenDesignAcrossItsTestMatrix) {
    const MatrixCase& c = GetParam();
    ASSERT_TRUE(calibrate(c.truth).ok());
    const std::vector<MeasuredData> data = matrixOf(c);
    const StartDesign start = startDesignFromData(data);
    const FitProblem problem = start.problem();
    const FitResult r = fitDesign(problem, data);
    std::string notes;
    for (const std::string& n : start.notes) notes += "\n  " + n;
    for (const std::string& n : r.startNotes) notes += "\n  " + n;
    SCOPED_TRACE("start design:" + notes);
    ASSERT_TRUE(r.ok) << r.status;
    EXPECT_TRUE(r.converged) << r.status;
    EXPECT_LE(r.objectiveEnd, r.objectiveStart);
    const double truthObjective = fitObjective(problem, c.truth, data);
    ASSERT_TRUE(std::isfinite(truthObjective));
    EXPECT_LE(r.objectiveEnd, 1.05 * truthObjective)
        << "the fit stopped short of the optimum: objective " << r.objectiveEnd
        << ", the hidden design's " << truthObjective;

    const Model fitted(calibrate(r.design).parameters), truth(calibrate(c.truth).parameters);
    const double largest = std::max(c.amplitudesMm.back(), c.qsAmplitudeMm);
    std::vector<double> amps = withBetweenAndBeyond(c.amplitudesMm, 1.15);
    std::vector<double> freqs = withBetweenAndBeyond(c.frequenciesHz, 1.3);
    freqs.insert(freqs.begin(), c.qsFrequencyHz);
    double worstK = 0.0, worstLoss = 0.0;
    for (double a : amps)
        for (double f : freqs) {
            const double w = hzToRadPerS(f);
            const std::complex<double> kf = fitted.equivalentStiffnessNPerMm(w, a);
            const std::complex<double> kt = truth.equivalentStiffnessNPerMm(w, a);
            const double dk = std::abs(std::abs(kf) / std::abs(kt) - 1.0);
            const double dl = std::abs(lossAngleDeg(kf) - lossAngleDeg(kt));
            const double widen = a > largest * 1.001 ? 2.0 : 1.0;
            worstK = std::max(worstK, dk / widen);
            worstLoss = std::max(worstLoss, dl / widen);
            EXPECT_LE(dk, widen * c.kTolerance)
                << "K_dyn at " << a << " mm, " << f << " Hz: fitted " << std::abs(kf) << ", hidden "
                << std::abs(kt);
            EXPECT_LE(dl, widen * c.lossToleranceDeg)
                << "loss angle at " << a << " mm, " << f << " Hz: fitted " << lossAngleDeg(kf)
                << ", hidden " << lossAngleDeg(kt);
        }
    std::printf(
        "%s: %s; %d evaluations, objective %.4g (hidden design %.4g), worst |dK| %.3f %%, "
        "|dd| %.3f deg\n",
        c.name, r.status.c_str(), r.evaluations, r.objectiveEnd, truthObjective, 100.0 * worstK,
        worstLoss);
}

INSTANTIATE_TEST_SUITE_P(
    Matrices, FitRecovery,
    ::testing::Values(
        // the 13-test matrix: hardening from 0.6 mm, inside the tested range
        MatrixCase{"exact_13_tests_hardening_inside",
                   rubber(Routine::Exact, 1500, 6, 1900, 12, {900, 0.6, 1.2, 300, 800, 6000}),
                   {0.1, 0.3, 1.0, 1.5},
                   {1, 10, 25}},
        // the 7-test matrix: the default design changed, within the linear part
        MatrixCase{"exact_7_tests_linear_part",
                   rubber(Routine::Exact, 1008, 5.2, 1265, 10.5, {570, 1.0, 2.5, 20, 150, 3000}),
                   {0.2, 0.5, 1.0},
                   {5, 15},
                   0.5,
                   0.03,
                   false,
                   false,
                   0.003,
                   0.05},
        // qs-phase routine, light friction (small quasi-static loss angle), hardening beyond
        // the tested range
        MatrixCase{"qs_phase_light_friction",
                   rubber(Routine::QsPhase, 700, 2.5, 850, 7, {600, 2.0, 3.5, 20, 150, 3000}),
                   {0.2, 0.5, 1.0},
                   {2, 10, 30}},
        // heavy friction: a large quasi-static loss angle, strong amplitude dependence
        MatrixCase{"exact_heavy_friction",
                   rubber(Routine::Exact, 2000, 11, 2500, 15, {900, 1.2, 2.5, 100, 400, 6000}),
                   {0.1, 0.3, 1.0},
                   {1, 10, 25}},
        // a torsion direction: degrees and N*mm
        MatrixCase{"rotational_exact",
                   rubber(Routine::Exact, 90000, 5, 115000, 10, {60000, 3.0, 6.0, 2000, 8000, 4e5}),
                   {0.3, 1.0, 2.0},
                   {2, 15},
                   2.0,
                   0.03,
                   true},
        // the 13-test matrix as a rig writes it (semicolon, decimal comma, kN)
        MatrixCase{"exact_13_tests_rig_format",
                   rubber(Routine::Exact, 1500, 6, 1900, 12, {900, 0.6, 1.2, 300, 800, 6000}),
                   {0.1, 0.3, 1.0, 1.5},
                   {1, 10, 25},
                   1.0,
                   0.05,
                   false,
                   true}),
    [](const ::testing::TestParamInfo<MatrixCase>& i) { return std::string(i.param.name); });
