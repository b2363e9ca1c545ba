// Fuzz target: the FIESUB par-list decoder (decodeParList), the first thing the solver
// library runs on a FIELD's USER(...) constants.
// Input forms (first byte):
//   even: the rest is the par-list itself, raw little-endian doubles (any length);
//   odd:  patches applied to a valid exported par-list (mm-N-s): the next byte picks a
//         rubber, hydro or linear one, then 3 bytes per patch (constant index, operation,
//         argument) plus 8 bytes for operation 0.
// The par-list goes to FieldInstance, the library's evaluator, which decodes it with
// decodeParList (InputError for a bad list: expected). Invariants of an accepted list:
// every model parameter finite, the realised Maxwell network made of finite positive
// springs and dampers (finite positive relaxation times) and a finite non-negative
// parallel damper, and a short run (steps of 1e-6 .. 1e-1 s, displacements up to 10 x2)
// gives finite forces and partials.
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/export/adams.hpp"
#include "field_instance.hpp"
#include "fuzz_support.hpp"

using namespace bushing::core;
using bushing::adams::FieldInstance;
using bushing::fuzz::violated;

namespace {

// Valid exported par-lists to patch: rubber (x), hydro (z) and linear (rz).
const std::vector<std::vector<double>>& baseParLists() {
    static const std::vector<std::vector<double>> bases = [] {
        const Design d = parseDesign(R"({"format": "bushing-design", "version": 1, "directions": {
            "x": {"type": "rubber"},
            "z": {"type": "hydro", "hydro": {"k_static": 250, "peak_frequency_hz": 11,
                                             "peak_loss_angle_deg": 45, "k_high": 600}},
            "rz": {"type": "linear", "linear": {"k": 3e5, "c": 120}}}})",
                                     "fuzz bases");
        FieldExportOptions o;
        o.timestamp = "2026-01-01T00:00:00Z";
        std::vector<std::vector<double>> out;
        for (const AdmStatement& st : parseAdm(exportFieldStatements(d, o), "bases.adm"))
            out.push_back(st.userConstants);
        return out;
    }();
    return bases;
}

double readDouble(const std::uint8_t* p) {
    double v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

std::vector<double> patched(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return baseParLists().front();
    std::vector<double> par = baseParLists()[data[0] % baseParLists().size()];
    std::size_t i = 1;
    while (i + 3 <= size) {
        const std::size_t index = data[i] % par.size();
        const int op = data[i + 1] % 8;
        const int arg = static_cast<std::int8_t>(data[i + 2]);
        i += 3;
        double& v = par[index];
        switch (op) {
            case 0:
                if (i + 8 > size) return par;
                v = readDouble(data + i);
                i += 8;
                break;
            case 1:
                v *= std::pow(10.0, arg);
                break;
            case 2:
                v = arg;
                break;
            case 3:
                v = -v;
                break;
            case 4:
                v = 0.0;
                break;
            case 5: {
                const double special[] = {std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::infinity(),
                                          -std::numeric_limits<double>::infinity(),
                                          std::numeric_limits<double>::min(),
                                          std::numeric_limits<double>::denorm_min(),
                                          std::numeric_limits<double>::max(),
                                          -0.0,
                                          std::numeric_limits<double>::epsilon()};
                v = special[static_cast<unsigned>(arg) % 8];
                break;
            }
            case 6:
                v = std::nextafter(v, arg >= 0 ? std::numeric_limits<double>::infinity()
                                               : -std::numeric_limits<double>::infinity());
                break;
            default:
                v *= 1.0 + arg / 128.0;
                break;
        }
    }
    return par;
}

void requireFinite(double v, const char* what) {
    if (!std::isfinite(v))
        violated("fuzz_parlist", std::string("accepted par-list gives non-finite ") + what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    std::vector<double> par;
    if (data[0] % 2 == 0) {
        par.resize((size - 1) / sizeof(double));
        if (!par.empty()) std::memcpy(par.data(), data + 1, par.size() * sizeof(double));
    } else {
        par = patched(data + 1, size - 1);
    }
    // FieldInstance is what the solver library builds from a FIELD's constants: it decodes
    // them with decodeParList and realises the viscous network.
    std::optional<FieldInstance> field;
    try {
        field.emplace(par.data(), static_cast<int>(par.size()));
    } catch (const InputError&) {
        return 0;
    }
    const ModelParameters& p = field->modelUnitParameters();
    const int direction = field->direction();
    if (direction < 0 || direction > 5) violated("fuzz_parlist", "direction out of range");
    for (double v : {p.elastic.kNPerMm, p.elastic.x1Mm, p.elastic.x2Mm, p.elastic.c1NPerMm3,
                     p.elastic.c2NPerMm3, p.elastic.kmaxNPerMm, p.friction.ffmaxN, p.friction.x2Mm,
                     p.viscousLaw.alpha, p.viscousLaw.bNsAlphaPerMm})
        requireFinite(v, "model parameter");
    for (const MaxwellBranch& br : p.viscous.branches) {
        if (!(std::isfinite(br.kNPerMm) && br.kNPerMm > 0.0 && std::isfinite(br.cNsPerMm) &&
              br.cNsPerMm > 0.0))
            violated("fuzz_parlist",
                     "accepted par-list realises a branch with k = " + std::to_string(br.kNPerMm) +
                         ", c = " + std::to_string(br.cNsPerMm));
        const double tau = br.tauS();
        if (!(std::isfinite(tau) && tau > 0.0))
            violated("fuzz_parlist", "branch relaxation time not finite positive");
    }
    if (!(std::isfinite(p.viscous.cvNsPerMm) && p.viscous.cvNsPerMm >= 0.0))
        violated("fuzz_parlist", "parallel damper not finite non-negative");
    if (p.viscous.branches.size() > 40) violated("fuzz_parlist", "more than 40 branches");

    // A short run through the evaluator: calls 1e-6 .. 1e-1 s apart, displacements up to
    // 10 x2, the partials on every call, now and then a dependency pass (iflag = 1).
    const double reach = 10.0 * std::max(p.elastic.x2Mm, p.friction.x2Mm);
    double t = 0.0, disp[6] = {}, velo[6] = {}, out[6], dfddis[36], dfdvel[36];
    for (int k = 0; k < 40; ++k) {
        const double h = std::pow(10.0, -6.0 + 5.0 * ((k * 7) % 11) / 10.0);
        const double x = reach * std::sin(0.7 * k) * ((k % 5) / 4.0);
        velo[direction] = (x - disp[direction]) / h;
        disp[direction] = x;
        t += h;
        field->evaluate(t, disp, velo, true, k % 7 == 3 ? 1 : 0, out, dfddis, dfdvel);
        for (int i = 0; i < 6; ++i) requireFinite(out[i], "force");
        for (int i = 0; i < 36; ++i) {
            requireFinite(dfddis[i], "dF/dx");
            requireFinite(dfdvel[i], "dF/dv");
        }
    }
    return 0;
}
