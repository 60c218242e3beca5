// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/backup.h>
#include <neurohand/db/repositories.h>
#include <neurohand/db/schema.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlDriver>

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <memory>

namespace neurohand::db {

namespace {

constexpr int kBusyTimeoutMs = 5000;
constexpr int kPagesPerStep = 256;
constexpr int kStepPauseMs = 5;
/// How long a restore waits for another program's lock on the target before refusing.
constexpr int kHeldTimeoutMs = 1000;

struct SqliteCloser {
    void operator()(sqlite3* handle) const noexcept { sqlite3_close_v2(handle); }
};
using SqliteHandle = std::unique_ptr<sqlite3, SqliteCloser>;

Error sqliteError(const QString& path, const QString& what, sqlite3* handle, int rc) {
    const char* message = handle != nullptr ? sqlite3_errmsg(handle) : sqlite3_errstr(rc);
    return Error{
        ErrorCode::Database,
        QStringLiteral("%1: %2: %3").arg(path, what, QString::fromUtf8(message)).toStdString()};
}

Result<SqliteHandle> openRaw(const QString& path, int flags) {
    sqlite3* raw = nullptr;
    const QByteArray name = QFile::encodeName(path);
    const int rc = sqlite3_open_v2(name.constData(), &raw, flags, nullptr);
    SqliteHandle handle(raw);
    if (rc != SQLITE_OK) {
        return std::unexpected(sqliteError(path, QStringLiteral("cannot open"), raw, rc));
    }
    sqlite3_busy_timeout(raw, kBusyTimeoutMs);
    return handle;
}

/// Copies every page of `from` into `to` (both open), in steps so other writers get a turn;
/// `progress` (optional) is asked after each step whether to go on.
Result<void> copyPages(sqlite3* to, sqlite3* from, const QString& toPath,
                       const BackupProgress& progress = {}) {
    sqlite3_backup* backup = sqlite3_backup_init(to, "main", from, "main");
    if (backup == nullptr) {
        return std::unexpected(sqliteError(toPath, QStringLiteral("cannot start the backup"), to,
                                           sqlite3_errcode(to)));
    }
    int rc = SQLITE_OK;
    do {
        rc = sqlite3_backup_step(backup, kPagesPerStep);
        if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) {
            sqlite3_sleep(kStepPauseMs);
        }
        if (progress && (rc == SQLITE_OK || rc == SQLITE_DONE)) {
            const int total = sqlite3_backup_pagecount(backup);
            if (!progress(total - sqlite3_backup_remaining(backup), total)) {
                sqlite3_backup_finish(backup);
                return fail(
                    ErrorCode::Io,
                    QStringLiteral("%1: the backup was cancelled").arg(toPath).toStdString());
            }
        }
    } while (rc == SQLITE_OK || rc == SQLITE_BUSY || rc == SQLITE_LOCKED);
    sqlite3_backup_finish(backup);
    if (rc != SQLITE_DONE) {
        return std::unexpected(sqliteError(toPath, QStringLiteral("backup failed"), to, rc));
    }
    return {};
}

Result<QString> singleText(sqlite3* handle, const QString& path, const char* sql) {
    sqlite3_stmt* statement = nullptr;
    int rc = sqlite3_prepare_v2(handle, sql, -1, &statement, nullptr);
    if (rc != SQLITE_OK) {
        return std::unexpected(sqliteError(path, QString::fromLatin1(sql), handle, rc));
    }
    QStringList rows;
    while ((rc = sqlite3_step(statement)) == SQLITE_ROW) {
        const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
        rows << QString::fromUtf8(text != nullptr ? text : "");
    }
    sqlite3_finalize(statement);
    if (rc != SQLITE_DONE) {
        return std::unexpected(sqliteError(path, QString::fromLatin1(sql), handle, rc));
    }
    return rows.join(QLatin1Char('\n'));
}

Result<BackupInfo> inspectHandle(sqlite3* handle, const QString& path) {
    BackupInfo info;
    auto integrity = singleText(handle, path, "PRAGMA integrity_check");
    if (!integrity) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: not a readable SQLite database (%2)")
                        .arg(path, QString::fromStdString(integrity.error().detail))
                        .toStdString());
    }
    info.integrity = *integrity;
    if (info.integrity != QLatin1String("ok")) {
        return fail(ErrorCode::InvalidInput, QStringLiteral("%1: integrity check failed: %2")
                                                 .arg(path, info.integrity.left(200))
                                                 .toStdString());
    }
    auto version = singleText(handle, path, "PRAGMA user_version");
    if (!version) {
        return std::unexpected(version.error());
    }
    info.schemaVersion = version->toInt();
    const std::array<std::pair<const char*, std::int64_t*>, 4> counts = {
        std::pair{"SELECT count(*) FROM therapists", &info.therapists},
        std::pair{"SELECT count(*) FROM patients", &info.patients},
        std::pair{"SELECT count(*) FROM sessions", &info.sessions},
        std::pair{"SELECT count(*) FROM trials", &info.trials}};
    if (info.schemaVersion < 1) {
        return fail(
            ErrorCode::InvalidInput,
            QStringLiteral("%1: not NeuroHand records (schema version 0)").arg(path).toStdString());
    }
    for (const auto& [sql, out] : counts) {
        auto n = singleText(handle, path, sql);
        if (!n) {
            return fail(ErrorCode::InvalidInput,
                        QStringLiteral("%1: not NeuroHand records (%2)")
                            .arg(path, QString::fromStdString(n.error().detail))
                            .toStdString());
        }
        *out = n->toLongLong();
    }
    return info;
}

