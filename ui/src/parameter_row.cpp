#include "bushing/ui/parameter_row.hpp"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <algorithm>
#include <cmath>

namespace bushing::ui {

namespace {

constexpr int kIconPx = 16;
// Slider positions: each moves the value by kPositionStep of itself; a pixel is at most
// kPositionsPerPixel of them (a little under ParameterRow::kMaxStepPerPixel, as the groove can
// be a few pixels shorter than the widget's width less the handle).
constexpr double kPositionStep = 0.0005;
constexpr int kPositionsPerPixel = 9;

QPixmap severityPixmap(core::Severity s, const QWidget* w) {
    const QStyle::StandardPixmap p =
        s == core::Severity::Error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning;
    return w->style()->standardIcon(p, nullptr, w).pixmap(kIconPx, kIconPx);
}

class EditorGuard : public QObject {
  protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        const auto* w = qobject_cast<QWidget*>(watched);
        if (!w) return false;
        if (event->type() == QEvent::Wheel && !w->hasFocus()) {
            event->ignore();  // not taken: it propagates to the scroll area
            return true;
        }
        if (event->type() == QEvent::ShortcutOverride) {
            const auto* key = static_cast<QKeyEvent*>(event);
            const auto mods = key->modifiers() & ~Qt::KeypadModifier;
            const bool redoKey =  // Ctrl+Y and Ctrl+Shift+Z redo on every platform
                (mods == Qt::ControlModifier && key->key() == Qt::Key_Y) ||
                (mods == (Qt::ControlModifier | Qt::ShiftModifier) && key->key() == Qt::Key_Z);
            if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo) || redoKey) {
                event->ignore();  // not overridden: the window's Undo / Redo shortcut fires
                return true;
            }
        }
        return false;
    }
};

}  // namespace

void guardEditor(QWidget* editor) {
    static EditorGuard guard;
    editor->setFocusPolicy(Qt::StrongFocus);
    editor->installEventFilter(&guard);
}

ParameterRow::ParameterRow(const InputSpec& spec, QGridLayout* grid, int row, QWidget* parent)
    : QObject(parent),
      spec_(spec),
      scale_(spec.sliderScale()),
      status_(new QLabel(parent)),
      label_(new QLabel(parent)),
      slider_(new QSlider(Qt::Horizontal, parent)),
      spin_(new QDoubleSpinBox(parent)),
      originTag_(new QLabel(parent)) {
    const QString key = QString::fromStdString(spec_.key);
    status_->setFixedSize(kIconPx, kIconPx);
    label_->setTextFormat(Qt::RichText);
    label_->setText(spec_.symbolHtml);
    label_->setBuddy(spin_);
    // Fixed label and spin-box widths line the sliders up across the panel's groups.
    label_->setFixedWidth(label_->fontMetrics().horizontalAdvance(QStringLiteral("Nbranch")) + 6);

    slider_->setObjectName(QStringLiteral("slider:") + key);
    slider_->setMinimumWidth(90);
    slider_->installEventFilter(this);
    value_ = spec_.logSlider ? std::sqrt(spec_.sliderMin * spec_.sliderMax)
                             : 0.5 * (spec_.sliderMin + spec_.sliderMax);
    recentre(value_);

    spin_->setObjectName(QStringLiteral("spin:") + key);
    spin_->setDecimals(spec_.decimals);
    spin_->setRange(spec_.editMin, spec_.editMax);
    spin_->setStepType(spec_.decimals == 0 ? QAbstractSpinBox::DefaultStepType
                                           : QAbstractSpinBox::AdaptiveDecimalStepType);
    spin_->setKeyboardTracking(false);
    spin_->setAlignment(Qt::AlignRight);
    spin_->setAccelerated(true);
    // Wide enough for a five-digit value with a rotational stiffness unit.
    spin_->setFixedWidth(
        spin_->fontMetrics().horizontalAdvance(QStringLiteral("00000.0 N\u00b7mm/deg")) + 34);
    slider_->setAccessibleName(spec_.symbolPlain);
    guardEditor(slider_);
    guardEditor(spin_);
    setUnit(spec_.unit);

    grid->addWidget(status_, row, 0);
    grid->addWidget(label_, row, 1);
    grid->addWidget(slider_, row, 2);
    grid->addWidget(spin_, row, 3);
    // the tag keeps its width when hidden, so the spin boxes line up across the groups
    originTag_->setObjectName(QStringLiteral("origin:") + key);
    QFont small = originTag_->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    originTag_->setFont(small);
    originTag_->setAlignment(Qt::AlignCenter);
    originTag_->setFixedWidth(QFontMetrics(small).horizontalAdvance(QStringLiteral("from data")) +
                              10);
    QSizePolicy tagPolicy = originTag_->sizePolicy();
    tagPolicy.setRetainSizeWhenHidden(true);
    originTag_->setSizePolicy(tagPolicy);
    originTag_->hide();
    grid->addWidget(originTag_, row, 4);

    connect(slider_, &QSlider::valueChanged, this, [this](int position) {
        emit edited(spec_.key, roundForDisplay(scale_.value(position), spec_.decimals));
    });
    connect(slider_, &QSlider::sliderReleased, this, [this] {
        emit editFinished();
        recentre(value_);
    });
    connect(spin_, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { emit edited(spec_.key, v); });
    connect(spin_, &QDoubleSpinBox::editingFinished, this, &ParameterRow::editFinished);
    updateToolTips();
}

