#include "bushing/core/export/par_list.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "bushing/core/support/number_format.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {

// Scales from design units (mm or deg; N or N*mm) to the export's model units. The length
// scale is held as design units per model unit (1000 mm per m is exact in binary, 0.001 m
// per mm is not: dividing by it would print 1e9 N/m^3 as 999999999.9999999).
struct Scales {
    double perModelLength;  // displacement: design units per model unit (1000, 180/pi or 1)
    double f;               // force or torque: model units per design unit
};

Scales scalesFor(Direction direction, UnitSystem u) {
    const double mmToModelLength = u == UnitSystem::MNS ? mmToM(1.0) : 1.0;
    if (isRotational(direction)) return {radToDeg(1.0), mmToModelLength};  // rad; N*mm or N*m
    return {u == UnitSystem::MNS ? 1000.0 : 1.0, 1.0};
}

// `p` with every dimensional constant divided by its scale (model units -> design units).
// Dimensionless constants (alpha, the band, the branch count) stay.
ModelParameters toDesignUnits(ModelParameters p, const Scales& s) {
    const double n = s.perModelLength;
    const double k = s.f * n, c3 = s.f * n * n * n;
    ElasticParameters& e = p.elastic;
    e.kNPerMm /= k;
    e.x1Mm *= n;
    e.x2Mm *= n;
    e.c1NPerMm3 /= c3;
    e.c2NPerMm3 /= c3;
    e.kmaxNPerMm /= k;
    e.x1NegMm *= n;
    e.x2NegMm *= n;
    e.c1NegNPerMm3 /= c3;
    e.c2NegNPerMm3 /= c3;
    e.kmaxNegNPerMm /= k;
    for (ElasticPoint& t : e.table) {
        t.deflectionMm *= n;
        t.forceN /= s.f;
    }
    p.friction.ffmaxN /= s.f;
    p.friction.x2Mm *= n;
    p.viscousLaw.bNsAlphaPerMm /= k;
    for (MaxwellBranch& b : p.viscous.branches) {
        b.kNPerMm /= k;
        b.cNsPerMm /= k;
    }
    p.viscous.cvNsPerMm /= k;
    p.springPot.bNsAlphaPerMm /= k;
    p.hydro.kBulgeNPerMm /= k;
    p.hydro.massNs2PerMm /= k;
    p.hydro.dampingNsPerMm /= k;
    return p;
}

}  // namespace

std::optional<UnitSystem> unitSystemFromName(const std::string& s) {
    if (s == "mm-N-s") return UnitSystem::MmNS;
    if (s == "m-N-s") return UnitSystem::MNS;
    return std::nullopt;
}
std::string unitSystemName(UnitSystem u) {
    return u == UnitSystem::MNS ? "m-N-s" : "mm-N-s";
}

std::vector<double> encodeParList(const ModelParameters& p, Routine routine, Direction direction,
                                  UnitSystem units, BushingType type, int splineId) {
    const Scales s = scalesFor(direction, units);
    const double n = s.perModelLength;
    const double k = s.f * n, c3 = s.f * n * n * n;
    const double directionCode = static_cast<double>(directionIndex(direction) + 1);
    const double head[] = {static_cast<double>(kParListVersion), 0.0, 0.0, directionCode,
                           static_cast<double>(static_cast<int>(units))};
    if (type == BushingType::Linear)
        return {
            head[0], 2.0, 0.0, head[3], head[4], p.elastic.kNPerMm * k, p.viscous.cvNsPerMm * k};
    if (type == BushingType::Hydro)
        return {head[0],
                3.0,
                0.0,
                head[3],
                head[4],
                p.elastic.kNPerMm * k,
                p.hydro.kBulgeNPerMm * k,
                p.hydro.massNs2PerMm * k,
                p.hydro.dampingNsPerMm * k};
    const double routineCode = static_cast<double>(static_cast<int>(routine) + 1);
    const ElasticParameters& e = p.elastic;
    if (e.kind == ElasticKind::Table &&
        !(e.table.size() >= 3 && e.table.size() <= static_cast<std::size_t>(kMaxTablePoints)))
        throw InputError("", 0, 0, "elastic.table",
                         "the FIELD par-list carries 3 to " + std::to_string(kMaxTablePoints) +
                             " table points, the table has " + std::to_string(e.table.size()));
    if (splineId < 0) throw InputError("", 0, 0, "", "the SPLINE id must not be negative");
    std::vector<double> out = {
        static_cast<double>(e.kind == ElasticKind::Polynomial ? kParListVersion
                                                              : kParListVersionKinds),
        1.0,
        routineCode,
        directionCode,
        static_cast<double>(static_cast<int>(units)),
        p.elastic.kNPerMm * k,
        p.elastic.x1Mm / n,
        p.elastic.x2Mm / n,
        p.elastic.c1NPerMm3 * c3,
        p.elastic.c2NPerMm3 * c3,
        p.elastic.kmaxNPerMm * k,
        p.friction.ffmaxN * s.f,
        p.friction.x2Mm / n,
        p.viscousLaw.alpha,
        p.viscousLaw.bNsAlphaPerMm * k,
        p.realization.fLowHz,
        p.realization.fHighHz,
        p.realization.anchorHz,
        static_cast<double>(p.realization.branchCount),
        p.realization.tauMargin};
    if (e.kind == ElasticKind::PolynomialAsymmetric) {
        out.insert(out.end(), {2.0, e.x1NegMm / n, e.x2NegMm / n, e.c1NegNPerMm3 * c3,
                               e.c2NegNPerMm3 * c3, e.kmaxNegNPerMm * k});
    } else if (e.kind == ElasticKind::Table) {
        out.insert(out.end(), {3.0, static_cast<double>(splineId), e.scalePos, e.scaleNeg,
                               static_cast<double>(e.table.size())});
        for (const ElasticPoint& t : e.table) out.push_back(t.deflectionMm / n);
        for (const ElasticPoint& t : e.table) out.push_back(t.forceN * s.f);
    }
    return out;
}

