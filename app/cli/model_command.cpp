// genu-cli model: the robot model at one pose or one set of actuator lengths (design/cli.md,
// "model").
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/cli/robot_option.hpp"
#include "core/json/json_writer.hpp"
#include "core/model/actuator_jacobian.hpp"
#include "core/model/dynamic_model.hpp"
#include "core/model/forward_kinematics.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/joint_limits.hpp"
#include "core/model/singularity.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace genu::cli {

namespace {

double degrees(double radians) { return radians * 180.0 / M_PI; }

std::string shortNumber(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

int runModel(const Arguments& arguments)
{
    const std::optional<std::vector<double>> qind = arguments.numbers("qind", 4);
    const std::optional<std::vector<double>> pose = arguments.numbers("pose", 4);
    if (qind.has_value() == pose.has_value()) {
        throw badInput(
            qind ? "give either --qind or --pose, not both" : "missing option --qind or --pose");
    }
    const model::RobotDescription robot = loadRobotOption(arguments);
    const model::Geometry& g = robot.geometry;

    model::Pose x;
    std::optional<model::ForwardKinematicsResult> fk;
    if (qind) {
        const model::ActuatorVector q(qind->data());
        for (int i = 0; i < 4; ++i) {
            if (!(q[i] > 0.0)) {
                throw badInput("option --qind: item " + std::to_string(i + 1) +
                    " is a length and must be positive");
            }
        }
        fk = model::forwardKinematics(g, q, robot.homePose);
        if (!fk->converged) {
            throw CliError(ExitCode::ComputationFailed,
                std::string("forward kinematics from the home pose failed: ") +
                    model::statusText(fk->status) + " (residual " + shortNumber(fk->residual) +
                    " m)");
        }
        x = fk->pose;
    } else {
        x = model::Pose(pose->data());
    }

    const model::Coordinates q = model::inverseKinematics(g, x);
    const Eigen::Matrix4d jacobian = model::actuatorJacobian(g, x);
    const model::SingularityIndices singularity = model::singularityIndices(jacobian, robot.limits);
    const model::LimitCheck limits = model::checkLimits(robot.limits, q);
    const model::GravityParameters phi = model::gravityParameters(robot.bodies);
    const model::GravityTerms gravity = model::gravityTerms(g, phi, x);

    json::JsonWriter w;
    w.beginObject();
    w.key("pose").beginObject();
    w.key("xm").value(x[0]).key("zm").value(x[1]).key("theta").value(x[2]).key("psi").value(x[3]);
    w.endObject();
    w.key("qind").vector(q.tail<4>());
    w.key("q").vector(q);
    if (fk) {
        w.key("forward_kinematics").beginObject();
        w.key("iterations").value(fk->iterations).key("residual").value(fk->residual);
        w.endObject();
    }
    w.key("jacobian").value(jacobian);
    w.key("det_jacobian").value(singularity.determinant);
    w.key("ots_angles_deg").beginArray();
    for (const double angle : singularity.otsAngles) {
        w.value(degrees(angle));
    }
    w.endArray();
    w.key("singular").value(singularity.singular);
    w.key("within_limits").value(limits.withinLimits());
    w.key("limit_violations").beginArray();
    for (const std::string& line : model::describeViolations(limits, robot.limits)) {
        w.value(line);
    }
    w.endArray();
    w.key("cone_angles_deg").beginArray();
    for (const double angle : limits.coneAngles) {
        w.value(degrees(angle));
    }
    w.endArray();
    w.key("central_u_joint_deg").value(degrees(limits.centralUJointAngle));
    w.key("parameter_names").beginArray();
    for (const std::string_view name : model::gravityParameterNames()) {
        w.value(name);
    }
    w.endArray();
    w.key("gravity_regressor").value(gravity.regressor);
    w.key("gravity").vector(gravity.gravity);
    w.key("potential_energy").value(model::potentialEnergy(g, phi, x));
    w.key("inertia_matrix").value(model::DynamicModel(robot).massMatrix(x));
    w.endObject();
    std::cout << w.str() << "\n";
    return 0;
}

} // namespace

Command modelCommand()
{
    return {
        {"model", "the robot model at one pose or one set of actuator lengths (JSON)",
            {{"qind", "q13,q23,q33,q42",
                 "actuator lengths (m); the pose comes from forward kinematics"},
                {"pose", "xm,zm,theta,psi", "platform pose (m, m, rad, rad)"}, robotOptionSpec()}},
        runModel};
}

} // namespace genu::cli
