// SPDX-License-Identifier: GPL-3.0-or-later
// IIR filters as cascades of second-order sections: Butterworth band-pass and a mains notch,
// designed in code for any sample rate.
#pragma once

#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <complex>
#include <vector>

namespace neurohand::engine::dsp {

/// One biquad: H(z) = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²).
struct Biquad {
    double b0 = 1.0, b1 = 0.0, b2 = 0.0;
    double a1 = 0.0, a2 = 0.0;
};

/// A cascade of biquads (the filter's coefficients only; state lives in SosFilter).
struct SosCascade {
    std::vector<Biquad> sections;

    /// Complex frequency response at `frequencyHz` for sample rate `sampleRateHz`.
    [[nodiscard]] std::complex<double> response(double frequencyHz, double sampleRateHz) const;
    /// |H| in dB at `frequencyHz`.
    [[nodiscard]] double gainDb(double frequencyHz, double sampleRateHz) const;
};

/// Digital Butterworth band-pass of prototype order `order` (2·order poles, `order` biquads),
/// bilinear transform with pre-warped edges, unit gain at the geometric centre.
/// Errors: rate <= 0, not 0 < lowHz < highHz < rate/2, order outside 1..8.
[[nodiscard]] Result<SosCascade> designButterworthBandPass(double lowHz, double highHz, int order,
                                                           double sampleRateHz);

/// Digital Butterworth low-pass / high-pass of order `order` (biquads, plus a first-order
/// section folded into a biquad for odd orders). Errors as for the band-pass.
[[nodiscard]] Result<SosCascade> designButterworthLowPass(double cutoffHz, int order,
                                                          double sampleRateHz);
[[nodiscard]] Result<SosCascade> designButterworthHighPass(double cutoffHz, int order,
                                                           double sampleRateHz);

/// Second-order notch at `centreHz` with quality factor `q` (RBJ cookbook form).
/// Errors: rate <= 0, centre outside (0, rate/2), q <= 0.
[[nodiscard]] Result<SosCascade> designNotch(double centreHz, double q, double sampleRateHz);

/// Causal streaming filter: one state per channel and section (transposed direct form II,
/// double precision). Not thread-safe; one owner thread. `process` does not allocate.
class SosFilter {
public:
    SosFilter() = default;
    SosFilter(SosCascade cascade, int channelCount);

    /// Filters `block` in place (rows = channels, must equal channelCount()); state carries over
    /// to the next call, so any split of a signal into blocks gives identical output.
    void process(SampleMatrix& block);
    /// Filters one channel's contiguous samples in place.
    void processChannel(int channel, float* samples, Eigen::Index count);
    /// Back to the all-zero state.
    void reset();

    [[nodiscard]] int channelCount() const noexcept { return m_channels; }
    [[nodiscard]] const SosCascade& cascade() const noexcept { return m_cascade; }

private:
    SosCascade m_cascade;
    int m_channels = 0;
    std::vector<double> m_state; ///< channels × sections × 2
};

/// Zero-phase (forward-backward) filtering of a whole signal, for display only: the magnitude
/// response is squared and there is no delay, but it is not causal, so the decoder never uses it.
/// Edges are padded by odd reflection (3 × 2·sections samples, clipped to the signal length).
[[nodiscard]] SampleMatrix filtfiltZeroPhase(const SosCascade& cascade, const SampleMatrix& in);

} // namespace neurohand::engine::dsp
