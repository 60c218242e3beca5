// SPDX-License-Identifier: GPL-3.0-or-later
// Value types that travel between the session pages and the composition root.
#pragma once

#include <neurohand/db/progress.h>

#include <QList>
#include <QMetaType>
#include <QString>
#include <QStringList>

#include <optional>

namespace neurohand::ui {

/// How the therapy phase drives the hand.
enum class TherapyMode {
    Active,        ///< the decoder closes and opens the hand (BCI)
    Passive,       ///< the device moves the hand by itself, cyclically
    AssistAsNeeded ///< the patient tries first; the device completes the movement at a timeout
};

/// One selectable EEG source: the registry kind plus its options, and what the therapist sees.
struct SourceChoice {
    QString key;   ///< e.g. "simulated", "replay:/path/file.edf", "epoc-hid:SN1234", "cortex"
    QString label; ///< e.g. "Simulated EPOC+ (demo)", "EPOC+ dongle SN1234"
};

/// What the therapist chose on the session setup page.
struct SessionSetup {
    QString sourceKey;  ///< SourceChoice::key
    QString exoPort;    ///< "simulated" or a serial port name, e.g. "/dev/ttyACM0"
    QString bundlePath; ///< model bundle folder
    TherapyMode mode = TherapyMode::Active;
    int trials = 20;       ///< therapy trials (cue-driven)
    bool calibrate = true; ///< run the calibration wizard before therapy
    int calibrationTrialsPerClass = 20;
    std::optional<int> fatigueBefore; ///< 0..10 as the patient rated it before; empty: not asked
    std::optional<int> painBefore;    ///< 0..10; empty: not asked
};

/// What the calibration wizard shows when fitting is done (fractions 0..1).
struct CalibrationSummary {
    int trials = 0;
    double accuracy = 0.0; ///< calibrated model, cross-validated on this patient's trials
    double accuracyLow = 0.0;
    double accuracyHigh = 0.0;
    double baseAccuracy = 0.0; ///< the bundle's model unchanged, same trials
    double baseAccuracyLow = 0.0;
    double baseAccuracyHigh = 0.0;
    QList<int> icaComponentsRemoved;
    /// The decoder calibration kept: "base" (the CAE encoder, classifier re-fitted), "mdm",
    /// "ts+logreg", ...; empty when not reported.
    QString decoder;
    int decodersCompared = 0;       ///< how many decoders its cross-validation compared
    bool previousAvailable = false; ///< an earlier accepted calibration exists (roll back)
};

/// End-of-session figures (fractions 0..1, seconds, milliseconds).
struct SessionSummaryData {
    QString patientCode;
    TherapyMode mode = TherapyMode::Active;
    bool interrupted = false; ///< ended before finishing the trials (STOP, a fault, End session)
    /// Interrupted on purpose: the therapist chose End session (not an error).
    bool endedEarly = false;
    bool notStarted = false; ///< the session never began (its records, its devices); nothing ran
    QString interruptReason;
    int trials = 0;
    /// The headline: per cue class (move cues on which the patient closed the hand, rest cues on
    /// which it stayed open) and their balanced accuracy (db::cueResults, the records' rule).
    db::CueResults cues;
    double truePositiveRate = 0.0;  ///< the decoder: move cues decoded as move
    double falsePositiveRate = 0.0; ///< the decoder: rest cues decoded as move
    double durationSec = 0.0;       ///< from the session's start (setup, calibration) to its end
    /// The therapy's part of it, as the live screen's clock showed it; empty when no therapy ran.
    std::optional<double> therapySec;
    double medianLatencyMs = 0.0;
    int trialsNotSaved = 0;           ///< trials the records did not confirm
    int writesFailed = 0;             ///< every write to the records that failed
    std::optional<qint64> sessionId;  ///< the session's row in the records (notes, events)
    std::optional<qint64> patientId;  ///< the patient's row in the records
    std::optional<int> fatigueBefore; ///< from the setup, saved with the session's notes
    std::optional<int> painBefore;
};

/// Translated name of a mode ("Active BCI", "Passive assist", "Assist as needed").
[[nodiscard]] QString modeName(TherapyMode mode);

} // namespace neurohand::ui

Q_DECLARE_METATYPE(neurohand::ui::SessionSetup)
Q_DECLARE_METATYPE(neurohand::ui::CalibrationSummary)
Q_DECLARE_METATYPE(neurohand::ui::SessionSummaryData)
