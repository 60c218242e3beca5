// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QStringList>

#include <memory>
#include <optional>
#include <span>

namespace neurohand::cli {

/// Exit codes of neurohand-cli, the same for every subcommand.
inline constexpr int kExitOk = 0;      ///< done
inline constexpr int kExitFailure = 1; ///< the work itself failed (device, I/O at run time)
inline constexpr int kExitUsage = 2;   ///< bad option, unknown subcommand or bad input file

/// One subcommand. `run` gets its arguments with the program and subcommand name first
/// ("neurohand-cli info", then the options), ready for QCommandLineParser::parse().
struct Command {
    const char* name;
    const char* summary;
    int (*run)(const QStringList& arguments);
};

/// Every subcommand, in the order `--help` lists them.
[[nodiscard]] std::span<const Command> allCommands();

/// Writes "neurohand-cli: <message>" as one line to stderr and returns kExitUsage.
int usageError(const QString& message);
/// Parses `arguments` with `parser`. Returns the exit code when the command ends here: a usage
/// error (one line on stderr, kExitUsage) or --help (the help on stdout, kExitOk); nothing when
/// the command goes on.
[[nodiscard]] std::optional<int> parseCommandLine(QCommandLineParser& parser,
                                                  const QStringList& arguments);

/// Writes "neurohand-cli: <message>" as one line to stderr and returns `exitCode`.
int reportError(const QString& message, int exitCode);

// One function per subcommand, each in its own cmd_<name>.cpp.
int runPaths(const QStringList& arguments);
int runTrain(const QStringList& arguments);
int runEvaluate(const QStringList& arguments);
int runCompare(const QStringList& arguments);
int runExo(const QStringList& arguments);
int runReport(const QStringList& arguments);     // cmd_report.cpp
int runBackup(const QStringList& arguments);     // cmd_backup.cpp
int runRestore(const QStringList& arguments);    // cmd_backup.cpp
int runInfo(const QStringList& arguments);       // cmd_info.cpp
int runReplay(const QStringList& arguments);     // cmd_replay.cpp
int runDemo(const QStringList& arguments);       // cmd_demo.cpp
int runSimProfile(const QStringList& arguments); // cmd_simprofile.cpp
int runCalibrate(const QStringList& arguments);  // cmd_calibrate.cpp
int runSelfTest(const QStringList& arguments);   // cmd_selftest.cpp

/// The application object for this run: a QGuiApplication (offscreen when there is no
/// display) for `report`, which paints PDF pages, a QCoreApplication otherwise. cmd_report.cpp.
[[nodiscard]] std::unique_ptr<QCoreApplication> createApplication(int& argc, char** argv);

/// Hides neurohand.db progress (info) messages on stderr unless QT_LOGGING_RULES is set; the
/// records commands call it first. cmd_report.cpp.
void quietDatabaseLog();

} // namespace neurohand::cli
