// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/calibration/erd.h>
#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/session_runner.h>
#include <neurohand/engine/exo/modes.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/realtime/cue_schedule.h>
#include <neurohand/engine/realtime/trial_tracker.h>
#include <neurohand/engine/session/recording_sink.h>
#include <neurohand/engine/thread_priority.h>

#include <QDateTime>
#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>

#include <array>
#include <atomic>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace neurohand::engine::session {

/// The move cue of an assist-as-needed session with the hand's `limits`: the patient's own
/// attempt (the assist's timeout), then the assisted close and its hold, so that the hand
/// completes the movement within the cue it belongs to; never shorter than `cueSec`, rounded up
/// to 0.1 s. The session and the GUI's run plan use this one rule.
[[nodiscard]] double assistMoveCueSec(const exo::HandLimits& limits,
                                      const exo::AssistAsNeededMode::Config& assist, double cueSec);

/// A calibration the patient's records keep as accepted.
struct AcceptedCalibration {
    AcceptedCalibration(std::filesystem::path folder, QString modelHash = {}) // NOLINT: implicit
        : bundle(std::move(folder))
        , bundleHash(std::move(modelHash)) {}
    std::filesystem::path bundle;
    /// SHA-256 (hex) of its model.json when it was accepted; a bundle whose model.json no
    /// longer has it was changed on disk and is not used. Empty: not fingerprinted (stored
    /// before the records kept it), checked by its part hashes alone.
    QString bundleHash;
};

/// What one session does, chosen before it starts.
struct SessionPlan {
    SessionStartRecord record; ///< patient, therapist, devices and notes for the records
    QString patientCode;       ///< names the calibrated bundles' folder
    TherapyMode mode = TherapyMode::Active;
    int trials = 20;                   ///< therapy trials (half move, half rest)
    int calibrationTrialsPerClass = 0; ///< 0: no calibration, therapy at once
    bool alternateCues = false;        ///< rest, move, rest, ... instead of a shuffled order
    std::filesystem::path baseBundle;
    /// The patient's accepted calibrations, newest first. The first of them whose bundle loads
    /// is the one in force: it decodes when no new calibration is made, and is where "roll
    /// back" goes. One that does not load (deleted, corrupt) is logged and passed over, so a
    /// broken newest calibration falls back to the previous good one, not to the base bundle.
    /// So is one whose model.json changed after it was accepted (its fingerprint differs).
    std::vector<AcceptedCalibration> calibrationsInForce;
    std::filesystem::path calibrationDir; ///< calibrated bundles go to <dir>/<code>/<UTC stamp>
    calibration::CalibrationOptions calibration;
    double getReadySec = 3.0;
    double cueSec = 4.0;     ///< therapy move cue (and rest cue when restCueSec is 0)
    double restCueSec = 0.0; ///< therapy rest cue; 0 = cueSec
    double calibrationCueSec = 4.0;
    /// A trial is scored on decisions from this long after its cue (TrialTracker).
    double scoreDelaySec = 1.5;
    std::uint64_t seed = 0; ///< cue order; 0 = from the clock
    exo::ActiveMode::Config active;
    exo::AssistAsNeededMode::Config assist;
    double passiveGripPercent = 60.0;
    double passiveSpeedDps = 20.0;
    /// A decision whose newest sample is older than this never reaches the hand.
    double maxDecisionAgeMs = 300.0;
    /// Active and assist-as-needed: a closed hand opens after this long without a usable
    /// decision (gated windows, a lost electrode, EMG while straining).
    double openWithoutDecisionSec = 2.0;
    /// A session paused by a fault (hand, headset, records) ends as interrupted after this long.
    double faultPauseTimeoutSec = 300.0;
    int leaseRenewMs = 2000; ///< the records lease is renewed this often
    /// With a display (the GUI): when displayAlive() was not called for this long, the patient
    /// is not seeing the cues: the cue schedule stops at the last sign of life, and the cue
    /// under way is repeated when the display is back. 0: no display (the CLI).
    double displayWatchdogSec = 0.0;
};

