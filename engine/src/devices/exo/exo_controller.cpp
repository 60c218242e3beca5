// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/exo_controller.h>

#include <QLoggingCategory>
#include <QMetaObject>
#include <QThread>

#include <chrono>
#include <string>

namespace neurohand::engine {

namespace {

Q_LOGGING_CATEGORY(lcExo, "neurohand.engine.exo")

using exo::Command;

std::int64_t steadyNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

QByteArray bytesOf(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)};
}

const auto* udata(const QByteArray& bytes) {
    return reinterpret_cast<const std::uint8_t*>(bytes.constData());
}

Error nackError(std::uint8_t command, std::uint8_t code) {
    const auto nack = static_cast<exo::NackCode>(code);
    const bool safety = nack == exo::NackCode::OutOfRange || nack == exo::NackCode::SpeedLimit ||
                        nack == exo::NackCode::EStopLatched || nack == exo::NackCode::Faulted ||
                        nack == exo::NackCode::NoHeartbeat || nack == exo::NackCode::WrongMode ||
                        nack == exo::NackCode::NotPowered || nack == exo::NackCode::StaleClear ||
                        nack == exo::NackCode::PositionMismatch ||
                        nack == exo::NackCode::HelloRequired;
    return Error{safety ? ErrorCode::Safety : ErrorCode::InvalidInput,
                 std::string("device refused ") + exo::commandName(command) + ": " +
                     exo::nackName(code)};
}

/// Why a STATUS payload does not decode, naming the field: a device that sends values this host
/// cannot read is not silently taken for a silent one.
std::string statusProblem(const std::uint8_t* payload, std::size_t size) {
    if (size != exo::kStatusSize) {
        return std::to_string(size) + " bytes, protocol version 2 has " +
               std::to_string(exo::kStatusSize);
    }
    for (const exo::StatusByteRange& range : exo::kStatusByteRanges) {
        if (payload[range.offset] > range.max) {
            return std::string(range.name) + " " + std::to_string(payload[range.offset]) +
                   " at offset " + std::to_string(range.offset) + " (at most " +
                   std::to_string(range.max) + ")";
        }
    }
    return "unreadable";
}

QString restartReason(std::optional<exo::ResetCause> cause) {
    const QString head = QStringLiteral("the hand controller restarted");
    if (!cause) {
        return head + QStringLiteral(" (reset cause unknown)");
    }
    switch (*cause) {
    case exo::ResetCause::PowerOn:
        return head +
               QStringLiteral(" (power-on: its supply was switched on or dipped, or its "
                              "reset line was pulsed, e.g. by the USB-serial DTR/RTS lines)");
    case exo::ResetCause::External:
        return head + QStringLiteral(" (its reset pin was pulled)");
    case exo::ResetCause::Software:
        return head + QStringLiteral(" (software restart)");
    case exo::ResetCause::Panic:
        return head + QStringLiteral(" (its firmware crashed)");
    case exo::ResetCause::Watchdog:
        return head + QStringLiteral(" (its watchdog reset it after a hang)");
    case exo::ResetCause::BrownOut:
        return head + QStringLiteral(" (its own supply voltage dipped: brown-out)");
    case exo::ResetCause::Unknown:
        break;
    }
    return head + QStringLiteral(" (reset cause unknown)");
}

const std::string kUpdateFirmware =
    "update the exoskeleton firmware to protocol version 2 (packaging/firmware/README.md)";

} // namespace

ExoController::ExoController(std::unique_ptr<ExoLink> link, ExoControllerOptions options,
                             QObject* parent)
    : QObject(parent)
    , m_link(std::move(link))
    , m_options(options)
    , m_ackTimer(this)
    , m_heartbeatTimer(this)
    , m_reconnectTimer(this) {
    // Children, so that moveToThread() moves the link and the timers with the controller. The
    // members are destroyed before ~QObject, and each unregisters itself from its parent then.
    m_link->setParent(this);
    m_ackTimer.setSingleShot(true);
    m_ackTimer.setTimerType(Qt::PreciseTimer);
    m_heartbeatTimer.setTimerType(Qt::PreciseTimer);
    m_heartbeatTimer.setInterval(m_options.heartbeatIntervalMs);
    m_reconnectTimer.setInterval(m_options.reconnectIntervalMs);
    connect(&m_ackTimer, &QTimer::timeout, this, &ExoController::onAckTimeout);
    connect(&m_heartbeatTimer, &QTimer::timeout, this, &ExoController::onHeartbeat);
    connect(&m_reconnectTimer, &QTimer::timeout, this, &ExoController::openLink);
    connect(m_link.get(), &ExoLink::bytesReceived, this, &ExoController::onBytes);
    connect(m_link.get(), &ExoLink::linkLost, this, &ExoController::onLinkLost);
}

