// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Portable firmware core (C++17, no heap): the message types of docs/exo-protocol.md and their
// little-endian payload codecs. Angles are in 0.1° ("deci-degrees"), speeds in °/s.

#include <array>
#include <cstddef>
#include <cstdint>

namespace neurohand::engine::exo {

/// Version of the wire protocol; HELLO carries it and the device refuses any other. Version 2
/// (docs/exo-protocol.md, "Versions") adds the boot identity, POWER_ON and the HELLO rule; the
/// host refuses version-1 devices.
inline constexpr std::uint8_t kProtocolVersion = 2;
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
    PowerOn = 0x09,       ///< host → device: 5 × u16 angle (0.1°) to power at; reply Ack
    Ack = 0x80,           ///< device → host: u8 acknowledged command
    HelloReply = 0x81,    ///< device → host: DeviceInfo
    Status = 0x82,        ///< device → host: DeviceStatus
    Nack = 0xFF,          ///< device → host: u8 refused command, u8 NackCode
};

/// Why the device refused a frame (NACK payload byte 1).
enum class NackCode : std::uint8_t {
    BadCrc = 0x01,           ///< frame arrived corrupted: the host retransmits
    BadLength = 0x02,        ///< payload length wrong for the command
    UnknownCommand = 0x03,   ///< command byte not in this protocol version
    VersionMismatch = 0x04,  ///< HELLO with another protocol version
    OutOfRange = 0x05,       ///< a target outside the calibrated limits
    SpeedLimit = 0x06,       ///< speed 0 or above the speed cap
    EStopLatched = 0x07,     ///< motion refused until ClearEStop
    Faulted = 0x08,          ///< motion refused until ClearFaults (watchdog, stall, brown-out)
    NoHeartbeat = 0x09,      ///< motion refused: no live heartbeat
    WrongMode = 0x0A,        ///< motion refused in Idle mode
    BadValue = 0x0B,         ///< a field holds an unknown value (mode byte)
    HelloRequired = 0x0C,    ///< no HELLO since this boot: the device restarted (v2)
    NotPowered = 0x0D,       ///< motion refused: a servo is unpowered, POWER_ON first (v2)
    StaleClear = 0x0E,       ///< a CLEAR_* retransmitted across a newer latch (v2)
    PositionMismatch = 0x0F, ///< POWER_ON angle ≠ measured angle of a feedback finger (v2)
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
/// Blocking faults that stop the hand where it is, unpowered (every finger, or the stalled
/// one); the other, WATCHDOG, relaxes it to open, still powered.
inline constexpr std::uint16_t kUnpoweringFaults = kFaultStall | kFaultEStop | kFaultBrownOut;

/// What the fingers are doing (DeviceStatus::motion).
enum class MotionState : std::uint8_t {
    Holding = 0,   ///< every finger at its target
    Moving = 1,    ///< moving towards host targets
    Relaxing = 2,  ///< watchdog or Idle: moving to open at the relax speed
    Stopped = 3,   ///< e-stop or brown-out: frozen and unpowered
    Unpowered = 4, ///< no fault, but no servo powered: waiting for POWER_ON (v2)
};

/// Why the device last started (DeviceInfo/DeviceStatus::resetCause).
enum class ResetCause : std::uint8_t {
    Unknown = 0,
    PowerOn = 1,  ///< supply switched on (on an ESP32 also the EN pin, i.e. DTR/RTS auto-reset)
    External = 2, ///< reset pin, where the chip can tell it apart from power-on
    Software = 3, ///< firmware restart (after an update, or on request)
    Panic = 4,    ///< crash / exception
    Watchdog = 5, ///< the board's task or interrupt watchdog (a hung loop)
    BrownOut = 6, ///< the MCU's own supply dipped
};

/// Identity of one boot of the device: a counter kept in non-volatile storage (incremented at
/// every boot) and a random number drawn at boot. Equal identities mean the same boot.
struct BootId {
    std::uint32_t counter = 0;
    std::uint32_t nonce = 0;
    friend bool operator==(const BootId& a, const BootId& b) noexcept {
        return a.counter == b.counter && a.nonce == b.nonce;
    }
    friend bool operator!=(const BootId& a, const BootId& b) noexcept { return !(a == b); }
};

/// DeviceStatus::measuredDeci of a finger without position feedback.
inline constexpr std::uint16_t kNoMeasurement = 0xFFFF;
/// DeviceStatus::measuredDeci of a feedback finger whose reading is missing or stale.
inline constexpr std::uint16_t kMeasurementMissing = 0xFFFE;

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
    BootId boot;                                 ///< this boot of the device (v2)
    ResetCause resetCause = ResetCause::Unknown; ///< why it booted (v2)
    std::uint8_t feedbackMask = 0;               ///< bit i: finger i has position feedback (v2)
    std::uint16_t brownOutMv = 4300;             ///< servo supply threshold (v2)
};

