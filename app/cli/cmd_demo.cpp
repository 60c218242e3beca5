// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli demo: a headless therapy session run by the same TherapySession as the GUI:
// cue-driven trials, the online decoder, the chosen mode, and what happens printed as it
// happens. The hand is the simulated exoskeleton or a real one on a serial port (--exo), the
// headset the simulated EPOC+, a recording, or an Emotiv headset (--headset). With
// --calibrate N, a calibration phase comes first (N cue trials per class; ICA and decoder
// re-fitted; the therapy decodes with the calibrated bundle).
#include "app_paths.h"
#include "commands.h"
#include "source_registry.h"

#include <neurohand/db/connection.h>
#include <neurohand/db/progress.h>
#include <neurohand/db/recording_sink.h>
#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>
#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/devices/exo_link.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/session/therapy_session.h>
#include <neurohand/engine/thread_priority.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>

#include <array>
#include <atomic>
#include <csignal>
#include <memory>

namespace neurohand::cli {

namespace {

using namespace neurohand::engine;
using namespace neurohand::engine::session;

std::atomic<bool> g_interrupted{false};

/// How long a headless demo waits for the hand to answer its first HELLO (a port that is not
/// there, a hand switched off) before it ends.
constexpr qint64 kHandConnectWaitMs = 15000;

extern "C" void onSigint(int /*signal*/) {
    g_interrupted.store(true);
}

struct DemoOptions {
    double minutes = 1.0;
    int trials = 0; // 0 = as many as fit
    double restSec = 4.0;
    double moveSec = 4.0;
    std::uint64_t seed = 1;
    QString bundle;
    QString database;              ///< empty = do not record
    int calibrateTrials = 0;       ///< cue trials per class in the calibration phase; 0 = none
    QString calibrationClassifier; ///< empty = the base bundle's kind
    std::vector<std::string> calibrationDecoders{"auto"}; ///< candidates calibration compares
    bool calibrationIca = true;
    /// What the demo's operator does with the calibration: "accept" it always, accept it only
    /// when it is "better" (its nested accuracy at least the base model's on the same trials;
    /// else it is discarded), or "reject" it.
    QString calibrationChoice = QStringLiteral("accept");
    double scoreDelaySec = 1.5;
    QString exo = QStringLiteral("simulated");     ///< "simulated" or a serial port
    QString headset = QStringLiteral("simulated"); ///< a source key (source_registry.h)
    TherapyMode mode = TherapyMode::Active;
    bool clearEstopConfirmed = false; ///< the operator confirmed the hand is open: clear latches
    /// The operator confirmed the hand is open and relaxed: a real hand's unpowered servos are
    /// powered at the open angle (the simulated hand needs no confirmation).
    bool handOpenConfirmed = false;
    /// SCHED_RR priority asked for the hand's link thread (0 = normal scheduling).
    int linkPriority = kLinkRealtimePriority;
};

/// The patient the headless demo records its sessions under.
const QString kDemoPatientCode = QStringLiteral("DEMO-001");

QString estimate(const model::Estimate& e) {
    return QString::fromStdString(model::formatEstimate(e));
}

QString faultList(std::uint16_t faults) {
    QStringList names;
    const std::pair<std::uint16_t, const char*> bits[] = {{exo::kFaultEStop, "e-stop"},
                                                          {exo::kFaultWatchdog, "watchdog"},
                                                          {exo::kFaultStall, "stall"},
                                                          {exo::kFaultBrownOut, "brown-out"},
                                                          {exo::kFaultRangeLimit, "range-limit"}};
    for (const auto& [bit, name] : bits) {
        if ((faults & bit) != 0) {
            names << QLatin1String(name);
        }
    }
    return names.join(u", ");
}

/// Prints what the session does and plays the operator's part: proceeds past the electrode
/// check, starts and accepts the calibration, confirms the open hand at power-on (for a real
/// hand only with --hand-open-confirmed or --clear-estop-confirmed) and clears a latched fault
/// only with --clear-estop-confirmed. Both speak for the hand as found at connect, never for a
/// hand that stopped or lost power while the session ran.
class DemoRun : public QObject {
public:
    explicit DemoRun(DemoOptions options)
        : m_options(std::move(options))
        , m_out(stdout) {}

    ~DemoRun() override { m_thread.reset(); }

