// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli selftest: the station's budgets measured on the machine it runs on.
#include "app_paths.h"
#include "commands.h"
#include "file_logging.h"
#include "station_selftest.h"

#include <QCommandLineParser>
#include <QFile>
#include <QJsonDocument>
#include <QTextStream>

namespace neurohand::cli {

int runSelfTest(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Measure this station against its budgets: preprocessing speed, decision latency "
        "P50/P95 of the model bundle, database write latency (a temporary SQLite file), the "
        "round trip to the hand (with --exo). The therapy screen's CPU is measured by the GUI's "
        "Settings > Station self-test. The result goes to the log and the audit log."));
    parser.addHelpOption();
    const QCommandLineOption jsonOpt(QStringLiteral("json"),
                                     QStringLiteral("Also write the result as JSON to OUT."),
                                     QStringLiteral("OUT"));
    const QCommandLineOption bundleOpt(
        QStringLiteral("bundle"), QStringLiteral("Model bundle (default: the configured one)."),
        QStringLiteral("DIR"));
    const QCommandLineOption exoOpt(
        QStringLiteral("exo"),
        QStringLiteral("Serial port of the hand for the round trip ('simulated' for the "
                       "simulator); without it the round trip is skipped."),
        QStringLiteral("PORT"));
    const QCommandLineOption secondsOpt(
        QStringLiteral("eeg-seconds"),
        QStringLiteral("Seconds of simulated EEG to preprocess and decode (default 60)."),
        QStringLiteral("S"), QStringLiteral("60"));
    const QCommandLineOption dataDir(QStringLiteral("data-dir"),
                                     QStringLiteral("Data folder (default: per-user data)."),
                                     QStringLiteral("DIR"));
    const QCommandLineOption database(QStringLiteral("db"),
                                      QStringLiteral("Records for the audit row (SQLite file or "
                                                     "PostgreSQL URL; default: the station's)."),
                                      QStringLiteral("PATH"));
    parser.addOption(jsonOpt);
    parser.addOption(bundleOpt);
    parser.addOption(exoOpt);
    parser.addOption(secondsOpt);
    parser.addOption(dataDir);
    parser.addOption(database);
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    if (!parser.positionalArguments().isEmpty()) {
        return usageError(QStringLiteral("selftest: unexpected argument '%1'")
                              .arg(parser.positionalArguments().constFirst()));
    }
    bool ok = false;
    const double seconds = parser.value(secondsOpt).toDouble(&ok);
    if (!ok || seconds < 5.0 || seconds > 600.0) {
        return usageError(QStringLiteral("selftest: --eeg-seconds '%1' must be 5..600")
                              .arg(parser.value(secondsOpt)));
    }
    quietDatabaseLog();
    const auto paths = app::resolvePaths(parser.value(dataDir), parser.value(database));
    if (auto logging = app::installFileLogging(paths.logFile); !logging) {
        reportError(QStringLiteral("selftest: no log file: %1")
                        .arg(QString::fromStdString(logging.error().message())),
                    kExitFailure);
    }

    app::SelfTestOptions options;
    options.bundlePath =
        parser.isSet(bundleOpt) ? parser.value(bundleOpt) : app::defaultBundlePath();
    options.exoPort = parser.value(exoOpt);
    options.eegSec = seconds;
    const app::SelfTestReport report = app::runStationSelfTest(options);

    QTextStream out(stdout);
    out << "station self-test on " << report.host << " (NeuroHand " << report.version << ")\n";
    for (const QString& line : report.lines()) {
        out << "  " << line << '\n';
    }
    const auto audit = app::recordSelfTest(report, paths.database,
                                           db::Actor::system(QStringLiteral("cli selftest")));
    out << (report.passed() ? "result: every measured budget is met\n"
                            : "result: a budget is NOT met\n");
    out << (audit ? QStringLiteral("audit log: not written (%1)\n").arg(*audit)
                  : QStringLiteral("audit log: written to %1\n").arg(paths.database));
    out << "log: " << paths.logFile << '\n';
    out.flush();
    if (parser.isSet(jsonOpt)) {
        QFile file(parser.value(jsonOpt));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            file.write(QJsonDocument(report.toJson()).toJson()) < 0) {
            app::uninstallFileLogging();
            return reportError(QStringLiteral("selftest: cannot write %1: %2")
                                   .arg(parser.value(jsonOpt), file.errorString()),
                               kExitFailure);
        }
    }
    app::uninstallFileLogging();
    return report.passed() ? kExitOk : kExitFailure;
}

} // namespace neurohand::cli
