// bushing-cli's simulation commands: loop, sweep, simulate, runin. Each CSV carries its
// columns' units in the header (recordCsvHeader); the summary goes beside it.
#include <cstdio>
#include <cstdlib>

#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/core/evaluation/runin.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/measured/measured.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"
#include "command.hpp"
#include "support.hpp"

namespace bushing::cli {

using namespace bushing::core;

namespace {

// The defaults of loop and sweep (in the code and the help alike).
constexpr int kLoopCycles = 1;
constexpr int kLoopPoints = 1024;
constexpr int kSweepPoints = 50;

int cmdLoop(const Args& a, std::ostream& out, std::ostream& err) {
    const Loaded l = loadFor(a);
    const Units u = unitsOf(l.direction);
    const double amp = a.number("amplitude", std::nullopt);
    const double freq = a.number("frequency", std::nullopt);
    const int cycles = a.integer("cycles", kLoopCycles, 1, 1000);
    const int points = a.integer("points", kLoopPoints, 16, 1 << 20);
    const Model m(calibrated(l, a.positional[0]));
    const LoopResult r = simulateSteadyLoop(m, amp, freq, points);
    std::string csv = recordCsvHeader(l.direction);
    const std::size_t np = r.timeS.size() - 1;
    for (int c = 0; c < cycles; ++c) {
        for (std::size_t k = (c == 0 ? 0 : 1); k <= np; ++k)
            csv += n(r.timeS[k] + c / freq) + "," + n(r.displacementMm[k]) + "," + n(r.forceN[k]) +
                   "\n";
    }
    const auto outPath = a.opt("out");
    const bool csvToStdout = outPath && *outPath == "-";
    if (outPath && !csvToStdout) writeFileAtomically(*outPath, csv);
    const double energy = r.harmonic.energyNmm * u.energyFactor;  // N*mm
    if (a.flag("json")) {
        if (csvToStdout) throw UsageError("--json and --out - both write to standard output");
        ojson j = {{"direction", directionName(l.direction)},
                   {"amplitude", amp},
                   {"frequency_hz", freq},
                   {"k_dyn", r.harmonic.kDynNPerMm},
                   {"loss_angle_deg", r.harmonic.lossAngleDeg},
                   {"energy", energy},
                   {"k_storage", r.harmonic.kStarNPerMm.real()},
                   {"k_loss", r.harmonic.kStarNPerMm.imag()},
                   {"peak_force", r.peakForceN},
                   {"closure_error", r.closureErrorN},
                   {"points", static_cast<int>(np)},
                   {"units", unitsJson(u)}};
        out << j.dump(2) << "\n";
    } else {
        if (!outPath || csvToStdout) out << csv;
        (outPath && !csvToStdout ? out : err)
            << "# loop at x0 = " << n(amp) << " " << u.d.displacement << ", f = " << n(freq)
            << " Hz: K_dyn = " << fixed(r.harmonic.kDynNPerMm, 3) << " " << u.d.stiffness
            << ", loss angle = " << fixed(r.harmonic.lossAngleDeg, 4)
            << " deg, energy = " << fixed(energy, 4) << " " << kEnergyUnit
            << ", peak force = " << fixed(r.peakForceN, 3) << " " << u.d.force << "\n";
    }
    return 0;
}

// A sweep's frequencies: log-spaced, each rounded to 12 significant digits so the file
// shows 1 Hz and not 0.9999999999999999 (the model is evaluated at the printed value).
std::vector<double> sweepFrequencies(double fmin, double fmax, int points) {
    std::vector<double> f = logSpace(fmin, fmax, points);
    for (double& v : f) {
        char b[32];
        std::snprintf(b, sizeof b, "%.12g", v);
        v = std::strtod(b, nullptr);
    }
    return f;
}

int cmdSweep(const Args& a, std::ostream& out, std::ostream& err) {
    const Loaded l = loadFor(a);
    const Units u = unitsOf(l.direction);
    const double amp = a.number("amplitude", std::nullopt);
    const double fmin = a.number("fmin", std::nullopt);
    const double fmax = a.number("fmax", std::nullopt);
    if (!(fmax > fmin)) throw UsageError("--fmax must exceed --fmin");
    const int points = a.integer("points", kSweepPoints, 2, 100000);
    const std::string method = a.opt("method").value_or("frequency");
    if (method != "frequency" && method != "time")
        throw UsageError("--method: expected 'frequency' or 'time', got '" + method + "'");
    const Model m(calibrated(l, a.positional[0]));
    const auto freqs = sweepFrequencies(fmin, fmax, points);
    const auto pts =
        method == "time" ? frequencySweepTimeDomain(m, amp, freqs) : frequencySweep(m, amp, freqs);
    // the amplitude a column of its own: the file is a stiffness table the importer reads
    std::string csv = csvHeader({{"amplitude", u.d.displacement},
                                 {"frequency", "Hz"},
                                 {"k_dyn", u.d.stiffness},
                                 {"loss_angle", "deg"}});
    for (const auto& p : pts)
        csv += n(amp) + "," + n(p.frequencyHz) + "," + n(p.kDynNPerMm) + "," + n(p.lossAngleDeg) +
               "\n";
    writeOutput(a.opt("out"), csv, out);
    (toStdout(a.opt("out")) ? err : out)
        << "# sweep of direction " << directionName(l.direction) << " at x0 = " << n(amp) << " "
        << u.d.displacement << ", " << points << " frequencies from " << n(fmin) << " to "
        << n(fmax) << " Hz (" << method << " domain)\n";
    return 0;
}

int cmdSimulate(const Args& a, std::ostream& out, std::ostream& err) {
    const Loaded l = loadFor(a);
    const auto input = a.opt("input");
    if (!input) throw UsageError("missing --input DISP.csv");
    const ImportOptions imports = importOptions(a);
    const DisplacementHistory h = readDisplacementCsv(*input, imports.mapping, imports.headerLine);
    if (const std::string why = motionMismatch(h.motion, h.motionColumn, l.direction); !why.empty())
        throw InputError(*input, h.headerLine, h.displacementColumn, "", why);
    const Model m(calibrated(l, a.positional[0]));
    const auto f = simulateHistory(m, h.timeS, h.displacementMm);
    std::string csv = recordCsvHeader(l.direction);
    for (std::size_t k = 0; k < f.size(); ++k)
        csv += n(h.timeS[k]) + "," + n(h.displacementMm[k]) + "," + n(f[k]) + "\n";
    writeOutput(a.opt("out"), csv, out);
    // how the spring-pot ran (core springPotMethodNote), beside the file rather than in it
    if (const std::string note = springPotMethodNote(springPotMethodFor(m, h.timeS)); !note.empty())
        (toStdout(a.opt("out")) ? err : out) << "# " << note << "\n";
    return 0;
}

// `runin`: the loop from rest (core/runin.hpp), per cycle and summed up.
// (Its texts say "1 %": the core's tolerances of the run-in and of the friction check.)
static_assert(kRunInKDynTolerance == 0.01 && kFrictionRunInTolerance == 0.01);
int cmdRunIn(const Args& a, std::ostream& out, std::ostream& err) {
    const Loaded l = loadFor(a);
    const Units u = unitsOf(l.direction);
    RunInRequest q;
    q.direction = l.direction;
    q.amplitudeMm = a.number("amplitude", 0.0, false);
    q.frequencyHz = a.number("frequency", 0.0, false);
    if (a.opt("amplitude") && !(q.amplitudeMm > 0.0))
        throw UsageError("--amplitude: must be positive");
    if (a.opt("frequency") && !(q.frequencyHz > 0.0))
        throw UsageError("--frequency: must be positive");
    q.cycles = a.integer("cycles", kDefaultRunInCycles, 1, kMaxRunInCycles);
    if (const auto s = a.opt("start")) {
        const std::optional<RunInStart> start = runInStartFromName(*s);
        if (!start)
            throw UsageError("--start: expected 'centre' or 'turning-point', got '" + *s + "'");
        q.start = *start;
    }
    const RunIn r = runInFromRest(l.rubber, q);
    if (!r.ok()) {
        (void)calibrated(l,
                         a.positional[0]);  // the calibration's errors, as every command has them
        std::string msg;
        for (const Issue& i : r.issues)
            msg += (msg.empty() ? "" : "; ") + formatIssueIn(i, l.direction);
        throw UsageError(msg);
    }
    const auto outPath = a.opt("out");
    const bool recordToStdout = outPath && *outPath == "-";
    if (recordToStdout && a.flag("json"))
        throw UsageError("--json and --out - both write to standard output");
    if (outPath) {
        std::string csv = recordCsvHeader(l.direction);
        for (std::size_t k = 0; k < r.timeS.size(); ++k)
            csv += n(r.timeS[k]) + "," + n(r.displacementMm[k]) + "," + n(r.forceN[k]) + "\n";
        writeOutput(outPath, csv, out);
    }
    const std::string motion =
        (r.start == RunInStart::Centre ? "x = " + n(r.amplitudeMm) + " sin(2 pi f t)"
                                       : "x = -" + n(r.amplitudeMm) + " cos(2 pi f t)") +
        " " + u.d.displacement + ", f = " + n(r.frequencyHz) + " Hz";
    std::string summary;
    if (r.cyclesToSteady)
        summary = "K_dyn within 1 % of steady after " + std::to_string(*r.cyclesToSteady) +
                  (*r.cyclesToSteady == 1 ? " cycle (" : " cycles (") + sig(*r.timeToSteadyS(), 3) +
                  " s at " + n(r.frequencyHz) + " Hz)";
    else
        summary = "K_dyn not within 1 % of steady in " + std::to_string(r.cycles.size()) +
                  " cycles: run more (--cycles)";
    const std::string peak = fixed(r.steady.peakForceN, 1) + " " + u.d.force;
    const std::string loop = r.loopCyclesToSteady
                                 ? "the loop itself within 1 % of the steady peak force (" + peak +
                                       ") after " + std::to_string(*r.loopCyclesToSteady) +
                                       (*r.loopCyclesToSteady == 1 ? " cycle (" : " cycles (") +
                                       sig(*r.loopTimeToSteadyS(), 3) + " s)"
                                 : "the loop itself not within 1 % of the steady peak force (" +
                                       peak + ") in " + std::to_string(r.cycles.size()) +
                                       " cycles (it still drifts: mean force)";
    std::string friction;
    if (r.frictionOnlyCycles && *r.frictionOnlyCycles > 0)
        friction =
            "the friction element alone, from rest at a turning point: within 1 % of its "
            "steady peak force after " +
            std::to_string(*r.frictionOnlyCycles) + " cycles";
    else if (!r.frictionOnlyCycles)
        friction =
            "the friction element alone, from rest at a turning point: not within 1 % of "
            "its steady peak force in " +
            std::to_string(r.cycles.size()) + " cycles";
    if (a.flag("json")) {
        ojson cycles = ojson::array();
        for (const RunInCycle& c : r.cycles)
            cycles.push_back({{"cycle", c.number},
                              {"k_dyn", c.harmonic.kDynNPerMm},
                              {"k_dyn_deviation_pct", 100.0 * c.kDynDeviation},
                              {"loss_angle_deg", c.harmonic.lossAngleDeg},
                              {"loss_angle_difference_deg", c.lossAngleDifferenceDeg},
                              {"mean_force", c.meanForceN},
                              {"max_force_difference", c.forceDifferenceN},
                              {"energy", c.harmonic.energyNmm * u.energyFactor}});
        ojson j = {
            {"direction", directionName(l.direction)},
            {"start", runInStartName(r.start)},
            {"amplitude", r.amplitudeMm},
            {"frequency_hz", r.frequencyHz},
            {"points_per_cycle", r.pointsPerCycle},
            {"tolerance_pct", 100.0 * r.tolerance},
            {"cycles_to_steady", r.cyclesToSteady ? ojson(*r.cyclesToSteady) : ojson()},
            {"time_to_steady_s", r.cyclesToSteady ? ojson(*r.timeToSteadyS()) : ojson()},
            {"loop_cycles_to_steady",
             r.loopCyclesToSteady ? ojson(*r.loopCyclesToSteady) : ojson()},
            {"friction_only_cycles", r.frictionOnlyCycles ? ojson(*r.frictionOnlyCycles) : ojson()},
            {"steady",
             {{"k_dyn", r.steady.harmonic.kDynNPerMm},
              {"loss_angle_deg", r.steady.harmonic.lossAngleDeg},
              {"peak_force", r.steady.peakForceN}}},
            {"cycles", cycles},
            {"units", unitsJson(u)}};
        if (!r.note.empty()) j["note"] = r.note;
        out << j.dump(2) << "\n";
        return 0;
    }
    std::ostream& table = recordToStdout ? err : out;
    table << "# run-in from rest at the "
          << (r.start == RunInStart::Centre ? "centre" : "turning point") << ", direction "
          << directionName(l.direction) << ", routine " << routineName(l.rubber.routine) << ": "
          << motion << "\n";
    if (!r.note.empty()) table << "# " << r.note << "\n";
    table << "# direction " << directionName(l.direction) << ": k_dyn in " << u.d.stiffness
          << ", dk in %, loss angle and its difference in deg, mean force and max force "
             "difference in "
          << u.d.force << "\n"
          << "cycle,k_dyn,dk_pct,loss_angle_deg,d_loss_deg,mean_force,max_force_difference\n";
    for (const RunInCycle& c : r.cycles)
        table << c.number << "," << fixed(c.harmonic.kDynNPerMm, 3) << ","
              << fixed(100.0 * c.kDynDeviation, 3) << "," << fixed(c.harmonic.lossAngleDeg, 4)
              << "," << fixed(c.lossAngleDifferenceDeg, 4) << "," << fixed(c.meanForceN, 3) << ","
              << fixed(c.forceDifferenceN, 3) << "\n";
    table << "steady," << fixed(r.steady.harmonic.kDynNPerMm, 3) << ",,"
          << fixed(r.steady.harmonic.lossAngleDeg, 4) << ",,,\n";
    table << "# " << summary << "\n# " << loop << "\n";
    if (!friction.empty()) table << "# " << friction << "\n";
    return 0;
}

}  // namespace

std::vector<CommandSpec> simulationCommands() {
    const std::string design = "the design file (bushing-design JSON)";
    return {
        {"loop",
         "DESIGN",
         design,
         "the steady loop at X0 and HZ as CSV (time [s],displacement [mm],force [N];\n"
         "rotational: angle [deg], torque [N*mm]); the summary (K_dyn, loss angle, energy\n"
         "per cycle in N*mm, peak force) on stdout, on stderr when the CSV is",
         {{"amplitude", "X0", "the amplitude, mm (rotational: deg)", true},
          {"frequency", "HZ", "the frequency, Hz", true},
          directionOption(),
          routineOption(),
          {"cycles", "N", "periods written (default " + std::to_string(kLoopCycles) + ")"},
          {"points", "N", "samples a period (default " + std::to_string(kLoopPoints) + ")"},
          {"out", "FILE.csv|-", "the CSV's file (default: stdout)"},
          jsonOption()},
         cmdLoop},
        {"sweep",
         "DESIGN",
         design,
         "K_dyn and loss angle over log-spaced frequencies as CSV (amplitude, frequency,\n"
         "k_dyn, loss_angle, each with its unit): a stiffness table compare reads back",
         {{"amplitude", "X0", "the amplitude, mm (rotational: deg)", true},
          {"fmin", "HZ", "the lowest frequency, Hz", true},
          {"fmax", "HZ", "the highest frequency, Hz", true},
          directionOption(),
          routineOption(),
          {"points", "N", "frequencies (default " + std::to_string(kSweepPoints) + ")"},
          {"method", "frequency|time",
           "the equivalent-linear model (default) or steady time-domain loops"},
          {"out", "FILE.csv|-", "the CSV's file (default: stdout)"}},
         cmdSweep},
        {"simulate",
         "DESIGN",
         design,
         "the force for a displacement history, as CSV (time, displacement, force with\n"
         "their units); the input's header as the measured importer reads it: time and\n"
         "displacement columns with units, e.g. 'time [ms]', 'displacement [m]'",
         {{"input", "DISP.csv", "the displacement history", true},
          directionOption(),
          routineOption(),
          {"out", "FORCE.csv|-", "the CSV's file (default: stdout)"},
          columnsOption(),
          headerLineOption()},
         cmdSimulate},
        {"runin",
         "DESIGN",
         design,
         "the first N cycles from rest, as a solver starts: K_dyn, loss angle and mean\n"
         "force per cycle, and the cycles until K_dyn is within 1 % of the steady loop's\n"
         "(defaults: the direction's reference loop)",
         {{"amplitude", "X0", "the amplitude, mm (rotational: deg; default: the reference)"},
          {"frequency", "HZ", "the frequency, Hz (default: the reference loop's)"},
          directionOption(),
          routineOption(),
          {"cycles", "N",
           "cycles from rest (default " + std::to_string(kDefaultRunInCycles) + ", at most " +
               std::to_string(kMaxRunInCycles) + ")"},
          {"start", "centre|turning-point", "where the motion starts (default centre)"},
          {"out", "FILE.csv|-", "the force record from rest as CSV"},
          jsonOption()},
         cmdRunIn},
    };
}

}  // namespace bushing::cli
