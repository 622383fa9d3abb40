#pragma once

// A live session's objects for the session tests, wired as app/session/session_runner.cpp start()
// wires them (without the database): the built-in robot with its calibrated twin, a reduced model
// for the leg, the four estimators, the ControlLoop inside a SessionTickHandler, the digital twin
// and the Worker on the real clock, plus tick handlers around the session's that measure what the
// ticks do on the thread that runs them. The twin advances one period per read (not with the
// clock), so a loaded machine that delays a tick delays the plant with it: no command timeout, no
// knock at another point of the path.

#include "app/session/session_tick_handler.hpp"

#include "core/clinical/leg_mass_model.hpp"
#include "core/control/adaptive_estimator.hpp"
#include "core/control/fixed_estimator.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/control/reduced_model.hpp"
#include "core/control/window_least_squares.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/safety/safety_supervisor.hpp"
#include "core/trajectory/protocol_plan.hpp"
#include "hardware/clock.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/paper_experiment.hpp"
#include "hardware/sim_robot.hpp"
#include "hardware/worker.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <sys/syscall.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace genu::test {

constexpr double kPeriod = 0.01; // s: the sessions' default 100 Hz
// Ticks whose allocations are not counted: a thread's first passes through the tick may set up
// what lives for the whole thread; every later one must not allocate.
constexpr std::uint64_t kWarmUpTicks = 3;
constexpr std::chrono::seconds kStateTimeout{60};
constexpr double kLegMassKg = 4.5;
// A knock on the platform at this twin time: on the path, after the transfer from the rest pose.
constexpr double kKnockTime = 1.5;     // s
constexpr double kKnockDuration = 0.3; // s

// The shipped flexion-extension template (resources/protocols/flexion_extension.json: its centre
// pose and speeds) shortened to one small repetition, so that a session runs to Completed in
// seconds.
constexpr const char* kShortFlexionExtension = R"({
  "linear_speed_m_s": 0.02,
  "angular_speed_rad_s": 0.03490658503988659,
  "warm_up_repetitions": 0,
  "repetitions": 1,
  "centre_pose": { "x_m": 0.05, "z_m": 0.72, "theta_rad": 0.20943951023931956, "psi_rad": 0.0 },
  "amplitude": { "x_m": 0.006, "z_m": 0.003 },
  "hold_at_ends_s": 0.5
})";

inline std::uint32_t stateBit(safety::SafetyState s) { return 1u << static_cast<unsigned>(s); }

// The states the session tick handler reported after each tick, as a set (any thread reads it).
class StateRecording final : public hardware::TickHandler {
public:
    explicit StateRecording(session::SessionTickHandler& session) : session_(session) { }
    // Thread: real-time (no alloc, no lock, no throw).
    void onTick(const hardware::TickInput& input, hardware::TickOutput& output) noexcept override
    {
        session_.onTick(input, output);
        visited_.fetch_or(stateBit(session_.progress().state), std::memory_order_relaxed);
    }
    bool visited(safety::SafetyState s) const noexcept
    {
        return (visited_.load(std::memory_order_relaxed) & stateBit(s)) != 0;
    }

private:
    session::SessionTickHandler& session_;
    std::atomic<std::uint32_t> visited_{0};
};

// A tick that allocates, to show that the measurement sees it.
class AllocatingTickHandler final : public hardware::TickHandler {
public:
    explicit AllocatingTickHandler(hardware::TickHandler& inner) : inner_(inner) { }
    void onTick(const hardware::TickInput& input, hardware::TickOutput& output) noexcept override
    {
        inner_.onTick(input, output);
        try {
            std::vector<double> scratch;
            scratch.push_back(input.t);
            sink_ = scratch.data(); // kept, so the optimizer cannot drop the allocation
        } catch (...) {
        }
    }

private:
    hardware::TickHandler& inner_;
    static inline double* volatile sink_ = nullptr;
};

// The allocations of every tick after kWarmUpTicks, on whichever thread runs the ticks: the
// thread-local count at the start of each tick, minus the one at the start of the previous tick.
class CountingTickHandler final : public hardware::TickHandler {
public:
    explicit CountingTickHandler(hardware::TickHandler& inner) : inner_(inner) { }
    // Thread: real-time (no alloc, no lock, no throw).
    void onTick(const hardware::TickInput& input, hardware::TickOutput& output) noexcept override
    {
        const std::uint64_t now = test::threadAllocations();
        if (ticks_ == 0) {
            threadId_.store(static_cast<pid_t>(syscall(SYS_gettid)), std::memory_order_release);
        } else if (ticks_ > kWarmUpTicks) {
            allocations_.fetch_add(now - previous_, std::memory_order_relaxed);
            measured_.fetch_add(1, std::memory_order_release);
        }
        previous_ = now;
        ++ticks_;
        inner_.onTick(input, output);
    }

