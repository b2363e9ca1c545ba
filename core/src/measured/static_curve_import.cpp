#include "bushing/core/measured/static_curve_import.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <optional>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/errors.hpp"
#include "support/csv_tokenizer.hpp"

namespace bushing::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// "mm, m, in" for an error message.
std::string unitList(ColumnRole r) {
    std::string s;
    for (std::string_view u : columnRoleUnits(r)) s += (s.empty() ? "" : ", ") + std::string(u);
    return s;
}

std::optional<double> number(std::string_view text, char delimiter) {
    std::string cell(detail::trimBlanks(text));
    if (delimiter != ',') std::replace(cell.begin(), cell.end(), ',', '.');  // decimal comma
    if (!cell.empty() && cell[0] == '+') cell.erase(0, 1);
    double v = 0.0;
    const char* b = cell.data();
    const char* e = b + cell.size();
    const auto res = std::from_chars(b, e, v);
    if (cell.empty() || res.ec != std::errc() || res.ptr != e) return std::nullopt;
    return v;
}

// The force of the samples within `halfWidth` of `x`, read off a least-squares parabola
// through them (a straight line, then their mean, when they are too few to span one): a
// parabola has no bias on a curve's bend; NaN when there are no samples.
double localFit(const std::vector<double>& xs, const std::vector<double>& fs,
                const std::vector<std::size_t>& use, double x, double halfWidth) {
    double s[5] = {0, 0, 0, 0, 0}, t[3] = {0, 0, 0};  // sums of u^k and f*u^k, u = dx/h
    for (std::size_t i : use) {
        const double u = (xs[i] - x) / halfWidth;
        if (std::abs(u) > 1.0) continue;
        double p = 1.0;
        for (int k = 0; k < 5; ++k, p *= u) {
            s[k] += p;
            if (k < 3) t[k] += p * fs[i];
        }
    }
    const double n = s[0];
    if (n == 0.0) return kNaN;
    if (n >= 4.0) {  // the parabola's value at u = 0, by Cramer's rule
        const auto det3 = [](double a, double b, double c, double d, double e, double f, double g,
                             double h, double k) {
            return a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g);
        };
        const double det = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
        if (std::abs(det) > 1e-9 * n * n * n)
            return det3(t[0], s[1], s[2], t[1], s[2], s[3], t[2], s[3], s[4]) / det;
    }
    const double var = s[2] - s[1] * s[1] / n;
    if (n < 3.0 || var <= 1e-9 * n) return t[0] / n;
    const double slope = (t[1] - s[1] * t[0] / n) / var;
    return t[0] / n - slope * s[1] / n;  // the line at u = 0
}

std::vector<double> grid(double lo, double hi, int points) {
    std::vector<double> g(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i)
        g[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (points - 1);
    return g;
}

// Forces made strictly increasing: pool-adjacent-violators (the least-squares monotone
// fit), then equal neighbours nudged apart by a millionth of the force span.
void makeIncreasing(std::vector<ElasticPoint>& pts) {
    struct Block {
        double sum;
        double count;
    };
    std::vector<Block> blocks;
    for (const ElasticPoint& p : pts) {
        blocks.push_back({p.forceN, 1.0});
        while (blocks.size() > 1 &&
               blocks[blocks.size() - 2].sum / blocks[blocks.size() - 2].count >=
                   blocks.back().sum / blocks.back().count) {
            blocks[blocks.size() - 2].sum += blocks.back().sum;
            blocks[blocks.size() - 2].count += blocks.back().count;
            blocks.pop_back();
        }
    }
    std::size_t i = 0;
    for (const Block& b : blocks)
        for (int k = 0; k < static_cast<int>(b.count); ++k) pts[i++].forceN = b.sum / b.count;
    if (pts.size() < 2) return;
    const double span = pts.back().forceN - pts.front().forceN;
    const double nudge = std::max(span, 1.0) * 1e-6;
    for (std::size_t j = 1; j < pts.size(); ++j)
        if (!(pts[j].forceN > pts[j - 1].forceN)) pts[j].forceN = pts[j - 1].forceN + nudge;
}

std::vector<ElasticPoint> onGrid(const std::vector<double>& x, const std::vector<double>& f,
                                 const std::vector<std::vector<std::size_t>>& sides, double lo,
                                 double hi, int points) {
    std::vector<ElasticPoint> out;
    if (!(hi > lo) || points < 3) return out;
    const double step = (hi - lo) / (points - 1);
    for (double g : grid(lo, hi, points)) {
        double sum = 0.0;
        bool ok = true;
        for (const auto& side : sides) {
            const double v = localFit(x, f, side, g, step);
            ok = ok && std::isfinite(v);
            sum += v;
        }
        if (ok) out.push_back({g, sum / static_cast<double>(sides.size())});
    }
    return out;
}

}  // namespace

