// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/backup.h>
#include <neurohand/db/schema.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDriver>

#include <sqlite3.h>

#include <memory>

namespace neurohand::db {

namespace {

constexpr int kBusyTimeoutMs = 5000;
constexpr int kPagesPerStep = 256;
constexpr int kStepPauseMs = 5;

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

/// Copies every page of `from` into `to` (both open), in steps so other writers get a turn.
Result<void> copyPages(sqlite3* to, sqlite3* from, const QString& toPath) {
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

sqlite3* handleOf(const Connection& connection) {
    const QVariant v = connection.sql().driver()->handle();
    if (!v.isValid() || qstrcmp(v.typeName(), "sqlite3*") != 0) {
        return nullptr;
    }
    return *static_cast<sqlite3* const*>(v.data());
}

} // namespace

Result<BackupInfo> backupDatabase(const Connection& source, const QString& outPath) {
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
        if (auto ok = copyPages(to->get(), from, partial); !ok) {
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
    QFile::remove(outPath);
    if (!QFile::rename(partial, outPath)) {
        QFile::remove(partial);
        return fail(ErrorCode::Io, QStringLiteral("%1: cannot move the finished backup into place")
                                       .arg(outPath)
                                       .toStdString());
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
                                   bool overwrite, QString* savedCopy) {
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
    auto to = openRaw(targetPath, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    if (!to) {
        return std::unexpected(to.error());
    }
    if (exists) {
        const QString copy =
            targetPath + QStringLiteral(".before-restore-") +
            QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddTHHmmsszzzZ"));
        auto saved = openRaw(copy, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
        if (!saved) {
            return std::unexpected(saved.error());
        }
        if (auto ok = copyPages(saved->get(), to->get(), copy); !ok) {
            saved->reset();
            QFile::remove(copy);
            return std::unexpected(ok.error());
        }
        (void)singleText(saved->get(), copy, "PRAGMA journal_mode = DELETE");
        if (savedCopy != nullptr) {
            *savedCopy = copy;
        }
    }
    if (auto ok = copyPages(to->get(), from->get(), targetPath); !ok) {
        return std::unexpected(ok.error());
    }
    auto restored = inspectHandle(to->get(), targetPath);
    if (!restored) {
        return std::unexpected(restored.error());
    }
    qCInfo(lcDb) << "restored" << targetPath << "from" << backupPath << restored->trials
                 << "trials";
    return restored;
}

} // namespace neurohand::db
