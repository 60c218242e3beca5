// SPDX-License-Identifier: GPL-3.0-or-later
// Randomised command sequences against the firmware core, on a clock that crosses the 32-bit
// wrap: whatever arrives (valid, invalid, corrupted, garbage, heartbeat gaps, faults, a hand moved
// while unpowered, resets), every invariant of exo_invariants.h holds after every receive() and
// every tick(), and an e-stop stops motion in the tick that follows it.
#include "exo_invariants.h"
#include "exo_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>

namespace neurohand::test {
namespace {

using exo::Command;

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
    config.feedbackMask = rng() % 3 == 0 ? static_cast<std::uint8_t>(rng() % 32) : 0;
    return config;
}

/// 2^32 − 5000 ms: every run crosses the wrap of the board's millisecond counter.
constexpr std::uint32_t kNearWrapMs = 0xFFFFFFFFU - 4999U;

struct Fuzzer {
    std::mt19937 rng;
    exo::FirmwareConfig config;
    exo::MemoryFirmwareStorage storage;
    std::optional<exo::FirmwareCore> core;
    InvariantChecker checker;
    std::uint32_t nowMs = kNearWrapMs;
    std::uint8_t seq = 1;
    bool heartbeats = true;
    std::uint32_t phaseEndMs = kNearWrapMs;
    /// Where each finger physically is: follows the servo while powered, moved by hand while not
    /// (what a feedback sensor reads).
    std::array<std::uint16_t, exo::kFingerCount> handDeci{};
    std::string failure;
    int resets = 0;
    int powerOns = 0;
    int estopClears = 0;
    bool buttonPressed = false;

    Fuzzer(std::uint32_t seed, const exo::FirmwareConfig& cfg)
        : rng(seed)
        , config(cfg)
        , checker(cfg) {
        core.emplace(config, storage,
                     exo::BootInfo{exo::ResetCause::PowerOn, static_cast<std::uint32_t>(rng())},
                     nowMs);
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            handDeci[i] = config.limits[i].minDeci;
        }
    }

    void fail(const std::string& what) {
        if (failure.empty() && !what.empty()) {
            failure = what;
        }
    }

    std::uint16_t randomAngle(std::size_t finger) {
        const auto& l = config.limits[finger];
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
        checker.before(*core);
        const std::uint16_t faultsBefore = core->status(nowMs).faults;
        core->receive(bytes.data(), bytes.size(), nowMs);
        std::vector<std::uint8_t> out(core->pendingOutput());
        out.resize(core->takeOutput(out.data(), out.size()));
        fail(checker.afterReceive(*core, bytes.data(), bytes.size(), nowMs, out));
        if ((faultsBefore & exo::kFaultEStop) != 0 &&
            (core->status(nowMs).faults & exo::kFaultEStop) == 0) {
            ++estopClears;
        }
    }

    void send(Command command, std::vector<std::uint8_t> payload = {}) {
        seq = static_cast<std::uint8_t>(seq % 255 + 1); // 1..255, never the unsolicited 0
        deliver(frameBytes(seq, command, std::move(payload)));
    }

    void hook(void (*apply)(Fuzzer&)) {
        checker.before(*core);
        apply(*this);
        std::vector<std::uint8_t> out(core->pendingOutput());
        out.resize(core->takeOutput(out.data(), out.size()));
        fail(checker.afterReceive(*core, nullptr, 0, nowMs, out));
    }

