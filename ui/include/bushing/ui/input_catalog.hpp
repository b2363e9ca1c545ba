#pragma once
// The editable inputs of one direction as the designer shows them: core::designInputs()
// (inputs.hpp, one row per input) in Qt's types. Nothing here is declared again: key,
// label, unit, slider span and spin-box range all come from the core table, whose
// spin-box ranges lie inside what the design file accepts, so anything the window saves
// loads again; the rules between inputs (phi_dyn > phi_qs, x1 < x2, ...) are
// core::validate's job.
#include <QString>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "bushing/core/design/inputs.hpp"
#include "bushing/ui/slider_scale.hpp"

namespace bushing::ui {

// The unit shown after a value (core::unitLabel in Unicode): "N/mm" or, rotational,
// "N\u00b7mm/deg". Empty for None.
QString unitText(core::UnitKind kind, bool rotational);

struct InputSpec {
    std::string key{};       // e.g. "calibration.k_qs"
    QString group{};         // panel section
    QString symbolHtml{};    // label, rich text: "K<sub>qs</sub>"
    QString symbolPlain{};   // the name core messages use: "K_qs", "phi_dyn"
    QString symbolText{};    // plain text in the panel's notation: "K_qs", "\u03c6_dyn"
    QString description{};   // tooltip: what the input is
    QString unit{};          // shown after the value: "N/mm"; empty for counts
    double sliderMin = 0.0;  // typical range covered by the slider
    double sliderMax = 1.0;
    bool logSlider = false;
    double editMin = 0.0;  // accepted by the spin box (and the design file)
    double editMax = 1.0;
    int decimals = 2;  // spin-box decimals; 0 for the integer branch count
    core::BushingType type = core::BushingType::Rubber;  // the direction type it belongs to
    core::UnitKind unitKind = core::UnitKind::None;      // `unit` is its translational text

    SliderScale sliderScale() const { return {sliderMin, sliderMax, logSlider}; }
};

// A core message (ASCII, as the command line prints it) in the panel's notation: the
// input symbols core writes in ASCII ("phi_dyn") become the panel's ("\u03c6_dyn").
QString panelNotation(std::string_view coreText);
// The symbol of the input a key names in the panel's notation ("directions.z.<key>" too);
// the key itself when unknown.
QString inputSymbol(std::string_view key);

// All inputs in panel order.
const std::vector<InputSpec>& inputCatalog();
// nullptr for an unknown key.
const InputSpec* findInput(std::string_view key);

// Reads / writes the field a key path names (viscous.branches is rounded to an integer).
// Unknown keys read as NaN and are ignored on write.
double inputValue(const core::DirectionDesign& d, std::string_view key);
void setInputValue(core::DirectionDesign& d, std::string_view key, double value);

// Whether the routine reads the input (core::routineInputs; the branch count always).
bool routineUses(core::Routine r, std::string_view key);
// (Whether a direction reads an input: core::inputUsed.)
// The unit of an input in a direction (translational or rotational).
QString inputUnit(const InputSpec& spec, bool rotational);

// A direction's name as the designer shows it ("x" .. "rz", core::directionName).
QString directionTitle(core::Direction d);

// Designer-facing names of the bushing types.
QString bushingTypeTitle(core::BushingType t);

// The elastic curve kinds in the order the panel offers them, and their names there.
inline constexpr std::array<core::ElasticKind, 3> kElasticKinds = {
    core::ElasticKind::Polynomial, core::ElasticKind::PolynomialAsymmetric,
    core::ElasticKind::Table};
QString elasticKindTitle(core::ElasticKind k);

// Designer-facing routine names and one-line descriptions.
QString routineTitle(core::Routine r);
QString routineDescription(core::Routine r);

}  // namespace bushing::ui
