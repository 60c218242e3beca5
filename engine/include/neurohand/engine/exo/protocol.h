// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Portable firmware core (C++17, no heap): the message types of docs/exo-protocol.md and their
// little-endian payload codecs. Angles are in 0.1° ("deci-degrees"), speeds in °/s.

#include <array>
#include <cstddef>
#include <cstdint>

namespace neurohand::engine::exo {

/// Version of the wire protocol; HELLO carries it and the device refuses any other.
inline constexpr std::uint8_t kProtocolVersion = 1;
/// Fingers (servos) per hand: thumb, index, middle, ring, little.
inline constexpr std::size_t kFingerCount = 5;
/// Mechanical range of an FS90MG servo, in 0.1°. No limit may lie outside it.
inline constexpr std::uint16_t kServoTravelDeci = 1800;
/// Absolute ceiling for any configured speed cap, in °/s.
inline constexpr std::uint16_t kMaxSpeedCapDps = 180;
/// Sequence number the device uses for frames it sends on its own (fault reports); the host
/// never uses it.
inline constexpr std::uint8_t kUnsolicitedSeq = 0;

/// Command and response codes (the frame's command byte).
enum class Command : std::uint8_t {
    Hello = 0x01,         ///< host → device: u8 protocol version; reply HelloReply
    Heartbeat = 0x02,     ///< host → device: empty; reply Status; feeds the watchdog
    SetTargets = 0x03,    ///< host → device: 5 × u16 angle (0.1°), u16 speed (°/s); reply Ack
    SetMode = 0x04,       ///< host → device: u8 DeviceMode; reply Ack
    EStop = 0x05,         ///< host → device: empty; reply Ack; latches
    ClearEStop = 0x06,    ///< host → device: empty; reply Ack
    ClearFaults = 0x07,   ///< host → device: empty; reply Ack (watchdog, stall, brown-out, range)
    StatusRequest = 0x08, ///< host → device: empty; reply Status
    Ack = 0x80,           ///< device → host: u8 acknowledged command
    HelloReply = 0x81,    ///< device → host: DeviceInfo
    Status = 0x82,        ///< device → host: DeviceStatus
    Nack = 0xFF,          ///< device → host: u8 refused command, u8 NackCode
};

/// Why the device refused a frame (NACK payload byte 1).
enum class NackCode : std::uint8_t {
    BadCrc = 0x01,          ///< frame arrived corrupted: the host retransmits
    BadLength = 0x02,       ///< payload length wrong for the command
    UnknownCommand = 0x03,  ///< command byte not in this protocol version
    VersionMismatch = 0x04, ///< HELLO with another protocol version
    OutOfRange = 0x05,      ///< a target outside the calibrated limits
    SpeedLimit = 0x06,      ///< speed 0 or above the speed cap
    EStopLatched = 0x07,    ///< motion refused until ClearEStop
    Faulted = 0x08,         ///< motion refused until ClearFaults (watchdog, stall, brown-out)
    NoHeartbeat = 0x09,     ///< motion refused: no live heartbeat
    WrongMode = 0x0A,       ///< motion refused in Idle mode
    BadValue = 0x0B,        ///< a field holds an unknown value (mode byte)
};

/// Operating mode reported by the device. Idle relaxes the hand and refuses targets.
enum class DeviceMode : std::uint8_t {
    Idle = 0,
    Active = 1,
    PassiveAssist = 2,
    AssistAsNeeded = 3,
};

/// Fault bits of DeviceStatus::faults. All but EStop are cleared by ClearFaults.
enum FaultBits : std::uint16_t {
    kFaultRangeLimit = 1U << 0, ///< a target outside the limits was refused (informational)
    kFaultStall = 1U << 1,      ///< a servo stalled; that finger is unpowered (latched)
    kFaultWatchdog = 1U << 2,   ///< heartbeat lost while armed; the hand relaxed (latched)
    kFaultEStop = 1U << 3,      ///< e-stop latched; every servo unpowered
    kFaultBrownOut = 1U << 4,   ///< servo supply under threshold; every servo unpowered (latched)
};
/// Faults that block motion.
inline constexpr std::uint16_t kBlockingFaults =
    kFaultStall | kFaultWatchdog | kFaultEStop | kFaultBrownOut;

/// What the fingers are doing (DeviceStatus::motion).
enum class MotionState : std::uint8_t {
    Holding = 0,  ///< every finger at its target
    Moving = 1,   ///< moving towards host targets
    Relaxing = 2, ///< watchdog or Idle: moving to open at the relax speed
    Stopped = 3,  ///< e-stop or brown-out: frozen and unpowered
};

/// Calibrated range of one finger in 0.1°; 0 is fully open (extension), larger is flexion.
struct FingerLimit {
    std::uint16_t minDeci = 0;
    std::uint16_t maxDeci = 1200;
};

/// HELLO reply: what the device is and how it is configured.
struct DeviceInfo {
    std::uint8_t protocolVersion = kProtocolVersion;
    std::array<std::uint8_t, 3> firmwareVersion{}; ///< major, minor, patch
    std::uint8_t fingerCount = kFingerCount;
    std::array<FingerLimit, kFingerCount> limits{};
    std::uint16_t speedCapDps = 60;       ///< no finger moves faster, °/s
    std::uint16_t relaxSpeedDps = 30;     ///< speed of the watchdog relax, °/s
    std::uint16_t accelerationDps2 = 240; ///< ramp, °/s²
    std::uint16_t heartbeatTimeoutMs = 250;
};

/// SET_TARGETS payload.
struct TargetsCommand {
    std::array<std::uint16_t, kFingerCount> targetsDeci{};
    std::uint16_t speedDps = 0;
};

/// STATUS payload.
struct DeviceStatus {
    std::array<std::uint16_t, kFingerCount> anglesDeci{};  ///< commanded servo outputs now
    std::array<std::uint16_t, kFingerCount> targetsDeci{}; ///< where each finger is heading
    std::uint16_t speedDps = 0;                            ///< speed limit of the current motion
    DeviceMode mode = DeviceMode::Idle;
    MotionState motion = MotionState::Holding;
    std::uint8_t powerMask = 0; ///< bit i: servo i powered
    std::uint16_t faults = 0;   ///< FaultBits
    std::uint16_t supplyMv = 0; ///< last reported servo supply, 0 = not measured
    bool heartbeatLive = false;
};

/// Payload sizes, in bytes.
inline constexpr std::size_t kHelloSize = 1;
inline constexpr std::size_t kSetTargetsSize = 12;
inline constexpr std::size_t kSetModeSize = 1;
inline constexpr std::size_t kAckSize = 1;
inline constexpr std::size_t kNackSize = 2;
inline constexpr std::size_t kDeviceInfoSize = 33;
inline constexpr std::size_t kStatusSize = 30;

/// Little-endian helpers.
inline void putU16(std::uint8_t* out, std::uint16_t v) noexcept {
    out[0] = static_cast<std::uint8_t>(v & 0xFFU);
    out[1] = static_cast<std::uint8_t>(v >> 8U);
}
[[nodiscard]] inline std::uint16_t getU16(const std::uint8_t* in) noexcept {
    return static_cast<std::uint16_t>(in[0] | (in[1] << 8U));
}

/// Payload codecs. encode* write exactly k*Size bytes and return that size; decode* return false
/// when `size` is wrong or a field holds an unknown value. Pure functions, any thread.
std::size_t encodeTargets(const TargetsCommand& in, std::uint8_t* out) noexcept;
[[nodiscard]] bool decodeTargets(const std::uint8_t* in, std::size_t size,
                                 TargetsCommand& out) noexcept;
std::size_t encodeDeviceInfo(const DeviceInfo& in, std::uint8_t* out) noexcept;
[[nodiscard]] bool decodeDeviceInfo(const std::uint8_t* in, std::size_t size,
                                    DeviceInfo& out) noexcept;
std::size_t encodeStatus(const DeviceStatus& in, std::uint8_t* out) noexcept;
[[nodiscard]] bool decodeStatus(const std::uint8_t* in, std::size_t size,
                                DeviceStatus& out) noexcept;

/// True for a mode byte this protocol version knows.
[[nodiscard]] bool isValidMode(std::uint8_t mode) noexcept;

/// Stable lower-case names for logs and the CLI ("set-targets", "out-of-range", "idle", ...).
[[nodiscard]] const char* commandName(std::uint8_t command) noexcept;
[[nodiscard]] const char* nackName(std::uint8_t code) noexcept;
[[nodiscard]] const char* modeName(DeviceMode mode) noexcept;
[[nodiscard]] const char* motionName(MotionState motion) noexcept;

} // namespace neurohand::engine::exo
