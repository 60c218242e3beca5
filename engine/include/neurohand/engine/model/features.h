// SPDX-License-Identifier: GPL-3.0-or-later
// Feature extractors from windows: CSP log-variance, Riemannian tangent space, vectorised
// covariance (for minimum distance to mean), and the CAE encoder.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>
#include <neurohand/engine/model/encoder.h>

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>

namespace neurohand::engine::model {

/// Turns windows into feature vectors; fit() learns from training windows only.
class FeatureExtractor {
public:
    virtual ~FeatureExtractor() = default;
    [[nodiscard]] virtual std::string kind() const = 0;
    /// Learns the transform from `dataset` at `indices` (labels used by CSP only).
    [[nodiscard]] virtual Result<void> fit(const WindowDataset& dataset,
                                           std::span<const std::size_t> indices) = 0;
    /// Features of the windows at `indices`, one row each.
    [[nodiscard]] virtual Result<FeatureMatrix>
    transform(const WindowDataset& dataset, std::span<const std::size_t> indices) const = 0;
};

/// Common spatial patterns: `filters` spatial filters (half from each end of the generalised
/// eigen-spectrum of class-1 vs class-0 covariance), feature = log of the filtered variance.
class CspExtractor final : public FeatureExtractor {
public:
    explicit CspExtractor(int filters = 6)
        : m_filters(filters) {}
    [[nodiscard]] std::string kind() const override { return "csp"; }
    [[nodiscard]] Result<void> fit(const WindowDataset& dataset,
                                   std::span<const std::size_t> indices) override;
    [[nodiscard]] Result<FeatureMatrix>
    transform(const WindowDataset& dataset, std::span<const std::size_t> indices) const override;
    /// Spatial filters, one per row (filters × channels); empty before fit.
    [[nodiscard]] const Eigen::MatrixXd& filters() const noexcept { return m_w; }
    /// Log-variance features of one window.
    [[nodiscard]] Eigen::VectorXf features(const SampleMatrix& window) const;

private:
    int m_filters;
    Eigen::MatrixXd m_w;
};

/// Covariance → tangent space at the Riemannian mean of the training covariances.
class TangentSpaceExtractor final : public FeatureExtractor {
public:
    [[nodiscard]] std::string kind() const override { return "tangent-space"; }
    [[nodiscard]] Result<void> fit(const WindowDataset& dataset,
                                   std::span<const std::size_t> indices) override;
    [[nodiscard]] Result<FeatureMatrix>
    transform(const WindowDataset& dataset, std::span<const std::size_t> indices) const override;
    [[nodiscard]] const Eigen::MatrixXd& reference() const noexcept { return m_reference; }

private:
    Eigen::MatrixXd m_reference;
    Eigen::MatrixXd m_invSqrt;
};

/// Vectorised covariance (channels² values, row-major), the input of the "mdm" classifier.
class CovarianceExtractor final : public FeatureExtractor {
public:
    [[nodiscard]] std::string kind() const override { return "covariance"; }
    [[nodiscard]] Result<void> fit(const WindowDataset&, std::span<const std::size_t>) override {
        return {};
    }
    [[nodiscard]] Result<FeatureMatrix>
    transform(const WindowDataset& dataset, std::span<const std::size_t> indices) const override;
};

/// The CAE encoder as an extractor (nothing to fit: the encoder is trained by neurohand-train).
class EncoderExtractor final : public FeatureExtractor {
public:
    explicit EncoderExtractor(const OnnxEncoder& encoder)
        : m_encoder(&encoder) {}
    [[nodiscard]] std::string kind() const override { return "cae-encoder"; }
    [[nodiscard]] Result<void> fit(const WindowDataset&, std::span<const std::size_t>) override {
        return {};
    }
    [[nodiscard]] Result<FeatureMatrix>
    transform(const WindowDataset& dataset, std::span<const std::size_t> indices) const override;

private:
    const OnnxEncoder* m_encoder;
};

/// Raw windows flattened (channels × samples values), for the "raw vs latent" projection.
[[nodiscard]] FeatureMatrix flattenWindows(const WindowDataset& dataset,
                                           std::span<const std::size_t> indices);

} // namespace neurohand::engine::model
