#include "core/control/controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace genu::control {

namespace {

bool validGains(const Eigen::Vector4d& kp, const Eigen::Vector4d& kd) noexcept
{
    return kp.allFinite() && kd.allFinite() && kp.minCoeff() >= 0.0 && kd.minCoeff() >= 0.0;
}

} // namespace

ControlSettings controlSettingsFromDescription(const model::RobotDescription& robot, const model::Gains& gains)
{
    ControlSettings s;
    s.kp = gains.kp;
    s.kd = gains.kd;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Drive& d = robot.drives[static_cast<std::size_t>(i)];
        s.forceLimit[i] = d.forcePerVolt * d.saturationVolts;
    }
    s.friction = robot.friction;
    return s;
}

Controller::Controller(const ReducedModel& model, const ControlSettings& settings, Estimator& estimator)
    : model_(model), settings_(settings), estimator_(&estimator)
{
    if (!validGains(settings.kp, settings.kd)) {
        throw std::invalid_argument("controller: the gains Kp and Kd must be finite and >= 0");
    }
    if (!settings.forceLimit.allFinite() || !(settings.forceLimit.minCoeff() > 0.0)) {
        throw std::invalid_argument("controller: every force limit must be finite and > 0 "
                                    "(forcePerVolt * saturationVolts of the drives)");
    }
    for (const model::Friction& f : settings.friction) {
        if (!std::isfinite(f.coulomb) || !std::isfinite(f.viscous) || !std::isfinite(f.smoothingVelocity) ||
            f.smoothingVelocity < 0.0) {
            throw std::invalid_argument("controller: friction coefficients must be finite, smoothing velocity >= 0");
        }
        if (settings.frictionLaw == model::FrictionLaw::Smooth && !(f.smoothingVelocity > 0.0)) {
            throw std::invalid_argument("controller: the smooth friction law needs every smoothing velocity > 0");
        }
    }
    if (!std::isfinite(settings.gainTransitionSeconds) || settings.gainTransitionSeconds < 0.0) {
        throw std::invalid_argument("controller: the gain transition time must be finite and >= 0");
    }
    const int ep = estimator.parameterCount();
    if (ep < 1 || ep > model.relevantCount()) {
        throw std::invalid_argument("controller: the estimator has " + std::to_string(ep) +
                                    " parameters; the model has " + std::to_string(model.relevantCount()) +
                                    " relevant ones");
    }
    phi_ = model.relevantValues();
    phi_.head(ep) = estimator.estimate();
    kpFrom_ = kpTo_ = settings.kp;
    kdFrom_ = kdTo_ = settings.kd;
    rampElapsed_ = settings.gainTransitionSeconds;
    relevantRegressor_.setZero(4, model.relevantCount());
    estimatorInput_.K_E.setZero(4, ep);
}

double Controller::rampFraction() const noexcept
{
    if (!(settings_.gainTransitionSeconds > 0.0) || rampElapsed_ >= settings_.gainTransitionSeconds) {
        return 1.0;
    }
    return rampElapsed_ / settings_.gainTransitionSeconds;
}

Eigen::Vector4d Controller::currentKp() const noexcept
{
    const double f = rampFraction();
    return f < 1.0 ? Eigen::Vector4d(kpFrom_ + f * (kpTo_ - kpFrom_)) : kpTo_;
}

Eigen::Vector4d Controller::currentKd() const noexcept
{
    const double f = rampFraction();
    return f < 1.0 ? Eigen::Vector4d(kdFrom_ + f * (kdTo_ - kdFrom_)) : kdTo_;
}

Eigen::Vector4d Controller::friction(const Eigen::Vector4d& q_dot) const noexcept
{
    return model::frictionForce(settings_.friction, q_dot, settings_.frictionLaw);
}

const ControlOutput& Controller::tick(const ControlInput& in) noexcept
{
    const Eigen::Index ep = estimator_->parameterCount();
    const Eigen::Index nr = phi_.size();
    model_.relevantRegressor(in.K_G, relevantRegressor_);
    estimatorInput_.K_E = relevantRegressor_.leftCols(ep);
    Eigen::Vector4d gravityFixed = Eigen::Vector4d::Zero(); // G_NE
    gravityFixed.noalias() += relevantRegressor_.rightCols(nr - ep) * phi_.tail(nr - ep);

    output_.tau_PD = -(currentKp().cwiseProduct(in.e) + currentKd().cwiseProduct(in.e_dot));
    output_.gravity = gravityFixed;
    output_.gravity.noalias() += estimatorInput_.K_E * phi_.head(ep);
    const Eigen::Vector4d frictionForce = friction(in.q_dot);
    Eigen::Vector4d command = output_.tau_PD + output_.gravity;
    if (settings_.frictionFeedForward == FrictionFeedForward::On) {
        command += frictionForce;
    }
    output_.tau_c = command.cwiseMax(-settings_.forceLimit).cwiseMin(settings_.forceLimit);
    output_.saturated = (output_.tau_c.array() != command.array()).any();
    if (output_.saturated) {
        ++saturatedTicks_;
    }
    output_.tau_E = command - gravityFixed - frictionForce;

    estimatorInput_.tau_E = output_.tau_E;
    estimatorInput_.e = in.e;
    estimatorInput_.e_dot = in.e_dot;
    estimatorInput_.q_dot = in.q_dot;
    estimatorInput_.dt = in.dt;
    estimator_->step(estimatorInput_);
    phi_.head(ep) = estimator_->estimate();

    if (std::isfinite(in.dt) && in.dt > 0.0 && rampElapsed_ < settings_.gainTransitionSeconds) {
        rampElapsed_ += in.dt;
    }
    return output_;
}

bool Controller::switchEstimator(Estimator& next) noexcept
{
    const int ep = next.parameterCount();
    if (ep < 1 || ep > phi_.size()) {
        return false;
    }
    next.reset(phi_.head(ep));
    estimator_ = &next;
    estimatorInput_.K_E.setZero(4, ep);
    return true;
}

bool Controller::setGains(const Eigen::Vector4d& kp, const Eigen::Vector4d& kd) noexcept
{
    if (!validGains(kp, kd)) {
        return false;
    }
    kpFrom_ = currentKp();
    kdFrom_ = currentKd();
    kpTo_ = kp;
    kdTo_ = kd;
    rampElapsed_ = 0.0;
    return true;
}

void Controller::reset() noexcept
{
    phi_ = model_.relevantValues();
    estimator_->reset(phi_.head(estimator_->parameterCount()));
    kpFrom_ = kpTo_;
    kdFrom_ = kdTo_;
    rampElapsed_ = settings_.gainTransitionSeconds;
}

} // namespace genu::control
