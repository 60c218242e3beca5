// SPDX-License-Identifier: GPL-3.0-or-later
// The whole therapist workflow, end to end, through the program's own composition root
// (Workstation + SessionController) with the simulated EPOC+ headset and the simulated hand:
// first-run administrator → new patient → session setup → electrode check → calibration
// (shortened: 5 cues per class) → active BCI therapy of 4 trials → records → PDF report.
// Real SQLite file, real engine thread, real calibration (ICA + classifier re-fit), real
// widgets under the offscreen platform. Then the same screens once more in Arabic.
#include "page_test_support.h"
#include "workstation.h"

#include <neurohand/db/accounts.h>
#include <neurohand/db/repositories.h>
#include <neurohand/ui/calibration_page.h>
#include <neurohand/ui/clinical_page.h>
#include <neurohand/ui/electrode_check_page.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/login_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/patients_page.h>
#include <neurohand/ui/records_page.h>
#include <neurohand/ui/reports_page.h>
#include <neurohand/ui/session_setup_page.h>
#include <neurohand/ui/session_summary_page.h>
#include <neurohand/ui/signal_check_widget.h>

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QCryptographicHash>
#include <QDateEdit>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <memory>

using neurohand::app::SessionController;
using neurohand::app::Workstation;
using neurohand::app::WorkstationOptions;

using neurohand::test::child;
using neurohand::test::typeInto;

namespace {

constexpr auto kPassword = "correct horse battery";

void keepScreenshot(QWidget& window, const QString& name) {
    const QString dir = qEnvironmentVariable("NEUROHAND_SCREENSHOT_DIR");
    if (!dir.isEmpty()) {
        window.grab().save(QDir(dir).filePath(name + QStringLiteral(".png")));
    }
}

bool click(QAbstractButton* button) {
    if (button == nullptr || !button->isEnabled() || !button->isVisible()) {
        qWarning("cannot click %s", button ? qPrintable(button->objectName()) : "(null)");
        return false;
    }
    QTest::mouseClick(button, Qt::LeftButton);
    return true;
}

int countPdfPages(const QByteArray& pdf) {
    int pages = 0;
    qsizetype at = 0;
    while ((at = pdf.indexOf("/Type /Page", at)) >= 0) {
        at += 11;
        if (at < pdf.size() && pdf.at(at) != 's') {
            ++pages;
        }
    }
    return pages;
}

} // namespace

class WorkflowTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void wholeSessionFromFirstRunToTheReport();
    void arabicScreensAreRightToLeft();
    void aDeactivatedAccountIsLoggedOutAtItsNextAction();
    void settingsSelfTestMeasuresTheStationAndKeepsTheResult();
    void aDemoStationShowsItsOwnRecordsAsTheDatabaseInUse();
    void aDemoStationNamesItsTherapistAndPatientInItsLanguage();
    void cleanupTestCase();

private:
    WorkstationOptions options() const;
    /// A demo station's options with its data folder in `dir` (its records: dir/demo.sqlite).
    WorkstationOptions demoOptionsIn(const QTemporaryDir& dir) const;

    QTemporaryDir m_dir;
    std::unique_ptr<Workstation> m_station;
};

void WorkflowTest::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(m_dir.isValid());
}

WorkstationOptions WorkflowTest::demoOptionsIn(const QTemporaryDir& dir) const {
    WorkstationOptions o = options();
    o.paths.dataDir = dir.path();
    o.paths.database = dir.filePath(QStringLiteral("neurohand.sqlite"));
    o.demo = true;
    return o;
}

WorkstationOptions WorkflowTest::options() const {
    WorkstationOptions o;
    o.paths.dataDir = m_dir.path();
    o.paths.database = m_dir.filePath(QStringLiteral("neurohand.sqlite"));
    o.paths.logFile = m_dir.filePath(QStringLiteral("neurohand.log"));
    o.hashing = neurohand::db::PasswordHashing::minimal();
    o.session.getReadySec = 0.5;
    o.session.cueSec = 2.5;
    o.session.scoreDelaySec = 1.0;
    o.session.calibrationCueSec = 3.0;
    o.session.seed = 7;
    o.guideFile = QStringLiteral(NEUROHAND_SOURCE_DIR "/docs/user-guide.md");
    return o;
}

