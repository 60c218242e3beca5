// SPDX-License-Identifier: GPL-3.0-or-later
// The one therapy session core against real parts: the firmware core on the far end of a real
// pseudo-terminal (serial bytes), the simulated EPOC+ headset, the bundled model, and a real
// SQLite file through the database worker.
#include "pty_device.h"
#include "sqlite_rows.h"

#include <neurohand/db/recording_sink.h>
#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>
#include <neurohand/engine/devices/serial_exo_link.h>
#include <neurohand/engine/devices/simulated_exo.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/realtime/simulated_headset.h>
#include <neurohand/engine/session/therapy_session.h>
#include <neurohand/engine/thread_priority.h>

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <gtest/gtest.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

namespace neurohand::test {
namespace {

using namespace neurohand::engine;
using namespace neurohand::engine::session;

/// Runs the event loop until `done()` holds or `timeoutMs` passed; true when it holds.
bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer waited;
    waited.start();
    while (!done()) {
        if (waited.elapsed() > timeoutMs) {
            return false;
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(5);
    }
    return true;
}

std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// A session on the pty hand with short cues, recorded in a fresh SQLite file.
struct Rig {
    explicit Rig(TherapyMode mode = TherapyMode::Active, bool records = true,
                 const exo::FirmwareConfig& hand = {})
        : device(hand) {
        EXPECT_TRUE(dir.isValid());
        plan.mode = mode;
        plan.patientCode = QStringLiteral("T-001");
        plan.trials = 4;
        plan.getReadySec = 2.0;
        plan.cueSec = 2.0;
        plan.scoreDelaySec = 0.5;
        plan.seed = 3;
        plan.baseBundle = NEUROHAND_DEFAULT_BUNDLE_DIR;
        plan.calibrationDir = dir.filePath(QStringLiteral("models")).toStdString();
        plan.record.eegDevice = QStringLiteral("simulated");
        plan.record.exoDevice = QStringLiteral("serial:pty");
        devices.simulatedPatient = true;
        devices.makeSource = [this]() -> Result<std::unique_ptr<EegSource>> {
            SimulatedHeadsetConfig config;
            config.seed = 11;
            auto headset = std::make_unique<SimulatedHeadset>(config);
            headset_.store(headset.get());
            return headset;
        };
        devices.makeExoLink = [path = device.slavePath()] {
            return std::make_unique<SerialExoLink>(QString::fromStdString(path));
        };
        if (records) {
            openRecords();
        }
    }

    void openRecords() {
        auto started = db::DatabaseWorker::start(dir.filePath(QStringLiteral("records.sqlite")),
                                                 recordsOptions);
        ASSERT_TRUE(started.has_value()) << started.error().message();
        worker = std::move(*started);
        auto patient = worker
                           ->submit<db::Patient>([](const db::Connection& c) {
                               db::PatientInput input;
                               input.code = QStringLiteral("T-001");
                               input.name = QStringLiteral("Test patient");
                               input.birthYear = 1955;
                               return db::PatientRepository(c).create(
                                   db::Actor::system(QStringLiteral("test")), input);
                           })
                           .get();
        ASSERT_TRUE(patient.has_value()) << patient.error().message();
        plan.record.patientId = patient->id;
        sink = std::make_shared<db::DatabaseRecordingSink>(
            *worker, db::Actor::system(QStringLiteral("test")));
    }

    TherapySession* start(TherapySession::Clock clock = {}) {
        thread = std::make_unique<TherapySessionThread>(plan, devices, sink, std::move(clock));
        TherapySession* s = thread->session();
        QObject::connect(s, &TherapySession::handChanged, s, [this](const HandState& hand) {
            // The angles first: a test that waited for the readiness reads them with it.
            angleBeforeRestartDeg.store(hand.angleBeforeRestartDeg);
            drawnMaxAngleDeg.store(*std::max_element(hand.anglesDeg.begin(), hand.anglesDeg.end()));
            anglesLastKnown.store(hand.anglesLastKnown);
            readiness.store(static_cast<int>(hand.readiness));
        });
        QObject::connect(s, &TherapySession::notice, s, [this](const SessionNotice& n) {
            std::lock_guard lock(mutex);
            notices.push_back(n);
        });
        QObject::connect(s, &TherapySession::phaseChanged, s,
                         [this](SessionPhase p) { phase.store(static_cast<int>(p)); });
        QObject::connect(s, &TherapySession::logLine, s, [this](const QString& line) {
            std::lock_guard lock(mutex);
            logLines.push_back(line);
        });
        QObject::connect(s, &TherapySession::decodingWith, s,
                         [this](const QString& path, const QString& why) {
                             std::lock_guard lock(mutex);
                             decoding.emplace_back(path, why);
                         });
        QObject::connect(s, &TherapySession::pausedChanged, s, [this](bool p) { paused.store(p); });
        QObject::connect(s, &TherapySession::ended, s, [this](const SessionOutcome& o) {
            std::lock_guard lock(mutex);
            outcome = o;
            endedFlag.store(true);
        });
        s->start();
        return s;
    }

    /// Runs the session to the electrode check with the therapist's confirmations;
    /// `whileWaiting` is called at every poll (a test that plays the GUI draws its frames).
    void reachElectrodeCheck(const std::function<void()>& whileWaiting = {}) {
        const auto reached = [&](auto phaseOrReadiness) {
            return waitUntil(
                [&] {
                    if (whileWaiting) {
                        whileWaiting();
                    }
                    return phaseOrReadiness();
                },
                5000);
        };
        ASSERT_TRUE(reached(
            [&] { return readiness.load() == static_cast<int>(HandReadiness::Unpowered); }));
        thread->session()->confirmHandOpen();
        ASSERT_TRUE(reached(
            [&] { return phase.load() == static_cast<int>(SessionPhase::ElectrodeCheck); }));
    }

    /// ... and on into the therapy.
    void reachTherapy(const std::function<void()>& whileWaiting = {}) {
        reachElectrodeCheck(whileWaiting);
        thread->session()->proceedFromElectrodes();
        ASSERT_TRUE(waitUntil(
            [&] {
                if (whileWaiting) {
                    whileWaiting();
                }
                return phase.load() == static_cast<int>(SessionPhase::Therapy);
            },
            5000));
    }

    /// Ends the session and waits for its outcome.
    void endAndWait() {
        thread->session()->end(QStringLiteral("test done"), SessionEnd::EndedByTherapist);
        ASSERT_TRUE(waitUntil([&] { return endedFlag.load(); }, 10000));
    }

    /// After the session ended, its last frame (Idle, written before `ended` but read by the
    /// device's own thread) reaches the device; then the device hears nothing for `waitMs`.
    void expectSilentAndIdleAfterTheEnd(int waitMs) {
        ASSERT_TRUE(waitUntil(
            [&] {
                const auto frames = device.received();
                return !frames.empty() && frames.back().command == exo::Command::SetMode &&
                       device.status().mode == exo::DeviceMode::Idle;
            },
            2000))
            << "the device was not left idle";
        const auto endFrames = device.received().size();
        QTest::qWait(waitMs);
        const auto frames = device.received();
        EXPECT_EQ(frames.size(), endFrames) << "frames after the end of the session";
        ASSERT_FALSE(frames.empty());
        EXPECT_EQ(frames.back().command, exo::Command::SetMode);
        EXPECT_EQ(device.status().mode, exo::DeviceMode::Idle);
    }

    /// Waits until the session said which bundle decodes (decodingWith); false after 5 s.
    bool waitForDecodingWith() {
        return waitUntil(
            [this] {
                std::lock_guard lock(mutex);
                return !decoding.empty();
            },
            5000);
    }

    /// A notice whose detail starts with `prefix` ("not saved: trial") was raised.
    bool hasNoticeSaying(const QString& prefix) {
        std::lock_guard lock(mutex);
        return std::any_of(notices.begin(), notices.end(), [&prefix](const SessionNotice& n) {
            return n.detail.startsWith(prefix);
        });
    }

    /// A notice whose detail holds `text` anywhere.
    bool hasNoticeNaming(const QString& text) {
        std::lock_guard lock(mutex);
        return std::any_of(notices.begin(), notices.end(),
                           [&text](const SessionNotice& n) { return n.detail.contains(text); });
    }

    bool hasNotice(NoticeKind kind) {
        std::lock_guard lock(mutex);
        return std::any_of(notices.begin(), notices.end(),
                           [kind](const SessionNotice& n) { return n.kind == kind; });
    }

    /// Runs `f` on a connection of its own to the records file, as another program would.
    template <class F>
    void asAnotherProgram(F&& f) {
        const QString name = QStringLiteral("therapy_session_test_other_program");
        {
            QSqlDatabase other = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
            other.setDatabaseName(dir.filePath(QStringLiteral("records.sqlite")));
            ASSERT_TRUE(other.open());
            QSqlQuery q(other);
            f(q);
        }
        QSqlDatabase::removeDatabase(name);
    }

    /// The first column of every row `sql` returns from the records file (its own connection).
    std::vector<QVariant> column(const QString& sql) {
        const auto rows = rowsOf(dir.filePath(QStringLiteral("records.sqlite")), sql);
        EXPECT_TRUE(rows.has_value()) << rows.error().toStdString();
        std::vector<QVariant> values;
        for (const QVariantList& row : rows.value_or(std::vector<QVariantList>{})) {
            values.push_back(row.value(0));
        }
        return values;
    }

    std::vector<QString> exoEventKinds() {
        std::vector<QString> kinds;
        for (const auto& v : column(QStringLiteral("SELECT kind FROM exo_events ORDER BY id"))) {
            kinds.push_back(v.toString());
        }
        return kinds;
    }

    int storedTrials() {
        const auto n = column(QStringLiteral("SELECT COUNT(*) FROM trials"));
        return n.empty() ? -1 : n.front().toInt();
    }

    int framesReceived(exo::Command command) {
        int n = 0;
        for (const auto& frame : device.received()) {
            n += frame.command == command ? 1 : 0;
        }
        return n;
    }

