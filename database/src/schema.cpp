// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/schema.h>

#include <array>

namespace neurohand::db {

namespace {

using detail::runPlain;

/// One migration: statements with dialect placeholders {pk}, {real}.
struct Migration {
    int version;
    std::initializer_list<const char*> statements;
};

// Column types portable between SQLite and PostgreSQL: times are UTC ISO-8601 TEXT, booleans
// are INTEGER 0/1 with CHECKs, enums are TEXT with CHECKs (readable by outside tools).
const std::array kMigrations = {
    Migration{1,
              {
                  R"(CREATE TABLE therapists (
    id {pk},
    username TEXT NOT NULL UNIQUE,
    display_name TEXT NOT NULL,
    role TEXT NOT NULL CHECK (role IN ('therapist', 'admin')),
    password_hash TEXT NOT NULL,
    active INTEGER NOT NULL DEFAULT 1 CHECK (active IN (0, 1)),
    failed_logins INTEGER NOT NULL DEFAULT 0,
    locked_until TEXT,
    created_at TEXT NOT NULL,
    password_changed_at TEXT NOT NULL))",
                  R"(CREATE TABLE patients (
    id {pk},
    code TEXT NOT NULL UNIQUE,
    name TEXT NOT NULL,
    birth_year INTEGER NOT NULL CHECK (birth_year >= 1900),
    affected_hand TEXT NOT NULL CHECK (affected_hand IN ('left', 'right', 'both')),
    stroke_date TEXT,
    notes TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL,
    updated_at TEXT NOT NULL))",
                  R"(CREATE TABLE sessions (
    id {pk},
    patient_id BIGINT NOT NULL REFERENCES patients (id) ON DELETE CASCADE,
    therapist_id BIGINT REFERENCES therapists (id) ON DELETE SET NULL,
    mode TEXT NOT NULL CHECK (mode IN ('active', 'passive', 'calibration')),
    eeg_device TEXT NOT NULL,
    exo_device TEXT NOT NULL,
    model_bundle_hash TEXT NOT NULL,
    station TEXT NOT NULL,
    started_at TEXT NOT NULL,
    ended_at TEXT,
    status TEXT NOT NULL CHECK (status IN ('running', 'completed', 'interrupted')),
    notes TEXT NOT NULL DEFAULT ''))",
                  R"(CREATE TABLE calibrations (
    id {pk},
    session_id BIGINT NOT NULL REFERENCES sessions (id) ON DELETE CASCADE,
    created_at TEXT NOT NULL,
    trials INTEGER NOT NULL CHECK (trials >= 0),
    accuracy {real} NOT NULL,
    accuracy_ci_low {real} NOT NULL,
    accuracy_ci_high {real} NOT NULL,
    ica_components_removed TEXT NOT NULL DEFAULT '',
    accepted INTEGER NOT NULL CHECK (accepted IN (0, 1))))",
                  R"(CREATE TABLE trials (
    id {pk},
    session_id BIGINT NOT NULL REFERENCES sessions (id) ON DELETE CASCADE,
    trial_index INTEGER NOT NULL CHECK (trial_index >= 0),
    cue TEXT NOT NULL CHECK (cue IN ('rest', 'move')),
    onset_at TEXT NOT NULL,
    onset_sec {real} NOT NULL,
    decoded TEXT NOT NULL CHECK (decoded IN ('rest', 'move', 'none')),
    probability_mean {real} NOT NULL,
    probability_min {real} NOT NULL,
    probability_max {real} NOT NULL,
    windows INTEGER NOT NULL,
    latency_ms {real} NOT NULL,
    correct INTEGER CHECK (correct IN (0, 1)),
    gate_reasons TEXT NOT NULL DEFAULT '',
    UNIQUE (session_id, trial_index)))",
                  R"(CREATE TABLE exo_events (
    id {pk},
    session_id BIGINT NOT NULL REFERENCES sessions (id) ON DELETE CASCADE,
    trial_id BIGINT REFERENCES trials (id) ON DELETE SET NULL,
    at TEXT NOT NULL,
    kind TEXT NOT NULL,
    detail TEXT NOT NULL DEFAULT ''))",
                  R"(CREATE TABLE audit_log (
    id {pk},
    at TEXT NOT NULL,
    actor_id BIGINT REFERENCES therapists (id) ON DELETE SET NULL,
    actor TEXT NOT NULL,
    action TEXT NOT NULL,
    entity TEXT NOT NULL,
    entity_id BIGINT,
    before_json TEXT,
    after_json TEXT))",
              }},
    Migration{2,
              {
                  "CREATE INDEX sessions_by_patient ON sessions (patient_id, started_at)",
                  "CREATE INDEX sessions_by_status ON sessions (status, station)",
                  "CREATE INDEX trials_by_session ON trials (session_id, trial_index)",
                  "CREATE INDEX exo_events_by_session ON exo_events (session_id, at)",
                  "CREATE INDEX audit_log_by_time ON audit_log (at)",
              }},
    // Version 3: a calibration names the bundle it produced and the base model's accuracy on
    // the same trials, so that the therapist can roll back to an earlier calibration.
    Migration{3,
              {
                  "ALTER TABLE calibrations ADD COLUMN bundle_path TEXT NOT NULL DEFAULT ''",
                  "ALTER TABLE calibrations ADD COLUMN base_accuracy {real} NOT NULL DEFAULT 0",
                  "ALTER TABLE calibrations ADD COLUMN base_accuracy_ci_low {real} NOT NULL "
                  "DEFAULT 0",
                  "ALTER TABLE calibrations ADD COLUMN base_accuracy_ci_high {real} NOT NULL "
                  "DEFAULT 0",
              }},
    // Version 4: the decoder a calibration kept ("base", "mdm", "ts+logreg", ...; empty for
    // calibrations stored before calibration chose the decoder).
    Migration{4,
              {
                  "ALTER TABLE calibrations ADD COLUMN decoder TEXT NOT NULL DEFAULT ''",
              }},
    // Version 5: the lease of a running session (one live session per database): who holds
    // it and the server time of its last renewal. NULL in sessions stored before; those have
    // no lease, and recovery treats them by station as before.
    Migration{5,
              {
                  "ALTER TABLE sessions ADD COLUMN lease_holder TEXT",
                  "ALTER TABLE sessions ADD COLUMN lease_renewed_at TEXT",
              }},
    // Version 6: the clinic's documentation. The mode as chosen (column `mode` keeps its three
    // values, assist-as-needed sessions say "active" there) and who closed the hand in each
    // trial; both NULL in rows stored before, which could not record them. Outcome measures,
    // session notes with fatigue/pain ratings, adverse events and therapy plans.
    Migration{6,
              {
                  "ALTER TABLE sessions ADD COLUMN mode_chosen TEXT CHECK (mode_chosen IN "
                  "('active', 'passive', 'calibration', 'assist-as-needed'))",
                  "ALTER TABLE trials ADD COLUMN hand_closed_by TEXT CHECK (hand_closed_by IN "
                  "('none', 'patient', 'assist', 'device'))",
                  R"(CREATE TABLE outcome_measures (
    id {pk},
    patient_id BIGINT NOT NULL REFERENCES patients (id) ON DELETE CASCADE,
    therapist_id BIGINT REFERENCES therapists (id) ON DELETE SET NULL,
    scale TEXT NOT NULL CHECK (scale IN ('fma-ue', 'arat', 'bbt')),
    assessed_on TEXT NOT NULL,
    total INTEGER NOT NULL CHECK (total >= 0),
    items_json TEXT NOT NULL DEFAULT '{}',
    notes TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL))",
                  "CREATE INDEX outcome_measures_by_patient ON outcome_measures (patient_id, "
                  "assessed_on)",
                  R"(CREATE TABLE session_notes (
    session_id BIGINT PRIMARY KEY REFERENCES sessions (id) ON DELETE CASCADE,
    notes TEXT NOT NULL DEFAULT '',
    fatigue_before INTEGER CHECK (fatigue_before BETWEEN 0 AND 10),
    fatigue_after INTEGER CHECK (fatigue_after BETWEEN 0 AND 10),
    pain_before INTEGER CHECK (pain_before BETWEEN 0 AND 10),
    pain_after INTEGER CHECK (pain_after BETWEEN 0 AND 10),
    updated_at TEXT NOT NULL))",
                  R"(CREATE TABLE adverse_events (
    id {pk},
    patient_id BIGINT NOT NULL REFERENCES patients (id) ON DELETE CASCADE,
    session_id BIGINT REFERENCES sessions (id) ON DELETE SET NULL,
    therapist_id BIGINT REFERENCES therapists (id) ON DELETE SET NULL,
    occurred_at TEXT NOT NULL,
    event_type TEXT NOT NULL CHECK (event_type IN ('skin-redness', 'skin-abrasion', 'pain',
        'fatigue', 'discomfort', 'headache', 'dizziness', 'muscle-spasm', 'device-malfunction',
        'other')),
    severity TEXT NOT NULL CHECK (severity IN ('mild', 'moderate', 'severe')),
    description TEXT NOT NULL DEFAULT '',
    action_taken TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL))",
                  "CREATE INDEX adverse_events_by_patient ON adverse_events (patient_id, "
                  "occurred_at)",
                  R"(CREATE TABLE therapy_plans (
    id {pk},
    patient_id BIGINT NOT NULL REFERENCES patients (id) ON DELETE CASCADE,
    therapist_id BIGINT REFERENCES therapists (id) ON DELETE SET NULL,
    starts_on TEXT NOT NULL,
    sessions_per_week INTEGER NOT NULL CHECK (sessions_per_week BETWEEN 1 AND 14),
    runs_per_session INTEGER NOT NULL CHECK (runs_per_session BETWEEN 1 AND 10),
    minutes_per_run INTEGER NOT NULL CHECK (minutes_per_run BETWEEN 1 AND 60),
    total_sessions INTEGER NOT NULL CHECK (total_sessions BETWEEN 1 AND 500),
    notes TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL))",
                  "CREATE INDEX therapy_plans_by_patient ON therapy_plans (patient_id, starts_on)",
              }},
    // Version 7: the SHA-256 of the calibrated bundle's model.json (which holds the hashes of
    // its parts) when the calibration was stored, so that a bundle changed on disk afterwards
    // is not used for the patient. Empty in rows stored before, which were not fingerprinted.
    Migration{7,
              {
                  "ALTER TABLE calibrations ADD COLUMN bundle_hash TEXT NOT NULL DEFAULT ''",
              }},
    // Version 8: why an interrupted session ended (the therapist ended it early, STOP, a
    // device or records fault, the program closed), so that a session ended on purpose is not
    // read as a fault. NULL for completed sessions, rows stored before and sessions recovery
    // marked interrupted (nothing recorded why).
    Migration{8,
              {
                  "ALTER TABLE sessions ADD COLUMN end_cause TEXT CHECK (end_cause IN "
                  "('therapist', 'stop', 'fault', 'program-closed'))",
              }},
};

