// SPDX-License-Identifier: GPL-3.0-or-later
#include "hand_test.h"

#include <neurohand/engine/devices/exo_link.h>

#include <QLocale>
#include <QMetaMethod>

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
                          .arg(QLocale().toString(m_options.timeoutMs / 1000)));
    });
    m_poll.setInterval(100);
    connect(&m_poll, &QTimer::timeout, this, [this] {
        if (m_exo && m_exo->isConnected()) {
            if (auto asked = m_exo->requestStatus(); !asked) {
                finish(false, tr("The exoskeleton refused a command: %1")
                                  .arg(QString::fromStdString(asked.error().message())));
            }
        }
    });
}

HandTest::~HandTest() {
    if (m_exo) {
        m_exo->stop();
    }
}

void HandTest::start() {
    m_exo = std::make_unique<ExoController>(makeExoLink(m_port));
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
            if (m_phase == Phase::Connecting || m_phase == Phase::AwaitingConfirmation) {
                return; // latched before the test: the confirmation clears it
            }
            finish(
                false,
                tr("The exoskeleton reported a fault (0x%1).").arg(fresh, 4, 16, QLatin1Char('0')));
        });
    connect(m_exo.get(), &ExoController::deviceRestarted, this, [this](const QString& reason) {
        finish(false, tr("The hand controller restarted during the test (%1).").arg(reason));
    });
    connect(m_exo.get(), &ExoController::commandFailed, this, [this](exo::Command, const Error& e) {
        finish(
            false,
            tr("The exoskeleton refused a command: %1").arg(QString::fromStdString(e.message())));
    });
    connect(m_exo.get(), &ExoController::commandAcknowledged, this, [this](exo::Command c) {
        if (m_phase == Phase::PoweringOn && c == exo::Command::PowerOn) {
            move();
        }
    });
    m_timeout.start();
    if (auto started = m_exo->start(); !started) {
        finish(false, QString::fromStdString(started.error().message()));
    }
}

void HandTest::onConnected(const exo::DeviceInfo& info) {
    if (m_phase != Phase::Connecting) {
        return;
    }
    m_limits = exo::HandLimits::fromDeviceInfo(info);
    const auto& status = *m_exo->lastStatus();
    if (exo::allPowered(status) && (status.faults & exo::kBlockingFaults) == 0) {
        move(); // already powered where the firmware says the fingers are
        return;
    }
    if (m_options.handOpenConfirmed) {
        powerAndMove();
        return;
    }
    if (!isSignalConnected(QMetaMethod::fromSignal(&HandTest::handOpenConfirmationNeeded))) {
        finish(false, tr("The exoskeleton's servos are unpowered. Check that the hand is open and "
                         "relaxed and confirm it to power them."));
        return;
    }
    m_phase = Phase::AwaitingConfirmation;
    Q_EMIT handOpenConfirmationNeeded();
}

void HandTest::confirmHandOpen() {
    if (m_phase == Phase::AwaitingConfirmation) {
        powerAndMove();
    }
}

void HandTest::cancel() {
    finish(false, tr("The test was cancelled."));
}

void HandTest::emergencyStop() {
    if (m_phase == Phase::Done) {
        return;
    }
    if (m_exo) {
        m_exo->requestEmergencyStop();
    }
    finish(false, tr("Stopped (STOP): the hand relaxes. Check the patient's hand; the next test "
                     "releases the stop after you confirm that the hand is open."));
}

void HandTest::powerAndMove() {
    // The therapist's confirmation covers the latches too: clearing never moves the hand, and
    // the servos are powered at the open angle the therapist confirmed.
    const std::uint16_t faults = m_exo->lastStatus() ? m_exo->lastStatus()->faults : 0;
    if ((faults & exo::kFaultEStop) != 0) {
        if (auto r = m_exo->clearEmergencyStop(); !r) {
            finish(false, QString::fromStdString(r.error().message()));
            return;
        }
    }
    if ((faults & ~exo::kFaultEStop) != 0) {
        if (auto r = m_exo->clearFaults(); !r) {
            finish(false, QString::fromStdString(r.error().message()));
            return;
        }
    }
    if (auto r = m_exo->powerOnOpen(); !r) {
        finish(false, QString::fromStdString(r.error().message()));
        return;
    }
    m_phase = Phase::PoweringOn;
}

void HandTest::move() {
    if (auto r = m_exo->setMode(exo::DeviceMode::Active); !r) {
        finish(false, QString::fromStdString(r.error().message()));
        return;
    }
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
        finish(true, tr("The hand closed to %1 % and opened again.")
                         .arg(QLocale().toString(m_options.gripPercent)));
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
