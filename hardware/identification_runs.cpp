#include "hardware/identification_runs.hpp"

#include "core/model/forward_kinematics.hpp"
#include "core/model/friction_model.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/telemetry/sample.hpp"
#include "hardware/clock.hpp"
#include "hardware/thread_name.hpp"
#include "hardware/worker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace genu::hardware {

namespace {

constexpr double kTransferAngularSpeed = 0.2; // rad/s, peak rate of theta and psi between holds

void checkPeriod(double period)
{
    if (!(period > 0.0) || !std::isfinite(period)) {
        throw std::invalid_argument("identification run: the control period must be > 0 s");
    }
}

// Appends one tick of the reference.
void push(ReferencePath& path, const model::ActuatorVector& q, const model::ActuatorVector& qDot,
    const model::ActuatorVector& qDDot, const model::Pose& pose, std::uint32_t flags, int segment)
{
    path.q.push_back(q);
    path.qDot.push_back(qDot);
    path.qDDot.push_back(qDDot);
    path.pose.push_back(pose);
    path.flags.push_back(flags);
    path.segment.push_back(segment);
}

void hold(ReferencePath& path, const model::Geometry& g, const model::Pose& pose, double seconds)
{
    const auto ticks = static_cast<int>(std::lround(seconds / path.period));
    const model::ActuatorVector q = model::actuatorLengths(g, pose);
    for (int k = 0; k < ticks; ++k) {
        push(path, q, model::ActuatorVector::Zero(), model::ActuatorVector::Zero(), pose,
            telemetry::kFlagHold, -1);
    }
}

// Builds actuator-space motion with the pose of every tick by forward kinematics, checking strokes.
class ActuatorPathBuilder {
public:
    ActuatorPathBuilder(const model::RobotDescription& d, const model::Pose& centre, double period)
        : description_(d), pose_(centre), q_(model::actuatorLengths(d.geometry, centre))
    {
        path_.period = period;
    }

    const model::ActuatorVector& q() const { return q_; }

    void holdHere(double seconds)
    {
        const auto ticks = static_cast<int>(std::lround(seconds / path_.period));
        for (int k = 0; k < ticks; ++k) {
            push(path_, q_, model::ActuatorVector::Zero(), model::ActuatorVector::Zero(), pose_,
                telemetry::kFlagHold, -1);
        }
    }

    // Actuator i from its length now to target with a raised cosine at peak speed v (no segment).
    void moveTo(int i, double target, double v)
    {
        const double from = q_[i];
        const double distance = std::abs(target - from);
        if (distance == 0.0) {
            return;
        }
        const double duration = 0.5 * std::numbers::pi * distance / v;
        const auto ticks = static_cast<int>(std::ceil(duration / path_.period));
        for (int k = 1; k <= ticks; ++k) {
            const double t = std::min(k * path_.period, duration);
            const double s = 0.5 * (1.0 - std::cos(std::numbers::pi * t / duration));
            const double w = std::numbers::pi / duration;
            const double sDot = 0.5 * w * std::sin(w * t);
            const double sDDot = 0.5 * w * w * std::cos(w * t);
            step(
                i, from + s * (target - from), sDot * (target - from), sDDot * (target - from), -1);
        }
    }

    // Actuator i from its length now to target: accelerate at a to speed v, cruise, decelerate; the
    // cruise after settleSeconds is segment `segment`.
    void run(int i, double target, double v, double a, double settleSeconds, int segment)
    {
        const double from = q_[i];
        const double distance = std::abs(target - from);
        const double sign = target > from ? 1.0 : -1.0;
        const double rampTime = v / a;
        const double rampDistance = 0.5 * v * rampTime;
        if (2.0 * rampDistance >= distance) {
            throw std::invalid_argument("friction protocol: the stroke of " +
                std::to_string(distance) + " m is too short to reach " + std::to_string(v) +
                " m/s at the acceleration given");
        }
        const double cruiseTime = (distance - 2.0 * rampDistance) / v;
        const double duration = 2.0 * rampTime + cruiseTime;
        const auto ticks = static_cast<int>(std::ceil(duration / path_.period));
        for (int k = 1; k <= ticks; ++k) {
            const double t = std::min(k * path_.period, duration);
            double s = 0.0, sDot = 0.0, sDDot = 0.0;
            if (t < rampTime) {
                s = 0.5 * a * t * t;
                sDot = a * t;
                sDDot = a;
            } else if (t < rampTime + cruiseTime) {
                s = rampDistance + v * (t - rampTime);
                sDot = v;
            } else {
                const double r = duration - t;
                s = distance - 0.5 * a * r * r;
                sDot = a * r;
                sDDot = -a;
            }
            const bool counted = t >= rampTime + settleSeconds && t <= rampTime + cruiseTime;
            step(i, from + sign * s, sign * sDot, sign * sDDot, counted ? segment : -1);
        }
    }

