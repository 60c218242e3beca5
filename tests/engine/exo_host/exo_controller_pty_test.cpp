// SPDX-License-Identifier: GPL-3.0-or-later
// ExoController over a real pseudo-terminal pair: the host opens the slave with QSerialPort, the
// firmware core answers on the master from a thread (pty_device.h), so real bytes cross a tty.
#include "pty_device.h"

#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/serial_exo_link.h>
#include <neurohand/engine/exo/frame.h>

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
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

/// Waits until heartbeats newer than now have been answered: a CLEAR_* needs a heartbeat that
/// arrived after the latest latch (docs/exo-protocol.md, CLEAR_ESTOP and CLEAR_FAULTS).
bool heartbeatAnswered(ExoController& c) {
    const auto before = c.stats().heartbeatsSent;
    QSignalSpy statuses(&c, &ExoController::statusReceived);
    return QTest::qWaitFor(
        [&] { return c.stats().heartbeatsSent >= before + 2 && statuses.count() >= 2; }, 2000);
}

/// Connects and powers the servos at the open angle (as after the therapist's confirmation).
bool connectAndPowerOn(ExoController& c) {
    return connectTo(c) && sendAndWait(c, [&] { return c.powerOnOpen(); });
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

/// Checks the recorded ticks: an unpowered servo's output never changed.
void expectNoOutputChangeWhileUnpowered(const std::vector<TickRecord>& history) {
    for (std::size_t k = 1; k < history.size(); ++k) {
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            const auto bit = static_cast<std::uint8_t>(1U << i);
            if ((history[k].powerMask & bit) == 0 && (history[k - 1].powerMask & bit) == 0) {
                ASSERT_EQ(history[k].outputsDeg[i], history[k - 1].outputsDeg[i])
                    << "finger " << i << " output changed while unpowered at " << history[k].nowMs
                    << " ms";
            }
        }
    }
}

/// Commands of `frames` received at or after `from`.
int countReceived(const std::vector<ReceivedFrame>& frames, Command command,
                  std::chrono::steady_clock::time_point from = {}) {
    return static_cast<int>(std::count_if(frames.begin(), frames.end(), [&](const auto& f) {
        return f.command == command && f.at >= from;
    }));
}

/// A controller on `path` that reports a failed connection instead of trying again.
std::unique_ptr<ExoController> controllerWithoutReconnect(const std::string& path) {
    ExoControllerOptions options;
    options.autoReconnect = false;
    return std::make_unique<ExoController>(
        std::make_unique<engine::SerialExoLink>(QString::fromStdString(path), 115200), options);
}

/// A device that answers every HELLO with one NACK code (what another firmware, or a corrupted
/// line, might do), over a real pty; it records the HELLOs' seqs and arrival times.
class RefusingDevice {
public:
    explicit RefusingDevice(exo::NackCode code)
        : m_code(code) {
        const RawPty pty = openRawPty();
        m_master = pty.master;
        m_slave = pty.slave;
        m_path = pty.slavePath;
        m_thread = std::jthread([this](const std::stop_token& stop) { run(stop); });
    }
    ~RefusingDevice() {
        m_thread.request_stop();
        m_thread.join();
        ::close(m_master);
        ::close(m_slave);
    }
    RefusingDevice(const RefusingDevice&) = delete;
    RefusingDevice& operator=(const RefusingDevice&) = delete;
    [[nodiscard]] const std::string& path() const { return m_path; }
    [[nodiscard]] std::vector<std::pair<std::uint8_t, std::chrono::steady_clock::time_point>>
    hellos() {
        std::lock_guard lock(m_mutex);
        return m_hellos;
    }

private:
    void run(const std::stop_token& stop) {
        exo::FrameParser parser;
        std::uint8_t buffer[256];
        while (!stop.stop_requested()) {
            const ssize_t n = ::read(m_master, buffer, sizeof buffer);
            if (n <= 0) {
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
                continue;
            }
            parser.parse(buffer, static_cast<std::size_t>(n),
                         [this](exo::ParseStatus status, const exo::Frame& frame) {
                             if (status != exo::ParseStatus::Frame ||
                                 frame.command != static_cast<std::uint8_t>(Command::Hello)) {
                                 return;
                             }
                             {
                                 std::lock_guard lock(m_mutex);
                                 m_hellos.emplace_back(frame.seq, std::chrono::steady_clock::now());
                             }
                             const std::uint8_t payload[2] = {frame.command,
                                                              static_cast<std::uint8_t>(m_code)};
                             std::uint8_t out[exo::kMaxFrameSize];
                             const std::size_t size = exo::encodeFrame(
                                 frame.seq, static_cast<std::uint8_t>(Command::Nack), payload,
                                 sizeof payload, out, sizeof out);
                             (void)::write(m_master, out, size);
                         });
        }
    }
    exo::NackCode m_code;
    int m_master = -1;
    int m_slave = -1;
    std::string m_path;
    std::mutex m_mutex;
    std::vector<std::pair<std::uint8_t, std::chrono::steady_clock::time_point>> m_hellos;
    std::jthread m_thread;
};

