#pragma once
// Synthetic "measurements" from the model plus noise: for examples and tests. Files made
// with these say so in their first comment line.
#include <string>
#include <vector>

#include "bushing/core/design/calibration.hpp"

namespace bushing::core {

struct SyntheticLoopSpec {
    std::vector<double> amplitudesMm{0.2, 0.5, 1.0};
    std::vector<double> frequenciesHz{0.03, 15.0};
    int runInCycles = 1;  // amplitude ramps from 0 over these cycles
    int steadyCycles = 3;
    int pointsPerCycle = 256;
    double noise =
        0.01;  // Gaussian, as a fraction of peak force (and of amplitude on displacement)
    unsigned seed = 1;
    bool rotational = false;  // a rotational direction's test: angle [deg] and torque [N*mm]
};

// CSV "test,time_s,displacement_mm,force_n" ("test,time_s,angle_deg,torque_nmm" when
// rotational), one test per (amplitude, frequency).
std::string synthesizeLoopCsv(const DirectionDesign& d, const SyntheticLoopSpec& s);

// A constant-speed (triangle) static test: speed [mm/min] over +-amplitude, `cycles`
// cycles after a quarter-cycle start from 0, sampled at `sampleHz`; "time [s];displacement
// [mm];force [kN]" with decimal commas ("angle [deg]" and "torque [N*m]" when rotational).
std::string synthesizeTriangleCsv(const DirectionDesign& d, double amplitudeMm,
                                  double speedMmPerMin, int cycles, double sampleHz, double noise,
                                  unsigned seed, bool rotational = false);

// CSV "frequency_hz,amplitude_mm,k_dyn_n_per_mm,loss_angle_deg" from the equivalent-linear
// model ("amplitude_deg" and "k_dyn_nmm_per_deg" when rotational).
std::string synthesizeStiffnessTableCsv(const DirectionDesign& d,
                                        const std::vector<double>& amplitudesMm,
                                        const std::vector<double>& frequenciesHz, double noise,
                                        unsigned seed, bool rotational = false);

}  // namespace bushing::core
