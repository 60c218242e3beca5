// SPDX-License-Identifier: GPL-3.0-or-later
// The whole offline path on a real run: eegmmidb S001R03 (EDF+, 64 ch, 160 Hz) → montage →
// 250 Hz → 8–40 Hz → 1 s windows with a 0.5 s hop. Expected counts were computed independently
// from the EDF+ annotations with a Python script (30 blocks of 4.1/4.2 s → 7 starts each; the
// first two starts fall before the 1 s settling time).
#include "neurohand/engine/data/reader.h"
#include "neurohand/engine/data/windows.h"
#include "neurohand/engine/dsp/preprocessor.h"
#include "shared_data.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

namespace neurohand::engine::data {
namespace {

TEST(WindowsRealData, EegmmidbTaskRunGives208LabelledWindows) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    const auto rec = readRecording(test::sharedDataFile("eegmmidb/S001/S001R03.edf"));
    ASSERT_TRUE(rec) << rec.error().message();
    auto pre =
        dsp::Preprocessor::create(dsp::PreprocessConfig{}, rec->channelLabels, rec->sampleRateHz);
    ASSERT_TRUE(pre) << pre.error().message();
    const auto processed = pre->processRecording(*rec);
    ASSERT_TRUE(processed) << processed.error().message();
    EXPECT_EQ(processed->sampleCount(), 31250); // ceil(20000 · 25 / 16)
    const auto rule = LabelRule::parse("eegmmidb");
    ASSERT_TRUE(rule);
    WindowOptions options;
    options.hopSec = 0.5;
    options.cueOffsetSec = 0.0; // counted from each block's onset
    const auto set = extractWindows(*processed, *rule, options);
    ASSERT_TRUE(set) << set.error().message();
    EXPECT_EQ(set->candidates, 208U);
    EXPECT_EQ(set->outOfRange, 2U);
    std::size_t moveCandidates = set->moveCount;
    for (const auto& g : set->gated) {
        moveCandidates += g.label == kLabelMove ? 1U : 0U;
    }
    EXPECT_EQ(moveCandidates, 105U);
    EXPECT_EQ(set->windows.size() + set->gated.size(), 208U);
    std::set<int> groups;
    for (const auto& w : set->windows) {
        ASSERT_EQ(w.samples.rows(), 12);
        ASSERT_EQ(w.samples.cols(), 250);
        groups.insert(w.group);
    }
    for (const auto& g : set->gated) {
        groups.insert(g.group);
    }
    EXPECT_EQ(groups.size(), 30U);
    std::printf("S001R03: %zu windows kept (%zu move, %zu rest), gated: %zu peak-to-peak, %zu flat,"
                " %zu non-finite\n",
                set->windows.size(), set->moveCount, set->restCount, set->gatedPeakToPeak,
                set->gatedFlat, set->gatedNonFinite);
}

} // namespace
} // namespace neurohand::engine::data
