#pragma once

// Timing of the worker loop (architecture.md: period, jitter histogram, overruns, consecutive
// misses). Tick k is released at r_k = r_0 + k T; it starts at s_k (after the sleep) and has
// written its command at w_k. Its deadline is the next release: it misses it when w_k > r_k + T, so
// a late wake-up and a long computation both count. An overrun is a tick whose own work (w_k - s_k)
// took longer than T. Missed deadlines are counted by elapsed time: a late tick counts one, and
// every release the loop then gives up to re-align counts one more, so a stall of T counts about T
// / period (architecture.md, "Safety semantics").

#include "hardware/latency_histogram.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace genu::hardware {

class LoopStatistics {
public:
    explicit LoopStatistics(std::int64_t periodNs, std::int64_t binWidthNs = 1000)
        : periodNs_(periodNs), periodJitter_(binWidthNs), wakeLatency_(binWidthNs),
          tickDuration_(binWidthNs)
    {
        if (periodNs <= 0) {
            throw std::invalid_argument("LoopStatistics period must be positive");
        }
    }

    // Records tick k; returns whether it missed its deadline.
    // Thread: real-time (no alloc, no lock, no throw).
    bool record(std::int64_t releaseNs, std::int64_t startNs, std::int64_t writtenNs) noexcept
    {
        if (ticks_ > 0) {
            const std::int64_t period = startNs - previousStartNs_;
            periodJitter_.record(period > periodNs_ ? period - periodNs_ : periodNs_ - period);
            minPeriodNs_ = ticks_ == 1 ? period : std::min(minPeriodNs_, period);
            maxPeriodNs_ = std::max(maxPeriodNs_, period);
        }
        previousStartNs_ = startNs;
        ++ticks_;
        wakeLatency_.record(startNs - releaseNs);
        tickDuration_.record(writtenNs - startNs);
        if (writtenNs - startNs > periodNs_) {
            ++overruns_;
        }
        const bool missed = writtenNs > releaseNs + periodNs_;
        if (missed) {
            ++missedDeadlines_;
            ++consecutiveMisses_;
            maxConsecutiveMisses_ = std::max(maxConsecutiveMisses_, consecutiveMisses_);
        } else {
            consecutiveMisses_ = 0;
        }
        return missed;
    }

    // Releases given up because the loop fell more than a period behind (it re-aligns to the next
    // future release instead of running a burst of catch-up ticks): each is a missed deadline.
    // Thread: real-time (no alloc, no lock, no throw).
    void recordSkippedReleases(std::uint64_t count) noexcept
    {
        skippedReleases_ += count;
        missedDeadlines_ += count;
    }

    // Thread: real-time (no alloc, no lock, no throw).
    void clear() noexcept
    {
        periodJitter_.clear();
        wakeLatency_.clear();
        tickDuration_.clear();
        ticks_ = missedDeadlines_ = overruns_ = skippedReleases_ = 0;
        consecutiveMisses_ = maxConsecutiveMisses_ = 0;
        previousStartNs_ = minPeriodNs_ = maxPeriodNs_ = 0;
    }

    std::int64_t periodNs() const noexcept { return periodNs_; }
    std::uint64_t ticks() const noexcept { return ticks_; }
    // |s_k - s_{k-1} - T| for k >= 1.
    const LatencyHistogram& periodJitter() const noexcept { return periodJitter_; }
    // s_k - r_k: how late the sleep returned (or how late a long previous tick let this one start).
    const LatencyHistogram& wakeLatency() const noexcept { return wakeLatency_; }
    // w_k - s_k: the tick's work, from waking to the command written.
    const LatencyHistogram& tickDuration() const noexcept { return tickDuration_; }
    std::int64_t minPeriodNs() const noexcept { return minPeriodNs_; }
    std::int64_t maxPeriodNs() const noexcept { return maxPeriodNs_; }
    std::uint64_t missedDeadlines() const noexcept { return missedDeadlines_; }
    std::uint64_t overruns() const noexcept { return overruns_; }
    std::uint64_t skippedReleases() const noexcept { return skippedReleases_; }
    // Misses in a row up to the last recorded tick (0 when it met its deadline).
    std::uint32_t consecutiveMisses() const noexcept { return consecutiveMisses_; }
    std::uint32_t maxConsecutiveMisses() const noexcept { return maxConsecutiveMisses_; }

private:
    std::int64_t periodNs_;
    LatencyHistogram periodJitter_;
    LatencyHistogram wakeLatency_;
    LatencyHistogram tickDuration_;
    std::uint64_t ticks_ = 0;
    std::uint64_t missedDeadlines_ = 0;
    std::uint64_t overruns_ = 0;
    std::uint64_t skippedReleases_ = 0;
    std::uint32_t consecutiveMisses_ = 0;
    std::uint32_t maxConsecutiveMisses_ = 0;
    std::int64_t previousStartNs_ = 0;
    std::int64_t minPeriodNs_ = 0;
    std::int64_t maxPeriodNs_ = 0;
};

} // namespace genu::hardware
