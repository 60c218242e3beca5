// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/devices/exo_link.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/exo/frame.h>
#include <neurohand/engine/exo/protocol.h>

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

namespace neurohand::engine {

/// Timing of the host side of docs/exo-protocol.md.
struct ExoControllerOptions {
    int heartbeatIntervalMs = 50;  ///< heartbeat period (device watchdog: 250 ms)
    int ackTimeoutMs = 100;        ///< retransmit a command not answered within this
    int maxRetransmissions = 3;    ///< then report commandFailed(DeviceTimeout)
    int helloTimeoutMs = 300;      ///< per HELLO attempt (maxRetransmissions apply)
    int linkTimeoutMs = 1000;      ///< no valid frame from the device this long → disconnected
    int reconnectIntervalMs = 500; ///< retry period after a disconnect
    bool autoReconnect = true;
};

/// Counters for diagnostics and tests.
struct ExoLinkStats {
    std::uint32_t framesSent = 0;
    std::uint32_t framesReceived = 0;
    std::uint32_t retransmissions = 0;
    std::uint32_t timeouts = 0; ///< ack timeouts (each followed by a retransmission or failure)
    std::uint32_t nacks = 0;
    std::uint32_t crcErrors = 0; ///< corrupted frames from the device
    std::uint32_t heartbeatsSent = 0;
    std::uint32_t reconnects = 0;
    /// Heartbeat ticks that came more than two periods late: this thread did not run (an
    /// overloaded host). That silence is not counted against the device's link timeout.
    std::uint32_t hostStalls = 0;
};

/// Host controller of the exoskeleton (docs/exo-protocol.md): opens the link, checks the HELLO
/// version, sends a heartbeat every heartbeatIntervalMs while connected, sends commands one at a
/// time with retransmission on NACK(bad-crc) or timeout, tracks the device status, and reconnects
/// after the link breaks. Heartbeats stop when the controller stops, so the device relaxes.
///
/// Threading: a QObject of one thread (the engine's exoskeleton thread or the GUI thread in
/// simple tools); call every method from that thread. Commands are validated against the limits
/// of the HELLO reply before they are queued: a bad target never reaches the wire.
class ExoController : public QObject {
    Q_OBJECT
public:
    enum class State { Stopped, Connecting, Connected, Reconnecting };

    explicit ExoController(std::unique_ptr<ExoLink> link, ExoControllerOptions options = {},
                           QObject* parent = nullptr);
    ~ExoController() override;

    /// Opens the link and starts the handshake; connected() or connectionFailed() follows
    /// (with autoReconnect, a failed open is retried). Error: the first open failure.
    [[nodiscard]] Result<void> start();
    /// Sends SET_MODE idle (the device relaxes the hand to open), stops heartbeats and closes the
    /// link. Should that last frame be lost, the device watchdog relaxes the hand after 250 ms.
    void stop();

    [[nodiscard]] State state() const noexcept { return m_state; }
    [[nodiscard]] bool isConnected() const noexcept { return m_state == State::Connected; }
    /// From the HELLO reply of the current connection.
    [[nodiscard]] const std::optional<exo::DeviceInfo>& deviceInfo() const noexcept {
        return m_info;
    }
    /// Latest status frame (reply to a heartbeat or status request, or a fault report).
    [[nodiscard]] const std::optional<exo::DeviceStatus>& lastStatus() const noexcept {
        return m_status;
    }
    [[nodiscard]] const ExoLinkStats& stats() const noexcept { return m_stats; }
    [[nodiscard]] ExoLink& link() noexcept { return *m_link; }

    /// Queues new finger targets. A newer setTargets replaces a queued (not yet sent) one.
    /// Errors: DeviceNotFound when not connected; Safety when a target lies outside the device
    /// limits or the speed is 0 or above the device cap.
    [[nodiscard]] Result<void> setTargets(const exo::TargetsCommand& command);
    [[nodiscard]] Result<void> setMode(exo::DeviceMode mode);
    /// Sends an e-stop at once, ahead of and instead of everything queued. Also valid while
    /// connecting (it is then sent as soon as the port is open). Error: DeviceNotFound.
    [[nodiscard]] Result<void> emergencyStop();
    [[nodiscard]] Result<void> clearEmergencyStop();
    [[nodiscard]] Result<void> clearFaults();
    [[nodiscard]] Result<void> requestStatus();

Q_SIGNALS:
    void connected(const neurohand::engine::exo::DeviceInfo& info);
    /// Handshake failed (wrong protocol version, no reply, open error).
    void connectionFailed(const neurohand::Error& error);
    /// The connection was lost (port error or link timeout) or stop() was called.
    void disconnected(const QString& reason);
    void statusReceived(const neurohand::engine::exo::DeviceStatus& status);
    /// New fault bits appeared in a status.
    void faultsRaised(std::uint16_t newFaults, std::uint16_t allFaults);
    /// The device acknowledged a command (not heartbeats).
    void commandAcknowledged(neurohand::engine::exo::Command command, std::uint8_t seq);
    /// The device refused a command, or it stayed unanswered after every retransmission.
    void commandFailed(neurohand::engine::exo::Command command, const neurohand::Error& error);
    /// A command frame (not a heartbeat) was handed to the port; steady clock, ns.
    void commandWritten(neurohand::engine::exo::Command command, std::int64_t steadyNs);

private:
    struct Pending {
        exo::Command command;
        QByteArray payload;
        std::uint8_t seq = 0;
        int attempts = 0;
    };

    Result<void> enqueue(exo::Command command, QByteArray payload);
    void openLink();
    void beginHandshake();
    void sendHello();
    void sendNext();
    void transmit(Pending& pending);
    void writeFrame(std::uint8_t seq, exo::Command command, const QByteArray& payload);
    void onBytes(const QByteArray& bytes);
    void onFrame(const exo::Frame& frame);
    void onAckTimeout();
    void onHeartbeat();
    void onLinkLost(const QString& reason);
    void onStatus(const exo::DeviceStatus& status);
    void completeInFlight();
    void dropConnection(const QString& reason);
    std::uint8_t nextSeq();

    std::unique_ptr<ExoLink> m_link;
    ExoControllerOptions m_options;
    State m_state = State::Stopped;
    exo::FrameParser m_parser;
    std::optional<exo::DeviceInfo> m_info;
    std::optional<exo::DeviceStatus> m_status;
    std::deque<Pending> m_queue;
    std::optional<Pending> m_inFlight;
    std::uint8_t m_seq = 0;
    std::uint8_t m_helloSeq = 0;
    int m_helloAttempts = 0;
    QTimer m_ackTimer;
    QTimer m_heartbeatTimer;
    QTimer m_reconnectTimer;
    QElapsedTimer m_sinceLastFrame;
    QElapsedTimer m_sinceHeartbeatTick; ///< the heartbeat timer's last tick
    qint64 m_hostStalledMs = 0;         ///< this thread's own stalls since the last frame
    ExoLinkStats m_stats;
};

} // namespace neurohand::engine