    QTemporaryDir dir;
    PtyDevice device;
    SessionPlan plan;
    SessionDevices devices;
    std::unique_ptr<db::DatabaseWorker> worker;
    std::shared_ptr<RecordingSink> sink;
    std::unique_ptr<TherapySessionThread> thread;
    std::atomic<SimulatedHeadset*> headset_{nullptr};
    std::atomic<int> readiness{static_cast<int>(HandReadiness::Disconnected)};
    std::atomic<double> angleBeforeRestartDeg{0.0};
    std::atomic<double> drawnMaxAngleDeg{0.0}; ///< the most closed finger in HandState::anglesDeg
    std::atomic<bool> anglesLastKnown{false};
    std::atomic<int> phase{static_cast<int>(SessionPhase::Idle)};
    std::atomic<bool> paused{false};
    std::atomic<bool> endedFlag{false};
    std::mutex mutex;
    std::vector<SessionNotice> notices;
    std::vector<QString> logLines;
    std::vector<std::pair<QString, QString>> decoding; ///< decodingWith: bundle, why
    db::OpenOptions recordsOptions;
    SessionOutcome outcome;
};

/// A copy of the bundled model in `dir`/`name` (a calibrated bundle has the same parts).
std::filesystem::path copyOfTheBundle(const QTemporaryDir& dir, const QString& name) {
    const std::filesystem::path to = dir.filePath(name).toStdString();
    std::filesystem::copy(NEUROHAND_DEFAULT_BUNDLE_DIR, to,
                          std::filesystem::copy_options::recursive);
    return to;
}

TEST(TherapySession, ABrokenNewestCalibrationFallsBackToThePreviousGoodOneNotTheBaseBundle) {
    Rig rig;
    const auto broken = copyOfTheBundle(rig.dir, QStringLiteral("calibrated-new"));
    const auto good = copyOfTheBundle(rig.dir, QStringLiteral("calibrated-old"));
    // The newest calibration's classifier was changed on disk after it was written.
    {
        QFile f(QString::fromStdString((broken / "classifier.xml").string()));
        ASSERT_TRUE(f.open(QIODevice::Append));
        f.write("<!-- changed -->\n");
    }
    rig.plan.calibrationsInForce = {
        std::filesystem::path(rig.dir.filePath(QStringLiteral("missing")).toStdString()), broken,
        good};
    rig.start();
    ASSERT_TRUE(rig.waitForDecodingWith());
    {
        std::lock_guard lock(rig.mutex);
        EXPECT_EQ(rig.decoding.front().first.toStdString(), good.string());
        EXPECT_TRUE(rig.decoding.front().second.contains(QStringLiteral("previous calibration")))
            << rig.decoding.front().second.toStdString();
        // Each calibration passed over is named in the log, with why.
        int passedOver = 0;
        for (const QString& line : rig.logLines) {
            if (line.startsWith(QStringLiteral("the patient's calibration")) &&
                line.contains(QStringLiteral("cannot be used"))) {
                ++passedOver;
                EXPECT_TRUE(line.contains(QStringLiteral("missing")) ||
                            line.contains(QStringLiteral("calibrated-new")))
                    << line.toStdString();
            }
        }
        EXPECT_EQ(passedOver, 2);
    }
    // The therapist is told when the therapy begins (the log is not read during a session).
    rig.reachTherapy();
    EXPECT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::CalibrationPassedOver); }, 5000));
    EXPECT_FALSE(rig.paused.load());
    rig.endAndWait();
    // The session's record names the bundle that decoded.
    const auto hashes = rig.column(QStringLiteral("SELECT model_bundle_hash FROM sessions"));
    ASSERT_EQ(hashes.size(), 1U);
    EXPECT_FALSE(hashes.front().toString().isEmpty());
    // Ended by the therapist: interrupted, and said to be on purpose (not a fault).
    EXPECT_EQ(rig.column(QStringLiteral("SELECT status || ' ' || end_cause FROM sessions")),
              std::vector<QVariant>{QStringLiteral("interrupted therapist")});
    {
        std::lock_guard lock(rig.mutex);
        EXPECT_EQ(rig.outcome.end, SessionEnd::EndedByTherapist);
    }
}

TEST(TherapySession, ACalibrationWhoseModelFileChangedAfterItWasAcceptedIsNotUsed) {
    Rig rig;
    const auto edited = copyOfTheBundle(rig.dir, QStringLiteral("calibrated-new"));
    const auto good = copyOfTheBundle(rig.dir, QStringLiteral("calibrated-old"));
    const auto fingerprint = [](const std::filesystem::path& bundle) {
        auto hash = model::sha256OfFile(bundle / model::kModelFile);
        EXPECT_TRUE(hash.has_value());
        return QString::fromStdString(hash.value_or(std::string()));
    };
    const QString accepted = fingerprint(edited);
    // After it was accepted, model.json was changed within what a bundle may hold: the
    // training side it names. Its parts are untouched, so the bundle still loads by itself.
    {
        QFile f(QString::fromStdString((edited / model::kModelFile).string()));
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        QByteArray json = f.readAll();
        f.close();
        ASSERT_TRUE(json.contains("\"hop_sec\": 0.25"));
        json.replace("\"hop_sec\": 0.25", "\"hop_sec\": 0.5");
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(json);
    }
    ASSERT_TRUE(model::ModelBundle::load(edited).has_value());
    rig.plan.calibrationsInForce = {{edited, accepted}, {good, fingerprint(good)}};
    rig.start();
    ASSERT_TRUE(rig.waitForDecodingWith());
    {
        std::lock_guard lock(rig.mutex);
        EXPECT_EQ(rig.decoding.front().first.toStdString(), good.string());
        EXPECT_TRUE(std::any_of(rig.logLines.begin(), rig.logLines.end(), [&](const QString& l) {
            return l.contains(QStringLiteral("calibrated-new")) &&
                   l.contains(QStringLiteral("changed after it was accepted")) &&
                   l.contains(accepted);
        }));
    }
    rig.endAndWait();
}

TEST(TherapySession, WithNoUsableCalibrationTheBaseBundleDecodesAndTheLogSaysSo) {
    Rig rig;
    rig.plan.calibrationsInForce = {
        std::filesystem::path(rig.dir.filePath(QStringLiteral("gone")).toStdString())};
    rig.start();
    ASSERT_TRUE(rig.waitForDecodingWith());
    {
        std::lock_guard lock(rig.mutex);
        EXPECT_EQ(std::filesystem::path(rig.decoding.front().first.toStdString()),
                  std::filesystem::path(NEUROHAND_DEFAULT_BUNDLE_DIR));
        EXPECT_TRUE(std::any_of(rig.logLines.begin(), rig.logLines.end(), [](const QString& l) {
            return l.startsWith(QStringLiteral("none of the patient's 1 accepted calibration"));
        }));
    }
    rig.reachTherapy();
    EXPECT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::NoCalibrationUsable); }, 5000));
    EXPECT_FALSE(rig.hasNotice(NoticeKind::CalibrationPassedOver));
    rig.endAndWait();
}

TEST(TherapySession, EndingDuringTheCalibrationFitLeavesNoBundleThatNoRecordPointsAt) {
    Rig rig;
    rig.plan.calibrationTrialsPerClass = 4;
    rig.plan.calibrationCueSec = 2.0;
    rig.plan.alternateCues = true;
    TherapySession* s = rig.start();
    std::atomic<bool> fitting{false};
    QObject::connect(s, &TherapySession::calibrationFitting, s, [&] { fitting.store(true); });
    rig.reachElectrodeCheck();
    s->proceedFromElectrodes();
    ASSERT_TRUE(waitUntil(
        [&] { return rig.phase.load() == static_cast<int>(SessionPhase::Calibration); }, 5000));
    s->startCalibration();
    ASSERT_TRUE(waitUntil([&] { return fitting.load(); }, 60000));
    rig.endAndWait();
    // The calibration EEG is kept; the fitted bundle, which no calibration row points at (the
    // therapist never chose), is not left behind, and nothing was half written.
    const QDir patient(rig.dir.filePath(QStringLiteral("models/T-001")));
    const QStringList left =
        patient.entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
    ASSERT_EQ(left.size(), 1) << left.join(u',').toStdString();
    EXPECT_TRUE(left.front().endsWith(QStringLiteral("-calibration.gdf")))
        << left.front().toStdString();
    const auto rows = rig.column(QStringLiteral("SELECT COUNT(*) FROM calibrations"));
    ASSERT_EQ(rows.size(), 1U);
    EXPECT_EQ(rows.front().toInt(), 0);
}

TEST(TherapySession, ACancelledCalibrationCanBeSkippedToTherapyWithTheCalibrationInForce) {
    Rig rig;
    const auto inForce = copyOfTheBundle(rig.dir, QStringLiteral("calibrated"));
    rig.plan.calibrationsInForce = {inForce};
    rig.plan.calibrationTrialsPerClass = 4;
    rig.plan.calibrationCueSec = 2.0;
    TherapySession* s = rig.start();
    rig.reachElectrodeCheck();
    s->proceedFromElectrodes();
    ASSERT_TRUE(waitUntil(
        [&] { return rig.phase.load() == static_cast<int>(SessionPhase::Calibration); }, 5000));
    // While the calibration runs, Skip does nothing: the trials are not thrown away unasked.
    s->startCalibration();
    s->skipCalibration();
    QTest::qWait(400);
    EXPECT_EQ(rig.phase.load(), static_cast<int>(SessionPhase::Calibration));
    s->cancelCalibration();
    s->skipCalibration();
    ASSERT_TRUE(waitUntil(
        [&] { return rig.phase.load() == static_cast<int>(SessionPhase::Therapy); }, 5000));
    {
        std::lock_guard lock(rig.mutex);
        ASSERT_EQ(rig.decoding.size(), 2U);
        // Calibrating sessions start on the model bundle; Skip decodes with the calibration.
        EXPECT_EQ(std::filesystem::path(rig.decoding.front().first.toStdString()),
                  std::filesystem::path(NEUROHAND_DEFAULT_BUNDLE_DIR));
        EXPECT_EQ(rig.decoding.back().first.toStdString(), inForce.string());
        EXPECT_EQ(rig.decoding.back().second,
                  QStringLiteral("calibration skipped: the patient's calibration in force"));
    }
    rig.endAndWait();
    const auto skipped = rig.column(
        QStringLiteral("SELECT after_json FROM audit_log WHERE action = 'calibration-skipped'"));
    ASSERT_EQ(skipped.size(), 1U);
    EXPECT_TRUE(skipped.front().toString().contains(QStringLiteral("calibrated")))
        << skipped.front().toString().toStdString();
    const auto rows = rig.column(QStringLiteral("SELECT COUNT(*) FROM calibrations"));
    ASSERT_EQ(rows.size(), 1U);
    EXPECT_EQ(rows.front().toInt(), 0);
}