ExoController::~ExoController() {
    m_heartbeatTimer.stop();
    m_ackTimer.stop();
    m_reconnectTimer.stop();
    m_link->close();
}

Result<void> ExoController::start() {
    if (m_state != State::Stopped) {
        return {};
    }
    m_state = State::Connecting;
    auto opened = m_link->open();
    if (!opened) {
        // A port held by another program stays held while that program runs: waiting for it
        // would hand this program the hand the moment the other lets go, unattended.
        if (m_options.autoReconnect && opened.error().code != ErrorCode::DeviceBusy) {
            m_state = State::Reconnecting;
            m_reconnectTimer.start();
        } else {
            m_state = State::Stopped;
        }
        return opened;
    }
    beginHandshake();
    return {};
}

void ExoController::stop() {
    const bool wasActive = m_state != State::Stopped;
    // Orderly goodbye: idle relaxes the hand at once and without a watchdog fault. Not
    // retransmitted; if it is lost, the device watchdog relaxes the hand 250 ms later.
    sayIdle();
    m_reconnectTimer.stop();
    m_heartbeatTimer.stop();
    m_ackTimer.stop();
    m_queue.clear();
    m_inFlight.reset();
    m_link->close();
    m_parser.reset();
    m_state = State::Stopped;
    m_handshakeDone = false;
    if (m_restartPending) {
        // Seen (NACK HELLO_REQUIRED) but its HELLO reply, which names the cause, never came:
        // reported anyway, or the records would hold only the cancelled commands.
        m_restartPending = false;
        Q_EMIT deviceRestarted(restartReason(std::nullopt));
    }
    if (wasActive) {
        Q_EMIT disconnected(QStringLiteral("stopped by the host"));
    }
}

void ExoController::openLink() {
    if (m_link->isOpen()) {
        m_link->close();
    }
    auto opened = m_link->open();
    if (!opened) {
        // Said once per reason, not twice a second for as long as the cable is out.
        if (opened.error().detail != m_lastOpenFailure) {
            m_lastOpenFailure = opened.error().detail;
            qCInfo(lcExo) << "reconnecting; the port cannot be opened yet:"
                          << m_lastOpenFailure.c_str();
        }
        return;
    }
    m_lastOpenFailure.clear();
    m_reconnectTimer.stop();
    ++m_stats.reconnects;
    beginHandshake();
}

void ExoController::beginHandshake() {
    m_state = State::Connecting;
    m_parser.reset();
    m_info.reset();
    m_status.reset();
    m_helloAttempts = 0;
    m_unreadableStatus.clear();
    m_sinceLastFrame.start();
    m_hostStalledMs = 0;
    sendHello();
}

void ExoController::sendHello() {
    m_handshakeDone = false;
    m_heartbeatTimer.stop();
    ++m_helloAttempts;
    m_helloSeq = nextSeq();
    const std::uint8_t version = exo::kProtocolVersion;
    writeFrame(m_helloSeq, Command::Hello, bytesOf(&version, 1));
    m_ackTimer.start(m_options.helloTimeoutMs);
}

std::uint8_t ExoController::nextSeq() {
    m_seq = static_cast<std::uint8_t>(m_seq + 1);
    if (m_seq == exo::kUnsolicitedSeq) {
        m_seq = 1;
    }
    return m_seq;
}

