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
    return kDeviceInfoSize;
}

bool decodeDeviceInfo(const std::uint8_t* in, std::size_t size, DeviceInfo& out) noexcept {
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
    return kStatusSize;
}

bool decodeStatus(const std::uint8_t* in, std::size_t size, DeviceStatus& out) noexcept {
    if (size != kStatusSize || !isValidMode(in[22]) || in[23] > 3 || in[29] > 1) {
        return false;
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
    }
    return "unknown";
}

} // namespace neurohand::engine::exo
