// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/cue_schedule.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace neurohand::engine {

namespace {

int longestRun(const std::vector<Cue>& cues) {
    int longest = 0;
    int run = 0;
    for (std::size_t i = 0; i < cues.size(); ++i) {
        run = (i > 0 && cues[i] == cues[i - 1]) ? run + 1 : 1;
        longest = std::max(longest, run);
    }
    return longest;
}

// A shuffled order with exactly the requested counts: pairs of one rest and one move cue in a
// random order (so no more than two equal cues follow each other and neither class can run
// out early), then the surplus of the larger class inserted at random places that keep runs
// within maxRepeats where possible.
std::vector<Cue> shuffledCues(int rest, int move, int maxRepeats, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::vector<Cue> cues;
    cues.reserve(static_cast<std::size_t>(rest + move));
    const int pairs = std::min(rest, move);
    std::bernoulli_distribution coin(0.5);
    for (int i = 0; i < pairs; ++i) {
        const bool moveFirst = coin(random);
        cues.push_back(moveFirst ? Cue::Move : Cue::Rest);
        cues.push_back(moveFirst ? Cue::Rest : Cue::Move);
    }
    const Cue surplus = rest > move ? Cue::Rest : Cue::Move;
    for (int left = std::abs(rest - move); left > 0; --left) {
        std::vector<std::size_t> good;
        for (std::size_t at = 0; at <= cues.size(); ++at) {
            auto trial = cues;
            trial.insert(trial.begin() + static_cast<std::ptrdiff_t>(at), surplus);
            if (longestRun(trial) <= std::max(maxRepeats, longestRun(cues))) {
                good.push_back(at);
            }
        }
        const std::size_t at =
            good.empty()
                ? cues.size()
                : good[std::uniform_int_distribution<std::size_t>(0, good.size() - 1)(random)];
        cues.insert(cues.begin() + static_cast<std::ptrdiff_t>(at), surplus);
    }
    return cues;
}

} // namespace

Result<CueSchedule> CueSchedule::create(const CueScheduleConfig& config) {
    if (config.restTrials < 0 || config.moveTrials < 0 ||
        config.restTrials + config.moveTrials == 0) {
        return fail(ErrorCode::InvalidInput,
                    "cue schedule: trial counts must be >= 0 and not both 0 (rest " +
                        std::to_string(config.restTrials) + ", move " +
                        std::to_string(config.moveTrials) + ")");
    }
    if (!(config.cueSec > 0.0) || !(config.restCueSec >= 0.0) || !(config.getReadySec >= 0.0) ||
        !(config.breakSec >= 0.0) || config.maxRepeats < 2) {
        return fail(ErrorCode::InvalidInput, "cue schedule: cueSec must be > 0, restCueSec, "
                                             "getReadySec and breakSec >= 0, maxRepeats >= 2");
    }
    std::vector<Cue> cues;
    if (config.alternate) {
        int rest = config.restTrials;
        int move = config.moveTrials;
        bool nextMove = false;
        while (rest + move > 0) {
            if ((nextMove && move > 0) || rest == 0) {
                cues.push_back(Cue::Move);
                --move;
            } else {
                cues.push_back(Cue::Rest);
                --rest;
            }
            nextMove = !nextMove;
        }
    } else {
        cues = shuffledCues(config.restTrials, config.moveTrials, config.maxRepeats, config.seed);
    }
    return CueSchedule(config, std::move(cues));
}

CueSchedule::CueSchedule(CueScheduleConfig config, std::vector<Cue> cues)
    : m_config(config)
    , m_cues(std::move(cues)) {
    double at = m_config.getReadySec;
    m_onsets.reserve(m_cues.size());
    for (std::size_t i = 0; i < m_cues.size(); ++i) {
        m_onsets.push_back(at);
        at += cueLength(i) + m_config.breakSec;
    }
}

double CueSchedule::cueLength(std::size_t trial) const noexcept {
    return m_cues[trial] == Cue::Rest && m_config.restCueSec > 0.0 ? m_config.restCueSec
                                                                   : m_config.cueSec;
}

double CueSchedule::totalSeconds() const noexcept {
    if (m_cues.empty()) {
        return m_config.getReadySec;
    }
    return m_onsets.back() + cueLength(m_cues.size() - 1);
}

double CueSchedule::activeSeconds(double nowSec) const {
    const double pausedNow = paused() ? std::max(0.0, nowSec - m_pausedAtSec) : 0.0;
    return std::max(0.0, nowSec - m_pausedTotalSec - pausedNow);
}

CueStep CueSchedule::stepAtActive(double activeSec) const {
    CueStep step;
    if (activeSec < m_config.getReadySec) {
        step.phase = CueStep::Phase::GetReady;
        step.secondsLeft = m_config.getReadySec - activeSec;
        return step;
    }
    // The last cue that has begun.
    const auto next = std::upper_bound(m_onsets.begin(), m_onsets.end(), activeSec);
    const auto index = static_cast<int>(next - m_onsets.begin()) - 1;
    const auto last = static_cast<std::size_t>(index);
    step.trial = index;
    step.cue = m_cues[last];
    step.cueOnsetSec = m_onsets[last];
    const double within = activeSec - m_onsets[last];
    const double length = cueLength(last);
    if (within < length) {
        step.phase = CueStep::Phase::Cue;
        step.secondsLeft = length - within;
    } else if (index + 1 >= trialCount()) {
        step.phase = CueStep::Phase::Finished;
    } else {
        step.phase = CueStep::Phase::Break;
        step.secondsLeft = m_onsets[last + 1] - activeSec;
    }
    return step;
}

CueStep CueSchedule::at(double nowSec) const {
    return stepAtActive(activeSeconds(nowSec));
}

void CueSchedule::pause(double nowSec) {
    if (!paused()) {
        m_pausedAtSec = nowSec;
    }
}

void CueSchedule::resume(double nowSec) {
    if (!paused()) {
        return;
    }
    const double activeAtPause = activeSeconds(m_pausedAtSec);
    const CueStep step = stepAtActive(activeAtPause);
    m_pausedTotalSec += std::max(0.0, nowSec - m_pausedAtSec);
    m_pausedAtSec = -1.0;
    m_restartedTrial = -1;
    if (step.phase == CueStep::Phase::Cue) {
        // Rewind the active clock to the start of the interrupted trial.
        m_pausedTotalSec += activeAtPause - step.cueOnsetSec;
        m_restartedTrial = step.trial;
    }
}

} // namespace neurohand::engine
