// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/metrics.h>
#include <neurohand/engine/model/sha256.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace neurohand::engine::model;

namespace {

// TP 3, FN 1, FP 2, TN 4 (worked by hand: accuracy 0.7, F1(move) 6/9, F1(rest) 8/11).
const std::vector<int> kTruth = {1, 1, 1, 1, 0, 0, 0, 0, 0, 0};
const std::vector<int> kPredicted = {1, 1, 1, 0, 0, 0, 0, 0, 1, 1};

TEST(Metrics, KnownConfusionMatrix) {
    const ConfusionMatrix cm = confusionMatrix(kTruth, kPredicted);
    ASSERT_EQ(cm.classCount(), 2U);
    EXPECT_EQ(cm.counts[1][1], 3U);
    EXPECT_EQ(cm.counts[1][0], 1U);
    EXPECT_EQ(cm.counts[0][1], 2U);
    EXPECT_EQ(cm.counts[0][0], 4U);
    const Metrics m = metricsFrom(cm);
    EXPECT_DOUBLE_EQ(m.accuracy, 0.7);
    EXPECT_NEAR(m.f1, 6.0 / 9.0, 1e-12);
    EXPECT_NEAR(m.macroF1, 0.5 * (6.0 / 9.0 + 8.0 / 11.0), 1e-12);
}

TEST(Metrics, AbsentClassCountsAsZeroF1) {
    const std::vector<int> truth = {0, 0, 0};
    const std::vector<int> predicted = {0, 0, 0};
    const Metrics m = metricsFrom(confusionMatrix(truth, predicted));
    EXPECT_DOUBLE_EQ(m.accuracy, 1.0);
    EXPECT_DOUBLE_EQ(m.f1, 0.0);
    EXPECT_DOUBLE_EQ(m.macroF1, 0.5);
}

TEST(Metrics, BootstrapIntervalBracketsThePointAndIsDeterministic) {
    std::vector<int> truth;
    std::vector<int> predicted;
    for (int r = 0; r < 20; ++r) {
        truth.insert(truth.end(), kTruth.begin(), kTruth.end());
        predicted.insert(predicted.end(), kPredicted.begin(), kPredicted.end());
    }
    const MetricsWithCi a = bootstrapMetrics(truth, predicted, {}, 2000, 7);
    const MetricsWithCi b = bootstrapMetrics(truth, predicted, {}, 2000, 7);
    EXPECT_DOUBLE_EQ(a.accuracy.value, 0.7);
    EXPECT_LT(a.accuracy.low, 0.7);
    EXPECT_GT(a.accuracy.high, 0.7);
    // Binomial: sd = sqrt(0.7·0.3/200) = 0.0324, so the 95 % interval is about ±0.064.
    EXPECT_NEAR(a.accuracy.high - a.accuracy.low, 2 * 1.96 * 0.0324, 0.03);
    EXPECT_DOUBLE_EQ(a.accuracy.low, b.accuracy.low);
    EXPECT_DOUBLE_EQ(a.f1.high, b.f1.high);
    EXPECT_EQ(a.n, 200U);
}

TEST(Metrics, PerfectPredictionsHaveADegenerateInterval) {
    const std::vector<int> truth = {0, 1, 0, 1, 1, 0};
    const MetricsWithCi m = bootstrapMetrics(truth, truth, {}, 500, 1);
    EXPECT_DOUBLE_EQ(m.accuracy.low, 1.0);
    EXPECT_DOUBLE_EQ(m.accuracy.high, 1.0);
}

TEST(Metrics, ClusterBootstrapIsWiderForCorrelatedDecisions) {
    // 10 clusters of 20 identical decisions: effectively 10 observations, not 200.
    std::vector<int> truth;
    std::vector<int> predicted;
    std::vector<std::string> clusters;
    for (int c = 0; c < 10; ++c) {
        for (int k = 0; k < 20; ++k) {
            truth.push_back(c % 2);
            predicted.push_back(c < 7 ? c % 2 : 1 - c % 2);
            clusters.push_back("block" + std::to_string(c));
        }
    }
    const MetricsWithCi independent = bootstrapMetrics(truth, predicted, {}, 2000, 3);
    const MetricsWithCi clustered = bootstrapMetrics(truth, predicted, clusters, 2000, 3);
    EXPECT_DOUBLE_EQ(clustered.accuracy.value, 0.7);
    EXPECT_GT(clustered.accuracy.high - clustered.accuracy.low,
              2.5 * (independent.accuracy.high - independent.accuracy.low));
}

TEST(Metrics, TrialLevelMajorityVote) {
    const std::vector<int> truth = {1, 1, 1, 0, 0, 0, 1, 1};
    const std::vector<int> predicted = {1, 0, 1, 1, 1, 0, 0, 1};
    const std::vector<std::string> keys = {"a", "a", "a", "b", "b", "b", "c", "c"};
    const TrialDecisions t = trialLevel(truth, predicted, keys);
    ASSERT_EQ(t.keys, (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(t.truth, (std::vector<int>{1, 0, 1}));
    EXPECT_EQ(t.predicted, (std::vector<int>{1, 1, 1})); // c is a tie → move
}

TEST(Sha256, KnownVectors) {
    EXPECT_EQ(sha256Hex({}), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    const std::string abc = "abc";
    EXPECT_EQ(sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(abc.data()), abc.size())),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const std::string two =
        "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"; // 448 bits: two blocks
    EXPECT_EQ(sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(two.data()), two.size())),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

} // namespace
