#pragma once
// What the bushing datasheet says (issue 14 item 7), as plain data: the A4 PDF a user hands
// on is laid out and drawn by the UI library (bushing/ui/datasheet.hpp) with the designer's
// own plots, so `bushing-cli datasheet` and File > Export Datasheet write the same sheet.
// Page 1 has the bushing's name, the inputs of every modelled direction in their units
// (rotational directions in deg and N*mm), the validity findings, the designer's five plots
// of one direction and the deviation table of measured data where there is any; page 2 the
// derived model parameters and the FIELD statements as the adams-field export writes them.
// The plots are the designer's evaluation (evaluation.hpp), the findings validateDesign's,
// the table formatDeviationTable's and the FIELD text exportFieldStatements'.
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/export/adams.hpp"

namespace bushing::core {

struct DatasheetOptions {
    // What is plotted: the direction (one the design models; otherwise the first it
    // models), the loops' amplitudes and frequency, a compare routine, and the measured
    // data of that direction (its deviation table goes on the sheet).
    PlotOptions plot;
    // The FIELD statements' markers, ids, library, routine and units. Their `timestamp`
    // is replaced by `issued` below.
    FieldExportOptions field;
    // When the sheet was made, ISO 8601 UTC ("2026-12-18T22:50:00Z"): printed in the
    // header and the FIELD text, and the PDF's creation date. Empty: "not dated".
    std::string issued;
    // Where the design came from (a file name), printed in the header; empty: not shown.
    std::string source;
};

// What a datasheet says of one direction's model: the lines `bushing-cli calibrate`
// prints (elastic, friction, viscous law and its realisation, the Maxwell branches, the
// loops that reproduce the calibration points; linear k and c; hydro's fluid branch), in
// the direction's units (Unicode labels). Empty when the direction does not calibrate.
struct DerivedParameters {
    std::vector<std::string> lines;  // may hold <sub>...</sub> markup
    // Maxwell branches: "i", "k [unit]", "c [unit]", "tau [s]" per row; empty for
    // linear, hydro and variable-frequency directions.
    std::vector<std::vector<std::string>> branches;
};
DerivedParameters derivedParameters(Direction direction, const DirectionDesign& d);

// One row of a direction's input table: "K<sub>qs</sub>", "900", "N/mm".
struct DatasheetInput {
    std::string symbolHtml;  // rich text: <sub>...</sub> markup
    std::string value;       // displayNumber(): the digits the quantity deserves
    std::string unit;        // in the direction's units (Unicode)
    bool assumed = false;    // the value was assumed, not given (InputOrigin::Assumed)
};

// A direction with inputs of its own and the directions that are the same bushing.
struct DatasheetDirection {
    Direction direction = Direction::X;
    std::string members;  // "x = y"
    std::string type;     // "rubber, routine exact"
    std::vector<DatasheetInput> inputs;
    DerivedParameters derived;
};

struct DatasheetFinding {
    bool error = false;  // else a warning
    std::string text;    // "[input key] message" in the direction's units
};

// Everything the sheet shows, in reading order.
struct DatasheetContent {
    std::string title;     // the design's name
    std::string subtitle;  // "Bushing datasheet · issued ... · design file ..."
    std::string unitsNote;
    std::vector<DatasheetDirection> directions;
    std::vector<std::string> notes;  // assumed inputs by direction, directions not modelled
    std::vector<DatasheetFinding> findings;
    std::string noFindings;  // the line shown when there are none
    // The plotted direction: its heading and the designer's evaluation of it.
    std::string plotsHeading;
    Evaluation evaluation;
    // Measured data of the plotted direction (empty heading: none): the deviation table
    // (monospaced) or, when it cannot be made, why (deviationIsTable false).
    std::string deviationHeading;
    std::string deviationFiles;
    std::string deviation;
    bool deviationIsTable = false;
    std::string derivedHeading;
    // The FIELD statements (monospaced lines) or, when not exported, fieldMessage.
    std::string fieldHeading;
    std::string fieldText;
    std::string fieldMessage;
    std::string footer;   // "<name> · Bushing Designer <version> datasheet"
    std::string creator;  // "Bushing Designer <version>" (the PDF's creator)
    std::string issued;   // DatasheetOptions::issued
};

// The content of the sheet. Throws InputError when no direction is modelled; a design
// with errors gets a sheet that lists them (no model curves, no FIELD statements).
// Calibrates every direction and evaluates the plotted one: run it off the GUI thread.
DatasheetContent datasheetContent(const Design& design, const DatasheetOptions& options);

}  // namespace bushing::core
