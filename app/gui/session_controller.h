// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/records.h>
#include <neurohand/db/worker.h>
#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/session_runner.h>
#include <neurohand/engine/exo/modes.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/realtime/cue_schedule.h>
#include <neurohand/engine/realtime/decoder_engine.h>
#include <neurohand/engine/realtime/trial_tracker.h>
#include <neurohand/ui/session_types.h>

#include <QDateTime>
#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QThread>
#include <QTimer>

#include <future>
#include <memory>
#include <optional>
#include <vector>

namespace neurohand::ui {
class CalibrationPage;
class ElectrodeCheckPage;
class LiveSessionPage;
class SessionSummaryPage;
} // namespace neurohand::ui

namespace neurohand::app {

/// Stops a thread's event loop and waits for it (STYLE.md section 4).
struct ThreadStopper {
    void operator()(QThread* thread) const {
        thread->quit();
        thread->wait();
        delete thread;
    }
};

/// Timing and storage of a session.
struct SessionControllerOptions {
    double getReadySec = 3.0;       ///< "get ready" before the first cue
    double cueSec = 4.0;            ///< therapy cue length
    double calibrationCueSec = 4.0; ///< calibration cue length
    /// A trial is scored on the decisions from this long after its cue: before, the 1-s window
    /// and the smoothing still hold the previous cue's EEG (TrialTracker).
    double scoreDelaySec = 1.5;
    QString modelsDir;          ///< calibrated bundles go to <modelsDir>/<patient code>/<time>
    bool simulatedPaced = true; ///< false: simulated headset as fast as read (never in a session)
    std::uint64_t seed = 0;     ///< cue order; 0 = from the clock
    engine::exo::ActiveMode::Config active;
    engine::exo::AssistAsNeededMode::Config assist;
    double passiveGripPercent = 60.0; ///< passive assist closes the hand this far
    double passiveSpeedDps = 20.0;    ///< and this fast (clamped by the device's cap)
};

/// Runs one session for one patient: connects the exoskeleton and the headset, shows the
/// electrode check, runs the calibration wizard (records the raw EEG of N cued trials per class,
/// re-fits ICA and classifier on a worker thread, lets the therapist accept, reject or roll
/// back), then the cue-driven therapy in the chosen mode, and stores the session, every trial,
/// the calibration and the exoskeleton events as they happen. Any fault (STOP, headset or
/// exoskeleton lost) relaxes or stops the hand and ends the session as interrupted with every
/// trial so far stored. GUI thread; the decoder runs on its own engine thread.
class SessionController : public QObject {
    Q_OBJECT
public:
    enum class Step { Idle, Connecting, ElectrodeCheck, Calibration, Therapy, Summary };
    Q_ENUM(Step)

    struct Views {
        ui::ElectrodeCheckPage* electrodes = nullptr;
        ui::CalibrationPage* calibration = nullptr;
        ui::LiveSessionPage* live = nullptr;
        ui::SessionSummaryPage* summary = nullptr;
    };

    SessionController(Views views, db::DatabaseWorker* records,
                      const engine::EegSourceRegistry* sources, SessionControllerOptions options,
                      QObject* parent = nullptr);
    ~SessionController() override;

    /// Starts a session. `inForce` is the patient's newest accepted calibration (from
    /// SessionRepository::acceptedCalibrationsOf): without a new calibration the therapy decodes
    /// with its bundle, and "roll back" returns to it. InvalidInput/ModelInvalid when the bundle
    /// does not load or the source key is unknown (nothing is started then). The steps follow
    /// through stepChanged().
    [[nodiscard]] Result<void> begin(const db::Patient& patient, const db::Actor& actor,
                                     const ui::SessionSetup& setup,
                                     const std::optional<db::CalibrationRecord>& inForce = {});

