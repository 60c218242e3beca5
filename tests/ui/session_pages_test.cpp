// SPDX-License-Identifier: GPL-3.0-or-later
// The session workflow's views: electrode check, calibration wizard, therapy screen, summary.
#include "page_test_support.h"

#include <neurohand/ui/calibration_page.h>
#include <neurohand/ui/eeg_trace_widget.h>
#include <neurohand/ui/electrode_check_page.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/head_map_widget.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/session_setup_page.h>
#include <neurohand/ui/session_summary_page.h>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QGraphicsOpacityEffect>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QScopeGuard>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTest>
#include <QTranslator>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

using neurohand::engine::ContactQuality;
using neurohand::engine::SampleMatrix;
using neurohand::ui::CalibrationPage;
using neurohand::ui::CalibrationSummary;
using neurohand::ui::ElectrodeCheckPage;
using neurohand::ui::LiveSessionPage;
using neurohand::ui::SessionSummaryData;
using neurohand::ui::SessionSummaryPage;
using neurohand::ui::TherapyMode;

using neurohand::test::child;
using neurohand::test::keepScreenshot;

namespace {

const std::vector<std::string> kEpoc = {"AF3", "F7", "F3", "FC5", "T7", "P7", "O1",
                                        "O2",  "P8", "T8", "FC6", "F4", "F8", "AF4"};
const std::vector<std::string> kModel = {"F7", "F3", "FC5", "T7",  "P7", "O1",
                                         "O2", "P8", "T8",  "FC6", "F4", "F8"};

std::vector<ContactQuality> allGoodExcept(const std::map<std::string, ContactQuality>& changes) {
    std::vector<ContactQuality> quality;
    for (const auto& label : kEpoc) {
        const auto it = changes.find(label);
        quality.push_back(it == changes.end() ? ContactQuality::Good : it->second);
    }
    return quality;
}

QString labelText(const QWidget& parent, const char* name) {
    auto* label = child<QLabel>(parent, name);
    return label ? label->text() : QStringLiteral("<missing %1>").arg(QLatin1String(name));
}

// What would look wrong on the touchscreen: buttons under the touch size, text squeezed below
// what it needs (cut off), widgets outside the page.
QStringList layoutProblems(const QWidget& page) {
    QStringList problems;
    const QRect area = page.rect();
    for (auto* widget : page.findChildren<QWidget*>()) {
        if (!widget->isVisibleTo(&page) || widget->objectName().startsWith(QLatin1String("qt_"))) {
            continue;
        }
        const QRect box(widget->mapTo(&page, QPoint(0, 0)), widget->size());
        const QString name = widget->objectName().isEmpty()
                                 ? QString::fromLatin1(widget->metaObject()->className())
                                 : widget->objectName();
        if (!area.contains(box)) {
            problems << QStringLiteral("%1 outside the page").arg(name);
        }
        if (auto* button = qobject_cast<QAbstractButton*>(widget)) {
            if (button->width() < 48 || button->height() < 48) {
                problems << QStringLiteral("%1 is %2x%3")
                                .arg(name)
                                .arg(button->width())
                                .arg(button->height());
            }
            const int needed = button->fontMetrics().horizontalAdvance(button->text()) + 6;
            if (button->width() < needed) {
                problems << QStringLiteral("%1 text cut (%2 < %3)")
                                .arg(name)
                                .arg(button->width())
                                .arg(needed);
            }
        }
        if (auto* label = qobject_cast<QLabel*>(widget); label && !label->text().isEmpty()) {
            if (label->wordWrap()) {
                if (label->height() < label->heightForWidth(label->width())) {
                    problems << QStringLiteral("%1 wrapped text cut (%2 < %3)")
                                    .arg(name)
                                    .arg(label->height())
                                    .arg(label->heightForWidth(label->width()));
                }
            } else if (label->width() < label->minimumSizeHint().width()) {
                problems << QStringLiteral("%1 text cut (%2 < %3)")
                                .arg(name)
                                .arg(label->width())
                                .arg(label->minimumSizeHint().width());
            }
        }
    }
    return problems;
}

// Twelve channels of 8 s of EEG-like signal at 128 Hz: alpha and beta sines plus a slow drift.
SampleMatrix syntheticEeg(int channels, int samples, double rateHz) {
    SampleMatrix m(channels, samples);
    for (int c = 0; c < channels; ++c) {
        for (int i = 0; i < samples; ++i) {
            const double t = i / rateHz;
            m(c, i) =
                static_cast<float>(20.0 * std::sin(2 * std::numbers::pi * (9.0 + c * 0.3) * t + c) +
                                   8.0 * std::sin(2 * std::numbers::pi * 21.0 * t + 2 * c) +
                                   10.0 * std::sin(2 * std::numbers::pi * 0.4 * t));
        }
    }
    return m;
}

void fillTherapyScreen(LiveSessionPage& page) {
    page.setChannels(kModel, 128.0);
    page.appendTraces(syntheticEeg(12, 8 * 128, 128.0));
    page.setThresholds(0.6, 0.4);
    for (int i = 0; i < 64; ++i) {
        const double p = 0.5 + 0.4 * std::sin(i * 0.2);
        page.appendProbability(i * 0.125, p, p > 0.6);
    }
    page.setContactQuality(
        kEpoc, allGoodExcept({{"T7", ContactQuality::Fair}, {"AF4", ContactQuality::Bad}}));
    page.setFingerAngles({60, 70, 70, 65, 60});
    page.setMode(TherapyMode::AssistAsNeeded);
    page.setElapsed(754.0);
    page.setTrialProgress(11, 20);
    page.setCueCounts(5, 6, 3, 5);
    // The cue as the session controller words it (in German twice as long as in English).
    page.setCue(QCoreApplication::translate("neurohand::app::SessionController",
                                            "Imagine closing your hand"),
                true);
    page.setStatus(LiveSessionPage::tr("Decision: move  p=0.82  latency 38.5 ms"));
    // The longest feedback the session controller gives.
    page.showTrialFeedback(false, QCoreApplication::translate("neurohand::app::SessionController",
                                                              "Movement detected during rest"));
}

CalibrationSummary sampleCalibration(bool previous) {
    CalibrationSummary s;
    s.trials = 40;
    s.accuracy = 0.78;
    s.accuracyLow = 0.70;
    s.accuracyHigh = 0.85;
    s.baseAccuracy = 0.61;
    s.baseAccuracyLow = 0.52;
    s.baseAccuracyHigh = 0.69;
    s.icaComponentsRemoved = {1, 4};
    s.decoder = QStringLiteral("mdm");
    s.decodersCompared = 3;
    s.previousAvailable = previous;
    return s;
}

SessionSummaryData sampleSummary(bool interrupted) {
    SessionSummaryData s;
    s.patientCode = QStringLiteral("P-0042");
    s.mode = TherapyMode::Active;
    s.interrupted = interrupted;
    s.interruptReason = interrupted ? QStringLiteral("STOP pressed") : QString();
    s.trials = 12;
    // 5 of 6 move cues closed by the patient, 4 of 6 rest cues stayed open.
    s.cues.moveCues = neurohand::db::wilsonInterval(5, 6);
    s.cues.restCues = neurohand::db::wilsonInterval(4, 6);
    s.cues.balanced = neurohand::db::balancedAccuracy(s.cues.moveCues, s.cues.restCues);
    s.cues.patientClosures = 7;
    s.cues.assistedClosures = 0;
    s.truePositiveRate = 0.83;
    s.falsePositiveRate = 0.33;
    s.durationSec = 754.4;
    s.therapySec = 545.9;
    s.medianLatencyMs = 41.6;
    return s;
}

} // namespace

class SessionPagesTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void cleanup() { QApplication::setLayoutDirection(Qt::LeftToRight); }

    void electrodeCheckBlocksContinueAndNamesABadModelElectrode();
    void electrodeCheckCountsAnUnreportedModelElectrodeAsNoContact();
    void electrodeCheckContinuesWhenEveryModelElectrodeHasContact();
    void electrodeCheckRefusesAnOverrideWithoutReason();
    void electrodeCheckOverrideWithReasonReportsTheBadElectrodes();
    void electrodeCheckLegendNamesTheColoursInWords();

    void calibrationReadyExplainsTheTrialsAndStarts();
    void calibrationReadyAndErrorOfferSkipAndEndSession();
    void calibrationRunningShowsCueCountdownAndProgress();
    void calibrationFittingShowsABusyIndicator();
    void calibrationResultComparesWithTheDefaultModel();
    void calibrationErrorShowsTheMessageAndRetries();

    void therapyHeaderShowsModeTimerTrialAndSuccess();
    void therapyFeedbackBannerIsColouredAndFades();
    void therapyPauseToggleAsksAndShowsPaused();
    void therapyStopAndEndAreAlwaysThere();
    void therapyStartStaysHiddenWhenNothingAnswersIt();
    void primaryActionsAreAtLeast64PixelsHigh();
    void therapyScaleButtonsStepTheChannelSpacing();
    void therapyFreezeHoldsTheTracesWhileDataKeepsComing();
    void therapyHandPassesThroughInBetweenPositions();
    void therapyHandSaysWhenItShowsTheLastKnownPosition();
    void therapyScreenFitsBesideTheShell();
    void therapyContactChipsAreColouredByQuality();

    void summaryShowsTheFiguresAndTheInterruption();
    void summaryWithoutTrialsShowsDashes();
    void summaryButtonsAskForANewSessionOrTheRecords();

    void everyPageFitsTheScreenInBothDirections();
};

// ---- Electrode check ----

void SessionPagesTest::electrodeCheckBlocksContinueAndNamesABadModelElectrode() {
    ElectrodeCheckPage page;
    QSignalSpy proceed(&page, &ElectrodeCheckPage::proceed);
    page.setContactQuality(kEpoc, allGoodExcept({{"F3", ContactQuality::Bad},
                                                 {"AF3", ContactQuality::Bad}})); // AF3: unused
    auto* next = child<QPushButton>(page, "electrodes.continue");
    auto* list = child<QListWidget>(page, "electrodes.problems");
    QVERIFY(next && list);
    QVERIFY(!next->isEnabled());
    QVERIFY(next->isHidden()); // no greyed Continue: "Start anyway…" is the way on
    QVERIFY(!child<QPushButton>(page, "electrodes.override")->isHidden());
    QCOMPARE(list->count(), 1);
    QCOMPARE(list->item(0)->text(), QStringLiteral("F3: bad contact — add saline"));
    QCOMPARE(page.badModelElectrodes(), QStringList{QStringLiteral("F3")});
    QCOMPARE(page.headMap()->qualityOf("F3"), ContactQuality::Bad);
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(proceed.count(), 0);
    QVERIFY(child<QPushButton>(page, "electrodes.override")->isEnabled());
    // Live: fixing the electrode empties the list and enables Continue.
    page.setContactQuality({"F3"}, {ContactQuality::Fair});
    QCOMPARE(list->count(), 0);
    QVERIFY(next->isEnabled());
    QVERIFY(!next->isHidden());
    QVERIFY(child<QPushButton>(page, "electrodes.override")->isHidden());
}

void SessionPagesTest::electrodeCheckCountsAnUnreportedModelElectrodeAsNoContact() {
    ElectrodeCheckPage page;
    std::vector<std::string> labels = kEpoc;
    std::vector<ContactQuality> quality = allGoodExcept({});
    labels.erase(labels.begin() + 6); // O1 never reported
    quality.erase(quality.begin() + 6);
    page.setContactQuality(labels, quality);
    auto* list = child<QListWidget>(page, "electrodes.problems");
    QVERIFY(list);
    QCOMPARE(list->count(), 1);
    QVERIFY2(list->item(0)->text().startsWith(QStringLiteral("O1: no contact")),
             qPrintable(list->item(0)->text()));
    QVERIFY(!child<QPushButton>(page, "electrodes.continue")->isEnabled());
}

void SessionPagesTest::electrodeCheckContinuesWhenEveryModelElectrodeHasContact() {
    ElectrodeCheckPage page;
    QSignalSpy proceed(&page, &ElectrodeCheckPage::proceed);
    QSignalSpy back(&page, &ElectrodeCheckPage::backRequested);
    // Fair is enough; the unused AF4 may be bad.
    page.setContactQuality(
        kEpoc, allGoodExcept({{"FC5", ContactQuality::Fair}, {"AF4", ContactQuality::None}}));
    auto* next = child<QPushButton>(page, "electrodes.continue");
    QVERIFY(next);
    QVERIFY(next->isEnabled());
    QVERIFY(!child<QPushButton>(page, "electrodes.override")->isEnabled());
    QVERIFY(child<QPushButton>(page, "electrodes.override")->isHidden());
    QVERIFY(page.badModelElectrodes().isEmpty());
    QCOMPARE(labelText(page, "electrodes.summary"),
             QStringLiteral("All model electrodes have contact. You can continue."));
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(proceed.count(), 1);
    QTest::mouseClick(child<QPushButton>(page, "electrodes.back"), Qt::LeftButton);
    QCOMPARE(back.count(), 1);
}

void SessionPagesTest::electrodeCheckRefusesAnOverrideWithoutReason() {
    ElectrodeCheckPage page;
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy overridden(&page, &ElectrodeCheckPage::overridden);
    page.setContactQuality(kEpoc, allGoodExcept({{"F3", ContactQuality::Bad}}));
    auto* panel = child<QWidget>(page, "electrodes.overridePanel");
    auto* reason = child<QLineEdit>(page, "electrodes.reason");
    auto* confirm = child<QPushButton>(page, "electrodes.overrideConfirm");
    QVERIFY(panel && reason && confirm);
    QVERIFY(!panel->isVisible());
    QTest::mouseClick(child<QPushButton>(page, "electrodes.override"), Qt::LeftButton);
    QVERIFY(panel->isVisible());
    QVERIFY(!child<QPushButton>(page, "electrodes.override")->isVisible()); // the panel acts
    QVERIFY(!confirm->isEnabled());
    QTest::keyClicks(reason, QStringLiteral("   "));
    QVERIFY(!confirm->isEnabled()); // blanks are no reason
    QTest::keyClick(reason, Qt::Key_Return);
    QCOMPARE(overridden.count(), 0);
    QVERIFY(child<QLabel>(page, "electrodes.reasonError")->isVisible());
    QVERIFY(panel->isVisible());
    QTest::mouseClick(child<QPushButton>(page, "electrodes.overrideCancel"), Qt::LeftButton);
    QVERIFY(!panel->isVisible());
    QVERIFY(child<QPushButton>(page, "electrodes.override")->isVisible());
    QCOMPARE(overridden.count(), 0);
}

