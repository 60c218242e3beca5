// SPDX-License-Identifier: GPL-3.0-or-later
// Signal insight: the live band-power view, the calibration's signal check and the reference
// sensors (CMS/DRL) in the electrode check.
#include "page_test_support.h"

#include <neurohand/ui/band_power_widget.h>
#include <neurohand/ui/calibration_page.h>
#include <neurohand/ui/eeg_trace_widget.h>
#include <neurohand/ui/electrode_check_page.h>
#include <neurohand/ui/head_map_widget.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/signal_check_widget.h>

#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStackedWidget>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>
#include <numbers>

using neurohand::engine::ContactQuality;
using neurohand::engine::SampleMatrix;
using neurohand::engine::calibration::ElectrodeErd;
using neurohand::engine::calibration::ErdReport;
using neurohand::engine::calibration::ErdVerdict;
using neurohand::test::child;
using neurohand::test::keepScreenshot;
using neurohand::ui::BandPowerWidget;
using neurohand::ui::ElectrodeCheckPage;
using neurohand::ui::HeadMapWidget;

namespace {

const std::vector<std::string> kModel = {"F7", "F3", "FC5", "T7",  "P7", "O1",
                                         "O2", "P8", "T8",  "FC6", "F4", "F8"};
const std::vector<std::string> kSensors = {"AF3", "F7", "F3",  "FC5", "T7", "P7",  "O1",  "O2",
                                           "P8",  "T8", "FC6", "F4",  "F8", "AF4", "CMS", "DRL"};

std::vector<ContactQuality> allGoodBut(ContactQuality cms, ContactQuality drl) {
    std::vector<ContactQuality> q;
    for (const auto& label : kSensors) {
        q.push_back(label == "CMS" ? cms : label == "DRL" ? drl : ContactQuality::Good);
    }
    return q;
}

/// `seconds` of `rows` channels of a 10 Hz rhythm of 10 µV at `rateHz`.
SampleMatrix tenHertz(int rows, double rateHz, double seconds) {
    const auto n = static_cast<Eigen::Index>(seconds * rateHz);
    SampleMatrix x(rows, n);
    for (Eigen::Index r = 0; r < rows; ++r) {
        for (Eigen::Index i = 0; i < n; ++i) {
            x(r, i) = static_cast<float>(
                10.0 * std::sin(2.0 * std::numbers::pi * 10.0 * static_cast<double>(i) / rateHz));
        }
    }
    return x;
}

ErdReport clearDecrease() {
    ErdReport r;
    r.trialsRest = 10;
    r.trialsMove = 10;
    r.tCritical = 3.1;
    r.verdict = ErdVerdict::ClearDecrease;
    r.verdictSensors = {"FC5", "FC6"};
    for (const auto& label : kModel) {
        ElectrodeErd e;
        e.label = label;
        e.muChangePercent = label == "FC5" || label == "FC6" ? -45.0 : -3.0;
        e.betaChangePercent = label == "FC5" ? -22.0 : 4.0;
        e.muT = label == "FC5" || label == "FC6" ? -5.0 : -0.4;
        e.muSignificant = label == "FC5" || label == "FC6";
        r.electrodes.push_back(e);
    }
    return r;
}

} // namespace

class SignalInsightTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void cleanup() { QApplication::setLayoutDirection(Qt::LeftToRight); }

    void headMapDrawsTheReferenceSensorsWithTheirQuality();
    void electrodeCheckSaysPlainlyWhenTheReferenceIsBad();
    void electrodeCheckSaysWhenTheHeadsetDoesNotReportTheReference();
    void electrodeCheckWithAGoodReferenceContinues();

    void bandPowerShowsMuAboveBetaForATenHertzRhythm();
    void bandPowerDoesNotRefreshWhileHidden();
    void therapyScreenSwitchesBetweenTracesAndBandPower();

    void signalCheckWordsEachVerdict();
    void calibrationResultShowsTheSignalCheck();
};

