// Fuzz target: the displacement-history CSV reader (parseDisplacementCsv).
// Invariants of an accepted file: at least 2 rows, equal column lengths, finite values,
// strictly increasing time; writing the history back as CSV (formatNumber) and reading it
// again gives the same numbers bit for bit.
#include <cmath>
#include <cstring>

#include "bushing/core/measured/csv.hpp"
#include "bushing/core/support/errors.hpp"
#include "fuzz_support.hpp"

using namespace bushing::core;
using bushing::fuzz::violated;

namespace {

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    DisplacementHistory h;
    try {
        h = parseDisplacementCsv(bushing::fuzz::asText(data, size), "fuzz.csv");
    } catch (const InputError&) {
        return 0;
    }
    if (h.timeS.size() < 2 || h.timeS.size() != h.displacementMm.size())
        violated("fuzz_csv", "accepted " + std::to_string(h.timeS.size()) + " times and " +
                                 std::to_string(h.displacementMm.size()) + " displacements");
    for (std::size_t i = 0; i < h.timeS.size(); ++i) {
        if (!std::isfinite(h.timeS[i]) || !std::isfinite(h.displacementMm[i]))
            violated("fuzz_csv", "non-finite value");
        if (i > 0 && !(h.timeS[i] > h.timeS[i - 1])) violated("fuzz_csv", "time does not increase");
    }
    std::string out = "time_s,displacement\n";
    for (std::size_t i = 0; i < h.timeS.size(); ++i)
        out += formatNumber(h.timeS[i]) + "," + formatNumber(h.displacementMm[i]) + "\n";
    DisplacementHistory back;
    try {
        back = parseDisplacementCsv(out, "roundtrip.csv");
    } catch (const InputError& e) {
        violated("fuzz_csv", std::string("the re-written history does not parse: ") + e.what());
    }
    if (back.timeS.size() != h.timeS.size())
        violated("fuzz_csv", "round trip changed the row count");
    for (std::size_t i = 0; i < h.timeS.size(); ++i)
        if (!sameBits(back.timeS[i], h.timeS[i]) ||
            !sameBits(back.displacementMm[i], h.displacementMm[i]))
            violated("fuzz_csv", "round trip changed row " + std::to_string(i + 1));
    return 0;
}
