// SPDX-License-Identifier: GPL-3.0-or-later
// Per-patient calibration: from a short cue-driven recording, re-fit the ICA cleaning matrix and
// the classifier on the latents of the bundle's (unchanged) CAE encoder, measure both the
// calibrated and the base decoder on the same windows, and write a calibrated bundle.
#pragma once

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/metrics.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace neurohand::engine::calibration {

/// How calibration cuts windows, fits and measures.
struct CalibrationOptions {
    double windowSec = 1.0;     ///< must equal the bundle's window (samples / target rate)
    double hopSec = 0.125;      ///< overlapping windows inside each cue block
    int folds = 5;              ///< grouped k-fold over trials (lowered to the trials of the
                                ///< smaller class when there are fewer, never below 2)
    bool refitIca = true;       ///< fit FastICA on this recording; false = keep the base matrix
    std::string classifierKind; ///< empty = the base bundle's kind (see model::classifierKinds)
    std::uint64_t seed = 1;     ///< folds and bootstrap
    int bootstrap = 2000;       ///< bootstrap resamples for the 95 % intervals
    bool overwrite = false;     ///< replace an existing output bundle
};

/// What calibration found. Accuracies are WINDOW-level over every window of the recording
/// (each predicted once, by the model of the fold whose test side holds its trial), with a 95 %
/// percentile-bootstrap interval that resamples whole trials (overlapping windows of a trial are
/// correlated). The trial-level figures take a majority vote per trial and bootstrap trials.
struct CalibrationResult {
    std::string recordingPath; ///< Recording::path ("" for in-memory data)
    std::string labelRule;     ///< the rule's name
    double windowSec = 0.0;
    double hopSec = 0.0;
    int trialsRest = 0; ///< cue blocks with at least one usable window
    int trialsMove = 0;
    std::size_t windowsRest = 0; ///< usable windows (passed the artifact gate)
    std::size_t windowsMove = 0;
    std::size_t windowsGated = 0; ///< rejected by the artifact gate (either chain)
    int folds = 0;                ///< folds actually used
    std::string classifierKind;
    model::Estimate calibratedAccuracy;      ///< grouped k-fold CV, window level
    model::Estimate baseAccuracy;            ///< the base bundle unchanged, same windows
    model::Estimate calibratedTrialAccuracy; ///< majority vote per trial
    model::Estimate baseTrialAccuracy;
    model::MetricsWithCi calibratedWindow; ///< full window-level metrics (F1, confusion)
    model::MetricsWithCi baseWindow;
    std::vector<int> icaComponentsRemoved;        ///< indices into the fitted ICA (by variance)
    std::vector<std::string> icaComponentReasons; ///< one per removed component
    bool icaRefitted = false;
    std::string recordingSha256;     ///< of the file, or of the samples for in-memory data
    std::string baseModelJsonSha256; ///< of the base bundle's model.json
    std::filesystem::path bundle;    ///< the calibrated bundle written
    std::string createdUtc;          ///< ISO 8601
    double seconds = 0.0;            ///< wall time of calibrateBundle() up to the write

    /// The "calibration" object stored in the calibrated bundle's model.json.
    [[nodiscard]] nlohmann::json toJson() const;
};

/// Calibrates `base` on `recording` (the source's raw channels in µV at the source rate, one
/// Event per cue block labelled so that `rule` maps it to rest or move; e.g. rule
/// "rest=rest,move=move" for the simulated headset, "eegmmidb" for a PhysioNet file):
/// the bundle's montage / resampling / band-pass → (refitIca) FastICA on this recording's
/// montaged channels with automatic eye/muscle/flat labelling → windows per cue block, gated →
/// the base normalisation → the base encoder's latents → grouped k-fold CV of a fresh classifier
/// of the kind, and the base classifier on the same windows → a classifier fitted on all windows
/// → writeBundle() at `outBundle` (same encoder.onnx and fp16 copy, the new classifier, the new
/// preprocess.json, model.json = the base's plus `training.calibration`, the calibration CV in
/// `metrics`, and the recording appended to `training_files`). Written atomically.
///
/// Errors: InvalidInput with a clear detail for fewer than 2 usable trials of a class (the counts
/// per class found), a recording lacking a model channel (named), windows too few for the folds,
/// an ICA that cannot be fitted (e.g. under 20 s of data), a window length that is not the
/// bundle's, an unknown classifier kind; Io when the bundle cannot be written. Pure apart from
/// the output folder; any thread (one call per bundle object at a time). Cost: seconds (ICA +
/// encoding every window once + folds+1 classifier fits).
[[nodiscard]] Result<CalibrationResult> calibrateBundle(const model::ModelBundle& base,
                                                        const Recording& recording,
                                                        const data::LabelRule& rule,
                                                        const CalibrationOptions& options,
                                                        const std::filesystem::path& outBundle);

} // namespace neurohand::engine::calibration
