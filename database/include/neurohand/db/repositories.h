// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>

#include <QJsonObject>

#include <chrono>
#include <optional>
#include <vector>

/// Typed repositories over one open Connection (SQLite or PostgreSQL, same SQL). Threading: a
/// repository is used on the thread that opened its connection; from the GUI, do writes through
/// DatabaseWorker (worker.h). Every create/update/delete runs in one transaction together with
/// its audit_log row, so either both are stored or neither. Errors: InvalidInput naming the
/// field for bad values, Safety for a permission the actor lacks, Database for SQL failures
/// (locked, read-only, server gone), each naming the database.
namespace neurohand::db {

/// Table `patients`.
class PatientRepository {
public:
    explicit PatientRepository(Connection connection)
        : m_connection(std::move(connection)) {}

    /// Checks every field against the rules in PatientInput; InvalidInput names the field.
    [[nodiscard]] static Result<void> validate(const PatientInput& input);

    /// Adds a patient. InvalidInput for a bad field or a code that already exists.
    [[nodiscard]] Result<Patient> create(const Actor& actor, const PatientInput& input);
    /// Replaces the fields of patient `id` (the code may change if still unique).
    [[nodiscard]] Result<Patient> update(const Actor& actor, RowId id, const PatientInput& input);
    /// Deletes patient `id` with all sessions, trials, calibrations and exoskeleton events.
    /// Administrators only (Safety otherwise). The audit log keeps the deleted fields.
    [[nodiscard]] Result<void> remove(const Actor& actor, RowId id);

    [[nodiscard]] Result<std::optional<Patient>> findById(RowId id) const;
    [[nodiscard]] Result<std::optional<Patient>> findByCode(const QString& code) const;
    /// All patients ordered by code.
    [[nodiscard]] Result<std::vector<Patient>> list() const;

private:
    Connection m_connection;
};

/// A running session's lease is live while its holder renewed it within this time, measured
/// on the database server's clock (PostgreSQL's clock_timestamp(); the local clock for SQLite),
/// so that the stations' clocks need not agree. After it, the lease is stale: the holder is
/// taken to have crashed, and markInterrupted() may recover the session as interrupted.
inline constexpr std::chrono::seconds kLeaseStaleAfter{15};
/// How often a lease holder calls renewLease(): 7 renewals in a row may be lost or delayed
/// (a busy database, a paused process) before the lease goes stale.
inline constexpr std::chrono::seconds kLeaseRenewInterval{2};

/// A new lease holder identity: "<station>:<process id>:<16 random hex digits>", unique per
/// call, so that two programs on one station (or one program's two sessions) never share one.
[[nodiscard]] QString makeLeaseHolder(const QString& station);

/// Tables `sessions`, `calibrations`, `trials`, `exo_events`: what a running session writes.
/// This is the trial writer the GUI and `neurohand-cli demo` use (through SessionRecorder).
///
/// One live session per database at a time: every running session holds a lease (holder
/// identity + the server time of its last renewal, columns of `sessions` since schema
/// version 5). begin() refuses while another running session's lease is live; the holder keeps
/// it live with renewLease() every kLeaseRenewInterval; a program that starts while another
/// one's session is live leaves that session alone (markInterrupted() only recovers stale
/// leases).
class SessionRepository {
public:
    /// `station` names this computer (default: the host name): recorded in the sessions it
    /// begins, and the station whose lease-less (pre-version-5) running sessions
    /// markInterrupted() recovers.
    explicit SessionRepository(Connection connection, QString station = {});

