// SPDX-License-Identifier: GPL-3.0-or-later
// The patient's full-screen cue view, its STOP (the therapy screen's STOP, through the
// session presenter), the cue sounds and their volume setting. Offscreen; no sound card needed.
#include "page_test_support.h"
#include "session_controller.h"
#include "source_registry.h"
#include "workstation.h"

#include <neurohand/engine/exo/protocol.h>
#include <neurohand/ui/cue_sounds.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/patient_view.h>
#include <neurohand/ui/settings_page.h>

#include <QAudio>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSoundEffect>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QtEndian>

#include <cmath>

using neurohand::app::SessionController;
using neurohand::ui::CueSounds;
using neurohand::ui::LiveSessionPage;
using neurohand::ui::PatientCue;
using neurohand::ui::PatientView;
using neurohand::ui::SettingsPage;

using neurohand::test::child;

namespace {

std::uint32_t le32(const QByteArray& bytes, int at) {
    return qFromLittleEndian<std::uint32_t>(bytes.constData() + at);
}
std::uint16_t le16(const QByteArray& bytes, int at) {
    return qFromLittleEndian<std::uint16_t>(bytes.constData() + at);
}

PatientCue cue(PatientCue::Stage stage, bool move, double secondsLeft, int trial, int total) {
    PatientCue c;
    c.stage = stage;
    c.move = move;
    c.secondsLeft = secondsLeft;
    c.trial = trial;
    c.total = total;
    return c;
}

} // namespace

class PatientViewTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void opensFullScreenOverTheTouchscreenWithoutTherapistControls();
    void aLongPressOnTherapistReturnsAndATapDoesNot();
    void opensOnTheSecondDisplayByItselfWhenOneIsAttached();
    void cueTextAndCountdownFollowThePresenter();
    void eachNewCuePlaysItsSoundOnceAndATrialEndsWithItsOwn();
    void feedbackEncouragesAndNeverBlames();
    void stopOnThePatientViewIsTheTherapyScreensStop();
    void stopOnThePatientViewStopsARunningSession();
    void volumeSettingPersistsAndIsAppliedToTheSoundPlayer();
    void wavGeneratorWritesAValidRiffWaveHeader();
    void soundsPrepareIntoAFolderAndPlayWithoutASoundCard();

private:
    QTemporaryDir m_dir;
};

void PatientViewTest::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(m_dir.isValid());
}

void PatientViewTest::opensFullScreenOverTheTouchscreenWithoutTherapistControls() {
    PatientView view;
    QCOMPARE(view.placement(), PatientView::Placement::Hidden);
    QVERIFY(view.isWindow());
    QSignalSpy placed(&view, &PatientView::placementChanged);
    view.showOnTouchscreen();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCOMPARE(view.placement(), PatientView::Placement::Touchscreen);
    QCOMPARE(placed.count(), 1);
    QVERIFY(view.isFullScreen());
    QVERIFY(view.windowState().testFlag(Qt::WindowFullScreen));
    QCOMPARE(view.screen(), QGuiApplication::primaryScreen());

    // STOP is large and on the screen; the therapist's way back is there; nothing else acts.
    auto* stop = child<QPushButton>(view, "patient.stop");
    QVERIFY(stop != nullptr);
    QTRY_VERIFY(stop->isVisible());
    QVERIFY(stop->isEnabled());
    QVERIFY2(stop->height() >= 96 && stop->width() >= 200,
             qPrintable(QStringLiteral("%1x%2").arg(stop->width()).arg(stop->height())));
    QVERIFY(view.rect().contains(QRect(stop->mapTo(&view, QPoint(0, 0)), stop->size())));
    auto* therapist = child<QPushButton>(view, "patient.therapist");
    QVERIFY(therapist != nullptr && therapist->isVisible());
    const auto buttons = view.findChildren<QAbstractButton*>();
    QCOMPARE(buttons.size(), 2);
    QVERIFY(view.findChild<neurohand::ui::HandWidget*>() != nullptr);
    QVERIFY(view.findChild<QWidget*>(QStringLiteral("session.traces")) == nullptr);

    // Without a session and a second display, setSessionActive(false) takes it away.
    view.setSessionActive(false);
    QTRY_VERIFY(!view.isVisible());
    QCOMPARE(view.placement(), PatientView::Placement::Hidden);
}

