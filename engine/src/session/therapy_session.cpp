// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/data/writer.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/simulated_headset.h>
#include <neurohand/engine/session/therapy_session.h>
#include <neurohand/engine/thread_priority.h>

#include <QDir>
#include <QJsonArray>
#include <QLoggingCategory>
#include <QPointer>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

Q_LOGGING_CATEGORY(lcTherapy, "neurohand.engine.therapy")

namespace neurohand::engine::session {

namespace {

constexpr int kTickMs = 50;
/// A gap between two ticks longer than this means the session thread did not run: no cue was
/// shown in that span, so the schedule's clock is held over it.
constexpr double kStallSec = 1.0;
/// After a stall of the session's thread: how long (beyond the stall) EEG that comes in faster
/// than real time is the stall's backlog, and how much faster a tick's EEG must be to count.
constexpr double kCatchUpSec = 3.0;
constexpr double kCatchUpBlockSec = 0.5;
/// Pending writes are waited for this long at the end of a session.
constexpr auto kFinalWriteWait = std::chrono::seconds(10);

std::int64_t steadyNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

QString hex16(std::uint16_t value) {
    return QStringLiteral("0x%1").arg(value, 4, 16, QLatin1Char('0'));
}

QString faultNames(std::uint16_t faults) {
    QStringList names;
    if ((faults & exo::kFaultEStop) != 0) {
        names << QStringLiteral("e-stop");
    }
    if ((faults & exo::kFaultWatchdog) != 0) {
        names << QStringLiteral("watchdog");
    }
    if ((faults & exo::kFaultStall) != 0) {
        names << QStringLiteral("stall");
    }
    if ((faults & exo::kFaultBrownOut) != 0) {
        names << QStringLiteral("brown-out");
    }
    if ((faults & exo::kFaultRangeLimit) != 0) {
        names << QStringLiteral("range-limit");
    }
    return names.isEmpty() ? QStringLiteral("none") : names.join(u", ");
}

/// What paused the session, as its "pause" hand event records it.
const char* pauseCauseKey(NoticeKind kind) {
    switch (kind) {
    case NoticeKind::HandLatchedAtConnect:
    case NoticeKind::HandFault:
        return "hand-fault";
    case NoticeKind::HandRestarted:
        return "hand-restart";
    case NoticeKind::HandCommandRefused:
        return "hand-refused";
    case NoticeKind::HandLost:
    case NoticeKind::HandReconnected:
        return "hand-lost";
    case NoticeKind::HandCleared:
    case NoticeKind::HandClearRefused:
        return "hand-release";
    case NoticeKind::HeadsetLost:
        return "headset-lost";
    case NoticeKind::RecordsFailed:
    case NoticeKind::LeaseLost:
        return "records";
    case NoticeKind::StaleDecisions:
        return "stale-decisions";
    case NoticeKind::DisplayStall:
        return "display-stall";
    case NoticeKind::PauseTimeout:
    case NoticeKind::StartFailed:
    case NoticeKind::CalibrationPassedOver:
    case NoticeKind::NoCalibrationUsable:
        break;
    }
    return "fault";
}

const char* readinessName(HandReadiness readiness) {
    switch (readiness) {
    case HandReadiness::Disconnected:
        return "disconnected";
    case HandReadiness::Latched:
        return "latched fault";
    case HandReadiness::Unpowered:
        return "unpowered";
    case HandReadiness::PoweringOn:
        return "powering on";
    case HandReadiness::Ready:
        return "ready";
    }
    return "unknown";
}

constexpr std::uint8_t kAllPowered = (1U << exo::kFingerCount) - 1U;

bool sameTargets(const exo::TargetsCommand& a, const exo::TargetsCommand& b) {
    return a.targetsDeci == b.targetsDeci && a.speedDps == b.speedDps;
}

/// Holds `schedule` over [fromSec, toSec]: as after a pause, the cue under way is repeated.
void holdSchedule(CueSchedule& schedule, double fromSec, double toSec) {
    schedule.pause(fromSec);
    schedule.resume(toSec);
}

} // namespace

TrialRecordData toTrialRecordData(const TrialResult& r, const QDateTime& startedUtc) {
    TrialRecordData t;
    t.index = r.index - 1;
    t.moveCue = r.cue == Cue::Move;
    t.onsetAt = startedUtc.addMSecs(static_cast<qint64>(r.onsetSec * 1000.0));
    t.onsetSec = r.onsetSec;
    if (r.usableDecisions > 0) {
        t.decodedMove = r.decodedMove;
        t.correct = r.correct;
    }
    t.probabilityMean = r.meanProbability;
    t.probabilityMin = r.minProbability;
    t.probabilityMax = r.maxProbability;
    t.windows = static_cast<int>(r.decisions);
    t.latencyMs = r.firstMoveDelaySec ? *r.firstMoveDelaySec * 1000.0 : 0.0;
    for (const auto& [reason, count] : r.gateReasons) {
        t.gateReasons << QString::fromStdString(reason);
    }
    t.handClosedBy = r.closedBy;
    return t;
}

const char* modeKey(TherapyMode mode) noexcept {
    switch (mode) {
    case TherapyMode::Active:
        return "active";
    case TherapyMode::Passive:
        return "passive";
    case TherapyMode::AssistAsNeeded:
        return "assist-as-needed";
    }
    return "active";
}

void registerSessionMetaTypes() {
    qRegisterMetaType<SessionPhase>();
    qRegisterMetaType<HandState>();
    qRegisterMetaType<SessionNotice>();
    qRegisterMetaType<CueView>();
    qRegisterMetaType<SessionOutcome>();
    qRegisterMetaType<TrialResult>();
    qRegisterMetaType<std::shared_ptr<const calibration::CalibrationResult>>();
    qRegisterMetaType<std::shared_ptr<const calibration::ErdReport>>();
    qRegisterMetaType<WindowDecision>();
    qRegisterMetaType<SampleMatrix>();
    qRegisterMetaType<neurohand::Error>();
    qRegisterMetaType<std::vector<std::string>>();
    qRegisterMetaType<std::vector<ContactQuality>>();
}

TherapySession::TherapySession(SessionPlan plan, SessionDevices devices,
                               std::shared_ptr<RecordingSink> sink, Clock clock, QObject* parent)
    : QObject(parent)
    , m_plan(std::move(plan))
    , m_devices(std::move(devices))
    , m_sink(std::move(sink))
    , m_clock(clock ? std::move(clock) : Clock(&steadyNs))
    , m_tracker(m_plan.scoreDelaySec)
    , m_tick(this) {
    registerSessionMetaTypes();
    m_tick.setInterval(kTickMs);
    connect(&m_tick, &QTimer::timeout, this, &TherapySession::tick);
}

TherapySession::~TherapySession() {
    if (!m_ended && m_phase != SessionPhase::Idle) {
        m_endAs = SessionEnd::ProgramClosed;
        finishSession(true, QStringLiteral("the program was closed"), std::nullopt);
    }
    dropUnrecordedFit();
}

// ---- Commands (any thread) ----------------------------------------------------------------

namespace {
/// The fingerprint of the bundle in `folder` (ModelBundle::fingerprint) for a bundle that is
/// not loaded here: a calibration the therapist did not choose, whose row still names what was
/// fitted. Empty when model.json cannot be read.
QString fingerprintOf(const std::filesystem::path& folder) {
    const auto hash = model::sha256OfFile(folder / model::kModelFile);
    return hash ? QString::fromStdString(*hash) : QString();
}

template <class F>
void onOwnThread(QObject* self, F&& f) {
    if (QThread::currentThread() == self->thread()) {
        f();
    } else {
        QMetaObject::invokeMethod(self, std::forward<F>(f), Qt::QueuedConnection);
    }
}
/// Stream seconds as the nanoseconds the assist-as-needed mode counts in.
std::int64_t streamNs(double streamSec) {
    return static_cast<std::int64_t>(streamSec * 1e9);
}
} // namespace

void TherapySession::start() {
    onOwnThread(this, [this] { doStart(); });
}
void TherapySession::emergencyStop() {
    {
        // Straight to the link's thread: ESTOP is written without this session's event loop.
        m_stopRequested.store(true);
        std::lock_guard lock(m_exoMutex);
        if (m_exo != nullptr) {
            m_exo->requestEmergencyStop();
        }
    }
    onOwnThread(this, [this] { doEmergencyStop(); });
}
void TherapySession::confirmHandOpen() {
    onOwnThread(this, [this] { doConfirmHandOpen(); });
}
void TherapySession::clearLatchedFaults(const QString& who) {
    onOwnThread(this, [this, who] { doClearLatched(who); });
}
void TherapySession::proceedFromElectrodes(const QString& overrideReason,
                                           const QStringList& badElectrodes) {
    onOwnThread(
        this, [this, overrideReason, badElectrodes] { doProceed(overrideReason, badElectrodes); });
}
void TherapySession::startCalibration() {
    onOwnThread(this, [this] { doStartCalibration(); });
}
void TherapySession::cancelCalibration() {
    onOwnThread(this, [this] { doCancelCalibration(); });
}
void TherapySession::skipCalibration() {
    onOwnThread(this, [this] { doSkipCalibration(); });
}
void TherapySession::finishCalibration(CalibrationChoice choice) {
    onOwnThread(this, [this, choice] { doFinishCalibration(choice); });
}
void TherapySession::pause() {
    onOwnThread(this, [this] { doPause(std::nullopt); });
}
void TherapySession::resume() {
    onOwnThread(this, [this] { doResume(); });
}
void TherapySession::displayAlive() noexcept {
    m_displayAliveNs.store(m_clock(), std::memory_order_relaxed);
}
void TherapySession::end(const QString& reason, SessionEnd how) {
    onOwnThread(this, [this, reason, how] {
        if (m_ended || m_phase == SessionPhase::Idle) {
            return;
        }
        m_endAs = how == SessionEnd::Completed ? SessionEnd::Fault : how;
        finishSession(true, reason.isEmpty() ? QStringLiteral("ended early") : reason,
                      std::nullopt);
    });
}

// ---- Start ------------------------------------------------------------------------------------

void TherapySession::setPhase(SessionPhase phase) {
    if (m_phase == phase) {
        return;
    }
    m_phase = phase;
    Q_EMIT phaseChanged(phase);
}

void TherapySession::raise(NoticeKind kind, const QString& detail, std::uint16_t faults,
                           bool pauses) {
    qCWarning(lcTherapy) << "notice" << static_cast<int>(kind) << detail;
    SessionNotice n;
    n.kind = kind;
    n.faults = faults;
    n.detail = detail;
    const bool pausing = pauses && m_phase == SessionPhase::Therapy && !m_paused && !m_ended;
    n.paused = pausing || (pauses && m_paused);
    Q_EMIT notice(n);
    Q_EMIT logLine(QStringLiteral("notice: %1").arg(detail));
    if (pausing) {
        doPause(kind);
    }
}

void TherapySession::doStart() {
    if (m_phase != SessionPhase::Idle) {
        return;
    }
    m_startedNs = nowNs();
    m_lastTickNs = m_startedNs;
    m_lastTickStreamSec = 0.0;
    m_startedUtc = QDateTime::currentDateTimeUtc();
    auto base = model::ModelBundle::load(m_plan.baseBundle);
    if (!base) {
        finishSession(true, QString::fromStdString(base.error().message()),
                      NoticeKind::StartFailed);
        return;
    }
    m_baseBundle = std::make_unique<model::ModelBundle>(std::move(*base));
    QString why = QStringLiteral("the model bundle");
    if (m_plan.calibrationTrialsPerClass == 0) {
        InForce inForce = loadCalibrationInForce();
        why = inForce.why;
        m_activeBundle = std::move(inForce.bundle);
    }
    if (!m_activeBundle) {
        auto again = model::ModelBundle::load(m_plan.baseBundle);
        if (!again) {
            finishSession(true, QString::fromStdString(again.error().message()),
                          NoticeKind::StartFailed);
            return;
        }
        m_activeBundle = std::make_unique<model::ModelBundle>(std::move(*again));
    }
    Q_EMIT decodingWith(QString::fromStdString(m_activeBundle->folder().string()), why);

    if (m_sink) {
        SessionStartRecord start = m_plan.record;
        start.mode = m_plan.mode;
        start.startedAt = m_startedUtc;
        start.modelBundleHash = QString::fromStdString(m_activeBundle->fingerprint());
        // Nothing moves before the records are open: a second program on a live session's
        // database stops here.
        auto begun = m_sink->begin(start).get();
        if (!begun) {
            // Nothing was recorded and nothing is lost: the session did not start.
            finishSession(true, QString::fromStdString(begun.error().message()),
                          NoticeKind::StartFailed);
            return;
        }
        m_recordsBegun = true;
        m_lastLeaseNs = nowNs();
    }

    // The hand's controller has a thread of its own: its heartbeat and STOP never wait for
    // decoding, calibration or the records.
    auto controller =
        std::make_unique<ExoController>(m_devices.makeExoLink(), m_devices.exoOptions);
    m_linkDescription = controller->link().description();
    m_linkThread = std::make_unique<QThread>();
    m_linkThread->setObjectName(QStringLiteral("exo-link"));
    controller->moveToThread(m_linkThread.get());
    auto* exo = controller.get();
    {
        std::lock_guard lock(m_exoMutex);
        m_exo = controller.release();
    }
    connect(exo, &ExoController::connected, this, &TherapySession::onExoConnected);
    connect(exo, &ExoController::connectionFailed, this,
            [this](const Error& e) { onExoLost(QString::fromStdString(e.message())); });
    connect(exo, &ExoController::disconnected, this, &TherapySession::onExoLost);
    connect(exo, &ExoController::statusReceived, this, [this](const exo::DeviceStatus& status) {
        m_lastStatus = status;
        onExoStatus(status);
    });
    connect(exo, &ExoController::faultsChanged, this, &TherapySession::onExoFaults);
    connect(exo, &ExoController::deviceRestarted, this, &TherapySession::onExoRestarted);
    connect(exo, &ExoController::commandFailed, this, &TherapySession::onExoCommandFailed);
    connect(exo, &ExoController::commandAcknowledged, this,
            [this](exo::Command command, std::uint8_t) { onExoAcknowledged(command); });
    connect(exo, &ExoController::targetsAcknowledged, this, &TherapySession::onTargetsAcknowledged);
    connect(exo, &ExoController::commandWritten, this,
            [this](exo::Command command, std::int64_t writtenNs) {
                if (command == exo::Command::SetTargets && m_pendingCommandSampleNs != 0) {
                    m_sampleToCommand.add(
                        static_cast<double>(writtenNs - m_pendingCommandSampleNs) / 1e6);
                    m_pendingCommandSampleNs = 0;
                }
            });
    if (const int priority = m_devices.linkRealtimePriority; priority > 0) {
        // QThread::started is emitted in the new thread: the request is made by the link thread
        // for itself, before its event loop runs.
        connect(
            m_linkThread.get(), &QThread::started, m_linkThread.get(),
            [this, priority] {
                const RealtimePriority granted = requestRealtimePriority(priority);
                if (granted.granted) {
                    qCInfo(lcTherapy) << "exo-link thread: SCHED_RR priority" << priority;
                    return;
                }
                qCWarning(lcTherapy)
                    << "exo-link thread at normal priority:" << granted.detail.c_str();
                Q_EMIT logLine(QStringLiteral("exoskeleton link at normal priority (%1): on a "
                                              "loaded station its heartbeat can come late and "
                                              "the hand then relaxes")
                                   .arg(QString::fromStdString(granted.detail)));
            },
            Qt::DirectConnection);
    }
    m_linkThread->start();
    setPhase(SessionPhase::Connecting);
    m_tick.start();
    Q_EMIT logLine(QStringLiteral("connecting the exoskeleton (%1)").arg(m_linkDescription));
    // With auto-reconnect the controller keeps trying (the therapist sees the hand missing),
    // except for a port that another program holds: then the session does not start.
    exoCall([](ExoController& c) { return c.start(); }, QStringLiteral("connect"));
}

void TherapySession::exoCall(std::function<Result<void>(ExoController&)> call, const QString& what,
                             std::function<void()> onRefused) {
    ExoController* exo = m_exo;
    if (exo == nullptr) {
        return;
    }
    QPointer<TherapySession> self(this);
    QMetaObject::invokeMethod(
        exo,
        [exo, self, call = std::move(call), what, onRefused = std::move(onRefused)] {
            auto done = call(*exo);
            if (!done && self) {
                // Refused before the wire (not connected, outside the limits): the session
                // hears of it on its own thread.
                QMetaObject::invokeMethod(
                    self.data(),
                    [self, what, error = done.error(), onRefused] {
                        if (self) {
                            if (onRefused) {
                                onRefused();
                            }
                            self->onLocalRefusal(what, error);
                        }
                    },
                    Qt::QueuedConnection);
            }
        },
        Qt::QueuedConnection);
}

void TherapySession::onLocalRefusal(const QString& what, const Error& error) {
    if (m_ended) {
        return;
    }
    const QString text =
        QStringLiteral("%1: %2").arg(what, QString::fromStdString(error.message()));
    if (what == QLatin1String("connect")) {
        if (error.code == ErrorCode::DeviceBusy) {
            // Another program has the hand (or this user may not use its port): the session
            // does not wait to take the hand over the moment that program lets go.
            finishSession(true,
                          QStringLiteral("the exoskeleton cannot be connected: %1")
                              .arg(QString::fromStdString(error.message())),
                          NoticeKind::StartFailed);
            return;
        }
        raise(NoticeKind::HandLost, text);
        return;
    }
    recordExo(QStringLiteral("refused"), text);
    raise(NoticeKind::HandCommandRefused, text, m_hand.faults, true);
}

// ---- Hand ------------------------------------------------------------------------------------

bool TherapySession::armedMode() const noexcept {
    return m_plan.mode == TherapyMode::Active || m_plan.mode == TherapyMode::AssistAsNeeded;
}

exo::DeviceMode TherapySession::deviceMode() const noexcept {
    switch (m_plan.mode) {
    case TherapyMode::Active:
        return exo::DeviceMode::Active;
    case TherapyMode::Passive:
        return exo::DeviceMode::PassiveAssist;
    case TherapyMode::AssistAsNeeded:
        return exo::DeviceMode::AssistAsNeeded;
    }
    return exo::DeviceMode::Active;
}

void TherapySession::onExoConnected(const exo::DeviceInfo& info) {
    if (m_ended) {
        return;
    }
    m_limits = exo::HandLimits::fromDeviceInfo(info);
    double maxDeg = 0.0;
    for (const auto& finger : m_limits->fingers) {
        maxDeg = std::max(maxDeg, finger.maxDeci / 10.0);
    }
    m_hand.maxAngleDeg = maxDeg;
    m_powerOnPending = false;
    m_modePending = false;
    const QString firmware = QStringLiteral("firmware %1.%2.%3")
                                 .arg(info.firmwareVersion[0])
                                 .arg(info.firmwareVersion[1])
                                 .arg(info.firmwareVersion[2]);
    recordExo(m_connectedOnce ? QStringLiteral("reconnected") : QStringLiteral("connected"),
              firmware);
    Q_EMIT logLine(QStringLiteral("exoskeleton connected (%1), %2, speed cap %3 °/s")
                       .arg(m_linkDescription, firmware)
                       .arg(info.speedCapDps));
    m_connected = true;
    const std::uint16_t faults = m_lastStatus ? m_lastStatus->faults : 0;
    if ((faults & exo::kBlockingFaults) != 0) {
        raise(m_connectedOnce ? NoticeKind::HandReconnected : NoticeKind::HandLatchedAtConnect,
              QStringLiteral("the hand reports latched faults (%1); an operator must confirm the "
                             "hand is open and relaxed and clear them")
                  .arg(faultNames(faults)),
              faults, true);
    } else if (m_connectedOnce) {
        raise(NoticeKind::HandReconnected, QStringLiteral("the exoskeleton is connected again"));
    }
    m_connectedOnce = true;
    if (m_phase == SessionPhase::Connecting) {
        setPhase(SessionPhase::HandCheck);
    }
    if (m_lastStatus) {
        onExoStatus(*m_lastStatus);
    }
}

void TherapySession::onExoStatus(const exo::DeviceStatus& status) {
    if (m_ended || !m_exo) {
        return;
    }
    std::array<double, exo::kFingerCount> reported{};
    m_hand.anglesLastKnown = false;
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        reported[i] = status.anglesDeci[i] / 10.0;
        // An unpowered finger is where its measurement says (it may have been moved by hand);
        // one that cannot be measured reports the open angle after a restart wherever it is,
        // and is drawn where it was last known to be. A powered finger is at its output.
        const bool measured = status.measuredDeci[i] < exo::kMeasurementMissing;
        const bool powered = (status.powerMask & (1U << i)) != 0;
        if (!powered && measured) {
            m_hand.anglesDeg[i] = status.measuredDeci[i] / 10.0;
        } else if (!powered && m_hand.angleBeforeRestartDeg > 0.0 &&
                   m_anglesBeforeRestartDeg[i] > reported[i]) {
            m_hand.anglesDeg[i] = m_anglesBeforeRestartDeg[i];
            m_hand.anglesLastKnown = true;
        } else {
            m_hand.anglesDeg[i] = reported[i];
        }
    }
    if (exo::anyPowered(status)) {
        m_lastPoweredAnglesDeg = reported;
        m_lastPoweredAngleDeg = *std::max_element(reported.begin(), reported.end());
    }
    m_hand.faults = status.faults;
    HandReadiness readiness = HandReadiness::Ready;
    if (!m_connected || !m_limits) {
        readiness = HandReadiness::Disconnected;
    } else if ((status.faults & exo::kBlockingFaults) != 0) {
        readiness = HandReadiness::Latched;
    } else if (status.powerMask != kAllPowered) {
        readiness = m_powerOnPending ? HandReadiness::PoweringOn : HandReadiness::Unpowered;
        if (m_clearPendingUntilNs != 0 && nowNs() <= m_clearPendingUntilNs && !m_powerOnPending) {
            // The operator's confirmation that cleared the latch covers the power-on at the
            // open angle (only right after that clear).
            m_clearPendingUntilNs = 0;
            m_powerOnPending = true;
            readiness = HandReadiness::PoweringOn;
            m_powerOnDetail = QStringLiteral("open angle, after the operator cleared the latch");
            exoCall([](ExoController& c) { return c.powerOnOpen(); }, QStringLiteral("power-on"),
                    [this] { m_powerOnPending = false; });
        }
    } else if (status.mode != deviceMode()) {
        m_clearPendingUntilNs = 0; // powered: nothing left for the clear's confirmation to cover
        readiness = HandReadiness::PoweringOn;
        if (!m_modePending) {
            m_modePending = true;
            exoCall([mode = deviceMode()](ExoController& c) { return c.setMode(mode); },
                    QStringLiteral("set-mode"), [this] { m_modePending = false; });
        }
    }
    if (readiness == HandReadiness::Ready) {
        m_clearPendingUntilNs = 0;
        m_hand.angleBeforeRestartDeg = 0.0; // powered again at the angle the therapist checked
        m_anglesBeforeRestartDeg = {};
        m_hand.anglesLastKnown = false;
    }
    setReadiness(readiness);
    Q_EMIT handChanged(m_hand);
}

