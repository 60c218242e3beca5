// SPDX-License-Identifier: GPL-3.0-or-later
// The pages before a session: login (and first run), patients, session setup. Each test opens a
// real SQLite file in a temporary folder through DatabaseWorker, drives the real widgets with
// QTest and checks what reached the database. main() runs every test twice: left-to-right and
// right-to-left.
#include "page_test_support.h"

#include <neurohand/db/accounts.h>
#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>
#include <neurohand/ui/first_run_page.h>
#include <neurohand/ui/login_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/patients_page.h>
#include <neurohand/ui/session_setup_page.h>

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QLoggingCategory>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using neurohand::Result;
using neurohand::db::AccountPolicy;
using neurohand::db::AccountService;
using neurohand::db::Actor;
using neurohand::db::AffectedHand;
using neurohand::db::AuditEntry;
using neurohand::db::AuditLogRepository;
using neurohand::db::Connection;
using neurohand::db::DatabaseWorker;
using neurohand::db::PasswordHashing;
using neurohand::db::Patient;
using neurohand::db::PatientInput;
using neurohand::db::PatientRepository;
using neurohand::db::Role;
using neurohand::db::Therapist;
using neurohand::ui::FirstRunPage;
using neurohand::ui::LoginPage;
using neurohand::ui::PatientsPage;
using neurohand::ui::SessionSetup;
using neurohand::ui::SessionSetupPage;
using neurohand::ui::SourceChoice;
using neurohand::ui::TherapyMode;

using neurohand::test::child;
using neurohand::test::typeInto;

namespace {

const QString kAdminPassword = QStringLiteral("correct-horse-7");

QString screenshotSuffix() {
    return QGuiApplication::layoutDirection() == Qt::RightToLeft ? QStringLiteral("_rtl")
                                                                 : QString();
}

// With NEUROHAND_SCREENSHOT_DIR set, saves the page at the screen size (1024×600) and at the
// size it gets inside the main window's page area (854×544), for people to look at.
void keepScreenshot(QWidget& page, const QString& name) {
    const QString dir = qEnvironmentVariable("NEUROHAND_SCREENSHOT_DIR");
    if (dir.isEmpty()) {
        return;
    }
    const QSize original = page.size();
    for (const QSize size : {QSize(1024, 600), QSize(854, 544)}) {
        page.resize(size);
        QCoreApplication::processEvents();
        const QString file =
            QStringLiteral("%1/%2%3%4.png")
                .arg(dir, name, size.width() == 1024 ? QString() : QStringLiteral("_inwindow"),
                     screenshotSuffix());
        page.grab().save(file);
    }
    page.resize(original);
}

void click(QAbstractButton* button) {
    QVERIFY(button != nullptr);
    QVERIFY2(button->isEnabled(), qPrintable(button->objectName()));
    QTest::mouseClick(button, Qt::LeftButton);
}

/// One database per test: a SQLite file in a temporary folder, opened by the worker thread.
struct Records {
    QTemporaryDir dir;
    std::unique_ptr<DatabaseWorker> worker;

    Records() {
        auto started = DatabaseWorker::start(dir.filePath(QStringLiteral("records.sqlite")));
        if (started) {
            worker = std::move(*started);
        } else {
            qWarning("%s", started.error().detail.c_str());
        }
    }

    template <class T>
    Result<T> run(std::function<Result<T>(const Connection&)> work) {
        return worker->submit<T>(std::move(work)).get();
    }

    Result<Therapist> createAdmin() {
        return run<Therapist>([](const Connection& c) {
            AccountPolicy policy;
            policy.hashing = PasswordHashing::minimal();
            return AccountService(c, policy).createFirstAdministrator(
                QStringLiteral("admin"), QStringLiteral("Ada Admin"), kAdminPassword);
        });
    }

    Result<std::vector<AuditEntry>> audit(const QString& entity) {
        return run<std::vector<AuditEntry>>(
            [entity](const Connection& c) { return AuditLogRepository(c).recent(100, entity); });
    }

    Result<std::vector<Patient>> patients() {
        return run<std::vector<Patient>>(
            [](const Connection& c) { return PatientRepository(c).list(); });
    }

    Result<Patient> addPatient(const QString& code, const QString& name, int birthYear) {
        return run<Patient>([code, name, birthYear](const Connection& c) {
            PatientInput input;
            input.code = code;
            input.name = name;
            input.birthYear = birthYear;
            return PatientRepository(c).create(Actor::system(QStringLiteral("test")), input);
        });
    }
};

/// The first administrator, created in `records`, as the actor of the patients page.
Actor adminActor(Records& records) {
    auto admin = records.createAdmin();
    if (!admin) {
        qWarning("%s", admin.error().detail.c_str());
        return {};
    }
    return Actor::fromTherapist(*admin);
}

// Every visible button (and input) must be at least 48 px high for a finger.
void verifyTouchSized(QWidget& page) {
    int checked = 0;
    for (QWidget* widget : page.findChildren<QWidget*>()) {
        const bool target = qobject_cast<QAbstractButton*>(widget) != nullptr ||
                            qobject_cast<QLineEdit*>(widget) != nullptr ||
                            qobject_cast<QComboBox*>(widget) != nullptr ||
                            qobject_cast<QAbstractSpinBox*>(widget) != nullptr;
        if (!target || !widget->isVisibleTo(&page) || widget->parent() == nullptr) {
            continue;
        }
        // The line edit inside a spin box or combo box is sized by its owner.
        if (qobject_cast<QAbstractSpinBox*>(widget->parentWidget()) != nullptr ||
            qobject_cast<QComboBox*>(widget->parentWidget()) != nullptr) {
            continue;
        }
        // The table's header buttons are not touch targets.
        if (widget->inherits("QTableCornerButton")) {
            continue;
        }
        QVERIFY2(widget->height() >= 48,
                 qPrintable(QStringLiteral("%1 (%2) is %3 px high")
                                .arg(widget->objectName(),
                                     QLatin1String(widget->metaObject()->className()))
                                .arg(widget->height())));
        ++checked;
    }
    QVERIFY(checked > 0);
}

/// The named primary actions of `page` are there, visible, and at least 64 px high.
void verifyPrimaryActions(QWidget& page, const QStringList& names) {
    QCoreApplication::processEvents(); // the layout has placed them
    for (const QString& name : names) {
        auto* button = page.findChild<QAbstractButton*>(name);
        QVERIFY2(button != nullptr && button->isVisible(), qPrintable(name));
    }
    const QStringList low = neurohand::test::lowPrimaryActions(page, names);
    QVERIFY2(low.isEmpty(), qPrintable(low.join(QStringLiteral(", "))));
}

} // namespace

class StartPagesTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void init();
    void firstRunCreatesTheAdministratorAndLogsIn();
    void firstRunRefusesDifferingOrShortPasswords();
    void wrongPasswordShowsTheErrorAndDoesNotEmit();
    void repeatedFailuresShowTheLockOutWithTheTime();
    void patientCreatedThroughTheFormIsListedStoredAndAudited();
    void invalidBirthYearShowsTheFieldsMessageAndStoresNothing();
    void duplicateCodeFromTheDatabaseIsShownAtTheCodeField();
    void editingAPatientUpdatesTheRecord();
    void searchFiltersByCodeOrName();
    void startSessionNeedsASelectedPatient();
    void setupPageEmitsTheChosenValues();
    void setupPageBlocksContinueOnABundleError();
    void setupPageRestoresTheLastChoices();
    void setupPageChoosesABundleFolderWithoutBlocking();
    void firstRunDevicesTestTheHandAndFinish();
    void everyPageHasTouchSizedTargets();
};

void StartPagesTest::init() {
    QSettings().clear();
}

void StartPagesTest::firstRunCreatesTheAdministratorAndLogsIn() {
    Records records;
    QVERIFY(records.worker);
    LoginPage page;
    page.resize(1024, 600);
    page.setDatabase(records.worker.get());
    page.setPasswordHashing(PasswordHashing::minimal());
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.refresh();
    QTRY_COMPARE(page.mode(), LoginPage::Mode::FirstRun);
    QVERIFY(child<QWidget>(page, "firstRun.username")->isVisible());
    QVERIFY(!child<QWidget>(page, "login.username")->isVisible());
    QCOMPARE(child<QLabel>(page, "login.subtitle")->text(),
             LoginPage::tr("Create the administrator account"));
    keepScreenshot(page, QStringLiteral("login_first_run"));

    QSignalSpy loggedIn(&page, &LoginPage::loggedIn);
    QSignalSpy created(&page, &LoginPage::firstAdministratorCreated);
    typeInto(child<QLineEdit>(page, "firstRun.username"), QStringLiteral("admin"));
    typeInto(child<QLineEdit>(page, "firstRun.displayName"), QStringLiteral("Ada Admin"));
    typeInto(child<QLineEdit>(page, "firstRun.password"), kAdminPassword);
    typeInto(child<QLineEdit>(page, "firstRun.repeatPassword"), kAdminPassword);
    QCOMPARE(child<QLineEdit>(page, "firstRun.password")->echoMode(), QLineEdit::Password);
    click(child<QPushButton>(page, "firstRun.create"));
    QTRY_COMPARE(loggedIn.count(), 1);
    const auto therapist = loggedIn.at(0).at(0).value<Therapist>();
    QCOMPARE(therapist.username, QStringLiteral("admin"));
    QCOMPARE(therapist.displayName, QStringLiteral("Ada Admin"));
    QCOMPARE(therapist.role, Role::Administrator);
    QVERIFY(therapist.id > 0);
    QCOMPARE(created.count(), 1);
    QCOMPARE(created.at(0).at(0).value<Therapist>().id, therapist.id);
    QCOMPARE(page.mode(), LoginPage::Mode::Login);
    QCOMPARE(child<QLineEdit>(page, "firstRun.password")->text(), QString());

    // Stored as administrator, created by the first-run actor, and logged in once.
    auto stored = records.run<std::optional<Therapist>>(
        [](const Connection& c) { return AccountService(c).find(QStringLiteral("admin")); });
    QVERIFY(stored && stored->has_value());
    QCOMPARE((*stored)->role, Role::Administrator);
    auto audit = records.audit(QStringLiteral("therapists"));
    QVERIFY(audit);
    QStringList actions;
    for (const AuditEntry& entry : *audit) {
        actions << entry.action + QLatin1Char('/') + entry.actor;
    }
    QVERIFY2(actions.contains(QStringLiteral("create/system:first-run")),
             qPrintable(actions.join(QLatin1Char(' '))));
    QVERIFY2(actions.contains(QStringLiteral("login/admin")),
             qPrintable(actions.join(QLatin1Char(' '))));

    // The next start shows the login form.
    page.refresh();
    QTRY_COMPARE(page.mode(), LoginPage::Mode::Login);
}

void StartPagesTest::firstRunRefusesDifferingOrShortPasswords() {
    Records records;
    QVERIFY(records.worker);
    LoginPage page;
    page.setDatabase(records.worker.get());
    page.setPasswordHashing(PasswordHashing::minimal());
    page.show();
    page.refresh();
    QTRY_COMPARE(page.mode(), LoginPage::Mode::FirstRun);
    QSignalSpy loggedIn(&page, &LoginPage::loggedIn);
    auto* error = child<QLabel>(page, "login.error");

    typeInto(child<QLineEdit>(page, "firstRun.username"), QStringLiteral("admin"));
    typeInto(child<QLineEdit>(page, "firstRun.displayName"), QStringLiteral("Ada Admin"));
    typeInto(child<QLineEdit>(page, "firstRun.password"), kAdminPassword);
    typeInto(child<QLineEdit>(page, "firstRun.repeatPassword"), QStringLiteral("correct-horse-8"));
    QTest::keyClick(child<QLineEdit>(page, "firstRun.repeatPassword"), Qt::Key_Return);
    QCOMPARE(error->text(),
             LoginPage::tr("The two passwords differ. Type the same password twice."));

    typeInto(child<QLineEdit>(page, "firstRun.password"), QStringLiteral("short"));
    typeInto(child<QLineEdit>(page, "firstRun.repeatPassword"), QStringLiteral("short"));
    click(child<QPushButton>(page, "firstRun.create"));
    QCOMPARE(error->text(), LoginPage::tr("The password must have at least %1 characters.")
                                .arg(AccountPolicy{}.minPasswordLength));
    keepScreenshot(page, QStringLiteral("login_first_run_error"));

    // The service's own rule (password = username) comes back from the worker, translated.
    typeInto(child<QLineEdit>(page, "firstRun.username"), QStringLiteral("administrator"));
    typeInto(child<QLineEdit>(page, "firstRun.password"), QStringLiteral("administrator"));
    typeInto(child<QLineEdit>(page, "firstRun.repeatPassword"), QStringLiteral("administrator"));
    click(child<QPushButton>(page, "firstRun.create"));
    QTRY_VERIFY(!page.isBusy());
    QCOMPARE(error->text(), LoginPage::tr("The password must differ from the username."));
    QCOMPARE(loggedIn.count(), 0);
    auto needed = records.run<bool>(
        [](const Connection& c) { return AccountService(c).needsFirstAdministrator(); });
    QVERIFY(needed && *needed);
}

