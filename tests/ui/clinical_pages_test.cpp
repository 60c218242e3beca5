// SPDX-License-Identifier: GPL-3.0-or-later
// The clinic's side against a real SQLite database on the DatabaseWorker: the clinical page
// (outcome measures with their ranges, the therapy plan and its dose, adverse events), the
// session summary's per-cue figures and its notes and adverse-event report, and the setup page's
// proposal of the next run.
#include "page_test_support.h"

#include <neurohand/db/clinical.h>
#include <neurohand/db/progress.h>
#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>
#include <neurohand/ui/clinical_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/session_setup_page.h>
#include <neurohand/ui/session_summary_page.h>

#include <QApplication>
#include <QComboBox>
#include <QDateEdit>
#include <QDialog>
#include <QDir>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QSignalSpy>
#include <QSpinBox>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

#include <memory>

using neurohand::Result;
using neurohand::test::child;
namespace db = neurohand::db;
namespace ui = neurohand::ui;

namespace {

/// Runs `work` on the worker and waits for its result (the test's own reads and writes).
template <class T>
Result<T> onWorker(db::DatabaseWorker& worker,
                   std::function<Result<T>(const db::Connection&)> work) {
    auto future = worker.submit<T>(std::move(work));
    while (future.wait_for(std::chrono::milliseconds(5)) != std::future_status::ready) {
        QCoreApplication::processEvents();
    }
    return future.get();
}

} // namespace

class ClinicalPagesTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void init();
    void cleanup();
    void fuglMeyerOutsideItsRangeIsRefusedNamingTheField();
    void inArabicEveryScaleNameShowsWholeAndTheDateIsInArabic();
    void inGermanAddAssessmentShowsItsWholeWordWithEveryScale();
    void anAssessmentIsStoredAndListedWithItsTotal();
    void aPlanIsStoredAndTheDoseIsShown();
    void anAdverseEventIsRecordedFromTheClinicalPage();
    void summaryOfASessionWithoutAPatientClosureShowsNoMoveSuccess();
    void summaryStoresNotesRatingsAndAnAdverseEvent();
    void summaryStoresWhatWasEnteredWithoutSave();
    void aSummaryWriteThatFailedIsTriedAgainUntilItIsStored();
    void setupProposesTheNextRunOfThePlan();
    void everyNumberOnTheClinicalPagesHasMinusAndPlusAFingerCanHit();

private:
    /// The page at the size of the window's page area, on the test's records, showing the
    /// patient's record once read.
    bool showRecordOf(ui::ClinicalPage& page, QSignalSpy& reloaded) {
        page.resize(854, 528);
        page.setDatabase(m_worker.get());
        page.setActor(m_actor);
        page.setPatient(m_patient);
        if (!reloaded.wait(5000)) {
            return false;
        }
        page.show();
        return true;
    }

    /// The summary page at the session area's size, writing to the test's records.
    void showOnTheRecords(ui::SessionSummaryPage& page) {
        page.resize(854, 528);
        page.setDatabase(m_worker.get());
        page.setActor(m_actor);
        page.show();
    }

    /// The summary of the test patient's session `id`, as the controller hands it to the page.
    [[nodiscard]] ui::SessionSummaryData summaryOf(db::RowId id) const {
        ui::SessionSummaryData summary;
        summary.patientCode = m_patient.fields.code;
        summary.sessionId = id;
        summary.patientId = m_patient.id;
        return summary;
    }

    /// The notes and ratings the records hold for the test patient's session `id`.
    std::optional<db::SessionNotes> storedNotesOf(db::RowId id) {
        auto report = onWorker<db::ProgressReport>(*m_worker, [this](const db::Connection& c) {
            return db::loadProgressReport(c, m_patient.fields.code);
        });
        for (const auto& s : report ? report->sessions : std::vector<db::SessionSummary>{}) {
            if (s.sessionId == id) {
                return s.notes;
            }
        }
        return std::nullopt;
    }

    /// A session of the test's patient in the records, begun now on the simulated headset.
    Result<db::Session> beginSession(db::SessionMode mode) {
        return onWorker<db::Session>(*m_worker, [this, mode](const db::Connection& c) {
            db::SessionStart start;
            start.patientId = m_patient.id;
            start.mode = mode;
            start.eegDevice = QStringLiteral("simulated");
            return db::SessionRepository(c).begin(m_actor, start);
        });
    }

    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<db::DatabaseWorker> m_worker;
    db::Patient m_patient;
    const db::Actor m_actor = db::Actor::system(QStringLiteral("test"));
};