std::vector<DeflectionRun> deflectionRuns(const std::vector<double>& x, double hysteresisMm) {
    std::vector<DeflectionRun> runs;
    const std::size_t n = x.size();
    if (n == 0) return runs;
    int dir = 0;
    std::size_t begin = 0, ext = 0;
    for (std::size_t i = 1; i < n; ++i) {
        if (dir == 0) {
            if (x[i] > x[0] + hysteresisMm) dir = 1;
            if (x[i] < x[0] - hysteresisMm) dir = -1;
            if (dir != 0) ext = i;
            continue;
        }
        const bool further = dir > 0 ? x[i] >= x[ext] : x[i] <= x[ext];
        if (further) {
            ext = i;
            continue;
        }
        if (std::abs(x[i] - x[ext]) > hysteresisMm) {
            runs.push_back({begin, ext + 1, dir > 0});
            begin = ext + 1;
            dir = -dir;
            ext = begin;
            for (std::size_t k = begin; k <= i; ++k)
                if (dir > 0 ? x[k] >= x[ext] : x[k] <= x[ext]) ext = k;
        }
    }
    if (begin < n) runs.push_back({begin, n, dir != 0 ? dir > 0 : x[n - 1] >= x[0]});
    return runs;
}

std::vector<ElasticPoint> loopCentreLine(const std::vector<double>& x, const std::vector<double>& f,
                                         int points) {
    if (x.size() != f.size() || x.empty()) return {};
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    const auto runs = deflectionRuns(x, 0.02 * (*hi - *lo));
    std::vector<std::size_t> up, down;
    for (const DeflectionRun& r : runs)
        for (std::size_t i = r.begin; i < r.end; ++i) (r.increasing ? up : down).push_back(i);
    if (up.empty() || down.empty()) return {};
    const auto span = [&](const std::vector<std::size_t>& s) {
        double a = x[s.front()], b = a;
        for (std::size_t i : s) a = std::min(a, x[i]), b = std::max(b, x[i]);
        return std::pair{a, b};
    };
    const auto [uLo, uHi] = span(up);
    const auto [dLo, dHi] = span(down);
    std::vector<ElasticPoint> out =
        onGrid(x, f, {up, down}, std::max(uLo, dLo), std::min(uHi, dHi), points);
    makeIncreasing(out);
    return out;
}

std::vector<ElasticPoint> branchTable(const std::vector<double>& x, const std::vector<double>& f,
                                      int points) {
    if (x.size() != f.size() || x.empty()) return {};
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return x[a] < x[b]; });
    std::vector<ElasticPoint> out;
    if (x.size() <= 2 * static_cast<std::size_t>(points)) {
        for (std::size_t i : order) {  // the points themselves; equal deflections averaged
            if (!out.empty() && x[i] == out.back().deflectionMm) {
                out.back().forceN = 0.5 * (out.back().forceN + f[i]);
                continue;
            }
            out.push_back({x[i], f[i]});
        }
    } else {
        out = onGrid(x, f, {order}, x[order.front()], x[order.back()], points);
    }
    makeIncreasing(out);
    return out;
}

