// SPDX-License-Identifier: GPL-3.0-or-later
#include "shared_data.h"

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/realtime/replay_session.h>
#include <neurohand/engine/realtime/replay_source.h>

#include <gtest/gtest.h>

namespace neurohand::engine {
namespace {

constexpr const char* kR03 = "eegmmidb/S001/S001R03.edf";

TEST(ReplaySource, DeliversEverySampleAndEventOfARealRecordingInOrder) {
    NEUROHAND_REQUIRE_DATA(kR03);
    auto source = ReplaySource::open(test::sharedDataFile(kR03), 0.0, 100);
    ASSERT_TRUE(source.has_value()) << source.error().message();
    auto& replay = **source;
    EXPECT_DOUBLE_EQ(replay.info().sampleRateHz, 160.0);
    EXPECT_EQ(replay.info().channelLabels.size(), 64U);
    EXPECT_TRUE(hasCapability(replay.info().capabilities, SourceCapability::GroundTruth));
    ASSERT_TRUE(replay.start().has_value());
    SampleBlock block;
    std::uint64_t samples = 0;
    std::uint64_t expectedCounter = 0;
    std::vector<Event> events;
    while (!replay.atEnd()) {
        const auto n = replay.read(block, std::chrono::milliseconds(100));
        ASSERT_TRUE(n.has_value()) << n.error().message();
        for (auto c : block.counter) {
            ASSERT_EQ(c, expectedCounter++);
        }
        samples += *n;
        events.insert(events.end(), block.events.begin(), block.events.end());
    }
    EXPECT_EQ(samples, 20000U); // 125 one-second records at 160 Hz
    EXPECT_EQ(events, replay.recording().events);
    EXPECT_EQ(events.size(), 30U);
    const auto end = replay.read(block, std::chrono::milliseconds(10));
    ASSERT_FALSE(end.has_value());
    EXPECT_EQ(end.error().code, ErrorCode::Io);
}

TEST(ReplaySource, PacedReplayDoesNotRunAheadOfItsSpeed) {
    NEUROHAND_REQUIRE_DATA(kR03);
    auto source = ReplaySource::open(test::sharedDataFile(kR03), 20.0, 160);
    ASSERT_TRUE(source.has_value());
    ASSERT_TRUE((*source)->start().has_value());
    const auto begin = std::chrono::steady_clock::now();
    SampleBlock block;
    std::uint64_t samples = 0;
    while (samples < 3200) { // 20 s of recording = 1 s at 20×
        const auto n = (*source)->read(block, std::chrono::milliseconds(500));
        ASSERT_TRUE(n.has_value());
        samples += *n;
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    EXPECT_LE(static_cast<double>(samples), elapsed * 20.0 * 160.0 + 160.0);
}

TEST(ReplaySource, OptionsNameWhatIsWrong) {
    const auto noFile = ReplaySource::fromOptions({});
    ASSERT_FALSE(noFile.has_value());
    EXPECT_NE(noFile.error().detail.find("file="), std::string::npos);
    const auto badSpeed = ReplaySource::fromOptions({{"file", "x.edf"}, {"speed", "fast"}});
    ASSERT_FALSE(badSpeed.has_value());
    EXPECT_NE(badSpeed.error().detail.find("speed"), std::string::npos);
    const auto missing = ReplaySource::fromOptions({{"file", "/nonexistent/rec.edf"}});
    ASSERT_FALSE(missing.has_value());
    EXPECT_NE(missing.error().detail.find("/nonexistent/rec.edf"), std::string::npos);
}

TEST(WindowTruth, BlocksRuleLabelsWindowsInsideOneBlockOnly) {
    const auto rule = data::LabelRule::parse("eegmmidb");
    ASSERT_TRUE(rule.has_value());
    const std::vector<Event> events = {
        {0.0, 4.2, 1, "T0"}, {4.2, 4.1, 2, "T1"}, {8.3, 4.2, 1, "T0"}};
    EXPECT_EQ(windowTruth(events, *rule, 3.0, 1.0), 0);   // [2,3] in T0
    EXPECT_EQ(windowTruth(events, *rule, 5.5, 1.0), 1);   // [4.5,5.5] in T1
    EXPECT_EQ(windowTruth(events, *rule, 4.6, 1.0), -1);  // straddles T0/T1
    EXPECT_EQ(windowTruth(events, *rule, 20.0, 1.0), -1); // after every block
}

TEST(WindowTruth, WayEegGalRuleFindsGraspsAndInterTrialRest) {
    const auto rule = data::LabelRule::parse("way-eeg-gal");
    ASSERT_TRUE(rule.has_value());
    const std::vector<Event> events = {
        {1.0, 0.3, 0, "HandStart"},        {2.0, 0.3, 0, "FirstDigitTouch"},
        {4.0, 0.3, 0, "BothReleased"},     {10.0, 0.3, 0, "HandStart"},
        {11.0, 0.3, 0, "FirstDigitTouch"}, {13.0, 0.3, 0, "BothReleased"}};
    EXPECT_EQ(windowTruth(events, *rule, 2.65, 1.0), 1); // centred on the touch at 2.15 s
    EXPECT_EQ(windowTruth(events, *rule, 7.0, 1.0), 0);  // between trials, clear of events
    EXPECT_EQ(windowTruth(events, *rule, 9.8, 1.0), -1); // too close to the next HandStart
    EXPECT_EQ(windowTruth(events, *rule, 3.3, 1.0), -1); // inside a trial, not at the touch
}

} // namespace
} // namespace neurohand::engine
