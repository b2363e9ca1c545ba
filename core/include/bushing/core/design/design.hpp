#pragma once
// The design file (JSON, one file per bushing), format version 1 or 2:
//   {"format": "bushing-design", "version": 2, "name": "...", "comment": <any JSON>,
//    "directions": {
//      "x": {"type": "rubber", "routine": "exact" | "qs-phase" | "kmax" | "original" |
//                                       "variable-frequency" | "fractional-kv",
//            "calibration": {...}, "elastic": {...}, "viscous": {"branches": n},
//            "origins": {"calibration.k_dyn": {"origin": "assumed", "note": "..."}, ...}},
//      "y": {"same_as": "x"},                      (the same bushing, same kind only)
//      "z": {"type": "linear", "linear": {"k", and "c" or "loss_angle_deg" + "frequency_hz"}},
//      "rz": {"type": "hydro", "hydro": {...}},
//      ... any direction may carry a "comment"},
//    "measured": [{"path": "...", "visible": true, "direction": "x",
//                  "mapping": {<role>: <column name>}, "units": {<role>: <unit>}}]}
// The keys of the calibration, elastic, viscous, linear and hydro blocks, their units
// and ranges are the rows of inputs.hpp (one row per key); missing keys take the
// defaults of DirectionDesign. Directions not listed are not modelled. "origins" (optional)
// says where inputs came from (InputOrigin: "read-off-data", "fitted", "assumed"); an input
// it does not list was entered, so files written before it read as entirely entered.
// Version 2 adds the elastic curve's kind (elastic.hpp): "elastic": {"kind":
// "polynomial-asymmetric", "k", "x1", ..., "x1_neg", ..., "kmax_neg"} or {"kind": "table",
// "table": [[deflection, force], ...], "scale_pos", "scale_neg"} (deflection in mm or deg,
// force in N or N*mm). A design whose curves are all the symmetric polynomial is written as
// version 1, which earlier versions of the tool read; version 1 files read as before.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/design/measured_columns.hpp"
#include "bushing/core/model/direction.hpp"
#include "bushing/core/support/errors.hpp"

namespace bushing::core {

struct Design {
    std::string name = "Front lower control arm bushing";
    // The modelled directions with their own inputs; iteration is in file order (x .. rz).
    std::map<Direction, DirectionDesign> directions;
    // {Y, X} means direction y is the same bushing as x (radial symmetry). The target is a
    // direction defined in `directions`, of the same kind (translational/rotational).
    std::map<Direction, Direction> sameAs;
    // Imported test data, remembered by path (relative paths are relative to the design
    // file's folder) and re-read on open; a missing file is reported, not fatal.
    struct MeasuredReference {
        std::string path;
        ColumnMapping mapping;  // empty names: found by alias
        ColumnUnits units;      // empty: the headers' units
        bool visible = true;
        // The direction the tests were run in; the designer overlays only the data of the
        // direction being edited. Written to the file only when not x.
        Direction direction = Direction::X;
    };
    std::vector<MeasuredReference> measured;
    // The `comment` values of the file (top level: key ""; a direction: its name), kept as
    // JSON text so that saving writes back what the user wrote, whatever its type.
    std::map<std::string, std::string> commentsJson;
};

// The path of a measured-data reference as seen from the working directory.
std::string resolveMeasuredPath(const std::string& designPath, const std::string& referencePath);
// The path to store for a measured file: relative to the design file's folder when both
// are on the same root, else the absolute path (also when the design has no path yet).
std::string measuredReferencePath(const std::string& designPath, const std::string& filePath);
// The references of `d` as they must be written into a design saved at `toDesignPath`
// when they were relative to `fromDesignPath` (empty: not saved yet, paths absolute or
// relative to the working directory): each file keeps pointing at the same file.
Design rebaseMeasuredReferences(Design d, const std::string& fromDesignPath,
                                const std::string& toDesignPath);

// Every modelled direction with same_as resolved (copies of the targets), in file order.
std::vector<std::pair<Direction, DirectionDesign>> modelledDirections(const Design& d);
Design defaultDesign();
std::string defaultDesignJson();  // the file in resources/, as built into the library

constexpr int kDesignFormatVersion = 2;  // the newest version this tool reads and writes
// The version `d` is written as: 1 when every curve is the symmetric polynomial, else 2.
int designFormatVersion(const Design& d);

// Throws InputError naming source, line/column (syntax) or key path (content).
Design parseDesign(const std::string& text, const std::string& sourceName);
Design loadDesign(const std::string& path);
std::string designToJson(const Design& d);
// Atomic: writes a temporary beside `path` and renames it; the previous file survives
// any failure. Throws InputError on failure.
void saveDesign(const Design& d, const std::string& path);

}  // namespace bushing::core
