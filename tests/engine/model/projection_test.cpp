// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/projection.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace neurohand::engine::model;

namespace {

TEST(Projection, PcaFindsTheDominantDirection) {
    // Points on the line (t, 2t, −t) plus small noise: one component carries nearly everything.
    std::mt19937 rng(3);
    std::normal_distribution<float> g(0.0F, 1.0F);
    FeatureMatrix x(200, 3);
    for (int i = 0; i < 200; ++i) {
        const float t = g(rng);
        x.row(i) << t + 0.05F * g(rng), 2.0F * t + 0.05F * g(rng), -t + 0.05F * g(rng);
    }
    const Eigen::MatrixX2d p = pca2d(x);
    const double v1 = (p.col(0).array() - p.col(0).mean()).square().mean();
    const double v2 = (p.col(1).array() - p.col(1).mean()).square().mean();
    // Standardised data: total variance 3, the first component holds almost all of it.
    EXPECT_GT(v1, 2.9);
    EXPECT_LT(v2, 0.05);
}

TEST(Projection, TsneKeepsSeparatedClustersApart) {
    std::mt19937 rng(5);
    std::normal_distribution<float> g(0.0F, 1.0F);
    FeatureMatrix x(100, 10);
    std::vector<int> labels(100);
    for (int i = 0; i < 100; ++i) {
        labels[static_cast<std::size_t>(i)] = i < 50 ? 0 : 1;
        for (int c = 0; c < 10; ++c) {
            x(i, c) = g(rng) + (i < 50 ? 0.0F : 6.0F);
        }
    }
    auto y = tsne2d(x, 10.0, 400, 1);
    ASSERT_TRUE(y) << y.error().detail;
    // Nearly every point's nearest neighbour in the embedding is from its own cluster (a random
    // embedding gives about 49 of 100). t-SNE amplifies rounding: with aarch64's fused
    // multiply-add the count was 94-98 over seeds 1-5 (amd64: 97-100), hence 90, not 97.
    int agree = 0;
    for (int i = 0; i < 100; ++i) {
        double best = 1e300;
        int nearest = -1;
        for (int j = 0; j < 100; ++j) {
            const double d = j == i ? 1e300 : (y->row(i) - y->row(j)).squaredNorm();
            if (d < best) {
                best = d;
                nearest = j;
            }
        }
        agree += labels[static_cast<std::size_t>(nearest)] == labels[static_cast<std::size_t>(i)];
    }
    EXPECT_GE(agree, 90);
    EXPECT_FALSE(tsne2d(x.topRows(20), 10.0, 10, 1)); // fewer than 3·perplexity + 1 points
}

TEST(Projection, WritesAnSvgWithOneMarkerPerPoint) {
    ScatterPanel panel;
    panel.title = "latent <PCA>";
    panel.points = Eigen::MatrixX2d::Random(7, 2);
    panel.labels = {0, 1, 0, 1, 0, 1, 1};
    const auto path = std::filesystem::temp_directory_path() /
                      ("nh_projection_" + std::to_string(::getpid()) + ".svg");
    ASSERT_TRUE(writeScatterSvg(path, std::span(&panel, 1), "caption"));
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    const std::string svg = s.str();
    EXPECT_EQ(svg.rfind("<svg", 0), 0U);
    std::size_t circles = 0;
    for (std::size_t at = svg.find("<circle"); at != std::string::npos;
         at = svg.find("<circle", at + 1)) {
        ++circles;
    }
    EXPECT_EQ(circles, 7U + 2U); // points + two legend markers
    EXPECT_NE(svg.find("latent &lt;PCA&gt;"), std::string::npos);
    std::filesystem::remove(path);
}

} // namespace
