// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/exo/firmware_core.h>

#include <cmath>
#include <cstring>

namespace neurohand::engine::exo {

namespace {

constexpr float kArrivedDeg = 1e-3F;

float clampF(float v, float lo, float hi) noexcept {
    return v < lo ? lo : (v > hi ? hi : v);
}

} // namespace

bool isValidConfig(const FirmwareConfig& config) noexcept {
    for (const auto& limit : config.limits) {
        if (limit.minDeci >= limit.maxDeci || limit.maxDeci > kServoTravelDeci) {
            return false;
        }
    }
    return config.speedCapDps > 0 && config.speedCapDps <= kMaxSpeedCapDps &&
           config.relaxSpeedDps > 0 && config.relaxSpeedDps <= config.speedCapDps &&
           config.accelerationDps2 > 0 && config.heartbeatTimeoutMs >= 50 &&
           config.heartbeatTimeoutMs <= 1000 && config.brownOutMv >= kMinBrownOutMv &&
           config.brownOutMv <= kMaxBrownOutMv && (config.feedbackMask >> kFingerCount) == 0;
}

FirmwareCore::FirmwareCore(const FirmwareConfig& config, FirmwareStorage& storage,
                           const BootInfo& boot, std::uint32_t nowMs) noexcept
    : m_config(config)
    , m_configValid(isValidConfig(config))
    , m_storage(storage)
    , m_resetCause(boot.resetCause)
    , m_lastTickMs(nowMs)
    , m_nowMs(nowMs) {
    if (!m_configValid) {
        // The wiring (which fingers have feedback) is not calibration: keep it when it is sane.
        const std::uint8_t feedback = config.feedbackMask;
        m_config = FirmwareConfig{};
        m_config.feedbackMask = (feedback >> kFingerCount) == 0 ? feedback : 0;
    }
    // A hobby servo has no position feedback: powering it drives it to the commanded pulse at its
    // native speed from wherever the finger is. So nothing is powered until POWER_ON says where.
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        m_fingers[i].posDeg = minDeg(i);
        m_fingers[i].targetDeg = minDeg(i);
        m_fingers[i].speedDps = m_config.relaxSpeedDps;
    }
    switch (m_storage.load(m_persist)) {
    case StorageLoad::Ok:
        break;
    case StorageLoad::Blank:
        m_persist = PersistentState{};
        break;
    case StorageLoad::Error:
        m_persist = PersistentState{};
        m_persist.eStopLatched = true; // cannot know: fail safe
        break;
    }
    ++m_persist.bootCounter;
    m_boot = BootId{m_persist.bootCounter, boot.nonce};
    if (m_persist.eStopLatched) {
        m_faults = kFaultEStop;
        m_latchEvents = 1;
    }
    persist();
}

void FirmwareCore::persist() noexcept {
    m_storageDirty = !m_storage.save(m_persist);
}

float FirmwareCore::minDeg(std::size_t finger) const noexcept {
    return static_cast<float>(m_config.limits[finger].minDeci) / 10.0F;
}

float FirmwareCore::maxDeg(std::size_t finger) const noexcept {
    return static_cast<float>(m_config.limits[finger].maxDeci) / 10.0F;
}

bool FirmwareCore::hasFeedback(std::size_t finger) const noexcept {
    return (m_config.feedbackMask & (1U << finger)) != 0;
}

bool FirmwareCore::measurementFresh(std::size_t finger, std::uint32_t nowMs) const noexcept {
    const auto& f = m_fingers[finger];
    return f.measuredDeci != kNoMeasurement &&
           static_cast<std::uint32_t>(nowMs - f.measuredAtMs) <= kMeasurementMaxAgeMs;
}

bool FirmwareCore::heartbeatLive(std::uint32_t nowMs) const noexcept {
    return m_heartbeatSeen &&
           static_cast<std::uint32_t>(nowMs - m_lastHeartbeatMs) <= m_config.heartbeatTimeoutMs;
}

void FirmwareCore::receive(const std::uint8_t* data, std::size_t size,
                           std::uint32_t nowMs) noexcept {
    m_nowMs = nowMs;
    checkWatchdog(nowMs);
    m_parser.parse(data, size, [this, nowMs](ParseStatus status, const Frame& frame) {
        if (status == ParseStatus::Frame) {
            handleFrame(frame, nowMs);
        } else if (status == ParseStatus::BadCrc && frame.seq != kUnsolicitedSeq) {
            // Best effort: the header may itself be corrupted; a wrong NACK only causes one
            // harmless retransmission of an idempotent command.
            nack(frame.seq, frame.command, NackCode::BadCrc);
        }
    });
}

