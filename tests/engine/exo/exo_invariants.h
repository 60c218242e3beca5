// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The safety invariants of docs/exo-protocol.md ("Safety rules"), checked from outside the core
// after every receive() and every tick(): the randomised test (safety_invariants_test.cpp) and the
// frame fuzzer (tests/fuzz/exo_frame_fuzz.cpp) share this one checker. No test framework: each
// check returns an empty string, or what was violated.

#include <neurohand/engine/exo/firmware_core.h>
#include <neurohand/engine/exo/frame.h>
#include <neurohand/engine/exo/protocol.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace neurohand::test {

namespace exo = neurohand::engine::exo;

class InvariantChecker {
public:
    /// `config` must be the (valid) configuration the core runs.
    explicit InvariantChecker(const exo::FirmwareConfig& config)
        : m_config(config) {}

    /// Snapshot before a receive(), tick() or hardware hook.
    void before(const exo::FirmwareCore& core) {
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            m_prevDeg[i] = core.outputDeg(i);
            m_prevPowered[i] = core.servoPowered(i);
        }
        m_prevFaults = core.status(0).faults;
    }

    /// The board's e-stop button (or another latch through a hook) was pressed.
    void onLocalEStop() { m_heartbeatSinceEStop = false; }

    /// After core.receive(bytes, nowMs); `output` is everything the core sent since.
    std::string afterReceive(const exo::FirmwareCore& core, const std::uint8_t* bytes,
                             std::size_t size, std::uint32_t nowMs,
                             const std::vector<std::uint8_t>& output) {
        // Every frame the core handled, and every corrupted one it NACKs (seq ≠ 0), gets exactly
        // one reply, in order; unsolicited reports carry seq 0. Hosts never use seq 0, and the
        // callers of this checker do not either.
        struct Event {
            bool frame;
            exo::Frame f;
        };
        std::vector<Event> events;
        m_mirror.parse(bytes, size, [&](exo::ParseStatus s, const exo::Frame& f) {
            if (s == exo::ParseStatus::Frame ||
                (s == exo::ParseStatus::BadCrc && f.seq != exo::kUnsolicitedSeq)) {
                events.push_back({s == exo::ParseStatus::Frame, f});
            }
        });
        std::vector<exo::Frame> replies;
        m_replies.parse(output.data(), output.size(), [&](exo::ParseStatus s, const exo::Frame& f) {
            if (s == exo::ParseStatus::Frame && f.seq != exo::kUnsolicitedSeq) {
                replies.push_back(f);
            }
        });
        if (replies.size() != events.size()) {
            std::string what = "expected " + std::to_string(events.size()) + " replies, got " +
                               std::to_string(replies.size()) + ": events";
            for (const auto& e : events) {
                what += (e.frame ? " F" : " C") + std::to_string(e.f.seq) + "/" +
                        std::to_string(e.f.command);
            }
            what += "; replies";
            for (const auto& r : replies) {
                what += " " + std::to_string(r.seq) + "/" + std::to_string(r.command);
            }
            return what;
        }
        bool clearedEStopLegally = false;
        bool poweredLegally = false;
        std::array<std::uint16_t, exo::kFingerCount> powerOnAngles{};
        for (std::size_t k = 0; k < events.size(); ++k) {
            if (!events[k].frame) {
                continue;
            }
            const exo::Frame& frame = events[k].f;
            const exo::Frame* reply = &replies[k];
            if (reply->seq != frame.seq) {
                return "reply out of order";
            }
            const bool acked = reply != nullptr &&
                               reply->command == static_cast<std::uint8_t>(exo::Command::Ack) &&
                               reply->payload[0] == frame.command;
            switch (static_cast<exo::Command>(frame.command)) {
            case exo::Command::Heartbeat:
                if (reply != nullptr &&
                    reply->command == static_cast<std::uint8_t>(exo::Command::Status)) {
                    m_heartbeatSinceEStop = true;
                    m_lastHeartbeatMs = nowMs;
                    m_heartbeatSeen = true;
                }
                break;
            case exo::Command::EStop:
                if (acked) {
                    m_heartbeatSinceEStop = false;
                }
                break;
            case exo::Command::ClearEStop:
                if (acked && m_heartbeatSinceEStop) {
                    clearedEStopLegally = true;
                }
                break;
            case exo::Command::PowerOn:
                if (acked) {
                    if (!live(nowMs)) {
                        return "POWER_ON accepted without a live heartbeat";
                    }
                    // A servo is powered by the first accepted POWER_ON of the batch (a later
                    // one leaves powered servos alone), so its angles are the ones to check.
                    if (!poweredLegally) {
                        poweredLegally =
                            exo::decodePowerOn(frame.payload.data(), frame.length, powerOnAngles);
                    }
                }
                break;
            default:
                break;
            }
        }
        const auto faults = core.status(nowMs).faults;
        if ((m_prevFaults & exo::kFaultEStop) != 0 && (faults & exo::kFaultEStop) == 0 &&
            !clearedEStopLegally) {
            return "e-stop bit cleared without a CLEAR_ESTOP after a newer heartbeat";
        }
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            const bool powered = core.servoPowered(i);
            const float now = core.outputDeg(i);
            if (!m_prevPowered[i] && powered) {
                if (!poweredLegally) {
                    return "finger " + std::to_string(i) + " powered without POWER_ON";
                }
                const bool feedback = (m_config.feedbackMask & (1U << i)) != 0;
                const auto want = feedback ? core.status(nowMs).measuredDeci[i] : powerOnAngles[i];
                const auto& l = m_config.limits[i];
                const auto clamped =
                    want < l.minDeci ? l.minDeci : (want > l.maxDeci ? l.maxDeci : want);
                if (core.outputDeci(i) != clamped) {
                    return "finger " + std::to_string(i) + " powered at " +
                           std::to_string(core.outputDeci(i)) + " instead of " +
                           std::to_string(clamped);
                }
                m_velDps[i] = 0.0F;
            } else if (now != m_prevDeg[i]) {
                return "finger " + std::to_string(i) + " moved inside receive()";
            }
        }
        return checkCommon(core, nowMs);
    }

    /// After core.tick(nowMs), `stepMs` after the previous tick.
    std::string afterTick(const exo::FirmwareCore& core, std::uint32_t nowMs,
                          std::uint32_t stepMs) {
        const bool wasLive = live(nowMs);
        if (!wasLive) {
            m_heartbeatSeen = false;
        }
        const std::uint32_t effMs = stepMs < exo::kMaxTickStepMs ? stepMs : exo::kMaxTickStepMs;
        const float dt = static_cast<float>(effMs) / 1000.0F;
        const bool frozen = (m_prevFaults & (exo::kFaultEStop | exo::kFaultBrownOut)) != 0;
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            const float now = core.outputDeg(i);
            const float delta = now - m_prevDeg[i];
            const std::string finger = "finger " + std::to_string(i) + ": ";
            if (!m_prevPowered[i] && core.servoPowered(i)) {
                return finger + "powered by a tick";
            }
            if (!core.servoPowered(i) || !m_prevPowered[i] || frozen) {
                if (delta != 0.0F) {
                    return finger + "output changed while unpowered or stopped";
                }
                m_velDps[i] = 0.0F;
                continue;
            }
            const auto cap = static_cast<float>(m_config.speedCapDps);
            if (std::fabs(delta) > cap * dt + kEpsDeg) {
                return finger + "moved " + std::to_string(delta) + " deg in " +
                       std::to_string(effMs) + " ms, above the cap";
            }
            if (!wasLive && delta > kEpsFlexDeg) {
                return finger + "flexed without a live heartbeat";
            }
            if (effMs > 0) {
                // Speeding up is bounded by the ramp; slowing down (stop, relax) is not.
                const float vel = delta / dt;
                const float accel = static_cast<float>(m_config.accelerationDps2);
                const float tol = accel * dt + kEpsDeg / dt + 0.05F;
                const bool sameSign = (vel >= 0.0F) == (m_velDps[i] >= 0.0F);
                const float gain =
                    sameSign ? std::fabs(vel) - std::fabs(m_velDps[i]) : std::fabs(vel);
                if (gain > tol) {
                    return finger + "accelerated by " + std::to_string(gain) +
                           " deg/s in one tick (bound " + std::to_string(tol) + ")";
                }
                m_velDps[i] = vel;
            }
        }
        return checkCommon(core, nowMs);
    }

    /// After a simulated reset: `core` is a new core over the same storage as the old one,
    /// `oldFaults`/`oldBoot` the old core's state just before.
    std::string afterReset(const exo::FirmwareCore& core, std::uint16_t oldFaults,
                           const exo::BootId& oldBoot, std::uint32_t nowMs) {
        const auto s = core.status(nowMs);
        m_heartbeatSinceEStop = false;
        m_heartbeatSeen = false;
        m_velDps.fill(0.0F);
        m_mirror.reset();
        m_replies.reset();
        if (((oldFaults & exo::kFaultEStop) != 0) != ((s.faults & exo::kFaultEStop) != 0)) {
            return "the e-stop latch did not survive the reset";
        }
        if (s.powerMask != 0 || s.helloSeen || s.heartbeatLive) {
            return "booted powered, or with HELLO/heartbeat state";
        }
        if (s.boot.counter != oldBoot.counter + 1) {
            return "boot counter not incremented";
        }
        return {};
    }

