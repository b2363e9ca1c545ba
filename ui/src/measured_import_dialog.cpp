#include "bushing/ui/measured_import_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFontDatabase>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/support/atomic_file.hpp"

#include "bushing/ui/desktop_habits.hpp"

namespace bushing::ui {

namespace {

constexpr std::size_t kPreviewRows = 30;

}  // namespace

QString columnRoleLabel(ColumnRole r) {
    switch (r) {
        case ColumnRole::Time:
            return QStringLiteral("Time");
        case ColumnRole::Displacement:
            return QStringLiteral("Displacement");
        case ColumnRole::Force:
            return QStringLiteral("Force");
        case ColumnRole::Frequency:
            return QStringLiteral("Frequency");
        case ColumnRole::Amplitude:
            return QStringLiteral("Amplitude");
        case ColumnRole::Stiffness:
            return QStringLiteral("Stiffness |K*|");
        case ColumnRole::LossAngle:
            return QStringLiteral("Loss angle");
        case ColumnRole::Test:
            return QStringLiteral("Test id");
    }
    return {};
}

QStringList roleUnits(ColumnRole r) {
    QStringList out;
    for (std::string_view u : core::columnRoleUnits(r))
        out << QString::fromUtf8(u.data(), static_cast<qsizetype>(u.size()));
    return out;
}

bool MeasuredImportModel::load(const QString& path) {
    path_ = path;
    text_.clear();
    preview_ = {};
    data_.reset();
    try {
        text_ = core::readTextFile(path.toStdString(), core::ImportOptions{}.maxBytes);
    } catch (const std::exception& e) {
        error_ = QString::fromStdString(e.what());
        return false;
    }
    run();
    return true;
}

void MeasuredImportModel::setMapping(const core::ColumnMapping& m) {
    mapping_ = m;
    run();
}

void MeasuredImportModel::setColumn(ColumnRole role, const std::string& header) {
    mapping_[role] = header;
    run();
}

void MeasuredImportModel::setUnit(ColumnRole role, const std::string& unit) {
    if (std::string* f = units_[role]) *f = unit;
    run();
}

void MeasuredImportModel::setHeaderLine(int line) {
    headerLine_ = std::max(0, line);
    run();
}

void MeasuredImportModel::run() {
    data_.reset();
    error_.clear();
    if (path_.isEmpty()) return;
    core::ImportOptions o;
    o.mapping = mapping_;
    o.units = units_;
    o.headerLine = headerLine_;
    preview_ = core::previewMeasured(text_, kPreviewRows, o);
    try {
        data_ = std::make_shared<const core::MeasuredData>(
            core::importMeasured(text_, path_.toStdString(), o));
    } catch (const std::exception& e) {
        error_ = QString::fromStdString(e.what());
    }
}

std::string MeasuredImportModel::detectedColumn(ColumnRole role) const {
    if (!data_) return {};
    for (const core::DetectedColumn& c : data_->columns)
        if (c.role == core::columnRoleKey(role)) return c.header;
    return {};
}

namespace {
// Whether the data reads in a rotational direction's units: the file's own kind of test, or
// the direction's when its columns do not say.
bool readsRotational(const core::MeasuredData& d, core::Direction direction) {
    return d.motion == core::MeasuredMotion::Unstated
               ? core::isRotational(direction)
               : d.motion == core::MeasuredMotion::Rotational;
}
}  // namespace

QString MeasuredImportModel::detectedUnit(ColumnRole role, core::Direction direction) const {
    if (!data_) return {};
    const QStringList units = roleUnits(role);  // the core unit first
    const core::DirectionUnits u =
        core::directionUnitsFor(readsRotational(*data_, direction), core::UnitText::Unicode);
    QString coreUnit = units.isEmpty() ? QString() : units.front();
    if (role == ColumnRole::Displacement || role == ColumnRole::Amplitude)
        coreUnit = QString::fromStdString(u.displacement);
    else if (role == ColumnRole::Force)
        coreUnit = QString::fromStdString(u.force);
    else if (role == ColumnRole::Stiffness)
        coreUnit = QString::fromStdString(u.stiffness);
    for (const core::DetectedColumn& c : data_->columns) {
        if (c.role != core::columnRoleKey(role)) continue;
        if (role == ColumnRole::Test) return QStringLiteral("text");
        const QString unit = c.unit.empty() ? coreUnit + QStringLiteral(" (default)")
                                            : QString::fromStdString(c.unit);
        if (c.scale == 1.0) return unit;
        return QStringLiteral("%1 \u2192 \u00d7%2 %3")
            .arg(unit, QString::number(c.scale, 'g', 6), coreUnit);
    }
    return QStringLiteral("\u2014");
}

QString MeasuredImportModel::detectionText(core::Direction direction) const {
    if (!data_) return error_;
    QStringList lines;
    const bool rotational = readsRotational(*data_, direction);
    const core::AxisTitles titles = core::axisTitles(rotational);
    const QString delim = data_->delimiter == '\t'
                              ? QStringLiteral("tab")
                              : QStringLiteral("'%1'").arg(QLatin1Char(data_->delimiter));
    lines << QStringLiteral("Delimiter %1%2")
                 .arg(delim, data_->decimalComma ? QStringLiteral(", decimal comma") : QString());
    if (data_->motion != core::MeasuredMotion::Unstated)
        lines << QStringLiteral("%1 (column '%2')")
                     .arg(rotational ? QStringLiteral("Rotational test: deg, N\u00b7mm")
                                     : QStringLiteral("Translational test: mm, N"),
                          QString::fromStdString(data_->motionColumn));
    if (const std::string why = core::measuredMotionMismatch(*data_, direction); !why.empty())
        lines << QStringLiteral("Not compared with direction %1: %2")
                     .arg(QString::fromUtf8(core::directionName(direction)),
                          QString::fromStdString(why));
    if (data_->kind == core::MeasuredData::Kind::Table) {
        lines << QStringLiteral("Stiffness table: %1 points").arg(data_->table.size());
        return lines.join(QLatin1Char('\n'));
    }
    lines << QStringLiteral("%1 test%2 (time series)")
                 .arg(data_->loops.size())
                 .arg(data_->loops.size() == 1 ? "" : "s");
    if (const std::string merged = core::mergedRowsNote(*data_); !merged.empty())
        lines << QString::fromStdString(merged);
    for (const core::MeasuredLoop& l : data_->loops) {
        QString name = QString::fromStdString(l.name);
        const qsizetype open = name.lastIndexOf(QLatin1Char('['));
        if (open >= 0)
            name = name.mid(open);
        else
            name = QFileInfo(name).fileName();
        lines << QStringLiteral(
                     "%1: %2, f = %3 Hz, %4 = %5 %6, %7 steady cycle%8 used, %9 run-in skipped")
                     .arg(name,
                          l.shape == core::LoopShape::Sine
                              ? QStringLiteral("sine")
                              : QStringLiteral("constant speed (triangle)"),
                          QString::number(l.frequencyHz, 'g', 4),
                          QString::fromStdString(titles.amplitudeSymbol),
                          QString::number(l.amplitudeMm, 'g', 4),
                          QString::fromStdString(titles.displacementUnit))
                     .arg(l.totalCycles - l.skippedCycles)
                     .arg(l.totalCycles - l.skippedCycles == 1 ? "" : "s")
                     .arg(l.skippedCycles);
    }
    return lines.join(QLatin1Char('\n'));
}

void MeasuredImportDialog::setDirection(core::Direction direction) {
    if (direction == direction_) return;
    direction_ = direction;
    refresh();
}

MeasuredImportDialog::MeasuredImportDialog(QWidget* parent, core::Direction direction)
    : QDialog(parent),
      direction_(direction),
      preview_(new QTableWidget),
      headerLine_(new QSpinBox),
      headerNote_(new QLabel),
      preamble_(new QPlainTextEdit),
      detection_(new QPlainTextEdit),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setWindowTitle(QStringLiteral("Import Measured Data"));
    auto* layout = new QVBoxLayout(this);