    ReferencePath take() { return std::move(path_); }

private:
    void step(int i, double qi, double qiDot, double qiDDot, int segment)
    {
        const model::Interval& stroke = description_.limits.strokes[static_cast<std::size_t>(i)];
        if (qi < stroke.min || qi > stroke.max) {
            throw std::invalid_argument(
                "friction protocol: actuator " + std::to_string(i + 1) + " would leave its stroke");
        }
        q_[i] = qi;
        const model::ForwardKinematicsResult fk =
            model::forwardKinematics(description_.geometry, q_, pose_);
        if (!fk.converged) {
            throw std::invalid_argument(
                std::string(
                    "friction protocol: forward kinematics fail along the run of actuator ") +
                std::to_string(i + 1) + " (" + model::statusText(fk.status) + ")");
        }
        pose_ = fk.pose;
        model::ActuatorVector qDot = model::ActuatorVector::Zero();
        model::ActuatorVector qDDot = model::ActuatorVector::Zero();
        qDot[i] = qiDot;
        qDDot[i] = qiDDot;
        push(path_, q_, qDot, qDDot, pose_, 0, segment);
    }

    const model::RobotDescription& description_;
    model::Pose pose_;
    model::ActuatorVector q_;
    ReferencePath path_;
};

// The tracker: PD around the believed gravity and friction at the reference.
class ReferenceTracker final : public TickHandler {
public:
    ReferenceTracker(const model::RobotDescription& believed, const ReferencePath& path,
        const TrackingGains& gains)
        : geometry_(believed.geometry), phi_(model::gravityParameters(believed.bodies)),
          friction_(believed.friction), path_(path), gains_(gains)
    {
        for (int i = 0; i < model::kActuatorCount; ++i) {
            const model::Drive& d = believed.drives[static_cast<std::size_t>(i)];
            forceMax_[i] = d.saturationForce();
            reflected_[i] = d.reflectedInertia;
        }
    }

    // Thread: real-time (no alloc, no lock, no throw).
    void onTick(const TickInput& input, TickOutput& output) noexcept override
    {
        const std::size_t k =
            std::min<std::size_t>(static_cast<std::size_t>(input.tick), path_.q.size() - 1);
        const model::ActuatorVector& q = input.reading.q;
        const double dt = input.dt > 0.0 ? input.dt : path_.period;
        // Backward difference through a first-order filter (time constant ~2.3 periods): one
        // encoder count per tick is 2 mm/s on the external limbs, which Kd would turn into force
        // noise.
        if (!first_) {
            qDot_ += kVelocityFilter * ((q - qPrevious_) / dt - qDot_);
        }
        const model::ActuatorVector& qDot = qDot_;
        first_ = false;
        qPrevious_ = q;
        const model::ActuatorVector& qRef = path_.q[k];
        const model::ActuatorVector& qRefDot = path_.qDot[k];
        output.tau = model::gravityForces(geometry_, phi_, path_.pose[k]) +
            model::frictionForce(friction_, qRefDot, model::FrictionLaw::Smooth) +
            reflected_.cwiseProduct(path_.qDDot[k]) + gains_.kp.cwiseProduct(qRef - q) +
            gains_.kd.cwiseProduct(qRefDot - qDot);
        telemetry::Sample& s = output.sample;
        lost_ = lost_ || (q - qRef).cwiseAbs().maxCoeff() > gains_.trackingErrorMax;
        s.flags = path_.flags[k] | (lost_ ? std::uint32_t{telemetry::kFlagFault} : 0u);
        s.stage = path_.segment[k];
        for (int i = 0; i < model::kActuatorCount; ++i) {
            const auto j = static_cast<std::size_t>(i);
            s.qRef[j] = qRef[i];
            s.qDot[j] = qDot[i];
            s.e[j] = q[i] - qRef[i];
            s.pose[j] = path_.pose[k][i];
            if (std::abs(output.tau[i]) > forceMax_[i]) {
                s.flags |= telemetry::kFlagSaturated;
            }
        }
    }

private:
    model::Geometry geometry_;
    model::GravityParameters phi_;
    std::array<model::Friction, model::kActuatorCount> friction_;
    const ReferencePath& path_;
    TrackingGains gains_;
    model::ActuatorVector forceMax_ = model::ActuatorVector::Zero();
    model::ActuatorVector reflected_ = model::ActuatorVector::Zero();
    static constexpr double kVelocityFilter = 0.35;
    model::ActuatorVector qPrevious_ = model::ActuatorVector::Zero();
    model::ActuatorVector qDot_ = model::ActuatorVector::Zero();
    bool first_ = true;
    bool lost_ = false;
};

} // namespace

