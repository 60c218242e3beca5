// SPDX-License-Identifier: GPL-3.0-or-later
// What every classifier kind shares: the saved file's header, training-data checks, per-feature
// standardisation, and the factory each kind's file provides for the registry in classifier.cpp.
#pragma once

#include <neurohand/engine/model/classifier.h>

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <span>
#include <string>

namespace neurohand::engine::model::detail {

/// Finite, and no larger in magnitude than a float: what a model fitted on float features can
/// hold. A saved value beyond it was not written by a fit (an edited file) and is refused.
[[nodiscard]] bool withinFloatRange(const Eigen::MatrixXd& values) noexcept;
[[nodiscard]] bool withinFloatRange(double value) noexcept;

/// 1 / (1 + exp(-z)), without overflow for large |z|.
[[nodiscard]] double logistic(double z) noexcept;

/// Copies through OpenCV's own Eigen bridge (opencv2/core/eigen.hpp); CV_64F.
[[nodiscard]] cv::Mat toMat(const Eigen::MatrixXd& m);
/// Any depth to double.
[[nodiscard]] Eigen::MatrixXd fromMat(const cv::Mat& m);

/// Per-feature standardisation kept with the model (for distance- and gradient-based models).
struct Scaler {
    Eigen::RowVectorXd mean;
    Eigen::RowVectorXd scale;

    void fit(const FeatureMatrix& x);
    [[nodiscard]] Eigen::RowVectorXd apply(std::span<const float> x) const;
    void write(cv::FileStorage& fs) const;
    /// Empty when both rows are present, `dims` long and usable; else why not, naming the
    /// field.
    [[nodiscard]] std::string read(const cv::FileStorage& fs, int dims);
};

/// kind, dims and params of the saved file; each kind writes and reads its own body after them.
class BaseClassifier : public Classifier {
public:
    BaseClassifier(std::string kind, Params params)
        : m_kind(std::move(kind))
        , m_params(std::move(params)) {}
    [[nodiscard]] std::string kind() const override { return m_kind; }
    [[nodiscard]] const Params& params() const noexcept override { return m_params; }
    [[nodiscard]] int dims() const noexcept override { return m_dims; }
    /// InvalidInput unless `features` is non-empty and finite, has one row per label, and
    /// `labels` holds both 0 and 1 and nothing else; then train().
    [[nodiscard]] Result<void> fit(const FeatureMatrix& features,
                                   std::span<const int> labels) final;
    [[nodiscard]] Result<void> save(const std::filesystem::path& path) const override;

    /// Reads what writeBody wrote, for a model of setDims() features; false when unusable
    /// (readError() then says which field and why, where the kind says).
    [[nodiscard]] virtual bool readBody(const cv::FileStorage& fs) = 0;
    void setDims(int dims) noexcept { m_dims = dims; }
    /// Why readBody() refused the file, naming the field; empty when the kind did not say.
    [[nodiscard]] const std::string& readError() const noexcept { return m_readError; }

protected:
    /// fit() on checked training data; sets dims() when it succeeds.
    [[nodiscard]] virtual Result<void> train(const FeatureMatrix& features,
                                             std::span<const int> labels) = 0;
    virtual void writeBody(cv::FileStorage& fs) const = 0;
    [[nodiscard]] double param(const char* name) const { return m_params.at(name); }
    /// readBody()'s refusal: keeps `why` (the field and what is wrong with it), returns false.
    [[nodiscard]] bool refuse(std::string why) {
        m_readError = std::move(why);
        return false;
    }

    std::string m_kind;
    Params m_params;
    int m_dims = 0;
    std::string m_readError;
};

/// A kind whose class is score(x) > 0 and whose probability is logistic(score(x)).
class LogisticScoreClassifier : public BaseClassifier {
public:
    using BaseClassifier::BaseClassifier;
    [[nodiscard]] int predict(std::span<const float> features) const final {
        return score(features) > 0.0 ? 1 : 0;
    }
    [[nodiscard]] double probability(std::span<const float> features) const final {
        const double z = score(features);
        return agreeWithClass(logistic(z), z > 0.0 ? 1 : 0);
    }

protected:
    /// The log-odds of class 1.
    [[nodiscard]] virtual double score(std::span<const float> features) const = 0;
};

/// Creates an untrained classifier of registry name `kind` with complete `params`.
using ClassifierFactory = std::unique_ptr<BaseClassifier> (*)(std::string kind, Params params);

/// The three boosting schemes of cv::ml::Boost.
enum class BoostType { Real, Discrete, Gentle };

// One factory per kind (or family), each defined in its own file under classifiers/.
[[nodiscard]] std::unique_ptr<BaseClassifier> makeBoost(BoostType type, std::string kind,
                                                        Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeSvmRbf(std::string kind, Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeDecisionTree(std::string kind, Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeRandomForest(std::string kind, Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeOpenCvLogReg(std::string kind, Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeKNearest(std::string kind, Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeNormalBayes(std::string kind, Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeMlp(std::string kind, Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeShrinkageLda(std::string kind, Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeLogisticRegression(std::string kind,
                                                                     Params params);
[[nodiscard]] std::unique_ptr<BaseClassifier> makeMinimumDistanceToMean(std::string kind,
                                                                        Params params);

} // namespace neurohand::engine::model::detail