void ParameterRow::setValue(double value) {
    value_ = value;
    if (!slider_->isSliderDown()) recentre(value);
    const QSignalBlocker blockSpin(spin_);
    if (spin_->value() != value) spin_->setValue(value);
}

int ParameterRow::sliderSpanPx() const {
    const int handle = slider_->style()->pixelMetric(QStyle::PM_SliderLength, nullptr, slider_);
    return std::max(20, slider_->width() - handle);
}

void ParameterRow::recentre(double value) {
    const double linearFloor = 0.01 * (spec_.sliderMax - spec_.sliderMin);
    scale_ = sliderScaleAround(value, spec_.logSlider, linearFloor,
                               kPositionsPerPixel * sliderSpanPx(), kPositionStep);
    const QSignalBlocker block(slider_);
    slider_->setRange(0, scale_.positions());
    slider_->setSingleStep(static_cast<int>(std::lround(kKeyStep / kPositionStep)));
    slider_->setPageStep(static_cast<int>(std::lround(kPageStep / kPositionStep)));
    slider_->setValue(scale_.position(value));
}

bool ParameterRow::eventFilter(QObject* watched, QEvent* event) {
    if (watched != slider_ || synthesizing_) return QObject::eventFilter(watched, event);
    switch (event->type()) {
        case QEvent::Resize:
            if (!slider_->isSliderDown()) recentre(value_);  // the span follows the width
            break;
        case QEvent::MouseButtonPress: {
            const auto* m = static_cast<QMouseEvent*>(event);
            lastMouseX_ = draggedX_ = m->position().x();
            break;
        }
        case QEvent::MouseMove: {
            const auto* m = static_cast<QMouseEvent*>(event);
            if (!slider_->isSliderDown()) break;
            // Shift: the pointer's moves count kFineDivisor times less from here on
            const double dx = m->position().x() - lastMouseX_;
            lastMouseX_ = m->position().x();
            draggedX_ += (m->modifiers() & Qt::ShiftModifier) ? dx / kFineDivisor : dx;
            if (std::abs(draggedX_ - lastMouseX_) < 1e-9) break;  // as the pointer is
            QMouseEvent moved(QEvent::MouseMove, QPointF(draggedX_, m->position().y()),
                              m->globalPosition() + QPointF(draggedX_ - lastMouseX_, 0.0),
                              m->button(), m->buttons(), m->modifiers());
            synthesizing_ = true;
            QCoreApplication::sendEvent(slider_, &moved);
            synthesizing_ = false;
            return true;
        }
        default:
            break;
    }
    return QObject::eventFilter(watched, event);
}

void ParameterRow::setShown(bool shown) {
    if (shown == shown_) return;
    shown_ = shown;
    // the origin tag keeps its size when hidden (the spin boxes line up), unless the whole
    // row is: a row not shown takes no space
    QSizePolicy tagPolicy = originTag_->sizePolicy();
    tagPolicy.setRetainSizeWhenHidden(shown);
    originTag_->setSizePolicy(tagPolicy);
    for (QWidget* w : {static_cast<QWidget*>(status_), static_cast<QWidget*>(label_),
                       static_cast<QWidget*>(slider_), static_cast<QWidget*>(spin_)})
        w->setVisible(shown);
    originTag_->setVisible(shown && origin_ != core::InputOrigin::Entered);
}

void ParameterRow::setUnit(const QString& unit) {
    if (unit == unit_ && !spin_->accessibleName().isEmpty()) return;
    unit_ = unit;
    const QSignalBlocker block(spin_);
    spin_->setSuffix(unit_.isEmpty() ? QString() : QStringLiteral(" ") + unit_);
    spin_->setAccessibleName(spec_.symbolPlain +
                             (unit_.isEmpty() ? QString() : QStringLiteral(" [%1]").arg(unit_)));
    updateToolTips();
}

