// Prints the Google Benchmark JSON outputs given on the command line as one Markdown
// table, with what each benchmark measures and the machine it ran on: the table the
// README's performance section shows. Usage: bench_report [--build=TEXT] FILE.json...
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

// What a benchmark measures, by its name before the first '/'; "{}" takes the label.
const std::map<std::string, std::string>& descriptions() {
    static const std::map<std::string, std::string> d = {
        {"BM_Calibrate", "calibration, {} routine (default rubber direction)"},
        {"BM_CalibrateType", "calibration, {} direction"},
        {"BM_SliderMovePlots", "one slider move's curves: 4 loops x 1024 points + 200-point sweep"},
        {"BM_SliderMoveWithCalibration",
         "one slider move's recompute: exact calibration + the curves"},
        {"BM_SteadyLoop1024", "one steady loop, 1024 points"},
        {"BM_ModelStep", "one model time step (core)"},
        {"BM_FiesubFixedStep",
         "FIESUB call, rubber (exact), fixed step on t = 1000 s + k 1e-3 s, partials every call"},
        {"BM_FiesubFixedStepAccumulated",
         "FIESUB call, rubber (exact), fixed step 1e-3 s added to t from 1000 s, partials every "
         "call"},
        {"BM_FiesubFixedStepExactGrid",
         "FIESUB call, rubber (exact), exact grid h = 2^-10 s from 1000 s, partials every call"},
        {"BM_FiesubMinimalKernel", "minimal FIESUB kernel alone, exact grid h = 2^-10 s"},
        {"BM_FiesubVariableStepWithTrials",
         "FIESUB call, rubber, variable step, 3 corrector calls per step, partials every call"},
        {"BM_FiesubNewStepSizeEveryCall",
         "FIESUB call, rubber, new step size every call (worst case), partials every call"},
        {"BM_FiesubVariableFrequencyVariableStepWithTrials",
         "FIESUB call, variable-frequency model, 3 corrector calls per step, partials every call"},
        {"BM_FiesubModel", "FIESUB call, {} model, fixed step, partials every call"},
        {"BM_ImportMillionRows", "measured-CSV import, 10^6 rows"},
        {"BM_FitFourInputsSixLoops", "fit of 4 inputs to 6 noisy loops (least squares)"},
        {"BM_FitTestMatrix13", "fit of a 13-test matrix, no options (wall time; {})"},
        {"BM_FitRigRecord", "fit of the one-loop rig record, no options (wall time; {})"},
        {"BM_DefaultFitRigData", "default fit from the data (start design + fit), {}"},
        {"BM_ModelLoopsAtSixMeasuredTests", "model loops at 6 measured tests (overlay)"},
        {"BM_DeviationTableSixLoops65Points", "deviation table, 6 loops + 65 table points"},
        {"BM_DesignerSliderToReplot", "designer: slider move to all 5 plots replotted ({})"},
        {"BM_DesignerSliderToReplotMeasured",
         "designer: slider move to all 5 plots replotted, measured data loaded ({})"},
        {"BM_DesignerSliderStepAtRest", "designer: one slider step from rest, replotted ({})"},
        {"BM_ImportMillionRowsFile", "measured-CSV import, 10^6 rows, from a file"},
        {"BM_ImportMillionRowsForm", "measured-CSV import, 10^6 rows, {}"},
        {"BM_AnalyseMillionRowLoop", "analysis alone of a 10^6-row loop record (no parsing)"},
        {"BM_ImportMillionRowTable", "measured-CSV import, 10^6-row stiffness table"},
        {"BM_InputSideOfOneEdit", "designer: widget side of one edit ({})"},
    };
    return d;
}

std::string describe(const std::string& name, const std::string& label) {
    const std::string base = name.substr(0, name.find('/'));
    const auto it = descriptions().find(base);
    if (it == descriptions().end()) return name + (label.empty() ? "" : " (" + label + ")");
    std::string s = it->second;
    const auto pos = s.find("{}");
    if (pos != std::string::npos) s.replace(pos, 2, label);
    return s;
}

// The goal a figure is held to (issue 15), by the benchmark's name before the first '/'
// (and, where only one label has a goal, that label); "met" or "not met" is read off the
// figure the goal names: CPU time, or the median / worst of the designer's moves, or the
// ratio to the minimal FIESUB kernel. Reported, never asserted.
struct Goal {
    std::string text;
    std::string label;  // empty: every label of the benchmark
    std::function<bool(const nlohmann::json&)> met;
};

double cpuNs(const nlohmann::json& b) {
    static const std::map<std::string, double> toNs = {
        {"ns", 1.0}, {"us", 1e3}, {"ms", 1e6}, {"s", 1e9}};
    const auto it = toNs.find(b.value("time_unit", "ns"));
    return b.value("cpu_time", 0.0) * (it == toNs.end() ? 1.0 : it->second);
}

