// Analysis of measured tests: harmonic content of loops, model responses at the measured
// excitation, deviation tables. The importer (file text to MeasuredData) is measured.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <span>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/harmonic.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "support/text.hpp"

namespace bushing::core {

namespace {

// Linear interpolation of y(t) at time s between samples i and i+1.
double lerp(const std::vector<double>& t, const std::vector<double>& y, std::size_t i, double s) {
    const double w = (s - t[i]) / (t[i + 1] - t[i]);
    return y[i] + w * (y[i + 1] - y[i]);
}

// The samples of [ta, tb] of a record with interpolated end points, viewed in place (a
// 10^6-sample record is not copied): the record's samples strictly inside, and the two
// around them (the last at or before ta, the first at or after tb) replaced by the end points while
// the window lives; the destructor puts them back. Nothing may read the record's own columns
// meanwhile except through the window. A window ending beyond the record's last sample (a
// loop closed by extrapolation) is a copy.
class Window {
  public:
    Window(MeasuredLoop& m, double ta, double tb) : cols_{&m.timeS, &m.displacementMm, &m.forceN} {
        const std::vector<double>& time = m.timeS;
        const std::size_t n = time.size();
        std::size_t i =
            static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), ta) - time.begin());
        if (i == 0) i = 1;
        // the record's samples inside (times increase: the importer refuses a record otherwise)
        const std::size_t end = static_cast<std::size_t>(
            std::lower_bound(time.begin() + static_cast<long>(i), time.end(), tb) - time.begin());
        const std::size_t j = std::min(end, n - 1);
        double ends[2][3];
        for (std::size_t c = 0; c < 3; ++c) {
            ends[0][c] = c == 0 ? ta : lerp(time, *cols_[c], i - 1, ta);
            ends[1][c] = c == 0 ? tb : lerp(time, *cols_[c], j - 1, tb);
        }
        if (end < n) {
            first_ = i - 1;
            last_ = end;
            for (std::size_t c = 0; c < 3; ++c) {
                std::vector<double>& col = *cols_[c];
                saved_[0][c] = col[first_];
                saved_[1][c] = col[last_];
                col[first_] = ends[0][c];
                col[last_] = ends[1][c];
            }
            patched_ = true;
            view(cols_, first_, last_ + 1 - first_);
            return;
        }
        std::vector<double>* own[3] = {&copy_[0], &copy_[1], &copy_[2]};
        for (std::size_t c = 0; c < 3; ++c) {
            const std::vector<double>& col = *cols_[c];
            copy_[c].reserve(end - i + 2);
            copy_[c].push_back(ends[0][c]);
            copy_[c].insert(copy_[c].end(), col.begin() + static_cast<long>(i),
                            col.begin() + static_cast<long>(end));
            copy_[c].push_back(ends[1][c]);
        }
        view(own, 0, copy_[0].size());
    }
    ~Window() {
        if (!patched_) return;
        for (std::size_t c = 0; c < 3; ++c) {
            (*cols_[c])[first_] = saved_[0][c];
            (*cols_[c])[last_] = saved_[1][c];
        }
    }
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    std::span<const double> t, x, f;

  private:
    void view(std::vector<double>* const* cols, std::size_t from, std::size_t count) {
        t = std::span<const double>(*cols[0]).subspan(from, count);
        x = std::span<const double>(*cols[1]).subspan(from, count);
        f = std::span<const double>(*cols[2]).subspan(from, count);
    }

    std::vector<double>* cols_[3];
    std::vector<double> copy_[3];
    std::size_t first_ = 0, last_ = 0;
    double saved_[2][3] = {};
    bool patched_ = false;
};

// Secant stiffness over a window of whole cycles: mean force at the per-cycle maxima
// and minima of displacement.
double secant(const Window& w, const std::vector<double>& bounds) {
    double fHi = 0, fLo = 0, xHi = 0, xLo = 0;
    int n = 0;
    std::size_t k = 0;
    for (std::size_t c = 0; c + 1 < bounds.size(); ++c) {
        double bestHi = -1e300, bestLo = 1e300, fh = 0, fl = 0;
        while (k < w.t.size() && w.t[k] < bounds[c]) ++k;
        for (; k < w.t.size() && w.t[k] <= bounds[c + 1]; ++k) {
            if (w.x[k] > bestHi) {
                bestHi = w.x[k];
                fh = w.f[k];
            }
            if (w.x[k] < bestLo) {
                bestLo = w.x[k];
                fl = w.f[k];
            }
        }
        if (bestHi < bestLo) continue;
        fHi += fh;
        fLo += fl;
        xHi += bestHi;
        xLo += bestLo;
        ++n;
    }
    if (n == 0 || !(xHi > xLo)) return 0.0;
    return (fHi - fLo) / (xHi - xLo);
}

