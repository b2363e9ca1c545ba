#pragma once
// The bushing datasheet: an A4 PDF a user hands on (issue 14 item 7). Page 1 has the
// bushing's name, the inputs of every modelled direction in their units (rotational
// directions in deg and N*mm), the validity findings, the designer's five plots of one
// direction and the deviation table of measured data where there is any; page 2 the
// derived model parameters and the FIELD statements as the adams-field export writes them
// (a design of many rubber directions flows onto a third page). The
// plots are the designer's evaluation (evaluation.hpp), the findings validateDesign's, the
// table formatDeviationTable's and the FIELD text exportFieldStatements': written once, so
// `bushing-cli datasheet` and File > Export Datasheet write the same file.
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
    // header and the FIELD text, and the PDF's CreationDate. Empty: "not dated" and no
    // CreationDate. The same design and options give the same bytes.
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

// The PDF file's bytes (PDF 1.4, A4, base-14 fonts). Throws InputError when no
// direction is modelled; a design with errors gets a sheet that lists them (no model
// curves, no FIELD statements).
std::string datasheetPdf(const Design& design, const DatasheetOptions& options);
// The same written atomically to `path` (the previous file survives any failure);
// InputError naming the path on failure.
void writeDatasheetPdf(const Design& design, const DatasheetOptions& options,
                       const std::string& path);

}  // namespace bushing::core
