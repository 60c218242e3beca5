// SPDX-License-Identifier: GPL-3.0-or-later
#include "demo_controller.h"

#include <neurohand/engine/devices/simulated_exo.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/live_session_page.h>

#include <QLoggingCategory>

#include <algorithm>
#include <chrono>

Q_LOGGING_CATEGORY(lcDemo, "neurohand.demo")

namespace neurohand::app {

using namespace neurohand::engine;

namespace {

constexpr int kCueMs = 4000;

std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

DemoController::DemoController(model::ModelBundle bundle, ui::LiveSessionPage* page,
                               QObject* parent)
    : QObject(parent)
    , m_bundle(std::move(bundle))
    , m_page(page) {
    m_cueTimer.setInterval(kCueMs);
    connect(&m_cueTimer, &QTimer::timeout, this, &DemoController::nextCue);
    // The hand drawn from the (simulated) device's own status: what the servos really do.
    m_statusTimer.setInterval(50);
    connect(&m_statusTimer, &QTimer::timeout, this, [this] {
        if (m_exo && m_exo->lastStatus()) {
            std::array<double, 5> angles{};
            for (std::size_t i = 0; i < angles.size(); ++i) {
                angles[i] = m_exo->lastStatus()->anglesDeci[i] / 10.0;
            }
            m_page->setFingerAngles(angles);
        }
    });
    connect(m_page, &ui::LiveSessionPage::stopRequested, this, &DemoController::emergencyStop);
    connect(m_page, &ui::LiveSessionPage::startRequested, this, &DemoController::restart);
    m_page->setThresholds(DecisionPolicyConfig{}.onThreshold, DecisionPolicyConfig{}.offThreshold);
}

DemoController::~DemoController() {
    if (m_runner != nullptr) {
        QMetaObject::invokeMethod(m_runner, &SessionRunner::stop, Qt::BlockingQueuedConnection);
    }
    if (m_exo) {
        m_exo->stop(); // idle: the hand relaxes
    }
}

Result<void> DemoController::start() {
    m_exo = std::make_unique<ExoController>(std::make_unique<SimulatedExoLink>());
    connect(m_exo.get(), &ExoController::connected, this, [this](const exo::DeviceInfo& info) {
        m_limits = exo::HandLimits::fromDeviceInfo(info);
        m_active.emplace(*m_limits, exo::ActiveMode::Config{});
        (void)m_exo->setMode(exo::DeviceMode::Active);
        m_page->hand()->setMaxAngle(120.0);
        m_statusTimer.start();
        startHeadset();
    });
    connect(m_exo.get(), &ExoController::disconnected, this, [this](const QString& reason) {
        m_page->setStatus(tr("Exoskeleton disconnected: %1").arg(reason));
    });
    return m_exo->start();
}

void DemoController::startHeadset() {
    auto headset = std::make_unique<SimulatedHeadset>();
    m_headset = headset.get();
    const SourceInfo info = headset->info();
    auto decoder = DecoderEngine::create(m_bundle.preprocess(), info, makeBundleScorer(m_bundle),
                                         DecoderConfig{});
    if (!decoder) {
        m_page->setStatus(QString::fromStdString(decoder.error().message()));
        return;
    }
    m_engineThread.reset(new QThread);
    m_engineThread->setObjectName(QStringLiteral("engine"));
    m_runner = new SessionRunner(std::move(headset), std::move(*decoder));
    m_runner->moveToThread(m_engineThread.get());
    connect(m_engineThread.get(), &QThread::finished, m_runner, &QObject::deleteLater);
    connect(m_runner, &SessionRunner::tracesReady, this,
            [this](const SampleMatrix& samples, double) { m_page->appendTraces(samples); });
    connect(m_runner, &SessionRunner::rawReady, this,
            [this, labels = info.channelLabels](const SampleMatrix&,
                                                const std::vector<ContactQuality>& contact) {
                m_page->setContactQuality(labels, contact);
            });
    connect(m_runner, &SessionRunner::decisionReady, this, &DemoController::onDecision);
    connect(m_runner, &SessionRunner::sourceFailed, this, [this](const Error& e) {
        m_page->setStatus(tr("Headset failed: %1").arg(QString::fromStdString(e.message())));
        if (m_exo->isConnected() && m_limits) {
            (void)m_exo->setTargets(exo::makeCommand(*m_limits, 0.0, m_limits->relaxSpeedDps));
        }
    });
    m_page->setChannels(m_bundle.preprocess().channelLabels, m_bundle.preprocess().targetRateHz);
    m_engineThread->start();
    QMetaObject::invokeMethod(m_runner, &SessionRunner::start, Qt::QueuedConnection);
    m_clock.start();
    m_page->setCue(tr("Get ready"), false);
    QTimer::singleShot(2000, this, [this] {
        nextCue();
        m_cueTimer.start();
    });
}

void DemoController::nextCue() {
    if (m_stopped) {
        return;
    }
    const double now = static_cast<double>(m_clock.elapsed()) / 1000.0;
    m_tracker.begin(m_nextCue, now);
    const auto& results = m_tracker.results();
    m_page->setTrialCount(
        static_cast<int>(results.size()),
        static_cast<int>(std::count_if(results.begin(), results.end(),
                                       [](const TrialResult& r) { return r.correct; })));
    const bool move = m_nextCue == Cue::Move;
    m_headset->setIntent(move); // the simulated patient follows the cue
    m_page->setCue(move ? tr("Imagine closing your hand") : tr("Rest"), move);
    m_nextCue = move ? Cue::Rest : Cue::Move;
}

void DemoController::onDecision(const WindowDecision& d) {
    const double now = static_cast<double>(m_clock.elapsed()) / 1000.0;
    m_tracker.add(d, now);
    m_page->appendProbability(now, d.decision.probability, d.decision.move);
    QString gates;
    for (const auto& g : d.decision.gateReasons) {
        gates += QStringLiteral(" [%1]").arg(QString::fromStdString(g));
    }
    m_page->setStatus(tr("Decision: %1  p=%2  latency %3 ms%4")
                          .arg(d.decision.move ? tr("move") : tr("rest"))
                          .arg(d.decision.probability, 0, 'f', 2)
                          .arg(d.latencyMs, 0, 'f', 1)
                          .arg(gates));
    if (!m_stopped && m_active && m_exo->isConnected()) {
        if (auto command = m_active->onDecision(d.decision, steadyNowNs())) {
            if (auto sent = m_exo->setTargets(*command); !sent) {
                qCWarning(lcDemo) << "hand command refused:" << sent.error().message().c_str();
            }
        }
    }
}

void DemoController::emergencyStop() {
    m_stopped = true;
    m_cueTimer.stop();
    if (m_exo) {
        (void)m_exo->emergencyStop();
    }
    m_page->setStopped(true);
    m_page->setCue(tr("Stopped"), false);
    qCWarning(lcDemo) << "STOP pressed: e-stop sent";
}

void DemoController::restart() {
    if (!m_exo || !m_stopped) {
        return;
    }
    (void)m_exo->clearEmergencyStop();
    (void)m_exo->setMode(exo::DeviceMode::Active);
    m_stopped = false;
    m_page->setStopped(false);
    nextCue();
    m_cueTimer.start();
}

} // namespace neurohand::app
