// SPDX-License-Identifier: GPL-3.0-or-later
// The Records, Reports and Settings pages against a real SQLite database filled through the
// real repositories on the DatabaseWorker, and the device discovery the settings page lists.
#include "device_discovery.h"
#include "page_test_support.h"

#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/records_page.h>
#include <neurohand/ui/reports_page.h>
#include <neurohand/ui/settings_page.h>
#include <neurohand/ui/therapy_screen_probe.h>

#include <QAbstractButton>
#include <QAbstractItemDelegate>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QStyleOptionViewItem>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimeZone>
#include <QTimer>
#include <QTranslator>
#include <qcustomplot.h>

#include <functional>
#include <memory>
#include <optional>

using neurohand::Error;
using neurohand::ErrorCode;
using neurohand::Result;
using neurohand::db::Actor;
using neurohand::db::CalibrationRecord;
using neurohand::db::Connection;
using neurohand::db::DatabaseWorker;
using neurohand::db::Intent;
using neurohand::db::Patient;
using neurohand::db::PatientInput;
using neurohand::db::PatientRepository;
using neurohand::db::Session;
using neurohand::db::SessionMode;
using neurohand::db::SessionRepository;
using neurohand::db::SessionStart;
using neurohand::db::SessionStatus;
using neurohand::db::TrialRecord;
using neurohand::ui::MainWindow;
using neurohand::ui::RecordsPage;
using neurohand::ui::ReportsPage;
using neurohand::ui::SettingsPage;

namespace {

// Item data roles documented in records_page.cpp.
constexpr int kSessionIdRole = Qt::UserRole;
constexpr int kStatusRole = Qt::UserRole + 1;
constexpr int kCorrectRole = Qt::UserRole + 2;
constexpr int kAcceptedRole = Qt::UserRole + 3;

// With NEUROHAND_SCREENSHOT_DIR set, saves the window as laid out left-to-right and mirrored.
void keepScreenshots(QWidget& window, const QString& name) {
    const QString dir = qEnvironmentVariable("NEUROHAND_SCREENSHOT_DIR");
    if (dir.isEmpty()) {
        return;
    }
    window.grab().save(QDir(dir).filePath(name + QStringLiteral(".png")));
    QApplication::setLayoutDirection(Qt::RightToLeft);
    QApplication::processEvents();
    window.grab().save(QDir(dir).filePath(name + QStringLiteral("_rtl.png")));
    QApplication::setLayoutDirection(Qt::LeftToRight);
    QApplication::processEvents();
}

// Every button, combo box and line edit shown must be at least 48 px high (touch), and so
// must each tab.
QStringList tooSmallForTouch(QWidget& root) {
    QStringList small;
    for (auto* widget : root.findChildren<QWidget*>()) {
        if (!widget->isVisible()) {
            continue;
        }
        const bool touchable = qobject_cast<QAbstractButton*>(widget) != nullptr ||
                               qobject_cast<QComboBox*>(widget) != nullptr ||
                               qobject_cast<QLineEdit*>(widget) != nullptr;
        // Parts of another control (tab scroll arrows, a line edit's clear button) are
        // reached through that control, which is checked itself.
        QWidget* parent = widget->parentWidget();
        const bool internal = widget->objectName().startsWith(QLatin1String("qt_")) ||
                              qobject_cast<QTabBar*>(parent) != nullptr ||
                              qobject_cast<QLineEdit*>(parent) != nullptr ||
                              qobject_cast<QComboBox*>(parent) != nullptr;
        if (touchable && !internal && widget->height() < 48) {
            small << QStringLiteral("%1 (%2 px)").arg(widget->objectName()).arg(widget->height());
        }
        if (auto* tabs = qobject_cast<QTabBar*>(widget)) {
            for (int i = 0; i < tabs->count(); ++i) {
                if (tabs->tabRect(i).height() < 48) {
                    small << QStringLiteral("tab %1 (%2 px)")
                                 .arg(tabs->tabText(i))
                                 .arg(tabs->tabRect(i).height());
                }
            }
        }
    }
    return small;
}

// `page` as the main window's `which` page, shown at the touchscreen's size (1024×600).
bool showInWindow(MainWindow& window, MainWindow::Page which, QWidget* page) {
    window.setPageContent(which, page);
    window.showPage(which);
    window.resize(1024, 600);
    window.show();
    return QTest::qWaitForWindowExposed(&window);
}

QDateTime utc(int day, int hour, int minute, int second = 0) {
    return QDateTime(QDate(2026, 12, day), QTime(hour, minute, second), QTimeZone::utc());
}

TrialRecord trial(int index, Intent cue, Intent decoded, const QDateTime& start) {
    TrialRecord t;
    t.index = index;
    t.cue = cue;
    t.decoded = decoded;
    t.onsetAt = start.addSecs(20 * index);
    t.onsetSec = 20.0 * index;
    t.windows = 8;
    t.probabilityMean = decoded == Intent::Move ? 0.81 : 0.22;
    t.probabilityMin = 0.1;
    t.probabilityMax = 0.9;
    if (decoded != Intent::None) {
        t.correct = decoded == cue;
        t.latencyMs = 640.0 + index;
    } else {
        t.gateReasons = {QStringLiteral("artifact")};
    }
    return t;
}

int countOf(const QString& text, const QRegularExpression& pattern) {
    int n = 0;
    for (auto it = pattern.globalMatch(text); it.hasNext(); it.next()) {
        ++n;
    }
    return n;
}

} // namespace

class RecordsReportsTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void cleanupTestCase();
    void recordsListSessionsNewestFirstAndMarkTheInterruptedOne();
    void aSessionTheTherapistEndedIsListedAsEndedEarlyNotAsAFault();
    void recordsShowTheTrialsAndCalibrationsOfTheSelectedSession();
    void recordsSayWhenAPatientHasNoSessions();
    void inArabicRecordsShowTheNewestSessionAndSelectOneOnRequest();
    void recordsAndReportsShowAFailedRead();
    void reportsPlotEachSessionWithItsInterval();
    void reportsExportAPdfWithPagesAndACsvWithOneLinePerSession();
    void settingsStoreTheLanguageAndAnnounceIt();
    void settingsRefuseAnInvalidDatabaseLocation();
    void settingsStoreADatabaseLocationOnlyWhenTheApproverAgrees();
    void settingsListDetectedDevicesOrSayNoneWasFound();
    void settingsMirrorUnderRightToLeft();
    void settingsRunTheSelfTestAndShowItsResultInPlainWords();
    void selfTestShowsTheTherapyScreenAndMeasuresItsFrames();
    void detectionOffersTheSimulatedHeadsetCortexOnlyWhereItRunsAndNoReplay();
    void countsUseTheLanguagesPluralForms();

private:
    QTemporaryDir m_dir;
    std::unique_ptr<DatabaseWorker> m_worker;
    Patient m_patient;
    Patient m_newPatient;
    Session m_completed;
    Session m_interrupted;
};

