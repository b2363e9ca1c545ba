#pragma once
// Every design input of a direction, declared once: the key path in the design file, the
// field it sets, what it measures (its unit follows the direction), the range it must lie
// in, its label and its usual values. The design-file reader and writer, the range checks
// of the validity module, the fit's freeable inputs and the designer's input panel all
// read this table; adding an input means adding one row to inputs.cpp.
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/model/direction.hpp"

namespace bushing::core {

// The values an input may take: an interval, each end open or closed (+-inf: unbounded),
// integers only for counts.
struct InputRange {
    double min = 0.0;
    double max = 0.0;
    bool minIncluded = false;
    bool maxIncluded = false;
    bool integer = false;

    bool contains(double v) const;
    // "positive", "0 or more", "between 0 and 90 deg", "an integer from 2 to 40" ...
    std::string describe(const std::string& unit) const;
};

struct InputDef {
    std::string_view key;  // design-file key path below the direction: "calibration.k_qs"
    BushingType type;      // the direction type that reads it
    UnitKind unit;         // its unit is unitLabel(unit, rotational)
    InputRange range;      // what the file reader accepts and validate() checks
    // The field it names in a direction's design: a number, or a count.
    double* (*field)(DirectionDesign&) = nullptr;
    int DirectionDesign::*count = nullptr;
    std::string_view symbol;       // plain, as messages use it: "K_qs"
    std::string_view symbolHtml;   // rich text for the designer: "K<sub>qs</sub>"
    std::string_view name;         // what it is, in messages: "quasi-static stiffness"
    std::string_view description;  // the designer's tooltip
    std::string_view group;        // the input panel's section
    // The designer's slider span, and what a spin box accepts (inside `range`, so anything
    // the designer saves loads again).
    double typicalMin = 0.0, typicalMax = 1.0;
    bool logScale = false;
    double editMin = 0.0, editMax = 1.0;
    int decimals = 2;  // shown decimals; 0 for counts
    // Why the range is what it is, when that is not obvious (appended to range errors).
    std::string_view rangeReason = {};
    // The usual values of bushings: outside them validate() warns (+-inf: no warning),
    // with the note appended ("suspension work calibrates near 15 Hz").
    double usualMin = -std::numeric_limits<double>::infinity();
    double usualMax = std::numeric_limits<double>::infinity();
    std::string_view usualNote = {};

    std::string_view block() const;     // "calibration"
    std::string_view fileName() const;  // "k_qs"
    std::string label() const;          // "quasi-static stiffness K_qs"
    double defaultValue() const;        // the field's value in a default DirectionDesign
    double get(const DirectionDesign& d) const;
    // Counts are rounded; a count that cannot be rounded (NaN, huge) is left as it is.
    void set(DirectionDesign& d, double v) const;
};

// All inputs in the order the file writes them and the designer shows them.
std::span<const InputDef> designInputs();
// The input a key path names; nullptr for an unknown key.
const InputDef* findInput(std::string_view key);
// The number a key path names in `d` (what a fit may free); nullptr for an unknown key and
// for counts.
double* designInput(DirectionDesign& d, std::string_view key);

// The key paths a calibration routine reads (rubber directions).
// The test conditions at which a routine's calibration points hold (f_cal, f_qs, x0): read
// by every rubber routine, chosen by the designer, never freed by a fit by default.
bool isTestCondition(std::string_view key);
std::vector<std::string> routineInputs(Routine r);
// Whether a direction reads an input: its type's inputs only; for rubber those its
// routine reads and the branch count; for linear k and either c or the loss angle with its
// frequency.
bool inputUsed(const DirectionDesign& d, std::string_view key);
// Whether an elastic curve of `kind` reads the elastic-block input `key` (polynomial: K, x1,
// x2, c1, c2, Kmax; polynomial-asymmetric: those and the _neg ones; table: the side scales).
bool elasticKindReads(ElasticKind kind, std::string_view key);
bool inputUsed(const DirectionDesign& d, const InputDef& in);  // the same for a row

// The inputs `d` reads whose origin is Assumed, in table order.
std::vector<const InputDef*> assumedInputs(const DirectionDesign& d);
// One sentence naming them with their values and units and why, for the datasheet and the
// FIELD comment: "assumed, not informed by the measured data: K_dyn = 5118 N/mm, phi_dyn =
// 30.46 deg (<the notes>)"; "" when none is assumed. Symbols plain ("phi_dyn").
std::string assumedInputsText(const DirectionDesign& d, bool rotational);

}  // namespace bushing::core
