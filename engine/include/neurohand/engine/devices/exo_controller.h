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

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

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

/// Host controller of the exoskeleton (docs/exo-protocol.md, protocol version 2): opens the link,
/// checks the HELLO version, sends a heartbeat every heartbeatIntervalMs while connected, sends
/// commands one at a time with retransmission on NACK(bad-crc) or timeout, tracks the device
/// status and boot identity, and reconnects after the link breaks. Heartbeats stop when the
/// controller stops, so the device relaxes.
///
/// The controller never sends CLEAR_ESTOP, CLEAR_FAULTS or POWER_ON by itself — not on connect,
/// not on reconnect, not after a device restart: each is an operator action (the therapist
/// confirms the hand is open and relaxed) that the caller makes through clearEmergencyStop(),
/// clearFaults() and powerOn(). A version-1 device is refused (connectionFailed: update the
/// firmware), because its CLEAR_* re-power the servos at a stored angle.
///
/// Threading: a QObject of one thread (a dedicated exoskeleton thread in a session, or the GUI
/// thread in simple tools); call every method from that thread, except requestEmergencyStop(),
/// which any thread may call. Commands are validated against the limits of the HELLO reply before
/// they are queued: a bad target never reaches the wire.
class ExoController : public QObject {
    Q_OBJECT
public:
    enum class State { Stopped, Connecting, Connected, Reconnecting };

    explicit ExoController(std::unique_ptr<ExoLink> link, ExoControllerOptions options = {},
                           QObject* parent = nullptr);
    ~ExoController() override;

    /// Opens the link and starts the handshake; connected() or connectionFailed() follows
    /// (with autoReconnect, a failed open is retried, except a port that another program holds:
    /// ErrorCode::DeviceBusy leaves the controller stopped). Error: the first open failure.
    [[nodiscard]] Result<void> start();
    /// Sends SET_MODE idle (the device relaxes the hand to open), stops heartbeats and closes the
    /// link; no reconnect. Should that last frame be lost, the device watchdog relaxes the hand
    /// after 250 ms.
    void stop();

    [[nodiscard]] State state() const noexcept { return m_state; }
    [[nodiscard]] bool isConnected() const noexcept { return m_state == State::Connected; }
    /// From the HELLO reply of the current connection (limits, boot identity, reset cause,
    /// feedback wiring).
    [[nodiscard]] const std::optional<exo::DeviceInfo>& deviceInfo() const noexcept {
        return m_info;
    }
    /// Latest status frame (reply to a heartbeat or status request, or a fault report). Valid
    /// inside a slot of connected(): that signal follows the first status of the connection.
    [[nodiscard]] const std::optional<exo::DeviceStatus>& lastStatus() const noexcept {
        return m_status;
    }
    [[nodiscard]] const ExoLinkStats& stats() const noexcept { return m_stats; }
    [[nodiscard]] ExoLink& link() noexcept { return *m_link; }

