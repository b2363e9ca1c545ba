#include "bushing/core/design/inputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bushing::core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The ranges the inputs share.
constexpr InputRange kPositive{0.0, kInf, false, false, false};
constexpr InputRange kNonNegative{0.0, kInf, true, false, false};
constexpr InputRange kPhase{0.0, 90.0, false, false, false};     // a loss angle of rubber
constexpr InputRange kLossAngle{0.0, 90.0, true, false, false};  // 0 allowed (no damping)
constexpr InputRange kBranches{2.0, 40.0, true, true, true};     // Maxwell branches
constexpr InputRange kHydroPeakAngle{0.0, 85.0, false, false, false};
constexpr InputRange kHydroPeakFrequency{0.01, 10000.0, true, true, false};

const char* kCalibration = "Calibration point";
const char* kFriction = "Friction (kmax, original routines)";
const char* kElastic = "Elastic curve";
const char* kViscous = "Viscous network";
const char* kLinear = "Linear bushing";
const char* kHydro = "Hydro-bushing";

// get/set of a double field of DirectionDesign.
#define BUSHING_FIELD(path) .field = [](DirectionDesign& d) -> double* { return &d.path; }

// Slider spans cover the values of rubber bushings (thesis Table 6.1); the spin boxes reach
// well beyond them. The usual* columns are where validate() warns.
const InputDef kInputs[] = {
    {.key = "calibration.frequency_hz",
     .type = BushingType::Rubber,
     .unit = UnitKind::Frequency,
     .range = kPositive,
     BUSHING_FIELD(calibration.frequencyHz),
     .symbol = "f_cal",
     .symbolHtml = "f<sub>cal</sub>",
     .name = "calibration frequency",
     .description = "Calibration frequency: where K_dyn and phi_dyn are measured (above f_qs).",
     .group = kCalibration,
     .typicalMin = 1.0,
     .typicalMax = 100.0,
     .logScale = true,
     .editMin = 0.01,
     .editMax = 10000.0,
     .decimals = 2,
     .usualMin = 5.0,
     .usualMax = 30.0,
     .usualNote = "suspension work calibrates near 15 Hz"},
    {.key = "calibration.qs_frequency_hz",
     .type = BushingType::Rubber,
     .unit = UnitKind::Frequency,
     .range = kPositive,
     BUSHING_FIELD(calibration.qsFrequencyHz),
     .symbol = "f_qs",
     .symbolHtml = "f<sub>qs</sub>",
     .name = "quasi-static frequency",
     .description = "Quasi-static test frequency: where K_qs and phi_qs are measured.",
     .group = kCalibration,
     .typicalMin = 0.001,
     .typicalMax = 1.0,
     .logScale = true,
     .editMin = 0.0001,
     .editMax = 1000.0,
     .decimals = 4},
    {.key = "calibration.amplitude",
     .type = BushingType::Rubber,
     .unit = UnitKind::Length,
     .range = kPositive,
     BUSHING_FIELD(calibration.amplitudeMm),
     .symbol = "x0",
     .symbolHtml = "x<sub>0</sub>",
     .name = "calibration amplitude",
     .description = "Calibration amplitude of both test points.",
     .group = kCalibration,
     .typicalMin = 0.05,
     .typicalMax = 3.0,
     .logScale = true,
     .editMin = 0.001,
     .editMax = 100.0,
     .decimals = 3,
     .usualMin = 0.05,
     .usualMax = 3.0,
     .usualNote = "0.5 mm is typical"},
    {.key = "calibration.k_qs",
     .type = BushingType::Rubber,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(calibration.kQsNPerMm),
     .symbol = "K_qs",
     .symbolHtml = "K<sub>qs</sub>",
     .name = "quasi-static stiffness",
     .description = "Quasi-static dynamic stiffness |K*| at (f_qs, x0).",
     .group = kCalibration,
     .typicalMin = 50.0,
     .typicalMax = 20000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e7,
     .decimals = 1},
    {.key = "calibration.phase_qs_deg",
     .type = BushingType::Rubber,
     .unit = UnitKind::Angle,
     .range = kPhase,
     BUSHING_FIELD(calibration.phaseQsDeg),
     .symbol = "phi_qs",
     .symbolHtml = "\u03c6<sub>qs</sub>",
     .name = "quasi-static phase",
     .description = "Quasi-static loss angle at (f_qs, x0).",
     .group = kCalibration,
     .typicalMin = 0.1,
     .typicalMax = 30.0,
     .editMin = 0.01,
     .editMax = 89.99,
     .decimals = 2,
     .usualMax = 30.0,
     .usualNote = "of rubber bushings"},
    {.key = "calibration.k_dyn",
     .type = BushingType::Rubber,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(calibration.kDynNPerMm),
     .symbol = "K_dyn",
     .symbolHtml = "K<sub>dyn</sub>",
     .name = "dynamic stiffness",
     .description = "Dynamic stiffness |K*| at (f_cal, x0); above K_qs.",
     .group = kCalibration,
     .typicalMin = 50.0,
     .typicalMax = 20000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e7,
     .decimals = 1},
    {.key = "calibration.phase_dyn_deg",
     .type = BushingType::Rubber,
     .unit = UnitKind::Angle,
     .range = kPhase,
     BUSHING_FIELD(calibration.phaseDynDeg),
     .symbol = "phi_dyn",
     .symbolHtml = "\u03c6<sub>dyn</sub>",
     .name = "dynamic phase",
     .description = "Dynamic loss angle at (f_cal, x0); above phi_qs.",
     .group = kCalibration,
     .typicalMin = 0.1,
     .typicalMax = 30.0,
     .editMin = 0.01,
     .editMax = 89.99,
     .decimals = 2,
     .usualMax = 30.0,
     .usualNote = "of rubber bushings; a hydro-bushing peak is modelled separately"},
    {.key = "calibration.ffmax",
     .type = BushingType::Rubber,
     .unit = UnitKind::Force,
     .range = kPositive,
     BUSHING_FIELD(calibration.ffmaxN),
     .symbol = "Ffmax",
     .symbolHtml = "F<sub>f,max</sub>",
     .name = "maximum friction force",
     .description = "Friction force limit of the Berg element.",
     .group = kFriction,
     .typicalMin = 10.0,
     .typicalMax = 5000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e7,
     .decimals = 1},
    {.key = "calibration.kmax_friction",
     .type = BushingType::Rubber,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(calibration.kmaxFrictionNPerMm),
     .symbol = "Kmax",
     .symbolHtml = "K<sub>max</sub>",
     .name = "friction loop's maximum tangent stiffness",
     .description = "Maximum tangent stiffness of the measured loop (kmax routine, eq 5.1).",
     .group = kFriction,
     .typicalMin = 50.0,
     .typicalMax = 20000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e7,
     .decimals = 1},
    {.key = "elastic.k",
     .type = BushingType::Rubber,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(elastic.kNPerMm),
     .symbol = "K",
     .symbolHtml = "K",
     .name = "elastic stiffness",
     .description = "Linear elastic stiffness around zero deflection.",
     .group = kElastic,
     .typicalMin = 50.0,
     .typicalMax = 20000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e7,
     .decimals = 1},
    {.key = "elastic.x1",
     .type = BushingType::Rubber,
     .unit = UnitKind::Length,
     .range = kNonNegative,
     BUSHING_FIELD(elastic.x1Mm),
     .symbol = "x1",
     .symbolHtml = "x<sub>1</sub>",
     .name = "elastic hardening onset",
     .description = "Onset of the first cubic hardening term.",
     .group = kElastic,
     .typicalMin = 0.0,
     .typicalMax = 10.0,
     .editMin = 0.0,
     .editMax = 1000.0,
     .decimals = 2},
    {.key = "elastic.x2",
     .type = BushingType::Rubber,
     .unit = UnitKind::Length,
     .range = kPositive,
     BUSHING_FIELD(elastic.x2Mm),
     .symbol = "x2",
     .symbolHtml = "x<sub>2</sub>",
     .name = "second elastic hardening onset",
     .description = "Onset of the second cubic hardening term (above x1).",
     .group = kElastic,
     .typicalMin = 0.1,
     .typicalMax = 20.0,
     .editMin = 0.01,
     .editMax = 1000.0,
     .decimals = 2},
    {.key = "elastic.c1",
     .type = BushingType::Rubber,
     .unit = UnitKind::Cubic,
     .range = kNonNegative,
     BUSHING_FIELD(elastic.c1NPerMm3),
     .symbol = "c1",
     .symbolHtml = "c<sub>1</sub>",
     .name = "first cubic coefficient",
     .description = "First cubic coefficient.",
     .group = kElastic,
     .typicalMin = 0.0,
     .typicalMax = 1000.0,
     .editMin = 0.0,
     .editMax = 1e7,
     .decimals = 1},
    {.key = "elastic.c2",
     .type = BushingType::Rubber,
     .unit = UnitKind::Cubic,
     .range = kNonNegative,
     BUSHING_FIELD(elastic.c2NPerMm3),
     .symbol = "c2",
     .symbolHtml = "c<sub>2</sub>",
     .name = "second cubic coefficient",
     .description = "Second cubic coefficient.",
     .group = kElastic,
     .typicalMin = 0.0,
     .typicalMax = 2000.0,
     .editMin = 0.0,
     .editMax = 1e7,
     .decimals = 1},
    {.key = "elastic.kmax",
     .type = BushingType::Rubber,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(elastic.kmaxNPerMm),
     .symbol = "elastic Kmax",
     .symbolHtml = "K<sub>max,e</sub>",
     .name = "tangent stiffness cap",
     .description = "Tangent stiffness cap of the elastic curve (at least K).",
     .group = kElastic,
     .typicalMin = 100.0,
     .typicalMax = 50000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e8,
     .decimals = 1},
    {.key = "elastic.x1_neg",
     .type = BushingType::Rubber,
     .unit = UnitKind::Length,
     .range = kNonNegative,
     BUSHING_FIELD(elastic.x1NegMm),
     .symbol = "x1_neg",
     .symbolHtml = "x<sub>1,neg</sub>",
     .name = "negative-side hardening onset",
     .description = "Onset of the first cubic hardening term on the negative side (read on |x|).",
     .group = kElastic,
     .typicalMin = 0.0,
     .typicalMax = 10.0,
     .editMin = 0.0,
     .editMax = 1000.0,
     .decimals = 2},
    {.key = "elastic.x2_neg",
     .type = BushingType::Rubber,
     .unit = UnitKind::Length,
     .range = kPositive,
     BUSHING_FIELD(elastic.x2NegMm),
     .symbol = "x2_neg",
     .symbolHtml = "x<sub>2,neg</sub>",
     .name = "negative-side second hardening onset",
     .description =
         "Onset of the second cubic term on the negative side (above x1_neg, read on |x|).",
     .group = kElastic,
     .typicalMin = 0.1,
     .typicalMax = 20.0,
     .editMin = 0.01,
     .editMax = 1000.0,
     .decimals = 2},
    {.key = "elastic.c1_neg",
     .type = BushingType::Rubber,
     .unit = UnitKind::Cubic,
     .range = kNonNegative,
     BUSHING_FIELD(elastic.c1NegNPerMm3),
     .symbol = "c1_neg",
     .symbolHtml = "c<sub>1,neg</sub>",
     .name = "negative-side first cubic coefficient",
     .description = "First cubic coefficient of the negative side.",
     .group = kElastic,
     .typicalMin = 0.0,
     .typicalMax = 1000.0,
     .editMin = 0.0,
     .editMax = 10000000.0,
     .decimals = 1},
    {.key = "elastic.c2_neg",
     .type = BushingType::Rubber,
     .unit = UnitKind::Cubic,
     .range = kNonNegative,
     BUSHING_FIELD(elastic.c2NegNPerMm3),
     .symbol = "c2_neg",
     .symbolHtml = "c<sub>2,neg</sub>",
     .name = "negative-side second cubic coefficient",
     .description = "Second cubic coefficient of the negative side.",
     .group = kElastic,
     .typicalMin = 0.0,
     .typicalMax = 2000.0,
     .editMin = 0.0,
     .editMax = 10000000.0,
     .decimals = 1},
    {.key = "elastic.kmax_neg",
     .type = BushingType::Rubber,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(elastic.kmaxNegNPerMm),
     .symbol = "elastic Kmax_neg",
     .symbolHtml = "K<sub>max,e,neg</sub>",
     .name = "negative-side tangent stiffness cap",
     .description = "Tangent stiffness cap of the negative side (at least K).",
     .group = kElastic,
     .typicalMin = 100.0,
     .typicalMax = 50000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 100000000.0,
     .decimals = 1},
    {.key = "elastic.scale_pos",
     .type = BushingType::Rubber,
     .unit = UnitKind::None,
     .range = kPositive,
     BUSHING_FIELD(elastic.scalePos),
     .symbol = "s_pos",
     .symbolHtml = "s<sub>pos</sub>",
     .name = "positive-side table scale",
     .description = "Scales the table's forces for x > 0 about its force at zero deflection.",
     .group = kElastic,
     .typicalMin = 0.5,
     .typicalMax = 2.0,
     .logScale = true,
     .editMin = 0.01,
     .editMax = 100.0,
     .decimals = 3},
    {.key = "elastic.scale_neg",
     .type = BushingType::Rubber,
     .unit = UnitKind::None,
     .range = kPositive,
     BUSHING_FIELD(elastic.scaleNeg),
     .symbol = "s_neg",
     .symbolHtml = "s<sub>neg</sub>",
     .name = "negative-side table scale",
     .description = "Scales the table's forces for x < 0 about its force at zero deflection.",
     .group = kElastic,
     .typicalMin = 0.5,
     .typicalMax = 2.0,
     .logScale = true,
     .editMin = 0.01,
     .editMax = 100.0,
     .decimals = 3},
    {.key = "viscous.branches",
     .type = BushingType::Rubber,
     .unit = UnitKind::None,
     .range = kBranches,
     .count = &DirectionDesign::viscousBranches,
     .symbol = "branches",
     .symbolHtml = "N<sub>branch</sub>",
     .name = "Maxwell branch count",
     .description = "Maxwell branches realising the viscous law (more: closer to the law, "
                    "slower in Adams).",
     .group = kViscous,
     .typicalMin = 4.0,
     .typicalMax = 40.0,
     .editMin = 2.0,
     .editMax = 40.0,
     .decimals = 0,
     .rangeReason = "below 2 the network cannot follow a power law over the band; above 40 "
                    "it costs more in Adams than it gains"},
    // Linear bushing: k, and the damping as c or as a loss angle at a frequency
    // (designers think in loss angle).
    {.key = "linear.k",
     .type = BushingType::Linear,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(linear.kNPerMm),
     .symbol = "k",
     .symbolHtml = "k",
     .name = "stiffness",
     .description = "Stiffness of the linear bushing: the in-phase part of K*, the same at "
                    "every amplitude and frequency.",
     .group = kLinear,
     .typicalMin = 50.0,
     .typicalMax = 50000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e8,
     .decimals = 1},
    {.key = "linear.c",
     .type = BushingType::Linear,
     .unit = UnitKind::Damping,
     .range = kNonNegative,
     BUSHING_FIELD(linear.cNsPerMm),
     .symbol = "c",
     .symbolHtml = "c",
     .name = "damping",
     .description = "Damping coefficient: force per velocity. The loss angle it gives "
                    "grows with frequency (tan \u03b4 = 2\u03c0 f c / k).",
     .group = kLinear,
     .typicalMin = 0.0,
     .typicalMax = 20.0,
     .editMin = 0.0,
     .editMax = 1e6,
     .decimals = 4},
    {.key = "linear.loss_angle_deg",
     .type = BushingType::Linear,
     .unit = UnitKind::Angle,
     .range = kLossAngle,
     BUSHING_FIELD(linear.lossAngleDeg),
     .symbol = "loss angle",
     .symbolHtml = "\u03b4",
     .name = "linear bushing's",
     .description = "Loss angle at the frequency below, as read off a test report; the "
                    "damping c = k tan \u03b4 / (2\u03c0 f) follows from it.",
     .group = kLinear,
     .typicalMin = 0.0,
     .typicalMax = 45.0,
     .editMin = 0.0,
     .editMax = 89.99,
     .decimals = 2,
     .usualMax = 45.0,
     .usualNote = "of bushings"},
    {.key = "linear.frequency_hz",
     .type = BushingType::Linear,
     .unit = UnitKind::Frequency,
     .range = kPositive,
     BUSHING_FIELD(linear.frequencyHz),
     .symbol = "frequency",
     .symbolHtml = "f<sub>\u03b4</sub>",
     .name = "the loss angle's",
     .description = "Frequency at which the loss angle holds (the calibration frequency "
                    "of the test).",
     .group = kLinear,
     .typicalMin = 1.0,
     .typicalMax = 100.0,
     .logScale = true,
     .editMin = 0.01,
     .editMax = 10000.0,
     .decimals = 2},
    // Hydro-bushing: the main spring is linear with k_static.
    {.key = "hydro.k_static",
     .type = BushingType::Hydro,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(hydro.kStaticNPerMm),
     .symbol = "k_static",
     .symbolHtml = "k<sub>static</sub>",
     .name = "static stiffness",
     .description = "Static stiffness: the rubber main spring alone, what the bushing has "
                    "at low frequency where the fluid flows freely through the track.",
     .group = kHydro,
     .typicalMin = 50.0,
     .typicalMax = 20000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e8,
     .decimals = 1},
    {.key = "hydro.peak_frequency_hz",
     .type = BushingType::Hydro,
     .unit = UnitKind::Frequency,
     .range = kHydroPeakFrequency,
     BUSHING_FIELD(hydro.peakFrequencyHz),
     .symbol = "peak frequency",
     .symbolHtml = "f<sub>peak</sub>",
     .name = "loss-angle",
     .description = "Frequency of the loss-angle peak: the inertia-track resonance, "
                    "usually tuned to the wheel-hop or shake frequency (8-15 Hz).",
     .group = kHydro,
     .typicalMin = 1.0,
     .typicalMax = 100.0,
     .logScale = true,
     .editMin = 0.01,
     .editMax = 10000.0,
     .decimals = 2,
     .rangeReason = "beyond it the fluid branch's mass and damping do not stay representable "
                    "(hydro-bushings are tuned to 2-50 Hz)",
     .usualMin = 2.0,
     .usualMax = 50.0,
     .usualNote = "of hydro-bushings"},
    {.key = "hydro.peak_loss_angle_deg",
     .type = BushingType::Hydro,
     .unit = UnitKind::Angle,
     .range = kHydroPeakAngle,
     BUSHING_FIELD(hydro.peakLossAngleDeg),
     .symbol = "peak loss angle",
     .symbolHtml = "\u03b4<sub>peak</sub>",
     .name = "hydro-bushing's",
     .description = "The largest loss angle, reached at the peak frequency. A fully damped "
                    "track gives the least a stiffness ratio allows: below that it is out "
                    "of reach.",
     .group = kHydro,
     .typicalMin = 1.0,
     .typicalMax = 80.0,
     .editMin = 0.01,
     .editMax = 84.99,
     .decimals = 2,
     .rangeReason = "a peak near 90 deg needs a stiffness ratio k_high/k_static beyond any "
                    "hydro-bushing"},
    {.key = "hydro.k_high",
     .type = BushingType::Hydro,
     .unit = UnitKind::Stiffness,
     .range = kPositive,
     BUSHING_FIELD(hydro.kHighNPerMm),
     .symbol = "k_high",
     .symbolHtml = "k<sub>high</sub>",
     .name = "high-frequency stiffness",
     .description = "High-frequency dynamic stiffness, well above the peak where the fluid "
                    "column is locked; above k_static.",
     .group = kHydro,
     .typicalMin = 50.0,
     .typicalMax = 50000.0,
     .logScale = true,
     .editMin = 0.1,
     .editMax = 1e8,
     .decimals = 1},
};

