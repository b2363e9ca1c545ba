// The layering of the UI, enforced: QCustomPlot is wrapped once (plot_view.cpp), the core's
// solvers are called from the off-thread evaluation only (and the fit dialog's worker, the
// Adams exports), and files are read and written by the presenter, the measured-data
// readers and the curve export only. Widgets display; they do not compute.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// File name (relative to ui/) -> contents, for every source and header of the UI library.
std::map<std::string, std::string> uiSources() {
    std::map<std::string, std::string> out;
    const fs::path root = fs::path(BUSHING_UI_SOURCE_DIR) / "ui";
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        const auto ext = e.path().extension().string();
        if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
        std::ifstream in(e.path());
        out[e.path().filename().string()] = std::string(std::istreambuf_iterator<char>(in), {});
    }
    return out;
}

// Source files (.cpp) in which `pattern` occurs.
std::set<std::string> filesMatching(const std::regex& pattern) {
    std::set<std::string> hits;
    for (const auto& [name, text] : uiSources())
        if (name.ends_with(".cpp") && std::regex_search(text, pattern)) hits.insert(name);
    return hits;
}

TEST(UiStructure, SourcesAreFound) {
    EXPECT_GT(uiSources().size(), 20u);
}

TEST(UiStructure, QCustomPlotIsWrappedOnce) {
    EXPECT_EQ(filesMatching(std::regex(R"(#\s*include\s*[<"]qcustomplot\.h[>"])")),
              (std::set<std::string>{"plot_view.cpp"}));
}

// Every core entry point that runs the model, a calibration or a fit (or evaluates one of
// the model's elements), and the only UI files allowed to call it. The designer's computation is
// one off-thread evaluation (evaluation.cpp, started by evaluation_runner.cpp); the fit dialog runs
// its start, its fits and its loop comparisons in its own workers (QtConcurrent::run), the
// run-in window its run from rest in one (QtConcurrent::run); the
// presenter builds the Adams exports as jobs that the export dialog runs off the GUI thread (and,
// for the directions test, once directly); the window writes the datasheet in a worker.
struct EntryPoint {
    const char* name;
    std::set<std::string> allowed;
};
const std::vector<EntryPoint>& solverEntryPoints() {
    static const std::vector<EntryPoint> points = {
        {"evaluate", {"evaluation.cpp", "evaluation_runner.cpp"}},
        {"designCurves", {}},
        {"staticCurve", {}},
        {"staticBackboneForceN", {}},
        {"calibrate", {"fit_dialog.cpp"}},
        {"calibrateHydro", {}},
        {"calibrationElasticStiffness", {}},
        {"validate", {}},
        {"validateDesign", {}},
        {"simulateSteadyLoop", {}},
        {"simulateHistory", {}},
        {"simulatePeriodic", {}},
        {"frequencySweep", {}},
        {"frequencySweepTimeDomain", {}},
        {"modelResponse", {"fit_dialog.cpp"}},
        {"fromRestRmsForceErrorPct", {"fit_dialog.cpp"}},
        {"startDesignFromData", {"fit_dialog.cpp"}},
        {"compareWithMeasured", {"fit_dialog.cpp"}},
        {"fitDesign", {"fit_dialog.cpp"}},
        {"runInFromRest", {"runin_window.cpp"}},
        {"fitFractionalKelvinVoigt", {"fit_dialog.cpp"}},
        {"applyKelvinVoigtFit", {"fit_dialog.cpp"}},
        {"encodeParList", {}},
        {"decodeParList", {}},
        {"designUnitParameters", {}},
        {"hydroMinPeakLossAngleDeg", {}},
        {"qsPhaseMaxPhaseQsDeg", {}},
        {"originalMinFfmaxN", {}},
        {"realizeFractionalLaw", {}},
        {"fractionalLawThrough", {}},
        {"bergForceN", {}},
        {"bergStep", {}},
        {"bergTangentNPerMm", {}},
        {"bergSteadyPeakForceN", {}},
        {"bergSteadyEnergyNmm", {}},
        {"bergFirstHarmonicNPerMm", {}},
        {"elasticFirstHarmonicNPerMm", {}},
        {"bergSteadyStateAscending", {}},
        {"bergShape", {}},
        {"bergEnergyRatio", {}},
        {"bergPeakRatio", {}},
        {"hydroLossPeak", {}},
        {"hydroBranchStiffnessNPerMm", {}},
        {"hydroStepMatrices", {}},
        {"viscousStiffnessNPerMm", {}},
        {"springPotStiffnessNPerMm", {}},
        {"fractionalLawNPerMm", {}},
        {"maxwellMatchingLaw", {}},
        {"trackFrequencyRadPerS", {}},
        {"analyseCycle", {}},
        {"synthesizeLoopCsv", {}},
        {"synthesizeTriangleCsv", {}},
        {"synthesizeStiffnessTableCsv", {}},
        {"exportBusFile", {"design_presenter.cpp"}},
        {"exportFieldStatements", {"design_presenter.cpp"}},
        // Export > Datasheet computes the content in a QtConcurrent worker; the
        // datasheet's renderer computes it for the CLI's one-call writeDatasheetPdf
        {"datasheetContent", {"main_window.cpp", "datasheet.cpp"}},
        // Export > Adams test rig: its run-in count runs the solver's model, in a worker
        {"exportAdamsRig", {"main_window.cpp"}},
        {"rigSteadyCycles", {}},
        {"derivedParameters", {}},
        // a polynomial switched to a table starts from the curve sampled (21 points)
        {"sampledTable", {"design_presenter.cpp"}},
        {"loopCentreLine", {}},
        {"branchTable", {}},
    };
    return points;
}

