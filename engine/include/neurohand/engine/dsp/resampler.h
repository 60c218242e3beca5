// SPDX-License-Identifier: GPL-3.0-or-later
// Rational polyphase resampling with a Kaiser-windowed anti-alias low-pass.
#pragma once

#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <cstdint>
#include <vector>

namespace neurohand::engine::dsp {

/// Streaming resampler from `inputRateHz` to `outputRateHz` by L/M = out/in (reduced fraction).
/// Output sample j is the sample at time j / outputRateHz of the FIR-filtered upsampled input,
/// using input samples up to index floor(j·M/L) only (causal). After N input samples exactly
/// ceil(N·L/M) outputs have been produced, whatever the block sizes were, so streaming and
/// whole-file resampling give identical samples.
/// The anti-alias filter passes up to 0.4·min(in, out) and stops (≥ 60 dB) from 0.5·min(in, out).
/// Not thread-safe; one owner thread.
class PolyphaseResampler {
public:
    /// Errors: a rate <= 0 or not finite, a rate that is not a whole number of Hz (up to 1e-6),
    /// L or M above 10000 after reduction, channelCount < 1.
    [[nodiscard]] static Result<PolyphaseResampler> create(double inputRateHz, double outputRateHz,
                                                           int channelCount);

    /// Resamples `in` (channelCount() rows) into `out` (resized to channelCount() × produced).
    void process(const SampleMatrix& in, SampleMatrix& out);
    /// Clears the history (as if freshly created).
    void reset();

    [[nodiscard]] int upFactor() const noexcept { return m_up; }
    [[nodiscard]] int downFactor() const noexcept { return m_down; }
    [[nodiscard]] int tapsPerPhase() const noexcept { return m_tapsPerPhase; }
    [[nodiscard]] int channelCount() const noexcept { return m_channels; }
    /// Group delay of the anti-alias filter, in seconds.
    [[nodiscard]] double delaySec() const noexcept { return m_delaySec; }
    /// Output samples a signal of `inputSamples` samples yields: ceil(N·L/M).
    [[nodiscard]] std::int64_t outputCountFor(std::int64_t inputSamples) const noexcept;

private:
    int m_up = 1;
    int m_down = 1;
    int m_tapsPerPhase = 1;
    int m_channels = 0;
    double m_delaySec = 0.0;
    std::vector<float> m_phases;    ///< L × P, each phase reversed so it dots forward history
    std::vector<float> m_history;   ///< channels × (P − 1): the input tail between calls
    std::vector<float> m_work;      ///< channels × (P − 1 + block), grown on demand
    std::int64_t m_inputCount = 0;  ///< input samples seen
    std::int64_t m_outputCount = 0; ///< output samples produced
};

} // namespace neurohand::engine::dsp
