// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>

namespace neurohand::db {

/// Schema version this program writes. SQLite keeps it in `PRAGMA user_version`, PostgreSQL in
/// the one-row table `neurohand_schema`. Migrations only go forward: 1 creates the tables,
/// 2 adds the indexes the progress report needs, 3 and 4 the calibration's bundle and decoder,
/// 5 the lease of a running session (SessionRepository), 6 the clinic's documentation (the mode
/// as chosen, who closed the hand, outcome measures, session notes, adverse events, therapy
/// plans: clinical.h).
inline constexpr int kSchemaVersion = 8;

/// The schema version of the open database (0 for an empty one).
[[nodiscard]] Result<int> schemaVersion(const Connection& connection);

/// Applies the forward migrations up to `targetVersion`, each in its own transaction together
/// with the version bump, so that a crash leaves the previous version intact. Fails, changing
/// nothing, when the database is newer than `targetVersion` or read-only and out of date.
[[nodiscard]] Result<void> migrate(const Connection& connection,
                                   int targetVersion = kSchemaVersion);

/// openDatabase() + migrate(): the way the GUI, the CLI and the database worker open records.
/// A database written by a newer NeuroHand is refused with ErrorCode::Database saying which
/// version it has; nothing is changed and the connection is removed again.
[[nodiscard]] Result<Connection> openRecords(const QString& location, const QString& connectionName,
                                             const OpenOptions& options = {});

/// SQLite: the result of `PRAGMA integrity_check` ("ok" when healthy). PostgreSQL: "ok" when
/// the server answers (the server guarantees page integrity itself).
[[nodiscard]] Result<QString> integrityCheck(const Connection& connection);

} // namespace neurohand::db