void WorkflowTest::wholeSessionFromFirstRunToTheReport() {
    m_station = std::make_unique<Workstation>(options());
    auto& window = m_station->window();
    window.resize(1024, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(m_station->start().has_value());

    // First run: the administrator account.
    auto* login = window.findChild<neurohand::ui::LoginPage*>();
    QVERIFY(login != nullptr);
    QTRY_COMPARE(login->mode(), neurohand::ui::LoginPage::Mode::FirstRun);
    keepScreenshot(window, QStringLiteral("en_01_first_run"));
    typeInto(child<QLineEdit>(window, "firstRun.username"), QStringLiteral("admin"));
    typeInto(child<QLineEdit>(window, "firstRun.displayName"), QStringLiteral("Ada Admin"));
    typeInto(child<QLineEdit>(window, "firstRun.password"), QLatin1String(kPassword));
    typeInto(child<QLineEdit>(window, "firstRun.repeatPassword"), QLatin1String(kPassword));
    QVERIFY(click(child<QAbstractButton>(window, "firstRun.create")));

    // First run, second step: the station's headset and hand, with one slow test movement.
    auto* testHand = child<QAbstractButton>(window, "firstRunDevices.testHand");
    QTRY_VERIFY_WITH_TIMEOUT(testHand->isVisible(), 20000);
    auto* firstSource = child<QComboBox>(window, "firstRunDevices.source");
    firstSource->setCurrentIndex(firstSource->findData(QStringLiteral("simulated")));
    auto* firstExo = child<QComboBox>(window, "firstRunDevices.exo");
    firstExo->setCurrentIndex(firstExo->findData(QStringLiteral("simulated")));
    QVERIFY(click(testHand));
    // The hand test does not switch the motors on before the therapist confirms the open hand.
    auto* handOpen = child<QAbstractButton>(window, "firstRunDevices.hand.confirm");
    QTRY_VERIFY_WITH_TIMEOUT(handOpen->isVisible(), 20000);
    QVERIFY(click(handOpen));
    auto* testResult = child<QLabel>(window, "firstRunDevices.testResult");
    // While the hand moves the button is its STOP; it says "Test the hand" again at the end.
    QTRY_COMPARE_WITH_TIMEOUT(testHand->text(), QStringLiteral("STOP"), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(!testResult->text().isEmpty() &&
                                 testHand->text() == QStringLiteral("Test the hand"),
                             30000);
    keepScreenshot(window, QStringLiteral("en_01b_first_run_devices"));
    QVERIFY2(testResult->text().contains(QStringLiteral("opened again")),
             qPrintable(testResult->text()));
    QVERIFY(click(child<QAbstractButton>(window, "firstRunDevices.finish")));
    QTRY_VERIFY_WITH_TIMEOUT(window.signedIn(), 20000);
    QCOMPARE(QSettings().value(QStringLiteral("session/exoPort")).toString(),
             QStringLiteral("simulated"));
    QCOMPARE(window.currentPage(), neurohand::ui::MainWindow::Page::Patients);
    QCOMPARE(child<QLabel>(window, "userName")->text(), QStringLiteral("Ada Admin"));

    // A new patient.
    auto* patients = window.findChild<neurohand::ui::PatientsPage*>();
    QVERIFY(click(child<QAbstractButton>(window, "patients.new")));
    typeInto(child<QLineEdit>(window, "patientForm.code"), QStringLiteral("P-0007"));
    typeInto(child<QLineEdit>(window, "patientForm.name"), QStringLiteral("Samira Nasser"));
    typeInto(child<QLineEdit>(window, "patientForm.birthYear"), QStringLiteral("1961"));
    auto* affected = child<QComboBox>(window, "patientForm.affectedHand");
    affected->setCurrentIndex(
        affected->findData(static_cast<int>(neurohand::db::AffectedHand::Left)));
    keepScreenshot(window, QStringLiteral("en_02_patient_form"));
    QVERIFY(click(child<QAbstractButton>(window, "patientForm.save")));
    QTRY_COMPARE(patients->model()->rowCount(), 1);
    QTRY_VERIFY(m_station->patient().has_value());
    QCOMPARE(m_station->patient()->fields.code, QStringLiteral("P-0007"));
    QCOMPARE(m_station->patient()->fields.affectedHand, neurohand::db::AffectedHand::Left);
    keepScreenshot(window, QStringLiteral("en_03_patients"));

    // Session setup: simulated headset and hand, active BCI, 4 trials, calibration 5 per class.
    QTRY_VERIFY(child<QAbstractButton>(window, "patients.startSession")->isEnabled());
    QVERIFY(click(child<QAbstractButton>(window, "patients.startSession")));
    QCOMPARE(window.currentPage(), neurohand::ui::MainWindow::Page::Session);
    auto* source = child<QComboBox>(window, "setup.source");
    source->setCurrentIndex(source->findData(QStringLiteral("simulated")));
    QCOMPARE(source->currentData().toString(), QStringLiteral("simulated"));
    auto* exo = child<QComboBox>(window, "setup.exo");
    exo->setCurrentIndex(exo->findData(QStringLiteral("simulated")));
    QVERIFY(click(child<QAbstractButton>(window, "setup.mode.active")));
    child<QSpinBox>(window, "setup.trials")->setValue(4);
    auto* calibrate = child<QCheckBox>(window, "setup.calibrate");
    if (!calibrate->isChecked()) {
        QVERIFY(click(calibrate));
    }
    child<QSpinBox>(window, "setup.calibrationTrials")->setValue(5);
    child<QSpinBox>(window, "setup.fatigueBefore")->setValue(4);
    keepScreenshot(window, QStringLiteral("en_04_setup"));
    QSignalSpy steps(m_station.get(), &Workstation::sessionStepChanged);
    QSignalSpy ended(m_station.get(), &Workstation::sessionEnded);
    QTRY_VERIFY(child<QAbstractButton>(window, "setup.continue")->isEnabled());
    QVERIFY(click(child<QAbstractButton>(window, "setup.continue")));

    // The hand's motors start off: nothing moves until the therapist confirms that the
    // patient's hand is open and relaxed. Meanwhile only the session page and STOP are there.
    auto* handConfirm = child<QAbstractButton>(window, "handSafety.confirm");
    QTRY_VERIFY_WITH_TIMEOUT(handConfirm->isVisible(), 15000);
    QVERIFY(child<QAbstractButton>(window, "main.stop")->isVisible());
    QVERIFY(!child<QAbstractButton>(window, "nav.records")->isEnabled());
    QVERIFY(!child<QAbstractButton>(window, "logoutButton")->isEnabled());
    QVERIFY(!child<QAbstractButton>(window, "logoutButton")->isVisible()); // no greyed buttons
    QVERIFY(!child<QAbstractButton>(window, "helpButton")->isVisible());
    QVERIFY(!child<QAbstractButton>(window, "aboutButton")->isVisible()); // a modal box
    // The session runs with the setup as confirmed: its form under the prompt is locked (an
    // audit changed the trials there; the session ran the old number).
    QVERIFY(!child<QSpinBox>(window, "setup.trials")->isEnabled());
    // It lies below the headset and exoskeleton rows: which hand is switched on stays in view.
    auto* exoRow = child<QWidget>(window, "setup.exo");
    auto* prompt = handConfirm->parentWidget();
    while (prompt != nullptr && prompt->objectName() != QLatin1String("handSafety")) {
        prompt = prompt->parentWidget();
    }
    QVERIFY(prompt != nullptr);
    QVERIFY2(prompt->mapTo(&window, QPoint(0, 0)).y() >=
                 exoRow->mapTo(&window, QPoint(0, exoRow->height())).y(),
             qPrintable(QStringLiteral("prompt at %1, the exoskeleton row ends at %2")
                            .arg(prompt->mapTo(&window, QPoint(0, 0)).y())
                            .arg(exoRow->mapTo(&window, QPoint(0, exoRow->height())).y())));
    keepScreenshot(window, QStringLiteral("en_04b_hand_power_on"));
    // The prompt above the locked setup keeps the window on the 600-px screen (it grew to 604
    // with the calibration row shown: an outside audit).
    QTest::qWait(100);
    QVERIFY2(window.height() == 600 && window.minimumSizeHint().height() <= 600,
             qPrintable(QStringLiteral("%1 px high, at least %2")
                            .arg(window.height())
                            .arg(window.minimumSizeHint().height())));
    QVERIFY(click(handConfirm));

    // Electrode check with the live contact of the simulated headset.
    QTRY_VERIFY_WITH_TIMEOUT(m_station->session() != nullptr &&
                                 m_station->session()->step() ==
                                     SessionController::Step::ElectrodeCheck,
                             15000);
    QTest::qWait(1500); // the head map fills from the live contact quality
    keepScreenshot(window, QStringLiteral("en_05_electrodes"));
    auto* proceed = child<QAbstractButton>(window, "electrodes.continue");
    QTRY_VERIFY_WITH_TIMEOUT(proceed->isEnabled(), 5000);
    QVERIFY(click(proceed));

    // Calibration: cues, then the fit, then the result with both accuracies.
    auto* calibration = window.findChild<neurohand::ui::CalibrationPage*>();
    QTRY_COMPARE(m_station->session()->step(), SessionController::Step::Calibration);
    QCOMPARE(calibration->state(), neurohand::ui::CalibrationPage::State::Ready);
    keepScreenshot(window, QStringLiteral("en_06_calibration_ready"));
    // Cancel comes back to the start, where Skip and End session are ways out besides STOP.
    QVERIFY(click(child<QAbstractButton>(window, "calibration.start")));
    QTRY_COMPARE(calibration->state(), neurohand::ui::CalibrationPage::State::Running);
    QVERIFY(click(child<QAbstractButton>(window, "calibration.cancel")));
    QTRY_COMPARE(calibration->state(), neurohand::ui::CalibrationPage::State::Ready);
    QVERIFY(child<QAbstractButton>(window, "calibration.ready.skip")->isVisible());
    QVERIFY(child<QAbstractButton>(window, "calibration.ready.end")->isVisible());
    QVERIFY(child<QLabel>(window, "calibration.cancelledNotice")->isVisible());
    keepScreenshot(window, QStringLiteral("en_06b_calibration_cancelled"));
    QCOMPARE(m_station->session()->step(), SessionController::Step::Calibration);
    QVERIFY(click(child<QAbstractButton>(window, "calibration.start")));
    QTRY_COMPARE(calibration->state(), neurohand::ui::CalibrationPage::State::Running);
    QTest::qWait(4000);
    keepScreenshot(window, QStringLiteral("en_07_calibration_cue"));
    // The screen freezes for 4.2 s from 2 s into the second cue (cues of 3 s): without a held
    // clock the third cue would pass unseen. The cue under way is repeated instead, and all
    // 10 calibration trials are recorded (checked with the stored calibration below). The
    // hand and the session run on their own thread: the freeze does not reach them.
    QTest::qWait(1500);
    QThread::msleep(4200);
    QTRY_VERIFY_WITH_TIMEOUT(
        calibration->state() == neurohand::ui::CalibrationPage::State::Result ||
            calibration->state() == neurohand::ui::CalibrationPage::State::Error,
        120000);
    keepScreenshot(window, QStringLiteral("en_08_calibration_result"));
    QVERIFY2(calibration->state() == neurohand::ui::CalibrationPage::State::Result,
             qPrintable(child<QLabel>(window, "calibration.errorMessage")->text()));
    // The signal check of the same recording is beside the result, with a verdict in words.
    QVERIFY(calibration->signalCheck()->hasReport());
    QVERIFY(calibration->signalCheck()->isVisible());
    QVERIFY2(!calibration->signalCheck()->verdictText().isEmpty(),
             "the signal check has no verdict");
    QVERIFY(click(child<QAbstractButton>(window, "calibration.accept")));

    // Therapy with the calibrated bundle, until the summary.
    QTRY_COMPARE_WITH_TIMEOUT(m_station->session()->step(), SessionController::Step::Therapy,
                              15000);
    QVERIFY(m_station->session()->activeBundlePath().startsWith(
        m_dir.filePath(QStringLiteral("models/P-0007/"))));
    // The virtual hand is the patient's treated (left) hand.
    QCOMPARE(child<neurohand::ui::HandWidget>(window, "live.hand")->side(),
             neurohand::ui::HandWidget::Side::Left);
    // What the status line under the hand says, sampled through the therapy.
    QStringList statuses;
    QWidget* statusLine = child<QWidget>(window, "session.status");
    QTimer sampler;
    QObject::connect(&sampler, &QTimer::timeout, [&] {
        if (statuses.isEmpty() || statuses.back() != statusLine->accessibleName()) {
            statuses << statusLine->accessibleName();
        }
    });
    sampler.start(20);
    QTest::qWait(1500);
    // An overloaded station: the GUI thread does not run for 4.2 s from 1 s into the first
    // trial (cues of 2.5 s), so without a held clock the second trial would pass unseen.
    QThread::msleep(4200);
    QTest::qWait(1500);
    // The header's clock runs with the therapy (about 7 s in by now).
    const QString clock = child<QLabel>(window, "session.elapsed")->text();
    QVERIFY2(clock != QStringLiteral("00:00") && clock.startsWith(QStringLiteral("00:0")),
             qPrintable(clock));
    keepScreenshot(window, QStringLiteral("en_09_therapy"));
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, 60000);
    sampler.stop();
    // Right after a cue the decoder's windows are not used: the line says so instead of
    // "movement intent 0 %"; afterwards it shows the decoder's intent again.
    const auto saying = [&statuses](const QString& part) {
        return std::any_of(statuses.begin(), statuses.end(),
                           [&part](const QString& t) { return t.contains(part); });
    };
    QVERIFY2(saying(QStringLiteral("the first 1.5 s after each cue are not used")),
             qPrintable(statuses.join(QLatin1Char('|'))));
    QVERIFY2(saying(QStringLiteral("movement intent")),
             qPrintable(statuses.join(QLatin1Char('|'))));
    const auto summary = ended.at(0).at(0).value<neurohand::ui::SessionSummaryData>();
    QCOMPARE(summary.trials, 4);
    QVERIFY(!summary.interrupted);
    QCOMPARE(summary.patientCode, QStringLiteral("P-0007"));
    QCOMPARE(m_station->session()->step(), SessionController::Step::Summary);
    // The summary's duration is the whole session (checks, calibration); beside it the therapy's
    // part, the very figure the live screen's clock showed last (they had differed unexplained).
    QVERIFY(summary.therapySec.has_value());
    QVERIFY2(
        *summary.therapySec + 5.0 < summary.durationSec,
        qPrintable(QStringLiteral("%1 of %2").arg(*summary.therapySec).arg(summary.durationSec)));
    const QString lastClock = child<QLabel>(window, "session.elapsed")->text();
    QCOMPARE(child<QLabel>(window, "summary.durationDetail")->text(),
             QStringLiteral("of it therapy %1").arg(lastClock));
    // The session is over: the hand is idle, the other pages are open again.
    QTRY_VERIFY(child<QAbstractButton>(window, "nav.records")->isEnabled());
    QVERIFY(!child<QAbstractButton>(window, "main.stop")->isVisible());
    keepScreenshot(window, QStringLiteral("en_10_summary"));

    // What reached the records: one completed session, its 4 trials and the accepted calibration.
    auto stored = m_station->records()
                      ->submit<std::vector<neurohand::db::Session>>(
                          [id = m_station->patient()->id](const neurohand::db::Connection& c) {
                              return neurohand::db::SessionRepository(c).sessionsOf(id);
                          })
                      .get();
    QVERIFY(stored.has_value());
    QCOMPARE(stored->size(), std::size_t{1});
    QTRY_COMPARE_WITH_TIMEOUT(m_station->records()
                                  ->submit<neurohand::db::Session>(
                                      [id = stored->front().id](const neurohand::db::Connection& c)
                                          -> neurohand::Result<neurohand::db::Session> {
                                          auto s = neurohand::db::SessionRepository(c).find(id);
                                          if (!s) {
                                              return std::unexpected(s.error());
                                          }
                                          return **s;
                                      })
                                  .get()
                                  ->status,
                              neurohand::db::SessionStatus::Completed, 5000);
    const auto sessionId = stored->front().id;
    auto trials = m_station->records()
                      ->submit<std::vector<neurohand::db::TrialRecord>>(
                          [sessionId](const neurohand::db::Connection& c) {
                              return neurohand::db::SessionRepository(c).trialsOf(sessionId);
                          })
                      .get();
    QVERIFY(trials.has_value());
    QCOMPARE(trials->size(), std::size_t{4});
    // Every trial says who closed the hand (the patient's decoded intent, or nobody), and the
    // session its mode as chosen.
    for (const auto& t : *trials) {
        QVERIFY(t.handClosedBy.has_value());
        QVERIFY(*t.handClosedBy == neurohand::db::HandCloser::Patient ||
                *t.handClosedBy == neurohand::db::HandCloser::None);
    }
    QCOMPARE(stored->front().start.mode, neurohand::db::SessionMode::Active);
    QVERIFY(stored->front().modeAsChosen);
    auto calibrations =
        m_station->records()
            ->submit<std::vector<neurohand::db::CalibrationRecord>>(
                [sessionId](const neurohand::db::Connection& c) {
                    return neurohand::db::SessionRepository(c).calibrationsOf(sessionId);
                })
            .get();
    QVERIFY(calibrations.has_value());
    QCOMPARE(calibrations->size(), std::size_t{1});
    QVERIFY(calibrations->front().accepted);
    QCOMPARE(calibrations->front().trials, 10);
    // The decoder the calibration kept is one of the candidates it compares by default
    // (calibration.h: the base bundle, without ICA, tangent space, MDM and the filter banks).
    QVERIFY2((QStringList{QStringLiteral("base"), QStringLiteral("base-no-ica"),
                          QStringLiteral("ts+logreg"), QStringLiteral("mdm"),
                          QStringLiteral("fbcsp+lda-shrinkage"), QStringLiteral("fbts+logreg")}
                  .contains(calibrations->front().decoder)),
             qPrintable(calibrations->front().decoder));
    QVERIFY(QFile::exists(calibrations->front().bundlePath + QStringLiteral("/model.json")));
    // With the fingerprint of the bundle as it was accepted: its model.json's SHA-256.
    {
        QFile model(calibrations->front().bundlePath + QStringLiteral("/model.json"));
        QVERIFY(model.open(QIODevice::ReadOnly));
        QCOMPARE(
            calibrations->front().bundleHash,
            QString::fromLatin1(
                QCryptographicHash::hash(model.readAll(), QCryptographicHash::Sha256).toHex()));
    }

    // The records page lists the session with its trials.
    QVERIFY(click(child<QAbstractButton>(window, "summary.records")));
    QCOMPARE(window.currentPage(), neurohand::ui::MainWindow::Page::Records);
    auto* sessionsTable = child<QTableView>(window, "records.sessions");
    QVERIFY(sessionsTable != nullptr);
    QTRY_COMPARE(sessionsTable->model()->rowCount(), 1);
    auto* trialsTable = child<QTableView>(window, "records.trials");
    QVERIFY(trialsTable != nullptr);
    QTRY_COMPARE(trialsTable->model()->rowCount(), 4);
    keepScreenshot(window, QStringLiteral("en_11_records"));

    // The progress report as PDF.
    auto* reports = window.findChild<neurohand::ui::ReportsPage*>();
    QSignalSpy loaded(reports, &neurohand::ui::ReportsPage::reportLoaded);
    QSignalSpy exported(reports, &neurohand::ui::ReportsPage::exported);
    window.showPage(neurohand::ui::MainWindow::Page::Reports);
    QTRY_VERIFY(loaded.count() >= 1);
    QVERIFY2(child<QLabel>(window, "reports.summary")->text().contains(QStringLiteral("1 session")),
             qPrintable(child<QLabel>(window, "reports.summary")->text()));
    QTRY_VERIFY(child<QAbstractButton>(window, "reports.exportPdf")->isEnabled());
    keepScreenshot(window, QStringLiteral("en_12_reports"));
    QVERIFY(click(child<QAbstractButton>(window, "reports.exportPdf")));
    QTRY_COMPARE_WITH_TIMEOUT(exported.count(), 1, 20000);
    QFile pdf(exported.at(0).at(0).toString());
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    QVERIFY(bytes.startsWith("%PDF"));
    QVERIFY(countPdfPages(bytes) >= 1);

    window.showPage(neurohand::ui::MainWindow::Page::Settings);
    keepScreenshot(window, QStringLiteral("en_13_settings"));

    // The clinical record: an FMA-UE assessment entered on the Clinical page and listed.
    auto* clinical = window.findChild<neurohand::ui::ClinicalPage*>();
    QVERIFY(clinical != nullptr);
    window.showPage(neurohand::ui::MainWindow::Page::Clinical);
    QTRY_VERIFY(clinical->report().has_value());
    const int subscores[] = {24, 5, 6, 3};
    for (int i = 0; i < 4; ++i) {
        auto* item = window.findChild<QSpinBox*>(QStringLiteral("clinical.item%1").arg(i));
        QVERIFY(item != nullptr);
        item->setValue(subscores[i]);
    }
    QVERIFY(click(child<QAbstractButton>(window, "clinical.saveOutcome")));
    auto* outcomes = child<QTableWidget>(window, "clinical.outcomes");
    QVERIFY(outcomes != nullptr);
    QTRY_COMPARE(outcomes->rowCount(), 1);
    QVERIFY(outcomes->item(0, 2)->text().startsWith(QStringLiteral("38\u00A0/\u00A066")));
    keepScreenshot(window, QStringLiteral("en_14_clinical"));

    // The first-run set-up and the hand test are in the audit log.
    auto station = m_station->records()
                       ->submit<std::vector<neurohand::db::AuditEntry>>(
                           [](const neurohand::db::Connection& c) {
                               return neurohand::db::AuditLogRepository(c).recent(
                                   10, QStringLiteral("station"));
                           })
                       .get();
    QVERIFY(station.has_value());
    QStringList actions;
    for (const auto& entry : *station) {
        actions << entry.action;
    }
    QVERIFY2(actions.contains(QStringLiteral("station-setup")), qPrintable(actions.join(u',')));
    QVERIFY2(actions.contains(QStringLiteral("hand-test")), qPrintable(actions.join(u',')));
}

void WorkflowTest::arabicScreensAreRightToLeft() {
    QVERIFY(m_station);
    auto& window = m_station->window();
    m_station->setLanguage(QStringLiteral("ar"));
    QCOMPARE(QGuiApplication::layoutDirection(), Qt::RightToLeft);
    QCoreApplication::processEvents();
    // The navigation rail is on the right in Arabic.
    auto* rail = child<QWidget>(window, "navigationRail");
    QVERIFY(rail->mapTo(&window, QPoint(0, 0)).x() > window.width() / 2);
    QVERIFY(child<QAbstractButton>(window, "nav.patients")->text() != QStringLiteral("Patients"));
    // The widgets follow the language's locale (they keep the one they were made with unless
    // told): the clinical date in Arabic digits, and the device names made again in Arabic.
    const QString date = child<QDateEdit>(window, "clinical.assessedOn")->text();
    QVERIFY2(date.contains(QChar(0x0660 + QDate::currentDate().year() % 10)) &&
                 !date.contains(QRegularExpression(QStringLiteral("[A-Za-z]"))),
             qPrintable(date));
    auto* headsets = child<QListWidget>(window, "settings.headsets");
    QVERIFY(headsets->count() >= 1);
    QVERIFY2(!headsets->item(0)->text().contains(QStringLiteral("Simulated")),
             qPrintable(headsets->item(0)->text()));
    for (const auto& [page, name] :
         std::initializer_list<std::pair<neurohand::ui::MainWindow::Page, const char*>>{
             {neurohand::ui::MainWindow::Page::Patients, "ar_03_patients"},
             {neurohand::ui::MainWindow::Page::Records, "ar_11_records"},
             {neurohand::ui::MainWindow::Page::Reports, "ar_12_reports"},
             {neurohand::ui::MainWindow::Page::Clinical, "ar_14_clinical"},
             {neurohand::ui::MainWindow::Page::Settings, "ar_13_settings"},
             {neurohand::ui::MainWindow::Page::Session, "ar_10_summary"}}) {
        window.showPage(page);
        QTest::qWait(200);
        keepScreenshot(window, QLatin1String(name));
    }
    // A short session in Arabic: setup, electrode check, calibration skipped, therapy.
    QVERIFY(click(child<QAbstractButton>(window, "summary.newSession")));
    // The next session asks again how the patient feels (it showed the last session's 4).
    QCOMPARE(child<QSpinBox>(window, "setup.fatigueBefore")->value(), -1);
    auto* calibrate = child<QCheckBox>(window, "setup.calibrate");
    if (!calibrate->isChecked()) {
        QVERIFY(click(calibrate));
    }
    child<QSpinBox>(window, "setup.trials")->setValue(2);
    QVERIFY(click(child<QAbstractButton>(window, "setup.mode.assist")));
    QTest::qWait(200);
    keepScreenshot(window, QStringLiteral("ar_04_setup"));
    QSignalSpy ended(m_station.get(), &Workstation::sessionEnded);
    QVERIFY(click(child<QAbstractButton>(window, "setup.continue")));
    auto* handConfirm = child<QAbstractButton>(window, "handSafety.confirm");
    QTRY_VERIFY_WITH_TIMEOUT(handConfirm->isVisible(), 15000);
    keepScreenshot(window, QStringLiteral("ar_04b_hand_power_on"));
    QVERIFY(click(handConfirm));
    QTRY_VERIFY_WITH_TIMEOUT(m_station->session() != nullptr &&
                                 m_station->session()->step() ==
                                     SessionController::Step::ElectrodeCheck,
                             15000);
    QTest::qWait(1500);
    keepScreenshot(window, QStringLiteral("ar_05_electrodes"));
    QTRY_VERIFY_WITH_TIMEOUT(child<QAbstractButton>(window, "electrodes.continue")->isEnabled(),
                             5000);
    QVERIFY(click(child<QAbstractButton>(window, "electrodes.continue")));
    QTRY_COMPARE_WITH_TIMEOUT(m_station->session()->step(), SessionController::Step::Calibration,
                              10000);
    QTest::qWait(200);
    keepScreenshot(window, QStringLiteral("ar_06_calibration_ready"));
    QVERIFY(click(child<QAbstractButton>(window, "calibration.ready.skip")));
    QTRY_COMPARE_WITH_TIMEOUT(m_station->session()->step(), SessionController::Step::Therapy,
                              10000);
    // Skipped, the patient's accepted calibration is in force.
    QVERIFY(m_station->session()->activeBundlePath().startsWith(
        m_dir.filePath(QStringLiteral("models/P-0007/"))));
    QTest::qWait(2500);
    keepScreenshot(window, QStringLiteral("ar_09_therapy"));
    // The therapy screen of the real station stays on the 1024-px screen in Arabic and, with
    // the language changed while it runs, in German (the longest words): the station's
    // German therapy window was 1059 px wide, its STOP half off the screen.
    for (const QString& language : {QStringLiteral("ar"), QStringLiteral("de")}) {
        m_station->setLanguage(language);
        QTest::qWait(300); // the layouts settle (their requests are posted events)
        QVERIFY2(
            window.minimumSizeHint().width() <= 1024,
            qPrintable(
                QStringLiteral("%1: %2 px").arg(language).arg(window.minimumSizeHint().width())));
        QVERIFY2(window.width() == 1024,
                 qPrintable(
                     QStringLiteral("%1: the window is %2 px").arg(language).arg(window.width())));
        auto* stop = child<QAbstractButton>(window, "main.stop");
        QVERIFY(stop->isVisible());
        QVERIFY(stop->mapTo(&window, QPoint(0, 0)).x() >= 0 &&
                stop->mapTo(&window, QPoint(stop->width(), 0)).x() <= 1024);
    }
    keepScreenshot(window, QStringLiteral("de_09_therapy"));
    m_station->setLanguage(QStringLiteral("ar"));
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, 30000);
    QCOMPARE(ended.at(0).at(0).value<neurohand::ui::SessionSummaryData>().trials, 2);
    keepScreenshot(window, QStringLiteral("ar_10_summary"));
    // Records opens on the session just ended, not on the one chosen there before.
    auto* summaryPage = window.findChild<neurohand::ui::SessionSummaryPage*>();
    QTRY_VERIFY(summaryPage->sessionId().has_value());
    const auto second = summaryPage->sessionId();
    auto* records = window.findChild<neurohand::ui::RecordsPage*>();
    QTRY_VERIFY(records->selectedSessionId().has_value()); // the first session, chosen before
    const auto first = records->selectedSessionId();
    QVERIFY(first != second);
    QVERIFY(click(child<QAbstractButton>(window, "summary.records")));
    QTRY_COMPARE(records->selectedSessionId(), second);
    m_station->setLanguage(QStringLiteral("en"));
}