void ClinicalPagesTest::init() {
    m_dir = std::make_unique<QTemporaryDir>();
    QVERIFY(m_dir->isValid());
    auto worker = db::DatabaseWorker::start(m_dir->filePath(QStringLiteral("records.sqlite")));
    QVERIFY2(worker.has_value(), worker ? "" : worker.error().message().c_str());
    m_worker = std::move(*worker);
    auto patient =
        onWorker<db::Patient>(*m_worker, [this](const db::Connection& c) -> Result<db::Patient> {
            db::PatientInput input;
            input.code = QStringLiteral("P-0017");
            input.name = QStringLiteral("Samira Nasser");
            input.birthYear = 1961;
            input.affectedHand = db::AffectedHand::Left;
            return db::PatientRepository(c).create(m_actor, input);
        });
    QVERIFY(patient.has_value());
    m_patient = *patient;
}

void ClinicalPagesTest::cleanup() {
    m_worker.reset();
    m_dir.reset();
}

void ClinicalPagesTest::fuglMeyerOutsideItsRangeIsRefusedNamingTheField() {
    ui::ClinicalPage page;
    QSignalSpy reloaded(&page, &ui::ClinicalPage::reloaded);
    QVERIFY(showRecordOf(page, reloaded));
    child<QComboBox>(page, "clinical.scale")->setCurrentIndex(0); // FMA-UE
    child<QSpinBox>(page, "clinical.item0")->setValue(30);
    child<QSpinBox>(page, "clinical.item1")->setValue(8);
    child<QSpinBox>(page, "clinical.item2")->setValue(15); // C. Hand: 0..14
    child<QSpinBox>(page, "clinical.item3")->setValue(4);
    QTest::mouseClick(child<QPushButton>(page, "clinical.saveOutcome"), Qt::LeftButton);
    auto* error = child<QLabel>(page, "clinical.outcomeError");
    QVERIFY(error->isVisible());
    QCOMPARE(error->text(), QStringLiteral("C. Hand: 15 is outside 0–14; nothing was stored."));
    QVERIFY(
        child<QSpinBox>(page, "clinical.item2")->styleSheet().contains(QStringLiteral("#d63b2f")));
    QTest::qWait(100);
    auto stored = onWorker<std::vector<db::OutcomeMeasure>>(
        *m_worker, [id = m_patient.id](const db::Connection& c) {
            return db::ClinicalRepository(c).outcomesOf(id);
        });
    QVERIFY(stored.has_value());
    QVERIFY(stored->empty());
}

void ClinicalPagesTest::inArabicEveryScaleNameShowsWholeAndTheDateIsInArabic() {
    // An outside audit saw the Arabic Fugl-Meyer name cut to "(MA-UE" at 1024x600: the
    // layout squeezed the scale field below its longest name.
    QTranslator arabic;
    QVERIFY(arabic.load(QStringLiteral("neurohand_ar"), QStringLiteral(":/i18n")));
    // Back to English however the test ends (a failed check returns at once).
    struct InArabic {
        explicit InArabic(QTranslator* catalogue)
            : translator(catalogue) {
            QCoreApplication::installTranslator(translator);
            QGuiApplication::setLayoutDirection(Qt::RightToLeft);
            QLocale::setDefault(QLocale(QLocale::Arabic, QLocale::Egypt));
        }
        ~InArabic() {
            QLocale::setDefault(before);
            QGuiApplication::setLayoutDirection(Qt::LeftToRight);
            QCoreApplication::removeTranslator(translator);
        }
        InArabic(const InArabic&) = delete;
        InArabic& operator=(const InArabic&) = delete;
        QTranslator* translator;
        QLocale before;
    } inArabic(&arabic);
    {
        ui::ClinicalPage page;
        page.setLocale(QLocale()); // what the station does when the language is chosen
        QSignalSpy reloaded(&page, &ui::ClinicalPage::reloaded);
        QVERIFY(showRecordOf(page, reloaded));
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto* scale = child<QComboBox>(page, "clinical.scale");
        QCOMPARE(scale->count(), 3);
        for (int i = 0; i < scale->count(); ++i) {
            scale->setCurrentIndex(i);
            // The text, the arrow and the frame: the field's own measure of its longest name.
            QVERIFY2(scale->width() >= scale->sizeHint().width(),
                     qPrintable(QStringLiteral("%1 px for '%2' (needs %3)")
                                    .arg(scale->width())
                                    .arg(scale->itemText(i))
                                    .arg(scale->sizeHint().width())));
            QVERIFY(scale->width() >= scale->fontMetrics().horizontalAdvance(scale->itemText(i)));
            // Each item's name and the total show whole: on two lines where one is too short.
            QTest::qWait(20);
            for (int k = 0; k < 4; ++k) {
                auto* spin =
                    child<QSpinBox>(page, qPrintable(QStringLiteral("clinical.item%1").arg(k)));
                if (!spin->isVisible()) {
                    continue;
                }
                QWidget* field = spin->parentWidget(); // the stepper: − box +
                auto* form = qobject_cast<QFormLayout*>(field->parentWidget()->layout());
                QVERIFY(form);
                auto* name = qobject_cast<QLabel*>(form->labelForField(field));
                QVERIFY(name);
                const QRect needed = name->fontMetrics().boundingRect(
                    QRect(0, 0, name->width(), 1000), Qt::TextWordWrap, name->text());
                QVERIFY2(needed.width() <= name->width() && needed.height() <= name->height(),
                         qPrintable(QStringLiteral("'%1' needs %2x%3, has %4x%5")
                                        .arg(name->text())
                                        .arg(needed.width())
                                        .arg(needed.height())
                                        .arg(name->width())
                                        .arg(name->height())));
            }
        }
        QVERIFY(page.width() <= 854);
        // The date in Arabic: Arabic-Indic digits, no Latin month.
        const QString date = child<QDateEdit>(page, "clinical.assessedOn")->text();
        QVERIFY2(date.contains(QChar(0x0660 + QDate::currentDate().year() % 10)), qPrintable(date));
        QVERIFY2(!date.contains(QRegularExpression(QStringLiteral("[A-Za-z]"))), qPrintable(date));
        page.grab().save(QDir::temp().filePath(QStringLiteral("clinical_ar.png")));
    }
}

