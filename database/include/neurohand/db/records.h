// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDate>
#include <QDateTime>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>
#include <vector>

/// Value types of the patient records, one per table (see database/README section in the
/// report): therapists, patients, sessions, calibrations, trials, exo_events, audit_log.
/// Plain values: copyable, no connection to the database once read.
namespace neurohand::db {

/// Primary key of any table (SQLite INTEGER PRIMARY KEY / PostgreSQL BIGINT identity).
using RowId = std::int64_t;

/// What a therapist account may do. Only administrators manage accounts or delete patients.
enum class Role { Therapist, Administrator };

/// Which hand the stroke affected.
enum class AffectedHand { Left, Right, Both };

/// How a session drove the exoskeleton: BCI-triggered (active), assisted (passive), a
/// calibration run that records trials without moving the hand, or assist-as-needed (the patient
/// tries first; the device completes the movement at a timeout).
enum class SessionMode { Active, Passive, Calibration, AssistAsNeeded };

/// Who closed the hand during a trial: nobody (it stayed open), the patient's decoded intent,
/// the assist-as-needed timeout, or the device in passive mode.
enum class HandCloser { None, Patient, Assist, Device };

/// Running until finished; a session still running when the program restarts is interrupted.
enum class SessionStatus { Running, Completed, Interrupted };

/// Why an interrupted session ended: the therapist ended it early (End session), STOP was
/// pressed, a device or the records failed, or the program was closed during it. Unknown for
/// completed sessions, sessions stored before schema version 8, and sessions recovery marked
/// interrupted after a crash or power cut.
enum class SessionEndCause { Unknown, Therapist, Stop, Fault, ProgramClosed };

/// What a trial cued, and what the decoder decided (None: no decision, e.g. gated off).
enum class Intent { Rest, Move, None };

/// Database names of the enums ("admin", "left", "active", "assist-as-needed", "running",
/// "move", "patient", ...).
[[nodiscard]] QString toDbString(Role value);
[[nodiscard]] QString toDbString(AffectedHand value);
[[nodiscard]] QString toDbString(SessionMode value);
[[nodiscard]] QString toDbString(HandCloser value);
/// What column `sessions.mode` holds for `value` (its CHECK knows active, passive and
/// calibration; assist-as-needed is "active" there and exact in `mode_chosen`).
[[nodiscard]] QString modeColumnValue(SessionMode value);
[[nodiscard]] std::optional<HandCloser> handCloserFromDb(const QString& text);
[[nodiscard]] QString toDbString(SessionStatus value);
/// "therapist", "stop", "fault", "program-closed"; empty for Unknown (stored as NULL).
[[nodiscard]] QString toDbString(SessionEndCause value);
[[nodiscard]] QString toDbString(Intent value);
[[nodiscard]] std::optional<Role> roleFromDb(const QString& text);
[[nodiscard]] std::optional<AffectedHand> affectedHandFromDb(const QString& text);
[[nodiscard]] std::optional<SessionMode> sessionModeFromDb(const QString& text);
[[nodiscard]] std::optional<SessionStatus> sessionStatusFromDb(const QString& text);
/// Unknown for an empty or unknown text.
[[nodiscard]] SessionEndCause sessionEndCauseFromDb(const QString& text);
/// Interrupted on purpose: the therapist ended it early, which is not a fault.
[[nodiscard]] constexpr bool endedEarly(SessionStatus status, SessionEndCause cause) noexcept {
    return status == SessionStatus::Interrupted && cause == SessionEndCause::Therapist;
}
[[nodiscard]] std::optional<Intent> intentFromDb(const QString& text);

/// Table `therapists`. The password hash never leaves the database layer.
struct Therapist {
    RowId id = 0;
    QString username;    ///< unique login name, 1..64 characters, no spaces
    QString displayName; ///< shown in the GUI and in reports
    Role role = Role::Therapist;
    bool active = true;          ///< deactivated accounts cannot log in
    int failedLogins = 0;        ///< consecutive failures since the last success
    QDateTime lockedUntil;       ///< UTC; invalid when not locked
    QDateTime createdAt;         ///< UTC
    QDateTime passwordChangedAt; ///< UTC
};

/// Who performs a change: a logged-in therapist, or the program itself (first-run setup,
/// command-line tools, crash recovery). Every create/update/delete names its actor.
struct Actor {
    std::optional<RowId> therapistId; ///< empty for the program itself
    QString name;                     ///< username, or "system:<tool>"
    Role role = Role::Therapist;

