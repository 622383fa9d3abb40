#pragma once

// The controller's reduced gravity model (the paper's section 3, eq. 21-22): the relevant
// parameters Phi_rel (at most 8), their regressor K_rel(q) (the K_G columns of their leading
// parameters), and the split of the gravity term into the EP estimated parameters (K_E, theta) and
// the fixed rest (G_NE = K_NE theta_NE). Two ways to choose the estimated ones:
//   - the paper's (fromDescription): the first EP relevant parameters, the rest fixed;
//   - the leg's (forLeg, leg_parameters.hpp): the robot fixed (its full gravity model, with the
//     identified relevant parameters where there are some), and the leg's part of the platform's
//     four parameters estimated where the motion identifies them, the others fixed at the leg's
//     prior. Then theta is the leg itself: theta[0] its mass.

#include "core/control/estimator.hpp"
#include "core/control/leg_parameters.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace genu::control {

// K_G(q): the 4 x 36 gravity regressor of eq. 12 (N per parameter unit).
using FullGravityRegressor = model::GravityRegressor;
// Phi_G: the 36 gravitational parameters (kg, kg m).
using FullGravityParameters = model::GravityParameters;
// K_rel(q): 4 x NR, NR <= 8.
using RelevantRegressor = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRelevantParameters>;

// The K_G column of the platform's parameter p (m_m, mx_m, my_m, mz_m).
int platformColumn(LegParameter p) noexcept;

class ReducedModel {
public:
    // relevant: the description's relevant parameters, most relevant first. A parameter without an
    // identified value takes sum(coefficient * phiG[parameter]) over its terms. estimatedCount: EP,
    // 1..relevant.size(): the first EP are estimated. Throws std::invalid_argument on an empty or
    // too long list, an index outside 0..35 or a bad EP.
    ReducedModel(const std::vector<model::RelevantParameter>& relevant,
        const FullGravityParameters& phiG, int estimatedCount);
    // The description's relevant parameters, valued from its inertial data where not identified.
    static ReducedModel fromDescription(const model::RobotDescription& robot, int estimatedCount);
    // The robot fixed: K_G Phi_G of its inertial data plus, for each identified relevant parameter,
    // its leading column times (identified - inertial value). The leg's parameters of `estimated`
    // estimated from the prior's values, the other leg parameters fixed at them. Throws as
    // fromDescription.
    static ReducedModel forLeg(
        const model::RobotDescription& robot, LegParameterSet estimated, const LegLoad& prior);

    int relevantCount() const noexcept { return static_cast<int>(relevantValues_.size()); }
    int estimatedCount() const noexcept { return static_cast<int>(initial_.size()); }
    // The relevant parameters' names and leading parameters (their columns in K_G).
    const std::vector<std::string>& names() const noexcept { return names_; }
    const std::vector<int>& leadingParameters() const noexcept { return leading_; }
    // Phi_rel (NR).
    const ParameterVector& relevantValues() const noexcept { return relevantValues_; }
    // The estimated parameters: their names, K_G columns and initial estimate (EP).
    const std::vector<std::string>& estimatedNames() const noexcept { return estimatedNames_; }
    const std::vector<int>& estimatedColumns() const noexcept { return estimatedColumns_; }
    const ParameterVector& initialEstimate() const noexcept { return initial_; }
    // theta_NE: the values of the fixed columns (relevant parameters and fixed leg parameters).
    const std::vector<double>& fixedValues() const noexcept { return fixedValues_; }
    // Set for a model of forLeg(): which leg parameters theta holds, in order.
    const std::optional<LegParameterSet>& legParameters() const noexcept { return legParameters_; }

    // The same relevant set with another EP (the paper's split only; throws as the constructor).
    ReducedModel withEstimatedCount(int estimatedCount) const;

    // K_rel(q) from K_G(q).
    // Thread: real-time (no alloc, no lock, no throw).
    void relevantRegressor(
        const FullGravityRegressor& K_G, RelevantRegressor& K_rel) const noexcept;
    // K_E (4 x EP) and G_NE = K_NE theta_NE (N) from K_G(q).
    // Thread: real-time (no alloc, no lock, no throw).
    void split(const FullGravityRegressor& K_G, EstimatedRegressor& K_E,
        Eigen::Vector4d& G_NE) const noexcept;

private:
    ReducedModel() = default;
    void estimateFirstRelevant(int estimatedCount);

    std::vector<std::string> names_;
    std::vector<int> leading_;
    ParameterVector relevantValues_;
    std::vector<std::string> estimatedNames_;
    std::vector<int> estimatedColumns_;
    ParameterVector initial_;
    std::vector<int> fixedColumns_;
    std::vector<double> fixedValues_;
    std::optional<LegParameterSet> legParameters_;
};

} // namespace genu::control