void TherapySession::setReadiness(HandReadiness readiness) {
    if (m_hand.readiness == readiness) {
        return;
    }
    const HandReadiness before = m_hand.readiness;
    m_hand.readiness = readiness;
    Q_EMIT logLine(QStringLiteral("hand: %1").arg(QLatin1String(readinessName(readiness))));
    if (readiness == HandReadiness::Ready) {
        if (m_phase == SessionPhase::HandCheck) {
            if (auto started = startRunner(); !started) {
                finishSession(true, QString::fromStdString(started.error().message()),
                              NoticeKind::HeadsetLost);
                return;
            }
            setPhase(SessionPhase::ElectrodeCheck);
        }
        return;
    }
    if (before == HandReadiness::Ready && m_phase == SessionPhase::Therapy && !m_paused &&
        !m_stopRequested.load()) {
        // Whatever made the hand unusable: the therapy waits for the therapist (after STOP the
        // session ends instead).
        doPause(readiness == HandReadiness::Disconnected ? NoticeKind::HandLost
                                                         : NoticeKind::HandFault);
    }
}

void TherapySession::onExoFaults(std::uint16_t previous, std::uint16_t current) {
    const auto fresh = static_cast<std::uint16_t>(current & ~previous);
    const auto gone = static_cast<std::uint16_t>(previous & ~current);
    if (fresh != 0) {
        recordExo(QStringLiteral("fault"),
                  QStringLiteral("%1 (%2)").arg(hex16(fresh), faultNames(fresh)));
        // The e-stop of the therapist's own STOP (reported before or after the session ended)
        // is recorded, not announced as the hand's stop button pausing the session.
        const bool ownStop =
            m_stopRequested.load() && (fresh & exo::kBlockingFaults & ~exo::kFaultEStop) == 0;
        if ((fresh & exo::kBlockingFaults) != 0 && !ownStop && !m_ended) {
            // A watchdog trip relaxes the hand to open, still powered; an e-stop or brown-out
            // stops it where it is, unpowered; a stall unpowers the finger that could not
            // follow and stops the others' flexion (docs/exo-protocol.md, fault bits).
            const bool frozen = (fresh & (exo::kFaultEStop | exo::kFaultBrownOut)) != 0;
            const bool stalled = (fresh & exo::kFaultStall) != 0;
            if (stalled && !frozen && m_exo) {
                // The host's answer to a stall: SET_MODE idle, which the device takes under the
                // latch, relaxes the powered fingers to open. Targets would be refused, so the
                // pause's "open" cannot do it (it would have stayed flexed until the timeout).
                exoCall([](ExoController& c) { return c.setMode(exo::DeviceMode::Idle); },
                        QStringLiteral("relax after stall"));
            }
            raise(NoticeKind::HandFault,
                  QStringLiteral("the hand reports %1; %2 and waits for the therapist")
                      .arg(faultNames(fresh),
                           frozen    ? QStringLiteral("it stopped where it was, unpowered")
                           : stalled ? QStringLiteral("the finger that could not follow is "
                                                      "unpowered, the others are relaxed to open")
                                     : QStringLiteral("it relaxed to open")),
                  current, true);
        }
    }
    if (gone != 0) {
        recordExo(QStringLiteral("fault-cleared"),
                  QStringLiteral("%1 (%2)").arg(hex16(gone), faultNames(gone)));
    }
}

