// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace neurohand::engine {

/// How raw per-window probabilities become move/rest decisions.
struct DecisionPolicyConfig {
    double smoothingSec = 0.375; ///< exponential moving average time constant of p(move)
    double onThreshold = 0.6;    ///< smoothed p(move) at or above this may switch to move
    double offThreshold = 0.4;   ///< smoothed p(move) at or below this may switch to rest
    double minDwellSec = 0.25;   ///< a candidate state must hold this long before it is taken
    double refractorySec = 1.5;  ///< after a movement ends, no new movement for this long
    /// After a cue reset (resetAtCue), the windows that end within this time are not used at all
    /// (no smoothing, no dwell, no movement): they begin before cue + data::kCueOffsetSec, so they
    /// hold the previous cue's EEG and the reaction to the new one, which the decoder was never
    /// trained on (training windows start at cue + 0.5 s). 1.5 s = the cue offset + one 1-s
    /// window, the same rule as the trial scorer's score delay (TherapyPlan::scoreDelaySec).
    double cueHoldSec = 1.5;
};

/// What the policy says after one window.
struct PolicyOutput {
    bool move = false;              ///< the decided state
    bool changed = false;           ///< differs from the previous decision
    double smoothedProbability = 0; ///< p(move) after smoothing (reset to 0 while gated)
    bool gated = false;             ///< this window was refused by a gate
    bool refractory = false;        ///< a move was suppressed by the refractory period
    bool cueHold = false;           ///< the window was ignored: inside the hold after a cue
};

/// Smoothing, hysteresis, minimum dwell, gates and refractory period, in that order.
/// Plain value logic; one instance per decoder, called from one thread.
class DecisionPolicy {
public:
    explicit DecisionPolicy(DecisionPolicyConfig config = {});

    /// Feeds the classifier's p(move) for the window ending at `timeSec` (monotonic, seconds).
    /// A gated window (artifact, contact, dropped packets, non-finite samples) forces rest at
    /// once, without dwell: the hand is never moved on doubtful data.
    PolicyOutput update(double probabilityMove, double timeSec, bool gated);

    /// Back to rest with no history (new session or after a device fault).
    void reset();

    /// A new cue begins at `timeSec`: back to rest with no history (smoothing, hysteresis
    /// state, dwell candidate and refractory period all cleared), so the previous trial's
    /// latched decision does not carry into this one; the windows ending before
    /// timeSec + config().cueHoldSec are then ignored (rest, PolicyOutput::cueHold), and the
    /// smoothing starts from the first window after the hold.
    void resetAtCue(double timeSec);

    /// The currently decided state (true = move).
    [[nodiscard]] bool moving() const noexcept { return m_move; }

    [[nodiscard]] const DecisionPolicyConfig& config() const noexcept { return m_config; }

private:
    DecisionPolicyConfig m_config;
    bool m_move = false;
    bool m_hasSmoothed = false;
    double m_smoothed = 0.0;
    double m_lastTimeSec = 0.0;
    bool m_candidate = false;
    double m_candidateSinceSec = 0.0;
    double m_lastMoveEndSec = -1e300;
    double m_holdUntilSec = -1e300;
};

} // namespace neurohand::engine
