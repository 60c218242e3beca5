// SPDX-License-Identifier: GPL-3.0-or-later
// ExoController against the in-process simulated exoskeleton (the same firmware core).
#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/simulated_exo.h>
#include <neurohand/engine/exo/frame.h>
#include <neurohand/engine/exo/modes.h>

#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

namespace neurohand::test {
namespace {

namespace exo = neurohand::engine::exo;
using engine::ExoController;

std::int64_t nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// A device that answers any HELLO with the same HELLO_REPLY payload (by default a version-1
/// device's 33 bytes) and says nothing else; optionally every HEARTBEAT with one STATUS, and
/// every other command with NACK BAD_CRC (a line that corrupts everything but heartbeats).
class FixedHelloReplyLink final : public engine::ExoLink {
public:
    explicit FixedHelloReplyLink(std::vector<std::uint8_t> reply = {1, 1, 0, 0, 5, 0, 0, 0, 0,
                                                                    0, 0, 0, 0, 0, 0, 0, 0, 0,
                                                                    0, 0, 0, 0, 0, 0, 0, 0, 0,
                                                                    0, 0, 0, 0, 0, 0})
        : m_reply(std::move(reply)) {}
    /// Also answers every HEARTBEAT with a STATUS of this payload.
    FixedHelloReplyLink(std::vector<std::uint8_t> reply, std::vector<std::uint8_t> status)
        : m_reply(std::move(reply))
        , m_status(std::move(status)) {}
    Result<void> open() override {
        m_open = true;
        return {};
    }
    void close() override { m_open = false; }
    [[nodiscard]] bool isOpen() const override { return m_open; }
    Result<void> write(const QByteArray& bytes) override {
        m_parser.parse(
            reinterpret_cast<const std::uint8_t*>(bytes.constData()),
            static_cast<std::size_t>(bytes.size()),
            [this](exo::ParseStatus s, const exo::Frame& f) {
                if (s != exo::ParseStatus::Frame) {
                    return;
                }
                const bool hello = f.command == static_cast<std::uint8_t>(exo::Command::Hello);
                const bool heartbeat =
                    f.command == static_cast<std::uint8_t>(exo::Command::Heartbeat);
                std::vector<std::uint8_t> payload;
                exo::Command reply = exo::Command::Nack;
                if (hello) {
                    payload = m_reply;
                    reply = exo::Command::HelloReply;
                } else if (heartbeat && !m_status.empty()) {
                    payload = m_status;
                    reply = exo::Command::Status;
                } else if (nackEverythingElse) {
                    payload = {f.command, static_cast<std::uint8_t>(exo::NackCode::BadCrc)};
                } else {
                    return;
                }
                std::uint8_t frame[exo::kMaxFrameSize];
                const auto n =
                    exo::encodeFrame(f.seq, static_cast<std::uint8_t>(reply), payload.data(),
                                     payload.size(), frame, sizeof frame);
                const QByteArray out(reinterpret_cast<const char*>(frame),
                                     static_cast<qsizetype>(n));
                QMetaObject::invokeMethod(
                    this, [this, out] { Q_EMIT bytesReceived(out); }, Qt::QueuedConnection);
            });
        return {};
    }
    [[nodiscard]] QString description() const override { return QStringLiteral("v1 device"); }
    bool nackEverythingElse = false;

private:
    std::vector<std::uint8_t> m_reply;
    std::vector<std::uint8_t> m_status;
    exo::FrameParser m_parser;
    bool m_open = false;
};

/// A version-2 device's HELLO_REPLY payload and a STATUS payload of the same boot.
std::pair<std::vector<std::uint8_t>, std::vector<std::uint8_t>> versionTwoReplies() {
    exo::DeviceInfo info;
    std::vector<std::uint8_t> reply(exo::kDeviceInfoSize);
    exo::encodeDeviceInfo(info, reply.data());
    exo::DeviceStatus status;
    status.boot = info.boot;
    std::vector<std::uint8_t> bytes(exo::kStatusSize);
    exo::encodeStatus(status, bytes.data());
    return {reply, bytes};
}

/// The message of the connectionFailed a controller on `link` reports.
std::string connectFailure(std::unique_ptr<engine::ExoLink> link) {
    engine::ExoControllerOptions options;
    options.autoReconnect = false;
    ExoController c(std::move(link), options);
    QSignalSpy failed(&c, &ExoController::connectionFailed);
    EXPECT_TRUE(c.start());
    EXPECT_TRUE(QTest::qWaitFor([&] { return failed.count() > 0; }, 2000));
    EXPECT_FALSE(c.isConnected());
    return failed.isEmpty() ? std::string() : failed.first().at(0).value<Error>().detail;
}

TEST(SimulatedExo, AVersionOneDeviceIsRefusedWithAnUpdateMessage) {
    engine::ExoControllerOptions options;
    options.autoReconnect = false;
    ExoController c(std::make_unique<FixedHelloReplyLink>(), options);
    QSignalSpy failed(&c, &ExoController::connectionFailed);
    QSignalSpy connected(&c, &ExoController::connected);
    ASSERT_TRUE(c.start());
    ASSERT_TRUE(QTest::qWaitFor([&] { return failed.count() > 0; }, 2000));
    const auto error = failed.first().at(0).value<Error>();
    EXPECT_EQ(error.code, ErrorCode::InvalidInput);
    EXPECT_NE(error.detail.find("version 1"), std::string::npos) << error.detail;
    EXPECT_NE(error.detail.find("update the exoskeleton firmware"), std::string::npos)
        << error.detail;
    EXPECT_EQ(connected.count(), 0);
    EXPECT_FALSE(c.isConnected());
}

TEST(SimulatedExo, AnIncompatibleHelloReplyIsRefusedNamingWhatDoesNotFit) {
    exo::DeviceInfo info;
    std::vector<std::uint8_t> reply(exo::kDeviceInfoSize);
    exo::encodeDeviceInfo(info, reply.data());
    reply[4] = 4; // four fingers
    auto detail = connectFailure(std::make_unique<FixedHelloReplyLink>(reply));
    EXPECT_NE(detail.find("reports 4 fingers; this NeuroHand needs 5"), std::string::npos)
        << detail;
    reply.resize(40); // neither version 1's 33 bytes nor version 2's 45
    detail = connectFailure(std::make_unique<FixedHelloReplyLink>(reply));
    EXPECT_NE(detail.find("HELLO_REPLY of 40 bytes; protocol version 2 has 45"), std::string::npos)
        << detail;
}

TEST(SimulatedExo, ADeviceWhoseStatusCannotBeReadIsRefusedNamingTheField) {
    // Not "no HELLO reply": the device answers, but with a motion value protocol 2 lacks.
    auto [reply, bytes] = versionTwoReplies();
    bytes[23] = 5;
    const auto detail = connectFailure(std::make_unique<FixedHelloReplyLink>(reply, bytes));
    EXPECT_NE(detail.find("STATUS frames this host cannot read (motion 5 at offset 23"),
              std::string::npos)
        << detail;
}

TEST(SimulatedExo, ACommandEveryCopyOfWhichArrivesCorruptedSaysSo) {
    auto [reply, bytes] = versionTwoReplies();
    auto link = std::make_unique<FixedHelloReplyLink>(reply, bytes);
    link->nackEverythingElse = true;
    engine::ExoControllerOptions options;
    options.autoReconnect = false;
    ExoController c(std::move(link), options);
    QSignalSpy connected(&c, &ExoController::connected);
    QSignalSpy failed(&c, &ExoController::commandFailed);
    ASSERT_TRUE(c.start());
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.count() > 0; }, 3000));
    ASSERT_TRUE(c.setMode(exo::DeviceMode::Idle));
    ASSERT_TRUE(QTest::qWaitFor([&] { return failed.count() > 0; }, 3000));
    const auto error = failed.first().at(1).value<Error>();
    EXPECT_NE(error.detail.find("reported corrupted (BAD_CRC): check the cable"), std::string::npos)
        << error.detail;
}

