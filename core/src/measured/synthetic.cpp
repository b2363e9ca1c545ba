#include "bushing/core/measured/synthetic.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "bushing/core/measured/csv.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {
Model calibratedModel(const DirectionDesign& d) {
    const CalibrationResult c = calibrate(d);
    if (!c.ok()) throw std::invalid_argument("synthetic data needs a valid design");
    return Model(c.parameters);
}
}  // namespace

std::string synthesizeLoopCsv(const DirectionDesign& d, const SyntheticLoopSpec& s) {
    const Model m = calibratedModel(d);
    std::mt19937 g(s.seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    std::string out =
        "# SYNTHETIC test data: Bushing Designer model plus Gaussian noise, not a measurement\n";
    out += s.rotational ? "test,time_s,angle_deg,torque_nmm\n"
                        : "test,time_s,displacement_mm,force_n\n";
    int id = 1;
    for (double f : s.frequenciesHz) {
        for (double a : s.amplitudesMm) {
            const int n = (s.runInCycles + s.steadyCycles) * s.pointsPerCycle;
            std::vector<double> t(static_cast<std::size_t>(n) + 1), x(t.size());
            for (int k = 0; k <= n; ++k) {
                const double cyc = static_cast<double>(k) / s.pointsPerCycle;
                const double ramp = s.runInCycles > 0 ? std::min(1.0, cyc / s.runInCycles) : 1.0;
                t[static_cast<std::size_t>(k)] = cyc / f;
                x[static_cast<std::size_t>(k)] = ramp * a * std::sin(2.0 * kPi * cyc);
            }
            const std::vector<double> force = simulateHistory(m, t, x);
            double peak = 0.0;
            for (double v : force) peak = std::max(peak, std::abs(v));
            const std::string test = "x0=" + formatNumber(a) + (s.rotational ? "deg" : "mm") +
                                     "_f=" + formatNumber(f) + "Hz";
            for (std::size_t k = 0; k < t.size(); ++k)
                out += test + "," + formatNumber(t[k]) + "," +
                       formatNumber(x[k] + s.noise * a * n01(g)) + "," +
                       formatNumber(force[k] + s.noise * peak * n01(g)) + "\n";
            ++id;
        }
    }
    return out;
}

std::string synthesizeTriangleCsv(const DirectionDesign& d, double amplitudeMm,
                                  double speedMmPerMin, int cycles, double sampleHz, double noise,
                                  unsigned seed, bool rotational) {
    const Model m = calibratedModel(d);
    std::mt19937 g(seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    const double v = speedMmPerMin / 60.0;  // mm/s
    const double period = 4.0 * amplitudeMm / v;
    const double total = period * (cycles + 0.25);
    const int n = static_cast<int>(std::ceil(total * sampleHz));
    std::vector<double> t(static_cast<std::size_t>(n) + 1), x(t.size());
    for (int k = 0; k <= n; ++k) {
        const double tt = k / sampleHz;
        // triangle starting at 0 moving up: 0 -> A -> -A -> A ...
        const double ph = std::fmod(tt / period + 0.25, 1.0);  // 0.25: at x = 0 moving up
        const double tri = ph < 0.5 ? -1.0 + 4.0 * ph : 3.0 - 4.0 * ph;
        t[static_cast<std::size_t>(k)] = tt;
        x[static_cast<std::size_t>(k)] = amplitudeMm * tri;
    }
    const std::vector<double> force = simulateHistory(m, t, x);
    double peak = 0.0;
    for (double f : force) peak = std::max(peak, std::abs(f));
    std::string out =
        "# SYNTHETIC constant-speed static test: Bushing Designer model plus noise, not a "
        "measurement\n";
    // kN from N, N*m from N*mm: the same factor
    out += rotational ? "time [s];angle [deg];torque [N*m]\n"
                      : "time [s];displacement [mm];force [kN]\n";
    for (std::size_t k = 0; k < t.size(); ++k) {
        std::string row = formatNumber(t[k]) + ";" +
                          formatNumber(x[k] + noise * amplitudeMm * n01(g)) + ";" +
                          formatNumber((force[k] + noise * peak * n01(g)) / 1000.0) + "\n";
        for (char& c : row)
            if (c == '.') c = ',';  // decimal comma, as some rigs write
        out += row;
    }
    return out;
}

std::string synthesizeStiffnessTableCsv(const DirectionDesign& d,
                                        const std::vector<double>& amplitudesMm,
                                        const std::vector<double>& frequenciesHz, double noise,
                                        unsigned seed, bool rotational) {
    const Model m = calibratedModel(d);
    std::mt19937 g(seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    std::string out =
        "# SYNTHETIC stiffness table: Bushing Designer model plus noise, not a measurement\n";
    out += rotational ? "frequency_hz,amplitude_deg,k_dyn_nmm_per_deg,loss_angle_deg\n"
                      : "frequency_hz,amplitude_mm,k_dyn_n_per_mm,loss_angle_deg\n";
    for (double a : amplitudesMm)
        for (double f : frequenciesHz) {
            const auto k = m.equivalentStiffnessNPerMm(hzToRadPerS(f), a);
            out += formatNumber(f) + "," + formatNumber(a) + "," +
                   formatNumber(std::abs(k) * (1.0 + noise * n01(g))) + "," +
                   formatNumber(lossAngleDeg(k) + noise * 10.0 * n01(g)) + "\n";
        }
    return out;
}

}  // namespace bushing::core
