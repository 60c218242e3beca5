// SPDX-License-Identifier: GPL-3.0-or-later
// Per-patient calibration: a real eegmmidb run and the simulated EPOC+ headset.
#include "shared_data.h"

#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/data/reader.h>
#include <neurohand/engine/data/windows.h>
#include <neurohand/engine/dsp/preprocessor.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/simulated_headset.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>
#include <utility>

namespace neurohand::engine::calibration {
namespace {

namespace fs = std::filesystem;

const fs::path kBaseBundle = NEUROHAND_CAE_BUNDLE_DIR;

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
    // "base": the CAE kept, only its classifier re-fitted (the behaviour before decoder
    // selection).
    CalibrationOptions options = quickOptions();
    options.decoders = {kBaseCandidate};
    auto result = calibrateBundle(base, *recording, *rule, options, out);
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
    // One candidate: the nested figure is its plain cross-validation, chosen in every fold.
    ASSERT_EQ(result->candidates.size(), 1U);
    EXPECT_DOUBLE_EQ(result->calibratedAccuracy.value, result->candidates[0].accuracy.value);
    EXPECT_EQ(result->nestedChoices, (std::map<std::string, int>{{"base", 5}}));
    EXPECT_EQ(result->chosen, "base");
    EXPECT_EQ(result->decoder, "cae");
    EXPECT_EQ(result->classifierKind, base.info().classifierKind);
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
    EXPECT_EQ(loaded->info().decoder, "cae");
    EXPECT_EQ(cal.at("decoder_selection").at("chosen").get<std::string>(), "base");
    // Writing again over it is refused unless asked.
    auto again = calibrateBundle(base, *recording, *rule, options, out);
    ASSERT_FALSE(again);
}

/// Fraction of windows whose p(move) is on the side of their label (>= 0.5 is move).
double accuracyOf(const std::vector<CalibrationWindow>& windows) {
    std::size_t right = 0;
    for (const CalibrationWindow& w : windows) {
        right += (w.outOfFold >= 0.5 ? 1 : 0) == w.label ? 1U : 0U;
    }
    return static_cast<double>(right) / static_cast<double>(windows.size());
}

TEST(Calibration, AutoChoosesTheCandidateWithTheBestCrossValidation) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R04.edf");
    const auto base = loadBase();
    auto recording = data::readRecording(test::sharedDataFile("eegmmidb/S001/S001R04.edf"));
    ASSERT_TRUE(recording) << recording.error().message();
    auto rule = data::LabelRule::parse("eegmmidb");
    ASSERT_TRUE(rule);
    const TempDir dir;
    CalibrationOptions options = quickOptions();
    ASSERT_EQ(options.decoders, std::vector<std::string>{kAutoCandidate}); // the product default
    auto result = calibrateBundle(base, *recording, *rule, options, dir.path() / "auto");
    ASSERT_TRUE(result) << result.error().message();
    ASSERT_EQ(result->candidates.size(), 6U);
    EXPECT_EQ(result->candidates[0].name, "base");
    EXPECT_EQ(result->candidates[1].name, "base-no-ica");
    EXPECT_EQ(result->candidates[2].name, "ts+logreg");
    EXPECT_EQ(result->candidates[3].name, "mdm");
    EXPECT_EQ(result->candidates[4].name, "fbcsp+lda-shrinkage");
    EXPECT_EQ(result->candidates[5].name, "fbts+logreg");
    for (const CandidateScore& c : result->candidates) {
        std::printf("R04 candidate %-10s (%s, %s): window CV %.3f [%.3f, %.3f], trial %.3f "
                    "[%.3f, %.3f]\n",
                    c.name.c_str(), c.decoder.c_str(), c.classifierKind.c_str(), c.accuracy.value,
                    c.accuracy.low, c.accuracy.high, c.trialAccuracy.value, c.trialAccuracy.low,
                    c.trialAccuracy.high);
        EXPECT_LE(c.accuracy.low, c.accuracy.value);
        EXPECT_GE(c.accuracy.high, c.accuracy.value);
    }
    std::printf("R04 auto chose %s\n", result->chosen.c_str());

