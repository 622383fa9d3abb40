#pragma once

// The controller as the worker's tick handler (architecture.md, "the path of one sample"), the same
// code on the real and the virtual clock: measured q -> q_dot (backward difference of the backend's
// stamped positions; see velocity()) -> forward kinematics (warm start from the previous pose) ->
// the supervisor's reference -> K_G(q) -> K_E, G_NE -> control law (eq. 22) -> safety supervisor
// (clamp, or its own hold after a fault) -> the estimator update from the force that reached the
// drives, only in a tick the supervisor let run normally -> the patient's effort from that force
// (core/control/patient_effort.hpp) -> tau for RobotIo::write; it fills the
// Sample's fields and turns the supervisor's events into worker events. A fault makes the
// compensation fall back to the estimate trusted before it (Controller::holdTrustedEstimate);
// nothing resets the estimate except the therapist's ResetEstimate, accepted only while holding.

#include "core/control/controller.hpp"
#include "core/control/estimator.hpp"
#include "core/control/patient_effort.hpp"
#include "core/control/reduced_model.hpp"
#include "core/model/dynamic_model.hpp"
#include "core/model/robot_description.hpp"
#include "core/safety/safety_supervisor.hpp"
#include "core/trajectory/motion_profile.hpp"
#include "hardware/worker.hpp"

#include <span>
#include <vector>

namespace genu::hardware {

class ControlLoop final : public TickHandler {
public:
    // believed: the description the controller works with (geometry for kinematics and K_G).
    // estimators: the configured estimators, the first one in control; SwitchEstimator picks by
    // index. They and the trajectory outlive the loop. periodSeconds: the nominal control period
    // (a tick started more than 1.5 periods after the previous one was interrupted for the time
    // beyond one period: the supervisor's stall policy judges it).
    // Throws std::invalid_argument (controller, supervisor settings, no estimator).
    ControlLoop(const model::RobotDescription& believed, const control::ReducedModel& model,
        const control::ControlSettings& control, std::vector<control::Estimator*> estimators,
        const safety::SupervisorSettings& supervisor, const trajectory::Trajectory& trajectory,
        double periodSeconds);

    // Ticks of the path up to this path time (s) weigh the leg (EstimatorInput::weighing); negative
    // (the default): none.
    // A guided exercise's guidance engages after the weighing.
    void weighLegUntil(double pathTime) noexcept
    {
        weighingEnd_ = pathTime;
        supervisor_.guideFrom(pathTime);
    }
    // An active exercise: the leg is learned only while it is weighed (the patient relaxed) and
    // held while the patient works, so that what the model leaves unexplained is the patient's
    // effort (patient_effort.hpp), not a changing leg mass.
    void learnOnlyWhileWeighing(bool only) noexcept { learnOnlyWhileWeighing_ = only; }
    // The leg the inertial model carries on the platform (the prior, not the estimate: inertia is a
    // small term of tau_E and must not feed back on the estimate).
    void carryLeg(const model::InertialBody& leg) noexcept { dynamics_.setPayload(leg); }

    // Thread: real-time (no alloc, no lock, no throw).
    void onTick(const TickInput& input, TickOutput& output) noexcept override;

    const control::Controller& controller() const noexcept { return controller_; }
    const safety::SafetySupervisor& supervisor() const noexcept { return supervisor_; }
    const control::ControlOutput& lastControl() const noexcept { return lastControl_; }
    const safety::SupervisorOutput& lastSupervision() const noexcept { return *lastSupervision_; }
    const model::Pose& pose() const noexcept { return pose_; }
    // The patient's effort of the last tick, from the force the drives received.
    const control::PatientEffort& effort() const noexcept { return effort_; }
    bool poseValid() const noexcept { return poseValid_; }
    // q - q_ref of the last tick against what was tracked (m).
    const model::ActuatorVector& trackingError() const noexcept { return error_; }
    // The platform's measured velocity of the last tick, J^-1 q_dot at its pose (zero while the
    // pose is not valid). Thread: real-time.
    model::Pose measuredPoseRate() const noexcept;

    // A sample closer than this fraction of the period to the previous one gives no velocity of its
    // own: the previous estimate is kept and the next difference spans both intervals. After a
    // stall the worker runs the next tick at once, and one encoder count over a few microseconds
    // would read as metres per second.
    static constexpr double kMinimumVelocityInterval = 0.5;

private:
    // Thread: real-time (no alloc, no lock, no throw).
    void velocity(const RobotReading& reading, double dt) noexcept;

    model::Geometry geometry_;
    model::DynamicModel dynamics_; // the believed robot: the inertial force of tau_E
    control::ReducedModel model_;
    std::vector<control::Estimator*> estimators_;
    control::Controller controller_;
    safety::SafetySupervisor supervisor_;
    double period_;
    double weighingEnd_ = -1.0;
    bool learnOnlyWhileWeighing_ = false;

    model::Pose pose_;
    bool poseValid_ = true;
    bool first_ = true;
    model::ActuatorVector qPrevious_ =
        model::ActuatorVector::Zero(); // the sample q_dot differs from (m)
    double timePrevious_ = 0.0; // its time (s): the backend's stamp, or the sum of tick intervals
    double tickTime_ =
        0.0; // sum of the worker's measured tick intervals (s), for unstamped backends
    model::ActuatorVector qDot_ = model::ActuatorVector::Zero();            // m/s
    model::ActuatorVector error_ = model::ActuatorVector::Zero();           // m
    model::ActuatorVector qRefDotPrevious_ = model::ActuatorVector::Zero(); // m/s
    bool haveReference_ = false;
    control::ControlInput controlInput_;
    control::ControlOutput lastControl_;
    const safety::SupervisorOutput* lastSupervision_ = nullptr;
    Eigen::Matrix4d jacobian_ = Eigen::Matrix4d::Identity(); // dq/dX at the last valid pose
    control::PatientEffortInput effortInput_;
    control::PatientEffort effort_;
    safety::SupervisorOutput idleSupervision_;
};

} // namespace genu::hardware