/// How the session reaches its devices. The factories are called on the session's thread.
struct SessionDevices {
    std::function<Result<std::unique_ptr<EegSource>>()> makeSource;
    std::function<std::unique_ptr<ExoLink>()> makeExoLink;
    ExoControllerOptions exoOptions;
    /// SCHED_RR priority the session asks for its hand link thread (requestRealtimePriority),
    /// so that a loaded station does not delay the heartbeat past the device's watchdog; 0 =
    /// normal scheduling.
    int linkRealtimePriority = kLinkRealtimePriority;
    /// The source is the simulated headset: its simulated patient follows the cues.
    bool simulatedPatient = false;
};

/// The steps a session goes through.
enum class SessionPhase {
    Idle,
    Connecting,     ///< opening the exoskeleton link
    HandCheck,      ///< the hand waits for the therapist (unpowered, or a latched fault)
    ElectrodeCheck, ///< headset running, contact shown
    Calibration,    ///< calibration wizard (ready, recording, fitting, result)
    Therapy,        ///< cue-driven trials (possibly paused)
    Ended
};

/// Whether the hand can move, as the device reports it.
enum class HandReadiness {
    Disconnected, ///< no link, or the handshake is under way
    Latched,      ///< an e-stop or fault is latched: an operator must clear it
    Unpowered,    ///< servos unpowered: the therapist must confirm the hand is open
    PoweringOn,   ///< POWER_ON / SET_MODE under way
    Ready         ///< powered, armed, no blocking fault
};

/// The hand as the session last saw it.
struct HandState {
    HandReadiness readiness = HandReadiness::Disconnected;
    std::uint16_t faults = 0;
    /// Per finger, what the picture draws: a powered finger's output angle; an unpowered
    /// finger's measured angle where the device measures it (position feedback); else its
    /// reported angle, or its last known one (anglesLastKnown).
    std::array<double, exo::kFingerCount> anglesDeg{};
    double maxAngleDeg = 120.0;
    /// After a controller restart, until the hand is powered again: the most closed finger's
    /// angle when the hand was last reported powered (0: no restart, or nothing known). A
    /// device without position feedback reports its open angle after a boot, wherever the
    /// fingers are; the therapist must open them before switching the motors on.
    double angleBeforeRestartDeg = 0.0;
    /// After such a restart, until the hand is powered again: some unpowered finger that the
    /// device cannot measure is drawn in `anglesDeg` at its angle in the last powered status,
    /// not at the open angle such a device reports after a boot (the picture shows where the
    /// finger was last known to be, and says so).
    bool anglesLastKnown = false;
};

/// Why the therapist is told something. The UI words each kind in the session's language.
enum class NoticeKind {
    HandLatchedAtConnect, ///< e-stop or fault latched when the hand connected
    HandFault,            ///< a fault latched during the session (faults says which)
    HandRestarted,        ///< the hand controller restarted
    HandCommandRefused,   ///< the device refused a command or did not answer
    HandLost,             ///< the exoskeleton link was lost
    HandReconnected,      ///< the link is back (latched faults still need clearing)
    HandCleared,          ///< the device cleared a latch the operator released
    HandClearRefused,     ///< the device refused the release: the latch's cause is still there
    HeadsetLost,          ///< the headset stopped or disappeared
    RecordsFailed,        ///< a write to the records failed
    LeaseLost,            ///< another program took over this session's records
    StaleDecisions,       ///< decisions arrived too late to drive the hand (count in detail)
    DisplayStall,         ///< the screen froze; the trial under way is repeated
    PauseTimeout,         ///< paused by a fault too long: the session ended
    StartFailed,          ///< the session could not start (detail says why)
    /// The therapy begins with an earlier accepted calibration of the patient: the newest (and
    /// any after the one used) cannot be used (detail says why). Does not pause.
    CalibrationPassedOver,
    /// None of the patient's accepted calibrations can be used: the model bundle decodes.
    /// Does not pause.
    NoCalibrationUsable
};

/// Something the therapist must be told, with a developer-level detail for the log.
struct SessionNotice {
    NoticeKind kind = NoticeKind::StartFailed;
    std::uint16_t faults = 0;
    QString detail;
    bool paused = false; ///< the session paused because of it
};

/// Where the cues stand (for the calibration or therapy page).
struct CueView {
    enum class Stage { GetReady, Cue, Break, Paused, Finished };
    bool calibration = false;
    Stage stage = Stage::GetReady;
    int trial = -1; ///< 0-based
    int total = 0;  ///< trials in the schedule
    bool move = false;
    double secondsLeft = 0.0;
};

