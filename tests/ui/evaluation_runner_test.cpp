#include "bushing/ui/evaluation_runner.hpp"

#include <gtest/gtest.h>

#include <QThread>
#include <atomic>
#include <vector>

#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::waitUntil;

core::DirectionDesign withKDyn(double k) {
    core::DirectionDesign d;
    d.calibration.kDynNPerMm = k;
    return d;
}

TEST(EvaluationRunner, DeliversTheResultOffTheGuiThread) {
    std::atomic<bool> onGuiThread{true};
    QThread* gui = QThread::currentThread();
    EvaluationRunner runner(
        nullptr, [&](const core::DirectionDesign& d, std::uint64_t seq, const PlotOptions&) {
            onGuiThread = QThread::currentThread() == gui;
            return evaluate(d, seq);
        });
    std::shared_ptr<const Evaluation> got;
    QObject::connect(&runner, &EvaluationRunner::evaluated,
                     [&](std::shared_ptr<const Evaluation> e) { got = std::move(e); });
    const auto seq = runner.request(withKDyn(1150.0));
    ASSERT_TRUE(waitUntil([&] { return got != nullptr; }));
    EXPECT_FALSE(onGuiThread);
    EXPECT_EQ(got->sequence, seq);
    EXPECT_EQ(got->design.calibration.kDynNPerMm, 1150.0);
    EXPECT_TRUE(got->ok());
    EXPECT_FALSE(runner.busy());
}

// A burst within one event-loop pass is coalesced by the timer into one evaluation.
TEST(EvaluationRunner, CoalescesABurstIntoOneEvaluation) {
    std::atomic<int> runs{0};
    EvaluationRunner runner(
        nullptr, [&](const core::DirectionDesign& d, std::uint64_t seq, const PlotOptions&) {
            ++runs;
            return evaluate(d, seq);
        });
    std::vector<double> delivered;
    QObject::connect(&runner, &EvaluationRunner::evaluated,
                     [&](std::shared_ptr<const Evaluation> e) {
                         delivered.push_back(e->design.calibration.kDynNPerMm);
                     });
    for (int i = 0; i < 20; ++i) runner.request(withKDyn(1101.0 + i));
    ASSERT_TRUE(waitUntil([&] { return !runner.busy(); }));
    EXPECT_EQ(runs.load(), 1);
    ASSERT_EQ(delivered.size(), 1u);
    EXPECT_EQ(delivered.back(), 1120.0);
}

// Requests arriving while a slow evaluation runs: the running result is stale and is
// dropped; only the newest request's result arrives.
TEST(EvaluationRunner, NewestRequestWinsAndStaleResultsAreDropped) {
    std::atomic<int> runs{0};
    EvaluationRunner runner(
        nullptr,
        [&](const core::DirectionDesign& d, std::uint64_t seq, const PlotOptions&) {
            ++runs;
            QThread::msleep(60);
            return evaluate(d, seq);
        },
        /*coalesceMs=*/1, /*liveUpdateMs=*/100000);
    std::vector<std::uint64_t> delivered;
    std::vector<double> values;
    QObject::connect(&runner, &EvaluationRunner::evaluated,
                     [&](std::shared_ptr<const Evaluation> e) {
                         delivered.push_back(e->sequence);
                         values.push_back(e->design.calibration.kDynNPerMm);
                     });
    runner.request(withKDyn(1110.0));
    ASSERT_TRUE(waitUntil([&] { return runs.load() == 1; }));  // first one is running
    runner.request(withKDyn(1120.0));
    const auto last = runner.request(withKDyn(1130.0));
    ASSERT_TRUE(waitUntil([&] { return !runner.busy(); }));
    ASSERT_EQ(delivered.size(), 1u);
    EXPECT_EQ(delivered.front(), last);
    EXPECT_EQ(values.front(), 1130.0);
    EXPECT_EQ(runs.load(), 2);  // 1120 was superseded before it started
    EXPECT_EQ(runner.droppedCount(), 1u);
}

// During a long burst of requests against a slow evaluation, results still arrive (one
// per live-update interval), in order, and the last request's result comes last. The
// burst is counted in evaluations, not in wall time: eight runs of at least 30 ms span at
// least 240 ms, more than four 50 ms live-update intervals however loaded the machine is.
TEST(EvaluationRunner, KeepsDeliveringDuringALongBurst) {
    std::atomic<int> runs{0};
    EvaluationRunner runner(
        nullptr,
        [&](const core::DirectionDesign& d, std::uint64_t seq, const PlotOptions&) {
            QThread::msleep(30);
            ++runs;
            return evaluate(d, seq);
        },
        /*coalesceMs=*/1, /*liveUpdateMs=*/50);
    std::vector<std::uint64_t> delivered;
    QObject::connect(
        &runner, &EvaluationRunner::evaluated,
        [&](std::shared_ptr<const Evaluation> e) { delivered.push_back(e->sequence); });
    std::uint64_t last = 0;
    QElapsedTimer t;
    t.start();
    // a request every ~5 ms, faster than the evaluator (the time limit only guards a hang)
    while (runs.load() < 8 && t.elapsed() < 60000) {
        last = runner.request(withKDyn(1100.0 + static_cast<double>(t.elapsed()) / 10.0));
        waitUntil([] { return false; }, 5);
    }
    ASSERT_GE(runs.load(), 8);
    const std::size_t duringBurst = delivered.size();
    ASSERT_TRUE(waitUntil([&] { return !runner.busy(); }));
    EXPECT_GE(duringBurst, 2u);
    ASSERT_FALSE(delivered.empty());
    EXPECT_EQ(delivered.back(), last);
    EXPECT_TRUE(std::is_sorted(delivered.begin(), delivered.end()));
    EXPECT_GT(runner.droppedCount(), 0u);
}

}  // namespace
}  // namespace bushing::ui