HarmonicResult analyseWindow(const Window& w, double frequencyHz, int cycles) {
    HarmonicResult h = analyseCycleView(w.t, w.x, w.f, frequencyHz);
    h.energyNmm /= std::max(cycles, 1);
    return h;
}

// ---- the steps of analyseMeasuredLoop and their thresholds ----

// Fewer samples cannot hold a cycle the analysis resolves.
constexpr std::size_t kMinLoopSamples = 8;
// An upward crossing of the centre counts only after the displacement was this fraction of
// the amplitude below the centre: sensor noise on a slow crossing then gives one crossing.
constexpr double kCrossingHysteresisFraction = 0.25;
// A record starting this close to the centre (fraction of the amplitude), rising, starts on
// an upward crossing: its first cycle is complete.
constexpr double kStartOnCrossingFraction = 0.05;
// Steady cycles: the trailing run of cycles whose amplitude and |K*| lie within 3 % of the
// last cycle's and whose loss angle within 1 deg; a run-in (the rubber softening, the rig
// settling) differs by more, rig noise of a few percent spread by less.
constexpr double kSteadyRelativeTolerance = 0.03;
constexpr double kSteadyLossAngleToleranceDeg = 1.0;
// First harmonic over half the peak-to-peak displacement: 1 for a sine, 8/pi^2 = 0.81 for
// a triangle; below this the test is taken as a triangle.
constexpr double kTriangleHarmonicRatio = 0.9;
// The reconstructed period: up to 25 harmonics of the fundamental, at least 4 samples of
// the record per period of the highest (coarser sampling would alias noise into it), on
// a grid of 1024 points.
constexpr int kMaxPeriodHarmonics = 25;
constexpr double kSamplesPerHarmonicPeriod = 4.0;
constexpr int kPeriodPoints = 1024;

// Centre and amplitude [mm] of the excitation, from the second half of the record (after
// any run-in); from the whole record when its second half spans less than this fraction of
// the whole stroke (a record of about one loop).
constexpr double kSecondHalfSpanFraction = 0.95;
struct ExcitationLevel {
    double centreMm = 0.0, amplitudeMm = 0.0;
};
ExcitationLevel excitationLevel(const MeasuredLoop& m, const std::string& src) {
    const auto& x = m.displacementMm;
    const std::size_t n = x.size();
    if (n < kMinLoopSamples)
        throw InputError(src, 0, 0, m.name,
                         "too few samples for a cycle (" + std::to_string(n) + ")");
    const auto [mn, mx] = std::minmax_element(x.begin() + static_cast<long>(n / 2), x.end());
    ExcitationLevel level{0.5 * (*mn + *mx), 0.5 * (*mx - *mn)};
    // a record of about one loop: its second half spans only part of the stroke
    const auto [amn, amx] = std::minmax_element(x.begin(), x.end());
    if (level.amplitudeMm < kSecondHalfSpanFraction * 0.5 * (*amx - *amn))
        level = {0.5 * (*amn + *amx), 0.5 * (*amx - *amn)};
    if (!(level.amplitudeMm > 0.0))
        throw InputError(src, 0, 0, m.name, "displacement does not move: no cycle to analyse");
    if (!std::isfinite(level.amplitudeMm))
        throw InputError(src, 0, 0, m.name,
                         "displacements beyond the range of numbers: no cycle to analyse");
    // The file's numbers resolve a displacement to the spacing of doubles near its peak, and
    // none below the smallest normal double (subnormals carry ever fewer digits): an
    // amplitude within a million such steps is rounding, not a measured cycle.
    const double peak = std::max(std::abs(*mn), std::abs(*mx));
    const double resolution =
        std::max(std::numeric_limits<double>::min(), peak * std::numeric_limits<double>::epsilon());
    if (level.amplitudeMm < 1e6 * resolution) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "displacement amplitude %.3g mm is below what the file's numbers resolve "
                      "(steps of %.3g mm at %.3g mm; a cycle needs a million of them)",
                      level.amplitudeMm, resolution, peak);
        throw InputError(src, 0, 0, m.name, buf);
    }
    return level;
}

