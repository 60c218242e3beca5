// SPDX-License-Identifier: GPL-3.0-or-later
#include "page_test_support.h"

#include <neurohand/ui/eeg_trace_widget.h>
#include <neurohand/ui/hand_safety_bar.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/head_map_widget.h>
#include <neurohand/ui/main_window.h>

#include <QApplication>
#include <QImage>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTranslator>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <cmath>

using neurohand::engine::ContactQuality;
using neurohand::engine::SampleMatrix;
using neurohand::test::keepScreenshot;

class WidgetsTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void handAnimatesToTheTargetAnglesAndClampsThem();
    void closedHandLooksDifferentFromOpenHand();
    void leftHandIsTheMirrorImageOfTheRightHand();
    void headMapColoursEachElectrodeByItsQuality();
    void tracesCoalesceManyBlocksIntoOneReplot();
    void tracesKeepOnlyTheVisibleWindow();
    void pausedTracesDoNotReplot();
    void denseTracesAreHandedToThePlotAsMinAndMaxPerPixelColumn();
    void repeatedHandAnglesDrawNothingNew();
    void probabilityTraceShowsThresholdLines();
    void handSafetyBarAsksOnceAndLiesOverItsHostWithoutResizingIt();
    void handSafetyBarLeavesTheSessionHeaderReachableWhileItIsShown();
    void handSafetyBarShowsTheLongestPromptWholeAtTheTouchscreensWidth();
};

void WidgetsTest::handAnimatesToTheTargetAnglesAndClampsThem() {
    neurohand::ui::HandWidget hand;
    hand.resize(320, 360);
    hand.show();
    QVERIFY(QTest::qWaitForWindowExposed(&hand));
    hand.setFingerAngles({120, 120, 200, -10, 60});
    QTRY_COMPARE(hand.displayedAngles()[0], 120.0);
    QTRY_COMPARE(hand.displayedAngles()[2], 120.0); // clamped to the range
    QTRY_COMPARE(hand.displayedAngles()[3], 0.0);   // clamped to open
    QTRY_COMPARE(hand.displayedAngles()[4], 60.0);
    QCOMPARE(hand.displayedClosure(), (120.0 + 120 + 120 + 0 + 60) / 120.0 / 5.0);
}

void WidgetsTest::closedHandLooksDifferentFromOpenHand() {
    neurohand::ui::HandWidget hand;
    hand.resize(320, 360);
    hand.show();
    QVERIFY(QTest::qWaitForWindowExposed(&hand));
    const QImage open = hand.grab().toImage();
    hand.setFingerAngles({120, 120, 120, 120, 120});
    QTRY_COMPARE(hand.displayedClosure(), 1.0);
    const QImage closed = hand.grab().toImage();
    keepScreenshot(open, QStringLiteral("hand_open"));
    keepScreenshot(closed, QStringLiteral("hand_closed"));
    QCOMPARE(open.size(), closed.size());
    // Closed fingers are foreshortened: the top quarter of the widget (finger tips when open)
    // holds far fewer skin-coloured pixels.
    auto skinPixelsInTopQuarter = [](const QImage& image) {
        int count = 0;
        for (int y = 0; y < image.height() / 4; ++y) {
            for (int x = 0; x < image.width(); ++x) {
                const QColor c = image.pixelColor(x, y);
                if (c.red() > 180 && c.green() > 120 && c.green() < 210 && c.blue() < 170) {
                    ++count;
                }
            }
        }
        return count;
    };
    const int openSkin = skinPixelsInTopQuarter(open);
    const int closedSkin = skinPixelsInTopQuarter(closed);
    QVERIFY2(openSkin > 500, qPrintable(QString::number(openSkin)));
    QVERIFY2(closedSkin < openSkin / 4,
             qPrintable(QStringLiteral("open %1 closed %2").arg(openSkin).arg(closedSkin)));
}