void ClinicalPagesTest::inGermanAddAssessmentShowsItsWholeWordWithEveryScale() {
    // An outside audit saw "ewertung hinzufüge" (and "tung hinzu" with Box and Block): the
    // button was squeezed below its word and its 20-px padding.
    QTranslator german;
    QVERIFY(german.load(QStringLiteral("neurohand_de"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&german);
    const auto english = qScopeGuard([&german] { QCoreApplication::removeTranslator(&german); });
    ui::ClinicalPage page;
    QSignalSpy reloaded(&page, &ui::ClinicalPage::reloaded);
    QVERIFY(showRecordOf(page, reloaded));
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    auto* save = child<QPushButton>(page, "clinical.saveOutcome");
    QCOMPARE(save->text(), QStringLiteral("Bewertung hinzufügen"));
    auto* scale = child<QComboBox>(page, "clinical.scale");
    for (int i = 0; i < scale->count(); ++i) {
        scale->setCurrentIndex(i);
        child<QSpinBox>(page, "clinical.item0")->setValue(20); // "Summe: 20 Würfel/min"
        QTest::qWait(20);
        // The button's own measure of its word, its padding and its frame.
        QVERIFY2(save->width() >= save->sizeHint().width(),
                 qPrintable(QStringLiteral("%1: %2 px, needs %3")
                                .arg(scale->currentText())
                                .arg(save->width())
                                .arg(save->sizeHint().width())));
        QVERIFY(page.width() <= 854);
    }
}

void ClinicalPagesTest::anAssessmentIsStoredAndListedWithItsTotal() {
    ui::ClinicalPage page;
    QSignalSpy reloaded(&page, &ui::ClinicalPage::reloaded);
    QVERIFY(showRecordOf(page, reloaded));
    child<QSpinBox>(page, "clinical.item0")->setValue(30);
    child<QSpinBox>(page, "clinical.item1")->setValue(6);
    child<QSpinBox>(page, "clinical.item2")->setValue(9);
    child<QSpinBox>(page, "clinical.item3")->setValue(3);
    QCOMPARE(child<QLabel>(page, "clinical.total")->text(),
             QStringLiteral("Total: 48\u00A0/\u00A066"));
    QSignalSpy changed(&page, &ui::ClinicalPage::recordChanged);
    QTest::mouseClick(child<QPushButton>(page, "clinical.saveOutcome"), Qt::LeftButton);
    QVERIFY(changed.wait(5000));
    QVERIFY(reloaded.wait(5000));
    auto* table = child<QTableWidget>(page, "clinical.outcomes");
    QCOMPARE(table->rowCount(), 1);
    QCOMPARE(table->item(0, 1)->text(), QStringLiteral("FMA-UE"));
    QVERIFY2(table->item(0, 2)->text().startsWith(QStringLiteral("48\u00A0/\u00A066")),
             qPrintable(table->item(0, 2)->text()));
    QVERIFY(table->verticalHeader()->defaultSectionSize() >= 48);
    // The delete button appears only with a selection.
    auto* remove = child<QPushButton>(page, "clinical.deleteOutcome");
    QVERIFY(!remove->isVisible());
    table->selectRow(0);
    QVERIFY(remove->isVisible());
    QTest::mouseClick(remove, Qt::LeftButton);
    QVERIFY(reloaded.wait(5000));
    QCOMPARE(table->rowCount(), 0);
}

void ClinicalPagesTest::aPlanIsStoredAndTheDoseIsShown() {
    ui::ClinicalPage page;
    QSignalSpy reloaded(&page, &ui::ClinicalPage::reloaded);
    QVERIFY(showRecordOf(page, reloaded));
    child<QTabWidget>(page, "clinical.tabs")->setCurrentIndex(1);
    QVERIFY(child<QLabel>(page, "clinical.planSummary")
                ->text()
                .startsWith(QStringLiteral("No therapy plan")));
    child<QDateEdit>(page, "clinical.planStart")->setDate(QDate::currentDate().addDays(-13));
    child<QSpinBox>(page, "clinical.sessionsPerWeek")->setValue(3);
    child<QSpinBox>(page, "clinical.runsPerSession")->setValue(2);
    child<QSpinBox>(page, "clinical.minutesPerRun")->setValue(10);
    QTest::mouseClick(child<QPushButton>(page, "clinical.savePlan"), Qt::LeftButton);
    QVERIFY(reloaded.wait(5000));
    QVERIFY2(child<QLabel>(page, "clinical.planSummary")
                 ->text()
                 .contains(QStringLiteral("3 sessions per week, 2 runs of 10 min")),
             qPrintable(child<QLabel>(page, "clinical.planSummary")->text()));
    // Two weeks of a 3-a-week plan are due: 6 sessions of 2 runs of 10 min; none delivered.
    const QString dose = child<QLabel>(page, "clinical.dose")->text();
    QVERIFY2(dose.contains(QStringLiteral("Delivered: sessions 0, runs 0, practice 0 min")),
             qPrintable(dose));
    QVERIFY2(dose.contains(QStringLiteral("sessions 6, runs 12, 120 min")), qPrintable(dose));
    neurohand::test::keepScreenshot(page.grab().toImage(), QStringLiteral("clinical_plan"));
}

void ClinicalPagesTest::anAdverseEventIsRecordedFromTheClinicalPage() {
    ui::ClinicalPage page;
    QSignalSpy reloaded(&page, &ui::ClinicalPage::reloaded);
    QVERIFY(showRecordOf(page, reloaded));
    child<QTabWidget>(page, "clinical.tabs")->setCurrentIndex(2);
    auto* type = child<QComboBox>(page, "adverse.type");
    type->setCurrentIndex(type->findData(static_cast<int>(db::AdverseEventType::Other)));
    QTest::mouseClick(child<QPushButton>(page, "clinical.saveEvent"), Qt::LeftButton);
    auto* error = child<QLabel>(page, "adverse.error");
    QTRY_VERIFY(error->isVisible());
    QCOMPARE(error->text(), QStringLiteral("Describe what happened (required for \"Other\")."));
    type->setCurrentIndex(type->findData(static_cast<int>(db::AdverseEventType::SkinRedness)));
    auto* severity = child<QComboBox>(page, "adverse.severity");
    severity->setCurrentIndex(severity->findData(static_cast<int>(db::AdverseSeverity::Moderate)));
    neurohand::test::typeInto(child<QLineEdit>(page, "adverse.description"),
                              QStringLiteral("Redness under the index strap"));
    neurohand::test::typeInto(child<QLineEdit>(page, "adverse.action"),
                              QStringLiteral("Strap padded"));
    QTest::mouseClick(child<QPushButton>(page, "clinical.saveEvent"), Qt::LeftButton);
    QVERIFY(reloaded.wait(5000));
    auto* table = child<QTableWidget>(page, "clinical.events");
    QCOMPARE(table->rowCount(), 1);
    QCOMPARE(table->item(0, 1)->text(), QStringLiteral("Skin redness"));
    QCOMPARE(table->item(0, 2)->text(), QStringLiteral("Moderate"));
    QCOMPARE(table->item(0, 3)->text(),
             QStringLiteral("Redness under the index strap — Strap padded"));
    QVERIFY(!error->isVisible());
    neurohand::test::keepScreenshot(page.grab().toImage(), QStringLiteral("clinical_events"));
}

void ClinicalPagesTest::summaryOfASessionWithoutAPatientClosureShowsNoMoveSuccess() {
    // Two move cues the hand never closed on, two rest cues it stayed open on: what used to be
    // shown as "50 % success, 2 successful trials".
    std::vector<db::TrialRecord> trials(4);
    for (int i = 0; i < 4; ++i) {
        trials[static_cast<std::size_t>(i)].cue = i % 2 == 0 ? db::Intent::Move : db::Intent::Rest;
        trials[static_cast<std::size_t>(i)].decoded = db::Intent::Rest;
        trials[static_cast<std::size_t>(i)].handClosedBy = db::HandCloser::None;
    }
    ui::SessionSummaryData summary;
    summary.patientCode = QStringLiteral("P-0017");
    summary.trials = 4;
    summary.cues = db::cueResults(db::SessionMode::Active, trials);
    ui::SessionSummaryPage page;
    page.setSummary(summary);
    QCOMPARE(child<QLabel>(page, "summary.moveCues")->text(), QStringLiteral("0 %"));
    QCOMPARE(child<QLabel>(page, "summary.moveCuesDetail")->text(),
             QStringLiteral("0 of 2 · 95 % CI 0–66 %"));
    QCOMPARE(child<QLabel>(page, "summary.restCues")->text(), QStringLiteral("100 %"));
    QCOMPARE(child<QLabel>(page, "summary.balanced")->text(), QStringLiteral("50 %"));
    QCOMPARE(child<QLabel>(page, "summary.closures")->text(), QStringLiteral("0"));
}

void ClinicalPagesTest::summaryStoresNotesRatingsAndAnAdverseEvent() {
    auto session = beginSession(db::SessionMode::AssistAsNeeded);
    QVERIFY(session.has_value());
    ui::SessionSummaryPage page;
    showOnTheRecords(page);
    QSignalSpy saved(&page, &ui::SessionSummaryPage::documentationSaved);
    ui::SessionSummaryData summary;
    summary.patientCode = m_patient.fields.code;
    summary.mode = ui::TherapyMode::AssistAsNeeded;
    summary.sessionId = session->id;
    summary.patientId = m_patient.id;
    summary.fatigueBefore = 2; // asked at the setup: stored at once
    page.setSummary(summary);
    QVERIFY(child<QWidget>(page, "summary.documentation")->isVisible());
    QVERIFY(saved.wait(5000));
    {
        // In German (the longest words) the page keeps the session area's width, and the
        // adverse-event button shows its whole word.
        QTranslator german;
        QVERIFY(german.load(QStringLiteral("neurohand_de"), QStringLiteral(":/i18n")));
        QCoreApplication::installTranslator(&german);
        auto* adverse = child<QPushButton>(page, "summary.adverseEvent");
        QTRY_COMPARE(adverse->text(), QStringLiteral("Unerwünschtes Ereignis…"));
        QTRY_COMPARE(page.width(), 854);
        // (once the layout followed the new words)
        QTRY_VERIFY2(adverse->mapTo(&page, QPoint(adverse->width(), 0)).x() <= page.width() &&
                         adverse->width() >=
                             adverse->fontMetrics().horizontalAdvance(adverse->text()),
                     qPrintable(QStringLiteral("%1 wide, right edge at %2")
                                    .arg(adverse->width())
                                    .arg(adverse->mapTo(&page, QPoint(adverse->width(), 0)).x())));
        QVERIFY2(page.minimumSizeHint().width() <= 854,
                 qPrintable(QStringLiteral("%1 px").arg(page.minimumSizeHint().width())));
        neurohand::test::keepScreenshot(page.grab().toImage(), QStringLiteral("summary_notes_de"));
        QCoreApplication::removeTranslator(&german);
        QTRY_COMPARE(adverse->text(), QStringLiteral("Adverse event…"));
    }
    QCOMPARE(child<QSpinBox>(page, "summary.fatigueBefore")->value(), 2);
    child<QSpinBox>(page, "summary.fatigueAfter")->setValue(6);
    child<QSpinBox>(page, "summary.painAfter")->setValue(1);
    neurohand::test::typeInto(child<QLineEdit>(page, "summary.notes"),
                              QStringLiteral("Tired after the second run."));
    QTest::mouseClick(child<QPushButton>(page, "summary.saveNotes"), Qt::LeftButton);
    QVERIFY(saved.wait(5000));
    QCOMPARE(child<QLabel>(page, "summary.notesStatus")->text(), QStringLiteral("Saved."));
    neurohand::test::keepScreenshot(page.grab().toImage(), QStringLiteral("summary_notes"));

    QTest::mouseClick(child<QPushButton>(page, "summary.adverseEvent"), Qt::LeftButton);
    auto* dialog = page.findChild<QDialog*>(QStringLiteral("adverseEventDialog"));
    QVERIFY(dialog != nullptr);
    QTRY_VERIFY(dialog->isVisible());
    neurohand::test::keepScreenshot(dialog->grab().toImage(), QStringLiteral("adverse_dialog"));
    auto* type = child<QComboBox>(*dialog, "adverse.type");
    type->setCurrentIndex(type->findData(static_cast<int>(db::AdverseEventType::Fatigue)));
    neurohand::test::typeInto(child<QLineEdit>(*dialog, "adverse.description"),
                              QStringLiteral("Could not finish the run"));
    QTest::mouseClick(child<QPushButton>(*dialog, "adverse.save"), Qt::LeftButton);
    QVERIFY(saved.wait(5000));

    auto report = onWorker<db::ProgressReport>(*m_worker, [this](const db::Connection& c) {
        return db::loadProgressReport(c, m_patient.fields.code);
    });
    QVERIFY(report.has_value());
    QCOMPARE(report->sessions.size(), std::size_t{1});
    const auto& s = report->sessions.front();
    QCOMPARE(s.mode, db::SessionMode::AssistAsNeeded);
    QVERIFY(s.notes.has_value());
    QCOMPARE(s.notes->fatigueBefore, std::optional<int>(2));
    QCOMPARE(s.notes->fatigueAfter, std::optional<int>(6));
    QCOMPARE(s.notes->painAfter, std::optional<int>(1));
    QVERIFY(!s.notes->painBefore.has_value());
    QCOMPARE(s.notes->notes, QStringLiteral("Tired after the second run."));
    QCOMPARE(s.adverseEvents, 1);
    QCOMPARE(report->adverseEvents.front().type, db::AdverseEventType::Fatigue);
    QCOMPARE(report->adverseEvents.front().sessionId, std::optional<db::RowId>(session->id));
}

void ClinicalPagesTest::summaryStoresWhatWasEnteredWithoutSave() {
    // An outside audit set fatigue after the session and went on to Records: it was lost, and
    // "Notes saved." had been shown before anything was entered.
    auto session = beginSession(db::SessionMode::Active);
    QVERIFY(session.has_value());
    const auto storedNotes = [this, id = session->id] { return storedNotesOf(id); };
    ui::SessionSummaryPage page;
    showOnTheRecords(page);
    QSignalSpy saved(&page, &ui::SessionSummaryPage::documentationSaved);
    ui::SessionSummaryData summary = summaryOf(session->id);
    summary.painBefore = 3; // asked at the setup: stored at once, without a word on the page
    page.setSummary(summary);
    QVERIFY(saved.wait(5000));
    QVERIFY(child<QLabel>(page, "summary.notesStatus")->text().isEmpty());
    // A rating tapped in is stored by itself.
    auto* plus = child<QPushButton>(page, "summary.fatigueAfter.plus");
    for (int i = 0; i < 4; ++i) {
        QTest::mouseClick(plus, Qt::LeftButton); // — → 0 → 1 → 2 → 3
    }
    QVERIFY(saved.wait(5000));
    QCOMPARE(saved.count(), 2); // the four taps made one write
    auto notes = storedNotes();
    QVERIFY(notes.has_value());
    QCOMPARE(notes->fatigueAfter, std::optional<int>(3));
    QCOMPARE(notes->painBefore, std::optional<int>(3));
    // Notes typed and not saved are stored when the page is left.
    neurohand::test::typeInto(child<QLineEdit>(page, "summary.notes"),
                              QStringLiteral("Hand warm, no pain."));
    page.hide();
    QVERIFY(saved.wait(5000));
    notes = storedNotes();
    QVERIFY(notes.has_value());
    QCOMPARE(notes->notes, QStringLiteral("Hand warm, no pain."));
    QCOMPARE(notes->fatigueAfter, std::optional<int>(3));
}

void ClinicalPagesTest::aSummaryWriteThatFailedIsTriedAgainUntilItIsStored() {
    // A rating whose write failed (another program held the records) was written again only
    // on the next entry or when the page was left: a session ended and nothing else touched
    // kept it unstored. Now it is tried again until it is stored, also after the page moved
    // on to the next session.
    auto first = beginSession(db::SessionMode::Active);
    QVERIFY(first.has_value());
    QVERIFY(onWorker<db::Session>(*m_worker, [this, id = first->id](const db::Connection& c) {
                return db::SessionRepository(c).finish(m_actor, id, db::SessionStatus::Completed);
            }).has_value());
    auto second = beginSession(db::SessionMode::Passive);
    QVERIFY(second.has_value());
    const auto notesOf = [this](db::RowId id) { return storedNotesOf(id); };
    // The other program: a second connection to the same file that holds its write lock.
    const QString otherProgram = QStringLiteral("otherProgram");
    const auto release = qScopeGuard([&] { QSqlDatabase::removeDatabase(otherProgram); });
    {
        QSqlDatabase other = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), otherProgram);
        other.setDatabaseName(m_dir->filePath(QStringLiteral("records.sqlite")));
        QVERIFY(other.open());
    }
    const auto hold = [&](bool on) {
        QSqlQuery q(QSqlDatabase::database(otherProgram));
        return q.exec(on ? QStringLiteral("BEGIN EXCLUSIVE") : QStringLiteral("COMMIT"));
    };
    ui::SessionSummaryPage page;
    showOnTheRecords(page);
    QSignalSpy saved(&page, &ui::SessionSummaryPage::documentationSaved);
    ui::SessionSummaryData summary = summaryOf(first->id);
    page.setSummary(summary);
    auto* status = child<QLabel>(page, "summary.notesStatus");
    auto* plus = child<QPushButton>(page, "summary.fatigueAfter.plus");

    // The session shown: the write fails while the lock is held, and is stored once it is not.
    QVERIFY(hold(true));
    QTest::mouseClick(plus, Qt::LeftButton); // — → 0
    QTest::mouseClick(plus, Qt::LeftButton); // 0 → 1
    QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("Not stored yet")), 15000);
    neurohand::test::keepScreenshot(page.grab().toImage(), QStringLiteral("summary_not_stored"));
    QVERIFY2(status->toolTip().contains(QStringLiteral("locked")), qPrintable(status->toolTip()));
    QCOMPARE(saved.count(), 0);
    QVERIFY(hold(false));
    QVERIFY(saved.wait(15000));
    QCOMPARE(status->text(), QStringLiteral("Saved."));
    QCOMPARE(notesOf(first->id).value_or(db::SessionNotes{}).fatigueAfter, std::optional<int>(1));

    // A failed write of a session no longer shown: kept and stored once the lock is gone.
    QVERIFY(hold(true));
    QTest::mouseClick(plus, Qt::LeftButton); // 1 → 2
    summary.sessionId = second->id;
    page.setSummary(summary); // the next session: the last one's entry is written first
    QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("Not stored yet")), 15000);
    QCOMPARE(child<QSpinBox>(page, "summary.fatigueAfter")->value(), -1); // the new session's
    QVERIFY(hold(false));
    QTRY_VERIFY_WITH_TIMEOUT(notesOf(first->id).value_or(db::SessionNotes{}).fatigueAfter ==
                                 std::optional<int>(2),
                             15000);
    QTRY_COMPARE_WITH_TIMEOUT(status->text(), QStringLiteral("Saved."), 5000);
    QVERIFY(!notesOf(second->id).has_value() || !notesOf(second->id)->fatigueAfter.has_value());
}