void SignalInsightTest::headMapDrawsTheReferenceSensorsWithTheirQuality() {
    for (const bool compact : {false, true}) {
        HeadMapWidget map;
        map.setCompact(compact);
        map.resize(compact ? 160 : 360, compact ? 300 : 380);
        map.show();
        QVERIFY(QTest::qWaitForWindowExposed(&map));
        QCOMPARE(map.qualityOf("CMS"), ContactQuality::None); // not reported yet: grey
        map.setContactQuality(kSensors, allGoodBut(ContactQuality::Good, ContactQuality::Bad));
        QCOMPARE(map.qualityOf("CMS"), ContactQuality::Good);
        QCOMPARE(map.qualityOf("DRL"), ContactQuality::Bad);
        const QPointF cms = map.electrodeCentre("CMS");
        const QPointF drl = map.electrodeCentre("DRL");
        QVERIFY(map.rect().contains(cms.toPoint()) && map.rect().contains(drl.toPoint()));
        // CMS on the left (behind the left ear), DRL on the right, below the ears.
        QVERIFY(cms.x() < drl.x());
        QVERIFY(cms.y() > map.electrodeCentre("T7").y());
        const QImage image = map.grab().toImage();
        keepScreenshot(image, compact ? QStringLiteral("reference_chips")
                                      : QStringLiteral("reference_head"));
        const qreal ratio = image.devicePixelRatio();
        const auto colourAt = [&](QPointF p) {
            return image.pixelColor(static_cast<int>(p.x() * ratio),
                                    static_cast<int>(p.y() * ratio));
        };
        // The sensor is painted in its quality's colour (a pixel off the centred text).
        const QPointF off(0, compact ? 8 : 9);
        QCOMPARE(colourAt(drl + off), HeadMapWidget::colourFor(ContactQuality::Bad));
        QCOMPARE(colourAt(cms + off), HeadMapWidget::colourFor(ContactQuality::Good));
    }
}

void SignalInsightTest::electrodeCheckSaysPlainlyWhenTheReferenceIsBad() {
    ElectrodeCheckPage page;
    page.resize(1000, 528);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.setContactQuality(kSensors, allGoodBut(ContactQuality::Good, ContactQuality::Bad));
    auto* reference = child<QLabel>(page, "electrodes.reference");
    auto* next = child<QPushButton>(page, "electrodes.continue");
    auto* list = child<QListWidget>(page, "electrodes.problems");
    QVERIFY(reference && next && list);
    QVERIFY2(reference->text().contains(QStringLiteral("poor contact")) &&
                 reference->text().contains(QStringLiteral("Fix the reference first")),
             qPrintable(reference->text()));
    QCOMPARE(page.badReferenceSensors(), QStringList{QStringLiteral("DRL")});
    QVERIFY(page.badModelElectrodes().isEmpty());
    QVERIFY(!next->isEnabled()); // every model electrode "good", yet nothing can be
    QCOMPARE(list->count(), 1);
    QVERIFY2(list->item(0)->text().startsWith(QStringLiteral("DRL (reference): bad contact")),
             qPrintable(list->item(0)->text()));
    QVERIFY(
        child<QLabel>(page, "electrodes.summary")->text().contains(QStringLiteral("reference")));
    QVERIFY(child<QPushButton>(page, "electrodes.override")->isEnabled());
    keepScreenshot(page.grab().toImage(), QStringLiteral("electrodes_reference_bad"));
    QApplication::setLayoutDirection(Qt::RightToLeft);
    QTest::qWait(50); // the layouts follow the direction on the next event loop pass
    keepScreenshot(page.grab().toImage(), QStringLiteral("electrodes_reference_bad_rtl"));
    // The reference fixed: Continue.
    page.setContactQuality({"DRL"}, {ContactQuality::Fair});
    QVERIFY(next->isEnabled());
    QCOMPARE(reference->text(), QStringLiteral("Reference (CMS/DRL): fair contact."));
    QCOMPARE(list->count(), 0);
}

