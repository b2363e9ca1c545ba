// bushing-cli synthesize: SYNTHETIC example data from the model plus noise, in the layouts
// of rig software (core/synthetic.hpp), for trying the importer, compare and fit.
#include "bushing/core/measured/synthetic.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "command.hpp"
#include "support.hpp"

namespace bushing::cli {

using namespace bushing::core;

namespace {

constexpr double kNoise = 0.01;  // the default relative noise
constexpr int kSeed = 1;         // the default seed

int cmdSynthesize(const Args& a, std::ostream& out, std::ostream&) {
    const Loaded l = loadFor(a);
    (void)calibrated(l, a.positional[0]);
    const auto kind = a.opt("kind");
    if (!kind) throw UsageError("missing --kind loops|triangle|table");
    const auto outPath = a.opt("out");
    if (!outPath) throw UsageError("missing --out FILE");
    const double noise = a.number("noise", kNoise, false);
    if (noise < 0.0 || noise > 0.5) throw UsageError("--noise must lie between 0 and 0.5");
    const unsigned seed = static_cast<unsigned>(a.integer("seed", kSeed, 0, 1 << 30));
    std::string text;
    if (*kind == "loops") {
        SyntheticLoopSpec s;
        s.noise = noise;
        s.seed = seed;
        s.rotational = isRotational(l.direction);
        text = synthesizeLoopCsv(l.rubber, s);
    } else if (*kind == "triangle") {
        text = synthesizeTriangleCsv(l.rubber, 3.5, 10.0, 2, 5.0, noise, seed,
                                     isRotational(l.direction));
    } else if (*kind == "table") {
        text = synthesizeStiffnessTableCsv(l.rubber, {0.2, 0.5, 1.0, 1.5, 2.0},
                                           logSpace(0.1, 100.0, 13), noise, seed,
                                           isRotational(l.direction));
    } else {
        throw UsageError("--kind: expected loops, triangle or table");
    }
    writeFileAtomically(*outPath, text);
    out << "wrote " << *outPath << " (SYNTHETIC " << *kind << " data)\n";
    return 0;
}

}  // namespace

std::vector<CommandSpec> synthesizeCommands() {
    return {
        {"synthesize",
         "DESIGN",
         "the design file (bushing-design JSON)",
         "SYNTHETIC example data from the model plus noise",
         {{"kind", "loops|triangle|table",
           "sine loops, a constant-speed static test or a stiffness table", true},
          {"out", "FILE", "the file", true},
          {"noise", "F", "relative noise, 0 to 0.5 (default " + n(kNoise) + ")"},
          {"seed", "N", "the noise's seed (default " + std::to_string(kSeed) + ")"},
          directionOption(),
          routineOption()},
         cmdSynthesize},
    };
}

}  // namespace bushing::cli
