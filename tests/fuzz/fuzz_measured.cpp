// Fuzz target: the measured-data importer (importMeasured): test-rig time series and
// dynamic-stiffness tables.
// Invariants of accepted data: loops have equal-length finite columns with strictly
// increasing time, a positive finite frequency, a steady range inside the record, and a
// finite analysis (K*, loss angle, energy, amplitude); table points are finite with a
// positive frequency; column scales are finite and positive.
#include <cmath>

#include "bushing/core/measured/measured.hpp"
#include "fuzz_support.hpp"

using namespace bushing::core;
using bushing::fuzz::violated;

namespace {

void finite(double v, const std::string& what) {
    if (!std::isfinite(v)) violated("fuzz_measured", "accepted data gives non-finite " + what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    MeasuredData m;
    try {
        m = importMeasured(bushing::fuzz::asText(data, size), "fuzz.csv");
    } catch (const InputError&) {
        return 0;
    }
    for (const DetectedColumn& c : m.columns)
        if (!(std::isfinite(c.scale) && c.scale > 0.0))
            violated("fuzz_measured",
                     "column '" + c.header + "' has scale " + std::to_string(c.scale));
    if (m.kind == MeasuredData::Kind::Table) {
        if (m.table.empty()) violated("fuzz_measured", "accepted an empty table");
        for (const StiffnessPoint& p : m.table) {
            finite(p.frequencyHz, "frequency");
            finite(p.amplitudeMm, "amplitude");
            finite(p.kDynNPerMm, "stiffness");
            finite(p.lossAngleDeg, "loss angle");
            if (!(p.frequencyHz > 0.0))
                violated("fuzz_measured",
                         "table point with frequency " + std::to_string(p.frequencyHz));
        }
        return 0;
    }
    if (m.loops.empty()) violated("fuzz_measured", "accepted a time series without loops");
    for (const MeasuredLoop& l : m.loops) {
        const std::size_t n = l.timeS.size();
        if (n < 2 || l.displacementMm.size() != n || l.forceN.size() != n)
            violated("fuzz_measured", "ragged loop columns");
        for (std::size_t i = 0; i < n; ++i) {
            finite(l.timeS[i], "time");
            finite(l.displacementMm[i], "displacement");
            finite(l.forceN[i], "force");
            if (i > 0 && !(l.timeS[i] > l.timeS[i - 1]))
                violated("fuzz_measured", "time does not increase");
        }
        if (!(l.frequencyHz > 0.0) || !std::isfinite(l.frequencyHz))
            violated("fuzz_measured", "loop frequency " + std::to_string(l.frequencyHz));
        if (!(l.steadyBegin <= l.steadyEnd && l.steadyEnd < n))
            violated("fuzz_measured", "steady range outside the record");
        finite(l.amplitudeMm, "amplitude");
        finite(l.offsetMm, "offset");
        finite(l.harmonic.kStarNPerMm.real(), "K*");
        finite(l.harmonic.kStarNPerMm.imag(), "K*");
        finite(l.harmonic.lossAngleDeg, "loss angle");
        finite(l.harmonic.energyNmm, "energy");
        finite(l.secantStiffnessNPerMm, "secant stiffness");
        finite(l.peakForceN, "peak force");
        if (l.periodTimeS.size() != l.periodDisplacementMm.size())
            violated("fuzz_measured", "ragged reconstructed period");
        for (double v : l.periodDisplacementMm) finite(v, "reconstructed displacement");
    }
    return 0;
}
