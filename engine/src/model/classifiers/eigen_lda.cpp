// SPDX-License-Identifier: GPL-3.0-or-later
// lda-shrinkage: two-class LDA with a Ledoit–Wolf (or fixed) shrinkage covariance.
#include "model/classifiers/classifier_base.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace neurohand::engine::model::detail {
namespace {

class ShrinkageLda final : public LogisticScoreClassifier {
public:
    using LogisticScoreClassifier::LogisticScoreClassifier;

    [[nodiscard]] bool readBody(const cv::FileStorage& fs) override {
        cv::Mat w;
        fs["weights"] >> w;
        fs["bias"] >> m_b;
        fs["shrinkage_used"] >> m_shrinkage;
        if (w.empty() || w.rows != m_dims || w.cols != 1) {
            return refuse("field 'weights' missing or not " + std::to_string(m_dims) + " values");
        }
        m_w = fromMat(w).col(0);
        if (!withinFloatRange(m_w)) {
            return refuse("field 'weights' holds a value that is not a number a float holds");
        }
        if (!withinFloatRange(m_b)) {
            return refuse("field 'bias' is not a number a float holds");
        }
        return true;
    }

protected:
    [[nodiscard]] Result<void> train(const FeatureMatrix& features,
                                     std::span<const int> labels) override {
        const Eigen::MatrixXd x = features.cast<double>();
        const Eigen::Index d = x.cols();
        Eigen::VectorXd mean[2] = {Eigen::VectorXd::Zero(d), Eigen::VectorXd::Zero(d)};
        double count[2] = {0.0, 0.0};
        for (Eigen::Index r = 0; r < x.rows(); ++r) {
            const int k = labels[static_cast<std::size_t>(r)];
            mean[k] += x.row(r).transpose();
            count[k] += 1.0;
        }
        mean[0] /= count[0];
        mean[1] /= count[1];
        Eigen::MatrixXd centred = x;
        for (Eigen::Index r = 0; r < x.rows(); ++r) {
            centred.row(r) -= mean[labels[static_cast<std::size_t>(r)]].transpose();
        }
        const auto n = static_cast<double>(x.rows());
        const Eigen::MatrixXd s = centred.transpose() * centred / n;
        double shrink = param("shrinkage");
        const double mu = s.trace() / static_cast<double>(d);
        if (shrink < 0.0) {
            // Ledoit–Wolf: shrink = min(b², d²) / d² with d² = ||S − μI||², b² = mean ||x xᵀ − S||²
            // / n.
            Eigen::MatrixXd target = s;
            target.diagonal().array() -= mu;
            const double d2 = target.squaredNorm();
            const double sNorm2 = s.squaredNorm();
            double b2 = 0.0;
            for (Eigen::Index r = 0; r < centred.rows(); ++r) {
                const Eigen::VectorXd v = centred.row(r).transpose();
                const double vv = v.squaredNorm();
                b2 += vv * vv - 2.0 * v.dot(s * v) + sNorm2;
            }
            b2 /= n * n;
            shrink = d2 > 0.0 ? std::clamp(std::min(b2, d2) / d2, 0.0, 1.0) : 1.0;
        }
        m_shrinkage = shrink;
        Eigen::MatrixXd sigma = (1.0 - shrink) * s;
        sigma.diagonal().array() += shrink * mu + 1e-12;
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(sigma);
        m_w = ldlt.solve(mean[1] - mean[0]);
        const double prior = std::log(count[1] / count[0]);
        m_b = -0.5 * m_w.dot(mean[1] + mean[0]) + prior;
        m_dims = static_cast<int>(d);
        return {};
    }

    /// w·x + b: the log-odds of the LDA posterior, priors included.
    [[nodiscard]] double score(std::span<const float> features) const override {
        double value = m_b;
        for (std::size_t i = 0; i < features.size() && i < static_cast<std::size_t>(m_w.size());
             ++i) {
            value += m_w(static_cast<Eigen::Index>(i)) * static_cast<double>(features[i]);
        }
        return value;
    }

    void writeBody(cv::FileStorage& fs) const override {
        fs << "weights" << toMat(m_w);
        fs << "bias" << m_b;
        fs << "shrinkage_used" << m_shrinkage;
    }

private:
    Eigen::VectorXd m_w;
    double m_b = 0.0;
    double m_shrinkage = 0.0;
};

} // namespace

std::unique_ptr<BaseClassifier> makeShrinkageLda(std::string kind, Params params) {
    return std::make_unique<ShrinkageLda>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
