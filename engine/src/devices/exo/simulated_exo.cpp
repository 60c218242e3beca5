// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/simulated_exo.h>

#include <QMetaObject>

namespace neurohand::engine {

SimulatedExoLink::SimulatedExoLink(const exo::FirmwareConfig& config, int tickMs, QObject* parent)
    : ExoLink(parent)
    , m_core(config, 0)
    , m_tickTimer(this) {
    m_clock.start();
    m_tickTimer.setTimerType(Qt::PreciseTimer);
    m_tickTimer.setInterval(tickMs);
    connect(&m_tickTimer, &QTimer::timeout, this, &SimulatedExoLink::onTick);
    // The simulated board runs (and its watchdog counts) from construction, like a powered board.
    m_tickTimer.start();
}

std::uint32_t SimulatedExoLink::nowMs() const {
    return static_cast<std::uint32_t>(m_clock.elapsed());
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
    m_core.receive(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                   static_cast<std::size_t>(bytes.size()), nowMs());
    if (!m_flushQueued && m_core.pendingOutput() > 0) {
        m_flushQueued = true;
        QMetaObject::invokeMethod(this, &SimulatedExoLink::flushOutput, Qt::QueuedConnection);
    }
    return {};
}

QString SimulatedExoLink::description() const {
    return QStringLiteral("simulated");
}

void SimulatedExoLink::reportStall(std::size_t finger) {
    m_core.reportStall(finger);
}

void SimulatedExoLink::reportSupplyMv(std::uint16_t supplyMv) {
    m_core.reportSupplyMv(supplyMv);
}

void SimulatedExoLink::onTick() {
    m_core.tick(nowMs());
    flushOutput();
}

void SimulatedExoLink::flushOutput() {
    m_flushQueued = false;
    std::uint8_t buffer[256];
    QByteArray out;
    for (std::size_t n = m_core.takeOutput(buffer, sizeof buffer); n > 0;
         n = m_core.takeOutput(buffer, sizeof buffer)) {
        out.append(reinterpret_cast<const char*>(buffer), static_cast<qsizetype>(n));
    }
    if (m_open && !out.isEmpty()) {
        Q_EMIT bytesReceived(out); // a closed port loses what the board sends
    }
}

} // namespace neurohand::engine