const std::multimap<std::string, Goal>& goals() {
    const auto frame = [](const nlohmann::json& b) {
        return b.value("median_ms", 1e9) <= 16.7 && b.value("worst_ms", 1e9) <= 33.0;
    };
    const auto kernel = [](const nlohmann::json& b) {
        return b.value("ratio_to_kernel", 1e9) <= 2.5;
    };
    const auto importGoal = [](const nlohmann::json& b) { return cpuNs(b) <= 150e6; };
    const auto wallNs = [](const nlohmann::json& b) {
        nlohmann::json w = b;
        w["cpu_time"] = b.value("real_time", 0.0);
        return cpuNs(w);
    };
    static const std::multimap<std::string, Goal> g = {
        {"BM_Calibrate",
         {"<= 200 us", "exact", [](const nlohmann::json& b) { return cpuNs(b) <= 200e3; }}},
        {"BM_FiesubFixedStep",
         {"<= 1.6x the kernel (issue 23)", "",
          [](const nlohmann::json& b) { return b.value("ratio_to_kernel", 1e9) <= 1.6; }}},
        {"BM_FiesubVariableStepWithTrials", {"<= 2.5x the kernel", "", kernel}},
        {"BM_FiesubNewStepSizeEveryCall", {"<= 2.5x the kernel", "", kernel}},
        {"BM_ImportMillionRows", {"<= 150 ms", "", importGoal}},
        {"BM_FitTestMatrix13",
         {"<= 1 s (issue 22)", "", [wallNs](const nlohmann::json& b) { return wallNs(b) <= 1e9; }}},
        {"BM_ImportMillionRowsFile", {"<= 150 ms", "", importGoal}},
        {"BM_DesignerSliderToReplot",
         {"median <= 16.7 ms (a 60 Hz frame), worst <= 33 ms", "", frame}},
        {"BM_DesignerSliderToReplotMeasured",
         {"median <= 16.7 ms (a 60 Hz frame), worst <= 33 ms", "", frame}},
    };
    return g;
}

std::string goalCell(const std::string& name, const nlohmann::json& b) {
    const std::string base = name.substr(0, name.find('/'));
    const auto [first, last] = goals().equal_range(base);
    for (auto it = first; it != last; ++it) {
        const Goal& goal = it->second;
        if (!goal.label.empty() && goal.label != b.value("label", "")) continue;
        return goal.text + (goal.met(b) ? ": met" : ": not met");
    }
    return "";
}

std::string formatTime(double t, const std::string& unit) {
    static const std::map<std::string, double> toNs = {
        {"ns", 1.0}, {"us", 1e3}, {"ms", 1e6}, {"s", 1e9}};
    const auto it = toNs.find(unit);
    const double ns = t * (it == toNs.end() ? 1.0 : it->second);
    char buf[64];
    if (ns < 1e3)
        std::snprintf(buf, sizeof buf, "%.0f ns", ns);
    else if (ns < 1e6)
        std::snprintf(buf, sizeof buf, "%.3g us", ns / 1e3);
    else if (ns < 1e9)
        std::snprintf(buf, sizeof buf, "%.3g ms", ns / 1e6);
    else
        std::snprintf(buf, sizeof buf, "%.3g s", ns / 1e9);
    return buf;
}

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: bench_report FILE.json...\n";
        return 2;
    }
    std::vector<std::string> rows;
    nlohmann::json context;
    std::string build;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]).rfind("--build=", 0) == 0) {
            build = std::string(argv[i]).substr(8);
            continue;
        }
        std::ifstream in(argv[i]);
        nlohmann::json j;
        try {
            in >> j;
        } catch (const std::exception& e) {
            std::cerr << "bench_report: " << argv[i] << ": not a benchmark JSON file: " << e.what()
                      << "\n";
            return 2;
        }
        if (context.is_null()) context = j.value("context", nlohmann::json::object());
        for (const auto& b : j.value("benchmarks", nlohmann::json::array())) {
            const std::string name = b.value("name", "");
            if (b.value("error_occurred", false)) {
                rows.push_back("| " + describe(name, b.value("label", "")) +
                               " | error: " + b.value("error_message", "") + " | | | |");
                continue;
            }
            const std::string unit = b.value("time_unit", "ns");
            std::string notes;
            for (const char* counter : {"median_ms", "worst_ms"})
                if (b.contains(counter)) {
                    char buf[64];
                    std::snprintf(
                        buf, sizeof buf, "%s%s %.1f ms", notes.empty() ? "" : ", ",
                        std::string(counter).substr(0, std::string(counter).find('_')).c_str(),
                        b[counter].get<double>());
                    notes += buf;
                }
            if (b.contains("ratio_to_kernel") && b.contains("kernel_ns")) {
                // FIESUB beside the minimal kernel of the same arithmetic (fiesub_bench)
                char buf[96];
                std::snprintf(buf, sizeof buf, "%s%.2fx the minimal kernel's %.0f ns",
                              notes.empty() ? "" : ", ", b["ratio_to_kernel"].get<double>(),
                              b["kernel_ns"].get<double>());
                notes += buf;
            }
            rows.push_back("| " + describe(name, b.value("label", "")) + " | " +
                           formatTime(b.value("real_time", 0.0), unit) + " | " +
                           formatTime(b.value("cpu_time", 0.0), unit) + " | " +
                           std::to_string(b.value("iterations", 0)) +
                           (notes.empty() ? "" : " (" + notes + ")") + " | " + goalCell(name, b) +
                           " |");
        }
    }
    std::cout << "Benchmarks: " << cpuModel() << ", " << context.value("num_cpus", 0) << " CPUs, "
              << (build.empty() ? std::string("unknown build") : build) << ", run "
              << context.value("date", std::string("?")) << " on "
              << context.value("host_name", std::string("?"))
              << "\n\n| what | wall time | CPU time | iterations | goal |\n|---|---|---|---|---|\n";
    for (const std::string& r : rows) std::cout << r << "\n";
    return 0;
}
