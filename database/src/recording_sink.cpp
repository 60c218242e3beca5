// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/db/recording_sink.h>
#include <neurohand/db/repositories.h>

namespace neurohand::db {

namespace es = engine::session;

SessionMode toSessionMode(es::TherapyMode mode) {
    switch (mode) {
    case es::TherapyMode::Active:
        return SessionMode::Active;
    case es::TherapyMode::Passive:
        return SessionMode::Passive;
    case es::TherapyMode::AssistAsNeeded:
        return SessionMode::AssistAsNeeded;
    }
    return SessionMode::Active;
}

HandCloser toHandCloser(engine::HandCloser closer) {
    switch (closer) {
    case engine::HandCloser::None:
        return HandCloser::None;
    case engine::HandCloser::Patient:
        return HandCloser::Patient;
    case engine::HandCloser::Assist:
        return HandCloser::Assist;
    case engine::HandCloser::Device:
        return HandCloser::Device;
    }
    return HandCloser::None;
}

TrialRecord toTrialRecord(const es::TrialRecordData& r) {
    TrialRecord t;
    t.index = r.index;
    t.cue = r.moveCue ? Intent::Move : Intent::Rest;
    t.onsetAt = r.onsetAt;
    t.onsetSec = r.onsetSec;
    t.decoded = !r.decodedMove ? Intent::None : (*r.decodedMove ? Intent::Move : Intent::Rest);
    t.probabilityMean = r.probabilityMean;
    t.probabilityMin = r.probabilityMin;
    t.probabilityMax = r.probabilityMax;
    t.windows = r.windows;
    t.latencyMs = r.latencyMs;
    t.correct = r.correct;
    t.gateReasons = r.gateReasons;
    t.handClosedBy = toHandCloser(r.handClosedBy);
    return t;
}

DatabaseRecordingSink::DatabaseRecordingSink(DatabaseWorker& worker, Actor actor)
    : m_worker(worker)
    , m_actor(std::move(actor)) {}

std::optional<RowId> DatabaseRecordingSink::sessionId() const {
    return m_state->sessionId;
}

QString DatabaseRecordingSink::leaseHolder() const {
    return m_state->leaseHolder;
}

template <class F>
std::future<Result<void>> DatabaseRecordingSink::onSession(F work) {
    return m_worker.submit<void>([state = m_state, actor = m_actor, station = m_worker.station(),
                                  work = std::move(work)](const Connection& c) -> Result<void> {
        if (!state->sessionId) {
            return std::unexpected(state->beginError);
        }
        SessionRepository sessions(c, station);
        return work(sessions, actor, *state);
    });
}

std::future<Result<void>> DatabaseRecordingSink::begin(const es::SessionStartRecord& r) {
    SessionStart start;
    start.patientId = r.patientId;
    start.therapistId = r.therapistId;
    start.mode = toSessionMode(r.mode);
    start.eegDevice = r.eegDevice;
    start.exoDevice = r.exoDevice;
    start.modelBundleHash = r.modelBundleHash;
    start.startedAt = r.startedAt;
    start.notes = r.notes;
    return m_worker.submit<void>(
        [state = m_state, actor = m_actor, start = std::move(start),
         station = m_worker.station()](const Connection& c) -> Result<void> {
            auto session = SessionRepository(c, station).begin(actor, start);
            if (!session) {
                state->beginError = session.error();
                return std::unexpected(session.error());
            }
            state->sessionId = session->id;
            state->leaseHolder = session->start.leaseHolder;
            return {};
        });
}

std::future<Result<void>> DatabaseRecordingSink::trial(const es::TrialRecordData& trial) {
    return onSession([record = toTrialRecord(trial)](SessionRepository& sessions,
                                                     const Actor& actor,
                                                     const State& state) -> Result<void> {
        TrialRecord t = record;
        t.sessionId = *state.sessionId;
        auto added = sessions.addTrial(actor, t);
        return added ? Result<void>{} : std::unexpected(added.error());
    });
}

std::future<Result<void>> DatabaseRecordingSink::exoEvent(const QString& kind,
                                                          const QString& detail,
                                                          const QDateTime& atUtc) {
    ExoEvent e;
    e.kind = kind;
    e.detail = detail;
    e.at = atUtc;
    return onSession(
        [e](SessionRepository& sessions, const Actor& actor, const State& state) -> Result<void> {
            ExoEvent event = e;
            event.sessionId = *state.sessionId;
            auto added = sessions.addExoEvent(actor, event);
            return added ? Result<void>{} : std::unexpected(added.error());
        });
}

std::future<Result<void>> DatabaseRecordingSink::calibration(const es::CalibrationRecordData& r) {
    CalibrationRecord c;
    c.createdAt = QDateTime::currentDateTimeUtc();
    c.trials = r.trials;
    c.accuracy = r.accuracy;
    c.accuracyCiLow = r.accuracyLow;
    c.accuracyCiHigh = r.accuracyHigh;
    c.baseAccuracy = r.baseAccuracy;
    c.baseAccuracyCiLow = r.baseAccuracyLow;
    c.baseAccuracyCiHigh = r.baseAccuracyHigh;
    c.icaComponentsRemoved = r.icaComponentsRemoved;
    c.accepted = r.accepted;
    c.bundlePath = r.bundlePath;
    c.decoder = r.decoder;
    c.bundleHash = r.bundleHash;
    return onSession(
        [c](SessionRepository& sessions, const Actor& actor, const State& state) -> Result<void> {
            CalibrationRecord record = c;
            record.sessionId = *state.sessionId;
            auto added = sessions.addCalibration(actor, record);
            return added ? Result<void>{} : std::unexpected(added.error());
        });
}

std::future<Result<void>> DatabaseRecordingSink::event(const QString& action,
                                                       const QJsonObject& detail) {
    return onSession([action, detail](SessionRepository& sessions, const Actor& actor,
                                      const State& state) -> Result<void> {
        return sessions.logSessionEvent(actor, *state.sessionId, action, detail);
    });
}

std::future<Result<void>> DatabaseRecordingSink::renewLease() {
    return onSession([](SessionRepository& sessions, const Actor&, const State& state) {
        return sessions.renewLease(*state.sessionId, state.leaseHolder);
    });
}

std::future<Result<void>> DatabaseRecordingSink::finish(engine::session::SessionEnd end) {
    using engine::session::SessionEnd;
    const SessionEndCause cause = [end] {
        switch (end) {
        case SessionEnd::Completed:
            return SessionEndCause::Unknown;
        case SessionEnd::EndedByTherapist:
            return SessionEndCause::Therapist;
        case SessionEnd::Stopped:
            return SessionEndCause::Stop;
        case SessionEnd::Fault:
            return SessionEndCause::Fault;
        case SessionEnd::ProgramClosed:
            return SessionEndCause::ProgramClosed;
        }
        return SessionEndCause::Fault;
    }();
    return onSession([end, cause](SessionRepository& sessions, const Actor& actor,
                                  const State& state) -> Result<void> {
        auto done = sessions.finish(actor, *state.sessionId,
                                    end == SessionEnd::Completed ? SessionStatus::Completed
                                                                 : SessionStatus::Interrupted,
                                    {}, cause);
        return done ? Result<void>{} : std::unexpected(done.error());
    });
}

} // namespace neurohand::db
