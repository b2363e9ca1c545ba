#include "bushing/ui/plot_options_bar.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <cmath>

#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/desktop_habits.hpp"
#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/loop_plot.hpp"
#include "bushing/ui/parameter_row.hpp"

namespace bushing::ui {

namespace {
constexpr int kMaxAmplitudes = 8;
const QString kAmplitudeTip = QStringLiteral(
    "Amplitudes of the plotted loops and frequency sweeps, separated by commas "
    "(1 to 8 positive values); Enter applies. With measured tests shown, the tests' own "
    "until you enter yours.");
}  // namespace

std::optional<std::vector<double>> parseAmplitudeList(const QString& text) {
    const QStringList parts =
        text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
    if (parts.isEmpty() || parts.size() > kMaxAmplitudes) return std::nullopt;
    std::vector<double> out;
    for (const QString& p : parts) {
        bool ok = false;
        const double v = p.toDouble(&ok);
        if (!ok || !std::isfinite(v) || !(v > 0.0)) return std::nullopt;
        out.push_back(v);
    }
    return out;
}

QString formatAmplitudeList(const std::vector<double>& amplitudesMm) {
    QStringList parts;
    for (double a : amplitudesMm) parts << QString::number(a, 'g', 6);
    return parts.join(QStringLiteral(", "));
}

PlotOptionsBar::PlotOptionsBar(DesignPresenter* presenter, QWidget* parent)
    : QWidget(parent),
      presenter_(presenter),
      amplitudes_(new QLineEdit),
      frequency_(new SignificantSpinBox),
      compare_(new QComboBox),
      amplitudeLabel_(new QLabel) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(2, 0, 2, 0);

    auto* fLabel = new QLabel(QStringLiteral("Loops at f [Hz]:"));
    frequency_->setObjectName(QStringLiteral("plotOptions:frequency"));
    frequency_->setRange(0.0, 1000.0);  // 4 significant digits: 0.012 Hz as 15 Hz
    frequency_->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("0.00000")) + 34);
    frequency_->setSpecialValueText(QStringLiteral("f_cal"));
    frequency_->setKeyboardTracking(false);
    frequency_->setToolTip(QStringLiteral(
        "Frequency of the plotted hysteresis loops; with measured loop tests shown, the first "
        "test's until you choose one; at the lowest value the loops follow the direction's own "
        "frequency: f_cal (rubber), the loss-angle frequency (linear), the loss-angle peak "
        "(hydro)."));
    fLabel->setBuddy(frequency_);

    auto* aLabel = amplitudeLabel_;
    amplitudes_->setObjectName(QStringLiteral("plotOptions:amplitudes"));
    amplitudes_->setToolTip(kAmplitudeTip);
    amplitudes_->setMinimumWidth(
        fontMetrics().horizontalAdvance(QStringLiteral("0.2, 0.5, 1, 1.5, 2.0")));
    aLabel->setBuddy(amplitudes_);

    auto* cLabel = new QLabel(QStringLiteral("Compare with:"));
    compare_->setObjectName(QStringLiteral("plotOptions:compare"));
    compare_->addItem(QStringLiteral("none"));
    for (core::Routine r : core::allRoutines())
        compare_->addItem(routineLabel(r), static_cast<int>(r));
    compare_->setToolTip(QStringLiteral(
        "Draws a second routine's curves dashed on the same plots, calibrated from the same "
        "inputs (e.g. qs-phase against exact)."));
    cLabel->setBuddy(compare_);

    row->addWidget(fLabel);
    row->addWidget(frequency_);
    row->addSpacing(12);
    row->addWidget(aLabel);
    row->addWidget(amplitudes_, 1);
    row->addSpacing(12);
    row->addWidget(cLabel);
    row->addWidget(compare_);
    row->addStretch(1);

    guardEditor(frequency_);
    guardEditor(compare_);
    connect(amplitudes_, &QLineEdit::editingFinished, this, &PlotOptionsBar::applyAmplitudes);
    connect(frequency_, &QDoubleSpinBox::valueChanged, this, [this](double f) {
        PlotOptions o = presenter_->plotOptions();
        if (o.loopFrequencyHz == f) return;
        o.loopFrequencyHz = f;
        presenter_->setPlotOptions(std::move(o));
    });
    connect(compare_, &QComboBox::currentIndexChanged, this, [this](int index) {
        PlotOptions o = presenter_->plotOptions();
        const QVariant routine = compare_->itemData(index);
        o.compareRoutine =
            routine.isValid()
                ? std::optional<core::Routine>(static_cast<core::Routine>(routine.toInt()))
                : std::nullopt;
        if (o.compareRoutine == presenter_->plotOptions().compareRoutine) return;
        presenter_->setPlotOptions(std::move(o));
    });
    connect(presenter_, &DesignPresenter::plotOptionsChanged, this, &PlotOptionsBar::showOptions);
    connect(presenter_, &DesignPresenter::designChanged, this, &PlotOptionsBar::showDirection);
    showOptions();
    showDirection();
}

