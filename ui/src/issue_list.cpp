#include "bushing/ui/issue_list.hpp"

#include <QLabel>
#include <QListWidget>
#include <QScrollBar>
#include <QStyle>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/ui/input_catalog.hpp"

namespace bushing::ui {

namespace {

QString inputNames(const core::Issue& issue) {
    QStringList names;
    for (const std::string& k : issue.inputs) {
        const InputSpec* spec = findInput(k);
        names << (spec ? spec->symbolText : QString::fromStdString(k));
    }
    return names.join(QStringLiteral(", "));
}

}  // namespace

IssueList::IssueList(QWidget* parent)
    : QWidget(parent), summary_(new QLabel(this)), list_(new QListWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(3);
    summary_->setObjectName(QStringLiteral("label:issue_summary"));
    summary_->setTextFormat(Qt::RichText);
    summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    summary_->setWordWrap(true);
    layout->addWidget(summary_);
    list_->setObjectName(QStringLiteral("list:issues"));
    list_->setWordWrap(true);
    list_->setTextElideMode(Qt::ElideNone);
    list_->setResizeMode(QListView::Adjust);
    list_->setVerticalScrollMode(QAbstractItemView::ScrollPerPixel);
    list_->setAlternatingRowColors(true);
    list_->setSpacing(1);
    list_->setIconSize(QSize(16, 16));
    layout->addWidget(list_, 1);
    const auto activate = [this](QListWidgetItem* item) {
        const int i = list_->row(item);
        if (i >= 0 && i < static_cast<int>(issues_.size()) &&
            !issues_[static_cast<std::size_t>(i)].inputs.empty())
            emit inputActivated(issues_[static_cast<std::size_t>(i)].inputs.front());
    };
    connect(list_, &QListWidget::itemActivated, this, activate);
    connect(list_, &QListWidget::itemClicked, this, activate);
    showIssues({});
}

void IssueList::showIssues(const std::vector<core::Issue>& issues,
                           const std::vector<core::Issue>& otherDirections, core::Direction shown) {
    issues_ = issues;
    std::stable_sort(
        issues_.begin(), issues_.end(), [](const core::Issue& a, const core::Issue& b) {
            return a.severity == core::Severity::Error && b.severity != core::Severity::Error;
        });
    list_->clear();
    int errors = 0, warnings = 0;
    for (const core::Issue& issue : issues_) {
        const bool error = issue.severity == core::Severity::Error;
        (error ? errors : warnings)++;
        auto* item = new QListWidgetItem(
            style()->standardIcon(error ? QStyle::SP_MessageBoxCritical
                                        : QStyle::SP_MessageBoxWarning),
            issue.inputs.empty() ? panelNotation(core::inDirectionUnits(issue.message, shown))
                                 : QStringLiteral("%1 \u2014 %2")
                                       .arg(inputNames(issue), panelNotation(core::inDirectionUnits(
                                                                   issue.message, shown))));
        if (!issue.inputs.empty())
            item->setToolTip(QStringLiteral("Click to edit %1").arg(inputNames(issue)));
        list_->addItem(item);
    }
    int otherErrors = 0;
    for (const core::Issue& issue : otherDirections) {
        const bool error = issue.severity == core::Severity::Error;
        otherErrors += error ? 1 : 0;
        auto* item = new QListWidgetItem(
            style()->standardIcon(error ? QStyle::SP_MessageBoxCritical
                                        : QStyle::SP_MessageBoxWarning),
            panelNotation(core::inDirectionUnits(issue.message, core::issueDirection(issue))));
        item->setForeground(QColor(90, 90, 90));
        if (!issue.inputs.empty())
            item->setToolTip(QStringLiteral("Click to show that direction and edit %1")
                                 .arg(inputSymbol(issue.inputs.front())));
        list_->addItem(item);
    }
    issues_.insert(issues_.end(), otherDirections.begin(), otherDirections.end());
    const QString others = otherErrors ? QStringLiteral(
                                             "; <span style='color:#b00020'>%1 error%2 in other "
                                             "directions</span> (export needs them fixed)")
                                             .arg(otherErrors)
                                             .arg(otherErrors == 1 ? "" : "s")
                                       : QString();
    if (errors == 0 && warnings == 0) {
        summary_->setText(
            QStringLiteral("<span style='color:#1b7a3a'><b>\u2714 Valid model</b></span> "
                           "\u2014 no issues found.") +
            others);
    } else {
        QStringList parts;
        if (errors)
            parts << QStringLiteral("<span style='color:#b00020'><b>%1 error%2</b></span>")
                         .arg(errors)
                         .arg(errors == 1 ? "" : "s");
        if (warnings)
            parts << QStringLiteral("<span style='color:#9a6700'><b>%1 warning%2</b></span>")
                         .arg(warnings)
                         .arg(warnings == 1 ? "" : "s");
        summary_->setText(parts.join(QStringLiteral(", ")) +
                          (errors ? QStringLiteral(" \u2014 no model until the errors are fixed; "
                                                   "grey curves are the last valid model. "
                                                   "Click an error to edit its input.")
                                  : QStringLiteral(" \u2014 the model is valid.")) +
                          others);
    }
    list_->setVisible(list_->count() > 0);
    keptRows_ = errors + (warnings > 0 ? 1 : 0);
    updateMinimumHeight();
    QTimer::singleShot(0, this, &IssueList::updateMinimumHeight);  // once laid out at its width
}

void IssueList::updateMinimumHeight() {
    // the errors and the first warning stay in view whatever else takes the window's height
    // (a dock opened below): at most kMaxKeptLines lines, the rest scrolls
    constexpr int kMaxKeptLines = 12;
    const int rows = std::min(keptRows_, list_->count());
    int h = 2 * list_->frameWidth();
    // the rows as the view lays them out at its width (wrapped)
    if (rows > 0) {
        list_->doItemsLayout();
        const QRect last = list_->visualItemRect(list_->item(rows - 1));
        h += last.bottom() + 3 + list_->verticalScrollBar()->value() + 2 * list_->spacing();
    }
    h = std::min(h, kMaxKeptLines * fontMetrics().lineSpacing());
    list_->setMinimumHeight(rows > 0 ? h : 0);
}

void IssueList::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    // wrapped rows are taller in a narrower list: measured once the view has its new width
    QTimer::singleShot(0, this, &IssueList::updateMinimumHeight);
}

int IssueList::issueCount() const {
    return static_cast<int>(issues_.size());
}

QString IssueList::issueText(int index) const {
    const QListWidgetItem* item = list_->item(index);
    return item ? item->text() : QString();
}

QString IssueList::summary() const {
    return summary_->text();
}

}  // namespace bushing::ui
