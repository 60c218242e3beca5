// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/iir_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace neurohand::engine::dsp {
namespace {

/// Steady-state gain (dB) of the causal filter for a sine, measured on the second half.
double measuredGainDb(SosFilter& f, double hz, double rate, int seconds) {
    const auto n = static_cast<Eigen::Index>(seconds * rate);
    SampleMatrix x(1, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        x(0, i) = static_cast<float>(std::sin(2.0 * std::numbers::pi * hz * i / rate));
    }
    SampleMatrix y = x;
    f.process(y);
    const auto half = n / 2;
    const double inRms = std::sqrt(x.rightCols(half).cast<double>().squaredNorm() / half);
    const double outRms = std::sqrt(y.rightCols(half).cast<double>().squaredNorm() / half);
    return 20.0 * std::log10(outRms / inRms);
}

TEST(ButterworthBandPass, TenHertzPassesAndTwoHertzIsAttenuatedAt250Hz) {
    const auto sos = designButterworthBandPass(8.0, 40.0, 4, 250.0);
    ASSERT_TRUE(sos) << sos.error().message();
    EXPECT_EQ(sos->sections.size(), 4U);
    SosFilter pass(*sos, 1);
    EXPECT_GE(measuredGainDb(pass, 10.0, 250.0, 20), -0.5);
    SosFilter stop(*sos, 1);
    EXPECT_LE(measuredGainDb(stop, 2.0, 250.0, 40), -30.0);
    // Butterworth edges are at −3 dB.
    EXPECT_NEAR(sos->gainDb(8.0, 250.0), -3.0103, 0.01);
    EXPECT_NEAR(sos->gainDb(40.0, 250.0), -3.0103, 0.01);
}

} // namespace
} // namespace neurohand::engine::dsp
