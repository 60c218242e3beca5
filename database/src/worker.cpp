// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/schema.h>
#include <neurohand/db/worker.h>

#include <QSqlQuery>
#include <QSysInfo>

#include <pthread.h>

#include <atomic>
#include <chrono>

namespace neurohand::db {

namespace {

QString nextConnectionName() {
    static std::atomic<int> counter{0};
    return QStringLiteral("neurohand.db.worker.%1").arg(counter.fetch_add(1));
}

/// PostgreSQL: how often a worker whose server stopped answering tries to connect again.
constexpr std::chrono::seconds kReconnectEvery{2};

/// PostgreSQL: whether the server still answers on `connection` (a restarted server or a
/// dropped network leaves Qt's connection "open" but dead).
bool answers(const Connection& connection) {
    QSqlDatabase db = connection.sql();
    if (!db.isOpen()) {
        return false;
    }
    QSqlQuery q(db);
    return q.exec(QStringLiteral("SELECT 1"));
}

} // namespace

DatabaseWorker::DatabaseWorker(QString location, OpenOptions options, QString station)
    : m_location(std::move(location))
    , m_options(options)
    , m_station(station.isEmpty() ? QSysInfo::machineHostName() : std::move(station))
    , m_connectionName(nextConnectionName()) {}

Result<std::unique_ptr<DatabaseWorker>>
DatabaseWorker::start(const QString& location, const OpenOptions& options, QString station) {
    std::unique_ptr<DatabaseWorker> worker(
        new DatabaseWorker(location, options, std::move(station)));
    std::promise<Result<void>> opened;
    auto openedFuture = opened.get_future();
    worker->m_thread = std::jthread(
        [raw = worker.get(), promise = std::move(opened)](std::stop_token stop) mutable {
            // Named so that per-thread CPU use (/proc/PID/task/*/comm, top -H) shows it.
            pthread_setname_np(pthread_self(), "db-worker");
            raw->run(std::move(stop), std::move(promise));
        });
    auto ok = openedFuture.get();
    if (!ok) {
        return std::unexpected(ok.error());
    }
    return worker;
}

DatabaseWorker::~DatabaseWorker() {
    {
        const std::lock_guard lock(m_mutex);
        m_closing = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable()) {
        m_thread.join();
    }
}

void DatabaseWorker::post(std::function<void(const Connection&)> job) {
    {
        const std::lock_guard lock(m_mutex);
        m_jobs.push_back(std::move(job));
    }
    m_wake.notify_one();
}

void DatabaseWorker::run(std::stop_token stop, std::promise<Result<void>> opened) {
    auto connection = openRecords(m_location, m_connectionName, m_options);
    if (!connection) {
        opened.set_value(std::unexpected(connection.error()));
        return;
    }
    opened.set_value({});
    std::chrono::steady_clock::time_point nextReconnect{};
    for (;;) {
        std::function<void(const Connection&)> job;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock,
                        [&] { return !m_jobs.empty() || m_closing || stop.stop_requested(); });
            if (m_jobs.empty()) {
                break; // closing: all queued work is done
            }
            job = std::move(m_jobs.front());
            m_jobs.pop_front();
        }
        const auto now = std::chrono::steady_clock::now();
        if (connection->backend() == Backend::Postgres && now >= nextReconnect &&
            !answers(*connection)) {
            // The server restarted or the link dropped: connect again under a new name, and
            // keep the dead connection (its jobs fail with a clear error) until that succeeds.
            // At most one attempt every 2 s: a server that is still down costs each queued job
            // a connect timeout otherwise.
            nextReconnect = now + kReconnectEvery;
            const QString name = QStringLiteral("%1.%2").arg(m_connectionName).arg(++m_reconnects);
            if (auto again = openRecords(m_location, name, m_options)) {
                nextReconnect = {};
                const QString old = connection->name();
                connection = std::move(again);
                closeConnection(old);
                qCWarning(lcDb) << connection->location() << "connected again after the "
                                << "server stopped answering";
            } else {
                closeConnection(name);
                qCWarning(lcDb) << "cannot connect again:" << again.error().message().c_str();
            }
        }
        try {
            job(*connection);
        } catch (const std::exception& e) {
            // A broken invariant in one job must not kill the thread (futures get broken_promise).
            qCCritical(lcDb) << m_location << "database job failed:" << e.what();
        }
    }
    const QString name = connection->name();
    connection = Connection();
    closeConnection(name);
}

