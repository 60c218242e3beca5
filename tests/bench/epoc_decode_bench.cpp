// SPDX-License-Identifier: GPL-3.0-or-later
// Cost of the EPOC dongle pipeline per report (AES-128-ECB decrypt + decode + counter/quality
// bookkeeping): the budget is one report every 3.9 ms at 256 Hz on a Jetson Nano.
#include <neurohand/engine/devices/emotiv/epoc_protocol.h>

#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <vector>

namespace {

using namespace neurohand::engine::emotiv;

std::vector<std::array<std::uint8_t, 32>> reports(EpocModel model, int count) {
    auto cipher = EpocCipher::create(deriveEpocKey("SN20120526998912", model).value(),
                                     model == EpocModel::EpocX ? 0x55 : 0x00)
                      .value();
    std::vector<std::array<std::uint8_t, 32>> out;
    for (int i = 0; i < count; ++i) {
        std::array<std::uint8_t, 32> frame{};
        frame[0] = static_cast<std::uint8_t>(i % 128);
        frame[1] = 16; // EEG packet in the 16-bit layout; ignored by the 14-bit one
        for (std::size_t b = 2; b < frame.size(); ++b) {
            frame[b] = static_cast<std::uint8_t>(i * 7 + static_cast<int>(b) * 13);
        }
        out.push_back(cipher.encrypt(frame).value());
    }
    return out;
}

void decode(benchmark::State& state, EpocModel model) {
    const auto input = reports(model, 128);
    auto decoder = EpocDecoder::create("SN20120526998912", model, 128).value();
    std::size_t i = 0;
    for (auto _ : state) {
        auto sample = decoder.feed(input[i % input.size()]);
        benchmark::DoNotOptimize(sample);
        ++i;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

BENCHMARK_CAPTURE(decode, epoc_consumer_14bit, EpocModel::EpocConsumer)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(decode, epoc_plus_16bit, EpocModel::EpocPlus)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(decode, epoc_x, EpocModel::EpocX)->Repetitions(5)->ReportAggregatesOnly(true);

} // namespace

BENCHMARK_MAIN();
