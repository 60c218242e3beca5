// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli demo: a headless therapy session with the simulated EPOC+ headset and the
// simulated exoskeleton: cue-driven trials, the online decoder, the active BCI mode, and the
// decisions printed as they happen.
#include "app_paths.h"
#include "commands.h"

#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>
#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/session_runner.h>
#include <neurohand/engine/devices/simulated_exo.h>
#include <neurohand/engine/exo/modes.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/simulated_headset.h>
#include <neurohand/engine/realtime/trial_tracker.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QTextStream>
#include <QTimer>

#include <csignal>
#include <memory>

namespace neurohand::cli {

namespace {

using namespace neurohand::engine;

std::atomic<bool> g_interrupted{false};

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
    QString database; ///< empty = do not record
};

/// The patient the headless demo records its sessions under.
const QString kDemoPatientCode = QStringLiteral("DEMO-001");

std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

class DemoSession : public QObject {
public:
    DemoSession(const DemoOptions& options, model::ModelBundle bundle)
        : m_options(options)
        , m_bundle(std::move(bundle))
        , m_out(stdout) {}

    Result<void> start() {
        if (!m_options.database.isEmpty()) {
            if (auto recording = openRecords(); !recording) {
                return recording;
            }
        }
        SimulatedHeadsetConfig headsetConfig;
        headsetConfig.seed = m_options.seed;
        auto headset = std::make_unique<SimulatedHeadset>(headsetConfig);
        m_headset = headset.get();
        auto decoder = DecoderEngine::create(m_bundle.preprocess(), headset->info(),
                                             makeBundleScorer(m_bundle), DecoderConfig{});
        if (!decoder) {
            return std::unexpected(decoder.error());
        }
        m_runner = std::make_unique<SessionRunner>(std::move(headset), std::move(*decoder));
        m_exo = std::make_unique<ExoController>(std::make_unique<SimulatedExoLink>());

        connect(m_exo.get(), &ExoController::connected, this, [this](const exo::DeviceInfo& info) {
            m_limits = exo::HandLimits::fromDeviceInfo(info);
            m_active.emplace(*m_limits, exo::ActiveMode::Config{});
            (void)m_exo->setMode(exo::DeviceMode::Active);
            line(QStringLiteral("exoskeleton connected (simulated), speed cap %1 °/s")
                     .arg(m_limits->speedCapDps));
            m_runner->start();
        });
        connect(m_exo.get(), &ExoController::connectionFailed, this, [this](const Error& e) {
            line(QStringLiteral("exoskeleton failed: %1").arg(QString::fromStdString(e.message())));
            finish(kExitFailure);
        });
        // Newest EEG sample → hand command on the wire, for every command a decision caused.
        connect(m_exo.get(), &ExoController::commandWritten, this,
                [this](exo::Command command, std::int64_t writtenNs) {
                    if (command == exo::Command::SetTargets && m_pendingCommandSampleNs != 0) {
                        m_sampleToCommand.add(
                            static_cast<double>(writtenNs - m_pendingCommandSampleNs) / 1e6);
                        m_pendingCommandSampleNs = 0;
                    }
                });
        connect(m_exo.get(), &ExoController::faultsRaised, this,
                [this](std::uint16_t newFaults, std::uint16_t) {
                    line(QStringLiteral("exoskeleton fault 0x%1")
                             .arg(newFaults, 4, 16, QLatin1Char('0')));
                });
        connect(m_runner.get(), &SessionRunner::started, this, [this](const SourceInfo& info) {
            line(QStringLiteral("headset %1: %2 channels at %3 Hz; decoding with %4")
                     .arg(QString::fromStdString(info.name))
                     .arg(info.channelLabels.size())
                     .arg(info.sampleRateHz)
                     .arg(QString::fromStdString(m_bundle.info().classifierKind)));
            m_clock.start();
            m_sessionStartUtc = QDateTime::currentDateTimeUtc();
            // The decoder's first window needs 2 s (filter warm-up + one window).
            QTimer::singleShot(2000, this, [this] { nextCue(); });
        });
        connect(m_runner.get(), &SessionRunner::decisionReady, this,
                [this](const WindowDecision& d) { onDecision(d); });
        connect(m_runner.get(), &SessionRunner::sourceFailed, this, [this](const Error& e) {
            line(QStringLiteral("headset failed: %1; hand relaxed")
                     .arg(QString::fromStdString(e.message())));
            finish(kExitFailure);
        });
        m_watch.setInterval(100);
        connect(&m_watch, &QTimer::timeout, this, [this] {
            if (g_interrupted.load()) {
                line(QStringLiteral("interrupted"));
                finish(kExitOk);
            }
        });
        m_watch.start();
        line(QStringLiteral("NeuroHand demo: simulated EPOC+ and exoskeleton, %1 min, cues "
                            "rest %2 s / move %3 s (Ctrl-C ends the session)")
                 .arg(m_options.minutes)
                 .arg(m_options.restSec)
                 .arg(m_options.moveSec));
        return m_exo->start();
    }

