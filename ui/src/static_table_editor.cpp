#include "bushing/ui/static_table_editor.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

namespace bushing::ui {

namespace {
QString cellText(double v) {
    return QString::number(v, 'g', 7);
}
}  // namespace

double parseTableNumber(const QString& text) {
    QString t = text.trimmed();
    t.replace(QLatin1Char(','), QLatin1Char('.'));
    bool ok = false;
    const double v = t.toDouble(&ok);
    return ok && std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
}

StaticTableEditor::StaticTableEditor(QWidget* parent)
    : QWidget(parent),
      table_(new QTableWidget(0, 2, this)),
      add_(new QPushButton(QStringLiteral("Add row"), this)),
      remove_(new QPushButton(QStringLiteral("Remove row"), this)),
      title_(new QLabel(QStringLiteral("<b>Static curve table</b>"), this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    layout->addWidget(title_);
    table_->setObjectName(QStringLiteral("table:elastic"));
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setToolTip(QStringLiteral(
        "The static curve's points: deflection and force both strictly increasing, at least "
        "3 points. The curve passes through them (Steffen's monotone interpolation) and "
        "continues with the end slopes. Each edit is one undo step."));
    layout->addWidget(table_, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(add_);
    buttons->addWidget(remove_);
    layout->addLayout(buttons);
    add_->setObjectName(QStringLiteral("button:table_add"));
    remove_->setObjectName(QStringLiteral("button:table_remove"));
    add_->setToolTip(
        QStringLiteral("Insert a point after the selected row (half-way to the next)"));
    remove_->setToolTip(QStringLiteral("Remove the selected row"));
    connect(table_, &QTableWidget::cellChanged, this, &StaticTableEditor::cellEdited);
    connect(add_, &QPushButton::clicked, this, &StaticTableEditor::addRow);
    connect(remove_, &QPushButton::clicked, this, &StaticTableEditor::removeRow);
    setMinimumWidth(190);
    setMaximumWidth(260);
}

void StaticTableEditor::setTable(const std::vector<core::ElasticPoint>& points,
                                 const QString& deflectionTitle, const QString& forceTitle,
                                 bool editable) {
    QString x = deflectionTitle, f = forceTitle;
    // "Deflection x [mm]" over two lines: the column stays narrow
    x.replace(QStringLiteral(" ["), QStringLiteral("\n["));
    f.replace(QStringLiteral(" ["), QStringLiteral("\n["));
    table_->setHorizontalHeaderLabels({x, f});
    table_->setEditTriggers(editable ? QAbstractItemView::DoubleClicked |
                                           QAbstractItemView::EditKeyPressed |
                                           QAbstractItemView::AnyKeyPressed
                                     : QAbstractItemView::NoEditTriggers);
    add_->setEnabled(editable);
    remove_->setEnabled(editable && !points.empty());
    if (points == points_ && table_->rowCount() == static_cast<int>(points.size())) return;
    points_ = points;
    fill();
}

void StaticTableEditor::fill() {
    filling_ = true;
    const QSignalBlocker block(table_);
    const int keep = table_->currentRow();
    table_->setRowCount(static_cast<int>(points_.size()));
    for (int r = 0; r < table_->rowCount(); ++r) {
        const core::ElasticPoint& p = points_[static_cast<std::size_t>(r)];
        for (int c = 0; c < 2; ++c) {
            const QString text = cellText(c == 0 ? p.deflectionMm : p.forceN);
            QTableWidgetItem* item = table_->item(r, c);
            if (!item) {
                item = new QTableWidgetItem;
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                table_->setItem(r, c, item);
            }
            item->setText(text);
        }
    }
    if (keep >= 0 && keep < table_->rowCount()) table_->setCurrentCell(keep, 0);
    filling_ = false;
}

void StaticTableEditor::showRow(int row) {
    if (row < 1 || row > table_->rowCount()) return;
    table_->setCurrentCell(row - 1, 0);
    table_->scrollToItem(table_->item(row - 1, 0));
    table_->setFocus();
}

void StaticTableEditor::cellEdited(int row, int column) {
    if (filling_ || row < 0 || row >= static_cast<int>(points_.size())) return;
    const double v = parseTableNumber(table_->item(row, column)->text());
    std::vector<core::ElasticPoint> after = points_;
    double& field = column == 0 ? after[static_cast<std::size_t>(row)].deflectionMm
                                : after[static_cast<std::size_t>(row)].forceN;
    if (std::isnan(v) || v == field) {  // not a number, or nothing changed: show the table
        fill();
        return;
    }
    field = v;
    emit tableEdited(after, QStringLiteral("change table row %1").arg(row + 1));
}

void StaticTableEditor::addRow() {
    std::vector<core::ElasticPoint> after = points_;
    const int n = static_cast<int>(after.size());
    int at = table_->currentRow();
    if (at < 0 || at >= n) at = n - 1;
    core::ElasticPoint p{};
    if (n == 0) {
        p = {0.0, 0.0};
    } else if (at + 1 < n) {  // half-way to the next point
        const core::ElasticPoint& a = after[static_cast<std::size_t>(at)];
        const core::ElasticPoint& b = after[static_cast<std::size_t>(at + 1)];
        p = {0.5 * (a.deflectionMm + b.deflectionMm), 0.5 * (a.forceN + b.forceN)};
    } else if (n >= 2) {  // after the last: one more step of the last interval
        const core::ElasticPoint& a = after[static_cast<std::size_t>(n - 2)];
        const core::ElasticPoint& b = after[static_cast<std::size_t>(n - 1)];
        p = {2.0 * b.deflectionMm - a.deflectionMm, 2.0 * b.forceN - a.forceN};
    } else {
        p = {after.back().deflectionMm + 1.0, after.back().forceN + 1.0};
    }
    after.insert(after.begin() + at + 1, p);
    emit tableEdited(after, QStringLiteral("add table row %1").arg(at + 2));
    table_->setCurrentCell(at + 1, 0);
}

void StaticTableEditor::removeRow() {
    if (points_.empty()) return;
    int at = table_->currentRow();
    if (at < 0 || at >= static_cast<int>(points_.size())) at = static_cast<int>(points_.size()) - 1;
    std::vector<core::ElasticPoint> after = points_;
    after.erase(after.begin() + at);
    emit tableEdited(after, QStringLiteral("remove table row %1").arg(at + 1));
}

}  // namespace bushing::ui