void SessionPagesTest::electrodeCheckOverrideWithReasonReportsTheBadElectrodes() {
    ElectrodeCheckPage page;
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy overridden(&page, &ElectrodeCheckPage::overridden);
    QSignalSpy proceed(&page, &ElectrodeCheckPage::proceed);
    page.setContactQuality(
        kEpoc, allGoodExcept({{"O2", ContactQuality::None}, {"F3", ContactQuality::Bad}}));
    QTest::mouseClick(child<QPushButton>(page, "electrodes.override"), Qt::LeftButton);
    // The question names what is accepted, also while the contact changes under it (in the
    // station's locale's list form, as the program sets it).
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
    const auto restoreLocale = qScopeGuard([&before] { QLocale::setDefault(before); });
    page.setContactQuality({"F3"}, {ContactQuality::Bad});
    QCOMPARE(labelText(page, "electrodes.overridePrompt"),
             QStringLiteral(
                 "Start with poor contact on F3 and O2? The reason is stored with the session."));
    page.setContactQuality({"P8"}, {ContactQuality::Bad});
    QCOMPARE(labelText(page, "electrodes.overridePrompt"),
             QStringLiteral("Start with poor contact on F3, O2 and P8? The reason is stored with "
                            "the session."));
    page.setContactQuality({"P8"}, {ContactQuality::Good});
    auto* reason = child<QLineEdit>(page, "electrodes.reason");
    auto* confirm = child<QPushButton>(page, "electrodes.overrideConfirm");
    QVERIFY(reason && confirm);
    QTest::keyClicks(reason, QStringLiteral("  Patient tired; short session only "));
    QVERIFY(confirm->isEnabled());
    QTest::mouseClick(confirm, Qt::LeftButton);
    QCOMPARE(overridden.count(), 1);
    QCOMPARE(proceed.count(), 0);
    QCOMPARE(overridden.at(0).at(0).toString(),
             QStringLiteral("Patient tired; short session only"));
    // In model order (F7 F3 … O1 O2 …).
    QCOMPARE(overridden.at(0).at(1).toStringList(),
             (QStringList{QStringLiteral("F3"), QStringLiteral("O2")}));
    QVERIFY(!child<QWidget>(page, "electrodes.overridePanel")->isVisible());
}

void SessionPagesTest::electrodeCheckLegendNamesTheColoursInWords() {
    ElectrodeCheckPage page;
    QCOMPARE(labelText(page, "electrodes.legend.good"), QStringLiteral("Good contact"));
    QCOMPARE(labelText(page, "electrodes.legend.fair"), QStringLiteral("Fair contact"));
    QCOMPARE(labelText(page, "electrodes.legend.bad"), QStringLiteral("Bad contact"));
    QCOMPARE(labelText(page, "electrodes.legend.none"), QStringLiteral("No contact"));
    QVERIFY(labelText(page, "electrodes.legend.model").contains(QStringLiteral("model")));
    // Nothing reported yet: every model electrode is listed as without contact.
    QCOMPARE(child<QListWidget>(page, "electrodes.problems")->count(), 12);
    page.setModelChannels({"F3", "F4"});
    QCOMPARE(child<QListWidget>(page, "electrodes.problems")->count(), 2);
    QCOMPARE(page.badModelElectrodes(), (QStringList{QStringLiteral("F3"), QStringLiteral("F4")}));
}

// ---- Calibration ----

void SessionPagesTest::calibrationReadyExplainsTheTrialsAndStarts() {
    CalibrationPage page;
    QSignalSpy start(&page, &CalibrationPage::startRequested);
    page.showReady(15);
    QCOMPARE(page.state(), CalibrationPage::State::Ready);
    auto* states = child<QStackedWidget>(page, "calibration.states");
    QVERIFY(states);
    QCOMPARE(states->currentWidget()->objectName(), QStringLiteral("calibration.state.ready"));
    QCOMPARE(labelText(page, "calibration.explanation"),
             QStringLiteral("15 trials of each: rest and imagine closing the hand."));
    QTest::mouseClick(child<QPushButton>(page, "calibration.start"), Qt::LeftButton);
    QCOMPARE(start.count(), 1);
}

void SessionPagesTest::calibrationReadyAndErrorOfferSkipAndEndSession() {
    CalibrationPage page;
    page.resize(1000, 560);
    page.show();
    QSignalSpy skip(&page, &CalibrationPage::skipRequested);
    QSignalSpy end(&page, &CalibrationPage::endRequested);
    auto* states = child<QStackedWidget>(page, "calibration.states");
    // A cancelled calibration comes back to Ready, and a failed one shows Error: from both the
    // therapist can go on without calibrating, or end the session, without pressing STOP.
    const auto clickIn = [&](const QString& name) {
        auto* button = states->currentWidget()->findChild<QPushButton*>(name);
        QVERIFY2(button != nullptr, qPrintable(name));
        QVERIFY(button->isVisible());
        QVERIFY(button->height() >= 48);
        QTest::mouseClick(button, Qt::LeftButton);
    };
    page.showReady(10);
    QTest::qWait(0);
    clickIn(QStringLiteral("calibration.ready.skip"));
    QCOMPARE(skip.count(), 1);
    // End session asks for a second tap, as on the therapy screen (one tap ended it).
    clickIn(QStringLiteral("calibration.ready.end"));
    QCOMPARE(end.count(), 0);
    QCOMPARE(child<QPushButton>(page, "calibration.ready.end")->text(),
             QStringLiteral("Tap again"));
    clickIn(QStringLiteral("calibration.ready.end"));
    QCOMPARE(end.count(), 1);
    page.showError(QStringLiteral("too few clean trials"));
    QCOMPARE(states->currentWidget()->objectName(), QStringLiteral("calibration.state.error"));
    QTest::qWait(0);
    clickIn(QStringLiteral("calibration.error.skip"));
    QCOMPARE(skip.count(), 2);
    clickIn(QStringLiteral("calibration.error.end"));
    clickIn(QStringLiteral("calibration.error.end"));
    QCOMPARE(end.count(), 2);
    QCOMPARE(child<QPushButton>(page, "calibration.error.skip")->text(),
             QStringLiteral("Skip: therapy with the current model"));
    QCOMPARE(child<QPushButton>(page, "calibration.ready.end")->text(),
             QStringLiteral("End session"));
    // After Cancel the page says what became of the recording (it said nothing), until the
    // next start.
    auto* cancelled = child<QLabel>(page, "calibration.cancelledNotice");
    page.showCancelled(10);
    QCOMPARE(states->currentWidget()->objectName(), QStringLiteral("calibration.state.ready"));
    QVERIFY(cancelled->isVisible());
    QCOMPARE(cancelled->text(),
             QStringLiteral("Calibration cancelled: its recording was discarded and nothing of "
                            "it is used."));
    page.showCue(QStringLiteral("Rest"), false, 4);
    page.showReady(10);
    QVERIFY(!cancelled->isVisible());
    page.showCancelled(10);
    page.showCue(QStringLiteral("Rest"), false, 4);
    QVERIFY(cancelled->isHidden());
}

void SessionPagesTest::calibrationRunningShowsCueCountdownAndProgress() {
    CalibrationPage page;
    QSignalSpy cancel(&page, &CalibrationPage::cancelRequested);
    page.showReady(20);
    page.showCue(QStringLiteral("Imagine closing your hand"), true, 3);
    page.showProgress(6, 40);
    QCOMPARE(page.state(), CalibrationPage::State::Running);
    auto* cue = child<QLabel>(page, "calibration.cue");
    QVERIFY(cue);
    QCOMPARE(cue->text(), QStringLiteral("Imagine closing your hand"));
    QVERIFY(cue->font().pointSizeF() >= 36);
    QVERIFY(cue->styleSheet().contains(QStringLiteral("#2e7d32"))); // the move cue is green
    QCOMPARE(labelText(page, "calibration.countdown"), QStringLiteral("3 s"));
    QCOMPARE(labelText(page, "calibration.trial"), QStringLiteral("Trial 7 of 40"));
    auto* progress = child<QProgressBar>(page, "calibration.progress");
    QCOMPARE(progress->maximum(), 40);
    QCOMPARE(progress->value(), 6);
    page.showCue(QStringLiteral("Rest"), false, 1);
    QCOMPARE(cue->text(), QStringLiteral("Rest"));
    QVERIFY(!cue->styleSheet().contains(QStringLiteral("#2e7d32")));
    QCOMPARE(labelText(page, "calibration.countdown"), QStringLiteral("1 s"));
    page.showProgress(40, 40);
    QCOMPARE(labelText(page, "calibration.trial"), QStringLiteral("Trial 40 of 40"));
    QCOMPARE(progress->value(), 40);
    QTest::mouseClick(child<QPushButton>(page, "calibration.cancel"), Qt::LeftButton);
    QCOMPARE(cancel.count(), 1);
}

