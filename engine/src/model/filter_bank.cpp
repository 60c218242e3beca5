// SPDX-License-Identifier: GPL-3.0-or-later
#include "filter_bank.h"

#include <neurohand/engine/model/recentre.h>
#include <neurohand/engine/model/riemann.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

namespace neurohand::engine::model {

namespace {

constexpr int kMiBins = 8;

Result<int> windowLength(const WindowDataset& dataset, std::span<const std::size_t> indices) {
    if (indices.empty()) {
        return fail(ErrorCode::InvalidInput, "no windows to fit on");
    }
    const SampleMatrix& first = dataset.samples[indices[0]];
    for (const std::size_t i : indices) {
        if (dataset.samples[i].rows() != first.rows() ||
            dataset.samples[i].cols() != first.cols()) {
            return fail(ErrorCode::InvalidInput, "filter bank: window " + std::to_string(i) +
                                                     " differs in shape from the first");
        }
    }
    return static_cast<int>(first.cols());
}

/// Mutual information (nats) between a feature and a binary label, the feature cut into
/// kMiBins equal-frequency bins.
double mutualInformation(const std::vector<float>& values, const std::vector<int>& labels) {
    const std::size_t n = values.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&values](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    double joint[kMiBins][2] = {};
    for (std::size_t rank = 0; rank < n; ++rank) {
        const auto bin = std::min<std::size_t>(kMiBins - 1, rank * kMiBins / n);
        joint[bin][labels[order[rank]] == 1 ? 1 : 0] += 1.0;
    }
    double classes[2] = {0.0, 0.0};
    for (const auto& row : joint) {
        classes[0] += row[0];
        classes[1] += row[1];
    }
    double mi = 0.0;
    const auto total = static_cast<double>(n);
    for (const auto& row : joint) {
        const double bin = row[0] + row[1];
        for (int c = 0; c < 2; ++c) {
            if (row[c] > 0.0) {
                mi += row[c] / total * std::log(row[c] * total / (bin * classes[c]));
            }
        }
    }
    return mi;
}

Eigen::MatrixXd bandsMatrix(const FilterBank& bank) {
    Eigen::MatrixXd out(static_cast<Eigen::Index>(bank.bands().size()), 2);
    for (std::size_t b = 0; b < bank.bands().size(); ++b) {
        out(static_cast<Eigen::Index>(b), 0) = bank.bands()[b].first;
        out(static_cast<Eigen::Index>(b), 1) = bank.bands()[b].second;
    }
    return out;
}

/// kind, channels, the bank, then the named stacked matrix.
Result<void> saveBank(const std::filesystem::path& path, const std::string& kind, int channels,
                      const FilterBank& bank, const char* name, const Eigen::MatrixXd& body,
                      const std::vector<int>* keep) {
    if (channels == 0) {
        return fail(ErrorCode::InvalidInput, kind + ": cannot save before fit");
    }
    try {
        cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
        if (!fs.isOpened()) {
            return fail(ErrorCode::Io, path.string() + ": cannot open for writing");
        }
        fs << "kind" << kind << "channels" << channels << "rate_hz" << bank.rateHz() << "samples"
           << bank.samples() << "shrinkage" << bank.shrinkage() << "bands"
           << toMat(bandsMatrix(bank)) << name << toMat(body);
        if (keep != nullptr) {
            fs << "kept" << *keep;
        }
        fs.release();
    } catch (const cv::Exception& e) {
        return fail(ErrorCode::Io, path.string() + ": " + e.what());
    }
    return {};
}

Eigen::MatrixXd stacked(const std::vector<Eigen::MatrixXd>& parts) {
    Eigen::Index rows = 0;
    for (const auto& p : parts) {
        rows += p.rows();
    }
    Eigen::MatrixXd out(rows, parts.empty() ? 0 : parts.front().cols());
    Eigen::Index at = 0;
    for (const auto& p : parts) {
        out.middleRows(at, p.rows()) = p;
        at += p.rows();
    }
    return out;
}

template <class Extractor>
Result<FeatureMatrix> transformRows(const Extractor& extractor, const WindowDataset& dataset,
                                    std::span<const std::size_t> indices) {
    FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), extractor.dims());
    for (std::size_t r = 0; r < indices.size(); ++r) {
        auto row = extractor.extract(dataset.samples[indices[r]]);
        if (!row) {
            return std::unexpected(row.error());
        }
        out.row(static_cast<Eigen::Index>(r)) = row->transpose();
    }
    return out;
}

