#include "bushing/ui/input_catalog.hpp"

#include <QRegularExpression>
#include <cmath>
#include <limits>

namespace bushing::ui {

namespace {

QString text(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// "\u03c6<sub>dyn</sub>" -> "\u03c6_dyn"; symbols all ASCII keep core's spelling ("Ffmax",
// not "F_f,max"), as the messages write them.
QString symbolText(const core::InputDef& in) {
    QString t = text(in.symbolHtml);
    t.replace(QStringLiteral("<sub>"), QStringLiteral("_")).remove(QStringLiteral("</sub>"));
    for (QChar c : t)
        if (c.unicode() > 0x7f) return t;
    return text(in.symbol);
}

// The designer's view of core::designInputs(): every row, in table order.
std::vector<InputSpec> makeCatalog() {
    std::vector<InputSpec> out;
    for (const core::InputDef& in : core::designInputs())
        out.push_back({.key = std::string(in.key),
                       .group = text(in.group),
                       .symbolHtml = text(in.symbolHtml),
                       .symbolPlain = text(in.symbol),
                       .symbolText = symbolText(in),
                       .description = text(in.description),
                       .unit = unitText(in.unit, false),
                       .sliderMin = in.typicalMin,
                       .sliderMax = in.typicalMax,
                       .logSlider = in.logScale,
                       .editMin = in.editMin,
                       .editMax = in.editMax,
                       .decimals = in.decimals,
                       .type = in.type,
                       .unitKind = in.unit});
    return out;
}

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

QString panelNotation(std::string_view coreText) {
    QString out = text(coreText);
    for (const InputSpec& s : inputCatalog()) {
        // identifiers only ("phi_dyn"), not words a message uses ("frequency", "loss angle")
        if (s.symbolText == s.symbolPlain || !s.symbolPlain.contains(QLatin1Char('_'))) continue;
        const QRegularExpression word(
            QStringLiteral("\\b%1\\b").arg(QRegularExpression::escape(s.symbolPlain)));
        out.replace(word, s.symbolText);
    }
    return out;
}

QString inputSymbol(std::string_view key) {
    const std::string_view prefix = "directions.";
    std::string_view k = key;
    QString direction;
    if (k.substr(0, prefix.size()) == prefix) {
        const auto dot = k.find('.', prefix.size());
        if (dot != std::string_view::npos) {
            direction = text(k.substr(prefix.size(), dot - prefix.size())) + QLatin1Char(' ');
            k = k.substr(dot + 1);
        }
    }
    const InputSpec* spec = findInput(k);
    return spec ? direction + spec->symbolText : text(key);
}

double inputValue(const core::DirectionDesign& d, std::string_view key) {
    const core::InputDef* in = core::findInput(key);
    return in ? in->get(d) : std::numeric_limits<double>::quiet_NaN();
}

void setInputValue(core::DirectionDesign& d, std::string_view key, double value) {
    if (const core::InputDef* in = core::findInput(key)) in->set(d, value);
}

bool routineUses(core::Routine r, std::string_view key) {
    core::DirectionDesign d;
    d.routine = r;
    return core::inputUsed(d, key);
}

QString unitText(core::UnitKind kind, bool rotational) {
    return QString::fromStdString(core::unitLabel(kind, rotational, core::UnitText::Unicode));
}

QString inputUnit(const InputSpec& spec, bool rotational) {
    return unitText(spec.unitKind, rotational);
}

QString bushingTypeTitle(core::BushingType t) {
    return text(core::bushingTypeName(t));
}

QString directionTitle(core::Direction d) {
    return QString::fromLatin1(core::directionName(d));
}

QString elasticKindTitle(core::ElasticKind k) {
    switch (k) {
        case core::ElasticKind::Polynomial:
            return QStringLiteral("polynomial (symmetric)");
        case core::ElasticKind::PolynomialAsymmetric:
            return QStringLiteral("polynomial, asymmetric");
        case core::ElasticKind::Table:
            return QStringLiteral("table of points");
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
