// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/exo/modes.h>

#include <gtest/gtest.h>

namespace neurohand::test {
namespace {

namespace exo = neurohand::engine::exo;
using engine::Decision;

constexpr std::int64_t kMs = 1'000'000;

exo::HandLimits defaultLimits() {
    return exo::HandLimits::fromDeviceInfo(exo::DeviceInfo{});
}

Decision decide(bool move, std::vector<std::string> gates = {}) {
    return Decision{move, move ? 0.9 : 0.1, 0, std::move(gates)};
}

TEST(Modes, MakeCommandClampsGripAndSpeed) {
    auto limits = defaultLimits();
    limits.fingers[1] = {100, 1100};
    const auto cmd = exo::makeCommand(limits, 50.0, 40.0);
    EXPECT_EQ(cmd.targetsDeci[0], 600);
    EXPECT_EQ(cmd.targetsDeci[1], 600);
    EXPECT_EQ(cmd.speedDps, 40);
    const auto wild = exo::makeCommand(limits, 250.0, 1e9);
    EXPECT_EQ(wild.targetsDeci[0], 1200);
    EXPECT_EQ(wild.targetsDeci[1], 1100);
    EXPECT_EQ(wild.speedDps, 60);
    const auto negative = exo::makeCommand(limits, -20.0, 0.0);
    EXPECT_EQ(negative.targetsDeci[1], 100);
    EXPECT_EQ(negative.speedDps, 1);
}

TEST(Modes, MovementSecondsIncludesTheRamp) {
    EXPECT_DOUBLE_EQ(exo::movementSeconds(120.0, 60.0, 240.0), 2.25);
    // Too short to reach full speed: triangle profile, 2·sqrt(d/a).
    EXPECT_DOUBLE_EQ(exo::movementSeconds(6.0, 60.0, 240.0), 2.0 * 0.15811388300841897);
}

TEST(ActiveMode, ClosesAfterTheDwellAndOpensAfterRest) {
    exo::ActiveMode mode(defaultLimits(), {500 * kMs, 80.0, 40.0});
    EXPECT_FALSE(mode.onDecision(decide(true), 0));
    EXPECT_FALSE(mode.onDecision(decide(true), 250 * kMs));
    const auto close = mode.onDecision(decide(true), 500 * kMs);
    ASSERT_TRUE(close);
    EXPECT_EQ(close->targetsDeci[3], 960); // 80 % of 0..120°
    EXPECT_EQ(close->speedDps, 40);
    EXPECT_EQ(mode.pose(), exo::HandPose::Closed);
    EXPECT_FALSE(mode.onDecision(decide(true), 600 * kMs)); // already closed
    EXPECT_FALSE(mode.onDecision(decide(false), 700 * kMs));
    const auto open = mode.onDecision(decide(false), 1200 * kMs);
    ASSERT_TRUE(open);
    EXPECT_EQ(open->targetsDeci[3], 0);
}

TEST(ActiveMode, GatedDecisionsNeitherMoveNorCountTowardsTheDwell) {
    exo::ActiveMode mode(defaultLimits(), {500 * kMs, 80.0, 40.0});
    EXPECT_FALSE(mode.onDecision(decide(true), 0));
    EXPECT_FALSE(mode.onDecision(decide(true, {"artifact"}), 300 * kMs));
    EXPECT_FALSE(mode.onDecision(decide(true), 600 * kMs)); // dwell restarted at 600 ms
    EXPECT_FALSE(mode.onDecision(decide(true), 1000 * kMs));
    EXPECT_TRUE(mode.onDecision(decide(true), 1100 * kMs));
}

TEST(ActiveMode, AFlickeringDecisionNeverCompletesTheDwell) {
    exo::ActiveMode mode(defaultLimits(), {500 * kMs, 80.0, 40.0});
    for (int i = 0; i < 40; ++i) {
        EXPECT_FALSE(mode.onDecision(decide(i % 4 != 3), i * 200 * kMs)) << i;
    }
}

TEST(PassiveAssistMode, RunsTheConfiguredRepetitions) {
    // 60 % of 120° = 72° in 3 s → 24 °/s; movement with ramp 72/24 + 24/240 = 3.1 s.
    exo::PassiveAssistMode mode(defaultLimits(), {3.0, 1.0, 60.0, 2});
    EXPECT_DOUBLE_EQ(mode.speedDps(), 24.0);
    std::vector<std::pair<std::int64_t, std::uint16_t>> commands;
    for (std::int64_t t = 0; t <= 20'000 * kMs; t += 10 * kMs) {
        if (auto cmd = mode.update(t)) {
            commands.emplace_back(t / kMs, cmd->targetsDeci[0]);
        }
    }
    ASSERT_EQ(commands.size(), 4U);
    EXPECT_EQ(commands[0], std::make_pair(std::int64_t{0}, std::uint16_t{720}));
    EXPECT_EQ(commands[1], std::make_pair(std::int64_t{4100}, std::uint16_t{0}));
    EXPECT_EQ(commands[2], std::make_pair(std::int64_t{8200}, std::uint16_t{720}));
    EXPECT_EQ(commands[3], std::make_pair(std::int64_t{12300}, std::uint16_t{0}));
    EXPECT_TRUE(mode.finished());
    EXPECT_EQ(mode.completedRepetitions(), 2);
}

TEST(PassiveAssistMode, APaceFasterThanTheCapMovesAtTheCap) {
    exo::PassiveAssistMode mode(defaultLimits(), {0.5, 0.0, 100.0, 1});
    EXPECT_DOUBLE_EQ(mode.speedDps(), 60.0); // 120°/0.5 s = 240 °/s, capped
    const auto first = mode.update(0);
    ASSERT_TRUE(first);
    EXPECT_EQ(first->speedDps, 60);
    EXPECT_FALSE(mode.update(2000 * kMs)); // the movement needs 2.25 s, not 0.5 s
}

TEST(AssistAsNeededMode, CompletesTheMovementWhenNoIntentComesInTime) {
    exo::AssistAsNeededMode mode(defaultLimits(), {5.0, 300 * kMs, 80.0, 30.0, 2.0});
    EXPECT_FALSE(mode.update(0));
    mode.cue(1000 * kMs);
    EXPECT_FALSE(mode.onDecision(decide(false), 3000 * kMs));
    EXPECT_FALSE(mode.update(5990 * kMs));
    const auto assist = mode.update(6000 * kMs);
    ASSERT_TRUE(assist);
    EXPECT_EQ(assist->targetsDeci[0], 960);
    EXPECT_EQ(mode.lastOutcome(), exo::AssistAsNeededMode::Outcome::Assisted);
    EXPECT_DOUBLE_EQ(mode.lastLatencySec(), 5.0);
    // 96° at 30 °/s: 3.2 + 0.125 s, then a 2 s hold, then open.
    EXPECT_FALSE(mode.update(11'300 * kMs));
    const auto open = mode.update(11'330 * kMs);
    ASSERT_TRUE(open);
    EXPECT_EQ(open->targetsDeci[0], 0);
}

TEST(AssistAsNeededMode, IntentWithinTheWindowClosesTheHand) {
    exo::AssistAsNeededMode mode(defaultLimits(), {5.0, 300 * kMs, 80.0, 30.0, 2.0});
    mode.cue(0);
    EXPECT_FALSE(mode.onDecision(decide(true), 2000 * kMs));
    EXPECT_FALSE(mode.onDecision(decide(true, {"contact"}), 2200 * kMs)); // gate resets dwell
    EXPECT_FALSE(mode.onDecision(decide(true), 2400 * kMs));
    const auto close = mode.onDecision(decide(true), 2700 * kMs);
    ASSERT_TRUE(close);
    EXPECT_EQ(mode.lastOutcome(), exo::AssistAsNeededMode::Outcome::Intent);
    EXPECT_DOUBLE_EQ(mode.lastLatencySec(), 2.7);
    EXPECT_FALSE(mode.update(5000 * kMs)); // no assisted close after a successful trial
}

TEST(IdleMode, OpensOnceAtTheRelaxSpeed) {
    exo::IdleMode mode(defaultLimits());
    const auto cmd = mode.update(0);
    ASSERT_TRUE(cmd);
    EXPECT_EQ(cmd->targetsDeci[2], 0);
    EXPECT_EQ(cmd->speedDps, 30);
    EXPECT_FALSE(mode.update(1000 * kMs));
}

} // namespace
} // namespace neurohand::test
