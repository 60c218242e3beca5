// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/decoder_engine.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace neurohand::engine {

namespace {

std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

const char* gateName(dsp::GateReason reason) {
    switch (reason) {
    case dsp::GateReason::NonFinite:
        return kGateNonFinite;
    case dsp::GateReason::PeakToPeak:
        return kGateArtifact;
    case dsp::GateReason::Flat:
        return kGateFlat;
    case dsp::GateReason::None:
        break;
    }
    return "";
}

} // namespace

Result<DecoderEngine> DecoderEngine::create(const dsp::PreprocessConfig& preprocess,
                                            const SourceInfo& source, WindowScorer scorer,
                                            DecoderConfig config) {
    if (!(config.windowSec > 0.0) || !(config.hopSec > 0.0)) {
        return fail(ErrorCode::InvalidInput, "decoder: window and hop must be > 0 s");
    }
    if (!scorer) {
        return fail(ErrorCode::InvalidInput, "decoder: no classifier");
    }
    // The online chain filters without normalisation: the gates judge microvolts, and the
    // normalisation is applied to each window exactly as the trainer applied it.
    dsp::PreprocessConfig filtering = preprocess;
    filtering.normMean.clear();
    filtering.normStd.clear();
    auto pre = dsp::Preprocessor::create(filtering, source.channelLabels, source.sampleRateHz);
    if (!pre) {
        return std::unexpected(pre.error());
    }
    const auto channels = preprocess.channelLabels.size();
    if (!preprocess.normMean.empty() &&
        (preprocess.normMean.size() != channels || preprocess.normStd.size() != channels)) {
        return fail(ErrorCode::InvalidInput, "decoder: normalisation does not match the channels");
    }
    if (auto ok = preprocess.validate(); !ok) {
        return fail(ErrorCode::InvalidInput, "decoder: " + ok.error().detail);
    }
    std::vector<int> contactIndex = pre->montage().sourceIndices();
    DecoderEngine engine(std::move(*pre), std::move(contactIndex), preprocess.normMean,
                         preprocess.normStd, std::move(scorer), config);
    if (preprocess.recentre.enabled) {
        dsp::RecentreSpec spec = preprocess.recentre;
        spec.frozen = spec.frozen || config.freezeRecentring;
        engine.m_recentrer = model::RunningRecentrer(spec, config.hopSec);
    }
    return engine;
}

DecoderEngine::DecoderEngine(dsp::Preprocessor pre, std::vector<int> modelContactIndex,
                             std::vector<float> normMean, std::vector<float> normStd,
                             WindowScorer scorer, DecoderConfig config)
    : m_pre(std::move(pre))
    , m_modelContactIndex(std::move(modelContactIndex))
    , m_normMean(std::move(normMean))
    , m_normStd(std::move(normStd))
    , m_scorer(std::move(scorer))
    , m_config(config)
    , m_policy(config.policy) {
    const double rate = m_pre.outputRateHz();
    m_windowSamples = static_cast<int>(std::lround(m_config.windowSec * rate));
    m_hopSamples = m_config.hopSec * rate;
    // The first window starts once the filters have settled, as the offline windows do.
    m_firstEnd = m_pre.warmUpSamples() + m_windowSamples;
    const auto rows = static_cast<Eigen::Index>(m_modelContactIndex.size());
    m_history = SampleMatrix::Zero(rows, m_windowSamples);
    m_window.resize(rows, m_windowSamples);
}

Result<void> DecoderEngine::process(const SampleBlock& block,
                                    std::span<const ContactQuality> contact,
                                    std::vector<WindowDecision>& out, SampleMatrix* processedOut) {
    const auto sourceRows = static_cast<Eigen::Index>(m_pre.sourceLabels().size());
    if (block.samplesUv.rows() != sourceRows) {
        return fail(ErrorCode::InvalidInput,
                    "decoder: block has " + std::to_string(block.samplesUv.rows()) +
                        " channels, the source has " + std::to_string(sourceRows));
    }
    ++m_stats.blocks;
    const auto n = block.samplesUv.cols();
    m_stats.samplesIn += static_cast<std::uint64_t>(n);
    if (n == 0) {
        if (processedOut != nullptr) {
            processedOut->resize(m_history.rows(), 0);
        }
        return {};
    }

    // Packet loss: a counter jump taints every window that spans it.
    const double ratio = m_pre.outputRateHz() / m_pre.sourceRateHz();
    for (std::size_t i = 0; i < block.counter.size(); ++i) {
        const std::uint64_t c = block.counter[i];
        if (m_haveCounter && c > m_lastCounter + 1) {
            m_stats.droppedPackets += c - m_lastCounter - 1;
            const auto at = m_outputCount +
                            static_cast<std::int64_t>(std::ceil(static_cast<double>(i) * ratio));
            m_taintedUntil = std::max<std::int64_t>(m_taintedUntil, at + m_windowSamples);
            m_taintReason = kGateDropped;
        }
        m_lastCounter = c;
        m_haveCounter = true;
    }

    // Non-finite samples would poison the filters' state for good: they are replaced by 0 and
    // every window that contains them (plus the filter transient) is gated.
    m_block = block.samplesUv;
    const auto bad = (!m_block.array().isFinite()).count();
    if (bad > 0) {
        m_stats.nonFiniteSamples += static_cast<std::uint64_t>(bad);
        m_block = m_block.array().isFinite().select(m_block, 0.0F);
        const auto end =
            m_outputCount + static_cast<std::int64_t>(std::ceil(static_cast<double>(n) * ratio));
        m_taintedUntil =
            std::max<std::int64_t>(m_taintedUntil, end + m_windowSamples + m_pre.warmUpSamples());
        m_taintReason = kGateNonFinite;
    }

    if (auto pushed = m_pre.push(m_block, m_out); !pushed) {
        return std::unexpected(pushed.error());
    }
    if (processedOut != nullptr) {
        *processedOut = m_out;
    }
    const std::int64_t newestNs =
        block.timestampNs.empty() ? steadyNowNs() : block.timestampNs.back();
    for (Eigen::Index k = 0; k < m_out.cols(); ++k) {
        m_history.col(m_outputCount % m_windowSamples) = m_out.col(k);
        ++m_outputCount;
        const auto due = m_firstEnd + static_cast<std::int64_t>(std::llround(
                                          static_cast<double>(m_nextDecision) * m_hopSamples));
        if (m_outputCount == due) {
            out.push_back(decide(m_outputCount, newestNs, contact));
            ++m_nextDecision;
        }
    }
    return {};
}

