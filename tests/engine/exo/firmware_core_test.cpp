// SPDX-License-Identifier: GPL-3.0-or-later
#include "exo_test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace neurohand::test {
namespace {

using exo::Command;
using exo::NackCode;

/// A firmware core with a hand-driven millisecond clock and in-memory non-volatile storage.
struct Board {
    explicit Board(const exo::FirmwareConfig& config = {})
        : core(config, storage, {exo::ResetCause::PowerOn, 1234}, 0) {}
    exo::MemoryFirmwareStorage storage;
    exo::FirmwareCore core;
    exo::FrameParser replies;
    std::uint32_t nowMs = 0;
    std::uint8_t seq = 0;

    std::vector<exo::Frame> send(Command command, std::vector<std::uint8_t> payload = {}) {
        seq = static_cast<std::uint8_t>(seq % 254 + 1);
        const auto bytes = frameBytes(seq, command, std::move(payload));
        core.receive(bytes.data(), bytes.size(), nowMs);
        return drainFrames(core, replies);
    }
    /// Advances the clock in 10 ms ticks, with a heartbeat every 50 ms when `heartbeat`.
    void run(std::uint32_t ms, bool heartbeat) {
        for (std::uint32_t t = 0; t < ms; t += 10) {
            nowMs += 10;
            if (heartbeat && nowMs % 50 == 0) {
                send(Command::Heartbeat);
            }
            core.tick(nowMs);
        }
        drainFrames(core, replies);
    }
    /// HELLO, heartbeat, POWER_ON at the open angle, mode active: ready for targets.
    void arm() {
        send(Command::Hello, {exo::kProtocolVersion});
        send(Command::Heartbeat);
        send(Command::PowerOn, powerOnPayload(0));
        send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    }
    [[nodiscard]] exo::DeviceStatus status() const { return core.status(nowMs); }
};

/// The NACK code of a reply, or 0 for an ACK.
int replyCode(const std::vector<exo::Frame>& frames) {
    for (const auto& f : frames) {
        if (f.command == static_cast<std::uint8_t>(Command::Nack)) {
            return f.payload[1];
        }
        if (f.command == static_cast<std::uint8_t>(Command::Ack)) {
            return 0;
        }
    }
    return -1;
}

TEST(FirmwareCore, HelloReportsVersionAndLimits) {
    Board b;
    const auto frames = b.send(Command::Hello, {exo::kProtocolVersion});
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].command, static_cast<std::uint8_t>(Command::HelloReply));
    EXPECT_EQ(frames[0].seq, b.seq);
    exo::DeviceInfo info;
    ASSERT_TRUE(exo::decodeDeviceInfo(frames[0].payload.data(), frames[0].length, info));
    EXPECT_EQ(info.protocolVersion, exo::kProtocolVersion);
    EXPECT_EQ(info.limits[0].maxDeci, 1200);
    EXPECT_EQ(info.speedCapDps, 60);
    EXPECT_EQ(info.relaxSpeedDps, 30);
    EXPECT_EQ(info.heartbeatTimeoutMs, 250);
    EXPECT_EQ(info.firmwareVersion, exo::kFirmwareVersion); // compiled in
    EXPECT_EQ(info.boot.counter, 1U);
    EXPECT_EQ(info.boot.nonce, 1234U);
    EXPECT_EQ(info.resetCause, exo::ResetCause::PowerOn);
    EXPECT_EQ(info.brownOutMv, 4300);
    EXPECT_EQ(info.feedbackMask, 0);
}

TEST(FirmwareCore, HelloWithAnotherVersionIsRefused) {
    Board b;
    EXPECT_EQ(replyCode(b.send(Command::Hello, {exo::kProtocolVersion + 1})),
              static_cast<int>(NackCode::VersionMismatch));
}

TEST(FirmwareCore, TargetsNeedHelloHeartbeatPowerAndANonIdleMode) {
    Board b;
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))),
              static_cast<int>(NackCode::HelloRequired));
    b.send(Command::Hello, {exo::kProtocolVersion});
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))),
              static_cast<int>(NackCode::NoHeartbeat));
    b.send(Command::Heartbeat);
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))),
              static_cast<int>(NackCode::WrongMode));
    b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))),
              static_cast<int>(NackCode::NotPowered));
    EXPECT_EQ(b.status().targetsDeci[0], 0); // a refused SET_TARGETS changes nothing
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(0))), 0);
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))), 0);
}

