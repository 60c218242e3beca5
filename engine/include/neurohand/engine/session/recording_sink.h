// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/realtime/trial_tracker.h>

#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <future>
#include <optional>
#include <vector>

namespace neurohand::engine::session {

/// How the therapy phase drives the hand (stored with the session exactly as chosen).
enum class TherapyMode {
    Active,        ///< the decoder closes and opens the hand (BCI)
    Passive,       ///< the device moves the hand with the cues
    AssistAsNeeded ///< the patient tries first; the device completes the movement at a timeout
};

/// Stable key of a mode: "active", "passive", "assist-as-needed".
[[nodiscard]] const char* modeKey(TherapyMode mode) noexcept;

/// What a session records when it begins.
struct SessionStartRecord {
    std::int64_t patientId = 0;
    std::optional<std::int64_t> therapistId; ///< empty for the headless demo
    TherapyMode mode = TherapyMode::Active;
    QString eegDevice;       ///< e.g. "simulated", "epoc-hid:SN1234"
    QString exoDevice;       ///< e.g. "serial:/dev/ttyACM0", "simulated"
    QString modelBundleHash; ///< SHA-256 of the bundle's model.json, hex
    QDateTime startedAt;     ///< UTC
    QString notes;
};

/// One finished trial as the records keep it.
struct TrialRecordData {
    int index = 0;        ///< 0-based position in the session
    bool moveCue = false; ///< the cue: move (true) or rest
    QDateTime onsetAt;    ///< UTC wall-clock time of the cue
    double onsetSec = 0.0;
    std::optional<bool> decodedMove; ///< empty: no usable decision
    double probabilityMean = 0.0;
    double probabilityMin = 0.0;
    double probabilityMax = 0.0;
    int windows = 0;
    double latencyMs = 0.0; ///< cue onset → first movement decision; 0 when none
    std::optional<bool> correct;
    QStringList gateReasons;
    HandCloser handClosedBy = HandCloser::None; ///< who closed the hand during the trial
};

/// A calibration as the records keep it (fractions 0..1).
struct CalibrationRecordData {
    int trials = 0;
    double accuracy = 0.0;
    double accuracyLow = 0.0;
    double accuracyHigh = 0.0;
    double baseAccuracy = 0.0;
    double baseAccuracyLow = 0.0;
    double baseAccuracyHigh = 0.0;
    std::vector<int> icaComponentsRemoved;
    bool accepted = false;
    QString bundlePath;
    QString decoder;
    QString bundleHash; ///< SHA-256 of the bundle's model.json
};

/// How a session ended: all its trials done, or interrupted and why. The records keep the
/// why, so that a session the therapist ended on purpose is not read as a fault.
enum class SessionEnd {
    Completed,
    EndedByTherapist, ///< End session (the patient tired, the plan changed)
    Stopped,          ///< STOP (the emergency stop)
    Fault,            ///< a device, the decoder or the records failed
    ProgramClosed,    ///< the program was closed during the session
};

/// Where a TherapySession writes what happens: database/ implements it on the patient records.
/// Every call returns at once; its future says whether the write reached the records. The
/// session checks every result: a failure pauses the session and is shown. Called from the
/// session's thread only; the futures may be completed on any thread.
class RecordingSink {
public:
    virtual ~RecordingSink() = default;
    /// Starts the session's record (and its lease: one live session per database).
    virtual std::future<Result<void>> begin(const SessionStartRecord& start) = 0;
    virtual std::future<Result<void>> trial(const TrialRecordData& trial) = 0;
    /// What the hand did ("close", "open", "estop", "fault", "restart", ...), when it did it.
    virtual std::future<Result<void>> exoEvent(const QString& kind, const QString& detail,
                                               const QDateTime& atUtc) = 0;
    virtual std::future<Result<void>> calibration(const CalibrationRecordData& calibration) = 0;
    /// An audit entry about this session (overrides, clears of latched faults, stalls).
    virtual std::future<Result<void>> event(const QString& action, const QJsonObject& detail) = 0;
    /// Renews the session's lease; fails when another program took the session over.
    virtual std::future<Result<void>> renewLease() = 0;
    virtual std::future<Result<void>> finish(SessionEnd end) = 0;
};

} // namespace neurohand::engine::session
