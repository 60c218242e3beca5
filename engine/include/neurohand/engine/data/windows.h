// SPDX-License-Identifier: GPL-3.0-or-later
// Labelled 1 s windows from a preprocessed recording, with the artifact gate applied.
#pragma once

#include "neurohand/engine/data/label_rule.h"
#include "neurohand/engine/dsp/artifact_gate.h"
#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <cstddef>
#include <string>
#include <vector>

namespace neurohand::engine::data {

/// One labelled window.
struct Window {
    SampleMatrix samples;   ///< channels × round(windowSec·rate) (12 × 250 at 250 Hz), µV
    int label = kLabelRest; ///< kLabelRest or kLabelMove
    int group = 0;          ///< block / trial id, unique within `file`: overlapping windows
                            ///< share it, so splits can keep a group on one side
    std::string file;       ///< Recording::path it came from
    double onsetSec = 0.0;  ///< start of the window in the recording
};

/// A window rejected by the artifact gate (kept for reporting, never silently dropped).
struct GatedWindow {
    int label = kLabelRest;
    int group = 0;
    double onsetSec = 0.0;
    dsp::GateResult gate;
};

/// Default start of the first window after a cue (block onset): the first half second holds the
/// reaction time and the previous state. The online trial scorer uses the same rule: a trial is
/// scored from the decision whose 1-s window starts at cue + kCueOffsetSec, i.e. from onset +
/// kCueOffsetSec + window (TherapyPlan::scoreDelaySec = 1.5 s for 1-s windows).
inline constexpr double kCueOffsetSec = 0.5;

/// How windows are cut.
struct WindowOptions {
    double windowSec = 1.0;    ///< window length
    double hopSec = 1.0;       ///< step between window starts inside a block / interval (> 0)
    double guardSec = 0.5;     ///< WAY-EEG-GAL rest windows stay this far from any event
    double skipStartSec = 1.0; ///< no window starts before this (causal filters settle)
    /// Blocks rule: windows start from block onset + this (at most duration − window, so that a
    /// block holding one window keeps it); events shorter than a window keep their one window
    /// at the onset. Not used by the WAY-EEG-GAL rule (windows centred on the touch).
    double cueOffsetSec = kCueOffsetSec;
    dsp::ArtifactThresholds gate; ///< artifact gate thresholds (µV)
};

/// The windows of one recording and what the gate did.
struct WindowSet {
    std::vector<Window> windows;    ///< passed the gate, in onset order
    std::vector<GatedWindow> gated; ///< rejected by the gate, in onset order
    std::size_t candidates = 0;     ///< windows.size() + gated.size()
    std::size_t outOfRange = 0;     ///< labelled starts that did not fit the recording
                                    ///< (before skipStartSec or past the end): not cut
    std::size_t gatedNonFinite = 0;
    std::size_t gatedPeakToPeak = 0;
    std::size_t gatedFlat = 0;
    std::size_t moveCount = 0; ///< kept windows with kLabelMove
    std::size_t restCount = 0; ///< kept windows with kLabelRest
};

/// Cuts windows from a (preprocessed) recording by `rule`, gating each with options.gate.
/// Errors (InvalidInput): rate <= 0, windowSec or hopSec <= 0, guardSec, skipStartSec or
/// cueOffsetSec < 0.
/// A recording without matching events gives an empty set, not an error.
[[nodiscard]] Result<WindowSet> extractWindows(const Recording& processed, const LabelRule& rule,
                                               const WindowOptions& options = {});

} // namespace neurohand::engine::data
