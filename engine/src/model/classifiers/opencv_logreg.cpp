// SPDX-License-Identifier: GPL-3.0-or-later
// logreg-opencv: cv::ml::LogisticRegression (L2, batch gradient descent) on standardised features.
#include "model/classifiers/opencv_classifier.h"

namespace neurohand::engine::model::detail {
namespace {

class OpenCvLogReg final : public OpenCvClassifier {
public:
    OpenCvLogReg(std::string kind, Params params)
        : OpenCvClassifier(std::move(kind), std::move(params), true) {}

    [[nodiscard]] double probability(std::span<const float> features) const override {
        // OpenCV's sigmoid of its thetas.
        const cv::Mat row = inputRow(features);
        const int predicted = classOf(row);
        cv::Mat raw;
        m_model->predict(row, raw, cv::ml::StatModel::RAW_OUTPUT);
        return agreeWithClass(raw.empty() ? 0.5 : static_cast<double>(raw.at<float>(0, 0)),
                              predicted);
    }

protected:
    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const override {
        auto lr = cv::ml::LogisticRegression::create();
        lr->setLearningRate(param("learning_rate"));
        lr->setIterations(static_cast<int>(param("iterations")));
        lr->setRegularization(cv::ml::LogisticRegression::REG_L2);
        lr->setTrainMethod(cv::ml::LogisticRegression::BATCH);
        return lr;
    }

    [[nodiscard]] cv::Ptr<cv::ml::TrainData> trainData(const cv::Mat& samples,
                                                       const cv::Mat& responses) const override {
        cv::Mat fResponses; // LogisticRegression takes CV_32F labels
        responses.convertTo(fResponses, CV_32F);
        return cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, fResponses);
    }

    [[nodiscard]] bool varCountMatches() const override {
        // LogisticRegression reports its variable count differently (thetas include the bias).
        return true;
    }
};

} // namespace

std::unique_ptr<BaseClassifier> makeOpenCvLogReg(std::string kind, Params params) {
    return std::make_unique<OpenCvLogReg>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