    [[nodiscard]] Step step() const noexcept { return m_step; }
    [[nodiscard]] const std::vector<engine::TrialResult>& trialResults() const noexcept {
        return m_tracker.results();
    }
    /// Folder of the bundle the therapy decodes with (base or calibrated).
    [[nodiscard]] QString activeBundlePath() const;

public Q_SLOTS:
    /// STOP: e-stop the hand and end the session as interrupted.
    void emergencyStop();
    /// Ends a running session (completed when all trials are done, else interrupted).
    void end(const QString& reason = {});

Q_SIGNALS:
    void stepChanged(neurohand::app::SessionController::Step step);
    void sessionEnded(const neurohand::ui::SessionSummaryData& summary);
    /// A line for the shell's status area (errors included).
    void message(const QString& text);

private:
    void setStep(Step step);
    [[nodiscard]] Result<void> startRunner();
    void stopRunner();
    void onExoConnected(const engine::exo::DeviceInfo& info);
    void onRaw(const engine::SampleMatrix& samples,
               const std::vector<engine::ContactQuality>& contact);
    void onDecision(const engine::WindowDecision& decision);
    void onSourceFailed(const Error& error);
    void onExoLost(const QString& reason);
    void proceedFromElectrodes();
    void startCalibration();
    void cancelCalibration();
    void calibrationTick();
    void fitCalibration();
    void onCalibrationFitted(Result<engine::calibration::CalibrationResult> result);
    void finishCalibration(bool accept, bool rollback);
    void startTherapy();
    void therapyTick();
    void beginTrial(const engine::CueStep& step);
    /// Holds `schedule` over a gap between two ticks longer than a second (the GUI thread did
    /// not run, so no cue was seen) and logs it; true when it did.
    bool holdOverStall(engine::CueSchedule& schedule, double startSec, double& lastTickSec,
                       double now, const char* phase);
    void finishTrial(double endSec);
    void pauseTherapy();
    void resumeTherapy();
    void relaxHand();
    void sendToHand(const engine::exo::TargetsCommand& command, const QString& kind);
    void recordExo(const QString& kind, const QString& detail);
    void finishSession(db::SessionStatus status, const QString& reason);
    [[nodiscard]] double sessionSeconds() const;
    [[nodiscard]] bool simulatedSource() const;
    void setSimulatedIntent(bool move);

    Views m_views;
    db::DatabaseWorker* m_records;
    const engine::EegSourceRegistry* m_sources;
    SessionControllerOptions m_options;
    Step m_step = Step::Idle;

    db::Patient m_patient;
    db::Actor m_actor;
    ui::SessionSetup m_setup;
    std::unique_ptr<engine::model::ModelBundle> m_baseBundle;
    std::unique_ptr<engine::model::ModelBundle> m_activeBundle; ///< decodes; the scorer points here
    std::optional<db::CalibrationRecord> m_previousCalibration; ///< newest accepted before now
    std::unique_ptr<db::SessionRecorder> m_recorder;
    QDateTime m_startedUtc;
    QElapsedTimer m_clock; ///< session clock (monotonic)

    std::unique_ptr<QThread, ThreadStopper> m_engineThread;
    engine::SessionRunner* m_runner = nullptr;    ///< lives on m_engineThread
    std::optional<engine::CueSignal> m_cueSignal; ///< restarts the runner's decision policy
    engine::EegSource* m_source = nullptr;        ///< owned by m_runner
    std::vector<std::string> m_sourceLabels;
    double m_sourceRateHz = 0.0;
    std::unique_ptr<engine::ExoController> m_exo;
    std::optional<engine::exo::HandLimits> m_limits;
    std::optional<engine::exo::ActiveMode> m_active;
    std::optional<engine::exo::AssistAsNeededMode> m_assist;
    QTimer m_statusTimer; ///< finger angles → virtual hand

    // Calibration: the raw EEG of the cued trials, one event per cue.
    std::optional<engine::CueSchedule> m_calibrationSchedule;
    double m_calibrationStartSec = 0.0;
    int m_calibrationTrial = -1;
    std::vector<std::vector<float>> m_calibrationSamples; ///< per source channel
    std::vector<engine::Event> m_calibrationEvents;
    QTimer m_calibrationTimer;
    std::unique_ptr<QThread> m_fitThread;
    std::optional<engine::calibration::CalibrationResult> m_fitted;

    // Therapy.
    std::optional<engine::CueSchedule> m_schedule;
    double m_therapyStartSec = 0.0;
    double m_lastTherapyTickSec = -1.0; ///< session time of the last therapy tick; < 0: none yet
    double m_lastCalibrationTickSec = -1.0;
    int m_trial = -1;
    engine::TrialTracker m_tracker;
    QTimer m_therapyTimer;
    std::vector<std::future<Result<db::TrialRecord>>> m_pendingTrials;
    bool m_ended = false;
};

} // namespace neurohand::app