TEST(TherapySession, EStopLatchedAtConnectStaysLatchedUntilTheOperatorClearsIt) {
    Rig rig;
    rig.device.pressEStopButton(); // latched before the host ever connects
    TherapySession* s = rig.start();
    ASSERT_TRUE(waitUntil(
        [&] { return rig.readiness.load() == static_cast<int>(HandReadiness::Latched); }, 5000));
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandLatchedAtConnect); }, 5000));
    EXPECT_EQ(rig.phase.load(), static_cast<int>(SessionPhase::HandCheck));
    // Nothing clears it by itself: not the connect, not the session start, not time.
    QTest::qWait(800);
    EXPECT_NE(rig.device.status().faults & exo::kFaultEStop, 0);
    EXPECT_EQ(rig.framesReceived(exo::Command::ClearEStop), 0);
    EXPECT_EQ(rig.framesReceived(exo::Command::ClearFaults), 0);
    EXPECT_EQ(rig.framesReceived(exo::Command::PowerOn), 0);
    EXPECT_EQ(rig.phase.load(), static_cast<int>(SessionPhase::HandCheck)); // not started
    // Nor a reconnect: the device goes silent (the link times out), then answers again.
    LinkFaults deaf;
    deaf.deafen = true;
    rig.device.setFaults(deaf);
    ASSERT_TRUE(waitUntil(
        [&] { return rig.readiness.load() == static_cast<int>(HandReadiness::Disconnected); },
        5000));
    rig.device.setFaults({});
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandReconnected); }, 10000));
    ASSERT_TRUE(waitUntil(
        [&] { return rig.readiness.load() == static_cast<int>(HandReadiness::Latched); }, 5000));
    EXPECT_GE(rig.framesReceived(exo::Command::Hello), 2);
    EXPECT_NE(rig.device.status().faults & exo::kFaultEStop, 0);
    EXPECT_EQ(rig.framesReceived(exo::Command::ClearEStop), 0);
    EXPECT_EQ(rig.framesReceived(exo::Command::ClearFaults), 0);
    EXPECT_EQ(rig.framesReceived(exo::Command::PowerOn), 0);
    // The operator's confirmation clears it, powers the hand at the open angle and goes on.
    s->clearLatchedFaults(QStringLiteral("therapist A"));
    ASSERT_TRUE(waitUntil(
        [&] { return rig.phase.load() == static_cast<int>(SessionPhase::ElectrodeCheck); }, 5000));
    EXPECT_EQ(rig.device.status().faults & exo::kFaultEStop, 0);
    EXPECT_EQ(rig.framesReceived(exo::Command::ClearEStop), 1);
    EXPECT_EQ(rig.framesReceived(exo::Command::PowerOn), 1);
    rig.endAndWait();
    const auto kinds = rig.exoEventKinds();
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), QStringLiteral("clear")), kinds.end());
}

TEST(TherapySession, AReleaseTheHandRefusesIsSaidAndRecordedAsRefusedNotAsCleared) {
    // The board's stop button is still held: the device refuses CLEAR_ESTOP. The session must
    // not say or record "cleared" before the device's answer.
    Rig rig(TherapyMode::Active);
    rig.device.holdEStopButton(true);
    TherapySession* s = rig.start();
    ASSERT_TRUE(waitUntil(
        [&] { return rig.readiness.load() == static_cast<int>(HandReadiness::Latched); }, 5000));
    s->clearLatchedFaults(QStringLiteral("therapist A"));
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandClearRefused); }, 5000));
    EXPECT_FALSE(rig.hasNotice(NoticeKind::HandCleared));
    EXPECT_EQ(rig.readiness.load(), static_cast<int>(HandReadiness::Latched));
    // Let go of the button: the same release now clears it.
    rig.device.holdEStopButton(false);
    s->clearLatchedFaults(QStringLiteral("therapist A"));
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandCleared); }, 5000));
    ASSERT_TRUE(waitUntil(
        [&] { return rig.phase.load() == static_cast<int>(SessionPhase::ElectrodeCheck); }, 5000));
    rig.endAndWait();
    const auto kinds = rig.exoEventKinds();
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("clear-requested")), 2);
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("clear")), 1);
    EXPECT_GE(std::count(kinds.begin(), kinds.end(), QStringLiteral("refused")), 1);
}

TEST(TherapySession, StopReachesTheWireWithinFiftyMillisecondsWhileTheCallerBlocks) {
    Rig rig(TherapyMode::Active, false);
    TherapySession* s = rig.start();
    rig.reachElectrodeCheck();
    const std::int64_t pressedNs = steadyNowNs();
    s->emergencyStop();
    // The caller (the GUI thread) blocks for 2 s: the e-stop must not wait for it.
    std::this_thread::sleep_for(std::chrono::seconds(2));
    std::int64_t estopNs = 0;
    for (const auto& frame : rig.device.received()) {
        if (frame.command == exo::Command::EStop) {
            estopNs =
                std::chrono::duration_cast<std::chrono::nanoseconds>(frame.at.time_since_epoch())
                    .count();
            break;
        }
    }
    ASSERT_NE(estopNs, 0) << "no ESTOP frame reached the device";
    EXPECT_LE(estopNs - pressedNs, 50'000'000) << (estopNs - pressedNs) / 1e6 << " ms";
    EXPECT_NE(rig.device.status().faults & exo::kFaultEStop, 0);
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 10000));
    // The hand's report of this e-stop is not announced as its own stop button pausing the
    // session (an outside audit saw that bar over the summary for 2 s after STOP).
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_FALSE(rig.hasNotice(NoticeKind::HandFault));
    std::lock_guard lock(rig.mutex);
    EXPECT_TRUE(rig.outcome.interrupted);
    EXPECT_TRUE(rig.outcome.stopPressed);
    EXPECT_EQ(rig.outcome.end, SessionEnd::Stopped);
}

TEST(TherapySession, TheTherapistsStopIsNotAnnouncedAsTheHandsOwnStopButton) {
    // With the station's own simulated hand, which answers ESTOP at once: its report of the
    // e-stop came in around the session's end and was shown for 2 s as "The hand's stop button
    // was pressed. The session is paused." over the summary (an outside audit).
    Rig rig(TherapyMode::Active, false);
    rig.devices.makeExoLink = [] { return std::make_unique<SimulatedExoLink>(); };
    TherapySession* s = rig.start();
    rig.reachTherapy();
    QTest::qWait(500);
    s->emergencyStop();
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 10000));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_FALSE(rig.hasNotice(NoticeKind::HandFault));
    std::lock_guard lock(rig.mutex);
    EXPECT_EQ(rig.outcome.end, SessionEnd::Stopped);
}

TEST(TherapySession, TheHandsOwnStopButtonMidTherapyIsAnnouncedAndPauses) {
    // The other side of the test above: an e-stop nobody pressed on the screen is the hand's.
    Rig rig(TherapyMode::Active, false);
    rig.plan.trials = 20;
    rig.start();
    rig.reachTherapy();
    rig.device.pressEStopButton();
    ASSERT_TRUE(waitUntil([&] { return rig.paused.load(); }, 5000));
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandFault); }, 5000));
    {
        std::lock_guard lock(rig.mutex);
        const auto n =
            std::find_if(rig.notices.begin(), rig.notices.end(),
                         [](const SessionNotice& x) { return x.kind == NoticeKind::HandFault; });
        ASSERT_NE(n, rig.notices.end());
        EXPECT_NE(n->faults & exo::kFaultEStop, 0);
        EXPECT_TRUE(n->paused);
    }
    rig.endAndWait();
}

TEST(TherapySession, AStalledFingerPausesAndTheOthersAreRelaxedToOpen) {
    // Finger 1 has position feedback and is held (the patient's hand, a catch) while a passive
    // trial closes the hand. The device unpowers that finger and stops the others; the session
    // must send them open: its pause's "open" targets are refused under the latch, and they
    // had stayed flexed until the pause timed out (an outside audit).
    exo::FirmwareConfig hand;
    hand.feedbackMask = 1U << 1;
    Rig rig(TherapyMode::Passive, false, hand);
    rig.plan.trials = 20;
    rig.start();
    rig.reachTherapy();
    ASSERT_TRUE(waitUntil([&] { return rig.device.status().anglesDeci[0] > 100; }, 15000));
    rig.device.blockFinger(1, true);
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandFault); }, 5000));
    EXPECT_TRUE(rig.paused.load());
    EXPECT_NE(rig.device.status().faults & exo::kFaultStall, 0);
    ASSERT_TRUE(waitUntil(
        [&] {
            const auto s = rig.device.status();
            return s.anglesDeci[0] == 0 && s.anglesDeci[2] == 0 && s.anglesDeci[3] == 0 &&
                   s.anglesDeci[4] == 0;
        },
        5000))
        << "finger 0 at " << rig.device.status().anglesDeci[0] << " (0.1 deg)";
    const auto s = rig.device.status();
    EXPECT_EQ(s.mode, exo::DeviceMode::Idle);
    EXPECT_EQ(s.powerMask, 0x1F & ~(1U << 1)); // nothing was switched on or off by the host
    const auto frames = rig.device.received();
    EXPECT_TRUE(std::none_of(frames.begin(), frames.end(), [](const ReceivedFrame& f) {
        return f.command == exo::Command::ClearFaults;
    }));
    rig.endAndWait();
}

/// Scheduling policy and priority of this process's thread named `name` (-1 when none).///
/// Scheduling policy and priority of this process's thread named `name` (-1 when none).
std::pair<int, int> schedulingOfThread(const std::string& name) {
    QDir tasks(QStringLiteral("/proc/self/task"));
    for (const QString& tid : tasks.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QFile comm(tasks.filePath(tid + QStringLiteral("/comm")));
        if (!comm.open(QIODevice::ReadOnly) || comm.readAll().trimmed().toStdString() != name) {
            continue;
        }
        sched_param param{};
        const pid_t id = tid.toInt();
        return {sched_getscheduler(id),
                sched_getparam(id, &param) == 0 ? param.sched_priority : -1};
    }
    return {-1, -1};
}

TEST(TherapySession, TheLinkThreadRunsAtRealTimePriorityWhenTheStationGrantsIt) {
    // What this process may have: asked the same way in a throw-away thread.
    RealtimePriority allowed;
    std::thread([&allowed] { allowed = requestRealtimePriority(10); }).join();
    for (const int priority : {10, 0}) {
        SCOPED_TRACE(priority);
        Rig rig(TherapyMode::Active, false);
        rig.devices.linkRealtimePriority = priority;
        rig.start();
        rig.reachElectrodeCheck();
        const auto [policy, level] = schedulingOfThread("exo-link");
        if (priority > 0 && allowed.granted) {
            EXPECT_EQ(policy, SCHED_RR);
            EXPECT_EQ(level, priority);
        } else {
            EXPECT_EQ(policy, SCHED_OTHER);
        }
        rig.endAndWait();
    }
}