void StartPagesTest::wrongPasswordShowsTheErrorAndDoesNotEmit() {
    Records records;
    QVERIFY(records.worker);
    QVERIFY(records.createAdmin());
    LoginPage page;
    page.resize(1024, 600);
    page.setDatabase(records.worker.get());
    page.setPasswordHashing(PasswordHashing::minimal());
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.refresh();
    QTRY_COMPARE(page.mode(), LoginPage::Mode::Login);
    QSignalSpy loggedIn(&page, &LoginPage::loggedIn);
    auto* username = child<QLineEdit>(page, "login.username");
    auto* password = child<QLineEdit>(page, "login.password");
    auto* error = child<QLabel>(page, "login.error");
    QCOMPARE(password->echoMode(), QLineEdit::Password);

    // Wrong password, submitted with Enter.
    typeInto(username, QStringLiteral("admin"));
    typeInto(password, QStringLiteral("not-the-password"));
    QTest::keyClick(password, Qt::Key_Return);
    QVERIFY(page.isBusy());
    QVERIFY(!username->isEnabled()); // no second request while the first is checked
    QVERIFY(child<QWidget>(page, "login.busy")->isVisible());
    keepScreenshot(page, QStringLiteral("login_busy"));
    QTRY_VERIFY(!page.isBusy());
    const QString wrong = LoginPage::tr("Wrong username or password.");
    QCOMPARE(error->text(), wrong);
    QCOMPARE(password->text(), QString());
    keepScreenshot(page, QStringLiteral("login_wrong_password"));

    // An unknown user gets the very same text.
    typeInto(username, QStringLiteral("nobody"));
    typeInto(password, kAdminPassword);
    click(child<QPushButton>(page, "login.submit"));
    QTRY_VERIFY(!page.isBusy());
    QCOMPARE(error->text(), wrong);
    QCOMPARE(loggedIn.count(), 0);

    // The right password logs in.
    typeInto(username, QStringLiteral("admin"));
    typeInto(password, kAdminPassword);
    QTest::keyClick(password, Qt::Key_Enter);
    QSignalSpy created(&page, &LoginPage::firstAdministratorCreated);
    QTRY_COMPARE(loggedIn.count(), 1);
    QCOMPARE(loggedIn.at(0).at(0).value<Therapist>().username, QStringLiteral("admin"));
    QCOMPARE(error->text(), QString());
    QCOMPARE(created.count(), 0);

    auto audit = records.audit(QStringLiteral("therapists"));
    QVERIFY(audit);
    int failed = 0;
    for (const AuditEntry& entry : *audit) {
        failed += entry.action == QLatin1String("login-failed") ? 1 : 0;
    }
    QCOMPARE(failed, 2);
}

void StartPagesTest::repeatedFailuresShowTheLockOutWithTheTime() {
    Records records;
    QVERIFY(records.worker);
    QVERIFY(records.createAdmin());
    LoginPage page;
    AccountPolicy policy;
    policy.maxFailedLogins = 2;
    policy.lockout = std::chrono::minutes(10);
    page.setAccountPolicy(policy);
    page.setPasswordHashing(PasswordHashing::minimal());
    page.setDatabase(records.worker.get());
    page.show();
    page.refresh();
    QTRY_COMPARE(page.mode(), LoginPage::Mode::Login);
    QSignalSpy loggedIn(&page, &LoginPage::loggedIn);
    auto* password = child<QLineEdit>(page, "login.password");
    auto* error = child<QLabel>(page, "login.error");
    typeInto(child<QLineEdit>(page, "login.username"), QStringLiteral("admin"));
    for (int attempt = 0; attempt < 2; ++attempt) {
        typeInto(password, QStringLiteral("wrong-%1").arg(attempt));
        QTest::keyClick(password, Qt::Key_Return);
        QTRY_VERIFY(!page.isBusy());
    }
    // The lock time as the database holds it, in local time as the page shows it.
    auto stored = records.run<std::optional<Therapist>>(
        [](const Connection& c) { return AccountService(c).find(QStringLiteral("admin")); });
    QVERIFY(stored && stored->has_value());
    const QDateTime until = (*stored)->lockedUntil;
    QVERIFY(until.isValid());
    const QString shown = QLocale().toString(until.toLocalTime(), QLocale::ShortFormat);
    QVERIFY2(error->text().contains(shown),
             qPrintable(error->text() + QStringLiteral(" / ") + shown));
    QVERIFY(error->text().contains(QLatin1String("locked")));

    // Locked: even the right password is refused, with the time.
    typeInto(password, kAdminPassword);
    QTest::keyClick(password, Qt::Key_Return);
    QTRY_VERIFY(!page.isBusy());
    QCOMPARE(
        error->text(),
        LoginPage::tr("The account is locked after too many failed logins until %1.").arg(shown));
    QCOMPARE(loggedIn.count(), 0);
    keepScreenshot(page, QStringLiteral("login_locked"));
}

