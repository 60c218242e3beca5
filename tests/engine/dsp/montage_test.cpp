// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/montage.h"

#include <gtest/gtest.h>

namespace neurohand::engine::dsp {
namespace {

TEST(CanonicalLabel, StripsPaddingCaseAndPrefixesAndMapsOldNames) {
    EXPECT_EQ(canonicalLabel("Fc5."), "FC5");
    EXPECT_EQ(canonicalLabel("T7.."), "T7");
    EXPECT_EQ(canonicalLabel(" fc6 "), "FC6");
    EXPECT_EQ(canonicalLabel("EEG T3"), "T7");
    EXPECT_EQ(canonicalLabel("eeg:C3"), "C3");
    EXPECT_EQ(canonicalLabel("T4"), "T8");
    EXPECT_EQ(canonicalLabel("t5"), "P7");
    EXPECT_EQ(canonicalLabel("T6."), "P8");
    EXPECT_EQ(canonicalLabel("EEG"), "EEG");
}

TEST(Montage, MapsEegmmidbLabelsToModelOrder) {
    // A subset of the eegmmidb order (as in the EDF header), shuffled relative to the model order.
    const std::vector<std::string> source = {"Fc5.", "Fc6.", "F7..", "F3..", "F4..", "F8..", "T7..",
                                             "T8..", "P7..", "P8..", "O1..", "O2..", "Cz.."};
    const auto m = Montage::fromLabels(source);
    ASSERT_TRUE(m) << m.error().message();
    const std::vector<int> expected = {2, 3, 0, 6, 8, 10, 11, 9, 7, 1, 4, 5};
    EXPECT_EQ(m->sourceIndices(), expected);
    SampleMatrix in(13, 2);
    for (int r = 0; r < 13; ++r) {
        in(r, 0) = static_cast<float>(r);
        in(r, 1) = static_cast<float>(100 + r);
    }
    SampleMatrix out;
    ASSERT_TRUE(m->apply(in, out));
    ASSERT_EQ(out.rows(), 12);
    EXPECT_EQ(out(0, 0), 2.0F);   // F7
    EXPECT_EQ(out(9, 1), 101.0F); // FC6
}

TEST(Montage, AcceptsOldTenTwentyNames) {
    const std::vector<std::string> source = {"F7", "F3", "FC5", "T3",  "T5", "O1",
                                             "O2", "T6", "T4",  "FC6", "F4", "F8"};
    const auto m = Montage::fromLabels(source);
    ASSERT_TRUE(m) << m.error().message();
    EXPECT_EQ(m->sourceIndices()[3], 3); // T7 ← T3
    EXPECT_EQ(m->sourceIndices()[7], 7); // P8 ← T6
}

TEST(Montage, MissingChannelIsAnErrorThatNamesIt) {
    const std::vector<std::string> source = {"F7", "F3", "FC5", "T7", "P7", "O1",
                                             "O2", "P8", "T8",  "F4", "F8"};
    const auto m = Montage::fromLabels(source);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(m.error().detail.find("channel FC6 missing"), std::string::npos) << m.error().detail;
}

TEST(Montage, DuplicateMatchIsAnError) {
    const auto m = Montage::fromLabels({"T3", "T7"}, {"T7"});
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().detail.find("two source channels"), std::string::npos);
}

TEST(Montage, WrongBlockWidthIsAnError) {
    const auto m = Montage::fromLabels({"A", "B"}, {"B"});
    ASSERT_TRUE(m);
    SampleMatrix in(3, 4);
    SampleMatrix out;
    EXPECT_FALSE(m->apply(in, out));
}

} // namespace
} // namespace neurohand::engine::dsp
