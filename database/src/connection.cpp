// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/connection.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QRegularExpression>
#include <QSqlError>
#include <QSqlQuery>
#include <QUrl>
#include <QUrlQuery>

Q_LOGGING_CATEGORY(lcDb, "neurohand.db")

namespace neurohand::db {

namespace {

Result<void> exec(QSqlDatabase& db, const QString& where, const QString& statement) {
    QSqlQuery query(db);
    if (!query.exec(statement)) {
        return fail(ErrorCode::Database, QStringLiteral("%1: %2 failed: %3")
                                             .arg(where, statement, query.lastError().text())
                                             .toStdString());
    }
    return {};
}

/// Removes a connection that failed half-way; `db` must be the only remaining copy.
void discard(QSqlDatabase& db, const QString& connectionName) {
    db.close();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase(connectionName);
}

bool permissionsDenyWriting(const QString& path) {
    if (!QFileInfo::exists(path)) {
        return false;
    }
    // The mode bits, not access(2): root may write anything, but a file marked read-only by
    // the clinic's administrator must stay untouched by NeuroHand too.
    const auto permissions = QFile::permissions(path);
    return !permissions.testFlag(QFileDevice::WriteOwner);
}

Result<Connection> openSqliteFile(const QString& path, const QString& connectionName,
                                  const OpenOptions& options) {
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QSQLITE"))) {
        return fail(ErrorCode::Database, "the Qt SQLite driver (QSQLITE) is not installed");
    }
    const bool readOnly = options.readOnly || permissionsDenyWriting(path);
    const QFileInfo info(path);
    if (readOnly && !info.exists()) {
        return fail(
            ErrorCode::Database,
            QStringLiteral("%1: cannot open read-only: no such file").arg(path).toStdString());
    }
    if (!readOnly && !QDir().mkpath(info.absolutePath())) {
        return fail(ErrorCode::Io, QStringLiteral("%1: cannot create folder %2")
                                       .arg(path, info.absolutePath())
                                       .toStdString());
    }
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connectionName);
    db.setDatabaseName(path);
    QString connectOptions = QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(options.busyTimeoutMs);
    if (readOnly) {
        connectOptions += QStringLiteral(";QSQLITE_OPEN_READONLY");
    }
    db.setConnectOptions(connectOptions);
    if (!db.open()) {
        const QString why = db.lastError().text();
        discard(db, connectionName);
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: cannot open: %2").arg(path, why).toStdString());
    }
    QStringList pragmas = {QStringLiteral("PRAGMA foreign_keys = ON")};
    if (!readOnly) {
        // WAL: readers never block the writer; FULL: a commit that returned survives power
        // loss (the Jetson may be unplugged mid-session), at one WAL fsync per trial.
        pragmas << QStringLiteral("PRAGMA journal_mode = WAL")
                << QStringLiteral("PRAGMA synchronous = FULL");
    }
    for (const auto& pragma : pragmas) {
        if (auto ok = exec(db, path, pragma); !ok) {
            discard(db, connectionName);
            return std::unexpected(ok.error());
        }
    }
    qCInfo(lcDb) << "opened" << path << "as" << connectionName << (readOnly ? "read-only" : "");
    return Connection(connectionName, Backend::Sqlite, path, readOnly);
}

Result<Connection> openPostgres(const QString& location, const QString& connectionName,
                                const OpenOptions& options) {
    const QUrl url(location, QUrl::StrictMode);
    const QString shown = url.isValid() ? url.toString(QUrl::RemovePassword) : location;
    const QString database = url.path().mid(1);
    if (!url.isValid() || url.host().isEmpty() || database.isEmpty() || database.contains(u'/')) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: not a PostgreSQL URL (postgresql://user:password@host:"
                                   "port/database[?schema=NAME])")
                        .arg(shown)
                        .toStdString());
    }
    const QUrlQuery query(url);
    const QString schema = query.queryItemValue(QStringLiteral("schema"));
    static const QRegularExpression kIdentifier(QStringLiteral("^[a-z_][a-z0-9_]{0,62}$"));
    if (!schema.isEmpty() && !kIdentifier.match(schema).hasMatch()) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: schema '%2' must be 1..63 of [a-z0-9_]")
                        .arg(shown, schema)
                        .toStdString());
    }
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QPSQL"))) {
        return fail(ErrorCode::Database,
                    "the Qt PostgreSQL driver (QPSQL, Debian libqt6sql6-psql) is not installed");
    }
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connectionName);
    db.setHostName(url.host());
    db.setPort(url.port(5432));
    db.setDatabaseName(database);
    db.setUserName(url.userName());
    db.setPassword(url.password());
    db.setConnectOptions(QStringLiteral("connect_timeout=5"));
    if (!db.open()) {
        const QString why = db.lastError().text();
        discard(db, connectionName);
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: cannot connect: %2").arg(shown, why).toStdString());
    }
    QStringList statements = {QStringLiteral("SET client_min_messages = warning"),
                              QStringLiteral("SET lock_timeout = %1").arg(options.busyTimeoutMs)};
    if (!schema.isEmpty()) {
        if (!options.readOnly) {
            statements << QStringLiteral("CREATE SCHEMA IF NOT EXISTS %1").arg(schema);
        }
        statements << QStringLiteral("SET search_path TO %1").arg(schema);
    }
    if (options.readOnly) {
        statements << QStringLiteral("SET default_transaction_read_only = on");
    }
    for (const auto& statement : statements) {
        if (auto ok = exec(db, shown, statement); !ok) {
            discard(db, connectionName);
            return std::unexpected(ok.error());
        }
    }
    qCInfo(lcDb) << "connected to" << shown << "as" << connectionName;
    return Connection(connectionName, Backend::Postgres, shown, options.readOnly);
}

} // namespace

bool isPostgresUrl(const QString& location) {
    return location.startsWith(QLatin1String("postgresql://")) ||
           location.startsWith(QLatin1String("postgres://"));
}

QString locationWithoutPassword(const QString& location) {
    if (!isPostgresUrl(location)) {
        return location;
    }
    const QUrl url(location, QUrl::TolerantMode);
    if (url.isValid() && !url.host().isEmpty()) {
        return url.toString(QUrl::RemovePassword);
    }
    // Malformed: drop whatever stands between "user:" and "@" without parsing further.
    static const QRegularExpression kPassword(QStringLiteral("^([a-z]+://[^:/@]*):[^@]*@"));
    QString shown = location;
    shown.replace(kPassword, QStringLiteral("\\1@"));
    return shown;
}

Result<Connection> openDatabase(const QString& location, const QString& connectionName,
                                const OpenOptions& options) {
    if (QSqlDatabase::contains(connectionName)) {
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: connection name '%2' is already in use")
                        .arg(location, connectionName)
                        .toStdString());
    }
    if (isPostgresUrl(location)) {
        return openPostgres(location, connectionName, options);
    }
    if (location.isEmpty()) {
        return fail(ErrorCode::InvalidInput, "database location is empty");
    }
    return openSqliteFile(location, connectionName, options);
}

Result<QSqlDatabase> openSqlite(const QString& path, const QString& connectionName) {
    auto connection = openSqliteFile(path, connectionName, OpenOptions{});
    if (!connection) {
        return std::unexpected(connection.error());
    }
    return connection->sql();
}

void closeConnection(const QString& connectionName) {
    if (!QSqlDatabase::contains(connectionName)) {
        return;
    }
    {
        QSqlDatabase db = QSqlDatabase::database(connectionName, false);
        db.close();
    }
    QSqlDatabase::removeDatabase(connectionName);
}

} // namespace neurohand::db