SplineSamples tableSplineSamples(const ElasticParameters& e, Direction direction,
                                 UnitSystem units) {
    if (e.kind != ElasticKind::Table || e.table.size() < 2)
        throw InputError("", 0, 0, "elastic.table", "a SPLINE is written for a table curve only");
    const Scales s = scalesFor(direction, units);
    const ElasticCurve curve(e);
    const double lo = e.table.front().deflectionMm, hi = e.table.back().deflectionMm;
    // the cubic pieces: between the table's points and zero (where the side scales meet)
    std::vector<double> breaks{lo};
    for (double k : curve.kinksMm())
        if (k > lo && k < hi) breaks.push_back(k);
    breaks.push_back(hi);
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    const double peak = std::max(std::abs(curve.forceN(lo)), std::abs(curve.forceN(hi)));
    const double tol = kSplineSampleTolerance * peak;
    std::vector<double> xs;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
        const double a = breaks[i], b = breaks[i + 1], h = b - a;
        // F'' at the piece's ends from its values and one-sided slopes (a cubic Hermite)
        const double eps = 1e-9 * h;
        const double d = (curve.forceN(b) - curve.forceN(a)) / h;
        const double s0 = curve.tangentNPerMm(a + eps), s1 = curve.tangentNPerMm(b - eps);
        const double f2 = std::max(std::abs(6.0 * d - 4.0 * s0 - 2.0 * s1),
                                   std::abs(-6.0 * d + 2.0 * s0 + 4.0 * s1)) /
                          h;
        const double m = tol > 0.0 ? std::ceil(std::sqrt(f2 * h * h / (8.0 * tol))) : 1.0;
        const int steps = static_cast<int>(std::clamp(m, 2.0, 512.0));
        for (int k = 0; k < steps; ++k) xs.push_back(a + h * k / steps);
    }
    xs.push_back(hi);
    // where the side scales differ, the slope jumps at zero: there a C1 interpolant departs
    // from the corner by about step x jump over the samples next to it, so they close in
    // geometrically until that is below the tolerance
    std::vector<double> closer;
    for (std::size_t i = 1; i + 1 < breaks.size(); ++i) {
        const double k = breaks[i], eps = 1e-9 * (breaks[i + 1] - breaks[i - 1]);
        const double jump = std::abs(curve.tangentNPerMm(k + eps) - curve.tangentNPerMm(k - eps));
        const auto at = std::lower_bound(xs.begin(), xs.end(), k);
        double step = std::min(*(at + 1) - k, k - *(at - 1));
        for (int n = 0; n < 60 && step * jump > tol; ++n) {
            step *= 0.5;
            closer.push_back(k - step);
            closer.push_back(k + step);
        }
    }
    xs.insert(xs.end(), closer.begin(), closer.end());
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    // the end lines beyond the points
    const double span = hi - lo;
    auto offsets = [&](double step) {  // from one sample step, doubling, to 10 spans
        std::vector<double> d;
        for (; step < 10.0 * span; step *= 2.0) d.push_back(step);
        d.push_back(10.0 * span);
        return d;
    };
    const std::vector<double> left = offsets(xs[1] - xs[0]),
                              right = offsets(xs[xs.size() - 1] - xs[xs.size() - 2]);
    std::vector<double> all;
    for (auto it = left.rbegin(); it != left.rend(); ++it) all.push_back(lo - *it);
    all.insert(all.end(), xs.begin(), xs.end());
    for (double d : right) all.push_back(hi + d);
    xs = std::move(all);
    SplineSamples out;
    for (double x : xs) {
        out.x.push_back(x / s.perModelLength);
        out.y.push_back(curve.forceN(x) * s.f);
    }
    return out;
}