    [[nodiscard]] static Actor fromTherapist(const Therapist& therapist);
    /// The program acting on its own (e.g. "system:cli"); has administrator rights.
    [[nodiscard]] static Actor system(const QString& tool);
    [[nodiscard]] bool isAdministrator() const noexcept { return role == Role::Administrator; }
};

/// Fields a therapist enters for a patient. Validated by PatientRepository (InvalidInput
/// naming the field): code 1..32 of [A-Za-z0-9_-], name 1..200 characters, birth year
/// 1900..current year, stroke date not in the future and not before the birth year.
struct PatientInput {
    QString code; ///< pseudonymous, unique; what reports and exports show
    QString name;
    int birthYear = 0;
    AffectedHand affectedHand = AffectedHand::Right;
    QDate strokeDate; ///< optional: invalid when unknown
    QString notes;
};

/// Table `patients`.
struct Patient {
    RowId id = 0;
    PatientInput fields;
    QDateTime createdAt; ///< UTC
    QDateTime updatedAt; ///< UTC
};

/// What the GUI or demo knows when a session starts.
struct SessionStart {
    RowId patientId = 0;
    std::optional<RowId> therapistId; ///< empty for the headless demo
    SessionMode mode = SessionMode::Active;
    QString eegDevice;       ///< e.g. "simulated", "epoc-hid:SN1234"
    QString exoDevice;       ///< e.g. "serial:/dev/ttyACM0", "none"
    QString modelBundleHash; ///< SHA-256 of the model bundle, hex
    QDateTime startedAt;     ///< UTC; invalid means "now"
    QString notes;
    /// Who holds the session's lease (makeLeaseHolder() in repositories.h: station, process id
    /// and a random token; at most 200 characters). Empty: SessionRepository::begin makes one
    /// for its station; SessionRecorder fills in its own.
    QString leaseHolder;
};

/// Table `sessions`.
struct Session {
    RowId id = 0;
    SessionStart start;
    QString station;   ///< host name of the station that ran it
    QDateTime endedAt; ///< UTC; invalid while running
    SessionStatus status = SessionStatus::Running;
    /// Why an interrupted session ended (Unknown otherwise, and when it was not recorded).
    SessionEndCause endCause = SessionEndCause::Unknown;
    /// False for sessions stored before schema version 6: their mode column could not say
    /// assist-as-needed, so an "active" one may have been assist-as-needed.
    bool modeAsChosen = true;
    /// The database server's UTC time of the last lease renewal (begin or renewLease); invalid
    /// for sessions stored before schema version 5, which have no lease (and an empty
    /// start.leaseHolder).
    QDateTime leaseRenewedAt;
};

/// A running session whose lease is live (renewed within kLeaseStaleAfter): what a second
/// program shows instead of starting a session ("a session is running on station X").
struct LiveSessionInfo {
    RowId sessionId = 0;
    RowId patientId = 0;
    QString station;          ///< host name of the station running it
    QString holder;           ///< the lease holder (station, process id, token)
    QDateTime startedAt;      ///< UTC
    QDateTime leaseRenewedAt; ///< server UTC time of the last renewal
};

/// Table `calibrations`: the result of one calibration run within a session.
struct CalibrationRecord {
    RowId id = 0; ///< set when read back
    RowId sessionId = 0;
    QDateTime createdAt; ///< UTC; invalid means "now"
    int trials = 0;
    double accuracy = 0.0;       ///< fraction 0..1
    double accuracyCiLow = 0.0;  ///< 95 % confidence interval, fraction
    double accuracyCiHigh = 0.0; ///< 95 % confidence interval, fraction
    std::vector<int> icaComponentsRemoved;
    bool accepted = false;
    QString bundlePath;              ///< the calibrated model bundle folder (empty: none kept)
    double baseAccuracy = 0.0;       ///< the uncalibrated model on the same trials, fraction
    double baseAccuracyCiLow = 0.0;  ///< 95 % confidence interval, fraction
    double baseAccuracyCiHigh = 0.0; ///< 95 % confidence interval, fraction
    /// The decoder calibration kept ("base" = the CAE encoder with a re-fitted classifier,
    /// "mdm", "ts+logreg", ...; at most 64 characters). Empty for calibrations stored before
    /// schema version 4.
    QString decoder;
    /// SHA-256 (hex) of the bundle's model.json when stored: the fingerprint of the whole
    /// bundle. Empty for calibrations stored before schema version 7.
    QString bundleHash;
};

/// Table `trials`: one cue and what the decoder made of it.
struct TrialRecord {
    RowId id = 0; ///< set when read back
    RowId sessionId = 0;
    int index = 0;             ///< 0-based position in the session; unique per session
    Intent cue = Intent::Rest; ///< Rest or Move
    QDateTime onsetAt;         ///< UTC wall-clock time of the cue
    double onsetSec = 0.0;     ///< seconds since the session started (monotonic clock)
    Intent decoded = Intent::None;
    double probabilityMean = 0.0; ///< mean P(move) over the trial's windows
    double probabilityMin = 0.0;
    double probabilityMax = 0.0;
    int windows = 0;             ///< decoded 1-s windows in the trial
    double latencyMs = 0.0;      ///< cue onset to decision (ms); 0 when no decision
    std::optional<bool> correct; ///< empty when there was no decision
    QStringList gateReasons;     ///< why decisions were withheld ("artifact", "contact", ...)
    /// Who closed the hand during the trial; empty for trials stored before schema version 6,
    /// which did not record it.
    std::optional<HandCloser> handClosedBy;
};

/// Table `exo_events`: what the exoskeleton did (close, open, e-stop, fault, mode change).
struct ExoEvent {
    RowId id = 0; ///< set when read back
    RowId sessionId = 0;
    std::optional<RowId> trialId;
    QDateTime at; ///< UTC; invalid means "now"
    QString kind; ///< "close", "open", "estop", "fault", "mode", ... (1..32 characters)
    QString detail;
};

/// Table `audit_log`: who did what when, with the row before and after as JSON objects.
struct AuditEntry {
    RowId id = 0;
    QDateTime at; ///< UTC
    std::optional<RowId> actorId;
    QString actor;  ///< username or "system:<tool>"
    QString action; ///< "create", "update", "delete", "login", "login-failed", "lock", ...
    QString entity; ///< table name, e.g. "patients"
    std::optional<RowId> entityId;
    QString beforeJson; ///< empty when there was no row before
    QString afterJson;  ///< empty when there is no row after
};

} // namespace neurohand::db
