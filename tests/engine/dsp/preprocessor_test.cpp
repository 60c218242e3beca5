// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/preprocessor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

namespace neurohand::engine::dsp {
namespace {

std::vector<std::string> eegmmidbLike() {
    return {"Fc5.", "Fc6.", "F7..", "F3..", "F4..", "F8..", "T7..",
            "T8..", "P7..", "P8..", "O1..", "O2..", "Cz.."};
}

Recording noiseRecording(double rate, double seconds, unsigned seed) {
    Recording rec;
    rec.path = "synthetic";
    rec.format = "test";
    rec.channelLabels = eegmmidbLike();
    rec.sampleRateHz = rate;
    const auto n = static_cast<Eigen::Index>(seconds * rate);
    rec.samplesUv.resize(static_cast<Eigen::Index>(rec.channelLabels.size()), n);
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0.0F, 20.0F);
    for (Eigen::Index r = 0; r < rec.samplesUv.rows(); ++r) {
        for (Eigen::Index c = 0; c < n; ++c) {
            rec.samplesUv(r, c) =
                noise(rng) +
                30.0F * static_cast<float>(std::sin(2.0 * std::numbers::pi * 10.0 * c / rate));
        }
    }
    rec.events = {{1.0, 4.0, 1, "T1"}, {5.0, 4.0, 0, "T0"}};
    return rec;
}

TEST(PreprocessConfig, JsonRoundTripKeepsEveryField) {
    PreprocessConfig c;
    c.inputRateHz = 160.0;
    c.notchHz = 50.0;
    c.icaCleaning = Eigen::MatrixXf::Identity(12, 12);
    c.icaCleaning(0, 1) = 0.25F;
    c.normMean.assign(12, 1.5F);
    c.normStd.assign(12, 2.0F);
    const nlohmann::json j = c.toJson();
    const auto back = PreprocessConfig::fromJson(nlohmann::json::parse(j.dump()));
    ASSERT_TRUE(back) << back.error().message();
    EXPECT_EQ(back->channelLabels, kModelChannels);
    EXPECT_EQ(back->inputRateHz, 160.0);
    EXPECT_EQ(back->targetRateHz, 250.0);
    EXPECT_EQ(back->bandPass, (BandPassSpec{8.0, 40.0, 4}));
    EXPECT_EQ(back->notchHz, 50.0);
    EXPECT_EQ(back->icaCleaning, c.icaCleaning);
    EXPECT_EQ(back->normMean, c.normMean);
    EXPECT_EQ(back->normStd, c.normStd);
}

TEST(PreprocessConfig, DefaultHasNoIcaAndNullMatrixInJson) {
    const nlohmann::json j = PreprocessConfig{}.toJson();
    EXPECT_TRUE(j.at("ica_cleaning").is_null());
    const auto back = PreprocessConfig::fromJson(j);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->icaCleaning.size(), 0);
}

TEST(PreprocessConfig, BadFieldsAreNamed) {
    nlohmann::json j = PreprocessConfig{}.toJson();
    j["target_rate_hz"] = 0;
    auto r = PreprocessConfig::fromJson(j);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("target_rate_hz"), std::string::npos);

    j = PreprocessConfig{}.toJson();
    j["ica_cleaning"] = nlohmann::json::array({nlohmann::json::array({1.0, 0.0})});
    r = PreprocessConfig::fromJson(j);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("ica_cleaning"), std::string::npos);

    j = PreprocessConfig{}.toJson();
    j["band_pass"]["high_hz"] = 200.0;
    r = PreprocessConfig::fromJson(j);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("band_pass"), std::string::npos);

    // A channel named twice (the montage would feed one electrode into two inputs).
    j = PreprocessConfig{}.toJson();
    j["channels"][3] = j["channels"][0];
    r = PreprocessConfig::fromJson(j);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("element 3 repeats"), std::string::npos) << r.error().detail;

    j = PreprocessConfig{}.toJson();
    j.erase("channels");
    EXPECT_FALSE(PreprocessConfig::fromJson(j));
    EXPECT_FALSE(PreprocessConfig::fromJson(nlohmann::json::array()));
}