void WidgetsTest::leftHandIsTheMirrorImageOfTheRightHand() {
    neurohand::ui::HandWidget hand;
    hand.resize(320, 360);
    hand.show();
    QVERIFY(QTest::qWaitForWindowExposed(&hand));
    hand.setFingerAngles({30, 90, 60, 20, 110}); // asymmetric, so a mirror shows
    QTRY_COMPARE(hand.displayedAngles()[4], 110.0);
    QCOMPARE(hand.side(), neurohand::ui::HandWidget::Side::Right);
    const QImage right = hand.grab().toImage().convertToFormat(QImage::Format_RGB32);
    hand.setSide(neurohand::ui::HandWidget::Side::Left);
    const QImage left = hand.grab().toImage().convertToFormat(QImage::Format_RGB32);
    keepScreenshot(left, QStringLiteral("hand_left"));
    // Pixels that differ clearly (more than antialiasing noise) between two images.
    auto differing = [](const QImage& a, const QImage& b) {
        int count = 0;
        for (int y = 0; y < a.height(); ++y) {
            for (int x = 0; x < a.width(); ++x) {
                const QColor ca = a.pixelColor(x, y);
                const QColor cb = b.pixelColor(x, y);
                if (std::abs(ca.red() - cb.red()) + std::abs(ca.green() - cb.green()) +
                        std::abs(ca.blue() - cb.blue()) >
                    60) {
                    ++count;
                }
            }
        }
        return count;
    };
    const int total = right.width() * right.height();
    const int asDrawn = differing(right, left);
    const int mirrored = differing(right.mirrored(true, false), left);
    // The left hand is not the right one (the thumb changes side) ...
    QVERIFY2(asDrawn > total / 50, qPrintable(QString::number(asDrawn)));
    // ... but is its mirror image, up to the odd antialiased edge pixel.
    QVERIFY2(mirrored < total / 500,
             qPrintable(QStringLiteral("%1 of %2 pixels differ").arg(mirrored).arg(total)));
}

void WidgetsTest::headMapColoursEachElectrodeByItsQuality() {
    neurohand::ui::HeadMapWidget map;
    map.resize(360, 380);
    map.show();
    QVERIFY(QTest::qWaitForWindowExposed(&map));
    map.setContactQuality({"O1", "FC5", "AF3", "T8"}, {ContactQuality::Good, ContactQuality::Bad,
                                                       ContactQuality::Fair, ContactQuality::None});
    QCOMPARE(map.qualityOf("FC5"), ContactQuality::Bad);
    QCOMPARE(map.qualityOf("C3"), ContactQuality::None);
    const QImage image = map.grab().toImage();
    keepScreenshot(image, QStringLiteral("head_map"));
    const auto colourAt = [&](const char* label) {
        const QPointF c = map.electrodeCentre(label);
        // Just left of the label text, inside the disc.
        return image.pixelColor(static_cast<int>(c.x()) - 11, static_cast<int>(c.y()) + 9);
    };
    QCOMPARE(colourAt("O1"), neurohand::ui::HeadMapWidget::colourFor(ContactQuality::Good));
    QCOMPARE(colourAt("FC5"), neurohand::ui::HeadMapWidget::colourFor(ContactQuality::Bad));
    QCOMPARE(colourAt("AF3"), neurohand::ui::HeadMapWidget::colourFor(ContactQuality::Fair));
    QCOMPARE(colourAt("T8"), neurohand::ui::HeadMapWidget::colourFor(ContactQuality::None));
}

void WidgetsTest::tracesCoalesceManyBlocksIntoOneReplot() {
    neurohand::ui::EegTraceWidget traces;
    traces.resize(700, 400);
    traces.show();
    QVERIFY(QTest::qWaitForWindowExposed(&traces));
    traces.setChannels({"F7", "F3", "FC5"}, 128.0);
    QTRY_COMPARE(traces.refreshCount(), 1);
    const int before = traces.refreshCount();
    for (int i = 0; i < 50; ++i) {
        traces.appendSamples(SampleMatrix::Constant(3, 4, static_cast<float>(i)));
    }
    // Nothing replots synchronously; the single-shot timer fires once for all 50 blocks.
    QCOMPARE(traces.refreshCount(), before);
    QTRY_COMPARE(traces.refreshCount(), before + 1);
    QCOMPARE(traces.plottedSamples(0), 200);
    QCOMPARE(traces.plot()->graphCount(), 3);
}