void WorkflowTest::aDeactivatedAccountIsLoggedOutAtItsNextAction() {
    auto& window = m_station->window();
    namespace db = neurohand::db;
    db::AccountPolicy policy;
    policy.hashing = db::PasswordHashing::minimal();
    // The administrator gives a therapist an account; the therapist logs in.
    auto created =
        m_station->records()
            ->submit<db::Therapist>(
                [policy](const db::Connection& c) -> neurohand::Result<db::Therapist> {
                    db::AccountService accounts(c, policy);
                    auto admin = accounts.find(QStringLiteral("admin"));
                    if (!admin || !*admin) {
                        return std::unexpected(
                            neurohand::Error{neurohand::ErrorCode::Database, "no administrator"});
                    }
                    return accounts.createAccount(db::Actor::fromTherapist(**admin),
                                                  QStringLiteral("tina"),
                                                  QStringLiteral("Tina Therapist"),
                                                  db::Role::Therapist, QLatin1String(kPassword));
                })
            .get();
    QVERIFY2(created.has_value(), created ? "" : created.error().message().c_str());
    QVERIFY(click(child<QAbstractButton>(window, "logoutButton")));
    QTRY_VERIFY(!window.signedIn());
    auto* submit = child<QAbstractButton>(window, "login.submit");
    QTRY_VERIFY_WITH_TIMEOUT(submit->isVisible() && submit->isEnabled(), 10000);
    typeInto(child<QLineEdit>(window, "login.username"), QStringLiteral("tina"));
    typeInto(child<QLineEdit>(window, "login.password"), QLatin1String(kPassword));
    QVERIFY(click(submit));
    QTRY_VERIFY_WITH_TIMEOUT(window.signedIn(), 10000);
    // Meanwhile the administrator (another station) deactivates the account.
    auto deactivated =
        m_station->records()
            ->submit<db::Therapist>(
                [policy,
                 id = created->id](const db::Connection& c) -> neurohand::Result<db::Therapist> {
                    db::AccountService accounts(c, policy);
                    auto admin = accounts.find(QStringLiteral("admin"));
                    if (!admin || !*admin) {
                        return std::unexpected(
                            neurohand::Error{neurohand::ErrorCode::Database, "no administrator"});
                    }
                    return accounts.setActive(db::Actor::fromTherapist(**admin), id, false);
                })
            .get();
    QVERIFY(deactivated.has_value());
    QVERIFY(window.signedIn()); // nothing happens until the therapist's next action
    QVERIFY(click(child<QAbstractButton>(window, "nav.records")));
    QTRY_VERIFY_WITH_TIMEOUT(!window.signedIn(), 10000);
    QVERIFY2(child<QLabel>(window, "login.error")->text().contains(QStringLiteral("deactivated")),
             qPrintable(child<QLabel>(window, "login.error")->text()));
}

