// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/decision.h>
#include <neurohand/engine/dsp/artifact_gate.h>
#include <neurohand/engine/dsp/preprocess_config.h>
#include <neurohand/engine/dsp/preprocessor.h>
#include <neurohand/engine/eeg_source.h>
#include <neurohand/engine/model/recentre.h>
#include <neurohand/engine/realtime/decision_policy.h>
#include <neurohand/engine/realtime/latency_stats.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace neurohand::engine {

/// p(move) in 0..1 of one preprocessed, normalised window (channels × samples). The decoder
/// calls it from its own thread only.
using WindowScorer = std::function<Result<double>(const SampleMatrix& window)>;

/// Gate reasons a decision can carry (Decision::gateReasons holds these strings).
inline constexpr const char* kGateArtifact = "artifact";         ///< peak-to-peak too large
inline constexpr const char* kGateFlat = "flat";                 ///< a channel without signal
inline constexpr const char* kGateNonFinite = "non-finite";      ///< NaN/Inf samples
inline constexpr const char* kGateContact = "contact";           ///< a model electrode bad/none
inline constexpr const char* kGateDropped = "dropped-packets";   ///< counter gap in the window
inline constexpr const char* kGateWarmUp = "warm-up";            ///< filters still settling
inline constexpr const char* kGateStalled = "source-stalled";    ///< no samples for too long
inline constexpr const char* kGateDisconnected = "disconnected"; ///< the source is gone
inline constexpr const char* kGateScorer = "classifier-error";   ///< the model failed

/// Decoder settings (the bundle supplies the preprocessing).
struct DecoderConfig {
    double windowSec = 1.0; ///< window length (the model's input)
    double hopSec = 0.125;  ///< a decision every hop
    DecisionPolicyConfig policy;
    dsp::ArtifactThresholds artifact;
    bool contactGate = true; ///< refuse windows while a model electrode has bad or no contact
    /// Keep the bundle's re-centring reference fixed (no running update), e.g. to compare with
    /// an offline path that uses one reference.
    bool freezeRecentring = false;
};

/// One decision with what the session needs to report it.
struct WindowDecision {
    Decision decision;                ///< move (after the policy), smoothed p(move), gates
    double rawProbability = 0.0;      ///< the classifier's p(move) for this window (NaN if gated)
    double streamTimeSec = 0.0;       ///< time of the window's newest sample since stream start
    std::int64_t windowEndSample = 0; ///< output-rate index one past the newest sample
    bool changed = false;             ///< the decided state differs from the previous one
    double latencyMs = 0.0;           ///< newest sample's arrival → decision made
    bool cueReset = false;            ///< the policy restarted at a new cue with this window
    /// The window ended inside the hold after a cue and was not used (PolicyOutput::cueHold):
    /// the decision is rest and `decision.probability` 0 by rule, not by the decoder.
    bool cueHold = false;
};

/// Tells a decoder, from any thread, that a new cue (trial) has begun: its next window restarts
/// the decision policy from rest (DecisionPolicy::resetAtCue), so that a movement latched in
/// the previous trial is not held into this one. A cheap copyable handle sharing one atomic
/// counter with its DecoderEngine; it stays valid when the engine is moved (e.g. into a
/// SessionRunner on another thread) and after the engine is destroyed (then it does nothing).
class CueSignal {
public:
    /// Any thread, lock-free. Several calls before the next window count as one.
    void notify() const noexcept {
        if (m_generation) {
            m_generation->fetch_add(1, std::memory_order_relaxed);
        }
    }

private:
    friend class DecoderEngine;
    explicit CueSignal(std::shared_ptr<std::atomic<std::uint64_t>> generation)
        : m_generation(std::move(generation)) {}
    std::shared_ptr<std::atomic<std::uint64_t>> m_generation;
};

/// Counters of one decoding session; nothing is dropped silently.
struct DecoderStats {
    std::uint64_t blocks = 0;
    std::uint64_t samplesIn = 0;
    std::uint64_t droppedPackets = 0;           ///< from counter gaps
    std::uint64_t nonFiniteSamples = 0;         ///< NaN/Inf values replaced by 0 before filtering
    std::uint64_t windows = 0;                  ///< decisions made
    std::map<std::string, std::uint64_t> gated; ///< windows refused, per reason
    LatencyStats latency;                       ///< ms per decision
};