/// How a calibration ends.
enum class CalibrationChoice { Accept, Reject, RollBack };

/// The end of a session.
struct SessionOutcome {
    bool interrupted = false;
    SessionEnd end = SessionEnd::Completed; ///< how it ended, as the records keep it
    QString reason; ///< English, for logs; the UI words the cause from `cause`
    std::optional<NoticeKind> cause;
    bool stopPressed = false;
    std::vector<TrialResult> results;
    int trialsStored = 0;    ///< confirmed by the records
    int trialsNotStored = 0; ///< failed or never confirmed
    int failedWrites = 0;    ///< writes of any kind that never reached the records
    /// The records confirmed the session's end (status and end time). False without records,
    /// or when that write failed: the session's row then stays "running" until the next
    /// program that opens the records finds its lease stale and marks it interrupted.
    bool endRecorded = false;
    double durationSec = 0.0;
    double truePositiveRate = 0.0;
    double falsePositiveRate = 0.0;
    std::uint64_t staleDecisions = 0; ///< dropped by the age check
    LatencySummary latency;           ///< decision latency
    LatencySummary sampleToCommand;   ///< newest sample → targets written
    std::uint64_t decisions = 0;
    std::size_t ringOverruns = 0;
};

/// The one implementation of a therapy session (GUI and `neurohand-cli demo`): exoskeleton
/// controller, acquisition runner and decoder, cue schedule on the headset's sample clock,
/// calibration capture, trial tracker, the three modes and the records. It lives on its own
/// thread (TherapySessionThread); every command may be called from any thread and runs on the
/// session's thread; events are signals (queued to other threads).
///
/// Safety: latched faults are cleared only by clearLatchedFaults() (the operator confirmed the
/// hand is open); the servos are powered only after confirmHandOpen() or clearLatchedFaults();
/// emergencyStop() reaches the wire from the session's thread without any other thread's event
/// loop; a device fault, refused command, lost hand, lost headset or failed write pauses the
/// session with the hand relaxed; ending sets the device idle and stops its heartbeat for good.
class TherapySession : public QObject {
    Q_OBJECT
public:
    /// Steady-clock nanoseconds; injected by tests. Default: std::chrono::steady_clock.
    using Clock = std::function<std::int64_t()>;

    TherapySession(SessionPlan plan, SessionDevices devices, std::shared_ptr<RecordingSink> sink,
                   Clock clock = {}, QObject* parent = nullptr);
    ~TherapySession() override;

    // Commands: any thread. Each is applied on the session's thread, in call order.
    /// Loads the bundles, begins the records, connects the hand.
    void start();
    /// STOP: ESTOP on the wire at once, then the session ends as interrupted.
    void emergencyStop();
    /// The therapist confirmed that the hand is open and relaxed: power the servos at the open
    /// angle (POWER_ON), arm the mode.
    void confirmHandOpen();
    /// The operator confirmed the hand is open and relaxed: CLEAR_ESTOP / CLEAR_FAULTS, then
    /// POWER_ON at the open angle. Written to the audit log with `who`.
    void clearLatchedFaults(const QString& who);
    /// Leaves the electrode check (an override reason and the bad electrodes are audited).
    void proceedFromElectrodes(const QString& overrideReason = {},
                               const QStringList& badElectrodes = {});
    void startCalibration();
    void cancelCalibration();
    /// No calibration now (none running, being fitted or waiting for its choice): therapy decodes
    /// with the patient's calibration in force, else the model bundle; audited as
    /// "calibration-skipped".
    void skipCalibration();
    void finishCalibration(CalibrationChoice choice);
    void pause();
    void resume();
    /// The display is showing the session (the GUI calls it from its own thread every frame
    /// tick). Lock-free.
    void displayAlive() noexcept;
    /// Ends the session as interrupted, `how` saying why (the therapist's End session, the
    /// program closing, a fault the caller saw); `reason` is for the log.
    void end(const QString& reason, SessionEnd how);

