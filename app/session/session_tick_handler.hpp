#pragma once

// The worker's tick handler for a therapy session: the ControlLoop (used as it is), with what a
// session adds around it on the real-time thread:
//   - the recording hold (architecture.md "Safety semantics"): while the recording ring is nearly
//     full (TickInput::holdRequested) or the recorder reports the database unwritable, a Pause is
//     handed to the loop once and Start/Resume are held back, so that the exercise comes to a
//     controlled hold and stays there until recording works again;
//   - progress for the status line (stage, repetition, path time, supervisor state, loop health)
//     in atomics, so any thread can read it without stopping the worker;
//   - the session's metrics as `experiment` computes them (algorithms.md "Metrics"): MAE per stage
//     and actuator while the path runs, RV of the control action, the last estimate;
//   - the motion achieved (core/clinical/motion_metrics.hpp) over every tick's sample, the same
//     samples the recorder stores, so the summary's range of motion and Lachman displacement equal
//     what the patient history would measure from the recording.

#include "core/clinical/effort_metrics.hpp"
#include "core/clinical/isokinetic_metrics.hpp"
#include "core/clinical/leg_mass_scale.hpp"
#include "core/clinical/motion_metrics.hpp"
#include "core/metrics/tracking_metrics.hpp"
#include "core/safety/safety_supervisor.hpp"
#include "core/telemetry/sample.hpp"
#include "core/trajectory/motion_profile.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/worker.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

namespace genu::hardware {
class SimRobot;
}

namespace genu::session {

inline constexpr int kMaxStages = 8;
// Ticks of the weighing phase that must have taught before its estimate counts (3 s at 100 Hz).
inline constexpr std::uint64_t kWeighingWarmUpTicks = 300;

struct StageMetrics {
    bool seen = false;
    double tStart = 0.0;
    double tEnd = 0.0;
    std::array<metrics::SignalStatistics, 4> errorMm;
};

// Written by the worker thread; read after it stopped.
struct SessionMetrics {
    std::array<StageMetrics, kMaxStages> stages;
    std::array<metrics::SignalStatistics, 4> errorMm;
    std::array<metrics::VariationStatistics, 4> controlN;
    std::array<double, 4> peakForceN{}; // largest |tau_j| commanded (N)
    clinical::MotionMetrics motion;     // every tick, whatever the supervisor's state
    // The patient's effort along the path, in the exercise (after the weighing phase) while
    // running.
    clinical::EffortMetrics effort;
    // An isokinetic exercise's load range (its set speed 0 otherwise: nothing counted).
    clinical::IsokineticMetrics isokinetic;
    telemetry::Sample last; // the last tick's sample (estimate, sigma)
    bool haveLast = false;
    // The leg as weighed (docs/leg-mass.md), once at least kWeighingWarmUpTicks of the weighing
    // phase have taught. WLS: the mean of every window's solution of the phase weighted by
    // 1/sigma^2, its variance the windows' mean sigma^2 plus their weighted spread. Each window is
    // a fit of its own to part of a stroke: with a friction model 20-30 % off, a window that holds
    // more of one direction of motion than the other folds the residual into the mass, up to 1 kg
    // either way with a band of 0.3 kg; the narrowest window's band, used before, said nothing of
    // that. RLS: the last estimate of the phase (each estimate holds all the data before it).
    telemetry::Sample weighed;
    bool haveWeighed = false;
    bool weighingStarted = false;
    std::uint64_t weighingSolves = 0; // the estimator's solves within the weighing phase (WLS)
    std::uint64_t weighingLearningTicks =
        0;                   // ticks of the weighing phase that taught the estimator
    int weighingWindows = 0; // WLS: the windows the weighed leg combines
};

// Any thread, from atomics.
struct SessionProgress {
    std::uint64_t tick = 0;
    double t = 0.0;        // s since the worker began
    double pathTime = 0.0; // s along the planned path
    safety::SafetyState state = safety::SafetyState::Idle;
    int stage = 0;
    int repetition = 0;           // of the current stage, from 0
    int completedRepetitions = 0; // of the exercise stage (1)
    bool holdingForRecording = false;
    double jitterMaxMs = 0.0; // largest |dt - period| of the last second
    std::uint64_t missedDeadlines = 0;
    bool emergency = false;          // an emergency stop was entered
    std::uint64_t emergencyTick = 0; // the first tick of it
    bool weighing = false;           // the path is in its weighing phase
    bool brakes = false;             // the brakes hold the platform (a hold's standstill)
    bool legWeighed =
        false; // the weighing phase has measured the leg (clinical/leg_mass_measurement.hpp)
    double legMassKg = 0.0; // that measurement, while legWeighed
    double legMassSigmaKg = 0.0;
};

class SessionTickHandler final : public hardware::TickHandler {
public:
    // loop and trajectory outlive the handler. The leg is weighed in the ticks the loop flags
    // kFlagWeighing; legMassScale turns theta[0] into kilograms.
    SessionTickHandler(hardware::ControlLoop& loop, const trajectory::Trajectory& trajectory,
        double periodSeconds, clinical::LegMassScale legMassScale = {});

