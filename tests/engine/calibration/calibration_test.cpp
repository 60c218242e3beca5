// SPDX-License-Identifier: GPL-3.0-or-later
// Per-patient calibration: a real eegmmidb run and the simulated EPOC+ headset.
#include "shared_data.h"

#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/data/reader.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/realtime/simulated_headset.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace neurohand::engine::calibration {
namespace {

namespace fs = std::filesystem;

const fs::path kBaseBundle = NEUROHAND_DEFAULT_BUNDLE_DIR;

class TempDir {
public:
    TempDir() {
        m_path =
            fs::temp_directory_path() /
            ("nh-calibration-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_path);
        fs::create_directories(m_path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(m_path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    [[nodiscard]] const fs::path& path() const { return m_path; }

private:
    fs::path m_path;
};

model::ModelBundle loadBase() {
    auto bundle = model::ModelBundle::load(kBaseBundle);
    EXPECT_TRUE(bundle) << bundle.error().message();
    return std::move(*bundle);
}

/// `seconds` of the simulated EPOC+ (128 Hz, unpaced) with the alternating script: rest and
/// move periods of `periodSec`, one Event per period with its duration.
Recording simulatedRecording(double seconds, std::uint64_t seed, double periodSec = 4.0) {
    SimulatedHeadsetConfig config;
    config.seed = seed;
    config.paced = false;
    config.samplesPerReadUnpaced = 128;
    config.script = IntentScript::Alternate;
    config.restSec = periodSec;
    config.moveSec = periodSec;
    SimulatedHeadset headset(config);
    EXPECT_TRUE(headset.start());
    const auto total = static_cast<Eigen::Index>(seconds * config.sampleRateHz);
    Recording r;
    r.path = "";
    r.format = "simulated";
    r.channelLabels = headset.info().channelLabels;
    r.sampleRateHz = config.sampleRateHz;
    r.samplesUv.resize(static_cast<Eigen::Index>(r.channelLabels.size()), total);
    Eigen::Index at = 0;
    SampleBlock block;
    while (at < total) {
        auto n = headset.read(block, std::chrono::milliseconds(10));
        EXPECT_TRUE(n);
        const Eigen::Index take = std::min<Eigen::Index>(block.sampleCount(), total - at);
        r.samplesUv.middleCols(at, take) = block.samplesUv.leftCols(take);
        for (const Event& e : block.events) {
            r.events.push_back(e);
        }
        at += take;
    }
    for (std::size_t i = 0; i < r.events.size(); ++i) {
        const double end = i + 1 < r.events.size() ? r.events[i + 1].onsetSec : r.durationSec();
        r.events[i].durationSec = end - r.events[i].onsetSec;
    }
    return r;
}

data::LabelRule cueRule() {
    auto rule = data::LabelRule::parse("rest=rest,move=move");
    EXPECT_TRUE(rule);
    return *rule;
}

CalibrationOptions quickOptions() {
    CalibrationOptions o;
    o.bootstrap = 300;
    return o;
}

TEST(Calibration, RealEegmmidbRunWritesALoadableCalibratedBundle) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R04.edf");
    const auto base = loadBase();
    auto recording = data::readRecording(test::sharedDataFile("eegmmidb/S001/S001R04.edf"));
    ASSERT_TRUE(recording) << recording.error().message();
    auto rule = data::LabelRule::parse("eegmmidb");
    ASSERT_TRUE(rule);
    const TempDir dir;
    const fs::path out = dir.path() / "calibrated";
    auto result = calibrateBundle(base, *recording, *rule, quickOptions(), out);
    ASSERT_TRUE(result) << result.error().message();
    std::printf("R04 calibration: trials %d/%d, windows %zu/%zu, gated %zu, ICA removed %zu; "
                "calibrated %.3f [%.3f, %.3f], base %.3f [%.3f, %.3f]\n",
                result->trialsRest, result->trialsMove, result->windowsRest, result->windowsMove,
                result->windowsGated, result->icaComponentsRemoved.size(),
                result->calibratedAccuracy.value, result->calibratedAccuracy.low,
                result->calibratedAccuracy.high, result->baseAccuracy.value,
                result->baseAccuracy.low, result->baseAccuracy.high);
    // eegmmidb runs have 15 T0 rest and 15 T1/T2 task blocks.
    EXPECT_EQ(result->trialsRest, 15);
    EXPECT_EQ(result->trialsMove, 15);
    EXPECT_GT(result->windowsRest, 300U);
    EXPECT_GT(result->windowsMove, 300U);
    EXPECT_EQ(result->folds, 5);
    EXPECT_TRUE(result->icaRefitted);
    EXPECT_LE(result->calibratedAccuracy.low, result->calibratedAccuracy.value);
    EXPECT_GE(result->calibratedAccuracy.high, result->calibratedAccuracy.value);

    auto loaded = model::ModelBundle::load(out);
    ASSERT_TRUE(loaded) << loaded.error().message();
    // The encoder is the base's, byte for byte; the classifier is new.
    EXPECT_EQ(*model::sha256OfFile(out / model::kEncoderFile),
              *model::sha256OfFile(kBaseBundle / model::kEncoderFile));
    EXPECT_EQ(*model::sha256OfFile(out / model::kEncoderFp16File),
              *model::sha256OfFile(kBaseBundle / model::kEncoderFp16File));
    EXPECT_NE(*model::sha256OfFile(out / model::kClassifierFile),
              *model::sha256OfFile(kBaseBundle / model::kClassifierFile));
    // The ICA matrix is this recording's (the base bundle has none).
    EXPECT_EQ(loaded->preprocess().icaCleaning.rows(), 12);
    EXPECT_EQ(loaded->preprocess().normMean, base.preprocess().normMean);
    const auto& cal = loaded->info().training.at("calibration");
    EXPECT_EQ(cal.at("trials").at("rest").get<int>(), 15);
    EXPECT_EQ(cal.at("recording_sha256").get<std::string>(),
              *model::sha256OfFile(test::sharedDataFile("eegmmidb/S001/S001R04.edf")));
    EXPECT_EQ(cal.at("base_model_json_sha256").get<std::string>(),
              *model::sha256OfFile(kBaseBundle / model::kModelFile));
    EXPECT_DOUBLE_EQ(cal.at("calibrated_accuracy").at("value").get<double>(),
                     result->calibratedAccuracy.value);
    EXPECT_DOUBLE_EQ(cal.at("base_accuracy").at("value").get<double>(), result->baseAccuracy.value);
    EXPECT_EQ(loaded->info().trainingFiles.back().sha256, result->recordingSha256);
    // Writing again over it is refused unless asked.
    auto again = calibrateBundle(base, *recording, *rule, quickOptions(), out);
    ASSERT_FALSE(again);
}

TEST(Calibration, WithoutIcaKeepsTheBaseMatrixAndScoresTheBaseIdentically) {
    const auto base = loadBase();
    const Recording recording = simulatedRecording(48.0, 3);
    CalibrationOptions options = quickOptions();
    options.refitIca = false;
    options.folds = 3;
    const TempDir dir;
    auto result = calibrateBundle(base, recording, cueRule(), options, dir.path() / "b");
    ASSERT_TRUE(result) << result.error().message();
    EXPECT_FALSE(result->icaRefitted);
    EXPECT_TRUE(result->icaComponentsRemoved.empty());
    auto loaded = model::ModelBundle::load(dir.path() / "b");
    ASSERT_TRUE(loaded) << loaded.error().message();
    EXPECT_EQ(loaded->preprocess().icaCleaning.size(), 0);
    // 48 s at 4 s per cue: 6 rest + 6 move blocks (the first rest one loses its first second).
    EXPECT_EQ(result->trialsRest, 6);
    EXPECT_EQ(result->trialsMove, 6);
    EXPECT_EQ(result->folds, 3);
}

TEST(Calibration, TooFewTrialsOfAClassIsRefusedWithTheCounts) {
    const auto base = loadBase();
    Recording recording = simulatedRecording(40.0, 2);
    // Keep one rest block, relabel the others as something the rule ignores.
    int rest = 0;
    for (Event& e : recording.events) {
        if (e.label == "rest" && rest++ > 0) {
            e.label = "pause";
        }
    }
    const TempDir dir;
    auto result = calibrateBundle(base, recording, cueRule(), quickOptions(), dir.path() / "x");
    ASSERT_FALSE(result);
    EXPECT_EQ(result.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(result.error().detail.find("1 rest and 5 move"), std::string::npos)
        << result.error().detail;
    EXPECT_FALSE(fs::exists(dir.path() / "x"));
}

TEST(Calibration, RecordingWithoutAModelChannelIsRefusedNamingIt) {
    const auto base = loadBase();
    Recording recording = simulatedRecording(30.0, 2);
    for (auto& label : recording.channelLabels) {
        if (label == "FC5") {
            label = "FCz";
        }
    }
    const TempDir dir;
    auto result = calibrateBundle(base, recording, cueRule(), quickOptions(), dir.path() / "x");
    ASSERT_FALSE(result);
    EXPECT_EQ(result.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(result.error().detail.find("FC5"), std::string::npos) << result.error().detail;
}

TEST(Calibration, SimulatedHeadsetCalibratesAboveTheBaseModel) {
    const auto base = loadBase();
    const Recording recording = simulatedRecording(88.0, 11); // 11 rest + 11 move cues
    const TempDir dir;
    auto result = calibrateBundle(base, recording, cueRule(), quickOptions(), dir.path() / "sim");
    ASSERT_TRUE(result) << result.error().message();
    std::printf("simulated EPOC+ calibration: trials %d/%d, ICA removed %zu; calibrated %.3f "
                "[%.3f, %.3f] (trial %.3f), base %.3f [%.3f, %.3f] (trial %.3f)\n",
                result->trialsRest, result->trialsMove, result->icaComponentsRemoved.size(),
                result->calibratedAccuracy.value, result->calibratedAccuracy.low,
                result->calibratedAccuracy.high, result->calibratedTrialAccuracy.value,
                result->baseAccuracy.value, result->baseAccuracy.low, result->baseAccuracy.high,
                result->baseTrialAccuracy.value);
    for (const auto& reason : result->icaComponentReasons) {
        std::printf("  removed: %s\n", reason.c_str());
    }
    EXPECT_EQ(result->trialsMove, 11);
    // Measured over seeds 1-8 and 11: calibrated 0.60-0.79, base 0.50-0.64, calibrated above
    // the base on every seed; seed 11 (fixed, so the result is deterministic) gives 0.73 vs 0.59.
    EXPECT_GT(result->calibratedAccuracy.value, result->baseAccuracy.value);
    EXPECT_GT(result->calibratedTrialAccuracy.value, 0.8);
}

} // namespace
} // namespace neurohand::engine::calibration
