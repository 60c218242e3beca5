// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli demo: a headless therapy session with the simulated EPOC+ headset and the
// simulated exoskeleton: cue-driven trials, the online decoder, the active BCI mode, and the
// decisions printed as they happen. With --calibrate N, a calibration phase comes first: N cue
// trials per class recorded from the simulated headset, the ICA and classifier re-fitted on them
// (engine/calibration), and the therapy phase decoded with the calibrated bundle.
#include "app_paths.h"
#include "commands.h"
#include "trial_records.h"

#include <neurohand/db/progress.h>
#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>
#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/session_runner.h>
#include <neurohand/engine/devices/simulated_exo.h>
#include <neurohand/engine/exo/modes.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/simulated_headset.h>
#include <neurohand/engine/realtime/trial_tracker.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>

#include <csignal>
#include <future>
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
    QString database;              ///< empty = do not record
    int calibrateTrials = 0;       ///< cue trials per class in the calibration phase; 0 = none
    QString calibrationClassifier; ///< empty = the base bundle's kind
    std::vector<std::string> calibrationDecoders{"auto"}; ///< candidates calibration compares
    bool calibrationIca = true;
    double scoreDelaySec = 1.5; ///< second success figure: decisions from onset + this
};

/// The patient the headless demo records its sessions under.
const QString kDemoPatientCode = QStringLiteral("DEMO-001");

