// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/classifiers/classifier_base.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/eigen.hpp>

namespace neurohand::engine::model::detail {

double logistic(double z) noexcept {
    // Written so that neither branch overflows for large |z|.
    if (z >= 0.0) {
        return 1.0 / (1.0 + std::exp(-z));
    }
    const double e = std::exp(z);
    return e / (1.0 + e);
}

Result<void> BaseClassifier::fit(const FeatureMatrix& features, std::span<const int> labels) {
    if (features.rows() == 0 || features.cols() == 0) {
        return fail(ErrorCode::InvalidInput, "no training features");
    }
    if (static_cast<std::size_t>(features.rows()) != labels.size()) {
        return fail(ErrorCode::InvalidInput, "feature rows (" + std::to_string(features.rows()) +
                                                 ") and labels (" + std::to_string(labels.size()) +
                                                 ") differ");
    }
    const bool hasZero = std::find(labels.begin(), labels.end(), 0) != labels.end();
    const bool hasOne = std::find(labels.begin(), labels.end(), 1) != labels.end();
    if (!hasZero || !hasOne ||
        std::any_of(labels.begin(), labels.end(), [](int l) { return l != 0 && l != 1; })) {
        return fail(ErrorCode::InvalidInput, "training needs labels 0 and 1, and only those");
    }
    if (!features.allFinite()) {
        return fail(ErrorCode::InvalidInput, "training features contain NaN or infinity");
    }
    return train(features, labels);
}

cv::Mat toMat(const Eigen::MatrixXd& m) {
    cv::Mat out;
    cv::eigen2cv(m, out);
    return out;
}

Eigen::MatrixXd fromMat(const cv::Mat& m) {
    Eigen::MatrixXd out;
    cv::cv2eigen(m, out);
    return out;
}

void Scaler::fit(const FeatureMatrix& x) {
    const Eigen::MatrixXd d = x.cast<double>();
    mean = d.colwise().mean();
    const Eigen::MatrixXd centred = d.rowwise() - mean;
    scale = (centred.array().square().colwise().sum() /
             std::max<double>(1.0, static_cast<double>(d.rows())))
                .sqrt();
    for (Eigen::Index i = 0; i < scale.size(); ++i) {
        if (!(scale(i) > 1e-12)) {
            scale(i) = 1.0;
        }
    }
}

Eigen::RowVectorXd Scaler::apply(std::span<const float> x) const {
    Eigen::RowVectorXd out(static_cast<Eigen::Index>(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        out(k) = (static_cast<double>(x[i]) - mean(k)) / scale(k);
    }
    return out;
}

void Scaler::write(cv::FileStorage& fs) const {
    fs << "scaler_mean" << toMat(mean);
    fs << "scaler_scale" << toMat(scale);
}

bool withinFloatRange(double value) noexcept {
    return std::isfinite(value) &&
           std::abs(value) <= static_cast<double>(std::numeric_limits<float>::max());
}

bool withinFloatRange(const Eigen::MatrixXd& values) noexcept {
    return values.allFinite() &&
           (values.size() == 0 || withinFloatRange(values.cwiseAbs().maxCoeff()));
}

std::string Scaler::read(const cv::FileStorage& fs, int dims) {
    cv::Mat m;
    cv::Mat s;
    fs["scaler_mean"] >> m;
    fs["scaler_scale"] >> s;
    const std::string size = " missing or not " + std::to_string(dims) + " values";
    if (m.empty() || m.cols != dims) {
        return "field 'scaler_mean'" + size;
    }
    if (s.empty() || s.cols != dims) {
        return "field 'scaler_scale'" + size;
    }
    mean = fromMat(m);
    scale = fromMat(s);
    if (!withinFloatRange(mean)) {
        return "field 'scaler_mean' holds a value that is not a number a float holds";
    }
    // A scale of 0 or a non-finite entry would turn every feature into inf or NaN; fit() floors
    // every scale above 1e-12.
    if (!withinFloatRange(scale) || !(scale.array() > 1e-12).all()) {
        return "field 'scaler_scale' holds a value at or below 1e-12 or beyond a float";
    }
    return {};
}

Result<void> BaseClassifier::save(const std::filesystem::path& path) const {
    if (m_dims == 0) {
        return fail(ErrorCode::InvalidInput, m_kind + ": cannot save an untrained model");
    }
    try {
        cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
        if (!fs.isOpened()) {
            return fail(ErrorCode::Io, path.string() + ": cannot open for writing");
        }
        fs << "kind" << m_kind;
        fs << "dims" << m_dims;
        fs << "params"
           << "{";
        for (const auto& [name, value] : m_params) {
            fs << name << value;
        }
        fs << "}";
        writeBody(fs);
        fs.release();
    } catch (const cv::Exception& e) {
        return fail(ErrorCode::Io, path.string() + ": " + e.what());
    }
    return {};
}

} // namespace neurohand::engine::model::detail