// Times [s] of the upward crossings of the centre (interpolated), with hysteresis.
std::vector<double> upwardCrossingsS(const MeasuredLoop& m, const ExcitationLevel& level) {
    const auto& t = m.timeS;
    const auto& x = m.displacementMm;
    const double centre = level.centreMm;
    const double armBelow = centre - kCrossingHysteresisFraction * level.amplitudeMm;
    std::vector<double> up;
    bool armed = x[0] < armBelow;
    if (!armed && std::abs(x[0] - centre) < kStartOnCrossingFraction * level.amplitudeMm &&
        x[1] > x[0]) {
        // the record starts on an upward crossing
        up.push_back(std::max(t[0], t[0] + (centre - x[0]) / (x[1] - x[0]) * (t[1] - t[0])));
    }
    for (std::size_t k = 1; k < t.size(); ++k) {
        if (x[k] < armBelow) armed = true;
        if (armed && x[k - 1] < centre && x[k] >= centre) {
            up.push_back(t[k - 1] + (centre - x[k - 1]) / (x[k] - x[k - 1]) * (t[k] - t[k - 1]));
            armed = false;
        }
    }
    return up;
}

// Times [s] of the turning points on one side (sign -1: minima, +1: maxima): in each run of
// samples beyond half the amplitude from the centre on that side, the extreme sample (its
// time refined by a parabola through its neighbours). A run cut by the record's start or end
// counts only when the record starts or ends at the turning point (within
// kStartOnCrossingFraction of the amplitude): a rig file that starts at the negative peak.
std::vector<double> turningPointsS(const MeasuredLoop& m, const ExcitationLevel& level,
                                   double sign) {
    const auto& t = m.timeS;
    const auto& x = m.displacementMm;
    const std::size_t n = t.size();
    const double extreme = level.centreMm + sign * level.amplitudeMm;
    const auto beyondHalf = [&](std::size_t k) {
        return sign * (x[k] - level.centreMm) > 0.5 * level.amplitudeMm;
    };
    std::vector<double> out;
    for (std::size_t k = 0; k < n;) {
        if (!beyondHalf(k)) {
            ++k;
            continue;
        }
        std::size_t best = k;
        const std::size_t runStart = k;
        for (; k < n && beyondHalf(k); ++k)
            if (sign * x[k] > sign * x[best]) best = k;
        const bool cut = (best == runStart && runStart == 0) || (best == k - 1 && k == n);
        if (cut) {
            if (std::abs(x[best] - extreme) < kStartOnCrossingFraction * level.amplitudeMm)
                out.push_back(t[best]);
            continue;
        }
        double tb = t[best];
        if (best > 0 && best + 1 < n) {
            // vertex of the parabola through the three samples (uniform or not)
            const double t0 = t[best - 1], t1 = t[best], t2 = t[best + 1];
            const double y0 = x[best - 1], y1 = x[best], y2 = x[best + 1];
            const double d = (t0 - t1) * (t0 - t2) * (t1 - t2);
            const double a = (t2 * (y1 - y0) + t1 * (y0 - y2) + t0 * (y2 - y1)) / d;
            const double b = (t2 * t2 * (y0 - y1) + t1 * t1 * (y2 - y0) + t0 * t0 * (y1 - y2)) / d;
            if (a != 0.0) tb = std::clamp(-b / (2.0 * a), t0, t2);
        }
        out.push_back(tb);
    }
    return out;
}

// One cycle of a record that holds one loop from an arbitrary start: from t[0] to where the
// displacement next passes its first value in its first direction of motion after visiting
// both sides of the centre (beyond half the amplitude). A record one sample short of closing
// (as a rig writes one loop of N samples) closes by extrapolating its last step, up to 1.5
// steps. Empty when the record does not close.
std::vector<double> startLevelCycleS(const MeasuredLoop& m, const ExcitationLevel& level) {
    const auto& t = m.timeS;
    const auto& x = m.displacementMm;
    const std::size_t n = t.size();
    const double s0 = x[0];
    // the first direction of motion over a few samples (noise on one step can mislead)
    const double dir = x[std::min<std::size_t>(3, n - 1)] >= x[0] ? 1.0 : -1.0;
    bool high = false, low = false;
    for (std::size_t k = 1; k < n; ++k) {
        high = high || x[k] - level.centreMm > 0.5 * level.amplitudeMm;
        low = low || level.centreMm - x[k] > 0.5 * level.amplitudeMm;
        if (!(high && low)) continue;
        if ((x[k - 1] - s0) * dir < 0.0 && (x[k] - s0) * dir >= 0.0)
            return {t[0], t[k - 1] + (s0 - x[k - 1]) / (x[k] - x[k - 1]) * (t[k] - t[k - 1])};
    }
    if (!(high && low) || n < 2) return {};
    const double step = x[n - 1] - x[n - 2], dt = t[n - 1] - t[n - 2];
    if (step * dir <= 0.0 || (x[n - 1] - s0) * dir >= 0.0) return {};
    const double steps = (s0 - x[n - 1]) / step;
    if (steps > 1.5) return {};
    return {t[0], t[n - 1] + steps * dt};
}