TEST(ExoControllerPty, AHelloRefusedOtherThanForItsVersionFailsTheConnectionNamingTheCode) {
    // It had been dropped: four HELLOs 300 ms apart, then "no HELLO reply" for a device that
    // did reply.
    RefusingDevice device(exo::NackCode::BadLength);
    auto controllerPtr = controllerWithoutReconnect(device.path());
    ExoController& controller = *controllerPtr;
    QSignalSpy failed(&controller, &ExoController::connectionFailed);
    const auto started = std::chrono::steady_clock::now();
    ASSERT_TRUE(controller.start());
    ASSERT_TRUE(failed.wait(kConnectMs));
    const auto tookMs = std::chrono::duration_cast<std::chrono::milliseconds>(
                            std::chrono::steady_clock::now() - started)
                            .count();
    const auto error = failed.at(0).at(0).value<Error>();
    EXPECT_NE(error.detail.find("refused HELLO with bad-length"), std::string::npos)
        << error.detail;
    EXPECT_LT(tookMs, 250) << "waited for the HELLO timeout";
    EXPECT_EQ(device.hellos().size(), 1U);
}

TEST(ExoControllerPty, AHelloThatArrivedCorruptedIsSaidAgainAtOnceWithANewSeq) {
    RefusingDevice device(exo::NackCode::BadCrc);
    auto controllerPtr = controllerWithoutReconnect(device.path());
    ExoController& controller = *controllerPtr;
    QSignalSpy failed(&controller, &ExoController::connectionFailed);
    ASSERT_TRUE(controller.start());
    ASSERT_TRUE(QTest::qWaitFor([&device] { return device.hellos().size() >= 2; }, 250));
    const auto hellos = device.hellos();
    EXPECT_NE(hellos[0].first, hellos[1].first);
    // Far sooner than the 300 ms HELLO timeout.
    EXPECT_LT(
        std::chrono::duration_cast<std::chrono::milliseconds>(hellos[1].second - hellos[0].second)
            .count(),
        150);
    // Within the usual number of attempts, and then the connection fails as unanswered.
    ASSERT_TRUE(failed.wait(kConnectMs));
    EXPECT_EQ(device.hellos().size(), 4U);
}

TEST(ExoControllerPty, NormalOperationConnectsMovesAndReportsStatus) {
    PtyDevice device;
    auto c = makeController(device);
    ASSERT_TRUE(connectAndPowerOn(*c));
    ASSERT_TRUE(c->deviceInfo());
    EXPECT_EQ(c->deviceInfo()->protocolVersion, exo::kProtocolVersion);
    EXPECT_EQ(c->deviceInfo()->firmwareVersion, exo::kFirmwareVersion);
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
    // Too early (no heartbeat since the e-stop yet) or not, the clear only succeeds after one.
    ASSERT_TRUE(heartbeatAnswered(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->clearEmergencyStop(); }));
    EXPECT_EQ(device.status().faults & exo::kFaultEStop, 0);
    EXPECT_EQ(device.status().powerMask, 0); // cleared, not re-powered
    expectNoFlexionWithoutHeartbeat(device.history());
    expectNoOutputChangeWhileUnpowered(device.history());
}

