// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/session_runner.h>
#include <neurohand/engine/realtime/simulated_headset.h>

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

namespace neurohand::engine {
namespace {

// FC5 (model row 2) log band power relative to a fixed reference: a real, simple decoder.
Result<double> fc5PowerScore(const SampleMatrix& window) {
    const auto row = window.row(2).array();
    const double logPower = std::log((row - row.mean()).square().mean() + 1e-9);
    return 1.0 / (1.0 + std::exp(3.0 * (logPower - 3.0)));
}

struct Fixture {
    SimulatedHeadset* headset = nullptr;
    std::unique_ptr<SessionRunner> runner;
};

Fixture makeRunner(SessionRunnerOptions options = {}) {
    SimulatedHeadsetConfig config; // paced, 128 Hz: real time
    config.blinksPerMinute = 0.0;
    config.muscleBurstsPerMinute = 0.0;
    auto headset = std::make_unique<SimulatedHeadset>(config);
    Fixture f;
    f.headset = headset.get();
    auto decoder =
        DecoderEngine::create(dsp::PreprocessConfig{}, headset->info(), fc5PowerScore, {});
    EXPECT_TRUE(decoder.has_value());
    f.runner = std::make_unique<SessionRunner>(std::move(headset), std::move(*decoder), options);
    return f;
}

TEST(SessionRunner, DeliversDecisionsAndTracesThroughQueuedSignals) {
    auto f = makeRunner();
    QThread engineThread;
    f.runner->moveToThread(&engineThread);
    engineThread.start();
    // Received on this thread, as the GUI receives them: a QSignalSpy would append on the
    // engine thread while this one reads it (a data race).
    QObject here;
    int started = 0;
    int traces = 0;
    std::vector<WindowDecision> decisions;
    QObject::connect(f.runner.get(), &SessionRunner::started, &here, [&started] { ++started; });
    QObject::connect(f.runner.get(), &SessionRunner::tracesReady, &here, [&traces] { ++traces; });
    QObject::connect(f.runner.get(), &SessionRunner::decisionReady, &here,
                     [&decisions](const WindowDecision& d) { decisions.push_back(d); });
    QMetaObject::invokeMethod(f.runner.get(), &SessionRunner::start, Qt::QueuedConnection);
    QTRY_COMPARE_WITH_TIMEOUT(started, 1, 5000);
    // The first window ends after 2 s (1 s warm-up + 1 s window), then one every 0.125 s.
    QTRY_VERIFY_WITH_TIMEOUT(decisions.size() >= 4, 10000);
    EXPECT_GT(traces, 0);
    const WindowDecision first = decisions.front();
    EXPECT_EQ(first.windowEndSample, 500);
    EXPECT_TRUE(first.decision.usable());
    QMetaObject::invokeMethod(f.runner.get(), &SessionRunner::stop, Qt::BlockingQueuedConnection);
    engineThread.quit();
    engineThread.wait();
    EXPECT_EQ(f.runner->overruns(), 0U);
}

TEST(SessionRunner, HeadsetSwitchingOffGivesARestDecisionAndSourceFailed) {
    auto f = makeRunner();
    QSignalSpy decisions(f.runner.get(), &SessionRunner::decisionReady);
    QSignalSpy failed(f.runner.get(), &SessionRunner::sourceFailed);
    QSignalSpy stopped(f.runner.get(), &SessionRunner::stopped);
    f.runner->start();
    QTRY_VERIFY_WITH_TIMEOUT(decisions.count() >= 1, 10000);
    f.headset->injectSwitchOff();
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
    EXPECT_EQ(failed.first().at(0).value<Error>().code, ErrorCode::DeviceNotFound);
    const auto last = decisions.last().at(0).value<WindowDecision>();
    EXPECT_FALSE(last.decision.move);
    EXPECT_EQ(last.decision.gateReasons, std::vector<std::string>{kGateDisconnected});
    EXPECT_EQ(stopped.count(), 1);
    EXPECT_FALSE(f.runner->isRunning());
}

TEST(SessionRunner, StalledSourceIsDetectedAfterTheStallTimeout) {
    SessionRunnerOptions options;
    options.stallTimeoutMs = 300;
    auto f = makeRunner(options);
    QSignalSpy decisions(f.runner.get(), &SessionRunner::decisionReady);
    QSignalSpy failed(f.runner.get(), &SessionRunner::sourceFailed);
    f.runner->start();
    QTRY_VERIFY_WITH_TIMEOUT(decisions.count() >= 1, 10000);
    f.headset->injectStall(true);
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
    EXPECT_EQ(failed.first().at(0).value<Error>().code, ErrorCode::DeviceTimeout);
    const auto last = decisions.last().at(0).value<WindowDecision>();
    EXPECT_FALSE(last.decision.move);
    EXPECT_EQ(last.decision.gateReasons, std::vector<std::string>{kGateStalled});
}

TEST(SessionRunner, AStationThatFrozeWholeIsNotAStalledHeadsetButASilentOneStillIs) {
    // The whole process stops for 1.5 s (the samples stop with it, and so does the thread that
    // checks them): afterwards that silence is not blamed on the headset.
    auto f = makeRunner();
    QSignalSpy decisions(f.runner.get(), &SessionRunner::decisionReady);
    QSignalSpy failed(f.runner.get(), &SessionRunner::sourceFailed);
    f.runner->start();
    QTRY_VERIFY_WITH_TIMEOUT(decisions.count() >= 1, 10000);
    f.headset->injectStall(true);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500)); // the runner's thread too
    f.headset->injectStall(false);
    QTest::qWait(800);
    EXPECT_EQ(failed.count(), 0);
    EXPECT_TRUE(f.runner->isRunning());
    // A headset that really goes silent is still found, one stall timeout later.
    f.headset->injectStall(true);
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
    EXPECT_EQ(failed.first().at(0).value<Error>().code, ErrorCode::DeviceTimeout);
}

TEST(SessionRunner, ASourceThatCannotStartReportsWhy) {
    auto f = makeRunner();
    f.headset->injectSwitchOff();
    QSignalSpy failed(f.runner.get(), &SessionRunner::sourceFailed);
    QSignalSpy started(f.runner.get(), &SessionRunner::started);
    f.runner->start();
    ASSERT_EQ(failed.count(), 1);
    EXPECT_EQ(started.count(), 0);
    EXPECT_FALSE(f.runner->isRunning());
}

} // namespace
} // namespace neurohand::engine

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
