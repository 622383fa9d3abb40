#include "hardware/worker.hpp"

#include <cmath>
#include <stdexcept>

namespace genu::hardware {

namespace {

constexpr double kNanosecondsPerSecond = 1e9;

std::int64_t periodFromSettings(const WorkerSettings& settings)
{
    // 1 kHz is the fastest the drives' current loops and the DAQ are specified for.
    if (!(settings.periodSeconds >= 1e-3 && settings.periodSeconds <= 1.0)) {
        throw std::invalid_argument("worker period must be between 0.001 s (1 kHz) and 1 s");
    }
    return static_cast<std::int64_t>(std::llround(settings.periodSeconds * kNanosecondsPerSecond));
}

std::size_t slotsFor(double seconds, double periodSeconds)
{
    return static_cast<std::size_t>(std::ceil(seconds / periodSeconds - 1e-9));
}

std::size_t recordingCapacity(const WorkerSettings& settings)
{
    if (!(settings.recordingSeconds >= 60.0) || !std::isfinite(settings.recordingSeconds)) {
        throw std::invalid_argument("the recording ring must hold at least 60 s (architecture.md)");
    }
    return slotsFor(settings.recordingSeconds, settings.periodSeconds);
}

std::size_t holdMargin(const WorkerSettings& settings)
{
    if (!(settings.holdMarginSeconds > 0.0) ||
        2.0 * settings.holdMarginSeconds >= settings.recordingSeconds) {
        throw std::invalid_argument(
            "the recording hold margin must be positive and below half the ring");
    }
    return slotsFor(settings.holdMarginSeconds, settings.periodSeconds);
}

void checkStalls(const WorkerSettings& settings)
{
    if (settings.stallCount > settings.stalls.size()) {
        throw std::invalid_argument("at most 16 injected stalls");
    }
    for (std::size_t i = 0; i < settings.stallCount; ++i) {
        const InjectedStall& s = settings.stalls[i];
        if (!(s.at >= 0.0) || !(s.durationSeconds > 0.0) ||
            !std::isfinite(s.at + s.durationSeconds) ||
            (i > 0 && s.at < settings.stalls[i - 1].at)) {
            throw std::invalid_argument(
                "injected stalls need times >= 0 in order and positive durations");
        }
    }
}

} // namespace

bool TickOutput::raise(
    EventCode code, EventPriority priority, std::int64_t value, std::uint32_t sequence) noexcept
{
    if (eventCount_ == events_.size()) {
        return false;
    }
    Event& event = events_[eventCount_++];
    event.tick = sample.tick;
    event.t = sample.t;
    event.code = code;
    event.priority = priority;
    event.sequence = sequence;
    event.value = value;
    return true;
}

void TickOutput::reset(std::uint64_t tick, double t) noexcept
{
    tau.setZero();
    disableDrives = false;
    disableReason = 0;
    brakesApplied = false;
    sample = telemetry::Sample{};
    sample.tick = tick;
    sample.t = t;
    eventCount_ = 0;
}

Worker::Worker(RobotIo& robot, Clock& clock, TickHandler& handler, const WorkerSettings& settings)
    : robot_(robot), clock_(clock), handler_(handler), settings_(settings),
      periodNs_(periodFromSettings(settings)), holdMarginSlots_(holdMargin(settings)),
      commands_(settings.commandRingCapacity), gui_(settings.guiRingCapacity),
      recorded_(recordingCapacity(settings)), events_(settings.eventRingCapacity),
      eventReserveSlots_(events_.capacity() / 4), statistics_(periodNs_)
{
    checkStalls(settings);
}

Worker::~Worker() { stop(); }

void Worker::begin() noexcept
{
    beginNs_ = clock_.nowNs();
    releaseNs_ = beginNs_;
    previousStartNs_ = beginNs_ - periodNs_;
    tick_ = 0;
    nextStall_ = 0;
    statistics_.clear();
    tickCount_.store(0, std::memory_order_release);
}

void Worker::runTicks(std::uint64_t n) noexcept
{
    for (std::uint64_t i = 0; i < n; ++i) {
        clock_.sleepUntilNs(releaseNs_);
        if (nextStall_ < settings_.stallCount &&
            static_cast<double>(releaseNs_ - beginNs_) / kNanosecondsPerSecond >=
                settings_.stalls[nextStall_].at) {
            const double stall = settings_.stalls[nextStall_++].durationSeconds;
            clock_.sleepUntilNs(clock_.nowNs() +
                static_cast<std::int64_t>(std::llround(stall * kNanosecondsPerSecond)));
        }
        tick();
    }
}

void Worker::publish(EventCode code, std::int64_t value, std::uint32_t sequence) noexcept
{
    Event event;
    event.tick = tick_;
    event.t = output_.sample.t;
    event.code = code;
    event.priority = defaultPriority(code);
    event.sequence = sequence;
    event.value = value;
    push(event);
}

void Worker::push(const Event& event) noexcept
{
    const bool kept =
        (event.priority != EventPriority::Low || events_.freeSlots() > eventReserveSlots_) &&
        events_.push(event);
    if (!kept) {
        eventsDropped_.fetch_add(1, std::memory_order_acq_rel);
    }
}

void Worker::latch(WorkerFault fault, EventCode code, std::int64_t value) noexcept
{
    if ((faults_.fetch_or(fault, std::memory_order_acq_rel) & fault) == 0) {
        publish(code, value);
    }
}

void Worker::clearFaults(const RobotReading& reading) noexcept
{
    // A latch is released only when its cause has gone; the rest stay latched.
    std::uint32_t cleared = 0;
    if (reading.status != RobotStatus::Faulted) {
        cleared |= kWorkerFaultRobot;
    }
    if (recorded_.freeSlots() > 0) {
        cleared |= kWorkerFaultRecording;
    }
    faults_.fetch_and(~cleared, std::memory_order_acq_rel);
}

void Worker::tick() noexcept
{
    const std::int64_t startNs = clock_.nowNs();
    const double t = static_cast<double>(releaseNs_ - beginNs_) / kNanosecondsPerSecond;
    output_.reset(tick_, t);

    const std::size_t commandCount = commands_.popInto(std::span<Command>(commandBuffer_));
    for (std::size_t i = 0; i < commandCount; ++i) {
        publish(EventCode::CommandReceived, static_cast<std::int64_t>(commandBuffer_[i].type),
            commandBuffer_[i].sequence);
    }

    const RobotReading reading = robot_.read();
    for (std::size_t i = 0; i < commandCount; ++i) {
        if (commandBuffer_[i].type == CommandType::Acknowledge) {
            clearFaults(reading);
        }
    }
    if (reading.status == RobotStatus::Faulted && (faults() & kWorkerFaultRobot) == 0) {
        robot_.onError();
        latch(kWorkerFaultRobot, EventCode::RobotFault, static_cast<std::int64_t>(reading.fault));
    }

    // Hysteresis, so that a recorder hovering at the margin does not toggle the hold every tick.
    const std::size_t freeSlots = recorded_.freeSlots();
    if (!holdRequested_ && freeSlots <= holdMarginSlots_) {
        holdRequested_ = true;
        publish(EventCode::RecordingBacklog, static_cast<std::int64_t>(freeSlots));
    } else if (holdRequested_ && freeSlots >= 2 * holdMarginSlots_) {
        holdRequested_ = false;
        publish(EventCode::RecordingRecovered, static_cast<std::int64_t>(freeSlots));
    }

    TickInput input;
    input.tick = tick_;
    input.t = t;
    input.dt = static_cast<double>(startNs - previousStartNs_) / kNanosecondsPerSecond;
    input.reading = reading;
    input.commands = std::span<const Command>(commandBuffer_.data(), commandCount);
    input.holdRequested = holdRequested_;
    input.faults = faults();
    handler_.onTick(input, output_);

    if (output_.disableDrives && (faults() & kWorkerFaultRobot) == 0) {
        // The supervisor's decision (a blind counter), not the backend's: said as such.
        robot_.onError();
        latch(kWorkerFaultRobot, EventCode::DrivesDisabled,
            static_cast<std::int64_t>(output_.disableReason));
    }
    robot_.setBrakes(output_.brakesApplied);
    robot_.write(output_.tau);
    heartbeat_ = !heartbeat_;
    robot_.setHeartbeat(heartbeat_);
    const std::int64_t writtenNs = clock_.nowNs();
    const bool missed = statistics_.record(releaseNs_, startNs, writtenNs);

    telemetry::Sample& sample = output_.sample;
    sample.tick = tick_;
    sample.t = t;
    for (std::size_t i = 0; i < sample.q.size(); ++i) {
        sample.q[i] = reading.q[static_cast<Eigen::Index>(i)];
        sample.tau[i] = output_.tau[static_cast<Eigen::Index>(i)];
    }
    if (missed) {
        sample.flags |= telemetry::kFlagDeadlineMissed;
    }
    if (holdRequested_) {
        sample.flags |= telemetry::kFlagHold;
    }
    if (faults() != 0) {
        sample.flags |= telemetry::kFlagFault;
    }
    // The display may lose samples (counted by the ring, shown as display drops); the record may
    // not.
    static_cast<void>(gui_.push(sample));
    if (recorded_.push(sample)) {
        recordingFailing_ = false;
    } else {
        const std::uint64_t lost = samplesLost_.fetch_add(1, std::memory_order_acq_rel) + 1;
        faults_.fetch_or(kWorkerFaultRecording, std::memory_order_acq_rel);
        // One alarm per run of losses, not one per lost sample.
        if (!recordingFailing_) {
            publish(EventCode::RecordingLost, static_cast<std::int64_t>(lost));
        }
        recordingFailing_ = true;
    }

    for (const Event& event : output_.events()) {
        push(event);
    }
    previousStartNs_ = startNs;
    ++tick_;
    tickCount_.store(tick_, std::memory_order_release);

    // More than a whole period behind: give up the releases that have passed rather than run a
    // burst of back-to-back catch-up ticks; the skipped ones are counted.
    releaseNs_ += periodNs_;
    const std::int64_t behindNs = clock_.nowNs() - releaseNs_;
    if (behindNs >= periodNs_) {
        const std::int64_t skipped = behindNs / periodNs_;
        releaseNs_ += skipped * periodNs_;
        statistics_.recordSkippedReleases(static_cast<std::uint64_t>(skipped));
    }
}

RealtimeReport Worker::start(const RealtimeOptions& options)
{
    stopRequested_.store(false, std::memory_order_release);
    return thread_.start(
        [this] {
            begin();
            while (!stopRequested_.load(std::memory_order_acquire)) {
                runTicks(1);
            }
        },
        options);
}

void Worker::stop() noexcept
{
    stopRequested_.store(true, std::memory_order_release);
    thread_.join();
}

} // namespace genu::hardware
