// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/clinical.h>
#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>

#include <optional>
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

/// A derived fraction with a 95 % interval; `valid` is false when it cannot be computed.
struct Estimate {
    double value = 0.0;
    double low = 0.0;
    double high = 1.0;
    bool valid = false;
};

/// Balanced accuracy: the mean of the success on move cues and on rest cues, so that resting
/// well cannot hide a hand that never closed. The interval combines the two Wilson intervals
/// by the MOVER method (Newcombe). Invalid unless both kinds of cue occurred.
[[nodiscard]] Estimate balancedAccuracy(const Proportion& moveCues, const Proportion& restCues);

/// Per-cue-class results of one session's trials. In the modes where the patient drives the
/// hand (active, assist-as-needed) they say what the hand did: a move cue succeeds when the
/// patient's decoded intent closed the hand, a rest cue when no intent closed it (assist and
/// device closures are not the patient's). In passive and calibration sessions the hand does
/// not follow the decoder, and they say what the decoder decided (move on a move cue, no move on
/// a rest cue). Every trial counts, decided or not: a gated move cue did not close the hand.
struct CueResults {
    Proportion moveCues;        ///< successes on move cues
    Proportion restCues;        ///< successes on rest cues
    Estimate balanced;          ///< balancedAccuracy(moveCues, restCues)
    int patientClosures = 0;    ///< trials whose hand the patient closed
    int assistedClosures = 0;   ///< trials whose hand the assist timeout or the device closed
    bool fromHandEvents = true; ///< false: the decoder's figures (passive, calibration)
    /// False when some trials were stored before schema version 6, which did not record who
    /// closed the hand: for those, a movement decision in a patient-driven mode is taken as a
    /// closure by the patient (what the hand did then), and assisted closures are unknown.
    bool closuresRecorded = true;
};

/// The per-cue results of `trials` recorded in `mode`.
[[nodiscard]] CueResults cueResults(SessionMode mode, const std::vector<TrialRecord>& trials);

/// One session in a progress report. The decoder's rates count only trials with a decision.
struct SessionSummary {
    RowId sessionId = 0;
    QDateTime startedAt; ///< UTC
    SessionMode mode = SessionMode::Active;
    bool modeAsChosen = true; ///< false: stored before schema 6 (assist-as-needed unknown)
    SessionStatus status = SessionStatus::Completed;
    SessionEndCause endCause = SessionEndCause::Unknown; ///< why an interrupted one ended
    int trials = 0;                                      ///< all stored trials
    CueResults cues;                   ///< the headline: per cue class, balanced accuracy
    Proportion accuracy;               ///< the decoder: correct / decided
    Proportion truePositive;           ///< decoded move / cued move (sensitivity)
    Proportion falsePositive;          ///< decoded move / cued rest
    double minutes = 0.0;              ///< start to end (or to the last trial when interrupted)
    double meanLatencyMs = 0.0;        ///< over decided trials; 0 when none
    double medianLatencyMs = 0.0;      ///< over decided trials; 0 when none
    std::optional<SessionNotes> notes; ///< the therapist's notes and ratings, if any
    int adverseEvents = 0;             ///< adverse events recorded against the session
};

/// The dose delivered against the plan, up to the report's date. A therapy session (a visit)
/// is a local calendar day with at least one run; a run is a non-calibration session.
struct DoseSummary {
    int therapySessions = 0;      ///< days with at least one run
    int runs = 0;                 ///< active, assist-as-needed and passive sessions
    double practiceMinutes = 0.0; ///< their minutes
    int patientClosures = 0;      ///< hand closures driven by the patient
    int assistedClosures = 0;     ///< closures by the assist timeout or the passive device
    bool planned = false;         ///< a plan exists (the planned figures below are valid)
    int plannedSessions = 0;      ///< sessions due by the report's date under the plans
    int plannedRuns = 0;
    double plannedMinutes = 0.0;
};

/// Everything the progress report of one patient shows (PDF and CSV, neurohand_report).
struct ProgressReport {
    Patient patient;
    std::vector<SessionSummary> sessions; ///< oldest first; calibration sessions included
    double activeMinutes = 0.0;           ///< sessions in mode active (BCI-driven)
    double assistMinutes = 0.0;           ///< sessions in mode assist-as-needed
    double passiveMinutes = 0.0;          ///< sessions in mode passive (assisted)
    int totalTrials = 0;
    Proportion overallAccuracy; ///< the decoder over all decided trials
    /// Over all patient-driven sessions' trials (active and assist-as-needed).
    Proportion moveCueSuccess;
    Proportion restCueSuccess;
    Estimate balancedAccuracy;
    std::vector<OutcomeMeasure> outcomes;    ///< oldest first
    std::vector<AdverseEvent> adverseEvents; ///< oldest first
    std::vector<TherapyPlan> plans;          ///< oldest start first
    DoseSummary dose;
    QDateTime generatedAt; ///< UTC
};

/// The dose of `sessions` against `plans` up to the local day `until` (sessions per week times
/// weeks under each plan, from its start to the next plan's start, at most its total).
[[nodiscard]] DoseSummary doseSummary(const std::vector<SessionSummary>& sessions,
                                      const std::vector<TherapyPlan>& plans, const QDate& until);

/// Reads the progress report of the patient with `code`. InvalidInput when no such patient.
[[nodiscard]] Result<ProgressReport> loadProgressReport(const Connection& connection,
                                                        const QString& patientCode);

} // namespace neurohand::db