TEST(FirmwareCore, BootsUnpoweredAndMotionless) {
    Board b;
    auto s = b.status();
    EXPECT_EQ(s.powerMask, 0);
    EXPECT_EQ(s.motion, exo::MotionState::Unpowered);
    EXPECT_FALSE(s.helloSeen);
    EXPECT_EQ(s.boot.counter, 1U);
    b.send(Command::Hello, {exo::kProtocolVersion});
    b.run(2000, true); // HELLO and heartbeats alone never power a servo
    s = b.status();
    EXPECT_EQ(s.powerMask, 0);
    EXPECT_TRUE(s.helloSeen);
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        EXPECT_FALSE(b.core.servoPowered(i));
    }
}

TEST(FirmwareCore, OnlyHelloEStopAndStatusRequestAreServedBeforeHello) {
    Board b;
    const std::pair<Command, std::vector<std::uint8_t>> refused[] = {
        {Command::Heartbeat, {}},
        {Command::SetMode, {1}},
        {Command::ClearEStop, {}},
        {Command::ClearFaults, {}},
        {Command::PowerOn, powerOnPayload(0)},
        {Command::SetTargets, targetsPayload(0, 30)}};
    for (const auto& [command, payload] : refused) {
        EXPECT_EQ(replyCode(b.send(command, payload)), static_cast<int>(NackCode::HelloRequired))
            << exo::commandName(static_cast<std::uint8_t>(command));
    }
    EXPECT_FALSE(b.core.heartbeatLive(b.nowMs)); // a refused heartbeat does not feed the watchdog
    // The length is checked first, as documented.
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, {1, 2})),
              static_cast<int>(NackCode::BadLength));
    EXPECT_EQ(replyCode(b.send(Command::Heartbeat, {1})), static_cast<int>(NackCode::BadLength));
    const auto status = b.send(Command::StatusRequest);
    ASSERT_EQ(status.size(), 1U);
    EXPECT_EQ(status[0].command, static_cast<std::uint8_t>(Command::Status));
    EXPECT_EQ(replyCode(b.send(Command::EStop)), 0);
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
}

TEST(FirmwareCore, PowerOnPowersAtTheCommandedAngleAndThenRampsWithinTheCap) {
    Board b;
    b.send(Command::Hello, {exo::kProtocolVersion});
    b.send(Command::Heartbeat);
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(1201))),
              static_cast<int>(NackCode::OutOfRange));
    EXPECT_EQ(b.status().powerMask, 0);
    ASSERT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(450))), 0);
    auto s = b.status();
    EXPECT_EQ(s.powerMask, 0x1F);
    EXPECT_EQ(s.anglesDeci[3], 450);
    EXPECT_EQ(s.targetsDeci[3], 450);
    EXPECT_EQ(s.motion, exo::MotionState::Holding);
    b.run(500, true);
    EXPECT_EQ(b.core.outputDeci(3), 450); // held, not moved towards a stored angle
    b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    ASSERT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(0, 60))), 0);
    float before = b.core.outputDeg(3);
    for (int t = 0; t < 100; ++t) {
        b.run(10, true);
        EXPECT_LE(std::fabs(b.core.outputDeg(3) - before), 60.0F * 0.010F + 1e-3F);
        before = b.core.outputDeg(3);
    }
    EXPECT_EQ(b.core.outputDeci(3), 0);
}

TEST(FirmwareCore, PowerOnNeedsAHeartbeatAndNoLatch) {
    Board b;
    b.send(Command::Hello, {exo::kProtocolVersion});
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(0))),
              static_cast<int>(NackCode::NoHeartbeat));
    b.send(Command::Heartbeat);
    b.send(Command::EStop);
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(0))),
              static_cast<int>(NackCode::EStopLatched));
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, {1, 2})), static_cast<int>(NackCode::BadLength));
    EXPECT_EQ(b.status().powerMask, 0);
}

TEST(FirmwareCore, OutOfRangeTargetsAndExcessiveSpeedsAreRefused) {
    Board b;
    b.arm();
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(1201, 30))),
              static_cast<int>(NackCode::OutOfRange));
    EXPECT_NE(b.core.status(b.nowMs).faults & exo::kFaultRangeLimit, 0);
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 61))),
              static_cast<int>(NackCode::SpeedLimit));
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 0))),
              static_cast<int>(NackCode::SpeedLimit));
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, {1, 2, 3})),
              static_cast<int>(NackCode::BadLength));
    EXPECT_EQ(b.core.status(b.nowMs).targetsDeci[0], 0); // nothing was applied
}