ParList decodeParList(const double* par, int npar) {
    auto fail = [](int index, const std::string& msg) -> void {
        throw InputError("", 0, 0, "USER(" + std::to_string(index) + ")", msg);
    };
    if (npar < 5)
        fail(0, "expected " + std::to_string(kParListLength) +
                    " constants (layout version 1), got " + std::to_string(npar));
    for (int i = 0; i < npar; ++i)
        if (!std::isfinite(par[i])) fail(i + 1, "not a finite number");
    // magnitudes the model evaluates without overflow (tangents such as Ffmax/x2, cubic
    // terms over the travel, relaxation times from the band): 0 or 1e-30 .. 1e30
    for (int i = 0; i < npar; ++i)
        if (par[i] != 0.0 && !(std::abs(par[i]) >= 1e-30 && std::abs(par[i]) <= 1e30))
            fail(i + 1, "magnitude outside 1e-30 .. 1e30");
    auto integer = [&](int i, int lo, int hi) {
        const double v = par[i - 1];
        if (v != std::floor(v) || v < lo || v > hi)
            fail(i, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
        return static_cast<int>(v);
    };
    const int model = par[1] == 2.0 ? 2 : par[1] == 3.0 ? 3 : 1;
    // layout 2: the rubber model with an asymmetric polynomial or a table (USER(21))
    const bool kinds = par[0] == kParListVersionKinds && model == 1;
    const int version = kinds ? kParListVersionKinds : kParListVersion;
    int expected = model == 2   ? kParListLengthLinear
                   : model == 3 ? kParListLengthHydro
                                : kParListLength;
    int kind = 1, points = 0;
    if (kinds) {
        if (npar < kParListLength + 1)
            fail(0, "expected at least " + std::to_string(kParListLength + 1) +
                        " constants for layout version 2, got " + std::to_string(npar));
        kind = integer(kParListLength + 1, 2, 3);
        if (kind == 2) {
            expected = kParListLengthAsymmetric;
        } else {
            if (npar < kParListTableHead)
                fail(0, "expected at least " + std::to_string(kParListTableHead) +
                            " constants for a table curve (layout version 2), got " +
                            std::to_string(npar));
            points = integer(kParListTableHead, 3, kMaxTablePoints);
            expected = kParListTableHead + 2 * points;
        }
    }
    if (npar != expected)
        fail(0, "expected " + std::to_string(expected) + " constants for model code " +
                    std::to_string(model) + " (layout version " + std::to_string(version) +
                    "), got " + std::to_string(npar));
    if (integer(1, 1, 1000) != version)
        // (formatNumber, not the writers' fortranNumber: the decoder, which the FIESUB
        // library links, reaches no writer, so no design file or CSV code comes with it)
        fail(1, "layout version " + formatNumber(par[0]) +
                    (par[0] == kParListVersionKinds
                         ? " is for the rubber model (model code 1)"
                         : " is not readable by this library (it reads 1 and 2)"));
    integer(2, 1, 3);
    ParList out;
    out.direction = kAllDirections[static_cast<std::size_t>(integer(4, 1, 6) - 1)];
    out.units = static_cast<UnitSystem>(integer(5, 1, 2));
    auto positive = [&](int i) {
        if (!(par[i - 1] > 0.0)) fail(i, "must be positive");
        return par[i - 1];
    };
    auto nonNegative = [&](int i) {
        if (par[i - 1] < 0.0) fail(i, "must not be negative");
        return par[i - 1];
    };
    ModelParameters& p = out.modelUnits.values;
    if (model != 1) {
        integer(3, 0, 0);
        const double ks = positive(6);
        p.elastic = {ks, 0.0, 1.0, 0.0, 0.0, ks};
        p.friction = {0.0, 1.0};
        if (model == 2) {
            out.type = BushingType::Linear;
            p.viscous.cvNsPerMm = nonNegative(7);
            p.viscousLaw = {1.0, p.viscous.cvNsPerMm};
        } else {
            out.type = BushingType::Hydro;
            p.hydro = {positive(7), positive(8), positive(9)};
            // the exact step's matrix exponential is accurate to track resonances of about
            // 1e7 Hz (NaN from 1e8 Hz on): refuse a track mass that puts it beyond 1 MHz
            if (!(std::sqrt(p.hydro.kBulgeNPerMm / p.hydro.massNs2PerMm) <= hzToRadPerS(1e6)))
                fail(8, "track mass too small: the track would resonate above 1 MHz");
            p.viscousLaw = {1.0, 0.0};
        }
        return out;
    }
    out.routine = static_cast<Routine>(integer(3, 1, 6) - 1);
    if (kind == 3) {
        // a table: 6-11 are carried, not used (the design does not require them)
        p.elastic = {par[5], par[6], par[7], par[8], par[9], par[10]};
        p.elastic.kind = ElasticKind::Table;
        out.splineId = integer(22, 0, 2147483647);
        p.elastic.scalePos = positive(23);
        p.elastic.scaleNeg = positive(24);
        const int x0 = kParListTableHead, f0 = kParListTableHead + points;
        for (int i = 0; i < points; ++i) {
            if (i > 0 && !(par[x0 + i] > par[x0 + i - 1]))
                fail(x0 + i + 1, "the table's deflections must increase strictly");
            if (i > 0 && !(par[f0 + i] > par[f0 + i - 1]))
                fail(f0 + i + 1, "the table's forces must increase strictly");
            p.elastic.table.push_back({par[x0 + i], par[f0 + i]});
        }
    } else {
        p.elastic = {positive(6),    nonNegative(7),  positive(8),
                     nonNegative(9), nonNegative(10), positive(11)};
        if (!(p.elastic.x1Mm < p.elastic.x2Mm)) fail(7, "x1 must be below x2");
        if (p.elastic.kmaxNPerMm < p.elastic.kNPerMm) fail(11, "Kmax must not be below K");
        if (kind == 2) {
            p.elastic.kind = ElasticKind::PolynomialAsymmetric;
            p.elastic.x1NegMm = nonNegative(22);
            p.elastic.x2NegMm = positive(23);
            p.elastic.c1NegNPerMm3 = nonNegative(24);
            p.elastic.c2NegNPerMm3 = nonNegative(25);
            p.elastic.kmaxNegNPerMm = positive(26);
            if (!(p.elastic.x1NegMm < p.elastic.x2NegMm))
                fail(22, "x1 of the negative side must be below its x2");
            if (p.elastic.kmaxNegNPerMm < p.elastic.kNPerMm)
                fail(26, "Kmax of the negative side must not be below K");
        }
    }
    p.friction = {positive(12), positive(13)};
    p.viscousLaw = {positive(14), nonNegative(15)};
    if (p.viscousLaw.alpha > 1.0) fail(14, "alpha must not exceed 1");
    p.realization.fLowHz = positive(16);
    p.realization.fHighHz = positive(17);
    p.realization.anchorHz = positive(18);
    if (!(p.realization.fLowHz < p.realization.anchorHz &&
          p.realization.anchorHz < p.realization.fHighHz))
        fail(18, "band must satisfy low < anchor < high");
    const InputRange& branches = findInput("viscous.branches")->range;  // the design's range
    p.realization.branchCount =
        integer(19, static_cast<int>(branches.min), static_cast<int>(branches.max));
    p.realization.tauMargin = positive(20);
    if (out.routine == Routine::VariableFrequency) {
        p.variableFrequency = true;
        p.vfInitialFrequencyHz = p.realization.anchorHz;
    } else {
        // the fractional Kelvin-Voigt routine's spring-pot is realised as the same Maxwell
        // network in the solver (Grunwald-Letnikov needs uniform steps)
        p.viscous = realizeFractionalLaw(p.viscousLaw, p.realization);
    }
    return out;
}

ModelParameters designUnitParameters(const ParList& p) {
    return toDesignUnits(p.modelUnits.values, scalesFor(p.direction, p.units));
}

}  // namespace bushing::core