private:
    static constexpr float kEpsDeg = 2e-3F;
    static constexpr float kEpsFlexDeg = 1e-4F;

    [[nodiscard]] bool live(std::uint32_t nowMs) const {
        return m_heartbeatSeen &&
               static_cast<std::uint32_t>(nowMs - m_lastHeartbeatMs) <= m_config.heartbeatTimeoutMs;
    }

    std::string checkCommon(const exo::FirmwareCore& core, std::uint32_t nowMs) const {
        const auto s = core.status(nowMs);
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            const auto& l = m_config.limits[i];
            const float deg = core.outputDeg(i);
            if (deg < l.minDeci / 10.0F - kEpsDeg || deg > l.maxDeci / 10.0F + kEpsDeg ||
                s.targetsDeci[i] < l.minDeci || s.targetsDeci[i] > l.maxDeci) {
                return "finger " + std::to_string(i) + " output or target outside the limits";
            }
        }
        if (s.speedDps > m_config.speedCapDps) {
            return "status speed above the cap";
        }
        if ((s.faults & (exo::kFaultEStop | exo::kFaultBrownOut)) != 0 && s.powerMask != 0) {
            return "a servo powered while e-stop or brown-out is latched";
        }
        return {};
    }

    exo::FirmwareConfig m_config;
    exo::FrameParser m_mirror;  ///< sees the bytes the core sees: the frames it handled
    exo::FrameParser m_replies; ///< the core's output
    std::array<float, exo::kFingerCount> m_prevDeg{};
    std::array<bool, exo::kFingerCount> m_prevPowered{};
    std::array<float, exo::kFingerCount> m_velDps{};
    std::uint16_t m_prevFaults = 0;
    bool m_heartbeatSinceEStop = false;
    bool m_heartbeatSeen = false;
    std::uint32_t m_lastHeartbeatMs = 0;
};

} // namespace neurohand::test
