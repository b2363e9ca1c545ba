#include "bushing/core/measured.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <string_view>

#include "bushing/core/atomic_file.hpp"
#include "bushing/core/csv.hpp"
#include "bushing/core/simulation.hpp"
#include "bushing/core/units.hpp"
#include "text.hpp"

namespace bushing::core {

namespace {

using detail::lower;
using detail::trim;
const auto split = detail::splitCells;

// Header cell -> (normalised name, unit text).
std::pair<std::string, std::string> nameAndUnit(const std::string& cell) {
    std::string s = trim(cell), unit;
    for (auto [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
        const auto a = s.find(open);
        const auto b = s.rfind(close);
        if (a != std::string::npos && b != std::string::npos && b > a) {
            unit = trim(s.substr(a + 1, b - a - 1));
            s = trim(s.substr(0, a));
            break;
        }
    }
    std::string n = lower(s);
    for (char& c : n)
        if (c == ' ' || c == '-') c = '_';
    // unit suffixes written into the name: time_s, force_kn, displacement_mm, ...
    static const char* suffixes[] = {"_n_per_mm", "_kn_per_mm", "_n_per_m", "_s", "_ms",
                                     "_mm",       "_m",         "_um",      "_n", "_kn",
                                     "_hz",       "_deg",       "_rad"};
    if (unit.empty()) {
        for (const char* suf : suffixes) {
            const std::string sfx(suf);
            if (n.size() > sfx.size() && n.compare(n.size() - sfx.size(), sfx.size(), sfx) == 0) {
                unit = sfx.substr(1);
                n = n.substr(0, n.size() - sfx.size());
                break;
            }
        }
    }
    return {n, unit};
}

const std::map<std::string, std::vector<std::string>>& aliases() {
    static const std::map<std::string, std::vector<std::string>> a = {
        {"time", {"time", "t", "zeit"}},
        {"displacement", {"displacement", "disp", "x", "deflection", "travel", "position"}},
        {"force", {"force", "f", "load"}},
        {"frequency", {"frequency", "freq"}},
        {"amplitude", {"amplitude", "amp", "x0"}},
        {"stiffness", {"stiffness", "k_dyn", "kdyn", "dynamic_stiffness", "k", "k*"}},
        {"loss_angle", {"loss_angle", "lossangle", "phase", "delta", "phase_angle", "loss"}},
        {"test", {"test", "test_id", "id", "case", "run"}},
    };
    return a;
}

// Scale of a unit to the core unit of a role; NaN if unknown.
double unitScale(const std::string& role, const std::string& unitIn) {
    std::string u = lower(unitIn);
    u.erase(std::remove(u.begin(), u.end(), ' '), u.end());
    if (u.empty()) return 1.0;
    if (u == "_per_mm") u = "n/mm";
    std::replace(u.begin(), u.end(), '_', '/');
    if (role == "time") {
        if (u == "s" || u == "sec") return 1.0;
        if (u == "ms") return 1e-3;
        if (u == "min") return 60.0;
    } else if (role == "displacement" || role == "amplitude") {
        if (u == "mm") return 1.0;
        if (u == "m") return 1000.0;
        if (u == "um" || u == "µm") return 1e-3;
        if (u == "cm") return 10.0;
        if (u == "in") return 25.4;
    } else if (role == "force") {
        if (u == "n") return 1.0;
        if (u == "kn") return 1000.0;
        if (u == "lbf") return 4.4482216152605;
    } else if (role == "frequency") {
        if (u == "hz") return 1.0;
        if (u == "rad/s") return 1.0 / (2.0 * kPi);
    } else if (role == "stiffness") {
        if (u == "n/mm" || u == "n/per/mm") return 1.0;
        if (u == "kn/mm" || u == "kn/per/mm") return 1000.0;
        if (u == "n/m" || u == "n/per/m") return 1e-3;
        if (u == "kn/m") return 1.0;
    } else if (role == "loss_angle") {
        if (u == "deg" || u == "°" || u == "degree" || u == "degrees") return 1.0;
        if (u == "rad") return 180.0 / kPi;
    } else if (role == "test") {
        return 1.0;
    }
    return std::nan("");
}

bool parseCell(std::string_view cell, bool decimalComma, double& v) {
    char buf[64];
    if (decimalComma && cell.find(',') != std::string_view::npos) {
        if (cell.size() >= sizeof buf) return false;
        std::copy(cell.begin(), cell.end(), buf);
        std::replace(buf, buf + cell.size(), ',', '.');
        cell = std::string_view(buf, cell.size());
    }
    if (cell.empty()) return false;
    const char* b = cell.data();
    const char* e = b + cell.size();
    if (*b == '+') ++b;
    auto r = std::from_chars(b, e, v);
    return r.ec == std::errc() && r.ptr == e;
}

std::string_view trimView(std::string_view s) {
    while (!s.empty() &&
           (s.front() == ' ' || s.front() == '\t' || s.front() == '"' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() &&
           (s.back() == ' ' || s.back() == '\t' || s.back() == '"' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

// Splits a data row into reusable views (quotes are not special in data rows).
void splitView(std::string_view line, char delim, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t start = 0;
    for (;;) {
        const std::size_t p = line.find(delim, start);
        out.push_back(trimView(
            line.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start)));
        if (p == std::string_view::npos) break;
        start = p + 1;
    }
}

// Linear interpolation of y(t) at time s between samples i and i+1.
double lerp(const std::vector<double>& t, const std::vector<double>& y, std::size_t i, double s) {
    const double w = (s - t[i]) / (t[i + 1] - t[i]);
    return y[i] + w * (y[i + 1] - y[i]);
}

struct Window {
    std::vector<double> t, x, f;
};

// Samples of [ta, tb] with interpolated end points.
Window window(const std::vector<double>& t, const std::vector<double>& x,
              const std::vector<double>& f, double ta, double tb) {
    Window w;
    const std::size_t n = t.size();
    std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), ta) - t.begin());
    if (i == 0) i = 1;
    w.t.push_back(ta);
    w.x.push_back(lerp(t, x, i - 1, ta));
    w.f.push_back(lerp(t, f, i - 1, ta));
    for (; i < n && t[i] < tb; ++i) {
        w.t.push_back(t[i]);
        w.x.push_back(x[i]);
        w.f.push_back(f[i]);
    }
    const std::size_t j = std::min(i, n - 1);
    w.t.push_back(tb);
    w.x.push_back(lerp(t, x, j - 1, tb));
    w.f.push_back(lerp(t, f, j - 1, tb));
    return w;
}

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
    HarmonicResult h = analyseCycle(w.t, w.x, w.f, frequencyHz);
    h.energyNmm /= std::max(cycles, 1);
    return h;
}

}  // namespace

void analyseMeasuredLoop(MeasuredLoop& m, const std::string& src) {
    const auto& t = m.timeS;
    const auto& x = m.displacementMm;
    const std::size_t n = t.size();
    if (n < 8)
        throw InputError(src, 0, 0, m.name,
                         "too few samples for a cycle (" + std::to_string(n) + ")");
    // level and amplitude from the second half (after any run-in)
    const auto [mn, mx] = std::minmax_element(x.begin() + static_cast<long>(n / 2), x.end());
    const double centre = 0.5 * (*mn + *mx), a0 = 0.5 * (*mx - *mn);
    if (!(a0 > 0.0))
        throw InputError(src, 0, 0, m.name, "displacement does not move: no cycle to analyse");
    // upward crossings of the centre with hysteresis (robust to noise)
    std::vector<double> up;
    bool armed = x[0] < centre - 0.25 * a0;
    if (!armed && std::abs(x[0] - centre) < 0.05 * a0 && x[1] > x[0]) {
        // the record starts on an upward crossing
        up.push_back(std::max(t[0], t[0] + (centre - x[0]) / (x[1] - x[0]) * (t[1] - t[0])));
    }
    for (std::size_t k = 1; k < n; ++k) {
        if (x[k] < centre - 0.25 * a0) armed = true;
        if (armed && x[k - 1] < centre && x[k] >= centre) {
            up.push_back(t[k - 1] + (centre - x[k - 1]) / (x[k] - x[k - 1]) * (t[k] - t[k - 1]));
            armed = false;
        }
    }
    if (up.size() < 2)
        throw InputError(src, 0, 0, m.name,
                         "too few samples for a cycle: the record holds less than one complete "
                         "cycle of displacement");
    m.totalCycles = static_cast<int>(up.size()) - 1;
    // per-cycle amplitude and stiffness; the steady part is the trailing run within 3 %
    std::vector<double> amp, kmag, kph;
    for (std::size_t c = 0; c + 1 < up.size(); ++c) {
        const Window w = window(t, x, m.forceN, up[c], up[c + 1]);
        const HarmonicResult h = analyseCycle(w.t, w.x, w.f, 1.0 / (up[c + 1] - up[c]));
        amp.push_back(h.amplitudeMm);
        kmag.push_back(h.kDynNPerMm);
        kph.push_back(h.lossAngleDeg);
    }
    const std::size_t nc = amp.size();
    std::size_t s = nc - 1;
    const double aRef = amp[nc - 1], kRef = kmag[nc - 1], pRef = kph[nc - 1];
    while (s > 0 && std::abs(amp[s - 1] / aRef - 1.0) < 0.03 &&
           std::abs(kmag[s - 1] / kRef - 1.0) < 0.03 && std::abs(kph[s - 1] - pRef) < 1.0)
        --s;
    m.skippedCycles = static_cast<int>(s);
    const int steady = static_cast<int>(nc - s);
    m.steadyBeginS = up[s];
    m.steadyEndS = up[nc];
    m.frequencyHz = steady / (m.steadyEndS - m.steadyBeginS);
    const Window w = window(t, x, m.forceN, m.steadyBeginS, m.steadyEndS);
    m.harmonic = analyseWindow(w, m.frequencyHz, steady);
    m.steadyBegin =
        static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), m.steadyBeginS) - t.begin());
    m.steadyEnd =
        static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), m.steadyEndS) - t.begin()) -
        1;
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
    m.shape = ratio < 0.9 ? LoopShape::Triangle : LoopShape::Sine;
    m.amplitudeMm = m.shape == LoopShape::Sine ? m.harmonic.amplitudeMm
                                               : m.harmonic.amplitudeMm * kPi * kPi / 8.0;
    std::vector<double> bounds(up.begin() + static_cast<long>(s), up.end());
    m.secantStiffnessNPerMm = secant(w, bounds);
    // Fourier reconstruction of one period: c_k = (1/Tw) int x e^{-i k th} dt, th = 2 pi f (t - ta)
    const double perCycle = static_cast<double>(w.t.size()) / steady;
    const int harmonics = std::max(1, std::min(25, static_cast<int>(perCycle / 4.0)));
    std::vector<std::complex<double>> coef(static_cast<std::size_t>(harmonics) + 1, {0.0, 0.0});
    const double omega = hzToRadPerS(m.frequencyHz);
    std::vector<std::complex<double>> prev(coef.size()), cur(coef.size());
    auto powers = [&](double tt, std::vector<std::complex<double>>& zk) {
        const std::complex<double> z = std::polar(1.0, -omega * (tt - m.steadyBeginS));
        zk[0] = 1.0;
        for (std::size_t k = 1; k < zk.size(); ++k) zk[k] = zk[k - 1] * z;
    };
    powers(w.t[0], prev);
    for (std::size_t j = 0; j + 1 < w.t.size(); ++j) {
        powers(w.t[j + 1], cur);
        const double hh = 0.5 * (w.t[j + 1] - w.t[j]);
        for (std::size_t k = 0; k < coef.size(); ++k)
            coef[k] += hh * (w.x[j] * prev[k] + w.x[j + 1] * cur[k]);
        std::swap(prev, cur);
    }
    const double tw = m.steadyEndS - m.steadyBeginS;
    for (auto& c : coef) c /= tw;
    const int np = 1024;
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

