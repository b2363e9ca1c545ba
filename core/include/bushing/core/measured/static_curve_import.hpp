#pragma once
// A static force-deflection curve read from a test file, as a table for the elastic element
// (ElasticKind::Table, elastic.hpp): a slow force-deflection test (one branch, deflection
// going one way) gives its points; a quasi-static loop (loading and unloading branches)
// gives its centre line, the mean of the two branches at equal deflection, which is the
// elastic curve where the friction is symmetric about it.
#include <cstddef>
#include <string>
#include <vector>

#include "bushing/core/design/measured_columns.hpp"
#include "bushing/core/model/elastic.hpp"

namespace bushing::core {

// How many points a table read off a file gets (the issue asks for ~21-31).
inline constexpr int kStaticTablePoints = 25;

struct StaticCurveImport {
    enum class Shape {
        Branch,  // one monotone branch: its points (averaged into kStaticTablePoints when many)
        Loop     // loading and unloading branches: the centre line
    } shape = Shape::Branch;
    // The table: at least 3 points, deflection and force strictly increasing [mm, N; a
    // rotational test's deg, N*mm].
    std::vector<ElasticPoint> points;
    std::size_t samples = 0;  // data rows read
    int branches = 0;         // monotone runs of the deflection (reversals + 1)
    // What the displacement or force column says the test moves by, and that header cell
    // (motionMismatch tells whether a direction may take it).
    MeasuredMotion motion = MeasuredMotion::Unstated;
    std::string motionColumn;
};

// Reads CSV text with the measured importer's column rules (readHeaderRoles: the mapping,
// then names and aliases, then units; units in the header or a units row under it; ',', ';'
// or tab; decimal comma with ';'; '#' comments, metadata lines before the header, UTF-8 BOM).
// Needs displacement and force columns; a time column is not needed (rows are taken in file
// order). InputError with source, line and column for a missing column, a cell that is not
// a number, fewer than 3 rows, a deflection range of zero, or a curve whose force does not
// rise with the deflection.
StaticCurveImport importStaticCurve(const std::string& text, const std::string& sourceName,
                                    const ColumnMapping& mapping = {});
StaticCurveImport importStaticCurveFile(const std::string& path, const ColumnMapping& mapping = {});

// The monotone runs of a deflection record: [begin, end) sample ranges between reversals,
// a reversal counted only once the deflection has come back by more than `hysteresisMm`
// (noise on a turning point is not a reversal).
struct DeflectionRun {
    std::size_t begin = 0, end = 0;
    bool increasing = true;
};
std::vector<DeflectionRun> deflectionRuns(const std::vector<double>& deflectionMm,
                                          double hysteresisMm);

// The centre line of a loop: at `points` deflections evenly over the range both directions
// cover, the mean of the loading and the unloading branches' forces there (each read by a
// local least-squares parabola through its samples within one grid step, so noise averages out);
// then made strictly increasing in force (pool-adjacent-violators, ties nudged apart). Empty when
// the record has no run of each direction.
std::vector<ElasticPoint> loopCentreLine(const std::vector<double>& deflectionMm,
                                         const std::vector<double>& forceN,
                                         int points = kStaticTablePoints);
// A single branch's table: its samples sorted by deflection, averaged (local parabola
// fits) onto `points` evenly spaced deflections when there are more than 2*points samples,
// made strictly increasing as above.
std::vector<ElasticPoint> branchTable(const std::vector<double>& deflectionMm,
                                      const std::vector<double>& forceN,
                                      int points = kStaticTablePoints);

// An elastic curve as a table: `points` evenly spaced deflections over [-rangeMm, rangeMm]
// and the curve's force there (what the designer starts a table from when the user switches
// a polynomial curve to a table). Empty for a range that is not positive.
std::vector<ElasticPoint> sampledTable(const ElasticParameters& curve, double rangeMm,
                                       int points = 21);

}  // namespace bushing::core
