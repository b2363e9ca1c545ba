#include "bushing/ui/fit_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/fit/start_design.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/desktop_habits.hpp"
#include "bushing/ui/deviation_table_window.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/measured_data.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

namespace {

enum InputColumn { kKey, kValue, kLower, kUpper };
enum ResultColumn { kRInput, kRStart, kRFitted, kRError, kRBounds, kRColumns };

QString number(double v) {
    return QString::number(v, 'g', 6);
}
QString sig(double v, int digits = 4) {
    return QString::number(v, 'g', digits);
}

QTableWidgetItem* readOnly(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return item;
}

bool hasLoops(const std::vector<core::MeasuredData>& data) {
    return std::any_of(data.begin(), data.end(),
                       [](const core::MeasuredData& md) { return !md.loops.empty(); });
}

// A table whose first column takes the width left and wraps, so that nothing scrolls
// sideways.
void fitColumns(QTableWidget* t) {
    t->setWordWrap(true);
    t->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    QHeaderView* h = t->horizontalHeader();
    h->setSectionResizeMode(QHeaderView::ResizeToContents);
    h->setSectionResizeMode(0, QHeaderView::Stretch);
    t->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
}

// The start's (`fitted` false) or the fitted design's steady loop at every loop test, into
// `loops` (made from the data when empty).
void compareLoops(const core::DirectionDesign& design, const std::vector<core::MeasuredData>& data,
                  bool fitted, std::vector<FitLoopComparison>& loops) {
    if (loops.empty()) {
        for (const core::MeasuredData& md : data)
            for (const core::MeasuredLoop& l : md.loops) {
                FitLoopComparison c;
                c.test = measuredTestLabel(l);
                for (std::size_t i = l.steadyBegin; i <= l.steadyEnd && i < l.forceN.size(); ++i) {
                    c.measuredX.push_back(l.displacementMm[i]);
                    c.measuredF.push_back(l.forceN[i]);
                }
                c.periodX = l.periodDisplacementMm;
                loops.push_back(std::move(c));
            }
    }
    const core::CalibrationResult cal = core::calibrate(design);
    if (!cal.ok()) return;
    const core::Model model(cal.parameters);
    std::size_t i = 0;
    for (const core::MeasuredData& md : data)
        for (const core::MeasuredLoop& l : md.loops) {
            FitLoopComparison& c = loops[i++];
            const core::ModelLoopResponse r = core::modelResponse(model, l);
            (fitted ? c.fittedF : c.startF) = r.periodForceN;
        }
}

}  // namespace

core::Direction FitDialog::inputsDirection(const core::Design& d) const {
    // a direction that is the same bushing as another shows (and is fitted with) the
    // other's inputs: the fit goes there
    const auto same = d.sameAs.find(direction_);
    return same != d.sameAs.end() ? same->second : direction_;
}

void FitProgress::progress(double fraction, const std::string& stage) {
    fraction_.store(fraction);
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = stage;
}

std::string FitProgress::stage() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stage_;
}