void TherapySession::onExoRestarted(const QString& reason) {
    recordExo(QStringLiteral("restart"), reason);
    m_powerOnPending = false;
    m_modePending = false;
    m_sentTargets.clear();
    // The controller came back unpowered and handshakes again: nothing is sent to it, not even
    // the pause's "open" (which it refuses), until its status says what it is. Set here, not
    // through setReadiness(), which would call this a lost hand.
    m_hand.readiness = HandReadiness::Disconnected;
    m_hand.angleBeforeRestartDeg = std::max(m_hand.angleBeforeRestartDeg, m_lastPoweredAngleDeg);
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        m_anglesBeforeRestartDeg[i] =
            std::max(m_anglesBeforeRestartDeg[i], m_lastPoweredAnglesDeg[i]);
    }
    m_lastPoweredAngleDeg = 0.0;
    m_lastPoweredAnglesDeg = {};
    raise(NoticeKind::HandRestarted, reason, m_hand.faults, true); // names the reset cause
    Q_EMIT handChanged(m_hand);
}

void TherapySession::onExoLost(const QString& reason) {
    if (m_ended) {
        return;
    }
    m_connected = false;
    m_lastStatus.reset();
    m_powerOnPending = false;
    m_modePending = false;
    m_sentTargets.clear();
    setReadiness(HandReadiness::Disconnected);
    Q_EMIT handChanged(m_hand);
    recordExo(QStringLiteral("disconnected"), reason);
    // The firmware relaxes the hand by itself when the heartbeat stops.
    raise(NoticeKind::HandLost, QStringLiteral("exoskeleton lost: %1").arg(reason), 0, true);
}

void TherapySession::onExoCommandFailed(exo::Command command, const Error& error) {
    if (m_ended) {
        return;
    }
    const QString what = QString::fromStdString(error.message());
    // What the records call it: the device said no ("refused"), never answered ("unanswered":
    // it may have carried it out, its replies lost), or the controller restarted under it
    // ("cancelled": the restart is reported and pauses on its own).
    const QString event = error.code == ErrorCode::Cancelled       ? QStringLiteral("cancelled")
                          : error.code == ErrorCode::DeviceTimeout ? QStringLiteral("unanswered")
                                                                   : QStringLiteral("refused");
    if (command == exo::Command::SetTargets && !m_sentTargets.empty()) {
        const QString kind = m_sentTargets.front().second;
        m_sentTargets.erase(m_sentTargets.begin());
        recordExo(event, QStringLiteral("%1: %2").arg(kind, what));
    } else {
        recordExo(event, what);
    }
    if (command == exo::Command::PowerOn) {
        m_powerOnPending = false;
    }
    if (command == exo::Command::SetMode) {
        m_modePending = false;
    }
    if (error.code == ErrorCode::Cancelled) {
        return;
    }
    if (command == exo::Command::EStop) {
        return; // the session is ending; the device's own e-stop path stays
    }
    if (command == exo::Command::ClearEStop || command == exo::Command::ClearFaults) {
        onClearAnswered(command, error);
        return;
    }
    raise(NoticeKind::HandCommandRefused, what, m_hand.faults, true);
}

void TherapySession::onExoAcknowledged(exo::Command command) {
    if (command == exo::Command::PowerOn) {
        m_powerOnPending = false;
        // A hand event is what the device did: recorded on its acknowledgement, not on the
        // request (a refused or cancelled one is recorded as such instead).
        recordExo(QStringLiteral("power-on"), m_powerOnDetail);
    } else if (command == exo::Command::SetMode) {
        m_modePending = false;
    } else if (command == exo::Command::ClearEStop || command == exo::Command::ClearFaults) {
        onClearAnswered(command, std::nullopt);
    }
}

void TherapySession::onTargetsAcknowledged(const exo::TargetsCommand& command) {
    // A newer SET_TARGETS replaces a queued one, so the acknowledged one may not be the oldest.
    for (auto it = m_sentTargets.begin(); it != m_sentTargets.end(); ++it) {
        if (sameTargets(it->first, command)) {
            recordExo(it->second, QStringLiteral("acknowledged"));
            // Who closed the hand in the running trial (the records' per-cue figures), once the
            // device took the command (a refused one moved nothing): the decoder's close is the
            // patient's, the assist-as-needed timeout's and the passive cue's are not.
            const QString& kind = it->second;
            if (kind == QLatin1String("close")) {
                m_tracker.handClosed(HandCloser::Patient);
            } else if (kind == QLatin1String("assisted-close")) {
                m_tracker.handClosed(HandCloser::Assist);
            } else if (kind == QLatin1String("passive-close")) {
                m_tracker.handClosed(HandCloser::Device);
            }
            m_sentTargets.erase(m_sentTargets.begin(), it + 1);
            return;
        }
    }
}

void TherapySession::doConfirmHandOpen() {
    if (m_ended || !m_exo || m_hand.readiness != HandReadiness::Unpowered) {
        return;
    }
    exoCall([](ExoController& c) { return c.powerOnOpen(); }, QStringLiteral("power-on"),
            [this] { m_powerOnPending = false; });
    m_powerOnPending = true;
    setReadiness(HandReadiness::PoweringOn);
    m_powerOnDetail = QStringLiteral("open angle, the hand confirmed open and relaxed");
    // The therapist's confirmation; the device's answer is the hand event ("power-on" with
    // the status that follows, or "refused").
    record(QStringLiteral("audit: hand power-on"), [](RecordingSink& sink) {
        return sink.event(
            QStringLiteral("hand-power-on"),
            QJsonObject{{QStringLiteral("angle"), QStringLiteral("open")},
                        {QStringLiteral("confirmed"), QStringLiteral("hand open and relaxed")}});
    });
}