void SignalInsightTest::electrodeCheckSaysWhenTheHeadsetDoesNotReportTheReference() {
    ElectrodeCheckPage page;
    std::vector<std::string> labels(kSensors.begin(), kSensors.begin() + 14);
    page.setContactQuality(labels, std::vector<ContactQuality>(14, ContactQuality::Good));
    auto* reference = child<QLabel>(page, "electrodes.reference");
    QVERIFY(reference);
    QVERIFY2(reference->text().contains(QStringLiteral("not reported")),
             qPrintable(reference->text()));
    QVERIFY(page.badReferenceSensors().isEmpty());
    QVERIFY(child<QPushButton>(page, "electrodes.continue")->isEnabled());
}

void SignalInsightTest::electrodeCheckWithAGoodReferenceContinues() {
    ElectrodeCheckPage page;
    page.setContactQuality(kSensors, allGoodBut(ContactQuality::Good, ContactQuality::Good));
    QCOMPARE(child<QLabel>(page, "electrodes.reference")->text(),
             QStringLiteral("Reference (CMS/DRL): good contact."));
    QVERIFY(child<QPushButton>(page, "electrodes.continue")->isEnabled());
    QCOMPARE(page.headMap()->qualityOf("CMS"), ContactQuality::Good);
}

void SignalInsightTest::bandPowerShowsMuAboveBetaForATenHertzRhythm() {
    BandPowerWidget widget;
    widget.resize(600, 300);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    widget.setChannels(kModel, 250.0);
    widget.appendSamples(tenHertz(12, 250.0, 2.0));
    QTRY_VERIFY(widget.refreshCount() >= 1);
    QCOMPARE(widget.shown().size(), 12U);
    for (const auto& p : widget.shown()) {
        QVERIFY(std::abs(p.muUv2 - 50.0) < 2.5); // a 10 µV sine: 50 µV²
        QVERIFY(p.muUv2 > 100.0 * p.betaUv2);
    }
    keepScreenshot(widget.grab().toImage(), QStringLiteral("band_power"));
    // No new samples, no new refresh.
    const int refreshes = widget.refreshCount();
    QTest::qWait(3 * BandPowerWidget::kRefreshIntervalMs);
    QCOMPARE(widget.refreshCount(), refreshes);
}

void SignalInsightTest::bandPowerDoesNotRefreshWhileHidden() {
    BandPowerWidget widget;
    widget.setChannels(kModel, 250.0);
    widget.appendSamples(tenHertz(12, 250.0, 1.0));
    QTest::qWait(2 * BandPowerWidget::kRefreshIntervalMs + 100);
    QCOMPARE(widget.refreshCount(), 0);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    QTRY_COMPARE(widget.refreshCount(), 1); // what was buffered, at once
}

void SignalInsightTest::therapyScreenSwitchesBetweenTracesAndBandPower() {
    neurohand::ui::LiveSessionPage page;
    page.resize(910, 550);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    page.setChannels(kModel, 250.0);
    auto* toggle = child<QPushButton>(page, "session.bandPowerToggle");
    auto* views = child<QStackedWidget>(page, "session.signalViews");
    QVERIFY(toggle && views);
    QCOMPARE(toggle->text(), QStringLiteral("Band power"));
    QVERIFY(toggle->height() >= 48);
    QCOMPARE(views->currentWidget(), static_cast<QWidget*>(page.traces()));
    QTest::mouseClick(toggle, Qt::LeftButton);
    QCOMPARE(views->currentWidget(), static_cast<QWidget*>(page.bandPower()));
    QCOMPARE(toggle->text(), QStringLiteral("Traces"));
    QVERIFY(page.traces()->isPaused()); // hidden traces do not replot
    QVERIFY(!child<QPushButton>(page, "session.freezeTraces")->isEnabled());
    page.appendTraces(tenHertz(12, 250.0, 2.0));
    QTRY_VERIFY(page.bandPower()->refreshCount() >= 1);
    QCOMPARE(page.traces()->bufferedSamples(), 500); // the traces keep buffering
    keepScreenshot(page.grab().toImage(), QStringLiteral("therapy_band_power"));
    QApplication::setLayoutDirection(Qt::RightToLeft);
    QTest::qWait(50); // the layouts follow the direction on the next event loop pass
    keepScreenshot(page.grab().toImage(), QStringLiteral("therapy_band_power_rtl"));
    QTest::mouseClick(toggle, Qt::LeftButton);
    QCOMPARE(views->currentWidget(), static_cast<QWidget*>(page.traces()));
    QVERIFY(!page.traces()->isPaused());
    QTRY_COMPARE(page.traces()->plottedSamples(0), 500);
}