// Cycle boundaries [s]: the upward crossings of the centre; for a record holding fewer than
// two of them (one loop, as a rig records a quasi-static test: starting at a turning point),
// its minima or maxima, whichever give more cycles; else the one loop from the record's
// start (startLevelCycleS). Throws InputError for less than one
// complete cycle, saying what is missing.
std::vector<double> cycleBoundariesS(const MeasuredLoop& m, const ExcitationLevel& level,
                                     const std::string& src, const std::string& test) {
    std::vector<double> b = upwardCrossingsS(m, level);
    if (b.size() >= 2) return b;
    for (double sign : {-1.0, 1.0}) {
        std::vector<double> tp = turningPointsS(m, level, sign);
        if (tp.size() > b.size()) b = std::move(tp);
    }
    if (b.size() >= 2) return b;
    b = startLevelCycleS(m, level);
    if (b.size() >= 2) return b;
    const std::size_t minima = turningPointsS(m, level, -1.0).size();
    const std::size_t maxima = turningPointsS(m, level, 1.0).size();
    throw InputError(
        src, 0, 0, test,
        "the record holds less than one complete cycle of displacement (it reaches " +
            std::to_string(minima) + " minimum and " + std::to_string(maxima) +
            " maximum turning point(s) and crosses its centre upwards " +
            std::to_string(upwardCrossingsS(m, level).size()) +
            " time(s)); a cycle needs the displacement to come back to where it started after "
            "a maximum and a minimum: record at least one whole loop (a record may start and "
            "end at a turning point)");
}

// Index of the first steady cycle (cycle c runs from up[c] to up[c + 1]): each cycle is
// analysed on its own, and the run of cycles like the last one is steady.
std::size_t firstSteadyCycle(MeasuredLoop& m, const std::vector<double>& up) {
    std::vector<double> amp, kmag, kph;
    for (std::size_t c = 0; c + 1 < up.size(); ++c) {
        const Window w(m, up[c], up[c + 1]);
        const HarmonicResult h = analyseCycleView(w.t, w.x, w.f, 1.0 / (up[c + 1] - up[c]));
        amp.push_back(h.amplitudeMm);
        kmag.push_back(h.kDynNPerMm);
        kph.push_back(h.lossAngleDeg);
    }
    const std::size_t last = amp.size() - 1;
    const auto likeLast = [&](std::size_t c) {
        return std::abs(amp[c] / amp[last] - 1.0) < kSteadyRelativeTolerance &&
               std::abs(kmag[c] / kmag[last] - 1.0) < kSteadyRelativeTolerance &&
               std::abs(kph[c] - kph[last]) < kSteadyLossAngleToleranceDeg;
    };
    std::size_t s = last;
    while (s > 0 && likeLast(s - 1)) --s;
    return s;
}

