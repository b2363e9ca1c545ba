#include "bushing/ui/desktop_habits.hpp"

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QScreen>
#include <QWidget>
#include <algorithm>

namespace bushing::ui {

namespace {
constexpr int kMaxStem = 60;
}

QString countText(long long n, const QString& singular, const QString& plural) {
    const QString noun =
        n == 1 ? singular : (plural.isEmpty() ? singular + QStringLiteral("s") : plural);
    return QStringLiteral("%1 %2").arg(n).arg(noun);
}

QString fileStemFromName(const std::string& designName) {
    QString stem;
    bool gap = false;
    for (const char ch : designName) {
        const auto c = static_cast<unsigned char>(ch);
        const bool alnum =
            (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
        if (!alnum) {
            gap = !stem.isEmpty();
            continue;
        }
        if (gap) stem += QLatin1Char('_');
        gap = false;
        stem += QLatin1Char(static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c));
        if (stem.size() >= kMaxStem) break;
    }
    while (stem.endsWith(QLatin1Char('_'))) stem.chop(1);
    return stem.isEmpty() ? QStringLiteral("bushing") : stem;
}

QString suggestedSavePath(const QString& designPath, const QString& stem, const QString& suffix) {
    const QDir folder = designPath.isEmpty() ? QDir::current() : QFileInfo(designPath).dir();
    return folder.filePath(stem + suffix);
}

QSize fittedWindowSize(QSize wanted, const QWidget* window, const QWidget* mainWindow) {
    const QScreen* screen = window ? window->screen() : nullptr;
    if (!screen) screen = QGuiApplication::primaryScreen();
    QSize limit = screen ? screen->availableSize() : wanted;
    if (mainWindow) limit = limit.boundedTo(mainWindow->size());
    return wanted.boundedTo(limit).expandedTo(QSize(200, 150));
}

void resizeToFit(QWidget* window, QSize wanted) {
    const QWidget* parent = window->parentWidget() ? window->parentWidget()->window() : nullptr;
    window->resize(fittedWindowSize(wanted, window, parent));
}

SignificantSpinBox::SignificantSpinBox(int significant, int decimals, QWidget* parent)
    : QDoubleSpinBox(parent), significant_(significant) {
    setDecimals(decimals);
    setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
}

QString SignificantSpinBox::textFromValue(double value) const {
    return locale().toString(value, 'g', significant_).remove(locale().groupSeparator());
}

}  // namespace bushing::ui
