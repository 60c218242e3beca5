// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/error.h>

#include <QSqlDatabase>
#include <QString>

namespace neurohand::db {

/// Which SQL server a connection talks to. SQL text differs only in the schema (dialect).
enum class Backend { Sqlite, Postgres };

/// How to open a database.
struct OpenOptions {
    /// SQLite: how long a write waits for another program's write lock before failing with a
    /// "database is locked" error. PostgreSQL: statement lock timeout.
    int busyTimeoutMs = 5000;
    /// Open without write access. Also chosen automatically for a SQLite file whose
    /// permission bits deny writing (even to root), so that such a file is never modified.
    bool readOnly = false;
};

/// A named, open QtSql connection and what kind of server it reaches. Cheap to copy; all
/// copies refer to the same named connection, which belongs to the thread that opened it
/// (Qt's rule: one named connection per thread).
class Connection {
public:
    Connection() = default;
    Connection(QString name, Backend backend, QString location, bool readOnly)
        : m_name(std::move(name))
        , m_backend(backend)
        , m_location(std::move(location))
        , m_readOnly(readOnly) {}

    /// The QSqlDatabase of this connection (on the opening thread only).
    [[nodiscard]] QSqlDatabase sql() const { return QSqlDatabase::database(m_name, false); }
    [[nodiscard]] const QString& name() const noexcept { return m_name; }
    [[nodiscard]] Backend backend() const noexcept { return m_backend; }
    /// SQLite file path, or the PostgreSQL URL without its password (for error messages).
    [[nodiscard]] const QString& location() const noexcept { return m_location; }
    [[nodiscard]] bool readOnly() const noexcept { return m_readOnly; }

private:
    QString m_name;
    Backend m_backend = Backend::Sqlite;
    QString m_location;
    bool m_readOnly = false;
};

/// True when `location` is a PostgreSQL URL (postgresql:// or postgres://).
[[nodiscard]] bool isPostgresUrl(const QString& location);

/// `location` as messages and the audit log show it: a PostgreSQL URL without its password
/// (also when the URL is malformed), a file path unchanged.
[[nodiscard]] QString locationWithoutPassword(const QString& location);

/// Opens the database at `location` as the named connection `connectionName`:
/// - a SQLite file path (created if missing): foreign keys on, WAL, synchronous=FULL (every
///   committed trial survives a power cut, not only a crash; at ≤ a few commits per second
///   the extra fsync costs nothing a patient notices), busy timeout from `options`;
/// - a URL `postgresql://user:password@host:port/database[?schema=NAME]` (Qt QPSQL driver);
///   with `schema`, the schema is created if missing and used as search_path, so that several
///   installations (or tests) can share one database.
/// Does not touch the schema; see openRecords() in schema.h. Fails with ErrorCode::Database
/// naming the file or URL when the driver is missing or the database cannot be opened, and
/// with InvalidInput for a malformed URL. On failure the connection name is removed again.
[[nodiscard]] Result<Connection> openDatabase(const QString& location,
                                              const QString& connectionName,
                                              const OpenOptions& options = {});

/// Opens (creating if needed) the SQLite file `path` as the named connection `connectionName`,
/// with foreign keys on and write-ahead logging. One connection name per thread (Qt's rule).
/// Fails with ErrorCode::Database naming the file when the driver is missing or the file cannot
/// be opened.
[[nodiscard]] Result<QSqlDatabase> openSqlite(const QString& path, const QString& connectionName);

/// Closes and removes the named connection; safe to call when it does not exist. Every copy of
/// QSqlDatabase/Connection for that name must be out of use.
void closeConnection(const QString& connectionName);

} // namespace neurohand::db