void FirmwareCore::handleFrame(const Frame& frame, std::uint32_t nowMs) noexcept {
    const auto command = static_cast<Command>(frame.command);
    const auto expectEmpty = [&]() {
        if (frame.length != 0) {
            nack(frame.seq, frame.command, NackCode::BadLength);
            return false;
        }
        return true;
    };
    // Rule 6: after a boot only HELLO, ESTOP and STATUS_REQUEST are served until a HELLO, so a
    // host that missed a reset learns it from its next frame.
    const auto needHello = [&]() {
        if (!m_helloSeen) {
            nack(frame.seq, frame.command, NackCode::HelloRequired);
            return false;
        }
        return true;
    };
    switch (command) {
    case Command::Hello: {
        if (frame.length != kHelloSize) {
            nack(frame.seq, frame.command, NackCode::BadLength);
            return;
        }
        if (frame.payload[0] != kProtocolVersion) {
            nack(frame.seq, frame.command, NackCode::VersionMismatch);
            return;
        }
        m_helloSeen = true;
        // A HELLO begins a connection: seq numbers are the host's per connection, so a clear
        // from a new host process is never taken for a copy of the previous process's.
        m_lastClear = {};
        std::uint8_t payload[kDeviceInfoSize];
        encodeDeviceInfo(info(), payload);
        send(frame.seq, Command::HelloReply, payload, sizeof payload);
        return;
    }
    case Command::Heartbeat:
        if (!expectEmpty() || !needHello()) {
            return;
        }
        m_heartbeatSeen = true;
        m_heartbeatSinceLatch = true;
        m_lastHeartbeatMs = nowMs;
        sendStatus(frame.seq, nowMs);
        return;
    case Command::SetTargets:
        if (frame.length != kSetTargetsSize) {
            nack(frame.seq, frame.command, NackCode::BadLength);
            return;
        }
        if (needHello()) {
            handleSetTargets(frame, nowMs);
        }
        return;
    case Command::SetMode:
        if (frame.length != kSetModeSize) {
            nack(frame.seq, frame.command, NackCode::BadLength);
            return;
        }
        if (!needHello()) {
            return;
        }
        if (!isValidMode(frame.payload[0])) {
            nack(frame.seq, frame.command, NackCode::BadValue);
            return;
        }
        m_mode = static_cast<DeviceMode>(frame.payload[0]);
        if (m_mode == DeviceMode::Idle && (m_faults & (kFaultEStop | kFaultBrownOut)) == 0) {
            relaxToOpen();
        }
        ack(frame);
        return;
    case Command::EStop:
        // Never refused: a payload (a host's padding, a corrupted length that still passed the
        // CRC) is ignored, so no frame that reads as ESTOP leaves the hand moving.
        // Its STATUS (the new latch) goes out before the ACK; when the send buffer could not
        // take that STATUS, no ACK either: the host's retransmission is then acknowledged, and
        // the latch is in every STATUS from then on.
        {
            const std::uint32_t droppedBefore = m_txDropped;
            emergencyStop();
            if (m_txDropped == droppedBefore) {
                ack(frame);
            }
        }
        return;
    case Command::ClearEStop:
    case Command::ClearFaults:
        if (expectEmpty() && needHello()) {
            handleClear(frame, nowMs);
        }
        return;
    case Command::StatusRequest:
        if (!expectEmpty()) {
            return;
        }
        sendStatus(frame.seq, nowMs);
        return;
    case Command::PowerOn:
        if (frame.length != kPowerOnSize) {
            nack(frame.seq, frame.command, NackCode::BadLength);
            return;
        }
        if (needHello()) {
            handlePowerOn(frame, nowMs);
        }
        return;
    case Command::Ack:
    case Command::HelloReply:
    case Command::Status:
    case Command::Nack:
        break;
    }
    nack(frame.seq, frame.command, NackCode::UnknownCommand);
}

