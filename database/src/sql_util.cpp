// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <QJsonDocument>
#include <QSqlDriver>
#include <QTimeZone>

#include <sqlite3.h>

namespace neurohand::db::detail {

namespace {

/// SQLite primary result codes (the driver reports them, possibly extended, as text).
constexpr int kSqliteBusy = 5;
constexpr int kSqliteLocked = 6;
constexpr int kSqliteReadOnly = 8;
constexpr int kSqliteConstraint = 19;

} // namespace

Result<void> checkFileInPlace(const Connection& connection, const QString& what) {
    if (connection.backend() != Backend::Sqlite) {
        return {};
    }
    const QVariant handle = connection.sql().driver()->handle();
    if (!handle.isValid() || qstrcmp(handle.typeName(), "sqlite3*") != 0) {
        return {};
    }
    sqlite3* db = *static_cast<sqlite3* const*>(handle.constData());
    int moved = 0;
    if (db != nullptr &&
        sqlite3_file_control(db, "main", SQLITE_FCNTL_HAS_MOVED, &moved) == SQLITE_OK &&
        moved != 0) {
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: %2: the records file was moved, replaced or deleted while "
                                   "it was open; nothing more is written to it (put it back or "
                                   "open the records again)")
                        .arg(connection.location(), what)
                        .toStdString());
    }
    return {};
}

Error sqlError(const Connection& connection, const QString& what, const QSqlError& error) {
    const QString native = error.nativeErrorCode();
    QString hint;
    if (connection.backend() == Backend::Sqlite) {
        bool ok = false;
        const int code = native.toInt(&ok) & 0xff;
        if (ok && (code == kSqliteBusy || code == kSqliteLocked)) {
            hint = QStringLiteral("the database is locked by another program or station; "
                                  "nothing was changed, try again: ");
        } else if (ok && code == kSqliteReadOnly) {
            hint = QStringLiteral("the database is read-only; nothing was changed: ");
        } else if (ok && code == kSqliteConstraint) {
            hint = QStringLiteral("a rule of the records was broken: ");
        }
    } else {
        if (native == QLatin1String("55P03") || native == QLatin1String("40P01")) {
            hint = QStringLiteral("the database is locked by another station; nothing was "
                                  "changed, try again: ");
        } else if (native == QLatin1String("25006")) {
            hint = QStringLiteral("the database is read-only; nothing was changed: ");
        } else if (native.startsWith(QLatin1String("23"))) {
            hint = QStringLiteral("a rule of the records was broken: ");
        }
    }
    QString text = error.text().trimmed();
    if (text.isEmpty()) {
        text = QStringLiteral("unknown driver error");
    }
    return Error{
        ErrorCode::Database,
        QStringLiteral("%1: %2: %3%4").arg(connection.location(), what, hint, text).toStdString()};
}

Result<QSqlQuery> run(const Connection& connection, const QString& sql, const QVariantList& values,
                      const QString& what) {
    QSqlQuery query(connection.sql());
    query.setForwardOnly(true);
    if (!query.prepare(sql)) {
        return std::unexpected(sqlError(connection, what, query.lastError()));
    }
    for (const auto& value : values) {
        // A default-constructed QString would be bound as NULL; only explicit null variants
        // (QVariant(QMetaType)) mean NULL, so NOT NULL text columns get '' for an empty text.
        if (value.typeId() == QMetaType::QString && !value.isNull() && value.toString().isNull()) {
            query.addBindValue(QStringLiteral(""));
        } else {
            query.addBindValue(value);
        }
    }
    if (!query.exec()) {
        return std::unexpected(sqlError(connection, what, query.lastError()));
    }
    return query;
}

Result<QSqlQuery> runPlain(const Connection& connection, const QString& sql, const QString& what) {
    QSqlQuery query(connection.sql());
    query.setForwardOnly(true);
    if (!query.exec(sql)) {
        return std::unexpected(sqlError(connection, what, query.lastError()));
    }
    return query;
}

Result<Transaction> Transaction::begin(const Connection& connection, const QString& what) {
    if (connection.readOnly()) {
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: %2: the database is read-only; nothing was changed")
                        .arg(connection.location(), what)
                        .toStdString());
    }
    const QString sql = connection.backend() == Backend::Sqlite ? QStringLiteral("BEGIN IMMEDIATE")
                                                                : QStringLiteral("BEGIN");
    if (auto ok = runPlain(connection, sql, what); !ok) {
        return std::unexpected(ok.error());
    }
    Transaction transaction(connection, what);
    transaction.m_open = true;
    if (auto inPlace = checkFileInPlace(connection, what); !inPlace) {
        return std::unexpected(inPlace.error()); // rolled back by the destructor
    }
    return transaction;
}

Transaction::Transaction(Transaction&& other) noexcept
    : m_connection(std::move(other.m_connection))
    , m_what(std::move(other.m_what))
    , m_open(std::exchange(other.m_open, false)) {}

Transaction::~Transaction() {
    if (m_open) {
        QSqlQuery query(m_connection.sql());
        if (!query.exec(QStringLiteral("ROLLBACK"))) {
            qCWarning(lcDb) << m_connection.location() << m_what
                            << "rollback failed:" << query.lastError().text();
        }
    }
}

Result<void> Transaction::commit() {
    auto ok = runPlain(m_connection, QStringLiteral("COMMIT"), m_what);
    if (!ok) {
        return std::unexpected(ok.error());
    }
    m_open = false;
    // Moved between BEGIN and COMMIT: committed to a file that is gone, so not stored.
    return checkFileInPlace(m_connection, m_what);
}

