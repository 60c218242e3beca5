// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/data/windows.h>
#include <neurohand/engine/realtime/decision_policy.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace neurohand::engine {
namespace {

constexpr double kHop = 0.125;

DecisionPolicyConfig noSmoothing() {
    DecisionPolicyConfig c;
    c.smoothingSec = 0.0;
    c.minDwellSec = 0.25;
    c.refractorySec = 1.0;
    return c;
}

TEST(DecisionPolicy, MoveNeedsTheOnThresholdHeldForTheDwell) {
    DecisionPolicy policy(noSmoothing());
    double t = 0.0;
    EXPECT_FALSE(policy.update(0.9, t, false).move); // candidate starts
    t += kHop;
    EXPECT_FALSE(policy.update(0.9, t, false).move); // 0.125 s < dwell
    t += kHop;
    const auto out = policy.update(0.9, t, false); // 0.25 s = dwell
    EXPECT_TRUE(out.move);
    EXPECT_TRUE(out.changed);
}

TEST(DecisionPolicy, HysteresisHoldsMoveBetweenTheThresholds) {
    DecisionPolicy policy(noSmoothing());
    double t = 0.0;
    for (int i = 0; i < 3; ++i, t += kHop) {
        policy.update(0.9, t, false);
    }
    // 0.5 lies between off (0.4) and on (0.6): the state stays move.
    for (int i = 0; i < 10; ++i, t += kHop) {
        EXPECT_TRUE(policy.update(0.5, t, false).move);
    }
}

TEST(DecisionPolicy, ABriefSpikeShorterThanTheDwellNeverMoves) {
    DecisionPolicy policy(noSmoothing());
    double t = 0.0;
    EXPECT_FALSE(policy.update(0.95, t, false).move);
    t += kHop;
    EXPECT_FALSE(policy.update(0.1, t, false).move);
    t += kHop;
    EXPECT_FALSE(policy.update(0.95, t, false).move); // dwell restarts
}

TEST(DecisionPolicy, GatedWindowForcesRestAtOnce) {
    DecisionPolicy policy(noSmoothing());
    double t = 0.0;
    for (int i = 0; i < 3; ++i, t += kHop) {
        policy.update(0.9, t, false);
    }
    const auto out = policy.update(0.9, t, true);
    EXPECT_FALSE(out.move);
    EXPECT_TRUE(out.changed);
    EXPECT_TRUE(out.gated);
}

TEST(DecisionPolicy, RefractoryPeriodSuppressesANewMovement) {
    DecisionPolicy policy(noSmoothing());
    double t = 0.0;
    for (int i = 0; i < 3; ++i, t += kHop) {
        policy.update(0.9, t, false);
    }
    for (int i = 0; i < 3; ++i, t += kHop) {
        policy.update(0.1, t, false);
    }
    const double endedAt = t - kHop;
    bool sawRefractory = false;
    double movedAt = -1;
    for (int i = 0; i < 20 && movedAt < 0; ++i, t += kHop) {
        const auto out = policy.update(0.9, t, false);
        sawRefractory = sawRefractory || out.refractory;
        if (out.move) {
            movedAt = t;
        }
    }
    EXPECT_TRUE(sawRefractory);
    ASSERT_GT(movedAt, 0);
    EXPECT_GE(movedAt - endedAt, 1.0);
}

TEST(DecisionPolicy, SmoothingFollowsTheExponentialTimeConstant) {
    DecisionPolicyConfig c;
    c.smoothingSec = 0.5;
    DecisionPolicy policy(c);
    policy.update(0.0, 0.0, false);
    const auto out = policy.update(1.0, 0.5, false);
    EXPECT_NEAR(out.smoothedProbability, 1.0 - std::exp(-1.0), 1e-12);
}

TEST(DecisionPolicy, NonFiniteProbabilityIsTreatedAsGated) {
    DecisionPolicy policy(noSmoothing());
    const auto out = policy.update(std::numeric_limits<double>::quiet_NaN(), 0.0, false);
    EXPECT_TRUE(out.gated);
    EXPECT_FALSE(out.move);
}

TEST(DecisionPolicy, ResetAtCueDropsALatchedMoveAndHoldsRest) {
    DecisionPolicyConfig c = noSmoothing();
    c.cueHoldSec = 1.0;
    DecisionPolicy policy(c);
    double t = 0.0;
    for (int i = 0; i < 3; ++i, t += kHop) {
        policy.update(0.9, t, false);
    }
    ASSERT_TRUE(policy.moving());
    // Between the thresholds the latched move would be held (hysteresis) without the reset.
    policy.resetAtCue(t);
    EXPECT_FALSE(policy.moving());
    const double cueAt = t;
    double movedAt = -1.0;
    bool sawHold = false;
    for (int i = 0; i < 20 && movedAt < 0; ++i, t += kHop) {
        const auto out = policy.update(0.9, t, false);
        sawHold = sawHold || out.cueHold;
        EXPECT_FALSE(out.refractory); // the reset clears the refractory period too
        if (out.move) {
            movedAt = t;
        }
    }
    EXPECT_TRUE(sawHold);
    ASSERT_GT(movedAt, 0.0);
    // The windows inside the hold are ignored, so the dwell starts after it: the move comes
    // one dwell after the first window past the hold.
    EXPECT_GE(movedAt - cueAt, 1.0 + c.minDwellSec - 1e-9);
    EXPECT_LT(movedAt - cueAt, 1.0 + c.minDwellSec + kHop + 1e-9);
}

TEST(DecisionPolicy, WindowsInsideTheCueHoldDoNotReachTheSmoothing) {
    // A transient right after a cue (the previous state, the reaction to the cue) must not
    // carry into the decision: the smoothing starts from the first window after the hold.
    DecisionPolicyConfig c;
    c.smoothingSec = 10.0; // slow: any held window fed in would dominate
    DecisionPolicy policy(c);
    policy.resetAtCue(0.0);
    double t = kHop;
    for (; t < c.cueHoldSec - 1e-9; t += kHop) {
        const auto out = policy.update(1.0, t, false);
        EXPECT_TRUE(out.cueHold) << t;
        EXPECT_FALSE(out.move);
    }
    const auto first = policy.update(0.1, t, false);
    EXPECT_FALSE(first.cueHold);
    EXPECT_DOUBLE_EQ(first.smoothedProbability, 0.1);
}

TEST(DecisionPolicy, DefaultHoldIsTheCueOffsetPlusOneWindow) {
    EXPECT_DOUBLE_EQ(DecisionPolicyConfig{}.cueHoldSec, data::kCueOffsetSec + 1.0);
}

TEST(DecisionPolicy, WithoutAResetAMoveHeldAcrossTheCueStays) {
    DecisionPolicy policy(noSmoothing());
    double t = 0.0;
    for (int i = 0; i < 3; ++i, t += kHop) {
        policy.update(0.9, t, false);
    }
    // 0.5 is between off and on: nothing ends the movement (the bug the cue reset fixes).
    for (int i = 0; i < 16; ++i, t += kHop) {
        EXPECT_TRUE(policy.update(0.5, t, false).move);
    }
}

} // namespace
} // namespace neurohand::engine