/// Runs one statement that returns no rows we need.
Result<void> exec(sqlite3* handle, const QString& path, const char* sql) {
    char* message = nullptr;
    const int rc = sqlite3_exec(handle, sql, nullptr, nullptr, &message);
    if (rc != SQLITE_OK) {
        const QString text = QString::fromUtf8(message != nullptr ? message : sqlite3_errstr(rc));
        sqlite3_free(message);
        return fail(
            ErrorCode::Database,
            QStringLiteral("%1: %2: %3").arg(path, QString::fromLatin1(sql), text).toStdString());
    }
    return {};
}

/// Flushes the file (or folder) `path` to the disk.
Result<void> syncPath(const QString& path) {
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        return fail(ErrorCode::Io,
                    QStringLiteral("%1: cannot open to flush").arg(path).toStdString());
    }
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    if (!ok) {
        return fail(ErrorCode::Io,
                    QStringLiteral("%1: cannot flush to disk").arg(path).toStdString());
    }
    return {};
}

/// Puts the finished file `from` in the place of `to` in one step: rename(2) replaces an
/// existing `to` atomically, so a reader (or a crash) sees the old file or the new one, never
/// neither. Flushes `from` before and the folder after, so the new name survives a power cut.
Result<void> renameOver(const QString& from, const QString& to) {
    if (auto ok = syncPath(from); !ok) {
        return ok;
    }
    if (std::rename(QFile::encodeName(from).constData(), QFile::encodeName(to).constData()) != 0) {
        return fail(ErrorCode::Io,
                    QStringLiteral("%1: cannot move %2 into place").arg(to, from).toStdString());
    }
    return syncPath(QFileInfo(to).absolutePath());
}