    // Any thread.
    [[nodiscard]] bool hasEnded() const noexcept { return m_endedFlag.load(); }

Q_SIGNALS:
    void phaseChanged(neurohand::engine::session::SessionPhase phase);
    void handChanged(const neurohand::engine::session::HandState& hand);
    void notice(const neurohand::engine::session::SessionNotice& notice);
    void pausedChanged(bool paused);
    void cueChanged(const neurohand::engine::session::CueView& cue);
    /// The headset started: its labels and rate, and the model's channels and rate.
    void sourceStarted(const std::vector<std::string>& sourceLabels, double sourceRateHz,
                       const std::vector<std::string>& modelLabels, double modelRateHz,
                       double onThreshold, double offThreshold);
    void tracesReady(const neurohand::engine::SampleMatrix& samplesUv, double rateHz);
    /// Contact per sensor: `sensors` are the source's channels, then its reference sensors
    /// (SourceInfo::referenceLabels, e.g. CMS and DRL).
    void contactReady(const std::vector<std::string>& sensors,
                      const std::vector<neurohand::engine::ContactQuality>& contact);
    /// A decision and the session time (s) it belongs to.
    void decisionReady(const neurohand::engine::WindowDecision& decision, double sessionSec);
    void trialFinished(const neurohand::engine::TrialResult& result, int done, int total);
    /// Calibration recorded; fitting on a worker thread.
    void calibrationFitting();
    void calibrationFitted(
        std::shared_ptr<const neurohand::engine::calibration::CalibrationResult> result,
        bool previousAvailable);
    void calibrationFailed(const neurohand::Error& error);
    /// The calibration recording's signal check (move vs rest band power per model electrode,
    /// contact, verdict); sent before calibrationFitted() or calibrationFailed(), also when the
    /// fit fails. Not sent when the check itself cannot run (the reason goes to logLine()).
    void calibrationSignalChecked(
        std::shared_ptr<const neurohand::engine::calibration::ErdReport> report);
    /// The bundle therapy decodes with (after a calibration choice or at start).
    void decodingWith(const QString& bundlePath, const QString& why);
    void ended(const neurohand::engine::session::SessionOutcome& outcome);
    /// A line for the log (CLI prints it).
    void logLine(const QString& text);

private:
    /// Issues one write to the records; kept so that a write that failed can be issued again.
    using SinkWrite = std::function<std::future<Result<void>>(RecordingSink&)>;
    /// What a write to the records is, for what its result means (the names are for the log).
    enum class WriteKind {
        Entry,        ///< a hand event, calibration, audit entry, the session's start
        Trial,        ///< counted in trialsStored
        Lease,        ///< the renewal every 2 s
        RecordsCheck, ///< the renewal a resume after a records failure waits for
        SessionEnd,   ///< confirms endRecorded
    };
    struct PendingWrite {
        std::future<Result<void>> future;
        QString what;
        WriteKind kind = WriteKind::Entry;
        SinkWrite again; ///< written again if it fails; empty for the lease and the session's end
    };
    struct UnsavedWrite {
        QString what;
        WriteKind kind = WriteKind::Entry;
        SinkWrite write;
    };

    void doStart();
    void doEmergencyStop();
    void doConfirmHandOpen();
    void doClearLatched(const QString& who);
    void doProceed(const QString& overrideReason, const QStringList& bad);
    void doStartCalibration();
    void doCancelCalibration();
    void doFinishCalibration(CalibrationChoice choice);
    void doSkipCalibration();
    /// Therapy decodes with `bundle` from now (said as `shownPath`, `why`): a new runner on it,
    /// then the therapy's cues. A runner that does not start ends the session.
    void decodeWithAndStartTherapy(std::unique_ptr<model::ModelBundle> bundle,
                                   const QString& shownPath, const QString& why);
    void doPause(std::optional<NoticeKind> cause);
    void doResume();
    /// `stalledSec`: how long the screen or the session stood still (wall clock), for the notice;
    /// an empty `why` holds without a notice (the backlog of a stall that was announced).
    void holdCues(double fromStreamSec, const QString& why, double stalledSec);
    [[nodiscard]] bool watchDisplay(std::int64_t nowNs);
    void finishSession(bool interrupted, const QString& reason, std::optional<NoticeKind> cause);

