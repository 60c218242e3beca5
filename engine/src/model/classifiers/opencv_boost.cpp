// SPDX-License-Identifier: GPL-3.0-or-later
// adaboost-real, adaboost-discrete, adaboost-gentle: cv::ml::Boost on depth-limited trees.
#include "model/classifiers/opencv_classifier.h"

namespace neurohand::engine::model::detail {
namespace {

class BoostClassifier final : public OpenCvClassifier {
public:
    BoostClassifier(BoostType type, std::string kind, Params params)
        : OpenCvClassifier(std::move(kind), std::move(params), false)
        , m_type(type) {}

    [[nodiscard]] int predict(std::span<const float> features) const override {
        // OpenCV's own class is (sum > 0), see Boost::predictTrees.
        return sum(inputRow(features)) > 0.0F ? 1 : 0;
    }

    [[nodiscard]] double probability(std::span<const float> features) const override {
        const double f = sum(inputRow(features));
        // Real and Gentle AdaBoost's F estimates half the log-odds; Discrete AdaBoost weighs
        // each ±1 stump by log((1-e)/e), twice the half-log-odds weight.
        const double p = logistic(m_type == BoostType::Discrete ? f : 2.0 * f);
        return agreeWithClass(p, f > 0.0 ? 1 : 0);
    }

protected:
    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const override {
        auto boost = cv::ml::Boost::create();
        boost->setBoostType(m_type == BoostType::Real       ? cv::ml::Boost::REAL
                            : m_type == BoostType::Discrete ? cv::ml::Boost::DISCRETE
                                                            : cv::ml::Boost::GENTLE);
        boost->setWeakCount(static_cast<int>(param("weak_count")));
        boost->setMaxDepth(static_cast<int>(param("max_depth")));
        boost->setWeightTrimRate(param("weight_trim"));
        boost->setUseSurrogates(false);
        boost->setCVFolds(0);
        return boost;
    }

private:
    /// The boosted sum F.
    [[nodiscard]] float sum(const cv::Mat& row) const {
        return m_model->predict(row, cv::noArray(), cv::ml::DTrees::PREDICT_SUM);
    }

    BoostType m_type;
};

} // namespace

std::unique_ptr<BaseClassifier> makeBoost(BoostType type, std::string kind, Params params) {
    return std::make_unique<BoostClassifier>(type, std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