// Settings > Self-test through the composition root: the therapy screen is shown and measured,
// the engine, records and hand measurements run on their own thread, the result is shown in
// words and kept in the audit log. Whether this machine meets the budgets is not checked here.
void WorkflowTest::aDemoStationShowsItsOwnRecordsAsTheDatabaseInUse() {
    // Demo and training mode keep their records apart (DATA-DIR/demo.sqlite); the settings
    // named the clinic's neurohand.sqlite as the database in use.
    QTemporaryDir demoDir;
    QVERIFY(demoDir.isValid());
    const WorkstationOptions o = demoOptionsIn(demoDir);
    const QVariant before = QCoreApplication::instance()->property("neurohandDatabase");
    const auto restore = qScopeGuard(
        [&before] { QCoreApplication::instance()->setProperty("neurohandDatabase", before); });
    Workstation demo(o);
    QVERIFY(demo.start().has_value());
    QCOMPARE(child<QLabel>(demo.window(), "settings.database")->text(),
             demoDir.filePath(QStringLiteral("demo.sqlite")));
    QVERIFY(QFile::exists(demoDir.filePath(QStringLiteral("demo.sqlite"))));
    QVERIFY(!QFile::exists(demoDir.filePath(QStringLiteral("neurohand.sqlite"))));
}