void StartPagesTest::patientCreatedThroughTheFormIsListedStoredAndAudited() {
    Records records;
    QVERIFY(records.worker);
    PatientsPage page;
    page.resize(1024, 600);
    page.setDatabase(records.worker.get());
    page.setActor(adminActor(records));
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.reload();
    QTRY_VERIFY(child<QLabel>(page, "patients.status")->text().contains(QLatin1String("New")));
    QSignalSpy saved(&page, &PatientsPage::patientSaved);
    QSignalSpy selected(&page, &PatientsPage::patientSelected);

    click(child<QPushButton>(page, "patients.new"));
    QVERIFY(page.isEditing());
    typeInto(child<QLineEdit>(page, "patientForm.code"), QStringLiteral("P-0042"));
    typeInto(child<QLineEdit>(page, "patientForm.name"), QStringLiteral("Karim Haddad"));
    typeInto(child<QLineEdit>(page, "patientForm.birthYear"), QStringLiteral("1956"));
    auto* hand = child<QComboBox>(page, "patientForm.affectedHand");
    hand->setFocus();
    QTest::keyClick(hand, Qt::Key_Up); // Right -> Left
    QCOMPARE(hand->currentText(), neurohand::ui::affectedHandName(AffectedHand::Left));
    click(child<QCheckBox>(page, "patientForm.strokeKnown"));
    auto* strokeDate = child<QWidget>(page, "patientForm.strokeDate");
    QVERIFY(strokeDate->isEnabled());
    const QDate stroke(2025, 3, 9);
    qobject_cast<QDateEdit*>(strokeDate)->setDate(stroke);
    keepScreenshot(page, QStringLiteral("patients_form"));
    click(child<QPushButton>(page, "patientForm.save"));
    QTRY_COMPARE(saved.count(), 1);
    QVERIFY(!page.isEditing());

    // In the list, selected...
    QTRY_COMPARE(page.model()->rowCount(), 1);
    auto shown = page.selectedPatient();
    QVERIFY(shown.has_value());
    QCOMPARE(shown->fields.code, QStringLiteral("P-0042"));
    QVERIFY(selected.count() >= 1);
    auto* table = child<QTableView>(page, "patients.table");
    QCOMPARE(table->model()->index(0, 1).data().toString(), QStringLiteral("Karim Haddad"));
    QCOMPARE(table->model()->index(0, 2).data().toInt(), 1956);
    QVERIFY(table->rowHeight(0) >= 48);
    keepScreenshot(page, QStringLiteral("patients_list"));

    // ...in the database...
    auto stored = records.run<std::optional<Patient>>([](const Connection& c) {
        return PatientRepository(c).findByCode(QStringLiteral("P-0042"));
    });
    QVERIFY(stored && stored->has_value());
    const Patient& patient = **stored;
    QCOMPARE(patient.fields.name, QStringLiteral("Karim Haddad"));
    QCOMPARE(patient.fields.birthYear, 1956);
    QCOMPARE(patient.fields.affectedHand, AffectedHand::Left);
    QCOMPARE(patient.fields.strokeDate, stroke);

    // ...and in the audit log, by the logged-in therapist.
    auto audit = records.audit(QStringLiteral("patients"));
    QVERIFY(audit);
    QCOMPARE(audit->size(), std::size_t{1});
    QCOMPARE(audit->front().action, QStringLiteral("create"));
    QCOMPARE(audit->front().actor, QStringLiteral("admin"));
    QCOMPARE(audit->front().entityId, std::optional(patient.id));
    QVERIFY(audit->front().afterJson.contains(QLatin1String("Karim Haddad")));
}

void StartPagesTest::invalidBirthYearShowsTheFieldsMessageAndStoresNothing() {
    Records records;
    QVERIFY(records.worker);
    PatientsPage page;
    page.resize(1024, 600);
    page.setDatabase(records.worker.get());
    page.setActor(adminActor(records));
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy saved(&page, &PatientsPage::patientSaved);
    click(child<QPushButton>(page, "patients.new"));
    typeInto(child<QLineEdit>(page, "patientForm.code"), QStringLiteral("P-7"));
    typeInto(child<QLineEdit>(page, "patientForm.name"), QStringLiteral("Old Patient"));
    typeInto(child<QLineEdit>(page, "patientForm.birthYear"), QStringLiteral("1850"));
    QTest::keyClick(child<QLineEdit>(page, "patientForm.birthYear"), Qt::Key_Return);

    auto* error = child<QLabel>(page, "patientForm.error.birthYear");
    QVERIFY(error->isVisible());
    // The repository's rule, after the field's label.
    QCOMPARE(
        error->text(),
        PatientsPage::tr("%1: %2").arg(
            PatientsPage::tr("Birth year"),
            QStringLiteral("1850 is not between 1900 and %1").arg(QDate::currentDate().year())));
    QVERIFY(!child<QLabel>(page, "patientForm.error.code")->isVisible());
    QVERIFY(!child<QLabel>(page, "patientForm.error.name")->isVisible());
    QVERIFY(page.isEditing());
    keepScreenshot(page, QStringLiteral("patients_form_error"));

    // Nothing stored (ask after a full worker round trip).
    auto patients = records.patients();
    QVERIFY(patients);
    QVERIFY(patients->empty());
    QCOMPARE(saved.count(), 0);

    // Fixed, it saves; the error disappears.
    typeInto(child<QLineEdit>(page, "patientForm.birthYear"), QStringLiteral("1950"));
    click(child<QPushButton>(page, "patientForm.save"));
    QTRY_COMPARE(saved.count(), 1);
    QVERIFY(!error->isVisibleTo(&page));
    patients = records.patients();
    QVERIFY(patients);
    QCOMPARE(patients->size(), std::size_t{1});
}

void StartPagesTest::duplicateCodeFromTheDatabaseIsShownAtTheCodeField() {
    Records records;
    QVERIFY(records.worker);
    QVERIFY(records.addPatient(QStringLiteral("P-1"), QStringLiteral("First"), 1960));
    PatientsPage page;
    page.setDatabase(records.worker.get());
    page.setActor(adminActor(records));
    page.show();
    click(child<QPushButton>(page, "patients.new"));
    typeInto(child<QLineEdit>(page, "patientForm.code"), QStringLiteral("P-1"));
    typeInto(child<QLineEdit>(page, "patientForm.name"), QStringLiteral("Second"));
    typeInto(child<QLineEdit>(page, "patientForm.birthYear"), QStringLiteral("1970"));
    click(child<QPushButton>(page, "patientForm.save"));
    auto* error = child<QLabel>(page, "patientForm.error.code");
    QTRY_VERIFY(error->isVisible());
    QVERIFY2(error->text().contains(QLatin1String("already exists")), qPrintable(error->text()));
    QVERIFY(page.isEditing());
    auto patients = records.patients();
    QVERIFY(patients);
    QCOMPARE(patients->size(), std::size_t{1});
}