void TherapySession::doClearLatched(const QString& who) {
    if (m_ended || !m_exo || !m_connected || m_hand.readiness != HandReadiness::Latched) {
        return;
    }
    const std::uint16_t faults = m_hand.faults;
    {
        const QJsonObject detail{
            {QStringLiteral("by"), who},
            {QStringLiteral("faults"), hex16(faults)},
            {QStringLiteral("confirmed"), QStringLiteral("hand open and relaxed")}};
        record(QStringLiteral("audit: clear latched faults"), [detail](RecordingSink& sink) {
            return sink.event(QStringLiteral("clear-latched-faults"), detail);
        });
    }
    if ((faults & exo::kFaultEStop) != 0) {
        exoCall([](ExoController& c) { return c.clearEmergencyStop(); },
                QStringLiteral("clear-estop"));
    }
    if ((faults & (exo::kBlockingFaults & ~exo::kFaultEStop)) != 0) {
        exoCall([](ExoController& c) { return c.clearFaults(); }, QStringLiteral("clear-faults"));
    }
    m_clearPendingUntilNs = nowNs() + 3'000'000'000LL;
    m_clearBy = who;
    // Requested, not done: the device may refuse (its stop button still pressed, the supply
    // still low). "clear" is recorded and said when it acknowledges.
    recordExo(QStringLiteral("clear-requested"),
              QStringLiteral("%1 by %2").arg(faultNames(faults), who));
    Q_EMIT logLine(QStringLiteral("release of %1 requested by %2 (hand confirmed open)")
                       .arg(faultNames(faults), who));
}

void TherapySession::onClearAnswered(exo::Command command, const std::optional<Error>& refusal) {
    const QString what = command == exo::Command::ClearEStop ? QStringLiteral("e-stop")
                                                             : QStringLiteral("latched faults");
    if (refusal) {
        raise(NoticeKind::HandClearRefused,
              QStringLiteral("the hand refused to clear its %1: %2")
                  .arg(what, QString::fromStdString(refusal->message())),
              m_hand.faults, true);
        return;
    }
    recordExo(QStringLiteral("clear"), QStringLiteral("%1 by %2").arg(what, m_clearBy));
    raise(NoticeKind::HandCleared,
          QStringLiteral("%1 cleared by %2 (hand confirmed open)").arg(what, m_clearBy));
}

void TherapySession::relaxHand() {
    if (!m_exo || !m_limits || m_hand.readiness != HandReadiness::Ready) {
        return;
    }
    m_commandedPose = exo::HandPose::Open;
    sendTargets(exo::makeCommand(*m_limits, 0.0, m_limits->relaxSpeedDps), QStringLiteral("open"));
}

void TherapySession::sendTargets(const exo::TargetsCommand& command, const QString& kind,
                                 std::int64_t newestSampleNs) {
    if (!m_exo || m_hand.readiness != HandReadiness::Ready) {
        return;
    }
    m_pendingCommandSampleNs = newestSampleNs;
    exoCall([command](ExoController& c) { return c.setTargets(command); }, kind,
            [this, command] {
                m_pendingCommandSampleNs = 0;
                std::erase_if(m_sentTargets, [&command](const auto& sent) {
                    return sameTargets(sent.first, command);
                });
            });
    m_sentTargets.emplace_back(command, kind);
    if (m_sentTargets.size() > 16) {
        m_sentTargets.erase(m_sentTargets.begin());
    }
    Q_EMIT logLine(QStringLiteral("hand command: %1").arg(kind));
}

// ---- Headset ---------------------------------------------------------------------------------

double TherapySession::streamSec() const {
    return m_sourceRateHz > 0.0 ? static_cast<double>(m_streamSamples) / m_sourceRateHz : 0.0;
}

Result<void> TherapySession::startRunner() {
    auto source = m_devices.makeSource();
    if (!source) {
        return std::unexpected(source.error());
    }
    m_source = source->get();
    const SourceInfo info = (*source)->info();
    const DecoderConfig config = decoderConfigFor(*m_activeBundle);
    auto decoder = DecoderEngine::create(m_activeBundle->preprocess(), info,
                                         makeBundleScorer(*m_activeBundle), config);
    if (!decoder) {
        m_source = nullptr;
        return std::unexpected(decoder.error());
    }
    m_cueSignal = decoder->cueSignal();
    m_sourceLabels = info.channelLabels;
    m_contactLabels = info.channelLabels;
    m_contactLabels.insert(m_contactLabels.end(), info.referenceLabels.begin(),
                           info.referenceLabels.end());
    m_sourceRateHz = info.sampleRateHz;
    m_runnerSamples = 0;
    m_headsetLost = false;
    m_runner = std::make_unique<SessionRunner>(std::move(*source), std::move(*decoder));
    connect(m_runner.get(), &SessionRunner::rawReady, this, &TherapySession::onRaw);
    connect(m_runner.get(), &SessionRunner::tracesReady, this, &TherapySession::tracesReady);
    connect(m_runner.get(), &SessionRunner::decisionReady, this, &TherapySession::onDecision);
    connect(m_runner.get(), &SessionRunner::sourceFailed, this, &TherapySession::onSourceFailed);
    connect(m_runner.get(), &SessionRunner::started, this, [this](const SourceInfo& started) {
        Q_EMIT logLine(QStringLiteral("headset %1: %2 channels at %3 Hz; decoding with %4")
                           .arg(QString::fromStdString(started.name))
                           .arg(started.channelLabels.size())
                           .arg(started.sampleRateHz)
                           .arg(QString::fromStdString(m_activeBundle->info().classifierKind)));
    });
    Q_EMIT sourceStarted(m_sourceLabels, m_sourceRateHz, m_activeBundle->preprocess().channelLabels,
                         m_activeBundle->preprocess().targetRateHz, config.policy.onThreshold,
                         config.policy.offThreshold);
    m_runner->start();
    return {};
}

void TherapySession::stopRunner() {
    if (m_runner) {
        m_overruns += m_runner->overruns();
        m_runner->stop();
        m_runner->disconnect(this);
        m_runner.reset();
        m_source = nullptr;
        m_cueSignal.reset();
    }
}

void TherapySession::setSimulatedIntent(bool move) {
    // The simulated patient follows the cues (demo and training mode).
    if (m_devices.simulatedPatient && m_source != nullptr) {
        static_cast<SimulatedHeadset*>(m_source)->setIntent(move);
    }
}

void TherapySession::onRaw(const SampleMatrix& samples,
                           const std::vector<ContactQuality>& contact) {
    if (m_streamSamples == 0 && samples.cols() > 0) {
        m_streamStartUtc = QDateTime::currentDateTimeUtc();
    }
    m_streamSamples += samples.cols();
    m_runnerSamples += samples.cols();
    Q_EMIT contactReady(m_contactLabels, contact);
    if (m_calibrationSchedule && !m_fitThread && samples.cols() > 0) {
        m_calibrationChunks.push_back(samples);
        if (m_calibrationContact &&
            hasCapability(m_source != nullptr ? m_source->info().capabilities
                                              : SourceCapability::None,
                          SourceCapability::ContactQuality)) {
            m_calibrationContact->add(contact);
        }
    }
}

void TherapySession::onDecision(const WindowDecision& d) {
    ++m_decisionsTotal;
    m_decisionLatency.add(d.latencyMs);
    const double now = streamSec();
    Q_EMIT decisionReady(d, now);
    if (m_phase != SessionPhase::Therapy || m_paused || m_ended || !m_schedule) {
        return;
    }
    m_tracker.add(d, now);
    if (d.decision.usable()) {
        m_lastUsableSec = now;
    }
    if (!armedMode()) {
        return;
    }
    const double ageMs = static_cast<double>(nowNs() - d.decision.newestSampleNs) / 1e6;
    if (ageMs > m_plan.maxDecisionAgeMs) {
        // Old EEG (the session thread fell behind): it never drives the hand.
        ++m_staleDecisions;
        return;
    }
    if (m_hand.readiness != HandReadiness::Ready || !m_limits) {
        return;
    }
    const std::int64_t eegNs = d.decision.newestSampleNs;
    if (m_plan.mode == TherapyMode::Active && m_active) {
        if (auto command = m_active->onDecision(d.decision, eegNs)) {
            const bool closing = m_active->pose() == exo::HandPose::Closed;
            m_commandedPose = m_active->pose();
            if (closing) {
                m_lastUsableSec = now;
            }
            sendTargets(*command, closing ? QStringLiteral("close") : QStringLiteral("open"),
                        eegNs);
        }
    } else if (m_plan.mode == TherapyMode::AssistAsNeeded && m_assist) {
        // The assist's timeout runs on the stream clock of its cue (cue() and update() are given
        // stream time), never on the steady clock of the EEG sample.
        if (auto command = m_assist->onDecision(d.decision, streamNs(now))) {
            sendAssistCommand(*command, now, eegNs);
        }
    }
}

void TherapySession::sendAssistCommand(const exo::TargetsCommand& command, double nowSec,
                                       std::int64_t eegNs) {
    const bool opening = m_assist->phase() == exo::AssistAsNeededMode::Phase::Opening;
    // Only a close on the patient's decoded intent is the patient's (the records' per-cue
    // figures); a close at the timeout is the assist's.
    const bool assisted =
        !opening && m_assist->lastOutcome() == exo::AssistAsNeededMode::Outcome::Assisted;
    m_commandedPose = opening ? exo::HandPose::Open : exo::HandPose::Closed;
    if (!opening) {
        m_lastUsableSec = nowSec;
    }
    sendTargets(command,
                opening ? QStringLiteral("open")
                        : (assisted ? QStringLiteral("assisted-close") : QStringLiteral("close")),
                eegNs);
}

void TherapySession::onSourceFailed(const Error& error) {
    if (m_ended || m_headsetLost) {
        return;
    }
    m_headsetLost = true;
    const QString what = QString::fromStdString(error.message());
    if (m_phase == SessionPhase::Calibration && m_calibrationSchedule) {
        m_calibrationSchedule.reset();
        m_calibrationChunks.clear();
        m_calibrationEvents.clear();
        Q_EMIT calibrationFailed(Error{error.code, "the headset stopped: " + error.message()});
    }
    relaxHand();
    record(QStringLiteral("audit: headset lost"), [what](RecordingSink& sink) {
        return sink.event(QStringLiteral("headset-lost"),
                          QJsonObject{{QStringLiteral("detail"), what}});
    });
    raise(NoticeKind::HeadsetLost, QStringLiteral("headset lost: %1").arg(what), 0, true);
}

// ---- Electrode check and calibration ---------------------------------------------------------

void TherapySession::doProceed(const QString& overrideReason, const QStringList& bad) {
    if (m_phase != SessionPhase::ElectrodeCheck) {
        return;
    }
    if (!overrideReason.isEmpty()) {
        const QJsonObject detail{{QStringLiteral("reason"), overrideReason},
                                 {QStringLiteral("electrodes"), QJsonArray::fromStringList(bad)}};
        record(QStringLiteral("audit: contact override"), [detail](RecordingSink& sink) {
            return sink.event(QStringLiteral("contact-override"), detail);
        });
    }
    if (m_plan.calibrationTrialsPerClass > 0) {
        setPhase(SessionPhase::Calibration);
    } else {
        startTherapy();
    }
}