    auto* previewBox = new QGroupBox(QStringLiteral("First rows of the file"));
    auto* previewLayout = new QVBoxLayout(previewBox);
    preview_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    preview_->verticalHeader()->setDefaultSectionSize(fontMetrics().lineSpacing() + 4);
    preview_->horizontalHeader()->setStretchLastSection(true);
    previewLayout->addWidget(preview_);
    // the header line: found as the first row naming the roles, or picked
    auto* headerRow = new QHBoxLayout;
    headerLine_->setObjectName(QStringLiteral("headerLine"));
    headerLine_->setRange(0, 1000000);
    headerLine_->setSpecialValueText(QStringLiteral("automatic"));
    headerLine_->setPrefix(QStringLiteral("line "));
    headerLine_->setToolTip(
        QStringLiteral("The line of the file that holds the column names; the lines above it "
                       "are skipped"));
    headerNote_->setObjectName(QStringLiteral("headerNote"));
    headerNote_->setWordWrap(true);
    headerRow->addWidget(new QLabel(QStringLiteral("Header row:")));
    headerRow->addWidget(headerLine_);
    headerRow->addWidget(headerNote_, 1);
    previewLayout->addLayout(headerRow);
    connect(headerLine_, &QSpinBox::valueChanged, this, [this](int line) {
        if (filling_) return;
        model_.setHeaderLine(line);
        refresh();
    });
    preamble_->setObjectName(QStringLiteral("preamble"));
    preamble_->setReadOnly(true);
    preamble_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    preamble_->setMaximumHeight(6 * fontMetrics().lineSpacing());
    preamble_->setPlaceholderText(QStringLiteral("(no lines before the header)"));
    preamble_->setLineWrapMode(QPlainTextEdit::NoWrap);
    previewLayout->addWidget(new QLabel(QStringLiteral("Skipped before the header:")));
    previewLayout->addWidget(preamble_);

