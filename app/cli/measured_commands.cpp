// bushing-cli's measured-data commands: compare (the deviation table of a design against
// measured files) and fit (a design to them).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "bushing/core/design/design.hpp"
#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/fit/start_design.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/measured/measured.hpp"
#include "command.hpp"
#include "support.hpp"

namespace bushing::cli {

using namespace bushing::core;

namespace {

// The deviation table as JSON, in the direction's units (its `units` object; energies
// N*mm in both kinds of direction); a number that is not one (a deviation from a zero
// measurement) is null.
ojson deviationJson(const DeviationTable& t, Direction direction) {
    const Units u = unitsOf(direction);
    ojson rows = ojson::array();
    for (const auto& r : t.rows) {
        ojson j = {{"test", r.test},
                   {"kind", !r.timeSeries                ? "table"
                            : r.shape == LoopShape::Sine ? "sine"
                                                         : "triangle"},
                   {"amplitude", r.amplitudeMm},
                   {"frequency_hz", r.frequencyHz},
                   {"k_dyn_measured", r.measuredKDynNPerMm},
                   {"k_dyn_model", r.modelKDynNPerMm},
                   {"k_dyn_deviation_pct", r.kDynDeviationPct},
                   {"loss_angle_measured_deg", r.measuredLossDeg},
                   {"loss_angle_model_deg", r.modelLossDeg},
                   {"loss_angle_difference_deg", r.lossDifferenceDeg}};
        if (r.timeSeries) {
            j["energy_measured"] = r.measuredEnergyNmm * u.energyFactor;
            j["energy_model"] = r.modelEnergyNmm * u.energyFactor;
            j["energy_deviation_pct"] = r.energyDeviationPct;
            j["rms_force_error_pct_of_peak"] = r.rmsForceErrorPct;
            j["secant_stiffness_measured"] = r.measuredSecantNPerMm;
            j["secant_stiffness_model"] = r.modelSecantNPerMm;
        }
        rows.push_back(j);
    }
    ojson avg = ojson::array();
    for (const auto& a : t.byAmplitude)
        avg.push_back({{"amplitude", a.amplitudeMm},
                       {"tests", a.count},
                       {"mean_abs_k_dyn_deviation_pct", a.meanAbsKDynDeviationPct},
                       {"mean_abs_loss_angle_difference_deg", a.meanAbsLossDifferenceDeg}});
    return {{"direction", directionName(direction)},
            {"units", unitsJson(u)},
            {"rows", rows},
            {"by_amplitude", avg}};
}

// deviationTableIn: the table in the direction's units (core/direction_text.hpp).
int cmdCompare(const Args& a, std::ostream& out, std::ostream&) {
    if (a.positional.size() < 2) throw UsageError("expected DESIGN and at least one MEASURED.csv");
    Args da = a;
    da.positional = {a.positional[0]};
    const Loaded l = loadFor(da);
    (void)calibrated(l, a.positional[0]);
    const auto data = importAll({a.positional.begin() + 1, a.positional.end()}, a);
    checkMotion(data, l.direction);
    const DeviationTable t = compareWithMeasured(l.rubber, data);
    std::ostringstream text;
    if (a.flag("json")) {
        text << deviationJson(t, l.direction).dump(2) << "\n";
    } else {
        describeImports(data, text, l.direction);
        text << deviationTableIn(t, l.direction);
    }
    writeOutput(a.opt("out"), text.str(), out);
    return 0;
}

std::vector<FreeInput> parseFree(const std::string& list) {
    std::vector<FreeInput> out;
    std::size_t p = 0;
    while (p <= list.size()) {
        const auto comma = list.find(',', p);
        std::string item =
            list.substr(p, comma == std::string::npos ? std::string::npos : comma - p);
        p = comma == std::string::npos ? list.size() + 1 : comma + 1;
        if (item.empty()) continue;
        FreeInput f;
        const auto eq = item.find('=');
        f.key = item.substr(0, eq);
        if (f.key.find('.') == std::string::npos) f.key = "calibration." + f.key;
        if (eq != std::string::npos) {
            const std::string range = item.substr(eq + 1);
            const auto colon = range.find(':');
            if (colon == std::string::npos)
                throw UsageError("--free: bounds of '" + f.key + "' must read LO:HI");
            try {
                std::size_t used = 0;
                f.lower = std::stod(range.substr(0, colon), &used);
                f.upper = std::stod(range.substr(colon + 1), &used);
            } catch (const std::exception&) {
                throw UsageError("--free: bounds of '" + f.key + "' are not numbers: '" + range +
                                 "'");
            }
        }
        DirectionDesign probe;
        if (!designInput(probe, f.key))
            throw UsageError("--free: '" + f.key +
                             "' is not a design input (e.g. k_qs, phase_dyn_deg, elastic.k)");
        out.push_back(f);
    }
    return out;
}

struct StderrProgress : ProgressSink {
    std::ostream& err;
    int last = -1;
    explicit StderrProgress(std::ostream& e) : err(e) {}
    void progress(double f, const std::string& stage) override {
        const int pct = static_cast<int>(f * 100.0);
        if (pct / 10 != last / 10) err << "# fit: " << pct << " % (" << stage << ")\n";
        last = pct;
    }
    bool cancelRequested() override { return false; }
};

// fit --objective kv: eq 4.9 with the friction element's rate-independent loss, applied
// as a fractional-kv direction (fit.hpp applyKelvinVoigtFit).
int fitKelvinVoigt(const Args& a, Design& design, const std::string& designName,
                   Direction direction, const DirectionDesign& start, std::ostream& out) {
    if (a.opt("free"))
        throw UsageError("--free does not apply to --objective kv (it fits K, K'', b and alpha)");
    const auto data = importAll(a.positional, a);
    describeImports(data, out, direction);
    std::vector<StiffnessPoint> all = stiffnessPoints(data), points;
    if (auto am = a.opt("amplitude")) {
        const double x0 = a.number("amplitude", std::nullopt);
        for (const StiffnessPoint& p : all)
            if (sameAmplitude(x0, p.amplitudeMm)) points.push_back(p);
        if (points.empty())
            throw UsageError("--amplitude: no stiffness point within 5 % of " + *am + " mm");
    } else {
        points = all;
    }
    const KelvinVoigtFit fit = fitFractionalKelvinVoigt(points, KelvinVoigtForm::WithFriction);
    out << "start design: " << designName << ", direction " << directionName(direction) << "\n";
    out << "fractional Kelvin-Voigt fit (eq 4.9, K complex) to " << fit.points << " points at "
        << formatNumber(fit.amplitudeMm) << " mm:\n  K' = " << formatNumber(fit.kNPerMm)
        << " N/mm, K'' = " << formatNumber(fit.lossNPerMm)
        << " N/mm, b = " << formatNumber(fit.bNsAlphaPerMm)
        << " N*s^alpha/mm, alpha = " << formatNumber(fit.alpha) << ", residual "
        << formatNumber(fit.residual) << "\n";
    std::string note;
    const DirectionDesign fitted = applyKelvinVoigtFit(start, fit, &note);
    if (!note.empty()) out << "note: " << note << "\n";
    const std::vector<MeasuredData> used{[&] {
        MeasuredData m;
        m.source = "points";
        m.kind = MeasuredData::Kind::Table;
        m.table = points;
        return m;
    }()};
    out << "\nbefore (" << routineName(start.routine) << "):\n"
        << deviationTableIn(compareWithMeasured(start, used), direction);
    out << "\nafter (fractional-kv):\n"
        << deviationTableIn(compareWithMeasured(fitted, used), direction);
    const CalibrationInputs& c = fitted.calibration;
    out << "\ncalibration points of the fitted law: x0 " << formatNumber(c.amplitudeMm)
        << " mm, K_qs " << formatNumber(c.kQsNPerMm) << " N/mm, phi_qs "
        << formatNumber(c.phaseQsDeg) << " deg at " << formatNumber(c.qsFrequencyHz)
        << " Hz, K_dyn " << formatNumber(c.kDynNPerMm) << " N/mm, phi_dyn "
        << formatNumber(c.phaseDynDeg) << " deg at " << formatNumber(c.frequencyHz) << " Hz\n";
    if (auto o = a.opt("out")) {
        design.directions[direction] = fitted;
        design.name = design.name + " (fractional-kv fit)";
        saveDesign(design, *o);
        out << "wrote " << *o << "\n";
    }
    return 0;
}

// The fit's report on each freed input: start and fitted value, standard error, bounds.
void printDetermination(const FitProblem& prob, const FitResult& r, std::ostream& out) {
    DirectionDesign start = prob.start;
    out << "  input                         start        fitted   std. error        bounds\n";
    for (std::size_t i = 0; i < r.free.size(); ++i) {
        const FreeInput& f = r.free[i];
        const InputDetermination* d = i < r.determination.size() ? &r.determination[i] : nullptr;
        DirectionDesign fitted = r.design;
        std::string se = "-";
        if (d) {
            se = std::isfinite(d->standardError)
                     ? sig(d->standardError) +
                           (d->value != 0.0
                                ? " (" + percent(100.0 * d->standardError / std::abs(d->value)) +
                                      " %)"
                                : "")
                     : "not determined";
        }
        char line[256];
        std::snprintf(line, sizeof line, "  %-26s %12s  %12s  %-18s  %s .. %s%s\n", f.key.c_str(),
                      sig(*designInput(start, f.key)).c_str(),
                      sig(*designInput(fitted, f.key)).c_str(), se.c_str(), sig(f.lower).c_str(),
                      sig(f.upper).c_str(),
                      d && d->atLowerBound   ? "  [at lower bound]"
                      : d && d->atUpperBound ? "  [at upper bound]"
                                             : "");
        out << line;
    }
    for (const InputCorrelation& c : r.correlations)
        out << "  strongly correlated: " << c.first << " and " << c.second << " ("
            << sig(c.correlation, 3) << "): the data fix a combination of them, not each\n";
}

int cmdFit(const Args& a, std::ostream& out, std::ostream& err) {
    if (a.positional.empty()) throw UsageError("expected at least one MEASURED.csv");
    const auto data = importAll(a.positional, a);
    const std::optional<Direction> named =
        a.opt("direction") ? directionFromName(*a.opt("direction")) : std::nullopt;
    describeImports(data, out, named.value_or(Direction::X));
    Design design = defaultDesign();
    std::string designName = "built-in default design";
    std::vector<std::string> notInformed;
    FitProblem prob;
    const std::string objective = a.opt("objective").value_or("combined");
    bool hasLoops = false;
    for (const MeasuredData& md : data) hasLoops = hasLoops || !md.loops.empty();
    // a stiffness table alone does not give the elastic curve, and the kv fit reads its law
    // off the table: both start from the built-in design
    const bool fromData = !a.opt("design") && hasLoops && objective != "kv";
    StartDesignOptions startOptions;
    if (auto e = a.opt("elastic")) {
        const std::optional<StartElastic> kind = startElasticFromName(*e);
        if (!kind)
            throw UsageError(
                "--elastic: expected table, polynomial or polynomial-asymmetric, got '" + *e + "'");
        if (a.opt("design"))
            throw UsageError(
                "--elastic: the start design's curve kind is the given design's (--design); "
                "--elastic reads the curve off the data");
        startOptions.elastic = *kind;
    }
    if (!a.opt("design") && !fromData)
        out << "start design: the built-in design ("
            << (hasLoops ? "the kv fit reads its law off the stiffness points"
                         : "a stiffness table alone does not give the elastic curve")
            << ")\n";
    Direction direction = Direction::X;
    if (fromData) {
        if (auto name = a.opt("direction")) {
            const std::optional<Direction> dir = directionFromName(*name);
            if (!dir)
                throw UsageError("--direction: unknown direction '" + *name +
                                 "' (expected x, y, z, rx, ry or rz)");
            direction = *dir;
        }
        const StartDesign s = startDesignFromData(data, startOptions);
        design.directions.clear();
        design.sameAs.clear();
        design.directions[direction] = s.design;
        design.name = "fitted to " + a.positional.front();
        designName = "read off the data";
        prob = s.problem();
        notInformed = s.notInformed;
        out << "start design read off the data:\n";
        for (const std::string& n : s.notes) out << "  " << n << "\n";
    } else {
        if (auto p = a.opt("design")) {
            design = loadDesign(*p);
            designName = *p;
        }
        direction = ownDirectionOption(a, design, "the start design");
        prob.start = design.directions.at(direction);
        // the design read off the data is a further start beside the given one (the fit
        // keeps the best; the report says how many starts reached it)
        if (hasLoops && objective != "kv") {
            try {
                // of the given design's curve kind, so that the inputs it shares with the
                // given design (the only ones a further start gives) mean the same
                const ElasticKind k = prob.start.elastic.kind;
                startOptions.elastic = k == ElasticKind::Table ? StartElastic::Table
                                       : k == ElasticKind::Polynomial
                                           ? StartElastic::Polynomial
                                           : StartElastic::PolynomialAsymmetric;
                prob.otherStarts.push_back(startDesignFromData(data, startOptions).design);
            } catch (const InputError&) {
                // (data a start cannot be read off: the given design alone)
            }
        }
    }
    checkMotion(data, direction,
                fromData && !a.opt("direction") ? " (the fit reads the data into x unless "
                                                  "--direction names another)"
                                                : "");
    if (auto r = a.opt("routine")) {
        auto routine = routineFromName(*r);
        if (!routine) throw UsageError("--routine: unknown routine '" + *r + "'");
        // the start and the fit beside it (the other curve kind's) with that routine
        const auto withRoutine = [&](FitProblem& p) {
            p.start.routine = *routine;
            if (!fromData) return;
            // the data's free inputs the routine reads, plus its own with default bounds
            std::vector<FreeInput> kept;
            for (const FreeInput& f : p.free)
                if (inputUsed(p.start, f.key)) kept.push_back(f);
            for (const FreeInput& f : defaultFreeInputs(p.start)) {
                const bool have = std::any_of(kept.begin(), kept.end(),
                                              [&](const FreeInput& k) { return k.key == f.key; });
                if (!have) kept.push_back(f);
            }
            p.free = kept;
        };
        withRoutine(prob);
        for (FitProblem& alt : prob.alternatives) withRoutine(alt);
    }
    if (auto f = a.opt("free")) {
        prob.free = parseFree(*f);
        notInformed.clear();
        // the inputs named are this start's: the other curve kind's fit is not tried
        prob.alternatives.clear();
    }
    if (objective == "kv") return fitKelvinVoigt(a, design, designName, direction, prob.start, out);
    if (objective != "stiffness" && objective != "force" && objective != "combined")
        throw UsageError("--objective: expected combined, stiffness, force or kv");
    prob.objective = objective == "force"       ? FitObjective::LoopForce
                     : objective == "stiffness" ? FitObjective::ComplexStiffness
                                                : FitObjective::Combined;
    if (auto m = a.opt("max-evaluations")) {
        char* end = nullptr;
        const long v = std::strtol(m->c_str(), &end, 10);
        if (end == m->c_str() || *end != '\0' || v < 1 || v > 10000000)
            throw UsageError(
                "--max-evaluations: expected a whole number from 1 to 10000000, got '" + *m + "'");
        prob.maxEvaluations = static_cast<int>(v);
    }
    StderrProgress progress(err);
    const FitResult r = fitDesign(prob, data, &progress);
    out << "\nstart design: " << designName << ", direction " << directionName(direction)
        << ", routine " << routineName(prob.start.routine) << "\n";
    out << "\nbefore:\n" << deviationTableIn(r.before, direction);
    out << "\nafter:\n" << deviationTableIn(r.after, direction);
    if (!r.loopsBefore.empty() || !r.loopsAfter.empty()) {
        // the two figures of each loop test: the steady loop (weighed by the objective) and
        // the run from rest over the record (reported, not weighed)
        out << "\nloop tests, RMS force error [% of peak]:  steady loop (weighed)   from rest "
               "(reported)\n";
        out << "  test                                    before   after         before   after\n";
        for (std::size_t i = 0; i < std::max(r.loopsBefore.size(), r.loopsAfter.size()); ++i) {
            const LoopFitFigures* b = i < r.loopsBefore.size() ? &r.loopsBefore[i] : nullptr;
            const LoopFitFigures* f = i < r.loopsAfter.size() ? &r.loopsAfter[i] : nullptr;
            const std::string name = (b ? b->test : f->test);
            auto cell = [](const LoopFitFigures* l, double LoopFitFigures::*m) {
                char buf[32];
                std::snprintf(buf, sizeof buf, "%8s", l ? sig(l->*m, 3).c_str() : "n/a");
                return std::string(buf);
            };
            char line[256];
            std::snprintf(line, sizeof line, "  %-38s %s %s       %s %s\n",
                          (name.size() > 38 ? name.substr(0, 35) + "..." : name).c_str(),
                          cell(b, &LoopFitFigures::steadyRmsPct).c_str(),
                          cell(f, &LoopFitFigures::steadyRmsPct).c_str(),
                          cell(b, &LoopFitFigures::fromRestRmsPct).c_str(),
                          cell(f, &LoopFitFigures::fromRestRmsPct).c_str());
            out << line;
        }
    }
    for (const std::string& n : r.startNotes) out << "\nstart: " << n;
    if (!r.startNotes.empty()) out << "\n";
    out << "\nfit " << r.status << "; " << r.evaluations << " evaluations; objective "
        << (std::isfinite(r.objectiveStart) ? sig(r.objectiveStart)
                                            : std::string("n/a (start not admitted)"))
        << " -> " << sig(r.objectiveEnd) << "\n";
    printDetermination(prob, r, out);
    if (!notInformed.empty()) {
        out << "  not informed by the data, kept at the start value:";
        for (const std::string& k : notInformed) out << " " << k;
        out << "\n";
    }
    out << "  physical limits: friction " << sig(r.limits.minFrictionX2Mm)
        << " mm <= x2 <= " << sig(r.limits.maxFrictionX2Mm)
        << " mm, Ffmax <= " << sig(r.limits.maxFfmaxN)
        << " N, friction loop from rest steady within " << kMaxFrictionRunInCycles << " cycles\n";
    for (const std::string& l : r.familyLimits)
        out << "  the model cannot follow the data here: " << l << "\n";
    if (!r.ok) throw InputError("", 0, 0, "", "the fit found no valid design");
    if (auto o = a.opt("out")) {
        // r.design carries where its inputs came from (start read off the data: read off /
        // assumed; the inputs the fit moved: fitted); the file keeps it
        design.directions[direction] = r.design;
        if (!fromData) design.name = design.name + " (fitted)";
        saveDesign(design, *o);
        std::string fitted;
        for (const auto& [key, p] : r.design.origins)
            if (p.origin == InputOrigin::Fitted) fitted += " " + key;
        if (!fitted.empty()) out << "  fitted:" << fitted << "\n";
        if (const std::string assumed = assumedInputsText(r.design, isRotational(direction));
            !assumed.empty())
            out << "  " << assumed << "\n";
        out << "wrote " << *o << "\n";
    }
    return 0;
}

}  // namespace

std::vector<CommandSpec> measuredCommands() {
    return {
        {"compare",
         "DESIGN MEASURED.csv...",
         "the design file and one or more measured files (also the tool's own loop and\n"
         "sweep outputs)",
         "the deviation table, model against measurement",
         {directionOption(),
          routineOption(),
          jsonOption(),
          {"out", "FILE|-", "the table's file (default: stdout)"},
          columnsOption(),
          headerLineOption()},
         cmdCompare},
        {"fit",
         "MEASURED.csv...",
         "one or more measured files",
         "a design fitted to measured data: least squares from several starts; says\n"
         "converged only when a tolerance ended it, else stopped at the budget",
         {{"design", "START.json", "the start design (default: read off the data)"},
          {"free", "KEY[=LO:HI],...",
           "the inputs the fit moves, with bounds; inputs the routine reads (a key it\n"
           "ignores is refused)"},
          routineOption(),
          {"objective", "combined|stiffness|force|kv",
           "what is fitted (default combined); kv: the fractional Kelvin-Voigt law by\n"
           "eq 4.9 with friction, applied as routine fractional-kv"},
          {"amplitude", "X0", "kv: the amplitude whose stiffness points are fitted"},
          {"elastic", "table|polynomial|polynomial-asymmetric",
           "the elastic curve read off the data (default: the quasi-static loop's centre\n"
           "line as a table when it reaches as far as the tests, else polynomial)"},
          directionOption(),
          {"max-evaluations", "N",
           "the evaluation budget (default " + std::to_string(FitProblem{}.maxEvaluations) + ")"},
          {"out", "DESIGN.json", "the fitted design"},
          columnsOption(),
          headerLineOption()},
         cmdFit},
    };
}

}  // namespace bushing::cli