void WidgetsTest::tracesKeepOnlyTheVisibleWindow() {
    neurohand::ui::EegTraceWidget traces;
    traces.resize(700, 300);
    traces.setChannels({"O1", "O2"}, 128.0);
    traces.setWindowSec(5.0);
    for (int i = 0; i < 20; ++i) {
        traces.appendSamples(SampleMatrix::Random(2, 64));
    }
    QCOMPARE(traces.bufferedSamples(), 640); // 5 s × 128 Hz of the 1280 appended
    QTRY_COMPARE(traces.plottedSamples(1), 640);
    keepScreenshot(traces.grab().toImage(), QStringLiteral("eeg_traces"));
    traces.setWindowSec(30.0); // clamped to 10 s
    QCOMPARE(traces.bufferedSamples(), 1280);
}

void WidgetsTest::pausedTracesDoNotReplot() {
    neurohand::ui::EegTraceWidget traces;
    traces.setChannels({"T7"}, 128.0);
    QTRY_VERIFY(traces.refreshCount() >= 1);
    traces.setPaused(true);
    const int frozen = traces.refreshCount();
    traces.appendSamples(SampleMatrix::Random(1, 128));
    // A check that nothing happens needs time to pass: three replot intervals.
    QTest::qWait(3 * neurohand::ui::EegTraceWidget::kReplotIntervalMs);
    QCOMPARE(traces.refreshCount(), frozen);
    QCOMPARE(traces.bufferedSamples(), 128); // still buffered while paused
    traces.setPaused(false);
    QTRY_COMPARE(traces.refreshCount(), frozen + 1);
    QCOMPARE(traces.plottedSamples(0), 128);
}

void WidgetsTest::denseTracesAreHandedToThePlotAsMinAndMaxPerPixelColumn() {
    neurohand::ui::EegTraceWidget traces;
    traces.resize(400, 300);
    traces.show();
    QVERIFY(QTest::qWaitForWindowExposed(&traces));
    traces.setChannels({"F7", "F3"}, 256.0);
    traces.setWindowSec(8.0);
    // 8 s at 256 Hz: 2048 samples in a plot some 380 pixels wide. A spike of +500 µV and a dip
    // of -500 µV in the middle must survive the reduction.
    SampleMatrix samples = SampleMatrix::Random(2, 2048);
    samples(0, 1000) = 500.0F;
    samples(0, 1001) = -500.0F;
    traces.appendSamples(samples);
    QTRY_COMPARE(traces.plottedSamples(0), 2048);
    const int columns = traces.plot()->axisRect()->width();
    QVERIFY(columns > 0);
    QVERIFY2(
        traces.plottedPoints(0) <= 2 * columns + 4,
        qPrintable(
            QStringLiteral("%1 points, %2 columns").arg(traces.plottedPoints(0)).arg(columns)));
    QVERIFY(traces.plottedPoints(0) > columns / 2);
    double low = 1e9;
    double high = -1e9;
    double previousKey = -1e9;
    for (auto it = traces.plot()->graph(0)->data()->constBegin();
         it != traces.plot()->graph(0)->data()->constEnd(); ++it) {
        low = std::min(low, it->value);
        high = std::max(high, it->value);
        QVERIFY(it->key > previousKey); // in time order, one point per sample time
        previousKey = it->key;
    }
    // Row 1 (the top channel) ± the spike over the 120 µV spacing, after centring on the mean.
    QVERIFY2(high > 1.0 + 400.0 / 120.0, qPrintable(QString::number(high)));
    QVERIFY2(low < 1.0 - 400.0 / 120.0, qPrintable(QString::number(low)));
    // A sparse trace keeps every sample.
    traces.setWindowSec(5.0);
    traces.setChannels({"O1"}, 32.0);
    traces.appendSamples(SampleMatrix::Random(1, 160));
    QTRY_COMPARE(traces.plottedSamples(0), 160);
    QCOMPARE(traces.plottedPoints(0), 160);
}