TEST(TherapySession, WatchdogTripMidTherapyPausesTellsAndRecords) {
    Rig rig(TherapyMode::Active);
    rig.plan.trials = 20;
    rig.start();
    rig.reachTherapy();
    LinkFaults deaf;
    deaf.deafen = true; // heartbeats no longer arrive: the device's watchdog trips
    rig.device.setFaults(deaf);
    ASSERT_TRUE(waitUntil([&] { return rig.paused.load(); }, 5000));
    ASSERT_TRUE(waitUntil(
        [&] { return rig.hasNotice(NoticeKind::HandFault) || rig.hasNotice(NoticeKind::HandLost); },
        5000));
    EXPECT_NE(rig.device.status().faults & exo::kFaultWatchdog, 0);
    rig.endAndWait();
    const auto kinds = rig.exoEventKinds();
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), QStringLiteral("pause")), kinds.end());
    EXPECT_TRUE(std::find(kinds.begin(), kinds.end(), QStringLiteral("fault")) != kinds.end() ||
                std::find(kinds.begin(), kinds.end(), QStringLiteral("disconnected")) !=
                    kinds.end());
}

/// Runs a passive session of 6 trials, calls `stall` 0.3 s into the second cue, and checks
/// what must follow a stall: a DisplayStall notice, the cue under way shown again, never the
/// first (already scored), and no trial scored twice. `clock` is the session's clock.
void checkAStallRepeatsOnlyTheCueUnderWay(
    TherapySession::Clock clock, const std::function<void(TherapySession*)>& stall,
    const std::function<void(TherapySession*)>& whileRunning = {}) {
    Rig rig(TherapyMode::Passive);
    rig.plan.trials = 6;
    rig.plan.displayWatchdogSec = whileRunning ? 0.5 : 0.0;
    std::mutex m;
    std::vector<std::pair<int, int>> seen; // (trial, stage) of therapy cue views; -1 = notice
    std::vector<int> scored;
    QString stallText;
    TherapySession* s = rig.start(std::move(clock));
    QObject::connect(s, &TherapySession::cueChanged, s, [&](const CueView& cue) {
        if (!cue.calibration) {
            std::lock_guard lock(m);
            seen.emplace_back(cue.trial, static_cast<int>(cue.stage));
        }
    });
    QObject::connect(s, &TherapySession::notice, s, [&](const SessionNotice& n) {
        if (n.kind == NoticeKind::DisplayStall) {
            std::lock_guard lock(m);
            seen.emplace_back(-1, -1);
            stallText = n.detail;
        }
    });
    QObject::connect(s, &TherapySession::trialFinished, s, [&](const TrialResult& r, int, int) {
        std::lock_guard lock(m);
        scored.push_back(r.index);
    });
    const auto waitFor = [&](const std::function<bool()>& done, int timeoutMs) {
        return waitUntil(
            [&] {
                if (whileRunning) {
                    whileRunning(s);
                }
                return done();
            },
            timeoutMs);
    };
    const auto cueSeen = [&](bool afterStall, int minTrial) {
        std::lock_guard lock(m);
        auto from = seen.begin();
        if (afterStall) {
            from = std::find(seen.begin(), seen.end(), std::pair<int, int>(-1, -1));
        }
        return std::any_of(from, seen.end(), [minTrial](const auto& v) {
            return v.first >= minTrial && v.second == static_cast<int>(CueView::Stage::Cue);
        });
    };
    if (whileRunning) {
        whileRunning(s);
    }
    // Frames are drawn on the way to the therapy too: a slow start is no frozen screen.
    rig.reachTherapy([&] {
        if (whileRunning) {
            whileRunning(s);
        }
    });
    ASSERT_TRUE(waitFor([&] { return cueSeen(false, 1); }, 20000));
    {
        // The stall below is the first: nothing before it was taken for a frozen screen.
        std::lock_guard lock(m);
        ASSERT_EQ(std::count(seen.begin(), seen.end(), std::pair<int, int>(-1, -1)), 0);
    }
    const std::int64_t intoTheCue = steadyNowNs() + 300'000'000;
    ASSERT_TRUE(waitFor([&] { return steadyNowNs() >= intoTheCue; }, 2000));
    stall(s);
    ASSERT_TRUE(waitFor([&] { return rig.hasNotice(NoticeKind::DisplayStall); }, 10000));
    ASSERT_TRUE(waitFor([&] { return cueSeen(true, 0); }, 10000));
    rig.endAndWait();
    std::lock_guard lock(m);
    const auto stallAt = std::find(seen.begin(), seen.end(), std::pair<int, int>(-1, -1));
    for (auto it = stallAt; it != seen.end(); ++it) {
        if (it->first >= 0 && it->second == static_cast<int>(CueView::Stage::Cue)) {
            EXPECT_GE(it->first, 1) << "a cue already scored was shown again";
        }
    }
    std::vector<int> sorted = scored;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    // The notice says how long it stood still (both stalls here last 1.5 s or more).
    const QRegularExpression forSec(QStringLiteral("for (\\d+\\.\\d) s"));
    const auto match = forSec.match(stallText);
    ASSERT_TRUE(match.hasMatch()) << stallText.toStdString();
    EXPECT_GE(match.captured(1).toDouble(), 1.4) << stallText.toStdString();
}

TEST(TherapySession, AStalledSessionThreadRepeatsTheCueUnderWayNeverOneAlreadyScored) {
    // The session thread does not run for 1.6 s (a frozen process, a blocked call) while no
    // EEG comes in either: the session's clock jumps by the stall, the headset's samples do not
    // (as when the whole process was stopped).
    static std::atomic<std::int64_t> stalledNs{0};
    stalledNs.store(0);
    checkAStallRepeatsOnlyTheCueUnderWay([] { return steadyNowNs() + stalledNs.load(); },
                                         [](TherapySession* s) {
                                             QMetaObject::invokeMethod(
                                                 s, [] { stalledNs.fetch_add(1'600'000'000); },
                                                 Qt::BlockingQueuedConnection);
                                         });
}

TEST(TherapySession, AFrozenScreenHoldsTheCuesAndRepeatsOnlyTheCueUnderWay) {
    // The GUI thread stops drawing for 1.5 s (displayAlive() not called): the patient did not
    // see the cue, so it is held and repeated once the screen draws again.
    std::int64_t frozenUntilNs = 0;
    checkAStallRepeatsOnlyTheCueUnderWay(
        {}, [&](TherapySession*) { frozenUntilNs = steadyNowNs() + 1'500'000'000; },
        [&](TherapySession* s) {
            if (steadyNowNs() >= frozenUntilNs) {
                s->displayAlive(); // what the GUI does at every frame it draws
            }
        });
}

/// The simulated headset behind a reader that can be held still (its thread stops, as in a
/// frozen process); when let go, the samples of that time come in at once, as a real headset's
/// buffer delivers them (the simulated one catches up, at most 2 s a read).
class HoldableHeadset final : public EegSource {
public:
    explicit HoldableHeadset(std::unique_ptr<SimulatedHeadset> inner)
        : m_inner(std::move(inner)) {}
    Result<void> start() override { return m_inner->start(); }
    void stop() noexcept override {
        held.store(false);
        m_inner->stop();
    }
    Result<std::size_t> read(SampleBlock& out, std::chrono::milliseconds timeout) override {
        while (held.load()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return m_inner->read(out, timeout);
    }
    const SourceInfo& info() const noexcept override { return m_inner->info(); }
    std::vector<ContactQuality> contactQuality() const override {
        return m_inner->contactQuality();
    }
    std::vector<ContactQuality> referenceQuality() const override {
        return m_inner->referenceQuality();
    }

    std::atomic<bool> held{false};

private:
    std::unique_ptr<SimulatedHeadset> m_inner;
};

TEST(TherapySession, TheEegOfAStallThatComesInAfterItDoesNotRunTheCueOnUnseen) {
    // A station that froze (the session's and the decoder's threads stood still; the hand's
    // link thread ran on, so the hand did not latch): the session's next tick sees the stall
    // before the EEG of that time comes in, all at once. That EEG must not run the cue under
    // way on unseen: every trial is scored only after its cue was shown for (nearly) its whole
    // 2 s (at least 1.75 s; with the EEG of the hold run on unseen it was 2 s minus the hold,
    // 1.5 s), and none is skipped. (The headset's reader is held 0.7 s, below the runner's 1-s
    // silence limit; the session's clock jumps 3 s.)
    static std::atomic<std::int64_t> stalledNs{0};
    stalledNs.store(0);
    // What the session's thread writes from its signals is declared before the rig, so that it
    // outlives the session: the thread may still emit while the test returns (a crash, exit
    // 139, once in six runs on a loaded machine when these were destroyed first).
    std::mutex m;
    std::vector<std::int64_t> cueStartNs; // a cue began, or began again (its time left grew)
    std::vector<double> shownSec;         // per scored trial: how long its cue had been shown
    int lastTrial = -1;
    double lastLeft = 0.0;
    std::atomic<HoldableHeadset*> headset{nullptr};
    Rig rig(TherapyMode::Passive);
    rig.plan.trials = 4;
    rig.devices.makeSource = [&headset]() -> Result<std::unique_ptr<EegSource>> {
        SimulatedHeadsetConfig config;
        config.seed = 11;
        auto holdable =
            std::make_unique<HoldableHeadset>(std::make_unique<SimulatedHeadset>(config));
        headset.store(holdable.get());
        return holdable;
    };
    TherapySession* s = rig.start([] { return steadyNowNs() + stalledNs.load(); });
    QObject::connect(s, &TherapySession::cueChanged, s, [&](const CueView& cue) {
        std::lock_guard lock(m);
        const bool cueing = !cue.calibration && cue.stage == CueView::Stage::Cue;
        if (cueing && (cue.trial != lastTrial || cue.secondsLeft > lastLeft + 0.2)) {
            cueStartNs.push_back(steadyNowNs());
        }
        lastTrial = cueing ? cue.trial : -1;
        lastLeft = cue.secondsLeft;
    });
    QObject::connect(s, &TherapySession::trialFinished, s, [&](const TrialResult&, int, int) {
        std::lock_guard lock(m);
        shownSec.push_back(cueStartNs.empty()
                               ? 0.0
                               : static_cast<double>(steadyNowNs() - cueStartNs.back()) / 1e9);
    });
    rig.reachTherapy();
    ASSERT_TRUE(waitUntil(
        [&] {
            std::lock_guard lock(m);
            return lastTrial == 1 && lastLeft < 1.5;
        },
        20000));
    headset.load()->held.store(true);
    // Held 0.7 s in all: inside the runner's 1-s stall timeout, which would pause the therapy
    // as a lost headset (the runner's own thread runs on here).
    QTest::qWait(500);
    // The session's thread "wakes" 3 s later (its clock jumps), the decoder's after it.
    QMetaObject::invokeMethod(
        s, [] { stalledNs.fetch_add(3'000'000'000); }, Qt::BlockingQueuedConnection);
    QTest::qWait(200);
    headset.load()->held.store(false);
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 30000));
    EXPECT_TRUE(rig.hasNoticeSaying(QStringLiteral("the session did not run for 3.")));
    std::lock_guard lock(rig.mutex);
    EXPECT_FALSE(rig.outcome.interrupted) << rig.outcome.reason.toStdString();
    EXPECT_EQ(rig.outcome.results.size(), 4U);
    std::lock_guard seenLock(m);
    ASSERT_EQ(shownSec.size(), 4U);
    for (std::size_t i = 0; i < shownSec.size(); ++i) {
        EXPECT_GE(shownSec[i], 1.75)
            << "trial " << i + 1 << " was scored after its cue was shown " << shownSec[i] << " s";
    }
}

TEST(TherapySession, AControllerResetMidSessionIsARestartThatPausesUntilTheHandIsConfirmed) {
    Rig rig(TherapyMode::Passive);
    rig.plan.trials = 20;
    rig.plan.cueSec = 4.0; // a passive close reaches 40° well within its cue, also under load
    TherapySession* s = rig.start();
    rig.reachTherapy();
    // The MCU resets mid-flexion (its task watchdog after a hang): it comes back unpowered and,
    // without position feedback, reports the open angle.
    ASSERT_TRUE(waitUntil([&] { return rig.device.handAngleDeci(0) >= 400; }, 15000));
    const auto resetAt = std::chrono::steady_clock::now();
    rig.device.simulateReset(exo::ResetCause::Watchdog);
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandRestarted); }, 5000));
    ASSERT_TRUE(waitUntil([&] { return rig.paused.load(); }, 5000));
    ASSERT_TRUE(waitUntil(
        [&] { return rig.readiness.load() == static_cast<int>(HandReadiness::Unpowered); }, 5000));
    // Nothing powers the hand or resumes the therapy by itself, and nothing is sent to move it
    // (not even the pause's "open", which an unpowered device refuses).
    QTest::qWait(600);
    EXPECT_EQ(rig.device.status().powerMask, 0);
    const auto frames = rig.device.received();
    EXPECT_EQ(std::count_if(frames.begin(), frames.end(),
                            [&](const ReceivedFrame& f) {
                                return f.command == exo::Command::SetTargets && f.at > resetAt;
                            }),
              0);
    EXPECT_FALSE(rig.hasNotice(NoticeKind::HandCommandRefused));
    EXPECT_EQ(rig.framesReceived(exo::Command::PowerOn), 1); // the one at the session's start
    // The hand state keeps where the fingers were, for the therapist's prompt, and the picture
    // draws them there (marked as last known), not at the open angle the device reports.
    EXPECT_GE(rig.angleBeforeRestartDeg.load(), 25.0);
    EXPECT_EQ(rig.device.status().anglesDeci[0], 0);
    EXPECT_TRUE(rig.anglesLastKnown.load());
    EXPECT_GE(rig.drawnMaxAngleDeg.load(), 25.0);
    s->resume();
    QTest::qWait(300);
    EXPECT_TRUE(rig.paused.load()); // refused: the hand is not ready
    s->confirmHandOpen();
    ASSERT_TRUE(waitUntil(
        [&] { return rig.readiness.load() == static_cast<int>(HandReadiness::Ready); }, 5000));
    EXPECT_EQ(rig.framesReceived(exo::Command::PowerOn), 2);
    EXPECT_EQ(rig.angleBeforeRestartDeg.load(), 0.0); // powered again: nothing left to warn of
    EXPECT_FALSE(rig.anglesLastKnown.load());         // and the picture shows the report again
    EXPECT_LT(rig.drawnMaxAngleDeg.load(), 1.0);
    s->resume();
    ASSERT_TRUE(waitUntil([&] { return !rig.paused.load(); }, 5000));
    rig.endAndWait();
    const auto kinds = rig.exoEventKinds();
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), QStringLiteral("restart")), kinds.end());
    // Both power-ons, each recorded when the device acknowledged it.
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("power-on")), 2);
}