// One period of the excitation as a Fourier series of the steady window `w` (`steady`
// cycles): c_k = (1/Tw) int x e^{-i k th} dt, th = 2 pi f (t - steadyBeginS), by the
// trapezoidal rule; sampled on kPeriodPoints + 1 points, the last equal to the first.
void reconstructPeriod(MeasuredLoop& m, const Window& w, int steady) {
    const double perCycle = static_cast<double>(w.t.size()) / steady;
    const int harmonics = std::max(
        1, std::min(kMaxPeriodHarmonics, static_cast<int>(perCycle / kSamplesPerHarmonicPeriod)));
    const std::size_t nk = static_cast<std::size_t>(harmonics) + 1;
    const double omega = hzToRadPerS(m.frequencyHz);
    // The phasors p_k = e^{-i k th_j} of sample j for all k at once, in re/im arrays (the
    // loops over k vectorise), by blocks of up to kPhasorBlockSamples samples: exact (one
    // sincos, powers by multiplication) at the block's start, B_k; sample m of the block is
    // B_k s_k^m e^{i k C}, s_k = e^{-i k w h0} for the window's step h0 (the powers s_k^m a
    // table), C the sum over the block's steps h of -w (h - h0) (round-off on a uniform grid),
    // e^{i k C} = 1 + i k C to first order (see kPhasorBlockSamples). So a block sums
    // A_k = sum a s_k^m and D_k = sum a C s_k^m, and adds B_k (A_k + i k D_k); a step that
    // takes |k C| beyond kPhasorCorrectionMaxRad starts a new block.
    using Row = std::array<double, kMaxPeriodHarmonics + 1>;
    Row bRe{}, bIm{}, aRe{}, aIm{}, dRe{}, dIm{}, cRe{}, cIm{}, kw{};
    for (std::size_t k = 0; k < nk; ++k) kw[k] = static_cast<double>(k);
    const auto powers = [&](double phase, Row& re, Row& im) {
        const double zr = std::cos(phase), zi = std::sin(phase);
        re[0] = 1.0;
        im[0] = 0.0;
        for (std::size_t k = 1; k < nk; ++k) {
            re[k] = re[k - 1] * zr - im[k - 1] * zi;
            im[k] = re[k - 1] * zi + im[k - 1] * zr;
        }
    };
    const std::size_t n = w.t.size();
    const double h0 = n > 2 ? w.t[2] - w.t[1] : 0.0;  // the first whole step
    std::vector<Row> stepRe(kPhasorBlockSamples), stepIm(kPhasorBlockSamples);  // s_k^m
    powers(-omega * h0, stepRe[1], stepIm[1]);
    stepRe[0].fill(1.0);
    for (std::size_t q = 2; q < kPhasorBlockSamples; ++q)
        for (std::size_t k = 0; k < nk; ++k) {
            stepRe[q][k] = stepRe[q - 1][k] * stepRe[1][k] - stepIm[q - 1][k] * stepIm[1][k];
            stepIm[q][k] = stepRe[q - 1][k] * stepIm[1][k] + stepIm[q - 1][k] * stepRe[1][k];
        }
    const auto flush = [&] {
        for (std::size_t k = 0; k < nk; ++k) {
            const double xr = aRe[k] - kw[k] * dIm[k], xi = aIm[k] + kw[k] * dRe[k];
            cRe[k] += bRe[k] * xr - bIm[k] * xi;
            cIm[k] += bRe[k] * xi + bIm[k] * xr;
            aRe[k] = aIm[k] = dRe[k] = dIm[k] = 0.0;
        }
    };
    std::size_t step = 0;  // sample j is step `step` of its block
    double drift = 0.0;    // C
    for (std::size_t j = 0; j < n; ++j) {
        const double next = j > 0 ? drift - omega * ((w.t[j] - w.t[j - 1]) - h0) : 0.0;
        if (j == 0 || step + 1 >= kPhasorBlockSamples ||
            !(std::abs(next) * harmonics < kPhasorCorrectionMaxRad)) {
            if (j > 0) flush();
            powers(-omega * (w.t[j] - m.steadyBeginS), bRe, bIm);
            step = 0;
            drift = 0.0;
        } else {
            ++step;
            drift = next;
        }
        // trapezoidal weight of sample j: half of each step it bounds
        const double weight =
            0.5 * ((j > 0 ? w.t[j] - w.t[j - 1] : 0.0) + (j + 1 < n ? w.t[j + 1] - w.t[j] : 0.0));
        const double a = weight * w.x[j], ac = a * drift;
        const Row& sr = stepRe[step];
        const Row& si = stepIm[step];
        for (std::size_t k = 0; k < nk; ++k) {
            aRe[k] += a * sr[k];
            aIm[k] += a * si[k];
            dRe[k] += ac * sr[k];
            dIm[k] += ac * si[k];
        }
    }
    flush();
    std::vector<std::complex<double>> coef(nk);
    for (std::size_t k = 0; k < nk; ++k) coef[k] = {cRe[k], cIm[k]};
    const double tw = m.steadyEndS - m.steadyBeginS;
    for (auto& c : coef) c /= tw;
    const int np = kPeriodPoints;
    m.periodTimeS.resize(np + 1);
    m.periodDisplacementMm.resize(np + 1);
    for (int k = 0; k <= np; ++k) {
        const double th = 2.0 * kPi * k / np;
        double v = coef[0].real();
        for (std::size_t q = 1; q < coef.size(); ++q)
            v += 2.0 * std::real(coef[q] * std::polar(1.0, static_cast<double>(q) * th));
        m.periodTimeS[static_cast<std::size_t>(k)] = k / (np * m.frequencyHz);
        m.periodDisplacementMm[static_cast<std::size_t>(k)] = v;
    }
    m.periodDisplacementMm[np] = m.periodDisplacementMm[0];
}

