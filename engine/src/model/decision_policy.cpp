// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/decision_policy.h>

#include <algorithm>
#include <cmath>

namespace neurohand::engine {

DecisionPolicy::DecisionPolicy(DecisionPolicyConfig config)
    : m_config(config) {}

void DecisionPolicy::reset() {
    m_move = false;
    m_hasSmoothed = false;
    m_smoothed = 0.0;
    m_candidate = false;
    m_lastMoveEndSec = -1e300;
    m_holdUntilSec = -1e300;
}

void DecisionPolicy::resetAtCue(double timeSec) {
    reset();
    m_holdUntilSec = timeSec + std::max(0.0, m_config.cueHoldSec);
}

PolicyOutput DecisionPolicy::update(double probabilityMove, double timeSec, bool gated) {
    PolicyOutput out;
    const bool before = m_move;
    if (gated || !std::isfinite(probabilityMove)) {
        if (m_move) {
            m_lastMoveEndSec = timeSec;
        }
        m_move = false;
        m_candidate = false;
        m_hasSmoothed = false;
        m_smoothed = 0.0;
        m_lastTimeSec = timeSec;
        out.gated = true;
        out.move = false;
        out.changed = before;
        return out;
    }
    if (timeSec + 1e-9 < m_holdUntilSec) {
        // After a cue reset m_move is false and nothing has been smoothed: keep it so.
        m_lastTimeSec = timeSec;
        out.cueHold = true;
        out.move = m_move;
        out.changed = m_move != before;
        out.smoothedProbability = m_smoothed;
        return out;
    }
    const double p = std::clamp(probabilityMove, 0.0, 1.0);
    if (!m_hasSmoothed) {
        m_smoothed = p;
        m_hasSmoothed = true;
    } else {
        const double dt = std::max(0.0, timeSec - m_lastTimeSec);
        const double alpha =
            m_config.smoothingSec > 0.0 ? 1.0 - std::exp(-dt / m_config.smoothingSec) : 1.0;
        m_smoothed += (p - m_smoothed) * alpha;
    }
    m_lastTimeSec = timeSec;

    // Hysteresis: the wanted state only flips past the far threshold.
    bool wanted = m_move;
    if (!m_move && m_smoothed >= m_config.onThreshold) {
        wanted = true;
    } else if (m_move && m_smoothed <= m_config.offThreshold) {
        wanted = false;
    }
    if (wanted != m_move) {
        if (!m_candidate) {
            m_candidate = true;
            m_candidateSinceSec = timeSec;
        }
        if (timeSec - m_candidateSinceSec + 1e-9 >= m_config.minDwellSec) {
            if (wanted && timeSec - m_lastMoveEndSec < m_config.refractorySec) {
                out.refractory = true;
            } else {
                m_move = wanted;
                m_candidate = false;
                if (!wanted) {
                    m_lastMoveEndSec = timeSec;
                }
            }
        }
    } else {
        m_candidate = false;
    }
    out.move = m_move;
    out.changed = m_move != before;
    out.smoothedProbability = m_smoothed;
    return out;
}

} // namespace neurohand::engine