TEST(TherapySession, APowerOnTheHandRefusedIsNotRecordedAsAPowerOn) {
    // A hand with position feedback whose finger was moved by hand refuses the power-on at the
    // open angle (POSITION_MISMATCH). The records had said "power-on" at the request.
    exo::FirmwareConfig feedback;
    feedback.feedbackMask = 0x1F;
    Rig rig(TherapyMode::Active, true, feedback);
    rig.device.moveFingerByHand(1, 500);
    TherapySession* s = rig.start();
    ASSERT_TRUE(waitUntil(
        [&] { return rig.readiness.load() == static_cast<int>(HandReadiness::Unpowered); }, 5000));
    s->confirmHandOpen();
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandCommandRefused); }, 5000));
    rig.endAndWait();
    const auto kinds = rig.exoEventKinds();
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("power-on")), 0);
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("refused")), 1);
    EXPECT_EQ(rig.device.status().powerMask, 0);
}

TEST(TherapySession, ARestartFirstSeenByACommandsRefusalIsRecordedAsARestartNotARefusal) {
    // The controller resets just before a SET_TARGETS: the host learns of it from that
    // command's NACK HELLO_REQUIRED. The records had held "refused" and a pause for a refused
    // command, and no restart at all (an outside audit).
    Rig rig(TherapyMode::Passive);
    rig.plan.trials = 20;
    rig.start();
    rig.reachTherapy();
    ASSERT_TRUE(waitUntil([&] { return rig.device.handAngleDeci(0) >= 100; }, 15000));
    LinkFaults reset;
    reset.resetBeforeNextSetTargets = true;
    rig.device.setFaults(reset);
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandRestarted); }, 10000));
    ASSERT_TRUE(waitUntil([&] { return rig.paused.load(); }, 5000));
    EXPECT_FALSE(rig.hasNotice(NoticeKind::HandCommandRefused));
    rig.endAndWait();
    const auto kinds = rig.exoEventKinds();
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), QStringLiteral("restart")), kinds.end());
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), QStringLiteral("cancelled")), kinds.end());
    EXPECT_EQ(std::find(kinds.begin(), kinds.end(), QStringLiteral("refused")), kinds.end());
    const auto causes = rig.column(
        QStringLiteral("SELECT detail FROM exo_events WHERE kind = 'pause' ORDER BY id"));
    ASSERT_FALSE(causes.empty());
    EXPECT_EQ(causes.front().toString(), QStringLiteral("hand-restart"));
}

TEST(TherapySession, AfterAResetAHandThatMeasuresItsFingersIsDrawnWhereTheyAre) {
    // With position feedback the device reports the measured angles after a boot: the picture
    // shows them as they are, not as last known.
    exo::FirmwareConfig feedback;
    feedback.feedbackMask = 0x1F;
    Rig rig(TherapyMode::Passive, false, feedback);
    rig.plan.trials = 20;
    rig.plan.cueSec = 4.0;
    rig.start();
    rig.reachTherapy();
    ASSERT_TRUE(waitUntil([&] { return rig.device.handAngleDeci(0) >= 400; }, 15000));
    rig.device.simulateReset(exo::ResetCause::Watchdog);
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandRestarted); }, 5000));
    ASSERT_TRUE(waitUntil(
        [&] { return rig.readiness.load() == static_cast<int>(HandReadiness::Unpowered); }, 5000));
    EXPECT_GE(rig.angleBeforeRestartDeg.load(), 25.0); // the prompt still warns
    // The first status after the boot may come before the first reading (last known till then).
    EXPECT_TRUE(waitUntil(
        [&] { return !rig.anglesLastKnown.load() && rig.drawnMaxAngleDeg.load() >= 25.0; }, 2000))
        << "drawn " << rig.drawnMaxAngleDeg.load() << " last known " << rig.anglesLastKnown.load();
    EXPECT_EQ(rig.device.status().anglesDeci[0], 0); // its output is open, the finger is not
    rig.endAndWait();
}

TEST(TherapySession, TrialsAfterAHeadsetRestartAreDatedWhenTheirCueWasShown) {
    // Stream seconds stand still while a stopped headset is restarted: dating trials by
    // "first sample + stream seconds" put every later trial as early as the headset was off.
    Rig rig(TherapyMode::Passive);
    rig.plan.trials = 6;
    rig.plan.cueSec = 2.0;
    TherapySession* s = rig.start();
    rig.reachTherapy();
    ASSERT_TRUE(waitUntil([&] { return rig.storedTrials() >= 1; }, 15000));
    rig.headset_.load()->injectSwitchOff();
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HeadsetLost); }, 10000));
    QTest::qWait(4000); // the headset is off for 4 s
    const QDateTime resumedAt = QDateTime::currentDateTimeUtc();
    s->resume();
    ASSERT_TRUE(waitUntil([&] { return !rig.paused.load(); }, 10000));
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 60000));
    std::vector<QDateTime> onsets;
    for (const auto& v : rig.column(QStringLiteral("SELECT onset_at FROM trials ORDER BY id"))) {
        onsets.push_back(QDateTime::fromString(v.toString(), Qt::ISODateWithMs));
    }
    ASSERT_EQ(onsets.size(), 6U);
    int afterResume = 0;
    for (std::size_t i = 1; i < onsets.size(); ++i) {
        ASSERT_TRUE(onsets[i].isValid());
        EXPECT_GE(onsets[i - 1].msecsTo(onsets[i]), 1900) << "trial " << i + 1;
        if (onsets[i] > resumedAt.addMSecs(-500)) {
            ++afterResume;
        }
    }
    // The trials run after the restart are dated after it (the bug dated them 4 s early).
    EXPECT_GE(afterResume, 3);
    // The last cue began one cue (2 s) before the end, give or take the end itself.
    EXPECT_LE(onsets.back().msecsTo(QDateTime::currentDateTimeUtc()), 3500);
}