void ExoController::writeFrame(std::uint8_t seq, Command command, const QByteArray& payload) {
    std::uint8_t buffer[exo::kMaxFrameSize];
    const std::size_t size =
        exo::encodeFrame(seq, static_cast<std::uint8_t>(command), udata(payload),
                         static_cast<std::size_t>(payload.size()), buffer, sizeof buffer);
    auto written = m_link->write(bytesOf(buffer, size));
    if (!written) {
        qCWarning(lcExo) << "write failed:" << written.error().detail.c_str();
        return;
    }
    ++m_stats.framesSent;
    if (command != Command::Heartbeat) {
        Q_EMIT commandWritten(command, steadyNs());
    }
}

Result<void> ExoController::enqueue(Command command, QByteArray payload) {
    if (m_state != State::Connected) {
        return fail(ErrorCode::DeviceNotFound,
                    std::string("exoskeleton not connected (") +
                        exo::commandName(static_cast<std::uint8_t>(command)) + ")");
    }
    if (command == Command::SetTargets && !m_queue.empty() &&
        m_queue.back().command == Command::SetTargets) {
        m_queue.back().payload = std::move(payload); // only the newest targets matter
    } else {
        m_queue.push_back(Pending{command, std::move(payload)});
    }
    if (!m_inFlight) {
        sendNext();
    }
    return {};
}

Result<void> ExoController::setTargets(const exo::TargetsCommand& command) {
    if (!m_info) {
        return fail(ErrorCode::DeviceNotFound, "exoskeleton not connected (set-targets)");
    }
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        const auto& limit = m_info->limits[i];
        if (command.targetsDeci[i] < limit.minDeci || command.targetsDeci[i] > limit.maxDeci) {
            return fail(ErrorCode::Safety,
                        "set-targets: finger " + std::to_string(i) + " target " +
                            std::to_string(command.targetsDeci[i]) + " (0.1 deg) outside " +
                            std::to_string(limit.minDeci) + ".." + std::to_string(limit.maxDeci));
        }
    }
    if (command.speedDps == 0 || command.speedDps > m_info->speedCapDps) {
        return fail(ErrorCode::Safety, "set-targets: speed " + std::to_string(command.speedDps) +
                                           " deg/s outside 1.." +
                                           std::to_string(m_info->speedCapDps));
    }
    std::uint8_t payload[exo::kSetTargetsSize];
    exo::encodeTargets(command, payload);
    return enqueue(Command::SetTargets, bytesOf(payload, sizeof payload));
}

Result<void>
ExoController::powerOn(const std::array<std::uint16_t, exo::kFingerCount>& anglesDeci) {
    if (!m_info || m_state != State::Connected) {
        return fail(ErrorCode::DeviceNotFound, "exoskeleton not connected (power-on)");
    }
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        const auto& limit = m_info->limits[i];
        if (anglesDeci[i] < limit.minDeci || anglesDeci[i] > limit.maxDeci) {
            return fail(ErrorCode::Safety,
                        "power-on: finger " + std::to_string(i) + " angle " +
                            std::to_string(anglesDeci[i]) + " (0.1 deg) outside " +
                            std::to_string(limit.minDeci) + ".." + std::to_string(limit.maxDeci));
        }
    }
    std::uint8_t payload[exo::kPowerOnSize];
    exo::encodePowerOn(anglesDeci, payload);
    return enqueue(Command::PowerOn, bytesOf(payload, sizeof payload));
}

Result<void> ExoController::powerOnOpen() {
    if (!m_info) {
        return fail(ErrorCode::DeviceNotFound, "exoskeleton not connected (power-on)");
    }
    std::array<std::uint16_t, exo::kFingerCount> open{};
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        open[i] = m_info->limits[i].minDeci;
    }
    return powerOn(open);
}

void ExoController::requestEmergencyStop() noexcept {
    try {
        if (QThread::currentThread() == thread()) {
            runEmergencyStop();
        } else {
            QMetaObject::invokeMethod(this, &ExoController::runEmergencyStop, Qt::QueuedConnection);
        }
    } catch (const std::exception& e) {
        qCCritical(lcExo) << "e-stop request failed:" << e.what();
    } catch (...) {
        qCCritical(lcExo) << "e-stop request failed";
    }
}

void ExoController::runEmergencyStop() {
    if (auto stopped = emergencyStop(); !stopped) {
        Q_EMIT commandFailed(Command::EStop, stopped.error());
    }
}

Result<void> ExoController::setMode(exo::DeviceMode mode) {
    const auto byte = static_cast<std::uint8_t>(mode);
    return enqueue(Command::SetMode, bytesOf(&byte, 1));
}