#undef BUSHING_FIELD

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

bool InputRange::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (integer && v != std::round(v)) return false;
    const bool aboveMin = minIncluded ? v >= min : v > min;
    const bool belowMax = maxIncluded ? v <= max : v < max;
    return aboveMin && belowMax;
}

std::string InputRange::describe(const std::string& unit) const {
    const std::string u = unit.empty() ? "" : " " + unit;
    if (integer) return "be a whole number from " + num(min) + " to " + num(max);
    if (std::isinf(max)) {
        if (min == 0.0) return minIncluded ? "not be negative" : "be positive";
        return std::string("be ") + (minIncluded ? "at least " : "above ") + num(min) + u;
    }
    if (minIncluded == maxIncluded)
        return "lie between " + num(min) + " and " + num(max) + u +
               (minIncluded ? " (both included)" : "");
    return "lie between " + num(min) + (minIncluded ? " (included)" : "") + " and " + num(max) +
           (maxIncluded ? " (included)" : "") + u;
}

std::string_view InputDef::block() const {
    return key.substr(0, key.find('.'));
}

std::string_view InputDef::fileName() const {
    return key.substr(key.find('.') + 1);
}

std::string InputDef::label() const {
    return std::string(name) + " " + std::string(symbol);
}

double InputDef::defaultValue() const {
    return get(DirectionDesign{});
}