FitDialog::FitDialog(MeasuredController* controller, QWidget* parent)
    : QDialog(parent),
      controller_(controller),
      startFrom_(new QComboBox),
      startNotes_(new QLabel),
      inputs_(new QTableWidget),
      objective_(new QComboBox),
      maxEvaluations_(new QSpinBox),
      run_(new QPushButton(QStringLiteral("Fit"))),
      cancel_(new QPushButton(QStringLiteral("Cancel"))),
      apply_(new QPushButton(QStringLiteral("Apply to Design"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      before_(new DeviationTableView(nullptr, true)),
      after_(new DeviationTableView(nullptr, true)),
      figuresBefore_(new QTableWidget),
      figuresAfter_(new QTableWidget),
      changes_(new QTableWidget),
      report_(new QLabel),
      loopTest_(new QComboBox),
      loopPlot_(nullptr),
      kvAmplitude_(new QComboBox),
      kvForm_(new QComboBox),
      kvResult_(new QLabel),
      kvApply_(new QPushButton(QStringLiteral("Apply as fractional-kv"))) {
    setWindowTitle(QStringLiteral("Fit to Measured Data"));
    DesignPresenter* p = controller_->presenter();
    current_ = p->rubber();
    direction_ = p->direction();
    data_ = controller_->activeData();
    const bool rot = core::isRotational(direction_);

    // ---- left: problem ----
    auto* problem =
        new QGroupBox(QStringLiteral("Free inputs (direction %1)").arg(directionTitle(direction_)));
    auto* problemLayout = new QVBoxLayout(problem);
    auto* startForm = new QFormLayout;
    startFrom_->addItem(QStringLiteral("the data (read off the measured tests)"),
                        static_cast<int>(FitStart::Data));
    startFrom_->addItem(QStringLiteral("the current design"), static_cast<int>(FitStart::Current));
    startFrom_->setCurrentIndex(1);  // the design that is open (New Design: the data's)
    startForm->addRow(QStringLiteral("Start from:"), startFrom_);
    problemLayout->addLayout(startForm);
    startNotes_->setWordWrap(true);
    startNotes_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    startNotes_->setStyleSheet(QStringLiteral("color: #444"));
    auto* notesScroll = new QScrollArea;
    notesScroll->setWidget(startNotes_);
    notesScroll->setWidgetResizable(true);
    notesScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    notesScroll->setFrameShape(QFrame::NoFrame);
    notesScroll->setMaximumHeight(150);
    problemLayout->addWidget(notesScroll);
    inputs_->setColumnCount(4);
    inputs_->setHorizontalHeaderLabels({QStringLiteral("Input"), QStringLiteral("Start"),
                                        QStringLiteral("Lower"), QStringLiteral("Upper")});
    inputs_->verticalHeader()->setVisible(false);
    fitColumns(inputs_);
    problemLayout->addWidget(inputs_, 1);
    auto* form = new QFormLayout;
    objective_->addItem(QStringLiteral("Combined (steady loops, stiffness, table rows)"),
                        static_cast<int>(core::FitObjective::Combined));
    objective_->addItem(QStringLiteral("Complex stiffness (eq 4.9)"),
                        static_cast<int>(core::FitObjective::ComplexStiffness));
    objective_->addItem(QStringLiteral("Loop force (least squares)"),
                        static_cast<int>(core::FitObjective::LoopForce));
    maxEvaluations_->setRange(20, 20000);
    maxEvaluations_->setValue(core::FitProblem{}.maxEvaluations);
    form->addRow(QStringLiteral("Objective:"), objective_);
    form->addRow(QStringLiteral("Evaluations (max):"), maxEvaluations_);
    problemLayout->addLayout(form);
    auto* runRow = new QHBoxLayout;
    runRow->addWidget(run_);
    runRow->addWidget(cancel_);
    runRow->addWidget(progress_, 1);
    problemLayout->addLayout(runRow);
    status_->setWordWrap(true);
    problemLayout->addWidget(status_);
    cancel_->setEnabled(false);
    progress_->setRange(0, 1000);
    progress_->setTextVisible(false);

    // ---- fractional Kelvin-Voigt ----
    auto* kv = new QGroupBox(
        QStringLiteral("Fractional Kelvin\u2013Voigt, eq 4.9: K(\u03c9) = K + b (i\u03c9)^\u03b1"));
    auto* kvLayout = new QFormLayout(kv);
    kvForm_->addItem(QStringLiteral("K complex (elastic + friction + spring-pot)"),
                     static_cast<int>(core::KelvinVoigtForm::WithFriction));
    kvForm_->addItem(QStringLiteral("K real (as eq 4.9 is written)"),
                     static_cast<int>(core::KelvinVoigtForm::Pure));
    auto* kvRun = new QPushButton(QStringLiteral("Fit K, b, \u03b1"));
    kvLayout->addRow(QStringLiteral("Points at amplitude:"), kvAmplitude_);
    kvLayout->addRow(QStringLiteral("Form:"), kvForm_);
    auto* kvButtons = new QHBoxLayout;
    kvButtons->addWidget(kvRun);
    kvButtons->addWidget(kvApply_);
    kvButtons->addStretch(1);
    kvLayout->addRow(kvButtons);
    kvResult_->setWordWrap(true);
    kvResult_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    kvLayout->addRow(kvResult_);
    kvApply_->setEnabled(false);
    kvApply_->setToolTip(QStringLiteral(
        "Replace the edited direction by a fractional-kv direction whose calibration "
        "points are read off the fitted law (one undo step)"));

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(problem, 1);
    leftLayout->addWidget(kv);

    // ---- right: results ----
    auto* results = new QWidget;
    auto* resultsLayout = new QVBoxLayout(results);
    resultsLayout->setContentsMargins(0, 0, 0, 0);
    auto* tables = new QSplitter(Qt::Horizontal);
    for (auto [view, figures, title] :
         {std::tuple{before_, figuresBefore_, QStringLiteral("Before (the start)")},
          std::tuple{after_, figuresAfter_, QStringLiteral("After (the fit)")}}) {
        auto* box = new QGroupBox(title);
        auto* l = new QVBoxLayout(box);
        l->addWidget(view, 1);
        // both figures of each loop test: the steady loop (what the objective weighs) and the
        // run from rest over the record (reported)
        figures->setColumnCount(3);
        figures->setHorizontalHeaderLabels({QStringLiteral("Loop test"),
                                            QStringLiteral("Steady loop (weighed)"),
                                            QStringLiteral("From rest (reported)")});
        figures->horizontalHeaderItem(1)->setToolTip(QStringLiteral(
            "RMS force error of the steady loop, % of the record's peak force: what the fit's "
            "objective weighs"));
        figures->horizontalHeaderItem(2)->setToolTip(QStringLiteral(
            "RMS force error of the design simulated from rest over the whole record (as a "
            "solver runs it), % of peak: reported, not weighed (a rig record usually starts in "
            "the state of a test that ran before)"));
        figures->verticalHeader()->setVisible(false);
        figures->setEditTriggers(QAbstractItemView::NoEditTriggers);
        figures->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        figures->setTextElideMode(Qt::ElideMiddle);
        figures->setWordWrap(false);
        figures->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        figures->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
        figures->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Maximum);
        figures->hide();
        l->addWidget(figures);
        // side by side without sideways scrolling: the test names give way (elided)
        QTableWidget* rows = view->rowsTable();
        rows->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        rows->setTextElideMode(Qt::ElideMiddle);
        rows->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        rows->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
        tables->addWidget(box);
    }
    resultsLayout->addWidget(tables, 2);

    auto* lower = new QSplitter(Qt::Horizontal);
    auto* changesBox =
        new QGroupBox(QStringLiteral("Freed inputs: how well the fit determines them"));
    auto* changesLayout = new QVBoxLayout(changesBox);
    changes_->setColumnCount(kRColumns);
    changes_->setHorizontalHeaderLabels({QStringLiteral("Input"), QStringLiteral("Start"),
                                         QStringLiteral("Fitted"), QStringLiteral("Std. error"),
                                         QStringLiteral("Bounds")});
    changes_->verticalHeader()->setVisible(false);
    changes_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // the numbers whole, the labels take what is left (elided in the middle, whole as tooltip)
    changes_->setWordWrap(false);
    changes_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    changes_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    changes_->horizontalHeader()->setSectionResizeMode(kRInput, QHeaderView::Stretch);
    changes_->setTextElideMode(Qt::ElideMiddle);  // the unit at the end stays
    changesLayout->addWidget(changes_, 3);
    report_->setWordWrap(true);
    report_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    report_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    auto* reportScroll = new QScrollArea;
    reportScroll->setWidget(report_);
    reportScroll->setWidgetResizable(true);
    reportScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    reportScroll->setFrameShape(QFrame::NoFrame);
    changesLayout->addWidget(reportScroll, 2);
    lower->addWidget(changesBox);

    auto* loopBox = new QGroupBox(QStringLiteral("Loops: measured, start, fitted"));
    auto* loopLayout = new QVBoxLayout(loopBox);
    PlotAxes axes;
    axes.title = QString();
    axes.exportName = QStringLiteral("fit_loops");
    axes.xLabel = QStringLiteral("Displacement [%1]").arg(unitText(core::UnitKind::Length, rot));
    axes.yLabel = QStringLiteral("Force [%1]").arg(unitText(core::UnitKind::Force, rot));
    axes.headroom = 0.25;
    loopPlot_ = new PlotView(axes);
    loopPlot_->setMinimumSize(300, 240);
    loopLayout->addWidget(loopTest_);
    loopLayout->addWidget(loopPlot_, 1);
    lower->addWidget(loopBox);
    lower->setStretchFactor(0, 3);
    lower->setStretchFactor(1, 2);
    lower->setSizes({640, 400});
    resultsLayout->addWidget(lower, 3);

    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(left);
    split->addWidget(results);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 5);
    split->setSizes({400, 1100});

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    buttons->addButton(apply_, QDialogButtonBox::ApplyRole);
    apply_->setEnabled(false);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(split, 1);
    layout->addWidget(buttons);

    connect(run_, &QPushButton::clicked, this, [this] { run(); });
    connect(cancel_, &QPushButton::clicked, this, &FitDialog::cancel);
    connect(apply_, &QPushButton::clicked, this, [this] { apply(); });
    connect(kvRun, &QPushButton::clicked, this, [this] { fitKelvinVoigt(); });
    connect(kvApply_, &QPushButton::clicked, this, [this] { applyKelvinVoigt(); });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(&watcher_, &QFutureWatcher<FitOutcome>::finished, this, &FitDialog::onFinished);
    connect(&startWatcher_, &QFutureWatcher<FitStartOutcome>::finished, this,
            &FitDialog::onStartPrepared);
    connect(&kvWatcher_, &QFutureWatcher<KelvinVoigtOutcome>::finished, this,
            &FitDialog::onKelvinVoigtFinished);
    connect(startFrom_, &QComboBox::currentIndexChanged, this, [this] { prepareStart(); });
    connect(loopTest_, &QComboBox::currentIndexChanged, this, [this] { showLoop(); });
    poll_.setInterval(50);
    connect(&poll_, &QTimer::timeout, this, &FitDialog::pollProgress);

    fillKvAmplitudes();
    prepareStart();
    resizeToFit(this, QSize(1500, 900));
}

FitDialog::~FitDialog() {
    if (sink_) sink_->requestCancel();
    watcher_.waitForFinished();
    startWatcher_.waitForFinished();
    kvWatcher_.waitForFinished();
}

QString FitDialog::inputLabel(const std::string& key) const {
    const core::InputDef* def = core::findInput(key);
    const InputSpec* spec = findInput(key);
    if (!def || !spec) return QString::fromStdString(key);
    QString label = QString::fromStdString(def->label());
    label[0] = label[0].toUpper();
    const QString unit = inputUnit(*spec, core::isRotational(direction_));
    return unit.isEmpty() ? label : QStringLiteral("%1 [%2]").arg(label, unit);
}

FitStart FitDialog::start() const {
    return static_cast<FitStart>(startFrom_->currentData().toInt());
}

void FitDialog::setStart(FitStart from) {
    const int i = startFrom_->findData(static_cast<int>(from));
    if (i == startFrom_->currentIndex())
        prepareStart();
    else
        startFrom_->setCurrentIndex(i);  // prepares it
}

void FitDialog::setNewDesignMode(bool on) {
    newDesignMode_ = on;
    apply_->setText(on ? QStringLiteral("Apply as New Design") : QStringLiteral("Apply to Design"));
    apply_->setToolTip(on ? QStringLiteral("Replace the design by a new one whose only direction "
                                           "is the fitted one (one undo step)")
                          : QStringLiteral("Replace the edited direction's inputs by the fitted "
                                           "ones (one undo step)"));
    setWindowTitle(on ? QStringLiteral("New Design from Measured Data")
                      : QStringLiteral("Fit to Measured Data"));
    if (on && start() != FitStart::Data) setStart(FitStart::Data);
}

void FitDialog::prepareStart() {
    startOutcome_.reset();
    inputs_->setRowCount(0);
    before_->setTable({});
    showLoopFigures(figuresBefore_, {});
    run_->setEnabled(false);
    status_->setStyleSheet(QString());
    if (data_.empty()) {
        status_->setText(QStringLiteral("No measured data shown: import a file first."));
        startNotes_->clear();
        return;
    }
    const FitStart from = start();
    if (from == FitStart::Data && !hasLoops(data_)) {
        status_->setText(QStringLiteral(
            "A stiffness table alone does not give the elastic curve: start from the current "
            "design, or import a loop test."));
        status_->setStyleSheet(QStringLiteral("color: #b00020"));
        startNotes_->clear();
        return;
    }
    status_->setText(from == FitStart::Data ? QStringLiteral("Reading the start off the data\u2026")
                                            : QStringLiteral("Comparing the current design\u2026"));
    inputs_->horizontalHeaderItem(kValue)->setText(
        from == FitStart::Data ? QStringLiteral("Start") : QStringLiteral("Current"));
    const std::vector<core::MeasuredData> measured = data_;
    const core::DirectionDesign current = current_;
    startWatcher_.setFuture(QtConcurrent::run([from, measured, current]() -> FitStartOutcome {
        FitStartOutcome o;
        o.from = from;
        try {
            if (from == FitStart::Data) {
                const core::StartDesign s = core::startDesignFromData(measured);
                o.design = s.design;
                o.free = s.free;
                o.notInformed = s.notInformed;
                o.notes = s.notes;
                o.problem = s.problem();
            } else {
                o.design = current;
                o.free = core::defaultFreeInputs(current);
            }
        } catch (const std::exception& e) {
            o.error = QString::fromStdString(e.what());
            return o;
        }
        try {
            o.before = core::compareWithMeasured(o.design, measured);
        } catch (const std::exception&) {
            // the current design has errors: the table stays empty, the fit says why
        }
        compareLoops(o.design, measured, false, o.loops);
        o.figures = core::loopFitFigures(o.design, measured);
        return o;
    }));
}

void FitDialog::onStartPrepared() {
    FitStartOutcome o = startWatcher_.result();
    if (o.from != start()) return;  // a start since replaced
    startOutcome_ = std::move(o);
    if (!startOutcome_->ok()) {
        status_->setText(startOutcome_->error);
        status_->setStyleSheet(QStringLiteral("color: #b00020"));
        startNotes_->clear();
        return;
    }
    QStringList notes;
    if (startOutcome_->from == FitStart::Data) {
        notes << QStringLiteral("<b>Start design read off the data</b> (routine %1):")
                     .arg(routineTitle(startOutcome_->design.routine));
        for (const std::string& n : startOutcome_->notes)
            notes << QStringLiteral("\u2022 ") + QString::fromStdString(n).toHtmlEscaped();
        if (!startOutcome_->notInformed.empty()) {
            QStringList labels;
            for (const std::string& k : startOutcome_->notInformed) labels << inputLabel(k);
            notes << QStringLiteral("<b>Not informed by the data, kept at the start:</b> ") +
                         labels.join(QStringLiteral(", ")).toHtmlEscaped();
        }
    } else {
        notes << QStringLiteral(
                     "Start: the current design (routine %1); the calibration points "
                     "are freed, bounds \u00bd\u20262\u00d7 (phases 0.2\u202645\u00b0).")
                     .arg(routineTitle(startOutcome_->design.routine));
    }
    startNotes_->setText(notes.join(QStringLiteral("<br>")));
    fillInputs();
    before_->setTable(startOutcome_->before);
    loops_ = startOutcome_->loops;
    showLoopFigures(figuresBefore_, startOutcome_->figures);
    loopTest_->blockSignals(true);
    loopTest_->clear();
    for (const FitLoopComparison& c : loops_) loopTest_->addItem(c.test);
    loopTest_->blockSignals(false);
    showLoop();
    const std::size_t tests = data_.size();
    status_->setText(
        QStringLiteral("%1 file%2 of measured data. Check the inputs to free, then press Fit.")
            .arg(tests)
            .arg(tests == 1 ? "" : "s"));
    run_->setEnabled(true);
    emit startPrepared();
}

void FitDialog::fillInputs() {
    if (!startOutcome_) return;
    const std::vector<core::FreeInput>& free = startOutcome_->free;
    inputs_->setRowCount(static_cast<int>(free.size()));
    core::DirectionDesign probe = startOutcome_->design;
    for (std::size_t i = 0; i < free.size(); ++i) {
        const int row = static_cast<int>(i);
        auto* key = readOnly(inputLabel(free[i].key));
        key->setData(Qt::UserRole, QString::fromStdString(free[i].key));
        key->setToolTip(QString::fromStdString(free[i].key));
        key->setFlags(key->flags() | Qt::ItemIsUserCheckable);
        key->setCheckState(Qt::Checked);
        inputs_->setItem(row, kKey, key);
        const double* v = core::designInput(probe, free[i].key);
        inputs_->setItem(row, kValue, readOnly(v ? number(*v) : QString()));
        // 0, 0 means the core's default bounds (fit.hpp): shown as the numbers they are
        double lower = free[i].lower, upper = free[i].upper;
        if (lower == 0.0 && upper == 0.0 && v) {
            const core::FreeInput bounds = core::withDefaultBounds(probe, free[i].key);
            lower = bounds.lower;
            upper = bounds.upper;
        }
        inputs_->setItem(row, kLower, new QTableWidgetItem(number(lower)));
        inputs_->setItem(row, kUpper, new QTableWidgetItem(number(upper)));
    }
}

void FitDialog::refreshCurrentValues() {
    current_ = controller_->presenter()->rubber();
    if (!startOutcome_ || startOutcome_->from != FitStart::Current) return;
    startOutcome_->design = current_;
    for (int r = 0; r < inputs_->rowCount(); ++r) {
        const double* v = core::designInput(
            current_, inputs_->item(r, kKey)->data(Qt::UserRole).toString().toStdString());
        inputs_->item(r, kValue)->setText(v ? number(*v) : QString());
    }
}

QStringList FitDialog::inputLabels() const {
    QStringList out;
    for (int r = 0; r < inputs_->rowCount(); ++r) out << inputs_->item(r, kKey)->text();
    return out;
}

std::vector<core::FreeInput> FitDialog::freeInputs() const {
    std::vector<core::FreeInput> out;
    for (int r = 0; r < inputs_->rowCount(); ++r) {
        if (inputs_->item(r, kKey)->checkState() != Qt::Checked) continue;
        core::FreeInput f;
        f.key = inputs_->item(r, kKey)->data(Qt::UserRole).toString().toStdString();
        bool okLo = false, okHi = false;
        f.lower = inputs_->item(r, kLower)->text().toDouble(&okLo);
        f.upper = inputs_->item(r, kUpper)->text().toDouble(&okHi);
        if (!okLo || !okHi) f.lower = f.upper = std::nan("");  // rejected by run()
        out.push_back(f);
    }
    return out;
}

void FitDialog::setFreeKeys(const std::vector<std::string>& keys) {
    const std::set<std::string> wanted(keys.begin(), keys.end());
    for (int r = 0; r < inputs_->rowCount(); ++r) {
        QTableWidgetItem* k = inputs_->item(r, kKey);
        k->setCheckState(wanted.count(k->data(Qt::UserRole).toString().toStdString())
                             ? Qt::Checked
                             : Qt::Unchecked);
    }
}

void FitDialog::setObjective(core::FitObjective o) {
    objective_->setCurrentIndex(objective_->findData(static_cast<int>(o)));
}

void FitDialog::setMaxEvaluations(int n) {
    maxEvaluations_->setValue(n);
}

bool FitDialog::run() {
    if (isRunning()) return false;
    QString error;
    if (!startReady() || !startOutcome_->ok())
        error = data_.empty() ? QStringLiteral("No measured data shown: import a file first.")
                              : QStringLiteral("The start is not ready: %1").arg(status_->text());
    core::FitProblem problem;
    if (error.isEmpty()) {
        problem = startOutcome_->problem;
        problem.start = startOutcome_->design;
        problem.free = freeInputs();
        problem.objective = static_cast<core::FitObjective>(objective_->currentData().toInt());
        problem.maxEvaluations = maxEvaluations_->value();
        if (problem.free.empty()) error = QStringLiteral("Check at least one input to free.");
        for (const core::FreeInput& f : problem.free)
            if (!std::isfinite(f.lower) || !std::isfinite(f.upper))
                error = QStringLiteral("The bounds of %1 are not numbers.").arg(inputLabel(f.key));
    }
    if (!error.isEmpty()) {
        status_->setText(error);
        status_->setStyleSheet(QStringLiteral("color: #b00020"));
        return false;
    }
    sink_ = std::make_shared<FitProgress>();
    std::shared_ptr<FitProgress> sink = sink_;
    outcome_.reset();
    running_ = true;
    run_->setEnabled(false);
    startFrom_->setEnabled(false);
    cancel_->setEnabled(true);
    apply_->setEnabled(false);
    progress_->setValue(0);
    status_->setStyleSheet(QString());
    status_->setText(QStringLiteral("Fitting\u2026"));
    const std::vector<core::MeasuredData> measured = data_;
    const std::vector<FitLoopComparison> startLoops = startOutcome_->loops;
    watcher_.setFuture(QtConcurrent::run([problem, measured, sink, startLoops]() -> FitOutcome {
        FitOutcome o;
        o.loops = startLoops;
        try {
            o.result = core::fitDesign(problem, measured, sink.get());
            if (o.result.ok) compareLoops(o.result.design, measured, true, o.loops);
        } catch (const std::exception& e) {
            o.error = QString::fromStdString(e.what());
        }
        return o;
    }));
    poll_.start();
    return true;
}

void FitDialog::cancel() {
    if (sink_) sink_->requestCancel();
    status_->setText(QStringLiteral("Cancelling\u2026"));
}

void FitDialog::pollProgress() {
    if (!sink_) return;
    progress_->setValue(static_cast<int>(std::lround(1000.0 * sink_->fraction())));
    const std::string stage = sink_->stage();
    if (!stage.empty() && !sink_->cancelRequested())
        status_->setText(QStringLiteral("Fitting: %1").arg(QString::fromStdString(stage)));
}

void FitDialog::onFinished() {
    poll_.stop();
    running_ = false;
    outcome_ = watcher_.result();
    run_->setEnabled(true);
    startFrom_->setEnabled(true);
    cancel_->setEnabled(false);
    progress_->setValue(outcome_->ok() && !outcome_->result.cancelled ? 1000 : progress_->value());
    showResult();  // nothing is applied until the user presses Apply
    emit finished();
}

QString FitDialog::reportText() const {
    if (!outcome_ || !outcome_->ok()) return {};
    const core::FitResult& r = outcome_->result;
    QStringList lines;
    for (const core::InputCorrelation& c : r.correlations)
        lines << QStringLiteral(
                     "Strongly correlated: %1 and %2 (%3): the data fix a combination of them, "
                     "not each.")
                     .arg(inputLabel(c.first), inputLabel(c.second), sig(c.correlation, 3));
    if (startOutcome_ && startOutcome_->from == FitStart::Data &&
        !startOutcome_->notInformed.empty()) {
        QStringList labels;
        for (const std::string& k : startOutcome_->notInformed) labels << inputLabel(k);
        lines << QStringLiteral("Not informed by the data, kept at the start value: ") +
                     labels.join(QStringLiteral(", ")) + QStringLiteral(".");
    }
    const bool rot = core::isRotational(direction_);
    lines << QStringLiteral(
                 "Physical limits: friction %6 %2 \u2264 x2 \u2264 %1 %2, Ffmax \u2264 %3 %4, "
                 "friction loop from rest steady within %5 cycles at the largest test amplitude.")
                 .arg(sig(r.limits.maxFrictionX2Mm), unitText(core::UnitKind::Length, rot),
                      sig(r.limits.maxFfmaxN), unitText(core::UnitKind::Force, rot))
                 .arg(core::kMaxFrictionRunInCycles)
                 .arg(sig(r.limits.minFrictionX2Mm));
    for (const std::string& l : r.familyLimits)
        lines << QStringLiteral("The model cannot follow the data here: ") +
                     QString::fromStdString(l);
    if (!r.loopsAfter.empty())
        lines << QStringLiteral(
            "Loop tests: the objective weighs the steady loop; the run from rest over each "
            "record (as a solver runs it) is reported beside it in the tables, not weighed.");
    return lines.join(QStringLiteral("\n"));
}

void FitDialog::showResult() {
    if (!outcome_) return;
    if (!outcome_->ok()) {
        status_->setText(outcome_->error);
        status_->setStyleSheet(QStringLiteral("color: #b00020"));
        return;
    }
    const core::FitResult& r = outcome_->result;
    status_->setStyleSheet(!r.ok ? QStringLiteral("color: #b00020")
                                 : (r.converged ? QString() : QStringLiteral("color: #8a5a00")));
    status_->setText(outcomeText(r));
    before_->setTable(r.before);
    after_->setTable(r.after);
    showLoopFigures(figuresBefore_, r.loopsBefore);
    showLoopFigures(figuresAfter_, r.loopsAfter);
    changes_->setRowCount(static_cast<int>(r.free.size()));
    core::DirectionDesign startDesign = startOutcome_ ? startOutcome_->design : current_;
    core::DirectionDesign fitted = r.design;
    for (std::size_t i = 0; i < r.free.size(); ++i) {
        const core::FreeInput& f = r.free[i];
        const core::InputDetermination* d =
            i < r.determination.size() ? &r.determination[i] : nullptr;
        const double* a = core::designInput(startDesign, f.key);
        const double* b = core::designInput(fitted, f.key);
        const int row = static_cast<int>(i);
        auto* label = readOnly(inputLabel(f.key));
        label->setToolTip(inputLabel(f.key) + QStringLiteral(" (") + QString::fromStdString(f.key) +
                          QStringLiteral(")"));
        changes_->setItem(row, kRInput, label);
        changes_->setItem(row, kRStart, readOnly(a ? sig(*a) : QString()));
        changes_->setItem(row, kRFitted, readOnly(b ? sig(*b) : QString()));
        QString se = QStringLiteral("\u2013");
        QString note;
        if (d && std::isfinite(d->standardError)) {
            se = sig(d->standardError, 3);
            if (d->value != 0.0)
                se += QStringLiteral(" (%1 %)").arg(
                    sig(100.0 * d->standardError / std::abs(d->value), 2));
        } else if (d) {
            se = QStringLiteral("not determined");
        }
        if (d && d->atLowerBound) note = QStringLiteral("  at lower bound");
        if (d && d->atUpperBound) note = QStringLiteral("  at upper bound");
        auto* seItem = readOnly(se);
        if (d && !std::isfinite(d->standardError)) seItem->setForeground(QColor(0xb0, 0x00, 0x20));
        changes_->setItem(row, kRError, seItem);
        auto* bounds =
            readOnly(QStringLiteral("%1 \u2026 %2%3").arg(sig(f.lower), sig(f.upper), note));
        if (!note.isEmpty()) bounds->setForeground(QColor(0xb0, 0x00, 0x20));
        changes_->setItem(row, kRBounds, bounds);
    }
    report_->setText(reportText());
    if (!outcome_->loops.empty()) loops_ = outcome_->loops;
    showLoop();
    apply_->setEnabled(r.ok);
}

QString FitDialog::outcomeText(const core::FitResult& r) const {
    QStringList lines;
    switch (r.outcome) {
        case core::FitOutcome::Converged:
            // (Ceres's figures end in a full stop of their own)
            lines << QStringLiteral("Converged by the %1.")
                         .arg(QString::fromStdString(r.stopCriterion)
                                  .replace(QStringLiteral(".)"), QStringLiteral(")")));
            break;
        case core::FitOutcome::Budget:
            lines << QStringLiteral(
                "Stopped at the evaluation budget (not converged): the best design so far is "
                "kept; raise the budget to go on.");
            break;
        case core::FitOutcome::Cancelled:
            lines << QStringLiteral("Cancelled: the best design so far is kept.");
            break;
        case core::FitOutcome::Failed:
            lines << QStringLiteral("Failed (%1).")
                         .arg(QString::fromStdString(
                             r.optimiserError.empty() ? std::string("no run") : r.optimiserError));
            break;
        case core::FitOutcome::NoValidDesign:
            lines << QStringLiteral("No valid design found.");
            break;
    }
    lines << QStringLiteral("%1 evaluations; objective %2 \u2192 %3.")
                 .arg(r.evaluations)
                 .arg(std::isfinite(r.objectiveStart) ? number(r.objectiveStart)
                                                      : QStringLiteral("n/a (start not admitted)"),
                      number(r.objectiveEnd));
    if (r.starts > 0)
        lines << QStringLiteral("%1 of %2 starts reached the same optimum.")
                     .arg(r.startsAtOptimum)
                     .arg(r.starts);
    if (!r.heldByBound.empty()) {
        QStringList held;
        for (const std::string& k : r.heldByBound) held << inputLabel(k);
        lines << QStringLiteral("Held by a bound (the optimum may lie beyond it: widen it): %1.")
                     .arg(held.join(QStringLiteral(", ")));
    }
    for (const std::string& h : r.heldByLimit)
        lines << QStringLiteral("Held by a physical limit: %1.").arg(QString::fromStdString(h));
    if (!r.optionalStage.empty())
        lines << QStringLiteral("Second stage: %1.").arg(QString::fromStdString(r.optionalStage));
    for (const std::string& n : r.startNotes)
        lines << QStringLiteral("Start: %1.").arg(QString::fromStdString(n));
    return lines.join(QStringLiteral("\n"));
}

void FitDialog::showLoopFigures(QTableWidget* table,
                                const std::vector<core::LoopFitFigures>& figures) {
    table->setRowCount(static_cast<int>(figures.size()));
    for (std::size_t i = 0; i < figures.size(); ++i) {
        const int row = static_cast<int>(i);
        // the test as the loop plot names it (same order: the data's loop tests)
        const QString name =
            i < loops_.size() ? loops_[i].test : QString::fromStdString(figures[i].test);
        auto* test = readOnly(name);
        test->setToolTip(name);
        table->setItem(row, 0, test);
        auto pct = [](double v) {
            auto* item = readOnly(std::isfinite(v) ? QStringLiteral("%1 %").arg(sig(v, 3))
                                                   : QStringLiteral("\u2013"));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            return item;
        };
        table->setItem(row, 1, pct(figures[i].steadyRmsPct));
        table->setItem(row, 2, pct(figures[i].fromRestRmsPct));
    }
    table->setVisible(!figures.empty());
    // as tall as its rows (a few loop tests), so the deviation table keeps the room
    table->resizeRowsToContents();
    int h = table->horizontalHeader()->sizeHint().height() + 2 * table->frameWidth();
    for (int r = 0; r < table->rowCount(); ++r) h += table->rowHeight(r);
    table->setMaximumHeight(std::min(h, 160));
    table->setMinimumHeight(std::min(h, 160));
}

void FitDialog::showLoop() {
    PlotContent content;
    const int i = loopTest_->currentIndex();
    if (i < 0 || i >= static_cast<int>(loops_.size())) {
        content.placeholder = QStringLiteral("No loop test");
        loopPlot_->setContent(std::move(content));
        return;
    }
    const FitLoopComparison& c = loops_[static_cast<std::size_t>(i)];
    Series measured;
    measured.name = QStringLiteral("measured");
    measured.x = c.measuredX;
    measured.y = c.measuredF;
    measured.color = QColor(0x55, 0x55, 0x55);
    measured.line = LineStyle::None;
    measured.markers = true;
    measured.markerShape = MarkerShape::Disc;
    measured.markerSizePx = 3.0;
    measured.parametric = true;
    content.series.push_back(std::move(measured));
    const auto loop = [&](const std::vector<double>& f, const QString& name, int colour,
                          LineStyle style) {
        if (f.empty() || f.size() != c.periodX.size()) return;
        Series s;
        s.name = name;
        s.x = c.periodX;
        s.y = f;
        s.x.push_back(s.x.front());  // closed
        s.y.push_back(s.y.front());
        s.color = paletteColor(colour);
        s.line = style;
        s.parametric = true;
        content.series.push_back(std::move(s));
    };
    // told apart without colour vision too: Okabe-Ito blue dashed, vermillion solid, and the
    // measured points grey discs
    loop(c.startF, QStringLiteral("start"), 0, LineStyle::Dashed);
    loop(c.fittedF, QStringLiteral("fitted"), 1, LineStyle::Solid);
    loopPlot_->setContent(std::move(content));
}

bool FitDialog::apply() {
    if (!outcome_ || !outcome_->ok() || !outcome_->result.ok) return false;
    core::Design d = controller_->presenter()->design();
    if (newDesignMode_) {
        // as `bushing-cli fit` without --design: the fitted direction alone
        d.directions.clear();
        d.sameAs.clear();
        d.directions[direction_] = outcome_->result.design;
        if (!d.measured.empty())
            d.name =
                "fitted to " +
                QFileInfo(QString::fromStdString(d.measured.front().path)).fileName().toStdString();
    } else {
        d.directions[inputsDirection(d)] = outcome_->result.design;
    }
    controller_->presenter()->setDesign(
        std::move(d),
        newDesignMode_
            ? QStringLiteral("New design from measured data")
            : QStringLiteral("Apply fit to measured data (%1)").arg(directionTitle(direction_)));
    status_->setText(
        status_->text() + QStringLiteral("\n") +
        (newDesignMode_
             ? QStringLiteral("Applied as a new design: direction %1 fitted, the others not "
                              "modelled (Edit > Undo restores the previous design).")
             : QStringLiteral("Applied to direction %1 (Edit > Undo restores the inputs)."))
            .arg(directionTitle(direction_)));
    apply_->setEnabled(false);
    refreshCurrentValues();
    return true;
}

namespace {
QString noStiffnessPoints() {
    return QStringLiteral(
        "No stiffness points: the fit reads |K*| and the loss angle of stiffness tables and of "
        "sine tests (a constant-speed triangle test has no single frequency). Import a table or "
        "sine tests.");
}
}  // namespace

void FitDialog::fillKvAmplitudes() {
    kvPoints_ = core::stiffnessPoints(data_);
    std::vector<double> amplitudes;
    for (const core::StiffnessPoint& p : kvPoints_) {
        const bool known = std::any_of(amplitudes.begin(), amplitudes.end(), [&](double a) {
            return core::sameAmplitude(a, p.amplitudeMm);
        });
        if (!known) amplitudes.push_back(p.amplitudeMm);
    }
    std::sort(amplitudes.begin(), amplitudes.end());
    kvAmplitude_->clear();
    for (double a : amplitudes) {
        const auto n = std::count_if(
            kvPoints_.begin(), kvPoints_.end(),
            [&](const core::StiffnessPoint& p) { return core::sameAmplitude(a, p.amplitudeMm); });
        kvAmplitude_->addItem(
            a > 0.0 ? QStringLiteral("%1 %2 (%3 points)")
                          .arg(QString::number(a, 'g', 4),
                               unitText(core::UnitKind::Length, core::isRotational(direction_)))
                          .arg(n)
                    : QStringLiteral("no amplitude (%1 points)").arg(n),
            a);
    }
    if (kvAmplitude_->count() == 0) kvResult_->setText(noStiffnessPoints());
    // start at the design's x0 when the data has it
    for (int i = 0; i < kvAmplitude_->count(); ++i)
        if (core::sameAmplitude(current_.calibration.amplitudeMm,
                                kvAmplitude_->itemData(i).toDouble()))
            kvAmplitude_->setCurrentIndex(i);
}

bool FitDialog::fitKelvinVoigt() {
    if (kvWatcher_.isRunning()) return false;
    kv_.reset();
    kvOutcome_.reset();
    kvApply_->setEnabled(false);
    if (kvAmplitude_->currentIndex() < 0) {
        kvResult_->setText(noStiffnessPoints());
        return false;
    }
    const double a = kvAmplitude_->currentData().toDouble();
    std::vector<core::StiffnessPoint> points;
    for (const core::StiffnessPoint& p : kvPoints_)
        if (core::sameAmplitude(a, p.amplitudeMm)) points.push_back(p);
    const auto form = static_cast<core::KelvinVoigtForm>(kvForm_->currentData().toInt());
    const core::DirectionDesign kvStart = current_;
    kvResult_->setStyleSheet(QString());
    kvResult_->setText(QStringLiteral("Fitting K, b, \u03b1\u2026"));
    kvWatcher_.setFuture(QtConcurrent::run([points, form, kvStart]() -> KelvinVoigtOutcome {
        KelvinVoigtOutcome o;
        try {
            o.fit = core::fitFractionalKelvinVoigt(points, form);
        } catch (const std::exception& e) {
            o.error = QString::fromStdString(e.what());
            return o;
        }
        try {
            o.applied = core::applyKelvinVoigtFit(kvStart, *o.fit, &o.note);
        } catch (const std::exception& e) {
            o.applyError = QString::fromStdString(e.what());
        }
        return o;
    }));
    return true;
}

void FitDialog::onKelvinVoigtFinished() {
    kvOutcome_ = kvWatcher_.result();
    if (!kvOutcome_->error.isEmpty()) {
        kvResult_->setText(kvOutcome_->error);
        kvResult_->setStyleSheet(QStringLiteral("color: #b00020"));
        emit kelvinVoigtFinished();
        return;
    }
    kv_ = kvOutcome_->fit;
    const auto form = static_cast<core::KelvinVoigtForm>(kvForm_->currentData().toInt());
    QString text = QStringLiteral("K = %1 N/mm").arg(number(kv_->kNPerMm));
    if (form == core::KelvinVoigtForm::WithFriction)
        text += QStringLiteral(", K'' = %1 N/mm").arg(number(kv_->lossNPerMm));
    text += QStringLiteral(
                ", b = %1 N\u00b7s^\u03b1/mm, \u03b1 = %2\nresidual "
                "\u03a3|K\u209b\u2212K\u2098|\u00b2/|K\u2098|\u00b2 = %3 over %4 points")
                .arg(number(kv_->bNsAlphaPerMm), QString::number(kv_->alpha, 'f', 4),
                     number(kv_->residual))
                .arg(kv_->points);
    if (!kvOutcome_->applyError.isEmpty())
        text += QStringLiteral("\nCannot be applied: ") + kvOutcome_->applyError;
    kvResult_->setText(text);
    kvApply_->setEnabled(kvOutcome_->applied.has_value());
    emit kelvinVoigtFinished();
}

bool FitDialog::applyKelvinVoigt() {
    if (!kvOutcome_ || !kvOutcome_->applied) return false;
    core::Design d = controller_->presenter()->design();
    d.directions[inputsDirection(d)] = *kvOutcome_->applied;
    controller_->presenter()->setDesign(std::move(d),
                                        QStringLiteral("Apply fractional Kelvin-Voigt fit"));
    kvResult_->setText(kvResult_->text() + QStringLiteral("\nApplied as fractional-kv.") +
                       (kvOutcome_->note.empty()
                            ? QString()
                            : QStringLiteral(" ") + QString::fromStdString(kvOutcome_->note)));
    kvApply_->setEnabled(false);
    refreshCurrentValues();
    return true;
}

QString FitDialog::statusText() const {
    return status_->text();
}

}  // namespace bushing::ui
