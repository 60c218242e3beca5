// SPDX-License-Identifier: GPL-3.0-or-later
// normal-bayes: cv::ml::NormalBayesClassifier, its posterior computed in log space.
#include "model/classifiers/opencv_classifier.h"

#include <array>

namespace neurohand::engine::model::detail {
namespace {

class NormalBayes final : public OpenCvClassifier {
public:
    NormalBayes(std::string kind, Params params)
        : OpenCvClassifier(std::move(kind), std::move(params), false) {}

    [[nodiscard]] double probability(std::span<const float> features) const override {
        // -2 log-likelihood (+ const) per class, exactly the quantity OpenCV minimises;
        // predictProb underflows in 64-d.
        const double c0 = cost(0, features);
        const double c1 = cost(1, features);
        return agreeWithClass(logistic(0.5 * (c0 - c1)), c1 < c0 ? 1 : 0);
    }

protected:
    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const override {
        return cv::ml::NormalBayesClassifier::create();
    }

    [[nodiscard]] bool afterTrain(const cv::Mat& /*samples*/,
                                  const cv::Mat& /*responses*/) override {
        // The Gaussians as OpenCV stored them.
        cv::FileStorage out(".xml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
        out << "model"
            << "{";
        m_model->write(out);
        out << "}";
        const cv::FileStorage in(out.releaseAndGetString(),
                                 cv::FileStorage::READ | cv::FileStorage::MEMORY);
        return readGaussians(in["model"]);
    }

    [[nodiscard]] bool readExtra(const cv::FileStorage& fs) override {
        return readGaussians(fs["model"]);
    }

private:
    // One Gaussian of OpenCV's NormalBayesClassifier: cost(x) = c + sum_j w_j (R (mean - x))_j^2
    // with R the (transposed) eigenvectors and w the inverse eigenvalues of the covariance.
    struct Gaussian {
        Eigen::VectorXd mean;
        Eigen::VectorXd invEigen;
        Eigen::MatrixXd rotation;
        double logDet = 0.0;
    };

    [[nodiscard]] bool readGaussians(const cv::FileNode& node) {
        cv::Mat labels;
        node["cls_labels"] >> labels;
        if (labels.total() != 2) {
            return false;
        }
        cv::Mat labelsInt;
        labels.convertTo(labelsInt, CV_32S);
        if (labelsInt.at<int>(0) != 0 || labelsInt.at<int>(1) != 1) {
            return false;
        }
        cv::Mat c;
        node["c"] >> c;
        const cv::FileNode avg = node["avg"];
        const cv::FileNode inv = node["inv_eigen_values"];
        const cv::FileNode rot = node["cov_rotate_mats"];
        if (c.total() != 2 || avg.size() != 2 || inv.size() != 2 || rot.size() != 2) {
            return false;
        }
        cv::Mat cd;
        c.convertTo(cd, CV_64F);
        for (int k = 0; k < 2; ++k) {
            cv::Mat a;
            cv::Mat w;
            cv::Mat r;
            avg[k] >> a;
            inv[k] >> w;
            rot[k] >> r;
            if (static_cast<int>(a.total()) != m_dims || static_cast<int>(w.total()) != m_dims ||
                r.rows != m_dims || r.cols != m_dims) {
                return false;
            }
            Gaussian& g = m_classes[static_cast<std::size_t>(k)];
            g.mean = fromMat(a.reshape(1, m_dims)).col(0);
            g.invEigen = fromMat(w.reshape(1, m_dims)).col(0);
            g.rotation = fromMat(r);
            g.logDet = cd.at<double>(k);
        }
        return true;
    }

    [[nodiscard]] double cost(int k, std::span<const float> x) const {
        const Gaussian& g = m_classes[static_cast<std::size_t>(k)];
        Eigen::VectorXd diff(g.mean.size());
        for (Eigen::Index j = 0; j < diff.size(); ++j) {
            diff(j) = g.mean(j) - static_cast<double>(x[static_cast<std::size_t>(j)]);
        }
        const Eigen::VectorXd rotated = g.rotation * diff;
        return g.logDet + (rotated.array().square() * g.invEigen.array()).sum();
    }

    std::array<Gaussian, 2> m_classes;
};

} // namespace

std::unique_ptr<BaseClassifier> makeNormalBayes(std::string kind, Params params) {
    return std::make_unique<NormalBayes>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