Result<void> ExoController::emergencyStop() {
    if (!m_link->isOpen()) {
        return fail(ErrorCode::DeviceNotFound, "exoskeleton link not open (e-stop)");
    }
    if (m_state != State::Connected) {
        // Handshake in progress: the ack timer belongs to HELLO, so send the e-stop untracked.
        writeFrame(nextSeq(), Command::EStop, {});
        return {};
    }
    m_queue.clear();
    if (m_inFlight && m_inFlight->command != Command::EStop) {
        Q_EMIT commandFailed(
            m_inFlight->command,
            Error{ErrorCode::Safety,
                  std::string(exo::commandName(static_cast<std::uint8_t>(m_inFlight->command))) +
                      " cancelled by e-stop"});
    }
    m_inFlight = Pending{Command::EStop, {}, nextSeq(), 0};
    transmit(*m_inFlight);
    return {};
}

Result<void> ExoController::clearEmergencyStop() {
    return enqueue(Command::ClearEStop, {});
}

Result<void> ExoController::clearFaults() {
    return enqueue(Command::ClearFaults, {});
}

Result<void> ExoController::requestStatus() {
    return enqueue(Command::StatusRequest, {});
}

void ExoController::sendNext() {
    if (m_inFlight || m_queue.empty() || m_state != State::Connected) {
        return;
    }
    m_inFlight = std::move(m_queue.front());
    m_queue.pop_front();
    m_inFlight->seq = nextSeq();
    m_inFlight->attempts = 0;
    transmit(*m_inFlight);
}

void ExoController::transmit(Pending& pending) {
    ++pending.attempts;
    writeFrame(pending.seq, pending.command, pending.payload);
    m_ackTimer.start(m_options.ackTimeoutMs);
}

void ExoController::completeInFlight() {
    m_ackTimer.stop();
    m_inFlight.reset();
    sendNext();
}

void ExoController::onAckTimeout() {
    ++m_stats.timeouts;
    if (m_state == State::Connecting) {
        // No HELLO reply, or no first status after it: say HELLO again.
        if (m_helloAttempts <= m_options.maxRetransmissions) {
            ++m_stats.retransmissions;
            sendHello();
            return;
        }
        const std::string device = m_link->description().toStdString();
        if (!m_unreadableStatus.empty()) {
            Q_EMIT connectionFailed(Error{ErrorCode::InvalidInput,
                                          device + " sends STATUS frames this host cannot read (" +
                                              m_unreadableStatus + "): " + kUpdateFirmware});
            dropConnection(QStringLiteral("unreadable STATUS"));
        } else if (m_handshakeDone) {
            Q_EMIT connectionFailed(Error{ErrorCode::DeviceTimeout,
                                          "no STATUS from " + device + " after its HELLO reply"});
            dropConnection(QStringLiteral("no STATUS after HELLO"));
        } else {
            Q_EMIT connectionFailed(
                Error{ErrorCode::DeviceTimeout, "no HELLO reply from " + device});
            dropConnection(QStringLiteral("no HELLO reply"));
        }
        return;
    }
    if (!m_inFlight) {
        return;
    }
    if (m_inFlight->attempts <= m_options.maxRetransmissions) {
        ++m_stats.retransmissions;
        transmit(*m_inFlight);
        return;
    }
    const Command command = m_inFlight->command;
    const int attempts = m_inFlight->attempts;
    const int corrupted = m_inFlight->corrupted;
    m_ackTimer.stop();
    m_inFlight.reset();
    Q_EMIT commandFailed(
        command,
        Error{ErrorCode::DeviceTimeout,
              std::string(exo::commandName(static_cast<std::uint8_t>(command))) +
                  (corrupted > 0
                       ? ": not accepted after " + std::to_string(attempts) + " transmissions, " +
                             std::to_string(corrupted) +
                             " of them reported corrupted (BAD_CRC): check the cable"
                       : ": no reply after " + std::to_string(attempts) + " transmissions")});
    sendNext();
}

