#pragma once

// The real-time worker's thread: SCHED_FIFO and locked memory when the system allows it, a warning
// (not a failure) when it does not, and which kernel we run on (architecture.md: development and
// the twin are fine on a normal kernel; the clinical workstation runs PREEMPT_RT and says so).

#include <pthread.h>

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace genu::hardware {

enum class KernelPreemption {
    None,        // no forced preemption (server kernels)
    Voluntary,   // PREEMPT_VOLUNTARY
    Preemptible, // PREEMPT (low-latency desktop)
    Dynamic,     // PREEMPT_DYNAMIC: chosen at boot, not real-time
    Realtime,    // PREEMPT_RT
};

const char* kernelPreemptionName(KernelPreemption preemption) noexcept;

// From `uname -v` and the contents of /sys/kernel/realtime (empty when the file does not exist).
KernelPreemption kernelPreemptionFrom(
    std::string_view unameVersion, std::string_view sysKernelRealtime) noexcept;

struct KernelInfo {
    KernelPreemption preemption = KernelPreemption::None;
    std::string release; // uname -r
    std::string version; // uname -v
};

KernelInfo detectKernel();

enum class Scheduling { Normal, Fifo };
enum class MemoryLocking { Leave, LockAll };

struct RealtimeOptions {
    Scheduling scheduling = Scheduling::Fifo;
    int priority = 80; // SCHED_FIFO priority, 1..99; above the kernel's threaded IRQs (50)
    // mlockall(MCL_CURRENT | MCL_FUTURE): process-wide and kept after the thread ends.
    MemoryLocking memory = MemoryLocking::LockAll;
    std::size_t stackBytes = 1024 * 1024; // with locked memory the whole stack is resident
};

// What was granted.
struct RealtimeReport {
    bool fifo = false;         // the thread runs under SCHED_FIFO
    int priority = 0;          // its SCHED_FIFO priority, 0 when not
    bool memoryLocked = false; // mlockall succeeded
    KernelInfo kernel;
};

class RealtimeThread {
public:
    RealtimeThread() = default;
    ~RealtimeThread();
    RealtimeThread(const RealtimeThread&) = delete;
    RealtimeThread& operator=(const RealtimeThread&) = delete;

    // Runs body on a new thread named kRealtimeThreadName (hardware/thread_name.hpp) with what
    // options ask for, as far as permitted; each refusal is a spdlog warning from this (the
    // starting) thread, never from the new one. Throws
    // std::system_error when no thread can be created at all, std::logic_error when one runs.
    RealtimeReport start(std::function<void()> body, const RealtimeOptions& options);
    // Waits for body to return; nothing when no thread runs.
    void join() noexcept;
    bool running() const noexcept { return started_; }

private:
    static void* trampoline(void* self) noexcept;

    std::function<void()> body_;
    pthread_t thread_{};
    bool started_ = false;
};

} // namespace genu::hardware