    void onExoConnected(const exo::DeviceInfo& info);
    void onExoStatus(const exo::DeviceStatus& status);
    void onExoFaults(std::uint16_t previous, std::uint16_t current);
    void onExoRestarted(const QString& reason);
    void onExoLost(const QString& reason);
    void onExoCommandFailed(exo::Command command, const Error& error);
    void onExoAcknowledged(exo::Command command);
    void onTargetsAcknowledged(const exo::TargetsCommand& command);
    /// Runs `call` on the link's thread; a refusal before the wire comes back to
    /// onLocalRefusal() (after `onRefused`) on the session's thread.
    void exoCall(std::function<Result<void>(ExoController&)> call, const QString& what,
                 std::function<void()> onRefused = {});
    void onLocalRefusal(const QString& what, const Error& error);
    void stopHandLink();
    void publishHand();
    void setReadiness(HandReadiness readiness);

    [[nodiscard]] Result<void> startRunner();
    void stopRunner();
    void onRaw(const SampleMatrix& samples, const std::vector<ContactQuality>& contact);
    void onDecision(const WindowDecision& decision);
    void onSourceFailed(const Error& error);
    void setSimulatedIntent(bool move);

    void tick();
    void calibrationTick();
    void therapyTick();
    /// Active and assist-as-needed: a closed hand opens after openWithoutDecisionSec without a
    /// usable decision.
    void openWithoutDecision();
    void beginTrial(const CueStep& step);
    void finishTrial();
    /// Records and reports a trial the tracker ended (nothing when none was running).
    void storeTrial(const std::optional<TrialResult>& result);
    void fitCalibration();
    void onCalibrationDone(Result<calibration::CalibrationResult> result);
    void startTherapy();
    void relaxHand();
    /// The device's answer to a CLEAR_ESTOP or CLEAR_FAULTS the operator asked for.
    void onClearAnswered(exo::Command command, const std::optional<Error>& refusal);
    void sendTargets(const exo::TargetsCommand& command, const QString& kind,
                     std::int64_t newestSampleNs = 0);
    /// A command of the assist-as-needed mode, named by who moves the hand.
    void sendAssistCommand(const exo::TargetsCommand& command, double nowSec, std::int64_t eegNs);
    /// Writes to the records (nothing before they have begun); a write that fails is kept and
    /// written again by retryUnsavedWrites().
    void record(const QString& what, SinkWrite write, WriteKind kind = WriteKind::Entry);
    /// A write that is not written again (the lease's renewal, the session's end).
    void recordOnce(std::future<Result<void>> future, const QString& what, WriteKind kind);
    /// Writes again every trial, hand event and audit entry whose write failed (a locked or full
    /// database that came back): on resume and at the end, so that a passing fault loses none.
    void retryUnsavedWrites();
    void recordExo(const QString& kind, const QString& detail);
    void pollWrites();
    void raise(NoticeKind kind, const QString& detail, std::uint16_t faults = 0,
               bool pauses = false);
    void setPhase(SessionPhase phase);
    void emitCue(const CueStep& step, bool calibration, int total);

    [[nodiscard]] std::int64_t nowNs() const { return m_clock(); }
    /// Seconds of EEG the headset has delivered in this session (the session's time base).
    [[nodiscard]] double streamSec() const;
    [[nodiscard]] bool armedMode() const noexcept;
    [[nodiscard]] exo::DeviceMode deviceMode() const noexcept;

    SessionPlan m_plan;
    SessionDevices m_devices;
    std::shared_ptr<RecordingSink> m_sink;
    Clock m_clock;
    SessionPhase m_phase = SessionPhase::Idle;
    std::atomic<bool> m_endedFlag{false};
    bool m_ended = false;
    QDateTime m_startedUtc;
    std::int64_t m_startedNs = 0;

