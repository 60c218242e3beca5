// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/exo/protocol.h>

namespace neurohand::engine::exo {

std::size_t encodeTargets(const TargetsCommand& in, std::uint8_t* out) noexcept {
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        putU16(out + 2 * i, in.targetsDeci[i]);
    }
    putU16(out + 10, in.speedDps);
    return kSetTargetsSize;
}

bool decodeTargets(const std::uint8_t* in, std::size_t size, TargetsCommand& out) noexcept {
    if (size != kSetTargetsSize) {
        return false;
    }
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        out.targetsDeci[i] = getU16(in + 2 * i);
    }
    out.speedDps = getU16(in + 10);
    return true;
}

std::size_t encodePowerOn(const std::array<std::uint16_t, kFingerCount>& anglesDeci,
                          std::uint8_t* out) noexcept {
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        putU16(out + 2 * i, anglesDeci[i]);
    }
    return kPowerOnSize;
}

bool decodePowerOn(const std::uint8_t* in, std::size_t size,
                   std::array<std::uint16_t, kFingerCount>& out) noexcept {
    if (size != kPowerOnSize) {
        return false;
    }
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        out[i] = getU16(in + 2 * i);
    }
    return true;
}

std::size_t encodeDeviceInfo(const DeviceInfo& in, std::uint8_t* out) noexcept {
    out[0] = in.protocolVersion;
    out[1] = in.firmwareVersion[0];
    out[2] = in.firmwareVersion[1];
    out[3] = in.firmwareVersion[2];
    out[4] = in.fingerCount;
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        putU16(out + 5 + 4 * i, in.limits[i].minDeci);
        putU16(out + 7 + 4 * i, in.limits[i].maxDeci);
    }
    putU16(out + 25, in.speedCapDps);
    putU16(out + 27, in.relaxSpeedDps);
    putU16(out + 29, in.accelerationDps2);
    putU16(out + 31, in.heartbeatTimeoutMs);
    putU32(out + 33, in.boot.counter);
    putU32(out + 37, in.boot.nonce);
    out[41] = static_cast<std::uint8_t>(in.resetCause);
    out[42] = in.feedbackMask;
    putU16(out + 43, in.brownOutMv);
    return kDeviceInfoSize;
}

namespace {
/// The reset cause is information for the operator: a value this host does not know (a newer
/// firmware's) reads as unknown instead of making the whole reply unreadable.
ResetCause resetCauseFromWire(std::uint8_t value) noexcept {
    return value <= static_cast<std::uint8_t>(ResetCause::BrownOut) ? static_cast<ResetCause>(value)
                                                                    : ResetCause::Unknown;
}
} // namespace

bool decodeDeviceInfo(const std::uint8_t* in, std::size_t size, DeviceInfo& out) noexcept {
    // A version-1 reply (33 bytes) decodes its common part, so that the host can name the
    // version it refuses.
    if (size == kDeviceInfoSizeV1 && in[0] == 1) {
        out = DeviceInfo{};
        out.protocolVersion = 1;
        return true;
    }
    if (size != kDeviceInfoSize) {
        return false;
    }
    out.protocolVersion = in[0];
    out.firmwareVersion = {in[1], in[2], in[3]};
    out.fingerCount = in[4];
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        out.limits[i].minDeci = getU16(in + 5 + 4 * i);
        out.limits[i].maxDeci = getU16(in + 7 + 4 * i);
    }
    out.speedCapDps = getU16(in + 25);
    out.relaxSpeedDps = getU16(in + 27);
    out.accelerationDps2 = getU16(in + 29);
    out.heartbeatTimeoutMs = getU16(in + 31);
    out.boot.counter = getU32(in + 33);
    out.boot.nonce = getU32(in + 37);
    out.resetCause = resetCauseFromWire(in[41]);
    out.feedbackMask = in[42];
    out.brownOutMv = getU16(in + 43);
    return true;
}

std::size_t encodeStatus(const DeviceStatus& in, std::uint8_t* out) noexcept {
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        putU16(out + 2 * i, in.anglesDeci[i]);
        putU16(out + 10 + 2 * i, in.targetsDeci[i]);
    }
    putU16(out + 20, in.speedDps);
    out[22] = static_cast<std::uint8_t>(in.mode);
    out[23] = static_cast<std::uint8_t>(in.motion);
    out[24] = in.powerMask;
    putU16(out + 25, in.faults);
    putU16(out + 27, in.supplyMv);
    out[29] = in.heartbeatLive ? 1 : 0;
    putU32(out + 30, in.boot.counter);
    putU32(out + 34, in.boot.nonce);
    out[38] = static_cast<std::uint8_t>(in.resetCause);
    out[39] = in.helloSeen ? 1 : 0;
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        putU16(out + 40 + 2 * i, in.measuredDeci[i]);
    }
    return kStatusSize;
}

