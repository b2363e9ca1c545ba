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
                                  UnitSystem units, BushingType type) {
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
    if (p.elastic.kind != ElasticKind::Polynomial)
        throw InputError("", 0, 0, "elastic.kind",
                         "the FIELD par-list carries the symmetric polynomial curve only; a " +
                             std::string(elasticKindName(p.elastic.kind)) +
                             " curve cannot be exported to FIESUB yet");
    const double routineCode = static_cast<double>(static_cast<int>(routine) + 1);
    return {static_cast<double>(kParListVersion),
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
    const int model = par[1] == 2.0 ? 2 : par[1] == 3.0 ? 3 : 1;
    const int expected = model == 2   ? kParListLengthLinear
                         : model == 3 ? kParListLengthHydro
                                      : kParListLength;
    if (npar != expected)
        fail(0, "expected " + std::to_string(expected) + " constants for model code " +
                    std::to_string(model) + " (layout version 1), got " + std::to_string(npar));
    auto integer = [&](int i, int lo, int hi) {
        const double v = par[i - 1];
        if (v != std::floor(v) || v < lo || v > hi)
            fail(i, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
        return static_cast<int>(v);
    };
    if (integer(1, 1, 1000) != kParListVersion)
        // (formatNumber, not the writers' fortranNumber: the decoder, which the FIESUB
        // library links, reaches no writer, so no design file or CSV code comes with it)
        fail(1, "layout version " + formatNumber(par[0]) +
                    " is not readable by this library (it reads 1)");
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
    p.elastic = {positive(6),    nonNegative(7),  positive(8),
                 nonNegative(9), nonNegative(10), positive(11)};
    if (!(p.elastic.x1Mm < p.elastic.x2Mm)) fail(7, "x1 must be below x2");
    if (p.elastic.kmaxNPerMm < p.elastic.kNPerMm) fail(11, "Kmax must not be below K");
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