// Frequency, harmonic analysis, sample range, offset, peak force, shape, amplitude and
// secant stiffness of the steady cycles up[first] .. up.back(), and their period
// (reconstructPeriod).
void analyseSteadyCycles(MeasuredLoop& m, const std::vector<double>& up, std::size_t first) {
    const auto& t = m.timeS;
    const int steady = static_cast<int>(up.size() - 1 - first);
    m.skippedCycles = static_cast<int>(first);
    m.steadyBeginS = up[first];
    m.steadyEndS = up.back();
    m.frequencyHz = steady / (m.steadyEndS - m.steadyBeginS);
    m.steadyBegin =
        static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), m.steadyBeginS) - t.begin());
    m.steadyEnd =
        static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), m.steadyEndS) - t.begin()) -
        1;
    // (the window patches two samples of the record: the sample range is found before)
    const Window w(m, m.steadyBeginS, m.steadyEndS);
    m.harmonic = analyseWindow(w, m.frequencyHz, steady);
    double xmin = 1e300, xmax = -1e300, sum = 0.0;
    m.peakForceN = 0.0;
    for (std::size_t k = 0; k < w.t.size(); ++k) {
        xmin = std::min(xmin, w.x[k]);
        xmax = std::max(xmax, w.x[k]);
        sum += w.x[k];
        m.peakForceN = std::max(m.peakForceN, std::abs(w.f[k]));
    }
    m.offsetMm = sum / static_cast<double>(w.t.size());
    // sine: first harmonic = half peak-to-peak; triangle: 8/pi^2 of it
    const double ratio = m.harmonic.amplitudeMm / (0.5 * (xmax - xmin));
    m.shape = ratio < kTriangleHarmonicRatio ? LoopShape::Triangle : LoopShape::Sine;
    m.amplitudeMm = m.shape == LoopShape::Sine ? m.harmonic.amplitudeMm
                                               : m.harmonic.amplitudeMm * kPi * kPi / 8.0;
    const std::vector<double> bounds(up.begin() + static_cast<long>(first), up.end());
    m.secantStiffnessNPerMm = secant(w, bounds);
    reconstructPeriod(m, w, steady);
}

}  // namespace

void analyseMeasuredLoop(MeasuredLoop& m, const std::string& src) {
    const ExcitationLevel level = excitationLevel(m, src);
    const std::vector<double> up = cycleBoundariesS(m, level, src, m.name);
    m.totalCycles = static_cast<int>(up.size()) - 1;
    const std::size_t first = firstSteadyCycle(m, up);
    analyseSteadyCycles(m, up, first);
}

ModelLoopResponse modelResponse(const Model& model, const MeasuredLoop& l,
                                std::vector<double>* forceErrorN) {
    ModelLoopResponse r;
    const std::vector<double> f = simulatePeriodic(model, l.periodTimeS, l.periodDisplacementMm);
    r.harmonic = analyseCycle(l.periodTimeS, l.periodDisplacementMm, f, l.frequencyHz);
    const auto [mn, mx] =
        std::minmax_element(l.periodDisplacementMm.begin(), l.periodDisplacementMm.end());
    const double dx = *mx - *mn;
    r.secantStiffnessNPerMm =
        dx > 0.0 ? (f[static_cast<std::size_t>(mx - l.periodDisplacementMm.begin())] -
                    f[static_cast<std::size_t>(mn - l.periodDisplacementMm.begin())]) /
                       dx
                 : 0.0;
    // model force at each measured steady sample's phase
    const std::size_t np = l.periodTimeS.size() - 1;
    const double period = 1.0 / l.frequencyHz;
    double se = 0.0;
    std::size_t cnt = 0;
    for (std::size_t k = l.steadyBegin; k <= l.steadyEnd && k < l.timeS.size(); ++k) {
        double ph = std::fmod(l.timeS[k] - l.steadyBeginS, period) / period;
        if (ph < 0.0) ph += 1.0;
        const double pos = ph * static_cast<double>(np);
        const std::size_t i = std::min(static_cast<std::size_t>(pos), np - 1);
        const double a = pos - static_cast<double>(i);
        const double fm = f[i] + a * (f[i + 1] - f[i]);
        se += (fm - l.forceN[k]) * (fm - l.forceN[k]);
        if (forceErrorN) forceErrorN->push_back(fm - l.forceN[k]);
        ++cnt;
    }
    r.rmsForceErrorPct = 100.0 *
                         std::sqrt(se / static_cast<double>(std::max<std::size_t>(cnt, 1))) /
                         std::max(l.peakForceN, 1e-300);
    r.periodForceN = f;
    return r;
}

