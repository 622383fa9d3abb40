#pragma once

// The worker's time source. The same worker code runs on the real clock (absolute-deadline sleeps
// on CLOCK_MONOTONIC) and on a virtual clock (no sleeping: time jumps to each deadline) for
// headless experiments and tests (architecture.md, "Threads and the path of one sample").

#include <cstdint>

namespace genu::hardware {

class Clock {
public:
    virtual ~Clock() = default;
    // Monotonic time (ns); only differences mean anything.
    // Thread: real-time (no alloc, no lock, no throw).
    virtual std::int64_t nowNs() noexcept = 0;
    // Returns at (or, on a real clock, as soon as possible after) deadlineNs; at once when it has
    // passed. Absolute, so that a late tick does not push every later tick back.
    // Thread: real-time (no alloc, no lock, no throw).
    virtual void sleepUntilNs(std::int64_t deadlineNs) noexcept = 0;
};

// CLOCK_MONOTONIC and clock_nanosleep(TIMER_ABSTIME).
class RealClock final : public Clock {
public:
    std::int64_t nowNs() noexcept override;
    void sleepUntilNs(std::int64_t deadlineNs) noexcept override;
};

// Time only moves when the worker sleeps (to the deadline) or when a test advances it (a tick that
// takes that long), so a run is deterministic and as fast as the computation allows.
class VirtualClock final : public Clock {
public:
    explicit VirtualClock(std::int64_t startNs = 0) noexcept : nowNs_(startNs) { }

    std::int64_t nowNs() noexcept override { return nowNs_; }
    void sleepUntilNs(std::int64_t deadlineNs) noexcept override
    {
        if (deadlineNs > nowNs_) {
            nowNs_ = deadlineNs;
        }
    }
    // Makes the current tick take durationNs longer (a late tick, in a test).
    void advanceNs(std::int64_t durationNs) noexcept { nowNs_ += durationNs; }

private:
    std::int64_t nowNs_;
};

} // namespace genu::hardware
