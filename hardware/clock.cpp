#include "hardware/clock.hpp"

#include <cerrno>
#include <ctime>

namespace genu::hardware {

namespace {

constexpr std::int64_t kNanosecondsPerSecond = 1'000'000'000;

} // namespace

std::int64_t RealClock::nowNs() noexcept
{
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    return static_cast<std::int64_t>(now.tv_sec) * kNanosecondsPerSecond + now.tv_nsec;
}

void RealClock::sleepUntilNs(std::int64_t deadlineNs) noexcept
{
    timespec deadline{};
    deadline.tv_sec = static_cast<time_t>(deadlineNs / kNanosecondsPerSecond);
    deadline.tv_nsec = static_cast<long>(deadlineNs % kNanosecondsPerSecond);
    // A signal interrupts the sleep; the deadline is absolute, so sleeping again is exact.
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) { }
}

} // namespace genu::hardware