    Result<void> start() {
        std::shared_ptr<RecordingSink> sink;
        SessionPlan plan;
        if (!m_options.database.isEmpty()) {
            auto opened = openRecords(plan);
            if (!opened) {
                return opened;
            }
            m_recordSink = std::make_shared<db::DatabaseRecordingSink>(*m_db, m_actor);
            sink = m_recordSink;
        }
        plan.patientCode = kDemoPatientCode;
        plan.mode = m_options.mode;
        plan.alternateCues = true; // rest, move, rest, ...
        plan.baseBundle = m_options.bundle.toStdString();
        plan.calibrationTrialsPerClass = m_options.calibrateTrials;
        plan.getReadySec = 2.0; // the decoder's first window needs 2 s (filters + one window)
        plan.cueSec = m_options.moveSec;
        plan.restCueSec = m_options.restSec;
        plan.calibrationCueSec = m_options.moveSec;
        plan.scoreDelaySec = m_options.scoreDelaySec;
        plan.seed = m_options.seed;
        const double meanCueSec = (m_options.restSec + m_options.moveSec) / 2.0;
        plan.trials = m_options.trials > 0
                          ? m_options.trials
                          : std::max(2, static_cast<int>(m_options.minutes * 60.0 / meanCueSec));
        plan.calibration.refitIca = m_options.calibrationIca;
        plan.calibration.classifierKind = m_options.calibrationClassifier.toStdString();
        plan.calibration.decoders = m_options.calibrationDecoders;
        plan.calibration.seed = m_options.seed;
        if (auto dir = calibrationDir(); dir) {
            plan.calibrationDir = *dir;
        } else {
            return std::unexpected(dir.error());
        }
        plan.record.eegDevice = m_options.headset;
        plan.record.exoDevice = m_options.exo == QLatin1String("simulated")
                                    ? QStringLiteral("simulated")
                                    : QStringLiteral("serial:%1").arg(m_options.exo);
        plan.record.notes = QStringLiteral("headless demo, seed %1, mode %2")
                                .arg(m_options.seed)
                                .arg(QLatin1String(modeKey(m_options.mode)));

        SessionDevices devices;
        const bool simulated = m_options.headset.startsWith(QLatin1String("simulated"));
        devices.simulatedPatient = simulated;
        devices.makeSource =
            [this, simulated,
             calls = std::make_shared<int>(0)]() -> Result<std::unique_ptr<EegSource>> {
            QString key = m_options.headset;
            if (simulated) {
                // A new stretch of the same simulated patient for each phase.
                const std::uint64_t seed =
                    *calls == 0 ? m_options.seed : m_options.seed * 1000003ULL + 7ULL;
                key = QStringLiteral("simulated:%1").arg(seed);
            }
            ++*calls;
            return app::createSource(m_registry, key);
        };
        devices.makeExoLink = [port = m_options.exo] { return makeExoLink(port); };
        devices.linkRealtimePriority = m_options.linkPriority;

        m_thread = std::make_unique<TherapySessionThread>(std::move(plan), std::move(devices),
                                                          std::move(sink));
        TherapySession* s = m_thread->session();
        connect(s, &TherapySession::logLine, this, [this](const QString& text) { line(text); });
        connect(s, &TherapySession::phaseChanged, this, &DemoRun::onPhase);
        connect(s, &TherapySession::handChanged, this, &DemoRun::onHand);
        connect(s, &TherapySession::notice, this, &DemoRun::onNotice);
        connect(s, &TherapySession::decisionReady, this,
                [this](const WindowDecision& d, double) { onDecision(d); });
        connect(s, &TherapySession::calibrationFitted, this,
                [this](std::shared_ptr<const calibration::CalibrationResult> r, bool) {
                    onCalibrated(*r);
                });
        connect(s, &TherapySession::calibrationSignalChecked, this,
                [this](std::shared_ptr<const calibration::ErdReport> r) { onSignalChecked(*r); });
        connect(s, &TherapySession::calibrationFailed, this, [this](const Error& e) {
            line(QStringLiteral("calibration failed: %1").arg(QString::fromStdString(e.message())));
            endAsFault(QStringLiteral("calibration failed"));
        });
        connect(s, &TherapySession::decodingWith, this,
                [this](const QString& path, const QString& why) {
                    line(QStringLiteral("decoding with %1 (%2)").arg(path, why));
                });
        connect(s, &TherapySession::ended, this, &DemoRun::onEnded);

        m_watch.setInterval(100);
        connect(&m_watch, &QTimer::timeout, this, [this] {
            if (g_interrupted.load() && !m_interruptSeen) {
                m_interruptSeen = true;
                line(QStringLiteral("interrupted: ending the session (hand relaxed, device idle)"));
                m_thread->session()->end(QStringLiteral("interrupted by a signal"),
                                         SessionEnd::ProgramClosed);
            }
            if (!m_handSeen && !m_connectGaveUp && m_clock.elapsed() > kHandConnectWaitMs) {
                // Headless, nobody is there to plug the hand in: a missing port or a hand that
                // never answers ends the demo instead of a wait without end.
                m_connectGaveUp = true;
                m_exitCode = kExitFailure;
                line(QStringLiteral("the exoskeleton did not connect within %1 s")
                         .arg(kHandConnectWaitMs / 1000));
                m_thread->session()->end(
                    QStringLiteral("the exoskeleton did not connect within %1 s%2")
                        .arg(kHandConnectWaitMs / 1000)
                        .arg(m_lastHandNotice.isEmpty()
                                 ? QString()
                                 : QStringLiteral(" (%1)").arg(m_lastHandNotice)),
                    SessionEnd::Fault);
            }
        });
        m_watch.start();
        m_clock.start();
        if (m_options.calibrateTrials > 0) {
            line(QStringLiteral("NeuroHand demo: calibration first (%1 trials per class), then "
                                "therapy")
                     .arg(m_options.calibrateTrials));
        }
        line(QStringLiteral("NeuroHand demo: headset %1, exoskeleton %2, %3 trials, cues rest %4 "
                            "s / move %5 s (Ctrl-C ends the session)")
                 .arg(m_options.headset, m_options.exo)
                 .arg(m_options.trials > 0
                          ? m_options.trials
                          : std::max(2, static_cast<int>(m_options.minutes * 60.0 / meanCueSec)))
                 .arg(m_options.restSec)
                 .arg(m_options.moveSec));
        s->start();
        return {};
    }

private:
    void line(const QString& text) {
        m_out << QString::number(static_cast<double>(m_clock.elapsed()) / 1000.0, 'f', 2)
                     .rightJustified(8)
              << " s  " << text << '\n';
        m_out.flush();
    }

