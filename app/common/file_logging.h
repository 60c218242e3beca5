// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/error.h>

#include <QString>

namespace neurohand::app {

/// Sends every Qt log message (QLoggingCategory neurohand.*) to `logFile` as well as stderr.
/// The file is rotated when it passes `maxBytes`: neurohand.log → .1 → … → .`keep`.
/// Thread-safe. Fails (and leaves stderr logging alone) when the folder cannot be created.
[[nodiscard]] Result<void> installFileLogging(const QString& logFile, qint64 maxBytes = 1 << 20,
                                              int keep = 5);

/// Restores Qt's default message handler and closes the log file.
void uninstallFileLogging();

} // namespace neurohand::app