ReferencePath poseReference(const model::Geometry& geometry, const std::vector<model::Pose>& poses,
    double period, double settleSeconds)
{
    checkPeriod(period);
    if (poses.empty()) {
        throw std::invalid_argument("identification run: the trajectory has no poses");
    }
    ReferencePath path;
    path.period = period;
    hold(path, geometry, poses.front(), settleSeconds);
    std::vector<model::ActuatorVector> q;
    q.reserve(poses.size());
    for (const model::Pose& x : poses) {
        q.push_back(model::actuatorLengths(geometry, x));
    }
    for (std::size_t k = 0; k < poses.size(); ++k) {
        model::ActuatorVector qDot = model::ActuatorVector::Zero();
        model::ActuatorVector qDDot = model::ActuatorVector::Zero();
        if (k > 0 && k + 1 < poses.size()) {
            qDot = (q[k + 1] - q[k - 1]) / (2.0 * period);
            qDDot = (q[k + 1] - 2.0 * q[k] + q[k - 1]) / (period * period);
        }
        push(path, q[k], qDot, qDDot, poses[k], 0, -1);
    }
    hold(path, geometry, poses.back(), settleSeconds);
    return path;
}

ReferencePath holdReference(const model::Geometry& geometry, const std::vector<model::Pose>& poses,
    double period, double transferSpeed, double holdSeconds)
{
    checkPeriod(period);
    if (poses.empty() || !(transferSpeed > 0.0) || !(holdSeconds > 0.0)) {
        throw std::invalid_argument(
            "identification run: holds need poses, a positive transfer speed and hold time");
    }
    ReferencePath path;
    path.period = period;
    hold(path, geometry, poses.front(), holdSeconds);
    for (std::size_t p = 1; p < poses.size(); ++p) {
        const model::Pose from = poses[p - 1];
        const model::Pose d = poses[p] - from;
        const double peak = std::max({std::hypot(d[0], d[1]) / transferSpeed,
            std::abs(d[2]) / kTransferAngularSpeed, std::abs(d[3]) / kTransferAngularSpeed});
        const double duration = std::max(0.5 * std::numbers::pi * peak, period);
        const auto ticks = static_cast<int>(std::ceil(duration / period));
        model::ActuatorVector previous = model::actuatorLengths(geometry, from);
        model::ActuatorVector previousRate = model::ActuatorVector::Zero();
        for (int k = 1; k <= ticks; ++k) {
            const double t = std::min(k * period, duration);
            const model::Pose x =
                from + 0.5 * (1.0 - std::cos(std::numbers::pi * t / duration)) * d;
            const model::ActuatorVector q = model::actuatorLengths(geometry, x);
            const model::ActuatorVector rate = (q - previous) / period;
            push(path, q, rate, (rate - previousRate) / period, x, 0, -1);
            previous = q;
            previousRate = rate;
        }
        hold(path, geometry, poses[p], holdSeconds);
    }
    return path;
}

