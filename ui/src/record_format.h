// SPDX-License-Identifier: GPL-3.0-or-later
// Translated text for stored records (modes, statuses, intents, rates with intervals), shared by
// the records and reports pages.
#pragma once

#include <neurohand/db/progress.h>
#include <neurohand/db/records.h>
#include <neurohand/engine/error.h>

#include <QDateTime>
#include <QString>

namespace neurohand::ui {

/// "Active BCI", "Passive assist", "Calibration".
[[nodiscard]] QString sessionModeText(db::SessionMode mode);
/// "Running", "Completed", "Interrupted".
[[nodiscard]] QString sessionStatusText(db::SessionStatus status);
/// As sessionStatusText, with an interrupted session the therapist ended "Ended early".
[[nodiscard]] QString sessionStatusText(db::SessionStatus status, db::SessionEndCause cause);
/// Why an interrupted session ended, one sentence; empty for an unknown cause.
[[nodiscard]] QString sessionEndCauseText(db::SessionEndCause cause);
/// "Rest", "Move", "No decision".
[[nodiscard]] QString intentText(db::Intent intent);
/// A gate reason key from the decoder ("artifact", "contact", ...) as text; unknown keys as is.
[[nodiscard]] QString gateReasonText(const QString& key);
/// A calibration decoder candidate ("base", "mdm", "ts+logreg", ...) as the therapist reads it;
/// "—" for an empty key (calibrations stored before the decoder was recorded).
[[nodiscard]] QString decoderText(const QString& key);
/// A fraction as a whole percentage in the current locale, e.g. "72 %".
[[nodiscard]] QString percentText(double fraction);
/// "72 % (95 % CI 61–81 %)", or "—" when nothing was decided (n = 0).
[[nodiscard]] QString proportionText(const db::Proportion& proportion);
/// "50 % (95 % CI 25–75 %)" for a derived estimate (balanced accuracy), or "—" when invalid.
[[nodiscard]] QString estimateText(const db::Estimate& estimate);
/// "12 min 5 s" (or "45 s" under a minute).
[[nodiscard]] QString durationText(double minutes);
/// A stored UTC time as local date and time in the current locale (short format).
[[nodiscard]] QString localDateTimeText(const QDateTime& utc);
/// Translated text for a failed read or write: what failed, then the technical detail.
[[nodiscard]] QString errorText(const Error& error);

} // namespace neurohand::ui
