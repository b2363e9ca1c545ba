#pragma once
// Time-domain simulation and frequency sweeps.
#include <string>
#include <vector>

#include "bushing/core/model/harmonic.hpp"
#include "bushing/core/model/model.hpp"

namespace bushing::core {

struct LoopResult {
    double amplitudeMm = 0.0;
    double frequencyHz = 0.0;
    std::vector<double> timeS;           // N+1 samples, t_0 = 0 .. t_N = 1/f
    std::vector<double> displacementMm;  // x0 * sin(2 pi f t)
    std::vector<double> forceN;
    HarmonicResult harmonic;
    double closureErrorN = 0.0;  // |F_N - F_0|: the loop closes when this is ~0
    double peakForceN = 0.0;     // max |F|
};

// One steady cycle of x = x0*sin(2*pi*f*t). The point count is rounded up to a multiple
// of 4 (at least 16) so both turning points are samples. Steady state without run-in:
// friction starts on its steady loop (reference at (-x0, -Ff0), eq 4.4); every Maxwell
// branch starts at the periodic solution of its exact discrete update
// (F_0 = S / (1 - e^{-T/tau}), S the end force of a cycle started from rest); a spring-pot
// takes the steady state of its Grunwald-Letnikov operator with infinite memory.
LoopResult simulateSteadyLoop(const Model& model, double amplitudeMm, double frequencyHz,
                              int pointsPerCycle = 1024);

// Forces for an arbitrary displacement history (t_k strictly increasing, any steps),
// starting from the relaxed, virgin state at the first sample's displacement (as a solver
// starts: Model::initialState). Displacement is taken linear between samples; the
// parallel damper sees a 3-point derivative. A spring-pot (b > 0) runs as
// springPotMethodFor says.
std::vector<double> simulateHistory(const Model& model, const std::vector<double>& timeS,
                                    const std::vector<double>& displacementMm);

// How simulateHistory runs a spring-pot on a time column: the Grunwald-Letnikov sum of
// eq 2.2 on uniform steps (to 1e-6 of the step), else the Maxwell realisation of the same
// law b (i w)^alpha on the model's realisation band (realizeFractionalLaw, deviation from
// the law below 0.5 % in the band), which the solver library runs at any step.
enum class SpringPotMethod { None, GrunwaldLetnikov, MaxwellNetwork };
SpringPotMethod springPotMethodFor(const Model& model, const std::vector<double>& timeS);
// What the method is, in words ("" for None), and as a comment line for the head of a
// CSV output ("# <note>\n"; "" for None, so the output of other models is unchanged).
std::string springPotMethodNote(SpringPotMethod m);
std::string springPotHeaderLine(SpringPotMethod m);
// The model with its spring-pot (if any) replaced by the Maxwell realisation of the same
// law on the model's band, as the solver library runs it: exact at any step.
Model withSpringPotRealised(const Model& model);

// Periodic steady response to one period of an arbitrary periodic displacement, samples
// k = 0..N with t_N = t_0 + T and x_N = x_0. Maxwell branches start at the periodic
// solution of their exact update, friction runs `warmupCycles` periods before the one
// returned (its loop converges geometrically), the damper sees a periodic 3-point derivative.
// A spring-pot: as springPotMethodFor says (the steady state of the Grunwald-Letnikov
// operator on uniform steps, else the Maxwell realisation's periodic solution).
std::vector<double> simulatePeriodic(const Model& model, const std::vector<double>& timeS,
                                     const std::vector<double>& displacementMm,
                                     int warmupCycles = 4);

struct SweepPoint {
    double frequencyHz = 0.0;
    std::complex<double> kStarNPerMm;
    double kDynNPerMm = 0.0;
    double lossAngleDeg = 0.0;
};

// Equivalent-linear sweep (thesis §6.3): K*(w, x0) = first harmonic of elastic + friction
// at x0 (rate independent) + K_v(w).
std::vector<SweepPoint> frequencySweep(const Model& model, double amplitudeMm,
                                       const std::vector<double>& frequenciesHz);
// The same from time-domain steady loops.
std::vector<SweepPoint> frequencySweepTimeDomain(const Model& model, double amplitudeMm,
                                                 const std::vector<double>& frequenciesHz,
                                                 int pointsPerCycle = 1024);

std::vector<double> logSpace(double from, double to, int count);
std::vector<double> linSpace(double from, double to, int count);

}  // namespace bushing::core
