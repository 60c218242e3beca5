// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/progress.h>

#include <QString>

namespace neurohand::report {

/// The CSV text of a progress report: a header line, then one line per session (UTC times,
/// fractions 0..1 with 95 % Wilson intervals, minutes, milliseconds). RFC 4180 quoting.
[[nodiscard]] QString progressCsv(const db::ProgressReport& report);

/// Writes progressCsv() to `path` (UTF-8). Io naming the file on failure.
[[nodiscard]] Result<void> writeProgressCsv(const db::ProgressReport& report, const QString& path);

/// Writes the progress report as an A4 PDF: a summary, plots of accuracy with its confidence
/// interval, true and false positive rates and latency over the sessions, and a table of every
/// session. Needs a QGuiApplication (any platform, "offscreen" is fine) on the calling thread.
/// Io naming the file when it cannot be written.
[[nodiscard]] Result<void> writeProgressPdf(const db::ProgressReport& report, const QString& path);

} // namespace neurohand::report