QVariant timeToDb(const QDateTime& time) {
    if (!time.isValid()) {
        return QVariant(QMetaType::fromType<QString>());
    }
    return time.toUTC().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ"));
}

QDateTime timeFromDb(const QVariant& value) {
    if (value.isNull()) {
        return {};
    }
    QDateTime time = QDateTime::fromString(value.toString(), Qt::ISODateWithMs);
    return time.isValid() ? time.toUTC() : QDateTime();
}

QVariant dateToDb(const QDate& date) {
    if (!date.isValid()) {
        return QVariant(QMetaType::fromType<QString>());
    }
    return date.toString(Qt::ISODate);
}

QDate dateFromDb(const QVariant& value) {
    if (value.isNull()) {
        return {};
    }
    return QDate::fromString(value.toString(), Qt::ISODate);
}

QVariant optionalId(const std::optional<RowId>& id) {
    if (!id) {
        return QVariant(QMetaType::fromType<qlonglong>());
    }
    return QVariant::fromValue(static_cast<qlonglong>(*id));
}

std::optional<RowId> optionalIdFromDb(const QVariant& value) {
    if (value.isNull()) {
        return std::nullopt;
    }
    return value.toLongLong();
}

QDateTime nowUtc() {
    const auto now = QDateTime::currentDateTimeUtc();
    return QDateTime::fromMSecsSinceEpoch(now.toMSecsSinceEpoch(), QTimeZone::utc());
}

Result<QDateTime> serverNow(const Connection& connection) {
    if (connection.backend() == Backend::Sqlite) {
        return nowUtc();
    }
    auto query =
        runPlain(connection,
                 QStringLiteral(
                     "SELECT CAST(floor(extract(epoch FROM clock_timestamp()) * 1000) AS BIGINT)"),
                 QStringLiteral("read the server's clock"));
    if (!query) {
        return std::unexpected(query.error());
    }
    if (!query->next()) {
        return fail(ErrorCode::Database, QStringLiteral("%1: read the server's clock: no row")
                                             .arg(connection.location())
                                             .toStdString());
    }
    return QDateTime::fromMSecsSinceEpoch(query->value(0).toLongLong(), QTimeZone::utc());
}

Result<void> checkActor(const Connection& connection, const Actor& actor, bool needsAdministrator,
                        const QString& what) {
    if (!actor.therapistId) {
        if (needsAdministrator && !actor.isAdministrator()) {
            return fail(ErrorCode::Safety,
                        QStringLiteral("%1: permission denied: only administrators may do this")
                            .arg(what)
                            .toStdString());
        }
        return {};
    }
    auto q = run(connection,
                 QStringLiteral("SELECT role, active FROM therapists WHERE id = ?%1")
                     .arg(connection.backend() == Backend::Postgres ? QStringLiteral(" FOR SHARE")
                                                                    : QString()),
                 {optionalId(actor.therapistId)}, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (!q->next() || q->value(1).toInt() == 0) {
        return fail(ErrorCode::Safety,
                    QStringLiteral("%1: the account %2 is deactivated; its login has ended (log "
                                   "in again with an active account); nothing was changed")
                        .arg(what, actor.name)
                        .toStdString());
    }
    if (needsAdministrator && q->value(0).toString() != toDbString(Role::Administrator)) {
        return fail(ErrorCode::Safety,
                    QStringLiteral("%1: permission denied: only administrators may do this (%2 "
                                   "is a therapist now)")
                        .arg(what, actor.name)
                        .toStdString());
    }
    return {};
}

Result<void> writeAudit(const Connection& connection, const Actor& actor, const QString& action,
                        const QString& entity, std::optional<RowId> entityId,
                        const std::optional<QJsonObject>& before,
                        const std::optional<QJsonObject>& after) {
    const auto json = [](const std::optional<QJsonObject>& object) {
        if (!object) {
            return QVariant(QMetaType::fromType<QString>());
        }
        return QVariant(QString::fromUtf8(QJsonDocument(*object).toJson(QJsonDocument::Compact)));
    };
    auto ok =
        run(connection,
            QStringLiteral("INSERT INTO audit_log (at, actor_id, actor, action, entity, "
                           "entity_id, before_json, after_json) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
            {timeToDb(nowUtc()), optionalId(actor.therapistId), actor.name, action, entity,
             optionalId(entityId), json(before), json(after)},
            QStringLiteral("write audit log (%1 %2)").arg(action, entity));
    if (!ok) {
        return std::unexpected(ok.error());
    }
    return {};
}

Result<void> writeAuditEntry(const Connection& connection, const Actor& actor,
                             const QString& action, const QString& entity,
                             std::optional<RowId> entityId, const QJsonObject& after,
                             const QString& what) {
    auto transaction = Transaction::begin(connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (auto ok = checkActor(connection, actor, false, what); !ok) {
        return ok;
    }
    if (auto ok = writeAudit(connection, actor, action, entity, entityId, std::nullopt, after);
        !ok) {
        return std::unexpected(ok.error());
    }
    return transaction->commit();
}

Result<RowId> insertReturningId(const Connection& connection, const QString& sql,
                                const QVariantList& values, const QString& what) {
    auto query = run(connection, sql + QStringLiteral(" RETURNING id"), values, what);
    if (!query) {
        return std::unexpected(query.error());
    }
    if (!query->next()) {
        return fail(ErrorCode::Database, QStringLiteral("%1: %2: no id returned")
                                             .arg(connection.location(), what)
                                             .toStdString());
    }
    return query->value(0).toLongLong();
}

} // namespace neurohand::db::detail
