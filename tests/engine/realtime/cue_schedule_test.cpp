// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/cue_schedule.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace neurohand::engine {
namespace {

CueScheduleConfig config(int rest, int move) {
    CueScheduleConfig c;
    c.restTrials = rest;
    c.moveTrials = move;
    c.getReadySec = 2.0;
    c.cueSec = 4.0;
    return c;
}

int longestRun(const std::vector<Cue>& cues) {
    int longest = 0;
    int run = 0;
    for (std::size_t i = 0; i < cues.size(); ++i) {
        run = (i > 0 && cues[i] == cues[i - 1]) ? run + 1 : 1;
        longest = std::max(longest, run);
    }
    return longest;
}

TEST(CueSchedule, ShuffledOrderHasTheRequestedCountsAndShortRuns) {
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        auto c = config(20, 20);
        c.seed = seed;
        auto schedule = CueSchedule::create(c);
        ASSERT_TRUE(schedule.has_value());
        const auto& cues = schedule->cues();
        ASSERT_EQ(cues.size(), 40u);
        EXPECT_EQ(std::count(cues.begin(), cues.end(), Cue::Move), 20);
        EXPECT_LE(longestRun(cues), 2) << "seed " << seed;
    }
}

TEST(CueSchedule, SameSeedSameOrderOtherSeedOtherOrder) {
    auto a = config(10, 10);
    auto b = a;
    b.seed = 2;
    EXPECT_EQ(CueSchedule::create(a)->cues(), CueSchedule::create(a)->cues());
    EXPECT_NE(CueSchedule::create(a)->cues(), CueSchedule::create(b)->cues());
}

TEST(CueSchedule, AlternatingOrderStartsWithRest) {
    auto c = config(2, 3);
    c.alternate = true;
    auto schedule = CueSchedule::create(c);
    ASSERT_TRUE(schedule.has_value());
    EXPECT_EQ(schedule->cues(),
              (std::vector<Cue>{Cue::Rest, Cue::Move, Cue::Rest, Cue::Move, Cue::Move}));
}

TEST(CueSchedule, StepsFollowTheClock) {
    auto c = config(1, 1);
    c.alternate = true;
    auto schedule = CueSchedule::create(c);
    ASSERT_TRUE(schedule.has_value());
    EXPECT_EQ(schedule->at(0.5).phase, CueStep::Phase::GetReady);
    EXPECT_DOUBLE_EQ(schedule->at(0.5).secondsLeft, 1.5);
    const CueStep first = schedule->at(3.0);
    EXPECT_EQ(first.phase, CueStep::Phase::Cue);
    EXPECT_EQ(first.trial, 0);
    EXPECT_EQ(first.cue, Cue::Rest);
    EXPECT_DOUBLE_EQ(first.secondsLeft, 3.0);
    const CueStep second = schedule->at(6.5);
    EXPECT_EQ(second.trial, 1);
    EXPECT_EQ(second.cue, Cue::Move);
    EXPECT_DOUBLE_EQ(second.cueOnsetSec, 6.0);
    EXPECT_EQ(schedule->at(10.0).phase, CueStep::Phase::Finished);
    EXPECT_DOUBLE_EQ(schedule->totalSeconds(), 10.0);
}

TEST(CueSchedule, BreaksLieBetweenCuesOnly) {
    auto c = config(1, 1);
    c.breakSec = 1.0;
    auto schedule = CueSchedule::create(c);
    ASSERT_TRUE(schedule.has_value());
    EXPECT_EQ(schedule->at(6.5).phase, CueStep::Phase::Break);
    EXPECT_EQ(schedule->at(7.5).phase, CueStep::Phase::Cue);
    EXPECT_EQ(schedule->at(7.5).trial, 1);
    EXPECT_EQ(schedule->at(11.0).phase, CueStep::Phase::Finished);
}

TEST(CueSchedule, PauseStopsTheClockAndRestartsTheInterruptedTrial) {
    auto c = config(2, 2);
    auto schedule = CueSchedule::create(c);
    ASSERT_TRUE(schedule.has_value());
    // Trial 1 runs from 6 to 10 s; pause at 8 s for 30 s.
    schedule->pause(8.0);
    EXPECT_TRUE(schedule->paused());
    EXPECT_EQ(schedule->at(20.0).trial, 1);
    EXPECT_DOUBLE_EQ(schedule->activeSeconds(20.0), 8.0);
    schedule->resume(38.0);
    EXPECT_FALSE(schedule->paused());
    EXPECT_EQ(schedule->restartedTrial(), 1);
    const CueStep again = schedule->at(38.0);
    EXPECT_EQ(again.trial, 1);
    EXPECT_DOUBLE_EQ(again.secondsLeft, 4.0); // the whole trial again
    EXPECT_EQ(schedule->at(42.5).trial, 2);
}

TEST(CueSchedule, PauseInGetReadyRestartsNothing) {
    auto schedule = CueSchedule::create(config(1, 1));
    ASSERT_TRUE(schedule.has_value());
    schedule->pause(1.0);
    schedule->resume(5.0);
    EXPECT_EQ(schedule->restartedTrial(), -1);
    EXPECT_DOUBLE_EQ(schedule->at(5.5).secondsLeft, 0.5);
}

TEST(CueSchedule, BadSettingsAreRefused) {
    EXPECT_EQ(CueSchedule::create(config(0, 0)).error().code, ErrorCode::InvalidInput);
    EXPECT_EQ(CueSchedule::create(config(-1, 3)).error().code, ErrorCode::InvalidInput);
    auto c = config(1, 1);
    c.cueSec = 0.0;
    EXPECT_EQ(CueSchedule::create(c).error().code, ErrorCode::InvalidInput);
}

} // namespace
} // namespace neurohand::engine

namespace neurohand::engine {
namespace {

TEST(CueSchedule, UnequalCountsKeepTheirNumbers) {
    auto c = config(3, 7);
    c.seed = 11;
    auto schedule = CueSchedule::create(c);
    ASSERT_TRUE(schedule.has_value());
    const auto& cues = schedule->cues();
    EXPECT_EQ(std::count(cues.begin(), cues.end(), Cue::Move), 7);
    EXPECT_EQ(std::count(cues.begin(), cues.end(), Cue::Rest), 3);
}

} // namespace
} // namespace neurohand::engine
