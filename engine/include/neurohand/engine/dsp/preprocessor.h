// SPDX-License-Identifier: GPL-3.0-or-later
// The one preprocessing chain used both for training (whole recordings) and online (blocks).
#pragma once

#include "neurohand/engine/dsp/iir_filter.h"
#include "neurohand/engine/dsp/montage.h"
#include "neurohand/engine/dsp/preprocess_config.h"
#include "neurohand/engine/dsp/resampler.h"
#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <optional>
#include <vector>

namespace neurohand::engine::dsp {

/// Causal chain: montage → polyphase resample to config.targetRateHz → Butterworth band-pass
/// (SOS, state per channel) → optional notch → optional ICA cleaning matrix → optional
/// normalisation. Every stage is causal and stateful, so feeding a signal in any split of
/// blocks gives the same samples as processRecording() on the whole of it.
/// Output sample k stands for time k / targetRateHz from the first input sample; the chain's
/// group delay (resampler FIR + IIR) is inherent and identical offline and online.
/// Not thread-safe: one owner thread (the acquisition/decoder worker, or the trainer).
class Preprocessor {
public:
    /// Errors (InvalidInput): invalid config (see PreprocessConfig::validate), a montage label
    /// missing from `sourceLabels`, source rate <= 0 / not finite / not whole Hz, an ICA matrix
    /// or normalisation whose size is not the montage's channel count.
    [[nodiscard]] static Result<Preprocessor> create(const PreprocessConfig& config,
                                                     const std::vector<std::string>& sourceLabels,
                                                     double sourceRateHz);

    /// Processes one block of source samples (rows = source channels, µV) and writes the output
    /// produced so far into `out250` (rows = config channels, columns = new output samples,
    /// possibly 0). Errors: wrong row count. NaN/Inf pass through (the artifact gate sees them).
    [[nodiscard]] Result<void> push(const SampleMatrix& blockUv, SampleMatrix& out250);

    /// Runs the same causal chain over the whole recording from a fresh state (this object's
    /// streaming state is left untouched). The result has config channels, the target rate,
    /// ceil(N·L/M) samples, the same path, format "<format> (preprocessed)", and the same events
    /// (onsets and durations are in seconds, so they keep their meaning at the new rate).
    /// Errors: recording labels or rate differ from those given to create().
    [[nodiscard]] Result<Recording> processRecording(const Recording& recording) const;

    /// Back to the initial (all-zero history) state.
    void reset();

    [[nodiscard]] const PreprocessConfig& config() const noexcept { return m_config; }
    [[nodiscard]] const Montage& montage() const noexcept { return m_montage; }
    [[nodiscard]] double sourceRateHz() const noexcept { return m_sourceRateHz; }
    [[nodiscard]] double outputRateHz() const noexcept { return m_config.targetRateHz; }
    /// Source labels given to create().
    [[nodiscard]] const std::vector<std::string>& sourceLabels() const noexcept {
        return m_sourceLabels;
    }
    /// Samples at the start of a stream to discard while filters settle (1 s worth; the
    /// resampler FIR plus the band-pass transient are well inside that).
    [[nodiscard]] int warmUpSamples() const noexcept;

private:
    PreprocessConfig m_config;
    std::vector<std::string> m_sourceLabels;
    double m_sourceRateHz = 0.0;
    Montage m_montage;
    PolyphaseResampler m_resampler;
    SosFilter m_bandPass;
    std::optional<SosFilter> m_notch;
    SampleMatrix m_montaged;  ///< scratch
    SampleMatrix m_resampled; ///< scratch
    Eigen::VectorXf m_normScale;
    Eigen::VectorXf m_normOffset;
};

} // namespace neurohand::engine::dsp
