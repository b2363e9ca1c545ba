#include "bushing/ui/evaluation_runner.hpp"

#include <QtConcurrent/QtConcurrentRun>

namespace bushing::ui {

EvaluationRunner::EvaluationRunner(QObject* parent, Evaluator evaluator, int coalesceMs,
                                   int liveUpdateMs)
    : QObject(parent), evaluator_(std::move(evaluator)), liveUpdateMs_(liveUpdateMs) {
    coalesce_.setSingleShot(true);
    coalesce_.setInterval(coalesceMs);
    connect(&coalesce_, &QTimer::timeout, this, [this] {
        if (!running_) startPending();
    });
    connect(&watcher_, &QFutureWatcherBase::finished, this, &EvaluationRunner::onFinished);
    sinceDelivery_.start();
}

EvaluationRunner::~EvaluationRunner() {
    coalesce_.stop();
    watcher_.waitForFinished();
}

EvaluationRunner::Evaluator EvaluationRunner::defaultEvaluator() {
    return [](const core::DirectionDesign& d, std::uint64_t sequence, const PlotOptions& o) {
        return evaluate(d, sequence, o);
    };
}

std::uint64_t EvaluationRunner::request(const core::DirectionDesign& design,
                                        const PlotOptions& options) {
    pending_ = design;
    pendingOptions_ = options;
    pendingSequence_ = nextSequence_++;
    coalesce_.start();
    return pendingSequence_;
}

bool EvaluationRunner::busy() const {
    return pending_.has_value() || running_;
}

void EvaluationRunner::startPending() {
    if (!pending_) return;
    const core::DirectionDesign design = std::move(*pending_);
    const std::uint64_t sequence = pendingSequence_;
    const PlotOptions options = pendingOptions_;
    pending_.reset();
    running_ = true;
    watcher_.setFuture(QtConcurrent::run([evaluator = evaluator_, design, sequence, options] {
        return std::shared_ptr<const Evaluation>(
            std::make_shared<Evaluation>(evaluator(design, sequence, options)));
    }));
}

void EvaluationRunner::onFinished() {
    running_ = false;
    std::shared_ptr<const Evaluation> result = watcher_.result();
    const bool superseded = pending_.has_value();
    if (superseded && !coalesce_.isActive()) startPending();
    if (superseded && sinceDelivery_.elapsed() < liveUpdateMs_) {
        ++dropped_;
        return;
    }
    sinceDelivery_.restart();
    emit evaluated(std::move(result));
}

}  // namespace bushing::ui
