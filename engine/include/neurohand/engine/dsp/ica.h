// SPDX-License-Identifier: GPL-3.0-or-later
// ICA artifact removal: PCA whitening + symmetric FastICA (log-cosh), fixed seed, automatic
// labelling of artifact components, and the resulting channels × channels cleaning matrix.
#pragma once

#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace neurohand::engine::dsp {

/// What a component is judged to be.
enum class ComponentKind { Brain, Eye, Muscle, Cardiac, FlatOrNoisy };

/// "brain", "eye", "muscle", "cardiac", "flat-or-noisy".
[[nodiscard]] const char* toString(ComponentKind kind) noexcept;

/// Fitting and labelling parameters. Thresholds are on the component's features below.
struct IcaOptions {
    unsigned seed = 20240601; ///< FastICA start matrix (same seed, same data → same result)
    int maxIterations = 400;
    double tolerance = 1e-5; ///< convergence: max |1 − |⟨wᵢ_new, wᵢ_old⟩||
    double fitLowHz = 1.0;   ///< data are band-passed (zero-phase) to this band for fitting
    double fitHighHz = 45.0;
    int decimate = 1; ///< fit on every n-th sample (speed; 1 = all)

    /// Eye: frontal share of the topography ≥ eyeMinFrontalShare and ≥ eyeMinLowFraction of
    /// the 1–45 Hz power below 4 Hz.
    double eyeMinFrontalShare = 0.5;
    double eyeMinLowFraction = 0.5;
    /// Muscle: log-log PSD slope over 20–45 Hz ≥ muscleMinSlope and ≥ muscleMinHighFraction of
    /// the 1–45 Hz power above 20 Hz.
    double muscleMinSlope = -0.5;
    double muscleMinHighFraction = 0.35;
    /// Cardiac: autocorrelation peak at 0.5–1.5 s lag (40–120 bpm) ≥ cardiacMinAutocorr and
    /// excess kurtosis ≥ cardiacMinKurtosis (sharp QRS peaks).
    double cardiacMinAutocorr = 0.4;
    double cardiacMinKurtosis = 3.0;
    /// Flat or noisy: variance share < flatMaxVarianceShare, or excess kurtosis > noisyMinKurtosis,
    /// or one channel holding ≥ singleChannelShare of the topography.
    double flatMaxVarianceShare = 1e-4;
    double noisyMinKurtosis = 25.0;
    double singleChannelShare = 0.9;
};

/// One independent component with the features its label was decided on.
struct IcaComponent {
    ComponentKind kind = ComponentKind::Brain;
    std::string reason;           ///< why, with the numbers, e.g. "eye: frontal share 0.81 …"
    Eigen::VectorXf topography;   ///< mixing column (channel weights, µV per unit source)
    double varianceShare = 0.0;   ///< share of the total back-projected channel variance
    double frontalShare = 0.0;    ///< Σ topography² on frontal channels / Σ topography²
    double lowFraction = 0.0;     ///< power 1–4 Hz / power 1–45 Hz
    double highFraction = 0.0;    ///< power 20–45 Hz / power 1–45 Hz
    double highSlope = 0.0;       ///< log10 PSD vs log10 f slope over 20–45 Hz
    double cardiacAutocorr = 0.0; ///< max autocorrelation at 0.5–1.5 s
    double kurtosis = 0.0;        ///< excess kurtosis of the source
    double maxChannelShare = 0.0; ///< largest single-channel share of topography²
};

/// A fitted decomposition.
struct IcaModel {
    std::vector<std::string> channelLabels;
    Eigen::MatrixXf unmixing; ///< components × channels (applied to centred data)
    Eigen::MatrixXf mixing;   ///< channels × components
    Eigen::VectorXf channelMean;
    std::vector<IcaComponent> components; ///< sorted by descending varianceShare
    int iterations = 0;
    bool converged = false;

    /// Indices of components whose kind is not Brain.
    [[nodiscard]] std::vector<int> artifactComponents() const;
    /// C = I − A[:, removed]·W[removed, :] (channels × channels): y = C·x removes the given
    /// components and keeps the rest exactly.
    [[nodiscard]] Eigen::MatrixXf cleaningMatrix(const std::vector<int>& removed) const;
    /// cleaningMatrix(artifactComponents()).
    [[nodiscard]] Eigen::MatrixXf cleaningMatrix() const;
};

/// The cleaning matrix goes into PreprocessConfig::icaCleaning; the Preprocessor applies it after
/// the band-pass. A spatial matrix commutes with a temporal filter applied identically to every
/// channel, so fitting on 1–45 Hz data and applying after 8–40 Hz is the same linear operation.
///
/// Fits ICA on `data` (channels × samples, µV, not yet band-passed; typically the 12 montaged
/// channels of calibration or training recordings) at `sampleRateHz`, then labels components.
/// Frontal channels are those whose canonical label starts with FP, AF or F but not FC/FT.
/// Errors (InvalidInput): fewer than 2 channels, labels not matching rows, fewer than 20 s of
/// data, non-finite samples, rank-deficient data (a channel that is a copy or a combination of
/// others, or flat).
/// Deterministic for a given seed; pure (any thread). Cost: O(iterations · channels² · samples).
[[nodiscard]] Result<IcaModel> fitIca(const SampleMatrix& data,
                                      const std::vector<std::string>& channelLabels,
                                      double sampleRateHz, const IcaOptions& options = {});

} // namespace neurohand::engine::dsp
