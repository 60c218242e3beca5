// SPDX-License-Identifier: GPL-3.0-or-later
// Locating and running neurohand-train (train, compare).
#pragma once

#include <QCoreApplication>
#include <QFileInfo>
#include <QString>

namespace neurohand::cli {

/// $NEUROHAND_TRAINER if set, else neurohand-train next to this executable; "" when absent.
inline QString trainerExecutable() {
    const QString fromEnv = qEnvironmentVariable("NEUROHAND_TRAINER");
    const QString candidate = fromEnv.isEmpty() ? QCoreApplication::applicationDirPath() +
                                                      QStringLiteral("/neurohand-train")
                                                : fromEnv;
    const QFileInfo info(candidate);
    return info.isFile() && info.isExecutable() ? info.absoluteFilePath() : QString();
}

} // namespace neurohand::cli
