// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/latency_stats.h>

#include <algorithm>
#include <numeric>

namespace neurohand::engine {

double quantile(std::vector<double> values, double q) {
    if (values.empty()) {
        return 0.0;
    }
    std::sort(values.begin(), values.end());
    const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
    const auto lower = static_cast<std::size_t>(position);
    const auto upper = std::min(lower + 1, values.size() - 1);
    const double fraction = position - static_cast<double>(lower);
    return values[lower] + (values[upper] - values[lower]) * fraction;
}

LatencySummary LatencyStats::summary() const {
    LatencySummary s;
    s.count = m_values.size();
    if (m_values.empty()) {
        return s;
    }
    s.meanMs = std::accumulate(m_values.begin(), m_values.end(), 0.0) /
               static_cast<double>(m_values.size());
    s.p50Ms = quantile(m_values, 0.5);
    s.p95Ms = quantile(m_values, 0.95);
    s.maxMs = *std::max_element(m_values.begin(), m_values.end());
    return s;
}

} // namespace neurohand::engine