ModelLoopResponse modelResponse(const Model& model, const MeasuredLoop& l) {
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
        ++cnt;
    }
    r.rmsForceErrorPct = 100.0 *
                         std::sqrt(se / static_cast<double>(std::max<std::size_t>(cnt, 1))) /
                         std::max(l.peakForceN, 1e-300);
    r.periodForceN = f;
    return r;
}

ModelLoopResponse modelResponse(const ModelParameters& p, const MeasuredLoop& l) {
    return modelResponse(Model(p), l);
}

CsvPreview previewMeasured(const std::string& textIn, std::size_t maxRows) {
    CsvPreview p;
    const std::string_view text(textIn);
    std::size_t pos = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    int lineNo = 0;
    bool haveHeader = false;
    while (pos < text.size() && p.rows.size() < maxRows) {
        std::size_t nl = text.find('\n', pos);
        if (nl == std::string_view::npos) nl = text.size();
        const std::string_view tl = trimView(text.substr(pos, nl - pos));
        pos = nl + 1;
        ++lineNo;
        if (tl.empty() || tl[0] == '#') continue;
        if (!haveHeader) {
            const auto count = [&](char c) { return std::count(tl.begin(), tl.end(), c); };
            p.delimiter = count(';') > 0 && count(';') >= count(',') && count(';') >= count('\t')
                              ? ';'
                          : count('\t') > count(',') ? '\t'
                                                     : ',';
            p.header = split(std::string(tl), p.delimiter);
            haveHeader = true;
            continue;
        }
        p.rows.push_back(split(std::string(tl), p.delimiter));
        p.lines.push_back(lineNo);
    }
    return p;
}