void SignalInsightTest::signalCheckWordsEachVerdict() {
    using neurohand::ui::SignalCheckWidget;
    ErdReport r = clearDecrease();
    QCOMPARE(SignalCheckWidget::verdictFor(r),
             QStringLiteral("Clear decrease over the motor area (\u202aFC5, FC6\u202c): the brain "
                            "responds."));
    r.verdict = ErdVerdict::NoConsistentChange;
    QVERIFY(SignalCheckWidget::verdictFor(r).startsWith(QStringLiteral("No consistent change")));
    r.verdict = ErdVerdict::ContactPoor;
    r.verdictSensors = {"T8"};
    QVERIFY(SignalCheckWidget::verdictFor(r).startsWith(QStringLiteral("Contact poor on")));
    QVERIFY(SignalCheckWidget::verdictFor(r).contains(QStringLiteral("T8")));
    r.verdict = ErdVerdict::ReferencePoor;
    r.verdictSensors = {"DRL"};
    QVERIFY(SignalCheckWidget::verdictFor(r).contains(QStringLiteral("DRL")));
    r.verdict = ErdVerdict::TooFewTrials;
    QVERIFY(SignalCheckWidget::verdictFor(r).startsWith(QStringLiteral("Too few trials")));
    r.verdict = ErdVerdict::IncreaseOnly;
    QVERIFY(SignalCheckWidget::verdictFor(r).contains(QStringLiteral("rises")));
}

void SignalInsightTest::calibrationResultShowsTheSignalCheck() {
    neurohand::ui::CalibrationPage page;
    page.resize(1000, 528);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    neurohand::ui::CalibrationSummary summary;
    summary.trials = 20;
    summary.accuracy = 0.71;
    summary.accuracyLow = 0.6;
    summary.accuracyHigh = 0.8;
    summary.baseAccuracy = 0.55;
    summary.baseAccuracyLow = 0.45;
    summary.baseAccuracyHigh = 0.65;
    page.showSignalCheck(clearDecrease());
    page.showResult(summary);
    auto* check = page.signalCheck();
    QVERIFY(check != nullptr);
    QVERIFY(check->isVisible());
    QVERIFY(check->verdictText().contains(QStringLiteral("the brain responds")));
    QCOMPARE(check->plot()->plottableCount(), 2);
    QCOMPARE(check->plot()->itemCount(), 2); // two significant bars, two stars
    // The page still fits beside the shell at 1024×600 (the window takes the tallest page's
    // minimum: a taller one pushes STOP off every screen of the session).
    QVERIFY2(page.minimumSizeHint().height() <= 528,
             qPrintable(QString::number(page.minimumSizeHint().height())));
    QVERIFY(page.minimumSizeHint().width() <= 854);
    qInfo("calibration page minimum %dx%d", page.minimumSizeHint().width(),
          page.minimumSizeHint().height());
    keepScreenshot(page.grab().toImage(), QStringLiteral("calibration_signal_check"));
    QApplication::setLayoutDirection(Qt::RightToLeft);
    QTest::qWait(50); // the layouts follow the direction on the next event loop pass
    QVERIFY(check->isVisible());
    keepScreenshot(page.grab().toImage(), QStringLiteral("calibration_signal_check_rtl"));
    // A new calibration starts without the old check (Retry goes straight to the cues).
    page.showCue(QStringLiteral("Rest"), false, 3);
    QVERIFY(!check->hasReport());
    page.showSignalCheck(clearDecrease());
    page.showReady(10);
    QVERIFY(!check->hasReport());
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    SignalInsightTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "signal_insight_test.moc"