    /// Queues new finger targets. A newer setTargets replaces a queued (not yet sent) one. The
    /// device refuses them (commandFailed, Safety) unless every servo is powered (powerOn()).
    /// Errors: DeviceNotFound when not connected; Safety when a target lies outside the device
    /// limits or the speed is 0 or above the device cap.
    [[nodiscard]] Result<void> setTargets(const exo::TargetsCommand& command);
    [[nodiscard]] Result<void> setMode(exo::DeviceMode mode);
    /// Sends an e-stop at once, ahead of and instead of everything queued (those commands fail
    /// with Safety). Also valid while connecting. Error: DeviceNotFound when the link is closed.
    [[nodiscard]] Result<void> emergencyStop();
    /// emergencyStop() from any thread, without waiting: at once on the controller's thread,
    /// otherwise posted to it (queued). A failure is reported as commandFailed(EStop, error).
    void requestEmergencyStop() noexcept;
    /// CLEAR_ESTOP / CLEAR_FAULTS: release latches; the servos stay as they are (an e-stop left
    /// them unpowered: powerOn() next). Refused by the device without a live heartbeat.
    [[nodiscard]] Result<void> clearEmergencyStop();
    [[nodiscard]] Result<void> clearFaults();
    /// POWER_ON: powers every unpowered servo at `anglesDeci` (0.1°), where the therapist has
    /// confirmed the fingers are (or, for a finger with position feedback, its measured angle,
    /// which the device then checks). Powered servos are left alone. Errors: DeviceNotFound when
    /// not connected; Safety when an angle lies outside the device limits.
    [[nodiscard]] Result<void>
    powerOn(const std::array<std::uint16_t, exo::kFingerCount>& anglesDeci);
    /// powerOn() with every finger at its open (minimum) limit: only after the therapist has
    /// confirmed that the hand is open and relaxed.
    [[nodiscard]] Result<void> powerOnOpen();
    [[nodiscard]] Result<void> requestStatus();

Q_SIGNALS:
    /// Handshake done and the first status of this connection received (lastStatus() is set).
    /// Emitted again after the controller re-handshakes a restarted device.
    void connected(const neurohand::engine::exo::DeviceInfo& info);
    /// Handshake failed (wrong protocol version, no reply, open error).
    void connectionFailed(const neurohand::Error& error);
    /// The connection was lost (port error or link timeout) or stop() was called.
    void disconnected(const QString& reason);
    void statusReceived(const neurohand::engine::exo::DeviceStatus& status);
    /// New fault bits appeared in a status.
    void faultsRaised(std::uint16_t newFaults, std::uint16_t allFaults);
    /// The fault bits differ from the previous status (across connections too): bits that
    /// appear and bits that vanish (a vanished e-stop bit means the latch was released).
    void faultsChanged(std::uint16_t previous, std::uint16_t current);
    /// The device restarted unexpectedly: its boot identity changed within a connection or
    /// between two connections of this controller, or it answered HELLO_REQUIRED (the controller
    /// then re-handshakes by itself; connected() follows). `reason`: plain English, naming the
    /// reset cause when known. The restarted device has every servo unpowered.
    void deviceRestarted(const QString& reason);
    /// The device acknowledged a SET_TARGETS: the targets it accepted.
    void targetsAcknowledged(const neurohand::engine::exo::TargetsCommand& command);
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
        int corrupted = 0; ///< copies the device answered with NACK BAD_CRC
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
    /// SET_MODE idle once, not retransmitted, when connected: the hand relaxes at once (stop,
    /// and a link that stopped answering).
    void sayIdle();
    void dropConnection(const QString& reason);
    void runEmergencyStop();
    void onHelloReply(const exo::Frame& frame);
    void onDeviceRestart(std::optional<exo::ResetCause> cause);
    void failAllCommands(const Error& error);
    std::uint8_t nextSeq();

    std::unique_ptr<ExoLink> m_link;
    ExoControllerOptions m_options;
    State m_state = State::Stopped;
    exo::FrameParser m_parser;
    std::optional<exo::DeviceInfo> m_info;
    std::optional<exo::DeviceStatus> m_status;
    std::optional<exo::BootId> m_lastBoot; ///< the device boot this controller last talked to
    std::uint16_t m_lastFaults = 0;        ///< fault bits of the last status (any connection)
    bool m_handshakeDone = false;          ///< HELLO reply of this connection received
    std::string m_unreadableStatus;        ///< why the last STATUS of this handshake did not decode
    bool m_restartPending = false;         ///< HELLO_REQUIRED seen: report with the reset cause
    std::deque<Pending> m_queue;
    std::optional<Pending> m_inFlight;
    std::uint8_t m_seq = 0;
    std::uint8_t m_helloSeq = 0;
    int m_helloAttempts = 0;
    QTimer m_ackTimer;
    QTimer m_heartbeatTimer;
    QTimer m_reconnectTimer;
    std::string m_lastOpenFailure; ///< the last reconnect's open error, logged once
    QElapsedTimer m_sinceLastFrame;
    QElapsedTimer m_sinceHeartbeatTick; ///< the heartbeat timer's last tick
    qint64 m_hostStalledMs = 0;         ///< this thread's own stalls since the last frame
    ExoLinkStats m_stats;
};

} // namespace neurohand::engine