    Result<std::filesystem::path> calibrationDir() {
        if (m_db) {
            const QString dir =
                app::resolvePaths(QString(), QString()).dataDir + QStringLiteral("/calibrations");
            if (!QDir().mkpath(dir)) {
                return fail(ErrorCode::Io, "calibration: cannot create " + dir.toStdString());
            }
            return std::filesystem::path(dir.toStdString());
        }
        m_tempDir = std::make_unique<QTemporaryDir>();
        if (!m_tempDir->isValid()) {
            return fail(ErrorCode::Io, "calibration: no temporary folder");
        }
        return std::filesystem::path(m_tempDir->path().toStdString());
    }

    /// SQLite: when the file now at the records' path holds less of this session than was
    /// stored (it was replaced or moved while the session ran), what it holds, read on a
    /// connection of its own by path; nothing to say otherwise.
    std::optional<QString> heldAtPath(int stored) const {
        if (!m_recordSink || db::isPostgresUrl(m_options.database)) {
            return std::nullopt;
        }
        const auto id = m_recordSink->sessionId();
        if (!id) {
            return std::nullopt;
        }
        std::size_t held = 0;
        const QString name = QStringLiteral("neurohand-cli-demo-check");
        db::OpenOptions readOnly;
        readOnly.readOnly = true;
        if (QFileInfo::exists(m_options.database)) {
            if (auto check = db::openDatabase(m_options.database, name, readOnly)) {
                // The same session: its id and its lease holder (a replacement file may hold a
                // session of its own under the same id).
                const db::SessionRepository sessions(*check);
                const auto found = sessions.find(*id);
                if (found && *found && (*found)->start.leaseHolder == m_recordSink->leaseHolder()) {
                    const auto trials = sessions.trialsOf(*id);
                    held = trials ? trials->size() : 0;
                }
            }
            db::closeConnection(name);
        }
        if (held >= static_cast<std::size_t>(stored)) {
            return std::nullopt;
        }
        return QStringLiteral("records: the file at %1 now holds %2 of the %3 trials this session "
                              "stored: it was replaced or moved while the session ran")
            .arg(m_options.database)
            .arg(held)
            .arg(stored);
    }

    // Records the demo like the GUI does: the demo patient, one session, every trial, and what
    // the hand did. A session whose lease went stale (a crashed program) is marked interrupted
    // first; a live one is left alone.
    Result<void> openRecords(SessionPlan& plan) {
        auto worker = db::DatabaseWorker::start(m_options.database);
        if (!worker) {
            return std::unexpected(worker.error());
        }
        m_db = std::move(*worker);
        const auto actor = m_actor;
        auto interrupted = m_db->submit<int>([actor](const db::Connection& c) {
                                   return db::SessionRepository(c).markInterrupted(actor);
                               })
                               .get();
        if (!interrupted) {
            return std::unexpected(interrupted.error());
        }
        // Records that another program's session is using get nothing from this run, not even
        // the demo patient (the session's own begin would refuse it only after that).
        auto live = m_db->submit<std::optional<db::LiveSessionInfo>>([](const db::Connection& c) {
                            return db::SessionRepository(c).liveSession();
                        })
                        .get();
        if (!live) {
            return std::unexpected(live.error());
        }
        if (*live) {
            const db::LiveSessionInfo& other = **live;
            const QString why =
                QStringLiteral("another session is live on these records: session %1 on station "
                               "%2, lease renewed %3 s ago; nothing was written")
                    .arg(other.sessionId)
                    .arg(other.station)
                    .arg(static_cast<double>(
                             other.leaseRenewedAt.msecsTo(QDateTime::currentDateTimeUtc())) /
                             1000.0,
                         0, 'f', 1);
            m_out << "session did not start: " << why << '\n';
            m_out.flush();
            return fail(ErrorCode::Database, why.toStdString());
        }
        auto patient =
            m_db->submit<db::Patient>([actor](const db::Connection& c) -> Result<db::Patient> {
                    db::PatientRepository patients(c);
                    auto found = patients.findByCode(kDemoPatientCode);
                    if (!found) {
                        return std::unexpected(found.error());
                    }
                    if (*found) {
                        return **found;
                    }
                    db::PatientInput input;
                    input.code = kDemoPatientCode;
                    input.name = QStringLiteral("Demo patient (simulated)");
                    input.birthYear = 1960;
                    input.notes = QStringLiteral("Created by neurohand-cli demo");
                    auto created = patients.create(actor, input);
                    if (created) {
                        return created;
                    }
                    // Another program created it between the two statements: use that one.
                    auto raced = patients.findByCode(kDemoPatientCode);
                    if (raced && *raced) {
                        return **raced;
                    }
                    return created;
                })
                .get();
        if (!patient) {
            return std::unexpected(patient.error());
        }
        plan.record.patientId = patient->id;
        m_out << "recording to " << m_options.database << " (patient " << kDemoPatientCode << ")\n";
        return {};
    }

    void onPhase(SessionPhase phase) {
        if (phase == SessionPhase::ElectrodeCheck) {
            line(QStringLiteral("electrode check: not shown headless; continuing"));
            m_thread->session()->proceedFromElectrodes();
        } else if (phase == SessionPhase::Calibration) {
            m_thread->session()->startCalibration();
        }
    }

    /// Headless, nobody can resolve what stopped the session: it ends as a fault, exit 1.
    void endAsFault(const QString& reason) {
        m_exitCode = kExitFailure;
        m_thread->session()->end(reason, SessionEnd::Fault);
    }

