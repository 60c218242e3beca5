// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Therapy modes: pure logic that turns decisions, cues and time into finger targets. Plain C++
// (no Qt); the host feeds the returned commands to ExoController::setTargets. Every command a
// mode returns is already inside the hand's limits and speed cap (makeCommand() clamps).
// Times are steady-clock nanoseconds. Not thread-safe: one owner each.

#include <neurohand/engine/decision.h>
#include <neurohand/engine/exo/protocol.h>

#include <cstdint>
#include <optional>

namespace neurohand::engine::exo {

/// What the modes need to know about the hand (from the HELLO reply).
struct HandLimits {
    std::array<FingerLimit, kFingerCount> fingers{};
    double speedCapDps = 60.0;
    double relaxSpeedDps = 30.0;
    double accelerationDps2 = 240.0;

    [[nodiscard]] static HandLimits fromDeviceInfo(const DeviceInfo& info) noexcept;
};

/// A command that closes every finger to `gripPercent` of its range (0 = open, 100 = the
/// calibrated maximum) at `speedDps`; both are clamped to 0..100 % and 1..cap °/s.
[[nodiscard]] TargetsCommand makeCommand(const HandLimits& limits, double gripPercent,
                                         double speedDps) noexcept;

/// Time a finger needs for `distanceDeg` at `speedDps` with the acceleration ramp, seconds.
[[nodiscard]] double movementSeconds(double distanceDeg, double speedDps,
                                     double accelerationDps2) noexcept;

/// Whether the hand is (commanded) open or closed.
enum class HandPose { Open, Closed };

/// Active (BCI) mode: a usable "move" decision held for `dwellNs` closes the hand to the grip
/// level; a usable "rest" held for `dwellNs` opens it. Gated decisions are ignored (they neither
/// move the hand nor count towards a dwell).
class ActiveMode {
public:
    struct Config {
        std::int64_t dwellNs = 500'000'000;
        double gripPercent = 80.0;
        double speedDps = 40.0;
    };
    ActiveMode(const HandLimits& limits, const Config& config);

    /// Returns a command when the commanded pose changes.
    [[nodiscard]] std::optional<TargetsCommand> onDecision(const Decision& decision,
                                                           std::int64_t nowNs);
    [[nodiscard]] HandPose pose() const noexcept { return m_pose; }

private:
    HandLimits m_limits;
    Config m_config;
    HandPose m_pose = HandPose::Open;
    std::optional<bool> m_candidate;
    std::int64_t m_candidateSinceNs = 0;
};

/// Passive assist: cyclic flexion and extension. Each repetition: flex over `paceSec` to
/// `rangePercent`, hold `holdSec`, extend over `paceSec`, hold `holdSec` open. When the speed cap
/// forbids the pace, the movement is slower and the phase lasts as long as the movement needs.
class PassiveAssistMode {
public:
    struct Config {
        double paceSec = 3.0;
        double holdSec = 1.0;
        double rangePercent = 60.0;
        int repetitions = 10;
    };
    enum class Phase { NotStarted, Flexing, HoldClosed, Extending, HoldOpen, Finished };

    PassiveAssistMode(const HandLimits& limits, const Config& config);

    /// Advances the cycle; returns a command at the start of each movement.
    [[nodiscard]] std::optional<TargetsCommand> update(std::int64_t nowNs);
    [[nodiscard]] Phase phase() const noexcept { return m_phase; }
    [[nodiscard]] int completedRepetitions() const noexcept { return m_completed; }
    [[nodiscard]] bool finished() const noexcept { return m_phase == Phase::Finished; }
    /// Speed the cycle moves at, °/s (range / pace, capped).
    [[nodiscard]] double speedDps() const noexcept { return m_speedDps; }

private:
    HandLimits m_limits;
    Config m_config;
    double m_speedDps = 0.0;
    double m_moveSec = 0.0;
    Phase m_phase = Phase::NotStarted;
    std::int64_t m_phaseEndNs = 0;
    int m_completed = 0;
};

/// Assist-as-needed: after cue(), a usable "move" decision held for `dwellNs` within `timeoutSec`
/// closes the hand (the patient did it); otherwise the device completes the movement at the
/// timeout. Either way the hand holds `holdSec` and opens again.
class AssistAsNeededMode {
public:
    struct Config {
        double timeoutSec = 5.0;
        std::int64_t dwellNs = 300'000'000;
        double gripPercent = 80.0;
        double speedDps = 30.0;
        double holdSec = 2.0;
    };
    enum class Outcome { Intent, Assisted };
    enum class Phase { WaitingForCue, WaitingForIntent, Closing, Opening };

    AssistAsNeededMode(const HandLimits& limits, const Config& config);

    /// Starts a trial (ignored while one runs).
    void cue(std::int64_t nowNs);
    /// Feeds a decision; returns the close command when intent is detected in time.
    [[nodiscard]] std::optional<TargetsCommand> onDecision(const Decision& decision,
                                                           std::int64_t nowNs);
    /// Advances time; returns the assisted close at the timeout and the open after the hold.
    [[nodiscard]] std::optional<TargetsCommand> update(std::int64_t nowNs);

    [[nodiscard]] Phase phase() const noexcept { return m_phase; }
    /// Outcome of the latest trial that closed the hand.
    [[nodiscard]] std::optional<Outcome> lastOutcome() const noexcept { return m_outcome; }
    /// Seconds from cue to the close command of the latest trial.
    [[nodiscard]] double lastLatencySec() const noexcept { return m_latencySec; }
    /// Seconds the assisted close (or the opening after it) takes at the configured grip and
    /// speed, with the acceleration ramp.
    [[nodiscard]] double closeSeconds() const noexcept;

private:
    std::optional<TargetsCommand> close(std::int64_t nowNs, Outcome outcome);

    HandLimits m_limits;
    Config m_config;
    Phase m_phase = Phase::WaitingForCue;
    std::int64_t m_cueNs = 0;
    std::int64_t m_phaseEndNs = 0;
    std::optional<std::int64_t> m_intentSinceNs;
    std::optional<Outcome> m_outcome;
    double m_latencySec = 0.0;
};

/// Idle: one command that opens the hand at the relax speed, then nothing.
class IdleMode {
public:
    explicit IdleMode(const HandLimits& limits);
    [[nodiscard]] std::optional<TargetsCommand> update(std::int64_t nowNs);

private:
    HandLimits m_limits;
    bool m_sent = false;
};

} // namespace neurohand::engine::exo