void RecordsReportsTest::initTestCase() {
    QVERIFY(m_dir.isValid());
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    auto worker = DatabaseWorker::start(m_dir.filePath(QStringLiteral("records.sqlite")), {},
                                        QStringLiteral("ui-test"));
    QVERIFY2(worker.has_value(), worker ? "" : worker.error().message().c_str());
    m_worker = std::move(*worker);

    struct Filled {
        Patient patient;
        Patient newPatient;
        Session completed;
        Session interrupted;
    };
    auto filled =
        m_worker
            ->submit<Filled>([](const Connection& c) -> Result<Filled> {
                const Actor actor = Actor::system(QStringLiteral("ui-test"));
                PatientRepository patients(c);
                SessionRepository sessions(c, QStringLiteral("ui-test"));
                Filled out;
                PatientInput input;
                input.code = QStringLiteral("P-001");
                input.name = QStringLiteral("Amina Haddad");
                input.birthYear = 1958;
                auto patient = patients.create(actor, input);
                if (!patient) {
                    return std::unexpected(patient.error());
                }
                out.patient = *patient;
                input.code = QStringLiteral("P-002");
                input.name = QStringLiteral("Jonas Berg");
                auto second = patients.create(actor, input);
                if (!second) {
                    return std::unexpected(second.error());
                }
                out.newPatient = *second;

                // Session 1: active, completed, 6 trials: 4 correct, 1 incorrect
                // (a false positive), 1 without decision; one accepted calibration.
                SessionStart start;
                start.patientId = patient->id;
                start.mode = SessionMode::Active;
                start.eegDevice = QStringLiteral("simulated");
                start.exoDevice = QStringLiteral("simulated");
                start.startedAt = utc(1, 9, 0);
                auto first = sessions.begin(actor, start);
                if (!first) {
                    return std::unexpected(first.error());
                }
                const Intent m = Intent::Move;
                const Intent r = Intent::Rest;
                const Intent n = Intent::None;
                const std::vector<std::pair<Intent, Intent>> firstTrials = {{m, m}, {r, r}, {m, m},
                                                                            {r, m}, {m, n}, {r, r}};
                for (int i = 0; i < static_cast<int>(firstTrials.size()); ++i) {
                    TrialRecord t =
                        trial(i, firstTrials[static_cast<std::size_t>(i)].first,
                              firstTrials[static_cast<std::size_t>(i)].second, start.startedAt);
                    t.sessionId = first->id;
                    if (auto added = sessions.addTrial(actor, t); !added) {
                        return std::unexpected(added.error());
                    }
                }
                CalibrationRecord calibration;
                calibration.sessionId = first->id;
                calibration.createdAt = utc(1, 9, 2);
                calibration.trials = 40;
                calibration.accuracy = 0.8;
                calibration.accuracyCiLow = 0.65;
                calibration.accuracyCiHigh = 0.9;
                calibration.icaComponentsRemoved = {1, 3};
                calibration.accepted = true;
                calibration.decoder = QStringLiteral("mdm");
                if (auto added = sessions.addCalibration(actor, calibration); !added) {
                    return std::unexpected(added.error());
                }
                auto finished =
                    sessions.finish(actor, first->id, SessionStatus::Completed, utc(1, 9, 12, 30));
                if (!finished) {
                    return std::unexpected(finished.error());
                }
                out.completed = *finished;

                // Session 2: passive, interrupted (STOP) after 3 trials: 1 correct.
                start.mode = SessionMode::Passive;
                start.startedAt = utc(8, 10, 0);
                auto second2 = sessions.begin(actor, start);
                if (!second2) {
                    return std::unexpected(second2.error());
                }
                const std::vector<std::pair<Intent, Intent>> secondTrials = {
                    {m, m}, {r, m}, {m, r}};
                for (int i = 0; i < static_cast<int>(secondTrials.size()); ++i) {
                    TrialRecord t =
                        trial(i, secondTrials[static_cast<std::size_t>(i)].first,
                              secondTrials[static_cast<std::size_t>(i)].second, start.startedAt);
                    t.sessionId = second2->id;
                    if (auto added = sessions.addTrial(actor, t); !added) {
                        return std::unexpected(added.error());
                    }
                }
                auto stopped = sessions.finish(actor, second2->id, SessionStatus::Interrupted,
                                               utc(8, 10, 4), neurohand::db::SessionEndCause::Stop);
                if (!stopped) {
                    return std::unexpected(stopped.error());
                }
                out.interrupted = *stopped;
                return out;
            })
            .get();
    QVERIFY2(filled.has_value(), filled ? "" : filled.error().message().c_str());
    m_patient = filled->patient;
    m_newPatient = filled->newPatient;
    m_completed = filled->completed;
    m_interrupted = filled->interrupted;
}

void RecordsReportsTest::cleanupTestCase() {
    m_worker.reset();
}

void RecordsReportsTest::recordsListSessionsNewestFirstAndMarkTheInterruptedOne() {
    MainWindow window;
    auto* page = new RecordsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Records, page));
    QSignalSpy loaded(page, &RecordsPage::sessionsLoaded);
    QSignalSpy details(page, &RecordsPage::sessionDetailsLoaded);
    page->setDatabase(m_worker.get());
    page->setPatient(m_patient);
    QTRY_COMPARE(loaded.count(), 1);
    QCOMPARE(loaded.first().at(0).toInt(), 2);

    auto* table = page->findChild<QTableWidget*>(QStringLiteral("records.sessions"));
    QVERIFY(table);
    QVERIFY(table->isVisible());
    QCOMPARE(table->rowCount(), 2);
    // Newest first: the interrupted session of 8 December, then the completed one.
    QCOMPARE(table->item(0, 0)->data(kSessionIdRole).toLongLong(), m_interrupted.id);
    QCOMPARE(table->item(1, 0)->data(kSessionIdRole).toLongLong(), m_completed.id);
    QCOMPARE(table->item(0, 2)->data(kStatusRole).toString(), QStringLiteral("interrupted"));
    QCOMPARE(table->item(0, 2)->text(), QStringLiteral("Interrupted"));
    QVERIFY(!table->item(0, 2)->icon().isNull());
    QVERIFY(table->item(0, 2)->font().bold());
    QCOMPARE(table->item(0, 2)->toolTip(), QStringLiteral("STOP was pressed."));
    QVERIFY(table->item(0, 0)->background().style() != Qt::NoBrush);
    QCOMPARE(table->item(1, 2)->data(kStatusRole).toString(), QStringLiteral("completed"));
    QVERIFY(table->item(1, 2)->icon().isNull());
    QVERIFY(table->item(1, 0)->background().style() == Qt::NoBrush);
    QCOMPARE(table->item(1, 1)->text(), QStringLiteral("Active BCI"));
    QCOMPARE(table->item(0, 1)->text(), QStringLiteral("Passive assist"));
    QCOMPARE(table->item(1, 3)->text(), QStringLiteral("6"));
    // 4 of 5 decided trials correct: Wilson 95 % interval 37.6–96.4 %.
    // Balanced success (hand closures not recorded here: taken from the decisions): move cues
    // 2 of 3, rest cues 2 of 3.
    QCOMPARE(table->item(1, 4)->text(), QStringLiteral("67 % (95 % CI 34–86 %)"));
    QCOMPARE(table->item(1, 5)->text(), QStringLiteral("12 min 30 s"));
    QCOMPARE(table->item(0, 5)->text(), QStringLiteral("4 min 0 s"));
    // Start time shown in local time.
    QCOMPARE(table->item(1, 0)->text(),
             QLocale().toString(utc(1, 9, 0).toLocalTime(), QLocale::ShortFormat));

    // The newest session is selected and its trials shown.
    QTRY_VERIFY(!details.isEmpty());
    QCOMPARE(details.last().at(0).toLongLong(), m_interrupted.id);
    QCOMPARE(page->selectedSessionId(), std::optional<qint64>(m_interrupted.id));
    keepScreenshots(window, QStringLiteral("records"));
    const QStringList small = tooSmallForTouch(window);
    QVERIFY2(small.isEmpty(), qPrintable(small.join(QStringLiteral(", "))));

    // A language change redraws the rows from the data kept, without reading again.
    QEvent change(QEvent::LanguageChange);
    QApplication::sendEvent(page, &change);
    QCOMPARE(table->rowCount(), 2);
    QCOMPARE(table->item(0, 2)->data(kStatusRole).toString(), QStringLiteral("interrupted"));
    QCOMPARE(page->selectedSessionId(), std::optional<qint64>(m_interrupted.id));
    QCOMPARE(loaded.count(), 1);
}

