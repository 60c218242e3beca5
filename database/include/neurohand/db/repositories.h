// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>

#include <QJsonObject>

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

/// Tables `sessions`, `calibrations`, `trials`, `exo_events`: what a running session writes.
/// This is the trial writer the GUI and `neurohand-cli demo` use (through SessionRecorder).
class SessionRepository {
public:
    /// `station` names this computer (default: the host name); interrupted-session recovery
    /// only touches sessions of the same station, so PostgreSQL stations never interfere.
    explicit SessionRepository(Connection connection, QString station = {});

    /// Starts a session (status running). InvalidInput for an unknown patient or empty device.
    [[nodiscard]] Result<Session> begin(const Actor& actor, const SessionStart& start);
    /// Stores one trial in its own transaction; when this returns success the trial is on disk.
    /// The session must be running; `index` must be new for the session.
    [[nodiscard]] Result<TrialRecord> addTrial(const Actor& actor, const TrialRecord& trial);
    [[nodiscard]] Result<CalibrationRecord> addCalibration(const Actor& actor,
                                                           const CalibrationRecord& calibration);
    [[nodiscard]] Result<ExoEvent> addExoEvent(const Actor& actor, const ExoEvent& event);
    /// Ends a running session as Completed or Interrupted at `endedAt` (invalid: now).
    [[nodiscard]] Result<Session> finish(const Actor& actor, RowId sessionId, SessionStatus status,
                                         QDateTime endedAt = {});
    /// Marks every session of this station still "running" as interrupted (call once at
    /// program start, before any new session begins). The end time is the last trial's onset
    /// (or the start). Returns how many sessions were marked.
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

private:
    Connection m_connection;
};

} // namespace neurohand::db
