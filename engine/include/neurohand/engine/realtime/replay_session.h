// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/metrics.h>
#include <neurohand/engine/realtime/decoder_engine.h>
#include <neurohand/engine/realtime/replay_source.h>
#include <neurohand/engine/realtime/trial_tracker.h>

#include <optional>
#include <vector>

namespace neurohand::engine {

/// The outcome of running the online decoder over a recording, judged against its events.
struct ReplayReport {
    std::vector<WindowDecision> decisions;
    std::vector<int> truth;         ///< per decision: 0 rest, 1 move, -1 unlabelled
    std::vector<int> rawPrediction; ///< per decision: classifier's class (p ≥ 0.5), -1 if gated
    model::MetricsWithCi decided;   ///< the policy's decisions vs truth (labelled, ungated)
    model::MetricsWithCi windows;   ///< the classifier's per-window classes vs truth
    std::size_t moveBlocks = 0;     ///< movement blocks in the file
    std::size_t detectedBlocks = 0; ///< of which at least one movement decision fell inside
    std::vector<double> detectionDelaySec; ///< onset → first movement decision, per detection
    /// One per labelled block (Blocks rules), scored like a therapy trial: "move" when a usable
    /// movement decision falls in [onset + trialScoreDelaySec, end] (TrialTracker).
    std::vector<TrialResult> trials;
    double recordingSec = 0.0;
    double wallSec = 0.0; ///< time the replay took
    DecoderStats stats;
};

/// How a replay is run and scored.
struct ReplayOptions {
    std::uint64_t bootstrapSeed = 7;
    /// Restart the decision policy at every labelled block onset, as the therapy session does
    /// at each cue (DecoderEngine::resetPolicyAtCue, applied from the block holding the onset).
    bool cueReset = false;
    double trialScoreDelaySec = 1.5; ///< see ReplayReport::trials
};

/// Truth of a window ending at `endSec` and lasting `windowSec` under `rule`: the class of the
/// labelled block that contains the whole window, else -1. For the WAY-EEG-GAL rule: move when
/// the window is centred within a quarter window of a FirstDigitTouch, rest when it lies between
/// trials clear of every event by `guardSec`, else -1.
[[nodiscard]] int windowTruth(const std::vector<Event>& events, const data::LabelRule& rule,
                              double endSec, double windowSec, double guardSec = 0.5);

/// Reads every block of `source` (started here) through `engine` and scores the decisions.
/// The block count bound protects against a source that never ends. Errors from the engine or
/// the source other than the end of the recording are returned.
[[nodiscard]] Result<ReplayReport> runReplay(ReplaySource& source, DecoderEngine& engine,
                                             const data::LabelRule& rule,
                                             const ReplayOptions& options);
/// The same with default options and this bootstrap seed.
[[nodiscard]] Result<ReplayReport> runReplay(ReplaySource& source, DecoderEngine& engine,
                                             const data::LabelRule& rule,
                                             std::uint64_t bootstrapSeed = 7);

} // namespace neurohand::engine
