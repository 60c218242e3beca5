// SPDX-License-Identifier: GPL-3.0-or-later
// Classifiers on feature vectors (CAE latents, CSP log-variances, tangent vectors, covariances):
// OpenCV ml models and Eigen models behind one interface, each saved to one OpenCV FileStorage
// file.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>

#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace neurohand::engine::model {

/// Hyper-parameters by name (e.g. {"weak_count", 100}); unknown names are rejected by fit().
using Params = std::map<std::string, double>;

/// A trained or untrained classifier. Not thread-safe for concurrent fit(); predict() is const
/// and may be called from one thread at a time per object (OpenCV models keep scratch buffers).
class Classifier {
public:
    virtual ~Classifier() = default;

    /// Registry name, e.g. "adaboost-real", "lda-shrinkage".
    [[nodiscard]] virtual std::string kind() const = 0;
    /// Hyper-parameters the object was created with (after defaults are filled in).
    [[nodiscard]] virtual const Params& params() const noexcept = 0;
    /// Trains on `features` (rows = samples) with `labels` (0/1, same count). InvalidInput on
    /// shape mismatch, a single class, or when the underlying library refuses the data.
    [[nodiscard]] virtual Result<void> fit(const FeatureMatrix& features,
                                           std::span<const int> labels) = 0;
    /// Class of one feature vector of length dims(). Must be trained.
    [[nodiscard]] virtual int predict(std::span<const float> features) const = 0;
    /// P(class 1 = move | features) in [0, 1], from the model's own soft output (per kind):
    ///  - adaboost-real / -gentle: 1 / (1 + exp(-2 F)) of the boosted sum F (OpenCV PREDICT_SUM;
    ///    Friedman, Hastie & Tibshirani 2000: F estimates half the log-odds);
    ///  - adaboost-discrete: 1 / (1 + exp(-F)) (OpenCV weighs each ±1 stump by log((1-e)/e),
    ///    twice the half-log-odds weight);
    ///  - svm-rbf: logistic of the signed decision value (RAW_OUTPUT; not Platt-calibrated);
    ///  - dtrees: share of class-1 training vectors in the leaf reached (counted at fit time by
    ///    walking OpenCV's nodes and splits, stored with the model; OpenCV keeps only the
    ///    leaf's class);
    ///  - rtrees: share of the trees voting for class 1 (RTrees::getVotes);
    ///  - logreg-opencv: OpenCV's sigmoid of its thetas (RAW_OUTPUT); its batch gradient
    ///    descent (rate 0.01, 500 steps) leaves the thetas small, so these stay near 0.5;
    ///  - knn: share of the k nearest training vectors of class 1;
    ///  - normal-bayes: posterior from the two Gaussian log-likelihoods (equal priors, as
    ///    OpenCV's predict), computed in log space because predictProb underflows in 64-d;
    ///  - ann-mlp: softmax of the two output activations;
    ///  - lda-shrinkage: logistic of the discriminant w·x + b (the LDA posterior, priors
    ///    included);
    ///  - logreg: the logistic model's sigmoid;
    ///  - mdm: softmax of the negative squared Riemann distances to the class means times a
    ///    temperature s (pyRiemann's predict_proba for s = 1); with the default calibrate=1, s
    ///    maximises the training log-likelihood (the raw distances differ by ~0.1 on EEG, which
    ///    would leave every p near 0.5); calibrate=0 keeps s = 1.
    /// Tie rule, for every kind: probability(x) >= 0.5 exactly when predict(x) == 1; where the
    /// library's class and its soft output disagree (a tie, float rounding) the probability is
    /// moved to the 0.5 boundary on the side of predict(). Must be trained; same threading as
    /// predict().
    [[nodiscard]] virtual double probability(std::span<const float> features) const = 0;
    /// Feature count it was trained on (0 before fit).
    [[nodiscard]] virtual int dims() const noexcept = 0;
    /// Writes the trained model to `path` (OpenCV FileStorage, format by extension: .xml, .yml).
    [[nodiscard]] virtual Result<void> save(const std::filesystem::path& path) const = 0;

    /// Predicts every row.
    [[nodiscard]] std::vector<int> predictAll(const FeatureMatrix& features) const;
    /// probability() of every row.
    [[nodiscard]] std::vector<double> probabilityAll(const FeatureMatrix& features) const;
};

/// Every registered kind, in the order compare prints them.
[[nodiscard]] std::vector<std::string> classifierKinds();

/// The kinds that need standardised inputs are standardised internally; `params` overrides the
/// defaults. InvalidInput for an unknown kind or parameter.
[[nodiscard]] Result<std::unique_ptr<Classifier>> makeClassifier(std::string_view kind,
                                                                 const Params& params = {});

/// A small hyper-parameter grid for `kind` (first entry = the default), for selection on
/// training folds only.
[[nodiscard]] std::vector<Params> parameterGrid(std::string_view kind);

/// Loads a file written by Classifier::save. ModelInvalid naming `path` when the file is missing,
/// unparsable, of an unknown kind or untrained.
[[nodiscard]] Result<std::unique_ptr<Classifier>> loadClassifier(const std::filesystem::path& path);

/// "weak_count=100,max_depth=1"
[[nodiscard]] std::string toString(const Params& params);

/// `p` clamped to [0, 1] (NaN → 0.5) and moved, if needed, to the side of 0.5 that `predicted`
/// (0 or 1) is on: the tie rule of Classifier::probability().
[[nodiscard]] double agreeWithClass(double p, int predicted) noexcept;

} // namespace neurohand::engine::model
