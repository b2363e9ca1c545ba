#include "bushing/ui/plot_panel.hpp"

#include <QGridLayout>
#include <QTimer>
#include <algorithm>

#include "bushing/ui/amplitude_plot.hpp"
#include "bushing/ui/loop_plot.hpp"
#include "bushing/ui/measured_overlay.hpp"
#include "bushing/ui/static_curve_plot.hpp"
#include "bushing/ui/static_table_editor.hpp"
#include "bushing/ui/sweep_plot.hpp"

namespace bushing::ui {

PlotPanel::PlotPanel(QWidget* parent)
    : QWidget(parent),
      loops_(new LoopPlot(this)),
      stiffness_(new SweepPlot(SweepPlot::Quantity::DynamicStiffness, this)),
      phase_(new SweepPlot(SweepPlot::Quantity::LossAngle, this)),
      static_(new StaticCurvePlot(this)),
      amplitude_(new AmplitudePlot(this)),
      table_(new StaticTableEditor(this)),
      settle_(new QTimer(this)) {
    settle_->setSingleShot(true);
    settle_->setInterval(kSettleMs);
    connect(settle_, &QTimer::timeout, this, [this] {
        for (PlotView* p : plots()) p->setDraftQuality(false);
    });
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(6);
    grid->addWidget(loops_, 0, 0, 2, 1);
    grid->addWidget(stiffness_, 0, 1);
    grid->addWidget(phase_, 1, 1);
    grid->addWidget(static_, 0, 2);
    grid->addWidget(amplitude_, 1, 2);
    grid->addWidget(table_, 0, 3, 2, 1);  // beside the static plot, the whole height
    table_->hide();
    grid->setColumnStretch(0, 4);
    grid->setColumnStretch(1, 3);
    grid->setColumnStretch(2, 3);
    loops_->setObjectName(QStringLiteral("plot:loops"));
    stiffness_->setObjectName(QStringLiteral("plot:stiffness"));
    phase_->setObjectName(QStringLiteral("plot:loss_angle"));
    static_->setObjectName(QStringLiteral("plot:static"));
    amplitude_->setObjectName(QStringLiteral("plot:amplitude"));
}

std::vector<PlotView*> PlotPanel::plots() const {
    return {loops_, stiffness_, phase_, static_, amplitude_};
}

bool PlotPanel::replotPending() const {
    const std::vector<PlotView*> all = plots();
    return std::any_of(all.begin(), all.end(),
                       [](const PlotView* p) { return p->replotPending(); });
}

void PlotPanel::showEvaluation(const Evaluation& e, const Evaluation* lastValid) {
    // A drag is told by its stream of results rather than by the slider (keys held, the
    // wheel and undo bursts stream too): the first result after a pause is drawn at full
    // quality, the following ones in draft until kSettleMs after the last.
    const bool streaming = settle_->isActive();
    for (PlotView* p : plots()) p->setDraftQuality(streaming);
    settle_->start();
    // another direction (or direction type) is another view: forget the user's zoom
    const std::string view = std::string(core::directionName(e.direction)) + '/' +
                             std::to_string(static_cast<int>(e.design.type)) +
                             (e.modelled ? "" : "/not modelled");
    if (view != shownView_) resetViews();
    shownView_ = view;
    const std::vector<CalibrationTarget>& targets = e.targets;
    loops_->setTitles(e.titles);
    stiffness_->setTitles(e.titles);
    phase_->setTitles(e.titles);
    static_->setTitles(e.titles);
    amplitude_->setTitles(e.titles);
    static const Evaluation kNone;
    const Evaluation* model = e.ok() ? &e : (lastValid ? lastValid : &kNone);
    const QString message = e.ok() ? QString() : QStringLiteral("no model");
    // the measured points are matched to the direction's reference amplitude and the
    // frequencies of the amplitude plot (linear, hydro: not the hidden rubber inputs)
    core::CalibrationInputs c = e.design.calibration;
    c.amplitudeMm = e.referenceAmplitudeMm;
    std::vector<double> amplitudePlotHz;
    for (const AmplitudeSweep& s : model->amplitudeSweeps) amplitudePlotHz.push_back(s.frequencyHz);
    const ModelCurves* compare = model->compare ? &*model->compare : nullptr;
    const core::LoopResult* qs =
        model->loops.size() > kQsLoopIndex ? &model->loops[kQsLoopIndex] : nullptr;
    std::vector<double> amplitudes;
    for (const core::LoopResult& l : model->curves.loops) amplitudes.push_back(l.amplitudeMm);
    MeasuredOverlay overlay;
    if (!measured_.empty()) {
        overlay = measuredOverlay(measured_, model->measured,
                                  amplitudes.empty() ? e.options.amplitudesMm : amplitudes, c,
                                  amplitudePlotHz);
        measuredComputeMs_ = model->measuredComputeMs;
        // the model's loops at the tests come from the last valid model: grey like the rest
        if (!e.ok())
            for (Series& s : overlay.loops)
                if (!s.markers) s.stale = true;
    }
    loops_->setModelLoops(model->curves, compare, qs, std::move(overlay.loops), message);
    // linear and hydro directions are linear models: the sweeps of all amplitudes coincide
    const bool linearModel = e.design.type != core::BushingType::Rubber;
    stiffness_->setModelSweeps(model->curves, compare, amplitudes, targets, e.frequencyRangeHz,
                               std::move(overlay.stiffness), message, linearModel);
    phase_->setModelSweeps(model->curves, compare, amplitudes, targets, e.frequencyRangeHz,
                           std::move(overlay.lossAngle), message, linearModel);
    static_->setCurve(e.staticCurve, e.design.elastic, &model->staticCurve, message);
    amplitude_->setSweeps(model->amplitudeSweeps, e.referenceAmplitudeMm, targets,
                          e.amplitudeRangeMm, message, compare, std::move(overlay.amplitude));
}

void PlotPanel::resetViews() {
    for (PlotView* p : plots()) p->resetView();
}

void PlotPanel::setMeasured(std::vector<MeasuredFile> files) {
    measured_ = std::move(files);
}

}  // namespace bushing::ui