/// Refuses (Database) while a session's lease in the records `handle` is live: a program on
/// some station is recording into them. Records older than schema version 5 have no leases.
Result<void> refuseLiveLease(sqlite3* handle, const QString& path) {
    auto hasLeases = singleText(
        handle, path,
        "SELECT count(*) FROM pragma_table_info('sessions') WHERE name = 'lease_renewed_at'");
    if (!hasLeases) {
        return std::unexpected(hasLeases.error());
    }
    if (hasLeases->toInt() == 0) {
        return {};
    }
    sqlite3_stmt* statement = nullptr;
    const char* sql = "SELECT id, station, lease_holder, lease_renewed_at FROM sessions WHERE "
                      "status = 'running' AND lease_renewed_at >= ? ORDER BY lease_renewed_at DESC";
    int rc = sqlite3_prepare_v2(handle, sql, -1, &statement, nullptr);
    if (rc != SQLITE_OK) {
        return std::unexpected(
            sqliteError(path, QStringLiteral("read session leases"), handle, rc));
    }
    const QByteArray cutoff =
        detail::timeToDb(detail::nowUtc().addSecs(-kLeaseStaleAfter.count())).toString().toUtf8();
    sqlite3_bind_text(statement, 1, cutoff.constData(), static_cast<int>(cutoff.size()),
                      SQLITE_TRANSIENT);
    rc = sqlite3_step(statement);
    const auto column = [statement](int i) {
        const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(statement, i));
        return QString::fromUtf8(text != nullptr ? text : "");
    };
    if (rc == SQLITE_ROW) {
        const QString message =
            QStringLiteral("%1: a session is running on these records: session %2 on station %3 "
                           "(lease holder %4, renewed %5 UTC); end it first; nothing was changed")
                .arg(path, column(0), column(1), column(2), column(3));
        sqlite3_finalize(statement);
        return fail(ErrorCode::Database, message.toStdString());
    }
    sqlite3_finalize(statement);
    if (rc != SQLITE_DONE) {
        return std::unexpected(
            sqliteError(path, QStringLiteral("read session leases"), handle, rc));
    }
    return {};
}

/// Takes the records `handle` for this program alone until it is closed: exclusive locking
/// mode, out of WAL (SQLite refuses that while another connection has the file open), and an
/// exclusive lock that is then never released. Database, nothing changed, when another program
/// holds the file.
Result<void> takeExclusive(sqlite3* handle, const QString& path) {
    const auto held = [&path](const QString& why) {
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: another program has the records open (%2); close it "
                                   "first; nothing was changed")
                        .arg(path, why)
                        .toStdString());
    };
    if (auto ok = exec(handle, path, "PRAGMA locking_mode = EXCLUSIVE"); !ok) {
        return ok;
    }
    auto mode = singleText(handle, path, "PRAGMA journal_mode = DELETE");
    if (!mode) {
        return held(QString::fromStdString(mode.error().detail));
    }
    if (mode->compare(QLatin1String("delete"), Qt::CaseInsensitive) != 0) {
        return held(QStringLiteral("it stays in journal mode %1").arg(*mode));
    }
    if (auto ok = exec(handle, path, "BEGIN EXCLUSIVE"); !ok) {
        return held(QString::fromStdString(ok.error().detail));
    }
    return exec(handle, path, "COMMIT");
}

/// The audit_log row of a restore, written into the restored records themselves.
Result<void> auditRestore(sqlite3* handle, const QString& path, const Actor& actor,
                          const QJsonObject& detail) {
    sqlite3_stmt* statement = nullptr;
    const char* sql = "INSERT INTO audit_log (at, actor_id, actor, action, entity, entity_id, "
                      "before_json, after_json) VALUES (?, (SELECT id FROM therapists WHERE id = "
                      "?), ?, 'restore', 'database', NULL, NULL, ?)";
    int rc = sqlite3_prepare_v2(handle, sql, -1, &statement, nullptr);
    if (rc != SQLITE_OK) {
        return std::unexpected(
            sqliteError(path, QStringLiteral("write the restore's audit entry"), handle, rc));
    }
    const QByteArray at = detail::timeToDb(detail::nowUtc()).toString().toUtf8();
    const QByteArray name = actor.name.toUtf8();
    const QByteArray json = QJsonDocument(detail).toJson(QJsonDocument::Compact);
    sqlite3_bind_text(statement, 1, at.constData(), static_cast<int>(at.size()), SQLITE_TRANSIENT);
    if (actor.therapistId) {
        sqlite3_bind_int64(statement, 2, *actor.therapistId);
    } else {
        sqlite3_bind_null(statement, 2);
    }
    sqlite3_bind_text(statement, 3, name.constData(), static_cast<int>(name.size()),
                      SQLITE_TRANSIENT);
    sqlite3_bind_text(statement, 4, json.constData(), static_cast<int>(json.size()),
                      SQLITE_TRANSIENT);
    rc = sqlite3_step(statement);
    sqlite3_finalize(statement);
    if (rc != SQLITE_DONE) {
        return std::unexpected(
            sqliteError(path, QStringLiteral("write the restore's audit entry"), handle, rc));
    }
    return {};
}