void ExoController::onHeartbeat() {
    if (m_state != State::Connected && !(m_state == State::Connecting && m_handshakeDone)) {
        return;
    }
    const qint64 sinceTick = m_sinceHeartbeatTick.isValid() ? m_sinceHeartbeatTick.restart() : 0;
    if (!m_sinceHeartbeatTick.isValid()) {
        m_sinceHeartbeatTick.start();
    }
    if (sinceTick > 2 * static_cast<qint64>(m_options.heartbeatIntervalMs)) {
        // This thread did not run: no heartbeat went out and no reply could be read, so the
        // silence is the host's own (the device's watchdog relaxed the hand meanwhile). The
        // device gets linkTimeoutMs of listening from now on before it counts as lost.
        ++m_stats.hostStalls;
        m_hostStalledMs += sinceTick - m_options.heartbeatIntervalMs;
        qCInfo(lcExo) << "host stalled for" << sinceTick << "ms; heartbeat resumed";
    }
    if (const qint64 silentMs = m_sinceLastFrame.elapsed() - m_hostStalledMs;
        silentMs > m_options.linkTimeoutMs) {
        // A device that still hears but no longer answers keeps following its last targets
        // while heartbeats arrive: tell it to relax now instead of 250 ms after the last one.
        sayIdle();
        dropConnection(QStringLiteral("no reply from the exoskeleton for %1 ms").arg(silentMs));
        return;
    }
    ++m_stats.heartbeatsSent;
    writeFrame(nextSeq(), Command::Heartbeat, {});
}

void ExoController::sayIdle() {
    if (m_state == State::Connected && m_link->isOpen()) {
        const auto idle = static_cast<std::uint8_t>(exo::DeviceMode::Idle);
        writeFrame(nextSeq(), Command::SetMode, bytesOf(&idle, 1));
    }
}

void ExoController::onLinkLost(const QString& reason) {
    if (m_state == State::Stopped || m_state == State::Reconnecting) {
        return;
    }
    dropConnection(reason);
}

void ExoController::dropConnection(const QString& reason) {
    m_heartbeatTimer.stop();
    m_ackTimer.stop();
    m_handshakeDone = false;
    if (m_restartPending) {
        m_restartPending = false;
        Q_EMIT deviceRestarted(restartReason(std::nullopt));
    }
    const bool wasConnected = m_state == State::Connected;
    if (m_inFlight) {
        Q_EMIT commandFailed(m_inFlight->command,
                             Error{ErrorCode::DeviceTimeout, "link lost: " + reason.toStdString()});
    }
    m_inFlight.reset();
    m_queue.clear();
    m_link->close();
    m_parser.reset();
    qCWarning(lcExo) << "exoskeleton disconnected:" << reason;
    if (m_options.autoReconnect) {
        m_state = State::Reconnecting;
        m_reconnectTimer.start();
    } else {
        m_state = State::Stopped;
    }
    if (wasConnected) {
        Q_EMIT disconnected(reason);
    }
}

void ExoController::onBytes(const QByteArray& bytes) {
    m_parser.parse(udata(bytes), static_cast<std::size_t>(bytes.size()),
                   [this](exo::ParseStatus status, const exo::Frame& frame) {
                       if (status == exo::ParseStatus::Frame) {
                           ++m_stats.framesReceived;
                           m_sinceLastFrame.restart();
                           m_hostStalledMs = 0;
                           onFrame(frame);
                       } else if (status == exo::ParseStatus::BadCrc) {
                           ++m_stats.crcErrors;
                       }
                   });
}

