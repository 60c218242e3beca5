// SPDX-License-Identifier: GPL-3.0-or-later
// Randomised command sequences against the firmware core: whatever arrives (valid, invalid,
// corrupted, garbage, heartbeat gaps, faults), the outputs stay inside the limits, never move
// faster than the cap, never flex without a live heartbeat, and stop in the tick of an e-stop.
#include "exo_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace neurohand::test {
namespace {

using exo::Command;

constexpr float kEpsDeg = 2e-3F;

exo::FirmwareConfig randomConfig(std::mt19937& rng) {
    exo::FirmwareConfig config;
    for (auto& limit : config.limits) {
        const auto lo = static_cast<std::uint16_t>(rng() % 600);
        const auto span = static_cast<std::uint16_t>(100 + rng() % 1100);
        limit = {lo, static_cast<std::uint16_t>(std::min<int>(lo + span, exo::kServoTravelDeci))};
    }
    config.speedCapDps = static_cast<std::uint16_t>(5 + rng() % 176);
    config.relaxSpeedDps = static_cast<std::uint16_t>(1 + rng() % config.speedCapDps);
    config.accelerationDps2 = static_cast<std::uint16_t>(20 + rng() % 2000);
    return config;
}

struct Fuzzer {
    std::mt19937 rng;
    exo::FirmwareCore core;
    std::uint32_t nowMs = 0;
    std::uint8_t seq = 1;
    bool heartbeats = true;
    std::uint32_t phaseEndMs = 0;

    Fuzzer(std::uint32_t seed, const exo::FirmwareConfig& config)
        : rng(seed)
        , core(config, 0) {}

    std::uint16_t randomAngle(std::size_t finger) {
        const auto& l = core.config().limits[finger];
        switch (rng() % 4) {
        case 0:
            return static_cast<std::uint16_t>(rng() % 65536); // anything
        case 1:
            return static_cast<std::uint16_t>(l.maxDeci + rng() % 3); // at / past the top
        default:
            return static_cast<std::uint16_t>(l.minDeci + rng() % (l.maxDeci - l.minDeci + 1));
        }
    }

    void deliver(std::vector<std::uint8_t> bytes) {
        if (!bytes.empty() && rng() % 20 == 0) {
            bytes[rng() % bytes.size()] ^= static_cast<std::uint8_t>(1U << (rng() % 8));
        }
        core.receive(bytes.data(), bytes.size(), nowMs);
        std::uint8_t sink[512];
        while (core.takeOutput(sink, sizeof sink) > 0) {
        }
    }

    void randomAction() {
        seq = static_cast<std::uint8_t>(seq % 254 + 1);
        switch (rng() % 12) {
        case 0:
        case 1:
        case 2: {
            exo::TargetsCommand cmd;
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                cmd.targetsDeci[i] = randomAngle(i);
            }
            cmd.speedDps = static_cast<std::uint16_t>(rng() % 4 == 0 ? rng() % 65536 : rng() % 200);
            std::vector<std::uint8_t> payload(exo::kSetTargetsSize);
            exo::encodeTargets(cmd, payload.data());
            deliver(frameBytes(seq, Command::SetTargets, payload));
            break;
        }
        case 3:
            deliver(frameBytes(seq, Command::SetMode, {static_cast<std::uint8_t>(rng() % 6)}));
            break;
        case 4:
            if (rng() % 8 == 0) {
                deliver(frameBytes(seq, Command::EStop));
            }
            break;
        case 5:
            deliver(frameBytes(seq, Command::ClearEStop));
            break;
        case 6:
            deliver(frameBytes(seq, Command::ClearFaults));
            break;
        case 7:
            deliver(frameBytes(seq, Command::StatusRequest));
            break;
        case 8: {
            std::vector<std::uint8_t> garbage(rng() % 80);
            for (auto& g : garbage) {
                g = static_cast<std::uint8_t>(rng() % 3 == 0 ? exo::kStartByte : rng());
            }
            deliver(garbage);
            break;
        }
        case 9: {
            std::vector<std::uint8_t> payload(rng() % exo::kMaxPayload);
            for (auto& p : payload) {
                p = static_cast<std::uint8_t>(rng());
            }
            deliver(frameBytes(seq, static_cast<Command>(rng() % 256), payload));
            break;
        }
        case 10:
            if (rng() % 50 == 0) {
                core.reportStall(rng() % 6);
            } else if (rng() % 50 == 0) {
                core.reportSupplyMv(static_cast<std::uint16_t>(3500 + rng() % 2000));
            }
            break;
        default:
            break;
        }
    }
};