sqlite3* handleOf(const Connection& connection) {
    const QVariant v = connection.sql().driver()->handle();
    if (!v.isValid() || qstrcmp(v.typeName(), "sqlite3*") != 0) {
        return nullptr;
    }
    return *static_cast<sqlite3* const*>(v.data());
}

} // namespace

Result<BackupInfo> backupDatabase(const Connection& source, const QString& outPath,
                                  const BackupProgress& progress) {
    if (source.backend() != Backend::Sqlite) {
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: backup of a PostgreSQL database is done on the server "
                                   "(pg_dump)")
                        .arg(source.location())
                        .toStdString());
    }
    sqlite3* from = handleOf(source);
    if (from == nullptr) {
        return fail(ErrorCode::Database, QStringLiteral("%1: the SQLite handle is not available")
                                             .arg(source.location())
                                             .toStdString());
    }
    const QFileInfo out(outPath);
    if (out.absoluteFilePath() == QFileInfo(source.location()).absoluteFilePath()) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: the backup cannot overwrite the database itself")
                        .arg(outPath)
                        .toStdString());
    }
    if (!QDir().mkpath(out.absolutePath())) {
        return fail(ErrorCode::Io, QStringLiteral("%1: cannot create folder %2")
                                       .arg(outPath, out.absolutePath())
                                       .toStdString());
    }
    const QString partial = outPath + QStringLiteral(".partial");
    QFile::remove(partial);
    BackupInfo info;
    {
        auto to = openRaw(partial, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
        if (!to) {
            return fail(ErrorCode::Io, to.error().detail);
        }
        if (auto ok = copyPages(to->get(), from, partial, progress); !ok) {
            to->reset();
            QFile::remove(partial);
            return std::unexpected(ok.error());
        }
        // A self-contained file: no -wal next to the backup.
        if (auto mode = singleText(to->get(), partial, "PRAGMA journal_mode = DELETE"); !mode) {
            to->reset();
            QFile::remove(partial);
            return std::unexpected(mode.error());
        }
        auto checked = inspectHandle(to->get(), partial);
        if (!checked) {
            to->reset();
            QFile::remove(partial);
            return std::unexpected(checked.error());
        }
        info = *checked;
    }
    if (auto ok = renameOver(partial, outPath); !ok) {
        QFile::remove(partial);
        return std::unexpected(ok.error());
    }
    qCInfo(lcDb) << "backed up" << source.location() << "to" << outPath << info.trials << "trials";
    return info;
}

Result<BackupInfo> inspectBackup(const QString& path) {
    if (!QFileInfo(path).isFile()) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: no such file").arg(path).toStdString());
    }
    auto handle = openRaw(path, SQLITE_OPEN_READONLY);
    if (!handle) {
        return fail(ErrorCode::InvalidInput, handle.error().detail);
    }
    return inspectHandle(handle->get(), path);
}

