// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/spsc_ring.h>

#include <gtest/gtest.h>

#include <thread>

namespace neurohand::engine {
namespace {

TEST(SpscRing, PopsInPushOrder) {
    SpscRing<int> ring(4);
    EXPECT_TRUE(ring.tryPush(1));
    EXPECT_TRUE(ring.tryPush(2));
    EXPECT_EQ(ring.size(), 2U);
    EXPECT_EQ(ring.tryPop(), 1);
    EXPECT_EQ(ring.tryPop(), 2);
    EXPECT_FALSE(ring.tryPop().has_value());
}

TEST(SpscRing, PushWhenFullReportsOverrun) {
    SpscRing<int> ring(2);
    EXPECT_TRUE(ring.tryPush(1));
    EXPECT_TRUE(ring.tryPush(2));
    EXPECT_FALSE(ring.tryPush(3));
    EXPECT_EQ(ring.overruns(), 1U);
    EXPECT_EQ(ring.size(), 2U);
    EXPECT_EQ(ring.tryPop(), 1); // nothing was overwritten
    EXPECT_TRUE(ring.tryPush(4));
    EXPECT_EQ(ring.tryPop(), 2);
    EXPECT_EQ(ring.tryPop(), 4);
}

TEST(SpscRing, TwoThreadsTransferEveryValueOnceInOrder) {
    constexpr int kCount = 200000;
    SpscRing<int> ring(64);
    std::jthread producer([&] {
        for (int i = 0; i < kCount;) {
            if (ring.tryPush(i)) {
                ++i;
            } else {
                std::this_thread::yield();
            }
        }
    });
    long long sum = 0;
    int expected = 0;
    while (expected < kCount) {
        if (auto v = ring.tryPop()) {
            ASSERT_EQ(*v, expected);
            sum += *v;
            ++expected;
        } else {
            std::this_thread::yield();
        }
    }
    EXPECT_EQ(sum, static_cast<long long>(kCount) * (kCount - 1) / 2);
}

} // namespace
} // namespace neurohand::engine