void WidgetsTest::repeatedHandAnglesDrawNothingNew() {
    neurohand::ui::HandWidget hand;
    hand.resize(240, 300);
    hand.show();
    QVERIFY(QTest::qWaitForWindowExposed(&hand));
    hand.setFingerAngles({60, 60, 60, 60, 60});
    QTRY_COMPARE(hand.displayedClosure(), 0.5);
    const QImage settled = hand.grab().toImage();
    // The same angles again, as the hand's status repeats them: nothing moves or changes.
    for (int i = 0; i < 10; ++i) {
        hand.setFingerAngles({60, 60, 60, 60, 60});
        hand.setMaxAngle(120.0);
    }
    QCOMPARE(hand.displayedClosure(), 0.5);
    QCOMPARE(hand.grab().toImage(), settled);
    // The cached artwork follows a resize and the side.
    hand.resize(300, 360);
    QTRY_COMPARE(hand.size(), QSize(300, 360));
    const QImage right = hand.grab().toImage();
    QVERIFY(right.size() != settled.size());
    hand.setSide(neurohand::ui::HandWidget::Side::Left);
    QVERIFY(hand.grab().toImage() != right);
    hand.setSide(neurohand::ui::HandWidget::Side::Right);
    QCOMPARE(hand.grab().toImage(), right);
}

void WidgetsTest::probabilityTraceShowsThresholdLines() {
    neurohand::ui::ProbabilityTraceWidget trace;
    trace.setThresholds(0.7, 0.3);
    for (int i = 0; i < 40; ++i) {
        trace.appendProbability(i * 0.125, i < 20 ? 0.2 : 0.9, i >= 24);
    }
    QTRY_COMPARE(trace.plottedPoints(), 40);
    QCOMPARE(trace.plot()->graph(2)->data()->at(0)->value, 0.7);
    QCOMPARE(trace.plot()->graph(3)->data()->at(0)->value, 0.3);
}

void WidgetsTest::handSafetyBarAsksOnceAndLiesOverItsHostWithoutResizingIt() {
    QWidget host;
    auto* layout = new QVBoxLayout(&host);
    auto* page = new QLabel(QStringLiteral("page"));
    layout->addWidget(page);
    host.resize(854, 528); // the session area at 1024x600
    auto* bar = new neurohand::ui::HandSafetyBar(QStringLiteral("bar"), &host);
    bar->setOverlayOf(&host);
    host.show();
    QVERIFY(QTest::qWaitForWindowExposed(&host));
    QVERIFY(!bar->isVisible());
    QSignalSpy confirmed(bar, &neurohand::ui::HandSafetyBar::confirmed);
    bar->showPrompt(QStringLiteral("The hand's motors are off."),
                    QStringLiteral("Hand is open: switch on"), false);
    auto* button = host.findChild<QPushButton*>(QStringLiteral("bar.confirm"));
    QVERIFY(button != nullptr && button->isVisible());
    QVERIFY(button->height() >= 64); // a primary action on the touchscreen
    QVERIFY(bar->prompting());
    QCOMPARE(bar->geometry().top(), 0);
    QCOMPARE(bar->width(), host.width());
    QCOMPARE(host.size(), QSize(854, 528)); // over the page, not taking room from it
    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(confirmed.count(), 1);
    // A message has no button, and a passing one goes by itself.
    bar->showMessage(QStringLiteral("The exoskeleton is connected again."), false, 200);
    QVERIFY(!button->isVisible());
    QVERIFY(!bar->prompting());
    QTRY_VERIFY(!bar->isVisible());
    host.resize(1000, 528);
    bar->showMessage(QStringLiteral("Paused"), true);
    QTRY_COMPARE(bar->width(), 1000);
}