double InputDef::get(const DirectionDesign& d) const {
    if (count) return d.*count;
    // reads only: the accessor takes a mutable design so that one accessor serves both
    return *field(const_cast<DirectionDesign&>(d));
}

void InputDef::set(DirectionDesign& d, double v) const {
    if (!count) {
        *field(d) = v;
        return;
    }
    if (std::isfinite(v) && std::abs(v) < 1e9) d.*count = static_cast<int>(std::lround(v));
}

double* designInput(DirectionDesign& d, std::string_view key) {
    const InputDef* in = findInput(key);
    return in && in->field ? in->field(d) : nullptr;
}

std::span<const InputDef> designInputs() {
    return kInputs;
}

const InputDef* findInput(std::string_view key) {
    for (const InputDef& i : kInputs)
        if (i.key == key) return &i;
    return nullptr;
}

namespace {
constexpr std::array<std::string_view, 3> kTestConditions = {
    "calibration.frequency_hz", "calibration.qs_frequency_hz", "calibration.amplitude"};
}  // namespace

bool isTestCondition(std::string_view key) {
    return std::find(kTestConditions.begin(), kTestConditions.end(), key) != kTestConditions.end();
}

std::vector<std::string> routineInputs(Routine r) {
    std::vector<std::string> v(kTestConditions.begin(), kTestConditions.end());
    switch (r) {
        case Routine::Exact:
        case Routine::QsPhase:
        case Routine::VariableFrequency:
        case Routine::FractionalKelvinVoigt:
            v.insert(v.end(), {"calibration.k_qs", "calibration.phase_qs_deg", "calibration.k_dyn",
                               "calibration.phase_dyn_deg"});
            break;
        case Routine::Kmax:
            v.insert(v.end(), {"calibration.k_dyn", "calibration.phase_dyn_deg",
                               "calibration.ffmax", "calibration.kmax_friction"});
            break;
        case Routine::Original:
            v.insert(v.end(), {"calibration.k_qs", "calibration.k_dyn", "calibration.phase_dyn_deg",
                               "calibration.ffmax"});
            break;
    }
    for (const InputDef& i : kInputs)
        if (i.block() == "elastic") v.emplace_back(i.key);
    return v;
}