TEST(FirmwareCore, RampsToTheTargetAtTheRequestedSpeed) {
    Board b;
    b.arm();
    ASSERT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(1200, 60))), 0);
    // 120° at 60 °/s with a 240 °/s² ramp: 120/60 + 60/240 = 2.25 s.
    b.run(2200, true);
    EXPECT_LT(b.core.outputDeg(0), 120.0F);
    EXPECT_GT(b.core.outputDeg(0), 115.0F);
    b.run(100, true);
    EXPECT_FLOAT_EQ(b.core.outputDeg(0), 120.0F);
    EXPECT_EQ(b.core.status(b.nowMs).motion, exo::MotionState::Holding);
}

TEST(FirmwareCore, HeartbeatLossRelaxesTheHandAndLatchesAFault) {
    Board b;
    b.arm();
    ASSERT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(1200, 60))), 0);
    b.run(1000, true);
    const float flexed = b.core.outputDeg(2);
    ASSERT_GT(flexed, 30.0F);
    // Last heartbeat at t = 1000 ms; 240 ms later the watchdog has not tripped yet.
    b.run(240, false);
    EXPECT_TRUE(b.core.heartbeatLive(b.nowMs));
    b.run(20, false);
    const auto s = b.core.status(b.nowMs);
    EXPECT_FALSE(s.heartbeatLive);
    EXPECT_NE(s.faults & exo::kFaultWatchdog, 0);
    EXPECT_EQ(s.mode, exo::DeviceMode::Idle);
    EXPECT_EQ(s.targetsDeci[2], 0);
    EXPECT_EQ(s.speedDps, 30);
    // Relaxes to fully open at ≤ 30 °/s (plus the ramp): well within 5 s.
    b.run(5000, false);
    EXPECT_FLOAT_EQ(b.core.outputDeg(2), 0.0F);
    // Heartbeat is back, but the latched fault still refuses motion until cleared.
    b.send(Command::Heartbeat);
    b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))),
              static_cast<int>(NackCode::Faulted));
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), 0);
    EXPECT_EQ(b.status().powerMask, 0x1F); // the watchdog never unpowered them
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))), 0);
}

TEST(FirmwareCore, HeartbeatLossWhileIdleRelaxesWithoutAFault) {
    Board b;
    b.send(Command::Hello, {exo::kProtocolVersion});
    b.send(Command::Heartbeat);
    ASSERT_TRUE(b.core.heartbeatLive(b.nowMs));
    b.run(300, false);
    const auto s = b.core.status(b.nowMs);
    EXPECT_FALSE(s.heartbeatLive);
    EXPECT_EQ(s.faults, 0);
    EXPECT_EQ(s.mode, exo::DeviceMode::Idle);
}

TEST(FirmwareCore, WatchdogTripSendsAnUnsolicitedStatus) {
    Board c;
    c.arm();
    for (int i = 0; i < 30; ++i) {
        c.nowMs += 10;
        c.core.tick(c.nowMs);
    }
    const auto frames = drainFrames(c.core, c.replies);
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].seq, exo::kUnsolicitedSeq);
    exo::DeviceStatus s;
    ASSERT_TRUE(exo::decodeStatus(frames[0].payload.data(), frames[0].length, s));
    EXPECT_NE(s.faults & exo::kFaultWatchdog, 0);
}

TEST(FirmwareCore, EStopFreezesAtOnceAndLatchesUntilCleared) {
    Board b;
    b.arm();
    ASSERT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(1200, 60))), 0);
    b.run(500, true);
    const float at = b.core.outputDeg(1);
    ASSERT_GT(at, 10.0F);
    EXPECT_EQ(replyCode(b.send(Command::EStop)), 0);
    b.run(500, true);
    EXPECT_FLOAT_EQ(b.core.outputDeg(1), at);
    EXPECT_FALSE(b.core.servoPowered(1));
    auto s = b.core.status(b.nowMs);
    EXPECT_EQ(s.motion, exo::MotionState::Stopped);
    EXPECT_EQ(s.powerMask, 0);
    b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(0, 30))),
              static_cast<int>(NackCode::EStopLatched));
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), 0); // does not clear the e-stop
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(0, 30))),
              static_cast<int>(NackCode::EStopLatched));
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), 0);
    s = b.core.status(b.nowMs);
    EXPECT_EQ(s.faults & exo::kFaultEStop, 0);
    EXPECT_EQ(s.powerMask, 0); // re-powering needs POWER_ON
    EXPECT_EQ(s.motion, exo::MotionState::Unpowered);
    b.run(500, true);
    EXPECT_FLOAT_EQ(b.core.outputDeg(1), at); // clearing does not move the hand
    b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(0, 30))),
              static_cast<int>(NackCode::NotPowered));
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(0))), 0);
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(0, 30))), 0);
}