std::vector<ElasticPoint> sampledTable(const ElasticParameters& p, double rangeMm, int points) {
    std::vector<ElasticPoint> out;
    if (!(rangeMm > 0.0) || points < 2) return out;
    const ElasticCurve curve(p);
    for (double x : grid(-rangeMm, rangeMm, points)) out.push_back({x, curve.forceN(x)});
    return out;
}

StaticCurveImport importStaticCurve(const std::string& text, const std::string& src,
                                    const ColumnMapping& mapping) {
    const std::size_t start = detail::checkTextEncoding(text, src);
    // the delimiter from the first line that holds something, as the measured importer does
    char delim = ',';
    {
        detail::LineScanner lines(text);
        for (std::size_t pos = start; pos < text.size();) {
            const detail::TextLine l = lines.at(pos);
            pos = l.next;
            const std::string_view line = detail::lineContent(text, l);
            if (line.empty() || line.front() == '#') continue;
            delim = detail::detectDelimiter(line);
            break;
        }
    }
    StaticCurveImport out;
    std::vector<std::string> headerCells;
    int headerLine = 0;
    int col[2] = {-1, -1};  // displacement, force
    double scale[2] = {1.0, 1.0};
    bool unitsRowChecked = false;
    std::exception_ptr headerError;
    std::vector<double> xs, fs;
    const ColumnRole roles[2] = {ColumnRole::Displacement, ColumnRole::Force};
    // finds the two columns in `cells` (a header, with a units row's units added)
    const auto readHeader = [&](const std::vector<std::string>& cells, int line) {
        const HeaderRoles hr = readHeaderRoles(
            cells, mapping, {ColumnRole::Displacement, ColumnRole::Force}, src, line);
        if (hr[ColumnRole::Displacement] < 0 || hr[ColumnRole::Force] < 0) return false;
        for (int k = 0; k < 2; ++k) {
            const int i = hr[roles[k]];
            const HeaderColumn& hc = hr.read[static_cast<std::size_t>(roles[k])];
            if (std::isnan(hc.scale))
                throw InputError(
                    src, line, i + 1, detail::excerpt(cells[static_cast<std::size_t>(i)]),
                    "unknown unit '" + hc.unit + "' for " + std::string(columnRoleKey(roles[k])) +
                        " (expected " + unitList(roles[k]) + ")");
            col[k] = i;
            scale[k] = hc.scale;
            if (hc.motion != MeasuredMotion::Unstated && out.motion == MeasuredMotion::Unstated) {
                out.motion = hc.motion;
                out.motionColumn = detail::excerpt(cells[static_cast<std::size_t>(i)]);
            }
        }
        return true;
    };
    detail::forEachCsvRecord(text, start, 1, delim, src, [&](const detail::CsvRecord& r) {
        if (headerLine == 0) {
            if (r.line > kHeaderSearchLines) return false;
            std::vector<std::string> cells(r.cells.begin(), r.cells.end());
            try {
                if (readHeader(cells, r.line)) {
                    headerLine = r.line;
                    headerCells = std::move(cells);
                }
            } catch (const InputError&) {
                // a header naming two candidates for a role: said when no row is the header
                if (!headerError) headerError = std::current_exception();
            }
            return true;
        }
        if (r.cells.size() <= static_cast<std::size_t>(std::max(col[0], col[1])))
            throw InputError(src, r.line, 0, "",
                             "ragged row: " + std::to_string(r.cells.size()) +
                                 " cells, the header has " + std::to_string(headerCells.size()));
        double v[2];
        for (int k = 0; k < 2; ++k) {
            const std::string_view cell = r.cells[static_cast<std::size_t>(col[k])];
            const auto value = number(cell, delim);
            if (!value && !unitsRowChecked && xs.empty()) {
                // a units row under the header ("mm", "kN"): read the header with its units
                unitsRowChecked = true;
                std::vector<std::string> withUnits = headerCells;
                for (std::size_t c = 0; c < withUnits.size() && c < r.cells.size(); ++c)
                    if (!detail::trimBlanks(r.cells[c]).empty())
                        withUnits[c] += " [" + std::string(detail::trimBlanks(r.cells[c])) + "]";
                out.motion = MeasuredMotion::Unstated;
                if (!readHeader(withUnits, headerLine))
                    throw InputError(src, r.line, col[k] + 1, "",
                                     "not a number: '" + detail::excerpt(cell) + "'");
                return true;
            }
            if (!value || !std::isfinite(*value))
                throw InputError(src, r.line, col[k] + 1, std::string(columnRoleKey(roles[k])),
                                 "not a number: '" + detail::excerpt(cell) + "'");
            v[k] = *value * scale[k];
        }
        unitsRowChecked = true;
        xs.push_back(v[0]);
        fs.push_back(v[1]);
        return true;
    });
    if (headerLine == 0 && headerError) std::rethrow_exception(headerError);
    if (headerLine == 0)
        throw InputError(src, 0, 0, "",
                         "no header names a displacement and a force column (e.g. "
                         "'displacement [mm], force [N]')");
    out.samples = xs.size();
    if (xs.size() < 3)
        throw InputError(src, 0, 0, "",
                         "needs at least 3 data rows, found " + std::to_string(xs.size()));
    const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
    const double range = *hi - *lo;
    if (!(range > 0.0))
        throw InputError(src, 0, 0, "", "the deflection does not change: no curve to read");
    const std::vector<DeflectionRun> runs = deflectionRuns(xs, 0.02 * range);
    out.branches = static_cast<int>(runs.size());
    // a loop: runs of both directions, each over at least half the range
    double upSpan = 0.0, downSpan = 0.0;
    const DeflectionRun* longest = &runs.front();
    const auto runSpan = [&](const DeflectionRun& r) {
        const auto [a, b] = std::minmax_element(xs.begin() + static_cast<std::ptrdiff_t>(r.begin),
                                                xs.begin() + static_cast<std::ptrdiff_t>(r.end));
        return *b - *a;
    };
    for (const DeflectionRun& r : runs) {
        const double s = runSpan(r);
        (r.increasing ? upSpan : downSpan) = std::max(r.increasing ? upSpan : downSpan, s);
        if (s > runSpan(*longest)) longest = &r;
    }
    if (upSpan >= 0.5 * range && downSpan >= 0.5 * range) {
        out.shape = StaticCurveImport::Shape::Loop;
        out.points = loopCentreLine(xs, fs);
    } else {
        const auto b = xs.begin() + static_cast<std::ptrdiff_t>(longest->begin);
        const auto e = xs.begin() + static_cast<std::ptrdiff_t>(longest->end);
        const auto fb = fs.begin() + static_cast<std::ptrdiff_t>(longest->begin);
        out.points = branchTable(std::vector<double>(b, e), std::vector<double>(fb, fb + (e - b)));
    }
    // the force must rise with the deflection (a rig that counts compression positive on one
    // channel only gives a falling curve, which the monotone fit would flatten)
    if (out.points.size() >= 2) {
        const std::size_t n = xs.size();
        double sx = 0.0, sf = 0.0, sxf = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            sx += xs[i];
            sf += fs[i];
            sxf += xs[i] * fs[i];
        }
        if (sxf - sx * sf / static_cast<double>(n) <= 0.0)
            throw InputError(src, headerLine, col[1] + 1, "",
                             "the force falls as the deflection rises: the two columns count "
                             "opposite directions as positive (change the sign of one)");
    }
    if (out.points.size() < 3)
        throw InputError(src, 0, 0, "",
                         "too few distinct deflections for a table (at least 3 are needed)");
    return out;
}

StaticCurveImport importStaticCurveFile(const std::string& path, const ColumnMapping& mapping) {
    return importStaticCurve(readTextFile(path), path, mapping);
}

}  // namespace bushing::core