void TherapySession::doStartCalibration() {
    if (m_phase != SessionPhase::Calibration || m_fitThread || m_calibrationSchedule || !m_runner) {
        return;
    }
    CueScheduleConfig config;
    config.restTrials = m_plan.calibrationTrialsPerClass;
    config.moveTrials = m_plan.calibrationTrialsPerClass;
    config.getReadySec = m_plan.getReadySec;
    config.cueSec = m_plan.calibrationCueSec;
    config.alternate = m_plan.alternateCues;
    config.seed = m_plan.seed != 0
                      ? m_plan.seed
                      : static_cast<std::uint64_t>(QDateTime::currentMSecsSinceEpoch());
    auto schedule = CueSchedule::create(config);
    if (!schedule) {
        Q_EMIT calibrationFailed(schedule.error());
        return;
    }
    m_calibrationSchedule = std::move(*schedule);
    m_calibrationChunks.clear();
    m_calibrationEvents.clear();
    m_calibrationContact.emplace(m_contactLabels);
    m_calibrationTrial = -1;
    dropUnrecordedFit(); // a result left unchosen when the calibration is run again
    m_calibrationFirstSample = m_runnerSamples;
    m_calibrationStartSec = streamSec();
    setSimulatedIntent(false);
    calibrationTick();
}

void TherapySession::doCancelCalibration() {
    if (!m_calibrationSchedule) {
        return;
    }
    m_calibrationSchedule.reset();
    m_calibrationChunks.clear();
    m_calibrationEvents.clear();
    setSimulatedIntent(false);
}

void TherapySession::emitCue(const CueStep& step, bool calibration, int total) {
    CueView view;
    view.calibration = calibration;
    view.trial = step.trial;
    view.total = total;
    view.move = step.cue == Cue::Move;
    view.secondsLeft = step.secondsLeft;
    switch (step.phase) {
    case CueStep::Phase::GetReady:
        view.stage = CueView::Stage::GetReady;
        break;
    case CueStep::Phase::Cue:
        view.stage = CueView::Stage::Cue;
        break;
    case CueStep::Phase::Break:
        view.stage = CueView::Stage::Break;
        break;
    case CueStep::Phase::Finished:
        view.stage = CueView::Stage::Finished;
        break;
    }
    if (!calibration && m_paused) {
        view.stage = CueView::Stage::Paused;
    }
    Q_EMIT cueChanged(view);
}

void TherapySession::calibrationTick() {
    if (!m_calibrationSchedule) {
        return;
    }
    const double now = streamSec();
    const CueStep step = m_calibrationSchedule->at(now - m_calibrationStartSec);
    const int total = m_calibrationSchedule->trialCount();
    if (step.phase == CueStep::Phase::Cue && step.trial != m_calibrationTrial) {
        m_calibrationTrial = step.trial;
        setSimulatedIntent(step.cue == Cue::Move);
        // The cue's onset on the headset's own sample clock: the samples delivered so far.
        Event event;
        event.onsetSec =
            static_cast<double>(m_runnerSamples - m_calibrationFirstSample) / m_sourceRateHz;
        event.durationSec = step.cue == Cue::Move || m_calibrationSchedule->config().restCueSec <= 0
                                ? m_calibrationSchedule->config().cueSec
                                : m_calibrationSchedule->config().restCueSec;
        event.label = step.cue == Cue::Move ? "move" : "rest";
        event.code = step.cue == Cue::Move ? 1 : 0;
        m_calibrationEvents.push_back(event);
        Q_EMIT logLine(QStringLiteral("calibration cue %1/%2: %3")
                           .arg(step.trial + 1)
                           .arg(total)
                           .arg(step.cue == Cue::Move ? QStringLiteral("IMAGINE CLOSING THE HAND")
                                                      : QStringLiteral("rest")));
    }
    emitCue(step, true, total);
    if (step.phase == CueStep::Phase::Finished) {
        setSimulatedIntent(false);
        fitCalibration();
    }
}

void TherapySession::fitCalibration() {
    Recording recording;
    recording.path = "calibration";
    recording.format = "live";
    recording.channelLabels = m_sourceLabels;
    recording.sampleRateHz = m_sourceRateHz;
    Eigen::Index n = 0;
    for (const auto& chunk : m_calibrationChunks) {
        n += chunk.cols();
    }
    recording.samplesUv.resize(static_cast<Eigen::Index>(m_sourceLabels.size()), n);
    Eigen::Index at = 0;
    for (const auto& chunk : m_calibrationChunks) {
        recording.samplesUv.middleCols(at, chunk.cols()) = chunk;
        at += chunk.cols();
    }
    m_calibrationChunks.clear();
    recording.events = m_calibrationEvents;
    m_calibrationSchedule.reset();

    const QString stamp =
        QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"));
    const QString folder = QDir(QString::fromStdString(m_plan.calibrationDir.string()))
                               .filePath(QStringLiteral("%1/%2").arg(m_plan.patientCode, stamp));
    QDir().mkpath(folder);
    // The raw calibration EEG is kept beside the calibrated bundle (GDF 2, with the cues).
    const QString eegFile = folder + QStringLiteral("-calibration.gdf");
    if (auto written = data::writeRecording(recording, eegFile.toStdString()); !written) {
        Q_EMIT logLine(QStringLiteral("calibration EEG not saved (written again when the "
                                      "calibration is chosen and at the end): %1")
                           .arg(QString::fromStdString(written.error().message())));
        m_unsavedCalibrationEeg = UnsavedEeg{recording, eegFile.toStdString()};
    }
    QDir(folder).removeRecursively(); // writeBundle creates it atomically
    m_fittedFolder = folder.toStdString();
    Q_EMIT logLine(QStringLiteral("calibration recording: %1 s, %2 cues; fitting")
                       .arg(recording.durationSec(), 0, 'f', 1)
                       .arg(recording.events.size()));
    Q_EMIT calibrationFitting();
    calibration::CalibrationOptions options = m_plan.calibration;
    options.windowSec = m_baseBundle->info().samples / m_baseBundle->preprocess().targetRateHz;
    options.overwrite = true;
    m_fitCancel = std::make_shared<std::atomic<bool>>(false);
    options.cancel = m_fitCancel.get();
    const model::ModelBundle* base = m_baseBundle.get();
    QPointer<TherapySession> self(this);
    const calibration::ContactSummary contact =
        m_calibrationContact ? m_calibrationContact->summary() : calibration::ContactSummary{};
    m_calibrationContact.reset();
    m_fitThread.reset(QThread::create([self, base, options, contact,
                                       recording = std::move(recording), out = m_fittedFolder]() {
        const auto rule = data::LabelRule::parse("rest=rest,move=move");
        // The signal check first (milliseconds): it is shown even when the fit fails.
        auto erd =
            calibration::computeErd(recording, *rule, base->preprocess().channelLabels, contact);
        QMetaObject::invokeMethod(
            self.data(),
            [self,
             checked = std::make_shared<const Result<calibration::ErdReport>>(std::move(erd))] {
                if (!self) {
                    return;
                }
                if (*checked) {
                    Q_EMIT self->calibrationSignalChecked(
                        std::make_shared<const calibration::ErdReport>(**checked));
                } else {
                    Q_EMIT self->logLine(
                        QStringLiteral("calibration signal check: %1")
                            .arg(QString::fromStdString(checked->error().message())));
                }
            },
            Qt::QueuedConnection);
        auto result = calibration::calibrateBundle(*base, recording, *rule, options, out);
        auto shared = std::make_shared<Result<calibration::CalibrationResult>>(std::move(result));
        QMetaObject::invokeMethod(
            self.data(),
            [self, shared] {
                if (self) {
                    self->onCalibrationDone(std::move(*shared));
                }
            },
            Qt::QueuedConnection);
    }));
    m_fitThread->setObjectName(QStringLiteral("calibration-fit"));
    m_fitThread->start();
}

void TherapySession::onCalibrationDone(Result<calibration::CalibrationResult> result) {
    if (m_fitThread) {
        m_fitThread->wait();
        m_fitThread.reset();
    }
    if (m_ended) {
        return;
    }
    if (!result) {
        Q_EMIT calibrationFailed(result.error());
        return;
    }
    m_fitted = std::move(*result);
    Q_EMIT calibrationFitted(std::make_shared<const calibration::CalibrationResult>(*m_fitted),
                             !m_plan.calibrationsInForce.empty());
}

bool TherapySession::saveCalibrationEegAgain() {
    if (!m_unsavedCalibrationEeg) {
        return true;
    }
    auto written =
        data::writeRecording(m_unsavedCalibrationEeg->recording, m_unsavedCalibrationEeg->file);
    if (!written) {
        Q_EMIT logLine(QStringLiteral("calibration EEG still not saved: %1")
                           .arg(QString::fromStdString(written.error().message())));
        return false;
    }
    Q_EMIT logLine(QStringLiteral("calibration EEG saved: %1")
                       .arg(QString::fromStdString(m_unsavedCalibrationEeg->file.string())));
    m_unsavedCalibrationEeg.reset();
    return true;
}

void TherapySession::dropUnrecordedFit() {
    const bool unrecorded = m_fitThread != nullptr || m_fitted.has_value();
    if (m_fitThread) {
        m_fitCancel->store(true);
        m_fitThread->wait(); // to the end of the candidate or fold under way
        m_fitThread.reset();
    }
    m_fitted.reset();
    std::error_code ec;
    if (unrecorded && !m_fittedFolder.empty() && std::filesystem::exists(m_fittedFolder, ec)) {
        std::filesystem::remove_all(m_fittedFolder, ec);
        Q_EMIT logLine(QStringLiteral("calibration not chosen: its bundle %1 was removed (the "
                                      "calibration EEG is kept)")
                           .arg(QString::fromStdString(m_fittedFolder.string())));
    }
    m_fittedFolder.clear();
}

