// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/data/label_rule.h"
#include "neurohand/engine/data/windows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>

namespace neurohand::engine::data {
namespace {

/// 12 channels at 250 Hz of a 10 Hz, 20 µV sine (passes the default gate).
Recording sineRecording(double seconds) {
    Recording rec;
    rec.path = "synthetic.edf";
    rec.sampleRateHz = 250.0;
    const auto n = static_cast<Eigen::Index>(seconds * 250.0);
    rec.samplesUv.resize(12, n);
    for (Eigen::Index r = 0; r < 12; ++r) {
        for (Eigen::Index c = 0; c < n; ++c) {
            rec.samplesUv(r, c) =
                20.0F * static_cast<float>(std::sin(2.0 * std::numbers::pi * 10.0 * c / 250.0));
        }
    }
    return rec;
}

TEST(LabelRule, ParsesPresetsAndGenericText) {
    const auto mmidb = LabelRule::parse("eegmmidb");
    ASSERT_TRUE(mmidb);
    EXPECT_EQ(mmidb->kind, LabelRule::Kind::Blocks);
    EXPECT_EQ(mmidb->classes.at("T0"), kLabelRest);
    EXPECT_EQ(mmidb->classes.at("T2"), kLabelMove);
    const auto gal = LabelRule::parse("WAY-EEG-GAL");
    ASSERT_TRUE(gal);
    EXPECT_EQ(gal->kind, LabelRule::Kind::WayEegGal);
    const auto generic = LabelRule::parse("T0=rest, T1=move,T2=1");
    ASSERT_TRUE(generic) << generic.error().message();
    EXPECT_EQ(generic->classes.size(), 3U);
    EXPECT_EQ(generic->classes.at("T1"), kLabelMove);
    EXPECT_EQ(generic->classes.at("T2"), kLabelMove);
}

TEST(LabelRule, RejectsMalformedText) {
    for (const char* bad : {"", "T0", "T0=sleep", "=rest", "T0=rest,,T1=move", "T0=rest,T0=move"}) {
        EXPECT_FALSE(LabelRule::parse(bad)) << bad;
    }
}

TEST(ExtractWindows, SlidingWindowsInsideBlocksShareTheBlockGroup) {
    Recording rec = sineRecording(20.0);
    rec.events = {{2.0, 4.1, 1, "T0"}, {6.1, 4.1, 2, "T1"}, {10.2, 4.2, 3, "T2"}};
    const auto rule = LabelRule::parse("eegmmidb");
    ASSERT_TRUE(rule);
    WindowOptions o;
    o.hopSec = 0.5;
    o.cueOffsetSec = 0.0;
    const auto set = extractWindows(rec, *rule, o);
    ASSERT_TRUE(set) << set.error().message();
    // Starts at onset + 0, 0.5, …, while start + 1 ≤ onset + duration: 7 per 4.1 s block, 7 for
    // the 4.2 s block.
    EXPECT_EQ(set->windows.size(), 21U);
    EXPECT_EQ(set->restCount, 7U);
    EXPECT_EQ(set->moveCount, 14U);
    EXPECT_EQ(set->candidates, 21U);
    EXPECT_TRUE(set->gated.empty());
    for (const auto& w : set->windows) {
        EXPECT_EQ(w.samples.rows(), 12);
        EXPECT_EQ(w.samples.cols(), 250);
        EXPECT_EQ(w.file, "synthetic.edf");
    }
    EXPECT_DOUBLE_EQ(set->windows[0].onsetSec, 2.0);
    EXPECT_EQ(set->windows[0].label, kLabelRest);
    EXPECT_EQ(set->windows[7].label, kLabelMove);
    std::set<int> groups;
    for (std::size_t i = 0; i < 7; ++i) {
        EXPECT_EQ(set->windows[i].group, set->windows[0].group);
        groups.insert(set->windows[i * 3].group);
    }
    EXPECT_NE(set->windows[0].group, set->windows[7].group);
    EXPECT_NE(set->windows[7].group, set->windows[14].group);
}

TEST(ExtractWindows, WindowsStartHalfASecondAfterTheCueByDefault) {
    Recording rec = sineRecording(20.0);
    rec.events = {{2.0, 4.1, 1, "T0"}, {6.1, 1.2, 2, "T1"}, {9.0, 0.3, 3, "T2"}};
    const auto rule = LabelRule::parse("eegmmidb");
    ASSERT_TRUE(rule);
    WindowOptions o;
    o.hopSec = 0.5;
    EXPECT_DOUBLE_EQ(o.cueOffsetSec, kCueOffsetSec);
    EXPECT_DOUBLE_EQ(kCueOffsetSec, 0.5);
    const auto set = extractWindows(rec, *rule, o);
    ASSERT_TRUE(set) << set.error().message();
    // 4.1 s block: starts 2.5, 3.0, …, 5.0 (6); the 1.2 s block keeps one window, moved by at
    // most duration - window (6.3); the 0.3 s event keeps its event-locked window at 9.0.
    ASSERT_EQ(set->windows.size(), 8U);
    EXPECT_DOUBLE_EQ(set->windows[0].onsetSec, 2.5);
    EXPECT_DOUBLE_EQ(set->windows[5].onsetSec, 5.0);
    EXPECT_NEAR(set->windows[6].onsetSec, 6.3, 1e-9);
    EXPECT_DOUBLE_EQ(set->windows[7].onsetSec, 9.0);
    o.cueOffsetSec = -0.1;
    EXPECT_FALSE(extractWindows(rec, *rule, o));
}

TEST(ExtractWindows, GateCountsRejectedWindowsByReason) {
    Recording rec = sineRecording(10.0);
    rec.events = {{1.0, 6.0, 1, "T1"}};
    rec.samplesUv(3, 1 * 250 + 10) = std::numeric_limits<float>::quiet_NaN(); // window at 1 s
    rec.samplesUv(4, 2 * 250 + 10) = 500.0F;                                  // at 2 s
    rec.samplesUv.row(5).segment(3 * 250, 250).setConstant(1.0F);             // flat at 3 s
    const auto rule = LabelRule::parse("T1=move");
    ASSERT_TRUE(rule);
    WindowOptions fromOnset;
    fromOnset.cueOffsetSec = 0.0;
    const auto set = extractWindows(rec, *rule, fromOnset);
    ASSERT_TRUE(set);
    EXPECT_EQ(set->candidates, 6U);
    EXPECT_EQ(set->windows.size(), 3U);
    ASSERT_EQ(set->gated.size(), 3U);
    EXPECT_EQ(set->gatedNonFinite, 1U);
    EXPECT_EQ(set->gatedPeakToPeak, 1U);
    EXPECT_EQ(set->gatedFlat, 1U);
    EXPECT_EQ(set->gated[0].gate.reason, dsp::GateReason::NonFinite);
    EXPECT_EQ(set->gated[0].gate.channel, 3);
    EXPECT_DOUBLE_EQ(set->gated[1].onsetSec, 2.0);
    EXPECT_EQ(set->gated[2].gate.reason, dsp::GateReason::Flat);
}

TEST(ExtractWindows, WayEegGalMoveAtTouchAndRestClearOfEvents) {
    Recording rec = sineRecording(30.0);
    // One trial: HandStart 10.0–10.3, FirstDigitTouch 11.0–11.3 (moment 11.15), BothReleased
    // 14.0–14.3.
    rec.events = {{10.0, 0.3, 1, "HandStart"},
                  {11.0, 0.3, 2, "FirstDigitTouch"},
                  {14.0, 0.3, 6, "BothReleased"}};
    const auto rule = LabelRule::parse("way-eeg-gal");
    ASSERT_TRUE(rule);
    WindowOptions o;
    o.guardSec = 0.5;
    const auto set = extractWindows(rec, *rule, o);
    ASSERT_TRUE(set) << set.error().message();
    ASSERT_EQ(set->moveCount, 1U);
    const Window* move = nullptr;
    for (const auto& w : set->windows) {
        if (w.label == kLabelMove) {
            move = &w;
        } else {
            // Rest windows stay ≥ 0.5 s from [10.0, 14.3].
            EXPECT_TRUE(w.onsetSec + 1.0 <= 9.5 + 1e-9 || w.onsetSec >= 14.8 - 1e-9) << w.onsetSec;
        }
    }
    ASSERT_NE(move, nullptr);
    EXPECT_NEAR(move->onsetSec, 10.652, 0.002); // 11.15 − 0.5, rounded to a sample
    // Before: starts 1..8.5 → 8 windows with hop 1 s (1,2,…,8); after: 14.8..29 → 15 windows.
    EXPECT_EQ(set->restCount, 8U + 15U);
}

TEST(ExtractWindows, RejectsBadOptions) {
    const Recording rec = sineRecording(2.0);
    const auto rule = LabelRule::parse("eegmmidb");
    WindowOptions o;
    o.hopSec = 0.0;
    EXPECT_FALSE(extractWindows(rec, *rule, o));
    Recording noRate = rec;
    noRate.sampleRateHz = 0.0;
    EXPECT_FALSE(extractWindows(noRate, *rule, WindowOptions{}));
}

} // namespace
} // namespace neurohand::engine::data
