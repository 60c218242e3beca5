// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/resampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace neurohand::engine::dsp {
namespace {

SampleMatrix sine(int channels, Eigen::Index n, double hz, double rate) {
    SampleMatrix x(channels, n);
    for (int c = 0; c < channels; ++c) {
        for (Eigen::Index i = 0; i < n; ++i) {
            x(c, i) =
                static_cast<float>((c + 1) * std::sin(2.0 * std::numbers::pi * hz * i / rate));
        }
    }
    return x;
}

class ResamplerRates : public ::testing::TestWithParam<double> {};

TEST_P(ResamplerRates, StreamingInRandomBlocksEqualsWholeSignal) {
    const double rate = GetParam();
    const auto n = static_cast<Eigen::Index>(3 * rate + 7);
    const SampleMatrix x = sine(2, n, 11.0, rate);
    auto whole = PolyphaseResampler::create(rate, 250.0, 2);
    ASSERT_TRUE(whole) << whole.error().message();
    SampleMatrix all;
    whole->process(x, all);
    EXPECT_EQ(all.cols(), whole->outputCountFor(n));
    EXPECT_EQ(all.cols(), static_cast<Eigen::Index>(std::ceil(n * 250.0 / rate - 1e-9)));

    auto stream = PolyphaseResampler::create(rate, 250.0, 2);
    ASSERT_TRUE(stream);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> len(0, 37);
    SampleMatrix joined(2, all.cols());
    Eigen::Index in = 0;
    Eigen::Index outPos = 0;
    SampleMatrix part;
    while (in < n) {
        const Eigen::Index take = std::min<Eigen::Index>(len(rng), n - in);
        const SampleMatrix block = x.middleCols(in, take);
        stream->process(block, part);
        ASSERT_LE(outPos + part.cols(), joined.cols());
        joined.middleCols(outPos, part.cols()) = part;
        outPos += part.cols();
        in += take;
    }
    ASSERT_EQ(outPos, all.cols());
    EXPECT_EQ(joined, all); // bit-identical
}

TEST_P(ResamplerRates, KeepsTheAmplitudeOfAPassbandSine) {
    const double rate = GetParam();
    const auto n = static_cast<Eigen::Index>(4 * rate);
    auto r = PolyphaseResampler::create(rate, 250.0, 1);
    ASSERT_TRUE(r);
    SampleMatrix y;
    r->process(sine(1, n, 20.0, rate), y);
    // After the FIR delay the output is a 20 Hz sine at 250 Hz; compare RMS over the last 2 s.
    const Eigen::Index tail = 500;
    const double rms = std::sqrt(y.rightCols(tail).cast<double>().squaredNorm() / tail);
    EXPECT_NEAR(rms, 1.0 / std::sqrt(2.0), 0.01);
}

INSTANTIATE_TEST_SUITE_P(CommonRates, ResamplerRates,
                         ::testing::Values(128.0, 160.0, 200.0, 250.0, 256.0, 500.0, 1000.0));

TEST(PolyphaseResampler, ReducesTheRateRatio) {
    auto r = PolyphaseResampler::create(160.0, 250.0, 1);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->upFactor(), 25);
    EXPECT_EQ(r->downFactor(), 16);
    auto d = PolyphaseResampler::create(500.0, 250.0, 1);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->upFactor(), 1);
    EXPECT_EQ(d->downFactor(), 2);
}

TEST(PolyphaseResampler, AttenuatesAliasesWhenDownsampling) {
    // 200 Hz at 1000 Hz would alias to 50 Hz at 250 Hz; the anti-alias filter must stop it.
    auto r = PolyphaseResampler::create(1000.0, 250.0, 1);
    ASSERT_TRUE(r);
    SampleMatrix y;
    r->process(sine(1, 4000, 200.0, 1000.0), y);
    const double rms = std::sqrt(y.rightCols(500).cast<double>().squaredNorm() / 500);
    EXPECT_LT(20.0 * std::log10(rms / (1.0 / std::sqrt(2.0))), -55.0);
}

TEST(PolyphaseResampler, RejectsBadRates) {
    EXPECT_FALSE(PolyphaseResampler::create(0.0, 250.0, 1));
    EXPECT_FALSE(PolyphaseResampler::create(-128.0, 250.0, 1));
    EXPECT_FALSE(PolyphaseResampler::create(std::nan(""), 250.0, 1));
    EXPECT_FALSE(PolyphaseResampler::create(160.5, 250.0, 1));
    EXPECT_FALSE(PolyphaseResampler::create(160.0, 250.0, 0));
}

} // namespace
} // namespace neurohand::engine::dsp