void WorkflowTest::aDemoStationNamesItsTherapistAndPatientInItsLanguage() {
    // The demo's own therapist and patient are named in the station's language, also when its
    // records were made in another one (a German station showed "Demo patient (simulated)").
    QTemporaryDir demoDir;
    QVERIFY(demoDir.isValid());
    const WorkstationOptions o = demoOptionsIn(demoDir);
    const QVariant before = QCoreApplication::instance()->property("neurohandDatabase");
    const auto restore = qScopeGuard([this, &before] {
        QCoreApplication::instance()->setProperty("neurohandDatabase", before);
        QSettings().setValue(QStringLiteral("ui/language"), QStringLiteral("en"));
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
        if (m_station) { // the other tests' station takes its catalogue back
            m_station->setLanguage(QStringLiteral("en"));
        }
    });
    const auto namesIn = [](Workstation& station) {
        return station.records()
            ->submit<std::pair<QString, QString>>(
                [](const neurohand::db::Connection& c)
                    -> neurohand::Result<std::pair<QString, QString>> {
                    auto therapist =
                        neurohand::db::AccountService(c, neurohand::db::AccountPolicy{})
                            .find(QStringLiteral("demo"));
                    auto patient =
                        neurohand::db::PatientRepository(c).findByCode(QStringLiteral("DEMO-001"));
                    if (!therapist || !*therapist || !patient || !*patient) {
                        return std::unexpected(neurohand::Error{neurohand::ErrorCode::InvalidInput,
                                                                "no demo records"});
                    }
                    return std::pair{(*therapist)->displayName, (*patient)->fields.name};
                })
            .get();
    };
    for (const auto& [language, therapist, patient] :
         {std::tuple{QStringLiteral("en"), QStringLiteral("Demo therapist"),
                     QStringLiteral("Demo patient (simulated)")},
          std::tuple{QStringLiteral("de"), QStringLiteral("Demo-Therapeut(in)"),
                     QStringLiteral("Demo-Patient (simuliert)")}}) {
        QSettings().setValue(QStringLiteral("ui/language"), language);
        Workstation demo(o);
        QVERIFY(demo.start().has_value());
        QTRY_VERIFY_WITH_TIMEOUT(demo.window().signedIn(), 10000);
        const auto names = namesIn(demo);
        QVERIFY2(names.has_value(), names ? "" : names.error().message().c_str());
        QCOMPARE(names->first, therapist);
        QCOMPARE(names->second, patient);
    }
}