    // The winner and the first candidate alone, on the same folds: the same CV accuracy as
    // inside the auto run, and that accuracy is the one its own out-of-fold p(move) gives.
    std::size_t best = 0;
    for (std::size_t c = 0; c < result->candidates.size(); ++c) {
        if (result->candidates[c].accuracy.value > result->candidates[best].accuracy.value) {
            best = c;
        }
    }
    for (const std::size_t c : std::set<std::size_t>{0, best}) {
        CalibrationOptions alone = options;
        alone.decoders = {result->candidates[c].name};
        auto single = calibrateBundle(base, *recording, *rule, alone,
                                      dir.path() / ("alone-" + std::to_string(c)));
        ASSERT_TRUE(single) << single.error().message();
        ASSERT_EQ(single->candidates.size(), 1U);
        EXPECT_DOUBLE_EQ(single->calibratedAccuracy.value, result->candidates[c].accuracy.value);
        EXPECT_NEAR(accuracyOf(single->windows), single->calibratedAccuracy.value, 1e-12);
    }
    EXPECT_EQ(result->chosen, result->candidates[best].name);
    // The written model's out-of-fold p(move) is the winner's plain CV; the reported figure is
    // the nested one, whose outer folds each chose a candidate on their inner folds.
    EXPECT_NEAR(accuracyOf(result->windows), result->candidates[best].accuracy.value, 1e-12);
    int choices = 0;
    for (const auto& [name, count] : result->nestedChoices) {
        choices += count;
    }
    EXPECT_EQ(choices, result->folds);
    std::printf("R04 nested accuracy %.3f [%.3f, %.3f] (winner's plain CV %.3f)\n",
                result->calibratedAccuracy.value, result->calibratedAccuracy.low,
                result->calibratedAccuracy.high, result->candidates[best].accuracy.value);
    EXPECT_EQ(result->decoder, result->candidates[best].decoder);
    EXPECT_EQ(result->classifierKind, result->candidates[best].classifierKind);
    // Measured: on R04 the base CAE is near chance (0.505) and a window decoder wins.
    EXPECT_NE(result->chosen, "base");

    // The decision thresholds come from the winner's out-of-fold p(move).
    std::map<int, TrialSequence> byTrial;
    for (const CalibrationWindow& w : result->windows) {
        TrialSequence& t = byTrial[w.trial];
        if (t.timeSec.empty()) {
            t.label = w.label;
            t.onsetSec = w.onsetSec;
        }
        t.timeSec.push_back(w.onsetSec + 1.0);
        t.probability.push_back(w.outOfFold);
    }
    std::vector<TrialSequence> sequences;
    for (auto& [trial, t] : byTrial) {
        sequences.push_back(std::move(t));
    }
    const DecisionThresholds d = chooseTrialDecisionThreshold(sequences);
    EXPECT_DOUBLE_EQ(result->decision.onThreshold, d.onThreshold);
    EXPECT_DOUBLE_EQ(result->decision.offThreshold, d.offThreshold);
    // The reported trial figure is nested (thresholds from inner folds, scored on held-out
    // trials), never the in-sample one of the written thresholds.
    EXPECT_GE(result->decision.trialBalancedAccuracyCv, 0.0);
    EXPECT_LE(result->decision.trialBalancedAccuracyCv, 1.0);

    // model.json records every candidate and the choice.
    auto loaded = model::ModelBundle::load(dir.path() / "auto");
    ASSERT_TRUE(loaded) << loaded.error().message();
    const auto& selection = loaded->info().training.at("calibration").at("decoder_selection");
    EXPECT_EQ(selection.at("chosen").get<std::string>(), result->chosen);
    ASSERT_EQ(selection.at("candidates").size(), 6U);
    for (std::size_t c = 0; c < 6; ++c) {
        const auto& stored = selection.at("candidates")[c];
        EXPECT_EQ(stored.at("name").get<std::string>(), result->candidates[c].name);
        EXPECT_DOUBLE_EQ(stored.at("accuracy").at("value").get<double>(),
                         result->candidates[c].accuracy.value);
        EXPECT_DOUBLE_EQ(stored.at("accuracy").at("ci95")[0].get<double>(),
                         result->candidates[c].accuracy.low);
    }
}

