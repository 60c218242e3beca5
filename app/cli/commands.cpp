// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"

#include "app_paths.h"

#include <QCommandLineParser>
#include <QTextStream>

#include <array>
#include <cstdio>

namespace neurohand::cli {

namespace {

constexpr std::array kCommands = {
    Command{"paths", "print the data folder, database and log file this run would use", runPaths},
    Command{"info", "what an EEG file holds: format, channels, rate, length, events", runInfo},
    Command{"train", "train the CAE + classifier and write a model bundle (runs neurohand-train)",
            runTrain},
    Command{"evaluate", "test a model bundle on other recordings: accuracy, F1 with 95 % CIs",
            runEvaluate},
    Command{"compare", "all decoders on the same windows and folds (protocols a-e)", runCompare},
    Command{"calibrate",
            "per-patient calibration: ICA + classifier re-fitted, accuracy vs the base bundle",
            runCalibrate},
    Command{"demo", "headless therapy session: simulated headset and hand, live decisions",
            runDemo},
    Command{"replay", "run the online decoder on a recording; accuracy, delay and latency",
            runReplay},
    Command{"sim-profile", "measure the resting-EEG profile the simulated headset uses",
            runSimProfile},
    Command{"selftest",
            "measure this station against its budgets: decoding, database, hand, link timer (the "
            "screen in the GUI)",
            runSelfTest},
    Command{"exo", "exoskeleton: status, e-stop, clear faults, power-on, one slow test movement",
            runExo},
    Command{"report", "progress report of a patient as PDF (plots) and CSV", runReport},
    Command{"backup", "copy the SQLite records with the online backup API", runBackup},
    Command{"restore", "replace the records with a checked backup (--force to overwrite)",
            runRestore},
};

} // namespace

std::span<const Command> allCommands() {
    return kCommands;
}

int reportError(const QString& message, int exitCode) {
    QString oneLine = message;
    oneLine.replace(QLatin1Char('\n'), QLatin1Char(' '));
    std::fprintf(stderr, "neurohand-cli: %s\n", qPrintable(oneLine));
    return exitCode;
}

int usageError(const QString& message) {
    return reportError(message, kExitUsage);
}

std::optional<int> parseCommandLine(QCommandLineParser& parser, const QStringList& arguments) {
    if (!parser.parse(arguments)) {
        return usageError(parser.errorText());
    }
    if (parser.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << parser.helpText();
        return kExitOk;
    }
    return std::nullopt;
}

int runPaths(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Print the paths this run would use."));
    parser.addHelpOption();
    const QCommandLineOption dataDir(QStringLiteral("data-dir"),
                                     QStringLiteral("Data folder (default: per-user data)."),
                                     QStringLiteral("DIR"));
    const QCommandLineOption database(QStringLiteral("db"),
                                      QStringLiteral("SQLite file or PostgreSQL URL."),
                                      QStringLiteral("PATH"));
    parser.addOption(dataDir);
    parser.addOption(database);
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    if (!parser.positionalArguments().isEmpty()) {
        return usageError(QStringLiteral("paths: unexpected argument '%1'")
                              .arg(parser.positionalArguments().constFirst()));
    }
    const auto paths = app::resolvePaths(parser.value(dataDir), parser.value(database));
    QTextStream out(stdout);
    out << "data-dir " << paths.dataDir << '\n'
        << "database " << paths.database << '\n'
        << "log-file " << paths.logFile << '\n';
    return kExitOk;
}

} // namespace neurohand::cli