    void onHand(const HandState& hand) {
        if (hand.readiness == m_readiness) {
            return;
        }
        m_readiness = hand.readiness;
        if (hand.readiness != HandReadiness::Disconnected && !m_handSeen) {
            m_handSeen = true;
            // The operator's confirmations speak for the hand as it was found at connect.
            m_latchedAtConnect = hand.readiness == HandReadiness::Latched;
        }
        if (hand.readiness == HandReadiness::Ready) {
            m_wasReady = true;
        }
        if (hand.readiness == HandReadiness::Latched && m_wasReady) {
            // Latched while the session ran (watchdog, e-stop button, stall, brown-out): the
            // hand may have stopped anywhere, so --clear-estop-confirmed, which speaks for the
            // hand as found at connect, does not cover it. Nobody here can check the hand.
            const bool frozen = (hand.faults & (exo::kFaultEStop | exo::kFaultBrownOut)) != 0;
            const bool stalled = (hand.faults & exo::kFaultStall) != 0;
            line(QStringLiteral("exoskeleton latched a fault during the session (%1); %2; the "
                                "latch stays until a therapist checks the hand")
                     .arg(faultList(hand.faults),
                          frozen ? QStringLiteral("the hand stopped where it was, unpowered")
                          : stalled
                              ? QStringLiteral("the finger that could not follow is unpowered, "
                                               "the others relaxed to open")
                              : QStringLiteral("the hand relaxed to open, still powered")));
            endAsFault(
                QStringLiteral("latched fault during the session: %1").arg(faultList(hand.faults)));
            return;
        }
        if (hand.readiness == HandReadiness::Unpowered) {
            if (m_wasReady) {
                line(QStringLiteral("the hand lost power during the session; it stays unpowered "
                                    "until a therapist checks it"));
                endAsFault(QStringLiteral("the hand lost power during the session"));
                return;
            }
            if (m_options.exo == QLatin1String("simulated")) {
                line(QStringLiteral("hand unpowered: powering the simulated hand on at the open "
                                    "angle"));
                m_thread->session()->confirmHandOpen();
            } else if (m_powerOnUsed) {
                // Powered once on the operator's word, and unpowered again before the therapy
                // (a restart, a supply that came and went): the fingers may have moved since.
                line(QStringLiteral("the hand lost power again before the therapy; it stays "
                                    "unpowered until a therapist checks it"));
                endAsFault(QStringLiteral("the hand lost power again before the therapy"));
            } else if (m_options.handOpenConfirmed || m_options.clearEstopConfirmed) {
                m_powerOnUsed = true;
                line(QStringLiteral("hand unpowered: powering on at the open angle, as the "
                                    "operator confirmed that the hand is open and relaxed"));
                m_thread->session()->confirmHandOpen();
            } else {
                // A finger moved by hand while unpowered would be driven to the open angle at
                // the servo's native speed: only somebody who sees the hand may confirm it.
                line(QStringLiteral("hand unpowered: nothing was powered; check that the hand is "
                                    "open and relaxed and run again with --hand-open-confirmed"));
                endAsFault(QStringLiteral("the hand is unpowered and nobody confirmed it open"));
            }
        } else if (hand.readiness == HandReadiness::Latched) {
            if (m_options.clearEstopConfirmed && !m_clearUsed && m_latchedAtConnect) {
                m_clearUsed = true;
                line(QStringLiteral("exoskeleton reports a latched fault (%1): clearing it, as "
                                    "--clear-estop-confirmed says the hand is open and relaxed")
                         .arg(faultList(hand.faults)));
                m_thread->session()->clearLatchedFaults(
                    QStringLiteral("neurohand-cli demo --clear-estop-confirmed"));
            } else if (!m_latchedAtConnect || m_clearUsed) {
                // Latched after it connected (its e-stop button, a fault while it was switched
                // on): --clear-estop-confirmed spoke for the hand found at connect, not for this.
                line(QStringLiteral("exoskeleton latched a fault after it connected (%1); the "
                                    "latch stays until a therapist checks the hand")
                         .arg(faultList(hand.faults)));
                endAsFault(
                    QStringLiteral("latched fault after connect: %1").arg(faultList(hand.faults)));
            } else {
                line(QStringLiteral("exoskeleton reports a latched fault (%1); check that the "
                                    "hand is open and relaxed and run again with "
                                    "--clear-estop-confirmed to clear it")
                         .arg(faultList(hand.faults)));
                endAsFault(
                    QStringLiteral("latched fault at connect: %1").arg(faultList(hand.faults)));
            }
        }
    }

    void onNotice(const SessionNotice& n) {
        if (n.kind == NoticeKind::HandLost) {
            m_lastHandNotice = n.detail;
        }
        // Headless, nobody can resolve a fault: the session ends as interrupted. A headset lost
        // before the therapy pauses nothing, but nothing can bring it back either.
        // A release the hand refused (its button still pressed), or a command it refused
        // before the therapy (a power-on with a finger away from the open angle), needs a
        // person at the hand.
        // A restart of a real hand's controller, whenever it comes: its servos are off and the
        // fingers may have moved; only a therapist may switch it on again (docs/exo-protocol.md).
        const bool realHandRestarted =
            n.kind == NoticeKind::HandRestarted && m_options.exo != QLatin1String("simulated");
        if (realHandRestarted) {
            line(QStringLiteral("the hand controller restarted (%1); it stays unpowered until "
                                "a therapist checks the hand")
                     .arg(n.detail));
        }
        if ((n.paused || realHandRestarted || n.kind == NoticeKind::HeadsetLost ||
             n.kind == NoticeKind::HandClearRefused || n.kind == NoticeKind::HandCommandRefused) &&
            m_thread && !m_thread->session()->hasEnded()) {
            if (n.kind == NoticeKind::HandCommandRefused && !n.paused) {
                line(QStringLiteral("the hand refused a command (%1); a therapist must check "
                                    "the hand")
                         .arg(n.detail));
            }
            endAsFault(n.detail);
        }
    }

