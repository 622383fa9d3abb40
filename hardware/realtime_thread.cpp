#include "hardware/realtime_thread.hpp"

#include "hardware/thread_name.hpp"

#include <spdlog/spdlog.h>

#include <sched.h>
#include <sys/mman.h>
#include <sys/utsname.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace genu::hardware {

const char* kernelPreemptionName(KernelPreemption preemption) noexcept
{
    switch (preemption) {
    case KernelPreemption::None:
        return "none";
    case KernelPreemption::Voluntary:
        return "voluntary";
    case KernelPreemption::Preemptible:
        return "preempt";
    case KernelPreemption::Dynamic:
        return "preempt-dynamic";
    case KernelPreemption::Realtime:
        return "preempt-rt";
    }
    return "unknown";
}

KernelPreemption kernelPreemptionFrom(
    std::string_view unameVersion, std::string_view sysKernelRealtime) noexcept
{
    // /sys/kernel/realtime exists (and holds 1) only on PREEMPT_RT kernels; older RT patches say
    // "PREEMPT RT" in the version string instead.
    if (!sysKernelRealtime.empty() && sysKernelRealtime.front() == '1') {
        return KernelPreemption::Realtime;
    }
    if (unameVersion.find("PREEMPT_RT") != std::string_view::npos ||
        unameVersion.find("PREEMPT RT") != std::string_view::npos) {
        return KernelPreemption::Realtime;
    }
    if (unameVersion.find("PREEMPT_DYNAMIC") != std::string_view::npos) {
        return KernelPreemption::Dynamic;
    }
    if (unameVersion.find("PREEMPT") != std::string_view::npos) {
        return KernelPreemption::Preemptible;
    }
    if (unameVersion.find("VOLUNTARY") != std::string_view::npos) {
        return KernelPreemption::Voluntary;
    }
    return KernelPreemption::None;
}

KernelInfo detectKernel()
{
    KernelInfo info;
    utsname names{};
    if (uname(&names) == 0) {
        info.release = names.release;
        info.version = names.version;
    }
    std::string realtime;
    std::ifstream file("/sys/kernel/realtime");
    if (file) {
        std::getline(file, realtime);
    }
    info.preemption = kernelPreemptionFrom(info.version, realtime);
    return info;
}

RealtimeThread::~RealtimeThread() { join(); }

void* RealtimeThread::trampoline(void* self) noexcept
{
    // Named before the body runs, so that its first tick is already findable by name.
    setCurrentThreadName(kRealtimeThreadName);
    static_cast<RealtimeThread*>(self)->body_();
    return nullptr;
}

RealtimeReport RealtimeThread::start(std::function<void()> body, const RealtimeOptions& options)
{
    if (started_) {
        throw std::logic_error("RealtimeThread::start: a thread is already running");
    }
    RealtimeReport report;
    report.kernel = detectKernel();
    if (report.kernel.preemption != KernelPreemption::Realtime) {
        spdlog::info(
            "real-time worker: kernel {} ({}) is not PREEMPT_RT; fine for development and the twin",
            report.kernel.release, kernelPreemptionName(report.kernel.preemption));
    }

    if (options.memory == MemoryLocking::LockAll) {
        if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
            report.memoryLocked = true;
        } else {
            spdlog::warn("real-time worker: mlockall failed ({}); page faults may delay ticks "
                         "(raise RLIMIT_MEMLOCK or grant CAP_IPC_LOCK)",
                std::strerror(errno));
        }
    }

    body_ = std::move(body);
    pthread_attr_t attributes;
    pthread_attr_init(&attributes);
    pthread_attr_setstacksize(&attributes, options.stackBytes);
    int error = EPERM;
    if (options.scheduling == Scheduling::Fifo) {
        sched_param parameters{};
        parameters.sched_priority = options.priority;
        pthread_attr_setinheritsched(&attributes, PTHREAD_EXPLICIT_SCHED);
        pthread_attr_setschedpolicy(&attributes, SCHED_FIFO);
        pthread_attr_setschedparam(&attributes, &parameters);
        error = pthread_create(&thread_, &attributes, &RealtimeThread::trampoline, this);
        if (error == 0) {
            report.fifo = true;
            report.priority = options.priority;
        } else {
            spdlog::warn(
                "real-time worker: SCHED_FIFO priority {} refused ({}); running with normal "
                "scheduling (raise RLIMIT_RTPRIO or grant CAP_SYS_NICE)",
                options.priority, std::strerror(error));
            pthread_attr_setinheritsched(&attributes, PTHREAD_INHERIT_SCHED);
        }
    }
    if (!report.fifo) {
        error = pthread_create(&thread_, &attributes, &RealtimeThread::trampoline, this);
    }
    pthread_attr_destroy(&attributes);
    if (error != 0) {
        throw std::system_error(
            error, std::generic_category(), "RealtimeThread::start: pthread_create");
    }
    started_ = true;
    return report;
}

void RealtimeThread::join() noexcept
{
    if (started_) {
        pthread_join(thread_, nullptr);
        started_ = false;
    }
}

} // namespace genu::hardware