void ClinicalPagesTest::setupProposesTheNextRunOfThePlan() {
    ui::SessionSetupPage page;
    page.setPatient(m_patient);
    ui::SessionSetupPage::PlanProposal proposal;
    proposal.runToday = 2;
    proposal.runsPerSession = 3;
    proposal.minutesPerRun = 10;
    proposal.trials = 150;
    page.setPlanProposal(proposal);
    page.show();
    QCOMPARE(page.currentSetup().trials, 150);
    auto* hint = child<QLabel>(page, "setup.plan");
    QVERIFY(hint->isVisible());
    QCOMPARE(hint->text(), QStringLiteral("Plan: run 2 of 3 today, 10 min (150 trials)."));
    // Assist as needed has longer move cues: the same 10 minutes hold fewer trials, and the
    // count follows the mode unless the therapist typed one.
    proposal.assistTrials = 89;
    page.setPlanProposal(proposal);
    QCOMPARE(page.currentSetup().trials, 150);
    QTest::mouseClick(child<QPushButton>(page, "setup.mode.assist"), Qt::LeftButton);
    QCOMPARE(page.currentSetup().mode, ui::TherapyMode::AssistAsNeeded);
    QCOMPARE(page.currentSetup().trials, 89);
    QCOMPARE(hint->text(), QStringLiteral("Plan: run 2 of 3 today, 10 min (89 trials)."));
    QTest::mouseClick(child<QPushButton>(page, "setup.mode.passive"), Qt::LeftButton);
    QCOMPARE(page.currentSetup().trials, 150);
    child<QSpinBox>(page, "setup.trials")->setValue(40);
    QTest::mouseClick(child<QPushButton>(page, "setup.mode.assist"), Qt::LeftButton);
    QCOMPARE(page.currentSetup().trials, 40);
    QTest::mouseClick(child<QPushButton>(page, "setup.mode.active"), Qt::LeftButton);
    child<QSpinBox>(page, "setup.fatigueBefore")->setValue(3);
    QCOMPARE(page.currentSetup().fatigueBefore, std::optional<int>(3));
    QVERIFY(!page.currentSetup().painBefore.has_value());
    page.setPlanProposal(std::nullopt);
    QVERIFY(!hint->isVisible());
}

