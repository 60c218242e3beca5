// SPDX-License-Identifier: GPL-3.0-or-later
// logreg: L2 logistic regression by Newton–Raphson on standardised features.
#include "model/classifiers/classifier_base.h"

#include <Eigen/Cholesky>

namespace neurohand::engine::model::detail {
namespace {

class LogisticRegression final : public LogisticScoreClassifier {
public:
    using LogisticScoreClassifier::LogisticScoreClassifier;

    [[nodiscard]] bool readBody(const cv::FileStorage& fs) override {
        cv::Mat w;
        fs["weights"] >> w;
        if (w.empty() || w.rows != m_dims + 1 || w.cols != 1) {
            return refuse("field 'weights' missing or not " + std::to_string(m_dims + 1) +
                          " values (one per feature and the bias)");
        }
        if (std::string why = m_scaler.read(fs, m_dims); !why.empty()) {
            return refuse(std::move(why));
        }
        m_w = fromMat(w).col(0);
        if (!withinFloatRange(m_w)) {
            return refuse("field 'weights' holds a value that is not a number a float holds");
        }
        return true;
    }

protected:
    [[nodiscard]] Result<void> train(const FeatureMatrix& features,
                                     std::span<const int> labels) override {
        m_scaler.fit(features);
        const Eigen::Index n = features.rows();
        const Eigen::Index d = features.cols();
        Eigen::MatrixXd x(n, d + 1);
        for (Eigen::Index r = 0; r < n; ++r) {
            x.row(r).head(d) = m_scaler.apply(
                std::span<const float>(features.row(r).data(), static_cast<std::size_t>(d)));
            x(r, d) = 1.0;
        }
        Eigen::VectorXd y(n);
        for (Eigen::Index r = 0; r < n; ++r) {
            y(r) = labels[static_cast<std::size_t>(r)];
        }
        // Newton–Raphson (IRLS) on sum log-loss + ||w||² / (2C); the bias is not penalised.
        const double lambda = 1.0 / param("C");
        Eigen::VectorXd w = Eigen::VectorXd::Zero(d + 1);
        for (int it = 0; it < 50; ++it) {
            const Eigen::VectorXd p = ((-(x * w).array()).exp() + 1.0).inverse().matrix();
            Eigen::VectorXd gradient = x.transpose() * (p - y);
            gradient.head(d) += lambda * w.head(d);
            const Eigen::VectorXd weights = (p.array() * (1.0 - p.array())).max(1e-10).matrix();
            Eigen::MatrixXd hessian = x.transpose() * weights.asDiagonal() * x;
            hessian.diagonal().head(d).array() += lambda;
            hessian(d, d) += 1e-10;
            const Eigen::VectorXd step = hessian.ldlt().solve(gradient);
            w -= step;
            if (step.norm() < 1e-8) {
                break;
            }
        }
        m_w = w;
        m_dims = static_cast<int>(d);
        return {};
    }

    [[nodiscard]] double score(std::span<const float> features) const override {
        const Eigen::RowVectorXd s = m_scaler.apply(features);
        return s.dot(m_w.head(s.size())) + m_w(m_w.size() - 1);
    }

    void writeBody(cv::FileStorage& fs) const override {
        fs << "weights" << toMat(m_w);
        m_scaler.write(fs);
    }

private:
    Eigen::VectorXd m_w;
    Scaler m_scaler;
};

} // namespace

std::unique_ptr<BaseClassifier> makeLogisticRegression(std::string kind, Params params) {
    return std::make_unique<LogisticRegression>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
