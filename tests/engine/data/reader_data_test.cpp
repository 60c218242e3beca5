// SPDX-License-Identifier: GPL-3.0-or-later
// Reading the real files in ../shared/data. Expected values were checked independently: EDF/BDF
// headers and EDF+ annotations parsed byte by byte with a Python script, XDF chunks walked with
// another, BrainVision/GDF facts from the data README and the .vmrk text.
#include "neurohand/engine/data/reader.h"
#include "shared_data.h"

#include <gtest/gtest.h>

#include <map>

namespace neurohand::engine::data {
namespace {

std::map<std::string, int> countLabels(const Recording& rec) {
    std::map<std::string, int> counts;
    for (const auto& e : rec.events) {
        ++counts[e.label];
    }
    return counts;
}

TEST(ReadRecording, EegmmidbTaskRunHas64ChannelsAt160HzAndThirtyBlocks) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    const auto rec = readRecording(test::sharedDataFile("eegmmidb/S001/S001R03.edf"));
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->format, "EDF+");
    EXPECT_EQ(rec->channelCount(), 64);
    EXPECT_DOUBLE_EQ(rec->sampleRateHz, 160.0);
    EXPECT_EQ(rec->sampleCount(), 125 * 160);
    EXPECT_EQ(rec->channelLabels.front(), "Fc5.");
    EXPECT_EQ(rec->channelLabels.back(), "Iz..");
    // First stored value of Fc5.: digital -57, gain 1 µV per step.
    EXPECT_FLOAT_EQ(rec->samplesUv(0, 0), -57.0F);
    ASSERT_EQ(rec->events.size(), 30U);
    const auto counts = countLabels(*rec);
    EXPECT_EQ(counts.at("T0"), 15);
    EXPECT_EQ(counts.at("T1"), 8);
    EXPECT_EQ(counts.at("T2"), 7);
    EXPECT_EQ(rec->events[0].label, "T0");
    EXPECT_NEAR(rec->events[0].durationSec, 4.2, 1e-9);
    EXPECT_EQ(rec->events[1].label, "T2");
    EXPECT_NEAR(rec->events[1].onsetSec, 4.2, 1e-9);
    EXPECT_NEAR(rec->events[1].durationSec, 4.1, 1e-9);
    for (std::size_t i = 1; i < rec->events.size(); ++i) {
        EXPECT_LE(rec->events[i - 1].onsetSec, rec->events[i].onsetSec);
    }
}

TEST(ReadRecording, EegmmidbBaselineIsSixtySecondsWithOneRestBlock) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R01.edf");
    const auto rec = readRecording(test::sharedDataFile("eegmmidb/S001/S001R01.edf"));
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->sampleCount(), 60 * 160);
    ASSERT_EQ(rec->events.size(), 1U);
    EXPECT_EQ(rec->events[0].label, "T0");
    EXPECT_NEAR(rec->events[0].durationSec, 60.2, 1e-9);
}

TEST(ReadRecording, PlainEdfHas16ChannelsAt256HzScaledToMicrovolts) {
    NEUROHAND_REQUIRE_DATA("formats/test.edf");
    const auto rec = readRecording(test::sharedDataFile("formats/test.edf"));
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->format, "EDF");
    EXPECT_EQ(rec->channelCount(), 16);
    EXPECT_DOUBLE_EQ(rec->sampleRateHz, 256.0);
    EXPECT_EQ(rec->sampleCount(), 60 * 256);
    EXPECT_EQ(rec->channelLabels[2], "EEG T3");
    EXPECT_TRUE(rec->events.empty());
    // digital 16, physical range ±682 over digital ±2046: 16 / 3 µV.
    EXPECT_NEAR(rec->samplesUv(0, 0), 16.0F / 3.0F, 1e-4F);
}

TEST(ReadRecording, BdfDropsStatusChannelAndKeeps41Events) {
    NEUROHAND_REQUIRE_DATA("formats/test.bdf");
    const auto rec = readRecording(test::sharedDataFile("formats/test.bdf"));
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->format, "BDF");
    EXPECT_EQ(rec->channelCount(), 16);
    EXPECT_EQ(rec->channelLabels.back(), "A16");
    EXPECT_DOUBLE_EQ(rec->sampleRateHz, 256.0);
    EXPECT_EQ(rec->sampleCount(), 60 * 256);
    EXPECT_EQ(rec->events.size(), 41U);
    // 24-bit digital -16852 scaled by 262144/8388608 (range ±262144 µV over ±2^23 steps).
    EXPECT_NEAR(rec->samplesUv(0, 0), -526.609F, 1e-3F);
}

TEST(ReadRecording, Gdf2MotorImageryFile) {
    NEUROHAND_REQUIRE_DATA("formats/MI128.gdf");
    const auto rec = readRecording(test::sharedDataFile("formats/MI128.gdf"));
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->format, "GDF 2.10");
    EXPECT_EQ(rec->channelCount(), 6);
    EXPECT_DOUBLE_EQ(rec->sampleRateHz, 128.0);
    EXPECT_EQ(rec->sampleCount(), 49673);
    EXPECT_EQ(rec->events.size(), 280U);
    const auto counts = countLabels(*rec);
    EXPECT_EQ(counts.at("Start of Trial, Trigger at t=0s"), 40);
}

TEST(ReadRecording, BrainVisionHas32ChannelsAt200Hz) {
    NEUROHAND_REQUIRE_DATA("formats/testbva.vhdr");
    const auto rec = readRecording(test::sharedDataFile("formats/testbva.vhdr"));
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->format, "BrainVision");
    EXPECT_EQ(rec->channelCount(), 32);
    EXPECT_DOUBLE_EQ(rec->sampleRateHz, 200.0);
    EXPECT_EQ(rec->sampleCount(), 2112);
    EXPECT_EQ(rec->channelLabels[0], "Fp1");
    EXPECT_EQ(rec->events.size(), 17U);
    EXPECT_EQ(rec->events[1].label, "S  4");
    EXPECT_NEAR(rec->events[1].onsetSec, 107.0 / 200.0, 1e-9);
}

TEST(ReadRecording, XdfOpenBciStreamHas8ChannelsAt1000Hz) {
    NEUROHAND_REQUIRE_DATA("formats/test.xdf");
    const auto rec = readRecording(test::sharedDataFile("formats/test.xdf"));
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->format, "XDF");
    EXPECT_EQ(rec->channelCount(), 8);
    EXPECT_DOUBLE_EQ(rec->sampleRateHz, 1000.0);
    EXPECT_EQ(rec->sampleCount(), 9520);
    EXPECT_EQ(rec->channelLabels[0], "Ch1");
}

} // namespace
} // namespace neurohand::engine::data
