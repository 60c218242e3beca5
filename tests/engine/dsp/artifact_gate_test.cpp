// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/artifact_gate.h"
#include "neurohand/engine/dsp/iir_filter.h"
#include "neurohand/engine/dsp/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace neurohand::engine::dsp {
namespace {

SampleMatrix window(float amplitude) {
    SampleMatrix w(3, 250);
    for (Eigen::Index c = 0; c < 250; ++c) {
        w.col(c).setConstant(amplitude *
                             static_cast<float>(std::sin(2.0 * std::numbers::pi * c / 25.0)));
    }
    return w;
}

TEST(ArtifactGate, PassesNormalEegAndNamesTheFailingChannel) {
    const ArtifactThresholds t{100.0F, 0.5F};
    EXPECT_TRUE(checkWindow(window(20.0F), t).passed());
    SampleMatrix big = window(20.0F);
    big(2, 100) = 150.0F;
    const auto g = checkWindow(big, t);
    EXPECT_EQ(g.reason, GateReason::PeakToPeak);
    EXPECT_EQ(g.channel, 2);
    EXPECT_NEAR(g.valueUv, 170.0F, 0.1F);
    SampleMatrix flat = window(20.0F);
    flat.row(1).setConstant(3.0F);
    EXPECT_EQ(checkWindow(flat, t).reason, GateReason::Flat);
    SampleMatrix nan = window(20.0F);
    nan(0, 3) = std::numeric_limits<float>::infinity();
    EXPECT_EQ(checkWindow(nan, t).reason, GateReason::NonFinite);
    EXPECT_STREQ(toString(GateReason::PeakToPeak), "peak-to-peak");
}

TEST(Notch, RemovesMainsAndKeepsTenHertz) {
    const auto n = designNotch(50.0, 30.0, 250.0);
    ASSERT_TRUE(n);
    EXPECT_LT(n->gainDb(50.0, 250.0), -60.0);
    EXPECT_GT(n->gainDb(10.0, 250.0), -0.1);
    EXPECT_FALSE(designNotch(200.0, 30.0, 250.0));
}

TEST(FilterDesign, WorksAtManyRatesAndRejectsBadEdges) {
    for (const double rate : {128.0, 160.0, 250.0, 256.0, 500.0, 1000.0}) {
        const auto bp = designButterworthBandPass(8.0, 40.0, 4, rate);
        ASSERT_TRUE(bp) << rate;
        EXPECT_NEAR(bp->gainDb(17.0, rate), 0.0, 0.5) << rate; // near the 17.9 Hz centre
        EXPECT_LT(bp->gainDb(2.0, rate), -30.0) << rate;
        EXPECT_LT(bp->gainDb(rate > 200.0 ? 90.0 : 62.0, rate), -12.0) << rate;
    }
    EXPECT_FALSE(designButterworthBandPass(8.0, 40.0, 4, 0.0));
    EXPECT_FALSE(designButterworthBandPass(40.0, 8.0, 4, 250.0));
    EXPECT_FALSE(designButterworthBandPass(8.0, 130.0, 4, 250.0));
    EXPECT_FALSE(designButterworthBandPass(8.0, 40.0, 0, 250.0));
    const auto lp = designButterworthLowPass(30.0, 3, 250.0);
    ASSERT_TRUE(lp);
    EXPECT_NEAR(lp->gainDb(0.0, 250.0), 0.0, 1e-9);
    EXPECT_NEAR(lp->gainDb(30.0, 250.0), -3.0103, 0.01);
    const auto hp = designButterworthHighPass(1.0, 2, 250.0);
    ASSERT_TRUE(hp);
    EXPECT_NEAR(hp->gainDb(1.0, 250.0), -3.0103, 0.01);
    EXPECT_NEAR(hp->gainDb(125.0, 250.0), 0.0, 1e-9);
}

TEST(ZeroPhase, HasNoDelayAndSquaredMagnitude) {
    const auto bp = designButterworthBandPass(8.0, 40.0, 4, 250.0);
    ASSERT_TRUE(bp);
    SampleMatrix x(1, 2500);
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
        x(0, i) = static_cast<float>(std::sin(2.0 * std::numbers::pi * 15.0 * i / 250.0));
    }
    const SampleMatrix y = filtfiltZeroPhase(*bp, x);
    // In the middle the output is in phase with the input; gain |H(15)|².
    const double g = std::pow(std::abs(bp->response(15.0, 250.0)), 2);
    for (Eigen::Index i = 1000; i < 1500; ++i) {
        ASSERT_NEAR(y(0, i), g * x(0, i), 0.01) << i;
    }
}

TEST(Welch, SinePowerIsHalfTheSquaredAmplitude) {
    SampleMatrix x(1, 5000);
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
        x(0, i) = static_cast<float>(4.0 * std::sin(2.0 * std::numbers::pi * 10.0 * i / 250.0));
    }
    const Psd psd = welchPsd(x.row(0), 250.0, 500);
    EXPECT_NEAR(psd.bandPower(8.0, 12.0), 8.0, 0.2);
    EXPECT_LT(psd.bandPower(20.0, 40.0), 0.01);
}

} // namespace
} // namespace neurohand::engine::dsp