exo::FirmwareConfig withFeedback(std::uint8_t mask) {
    exo::FirmwareConfig config;
    config.feedbackMask = mask;
    return config;
}

/// Feeds the measured angles of the feedback fingers (a servo that follows its output).
void feedMeasured(Board& b, std::uint16_t deci) {
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        b.core.reportMeasuredDeci(i, deci, b.nowMs);
    }
}

TEST(FirmwareCore, BrownOutAndStallUnpowerAndLatch) {
    Board b(withFeedback(1U << 3));
    feedMeasured(b, 0);
    b.arm();
    b.core.reportSupplyMv(5000);
    EXPECT_EQ(b.status().faults, 0);
    b.core.reportStall(2); // no feedback on finger 2: nothing can tell a stall there
    EXPECT_EQ(b.status().faults, 0);
    b.core.reportStall(3);
    auto s = b.status();
    EXPECT_NE(s.faults & exo::kFaultStall, 0);
    EXPECT_EQ(s.powerMask, 0x1F & ~(1U << 3));
    b.core.reportSupplyMv(3900);
    s = b.status();
    EXPECT_NE(s.faults & exo::kFaultBrownOut, 0);
    EXPECT_EQ(s.powerMask, 0);
    EXPECT_EQ(s.supplyMv, 3900);
    EXPECT_EQ(s.motion, exo::MotionState::Stopped);
    b.core.reportSupplyMv(5000);
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), static_cast<int>(NackCode::NoHeartbeat));
    b.send(Command::Heartbeat); // a heartbeat after the newest latch
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), 0);
    EXPECT_EQ(b.status().faults, 0);
    EXPECT_EQ(b.status().powerMask, 0); // cleared, still unpowered until POWER_ON
    feedMeasured(b, 0);
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(0))), 0);
    EXPECT_EQ(b.status().powerMask, 0x1F);
}

TEST(FirmwareCore, AFeedbackFingerPowersAtItsMeasuredAngleAndStallsWhenItCannotFollow) {
    Board b(withFeedback(1U << 1));
    b.send(Command::Hello, {exo::kProtocolVersion});
    b.send(Command::Heartbeat);
    // No reading yet: POWER_ON refused.
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(0))),
              static_cast<int>(NackCode::PositionMismatch));
    EXPECT_EQ(b.status().measuredDeci[1], exo::kMeasurementMissing);
    EXPECT_EQ(b.status().measuredDeci[0], exo::kNoMeasurement);
    b.core.reportMeasuredDeci(1, 420, b.nowMs);
    EXPECT_EQ(b.status().measuredDeci[1], 420);
    // The therapist says "open" but the finger is at 42°: refused.
    EXPECT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(0))),
              static_cast<int>(NackCode::PositionMismatch));
    EXPECT_EQ(b.status().powerMask, 0);
    std::vector<std::uint8_t> payload(exo::kPowerOnSize);
    exo::encodePowerOn({0, 400, 0, 0, 0}, payload.data());
    ASSERT_EQ(replyCode(b.send(Command::PowerOn, payload)), 0);
    EXPECT_EQ(b.core.outputDeci(1), 420); // the measured angle, not the commanded 40°
    EXPECT_EQ(b.core.outputDeci(0), 0);
    // The finger follows (reading = output) for a while: no stall.
    for (int t = 0; t < 50; ++t) {
        b.core.reportMeasuredDeci(1, b.core.outputDeci(1), b.nowMs);
        b.run(10, true);
    }
    EXPECT_EQ(b.status().faults, 0);
    // Then the reading sticks 20° away: a stall after 300 ms, that finger unpowered.
    for (int t = 0; t < 29; ++t) {
        b.core.reportMeasuredDeci(1, 220, b.nowMs);
        b.run(10, true);
    }
    EXPECT_EQ(b.status().faults, 0);
    for (int t = 0; t < 3; ++t) {
        b.core.reportMeasuredDeci(1, 220, b.nowMs);
        b.run(10, true);
    }
    EXPECT_NE(b.status().faults & exo::kFaultStall, 0);
    EXPECT_EQ(b.status().powerMask, 0x1F & ~(1U << 1));
}