TherapySession::InForce TherapySession::loadCalibrationInForce() {
    InForce out;
    for (std::size_t i = 0; i < m_plan.calibrationsInForce.size(); ++i) {
        const std::filesystem::path& path = m_plan.calibrationsInForce[i].bundle;
        const QString& accepted = m_plan.calibrationsInForce[i].bundleHash;
        auto bundle = model::ModelBundle::load(path);
        if (!bundle) {
            Q_EMIT logLine(QStringLiteral("the patient's calibration %1 cannot be used (%2)")
                               .arg(QString::fromStdString(path.string()),
                                    QString::fromStdString(bundle.error().message())));
            continue;
        }
        // The part hashes live in model.json: an edit of model.json itself (thresholds, the
        // recentring reference, a deleted calibration section) loads unless it is compared
        // with what was accepted.
        if (!accepted.isEmpty()) {
            if (const QString found = QString::fromStdString(bundle->fingerprint());
                found != accepted) {
                Q_EMIT logLine(QStringLiteral("the patient's calibration %1 cannot be used (its "
                                              "%2 changed after it was accepted: SHA-256 %3, "
                                              "accepted %4)")
                                   .arg(QString::fromStdString(path.string()),
                                        QString::fromUtf8(model::kModelFile), found, accepted));
                continue;
            }
        }
        out.path = path;
        out.bundle = std::make_unique<model::ModelBundle>(std::move(*bundle));
        out.newest = i == 0;
        if (out.newest) {
            out.why = QStringLiteral("the patient's calibration in force");
        } else {
            out.why = QStringLiteral("the patient's previous calibration (the newest cannot be "
                                     "used)");
            m_decoderNotice = {NoticeKind::CalibrationPassedOver,
                               QStringLiteral("decoding with an earlier calibration, %1: the "
                                              "newest cannot be used (see the log)")
                                   .arg(QString::fromStdString(path.string()))};
        }
        return out;
    }
    if (!m_plan.calibrationsInForce.empty()) {
        const QString line = QStringLiteral("none of the patient's %1 accepted calibration(s) "
                                            "can be used; decoding with the model bundle")
                                 .arg(m_plan.calibrationsInForce.size());
        Q_EMIT logLine(line);
        m_decoderNotice = {NoticeKind::NoCalibrationUsable, line};
    }
    return out;
}

void TherapySession::doSkipCalibration() {
    // A fitted result waits for its choice (Accept, Reject, Roll back), which is recorded.
    if (m_phase != SessionPhase::Calibration || m_fitThread || m_calibrationSchedule || m_fitted) {
        return;
    }
    InForce inForce = loadCalibrationInForce();
    std::unique_ptr<model::ModelBundle> bundle = std::move(inForce.bundle);
    if (!bundle) {
        auto base = model::ModelBundle::load(m_plan.baseBundle);
        if (!base) {
            Q_EMIT calibrationFailed(base.error());
            return;
        }
        bundle = std::make_unique<model::ModelBundle>(std::move(*base));
    }
    const QString why = QStringLiteral("calibration skipped: %1").arg(inForce.why);
    const QString folder = QString::fromStdString(bundle->folder().string());
    record(QStringLiteral("audit: calibration skipped"), [folder](RecordingSink& sink) {
        return sink.event(QStringLiteral("calibration-skipped"),
                          QJsonObject{{QStringLiteral("bundle"), folder}});
    });
    decodeWithAndStartTherapy(std::move(bundle), folder, why);
}

void TherapySession::decodeWithAndStartTherapy(std::unique_ptr<model::ModelBundle> bundle,
                                               const QString& shownPath, const QString& why) {
    // The decoder's preprocessing (ICA) and classifier change: a new runner on the new bundle.
    stopRunner();
    m_activeBundle = std::move(bundle);
    Q_EMIT decodingWith(shownPath, why);
    if (auto started = startRunner(); !started) {
        finishSession(true, QString::fromStdString(started.error().message()),
                      NoticeKind::HeadsetLost);
        return;
    }
    startTherapy();
}

void TherapySession::doFinishCalibration(CalibrationChoice choice) {
    if (m_phase != SessionPhase::Calibration || !m_fitted) {
        return;
    }
    std::filesystem::path chosen = m_plan.baseBundle;
    QString why = QStringLiteral("calibration rejected: the model bundle");
    if (choice == CalibrationChoice::Accept) {
        chosen = m_fitted->bundle;
        why = QStringLiteral("calibration accepted");
    }
    InForce previous;
    if (choice == CalibrationChoice::RollBack) {
        previous = loadCalibrationInForce();
        if (previous.bundle) {
            chosen = previous.path;
            why = QStringLiteral("rolled back to the previous calibration");
        } else {
            why = QStringLiteral("rolled back: no previous calibration can be used, the model "
                                 "bundle");
        }
    }
    auto bundle = previous.bundle ? Result<model::ModelBundle>(std::move(*previous.bundle))
                                  : model::ModelBundle::load(chosen);
    if (!bundle) {
        // Nothing is recorded: no calibration row may point at a bundle that does not load.
        Q_EMIT calibrationFailed(bundle.error());
        return;
    }
    const QString bundlePath = QString::fromStdString(m_fitted->bundle.string());
    (void)saveCalibrationEegAgain(); // once more before the choice is recorded; else at the end
    if (m_sink && m_recordsBegun) {
        CalibrationRecordData c;
        c.trials = m_fitted->trialsRest + m_fitted->trialsMove;
        c.accuracy = m_fitted->calibratedAccuracy.value;
        c.accuracyLow = m_fitted->calibratedAccuracy.low;
        c.accuracyHigh = m_fitted->calibratedAccuracy.high;
        c.baseAccuracy = m_fitted->baseAccuracy.value;
        c.baseAccuracyLow = m_fitted->baseAccuracy.low;
        c.baseAccuracyHigh = m_fitted->baseAccuracy.high;
        c.icaComponentsRemoved = m_fitted->icaComponentsRemoved;
        c.accepted = choice == CalibrationChoice::Accept;
        c.bundlePath = bundlePath;
        c.decoder = QString::fromStdString(m_fitted->chosen);
        // Accepted: the bytes that decode from now on; otherwise what was fitted.
        c.bundleHash = c.accepted ? QString::fromStdString(bundle->fingerprint())
                                  : fingerprintOf(m_fitted->bundle);
        record(QStringLiteral("calibration"),
               [c](RecordingSink& sink) { return sink.calibration(c); });
    }
    m_fitted.reset();
    decodeWithAndStartTherapy(std::make_unique<model::ModelBundle>(std::move(*bundle)),
                              QString::fromStdString(chosen.string()), why);
}

// ---- Therapy ---------------------------------------------------------------------------------

double assistMoveCueSec(const exo::HandLimits& limits,
                        const exo::AssistAsNeededMode::Config& assist, double cueSec) {
    const double needed =
        assist.timeoutSec + exo::AssistAsNeededMode(limits, assist).closeSeconds() + assist.holdSec;
    return needed > cueSec ? std::ceil(needed * 10.0) / 10.0 : cueSec;
}

void TherapySession::startTherapy() {
    CueScheduleConfig config;
    const int trials = std::max(1, m_plan.trials);
    config.moveTrials = (trials + 1) / 2;
    config.restTrials = trials / 2;
    config.getReadySec = m_plan.getReadySec;
    config.cueSec = m_plan.cueSec;
    config.restCueSec = m_plan.restCueSec;
    if (m_plan.mode == TherapyMode::AssistAsNeeded && m_limits) {
        const double moveCueSec = assistMoveCueSec(*m_limits, m_plan.assist, config.cueSec);
        if (moveCueSec > config.cueSec) {
            if (config.restCueSec <= 0.0) {
                config.restCueSec = config.cueSec;
            }
            config.cueSec = moveCueSec;
            Q_EMIT logLine(QStringLiteral("assist as needed: move cues last %1 s (%2 s for the "
                                          "patient, then the assisted close and a %3 s hold)")
                               .arg(config.cueSec, 0, 'f', 1)
                               .arg(m_plan.assist.timeoutSec, 0, 'f', 1)
                               .arg(m_plan.assist.holdSec, 0, 'f', 1));
        }
    }
    // Passive assist alternates: the device closes, then opens, the hand.
    config.alternate = m_plan.alternateCues || m_plan.mode == TherapyMode::Passive;
    config.seed = m_plan.seed != 0
                      ? m_plan.seed + 1
                      : static_cast<std::uint64_t>(QDateTime::currentMSecsSinceEpoch());
    auto schedule = CueSchedule::create(config);
    if (!schedule) {
        finishSession(true, QString::fromStdString(schedule.error().message()), std::nullopt);
        return;
    }
    m_schedule = std::move(*schedule);
    if (m_limits) {
        m_active.emplace(*m_limits, m_plan.active);
        m_assist.emplace(*m_limits, m_plan.assist);
    }
    m_therapyStartSec = streamSec();
    m_lastUsableSec = m_therapyStartSec;
    m_trial = -1;
    m_paused = false;
    setPhase(SessionPhase::Therapy);
    if (m_decoderNotice) {
        // Said now, on the therapy screen, where the therapist looks when the decoding begins.
        raise(m_decoderNotice->first, m_decoderNotice->second, 0, false);
        m_decoderNotice.reset();
    }
    Q_EMIT logLine(QStringLiteral("therapy: %1, %2 trials")
                       .arg(QLatin1String(modeKey(m_plan.mode)))
                       .arg(m_schedule->trialCount()));
    if (m_hand.readiness != HandReadiness::Ready) {
        doPause(m_hand.readiness == HandReadiness::Disconnected ? NoticeKind::HandLost
                                                                : NoticeKind::HandFault);
    }
    therapyTick();
}

void TherapySession::beginTrial(const CueStep& step) {
    const double now = streamSec();
    m_trial = step.trial;
    m_trialIsMove = step.cue == Cue::Move;
    storeTrial(m_tracker.begin(step.cue, now)); // ends the previous trial at this onset
    // The clock time of the cue itself: stream seconds stand still while a stopped headset is
    // restarted, so "stream start + onset" would date every later trial too early.
    m_trialOnsetUtc = QDateTime::currentDateTimeUtc();
    if (m_cueSignal) {
        m_cueSignal->notify();
    }
    setSimulatedIntent(m_trialIsMove);
    m_lastUsableSec = now;
    Q_EMIT logLine(QStringLiteral("cue %1/%2: %3")
                       .arg(step.trial + 1)
                       .arg(m_schedule->trialCount())
                       .arg(m_trialIsMove ? QStringLiteral("IMAGINE CLOSING THE HAND")
                                          : QStringLiteral("rest")));
    if (!m_limits || m_hand.readiness != HandReadiness::Ready) {
        return;
    }
    if (m_plan.mode == TherapyMode::Passive) {
        // Passive assist: the device moves the hand with the cue, slowly.
        const double grip = m_trialIsMove ? m_plan.passiveGripPercent : 0.0;
        m_commandedPose = m_trialIsMove ? exo::HandPose::Closed : exo::HandPose::Open;
        sendTargets(exo::makeCommand(*m_limits, grip, m_plan.passiveSpeedDps),
                    m_trialIsMove ? QStringLiteral("passive-close")
                                  : QStringLiteral("passive-open"));
        return;
    }
    if (!m_trialIsMove) {
        // Every rest cue starts with an open hand.
        if (m_commandedPose == exo::HandPose::Closed) {
            relaxHand();
        }
        m_active.emplace(*m_limits, m_plan.active);
        m_assist.emplace(*m_limits, m_plan.assist);
        return;
    }
    if (m_plan.mode == TherapyMode::AssistAsNeeded && m_assist) {
        if (m_assist->phase() != exo::AssistAsNeededMode::Phase::WaitingForCue) {
            // A move cue right after a move cue: the last trial's assisted movement is cut short,
            // and this trial starts again from an open hand with the whole wait of its own.
            if (m_commandedPose == exo::HandPose::Closed) {
                relaxHand();
            }
            m_assist.emplace(*m_limits, m_plan.assist);
        }
        m_assist->cue(streamNs(now));
    }
}