Result<void> checkShape(const std::string& kind, const FilterBank& bank, int channels,
                        const SampleMatrix& window) {
    if (channels == 0) {
        return fail(ErrorCode::InvalidInput, kind + " used before fit");
    }
    if (window.rows() != channels || window.cols() != bank.samples()) {
        return fail(ErrorCode::InvalidInput, kind + ": window is " + std::to_string(window.rows()) +
                                                 "x" + std::to_string(window.cols()) +
                                                 ", fitted on " + std::to_string(channels) + "x" +
                                                 std::to_string(bank.samples()));
    }
    return {};
}

} // namespace

std::vector<std::pair<double, double>> FilterBank::defaultBands() {
    std::vector<std::pair<double, double>> out;
    for (double low = 8.0; low < 32.0 - 1e-9; low += 4.0) {
        out.emplace_back(low, low + 4.0);
    }
    return out;
}

Result<FilterBank> FilterBank::create(std::vector<std::pair<double, double>> bands, double rateHz,
                                      int samples, double shrinkage) {
    if (!(rateHz > 0.0) || samples < 8 || bands.empty() || !(shrinkage >= 0.0) || shrinkage > 1.0) {
        return fail(ErrorCode::InvalidInput,
                    "filter bank: needs a rate > 0, >= 8 samples, bands and shrinkage in [0, 1]");
    }
    FilterBank bank;
    bank.m_rateHz = rateHz;
    bank.m_samples = samples;
    bank.m_shrinkage = shrinkage;
    const double resolution = rateHz / samples;
    std::vector<int> bins;
    for (const auto& [low, high] : bands) {
        const int first = static_cast<int>(std::ceil(low / resolution - 1e-9));
        const int end = static_cast<int>(std::ceil(high / resolution - 1e-9));
        if (!(low > 0.0 && high > low) || end <= first || end * 2 > samples) {
            return fail(ErrorCode::InvalidInput, "filter bank: band " + std::to_string(low) + "-" +
                                                     std::to_string(high) +
                                                     " Hz is empty or "
                                                     "reaches Nyquist at " +
                                                     std::to_string(resolution) + " Hz per bin");
        }
        bank.m_columns.emplace_back(static_cast<int>(bins.size()), end - first);
        for (int k = first; k < end; ++k) {
            bins.push_back(k);
        }
    }
    bank.m_bands = std::move(bands);
    bank.m_cos.resize(samples, static_cast<Eigen::Index>(bins.size()));
    bank.m_sin.resize(samples, static_cast<Eigen::Index>(bins.size()));
    for (int t = 0; t < samples; ++t) {
        const double taper = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * t / (samples - 1));
        for (std::size_t j = 0; j < bins.size(); ++j) {
            const double phase = 2.0 * std::numbers::pi * bins[j] * t / samples;
            bank.m_cos(t, static_cast<Eigen::Index>(j)) = taper * std::cos(phase);
            bank.m_sin(t, static_cast<Eigen::Index>(j)) = taper * std::sin(phase);
        }
    }
    return bank;
}

std::vector<Eigen::MatrixXd> FilterBank::covariances(const SampleMatrix& window) const {
    const Eigen::MatrixXd x = window.cast<double>();
    const Eigen::MatrixXd centred = x.colwise() - x.rowwise().mean();
    const Eigen::MatrixXd re = centred * m_cos;
    const Eigen::MatrixXd im = centred * m_sin;
    std::vector<Eigen::MatrixXd> out;
    out.reserve(m_columns.size());
    for (const auto& [first, count] : m_columns) {
        const auto a = re.middleCols(first, count);
        const auto b = im.middleCols(first, count);
        Eigen::MatrixXd c = (a * a.transpose() + b * b.transpose()) / m_samples;
        c = shrunk(c, m_shrinkage);
        c.diagonal().array() += 1e-12;
        out.push_back(std::move(c));
    }
    return out;
}

