#pragma once
// The USER(...) par-list of a bushing FIELD: its layout, its unit systems, and the
// conversion of a design's model parameters into it and back (what the FIESUB library reads).
#include <optional>
#include <string>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/design/design.hpp"
#include "bushing/core/support/errors.hpp"

namespace bushing::core {

// Unit system of the exported numbers. Forces are N in both; lengths mm or m.
enum class UnitSystem { MmNS = 1, MNS = 2 };
std::optional<UnitSystem> unitSystemFromName(const std::string& s);  // "mm-N-s", "m-N-s"
std::string unitSystemName(UnitSystem u);

// ---- par-list layout, version 1 (documented in the README) ----
//  1 layout version (1)       2 model code (1 = rubber)     3 routine code (1 exact,
//  2 qs-phase, 3 kmax, 4 original, 6 fractional-kv: informational; 5 variable-frequency:
//  the solver runs the on-line-frequency branch instead of the network)   4 direction (1..6)
//  5 unit system (1 mm-N-s, 2 m-N-s)
//  6 K [N/L]   7 x1 [L]   8 x2 [L]   9 c1 [N/L^3]   10 c2 [N/L^3]   11 Kmax [N/L]
// 12 Ffmax [N]   13 friction x2 [L]
// 14 alpha [-]   15 b [N s^alpha / L]   16 band low [Hz]   17 band high [Hz]
// 18 anchor [Hz]   19 branch count   20 tau margin
// L is the length unit (mm or m). The library realises the Maxwell branches from
// 14-20 with realizeFractionalLaw, bit for bit as the designer does.
// Model code 2 (linear, 7 constants): 1-5 as above (routine 0), 6 k [N/L], 7 c [N s/L].
// Model code 3 (hydro, 9 constants): 1-5 (routine 0), 6 k_static [N/L], 7 k_bulge [N/L],
//   8 track mass [N s^2/L], 9 track damping [N s/L].
//
// ---- layout version 2: the rubber model with another elastic curve kind ----
// Written only for a polynomial-asymmetric or table curve (a symmetric polynomial is still
// written as version 1, so that its lists are what they were). 1-20 as version 1 (USER(1)
// = 2; 6-11 are the positive side of an asymmetric polynomial, and are carried but not
// used for a table), then
// 21 elastic kind (2 polynomial-asymmetric, 3 table);
// kind 2 (26 constants): 22 x1_neg [L]  23 x2_neg [L]  24 c1_neg [N/L^3]  25 c2_neg [N/L^3]
//   26 Kmax_neg [N/L] (the negative side's, onsets on |x|; K shared);
// kind 3 (25 + 2n constants): 22 SPLINE id (0: none; the SPLINE holds the same curve,
//   resampled densely, which the library reads through c_akispl inside Adams)
//   23 scale_pos  24 scale_neg  25 n, the number of points (3 .. kMaxTablePoints)
//   26 .. 25+n the deflections [L], 26+n .. 25+2n the forces [N] of the table as designed
//   (unscaled: the library applies 23-24 as the designer does).
// A list longer than kMaxUserConstants (every table) goes in the ARRAY form
// (FieldExportOptions::parListInArray), which the exporter then forces.
inline constexpr int kParListVersion = 1;
inline constexpr int kParListVersionKinds = 2;
inline constexpr int kParListLength = 20;
inline constexpr int kParListLengthAsymmetric = 26;
inline constexpr int kParListTableHead = 25;  // constants before a table's points
inline constexpr int kMaxTablePoints = 2000;  // an ARRAY of at most 4025 values
inline constexpr int kParListLengthLinear = 7;
inline constexpr int kParListLengthHydro = 9;
inline constexpr int kMaxUserConstants = 30;

// Model parameters in a par-list's own unit system (ParList::units, the direction): length
// L = mm or m for x, y, z and rad for rx, ry, rz; force N, torque N*mm or N*m; time s. The
// fields keep ModelParameters' names (...Mm, ...NPerMm), which here stand for L and N/L (or
// the torque unit): a type of its own so that these numbers are never taken for the design's
// mm-N-s parameters. The solver library runs its Model on `values` as they are (the model
// is unit-covariant); converting them to mm and back would change its forces in the last bit.
struct ModelUnitParameters {
    ModelParameters values;
};

struct ParList {
    BushingType type = BushingType::Rubber;
    Routine routine = Routine::Exact;
    Direction direction = Direction::X;  // USER(4): 1 .. 6 for x .. rz
    UnitSystem units = UnitSystem::MmNS;
    int splineId = 0;                // a table's SPLINE statement (layout 2, USER(22)); 0: none
    ModelUnitParameters modelUnits;  // the constants as the par-list holds them, realised
};

// Converts design-unit model parameters (mm or deg, N or N*mm: calibrate()'s result) into
// `units` and lays them out. `splineId` is the SPLINE statement a table curve names
// (layout 2, USER(22); 0 for none, the library then interpolates the points itself).
std::vector<double> encodeParList(const ModelParameters& designParameters, Routine routine,
                                  Direction direction, UnitSystem units,
                                  BushingType type = BushingType::Rubber, int splineId = 0);
// The X and Y of the SPLINE statement that carries a table curve (`e`, design units, its
// scales applied) into `units`: the curve sampled between its points and zero finely enough
// that a C1 interpolant of the samples (Adams' Akima or cubic spline) departs from the curve
// by less than kSplineSampleTolerance of the table's peak force (the step bounds the linear
// interpolation error h^2 max|F''| / 8 on each cubic piece), and continued with the end
// slopes out to 10 times the table's span on each side, so that Adams' own extrapolation is
// never reached in a realistic travel.
struct SplineSamples {
    std::vector<double> x;  // [L], strictly increasing
    std::vector<double> y;  // [N] (or the torque unit)
};
inline constexpr double kSplineSampleTolerance = 1e-6;
SplineSamples tableSplineSamples(const ElasticParameters& e, Direction direction, UnitSystem units);

// Reads a par-list; InputError (key "USER(n)") for a wrong length, version, code or a
// value out of range. Realises the viscous network (in the par-list's units).
ParList decodeParList(const double* par, int npar);
// A decoded par-list's parameters in the design's units (mm or deg, N or N*mm): what
// encodeParList was given, to the rounding of the two conversions.
ModelParameters designUnitParameters(const ParList& p);

}  // namespace bushing::core
