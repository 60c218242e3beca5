// SPDX-License-Identifier: GPL-3.0-or-later
// Switching the language while the session pages exist: every page re-translates its fixed
// texts and re-formats its last shown values (with the locale's digits) from the real Arabic
// translation compiled into neurohand_ui (:/i18n), and returns to English without it.
#include <neurohand/ui/calibration_page.h>
#include <neurohand/ui/eeg_trace_widget.h>
#include <neurohand/ui/electrode_check_page.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/session_summary_page.h>

#include <QAbstractButton>
#include <QApplication>
#include <QLabel>
#include <QLocale>
#include <QTest>
#include <QTranslator>
#include <qcustomplot.h>

#include <memory>

using neurohand::engine::ContactQuality;
using neurohand::ui::CalibrationPage;
using neurohand::ui::CalibrationSummary;
using neurohand::ui::EegTraceWidget;
using neurohand::ui::ElectrodeCheckPage;
using neurohand::ui::LiveSessionPage;
using neurohand::ui::ProbabilityTraceWidget;
using neurohand::ui::SessionSummaryData;
using neurohand::ui::SessionSummaryPage;

namespace {

QString text(const QWidget& page, const char* name) {
    if (const auto* label = page.findChild<QLabel*>(QLatin1String(name))) {
        return label->text();
    }
    if (const auto* button = page.findChild<QAbstractButton*>(QLatin1String(name))) {
        return button->text();
    }
    return QStringLiteral("<missing %1>").arg(QLatin1String(name));
}

} // namespace

class RetranslateTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void pagesFollowALanguageSwitchAndBack();
};

