#pragma once

// What `genu-cli identify` identifies from (design/cli.md "identify"), one source per file:
// a stacked regressor from files (identification_regressor_data.cpp), or the robot form's data
// (identification_robot_data.cpp): the digital twin's runs (identification_twin_data.cpp), a
// recorded run (identification_recorded_data.cpp) or the description's exact gravity.

#include "app/cli/arguments.hpp"
#include "core/identification/friction_identification.hpp"
#include "core/identification/identification_data.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace genu::cli::identify {

// What the identification works on: W (one column per named parameter), the priority order, and
// optionally T; for the robot form also the description and its inertial data.
struct IdentificationData {
    Eigen::MatrixXd w;
    std::vector<std::string> names;
    std::vector<int> priority;
    std::optional<Eigen::VectorXd> t;
    std::string source; // what errors about the data name (a file, or the trajectories)
    std::string rhsSource;
    std::optional<model::RobotDescription> robot;
    std::optional<Eigen::VectorXd> phi; // Phi_G of the description (robot form)
    std::string dataKind;
    // Robot form with measured data: what the stacking kept, and the friction identified on the
    // twin.
    std::optional<identification::StackedData> stacked;
    std::optional<std::array<identification::FrictionFit, model::kActuatorCount>> friction;
    std::optional<model::RobotDescription> twin;
};

// --regressor FILE --names ... [--rhs FILE] [--priority ...].
IdentificationData regressorData(const Arguments& args, const std::string& regressorPath);
// The robot form: --data FILE, --exact, or the twin (the default).
IdentificationData robotData(const Arguments& args);

// The twin's runs: the friction protocol, then every trajectory; T and W_G stacked with the
// friction identified from the protocol.
void twinData(const Arguments& args, IdentificationData& data, const std::string& which,
    const identification::StackingOptions& stacking, double noise, std::mt19937_64& rng);
// A recorded run of FILE, the description's friction subtracted.
void recordedData(IdentificationData& data, const std::string& path,
    const identification::StackingOptions& stacking, double noise, std::mt19937_64& rng);
// Gaussian force noise of sigma (N) on every sample's tau.
void addNoise(identification::RecordedRun& run, double sigma, std::mt19937_64& rng);

} // namespace genu::cli::identify