void TherapySession::finishTrial() {
    storeTrial(m_tracker.end(streamSec()));
}

void TherapySession::storeTrial(const std::optional<TrialResult>& result) {
    if (!result) {
        return;
    }
    if (m_sink && m_recordsBegun) {
        TrialRecordData data = toTrialRecordData(
            *result, m_streamStartUtc.isValid() ? m_streamStartUtc : m_startedUtc);
        if (m_trialOnsetUtc.isValid()) {
            data.onsetAt = m_trialOnsetUtc;
        }
        record(
            QStringLiteral("trial %1").arg(result->index),
            [data](RecordingSink& sink) { return sink.trial(data); }, WriteKind::Trial);
    }
    Q_EMIT logLine(
        QStringLiteral("trial %1 (%2): decoded %3 %4, mean p=%5")
            .arg(result->index)
            .arg(QLatin1String(toString(result->cue)))
            .arg(result->decodedMove ? QStringLiteral("move") : QStringLiteral("rest"))
            .arg(result->usableDecisions == 0
                     ? QStringLiteral("no usable decision")
                     : (result->correct ? QStringLiteral("correct") : QStringLiteral("wrong")))
            .arg(result->meanProbability, 0, 'f', 2));
    Q_EMIT trialFinished(*result, static_cast<int>(m_tracker.results().size()),
                         m_schedule ? m_schedule->trialCount() : 0);
}

void TherapySession::therapyTick() {
    if (!m_schedule || m_ended) {
        return;
    }
    const double now = streamSec();
    const CueStep step = m_schedule->at(now - m_therapyStartSec);
    if (!m_paused && m_plan.mode == TherapyMode::AssistAsNeeded && m_assist &&
        m_hand.readiness == HandReadiness::Ready) {
        if (auto command = m_assist->update(streamNs(now))) {
            sendAssistCommand(*command, now, 0);
        }
    }
    openWithoutDecision();
    if (m_paused) {
        return;
    }
    if (step.phase == CueStep::Phase::Cue && step.trial != m_trial) {
        beginTrial(step);
    }
    emitCue(step, false, m_schedule->trialCount());
    if (step.phase == CueStep::Phase::Finished) {
        finishTrial();
        finishSession(false, {}, std::nullopt);
    }
}

void TherapySession::openWithoutDecision() {
    const double now = streamSec();
    if (!m_paused && armedMode() && m_commandedPose == exo::HandPose::Closed &&
        now - m_lastUsableSec > m_plan.openWithoutDecisionSec) {
        // No usable decision (gated windows: EMG, a lost electrode): the hand does not stay
        // closed on a signal nobody can read.
        relaxHand();
        recordExo(
            QStringLiteral("open-no-decision"),
            QStringLiteral("%1 s without a usable decision").arg(now - m_lastUsableSec, 0, 'f', 1));
        if (m_limits) {
            m_active.emplace(*m_limits, m_plan.active);
            m_assist.emplace(*m_limits, m_plan.assist);
        }
        m_lastUsableSec = now;
    }
}

void TherapySession::doPause(std::optional<NoticeKind> cause) {
    if (m_phase != SessionPhase::Therapy || !m_schedule || m_ended) {
        return;
    }
    if (m_paused) {
        if (cause && !m_pauseCause) {
            m_pauseCause = cause; // a fault during a therapist's pause: the timeout applies
            m_pausedAtNs = nowNs();
        }
        return;
    }
    m_schedule->pause(streamSec() - m_therapyStartSec);
    m_tracker.discard(); // the interrupted trial is repeated from its start
    m_trial = -1;
    setSimulatedIntent(false);
    relaxHand();
    if (m_limits) {
        m_active.emplace(*m_limits, m_plan.active);
        m_assist.emplace(*m_limits, m_plan.assist);
    }
    m_paused = true;
    m_pauseCause = cause;
    m_pausedAtNs = nowNs();
    recordExo(QStringLiteral("pause"),
              cause ? QString::fromLatin1(pauseCauseKey(*cause)) : QStringLiteral("therapist"));
    Q_EMIT pausedChanged(true);
    CueStep step;
    step.phase = CueStep::Phase::GetReady;
    emitCue(step, false, m_schedule->trialCount());
}

void TherapySession::doResume() {
    if (m_phase != SessionPhase::Therapy || !m_schedule || !m_paused || m_ended) {
        return;
    }
    if (m_hand.readiness != HandReadiness::Ready) {
        const QString why = QStringLiteral("the hand is not ready (%1): it cannot resume")
                                .arg(faultNames(m_hand.faults));
        recordExo(QStringLiteral("resume-refused"), why);
        raise(m_hand.readiness == HandReadiness::Disconnected ? NoticeKind::HandLost
                                                              : NoticeKind::HandFault,
              why, m_hand.faults, true);
        return;
    }
    if (m_headsetLost || !m_runner) {
        stopRunner();
        if (auto started = startRunner(); !started) {
            raise(NoticeKind::HeadsetLost, QString::fromStdString(started.error().message()), 0,
                  true);
            return;
        }
    }
    if (m_sink && m_recordsBegun && !m_recordsChecked &&
        (m_pauseCause == NoticeKind::RecordsFailed || !m_unsaved.empty())) {
        // Nothing moves for a session that cannot record it: the unsaved writes are written
        // again and the lease renewed first; the therapy resumes when both reached the records
        // (pollWrites()), and stays paused, saying why, when they did not.
        if (!m_checkingRecords) {
            m_checkingRecords = true;
            retryUnsavedWrites();
            recordOnce(m_sink->renewLease(), QStringLiteral("records check"),
                       WriteKind::RecordsCheck);
            Q_EMIT logLine(QStringLiteral("resume: checking the records first"));
        }
        return;
    }
    m_recordsChecked = false;
    retryUnsavedWrites();
    m_schedule->resume(streamSec() - m_therapyStartSec);
    m_paused = false;
    m_pauseCause.reset();
    m_lastUsableSec = streamSec();
    recordExo(QStringLiteral("resume"), {});
    Q_EMIT pausedChanged(false);
    therapyTick();
}

void TherapySession::holdCues(double fromStreamSec, const QString& why, double stalledSec) {
    const double now = streamSec();
    bool held = false;
    if (m_calibrationSchedule && !m_fitThread) {
        const double from = std::max(m_calibrationStartSec, fromStreamSec);
        holdSchedule(*m_calibrationSchedule, from - m_calibrationStartSec,
                     now - m_calibrationStartSec);
        // Cues not seen to their end are repeated with a new onset: their events go. (The
        // recording's clock and the schedule's start at the same sample.)
        const double fromRecordingSec = from - m_calibrationStartSec;
        while (!m_calibrationEvents.empty() &&
               m_calibrationEvents.back().onsetSec + m_calibrationEvents.back().durationSec >
                   fromRecordingSec) {
            m_calibrationEvents.pop_back();
        }
        m_calibrationTrial = -1;
        held = true;
    }
    if (m_phase == SessionPhase::Therapy && m_schedule && !m_paused) {
        holdSchedule(*m_schedule, std::max(m_therapyStartSec, fromStreamSec) - m_therapyStartSec,
                     now - m_therapyStartSec);
        m_tracker.discard();
        m_trial = -1;
        held = true;
    }
    if (held && !why.isEmpty()) {
        const double seconds = stalledSec;
        record(QStringLiteral("audit: display stall"), [seconds, why](RecordingSink& sink) {
            return sink.event(
                QStringLiteral("display-stall"),
                QJsonObject{{QStringLiteral("seconds"), seconds}, {QStringLiteral("why"), why}});
        });
        raise(NoticeKind::DisplayStall, QStringLiteral("%1 for %2 s; the cue under way is repeated")
                                            .arg(why)
                                            .arg(seconds, 0, 'f', 1));
    }
}

bool TherapySession::watchDisplay(std::int64_t now) {
    if (!(m_plan.displayWatchdogSec > 0.0)) {
        return false;
    }
    const bool cueing = (m_calibrationSchedule && !m_fitThread) ||
                        (m_phase == SessionPhase::Therapy && m_schedule && !m_paused);
    std::int64_t last = m_displayAliveNs.load(std::memory_order_relaxed);
    if (last == 0) {
        last = now;
        m_displayAliveNs.store(now, std::memory_order_relaxed);
    }
    const double silentSec = static_cast<double>(now - last) / 1e9;
    if (last != m_displayAliveSeenNs) {
        // The stream time at the first tick that saw this frame: a stall is held from it, not
        // from now minus the silence (the EEG may have stopped coming in too).
        m_displayAliveSeenNs = last;
        m_displayAliveStreamSec = streamSec();
    }
    if (!m_displayStalled) {
        if (cueing && silentSec > m_plan.displayWatchdogSec) {
            // The patient has not seen the screen change since `last`: no cue advances.
            m_displayStalled = true;
            m_displayStallFromSec = m_displayAliveStreamSec;
            m_displayStallStartNs = last;
            Q_EMIT logLine(QStringLiteral("the display did not update for %1 s: cues held")
                               .arg(silentSec, 0, 'f', 1));
        }
        return m_displayStalled;
    }
    if (silentSec <= m_plan.displayWatchdogSec) {
        m_displayStalled = false;
        holdCues(m_displayStallFromSec, QStringLiteral("the screen did not update"),
                 static_cast<double>(now - m_displayStallStartNs) / 1e9);
        return false;
    }
    return true;
}

// ---- Tick, records, end ----------------------------------------------------------------------