TEST(ExoControllerPty, CorruptedBytesAreRetransmitted) {
    PtyDevice device({}, 7);
    ExoControllerOptions options;
    options.heartbeatIntervalMs = 25;
    options.maxRetransmissions = 8;
    auto c = makeController(device, options);
    ASSERT_TRUE(connectAndPowerOn(*c));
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
    ASSERT_TRUE(connectAndPowerOn(*c));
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
    ASSERT_TRUE(connectAndPowerOn(*c));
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
    ASSERT_TRUE(connectAndPowerOn(*c));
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
    ASSERT_TRUE(connectAndPowerOn(*c));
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
    ASSERT_TRUE(connectAndPowerOn(*c));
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
    ASSERT_TRUE(connectAndPowerOn(*c));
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

TEST(ExoControllerPty, ASecondOpenOfTheHandsPortIsRefusedSayingWhy) {
    // A second program (or a second controller) on the same hand: Qt's port lock refuses it,
    // and the error says so instead of "No error".
    PtyDevice device({}, 43);
    engine::SerialExoLink first(QString::fromStdString(device.slavePath()));
    ASSERT_TRUE(first.open());
    engine::SerialExoLink second(QString::fromStdString(device.slavePath()));
    const auto opened = second.open();
    ASSERT_FALSE(opened);
    EXPECT_EQ(opened.error().code, ErrorCode::DeviceBusy);
    EXPECT_EQ(opened.error().detail.find("No error"), std::string::npos) << opened.error().detail;
    EXPECT_NE(opened.error().detail.find("another program may be using the hand"),
              std::string::npos)
        << opened.error().detail;
    first.close();
    EXPECT_TRUE(second.open()); // free again once the first lets go
}

TEST(ExoControllerPty, AControllerRefusedByAnotherProgramsLockDoesNotWaitToTakeTheHandOver) {
    // A pulled cable is retried; a port that another program holds is not: retrying would hand
    // this controller the hand, unattended, the moment the other program lets go.
    PtyDevice device({}, 44);
    engine::SerialExoLink other(QString::fromStdString(device.slavePath()));
    ASSERT_TRUE(other.open());
    ExoControllerOptions options;
    options.reconnectIntervalMs = 100;
    auto c = makeController(device, options);
    const auto started = c->start();
    ASSERT_FALSE(started);
    EXPECT_EQ(started.error().code, ErrorCode::DeviceBusy) << started.error().message();
    EXPECT_EQ(c->state(), ExoController::State::Stopped);
    other.close();
    QTest::qWait(600); // six reconnect periods
    EXPECT_EQ(c->state(), ExoController::State::Stopped);
    EXPECT_TRUE(device.received().empty()) << device.received().size() << " frames reached it";
}

TEST(ExoControllerPty, ALinkThatStopsAnsweringIsToldToRelaxWhenItIsDeclaredLost) {
    // The device still hears the host but its replies no longer arrive (a broken TX wire):
    // heartbeats keep its watchdog fed, so the host's goodbye is what relaxes the hand.
    PtyDevice device({}, 41);
    ExoControllerOptions options;
    options.linkTimeoutMs = 500;
    options.autoReconnect = false;
    auto c = makeController(device, options);
    ASSERT_TRUE(connectTo(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    LinkFaults mute;
    mute.dropOutbound = 1.0;
    device.setFaults(mute);
    ASSERT_TRUE(QTest::qWaitFor([&] { return disconnected.count() > 0; }, 3000));
    // The goodbye was written before `disconnected`; the device's thread reads it on its own.
    EXPECT_TRUE(
        QTest::qWaitFor([&] { return device.status().mode == exo::DeviceMode::Idle; }, 1000));
    const auto frames = device.received();
    ASSERT_FALSE(frames.empty());
    EXPECT_EQ(frames.back().command, exo::Command::SetMode);
    // Idle, not a watchdog trip: nothing latched for the therapist to clear.
    QTest::qWait(400);
    EXPECT_EQ(device.status().faults & exo::kFaultWatchdog, 0);
}

TEST(ExoControllerPty, ConnectedFollowsTheFirstStatusAndTheControllerNeverPowersOrClears) {
    PtyDevice device({}, 37);
    auto c = makeController(device);
    bool statusInSlot = false;
    std::uint32_t bootInSlot = 0;
    QObject::connect(c.get(), &ExoController::connected, c.get(), [&] {
        statusInSlot = c->lastStatus().has_value();
        bootInSlot = c->lastStatus() ? c->lastStatus()->boot.counter : 0;
    });
    ASSERT_TRUE(connectTo(*c));
    EXPECT_TRUE(statusInSlot);
    EXPECT_EQ(bootInSlot, c->deviceInfo()->boot.counter);
    EXPECT_EQ(c->lastStatus()->powerMask, 0); // boots unpowered
    EXPECT_EQ(c->lastStatus()->motion, exo::MotionState::Unpowered);
    QTest::qWait(300); // heartbeats run; nothing else may go out by itself
    const auto frames = device.received();
    EXPECT_EQ(countReceived(frames, Command::PowerOn), 0);
    EXPECT_EQ(countReceived(frames, Command::ClearEStop), 0);
    EXPECT_EQ(countReceived(frames, Command::ClearFaults), 0);
    EXPECT_GT(countReceived(frames, Command::Heartbeat), 3);
    EXPECT_EQ(device.status().powerMask, 0);
    // Targets before POWER_ON: refused by the device as a safety error, nothing moves.
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    QSignalSpy failed(c.get(), &ExoController::commandFailed);
    ASSERT_TRUE(c->setTargets(allFingers(300, 60)));
    ASSERT_TRUE(QTest::qWaitFor([&] { return failed.count() > 0; }, 2000));
    EXPECT_EQ(failed.first().at(0).value<Command>(), Command::SetTargets);
    EXPECT_EQ(failed.first().at(1).value<Error>().code, ErrorCode::Safety);
    // A power-on angle outside the limits never reaches the wire.
    std::array<std::uint16_t, exo::kFingerCount> bad{};
    bad.fill(1300);
    const auto refused = c->powerOn(bad);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, ErrorCode::Safety);
    // After POWER_ON the accepted targets are reported.
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->powerOnOpen(); }));
    QSignalSpy targets(c.get(), &ExoController::targetsAcknowledged);
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(300, 60)); }));
    ASSERT_EQ(targets.count(), 1);
    EXPECT_EQ(targets.first().at(0).value<exo::TargetsCommand>().targetsDeci[2], 300);
    ASSERT_TRUE(handReaches(device, 300, 3000));
    EXPECT_EQ(device.maxPowerOnJumpDeci(), 0);
}