    void randomAction() {
        switch (rng() % 16) {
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
            send(Command::SetTargets, payload);
            break;
        }
        case 3:
            send(Command::SetMode, {static_cast<std::uint8_t>(rng() % 6)});
            break;
        case 4:
            if (rng() % 12 == 0) {
                send(Command::EStop);
            }
            break;
        case 5:
            send(Command::ClearEStop);
            break;
        case 6:
            send(Command::ClearFaults);
            break;
        case 7:
            send(Command::StatusRequest);
            break;
        case 8: {
            std::vector<std::uint8_t> garbage(rng() % 80);
            for (auto& g : garbage) {
                g = static_cast<std::uint8_t>(rng() % 3 == 0 ? exo::kStartByte : rng());
            }
            // Garbage may hold a start byte that swallows the next frame; a seq-0 frame inside it
            // is possible but harmless for the checker (no reply expected, see exo_invariants.h).
            for (auto& g : garbage) {
                if (g == 0) {
                    g = 1;
                }
            }
            deliver(garbage);
            break;
        }
        case 9: {
            std::vector<std::uint8_t> payload(rng() % exo::kMaxPayload);
            for (auto& p : payload) {
                p = static_cast<std::uint8_t>(rng());
            }
            send(static_cast<Command>(rng() % 256), payload);
            break;
        }
        case 10:
            if (rng() % 50 == 0) {
                hook([](Fuzzer& f) { f.core->reportStall(f.rng() % 6); });
            } else if (rng() % 50 == 0) {
                hook([](Fuzzer& f) {
                    f.core->reportSupplyMv(static_cast<std::uint16_t>(3500 + f.rng() % 2000));
                });
            } else if (rng() % 80 == 0) {
                hook([](Fuzzer& f) { f.core->emergencyStop(); });
                checker.onLocalEStop();
            } else if (rng() % (buttonPressed ? 2U : 600U) == 0) {
                buttonPressed = !buttonPressed; // the button as a level, held for a while
                hook([](Fuzzer& f) { f.core->setEStopButton(f.buttonPressed); });
                if (buttonPressed) {
                    checker.onLocalEStop();
                }
            }
            break;
        case 11:
        case 12: {
            // POWER_ON: mostly at where the hand is (as a careful host would), sometimes anywhere.
            std::array<std::uint16_t, exo::kFingerCount> angles{};
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                angles[i] = rng() % 3 == 0 ? randomAngle(i) : handDeci[i];
            }
            std::vector<std::uint8_t> payload(exo::kPowerOnSize);
            exo::encodePowerOn(angles, payload.data());
            const std::uint8_t before = core->status(nowMs).powerMask;
            send(Command::PowerOn, payload);
            powerOns += core->status(nowMs).powerMask != before ? 1 : 0;
            break;
        }
        case 13:
            send(Command::Hello, {static_cast<std::uint8_t>(rng() % 8 == 0 ? 1 : 2)});
            break;
        case 14:
            // The patient or therapist moves an unpowered finger by hand.
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                if (!core->servoPowered(i) && rng() % 2 == 0) {
                    handDeci[i] = randomAngle(i) % (exo::kServoTravelDeci + 1);
                }
            }
            break;
        default:
            if (rng() % 40 == 0) {
                reset();
            }
            break;
        }
    }

    /// A reset of the board: a new core over the same storage, the clock running on.
    void reset() {
        const auto faults = core->status(nowMs).faults;
        const auto boot = core->bootId();
        nowMs += 300 + rng() % 1700; // boot time
        core.emplace(config, storage,
                     exo::BootInfo{exo::ResetCause::Watchdog, static_cast<std::uint32_t>(rng())},
                     nowMs);
        fail(checker.afterReset(*core, faults, boot, nowMs));
        ++resets;
    }

    void tick(std::uint32_t stepMs) {
        // The sensors read where the hand is; a powered servo takes the finger with it.
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            if (core->servoPowered(i)) {
                handDeci[i] = core->outputDeci(i);
            }
            const auto noise = rng() % 200 == 0 ? static_cast<int>(rng() % 400) - 200 : 0;
            core->reportMeasuredDeci(
                i, static_cast<std::uint16_t>(std::clamp(handDeci[i] + noise, 0, 1800)), nowMs);
        }
        checker.before(*core);
        if (rng() % 50 == 0) {
            // The supply recovers from a dip: CLEAR_FAULTS is refused only while it is low.
            core->reportSupplyMv(5000);
        }
        nowMs += stepMs;
        core->tick(nowMs);
        std::vector<std::uint8_t> out(core->pendingOutput());
        out.resize(core->takeOutput(out.data(), out.size()));
        fail(checker.afterTick(*core, nowMs, stepMs));
    }
};

