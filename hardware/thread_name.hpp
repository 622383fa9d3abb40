#pragma once

// Thread names as the kernel keeps them (/proc/<pid>/task/<tid>/comm), which is what `top -H`,
// `ps -L`, perf, gdb and a PREEMPT_RT tuning script (chrt, taskset by name) see: a thread that runs
// control ticks is kRealtimeThreadName while it ticks, whichever thread it is (the worker's own
// real-time thread, or a thread that ticks a fast session for a while). Linux keeps at most 15
// bytes; a longer name is cut.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace genu::hardware {

inline constexpr std::size_t kMaxThreadNameLength = 15; // TASK_COMM_LEN - 1
inline constexpr char kRealtimeThreadName[] = "genu-rt";

// Names the calling thread, cut to kMaxThreadNameLength bytes; false when the system refuses.
// Thread: real-time (no alloc, no lock, no throw): one prctl.
bool setCurrentThreadName(std::string_view name) noexcept;
// The calling thread's name ("" when it cannot be read).
std::string currentThreadName();

// Names the calling thread while alive and gives it back its previous name when destroyed: for a
// thread that runs control ticks only for a while, e.g. around Worker::runTicks on a virtual clock
// in the CLI's main thread or a session's fast-mode thread:
//   { hardware::ScopedThreadName name(hardware::kRealtimeThreadName); worker.runTicks(n); }
// Construct and destroy it on the same thread.
class ScopedThreadName {
public:
    explicit ScopedThreadName(std::string_view name) noexcept;
    ~ScopedThreadName();
    ScopedThreadName(const ScopedThreadName&) = delete;
    ScopedThreadName& operator=(const ScopedThreadName&) = delete;

    // Whether the name was set (and will be restored).
    bool applied() const noexcept { return applied_; }

private:
    std::array<char, kMaxThreadNameLength + 1> previous_{};
    bool applied_ = false;
};

} // namespace genu::hardware
