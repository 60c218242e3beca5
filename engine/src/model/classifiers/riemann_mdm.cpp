// SPDX-License-Identifier: GPL-3.0-or-later
// mdm: minimum distance to the Riemannian class means of covariance matrices.
#include "model/classifiers/classifier_base.h"

#include <neurohand/engine/model/riemann.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace neurohand::engine::model::detail {
namespace {

/// Largest condition number of a class mean that a fit can write.
constexpr double kMaxCondition = 1e8;

class MinimumDistanceToMean final : public BaseClassifier {
public:
    using BaseClassifier::BaseClassifier;

    [[nodiscard]] int predict(std::span<const float> features) const override {
        const auto [d0, d1] = distances(features);
        return d1 < d0 ? 1 : 0;
    }

    [[nodiscard]] double probability(std::span<const float> features) const override {
        // softmax(-s·d0², -s·d1²)[1] = logistic(s·(d0² − d1²)): pyRiemann's MDM.predict_proba
        // for s = 1; with calibrate=1 the temperature s is fitted on the training set.
        const auto [d0, d1] = distances(features);
        return agreeWithClass(logistic(m_scale * (d0 * d0 - d1 * d1)), d1 < d0 ? 1 : 0);
    }

    [[nodiscard]] bool readBody(const cv::FileStorage& fs) override {
        cv::Mat m0;
        cv::Mat m1;
        fs["mean_0"] >> m0;
        fs["mean_1"] >> m1;
        const auto side = static_cast<int>(std::lround(std::sqrt(std::max(m_dims, 0))));
        const std::string shape = " missing or not " + std::to_string(side) + " × " +
                                  std::to_string(side) + " (dims " + std::to_string(m_dims) + ")";
        if (m0.empty() || m0.rows * m0.cols != m_dims || m0.rows != m0.cols) {
            return refuse("field 'mean_0'" + shape);
        }
        if (m1.empty() || m1.size() != m0.size()) {
            return refuse("field 'mean_1'" + shape);
        }
        m_means[0] = fromMat(m0);
        m_means[1] = fromMat(m1);
        // Class means must be covariances of float features: square, symmetric, positive-definite
        // with eigenvalues a float holds and a condition number a shrunk window covariance can
        // have (windowCovariance shrinks by 0.01: about 1e3 for 12 channels), and apart (equal
        // means decide one class for ever). Anything else decides on NaN or on one side.
        for (int k = 0; k < 2; ++k) {
            const Eigen::MatrixXd& m = m_means[k];
            const std::string field = "field 'mean_" + std::to_string(k) + "'";
            const auto eigenvalues = spdEigenvalues(m);
            if (!eigenvalues) {
                return refuse(field + " is not a symmetric positive-definite matrix");
            }
            if (!withinFloatRange(m)) {
                return refuse(field + " holds a value beyond a float");
            }
            const double low = eigenvalues->minCoeff();
            const double high = eigenvalues->maxCoeff();
            if (!(low >= static_cast<double>(std::numeric_limits<float>::min())) ||
                high / low > kMaxCondition) {
                return refuse(field + " has a condition number above 1e8 or an eigenvalue "
                                      "below a float's smallest");
            }
        }
        if (!(riemannDistance(m_means[0], m_means[1]) > 1e-9)) {
            return refuse("fields 'mean_0' and 'mean_1' are the same matrix");
        }
        // The temperature: fitScale() keeps it in [1e-3, 1e3]; a value of another type (OpenCV
        // reads a string as DBL_MAX) or outside is refused.
        m_scale = 1.0;
        const cv::FileNode scale = fs["scale"];
        if (!scale.empty()) {
            if (!scale.isReal() && !scale.isInt()) {
                return refuse("field 'scale' is not a number");
            }
            scale >> m_scale;
        }
        if (!(std::isfinite(m_scale) && m_scale >= 1e-3 && m_scale <= 1e3)) {
            return refuse("field 'scale' (the temperature) is outside [1e-3, 1e3]");
        }
        return true;
    }

protected:
    [[nodiscard]] Result<void> train(const FeatureMatrix& features,
                                     std::span<const int> labels) override {
        const auto c = static_cast<Eigen::Index>(std::lround(std::sqrt(features.cols())));
        if (c * c != features.cols()) {
            return fail(ErrorCode::InvalidInput,
                        "mdm needs vectorised square covariance matrices (covariance features)");
        }
        std::vector<Eigen::MatrixXd> ofClass[2];
        for (Eigen::Index r = 0; r < features.rows(); ++r) {
            ofClass[labels[static_cast<std::size_t>(r)]].push_back(toSquare(
                std::span<const float>(features.row(r).data(), static_cast<std::size_t>(c * c)),
                c));
        }
        for (int k = 0; k < 2; ++k) {
            m_means[k] = riemannMean(ofClass[k]);
        }
        m_dims = static_cast<int>(c * c);
        m_scale = 1.0;
        if (param("calibrate") != 0.0) {
            std::vector<double> z;
            for (Eigen::Index r = 0; r < features.rows(); ++r) {
                z.push_back(margin(std::span<const float>(features.row(r).data(),
                                                          static_cast<std::size_t>(c * c))));
            }
            m_scale = fitScale(z, labels);
        }
        return {};
    }