QString dialect(const Connection& connection, const char* statement) {
    QString sql = QString::fromUtf8(statement);
    if (connection.backend() == Backend::Sqlite) {
        sql.replace(QLatin1String("{pk}"), QLatin1String("INTEGER PRIMARY KEY AUTOINCREMENT"));
        sql.replace(QLatin1String("{real}"), QLatin1String("REAL"));
    } else {
        sql.replace(QLatin1String("{pk}"),
                    QLatin1String("BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY"));
        sql.replace(QLatin1String("{real}"), QLatin1String("DOUBLE PRECISION"));
    }
    return sql;
}

Result<int> readVersion(const Connection& connection) {
    if (connection.backend() == Backend::Sqlite) {
        auto query = runPlain(connection, QStringLiteral("PRAGMA user_version"),
                              QStringLiteral("read schema version"));
        if (!query) {
            return std::unexpected(query.error());
        }
        return query->next() ? query->value(0).toInt() : 0;
    }
    auto exists = runPlain(connection, QStringLiteral("SELECT to_regclass('neurohand_schema')"),
                           QStringLiteral("read schema version"));
    if (!exists) {
        return std::unexpected(exists.error());
    }
    if (!exists->next() || exists->value(0).isNull()) {
        return 0;
    }
    auto query = runPlain(connection, QStringLiteral("SELECT max(version) FROM neurohand_schema"),
                          QStringLiteral("read schema version"));
    if (!query) {
        return std::unexpected(query.error());
    }
    return query->next() ? query->value(0).toInt() : 0;
}