TEST(ExoControllerPty, EStopThenTheFingerMovedByHandThenClearDoesNotJump) {
    PtyDevice device({}, 41);
    auto c = makeController(device);
    ASSERT_TRUE(connectAndPowerOn(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(300, 60)); }));
    ASSERT_TRUE(handReaches(device, 300, 3000));
    QSignalSpy faults(c.get(), &ExoController::faultsChanged);
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->emergencyStop(); }));
    ASSERT_EQ(device.status().powerMask, 0);
    // The limp fingers are moved by hand while unpowered.
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        device.moveFingerByHand(i, static_cast<std::uint16_t>(50 + 50 * i));
    }
    ASSERT_TRUE(heartbeatAnswered(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->clearEmergencyStop(); }));
    QTest::qWait(200);
    auto s = device.status();
    EXPECT_EQ(s.faults & exo::kFaultEStop, 0);
    EXPECT_EQ(s.powerMask, 0);
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        EXPECT_EQ(s.anglesDeci[i], 300) << "output changed by the clear, finger " << i;
    }
    // The host saw the e-stop bit appear and vanish.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            for (const auto& args : faults) {
                if ((args.at(0).value<std::uint16_t>() & exo::kFaultEStop) != 0 &&
                    (args.at(1).value<std::uint16_t>() & exo::kFaultEStop) == 0) {
                    return true;
                }
            }
            return false;
        },
        1000));
    // Re-powered where the fingers are (the therapist confirmed): no jump, then a normal ramp.
    std::array<std::uint16_t, exo::kFingerCount> at{};
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        at[i] = device.handAngleDeci(i);
    }
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->powerOn(at); }));
    EXPECT_EQ(device.maxPowerOnJumpDeci(), 0);
    s = device.status();
    EXPECT_EQ(s.powerMask, 0x1F);
    EXPECT_EQ(s.anglesDeci[4], 250);
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(0, 60)); }));
    ASSERT_TRUE(handReaches(device, 0, 3000));
    expectNoOutputChangeWhileUnpowered(device.history());
    // No tick moved a finger faster than the cap (60 °/s; 10 ms ticks, late ones at most 50 ms).
    const auto h = device.history();
    for (std::size_t k = 1; k < h.size(); ++k) {
        const float dtS = static_cast<float>(std::min<std::uint32_t>(h[k].nowMs - h[k - 1].nowMs,
                                                                     exo::kMaxTickStepMs)) /
                          1000.0F;
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            if ((h[k - 1].powerMask & (1U << i)) != 0) {
                ASSERT_LE(std::fabs(h[k].outputsDeg[i] - h[k - 1].outputsDeg[i]),
                          60.0F * dtS + 0.01F)
                    << "finger " << i << " at " << h[k].nowMs << " ms";
            }
        }
    }
}

