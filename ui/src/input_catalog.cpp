#include "bushing/ui/input_catalog.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

namespace bushing::ui {

namespace {

const QString kCalibration = QStringLiteral("Calibration point");
const QString kFriction = QStringLiteral("Friction (kmax, original routines)");
const QString kElastic = QStringLiteral("Elastic curve");
const QString kViscous = QStringLiteral("Viscous network");
const QString kLinear = QStringLiteral("Linear bushing");
const QString kHydro = QStringLiteral("Hydro-bushing");

std::vector<InputSpec> makeCatalog() {
    // Slider ranges span the usual rubber-bushing values (thesis Table 6.1 and the
    // validity warnings in core); the spin boxes reach well beyond them.
    return {
        {.key = "calibration.frequency_hz",
         .group = kCalibration,
         .symbolHtml = "f<sub>cal</sub>",
         .symbolPlain = "f_cal",
         .description = "Calibration frequency: where K_dyn and phi_dyn are measured (above f_qs).",
         .unit = "Hz",
         .sliderMin = 1.0,
         .sliderMax = 100.0,
         .logSlider = true,
         .editMin = 0.01,
         .editMax = 10000.0,
         .decimals = 2,
         .unitKind = UnitKind::Frequency},
        {.key = "calibration.qs_frequency_hz",
         .group = kCalibration,
         .symbolHtml = "f<sub>qs</sub>",
         .symbolPlain = "f_qs",
         .description = "Quasi-static test frequency: where K_qs and phi_qs are measured.",
         .unit = "Hz",
         .sliderMin = 0.001,
         .sliderMax = 1.0,
         .logSlider = true,
         .editMin = 0.0001,
         .editMax = 1000.0,
         .decimals = 4,
         .unitKind = UnitKind::Frequency},
        {.key = "calibration.amplitude",
         .group = kCalibration,
         .symbolHtml = "x<sub>0</sub>",
         .symbolPlain = "x0",
         .description = "Calibration amplitude of both test points.",
         .unit = "mm",
         .sliderMin = 0.05,
         .sliderMax = 3.0,
         .logSlider = true,
         .editMin = 0.001,
         .editMax = 100.0,
         .decimals = 3,
         .unitKind = UnitKind::Length},
        {.key = "calibration.k_qs",
         .group = kCalibration,
         .symbolHtml = "K<sub>qs</sub>",
         .symbolPlain = "K_qs",
         .description = "Quasi-static dynamic stiffness |K*| at (f_qs, x0).",
         .unit = "N/mm",
         .sliderMin = 50.0,
         .sliderMax = 20000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e7,
         .decimals = 1,
         .unitKind = UnitKind::Stiffness},
        {.key = "calibration.phase_qs_deg",
         .group = kCalibration,
         .symbolHtml = "\u03c6<sub>qs</sub>",
         .symbolPlain = "phi_qs",
         .description = "Quasi-static loss angle at (f_qs, x0).",
         .unit = "deg",
         .sliderMin = 0.1,
         .sliderMax = 30.0,
         .logSlider = false,
         .editMin = 0.01,
         .editMax = 89.99,
         .decimals = 2,
         .unitKind = UnitKind::Angle},
        {.key = "calibration.k_dyn",
         .group = kCalibration,
         .symbolHtml = "K<sub>dyn</sub>",
         .symbolPlain = "K_dyn",
         .description = "Dynamic stiffness |K*| at (f_cal, x0); above K_qs.",
         .unit = "N/mm",
         .sliderMin = 50.0,
         .sliderMax = 20000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e7,
         .decimals = 1,
         .unitKind = UnitKind::Stiffness},
        {.key = "calibration.phase_dyn_deg",
         .group = kCalibration,
         .symbolHtml = "\u03c6<sub>dyn</sub>",
         .symbolPlain = "phi_dyn",
         .description = "Dynamic loss angle at (f_cal, x0); above phi_qs.",
         .unit = "deg",
         .sliderMin = 0.1,
         .sliderMax = 30.0,
         .logSlider = false,
         .editMin = 0.01,
         .editMax = 89.99,
         .decimals = 2,
         .unitKind = UnitKind::Angle},
        {.key = "calibration.ffmax",
         .group = kFriction,
         .symbolHtml = "F<sub>f,max</sub>",
         .symbolPlain = "Ffmax",
         .description = "Friction force limit of the Berg element.",
         .unit = "N",
         .sliderMin = 10.0,
         .sliderMax = 5000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e7,
         .decimals = 1,
         .unitKind = UnitKind::Force},
        {.key = "calibration.kmax_friction",
         .group = kFriction,
         .symbolHtml = "K<sub>max</sub>",
         .symbolPlain = "Kmax",
         .description = "Maximum tangent stiffness of the measured loop (kmax routine, eq 5.1).",
         .unit = "N/mm",
         .sliderMin = 50.0,
         .sliderMax = 20000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e7,
         .decimals = 1,
         .unitKind = UnitKind::Stiffness},
        {.key = "elastic.k",
         .group = kElastic,
         .symbolHtml = "K",
         .symbolPlain = "K",
         .description = "Linear elastic stiffness around zero deflection.",
         .unit = "N/mm",
         .sliderMin = 50.0,
         .sliderMax = 20000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e7,
         .decimals = 1,
         .unitKind = UnitKind::Stiffness},
        {.key = "elastic.x1",
         .group = kElastic,
         .symbolHtml = "x<sub>1</sub>",
         .symbolPlain = "x1",
         .description = "Onset of the first cubic hardening term.",
         .unit = "mm",
         .sliderMin = 0.0,
         .sliderMax = 10.0,
         .logSlider = false,
         .editMin = 0.0,
         .editMax = 1000.0,
         .decimals = 2,
         .unitKind = UnitKind::Length},
        {.key = "elastic.x2",
         .group = kElastic,
         .symbolHtml = "x<sub>2</sub>",
         .symbolPlain = "x2",
         .description = "Onset of the second cubic hardening term (above x1).",
         .unit = "mm",
         .sliderMin = 0.1,
         .sliderMax = 20.0,
         .logSlider = false,
         .editMin = 0.01,
         .editMax = 1000.0,
         .decimals = 2,
         .unitKind = UnitKind::Length},
        {.key = "elastic.c1",
         .group = kElastic,
         .symbolHtml = "c<sub>1</sub>",
         .symbolPlain = "c1",
         .description = "First cubic coefficient.",
         .unit = "N/mm\u00b3",
         .sliderMin = 0.0,
         .sliderMax = 1000.0,
         .logSlider = false,
         .editMin = 0.0,
         .editMax = 1e7,
         .decimals = 1,
         .unitKind = UnitKind::Cubic},
        {.key = "elastic.c2",
         .group = kElastic,
         .symbolHtml = "c<sub>2</sub>",
         .symbolPlain = "c2",
         .description = "Second cubic coefficient.",
         .unit = "N/mm\u00b3",
         .sliderMin = 0.0,
         .sliderMax = 2000.0,
         .logSlider = false,
         .editMin = 0.0,
         .editMax = 1e7,
         .decimals = 1,
         .unitKind = UnitKind::Cubic},
        {.key = "elastic.kmax",
         .group = kElastic,
         .symbolHtml = "K<sub>max,e</sub>",
         .symbolPlain = "elastic Kmax",
         .description = "Tangent stiffness cap of the elastic curve (at least K).",
         .unit = "N/mm",
         .sliderMin = 100.0,
         .sliderMax = 50000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e8,
         .decimals = 1,
         .unitKind = UnitKind::Stiffness},
        {.key = "viscous.branches",
         .group = kViscous,
         .symbolHtml = "N<sub>branch</sub>",
         .symbolPlain = "branches",
         .description = "Maxwell branches realising the viscous law (more: closer to the law, "
                        "slower in Adams).",
         .unit = {},
         .sliderMin = 4.0,
         .sliderMax = 40.0,
         .logSlider = false,
         .editMin = 4.0,
         .editMax = 40.0,
         .decimals = 0,
         .unitKind = UnitKind::None},
        // Linear bushing (core LinearInputs): k, and the damping as c or as a loss angle at
        // a frequency (designers think in loss angle).
        {.key = "linear.k",
         .group = kLinear,
         .symbolHtml = "k",
         .symbolPlain = "k",
         .description = "Stiffness of the linear bushing: the in-phase part of K*, the same at "
                        "every amplitude and frequency.",
         .unit = "N/mm",
         .sliderMin = 50.0,
         .sliderMax = 50000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e8,
         .decimals = 1,
         .type = core::BushingType::Linear,
         .unitKind = UnitKind::Stiffness},
        {.key = "linear.c",
         .group = kLinear,
         .symbolHtml = "c",
         .symbolPlain = "c",
         .description = "Damping coefficient: force per velocity. The loss angle it gives "
                        "grows with frequency (tan \u03b4 = 2\u03c0 f c / k).",
         .unit = "N\u00b7s/mm",
         .sliderMin = 0.0,
         .sliderMax = 20.0,
         .logSlider = false,
         .editMin = 0.0,
         .editMax = 1e6,
         .decimals = 4,
         .type = core::BushingType::Linear,
         .unitKind = UnitKind::Damping},
        {.key = "linear.loss_angle_deg",
         .group = kLinear,
         .symbolHtml = "\u03b4",
         .symbolPlain = "loss angle",
         .description = "Loss angle at the frequency below, as read off a test report; the "
                        "damping c = k tan \u03b4 / (2\u03c0 f) follows from it.",
         .unit = "deg",
         .sliderMin = 0.0,
         .sliderMax = 45.0,
         .logSlider = false,
         .editMin = 0.0,
         .editMax = 89.99,
         .decimals = 2,
         .type = core::BushingType::Linear,
         .unitKind = UnitKind::Angle},
        {.key = "linear.frequency_hz",
         .group = kLinear,
         .symbolHtml = "f<sub>\u03b4</sub>",
         .symbolPlain = "frequency",
         .description = "Frequency at which the loss angle holds (the calibration frequency "
                        "of the test).",
         .unit = "Hz",
         .sliderMin = 1.0,
         .sliderMax = 100.0,
         .logSlider = true,
         .editMin = 0.01,
         .editMax = 10000.0,
         .decimals = 2,
         .type = core::BushingType::Linear,
         .unitKind = UnitKind::Frequency},
        // Hydro-bushing (core HydroInputs): the main spring is linear with k_static.
        {.key = "hydro.k_static",
         .group = kHydro,
         .symbolHtml = "k<sub>static</sub>",
         .symbolPlain = "k_static",
         .description = "Static stiffness: the rubber main spring alone, what the bushing has "
                        "at low frequency where the fluid flows freely through the track.",
         .unit = "N/mm",
         .sliderMin = 50.0,
         .sliderMax = 20000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e8,
         .decimals = 1,
         .type = core::BushingType::Hydro,
         .unitKind = UnitKind::Stiffness},
        {.key = "hydro.peak_frequency_hz",
         .group = kHydro,
         .symbolHtml = "f<sub>peak</sub>",
         .symbolPlain = "peak frequency",
         .description = "Frequency of the loss-angle peak: the inertia-track resonance, "
                        "usually tuned to the wheel-hop or shake frequency (8-15 Hz).",
         .unit = "Hz",
         .sliderMin = 1.0,
         .sliderMax = 100.0,
         .logSlider = true,
         .editMin = 0.01,
         .editMax = 10000.0,
         .decimals = 2,
         .type = core::BushingType::Hydro,
         .unitKind = UnitKind::Frequency},
        {.key = "hydro.peak_loss_angle_deg",
         .group = kHydro,
         .symbolHtml = "\u03b4<sub>peak</sub>",
         .symbolPlain = "peak loss angle",
         .description = "The largest loss angle, reached at the peak frequency. A fully damped "
                        "track gives the least a stiffness ratio allows: below that it is out "
                        "of reach.",
         .unit = "deg",
         .sliderMin = 1.0,
         .sliderMax = 80.0,
         .logSlider = false,
         .editMin = 0.01,
         .editMax = 89.99,
         .decimals = 2,
         .type = core::BushingType::Hydro,
         .unitKind = UnitKind::Angle},
        {.key = "hydro.k_high",
         .group = kHydro,
         .symbolHtml = "k<sub>high</sub>",
         .symbolPlain = "k_high",
         .description = "High-frequency dynamic stiffness, well above the peak where the fluid "
                        "column is locked; above k_static.",
         .unit = "N/mm",
         .sliderMin = 50.0,
         .sliderMax = 50000.0,
         .logSlider = true,
         .editMin = 0.1,
         .editMax = 1e8,
         .decimals = 1,
         .type = core::BushingType::Hydro,
         .unitKind = UnitKind::Stiffness},
    };
}

// The field a key path names; nullptr for an unknown key (and the branch count).
template <typename Design>
auto* field(Design& d, std::string_view key) {
    using Double = std::conditional_t<std::is_const_v<Design>, const double, double>;
    struct Entry {
        const char* key;
        Double* value;
    };
    const Entry entries[] = {
        {"calibration.frequency_hz", &d.calibration.frequencyHz},
        {"calibration.qs_frequency_hz", &d.calibration.qsFrequencyHz},
        {"calibration.amplitude", &d.calibration.amplitudeMm},
        {"calibration.k_qs", &d.calibration.kQsNPerMm},
        {"calibration.phase_qs_deg", &d.calibration.phaseQsDeg},
        {"calibration.k_dyn", &d.calibration.kDynNPerMm},
        {"calibration.phase_dyn_deg", &d.calibration.phaseDynDeg},
        {"calibration.ffmax", &d.calibration.ffmaxN},
        {"calibration.kmax_friction", &d.calibration.kmaxFrictionNPerMm},
        {"elastic.k", &d.elastic.kNPerMm},
        {"elastic.x1", &d.elastic.x1Mm},
        {"elastic.x2", &d.elastic.x2Mm},
        {"elastic.c1", &d.elastic.c1NPerMm3},
        {"elastic.c2", &d.elastic.c2NPerMm3},
        {"elastic.kmax", &d.elastic.kmaxNPerMm},
        {"linear.k", &d.linear.kNPerMm},
        {"linear.c", &d.linear.cNsPerMm},
        {"linear.loss_angle_deg", &d.linear.lossAngleDeg},
        {"linear.frequency_hz", &d.linear.frequencyHz},
        {"hydro.k_static", &d.hydro.kStaticNPerMm},
        {"hydro.peak_frequency_hz", &d.hydro.peakFrequencyHz},
        {"hydro.peak_loss_angle_deg", &d.hydro.peakLossAngleDeg},
        {"hydro.k_high", &d.hydro.kHighNPerMm},
    };
    for (const Entry& e : entries)
        if (key == e.key) return e.value;
    return static_cast<Double*>(nullptr);
}

const char* kBranches = "viscous.branches";

}  // namespace

const std::vector<InputSpec>& inputCatalog() {
    static const std::vector<InputSpec> catalog = makeCatalog();
    return catalog;
}

const InputSpec* findInput(std::string_view key) {
    for (const InputSpec& s : inputCatalog())
        if (s.key == key) return &s;
    return nullptr;
}

double inputValue(const core::DirectionDesign& d, std::string_view key) {
    if (key == kBranches) return d.viscousBranches;
    if (const double* v = field(d, key)) return *v;
    return std::numeric_limits<double>::quiet_NaN();
}

void setInputValue(core::DirectionDesign& d, std::string_view key, double value) {
    if (key == kBranches) {
        // A non-finite count cannot be rounded: keep the current one.
        if (std::isfinite(value) && std::abs(value) < 1e9)
            d.viscousBranches = static_cast<int>(std::lround(value));
        return;
    }
    if (double* v = field(d, key)) *v = value;
}

bool routineUses(core::Routine r, std::string_view key) {
    if (key == kBranches) return true;
    for (const std::string& k : core::routineInputs(r))
        if (k == key) return true;
    return false;
}

bool inputUsed(const core::DirectionDesign& d, std::string_view key) {
    const InputSpec* spec = findInput(key);
    if (!spec || spec->type != d.type) return false;
    switch (d.type) {
        case core::BushingType::Rubber:
            return routineUses(d.routine, key);
        case core::BushingType::Linear:
            if (key == "linear.c") return !d.linear.byLossAngle;
            if (key == "linear.loss_angle_deg" || key == "linear.frequency_hz")
                return d.linear.byLossAngle;
            return true;
        case core::BushingType::Hydro:
            return true;
    }
    return false;
}

QString unitText(UnitKind kind, bool rotational) {
    switch (kind) {
        case UnitKind::None:
            return {};
        case UnitKind::Frequency:
            return QStringLiteral("Hz");
        case UnitKind::Angle:
            return QStringLiteral("deg");
        case UnitKind::Length:
            return rotational ? QStringLiteral("deg") : QStringLiteral("mm");
        case UnitKind::Force:
            return rotational ? QStringLiteral("N\u00b7mm") : QStringLiteral("N");
        case UnitKind::Stiffness:
            return rotational ? QStringLiteral("N\u00b7mm/deg") : QStringLiteral("N/mm");
        case UnitKind::Cubic:
            return rotational ? QStringLiteral("N\u00b7mm/deg\u00b3")
                              : QStringLiteral("N/mm\u00b3");
        case UnitKind::Damping:
            return rotational ? QStringLiteral("N\u00b7mm\u00b7s/deg")
                              : QStringLiteral("N\u00b7s/mm");
    }
    return {};
}

QString inputUnit(const InputSpec& spec, bool rotational) {
    return spec.unitKind == UnitKind::None ? spec.unit : unitText(spec.unitKind, rotational);
}

QString bushingTypeTitle(core::BushingType t) {
    switch (t) {
        case core::BushingType::Rubber:
            return QStringLiteral("rubber");
        case core::BushingType::Linear:
            return QStringLiteral("linear");
        case core::BushingType::Hydro:
            return QStringLiteral("hydro");
    }
    return {};
}

QString routineTitle(core::Routine r) {
    switch (r) {
        case core::Routine::Exact:
            return QStringLiteral("Exact (recommended)");
        case core::Routine::QsPhase:
            return QStringLiteral("QS phase (thesis \u00a75.2)");
        case core::Routine::Kmax:
            return QStringLiteral("Kmax (thesis \u00a75.1)");
        case core::Routine::Original:
            return QStringLiteral("Original (RADBUS)");
        case core::Routine::VariableFrequency:
            return QStringLiteral("Variable frequency (thesis ch. 7)");
        case core::Routine::FractionalKelvinVoigt:
            return QStringLiteral("Fractional Kelvin–Voigt (§4.2)");
    }
    return {};
}

QString routineDescription(core::Routine r) {
    switch (r) {
        case core::Routine::Exact:
            return QStringLiteral(
                "The loops reproduce all four calibration numbers "
                "K_qs, \u03c6_qs, K_dyn and \u03c6_dyn.");
        case core::Routine::QsPhase:
            return QStringLiteral(
                "Friction from K_qs and \u03c6_qs (eqs 5.2, 5.3), viscous "
                "element from the dynamic point.");
        case core::Routine::Kmax:
            return QStringLiteral(
                "Friction from Ffmax and the loop's maximum tangent "
                "stiffness Kmax (eq 5.1); K_qs and \u03c6_qs are not used.");
        case core::Routine::Original:
            return QStringLiteral(
                "The original routine: the friction energy follows "
                "\u03c6_dyn, so dynamic inputs move the friction.");
        case core::Routine::VariableFrequency:
            return QStringLiteral(
                "One viscous branch that follows the excitation frequency "
                "estimated on line; exact at every steady frequency.");
        case core::Routine::FractionalKelvinVoigt:
            return QStringLiteral(
                "Elastic + friction + spring-pot b\u00b7D^\u03b1 through both "
                "calibration points (Gr\u00fcnwald\u2013Letnikov in time).");
    }
    return {};
}

}  // namespace bushing::ui