    auto* mappingBox = new QGroupBox(QStringLiteral("Columns (automatic: found by name)"));
    auto* form = new QGridLayout(mappingBox);
    form->setColumnStretch(3, 1);
    for (int i = 0; i < static_cast<int>(kColumnRoleCount); ++i) {
        const ColumnRole role = core::kColumnRoles[static_cast<std::size_t>(i)];
        auto* combo = new QComboBox;
        combo->setObjectName(QStringLiteral("role:%1").arg(
            QString::fromStdString(std::string(core::columnRoleKey(role)))));
        combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        combo->setMinimumContentsLength(16);
        auto* unitCombo = new QComboBox;
        unitCombo->setObjectName(QStringLiteral("unit:%1").arg(
            QString::fromStdString(std::string(core::columnRoleKey(role)))));
        unitCombo->setToolTip(
            QStringLiteral("Read the column in this unit instead of the header's"));
        unitCombo->addItem(QStringLiteral("unit as in header"));
        unitCombo->addItems(roleUnits(role));
        unitCombo->setEnabled(role != ColumnRole::Test);  // ids are text
        unitCombos_[static_cast<std::size_t>(i)] = unitCombo;
        connect(unitCombo, &QComboBox::currentIndexChanged, this,
                [this, role, unitCombo](int index) {
                    if (filling_) return;
                    model_.setUnit(
                        role, index <= 0 ? std::string() : unitCombo->currentText().toStdString());
                    refresh();
                });
        auto* unit = new QLabel;
        unit->setMinimumWidth(
            fontMetrics().horizontalAdvance(QStringLiteral("m \u2192 \u00d71000 mm (default)")));
        form->addWidget(new QLabel(columnRoleLabel(role) + QLatin1Char(':')), i, 0);
        form->addWidget(combo, i, 1);
        form->addWidget(unitCombo, i, 2);
        form->addWidget(unit, i, 3);
        combos_[static_cast<std::size_t>(i)] = combo;
        units_[static_cast<std::size_t>(i)] = unit;
        connect(combo, &QComboBox::currentIndexChanged, this, [this, role, combo](int index) {
            if (filling_) return;
            model_.setColumn(role, index <= 0 ? std::string() : combo->currentText().toStdString());
            refresh();
        });
    }

    auto* detectBox = new QGroupBox(QStringLiteral("Detected"));
    auto* detectLayout = new QVBoxLayout(detectBox);
    detection_->setReadOnly(true);
    detection_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    detectLayout->addWidget(detection_);

    auto* bottom = new QHBoxLayout;
    bottom->addWidget(mappingBox);
    bottom->addWidget(detectBox, 1);
    layout->addWidget(previewBox, 1);
    layout->addLayout(bottom);
    layout->addWidget(buttons_);
    buttons_->button(QDialogButtonBox::Ok)->setText(QStringLiteral("Import"));
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    resizeToFit(this, QSize(1020, 660));
}

bool MeasuredImportDialog::load(const QString& path) {
    const bool read = model_.load(path);
    setWindowTitle(
        QStringLiteral("Import Measured Data \u2014 %1").arg(QFileInfo(path).fileName()));
    shownHeaderLine_ = -1;
    refresh();
    return read;
}