    std::uint64_t allocations() const noexcept
    {
        return allocations_.load(std::memory_order_relaxed);
    }
    std::uint64_t measuredTicks() const noexcept
    {
        return measured_.load(std::memory_order_acquire);
    }
    pid_t threadId() const noexcept { return threadId_.load(std::memory_order_acquire); }

private:
    hardware::TickHandler& inner_;
    std::uint64_t ticks_ = 0;
    std::uint64_t previous_ = 0;
    std::atomic<std::uint64_t> allocations_{0};
    std::atomic<std::uint64_t> measured_{0};
    std::atomic<pid_t> threadId_{0};
};

// The kernel's name of one of this process's threads, as `top -H` shows it.
inline std::string threadName(pid_t tid)
{
    std::ifstream comm("/proc/self/task/" + std::to_string(tid) + "/comm");
    std::string name;
    std::getline(comm, name);
    return name;
}

enum class TickExtra { None, Allocate };
// The exercise's mode: tracked in position, or isokinetic at 0 % guidance (path_guidance.hpp).
enum class TickMode { Tracked, Isokinetic };
inline constexpr double kIsokineticSpeed = 0.02; // m/s

// A live session's objects, wired as SessionRunner::start() wires them, without the database.
class LiveSession {
public:
    explicit LiveSession(TickExtra extra, TickMode mode = TickMode::Tracked)
        : robot_(hardware::calibratedTwin(model::defaultRobotDescription())),
          plan_(trajectory::planProtocol(
              "flexion-extension", "passive", "auto", kShortFlexionExtension))
    {
        clinical::LegModel legModel;
        control::LegLoad prior;
        prior.mass = kLegMassKg;
        prior.centreOfMass = legModel.centreOfMass;
        model_ = std::make_unique<control::ReducedModel>(
            control::ReducedModel::forLeg(robot_, control::LegParameterSet::massOnly(), prior));
        const Eigen::VectorXd theta0 = model_->initialEstimate();
        const auto ep = theta0.size();

        control::WindowLeastSquaresOptions w;
        w.theta0 = theta0;
        wls_.configure(w);
        control::RecursiveLeastSquaresOptions r;
        r.theta0 = theta0;
        rls_.configure(r);
        control::AdaptiveEstimatorOptions a;
        a.theta0 = theta0;
        a.gamma0 = Eigen::MatrixXd::Identity(ep, ep);
        a.lambda1 = 10.0;
        adaptive_.configure(a);
        fixed_.configure({theta0});

        hardware::SimRobotSettings twin;
        twin.truth = robot_;
        twin.integrator = hardware::SimIntegrator::Heun;
        twin.initialPose = plan_.trajectory.startPose();
        twin.legPresent = true;
        twin.leg = clinical::legBody(legModel, kLegMassKg);
        hardware::SimFault knock; // a hand on the platform, gone after a moment
        knock.kind = hardware::SimFaultKind::ExternalForce;
        knock.time = kKnockTime;
        knock.duration = kKnockDuration;
        knock.wrench.force = Eigen::Vector3d(-80.0, 0.0, 0.0);
        knock.reported = false;
        twin.faults.push_back(knock);
        twin_ = std::make_unique<hardware::SimRobot>(twin);
        twin_->configure(kPeriod);
        twin_->activate();

        // The exercise's own limits, but a stall policy that rides through what a loaded test
        // machine does to a thread of normal priority: the knock is the only fault wanted here.
        safety::SupervisorSettings supervisor = safety::defaultSupervisorSettings(robot_);
        supervisor.watchdogSeconds = 20.0;
        supervisor.minimumTolerableInterruption = 5.0;
        supervisor.unguidedDriftMax = 0.05;
        supervisor.pauseDuration = 0.3;
        supervisor.stopDuration = 0.3;
        supervisor.resumeDuration = 0.3;
        // Quicker re-planned moves than a patient's, so that the test takes seconds.
        supervisor.transferSpeed = trajectory::SpeedLimits{0.05, 6.0 * trajectory::kDegree};
        supervisor.transferMinimumDuration = 0.3;
        if (mode == TickMode::Isokinetic) {
            supervisor.guidance.enabled = true;
            supervisor.guidance.guidance = 0.0;
            supervisor.guidance.isokineticSpeed = kIsokineticSpeed;
        }
        loop_ = std::make_unique<hardware::ControlLoop>(robot_, *model_,
            control::controlSettingsFromDescription(robot_, robot_.paperGains),
            std::vector<control::Estimator*>{&wls_, &rls_, &adaptive_, &fixed_}, supervisor,
            plan_.trajectory, kPeriod);
        session_ = std::make_unique<session::SessionTickHandler>(*loop_, plan_.trajectory, kPeriod);
        states_ = std::make_unique<StateRecording>(*session_);
        hardware::TickHandler* measuredHandler = states_.get();
        if (extra == TickExtra::Allocate) {
            allocating_ = std::make_unique<AllocatingTickHandler>(*states_);
            measuredHandler = allocating_.get();
        }
        counting_ = std::make_unique<CountingTickHandler>(*measuredHandler);
        hardware::WorkerSettings ws;
        ws.periodSeconds = kPeriod;
        ws.guiRingCapacity = 4096;
        worker_ = std::make_unique<hardware::Worker>(*twin_, clock_, *counting_, ws);
    }

