// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>

#include <cstdint>
#include <functional>

namespace neurohand::db {

/// What a SQLite records file holds, checked before a restore.
struct BackupInfo {
    int schemaVersion = 0;
    QString integrity; ///< "ok" when PRAGMA integrity_check passed
    std::int64_t therapists = 0;
    std::int64_t patients = 0;
    std::int64_t sessions = 0;
    std::int64_t trials = 0;
};

/// Called between the steps of a backup with the pages copied so far and the total; returning
/// false cancels the backup (as an interruption would).
using BackupProgress = std::function<bool(int pagesDone, int pagesTotal)>;

/// Copies the open SQLite database `source` to `outPath` with SQLite's online backup API
/// (sqlite3_backup_* on the connection's own handle), so that a session may keep writing
/// meanwhile. Writes to "<outPath>.partial", checks the copy's integrity, flushes it to disk,
/// then renames it over `outPath` in one step (rename(2)): `outPath` is either the complete old
/// file or the complete new one, whenever the backup is interrupted or cancelled. Threading:
/// the thread of `source`. Errors: Database (PostgreSQL connection: use pg_dump; SQLite
/// failure), Io (cannot write or rename `outPath`; cancelled by `progress`).
[[nodiscard]] Result<BackupInfo> backupDatabase(const Connection& source, const QString& outPath,
                                                const BackupProgress& progress = {});

/// Opens `path` read-only and reports its schema version, integrity and row counts.
/// InvalidInput when it is not a NeuroHand SQLite file or fails the integrity check.
[[nodiscard]] Result<BackupInfo> inspectBackup(const QString& path);

/// Replaces the SQLite records at `targetPath` with the backup `backupPath`, after
/// inspectBackup() passed and the backup's schema version is not newer than this program's.
/// An existing target is only replaced with `overwrite` (InvalidInput otherwise), and only
/// while no other program uses it: refused with Database, nothing changed, while a session's
/// lease in it is live (naming the station) or while another program has it open (SQLite's
/// locks: the target is taken in exclusive locking mode first). The target is then saved as
/// "<targetPath>.before-restore-<UTC time>" so that nothing is lost; the restored records are
/// written to "<targetPath>.restore-partial", get an audit_log row (action "restore", entity
/// "database", by `actor`, naming the backup and the saved copy), and are renamed over the
/// target in one step. Returns the info of the restored file and sets `savedCopy` to the saved
/// copy (if any). A PostgreSQL URL is refused (InvalidInput: restore on the server).
[[nodiscard]] Result<BackupInfo>
restoreDatabase(const QString& backupPath, const QString& targetPath, bool overwrite,
                QString* savedCopy = nullptr,
                const Actor& actor = Actor::system(QStringLiteral("restore")));

} // namespace neurohand::db