TEST(SimulatedExo, MakeExoLinkGivesTheSimulatedHandForTheNameSimulated) {
    const auto link = engine::makeExoLink(QStringLiteral("simulated"));
    EXPECT_EQ(link->description(), QStringLiteral("simulated"));
    const auto serial = engine::makeExoLink(QStringLiteral("/dev/does-not-exist"));
    const auto opened = serial->open();
    ASSERT_FALSE(opened);
    EXPECT_EQ(opened.error().code, ErrorCode::DeviceNotFound);
}

TEST(SimulatedExo, ActiveModeDecisionsCloseAndOpenTheSimulatedHand) {
    auto link = std::make_unique<engine::SimulatedExoLink>();
    auto* sim = link.get();
    ExoController c(std::move(link));
    QSignalSpy connected(&c, &ExoController::connected);
    ASSERT_TRUE(c.start());
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.count() > 0; }, 2000));
    QSignalSpy acked(&c, &ExoController::commandAcknowledged);
    EXPECT_EQ(c.lastStatus()->powerMask, 0); // like the real device: boots unpowered
    ASSERT_TRUE(c.powerOnOpen());
    ASSERT_TRUE(c.setMode(exo::DeviceMode::Active));
    ASSERT_TRUE(QTest::qWaitFor([&] { return acked.count() == 2; }, 1000));
    EXPECT_EQ(sim->maxPowerOnJumpDeci(), 0);

    exo::ActiveMode mode(exo::HandLimits::fromDeviceInfo(*c.deviceInfo()),
                         {100'000'000, 50.0, 60.0});
    const std::int64_t t0 = nowNs();
    engine::Decision move{true, 0.95, t0, {}};
    EXPECT_FALSE(mode.onDecision(move, t0));
    const auto close = mode.onDecision(move, t0 + 150'000'000);
    ASSERT_TRUE(close);
    ASSERT_TRUE(c.setTargets(*close));
    // 50 % of 120° = 60° at 60 °/s: ~1.25 s.
    ASSERT_TRUE(QTest::qWaitFor([&] { return sim->core().outputDeci(0) == 600; }, 3000));
    engine::Decision rest{false, 0.05, t0, {}};
    EXPECT_FALSE(mode.onDecision(rest, t0 + 200'000'000));
    const auto open = mode.onDecision(rest, t0 + 400'000'000);
    ASSERT_TRUE(open);
    ASSERT_TRUE(c.setTargets(*open));
    ASSERT_TRUE(QTest::qWaitFor([&] { return sim->core().outputDeci(0) == 0; }, 3000));
    EXPECT_EQ(c.lastStatus()->faults, 0);
}