void RecordsReportsTest::aSessionTheTherapistEndedIsListedAsEndedEarlyNotAsAFault() {
    // A session ended with End session (the patient tired) was listed in red as
    // "Interrupted", like STOP or a failed device.
    auto patient = m_worker
                       ->submit<Patient>([](const Connection& c) -> Result<Patient> {
                           const Actor actor = Actor::system(QStringLiteral("ui-test"));
                           PatientInput input;
                           input.code = QStringLiteral("P-003");
                           input.name = QStringLiteral("Lea Stein");
                           input.birthYear = 1970;
                           auto p = PatientRepository(c).create(actor, input);
                           if (!p) {
                               return p;
                           }
                           SessionRepository sessions(c, QStringLiteral("ui-test"));
                           SessionStart start;
                           start.patientId = p->id;
                           start.mode = SessionMode::Active;
                           start.eegDevice = QStringLiteral("simulated");
                           start.startedAt = utc(9, 9, 0);
                           auto session = sessions.begin(actor, start);
                           if (!session) {
                               return std::unexpected(session.error());
                           }
                           auto ended = sessions.finish(actor, session->id,
                                                        SessionStatus::Interrupted, utc(9, 9, 20),
                                                        neurohand::db::SessionEndCause::Therapist);
                           if (!ended) {
                               return std::unexpected(ended.error());
                           }
                           return p;
                       })
                       .get();
    QVERIFY2(patient.has_value(), patient ? "" : patient.error().message().c_str());
    MainWindow window;
    auto* page = new RecordsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Records, page));
    QSignalSpy loaded(page, &RecordsPage::sessionsLoaded);
    page->setDatabase(m_worker.get());
    page->setPatient(*patient);
    QTRY_COMPARE(loaded.count(), 1);
    auto* table = page->findChild<QTableWidget*>(QStringLiteral("records.sessions"));
    QVERIFY(table);
    QCOMPARE(table->rowCount(), 1);
    QCOMPARE(table->item(0, 2)->data(kStatusRole).toString(), QStringLiteral("interrupted"));
    QCOMPARE(table->item(0, 2)->text(), QStringLiteral("Ended early"));
    QCOMPARE(table->item(0, 2)->toolTip(),
             QStringLiteral("The therapist ended the session early."));
    // No warning sign, no bold red, no tinted row: it is not a fault.
    QVERIFY(table->item(0, 2)->icon().isNull());
    QVERIFY(!table->item(0, 2)->font().bold());
    QVERIFY(table->item(0, 0)->background().style() == Qt::NoBrush);
}

void RecordsReportsTest::recordsShowTheTrialsAndCalibrationsOfTheSelectedSession() {
    MainWindow window;
    auto* page = new RecordsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Records, page));
    QSignalSpy details(page, &RecordsPage::sessionDetailsLoaded);
    page->setDatabase(m_worker.get());
    page->setPatient(m_patient);
    QTRY_VERIFY(!details.isEmpty());
    auto* trials = page->findChild<QTableWidget*>(QStringLiteral("records.trials"));
    auto* calibrations = page->findChild<QTableWidget*>(QStringLiteral("records.calibrations"));
    QVERIFY(trials && calibrations);

    auto results = [trials] {
        std::array<int, 3> counts{}; // correct, incorrect, no decision
        for (int row = 0; row < trials->rowCount(); ++row) {
            const int value = trials->item(row, 3)->data(kCorrectRole).toInt();
            ++counts[value == 1 ? 0 : value == 0 ? 1 : 2];
        }
        return counts;
    };
    // The interrupted session: 3 trials, 1 correct, 2 incorrect; no calibration.
    QCOMPARE(trials->rowCount(), 3);
    QCOMPARE(results(), (std::array<int, 3>{1, 2, 0}));
    // No trial had a signal problem: the column would be empty, so it is not shown.
    QVERIFY(trials->isColumnHidden(7));
    // Who closed the hand (not recorded in these trials, stored as before schema 6).
    QCOMPARE(trials->item(0, 4)->text(), QStringLiteral("—"));
    // Rows a finger can pick on the touchscreen.
    for (QTableWidget* table : {trials, calibrations}) {
        QVERIFY2(table->verticalHeader()->defaultSectionSize() >= neurohand::test::kTableRowPx,
                 qPrintable(table->objectName()));
        QVERIFY2(table->verticalHeader()->minimumSectionSize() >= neurohand::test::kTableRowPx,
                 qPrintable(table->objectName()));
    }
    QVERIFY(trials->rowHeight(0) >= neurohand::test::kTableRowPx);
    // Therapist words in the headings, not the decoder's.
    QCOMPARE(trials->horizontalHeaderItem(4)->text(), QStringLiteral("Hand"));
    QCOMPARE(trials->horizontalHeaderItem(5)->text(), QStringLiteral("Movement intent (0–1)"));
    QCOMPARE(trials->horizontalHeaderItem(7)->text(), QStringLiteral("Signal problems"));
    QCOMPARE(calibrations->horizontalHeaderItem(4)->text(),
             QStringLiteral("Blink and muscle cleaning"));
    QCOMPARE(calibrations->rowCount(), 0);
    auto* noCalibration = page->findChild<QLabel*>(QStringLiteral("records.calibrationsEmpty"));
    QVERIFY(noCalibration);
    QCOMPARE(noCalibration->text(), QStringLiteral("No calibration was run in this session."));

    // Touch the older session's row: its 6 trials (4 correct, 1 incorrect, 1 gated) load.
    auto* sessions = page->findChild<QTableWidget*>(QStringLiteral("records.sessions"));
    const QRect row1 = sessions->visualItemRect(sessions->item(1, 0));
    QTest::mouseClick(sessions->viewport(), Qt::LeftButton, {}, row1.center());
    QTRY_COMPARE(details.last().at(0).toLongLong(), m_completed.id);
    QCOMPARE(trials->rowCount(), 6);
    QCOMPARE(results(), (std::array<int, 3>{4, 1, 1}));
    QCOMPARE(trials->item(0, 0)->text(), QStringLiteral("1"));
    QCOMPARE(trials->item(3, 1)->text(), QStringLiteral("Rest"));
    QCOMPARE(trials->item(3, 2)->text(), QStringLiteral("Move"));
    QCOMPARE(trials->item(3, 3)->text(), QStringLiteral("Incorrect"));
    QCOMPARE(trials->item(3, 5)->text(), QStringLiteral("0.81"));
    QCOMPARE(trials->item(3, 6)->text(), QStringLiteral("643"));
    QCOMPARE(trials->item(4, 2)->text(), QStringLiteral("No decision"));
    QCOMPARE(trials->item(4, 6)->text(), QStringLiteral("—"));
    QCOMPARE(trials->item(4, 7)->text(), QStringLiteral("artifact"));
    QVERIFY(!trials->isColumnHidden(7));
    QCOMPARE(calibrations->rowCount(), 1);
    QCOMPARE(calibrations->item(0, 1)->text(), QStringLiteral("40"));
    QCOMPARE(calibrations->item(0, 2)->text(), QStringLiteral("80 % (95 % CI 65–90 %)"));
    QCOMPARE(calibrations->item(0, 3)->text(),
             QStringLiteral("Riemannian minimum distance to mean (MDM)"));
    QCOMPARE(calibrations->item(0, 4)->text(), QStringLiteral("on, 2 removed"));
    QVERIFY(calibrations->item(0, 5)->data(kAcceptedRole).toBool());
    auto* title = page->findChild<QLabel*>(QStringLiteral("records.detailTitle"));
    QVERIFY(title->text().contains(
        QStringLiteral("6 trials; decoder: 4 correct, 1 incorrect, 1 without decision")));
    keepScreenshots(window, QStringLiteral("records_trials"));
    auto* tabs = page->findChild<QTabWidget*>(QStringLiteral("records.detailTabs"));
    tabs->setCurrentIndex(1);
    keepScreenshots(window, QStringLiteral("records_calibrations"));
    tabs->setCurrentIndex(0);

    // In German (the longest words) the page with a session shown stays on the 1024-px screen:
    // the session's line made the window 1073 px wide (an outside audit).
    QTranslator german;
    QVERIFY(german.load(QStringLiteral("neurohand_de"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&german);
    const auto english = qScopeGuard([&german] { QCoreApplication::removeTranslator(&german); });
    window.resize(1024, 600);
    QTest::qWait(300); // the page reads its session again in German, and the layouts settle
    QVERIFY2(title->text().contains(QStringLiteral("ohne Entscheidung")),
             qPrintable(title->text()));
    QVERIFY2(window.minimumSizeHint().width() <= 1024,
             qPrintable(QString::number(window.minimumSizeHint().width())));
    QCOMPARE(window.width(), 1024);
    keepScreenshots(window, QStringLiteral("records_trials_de"));
    // Every column of the German calibrations is whole, also when they are wider than the
    // table (they scroll): the last one ("Übernommen") was cut, even scrolled fully right.
    tabs->setCurrentIndex(1);
    QTest::qWait(50);
    for (QTableWidget* table : {calibrations, trials}) {
        for (int c = 0; c < table->columnCount(); ++c) {
            if (table->isColumnHidden(c)) {
                continue;
            }
            int needed = table->horizontalHeader()->sectionSizeHint(c);
            for (int r = 0; r < table->rowCount(); ++r) {
                QStyleOptionViewItem option;
                option.initFrom(table->viewport());
                option.font = table->font();
                needed = std::max(
                    needed,
                    table->itemDelegate()->sizeHint(option, table->model()->index(r, c)).width());
            }
            QVERIFY2(table->columnWidth(c) >= needed,
                     qPrintable(QStringLiteral("%1 column %2 '%3': %4 px for %5")
                                    .arg(table->objectName())
                                    .arg(c)
                                    .arg(table->horizontalHeaderItem(c)->text())
                                    .arg(table->columnWidth(c))
                                    .arg(needed)));
        }
    }
    keepScreenshots(window, QStringLiteral("records_calibrations_de"));
    tabs->setCurrentIndex(0);
    // The tabs' counts are in the language's digits: Arabic-Indic in Arabic.
    QTranslator arabic;
    QVERIFY(arabic.load(QStringLiteral("neurohand_ar"), QStringLiteral(":/i18n")));
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::Arabic, QLocale::Egypt));
    QCoreApplication::installTranslator(&arabic);
    const auto back = qScopeGuard([&arabic, before] {
        QCoreApplication::removeTranslator(&arabic);
        QLocale::setDefault(before);
    });
    QTRY_VERIFY2(tabs->tabText(0).contains(QRegularExpression(QStringLiteral("[\u0660-\u0669]"))) &&
                     !tabs->tabText(0).contains(QRegularExpression(QStringLiteral("[0-9]"))),
                 qPrintable(tabs->tabText(0)));
}

