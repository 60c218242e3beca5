// SPDX-License-Identifier: GPL-3.0-or-later
// Streaming preprocessing speed: montage + resample to 250 Hz + 8–40 Hz band-pass + 12×12 ICA
// cleaning matrix, fed in device-sized blocks. The counter "x_realtime" is seconds of signal
// processed per second of wall time on one core (the issue requires ≥ 2000).
// Run: <build>/tests/bench/dsp_bench --benchmark_min_time=0.5
#include "neurohand/engine/dsp/ica.h"
#include "neurohand/engine/dsp/preprocessor.h"

#include <benchmark/benchmark.h>

#include <random>

namespace {

using neurohand::engine::SampleMatrix;
using namespace neurohand::engine::dsp;

std::vector<std::string> sourceLabels(int extra) {
    std::vector<std::string> labels = {"AF3", "F7", "F3", "FC5", "T7", "P7", "O1",
                                       "O2",  "P8", "T8", "FC6", "F4", "F8", "AF4"};
    for (int i = 0; i < extra; ++i) {
        labels.push_back("X" + std::to_string(i));
    }
    return labels;
}

/// args: source rate (Hz), number of source channels (≥ 14), block length (samples).
void streamingChain(benchmark::State& state) {
    const auto rate = static_cast<double>(state.range(0));
    const auto channels = static_cast<int>(state.range(1));
    const auto block = static_cast<Eigen::Index>(state.range(2));
    PreprocessConfig config;
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0.0F, 1.0F);
    config.icaCleaning = Eigen::MatrixXf::Identity(12, 12);
    for (Eigen::Index r = 0; r < 12; ++r) {
        for (Eigen::Index c = 0; c < 12; ++c) {
            config.icaCleaning(r, c) += 0.05F * noise(rng);
        }
    }
    auto pre = Preprocessor::create(config, sourceLabels(channels - 14), rate);
    if (!pre) {
        state.SkipWithError(pre.error().detail.c_str());
        return;
    }
    // 10 s of noise, fed block by block in a loop.
    const auto total = static_cast<Eigen::Index>(10 * rate);
    SampleMatrix signal(channels, total);
    for (Eigen::Index r = 0; r < channels; ++r) {
        for (Eigen::Index c = 0; c < total; ++c) {
            signal(r, c) = 20.0F * noise(rng);
        }
    }
    SampleMatrix in(channels, block);
    SampleMatrix out;
    Eigen::Index pos = 0;
    std::int64_t samples = 0;
    for (auto _ : state) {
        if (pos + block > total) {
            pos = 0;
        }
        in = signal.middleCols(pos, block);
        pos += block;
        auto r = pre->push(in, out);
        benchmark::DoNotOptimize(r);
        benchmark::DoNotOptimize(out.data());
        samples += block;
    }
    state.counters["x_realtime"] =
        benchmark::Counter(static_cast<double>(samples) / rate, benchmark::Counter::kIsRate);
    state.SetItemsProcessed(samples);
}

void icaFit(benchmark::State& state) {
    // 60 s of 12-channel mixed noise/sines at 250 Hz.
    const Eigen::Index n = 60 * 250;
    std::mt19937 rng(2);
    std::normal_distribution<float> noise(0.0F, 1.0F);
    SampleMatrix s(12, n);
    for (Eigen::Index r = 0; r < 12; ++r) {
        for (Eigen::Index c = 0; c < n; ++c) {
            const float laplace = std::log(std::abs(noise(rng)) + 1e-3F);
            s(r, c) = 10.0F * laplace + 5.0F * std::sin(0.05F * static_cast<float>((r + 1) * c));
        }
    }
    Eigen::MatrixXf a = Eigen::MatrixXf::Random(12, 12) + Eigen::MatrixXf::Identity(12, 12) * 2;
    const SampleMatrix x = a * s;
    for (auto _ : state) {
        auto model = fitIca(x, kModelChannels, 250.0);
        benchmark::DoNotOptimize(model);
    }
}

} // namespace

// EPOC+ (14 ch, 128 Hz, 1/8 s blocks), eegmmidb (64 ch, 160 Hz), WAY-EEG-GAL (32 ch, 500 Hz).
BENCHMARK(streamingChain)
    ->Args({128, 14, 16})
    ->Args({160, 64, 20})
    ->Args({500, 32, 63})
    ->Args({256, 14, 32})
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(icaFit)->Repetitions(3)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