TEST(ExoControllerPty, AResetMidSessionIsReportedAsARestartAndLeavesTheHandUnpowered) {
    PtyDevice device({}, 43);
    auto c = makeController(device);
    ASSERT_TRUE(connectAndPowerOn(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setMode(exo::DeviceMode::Active); }));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->setTargets(allFingers(450, 60)); }));
    ASSERT_TRUE(handReaches(device, 450, 3000));
    const auto bootBefore = c->deviceInfo()->boot;
    QSignalSpy restarted(c.get(), &ExoController::deviceRestarted);
    QSignalSpy connected(c.get(), &ExoController::connected);
    QSignalSpy disconnected(c.get(), &ExoController::disconnected);
    const auto resetAt = std::chrono::steady_clock::now();
    device.simulateReset(exo::ResetCause::Watchdog); // the task watchdog mid-flexion
    ASSERT_TRUE(QTest::qWaitFor([&] { return restarted.count() > 0; }, 2000));
    EXPECT_TRUE(restarted.first().at(0).toString().contains(QStringLiteral("restarted")));
    EXPECT_TRUE(restarted.first().at(0).toString().contains(QStringLiteral("watchdog")))
        << restarted.first().at(0).toString().toStdString();
    // The controller re-handshakes by itself and reports the new boot at connect.
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.count() > 0; }, 2000));
    EXPECT_EQ(restarted.count(), 1);
    EXPECT_EQ(disconnected.count(), 0);
    EXPECT_NE(c->deviceInfo()->boot, bootBefore);
    EXPECT_EQ(c->deviceInfo()->boot.counter, bootBefore.counter + 1);
    EXPECT_EQ(c->deviceInfo()->resetCause, exo::ResetCause::Watchdog);
    EXPECT_EQ(c->lastStatus()->powerMask, 0);
    // The hand was not snapped open: unpowered, it stays where the reset left it.
    QTest::qWait(300);
    EXPECT_EQ(device.status().powerMask, 0);
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        EXPECT_EQ(device.handAngleDeci(i), 450);
    }
    const auto after = device.received();
    EXPECT_EQ(countReceived(after, Command::PowerOn, resetAt), 0);
    EXPECT_EQ(countReceived(after, Command::ClearEStop, resetAt), 0);
    EXPECT_EQ(countReceived(after, Command::ClearFaults, resetAt), 0);
    EXPECT_GE(countReceived(after, Command::Hello, resetAt), 1);
}

TEST(ExoControllerPty, AResetWhileLatchedStaysLatchedAndTheNextConnectionSeesIt) {
    PtyDevice device({}, 47);
    ExoControllerOptions options;
    options.autoReconnect = false;
    auto c = makeController(device, options);
    ASSERT_TRUE(connectAndPowerOn(*c));
    ASSERT_TRUE(sendAndWait(*c, [&] { return c->emergencyStop(); }));
    c->stop();
    device.simulateReset(exo::ResetCause::PowerOn);
    QSignalSpy restarted(c.get(), &ExoController::deviceRestarted);
    std::uint16_t faultsAtConnect = 0;
    QObject::connect(c.get(), &ExoController::connected, c.get(),
                     [&] { faultsAtConnect = c->lastStatus()->faults; });
    ASSERT_TRUE(connectTo(*c));
    EXPECT_NE(faultsAtConnect & exo::kFaultEStop, 0);
    EXPECT_EQ(c->lastStatus()->powerMask, 0);
    // Between two connections of this controller: reported too.
    ASSERT_EQ(restarted.count(), 1);
    EXPECT_TRUE(restarted.first().at(0).toString().contains(QStringLiteral("power-on")));
}

TEST(ExoControllerPty, AnEStopRequestedWhileTheCallerBlocksReachesTheWireAtOnce) {
    PtyDevice device({}, 53);
    QThread worker;
    worker.setObjectName(QStringLiteral("exo"));
    auto* c = makeController(device).release();
    c->moveToThread(&worker);
    QObject::connect(&worker, &QThread::finished, c, &QObject::deleteLater);
    QObject context;
    std::atomic<bool> connected{false};
    QObject::connect(c, &ExoController::connected, &context, [&] { connected = true; });
    worker.start();
    QMetaObject::invokeMethod(
        c, [c] { (void)c->start(); }, Qt::QueuedConnection);
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.load(); }, kConnectMs));
    const auto requested = std::chrono::steady_clock::now();
    c->requestEmergencyStop(); // from the main thread, which now blocks
    std::this_thread::sleep_for(std::chrono::seconds(2));
    const auto frames = device.received();
    const auto it = std::find_if(frames.begin(), frames.end(), [&](const ReceivedFrame& f) {
        return f.command == Command::EStop && f.at >= requested;
    });
    ASSERT_NE(it, frames.end()) << "no ESTOP frame reached the device";
    const auto latencyMs = std::chrono::duration<double, std::milli>(it->at - requested).count();
    std::printf("e-stop request to far end: %.2f ms\n", latencyMs);
    EXPECT_LT(latencyMs, 50.0);
    EXPECT_NE(device.status().faults & exo::kFaultEStop, 0);
    worker.quit();
    worker.wait();
}
} // namespace
} // namespace neurohand::test

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
