#include "bushing/ui/runin_window.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>
#include <vector>

#include "bushing/core/design/validity.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/desktop_habits.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

namespace {

// The texts below say "1 %": the core's tolerances of the run-in and of the friction check.
static_assert(core::kRunInKDynTolerance == 0.01 && core::kFrictionRunInTolerance == 0.01);

// Cycle `number` of `count` from light to dark blue: the run-in reads from pale to deep.
QColor cycleShade(int number, int count) {
    const double s = count > 1 ? static_cast<double>(number - 1) / (count - 1) : 1.0;
    return QColor::fromHsvF(0.57f, static_cast<float>(0.4 + 0.6 * s),
                            static_cast<float>(0.88 - 0.43 * s));
}

QTableWidgetItem* cell(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

QString signedNum(double v, int decimals) {
    return (v >= 0.0 ? QStringLiteral("+") : QString()) + QString::number(v, 'f', decimals);
}

QString seconds(double s) {
    return QString::number(s, s < 10.0 ? 'g' : 'f', s < 10.0 ? 2 : 0);
}

}  // namespace

RunInWindow::RunInWindow(DesignPresenter* presenter, QWidget* parent)
    : QWidget(parent, Qt::Window),
      presenter_(presenter),
      shown_(new QSpinBox),
      simulated_(new QSpinBox),
      start_(new QComboBox),
      amplitude_(new SignificantSpinBox),
      frequency_(new SignificantSpinBox),
      point_(new QLabel),
      summary_(new QLabel),
      details_(new QLabel),
      plot_(new PlotView({.title = QStringLiteral("Loops from rest and the steady loop"),
                          .exportName = QStringLiteral("runin_loops"),
                          .xLabel = QStringLiteral("Displacement x [mm]"),
                          .yLabel = QStringLiteral("Force F [N]"),
                          .symmetricX = true,
                          .symmetricY = true})),
      table_(new QTableWidget) {
    setObjectName(QStringLiteral("runInWindow"));
    setWindowTitle(
        QStringLiteral("Run-in from Rest \u2014 the first cycles as a solver sees them"));
    plot_->setObjectName(QStringLiteral("plot:runIn"));

    shown_->setObjectName(QStringLiteral("runIn:shownCycles"));
    shown_->setRange(1, kMaxShownCycles);
    shown_->setValue(kDefaultShownCycles);
    shown_->setToolTip(QStringLiteral("Cycles from rest drawn on the plot"));
    simulated_->setObjectName(QStringLiteral("runIn:simulatedCycles"));
    simulated_->setRange(1, core::kMaxRunInCycles);
    simulated_->setValue(core::kDefaultRunInCycles);
    simulated_->setToolTip(
        QStringLiteral("Cycles simulated from rest: the table and the count cover these"));
    start_->setObjectName(QStringLiteral("runIn:start"));
    start_->addItem(QStringLiteral("at the centre, x = 0"),
                    static_cast<int>(core::RunInStart::Centre));
    start_->addItem(QStringLiteral("at a turning point, held at \u2212x\u2080"),
                    static_cast<int>(core::RunInStart::TurningPoint));
    start_->setToolTip(QStringLiteral(
        "Centre: x = x\u2080 sin(2\u03c0ft), a vibration setting in about the static position. "
        "Turning point: x = \u2212x\u2080 cos(2\u03c0ft) from rest held at \u2212x\u2080, the "
        "worst start (the steady loop is centred half a stroke away)."));
    amplitude_->setObjectName(QStringLiteral("runIn:amplitude"));
    amplitude_->setRange(0.0, 1e4);
    amplitude_->setSpecialValueText(QStringLiteral("auto"));
    amplitude_->setKeyboardTracking(false);
    amplitude_->setToolTip(
        QStringLiteral("Amplitude of the run-in, any value; auto: the measured loop test's "
                       "shown with the direction, else the direction's reference amplitude"));
    frequency_->setObjectName(QStringLiteral("runIn:frequency"));
    frequency_->setRange(0.0, 1e4);
    frequency_->setSpecialValueText(QStringLiteral("auto"));
    frequency_->setKeyboardTracking(false);
    frequency_->setSuffix(QStringLiteral(" Hz"));
    frequency_->setToolTip(
        QStringLiteral("Frequency of the run-in, any value; auto: the measured loop test's "
                       "shown with the direction, else the plot bar's loop frequency"));
    auto* controls = new QHBoxLayout;
    controls->addWidget(new QLabel(QStringLiteral("Start from rest")));
    controls->addWidget(start_);
    controls->addSpacing(12);
    controls->addWidget(new QLabel(QStringLiteral("amplitude")));
    controls->addWidget(amplitude_);
    controls->addWidget(new QLabel(QStringLiteral("at")));
    controls->addWidget(frequency_);
    controls->addSpacing(12);
    controls->addWidget(new QLabel(QStringLiteral("Cycles drawn")));
    controls->addWidget(shown_);
    controls->addSpacing(12);
    controls->addWidget(new QLabel(QStringLiteral("simulated")));
    controls->addWidget(simulated_);
    controls->addSpacing(12);
    controls->addWidget(point_, 1);

    summary_->setObjectName(QStringLiteral("runIn:summary"));
    QFont bold = summary_->font();
    bold.setBold(true);
    summary_->setFont(bold);
    summary_->setWordWrap(true);
    details_->setWordWrap(true);
    details_->setStyleSheet(QStringLiteral("color: #505050"));

    table_->setObjectName(QStringLiteral("runIn:table"));
    table_->setColumnCount(7);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->setVisible(false);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().lineSpacing() + 4);
    table_->setAlternatingRowColors(true);
    table_->setMinimumWidth(360);

    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(plot_);
    split->addWidget(table_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    split->setChildrenCollapsible(false);

    auto* close = new QPushButton(QStringLiteral("Close"));
    connect(close, &QPushButton::clicked, this, &QWidget::close);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(close);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addWidget(summary_);
    layout->addWidget(details_);
    layout->addWidget(split, 1);
    layout->addLayout(buttons);

    connect(shown_, &QSpinBox::valueChanged, this, [this](int v) {
        if (simulated_->value() < v) simulated_->setValue(v);  // simulates what it draws
        drawLoops();
    });
    connect(simulated_, &QSpinBox::valueChanged, this, [this](int v) {
        if (shown_->value() > v) shown_->setValue(v);
        refresh();
    });
    connect(start_, &QComboBox::currentIndexChanged, this, [this] { refresh(); });
    connect(amplitude_, &QDoubleSpinBox::valueChanged, this, [this] { refresh(); });
    connect(frequency_, &QDoubleSpinBox::valueChanged, this, [this] { refresh(); });
    connect(&watcher_, &QFutureWatcher<core::RunIn>::finished, this, &RunInWindow::onFinished);
    // the design, the direction or the loop frequency changed: its evaluation follows
    connect(presenter_, &DesignPresenter::evaluated, this, [this] {
        if (isVisible()) refresh();
    });
    resizeToFit(this, QSize(1300, 760));
}

RunInWindow::~RunInWindow() {
    watcher_.waitForFinished();
}

void RunInWindow::setShownCycles(int cycles) {
    shown_->setValue(cycles);
}

void RunInWindow::setSimulatedCycles(int cycles) {
    simulated_->setValue(cycles);
}

void RunInWindow::setStart(core::RunInStart start) {
    start_->setCurrentIndex(start_->findData(static_cast<int>(start)));
}

void RunInWindow::setAmplitude(double amplitudeMm) {
    amplitude_->setValue(amplitudeMm);
}

void RunInWindow::setFrequency(double frequencyHz) {
    frequency_->setValue(frequencyHz);
}

int RunInWindow::shownCycles() const {
    return shown_->value();
}

core::RunInRequest RunInWindow::request() const {
    core::RunInRequest q;
    q.direction = presenter_->direction();
    // auto: the first loop test shown with the direction, else the reference amplitude and
    // the plot's loop frequency (<= 0: the direction's own)
    const core::MeasuredLoop* test = nullptr;
    for (const auto& d : presenter_->measuredData())
        if (d && !d->loops.empty() && !test) test = &d->loops.front();
    q.amplitudeMm = amplitude_->value() > 0.0 ? amplitude_->value()
                    : test                    ? test->amplitudeMm
                                              : core::referenceAmplitudeMm(presenter_->rubber());
    q.frequencyHz = frequency_->value() > 0.0 ? frequency_->value()
                    : test                    ? test->frequencyHz
                                              : presenter_->plotOptions().loopFrequencyHz;
    q.cycles = simulated_->value();
    q.start = static_cast<core::RunInStart>(start_->currentData().toInt());
    return q;
}

QString RunInWindow::summary() const {
    return summary_->text();
}

void RunInWindow::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    refresh();
}

