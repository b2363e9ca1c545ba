#pragma once
// The FIELD statements (.adm fragment) that carry a design's par-lists to the solver.
#include <string>

#include "bushing/core/design/design.hpp"
#include "bushing/core/export/par_list.hpp"

namespace bushing::core {

// Now, ISO 8601 UTC to the second ("2026-12-18T22:50:00Z"): the exports' timestamp when
// none is given, and the datasheet's issue date.
std::string utcTimestampNow();

// ---- FIELD statements (.adm fragment) ----
struct FieldExportOptions {
    int fieldId = 1;  // FIELD id of the first modelled direction; the others follow
    int iMarker = 1;
    int jMarker = 2;
    std::string library = "bushing_fiesub";
    std::string routine = "Fiesub";
    UnitSystem units = UnitSystem::MmNS;
    std::string timestamp;  // ISO 8601; empty: now (UTC)
    // false: the par-list in FUNCTION = USER(...) (continued across lines when long);
    // true: the par-list in ARRAY/id, IC, NUMBERS = ... (a value list, which continues on
    // comma lines by the value-list rule) with the FIELD's own id, and the FIELD carrying
    // only USER(0, id): kParListInArray, then the ARRAY's id (the library reads it with
    // the Adams utility c_gtaray)
    bool parListInArray = false;
};
inline constexpr double kParListInArray = 0.0;  // USER(1) of a FIELD whose list is an ARRAY

// One FIELD per modelled direction between the same markers. Throws InputError listing
// the validity errors if the design cannot be calibrated.
std::string exportFieldStatements(const Design& d, const FieldExportOptions& o);

}  // namespace bushing::core