void RecordsReportsTest::inArabicRecordsShowTheNewestSessionAndSelectOneOnRequest() {
    // QTableView::selectRow() picks the cell at the viewport's leading edge: right to left, in
    // a table wider than its columns, that lies past the last column, so nothing was selected
    // and no session's trials were shown in Arabic.
    QApplication::setLayoutDirection(Qt::RightToLeft);
    const auto back = qScopeGuard([] { QApplication::setLayoutDirection(Qt::LeftToRight); });
    // Read while another page is on the screen, as after a session (the summary is shown).
    RecordsPage hidden;
    QSignalSpy details(&hidden, &RecordsPage::sessionDetailsLoaded);
    hidden.setDatabase(m_worker.get());
    hidden.setPatient(m_patient);
    QTRY_VERIFY(!details.isEmpty());
    QCOMPARE(hidden.selectedSessionId(), std::optional<qint64>(m_interrupted.id)); // the newest
    RecordsPage* page = &hidden;
    page->selectSession(m_completed.id);
    QCOMPARE(page->selectedSessionId(), std::optional<qint64>(m_completed.id));
    QTRY_COMPARE(details.count(), 2);
}

void RecordsReportsTest::recordsSayWhenAPatientHasNoSessions() {
    RecordsPage page;
    page.resize(854, 550);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy loaded(&page, &RecordsPage::sessionsLoaded);
    page.setDatabase(m_worker.get());
    page.setPatient(m_newPatient);
    QTRY_COMPARE(loaded.count(), 1);
    QCOMPARE(loaded.first().at(0).toInt(), 0);
    auto* empty = page.findChild<QLabel*>(QStringLiteral("records.empty"));
    QVERIFY(empty);
    QVERIFY(empty->isVisible());
    // The code in a first-strong isolate (FSI … PDI): typed text keeps its own direction.
    QCOMPARE(empty->text(), QStringLiteral("No sessions yet for \u2068P-002\u2069"));
    QVERIFY(!page.findChild<QTableWidget*>(QStringLiteral("records.sessions"))->isVisible());
    // Back to a patient with sessions: the table replaces the empty state.
    page.setPatient(m_patient);
    QTRY_COMPARE(loaded.count(), 2);
    QCOMPARE(loaded.last().at(0).toInt(), 2);
    QVERIFY(!empty->isVisible());
}

void RecordsReportsTest::recordsAndReportsShowAFailedRead() {
    // A patient the database does not know (deleted meanwhile on another station).
    Patient gone;
    gone.id = 424242;
    gone.fields.code = QStringLiteral("P-404");
    gone.fields.name = QStringLiteral("Deleted");
    RecordsPage records;
    records.show();
    QSignalSpy recordsFailed(&records, &RecordsPage::loadFailed);
    records.setDatabase(m_worker.get());
    records.setPatient(gone);
    QTRY_COMPARE(recordsFailed.count(), 1);
    auto* message = records.findChild<QLabel*>(QStringLiteral("records.message"));
    QVERIFY(message->isVisible());
    QVERIFY2(message->text().contains(QStringLiteral("P-404")), qPrintable(message->text()));

    ReportsPage reports;
    reports.show();
    QSignalSpy reportsFailed(&reports, &ReportsPage::loadFailed);
    reports.setDatabase(m_worker.get());
    reports.setPatient(gone);
    QTRY_COMPARE(reportsFailed.count(), 1);
    QVERIFY(reportsFailed.first().at(0).toString().contains(QStringLiteral("P-404")));
    QVERIFY(!reports.findChild<QPushButton*>(QStringLiteral("reports.exportPdf"))->isEnabled());
    QVERIFY(reports.exportPdf().isEmpty());
}