TEST(FirmwareCore, AStallStopsTheOtherFingersFlexionAndIdleThenRelaxesThem) {
    // Finger 1 has feedback; the hand is closing when it sticks. The other four must not close
    // on beside a finger that the patient's hand (or a catch) holds.
    Board b(withFeedback(1U << 1));
    b.send(Command::Hello, {exo::kProtocolVersion});
    b.send(Command::Heartbeat);
    b.core.reportMeasuredDeci(1, 0, b.nowMs);
    ASSERT_EQ(replyCode(b.send(Command::PowerOn, powerOnPayload(0))), 0);
    b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    ASSERT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(900, 60))), 0);
    for (int t = 0; t < 60; ++t) { // 600 ms of following: about 28° closed
        b.core.reportMeasuredDeci(1, b.core.outputDeci(1), b.nowMs);
        b.run(10, true);
    }
    ASSERT_GT(b.core.outputDeg(0), 3.0F);
    ASSERT_EQ(b.status().motion, exo::MotionState::Moving);
    // The finger stays where it is while its output goes on closing: a stall once it lags by
    // more than 15° for 300 ms.
    const std::uint16_t stuck = b.core.outputDeci(1);
    for (int t = 0; t < 80 && (b.status().faults & exo::kFaultStall) == 0; ++t) {
        b.core.reportMeasuredDeci(1, stuck, b.nowMs);
        b.run(10, true);
    }
    ASSERT_NE(b.status().faults & exo::kFaultStall, 0);
    std::array<float, exo::kFingerCount> at{};
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        at[i] = b.core.outputDeg(i);
    }
    ASSERT_LT(at[0], 89.0F); // stopped well short of the 90° target
    b.run(500, true);
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        EXPECT_FLOAT_EQ(b.core.outputDeg(i), at[i]) << "finger " << i << " moved on";
        EXPECT_EQ(b.core.servoPowered(i), i != 1) << "finger " << i;
    }
    EXPECT_EQ(b.status().motion, exo::MotionState::Holding);
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(900, 60))),
              static_cast<int>(NackCode::Faulted));
    // The host's answer to the fault: SET_MODE idle relaxes the powered fingers to open.
    EXPECT_EQ(
        replyCode(b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Idle)})), 0);
    b.run(3000, true);
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        if (i != 1) {
            EXPECT_FLOAT_EQ(b.core.outputDeg(i), 0.0F) << "finger " << i;
        }
    }
}

TEST(FirmwareCore, AnEStopWhoseStatusDidNotFitTheSendBufferIsNotAcknowledged) {
    // The ACK of an ESTOP says "the latch is reported": a host that reads the ACK without the
    // STATUS before it would not know the latch is set. 29 unanswered STATUS requests fill the
    // 1536-byte buffer; the ESTOP behind them still latches.
    Board b;
    b.arm();
    std::vector<std::uint8_t> burst;
    for (std::uint8_t seq = 1; seq <= 29; ++seq) {
        const auto f = frameBytes(seq, Command::StatusRequest, {});
        burst.insert(burst.end(), f.begin(), f.end());
    }
    const auto estop = frameBytes(30, Command::EStop, {});
    burst.insert(burst.end(), estop.begin(), estop.end());
    b.core.receive(burst.data(), burst.size(), b.nowMs);
    EXPECT_GT(b.core.droppedOutputFrames(), 0U);
    bool estopAcked = false;
    for (const auto& f : drainFrames(b.core, b.replies)) {
        estopAcked =
            estopAcked || (f.seq == 30 && f.command == static_cast<std::uint8_t>(Command::Ack));
    }
    EXPECT_FALSE(estopAcked);
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
    EXPECT_EQ(b.status().powerMask, 0);
    // The host's retransmission (same seq) is acknowledged.
    b.core.receive(estop.data(), estop.size(), b.nowMs);
    const auto again = drainFrames(b.core, b.replies);
    ASSERT_FALSE(again.empty());
    EXPECT_EQ(again.back().seq, 30);
    EXPECT_EQ(again.back().command, static_cast<std::uint8_t>(Command::Ack));
}

