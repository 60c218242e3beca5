// SPDX-License-Identifier: GPL-3.0-or-later
// Re-centring (Euclidean alignment): windows whitened by the inverse square root of a reference
// covariance of their own recording (offline) or session (online), so that covariance offsets
// between recordings — a re-seated headset, impedances, fatigue — no longer reach the decoder.
// See dsp::RecentreSpec for the stored form and docs/models/default.md for the rule.
#pragma once

#include <neurohand/engine/dsp/artifact_gate.h>
#include <neurohand/engine/dsp/preprocess_config.h>
#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>

#include <Eigen/Core>
#include <span>

namespace neurohand::engine::model {

/// `c` shrunk towards trace/C · I: (1 − s) c + s · trace(c)/C · I.
[[nodiscard]] Eigen::MatrixXd shrunk(const Eigen::MatrixXd& c, double shrinkage);

/// Arithmetic mean of the (unshrunk) spatial covariances of `windows`, then shrunk by
/// `shrinkage`. InvalidInput for no window or windows of different channel counts.
[[nodiscard]] Result<Eigen::MatrixXd> meanCovariance(std::span<const SampleMatrix> windows,
                                                     double shrinkage);

/// The reference of one preprocessed recording (µV, model channels, output rate), without
/// labels: consecutive non-overlapping `windowSec` windows from `skipStartSec` to the end that
/// pass `gate`, their mean covariance shrunk by `shrinkage`. InvalidInput when no window passes.
[[nodiscard]] Result<Eigen::MatrixXd>
recordingReference(const SampleMatrix& processedUv, double rateHz, double windowSec,
                   double skipStartSec, const dsp::ArtifactThresholds& gate, double shrinkage);

/// R^-1/2 of a reference (float, as applied to windows).
[[nodiscard]] Eigen::MatrixXf recentringMatrix(const Eigen::MatrixXd& reference);

/// window ← matrix · window.
void applyRecentring(SampleMatrix& window, const Eigen::MatrixXf& matrix);

/// The online rule of dsp::RecentreSpec: starts at spec.reference, which counts as
/// spec.priorWindows windows; every ungated window's covariance C_n (n = 1, 2, …) then moves the
/// reference by R += w (C_n − R), w = max(1 / (priorWindows + n), hopSec / timeConstantSec)
/// (the second term only when timeConstantSec > 0), unless spec.frozen. A window is whitened
/// with the reference of the windows before it (causal). One owner thread.
class RunningRecentrer {
public:
    RunningRecentrer() = default;
    /// `spec` must be enabled with a channels × channels reference (PreprocessConfig::validate).
    RunningRecentrer(const dsp::RecentreSpec& spec, double hopSec);

    [[nodiscard]] bool enabled() const noexcept { return m_spec.enabled; }
    /// Whitens `window` (µV) in place with the current reference, then (unless frozen) updates
    /// the reference with the window's covariance before whitening.
    void process(SampleMatrix& window);
    [[nodiscard]] const Eigen::MatrixXd& reference() const noexcept { return m_reference; }
    /// Windows that updated the reference so far.
    [[nodiscard]] long long updates() const noexcept { return m_updates; }

private:
    dsp::RecentreSpec m_spec;
    double m_hopSec = 0.125;
    Eigen::MatrixXd m_reference;
    Eigen::MatrixXf m_matrix;
    long long m_updates = 0;
};

} // namespace neurohand::engine::model