void RecordsReportsTest::reportsPlotEachSessionWithItsInterval() {
    MainWindow window;
    auto* page = new ReportsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Reports, page));
    QSignalSpy loaded(page, &ReportsPage::reportLoaded);
    page->setDatabase(m_worker.get());
    page->setPatient(m_patient);
    QTRY_COMPARE(loaded.count(), 1);
    auto* summary = page->findChild<QLabel*>(QStringLiteral("reports.summary"));
    // The active session, its hand closures not recorded (as stored before schema 6): taken from
    // its decisions, 2 of 3 move cues and 2 of 3 rest cues, balanced 67 %; the decoder's 5 of 8
    // decided trials over both sessions: Wilson 95 % interval 30.6–86.3 %.
    // The code in a first-strong isolate: an Arabic line that began with it read left to right.
    QVERIFY2(summary->text().startsWith(
                 QStringLiteral("\u2068P-001\u2069: 2 sessions, 9 trials, balanced "
                                "success 67 % (95 % CI ")),
             qPrintable(summary->text()));
    QVERIFY2(summary->text().endsWith(QStringLiteral("decoder accuracy 63 % (95 % CI 31–86 %)")),
             qPrintable(summary->text()));

    auto* accuracy = page->findChild<QCustomPlot*>(QStringLiteral("reports.accuracyPlot"));
    QVERIFY(accuracy && accuracy->isVisible());
    QCOMPARE(accuracy->graphCount(), 3);
    // The passive session is not the patient's: one point, at the active session's date.
    const auto* points = accuracy->graph(0)->data().data();
    QCOMPARE(points->size(), 1);
    QCOMPARE(points->at(0)->key, QCPAxisTickerDateTime::dateTimeToKey(m_completed.start.startedAt));
    QVERIFY(qAbs(points->at(0)->value - 200.0 / 3.0) < 1e-9);
    QCOMPARE(accuracy->graph(1)->data()->size(), 1); // move cues
    QVERIFY(qAbs(accuracy->graph(1)->data()->at(0)->value - 200.0 / 3.0) < 1e-9);
    QCPErrorBars* bars = nullptr;
    for (int i = 0; i < accuracy->plottableCount(); ++i) {
        if (auto* b = qobject_cast<QCPErrorBars*>(accuracy->plottable(i))) {
            bars = b;
        }
    }
    QVERIFY(bars);
    QCOMPARE(bars->dataCount(), 1);
    QVERIFY(bars->data()->at(0).errorMinus > 0.0 && bars->data()->at(0).errorPlus > 0.0);
    // A rate of 0 would sit above the axis, not in it.
    QVERIFY(accuracy->yAxis->range().lower < 0.0);
    QVERIFY(dynamic_cast<QCPAxisTickerDateTime*>(accuracy->xAxis->ticker().data()) != nullptr);

    auto* outcomes = page->findChild<QCustomPlot*>(QStringLiteral("reports.outcomesPlot"));
    QVERIFY(outcomes != nullptr);
    QCOMPARE(outcomes->graphCount(), 3);
    QCOMPARE(outcomes->graph(0)->name(), QStringLiteral("FMA-UE (of 66)"));
    QCOMPARE(outcomes->graph(0)->data()->size(), 0); // no assessment entered
    QCOMPARE(outcomes->xAxis->range().lower, accuracy->xAxis->range().lower); // one time axis

    auto* minutes = page->findChild<QCustomPlot*>(QStringLiteral("reports.minutesPlot"));
    QCOMPARE(minutes->plottableCount(), 3);
    auto* active = qobject_cast<QCPBars*>(minutes->plottable(0));
    auto* passive = qobject_cast<QCPBars*>(minutes->plottable(2));
    QVERIFY(active && passive);
    QCOMPARE(active->data()->size(), 2); // two days
    QCOMPARE(active->data()->at(0)->value, 12.5);
    QCOMPARE(active->data()->at(1)->value, 0.0);
    QCOMPARE(passive->data()->at(1)->value, 4.0);
    // The date axis is ticked on whole days: two ticks of one day under one label read as
    // two days (an outside audit saw "17 Dec, 17 Dec, 18 Dec, 18 Dec").
    for (QCustomPlot* plot : {accuracy, outcomes, minutes}) {
        plot->replot(); // the ticks are made when the plot is drawn
        const QVector<double> ticks = plot->xAxis->tickVector();
        const QVector<QString> labels = plot->xAxis->tickVectorLabels();
        QVERIFY2(ticks.size() >= 2, qPrintable(plot->objectName()));
        QCOMPARE(QSet<QString>(labels.begin(), labels.end()).size(), labels.size());
        for (int i = 0; i < ticks.size(); ++i) {
            const QDateTime at = QCPAxisTickerDateTime::keyToDateTime(ticks[i]).toLocalTime();
            QCOMPARE(at.time(), QTime(12, 0));
            if (i > 0) {
                const double days = (ticks[i] - ticks[i - 1]) / 86400.0;
                QVERIFY2(days >= 1.0 && days == std::round(days),
                         qPrintable(QString::number(days)));
            }
        }
    }
    keepScreenshots(window, QStringLiteral("reports"));
    {
        // German writes the day with a point ("17. Dez."): the tick format is the language's.
        QTranslator german;
        QVERIFY(german.load(QStringLiteral("neurohand_de"), QStringLiteral(":/i18n")));
        QCoreApplication::installTranslator(&german);
        const auto english =
            qScopeGuard([&german] { QCoreApplication::removeTranslator(&german); });
        QCoreApplication::processEvents();
        minutes->replot();
        const QVector<QString> labels = minutes->xAxis->tickVectorLabels();
        QVERIFY(!labels.isEmpty());
        QVERIFY2(QRegularExpression(QStringLiteral("^\\d{1,2}\\. \\S+$"))
                     .match(labels.front())
                     .hasMatch(),
                 qPrintable(labels.front()));
    }
    const QStringList small = tooSmallForTouch(window);
    QVERIFY2(small.isEmpty(), qPrintable(small.join(QStringLiteral(", "))));
}

void RecordsReportsTest::reportsExportAPdfWithPagesAndACsvWithOneLinePerSession() {
    QCOMPARE(ReportsPage().exportFolder(),
             QStringLiteral("/home/therapist/.local/share/NeuroHand/reports"));
    QTemporaryDir out;
    QVERIFY(out.isValid());
    const QString folder = out.filePath(QStringLiteral("reports"));
    ReportsPage page;
    page.resize(854, 550);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.setExportFolder(folder);
    QSignalSpy loaded(&page, &ReportsPage::reportLoaded);
    QSignalSpy exported(&page, &ReportsPage::exported);
    auto* pdfButton = page.findChild<QPushButton*>(QStringLiteral("reports.exportPdf"));
    auto* csvButton = page.findChild<QPushButton*>(QStringLiteral("reports.exportCsv"));
    QVERIFY(pdfButton && csvButton);
    QVERIFY(!pdfButton->isEnabled()); // nothing loaded yet
    page.setDatabase(m_worker.get());
    page.setPatient(m_patient);
    QTRY_COMPARE(loaded.count(), 1);
    QVERIFY(pdfButton->isEnabled());

    QTest::mouseClick(pdfButton, Qt::LeftButton);
    QCOMPARE(exported.count(), 1);
    const QString pdfPath = exported.last().at(0).toString();
    QCOMPARE(QFileInfo(pdfPath).absolutePath(), QFileInfo(folder).absoluteFilePath());
    QVERIFY2(QRegularExpression(QStringLiteral("^P-001-progress-\\d{8}-\\d{4}\\.pdf$"))
                 .match(QFileInfo(pdfPath).fileName())
                 .hasMatch(),
             qPrintable(pdfPath));
    QFile pdf(pdfPath);
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    QVERIFY(bytes.startsWith("%PDF"));
    const int pages = countOf(QString::fromLatin1(bytes),
                              QRegularExpression(QStringLiteral("/Type\\s*/Page(?!s)")));
    QVERIFY2(pages >= 1, qPrintable(QString::number(pages)));
    auto* message = page.findChild<QLabel*>(QStringLiteral("reports.message"));
    QVERIFY(message->text().contains(QDir::toNativeSeparators(pdfPath)));

    QTest::mouseClick(csvButton, Qt::LeftButton);
    QCOMPARE(exported.count(), 2);
    const QString csvPath = exported.last().at(0).toString();
    QVERIFY(csvPath.endsWith(QStringLiteral(".csv")));
    QFile csv(csvPath);
    QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines =
        QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3); // header + 2 sessions
    QVERIFY(message->text().contains(QDir::toNativeSeparators(csvPath)));

    // An export folder that cannot be created is reported, not a crash.
    QFile blocker(out.filePath(QStringLiteral("file")));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    page.setExportFolder(out.filePath(QStringLiteral("file/reports")));
    QVERIFY(page.exportPdf().isEmpty());
    QCOMPARE(exported.count(), 2);
    QVERIFY(message->text().contains(QStringLiteral("could not be created")));
}

