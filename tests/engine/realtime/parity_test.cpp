// SPDX-License-Identifier: GPL-3.0-or-later
// Online/offline parity: the streaming decoder at max speed classifies exactly the windows the
// offline path (whole-recording preprocessing, then windows) classifies, the same way.
#include "shared_data.h"

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/recentre.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/replay_session.h>

#include <gtest/gtest.h>

namespace neurohand::engine {
namespace {

constexpr const char* kR04 = "eegmmidb/S001/S001R04.edf";

TEST(OnlineOfflineParity, ReplayGivesTheSamePerWindowPredictionsAsTheOfflinePath) {
    NEUROHAND_REQUIRE_DATA(kR04);
    const std::filesystem::path bundlePath = NEUROHAND_DEFAULT_BUNDLE_DIR;
    if (!std::filesystem::exists(bundlePath / "model.json")) {
        GTEST_SKIP() << "no bundled model at " << bundlePath;
    }
    auto bundle = model::ModelBundle::load(bundlePath);
    ASSERT_TRUE(bundle.has_value()) << bundle.error().message();
    auto source = ReplaySource::open(test::sharedDataFile(kR04), 0.0, 37); // odd block size
    ASSERT_TRUE(source.has_value());
    DecoderConfig config;
    config.artifact.maxPeakToPeakUv = 1e9F; // score every window, as the offline loop below does
    config.artifact.minPeakToPeakUv = 0.0F;
    auto decoder = DecoderEngine::create(bundle->preprocess(), (*source)->info(),
                                         makeBundleScorer(*bundle), config);
    ASSERT_TRUE(decoder.has_value()) << decoder.error().message();
    auto rule = data::LabelRule::parse("eegmmidb");
    ASSERT_TRUE(rule.has_value());
    auto report = runReplay(**source, *decoder, *rule);
    ASSERT_TRUE(report.has_value()) << report.error().message();
    ASSERT_GT(report->decisions.size(), 900U);

    // Offline: the whole recording through the same chain (without the normalisation), then each
    // window re-centred by the documented running rule (dsp::RecentreSpec; every window passes
    // the gates here, so every window updates the reference), normalised and classified.
    dsp::PreprocessConfig filtering = bundle->preprocess();
    const auto mean = filtering.normMean;
    const auto stdDev = filtering.normStd;
    filtering.normMean.clear();
    filtering.normStd.clear();
    const auto& recording = (*source)->recording();
    auto pre =
        dsp::Preprocessor::create(filtering, recording.channelLabels, recording.sampleRateHz);
    ASSERT_TRUE(pre.has_value());
    auto processed = pre->processRecording(recording);
    ASSERT_TRUE(processed.has_value());
    const int windowSamples = decoder->windowSamples();
    model::RunningRecentrer recentrer;
    if (filtering.recentre.enabled) {
        recentrer = model::RunningRecentrer(filtering.recentre, config.hopSec);
    }
    std::size_t compared = 0;
    for (std::size_t i = 0; i < report->decisions.size(); ++i) {
        const auto& d = report->decisions[i];
        const auto start = d.windowEndSample - windowSamples;
        ASSERT_LE(d.windowEndSample, processed->samplesUv.cols());
        SampleMatrix window = processed->samplesUv.middleCols(start, windowSamples);
        recentrer.process(window);
        for (Eigen::Index r = 0; r < window.rows(); ++r) {
            const auto k = static_cast<std::size_t>(r);
            window.row(r) = (window.row(r).array() - mean[k]) / stdDev[k];
        }
        const auto offline = bundle->predict(window);
        ASSERT_TRUE(offline.has_value());
        ASSERT_EQ(report->rawPrediction[i], *offline) << "window ending at " << d.windowEndSample;
        ++compared;
    }
    EXPECT_EQ(compared, report->decisions.size());
    EXPECT_EQ(recentrer.updates(), decoder->recentrer().updates());
}

} // namespace
} // namespace neurohand::engine