void WorkflowTest::settingsSelfTestMeasuresTheStationAndKeepsTheResult() {
    auto& window = m_station->window();
    auto* run = child<QAbstractButton>(window, "settings.selfTest");
    auto* result = child<QLabel>(window, "settings.selfTestResult");
    QVERIFY(run && result);
    run->click();
    QVERIFY(!run->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(run->isEnabled(), 120000);
    const QString text = result->text();
    QVERIFY2(text.contains(QStringLiteral("Decision time: ")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Saving a trial: ")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Therapy screen: ")) &&
                 !text.contains(QStringLiteral("Therapy screen: not measured")),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("The hand's reply: not tested")), qPrintable(text));
    bool audited = false;
    QTRY_VERIFY_WITH_TIMEOUT(
        (audited =
             [this] {
                 auto entries = m_station->records()
                                    ->submit<std::vector<neurohand::db::AuditEntry>>(
                                        [](const neurohand::db::Connection& c) {
                                            return neurohand::db::AuditLogRepository(c).recent(
                                                20, QStringLiteral("station"));
                                        })
                                    .get();
                 return entries && std::any_of(entries->begin(), entries->end(), [](const auto& e) {
                            return e.action == QLatin1String("station-selftest");
                        });
             }()),
        10000);
    QVERIFY(audited);
}

void WorkflowTest::cleanupTestCase() {
    m_station.reset();
    QSettings().clear();
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    QCoreApplication::setOrganizationName(QStringLiteral("NeuroHandTest"));
    QCoreApplication::setApplicationName(QStringLiteral("workflow"));
    WorkflowTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "workflow_test.moc"