void RecordsReportsTest::settingsStoreTheLanguageAndAnnounceIt() {
    QSettings().remove(QStringLiteral("ui/language"));
    MainWindow window;
    auto* page = new SettingsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Settings, page));
    auto* language = page->findChild<QComboBox*>(QStringLiteral("settings.language"));
    QVERIFY(language);
    QCOMPARE(language->currentData().toString(), QStringLiteral("en"));
    QSignalSpy changed(page, &SettingsPage::languageChanged);
    language->setCurrentIndex(language->findData(QStringLiteral("ar")));
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.first().at(0).toString(), QStringLiteral("ar"));
    QCOMPARE(QSettings().value(QStringLiteral("ui/language")).toString(), QStringLiteral("ar"));
    // A language change event re-translates without announcing the language again.
    QEvent change(QEvent::LanguageChange);
    QApplication::sendEvent(page, &change);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(page->findChild<QPushButton*>(QStringLiteral("settings.refreshDevices"))->text(),
             QStringLiteral("Refresh"));
    // A new page reads the stored choice.
    SettingsPage again;
    QCOMPARE(again.findChild<QComboBox*>(QStringLiteral("settings.language"))->currentData(),
             QVariant(QStringLiteral("ar")));

    auto* tabs = page->findChild<QTabWidget*>(QStringLiteral("settings.tabs"));
    for (int i = 0; i < tabs->count(); ++i) {
        tabs->setCurrentIndex(i);
        QApplication::processEvents();
        const QStringList small = tooSmallForTouch(window);
        QVERIFY2(small.isEmpty(), qPrintable(small.join(QStringLiteral(", "))));
    }
    tabs->setCurrentIndex(3);
    keepScreenshots(window, QStringLiteral("settings_language"));
}

void RecordsReportsTest::settingsRefuseAnInvalidDatabaseLocation() {
    QSettings().setValue(QStringLiteral("database/location"), QStringLiteral("/srv/nh.sqlite"));
    MainWindow window;
    auto* page = new SettingsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Settings, page));
    page->findChild<QTabWidget*>(QStringLiteral("settings.tabs"))->setCurrentIndex(2);
    auto* edit = page->findChild<QLineEdit*>(QStringLiteral("settings.databaseLocation"));
    auto* apply = page->findChild<QPushButton*>(QStringLiteral("settings.databaseApply"));
    auto* message = page->findChild<QLabel*>(QStringLiteral("settings.databaseMessage"));
    QVERIFY(edit && apply && message);
    QCOMPARE(edit->text(), QStringLiteral("/srv/nh.sqlite"));
    QSignalSpy changed(page, &SettingsPage::databaseLocationChanged);

    const auto tryLocation = [&](const QString& text) {
        edit->clear();
        QTest::keyClicks(edit, text);
        QTest::mouseClick(apply, Qt::LeftButton);
    };
    tryLocation(QStringLiteral("mysql://nh@db.clinic/neurohand"));
    QCOMPARE(message->text(),
             QStringLiteral("A database URL must start with postgresql:// or postgres://."));
    keepScreenshots(window, QStringLiteral("settings_database_refused"));
    tryLocation(QString());
    QCOMPARE(message->text(),
             QStringLiteral("Enter the path of a SQLite file or a PostgreSQL URL."));
    tryLocation(QStringLiteral("records/nh.sqlite"));
    QVERIFY(message->text().startsWith(QStringLiteral("Give the full path")));
    tryLocation(QStringLiteral("postgresql://nh@/neurohand"));
    QVERIFY(message->text().contains(QStringLiteral("server name")));
    tryLocation(QStringLiteral("postgres://nh@db.clinic"));
    QVERIFY(message->text().contains(QStringLiteral("names no database")));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(QSettings().value(QStringLiteral("database/location")).toString(),
             QStringLiteral("/srv/nh.sqlite"));

    tryLocation(QStringLiteral("postgresql://nh@db.clinic:5432/neurohand"));
    QCOMPARE(changed.count(), 1);
    QCOMPARE(QSettings().value(QStringLiteral("database/location")).toString(),
             QStringLiteral("postgresql://nh@db.clinic:5432/neurohand"));
    QVERIFY(message->text().contains(QStringLiteral("next start")));
    keepScreenshots(window, QStringLiteral("settings_database"));
    tryLocation(QStringLiteral("/home/therapist/neurohand.sqlite"));
    QCOMPARE(changed.count(), 2);
    QCOMPARE(changed.last().at(0).toString(), QStringLiteral("/home/therapist/neurohand.sqlite"));
}

void RecordsReportsTest::settingsStoreADatabaseLocationOnlyWhenTheApproverAgrees() {
    QSettings().setValue(QStringLiteral("database/location"), QStringLiteral("/srv/nh.sqlite"));
    MainWindow window;
    auto* page = new SettingsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Settings, page));
    page->findChild<QTabWidget*>(QStringLiteral("settings.tabs"))->setCurrentIndex(2);
    auto* edit = page->findChild<QLineEdit*>(QStringLiteral("settings.databaseLocation"));
    auto* apply = page->findChild<QPushButton*>(QStringLiteral("settings.databaseApply"));
    auto* message = page->findChild<QLabel*>(QStringLiteral("settings.databaseMessage"));
    QVERIFY(edit && apply && message);
    QSignalSpy changed(page, &SettingsPage::databaseLocationChanged);
    // The composition root answers later, from the database worker: here, from the event loop.
    QStringList asked;
    std::optional<Result<void>> answer;
    page->setDatabaseLocationApprover(
        [&](const QString& from, const QString& to, std::function<void(Result<void>)> reply) {
            asked << from << to;
            QTimer::singleShot(0, page, [reply, result = *answer] { reply(result); });
        });

    answer = std::unexpected(Error{ErrorCode::Safety, "permission denied"});
    edit->clear();
    QTest::keyClicks(edit, QStringLiteral("/home/therapist/neurohand.sqlite"));
    QTest::mouseClick(apply, Qt::LeftButton);
    QCOMPARE(asked, (QStringList{QStringLiteral("/srv/nh.sqlite"),
                                 QStringLiteral("/home/therapist/neurohand.sqlite")}));
    QTRY_VERIFY(message->text().contains(QStringLiteral("only an administrator")));
    QVERIFY(apply->isEnabled());
    QCOMPARE(changed.count(), 0);
    QCOMPARE(QSettings().value(QStringLiteral("database/location")).toString(),
             QStringLiteral("/srv/nh.sqlite"));

    answer = Result<void>{};
    QTest::mouseClick(apply, Qt::LeftButton);
    QTRY_COMPARE(changed.count(), 1);
    QCOMPARE(QSettings().value(QStringLiteral("database/location")).toString(),
             QStringLiteral("/home/therapist/neurohand.sqlite"));
    QVERIFY(message->text().contains(QStringLiteral("next start")));
}