TEST(SimulatedExo, StoppingTheControllerRelaxesTheSimulatedHand) {
    auto link = std::make_unique<engine::SimulatedExoLink>();
    auto* sim = link.get();
    ExoController c(std::move(link));
    QSignalSpy connected(&c, &ExoController::connected);
    ASSERT_TRUE(c.start());
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.count() > 0; }, 2000));
    ASSERT_TRUE(c.powerOnOpen());
    ASSERT_TRUE(c.setMode(exo::DeviceMode::PassiveAssist));
    exo::TargetsCommand cmd;
    cmd.targetsDeci.fill(900);
    cmd.speedDps = 60;
    ASSERT_TRUE(c.setTargets(cmd));
    ASSERT_TRUE(QTest::qWaitFor([&] { return sim->core().outputDeci(0) > 300; }, 3000));
    c.stop();
    ASSERT_TRUE(QTest::qWaitFor([&] { return sim->core().outputDeci(0) == 0; }, 5000));
    EXPECT_EQ(sim->core().status(0).mode, exo::DeviceMode::Idle);
}

TEST(SimulatedExo, AStallReportReachesTheHostAsAFault) {
    exo::FirmwareConfig config;
    config.feedbackMask = 0x1F; // stall detection needs position feedback
    auto link = std::make_unique<engine::SimulatedExoLink>(config);
    auto* sim = link.get();
    ExoController c(std::move(link));
    QSignalSpy connected(&c, &ExoController::connected);
    ASSERT_TRUE(c.start());
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.count() > 0; }, 2000));
    EXPECT_TRUE(exo::stallDetectionAvailable(*c.deviceInfo()));
    QSignalSpy acked(&c, &ExoController::commandAcknowledged);
    ASSERT_TRUE(c.powerOnOpen());
    ASSERT_TRUE(QTest::qWaitFor([&] { return acked.count() == 1; }, 1000));
    ASSERT_TRUE(QTest::qWaitFor([&] { return c.lastStatus()->powerMask == 0x1F; }, 1000));
    QSignalSpy faults(&c, &ExoController::faultsRaised);
    sim->reportStall(2);
    ASSERT_TRUE(QTest::qWaitFor([&] { return faults.count() > 0; }, 1000));
    EXPECT_EQ(faults.first().at(0).value<std::uint16_t>(), exo::kFaultStall);
    EXPECT_EQ(c.lastStatus()->powerMask, 0x1F & ~(1U << 2));
}