/// 95 % Wilson score interval of `k` successes in `n` trials, as fractions.
std::pair<double, double> wilsonInterval(int k, int n) {
    const db::Proportion p = db::wilsonInterval(k, n);
    return {p.low, p.high};
}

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
        , m_out(stdout)
        , m_delayedTracker(options.scoreDelaySec) {}

    Result<void> start() {
        if (!m_options.database.isEmpty()) {
            if (auto recording = openRecords(); !recording) {
                return recording;
            }
        }
        m_phase = m_options.calibrateTrials > 0 ? Phase::Calibration : Phase::Therapy;
        m_exo = std::make_unique<ExoController>(std::make_unique<SimulatedExoLink>());

        connect(m_exo.get(), &ExoController::connected, this, [this](const exo::DeviceInfo& info) {
            m_limits = exo::HandLimits::fromDeviceInfo(info);
            m_active.emplace(*m_limits, exo::ActiveMode::Config{});
            (void)m_exo->setMode(exo::DeviceMode::Active);
            line(QStringLiteral("exoskeleton connected (simulated), speed cap %1 °/s")
                     .arg(m_limits->speedCapDps));
            if (auto started = startRunner(m_options.seed); !started) {
                line(QStringLiteral("decoder failed: %1")
                         .arg(QString::fromStdString(started.error().message())));
                finish(kExitFailure);
            }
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
        m_watch.setInterval(100);
        connect(&m_watch, &QTimer::timeout, this, [this] {
            if (g_interrupted.load()) {
                line(QStringLiteral("interrupted"));
                finish(kExitOk);
            }
        });
        m_watch.start();
        if (m_options.calibrateTrials > 0) {
            line(QStringLiteral("NeuroHand demo: calibration first (%1 trials per class), then "
                                "therapy")
                     .arg(m_options.calibrateTrials));
        }
        line(QStringLiteral("NeuroHand demo: simulated EPOC+ and exoskeleton, %1 min, cues "
                            "rest %2 s / move %3 s (Ctrl-C ends the session)")
                 .arg(m_options.minutes)
                 .arg(m_options.restSec)
                 .arg(m_options.moveSec));
        return m_exo->start();
    }

    int exitCode() const noexcept { return m_exitCode; }

private:
    enum class Phase { Calibration, Computing, Therapy };

    double now() const { return static_cast<double>(m_clock.elapsed()) / 1000.0; }

    // A fresh simulated headset (the same simulated patient, a new stretch of signal for each
    // phase) with the online decoder of the current bundle.
    Result<void> startRunner(std::uint64_t seed) {
        SimulatedHeadsetConfig headsetConfig;
        headsetConfig.seed = seed;
        // Background EEG from measured real EEG (docs/realtime-simulator.md).
        headsetConfig.background = SimulatedBackground::Measured;
        auto headset = std::make_unique<SimulatedHeadset>(headsetConfig);
        m_headset = headset.get();
        // The calibrated bundle carries the patient's decision thresholds (the base: defaults).
        const DecoderConfig decoderConfig = decoderConfigFor(m_bundle);
        auto decoder = DecoderEngine::create(m_bundle.preprocess(), headset->info(),
                                             makeBundleScorer(m_bundle), decoderConfig);
        if (!decoder) {
            return std::unexpected(decoder.error());
        }
        // Each therapy cue restarts the decision policy (the runner owns the engine from here).
        m_cueSignal = decoder->cueSignal();
        m_runner = std::make_unique<SessionRunner>(std::move(headset), std::move(*decoder));
        connect(m_runner.get(), &SessionRunner::started, this, [this](const SourceInfo& info) {
            if (!m_clock.isValid()) {
                m_clock.start();
                m_sessionStartUtc = QDateTime::currentDateTimeUtc();
            }
            line(QStringLiteral("headset %1: %2 channels at %3 Hz; %4 with %5")
                     .arg(QString::fromStdString(info.name))
                     .arg(info.channelLabels.size())
                     .arg(info.sampleRateHz)
                     .arg(m_phase == Phase::Calibration ? QStringLiteral("recording calibration")
                                                        : QStringLiteral("decoding"))
                     .arg(QString::fromStdString(m_bundle.info().classifierKind)));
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
        if (m_phase == Phase::Calibration) {
            m_calibrationSamples.clear();
            m_calibrationSampleCount = 0;
            connect(m_runner.get(), &SessionRunner::rawReady, this,
                    [this](const SampleMatrix& samples, const std::vector<ContactQuality>&) {
                        if (m_phase == Phase::Calibration && samples.cols() > 0) {
                            m_calibrationSampleCount += samples.cols();
                            m_calibrationSamples.push_back(samples);
                        }
                    });
        }
        m_runner->start();
        return {};
    }

    // Calibration phase: the same alternating cue schedule as the therapy, the simulated patient
    // following the cues, one Event per cue block on the headset's own sample clock.
    void nextCalibrationCue() {
        const double rateHz = m_headset->info().sampleRateHz;
        const double atSec = static_cast<double>(m_headset->samplesGenerated()) / rateHz;
        if (!m_calibrationEvents.empty()) {
            auto& last = m_calibrationEvents.back();
            last.durationSec = atSec - last.onsetSec;
        }
        const int total = 2 * m_options.calibrateTrials;
        if (static_cast<int>(m_calibrationEvents.size()) >= total) {
            runCalibration();
            return;
        }
        const bool move = m_calibrationEvents.size() % 2 == 1; // rest, move, rest, ...
        m_calibrationEvents.push_back(
            Event{atSec, 0.0, move ? 1 : 0, move ? std::string("move") : std::string("rest")});
        m_headset->setIntent(move);
        line(QStringLiteral("calibration cue %1/%2: %3")
                 .arg(m_calibrationEvents.size())
                 .arg(total)
                 .arg(move ? QStringLiteral("IMAGINE CLOSING THE HAND") : QStringLiteral("rest")));
        QTimer::singleShot(static_cast<int>(1000 * (move ? m_options.moveSec : m_options.restSec)),
                           this, [this] { nextCalibrationCue(); });
    }

    // Stops the recording and calibrates on a worker thread (the event loop keeps the hand's
    // heartbeat going); the therapy phase starts when the calibrated bundle is loaded.
    void runCalibration() {
        m_phase = Phase::Computing;
        const SourceInfo info = m_runner->sourceInfo();
        m_runner->stop();
        m_runner->disconnect(this);
        m_runner.reset();
        m_headset = nullptr;
        Recording recording;
        recording.path = "simulated-epoc-seed" + std::to_string(m_options.seed);
        recording.format = "simulated EPOC+";
        recording.channelLabels = info.channelLabels;
        recording.sampleRateHz = info.sampleRateHz;
        recording.samplesUv.resize(static_cast<Eigen::Index>(info.channelLabels.size()),
                                   m_calibrationSampleCount);
        Eigen::Index at = 0;
        for (const auto& chunk : m_calibrationSamples) {
            recording.samplesUv.middleCols(at, chunk.cols()) = chunk;
            at += chunk.cols();
        }
        m_calibrationSamples.clear();
        recording.events = m_calibrationEvents;
        line(QStringLiteral("calibration recording: %1 s, %2 cue blocks; fitting ICA and %3")
                 .arg(recording.durationSec(), 0, 'f', 1)
                 .arg(recording.events.size())
                 .arg(m_options.calibrationClassifier.isEmpty()
                          ? QString::fromStdString(m_bundle.info().classifierKind)
                          : m_options.calibrationClassifier));
        if (auto path = calibratedBundlePath(); path) {
            m_calibratedPath = *path;
        } else {
            line(QString::fromStdString(path.error().message()));
            finish(kExitFailure);
            return;
        }
        calibration::CalibrationOptions options;
        options.windowSec = m_bundle.info().samples / m_bundle.preprocess().targetRateHz;
        options.refitIca = m_options.calibrationIca;
        options.classifierKind = m_options.calibrationClassifier.toStdString();
        options.decoders = m_options.calibrationDecoders;
        options.seed = m_options.seed;
        options.overwrite = true;
        // The bundle is not touched by this thread until the future is ready.
        m_calibration =
            std::async(std::launch::async, [this, options, recording = std::move(recording),
                                            out = m_calibratedPath] {
                const auto rule = data::LabelRule::parse("rest=rest,move=move");
                return calibration::calibrateBundle(m_bundle, recording, *rule, options, out);
            });
        m_calibrationPoll.setInterval(100);
        connect(&m_calibrationPoll, &QTimer::timeout, this, [this] {
            if (m_calibration.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
                m_calibrationPoll.stop();
                onCalibrated(m_calibration.get());
            }
        });
        m_calibrationPoll.start();
    }

    // With --db the bundle is kept under the data folder (the calibration record names it),
    // else in a temporary folder removed at exit.
    Result<std::filesystem::path> calibratedBundlePath() {
        const QString name =
            QStringLiteral("demo-%1-seed%2")
                .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss")))
                .arg(m_options.seed);
        if (m_recorder) {
            const QString dir =
                app::resolvePaths(QString(), QString()).dataDir + QStringLiteral("/calibrations");
            if (!QDir().mkpath(dir)) {
                return fail(ErrorCode::Io, "calibration: cannot create " + dir.toStdString());
            }
            return std::filesystem::path((dir + QLatin1Char('/') + name).toStdString());
        }
        m_tempDir = std::make_unique<QTemporaryDir>();
        if (!m_tempDir->isValid()) {
            return fail(ErrorCode::Io, "calibration: no temporary folder");
        }
        return std::filesystem::path(m_tempDir->filePath(name).toStdString());
    }

    void onCalibrated(const Result<calibration::CalibrationResult>& result) {
        if (!result) {
            line(QStringLiteral("calibration failed: %1")
                     .arg(QString::fromStdString(result.error().message())));
            finish(kExitFailure);
            return;
        }
        const auto& r = *result;
        const auto est = [](const model::Estimate& e) {
            return QString::fromStdString(model::formatEstimate(e));
        };
        line(QStringLiteral("calibration: %1 rest + %2 move trials, %3 + %4 windows (%5 gated), "
                            "%6 ICA components removed [%7]")
                 .arg(r.trialsRest)
                 .arg(r.trialsMove)
                 .arg(r.windowsRest)
                 .arg(r.windowsMove)
                 .arg(r.windowsGated)
                 .arg(r.icaComponentsRemoved.size())
                 .arg(componentList(r.icaComponentsRemoved)));
        for (const auto& reason : r.icaComponentReasons) {
            line(QStringLiteral("  removed: %1").arg(QString::fromStdString(reason)));
        }
        line(QString::fromStdString("calibration decoder selection: " +
                                    r.toJson().at("decoder_selection").dump()));
        line(QStringLiteral("calibration accuracy (window level, grouped %1-fold over trials, 95 % "
                            "CI by trial bootstrap): calibrated %2, base model %3")
                 .arg(r.folds)
                 .arg(est(r.calibratedAccuracy), est(r.baseAccuracy)));
        line(
            QStringLiteral("calibration per-trial accuracy (majority vote): calibrated %1, base %2")
                .arg(est(r.calibratedTrialAccuracy), est(r.baseTrialAccuracy)));
        line(QStringLiteral("calibration decision thresholds on %1 / off %2 (%3 objective): "
                            "out-of-fold trial balanced accuracy %4 (default 0.6 / 0.4: %5), "
                            "trial TPR %6, FPR %7; window balanced accuracy %8 (at 0.5: %9)")
                 .arg(r.decision.onThreshold, 0, 'f', 2)
                 .arg(r.decision.offThreshold, 0, 'f', 2)
                 .arg(QString::fromStdString(r.decision.objective))
                 .arg(r.decision.trialBalancedAccuracyCv, 0, 'f', 3)
                 .arg(r.decision.trialBalancedAccuracyAtDefault, 0, 'f', 3)
                 .arg(r.decision.trialTruePositiveRateCv, 0, 'f', 2)
                 .arg(r.decision.trialFalsePositiveRateCv, 0, 'f', 2)
                 .arg(r.decision.balancedAccuracyCv, 0, 'f', 3)
                 .arg(r.decision.balancedAccuracyAtHalf, 0, 'f', 3));
        m_calibrationResult = r;
        if (m_recorder) {
            db::CalibrationRecord c;
            c.createdAt = QDateTime::currentDateTimeUtc();
            c.trials = r.trialsRest + r.trialsMove;
            c.accuracy = r.calibratedAccuracy.value;
            c.accuracyCiLow = r.calibratedAccuracy.low;
            c.accuracyCiHigh = r.calibratedAccuracy.high;
            c.icaComponentsRemoved = r.icaComponentsRemoved;
            c.accepted = true; // the demo's therapist accepts every calibration
            c.bundlePath = QString::fromStdString(m_calibratedPath.string());
            c.baseAccuracy = r.baseAccuracy.value;
            c.baseAccuracyCiLow = r.baseAccuracy.low;
            c.baseAccuracyCiHigh = r.baseAccuracy.high;
            c.decoder = QString::fromStdString(r.chosen);
            auto stored = m_recorder->recordCalibration(c).get();
            line(stored ? QStringLiteral("calibration stored (record %1)").arg(stored->id)
                        : QStringLiteral("calibration NOT stored: %1")
                              .arg(QString::fromStdString(stored.error().message())));
        }
        auto loaded = model::ModelBundle::load(m_calibratedPath);
        if (!loaded) {
            line(QStringLiteral("calibrated bundle %1 does not load: %2")
                     .arg(QString::fromStdString(m_calibratedPath.string()),
                          QString::fromStdString(loaded.error().message())));
            finish(kExitFailure);
            return;
        }
        m_bundle = std::move(*loaded);
        line(QStringLiteral("therapy with the calibrated bundle %1")
                 .arg(QString::fromStdString(m_calibratedPath.string())));
        m_phase = Phase::Therapy;
        m_therapyStartSec = now();
        // A new stretch of the same simulated patient for the therapy phase.
        if (auto started = startRunner(m_options.seed * 1000003ULL + 7ULL); !started) {
            line(QStringLiteral("decoder failed: %1")
                     .arg(QString::fromStdString(started.error().message())));
            finish(kExitFailure);
        }
    }

    static QString componentList(const std::vector<int>& components) {
        QStringList parts;
        for (const int c : components) {
            parts << QString::number(c);
        }
        return parts.join(QLatin1Char(' '));
    }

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

    /// Stores a trial as scored from scoreDelaySec after its cue (as the GUI does).
    void recordTrial(const std::optional<TrialResult>& r) {
        if (!m_recorder || !r) {
            return;
        }
        // Each trial is committed on its own; the future is kept only to report a failure.
        m_pendingTrials.push_back(
            m_recorder->recordTrial(app::toTrialRecord(*r, m_sessionStartUtc)));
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
        if (m_phase == Phase::Calibration) {
            nextCalibrationCue();
            return;
        }
        if (m_phase != Phase::Therapy || m_headset == nullptr) {
            return;
        }
        const bool timeUp = now() - m_therapyStartSec >= m_options.minutes * 60.0;
        // The running trial counts: it ends at this cue.
        const bool enough = m_options.trials > 0 && static_cast<int>(m_tracker.results().size()) +
                                                            (m_tracker.running() ? 1 : 0) >=
                                                        m_options.trials;
        const Cue cue = m_nextCue;
        if (timeUp || enough) {
            if (auto done = m_tracker.end(now())) {
                report(*done);
            }
            recordTrial(m_delayedTracker.end(now()));
            finish(kExitOk);
            return;
        }
        if (auto done = m_tracker.begin(cue, now())) {
            report(*done);
        }
        recordTrial(m_delayedTracker.begin(cue, now()));
        m_cueOnsetSec = now();
        m_headset->setIntent(cue == Cue::Move); // the simulated patient follows the cue
        // A new trial: the previous trial's latched decision must not carry into this one.
        if (m_cueSignal) {
            m_cueSignal->notify();
        }
        line(QStringLiteral("cue: %1").arg(cue == Cue::Move ? QStringLiteral("IMAGINE CLOSING "
                                                                             "THE HAND")
                                                            : QStringLiteral("rest")));
        m_nextCue = cue == Cue::Move ? Cue::Rest : Cue::Move;
        QTimer::singleShot(
            static_cast<int>(1000 * (cue == Cue::Move ? m_options.moveSec : m_options.restSec)),
            this, [this] { nextCue(); });
    }

    void onDecision(const WindowDecision& d) {
        if (m_phase != Phase::Therapy) {
            return; // no hand movement and no scoring while calibrating
        }
        m_tracker.add(d, now());
        m_delayedTracker.add(d, now());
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
        if (m_runner) {
            m_runner->stop();
        }
        if (m_tracker.running()) {
            if (auto done = m_tracker.end(now())) {
                report(*done);
            }
            recordTrial(m_delayedTracker.end(now()));
        }
        closeRecords(code != kExitOk || g_interrupted.load());
        const auto& results = m_tracker.results();
        if (!m_runner) {
            QTimer::singleShot(300, this, [this] {
                m_exo->stop();
                QCoreApplication::exit(m_exitCode);
            });
            return;
        }
        const auto latency = m_runner->stats().latency.summary();
        line(QStringLiteral("session ended: %1 trials, success %2 %, true positive rate %3, "
                            "false positive rate %4")
                 .arg(results.size())
                 .arg(100.0 * m_tracker.successRate(), 0, 'f', 1)
                 .arg(m_tracker.truePositiveRate(), 0, 'f', 2)
                 .arg(m_tracker.falsePositiveRate(), 0, 'f', 2));
        const auto correct = static_cast<int>(std::count_if(
            results.begin(), results.end(), [](const TrialResult& r) { return r.correct; }));
        const auto wilson = wilsonInterval(correct, static_cast<int>(results.size()));
        line(QStringLiteral("success %1/%2 trials = %3 % (95 % Wilson CI %4-%5 %)")
                 .arg(correct)
                 .arg(results.size())
                 .arg(100.0 * m_tracker.successRate(), 0, 'f', 1)
                 .arg(100.0 * wilson.first, 0, 'f', 1)
                 .arg(100.0 * wilson.second, 0, 'f', 1));
        const auto& delayed = m_delayedTracker.results();
        const auto correctDelayed = static_cast<int>(std::count_if(
            delayed.begin(), delayed.end(), [](const TrialResult& r) { return r.correct; }));
        const auto wilsonDelayed = wilsonInterval(correctDelayed, static_cast<int>(delayed.size()));
        line(QStringLiteral("scored from %1 s after each cue (the 1 s window no longer holds the "
                            "previous cue): success %2/%3 = %4 % (95 % Wilson CI %5-%6 %), true "
                            "positive rate %7, false positive rate %8")
                 .arg(m_options.scoreDelaySec)
                 .arg(correctDelayed)
                 .arg(delayed.size())
                 .arg(100.0 * m_delayedTracker.successRate(), 0, 'f', 1)
                 .arg(100.0 * wilsonDelayed.first, 0, 'f', 1)
                 .arg(100.0 * wilsonDelayed.second, 0, 'f', 1)
                 .arg(m_delayedTracker.truePositiveRate(), 0, 'f', 2)
                 .arg(m_delayedTracker.falsePositiveRate(), 0, 'f', 2));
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
    std::optional<CueSignal> m_cueSignal; ///< restarts the runner's decision policy at a cue
    std::unique_ptr<ExoController> m_exo;
    std::optional<exo::HandLimits> m_limits;
    std::optional<exo::ActiveMode> m_active;
    TrialTracker m_tracker;
    TrialTracker m_delayedTracker; ///< the same trials, decisions from onset + scoreDelaySec
    double m_cueOnsetSec = 0.0;
    double m_therapyStartSec = 0.0;
    Phase m_phase = Phase::Therapy;
    std::vector<SampleMatrix> m_calibrationSamples;
    Eigen::Index m_calibrationSampleCount = 0;
    std::vector<Event> m_calibrationEvents;
    std::future<Result<calibration::CalibrationResult>> m_calibration;
    QTimer m_calibrationPoll;
    std::filesystem::path m_calibratedPath;
    std::unique_ptr<QTemporaryDir> m_tempDir;
    std::optional<calibration::CalibrationResult> m_calibrationResult;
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
                       "(= base,ts+logreg,mdm), base, mdm, ts+<classifier>, csp+<classifier> "
                       "(default auto)."),
        QStringLiteral("LIST"), QStringLiteral("auto"));
    const QCommandLineOption scoreDelayOpt(
        QStringLiteral("score-delay"),
        QStringLiteral("Also score each trial on the decisions from SEC after its cue (default "
                       "1.5)."),
        QStringLiteral("SEC"), QStringLiteral("1.5"));
    parser.addOptions({minutesOpt, trialsOpt, restOpt, moveOpt, seedOpt, bundleOpt, dbOpt,
                       calibrateOpt, classifierOpt, noIcaOpt, decodersOpt, scoreDelayOpt});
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
