#include "core/control/controller.hpp"

#include "core/control/patient_effort.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace genu::control {

namespace {

bool validGains(const Eigen::Vector4d& kp, const Eigen::Vector4d& kd) noexcept
{
    return kp.allFinite() && kd.allFinite() && kp.minCoeff() >= 0.0 && kd.minCoeff() >= 0.0;
}

bool nonNegativeFinite(double v) noexcept { return std::isfinite(v) && v >= 0.0; }

} // namespace

ControlSettings controlSettingsFromDescription(
    const model::RobotDescription& robot, const model::Gains& gains)
{
    ControlSettings s;
    s.kp = gains.kp;
    s.kd = gains.kd;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Drive& d = robot.drives[static_cast<std::size_t>(i)];
        s.forceLimit[i] = d.saturationForce();
    }
    s.friction = robot.friction;
    return s;
}

void fillEstimatorForce(const ControlSettings& settings, const EstimatedRegressor& K_E,
    const Eigen::Vector4d& G_NE, const Eigen::Vector4d& tauApplied, const Eigen::Vector4d& qDot,
    const Eigen::Vector4d& qRefDot, const Eigen::Vector4d& inertialForce,
    EstimatorInput& out) noexcept
{
    out.K_E = K_E;
    // With or without the feed-forward the believed friction is taken out: the drives paid it.
    out.tau_E = tauApplied - G_NE -
        model::frictionForce(settings.friction, qDot, settings.frictionLaw) - inertialForce;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const bool inZone = std::abs(qDot[i]) < settings.frictionZoneSpeed ||
            std::abs(qRefDot[i]) < settings.frictionZoneSpeed || qDot[i] * qRefDot[i] < 0.0;
        if (inZone) {
            out.K_E.row(i).setZero();
            out.tau_E[i] = 0.0;
        }
    }
    out.q_dot = qDot;
}

Controller::Controller(
    const ReducedModel& model, const ControlSettings& settings, Estimator& estimator)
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
        if (!std::isfinite(f.coulomb) || !std::isfinite(f.viscous) ||
            !std::isfinite(f.smoothingVelocity) || f.smoothingVelocity < 0.0) {
            throw std::invalid_argument(
                "controller: friction coefficients must be finite, smoothing velocity >= 0");
        }
        if (settings.frictionLaw == model::FrictionLaw::Smooth && !(f.smoothingVelocity > 0.0)) {
            throw std::invalid_argument(
                "controller: the smooth friction law needs every smoothing velocity > 0");
        }
    }
    if (!nonNegativeFinite(settings.gainTransitionSeconds)) {
        throw std::invalid_argument("controller: the gain transition time must be finite and >= 0");
    }
    if (!nonNegativeFinite(settings.frictionZoneSpeed) ||
        !nonNegativeFinite(settings.trustHorizonSeconds) ||
        !nonNegativeFinite(settings.estimateBlendSeconds)) {
        throw std::invalid_argument(
            "controller: friction zone, trust horizon and estimate blend must be finite and >= 0");
    }
    const int ep = estimator.parameterCount();
    if (ep != model.estimatedCount()) {
        throw std::invalid_argument("controller: the estimator has " + std::to_string(ep) +
            " parameters; the model estimates " + std::to_string(model.estimatedCount()));
    }
    theta_ = estimator.estimate();
    sigma_.setZero(ep);
    blendFrom_ = blendTarget_ = theta_;
    trustedSigma_ = sigma_;
    for (Snapshot& s : snapshots_) {
        s.theta.setZero(ep);
        s.sigma.setZero(ep);
    }
    kpFrom_ = kpTo_ = settings.kp;
    kdFrom_ = kdTo_ = settings.kd;
    rampElapsed_ = settings.gainTransitionSeconds;
    K_E_.setZero(4, ep);
    estimatorInput_.K_E.setZero(4, ep);
    takeSnapshot(theta_, sigma_);
}

