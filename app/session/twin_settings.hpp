#pragma once

// The digital twin a session runs on when no robot is attached: the plant the preparation chose
// (the truth), the patient's leg on the platform where the preparation put it, at rest at the
// path's start, and, for an active protocol, the patient's voluntary effort as a scripted push.

#include "app/session/session_preparation.hpp"
#include "hardware/sim_robot.hpp"

namespace genu::session {

hardware::SimRobotSettings twinSettings(const SessionPreparation& preparation, double rateHz);

} // namespace genu::session
