// SPDX-License-Identifier: GPL-3.0-or-later
// Per-window artifact gate: non-finite samples, excessive peak-to-peak, flat lines.
#pragma once

#include "neurohand/engine/eeg_types.h"

#include <string>

namespace neurohand::engine::dsp {

/// Thresholds in µV, applied per channel of a window.
struct ArtifactThresholds {
    /// Any channel above this → PeakToPeak. 300 µV keeps the strong occipital alpha of eegmmidb
    /// S001 (at 200 µV, 19–47 of ~208 windows per task run were gated, nearly all at O1/O2) and
    /// still rejects gross artifacts.
    float maxPeakToPeakUv = 300.0F;
    float minPeakToPeakUv = 0.5F; ///< any channel below this → Flat (dead electrode)
};

/// Why a window was gated (None = it passes).
enum class GateReason { None, NonFinite, PeakToPeak, Flat };

/// Outcome of checking one window: the first failing reason in the order NonFinite, Flat,
/// PeakToPeak, with the channel (row) and value that failed.
struct GateResult {
    GateReason reason = GateReason::None;
    int channel = -1;
    float valueUv = 0.0F; ///< the peak-to-peak of that channel (NaN for NonFinite)

    [[nodiscard]] bool passed() const noexcept { return reason == GateReason::None; }
};

/// Checks a window (channels × samples). Pure function; any thread.
[[nodiscard]] GateResult checkWindow(const SampleMatrix& window, const ArtifactThresholds& t);

/// "non-finite", "peak-to-peak", "flat", "none".
[[nodiscard]] const char* toString(GateReason reason) noexcept;

} // namespace neurohand::engine::dsp
