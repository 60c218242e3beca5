// SPDX-License-Identifier: GPL-3.0-or-later
// Value types that travel between the session pages and the composition root.
#pragma once

#include <QList>
#include <QMetaType>
#include <QString>
#include <QStringList>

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
    bool interrupted = false; ///< ended by STOP or a device fault, not by finishing the trials
    QString interruptReason;
    int trials = 0;
    int correct = 0;
    double successRate = 0.0;
    double successLow = 0.0;
    double successHigh = 0.0;
    double truePositiveRate = 0.0;
    double falsePositiveRate = 0.0;
    double durationSec = 0.0;
    double medianLatencyMs = 0.0;
    int trialsNotSaved = 0; ///< trials the records did not confirm
    int writesFailed = 0;   ///< every write to the records that failed
};

/// Translated name of a mode ("Active BCI", "Passive assist", "Assist as needed").
[[nodiscard]] QString modeName(TherapyMode mode);

} // namespace neurohand::ui

Q_DECLARE_METATYPE(neurohand::ui::SessionSetup)
Q_DECLARE_METATYPE(neurohand::ui::CalibrationSummary)
Q_DECLARE_METATYPE(neurohand::ui::SessionSummaryData)
