// bushing-cli datasheet: the A4 PDF of a design to hand on.
#include <memory>

#include "bushing/core/design/design.hpp"
#include "bushing/core/design/validity.hpp"
#include "bushing/core/export/datasheet.hpp"
#include "bushing/core/measured/measured.hpp"
#include "command.hpp"
#include "support.hpp"
#ifdef BUSHING_CLI_DATASHEET
#include "bushing/ui/datasheet.hpp"
#endif

namespace bushing::cli {

using namespace bushing::core;

namespace {

// The one call of the datasheet renderer: the sheet of `design` as `o` says, drawn by the
// designer's plots (bushing_ui) on an offscreen Qt application made for this command only,
// written to `path` (every page or no file; InputError naming the path).
void renderDatasheet([[maybe_unused]] const Design& design,
                     [[maybe_unused]] const DatasheetOptions& o,
                     [[maybe_unused]] const std::string& path) {
#ifdef BUSHING_CLI_DATASHEET
    const bushing::ui::OffscreenApplication qt;
    bushing::ui::writeDatasheetPdf(design, o, path);
#else
    throw UsageError("this bushing-cli was built without the Qt UI library: no datasheet");
#endif
}

// datasheet DESIGN [--measured FILE...] --out FILE.pdf: the files after --measured are
// the positional arguments after DESIGN.
int cmdDatasheet(const Args& a, std::ostream& out, std::ostream&) {
    if (a.positional.empty()) throw UsageError("missing DESIGN file");
    if (a.positional.size() > 1 && !a.flag("measured"))
        throw UsageError("expected one DESIGN file, got " + std::to_string(a.positional.size()) +
                         " arguments (measured files follow --measured)");
    if (a.flag("measured") && a.positional.size() < 2)
        throw UsageError("--measured needs at least one FILE");
    const auto outPath = a.opt("out");
    if (!outPath || *outPath == "-") throw UsageError("missing --out FILE.pdf");
    const std::string& designPath = a.positional[0];
    const Design design = loadDesign(designPath);
    DatasheetOptions o;
    o.plot.direction = ownDirectionOption(a, design, "this design");
    const ImportOptions imports = importOptions(a);
    for (std::size_t i = 1; i < a.positional.size(); ++i)
        o.plot.measured.push_back(
            std::make_shared<const MeasuredData>(importMeasuredFile(a.positional[i], imports)));
    o.issued = a.opt("date").value_or(utcTimestampNow());
    o.source = designPath;
    renderDatasheet(design, o, *outPath);
    const std::vector<Issue> issues = validateDesign(design);
    out << "wrote " << *outPath << " (datasheet of '" << design.name << "', plots of direction "
        << directionName(o.plot.direction) << ")\n";
    if (!hasErrors(issues)) return 0;
    out << "the design has errors: the sheet lists them, without the FIELD statements (and "
           "without model curves where the plotted direction has them)\n";
    return 1;
}

}  // namespace

std::vector<CommandSpec> datasheetCommands() {
    return {
        {"datasheet",
         "DESIGN",
         "the design file (bushing-design JSON); measured files follow --measured",
         "A4 PDF to hand on: inputs, derived parameters, findings, the five plots of\n"
         "direction D, the deviation table of the measured files (tests in D) and the\n"
         "FIELD statements (export defaults); exit 1 when the design has errors (the\n"
         "sheet is written and lists them)",
         {{"measured", "FILE...", "the measured files to compare on the sheet", false, true},
          {"out", "FILE.pdf", "the PDF", true},
          directionOption(),
          {"date", "ISO",
           "the issue date printed (default now, UTC; the same date gives the same file)"},
          columnsOption(),
          headerLineOption()},
         cmdDatasheet},
    };
}

}  // namespace bushing::cli