TEST(Calibration, WindowDecoderWinnerBundleDecodesLikeTheInMemoryFit) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R04.edf");
    const auto base = loadBase();
    auto recording = data::readRecording(test::sharedDataFile("eegmmidb/S001/S001R04.edf"));
    ASSERT_TRUE(recording) << recording.error().message();
    auto rule = data::LabelRule::parse("eegmmidb");
    ASSERT_TRUE(rule);
    const TempDir dir;
    for (const std::string name : {"mdm", "ts+logreg"}) {
        CalibrationOptions options = quickOptions();
        options.decoders = {name};
        const fs::path out = dir.path() / name;
        auto result = calibrateBundle(base, *recording, *rule, options, out);
        ASSERT_TRUE(result) << result.error().message();
        EXPECT_EQ(result->chosen, name);
        auto loaded = model::ModelBundle::load(out);
        ASSERT_TRUE(loaded) << loaded.error().message();
        EXPECT_EQ(loaded->info().decoder,
                  name == "mdm" ? "features:covariance" : "features:tangent-space");
        EXPECT_EQ(loaded->info().classifierKind, name == "mdm" ? "mdm" : "logreg");
        EXPECT_FALSE(loaded->hasEncoder());
        EXPECT_FALSE(fs::exists(out / model::kEncoderFile));
        EXPECT_TRUE(fs::exists(out / model::kFeaturesFile));
        // The patient's ICA, identity normalisation (as neurohand-cli train writes them).
        EXPECT_EQ(loaded->preprocess().icaCleaning.rows(), 12);
        EXPECT_EQ(loaded->preprocess().normMean, std::vector<float>(12, 0.0F));
        EXPECT_EQ(loaded->preprocess().normStd, std::vector<float>(12, 1.0F));

        // The bundle's own chain over the recording gives the in-memory fit's p(move).
        auto pre = dsp::Preprocessor::create(loaded->preprocess(), recording->channelLabels,
                                             recording->sampleRateHz);
        ASSERT_TRUE(pre) << pre.error().message();
        auto processed = pre->processRecording(*recording);
        ASSERT_TRUE(processed) << processed.error().message();
        data::WindowOptions windowOptions;
        windowOptions.windowSec = options.windowSec;
        windowOptions.hopSec = options.hopSec;
        auto set = data::extractWindows(*processed, *rule, windowOptions);
        ASSERT_TRUE(set) << set.error().message();
        std::map<std::pair<int, long long>, const data::Window*> byKey;
        for (const data::Window& w : set->windows) {
            byKey[{w.group, std::llround(w.onsetSec * 250.0)}] = &w;
        }
        std::size_t compared = 0;
        double worst = 0.0;
        for (const CalibrationWindow& w : result->windows) {
            const auto it = byKey.find({w.trial, std::llround(w.onsetSec * 250.0)});
            ASSERT_NE(it, byKey.end()) << "window at " << w.onsetSec << " s";
            auto p = loaded->probability(it->second->samples);
            ASSERT_TRUE(p) << p.error().message();
            worst = std::max(worst, std::abs(*p - w.fitted));
            ++compared;
        }
        EXPECT_EQ(compared, result->windowsRest + result->windowsMove);
        EXPECT_LT(worst, 1e-4) << name;
        std::printf("%s bundle: %zu windows, max |p(bundle) - p(in memory)| = %.2e\n", name.c_str(),
                    compared, worst);
    }
}