WindowDecision DecoderEngine::decide(std::int64_t endSample, std::int64_t newestNs,
                                     std::span<const ContactQuality> contact) {
    // The window in time order: the ring holds the last m_windowSamples samples.
    const auto start = endSample % m_windowSamples;
    const auto tail = m_windowSamples - start;
    m_window.leftCols(tail) = m_history.rightCols(tail);
    if (start > 0) {
        m_window.rightCols(start) = m_history.leftCols(start);
    }

    std::vector<std::string> reasons;
    if (endSample <= m_taintedUntil) {
        reasons.push_back(m_taintReason);
    }
    if (m_config.contactGate && !contact.empty()) {
        for (int row : m_modelContactIndex) {
            const auto index = static_cast<std::size_t>(row);
            if (index < contact.size() &&
                (contact[index] == ContactQuality::Bad || contact[index] == ContactQuality::None)) {
                reasons.emplace_back(kGateContact);
                break;
            }
        }
    }
    const auto gate = dsp::checkWindow(m_window, m_config.artifact);
    if (!gate.passed()) {
        reasons.emplace_back(gateName(gate.reason));
    }

    double raw = std::numeric_limits<double>::quiet_NaN();
    if (reasons.empty()) {
        // Re-centred with the reference of the ungated windows before this one, which then
        // updates it (the running rule of dsp::RecentreSpec); gated windows never touch it.
        m_recentrer.process(m_window);
        if (!m_normMean.empty()) {
            for (Eigen::Index r = 0; r < m_window.rows(); ++r) {
                const auto i = static_cast<std::size_t>(r);
                m_window.row(r) = (m_window.row(r).array() - m_normMean[i]) / m_normStd[i];
            }
        }
        if (auto p = m_scorer(m_window); p && std::isfinite(*p)) {
            raw = *p;
        } else {
            reasons.emplace_back(kGateScorer);
        }
    }
    for (const auto& reason : reasons) {
        ++m_stats.gated[reason];
    }

    const double timeSec = static_cast<double>(endSample) / m_pre.outputRateHz();
    const bool wasMoving = m_policy.moving();
    const std::uint64_t cue = m_cueGeneration->load(std::memory_order_relaxed);
    const bool cueReset = cue != m_cueSeen;
    if (cueReset) {
        m_cueSeen = cue;
        m_policy.resetAtCue(timeSec);
    }
    const auto policy = m_policy.update(raw, timeSec, !reasons.empty());
    WindowDecision d;
    d.decision.move = policy.move;
    d.decision.probability = policy.smoothedProbability;
    d.decision.newestSampleNs = newestNs;
    d.decision.gateReasons = std::move(reasons);
    d.rawProbability = raw;
    d.streamTimeSec = timeSec;
    d.windowEndSample = endSample;
    d.changed = policy.move != wasMoving;
    d.cueReset = cueReset;
    d.cueHold = policy.cueHold;
    d.latencyMs = static_cast<double>(steadyNowNs() - newestNs) / 1e6;
    m_stats.latency.add(d.latencyMs);
    ++m_stats.windows;
    return d;
}

WindowDecision DecoderEngine::fault(const std::string& reason, std::int64_t nowNs) {
    WindowDecision d;
    const bool wasMoving =
        m_policy.update(0.0, static_cast<double>(m_outputCount) / m_pre.outputRateHz(), true)
            .changed;
    m_policy.reset();
    d.decision.move = false;
    d.decision.probability = 0.0;
    d.decision.newestSampleNs = nowNs;
    d.decision.gateReasons = {reason};
    d.rawProbability = std::numeric_limits<double>::quiet_NaN();
    d.streamTimeSec = static_cast<double>(m_outputCount) / m_pre.outputRateHz();
    d.windowEndSample = m_outputCount;
    d.changed = wasMoving;
    ++m_stats.gated[reason];
    return d;
}

} // namespace neurohand::engine