void FirmwareCore::handleClear(const Frame& frame, std::uint32_t nowMs) noexcept {
    const bool clearEStop = static_cast<Command>(frame.command) == Command::ClearEStop;
    auto& last = m_lastClear[clearEStop ? 0 : 1];
    const bool retransmission = last.valid && last.seq == frame.seq &&
                                static_cast<std::uint32_t>(nowMs - last.atMs) < kDuplicateWindowMs;
    if (retransmission && last.latchEvents != m_latchEvents) {
        // A copy of a clear sent before the newest latch (e.g. the e-stop button): never
        // applied. The original stays the reference for further copies.
        nack(frame.seq, frame.command, NackCode::StaleClear);
        return;
    }
    if (!retransmission) {
        last = ClearRecord{true, frame.seq, nowMs, m_latchEvents};
    }
    if (!heartbeatLive(nowMs) || !m_heartbeatSinceLatch) {
        nack(frame.seq, frame.command, NackCode::NoHeartbeat);
        return;
    }
    if (clearEStop && m_eStopButton) {
        nack(frame.seq, frame.command, NackCode::EStopLatched); // the button is still pressed
        return;
    }
    if (!clearEStop && m_supplyLow) {
        nack(frame.seq, frame.command, NackCode::Faulted); // the supply is still too low
        return;
    }
    if (clearEStop) {
        if ((m_faults & kFaultEStop) != 0) {
            // The servos stay unpowered (the finger may have been moved meanwhile): only POWER_ON
            // powers them, at an angle the host confirms.
            m_faults = static_cast<std::uint16_t>(m_faults & ~kFaultEStop);
            m_persist.eStopLatched = false;
            persist();
        }
    } else if ((m_faults & ~kFaultEStop) != 0) {
        // Powered servos stay powered and keep their targets (a watchdog relax goes on to open);
        // those a stall or brown-out unpowered stay unpowered until POWER_ON.
        m_faults = static_cast<std::uint16_t>(m_faults & kFaultEStop);
        for (auto& finger : m_fingers) {
            finger.stalled = false;
            finger.stallTiming = false;
        }
    }
    ack(frame);
}

void FirmwareCore::handlePowerOn(const Frame& frame, std::uint32_t nowMs) noexcept {
    std::array<std::uint16_t, kFingerCount> angles{};
    if (!decodePowerOn(frame.payload.data(), frame.length, angles)) {
        nack(frame.seq, frame.command, NackCode::BadLength);
        return;
    }
    if ((m_faults & kFaultEStop) != 0) {
        nack(frame.seq, frame.command, NackCode::EStopLatched);
        return;
    }
    if ((m_faults & kBlockingFaults) != 0) {
        nack(frame.seq, frame.command, NackCode::Faulted);
        return;
    }
    if (!heartbeatLive(nowMs)) {
        nack(frame.seq, frame.command, NackCode::NoHeartbeat);
        return;
    }
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        if (angles[i] < m_config.limits[i].minDeci || angles[i] > m_config.limits[i].maxDeci) {
            nack(frame.seq, frame.command, NackCode::OutOfRange);
            return;
        }
    }
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        if (m_fingers[i].powered || !hasFeedback(i)) {
            continue;
        }
        const int diff = static_cast<int>(angles[i]) - static_cast<int>(m_fingers[i].measuredDeci);
        if (!measurementFresh(i, nowMs) || diff > kPowerOnToleranceDeci ||
            diff < -static_cast<int>(kPowerOnToleranceDeci)) {
            nack(frame.seq, frame.command, NackCode::PositionMismatch);
            return;
        }
    }
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        auto& f = m_fingers[i];
        if (f.powered) {
            continue; // a powered servo is where its output says: nothing to do
        }
        std::uint16_t at = angles[i];
        if (hasFeedback(i)) {
            at = f.measuredDeci < m_config.limits[i].minDeci   ? m_config.limits[i].minDeci
                 : f.measuredDeci > m_config.limits[i].maxDeci ? m_config.limits[i].maxDeci
                                                               : f.measuredDeci;
        }
        f.posDeg = static_cast<float>(at) / 10.0F;
        f.targetDeg = f.posDeg;
        f.velDps = 0.0F;
        f.speedDps = static_cast<float>(m_config.relaxSpeedDps);
        f.stallTiming = false;
        f.powered = true;
    }
    ack(frame);
}

