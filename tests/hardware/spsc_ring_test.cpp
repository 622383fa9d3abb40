#include "hardware/ring_sample_source.hpp"
#include "hardware/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <thread>
#include <vector>

namespace {

using genu::hardware::RingSampleSource;
using genu::hardware::SpscRing;

TEST(SpscRing, CapacityIsRoundedUpToAPowerOfTwo)
{
    EXPECT_EQ(SpscRing<int>(1).capacity(), 1u);
    EXPECT_EQ(SpscRing<int>(5).capacity(), 8u);
    EXPECT_EQ(SpscRing<int>(64).capacity(), 64u);
    EXPECT_THROW(SpscRing<int>(0), std::invalid_argument);
}

TEST(SpscRing, PopsInPushOrderAcrossManyWrapArounds)
{
    SpscRing<std::uint64_t> ring(8);
    std::uint64_t next = 0;
    std::uint64_t expected = 0;
    for (int round = 0; round < 1000; ++round) {
        const int burst = 1 + round % 8;
        for (int i = 0; i < burst; ++i) {
            ASSERT_TRUE(ring.push(next++));
        }
        EXPECT_EQ(ring.size(), static_cast<std::size_t>(burst));
        std::uint64_t value = 0;
        while (ring.pop(value)) {
            ASSERT_EQ(value, expected++);
        }
    }
    EXPECT_EQ(expected, next);
    EXPECT_EQ(ring.dropped(), 0u);
}

TEST(SpscRing, RefusesAndCountsPushesWhenFull)
{
    SpscRing<int> ring(4);
    for (int i = 0; i < 4; ++i) {
        EXPECT_TRUE(ring.push(i));
    }
    EXPECT_EQ(ring.freeSlots(), 0u);
    EXPECT_FALSE(ring.push(100));
    EXPECT_FALSE(ring.push(101));
    EXPECT_EQ(ring.dropped(), 2u);
    int value = -1;
    ASSERT_TRUE(ring.pop(value));
    EXPECT_EQ(value, 0);
    EXPECT_EQ(ring.freeSlots(), 1u);
    EXPECT_TRUE(ring.push(4));
    std::array<int, 8> out{};
    ASSERT_EQ(ring.popInto(out), 4u);
    EXPECT_EQ(out[0], 1);
    EXPECT_EQ(out[3], 4);
    EXPECT_FALSE(ring.pop(value));
    EXPECT_EQ(ring.dropped(), 2u);
}

TEST(SpscRing, PopIntoTakesAtMostTheSpanAndKeepsTheRest)
{
    SpscRing<int> ring(16);
    for (int i = 0; i < 10; ++i) {
        ASSERT_TRUE(ring.push(i));
    }
    std::array<int, 4> out{};
    EXPECT_EQ(ring.popInto(out), 4u);
    EXPECT_EQ(out[3], 3);
    EXPECT_EQ(ring.size(), 6u);
    EXPECT_EQ(ring.popInto(std::span<int>(out.data(), 0)), 0u);
    int value = 0;
    ASSERT_TRUE(ring.pop(value));
    EXPECT_EQ(value, 4);
}

TEST(SpscRing, DeliversMillionsOfItemsInOrderWithoutLossAcrossTwoThreads)
{
    constexpr std::uint64_t kItems = 4'000'000;
    SpscRing<std::uint64_t> ring(1024);
    std::thread producer([&] {
        for (std::uint64_t i = 0; i < kItems; ++i) {
            while (!ring.push(i)) {
                std::this_thread::yield();
            }
        }
    });
    std::uint64_t expected = 0;
    bool ordered = true;
    std::array<std::uint64_t, 64> batch{};
    while (expected < kItems) {
        const std::size_t n = ring.popInto(batch);
        for (std::size_t i = 0; i < n; ++i) {
            ordered = ordered && batch[i] == expected;
            ++expected;
        }
    }
    producer.join();
    EXPECT_TRUE(ordered);
    EXPECT_EQ(expected, kItems);
    // Each refused push was retried, so drops were counted but nothing was lost.
    EXPECT_EQ(ring.size(), 0u);
}

TEST(SpscRing, CountsEveryDropWhenTheConsumerFallsBehindAcrossTwoThreads)
{
    constexpr std::uint64_t kItems = 2'000'000;
    SpscRing<std::uint64_t> ring(256);
    std::uint64_t accepted = 0;
    std::thread producer([&] {
        for (std::uint64_t i = 0; i < kItems; ++i) {
            accepted += ring.push(i) ? 1 : 0;
        }
    });
    std::vector<std::uint64_t> received;
    received.reserve(kItems);
    std::uint64_t value = 0;
    for (;;) {
        if (ring.pop(value)) {
            received.push_back(value);
        } else if (received.size() + ring.dropped() == kItems) {
            break;
        } else {
            std::this_thread::yield();
        }
    }
    producer.join();
    EXPECT_EQ(received.size(), accepted);
    EXPECT_EQ(received.size() + ring.dropped(), kItems);
    bool increasing = true;
    for (std::size_t i = 1; i < received.size(); ++i) {
        increasing = increasing && received[i] > received[i - 1];
    }
    EXPECT_TRUE(increasing);
}

TEST(RingSampleSource, DrainsTheRingOldestFirstAndReportsItsDrops)
{
    SpscRing<genu::telemetry::Sample> ring(2);
    RingSampleSource source{genu::hardware::RingConsumer<genu::telemetry::Sample>(ring)};
    for (std::uint64_t k = 0; k < 3; ++k) {
        genu::telemetry::Sample sample;
        sample.tick = k;
        EXPECT_EQ(ring.push(sample), k < 2) << "a ring of 2 refuses the third";
    }
    std::array<genu::telemetry::Sample, 4> out{};
    ASSERT_EQ(source.drain(out), 2u);
    EXPECT_EQ(out[0].tick, 0u);
    EXPECT_EQ(out[1].tick, 1u);
    EXPECT_EQ(source.dropped(), 1u);
    EXPECT_EQ(source.drain(out), 0u);
}

} // namespace
