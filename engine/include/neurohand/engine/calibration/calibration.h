// SPDX-License-Identifier: GPL-3.0-or-later
// Per-patient calibration: from a short cue-driven recording, re-fit the ICA cleaning matrix,
// cross-validate candidate decoders (a classifier on the latents of the bundle's unchanged CAE
// encoder, and window decoders such as tangent space + logistic regression or MDM) on the same
// windows and folds, keep the best, measure it beside the base decoder, and write a calibrated
// bundle with the winner.
#pragma once

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/data/windows.h>
#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/metrics.h>
#include <neurohand/engine/realtime/decision_policy.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace neurohand::engine::calibration {

/// CalibrationOptions::decoders entry: the base bundle's CAE encoder with a fresh classifier of
/// CalibrationOptions::classifierKind (empty = the base's kind) fitted on its latents.
inline constexpr const char* kBaseCandidate = "base";
/// CalibrationOptions::decoders entry: like "base", but on the base bundle's own chain (without
/// this recording's ICA) — the base model as it was trained; the calibrated bundle then keeps
/// the base's ICA setting. The same as "base" when the ICA is not re-fitted.
inline constexpr const char* kBaseNoIcaCandidate = "base-no-ica";
/// CalibrationOptions::decoders entry expanding to autoCandidates().
inline constexpr const char* kAutoCandidate = "auto";

/// What "auto" expands to, in tie-break order: the base decoder re-fitted (CAE latents +
/// classifier, or the base's window decoder) on this recording's ICA chain and on the base's
/// chain, Riemannian tangent space + logistic regression, minimum distance to the Riemannian
/// mean, filter-bank CSP + shrinkage LDA, filter-bank tangent space + logistic regression.
[[nodiscard]] std::vector<std::string> autoCandidates();

/// Expands and checks CalibrationOptions::decoders: "auto" → autoCandidates(); "base"; window
/// decoders by model::parseWindowDecoder() name ("mdm", "ts+<classifier>", "csp+<classifier>").
/// Duplicates are dropped; "base" (when present) moves to the front, the rest keep their order.
/// InvalidInput naming the entry for an empty list or an unknown name. Pure, any thread.
[[nodiscard]] Result<std::vector<std::string>>
resolveCandidates(const std::vector<std::string>& decoders);

/// How the Trial objective replays the online policy.
struct PolicyReplay {
    double smoothingSec = DecisionPolicyConfig{}.smoothingSec;
    double dwellSec = DecisionPolicyConfig{}.minDwellSec;
    double refractorySec = DecisionPolicyConfig{}.refractorySec;
    double cueHoldSec = DecisionPolicyConfig{}.cueHoldSec;
    double scoreDelaySec = 1.5; ///< a trial is scored from cue + this (TrialTracker)
    /// The cue lies this long before a trial's first window (TrialSequence::onsetSec is the
    /// first window's start: cue + CalibrationOptions::cueOffsetSec).
    double cueOffsetSec = data::kCueOffsetSec;
    double minBand = 0.05; ///< on - off of every candidate (some hysteresis is kept)
};