TEST(TherapySession, RefusedTargetsAreNotRecordedAsMovementsAndPauseTheSession) {
    Rig rig(TherapyMode::Passive); // passive: the first move cue closes the hand, always
    rig.plan.trials = 6;
    TherapySession* s = rig.start();
    rig.reachElectrodeCheck();
    LinkFaults refuse;
    refuse.refuseSetTargets = true;
    rig.device.setFaults(refuse);
    s->proceedFromElectrodes();
    ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::HandCommandRefused); }, 15000));
    ASSERT_TRUE(waitUntil([&] { return rig.paused.load(); }, 5000));
    rig.endAndWait();
    const auto kinds = rig.exoEventKinds();
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("passive-close")), 0);
    EXPECT_GE(std::count(kinds.begin(), kinds.end(), QStringLiteral("refused")), 1);
}

TEST(TherapySession, TrialsRecordWhoClosedTheHandAndTheModeAsChosen) {
    Rig rig(TherapyMode::Passive); // passive: every move cue closes the hand, by the device
    rig.plan.trials = 4;
    rig.plan.alternateCues = true; // rest, move, rest, move
    TherapySession* s = rig.start();
    rig.reachElectrodeCheck();
    s->proceedFromElectrodes();
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 30000));
    {
        std::lock_guard lock(rig.mutex);
        ASSERT_EQ(rig.outcome.results.size(), 4U);
        for (const auto& r : rig.outcome.results) {
            EXPECT_EQ(r.closedBy, r.cue == Cue::Move ? HandCloser::Device : HandCloser::None)
                << "trial " << r.index;
        }
    }
    ASSERT_TRUE(waitUntil(
        [&] {
            return rig.column(QStringLiteral("SELECT count(*) FROM trials")).front().toInt() == 4;
        },
        5000));
    std::vector<QString> closers;
    for (const auto& v :
         rig.column(QStringLiteral("SELECT hand_closed_by FROM trials ORDER BY trial_index"))) {
        closers.push_back(v.toString());
    }
    EXPECT_EQ(closers, (std::vector<QString>{QStringLiteral("none"), QStringLiteral("device"),
                                             QStringLiteral("none"), QStringLiteral("device")}));
    EXPECT_EQ(rig.column(QStringLiteral("SELECT mode_chosen FROM sessions")).front().toString(),
              QStringLiteral("passive"));
}

TEST(TherapySession, AcknowledgedTargetsAreRecordedWhenTheDeviceAcceptedThem) {
    Rig rig(TherapyMode::Passive);
    rig.plan.trials = 2; // rest, move (alternating)
    TherapySession* s = rig.start();
    rig.reachElectrodeCheck();
    s->proceedFromElectrodes();
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 20000));
    const auto kinds = rig.exoEventKinds();
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("passive-close")), 1);
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("passive-open")), 1);
    std::lock_guard lock(rig.mutex);
    EXPECT_FALSE(rig.outcome.interrupted) << rig.outcome.reason.toStdString();
    EXPECT_EQ(rig.outcome.trialsStored, 2);
    EXPECT_EQ(rig.outcome.trialsNotStored, 0);
    EXPECT_TRUE(rig.outcome.endRecorded);
}

TEST(TherapySession, DecisionsOlderThan300MsNeverReachTheHand) {
    Rig rig(TherapyMode::Active, false);
    rig.plan.trials = 4;
    // The session's clock runs 400 ms ahead of the samples' time stamps: every decision is old.
    TherapySession* s = rig.start([] { return steadyNowNs() + 400'000'000; });
    rig.reachElectrodeCheck();
    s->proceedFromElectrodes();
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 30000));
    std::lock_guard lock(rig.mutex);
    EXPECT_FALSE(rig.outcome.interrupted) << rig.outcome.reason.toStdString();
    EXPECT_GT(rig.outcome.staleDecisions, 40U);
    EXPECT_EQ(rig.framesReceived(exo::Command::SetTargets), 0);
}

TEST(TherapySession, AssistAsNeededMoveCuesHoldTheAttemptTheCloseAndTheHold) {
    // The session and the GUI's run plan count with this one rule.
    exo::HandLimits limits;
    for (auto& finger : limits.fingers) {
        finger = {0, 1200}; // 0–120°
    }
    exo::AssistAsNeededMode::Config assist; // 5 s attempt, 80 % at 30 °/s, 2 s hold
    const double close = exo::AssistAsNeededMode(limits, assist).closeSeconds();
    EXPECT_GT(close, 96.0 / 30.0); // 96° at 30 °/s, and the ramps
    const double cue = assistMoveCueSec(limits, assist, 4.0);
    EXPECT_DOUBLE_EQ(cue, std::ceil((5.0 + close + 2.0) * 10.0) / 10.0);
    EXPECT_GE(cue, 5.0 + close + 2.0);
    EXPECT_LT(cue, 5.0 + close + 2.0 + 0.1 + 1e-9);
    EXPECT_DOUBLE_EQ(cue, 10.4); // the figure docs/user-guide.md gives for the default range
    // Never shorter than the plain cue.
    assist.timeoutSec = 0.5;
    assist.holdSec = 0.1;
    assist.gripPercent = 10.0;
    EXPECT_DOUBLE_EQ(assistMoveCueSec(limits, assist, 4.0), 4.0);
}

TEST(TherapySession, AssistAsNeededClosesOnlyAtItsTimeoutAndCreditsTheAssist) {
    // Decisions carry steady-clock time stamps; the assist's timeout runs on its cue's stream
    // clock. Mixing the two closed the hand 0.08 s into every move cue and credited the patient.
    Rig rig(TherapyMode::AssistAsNeeded);
    rig.plan.trials = 2;
    rig.plan.alternateCues = true; // rest, then move
    rig.plan.cueSec = 2.0;
    rig.plan.assist.timeoutSec = 1.5;
    rig.plan.assist.holdSec = 0.5;
    rig.plan.assist.dwellNs = 100'000'000'000; // the patient's intent never closes it here
    std::atomic<std::int64_t> moveCueNs{0};
    std::atomic<bool> lengthened{false};
    TherapySession* s = rig.start();
    QObject::connect(s, &TherapySession::logLine, s, [&](const QString& line) {
        if (line.startsWith(QStringLiteral("cue 2/2"))) {
            moveCueNs.store(steadyNowNs());
        }
        if (line.startsWith(QStringLiteral("assist as needed: move cues last"))) {
            lengthened.store(true);
        }
    });
    rig.reachElectrodeCheck();
    s->proceedFromElectrodes();
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 30000));
    ASSERT_NE(moveCueNs.load(), 0);
    EXPECT_TRUE(lengthened.load()) << "a 2-s cue holds neither the wait nor the close";
    const auto frames = rig.device.received();
    const auto close = std::find_if(frames.begin(), frames.end(), [](const ReceivedFrame& f) {
        return f.command == exo::Command::SetTargets;
    });
    ASSERT_NE(close, frames.end());
    const double afterCueSec =
        static_cast<double>(
            std::chrono::duration_cast<std::chrono::nanoseconds>(close->at.time_since_epoch())
                .count() -
            moveCueNs.load()) /
        1e9;
    EXPECT_GE(afterCueSec, 1.4) << "the hand closed before the patient's 1.5 s were over";
    const auto kinds = rig.exoEventKinds();
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("assisted-close")), 1);
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("close")), 0);
    std::vector<QString> closedBy;
    for (const auto& v :
         rig.column(QStringLiteral("SELECT hand_closed_by FROM trials ORDER BY id"))) {
        closedBy.push_back(v.toString());
    }
    EXPECT_EQ(closedBy, (std::vector<QString>{QStringLiteral("none"), QStringLiteral("assist")}));
}

TEST(TherapySession, GatedWindowsOpenAClosedHandWithinTwoSeconds) {
    Rig rig(TherapyMode::AssistAsNeeded, false);
    rig.plan.trials = 2;
    rig.plan.restCueSec = 2.0;
    rig.plan.cueSec = 8.0;
    rig.plan.assist.timeoutSec = 0.5; // the device completes the movement at once
    rig.plan.assist.holdSec = 10.0;   // and would hold the hand closed for long
    rig.plan.alternateCues = true;    // rest, then move
    TherapySession* s = rig.start();
    rig.reachElectrodeCheck();
    s->proceedFromElectrodes();
    // Let the hand close in the move cue, then lose an electrode: every window is gated.
    ASSERT_TRUE(
        waitUntil([&] { return rig.framesReceived(exo::Command::SetTargets) >= 1; }, 15000));
    ASSERT_TRUE(waitUntil([&] { return rig.device.status().targetsDeci[1] > 0; }, 5000));
    ASSERT_TRUE(rig.headset_.load()->injectDisconnectedElectrode("FC5").has_value());
    const auto lostAt = std::chrono::steady_clock::now();
    ASSERT_TRUE(waitUntil([&] { return rig.device.status().targetsDeci[1] == 0; }, 5000));
    const auto openedAfter = std::chrono::steady_clock::now() - lostAt;
    // The 1-s window holding the fault plus the 2-s rule.
    EXPECT_LE(std::chrono::duration_cast<std::chrono::milliseconds>(openedAfter).count(), 3500);
    rig.endAndWait();
}

TEST(TherapySession, AfterTheEndTheDeviceOnlyEverSeesIdleAndNoClears) {
    Rig rig(TherapyMode::Active, false);
    rig.plan.trials = 2;
    TherapySession* s = rig.start();
    rig.reachElectrodeCheck();
    s->proceedFromElectrodes();
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 20000));
    // Long enough for several reconnect attempts (500 ms each) and the device's watchdog.
    rig.expectSilentAndIdleAfterTheEnd(1500);
    EXPECT_EQ(rig.framesReceived(exo::Command::ClearEStop), 0);
    EXPECT_EQ(rig.framesReceived(exo::Command::ClearFaults), 0);
    EXPECT_FALSE(rig.device.status().heartbeatLive);
}

