// SPDX-License-Identifier: GPL-3.0-or-later
// knn: cv::ml::KNearest (brute force) on standardised features.
#include "model/classifiers/opencv_classifier.h"

#include <algorithm>

namespace neurohand::engine::model::detail {
namespace {

class KNearest final : public OpenCvClassifier {
public:
    KNearest(std::string kind, Params params)
        : OpenCvClassifier(std::move(kind), std::move(params), true) {}

    [[nodiscard]] double probability(std::span<const float> features) const override {
        // The share of the k nearest training vectors of class 1.
        const cv::Mat row = inputRow(features);
        const int predicted = classOf(row);
        const auto knn = modelAs<cv::ml::KNearest>();
        cv::Mat results;
        cv::Mat neighbours;
        knn->findNearest(row, knn->getDefaultK(), results, neighbours);
        double ones = 0.0;
        for (int c = 0; c < neighbours.cols; ++c) {
            ones += neighbours.at<float>(0, c) >= 0.5F ? 1.0 : 0.0;
        }
        return agreeWithClass(ones / std::max(1, neighbours.cols), predicted);
    }

protected:
    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const override {
        auto knn = cv::ml::KNearest::create();
        knn->setDefaultK(static_cast<int>(param("k")));
        knn->setIsClassifier(true);
        return knn;
    }
};

} // namespace

std::unique_ptr<BaseClassifier> makeKNearest(std::string kind, Params params) {
    return std::make_unique<KNearest>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