Result<BackupInfo> restoreDatabase(const QString& backupPath, const QString& targetPath,
                                   bool overwrite, QString* savedCopy, const Actor& actor) {
    if (isPostgresUrl(targetPath)) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: PostgreSQL records are restored on the server "
                                   "(pg_restore); nothing was changed")
                        .arg(targetPath.section(QLatin1Char('@'), -1))
                        .toStdString());
    }
    auto info = inspectBackup(backupPath);
    if (!info) {
        return info;
    }
    if (info->schemaVersion > kSchemaVersion) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: the backup has schema version %2, newer than this "
                                   "program's %3; nothing was changed")
                        .arg(backupPath)
                        .arg(info->schemaVersion)
                        .arg(kSchemaVersion)
                        .toStdString());
    }
    if (QFileInfo(backupPath).absoluteFilePath() == QFileInfo(targetPath).absoluteFilePath()) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: backup and database are the same file")
                        .arg(targetPath)
                        .toStdString());
    }
    const bool exists = QFileInfo::exists(targetPath);
    if (exists && !overwrite) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: the database exists; refusing to overwrite it without "
                                   "--force")
                        .arg(targetPath)
                        .toStdString());
    }
    auto from = openRaw(backupPath, SQLITE_OPEN_READONLY);
    if (!from) {
        return std::unexpected(from.error());
    }
    if (!QDir().mkpath(QFileInfo(targetPath).absolutePath())) {
        return fail(ErrorCode::Io,
                    QStringLiteral("%1: cannot create its folder").arg(targetPath).toStdString());
    }
    // The records being replaced, held by this program alone until the new file is in place.
    SqliteHandle old;
    QString copy;
    if (exists) {
        auto target = openRaw(targetPath, SQLITE_OPEN_READWRITE);
        if (!target) {
            return std::unexpected(target.error());
        }
        sqlite3_busy_timeout(target->get(), kHeldTimeoutMs);
        // Before anything changes: a live session (this station or another) refuses.
        if (auto ok = refuseLiveLease(target->get(), targetPath); !ok) {
            return std::unexpected(ok.error());
        }
        if (auto ok = takeExclusive(target->get(), targetPath); !ok) {
            return std::unexpected(ok.error());
        }
        // A session begun between the first look and the lock: give the file back as it was.
        if (auto ok = refuseLiveLease(target->get(), targetPath); !ok) {
            if (auto back = exec(target->get(), targetPath, "PRAGMA journal_mode = WAL"); !back) {
                qCWarning(lcDb) << targetPath
                                << "could not return to WAL:" << back.error().detail.c_str();
            }
            return std::unexpected(ok.error());
        }
        copy = targetPath + QStringLiteral(".before-restore-") +
               QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddTHHmmsszzzZ"));
        const QString copyPartial = copy + QStringLiteral(".partial");
        QFile::remove(copyPartial);
        {
            auto saved = openRaw(copyPartial, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
            if (!saved) {
                return std::unexpected(saved.error());
            }
            auto copied = copyPages(saved->get(), target->get(), copyPartial);
            if (copied) {
                copied = exec(saved->get(), copyPartial, "PRAGMA journal_mode = DELETE");
            }
            if (!copied) {
                saved->reset();
                QFile::remove(copyPartial);
                return std::unexpected(copied.error());
            }
        }
        if (auto ok = renameOver(copyPartial, copy); !ok) {
            QFile::remove(copyPartial);
            return std::unexpected(ok.error());
        }
        old = std::move(*target);
    }
    const QString partial = targetPath + QStringLiteral(".restore-partial");
    QFile::remove(partial);
    BackupInfo restored;
    {
        auto to = openRaw(partial, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
        if (!to) {
            return std::unexpected(to.error());
        }
        const QJsonObject detail{
            {QStringLiteral("backup"), QFileInfo(backupPath).absoluteFilePath()},
            {QStringLiteral("target"), QFileInfo(targetPath).absoluteFilePath()},
            {QStringLiteral("saved_copy"), copy},
            {QStringLiteral("backup_schema_version"), info->schemaVersion},
            {QStringLiteral("patients"), static_cast<qint64>(info->patients)},
            {QStringLiteral("sessions"), static_cast<qint64>(info->sessions)},
            {QStringLiteral("trials"), static_cast<qint64>(info->trials)}};
        auto written = copyPages(to->get(), from->get(), partial);
        if (written) {
            written = exec(to->get(), partial, "PRAGMA journal_mode = DELETE");
        }
        if (written) {
            written = auditRestore(to->get(), partial, actor, detail);
        }
        if (written) {
            auto checked = inspectHandle(to->get(), partial);
            if (checked) {
                restored = *checked;
            } else {
                written = std::unexpected(checked.error());
            }
        }
        if (!written) {
            to->reset();
            QFile::remove(partial);
            return std::unexpected(written.error());
        }
    }
    if (!exists) {
        // Leftovers of some earlier file of that name would be replayed into the new one.
        QFile::remove(targetPath + QStringLiteral("-wal"));
        QFile::remove(targetPath + QStringLiteral("-shm"));
    }
    if (auto ok = renameOver(partial, targetPath); !ok) {
        QFile::remove(partial);
        return std::unexpected(ok.error());
    }
    old.reset(); // the replaced file, now unlinked: its lock goes with it
    if (savedCopy != nullptr) {
        *savedCopy = copy;
    }
    qCInfo(lcDb) << "restored" << targetPath << "from" << backupPath << restored.trials << "trials";
    return restored;
}

} // namespace neurohand::db
