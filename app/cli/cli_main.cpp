// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli: subcommand dispatch. Usage errors exit 2 with one line on stderr.
#include "app_paths.h"
#include "commands.h"

#include <neurohand/engine/version.h>

#include <QCoreApplication>
#include <QTextStream>

#include <cstring>
#include <exception>

namespace {

using neurohand::cli::allCommands;

void printHelp() {
    QTextStream out(stdout);
    out << "Usage: neurohand-cli <command> [options]\n"
           "       neurohand-cli --version | --help | help <command>\n\n"
           "NeuroHand command-line tools: EEG files, models, replay, records.\n\n"
           "Commands:\n";
    for (const auto& command : allCommands()) {
        out << "  " << QString::fromLatin1(command.name).leftJustified(10) << ' ' << command.summary
            << '\n';
    }
    out << "\nRun 'neurohand-cli <command> --help' for the options of a command.\n"
           "Exit codes: 0 done, 1 the work failed, 2 bad usage or bad input.\n";
}

const neurohand::cli::Command* findCommand(const QString& name) {
    for (const auto& command : allCommands()) {
        if (name == QLatin1String(command.name)) {
            return &command;
        }
    }
    return nullptr;
}

int dispatch(const QStringList& args) {
    using namespace neurohand::cli;
    if (args.size() < 2) {
        printHelp();
        return kExitUsage;
    }
    const QString first = args.at(1);
    if (first == QLatin1String("--help") || first == QLatin1String("-h")) {
        printHelp();
        return kExitOk;
    }
    if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
        QTextStream(stdout) << "neurohand-cli " << QCoreApplication::applicationVersion() << '\n';
        return kExitOk;
    }
    if (first == QLatin1String("help")) {
        if (args.size() < 3) {
            printHelp();
            return kExitOk;
        }
        const auto* command = findCommand(args.at(2));
        if (command == nullptr) {
            return usageError(QStringLiteral("unknown command '%1' (see --help)").arg(args.at(2)));
        }
        return command->run(
            {QStringLiteral("neurohand-cli %1").arg(args.at(2)), QStringLiteral("--help")});
    }
    if (first.startsWith(QLatin1Char('-'))) {
        return usageError(QStringLiteral("unknown option '%1' (see --help)").arg(first));
    }
    const auto* command = findCommand(first);
    if (command == nullptr) {
        return usageError(QStringLiteral("unknown command '%1' (see --help)").arg(first));
    }
    QStringList rest = args.mid(2);
    rest.prepend(QStringLiteral("neurohand-cli %1").arg(first));
    return command->run(rest);
}

} // namespace

int main(int argc, char** argv) {
    try {
        const auto app = neurohand::cli::createApplication(argc, argv);
        neurohand::app::setApplicationIdentity();
        return dispatch(QCoreApplication::arguments());
    } catch (const std::exception& e) {
        return neurohand::cli::reportError(
            QStringLiteral("internal error: %1").arg(QString::fromUtf8(e.what())),
            neurohand::cli::kExitFailure);
    }
}