void SessionPagesTest::calibrationFittingShowsABusyIndicator() {
    CalibrationPage page;
    page.showFitting();
    QCOMPARE(page.state(), CalibrationPage::State::Fitting);
    QCOMPARE(labelText(page, "calibration.fittingText"),
             QStringLiteral("Cleaning the signal and fitting the decoder to this patient…"));
    auto* busy = child<QProgressBar>(page, "calibration.busy");
    QVERIFY(busy);
    QCOMPARE(busy->minimum(), 0);
    QCOMPARE(busy->maximum(), 0); // indeterminate
    auto* states = child<QStackedWidget>(page, "calibration.states");
    QVERIFY(states->currentWidget()->findChildren<QAbstractButton*>().isEmpty());
}

void SessionPagesTest::calibrationResultComparesWithTheDefaultModel() {
    CalibrationPage page;
    QSignalSpy accept(&page, &CalibrationPage::acceptRequested);
    QSignalSpy reject(&page, &CalibrationPage::rejectRequested);
    QSignalSpy rollback(&page, &CalibrationPage::rollbackRequested);
    page.showResult(sampleCalibration(false));
    QCOMPARE(page.state(), CalibrationPage::State::Result);
    QCOMPARE(labelText(page, "calibration.calibratedAccuracy"), QStringLiteral("78 % [70, 85]"));
    QCOMPARE(labelText(page, "calibration.baseAccuracy"), QStringLiteral("61 % [52, 69]"));
    QCOMPARE(labelText(page, "calibration.trials"), QStringLiteral("Trials: 40"));
    QCOMPARE(labelText(page, "calibration.ica"),
             QStringLiteral("Eye-blink and muscle cleaning: on"));
    // The decoder's name is behind Details (in place, not in a dialog over STOP).
    QCOMPARE(labelText(page, "calibration.decoder"),
             QStringLiteral("Decoder: the best of 3 compared on these trials"));
    auto* details = child<QPushButton>(page, "calibration.decoderDetails");
    QVERIFY(details != nullptr && !details->isHidden());
    QVERIFY(child<QLabel>(page, "calibration.decoderName")->isHidden());
    QTest::mouseClick(details, Qt::LeftButton);
    QVERIFY(!child<QLabel>(page, "calibration.decoderName")->isHidden());
    QCOMPARE(labelText(page, "calibration.decoderName"),
             QStringLiteral("Riemannian minimum distance to mean (MDM)"));
    QCOMPARE(labelText(page, "calibration.verdict"),
             QStringLiteral("The calibration is clearly better than the default model."));
    auto* back = child<QPushButton>(page, "calibration.rollback");
    QVERIFY(back);
    QVERIFY(!back->isEnabled());
    QVERIFY(back->isHidden()); // nothing to roll back to: no greyed button
    QTest::mouseClick(back, Qt::LeftButton);
    QCOMPARE(rollback.count(), 0);
    QTest::mouseClick(child<QPushButton>(page, "calibration.accept"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(page, "calibration.reject"), Qt::LeftButton);
    QCOMPARE(accept.count(), 1);
    QCOMPARE(reject.count(), 1);

    // The base model kept without the cleaning: what was fitted is said not to be used ("on"
    // beside "re-fitted without the eye-blink and muscle cleaning" read as a contradiction).
    CalibrationSummary withoutIca = sampleCalibration(false);
    withoutIca.decoder = QStringLiteral("base-no-ica");
    page.showResult(withoutIca);
    QCOMPARE(labelText(page, "calibration.ica"),
             QStringLiteral("Eye-blink and muscle cleaning: fitted, not used by the chosen "
                            "decoder"));

    // Classifiers are named in words, not by their keys ("logreg" stayed in German and Arabic).
    CalibrationSummary tangent = sampleCalibration(false);
    tangent.decoder = QStringLiteral("ts+logreg");
    page.showResult(tangent);
    QCOMPARE(labelText(page, "calibration.decoderName"),
             QStringLiteral("Riemannian tangent space + logistic regression"));
    tangent.decoder = QStringLiteral("fbcsp+lda-shrinkage");
    page.showResult(tangent);
    QCOMPARE(labelText(page, "calibration.decoderName"),
             QStringLiteral("filter-bank CSP + shrinkage LDA"));

    CalibrationSummary overlapping = sampleCalibration(true);
    overlapping.icaComponentsRemoved.clear();
    overlapping.decoder = QStringLiteral("base");
    overlapping.decodersCompared = 1;
    overlapping.baseAccuracyHigh = 0.72; // the intervals overlap
    page.showResult(overlapping);
    QVERIFY(back->isEnabled());
    QVERIFY(!back->isHidden());
    QCOMPARE(labelText(page, "calibration.ica"),
             QStringLiteral("Eye-blink and muscle cleaning: nothing to remove"));
    QCOMPARE(labelText(page, "calibration.decoder"),
             QStringLiteral("Decoder: fitted to this patient"));
    QCOMPARE(labelText(page, "calibration.decoderName"),
             QStringLiteral("the station's model, re-fitted to this patient"));
    QCOMPARE(labelText(page, "calibration.verdict"),
             QStringLiteral("The difference is within the uncertainty of so few trials."));
    QTest::mouseClick(back, Qt::LeftButton);
    QCOMPARE(rollback.count(), 1);
}

void SessionPagesTest::calibrationErrorShowsTheMessageAndRetries() {
    CalibrationPage page;
    QSignalSpy retry(&page, &CalibrationPage::retryRequested);
    page.showError(QStringLiteral("Only 7 of 40 trials were free of artefacts."));
    QCOMPARE(page.state(), CalibrationPage::State::Error);
    QCOMPARE(labelText(page, "calibration.errorMessage"),
             QStringLiteral("Only 7 of 40 trials were free of artefacts."));
    QTest::mouseClick(child<QPushButton>(page, "calibration.retry"), Qt::LeftButton);
    QCOMPARE(retry.count(), 1);
    page.showReady(20); // Retry leads back to Ready through the controller
    QCOMPARE(page.state(), CalibrationPage::State::Ready);
}

// ---- Therapy screen ----

void SessionPagesTest::therapyHeaderShowsModeTimerTrialAndSuccess() {
    LiveSessionPage page;
    QCOMPARE(labelText(page, "session.mode"), QStringLiteral("Active BCI"));
    page.setMode(TherapyMode::AssistAsNeeded);
    QCOMPARE(labelText(page, "session.mode"), QStringLiteral("Assist as needed"));
    page.setMode(TherapyMode::Passive);
    QCOMPARE(labelText(page, "session.mode"), QStringLiteral("Passive assist"));
    QCOMPARE(labelText(page, "session.elapsed"), QStringLiteral("00:00"));
    page.setElapsed(125.7);
    QCOMPARE(labelText(page, "session.elapsed"), QStringLiteral("02:05"));
    page.setElapsed(3725.0);
    QCOMPARE(labelText(page, "session.elapsed"), QStringLiteral("1:02:05"));
    page.setElapsed(std::nan(""));
    QCOMPARE(labelText(page, "session.elapsed"), QStringLiteral("00:00"));
    page.setTrialProgress(4, 20);
    QCOMPARE(labelText(page, "session.trialProgress"), QStringLiteral("Trial 5 of 20"));
    page.setTrialProgress(20, 20);
    QCOMPARE(labelText(page, "session.trialProgress"), QStringLiteral("Trial 20 of 20"));
    QCOMPARE(labelText(page, "session.trials"), QStringLiteral("Success: none yet"));
    page.setCueCounts(2, 3, 2, 2);
    QCOMPARE(labelText(page, "session.trials"), QStringLiteral("Move 2/3 · rest 2/2"));
    // A hand that never closed is not hidden by good rests.
    page.setCueCounts(0, 2, 1, 1);
    QCOMPARE(labelText(page, "session.trials"), QStringLiteral("Move 0/2 · rest 1/1"));
}

void SessionPagesTest::therapyFeedbackBannerIsColouredAndFades() {
    LiveSessionPage page;
    page.resize(910, 550);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    auto* banner = child<QLabel>(page, "session.feedback");
    QVERIFY(banner);
    QVERIFY(!banner->isVisible());
    page.showTrialFeedback(true, QStringLiteral("Well done! The hand closed."));
    QVERIFY(banner->isVisible());
    QCOMPARE(banner->text(), QStringLiteral("Well done! The hand closed."));
    auto* opacity = qobject_cast<QGraphicsOpacityEffect*>(banner->graphicsEffect());
    QVERIFY(opacity);
    QCOMPARE(opacity->opacity(), 1.0);
    // The banner's colour as drawn: sample near its leading edge, away from the text.
    const auto bannerColour = [&] {
        const QImage image = page.grab(banner->geometry()).toImage();
        return image.pixelColor(10, image.height() / 2);
    };
    QCOMPARE(bannerColour(), QColor(0x2e, 0x7d, 0x32));
    // It fades, then goes.
    QTRY_VERIFY_WITH_TIMEOUT(opacity->opacity() < 0.9, 3000);
    QTRY_VERIFY_WITH_TIMEOUT(!banner->isVisible(), 3000);
    page.showTrialFeedback(false, QString());
    QVERIFY(banner->isVisible());
    QCOMPARE(banner->text(), QStringLiteral("Not this time"));
    QCOMPARE(opacity->opacity(), 1.0);
    QCOMPARE(bannerColour(), QColor(0xf0, 0xb4, 0x29));
}

void SessionPagesTest::therapyPauseToggleAsksAndShowsPaused() {
    LiveSessionPage page;
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy pause(&page, &LiveSessionPage::pauseRequested);
    QSignalSpy resume(&page, &LiveSessionPage::resumeRequested);
    auto* toggle = child<QPushButton>(page, "session.pause");
    auto* badge = child<QLabel>(page, "session.pausedBadge");
    QVERIFY(toggle && badge);
    QCOMPARE(toggle->text(), QStringLiteral("Pause"));
    QVERIFY(!badge->isVisible());
    QTest::mouseClick(toggle, Qt::LeftButton);
    QCOMPARE(pause.count(), 1);
    QCOMPARE(resume.count(), 0);
    QVERIFY(!page.isPaused()); // a view: only the controller pauses
    page.setPaused(true);
    QVERIFY(badge->isVisible());
    QCOMPARE(badge->text(), QStringLiteral("Paused"));
    QCOMPARE(toggle->text(), QStringLiteral("Resume"));
    QTest::mouseClick(toggle, Qt::LeftButton);
    QCOMPARE(resume.count(), 1);
    QCOMPARE(pause.count(), 1);
    page.setPaused(false);
    QVERIFY(!badge->isVisible());
    QCOMPARE(toggle->text(), QStringLiteral("Pause"));
}

void SessionPagesTest::therapyStopAndEndAreAlwaysThere() {
    LiveSessionPage page;
    page.resize(910, 550);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    QSignalSpy stop(&page, &LiveSessionPage::stopRequested);
    QSignalSpy start(&page, &LiveSessionPage::startRequested);
    QSignalSpy end(&page, &LiveSessionPage::endRequested);
    auto* stopButton = child<QPushButton>(page, "session.stop");
    auto* startButton = child<QPushButton>(page, "session.start");
    QVERIFY(stopButton && startButton);
    const auto checkStop = [&] {
        QVERIFY(stopButton->isVisible());
        QVERIFY(stopButton->isEnabled());
        QVERIFY(stopButton->height() >= 64);
        // Red where it is drawn, and nothing painted over it.
        const QImage image = page.grab(stopButton->geometry()).toImage();
        QCOMPARE(image.pixelColor(12, image.height() / 2), QColor(0xc6, 0x28, 0x28));
    };
    checkStop();
    QVERIFY(!startButton->isEnabled());
    // No greyed Start beside STOP: STOP has the whole row under the hand.
    QVERIFY(!startButton->isVisible());
    const int rowWidth = child<QWidget>(page, "session.status")->width();
    QVERIFY2(stopButton->width() >= rowWidth - 2,
             qPrintable(QStringLiteral("%1 < %2").arg(stopButton->width()).arg(rowWidth)));
    page.setPaused(true);
    checkStop();
    page.showTrialFeedback(false, QStringLiteral("Try again"));
    checkStop();
    QTest::mouseClick(stopButton, Qt::LeftButton);
    QCOMPARE(stop.count(), 1);
    page.setStopped(true);
    checkStop();
    QVERIFY(startButton->isEnabled());
    QVERIFY(startButton->isVisible());
    QVERIFY(startButton->height() >= neurohand::test::kPrimaryActionPx);
    QVERIFY(!child<QPushButton>(page, "session.pause")->isEnabled());
    QVERIFY(!child<QPushButton>(page, "session.pause")->isVisible());
    QTest::mouseClick(startButton, Qt::LeftButton);
    QCOMPARE(start.count(), 1);
    page.setStopped(false);
    QVERIFY(!startButton->isEnabled());
    QVERIFY(!startButton->isVisible());
    QVERIFY(child<QPushButton>(page, "session.pause")->isEnabled());
    QVERIFY(child<QPushButton>(page, "session.pause")->isVisible());
    // End session asks for a second tap: one tap alone ends nothing.
    QTest::mouseClick(child<QPushButton>(page, "session.end"), Qt::LeftButton);
    QCOMPARE(end.count(), 0);
    QCOMPARE(child<QPushButton>(page, "session.end")->text(), QStringLiteral("Tap again"));
    {
        // In a full header at the touchscreen's width the confirmation is not cut off.
        auto* endButton = child<QPushButton>(page, "session.end");
        page.setMode(TherapyMode::Passive);
        page.setElapsed(324.0);
        page.setTrialProgress(31, 200);
        page.setCueCounts(1, 14, 16, 16);
        page.setPaused(true);
        page.resize(854, 528);
        QTRY_VERIFY(endButton->width() >=
                    endButton->fontMetrics().horizontalAdvance(endButton->text()) + 16);
        QVERIFY(endButton->geometry().right() <= page.width());
        page.setPaused(false);
    }
    QTest::mouseClick(child<QPushButton>(page, "session.end"), Qt::LeftButton);
    QCOMPARE(end.count(), 1);
    QCOMPARE(child<QPushButton>(page, "session.end")->text(), QStringLiteral("End session"));
}

void SessionPagesTest::therapyStartStaysHiddenWhenNothingAnswersIt() {
    LiveSessionPage page;
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.setStopped(true);
    // Nothing is connected to startRequested: a Start button would do nothing.
    QVERIFY(!child<QPushButton>(page, "session.start")->isVisible());
    QVERIFY(child<QPushButton>(page, "session.stop")->isVisible());
}

void SessionPagesTest::primaryActionsAreAtLeast64PixelsHigh() {
    // Each page at the size it gets inside the main window on the 1024×600 touchscreen.
    const QSize pageArea(854, 544);
    const auto check = [](QWidget& page, const QStringList& names) {
        QCoreApplication::processEvents();
        for (const QString& name : names) {
            auto* button = page.findChild<QAbstractButton*>(name);
            QVERIFY2(button != nullptr && button->isVisible(), qPrintable(name));
        }
        const QStringList low = neurohand::test::lowPrimaryActions(page, names);
        QVERIFY2(low.isEmpty(), qPrintable(low.join(QStringLiteral(", "))));
    };
    ElectrodeCheckPage electrodes;
    electrodes.resize(pageArea);
    electrodes.setModelChannels(kModel);
    electrodes.setContactQuality(kEpoc, allGoodExcept({{"F3", ContactQuality::Bad}}));
    electrodes.show();
    QVERIFY(QTest::qWaitForWindowExposed(&electrodes));
    check(electrodes, {QStringLiteral("electrodes.override")});
    electrodes.setContactQuality(kEpoc, allGoodExcept({}));
    check(electrodes, {QStringLiteral("electrodes.continue")});

    CalibrationPage calibration;
    calibration.resize(pageArea);
    calibration.show();
    QVERIFY(QTest::qWaitForWindowExposed(&calibration));
    calibration.showReady(10);
    check(calibration, {QStringLiteral("calibration.start")});
    calibration.showResult(sampleCalibration(true));
    check(calibration, {QStringLiteral("calibration.accept"), QStringLiteral("calibration.reject"),
                        QStringLiteral("calibration.rollback")});
    calibration.showError(QStringLiteral("Too few clean trials."));
    check(calibration, {QStringLiteral("calibration.retry")});

    LiveSessionPage live;
    live.resize(pageArea);
    fillTherapyScreen(live);
    live.show();
    QVERIFY(QTest::qWaitForWindowExposed(&live));
    check(live, {QStringLiteral("session.stop")});
    QSignalSpy start(&live, &LiveSessionPage::startRequested); // Start shows when answered
    live.setStopped(true);
    check(live, {QStringLiteral("session.stop"), QStringLiteral("session.start")});
}

void SessionPagesTest::therapyScaleButtonsStepTheChannelSpacing() {
    LiveSessionPage page;
    page.setChannels({"F7", "F3", "FC5"}, 128.0);
    auto* up = child<QPushButton>(page, "session.scaleUp");
    auto* down = child<QPushButton>(page, "session.scaleDown");
    auto* channel = child<QComboBox>(page, "session.scaleChannel");
    QVERIFY(up && down && channel);
    QCOMPARE(channel->count(), 4); // all + 3
    QCOMPARE(labelText(page, "session.scaleValue"), QStringLiteral("120 µV"));
    QTest::mouseClick(up, Qt::LeftButton); // larger traces: fewer µV between rows
    for (int c = 0; c < 3; ++c) {
        QCOMPARE(page.traces()->channelScaleUv(c), 80.0);
    }
    QCOMPARE(labelText(page, "session.scaleValue"), QStringLiteral("80 µV"));
    channel->setCurrentIndex(2); // F3 alone
    QTest::mouseClick(down, Qt::LeftButton);
    QTest::mouseClick(down, Qt::LeftButton);
    QCOMPARE(page.traces()->channelScaleUv(1), 160.0);
    QCOMPARE(page.traces()->channelScaleUv(0), 80.0);
    QCOMPARE(page.traces()->channelScaleUv(2), 80.0);
    QCOMPARE(labelText(page, "session.scaleValue"), QStringLiteral("160 µV"));
    channel->setCurrentIndex(0);
    QCOMPARE(labelText(page, "session.scaleValue"), QStringLiteral("mixed"));
    for (int i = 0; i < 20; ++i) {
        QTest::mouseClick(down, Qt::LeftButton);
    }
    QCOMPARE(page.traces()->channelScaleUv(1), 1000.0); // the ladder's end
    QCOMPARE(page.traces()->channelScaleUv(0), 1000.0);
}

void SessionPagesTest::therapyFreezeHoldsTheTracesWhileDataKeepsComing() {
    LiveSessionPage page;
    page.resize(910, 550);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.setChannels({"F7", "F3"}, 128.0);
    page.appendTraces(SampleMatrix::Random(2, 128));
    QTRY_COMPARE(page.traces()->plottedSamples(0), 128);
    auto* freeze = child<QPushButton>(page, "session.freezeTraces");
    QVERIFY(freeze);
    QTest::mouseClick(freeze, Qt::LeftButton);
    QVERIFY(page.traces()->isPaused());
    QCOMPARE(freeze->text(), QStringLiteral("Live traces"));
    page.appendTraces(SampleMatrix::Random(2, 256));
    QCOMPARE(page.traces()->bufferedSamples(), 384); // data keeps coming
    // A check that nothing happens needs time to pass: three replot intervals.
    QTest::qWait(3 * neurohand::ui::EegTraceWidget::kReplotIntervalMs);
    QCOMPARE(page.traces()->plottedSamples(0), 128); // the display is frozen
    QTest::mouseClick(freeze, Qt::LeftButton);
    QVERIFY(!page.traces()->isPaused());
    QCOMPARE(freeze->text(), QStringLiteral("Freeze traces"));
    QTRY_COMPARE(page.traces()->plottedSamples(0), 384);
}

void SessionPagesTest::therapyHandPassesThroughInBetweenPositions() {
    LiveSessionPage page;
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    auto* hand = page.hand();
    QCOMPARE(hand->displayedClosure(), 0.0);
    page.setFingerAngles({120, 120, 120, 120, 120});
    QCOMPARE(hand->displayedClosure(), 0.0); // nothing jumps
    QTRY_VERIFY(hand->displayedClosure() > 0.05 && hand->displayedClosure() < 0.95);
    QTRY_COMPARE(hand->displayedClosure(), 1.0);
    page.setFingerAngles({60, 60, 60, 60, 60});
    QTRY_VERIFY(hand->displayedClosure() < 0.95 && hand->displayedClosure() > 0.55);
    QTRY_COMPARE(hand->displayedClosure(), 0.5); // and rests in between
}

void SessionPagesTest::therapyHandSaysWhenItShowsTheLastKnownPosition() {
    // After a controller restart on a hand that cannot measure its fingers, the picture shows
    // where they were: it says so, except that STOPPED says more.
    LiveSessionPage page;
    fillTherapyScreen(page);
    page.resize(854, 552);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    auto* hand = page.hand();
    QCOMPARE(hand->overlayText(), QString());
    page.setFingerAngles({72, 72, 72, 72, 72});
    page.setFingersLastKnown(true);
    QCOMPARE(hand->overlayText(), QStringLiteral("Last known position"));
    QTRY_VERIFY(hand->displayedClosure() > 0.55);
    keepScreenshot(page.grab().toImage(), QStringLiteral("therapy_last_known_position"));
    page.setStopped(true);
    QCOMPARE(hand->overlayText(), QStringLiteral("STOPPED"));
    page.setStopped(false);
    QCOMPARE(hand->overlayText(), QStringLiteral("Last known position"));
    // The longest of the three languages still fits across the hand (screenshot).
    QTranslator german;
    QVERIFY(german.load(QStringLiteral("neurohand_de"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&german);
    QTRY_COMPARE(hand->overlayText(), QStringLiteral("Letzte bekannte Stellung"));
    keepScreenshot(page.grab().toImage(), QStringLiteral("therapy_last_known_position_de"));
    QCoreApplication::removeTranslator(&german);
    QTRY_COMPARE(hand->overlayText(), QStringLiteral("Last known position"));
    page.setFingersLastKnown(false);
    QCOMPARE(hand->overlayText(), QString());
}

void SessionPagesTest::therapyScreenFitsBesideTheShell() {
    for (const auto direction : {Qt::LeftToRight, Qt::RightToLeft}) {
        QApplication::setLayoutDirection(direction);
        for (const QSize size : {QSize(910, 550), QSize(854, 552)}) {
            LiveSessionPage page;
            fillTherapyScreen(page);
            page.setPaused(true); // the widest header
            page.resize(size);
            page.show();
            QVERIFY(QTest::qWaitForWindowExposed(&page));
            QTRY_COMPARE(page.traces()->plottedSamples(0), 8 * 128);
            QTRY_VERIFY(page.hand()->displayedClosure() > 0.5);
            const QStringList problems = layoutProblems(page);
            QVERIFY2(problems.isEmpty(), qPrintable(QStringLiteral("%1x%2: %3")
                                                        .arg(size.width())
                                                        .arg(size.height())
                                                        .arg(problems.join(QStringLiteral("; ")))));
            auto* stop = child<QPushButton>(page, "session.stop");
            QVERIFY(stop->height() >= 64);
            // Mirrored: the STOP button sits on the trailing side.
            const int centreX = stop->mapTo(&page, stop->rect().center()).x();
            QVERIFY(direction == Qt::LeftToRight ? centreX > size.width() / 2
                                                 : centreX < size.width() / 2);
            keepScreenshot(page.grab().toImage(),
                           QStringLiteral("therapy_%1x%2_%3")
                               .arg(size.width())
                               .arg(size.height())
                               .arg(direction == Qt::LeftToRight ? QStringLiteral("ltr")
                                                                 : QStringLiteral("rtl")));
        }
    }
}

void SessionPagesTest::therapyContactChipsAreColouredByQuality() {
    LiveSessionPage page;
    page.resize(910, 550);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    auto* map = page.headMap();
    QVERIFY(map->isCompact());
    page.setContactQuality(kEpoc, allGoodExcept({{"FC5", ContactQuality::Bad},
                                                 {"O2", ContactQuality::Fair},
                                                 {"AF4", ContactQuality::None}}));
    const QImage image = map->grab().toImage();
    keepScreenshot(image, QStringLiteral("contact_chips"));
    const auto colourAt = [&](const char* label) {
        const QPointF c = map->electrodeCentre(label);
        // Beside the label text, inside the chip.
        return image.pixelColor(static_cast<int>(c.x()) - map->width() / 6,
                                static_cast<int>(c.y()));
    };
    using neurohand::ui::HeadMapWidget;
    QCOMPARE(colourAt("FC5"), HeadMapWidget::colourFor(ContactQuality::Bad));
    QCOMPARE(colourAt("O2"), HeadMapWidget::colourFor(ContactQuality::Fair));
    QCOMPARE(colourAt("AF4"), HeadMapWidget::colourFor(ContactQuality::None));
    QCOMPARE(colourAt("F7"), HeadMapWidget::colourFor(ContactQuality::Good));
    // Anatomical, as on the head: the left hemisphere's electrodes in the first column.
    QVERIFY(map->electrodeCentre("FC5").x() < map->electrodeCentre("FC6").x());
    QVERIFY(map->electrodeCentre("AF3").y() < map->electrodeCentre("O1").y());
}

// ---- Summary ----

void SessionPagesTest::summaryShowsTheFiguresAndTheInterruption() {
    SessionSummaryPage page;
    page.setSummary(sampleSummary(true));
    QCOMPARE(labelText(page, "summary.outcome"),
             QStringLiteral("Session interrupted: STOP pressed"));
    auto* outcome = child<QLabel>(page, "summary.outcome");
    QVERIFY(outcome->styleSheet().contains(QStringLiteral("#b3261e")));
    QVERIFY(outcome->font().bold());
    QVERIFY(outcome->font().pointSizeF() >= 16);
    QCOMPARE(labelText(page, "summary.trials"), QStringLiteral("12"));
    QCOMPARE(labelText(page, "summary.moveCues"), QStringLiteral("83 %"));
    QCOMPARE(labelText(page, "summary.moveCuesCaption"),
             QStringLiteral("Move cues: the patient closed the hand"));
    QCOMPARE(labelText(page, "summary.moveCuesDetail"), QStringLiteral("5 of 6 · 95 % CI 44–97 %"));
    QCOMPARE(labelText(page, "summary.restCues"), QStringLiteral("67 %"));
    QCOMPARE(labelText(page, "summary.balanced"), QStringLiteral("75 %"));
    QCOMPARE(labelText(page, "summary.closures"), QStringLiteral("7"));
    QCOMPARE(labelText(page, "summary.duration"), QStringLiteral("12:34"));
    QCOMPARE(labelText(page, "summary.durationDetail"), QStringLiteral("of it therapy 09:05"));
    QCOMPARE(labelText(page, "summary.latency"), QStringLiteral("42 ms"));
    // Below a millisecond in µs (it said "0 ms"), below ten with a decimal.
    for (const auto& [ms, text] : std::initializer_list<std::pair<double, const char*>>{
             {0.0284, "28 µs"}, {0.4, "400 µs"}, {0.0001, "1 µs"}, {2.46, "2.5 ms"}}) {
        auto fast = sampleSummary(true);
        fast.medianLatencyMs = ms;
        page.setSummary(fast);
        QCOMPARE(labelText(page, "summary.latency"), QString::fromUtf8(text));
    }
    page.setSummary(sampleSummary(true));
    // The code in a first-strong isolate (FSI … PDI): typed text keeps its own direction.
    QCOMPARE(labelText(page, "summary.patient"),
             QStringLiteral("Patient \u2068P-0042\u2069 · Active BCI"));
    page.setSummary(sampleSummary(false));
    QCOMPARE(labelText(page, "summary.outcome"), QStringLiteral("Session completed"));
    QVERIFY(!outcome->styleSheet().contains(QStringLiteral("#b3261e")));
    // Ended with End session: said so, in amber, not in the red of STOP or a fault.
    auto early = sampleSummary(true);
    early.endedEarly = true;
    early.interruptReason = QStringLiteral("ended early");
    page.setSummary(early);
    QCOMPARE(labelText(page, "summary.outcome"), QStringLiteral("Session ended early"));
    QVERIFY(!outcome->styleSheet().contains(QStringLiteral("#b3261e")));
    QVERIFY(outcome->styleSheet().contains(QStringLiteral("#7a4f00")));
    // Writes that failed: trials missing are "NOT SAVED"; when every trial was written (again)
    // the headline does not call 0 trials missing.
    auto unsaved = sampleSummary(false);
    unsaved.trialsNotSaved = 2;
    unsaved.writesFailed = 3;
    page.setSummary(unsaved);
    QCOMPARE(labelText(page, "summary.outcome"),
             QStringLiteral("Session completed\nNOT SAVED: 2 trials missing from the records (3 "
                            "writes failed)"));
    QVERIFY(outcome->styleSheet().contains(QStringLiteral("#b3261e")));
    unsaved.trialsNotSaved = 0;
    page.setSummary(unsaved);
    QVERIFY(!labelText(page, "summary.outcome").contains(QStringLiteral("NOT SAVED")));
    QVERIFY(labelText(page, "summary.outcome").contains(QStringLiteral("Every trial is saved")));
}

void SessionPagesTest::summaryWithoutTrialsShowsDashes() {
    SessionSummaryPage page;
    SessionSummaryData empty;
    empty.interrupted = true;
    empty.durationSec = 5.2;
    page.setSummary(empty);
    QCOMPARE(labelText(page, "summary.outcome"), QStringLiteral("Session interrupted"));
    // A session that never began (another session was live on the records) is not called
    // interrupted.
    SessionSummaryData refused = empty;
    refused.notStarted = true;
    refused.interruptReason = QStringLiteral("another session is live on these records");
    page.setSummary(refused);
    QCOMPARE(labelText(page, "summary.outcome"),
             QStringLiteral("The session did not start: another session is live on these records"));
    page.setSummary(empty);
    QCOMPARE(labelText(page, "summary.trials"), QStringLiteral("0"));
    QCOMPARE(labelText(page, "summary.moveCues"), QStringLiteral("—"));
    QCOMPARE(labelText(page, "summary.balanced"), QStringLiteral("—"));
    QCOMPARE(labelText(page, "summary.balancedDetail"),
             QStringLiteral("No trials were completed."));
    // Without a stored session there is nothing to document against: no dead controls.
    QVERIFY(!child<QWidget>(page, "summary.documentation")->isVisibleTo(&page));
    QCOMPARE(labelText(page, "summary.latency"), QStringLiteral("—"));
    QCOMPARE(labelText(page, "summary.duration"), QStringLiteral("00:05"));
    QCOMPARE(labelText(page, "summary.durationDetail"), QStringLiteral("no therapy ran"));
}

void SessionPagesTest::summaryButtonsAskForANewSessionOrTheRecords() {
    SessionSummaryPage page;
    QSignalSpy again(&page, &SessionSummaryPage::newSessionRequested);
    QSignalSpy records(&page, &SessionSummaryPage::recordsRequested);
    QTest::mouseClick(child<QPushButton>(page, "summary.newSession"), Qt::LeftButton);
    QCOMPARE(again.count(), 1);
    QCOMPARE(records.count(), 0);
    QTest::mouseClick(child<QPushButton>(page, "summary.records"), Qt::LeftButton);
    QCOMPARE(records.count(), 1);
}

// ---- Every page on the screen ----

void SessionPagesTest::everyPageFitsTheScreenInBothDirections() {
    using Maker = std::function<std::unique_ptr<QWidget>()>;
    const std::vector<std::pair<QString, Maker>> pages = {
        {QStringLiteral("electrodes_bad"),
         [] {
             auto page = std::make_unique<ElectrodeCheckPage>();
             page->setContactQuality(kEpoc, allGoodExcept({{"F3", ContactQuality::Bad},
                                                           {"O2", ContactQuality::None},
                                                           {"T7", ContactQuality::Fair}}));
             return page;
         }},
        {QStringLiteral("electrodes_override"),
         [] {
             auto page = std::make_unique<ElectrodeCheckPage>();
             page->setContactQuality(kEpoc, allGoodExcept({{"F3", ContactQuality::Bad},
                                                           {"O2", ContactQuality::None},
                                                           {"P8", ContactQuality::Bad}}));
             page->findChild<QPushButton*>(QStringLiteral("electrodes.override"))->click();
             return page;
         }},
        {QStringLiteral("electrodes_good"),
         [] {
             auto page = std::make_unique<ElectrodeCheckPage>();
             page->setContactQuality(kEpoc, allGoodExcept({{"AF3", ContactQuality::Fair}}));
             return page;
         }},
        {QStringLiteral("calibration_ready"),
         [] {
             auto page = std::make_unique<CalibrationPage>();
             page->showReady(20);
             return page;
         }},
        {QStringLiteral("calibration_running"),
         [] {
             auto page = std::make_unique<CalibrationPage>();
             page->showCue(CalibrationPage::tr("Imagine closing your hand"), true, 3);
             page->showProgress(6, 40);
             return page;
         }},
        {QStringLiteral("calibration_rest"),
         [] {
             auto page = std::make_unique<CalibrationPage>();
             page->showCue(CalibrationPage::tr("Rest"), false, 4);
             page->showProgress(7, 40);
             return page;
         }},
        {QStringLiteral("calibration_fitting"),
         [] {
             auto page = std::make_unique<CalibrationPage>();
             page->showFitting();
             return page;
         }},
        {QStringLiteral("calibration_result"),
         [] {
             auto page = std::make_unique<CalibrationPage>();
             page->showResult(sampleCalibration(true));
             return page;
         }},
        {QStringLiteral("calibration_error"),
         [] {
             auto page = std::make_unique<CalibrationPage>();
             page->showError(QStringLiteral(
                 "Only 7 of 40 trials were free of artefacts: check the electrodes and retry."));
             return page;
         }},
        {QStringLiteral("therapy"),
         [] {
             auto page = std::make_unique<LiveSessionPage>();
             fillTherapyScreen(*page);
             return page;
         }},
        {QStringLiteral("summary_interrupted"),
         [] {
             auto page = std::make_unique<SessionSummaryPage>();
             page->setSummary(sampleSummary(true));
             return page;
         }},
        {QStringLiteral("summary_completed"),
         [] {
             auto page = std::make_unique<SessionSummaryPage>();
             page->setSummary(sampleSummary(false));
             return page;
         }},
        {QStringLiteral("setup"),
         [] {
             // The German setup made the window 1098 px wide (the fatigue and pain steppers
             // beside their captions): an outside audit.
             auto page = std::make_unique<neurohand::ui::SessionSetupPage>();
             page->setSources(
                 {{QStringLiteral("simulated"), QStringLiteral("Simulated EPOC+ (demo)")}});
             page->setBundle(QStringLiteral("/usr/share/neurohand/models/default"),
                             QStringLiteral("mdm on 12 channels"));
             return page;
         }},
    };
    // English in both directions, then the other two languages in their own direction (German
    // has the longest words, Arabic is drawn right to left).
    const std::vector<std::pair<QString, Qt::LayoutDirection>> languages = {
        {QString(), Qt::LeftToRight},
        {QString(), Qt::RightToLeft},
        {QStringLiteral("de"), Qt::LeftToRight},
        {QStringLiteral("ar"), Qt::RightToLeft}};
    for (const auto& [language, direction] : languages) {
        QTranslator translator;
        if (!language.isEmpty()) {
            QVERIFY(
                translator.load(QStringLiteral("neurohand_") + language, QStringLiteral(":/i18n")));
            QCoreApplication::installTranslator(&translator);
        }
        const auto uninstall =
            qScopeGuard([&] { QCoreApplication::removeTranslator(&translator); });
        QApplication::setLayoutDirection(direction);
        const QString suffix =
            (language.isEmpty() ? QString() : language + QLatin1Char('_')) +
            (direction == Qt::LeftToRight ? QStringLiteral("ltr") : QStringLiteral("rtl"));
        for (const auto& [name, make] : pages) {
            auto page = make();
            QCOMPARE(page->layoutDirection(), direction);
            // The page area of the shell (1024×600 minus title bar and rail), then the screen.
            for (const QSize size : {QSize(854, 552), QSize(1024, 600)}) {
                page->resize(size);
                page->show();
                QVERIFY(QTest::qWaitForWindowExposed(page.get()));
                if (auto* live = qobject_cast<LiveSessionPage*>(page.get())) {
                    // Screenshots with the replotted traces and the hand where it was sent.
                    QTRY_COMPARE(live->traces()->plottedSamples(0), 8 * 128);
                    QTRY_VERIFY(live->hand()->displayedClosure() > 0.5);
                }
                QStringList problems = layoutProblems(*page);
                if (page->size() != size) {
                    // A page wider than the area it is given pushes the rest off the screen.
                    problems << QStringLiteral("the page is %1x%2 (at least %3x%4)")
                                    .arg(page->width())
                                    .arg(page->height())
                                    .arg(page->minimumSizeHint().width())
                                    .arg(page->minimumSizeHint().height());
                }
                QVERIFY2(problems.isEmpty(),
                         qPrintable(QStringLiteral("%1 %2 %3x%4: %5")
                                        .arg(name, suffix)
                                        .arg(size.width())
                                        .arg(size.height())
                                        .arg(problems.join(QStringLiteral("; ")))));
                if (size.width() == 854) {
                    keepScreenshot(page->grab().toImage(),
                                   QStringLiteral("%1_%2_854").arg(name, suffix));
                }
            }
            keepScreenshot(page->grab().toImage(), QStringLiteral("%1_%2").arg(name, suffix));
        }
    }
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    QTranslator english;
    if (!neurohand::test::installEnglishCatalogue(english)) {
        qCritical("the English catalogue :/i18n/neurohand_en.qm is missing");
        return 1;
    }
    SessionPagesTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "session_pages_test.moc"
