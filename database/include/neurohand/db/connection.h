// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/error.h>

#include <QSqlDatabase>
#include <QString>

namespace neurohand::db {

/// Opens (creating if needed) the SQLite file `path` as the named connection `connectionName`,
/// with foreign keys on and write-ahead logging. One connection name per thread (Qt's rule).
/// Fails with ErrorCode::Database naming the file when the driver is missing or the file cannot
/// be opened.
[[nodiscard]] Result<QSqlDatabase> openSqlite(const QString& path, const QString& connectionName);

/// Closes and removes the named connection; safe to call when it does not exist.
void closeConnection(const QString& connectionName);

} // namespace neurohand::db