bool decodeStatus(const std::uint8_t* in, std::size_t size, DeviceStatus& out) noexcept {
    if (size != kStatusSize) {
        return false;
    }
    for (const StatusByteRange& range : kStatusByteRanges) {
        if (in[range.offset] > range.max) {
            return false;
        }
    }
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        out.anglesDeci[i] = getU16(in + 2 * i);
        out.targetsDeci[i] = getU16(in + 10 + 2 * i);
    }
    out.speedDps = getU16(in + 20);
    out.mode = static_cast<DeviceMode>(in[22]);
    out.motion = static_cast<MotionState>(in[23]);
    out.powerMask = in[24];
    out.faults = getU16(in + 25);
    out.supplyMv = getU16(in + 27);
    out.heartbeatLive = in[29] == 1;
    out.boot.counter = getU32(in + 30);
    out.boot.nonce = getU32(in + 34);
    out.resetCause = resetCauseFromWire(in[38]);
    out.helloSeen = in[39] == 1;
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        out.measuredDeci[i] = getU16(in + 40 + 2 * i);
    }
    return true;
}

bool isValidMode(std::uint8_t mode) noexcept {
    return mode <= static_cast<std::uint8_t>(DeviceMode::AssistAsNeeded);
}

const char* commandName(std::uint8_t command) noexcept {
    switch (static_cast<Command>(command)) {
    case Command::Hello:
        return "hello";
    case Command::Heartbeat:
        return "heartbeat";
    case Command::SetTargets:
        return "set-targets";
    case Command::SetMode:
        return "set-mode";
    case Command::EStop:
        return "e-stop";
    case Command::ClearEStop:
        return "clear-e-stop";
    case Command::ClearFaults:
        return "clear-faults";
    case Command::StatusRequest:
        return "status-request";
    case Command::PowerOn:
        return "power-on";
    case Command::Ack:
        return "ack";
    case Command::HelloReply:
        return "hello-reply";
    case Command::Status:
        return "status";
    case Command::Nack:
        return "nack";
    }
    return "unknown";
}

const char* nackName(std::uint8_t code) noexcept {
    switch (static_cast<NackCode>(code)) {
    case NackCode::BadCrc:
        return "bad-crc";
    case NackCode::BadLength:
        return "bad-length";
    case NackCode::UnknownCommand:
        return "unknown-command";
    case NackCode::VersionMismatch:
        return "version-mismatch";
    case NackCode::OutOfRange:
        return "out-of-range";
    case NackCode::SpeedLimit:
        return "speed-limit";
    case NackCode::EStopLatched:
        return "e-stop-latched";
    case NackCode::Faulted:
        return "faulted";
    case NackCode::NoHeartbeat:
        return "no-heartbeat";
    case NackCode::WrongMode:
        return "wrong-mode";
    case NackCode::BadValue:
        return "bad-value";
    case NackCode::HelloRequired:
        return "hello-required";
    case NackCode::NotPowered:
        return "not-powered";
    case NackCode::StaleClear:
        return "stale-clear";
    case NackCode::PositionMismatch:
        return "position-mismatch";
    }
    return "unknown";
}

const char* modeName(DeviceMode mode) noexcept {
    switch (mode) {
    case DeviceMode::Idle:
        return "idle";
    case DeviceMode::Active:
        return "active";
    case DeviceMode::PassiveAssist:
        return "passive-assist";
    case DeviceMode::AssistAsNeeded:
        return "assist-as-needed";
    }
    return "unknown";
}

const char* motionName(MotionState motion) noexcept {
    switch (motion) {
    case MotionState::Holding:
        return "holding";
    case MotionState::Moving:
        return "moving";
    case MotionState::Relaxing:
        return "relaxing";
    case MotionState::Stopped:
        return "stopped";
    case MotionState::Unpowered:
        return "unpowered";
    }
    return "unknown";
}

const char* resetCauseName(ResetCause cause) noexcept {
    switch (cause) {
    case ResetCause::Unknown:
        return "unknown";
    case ResetCause::PowerOn:
        return "power-on";
    case ResetCause::External:
        return "reset-pin";
    case ResetCause::Software:
        return "software";
    case ResetCause::Panic:
        return "crash";
    case ResetCause::Watchdog:
        return "watchdog";
    case ResetCause::BrownOut:
        return "brown-out";
    }
    return "unknown";
}

} // namespace neurohand::engine::exo