/// True when the device can detect a stalled servo (some finger has position feedback). Without
/// it the STALL bit never appears and a UI must not claim stall protection.
[[nodiscard]] inline bool stallDetectionAvailable(const DeviceInfo& info) noexcept {
    return info.feedbackMask != 0;
}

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
    BootId boot;                                 ///< same as in the HELLO reply of this boot (v2)
    ResetCause resetCause = ResetCause::Unknown; ///< (v2)
    bool helloSeen = false;                      ///< a HELLO arrived since this boot (v2)
    /// Measured finger angle (position feedback), kNoMeasurement when the finger has none,
    /// kMeasurementMissing when its reading is stale (v2).
    std::array<std::uint16_t, kFingerCount> measuredDeci{
        {kNoMeasurement, kNoMeasurement, kNoMeasurement, kNoMeasurement, kNoMeasurement}};
};

/// Every servo powered / at least one powered (DeviceStatus::powerMask).
[[nodiscard]] inline bool allPowered(const DeviceStatus& s) noexcept {
    return (s.powerMask & ((1U << kFingerCount) - 1U)) == ((1U << kFingerCount) - 1U);
}
[[nodiscard]] inline bool anyPowered(const DeviceStatus& s) noexcept {
    return (s.powerMask & ((1U << kFingerCount) - 1U)) != 0;
}

/// Payload sizes, in bytes.
inline constexpr std::size_t kHelloSize = 1;
inline constexpr std::size_t kSetTargetsSize = 12;
inline constexpr std::size_t kSetModeSize = 1;
inline constexpr std::size_t kAckSize = 1;
inline constexpr std::size_t kNackSize = 2;
inline constexpr std::size_t kPowerOnSize = 10;
inline constexpr std::size_t kDeviceInfoSize = 45;
/// Size of a version-1 HELLO reply: decodeDeviceInfo() accepts it (only protocolVersion = 1 is
/// filled in) so that a host can tell the user to update the firmware.
inline constexpr std::size_t kDeviceInfoSizeV1 = 33;
inline constexpr std::size_t kStatusSize = 50;

/// Little-endian helpers.
inline void putU16(std::uint8_t* out, std::uint16_t v) noexcept {
    out[0] = static_cast<std::uint8_t>(v & 0xFFU);
    out[1] = static_cast<std::uint8_t>(v >> 8U);
}
[[nodiscard]] inline std::uint16_t getU16(const std::uint8_t* in) noexcept {
    return static_cast<std::uint16_t>(in[0] | (in[1] << 8U));
}
inline void putU32(std::uint8_t* out, std::uint32_t v) noexcept {
    putU16(out, static_cast<std::uint16_t>(v & 0xFFFFU));
    putU16(out + 2, static_cast<std::uint16_t>(v >> 16U));
}
[[nodiscard]] inline std::uint32_t getU32(const std::uint8_t* in) noexcept {
    return static_cast<std::uint32_t>(getU16(in)) |
           (static_cast<std::uint32_t>(getU16(in + 2)) << 16U);
}

/// Payload codecs. encode* write exactly k*Size bytes and return that size; decode* return false
/// when `size` is wrong or a field holds an unknown value. Pure functions, any thread.
std::size_t encodeTargets(const TargetsCommand& in, std::uint8_t* out) noexcept;
[[nodiscard]] bool decodeTargets(const std::uint8_t* in, std::size_t size,
                                 TargetsCommand& out) noexcept;
std::size_t encodePowerOn(const std::array<std::uint16_t, kFingerCount>& anglesDeci,
                          std::uint8_t* out) noexcept;
[[nodiscard]] bool decodePowerOn(const std::uint8_t* in, std::size_t size,
                                 std::array<std::uint16_t, kFingerCount>& out) noexcept;
std::size_t encodeDeviceInfo(const DeviceInfo& in, std::uint8_t* out) noexcept;
[[nodiscard]] bool decodeDeviceInfo(const std::uint8_t* in, std::size_t size,
                                    DeviceInfo& out) noexcept;
std::size_t encodeStatus(const DeviceStatus& in, std::uint8_t* out) noexcept;

/// A DeviceStatus byte with a closed range (docs/exo-protocol.md: no reserved values): a STATUS
/// holding a larger value there does not decode.
struct StatusByteRange {
    std::size_t offset;
    const char* name;
    std::uint8_t max;
};
inline constexpr std::array<StatusByteRange, 4> kStatusByteRanges{{
    {22, "mode", static_cast<std::uint8_t>(DeviceMode::AssistAsNeeded)},
    {23, "motion", static_cast<std::uint8_t>(MotionState::Unpowered)},
    {29, "heartbeat flag", 1},
    {39, "HELLO flag", 1},
}};

/// False, changing nothing, for a payload that is not kStatusSize bytes or has a byte of
/// kStatusByteRanges out of its range.
[[nodiscard]] bool decodeStatus(const std::uint8_t* in, std::size_t size,
                                DeviceStatus& out) noexcept;

/// True for a mode byte this protocol version knows.
[[nodiscard]] bool isValidMode(std::uint8_t mode) noexcept;

/// Stable lower-case names for logs and the CLI ("set-targets", "out-of-range", "idle", ...).
[[nodiscard]] const char* commandName(std::uint8_t command) noexcept;
[[nodiscard]] const char* nackName(std::uint8_t code) noexcept;
[[nodiscard]] const char* modeName(DeviceMode mode) noexcept;
[[nodiscard]] const char* motionName(MotionState motion) noexcept;
[[nodiscard]] const char* resetCauseName(ResetCause cause) noexcept;

} // namespace neurohand::engine::exo
