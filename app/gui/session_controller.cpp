// SPDX-License-Identifier: GPL-3.0-or-later
#include "session_controller.h"

#include "source_registry.h"
#include "trial_records.h"

#include <neurohand/db/progress.h>
#include <neurohand/db/repositories.h>
#include <neurohand/engine/data/writer.h>
#include <neurohand/engine/devices/serial_exo_link.h>
#include <neurohand/engine/devices/simulated_exo.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/simulated_headset.h>
#include <neurohand/ui/calibration_page.h>
#include <neurohand/ui/electrode_check_page.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/session_summary_page.h>

#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QLocale>
#include <QLoggingCategory>

#include <algorithm>
#include <chrono>

Q_LOGGING_CATEGORY(lcController, "neurohand.controller")

namespace neurohand::app {

using namespace neurohand::engine;

namespace {

constexpr int kTickMs = 50;
// A therapy tick later than this means the GUI thread did not run (an overloaded station): the
// patient saw no cue in that span, so the schedule's clock is held for it.
constexpr double kStallSec = 1.0;

std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

QString cueText(Cue cue) {
    return cue == Cue::Move ? SessionController::tr("Imagine closing your hand")
                            : SessionController::tr("Rest");
}

db::SessionMode dbMode(ui::TherapyMode mode) {
    return mode == ui::TherapyMode::Passive ? db::SessionMode::Passive : db::SessionMode::Active;
}

QString modeKey(ui::TherapyMode mode) {
    switch (mode) {
    case ui::TherapyMode::Active:
        return QStringLiteral("active");
    case ui::TherapyMode::Passive:
        return QStringLiteral("passive");
    case ui::TherapyMode::AssistAsNeeded:
        return QStringLiteral("assist-as-needed");
    }
    return {};
}

QString errorText(const Error& error) {
    return QString::fromStdString(error.message());
}

} // namespace

SessionController::SessionController(Views views, db::DatabaseWorker* records,
                                     const EegSourceRegistry* sources,
                                     SessionControllerOptions options, QObject* parent)
    : QObject(parent)
    , m_views(views)
    , m_records(records)
    , m_sources(sources)
    , m_options(std::move(options)) {
    m_statusTimer.setInterval(kTickMs);
    connect(&m_statusTimer, &QTimer::timeout, this, [this] {
        if (m_exo && m_exo->lastStatus() && m_views.live != nullptr) {
            std::array<double, 5> angles{};
            for (std::size_t i = 0; i < angles.size(); ++i) {
                angles[i] = m_exo->lastStatus()->anglesDeci[i] / 10.0;
            }
            m_views.live->setFingerAngles(angles);
        }
        if (m_step == Step::Therapy && m_views.live != nullptr) {
            m_views.live->setElapsed(sessionSeconds() - m_therapyStartSec);
        }
    });
    m_calibrationTimer.setInterval(kTickMs);
    connect(&m_calibrationTimer, &QTimer::timeout, this, &SessionController::calibrationTick);
    m_therapyTimer.setInterval(kTickMs);
    connect(&m_therapyTimer, &QTimer::timeout, this, &SessionController::therapyTick);

    if (auto* page = m_views.electrodes) {
        connect(page, &ui::ElectrodeCheckPage::proceed, this,
                &SessionController::proceedFromElectrodes);
        connect(page, &ui::ElectrodeCheckPage::overridden, this,
                [this](const QString& reason, const QStringList& bad) {
                    qCWarning(lcController) << "contact check overridden by" << m_actor.name
                                            << "for" << bad << ":" << reason;
                    if (m_recorder) {
                        (void)m_recorder->logEvent(QStringLiteral("contact-override"),
                                                   QJsonObject{{QStringLiteral("reason"), reason},
                                                               {QStringLiteral("electrodes"),
                                                                QJsonArray::fromStringList(bad)}});
                    }
                    proceedFromElectrodes();
                });
        connect(page, &ui::ElectrodeCheckPage::backRequested, this,
                [this] { end(tr("cancelled at the electrode check")); });
    }
    if (auto* page = m_views.calibration) {
        connect(page, &ui::CalibrationPage::startRequested, this,
                &SessionController::startCalibration);
        connect(page, &ui::CalibrationPage::retryRequested, this,
                &SessionController::startCalibration);
        connect(page, &ui::CalibrationPage::cancelRequested, this,
                &SessionController::cancelCalibration);
        connect(page, &ui::CalibrationPage::acceptRequested, this,
                [this] { finishCalibration(true, false); });
        connect(page, &ui::CalibrationPage::rejectRequested, this,
                [this] { finishCalibration(false, false); });
        connect(page, &ui::CalibrationPage::rollbackRequested, this,
                [this] { finishCalibration(false, true); });
    }
    if (auto* page = m_views.live) {
        connect(page, &ui::LiveSessionPage::stopRequested, this, &SessionController::emergencyStop);
        connect(page, &ui::LiveSessionPage::pauseRequested, this, &SessionController::pauseTherapy);
        connect(page, &ui::LiveSessionPage::resumeRequested, this,
                &SessionController::resumeTherapy);
        connect(page, &ui::LiveSessionPage::endRequested, this,
                [this] { end(tr("ended by the therapist")); });
        page->setThresholds(DecisionPolicyConfig{}.onThreshold,
                            DecisionPolicyConfig{}.offThreshold);
    }
}

SessionController::~SessionController() {
    if (!m_ended && m_step != Step::Idle) {
        finishSession(db::SessionStatus::Interrupted, tr("the program was closed"));
    }
    stopRunner();
    if (m_fitThread) {
        m_fitThread->wait();
    }
    if (m_exo) {
        m_exo->stop(); // idle: the hand relaxes
    }
    for (auto& pending : m_pendingTrials) {
        pending.wait();
    }
}

QString SessionController::activeBundlePath() const {
    return m_activeBundle ? QString::fromStdString(m_activeBundle->folder().string()) : QString();
}

double SessionController::sessionSeconds() const {
    return m_clock.isValid() ? static_cast<double>(m_clock.nsecsElapsed()) / 1e9 : 0.0;
}

void SessionController::setStep(Step step) {
    m_step = step;
    Q_EMIT stepChanged(step);
}

Result<void> SessionController::begin(const db::Patient& patient, const db::Actor& actor,
                                      const ui::SessionSetup& setup,
                                      const std::optional<db::CalibrationRecord>& inForce) {
    if (m_step != Step::Idle) {
        return fail(ErrorCode::InvalidInput, "a session is already running");
    }
    auto base = model::ModelBundle::load(setup.bundlePath.toStdString());
    if (!base) {
        return std::unexpected(base.error());
    }
    m_patient = patient;
    m_actor = actor;
    m_setup = setup;
    m_baseBundle = std::make_unique<model::ModelBundle>(std::move(*base));
    m_ended = false;
    m_tracker = TrialTracker(m_options.scoreDelaySec);
    m_trial = -1;

    // The patient's calibration in force (newest accepted), if its bundle still loads.
    m_previousCalibration = inForce;
    std::unique_ptr<model::ModelBundle> active;
    if (inForce && !setup.calibrate) {
        auto calibrated = model::ModelBundle::load(inForce->bundlePath.toStdString());
        if (calibrated) {
            active = std::make_unique<model::ModelBundle>(std::move(*calibrated));
        } else {
            Q_EMIT message(tr("The patient's calibration cannot be used (%1); decoding with the "
                              "model bundle instead")
                               .arg(errorText(calibrated.error())));
        }
    }
    if (!active) {
        auto again = model::ModelBundle::load(setup.bundlePath.toStdString());
        if (!again) {
            return std::unexpected(again.error());
        }
        active = std::make_unique<model::ModelBundle>(std::move(*again));
    }
    m_activeBundle = std::move(active);

    // Make the source now so that an unknown kind fails before anything moves.
    auto probe = createSource(*m_sources, setup.sourceKey, m_options.simulatedPaced);
    if (!probe) {
        return std::unexpected(probe.error());
    }

    m_clock.start();
    m_startedUtc = QDateTime::currentDateTimeUtc();
    if (m_records != nullptr) {
        m_recorder = std::make_unique<db::SessionRecorder>(*m_records, actor);
        db::SessionStart start;
        start.patientId = patient.id;
        start.therapistId = actor.therapistId;
        start.mode = dbMode(setup.mode);
        start.eegDevice = setup.sourceKey;
        start.exoDevice = setup.exoPort == QLatin1String("simulated")
                              ? QStringLiteral("simulated")
                              : QStringLiteral("serial:%1").arg(setup.exoPort);
        // The bundle is identified by the hash of its model.json, which lists every part's hash.
        if (auto hash = model::sha256OfFile(m_activeBundle->folder() / model::kModelFile)) {
            start.modelBundleHash = QString::fromStdString(*hash);
        }
        start.startedAt = m_startedUtc;
        start.notes =
            QStringLiteral("mode: %1; bundle: %2").arg(modeKey(setup.mode), setup.bundlePath);
        (void)m_recorder->begin(start);
    }

    std::unique_ptr<ExoLink> link;
    if (setup.exoPort == QLatin1String("simulated") || setup.exoPort.isEmpty()) {
        link = std::make_unique<SimulatedExoLink>();
    } else {
        link = std::make_unique<SerialExoLink>(setup.exoPort, 115200);
    }
    m_exo = std::make_unique<ExoController>(std::move(link));
    connect(m_exo.get(), &ExoController::connected, this, &SessionController::onExoConnected);
    connect(m_exo.get(), &ExoController::connectionFailed, this,
            [this](const Error& e) { onExoLost(errorText(e)); });
    connect(m_exo.get(), &ExoController::disconnected, this, &SessionController::onExoLost);
    connect(m_exo.get(), &ExoController::faultsRaised, this,
            [this](std::uint16_t fresh, std::uint16_t) {
                recordExo(QStringLiteral("fault"),
                          QStringLiteral("faults 0x%1").arg(fresh, 4, 16, QLatin1Char('0')));
            });
    setStep(Step::Connecting);
    Q_EMIT message(tr("Connecting the exoskeleton…"));
    if (auto started = m_exo->start(); !started) {
        finishSession(db::SessionStatus::Interrupted, errorText(started.error()));
        return std::unexpected(started.error());
    }
    return {};
}

void SessionController::onExoConnected(const exo::DeviceInfo& info) {
    m_limits = exo::HandLimits::fromDeviceInfo(info);
    (void)m_exo->clearEmergencyStop();
    (void)m_exo->setMode(exo::DeviceMode::Active);
    if (m_views.live != nullptr) {
        double maxDeg = 0.0;
        for (const auto& finger : m_limits->fingers) {
            maxDeg = std::max(maxDeg, finger.maxDeci / 10.0);
        }
        m_views.live->hand()->setMaxAngle(maxDeg);
    }
    m_statusTimer.start();
    recordExo(QStringLiteral("connected"), QStringLiteral("firmware %1.%2.%3")
                                               .arg(info.firmwareVersion[0])
                                               .arg(info.firmwareVersion[1])
                                               .arg(info.firmwareVersion[2]));
    if (m_runner == nullptr) {
        if (auto started = startRunner(); !started) {
            finishSession(db::SessionStatus::Interrupted, errorText(started.error()));
            return;
        }
        if (m_views.electrodes != nullptr) {
            m_views.electrodes->setModelChannels(m_activeBundle->preprocess().channelLabels);
        }
        setStep(Step::ElectrodeCheck);
        Q_EMIT message(tr("Check the electrode contact"));
    }
}

Result<void> SessionController::startRunner() {
    auto source = createSource(*m_sources, m_setup.sourceKey, m_options.simulatedPaced);
    if (!source) {
        return std::unexpected(source.error());
    }
    m_source = source->get();
    const SourceInfo info = (*source)->info();
    auto decoder =
        DecoderEngine::create(m_activeBundle->preprocess(), info, makeBundleScorer(*m_activeBundle),
                              decoderConfigFor(*m_activeBundle));
    if (m_views.live != nullptr) {
        const DecisionPolicyConfig policy = decoderConfigFor(*m_activeBundle).policy;
        m_views.live->setThresholds(policy.onThreshold, policy.offThreshold);
    }
    if (!decoder) {
        m_source = nullptr;
        return std::unexpected(decoder.error());
    }
    // Each therapy cue restarts the decision policy (a "move" latched at the end of one cue
    // must not carry into the next); the handle works from this thread.
    m_cueSignal = decoder->cueSignal();
    m_engineThread.reset(new QThread);
    m_engineThread->setObjectName(QStringLiteral("engine"));
    m_runner = new SessionRunner(std::move(*source), std::move(*decoder));
    m_runner->moveToThread(m_engineThread.get());
    connect(m_engineThread.get(), &QThread::finished, m_runner, &QObject::deleteLater);
    connect(m_runner, &SessionRunner::started, this, [this](const SourceInfo& started) {
        m_sourceLabels = started.channelLabels;
        m_sourceRateHz = started.sampleRateHz;
    });
    connect(m_runner, &SessionRunner::tracesReady, this, [this](const SampleMatrix& s, double) {
        if (m_views.live != nullptr) {
            m_views.live->appendTraces(s);
        }
    });
    connect(m_runner, &SessionRunner::rawReady, this, &SessionController::onRaw);
    connect(m_runner, &SessionRunner::decisionReady, this, &SessionController::onDecision);
    connect(m_runner, &SessionRunner::sourceFailed, this, &SessionController::onSourceFailed);
    m_sourceLabels = info.channelLabels;
    m_sourceRateHz = info.sampleRateHz;
    if (m_views.live != nullptr) {
        m_views.live->setChannels(m_activeBundle->preprocess().channelLabels,
                                  m_activeBundle->preprocess().targetRateHz);
    }
    m_engineThread->start();
    QMetaObject::invokeMethod(m_runner, &SessionRunner::start, Qt::QueuedConnection);
    return {};
}

void SessionController::stopRunner() {
    if (m_runner != nullptr) {
        // GUI → engine, once, at the end of a phase: the acquisition thread must be joined
        // before the source's bundle goes away.
        QMetaObject::invokeMethod(m_runner, &SessionRunner::stop, Qt::BlockingQueuedConnection);
        m_runner = nullptr;
        m_source = nullptr;
    }
    m_engineThread.reset();
}

bool SessionController::simulatedSource() const {
    return m_setup.sourceKey.startsWith(QLatin1String("simulated"));
}

void SessionController::setSimulatedIntent(bool move) {
    // The simulated patient follows the cues (demo and training mode).
    if (simulatedSource() && m_source != nullptr) {
        static_cast<SimulatedHeadset*>(m_source)->setIntent(move);
    }
}

void SessionController::onRaw(const SampleMatrix& samples,
                              const std::vector<ContactQuality>& contact) {
    if (m_step == Step::ElectrodeCheck && m_views.electrodes != nullptr) {
        m_views.electrodes->setContactQuality(m_sourceLabels, contact);
    }
    if (m_views.live != nullptr && m_step == Step::Therapy) {
        m_views.live->setContactQuality(m_sourceLabels, contact);
    }
    if (m_step == Step::Calibration && m_calibrationSchedule && !m_fitThread) {
        if (m_calibrationSamples.size() != static_cast<std::size_t>(samples.rows())) {
            m_calibrationSamples.assign(static_cast<std::size_t>(samples.rows()), {});
        }
        for (Eigen::Index ch = 0; ch < samples.rows(); ++ch) {
            auto& row = m_calibrationSamples[static_cast<std::size_t>(ch)];
            for (Eigen::Index i = 0; i < samples.cols(); ++i) {
                row.push_back(samples(ch, i));
            }
        }
    }
}

void SessionController::onDecision(const WindowDecision& d) {
    if (m_step != Step::Therapy || m_ended) {
        return;
    }
    const double now = sessionSeconds();
    if (m_schedule && !m_schedule->paused()) {
        m_tracker.add(d, now);
    }
    if (m_views.live != nullptr) {
        m_views.live->appendProbability(now, d.decision.probability, d.decision.move);
        QStringList gates;
        for (const auto& g : d.decision.gateReasons) {
            gates << QString::fromStdString(g);
        }
        m_views.live->setStatus(
            tr("Decision: %1, p(move) %2, latency %3 ms%4")
                .arg(d.decision.move ? tr("move") : tr("rest"))
                .arg(QLocale().toString(d.decision.probability, 'f', 2))
                .arg(QLocale().toString(d.latencyMs, 'f', 1))
                .arg(gates.isEmpty() ? QString() : QStringLiteral(" [%1]").arg(gates.join(u", "))));
    }
    if (!m_exo || !m_exo->isConnected() || (m_schedule && m_schedule->paused())) {
        return;
    }
    if (m_setup.mode == ui::TherapyMode::Active && m_active) {
        if (auto command = m_active->onDecision(d.decision, steadyNowNs())) {
            sendToHand(*command, m_active->pose() == exo::HandPose::Closed
                                     ? QStringLiteral("close")
                                     : QStringLiteral("open"));
        }
    } else if (m_setup.mode == ui::TherapyMode::AssistAsNeeded && m_assist) {
        if (auto command = m_assist->onDecision(d.decision, steadyNowNs())) {
            sendToHand(*command, QStringLiteral("close"));
        }
    }
}

void SessionController::onSourceFailed(const Error& error) {
    qCWarning(lcController) << "headset failed:" << error.message().c_str();
    relaxHand();
    if (m_step == Step::Calibration && m_calibrationSchedule) {
        m_calibrationTimer.stop();
        m_calibrationSchedule.reset();
        if (m_views.calibration != nullptr) {
            m_views.calibration->showError(tr("The headset stopped: %1").arg(errorText(error)));
        }
    }
    finishSession(db::SessionStatus::Interrupted, tr("headset lost: %1").arg(errorText(error)));
}

void SessionController::onExoLost(const QString& reason) {
    qCWarning(lcController) << "exoskeleton lost:" << reason;
    if (m_step == Step::Idle || m_ended) {
        return;
    }
    // The firmware relaxes the hand by itself when the heartbeat stops.
    finishSession(db::SessionStatus::Interrupted, tr("exoskeleton lost: %1").arg(reason));
}

void SessionController::proceedFromElectrodes() {
    if (m_step != Step::ElectrodeCheck) {
        return;
    }
    if (m_setup.calibrate) {
        setStep(Step::Calibration);
        if (m_views.calibration != nullptr) {
            m_views.calibration->showReady(m_setup.calibrationTrialsPerClass);
        }
        Q_EMIT message(tr("Calibration"));
    } else {
        startTherapy();
    }
}

void SessionController::startCalibration() {
    if (m_step != Step::Calibration || m_fitThread) {
        return;
    }
    CueScheduleConfig config;
    config.restTrials = m_setup.calibrationTrialsPerClass;
    config.moveTrials = m_setup.calibrationTrialsPerClass;
    config.getReadySec = m_options.getReadySec;
    config.cueSec = m_options.calibrationCueSec;
    config.seed = m_options.seed != 0
                      ? m_options.seed
                      : static_cast<std::uint64_t>(QDateTime::currentMSecsSinceEpoch());
    auto schedule = CueSchedule::create(config);
    if (!schedule) {
        if (m_views.calibration != nullptr) {
            m_views.calibration->showError(errorText(schedule.error()));
        }
        return;
    }
    m_calibrationSchedule = std::move(*schedule);
    m_calibrationSamples.clear();
    m_calibrationEvents.clear();
    m_calibrationTrial = -1;
    m_fitted.reset();
    m_calibrationStartSec = sessionSeconds();
    m_lastCalibrationTickSec = -1.0;
    setSimulatedIntent(false);
    m_calibrationTimer.start();
    calibrationTick();
}

void SessionController::cancelCalibration() {
    m_calibrationTimer.stop();
    m_calibrationSchedule.reset();
    setSimulatedIntent(false);
    if (m_views.calibration != nullptr) {
        m_views.calibration->showReady(m_setup.calibrationTrialsPerClass);
    }
}

void SessionController::calibrationTick() {
    if (!m_calibrationSchedule) {
        return;
    }
    const double now = sessionSeconds();
    if (holdOverStall(*m_calibrationSchedule, m_calibrationStartSec, m_lastCalibrationTickSec, now,
                      "calibration") &&
        m_calibrationTrial >= 0 && !m_calibrationEvents.empty()) {
        // The cue shown when the screen froze is repeated with a new onset; its first part
        // is not used.
        m_calibrationEvents.pop_back();
        m_calibrationTrial = -1;
    }
    const CueStep step = m_calibrationSchedule->at(now - m_calibrationStartSec);
    auto* page = m_views.calibration;
    const int total = m_calibrationSchedule->trialCount();
    if (step.phase == CueStep::Phase::Cue && step.trial != m_calibrationTrial) {
        m_calibrationTrial = step.trial;
        setSimulatedIntent(step.cue == Cue::Move);
        // The event's onset is where the recording stands now: the samples are what arrived.
        const double rate = m_sourceRateHz > 0.0 ? m_sourceRateHz : 1.0;
        const double onset = m_calibrationSamples.empty()
                                 ? 0.0
                                 : static_cast<double>(m_calibrationSamples.front().size()) / rate;
        Event event;
        event.onsetSec = onset;
        event.durationSec = m_calibrationSchedule->config().cueSec;
        event.label = step.cue == Cue::Move ? "move" : "rest";
        event.code = step.cue == Cue::Move ? 1 : 0;
        m_calibrationEvents.push_back(event);
    }
    if (page != nullptr) {
        if (step.phase == CueStep::Phase::GetReady) {
            page->showCue(tr("Get ready"), false, static_cast<int>(std::ceil(step.secondsLeft)));
            page->showProgress(0, total);
        } else if (step.phase == CueStep::Phase::Cue) {
            page->showCue(cueText(step.cue), step.cue == Cue::Move,
                          static_cast<int>(std::ceil(step.secondsLeft)));
            page->showProgress(step.trial, total);
        }
    }
    if (step.phase == CueStep::Phase::Finished) {
        m_calibrationTimer.stop();
        setSimulatedIntent(false);
        if (page != nullptr) {
            page->showProgress(total, total);
        }
        fitCalibration();
    }
}

void SessionController::fitCalibration() {
    Recording recording;
    recording.path = "calibration";
    recording.format = "live";
    recording.channelLabels = m_sourceLabels;
    recording.sampleRateHz = m_sourceRateHz;
    const std::size_t n = m_calibrationSamples.empty() ? 0 : m_calibrationSamples.front().size();
    recording.samplesUv.resize(static_cast<Eigen::Index>(m_calibrationSamples.size()),
                               static_cast<Eigen::Index>(n));
    for (std::size_t ch = 0; ch < m_calibrationSamples.size(); ++ch) {
        const auto& row = m_calibrationSamples[ch];
        for (std::size_t i = 0; i < n && i < row.size(); ++i) {
            recording.samplesUv(static_cast<Eigen::Index>(ch), static_cast<Eigen::Index>(i)) =
                row[i];
        }
    }
    recording.events = m_calibrationEvents;
    m_calibrationSamples.clear();

    const QString stamp =
        QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    const QString folder = QDir(m_options.modelsDir)
                               .filePath(QStringLiteral("%1/%2").arg(m_patient.fields.code, stamp));
    QDir().mkpath(folder);
    // The raw calibration EEG is kept beside the calibrated bundle (GDF 2, with the cues).
    const QString eegFile = folder + QStringLiteral("-calibration.gdf");
    if (auto written = data::writeRecording(recording, eegFile.toStdString()); !written) {
        qCWarning(lcController) << "calibration EEG not saved:"
                                << written.error().message().c_str();
    }
    if (m_views.calibration != nullptr) {
        m_views.calibration->showFitting();
    }
    Q_EMIT message(tr("Fitting the calibration…"));
    QDir(folder).removeRecursively(); // writeBundle creates it atomically
    auto rule = data::LabelRule::parse("rest=rest,move=move");
    const model::ModelBundle* base = m_baseBundle.get();
    QPointer<SessionController> self(this);
    m_fitThread.reset(QThread::create([self, base, recording = std::move(recording), rule = *rule,
                                       out = folder.toStdString()]() {
        calibration::CalibrationOptions options;
        auto result = calibration::calibrateBundle(*base, recording, rule, options, out);
        auto shared = std::make_shared<Result<calibration::CalibrationResult>>(std::move(result));
        if (self) {
            QMetaObject::invokeMethod(
                self.data(),
                [self, shared] {
                    if (self) {
                        self->onCalibrationFitted(std::move(*shared));
                    }
                },
                Qt::QueuedConnection);
        }
    }));
    m_fitThread->start();
}

void SessionController::onCalibrationFitted(Result<calibration::CalibrationResult> result) {
    if (m_fitThread) {
        m_fitThread->wait();
        m_fitThread.reset();
    }
    if (m_ended) {
        return;
    }
    if (!result) {
        qCWarning(lcController) << "calibration failed:" << result.error().message().c_str();
        if (m_views.calibration != nullptr) {
            m_views.calibration->showError(errorText(result.error()));
        }
        return;
    }
    m_fitted = std::move(*result);
    ui::CalibrationSummary summary;
    summary.trials = m_fitted->trialsRest + m_fitted->trialsMove;
    summary.decoder = QString::fromStdString(m_fitted->chosen);
    summary.decodersCompared = static_cast<int>(m_fitted->candidates.size());
    summary.accuracy = m_fitted->calibratedAccuracy.value;
    summary.accuracyLow = m_fitted->calibratedAccuracy.low;
    summary.accuracyHigh = m_fitted->calibratedAccuracy.high;
    summary.baseAccuracy = m_fitted->baseAccuracy.value;
    summary.baseAccuracyLow = m_fitted->baseAccuracy.low;
    summary.baseAccuracyHigh = m_fitted->baseAccuracy.high;
    for (int c : m_fitted->icaComponentsRemoved) {
        summary.icaComponentsRemoved << c;
    }
    summary.previousAvailable = m_previousCalibration.has_value();
    qCInfo(lcController) << "calibration:" << summary.trials << "trials, calibrated"
                         << summary.accuracy << "base" << summary.baseAccuracy;
    if (m_views.calibration != nullptr) {
        m_views.calibration->showResult(summary);
    }
}

void SessionController::finishCalibration(bool accept, bool rollback) {
    if (m_step != Step::Calibration || !m_fitted) {
        return;
    }
    const QString bundlePath = QString::fromStdString(m_fitted->bundle.string());
    if (m_recorder) {
        db::CalibrationRecord record;
        record.trials = m_fitted->trialsRest + m_fitted->trialsMove;
        record.accuracy = m_fitted->calibratedAccuracy.value;
        record.accuracyCiLow = m_fitted->calibratedAccuracy.low;
        record.accuracyCiHigh = m_fitted->calibratedAccuracy.high;
        record.baseAccuracy = m_fitted->baseAccuracy.value;
        record.baseAccuracyCiLow = m_fitted->baseAccuracy.low;
        record.baseAccuracyCiHigh = m_fitted->baseAccuracy.high;
        record.icaComponentsRemoved = m_fitted->icaComponentsRemoved;
        record.accepted = accept;
        record.bundlePath = bundlePath;
        record.decoder = QString::fromStdString(m_fitted->chosen);
        (void)m_recorder->recordCalibration(record);
    }
    QString chosen;
    if (accept) {
        chosen = bundlePath;
    } else if (rollback && m_previousCalibration) {
        chosen = m_previousCalibration->bundlePath;
    } else {
        chosen = m_setup.bundlePath;
    }
    auto bundle = model::ModelBundle::load(chosen.toStdString());
    if (!bundle) {
        if (m_views.calibration != nullptr) {
            m_views.calibration->showError(errorText(bundle.error()));
        }
        return;
    }
    qCInfo(lcController) << "therapy decodes with" << chosen
                         << (accept ? "(calibration accepted)"
                                    : (rollback ? "(rolled back)" : "(calibration rejected)"));
    // The decoder's preprocessing (ICA) and classifier change: a new runner on the new bundle.
    stopRunner();
    m_activeBundle = std::make_unique<model::ModelBundle>(std::move(*bundle));
    m_fitted.reset();
    if (auto started = startRunner(); !started) {
        finishSession(db::SessionStatus::Interrupted, errorText(started.error()));
        return;
    }
    startTherapy();
}

void SessionController::startTherapy() {
    CueScheduleConfig config;
    const int trials = std::max(1, m_setup.trials);
    config.moveTrials = (trials + 1) / 2;
    config.restTrials = trials / 2;
    config.getReadySec = m_options.getReadySec;
    config.cueSec = m_options.cueSec;
    config.seed = m_options.seed != 0
                      ? m_options.seed + 1
                      : static_cast<std::uint64_t>(QDateTime::currentMSecsSinceEpoch());
    // Passive assist alternates: the device closes, then opens, the hand.
    config.alternate = m_setup.mode == ui::TherapyMode::Passive;
    auto schedule = CueSchedule::create(config);
    if (!schedule) {
        finishSession(db::SessionStatus::Interrupted, errorText(schedule.error()));
        return;
    }
    m_schedule = std::move(*schedule);
    if (m_limits) {
        m_active.emplace(*m_limits, m_options.active);
        m_assist.emplace(*m_limits, m_options.assist);
    }
    m_therapyStartSec = sessionSeconds();
    m_lastTherapyTickSec = -1.0;
    m_trial = -1;
    if (auto* live = m_views.live) {
        live->setMode(m_setup.mode);
        // The exoskeleton is on the treated hand; "both" is treated on the right first.
        live->setLeftHand(m_patient.fields.affectedHand == db::AffectedHand::Left);
        live->setTrialProgress(0, m_schedule->trialCount());
        live->setTrialCount(0, 0);
        live->setStopped(false);
        live->setPaused(false);
    }
    setStep(Step::Therapy);
    Q_EMIT message(tr("Therapy: %1").arg(ui::modeName(m_setup.mode)));
    m_therapyTimer.start();
    therapyTick();
}

void SessionController::therapyTick() {
    if (!m_schedule || m_ended) {
        return;
    }
    const double now = sessionSeconds();
    if (holdOverStall(*m_schedule, m_therapyStartSec, m_lastTherapyTickSec, now, "therapy")) {
        m_tracker.discard();
        m_trial = -1;
    }
    const CueStep step = m_schedule->at(now - m_therapyStartSec);
    if (m_setup.mode == ui::TherapyMode::AssistAsNeeded && m_assist && m_exo &&
        m_exo->isConnected() && !m_schedule->paused()) {
        if (auto command = m_assist->update(steadyNowNs())) {
            const bool assisted =
                m_assist->phase() == exo::AssistAsNeededMode::Phase::Closing &&
                m_assist->lastOutcome() == exo::AssistAsNeededMode::Outcome::Assisted;
            sendToHand(*command, m_assist->phase() == exo::AssistAsNeededMode::Phase::Opening
                                     ? QStringLiteral("open")
                                     : (assisted ? QStringLiteral("assisted-close")
                                                 : QStringLiteral("close")));
        }
    }
    if (step.phase == CueStep::Phase::Cue && step.trial != m_trial) {
        beginTrial(step);
    } else if (step.phase == CueStep::Phase::GetReady && m_views.live != nullptr) {
        m_views.live->setCue(
            tr("Get ready (%1 s)")
                .arg(QLocale().toString(static_cast<int>(std::ceil(step.secondsLeft)))),
            false);
    } else if (step.phase == CueStep::Phase::Finished) {
        finishTrial(now);
        relaxHand();
        finishSession(db::SessionStatus::Completed, {});
    }
}

bool SessionController::holdOverStall(CueSchedule& schedule, double startSec, double& lastTickSec,
                                      double now, const char* phase) {
    const double last = lastTickSec;
    lastTickSec = now;
    if (last < 0.0 || schedule.paused() || now - last <= kStallSec) {
        return false;
    }
    // As after a pause: the clock stops over the gap and the cue under way is repeated.
    schedule.pause(last - startSec);
    schedule.resume(now - startSec);
    qCWarning(lcController) << phase << "clock held for" << now - last
                            << "s: the screen was not updated";
    if (m_recorder) {
        (void)m_recorder->logEvent(QStringLiteral("%1-stall").arg(QLatin1String(phase)),
                                   QJsonObject{{QStringLiteral("seconds"), now - last}});
    }
    return true;
}

void SessionController::beginTrial(const CueStep& step) {
    const double now = sessionSeconds();
    finishTrial(now);
    m_trial = step.trial;
    (void)m_tracker.begin(step.cue, now);
    if (m_cueSignal) {
        m_cueSignal->notify();
    }
    const bool move = step.cue == Cue::Move;
    setSimulatedIntent(move);
    if (auto* live = m_views.live) {
        live->setCue(cueText(step.cue), move);
        live->setTrialProgress(step.trial, m_schedule->trialCount());
    }
    if (!m_limits || !m_exo || !m_exo->isConnected()) {
        return;
    }
    if (m_setup.mode == ui::TherapyMode::Passive) {
        // Passive assist: the device moves the hand with the cue, slowly.
        const double grip = move ? m_options.passiveGripPercent : 0.0;
        sendToHand(exo::makeCommand(*m_limits, grip, m_options.passiveSpeedDps),
                   move ? QStringLiteral("passive-close") : QStringLiteral("passive-open"));
    } else if (m_setup.mode == ui::TherapyMode::AssistAsNeeded && move && m_assist) {
        m_assist->cue(steadyNowNs());
    }
}

void SessionController::finishTrial(double endSec) {
    auto result = m_tracker.end(endSec);
    if (!result) {
        return;
    }
    const auto& results = m_tracker.results();
    const int correct = static_cast<int>(std::count_if(
        results.begin(), results.end(), [](const TrialResult& r) { return r.correct; }));
    if (auto* live = m_views.live) {
        live->setTrialCount(static_cast<int>(results.size()), correct);
        live->setTrialProgress(static_cast<int>(results.size()),
                               m_schedule ? m_schedule->trialCount() : 0);
        if (m_setup.mode != ui::TherapyMode::Passive) {
            const bool moveTrial = result->cue == Cue::Move;
            QString text;
            if (result->usableDecisions == 0) {
                text = tr("No decision (signal gated)");
            } else if (result->correct) {
                text = moveTrial ? tr("Well done: movement detected") : tr("Well done: relaxed");
            } else {
                text = moveTrial ? tr("No movement detected") : tr("Movement detected during rest");
            }
            live->showTrialFeedback(result->correct, text);
        }
    }
    if (m_recorder) {
        m_pendingTrials.push_back(m_recorder->recordTrial(toTrialRecord(*result, m_startedUtc)));
    }
}

void SessionController::pauseTherapy() {
    if (m_step != Step::Therapy || !m_schedule || m_schedule->paused()) {
        return;
    }
    m_schedule->pause(sessionSeconds() - m_therapyStartSec);
    m_tracker.discard(); // the interrupted trial is repeated from its start
    m_trial = -1;
    setSimulatedIntent(false);
    relaxHand();
    if (m_active && m_limits) {
        m_active.emplace(*m_limits, m_options.active);
    }
    if (m_assist && m_limits) {
        m_assist.emplace(*m_limits, m_options.assist);
    }
    if (auto* live = m_views.live) {
        live->setPaused(true);
        live->setCue(tr("Paused"), false);
    }
    recordExo(QStringLiteral("pause"), {});
}

void SessionController::resumeTherapy() {
    if (m_step != Step::Therapy || !m_schedule || !m_schedule->paused()) {
        return;
    }
    m_schedule->resume(sessionSeconds() - m_therapyStartSec);
    if (auto* live = m_views.live) {
        live->setPaused(false);
    }
    recordExo(QStringLiteral("resume"), {});
    therapyTick();
}

void SessionController::relaxHand() {
    if (m_exo && m_exo->isConnected() && m_limits) {
        sendToHand(exo::makeCommand(*m_limits, 0.0, m_limits->relaxSpeedDps),
                   QStringLiteral("open"));
    }
}

void SessionController::sendToHand(const exo::TargetsCommand& command, const QString& kind) {
    if (auto sent = m_exo->setTargets(command); !sent) {
        qCWarning(lcController) << "hand command refused:" << sent.error().message().c_str();
        return;
    }
    recordExo(kind, {});
}

void SessionController::recordExo(const QString& kind, const QString& detail) {
    if (!m_recorder) {
        return;
    }
    db::ExoEvent event;
    event.at = QDateTime::currentDateTimeUtc();
    event.kind = kind;
    event.detail = detail;
    (void)m_recorder->recordExoEvent(event);
}

void SessionController::emergencyStop() {
    if (m_exo) {
        (void)m_exo->emergencyStop();
    }
    recordExo(QStringLiteral("estop"), tr("STOP pressed"));
    qCWarning(lcController) << "STOP pressed: e-stop sent";
    if (m_views.live != nullptr) {
        m_views.live->setStopped(true);
    }
    finishSession(db::SessionStatus::Interrupted, tr("STOP pressed"));
}

void SessionController::end(const QString& reason) {
    if (m_step == Step::Idle || m_ended) {
        return;
    }
    relaxHand();
    finishSession(db::SessionStatus::Interrupted, reason.isEmpty() ? tr("ended early") : reason);
}

void SessionController::finishSession(db::SessionStatus status, const QString& reason) {
    if (m_ended) {
        return;
    }
    m_ended = true;
    m_therapyTimer.stop();
    m_calibrationTimer.stop();
    if (status == db::SessionStatus::Interrupted) {
        // Keep what was done so far; the running trial is incomplete and not stored.
        m_tracker.discard();
    }
    setSimulatedIntent(false);
    if (m_recorder) {
        (void)m_recorder->finish(status);
    }
    const auto& results = m_tracker.results();
    ui::SessionSummaryData summary;
    summary.patientCode = m_patient.fields.code;
    summary.mode = m_setup.mode;
    summary.interrupted = status == db::SessionStatus::Interrupted;
    summary.interruptReason = reason;
    summary.trials = static_cast<int>(results.size());
    summary.correct = static_cast<int>(std::count_if(
        results.begin(), results.end(), [](const TrialResult& r) { return r.correct; }));
    const auto ci = db::wilsonInterval(summary.correct, summary.trials);
    summary.successRate = ci.value;
    summary.successLow = ci.low;
    summary.successHigh = ci.high;
    summary.truePositiveRate = m_tracker.truePositiveRate();
    summary.falsePositiveRate = m_tracker.falsePositiveRate();
    summary.durationSec = sessionSeconds();
    std::vector<double> latencies;
    for (const auto& r : results) {
        if (r.usableDecisions > 0) {
            latencies.push_back(r.meanLatencyMs);
        }
    }
    if (!latencies.empty()) {
        std::nth_element(latencies.begin(), latencies.begin() + latencies.size() / 2,
                         latencies.end());
        summary.medianLatencyMs = latencies[latencies.size() / 2];
    }
    qCInfo(lcController) << "session ended"
                         << (summary.interrupted ? "(interrupted:" : "(completed") << reason << ")"
                         << summary.trials << "trials," << summary.correct << "correct";
    if (m_views.summary != nullptr) {
        m_views.summary->setSummary(summary);
    }
    // Nothing decodes or moves after the end: the headset stops, the hand goes idle (relaxed),
    // or stays e-stopped when STOP ended the session.
    stopRunner();
    m_statusTimer.stop();
    setStep(Step::Summary);
    Q_EMIT sessionEnded(summary);
}

} // namespace neurohand::app
