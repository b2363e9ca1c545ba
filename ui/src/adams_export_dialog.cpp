#include "bushing/ui/adams_export_dialog.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/desktop_habits.hpp"

namespace bushing::ui {

namespace {

QSpinBox* idSpin(int value, const QString& tip) {
    auto* s = new QSpinBox;
    s->setRange(1, 99999999);
    s->setValue(value);
    s->setToolTip(tip);
    return s;
}

}  // namespace

AdamsExportDialog::AdamsExportDialog(DesignPresenter* presenter, Format format, QWidget* parent)
    : QDialog(parent),
      presenter_(presenter),
      format_(format),
      timestamp_(QDateTime::currentDateTimeUtc().toString(Qt::ISODate)),
      preview_(new QPlainTextEdit),
      status_(new QLabel),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel)) {
    const bool field = format == Format::Field;
    setWindowTitle(field ? QStringLiteral("Export Adams FIELD statements")
                         : QStringLiteral("Export Adams/Car bushing file"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    if (field) {
        const core::FieldExportOptions d;
        fieldId_ = idSpin(
            d.fieldId,
            QStringLiteral(
                "FIELD id of the first modelled direction; the next directions count up from it."));
        iMarker_ = idSpin(d.iMarker, QStringLiteral("Marker I: the force acts at I, on the "
                                                    "part the bushing's inner sleeve is on."));
        jMarker_ =
            idSpin(d.jMarker,
                   QStringLiteral("Marker J: displacements are of I relative to J, in J's axes."));
        library_ = new QLineEdit(QString::fromStdString(d.library));
        library_->setToolTip(
            QStringLiteral("User library holding the FIESUB routine "
                           "(ROUTINE = library::routine)."));
        routine_ = new QLineEdit(QString::fromStdString(d.routine));
        routine_->setToolTip(QStringLiteral("Name of the FIESUB entry in the library."));
        units_ = new QComboBox;
        units_->addItem(QStringLiteral("mm-N-s"), static_cast<int>(core::UnitSystem::MmNS));
        units_->addItem(QStringLiteral("m-N-s"), static_cast<int>(core::UnitSystem::MNS));
        units_->setToolTip(QStringLiteral(
            "Units of the model the FIELD goes into; m-N-s converts lengths and stiffnesses."));
        form->addRow(QStringLiteral("FIELD id"), fieldId_);
        form->addRow(QStringLiteral("I marker id"), iMarker_);
        form->addRow(QStringLiteral("J marker id"), jMarker_);
        form->addRow(QStringLiteral("Library"), library_);
        form->addRow(QStringLiteral("Routine"), routine_);
        form->addRow(QStringLiteral("Units"), units_);
        for (QSpinBox* s : {fieldId_, iMarker_, jMarker_})
            connect(s, &QSpinBox::valueChanged, this, &AdamsExportDialog::refresh);
        for (QLineEdit* e : {library_, routine_})
            connect(e, &QLineEdit::textChanged, this, &AdamsExportDialog::refresh);
        connect(units_, &QComboBox::currentIndexChanged, this, &AdamsExportDialog::refresh);
    } else {
        travel_ = new QDoubleSpinBox;
        travel_->setRange(0.0, 1000.0);
        travel_->setDecimals(2);
        travel_->setSpecialValueText(QStringLiteral("auto"));
        travel_->setToolTip(QStringLiteral(
            "Curve range \u00b1travel [mm]; auto: the static-curve plot's range (past "
            "1.5 \u00d7 x2, 2 \u00d7 x0 and the Kmax cap, rounded up)."));
        points_ = new QSpinBox;
        points_->setRange(3, 1001);
        points_->setSingleStep(2);
        points_->setValue(core::BusExportOptions{}.points);
        points_->setToolTip(
            QStringLiteral("Points per force-deflection curve (odd, so 0 is one)."));
        form->addRow(QStringLiteral("Travel [mm]"), travel_);
        form->addRow(QStringLiteral("Curve points"), points_);
        connect(travel_, &QDoubleSpinBox::valueChanged, this, &AdamsExportDialog::refresh);
        connect(points_, &QSpinBox::valueChanged, this, &AdamsExportDialog::refresh);
    }
    layout->addLayout(form);
    preview_->setObjectName(QStringLiteral("export:preview"));
    preview_->setReadOnly(true);
    preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
    preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    const int columns = preview_->fontMetrics().horizontalAdvance(QString(84, QLatin1Char('0')));
    preview_->setMinimumSize(columns, 22 * preview_->fontMetrics().lineSpacing());
    layout->addWidget(new QLabel(QStringLiteral("Preview (exactly what is written):")));
    layout->addWidget(preview_, 1);
    status_->setWordWrap(true);
    status_->setStyleSheet(QStringLiteral("color: #b00020;"));
    layout->addWidget(status_);
    layout->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &AdamsExportDialog::saveDialog);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(&watcher_, &QFutureWatcher<DesignPresenter::ExportText>::finished, this,
            &AdamsExportDialog::showResult);
    refresh();
}

core::FieldExportOptions AdamsExportDialog::fieldOptions() const {
    core::FieldExportOptions o;
    o.timestamp = timestamp_.toStdString();
    if (format_ != Format::Field) return o;
    o.fieldId = fieldId_->value();
    o.iMarker = iMarker_->value();
    o.jMarker = jMarker_->value();
    o.library = library_->text().trimmed().toStdString();
    o.routine = routine_->text().trimmed().toStdString();
    o.units = static_cast<core::UnitSystem>(units_->currentData().toInt());
    return o;
}

core::BusExportOptions AdamsExportDialog::busOptions() const {
    core::BusExportOptions o;
    o.timestamp = timestamp_.toStdString();
    if (format_ != Format::Bus) return o;
    o.travelMm = travel_->value();
    o.points = points_->value();
    return o;
}

QString AdamsExportDialog::previewText() const {
    return error_.isEmpty() && previewReady() ? preview_->toPlainText() : QString();
}

void AdamsExportDialog::refresh() {
    buttons_->button(QDialogButtonBox::Save)->setEnabled(false);
    if (running_) {
        stale_ = true;
        return;
    }
    stale_ = false;
    running_ = true;
    watcher_.setFuture(QtConcurrent::run(format_ == Format::Field
                                             ? presenter_->adamsFieldJob(fieldOptions())
                                             : presenter_->adamsBusJob(busOptions())));
}

void AdamsExportDialog::showResult() {
    running_ = false;
    if (stale_) {  // the options changed meanwhile: that result is not what Save would write
        refresh();
        return;
    }
    const DesignPresenter::ExportText r = watcher_.result();
    error_ = r.error;
    preview_->setPlainText(error_.isEmpty() ? r.text : QString());
    status_->setText(error_.isEmpty() ? QString()
                                      : QStringLiteral("Cannot export: %1").arg(error_));
    status_->setVisible(!error_.isEmpty());
    buttons_->button(QDialogButtonBox::Save)->setEnabled(error_.isEmpty());
}

bool AdamsExportDialog::saveTo(const QString& path, QString* error) const {
    if (!previewReady()) {
        if (error) *error = QStringLiteral("the preview is still being computed");
        return false;
    }
    if (!error_.isEmpty()) {
        if (error) *error = error_;
        return false;
    }
    return DesignPresenter::writeTextFile(path, preview_->toPlainText(), error);
}

void AdamsExportDialog::saveDialog() {
    const bool field = format_ == Format::Field;
    const QString suffix = field ? QStringLiteral(".adm") : QStringLiteral(".bus");
    const QString start = suggestedSavePath(presenter_->filePath(),
                                            fileStemFromName(presenter_->design().name), suffix);
    QString path = QFileDialog::getSaveFileName(
        this, windowTitle(), start,
        field ? QStringLiteral("Adams dataset fragments (*.adm);;All files (*)")
              : QStringLiteral("Adams/Car bushing files (*.bus);;All files (*)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += suffix;
    QString error;
    if (!saveTo(path, &error)) {
        QMessageBox::critical(this, QStringLiteral("Export failed"), error);
        return;
    }
    savedPath_ = path;
    accept();
}

}  // namespace bushing::ui