double fromRestRmsForceErrorPct(const Model& model, const MeasuredLoop& l,
                                std::vector<double>* forceErrorN) {
    const std::vector<double> f = simulateHistory(model, l.timeS, l.displacementMm);
    double se = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        se += (f[k] - l.forceN[k]) * (f[k] - l.forceN[k]);
        if (forceErrorN) forceErrorN->push_back(f[k] - l.forceN[k]);
        peak = std::max(peak, std::abs(l.forceN[k]));
    }
    return 100.0 * std::sqrt(se / static_cast<double>(std::max<std::size_t>(f.size(), 1))) /
           std::max(peak, 1e-300);
}

ModelLoopResponse modelResponse(const ModelParameters& p, const MeasuredLoop& l) {
    return modelResponse(Model(p), l);
}

DeviationTable compareWithMeasured(const DirectionDesign& design,
                                   const std::vector<MeasuredData>& data) {
    const CalibrationResult c = calibrate(design);
    if (!c.ok()) throw InputError("", 0, 0, "", kNotComparableMessage);
    return compareWithMeasured(c.parameters, design.calibration.amplitudeMm, data);
}

DeviationTable compareWithMeasured(const ModelParameters& calibrated, double defaultAmplitudeMm,
                                   const std::vector<MeasuredData>& data) {
    const Model m(calibrated);
    DeviationTable t;
    for (const MeasuredData& d : data) {
        for (const MeasuredLoop& l : d.loops) {
            DeviationRow r;
            r.test = l.name;
            r.shape = l.shape;
            r.amplitudeMm = l.amplitudeMm;
            r.frequencyHz = l.frequencyHz;
            const ModelLoopResponse mr = modelResponse(m, l);
            r.measuredKDynNPerMm = l.harmonic.kDynNPerMm;
            r.modelKDynNPerMm = mr.harmonic.kDynNPerMm;
            r.measuredLossDeg = l.harmonic.lossAngleDeg;
            r.modelLossDeg = mr.harmonic.lossAngleDeg;
            r.measuredEnergyNmm = l.harmonic.energyNmm;
            r.modelEnergyNmm = mr.harmonic.energyNmm;
            r.rmsForceErrorPct = mr.rmsForceErrorPct;
            r.measuredSecantNPerMm = l.secantStiffnessNPerMm;
            r.modelSecantNPerMm = mr.secantStiffnessNPerMm;
            t.rows.push_back(r);
        }
        for (const StiffnessPoint& p : d.table) {
            DeviationRow r;
            r.test = d.source + ":" + std::to_string(p.line);
            r.timeSeries = false;
            r.amplitudeMm = p.amplitudeMm > 0.0 ? p.amplitudeMm : defaultAmplitudeMm;
            r.frequencyHz = p.frequencyHz;
            const auto k = m.equivalentStiffnessNPerMm(hzToRadPerS(p.frequencyHz), r.amplitudeMm);
            r.measuredKDynNPerMm = p.kDynNPerMm;
            r.modelKDynNPerMm = std::abs(k);
            r.measuredLossDeg = p.lossAngleDeg;
            r.modelLossDeg = lossAngleDeg(k);
            t.rows.push_back(r);
        }
    }
    for (DeviationRow& r : t.rows) {
        r.kDynDeviationPct =
            100.0 * (r.modelKDynNPerMm - r.measuredKDynNPerMm) / r.measuredKDynNPerMm;
        r.lossDifferenceDeg = r.modelLossDeg - r.measuredLossDeg;
        if (r.timeSeries && r.measuredEnergyNmm != 0.0)
            r.energyDeviationPct =
                100.0 * (r.modelEnergyNmm - r.measuredEnergyNmm) / std::abs(r.measuredEnergyNmm);
    }
    // per-amplitude averages (amplitudes within 3 % are one group)
    std::vector<const DeviationRow*> sorted;
    for (const auto& r : t.rows) sorted.push_back(&r);
    std::sort(sorted.begin(), sorted.end(),
              [](auto* a, auto* b) { return a->amplitudeMm < b->amplitudeMm; });
    for (const DeviationRow* r : sorted) {
        if (t.byAmplitude.empty() || r->amplitudeMm > t.byAmplitude.back().amplitudeMm * 1.03)
            t.byAmplitude.push_back({r->amplitudeMm, 0, 0.0, 0.0});
        AmplitudeAverage& a = t.byAmplitude.back();
        a.meanAbsKDynDeviationPct += std::abs(r->kDynDeviationPct);
        a.meanAbsLossDifferenceDeg += std::abs(r->lossDifferenceDeg);
        ++a.count;
    }
    for (auto& a : t.byAmplitude) {
        a.meanAbsKDynDeviationPct /= a.count;
        a.meanAbsLossDifferenceDeg /= a.count;
    }
    return t;
}

