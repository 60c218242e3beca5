// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Portable firmware core (C++17, no heap, no exceptions, no Arduino or Qt headers). The host tests,
// the simulated exoskeleton and the Arduino sketch in packaging/firmware/ all run this one class.

#include <neurohand/engine/exo/frame.h>
#include <neurohand/engine/exo/protocol.h>

#include <array>
#include <cstddef>
#include <cstdint>

namespace neurohand::engine::exo {

/// Default speed cap, °/s: a full 120° flexion takes 2 s, slow enough for a patient to follow.
inline constexpr std::uint16_t kDefaultSpeedCapDps = 60;
/// Default watchdog relax speed, °/s (half the cap).
inline constexpr std::uint16_t kDefaultRelaxSpeedDps = 30;
/// Default acceleration of the speed ramp, °/s².
inline constexpr std::uint16_t kDefaultAccelerationDps2 = 240;
/// Heartbeat watchdog timeout, ms.
inline constexpr std::uint16_t kDefaultHeartbeatTimeoutMs = 250;
/// Longest time step a tick integrates, ms: a late tick moves less, never further.
inline constexpr std::uint32_t kMaxTickStepMs = 50;

/// Calibration and limits, kept in EEPROM on the board.
struct FirmwareConfig {
    std::array<FingerLimit, kFingerCount> limits{
        {{0, 1200}, {0, 1200}, {0, 1200}, {0, 1200}, {0, 1200}}};
    std::uint16_t speedCapDps = kDefaultSpeedCapDps;
    std::uint16_t relaxSpeedDps = kDefaultRelaxSpeedDps;
    std::uint16_t accelerationDps2 = kDefaultAccelerationDps2;
    std::uint16_t heartbeatTimeoutMs = kDefaultHeartbeatTimeoutMs;
    std::uint16_t brownOutMv = 4300; ///< servo rail below this → brown-out fault
    std::array<std::uint8_t, 3> firmwareVersion{{1, 0, 0}};
};

/// True when `config` is safe to run: every limit inside 0..kServoTravelDeci with min < max,
/// 0 < relax ≤ cap ≤ kMaxSpeedCapDps, acceleration > 0, 50 ≤ heartbeat timeout ≤ 1000 ms.
[[nodiscard]] bool isValidConfig(const FirmwareConfig& config) noexcept;

/// The firmware: protocol handling, targets, limits, speed ramp, heartbeat watchdog, e-stop,
/// fault hooks. Time is a millisecond counter supplied by the caller (millis() on the board, a
/// steady clock on the host); it may wrap.
///
/// Safety contract (tested in tests/engine/exo):
/// - no output angle ever leaves the configured limits; no finger moves faster than the speed cap;
/// - targets are accepted only with a live heartbeat, no latched fault and a non-Idle mode;
/// - when no heartbeat arrived for heartbeatTimeoutMs, tick() stops every flexing finger at once
///   and relaxes the hand to open (minimum angle) at the relax speed, and the mode becomes Idle;
///   when a mode other than Idle was set, kFaultWatchdog latches;
/// - e-stop freezes every output in the same call and unpowers the servos until ClearEStop.
///
/// Not thread-safe: call every method from one thread (the board's loop, or a test thread).
class FirmwareCore {
public:
    /// Starts relaxed at the open position, Idle, without heartbeat. An invalid `config` is
    /// replaced by the defaults (and configValid() reports false).
    explicit FirmwareCore(const FirmwareConfig& config, std::uint32_t nowMs) noexcept;

    /// Parses received bytes and handles every complete frame; replies go to the output buffer.
    void receive(const std::uint8_t* data, std::size_t size, std::uint32_t nowMs) noexcept;

    /// Control tick (call every ~10 ms): watchdog, then the speed-limited ramp of every finger.
    void tick(std::uint32_t nowMs) noexcept;

    /// Moves up to `capacity` pending output bytes to `out`; returns how many.
    std::size_t takeOutput(std::uint8_t* out, std::size_t capacity) noexcept;
    [[nodiscard]] std::size_t pendingOutput() const noexcept { return m_txSize; }

    /// Hardware hooks. A supply under config().brownOutMv latches kFaultBrownOut and unpowers
    /// every servo; a stall latches kFaultStall and unpowers that finger. A local e-stop button
    /// behaves like the EStop command. Each new fault is reported with an unsolicited Status.
    void reportSupplyMv(std::uint16_t supplyMv) noexcept;
    void reportStall(std::size_t finger) noexcept;
    void emergencyStop() noexcept;

    /// Servo outputs for the driver: the commanded angle (°, 0.1° on the wire) and power.
    [[nodiscard]] float outputDeg(std::size_t finger) const noexcept;
    [[nodiscard]] std::uint16_t outputDeci(std::size_t finger) const noexcept;
    [[nodiscard]] bool servoPowered(std::size_t finger) const noexcept;

    [[nodiscard]] DeviceStatus status(std::uint32_t nowMs) const noexcept;
    [[nodiscard]] DeviceInfo info() const noexcept;
    [[nodiscard]] const FirmwareConfig& config() const noexcept { return m_config; }
    [[nodiscard]] bool configValid() const noexcept { return m_configValid; }
    [[nodiscard]] bool heartbeatLive(std::uint32_t nowMs) const noexcept;
    [[nodiscard]] const FrameParser::Stats& parserStats() const noexcept {
        return m_parser.stats();
    }
    /// Output frames dropped because the output buffer was full.
    [[nodiscard]] std::uint32_t droppedOutputFrames() const noexcept { return m_txDropped; }

private:
    struct Finger {
        float posDeg = 0.0F;
        float velDps = 0.0F;
        float targetDeg = 0.0F;
        float speedDps = 0.0F;
        bool powered = true;
        bool stalled = false;
    };

    void handleFrame(const Frame& frame, std::uint32_t nowMs) noexcept;
    void handleSetTargets(const Frame& frame, std::uint32_t nowMs) noexcept;
    void send(std::uint8_t seq, Command command, const std::uint8_t* payload,
              std::size_t size) noexcept;
    void ack(const Frame& frame) noexcept;
    void nack(std::uint8_t seq, std::uint8_t command, NackCode code) noexcept;
    void sendStatus(std::uint8_t seq, std::uint32_t nowMs) noexcept;
    void raiseFault(std::uint16_t bit) noexcept;
    void checkWatchdog(std::uint32_t nowMs) noexcept;
    void relaxToOpen() noexcept;
    void freezeAll(bool unpower) noexcept;
    [[nodiscard]] float minDeg(std::size_t finger) const noexcept;
    [[nodiscard]] float maxDeg(std::size_t finger) const noexcept;

    FirmwareConfig m_config;
    bool m_configValid = true;
    std::array<Finger, kFingerCount> m_fingers{};
    FrameParser m_parser;
    DeviceMode m_mode = DeviceMode::Idle;
    std::uint16_t m_faults = 0;
    std::uint16_t m_supplyMv = 0;
    bool m_heartbeatSeen = false;
    bool m_relaxing = false;
    std::uint32_t m_lastHeartbeatMs = 0;
    std::uint32_t m_lastTickMs = 0;
    std::uint32_t m_nowMs = 0;
    std::array<std::uint8_t, 512> m_tx{};
    std::size_t m_txSize = 0;
    std::uint32_t m_txDropped = 0;
};

} // namespace neurohand::engine::exo