    void onDecision(const WindowDecision& d) {
        if (!d.changed) {
            return;
        }
        QString gates;
        for (const auto& g : d.decision.gateReasons) {
            gates += QStringLiteral(" [%1]").arg(QString::fromStdString(g));
        }
        line(QStringLiteral("decision %1  p=%2  latency %3 ms%4")
                 .arg(d.decision.move ? QStringLiteral("MOVE") : QStringLiteral("rest"))
                 .arg(d.decision.probability, 0, 'f', 2)
                 .arg(d.latencyMs, 0, 'f', 2)
                 .arg(gates));
    }

    /// The signal check, one line per electrode and the verdict (engine::calibration::ErdVerdict).
    void onSignalChecked(const calibration::ErdReport& r) {
        static constexpr std::array<const char*, 6> kVerdicts = {
            "too few trials", "reference poor", "contact poor",
            "clear decrease", "increase only",  "no consistent change"};
        for (const auto& e : r.electrodes) {
            line(QStringLiteral("signal check %1: mu %2 % (t %3%4), beta %5 % (t %6%7)%8")
                     .arg(QString::fromStdString(e.label))
                     .arg(e.muChangePercent, 0, 'f', 1)
                     .arg(e.muT, 0, 'f', 2)
                     .arg(e.muSignificant ? QStringLiteral(", significant") : QString())
                     .arg(e.betaChangePercent, 0, 'f', 1)
                     .arg(e.betaT, 0, 'f', 2)
                     .arg(e.betaSignificant ? QStringLiteral(", significant") : QString())
                     .arg(e.contactPoor ? QStringLiteral(", contact poor") : QString()));
        }
        QStringList sensors;
        for (const auto& label : r.verdictSensors) {
            sensors << QString::fromStdString(label);
        }
        line(QStringLiteral("signal check: %1 rest + %2 move cues, critical |t| %3: %4%5")
                 .arg(r.trialsRest)
                 .arg(r.trialsMove)
                 .arg(r.tCritical, 0, 'f', 2)
                 .arg(QString::fromLatin1(kVerdicts.at(static_cast<std::size_t>(r.verdict))))
                 .arg(sensors.isEmpty()
                          ? QString()
                          : QStringLiteral(" (%1)").arg(sensors.join(QStringLiteral(", ")))));
    }

    void onCalibrated(const calibration::CalibrationResult& r) {
        QStringList removed;
        for (const int c : r.icaComponentsRemoved) {
            removed << QString::number(c);
        }
        line(QStringLiteral("calibration: %1 rest + %2 move cues, %3 + %4 windows (%5 gated), "
                            "%6 ICA components removed [%7]")
                 .arg(r.trialsRest)
                 .arg(r.trialsMove)
                 .arg(r.windowsRest)
                 .arg(r.windowsMove)
                 .arg(r.windowsGated)
                 .arg(r.icaComponentsRemoved.size())
                 .arg(removed.join(QLatin1Char(' '))));
        for (const auto& reason : r.icaComponentReasons) {
            line(QStringLiteral("  removed: %1").arg(QString::fromStdString(reason)));
        }
        line(QString::fromStdString("calibration decoder selection: " +
                                    r.toJson().at("decoder_selection").dump()));
        line(QStringLiteral("calibration accuracy (window level, grouped %1-fold over trials, 95 % "
                            "CI by trial bootstrap): calibrated %2, base model %3")
                 .arg(r.folds)
                 .arg(estimate(r.calibratedAccuracy), estimate(r.baseAccuracy)));
        line(QStringLiteral("calibration decision thresholds on %1 / off %2 (%3 objective)")
                 .arg(r.decision.onThreshold, 0, 'f', 2)
                 .arg(r.decision.offThreshold, 0, 'f', 2)
                 .arg(QString::fromStdString(r.decision.objective)));
        // The demo's operator: --calibration-choice (like the calibration page's verdict, but on
        // the point estimates, so that a choice is always made).
        const bool better = r.calibratedAccuracy.value >= r.baseAccuracy.value;
        const bool accept = m_options.calibrationChoice == QLatin1String("accept") ||
                            (m_options.calibrationChoice == QLatin1String("better") && better);
        line(QStringLiteral("calibration %1 (--calibration-choice %2: calibrated %3 %4 base %5)")
                 .arg(accept ? QStringLiteral("accepted") : QStringLiteral("discarded"),
                      m_options.calibrationChoice)
                 .arg(r.calibratedAccuracy.value, 0, 'f', 3)
                 .arg(better ? QStringLiteral(">=") : QStringLiteral("<"))
                 .arg(r.baseAccuracy.value, 0, 'f', 3));
        m_thread->session()->finishCalibration(accept ? CalibrationChoice::Accept
                                                      : CalibrationChoice::Reject);
    }

