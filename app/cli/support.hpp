#pragma once
// What several bushing-cli commands share: reading the design and --direction/--routine,
// the units of a direction's outputs, --out, numbers in text, CSV headers and the measured
// import options (--columns, --header-line).
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/direction.hpp"
#include "command.hpp"

namespace bushing::cli {

using ojson = nlohmann::ordered_json;

// The design of a command's one DESIGN argument and the direction it works on.
struct Loaded {
    core::Design design;
    core::Direction direction = core::Direction::X;
    core::DirectionDesign rubber;  // the direction's design, --routine applied
};

// The one DESIGN file of `args`, the direction --direction names (default: the design's
// first modelled one) and --routine applied. UsageError for the argument count or a bad
// name, InputError for the file or a direction the design does not model.
Loaded loadFor(const Args& args);

// The direction --direction names, or without the option the design's first direction with
// inputs of its own (x when it has them; file order). A usage error for a name that is not a
// direction or one without inputs of its own in `d` (`where`: "this design").
core::Direction ownDirectionOption(const Args& a, const core::Design& d, const std::string& where);

// The calibrated model parameters, or InputError listing the calibration's errors.
core::ModelParameters calibrated(const Loaded& l, const std::string& file);

// The labels of one direction's numbers in every output (direction.hpp is the one source):
// translational mm, N, N/mm; rotational deg, N*mm, N*mm/deg. The core's numbers are read in
// these units either way; an energy (force x displacement) of a rotational direction is
// N*mm*deg and is converted to N*mm (energyFactor).
struct Units {
    core::DirectionUnits d;
    std::string cubic, law, mass;
    double energyFactor = 1.0;  // core energy -> N*mm
};
Units unitsOf(core::Direction dir);
// Energy is N*mm in both kinds of direction (N*mm*rad = N*mm for a rotational one).
extern const char* const kEnergyUnit;
// The JSON "units" object of a direction's output.
ojson unitsJson(const Units& u);

// `--out -` is standard output, as no --out.
bool toStdout(const std::optional<std::string>& path);
// `text` to standard output or, atomically, to the file.
void writeOutput(const std::optional<std::string>& path, const std::string& text,
                 std::ostream& out);

// The header of a CSV the tool writes: each column's name with its unit in brackets, in the
// measured importer's vocabulary (core column words), so the tool's files read back and
// other programs (pandas, spreadsheets) take the first line as the header. No comment line:
// what a file's numbers are about (direction, amplitude, notes) goes to the summary.
std::string csvHeader(const std::vector<std::pair<std::string, std::string>>& columns);
// A force record: time [s], then displacement [mm] and force [N], or for a rotational
// direction angle [deg] and torque [N*mm].
std::string recordCsvHeader(core::Direction dir);

// Numbers in text: the shortest digits that read back (data files); a relative figure in
// percent (two significant digits, whole percent from 10 % up); `digits` significant
// digits (a fit's estimates, errors, limits); `prec` decimals.
std::string n(double v);
std::string percent(double v);
std::string sig(double v, int digits = 4);
std::string fixed(double v, int prec);

// The import options of --columns and --header-line (the same for every file of a command).
core::ImportOptions importOptions(const Args& a);
// Every file of `paths` by the measured importer with importOptions(a).
std::vector<core::MeasuredData> importAll(const std::vector<std::string>& paths, const Args& a);
// InputError at the header of a file whose tests move otherwise than direction `dir`
// (core measuredMotionMismatch), `hint` added to its message.
void checkMotion(const std::vector<core::MeasuredData>& data, core::Direction dir,
                 const std::string& hint = "");
// A '#' line per file or test: what the importer read.
void describeImports(const std::vector<core::MeasuredData>& data, std::ostream& out,
                     core::Direction dir = core::Direction::X);

}  // namespace bushing::cli
