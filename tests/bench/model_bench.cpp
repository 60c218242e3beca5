// SPDX-License-Identifier: GPL-3.0-or-later
// Decoder latency per 12×250 window on one core: the bundled default model (CAE encoder on
// OpenCV dnn + Real AdaBoost), its parts, and the classical baselines.
// Run: <build>/tests/bench/model_bench
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/recentre.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <opencv2/core.hpp>
#include <random>

using namespace neurohand::engine;
using namespace neurohand::engine::model;

namespace {

const ModelBundle& bundle() {
    static const ModelBundle b = [] {
        cv::setNumThreads(1);
        auto loaded = ModelBundle::load(NEUROHAND_CAE_MODEL_DIR);
        if (!loaded) {
            std::fprintf(stderr, "model_bench: %s\n", loaded.error().detail.c_str());
            std::exit(1);
        }
        return std::move(*loaded);
    }();
    return b;
}

SampleMatrix window(std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> g(0.0F, 1.0F);
    SampleMatrix w(12, 250);
    for (Eigen::Index i = 0; i < w.size(); ++i) {
        w.data()[i] = g(rng);
    }
    return w;
}

void BM_EncoderPlusAdaBoost(benchmark::State& state) {
    const ModelBundle& b = bundle();
    const SampleMatrix w = window(1);
    for (auto _ : state) {
        auto label = b.predict(w);
        benchmark::DoNotOptimize(label);
    }
}
BENCHMARK(BM_EncoderPlusAdaBoost)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);

void BM_EncoderOnly(benchmark::State& state) {
    const ModelBundle& b = bundle();
    const SampleMatrix w = window(2);
    for (auto _ : state) {
        auto latent = b.encoder().encode(w);
        benchmark::DoNotOptimize(latent);
    }
}
BENCHMARK(BM_EncoderOnly)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);

void BM_AdaBoostOnly(benchmark::State& state) {
    const ModelBundle& b = bundle();
    const Eigen::VectorXf latent = *b.encoder().encode(window(3));
    for (auto _ : state) {
        benchmark::DoNotOptimize(b.classifier().predict(
            std::span<const float>(latent.data(), static_cast<std::size_t>(latent.size()))));
    }
}
BENCHMARK(BM_AdaBoostOnly)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);

// CSP (6 filters) + shrinkage LDA, fitted on synthetic windows.
void BM_CspLda(benchmark::State& state) {
    WindowDataset d;
    for (int i = 0; i < 200; ++i) {
        SampleMatrix w = window(static_cast<std::uint32_t>(100 + i));
        w.row(i % 2 == 0 ? 2 : 9) *= 2.0F;
        d.add(std::move(w), i % 2, i, "synthetic", i);
    }
    std::vector<std::size_t> all(d.size());
    std::iota(all.begin(), all.end(), 0);
    CspExtractor csp(6);
    (void)csp.fit(d, all);
    auto lda = makeClassifier("lda-shrinkage");
    (void)(*lda)->fit(*csp.transform(d, all), labelsAt(d, all));
    const SampleMatrix w = window(4);
    for (auto _ : state) {
        const Eigen::VectorXf f = csp.features(w);
        benchmark::DoNotOptimize(
            (*lda)->predict(std::span<const float>(f.data(), static_cast<std::size_t>(f.size()))));
    }
}
BENCHMARK(BM_CspLda)->Unit(benchmark::kMicrosecond)->Repetitions(10)->ReportAggregatesOnly(true);

// A window decoder of the given feature kind and classifier, fitted on synthetic windows; one
// decision = features of one window (re-centring included: a 12x12 whitening product) + class.
void windowDecoder(benchmark::State& state, const char* featureKind, const char* classifier) {
    WindowDataset d;
    for (int i = 0; i < 200; ++i) {
        SampleMatrix w = window(static_cast<std::uint32_t>(100 + i));
        w.row(i % 2 == 0 ? 2 : 9) *= 2.0F;
        d.add(std::move(w), i % 2, i, "synthetic", i);
    }
    std::vector<std::size_t> all(d.size());
    std::iota(all.begin(), all.end(), 0);
    auto extractor = makeFeatureExtractor(featureKind);
    (void)(*extractor)->fit(d, all);
    auto model = makeClassifier(classifier);
    (void)(*model)->fit(*(*extractor)->transform(d, all), labelsAt(d, all));
    const Eigen::MatrixXf recentring = Eigen::MatrixXf::Identity(12, 12);
    const SampleMatrix raw = window(4);
    for (auto _ : state) {
        SampleMatrix w = raw;
        applyRecentring(w, recentring);
        const Eigen::VectorXf f = *(*extractor)->extract(w);
        benchmark::DoNotOptimize((*model)->probability(
            std::span<const float>(f.data(), static_cast<std::size_t>(f.size()))));
    }
}
BENCHMARK_CAPTURE(windowDecoder, fbcsp_lda, "fbcsp", "lda-shrinkage")
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(windowDecoder, fbts_logreg, "fb-tangent-space", "logreg")
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(windowDecoder, mdm, "covariance", "mdm")
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);

} // namespace

BENCHMARK_MAIN();