    void onEnded(const SessionOutcome& o) {
        m_watch.stop();
        if (o.cause == NoticeKind::StartFailed && o.results.empty()) {
            // Nothing ran (e.g. another program's session holds the records): no summary of a
            // session that never was.
            line(QStringLiteral("session did not start: %1").arg(o.reason));
            QCoreApplication::exit(kExitFailure);
            return;
        }
        if (o.cause == NoticeKind::StartFailed) {
            line(QStringLiteral("session did not start: %1").arg(o.reason));
            m_exitCode = kExitFailure;
        }
        const auto& results = o.results;
        const auto correct = static_cast<int>(std::count_if(
            results.begin(), results.end(), [](const TrialResult& r) { return r.correct; }));
        const auto n = static_cast<int>(results.size());
        const db::Proportion wilson = db::wilsonInterval(correct, n);
        line(
            QStringLiteral("session ended%1: %2 trials, success %3/%4 = %5 % (95 % Wilson CI "
                           "%6-%7 %), scored from %8 s after each cue; true positive rate %9, "
                           "false positive rate %10")
                .arg(o.interrupted ? QStringLiteral(" (interrupted: %1)").arg(o.reason) : QString())
                .arg(n)
                .arg(correct)
                .arg(n)
                .arg(n > 0 ? 100.0 * correct / n : 0.0, 0, 'f', 1)
                .arg(100.0 * wilson.low, 0, 'f', 1)
                .arg(100.0 * wilson.high, 0, 'f', 1)
                .arg(m_options.scoreDelaySec)
                .arg(o.truePositiveRate, 0, 'f', 2)
                .arg(o.falsePositiveRate, 0, 'f', 2));
        // What the hand did per cue class (the records' rule: db::cueResults).
        std::vector<db::TrialRecord> trials;
        for (const auto& r : results) {
            trials.push_back(db::toTrialRecord(engine::session::toTrialRecordData(r, QDateTime())));
        }
        const db::CueResults cues = db::cueResults(db::toSessionMode(m_options.mode), trials);
        const auto share = [](const db::Proportion& p) {
            return QStringLiteral("%1/%2 = %3 %")
                .arg(p.successes)
                .arg(p.n)
                .arg(100.0 * p.value, 0, 'f', 1);
        };
        line(QStringLiteral("%1: move cues %2, rest cues %3, balanced %4; hand closures by the "
                            "patient %5, by the assist or device %6")
                 .arg(cues.fromHandEvents ? QStringLiteral("hand")
                                          : QStringLiteral("decoder (passive)"),
                      share(cues.moveCues), share(cues.restCues),
                      cues.balanced.valid ? QStringLiteral("%1 % (95 % CI %2-%3 %)")
                                                .arg(100.0 * cues.balanced.value, 0, 'f', 1)
                                                .arg(100.0 * cues.balanced.low, 0, 'f', 1)
                                                .arg(100.0 * cues.balanced.high, 0, 'f', 1)
                                          : QStringLiteral("-"))
                 .arg(cues.patientClosures)
                 .arg(cues.assistedClosures));
        line(QStringLiteral("decisions %1, latency ms mean %2 P50 %3 P95 %4 max %5; ring "
                            "overruns %6; decisions too old for the hand %7")
                 .arg(o.decisions)
                 .arg(o.latency.meanMs, 0, 'f', 3)
                 .arg(o.latency.p50Ms, 0, 'f', 3)
                 .arg(o.latency.p95Ms, 0, 'f', 3)
                 .arg(o.latency.maxMs, 0, 'f', 3)
                 .arg(o.ringOverruns)
                 .arg(o.staleDecisions));
        line(QStringLiteral("newest sample → hand command written: %1 commands, ms mean %2 P50 %3 "
                            "P95 %4 max %5")
                 .arg(o.sampleToCommand.count)
                 .arg(o.sampleToCommand.meanMs, 0, 'f', 3)
                 .arg(o.sampleToCommand.p50Ms, 0, 'f', 3)
                 .arg(o.sampleToCommand.p95Ms, 0, 'f', 3)
                 .arg(o.sampleToCommand.maxMs, 0, 'f', 3));
        if (m_db) {
            line(QStringLiteral("records: %1 trials stored%2; session %3")
                     .arg(o.trialsStored)
                     .arg(o.trialsNotStored > 0 || o.failedWrites > 0
                              ? QStringLiteral(", %1 trials NOT stored, %2 writes failed")
                                    .arg(o.trialsNotStored)
                                    .arg(o.failedWrites)
                              : QString())
                     .arg((o.interrupted ? QStringLiteral("interrupted")
                                         : QStringLiteral("completed")) +
                          (o.endRecorded
                               ? QString()
                               : QStringLiteral(", but its end could not be recorded (see the "
                                                "failed writes above); a program that opens "
                                                "these records later marks it interrupted if "
                                                "its row is still in them"))));
            if (o.trialsNotStored > 0 || o.failedWrites > 0 || !o.endRecorded) {
                m_exitCode = kExitFailure;
            }
            if (const auto held = heldAtPath(o.trialsStored)) {
                line(*held);
                m_exitCode = kExitFailure;
            }
        }
        if (o.interrupted && !m_interruptSeen && m_exitCode == kExitOk) {
            m_exitCode = kExitFailure;
        }
        QCoreApplication::exit(m_exitCode);
    }

