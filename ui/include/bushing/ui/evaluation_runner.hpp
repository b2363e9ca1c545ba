#pragma once
// Runs evaluate() off the GUI thread. Requests are coalesced by a short single-shot
// timer; at most one evaluation runs at a time, and the newest request wins: a result
// whose request was superseded while it ran is dropped, except that during a long burst
// one is delivered every `liveUpdateMs` so the plots keep following a slow evaluation.
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "bushing/ui/evaluation.hpp"

namespace bushing::ui {

class EvaluationRunner : public QObject {
    Q_OBJECT
  public:
    using Evaluator =
        std::function<Evaluation(const core::DirectionDesign&, std::uint64_t, const PlotOptions&)>;

    // `evaluator` runs on a pool thread (default: evaluate).
    explicit EvaluationRunner(QObject* parent = nullptr, Evaluator evaluator = defaultEvaluator(),
                              int coalesceMs = 2, int liveUpdateMs = 100);
    static Evaluator defaultEvaluator();
    ~EvaluationRunner() override;  // waits for a running evaluation

    // Queues the design; returns the sequence number its Evaluation will carry.
    std::uint64_t request(const core::DirectionDesign& design, const PlotOptions& options = {});
    // True while a request is queued or being evaluated.
    bool busy() const;
    // Results dropped because a newer request arrived while they ran.
    std::uint64_t droppedCount() const { return dropped_; }

  signals:
    // In request order; the last request's result is always delivered.
    void evaluated(std::shared_ptr<const bushing::ui::Evaluation> result);

  private:
    void startPending();
    void onFinished();

    Evaluator evaluator_;
    int liveUpdateMs_;
    QTimer coalesce_;
    QElapsedTimer sinceDelivery_;
    QFutureWatcher<std::shared_ptr<const Evaluation>> watcher_;
    std::optional<core::DirectionDesign> pending_;
    PlotOptions pendingOptions_;
    bool running_ = false;  // started and its result not yet handled
    std::uint64_t pendingSequence_ = 0;
    std::uint64_t nextSequence_ = 1;
    std::uint64_t dropped_ = 0;
};

}  // namespace bushing::ui
