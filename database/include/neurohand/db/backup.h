// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>

#include <cstdint>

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

/// Copies the open SQLite database `source` to `outPath` with SQLite's online backup API
/// (sqlite3_backup_* on the connection's own handle), so that a session may keep writing
/// meanwhile. Writes to "<outPath>.partial", checks the copy's integrity, then renames it into
/// place: `outPath` is either the complete old file or the complete new one. Threading: the
/// thread of `source`. Errors: Database (PostgreSQL connection: use pg_dump; SQLite failure),
/// Io (cannot write or rename `outPath`).
[[nodiscard]] Result<BackupInfo> backupDatabase(const Connection& source, const QString& outPath);

/// Opens `path` read-only and reports its schema version, integrity and row counts.
/// InvalidInput when it is not a NeuroHand SQLite file or fails the integrity check.
[[nodiscard]] Result<BackupInfo> inspectBackup(const QString& path);

/// Replaces the records at `targetPath` with the backup `backupPath`, after inspectBackup()
/// passed and the backup's schema version is not newer than this program's. An existing target
/// is only replaced with `overwrite` (InvalidInput otherwise), and is first saved as
/// "<targetPath>.before-restore-<UTC time>" so that nothing is lost. Uses the backup API into
/// the target, so that its WAL is handled; fails with Database when another program holds it.
/// Returns the info of the restored file and sets `savedCopy` to the saved copy (if any).
[[nodiscard]] Result<BackupInfo> restoreDatabase(const QString& backupPath,
                                                 const QString& targetPath, bool overwrite,
                                                 QString* savedCopy = nullptr);

} // namespace neurohand::db
