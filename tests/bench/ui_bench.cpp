// The designer's slider-to-replot latency as a benchmark: from a slider value change to
// the moment all five plots have replotted, offscreen, on a shown 1400x900 window
// (manual time per move; figures reported, never asserted).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QSlider>
#include <QThread>
#include <algorithm>
#include <functional>
#include <vector>

#include "bushing/ui/application.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/main_window.hpp"
#include "bushing/ui/plot_panel.hpp"
#include "bushing/ui/plot_view.hpp"

using namespace bushing::ui;

namespace {

bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (!done()) QThread::usleep(100);
    }
    return true;
}

// Shows the window at the benchmark size and waits for its first evaluation; false (the
// benchmark skipped) if it does not arrive.
bool showEvaluated(MainWindow& w, benchmark::State& state) {
    w.resize(1400, 900);
    w.show();
    if (waitUntil([&] { return !w.presenter()->evaluationPending(); }, 10000)) return true;
    state.SkipWithError("the first evaluation did not arrive");
    return false;
}

}  // namespace

static void BM_DesignerSliderToReplot(benchmark::State& state) {
    MainWindow w;
    if (!showEvaluated(w, state)) return;
    waitUntil([] { return false; }, 100);  // let the first paint settle
    int replotted = 0;
    for (PlotView* p : w.plotPanel()->plots())
        QObject::connect(p, &PlotView::redrawn, &w, [&replotted] { ++replotted; });
    auto* slider = w.findChild<QSlider*>(QStringLiteral("slider:calibration.k_dyn"));
    if (!slider) {
        state.SkipWithError("no K_dyn slider");
        return;
    }
    const int start = slider->value();
    const int plots = static_cast<int>(w.plotPanel()->plots().size());
    int i = 0;
    std::vector<double> ms;
    for (auto _ : state) {
        replotted = 0;
        ++i;
        QElapsedTimer t;
        t.start();
        slider->setValue(start + 3 * ((i % 10) - 5));  // a drag back and forth, +-1.7 %
        if (!waitUntil([&] { return replotted >= plots; }, 5000)) {
            state.SkipWithError("the plots did not replot within 5 s");
            return;
        }
        state.SetIterationTime(static_cast<double>(t.nsecsElapsed()) * 1e-9);
        ms.push_back(static_cast<double>(t.nsecsElapsed()) * 1e-6);
    }
    std::sort(ms.begin(), ms.end());
    if (!ms.empty()) {
        state.counters["median_ms"] = ms[ms.size() / 2];
        state.counters["worst_ms"] = ms.back();
    }
    state.SetLabel("5 plots, 1400x900 offscreen");
}
BENCHMARK(BM_DesignerSliderToReplot)
    ->UseManualTime()
    ->Iterations(50)
    ->Unit(benchmark::kMillisecond);

// The widget side of one edit: presenter, input panel, direction selector and options bar
// refreshed for one value change (the evaluation runs off the GUI thread and is not part
// of it). Was asserted below 3 ms in the UI tests.
static void BM_InputSideOfOneEdit(benchmark::State& state) {
    MainWindow w;
    if (!showEvaluated(w, state)) return;
    int i = 0;
    for (auto _ : state) w.presenter()->setValue("calibration.k_dyn", 1100.0 + (++i % 200));
    w.presenter()->finishEdit();
    waitUntil([&] { return !w.presenter()->evaluationPending(); }, 10000);
    w.presenter()->newDesign();  // no "save changes?" on close
    state.SetLabel("1400x900 offscreen");
}
BENCHMARK(BM_InputSideOfOneEdit)->Iterations(200)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