TEST(FirmwareCore, ClearEStopNeedsALiveHeartbeatNewerThanTheEStop) {
    Board b;
    b.arm();
    b.run(100, true);
    b.core.emergencyStop(); // the button
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), static_cast<int>(NackCode::NoHeartbeat));
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
    b.send(Command::Heartbeat);
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), 0);
    EXPECT_EQ(b.status().faults & exo::kFaultEStop, 0);
    // Without a live heartbeat at all.
    b.core.emergencyStop();
    b.run(400, false);
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), static_cast<int>(NackCode::NoHeartbeat));
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
}

TEST(FirmwareCore, ClearEStopIsRefusedWhileTheButtonIsStillPressed) {
    Board b;
    b.arm();
    b.core.setEStopButton(true);
    b.send(Command::Heartbeat);
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), static_cast<int>(NackCode::EStopLatched));
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
    b.core.setEStopButton(false); // released: still latched until cleared
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
    b.send(Command::Heartbeat);
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), 0);
    EXPECT_EQ(b.status().faults & exo::kFaultEStop, 0);
    EXPECT_EQ(b.status().powerMask, 0);
}

TEST(FirmwareCore, AButtonHeldDownAsTheSketchPollsItRefusesClearEStopWithEStopLatched) {
    Board b;
    b.arm();
    // The sketch reports the button's level at every loop pass, not only at the press.
    const auto poll = [&](bool pressed) {
        for (int pass = 0; pass < 5; ++pass) {
            b.core.setEStopButton(pressed);
        }
    };
    poll(true);
    ASSERT_NE(b.status().faults & exo::kFaultEStop, 0);
    ASSERT_EQ(b.status().powerMask, 0);
    b.send(Command::Heartbeat);
    poll(true);
    // Held: the refusal names the button, not a missing heartbeat.
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), static_cast<int>(NackCode::EStopLatched));
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
    poll(false);
    // The press came before the last heartbeat, so released the clear is accepted at once.
    b.send(Command::Heartbeat);
    poll(false);
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), 0);
    EXPECT_EQ(b.status().faults & exo::kFaultEStop, 0);
    EXPECT_EQ(b.status().powerMask, 0); // cleared, not powered
    // A new press is a new latch event: a clear needs a heartbeat after it again.
    poll(true);
    poll(false);
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), static_cast<int>(NackCode::NoHeartbeat));
}

TEST(FirmwareCore, AnEStopWithAPayloadStillStopsTheHand) {
    Board b;
    b.arm();
    ASSERT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(1000, 60))), 0);
    b.run(300, true);
    const float at = b.core.outputDeg(0);
    ASSERT_GT(at, 1.0F);
    // A host that pads its frames: the payload is ignored, the e-stop is not refused.
    EXPECT_EQ(replyCode(b.send(Command::EStop, {0x00, 0x55})), 0);
    const auto s = b.status();
    EXPECT_NE(s.faults & exo::kFaultEStop, 0);
    EXPECT_EQ(s.powerMask, 0);
    b.run(200, true);
    EXPECT_FLOAT_EQ(b.core.outputDeg(0), at); // frozen where it was
}

TEST(FirmwareCore, ClearFaultsIsRefusedWhileTheSupplyIsStillLow) {
    Board b;
    b.arm();
    b.core.reportSupplyMv(5000);
    b.core.reportSupplyMv(3900);
    ASSERT_NE(b.status().faults & exo::kFaultBrownOut, 0);
    ASSERT_EQ(b.status().powerMask, 0);
    b.send(Command::Heartbeat);
    // Still low at every reading (the sketch reads it every 100 ms): one latch event, and the
    // clear is refused for the supply, not for the heartbeat.
    b.core.reportSupplyMv(3950);
    b.core.reportSupplyMv(3900);
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), static_cast<int>(NackCode::Faulted));
    EXPECT_NE(b.status().faults & exo::kFaultBrownOut, 0);
    b.core.reportSupplyMv(5000);
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), 0);
    EXPECT_EQ(b.status().faults, 0);
    EXPECT_EQ(b.status().powerMask, 0); // unpowered until POWER_ON
    // A new fall is a new latch event.
    b.core.reportSupplyMv(4000);
    EXPECT_NE(b.status().faults & exo::kFaultBrownOut, 0);
    b.core.reportSupplyMv(5000);
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), static_cast<int>(NackCode::NoHeartbeat));
}