void MeasuredImportDialog::fillPreview() {
    const core::CsvPreview& p = model_.preview();
    QStringList skipped;
    for (std::size_t k = 0; k < p.preamble.size(); ++k)
        skipped << QStringLiteral("%1: %2")
                       .arg(p.preambleLines[k])
                       .arg(QString::fromStdString(p.preamble[k]));
    preamble_->setPlainText(skipped.join(QLatin1Char('\n')));
    if (!p.problem.empty())
        headerNote_->setText(QString::fromStdString(p.problem));
    else if (p.headerLine == 0)
        headerNote_->setText(QStringLiteral("the file holds no rows"));
    else if (!p.headerFound)
        headerNote_->setText(
            QStringLiteral("No row names the columns (time, displacement, force or frequency, "
                           "stiffness, loss angle): pick the header line and map the columns "
                           "below. Line %1 is shown as the header.")
                .arg(p.headerLine));
    else
        headerNote_->setText(model_.headerLine() > 0
                                 ? QStringLiteral("as chosen")
                                 : QStringLiteral("found at line %1").arg(p.headerLine));
    headerNote_->setStyleSheet(p.headerFound ? QString() : QStringLiteral("color: #b00020"));
    std::size_t columns = p.header.size();
    for (const auto& r : p.rows) columns = std::max(columns, r.size());
    preview_->clear();
    preview_->setColumnCount(static_cast<int>(columns));
    preview_->setRowCount(static_cast<int>(p.rows.size()));
    QStringList headers;
    for (std::size_t c = 0; c < columns; ++c)
        headers << (c < p.header.size() ? QString::fromStdString(p.header[c])
                                        : QStringLiteral("(extra)"));
    preview_->setHorizontalHeaderLabels(headers);
    QStringList lines;
    for (std::size_t r = 0; r < p.rows.size(); ++r) {
        lines << QStringLiteral("line %1").arg(p.lines[r]);
        for (std::size_t c = 0; c < p.rows[r].size(); ++c)
            preview_->setItem(static_cast<int>(r), static_cast<int>(c),
                              new QTableWidgetItem(QString::fromStdString(p.rows[r][c])));
    }
    preview_->setVerticalHeaderLabels(lines);
    preview_->resizeColumnsToContents();
}

void MeasuredImportDialog::fillCombos() {
    filling_ = true;
    for (int i = 0; i < static_cast<int>(kColumnRoleCount); ++i) {
        QComboBox* combo = combos_[static_cast<std::size_t>(i)];
        combo->clear();
        combo->addItem(QStringLiteral("(automatic)"));
        for (const std::string& h : model_.preview().header)
            combo->addItem(QString::fromStdString(h));
        const std::string& chosen =
            model_.mapping()[core::kColumnRoles[static_cast<std::size_t>(i)]];
        combo->setCurrentIndex(
            chosen.empty() ? 0 : std::max(0, combo->findText(QString::fromStdString(chosen))));
    }
    filling_ = false;
}

void MeasuredImportDialog::refresh() {
    // the header moved (a header line chosen, or a mapping that names another row): the
    // preview and the column lists follow it
    if (model_.preview().headerLine != shownHeaderLine_ ||
        model_.preview().header != shownHeader_) {
        shownHeaderLine_ = model_.preview().headerLine;
        shownHeader_ = model_.preview().header;
        fillPreview();
        fillCombos();
    }
    filling_ = true;
    headerLine_->setValue(model_.headerLine());
    filling_ = false;
    for (int i = 0; i < static_cast<int>(kColumnRoleCount); ++i) {
        const ColumnRole role = core::kColumnRoles[static_cast<std::size_t>(i)];
        const std::string used = model_.detectedColumn(role);
        QLabel* unit = units_[static_cast<std::size_t>(i)];
        const bool automatic = combos_[static_cast<std::size_t>(i)]->currentIndex() <= 0;
        if (!model_.ok())
            unit->setText(QString());
        else if (used.empty())
            unit->setText(QStringLiteral("not used"));
        else
            unit->setText(
                (automatic ? QStringLiteral("\u201c%1\u201d, ").arg(QString::fromStdString(used))
                           : QString()) +
                model_.detectedUnit(role, direction_));
        unit->setStyleSheet(used.empty() ? QStringLiteral("color: gray") : QString());
    }
    // the roles' columns highlighted in the preview
    for (int c = 0; c < preview_->columnCount(); ++c) {
        QTableWidgetItem* header = preview_->horizontalHeaderItem(c);
        if (!header) continue;
        QString role;
        if (model_.ok() && static_cast<std::size_t>(c) < model_.data()->columns.size())
            role = QString::fromStdString(model_.data()->columns[static_cast<std::size_t>(c)].role);
        const QString text =
            c < static_cast<int>(model_.preview().header.size())
                ? QString::fromStdString(model_.preview().header[static_cast<std::size_t>(c)])
                : QStringLiteral("(extra)");
        header->setText(role.isEmpty() ? text : QStringLiteral("%1\n\u2192 %2").arg(text, role));
    }
    detection_->setPlainText(model_.detectionText(direction_));
    detection_->setStyleSheet(model_.ok() ? QString() : QStringLiteral("color: #b00020"));
    // a file of the other kind of test than the direction is not imported into it (the
    // detection says why)
    buttons_->button(QDialogButtonBox::Ok)
        ->setEnabled(model_.ok() &&
                     core::measuredMotionMismatch(*model_.data(), direction_).empty());
}

}  // namespace bushing::ui
