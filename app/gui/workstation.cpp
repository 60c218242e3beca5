// SPDX-License-Identifier: GPL-3.0-or-later
#include "workstation.h"

#include "device_discovery.h"
#include "source_registry.h"

#include <neurohand/db/accounts.h>
#include <neurohand/db/clinical.h>
#include <neurohand/db/repositories.h>
#include <neurohand/engine/exo/firmware_core.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/session/therapy_session.h>
#include <neurohand/ui/calibration_page.h>
#include <neurohand/ui/clinical_page.h>
#include <neurohand/ui/cue_sounds.h>
#include <neurohand/ui/electrode_check_page.h>
#include <neurohand/ui/first_run_page.h>
#include <neurohand/ui/hand_safety_bar.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/login_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/patient_view.h>
#include <neurohand/ui/patients_page.h>
#include <neurohand/ui/records_page.h>
#include <neurohand/ui/reports_page.h>
#include <neurohand/ui/session_setup_page.h>
#include <neurohand/ui/session_summary_page.h>
#include <neurohand/ui/settings_page.h>
#include <neurohand/ui/therapy_screen_probe.h>

#include <QApplication>
#include <QCoreApplication>
#include <QDate>
#include <QDir>
#include <QJsonObject>
#include <QLabel>
#include <QLibraryInfo>
#include <QLocale>
#include <QLoggingCategory>
#include <QRandomGenerator>
#include <QSettings>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

Q_LOGGING_CATEGORY(lcWorkstation, "neurohand.workstation")

