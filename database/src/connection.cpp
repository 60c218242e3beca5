// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/db/connection.h>

#include <QDir>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QSqlError>
#include <QSqlQuery>

Q_LOGGING_CATEGORY(lcDb, "neurohand.db")

namespace neurohand::db {

namespace {

Result<void> exec(QSqlDatabase& db, const QString& statement) {
    QSqlQuery query(db);
    if (!query.exec(statement)) {
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: %2 failed: %3")
                        .arg(db.databaseName(), statement, query.lastError().text())
                        .toStdString());
    }
    return {};
}

} // namespace

Result<QSqlDatabase> openSqlite(const QString& path, const QString& connectionName) {
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QSQLITE"))) {
        return fail(ErrorCode::Database, "the Qt SQLite driver (QSQLITE) is not installed");
    }
    const QFileInfo info(path);
    if (!QDir().mkpath(info.absolutePath())) {
        return fail(ErrorCode::Io, QStringLiteral("%1: cannot create folder %2")
                                       .arg(path, info.absolutePath())
                                       .toStdString());
    }
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connectionName);
    db.setDatabaseName(path);
    if (!db.open()) {
        const QString why = db.lastError().text();
        db = QSqlDatabase();
        QSqlDatabase::removeDatabase(connectionName);
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: cannot open: %2").arg(path, why).toStdString());
    }
    for (const auto* pragma : {"PRAGMA foreign_keys = ON", "PRAGMA journal_mode = WAL"}) {
        if (auto ok = exec(db, QString::fromLatin1(pragma)); !ok) {
            db.close();
            return std::unexpected(ok.error());
        }
    }
    qCInfo(lcDb) << "opened" << path << "as" << connectionName;
    return db;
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