    // Hand.
    /// Lives on m_linkThread; guarded by m_exoMutex for emergencyStop() from other threads.
    ExoController* m_exo = nullptr;
    std::mutex m_exoMutex;
    std::unique_ptr<QThread> m_linkThread;
    QString m_linkDescription;
    bool m_connected = false;
    std::optional<exo::DeviceStatus> m_lastStatus;
    std::optional<exo::HandLimits> m_limits;
    HandState m_hand;
    bool m_connectedOnce = false;
    bool m_powerOnPending = false;
    /// What the hand event "power-on" will say once the device acknowledged the POWER_ON.
    QString m_powerOnDetail;
    bool m_modePending = false;
    bool m_stopPressed = false;
    /// Set by emergencyStop() on the caller's thread before the ESTOP frame is written: the
    /// hand's report of that e-stop (which can come in before doEmergencyStop runs) is the
    /// therapist's STOP, not the hand's own stop button pausing the session.
    std::atomic<bool> m_stopRequested{false};
    /// Set by end() and the destructor: an interruption that is not a fault.
    std::optional<SessionEnd> m_endAs;
    std::optional<exo::ActiveMode> m_active;
    std::optional<exo::AssistAsNeededMode> m_assist;
    exo::HandPose m_commandedPose = exo::HandPose::Open;
    std::vector<std::pair<exo::TargetsCommand, QString>> m_sentTargets; ///< awaiting an ACK
    std::int64_t m_pendingCommandSampleNs = 0;
    LatencyStats m_sampleToCommand;

    // Headset and decoder.
    std::unique_ptr<model::ModelBundle> m_baseBundle;
    std::unique_ptr<model::ModelBundle> m_activeBundle;
    /// The first of m_plan.calibrationsInForce that loaded, with its bundle (empty: none).
    struct InForce {
        std::filesystem::path path;
        std::unique_ptr<model::ModelBundle> bundle;
        bool newest = false; ///< the newest accepted calibration, not an earlier one
        QString why = QStringLiteral("the model bundle"); ///< for decodingWith()
    };
    /// The newest of the patient's accepted calibrations that loads (empty bundle: none); sets
    /// m_decoderNotice when it is not the newest or when none of them loads.
    [[nodiscard]] InForce loadCalibrationInForce();
    /// Said when the therapy begins: which calibration decodes, when it is not the newest.
    std::optional<std::pair<NoticeKind, QString>> m_decoderNotice;
    std::unique_ptr<SessionRunner> m_runner;
    std::optional<CueSignal> m_cueSignal;
    EegSource* m_source = nullptr; ///< owned by m_runner
    std::vector<std::string> m_sourceLabels;
    std::vector<std::string> m_contactLabels; ///< source channels, then reference sensors
    double m_sourceRateHz = 0.0;
    std::int64_t m_streamSamples = 0; ///< samples delivered since the session began
    std::int64_t m_runnerSamples = 0; ///< samples delivered by the current runner
    bool m_headsetLost = false;
    std::uint64_t m_decisionsTotal = 0;
    LatencyStats m_decisionLatency;
    std::size_t m_overruns = 0;

    // Calibration.
    std::optional<CueSchedule> m_calibrationSchedule;
    double m_calibrationStartSec = 0.0;
    int m_calibrationTrial = -1;
    std::int64_t m_calibrationFirstSample = 0; ///< runner sample index the recording starts at
    std::vector<SampleMatrix> m_calibrationChunks;
    std::vector<Event> m_calibrationEvents;
    std::optional<calibration::ContactTally> m_calibrationContact;
    std::unique_ptr<QThread> m_fitThread;
    std::shared_ptr<std::atomic<bool>> m_fitCancel; ///< set: the fit stops, writes nothing
    std::optional<calibration::CalibrationResult> m_fitted;
    std::filesystem::path m_fittedFolder;
    /// Stops a fit under way and removes a fitted bundle that no calibration row points at (the
    /// calibration EEG beside it is kept).
    void dropUnrecordedFit();
    /// The calibration EEG whose file could not be written, kept to be written again when the
    /// therapist chooses and at the end (a full disk freed meanwhile loses nothing).
    struct UnsavedEeg {
        Recording recording;
        std::filesystem::path file;
    };
    std::optional<UnsavedEeg> m_unsavedCalibrationEeg;
    /// Writes m_unsavedCalibrationEeg again; true when nothing is left unsaved.
    bool saveCalibrationEegAgain();