void ExoController::onHelloReply(const exo::Frame& frame) {
    exo::DeviceInfo info;
    const bool decoded = exo::decodeDeviceInfo(frame.payload.data(), frame.length, info);
    if (!decoded || info.protocolVersion != exo::kProtocolVersion ||
        info.fingerCount != exo::kFingerCount) {
        m_ackTimer.stop();
        std::string why;
        if (!decoded) {
            why = "exoskeleton sent a HELLO_REPLY of " + std::to_string(frame.length) +
                  " bytes; protocol version " + std::to_string(exo::kProtocolVersion) + " has " +
                  std::to_string(exo::kDeviceInfoSize);
        } else if (info.protocolVersion != exo::kProtocolVersion) {
            why = "exoskeleton speaks protocol version " + std::to_string(info.protocolVersion) +
                  "; this NeuroHand needs " + std::to_string(exo::kProtocolVersion);
        } else {
            why = "exoskeleton reports " + std::to_string(info.fingerCount) +
                  " fingers; this NeuroHand needs " + std::to_string(exo::kFingerCount);
        }
        Q_EMIT connectionFailed(Error{ErrorCode::InvalidInput, why + ": " + kUpdateFirmware});
        dropConnection(QStringLiteral("incompatible HELLO_REPLY"));
        return;
    }
    if (m_restartPending || (m_lastBoot && *m_lastBoot != info.boot)) {
        m_restartPending = false;
        m_lastBoot = info.boot;
        Q_EMIT deviceRestarted(restartReason(info.resetCause));
        if (m_state != State::Connecting || !m_link->isOpen()) {
            return; // a slot stopped the controller
        }
    }
    m_lastBoot = info.boot;
    m_info = info;
    m_handshakeDone = true;
    // Connected once the first status arrives (the reply to this heartbeat): the caller then
    // sees the latched faults, the power mask and the boot identity at once.
    m_heartbeatTimer.start();
    m_sinceHeartbeatTick.invalidate();
    onHeartbeat(); // feed the watchdog at once
    m_ackTimer.start(m_options.helloTimeoutMs);
}

void ExoController::failAllCommands(const Error& error) {
    m_ackTimer.stop();
    std::deque<Pending> queued;
    queued.swap(m_queue);
    if (m_inFlight) {
        const Command command = m_inFlight->command;
        m_inFlight.reset();
        Q_EMIT commandFailed(command, error);
    }
    for (const auto& pending : queued) {
        Q_EMIT commandFailed(pending.command, error);
    }
}

void ExoController::onDeviceRestart(std::optional<exo::ResetCause> cause) {
    qCWarning(lcExo) << "exoskeleton restarted; handshaking again";
    // Cancelled, not refused: the restart itself is what to report (with its cause from the
    // HELLO reply, or at once when known).
    failAllCommands(Error{ErrorCode::Cancelled, "cancelled: the hand controller restarted"});
    if (cause) {
        Q_EMIT deviceRestarted(restartReason(cause));
    } else {
        m_restartPending = true; // reported with the cause from the HELLO reply
    }
    if (m_state == State::Stopped || !m_link->isOpen()) {
        return; // a slot above stopped the controller
    }
    beginHandshake();
}

