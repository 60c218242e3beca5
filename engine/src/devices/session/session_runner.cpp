// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/session_runner.h>

#include <QLoggingCategory>

#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <span>

Q_LOGGING_CATEGORY(lcSession, "neurohand.session")

namespace neurohand::engine {

namespace {

std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void registerMetaTypes() {
    static const bool once = [] {
        qRegisterMetaType<neurohand::engine::WindowDecision>();
        qRegisterMetaType<neurohand::engine::SourceInfo>();
        qRegisterMetaType<neurohand::engine::SampleMatrix>();
        qRegisterMetaType<neurohand::Error>();
        qRegisterMetaType<std::vector<neurohand::engine::ContactQuality>>();
        qRegisterMetaType<std::vector<neurohand::engine::Event>>();
        return true;
    }();
    (void)once;
}

} // namespace

SessionRunner::SessionRunner(std::unique_ptr<EegSource> source, DecoderEngine decoder,
                             SessionRunnerOptions options, QObject* parent)
    : QObject(parent)
    , m_source(std::move(source))
    , m_decoder(std::move(decoder))
    , m_options(options)
    , m_ring(options.ringBlocks)
    , m_poll(this) {
    registerMetaTypes();
    m_poll.setInterval(m_options.pollIntervalMs);
    connect(&m_poll, &QTimer::timeout, this, &SessionRunner::drain);
}

SessionRunner::~SessionRunner() {
    stop();
}

void SessionRunner::start() {
    if (m_running.load()) {
        return;
    }
    try {
        if (auto ok = m_source->start(); !ok) {
            Q_EMIT sourceFailed(ok.error());
            return;
        }
    } catch (const std::exception& e) {
        Q_EMIT sourceFailed(Error{ErrorCode::DeviceNotFound, e.what()});
        return;
    }
    m_running.store(true);
    m_lastSampleNs.store(steadyNowNs());
    m_lastDrainNs = 0;
    m_acquisition = std::jthread([this](const std::stop_token& stop) { acquire(stop); });
    m_poll.start();
    qCInfo(lcSession) << "session source started:" << m_source->info().kind.c_str()
                      << m_source->info().sampleRateHz << "Hz";
    Q_EMIT started(m_source->info());
}

void SessionRunner::stop() {
    if (!m_running.exchange(false)) {
        return;
    }
    m_poll.stop();
    m_source->stop();
    if (m_acquisition.joinable()) {
        m_acquisition.request_stop();
        m_acquisition.join();
    }
    qCInfo(lcSession) << "session source stopped; decisions" << m_decoder.stats().windows
                      << "overruns" << m_ring.overruns();
    Q_EMIT stopped();
}

// Acquisition thread: only reads and pushes.
void SessionRunner::acquire(const std::stop_token& stop) {
    // Named so that per-thread CPU use (/proc/PID/task/*/comm, top -H) shows it.
    pthread_setname_np(pthread_self(), "acquisition");
    try {
        while (!stop.stop_requested()) {
            SampleBlock block;
            auto n = m_source->read(block, std::chrono::milliseconds(m_options.readTimeoutMs));
            if (!n) {
                const std::lock_guard lock(m_errorMutex);
                m_acquisitionError = n.error();
                return;
            }
            if (*n == 0 && block.events.empty()) {
                continue;
            }
            m_lastSampleNs.store(steadyNowNs());
            // A full ring means the decoder fell behind: the block is refused and counted.
            (void)m_ring.tryPush(std::move(block));
            // Wake the decoder at once (one queued call at a time) instead of waiting for the
            // next poll: the poll timer only catches stalls and failures.
            if (!m_drainQueued.exchange(true)) {
                QMetaObject::invokeMethod(
                    this,
                    [this] {
                        m_drainQueued.store(false);
                        drain();
                    },
                    Qt::QueuedConnection);
            }
        }
    } catch (const std::exception& e) {
        const std::lock_guard lock(m_errorMutex);
        m_acquisitionError = Error{ErrorCode::DeviceNotFound, e.what()};
    }
}

void SessionRunner::failSource(const Error& error) {
    const bool disconnected = error.code != ErrorCode::DeviceTimeout;
    Q_EMIT decisionReady(
        m_decoder.fault(disconnected ? kGateDisconnected : kGateStalled, steadyNowNs()));
    qCWarning(lcSession) << "EEG source failed:" << error.message().c_str();
    Q_EMIT sourceFailed(error);
    stop();
}

// Runner thread: drains the ring, decodes, emits.
void SessionRunner::drain() {
    if (!m_running.load()) {
        return; // a wake-up queued before stop()
    }
    try {
        while (auto block = m_ring.tryPop()) {
            if (!block->events.empty()) {
                Q_EMIT eventsReady(block->events);
            }
            if (block->sampleCount() == 0) {
                continue;
            }
            auto contact = m_source->contactQuality();
            m_decisions.clear();
            // A source that cannot measure contact (a replayed recording) reports None for every
            // channel: that is "not measured", not "no contact", and gates nothing.
            const bool measured =
                hasCapability(m_source->info().capabilities, SourceCapability::ContactQuality);
            const std::span<const ContactQuality> gateContact =
                measured ? std::span<const ContactQuality>(contact)
                         : std::span<const ContactQuality>();
            if (auto ok = m_decoder.process(*block, gateContact, m_decisions, &m_processed); !ok) {
                failSource(ok.error());
                return;
            }
            const auto reference = m_source->referenceQuality();
            contact.insert(contact.end(), reference.begin(), reference.end());
            Q_EMIT rawReady(block->samplesUv, contact);
            if (m_processed.cols() > 0) {
                Q_EMIT tracesReady(m_processed, m_decoder.outputRateHz());
            }
            for (const auto& d : m_decisions) {
                Q_EMIT decisionReady(d);
            }
        }
        std::optional<Error> error;
        {
            const std::lock_guard lock(m_errorMutex);
            error.swap(m_acquisitionError);
        }
        if (error) {
            failSource(*error);
            return;
        }
        const std::int64_t now = steadyNowNs();
        const std::int64_t sinceDrainMs = m_lastDrainNs > 0 ? (now - m_lastDrainNs) / 1'000'000 : 0;
        m_lastDrainNs = now;
        if (sinceDrainMs > m_options.stallTimeoutMs / 2) {
            // This thread did not run either (the whole station froze): the silence says nothing
            // about the headset. Its stall window starts again now; a headset that is really
            // silent is still found one stall timeout later.
            qCWarning(lcSession) << "decoder thread did not run for" << sinceDrainMs
                                 << "ms; the headset's silence is not counted against it";
            m_lastSampleNs.store(std::max(m_lastSampleNs.load(), now));
            return;
        }
        const auto silentMs = (now - m_lastSampleNs.load()) / 1'000'000;
        if (m_running.load() && silentMs > m_options.stallTimeoutMs) {
            failSource(Error{ErrorCode::DeviceTimeout,
                             "no EEG samples for " + std::to_string(silentMs) + " ms"});
        }
    } catch (const std::exception& e) {
        failSource(Error{ErrorCode::InvalidInput, e.what()});
    }
}

} // namespace neurohand::engine