void PatientViewTest::aLongPressOnTherapistReturnsAndATapDoesNot() {
    PatientView view;
    view.setHoldMs(300);
    view.showOnTouchscreen();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QSignalSpy returned(&view, &PatientView::therapistReturned);
    auto* therapist = child<QPushButton>(view, "patient.therapist");
    QVERIFY(therapist != nullptr);

    // A tap (a patient's brush) does nothing.
    QTest::mouseClick(therapist, Qt::LeftButton);
    QTest::qWait(500);
    QCOMPARE(returned.count(), 0);
    QVERIFY(view.isVisible());

    QTest::mousePress(therapist, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(returned.count(), 1, 3000);
    QTest::mouseRelease(therapist, Qt::LeftButton);
    QTRY_VERIFY(!view.isVisible());
    QCOMPARE(view.placement(), PatientView::Placement::Hidden);
}

void PatientViewTest::opensOnTheSecondDisplayByItselfWhenOneIsAttached() {
    // ctest runs this once more with two offscreen screens (tests/ui/two_screens.json).
    if (QGuiApplication::screens().size() < 2) {
        QSKIP("one screen: run with QT_QPA_PLATFORM=offscreen:configfile=two_screens.json");
    }
    QScreen* second = PatientView::secondScreen();
    QVERIFY(second != nullptr && second != QGuiApplication::primaryScreen());
    PatientView view;
    view.setSessionActive(true);
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCOMPARE(view.placement(), PatientView::Placement::SecondScreen);
    QVERIFY(view.isFullScreen());
    QCOMPARE(view.screen(), second);
    QTRY_COMPARE(view.geometry(), second->geometry());
    // The therapist has the therapy screen: no way back to show, STOP stays.
    QVERIFY(!child<QPushButton>(view, "patient.therapist")->isVisible());
    QTRY_VERIFY(child<QPushButton>(view, "patient.stop")->isVisible());

    // Over the touchscreen on request; the long press returns it to the second display.
    view.setHoldMs(100);
    view.showOnTouchscreen(QGuiApplication::primaryScreen());
    QCOMPARE(view.placement(), PatientView::Placement::Touchscreen);
    QTRY_COMPARE(view.screen(), QGuiApplication::primaryScreen());
    QVERIFY(view.isFullScreen());
    auto* therapist = child<QPushButton>(view, "patient.therapist");
    QTRY_VERIFY(therapist->isVisible());
    QSignalSpy returned(&view, &PatientView::therapistReturned);
    QTest::mousePress(therapist, Qt::LeftButton);
    QTRY_COMPARE(returned.count(), 1);
    QTest::mouseRelease(therapist, Qt::LeftButton);
    QCOMPARE(view.placement(), PatientView::Placement::SecondScreen);
    QTRY_COMPARE(view.screen(), second);
    QVERIFY(view.isVisible() && view.isFullScreen());

    // The session over: it leaves the second display too.
    view.setSessionActive(false);
    QTRY_VERIFY(!view.isVisible());
    QCOMPARE(view.placement(), PatientView::Placement::Hidden);
}

void PatientViewTest::cueTextAndCountdownFollowThePresenter() {
    PatientView view;
    view.resize(1024, 600);
    view.showWaiting();
    QVERIFY(view.cueText().contains(QStringLiteral("wait")));
    QVERIFY(view.countdownText().isEmpty());

    view.showCue(cue(PatientCue::Stage::GetReady, false, 2.4, -1, 4));
    QCOMPARE(view.cueText(), QStringLiteral("Get ready"));
    QCOMPARE(view.countdownText(), QStringLiteral("3 s"));

    view.showCue(cue(PatientCue::Stage::Cue, true, 4.0, 0, 4));
    QCOMPARE(view.cueText(), QStringLiteral("Imagine closing your hand"));
    QCOMPARE(view.countdownText(), QStringLiteral("4 s"));
    QCOMPARE(child<QLabel>(view, "patient.progress")->text(), QStringLiteral("1 of 4"));
    view.showCue(cue(PatientCue::Stage::Cue, true, 1.2, 0, 4));
    QCOMPARE(view.countdownText(), QStringLiteral("2 s"));

    view.showCue(cue(PatientCue::Stage::Cue, false, 4.0, 1, 4));
    QCOMPARE(view.cueText(), QStringLiteral("Rest"));
    QCOMPARE(child<QLabel>(view, "patient.progress")->text(), QStringLiteral("2 of 4"));

    view.showCue(cue(PatientCue::Stage::Paused, false, 0.0, 1, 4));
    QVERIFY(view.cueText() != QStringLiteral("Rest"));
    QVERIFY(view.countdownText().isEmpty());

    view.setStopped(true);
    QCOMPARE(view.cueText(), QStringLiteral("The hand has stopped"));
    view.showSessionOver();
    QCOMPARE(view.cueText(), QStringLiteral("The hand has stopped"));
    view.setStopped(false);
    QVERIFY(view.cueText().contains(QStringLiteral("over")));
}

void PatientViewTest::eachNewCuePlaysItsSoundOnceAndATrialEndsWithItsOwn() {
    CueSounds sounds;
    sounds.setVolume(50, false);
    PatientView view;
    view.setCueSounds(&sounds);
    view.showCue(cue(PatientCue::Stage::GetReady, false, 3.0, -1, 3));
    QCOMPARE(sounds.playCount(CueSounds::Sound::MoveCue), 0);
    // The session repeats its cue 20 times a second: one sound per new cue.
    for (double left = 4.0; left > 0.0; left -= 0.05) {
        view.showCue(cue(PatientCue::Stage::Cue, true, left, 0, 3));
    }
    QCOMPARE(sounds.playCount(CueSounds::Sound::MoveCue), 1);
    QCOMPARE(sounds.playCount(CueSounds::Sound::RestCue), 0);
    view.showTrialFeedback(true, true, true);
    QCOMPARE(sounds.playCount(CueSounds::Sound::TrialEnd), 1);
    view.showCue(cue(PatientCue::Stage::Cue, false, 4.0, 1, 3));
    view.showCue(cue(PatientCue::Stage::Cue, false, 3.9, 1, 3));
    QCOMPARE(sounds.playCount(CueSounds::Sound::RestCue), 1);

    // Calibration cues have no scored result: their end sounds when the cue ends.
    PatientCue calibration = cue(PatientCue::Stage::Cue, true, 4.0, 0, 10);
    calibration.calibration = true;
    view.showCue(calibration);
    QCOMPARE(sounds.playCount(CueSounds::Sound::MoveCue), 2);
    calibration.stage = PatientCue::Stage::Break;
    view.showCue(calibration);
    QCOMPARE(sounds.playCount(CueSounds::Sound::TrialEnd), 2);

    // "Sound off" silences every sound.
    sounds.setVolume(50, true);
    view.showCue(cue(PatientCue::Stage::Cue, true, 4.0, 2, 3));
    QCOMPARE(sounds.playCount(CueSounds::Sound::MoveCue), 2);
}

void PatientViewTest::feedbackEncouragesAndNeverBlames() {
    PatientView view;
    view.showCue(cue(PatientCue::Stage::Cue, true, 4.0, 0, 4));
    QVERIFY(view.feedbackText().isEmpty());
    view.showTrialFeedback(true, true, true);
    QCOMPARE(view.feedbackText(), QStringLiteral("Well done — the hand closed"));
    // The session scores a trial as the next cue starts: the words stay for a while, then go.
    view.showCue(cue(PatientCue::Stage::Cue, false, 4.0, 1, 4));
    QCOMPARE(view.feedbackText(), QStringLiteral("Well done — the hand closed"));
    QTRY_VERIFY_WITH_TIMEOUT(view.feedbackText().isEmpty(), PatientView::kFeedbackShownMs + 2000);
    view.showTrialFeedback(false, true, true);
    QCOMPARE(view.feedbackText(), QStringLiteral("Well done — you stayed relaxed"));
    const QStringList blame = {QStringLiteral("not"), QStringLiteral("wrong"),
                               QStringLiteral("fail"), QStringLiteral("no movement")};
    for (const auto& [move, decided] :
         {std::pair{true, true}, std::pair{false, true}, std::pair{true, false}}) {
        view.showTrialFeedback(move, false, decided);
        const QString text = view.feedbackText().toLower();
        QVERIFY(!text.isEmpty());
        for (const QString& word : blame) {
            QVERIFY2(!text.contains(word), qPrintable(text));
        }
    }
}

void PatientViewTest::stopOnThePatientViewIsTheTherapyScreensStop() {
    // The same presenter slot the therapy screen's STOP reaches (SessionController's
    // emergencyStop): it marks both screens stopped.
    LiveSessionPage live;
    PatientView patient;
    const auto sources = neurohand::app::makeSourceRegistry();
    SessionController::Views views;
    views.live = &live;
    views.patient = &patient;
    SessionController controller(views, nullptr, &sources, {});
    auto* liveHand = live.hand();
    QVERIFY(liveHand != nullptr);
    QVERIFY(child<QPushButton>(live, "session.pause")->isEnabled());
    QTest::mousePress(child<QPushButton>(patient, "patient.stop"), Qt::LeftButton);
    QTest::mouseRelease(child<QPushButton>(patient, "patient.stop"), Qt::LeftButton);
    // LiveSessionPage::setStopped(true) from emergencyStop: the therapy screen is stopped
    // (Pause can no longer act and is hidden).
    QVERIFY(!child<QPushButton>(live, "session.pause")->isEnabled());
    QCOMPARE(patient.cueText(), QStringLiteral("The hand has stopped"));
}

void PatientViewTest::stopOnThePatientViewStopsARunningSession() {
    LiveSessionPage live;
    PatientView patient;
    const auto sources = neurohand::app::makeSourceRegistry();
    SessionController::Views views;
    views.live = &live;
    views.patient = &patient;
    neurohand::app::SessionControllerOptions options;
    options.getReadySec = 0.5;
    options.cueSec = 3.0;
    options.scoreDelaySec = 1.0;
    options.seed = 3;
    options.modelsDir = m_dir.filePath(QStringLiteral("models"));
    SessionController controller(views, nullptr, &sources, options);
    QSignalSpy ended(&controller, &SessionController::sessionEnded);

    neurohand::db::Patient who;
    who.id = 1;
    who.fields.code = QStringLiteral("P-STOP");
    neurohand::db::Actor actor;
    actor.name = QStringLiteral("test");
    neurohand::ui::SessionSetup setup;
    setup.sourceKey = QStringLiteral("simulated");
    setup.exoPort = QStringLiteral("simulated");
    setup.mode = neurohand::ui::TherapyMode::Active;
    setup.trials = 20;
    setup.calibrate = false;
    setup.bundlePath = QStringLiteral(NEUROHAND_SOURCE_DIR "/resources/models/default");
    const auto begun = controller.begin(who, actor, setup);
    QVERIFY2(begun.has_value(), begun ? "" : begun.error().message().c_str());

    namespace es = neurohand::engine::session;
    QTRY_VERIFY_WITH_TIMEOUT(controller.hand().readiness == es::HandReadiness::Unpowered, 20000);
    controller.confirmHand();
    QTRY_COMPARE_WITH_TIMEOUT(controller.step(), SessionController::Step::ElectrodeCheck, 20000);
    controller.session()->proceedFromElectrodes();
    QTRY_COMPARE_WITH_TIMEOUT(controller.step(), SessionController::Step::Therapy, 20000);
    // The presenter's cues reach the patient view: a cue with its countdown.
    QTRY_VERIFY_WITH_TIMEOUT(patient.cueText() == QStringLiteral("Imagine closing your hand") ||
                                 patient.cueText() == QStringLiteral("Rest"),
                             20000);
    QVERIFY2(patient.countdownText().endsWith(QStringLiteral(" s")),
             qPrintable(patient.countdownText()));
    QCOMPARE(patient.cueText(), child<QLabel>(live, "session.cue")->text());

    QTest::mousePress(child<QPushButton>(patient, "patient.stop"), Qt::LeftButton);
    QTest::mouseRelease(child<QPushButton>(patient, "patient.stop"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 20000);
    const auto summary = ended.first().first().value<neurohand::ui::SessionSummaryData>();
    QVERIFY(summary.interrupted);
    // TherapySession::emergencyStop() (ESTOP frame, then the end) is what ended it.
    QVERIFY2(summary.interruptReason.startsWith(QStringLiteral("STOP pressed")),
             qPrintable(summary.interruptReason));
    QCOMPARE(patient.cueText(), QStringLiteral("The hand has stopped"));
}

void PatientViewTest::volumeSettingPersistsAndIsAppliedToTheSoundPlayer() {
    QSettings().clear();
    neurohand::app::WorkstationOptions options;
    options.paths.dataDir = m_dir.filePath(QStringLiteral("station"));
    options.paths.database = m_dir.filePath(QStringLiteral("station/neurohand.sqlite"));
    options.hashing = neurohand::db::PasswordHashing::minimal();
    neurohand::app::Workstation station(options);
    // The therapy screen's Patient view button opens it over the touchscreen.
    auto* live = station.window().findChild<LiveSessionPage*>();
    QVERIFY(live != nullptr);
    auto* open = child<QPushButton>(*live, "session.patientView");
    QVERIFY(open != nullptr);
    QVERIFY(station.patientView() != nullptr);
    QCOMPARE(station.patientView()->placement(), PatientView::Placement::Hidden);
    open->click();
    QCOMPARE(station.patientView()->placement(), PatientView::Placement::Touchscreen);
    QTRY_VERIFY(station.patientView()->isVisible());
    QVERIFY(station.patientView()->isFullScreen());
    station.patientView()->returnToTherapist();
    QTRY_VERIFY(!station.patientView()->isVisible());

    auto* settings = station.window().findChild<SettingsPage*>();
    QVERIFY(settings != nullptr);
    auto* sounds = station.cueSounds();
    QVERIFY(sounds != nullptr);
    QCOMPARE(sounds->volumePercent(), 70); // the default
    QSignalSpy changed(settings, &SettingsPage::soundChanged);

    auto* volume = child<QSlider>(*settings, "settings.volume");
    QVERIFY(volume != nullptr);
    volume->setValue(40);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(QSettings().value(QStringLiteral("audio/volume")).toInt(), 40);
    QCOMPARE(child<QLabel>(*settings, "settings.volumeValue")->text(), QStringLiteral("40 %"));
    QCOMPARE(sounds->volumePercent(), 40);
    const double expected =
        QAudio::convertVolume(0.4F, QAudio::LogarithmicVolumeScale, QAudio::LinearVolumeScale);
    QVERIFY(std::abs(sounds->gain() - expected) < 1e-6);
    for (int i = 0; i < CueSounds::kSoundCount; ++i) {
        auto* effect = sounds->effect(static_cast<CueSounds::Sound>(i));
        QVERIFY(effect != nullptr);
        QVERIFY(std::abs(effect->volume() - expected) < 1e-3);
        QVERIFY(!effect->isMuted());
    }

    auto* off = child<QCheckBox>(*settings, "settings.soundOff");
    QVERIFY(off != nullptr);
    QTest::mouseClick(off, Qt::LeftButton);
    QVERIFY(off->isChecked());
    QVERIFY(sounds->muted());
    QCOMPARE(sounds->gain(), 0.0);
    QVERIFY(sounds->effect(CueSounds::Sound::MoveCue)->isMuted());
    QVERIFY(!volume->isEnabled());
    QVERIFY(!child<QPushButton>(*settings, "settings.testSound")->isEnabled());
    QCOMPARE(QSettings().value(QStringLiteral("audio/muted")).toBool(), true);

    // Spoken cues: stored and handed to the player (which falls back to tones without a voice).
    auto* spoken = child<QCheckBox>(*settings, "settings.spokenCues");
    QVERIFY(spoken != nullptr);
    QVERIFY(!spoken->isEnabled()); // the sound is off
    QTest::mouseClick(off, Qt::LeftButton);
    QVERIFY(spoken->isEnabled());
    QTest::mouseClick(spoken, Qt::LeftButton);
    QVERIFY(sounds->spokenCues());
    QCOMPARE(QSettings().value(QStringLiteral("audio/spoken")).toBool(), true);
    QTest::mouseClick(off, Qt::LeftButton);
    QVERIFY(sounds->muted());

    // A new page (the next start) shows what was stored, and the station applies it.
    SettingsPage again;
    QCOMPARE(child<QSlider>(again, "settings.volume")->value(), 40);
    QVERIFY(child<QCheckBox>(again, "settings.soundOff")->isChecked());
    neurohand::app::Workstation next(options);
    QCOMPARE(next.cueSounds()->volumePercent(), 40);
    QVERIFY(next.cueSounds()->muted());
    QVERIFY(next.cueSounds()->spokenCues());
    QVERIFY(child<QCheckBox>(again, "settings.spokenCues")->isChecked());
    QSettings().clear();
}

void PatientViewTest::wavGeneratorWritesAValidRiffWaveHeader() {
    const std::vector<neurohand::ui::ToneNote> notes = {{660.0, 140}, {880.0, 220}};
    const int rate = 22050;
    const auto samples = neurohand::ui::synthesiseTone(notes, rate);
    QCOMPARE(samples.size(), std::size_t(rate * 360 / 1000));
    const QString path = m_dir.filePath(QStringLiteral("tone.wav"));
    const auto written = neurohand::ui::writeWavFile(path, samples, rate);
    QVERIFY2(written.has_value(), written ? "" : written.error().message().c_str());
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    const auto dataBytes = static_cast<std::uint32_t>(samples.size() * 2);
    QCOMPARE(bytes.size(), qsizetype(44 + dataBytes));
    QCOMPARE(bytes.mid(0, 4), QByteArray("RIFF"));
    QCOMPARE(le32(bytes, 4), 36 + dataBytes);
    QCOMPARE(bytes.mid(8, 4), QByteArray("WAVE"));
    QCOMPARE(bytes.mid(12, 4), QByteArray("fmt "));
    QCOMPARE(le32(bytes, 16), 16U);
    QCOMPARE(le16(bytes, 20), std::uint16_t(1)); // PCM
    QCOMPARE(le16(bytes, 22), std::uint16_t(1)); // mono
    QCOMPARE(le32(bytes, 24), std::uint32_t(rate));
    QCOMPARE(le32(bytes, 28), std::uint32_t(rate * 2));
    QCOMPARE(le16(bytes, 32), std::uint16_t(2));
    QCOMPARE(le16(bytes, 34), std::uint16_t(16));
    QCOMPARE(bytes.mid(36, 4), QByteArray("data"));
    QCOMPARE(le32(bytes, 40), dataBytes);
    // Length in seconds from the header: 0.36 s.
    QCOMPARE(static_cast<double>(le32(bytes, 40)) / le32(bytes, 28), 0.36);
    // Fades: it starts and ends at (near) silence; the middle reaches the amplitude.
    QVERIFY(std::abs(samples.front()) < 200 && std::abs(samples.back()) < 200);
    const auto loudest = *std::max_element(samples.begin(), samples.end());
    QVERIFY(loudest > 15000 && loudest <= 16384);

    const auto refused = neurohand::ui::writeWavFile(
        m_dir.filePath(QStringLiteral("missing/folder/x.wav")), samples, rate);
    QVERIFY(!refused.has_value());
    QVERIFY(refused.error().code == neurohand::ErrorCode::Io);
}

void PatientViewTest::soundsPrepareIntoAFolderAndPlayWithoutASoundCard() {
    CueSounds sounds;
    const QString folder = m_dir.filePath(QStringLiteral("sounds"));
    QElapsedTimer clock;
    clock.start();
    const auto prepared = sounds.prepare(folder);
    QVERIFY2(prepared.has_value(), prepared ? "" : prepared.error().message().c_str());
    for (int i = 0; i < CueSounds::kSoundCount; ++i) {
        const auto sound = static_cast<CueSounds::Sound>(i);
        QFile file(folder + QLatin1Char('/') + CueSounds::fileNameOf(sound));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray head = file.read(44);
        QCOMPARE(head.mid(8, 4), QByteArray("WAVE"));
        QCOMPARE(le32(head, 24), std::uint32_t(CueSounds::kSampleRateHz));
        sounds.play(sound);
        QCOMPARE(sounds.playCount(sound), 1);
    }
    // With or without an audio device, nothing waits on it.
    QVERIFY2(clock.elapsed() < 3000, qPrintable(QString::number(clock.elapsed())));
    QVERIFY(sounds.prepare(folder).has_value()); // again: files kept

    // Spoken cues without a speech engine or voice (as here): tones only, nothing waits.
    sounds.setVolume(60, false);
    sounds.setSpokenCues(true);
    clock.restart();
    sounds.speak(QStringLiteral("Rest"));
    sounds.speak(QStringLiteral("Imagine closing your hand"));
    QVERIFY2(clock.elapsed() < 3000, qPrintable(QString::number(clock.elapsed())));
    if (!CueSounds::speechBuilt()) {
        QCOMPARE(sounds.spokenCount(), 0);
    }
    sounds.setSpokenCues(false);
    const int said = sounds.spokenCount();
    sounds.speak(QStringLiteral("Rest"));
    QCOMPARE(sounds.spokenCount(), said);
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    PatientViewTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "patient_view_test.moc"