    int exitCode() const noexcept { return m_exitCode; }

private:
    double now() const { return static_cast<double>(m_clock.elapsed()) / 1000.0; }

    // Records the demo like the GUI does: the demo patient, one session, every trial, and what
    // the exoskeleton did. A session left running by a crash is marked interrupted first.
    Result<void> openRecords() {
        auto worker = db::DatabaseWorker::start(m_options.database);
        if (!worker) {
            return std::unexpected(worker.error());
        }
        m_db = std::move(*worker);
        const auto actor = db::Actor::system(QStringLiteral("demo"));
        auto interrupted = m_db->submit<int>([actor](const db::Connection& c) {
                                   return db::SessionRepository(c).markInterrupted(actor);
                               })
                               .get();
        if (!interrupted) {
            return std::unexpected(interrupted.error());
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
                    return patients.create(actor, input);
                })
                .get();
        if (!patient) {
            return std::unexpected(patient.error());
        }
        m_recorder.emplace(*m_db, actor);
        db::SessionStart start;
        start.patientId = patient->id;
        start.mode = db::SessionMode::Active;
        start.eegDevice = QStringLiteral("simulated");
        start.exoDevice = QStringLiteral("simulated");
        auto hash = model::sha256OfFile(m_bundle.folder() / model::kModelFile);
        start.modelBundleHash = hash ? QString::fromStdString(*hash) : QString();
        start.startedAt = QDateTime::currentDateTimeUtc();
        start.notes = QStringLiteral("headless demo, seed %1").arg(m_options.seed);
        auto session = m_recorder->begin(start).get();
        if (!session) {
            return std::unexpected(session.error());
        }
        m_out << "recording to " << m_options.database << " (patient " << kDemoPatientCode
              << ", session " << session->id << ")\n";
        return {};
    }

    void recordTrial(const TrialResult& r) {
        if (!m_recorder) {
            return;
        }
        db::TrialRecord t;
        t.index = r.index - 1;
        t.cue = r.cue == Cue::Move ? db::Intent::Move : db::Intent::Rest;
        t.onsetAt = m_sessionStartUtc.addMSecs(static_cast<qint64>(r.onsetSec * 1000.0));
        t.onsetSec = r.onsetSec;
        t.decoded = r.usableDecisions == 0 ? db::Intent::None
                                           : (r.decodedMove ? db::Intent::Move : db::Intent::Rest);
        t.probabilityMean = r.meanProbability;
        t.probabilityMin = r.minProbability;
        t.probabilityMax = r.maxProbability;
        t.windows = static_cast<int>(r.decisions);
        t.latencyMs = r.firstMoveDelaySec ? *r.firstMoveDelaySec * 1000.0 : 0.0;
        if (r.usableDecisions > 0) {
            t.correct = r.correct;
        }
        for (const auto& [reason, count] : r.gateReasons) {
            t.gateReasons << QString::fromStdString(reason);
        }
        // Each trial is committed on its own; the future is kept only to report a failure.
        m_pendingTrials.push_back(m_recorder->recordTrial(t));
    }

    void recordExo(const QString& kind, const QString& detail) {
        if (!m_recorder) {
            return;
        }
        db::ExoEvent e;
        e.at = QDateTime::currentDateTimeUtc();
        e.kind = kind;
        e.detail = detail;
        m_pendingExo.push_back(m_recorder->recordExoEvent(e));
    }

