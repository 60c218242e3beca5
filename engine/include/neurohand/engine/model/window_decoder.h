// SPDX-License-Identifier: GPL-3.0-or-later
// Window decoders as bundle classifiers: CSP, Riemannian tangent space or covariance features of
// the preprocessed window + a classifier, trained without libtorch and written as a model bundle
// (features.xml instead of encoder.onnx).
#pragma once

#include <neurohand/engine/data/windows.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/model/metrics.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace neurohand::engine::model {

/// A window decoder by its compare-table name.
struct WindowDecoderSpec {
    std::string name;        ///< "mdm", "csp+lda-shrinkage", "ts+logreg", …
    std::string featureKind; ///< "covariance", "csp", "tangent-space"
    std::string classifier;  ///< a classifierKinds() entry
};

/// "mdm" (covariance + MDM), "csp+<classifier>" (6 CSP log-variances), "ts+<classifier>"
/// (tangent space at the training mean), "fbcsp+<classifier>" (filter-bank CSP with
/// mutual-information selection) or "fbts+<classifier>" (filter-bank tangent space). std::nullopt
/// for any other name (e.g. a plain latent classifier such as "adaboost-real"), InvalidInput when
/// the prefix is right but the classifier is unknown.
[[nodiscard]] Result<std::optional<WindowDecoderSpec>> parseWindowDecoder(std::string_view name);

/// What trainWindowDecoderBundle() needs.
struct WindowDecoderTraining {
    std::vector<std::filesystem::path> data; ///< labelled recordings
    std::string labels = "eegmmidb";         ///< label rule text
    std::filesystem::path out;               ///< bundle folder to create
    bool overwrite = false;
    WindowDecoderSpec decoder;
    double hopSec = 0.25;
    double cueOffsetSec = data::kCueOffsetSec; ///< windows from block onset + this
    /// Re-centre each recording by its own reference (dsp::RecentreSpec); the bundle stores
    /// the mean of the training recordings' references as the online start.
    bool recentre = true;
    double notchHz = 0.0;
    double validationFraction = 0.15; ///< share of blocks held out to choose hyper-parameters
    std::uint64_t seed = 1;
};

/// Outcome of trainWindowDecoderBundle().
struct WindowDecoderReport {
    std::size_t windows = 0;
    std::size_t trainWindows = 0;
    std::size_t validationWindows = 0;
    std::string chosenParams;
    std::string
        chosenBy; ///< how: model::kChosenByRecordings, kChosenByValidation, kChosenByDefault
    double trainAccuracy = 0.0;
    MetricsWithCi validation; ///< held-out blocks of the same files (not an independent test)
    double seconds = 0.0;
};

/// Recordings → preprocessed windows (the CAE's signal path: montage, 250 Hz, 8–40 Hz, 1 s
/// windows) → blocks split into training and validation sides exactly as neurohand-train
/// splits them → feature extractor fitted on the training side → the classifier's parameter
/// grid chosen on validation accuracy → bundle with decoder "features:<kind>". The windows are
/// used in µV, as `compare` feeds its baselines: preprocess.json carries identity normalisation
/// (mean 0, std 1). One progress line per stage to `log`. InvalidInput for bad input (labels,
/// files, too few windows per class, an existing `out` without `overwrite`); nothing is left at
/// `out` on failure.
[[nodiscard]] Result<WindowDecoderReport>
trainWindowDecoderBundle(const WindowDecoderTraining& training, std::ostream& log);

} // namespace neurohand::engine::model
