#pragma once

// The controller's reduced gravity model (the paper's section 3, eq. 21-22): the relevant parameters
// Phi_rel (at most 8), their regressor K_rel(q) (the K_G columns of their leading parameters), and the
// split into the EP estimated ones (K_E, theta) and the fixed rest (K_NE, theta_NE), with
// G_NE = K_NE theta_NE.

#include "core/control/estimator.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace genu::control {

// K_G(q): the 4 x 36 gravity regressor of eq. 12 (N per parameter unit).
using FullGravityRegressor = model::GravityRegressor;
// Phi_G: the 36 gravitational parameters (kg, kg m).
using FullGravityParameters = model::GravityParameters;
// K_rel(q): 4 x NR, NR <= 8.
using RelevantRegressor = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRelevantParameters>;

class ReducedModel {
public:
    // relevant: the description's relevant parameters, most relevant first. A parameter without an
    // identified value takes sum(coefficient * phiG[parameter]) over its terms. estimatedCount: EP,
    // 1..relevant.size(). Throws std::invalid_argument on an empty or too long list, an index outside
    // 0..35 or a bad EP.
    ReducedModel(const std::vector<model::RelevantParameter>& relevant, const FullGravityParameters& phiG,
                 int estimatedCount);
    // The description's relevant parameters, valued from its inertial data where not identified.
    static ReducedModel fromDescription(const model::RobotDescription& robot, int estimatedCount);

    int relevantCount() const noexcept { return static_cast<int>(relevantValues_.size()); }
    int estimatedCount() const noexcept { return estimatedCount_; }
    const std::vector<std::string>& names() const noexcept { return names_; }
    // Leading parameter of each relevant one: index of its column in K_G.
    const std::vector<int>& leadingParameters() const noexcept { return leading_; }
    // Phi_rel (NR).
    const ParameterVector& relevantValues() const noexcept { return relevantValues_; }
    // Phi_rel(1:EP): the initial estimate.
    ParameterVector initialEstimate() const noexcept { return relevantValues_.head(estimatedCount_); }
    // theta_NE = Phi_rel(EP+1:NR).
    ParameterVector fixedValues() const noexcept { return relevantValues_.tail(relevantCount() - estimatedCount_); }

    // The same relevant set with another EP (throws as the constructor).
    ReducedModel withEstimatedCount(int estimatedCount) const;

    // K_rel(q) from K_G(q).
    // Thread: real-time (no alloc, no lock, no throw).
    void relevantRegressor(const FullGravityRegressor& K_G, RelevantRegressor& K_rel) const noexcept;
    // K_E (4 x EP) and G_NE = K_NE theta_NE (N) from K_G(q), with the model's theta_NE.
    // Thread: real-time (no alloc, no lock, no throw).
    void split(const FullGravityRegressor& K_G, EstimatedRegressor& K_E, Eigen::Vector4d& G_NE) const noexcept;

private:
    std::vector<std::string> names_;
    std::vector<int> leading_;
    ParameterVector relevantValues_;
    int estimatedCount_ = 0;
};

} // namespace genu::control