/// How calibration cuts windows, fits and measures.
struct CalibrationOptions {
    double windowSec = 1.0; ///< must equal the bundle's window (samples / target rate)
    double hopSec = 0.125;  ///< overlapping windows inside each cue block
    /// Windows start from cue onset + this (data::WindowOptions::cueOffsetSec); the online
    /// trial scorer's rule (scoreDelaySec = cue offset + window).
    double cueOffsetSec = data::kCueOffsetSec;
    int folds = 5;              ///< grouped k-fold over trials (lowered to the trials of the
                                ///< smaller class when there are fewer, never below 2)
    bool refitIca = true;       ///< fit FastICA on this recording; false = keep the base matrix
    std::string classifierKind; ///< "base" candidate's kind; empty = the base bundle's kind
    /// Decoder candidates (see resolveCandidates()). Each is cross-validated with the same
    /// grouped folds on the same windows (same preprocessing and ICA); the one with the highest
    /// window CV accuracy wins (ties: the earlier in resolved order, "base" first), is fitted on
    /// all windows and written. {"base"} alone is the pre-selection behaviour: the CAE kept,
    /// only its classifier re-fitted. Window decoders see the band-passed µV windows (identity
    /// normalisation, as neurohand-cli train writes them), the CAE the base normalisation.
    std::vector<std::string> decoders = {kAutoCandidate};
    std::uint64_t seed = 1; ///< folds and bootstrap
    int bootstrap = 2000;   ///< bootstrap resamples for the 95 % intervals
    bool overwrite = false; ///< replace an existing output bundle
    /// When given and set (from any thread), calibrateBundle stops at its next candidate or
    /// fold and returns Cancelled without writing anything: a session that ends during the fit
    /// does not wait for it, and leaves no bundle that no calibration record points at.
    const std::atomic<bool>* cancel = nullptr;
    /// Time constant (s) of the exponential smoothing applied, per trial and in window order, to
    /// the out-of-fold p(move) before the decision threshold is chosen; the online policy's
    /// default (DecisionPolicyConfig::smoothingSec) so the choice sees what the policy sees.
    /// 0 = choose on the raw per-window probabilities.
    double decisionSmoothingSec = DecisionPolicyConfig{}.smoothingSec;
    /// Window objective only: half-width of the hysteresis band around the chosen threshold,
    /// on = t + margin, off = t - margin (the policy's default band, 0.6 / 0.4 around 0.5).
    /// The Trial objective searches on and off separately.
    double decisionMargin = 0.1;
    /// What the on/off thresholds maximise.
    enum class DecisionObjective {
        /// Balanced accuracy of the smoothed out-of-fold p(move) per window
        /// (chooseDecisionThreshold). Measured on the simulated EPOC+: it does not lower the
        /// online false-positive rate, which comes from moves carried over into rest trials.
        Window,
        /// Balanced accuracy of trial outcomes of the online policy replayed over the
        /// calibration trials without a reset (chooseTrialDecisionThreshold). The default.
        Trial,
    };
    DecisionObjective decisionObjective = DecisionObjective::Trial;
    /// The policy's minimum dwell (Trial objective).
    double decisionDwellSec = DecisionPolicyConfig{}.minDwellSec;
    /// The policy's refractory period (Trial objective).
    double decisionRefractorySec = DecisionPolicyConfig{}.refractorySec;
    /// Trials scored from block onset + this (Trial objective; PolicyReplay::scoreDelaySec).
    double decisionScoreDelaySec = PolicyReplay{}.scoreDelaySec;
};

/// The per-patient decision thresholds learned from the cross-validated out-of-fold p(move) of
/// every calibration window (each predicted by the fold that did not train on its trial),
/// smoothed like the online policy does (CalibrationOptions::decisionSmoothingSec).
/// Window objective: t maximises window balanced accuracy (mean of TPR and TNR, move iff
/// smoothed p >= t) over the grid 0.05, 0.055, ..., 0.95, ties to the t closest to 0.5, and
/// on/off = t -/+ margin. Trial objective: see chooseTrialDecisionThreshold().
struct DecisionThresholds {
    double threshold = 0.5;              ///< the chosen t (Trial: (on + off) / 2)
    double onThreshold = 0.6;            ///< what DecisionPolicyConfig::onThreshold becomes
    double offThreshold = 0.4;           ///< what DecisionPolicyConfig::offThreshold becomes
    double balancedAccuracyCv = 0.0;     ///< out-of-fold balanced accuracy at t
    double balancedAccuracyAtHalf = 0.0; ///< out-of-fold balanced accuracy at the fixed 0.5
    double truePositiveRateCv = 0.0;     ///< out-of-fold TPR at t
    double trueNegativeRateCv = 0.0;     ///< out-of-fold TNR at t
    double smoothingSec = 0.0;           ///< smoothing applied before the choice
    double margin = 0.0;                 ///< half-width of the hysteresis band
    std::string objective = "window";    ///< "window" or "trial" (CalibrationOptions)
    /// Trial objective (chooseTrialDecisionThreshold): the policy replayed over the calibration
    /// trials' out-of-fold sequences; balanced accuracy of trials firing vs their cue at the
    /// chosen on/off and at the policy's default 0.6 / 0.4; TPR and FPR at the chosen pair.
    /// -1 when not computed (Window objective).
    double trialBalancedAccuracyCv = -1.0;
    double trialBalancedAccuracyAtDefault = -1.0;
    double trialTruePositiveRateCv = -1.0;
    double trialFalsePositiveRateCv = -1.0;
};