FrictionProtocol frictionProtocol(const model::RobotDescription& description,
    const FrictionProtocolOptions& options, double period)
{
    checkPeriod(period);
    if (options.speeds.size() < 2 || !(options.amplitude > 0.0) || !(options.acceleration > 0.0) ||
        !(options.holdSeconds >= 0.0) || !(options.settleSeconds >= 0.0)) {
        throw std::invalid_argument(
            "friction protocol: needs two speeds or more, a positive amplitude and acceleration");
    }
    for (const double v : options.speeds) {
        if (!(v > 0.0)) {
            throw std::invalid_argument("friction protocol: speeds must be positive");
        }
    }
    constexpr double kPositioningSpeed = 0.01; // m/s, between the runs
    ActuatorPathBuilder builder(description, options.centre, period);
    FrictionProtocol protocol;
    builder.holdHere(options.holdSeconds);
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const double q0 = builder.q()[i];
        builder.moveTo(i, q0 - options.amplitude, kPositioningSpeed);
        builder.holdHere(options.holdSeconds);
        for (const double v : options.speeds) {
            for (const double direction : {1.0, -1.0}) {
                protocol.segments.push_back({i, direction * v});
                builder.run(i, q0 + direction * options.amplitude, v, options.acceleration,
                    options.settleSeconds, static_cast<int>(protocol.segments.size()) - 1);
                builder.holdHere(options.holdSeconds);
            }
        }
        builder.moveTo(i, q0, kPositioningSpeed);
        builder.holdHere(options.holdSeconds);
    }
    protocol.path = builder.take();
    return protocol;
}

TrackingGains identificationGains(const model::RobotDescription& believed)
{
    double movingMass = 0.0;
    for (const model::Body b : {model::Body::Rod1, model::Body::Rod2, model::Body::Rod3,
             model::Body::CentralRod, model::Body::Platform}) {
        movingMass += believed.bodies[static_cast<std::size_t>(b)].mass;
    }
    TrackingGains gains;
    gains.kp = believed.labGains.kp;
    gains.kd = believed.labGains.kd;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const double inertia =
            believed.drives[static_cast<std::size_t>(i)].reflectedInertia + movingMass;
        gains.kd[i] = std::max(gains.kd[i], 2.0 * std::sqrt(gains.kp[i] * inertia));
    }
    return gains;
}

identification::RecordedRun runOnTwin(const SimRobotSettings& settings,
    const model::RobotDescription& believed, const ReferencePath& path, const TrackingGains& gains)
{
    if (path.q.empty() || path.qDot.size() != path.q.size() || path.qDDot.size() != path.q.size() ||
        path.pose.size() != path.q.size() || path.flags.size() != path.q.size() ||
        path.segment.size() != path.q.size()) {
        throw std::invalid_argument("identification run: inconsistent reference");
    }
    SimRobotSettings twin = settings;
    twin.initialPose = path.pose.front();
    SimRobot robot(std::move(twin));
    robot.configure(path.period);
    robot.activate();
    ReferenceTracker tracker(believed, path, gains);
    VirtualClock clock;
    WorkerSettings ws;
    ws.periodSeconds = path.period;
    ws.guiRingCapacity = 16;
    Worker worker(robot, clock, tracker, ws);

    identification::RecordedRun run;
    run.reserve(path.q.size());
    worker.begin();
    telemetry::Sample sample;
    Event event;
    const ScopedThreadName name(kRealtimeThreadName); // this thread runs the ticks
    for (std::size_t k = 0; k < path.q.size(); ++k) {
        worker.runTicks(1);
        while (worker.guiSamples().pop(sample)) { }
        while (worker.events().pop(event)) { }
        while (worker.recordedSamples().pop(sample)) {
            identification::RecordedSample r;
            r.t = sample.t;
            for (int i = 0; i < model::kActuatorCount; ++i) {
                r.q[i] = sample.q[static_cast<std::size_t>(i)];
                r.tau[i] = sample.tau[static_cast<std::size_t>(i)];
            }
            r.flags = sample.flags;
            r.segment = sample.stage;
            run.push_back(r);
        }
        if (robot.fault() != RobotFault::None) {
            throw RobotIoError("sim: the twin faulted at t = " + std::to_string(robot.time()) +
                " s of the identification run");
        }
    }
    return run;
}

} // namespace genu::hardware
