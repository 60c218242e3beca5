// SPDX-License-Identifier: GPL-3.0-or-later
// ann-mlp: cv::ml::ANN_MLP, one hidden layer, two one-hot outputs, on standardised features.
#include "model/classifiers/opencv_classifier.h"

#include <algorithm>

namespace neurohand::engine::model::detail {
namespace {

class Mlp final : public OpenCvClassifier {
public:
    Mlp(std::string kind, Params params)
        : OpenCvClassifier(std::move(kind), std::move(params), true) {}

    [[nodiscard]] int predict(std::span<const float> features) const override {
        const auto [o0, o1] = outputs(features);
        return o1 > o0 ? 1 : 0;
    }

    [[nodiscard]] double probability(std::span<const float> features) const override {
        // Softmax of the two output activations.
        const auto [o0, o1] = outputs(features);
        return agreeWithClass(logistic(o1 - o0), o1 > o0 ? 1 : 0);
    }

protected:
    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const override {
        auto mlp = cv::ml::ANN_MLP::create();
        cv::Mat layers =
            (cv::Mat_<int>(1, 3) << std::max(m_dims, 1), static_cast<int>(param("hidden")), 2);
        mlp->setLayerSizes(layers); // first: it resets the activation parameters
        mlp->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
        mlp->setTrainMethod(cv::ml::ANN_MLP::RPROP);
        mlp->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                                              static_cast<int>(param("iterations")), 1e-6));
        return mlp;
    }

    [[nodiscard]] cv::Ptr<cv::ml::TrainData> trainData(const cv::Mat& samples,
                                                       const cv::Mat& responses) const override {
        cv::Mat oneHot = cv::Mat::zeros(samples.rows, 2, CV_32F);
        for (int r = 0; r < samples.rows; ++r) {
            oneHot.at<float>(r, responses.at<int>(r, 0)) = 1.0F;
        }
        return cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, oneHot);
    }

private:
    /// The two output activations (class 0, class 1).
    [[nodiscard]] std::pair<double, double> outputs(std::span<const float> features) const {
        cv::Mat out;
        m_model->predict(inputRow(features), out);
        return {out.at<float>(0, 0), out.at<float>(0, 1)};
    }
};

} // namespace

std::unique_ptr<BaseClassifier> makeMlp(std::string kind, Params params) {
    return std::make_unique<Mlp>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