TEST(Calibration, UnknownDecoderCandidatesAreRefusedNamingThem) {
    auto resolved = resolveCandidates({"mdm", "auto", "base", "mdm"});
    ASSERT_TRUE(resolved) << resolved.error().message();
    EXPECT_EQ(*resolved, (std::vector<std::string>{"base", "mdm", "base-no-ica", "ts+logreg",
                                                   "fbcsp+lda-shrinkage", "fbts+logreg"}));
    auto unknown = resolveCandidates({"base", "riemann"});
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(unknown.error().detail.find("'riemann'"), std::string::npos)
        << unknown.error().detail;
    auto badClassifier = resolveCandidates({"ts+forest"});
    ASSERT_FALSE(badClassifier);
    EXPECT_NE(badClassifier.error().detail.find("forest"), std::string::npos)
        << badClassifier.error().detail;
    EXPECT_FALSE(resolveCandidates({}));

    // calibrateBundle refuses them before any work and writes nothing.
    const auto base = loadBase();
    const Recording recording = simulatedRecording(30.0, 2);
    CalibrationOptions options = quickOptions();
    options.decoders = {"auto", "csp+nothing"};
    const TempDir dir;
    auto result = calibrateBundle(base, recording, cueRule(), options, dir.path() / "x");
    ASSERT_FALSE(result);
    EXPECT_EQ(result.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(result.error().detail.find("csp+nothing"), std::string::npos)
        << result.error().detail;
    EXPECT_FALSE(fs::exists(dir.path() / "x"));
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

TEST(Calibration, AStoppedFitReturnsCancelledAndWritesNothing) {
    const auto base = loadBase();
    const Recording recording = simulatedRecording(48.0, 3);
    CalibrationOptions options = quickOptions();
    options.folds = 3;
    std::atomic<bool> cancel{true};
    options.cancel = &cancel;
    const TempDir dir;
    auto before = calibrateBundle(base, recording, cueRule(), options, dir.path() / "a");
    ASSERT_FALSE(before);
    EXPECT_EQ(before.error().code, ErrorCode::Cancelled);
    EXPECT_FALSE(fs::exists(dir.path() / "a"));
    // Stopped from another thread while it fits (the session that ended).
    cancel.store(false);
    std::thread stopper([&cancel] {
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        cancel.store(true);
    });
    const auto started = std::chrono::steady_clock::now();
    auto during = calibrateBundle(base, recording, cueRule(), options, dir.path() / "b");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    stopper.join();
    ASSERT_FALSE(during) << "the fit ended before it was stopped (" << seconds << " s)";
    EXPECT_EQ(during.error().code, ErrorCode::Cancelled) << during.error().message();
    EXPECT_FALSE(fs::exists(dir.path() / "b"));
    for (const auto& entry : fs::directory_iterator(dir.path())) {
        ADD_FAILURE() << "left behind: " << entry.path();
    }
    // Not stopped, the same fit writes its bundle.
    cancel.store(false);
    auto whole = calibrateBundle(base, recording, cueRule(), options, dir.path() / "c");
    ASSERT_TRUE(whole) << whole.error().message();
    EXPECT_TRUE(model::ModelBundle::load(dir.path() / "c"));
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
    for (const CandidateScore& c : result->candidates) {
        std::printf("  candidate %-10s window CV %.3f [%.3f, %.3f]%s\n", c.name.c_str(),
                    c.accuracy.value, c.accuracy.low, c.accuracy.high,
                    c.name == result->chosen ? "  <- chosen" : "");
    }
    EXPECT_EQ(result->trialsMove, 11);
    // Measured before decoder selection ("base" only) over seeds 1-8 and 11: calibrated
    // 0.60-0.79, base 0.50-0.64; seed 11 (fixed, so the result is deterministic) gives 0.73 vs
    // 0.59. With the default "auto" the best candidate of seed 11 reaches 0.91.
    EXPECT_GE(result->calibratedAccuracy.value, result->candidates.front().accuracy.value);
    EXPECT_GT(result->calibratedAccuracy.value, result->baseAccuracy.value);
    EXPECT_GT(result->calibratedTrialAccuracy.value, 0.8);

    // The per-patient decision threshold (default: the Trial objective): the online policy
    // replayed over the calibration trials' out-of-fold p(move); the chosen pair's trial
    // balanced accuracy is at least that of the default 0.6 / 0.4 (the search starts there).
    const DecisionThresholds& d = result->decision;
    std::printf("decision threshold %.3f (on %.3f, off %.3f), objective %s: trial balanced "
                "accuracy %.3f (default band %.3f), trial TPR %.3f FPR %.3f; window balanced "
                "accuracy %.3f (at 0.5 %.3f)\n",
                d.threshold, d.onThreshold, d.offThreshold, d.objective.c_str(),
                d.trialBalancedAccuracyCv, d.trialBalancedAccuracyAtDefault,
                d.trialTruePositiveRateCv, d.trialFalsePositiveRateCv, d.balancedAccuracyCv,
                d.balancedAccuracyAtHalf);
    EXPECT_EQ(d.objective, "trial");
    EXPECT_GE(d.trialBalancedAccuracyCv, d.trialBalancedAccuracyAtDefault);
    EXPECT_GT(d.trialBalancedAccuracyCv, 0.5);
    EXPECT_NEAR(d.trialBalancedAccuracyCv,
                0.5 * (d.trialTruePositiveRateCv + 1.0 - d.trialFalsePositiveRateCv), 1e-12);
    EXPECT_GE(d.threshold, 0.05);
    EXPECT_LE(d.threshold, 0.95);
    EXPECT_GE(d.onThreshold - d.offThreshold, 0.05 - 1e-9);
    EXPECT_GE(d.offThreshold, 0.05 - 1e-9);
    EXPECT_LE(d.onThreshold, 0.95 + 1e-9);
    EXPECT_NEAR(d.threshold, 0.5 * (d.onThreshold + d.offThreshold), 1e-12);
    EXPECT_DOUBLE_EQ(d.smoothingSec, 0.375);

    // Stored in model.json and read back into the online decoder's policy; the rest of the
    // configuration is the caller's.
    auto loaded = model::ModelBundle::load(dir.path() / "sim");
    ASSERT_TRUE(loaded) << loaded.error().message();
    const auto& stored = loaded->info().training.at("calibration").at("decision");
    EXPECT_DOUBLE_EQ(stored.at("threshold").get<double>(), d.threshold);
    EXPECT_DOUBLE_EQ(stored.at("balanced_accuracy_cv").get<double>(), d.balancedAccuracyCv);
    DecoderConfig custom;
    custom.hopSec = 0.25;
    custom.policy.minDwellSec = 0.5;
    const DecoderConfig config = decoderConfigFor(*loaded, custom);
    EXPECT_DOUBLE_EQ(config.policy.onThreshold, d.onThreshold);
    EXPECT_DOUBLE_EQ(config.policy.offThreshold, d.offThreshold);
    EXPECT_DOUBLE_EQ(config.hopSec, 0.25);
    EXPECT_DOUBLE_EQ(config.policy.minDwellSec, 0.5);
    EXPECT_DOUBLE_EQ(config.policy.smoothingSec, DecisionPolicyConfig{}.smoothingSec);

    // The Window objective on the same recording: the smoothed out-of-fold p(move) of every
    // window; its balanced accuracy at the chosen t is at least the one at the fixed 0.5.
    CalibrationOptions windowOptions = quickOptions();
    windowOptions.decisionObjective = CalibrationOptions::DecisionObjective::Window;
    auto windowResult =
        calibrateBundle(base, recording, cueRule(), windowOptions, dir.path() / "sim-window");
    ASSERT_TRUE(windowResult) << windowResult.error().message();
    const DecisionThresholds& w = windowResult->decision;
    std::printf("window objective: threshold %.3f, balanced accuracy %.3f (at 0.5 %.3f), TPR "
                "%.3f, TNR %.3f\n",
                w.threshold, w.balancedAccuracyCv, w.balancedAccuracyAtHalf, w.truePositiveRateCv,
                w.trueNegativeRateCv);
    EXPECT_EQ(w.objective, "window");
    EXPECT_GE(w.balancedAccuracyCv, w.balancedAccuracyAtHalf);
    EXPECT_GT(w.balancedAccuracyCv, 0.5);
    EXPECT_NEAR(w.balancedAccuracyCv, 0.5 * (w.truePositiveRateCv + w.trueNegativeRateCv), 1e-12);
    // Same folds and windows as the Trial run: the same calibrated accuracy.
    EXPECT_DOUBLE_EQ(windowResult->calibratedAccuracy.value, result->calibratedAccuracy.value);
}

TEST(Calibration, TrialObjectiveReplaysTheRealtimePolicyWithItsCueReset) {
    // Alternating rest (p = 0.65) and move (p = 0.8) trials: windows start 0.5 s after the cue
    // (TrialSequence::onsetSec) and end 1.0 .. 4.0 s after that. DecisionPolicy restarts at every
    // cue, so nothing carries over from a move trial: a rest trial fires exactly when on <= 0.65.
    // With the default 0.6 / 0.4 every rest trial fires (balanced accuracy 0.5). Every pair with
    // 0.65 < on <= 0.8 separates the trials (on 0.66 .. 0.80 on the 0.01 grid, any off): the
    // choice is the centre of that region, on = 0.73 (7 steps from 0.65 and from 0.81, where
    // trials fail), and of the offs that tie there the one closest to the default 0.40.
    std::vector<TrialSequence> trials;
    for (int k = 0; k < 6; ++k) {
        TrialSequence t;
        t.label = k % 2;
        t.onsetSec = 4.0 * k;
        for (int i = 0; i < 25; ++i) {
            t.timeSec.push_back(t.onsetSec + 1.0 + 0.125 * i);
            t.probability.push_back(t.label == 1 ? 0.8 : 0.65);
        }
        trials.push_back(std::move(t));
    }
    const DecisionThresholds d = chooseTrialDecisionThreshold(trials);
    EXPECT_EQ(d.objective, "trial");
    EXPECT_NEAR(d.onThreshold, 0.73, 1e-9);
    EXPECT_NEAR(d.offThreshold, 0.40, 1e-9);
    EXPECT_NEAR(d.threshold, 0.565, 1e-9);
    EXPECT_NEAR(d.margin, 0.165, 1e-9);
    EXPECT_DOUBLE_EQ(d.trialBalancedAccuracyCv, 1.0);
    EXPECT_DOUBLE_EQ(d.trialTruePositiveRateCv, 1.0);
    EXPECT_DOUBLE_EQ(d.trialFalsePositiveRateCv, 0.0);
    EXPECT_DOUBLE_EQ(d.trialBalancedAccuracyAtDefault, 0.5);
    // Given in any order, the trials are replayed by onset: the same choice.
    std::vector<TrialSequence> shuffled(trials.rbegin(), trials.rend());
    const DecisionThresholds again = chooseTrialDecisionThreshold(shuffled);
    EXPECT_DOUBLE_EQ(again.onThreshold, d.onThreshold);
    EXPECT_DOUBLE_EQ(again.offThreshold, d.offThreshold);
}

TEST(Calibration, BundleWithoutDecisionThresholdsKeepsTheBaseConfig) {
    const auto base = loadBase(); // the shipped CAE bundle: no calibration in model.json
    DecoderConfig custom;
    custom.hopSec = 0.25;
    custom.policy.onThreshold = 0.7;
    custom.policy.offThreshold = 0.2;
    const DecoderConfig config = decoderConfigFor(base, custom);
    EXPECT_DOUBLE_EQ(config.hopSec, 0.25);
    EXPECT_DOUBLE_EQ(config.policy.onThreshold, 0.7);
    EXPECT_DOUBLE_EQ(config.policy.offThreshold, 0.2);
    const DecoderConfig defaults = decoderConfigFor(base);
    EXPECT_DOUBLE_EQ(defaults.policy.onThreshold, 0.6);
    EXPECT_DOUBLE_EQ(defaults.policy.offThreshold, 0.4);
}

TEST(Calibration, DecisionThresholdMaximisesBalancedAccuracyClosestToHalf) {
    // Move 0.7 0.8 0.9, rest 0.2 0.6 0.65: at 0.5 TPR 1, TNR 1/3; every t in (0.65, 0.7]
    // separates them, the grid point of that interval closest to 0.5 is 0.655.
    const DecisionThresholds d =
        chooseDecisionThreshold({0.7, 0.8, 0.9, 0.2, 0.6, 0.65}, {1, 1, 1, 0, 0, 0});
    EXPECT_EQ(d.objective, "window");
    EXPECT_NEAR(d.threshold, 0.655, 1e-9);
    EXPECT_NEAR(d.onThreshold, 0.755, 1e-9);
    EXPECT_NEAR(d.offThreshold, 0.555, 1e-9);
    EXPECT_DOUBLE_EQ(d.balancedAccuracyCv, 1.0);
    EXPECT_NEAR(d.balancedAccuracyAtHalf, 2.0 / 3.0, 1e-12);
    // Separable at 0.5 already: the tie goes to 0.5 itself.
    const DecisionThresholds half = chooseDecisionThreshold({0.9, 0.1}, {1, 0});
    EXPECT_DOUBLE_EQ(half.threshold, 0.5);
    EXPECT_NEAR(half.onThreshold, 0.6, 1e-12);
    EXPECT_NEAR(half.offThreshold, 0.4, 1e-12);
    // Separable only in (0.02, 0.052]: the lowest grid point 0.05, off clamped to 0.01.
    // One class only keeps 0.5.
    const DecisionThresholds low =
        chooseDecisionThreshold({0.052, 0.054, 0.01, 0.02}, {1, 1, 0, 0});
    EXPECT_NEAR(low.threshold, 0.05, 1e-9);
    EXPECT_NEAR(low.offThreshold, 0.01, 1e-12);
    EXPECT_DOUBLE_EQ(chooseDecisionThreshold({0.2, 0.9}, {1, 1}).threshold, 0.5);
}

} // namespace
} // namespace neurohand::engine::calibration