void TherapySession::tick() {
    if (m_ended) {
        return;
    }
    const std::int64_t now = nowNs();
    const double gapSec = static_cast<double>(now - m_lastTickNs) / 1e9;
    m_lastTickNs = now;
    if (gapSec > kStallSec) {
        // This thread did not run: no cue was shown since its last tick. That tick's stream
        // time, not now minus the gap: the headset's samples need not have come in meanwhile
        // (a frozen process makes none), and a start before the cue under way would repeat a
        // cue that was already scored and stored.
        holdCues(m_lastTickStreamSec, QStringLiteral("the session did not run"), gapSec);
        m_catchUpUntilNs = now + static_cast<std::int64_t>((gapSec + kCatchUpSec) * 1e9);
    } else if (now < m_catchUpUntilNs &&
               streamSec() - m_lastTickStreamSec > gapSec + kCatchUpBlockSec) {
        // When the whole station stood still, the EEG of that time comes in afterwards, faster
        // than real time (the headset's buffer; a simulated one catches up): the patient saw
        // no cue over it either, so the cue under way waits for it too.
        holdCues(m_lastTickStreamSec, {}, 0.0);
    }
    m_lastTickStreamSec = streamSec();
    pollWrites();
    if (m_ended) {
        return; // the records were taken over
    }
    if (m_sink && m_recordsBegun &&
        now - m_lastLeaseNs >= static_cast<std::int64_t>(m_plan.leaseRenewMs) * 1'000'000) {
        m_lastLeaseNs = now;
        recordOnce(m_sink->renewLease(), QStringLiteral("lease"), WriteKind::Lease);
    }
    if (m_staleDecisions > m_staleReported) {
        const auto fresh = m_staleDecisions - m_staleReported;
        m_staleReported = m_staleDecisions;
        recordExo(QStringLiteral("stale-decisions"),
                  QStringLiteral("%1 decisions older than %2 ms dropped")
                      .arg(fresh)
                      .arg(m_plan.maxDecisionAgeMs));
        Q_EMIT logLine(QStringLiteral("%1 decisions older than %2 ms did not reach the hand")
                           .arg(fresh)
                           .arg(m_plan.maxDecisionAgeMs));
    }
    if (m_paused && m_pauseCause &&
        static_cast<double>(now - m_pausedAtNs) / 1e9 > m_plan.faultPauseTimeoutSec) {
        finishSession(true,
                      QStringLiteral("paused by a fault for longer than %1 s")
                          .arg(m_plan.faultPauseTimeoutSec),
                      NoticeKind::PauseTimeout);
        return;
    }
    if (watchDisplay(now)) {
        // The screen is frozen: the cues wait for it; the hand's own rules do not.
        if (m_phase == SessionPhase::Therapy && m_schedule) {
            openWithoutDecision();
        }
        return;
    }
    if (m_phase == SessionPhase::Calibration) {
        calibrationTick();
    } else if (m_phase == SessionPhase::Therapy) {
        therapyTick();
    }
}

void TherapySession::record(const QString& what, SinkWrite write, WriteKind kind) {
    if (!m_sink || !m_recordsBegun) {
        return;
    }
    auto future = write(*m_sink);
    m_writes.push_back(PendingWrite{std::move(future), what, kind, std::move(write)});
}

void TherapySession::recordOnce(std::future<Result<void>> future, const QString& what,
                                WriteKind kind) {
    if (future.valid()) {
        m_writes.push_back(PendingWrite{std::move(future), what, kind, {}});
    }
}

void TherapySession::retryUnsavedWrites() {
    if (!m_sink || !m_recordsBegun || m_unsaved.empty()) {
        return;
    }
    Q_EMIT logLine(QStringLiteral("writing %1 unsaved record(s) again").arg(m_unsaved.size()));
    for (auto& unsaved : std::exchange(m_unsaved, {})) {
        record(unsaved.what, std::move(unsaved.write), unsaved.kind);
    }
}

void TherapySession::recordExo(const QString& kind, const QString& detail) {
    // Dated when it happened, also when it is written again after a records fault.
    record(QStringLiteral("hand event %1").arg(kind),
           [kind, detail, at = QDateTime::currentDateTimeUtc()](RecordingSink& sink) {
               return sink.exoEvent(kind, detail, at);
           });
}

void TherapySession::pollWrites() {
    std::vector<QString> failures; // "what: why"
    std::vector<QString> failedWhats;
    bool leaseLost = false;
    bool recordsAnswered = false; // the check a resume after a records failure waits for
    for (auto it = m_writes.begin(); it != m_writes.end();) {
        if (it->future.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
            ++it;
            continue;
        }
        auto result = it->future.get();
        if (it->kind == WriteKind::RecordsCheck) {
            m_checkingRecords = false;
            recordsAnswered = result.has_value();
            if (!result) {
                recordExo(QStringLiteral("resume-refused"),
                          QStringLiteral("the records cannot be saved: %1")
                              .arg(QString::fromStdString(result.error().message())));
            }
        }
        const bool renewal = it->kind == WriteKind::Lease || it->kind == WriteKind::RecordsCheck;
        if (result) {
            m_trialsStored += it->kind == WriteKind::Trial ? 1 : 0;
            m_endRecorded = m_endRecorded || it->kind == WriteKind::SessionEnd;
        } else {
            if (it->again) {
                m_unsaved.push_back(UnsavedWrite{it->what, it->kind, std::move(it->again)});
            } else if (!renewal) {
                ++m_failedWrites; // a renewal that failed loses nothing once the next succeeds
            }
            // Only a lease that another program took is "taken over"; a renewal that failed
            // because the disk is full or the file is locked is a records failure like any other.
            leaseLost = leaseLost || (renewal && result.error().code == ErrorCode::Safety);
            failures.push_back(QStringLiteral("%1: %2").arg(
                it->what, QString::fromStdString(result.error().message())));
            failedWhats.push_back(it->what);
        }
        it = m_writes.erase(it);
    }
    if (leaseLost) {
        // Another program answers for these records now (it ended or took over this session):
        // a therapy resumed here would move the hand for a session nobody records. It ends.
        raise(NoticeKind::LeaseLost, QStringLiteral("not saved: %1").arg(failures.front()));
        finishSession(true,
                      QStringLiteral("another program took over this session's records (%1)")
                          .arg(failures.front()),
                      NoticeKind::LeaseLost);
        return;
    }
    if (!failures.empty()) {
        m_recordsChecked = false; // a resume asks the records again
        // The first failure says why; the others that failed at the same time are named.
        QString detail = QStringLiteral("not saved: %1").arg(failures.front());
        if (failedWhats.size() > 1) {
            detail += QStringLiteral(" (also not saved: %1)")
                          .arg(QStringList(failedWhats.begin() + 1, failedWhats.end())
                                   .join(QStringLiteral(", ")));
        }
        raise(NoticeKind::RecordsFailed, detail, 0, true);
    } else if (recordsAnswered && m_paused) {
        m_recordsChecked = true; // everything written again reached the records
        doResume();
    }
}

void TherapySession::doEmergencyStop() {
    if (m_ended) {
        return;
    }
    recordExo(QStringLiteral("estop"), QStringLiteral("STOP pressed"));
    m_stopPressed = true;
    finishSession(true, QStringLiteral("STOP pressed"), std::nullopt);
}

void TherapySession::finishSession(bool interrupted, const QString& reason,
                                   std::optional<NoticeKind> cause) {
    if (m_ended) {
        return;
    }
    m_ended = true;
    m_endedFlag.store(true);
    m_tick.stop();
    m_calibrationSchedule.reset();
    if (interrupted) {
        m_tracker.discard(); // the running trial is incomplete and not stored
    }
    setSimulatedIntent(false);
    stopHandLink();
    stopRunner();
    dropUnrecordedFit();
    if (!saveCalibrationEegAgain()) {
        ++m_failedWrites; // the calibration's raw EEG is lost: counted, never shown as saved
        std::error_code ec;
        std::filesystem::remove(m_unsavedCalibrationEeg->file, ec); // no half-written file
        m_unsavedCalibrationEeg.reset();
    }
    const SessionEnd how = !interrupted    ? SessionEnd::Completed
                           : m_stopPressed ? SessionEnd::Stopped
                                           : m_endAs.value_or(SessionEnd::Fault);
    if (m_sink && m_recordsBegun) {
        pollWrites(); // the failures known so far are written again before the end
        retryUnsavedWrites();
        recordOnce(m_sink->finish(how), QStringLiteral("session end"), WriteKind::SessionEnd);
    }
    // Every write is waited for, so that the summary says what was not saved.
    const auto deadline = std::chrono::steady_clock::now() + kFinalWriteWait;
    for (auto& write : m_writes) {
        write.future.wait_until(deadline); // not ready by then: counted as not saved below
    }
    pollWrites();
    SessionOutcome outcome;
    outcome.interrupted = interrupted;
    outcome.end = how;
    outcome.reason = reason;
    outcome.cause = cause;
    outcome.stopPressed = m_stopPressed;
    outcome.results = m_tracker.results();
    outcome.trialsStored = m_trialsStored;
    outcome.trialsNotStored = m_sink ? static_cast<int>(outcome.results.size()) - m_trialsStored
                                     : static_cast<int>(outcome.results.size());
    outcome.failedWrites =
        m_failedWrites + static_cast<int>(m_unsaved.size()) + static_cast<int>(m_writes.size());
    outcome.endRecorded = m_endRecorded;
    outcome.durationSec = static_cast<double>(nowNs() - m_startedNs) / 1e9;
    outcome.truePositiveRate = m_tracker.truePositiveRate();
    outcome.falsePositiveRate = m_tracker.falsePositiveRate();
    outcome.staleDecisions = m_staleDecisions;
    outcome.latency = m_decisionLatency.summary();
    outcome.sampleToCommand = m_sampleToCommand.summary();
    outcome.decisions = m_decisionsTotal;
    outcome.ringOverruns = m_overruns;
    m_writes.clear();
    qCInfo(lcTherapy) << "session ended" << (interrupted ? "(interrupted:" : "(completed") << reason
                      << ")" << outcome.results.size() << "trials";
    setPhase(SessionPhase::Ended);
    Q_EMIT ended(outcome);
}

void TherapySession::stopHandLink() {
    ExoController* exo = nullptr;
    {
        std::lock_guard lock(m_exoMutex);
        exo = m_exo;
        m_exo = nullptr;
    }
    if (exo == nullptr) {
        return;
    }
    // Idle relaxes the hand (or it stays e-stopped); heartbeats stop; no reconnect revives the
    // session: the controller is gone. Whatever was posted to it before (an ESTOP) runs first.
    exo->disconnect(this);
    QMetaObject::invokeMethod(
        exo,
        [exo] {
            exo->stop();
            delete exo;
        },
        Qt::BlockingQueuedConnection);
    m_linkThread->quit();
    m_linkThread->wait();
    m_linkThread.reset();
    m_connected = false;
}

// ---- Thread ----------------------------------------------------------------------------------

TherapySessionThread::TherapySessionThread(SessionPlan plan, SessionDevices devices,
                                           std::shared_ptr<RecordingSink> sink,
                                           TherapySession::Clock clock)
    : m_thread(std::make_unique<QThread>()) {
    m_thread->setObjectName(QStringLiteral("session"));
    m_session =
        new TherapySession(std::move(plan), std::move(devices), std::move(sink), std::move(clock));
    m_session->moveToThread(m_thread.get());
    m_thread->start();
}

TherapySessionThread::~TherapySessionThread() {
    // The session ends (hand idle, records closed) and is destroyed on its own thread.
    TherapySession* session = m_session;
    QMetaObject::invokeMethod(
        session, [session] { delete session; }, Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
}

} // namespace neurohand::engine::session
