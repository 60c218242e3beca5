// SPDX-License-Identifier: GPL-3.0-or-later
// The preprocessing a model was trained with; stored as preprocess.json in the model bundle.
#pragma once

#include "neurohand/engine/dsp/montage.h"
#include "neurohand/engine/error.h"

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace neurohand::engine::dsp {

/// Butterworth band-pass specification (edges in Hz, prototype order: order 4 = 4 biquads).
struct BandPassSpec {
    double lowHz = 8.0;
    double highHz = 40.0;
    int order = 4;

    friend bool operator==(const BandPassSpec&, const BandPassSpec&) = default;
};

/// Re-centring (Euclidean alignment, He & Wu 2020): every window x (channels × samples, µV, after
/// the artifact gate) becomes R^-1/2 · x, where R is a reference covariance of the same
/// recording or session, so that each recording's covariances are centred on the identity and a
/// re-seated headset, other impedances or another day no longer shift them. Offline (training,
/// evaluation, calibration) R is estimated from the recording itself without labels
/// (model::recordingReference); online it starts at `reference` and follows the session by the
/// running rule of model::RunningRecentrer. Applied before the normalisation.
struct RecentreSpec {
    bool enabled = false;
    /// Starting reference (channels × channels, SPD) for the online decoder: the calibration
    /// recording's, or for a trained bundle the mean of its training recordings'.
    Eigen::MatrixXd reference;
    /// Shrinkage of every reference towards trace/C · I (keeps an ICA-cleaned, rank-deficient
    /// reference invertible).
    double shrinkage = 0.05;
    /// Online rule: the stored reference counts as this many windows; window n of the session
    /// updates R += w (C_n − R) with w = max(1 / (priorWindows + n), hop / timeConstantSec).
    int priorWindows = 16;
    /// Online rule: forgetting time constant (s) once the running mean has settled;
    /// 0 = never forget (a plain running mean).
    double timeConstantSec = 120.0;
    /// Online rule off: the stored reference is used unchanged.
    bool frozen = false;

    friend bool operator==(const RecentreSpec&, const RecentreSpec&) = default;
};

/// Everything the Preprocessor needs, identical for training and the online session.
/// Chain: montage → resample to targetRateHz → band-pass → optional notch → optional ICA
/// cleaning matrix → optional per-channel normalisation (x − mean) / std.
struct PreprocessConfig {
    /// Montage target, in output row order.
    std::vector<std::string> channelLabels = kModelChannels;
    /// Rate of the data the model was trained on (informational; 0 = unknown). The
    /// Preprocessor accepts any source rate and resamples it.
    double inputRateHz = 0.0;
    /// Output rate (250 Hz: a 1 s window = 250 samples).
    double targetRateHz = 250.0;
    BandPassSpec bandPass;
    /// Mains notch centre (50 or 60 Hz); 0 = no notch.
    double notchHz = 0.0;
    /// Quality factor of the notch (centre / −3 dB width).
    double notchQ = 30.0;
    /// Spatial cleaning matrix C (channels × channels), applied as y = C·x per sample; empty
    /// (0×0) = no ICA cleaning. Made by dsp::fitIca().
    Eigen::MatrixXf icaCleaning;
    /// Per-channel normalisation filled by the model trainer; both empty = none, else one entry
    /// per channel, std > 0.
    std::vector<float> normMean;
    std::vector<float> normStd;
    /// Window re-centring (not part of the streaming Preprocessor: applied per window by the
    /// decoder and by model::loadLabelledWindows).
    RecentreSpec recentre;

    /// JSON object with keys "channels", "input_rate_hz", "target_rate_hz",
    /// "band_pass" {"low_hz","high_hz","order"}, "notch_hz", "notch_q", "ica_cleaning"
    /// (array of rows, or null), "norm_mean", "norm_std", "recentre" (null, or {"method":
    /// "euclidean", "reference": rows, "shrinkage", "prior_windows", "time_constant_sec",
    /// "frozen"}; absent = off), plus "version": 1.
    [[nodiscard]] nlohmann::json toJson() const;
    /// Parses and validates (InvalidInput naming the field: missing keys, wrong types, rates
    /// <= 0, band outside (0, rate/2), order outside 1..8, matrix not channels × channels,
    /// non-finite numbers, normalisation sizes, std <= 0).
    [[nodiscard]] static Result<PreprocessConfig> fromJson(const nlohmann::json& json);
    /// The same checks as fromJson() on an in-memory config.
    [[nodiscard]] Result<void> validate() const;
};

} // namespace neurohand::engine::dsp