void RecordsReportsTest::settingsListDetectedDevicesOrSayNoneWasFound() {
    MainWindow window;
    auto* page = new SettingsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Settings, page));
    auto* noHeadset = page->findChild<QLabel*>(QStringLiteral("settings.noHeadset"));
    auto* headsets = page->findChild<QListWidget*>(QStringLiteral("settings.headsets"));
    auto* ports = page->findChild<QListWidget*>(QStringLiteral("settings.serialPorts"));
    auto* noPort = page->findChild<QLabel*>(QStringLiteral("settings.noSerialPort"));
    QVERIFY(noHeadset && headsets && ports && noPort);
    page->setDetectedHeadsets({});
    page->setSerialPorts({});
    QVERIFY(noHeadset->isVisible());
    QVERIFY(!headsets->isVisible());
    QCOMPARE(noHeadset->text(), QStringLiteral("No headset found: plug in the EPOC+ dongle or use "
                                               "the simulated headset"));
    QVERIFY(noPort->isVisible());
    keepScreenshots(window, QStringLiteral("settings_devices_none"));

    QSignalSpy refresh(page, &SettingsPage::refreshDevicesRequested);
    QTest::mouseClick(page->findChild<QPushButton*>(QStringLiteral("settings.refreshDevices")),
                      Qt::LeftButton);
    QCOMPARE(refresh.count(), 1);
    page->setDetectedHeadsets(
        {{QStringLiteral("simulated"), QStringLiteral("Simulated EPOC+ (demo)")},
         {QStringLiteral("epoc-hid:SN20161234"),
          QStringLiteral("EEG Signals (USB dongle SN20161234)")},
         {QStringLiteral("cortex"), QStringLiteral("Emotiv Cortex service")}});
    page->setSerialPorts({QStringLiteral("/dev/ttyACM0"), QStringLiteral("/dev/ttyUSB0")});
    QVERIFY(!noHeadset->isVisible());
    QVERIFY(headsets->isVisible());
    QCOMPARE(headsets->count(), 3);
    QCOMPARE(headsets->item(1)->text(), QStringLiteral("EEG Signals (USB dongle SN20161234)"));
    QCOMPARE(headsets->item(1)->data(Qt::UserRole).toString(),
             QStringLiteral("epoc-hid:SN20161234"));
    QCOMPARE(ports->count(), 2);
    QCOMPARE(ports->item(0)->data(Qt::UserRole).toString(), QStringLiteral("/dev/ttyACM0"));
    // Shown in a left-to-right embedding (LRE … PDF): a path keeps its order under Arabic.
    QCOMPARE(ports->item(0)->text(), QStringLiteral("\u202A/dev/ttyACM0\u202C"));
    QVERIFY(ports->isVisible());
    page->setBundlePath(QStringLiteral("/usr/share/neurohand/models/default"));
    page->setBundleInfo(QStringLiteral("NeuroHand CAE + AdaBoost 1.0, test accuracy 0.87"));
    keepScreenshots(window, QStringLiteral("settings_devices"));
    page->findChild<QTabWidget*>(QStringLiteral("settings.tabs"))->setCurrentIndex(1);
    QCOMPARE(page->findChild<QLabel*>(QStringLiteral("settings.bundleInfo"))->text(),
             QStringLiteral("NeuroHand CAE + AdaBoost 1.0, test accuracy 0.87"));
    keepScreenshots(window, QStringLiteral("settings_bundle"));

    // Choose…: the folder picked in the dialog is shown and announced.
    QTemporaryDir bundle;
    QVERIFY(bundle.isValid());
    QSignalSpy chosen(page, &SettingsPage::bundleChosen);
    QTest::mouseClick(page->findChild<QPushButton*>(QStringLiteral("settings.chooseBundle")),
                      Qt::LeftButton);
    // The picker does not block: the page keeps its event loop while it is open.
    QCOMPARE(chosen.count(), 0);
    const QString problem = neurohand::test::chooseFolderInPicker(*page, bundle.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(QDir(chosen.first().at(0).toString()), QDir(bundle.path()));
    QCOMPARE(QDir(page->findChild<QLabel*>(QStringLiteral("settings.bundlePath"))->text()),
             QDir(bundle.path()));
}

void RecordsReportsTest::settingsMirrorUnderRightToLeft() {
    SettingsPage page;
    page.resize(854, 550);
    page.setLayoutDirection(Qt::RightToLeft);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    auto* refresh = page.findChild<QPushButton*>(QStringLiteral("settings.refreshDevices"));
    // The leading edge is on the right: the Refresh button sits in the right half.
    const QPoint refreshAt = refresh->mapTo(&page, QPoint(0, 0));
    QVERIFY2(refreshAt.x() > page.width() / 2, qPrintable(QString::number(refreshAt.x())));
    page.setLayoutDirection(Qt::LeftToRight);
    QApplication::processEvents();
    QTRY_VERIFY(refresh->mapTo(&page, QPoint(0, 0)).x() < page.width() / 2);
}

void RecordsReportsTest::settingsRunTheSelfTestAndShowItsResultInPlainWords() {
    using Line = neurohand::ui::SelfTestLine;
    MainWindow window;
    auto* page = new SettingsPage;
    QVERIFY(showInWindow(window, MainWindow::Page::Settings, page));
    window.resize(1024, 600);
    auto* tabs = page->findChild<QTabWidget*>(QStringLiteral("settings.tabs"));
    QVERIFY(tabs != nullptr);
    tabs->setCurrentIndex(tabs->count() - 1);
    QCOMPARE(tabs->tabText(tabs->currentIndex()), QStringLiteral("Self-test"));
    auto* run = page->findChild<QPushButton*>(QStringLiteral("settings.selfTest"));
    auto* result = page->findChild<QLabel*>(QStringLiteral("settings.selfTestResult"));
    QVERIFY(run && result);
    QTRY_VERIFY(run->isVisible());
    QSignalSpy requested(page, &SettingsPage::selfTestRequested);
    QTest::mouseClick(run, Qt::LeftButton);
    QCOMPARE(requested.count(), 1);

    // What the composition root does next: running, then the measured lines.
    page->showSelfTestRunning();
    QVERIFY(!run->isEnabled());
    QVERIFY(result->text().startsWith(QStringLiteral("Measuring")));
    const QList<Line> lines = {{Line::Kind::Preprocessing, Line::Status::Pass, 1.4, 1.4, 10.0},
                               {Line::Kind::Decision, Line::Status::Pass, 2.3, 1.1, 5.0},
                               {Line::Kind::DatabaseWrite, Line::Status::Fail, 80.0, 60.0, 50.0},
                               {Line::Kind::HandRoundTrip, Line::Status::Skipped, 0.0, 0.0, 50.0},
                               {Line::Kind::LinkTimer, Line::Status::Pass, 4.6, 0.1, 100.0},
                               {Line::Kind::Screen, Line::Status::Pass, 11.6, 3.2, 25.0}};
    page->showSelfTestResult(lines, false, QStringLiteral("Not in the audit log: test."));
    QVERIFY(run->isEnabled());
    const QStringList shown = result->text().split(QLatin1Char('\n'));
    QCOMPARE(shown.size(), 8);
    QCOMPARE(shown.at(1), QStringLiteral("Decision time: 1.1 ms typically, 2.3 ms or less for "
                                         "95 % of decisions (limit 5.0 ms): OK"));
    QVERIFY2(shown.at(2).endsWith(QStringLiteral("(limit 50 ms): too slow")),
             qPrintable(shown.at(2)));
    QCOMPARE(shown.at(3), QStringLiteral("The hand's reply: not tested, no hand is connected to "
                                         "this station."));
    QCOMPARE(shown.at(4), QStringLiteral("The hand's safety signal: 0.1 ms late typically, 4.6 "
                                         "ms at worst (limit 100 ms; the hand relaxes after 250 "
                                         "ms without it): OK"));
    QVERIFY2(shown.at(5).startsWith(QStringLiteral("Therapy screen: 12 % of one processor core")),
             qPrintable(shown.at(5)));
    QVERIFY(shown.at(6).startsWith(QStringLiteral("This station does not meet every limit")));
    QCOMPARE(shown.at(7), QStringLiteral("Not in the audit log: test."));
    // Every line is readable at 1024x600: the result lies inside the page.
    QApplication::processEvents();
    const QRect inPage(result->mapTo(page, QPoint(0, 0)), result->size());
    QVERIFY2(page->rect().contains(inPage), qPrintable(QStringLiteral("%1,%2 %3x%4")
                                                           .arg(inPage.x())
                                                           .arg(inPage.y())
                                                           .arg(inPage.width())
                                                           .arg(inPage.height())));
    QVERIFY(result->heightForWidth(result->width()) <= result->height());
    keepScreenshots(window, QStringLiteral("settings_selftest"));
}