void RunInWindow::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && event->modifiers() == Qt::NoModifier) {
        close();
        return;
    }
    QWidget::keyPressEvent(event);
}

void RunInWindow::refresh() {
    if (running_) {
        pending_ = true;  // started when the running one is done: the newest request wins
        return;
    }
    start();
}

void RunInWindow::start() {
    pending_ = false;
    if (presenter_->directionState() == DirectionState::NotModelled) {
        result_.reset();
        showMessage(QStringLiteral("Direction %1 is not modelled.")
                        .arg(directionTitle(presenter_->direction())),
                    false);
        drawLoops();
        return;
    }
    amplitude_->setSuffix(
        QStringLiteral(" ") +
        unitText(core::UnitKind::Length, core::isRotational(presenter_->direction())));
    const core::DirectionDesign design = presenter_->rubber();
    const core::RunInRequest q = request();
    summary_->setText(QStringLiteral("Running the first %1 from rest\u2026")
                          .arg(countText(q.cycles, QStringLiteral("cycle"))));
    running_ = true;
    watcher_.setFuture(QtConcurrent::run([design, q] { return core::runInFromRest(design, q); }));
}

void RunInWindow::onFinished() {
    running_ = false;
    if (pending_) {  // the design changed meanwhile: this result is not the current one
        start();
        return;
    }
    display(watcher_.result());
}

