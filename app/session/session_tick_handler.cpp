#include "app/session/session_tick_handler.hpp"

#include "core/clinical/leg_mass_measurement.hpp"
#include "hardware/sim_robot.hpp"

#include <algorithm>
#include <cmath>

namespace genu::session {

namespace {

constexpr double kMillimetresPerMetre = 1000.0;
constexpr int kExerciseStage = 1;

} // namespace

SessionTickHandler::SessionTickHandler(hardware::ControlLoop& loop,
    const trajectory::Trajectory& trajectory, double periodSeconds,
    clinical::LegMassScale legMassScale)
    : loop_(loop), trajectory_(trajectory), period_(periodSeconds), legMassScale_(legMassScale)
{
    int lastRepetition = -1;
    for (const trajectory::Segment& s : trajectory.segments()) {
        stageCount_ = std::max(stageCount_, s.stage + 1);
        if (s.stage != kExerciseStage) {
            continue;
        }
        if (s.repetition != lastRepetition) {
            repetitionEnds_.push_back(0.0);
            lastRepetition = s.repetition;
        }
        repetitionEnds_.back() = s.startTime + s.duration;
    }
    stageCount_ = std::min(stageCount_, kMaxStages);
    const trajectory::PathGuidance& guidance = loop.supervisor().guidance();
    if (guidance.isokinetic()) {
        metrics_.isokinetic = clinical::IsokineticMetrics(guidance.settings().isokineticSpeed);
    }
}

void SessionTickHandler::onTick(
    const hardware::TickInput& input, hardware::TickOutput& output) noexcept
{
    const safety::SafetyState before = loop_.supervisor().state();
    const bool hold = input.holdRequested || recorderAlarm_.load(std::memory_order_acquire);
    if (!hold) {
        pauseSent_ = false;
    }
    std::size_t n = 0;
    for (const hardware::Command& c : input.commands) {
        if (hold &&
            (c.type == hardware::CommandType::Start || c.type == hardware::CommandType::Resume)) {
            continue;
        }
        commands_[n++] = c;
    }
    // Only running accepts a pause: a hold asked for during a transfer (a resume's re-planned move)
    // pauses as soon as the transfer has reached the path.
    if (hold && !pauseSent_ && before == safety::SafetyState::Running && n < commands_.size()) {
        hardware::Command pause;
        pause.type = hardware::CommandType::Pause;
        commands_[n++] = pause;
        pauseSent_ = true;
    }
    if (stopAt_ >= 0.0 && !stopSent_ && input.t >= stopAt_ && n < commands_.size()) {
        hardware::Command stop;
        stop.type = hardware::CommandType::Stop;
        commands_[n++] = stop;
        stopSent_ = true;
        // In the record like a therapist's stop, with no command sequence: the session's own.
        output.raise(hardware::EventCode::CommandReceived,
            static_cast<std::int64_t>(hardware::CommandType::Stop), 0);
    }
    hardware::TickInput forwarded = input;
    forwarded.commands = std::span<const hardware::Command>(commands_.data(), n);
    loop_.onTick(forwarded, output);

    const safety::SafetyState state = loop_.supervisor().state();
    if (twin_ != nullptr) {
        twin_->setExerciseRuns(state == safety::SafetyState::Running);
    }
    const trajectory::TrajectoryPlayer& player = loop_.supervisor().player();
    const double pathTime = player.pathTime();
    const trajectory::TrajectorySample planned = trajectory_.sample(pathTime);
    int completed = 0;
    while (completed < static_cast<int>(repetitionEnds_.size()) &&
        repetitionEnds_[static_cast<std::size_t>(completed)] <= pathTime + 1e-9) {
        ++completed;
    }
    // The session's figures are over every tick, as the record holds them: the review and the
    // report compute theirs from the recorded samples, and the therapist sees one number.
    accumulate(output, input.t);
    if (state == safety::SafetyState::Running) {
        if ((output.sample.flags & telemetry::kFlagWeighing) != 0) {
            weigh(output.sample);
        } else if ((output.sample.flags & telemetry::kFlagEffortAlongPath) != 0) {
            const Eigen::Vector4d& rate = loop_.lastSupervision().reference.poseRate;
            metrics_.effort.add(output.sample.effortAlongPath, output.sample.effortAlongPathSigma,
                std::hypot(rate[0], rate[1]), input.dt, planned.repetition);
        }
        if (metrics_.isokinetic.setSpeed() > 0.0 &&
            (output.sample.flags & telemetry::kFlagWeighing) == 0) {
            const model::Pose measured = loop_.measuredPoseRate();
            metrics_.isokinetic.add(player.rate() * loop_.lastSupervision().reference.centrePace,
                std::hypot(measured[0], measured[1]),
                (output.sample.flags & telemetry::kFlagEffortAlongPath) != 0,
                output.sample.effortAlongPath, input.dt, planned.repetition, pathTime);
        }
    }
    // The worker completes the sample after the handler (tick, t, q, tau, flags), not its pose or
    // stage.
    metrics_.motion.add(output.sample);
    metrics_.last = output.sample;
    metrics_.last.tick = input.tick;
    metrics_.last.t = input.t;
    metrics_.haveLast = true;

    const double jitter = input.tick > 0 ? std::abs(input.dt - period_) : 0.0;
    if (input.t - jitterWindowStart_ >= 1.0) {
        jitterMaxMs_.store(jitterWindowMax_ * 1e3, std::memory_order_relaxed);
        jitterWindowMax_ = 0.0;
        jitterWindowStart_ = input.t;
    }
    jitterWindowMax_ = std::max(jitterWindowMax_, jitter);
    // Counted by elapsed time: a stall of T missed about T / period deadlines.
    if (input.tick > 0 && input.dt > 1.5 * period_) {
        const auto periods = static_cast<std::uint64_t>(std::llround(input.dt / period_));
        missed_.fetch_add(periods - 1, std::memory_order_relaxed);
    }
    if ((state == safety::SafetyState::EmergencyStopping ||
            state == safety::SafetyState::EmergencyStopped) &&
        !emergency_.load(std::memory_order_relaxed)) {
        emergencyTick_.store(input.tick, std::memory_order_relaxed);
        emergency_.store(true, std::memory_order_release);
    }
    weighing_.store(
        (output.sample.flags & telemetry::kFlagWeighing) != 0, std::memory_order_relaxed);
    brakes_.store(output.brakesApplied, std::memory_order_relaxed);
    t_.store(input.t, std::memory_order_relaxed);
    pathTime_.store(pathTime, std::memory_order_relaxed);
    stage_.store(planned.stage, std::memory_order_relaxed);
    repetition_.store(planned.repetition, std::memory_order_relaxed);
    completed_.store(completed, std::memory_order_relaxed);
    holding_.store(hold, std::memory_order_relaxed);
    state_.store(static_cast<std::uint8_t>(state), std::memory_order_relaxed);
    tick_.store(input.tick, std::memory_order_release);
}

void SessionTickHandler::weigh(const telemetry::Sample& sample) noexcept
{
    const std::uint64_t solves = loop_.controller().estimator().counters().solves;
    if (!metrics_.weighingStarted) {
        metrics_.weighingStarted = true;
        solvesBeforeWeighing_ = solves;
        lastWeighingSolves_ = solves - loop_.controller().estimator().counters().refused;
    }
    metrics_.weighingSolves = solves - solvesBeforeWeighing_;
    if ((sample.flags & telemetry::kFlagLearning) != 0) {
        ++metrics_.weighingLearningTicks;
    }
    const bool banded = sample.estimatedCount > 0 && sample.sigma[0] > 0.0;
    const bool window =
        loop_.controller().estimator().kind() == control::EstimatorKind::WindowLeastSquares;
    // A refused solve keeps the previous estimate: not a window of its own.
    const std::uint64_t accepted = solves - loop_.controller().estimator().counters().refused;
    const bool newWindow = accepted != lastWeighingSolves_;
    lastWeighingSolves_ = accepted;
    if (metrics_.weighingLearningTicks >= kWeighingWarmUpTicks && banded &&
        (!window || newWindow)) {
        metrics_.weighed = sample;
        metrics_.haveWeighed = true;
        if (window) {
            // Every window of the phase, weighted by its band; the band of the result holds both
            // the windows' own and how far they disagree (SessionMetrics says why).
            const double x = sample.thetaHat[0];
            const double w = 1.0 / (sample.sigma[0] * sample.sigma[0]);
            windowSums_[0] += w;
            windowSums_[1] += w * x;
            windowSums_[2] += w * x * x;
            ++windowCount_;
            const double mean = windowSums_[1] / windowSums_[0];
            const double spread = std::max(0.0, windowSums_[2] / windowSums_[0] - mean * mean);
            const double within = static_cast<double>(windowCount_) / windowSums_[0];
            metrics_.weighed.thetaHat[0] = mean;
            metrics_.weighed.sigma[0] = std::sqrt(within + spread);
            metrics_.weighingWindows = windowCount_;
        }
        const double mass = legMassScale_.kilograms(metrics_.weighed.thetaHat[0]);
        const double sigma = legMassScale_.kilogramsSigma(metrics_.weighed.sigma[0]);
        legMassKg_.store(mass, std::memory_order_relaxed);
        legMassSigmaKg_.store(sigma, std::memory_order_relaxed);
        legWeighed_.store(
            clinical::LegMassMeasurementRule{}.measured(mass, sigma), std::memory_order_release);
    }
}

void SessionTickHandler::accumulate(const hardware::TickOutput& output, double t) noexcept
{
    // The worker fills the sample's tau after the handler: the commanded forces are output.tau.
    const telemetry::Sample& sample = output.sample;
    const int stageIndex = std::clamp(static_cast<int>(sample.stage), 0, kMaxStages - 1);
    StageMetrics& stage = metrics_.stages[static_cast<std::size_t>(stageIndex)];
    if (!stage.seen) {
        stage.seen = true;
        stage.tStart = t;
    }
    stage.tEnd = t;
    for (std::size_t j = 0; j < 4; ++j) {
        const double eMm = sample.e[j] * kMillimetresPerMetre;
        stage.errorMm[j].add(eMm);
        metrics_.errorMm[j].add(eMm);
        const double tau = output.tau[static_cast<Eigen::Index>(j)];
        metrics_.controlN[j].add(tau);
        metrics_.peakForceN[j] = std::max(metrics_.peakForceN[j], std::abs(tau));
    }
}

SessionProgress SessionTickHandler::progress() const noexcept
{
    SessionProgress p;
    p.tick = tick_.load(std::memory_order_acquire);
    p.t = t_.load(std::memory_order_relaxed);
    p.pathTime = pathTime_.load(std::memory_order_relaxed);
    p.state = static_cast<safety::SafetyState>(state_.load(std::memory_order_relaxed));
    p.stage = stage_.load(std::memory_order_relaxed);
    p.repetition = repetition_.load(std::memory_order_relaxed);
    p.completedRepetitions = completed_.load(std::memory_order_relaxed);
    p.holdingForRecording = holding_.load(std::memory_order_relaxed);
    p.jitterMaxMs = jitterMaxMs_.load(std::memory_order_relaxed);
    p.missedDeadlines = missed_.load(std::memory_order_relaxed);
    p.emergency = emergency_.load(std::memory_order_acquire);
    p.emergencyTick = emergencyTick_.load(std::memory_order_relaxed);
    p.weighing = weighing_.load(std::memory_order_relaxed);
    p.brakes = brakes_.load(std::memory_order_relaxed);
    p.legWeighed = legWeighed_.load(std::memory_order_acquire);
    p.legMassKg = legMassKg_.load(std::memory_order_relaxed);
    p.legMassSigmaKg = legMassSigmaKg_.load(std::memory_order_relaxed);
    return p;
}

} // namespace genu::session