void RecordsReportsTest::selfTestShowsTheTherapyScreenAndMeasuresItsFrames() {
    neurohand::ui::TherapyScreenProbe probe;
    QSignalSpy finished(&probe, &neurohand::ui::TherapyScreenProbe::finished);
    probe.start(1.5, QSize(1024, 600));
    QVERIFY(probe.running());
    QVERIFY(probe.page()->isVisible());
    QCOMPARE(probe.page()->size(), QSize(1024, 600));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
    QVERIFY(!probe.running());
    const auto result = finished.first().at(0).value<neurohand::ui::ScreenProbeResult>();
    // The traces were drawn and the GUI thread's time was counted; how much is the station's
    // business (the self-test compares it with its budget), not this test's.
    QVERIFY(result.frames > 0);
    QVERIFY(result.cpuPercent > 0.0);
    QVERIFY(result.frameP95Ms >= result.frameP50Ms);
    QVERIFY(result.seconds >= 1.5);
}

void RecordsReportsTest::detectionOffersTheSimulatedHeadsetCortexOnlyWhereItRunsAndNoReplay() {
    const auto headsets = neurohand::app::detectHeadsets();
    QVERIFY(!headsets.isEmpty());
    QCOMPARE(headsets.first().key, QStringLiteral("simulated"));
    QCOMPARE(headsets.first().label, QStringLiteral("Simulated EPOC+ (demo)"));
    // Emotiv ships the Cortex service for Windows and macOS only: elsewhere it is not offered.
#if defined(Q_OS_WIN) || defined(Q_OS_MACOS)
    QVERIFY(neurohand::app::cortexCanRunHere());
    QCOMPARE(headsets.last().key, QStringLiteral("cortex"));
    QVERIFY(headsets.last().label.contains(QStringLiteral("Emotiv app")));
    const int dongles = static_cast<int>(headsets.size()) - 1;
#else
    QVERIFY(!neurohand::app::cortexCanRunHere());
    const int dongles = static_cast<int>(headsets.size());
#endif
    QStringList keys;
    for (int i = 0; i < headsets.size(); ++i) {
        keys << headsets[i].key;
        QVERIFY(!headsets[i].key.startsWith(QStringLiteral("replay")));
        QVERIFY2(headsets[i].key != QLatin1String("cortex") || neurohand::app::cortexCanRunHere(),
                 qPrintable(headsets[i].label));
        if (i > 0 && i < dongles) {
            QVERIFY2(headsets[i].key.startsWith(QStringLiteral("epoc-hid")),
                     qPrintable(headsets[i].key));
        }
    }
    QCOMPARE(keys.removeDuplicates(), 0);
    // Serial ports: what Qt sees, as device paths, sorted and without duplicates.
    const QStringList ports = neurohand::app::detectSerialPorts();
    QStringList sorted = ports;
    sorted.sort();
    QCOMPARE(ports, sorted);
    for (const QString& port : ports) {
        QVERIFY2(port.startsWith(QStringLiteral("/dev/")), qPrintable(port));
    }
}

void RecordsReportsTest::countsUseTheLanguagesPluralForms() {
    using neurohand::ui::ReportsPage;
    // English (installed in main): singular and plural.
    QCOMPARE(ReportsPage::tr("%Ln session(s)", nullptr, 1), QStringLiteral("1 session"));
    QCOMPARE(ReportsPage::tr("%Ln session(s)", nullptr, 2), QStringLiteral("2 sessions"));
    QCOMPARE(ReportsPage::tr("%Ln trial(s)", nullptr, 1), QStringLiteral("1 trial"));
    // Arabic has a dual and a form for 3 to 10; German has two forms.
    QTranslator arabic;
    QVERIFY(arabic.load(QStringLiteral("neurohand_ar"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&arabic);
    QCOMPARE(ReportsPage::tr("%Ln session(s)", nullptr, 1), QStringLiteral("جلسة واحدة"));
    QCOMPARE(ReportsPage::tr("%Ln session(s)", nullptr, 2), QStringLiteral("جلستان"));
    QVERIFY(ReportsPage::tr("%Ln session(s)", nullptr, 5).endsWith(QStringLiteral(" جلسات")));
    QVERIFY(ReportsPage::tr("%Ln session(s)", nullptr, 12).endsWith(QStringLiteral(" جلسة")));
    QCoreApplication::removeTranslator(&arabic);
    QTranslator german;
    QVERIFY(german.load(QStringLiteral("neurohand_de"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&german);
    QCOMPARE(ReportsPage::tr("%Ln trial(s)", nullptr, 1), QStringLiteral("1 Durchgang"));
    QCOMPARE(ReportsPage::tr("%Ln trial(s)", nullptr, 3), QStringLiteral("3 Durchgänge"));
    QCoreApplication::removeTranslator(&german);
    QCOMPARE(ReportsPage::tr("%Ln trial(s)", nullptr, 3), QStringLiteral("3 trials"));
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QTemporaryDir settingsDir;
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    QCoreApplication::setOrganizationName(QStringLiteral("NeuroHandTest"));
    QTranslator english;
    if (!neurohand::test::installEnglishCatalogue(english)) {
        qCritical("the English catalogue :/i18n/neurohand_en.qm is missing");
        return 1;
    }
    QCoreApplication::setApplicationName(QStringLiteral("records-reports-test"));
    // Settings go to a throw-away folder, never the user's.
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
    // What the composition root publishes (app_paths.h), as the settings page shows it.
    app.setProperty("neurohandDataDir", QStringLiteral("/home/therapist/.local/share/NeuroHand"));
    app.setProperty("neurohandDatabase",
                    QStringLiteral("/home/therapist/.local/share/NeuroHand/neurohand.sqlite"));
    app.setProperty("neurohandLogFile",
                    QStringLiteral("/home/therapist/.local/share/NeuroHand/neurohand.log"));
    RecordsReportsTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "records_reports_test.moc"