Error tooNew(const Connection& connection, int found, int supported) {
    return Error{ErrorCode::Database,
                 QStringLiteral("%1: the records were written by a newer NeuroHand (schema version "
                                "%2, this program knows up to %3); nothing was changed, install "
                                "the newer version")
                     .arg(connection.location())
                     .arg(found)
                     .arg(supported)
                     .toStdString()};
}

} // namespace

Result<int> schemaVersion(const Connection& connection) {
    return readVersion(connection);
}

Result<void> migrate(const Connection& connection, int targetVersion) {
    auto current = readVersion(connection);
    if (!current) {
        return std::unexpected(current.error());
    }
    if (*current > targetVersion) {
        return std::unexpected(tooNew(connection, *current, targetVersion));
    }
    if (*current == targetVersion) {
        return {};
    }
    if (connection.readOnly()) {
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: the records need an upgrade from schema version %2 to %3 "
                                   "but the database is read-only; nothing was changed")
                        .arg(connection.location())
                        .arg(*current)
                        .arg(targetVersion)
                        .toStdString());
    }
    for (const auto& migration : kMigrations) {
        if (migration.version > targetVersion) {
            break;
        }
        const QString what = QStringLiteral("migrate schema to version %1").arg(migration.version);
        auto transaction = detail::Transaction::begin(connection, what);
        if (!transaction) {
            return std::unexpected(transaction.error());
        }
        if (connection.backend() == Backend::Postgres) {
            // Two stations starting at once: the second waits here, then sees the new version.
            for (const auto* sql :
                 {"CREATE TABLE IF NOT EXISTS neurohand_schema (version INTEGER NOT NULL)",
                  "LOCK TABLE neurohand_schema IN EXCLUSIVE MODE"}) {
                if (auto ok = runPlain(connection, QString::fromLatin1(sql), what); !ok) {
                    return std::unexpected(ok.error());
                }
            }
        }
        // Re-read inside the transaction: another process may have migrated meanwhile.
        auto now = readVersion(connection);
        if (!now) {
            return std::unexpected(now.error());
        }
        if (*now > targetVersion) {
            return std::unexpected(tooNew(connection, *now, targetVersion));
        }
        if (*now >= migration.version) {
            continue;
        }
        for (const auto* statement : migration.statements) {
            if (auto ok = runPlain(connection, dialect(connection, statement), what); !ok) {
                return std::unexpected(ok.error());
            }
        }
        const QString bump =
            connection.backend() == Backend::Sqlite
                ? QStringLiteral("PRAGMA user_version = %1").arg(migration.version)
                : QStringLiteral("DELETE FROM neurohand_schema; INSERT INTO neurohand_schema "
                                 "(version) VALUES (%1)")
                      .arg(migration.version);
        for (const auto& statement : bump.split(QStringLiteral("; "))) {
            if (auto ok = runPlain(connection, statement, what); !ok) {
                return std::unexpected(ok.error());
            }
        }
        if (auto ok = transaction->commit(); !ok) {
            return ok;
        }
        qCInfo(lcDb) << connection.location() << "migrated to schema version" << migration.version;
    }
    return {};
}

Result<Connection> openRecords(const QString& location, const QString& connectionName,
                               const OpenOptions& options) {
    auto connection = openDatabase(location, connectionName, options);
    if (!connection) {
        return connection;
    }
    if (auto ok = migrate(*connection); !ok) {
        closeConnection(connectionName);
        return std::unexpected(ok.error());
    }
    return connection;
}

Result<QString> integrityCheck(const Connection& connection) {
    if (connection.backend() == Backend::Postgres) {
        auto query = runPlain(connection, QStringLiteral("SELECT 1"), QStringLiteral("check"));
        if (!query) {
            return std::unexpected(query.error());
        }
        return QStringLiteral("ok");
    }
    auto query = runPlain(connection, QStringLiteral("PRAGMA integrity_check"),
                          QStringLiteral("integrity check"));
    if (!query) {
        return std::unexpected(query.error());
    }
    QStringList lines;
    while (query->next()) {
        lines << query->value(0).toString();
    }
    return lines.join(QLatin1Char('\n'));
}

} // namespace neurohand::db