TEST(Preprocessor, StreamingBlocksEqualProcessRecording) {
    const Recording rec = noiseRecording(160.0, 10.0, 3);
    PreprocessConfig config;
    config.notchHz = 50.0;
    config.icaCleaning = Eigen::MatrixXf::Identity(12, 12) * 0.5F;
    auto pre = Preprocessor::create(config, rec.channelLabels, rec.sampleRateHz);
    ASSERT_TRUE(pre) << pre.error().message();
    const auto whole = pre->processRecording(rec);
    ASSERT_TRUE(whole) << whole.error().message();
    EXPECT_EQ(whole->channelLabels, kModelChannels);
    EXPECT_EQ(whole->sampleRateHz, 250.0);
    EXPECT_EQ(whole->sampleCount(), 2500);
    EXPECT_EQ(whole->events, rec.events);

    SampleMatrix joined(12, whole->sampleCount());
    Eigen::Index in = 0;
    Eigen::Index out = 0;
    SampleMatrix part;
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> len(1, 50);
    while (in < rec.sampleCount()) {
        const Eigen::Index take = std::min<Eigen::Index>(len(rng), rec.sampleCount() - in);
        ASSERT_TRUE(pre->push(rec.samplesUv.middleCols(in, take), part));
        joined.middleCols(out, part.cols()) = part;
        out += part.cols();
        in += take;
    }
    ASSERT_EQ(out, whole->sampleCount());
    EXPECT_EQ(joined, whole->samplesUv);
}

TEST(Preprocessor, TenHertzPassesTheChain) {
    Recording rec = noiseRecording(500.0, 6.0, 5);
    rec.samplesUv.setZero();
    for (Eigen::Index c = 0; c < rec.sampleCount(); ++c) {
        rec.samplesUv(2, c) =
            static_cast<float>(std::sin(2.0 * std::numbers::pi * 10.0 * c / 500.0));
    }
    auto pre = Preprocessor::create(PreprocessConfig{}, rec.channelLabels, 500.0);
    ASSERT_TRUE(pre);
    const auto out = pre->processRecording(rec);
    ASSERT_TRUE(out);
    // Source row 2 is F7, model row 0; after warm-up the 10 Hz sine keeps ≥ −0.5 dB.
    const Eigen::Index tail = 750;
    const double rms =
        std::sqrt(out->samplesUv.row(0).tail(tail).cast<double>().squaredNorm() / tail);
    EXPECT_GE(20.0 * std::log10(rms * std::sqrt(2.0)), -0.5);
    EXPECT_LT(out->samplesUv.row(1).cwiseAbs().maxCoeff(), 1e-6F);
}

TEST(Preprocessor, NormalisationIsApplied) {
    const Recording rec = noiseRecording(250.0, 2.0, 9);
    PreprocessConfig plain;
    PreprocessConfig norm;
    norm.normMean.assign(12, 1.0F);
    norm.normStd.assign(12, 4.0F);
    auto a = Preprocessor::create(plain, rec.channelLabels, 250.0);
    auto b = Preprocessor::create(norm, rec.channelLabels, 250.0);
    ASSERT_TRUE(a && b);
    const auto ra = a->processRecording(rec);
    const auto rb = b->processRecording(rec);
    ASSERT_TRUE(ra && rb);
    EXPECT_NEAR(rb->samplesUv(3, 100), (ra->samplesUv(3, 100) - 1.0F) / 4.0F, 1e-5F);
}

TEST(Preprocessor, RejectsMissingChannelsAndBadRates) {
    auto labels = eegmmidbLike();
    labels.erase(labels.begin()); // no FC5
    auto p = Preprocessor::create(PreprocessConfig{}, labels, 160.0);
    ASSERT_FALSE(p);
    EXPECT_NE(p.error().detail.find("FC5"), std::string::npos);
    EXPECT_FALSE(Preprocessor::create(PreprocessConfig{}, eegmmidbLike(), 0.0));
    auto ok = Preprocessor::create(PreprocessConfig{}, eegmmidbLike(), 160.0);
    ASSERT_TRUE(ok);
    SampleMatrix wrong(3, 10);
    SampleMatrix out;
    EXPECT_FALSE(ok->push(wrong, out));
    Recording other = noiseRecording(128.0, 1.0, 1);
    EXPECT_FALSE(ok->processRecording(other));
}

} // namespace
} // namespace neurohand::engine::dsp