namespace neurohand::app {

namespace {

enum FlowIndex { kNoPatient = 0, kSetup, kElectrodes, kCalibration, kLive, kSummary };

constexpr const char* kDemoUser = "demo";
constexpr const char* kDemoPatient = "DEMO-001";

QString bundleSummary(const engine::model::ModelBundle& bundle) {
    const auto& info = bundle.info();
    QStringList files;
    for (const auto& f : info.trainingFiles) {
        files << QString::fromStdString(std::filesystem::path(f.path).filename().string());
    }
    // The date and the count in the language's own form and digits (a bare "2026-12-17" in
    // Arabic); a creation time that does not parse is shown as written.
    const QString created = QString::fromStdString(info.createdUtc);
    const QDate date = QDate::fromString(created.left(10), Qt::ISODate);
    return Workstation::tr("%1 on %2 channels, trained %3 on %4")
        .arg(QString::fromStdString(info.classifierKind))
        .arg(QLocale().toString(info.channels))
        .arg(date.isValid() ? QLocale().toString(date, QLocale::ShortFormat) : created.left(10))
        .arg(files.join(QStringLiteral(", ")));
}

} // namespace

Workstation::Workstation(WorkstationOptions options, QObject* parent)
    : QObject(parent)
    , m_options(std::move(options))
    , m_sources(makeSourceRegistry()) {
    if (m_options.session.modelsDir.isEmpty()) {
        m_options.session.modelsDir =
            QDir(m_options.paths.dataDir).filePath(QStringLiteral("models"));
    }
    m_window = std::make_unique<ui::MainWindow>();
    m_window->setHelpFile(m_options.guideFile);
    buildPages();
    if (m_options.kiosk) {
        m_window->setKiosk(true);
    }
    setLanguage(QSettings().value(QStringLiteral("ui/language"), QStringLiteral("en")).toString());
}

Workstation::~Workstation() {
    m_session.reset(); // relaxes the hand and stops the engine thread before the pages go
    if (m_selfTestThread) {
        m_selfTestThread->wait();
    }
}

void Workstation::buildPages() {
    // Before the shell: the login, and on the very first start the station set-up.
    m_entry = new QStackedWidget;
    m_entry->setObjectName(QStringLiteral("entry"));
    m_login = new ui::LoginPage;
    m_login->setPasswordHashing(m_options.hashing);
    m_firstRun = new ui::FirstRunPage;
    m_entry->addWidget(m_login);
    m_entry->addWidget(m_firstRun);
    m_window->setLoginContent(m_entry);
    connect(m_login, &ui::LoginPage::firstAdministratorCreated, this,
            [this](const db::Therapist& admin) { m_firstRunAdmin = admin; });
    connect(m_login, &ui::LoginPage::loggedIn, this, [this](const db::Therapist& therapist) {
        if (m_firstRunAdmin && m_firstRunAdmin->id == therapist.id) {
            m_firstRun->setAdministrator(therapist);
            m_entry->setCurrentWidget(m_firstRun);
            return;
        }
        onLoggedIn(therapist);
    });
    connect(m_firstRun, &ui::FirstRunPage::refreshDevicesRequested, this,
            &Workstation::refreshDevices);
    connect(m_firstRun, &ui::FirstRunPage::testHandRequested, this, &Workstation::testHand);
    connect(m_firstRun, &ui::FirstRunPage::finished, this, &Workstation::finishFirstRun);
    connect(m_window.get(), &ui::MainWindow::logoutRequested, this, &Workstation::logout);

    m_patients = new ui::PatientsPage;
    m_window->setPageContent(ui::MainWindow::Page::Patients, m_patients);
    connect(m_patients, &ui::PatientsPage::patientSelected, this, &Workstation::choosePatient);
    connect(m_patients, &ui::PatientsPage::patientSaved, this, &Workstation::choosePatient);
    connect(m_patients, &ui::PatientsPage::sessionRequested, this, [this](const db::Patient& p) {
        choosePatient(p);
        showSetup();
        m_window->showPage(ui::MainWindow::Page::Session);
    });

    // The Session page is a flow of its own.
    m_flow = new QStackedWidget;
    m_noPatient = new QLabel;
    m_noPatient->setObjectName(QStringLiteral("noPatientHint"));
    m_noPatient->setAlignment(Qt::AlignCenter);
    m_noPatient->setWordWrap(true);
    m_noPatient->setText(tr("Choose a patient on the Patients page first."));
    m_setup = new ui::SessionSetupPage;
    m_electrodes = new ui::ElectrodeCheckPage;
    m_calibration = new ui::CalibrationPage;
    m_live = new ui::LiveSessionPage;
    m_summary = new ui::SessionSummaryPage;
    m_flow->addWidget(m_noPatient);
    m_flow->addWidget(m_setup);
    m_flow->addWidget(m_electrodes);
    m_flow->addWidget(m_calibration);
    m_flow->addWidget(m_live);
    m_flow->addWidget(m_summary);
    // The hand's safety bar (power-on and release prompts, faults) lies over the top of every
    // step, so that it never makes a page taller than the 1024x600 touchscreen.
    auto* sessionArea = new QWidget;
    sessionArea->setObjectName(QStringLiteral("sessionArea"));
    auto* sessionLayout = new QVBoxLayout(sessionArea);
    sessionLayout->setContentsMargins(0, 0, 0, 0);
    sessionLayout->addWidget(m_flow, 1);
    m_handBar = new ui::HandSafetyBar(QStringLiteral("handSafety"), sessionArea);
    m_handBar->setOverlayOf(sessionArea);
    m_handBar->keepClearOf(m_live->header());
    m_handBar->keepClearOf(m_setup->patientLine());
    m_handBar->keepClearOf(m_setup->exoRow());
    m_window->setPageContent(ui::MainWindow::Page::Session, sessionArea);
    connect(m_window.get(), &ui::MainWindow::stopRequested, this, [this] {
        if (m_session) {
            m_session->emergencyStop();
        }
    });
    // The patient's own full-screen view, on a second display or over this one on request.
    m_patientView = std::make_unique<ui::PatientView>();
    connect(m_live, &ui::LiveSessionPage::patientViewRequested, this,
            [this] { m_patientView->showOnTouchscreen(m_window->screen()); });
    connect(m_setup, &ui::SessionSetupPage::setupConfirmed, this, &Workstation::startSession);
    connect(m_setup, &ui::SessionSetupPage::bundleChosen, this, &Workstation::verifyBundle);
    connect(m_setup, &ui::SessionSetupPage::refreshDevicesRequested, this,
            &Workstation::refreshDevices);
    connect(m_setup, &ui::SessionSetupPage::backRequested, this,
            [this] { m_window->showPage(ui::MainWindow::Page::Patients); });
    connect(m_summary, &ui::SessionSummaryPage::newSessionRequested, this, &Workstation::showSetup);
    connect(m_summary, &ui::SessionSummaryPage::recordsRequested, this, [this] {
        if (const auto shown = m_summary->sessionId()) {
            // The session just ended is the one shown once the list is read again (the page
            // kept the session chosen before: an outside audit).
            connect(
                m_recordsPage, &ui::RecordsPage::sessionsLoaded, this,
                [this, id = *shown] { m_recordsPage->selectSession(id); },
                Qt::SingleShotConnection);
        }
        m_recordsPage->reload();
        m_window->showPage(ui::MainWindow::Page::Records);
    });

    m_recordsPage = new ui::RecordsPage;
    m_window->setPageContent(ui::MainWindow::Page::Records, m_recordsPage);
    m_clinical = new ui::ClinicalPage;
    m_window->setPageContent(ui::MainWindow::Page::Clinical, m_clinical);
    connect(m_clinical, &ui::ClinicalPage::recordChanged, this, &Workstation::proposeNextRun);
    m_reports = new ui::ReportsPage;
    m_reports->setExportFolder(QDir(m_options.paths.dataDir).filePath(QStringLiteral("reports")));
    m_window->setPageContent(ui::MainWindow::Page::Reports, m_reports);
    m_settings = new ui::SettingsPage;
    m_window->setPageContent(ui::MainWindow::Page::Settings, m_settings);
    connect(m_settings, &ui::SettingsPage::languageChanged, this, &Workstation::setLanguage);
    connect(m_settings, &ui::SettingsPage::selfTestRequested, this, &Workstation::runSelfTest);
    connect(m_settings, &ui::SettingsPage::refreshDevicesRequested, this,
            &Workstation::refreshDevices);
    connect(m_settings, &ui::SettingsPage::bundleChosen, this, &Workstation::verifyBundle);
    // Cue sounds: synthesised into the data folder, silent without an audio output.
    m_cueSounds = new ui::CueSounds(this);
    if (!m_options.paths.dataDir.isEmpty()) {
        if (auto prepared = m_cueSounds->prepare(
                QDir(m_options.paths.dataDir).filePath(QStringLiteral("sounds")));
            !prepared) {
            qCWarning(lcWorkstation) << "cue sounds:" << prepared.error().message().c_str();
        }
    }
    const ui::SoundSettings sound = ui::SettingsPage::storedSound();
    m_cueSounds->setVolume(sound.volumePercent, sound.muted);
    m_cueSounds->setSpokenCues(sound.spoken);
    m_patientView->setCueSounds(m_cueSounds);
    connect(m_settings, &ui::SettingsPage::soundChanged, m_cueSounds,
            [this](const ui::SoundSettings& s) {
                m_cueSounds->setVolume(s.volumePercent, s.muted);
                m_cueSounds->setSpokenCues(s.spoken);
            });
    connect(m_settings, &ui::SettingsPage::soundTestRequested, m_cueSounds,
            [this] { m_cueSounds->play(ui::CueSounds::Sound::MoveCue); });
    // Where the records are kept: an administrator only, checked in the records now (not the
    // role cached at login), and audited there (old and new location, no password) before
    // the page stores it.
    m_settings->setDatabaseLocationApprover(
        [this](const QString& from, const QString& to, std::function<void(Result<void>)> reply) {
            if (!m_records || !m_actor) {
                reply(std::unexpected(
                    Error{ErrorCode::Safety, "change the database location: nobody is logged in"}));
                return;
            }
            m_records->submit<void>(
                [actor = *m_actor, from, to](const db::Connection& c) {
                    return db::AuditLogRepository(c).recordDatabaseLocationChange(actor, from, to);
                },
                this, std::move(reply));
        });

    connect(m_window.get(), &ui::MainWindow::pageChanged, this, [this](ui::MainWindow::Page page) {
        checkAccount();
        if (!m_patient) {
            return;
        }
        if (page == ui::MainWindow::Page::Records) {
            m_recordsPage->reload();
        } else if (page == ui::MainWindow::Page::Reports) {
            m_reports->reload();
        } else if (page == ui::MainWindow::Page::Clinical) {
            m_clinical->reload();
        }
    });
    m_flow->setCurrentIndex(kNoPatient); // the device lists are filled by setLanguage()
}

Result<void> Workstation::start() {
    QString location = m_options.paths.database;
    if (m_options.demo &&
        location == QDir(m_options.paths.dataDir).filePath(QStringLiteral("neurohand.sqlite"))) {
        // Demo and training mode never touch the clinic's records.
        location = QDir(m_options.paths.dataDir).filePath(QStringLiteral("demo.sqlite"));
    }
    m_databaseLocation = location;
    // What the settings show as the records in use (a demo station's settings named the
    // clinic's file while the demo's was open: an outside audit).
    QCoreApplication::instance()->setProperty("neurohandDatabase", location);
    m_settings->load();
    auto worker = db::DatabaseWorker::start(location);
    if (!worker) {
        qCWarning(lcWorkstation) << "records unavailable:" << worker.error().message().c_str();
        m_login->setDatabase(nullptr);
        return std::unexpected(worker.error());
    }
    m_records = std::move(*worker);
    // Sessions this station left running (power cut, crash) are marked interrupted first, and
    // again while this program runs no session: a crashed program that was restarted at once
    // (the kiosk unit restarts it in 3 s) found its killed session's lease still live.
    recoverInterruptedSessions(QStringLiteral("startup"));
    if (!m_recoveryTimer) {
        m_recoveryTimer = new QTimer(this);
        m_recoveryTimer->setInterval(std::chrono::seconds(db::kLeaseStaleAfter) +
                                     std::chrono::seconds(1));
        connect(m_recoveryTimer, &QTimer::timeout, this, [this] {
            if (!sessionRunning()) {
                recoverInterruptedSessions(QStringLiteral("recovery"));
            }
        });
        m_recoveryTimer->start();
    }
    m_login->setDatabase(m_records.get());
    m_patients->setDatabase(m_records.get());
    m_recordsPage->setDatabase(m_records.get());
    m_reports->setDatabase(m_records.get());
    m_clinical->setDatabase(m_records.get());
    m_summary->setDatabase(m_records.get());
    verifyBundle(ui::SessionSetupPage::rememberedBundlePath().isEmpty()
                     ? defaultBundlePath()
                     : ui::SessionSetupPage::rememberedBundlePath());
    if (m_options.demo) {
        prepareDemo();
    } else {
        m_login->refresh();
    }
    return {};
}

void Workstation::prepareDemo() {
    // A demo therapist and patient in the demo records, logged in without a password: the
    // whole workflow with the simulated headset and hand, for demonstrations and training.
    // Their names in the station's language; records made in another language are renamed, so
    // that a German station's demo does not show "Demo patient (simulated)".
    const QString therapistName = tr("Demo therapist");
    const QString patientName = tr("Demo patient (simulated)");
    const QString patientNotes = tr("Simulated patient of the demo and training mode.");
    m_records->submit<db::Therapist>(
        [therapistName, patientName,
         patientNotes](const db::Connection& c) -> Result<db::Therapist> {
            db::AccountService accounts(c, db::AccountPolicy{});
            auto existing = accounts.find(QLatin1String(kDemoUser));
            if (!existing) {
                return std::unexpected(existing.error());
            }
            db::Therapist therapist;
            if (*existing) {
                therapist = **existing;
                if (therapist.displayName != therapistName) {
                    auto renamed = accounts.setDisplayName(db::Actor::fromTherapist(therapist),
                                                           therapist.id, therapistName);
                    if (!renamed) {
                        return std::unexpected(renamed.error());
                    }
                    therapist = *renamed;
                }
            } else {
                auto needsFirst = accounts.needsFirstAdministrator();
                if (!needsFirst) {
                    return std::unexpected(needsFirst.error());
                }
                // A random password nobody knows: the demo account is only logged in here.
                QByteArray secret;
                for (int i = 0; i < 4; ++i) {
                    secret += QByteArray::number(QRandomGenerator::system()->generate64(), 36);
                }
                const auto hashing = db::PasswordHashing::minimal();
                db::AccountPolicy policy;
                policy.hashing = hashing;
                db::AccountService quick(c, policy);
                auto created =
                    *needsFirst
                        ? quick.createFirstAdministrator(QLatin1String(kDemoUser), therapistName,
                                                         QString::fromLatin1(secret))
                        : Result<db::Therapist>(std::unexpected(
                              Error{ErrorCode::Safety, "demo records have other accounts"}));
                if (!created) {
                    return std::unexpected(created.error());
                }
                therapist = *created;
            }
            db::PatientRepository patients(c);
            auto patient = patients.findByCode(QLatin1String(kDemoPatient));
            if (!patient) {
                return std::unexpected(patient.error());
            }
            const db::Actor actor = db::Actor::fromTherapist(therapist);
            if (!*patient) {
                db::PatientInput input;
                input.code = QLatin1String(kDemoPatient);
                input.name = patientName;
                input.birthYear = 1960;
                input.affectedHand = db::AffectedHand::Right;
                input.notes = patientNotes;
                // Without the demo patient the demo is not what it says: the login stays.
                if (auto made = patients.create(actor, input); !made) {
                    return std::unexpected(made.error());
                }
            } else if ((*patient)->fields.name != patientName) {
                db::PatientInput input = (*patient)->fields;
                input.name = patientName;
                input.notes = patientNotes;
                if (auto renamed = patients.update(actor, (*patient)->id, input); !renamed) {
                    return std::unexpected(renamed.error());
                }
            }
            return therapist;
        },
        this,
        [this](Result<db::Therapist> therapist) {
            if (!therapist) {
                qCWarning(lcWorkstation) << "demo:" << therapist.error().message().c_str();
                m_login->refresh();
                return;
            }
            onLoggedIn(*therapist);
        });
}

void Workstation::setLanguage(const QString& code) {
    QCoreApplication::removeTranslator(&m_translator);
    QCoreApplication::removeTranslator(&m_qtTranslator);
    const QString language = code.isEmpty() ? QStringLiteral("en") : code;
    // English has a catalogue too: it holds the plural forms ("1 session", "2 sessions").
    if (m_translator.load(QStringLiteral("neurohand_%1").arg(language),
                          m_options.translationsDir)) {
        QCoreApplication::installTranslator(&m_translator);
    } else {
        qCWarning(lcWorkstation) << "no translation for" << language << "in"
                                 << m_options.translationsDir;
    }
    if (language != QLatin1String("en") &&
        m_qtTranslator.load(QStringLiteral("qtbase_%1").arg(language),
                            QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(&m_qtTranslator);
    }
    QGuiApplication::setLayoutDirection(code == QLatin1String("ar") ? Qt::RightToLeft
                                                                    : Qt::LeftToRight);
    // Dates and numbers follow the language too.
    QLocale::setDefault(code == QLatin1String("ar") ? QLocale(QLocale::Arabic, QLocale::Egypt)
                        : code == QLatin1String("de")
                            ? QLocale(QLocale::German, QLocale::Germany)
                            : QLocale(QLocale::English, QLocale::UnitedKingdom));
    // Widgets keep the locale they were made with: date fields and spin boxes showed English
    // months and Latin digits in German and Arabic until they are told.
    m_window->setLocale(QLocale());
    m_patientView->setLocale(QLocale());
    m_noPatient->setText(tr("Choose a patient on the Patients page first."));
    // The device lists hold translated names ("Simulated EPOC+ (demo)"): they were made
    // before the catalogue was loaded at start, and must follow a change of language.
    refreshDevices();
}

void Workstation::testHand(const QString& port) {
    m_handTest = std::make_unique<HandTest>(port, HandTest::Options{});
    // The motors are switched on only after the therapist said the hand is open and relaxed.
    connect(m_handTest.get(), &HandTest::handOpenConfirmationNeeded, m_firstRun,
            &ui::FirstRunPage::askHandOpen);
    connect(m_firstRun, &ui::FirstRunPage::handOpenConfirmed, m_handTest.get(),
            &HandTest::confirmHandOpen, Qt::UniqueConnection);
    connect(m_firstRun, &ui::FirstRunPage::stopHandTestRequested, m_handTest.get(),
            &HandTest::emergencyStop, Qt::UniqueConnection);
    connect(m_handTest.get(), &HandTest::finished, this,
            [this, port](bool ok, const QString& text) {
                m_firstRun->setTestResult(ok, text);
                if (m_records && m_firstRunAdmin) {
                    const db::Actor actor = db::Actor::fromTherapist(*m_firstRunAdmin);
                    m_records->submit<void>(
                        [actor, port, ok, text](const db::Connection& c) {
                            return db::AuditLogRepository(c).record(
                                actor, QStringLiteral("hand-test"), QStringLiteral("station"),
                                QJsonObject{{QStringLiteral("port"), port},
                                            {QStringLiteral("ok"), ok},
                                            {QStringLiteral("result"), text}});
                        },
                        this, [](Result<void>) {});
                }
                QTimer::singleShot(0, this, [this] { m_handTest.reset(); });
            });
    m_handTest->start();
}

void Workstation::finishFirstRun(const QString& sourceKey, const QString& exoPort) {
    QSettings settings;
    settings.setValue(QStringLiteral("session/source"), sourceKey);
    settings.setValue(QStringLiteral("session/exoPort"), exoPort);
    qCInfo(lcWorkstation) << "station set up: headset" << sourceKey << "exoskeleton" << exoPort;
    if (!m_firstRunAdmin) {
        return;
    }
    const db::Therapist admin = *m_firstRunAdmin;
    m_records->submit<void>(
        [actor = db::Actor::fromTherapist(admin), sourceKey, exoPort,
         data = m_options.paths.dataDir,
         database = m_options.paths.database](const db::Connection& c) {
            return db::AuditLogRepository(c).record(
                actor, QStringLiteral("station-setup"), QStringLiteral("station"),
                QJsonObject{{QStringLiteral("headset"), sourceKey},
                            {QStringLiteral("exoskeleton"), exoPort},
                            {QStringLiteral("data_dir"), data},
                            {QStringLiteral("database"), database}});
        },
        this,
        [](Result<void> done) {
            if (!done) {
                qCWarning(lcWorkstation)
                    << "station set-up not recorded:" << done.error().message().c_str();
            }
        });
    m_firstRunAdmin.reset();
    m_entry->setCurrentWidget(m_login);
    refreshDevices(); // the setup page preselects what was chosen
    onLoggedIn(admin);
}

void Workstation::onLoggedIn(const db::Therapist& therapist) {
    m_actor = db::Actor::fromTherapist(therapist);
    qCInfo(lcWorkstation) << "logged in:" << therapist.username;
    m_window->setSignedIn(therapist.displayName);
    m_window->setExitAllowed(therapist.role == db::Role::Administrator);
    m_patients->setActor(*m_actor);
    m_clinical->setActor(*m_actor);
    m_summary->setActor(*m_actor);
    m_patients->reload();
    m_window->showPage(m_options.startPage ? static_cast<ui::MainWindow::Page>(*m_options.startPage)
                                           : ui::MainWindow::Page::Patients);
    if (m_options.demo) {
        m_records->submit<std::optional<db::Patient>>(
            [](const db::Connection& c) {
                return db::PatientRepository(c).findByCode(QLatin1String(kDemoPatient));
            },
            this,
            [this](Result<std::optional<db::Patient>> patient) {
                if (patient && *patient) {
                    choosePatient(**patient);
                    showSetup();
                    if (!m_options.startPage || m_options.demoTherapy) {
                        m_window->showPage(ui::MainWindow::Page::Session);
                    }
                    if (m_options.demoTherapy) {
                        startDemoTherapy();
                    }
                }
            });
    }
}

bool Workstation::sessionRunning() const {
    return m_session && m_session->step() != SessionController::Step::Idle &&
           m_session->step() != SessionController::Step::Summary;
}

void Workstation::updateSetupLock() {
    // The session runs with the setup as it was confirmed: from its connection (the hand's
    // switch-on prompt lies over this page) to its summary nothing on it can be changed.
    m_setup->setEnabled(!sessionRunning());
}

void Workstation::logout() {
    if (m_session && m_session->step() != SessionController::Step::Summary) {
        m_session->end(tr("the therapist logged out"));
    }
    m_session.reset();
    updateSetupLock();
    m_patientView->setSessionActive(false);
    qCInfo(lcWorkstation) << "logged out:" << (m_actor ? m_actor->name : QString());
    m_actor.reset();
    m_patient.reset();
    m_clinical->setPatient(std::nullopt);
    m_flow->setCurrentIndex(kNoPatient);
    m_window->setSignedOut();
    m_login->refresh();
}

void Workstation::checkAccount() {
    if (!m_actor || !m_actor->therapistId || !m_records) {
        return;
    }
    const db::RowId id = *m_actor->therapistId;
    m_records->submit<std::optional<db::Therapist>>(
        [id](const db::Connection& c) { return db::AccountService(c).findById(id); }, this,
        [this, id](Result<std::optional<db::Therapist>> account) {
            if (!account || !m_actor || m_actor->therapistId != id) {
                return; // unreadable now: the next write checks the account itself
            }
            if (!*account || !(*account)->active) {
                if (m_session && m_session->armed()) {
                    return; // never while the hand is armed: the session ends first
                }
                qCWarning(lcWorkstation) << "account deactivated, logged out:" << m_actor->name;
                logout();
                m_login->showNotice(tr("Your account was deactivated by an administrator, so "
                                       "you have been logged out."));
                return;
            }
            if ((*account)->role != m_actor->role) {
                qCInfo(lcWorkstation) << "role of" << m_actor->name << "changed";
                m_actor->role = (*account)->role;
                m_window->setExitAllowed(m_actor->isAdministrator());
                m_patients->setActor(*m_actor);
                m_clinical->setActor(*m_actor);
                m_summary->setActor(*m_actor);
            }
        });
}

void Workstation::choosePatient(const db::Patient& patient) {
    m_patient = patient;
    m_recordsPage->setPatient(patient);
    m_reports->setPatient(patient);
    m_clinical->setPatient(patient);
    m_setup->setPatient(patient);
    proposeNextRun();
    if (m_flow->currentIndex() == kNoPatient) {
        m_flow->setCurrentIndex(kSetup);
    }
}

void Workstation::showSetup() {
    if (sessionRunning()) {
        return; // a session runs: it must be ended first
    }
    if (m_session) {
        // After a session the next one asks how the patient feels again (the last answers
        // were pre-filled: an outside audit).
        m_setup->clearRatings();
    }
    m_session.reset();
    updateSetupLock();
    m_flow->setCurrentIndex(m_patient ? kSetup : kNoPatient);
    proposeNextRun();
}

void Workstation::proposeNextRun() {
    if (!m_records || !m_patient) {
        return;
    }
    const db::RowId patientId = m_patient->id;
    using Proposal = std::optional<ui::SessionSetupPage::PlanProposal>;
    const double cueSec = m_options.session.cueSec > 0.0 ? m_options.session.cueSec : 4.0;
    // Assist as needed lengthens its move cues by the hand's close (engine::session's rule).
    // The hand's limits are known only once it is connected: the plan counts with the
    // firmware's defaults (the simulated hand's, and a board's until its range is set).
    const auto defaults =
        engine::exo::HandLimits::fromDeviceInfo(engine::exo::infoOf(engine::exo::FirmwareConfig{}));
    const double assistCueSec =
        (engine::session::assistMoveCueSec(defaults, m_options.session.assist, cueSec) + cueSec) /
        2.0; // move and rest cues alternate in number
    m_records->submit<Proposal>(
        [patientId, cueSec, assistCueSec](const db::Connection& c) -> Result<Proposal> {
            const QDate today = QDate::currentDate();
            auto plan = db::ClinicalRepository(c).planOn(patientId, today);
            if (!plan) {
                return std::unexpected(plan.error());
            }
            if (!*plan) {
                return Proposal();
            }
            auto sessions = db::SessionRepository(c).sessionsOf(patientId);
            if (!sessions) {
                return std::unexpected(sessions.error());
            }
            const int runsToday = static_cast<int>(
                std::count_if(sessions->begin(), sessions->end(), [&today](const db::Session& s) {
                    return s.start.mode != db::SessionMode::Calibration &&
                           s.start.startedAt.toLocalTime().date() == today;
                }));
            ui::SessionSetupPage::PlanProposal p;
            p.runToday = runsToday + 1;
            p.runsPerSession = (*plan)->runsPerSession;
            p.minutesPerRun = (*plan)->minutesPerRun;
            // Therapy cues follow each other without a break.
            p.trials = static_cast<int>(std::lround(p.minutesPerRun * 60.0 / cueSec));
            p.assistTrials = static_cast<int>(std::lround(p.minutesPerRun * 60.0 / assistCueSec));
            return Proposal(p);
        },
        this,
        [this, patientId](Result<Proposal> proposal) {
            if (!m_patient || m_patient->id != patientId) {
                return;
            }
            if (!proposal) {
                qCWarning(lcWorkstation)
                    << "therapy plan unreadable:" << proposal.error().message().c_str();
                return;
            }
            m_setup->setPlanProposal(*proposal);
        });
}

void Workstation::verifyBundle(const QString& path) {
    auto bundle = engine::model::ModelBundle::load(path.toStdString());
    if (!bundle) {
        m_setup->setBundleError(QString::fromStdString(bundle.error().message()));
        m_settings->setBundleInfo(QString::fromStdString(bundle.error().message()));
        return;
    }
    const QString summary = bundleSummary(*bundle);
    m_setup->setBundle(path, summary);
    m_settings->setBundlePath(path);
    m_settings->setBundleInfo(summary);
}

void Workstation::refreshDevices() {
    const auto headsets = detectHeadsets();
    const auto ports = detectSerialPorts();
    m_firstRun->setSources(headsets);
    m_firstRun->setExoPorts(ports);
    m_setup->setSources(headsets);
    m_setup->setExoPorts(ports);
    m_settings->setDetectedHeadsets(headsets);
    m_settings->setSerialPorts(ports);
}

void Workstation::startSession(const ui::SessionSetup& setup) {
    if (!m_patient || !m_actor || !m_records) {
        return;
    }
    checkAccount(); // answered before the session's own records are read (one worker, in order)
    if (sessionRunning()) {
        return;
    }
    const db::Patient patient = *m_patient;
    // The patient's calibration in force is read on the worker, then the session begins.
    m_records->submit<std::vector<db::CalibrationRecord>>(
        [id = patient.id](const db::Connection& c) {
            return db::SessionRepository(c).acceptedCalibrationsOf(id);
        },
        this,
        [this, patient, setup](Result<std::vector<db::CalibrationRecord>> accepted) {
            if (!m_actor) {
                return; // logged out meanwhile (a deactivated account)
            }
            std::vector<db::CalibrationRecord> inForce;
            if (accepted) {
                inForce = std::move(*accepted);
            }
            m_session.reset();
            SessionController::Views views{m_electrodes, m_calibration, m_live,
                                           m_summary,    m_handBar,     m_patientView.get()};
            m_session = std::make_unique<SessionController>(views, m_records.get(), &m_sources,
                                                            m_options.session);
            connect(m_session.get(), &SessionController::stepChanged, this,
                    &Workstation::onSessionStep);
            connect(m_session.get(), &SessionController::sessionEnded, this,
                    &Workstation::sessionEnded);
            connect(m_session.get(), &SessionController::message, this,
                    [](const QString& text) { qCInfo(lcWorkstation) << text; });
            connect(m_session.get(), &SessionController::armedChanged, m_window.get(),
                    &ui::MainWindow::setSessionArmed);
            // begin() steps to Connecting, which locks the setup page (onSessionStep).
            if (auto begun = m_session->begin(patient, *m_actor, setup, inForce); !begun) {
                m_setup->setBundleError(QString::fromStdString(begun.error().message()));
                m_session.reset();
                updateSetupLock();
            }
        });
}

void Workstation::startDemoTherapy() {
    ui::SessionSetup setup = m_setup->currentSetup();
    setup.sourceKey = QStringLiteral("simulated");
    setup.exoPort = QStringLiteral("simulated");
    setup.mode = ui::TherapyMode::Active;
    setup.calibrate = false;
    setup.trials = 100;
    qCInfo(lcWorkstation) << "demo therapy: starting an unattended session with"
                          << setup.bundlePath;
    if (m_demoDriver == nullptr) {
        // The simulated hand asks to be switched on like a real one; here nobody can answer.
        m_demoDriver = new QTimer(this);
        m_demoDriver->setInterval(200);
        connect(m_demoDriver, &QTimer::timeout, this, [this] {
            if (m_session && m_session->step() == SessionController::Step::Connecting &&
                m_session->hand().readiness == engine::session::HandReadiness::Unpowered) {
                m_session->confirmHand();
                m_demoDriver->stop();
            }
        });
    }
    m_demoDriver->start();
    startSession(setup);
}

namespace {

constexpr double kSelfTestScreenSec = 6.0;

ui::SelfTestLine toLine(const SelfTestItem& item) {
    ui::SelfTestLine line;
    if (item.key == QLatin1String("preprocessing")) {
        line.kind = ui::SelfTestLine::Kind::Preprocessing;
    } else if (item.key == QLatin1String("decision")) {
        line.kind = ui::SelfTestLine::Kind::Decision;
    } else if (item.key == QLatin1String("database-write")) {
        line.kind = ui::SelfTestLine::Kind::DatabaseWrite;
    } else if (item.key == QLatin1String("hand-round-trip")) {
        line.kind = ui::SelfTestLine::Kind::HandRoundTrip;
    } else if (item.key == QLatin1String("link-timer")) {
        line.kind = ui::SelfTestLine::Kind::LinkTimer;
    } else {
        line.kind = ui::SelfTestLine::Kind::Screen;
    }
    switch (item.status) {
    case SelfTestItem::Status::Pass:
        line.status = ui::SelfTestLine::Status::Pass;
        break;
    case SelfTestItem::Status::Fail:
        line.status = ui::SelfTestLine::Status::Fail;
        break;
    case SelfTestItem::Status::Skipped:
        line.status = ui::SelfTestLine::Status::Skipped;
        break;
    case SelfTestItem::Status::NotMeasured:
        line.status = ui::SelfTestLine::Status::NotMeasured;
        break;
    }
    line.value = item.value;
    line.p50 = item.p50;
    line.budget = item.budget;
    return line;
}

} // namespace

void Workstation::runSelfTest() {
    if ((m_screenProbe && m_screenProbe->running()) ||
        (m_selfTestThread && m_selfTestThread->isRunning())) {
        return;
    }
    if (m_session && m_session->armed()) {
        return; // never beside a session: the hand's port and the screen are the session's
    }
    qCInfo(lcWorkstation) << "station self-test started";
    m_settings->showSelfTestRunning();
    if (!m_screenProbe) {
        m_screenProbe = std::make_unique<ui::TherapyScreenProbe>();
        connect(m_screenProbe.get(), &ui::TherapyScreenProbe::finished, this,
                &Workstation::onScreenProbed);
    }
    // The therapy screen at the window's size, as the therapist sees it during a session.
    m_screenProbe->start(kSelfTestScreenSec, m_window->size());
}

void Workstation::onScreenProbed(const ui::ScreenProbeResult& screen) {
    SelfTestOptions options;
    options.bundlePath = ui::SessionSetupPage::rememberedBundlePath().isEmpty()
                             ? defaultBundlePath()
                             : ui::SessionSetupPage::rememberedBundlePath();
    const QString port = QSettings().value(QStringLiteral("session/exoPort")).toString();
    // The simulated hand has no port to measure: only a real one is timed.
    if (!port.isEmpty() && port != QLatin1String("simulated")) {
        options.exoPort = port;
    }
    ScreenMeasurement measured;
    measured.cpuPercent = screen.cpuPercent;
    measured.frameP50Ms = screen.frameP50Ms;
    measured.frameP95Ms = screen.frameP95Ms;
    measured.frames = screen.frames;
    measured.seconds = screen.seconds;
    measured.how = QStringLiteral("the therapy screen shown at %1x%2 with simulated signals, "
                                  "CPU time of the GUI thread (frame = CPU time per trace frame)")
                       .arg(m_window->width())
                       .arg(m_window->height());
    options.screen = measured;
    if (m_selfTestThread) {
        m_selfTestThread->wait();
    }
    m_selfTestThread.reset(QThread::create([this, options] {
        const SelfTestReport report = runStationSelfTest(options);
        QMetaObject::invokeMethod(
            this, [this, report] { showSelfTest(report); }, Qt::QueuedConnection);
    }));
    m_selfTestThread->setObjectName(QStringLiteral("selftest"));
    m_selfTestThread->start();
}

void Workstation::showSelfTest(const SelfTestReport& report) {
    logSelfTest(report);
    QList<ui::SelfTestLine> lines;
    for (const auto& item : report.items) {
        if (item.key != QLatin1String("internal")) {
            lines << toLine(item);
        }
    }
    m_settings->showSelfTestResult(lines, report.passed());
    if (!m_records) {
        m_settings->showSelfTestResult(lines, report.passed(),
                                       tr("The result is not in the audit log: the records are "
                                          "not open."));
        return;
    }
    const db::Actor actor = m_actor ? *m_actor : db::Actor::system(QStringLiteral("gui selftest"));
    m_records->submit<void>(
        [report, actor](const db::Connection& c) { return auditSelfTest(c, report, actor); }, this,
        [this, lines, passed = report.passed()](Result<void> done) {
            if (!done) {
                qCWarning(lcWorkstation)
                    << "self-test not in the audit log:" << done.error().message().c_str();
                m_settings->showSelfTestResult(
                    lines, passed,
                    tr("The result is not in the audit log: %1")
                        .arg(QString::fromStdString(done.error().message())));
            }
        });
}

void Workstation::onSessionStep(SessionController::Step step) {
    if (step != SessionController::Step::Idle && step != SessionController::Step::Summary) {
        m_patientView->setSessionActive(true); // shown on a second display, when there is one
    }
    updateSetupLock();
    switch (step) {
    case SessionController::Step::Idle:
    case SessionController::Step::Connecting:
        break;
    case SessionController::Step::ElectrodeCheck:
        m_flow->setCurrentIndex(kElectrodes);
        if (m_options.demoTherapy && m_session && m_session->session() != nullptr) {
            m_session->session()->proceedFromElectrodes();
        }
        break;
    case SessionController::Step::Calibration:
        m_flow->setCurrentIndex(kCalibration);
        break;
    case SessionController::Step::Therapy:
        m_flow->setCurrentIndex(kLive);
        if (m_options.patientViewOnTouchscreen) {
            m_patientView->showOnTouchscreen(m_window->screen());
        }
        break;
    case SessionController::Step::Summary:
        m_flow->setCurrentIndex(kSummary);
        // The therapist needs the summary and the hand's prompts: off the touchscreen; a
        // second display keeps the closing words.
        m_patientView->returnToTherapist();
        break;
    }
    Q_EMIT sessionStepChanged(step);
}

void Workstation::recoverInterruptedSessions(const QString& actorName) {
    if (!m_records) {
        return;
    }
    m_records->submit<int>(
        [actorName](const db::Connection& c) {
            return db::SessionRepository(c).markInterrupted(db::Actor::system(actorName));
        },
        this,
        [](Result<int> marked) {
            if (marked && *marked > 0) {
                qCWarning(lcWorkstation) << *marked << "interrupted session(s) marked";
            }
        });
}

} // namespace neurohand::app