/// One calibration trial's out-of-fold sequence for chooseTrialDecisionThreshold().
struct TrialSequence {
    int label = 0;                   ///< 0 rest, 1 move
    double onsetSec = 0.0;           ///< start of its first window (cue + cue offset)
    std::vector<double> timeSec;     ///< decision time (window end), increasing
    std::vector<double> probability; ///< raw out-of-fold p(move) per window
};

/// The Trial objective: replays the realtime DecisionPolicy itself (exponential smoothing,
/// on/off hysteresis, minimum dwell, refractory period, cue hold) over all `trials` in onset
/// order with the live session's reset at every cue (DecisionPolicy::resetAtCue), and scores
/// each trial like TrialTracker: it fires when a move decision falls at or after cue +
/// scoreDelaySec. Searches on and off
/// independently on the grid 0.05, 0.06, ..., 0.95 with off <= on - minBand and maximises the
/// balanced accuracy of firing vs the cue. Of the pairs that reach it, the one deepest inside
/// that best region is taken: the largest distance (Chebyshev, in grid steps) to a scored pair
/// that does worse, so that a few calibration trials that many thresholds separate do not push
/// the choice to the edge where new trials begin to fail; remaining ties go to the pair
/// closest (Euclidean) to the policy's default 0.6 / 0.4. threshold = (on + off) / 2 and margin =
/// (on - off) / 2 are reported. Needs a trial of each class (else the default band). Pure, any
/// thread.
[[nodiscard]] DecisionThresholds
chooseTrialDecisionThreshold(const std::vector<TrialSequence>& trials,
                             const PolicyReplay& replay = {});

/// Chooses the threshold (see DecisionThresholds) from `probabilities` (p(move) per window) and
/// `labels` (0 rest, 1 move), both the same length with at least one window of each class;
/// otherwise the result keeps t = 0.5 with the margin around it. Pure, any thread.
[[nodiscard]] DecisionThresholds chooseDecisionThreshold(const std::vector<double>& probabilities,
                                                         const std::vector<int>& labels,
                                                         double margin = 0.1);

/// One decoder candidate's cross-validation (same windows and folds for every candidate).
struct CandidateScore {
    std::string name;              ///< "base", "ts+logreg", "mdm", ...
    std::string decoder;           ///< model.json "decoder" it writes: "cae" or "features:<kind>"
    std::string classifierKind;    ///< the classifier fitted on its features / latents
    model::Estimate accuracy;      ///< window-level grouped k-fold CV, 95 % trial bootstrap
    model::Estimate trialAccuracy; ///< majority vote per trial
    model::MetricsWithCi window;   ///< full window-level metrics
};

/// One calibration window as the chosen decoder scored it.
struct CalibrationWindow {
    int trial = 0;          ///< WindowDataset group (cue block)
    double onsetSec = 0.0;  ///< window start in the recording
    int label = 0;          ///< 0 rest, 1 move
    double outOfFold = 0.5; ///< p(move) of the fold model that did not train on its trial
    double fitted = 0.5;    ///< p(move) of the written model (fitted on every window)
};

