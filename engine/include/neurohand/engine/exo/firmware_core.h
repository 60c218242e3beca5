// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Portable firmware core (C++17, no heap, no exceptions, no Arduino or Qt headers). The host tests,
// the simulated exoskeleton and the Arduino sketch in packaging/firmware/ all run this one class.

#include <neurohand/engine/exo/firmware_storage.h>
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
/// Firmware version reported in HELLO_REPLY: compiled in, never read from EEPROM.
inline constexpr std::array<std::uint8_t, 3> kFirmwareVersion{{2, 2, 0}};
/// A CLEAR_* with the seq of the previous CLEAR_* of the same command, arriving less than this
/// after it, is a retransmission (docs/exo-protocol.md, "Duplicates and stale clears"), ms.
inline constexpr std::uint32_t kDuplicateWindowMs = 1000;
/// Position feedback: a reading older than this is missing, ms.
inline constexpr std::uint32_t kMeasurementMaxAgeMs = 100;
/// Position feedback: POWER_ON refuses an angle further than this from the measured one, 0.1°.
inline constexpr std::uint16_t kPowerOnToleranceDeci = 100;
/// Position feedback: measured and commanded angle apart by more than this (0.1°) for
/// kStallMs, or no reading for kStallMs, while powered → stall.
inline constexpr std::uint16_t kStallErrorDeci = 150;
inline constexpr std::uint32_t kStallMs = 300;
/// Allowed servo brown-out thresholds, mV (5 V servo rail).
inline constexpr std::uint16_t kMinBrownOutMv = 3000;
inline constexpr std::uint16_t kMaxBrownOutMv = 5000;

/// What the board tells the core at boot.
struct BootInfo {
    ResetCause resetCause = ResetCause::Unknown;
    std::uint32_t nonce = 0; ///< random number drawn at this boot (esp_random() on the board)
};

/// Calibration and limits, kept in EEPROM on the board.
struct FirmwareConfig {
    std::array<FingerLimit, kFingerCount> limits{
        {{0, 1200}, {0, 1200}, {0, 1200}, {0, 1200}, {0, 1200}}};
    std::uint16_t speedCapDps = kDefaultSpeedCapDps;
    std::uint16_t relaxSpeedDps = kDefaultRelaxSpeedDps;
    std::uint16_t accelerationDps2 = kDefaultAccelerationDps2;
    std::uint16_t heartbeatTimeoutMs = kDefaultHeartbeatTimeoutMs;
    std::uint16_t brownOutMv = 4300; ///< servo rail below this → brown-out fault
    /// Bit i: finger i has position feedback (wiring, set by the sketch from its pin table).
    std::uint8_t feedbackMask = 0;
};

/// True when `config` is safe to run: every limit inside 0..kServoTravelDeci with min < max,
/// 0 < relax ≤ cap ≤ kMaxSpeedCapDps, acceleration > 0, 50 ≤ heartbeat timeout ≤ 1000 ms,
/// kMinBrownOutMv ≤ brownOutMv ≤ kMaxBrownOutMv, feedbackMask within the five fingers.
[[nodiscard]] bool isValidConfig(const FirmwareConfig& config) noexcept;

/// The INFO a board running `config` reports, without its boot fields (boot, reset cause):
/// FirmwareCore::info() adds those. The host reads the hand's limits from it
/// (HandLimits::fromDeviceInfo) before a board has answered, e.g. for the firmware's defaults.
[[nodiscard]] DeviceInfo infoOf(const FirmwareConfig& config) noexcept;

/// The firmware: protocol handling, targets, limits, speed ramp, heartbeat watchdog, e-stop,
/// fault hooks. Time is a millisecond counter supplied by the caller (millis() on the board, a
/// steady clock on the host); it may wrap.
///
/// Safety contract (docs/exo-protocol.md "Safety rules", tested in tests/engine/exo):
/// - no output angle ever leaves the configured limits; no finger moves faster than the speed cap;
/// - the servos boot unpowered; a servo is powered only by POWER_ON (after HELLO, with a live
///   heartbeat), at the commanded (or measured) angle; nothing else ever powers one;
/// - an unpowered servo's output never changes; targets are accepted only with a live heartbeat,
///   no latched fault, a non-Idle mode and every servo powered;
/// - when no heartbeat arrived for heartbeatTimeoutMs, tick() stops every flexing finger at once
///   and relaxes the hand to open (minimum angle) at the relax speed, and the mode becomes Idle;
///   when a mode other than Idle was set, kFaultWatchdog latches;
/// - e-stop freezes every output in the same call and unpowers the servos; the latch is kept in
///   `storage`, so a reset while latched stays latched.
///
/// Not thread-safe: call every method from one thread (the board's loop, or a test thread).
class FirmwareCore {
public:
    /// Boots: every servo unpowered (outputs nominally at the open angle), Idle, no HELLO, no
    /// heartbeat; increments the boot counter in `storage` and restores the e-stop latch from
    /// it. An invalid `config` is replaced by the defaults (and configValid() reports false).
    /// `storage` must outlive the core.
    FirmwareCore(const FirmwareConfig& config, FirmwareStorage& storage, const BootInfo& boot,
                 std::uint32_t nowMs) noexcept;

