// SPDX-License-Identifier: GPL-3.0-or-later
// Power spectral density by Welch's method (Hann window, 50 % overlap, radix-2 FFT).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace neurohand::engine::dsp {

/// One-sided PSD of a real signal.
struct Psd {
    std::vector<double> frequencyHz; ///< bin centres, 0 … rate/2
    std::vector<double> power;       ///< µV²/Hz for µV input

    /// Integral of the PSD over [lowHz, highHz) (bin width × sum), µV².
    [[nodiscard]] double bandPower(double lowHz, double highHz) const;
};

/// Welch PSD with segments of `segmentLength` samples (rounded up to a power of two, at least 8).
/// A signal shorter than one segment uses one zero-padded segment. Pure; any thread.
[[nodiscard]] Psd welchPsd(const float* samples, std::size_t count, double sampleRateHz,
                           std::size_t segmentLength);

/// The same for one row of a matrix.
[[nodiscard]] Psd welchPsd(const Eigen::Ref<const Eigen::RowVectorXf>& row, double sampleRateHz,
                           std::size_t segmentLength);

} // namespace neurohand::engine::dsp
