// SPDX-License-Identifier: GPL-3.0-or-later
// Feature extractors from windows: CSP log-variance, Riemannian tangent space, vectorised
// covariance (for minimum distance to mean), and the CAE encoder.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>
#include <neurohand/engine/model/encoder.h>

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>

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
    /// Features of one window (channels() × any samples). InvalidInput before fit or on a
    /// channel count that differs from training. Const; one thread at a time per object.
    [[nodiscard]] virtual Result<Eigen::VectorXf> extract(const SampleMatrix& window) const;
    /// Channel count it was fitted on (0 before fit).
    [[nodiscard]] virtual int channels() const noexcept { return 0; }
    /// Length of one feature vector (0 before fit).
    [[nodiscard]] virtual int dims() const noexcept { return 0; }
    /// Writes the fitted state (kind, channels, filters / reference) to `path` as an OpenCV
    /// FileStorage file; InvalidInput before fit or for kinds without a saved form (the CAE
    /// encoder lives in encoder.onnx), Io on write errors.
    [[nodiscard]] virtual Result<void> save(const std::filesystem::path& path) const;
};

/// The window decoders a bundle can carry instead of the CAE, by feature kind: "csp",
/// "tangent-space", "covariance" (MDM's input).
[[nodiscard]] std::vector<std::string> featureKinds();

/// A new, unfitted extractor of `kind` (CSP with 6 filters). InvalidInput for other kinds.
[[nodiscard]] Result<std::unique_ptr<FeatureExtractor>> makeFeatureExtractor(std::string_view kind);

/// Loads a file written by FeatureExtractor::save. ModelInvalid naming `path` when it is
/// missing, unparsable, of an unknown kind, or its matrices are inconsistent (not SPD, wrong
/// sizes, non-finite).
[[nodiscard]] Result<std::unique_ptr<FeatureExtractor>>
loadFeatureExtractor(const std::filesystem::path& path);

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
    [[nodiscard]] Result<Eigen::VectorXf> extract(const SampleMatrix& window) const override;
    [[nodiscard]] int channels() const noexcept override { return static_cast<int>(m_w.cols()); }
    [[nodiscard]] int dims() const noexcept override { return static_cast<int>(m_w.rows()); }
    [[nodiscard]] Result<void> save(const std::filesystem::path& path) const override;
    /// Sets fitted filters (filters × channels), as read from a saved file.
    void setFilters(Eigen::MatrixXd filters);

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
    [[nodiscard]] Result<Eigen::VectorXf> extract(const SampleMatrix& window) const override;
    [[nodiscard]] int channels() const noexcept override {
        return static_cast<int>(m_reference.rows());
    }
    [[nodiscard]] int dims() const noexcept override {
        const auto n = static_cast<int>(m_reference.rows());
        return n * (n + 1) / 2;
    }
    [[nodiscard]] Result<void> save(const std::filesystem::path& path) const override;
    /// Sets the reference point (an SPD channels × channels matrix), as read from a file.
    void setReference(Eigen::MatrixXd reference);

private:
    Eigen::MatrixXd m_reference;
    Eigen::MatrixXd m_invSqrt;
};

/// Vectorised covariance (channels² values, row-major), the input of the "mdm" classifier.
class CovarianceExtractor final : public FeatureExtractor {
public:
    [[nodiscard]] std::string kind() const override { return "covariance"; }
    /// Nothing to learn but the channel count.
    [[nodiscard]] Result<void> fit(const WindowDataset& dataset,
                                   std::span<const std::size_t> indices) override;
    [[nodiscard]] Result<FeatureMatrix>
    transform(const WindowDataset& dataset, std::span<const std::size_t> indices) const override;
    [[nodiscard]] Result<Eigen::VectorXf> extract(const SampleMatrix& window) const override;
    [[nodiscard]] int channels() const noexcept override { return m_channels; }
    [[nodiscard]] int dims() const noexcept override { return m_channels * m_channels; }
    [[nodiscard]] Result<void> save(const std::filesystem::path& path) const override;
    void setChannels(int channels) noexcept { m_channels = channels; }

private:
    int m_channels = 0;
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