QString PlotOptionsBar::amplitudeLabelText() const {
    return amplitudeLabel_->text();
}

void PlotOptionsBar::showDirection() {
    const AxisTitles titles = axisTitles(presenter_->direction());
    amplitudeLabel_->setText(QStringLiteral("Amplitudes %1 [%2]:")
                                 .arg(QString::fromStdString(titles.amplitudeSymbol),
                                      QString::fromStdString(titles.displacementUnit)));
    // The default loop frequency is the direction's own (f_cal, the loss-angle frequency,
    // the loss-angle peak); compare routines exist for rubber directions only.
    const core::BushingType type = presenter_->rubber().type;
    frequency_->setSpecialValueText(type == core::BushingType::Rubber   ? QStringLiteral("f_cal")
                                    : type == core::BushingType::Linear ? QStringLiteral("f_\u03b4")
                                                                        : QStringLiteral("f_peak"));
    compare_->setEnabled(type == core::BushingType::Rubber);
    compare_->setToolTip(type == core::BushingType::Rubber
                             ? QStringLiteral("Draws a second routine's curves dashed on the same "
                                              "plots, calibrated from the same inputs (e.g. "
                                              "qs-phase against exact).")
                             : QStringLiteral("Routines are compared on rubber directions only."));
}

void PlotOptionsBar::applyAmplitudes() {
    const std::optional<std::vector<double>> list = parseAmplitudeList(amplitudes_->text());
    if (!list) {
        amplitudes_->setStyleSheet(QStringLiteral("QLineEdit { border: 2px solid #b00020; }"));
        amplitudes_->setToolTip(
            QStringLiteral(
                "Not a list of 1 to 8 positive amplitudes in %2 (e.g. 0.2, 0.5, 1, 1.5); the "
                "plots keep %1 %2.")
                .arg(formatAmplitudeList(presenter_->plotOptions().amplitudesMm),
                     QString::fromStdString(axisTitles(presenter_->direction()).displacementUnit)));
        return;
    }
    amplitudes_->setStyleSheet(QString());
    amplitudes_->setToolTip(kAmplitudeTip);
    PlotOptions o = presenter_->plotOptions();
    if (o.amplitudesMm == *list) return;
    o.amplitudesMm = *list;
    presenter_->setPlotOptions(std::move(o));
}

void PlotOptionsBar::showOptions() {
    const PlotOptions& o = presenter_->plotOptions();
    const QSignalBlocker b1(frequency_);
    const QSignalBlocker b2(compare_);
    frequency_->setValue(std::max(0.0, o.loopFrequencyHz));
    compare_->setCurrentIndex(
        o.compareRoutine ? std::max(0, compare_->findData(static_cast<int>(*o.compareRoutine)))
                         : 0);
    if (parseAmplitudeList(amplitudes_->text()) != o.amplitudesMm) {
        amplitudes_->setText(formatAmplitudeList(o.amplitudesMm));
        amplitudes_->setStyleSheet(QString());
    }
}

}  // namespace bushing::ui
