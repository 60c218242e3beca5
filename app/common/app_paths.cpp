// SPDX-License-Identifier: GPL-3.0-or-later
#include "app_paths.h"

#include <neurohand/engine/version.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

namespace neurohand::app {

void setApplicationIdentity() {
    QCoreApplication::setOrganizationName(QStringLiteral("NeuroHand"));
    QCoreApplication::setOrganizationDomain(QStringLiteral("neurohand.invalid"));
    QCoreApplication::setApplicationName(QStringLiteral("neurohand"));
    const auto version = versionString();
    QCoreApplication::setApplicationVersion(
        QString::fromUtf8(version.data(), static_cast<qsizetype>(version.size())));
}

AppPaths resolvePaths(const QString& dataDirOverride, const QString& databaseOverride) {
    AppPaths paths;
    const QString fromEnv = qEnvironmentVariable("NEUROHAND_DATA_DIR");
    if (!dataDirOverride.isEmpty()) {
        paths.dataDir = dataDirOverride;
    } else if (!fromEnv.isEmpty()) {
        paths.dataDir = fromEnv;
    } else {
        paths.dataDir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    }
    paths.dataDir = QDir::cleanPath(QDir(paths.dataDir).absolutePath());

    const QSettings settings;
    if (!databaseOverride.isEmpty()) {
        paths.database = databaseOverride;
    } else {
        paths.database = settings.value(QStringLiteral("database/location")).toString();
    }
    if (paths.database.isEmpty()) {
        paths.database = QDir(paths.dataDir).filePath(QStringLiteral("neurohand.sqlite"));
    }
    paths.logFile = QDir(paths.dataDir).filePath(QStringLiteral("logs/neurohand.log"));
    return paths;
}

QString defaultBundlePath() {
    if (const QString env = qEnvironmentVariable("NEUROHAND_BUNDLE"); !env.isEmpty()) {
        return env;
    }
    const QSettings settings;
    if (const QString chosen = settings.value(QStringLiteral("model/bundle")).toString();
        !chosen.isEmpty()) {
        return chosen;
    }
    const QString installed = QDir(QCoreApplication::applicationDirPath())
                                  .filePath(QStringLiteral("../share/neurohand/models/default"));
    if (QFileInfo::exists(installed + QStringLiteral("/model.json"))) {
        return QDir::cleanPath(installed);
    }
    return QStringLiteral(NEUROHAND_SOURCE_BUNDLE_DIR);
}

QString userGuidePath() {
    const QString installed = QDir(QCoreApplication::applicationDirPath())
                                  .filePath(QStringLiteral("../share/doc/neurohand/user-guide.md"));
    if (QFileInfo::exists(installed)) {
        return QDir::cleanPath(installed);
    }
    return QStringLiteral(NEUROHAND_SOURCE_GUIDE);
}

void publishPaths(const AppPaths& paths) {
    auto* app = QCoreApplication::instance();
    app->setProperty("neurohandDataDir", paths.dataDir);
    app->setProperty("neurohandDatabase", paths.database);
    app->setProperty("neurohandLogFile", paths.logFile);
}

} // namespace neurohand::app
