// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>
#include <neurohand/db/repositories.h>

#include <QMetaObject>
#include <QObject>
#include <QPointer>

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

namespace neurohand::db {

/// The database worker thread: owns its own named connection (openRecords() on the worker
/// thread) and runs submitted work there one item at a time, in submission order. The GUI and
/// the real-time engine never wait on SQL: they submit and either keep the std::future or get
/// a queued callback on their own thread. Threading: every public method may be called from any
/// thread; the destructor finishes the queued work, closes the connection and joins.
class DatabaseWorker {
public:
    /// Starts the thread and opens `location` on it (waits for the open). Errors: those of
    /// openRecords(), e.g. a database from a newer schema version.
    [[nodiscard]] static Result<std::unique_ptr<DatabaseWorker>>
    start(const QString& location, const OpenOptions& options = {}, QString station = {});

    ~DatabaseWorker();
    DatabaseWorker(const DatabaseWorker&) = delete;
    DatabaseWorker& operator=(const DatabaseWorker&) = delete;

    /// Runs `work(connection)` on the worker thread; the future holds its result.
    template <class T>
    std::future<Result<T>> submit(std::function<Result<T>(const Connection&)> work) {
        auto task =
            std::make_shared<std::packaged_task<Result<T>(const Connection&)>>(std::move(work));
        auto future = task->get_future();
        post([task](const Connection& connection) { (*task)(connection); });
        return future;
    }

    /// Runs `work` on the worker thread, then `done(result)` on `context`'s thread (queued);
    /// `done` is dropped if `context` was destroyed meanwhile.
    template <class T>
    void submit(std::function<Result<T>(const Connection&)> work, QObject* context,
                std::function<void(Result<T>)> done) {
        QPointer<QObject> guard(context);
        post([work = std::move(work), guard, done = std::move(done)](const Connection& c) {
            auto result = std::make_shared<Result<T>>(work(c));
            if (guard) {
                QMetaObject::invokeMethod(
                    guard.data(), [done, result]() { done(std::move(*result)); },
                    Qt::QueuedConnection);
            }
        });
    }

    /// Name of the station recorded in sessions (host name unless given to start()).
    [[nodiscard]] const QString& station() const noexcept { return m_station; }

private:
    DatabaseWorker(QString location, OpenOptions options, QString station);
    void post(std::function<void(const Connection&)> job);
    void run(std::stop_token stop, std::promise<Result<void>> opened);

    QString m_location;
    OpenOptions m_options;
    QString m_station;
    QString m_connectionName;
    int m_reconnects = 0; ///< worker thread only: PostgreSQL connections opened again
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::deque<std::function<void(const Connection&)>> m_jobs; ///< guarded by m_mutex
    bool m_closing = false;                                    ///< guarded by m_mutex
    std::jthread m_thread;
};

/// The trial writer of one session, for the GUI and `neurohand-cli demo`: every call is queued
/// on the DatabaseWorker in order, so trials can be recorded right after begin() without
/// waiting for the session id. Each trial is its own transaction; its future becomes ready
/// when the trial is on disk. Threading: call from one thread (the session's controller).
///
/// Lease: the recorder holds its session's lease (SessionRepository) under leaseHolder(); the
/// owner calls renewLease() every kLeaseRenewInterval while the session runs, otherwise after
/// kLeaseStaleAfter another program may recover the session as interrupted.
class SessionRecorder {
public:
    /// The lease holder is a new makeLeaseHolder(worker.station()).
    SessionRecorder(DatabaseWorker& worker, Actor actor);

    /// Starts the session (status running) and takes its lease, under `start.leaseHolder` if
    /// set (it then becomes leaseHolder()), else under leaseHolder(). Fails (Database, naming
    /// the other station) while another session's lease is live.
    std::future<Result<Session>> begin(SessionStart start);
    /// Renews the session's lease (SessionRepository::renewLease). Fails if begin() failed, or
    /// with Database when the session was ended or taken over by another program meanwhile.
    std::future<Result<void>> renewLease();
    /// Who holds (or will hold) this recorder's lease.
    [[nodiscard]] const QString& leaseHolder() const noexcept { return m_leaseHolder; }
    /// Stores one trial; `sessionId` is filled in. Fails if begin() failed.
    std::future<Result<TrialRecord>> recordTrial(TrialRecord trial);
    std::future<Result<CalibrationRecord>> recordCalibration(CalibrationRecord calibration);
    std::future<Result<ExoEvent>> recordExoEvent(ExoEvent event);
    /// Writes an audit_log row about this session (SessionRepository::logSessionEvent).
    std::future<Result<void>> logEvent(QString action, QJsonObject detail);
    /// Ends the session as Completed (or Interrupted, e.g. after an e-stop).
    std::future<Result<Session>> finish(SessionStatus status = SessionStatus::Completed);

private:
    struct State {
        std::optional<RowId> sessionId; ///< worker thread only
        Error beginError{ErrorCode::Database, "the session was not started"};
    };
    DatabaseWorker& m_worker;
    Actor m_actor;
    QString m_leaseHolder;
    std::shared_ptr<State> m_state = std::make_shared<State>();
};

} // namespace neurohand::db