double Controller::rampFraction() const noexcept
{
    if (!(settings_.gainTransitionSeconds > 0.0) ||
        rampElapsed_ >= settings_.gainTransitionSeconds) {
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

void Controller::blendTowards(const ParameterVector& target) noexcept
{
    blendFrom_ = theta_;
    blendTarget_ = target;
    blendElapsed_ = 0.0;
    blending_ = true;
    advanceBlend(0.0);
}

void Controller::advanceBlend(double dt) noexcept
{
    if (!blending_) {
        return;
    }
    blendElapsed_ += dt;
    const double T = settings_.estimateBlendSeconds;
    if (!(T > 0.0) || blendElapsed_ >= T) {
        theta_ = blendTarget_;
        blending_ = false;
        return;
    }
    theta_ = blendFrom_ + (blendElapsed_ / T) * (blendTarget_ - blendFrom_);
}

void Controller::takeSnapshot(const ParameterVector& theta, const ParameterVector& sigma) noexcept
{
    Snapshot& s = snapshots_[static_cast<std::size_t>(snapshotNext_)];
    s.time = time_;
    s.theta = theta;
    s.sigma = sigma;
    snapshotNext_ = (snapshotNext_ + 1) % kTrustSnapshots;
    snapshotCount_ = std::min(snapshotCount_ + 1, kTrustSnapshots);
    lastSnapshot_ = time_;
}

const ControlOutput& Controller::command(const ControlInput& in) noexcept
{
    const double dt = std::isfinite(in.dt) && in.dt > 0.0 ? in.dt : 0.0;
    time_ += dt;
    advanceBlend(dt);
    // Snapshots every quarter of the horizon: the trusted estimate is at most that much older than
    // it.
    if (time_ - lastSnapshot_ >= 0.25 * settings_.trustHorizonSeconds) {
        takeSnapshot(theta_, sigma_);
    }

    model_.split(in.K_G, K_E_, G_NE_);
    regressorCurrent_ = in.regressorCurrent && in.K_G.allFinite();
    weighing_ = in.weighing;
    qDot_ = in.q_dot;
    qRefDot_ = in.q_dot - in.e_dot;
    inertialForce_ =
        in.inertialForce.allFinite() ? in.inertialForce : Eigen::Vector4d(Eigen::Vector4d::Zero());
    e_ = in.e;
    eDot_ = in.e_dot;
    dt_ = in.dt;

    output_.tau_PD = -(currentKp().cwiseProduct(in.e) + currentKd().cwiseProduct(in.e_dot));
    output_.gravity = G_NE_;
    output_.gravity.noalias() += K_E_ * theta_;
    Eigen::Vector4d command = output_.tau_PD + output_.gravity;
    if (settings_.frictionFeedForward == FrictionFeedForward::On) {
        command += friction(in.q_dot);
    }
    output_.tau_c = command.cwiseMax(-settings_.forceLimit).cwiseMin(settings_.forceLimit);
    output_.saturated = (output_.tau_c.array() != command.array()).any();
    if (output_.saturated) {
        ++saturatedTicks_;
    }
    if (dt > 0.0 && rampElapsed_ < settings_.gainTransitionSeconds) {
        rampElapsed_ += dt;
    }
    return output_;
}

void Controller::copyEstimatorEstimate() noexcept
{
    theta_ = estimator_->estimate();
    const ParameterVector u = estimator_->uncertainty();
    if (u.size() == theta_.size()) {
        sigma_ = u;
    } else {
        sigma_.setZero(theta_.size());
    }
}

void Controller::learn(const Eigen::Vector4d& tauApplied, Learning learning) noexcept
{
    if (learning == Learning::Freeze || output_.saturated || !regressorCurrent_ ||
        !tauApplied.allFinite()) {
        return;
    }
    if (holdingTrusted_ || blending_) {
        // Learning resumes from the estimate the compensation holds, not from what the estimator
        // learned before a fault or a reset.
        theta_ = blendTarget_;
        blending_ = false;
        estimator_->restart(theta_);
        holdingTrusted_ = false;
    }
    fillEstimatorForce(
        settings_, K_E_, G_NE_, tauApplied, qDot_, qRefDot_, inertialForce_, estimatorInput_);
    estimatorInput_.e = e_;
    estimatorInput_.e_dot = eDot_;
    estimatorInput_.q_dot = qDot_;
    estimatorInput_.dt = dt_;
    estimatorInput_.weighing = weighing_;
    output_.tau_E = estimatorInput_.tau_E;
    estimator_->step(estimatorInput_);
    ++learningTicks_;
    copyEstimatorEstimate();
}

void Controller::effortInput(
    const Eigen::Vector4d& tauApplied, PatientEffortInput& out) const noexcept
{
    out.K_E = K_E_;
    out.G_NE = G_NE_;
    out.theta = theta_;
    if (sigma_.size() == theta_.size()) {
        out.thetaSigma = sigma_;
    } else {
        out.thetaSigma.setZero(theta_.size());
    }
    out.tauApplied = tauApplied;
    out.qDot = qDot_;
    out.inertialForce = inertialForce_;
}

void Controller::holdTrustedEstimate(double causeAgeSeconds, EstimateBlend blend) noexcept
{
    if (holdingTrusted_) {
        return;
    }
    const double age = std::isfinite(causeAgeSeconds) && causeAgeSeconds >= 0.0
        ? causeAgeSeconds
        : settings_.trustHorizonSeconds;
    // The newest snapshot at least that old; the oldest kept when the run is younger than that.
    // A cause of this very tick taught nothing yet: the estimate in use is the trusted one.
    const Snapshot* trusted = nullptr;
    const Snapshot* oldest = nullptr;
    for (int k = 0; age > 0.0 && k < snapshotCount_; ++k) {
        const Snapshot& s = snapshots_[static_cast<std::size_t>(k)];
        if (oldest == nullptr || s.time < oldest->time) {
            oldest = &s;
        }
        if (s.time <= time_ - age && (trusted == nullptr || s.time > trusted->time)) {
            trusted = &s;
        }
    }
    if (trusted == nullptr) {
        trusted = oldest;
    }
    holdingTrusted_ = true;
    if (trusted != nullptr) {
        sigma_ = trusted->sigma;
        blendTowards(trusted->theta);
    } else {
        blendTowards(theta_);
    }
    if (blend == EstimateBlend::AtOnce) {
        advanceBlend(settings_.estimateBlendSeconds);
    }
    // The history starts again from the trusted estimate: a second fault falls back no further.
    snapshotCount_ = 0;
    snapshotNext_ = 0;
    takeSnapshot(blendTarget_, sigma_);
}

void Controller::resetEstimate() noexcept
{
    estimator_->reset(model_.initialEstimate());
    holdingTrusted_ = false;
    sigma_.setZero();
    blendTowards(model_.initialEstimate());
    snapshotCount_ = 0;
    snapshotNext_ = 0;
    takeSnapshot(blendTarget_, sigma_);
}

bool Controller::switchEstimator(Estimator& next) noexcept
{
    if (next.parameterCount() != theta_.size()) {
        return false;
    }
    next.restart(blending_ ? blendTarget_ : theta_);
    estimator_ = &next;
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

} // namespace genu::control