    // Thread: real-time (no alloc, no lock, no throw).
    void onTick(const hardware::TickInput& input, hardware::TickOutput& output) noexcept override;

    // Before the worker starts: a controlled stop once the session has run this long (s), from the
    // worker's own tick (no second producer on the command ring).
    void stopAt(double sessionSeconds) noexcept { stopAt_ = sessionSeconds; }

    // Before the worker starts: the twin whose patient is told every tick whether the exercise
    // runs (hardware/paced_patient.hpp), as the therapist and the alarm banner tell a patient;
    // none on the robot.
    void tellPatientOf(hardware::SimRobot* twin) noexcept { twin_ = twin; }

    // Any thread: the recorder cannot write (true) or writes again (false).
    void setRecorderAlarm(bool raised) noexcept
    {
        recorderAlarm_.store(raised, std::memory_order_release);
    }

    SessionProgress progress() const noexcept;
    // After the worker stopped.
    const SessionMetrics& metrics() const noexcept { return metrics_; }
    int exerciseRepetitions() const noexcept { return static_cast<int>(repetitionEnds_.size()); }
    int stageCount() const noexcept { return stageCount_; }

private:
    void accumulate(const hardware::TickOutput& output, double t) noexcept;
    // Thread: real-time (no alloc, no lock, no throw).
    void weigh(const telemetry::Sample& sample) noexcept;

    hardware::ControlLoop& loop_;
    const trajectory::Trajectory& trajectory_;
    double period_;
    clinical::LegMassScale legMassScale_;
    std::vector<double> repetitionEnds_; // path time at which each exercise repetition ends
    int stageCount_ = 0;
    // The commands of the tick and the handler's own: a recording hold's pause, a duration stop.
    std::array<hardware::Command, hardware::kMaxCommandsPerTick + 2> commands_{};
    bool pauseSent_ = false;
    double stopAt_ = -1.0; // s; negative: no duration limit
    bool stopSent_ = false;
    std::atomic<bool> recorderAlarm_{false};
    hardware::SimRobot* twin_ = nullptr;
    SessionMetrics metrics_;
    std::uint64_t solvesBeforeWeighing_ = 0;
    std::uint64_t lastWeighingSolves_ = 0; // solves not refused, at the last tick
    std::array<double, 3>
        windowSums_{}; // WLS weighing: sum w, sum w x, sum w x^2 (w = 1 / sigma^2)
    int windowCount_ = 0;
    double jitterWindowMax_ = 0.0;
    double jitterWindowStart_ = 0.0;

    std::atomic<std::uint64_t> tick_{0};
    std::atomic<double> t_{0.0};
    std::atomic<double> pathTime_{0.0};
    std::atomic<std::uint8_t> state_{0};
    std::atomic<int> stage_{0};
    std::atomic<int> repetition_{0};
    std::atomic<int> completed_{0};
    std::atomic<bool> holding_{false};
    std::atomic<double> jitterMaxMs_{0.0};
    std::atomic<std::uint64_t> missed_{0};
    std::atomic<bool> emergency_{false};
    std::atomic<std::uint64_t> emergencyTick_{0};
    std::atomic<bool> weighing_{false};
    std::atomic<bool> brakes_{false};
    std::atomic<bool> legWeighed_{false};
    std::atomic<double> legMassKg_{0.0};
    std::atomic<double> legMassSigmaKg_{0.0};
};

} // namespace genu::session
