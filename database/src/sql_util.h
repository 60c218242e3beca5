// SPDX-License-Identifier: GPL-3.0-or-later
// Private helpers shared by the repositories: statements with bound values, errors that name
// the database and what was being done, transactions, UTC time text.
#pragma once

#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>

#include <QJsonObject>
#include <QLoggingCategory>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>
#include <QVariantList>

#include <optional>
#include <type_traits>
#include <vector>

Q_DECLARE_LOGGING_CATEGORY(lcDb)

namespace neurohand::db::detail {

/// "<location>: <what>: <driver message>", classified: a locked or busy database and a
/// read-only database get words a therapist can act on.
[[nodiscard]] Error sqlError(const Connection& connection, const QString& what,
                             const QSqlError& error);

/// Prepares and runs `sql` with positional `?` values. The query is positioned before the first
/// row. `what` names the work for the error message ("insert patient P-001").
[[nodiscard]] Result<QSqlQuery> run(const Connection& connection, const QString& sql,
                                    const QVariantList& values, const QString& what);

/// Runs `sql` (as run()) and maps every row with `from(const QSqlQuery&)`, in the order the
/// statement returns them.
template <class RowFn>
[[nodiscard]] auto selectAll(const Connection& connection, const QString& sql,
                             const QVariantList& values, const QString& what, RowFn from)
    -> Result<std::vector<std::invoke_result_t<RowFn&, const QSqlQuery&>>> {
    auto q = run(connection, sql, values, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    std::vector<std::invoke_result_t<RowFn&, const QSqlQuery&>> rows;
    while (q->next()) {
        rows.push_back(from(*q));
    }
    return rows;
}

/// Runs `sql` (as run()) and maps its first row with `from`; no row gives std::nullopt.
template <class RowFn>
[[nodiscard]] auto selectFirst(const Connection& connection, const QString& sql,
                               const QVariantList& values, const QString& what, RowFn from)
    -> Result<std::optional<std::invoke_result_t<RowFn&, const QSqlQuery&>>> {
    using Row = std::invoke_result_t<RowFn&, const QSqlQuery&>;
    auto q = run(connection, sql, values, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (!q->next()) {
        return std::optional<Row>();
    }
    return std::optional<Row>(from(*q));
}

/// Runs a statement without values (DDL, PRAGMA).
[[nodiscard]] Result<QSqlQuery> runPlain(const Connection& connection, const QString& sql,
                                         const QString& what);

/// SQLite: Database error when the file this connection has open is no longer the one at its
/// path (renamed, deleted or replaced by another file: SQLITE_FCNTL_HAS_MOVED): writes would go
/// to a file nobody reads again, and a -wal left behind could be applied to the new file. Every
/// write transaction checks it after BEGIN and after COMMIT. Nothing to check on PostgreSQL.
[[nodiscard]] Result<void> checkFileInPlace(const Connection& connection, const QString& what);

/// A write transaction: BEGIN IMMEDIATE on SQLite (takes the write lock up front so that two
/// writers never deadlock), BEGIN on PostgreSQL. Rolls back unless commit() succeeded.
class Transaction {
public:
    [[nodiscard]] static Result<Transaction> begin(const Connection& connection,
                                                   const QString& what);
    Transaction(Transaction&& other) noexcept;
    Transaction& operator=(Transaction&&) = delete;
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    ~Transaction();

    /// Commits; when this returns success the change is on disk (synchronous=FULL).
    [[nodiscard]] Result<void> commit();

private:
    Transaction(Connection connection, QString what)
        : m_connection(std::move(connection))
        , m_what(std::move(what)) {}
    Connection m_connection;
    QString m_what;
    bool m_open = false;
};

/// UTC text "yyyy-MM-ddTHH:mm:ss.zzzZ" (sorts like time); null QVariant for an invalid time.
[[nodiscard]] QVariant timeToDb(const QDateTime& time);
[[nodiscard]] QDateTime timeFromDb(const QVariant& value);
[[nodiscard]] QVariant dateToDb(const QDate& date);
[[nodiscard]] QDate dateFromDb(const QVariant& value);
[[nodiscard]] QVariant optionalId(const std::optional<RowId>& id);
[[nodiscard]] std::optional<RowId> optionalIdFromDb(const QVariant& value);
/// Current UTC time with millisecond precision (what the database stores).
[[nodiscard]] QDateTime nowUtc();
/// The database server's current UTC time, millisecond precision: PostgreSQL's
/// clock_timestamp() (one clock for every station sharing the server), the local clock for
/// SQLite (the file is on this machine).
[[nodiscard]] Result<QDateTime> serverNow(const Connection& connection);

/// The role check of a write, made against the database inside the caller's transaction (not
/// the Actor cached at login): the program itself (no therapist id) passes; a therapist passes
/// if the account still exists and is active and, with `needsAdministrator`, is an
/// administrator now. PostgreSQL: the actor's row is read FOR SHARE, so a concurrent demotion
/// waits until this write is done. Safety otherwise: "<what>: the account <name> is
/// deactivated; its login has ended" or "<what>: permission denied: only administrators ...".
[[nodiscard]] Result<void> checkActor(const Connection& connection, const Actor& actor,
                                      bool needsAdministrator, const QString& what);

/// Appends one row to audit_log inside the caller's transaction.
[[nodiscard]] Result<void> writeAudit(const Connection& connection, const Actor& actor,
                                      const QString& action, const QString& entity,
                                      std::optional<RowId> entityId,
                                      const std::optional<QJsonObject>& before,
                                      const std::optional<QJsonObject>& after);

/// One audit_log row in a transaction of its own (an event no other table records), for
/// `what` (the operation's description in errors).
[[nodiscard]] Result<void> writeAuditEntry(const Connection& connection, const Actor& actor,
                                           const QString& action, const QString& entity,
                                           std::optional<RowId> entityId, const QJsonObject& after,
                                           const QString& what);

/// Runs an INSERT ... RETURNING id and returns the id.
[[nodiscard]] Result<RowId> insertReturningId(const Connection& connection, const QString& sql,
                                              const QVariantList& values, const QString& what);

} // namespace neurohand::db::detail