void ExoController::onFrame(const exo::Frame& frame) {
    const auto command = static_cast<Command>(frame.command);
    const bool helloRequired =
        command == Command::Nack && frame.length == exo::kNackSize &&
        frame.payload[1] == static_cast<std::uint8_t>(exo::NackCode::HelloRequired);
    if (m_state == State::Connecting) {
        if (!m_handshakeDone) {
            if (frame.seq != m_helloSeq) {
                return;
            }
            if (command == Command::HelloReply) {
                onHelloReply(frame);
            } else if (command == Command::Nack && frame.length == exo::kNackSize &&
                       frame.payload[1] ==
                           static_cast<std::uint8_t>(exo::NackCode::VersionMismatch)) {
                m_ackTimer.stop();
                Q_EMIT connectionFailed(
                    Error{ErrorCode::InvalidInput, "exoskeleton refused protocol version " +
                                                       std::to_string(exo::kProtocolVersion) +
                                                       ": " + kUpdateFirmware});
                dropConnection(QStringLiteral("protocol version mismatch"));
            } else if (command == Command::Nack && frame.length == exo::kNackSize &&
                       frame.payload[1] == static_cast<std::uint8_t>(exo::NackCode::BadCrc)) {
                // The HELLO arrived corrupted: say it again at once (a new seq), within the
                // same number of attempts as a lost one.
                if (m_helloAttempts <= m_options.maxRetransmissions) {
                    ++m_stats.retransmissions;
                    sendHello();
                }
            } else if (command == Command::Nack && frame.length == exo::kNackSize) {
                // Any other refusal of a HELLO is a host or firmware that does not speak this
                // protocol as written: say so instead of "no HELLO reply" after the attempts.
                m_ackTimer.stop();
                Q_EMIT connectionFailed(
                    Error{ErrorCode::InvalidInput,
                          m_link->description().toStdString() + " refused HELLO with " +
                              exo::nackName(frame.payload[1]) + ": " + kUpdateFirmware});
                dropConnection(QStringLiteral("HELLO refused"));
            }
            return;
        }
        // HELLO answered; waiting for the first status.
        if (helloRequired) {
            onDeviceRestart(std::nullopt); // it reset right after the HELLO
            return;
        }
        if (command != Command::Status) {
            return;
        }
        exo::DeviceStatus status;
        if (!exo::decodeStatus(frame.payload.data(), frame.length, status)) {
            m_unreadableStatus = statusProblem(frame.payload.data(), frame.length);
            qCWarning(lcExo) << "unreadable status frame:" << m_unreadableStatus.c_str();
            return;
        }
        if (status.boot != m_info->boot) {
            onDeviceRestart(status.resetCause);
            return;
        }
        m_ackTimer.stop();
        onStatus(status);
        if (m_state != State::Connecting || !m_handshakeDone) {
            return; // a slot reacted (stop, e-stop during the handshake)
        }
        m_state = State::Connected;
        Q_EMIT connected(*m_info);
        sendNext();
        return;
    }
    if (helloRequired) {
        ++m_stats.nacks;
        onDeviceRestart(std::nullopt);
        return;
    }
    switch (command) {
    case Command::Status: {
        exo::DeviceStatus status;
        if (!exo::decodeStatus(frame.payload.data(), frame.length, status)) {
            qCWarning(lcExo) << "unreadable status frame:"
                             << statusProblem(frame.payload.data(), frame.length).c_str();
            return;
        }
        if (m_info && status.boot != m_info->boot) {
            m_lastBoot = status.boot; // reported now, with its cause; not again after HELLO
            onDeviceRestart(status.resetCause);
            return;
        }
        onStatus(status);
        if (m_inFlight && m_inFlight->command == Command::StatusRequest &&
            frame.seq == m_inFlight->seq) {
            completeInFlight();
        }
        return;
    }
    case Command::Ack:
        if (m_inFlight && frame.seq == m_inFlight->seq && frame.length == exo::kAckSize &&
            frame.payload[0] == static_cast<std::uint8_t>(m_inFlight->command)) {
            const Command done = m_inFlight->command;
            const std::uint8_t seq = m_inFlight->seq;
            std::optional<exo::TargetsCommand> targets;
            if (done == Command::SetTargets) {
                exo::TargetsCommand accepted;
                if (exo::decodeTargets(udata(m_inFlight->payload),
                                       static_cast<std::size_t>(m_inFlight->payload.size()),
                                       accepted)) {
                    targets = accepted;
                }
            }
            completeInFlight();
            Q_EMIT commandAcknowledged(done, seq);
            if (targets) {
                Q_EMIT targetsAcknowledged(*targets);
            }
        }
        return;
    case Command::Nack: {
        ++m_stats.nacks;
        if (!m_inFlight || frame.seq != m_inFlight->seq || frame.length != exo::kNackSize) {
            return;
        }
        if (frame.payload[1] == static_cast<std::uint8_t>(exo::NackCode::BadCrc)) {
            ++m_inFlight->corrupted;
            if (m_inFlight->attempts <= m_options.maxRetransmissions) {
                ++m_stats.retransmissions;
                transmit(*m_inFlight);
            }
            return; // otherwise the ack timer reports the failure
        }
        if (frame.payload[0] != static_cast<std::uint8_t>(m_inFlight->command)) {
            return;
        }
        const Command refused = m_inFlight->command;
        completeInFlight();
        Q_EMIT commandFailed(refused, nackError(frame.payload[0], frame.payload[1]));
        return;
    }
    default:
        return;
    }
}

void ExoController::onStatus(const exo::DeviceStatus& status) {
    const std::uint16_t before = m_lastFaults;
    m_status = status;
    m_lastFaults = status.faults;
    Q_EMIT statusReceived(status);
    if (status.faults != before) {
        Q_EMIT faultsChanged(before, status.faults);
        const auto fresh = static_cast<std::uint16_t>(status.faults & ~before);
        if (fresh != 0) {
            Q_EMIT faultsRaised(fresh, status.faults);
        }
    }
}

} // namespace neurohand::engine