void ClinicalPagesTest::everyNumberOnTheClinicalPagesHasMinusAndPlusAFingerCanHit() {
    // The spin boxes' own arrows were 12-32 x 20 px on the setup, the summary and Clinical.
    ui::SessionSetupPage setup;
    ui::SessionSummaryPage summary;
    ui::SessionSummaryData session; // a recorded session: its ratings are shown
    session.patientCode = m_patient.fields.code;
    session.sessionId = 1;
    session.patientId = m_patient.id;
    summary.setDatabase(m_worker.get());
    summary.setActor(m_actor);
    summary.setSummary(session);
    ui::ClinicalPage clinical;
    QSignalSpy reloaded(&clinical, &ui::ClinicalPage::reloaded);
    QVERIFY(showRecordOf(clinical, reloaded));
    int steppers = 0;
    for (QWidget* page : std::initializer_list<QWidget*>{&setup, &summary, &clinical}) {
        page->resize(854, 528);
        page->show();
        QTest::qWait(0);
        for (auto* tabs : page->findChildren<QTabWidget*>()) {
            tabs->setCurrentIndex(1); // the plan's four numbers
        }
        QTest::qWait(0);
        for (QSpinBox* spin : page->findChildren<QSpinBox*>()) {
            QVERIFY2(spin->buttonSymbols() == QAbstractSpinBox::NoButtons,
                     qPrintable(spin->objectName()));
            for (const QString& end : {QStringLiteral(".minus"), QStringLiteral(".plus")}) {
                auto* button = page->findChild<QPushButton*>(spin->objectName() + end);
                QVERIFY2(button != nullptr, qPrintable(spin->objectName() + end));
                if (!spin->isVisibleTo(page) || !button->isVisible()) {
                    continue; // an unused scale item, a tab not shown
                }
                QVERIFY2(button->width() >= 48 && button->height() >= 48, // kMinTouchPx
                         qPrintable(QStringLiteral("%1 is %2x%3")
                                        .arg(button->objectName())
                                        .arg(button->width())
                                        .arg(button->height())));
                ++steppers;
            }
            // The buttons step the number, within its range.
            if (auto* plus =
                    page->findChild<QPushButton*>(spin->objectName() + QStringLiteral(".plus"));
                plus->isVisible()) {
                const int before = spin->value();
                QTest::mouseClick(plus, Qt::LeftButton);
                QCOMPARE(spin->value(), std::min(spin->maximum(), before + spin->singleStep()));
                QTest::mouseClick(
                    page->findChild<QPushButton*>(spin->objectName() + QStringLiteral(".minus")),
                    Qt::LeftButton);
                QCOMPARE(spin->value(),
                         before == spin->maximum() ? before - spin->singleStep() : before);
            }
        }
    }
    // The buttons land on multiples of the step: 1 trial goes up to 5 (it went to 6, and 5,
    // 10, 15 could not be had again by touch), 7 goes down to 5.
    auto* trials = setup.findChild<QSpinBox*>(QStringLiteral("setup.trials"));
    trials->setValue(1);
    QTest::mouseClick(setup.findChild<QPushButton*>(QStringLiteral("setup.trials.plus")),
                      Qt::LeftButton);
    QCOMPARE(trials->value(), 5);
    trials->setValue(7);
    QTest::mouseClick(setup.findChild<QPushButton*>(QStringLiteral("setup.trials.minus")),
                      Qt::LeftButton);
    QCOMPARE(trials->value(), 5);
    QTest::mouseClick(setup.findChild<QPushButton*>(QStringLiteral("setup.trials.minus")),
                      Qt::LeftButton);
    QCOMPARE(trials->value(), 1);
    // Two buttons each: the setup's trials, fatigue, pain and calibration trials, the summary's
    // four ratings, the plan's four numbers (the outcome items are on the tab not shown).
    QCOMPARE(steppers, 2 * 12);
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    ClinicalPagesTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "clinical_pages_test.moc"
