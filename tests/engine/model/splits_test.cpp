// SPDX-License-Identifier: GPL-3.0-or-later
#include "synthetic.h"

#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/splits.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

using namespace neurohand::engine::model;

namespace {

WindowDataset twoFiles() {
    return neurohand::test::makeVarianceDataset(2, 10, 4, 3, 20, 2.0, 0, 2, 11);
}

std::set<std::string> blocksOf(const WindowDataset& d, const std::vector<std::size_t>& idx) {
    std::set<std::string> s;
    for (const std::size_t i : idx) {
        s.insert(d.blockKey(i));
    }
    return s;
}

bool disjoint(const std::set<std::string>& a, const std::set<std::string>& b) {
    return std::none_of(a.begin(), a.end(), [&](const std::string& k) { return b.contains(k); });
}

TEST(LatentClassifierWindows, AreTheWindowsOfTheListedBlocksOnlyWhenHeldOut) {
    const WindowDataset d = twoFiles();
    std::vector<std::size_t> all(d.size());
    std::iota(all.begin(), all.end(), 0);
    const std::string file = d.files[0];
    const int block = d.groups[0];
    nlohmann::json training = {
        {"latent_fit", {{"mode", "held-out-blocks"}, {"classifier_blocks", {{file, {block}}}}}}};
    auto windows = latentClassifierWindows(training, d, all);
    ASSERT_TRUE(windows) << windows.error().detail;
    ASSERT_FALSE(windows->empty());
    std::size_t inBlock = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        inBlock += d.blockKey(i) == d.blockKey(0) ? 1U : 0U;
    }
    EXPECT_EQ(windows->size(), inBlock);
    EXPECT_EQ(blocksOf(d, *windows), std::set<std::string>{d.blockKey(0)});
    // Only candidates count (compare passes a fold's training side).
    windows = latentClassifierWindows(training, d, {0});
    ASSERT_TRUE(windows);
    EXPECT_EQ(*windows, std::vector<std::size_t>{0});
    // Same windows, or a bundle from before latent_fit existed: the whole training side.
    training["latent_fit"]["mode"] = "same-windows";
    EXPECT_TRUE(latentClassifierWindows(training, d, all)->empty());
    EXPECT_TRUE(latentClassifierWindows(nlohmann::json::object(), d, all)->empty());
    // Held out, but the listed blocks are not among the candidates, or none are listed.
    training = {
        {"latent_fit", {{"mode", "held-out-blocks"}, {"classifier_blocks", {{"other.edf", {0}}}}}}};
    windows = latentClassifierWindows(training, d, all);
    ASSERT_FALSE(windows);
    EXPECT_EQ(windows.error().code, neurohand::ErrorCode::InvalidInput);
    training["latent_fit"].erase("classifier_blocks");
    EXPECT_FALSE(latentClassifierWindows(training, d, all));
}

TEST(Splits, TrainTestByFile) {
    const WindowDataset d = twoFiles();
    SplitOptions o;
    o.protocol = Protocol::TrainTest;
    o.trainFiles = {"/some/where/S001R03.edf"}; // matched by file name
    o.testFiles = {"S001R04.edf"};
    auto folds = makeFolds(d, o);
    ASSERT_TRUE(folds) << folds.error().detail;
    ASSERT_EQ(folds->size(), 1U);
    const Fold& f = folds->front();
    EXPECT_EQ(f.name, "S001R03->S001R04");
    EXPECT_EQ(f.test.size(), 80U);
    EXPECT_EQ(f.train.size() + f.validation.size(), 80U);
    // 15 % of 10 blocks per class = 2 blocks (rounded) per class held out = 16 windows.
    EXPECT_EQ(f.validation.size(), 16U);
    for (const std::size_t i : f.test) {
        EXPECT_EQ(d.files[i], "S001R04.edf");
    }
    EXPECT_TRUE(disjoint(blocksOf(d, f.train), blocksOf(d, f.validation)));
    EXPECT_FALSE(protocolLeaks(Protocol::TrainTest));
}

TEST(Splits, KFoldIsGroupedAndCoversEveryWindowOnce) {
    const WindowDataset d = twoFiles();
    SplitOptions o;
    o.protocol = Protocol::KFold;
    o.folds = 5;
    auto folds = makeFolds(d, o);
    ASSERT_TRUE(folds) << folds.error().detail;
    ASSERT_EQ(folds->size(), 5U);
    std::vector<int> timesTested(d.size(), 0);
    for (const Fold& f : *folds) {
        EXPECT_TRUE(disjoint(blocksOf(d, f.test), blocksOf(d, f.train)));
        EXPECT_TRUE(disjoint(blocksOf(d, f.test), blocksOf(d, f.validation)));
        EXPECT_EQ(f.train.size() + f.validation.size() + f.test.size(), d.size());
        for (const std::size_t i : f.test) {
            ++timesTested[i];
        }
    }
    EXPECT_TRUE(std::all_of(timesTested.begin(), timesTested.end(), [](int t) { return t == 1; }));
}

TEST(Splits, RandomWindowsIsStratified70_15_15AndLeaks) {
    const WindowDataset d = twoFiles(); // 80 windows per class
    SplitOptions o;
    o.protocol = Protocol::RandomWindows;
    auto folds = makeFolds(d, o);
    ASSERT_TRUE(folds);
    const Fold& f = folds->front();
    EXPECT_EQ(f.train.size(), 2U * 56U);
    EXPECT_EQ(f.validation.size(), 2U * 12U);
    EXPECT_EQ(f.test.size(), 2U * 12U);
    EXPECT_TRUE(protocolLeaks(Protocol::RandomWindows));
    // Windows of one block land on both sides: that is the leak the protocol is labelled with.
    EXPECT_FALSE(disjoint(blocksOf(d, f.train), blocksOf(d, f.test)));
}

TEST(Splits, LeaveOneRunOut) {
    const WindowDataset d = twoFiles();
    SplitOptions o;
    o.protocol = Protocol::LeaveOneGroup;
    o.groupBy = GroupBy::Run;
    auto folds = makeFolds(d, o);
    ASSERT_TRUE(folds);
    ASSERT_EQ(folds->size(), 2U);
    EXPECT_EQ((*folds)[0].name, "leave out R03");
    EXPECT_EQ(groupOfFile("/x/S001R07.edf", GroupBy::Run), "R07");
    EXPECT_EQ(groupOfFile("/x/S001R07.edf", GroupBy::Subject), "S001");
    EXPECT_EQ(groupOfFile("subj3_series5_data.csv", GroupBy::Run), "series5");
    EXPECT_EQ(groupOfFile("subj3_series5_data.csv", GroupBy::Subject), "subj3");
}

TEST(Splits, RefusesTooFewWindowsAndUnknownFiles) {
    const WindowDataset d = neurohand::test::makeVarianceDataset(2, 1, 2, 3, 20, 2.0, 0, 2, 1);
    SplitOptions o;
    o.protocol = Protocol::TrainTest;
    o.trainFiles = {"S001R03.edf"};
    o.testFiles = {"S001R04.edf"};
    auto folds = makeFolds(d, o);
    ASSERT_FALSE(folds);
    EXPECT_NE(folds.error().detail.find("at least 5"), std::string::npos) << folds.error().detail;
    o.testFiles = {"S001R09.edf"};
    folds = makeFolds(d, o);
    ASSERT_FALSE(folds);
    EXPECT_NE(folds.error().detail.find("S001R09.edf"), std::string::npos);
    EXPECT_FALSE(parseProtocol("f"));
    EXPECT_EQ(*parseProtocol("c"), Protocol::LeaveOneGroup);
}

} // namespace