    void closeRecords(bool interrupted) {
        if (!m_recorder) {
            return;
        }
        std::size_t failed = 0;
        for (auto& f : m_pendingTrials) {
            failed += f.get().has_value() ? 0 : 1;
        }
        for (auto& f : m_pendingExo) {
            failed += f.get().has_value() ? 0 : 1;
        }
        auto finished = m_recorder
                            ->finish(interrupted ? db::SessionStatus::Interrupted
                                                 : db::SessionStatus::Completed)
                            .get();
        line(QStringLiteral("records: %1 trials stored%2; session %3")
                 .arg(m_pendingTrials.size() - failed)
                 .arg(failed > 0 ? QStringLiteral(", %1 writes FAILED").arg(failed) : QString())
                 .arg(finished ? (interrupted ? QStringLiteral("marked interrupted")
                                              : QStringLiteral("completed"))
                               : QString::fromStdString(finished.error().message())));
    }

    void line(const QString& text) {
        if (m_clock.isValid()) {
            m_out << QString::number(now(), 'f', 2).rightJustified(8) << " s  ";
        } else {
            m_out << "           ";
        }
        m_out << text << '\n';
        m_out.flush();
    }

    void nextCue() {
        if (m_finished) {
            return;
        }
        const bool timeUp = now() >= m_options.minutes * 60.0;
        const bool enough = m_options.trials > 0 &&
                            static_cast<int>(m_tracker.results().size()) >= m_options.trials;
        const Cue cue = m_nextCue;
        if (timeUp || enough) {
            if (auto done = m_tracker.end(now())) {
                report(*done);
            }
            finish(kExitOk);
            return;
        }
        if (auto done = m_tracker.begin(cue, now())) {
            report(*done);
        }
        m_headset->setIntent(cue == Cue::Move); // the simulated patient follows the cue
        line(QStringLiteral("cue: %1").arg(cue == Cue::Move ? QStringLiteral("IMAGINE CLOSING "
                                                                             "THE HAND")
                                                            : QStringLiteral("rest")));
        m_nextCue = cue == Cue::Move ? Cue::Rest : Cue::Move;
        QTimer::singleShot(
            static_cast<int>(1000 * (cue == Cue::Move ? m_options.moveSec : m_options.restSec)),
            this, [this] { nextCue(); });
    }