void RetranslateTest::pagesFollowALanguageSwitchAndBack() {
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    // The pages exist, and show values, before the language changes.
    ElectrodeCheckPage electrodes;
    electrodes.setModelChannels({"F3", "F4", "C3"});
    electrodes.setContactQuality({"F3", "F4", "C3"},
                                 {ContactQuality::Good, ContactQuality::Bad, ContactQuality::None});
    CalibrationPage calibration;
    calibration.showProgress(2, 10);
    CalibrationSummary result;
    result.trials = 12;
    result.accuracy = 0.75;
    result.accuracyLow = 0.5;
    result.accuracyHigh = 0.9;
    result.baseAccuracy = 0.5;
    result.baseAccuracyLow = 0.3;
    result.baseAccuracyHigh = 0.7;
    calibration.showResult(result);
    LiveSessionPage live;
    live.setCueCounts(1, 2, 2, 2);
    live.setTrialProgress(2, 10);
    live.setElapsed(65.0);
    SessionSummaryPage summary;
    SessionSummaryData figures;
    figures.trials = 8;
    figures.durationSec = 7.4;
    summary.setSummary(figures);
    auto* probability = live.findChild<ProbabilityTraceWidget*>();
    auto* traces = live.findChild<EegTraceWidget*>();
    QVERIFY(probability != nullptr && traces != nullptr);

    QCOMPARE(text(electrodes, "electrodes.heading"), QStringLiteral("Electrode check"));
    QCOMPARE(text(electrodes, "electrodes.summary"),
             QStringLiteral("2 of 3 model electrodes need attention:"));
    QCOMPARE(text(calibration, "calibration.start"), QStringLiteral("Start calibration"));
    QCOMPARE(text(calibration, "calibration.trial"), QStringLiteral("Trial 3 of 10"));
    QCOMPARE(text(calibration, "calibration.trials"), QStringLiteral("Trials: 12"));
    QCOMPARE(text(live, "session.stop"), QStringLiteral("STOP"));
    QCOMPARE(text(live, "session.trials"), QStringLiteral("Move 1/2 · rest 2/2"));
    QCOMPARE(text(live, "session.elapsed"), QStringLiteral("01:05"));
    QCOMPARE(text(summary, "summary.heading"), QStringLiteral("Session summary"));
    QCOMPARE(text(summary, "summary.duration"), QStringLiteral("00:07"));
    QCOMPARE(text(summary, "summary.newSession"), QStringLiteral("New session"));
    QCOMPARE(probability->plot()->yAxis->label(), QStringLiteral("p(move)"));

    // Arabic: the translation and the locale's Arabic-Indic digits.
    QLocale::setDefault(QLocale(QLocale::Arabic, QLocale::Egypt));
    auto arabic = std::make_unique<QTranslator>();
    QVERIFY(arabic->load(QStringLiteral("neurohand_ar"), QStringLiteral(":/i18n")));
    QVERIFY(QCoreApplication::installTranslator(arabic.get()));
    // Expected texts as in translations/neurohand_ar.ts.
    QTRY_COMPARE(text(electrodes, "electrodes.heading"), QStringLiteral("فحص الأقطاب"));
    QCOMPARE(text(electrodes, "electrodes.summary"),
             QStringLiteral("يحتاج ٢ من أصل ٣ من أقطاب النموذج إلى مراجعة:"));
    QTRY_COMPARE(text(calibration, "calibration.start"), QStringLiteral("بدء المعايرة"));
    QCOMPARE(text(calibration, "calibration.trial"), QStringLiteral("المحاولة ٣ من ١٠"));
    QCOMPARE(text(calibration, "calibration.trials"), QStringLiteral("المحاولات: ١٢"));
    // STOP is its own word, shared with neither Pause nor Paused (catalogue_words_test).
    QTRY_COMPARE(text(live, "session.stop"), QStringLiteral("توقف"));
    QCOMPARE(text(live, "session.pause"), QStringLiteral("إيقاف مؤقت"));
    QCOMPARE(text(live, "session.end"), QStringLiteral("إنهاء الجلسة"));
    // The Arabic comma, not "·": beside "٠" (the Arabic-Indic zero, a dot) it read as two dots.
    QCOMPARE(text(live, "session.trials"), QStringLiteral("الحركة ١/٢، الراحة ٢/٢"));
    QCOMPARE(text(live, "session.trialProgress"), QStringLiteral("المحاولة ٣ من ١٠"));
    QTRY_COMPARE(text(summary, "summary.heading"), QStringLiteral("ملخص الجلسة"));
    QCOMPARE(text(summary, "summary.newSession"), QStringLiteral("جلسة جديدة"));
    QCOMPARE(text(summary, "summary.trials"), QStringLiteral("٨"));
    QCOMPARE(text(summary, "summary.duration"), QStringLiteral("٠٠:٠٧"));
    QCOMPARE(text(live, "session.elapsed"), QStringLiteral("٠١:٠٥"));
    QTRY_COMPARE(probability->plot()->yAxis->label(), QStringLiteral("p(حركة)"));
    QCOMPARE(probability->plot()->xAxis->label(), QStringLiteral("ثانية"));
    // Tick labels in Arabic-Indic digits too (p(move) runs from 0 to 1).
    auto tickText = [probability] {
        return probability->plot()->yAxis->tickVectorLabels().join(QLatin1Char(' '));
    };
    QTRY_VERIFY2(tickText().contains(QChar(0x0660)) && !tickText().contains(QLatin1Char('0')),
                 qPrintable(tickText()));
    // The therapy page removed the EEG plot's time label (the p(move) plot below names it).
    QCOMPARE(traces->plot()->xAxis->label(), QString());

    // Without the translator, English again.
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    QVERIFY(QCoreApplication::removeTranslator(arabic.get()));
    QTRY_COMPARE(text(electrodes, "electrodes.heading"), QStringLiteral("Electrode check"));
    QCOMPARE(text(electrodes, "electrodes.summary"),
             QStringLiteral("2 of 3 model electrodes need attention:"));
    QTRY_COMPARE(text(calibration, "calibration.start"), QStringLiteral("Start calibration"));
    QCOMPARE(text(calibration, "calibration.trial"), QStringLiteral("Trial 3 of 10"));
    QTRY_COMPARE(text(live, "session.stop"), QStringLiteral("STOP"));
    QCOMPARE(text(live, "session.trials"), QStringLiteral("Move 1/2 · rest 2/2"));
    QTRY_COMPARE(text(summary, "summary.heading"), QStringLiteral("Session summary"));
    QTRY_COMPARE(probability->plot()->yAxis->label(), QStringLiteral("p(move)"));
    QCOMPARE(probability->plot()->xAxis->label(), QStringLiteral("seconds"));
    QTRY_VERIFY2(tickText().contains(QLatin1Char('0')) && !tickText().contains(QChar(0x0660)),
                 qPrintable(tickText()));
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    RetranslateTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "retranslate_test.moc"
