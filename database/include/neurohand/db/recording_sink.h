// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/records.h>
#include <neurohand/db/worker.h>
#include <neurohand/engine/session/recording_sink.h>

#include <memory>

namespace neurohand::db {

/// The patient records as a therapy session's RecordingSink: every call is queued on the
/// DatabaseWorker in order (one transaction each) and its future says whether it reached the
/// database. begin() takes the session's lease; renewLease() keeps it.
class DatabaseRecordingSink final : public engine::session::RecordingSink {
public:
    DatabaseRecordingSink(DatabaseWorker& worker, Actor actor);

    std::future<Result<void>> begin(const engine::session::SessionStartRecord& start) override;
    std::future<Result<void>> trial(const engine::session::TrialRecordData& trial) override;
    std::future<Result<void>> exoEvent(const QString& kind, const QString& detail,
                                       const QDateTime& atUtc) override;
    std::future<Result<void>>
    calibration(const engine::session::CalibrationRecordData& calibration) override;
    std::future<Result<void>> event(const QString& action, const QJsonObject& detail) override;
    std::future<Result<void>> renewLease() override;
    std::future<Result<void>> finish(engine::session::SessionEnd end) override;

    /// The session's row id once begin() succeeded (worker thread writes it; read after the
    /// begin future is ready).
    [[nodiscard]] std::optional<RowId> sessionId() const;
    /// The session's lease holder once begin() succeeded (read as sessionId()).
    [[nodiscard]] QString leaseHolder() const;

private:
    struct State {
        std::optional<RowId> sessionId; ///< worker thread only until begin() is ready
        QString leaseHolder;
        Error beginError{ErrorCode::Database, "the session was not started in the records"};
    };
    template <class F>
    std::future<Result<void>> onSession(F work);

    DatabaseWorker& m_worker;
    Actor m_actor;
    std::shared_ptr<State> m_state = std::make_shared<State>();
};

/// The records' form of a trial.
[[nodiscard]] TrialRecord toTrialRecord(const engine::session::TrialRecordData& trial);
/// The records' mode of a therapy mode (assist-as-needed is stored as such).
[[nodiscard]] SessionMode toSessionMode(engine::session::TherapyMode mode);
/// The records' form of who closed the hand.
[[nodiscard]] HandCloser toHandCloser(engine::HandCloser closer);

} // namespace neurohand::db
