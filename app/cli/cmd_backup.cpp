// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli backup / restore: SQLite online backup of the records, and its restore.
#include "app_paths.h"
#include "commands.h"

#include <neurohand/db/backup.h>
#include <neurohand/db/connection.h>

#include <QCommandLineParser>
#include <QFileInfo>
#include <QTextStream>

namespace neurohand::cli {

namespace {

QCommandLineOption databaseOption() {
    return {QStringLiteral("db"),
            QStringLiteral("SQLite records file (default: the configured records)."),
            QStringLiteral("PATH")};
}

int exitFor(const Error& error) {
    return error.code == ErrorCode::InvalidInput ? kExitUsage : kExitFailure;
}

void printInfo(const QString& what, const QString& path, const db::BackupInfo& info) {
    QTextStream(stdout) << what << ' ' << path << ": schema " << info.schemaVersion << ", "
                        << info.therapists << " accounts, " << info.patients << " patients, "
                        << info.sessions << " sessions, " << info.trials << " trials, integrity "
                        << info.integrity << '\n';
}

} // namespace

int runBackup(const QStringList& arguments) {
    quietDatabaseLog();
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Copy the records to FILE with SQLite's online backup (safe while a "
                       "session is running); the copy is integrity-checked."));
    parser.addHelpOption();
    const auto database = databaseOption();
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Backup file to write."),
                                 QStringLiteral("FILE"));
    parser.addOptions({database, out});
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    if (!parser.positionalArguments().isEmpty()) {
        return usageError(QStringLiteral("backup: unexpected argument '%1'")
                              .arg(parser.positionalArguments().constFirst()));
    }
    if (parser.value(out).isEmpty()) {
        return usageError(QStringLiteral("backup: --out FILE is required"));
    }
    const auto paths = app::resolvePaths(QString(), parser.value(database));
    if (db::isPostgresUrl(paths.database)) {
        return usageError(QStringLiteral("backup: %1 is a PostgreSQL server; back it up there "
                                         "with pg_dump")
                              .arg(paths.database.section(QLatin1Char('@'), -1)));
    }
    if (!QFileInfo::exists(paths.database)) {
        return usageError(QStringLiteral("backup: %1: no such database").arg(paths.database));
    }
    const QString connectionName = QStringLiteral("neurohand-cli.backup");
    int status = kExitOk;
    {
        auto connection = db::openDatabase(paths.database, connectionName);
        if (!connection) {
            return reportError(QString::fromStdString(connection.error().message()), kExitFailure);
        }
        auto info = db::backupDatabase(*connection, parser.value(out));
        if (!info) {
            status =
                reportError(QString::fromStdString(info.error().message()), exitFor(info.error()));
        } else {
            printInfo(QStringLiteral("backup"), parser.value(out), *info);
        }
    }
    db::closeConnection(connectionName);
    return status;
}

int runRestore(const QStringList& arguments) {
    quietDatabaseLog();
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Replace the records with a backup after checking its integrity and "
                       "schema version. An existing database is only replaced with --force, "
                       "and is saved next to it first (<db>.before-restore-<time>)."));
    parser.addHelpOption();
    const auto database = databaseOption();
    const QCommandLineOption from(QStringLiteral("from"), QStringLiteral("Backup file to restore."),
                                  QStringLiteral("FILE"));
    const QCommandLineOption force(QStringLiteral("force"),
                                   QStringLiteral("Replace an existing database."));
    parser.addOptions({database, from, force});
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    if (!parser.positionalArguments().isEmpty()) {
        return usageError(QStringLiteral("restore: unexpected argument '%1'")
                              .arg(parser.positionalArguments().constFirst()));
    }
    if (parser.value(from).isEmpty()) {
        return usageError(QStringLiteral("restore: --from FILE is required"));
    }
    const auto paths = app::resolvePaths(QString(), parser.value(database));
    if (db::isPostgresUrl(paths.database)) {
        return usageError(QStringLiteral("restore: the records are on a PostgreSQL server; "
                                         "restore them there with pg_restore"));
    }
    QString saved;
    auto info =
        db::restoreDatabase(parser.value(from), paths.database, parser.isSet(force), &saved);
    if (!info) {
        return reportError(QString::fromStdString(info.error().message()), exitFor(info.error()));
    }
    printInfo(QStringLiteral("restored"), paths.database, *info);
    if (!saved.isEmpty()) {
        QTextStream(stdout) << "previous records saved as " << saved << '\n';
    }
    return kExitOk;
}

} // namespace neurohand::cli