    void onDecision(const WindowDecision& d) {
        m_tracker.add(d, now());
        if (d.changed || !d.decision.usable()) {
            if (d.changed) {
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
        }
        if (m_active && m_exo->isConnected()) {
            if (auto command = m_active->onDecision(d.decision, steadyNowNs())) {
                // Set before the call: the controller may write the frame inside it.
                m_pendingCommandSampleNs = d.decision.newestSampleNs;
                if (auto sent = m_exo->setTargets(*command); sent) {
                    const bool closing = m_active->pose() == exo::HandPose::Closed;
                    line(closing ? QStringLiteral("hand closing") : QStringLiteral("hand opening"));
                    recordExo(
                        closing ? QStringLiteral("close") : QStringLiteral("open"),
                        QStringLiteral("active mode, p=%1").arg(d.decision.probability, 0, 'f', 2));
                } else {
                    m_pendingCommandSampleNs = 0;
                    line(QStringLiteral("hand command refused: %1")
                             .arg(QString::fromStdString(sent.error().message())));
                }
            }
        }
    }

    void report(const TrialResult& r) {
        recordTrial(r);
        QString delay;
        if (r.firstMoveDelaySec) {
            delay = QStringLiteral(", first movement decision +%1 s")
                        .arg(*r.firstMoveDelaySec, 0, 'f', 2);
        }
        line(QStringLiteral("trial %1 (%2): decoded %3 %4, mean p=%5%6")
                 .arg(r.index)
                 .arg(QLatin1String(toString(r.cue)))
                 .arg(r.decodedMove ? QStringLiteral("move") : QStringLiteral("rest"))
                 .arg(r.correct ? QStringLiteral("correct") : QStringLiteral("wrong"))
                 .arg(r.meanProbability, 0, 'f', 2)
                 .arg(delay));
    }

    void finish(int code) {
        if (m_finished) {
            return;
        }
        m_finished = true;
        m_exitCode = code;
        m_watch.stop();
        if (m_exo->isConnected() && m_limits) {
            (void)m_exo->setMode(exo::DeviceMode::Idle);
            (void)m_exo->setTargets(exo::makeCommand(*m_limits, 0.0, m_limits->relaxSpeedDps));
        }
        m_runner->stop();
        if (m_tracker.running()) {
            if (auto done = m_tracker.end(now())) {
                report(*done);
            }
        }
        closeRecords(code != kExitOk || g_interrupted.load());
        const auto& results = m_tracker.results();
        const auto latency = m_runner->stats().latency.summary();
        line(QStringLiteral("session ended: %1 trials, success %2 %, true positive rate %3, "
                            "false positive rate %4")
                 .arg(results.size())
                 .arg(100.0 * m_tracker.successRate(), 0, 'f', 1)
                 .arg(m_tracker.truePositiveRate(), 0, 'f', 2)
                 .arg(m_tracker.falsePositiveRate(), 0, 'f', 2));
        line(QStringLiteral("decisions %1, latency ms mean %2 P50 %3 P95 %4 max %5; ring "
                            "overruns %6")
                 .arg(m_runner->stats().windows)
                 .arg(latency.meanMs, 0, 'f', 3)
                 .arg(latency.p50Ms, 0, 'f', 3)
                 .arg(latency.p95Ms, 0, 'f', 3)
                 .arg(latency.maxMs, 0, 'f', 3)
                 .arg(m_runner->overruns()));
        const auto toCommand = m_sampleToCommand.summary();
        line(QStringLiteral("newest sample → hand command written: %1 commands, ms mean %2 P50 %3 "
                            "P95 %4 max %5")
                 .arg(toCommand.count)
                 .arg(toCommand.meanMs, 0, 'f', 3)
                 .arg(toCommand.p50Ms, 0, 'f', 3)
                 .arg(toCommand.p95Ms, 0, 'f', 3)
                 .arg(toCommand.maxMs, 0, 'f', 3));
        // Give the relax command time to reach the simulated firmware before the link closes.
        QTimer::singleShot(300, this, [this] {
            m_exo->stop();
            QCoreApplication::exit(m_exitCode);
        });
    }

    DemoOptions m_options;
    model::ModelBundle m_bundle;
    std::unique_ptr<db::DatabaseWorker> m_db;
    std::optional<db::SessionRecorder> m_recorder;
    std::vector<std::future<Result<db::TrialRecord>>> m_pendingTrials;
    std::vector<std::future<Result<db::ExoEvent>>> m_pendingExo;
    QDateTime m_sessionStartUtc = QDateTime::currentDateTimeUtc();
    QTextStream m_out;
    SimulatedHeadset* m_headset = nullptr;
    std::unique_ptr<SessionRunner> m_runner;
    std::unique_ptr<ExoController> m_exo;
    std::optional<exo::HandLimits> m_limits;
    std::optional<exo::ActiveMode> m_active;
    TrialTracker m_tracker;
    LatencyStats m_sampleToCommand;
    std::int64_t m_pendingCommandSampleNs = 0;
    Cue m_nextCue = Cue::Rest;
    QElapsedTimer m_clock;
    QTimer m_watch;
    bool m_finished = false;
    int m_exitCode = kExitOk;
};

} // namespace

int runDemo(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("A headless therapy session with the simulated EPOC+ headset and the "
                       "simulated exoskeleton: cue-driven trials decoded online in the active "
                       "BCI mode, decisions printed as they happen."));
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
    parser.addOptions({minutesOpt, trialsOpt, restOpt, moveOpt, seedOpt, bundleOpt, dbOpt});
    if (!parser.parse(arguments)) {
        return usageError(parser.errorText());
    }
    if (parser.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << parser.helpText();
        return kExitOk;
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
    options.bundle = parser.isSet(bundleOpt) ? parser.value(bundleOpt) : app::defaultBundlePath();
    auto bundle = model::ModelBundle::load(options.bundle.toStdString());
    if (!bundle) {
        return usageError(
            QStringLiteral("demo: %1: %2")
                .arg(options.bundle, QString::fromStdString(bundle.error().message())));
    }
    std::signal(SIGINT, onSigint);
    std::signal(SIGTERM, onSigint);
    DemoSession session(options, std::move(*bundle));
    if (auto started = session.start(); !started) {
        return reportError(
            QStringLiteral("demo: %1").arg(QString::fromStdString(started.error().message())),
            kExitFailure);
    }
    const int code = QCoreApplication::exec();
    return code;
}

} // namespace neurohand::cli