TEST(TherapySession, RecordsThatStopAcceptingWritesPauseTheSessionAndTheSummarySaysSo) {
    Rig rig(TherapyMode::Active);
    rig.plan.trials = 20;
    TherapySession* s = rig.start();
    rig.reachTherapy();
    // Another program locks the database file exclusively: from now on no write succeeds.
    const QString name = QStringLiteral("therapy_session_test_locker");
    {
        QSqlDatabase locker = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        locker.setDatabaseName(rig.dir.filePath(QStringLiteral("records.sqlite")));
        ASSERT_TRUE(locker.open());
        QSqlQuery q(locker);
        ASSERT_TRUE(q.exec(QStringLiteral("BEGIN EXCLUSIVE")))
            << q.lastError().text().toStdString();
        ASSERT_TRUE(waitUntil([&] { return rig.hasNotice(NoticeKind::RecordsFailed); }, 20000));
        {
            // The notice says it pauses; the pause itself is signalled just after the notice.
            std::lock_guard lock(rig.mutex);
            const auto first =
                std::find_if(rig.notices.begin(), rig.notices.end(), [](const SessionNotice& n) {
                    return n.kind == NoticeKind::RecordsFailed;
                });
            EXPECT_TRUE(first->paused);
        }
        EXPECT_TRUE(waitUntil([&] { return rig.paused.load(); }, 2000));
        // The lease's renewals (every 2 s) fail on the same lock: that is the records failing,
        // not another program taking the session over.
        ASSERT_TRUE(waitUntil(
            [&] { return rig.hasNoticeSaying(QStringLiteral("not saved: lease")); }, 20000));
        EXPECT_FALSE(rig.hasNotice(NoticeKind::LeaseLost));
        s->end(QStringLiteral("test done"), SessionEnd::EndedByTherapist);
        ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 30000));
        ASSERT_TRUE(q.exec(QStringLiteral("ROLLBACK")));
    }
    QSqlDatabase::removeDatabase(name);
    std::lock_guard lock(rig.mutex);
    EXPECT_GT(rig.outcome.failedWrites, 0);
    EXPECT_EQ(rig.outcome.trialsStored + rig.outcome.trialsNotStored,
              static_cast<int>(rig.outcome.results.size()));
    EXPECT_FALSE(rig.outcome.endRecorded); // the end, too, could not be written
}

TEST(TherapySession, WritesThatFailedAreWrittenAgainWhenTheRecordsComeBack) {
    // Another program holds the database for a few seconds: the trial that ended meanwhile and
    // the hand's pause are not lost; resuming writes them again, dated when they happened.
    Rig rig(TherapyMode::Passive, false);
    rig.recordsOptions.busyTimeoutMs = 300; // a write fails 0.3 s into the lock, not 5 s
    rig.openRecords();
    rig.plan.trials = 4;
    rig.plan.leaseRenewMs = 600000; // no renewal in the way: the first write to fail is a trial
    TherapySession* s = rig.start();
    rig.reachTherapy();
    ASSERT_TRUE(waitUntil([&] { return rig.storedTrials() >= 1; }, 15000));
    rig.asAnotherProgram([&](QSqlQuery& q) {
        ASSERT_TRUE(q.exec(QStringLiteral("BEGIN EXCLUSIVE")));
        ASSERT_TRUE(waitUntil(
            [&] { return rig.hasNoticeSaying(QStringLiteral("not saved: trial")); }, 20000));
        // The pause that the failure caused is a hand event that cannot be written either.
        ASSERT_TRUE(waitUntil(
            [&] { return rig.hasNoticeSaying(QStringLiteral("not saved: hand event pause")); },
            10000));
        // Resume while the records still fail: it asks them first, and nothing moves.
        const auto resumedAt = std::chrono::steady_clock::now();
        s->resume();
        ASSERT_TRUE(waitUntil(
            [&] {
                return rig.hasNoticeSaying(QStringLiteral("not saved: records check")) ||
                       rig.hasNoticeNaming(QStringLiteral("also not saved: records check")) ||
                       rig.hasNoticeNaming(QStringLiteral(", records check"));
            },
            10000));
        QTest::qWait(300);
        EXPECT_TRUE(rig.paused.load());
        const auto frames = rig.device.received();
        EXPECT_EQ(std::count_if(frames.begin(), frames.end(),
                                [&](const ReceivedFrame& f) {
                                    return f.command == exo::Command::SetTargets &&
                                           f.at > resumedAt;
                                }),
                  0);
        ASSERT_TRUE(q.exec(QStringLiteral("ROLLBACK")));
    });
    ASSERT_TRUE(rig.paused.load());
    const QDateTime failedBy = QDateTime::currentDateTimeUtc();
    QTest::qWait(1200);
    s->resume();
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 60000));
    // The pause, written again at the resume, keeps the time it happened.
    const auto paused = rig.column(
        QStringLiteral("SELECT at FROM exo_events WHERE kind = 'pause' AND detail = 'records'"));
    ASSERT_EQ(paused.size(), 1U) << "the pause was not written again";
    EXPECT_LE(QDateTime::fromString(paused.front().toString(), Qt::ISODateWithMs), failedBy);
    const auto kinds = rig.exoEventKinds();
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("pause")), 1);
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("resume-refused")), 1);
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), QStringLiteral("resume")), 1);
    std::lock_guard lock(rig.mutex);
    EXPECT_EQ(rig.outcome.failedWrites, 0); // every write reached the records in the end
    EXPECT_EQ(rig.outcome.trialsNotStored, 0);
    EXPECT_EQ(rig.outcome.trialsStored, static_cast<int>(rig.outcome.results.size()));
    EXPECT_EQ(rig.storedTrials(), static_cast<int>(rig.outcome.results.size()));
}

TEST(TherapySession, RecordsTakenOverByAnotherProgramEndTheSessionInsteadOfAResumableOne) {
    // Another program ended this session in the records (as a recovery does): a therapy that
    // could still be resumed would move the hand for a session nobody records.
    Rig rig(TherapyMode::Passive);
    rig.plan.trials = 20;
    rig.start();
    rig.reachTherapy();
    ASSERT_TRUE(waitUntil([&] { return rig.storedTrials() >= 1; }, 15000));
    rig.asAnotherProgram([](QSqlQuery& q) {
        ASSERT_TRUE(q.exec(QStringLiteral("UPDATE sessions SET status = 'interrupted'")))
            << q.lastError().text().toStdString();
    });
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 10000)); // the next renewal
    EXPECT_TRUE(rig.hasNotice(NoticeKind::LeaseLost));
    {
        std::lock_guard lock(rig.mutex);
        EXPECT_TRUE(rig.outcome.interrupted);
        ASSERT_TRUE(rig.outcome.cause.has_value());
        EXPECT_EQ(*rig.outcome.cause, NoticeKind::LeaseLost);
    }
    rig.expectSilentAndIdleAfterTheEnd(500);
}

TEST(TherapySession, ASecondSessionOnTheSameRecordsLeavesTheLiveOneAlone) {
    Rig rig(TherapyMode::Passive);
    rig.plan.trials = 10; // 22 s: longer than a lease lives without renewal (15 s)
    rig.start();
    rig.reachTherapy();
    // Past the 15 s a lease lives without renewal: the session renews it every 2 s.
    QTest::qWait(16000);
    // A second program (its own worker and connection) starts up on the same file: it marks
    // stale sessions interrupted and tries to begin one of its own.
    {
        auto second = db::DatabaseWorker::start(rig.dir.filePath(QStringLiteral("records.sqlite")));
        ASSERT_TRUE(second.has_value());
        const auto actor = db::Actor::system(QStringLiteral("second"));
        auto marked = (*second)
                          ->submit<int>([actor](const db::Connection& c) {
                              return db::SessionRepository(c).markInterrupted(actor);
                          })
                          .get();
        ASSERT_TRUE(marked.has_value());
        EXPECT_EQ(*marked, 0); // the live session's lease is fresh
        db::DatabaseRecordingSink other(**second, actor);
        SessionStartRecord start = rig.plan.record;
        start.startedAt = QDateTime::currentDateTimeUtc();
        EXPECT_FALSE(other.begin(start).get().has_value());
    }
    // And a real second program: the headless demo on the same records does not start.
    QProcess demo;
    demo.setProcessChannelMode(QProcess::MergedChannels);
    demo.start(QString::fromUtf8(NEUROHAND_CLI_PATH),
               {QStringLiteral("demo"), QStringLiteral("--trials"), QStringLiteral("2"),
                QStringLiteral("--db"), rig.dir.filePath(QStringLiteral("records.sqlite"))});
    ASSERT_TRUE(demo.waitForFinished(60000));
    const QString demoOut = QString::fromUtf8(demo.readAll());
    EXPECT_EQ(demo.exitCode(), 1) << demoOut.toStdString();
    EXPECT_TRUE(demoOut.contains(QStringLiteral("another session is live")))
        << demoOut.toStdString();
    ASSERT_TRUE(waitUntil([&] { return rig.endedFlag.load(); }, 30000));
    std::lock_guard lock(rig.mutex);
    EXPECT_FALSE(rig.outcome.interrupted) << rig.outcome.reason.toStdString();
    EXPECT_EQ(rig.outcome.trialsStored, 10);
    EXPECT_EQ(rig.outcome.failedWrites, 0);
    EXPECT_EQ(rig.storedTrials(), 10);
}

// ---- neurohand-cli demo on a real serial port (the pty), the same core ----------------------

struct CliRun {
    int exitCode = -1;
    QString out;
};

/// Runs `neurohand-cli demo` on the pty. With `atFirstCue`, waits for the therapy's first cue,
/// calls it (e.g. to fault the device), then waits for the end; with `terminateAfterMs`, sends
/// SIGTERM that long after the first cue, as a lab's script would.
CliRun runDemo(PtyDevice& device, QStringList extra, int timeoutMs = 60000,
               int terminateAfterMs = 0, const std::function<void()>& atFirstCue = {}) {
    QProcess process;
    QStringList args{QStringLiteral("demo"),
                     QStringLiteral("--exo"),
                     QString::fromStdString(device.slavePath()),
                     QStringLiteral("--rest"),
                     QStringLiteral("1.5"),
                     QStringLiteral("--move"),
                     QStringLiteral("1.5")};
    args << extra;
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(QString::fromUtf8(NEUROHAND_CLI_PATH), args);
    EXPECT_TRUE(process.waitForStarted(10000));
    CliRun run;
    if (terminateAfterMs > 0 || atFirstCue) {
        QElapsedTimer waited;
        waited.start();
        while (waited.elapsed() < timeoutMs && !run.out.contains(QStringLiteral("cue 1/"))) {
            process.waitForReadyRead(200);
            run.out += QString::fromUtf8(process.readAll());
        }
        if (atFirstCue) {
            atFirstCue();
        } else {
            QTest::qWait(terminateAfterMs);
            process.terminate(); // SIGTERM
        }
    }
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
    }
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out += QString::fromUtf8(process.readAll());
    return run;
}

int count(const std::vector<ReceivedFrame>& frames, exo::Command command) {
    return static_cast<int>(std::count_if(
        frames.begin(), frames.end(), [command](const auto& f) { return f.command == command; }));
}