SessionRecorder::SessionRecorder(DatabaseWorker& worker, Actor actor)
    : m_worker(worker)
    , m_actor(std::move(actor))
    , m_leaseHolder(makeLeaseHolder(worker.station())) {}

std::future<Result<Session>> SessionRecorder::begin(SessionStart start) {
    if (start.leaseHolder.isEmpty()) {
        start.leaseHolder = m_leaseHolder;
    } else {
        m_leaseHolder = start.leaseHolder;
    }
    return m_worker.submit<Session>(
        [state = m_state, actor = m_actor, start = std::move(start),
         station = m_worker.station()](const Connection& c) -> Result<Session> {
            auto session = SessionRepository(c, station).begin(actor, start);
            if (session) {
                state->sessionId = session->id;
            } else {
                state->beginError = session.error();
            }
            return session;
        });
}

std::future<Result<TrialRecord>> SessionRecorder::recordTrial(TrialRecord trial) {
    return m_worker.submit<TrialRecord>(
        [state = m_state, actor = m_actor, trial = std::move(trial),
         station = m_worker.station()](const Connection& c) mutable -> Result<TrialRecord> {
            if (!state->sessionId) {
                return std::unexpected(state->beginError);
            }
            trial.sessionId = *state->sessionId;
            return SessionRepository(c, station).addTrial(actor, trial);
        });
}

std::future<Result<CalibrationRecord>>
SessionRecorder::recordCalibration(CalibrationRecord calibration) {
    return m_worker.submit<CalibrationRecord>(
        [state = m_state, actor = m_actor, calibration = std::move(calibration),
         station = m_worker.station()](const Connection& c) mutable -> Result<CalibrationRecord> {
            if (!state->sessionId) {
                return std::unexpected(state->beginError);
            }
            calibration.sessionId = *state->sessionId;
            return SessionRepository(c, station).addCalibration(actor, calibration);
        });
}

std::future<Result<void>> SessionRecorder::logEvent(QString action, QJsonObject detail) {
    return m_worker.submit<void>(
        [state = m_state, actor = m_actor, action = std::move(action), detail = std::move(detail),
         station = m_worker.station()](const Connection& c) -> Result<void> {
            if (!state->sessionId) {
                return std::unexpected(state->beginError);
            }
            return SessionRepository(c, station)
                .logSessionEvent(actor, *state->sessionId, action, detail);
        });
}

std::future<Result<ExoEvent>> SessionRecorder::recordExoEvent(ExoEvent event) {
    return m_worker.submit<ExoEvent>(
        [state = m_state, actor = m_actor, event = std::move(event),
         station = m_worker.station()](const Connection& c) mutable -> Result<ExoEvent> {
            if (!state->sessionId) {
                return std::unexpected(state->beginError);
            }
            event.sessionId = *state->sessionId;
            return SessionRepository(c, station).addExoEvent(actor, event);
        });
}

std::future<Result<void>> SessionRecorder::renewLease() {
    return m_worker.submit<void>(
        [state = m_state, holder = m_leaseHolder,
         station = m_worker.station()](const Connection& c) -> Result<void> {
            if (!state->sessionId) {
                return std::unexpected(state->beginError);
            }
            return SessionRepository(c, station).renewLease(*state->sessionId, holder);
        });
}

std::future<Result<Session>> SessionRecorder::finish(SessionStatus status) {
    return m_worker.submit<Session>(
        [state = m_state, actor = m_actor, status,
         station = m_worker.station()](const Connection& c) -> Result<Session> {
            if (!state->sessionId) {
                return std::unexpected(state->beginError);
            }
            return SessionRepository(c, station).finish(actor, *state->sessionId, status);
        });
}

} // namespace neurohand::db
