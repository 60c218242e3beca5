// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/recording_sink.h>
#include <neurohand/db/records.h>
#include <neurohand/db/worker.h>
#include <neurohand/engine/eeg_source.h>
#include <neurohand/engine/exo/modes.h>
#include <neurohand/engine/session/therapy_session.h>
#include <neurohand/ui/session_types.h>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace neurohand::ui {
class CalibrationPage;
class ElectrodeCheckPage;
class HandSafetyBar;
class LiveSessionPage;
class PatientView;
class SessionSummaryPage;
} // namespace neurohand::ui

namespace neurohand::app {

/// Timing and storage of a session.
struct SessionControllerOptions {
    double getReadySec = 3.0;       ///< "get ready" before the first cue
    double cueSec = 4.0;            ///< therapy cue length
    double calibrationCueSec = 4.0; ///< calibration cue length
    /// A trial is scored on the decisions from this long after its cue (TrialTracker).
    double scoreDelaySec = 1.5;
    QString modelsDir;          ///< calibrated bundles go to <modelsDir>/<patient code>/<time>
    bool simulatedPaced = true; ///< false: simulated headset as fast as read (never in a session)
    std::uint64_t seed = 0;     ///< cue order; 0 = from the clock
    engine::exo::ActiveMode::Config active;
    engine::exo::AssistAsNeededMode::Config assist;
    double passiveGripPercent = 60.0; ///< passive assist closes the hand this far
    double passiveSpeedDps = 20.0;    ///< and this fast (clamped by the device's cap)
};

/// The GUI's presenter of one therapy session: starts an engine TherapySession on its own
/// thread, forwards the therapist's actions to it, and shows its events on the pages. It holds
/// no session logic: the hand, the headset, the cues, the trials and the records are the
/// TherapySession's. GUI thread.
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
        ui::HandSafetyBar* hand = nullptr;
        ui::PatientView* patient = nullptr; ///< the patient's cue view (optional)
    };

    SessionController(Views views, db::DatabaseWorker* records,
                      const engine::EegSourceRegistry* sources, SessionControllerOptions options,
                      QObject* parent = nullptr);
    ~SessionController() override;

    /// Starts a session. `accepted` are the patient's accepted calibrations, newest first: the
    /// first whose bundle loads is in force (without a new calibration the therapy decodes with
    /// it, and "roll back" returns to it).
    /// InvalidInput for an unknown source key (nothing starts then). The steps follow through
    /// stepChanged().
    [[nodiscard]] Result<void> begin(const db::Patient& patient, const db::Actor& actor,
                                     const ui::SessionSetup& setup,
                                     const std::vector<db::CalibrationRecord>& accepted = {});

    [[nodiscard]] Step step() const noexcept { return m_step; }
    [[nodiscard]] const std::vector<engine::TrialResult>& trialResults() const noexcept {
        return m_results;
    }
    /// Folder of the bundle the therapy decodes with (base or calibrated).
    [[nodiscard]] QString activeBundlePath() const { return m_activeBundle; }
    /// The hand as the session last reported it.
    [[nodiscard]] const engine::session::HandState& hand() const noexcept { return m_hand; }
    /// True while the hand may move under the session's control (from connect to the end).
    [[nodiscard]] bool armed() const noexcept { return m_armed; }
    /// The running session (its commands are thread-safe); null before begin().
    [[nodiscard]] engine::session::TherapySession* session() const noexcept;

public Q_SLOTS:
    /// STOP: e-stop the hand (from the session's thread, at once) and end as interrupted.
    void emergencyStop();
    /// Ends a running session (completed when all trials are done, else interrupted).
    void end(const QString& reason = {});
    /// The therapist confirmed that the hand is open and relaxed (power-on or clearing).
    void confirmHand();

Q_SIGNALS:
    void stepChanged(neurohand::app::SessionController::Step step);
    void sessionEnded(const neurohand::ui::SessionSummaryData& summary);
    /// A line for the shell's status area (errors included).
    void message(const QString& text);
    /// The hand became armed (STOP shown everywhere, navigation locked) or not.
    void armedChanged(bool armed);

private:
    void setStep(Step step);
    void setArmed(bool armed);
    void onPhase(engine::session::SessionPhase phase);
    void onHand(const engine::session::HandState& hand);
    void onNotice(const engine::session::SessionNotice& notice);
    void onCue(const engine::session::CueView& cue);
    void onTrial(const engine::TrialResult& result, int done, int total);
    void onDecision(const engine::WindowDecision& decision, double sessionSec);
    void
    onCalibrationFitted(const std::shared_ptr<const engine::calibration::CalibrationResult>& result,
                        bool previousAvailable);
    void onEnded(const engine::session::SessionOutcome& outcome);
    void showHandPrompt();
    void watchDisplay();
    [[nodiscard]] QString noticeText(const engine::session::SessionNotice& notice) const;

    Views m_views;
    db::DatabaseWorker* m_records;
    std::shared_ptr<db::DatabaseRecordingSink> m_sink; ///< the session's records, when stored
    const engine::EegSourceRegistry* m_sources;
    SessionControllerOptions m_options;
    Step m_step = Step::Idle;
    /// Stream time of the therapy's first decision (NaN before it): the header's clock.
    double m_therapyStartSec = std::numeric_limits<double>::quiet_NaN();
    /// What the header's clock showed last (the therapy's length); empty before the therapy.
    std::optional<double> m_therapySec;
    bool m_armed = false;
    bool m_ended = false;

    db::Patient m_patient;
    db::Actor m_actor;
    ui::SessionSetup m_setup;
    QString m_activeBundle;
    engine::session::HandState m_hand;
    /// Why the device refused the latest release, shown in the hand's prompt until the latch
    /// changes.
    QString m_clearRefusal;
    std::vector<std::string> m_sourceLabels;
    std::vector<engine::TrialResult> m_results;
    std::unique_ptr<engine::session::TherapySessionThread> m_thread;
    QTimer m_displayWatch; ///< each tick: the screen is alive (TherapySession::displayAlive)
    QElapsedTimer m_sinceHandShown;
};

} // namespace neurohand::app
