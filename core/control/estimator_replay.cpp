#include "core/control/estimator_replay.hpp"

#include "core/model/friction_model.hpp"
#include "core/model/gravity_regressor.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <stdexcept>

namespace genu::control {

void replayEstimator(
    Estimator& estimator, std::size_t ticks, const ReplayReader& read, const ReplayVisitor& visit)
{
    EstimatorInput input;
    input.K_E.resize(4, estimator.parameterCount());
    double previous = 0.0;
    for (std::size_t k = 0; k < ticks; ++k) {
        const double t = read(k, input);
        input.dt = k == 0 ? 0.0 : t - previous;
        previous = t;
        estimator.step(input);
        visit(k, t, estimator);
    }
}

std::unique_ptr<Estimator> makeReplayEstimator(
    const ReplayEstimatorSettings& settings, const Eigen::VectorXd& theta0)
{
    if (settings.kind == EstimatorKind::WindowLeastSquares) {
        WindowLeastSquaresOptions o = settings.windowLeastSquares;
        o.theta0 = theta0;
        auto wls = std::make_unique<WindowLeastSquares>();
        wls->configure(o);
        return wls;
    }
    if (settings.kind == EstimatorKind::RecursiveLeastSquares) {
        RecursiveLeastSquaresOptions o = settings.recursiveLeastSquares;
        o.theta0 = theta0;
        auto rls = std::make_unique<RecursiveLeastSquares>();
        rls->configure(o);
        return rls;
    }
    throw std::invalid_argument(std::string("replay: the estimator must be wls or rls, not ") +
        estimatorKindName(settings.kind));
}

SampleEstimatorInput::SampleEstimatorInput(
    const model::RobotDescription& robot, const ReducedModel& model, const model::InertialBody& leg)
    : robot_(robot), model_(model), dynamics_(robot),
      settings_(controlSettingsFromDescription(robot, robot.paperGains))
{
    dynamics_.setPayload(leg);
}

void SampleEstimatorInput::fill(
    std::span<const telemetry::Sample> samples, std::size_t k, EstimatorInput& input) const noexcept
{
    const telemetry::Sample& s = samples[k];
    const model::Pose pose(s.pose.data());
    const model::ActuatorVector qDot(s.qDot.data());
    // Backward differences of the recorded reference: velocity at k and k - 1, acceleration at k.
    const auto qRef = [&](std::size_t i) { return model::ActuatorVector(samples[i].qRef.data()); };
    const auto rate = [&](std::size_t i) {
        const double dt = i > 0 ? samples[i].t - samples[i - 1].t : 0.0;
        return dt > 0.0 ? model::ActuatorVector((qRef(i) - qRef(i - 1)) / dt)
                        : model::ActuatorVector(model::ActuatorVector::Zero());
    };
    const model::ActuatorVector qRefDot = rate(k);
    const double dt = k > 0 ? s.t - samples[k - 1].t : 0.0;
    const model::ActuatorVector qRefDdot = dt > 0.0
        ? model::ActuatorVector((qRefDot - rate(k - 1)) / dt)
        : model::ActuatorVector(model::ActuatorVector::Zero());
    Eigen::Vector4d gNe;
    const model::GravityRegressor K_G = model::gravityRegressor(robot_.geometry, pose);
    EstimatedRegressor K_E;
    model_.split(K_G, K_E, gNe);
    // The pose rate of the reference: J^-1 q_ref_dot at the recorded pose.
    const model::DynamicTerms atRest = dynamics_.terms(pose, model::Pose::Zero());
    const model::Pose poseRate = atRest.jacobian.partialPivLu().solve(qRefDot);
    const model::DynamicTerms terms = dynamics_.terms(pose, poseRate);
    const Eigen::Vector4d inertial = terms.massMatrix * qRefDdot + terms.coriolis;
    fillEstimatorForce(
        settings_, K_E, gNe, Eigen::Vector4d(s.tau.data()), qDot, qRefDot, inertial, input);
    input.e = Eigen::Vector4d(s.e.data());
    input.e_dot = qDot - qRefDot;
    input.weighing = (s.flags & telemetry::kFlagWeighing) != 0;
}

EstimateSeries replaySession(const model::RobotDescription& robot, const ReducedModel& model,
    const model::InertialBody& leg, std::span<const telemetry::Sample> samples,
    const ReplayEstimatorSettings& settings)
{
    if (samples.empty()) {
        throw std::invalid_argument("replay: the session has no samples");
    }
    const telemetry::Sample& first = samples.front();
    const int ep = model.estimatedCount();
    if (first.estimatedCount > 0 && first.estimatedCount != ep) {
        throw std::invalid_argument("replay: the session estimated " +
            std::to_string(first.estimatedCount) + " parameters, the model " + std::to_string(ep));
    }
    Eigen::VectorXd theta0 = Eigen::VectorXd(model.initialEstimate());
    if (first.estimatedCount > 0) {
        for (int j = 0; j < ep; ++j) {
            theta0[j] = first.thetaHat[static_cast<std::size_t>(j)];
        }
    }
    const SampleEstimatorInput rebuild(robot, model, leg);
    const std::unique_ptr<Estimator> estimator = makeReplayEstimator(settings, theta0);
    const bool flagged = std::any_of(samples.begin(), samples.end(),
        [](const telemetry::Sample& s) { return (s.flags & telemetry::kFlagLearning) != 0; });

    EstimateSeries series;
    series.parameterCount = ep;
    series.t.reserve(samples.size());
    series.theta.reserve(samples.size());
    series.sigma.reserve(samples.size());
    EstimatorInput input;
    input.K_E.resize(4, ep);
    double previous = samples.front().t;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const telemetry::Sample& s = samples[k];
        if (!flagged || (s.flags & telemetry::kFlagLearning) != 0) {
            rebuild.fill(samples, k, input);
            input.dt = s.t - previous;
            estimator->step(input);
        }
        previous = s.t;
        std::array<double, telemetry::kMaxEstimated> theta{};
        std::array<double, telemetry::kMaxEstimated> sigma{};
        const ParameterVector& estimate = estimator->estimate();
        const ParameterVector uncertainty = estimator->uncertainty();
        for (Eigen::Index j = 0; j < estimate.size(); ++j) {
            theta[static_cast<std::size_t>(j)] = estimate[j];
            sigma[static_cast<std::size_t>(j)] = j < uncertainty.size() ? uncertainty[j] : 0.0;
        }
        series.t.push_back(s.t);
        series.theta.push_back(theta);
        series.sigma.push_back(sigma);
    }
    series.counters = estimator->counters();
    return series;
}

} // namespace genu::control
