// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli report: the progress report of one patient as PDF (and CSV).
#include "app_paths.h"
#include "commands.h"

#include <neurohand/db/progress.h>
#include <neurohand/db/schema.h>
#include <neurohand/report/report_writer.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QLoggingCategory>
#include <QTextStream>

#include <unistd.h>

#include <cstring>

namespace neurohand::cli {

std::unique_ptr<QCoreApplication> createApplication(int& argc, char** argv) {
    // Only `report` paints (QPdfWriter needs QtGui); everything else stays a core application.
    if (argc >= 2 && std::strcmp(argv[1], "report") == 0) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
            qEnvironmentVariableIsEmpty("DISPLAY") &&
            qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
        }
        if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
            // What Qt would fall back to, made here so that its warning does not become a
            // second stderr line (the CLI reports errors as exactly one line).
            const QByteArray runtime =
                QFile::encodeName(QDir::tempPath() + QStringLiteral("/runtime-%1").arg(::getuid()));
            if (QDir().mkpath(QString::fromLocal8Bit(runtime))) {
                QFile::setPermissions(QString::fromLocal8Bit(runtime), QFileDevice::ReadOwner |
                                                                           QFileDevice::WriteOwner |
                                                                           QFileDevice::ExeOwner);
                qputenv("XDG_RUNTIME_DIR", runtime);
            }
        }
        return std::make_unique<QGuiApplication>(argc, argv);
    }
    return std::make_unique<QCoreApplication>(argc, argv);
}

void quietDatabaseLog() {
    // Progress lines of neurohand.db ("opened ...") are for the log file; stderr keeps to the
    // one-line error contract. QT_LOGGING_RULES still wins when the user sets it.
    if (qEnvironmentVariableIsEmpty("QT_LOGGING_RULES")) {
        QLoggingCategory::setFilterRules(QStringLiteral("neurohand.db.info=false"));
    }
}

int runReport(const QStringList& arguments) {
    quietDatabaseLog();
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Write the progress report of one patient: sessions over time with "
                       "decoding accuracy (95 % CI), true/false positive rates, trials, active "
                       "vs passive minutes and latency, as PDF with plots and optionally CSV."));
    parser.addHelpOption();
    const QCommandLineOption database(QStringLiteral("db"),
                                      QStringLiteral("SQLite file or PostgreSQL URL (default: the "
                                                     "configured records)."),
                                      QStringLiteral("PATH"));
    const QCommandLineOption patient(QStringLiteral("patient"),
                                     QStringLiteral("Pseudonymous patient code."),
                                     QStringLiteral("CODE"));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("PDF file to write."),
                                 QStringLiteral("FILE"));
    const QCommandLineOption csv(QStringLiteral("csv"),
                                 QStringLiteral("Also write the per-session table as CSV."),
                                 QStringLiteral("FILE"));
    parser.addOptions({database, patient, out, csv});
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    if (!parser.positionalArguments().isEmpty()) {
        return usageError(QStringLiteral("report: unexpected argument '%1'")
                              .arg(parser.positionalArguments().constFirst()));
    }
    if (parser.value(patient).isEmpty() || parser.value(out).isEmpty()) {
        return usageError(QStringLiteral("report: --patient CODE and --out FILE are required"));
    }
    const auto paths = app::resolvePaths(QString(), parser.value(database));
    const QString connectionName = QStringLiteral("neurohand-cli.report");
    int status = kExitOk;
    {
        auto connection = db::openRecords(paths.database, connectionName);
        if (!connection) {
            return reportError(QString::fromStdString(connection.error().message()),
                               connection.error().code == ErrorCode::InvalidInput ? kExitUsage
                                                                                  : kExitFailure);
        }
        auto report = db::loadProgressReport(*connection, parser.value(patient));
        if (!report) {
            status = reportError(QString::fromStdString(report.error().message()),
                                 report.error().code == ErrorCode::InvalidInput ? kExitUsage
                                                                                : kExitFailure);
        } else if (auto pdf = report::writeProgressPdf(*report, parser.value(out)); !pdf) {
            status = reportError(QString::fromStdString(pdf.error().message()), kExitFailure);
        } else if (parser.isSet(csv)) {
            if (auto written = report::writeProgressCsv(*report, parser.value(csv)); !written) {
                status =
                    reportError(QString::fromStdString(written.error().message()), kExitFailure);
            }
        }
        if (status == kExitOk) {
            QTextStream(stdout) << "report " << parser.value(out) << ": patient "
                                << report->patient.fields.code << ", " << report->sessions.size()
                                << " sessions, " << report->totalTrials << " trials\n";
        }
    }
    db::closeConnection(connectionName);
    return status;
}

} // namespace neurohand::cli
