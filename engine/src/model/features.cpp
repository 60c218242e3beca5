// SPDX-License-Identifier: GPL-3.0-or-later
#include "filter_bank.h"

#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/riemann.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <vector>

namespace neurohand::engine::model {

namespace {

Result<Eigen::Index> commonChannels(const WindowDataset& dataset,
                                    std::span<const std::size_t> indices) {
    if (indices.empty()) {
        return fail(ErrorCode::InvalidInput, "no windows to fit on");
    }
    const Eigen::Index channels = dataset.samples[indices[0]].rows();
    for (const std::size_t i : indices) {
        if (dataset.samples[i].rows() != channels || dataset.samples[i].cols() < 2) {
            return fail(ErrorCode::InvalidInput,
                        "window " + std::to_string(i) + " of " + dataset.files[i] + " has " +
                            std::to_string(dataset.samples[i].rows()) + " channels, expected " +
                            std::to_string(channels));
        }
    }
    return channels;
}

Result<void> checkWindow(const std::string& kind, int channels, const SampleMatrix& window) {
    if (channels == 0) {
        return fail(ErrorCode::InvalidInput, kind + " used before fit");
    }
    if (window.rows() != channels || window.cols() < 2) {
        return fail(ErrorCode::InvalidInput,
                    kind + ": window has " + std::to_string(window.rows()) +
                        " channels, trained on " + std::to_string(channels));
    }
    return {};
}

// kind, channels, then `body` (one matrix) — the layout of every saved extractor.
Result<void> saveState(const std::filesystem::path& path, const std::string& kind, int channels,
                       const char* name, const Eigen::MatrixXd* body) {
    if (channels == 0) {
        return fail(ErrorCode::InvalidInput, kind + ": cannot save before fit");
    }
    try {
        cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
        if (!fs.isOpened()) {
            return fail(ErrorCode::Io, path.string() + ": cannot open for writing");
        }
        fs << "kind" << kind;
        fs << "channels" << channels;
        if (body != nullptr) {
            fs << name << toMat(*body);
        }
        fs.release();
    } catch (const cv::Exception& e) {
        return fail(ErrorCode::Io, path.string() + ": " + e.what());
    }
    return {};
}

} // namespace

Result<Eigen::VectorXf> FeatureExtractor::extract(const SampleMatrix& window) const {
    WindowDataset one;
    one.add(window, 0, 0, std::string(), 0.0);
    const std::size_t index = 0;
    auto rows = transform(one, std::span<const std::size_t>(&index, 1));
    if (!rows) {
        return std::unexpected(rows.error());
    }
    return Eigen::VectorXf(rows->row(0).transpose());
}

Result<void> FeatureExtractor::save(const std::filesystem::path&) const {
    return fail(ErrorCode::InvalidInput, kind() + ": has no saved form");
}

std::vector<std::string> featureKinds() {
    return {"csp", "tangent-space", "covariance", "fbcsp", "fb-tangent-space"};
}

Result<std::unique_ptr<FeatureExtractor>> makeFeatureExtractor(std::string_view kind) {
    if (kind == "csp") {
        return std::unique_ptr<FeatureExtractor>(std::make_unique<CspExtractor>(6));
    }
    if (kind == "tangent-space") {
        return std::unique_ptr<FeatureExtractor>(std::make_unique<TangentSpaceExtractor>());
    }
    if (kind == "covariance") {
        return std::unique_ptr<FeatureExtractor>(std::make_unique<CovarianceExtractor>());
    }
    if (kind == "fbcsp") {
        return std::unique_ptr<FeatureExtractor>(std::make_unique<FbcspExtractor>());
    }
    if (kind == "fb-tangent-space") {
        return std::unique_ptr<FeatureExtractor>(std::make_unique<FbTangentSpaceExtractor>());
    }
    return fail(ErrorCode::InvalidInput,
                "unknown feature kind '" + std::string(kind) +
                    "' (expected csp, tangent-space, covariance, fbcsp or fb-tangent-space)");
}

Result<std::unique_ptr<FeatureExtractor>> loadFeatureExtractor(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        return fail(ErrorCode::ModelInvalid, name + ": feature file missing");
    }
    try {
        cv::FileStorage fs(name, cv::FileStorage::READ);
        if (!fs.isOpened()) {
            return fail(ErrorCode::ModelInvalid, name + ": feature file unreadable");
        }
        std::string kind;
        int channels = 0;
        fs["kind"] >> kind;
        fs["channels"] >> channels;
        if (channels < 2 || channels > 512) {
            return fail(ErrorCode::ModelInvalid,
                        name + ": field 'channels' missing or outside 2..512");
        }
        if (kind == "covariance") {
            auto out = std::make_unique<CovarianceExtractor>();
            out->setChannels(channels);
            return std::unique_ptr<FeatureExtractor>(std::move(out));
        }
        if (kind == "csp") {
            cv::Mat w;
            fs["filters"] >> w;
            if (w.empty() || w.cols != channels || w.rows < 2 || w.rows > channels) {
                return fail(ErrorCode::ModelInvalid,
                            name + ": 'filters' missing or not filters × channels");
            }
            Eigen::MatrixXd filters = fromMat(w);
            if (!filters.allFinite()) {
                return fail(ErrorCode::ModelInvalid, name + ": 'filters' not finite");
            }
            auto out = std::make_unique<CspExtractor>(static_cast<int>(filters.rows()));
            out->setFilters(std::move(filters));
            return std::unique_ptr<FeatureExtractor>(std::move(out));
        }
        if (kind == "tangent-space") {
            cv::Mat r;
            fs["reference"] >> r;
            if (r.empty() || r.rows != channels || r.cols != channels) {
                return fail(ErrorCode::ModelInvalid,
                            name + ": 'reference' missing or not channels × channels");
            }
            Eigen::MatrixXd reference = fromMat(r);
            if (!spdEigenvalues(reference)) {
                return fail(ErrorCode::ModelInvalid,
                            name + ": 'reference' is not symmetric positive-definite");
            }
            auto out = std::make_unique<TangentSpaceExtractor>();
            out->setReference(std::move(reference));
            return std::unique_ptr<FeatureExtractor>(std::move(out));
        }
        if (kind == "fbcsp" || kind == "fb-tangent-space") {
            return loadFilterBankExtractor(fs, kind, channels, name);
        }
        return fail(ErrorCode::ModelInvalid, name + ": unknown feature kind '" + kind + "'");
    } catch (const cv::Exception& e) {
        return fail(ErrorCode::ModelInvalid, name + ": corrupt feature file (" + e.msg + ")");
    }
}

