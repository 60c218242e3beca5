// SPDX-License-Identifier: GPL-3.0-or-later
// svm-rbf: C-SVC with an RBF kernel on standardised features.
#include "model/classifiers/opencv_classifier.h"

#include <cmath>

namespace neurohand::engine::model::detail {
namespace {

class SvmRbf final : public OpenCvClassifier {
public:
    SvmRbf(std::string kind, Params params)
        : OpenCvClassifier(std::move(kind), std::move(params), true) {}

    [[nodiscard]] double probability(std::span<const float> features) const override {
        const cv::Mat row = inputRow(features);
        const int predicted = classOf(row);
        // |decision| is the distance from the boundary; its sign convention depends on
        // OpenCV's class order, so the side comes from the class itself.
        const double d = std::abs(static_cast<double>(
            m_model->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT)));
        return agreeWithClass(logistic(predicted == 1 ? d : -d), predicted);
    }

protected:
    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const override {
        auto svm = cv::ml::SVM::create();
        svm->setType(cv::ml::SVM::C_SVC);
        svm->setKernel(cv::ml::SVM::RBF);
        svm->setC(param("C"));
        // gamma <= 0: 1 / (features · variance), scikit-learn's "scale" on standardised data.
        // A loaded model reads its own gamma.
        svm->setGamma(param("gamma") > 0.0 ? param("gamma") : 1.0 / static_cast<double>(m_dims));
        svm->setTermCriteria(
            cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 10000, 1e-6));
        return svm;
    }
};

} // namespace

std::unique_ptr<BaseClassifier> makeSvmRbf(std::string kind, Params params) {
    return std::make_unique<SvmRbf>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