MeasuredData importMeasured(const std::string& textIn, const std::string& src,
                            const ImportOptions& o) {
    if (textIn.size() > o.maxBytes)
        throw InputError(src, 0, 0, "",
                         "file too large (" + std::to_string(textIn.size()) + " bytes)");
    if (textIn.find('\0') != std::string::npos)
        throw InputError(src, 0, 0, "", "binary content (NUL bytes): not a CSV file");
    std::size_t pos = textIn.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    MeasuredData d;
    d.source = src;
    int lineNo = 0;
    std::vector<std::string> header;
    std::vector<int> colOfRole(8, -1);
    const char* roles[] = {"time",      "displacement", "force",      "frequency",
                           "amplitude", "stiffness",    "loss_angle", "test"};
    const std::string* explicitNames[] = {
        &o.mapping.time,      &o.mapping.displacement, &o.mapping.force,     &o.mapping.frequency,
        &o.mapping.amplitude, &o.mapping.stiffness,    &o.mapping.lossAngle, &o.mapping.test};
    static const std::string kNoUnit;
    const std::string* unitOverrides[] = {
        &o.units.time,      &o.units.displacement, &o.units.force,     &o.units.frequency,
        &o.units.amplitude, &o.units.stiffness,    &o.units.lossAngle, &kNoUnit};
    std::vector<double> scales;
    std::map<std::string, MeasuredLoop> groups;
    std::vector<std::string> groupOrder;
    std::vector<std::string_view> cells;
    MeasuredLoop* lastGroup = nullptr;
    std::string lastId;
    const std::string_view text(textIn);
    const std::size_t total = text.size();
    while (pos < total) {
        std::size_t nl = text.find('\n', pos);
        if (nl == std::string_view::npos) nl = total;
        const std::string_view tl = trimView(text.substr(pos, nl - pos));
        pos = nl + 1;
        ++lineNo;
        if (tl.empty() || tl[0] == '#') continue;
        if (header.empty()) {
            const auto count = [&](char c) { return std::count(tl.begin(), tl.end(), c); };
            d.delimiter = count(';') > 0 && count(';') >= count(',') && count(';') >= count('\t')
                              ? ';'
                          : count('\t') > count(',') ? '\t'
                                                     : ',';
            header = split(std::string(tl), d.delimiter);
            scales.assign(header.size(), 1.0);
            for (std::size_t c = 0; c < header.size(); ++c) {
                const auto [name, unit] = nameAndUnit(header[c]);
                DetectedColumn dc{header[c], "", unit, 1.0};
                for (int r = 0; r < 8; ++r) {
                    const bool byName =
                        !explicitNames[r]->empty()
                            ? lower(trim(*explicitNames[r])) == lower(trim(header[c])) ||
                                  lower(*explicitNames[r]) == name
                            : std::find(aliases().at(roles[r]).begin(),
                                        aliases().at(roles[r]).end(),
                                        name) != aliases().at(roles[r]).end();
                    if (byName && colOfRole[static_cast<std::size_t>(r)] < 0) {
                        colOfRole[static_cast<std::size_t>(r)] = static_cast<int>(c);
                        dc.role = roles[r];
                        const bool overridden = !unitOverrides[r]->empty();
                        if (overridden) dc.unit = *unitOverrides[r];
                        dc.scale = unitScale(roles[r], dc.unit);
                        if (std::isnan(dc.scale))
                            throw InputError(src, lineNo, static_cast<int>(c) + 1, header[c],
                                             "unknown unit '" + dc.unit + "' for " +
                                                 std::string(roles[r]) +
                                                 (overridden ? " (unit override)" : ""));
                        scales[c] = dc.scale;
                        break;
                    }
                }
                d.columns.push_back(dc);
            }
            for (int r = 0; r < 8; ++r)
                if (!explicitNames[r]->empty() && colOfRole[static_cast<std::size_t>(r)] < 0)
                    throw InputError(src, lineNo, 0, *explicitNames[r],
                                     std::string("the mapping names column '") + *explicitNames[r] +
                                         "' for " + roles[r] +
                                         ", but the header has no such column");
            const bool loops = colOfRole[0] >= 0 && colOfRole[1] >= 0 && colOfRole[2] >= 0;
            const bool table = colOfRole[3] >= 0 && colOfRole[5] >= 0 && colOfRole[6] >= 0;
            if (!loops && !table)
                throw InputError(src, lineNo, 0, "",
                                 "header names neither a time series (time, displacement, force) "
                                 "nor a stiffness table (frequency, stiffness, loss angle)");
            d.kind = loops ? MeasuredData::Kind::Loops : MeasuredData::Kind::Table;
            // a semicolon file may use decimal commas
            d.decimalComma = d.delimiter == ';';
            continue;
        }
        splitView(tl, d.delimiter, cells);
        if (cells.size() != header.size())
            throw InputError(src, lineNo, 0, "",
                             "ragged row: " + std::to_string(cells.size()) +
                                 " cells, the header has " + std::to_string(header.size()));
        auto value = [&](int role) {
            const int c = colOfRole[static_cast<std::size_t>(role)];
            if (c < 0) return 0.0;
            double v = 0.0;
            const std::string_view cell = cells[static_cast<std::size_t>(c)];
            if (!parseCell(cell, d.decimalComma, v))
                throw InputError(src, lineNo, c + 1, header[static_cast<std::size_t>(c)],
                                 "not a number: '" + std::string(cell) + "'");
            if (!std::isfinite(v))
                throw InputError(src, lineNo, c + 1, header[static_cast<std::size_t>(c)],
                                 "NaN or infinite value");
            return v * scales[static_cast<std::size_t>(c)];
        };
        if (d.kind == MeasuredData::Kind::Loops) {
            const std::string_view id = colOfRole[7] >= 0
                                            ? cells[static_cast<std::size_t>(colOfRole[7])]
                                            : std::string_view();
            if (!lastGroup || id != lastId) {
                auto [it, fresh] = groups.try_emplace(std::string(id));
                if (fresh) {
                    groupOrder.emplace_back(id);
                    it->second.name = id.empty() ? src : src + " [" + std::string(id) + "]";
                }
                lastGroup = &it->second;
                lastId = std::string(id);
            }
            MeasuredLoop& g = *lastGroup;
            const double tv = value(0), xv = value(1), fv = value(2);
            if (!g.timeS.empty() && !(tv > g.timeS.back()))
                throw InputError(src, lineNo, colOfRole[0] + 1,
                                 header[static_cast<std::size_t>(colOfRole[0])],
                                 "time does not increase (" + formatNumber(tv) + " after " +
                                     formatNumber(g.timeS.back()) + ")");
            g.timeS.push_back(tv);
            g.displacementMm.push_back(xv);
            g.forceN.push_back(fv);
        } else {
            StiffnessPoint p{value(3), value(4), value(5), value(6), lineNo};
            if (!(p.frequencyHz > 0.0))
                throw InputError(src, lineNo, colOfRole[3] + 1,
                                 header[static_cast<std::size_t>(colOfRole[3])],
                                 "frequency must be positive");
            if (!(p.kDynNPerMm > 0.0))
                throw InputError(src, lineNo, colOfRole[5] + 1,
                                 header[static_cast<std::size_t>(colOfRole[5])],
                                 "stiffness must be positive");
            if (colOfRole[4] >= 0 && !(p.amplitudeMm > 0.0))
                throw InputError(src, lineNo, colOfRole[4] + 1,
                                 header[static_cast<std::size_t>(colOfRole[4])],
                                 "amplitude must be positive");
            if (!(p.lossAngleDeg > -90.0 && p.lossAngleDeg < 90.0))
                throw InputError(src, lineNo, colOfRole[6] + 1,
                                 header[static_cast<std::size_t>(colOfRole[6])],
                                 "loss angle must lie between -90 and 90 degrees");
            d.table.push_back(p);
        }
    }
    if (header.empty())
        throw InputError(src, 0, 0, "", "empty file: expected a header row and data rows");
    if (d.kind == MeasuredData::Kind::Table) {
        if (d.table.empty()) throw InputError(src, 0, 0, "", "no data rows after the header");
        return d;
    }
    if (groups.empty()) throw InputError(src, 0, 0, "", "no data rows after the header");
    for (const auto& id : groupOrder) {
        MeasuredLoop& g = groups.at(id);
        analyseMeasuredLoop(g, src);
        d.loops.push_back(std::move(g));
    }
    return d;
}

