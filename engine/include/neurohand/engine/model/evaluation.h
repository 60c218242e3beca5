// SPDX-License-Identifier: GPL-3.0-or-later
// Fitting and scoring decoders on folds: hyper-parameters chosen on the validation part of the
// training side only, test metrics pooled over folds with bootstrap intervals.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/dataset.h>
#include <neurohand/engine/model/encoder.h>
#include <neurohand/engine/model/metrics.h>
#include <neurohand/engine/model/splits.h>

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace neurohand::engine::model {

/// Features of one fold, computed by an extractor fitted on that fold's training side.
struct FoldFeatures {
    FeatureMatrix train;
    FeatureMatrix validation;
    FeatureMatrix test;
};

/// Outcome of one classifier on one fold.
struct FoldOutcome {
    Params chosen;        ///< the grid entry chosen on the fold's training side
    std::string chosenBy; ///< how: kChosenByRecordings, kChosenByValidation or kChosenByDefault
    double trainAccuracy = 0.0;
    double validationAccuracy = 0.0;
    std::vector<int> testPredicted; ///< one per fold.test index
    double fitSeconds = 0.0;
    double predictSecondsPerWindow = 0.0; ///< classifier only, on the test windows
    std::size_t modelBytes = 0;           ///< size of the saved classifier file
};

/// FoldOutcome::chosenBy: by leave-one-recording-out inside the training side
/// (chooseParamsByRecordings), by held-out validation blocks, or the default (one grid entry, or
/// nothing to choose on).
inline constexpr const char* kChosenByRecordings = "leave-one-recording-out";
inline constexpr const char* kChosenByValidation = "validation blocks";
inline constexpr const char* kChosenByDefault = "default";

/// A classifier fitted on a parameter grid, and how its entry was chosen.
struct GridFit {
    std::unique_ptr<Classifier> model;
    std::string chosenBy; ///< kChosenByRecordings, kChosenByValidation or kChosenByDefault
    double validationAccuracy = 0.0; ///< 0 without validation windows
};

/// The one grid search of compare and train: with `fixed`, only that entry (chosen beforehand,
/// kChosenByRecordings); without validation windows or with a one-entry grid, the first entry
/// of parameterGrid(kind) that trains (kChosenByDefault); otherwise every entry, keeping the
/// first with the best accuracy on (valX, valY) (kChosenByValidation). InvalidInput for an
/// unknown kind, or when no entry trains (with the last error).
[[nodiscard]] Result<GridFit> fitOnGrid(const std::string& kind, const FeatureMatrix& trainX,
                                        const std::vector<int>& trainY, const FeatureMatrix& valX,
                                        const std::vector<int>& valY,
                                        const std::optional<Params>& fixed = {});

/// Tries every entry of parameterGrid(kind) trained on features.train, keeps the best on
/// features.validation (ties: the earlier entry), and predicts features.test with it. With
/// `fixed` (a choice made beforehand, e.g. by chooseParamsByRecordings) only that entry is
/// trained; its validation accuracy is still reported. InvalidInput when every grid entry fails
/// to train (with the last error).
[[nodiscard]] Result<FoldOutcome>
runClassifierOnFold(const std::string& kind, const WindowDataset& dataset, const Fold& fold,
                    const FoldFeatures& features, const std::optional<Params>& fixed = {});

/// A choice of classifier parameters by leave-one-recording-out.
struct RecordingChoice {
    Params params;
    double meanAccuracy = 0.0;  ///< unweighted mean over the left-out recordings
    std::size_t recordings = 0; ///< how many recordings were left out in turn
};

/// The question the between-run protocols ask, asked inside a training side: for each recording
/// among `windows`, a fresh `featureKind` extractor (makeFeatureExtractor) is fitted on the other
/// recordings' windows and every parameterGrid(classifierKind) entry trained on them and scored
/// on the left-out recording. Returns the entry with the best mean accuracy (ties: the earlier).
/// nullopt when `windows` span fewer than two recordings or the grid has a single entry (nothing
/// to choose). Validation blocks carved from the same runs favour weak regularisation, because a
/// run's own blocks share its covariance offset; this choice does not.
[[nodiscard]] Result<std::optional<RecordingChoice>>
chooseParamsByRecordings(const WindowDataset& dataset, std::span<const std::size_t> windows,
                         const std::string& featureKind, const std::string& classifierKind);

/// A decoder's test result on one fold (e.g. one left-out run under protocol e).
struct FoldReport {
    std::string name;     ///< Fold::name, e.g. "leave out R04 (imagined)"
    MetricsWithCi window; ///< that fold's test windows, intervals resampling its blocks
    MetricsWithCi trial;  ///< majority vote per block of that fold
};

/// A decoder's result over all folds of a protocol.
struct DecoderReport {
    std::string name;                      ///< "cae+adaboost-real", "csp+lda-shrinkage", …
    std::string error;                     ///< non-empty when it could not be fitted
    double trainAccuracy = 0.0;            ///< mean over folds
    double validationAccuracy = 0.0;       ///< mean over folds
    MetricsWithCi window;                  ///< pooled test windows of every fold
    MetricsWithCi trial;                   ///< pooled test blocks (majority vote)
    std::vector<std::string> chosenParams; ///< per fold
    std::vector<std::string> chosenBy;     ///< per fold: FoldOutcome::chosenBy
    double microsecondsPerWindow = 0.0;    ///< features + classifier, measured on test windows
    std::size_t modelBytes = 0;            ///< classifier file (+ encoder / spatial filters)
    std::vector<FoldReport> perFold;       ///< one per fold, in fold order
    double meanFoldAccuracy = 0.0;         ///< unweighted mean of perFold window accuracies
};

/// Pools fold outcomes into a report: window-level metrics bootstrap whole blocks (overlapping
/// windows are correlated); trial-level metrics bootstrap trials. Deterministic for `seed`.
[[nodiscard]] DecoderReport poolOutcomes(const std::string& name, const WindowDataset& dataset,
                                         const std::vector<Fold>& folds,
                                         const std::vector<FoldOutcome>& outcomes,
                                         std::size_t bootstrapIterations = 1000,
                                         std::uint64_t seed = 1);

/// An encoder trained on one fold's training side, with that fold's normalisation.
struct FoldEncoder {
    const OnnxEncoder* encoder = nullptr;
    std::vector<float> normMean;
    std::vector<float> normStd;
    std::size_t bytes = 0; ///< size of encoder.onnx
    /// Windows the latent classifiers are fitted on: the blocks of the fold's training side that
    /// the encoder never saw (model.json training.latent_fit). Empty: all of `Fold::train`.
    std::vector<std::size_t> classifierTrain;
};

/// The row of compareDecoders() that chooses a decoder per fold on validation accuracy.
inline constexpr const char* kAutoRow = "auto (nested)";

/// The windows among `candidates` whose blocks a trainer's model.json `training` object lists
/// under latent_fit.classifier_blocks ({file: [block ids]}, i.e. WindowDataset::blockKey), in
/// order. Empty when latent_fit.mode is not "held-out-blocks" (older bundles, or a classifier
/// fitted on the encoder's own training windows). InvalidInput when the mode is held-out-blocks
/// but no candidate lies in a listed block (the bundle was trained on other windows).
[[nodiscard]] Result<std::vector<std::size_t>>
latentClassifierWindows(const nlohmann::json& training, const WindowDataset& dataset,
                        const std::vector<std::size_t>& candidates);

/// Which decoders compareDecoders() fits.
struct CompareOptions {
    std::vector<std::string> latentClassifiers = {"adaboost-real",   "adaboost-discrete",
                                                  "adaboost-gentle", "svm-rbf",
                                                  "dtrees",          "rtrees",
                                                  "logreg-opencv",   "knn",
                                                  "normal-bayes",    "ann-mlp",
                                                  "lda-shrinkage"};
    bool baselines = true; ///< CSP+LDA, tangent space + LR / LDA, MDM
    bool autoRow = true;   ///< add kAutoRow (off for the inner folds that choose it)
    /// Choose the baselines' classifier parameters by chooseParamsByRecordings when a fold's
    /// training side (train + validation) holds two or more recordings; else on validation.
    bool paramsByRecordings = true;
    std::size_t bootstrapIterations = 1000;
    std::uint64_t seed = 1;
};

/// Fits every decoder on every fold of `raw` (windows in µV, not normalised) and pools the test
/// predictions. `encoders` is empty (no CAE rows) or has one entry per fold. Rows: one
/// "cae+<classifier>" per latent classifier, then "csp+lda-shrinkage", "ts+logreg",
/// "ts+lda-shrinkage", "mdm", "fbcsp+lda-shrinkage", "fbts+logreg", then kAutoRow: in every
/// fold one decoder chosen on that fold's training side only, with its test predictions, so
/// that "the best decoder" has a figure that is not picked on the test windows. When the
/// training side (train + validation windows) holds two or more recordings, the choice is made
/// by leave-one-recording-out inside it (every decoder row but the CAE's, which would need an
/// encoder trained per inner fold; the best mean accuracy over the left-out recordings), the
/// same question the outer protocol asks; otherwise by validation accuracy. Ties go to the
/// earlier row. A decoder that fails on a fold gets `error` set (and is not a candidate). The
/// baselines' classifier parameters (the logistic regression's C) are chosen the same way when
/// options.paramsByRecordings is set; the CAE rows' on the validation blocks.
[[nodiscard]] Result<std::vector<DecoderReport>>
compareDecoders(const WindowDataset& raw, const std::vector<Fold>& folds,
                const std::vector<FoldEncoder>& encoders, const CompareOptions& options);

/// {"value": v, "ci95": [low, high]}
[[nodiscard]] nlohmann::json toJson(const Estimate& estimate);
/// accuracy, f1, macro_f1 (each with ci95), confusion, n.
[[nodiscard]] nlohmann::json toJson(const MetricsWithCi& metrics);
[[nodiscard]] nlohmann::json toJson(const DecoderReport& report);
/// "0.612 [0.571, 0.655]"
[[nodiscard]] std::string formatEstimate(const Estimate& estimate);

} // namespace neurohand::engine::model
