#include "core/control/estimator_replay.hpp"

#include "core/model/friction_model.hpp"
#include "core/model/gravity_regressor.hpp"

#include <stdexcept>

namespace genu::control {

void replayEstimator(Estimator& estimator, std::size_t ticks, const ReplayReader& read, const ReplayVisitor& visit)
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

std::unique_ptr<Estimator> makeReplayEstimator(const ReplayEstimatorSettings& settings, const Eigen::VectorXd& theta0)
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
    throw std::invalid_argument(std::string("replay: the estimator must be wls or rls, not ") + estimatorKindName(settings.kind));
}

SampleEstimatorInput::SampleEstimatorInput(const model::RobotDescription& robot, int estimatedCount, bool frictionFeedForward)
    : robot_(robot), model_(ReducedModel::fromDescription(robot, estimatedCount)), frictionFeedForward_(frictionFeedForward)
{
}

void SampleEstimatorInput::fill(const telemetry::Sample& sample, EstimatorInput& input) const noexcept
{
    const model::Pose pose(sample.pose.data());
    const model::ActuatorVector qDot(sample.qDot.data());
    Eigen::Vector4d gNe;
    model_.split(model::gravityRegressor(robot_.geometry, pose), input.K_E, gNe);
    input.tau_E = Eigen::Vector4d(sample.tau.data()) - gNe;
    if (frictionFeedForward_) {
        input.tau_E -= model::frictionForce(robot_.friction, qDot, model::FrictionLaw::Sign);
    }
    input.e = Eigen::Vector4d(sample.e.data());
    input.q_dot = qDot;
    input.e_dot.setZero();
}

EstimateSeries replaySession(const model::RobotDescription& robot, std::span<const telemetry::Sample> samples,
                             const ReplayEstimatorSettings& settings, bool frictionFeedForward)
{
    if (samples.empty()) {
        throw std::invalid_argument("replay: the session has no samples");
    }
    const telemetry::Sample& first = samples.front();
    const int recorded = first.estimatedCount;
    const SampleEstimatorInput rebuild(robot, recorded > 0 ? recorded : 1, frictionFeedForward);
    const int ep = rebuild.estimatedCount();
    Eigen::VectorXd theta0 = Eigen::VectorXd(rebuild.model().initialEstimate());
    if (recorded > 0) {
        for (int j = 0; j < ep; ++j) {
            theta0[j] = first.thetaHat[static_cast<std::size_t>(j)];
        }
    }
    const std::unique_ptr<Estimator> estimator = makeReplayEstimator(settings, theta0);

    EstimateSeries series;
    series.parameterCount = ep;
    series.t.reserve(samples.size());
    series.theta.reserve(samples.size());
    series.sigma.reserve(samples.size());
    replayEstimator(
        *estimator, samples.size(),
        [&](std::size_t k, EstimatorInput& input) {
            rebuild.fill(samples[k], input);
            return samples[k].t;
        },
        [&](std::size_t, double t, const Estimator& e) {
            std::array<double, telemetry::kMaxEstimated> theta{};
            std::array<double, telemetry::kMaxEstimated> sigma{};
            const ParameterVector& estimate = e.estimate();
            const ParameterVector uncertainty = e.uncertainty();
            for (Eigen::Index j = 0; j < estimate.size(); ++j) {
                theta[static_cast<std::size_t>(j)] = estimate[j];
                sigma[static_cast<std::size_t>(j)] = j < uncertainty.size() ? uncertainty[j] : 0.0;
            }
            series.t.push_back(t);
            series.theta.push_back(theta);
            series.sigma.push_back(sigma);
        });
    series.counters = estimator->counters();
    return series;
}

} // namespace genu::control