Result<void> FbcspExtractor::fit(const WindowDataset& dataset,
                                 std::span<const std::size_t> indices) {
    auto samples = windowLength(dataset, indices);
    if (!samples) {
        return std::unexpected(samples.error());
    }
    const Eigen::Index channels = dataset.samples[indices[0]].rows();
    if (m_pairs < 1 || 2 * m_pairs > channels || m_selected < 1) {
        return fail(ErrorCode::InvalidInput, "FBCSP: needs 1.." + std::to_string(channels / 2) +
                                                 " filter pairs and >= 1 selected feature");
    }
    auto bank = FilterBank::create(FilterBank::defaultBands(), m_rateHz, *samples, 0.1);
    if (!bank) {
        return std::unexpected(bank.error());
    }
    m_bank = std::move(*bank);
    const std::size_t bands = m_bank.bands().size();
    std::vector<Eigen::MatrixXd> mean0(bands, Eigen::MatrixXd::Zero(channels, channels));
    std::vector<Eigen::MatrixXd> mean1 = mean0;
    std::size_t n0 = 0;
    std::size_t n1 = 0;
    for (const std::size_t i : indices) {
        const auto covs = m_bank.covariances(dataset.samples[i]);
        auto& target = dataset.labels[i] == 1 ? mean1 : mean0;
        for (std::size_t b = 0; b < bands; ++b) {
            target[b] += covs[b] / std::max(covs[b].trace(), 1e-20);
        }
        (dataset.labels[i] == 1 ? n1 : n0) += 1;
    }
    if (n0 == 0 || n1 == 0) {
        return fail(ErrorCode::InvalidInput, "FBCSP needs windows of both classes");
    }
    m_filters.clear();
    const int perBand = 2 * m_pairs;
    for (std::size_t b = 0; b < bands; ++b) {
        const Eigen::MatrixXd c1 = mean1[b] / static_cast<double>(n1);
        Eigen::MatrixXd sum = mean0[b] / static_cast<double>(n0) + c1;
        sum.diagonal().array() += 1e-9 * sum.trace();
        const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(c1, sum);
        const Eigen::MatrixXd& v = eig.eigenvectors();
        Eigen::MatrixXd w(perBand, channels);
        for (int k = 0; k < perBand; ++k) {
            const Eigen::Index column = k < m_pairs ? k : v.cols() - (perBand - k);
            w.row(k) = v.col(column).transpose();
        }
        m_filters.push_back(std::move(w));
    }
    // Rank every log-variance by mutual information with the class.
    m_keep.resize(bands * static_cast<std::size_t>(perBand));
    std::iota(m_keep.begin(), m_keep.end(), 0);
    std::vector<std::vector<float>> columns(m_keep.size());
    std::vector<int> labels;
    for (const std::size_t i : indices) {
        const Eigen::VectorXf f = allFeatures(dataset.samples[i]);
        for (std::size_t k = 0; k < columns.size(); ++k) {
            columns[k].push_back(f(static_cast<Eigen::Index>(k)));
        }
        labels.push_back(dataset.labels[i]);
    }
    std::vector<double> mi(columns.size());
    for (std::size_t k = 0; k < columns.size(); ++k) {
        mi[k] = mutualInformation(columns[k], labels);
    }
    std::vector<int> ranked(columns.size());
    std::iota(ranked.begin(), ranked.end(), 0);
    std::stable_sort(ranked.begin(), ranked.end(), [&mi](int a, int b) {
        return mi[static_cast<std::size_t>(a)] > mi[static_cast<std::size_t>(b)];
    });
    std::vector<int> keep;
    for (int r = 0; r < std::min<int>(m_selected, static_cast<int>(ranked.size())); ++r) {
        const int k = ranked[static_cast<std::size_t>(r)];
        const int band = k / perBand;
        const int partner = band * perBand + (perBand - 1 - k % perBand);
        for (const int f : {k, partner}) {
            if (std::find(keep.begin(), keep.end(), f) == keep.end()) {
                keep.push_back(f);
            }
        }
    }
    std::sort(keep.begin(), keep.end());
    m_keep = std::move(keep);
    return {};
}

