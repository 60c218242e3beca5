// SPDX-License-Identifier: GPL-3.0-or-later
#include "hand_test.h"

#include <neurohand/engine/devices/serial_exo_link.h>
#include <neurohand/engine/devices/simulated_exo.h>

#include <algorithm>
#include <cstdlib>

namespace neurohand::app {

using namespace neurohand::engine;

namespace {
constexpr std::uint16_t kToleranceDeci = 30; ///< 3°: "reached" for the test
} // namespace

HandTest::HandTest(QString port, Options options, QObject* parent)
    : QObject(parent)
    , m_port(std::move(port))
    , m_options(options) {
    m_timeout.setSingleShot(true);
    m_timeout.setInterval(m_options.timeoutMs);
    connect(&m_timeout, &QTimer::timeout, this, [this] {
        finish(false, tr("The hand did not finish the movement within %1 s.")
                          .arg(m_options.timeoutMs / 1000));
    });
    m_poll.setInterval(100);
    connect(&m_poll, &QTimer::timeout, this, [this] {
        if (m_exo && m_exo->isConnected()) {
            (void)m_exo->requestStatus();
        }
    });
}

HandTest::~HandTest() {
    if (m_exo) {
        m_exo->stop();
    }
}

void HandTest::start() {
    std::unique_ptr<ExoLink> link;
    if (m_port.isEmpty() || m_port == QLatin1String("simulated")) {
        link = std::make_unique<SimulatedExoLink>();
    } else {
        link = std::make_unique<SerialExoLink>(m_port, 115200);
    }
    m_exo = std::make_unique<ExoController>(std::move(link));
    connect(m_exo.get(), &ExoController::connected, this, &HandTest::onConnected);
    connect(m_exo.get(), &ExoController::statusReceived, this, &HandTest::onStatus);
    connect(m_exo.get(), &ExoController::connectionFailed, this, [this](const Error& e) {
        finish(false, tr("No exoskeleton answered on %1: %2")
                          .arg(m_port, QString::fromStdString(e.message())));
    });
    connect(m_exo.get(), &ExoController::disconnected, this, [this](const QString& reason) {
        finish(false, tr("The exoskeleton disconnected: %1").arg(reason));
    });
    connect(
        m_exo.get(), &ExoController::faultsRaised, this,
        [this](std::uint16_t fresh, std::uint16_t) {
            finish(
                false,
                tr("The exoskeleton reported a fault (0x%1).").arg(fresh, 4, 16, QLatin1Char('0')));
        });
    m_timeout.start();
    if (auto started = m_exo->start(); !started) {
        finish(false, QString::fromStdString(started.error().message()));
    }
}

void HandTest::onConnected(const exo::DeviceInfo& info) {
    m_limits = exo::HandLimits::fromDeviceInfo(info);
    (void)m_exo->clearEmergencyStop();
    (void)m_exo->setMode(exo::DeviceMode::Active);
    const auto command = exo::makeCommand(*m_limits, m_options.gripPercent, m_options.speedDps);
    m_closedTargetDeci = command.targetsDeci[1];
    if (auto sent = m_exo->setTargets(command); !sent) {
        finish(false, QString::fromStdString(sent.error().message()));
        return;
    }
    m_phase = Phase::Closing;
    m_poll.start();
}

void HandTest::onStatus(const exo::DeviceStatus& status) {
    if (!m_limits) {
        return;
    }
    const std::uint16_t index = status.anglesDeci[1];
    if (m_phase == Phase::Closing &&
        std::abs(static_cast<int>(index) - static_cast<int>(m_closedTargetDeci)) <=
            kToleranceDeci) {
        const auto open = exo::makeCommand(*m_limits, 0.0, m_options.speedDps);
        if (auto sent = m_exo->setTargets(open); !sent) {
            finish(false, QString::fromStdString(sent.error().message()));
            return;
        }
        m_phase = Phase::Opening;
    } else if (m_phase == Phase::Opening &&
               index <= m_limits->fingers[1].minDeci + kToleranceDeci) {
        finish(true, tr("The hand closed to %1 % and opened again.").arg(m_options.gripPercent));
    }
}

void HandTest::finish(bool ok, const QString& text) {
    if (m_phase == Phase::Done) {
        return;
    }
    m_phase = Phase::Done;
    m_timeout.stop();
    m_poll.stop();
    if (m_exo) {
        m_exo->stop(); // idle: relaxed
    }
    Q_EMIT finished(ok, text);
}

} // namespace neurohand::app
