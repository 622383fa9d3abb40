#pragma once

// The estimators a session runs (algorithms.md "Online estimation"): window least squares and
// recursive least squares, both configured from the plan and both starting at the patient's
// expected leg, the planned one first (in control) and the other ready for a bumpless switch.

#include "app/session/session_preparation.hpp"
#include "core/control/estimator.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace genu::session {

std::vector<std::unique_ptr<control::Estimator>> makeEstimators(
    const SessionPreparation& preparation, const Eigen::VectorXd& theta0);

} // namespace genu::session
