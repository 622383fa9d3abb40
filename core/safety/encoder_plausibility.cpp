#include "core/safety/encoder_plausibility.hpp"

#include <algorithm>
#include <cmath>

namespace genu::safety {

EncoderPlausibility::EncoderPlausibility(
    const EncoderPlausibilitySettings& settings, const ActuatorVector& frozenForceLimit)
    : settings_(settings), frozenForceLimit_(frozenForceLimit)
{
}

int EncoderPlausibility::frozen(const ActuatorVector& q, const ActuatorVector& push,
    const ActuatorVector& qRef, double dt, double& value, double& limit) noexcept
{
    if (!tracked_ || !push.allFinite()) {
        tracked_ = push.allFinite();
        q_ = q;
        push_ = push;
        still_.setZero();
        pushChange_.setZero();
        snapshot_.colwise() = ActuatorVector(q - qRef);
        lastError_ = error_ = q - qRef;
        return -1;
    }
    lastError_ = error_;
    error_ = q - qRef;
    int frozen = -1;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        if (q(i) != q_(i)) {
            q_(i) = q(i);
            push_(i) = push(i);
            still_(i) = 0.0;
            pushChange_(i) = 0.0;
            snapshot_.col(i) = q - qRef;
            continue;
        }
        still_(i) += dt;
        // The largest change since the reading last moved: a reference that turns back brings the
        // push back too, and must not hide that the counter never followed it.
        pushChange_(i) = std::max(pushChange_(i), std::abs(push(i) - push_(i)));
        const double change = pushChange_(i);
        if (frozen < 0 && still_(i) >= settings_.frozenSeconds && change > frozenForceLimit_(i)) {
            frozen = i;
            value = change;
            limit = frozenForceLimit_(i);
        }
    }
    return frozen;
}

int EncoderPlausibility::suspect(double& value, double& limit) const noexcept
{
    if (!tracked_) {
        return -1;
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const double suspicious = settings_.suspectShare * frozenForceLimit_(i);
        if (still_(i) >= settings_.frozenSeconds && pushChange_(i) > suspicious) {
            value = pushChange_(i);
            limit = suspicious;
            return i;
        }
    }
    return drifted(value, limit);
}

int EncoderPlausibility::drifted(double& value, double& limit) const noexcept
{
    if (!tracked_) {
        return -1;
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        // How far the others had moved off their references since this counter last changed, up to
        // the tick before this one (whose reading may be what tripped: a jump is not a drift).
        // Along the path an actuator may stand still while the others follow theirs; held still,
        // nothing but an unseen drift moves them.
        ActuatorVector change = lastError_ - snapshot_.col(i);
        change(i) = 0.0;
        const double elsewhere = change.cwiseAbs().maxCoeff();
        if (still_(i) >= settings_.suspectStillSeconds && elsewhere > settings_.suspectMotion) {
            value = elsewhere;
            limit = settings_.suspectMotion;
            return i;
        }
    }
    return -1;
}

} // namespace genu::safety
