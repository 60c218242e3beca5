// SPDX-License-Identifier: GPL-3.0-or-later
// ExoController over a real pseudo-terminal pair: the host opens the slave with QSerialPort, the
// firmware core answers on the master from a thread (pty_device.h), so real bytes cross a tty.
#include "pty_device.h"

#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/serial_exo_link.h>

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace neurohand::test {
namespace {

using engine::ExoController;
using engine::ExoControllerOptions;
using exo::Command;

constexpr int kConnectMs = 3000;

std::unique_ptr<ExoController> makeController(PtyDevice& device,
                                              ExoControllerOptions options = {}) {
    auto link =
        std::make_unique<engine::SerialExoLink>(QString::fromStdString(device.slavePath()), 115200);
    return std::make_unique<ExoController>(std::move(link), options);
}

exo::TargetsCommand allFingers(std::uint16_t deci, std::uint16_t speedDps) {
    exo::TargetsCommand cmd;
    cmd.targetsDeci.fill(deci);
    cmd.speedDps = speedDps;
    return cmd;
}

/// Sends one command and waits for its ACK or failure; true on ACK.
template <class Send>
bool sendAndWait(ExoController& c, Send&& send, int timeoutMs = 3000) {
    QSignalSpy acked(&c, &ExoController::commandAcknowledged);
    QSignalSpy failed(&c, &ExoController::commandFailed);
    const auto queued = send();
    if (!queued) {
        ADD_FAILURE() << queued.error().message();
        return false;
    }
    const bool done =
        QTest::qWaitFor([&] { return acked.count() + failed.count() > 0; }, timeoutMs);
    if (!done) {
        ADD_FAILURE() << "no ACK or failure within " << timeoutMs << " ms";
        return false;
    }
    if (failed.count() > 0) {
        ADD_FAILURE() << failed.first().at(1).value<Error>().message();
    }
    return acked.count() > 0;
}

bool connectTo(ExoController& c) {
    QSignalSpy connected(&c, &ExoController::connected);
    const auto started = c.start();
    if (!started) {
        ADD_FAILURE() << started.error().message();
        return false;
    }
    return QTest::qWaitFor([&] { return connected.count() > 0; }, kConnectMs);
}

bool handReaches(PtyDevice& device, std::uint16_t deci, int timeoutMs) {
    return QTest::qWaitFor(
        [&] {
            const auto s = device.status();
            return std::all_of(s.anglesDeci.begin(), s.anglesDeci.end(),
                               [&](std::uint16_t a) { return a == deci; });
        },
        timeoutMs);
}

/// Checks the recorded ticks: without a live heartbeat no finger ever moved towards flexion.
void expectNoFlexionWithoutHeartbeat(const std::vector<TickRecord>& history) {
    for (std::size_t k = 1; k < history.size(); ++k) {
        if (history[k].heartbeatLive) {
            continue;
        }
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            ASSERT_LE(history[k].outputsDeg[i], history[k - 1].outputsDeg[i] + 1e-4F)
                << "finger " << i << " flexed without heartbeat at " << history[k].nowMs << " ms";
        }
    }
}

TEST(ExoControllerPty, NormalOperationConnectsMovesAndReportsStatus) {
    PtyDevice device;
    auto c = makeController(device);
    ASSERT_TRUE(connectTo(*c));
    ASSERT_TRUE(c->deviceInfo());
    EXPECT_EQ(c->deviceInfo()->protocolVersion, exo::kProtocolVersion);
    EXPECT_EQ(c->deviceInfo()->limits[4].maxDeci, 1200);
    EXPECT_EQ(c->deviceInfo()->speedCapDps, 60);
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(450, 60)); }));
    // 45° at 60 °/s plus the ramp: ~1 s.
    ASSERT_TRUE(handReaches(device, 450, 3000));
    // The host sees it through the heartbeat replies.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return c->lastStatus() && c->lastStatus()->anglesDeci[0] == 450; }, 1000));
    EXPECT_EQ(c->lastStatus()->mode, exo::DeviceMode::Active);
    EXPECT_EQ(c->lastStatus()->faults, 0);
    EXPECT_TRUE(c->lastStatus()->heartbeatLive);
    EXPECT_EQ(c->stats().retransmissions, 0U);
    EXPECT_EQ(device.parserStats().crcErrors, 0U);
    // The host refuses an unsafe command before it reaches the wire.
    const auto sentBefore = c->stats().framesSent;
    const auto unsafe = c->setTargets(allFingers(1300, 30));
    ASSERT_FALSE(unsafe);
    EXPECT_EQ(unsafe.error().code, ErrorCode::Safety);
    const auto tooFast = c->setTargets(allFingers(600, 61));
    ASSERT_FALSE(tooFast);
    EXPECT_EQ(tooFast.error().code, ErrorCode::Safety);
    EXPECT_LE(c->stats().framesSent, sentBefore + 1); // at most a heartbeat went out meanwhile
    // E-stop freezes the hand and latches.
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->emergencyStop(); }));
    const auto stopped = device.status();
    EXPECT_NE(stopped.faults & exo::kFaultEStop, 0);
    EXPECT_EQ(stopped.powerMask, 0);
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->clearEmergencyStop(); }));
    EXPECT_EQ(device.status().faults & exo::kFaultEStop, 0);
    expectNoFlexionWithoutHeartbeat(device.history());
}

