// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <vector>

namespace neurohand::engine {

/// Summary of a latency series in milliseconds.
struct LatencySummary {
    std::size_t count = 0;
    double meanMs = 0, p50Ms = 0, p95Ms = 0, maxMs = 0;
};

/// Collects latencies (ms) of one session and summarises them. One thread at a time.
class LatencyStats {
public:
    void add(double latencyMs) { m_values.push_back(latencyMs); }
    void clear() { m_values.clear(); }
    [[nodiscard]] std::size_t count() const noexcept { return m_values.size(); }
    /// Mean, 50th and 95th percentile (linear interpolation between order statistics), max.
    [[nodiscard]] LatencySummary summary() const;

private:
    std::vector<double> m_values;
};

/// The `q`-quantile (0..1) of `values` with linear interpolation; 0 for an empty series.
[[nodiscard]] double quantile(std::vector<double> values, double q);

} // namespace neurohand::engine