TEST(FirmwareCore, ClearFaultsWithoutHeartbeatDoesNotStopTheWatchdogRelax) {
    Board b;
    b.arm();
    ASSERT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(1200, 60))), 0);
    b.run(1500, true);
    b.run(300, false); // watchdog trips, the hand relaxes
    ASSERT_NE(b.status().faults & exo::kFaultWatchdog, 0);
    const float relaxingFrom = b.core.outputDeg(0);
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), static_cast<int>(NackCode::NoHeartbeat));
    EXPECT_NE(b.status().faults & exo::kFaultWatchdog, 0);
    b.run(500, false);
    EXPECT_LT(b.core.outputDeg(0), relaxingFrom - 5.0F); // still relaxing
    EXPECT_EQ(b.status().powerMask, 0x1F);               // powered, at relax speed
}

TEST(FirmwareCore, ARetransmittedClearEStopAcrossANewerEStopIsNotApplied) {
    Board b;
    b.arm();
    b.send(Command::EStop);
    b.send(Command::Heartbeat);
    // The host's CLEAR_ESTOP (seq 40) is applied, its ACK is lost.
    auto clear = frameBytes(40, Command::ClearEStop);
    b.core.receive(clear.data(), clear.size(), b.nowMs);
    drainFrames(b.core, b.replies);
    ASSERT_EQ(b.status().faults & exo::kFaultEStop, 0);
    // The patient presses the button; heartbeats keep coming; the retransmission arrives.
    b.nowMs += 30;
    b.core.emergencyStop();
    b.send(Command::Heartbeat);
    b.nowMs += 70;
    b.core.receive(clear.data(), clear.size(), b.nowMs);
    EXPECT_EQ(replyCode(drainFrames(b.core, b.replies)), static_cast<int>(NackCode::StaleClear));
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
    // A copy without a latch in between is idempotent (ACK); a new clear works.
    b.send(Command::Heartbeat);
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), 0);
    EXPECT_EQ(b.status().faults & exo::kFaultEStop, 0);
    auto again = frameBytes(b.seq, Command::ClearEStop);
    b.core.receive(again.data(), again.size(), b.nowMs + 10);
    EXPECT_EQ(replyCode(drainFrames(b.core, b.replies)), 0);
}

TEST(FirmwareCore, AHelloBeginsANewConnectionWhoseClearsAreNotCopies) {
    // One CLI run clears with seq 3 and ends; the patient presses the button; the next run
    // (HELLO, heartbeat) also clears with seq 3 within a second. That is a new clear.
    Board b;
    b.arm();
    b.send(Command::EStop);
    b.send(Command::Heartbeat);
    auto clear = frameBytes(3, Command::ClearEStop);
    b.core.receive(clear.data(), clear.size(), b.nowMs);
    ASSERT_EQ(replyCode(drainFrames(b.core, b.replies)), 0);
    b.nowMs += 100;
    b.core.emergencyStop();
    b.send(Command::Hello, {exo::kProtocolVersion});
    b.send(Command::Heartbeat);
    b.nowMs += 100;
    b.core.receive(clear.data(), clear.size(), b.nowMs);
    EXPECT_EQ(replyCode(drainFrames(b.core, b.replies)), 0);
    EXPECT_EQ(b.status().faults & exo::kFaultEStop, 0);
}

TEST(FirmwareCore, AResetKeepsTheEStopLatchAndBootsUnpowered) {
    exo::MemoryFirmwareStorage storage;
    std::uint32_t now = 4000;
    exo::BootId firstBoot;
    {
        exo::FirmwareCore core({}, storage, {exo::ResetCause::PowerOn, 7}, now);
        firstBoot = core.bootId();
        EXPECT_EQ(storage.state().bootCounter, 1U);
        core.emergencyStop();
        EXPECT_TRUE(storage.state().eStopLatched);
    }
    exo::FirmwareCore rebooted({}, storage, {exo::ResetCause::Watchdog, 99}, now + 2000);
    const auto s = rebooted.status(now + 2000);
    EXPECT_NE(s.faults & exo::kFaultEStop, 0);
    EXPECT_EQ(s.powerMask, 0);
    EXPECT_EQ(s.boot.counter, 2U);
    EXPECT_NE(s.boot, firstBoot);
    EXPECT_EQ(s.resetCause, exo::ResetCause::Watchdog);
    EXPECT_EQ(rebooted.info().resetCause, exo::ResetCause::Watchdog);
}