    // Therapy.
    std::optional<CueSchedule> m_schedule;
    double m_therapyStartSec = 0.0;
    int m_trial = -1;
    bool m_trialIsMove = false;
    TrialTracker m_tracker;
    bool m_paused = false;
    std::optional<NoticeKind> m_pauseCause;
    std::int64_t m_pausedAtNs = 0;
    double m_lastUsableSec = 0.0; ///< session time of the last usable decision
    std::uint64_t m_staleDecisions = 0;
    std::uint64_t m_staleReported = 0;
    std::int64_t m_lastTickNs = 0;
    double m_lastTickStreamSec = 0.0;      ///< streamSec() at the last tick (a stall holds from it)
    std::int64_t m_catchUpUntilNs = 0;     ///< until then, EEG faster than real time is held
    std::int64_t m_displayAliveSeenNs = 0; ///< the display's last frame time the tick has seen
    double m_displayAliveStreamSec = 0.0;  ///< streamSec() when the tick first saw it
    std::int64_t m_displayStallStartNs = 0; ///< the display's last frame before the stall
    std::atomic<std::int64_t> m_displayAliveNs{0};
    bool m_displayStalled = false;
    double m_displayStallFromSec = 0.0;
    QDateTime m_streamStartUtc; ///< wall-clock time of the first sample
    QDateTime m_trialOnsetUtc;  ///< wall-clock time of the running trial's cue
    QString m_clearBy;          ///< who asked for the latest release of a latch
    std::int64_t m_clearPendingUntilNs = 0;

    // Records.
    std::vector<PendingWrite> m_writes;
    int m_trialsStored = 0;
    std::vector<UnsavedWrite> m_unsaved; ///< failed, to write again
    bool m_checkingRecords = false;      ///< a resume waits for the records to answer
    double m_lastPoweredAngleDeg = 0.0;  ///< most closed finger in the last powered status
    std::array<double, exo::kFingerCount> m_lastPoweredAnglesDeg{}; ///< per finger, the same
    /// Per finger, the angle in the last powered status before a controller restart (drawn
    /// for a finger that cannot be measured until the hand is powered again).
    std::array<double, exo::kFingerCount> m_anglesBeforeRestartDeg{};
    bool m_recordsChecked = false; ///< they did: the resume goes on
    int m_failedWrites = 0;
    bool m_endRecorded = false;
    bool m_recordsBegun = false;
    std::int64_t m_lastLeaseNs = 0;

    QTimer m_tick;
};

/// Runs a TherapySession on its own thread: made on the caller's thread, moved there, and
/// destroyed on it (the session ends as interrupted if still running). The caller connects to
/// session()'s signals (queued) and calls its commands.
class TherapySessionThread {
public:
    TherapySessionThread(SessionPlan plan, SessionDevices devices,
                         std::shared_ptr<RecordingSink> sink, TherapySession::Clock clock = {});
    ~TherapySessionThread();
    TherapySessionThread(const TherapySessionThread&) = delete;
    TherapySessionThread& operator=(const TherapySessionThread&) = delete;

    [[nodiscard]] TherapySession* session() const noexcept { return m_session; }
    [[nodiscard]] QThread* thread() const noexcept { return m_thread.get(); }

private:
    std::unique_ptr<QThread> m_thread;
    TherapySession* m_session = nullptr;
};

/// A trial's result as the session's recording sink receives it: the onset at `startedUtc` +
/// the trial's onset (an invalid time for an invalid `startedUtc`), decoded and correct only
/// when the trial had usable decisions. Also what the GUI and the headless demo feed to the
/// records' per-cue rule (db::cueResults) for a session's own results.
[[nodiscard]] TrialRecordData toTrialRecordData(const TrialResult& r, const QDateTime& startedUtc);

/// Registers the session's value types for queued signals (called by TherapySession).
void registerSessionMetaTypes();

} // namespace neurohand::engine::session

Q_DECLARE_METATYPE(neurohand::engine::session::SessionPhase)
Q_DECLARE_METATYPE(neurohand::engine::session::HandState)
Q_DECLARE_METATYPE(neurohand::engine::session::SessionNotice)
Q_DECLARE_METATYPE(neurohand::engine::session::CueView)
Q_DECLARE_METATYPE(neurohand::engine::session::SessionOutcome)
Q_DECLARE_METATYPE(neurohand::engine::TrialResult)
Q_DECLARE_METATYPE(std::shared_ptr<const neurohand::engine::calibration::CalibrationResult>)
Q_DECLARE_METATYPE(std::shared_ptr<const neurohand::engine::calibration::ErdReport>)
