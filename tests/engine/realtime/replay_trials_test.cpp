// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/decision_policy.h>
#include <neurohand/engine/realtime/replay_session.h>
#include <neurohand/engine/realtime/simulated_headset.h>

#include <gtest/gtest.h>

namespace neurohand::engine {
namespace {

// 40 s of the simulated headset, alternating 4-s rest / move cues: ten labelled blocks.
ReplaySource alternatingReplay() {
    SimulatedHeadsetConfig config;
    config.script = IntentScript::Alternate;
    config.restSec = 4.0;
    config.moveSec = 4.0;
    config.seed = 3;
    return ReplaySource(simulatedRecording(config, 40.0), 0.0, 0);
}

ReplayReport replayWithConstantScore(bool cueReset, double scoreDelaySec = 0.0) {
    auto source = alternatingReplay();
    auto engine = DecoderEngine::create(
        dsp::PreprocessConfig{}, source.info(),
        [](const SampleMatrix&) -> Result<double> { return 0.9; }, DecoderConfig{});
    EXPECT_TRUE(engine.has_value());
    auto rule = data::LabelRule::parse("rest=rest,move=move");
    EXPECT_TRUE(rule.has_value());
    ReplayOptions options;
    options.cueReset = cueReset;
    options.trialScoreDelaySec = scoreDelaySec;
    auto report = runReplay(source, *engine, *rule, options);
    EXPECT_TRUE(report.has_value()) << report.error().message();
    return std::move(*report);
}

TEST(SimulatedRecording, HoldsTheSamplesAndTheCueBlocksWithDurations) {
    const auto source = alternatingReplay();
    const auto& r = source.recording();
    EXPECT_EQ(r.sampleCount(), 40 * 128);
    ASSERT_EQ(r.events.size(), 10U);
    for (std::size_t i = 0; i < r.events.size(); ++i) {
        EXPECT_NEAR(r.events[i].onsetSec, 4.0 * static_cast<double>(i), 1.0 / 128.0);
        EXPECT_NEAR(r.events[i].durationSec, 4.0, 1.0 / 128.0);
        EXPECT_EQ(r.events[i].label, i % 2 == 0 ? "rest" : "move");
    }
}

TEST(ReplayTrials, ScoresEveryBlockAsATrial) {
    const auto report = replayWithConstantScore(false);
    // Decisions start after 2 s (warm-up + window): the first rest block is still a trial.
    ASSERT_EQ(report.trials.size(), 10U);
    for (const auto& t : report.trials) {
        EXPECT_TRUE(t.decodedMove); // p = 0.9 everywhere
        EXPECT_EQ(t.correct, t.cue == Cue::Move);
    }
    // Without a reset the movement latched in the first block is held through every later one.
    for (std::size_t i = 1; i < report.trials.size(); ++i) {
        ASSERT_TRUE(report.trials[i].firstMoveDelaySec.has_value());
        EXPECT_LT(*report.trials[i].firstMoveDelaySec, 0.2) << "trial " << i;
    }
}

TEST(ReplayTrials, CueResetRestartsThePolicyAtEveryBlock) {
    // The window ending exactly at a cue was decided before the block holding the cue: it is
    // the last one of the old trial's state, so scoring starts one hop later.
    const auto report = replayWithConstantScore(true, 0.13);
    ASSERT_EQ(report.trials.size(), 10U);
    std::size_t resets = 0;
    for (const auto& d : report.decisions) {
        resets += d.cueReset ? 1 : 0;
    }
    // One per block; the one of the block at 0 s is applied at the first window (2 s).
    EXPECT_EQ(resets, 10U);
    for (std::size_t i = 1; i < report.trials.size(); ++i) {
        ASSERT_TRUE(report.trials[i].firstMoveDelaySec.has_value());
        // Rest from the cue for the hold (1.5 s: its windows are ignored), then the movement
        // again (p = 0.9) once it has held for the dwell.
        const DecisionPolicyConfig policy;
        const double expected = policy.cueHoldSec + policy.minDwellSec;
        EXPECT_GE(*report.trials[i].firstMoveDelaySec, expected - 0.07) << "trial " << i;
        EXPECT_LE(*report.trials[i].firstMoveDelaySec, expected + 0.2) << "trial " << i;
    }
}

} // namespace
} // namespace neurohand::engine
