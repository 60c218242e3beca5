// SPDX-License-Identifier: GPL-3.0-or-later
// The cue schedule of a calibration or therapy run: which cue is shown when, with pauses.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/realtime/trial_tracker.h>

#include <cstdint>
#include <vector>

namespace neurohand::engine {

/// Timing and order of the cues.
struct CueScheduleConfig {
    int restTrials = 20;      ///< trials with the cue "rest"
    int moveTrials = 20;      ///< trials with the cue "imagine closing your hand"
    double getReadySec = 3.0; ///< "get ready" before the first cue
    double cueSec = 4.0;      ///< length of each cue
    double restCueSec = 0.0;  ///< length of a rest cue; 0 = cueSec
    double breakSec = 0.0;    ///< blank between cues (0: cues follow each other)
    bool alternate = false;   ///< rest, move, rest, ... instead of a shuffled order
    std::uint64_t seed = 1;   ///< order of the shuffled cues
    int maxRepeats = 2;       ///< shuffled order: at most this many equal cues in a row
};

/// Where a schedule stands at one moment.
struct CueStep {
    enum class Phase { GetReady, Cue, Break, Finished };
    Phase phase = Phase::GetReady;
    int trial = -1;           ///< 0-based index of the current (or last) trial; -1 before the first
    Cue cue = Cue::Rest;      ///< the cue of `trial` (Phase::Cue)
    double secondsLeft = 0.0; ///< in the current phase
    double cueOnsetSec = 0.0; ///< active time at which `trial` began
};

/// A fixed sequence of cues on an "active" clock that stops while paused, so a pause never
/// shortens or splits a trial: the caller passes the wall time (seconds, monotonic), the
/// schedule subtracts the paused spans. Plain C++; one owner thread.
class CueSchedule {
public:
    /// InvalidInput when a count is negative, both are 0, or a duration is not positive.
    [[nodiscard]] static Result<CueSchedule> create(const CueScheduleConfig& config);

    /// The step at wall time `nowSec` (non-decreasing between calls).
    [[nodiscard]] CueStep at(double nowSec) const;

    /// Stops the active clock at `nowSec` (no effect when already paused).
    void pause(double nowSec);
    /// Restarts the active clock at `nowSec`. A trial interrupted by the pause starts again
    /// from its beginning (its partial data must be discarded by the caller, see restarted()).
    void resume(double nowSec);
    [[nodiscard]] bool paused() const noexcept { return m_pausedAtSec >= 0.0; }

    /// Index of a trial that a pause interrupted and that resume() restarted (-1: none).
    [[nodiscard]] int restartedTrial() const noexcept { return m_restartedTrial; }

    /// Active (not paused) seconds elapsed at wall time `nowSec`.
    [[nodiscard]] double activeSeconds(double nowSec) const;

    [[nodiscard]] const std::vector<Cue>& cues() const noexcept { return m_cues; }
    [[nodiscard]] int trialCount() const noexcept { return static_cast<int>(m_cues.size()); }
    /// Active seconds from start to the end of the last cue.
    [[nodiscard]] double totalSeconds() const noexcept;
    [[nodiscard]] const CueScheduleConfig& config() const noexcept { return m_config; }

private:
    CueSchedule(CueScheduleConfig config, std::vector<Cue> cues);
    CueStep stepAtActive(double activeSec) const;
    [[nodiscard]] double cueLength(std::size_t trial) const noexcept;

    CueScheduleConfig m_config;
    std::vector<Cue> m_cues;
    std::vector<double> m_onsets; ///< active time at which each cue begins
    double m_pausedTotalSec = 0.0;
    double m_pausedAtSec = -1.0; ///< wall time the current pause began; < 0 while running
    int m_restartedTrial = -1;
};

} // namespace neurohand::engine
