// bushing-cli export: the Adams FIELD statements, the .bus property file, the test rig pair
// and the designer's curves as CSV.
#include <filesystem>

#include "bushing/core/evaluation/curves.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/fmu/fmu_export.hpp"
#ifdef BUSHING_CLI_DATASHEET
#include "bushing/ui/datasheet.hpp"
#endif
#include "command.hpp"
#include "support.hpp"

namespace bushing::cli {

using namespace bushing::core;

namespace {

// The loop `runin` drives when --amplitude and --frequency are left out (RunInRequest):
// the direction's reference amplitude and characteristic frequency; zeros for a direction
// the design does not model (exportAdamsRig then names it).
struct ReferenceLoop {
    double amplitudeMm = 0.0;  // mm, or deg for a rotational direction
    double frequencyHz = 0.0;
};
ReferenceLoop referenceLoopOf(const Design& d, Direction dir) {
    for (const auto& [direction, r] : modelledDirections(d))
        if (direction == dir) return {referenceAmplitudeMm(r), characteristicFrequencyHz(r)};
    return {};
}

// export --format fmu: one FMI 2.0 FMU (Model Exchange and Co-Simulation, linux64 and,
// where the build made it, win64) of every modelled direction; SI units unless --units.
int exportFmu(const Args& a, const Design& d, const std::string& outPath, std::ostream& out) {
    if (outPath == "-") throw UsageError("--out -: fmu writes a zip file, NAME.fmu");
    for (const char* o : {"field-id", "i-marker", "j-marker", "library", "routine", "layout",
                          "travel", "direction"})
        if (a.opt(o))
            throw UsageError(std::string("--") + o + " applies to the Adams formats, not fmu");
    bushing::fmu::FmuOptions o;  // m-N-s by default
    if (const auto units = a.opt("units")) {
        const auto u = unitSystemFromName(*units);
        if (!u) throw UsageError("--units: expected m-N-s or mm-N-s, got '" + *units + "'");
        o.units = *u;
    }
#ifdef BUSHING_CLI_DATASHEET
    {  // documentation/datasheet.pdf, drawn as `datasheet` draws it
        core::DatasheetOptions sheet;
        sheet.issued = utcTimestampNow();
        sheet.source = a.positional[0];
        const bushing::ui::OffscreenApplication qt;
        const QByteArray pdf = bushing::ui::datasheetPdf(d, sheet);
        o.datasheetPdf.assign(pdf.constData(), static_cast<std::size_t>(pdf.size()));
    }
#endif
    try {
        bushing::fmu::writeFmu(d, o, outPath);
    } catch (const InputError& e) {
        if (!e.file.empty()) throw;  // a binary that cannot be read: its own path
        throw InputError(a.positional[0], 0, 0, e.key, e.detail);
    }
    out << "wrote " << outPath << " (fmu, FMI 2.0 Model Exchange and Co-Simulation, "
        << unitSystemName(o.units) << ")\n";
    // where the binaries came from: the installation's (beside this program) or the build's
    out << "binaries: linux64 from " << o.linux64Binary;
    if (!o.win64Binary.empty()) out << ", win64 from " << o.win64Binary;
    out << "\n";
    return 0;
}

int cmdExport(const Args& a, std::ostream& out, std::ostream&) {
    if (a.positional.size() != 1) throw UsageError("expected one DESIGN file");
    const auto format = a.opt("format");
    if (!format) throw UsageError("missing --format adams-field|adams-bus|adams-rig|csv|fmu");
    const auto outPath = a.opt("out");
    if (!outPath) throw UsageError("missing --out FILE");
    if (*format != "adams-rig")
        for (const char* o : {"amplitude", "frequency", "cycles"})
            if (a.opt(o))
                throw UsageError(std::string("--") + o + " applies to --format adams-rig, not " +
                                 *format);
    const Design d = loadDesign(a.positional[0]);
    if (*format == "fmu") return exportFmu(a, d, *outPath, out);
    // the FIELD options adams-field and adams-rig share
    auto fieldOptions = [&a] {
        FieldExportOptions o;
        o.fieldId = a.integer("field-id", 1, 1, 99999999);
        o.iMarker = a.integer("i-marker", 1, 1, 99999999);
        o.jMarker = a.integer("j-marker", 2, 1, 99999999);
        if (o.iMarker == o.jMarker)
            throw UsageError("--i-marker and --j-marker are both " + std::to_string(o.iMarker) +
                             ": a bushing acts between two different markers");
        o.library = a.opt("library").value_or(o.library);
        o.routine = a.opt("routine").value_or(o.routine);
        const std::string units = a.opt("units").value_or("mm-N-s");
        const auto u = unitSystemFromName(units);
        if (!u) throw UsageError("--units: expected mm-N-s or m-N-s, got '" + units + "'");
        o.units = *u;
        const std::string layout = a.opt("layout").value_or("user");
        if (layout != "user" && layout != "array")
            throw UsageError("--layout: expected user or array, got '" + layout + "'");
        o.parListInArray = layout == "array";
        return o;
    };
    std::string text;
    std::optional<AdamsRig> rig;  // adams-rig: the pair, written after the checks below
    std::string rigBase;
    Direction rigDirection = Direction::X;
    ReferenceLoop rigDefaults;  // the values taken for a left-out --amplitude, --frequency
    try {
        if (*format == "adams-rig") {
            if (*outPath == "-")
                throw UsageError("--out -: adams-rig writes two files, BASE.adm and BASE.acf");
            RigExportOptions o;
            o.field = fieldOptions();
            if (const auto name = a.opt("direction")) {
                const auto dir = directionFromName(*name);
                if (!dir)
                    throw UsageError("--direction: unknown direction '" + *name +
                                     "' (expected x, y, z, rx, ry or rz)");
                o.direction = *dir;
            } else {
                o.direction = modelledDirections(d).front().first;
            }
            // left out: the direction's reference loop, as runin takes it (RunInRequest)
            rigDefaults = referenceLoopOf(d, o.direction);
            o.amplitudeMm = a.number("amplitude", rigDefaults.amplitudeMm);
            o.frequencyHz = a.number("frequency", rigDefaults.frequencyHz);
            rigDefaults.amplitudeMm = a.opt("amplitude") ? 0.0 : o.amplitudeMm;
            rigDefaults.frequencyHz = a.opt("frequency") ? 0.0 : o.frequencyHz;
            o.cycles = a.integer("cycles", 0, 1, 100000);
            // BASE, or BASE.adm / BASE.acf naming one of the pair
            rigBase = *outPath;
            for (const char* ext : {".adm", ".acf"})
                if (rigBase.size() > 4 && rigBase.compare(rigBase.size() - 4, 4, ext) == 0)
                    rigBase.resize(rigBase.size() - 4);
            o.baseName = std::filesystem::path(rigBase).filename().string();
            rig = exportAdamsRig(d, o);
            rigDirection = o.direction;
        } else if (*format == "adams-field") {
            text = exportFieldStatements(d, fieldOptions());
        } else if (*format == "adams-bus") {
            // the .bus property file is written in mm-N-s (its [UNITS] block says so); other
            // unit systems are refused rather than ignored, as are the FIELD-only options
            if (auto units = a.opt("units"); units && *units != "mm-N-s")
                throw UsageError("--units " + *units +
                                 ": adams-bus is written in mm-N-s only (its [UNITS] block "
                                 "declares them, Adams converts); use adams-field for m-N-s");
            for (const char* o :
                 {"field-id", "i-marker", "j-marker", "library", "routine", "layout"})
                if (a.opt(o))
                    throw UsageError(std::string("--") + o +
                                     " applies to --format adams-field, not adams-bus");
            BusExportOptions o;  // --travel MM[,DEG]: the curves' range (README)
            if (const auto t = a.opt("travel")) {
                const auto comma = t->find(',');
                Args one;
                one.options["travel"] = t->substr(0, comma);
                o.travelMm = one.number("travel", std::nullopt);
                if (comma != std::string::npos) {
                    one.options["travel"] = t->substr(comma + 1);
                    o.travelDeg = one.number("travel", std::nullopt);
                }
            }
            text = exportBusFile(d, o);
        } else if (*format == "csv") {
            for (const char* o :
                 {"field-id", "i-marker", "j-marker", "library", "routine", "units", "layout"})
                if (a.opt(o))
                    throw UsageError(std::string("--") + o +
                                     " applies to --format adams-field, not csv");
            const Direction direction = ownDirectionOption(a, d, "this design");
            PlotOptions o;  // the designer's defaults: its Export CSV writes the same curves
            o.direction = direction;
            const Evaluation e = evaluate(d.directions.at(direction), o);
            if (!e.ok()) throw InputError("", 0, 0, "", "the design has errors, export refused");
            text = curvesToCsv(evaluationCurves(e));
        } else {
            throw UsageError(
                "--format: expected adams-field, adams-bus, adams-rig, csv or fmu, got '" +
                *format + "'");
        }
    } catch (const InputError& e) {
        throw InputError(a.positional[0], 0, 0, e.key, e.detail);
    }
    if (rig) {
        writeAdamsRig(rigBase, *rig);
        out << "wrote " << rigBase << ".adm and " << rigBase << ".acf (adams-rig, "
            << directionName(rigDirection) << ", " << rig->cycles << " cycles)\n";
        const std::string unit = unitLabel(UnitKind::Length, isRotational(rigDirection));
        if (rigDefaults.amplitudeMm > 0.0 || rigDefaults.frequencyHz > 0.0)
            out << "the direction's reference loop (as runin): "
                << (rigDefaults.amplitudeMm > 0.0
                        ? "x0 = " + n(rigDefaults.amplitudeMm) + " " + unit
                        : std::string())
                << (rigDefaults.amplitudeMm > 0.0 && rigDefaults.frequencyHz > 0.0 ? ", " : "")
                << (rigDefaults.frequencyHz > 0.0 ? "f = " + n(rigDefaults.frequencyHz) + " Hz"
                                                  : std::string())
                << "\n";
        return 0;
    }
    if (*outPath == "-") {
        out << text;
        return 0;
    }
    writeFileAtomically(*outPath, text);
    out << "wrote " << *outPath << " (" << *format << ")\n";
    return 0;
}

}  // namespace

std::vector<CommandSpec> exportCommands() {
    const FieldExportOptions field;  // the defaults
    return {
        {"export",
         "DESIGN",
         "the design file (bushing-design JSON)",
         "the design for MSC Adams or an FMI tool, or the designer's curves as CSV;\n"
         "refused while the design has errors",
         {{"format", "adams-field|adams-bus|adams-rig|csv|fmu",
           "adams-field: FIELD statements; adams-bus: an Adams/Car .bus file (mm-N-s);\n"
           "adams-rig: the test rig BASE.adm and BASE.acf; csv: every curve the\n"
           "designer plots; fmu: an FMI 2.0 FMU (NAME.fmu) of every modelled direction",
           true},
          {"out", "FILE|-", "the file (adams-rig: BASE, or BASE.adm / BASE.acf)", true},
          {"field-id", "N", "the first FIELD's id (default 1)"},
          {"i-marker", "N", "marker I (default 1; I and J must differ)"},
          {"j-marker", "N", "marker J (default 2)"},
          {"library", "NAME", "the Adams library name (default " + field.library + ")"},
          {"routine", "NAME", "the Adams routine name (default " + field.routine + ")"},
          {"units", "mm-N-s|m-N-s",
           "the units of adams-field and adams-rig (default mm-N-s) and of fmu (default\n"
           "m-N-s)"},
          {"direction", "D",
           "adams-rig: the driven direction; csv: the plotted one (default: the first\n"
           "modelled)"},
          {"travel", "MM[,DEG]",
           "adams-bus: the curves' range (default: at least 10 mm and 30 deg, the static\n"
           "curve plot's range where that is larger)"},
          {"amplitude", "X0",
           "adams-rig: the amplitude, mm or deg (default: the direction's reference loop,\n"
           "as runin's)"},
          {"frequency", "HZ", "adams-rig: the frequency, Hz (default: the reference loop's)"},
          {"cycles", "N", "adams-rig: cycles simulated (default: the run-in to steady plus one)"},
          {"layout", "user|array",
           "adams-field, adams-rig: array puts each par-list in an ARRAY the FIELD's\n"
           "USER(0, id) names (default user)"}},
         cmdExport},
    };
}

}  // namespace bushing::cli
