// SPDX-License-Identifier: GPL-3.0-or-later
// The part of every OpenCV ml kind that is the same: optional standardisation, the CV_32F sample
// matrix, training, and the model node of the saved file. Each kind adds its model, its soft
// output and whatever it keeps beside OpenCV's model.
#pragma once

#include "model/classifiers/classifier_base.h"

#include <opencv2/ml.hpp>

namespace neurohand::engine::model::detail {

class OpenCvClassifier : public BaseClassifier {
public:
    /// `scaled`: the inputs are standardised (scaler fitted on the training set, saved with it).
    OpenCvClassifier(std::string kind, Params params, bool scaled)
        : BaseClassifier(std::move(kind), std::move(params))
        , m_scaled(scaled) {}

    /// OpenCV's class (its response rounded at 0.5).
    [[nodiscard]] int predict(std::span<const float> features) const override;
    [[nodiscard]] bool readBody(const cv::FileStorage& fs) final;

protected:
    [[nodiscard]] Result<void> train(const FeatureMatrix& features,
                                     std::span<const int> labels) final;
    void writeBody(cv::FileStorage& fs) const final;

    /// The untrained model, configured from params() (and dims(), which is set before).
    [[nodiscard]] virtual cv::Ptr<cv::ml::StatModel> create() const = 0;
    /// The training set as this model wants it; by default CV_32S class responses.
    [[nodiscard]] virtual cv::Ptr<cv::ml::TrainData> trainData(const cv::Mat& samples,
                                                               const cv::Mat& responses) const;
    /// After a successful train(): what the kind derives from the model or the training set;
    /// false when OpenCV's model does not look as expected.
    [[nodiscard]] virtual bool afterTrain(const cv::Mat& samples, const cv::Mat& responses);
    /// Written before the model node, read after it; false when missing or inconsistent.
    virtual void writeExtra(cv::FileStorage& fs) const;
    [[nodiscard]] virtual bool readExtra(const cv::FileStorage& fs);
    /// Whether the loaded model takes dims() features.
    [[nodiscard]] virtual bool varCountMatches() const;

    /// One feature vector as OpenCV's model takes it (standardised when the kind is).
    [[nodiscard]] cv::Mat inputRow(std::span<const float> features) const;
    /// OpenCV's class of an inputRow().
    [[nodiscard]] int classOf(const cv::Mat& row) const;
    /// The model as its own type.
    template <class Model>
    [[nodiscard]] cv::Ptr<Model> modelAs() const {
        return m_model.dynamicCast<Model>();
    }

    cv::Ptr<cv::ml::StatModel> m_model;

private:
    bool m_scaled;
    Scaler m_scaler;
};

} // namespace neurohand::engine::model::detail