Eigen::VectorXf FbcspExtractor::allFeatures(const SampleMatrix& window) const {
    const auto covs = m_bank.covariances(window);
    const auto perBand = static_cast<Eigen::Index>(2 * m_pairs);
    Eigen::VectorXf out(static_cast<Eigen::Index>(covs.size()) * perBand);
    for (std::size_t b = 0; b < covs.size(); ++b) {
        const Eigen::MatrixXd& w = m_filters[b];
        const Eigen::VectorXd variances = (w * covs[b] * w.transpose()).diagonal();
        for (Eigen::Index k = 0; k < perBand; ++k) {
            out(static_cast<Eigen::Index>(b) * perBand + k) =
                static_cast<float>(std::log(std::max(variances(k), 1e-20)));
        }
    }
    return out;
}

Result<Eigen::VectorXf> FbcspExtractor::extract(const SampleMatrix& window) const {
    if (auto ok = checkShape(kind(), m_bank, channels(), window); !ok) {
        return std::unexpected(ok.error());
    }
    const Eigen::VectorXf all = allFeatures(window);
    Eigen::VectorXf out(static_cast<Eigen::Index>(m_keep.size()));
    for (std::size_t k = 0; k < m_keep.size(); ++k) {
        out(static_cast<Eigen::Index>(k)) = all(m_keep[k]);
    }
    return out;
}

Result<FeatureMatrix> FbcspExtractor::transform(const WindowDataset& dataset,
                                                std::span<const std::size_t> indices) const {
    return transformRows(*this, dataset, indices);
}

Result<void> FbcspExtractor::save(const std::filesystem::path& path) const {
    return saveBank(path, kind(), channels(), m_bank, "filters", stacked(m_filters), &m_keep);
}

void FbcspExtractor::setState(FilterBank bank, std::vector<Eigen::MatrixXd> filters,
                              std::vector<int> keep) {
    m_bank = std::move(bank);
    m_rateHz = m_bank.rateHz();
    m_pairs = filters.empty() ? m_pairs : static_cast<int>(filters.front().rows() / 2);
    m_filters = std::move(filters);
    m_keep = std::move(keep);
}

Result<void> FbTangentSpaceExtractor::fit(const WindowDataset& dataset,
                                          std::span<const std::size_t> indices) {
    auto samples = windowLength(dataset, indices);
    if (!samples) {
        return std::unexpected(samples.error());
    }
    auto bank = FilterBank::create(FilterBank::defaultBands(), m_rateHz, *samples, 0.1);
    if (!bank) {
        return std::unexpected(bank.error());
    }
    m_bank = std::move(*bank);
    std::vector<std::vector<Eigen::MatrixXd>> perBand(m_bank.bands().size());
    for (const std::size_t i : indices) {
        auto covs = m_bank.covariances(dataset.samples[i]);
        for (std::size_t b = 0; b < covs.size(); ++b) {
            perBand[b].push_back(std::move(covs[b]));
        }
    }
    m_references.clear();
    m_invSqrt.clear();
    for (const auto& covs : perBand) {
        m_references.push_back(riemannMean(covs, 20, 1e-7));
        m_invSqrt.push_back(spdInvSqrt(m_references.back()));
    }
    return {};
}

Result<Eigen::VectorXf> FbTangentSpaceExtractor::extract(const SampleMatrix& window) const {
    if (auto ok = checkShape(kind(), m_bank, channels(), window); !ok) {
        return std::unexpected(ok.error());
    }
    const auto covs = m_bank.covariances(window);
    const int n = channels();
    const Eigen::Index per = n * (n + 1) / 2;
    Eigen::VectorXf out(static_cast<Eigen::Index>(covs.size()) * per);
    for (std::size_t b = 0; b < covs.size(); ++b) {
        out.segment(static_cast<Eigen::Index>(b) * per, per) =
            tangentVector(covs[b], m_invSqrt[b]).cast<float>();
    }
    return out;
}

Result<FeatureMatrix>
FbTangentSpaceExtractor::transform(const WindowDataset& dataset,
                                   std::span<const std::size_t> indices) const {
    return transformRows(*this, dataset, indices);
}