void StartPagesTest::editingAPatientUpdatesTheRecord() {
    Records records;
    QVERIFY(records.worker);
    auto created = records.addPatient(QStringLiteral("P-5"), QStringLiteral("Lena Vogel"), 1948);
    QVERIFY(created);
    PatientsPage page;
    page.resize(1024, 600);
    page.setDatabase(records.worker.get());
    page.setActor(adminActor(records));
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.reload();
    QTRY_COMPARE(page.visibleRowCount(), 1);
    QVERIFY(!child<QPushButton>(page, "patients.edit")->isEnabled());
    auto* table = child<QTableView>(page, "patients.table");
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
                      table->visualRect(table->model()->index(0, 1)).center());
    QVERIFY(page.selectedPatient().has_value());
    click(child<QPushButton>(page, "patients.edit"));
    QVERIFY(page.isEditing());
    auto* name = child<QLineEdit>(page, "patientForm.name");
    QCOMPARE(name->text(), QStringLiteral("Lena Vogel"));
    QCOMPARE(child<QLineEdit>(page, "patientForm.birthYear")->text(), QStringLiteral("1948"));
    typeInto(name, QStringLiteral("Lena Vogel-Brandt"));
    click(child<QPushButton>(page, "patientForm.save"));
    QTRY_COMPARE(page.model()->rowCount(), 1);
    QTRY_COMPARE(table->model()->index(0, 1).data().toString(),
                 QStringLiteral("Lena Vogel-Brandt"));

    auto stored = records.run<std::optional<Patient>>(
        [id = created->id](const Connection& c) { return PatientRepository(c).findById(id); });
    QVERIFY(stored && stored->has_value());
    QCOMPARE((*stored)->fields.name, QStringLiteral("Lena Vogel-Brandt"));
    auto audit = records.audit(QStringLiteral("patients"));
    QVERIFY(audit);
    QCOMPARE(audit->front().action, QStringLiteral("update"));
    QCOMPARE(audit->front().actor, QStringLiteral("admin"));
    QVERIFY(audit->front().beforeJson.contains(QLatin1String("\"Lena Vogel\"")));
}

void StartPagesTest::searchFiltersByCodeOrName() {
    Records records;
    QVERIFY(records.worker);
    QVERIFY(records.addPatient(QStringLiteral("A-100"), QStringLiteral("Jana Müller"), 1950));
    QVERIFY(records.addPatient(QStringLiteral("A-200"), QStringLiteral("Omar Said"), 1962));
    QVERIFY(records.addPatient(QStringLiteral("B-300"), QStringLiteral("Petra Amsel"), 1971));
    PatientsPage page;
    page.resize(1024, 600);
    page.setDatabase(records.worker.get());
    page.setActor(adminActor(records));
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.reload();
    QTRY_COMPARE(page.visibleRowCount(), 3);
    auto* search = child<QLineEdit>(page, "patients.search");
    auto* table = child<QTableView>(page, "patients.table");

    QTest::keyClicks(search, QStringLiteral("a-"));
    QCOMPARE(page.visibleRowCount(), 2); // code, case-insensitive
    QTest::keyClicks(search, QStringLiteral("2"));
    QCOMPARE(page.visibleRowCount(), 1);
    QCOMPARE(table->model()->index(0, 0).data().toString(), QStringLiteral("A-200"));

    typeInto(search, QStringLiteral("jana m"));
    QCOMPARE(page.visibleRowCount(), 1); // name
    QCOMPARE(table->model()->index(0, 1).data().toString(), QStringLiteral("Jana Müller"));
    keepScreenshot(page, QStringLiteral("patients_search"));

    typeInto(search, QStringLiteral("Ams"));
    QCOMPARE(page.visibleRowCount(), 1);
    QCOMPARE(table->model()->index(0, 0).data().toString(), QStringLiteral("B-300"));
    typeInto(search, QStringLiteral("1962")); // birth year is not searched
    QCOMPARE(page.visibleRowCount(), 0);
    search->clear();
    QCOMPARE(page.visibleRowCount(), 3);
}

void StartPagesTest::startSessionNeedsASelectedPatient() {
    Records records;
    QVERIFY(records.worker);
    QVERIFY(records.addPatient(QStringLiteral("C-1"), QStringLiteral("Sami Nasser"), 1958));
    QVERIFY(records.addPatient(QStringLiteral("C-2"), QStringLiteral("Eva Roth"), 1966));
    PatientsPage page;
    page.resize(1024, 600);
    page.setDatabase(records.worker.get());
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.reload();
    QTRY_COMPARE(page.visibleRowCount(), 2);
    auto* start = child<QPushButton>(page, "patients.startSession");
    QVERIFY(!start->isEnabled());
    QSignalSpy selected(&page, &PatientsPage::patientSelected);
    QSignalSpy requested(&page, &PatientsPage::sessionRequested);
    auto* table = child<QTableView>(page, "patients.table");
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
                      table->visualRect(table->model()->index(1, 0)).center());
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.at(0).at(0).value<Patient>().fields.code, QStringLiteral("C-2"));
    QVERIFY(start->isEnabled());
    click(start);
    QCOMPARE(requested.count(), 1);
    QCOMPARE(requested.at(0).at(0).value<Patient>().fields.name, QStringLiteral("Eva Roth"));
}