MeasuredData importMeasuredFile(const std::string& path, const ImportOptions& o) {
    return importMeasured(readTextFile(path, o.maxBytes), path, o);
}

DeviationTable compareWithMeasured(const DirectionDesign& design,
                                   const std::vector<MeasuredData>& data) {
    const CalibrationResult c = calibrate(design);
    if (!c.ok()) throw InputError("", 0, 0, "", "the design has errors and cannot be compared");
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

std::string formatDeviationTable(const DeviationTable& t) {
    std::string s;
    char buf[400];
    std::snprintf(buf, sizeof buf, "%-34s %6s %8s %8s | %9s %9s %7s | %6s %6s %6s | %7s %7s\n",
                  "test", "shape", "x0[mm]", "f[Hz]", "Kmeas", "Kmodel", "dK[%]", "dmeas", "dmodel",
                  "dd[deg]", "dW[%]", "rms[%]");
    s += buf;
    for (const auto& r : t.rows) {
        std::string name = r.test.size() > 34 ? "..." + r.test.substr(r.test.size() - 31) : r.test;
        std::snprintf(buf, sizeof buf,
                      "%-34s %6s %8.4g %8.4g | %9.2f %9.2f %+7.2f | %6.2f %6.2f %+6.2f | ",
                      name.c_str(),
                      !r.timeSeries                ? "table"
                      : r.shape == LoopShape::Sine ? "sine"
                                                   : "tri",
                      r.amplitudeMm, r.frequencyHz, r.measuredKDynNPerMm, r.modelKDynNPerMm,
                      r.kDynDeviationPct, r.measuredLossDeg, r.modelLossDeg, r.lossDifferenceDeg);
        s += buf;
        if (r.timeSeries) {
            std::snprintf(buf, sizeof buf, "%+7.2f %7.2f\n", r.energyDeviationPct,
                          r.rmsForceErrorPct);
        } else {
            std::snprintf(buf, sizeof buf, "%7s %7s\n", "-", "-");
        }
        s += buf;
    }
    s += "\naverage per amplitude (thesis Table 6.1 style):\n";
    std::snprintf(buf, sizeof buf, "%10s %6s %14s %16s\n", "x0 [mm]", "tests", "mean |dK| [%]",
                  "mean |dd| [deg]");
    s += buf;
    for (const auto& a : t.byAmplitude) {
        std::snprintf(buf, sizeof buf, "%10.4g %6d %14.2f %16.3f\n", a.amplitudeMm, a.count,
                      a.meanAbsKDynDeviationPct, a.meanAbsLossDifferenceDeg);
        s += buf;
    }
    return s;
}

}  // namespace bushing::core