void RunInWindow::showMessage(const QString& text, bool error) {
    summary_->setText(text);
    summary_->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
    details_->clear();
    table_->setRowCount(0);
}

void RunInWindow::display(const core::RunIn& r) {
    if (!r.ok()) {
        result_.reset();
        QString text = QStringLiteral("No run-in: the design does not calibrate.");
        for (const core::Issue& i : r.issues)
            if (i.severity == core::Severity::Error) {
                text = QString::fromStdString(i.message);
                break;
            }
        showMessage(text, true);
        drawLoops();
        return;
    }
    result_ = r;
    const bool rotational = r.units.rotational;
    const QString length = unitText(core::UnitKind::Length, rotational);
    const QString stiffness = unitText(core::UnitKind::Stiffness, rotational);
    const QString f = QString::number(r.frequencyHz, 'g', 4);
    const QString x0 = QString::fromStdString(r.titles.amplitudeSymbol);
    point_->setText(QStringLiteral("Direction %1: x = %2, %3 = %4 %5, f = %6 Hz")
                        .arg(directionTitle(presenter_->direction()),
                             r.start == core::RunInStart::Centre
                                 ? QStringLiteral("%1 sin(2\u03c0ft)").arg(x0)
                                 : QStringLiteral("\u2212%1 cos(2\u03c0ft)").arg(x0),
                             x0, QString::number(r.amplitudeMm, 'g', 4), length, f));
    summary_->setStyleSheet(QString());
    if (const auto n = r.cyclesToSteady)
        summary_->setText(
            QStringLiteral("K_dyn within 1 % of steady after %1 cycle%2 (%3 s at %4 Hz)")
                .arg(*n)
                .arg(*n == 1 ? "" : "s")
                .arg(seconds(*r.timeToSteadyS()), f));
    else
        summary_->setText(
            QStringLiteral("K_dyn not within 1 % of steady in %1 (%2 s at %3 Hz): "
                           "simulate more cycles")
                .arg(countText(static_cast<long long>(r.cycles.size()), QStringLiteral("cycle")))
                .arg(seconds(static_cast<double>(r.cycles.size()) / r.frequencyHz), f));
    QStringList notes;
    const QString force = unitText(core::UnitKind::Force, rotational);
    if (const auto n = r.loopCyclesToSteady)
        notes << QStringLiteral(
                     "The loop itself is within 1 % of the steady peak force (%1 %2) "
                     "after %3 cycle%4 (%5 s).")
                     .arg(QString::number(r.steady.peakForceN, 'f', 0), force)
                     .arg(*n)
                     .arg(*n == 1 ? "" : "s")
                     .arg(seconds(*r.loopTimeToSteadyS()));
    else
        notes << QStringLiteral(
                     "The loop itself is not within 1 % of the steady peak force (%1 "
                     "%2) in %3: it still drifts (mean force).")
                     .arg(QString::number(r.steady.peakForceN, 'f', 0), force)
                     .arg(countText(static_cast<long long>(r.cycles.size()),
                                    QStringLiteral("cycle")));
    if (r.frictionOnlyCycles && *r.frictionOnlyCycles > 0)
        notes << QStringLiteral(
                     "The friction element alone, from rest at a turning point (the "
                     "worst start), is within 1 % of its steady peak force after %1 "
                     "cycle%2.")
                     .arg(*r.frictionOnlyCycles)
                     .arg(*r.frictionOnlyCycles == 1 ? "" : "s");
    else if (!r.frictionOnlyCycles)
        notes << QStringLiteral(
                     "The friction element alone, from rest at a turning point, is "
                     "not within 1 % of its steady peak force in %1.")
                     .arg(countText(static_cast<long long>(r.cycles.size()),
                                    QStringLiteral("cycle")));
    if (!r.note.empty()) notes << QStringLiteral("The %1.").arg(QString::fromStdString(r.note));
    details_->setText(notes.join(QLatin1Char(' ')));

    table_->setHorizontalHeaderLabels(
        {QStringLiteral("Cycle"), QStringLiteral("K_dyn [%1]").arg(stiffness),
         QStringLiteral("\u0394K [%]"), QStringLiteral("Loss angle [deg]"),
         QStringLiteral("\u0394\u03b4 [deg]"),
         QStringLiteral("Mean %1 [%2]")
             .arg(QString::fromStdString(r.units.forceSymbol),
                  unitText(core::UnitKind::Force, rotational)),
         QStringLiteral("max |\u0394%1| [%2]")
             .arg(QString::fromStdString(r.units.forceSymbol), force)});
    table_->setRowCount(static_cast<int>(r.cycles.size()) + 1);
    for (std::size_t i = 0; i < r.cycles.size(); ++i) {
        const core::RunInCycle& c = r.cycles[i];
        const int row = static_cast<int>(i);
        table_->setItem(row, 0, cell(QString::number(c.number)));
        table_->setItem(row, 1, cell(QString::number(c.harmonic.kDynNPerMm, 'f', 1)));
        table_->setItem(row, 2, cell(signedNum(100.0 * c.kDynDeviation, 2)));
        table_->setItem(row, 3, cell(QString::number(c.harmonic.lossAngleDeg, 'f', 2)));
        table_->setItem(row, 4, cell(signedNum(c.lossAngleDifferenceDeg, 2)));
        table_->setItem(row, 5, cell(signedNum(c.meanForceN, 1)));
        table_->setItem(row, 6, cell(QString::number(c.forceDifferenceN, 'f', 1)));
        // green where the cycle is steady by that column's count: K_dyn by cyclesToSteady,
        // the loop's offset and shape (mean force, max |dF|) by loopCyclesToSteady (from a
        // turning point the loop drifts with the steady K_dyn); the loss angle has no count
        const QColor steady(0, 110, 60);
        const bool kSteady = r.cyclesToSteady && c.number >= *r.cyclesToSteady;
        const bool loopSteady = r.loopCyclesToSteady && c.number >= *r.loopCyclesToSteady;
        for (int col : {1, 2})
            if (kSteady) table_->item(row, col)->setForeground(steady);
        for (int col : {5, 6})
            if (loopSteady) table_->item(row, col)->setForeground(steady);
        if (kSteady && loopSteady) table_->item(row, 0)->setForeground(steady);
    }
    const int last = static_cast<int>(r.cycles.size());
    table_->setItem(last, 0, cell(QStringLiteral("steady")));
    table_->setItem(last, 1, cell(QString::number(r.steady.harmonic.kDynNPerMm, 'f', 1)));
    table_->setItem(last, 2, cell(QString()));
    table_->setItem(last, 3, cell(QString::number(r.steady.harmonic.lossAngleDeg, 'f', 2)));
    table_->setItem(last, 4, cell(QString()));
    table_->setItem(last, 5, cell(QString()));
    table_->setItem(last, 6, cell(QString()));
    table_->resizeColumnsToContents();
    // every column in view (the plot takes what is left)
    table_->setMinimumWidth(table_->horizontalHeader()->length() + 2 * table_->frameWidth() +
                            table_->verticalScrollBar()->sizeHint().width() + 2);
    drawLoops();
}

