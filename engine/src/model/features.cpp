// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/riemann.h>

#include <Eigen/Eigenvalues>
#include <cmath>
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

} // namespace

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