TEST(FirmwareSafety, RandomCommandSequencesKeepEveryInvariant) {
    int flexingTicks = 0;  // ticks in which some finger flexed: the run really moved the hand
    int watchdogTrips = 0; // the heartbeat-loss path was exercised
    int estopFreezes = 0;  // the e-stop path was exercised
    for (std::uint32_t seed = 1; seed <= 60; ++seed) {
        std::mt19937 configRng(seed * 7919U);
        const auto config = randomConfig(configRng);
        Fuzzer f(seed, config);
        ASSERT_TRUE(f.core.configValid());
        for (int step = 0; step < 4000; ++step) {
            if (f.nowMs >= f.phaseEndMs) { // alternate links with and without heartbeats
                f.heartbeats = f.rng() % 3 != 0;
                f.phaseEndMs = f.nowMs + 100 + f.rng() % 1500;
            }
            if (f.heartbeats && f.rng() % 10 != 0) {
                f.deliver(frameBytes(f.seq, Command::Heartbeat));
            }
            const int actions = static_cast<int>(f.rng() % 3);
            for (int a = 0; a < actions; ++a) {
                if (f.rng() % 2 == 0) {
                    f.randomAction();
                }
            }
            std::array<float, exo::kFingerCount> before{};
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                before[i] = f.core.outputDeg(i);
            }
            const bool hadFault = (f.core.status(f.nowMs).faults & exo::kFaultWatchdog) != 0;
            const std::uint32_t stepMs = 1 + f.rng() % 70;
            f.nowMs += stepMs;
            const bool live = f.core.heartbeatLive(f.nowMs);
            const bool stopped =
                (f.core.status(f.nowMs).faults & (exo::kFaultEStop | exo::kFaultBrownOut)) != 0;
            f.core.tick(f.nowMs);
            const auto status = f.core.status(f.nowMs);
            if (!hadFault && (status.faults & exo::kFaultWatchdog) != 0) {
                ++watchdogTrips;
            }
            const float maxStep = static_cast<float>(config.speedCapDps) *
                                      static_cast<float>(std::min(stepMs, exo::kMaxTickStepMs)) /
                                      1000.0F +
                                  kEpsDeg;
            bool flexed = false;
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                const float lo = config.limits[i].minDeci / 10.0F;
                const float hi = config.limits[i].maxDeci / 10.0F;
                const float now = f.core.outputDeg(i);
                ASSERT_GE(now, lo - kEpsDeg) << "seed " << seed << " step " << step;
                ASSERT_LE(now, hi + kEpsDeg) << "seed " << seed << " step " << step;
                ASSERT_LE(std::fabs(now - before[i]), maxStep)
                    << "seed " << seed << " step " << step << " finger " << i;
                ASSERT_GE(status.targetsDeci[i], config.limits[i].minDeci);
                ASSERT_LE(status.targetsDeci[i], config.limits[i].maxDeci);
                if (!live) {
                    ASSERT_LE(now, before[i] + 1e-4F)
                        << "flexion without heartbeat, seed " << seed << " step " << step;
                }
                if (stopped) {
                    ASSERT_EQ(now, before[i]) << "moved while stopped, seed " << seed;
                }
                flexed = flexed || now > before[i] + 1e-4F;
            }
            ASSERT_LE(status.speedDps, config.speedCapDps);
            flexingTicks += flexed ? 1 : 0;
            estopFreezes += stopped ? 1 : 0;
        }
    }
    std::printf("flexing ticks %d, watchdog trips %d, stopped ticks %d\n", flexingTicks,
                watchdogTrips, estopFreezes);
    // The random walk must actually have driven the hand and hit each safety path.
    EXPECT_GT(flexingTicks, 1000);
    EXPECT_GT(watchdogTrips, 50);
    EXPECT_GT(estopFreezes, 1000);
}

TEST(FirmwareSafety, EStopStopsMotionWithinOneTick) {
    for (std::uint32_t seed = 1; seed <= 200; ++seed) {
        std::mt19937 rng(seed);
        exo::FirmwareCore core(exo::FirmwareConfig{}, 0);
        std::uint32_t now = 0;
        auto hb = frameBytes(1, Command::Heartbeat);
        core.receive(hb.data(), hb.size(), now);
        const auto mode = frameBytes(2, Command::SetMode, {1});
        core.receive(mode.data(), mode.size(), now);
        const auto move = frameBytes(3, Command::SetTargets, targetsPayload(1200, 60));
        core.receive(move.data(), move.size(), now);
        const int ticks = 5 + static_cast<int>(rng() % 150);
        for (int t = 0; t < ticks; ++t) {
            now += 10;
            if (t % 5 == 0) {
                core.receive(hb.data(), hb.size(), now);
            }
            core.tick(now);
        }
        const float before = core.outputDeg(0);
        const auto stop = frameBytes(4, Command::EStop);
        core.receive(stop.data(), stop.size(), now);
        now += 10;
        core.tick(now);
        EXPECT_EQ(core.outputDeg(0), before) << "seed " << seed;
        EXPECT_EQ(core.status(now).motion, exo::MotionState::Stopped);
    }
}

} // namespace
} // namespace neurohand::test