Result<void> CspExtractor::fit(const WindowDataset& dataset, std::span<const std::size_t> indices) {
    auto channels = commonChannels(dataset, indices);
    if (!channels) {
        return std::unexpected(channels.error());
    }
    if (m_filters < 2 || m_filters > *channels) {
        return fail(ErrorCode::InvalidInput, "CSP needs between 2 and " +
                                                 std::to_string(*channels) + " filters, got " +
                                                 std::to_string(m_filters));
    }
    Eigen::MatrixXd c0 = Eigen::MatrixXd::Zero(*channels, *channels);
    Eigen::MatrixXd c1 = c0;
    std::size_t n0 = 0;
    std::size_t n1 = 0;
    for (const std::size_t i : indices) {
        Eigen::MatrixXd c = windowCovariance(dataset.samples[i], 0.0);
        c /= std::max(c.trace(), 1e-12);
        if (dataset.labels[i] == 1) {
            c1 += c;
            ++n1;
        } else {
            c0 += c;
            ++n0;
        }
    }
    if (n0 == 0 || n1 == 0) {
        return fail(ErrorCode::InvalidInput, "CSP needs windows of both classes");
    }
    c0 /= static_cast<double>(n0);
    c1 /= static_cast<double>(n1);
    Eigen::MatrixXd sum = c0 + c1;
    sum.diagonal().array() += 1e-9 * sum.trace();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(c1, sum);
    // Eigenvalues ascending: the first filters maximise rest variance, the last movement variance.
    const Eigen::MatrixXd& v = eig.eigenvectors();
    m_w.resize(m_filters, *channels);
    const int half = m_filters / 2;
    for (int k = 0; k < m_filters; ++k) {
        const Eigen::Index column = k < half ? k : v.cols() - (m_filters - k);
        m_w.row(k) = v.col(column).transpose();
    }
    return {};
}

Eigen::VectorXf CspExtractor::features(const SampleMatrix& window) const {
    const Eigen::MatrixXd x = window.cast<double>();
    const Eigen::MatrixXd centred = x.colwise() - x.rowwise().mean();
    const Eigen::MatrixXd filtered = m_w * centred;
    Eigen::VectorXf out(m_w.rows());
    for (Eigen::Index k = 0; k < m_w.rows(); ++k) {
        const double variance = filtered.row(k).squaredNorm() / static_cast<double>(x.cols());
        out(k) = static_cast<float>(std::log(std::max(variance, 1e-20)));
    }
    return out;
}

Result<Eigen::VectorXf> CspExtractor::extract(const SampleMatrix& window) const {
    if (auto ok = checkWindow(kind(), channels(), window); !ok) {
        return std::unexpected(ok.error());
    }
    return features(window);
}

Result<void> CspExtractor::save(const std::filesystem::path& path) const {
    return saveState(path, kind(), channels(), "filters", &m_w);
}

void CspExtractor::setFilters(Eigen::MatrixXd filters) {
    m_filters = static_cast<int>(filters.rows());
    m_w = std::move(filters);
}

Result<FeatureMatrix> CspExtractor::transform(const WindowDataset& dataset,
                                              std::span<const std::size_t> indices) const {
    if (m_w.size() == 0) {
        return fail(ErrorCode::InvalidInput, "CSP used before fit");
    }
    FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), m_w.rows());
    for (std::size_t r = 0; r < indices.size(); ++r) {
        if (dataset.samples[indices[r]].rows() != m_w.cols()) {
            return fail(ErrorCode::InvalidInput, "CSP: window channel count differs from training");
        }
        out.row(static_cast<Eigen::Index>(r)) = features(dataset.samples[indices[r]]).transpose();
    }
    return out;
}

