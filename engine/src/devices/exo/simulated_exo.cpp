// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/simulated_exo.h>

#include <QMetaObject>

#include <cstdlib>
#include <random>

namespace neurohand::engine {

SimulatedExoLink::SimulatedExoLink(const exo::FirmwareConfig& config, int tickMs, QObject* parent)
    : ExoLink(parent)
    , m_config(config)
    , m_tickTimer(this) {
    m_clock.start();
    m_bootNonce = std::random_device{}();
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        m_handDeci[i] = config.limits[i].minDeci; // the patient's hand starts open
    }
    boot(exo::ResetCause::PowerOn);
    m_tickTimer.setTimerType(Qt::PreciseTimer);
    m_tickTimer.setInterval(tickMs);
    connect(&m_tickTimer, &QTimer::timeout, this, &SimulatedExoLink::onTick);
    // The simulated board runs (and its watchdog counts) from construction, like a powered board.
    m_tickTimer.start();
}

std::uint32_t SimulatedExoLink::nowMs() const {
    return static_cast<std::uint32_t>(m_clock.elapsed());
}

void SimulatedExoLink::boot(exo::ResetCause cause) {
    ++m_bootNonce; // differs at every boot, like the board's random number
    m_core.emplace(m_config, m_storage, exo::BootInfo{cause, m_bootNonce * 2654435761U}, nowMs());
    m_wasPowered.fill(false);
}

Result<void> SimulatedExoLink::open() {
    m_open = true;
    return {};
}

void SimulatedExoLink::close() {
    m_open = false;
}

Result<void> SimulatedExoLink::write(const QByteArray& bytes) {
    if (!m_open) {
        return fail(ErrorCode::Io, "simulated exoskeleton link is closed");
    }
    m_core->receive(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                    static_cast<std::size_t>(bytes.size()), nowMs());
    followServos();
    if (!m_flushQueued && m_core->pendingOutput() > 0) {
        m_flushQueued = true;
        QMetaObject::invokeMethod(this, &SimulatedExoLink::flushOutput, Qt::QueuedConnection);
    }
    return {};
}

QString SimulatedExoLink::description() const {
    return QStringLiteral("simulated");
}

void SimulatedExoLink::reportStall(std::size_t finger) {
    m_core->reportStall(finger);
}

void SimulatedExoLink::reportSupplyMv(std::uint16_t supplyMv) {
    m_core->reportSupplyMv(supplyMv);
}

void SimulatedExoLink::pressEStopButton() {
    m_core->emergencyStop();
}

void SimulatedExoLink::simulateReset(exo::ResetCause cause) {
    std::uint8_t sink[256];
    while (m_core->takeOutput(sink, sizeof sink) > 0) {
    }
    boot(cause);
}

void SimulatedExoLink::moveFingerByHand(std::size_t finger, std::uint16_t angleDeci) {
    if (finger < exo::kFingerCount && !m_core->servoPowered(finger)) {
        m_handDeci[finger] = angleDeci > exo::kServoTravelDeci ? exo::kServoTravelDeci : angleDeci;
    }
}

std::uint16_t SimulatedExoLink::handAngleDeci(std::size_t finger) const noexcept {
    return finger < exo::kFingerCount ? m_handDeci[finger] : 0;
}

void SimulatedExoLink::followServos() {
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        const bool powered = m_core->servoPowered(i);
        if (powered) {
            const auto out = m_core->outputDeci(i);
            if (!m_wasPowered[i]) {
                const auto jump = static_cast<std::uint16_t>(
                    std::abs(static_cast<int>(out) - static_cast<int>(m_handDeci[i])));
                m_maxJumpDeci = jump > m_maxJumpDeci ? jump : m_maxJumpDeci;
            }
            m_handDeci[i] = out; // a powered servo takes the finger with it
        }
        m_wasPowered[i] = powered;
    }
}

void SimulatedExoLink::onTick() {
    const std::uint32_t now = nowMs();
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        m_core->reportMeasuredDeci(i, m_handDeci[i], now); // feedback fingers only
    }
    m_core->tick(now);
    followServos();
    flushOutput();
}

void SimulatedExoLink::flushOutput() {
    m_flushQueued = false;
    std::uint8_t buffer[256];
    QByteArray out;
    for (std::size_t n = m_core->takeOutput(buffer, sizeof buffer); n > 0;
         n = m_core->takeOutput(buffer, sizeof buffer)) {
        out.append(reinterpret_cast<const char*>(buffer), static_cast<qsizetype>(n));
    }
    if (m_open && !out.isEmpty()) {
        Q_EMIT bytesReceived(out); // a closed port loses what the board sends
    }
}

} // namespace neurohand::engine
