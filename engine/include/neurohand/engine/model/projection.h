// SPDX-License-Identifier: GPL-3.0-or-later
// 2-D projections of windows and latents (PCA, exact t-SNE) and an SVG scatter plot of them.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace neurohand::engine::model {

/// First two principal components (n × 2) of the rows of `x` (centred, each feature scaled to
/// unit variance first).
[[nodiscard]] Eigen::MatrixX2d pca2d(const FeatureMatrix& x);

/// Exact t-SNE (van der Maaten & Hinton 2008) to 2-D: Gaussian affinities with per-point
/// bandwidth found by bisection for `perplexity`, early exaggeration 12 for the first 250
/// iterations, momentum 0.5 → 0.8, gains. O(n²) memory and time per iteration: meant for up to a
/// few thousand points. The input is first reduced to its 30 leading principal components.
/// InvalidInput when there are fewer than 3·perplexity + 1 rows. Deterministic for `seed`.
[[nodiscard]] Result<Eigen::MatrixX2d> tsne2d(const FeatureMatrix& x, double perplexity = 30.0,
                                              int iterations = 750, std::uint64_t seed = 1);

/// One panel of a scatter figure.
struct ScatterPanel {
    std::string title;
    Eigen::MatrixX2d points;
    std::vector<int> labels; ///< colour per point (0 rest, 1 move)
};

/// Writes the panels side by side as an SVG file (class 0 blue, class 1 orange, with a legend).
[[nodiscard]] Result<void> writeScatterSvg(const std::filesystem::path& path,
                                           std::span<const ScatterPanel> panels,
                                           const std::string& caption);

} // namespace neurohand::engine::model