void RunInWindow::drawLoops() {
    PlotContent c;
    if (!result_) {
        c.placeholder = summary_->text();
        plot_->setContent(std::move(c));
        return;
    }
    const core::RunIn& r = *result_;
    plot_->setAxisLabels(QString::fromStdString(r.titles.displacement),
                         QString::fromStdString(r.titles.force));
    const int count = std::min(shown_->value(), static_cast<int>(r.cycles.size()));
    for (int n = 1; n <= count; ++n) {
        const auto [first, last] = r.cycleSamples(n);
        Series s;
        s.name = n == 1 ? QStringLiteral("cycle 1 from rest") : QStringLiteral("cycle %1").arg(n);
        s.x.assign(r.displacementMm.begin() + static_cast<std::ptrdiff_t>(first),
                   r.displacementMm.begin() + static_cast<std::ptrdiff_t>(last) + 1);
        s.y.assign(r.forceN.begin() + static_cast<std::ptrdiff_t>(first),
                   r.forceN.begin() + static_cast<std::ptrdiff_t>(last) + 1);
        s.color = cycleShade(n, count);
        s.widthPx = 1.6;
        s.parametric = true;
        c.series.push_back(std::move(s));
    }
    Series steady;
    steady.name = QStringLiteral("steady loop");
    steady.x = r.steady.displacementMm;
    steady.y = r.steady.forceN;
    steady.color = paletteColor(1);
    steady.line = LineStyle::Dashed;
    steady.widthPx = 2.2;
    steady.parametric = true;
    c.series.push_back(std::move(steady));
    plot_->setContent(std::move(c));
}

}  // namespace bushing::ui