    /// Parses received bytes and handles every complete frame; replies go to the output buffer.
    void receive(const std::uint8_t* data, std::size_t size, std::uint32_t nowMs) noexcept;

    /// Control tick (call every ~10 ms): watchdog, then the speed-limited ramp of every finger.
    void tick(std::uint32_t nowMs) noexcept;

    /// Moves up to `capacity` pending output bytes to `out`; returns how many.
    std::size_t takeOutput(std::uint8_t* out, std::size_t capacity) noexcept;
    [[nodiscard]] std::size_t pendingOutput() const noexcept { return m_txSize; }

    /// Hardware hooks. A supply falling under config().brownOutMv latches kFaultBrownOut and
    /// unpowers every servo (one latch event per fall; CLEAR_FAULTS is refused with FAULTED while
    /// the latest reading is still under it); a stall latches kFaultStall and unpowers that finger
    /// (only a finger with position feedback can stall: reportStall() of another finger is
    /// ignored). Each new fault is reported with an unsolicited Status.
    void reportSupplyMv(std::uint16_t supplyMv) noexcept;
    void reportStall(std::size_t finger) noexcept;
    void emergencyStop() noexcept;
    /// The board's e-stop button as a level (call every loop): the press latches like
    /// emergencyStop() (one latch event per press), and while it stays pressed (or its wire is
    /// cut) CLEAR_ESTOP is refused with ESTOP_LATCHED.
    void setEStopButton(bool pressed) noexcept;
    /// Position feedback of a finger in config().feedbackMask (0.1° of finger angle, after the
    /// calibration of the sketch); call every tick. Ignored for other fingers. POWER_ON powers a
    /// feedback finger at this angle, and tick() detects a stall from it.
    void reportMeasuredDeci(std::size_t finger, std::uint16_t angleDeci,
                            std::uint32_t nowMs) noexcept;

    /// Servo outputs for the driver: the commanded angle (°, 0.1° on the wire) and power.
    [[nodiscard]] float outputDeg(std::size_t finger) const noexcept;
    [[nodiscard]] std::uint16_t outputDeci(std::size_t finger) const noexcept;
    [[nodiscard]] bool servoPowered(std::size_t finger) const noexcept;

    [[nodiscard]] DeviceStatus status(std::uint32_t nowMs) const noexcept;
    [[nodiscard]] DeviceInfo info() const noexcept;
    [[nodiscard]] const FirmwareConfig& config() const noexcept { return m_config; }
    [[nodiscard]] bool configValid() const noexcept { return m_configValid; }
    [[nodiscard]] bool heartbeatLive(std::uint32_t nowMs) const noexcept;
    [[nodiscard]] bool helloSeen() const noexcept { return m_helloSeen; }
    [[nodiscard]] const BootId& bootId() const noexcept { return m_boot; }
    /// False while a state change could not be written to the storage yet (retried every tick).
    [[nodiscard]] bool storageInSync() const noexcept { return !m_storageDirty; }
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
        bool powered = false;
        bool stalled = false;
        std::uint16_t measuredDeci = kNoMeasurement;
        std::uint32_t measuredAtMs = 0;
        std::uint32_t stallSinceMs = 0;
        bool stallTiming = false;
    };
    struct ClearRecord {
        bool valid = false;
        std::uint8_t seq = 0;
        std::uint32_t atMs = 0;
        std::uint32_t latchEvents = 0;
    };

    void handleFrame(const Frame& frame, std::uint32_t nowMs) noexcept;
    void handleSetTargets(const Frame& frame, std::uint32_t nowMs) noexcept;
    void handlePowerOn(const Frame& frame, std::uint32_t nowMs) noexcept;
    void handleClear(const Frame& frame, std::uint32_t nowMs) noexcept;
    [[nodiscard]] bool hasFeedback(std::size_t finger) const noexcept;
    [[nodiscard]] bool measurementFresh(std::size_t finger, std::uint32_t nowMs) const noexcept;
    void checkStalls(std::uint32_t nowMs) noexcept;
    void latchEvent() noexcept;
    void persist() noexcept;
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
    FirmwareStorage& m_storage;
    PersistentState m_persist;
    bool m_storageDirty = false;
    BootId m_boot;
    ResetCause m_resetCause = ResetCause::Unknown;
    bool m_helloSeen = false;
    bool m_eStopButton = false;
    bool m_supplyLow = false; ///< the last supply reading was below the brown-out threshold
    /// Latch events (e-stop, blocking fault) since boot, and whether a heartbeat arrived after
    /// the newest one: a CLEAR_* needs it.
    std::uint32_t m_latchEvents = 0;
    bool m_heartbeatSinceLatch = false;
    std::array<ClearRecord, 2> m_lastClear{}; ///< [0] CLEAR_ESTOP, [1] CLEAR_FAULTS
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
    // Room for a reply to every frame the parser can hold at once (140 bytes: 23 frames) as a
    // STATUS, plus unsolicited reports.
    std::array<std::uint8_t, 1536> m_tx{};
    std::size_t m_txSize = 0;
    std::uint32_t m_txDropped = 0;
};

} // namespace neurohand::engine::exo