/// What calibration found. Accuracies are WINDOW-level over every window of the recording
/// (each predicted once, by the model of the fold whose test side holds its trial), with a 95 %
/// percentile-bootstrap interval that resamples whole trials (overlapping windows of a trial are
/// correlated). The trial-level figures take a majority vote per trial and bootstrap trials.
/// The calibrated figures are NESTED: in every outer fold the decoder and the thresholds are
/// chosen on inner folds of its training side only, so neither the choice nor the thresholds
/// saw the trials they are scored on. The written model is chosen the same way on all trials.
struct CalibrationResult {
    std::string recordingPath; ///< Recording::path ("" for in-memory data)
    std::string labelRule;     ///< the rule's name
    double windowSec = 0.0;
    double hopSec = 0.0;
    int trialsRest = 0; ///< cue blocks with at least one usable window
    int trialsMove = 0;
    std::size_t windowsRest = 0; ///< usable windows (passed the artifact gate)
    std::size_t windowsMove = 0;
    std::size_t windowsGated = 0;           ///< rejected by the artifact gate (either chain)
    int folds = 0;                          ///< folds actually used
    std::string classifierKind;             ///< the chosen candidate's classifier
    std::string decoder;                    ///< the chosen candidate's model.json decoder
    std::string chosen;                     ///< the chosen candidate's name
    std::vector<CandidateScore> candidates; ///< every candidate, in resolved order
    /// Every usable window in dataset order, scored by the chosen decoder (not in toJson()).
    std::vector<CalibrationWindow> windows;
    model::Estimate calibratedAccuracy;      ///< the chosen candidate's CV, window level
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
    /// Nested cross-validation: how often each candidate was chosen by the inner folds of an
    /// outer fold (calibratedAccuracy and the decision's trial figures come from those outer
    /// folds; `candidates` hold each candidate's plain CV, not corrected for the choice).
    std::map<std::string, int> nestedChoices;
    /// The per-patient online thresholds (from the chosen candidate's out-of-fold p(move)),
    /// stored in model.json as
    /// training.calibration.decision {"threshold", "on_threshold", "off_threshold",
    /// "balanced_accuracy_cv", "balanced_accuracy_at_0_5_cv", ...}; read back by
    /// engine::decoderConfigFor().
    DecisionThresholds decision;

    /// The "calibration" object stored in the calibrated bundle's model.json.
    [[nodiscard]] nlohmann::json toJson() const;
};

/// Calibrates `base` on `recording` (the source's raw channels in µV at the source rate, one
/// Event per cue block labelled so that `rule` maps it to rest or move; e.g. rule
/// "rest=rest,move=move" for the simulated headset, "eegmmidb" for a PhysioNet file):
/// the bundle's montage / resampling / band-pass → (refitIca) FastICA on this recording's
/// montaged channels with automatic eye/muscle/flat labelling → windows per cue block, gated →
/// grouped k-fold CV of every decoder candidate (options.decoders) on the same folds: "base" =
/// the base normalisation → the base encoder's latents → a fresh classifier of the kind; a
/// window decoder = its feature extractor and classifier fitted on each fold's training side of
/// the µV windows → the best candidate fitted on all windows (the base classifier is also scored
/// unchanged on the same windows) → writeBundle() at `outBundle`. A CAE winner: the same
/// encoder.onnx and fp16 copy, the new classifier, the new preprocess.json, model.json = the
/// base's; a window-decoder winner: features.xml + classifier.xml, decoder "features:<kind>",
/// preprocess.json = the base's chain with this ICA and identity normalisation (like
/// neurohand-cli train). Either way `training.calibration` (every candidate's CV and the
/// choice), the calibration CV in `metrics`, and the recording appended to `training_files`.
/// Written atomically.
///
/// Errors: InvalidInput with a clear detail for fewer than 2 usable trials of a class (the counts
/// per class found), a recording lacking a model channel (named), windows too few for the folds,
/// an ICA that cannot be fitted (e.g. under 20 s of data), a window length that is not the
/// bundle's, an unknown classifier kind or decoder candidate; Io when the bundle cannot be written.
/// Pure apart from the output folder; any thread (one call per bundle object at a time). Cost:
/// seconds (ICA + encoding every window once + (folds+1) fits per candidate).
[[nodiscard]] Result<CalibrationResult> calibrateBundle(const model::ModelBundle& base,
                                                        const Recording& recording,
                                                        const data::LabelRule& rule,
                                                        const CalibrationOptions& options,
                                                        const std::filesystem::path& outBundle);

} // namespace neurohand::engine::calibration