    DemoOptions m_options;
    QTextStream m_out;
    engine::EegSourceRegistry m_registry = app::makeSourceRegistry();
    db::Actor m_actor = db::Actor::system(QStringLiteral("demo"));
    std::unique_ptr<db::DatabaseWorker> m_db;
    std::shared_ptr<db::DatabaseRecordingSink> m_recordSink;
    std::unique_ptr<QTemporaryDir> m_tempDir;
    std::unique_ptr<TherapySessionThread> m_thread;
    HandReadiness m_readiness = HandReadiness::Disconnected;
    bool m_clearUsed = false;
    bool m_wasReady = false;         ///< the hand was ready once: a later latch is not "at connect"
    bool m_latchedAtConnect = false; ///< the first state the hand reported was a latch
    bool m_powerOnUsed = false;      ///< --hand-open-confirmed was used for its one power-on
    bool m_interruptSeen = false;
    bool m_handSeen = false;      ///< the hand answered once (any readiness but disconnected)
    bool m_connectGaveUp = false; ///< kHandConnectWaitMs passed without the hand
    QString m_lastHandNotice;     ///< why the hand is not connected, for the end's reason
    QElapsedTimer m_clock;
    QTimer m_watch;
    int m_exitCode = kExitOk;
};

} // namespace

int runDemo(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("A headless therapy session, run by the same session core as the GUI: "
                       "cue-driven trials decoded online, the hand driven in the chosen mode, "
                       "what happens printed as it happens. SIGINT/SIGTERM end it cleanly (hand "
                       "relaxed, device idle, session recorded)."));
    parser.addHelpOption();
    const QCommandLineOption minutesOpt(QStringLiteral("minutes"),
                                        QStringLiteral("Session length (default 1)."),
                                        QStringLiteral("M"), QStringLiteral("1"));
    const QCommandLineOption trialsOpt(QStringLiteral("trials"),
                                       QStringLiteral("Stop after N trials (default: time)."),
                                       QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption restOpt(QStringLiteral("rest"), QStringLiteral("Rest cue seconds."),
                                     QStringLiteral("SEC"), QStringLiteral("4"));
    const QCommandLineOption moveOpt(QStringLiteral("move"), QStringLiteral("Move cue seconds."),
                                     QStringLiteral("SEC"), QStringLiteral("4"));
    const QCommandLineOption seedOpt(QStringLiteral("seed"),
                                     QStringLiteral("Simulated headset seed."), QStringLiteral("S"),
                                     QStringLiteral("1"));
    const QCommandLineOption bundleOpt(QStringLiteral("bundle"),
                                       QStringLiteral("Model bundle (default: the bundled one)."),
                                       QStringLiteral("BUNDLE"));
    const QCommandLineOption dbOpt(QStringLiteral("db"),
                                   QStringLiteral("Record the session and its trials in this "
                                                  "SQLite file or PostgreSQL URL."),
                                   QStringLiteral("PATH"));
    const QCommandLineOption calibrateOpt(
        QStringLiteral("calibrate"),
        QStringLiteral("First record N cue trials per class from the simulated patient, "
                       "calibrate the bundle on them (ICA + classifier) and run the therapy "
                       "with the calibrated bundle (default 0 = off)."),
        QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption classifierOpt(
        QStringLiteral("classifier"),
        QStringLiteral("Classifier kind the calibration fits (default: the bundle's)."),
        QStringLiteral("KIND"));
    const QCommandLineOption noIcaOpt(QStringLiteral("no-ica"),
                                      QStringLiteral("Calibration keeps the bundle's ICA matrix."));
    const QCommandLineOption decodersOpt(
        QStringLiteral("calibration-decoders"),
        QStringLiteral("Decoder candidates calibration cross-validates, comma-separated: auto "
                       "(= base,base-no-ica,ts+logreg,mdm,fbcsp+lda-shrinkage,fbts+logreg), "
                       "base, base-no-ica, mdm, ts+<classifier>, csp+<classifier>, "
                       "fbcsp+<classifier>, fbts+<classifier> (default auto)."),
        QStringLiteral("LIST"), QStringLiteral("auto"));
    const QCommandLineOption choiceOpt(
        QStringLiteral("calibration-choice"),
        QStringLiteral("What the operator does with the calibration: accept (always, the "
                       "default), better (accept only when its nested accuracy is at least the "
                       "base model's on the same trials, else discard it) or reject."),
        QStringLiteral("CHOICE"), QStringLiteral("accept"));
    const QCommandLineOption scoreDelayOpt(
        QStringLiteral("score-delay"),
        QStringLiteral("Score each trial on the decisions from SEC after its cue (default "
                       "1.5)."),
        QStringLiteral("SEC"), QStringLiteral("1.5"));
    const QCommandLineOption exoOpt(
        QStringLiteral("exo"),
        QStringLiteral("The exoskeleton: simulated (default) or a serial port, e.g. "
                       "/dev/neurohand-exo (protocol: docs/exo-protocol.md)."),
        QStringLiteral("PORT"), QStringLiteral("simulated"));
    const QCommandLineOption headsetOpt(
        QStringLiteral("headset"),
        QStringLiteral("The EEG source: simulated (default), replay:FILE, epoc-hid[:SERIAL] or "
                       "cortex."),
        QStringLiteral("SOURCE"), QStringLiteral("simulated"));
    const QCommandLineOption modeOpt(
        QStringLiteral("mode"),
        QStringLiteral("Therapy mode: active (default), passive or assist-as-needed."),
        QStringLiteral("MODE"), QStringLiteral("active"));
    const QCommandLineOption clearOpt(
        QStringLiteral("clear-estop-confirmed"),
        QStringLiteral("The operator has checked that the hand is open and relaxed: a latched "
                       "e-stop or fault found at connect is cleared (written to the audit log "
                       "with --db). Without it such a hand makes the demo exit 1."));
    const QCommandLineOption handOpenOpt(
        QStringLiteral("hand-open-confirmed"),
        QStringLiteral("The operator has checked that the hand is open and relaxed: a real "
                       "exoskeleton's unpowered servos are powered at the open angle. Without it "
                       "(or --clear-estop-confirmed) an unpowered real hand makes the demo exit 1 "
                       "before anything moves; the simulated hand needs neither."));
    const QCommandLineOption priorityOpt(
        QStringLiteral("link-priority"),
        QStringLiteral("SCHED_RR priority the hand's link thread asks for, so that a loaded "
                       "station does not delay its heartbeat (default %1; 0 = normal "
                       "scheduling). Refused without the real-time limit: then the log says so.")
            .arg(kLinkRealtimePriority),
        QStringLiteral("N"), QString::number(kLinkRealtimePriority));
    parser.addOptions({minutesOpt, trialsOpt, restOpt, moveOpt, seedOpt, bundleOpt, dbOpt,
                       calibrateOpt, classifierOpt, noIcaOpt, decodersOpt, choiceOpt, scoreDelayOpt,
                       exoOpt, headsetOpt, modeOpt, clearOpt, handOpenOpt, priorityOpt});
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    DemoOptions options;
    bool ok1 = false;
    bool ok2 = false;
    bool ok3 = false;
    bool ok4 = false;
    bool ok5 = false;
    options.minutes = parser.value(minutesOpt).toDouble(&ok1);
    options.trials = parser.value(trialsOpt).toInt(&ok2);
    options.restSec = parser.value(restOpt).toDouble(&ok3);
    options.moveSec = parser.value(moveOpt).toDouble(&ok4);
    options.seed = parser.value(seedOpt).toULongLong(&ok5);
    if (!ok1 || !(options.minutes > 0.0) || options.minutes > 600.0) {
        return usageError(QStringLiteral("demo: --minutes must be in (0, 600]"));
    }
    if (!ok2 || options.trials < 0) {
        return usageError(QStringLiteral("demo: --trials must be >= 0"));
    }
    if (!ok3 || !ok4 || !(options.restSec >= 1.0) || !(options.moveSec >= 1.0)) {
        return usageError(QStringLiteral("demo: --rest and --move must be >= 1 s"));
    }
    if (!ok5) {
        return usageError(QStringLiteral("demo: --seed must be a whole number >= 0"));
    }
    options.database = parser.value(dbOpt);
    bool ok6 = false;
    bool ok7 = false;
    options.calibrateTrials = parser.value(calibrateOpt).toInt(&ok6);
    options.scoreDelaySec = parser.value(scoreDelayOpt).toDouble(&ok7);
    if (!ok6 || options.calibrateTrials < 0 || options.calibrateTrials == 1 ||
        options.calibrateTrials > 200) {
        return usageError(QStringLiteral("demo: --calibrate must be 0 (off) or 2..200"));
    }
    if (!ok7 || !(options.scoreDelaySec >= 0.0)) {
        return usageError(QStringLiteral("demo: --score-delay must be >= 0"));
    }
    options.calibrationChoice = parser.value(choiceOpt).trimmed();
    if (!QStringList{QStringLiteral("accept"), QStringLiteral("better"), QStringLiteral("reject")}
             .contains(options.calibrationChoice)) {
        return usageError(
            QStringLiteral("demo: --calibration-choice must be accept, better or reject, not %1")
                .arg(options.calibrationChoice));
    }
    options.calibrationClassifier = parser.value(classifierOpt);
    options.calibrationIca = !parser.isSet(noIcaOpt);
    options.calibrationDecoders.clear();
    for (const QString& name : parser.value(decodersOpt).split(QLatin1Char(','))) {
        options.calibrationDecoders.push_back(name.trimmed().toStdString());
    }
    if (auto resolved = calibration::resolveCandidates(options.calibrationDecoders); !resolved) {
        return usageError(QStringLiteral("demo: --calibration-decoders: %1")
                              .arg(QString::fromStdString(resolved.error().detail)));
    }
    options.exo = parser.value(exoOpt).trimmed();
    options.headset = parser.value(headsetOpt).trimmed();
    options.clearEstopConfirmed = parser.isSet(clearOpt);
    options.handOpenConfirmed = parser.isSet(handOpenOpt);
    bool ok8 = false;
    options.linkPriority = parser.value(priorityOpt).toInt(&ok8);
    if (!ok8 || options.linkPriority < 0 || options.linkPriority > kMaxRealtimePriority) {
        return usageError(QStringLiteral("demo: --link-priority must be 0 (normal) or 1..%1")
                              .arg(kMaxRealtimePriority));
    }
    if (options.exo.isEmpty()) {
        return usageError(QStringLiteral("demo: --exo must be simulated or a serial port"));
    }
    if (options.headset.isEmpty()) {
        return usageError(QStringLiteral("demo: --headset must name a source"));
    }
    const QString mode = parser.value(modeOpt);
    if (mode == QLatin1String("active")) {
        options.mode = TherapyMode::Active;
    } else if (mode == QLatin1String("passive")) {
        options.mode = TherapyMode::Passive;
    } else if (mode == QLatin1String("assist-as-needed")) {
        options.mode = TherapyMode::AssistAsNeeded;
    } else {
        return usageError(
            QStringLiteral("demo: --mode must be active, passive or assist-as-needed"));
    }
    options.bundle = parser.isSet(bundleOpt) ? parser.value(bundleOpt) : app::defaultBundlePath();
    auto bundle = model::ModelBundle::load(options.bundle.toStdString());
    if (!bundle) {
        return usageError(
            QStringLiteral("demo: %1: %2")
                .arg(options.bundle, QString::fromStdString(bundle.error().message())));
    }
    std::signal(SIGINT, onSigint);
    std::signal(SIGTERM, onSigint);
    DemoRun session(options);
    if (auto started = session.start(); !started) {
        return reportError(
            QStringLiteral("demo: %1").arg(QString::fromStdString(started.error().message())),
            kExitFailure);
    }
    const int code = QCoreApplication::exec();
    return code;
}

} // namespace neurohand::cli
