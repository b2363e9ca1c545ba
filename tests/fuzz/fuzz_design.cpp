// Fuzz target: the design-file reader (parseDesign).
// Invariant: a design that parses re-serialises (designToJson) to JSON that parses again
// to the same JSON, and every value read lies in its documented range.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "fuzz_support.hpp"

using namespace bushing::core;
using bushing::fuzz::violated;

namespace {

void checkRanges(const Design& d) {
    if (d.directions.empty()) violated("fuzz_design", "accepted a design without directions");
    for (const auto& [direction, r] : d.directions) {
        const std::string name = directionName(direction);
        const CalibrationInputs& c = r.calibration;
        const ElasticParameters& e = r.elastic;
        for (double v : {c.frequencyHz, c.qsFrequencyHz, c.amplitudeMm, c.kQsNPerMm, c.kDynNPerMm,
                         c.ffmaxN, c.kmaxFrictionNPerMm, e.kNPerMm, e.x2Mm, e.kmaxNPerMm})
            if (!(std::isfinite(v) && v > 0.0))
                violated("fuzz_design", name + ": accepted a non-positive value");
        for (double v : {e.x1Mm, e.c1NPerMm3, e.c2NPerMm3})
            if (!(std::isfinite(v) && v >= 0.0))
                violated("fuzz_design", name + ": accepted a negative value");
        for (double v : {c.phaseQsDeg, c.phaseDynDeg})
            if (!(v > 0.0 && v < 90.0))
                violated("fuzz_design", name + ": accepted a phase outside (0, 90)");
        for (double v : {e.x2NegMm, e.kmaxNegNPerMm, e.scalePos, e.scaleNeg})
            if (!(std::isfinite(v) && v > 0.0))
                violated("fuzz_design", name + ": accepted a non-positive value");
        for (double v : {e.x1NegMm, e.c1NegNPerMm3, e.c2NegNPerMm3})
            if (!(std::isfinite(v) && v >= 0.0))
                violated("fuzz_design", name + ": accepted a negative value");
        for (const ElasticPoint& p : e.table)
            if (!(std::isfinite(p.deflectionMm) && std::isfinite(p.forceN)))
                violated("fuzz_design", name + ": accepted a non-finite table point");
        if (r.viscousBranches < 2 || r.viscousBranches > 40)  // the documented 2..40
            violated("fuzz_design",
                     name + ": accepted branches " + std::to_string(r.viscousBranches));
    }
}

}  // namespace

// Inputs up to 256 kB, whatever -max_len the command line gives below that (CI runs every
// target with 8192): a design nested 100,000 deep, or with long strings, needs that much
// room, and the reader must refuse it before anything recurses. libFuzzer calls this
// before it parses its flags; the last -max_len given wins.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    constexpr long kMaxLen = 256 * 1024;
    static std::vector<char*> args;
    static char flag[] = "-max_len=262144";
    long given = 0;
    for (int i = 1; i < *argc; ++i)
        if (std::strncmp((*argv)[i], "-max_len=", 9) == 0) given = std::atol((*argv)[i] + 9);
    if (given >= kMaxLen) return 0;
    args.assign(*argv, *argv + *argc);
    args.push_back(flag);
    args.push_back(nullptr);
    *argc = static_cast<int>(args.size()) - 1;
    *argv = args.data();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Design d;
    try {
        d = parseDesign(bushing::fuzz::asText(data, size), "fuzz.json");
    } catch (const InputError&) {
        return 0;  // refused with a message: expected
    }
    checkRanges(d);
    const std::string once = designToJson(d);
    Design again;
    try {
        again = parseDesign(once, "roundtrip.json");
    } catch (const InputError& e) {
        violated("fuzz_design",
                 std::string("the re-serialised design does not parse: ") + e.what());
    }
    const std::string twice = designToJson(again);
    if (twice != once)
        violated("fuzz_design", "round trip changed the design:\n" + once + "\nbecame\n" + twice);
    return 0;
}
