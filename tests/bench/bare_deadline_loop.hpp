#pragma once

#include "hardware/clock.hpp"
#include "hardware/loop_statistics.hpp"
#include "hardware/realtime_thread.hpp"

#include <cstdint>

namespace genu::bench {

// The baseline of every jitter figure: nothing but the absolute-deadline sleep on the same kind of
// thread as the worker, re-aligned like the worker when it falls more than a period behind, so
// that both count missed deadlines alike. Records into STATISTICS for RUNNS; returns what the
// system granted (SCHED_FIFO, locked memory).
inline hardware::RealtimeReport runBareDeadlineLoop(hardware::LoopStatistics& statistics,
    std::int64_t periodNs, std::int64_t runNs, const hardware::RealtimeOptions& options)
{
    hardware::RealtimeThread thread;
    const hardware::RealtimeReport granted = thread.start(
        [&] {
            hardware::RealClock clock;
            std::int64_t release = clock.nowNs();
            const std::int64_t end = release + runNs;
            while (release < end) {
                clock.sleepUntilNs(release);
                const std::int64_t start = clock.nowNs();
                statistics.record(release, start, clock.nowNs());
                release += periodNs;
                const std::int64_t behind = clock.nowNs() - release;
                if (behind >= periodNs) {
                    release += behind / periodNs * periodNs;
                    statistics.recordSkippedReleases(static_cast<std::uint64_t>(behind / periodNs));
                }
            }
        },
        options);
    thread.join();
    return granted;
}

} // namespace genu::bench
