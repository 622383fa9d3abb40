#pragma once

// A histogram of non-negative durations with fixed bins, filled on the real-time path (no
// allocation: the bins live in the object). Percentiles come from the bins, so they are exact to
// one bin width; the maximum is kept exactly.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace genu::hardware {

class LatencyHistogram {
public:
    static constexpr std::size_t kBinCount = 4096;

    // Bin i holds [i w, (i + 1) w); durations beyond the last bin are counted in it and only the
    // maximum knows them exactly.
    explicit LatencyHistogram(std::int64_t binWidthNs = 1000) : binWidthNs_(binWidthNs)
    {
        if (binWidthNs <= 0) {
            throw std::invalid_argument("LatencyHistogram bin width must be positive");
        }
    }

    // Thread: real-time (no alloc, no lock, no throw).
    void record(std::int64_t durationNs) noexcept
    {
        const std::int64_t d = std::max<std::int64_t>(durationNs, 0);
        const auto bin =
            static_cast<std::size_t>(std::min<std::int64_t>(d / binWidthNs_, kBinCount - 1));
        ++bins_[bin];
        ++count_;
        sumNs_ += static_cast<double>(d);
        maxNs_ = std::max(maxNs_, d);
    }

    // Thread: real-time (no alloc, no lock, no throw).
    void clear() noexcept
    {
        bins_.fill(0);
        count_ = 0;
        sumNs_ = 0.0;
        maxNs_ = 0;
    }

    std::uint64_t count() const noexcept { return count_; }
    std::int64_t binWidthNs() const noexcept { return binWidthNs_; }
    std::int64_t maxNs() const noexcept { return maxNs_; }
    double meanNs() const noexcept
    {
        return count_ == 0 ? 0.0 : sumNs_ / static_cast<double>(count_);
    }
    std::uint64_t binCount(std::size_t bin) const noexcept
    {
        return bin < kBinCount ? bins_[bin] : 0;
    }

    // The smallest bin upper edge below which at least the fraction p (0..1) of the durations lie,
    // never above the exact maximum; 0 when empty.
    std::int64_t percentileNs(double p) const noexcept
    {
        if (count_ == 0) {
            return 0;
        }
        const double clamped = std::clamp(p, 0.0, 1.0);
        const auto wanted = std::max<std::uint64_t>(
            1, static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(count_))));
        std::uint64_t cumulative = 0;
        for (std::size_t i = 0; i < kBinCount; ++i) {
            cumulative += bins_[i];
            if (cumulative >= wanted) {
                // The last bin is open-ended: only the maximum bounds it.
                return i + 1 == kBinCount
                    ? maxNs_
                    : std::min(static_cast<std::int64_t>(i + 1) * binWidthNs_, maxNs_);
            }
        }
        return maxNs_;
    }

private:
    std::int64_t binWidthNs_;
    std::array<std::uint64_t, kBinCount> bins_{};
    std::uint64_t count_ = 0;
    double sumNs_ = 0.0;
    std::int64_t maxNs_ = 0;
};

} // namespace genu::hardware