void ParameterRow::setUsed(bool used, const QString& whyNot) {
    used_ = used;
    unusedBy_ = whyNot;
    for (QWidget* w : {static_cast<QWidget*>(label_), static_cast<QWidget*>(slider_),
                       static_cast<QWidget*>(spin_)})
        w->setEnabled(used);
    updateToolTips();
}

void ParameterRow::setIssue(std::optional<core::Severity> severity, const QString& message) {
    if (issue_ == severity && issueMessage_ == message) return;
    issue_ = severity;
    issueMessage_ = message;
    status_->setPixmap(severity ? severityPixmap(*severity, status_) : QPixmap());
    updateTint();
    updateToolTips();
}

void ParameterRow::updateTint() {
    // an issue's colour first, else an assumed value's
    QPalette p = QApplication::palette(spin_);
    if (issue_)
        p.setColor(QPalette::Base, *issue_ == core::Severity::Error ? QColor(255, 228, 228)
                                                                    : QColor(255, 244, 214));
    else if (origin_ == core::InputOrigin::Assumed)
        p.setColor(QPalette::Base, QColor(243, 236, 255));  // not a warning's amber
    spin_->setPalette(issue_ || origin_ == core::InputOrigin::Assumed ? p : QPalette());
}

void ParameterRow::setOrigin(core::InputOrigin origin, const QString& note) {
    if (origin == origin_ && note == originNote_) return;
    origin_ = origin;
    originNote_ = note;
    switch (origin) {
        case core::InputOrigin::Entered:
            originTag_->clear();
            break;
        case core::InputOrigin::ReadOffData:
            originTag_->setText(QStringLiteral("from data"));
            break;
        case core::InputOrigin::Fitted:
            originTag_->setText(QStringLiteral("fitted"));
            break;
        case core::InputOrigin::Assumed:
            originTag_->setText(QStringLiteral("assumed"));
            break;
    }
    const bool assumed = origin == core::InputOrigin::Assumed;
    originTag_->setStyleSheet(
        assumed ? QStringLiteral("color: #4b1f7a; background: #e6d8ff; border-radius: 3px;")
                : QStringLiteral("color: #666;"));
    originTag_->setVisible(origin != core::InputOrigin::Entered);
    updateTint();
    updateToolTips();
}

void ParameterRow::focusEditor() {
    spin_->setFocus(Qt::OtherFocusReason);
    spin_->selectAll();
}

void ParameterRow::updateToolTips() {
    QString tip =
        QStringLiteral("<b>%1</b>: %2<br><span style='color:#666'>design file: %3</span>")
            .arg(spec_.symbolHtml, panelNotation(spec_.description.toStdString()).toHtmlEscaped(),
                 QString::fromStdString(spec_.key));
    if (!unit_.isEmpty()) tip += QStringLiteral("<br>Unit: %1").arg(unit_.toHtmlEscaped());
    if (!used_ && !unusedBy_.isEmpty())
        tip += QStringLiteral("<br><i>%1</i>").arg(unusedBy_.toHtmlEscaped());
    if (issue_) tip += QStringLiteral("<hr>%1").arg(issueMessage_.toHtmlEscaped());
    switch (origin_) {
        case core::InputOrigin::Entered:
            break;
        case core::InputOrigin::ReadOffData:
            tip += QStringLiteral("<hr>Read off the measured data by the fit's start design.");
            break;
        case core::InputOrigin::Fitted:
            tip += QStringLiteral("<hr>Fitted to the measured data");
            tip += originNote_.isEmpty()
                       ? QStringLiteral(".")
                       : QStringLiteral(" (%1).").arg(originNote_.toHtmlEscaped());
            break;
        case core::InputOrigin::Assumed:
            tip += QStringLiteral("<hr><b>Assumed</b>: the measured data do not inform it");
            tip += originNote_.isEmpty()
                       ? QStringLiteral(".")
                       : QStringLiteral(" (%1).").arg(
                             panelNotation(originNote_.toStdString()).toHtmlEscaped());
            tip += QStringLiteral(" Enter a value to replace it.");
            break;
    }
    for (QWidget* w : {static_cast<QWidget*>(label_), static_cast<QWidget*>(slider_),
                       static_cast<QWidget*>(spin_), static_cast<QWidget*>(status_),
                       static_cast<QWidget*>(originTag_)})
        w->setToolTip(tip);
}

}  // namespace bushing::ui
