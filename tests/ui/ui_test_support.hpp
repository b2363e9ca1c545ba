#pragma once
// Helpers shared by the UI tests.
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <cmath>
#include <functional>

#include "bushing/ui/design_presenter.hpp"

namespace bushing::ui::test {

// Processes events until `done()` or the timeout; returns done().
inline bool waitUntil(const std::function<bool()>& done, int timeoutMs = 5000) {
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (!done()) QThread::usleep(200);
    }
    return true;
}

// Waits until the presenter's current design has been evaluated and delivered.
inline bool waitForEvaluation(const DesignPresenter& p, int timeoutMs = 5000) {
    return waitUntil([&] { return !p.evaluationPending(); }, timeoutMs);
}

// A file of the shipped (synthetic) example set, resources/examples/.
inline QString example(const char* name) {
    return QDir(QStringLiteral(BUSHING_UI_SOURCE_DIR "/resources/examples"))
        .filePath(QString::fromLatin1(name));
}

inline double relativeError(double actual, double expected) {
    return std::abs(actual - expected) / std::max(std::abs(expected), 1e-300);
}

}  // namespace bushing::ui::test