namespace {

// `v` printed with `format` (one conversion, e.g. "%9.2f"), or "n/a" in the same width when
// it is not finite: no table shows inf or nan.
std::string tableNumber(const char* format, int width, double v) {
    char buf[64];
    if (std::isfinite(v))
        std::snprintf(buf, sizeof buf, format, v);
    else
        std::snprintf(buf, sizeof buf, "%*s", width, "n/a");
    return buf;
}

}  // namespace

std::string formatDeviationTable(const DeviationTable& t, bool rotational) {
    const DirectionUnits u = directionUnitsFor(rotational);
    const std::string x0 = "x0[" + u.displacement + "]";
    std::string s;
    char buf[400];
    std::snprintf(buf, sizeof buf, "%-34s %6s %8s %8s | %9s %9s %7s | %6s %6s %6s | %7s %7s\n",
                  "test", "shape", x0.c_str(), "f[Hz]", "Kmeas", "Kmodel", "dK[%]", "dmeas",
                  "dmodel", "dd[deg]", "dW[%]", "rms[%]");
    s += buf;
    for (const auto& r : t.rows) {
        // a long name is cut in the middle: its start (the directory) and its end (the file
        // and test id) both stay legible
        std::string name = r.test.size() > 34
                               ? r.test.substr(0, 12) + "..." + r.test.substr(r.test.size() - 19)
                               : r.test;
        std::snprintf(buf, sizeof buf, "%-34s %6s ", name.c_str(),
                      !r.timeSeries                ? "table"
                      : r.shape == LoopShape::Sine ? "sine"
                                                   : "tri");
        s += buf;
        s += tableNumber("%8.4g", 8, r.amplitudeMm) + " " + tableNumber("%8.4g", 8, r.frequencyHz) +
             " | " + tableNumber("%9.2f", 9, r.measuredKDynNPerMm) + " " +
             tableNumber("%9.2f", 9, r.modelKDynNPerMm) + " " +
             tableNumber("%+7.2f", 7, r.kDynDeviationPct) + " | " +
             tableNumber("%6.2f", 6, r.measuredLossDeg) + " " +
             tableNumber("%6.2f", 6, r.modelLossDeg) + " " +
             tableNumber("%+6.2f", 6, r.lossDifferenceDeg) + " | ";
        if (r.timeSeries)
            s += tableNumber("%+7.2f", 7, r.energyDeviationPct) + " " +
                 tableNumber("%7.2f", 7, r.rmsForceErrorPct) + "\n";
        else
            s += "      -       -\n";
    }
    s += "Kmeas, Kmodel: |K*| [" + u.stiffness +
         "], measured and model; dK: Kmodel/Kmeas - 1; dW: energy per cycle, model/measured - 1\n"
         "dmeas, dmodel: loss angle [deg]; dd: their difference; rms: RMS force error of the "
         "model's steady loop [% of the measured peak]\n";
    s += "\naverage per amplitude (thesis Table 6.1 style):\n";
    const std::string x0Spaced = "x0 [" + u.displacement + "]";
    std::snprintf(buf, sizeof buf, "%10s %6s %14s %16s\n", x0Spaced.c_str(), "tests",
                  "mean |dK| [%]", "mean |dd| [deg]");
    s += buf;
    for (const auto& a : t.byAmplitude) {
        std::snprintf(buf, sizeof buf, " %6d ", a.count);
        s += tableNumber("%10.4g", 10, a.amplitudeMm) + buf +
             tableNumber("%14.2f", 14, a.meanAbsKDynDeviationPct) + " " +
             tableNumber("%16.3f", 16, a.meanAbsLossDifferenceDeg) + "\n";
    }
    return s;
}

}  // namespace bushing::core