void FirmwareCore::handleSetTargets(const Frame& frame, std::uint32_t nowMs) noexcept {
    TargetsCommand cmd;
    if (!decodeTargets(frame.payload.data(), frame.length, cmd)) {
        nack(frame.seq, frame.command, NackCode::BadLength);
        return;
    }
    if ((m_faults & kFaultEStop) != 0) {
        nack(frame.seq, frame.command, NackCode::EStopLatched);
        return;
    }
    if ((m_faults & kBlockingFaults) != 0) {
        nack(frame.seq, frame.command, NackCode::Faulted);
        return;
    }
    if (!heartbeatLive(nowMs)) {
        nack(frame.seq, frame.command, NackCode::NoHeartbeat);
        return;
    }
    if (m_mode == DeviceMode::Idle) {
        nack(frame.seq, frame.command, NackCode::WrongMode);
        return;
    }
    for (const auto& finger : m_fingers) {
        if (!finger.powered) {
            nack(frame.seq, frame.command, NackCode::NotPowered);
            return;
        }
    }
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        if (cmd.targetsDeci[i] < m_config.limits[i].minDeci ||
            cmd.targetsDeci[i] > m_config.limits[i].maxDeci) {
            nack(frame.seq, frame.command, NackCode::OutOfRange);
            raiseFault(kFaultRangeLimit);
            return;
        }
    }
    if (cmd.speedDps == 0 || cmd.speedDps > m_config.speedCapDps) {
        nack(frame.seq, frame.command, NackCode::SpeedLimit);
        return;
    }
    m_relaxing = false;
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        m_fingers[i].targetDeg = static_cast<float>(cmd.targetsDeci[i]) / 10.0F;
        m_fingers[i].speedDps = static_cast<float>(cmd.speedDps);
    }
    ack(frame);
}

void FirmwareCore::checkWatchdog(std::uint32_t nowMs) noexcept {
    if (m_heartbeatSeen && !heartbeatLive(nowMs)) {
        m_heartbeatSeen = false;
        const bool armed = m_mode != DeviceMode::Idle;
        m_mode = DeviceMode::Idle;
        if ((m_faults & (kFaultEStop | kFaultBrownOut)) == 0) {
            relaxToOpen();
        }
        // A host that leaves while idle (a CLI status query) is not a fault; losing it while a
        // therapy mode is armed is.
        if (armed) {
            latchEvent();
            raiseFault(kFaultWatchdog);
        }
    }
}

void FirmwareCore::relaxToOpen() noexcept {
    m_relaxing = true;
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        auto& finger = m_fingers[i];
        // Stop any flexion at once; an extension already under way may continue.
        if (finger.velDps > 0.0F) {
            finger.velDps = 0.0F;
        }
        finger.targetDeg = minDeg(i);
        finger.speedDps = static_cast<float>(m_config.relaxSpeedDps);
    }
}

void FirmwareCore::freezeAll(bool unpower) noexcept {
    m_relaxing = false;
    for (auto& finger : m_fingers) {
        finger.velDps = 0.0F;
        finger.targetDeg = finger.posDeg;
        if (unpower) {
            finger.powered = false;
        }
    }
}

void FirmwareCore::latchEvent() noexcept {
    ++m_latchEvents;
    m_heartbeatSinceLatch = false;
}

void FirmwareCore::emergencyStop() noexcept {
    freezeAll(true);
    m_mode = DeviceMode::Idle;
    latchEvent();
    if (!m_persist.eStopLatched) {
        // Outputs are frozen and unpowered above, before the (slow) write to flash.
        m_persist.eStopLatched = true;
        persist();
    }
    raiseFault(kFaultEStop);
}

void FirmwareCore::setEStopButton(bool pressed) noexcept {
    // The press is the latch event; holding the button keeps CLEAR_ESTOP refused (handleClear)
    // but is not a new event each loop, so the refusal names the button (ESTOP_LATCHED).
    const bool pressedNow = pressed && !m_eStopButton;
    m_eStopButton = pressed;
    if (pressedNow) {
        emergencyStop();
    }
}

void FirmwareCore::reportMeasuredDeci(std::size_t finger, std::uint16_t angleDeci,
                                      std::uint32_t nowMs) noexcept {
    if (finger >= kFingerCount || !hasFeedback(finger) || angleDeci == kNoMeasurement) {
        return;
    }
    m_fingers[finger].measuredDeci = angleDeci;
    m_fingers[finger].measuredAtMs = nowMs;
}