void WidgetsTest::handSafetyBarLeavesTheSessionHeaderReachableWhileItIsShown() {
    // A records failure pauses the session with a message that stays until it resumes: over the
    // header it hid Resume and End session, leaving only STOP.
    QWidget host;
    auto* layout = new QVBoxLayout(&host);
    auto* header = new QPushButton(QStringLiteral("End session"));
    header->setMinimumHeight(64);
    layout->addWidget(header);
    layout->addWidget(new QLabel(QStringLiteral("page")), 1);
    host.resize(854, 528);
    auto* bar = new neurohand::ui::HandSafetyBar(QStringLiteral("bar"), &host);
    bar->setOverlayOf(&host);
    bar->keepClearOf(header);
    host.show();
    QVERIFY(QTest::qWaitForWindowExposed(&host));
    bar->showMessage(QStringLiteral("The records could not be saved. The session is paused."),
                     true);
    QVERIFY(bar->isVisible());
    QVERIFY(bar->geometry().top() >= header->geometry().bottom());
    QVERIFY(!bar->geometry().intersects(header->geometry()));
    QSignalSpy clicked(header, &QPushButton::clicked);
    QTest::mouseClick(header, Qt::LeftButton);
    QCOMPARE(clicked.count(), 1);
    // Another step of the session without that header: the bar lies over the top again.
    header->hide();
    QTRY_COMPARE(bar->geometry().top(), 0);
    // A second widget to keep clear (the setup's patient line): the visible one counts.
    auto* patient = new QLabel(QStringLiteral("Patient P-0007 · Samira Nasser"), &host);
    patient->setGeometry(0, 0, 400, 40);
    bar->keepClearOf(patient);
    patient->show();
    QTRY_VERIFY(bar->geometry().top() >= 40);
    patient->hide();
    header->show();
    QTRY_VERIFY(bar->geometry().top() >= header->geometry().bottom());
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    WidgetsTest test;
    return QTest::qExec(&test, argc, argv);
}

void WidgetsTest::handSafetyBarShowsTheLongestPromptWholeAtTheTouchscreensWidth() {
    // The switch-on prompt after a controller restart mid-flexion, in German (the longest of
    // the three languages), as the session controller words it: no line of it may be cut off.
    QTranslator german;
    QVERIFY(german.load(QStringLiteral("neurohand_de"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&german);
    const QString text =
        QCoreApplication::translate(
            "neurohand::app::SessionController",
            "The hand's controller restarted while the fingers were closed to %1°. They may still "
            "be closed: open the patient's hand fully, check that it is relaxed, then switch the "
            "motors on.")
            .arg(72);
    const QString button =
        QCoreApplication::translate("neurohand::app::SessionController", "Hand is open: switch on");
    QCoreApplication::removeTranslator(&german);
    QVERIFY(text.startsWith(QStringLiteral("Die Steuerung der Hand")));
    QWidget host;
    auto* layout = new QVBoxLayout(&host);
    layout->addWidget(new QLabel(QStringLiteral("page")));
    host.resize(854, 528); // the session area at 1024x600
    auto* bar = new neurohand::ui::HandSafetyBar(QStringLiteral("bar"), &host);
    bar->setOverlayOf(&host);
    host.show();
    QVERIFY(QTest::qWaitForWindowExposed(&host));
    bar->showPrompt(text, button, false);
    auto* label = host.findChild<QLabel*>(QStringLiteral("bar.text"));
    QVERIFY(label != nullptr && label->isVisible());
    QTRY_VERIFY(label->height() >= label->heightForWidth(label->width()));
    QVERIFY(bar->geometry().bottom() < host.height() / 2); // the page below stays in sight
    auto* confirm = host.findChild<QPushButton*>(QStringLiteral("bar.confirm"));
    QVERIFY(confirm != nullptr && confirm->isVisible());
    QVERIFY(confirm->width() >= confirm->sizeHint().width());
    neurohand::test::keepScreenshot(host.grab().toImage(),
                                    QStringLiteral("de_hand_restart_prompt"));
}

#include "widgets_test.moc"