TEST(FirmwareSafety, RandomCommandSequencesKeepEveryInvariant) {
    int flexingTicks = 0;  // ticks in which some finger flexed: the run really moved the hand
    int watchdogTrips = 0; // the heartbeat-loss path was exercised
    int stoppedTicks = 0;  // the e-stop / brown-out path was exercised
    int resets = 0;
    int powerOns = 0;
    int estopClears = 0;
    for (std::uint32_t seed = 1; seed <= 60; ++seed) {
        std::mt19937 configRng(seed * 7919U);
        const auto config = randomConfig(configRng);
        Fuzzer f(seed, config);
        ASSERT_TRUE(f.core->configValid());
        for (int step = 0; step < 4000; ++step) {
            if (static_cast<std::int32_t>(f.nowMs - f.phaseEndMs) >= 0) {
                // Alternate links with and without heartbeats.
                f.heartbeats = f.rng() % 3 != 0;
                f.phaseEndMs = f.nowMs + 100 + f.rng() % 1500;
            }
            if (f.heartbeats && f.rng() % 10 != 0) {
                f.send(Command::Heartbeat);
            }
            const int actions = static_cast<int>(f.rng() % 3);
            for (int a = 0; a < actions; ++a) {
                if (f.rng() % 2 == 0) {
                    f.randomAction();
                }
            }
            std::array<float, exo::kFingerCount> before{};
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                before[i] = f.core->outputDeg(i);
            }
            const auto faultsBefore = f.core->status(f.nowMs).faults;
            f.tick(1 + f.rng() % 70);
            ASSERT_TRUE(f.failure.empty())
                << f.failure << " (seed " << seed << ", step " << step << ", t " << f.nowMs << ")";
            const auto status = f.core->status(f.nowMs);
            if ((faultsBefore & exo::kFaultWatchdog) == 0 &&
                (status.faults & exo::kFaultWatchdog) != 0) {
                ++watchdogTrips;
            }
            bool flexed = false;
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                flexed = flexed || f.core->outputDeg(i) > before[i] + 1e-4F;
            }
            flexingTicks += flexed ? 1 : 0;
            stoppedTicks += (status.faults & (exo::kFaultEStop | exo::kFaultBrownOut)) != 0;
        }
        resets += f.resets;
        powerOns += f.powerOns;
        estopClears += f.estopClears;
    }
    std::printf("flexing ticks %d, watchdog trips %d, stopped ticks %d, resets %d, power-ons %d, "
                "e-stop clears %d\n",
                flexingTicks, watchdogTrips, stoppedTicks, resets, powerOns, estopClears);
    // The random walk must actually have driven the hand and hit each safety path.
    EXPECT_GT(flexingTicks, 1000);
    EXPECT_GT(watchdogTrips, 50);
    EXPECT_GT(stoppedTicks, 1000);
    EXPECT_GT(resets, 30);
    EXPECT_GT(powerOns, 200);
    EXPECT_GT(estopClears, 50);
}

/// The checker itself must catch a firmware that re-powers on CLEAR_ESTOP (the v1 behaviour):
/// modelled by powering through a hook, which the checker sees as power-on without POWER_ON.
TEST(FirmwareSafety, TheCheckerCatchesPowerWithoutPowerOn) {
    exo::MemoryFirmwareStorage storage;
    exo::FirmwareConfig config;
    exo::FirmwareCore core(config, storage, {}, 0);
    InvariantChecker checker(config);
    const auto hello = frameBytes(1, Command::Hello, {exo::kProtocolVersion});
    const auto hb = frameBytes(2, Command::Heartbeat);
    const auto on = frameBytes(3, Command::PowerOn, powerOnPayload(0));
    std::vector<std::uint8_t> out(512);
    for (const auto* bytes : {&hello, &hb}) {
        checker.before(core);
        core.receive(bytes->data(), bytes->size(), 10);
        out.resize(core.takeOutput(out.data(), 512));
        EXPECT_EQ(checker.afterReceive(core, bytes->data(), bytes->size(), 10, out), "");
        out.resize(512);
    }
    // Deliver POWER_ON but tell the checker nothing arrived: it must object.
    checker.before(core);
    core.receive(on.data(), on.size(), 10);
    out.resize(core.takeOutput(out.data(), 512));
    EXPECT_NE(checker.afterReceive(core, nullptr, 0, 10, {}), "");
}

TEST(FirmwareSafety, EStopStopsMotionWithinOneTick) {
    for (std::uint32_t seed = 1; seed <= 200; ++seed) {
        std::mt19937 rng(seed);
        exo::MemoryFirmwareStorage storage;
        std::uint32_t now = kNearWrapMs + static_cast<std::uint32_t>(rng() % 6000);
        exo::FirmwareCore core(exo::FirmwareConfig{}, storage, {}, now);
        const auto hello = frameBytes(9, Command::Hello, {exo::kProtocolVersion});
        core.receive(hello.data(), hello.size(), now);
        auto hb = frameBytes(1, Command::Heartbeat);
        core.receive(hb.data(), hb.size(), now);
        const auto on = frameBytes(8, Command::PowerOn, powerOnPayload(0));
        core.receive(on.data(), on.size(), now);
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
        ASSERT_GT(before, 0.0F) << "seed " << seed;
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
