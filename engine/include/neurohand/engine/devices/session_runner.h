// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_source.h>
#include <neurohand/engine/realtime/decoder_engine.h>
#include <neurohand/engine/realtime/spsc_ring.h>

#include <QObject>
#include <QTimer>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace neurohand::engine {

/// Timing of a SessionRunner.
struct SessionRunnerOptions {
    int pollIntervalMs = 50;      ///< stall/failure checks (each block wakes the decoder at once)
    int readTimeoutMs = 50;       ///< one blocking read of the source
    int stallTimeoutMs = 1000;    ///< no samples this long → source-stalled (hand relaxes)
    std::size_t ringBlocks = 512; ///< acquisition ring capacity in blocks
};

/// Runs one EEG source into the decoder during a session: an acquisition std::jthread reads the
/// source and pushes blocks into a single-producer/single-consumer ring; the runner's own thread
/// (the engine QThread it was moved to, or the main thread of a CLI) drains the ring on a timer,
/// decodes, and emits small value types. A source that stalls or disappears produces a rest
/// decision with the reason and sourceFailed(); nothing throws out of either thread.
class SessionRunner : public QObject {
    Q_OBJECT
public:
    SessionRunner(std::unique_ptr<EegSource> source, DecoderEngine decoder,
                  SessionRunnerOptions options = {}, QObject* parent = nullptr);
    ~SessionRunner() override;

    [[nodiscard]] const SourceInfo& sourceInfo() const noexcept { return m_source->info(); }
    /// Any thread: the source, e.g. to steer a simulated headset's intent from the cues.
    [[nodiscard]] EegSource& source() noexcept { return *m_source; }
    /// Runner thread only.
    [[nodiscard]] const DecoderStats& stats() const noexcept { return m_decoder.stats(); }
    /// Blocks the acquisition ring refused because the decoder fell behind (never silent).
    [[nodiscard]] std::size_t overruns() const noexcept { return m_ring.overruns(); }
    [[nodiscard]] bool isRunning() const noexcept { return m_running.load(); }

public Q_SLOTS:
    /// Starts the source and both loops; started() or sourceFailed() follows.
    void start();
    /// Stops acquisition and decoding; idempotent; emits stopped().
    void stop();

Q_SIGNALS:
    void started(const neurohand::engine::SourceInfo& info);
    /// One decision per hop (and one per source fault).
    void decisionReady(const neurohand::engine::WindowDecision& decision);
    /// Preprocessed samples (model channels, µV, output rate) for the live traces.
    void tracesReady(const neurohand::engine::SampleMatrix& samplesUv, double rateHz);
    /// Raw source samples (source channels, µV) and the latest contact quality: one entry per
    /// source channel, then one per reference sensor (SourceInfo::referenceLabels).
    void rawReady(const neurohand::engine::SampleMatrix& samplesUv,
                  const std::vector<neurohand::engine::ContactQuality>& contact);
    /// Events the source delivered (ground truth, hardware markers).
    void eventsReady(const std::vector<neurohand::engine::Event>& events);
    /// The source failed to start, stalled, or disappeared.
    void sourceFailed(const neurohand::Error& error);
    void stopped();

private:
    void acquire(const std::stop_token& stop);
    void drain();
    void failSource(const Error& error);

    std::unique_ptr<EegSource> m_source;
    DecoderEngine m_decoder;
    SessionRunnerOptions m_options;
    SpscRing<SampleBlock> m_ring;
    QTimer m_poll;
    std::jthread m_acquisition;
    std::atomic<bool> m_running{false};
    std::atomic<bool> m_drainQueued{false};
    std::atomic<std::int64_t> m_lastSampleNs{0};
    std::int64_t m_lastDrainNs = 0; ///< this thread's last stall check (runner thread only)
    std::mutex m_errorMutex;
    std::optional<Error> m_acquisitionError; ///< set by the acquisition thread
    std::vector<WindowDecision> m_decisions; ///< scratch
    SampleMatrix m_processed;                ///< scratch
};

} // namespace neurohand::engine

Q_DECLARE_METATYPE(neurohand::engine::WindowDecision)
Q_DECLARE_METATYPE(neurohand::engine::SourceInfo)
Q_DECLARE_METATYPE(neurohand::engine::SampleMatrix)
Q_DECLARE_METATYPE(neurohand::Error)