/// The online decoding chain for one source: the bundle's causal preprocessing (without the
/// normalisation), a window every hop, the artifact / contact / packet-loss gates on the µV
/// window, the bundle's re-centring (model::RunningRecentrer), the bundle's normalisation, the
/// classifier, and the decision policy. Plain C++; one owner thread (the decoder worker, or the
/// replay loop).
class DecoderEngine {
public:
    /// InvalidInput when the source lacks a model channel or the settings are not positive.
    [[nodiscard]] static Result<DecoderEngine> create(const dsp::PreprocessConfig& preprocess,
                                                      const SourceInfo& source, WindowScorer scorer,
                                                      DecoderConfig config);

    /// Feeds one block from the source with the source's latest contact quality (may be empty
    /// when the source has none). Appends the decisions due to `out`. When `processedOut` is
    /// given it receives the block's preprocessed samples (µV, model channels, output rate)
    /// for display. Fails only on a block whose channel count does not match the source.
    [[nodiscard]] Result<void> process(const SampleBlock& block,
                                       std::span<const ContactQuality> contact,
                                       std::vector<WindowDecision>& out,
                                       SampleMatrix* processedOut = nullptr);

    /// A source fault (stalled, disconnected): a rest decision carrying `reason`, counted as
    /// gated, and the policy reset so that the hand relaxes. `nowNs` = steady clock.
    [[nodiscard]] WindowDecision fault(const std::string& reason, std::int64_t nowNs);

    /// The handle that restarts the policy at the next window when a new cue begins. Take it
    /// before moving the engine to its thread; call notify() from the thread that shows cues.
    [[nodiscard]] CueSignal cueSignal() const { return CueSignal(m_cueGeneration); }

    /// Owner thread: the same as a CueSignal notification, applied at the next window.
    void resetPolicyAtCue() noexcept { m_cueGeneration->fetch_add(1, std::memory_order_relaxed); }

    [[nodiscard]] const DecoderStats& stats() const noexcept { return m_stats; }
    [[nodiscard]] const DecoderConfig& config() const noexcept { return m_config; }
    [[nodiscard]] double outputRateHz() const noexcept { return m_pre.outputRateHz(); }
    [[nodiscard]] int windowSamples() const noexcept { return m_windowSamples; }
    /// The re-centring state (disabled when the bundle has none).
    [[nodiscard]] const model::RunningRecentrer& recentrer() const noexcept { return m_recentrer; }

private:
    DecoderEngine(dsp::Preprocessor pre, std::vector<int> modelContactIndex,
                  std::vector<float> normMean, std::vector<float> normStd, WindowScorer scorer,
                  DecoderConfig config);

    WindowDecision decide(std::int64_t endSample, std::int64_t newestNs,
                          std::span<const ContactQuality> contact);

    dsp::Preprocessor m_pre;
    std::vector<int> m_modelContactIndex; ///< source row of each model channel
    std::vector<float> m_normMean;
    std::vector<float> m_normStd;
    WindowScorer m_scorer;
    DecoderConfig m_config;
    DecisionPolicy m_policy;
    model::RunningRecentrer m_recentrer;
    std::shared_ptr<std::atomic<std::uint64_t>> m_cueGeneration =
        std::make_shared<std::atomic<std::uint64_t>>(0);
    std::uint64_t m_cueSeen = 0; ///< generation the policy was last reset for
    int m_windowSamples = 250;
    double m_hopSamples = 31.25;
    std::int64_t m_firstEnd = 500;
    std::int64_t m_nextDecision = 0; ///< index j of the next window end firstEnd + j·hop
    SampleMatrix m_history;          ///< last windowSamples output samples (ring)
    std::int64_t m_outputCount = 0;  ///< output samples produced so far
    std::int64_t m_taintedUntil = 0; ///< windows ending before this include a gap / non-finite
    std::string m_taintReason;
    bool m_haveCounter = false;
    std::uint64_t m_lastCounter = 0;
    SampleMatrix m_block;  ///< scratch: sanitised input
    SampleMatrix m_out;    ///< scratch: preprocessor output
    SampleMatrix m_window; ///< scratch: the window in time order
    DecoderStats m_stats;
};

} // namespace neurohand::engine
