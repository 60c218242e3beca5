// SPDX-License-Identifier: GPL-3.0-or-later
// ICA on synthetic mixtures with known sources.
#include "neurohand/engine/dsp/ica.h"
#include "neurohand/engine/dsp/montage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace neurohand::engine::dsp {
namespace {

constexpr double kRate = 250.0;

/// 12 sources at 250 Hz for `seconds`: 11 "brain" sources (10–30 Hz sines with random phase
/// jitter plus noise) and one "eye" source (slow 0.5–3 Hz blinks), mixed by a fixed matrix whose
/// eye column loads only the frontal channels F7 F3 F4 F8 (rows 0, 1, 10, 11).
struct Synthetic {
    SampleMatrix data;
    Eigen::MatrixXd mixing;
    Eigen::MatrixXd sources;
};

Synthetic makeMixture(double seconds, unsigned seed) {
    const auto n = static_cast<Eigen::Index>(seconds * kRate);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    Eigen::MatrixXd s(12, n);
    for (int i = 0; i < 11; ++i) {
        const double f = 9.0 + 2.0 * i;
        double phase = 0.0;
        for (Eigen::Index t = 0; t < n; ++t) {
            phase += 2.0 * std::numbers::pi * f / kRate + 0.05 * noise(rng);
            // Super-Gaussian amplitude bursts make every source non-Gaussian.
            const double burst =
                0.5 + std::pow(std::sin(std::numbers::pi * t / (kRate * (1.3 + 0.2 * i))), 8);
            s(i, t) = 10.0 * burst * std::sin(phase) + noise(rng);
        }
    }
    // Blinks: a 0.3 s raised cosine every ~2–5 s, 100 µV.
    s.row(11).setZero();
    Eigen::Index next = static_cast<Eigen::Index>(kRate);
    while (next + 75 < n) {
        for (Eigen::Index k = 0; k < 75; ++k) {
            s(11, next + k) = 100.0 * (0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * k / 75.0));
        }
        next += static_cast<Eigen::Index>((2.0 + 3.0 * uni(rng)) * kRate);
    }
    Eigen::MatrixXd a(12, 12);
    for (int r = 0; r < 12; ++r) {
        for (int c = 0; c < 11; ++c) {
            a(r, c) = 0.2 + uni(rng);
        }
        a(r, 11) = (r == 0 || r == 1 || r == 10 || r == 11) ? 1.0 : 0.02;
    }
    Synthetic out;
    out.mixing = a;
    out.sources = s;
    out.data = (a * s).cast<float>();
    return out;
}

TEST(FitIca, FindsTheBlinkSourceLabelsItEyeAndTheCleaningRemovesIt) {
    const Synthetic syn = makeMixture(60.0, 1);
    const auto model = fitIca(syn.data, kModelChannels, kRate);
    ASSERT_TRUE(model) << model.error().message();
    EXPECT_TRUE(model->converged);
    const auto removed = model->artifactComponents();
    int eyes = 0;
    for (const auto& c : model->components) {
        if (c.kind == ComponentKind::Eye) {
            ++eyes;
            EXPECT_NE(c.reason.find("eye: frontal share"), std::string::npos);
            EXPECT_GT(c.frontalShare, 0.9);
        }
    }
    EXPECT_EQ(eyes, 1);
    // Cleaning removes the blink contribution: the residual of the cleaned data against the
    // blink-free mixture is small compared with the blink's own contribution.
    const Eigen::MatrixXf c = model->cleaningMatrix();
    Eigen::MatrixXd noBlink = syn.sources;
    noBlink.row(11).setZero();
    const Eigen::MatrixXd clean = syn.mixing * noBlink;
    const Eigen::MatrixXd blink = syn.mixing.col(11) * syn.sources.row(11);
    const Eigen::MatrixXd cleaned = c.cast<double>() * syn.data.cast<double>();
    // Compare after removing channel means (the cleaning matrix acts on centred data).
    const Eigen::MatrixXd diff = cleaned - clean;
    const Eigen::MatrixXd diffCentred = diff.colwise() - diff.rowwise().mean();
    const Eigen::MatrixXd blinkCentred = blink.colwise() - blink.rowwise().mean();
    EXPECT_LT(diffCentred.norm(), 0.15 * blinkCentred.norm());
}

TEST(FitIca, SameSeedSameResult) {
    const Synthetic syn = makeMixture(30.0, 2);
    const auto a = fitIca(syn.data, kModelChannels, kRate);
    const auto b = fitIca(syn.data, kModelChannels, kRate);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->unmixing, b->unmixing);
    EXPECT_EQ(a->cleaningMatrix(), b->cleaningMatrix());
}

TEST(FitIca, CleaningWithNothingRemovedIsIdentity) {
    const Synthetic syn = makeMixture(30.0, 3);
    const auto model = fitIca(syn.data, kModelChannels, kRate);
    ASSERT_TRUE(model);
    EXPECT_TRUE(model->cleaningMatrix({}).isApprox(Eigen::MatrixXf::Identity(12, 12)));
    // Removing every component leaves nothing.
    std::vector<int> all(12);
    for (int i = 0; i < 12; ++i) {
        all[static_cast<std::size_t>(i)] = i;
    }
    EXPECT_LT(model->cleaningMatrix(all).cwiseAbs().maxCoeff(), 1e-3F);
}

TEST(FitIca, RejectsRankDeficientShortAndNonFiniteData) {
    Synthetic syn = makeMixture(30.0, 4);
    SampleMatrix copy = syn.data;
    copy.row(3) = copy.row(2);
    auto r = fitIca(copy, kModelChannels, kRate);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("rank-deficient"), std::string::npos);
    r = fitIca(syn.data.leftCols(1000), kModelChannels, kRate);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("20 s"), std::string::npos);
    SampleMatrix bad = syn.data;
    bad(0, 10) = std::nanf("");
    EXPECT_FALSE(fitIca(bad, kModelChannels, kRate));
    EXPECT_FALSE(fitIca(syn.data, {"A"}, kRate));
}

} // namespace
} // namespace neurohand::engine::dsp