void StartPagesTest::setupPageEmitsTheChosenValues() {
    SessionSetupPage page;
    page.resize(1024, 600);
    Patient patient;
    patient.id = 7;
    patient.fields.code = QStringLiteral("P-0042");
    patient.fields.name = QStringLiteral("Karim Haddad");
    patient.fields.birthYear = 1956;
    page.setPatient(patient);
    page.setSources({{QStringLiteral("simulated"), QStringLiteral("Simulated EPOC+ (demo)")},
                     {QStringLiteral("epoc-hid:SN1234"), QStringLiteral("EPOC+ dongle SN1234")}});
    page.setExoPorts({QStringLiteral("/dev/ttyACM0"), QStringLiteral("/dev/ttyUSB0")});
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QVERIFY(child<QLabel>(page, "setup.patient")->text().contains(QLatin1String("P-0042")));
    auto* continueButton = child<QPushButton>(page, "setup.continue");
    QVERIFY(!continueButton->isEnabled()); // no bundle yet
    page.setBundle(QStringLiteral("/opt/neurohand/model"),
                   QStringLiteral("EEGNet, 12 channels, accuracy 0.71 [0.66, 0.76]"));
    QVERIFY(continueButton->isEnabled());
    // No folder or classifier on the page: "Ready", and the rest behind Details.
    QCOMPARE(child<QLabel>(page, "setup.bundle")->text(), SessionSetupPage::tr("Ready"));
    click(child<QPushButton>(page, "setup.bundleDetails"));
    auto* detailsBox = page.findChild<QMessageBox*>(QStringLiteral("setup.bundleDetailsDialog"));
    QVERIFY(detailsBox);
    QVERIFY(detailsBox->text().contains(QLatin1String("EEGNet, 12 channels")));
    QVERIFY(detailsBox->text().contains(QLatin1String("/opt/neurohand/model")));
    QVERIFY(detailsBox->button(QMessageBox::Close)->height() >= 48);
    neurohand::test::keepScreenshot(detailsBox->grab().toImage(),
                                    QStringLiteral("session_setup_details") + screenshotSuffix());
    detailsBox->button(QMessageBox::Close)->click();
    QTRY_VERIFY(page.findChild<QMessageBox*>(QStringLiteral("setup.bundleDetailsDialog")) ==
                nullptr);

    QSignalSpy refresh(&page, &SessionSetupPage::refreshDevicesRequested);
    click(child<QPushButton>(page, "setup.refreshDevices"));
    QCOMPARE(refresh.count(), 1);

    auto* source = child<QComboBox>(page, "setup.source");
    source->setFocus();
    QTest::keyClick(source, Qt::Key_Down);
    auto* exo = child<QComboBox>(page, "setup.exo");
    QCOMPARE(exo->currentText(), SessionSetupPage::tr("Simulated hand"));
    exo->setFocus();
    QTest::keyClick(exo, Qt::Key_Down);
    QTest::keyClick(exo, Qt::Key_Down);
    click(child<QPushButton>(page, "setup.mode.assist"));
    QVERIFY(!child<QPushButton>(page, "setup.mode.active")->isChecked());
    QCOMPARE(child<QSpinBox>(page, "setup.trials")->value(), 20);
    click(child<QPushButton>(page, "setup.trials.plus"));
    click(child<QPushButton>(page, "setup.trials.plus"));
    QCOMPARE(child<QSpinBox>(page, "setup.calibrationTrials")->value(), 20);
    click(child<QPushButton>(page, "setup.calibrationTrials.minus"));
    keepScreenshot(page, QStringLiteral("session_setup"));

    QSignalSpy confirmed(&page, &SessionSetupPage::setupConfirmed);
    click(continueButton);
    QCOMPARE(confirmed.count(), 1);
    auto setup = confirmed.at(0).at(0).value<SessionSetup>();
    QCOMPARE(setup.sourceKey, QStringLiteral("epoc-hid:SN1234"));
    QCOMPARE(setup.exoPort, QStringLiteral("/dev/ttyUSB0"));
    QCOMPARE(setup.bundlePath, QStringLiteral("/opt/neurohand/model"));
    QCOMPARE(setup.mode, TherapyMode::AssistAsNeeded);
    QCOMPARE(setup.trials, 30); // 20 + 2 steps of 5
    QVERIFY(setup.calibrate);
    QCOMPARE(setup.calibrationTrialsPerClass, 15);

    // Without calibration, with the simulated hand.
    click(child<QCheckBox>(page, "setup.calibrate"));
    // Hidden, not greyed: without calibration its trial count has no use.
    QVERIFY(!child<QSpinBox>(page, "setup.calibrationTrials")->isVisible());
    exo->setFocus();
    QTest::keyClick(exo, Qt::Key_Home);
    click(continueButton);
    QCOMPARE(confirmed.count(), 2);
    setup = confirmed.at(1).at(0).value<SessionSetup>();
    QVERIFY(!setup.calibrate);
    QCOMPARE(setup.exoPort, QString::fromLatin1(SessionSetupPage::kSimulatedExo));

    QSignalSpy back(&page, &SessionSetupPage::backRequested);
    click(child<QPushButton>(page, "setup.back"));
    QCOMPARE(back.count(), 1);
}

void StartPagesTest::setupPageBlocksContinueOnABundleError() {
    SessionSetupPage page;
    page.resize(1024, 600);
    page.setSources({{QStringLiteral("simulated"), QStringLiteral("Simulated EPOC+ (demo)")}});
    page.setBundle(QStringLiteral("/opt/neurohand/model"), QStringLiteral("EEGNet"));
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    auto* continueButton = child<QPushButton>(page, "setup.continue");
    QVERIFY(continueButton->isEnabled());
    page.setBundleError(QStringLiteral("manifest.json: sha256 of model.onnx differs"));
    QVERIFY(!continueButton->isEnabled());
    // The page says it in plain words; the file-level reason is behind Details.
    const QString shown = child<QLabel>(page, "setup.bundle")->text();
    QCOMPARE(shown, SessionSetupPage::tr("This model cannot be used: choose another one."));
    auto* details = child<QPushButton>(page, "setup.bundleDetails");
    QVERIFY(details && details->isVisible());
    click(details);
    auto* box = page.findChild<QMessageBox*>(QStringLiteral("setup.bundleDetailsDialog"));
    QVERIFY(box);
    QTRY_VERIFY(box->isVisible());
    QVERIFY2(box->text().contains(QLatin1String("sha256")), qPrintable(box->text()));
    QVERIFY2(box->text().contains(QLatin1String("/opt/neurohand/model")), qPrintable(box->text()));
    box->button(QMessageBox::Close)->click();
    QTRY_VERIFY(page.findChild<QMessageBox*>(QStringLiteral("setup.bundleDetailsDialog")) ==
                nullptr);
    keepScreenshot(page, QStringLiteral("session_setup_bundle_error"));
    QSignalSpy confirmed(&page, &SessionSetupPage::setupConfirmed);
    QTest::mouseClick(continueButton, Qt::LeftButton);
    QCOMPARE(confirmed.count(), 0);
    page.setBundle(QStringLiteral("/opt/neurohand/model2"), QStringLiteral("EEGNet"));
    QVERIFY(continueButton->isEnabled());
}

