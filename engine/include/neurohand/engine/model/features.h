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
#include <utility>
#include <vector>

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
/// "tangent-space", "covariance" (MDM's input), "fbcsp", "fb-tangent-space".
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

/// Band-limited spatial covariances of one window for a filter bank, computed in the frequency
/// domain: the window's channels are centred, Hann-tapered and transformed (a DFT restricted to
/// the bins of the bands, as one Eigen matrix product), and band b's covariance is the real part
/// of the sum over its bins [low, high) Hz of X(f) X(f)^H — the covariance of the window
/// band-passed by an ideal filter — shrunk towards trace/C · I. Window-local, so the online
/// decoder and the offline tools compute exactly the same values.
class FilterBank {
public:
    /// 4-Hz bands from 8 to 32 Hz: 8–12, 12–16, …, 28–32.
    [[nodiscard]] static std::vector<std::pair<double, double>> defaultBands();

    FilterBank() = default;
    /// InvalidInput when a band is empty at this resolution (rate / samples Hz per bin) or
    /// reaches the Nyquist frequency.
    [[nodiscard]] static Result<FilterBank> create(std::vector<std::pair<double, double>> bands,
                                                   double rateHz, int samples, double shrinkage);

    [[nodiscard]] const std::vector<std::pair<double, double>>& bands() const noexcept {
        return m_bands;
    }
    [[nodiscard]] double rateHz() const noexcept { return m_rateHz; }
    [[nodiscard]] int samples() const noexcept { return m_samples; }
    [[nodiscard]] double shrinkage() const noexcept { return m_shrinkage; }
    /// One channels × channels SPD matrix per band (window must have samples() columns).
    [[nodiscard]] std::vector<Eigen::MatrixXd> covariances(const SampleMatrix& window) const;

private:
    std::vector<std::pair<double, double>> m_bands;
    std::vector<std::pair<int, int>> m_columns; ///< per band: first column, count in m_cos
    double m_rateHz = 250.0;
    int m_samples = 250;
    double m_shrinkage = 0.1;
    Eigen::MatrixXd m_cos; ///< samples × bins, taper included
    Eigen::MatrixXd m_sin;
};

/// Filter-bank CSP (Ang et al. 2008): per band of a FilterBank, `pairs` CSP filter pairs on
/// trace-normalised class-mean covariances (the band covariances are already shrunk); the
/// log-variances of all bands ranked by mutual information with the class on the training
/// windows (8 equal-frequency bins), the best `selected` kept together with their CSP partners
/// (the filter at the other end of the same band's spectrum). Output: the kept log-variances,
/// in (band, filter) order.
class FbcspExtractor final : public FeatureExtractor {
public:
    explicit FbcspExtractor(int pairs = 2, int selected = 4, double rateHz = 250.0)
        : m_pairs(pairs)
        , m_selected(selected)
        , m_rateHz(rateHz) {}
    [[nodiscard]] std::string kind() const override { return "fbcsp"; }
    [[nodiscard]] Result<void> fit(const WindowDataset& dataset,
                                   std::span<const std::size_t> indices) override;
    [[nodiscard]] Result<FeatureMatrix>
    transform(const WindowDataset& dataset, std::span<const std::size_t> indices) const override;
    [[nodiscard]] Result<Eigen::VectorXf> extract(const SampleMatrix& window) const override;
    [[nodiscard]] int channels() const noexcept override {
        return static_cast<int>(m_filters.empty() ? 0 : m_filters.front().cols());
    }
    [[nodiscard]] int dims() const noexcept override { return static_cast<int>(m_keep.size()); }
    [[nodiscard]] Result<void> save(const std::filesystem::path& path) const override;
    /// Indices (band · 2·pairs + filter) of the kept log-variances.
    [[nodiscard]] const std::vector<int>& kept() const noexcept { return m_keep; }
    /// Sets the fitted state, as read from a saved file.
    void setState(FilterBank bank, std::vector<Eigen::MatrixXd> filters, std::vector<int> keep);

private:
    [[nodiscard]] Eigen::VectorXf allFeatures(const SampleMatrix& window) const;
    int m_pairs;
    int m_selected;
    double m_rateHz;
    FilterBank m_bank;
    std::vector<Eigen::MatrixXd> m_filters; ///< per band: 2·pairs × channels
    std::vector<int> m_keep;
};

/// Filter-bank tangent space: per band of a FilterBank, the band covariance mapped to the
/// tangent space at the Riemannian mean of that band's training covariances; the bands'
/// vectors concatenated (bands · C(C+1)/2 values).
class FbTangentSpaceExtractor final : public FeatureExtractor {
public:
    explicit FbTangentSpaceExtractor(double rateHz = 250.0)
        : m_rateHz(rateHz) {}
    [[nodiscard]] std::string kind() const override { return "fb-tangent-space"; }
    [[nodiscard]] Result<void> fit(const WindowDataset& dataset,
                                   std::span<const std::size_t> indices) override;
    [[nodiscard]] Result<FeatureMatrix>
    transform(const WindowDataset& dataset, std::span<const std::size_t> indices) const override;
    [[nodiscard]] Result<Eigen::VectorXf> extract(const SampleMatrix& window) const override;
    [[nodiscard]] int channels() const noexcept override {
        return static_cast<int>(m_references.empty() ? 0 : m_references.front().rows());
    }
    [[nodiscard]] int dims() const noexcept override {
        const int n = channels();
        return static_cast<int>(m_references.size()) * n * (n + 1) / 2;
    }
    [[nodiscard]] Result<void> save(const std::filesystem::path& path) const override;
    void setState(FilterBank bank, std::vector<Eigen::MatrixXd> references);

private:
    double m_rateHz;
    FilterBank m_bank;
    std::vector<Eigen::MatrixXd> m_references;
    std::vector<Eigen::MatrixXd> m_invSqrt;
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