TEST(FirmwareCore, ClearingTheLatchIsPersistedAndAFailedWriteIsRetried) {
    Board b;
    b.arm();
    b.send(Command::EStop);
    b.send(Command::Heartbeat);
    b.storage.failWrites = true;
    EXPECT_EQ(replyCode(b.send(Command::ClearEStop)), 0);
    EXPECT_FALSE(b.core.storageInSync());
    EXPECT_TRUE(b.storage.state().eStopLatched);
    b.storage.failWrites = false;
    b.run(10, true);
    EXPECT_TRUE(b.core.storageInSync());
    EXPECT_FALSE(b.storage.state().eStopLatched);
}

TEST(FirmwareCore, UnreadableStorageBootsLatched) {
    struct Broken final : exo::FirmwareStorage {
        exo::StorageLoad load(exo::PersistentState&) noexcept override {
            return exo::StorageLoad::Error;
        }
        bool save(const exo::PersistentState&) noexcept override { return false; }
    } broken;
    exo::FirmwareCore core({}, broken, {}, 0);
    EXPECT_NE(core.status(0).faults & exo::kFaultEStop, 0);
    EXPECT_FALSE(core.storageInSync());
}

TEST(FirmwareCore, InvalidConfigFallsBackToDefaults) {
    exo::FirmwareConfig bad;
    bad.limits[1] = {900, 800};
    bad.speedCapDps = 500;
    exo::MemoryFirmwareStorage storage;
    exo::FirmwareCore core(bad, storage, {}, 0);
    EXPECT_FALSE(core.configValid());
    EXPECT_EQ(core.config().speedCapDps, exo::kDefaultSpeedCapDps);
    EXPECT_EQ(core.config().limits[1].maxDeci, 1200);
}

TEST(FirmwareCore, BrownOutThresholdIsValidated) {
    exo::FirmwareConfig config;
    EXPECT_TRUE(exo::isValidConfig(config));
    config.brownOutMv = 0;
    EXPECT_FALSE(exo::isValidConfig(config));
    config.brownOutMv = 6000;
    EXPECT_FALSE(exo::isValidConfig(config));
    config.brownOutMv = exo::kMinBrownOutMv;
    EXPECT_TRUE(exo::isValidConfig(config));
    config.feedbackMask = 0x20;
    EXPECT_FALSE(exo::isValidConfig(config));
}

TEST(FirmwareCore, CorruptedFrameIsNackedWithItsSequenceNumber) {
    Board b;
    auto bytes = frameBytes(77, Command::Heartbeat);
    bytes[4] ^= 0x01;
    b.core.receive(bytes.data(), bytes.size(), 0);
    const auto frames = drainFrames(b.core, b.replies);
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].command, static_cast<std::uint8_t>(Command::Nack));
    EXPECT_EQ(frames[0].seq, 77);
    EXPECT_EQ(frames[0].payload[1], static_cast<std::uint8_t>(NackCode::BadCrc));
    EXPECT_FALSE(b.core.heartbeatLive(0));
}

TEST(FirmwareCore, SeqZeroGetsNoBadCrcAnswerButAValidFrameWithItIsServed) {
    Board b;
    // Corrupted with seq 0: not a host's frame (hosts never use 0), no answer.
    auto noise = frameBytes(0, Command::StatusRequest);
    noise[4] ^= 0x01;
    b.core.receive(noise.data(), noise.size(), 0);
    EXPECT_TRUE(drainFrames(b.core, b.replies).empty());
    // A valid ESTOP with seq 0 still stops the hand, answered with seq 0.
    auto estop = frameBytes(0, Command::EStop);
    b.core.receive(estop.data(), estop.size(), 0);
    const auto frames = drainFrames(b.core, b.replies);
    ASSERT_FALSE(frames.empty());
    EXPECT_EQ(frames.back().command, static_cast<std::uint8_t>(Command::Ack));
    EXPECT_EQ(frames.back().seq, 0);
    EXPECT_NE(b.status().faults & exo::kFaultEStop, 0);
}

} // namespace
} // namespace neurohand::test
