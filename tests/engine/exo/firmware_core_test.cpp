// SPDX-License-Identifier: GPL-3.0-or-later
#include "exo_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace neurohand::test {
namespace {

using exo::Command;
using exo::NackCode;

/// A firmware core with a hand-driven millisecond clock.
struct Board {
    exo::FirmwareCore core{exo::FirmwareConfig{}, 0};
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
    void arm() {
        send(Command::Heartbeat);
        send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    }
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
}

TEST(FirmwareCore, HelloWithAnotherVersionIsRefused) {
    Board b;
    EXPECT_EQ(replyCode(b.send(Command::Hello, {exo::kProtocolVersion + 1})),
              static_cast<int>(NackCode::VersionMismatch));
}

TEST(FirmwareCore, TargetsNeedHeartbeatAndANonIdleMode) {
    Board b;
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))),
              static_cast<int>(NackCode::NoHeartbeat));
    b.send(Command::Heartbeat);
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))),
              static_cast<int>(NackCode::WrongMode));
    b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))), 0);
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
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(600, 30))), 0);
}

TEST(FirmwareCore, HeartbeatLossWhileIdleRelaxesWithoutAFault) {
    Board b;
    b.send(Command::Heartbeat);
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
    EXPECT_EQ(s.powerMask, 0x1F);
    EXPECT_FLOAT_EQ(b.core.outputDeg(1), at); // clearing does not move the hand
    b.send(Command::SetMode, {static_cast<std::uint8_t>(exo::DeviceMode::Active)});
    EXPECT_EQ(replyCode(b.send(Command::SetTargets, targetsPayload(0, 30))), 0);
}

TEST(FirmwareCore, BrownOutAndStallUnpowerAndLatch) {
    Board b;
    b.arm();
    b.core.reportSupplyMv(5000);
    EXPECT_EQ(b.core.status(b.nowMs).faults, 0);
    b.core.reportStall(3);
    auto s = b.core.status(b.nowMs);
    EXPECT_NE(s.faults & exo::kFaultStall, 0);
    EXPECT_EQ(s.powerMask, 0x1F & ~(1U << 3));
    b.core.reportSupplyMv(3900);
    s = b.core.status(b.nowMs);
    EXPECT_NE(s.faults & exo::kFaultBrownOut, 0);
    EXPECT_EQ(s.powerMask, 0);
    EXPECT_EQ(s.supplyMv, 3900);
    EXPECT_EQ(s.motion, exo::MotionState::Stopped);
    b.core.reportSupplyMv(5000);
    EXPECT_EQ(replyCode(b.send(Command::ClearFaults)), 0);
    EXPECT_EQ(b.core.status(b.nowMs).powerMask, 0x1F);
}

TEST(FirmwareCore, InvalidConfigFallsBackToDefaults) {
    exo::FirmwareConfig bad;
    bad.limits[1] = {900, 800};
    bad.speedCapDps = 500;
    exo::FirmwareCore core(bad, 0);
    EXPECT_FALSE(core.configValid());
    EXPECT_EQ(core.config().speedCapDps, exo::kDefaultSpeedCapDps);
    EXPECT_EQ(core.config().limits[1].maxDeci, 1200);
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

} // namespace
} // namespace neurohand::test
