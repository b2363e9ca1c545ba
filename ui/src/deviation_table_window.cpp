#include "bushing/ui/deviation_table_window.hpp"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/desktop_habits.hpp"
#include "bushing/ui/evaluation.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/measured_data.hpp"
#include "bushing/ui/throttle.hpp"

namespace bushing::ui {

namespace {

QString num(double v, int decimals) {
    return QString::number(v, 'f', decimals);
}

QString signedNum(double v, int decimals) {
    return (v >= 0.0 ? QStringLiteral("+") : QString()) + QString::number(v, 'f', decimals);
}

QTableWidgetItem* cell(const QString& text, bool number = true) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    if (number) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

// Writes a cell's text in place: a table refreshed on every evaluation changes a few
// numbers, and new items (with their layout) for 850 cells cost more than a frame.
void setCell(QTableWidget* t, int row, int column, const QString& text, bool number = true) {
    if (QTableWidgetItem* item = t->item(row, column)) {
        if (item->text() != text) item->setText(text);
        return;
    }
    t->setItem(row, column, cell(text, number));
}

QString shapeName(const core::DeviationRow& r) {
    if (!r.timeSeries) return QStringLiteral("table");
    return r.shape == core::LoopShape::Sine ? QStringLiteral("sine") : QStringLiteral("triangle");
}

// The test id of a file with several tests ("path/file.csv [id]" -> "id"), else the file
// name without folders ("file.csv", "file.csv:12" for table points).
QString testName(const std::string& test) {
    const QString t = QString::fromStdString(test);
    const qsizetype open = t.lastIndexOf(QLatin1Char('['));
    if (open >= 0 && t.endsWith(QLatin1Char(']'))) return t.mid(open + 1, t.size() - open - 2);
    const qsizetype slash = t.lastIndexOf(QLatin1Char('/'));
    return slash >= 0 ? t.mid(slash + 1) : t;
}

QTableWidget* makeTable(const QStringList& headers) {
    auto* t = new QTableWidget;
    t->setColumnCount(static_cast<int>(headers.size()));
    t->setHorizontalHeaderLabels(headers);
    t->setSelectionMode(QAbstractItemView::ExtendedSelection);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->verticalHeader()->setVisible(false);
    t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().lineSpacing() + 4);
    t->setAlternatingRowColors(true);
    return t;
}

}  // namespace