void StartPagesTest::setupPageChoosesABundleFolderWithoutBlocking() {
    SessionSetupPage page;
    page.resize(1024, 600);
    page.setSources({{QStringLiteral("simulated"), QStringLiteral("Simulated EPOC+ (demo)")}});
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QTemporaryDir bundle;
    QVERIFY(bundle.isValid());
    QSignalSpy chosen(&page, &SessionSetupPage::bundleChosen);

    // Cancel: nothing is announced and the picker is gone.
    click(child<QPushButton>(page, "setup.chooseBundle"));
    QTRY_VERIFY(page.findChild<QFileDialog*>(QStringLiteral("folderPicker")) != nullptr);
    auto* picker = page.findChild<QFileDialog*>(QStringLiteral("folderPicker"));
    QTRY_VERIFY(picker->isVisible());
    picker->reject();
    QTRY_VERIFY(page.findChild<QFileDialog*>(QStringLiteral("folderPicker")) == nullptr);
    QCOMPARE(chosen.count(), 0);

    // A folder typed into the picker is announced once, as an absolute path.
    click(child<QPushButton>(page, "setup.chooseBundle"));
    const QString problem = neurohand::test::chooseFolderInPicker(page, bundle.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(QDir(chosen.first().at(0).toString()), QDir(bundle.path()));

    // A folder that does not exist is refused by the picker and not announced.
    click(child<QPushButton>(page, "setup.chooseBundle"));
    const QString refused =
        neurohand::test::chooseFolderInPicker(page, bundle.filePath(QStringLiteral("missing")));
    QVERIFY2(refused.contains(QLatin1String("refused")), qPrintable(refused));
    QCOMPARE(chosen.count(), 1);
}

void StartPagesTest::setupPageRestoresTheLastChoices() {
    const QList<SourceChoice> sources = {
        {QStringLiteral("simulated"), QStringLiteral("Simulated EPOC+ (demo)")},
        {QStringLiteral("replay:/data/S001R03.edf"), QStringLiteral("Replay S001R03")}};
    {
        SessionSetupPage page;
        page.setSources(sources);
        page.setExoPorts({QStringLiteral("/dev/ttyACM0")});
        page.setBundle(QStringLiteral("/opt/neurohand/model"), {});
        page.show();
        auto* source = child<QComboBox>(page, "setup.source");
        source->setFocus();
        QTest::keyClick(source, Qt::Key_Down);
        auto* exo = child<QComboBox>(page, "setup.exo");
        exo->setFocus();
        QTest::keyClick(exo, Qt::Key_Down);
        click(child<QPushButton>(page, "setup.mode.passive"));
        click(child<QPushButton>(page, "setup.trials.minus"));
        click(child<QCheckBox>(page, "setup.calibrate"));
        click(child<QPushButton>(page, "setup.continue"));
    }
    QCOMPARE(SessionSetupPage::rememberedBundlePath(), QStringLiteral("/opt/neurohand/model"));
    SessionSetupPage page;
    // The devices are listed after construction, as the composition root does.
    page.setSources(sources);
    page.setExoPorts({QStringLiteral("/dev/ttyUSB1"), QStringLiteral("/dev/ttyACM0")});
    page.setBundle(SessionSetupPage::rememberedBundlePath(), {});
    const SessionSetup restored = page.currentSetup();
    QCOMPARE(restored.sourceKey, QStringLiteral("replay:/data/S001R03.edf"));
    QCOMPARE(restored.exoPort, QStringLiteral("/dev/ttyACM0"));
    QCOMPARE(restored.mode, TherapyMode::Passive);
    QCOMPARE(restored.trials, 15);
    QVERIFY(!restored.calibrate);
}

void StartPagesTest::firstRunDevicesTestTheHandAndFinish() {
    FirstRunPage page;
    page.resize(1024, 600);
    Therapist admin;
    admin.username = QStringLiteral("admin");
    admin.displayName = QStringLiteral("Ada Admin");
    page.setAdministrator(admin);
    page.setSources({{QStringLiteral("simulated"), QStringLiteral("Simulated EPOC+ (demo)")},
                     {QStringLiteral("epoc-hid:SN1234"), QStringLiteral("EPOC+ dongle SN1234")}});
    page.setExoPorts({QStringLiteral("/dev/ttyACM0")});
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QVERIFY(child<QLabel>(page, "firstRunDevices.intro")->text().contains(QLatin1String("Ada")));
    QSignalSpy refresh(&page, &FirstRunPage::refreshDevicesRequested);
    QSignalSpy test(&page, &FirstRunPage::testHandRequested);
    QSignalSpy finished(&page, &FirstRunPage::finished);

    click(child<QPushButton>(page, "firstRunDevices.refresh"));
    QCOMPARE(refresh.count(), 1);
    // The composition root answers with the ports it found; the choice survives the refresh.
    auto* exo = child<QComboBox>(page, "firstRunDevices.exo");
    exo->setFocus();
    QTest::keyClick(exo, Qt::Key_Down);
    QCOMPARE(page.exoPort(), QStringLiteral("/dev/ttyACM0"));
    page.setExoPorts({QStringLiteral("/dev/ttyUSB0"), QStringLiteral("/dev/ttyACM0")});
    QCOMPARE(page.exoPort(), QStringLiteral("/dev/ttyACM0"));

    auto* testButton = child<QPushButton>(page, "firstRunDevices.testHand");
    auto* result = child<QLabel>(page, "firstRunDevices.testResult");
    click(testButton);
    QCOMPARE(test.count(), 1);
    QCOMPARE(test.at(0).at(0).toString(), QStringLiteral("/dev/ttyACM0"));
    QVERIFY(page.isTesting());
    // While the test waits for the switch-on, the page does not say the hand is moving (an
    // outside audit saw "closes and opens" over the prompt that said the motors were off).
    QSignalSpy switchedOn(&page, &FirstRunPage::handOpenConfirmed);
    page.askHandOpen();
    QCOMPARE(result->text(),
             QStringLiteral("The motors are off: the hand moves once they are switched on."));
    click(child<QPushButton>(page, "firstRunDevices.hand.confirm"));
    QCOMPARE(switchedOn.count(), 1);
    QCOMPARE(result->text(), QStringLiteral("The hand closes and opens slowly once…"));
    // While the hand moves, the test's button is its STOP (one movement at a time).
    QSignalSpy stop(&page, &FirstRunPage::stopHandTestRequested);
    QVERIFY(testButton->isEnabled());
    QCOMPARE(testButton->text(), QStringLiteral("STOP"));
    keepScreenshot(page, QStringLiteral("first_run_devices_testing"));
    click(testButton);
    QCOMPARE(stop.count(), 1);
    QCOMPARE(test.count(), 1);
    QVERIFY(!child<QPushButton>(page, "firstRunDevices.finish")->isEnabled());
    page.setTestResult(false, QStringLiteral("No answer from /dev/ttyACM0 within 2 s"));
    QVERIFY(!page.isTesting());
    QCOMPARE(result->text(), QStringLiteral("No answer from /dev/ttyACM0 within 2 s"));
    QCOMPARE(testButton->text(), QStringLiteral("Test the hand"));
    keepScreenshot(page, QStringLiteral("first_run_devices_failed"));

    // The simulated hand, tested fine; another port clears the old result.
    exo->setFocus();
    QTest::keyClick(exo, Qt::Key_Home);
    QCOMPARE(result->text(), FirstRunPage::tr("Not tested yet"));
    click(testButton);
    QCOMPARE(test.at(1).at(0).toString(), QString::fromLatin1(FirstRunPage::kSimulatedExo));
    page.setTestResult(true, QStringLiteral("Closed to 90° and opened in 4.1 s"));
    keepScreenshot(page, QStringLiteral("first_run_devices"));
    auto* source = child<QComboBox>(page, "firstRunDevices.source");
    source->setFocus();
    QTest::keyClick(source, Qt::Key_Down);
    click(child<QPushButton>(page, "firstRunDevices.finish"));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toString(), QStringLiteral("epoc-hid:SN1234"));
    QCOMPARE(finished.at(0).at(1).toString(), QString::fromLatin1(FirstRunPage::kSimulatedExo));
    verifyTouchSized(page);
}