void FirmwareCore::checkStalls(std::uint32_t nowMs) noexcept {
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        auto& f = m_fingers[i];
        if (!hasFeedback(i) || !f.powered) {
            f.stallTiming = false;
            continue;
        }
        bool off = !measurementFresh(i, nowMs);
        if (!off) {
            const int diff = static_cast<int>(f.measuredDeci) - static_cast<int>(outputDeci(i));
            off = diff > kStallErrorDeci || diff < -static_cast<int>(kStallErrorDeci);
        }
        if (!off) {
            f.stallTiming = false;
        } else if (!f.stallTiming) {
            f.stallTiming = true;
            f.stallSinceMs = nowMs;
        } else if (static_cast<std::uint32_t>(nowMs - f.stallSinceMs) >= kStallMs) {
            reportStall(i);
        }
    }
}

void FirmwareCore::reportSupplyMv(std::uint16_t supplyMv) noexcept {
    m_supplyMv = supplyMv;
    const bool low = supplyMv < m_config.brownOutMv;
    // Falling below the threshold is the latch event; while the supply stays low, CLEAR_FAULTS
    // is refused (handleClear), so the bit cannot go while the cause is still there.
    if (low && (!m_supplyLow || (m_faults & kFaultBrownOut) == 0)) {
        freezeAll(true);
        m_mode = DeviceMode::Idle;
        latchEvent();
        raiseFault(kFaultBrownOut);
    }
    m_supplyLow = low;
}

void FirmwareCore::reportStall(std::size_t finger) noexcept {
    if (finger >= kFingerCount || !hasFeedback(finger)) {
        return; // without feedback nothing can tell a stall: the bit is never claimed
    }
    // A finger that cannot follow may be held by the patient's hand (spasticity) or caught: it
    // is unpowered, and every flexion of the others stops where it is (powered, holding)
    // instead of closing on beside it until the host answers; an extension (towards open)
    // goes on. A SET_MODE idle relaxes them (the host's reaction).
    for (auto& other : m_fingers) {
        if (other.targetDeg > other.posDeg || other.velDps > 0.0F) {
            other.velDps = 0.0F;
            other.targetDeg = other.posDeg;
        }
    }
    auto& f = m_fingers[finger];
    f.velDps = 0.0F;
    f.targetDeg = f.posDeg;
    f.powered = false;
    f.stalled = true;
    f.stallTiming = false;
    latchEvent();
    raiseFault(kFaultStall);
}

void FirmwareCore::raiseFault(std::uint16_t bit) noexcept {
    const bool isNew = (m_faults & bit) == 0;
    m_faults = static_cast<std::uint16_t>(m_faults | bit);
    if (isNew) {
        sendStatus(kUnsolicitedSeq, m_nowMs);
    }
}

void FirmwareCore::tick(std::uint32_t nowMs) noexcept {
    m_nowMs = nowMs;
    checkWatchdog(nowMs);
    checkStalls(nowMs);
    if (m_storageDirty) {
        persist();
    }
    std::uint32_t stepMs = nowMs - m_lastTickMs;
    m_lastTickMs = nowMs;
    if (stepMs > kMaxTickStepMs) {
        stepMs = kMaxTickStepMs;
    }
    if (stepMs == 0 || (m_faults & (kFaultEStop | kFaultBrownOut)) != 0) {
        return;
    }
    const float dt = static_cast<float>(stepMs) / 1000.0F;
    const auto accel = static_cast<float>(m_config.accelerationDps2);
    const auto cap = static_cast<float>(m_config.speedCapDps);
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        auto& f = m_fingers[i];
        if (!f.powered) {
            f.velDps = 0.0F;
            continue;
        }
        const float vmax = f.speedDps < cap ? f.speedDps : cap;
        const float err = f.targetDeg - f.posDeg;
        if (std::fabs(err) < kArrivedDeg) {
            f.posDeg = f.targetDeg;
            f.velDps = 0.0F;
            continue;
        }
        // Trapezoidal ramp: accelerate by at most accel·dt towards the fastest speed from which
        // the finger can still stop at the target.
        const float stopping = std::sqrt(2.0F * accel * std::fabs(err));
        const float wanted = std::copysign(stopping < vmax ? stopping : vmax, err);
        f.velDps += clampF(wanted - f.velDps, -accel * dt, accel * dt);
        f.velDps = clampF(f.velDps, -vmax, vmax);
        const float step = f.velDps * dt;
        if ((err > 0.0F && step >= err) || (err < 0.0F && step <= err)) {
            f.posDeg = f.targetDeg;
            f.velDps = 0.0F;
        } else {
            f.posDeg += step;
        }
        f.posDeg = clampF(f.posDeg, minDeg(i), maxDeg(i));
    }
}