    void writeBody(cv::FileStorage& fs) const override {
        fs << "mean_0" << toMat(m_means[0]);
        fs << "mean_1" << toMat(m_means[1]);
        fs << "scale" << m_scale;
    }

private:
    /// d0² − d1² of one vectorised covariance.
    [[nodiscard]] double margin(std::span<const float> features) const {
        const auto [d0, d1] = distances(features);
        return d0 * d0 - d1 * d1;
    }

    /// Riemann distances of one vectorised covariance to the class-0 and class-1 means.
    [[nodiscard]] std::pair<double, double> distances(std::span<const float> features) const {
        const Eigen::MatrixXd m = toSquare(features, m_means[0].rows());
        return {riemannDistance(m_means[0], m), riemannDistance(m_means[1], m)};
    }

    // The s > 0 that maximises the training log-likelihood of logistic(s·z) (temperature
    // scaling: the class boundary z = 0 and the tie rule stay), by Newton's method on log s
    // within [1e-3, 1e3].
    static double fitScale(const std::vector<double>& z, std::span<const int> labels) {
        double logS = 0.0;
        for (int it = 0; it < 100; ++it) {
            const double s = std::exp(logS);
            double gradient = 0.0; // d/d(log s) of the log-likelihood
            double curvature = 0.0;
            for (std::size_t i = 0; i < z.size(); ++i) {
                const double y = labels[i] == 1 ? 1.0 : 0.0;
                const double p = logistic(s * z[i]);
                const double u = s * z[i];
                gradient += (y - p) * u;
                curvature += p * (1.0 - p) * u * u - (y - p) * u;
            }
            const double step = curvature > 1e-12 ? gradient / curvature : (gradient > 0 ? 1 : -1);
            logS = std::clamp(logS + std::clamp(step, -2.0, 2.0), std::log(1e-3), std::log(1e3));
            if (std::abs(step) < 1e-10) {
                break;
            }
        }
        return std::exp(logS);
    }

    static Eigen::MatrixXd toSquare(std::span<const float> v, Eigen::Index c) {
        Eigen::MatrixXd m(c, c);
        for (Eigen::Index i = 0; i < c; ++i) {
            for (Eigen::Index j = 0; j < c; ++j) {
                m(i, j) = static_cast<double>(v[static_cast<std::size_t>(i * c + j)]);
            }
        }
        return 0.5 * (m + m.transpose());
    }

    Eigen::MatrixXd m_means[2];
    double m_scale = 1.0;
};

} // namespace

std::unique_ptr<BaseClassifier> makeMinimumDistanceToMean(std::string kind, Params params) {
    return std::make_unique<MinimumDistanceToMean>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