void StartPagesTest::everyPageHasTouchSizedTargets() {
    Records records;
    QVERIFY(records.worker);
    QVERIFY(records.addPatient(QStringLiteral("D-1"), QStringLiteral("Touch Test"), 1955));
    {
        LoginPage login;
        login.resize(854, 544);
        login.setDatabase(records.worker.get());
        login.show();
        QVERIFY(QTest::qWaitForWindowExposed(&login));
        login.refresh();
        QTRY_COMPARE(login.mode(), LoginPage::Mode::FirstRun);
        verifyTouchSized(login);
        verifyPrimaryActions(login, {QStringLiteral("firstRun.create")});
    }
    QVERIFY(records.createAdmin());
    {
        LoginPage login;
        login.resize(854, 544);
        login.setDatabase(records.worker.get());
        login.show();
        QVERIFY(QTest::qWaitForWindowExposed(&login));
        login.refresh();
        QTRY_COMPARE(login.mode(), LoginPage::Mode::Login);
        verifyTouchSized(login);
        verifyPrimaryActions(login, {QStringLiteral("login.submit")});
        keepScreenshot(login, QStringLiteral("login"));
    }
    {
        PatientsPage patients;
        patients.resize(854, 544);
        patients.setDatabase(records.worker.get());
        patients.show();
        QVERIFY(QTest::qWaitForWindowExposed(&patients));
        patients.reload();
        QTRY_COMPARE(patients.visibleRowCount(), 1);
        verifyTouchSized(patients);
        verifyPrimaryActions(
            patients, {QStringLiteral("patients.new"), QStringLiteral("patients.startSession")});
        auto* table = child<QTableView>(patients, "patients.table");
        QVERIFY(table->rowHeight(0) >= neurohand::test::kTableRowPx);
        patients.newPatient();
        verifyTouchSized(patients);
        verifyPrimaryActions(patients, {QStringLiteral("patientForm.save")});
    }
    {
        SessionSetupPage setup;
        setup.resize(854, 544);
        setup.setSources({{QStringLiteral("simulated"), QStringLiteral("Simulated")}});
        setup.setBundle(QStringLiteral("/opt/neurohand/model"), QStringLiteral("EEGNet"));
        setup.show();
        QVERIFY(QTest::qWaitForWindowExposed(&setup));
        verifyTouchSized(setup);
        verifyPrimaryActions(setup, {QStringLiteral("setup.continue")});
    }
    {
        FirstRunPage devices;
        devices.resize(854, 544);
        devices.setSources({{QStringLiteral("simulated"), QStringLiteral("Simulated")}});
        devices.show();
        QVERIFY(QTest::qWaitForWindowExposed(&devices));
        verifyTouchSized(devices);
        verifyPrimaryActions(devices, {QStringLiteral("firstRunDevices.finish")});
    }
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    QLoggingCategory::setFilterRules(QStringLiteral("neurohand.db.info=false"));
    // QSettings in a temporary folder, never the user's.
    QTemporaryDir settingsDir;
    QCoreApplication::setOrganizationName(QStringLiteral("NeuroHandTest"));
    QCoreApplication::setApplicationName(QStringLiteral("start_pages_test"));
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
    qRegisterMetaType<neurohand::db::Therapist>();
    qRegisterMetaType<neurohand::db::Patient>();
    qRegisterMetaType<neurohand::ui::SessionSetup>();

    StartPagesTest test;
    const int leftToRight = QTest::qExec(&test, argc, argv);
    QGuiApplication::setLayoutDirection(Qt::RightToLeft);
    const int rightToLeft = QTest::qExec(&test, argc, argv);
    return leftToRight != 0 ? leftToRight : rightToLeft;
}

#include "start_pages_test.moc"