Result<void> FbTangentSpaceExtractor::save(const std::filesystem::path& path) const {
    return saveBank(path, kind(), channels(), m_bank, "references", stacked(m_references), nullptr);
}

void FbTangentSpaceExtractor::setState(FilterBank bank, std::vector<Eigen::MatrixXd> references) {
    m_bank = std::move(bank);
    m_rateHz = m_bank.rateHz();
    m_references = std::move(references);
    m_invSqrt.clear();
    for (const auto& r : m_references) {
        m_invSqrt.push_back(spdInvSqrt(r));
    }
}

cv::Mat toMat(const Eigen::MatrixXd& m) {
    cv::Mat out;
    cv::eigen2cv(m, out);
    return out;
}

Eigen::MatrixXd fromMat(const cv::Mat& m) {
    Eigen::MatrixXd out;
    cv::cv2eigen(m, out); // converts any depth to double
    return out;
}

Result<std::unique_ptr<FeatureExtractor>> loadFilterBankExtractor(const cv::FileStorage& fs,
                                                                  const std::string& kind,
                                                                  int channels,
                                                                  const std::string& name) {
    double rate = 0.0;
    int samples = 0;
    double shrinkage = -1.0;
    cv::Mat bandsMat;
    fs["rate_hz"] >> rate;
    fs["samples"] >> samples;
    fs["shrinkage"] >> shrinkage;
    fs["bands"] >> bandsMat;
    if (bandsMat.empty() || bandsMat.cols != 2) {
        return fail(ErrorCode::ModelInvalid, name + ": 'bands' missing or not bands × 2");
    }
    const Eigen::MatrixXd b = fromMat(bandsMat);
    std::vector<std::pair<double, double>> bands;
    for (Eigen::Index r = 0; r < b.rows(); ++r) {
        bands.emplace_back(b(r, 0), b(r, 1));
    }
    auto bank = FilterBank::create(bands, rate, samples, shrinkage);
    if (!bank) {
        return fail(ErrorCode::ModelInvalid, name + ": " + bank.error().detail);
    }
    const auto nb = static_cast<Eigen::Index>(bands.size());
    cv::Mat bodyMat;
    fs[kind == "fbcsp" ? "filters" : "references"] >> bodyMat;
    if (bodyMat.empty() || bodyMat.cols != channels || bodyMat.rows % nb != 0) {
        return fail(ErrorCode::ModelInvalid,
                    name + ": filter-bank matrices missing or not (bands · rows) × channels");
    }
    const Eigen::MatrixXd body = fromMat(bodyMat);
    if (!body.allFinite()) {
        return fail(ErrorCode::ModelInvalid, name + ": filter-bank matrices not finite");
    }
    const Eigen::Index per = body.rows() / nb;
    std::vector<Eigen::MatrixXd> parts;
    for (Eigen::Index k = 0; k < nb; ++k) {
        parts.emplace_back(body.middleRows(k * per, per));
    }
    if (kind == "fbcsp") {
        std::vector<int> keep;
        fs["kept"] >> keep;
        const auto all = static_cast<int>(body.rows());
        if (keep.empty() || per % 2 != 0 ||
            std::any_of(keep.begin(), keep.end(), [all](int k) { return k < 0 || k >= all; })) {
            return fail(ErrorCode::ModelInvalid, name + ": 'kept' missing or out of range");
        }
        auto out = std::make_unique<FbcspExtractor>();
        out->setState(std::move(*bank), std::move(parts), std::move(keep));
        return std::unique_ptr<FeatureExtractor>(std::move(out));
    }
    for (const auto& r : parts) {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(r);
        if (per != channels || (r - r.transpose()).cwiseAbs().maxCoeff() > 1e-9 ||
            eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0.0)) {
            return fail(ErrorCode::ModelInvalid,
                        name + ": a band reference is not symmetric positive-definite");
        }
    }
    auto out = std::make_unique<FbTangentSpaceExtractor>();
    out->setState(std::move(*bank), std::move(parts));
    return std::unique_ptr<FeatureExtractor>(std::move(out));
}

} // namespace neurohand::engine::model
