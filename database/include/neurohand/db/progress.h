// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>

#include <vector>

namespace neurohand::db {

/// A proportion with its 95 % Wilson score interval (fractions 0..1). n = 0 gives 0 [0, 1].
struct Proportion {
    int successes = 0;
    int n = 0;
    double value = 0.0;
    double low = 0.0;
    double high = 1.0;
};

/// Wilson score interval at normal quantile `z` (1.96 for 95 %).
[[nodiscard]] Proportion wilsonInterval(int successes, int n, double z = 1.959963984540054);

/// One session in a progress report. Rates count only trials with a decision.
struct SessionSummary {
    RowId sessionId = 0;
    QDateTime startedAt; ///< UTC
    SessionMode mode = SessionMode::Active;
    SessionStatus status = SessionStatus::Completed;
    int trials = 0;               ///< all stored trials
    Proportion accuracy;          ///< correct / decided
    Proportion truePositive;      ///< decoded move / cued move (sensitivity)
    Proportion falsePositive;     ///< decoded move / cued rest
    double minutes = 0.0;         ///< start to end (or to the last trial when interrupted)
    double meanLatencyMs = 0.0;   ///< over decided trials; 0 when none
    double medianLatencyMs = 0.0; ///< over decided trials; 0 when none
};

/// Everything the progress report of one patient shows (PDF and CSV, neurohand_report).
struct ProgressReport {
    Patient patient;
    std::vector<SessionSummary> sessions; ///< oldest first; calibration sessions included
    double activeMinutes = 0.0;           ///< sessions in mode active (BCI-driven)
    double passiveMinutes = 0.0;          ///< sessions in mode passive (assisted)
    int totalTrials = 0;
    Proportion overallAccuracy;
    QDateTime generatedAt; ///< UTC
};

/// Reads the progress report of the patient with `code`. InvalidInput when no such patient.
[[nodiscard]] Result<ProgressReport> loadProgressReport(const Connection& connection,
                                                        const QString& patientCode);

} // namespace neurohand::db