Result<void> TangentSpaceExtractor::fit(const WindowDataset& dataset,
                                        std::span<const std::size_t> indices) {
    auto channels = commonChannels(dataset, indices);
    if (!channels) {
        return std::unexpected(channels.error());
    }
    std::vector<Eigen::MatrixXd> covs;
    covs.reserve(indices.size());
    for (const std::size_t i : indices) {
        covs.push_back(windowCovariance(dataset.samples[i]));
    }
    m_reference = riemannMean(covs);
    m_invSqrt = spdInvSqrt(m_reference);
    return {};
}

Result<Eigen::VectorXf> TangentSpaceExtractor::extract(const SampleMatrix& window) const {
    if (auto ok = checkWindow(kind(), channels(), window); !ok) {
        return std::unexpected(ok.error());
    }
    return Eigen::VectorXf(tangentVector(windowCovariance(window), m_invSqrt).cast<float>());
}

Result<void> TangentSpaceExtractor::save(const std::filesystem::path& path) const {
    return saveState(path, kind(), channels(), "reference", &m_reference);
}

void TangentSpaceExtractor::setReference(Eigen::MatrixXd reference) {
    m_reference = std::move(reference);
    m_invSqrt = spdInvSqrt(m_reference);
}

Result<FeatureMatrix> TangentSpaceExtractor::transform(const WindowDataset& dataset,
                                                       std::span<const std::size_t> indices) const {
    if (m_reference.size() == 0) {
        return fail(ErrorCode::InvalidInput, "tangent space used before fit");
    }
    const Eigen::Index n = m_reference.rows();
    FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), n * (n + 1) / 2);
    for (std::size_t r = 0; r < indices.size(); ++r) {
        if (dataset.samples[indices[r]].rows() != n) {
            return fail(ErrorCode::InvalidInput,
                        "tangent space: window channel count differs from training");
        }
        out.row(static_cast<Eigen::Index>(r)) =
            tangentVector(windowCovariance(dataset.samples[indices[r]]), m_invSqrt)
                .cast<float>()
                .transpose();
    }
    return out;
}

Result<void> CovarianceExtractor::fit(const WindowDataset& dataset,
                                      std::span<const std::size_t> indices) {
    auto channels = commonChannels(dataset, indices);
    if (!channels) {
        return std::unexpected(channels.error());
    }
    m_channels = static_cast<int>(*channels);
    return {};
}

Result<Eigen::VectorXf> CovarianceExtractor::extract(const SampleMatrix& window) const {
    if (auto ok = checkWindow(kind(), m_channels, window); !ok) {
        return std::unexpected(ok.error());
    }
    const Eigen::MatrixXd c = windowCovariance(window);
    Eigen::VectorXf out(c.size());
    for (Eigen::Index i = 0; i < c.rows(); ++i) {
        for (Eigen::Index j = 0; j < c.cols(); ++j) {
            out(i * c.cols() + j) = static_cast<float>(c(i, j));
        }
    }
    return out;
}

Result<void> CovarianceExtractor::save(const std::filesystem::path& path) const {
    return saveState(path, kind(), m_channels, "", nullptr);
}

Result<FeatureMatrix> CovarianceExtractor::transform(const WindowDataset& dataset,
                                                     std::span<const std::size_t> indices) const {
    if (indices.empty()) {
        return FeatureMatrix(0, 0);
    }
    const Eigen::Index n = dataset.samples[indices[0]].rows();
    FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), n * n);
    for (std::size_t r = 0; r < indices.size(); ++r) {
        if (dataset.samples[indices[r]].rows() != n) {
            return fail(ErrorCode::InvalidInput, "covariance: windows differ in channel count");
        }
        const Eigen::MatrixXd c = windowCovariance(dataset.samples[indices[r]]);
        for (Eigen::Index i = 0; i < n; ++i) {
            for (Eigen::Index j = 0; j < n; ++j) {
                out(static_cast<Eigen::Index>(r), i * n + j) = static_cast<float>(c(i, j));
            }
        }
    }
    return out;
}

Result<FeatureMatrix> EncoderExtractor::transform(const WindowDataset& dataset,
                                                  std::span<const std::size_t> indices) const {
    std::vector<SampleMatrix> windows;
    windows.reserve(indices.size());
    for (const std::size_t i : indices) {
        windows.push_back(dataset.samples[i]);
    }
    return m_encoder->encodeAll(windows);
}

FeatureMatrix flattenWindows(const WindowDataset& dataset, std::span<const std::size_t> indices) {
    if (indices.empty()) {
        return FeatureMatrix(0, 0);
    }
    const Eigen::Index size = dataset.samples[indices[0]].size();
    FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), size);
    for (std::size_t r = 0; r < indices.size(); ++r) {
        const SampleMatrix& w = dataset.samples[indices[r]];
        out.row(static_cast<Eigen::Index>(r)) =
            Eigen::Map<const Eigen::RowVectorXf>(w.data(), std::min(size, w.size()));
    }
    return out;
}

} // namespace neurohand::engine::model