bool elasticKindReads(ElasticKind kind, std::string_view key) {
    const bool scale = key.starts_with("elastic.scale_");
    const bool negativeSide = !scale && key.ends_with("_neg");
    switch (kind) {
        case ElasticKind::Polynomial:
            return !negativeSide && !scale;
        case ElasticKind::PolynomialAsymmetric:
            return !scale;
        case ElasticKind::Table:
            return scale;
    }
    return false;
}

bool inputUsed(const DirectionDesign& d, std::string_view key) {
    const InputDef* def = findInput(key);
    return def && inputUsed(d, *def);
}

bool inputUsed(const DirectionDesign& d, const InputDef& in) {
    if (in.type != d.type) return false;
    const std::string_view key = in.key;
    switch (d.type) {
        case BushingType::Rubber: {
            if (in.block() == "viscous") return true;
            if (in.block() == "elastic") return elasticKindReads(d.elastic.kind, key);
            // built once: validate() asks for every input on every call
            static const std::vector<std::vector<std::string>> byRoutine = [] {
                std::vector<std::vector<std::string>> v(allRoutines().size());
                for (Routine r : allRoutines())
                    v.at(static_cast<std::size_t>(r)) = routineInputs(r);
                return v;
            }();
            const auto& keys = byRoutine.at(static_cast<std::size_t>(d.routine));
            return std::find(keys.begin(), keys.end(), key) != keys.end();
        }
        case BushingType::Linear:
            if (key == "linear.c") return !d.linear.byLossAngle;
            if (key == "linear.loss_angle_deg" || key == "linear.frequency_hz")
                return d.linear.byLossAngle;
            return true;
        case BushingType::Hydro:
            return true;
    }
    return false;
}

}  // namespace bushing::core

namespace bushing::core {

std::vector<const InputDef*> assumedInputs(const DirectionDesign& d) {
    std::vector<const InputDef*> out;
    for (const InputDef& in : designInputs())
        if (inputUsed(d, in) && d.originOf(std::string(in.key)) == InputOrigin::Assumed)
            out.push_back(&in);
    return out;
}

std::string assumedInputsText(const DirectionDesign& d, bool rotational) {
    const std::vector<const InputDef*> assumed = assumedInputs(d);
    if (assumed.empty()) return "";
    std::string values, notes;
    for (const InputDef* in : assumed) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.5g", in->get(d));
        const std::string unit = unitLabel(in->unit, rotational);
        values += (values.empty() ? "" : ", ") + std::string(in->symbol) + " = " + buf +
                  (unit.empty() ? "" : " " + unit);
        const InputProvenance* p = d.provenanceOf(std::string(in->key));
        if (p && !p->note.empty() && notes.find(p->note) == std::string::npos)
            notes += (notes.empty() ? "" : "; ") + p->note;
    }
    return "assumed, not informed by the measured data: " + values +
           (notes.empty() ? "" : " (" + notes + ")");
}

}  // namespace bushing::core
