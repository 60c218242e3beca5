// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app_paths.h"
#include "hand_test.h"
#include "session_controller.h"
#include "station_selftest.h"

#include <neurohand/db/accounts.h>
#include <neurohand/db/records.h>
#include <neurohand/db/worker.h>
#include <neurohand/engine/eeg_source.h>

#include <QObject>
#include <QPointer>
#include <QThread>
#include <QTimer>
#include <QTranslator>

#include <memory>
#include <optional>

class QStackedWidget;
class QLabel;

namespace neurohand::ui {
class CalibrationPage;
class CueSounds;
class ElectrodeCheckPage;
class FirstRunPage;
class HandSafetyBar;
class LiveSessionPage;
class LoginPage;
class MainWindow;
class PatientView;
class PatientsPage;
class ClinicalPage;
class RecordsPage;
class ReportsPage;
class SessionSetupPage;
class SessionSummaryPage;
class SettingsPage;
class TherapyScreenProbe;
struct ScreenProbeResult;
} // namespace neurohand::ui

namespace neurohand::app {

/// How the GUI runs.
struct WorkstationOptions {
    AppPaths paths;
    bool demo = false;  ///< simulated devices preselected; records in DATA-DIR/demo.sqlite
    bool kiosk = false; ///< full screen; only an administrator may leave
    db::PasswordHashing hashing = db::PasswordHashing::interactive();
    SessionControllerOptions session;
    QString translationsDir = QStringLiteral(":/i18n"); ///< neurohand_<lang>.qm (built into the UI)
    QString guideFile;                                  ///< the therapist's guide (Markdown)
    /// The page shown after the login (none: Patients; in demo mode the demo patient's
    /// session setup). A page index of ui::MainWindow::Page.
    std::optional<int> startPage;
    /// With `demo` only: log in, start an active therapy session with the simulated headset and
    /// hand (no calibration), switch the simulated hand on and pass the electrode check by
    /// itself, so that the live therapy screen runs unattended (measurements, screenshots).
    bool demoTherapy = false;
    /// Shows the patient view over the touchscreen when a therapy starts (without a second
    /// display the patient watches the therapist's screen).
    bool patientViewOnTouchscreen = false;
};

/// The GUI's composition root: the shell window with every page, the records worker, the login,
/// the patient in work, the session flow (setup → electrode check → calibration → therapy →
/// summary, driven by a SessionController per session), the settings and the language.
class Workstation : public QObject {
    Q_OBJECT
public:
    explicit Workstation(WorkstationOptions options, QObject* parent = nullptr);
    ~Workstation() override;

    /// Opens the records (on the worker thread) and shows the login. Database error when the
    /// records cannot be opened: the login then shows the message.
    [[nodiscard]] Result<void> start();

    [[nodiscard]] ui::MainWindow& window() noexcept { return *m_window; }
    [[nodiscard]] db::DatabaseWorker* records() noexcept { return m_records.get(); }
    [[nodiscard]] SessionController* session() noexcept { return m_session.get(); }
    /// The patient's full-screen cue view (its own top-level window) and its sounds.
    [[nodiscard]] ui::PatientView* patientView() noexcept { return m_patientView.get(); }
    [[nodiscard]] ui::CueSounds* cueSounds() noexcept { return m_cueSounds; }
    [[nodiscard]] const std::optional<db::Patient>& patient() const noexcept { return m_patient; }

    /// Installs the translation for `code` ("en", "ar", "de") and the matching layout direction.
    void setLanguage(const QString& code);

Q_SIGNALS:
    /// A session's step changed (tests wait on it).
    void sessionStepChanged(neurohand::app::SessionController::Step step);
    void sessionEnded(const neurohand::ui::SessionSummaryData& summary);

private:
    void buildPages();
    void onLoggedIn(const db::Therapist& therapist);
    void logout();
    /// Re-reads the logged-in account (every navigation is an action): a deactivated account is
    /// logged out with a message; a changed role takes effect at once.
    void checkAccount();
    void choosePatient(const db::Patient& patient);
    void showSetup();
    /// Reads the patient's therapy plan and today's runs, and has the setup page propose the
    /// next run (its length as trials).
    void proposeNextRun();
    void verifyBundle(const QString& path);
    void refreshDevices();
    void startSession(const ui::SessionSetup& setup);
    /// A session of ours runs: from its connection to its summary.
    [[nodiscard]] bool sessionRunning() const;
    /// Locks the setup page while sessionRunning(), unlocks it otherwise; called wherever
    /// m_session or its step changes.
    void updateSetupLock();
    void onSessionStep(SessionController::Step step);
    /// Marks interrupted the running sessions whose lease is stale (markInterrupted()).
    void recoverInterruptedSessions(const QString& actorName);
    void prepareDemo();
    void testHand(const QString& port);
    void finishFirstRun(const QString& sourceKey, const QString& exoPort);
    /// WorkstationOptions::demoTherapy: starts the unattended demo session.
    void startDemoTherapy();
    /// Settings > Self-test: the therapy screen measured on this thread first, then the
    /// engine, records and hand measurements on a thread of their own.
    void runSelfTest();
    void onScreenProbed(const ui::ScreenProbeResult& screen);
    void showSelfTest(const SelfTestReport& report);

    WorkstationOptions m_options;
    engine::EegSourceRegistry m_sources;
    std::unique_ptr<db::DatabaseWorker> m_records;
    std::unique_ptr<ui::MainWindow> m_window;
    std::unique_ptr<SessionController> m_session;
    QTimer* m_recoveryTimer = nullptr; ///< recovers stale sessions while none of ours runs
    QTranslator m_translator;
    QTranslator m_qtTranslator;

    QStackedWidget* m_entry = nullptr; ///< login or first-run station set-up
    ui::LoginPage* m_login = nullptr;
    ui::FirstRunPage* m_firstRun = nullptr;
    std::optional<db::Therapist> m_firstRunAdmin; ///< set between first-run account and set-up
    std::unique_ptr<HandTest> m_handTest;
    ui::PatientsPage* m_patients = nullptr;
    ui::RecordsPage* m_recordsPage = nullptr;
    ui::ClinicalPage* m_clinical = nullptr;
    ui::ReportsPage* m_reports = nullptr;
    ui::SettingsPage* m_settings = nullptr;
    QStackedWidget* m_flow = nullptr;
    QLabel* m_noPatient = nullptr;
    ui::SessionSetupPage* m_setup = nullptr;
    ui::ElectrodeCheckPage* m_electrodes = nullptr;
    ui::CalibrationPage* m_calibration = nullptr;
    ui::LiveSessionPage* m_live = nullptr;
    ui::HandSafetyBar* m_handBar = nullptr;
    ui::SessionSummaryPage* m_summary = nullptr;
    std::unique_ptr<ui::PatientView> m_patientView;
    ui::CueSounds* m_cueSounds = nullptr;

    std::optional<db::Actor> m_actor;
    std::optional<db::Patient> m_patient;
    QTimer* m_demoDriver = nullptr; ///< demoTherapy: switches the simulated hand on
    QString m_databaseLocation;     ///< the records this run opened
    std::unique_ptr<ui::TherapyScreenProbe> m_screenProbe;
    std::unique_ptr<QThread> m_selfTestThread; ///< joined before the workstation goes
};

} // namespace neurohand::app
