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
    /// Feature count it was trained on (0 before fit).
    [[nodiscard]] virtual int dims() const noexcept = 0;
    /// Writes the trained model to `path` (OpenCV FileStorage, format by extension: .xml, .yml).
    [[nodiscard]] virtual Result<void> save(const std::filesystem::path& path) const = 0;

    /// Predicts every row.
    [[nodiscard]] std::vector<int> predictAll(const FeatureMatrix& features) const;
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

} // namespace neurohand::engine::model
