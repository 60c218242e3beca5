// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/latency_stats.h>

#include <gtest/gtest.h>

namespace neurohand::engine {
namespace {

TEST(LatencyStats, SummarisesOneToHundred) {
    LatencyStats stats;
    for (int i = 100; i >= 1; --i) {
        stats.add(i);
    }
    const auto s = stats.summary();
    EXPECT_EQ(s.count, 100U);
    EXPECT_DOUBLE_EQ(s.meanMs, 50.5);
    EXPECT_DOUBLE_EQ(s.p50Ms, 50.5);
    EXPECT_NEAR(s.p95Ms, 95.05, 1e-9);
    EXPECT_DOUBLE_EQ(s.maxMs, 100.0);
}

TEST(LatencyStats, EmptySeriesIsAllZero) {
    const auto s = LatencyStats{}.summary();
    EXPECT_EQ(s.count, 0U);
    EXPECT_EQ(s.maxMs, 0.0);
    EXPECT_EQ(quantile({}, 0.5), 0.0);
}

} // namespace
} // namespace neurohand::engine
