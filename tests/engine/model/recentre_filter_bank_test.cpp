// SPDX-License-Identifier: GPL-3.0-or-later
// Re-centring (reference estimate, whitening, the online running rule, preprocess.json) and the
// filter-bank decoders (band covariances, FBCSP selection, FB tangent space, save/load).
#include "synthetic.h"

#include <neurohand/engine/dsp/preprocess_config.h>
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/recentre.h>
#include <neurohand/engine/model/riemann.h>
#include <neurohand/engine/model/splits.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>
#include <random>

namespace neurohand::engine::model {
namespace {

/// `count` windows of correlated noise: x = mixing · white.
std::vector<SampleMatrix> mixedWindows(const Eigen::MatrixXf& mixing, int count, int samples,
                                       std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> gauss(0.0F, 1.0F);
    std::vector<SampleMatrix> out;
    for (int k = 0; k < count; ++k) {
        SampleMatrix white(mixing.cols(), samples);
        for (Eigen::Index i = 0; i < white.size(); ++i) {
            white.data()[i] = gauss(rng);
        }
        out.emplace_back(mixing * white);
    }
    return out;
}

TEST(Recentre, WhitenedWindowsOfARecordingAverageToTheIdentity) {
    Eigen::MatrixXf mixing = Eigen::MatrixXf::Identity(4, 4);
    mixing(0, 1) = 3.0F;
    mixing(2, 3) = -2.0F;
    mixing(1, 1) = 5.0F;
    const auto windows = mixedWindows(mixing, 200, 250, 3);
    auto reference = meanCovariance(windows, 0.0);
    ASSERT_TRUE(reference.has_value());
    const Eigen::MatrixXf m = recentringMatrix(*reference);
    std::vector<SampleMatrix> whitened = windows;
    for (auto& w : whitened) {
        applyRecentring(w, m);
    }
    auto after = meanCovariance(whitened, 0.0);
    ASSERT_TRUE(after.has_value());
    EXPECT_LT((*after - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_FALSE(meanCovariance({}, 0.0).has_value());
}

TEST(Recentre, RecordingReferenceSkipsGatedWindowsAndFailsWhenNonePass) {
    const auto windows = mixedWindows(Eigen::MatrixXf::Identity(3, 3) * 10.0F, 10, 250, 5);
    SampleMatrix recording(3, 2500);
    for (int k = 0; k < 10; ++k) {
        recording.middleCols(250 * k, 250) = windows[static_cast<std::size_t>(k)];
    }
    recording(0, 250 * 4 + 10) = 1e5F; // a 100-mV spike: the artifact gate refuses window 4
    dsp::ArtifactThresholds gate;
    auto r = recordingReference(recording, 250.0, 1.0, 0.0, gate, 0.0);
    ASSERT_TRUE(r.has_value()) << r.error().message();
    // The spike window is gated: the reference stays near 100 µV² per channel.
    EXPECT_LT(r->diagonal().maxCoeff(), 200.0);
    EXPECT_GT(r->diagonal().minCoeff(), 50.0);
    recording.setConstant(0.0F);
    EXPECT_FALSE(recordingReference(recording, 250.0, 1.0, 0.0, gate, 0.0).has_value());
}

TEST(Recentre, RunningRuleFollowsTheDocumentedWeights) {
    dsp::RecentreSpec spec;
    spec.enabled = true;
    spec.reference = Eigen::MatrixXd::Identity(2, 2);
    spec.priorWindows = 1;
    spec.shrinkage = 0.0;
    spec.timeConstantSec = 0.0;
    SampleMatrix w(2, 4);
    w << 2, -2, 2, -2, 0, 0, 0, 0; // covariance diag(16/3, ~0)
    const Eigen::MatrixXd c = windowCovariance(w, 0.0);
    RunningRecentrer running(spec, 0.125);
    SampleMatrix copy = w;
    running.process(copy);
    // The first window is whitened with the stored reference (identity): unchanged.
    EXPECT_LT((copy - w).cwiseAbs().maxCoeff(), 1e-6);
    // Then w = 1 / (prior + 1) = 1/2.
    EXPECT_LT((running.reference() - 0.5 * (spec.reference + c)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(running.updates(), 1);
    // Forgetting floor: with hop / tau = 0.5 the weight never falls below 1/2.
    spec.timeConstantSec = 0.25;
    spec.priorWindows = 100;
    RunningRecentrer forgetting(spec, 0.125);
    copy = w;
    forgetting.process(copy);
    EXPECT_LT((forgetting.reference() - 0.5 * (spec.reference + c)).cwiseAbs().maxCoeff(), 1e-9);
    // Frozen: the reference never moves.
    spec.frozen = true;
    RunningRecentrer frozen(spec, 0.125);
    copy = w;
    frozen.process(copy);
    EXPECT_EQ(frozen.updates(), 0);
    EXPECT_EQ(frozen.reference(), spec.reference);
}

TEST(Recentre, PreprocessJsonRoundTripsAndRefusesABadReference) {
    dsp::PreprocessConfig config;
    config.recentre.enabled = true;
    config.recentre.reference = Eigen::MatrixXd::Identity(12, 12) * 40.0;
    config.recentre.reference(0, 1) = config.recentre.reference(1, 0) = 3.0;
    config.recentre.priorWindows = 24;
    config.recentre.timeConstantSec = 90.0;
    const nlohmann::json j = config.toJson();
    EXPECT_EQ(j["recentre"]["method"], "euclidean");
    auto back = dsp::PreprocessConfig::fromJson(j);
    ASSERT_TRUE(back.has_value()) << back.error().message();
    EXPECT_EQ(back->recentre, config.recentre);

    nlohmann::json bad = j;
    bad["recentre"]["reference"][0][1] = 7.0; // no longer symmetric
    auto refused = dsp::PreprocessConfig::fromJson(bad);
    ASSERT_FALSE(refused.has_value());
    EXPECT_NE(refused.error().detail.find("recentre.reference"), std::string::npos);
    bad = j;
    bad["recentre"]["reference"].erase(11);
    refused = dsp::PreprocessConfig::fromJson(bad);
    ASSERT_FALSE(refused.has_value());
    EXPECT_NE(refused.error().detail.find("recentre.reference"), std::string::npos);
    // A bundle written before re-centring existed: off.
    nlohmann::json old = j;
    old.erase("recentre");
    auto legacy = dsp::PreprocessConfig::fromJson(old);
    ASSERT_TRUE(legacy.has_value());
    EXPECT_FALSE(legacy->recentre.enabled);
}

/// Windows whose class shows as 10-Hz power on channel 0 (move) vs 22-Hz power on channel 1
/// (rest), over broadband noise; total variance equal for both classes.
WindowDataset bandDataset(int blocks, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> gauss(0.0F, 1.0F);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
    WindowDataset d;
    int group = 0;
    for (int b = 0; b < blocks; ++b) {
        for (int label = 0; label < 2; ++label) {
            for (int w = 0; w < 4; ++w) {
                SampleMatrix m(4, 250);
                for (Eigen::Index i = 0; i < m.size(); ++i) {
                    m.data()[i] = gauss(rng);
                }
                const double f = label == 1 ? 10.0 : 22.0;
                const int channel = label == 1 ? 0 : 1;
                const double ph = phase(rng);
                for (int t = 0; t < 250; ++t) {
                    m(channel, t) += static_cast<float>(
                        2.0 * std::sin(2.0 * std::numbers::pi * f * t / 250.0 + ph));
                }
                d.add(std::move(m), label, group, "S001R03.edf", group * 4.0 + w);
            }
            ++group;
        }
    }
    return d;
}

TEST(FilterBank, BandCovarianceHoldsTheSinusoidInItsBand) {
    auto bank = FilterBank::create(FilterBank::defaultBands(), 250.0, 250, 0.0);
    ASSERT_TRUE(bank.has_value()) << bank.error().message();
    ASSERT_EQ(bank->bands().size(), 6U);
    SampleMatrix x = SampleMatrix::Zero(2, 250);
    for (int t = 0; t < 250; ++t) {
        x(0, t) = static_cast<float>(std::sin(2.0 * std::numbers::pi * 10.0 * t / 250.0));
    }
    const auto covs = bank->covariances(x);
    // Band 8-12 Hz holds the power of channel 0; 20-24 Hz almost none.
    EXPECT_GT(covs[0](0, 0), 100.0 * covs[3](0, 0));
    EXPECT_LT(covs[0](1, 1), 1e-9);
    EXPECT_FALSE(FilterBank::create({{8.2, 8.8}}, 250.0, 250, 0.1).has_value());
    EXPECT_FALSE(FilterBank::create({{100.0, 130.0}}, 250.0, 250, 0.1).has_value());
}

void expectSeparatesAndRoundTrips(FeatureExtractor& extractor) {
    const WindowDataset train = bandDataset(20, 11);
    const WindowDataset test = bandDataset(10, 12);
    std::vector<std::size_t> all(train.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    ASSERT_TRUE(extractor.fit(train, all).has_value());
    ASSERT_GT(extractor.dims(), 0);
    EXPECT_EQ(extractor.channels(), 4);
    auto x = extractor.transform(train, all);
    ASSERT_TRUE(x.has_value());
    auto classifier = makeClassifier("lda-shrinkage");
    ASSERT_TRUE(classifier.has_value());
    ASSERT_TRUE((*classifier)->fit(*x, train.labels).has_value());
    std::vector<std::size_t> testIdx(test.size());
    std::iota(testIdx.begin(), testIdx.end(), std::size_t{0});
    auto xt = extractor.transform(test, testIdx);
    ASSERT_TRUE(xt.has_value());
    const auto predicted = (*classifier)->predictAll(*xt);
    std::size_t correct = 0;
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        correct += predicted[i] == test.labels[i] ? 1U : 0U;
    }
    EXPECT_GE(static_cast<double>(correct) / static_cast<double>(predicted.size()), 0.95);

    const auto file = std::filesystem::temp_directory_path() /
                      ("nh-fb-" + extractor.kind() + "-" + std::to_string(::getpid()) + ".xml");
    ASSERT_TRUE(extractor.save(file).has_value());
    auto loaded = loadFeatureExtractor(file);
    std::filesystem::remove(file);
    ASSERT_TRUE(loaded.has_value()) << loaded.error().message();
    EXPECT_EQ((*loaded)->kind(), extractor.kind());
    ASSERT_EQ((*loaded)->dims(), extractor.dims());
    for (std::size_t i = 0; i < 5; ++i) {
        auto a = extractor.extract(test.samples[i]);
        auto b = (*loaded)->extract(test.samples[i]);
        ASSERT_TRUE(a.has_value() && b.has_value());
        EXPECT_LT((*a - *b).cwiseAbs().maxCoeff(), 1e-5);
    }
    // A window of another length is refused by name.
    auto wrong = extractor.extract(SampleMatrix::Zero(4, 200));
    ASSERT_FALSE(wrong.has_value());
    EXPECT_NE(wrong.error().detail.find(extractor.kind()), std::string::npos);
}

TEST(FilterBank, FbcspKeepsTheInformativeBandsAndSeparates) {
    FbcspExtractor fbcsp(2, 2);
    expectSeparatesAndRoundTrips(fbcsp);
    // The informative log-variances lie in the 8-12 Hz (band 0) and 20-24 Hz (band 3) bands.
    for (const int k : fbcsp.kept()) {
        const int band = k / 4;
        EXPECT_TRUE(band == 0 || band == 3) << "kept feature " << k;
    }
}

TEST(FilterBank, TangentSpaceSeparatesAndRoundTrips) {
    FbTangentSpaceExtractor fbts;
    expectSeparatesAndRoundTrips(fbts);
    EXPECT_EQ(fbts.dims(), 6 * 10);
}

TEST(Splits, ProtocolELeavesOutEachRunNamedByItsTask) {
    WindowDataset d = test::makeVarianceDataset(1, 3, 2, 3, 50, 3.0, 0, 1, 1);
    for (const char* file : {"S001R04.edf", "S001R07.edf"}) {
        WindowDataset more = test::makeVarianceDataset(1, 3, 2, 3, 50, 3.0, 0, 1, 2);
        std::fill(more.files.begin(), more.files.end(), std::string(file));
        d.append(more);
    }
    SplitOptions options;
    options.protocol = Protocol::LeaveOneRunOut;
    options.minPerClass = 1;
    options.validationFraction = 0.0;
    auto folds = makeFolds(d, options);
    ASSERT_TRUE(folds.has_value()) << folds.error().message();
    ASSERT_EQ(folds->size(), 3U);
    EXPECT_EQ((*folds)[0].name, "leave out R03 (executed)");
    EXPECT_EQ((*folds)[1].name, "leave out R04 (imagined)");
    EXPECT_EQ((*folds)[2].name, "leave out R07 (executed)");
    for (const Fold& f : *folds) {
        EXPECT_EQ(f.test.size(), 12U);
        EXPECT_EQ(f.train.size(), 24U);
    }
    EXPECT_EQ(toString(Protocol::LeaveOneRunOut), "e-leave-one-run-out");
    EXPECT_EQ(parseProtocol("e").value(), Protocol::LeaveOneRunOut);
    EXPECT_FALSE(protocolLeaks(Protocol::LeaveOneRunOut));
    EXPECT_EQ(runTask("x/S002R12.edf"), "imagined");
    EXPECT_EQ(runTask("S002R01.edf"), "baseline");
    EXPECT_EQ(runTask("calibration.gdf"), "unknown");
}

} // namespace
} // namespace neurohand::engine::model
