// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>

#include <Eigen/Dense>
#include <filesystem>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace neurohand::engine {

/// The spatial covariance of one frequency band of resting scalp EEG.
struct EegBandProfile {
    double lowHz = 0.0;
    double highHz = 0.0;
    /// channels × channels covariance (µV²) of the signal after a Butterworth band-pass
    /// [lowHz, highHz] of EegProfileOptions::order: per-channel band power on the diagonal,
    /// the coupling of neighbouring electrodes (volume conduction, reference) off it.
    Eigen::MatrixXd covarianceUv2;
};

/// Measured second-order statistics of real resting EEG at a set of electrodes: what the
/// simulated headset's background is synthesised from (band by band, with the measured
/// amplitude, spectrum and spatial correlation). Value type.
struct EegProfile {
    std::vector<std::string> channels; ///< electrode labels, row order of every covariance
    std::vector<EegBandProfile> bands; ///< ascending, adjacent bands
    std::string source;                ///< what it was measured on (files, intervals)
    double seconds = 0.0;              ///< amount of EEG the estimate used
    int filterOrder = 2;               ///< Butterworth prototype order of the band-passes
};

/// How a profile is measured.
struct EegProfileOptions {
    std::vector<std::pair<double, double>> bands = {{1.0, 4.0},   {4.0, 8.0},   {8.0, 10.0},
                                                    {10.0, 13.0}, {13.0, 20.0}, {20.0, 30.0},
                                                    {30.0, 45.0}};
    int order = 2;                     ///< Butterworth prototype order of each band-pass
    std::set<std::string> restLabels;  ///< intervals used: events with these labels (all of
                                       ///< the recording when empty or when none matches)
    double skipSec = 2.0;              ///< the first seconds of every recording are skipped
    double maxAbsUv = 150.0;           ///< 1-s segments with |broadband| above this are left out
    std::vector<std::string> channels; ///< electrodes to measure (the montage's labels)
};

/// Estimates a profile from real recordings (each must contain every electrode of
/// options.channels, matched with dsp::canonicalLabel). Pure; any thread.
/// Errors (InvalidInput): no recording, a missing electrode, a band outside (0, rate/2) of a
/// recording, no usable second of EEG.
[[nodiscard]] Result<EegProfile> estimateEegProfile(std::span<const Recording> recordings,
                                                    const EegProfileOptions& options);

/// JSON text of a profile (format "neurohand-eeg-profile" version 1).
[[nodiscard]] std::string eegProfileToJson(const EegProfile& profile);
/// Parses that JSON. Errors (InvalidInput) name the field: bad JSON, a covariance that is not
/// channels × channels, not symmetric or not positive semi-definite, bands not
/// ascending.
[[nodiscard]] Result<EegProfile> eegProfileFromJson(const std::string& text);
/// Reads a profile file. Errors: Io naming the file, or as eegProfileFromJson.
[[nodiscard]] Result<EegProfile> loadEegProfile(const std::filesystem::path& file);

/// The profile shipped with NeuroHand (resources/simulator/eegmmidb-s001-epoc.json, compiled
/// in): the 14 EPOC+ electrodes measured on PhysioNet eegmmidb subject S001 at rest (see
/// docs/realtime-simulator.md). Parsed once; any thread.
[[nodiscard]] std::shared_ptr<const EegProfile> defaultEegProfile();

} // namespace neurohand::engine