std::size_t FirmwareCore::takeOutput(std::uint8_t* out, std::size_t capacity) noexcept {
    const std::size_t n = m_txSize < capacity ? m_txSize : capacity;
    if (n > 0) {
        std::memcpy(out, m_tx.data(), n);
        std::memmove(m_tx.data(), m_tx.data() + n, m_txSize - n);
        m_txSize -= n;
    }
    return n;
}

void FirmwareCore::send(std::uint8_t seq, Command command, const std::uint8_t* payload,
                        std::size_t size) noexcept {
    const std::size_t written = encodeFrame(seq, static_cast<std::uint8_t>(command), payload, size,
                                            m_tx.data() + m_txSize, m_tx.size() - m_txSize);
    if (written == 0) {
        ++m_txDropped;
    }
    m_txSize += written;
}

void FirmwareCore::ack(const Frame& frame) noexcept {
    send(frame.seq, Command::Ack, &frame.command, 1);
}

void FirmwareCore::nack(std::uint8_t seq, std::uint8_t command, NackCode code) noexcept {
    const std::uint8_t payload[kNackSize] = {command, static_cast<std::uint8_t>(code)};
    send(seq, Command::Nack, payload, sizeof payload);
}

void FirmwareCore::sendStatus(std::uint8_t seq, std::uint32_t nowMs) noexcept {
    std::uint8_t payload[kStatusSize];
    encodeStatus(status(nowMs), payload);
    send(seq, Command::Status, payload, sizeof payload);
}

float FirmwareCore::outputDeg(std::size_t finger) const noexcept {
    return finger < kFingerCount ? m_fingers[finger].posDeg : 0.0F;
}

std::uint16_t FirmwareCore::outputDeci(std::size_t finger) const noexcept {
    return static_cast<std::uint16_t>(std::lround(outputDeg(finger) * 10.0F));
}

bool FirmwareCore::servoPowered(std::size_t finger) const noexcept {
    return finger < kFingerCount && m_fingers[finger].powered;
}

DeviceStatus FirmwareCore::status(std::uint32_t nowMs) const noexcept {
    DeviceStatus s;
    bool moving = false;
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        const auto& f = m_fingers[i];
        s.anglesDeci[i] = outputDeci(i);
        s.targetsDeci[i] = static_cast<std::uint16_t>(std::lround(f.targetDeg * 10.0F));
        if (f.powered) {
            s.powerMask = static_cast<std::uint8_t>(s.powerMask | (1U << i));
            moving = moving || std::fabs(f.targetDeg - f.posDeg) >= kArrivedDeg;
        }
        if (static_cast<std::uint16_t>(f.speedDps) > s.speedDps) {
            s.speedDps = static_cast<std::uint16_t>(f.speedDps);
        }
    }
    s.mode = m_mode;
    s.faults = m_faults;
    s.supplyMv = m_supplyMv;
    s.heartbeatLive = heartbeatLive(nowMs);
    s.boot = m_boot;
    s.resetCause = m_resetCause;
    s.helloSeen = m_helloSeen;
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        if (hasFeedback(i)) {
            s.measuredDeci[i] =
                measurementFresh(i, nowMs) ? m_fingers[i].measuredDeci : kMeasurementMissing;
        }
    }
    if ((m_faults & (kFaultEStop | kFaultBrownOut)) != 0) {
        s.motion = MotionState::Stopped;
    } else if (s.powerMask == 0) {
        s.motion = MotionState::Unpowered;
    } else if (moving) {
        s.motion = m_relaxing ? MotionState::Relaxing : MotionState::Moving;
    } else {
        s.motion = MotionState::Holding;
    }
    return s;
}

DeviceInfo infoOf(const FirmwareConfig& config) noexcept {
    DeviceInfo d;
    d.protocolVersion = kProtocolVersion;
    d.firmwareVersion = kFirmwareVersion;
    d.fingerCount = kFingerCount;
    d.limits = config.limits;
    d.speedCapDps = config.speedCapDps;
    d.relaxSpeedDps = config.relaxSpeedDps;
    d.accelerationDps2 = config.accelerationDps2;
    d.heartbeatTimeoutMs = config.heartbeatTimeoutMs;
    d.feedbackMask = config.feedbackMask;
    d.brownOutMv = config.brownOutMv;
    return d;
}

DeviceInfo FirmwareCore::info() const noexcept {
    DeviceInfo d = infoOf(m_config);
    d.boot = m_boot;
    d.resetCause = m_resetCause;
    return d;
}

} // namespace neurohand::engine::exo