TEST(SimulatedExo, AResetOfTheSimulatedBoardIsReportedAndKeepsTheHandUnpowered) {
    auto link = std::make_unique<engine::SimulatedExoLink>();
    auto* sim = link.get();
    ExoController c(std::move(link));
    QSignalSpy connected(&c, &ExoController::connected);
    ASSERT_TRUE(c.start());
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.count() > 0; }, 2000));
    EXPECT_FALSE(exo::stallDetectionAvailable(*c.deviceInfo()));
    QSignalSpy acked(&c, &ExoController::commandAcknowledged);
    ASSERT_TRUE(c.powerOnOpen());
    ASSERT_TRUE(QTest::qWaitFor([&] { return acked.count() == 1; }, 1000));
    QSignalSpy restarted(&c, &ExoController::deviceRestarted);
    sim->simulateReset(exo::ResetCause::BrownOut);
    ASSERT_TRUE(QTest::qWaitFor([&] { return restarted.count() > 0; }, 1000));
    EXPECT_TRUE(restarted.first().at(0).toString().contains(QStringLiteral("brown-out")));
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected.count() == 2; }, 2000));
    EXPECT_EQ(c.lastStatus()->powerMask, 0);
    EXPECT_EQ(sim->core().status(0).powerMask, 0);
    // Moved by hand while unpowered, then powered where it is: no jump.
    sim->moveFingerByHand(0, 350);
    EXPECT_EQ(sim->handAngleDeci(0), 350);
    ASSERT_TRUE(c.powerOn({350, 0, 0, 0, 0}));
    ASSERT_TRUE(QTest::qWaitFor([&] { return acked.count() == 2; }, 1000));
    EXPECT_EQ(sim->core().outputDeci(0), 350);
    EXPECT_EQ(sim->maxPowerOnJumpDeci(), 0);
}

} // namespace
} // namespace neurohand::test

namespace neurohand::test {
namespace {

TEST(SimulatedExo, AControllerMovedToAWorkerThreadKeepsItsLinkAndTimers) {
    QThread worker;
    auto* c = new ExoController(std::make_unique<engine::SimulatedExoLink>());
    c->moveToThread(&worker);
    QObject::connect(&worker, &QThread::finished, c, &QObject::deleteLater);
    QObject context; // main-thread receiver: signals arrive queued
    std::atomic<int> statuses{0};
    bool connected = false;
    QObject::connect(c, &ExoController::connected, &context, [&] { connected = true; });
    QObject::connect(c, &ExoController::statusReceived, &context, [&] { ++statuses; });
    worker.start();
    QMetaObject::invokeMethod(
        c, [c] { (void)c->start(); }, Qt::QueuedConnection);
    ASSERT_TRUE(QTest::qWaitFor([&] { return connected; }, 2000));
    // Heartbeat replies keep coming: the heartbeat timer runs in the worker thread.
    ASSERT_TRUE(QTest::qWaitFor([&] { return statuses.load() >= 5; }, 2000));
    EXPECT_EQ(c->link().thread(), &worker);
    worker.quit();
    worker.wait();
}

} // namespace
} // namespace neurohand::test