TEST(TherapySessionCli, DemoDrivesARealSerialHandWithTheProtocolsOrder) {
    PtyDevice device;
    const auto run = runDemo(device, {QStringLiteral("--trials"), QStringLiteral("2"),
                                      QStringLiteral("--hand-open-confirmed")});
    ASSERT_EQ(run.exitCode, 0) << run.out.toStdString();
    EXPECT_TRUE(run.out.contains(QStringLiteral("exoskeleton connected"))) << run.out.toStdString();
    const auto frames = device.received();
    ASSERT_FALSE(frames.empty());
    EXPECT_EQ(frames.front().command, exo::Command::Hello);
    EXPECT_EQ(count(frames, exo::Command::PowerOn), 1);
    EXPECT_EQ(count(frames, exo::Command::ClearEStop), 0);
    EXPECT_EQ(count(frames, exo::Command::ClearFaults), 0);
    EXPECT_GE(count(frames, exo::Command::Heartbeat), 20);
    EXPECT_EQ(frames.back().command, exo::Command::SetMode);
    EXPECT_EQ(device.status().mode, exo::DeviceMode::Idle);
}

TEST(TherapySessionCli, DemoPowersARealHandOnlyWhenTheOperatorConfirmedItOpen) {
    // The finger may have been moved by hand while the servos were off: powering it at the open
    // angle would drive it there at the servo's native speed. Nothing goes out unconfirmed.
    PtyDevice device;
    const auto refused = runDemo(device, {QStringLiteral("--trials"), QStringLiteral("2")});
    EXPECT_EQ(refused.exitCode, 1) << refused.out.toStdString();
    EXPECT_TRUE(refused.out.contains(QStringLiteral("nothing was powered")))
        << refused.out.toStdString();
    EXPECT_TRUE(refused.out.contains(QStringLiteral("--hand-open-confirmed")));
    EXPECT_EQ(count(device.received(), exo::Command::PowerOn), 0);
    EXPECT_EQ(count(device.received(), exo::Command::SetTargets), 0);
    EXPECT_EQ(device.status().powerMask, 0);
}

TEST(TherapySessionCli, DemoEndsWhenTheHandRefusesToPowerOnInsteadOfWaiting) {
    // A hand with position feedback whose finger was moved by hand: the confirmed power-on at
    // the open angle is refused (POSITION_MISMATCH). Headless, nobody can resolve it.
    exo::FirmwareConfig config;
    config.feedbackMask = 0x1F;
    PtyDevice device(config);
    device.moveFingerByHand(1, 500);
    QElapsedTimer took;
    took.start();
    const auto run = runDemo(
        device,
        {QStringLiteral("--trials"), QStringLiteral("2"), QStringLiteral("--hand-open-confirmed")},
        30000);
    EXPECT_EQ(run.exitCode, 1) << run.out.toStdString();
    EXPECT_LT(took.elapsed(), 15000);
    EXPECT_TRUE(run.out.contains(QStringLiteral("the hand refused a command")))
        << run.out.toStdString();
    EXPECT_EQ(count(device.received(), exo::Command::PowerOn), 1);
    EXPECT_EQ(count(device.received(), exo::Command::SetTargets), 0);
    EXPECT_EQ(device.status().powerMask, 0);
}

TEST(TherapySessionCli, DemoDoesNotClearAnEStopPressedAfterTheHandConnected) {
    // --clear-estop-confirmed speaks for the hand as found at connect. The hand's own button,
    // pressed between its power-on and the therapy, is not that: the demo had cleared it and
    // powered the hand again (an outside audit).
    PtyDevice device;
    LinkFaults faults;
    faults.afterFirstPowerOn = LinkFaults::AfterFirstPowerOn::PressEStop;
    device.setFaults(faults);
    const auto run = runDemo(device,
                             {QStringLiteral("--trials"), QStringLiteral("2"),
                              QStringLiteral("--hand-open-confirmed"),
                              QStringLiteral("--clear-estop-confirmed")},
                             30000);
    EXPECT_EQ(run.exitCode, 1) << run.out.toStdString();
    EXPECT_TRUE(run.out.contains(QStringLiteral("latched a fault after it connected")))
        << run.out.toStdString();
    EXPECT_EQ(count(device.received(), exo::Command::ClearEStop), 0);
    EXPECT_EQ(count(device.received(), exo::Command::PowerOn), 1);
    EXPECT_EQ(count(device.received(), exo::Command::SetTargets), 0);
    EXPECT_NE(device.status().faults & exo::kFaultEStop, 0);
}

TEST(TherapySessionCli, DemoDoesNotPowerAHandWhoseControllerRestartedBeforeTheTherapy) {
    // --hand-open-confirmed covers one power-on of the hand found at connect; after a restart
    // the fingers may have moved. The demo had powered it a second time (an outside audit).
    PtyDevice device;
    LinkFaults faults;
    faults.afterFirstPowerOn = LinkFaults::AfterFirstPowerOn::Reset;
    device.setFaults(faults);
    const auto run = runDemo(
        device,
        {QStringLiteral("--trials"), QStringLiteral("2"), QStringLiteral("--hand-open-confirmed")},
        30000);
    EXPECT_EQ(run.exitCode, 1) << run.out.toStdString();
    EXPECT_EQ(count(device.received(), exo::Command::PowerOn), 1) << run.out.toStdString();
    EXPECT_EQ(count(device.received(), exo::Command::SetTargets), 0);
    EXPECT_EQ(device.status().powerMask, 0);
}

TEST(TherapySessionCli, DemoDoesNotStartOnAHandThatAnotherProgramHolds) {
    // Another program has the hand's port: the demo says so and ends, instead of waiting to
    // take the hand over the moment that program lets go.
    PtyDevice device;
    SerialExoLink other(QString::fromStdString(device.slavePath()));
    ASSERT_TRUE(other.open());
    const auto refused = runDemo(
        device,
        {QStringLiteral("--trials"), QStringLiteral("2"), QStringLiteral("--hand-open-confirmed")},
        20000);
    EXPECT_EQ(refused.exitCode, 1) << refused.out.toStdString();
    EXPECT_TRUE(refused.out.contains(QStringLiteral("session did not start: the exoskeleton "
                                                    "cannot be connected: device busy")))
        << refused.out.toStdString();
    EXPECT_TRUE(refused.out.contains(QStringLiteral("another program may be using the hand")))
        << refused.out.toStdString();
    other.close();
    QTest::qWait(300);
    EXPECT_TRUE(device.received().empty()) << device.received().size() << " frames reached it";
}

TEST(TherapySessionCli, DemoRefusesAHandWithALatchedEStopUnlessTheOperatorConfirmed) {
    PtyDevice device;
    device.pressEStopButton();
    const auto refused = runDemo(device, {QStringLiteral("--trials"), QStringLiteral("2")});
    EXPECT_EQ(refused.exitCode, 1) << refused.out.toStdString();
    EXPECT_TRUE(refused.out.contains(QStringLiteral("e-stop"))) << refused.out.toStdString();
    EXPECT_TRUE(refused.out.contains(QStringLiteral("--clear-estop-confirmed")));
    EXPECT_EQ(count(device.received(), exo::Command::ClearEStop), 0);
    EXPECT_EQ(count(device.received(), exo::Command::PowerOn), 0);
    EXPECT_NE(device.status().faults & exo::kFaultEStop, 0);

    const auto cleared = runDemo(device, {QStringLiteral("--trials"), QStringLiteral("2"),
                                          QStringLiteral("--clear-estop-confirmed")});
    EXPECT_EQ(cleared.exitCode, 0) << cleared.out.toStdString();
    EXPECT_EQ(count(device.received(), exo::Command::ClearEStop), 1);
    EXPECT_EQ(device.status().faults & exo::kFaultEStop, 0);
}

TEST(TherapySessionCli, ALatchDuringTheSessionIsNeverClearedByTheConnectConfirmation) {
    // --clear-estop-confirmed speaks for the hand as found at connect. A latch while the session
    // runs (here the device's e-stop button) may have stopped the hand anywhere: the demo must
    // end, say so, and leave the latch for a therapist.
    PtyDevice device;
    const auto run = runDemo(device,
                             {QStringLiteral("--trials"), QStringLiteral("40"),
                              QStringLiteral("--clear-estop-confirmed")},
                             60000, 0, [&device] { device.pressEStopButton(); });
    EXPECT_EQ(run.exitCode, 1) << run.out.toStdString();
    EXPECT_TRUE(run.out.contains(QStringLiteral("latched a fault during the session")))
        << run.out.toStdString();
    EXPECT_FALSE(run.out.contains(QStringLiteral("at connect"))) << run.out.toStdString();
    EXPECT_EQ(count(device.received(), exo::Command::ClearEStop), 0);
    EXPECT_NE(device.status().faults & exo::kFaultEStop, 0);
}

TEST(TherapySessionCli, SigtermEndsTheSessionWithTheHandIdleAndTheRecordsClosed) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    PtyDevice device;
    const QString db = dir.filePath(QStringLiteral("demo.sqlite"));
    qputenv("XDG_DATA_HOME", dir.filePath(QStringLiteral("data")).toUtf8());
    const auto run = runDemo(device,
                             {QStringLiteral("--trials"), QStringLiteral("40"),
                              QStringLiteral("--db"), db, QStringLiteral("--hand-open-confirmed")},
                             60000, 2500);
    EXPECT_EQ(run.exitCode, 0) << run.out.toStdString();
    EXPECT_TRUE(run.out.contains(QStringLiteral("interrupted"))) << run.out.toStdString();
    EXPECT_EQ(device.status().mode, exo::DeviceMode::Idle);
    QTest::qWait(400);
    EXPECT_FALSE(device.status().heartbeatLive);
    const QString name = QStringLiteral("therapy_session_cli_check");
    {
        QSqlDatabase check = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        check.setDatabaseName(db);
        ASSERT_TRUE(check.open());
        QSqlQuery q(check);
        ASSERT_TRUE(q.exec(QStringLiteral("SELECT status, end_cause FROM sessions")));
        ASSERT_TRUE(q.next());
        EXPECT_EQ(q.value(0).toString(), QStringLiteral("interrupted"));
        // A signal (shutdown, a service stop) closed the program: not the therapist's choice.
        EXPECT_EQ(q.value(1).toString(), QStringLiteral("program-closed"));
    }
    QSqlDatabase::removeDatabase(name);
}

} // namespace
} // namespace neurohand::test

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
