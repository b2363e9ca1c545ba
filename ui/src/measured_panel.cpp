#include "bushing/ui/measured_panel.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/desktop_habits.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/measured_data.hpp"
#include "bushing/ui/measured_overlay.hpp"

namespace bushing::ui {

namespace {

constexpr int kIndexRole = Qt::UserRole + 1;

QString markerGlyph(MarkerShape s) {
    switch (s) {
        case MarkerShape::Circle:
            return QStringLiteral("\u25cb");
        case MarkerShape::Square:
            return QStringLiteral("\u25a1");
        case MarkerShape::Triangle:
            return QStringLiteral("\u25b3");
        case MarkerShape::Cross:
            return QStringLiteral("+");
        default:
            return QStringLiteral("\u2022");
    }
}

}  // namespace

MeasuredPanel::MeasuredPanel(MeasuredController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller), tree_(new QTreeWidget), remove_(new QPushButton) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    tree_->setColumnCount(2);
    tree_->setHeaderLabels({QStringLiteral("File / test"), QStringLiteral("Detected")});
    tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    tree_->setRootIsDecorated(true);
    tree_->setUniformRowHeights(true);
    layout->addWidget(tree_, 1);
    auto* buttons = new QHBoxLayout;
    auto* import = new QPushButton(QStringLiteral("Import\u2026"));
    remove_->setText(QStringLiteral("Remove"));
    auto* reload = new QPushButton(QStringLiteral("Reload"));
    reload->setToolTip(QStringLiteral("Read every file again from disk"));
    buttons->addWidget(import);
    buttons->addWidget(remove_);
    buttons->addWidget(reload);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    connect(import, &QPushButton::clicked, this, &MeasuredPanel::importRequested);
    connect(remove_, &QPushButton::clicked, this, [this] {
        if (selectedFile() >= 0) controller_->removeFile(selectedFile());
    });
    connect(reload, &QPushButton::clicked, controller_, &MeasuredController::reload);
    connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
        if (filling_ || column != 0 || item->parent()) return;
        // queued: the change rebuilds the tree, which must not delete the item while it
        // is still emitting
        const int index = item->data(0, kIndexRole).toInt();
        const bool visible = item->checkState(0) == Qt::Checked;
        QMetaObject::invokeMethod(
            controller_, [c = controller_, index, visible] { c->setVisible(index, visible); },
            Qt::QueuedConnection);
    });
    connect(tree_, &QTreeWidget::itemSelectionChanged, this,
            [this] { remove_->setEnabled(selectedFile() >= 0); });
    connect(controller_, &MeasuredController::filesChanged, this, &MeasuredPanel::rebuild);
    rebuild();
}

int MeasuredPanel::selectedFile() const {
    QTreeWidgetItem* item = tree_->currentItem();
    if (!item) return -1;
    while (item->parent()) item = item->parent();
    return item->data(0, kIndexRole).toInt();
}

void MeasuredPanel::rebuild() {
    filling_ = true;
    const int selected = selectedFile();
    tree_->clear();
    const core::Direction direction = controller_->presenter()->direction();
    for (const MeasuredFile& f : controller_->files()) {
        auto* item = new QTreeWidgetItem(tree_);
        item->setData(0, kIndexRole, f.index);
        item->setText(0, markerGlyph(measuredMarker(f.index)) + QLatin1Char(' ') + f.fileName());
        item->setToolTip(0, f.resolvedPath);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(0, f.reference.visible ? Qt::Checked : Qt::Unchecked);
        if (!f.ok()) {
            item->setText(1, f.error);
            item->setToolTip(1, f.error);
            item->setForeground(0, QColor(176, 0, 32));
            item->setForeground(1, QColor(176, 0, 32));
            continue;
        }
        QString summary = f.summary();
        if (f.reference.direction != direction)
            summary += QStringLiteral(" (direction %1, not shown)")
                           .arg(directionTitle(f.reference.direction));
        item->setText(1, summary);
        for (const core::MeasuredLoop& l : f.data->loops) {
            auto* t = new QTreeWidgetItem(item);
            t->setText(0, measuredTestLabel(l));
            t->setText(1,
                       QStringLiteral("%1, %2 Hz, %3 mm, %4 (%5 run-in skipped)")
                           .arg(l.shape == core::LoopShape::Sine ? QStringLiteral("sine")
                                                                 : QStringLiteral("triangle"),
                                QString::number(l.frequencyHz, 'g', 4),
                                QString::number(l.amplitudeMm, 'g', 4))
                           .arg(countText(l.totalCycles - l.skippedCycles, QStringLiteral("cycle")))
                           .arg(l.skippedCycles));
        }
        item->setExpanded(f.data->loops.size() <= 2);
    }
    for (int i = 0; i < tree_->topLevelItemCount(); ++i)
        if (tree_->topLevelItem(i)->data(0, kIndexRole).toInt() == selected)
            tree_->setCurrentItem(tree_->topLevelItem(i));
    remove_->setEnabled(selectedFile() >= 0);
    filling_ = false;
}

}  // namespace bushing::ui
