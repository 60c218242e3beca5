// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace neurohand::app {

/// Where this run keeps its data. Resolved once in main() and published on the application
/// object as properties (neurohandDataDir, neurohandDatabase, neurohandLogFile) for the UI.
struct AppPaths {
    QString dataDir;  ///< per-user data folder (QStandardPaths::AppDataLocation by default)
    QString database; ///< SQLite file, or a PostgreSQL URL (postgresql://…)
    QString logFile;  ///< current log file (rotated: neurohand.log.1 … .5)
};

/// Applies, in order of precedence: the command-line overrides (empty = none), the
/// NEUROHAND_DATA_DIR environment variable, QSettings "database/location", and the defaults.
/// Requires QCoreApplication with organisation and application names set.
[[nodiscard]] AppPaths resolvePaths(const QString& dataDirOverride,
                                    const QString& databaseOverride);

/// The model bundle to use when none is named: $NEUROHAND_BUNDLE, QSettings "model/bundle",
/// the installed default (<prefix>/share/neurohand/models/default next to the executable's
/// bin folder), else the source tree's resources/models/default. May not exist.
[[nodiscard]] QString defaultBundlePath();

/// The therapist's guide (Markdown): <prefix>/share/doc/neurohand/user-guide.md when installed,
/// else the source tree's docs/user-guide.md.
[[nodiscard]] QString userGuidePath();

/// Sets the organisation/application names and version used by QSettings and paths.
void setApplicationIdentity();

/// Publishes `paths` as properties of the QCoreApplication instance.
void publishPaths(const AppPaths& paths);

} // namespace neurohand::app
