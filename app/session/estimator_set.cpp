#include "app/session/estimator_set.hpp"

#include "core/control/recursive_least_squares.hpp"
#include "core/control/window_least_squares.hpp"

namespace genu::session {

namespace {

// The heaviest leg the estimators believe for a patient, in expected legs (body mass x the leg's
// share): individuals differ from the share by a quarter or so, a boot, a cast or an oedema add to
// it; twice is beyond all of them, and a solution beyond it is a window that saw too little.
constexpr double kPlausibleLegFactor = 2.0;

control::FrictionUncertainty frictionUncertainty(const model::RobotDescription& robot)
{
    control::FrictionUncertainty u;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        u.coulomb[i] = robot.friction[static_cast<std::size_t>(i)].coulombUncertainty;
        u.viscous[i] = robot.friction[static_cast<std::size_t>(i)].viscousUncertainty;
    }
    return u;
}

} // namespace

std::vector<std::unique_ptr<control::Estimator>> makeEstimators(
    const SessionPreparation& p, const Eigen::VectorXd& theta0)
{
    auto wls = std::make_unique<control::WindowLeastSquares>();
    control::WindowLeastSquaresOptions w;
    w.theta0 = theta0;
    w.windowSize = p.plan.estimator.wls.windowSize;
    w.errorThreshold = p.plan.estimator.wls.errorThreshold;
    w.convergenceThreshold = p.plan.estimator.wls.convergenceThreshold;
    w.conditionThreshold = p.plan.estimator.wls.conditionThreshold;
    w.velocityThreshold = p.plan.estimator.wls.velocityThreshold;
    w.friction = frictionUncertainty(p.robot);
    w.bounds = control::legParameterBounds(
        p.leg.parameters, kPlausibleLegFactor * p.expectedLegMassKg, kLegReachM);
    wls->configure(w);
    auto rls = std::make_unique<control::RecursiveLeastSquares>();
    control::RecursiveLeastSquaresOptions r;
    r.theta0 = theta0;
    r.forgettingFactor = p.plan.estimator.rls.forgettingFactor;
    r.varianceThreshold = p.plan.estimator.rls.varianceThreshold;
    r.noiseCovariance = p.plan.estimator.rls.noiseVariance * Eigen::Matrix4d::Identity();
    r.initialCovariance = p.plan.estimator.rls.initialVariance *
        Eigen::MatrixXd::Identity(theta0.size(), theta0.size());
    r.friction = w.friction;
    rls->configure(r);
    std::vector<std::unique_ptr<control::Estimator>> estimators;
    if (p.plan.estimator.kind == trajectory::PlannedEstimator::WindowLeastSquares) {
        estimators.push_back(std::move(wls));
        estimators.push_back(std::move(rls));
    } else {
        estimators.push_back(std::move(rls));
        estimators.push_back(std::move(wls));
    }
    return estimators;
}

} // namespace genu::session