    /// Starts a session (status running) holding its lease: `start.leaseHolder`, or a new
    /// makeLeaseHolder(station()) when empty (returned in the Session). InvalidInput for an
    /// unknown patient, an empty device or a holder longer than 200 characters; Database,
    /// naming the other session's station, holder and last renewal, when another running
    /// session's lease is live (nothing is written). Stale leases do not block.
    [[nodiscard]] Result<Session> begin(const Actor& actor, const SessionStart& start);
    /// Renews the lease of running session `sessionId` held by `holder` (server time; no audit
    /// row). A stale lease that was not yet recovered is renewed too, unless another session
    /// began meanwhile. Database, saying by whom and how, when the session is no longer running
    /// under `holder` ("the session's lease was ended by ... (the session is interrupted)") or
    /// another session holds the database ("taken over by ..."); InvalidInput for an unknown
    /// session.
    [[nodiscard]] Result<void> renewLease(RowId sessionId, const QString& holder);
    /// The running session whose lease is live (the most recently renewed if, after a stale
    /// lease, there are several), or empty.
    [[nodiscard]] Result<std::optional<LiveSessionInfo>> liveSession() const;
    /// Stores one trial in its own transaction; when this returns success the trial is on disk.
    /// The session must be running; `index` must be new for the session.
    [[nodiscard]] Result<TrialRecord> addTrial(const Actor& actor, const TrialRecord& trial);
    [[nodiscard]] Result<CalibrationRecord> addCalibration(const Actor& actor,
                                                           const CalibrationRecord& calibration);
    [[nodiscard]] Result<ExoEvent> addExoEvent(const Actor& actor, const ExoEvent& event);
    /// Ends a running session as Completed or Interrupted at `endedAt` (invalid: now), with
    /// why an interrupted one ended (a completed one takes only Unknown).
    [[nodiscard]] Result<Session> finish(const Actor& actor, RowId sessionId, SessionStatus status,
                                         QDateTime endedAt = {},
                                         SessionEndCause cause = SessionEndCause::Unknown);
    /// Recovers crashed sessions (call at program start): marks interrupted every running
    /// session whose lease is stale (any station: the lease says its holder stopped renewing)
    /// and every running session of this station without a lease (stored before schema
    /// version 5). Live leases, of this station or another, are left alone, so a second
    /// program on the same records never ends a session that is still running. The end time
    /// is the last time the session was known to run: the later of its last trial's onset and
    /// its last lease renewal (or the start); the audit entry ("interrupted") names the
    /// recovering station. Returns how many sessions were marked. begin() does the same
    /// before a new session, so a program that was restarted while its killed session's lease
    /// was still live leaves no second session "running".
    [[nodiscard]] Result<int> markInterrupted(const Actor& actor);

    [[nodiscard]] Result<std::optional<Session>> find(RowId sessionId) const;
    /// Sessions of a patient, oldest first.
    [[nodiscard]] Result<std::vector<Session>> sessionsOf(RowId patientId) const;
    /// Trials of a session by index.
    [[nodiscard]] Result<std::vector<TrialRecord>> trialsOf(RowId sessionId) const;
    [[nodiscard]] Result<std::vector<CalibrationRecord>> calibrationsOf(RowId sessionId) const;
    /// The accepted calibrations of a patient over all sessions, newest first (the first is
    /// the one in force; the next is where "roll back" goes).
    [[nodiscard]] Result<std::vector<CalibrationRecord>>
    acceptedCalibrationsOf(RowId patientId) const;
    /// Writes an audit_log row about session `sessionId` (entity "sessions") with `detail` as the
    /// after-JSON, e.g. action "contact-override" with the reason and the bad electrodes.
    [[nodiscard]] Result<void> logSessionEvent(const Actor& actor, RowId sessionId,
                                               const QString& action, const QJsonObject& detail);
    [[nodiscard]] Result<std::vector<ExoEvent>> exoEventsOf(RowId sessionId) const;

    [[nodiscard]] const QString& station() const noexcept { return m_station; }

private:
    /// markInterrupted()'s work inside the caller's transaction (also begin()'s).
    [[nodiscard]] Result<int> markStale(const Actor& actor, const QDateTime& serverNow,
                                        const QString& what);

    Connection m_connection;
    QString m_station;
};

/// Reads table `audit_log` (written by the other repositories and AccountService).
class AuditLogRepository {
public:
    explicit AuditLogRepository(Connection connection)
        : m_connection(std::move(connection)) {}

    /// Newest first, at most `limit` rows, optionally only one table's entries.
    [[nodiscard]] Result<std::vector<AuditEntry>> recent(int limit,
                                                         const QString& entity = {}) const;

    /// Writes one row that no other repository writes, e.g. the station set-up of the first
    /// run (action "station-setup", entity "station", `detail` as the after-JSON). InvalidInput
    /// for an empty action or entity (1..64 characters each).
    [[nodiscard]] Result<void> record(const Actor& actor, const QString& action,
                                      const QString& entity, const QJsonObject& detail);

    /// Records that `actor` changed where this station keeps its records (action
    /// "database-location", entity "settings", before/after {"location": ...}); passwords in
    /// URLs are never written (locationWithoutPassword()). Administrators only, checked against
    /// the database in the same transaction: Safety otherwise, and nothing is written. Call it
    /// before storing the new location; written to the records in use (the old location).
    [[nodiscard]] Result<void> recordDatabaseLocationChange(const Actor& actor, const QString& from,
                                                            const QString& to);

private:
    Connection m_connection;
};

} // namespace neurohand::db
