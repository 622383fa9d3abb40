#pragma once

// Samples of a session as the control loop would record them on a plant that is exactly the model:
// CF1 moving slowly around its home pose, the recorded force what the robot needed there (gravity
// with `extra` added to the first estimated parameter, the believed friction, and the inertial
// force along the reference, from the same backward differences of the recorded reference that
// core/control/estimator_replay takes), the recorded estimate held at the model's initial one. A
// perfectly tracked motion, so that a replayed estimator has exactly `extra` to find.

#include "core/control/controller.hpp"
#include "core/control/reduced_model.hpp"
#include "core/model/dynamic_model.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/telemetry/sample.hpp"

#include <Eigen/LU>

#include <cmath>
#include <cstddef>
#include <vector>

namespace genu::test {

struct RecordedSamplesOptions {
    double extra = 0.0; // added to the first estimated parameter of the plant (kg, kg m)
    std::size_t count = 3000;
    double rateHz = 100.0;
    // e_j = trackingErrorM sin(t + j) between the reference and the measured q.
    double trackingErrorM = 0.0;
    bool twoStages = false; // stage 0 for the first half, 1 after
};

inline std::vector<telemetry::Sample> recordedSamples(const model::RobotDescription& robot,
    const control::ReducedModel& reduced, const RecordedSamplesOptions& o)
{
    std::vector<telemetry::Sample> samples(o.count);
    const model::DynamicModel dynamics(robot);
    const control::ControlSettings settings =
        control::controlSettingsFromDescription(robot, robot.paperGains);
    const double dt = 1.0 / o.rateHz;
    model::ActuatorVector previousRate = model::ActuatorVector::Zero();
    model::ActuatorVector previousRef = model::ActuatorVector::Zero();
    control::ParameterVector truth = reduced.initialEstimate();
    truth[0] += o.extra;
    for (std::size_t k = 0; k < o.count; ++k) {
        const double t = static_cast<double>(k) * dt;
        model::Pose pose = robot.homePose;
        pose[0] += 0.03 * std::sin(0.7 * t);
        pose[1] += 0.02 * std::sin(0.5 * t + 1.0);
        pose[2] += 0.2 * std::sin(0.9 * t);
        pose[3] += 0.1 * std::sin(0.3 * t + 0.5);
        const model::ActuatorVector q = model::actuatorLengths(robot.geometry, pose);
        model::ActuatorVector qRef;
        for (Eigen::Index i = 0; i < 4; ++i) {
            qRef[i] = q[i] - o.trackingErrorM * std::sin(t + static_cast<double>(i));
        }
        const model::ActuatorVector rate = k > 0 ? model::ActuatorVector((qRef - previousRef) / dt)
                                                 : model::ActuatorVector::Zero();
        const model::ActuatorVector acceleration = k > 1
            ? model::ActuatorVector((rate - previousRate) / dt)
            : model::ActuatorVector::Zero();
        previousRate = rate;
        previousRef = qRef;
        control::EstimatedRegressor K_E(4, reduced.estimatedCount());
        Eigen::Vector4d gNe;
        reduced.split(model::gravityRegressor(robot.geometry, pose), K_E, gNe);
        const model::DynamicTerms rest = dynamics.terms(pose, model::Pose::Zero());
        const model::Pose poseRate = rest.jacobian.partialPivLu().solve(rate);
        const model::DynamicTerms terms = dynamics.terms(pose, poseRate);
        const Eigen::Vector4d tau = K_E * truth + gNe +
            model::frictionForce(settings.friction, rate, settings.frictionLaw) +
            terms.massMatrix * acceleration + terms.coriolis;
        telemetry::Sample& s = samples[k];
        s.tick = k;
        s.t = t;
        for (std::size_t i = 0; i < 4; ++i) {
            const auto j = static_cast<Eigen::Index>(i);
            s.pose[i] = pose[j];
            s.q[i] = q[j];
            s.qRef[i] = qRef[j];
            s.e[i] = q[j] - qRef[j];
            s.qDot[i] = rate[j];
            s.tau[i] = tau[j];
        }
        s.estimatedCount = reduced.estimatedCount();
        for (int j = 0; j < reduced.estimatedCount(); ++j) {
            s.thetaHat[static_cast<std::size_t>(j)] = reduced.initialEstimate()[j];
        }
        s.stage = o.twoStages && k >= o.count / 2 ? 1 : 0;
    }
    return samples;
}

} // namespace genu::test