    ~LiveSession() { worker_->stop(); }

    void start()
    {
        send(hardware::CommandType::Start);
        worker_->start(hardware::RealtimeOptions{
            .scheduling = hardware::Scheduling::Normal, .memory = hardware::MemoryLocking::Leave});
    }

    // The GUI's side of the command ring (this thread is its only producer).
    std::uint32_t send(
        hardware::CommandType type, const std::function<void(hardware::Command&)>& fill = {})
    {
        hardware::Command c;
        c.type = type;
        c.sequence = ++sequence_;
        if (fill) {
            fill(c);
        }
        EXPECT_TRUE(worker_->commands().push(c));
        return c.sequence;
    }

    // Drains the rings as the GUI and the recorder would, until `done` or the timeout.
    bool waitUntil(const std::function<bool()>& done)
    {
        const auto deadline = std::chrono::steady_clock::now() + kStateTimeout;
        while (!done()) {
            if (std::chrono::steady_clock::now() > deadline) {
                return false;
            }
            drain();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        drain();
        return true;
    }
    bool waitFor(safety::SafetyState s)
    {
        return waitUntil([&] { return session_->progress().state == s; });
    }
    bool waitForEvent(hardware::EventCode code)
    {
        return waitUntil([&] { return raised(code); });
    }

    void drain()
    {
        telemetry::Sample s;
        while (worker_->guiSamples().pop(s)) {
            last_ = s;
        }
        while (worker_->recordedSamples().pop(s)) {
            ++recorded_;
        }
        hardware::Event e;
        while (worker_->events().pop(e)) {
            events_.push_back(e);
        }
    }

    void stop()
    {
        worker_->stop();
        drain();
    }

    std::size_t count(hardware::EventCode code) const
    {
        return static_cast<std::size_t>(std::count_if(events_.begin(), events_.end(),
            [&](const hardware::Event& e) { return e.code == code; }));
    }
    bool raised(hardware::EventCode code) const { return count(code) > 0; }
    bool received(std::uint32_t sequence) const
    {
        return std::any_of(events_.begin(), events_.end(), [&](const hardware::Event& e) {
            return e.code == hardware::EventCode::CommandReceived && e.sequence == sequence;
        });
    }

    // The state and the events so far, for a failure message.
    std::string history() const
    {
        std::string text = std::string("state ") + safety::safetyStateName(state()) + "; events:";
        for (const hardware::Event& e : events_) {
            text += std::string(" ") + hardware::eventCodeName(e.code) + "(" +
                std::to_string(e.value) + ")@" + std::to_string(e.tick);
        }
        return text;
    }

    safety::SafetyState state() const { return session_->progress().state; }
    // The last sample drained shows the platform settled: every actuator slower than 5 mm/s (a few
    // encoder counts per period, far below the 0.1 m/s speed limit).
    bool atRest() const
    {
        return std::all_of(
            last_.qDot.begin(), last_.qDot.end(), [](double v) { return std::abs(v) < 5e-3; });
    }
    // Twin time (one period per tick) since the knock ended (s).
    double twinTimeAfterKnock() const
    {
        return static_cast<double>(session_->progress().tick) * kPeriod - kKnockTime -
            kKnockDuration;
    }
    const CountingTickHandler& counting() const { return *counting_; }
    const StateRecording& states() const { return *states_; }
    const hardware::ControlLoop& loop() const { return *loop_; }
    // Before start(): the session's own handler (e.g. its duration stop).
    session::SessionTickHandler& handler() { return *session_; }
    const hardware::Worker& worker() const { return *worker_; }
    const model::RobotDescription& robot() const { return robot_; }
    std::uint64_t recorded() const { return recorded_; }
    std::uint32_t lastSequence() const { return sequence_; }

private:
    model::RobotDescription robot_;
    trajectory::ProtocolPlan plan_;
    std::unique_ptr<control::ReducedModel> model_;
    control::WindowLeastSquares wls_;
    control::RecursiveLeastSquares rls_;
    control::AdaptiveEstimator adaptive_;
    control::FixedEstimator fixed_;
    std::unique_ptr<hardware::SimRobot> twin_;
    std::unique_ptr<hardware::ControlLoop> loop_;
    std::unique_ptr<session::SessionTickHandler> session_;
    std::unique_ptr<StateRecording> states_;
    std::unique_ptr<AllocatingTickHandler> allocating_;
    std::unique_ptr<CountingTickHandler> counting_;
    hardware::RealClock clock_;
    std::unique_ptr<hardware::Worker> worker_; // last: stopped and destroyed before what it ticks
    std::uint32_t sequence_ = 0;
    std::vector<hardware::Event> events_;
    telemetry::Sample last_;
    std::uint64_t recorded_ = 0;
};

} // namespace genu::test