TEST(ExoControllerPty, CorruptedBytesAreRetransmitted) {
    PtyDevice device({}, 7);
    ExoControllerOptions options;
    options.heartbeatIntervalMs = 25;
    options.maxRetransmissions = 8;
    auto c = makeController(device, options);
    ASSERT_TRUE(connectTo(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    device.setFaults({0.15, 0.15, 0.0, 0.0, false});
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    for (int i = 0; i < 12; ++i) {
        const std::uint16_t target = i % 2 == 0 ? 100 : 150;
        ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(target, 60)); }))
            << "command " << i;
    }
    device.setFaults({});
    ASSERT_TRUE(handReaches(device, 150, 3000));
    EXPECT_GT(c->stats().retransmissions, 0U);
    EXPECT_GT(device.parserStats().crcErrors + c->stats().crcErrors, 0U);
    EXPECT_EQ(disconnected.count(), 0);
    EXPECT_EQ(device.status().faults & exo::kFaultWatchdog, 0);
}

TEST(ExoControllerPty, DroppedFramesAreRetransmittedAfterTimeout) {
    PtyDevice device({}, 11);
    ExoControllerOptions options;
    options.heartbeatIntervalMs = 25;
    // 25 % loss each way leaves 44 % of attempts unanswered; 20 retransmissions (2 s at the
    // 100 ms ACK timeout) also ride out a device thread starved by a loaded machine.
    options.maxRetransmissions = 20;
    auto c = makeController(device, options);
    ASSERT_TRUE(connectTo(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    device.setFaults({0.0, 0.0, 0.25, 0.25, false});
    for (int i = 0; i < 12; ++i) {
        const std::uint16_t target = i % 2 == 0 ? 200 : 250;
        ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(target, 60)); }))
            << "command " << i;
    }
    device.setFaults({});
    ASSERT_TRUE(handReaches(device, 250, 3000));
    EXPECT_GT(c->stats().timeouts, 0U);
    EXPECT_GT(c->stats().retransmissions, 0U);
    EXPECT_TRUE(c->isConnected());
}

TEST(ExoControllerPty, AGarbageBurstDoesNotBreakTheLink) {
    PtyDevice device({}, 13);
    auto c = makeController(device);
    ASSERT_TRUE(connectTo(*c));
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    device.injectGarbage(2000);
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::PassiveAssist); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(300, 60)); }));
    ASSERT_TRUE(handReaches(device, 300, 3000));
    EXPECT_GT(device.parserStats().bytesDiscarded, 0U);
    EXPECT_EQ(disconnected.count(), 0);
    EXPECT_TRUE(c->isConnected());
    EXPECT_EQ(device.status().faults & exo::kFaultWatchdog, 0);
}

TEST(ExoControllerPty, PortClosedMidMovementRelaxesTheHandAndReportsTheDisconnect) {
    PtyDevice device({}, 17);
    ExoControllerOptions options;
    options.autoReconnect = false;
    auto c = makeController(device, options);
    ASSERT_TRUE(connectTo(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(1200, 30)); }));
    ASSERT_TRUE(QTest::qWaitFor([&] { return device.status().anglesDeci[0] > 200; }, 3000));
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    device.closeMaster(); // the cable is pulled mid-flexion
    ASSERT_TRUE(QTest::qWaitFor([&] { return disconnected.count() > 0; }, 3000));
    EXPECT_FALSE(c->isConnected());
    // The hand relaxes to fully open (≤ ~60° at 30 °/s: ~2 s after the 250 ms watchdog).
    ASSERT_TRUE(handReaches(device, 0, 5000));
    const auto s = device.status();
    EXPECT_NE(s.faults & exo::kFaultWatchdog, 0);
    EXPECT_FALSE(s.heartbeatLive);
    expectNoFlexionWithoutHeartbeat(device.history());
    const auto notConnected = c->setTargets(allFingers(100, 30));
    ASSERT_FALSE(notConnected);
    EXPECT_EQ(notConnected.error().code, ErrorCode::DeviceNotFound);
}

TEST(ExoControllerPty, HostClosingThePortMidMovementRelaxesTheHand) {
    PtyDevice device({}, 19);
    auto c = makeController(device);
    ASSERT_TRUE(connectTo(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(1200, 30)); }));
    ASSERT_TRUE(QTest::qWaitFor([&] { return device.status().anglesDeci[0] > 200; }, 3000));
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    c->stop(); // orderly: SET_MODE idle, then the port closes and heartbeats stop
    EXPECT_EQ(disconnected.count(), 1);
    ASSERT_TRUE(handReaches(device, 0, 5000));
    const auto s = device.status();
    EXPECT_EQ(s.mode, exo::DeviceMode::Idle);
    EXPECT_FALSE(s.heartbeatLive);
    EXPECT_EQ(s.faults, 0); // relaxed by the idle command, not by a watchdog trip
    expectNoFlexionWithoutHeartbeat(device.history());
}