QString tableText(const QTableWidget* t, bool selectedOnly) {
    int r0 = 0, r1 = t->rowCount() - 1, c0 = 0, c1 = t->columnCount() - 1;
    if (selectedOnly) {
        const QList<QTableWidgetSelectionRange> ranges = t->selectedRanges();
        if (ranges.isEmpty()) return {};
        r0 = t->rowCount(), r1 = -1, c0 = t->columnCount(), c1 = -1;
        for (const QTableWidgetSelectionRange& s : ranges) {
            r0 = std::min(r0, s.topRow());
            r1 = std::max(r1, s.bottomRow());
            c0 = std::min(c0, s.leftColumn());
            c1 = std::max(c1, s.rightColumn());
        }
    }
    QStringList lines;
    QStringList header;
    for (int c = c0; c <= c1; ++c)
        if (!t->isColumnHidden(c))
            header << t->horizontalHeaderItem(c)->text().replace(QLatin1Char('\n'),
                                                                 QLatin1Char(' '));
    lines << header.join(QLatin1Char('\t'));
    for (int r = r0; r <= r1; ++r) {
        QStringList cells;
        for (int c = c0; c <= c1; ++c) {
            if (t->isColumnHidden(c)) continue;
            const QTableWidgetItem* item = t->item(r, c);
            const bool take = item && (!selectedOnly || item->isSelected());
            cells << (take ? item->text() : QString());
        }
        lines << cells.join(QLatin1Char('\t'));
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

DeviationTableView::DeviationTableView(QWidget* parent, bool compact)
    : QWidget(parent),
      rows_(makeTable({QStringLiteral("Test"), QStringLiteral("Shape"),
                       QStringLiteral("x\u2080 [mm]"), QStringLiteral("f [Hz]"),
                       QStringLiteral("|K*| meas\n[N/mm]"), QStringLiteral("|K*| model\n[N/mm]"),
                       QStringLiteral("\u0394K\n[%]"), QStringLiteral("\u03b4 meas\n[deg]"),
                       QStringLiteral("\u03b4 model\n[deg]"), QStringLiteral("\u0394\u03b4\n[deg]"),
                       QStringLiteral("\u0394W\n[%]"), QStringLiteral("RMS F\n[% peak]")})),
      averages_(makeTable({QStringLiteral("x\u2080 [mm]"), QStringLiteral("Tests"),
                           QStringLiteral("mean |\u0394K| [%]"),
                           QStringLiteral("mean |\u0394\u03b4| [deg]")})) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(rows_);
    auto* avg = new QWidget;
    auto* avgLayout = new QVBoxLayout(avg);
    avgLayout->setContentsMargins(0, 0, 0, 0);
    avgLayout->addWidget(
        new QLabel(QStringLiteral("<b>Average per amplitude</b> (thesis Table 6.1)")));
    avgLayout->addWidget(averages_);
    split->addWidget(avg);
    if (compact)
        for (int c : {1, 4, 5, 7, 8}) rows_->setColumnHidden(c, true);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    layout->addWidget(split);
    // Ctrl+C in either table copies the selection as tab-separated text (the item view's
    // own copy takes only the current cell)
    for (QTableWidget* t : {rows_, averages_}) t->installEventFilter(this);
}

bool DeviationTableView::eventFilter(QObject* watched, QEvent* event) {
    const bool shortcut = event->type() == QEvent::ShortcutOverride;
    if ((shortcut || event->type() == QEvent::KeyPress) &&
        static_cast<QKeyEvent*>(event)->matches(QKeySequence::Copy)) {
        if (shortcut) {
            event->accept();  // ours, not a window shortcut's
            return true;
        }
        QGuiApplication::clipboard()->setText(tableText(static_cast<QTableWidget*>(watched), true));
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

void DeviationTableView::setDirection(core::Direction d) {
    const AxisTitles titles = axisTitles(d);
    const QString x0 =
        QStringLiteral("%1 [%2]").arg(QString::fromStdString(titles.amplitudeSymbol),
                                      QString::fromStdString(titles.displacementUnit));
    const QString k = unitText(core::UnitKind::Stiffness, core::isRotational(d));
    const auto set = [](QTableWidgetItem* header, const QString& text) {
        if (header->text() != text) header->setText(text);
    };
    set(rows_->horizontalHeaderItem(2), x0);
    set(rows_->horizontalHeaderItem(4), QStringLiteral("|K*| meas\n[%1]").arg(k));
    set(rows_->horizontalHeaderItem(5), QStringLiteral("|K*| model\n[%1]").arg(k));
    set(averages_->horizontalHeaderItem(0), x0);
}

void DeviationTableView::setTable(const core::DeviationTable& t) {
    table_ = t;
    rows_->setRowCount(static_cast<int>(t.rows.size()));
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const core::DeviationRow& r = t.rows[i];
        const int row = static_cast<int>(i);
        const QString none = QStringLiteral("\u2013");
        const QString items[] = {testName(r.test),
                                 shapeName(r),
                                 QString::number(r.amplitudeMm, 'g', 4),
                                 QString::number(r.frequencyHz, 'g', 4),
                                 num(r.measuredKDynNPerMm, 1),
                                 num(r.modelKDynNPerMm, 1),
                                 signedNum(r.kDynDeviationPct, 2),
                                 num(r.measuredLossDeg, 2),
                                 num(r.modelLossDeg, 2),
                                 signedNum(r.lossDifferenceDeg, 2),
                                 r.timeSeries ? signedNum(r.energyDeviationPct, 2) : none,
                                 r.timeSeries ? num(r.rmsForceErrorPct, 2) : none};
        for (int c = 0; c < static_cast<int>(std::size(items)); ++c)
            setCell(rows_, row, c, items[c], c >= 2);
        const QString tip = QString::fromStdString(r.test);
        if (rows_->item(row, 0)->toolTip() != tip) rows_->item(row, 0)->setToolTip(tip);
    }
    averages_->setRowCount(static_cast<int>(t.byAmplitude.size()));
    for (std::size_t i = 0; i < t.byAmplitude.size(); ++i) {
        const core::AmplitudeAverage& a = t.byAmplitude[i];
        const int row = static_cast<int>(i);
        setCell(averages_, row, 0, QString::number(a.amplitudeMm, 'g', 4));
        setCell(averages_, row, 1, QString::number(a.count));
        setCell(averages_, row, 2, num(a.meanAbsKDynDeviationPct, 2));
        setCell(averages_, row, 3, num(a.meanAbsLossDifferenceDeg, 3));
    }
    rows_->resizeColumnsToContents();
    averages_->resizeColumnsToContents();
}

QString DeviationTableView::allText() const {
    return tableText(rows_, false) + QLatin1Char('\n') + tableText(averages_, false);
}

QString DeviationTableView::selectionText() const {
    if (averages_->hasFocus() && !averages_->selectedRanges().isEmpty())
        return tableText(averages_, true);
    if (!rows_->selectedRanges().isEmpty()) return tableText(rows_, true);
    return tableText(averages_, true);
}

DeviationTableWindow::DeviationTableWindow(MeasuredController* controller, QWidget* parent)
    : QWidget(parent, Qt::Window),
      controller_(controller),
      view_(new DeviationTableView),
      status_(new QLabel),
      refreshLater_(new Throttle(
          kRefreshMs, [this] { refresh(); }, this)) {
    setWindowTitle(QStringLiteral("Deviation Table \u2014 model against measured data"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(status_);
    layout->addWidget(view_, 1);
    auto* buttons = new QHBoxLayout;
    auto* copyAll = new QPushButton(QStringLiteral("Copy All"));
    copyAll->setObjectName(QStringLiteral("copyAll"));
    connect(copyAll, &QPushButton::clicked, this,
            [this] { QGuiApplication::clipboard()->setText(view_->allText()); });
    auto* close = new QPushButton(QStringLiteral("Close"));
    connect(close, &QPushButton::clicked, this, &QWidget::close);
    buttons->addWidget(copyAll);
    buttons->addStretch(1);
    buttons->addWidget(close);
    layout->addLayout(buttons);
    status_->setWordWrap(true);
    connect(controller_->presenter(), &DesignPresenter::evaluated, this, [this] {
        if (isVisible()) refreshLater_->request();
    });
    connect(controller_, &MeasuredController::filesChanged, this, [this] {
        if (isVisible()) refresh();
    });
    resizeToFit(this, QSize(1000, 560));
}

void DeviationTableWindow::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && event->modifiers() == Qt::NoModifier) {
        close();  // as a dialog closes (the tables leave Escape to their window)
        return;
    }
    QWidget::keyPressEvent(event);
}

void DeviationTableWindow::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    refresh();
}

void DeviationTableWindow::refresh() {
    const std::vector<MeasuredFile> files = controller_->activeFiles();
    view_->setDirection(controller_->presenter()->direction());
    const QString direction = directionTitle(controller_->presenter()->direction());
    if (!status_->styleSheet().isEmpty()) status_->setStyleSheet(QString());
    if (files.empty()) {
        view_->setTable({});
        status_->setText(QStringLiteral("No measured data shown for direction %1: import a file "
                                        "(File > Import Measured Data) or tick one in the list.")
                             .arg(direction));
        return;
    }
    // The table comes with the evaluation (computed off the GUI thread); one made for
    // other files (a file toggled, the evaluation on its way) is not shown.
    const std::shared_ptr<const Evaluation> e = controller_->presenter()->latest();
    const bool current = e && e->options.measured.size() == files.size() &&
                         std::equal(files.begin(), files.end(), e->options.measured.begin(),
                                    [](const MeasuredFile& f, const auto& evaluated) {
                                        return f.data == evaluated;
                                    });
    if (!current) {
        status_->setText(
            QStringLiteral("Direction %1: computing the deviations\u2026").arg(direction));
        return;
    }
    if (!e->deviation) {
        view_->setTable({});
        status_->setText(QString::fromStdString(e->deviationError));
        status_->setStyleSheet(QStringLiteral("color: #b00020"));
        return;
    }
    view_->setTable(*e->deviation);
    const QString said =
        QStringLiteral("Direction %1, %2 file%3. Deviation = model \u2212 measured.")
            .arg(direction)
            .arg(files.size())
            .arg(files.size() == 1 ? "" : "s");
    if (status_->text() != said) status_->setText(said);
}

QString DeviationTableWindow::message() const {
    refreshLater_->flush();
    return status_->text();
}

}  // namespace bushing::ui
