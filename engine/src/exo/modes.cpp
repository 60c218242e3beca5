// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/exo/modes.h>

#include <algorithm>
#include <cmath>

namespace neurohand::engine::exo {

namespace {

std::int64_t toNs(double seconds) {
    return static_cast<std::int64_t>(std::llround(seconds * 1e9));
}

} // namespace

HandLimits HandLimits::fromDeviceInfo(const DeviceInfo& info) noexcept {
    HandLimits limits;
    limits.fingers = info.limits;
    limits.speedCapDps = info.speedCapDps;
    limits.relaxSpeedDps = info.relaxSpeedDps;
    limits.accelerationDps2 = info.accelerationDps2;
    return limits;
}

TargetsCommand makeCommand(const HandLimits& limits, double gripPercent, double speedDps) noexcept {
    const double grip = std::isfinite(gripPercent) ? std::clamp(gripPercent, 0.0, 100.0) : 0.0;
    const double cap = std::max(1.0, std::floor(limits.speedCapDps));
    const double speed = std::isfinite(speedDps) ? std::clamp(speedDps, 1.0, cap) : 1.0;
    TargetsCommand cmd;
    for (std::size_t i = 0; i < kFingerCount; ++i) {
        const auto lo = static_cast<double>(limits.fingers[i].minDeci);
        const auto hi = static_cast<double>(limits.fingers[i].maxDeci);
        const double target = std::clamp(lo + (hi - lo) * grip / 100.0, lo, hi);
        cmd.targetsDeci[i] = static_cast<std::uint16_t>(std::lround(target));
    }
    cmd.speedDps = static_cast<std::uint16_t>(std::lround(speed));
    return cmd;
}

double movementSeconds(double distanceDeg, double speedDps, double accelerationDps2) noexcept {
    if (distanceDeg <= 0.0 || speedDps <= 0.0 || accelerationDps2 <= 0.0) {
        return 0.0;
    }
    const double rampDistance = speedDps * speedDps / accelerationDps2; // accelerate + brake
    if (distanceDeg <= rampDistance) {
        return 2.0 * std::sqrt(distanceDeg / accelerationDps2);
    }
    return distanceDeg / speedDps + speedDps / accelerationDps2;
}

// --- ActiveMode ---

ActiveMode::ActiveMode(const HandLimits& limits, const Config& config)
    : m_limits(limits)
    , m_config(config) {}

std::optional<TargetsCommand> ActiveMode::onDecision(const Decision& decision, std::int64_t nowNs) {
    if (!decision.usable()) {
        m_candidate.reset();
        return std::nullopt;
    }
    if (!m_candidate || *m_candidate != decision.move) {
        m_candidate = decision.move;
        m_candidateSinceNs = nowNs;
    }
    const HandPose wanted = decision.move ? HandPose::Closed : HandPose::Open;
    if (wanted == m_pose || nowNs - m_candidateSinceNs < m_config.dwellNs) {
        return std::nullopt;
    }
    m_pose = wanted;
    return makeCommand(m_limits, m_pose == HandPose::Closed ? m_config.gripPercent : 0.0,
                       m_config.speedDps);
}

// --- PassiveAssistMode ---

PassiveAssistMode::PassiveAssistMode(const HandLimits& limits, const Config& config)
    : m_limits(limits)
    , m_config(config) {
    m_config.rangePercent = std::clamp(m_config.rangePercent, 0.0, 100.0);
    m_config.paceSec = std::max(0.1, m_config.paceSec);
    m_config.holdSec = std::max(0.0, m_config.holdSec);
    double widestDeg = 0.0;
    for (const auto& f : m_limits.fingers) {
        widestDeg = std::max(widestDeg, (f.maxDeci - f.minDeci) / 10.0);
    }
    const double distance = widestDeg * m_config.rangePercent / 100.0;
    const TargetsCommand probe = makeCommand(m_limits, 0.0, distance / m_config.paceSec);
    m_speedDps = probe.speedDps;
    m_moveSec = movementSeconds(distance, m_speedDps, m_limits.accelerationDps2);
    if (m_config.repetitions <= 0) {
        m_phase = Phase::Finished;
    }
}

std::optional<TargetsCommand> PassiveAssistMode::update(std::int64_t nowNs) {
    if (m_phase == Phase::Finished) {
        return std::nullopt;
    }
    if (m_phase != Phase::NotStarted && nowNs < m_phaseEndNs) {
        return std::nullopt;
    }
    const auto enter = [&](Phase phase, double seconds) {
        m_phase = phase;
        m_phaseEndNs = nowNs + toNs(seconds);
    };
    const double moveSec = std::max(m_config.paceSec, m_moveSec);
    switch (m_phase) {
    case Phase::NotStarted:
    case Phase::HoldOpen:
        enter(Phase::Flexing, moveSec);
        return makeCommand(m_limits, m_config.rangePercent, m_speedDps);
    case Phase::Flexing:
        enter(Phase::HoldClosed, m_config.holdSec);
        return std::nullopt;
    case Phase::HoldClosed:
        enter(Phase::Extending, moveSec);
        return makeCommand(m_limits, 0.0, m_speedDps);
    case Phase::Extending:
        ++m_completed;
        if (m_completed >= m_config.repetitions) {
            m_phase = Phase::Finished;
            return std::nullopt;
        }
        enter(Phase::HoldOpen, m_config.holdSec);
        return std::nullopt;
    case Phase::Finished:
        break;
    }
    return std::nullopt;
}

// --- AssistAsNeededMode ---

AssistAsNeededMode::AssistAsNeededMode(const HandLimits& limits, const Config& config)
    : m_limits(limits)
    , m_config(config) {}

void AssistAsNeededMode::cue(std::int64_t nowNs) {
    if (m_phase != Phase::WaitingForCue) {
        return;
    }
    m_phase = Phase::WaitingForIntent;
    m_cueNs = nowNs;
    m_phaseEndNs = nowNs + toNs(m_config.timeoutSec);
    m_intentSinceNs.reset();
}

double AssistAsNeededMode::closeSeconds() const noexcept {
    double distance = 0.0;
    for (const auto& f : m_limits.fingers) {
        distance =
            std::max(distance, (f.maxDeci - f.minDeci) / 10.0 * m_config.gripPercent / 100.0);
    }
    const TargetsCommand cmd = makeCommand(m_limits, m_config.gripPercent, m_config.speedDps);
    return movementSeconds(distance, cmd.speedDps, m_limits.accelerationDps2);
}

std::optional<TargetsCommand> AssistAsNeededMode::close(std::int64_t nowNs, Outcome outcome) {
    m_outcome = outcome;
    m_latencySec = static_cast<double>(nowNs - m_cueNs) / 1e9;
    const TargetsCommand cmd = makeCommand(m_limits, m_config.gripPercent, m_config.speedDps);
    m_phase = Phase::Closing;
    m_phaseEndNs = nowNs + toNs(closeSeconds() + m_config.holdSec);
    return cmd;
}

std::optional<TargetsCommand> AssistAsNeededMode::onDecision(const Decision& decision,
                                                             std::int64_t nowNs) {
    if (m_phase != Phase::WaitingForIntent) {
        return std::nullopt;
    }
    if (!decision.usable() || !decision.move) {
        m_intentSinceNs.reset();
        return update(nowNs);
    }
    if (!m_intentSinceNs) {
        m_intentSinceNs = nowNs;
    }
    if (nowNs - *m_intentSinceNs >= m_config.dwellNs && nowNs <= m_phaseEndNs) {
        return close(nowNs, Outcome::Intent);
    }
    return update(nowNs);
}

std::optional<TargetsCommand> AssistAsNeededMode::update(std::int64_t nowNs) {
    switch (m_phase) {
    case Phase::WaitingForCue:
        return std::nullopt;
    case Phase::WaitingForIntent:
        if (nowNs >= m_phaseEndNs) {
            return close(nowNs, Outcome::Assisted);
        }
        return std::nullopt;
    case Phase::Closing: {
        if (nowNs < m_phaseEndNs) {
            return std::nullopt;
        }
        const TargetsCommand cmd = makeCommand(m_limits, 0.0, m_config.speedDps);
        m_phase = Phase::Opening;
        m_phaseEndNs = nowNs + toNs(closeSeconds()); // the same distance back
        return cmd;
    }
    case Phase::Opening:
        if (nowNs >= m_phaseEndNs) {
            m_phase = Phase::WaitingForCue;
        }
        return std::nullopt;
    }
    return std::nullopt;
}

// --- IdleMode ---

IdleMode::IdleMode(const HandLimits& limits)
    : m_limits(limits) {}

std::optional<TargetsCommand> IdleMode::update(std::int64_t /*nowNs*/) {
    if (m_sent) {
        return std::nullopt;
    }
    m_sent = true;
    return makeCommand(m_limits, 0.0, m_limits.relaxSpeedDps);
}

} // namespace neurohand::engine::exo