TEST(ExoControllerPty, HeartbeatLossTripsTheWatchdogAndTheHostSeesTheFault) {
    PtyDevice device({}, 23);
    auto c = makeController(device);
    ASSERT_TRUE(connectTo(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(600, 60)); }));
    ASSERT_TRUE(QTest::qWaitFor([&] { return device.status().anglesDeci[0] > 200; }, 3000));
    QSignalSpy faults(c.get(), &ExoController::faultsRaised);
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    LinkFaults deaf;
    deaf.deafen = true;
    device.setFaults(deaf); // host → device direction dead: no heartbeat arrives
    // The device reports the watchdog on its own (unsolicited status), the host sees it.
    ASSERT_TRUE(QTest::qWaitFor([&] { return faults.count() > 0; }, 2000));
    EXPECT_NE(faults.first().at(0).value<std::uint16_t>() & exo::kFaultWatchdog, 0);
    device.setFaults({}); // heartbeats arrive again
    // The fault is latched: the hand keeps relaxing to open although heartbeats are back.
    ASSERT_TRUE(handReaches(device, 0, 5000));
    EXPECT_TRUE(device.status().heartbeatLive);
    EXPECT_EQ(disconnected.count(), 0); // a short loss does not drop the connection
    expectNoFlexionWithoutHeartbeat(device.history());
    // Motion stays refused until the host clears the latched fault.
    QSignalSpy failed(c.get(), &ExoController::commandFailed);
    ASSERT_TRUE(c->setMode(exo::DeviceMode::Active));
    ASSERT_TRUE(c->setTargets(allFingers(300, 60)));
    ASSERT_TRUE(QTest::qWaitFor([&] { return failed.count() > 0; }, 2000));
    EXPECT_EQ(failed.last().at(1).value<Error>().code, ErrorCode::Safety);
    EXPECT_EQ(device.status().anglesDeci[0], 0);
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->clearFaults(); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(300, 60)); }));
    ASSERT_TRUE(handReaches(device, 300, 3000));
}

TEST(ExoControllerPty, ASilentDeviceIsDisconnectedAndReconnectedWhenItAnswersAgain) {
    PtyDevice device({}, 29);
    ExoControllerOptions options;
    options.linkTimeoutMs = 500;
    options.reconnectIntervalMs = 200;
    auto c = makeController(device, options);
    ASSERT_TRUE(connectTo(*c));
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    QSignalSpy connected(c.get(), &ExoController::connected);
    LinkFaults silent;
    silent.deafen = true;
    silent.dropOutbound = 1.0;
    device.setFaults(silent); // the board hangs: nothing in, nothing out
    ASSERT_TRUE(QTest::qWaitFor([&] { return disconnected.count() > 0; }, 3000));
    EXPECT_FALSE(c->isConnected());
    device.setFaults({});
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.count() > 0; }, 5000));
    EXPECT_TRUE(c->isConnected());
    EXPECT_GE(c->stats().reconnects, 1U);
    // The link works again, and the device is idle and relaxed (watchdog not latched: idle).
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(100, 60)); }));
    ASSERT_TRUE(handReaches(device, 100, 3000));
}

TEST(ExoControllerPty, AHostThatStallsLongerThanTheLinkTimeoutKeepsTheLink) {
    PtyDevice device({}, 31);
    ExoControllerOptions options;
    options.linkTimeoutMs = 1000;
    auto c = makeController(device, options);
    ASSERT_TRUE(connectTo(*c));
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    // This thread does not run for 1.6 s (an overloaded station): no heartbeat goes out. The
    // device sends nothing unasked meanwhile (its outbound frames are dropped, so none can be
    // waiting to be read when the thread wakes); it answers again as soon as it is asked.
    LinkFaults mute;
    mute.dropOutbound = 1.0;
    device.setFaults(mute);
    std::this_thread::sleep_for(std::chrono::milliseconds(1600));
    device.setFaults({});
    QTest::qWait(300);
    EXPECT_EQ(disconnected.count(), 0);
    EXPECT_TRUE(c->isConnected());
    EXPECT_GE(c->stats().hostStalls, 1U);
    // The link works at once, and a device that really goes silent afterwards is still found.
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    LinkFaults silent;
    silent.deafen = true;
    silent.dropOutbound = 1.0;
    device.setFaults(silent);
    ASSERT_TRUE(QTest::qWaitFor([&] { return disconnected.count() > 0; }, 3000));
    EXPECT_FALSE(c->isConnected());
}

} // namespace
} // namespace neurohand::test

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