// Every core function that reads a file or parses a file's text, and the only UI files
// allowed to call it: the presenter (designs), the measured-data controller (re-reads the
// design's files), the import dialog (preview and import of the file chosen).
const std::vector<EntryPoint>& fileReaders() {
    static const std::vector<EntryPoint> points = {
        {"loadDesign", {}},
        {"defaultDesign", {"design_presenter.cpp"}},
        {"defaultDesignJson", {}},
        {"writeFileAtomically", {"datasheet.cpp"}},  // the datasheet's PDF
        {"parseDesign", {"design_presenter.cpp"}},
        {"readTextFile", {"measured_import_dialog.cpp"}},
        {"importMeasured", {"measured_import_dialog.cpp"}},
        {"importMeasuredFile", {"measured_data.cpp"}},
        {"previewMeasured", {"measured_import_dialog.cpp"}},
        {"analyseMeasuredLoop", {}},
        {"readDisplacementCsv", {}},
        {"parseDisplacementCsv", {}},
        {"parseAdm", {}},
        // File > Import Static Curve (the window's own importStaticCurve calls it)
        {"importStaticCurveFile", {"main_window_static_curve.cpp"}},
        {"importStaticCurve", {"main_window_static_curve.cpp"}},
    };
    return points;
}

// A call of `name`: qualified core::name( or unqualified name( (argument-dependent
// lookup finds core functions too), not a member call (.name( ->name( X::name().
std::regex callOf(const std::string& name) {
    return std::regex("(^|[^\\w.>:]|core::)" + name + "\\s*[({]");
}

// The names are real: each is declared in a core header (a renamed entry point must be
// renamed here too, or this list would check nothing).
void expectDeclaredInCore(const std::vector<EntryPoint>& points) {
    std::string headers;
    const fs::path root = fs::path(BUSHING_UI_SOURCE_DIR) / "core" / "include";
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (!e.is_regular_file()) continue;
        std::ifstream in(e.path());
        headers += std::string(std::istreambuf_iterator<char>(in), {});
    }
    for (const EntryPoint& p : points)
        EXPECT_TRUE(std::regex_search(headers, std::regex(std::string("\\b") + p.name + "\\(")))
            << p.name << " is not declared in core/include";
}

TEST(UiStructure, OnlyTheEvaluationRunsTheSolvers) {
    expectDeclaredInCore(solverEntryPoints());
    for (const EntryPoint& p : solverEntryPoints()) {
        const std::set<std::string> hits = filesMatching(callOf(p.name));
        for (const std::string& file : hits)
            EXPECT_TRUE(p.allowed.count(file)) << file << " calls " << p.name;
    }
    // the model itself: constructed nowhere in the UI but in the fit dialog's workers (the
    // loops of the start and the fitted design at the measured tests)
    EXPECT_EQ(filesMatching(std::regex(R"(core::(Model|ElasticCurve|GrunwaldLetnikov)\b)")),
              std::set<std::string>{"fit_dialog.cpp"});
    // the designer's evaluation is the one call of the core's (whose result it numbers)
    EXPECT_EQ(filesMatching(std::regex(R"(core::evaluate\s*\()")),
              (std::set<std::string>{"evaluation.cpp"}));
}

TEST(UiStructure, OnlyTheReadersOfFilesReadFiles) {
    expectDeclaredInCore(fileReaders());
    for (const EntryPoint& p : fileReaders()) {
        const std::set<std::string> hits = filesMatching(callOf(p.name));
        for (const std::string& file : hits)
            EXPECT_TRUE(p.allowed.count(file)) << file << " calls " << p.name;
    }
}

// The presenter reads and writes designs, the curve export writes CSV; nothing else
// touches files (widgets ask them).
TEST(UiStructure, OnlyThePresenterAndTheCurveExportHandleFiles) {
    const std::regex files(
        R"(core::(parseDesign|loadDesign|saveDesign|designToJson)\b|QSaveFile|QFile\b|fstream)");
    EXPECT_EQ(filesMatching(files),
              (std::set<std::string>{"design_presenter.cpp", "curve_csv.cpp"}));
}

}  // namespace
