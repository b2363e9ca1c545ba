#pragma once
// Measured test-rig data: CSV import of force-displacement time series and of
// dynamic-stiffness tables, detection of excitation and steady cycles, and the
// model-vs-measurement deviation table (thesis Table 6.1).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/measured_columns.hpp"
#include "bushing/core/model/direction.hpp"
#include "bushing/core/model/harmonic.hpp"
#include "bushing/core/support/errors.hpp"

namespace bushing::core {

// The unit spellings (measured_columns.hpp has the roles) the importer reads for a role, the core
// unit first (s, mm, N, Hz, N/mm, deg); none for the test id.
std::vector<std::string_view> columnRoleUnits(ColumnRole r);

struct ImportOptions {
    ColumnMapping mapping;
    ColumnUnits units;
    std::size_t maxBytes = 512u << 20;
    // 1-based line of the header row; 0: found, as the first row (of the first
    // kHeaderSearchLines lines) whose cells name the roles of a time series or a table.
    int headerLine = 0;
};
// How far into a file the importer looks for its header (lines of metadata before it).
inline constexpr int kHeaderSearchLines = 200;

// What the importer found in the header (for the preview).
struct DetectedColumn {
    std::string header;  // as in the file
    std::string role;    // columnRoleKey of the column's role, or "" if unused
    // as read from the header ("kN", "m", ...) or the override; "" (default unit)
    std::string unit;
    double scale = 1.0;  // multiplier to the core unit (N, mm, s, Hz, N/mm, deg)
};

enum class LoopShape { Sine, Triangle };

// One test of a time-series file, with what was detected from the signal itself.
struct MeasuredLoop {
    std::string name;  // file name, plus the test id when a file holds several
    std::vector<double> timeS, displacementMm, forceN;
    LoopShape shape = LoopShape::Sine;
    double frequencyHz = 0.0;                    // excitation frequency
    double amplitudeMm = 0.0;                    // half peak-to-peak over the steady cycles
    double offsetMm = 0.0;                       // mean displacement
    int totalCycles = 0;                         // complete cycles in the record
    int skippedCycles = 0;                       // run-in cycles left out
    std::size_t steadyBegin = 0, steadyEnd = 0;  // sample range [begin, end] of the steady cycles
    double steadyBeginS = 0.0,
           steadyEndS = 0.0;  // the same as times (cycle boundaries, interpolated)
    HarmonicResult harmonic;  // over the steady cycles; energy per cycle
    double secantStiffnessNPerMm =
        0.0;  // (F at x max - F at x min) / (x max - x min), steady cycles
    double peakForceN = 0.0;
    // One period of the excitation reconstructed from the steady cycles as a Fourier
    // series of the fundamental (up to 25 harmonics): the model is driven by this, so a
    // test of any periodic shape is simulated as measured while displacement-sensor noise
    // creates no spurious friction reversals. Phase 0 at steadyBeginS.
    std::vector<double> periodTimeS, periodDisplacementMm;
};

// The model's periodic response to a test's reconstructed excitation, compared with the
// measured steady cycles.
struct ModelLoopResponse {
    HarmonicResult harmonic;  // energy per cycle
    double secantStiffnessNPerMm = 0.0;
    double rmsForceErrorPct = 0.0;  // RMS(model - measured) over the steady samples, % of peak
    // The model's periodic force [N] at MeasuredLoop::periodTimeS / periodDisplacementMm:
    // the model's loop at the test's excitation, for plotting over the measured points.
    std::vector<double> periodForceN;
};
class Model;
// forceErrorN (optional): appended with model - measured force [N] at each steady sample.
ModelLoopResponse modelResponse(const Model& m, const MeasuredLoop& loop,
                                std::vector<double>* forceErrorN = nullptr);
// RMS force error [% of the record's peak |force|] of the model simulated from rest over the
// whole measured record (run-in included), as a solver would run it: the honest measure of a
// fit, unlike the steady loop that modelResponse compares.
// forceErrorN (optional): appended with model - measured force [N] at every sample.
double fromRestRmsForceErrorPct(const Model& m, const MeasuredLoop& loop,
                                std::vector<double>* forceErrorN = nullptr);
// The same for calibrated parameters (builds the Model).
ModelLoopResponse modelResponse(const ModelParameters& p, const MeasuredLoop& loop);

struct StiffnessPoint {
    double frequencyHz = 0.0;
    double amplitudeMm = 0.0;  // 0 if the table has no amplitude column
    double kDynNPerMm = 0.0;
    double lossAngleDeg = 0.0;
    int line = 0;
};

struct MeasuredData {
    std::string source;
    enum class Kind { Loops, Table } kind = Kind::Loops;
    std::vector<DetectedColumn> columns;
    char delimiter = ',';
    bool decimalComma = false;
    int headerLine = 0;                 // 1-based line of the header row
    int unitsLine = 0;                  // line of the units row under the header; 0: none
    std::vector<std::string> preamble;  // non-blank lines before the header (rig metadata)
    std::vector<MeasuredLoop> loops;
    // Rows merged into the row before them: consecutive rows of a test with the same time
    // stamp (a turning point logged twice, a fast logger's rounded time) are one sample, the
    // mean of their displacements and forces; the loops hold the merged record.
    std::size_t mergedRows = 0;
    std::vector<StiffnessPoint> table;
    MeasuredMotion motion = MeasuredMotion::Unstated;
    std::string motionColumn;  // the header cell that says so (its unit added), or ""
};

// "" when `data` may be used with direction `d`; else why not (for a message about the
// file, at its header line): the column that makes it a rotational or translational test,
// and the directions it belongs to (a torsion test compared with x would read its degrees
// as mm).
std::string measuredMotionMismatch(const MeasuredData& data, Direction d);
// The same for any file whose `column` says it moves by `motion` ("" when Unstated).
std::string motionMismatch(MeasuredMotion motion, const std::string& column, Direction d);

// Column roles: by the mapping where it names a column; else by the column's name, the
// whole name one of the importer's names ("time", "disp", "Kraft": the first such column
// takes the role) or a word of it from the vocabulary of testing-machine and rig software
// ("Axial Displacement", "Standardweg", "Load Cell", "Running Time", "Drehmoment"); else,
// for a name that says nothing ("LVDT"-like channel names, "Channel 1"), by its unit (s, ms,
// min: time; a length or angle: displacement; a force or torque: force), from the header
// cell or a units row under it. Two columns with the same evidence for a role a file needs
// are not guessed: InputError at the header naming both and the mapping that picks one.
// Time must increase within a test; consecutive rows of the same time are merged
// (MeasuredData::mergedRows), a time going backwards is refused at its line.
// Reads CSV text, tokenised by RFC 4180 (quoted cells may hold delimiters, quotes and line
// breaks; LF, CRLF or CR line ends). The header is the first row naming the roles (lines of
// metadata before it are skipped and kept in `preamble`), or ImportOptions::headerLine;
// ',', ';' or tab detected from it; decimal comma accepted with ';' and tab; UTF-8 BOM and
// '#' comment lines tolerated; units in headers ("force [kN]", "\"Kraft [kN]\"", "disp (m)",
// "time [ms]", "stiffness [kN/mm]", "phase [rad]") or in a units row under the header
// ("s", "mm", "kN") converted. InputError naming source, line and column for every
// malformed input, quoting at most a short excerpt of an offending cell; UTF-16/32 text is
// refused with "save as UTF-8".
MeasuredData importMeasured(const std::string& text, const std::string& sourceName,
                            const ImportOptions& o = {});
// What the import says of its merged rows (MeasuredData::mergedRows), for the CLI's import
// description and the designer's import dialog and dock: "" for none.
std::string mergedRowsNote(const MeasuredData& d);
MeasuredData importMeasuredFile(const std::string& path, const ImportOptions& o = {});

// The first rows of a CSV file as the importer splits them, for an import preview: the
// header found as importMeasured finds it (or the options' header line), the lines before
// it, the delimiter detected from it. Never throws (cells are text; a ragged row is shown
// as it is; an unreadable text gives `problem`).
struct CsvPreview {
    char delimiter = ',';
    int headerLine = 0;               // 1-based line of `header`; 0 for an empty file
    bool headerFound = false;         // false: no row names the roles; `header` is the first row
    std::vector<std::string> header;  // cells of the header row
    std::vector<std::vector<std::string>> rows;  // up to maxRows data rows
    std::vector<int> lines;                      // 1-based line number of each row
    std::vector<std::string> preamble;           // non-blank lines before the header, as text
    std::vector<int> preambleLines;              // their 1-based line numbers
    std::string problem;                         // why the text cannot be read, or ""
};
CsvPreview previewMeasured(const std::string& text, std::size_t maxRows = 20,
                           const ImportOptions& o = {});

// How the importer reads one header cell without a mapping: the role its name or, for a
// name that says none, its unit names (nullopt: none), the unit it names ("" for none) and the
// factor to the core unit (NaN: a unit the role cannot be written in). The displacement-history
// reader (csv.hpp) reads its header by this, so both accept the same headers and units.
struct HeaderColumn {
    std::optional<ColumnRole> role;
    std::string unit;
    double scale = 1.0;
    // what the unit or the name says the column moves by ("angle [deg]": Rotational)
    MeasuredMotion motion = MeasuredMotion::Unstated;
};
HeaderColumn readHeaderCell(const std::string& cell);
// The columns of a header row's roles as the importer finds them (the mapping, then names,
// then units): by role, the 0-based column (-1: none) and how it reads as that role.
// InputError at `line` of `src` for a mapping that names no column, or one column for two
// roles, and for two or more candidates of one of the `needed` roles (the importer's
// messages). The displacement-history reader (csv.hpp) finds its columns by this.
struct HeaderRoles {
    std::array<int, kColumnRoles.size()> column{};
    std::array<HeaderColumn, kColumnRoles.size()> read;
    int operator[](ColumnRole r) const { return column[static_cast<std::size_t>(r)]; }
};
HeaderRoles readHeaderRoles(const std::vector<std::string>& cells, const ColumnMapping& mapping,
                            const std::vector<ColumnRole>& needed, const std::string& src,
                            int line);

// Detects shape, frequency, amplitude and steady cycles of one loop test and analyses
// it; used by the importer, exposed for tests. Throws InputError if the record holds
// less than one complete cycle.
void analyseMeasuredLoop(MeasuredLoop& loop, const std::string& sourceName);

// ---- deviation table ----
// One test, measured and modelled. Units are the direction's: for rx, ry, rz read mm as
// deg and N as N*mm.
struct DeviationRow {
    std::string test;
    bool timeSeries = true;  // false for table points
    LoopShape shape = LoopShape::Sine;
    double amplitudeMm = 0.0, frequencyHz = 0.0;
    double measuredKDynNPerMm = 0.0, modelKDynNPerMm = 0.0, kDynDeviationPct = 0.0;  // |K*|
    double measuredLossDeg = 0.0, modelLossDeg = 0.0, lossDifferenceDeg = 0.0;
    double measuredEnergyNmm = 0.0, modelEnergyNmm = 0.0, energyDeviationPct = 0.0;  // loops only
    double rmsForceErrorPct = 0.0;                               // loops only, % of peak force
    double measuredSecantNPerMm = 0.0, modelSecantNPerMm = 0.0;  // loops only
};

struct AmplitudeAverage {
    double amplitudeMm = 0.0;
    int count = 0;
    double meanAbsKDynDeviationPct = 0.0;
    double meanAbsLossDifferenceDeg = 0.0;
};

struct DeviationTable {
    std::vector<DeviationRow> rows;
    std::vector<AmplitudeAverage> byAmplitude;  // like thesis Table 6.1
};

// Loops: the model is driven by the test's reconstructed excitation (its periodic steady
// response, see MeasuredLoop::periodDisplacementMm) and compared over the steady cycles. Table
// points: the equivalent-linear model at the point's frequency and amplitude (the design's x0 when
// the table has no amplitude). Throws InputError if the design cannot be calibrated.
DeviationTable compareWithMeasured(const DirectionDesign& d, const std::vector<MeasuredData>& data);
// What a deviation table says of a design with errors.
inline constexpr const char* kNotComparableMessage = "the design has errors and cannot be compared";
// The same for a model already calibrated (the designer's current evaluation); table
// points without an amplitude are taken at `defaultAmplitudeMm` (the design's x0).
DeviationTable compareWithMeasured(const ModelParameters& calibrated, double defaultAmplitudeMm,
                                   const std::vector<MeasuredData>& data);
// The table as text: one row per test, a line naming the columns' quantities and units
// (a rotational direction's: deg, N*mm/deg), the averages per amplitude.
std::string formatDeviationTable(const DeviationTable& t, bool rotational = false);

}  // namespace bushing::core
