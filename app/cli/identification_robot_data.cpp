#include "app/cli/identification_data.hpp"

#include "app/cli/cli_error.hpp"
#include "app/cli/csv_table.hpp"
#include "app/cli/robot_option.hpp"
#include "core/identification/base_parameters.hpp"
#include "core/identification/identification_trajectories.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/gravity_regressor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace genu::cli::identify {

namespace {

// The poses of the nine trajectories, one every samplePeriod: the generated ones, or the lab's
// files DIR/trrK_cart.txt (x z theta psi per row at 100 Hz).
std::vector<model::Pose> trajectoryPoses(const std::string& which, double samplePeriod)
{
    std::vector<model::Pose> poses;
    if (which == "default") {
        identification::IdentificationTrajectoryOptions o;
        o.samplePeriod = samplePeriod;
        for (const auto& t : identification::identificationTrajectories(o)) {
            poses.insert(poses.end(), t.poses.begin(), t.poses.end());
        }
        return poses;
    }
    const auto stride =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(samplePeriod / 0.01)));
    for (int k = 1; k <= 9; ++k) {
        const std::string path = which + "/trr" + std::to_string(k) + "_cart.txt";
        const CsvTable table = readCsv(path, 4);
        for (std::size_t r = 0; r < table.rows.size(); r += stride) {
            const auto& row = table.rows[r];
            poses.emplace_back(row[0], row[1], row[2], row[3]);
        }
    }
    return poses;
}

identification::StackingOptions stackingOptions(const Arguments& args)
{
    identification::StackingOptions o;
    o.downsample = static_cast<int>(args.integer("downsample", o.downsample));
    if (o.downsample < 1) {
        throw badInput("option --downsample: must be >= 1");
    }
    o.minSpeed = args.number("min-speed", o.minSpeed);
    if (!(o.minSpeed >= 0.0 && o.minSpeed < 1.0)) {
        throw badInput("option --min-speed: must be in [0, 1) m/s");
    }
    return o;
}

} // namespace

IdentificationData robotData(const Arguments& args)
{
    for (const char* regressorOnly : {"names", "rhs", "priority"}) {
        if (args.has(regressorOnly)) {
            throw badInput(std::string("option --") + regressorOnly + " needs --regressor");
        }
    }
    const bool exact = args.flag("exact");
    const auto dataPath = args.value("data");
    if (dataPath && (args.has("trajectories") || exact || args.has("twin"))) {
        throw badInput(
            "option --data: recorded data replace the trajectories, the twin and --exact");
    }
    if (exact && args.has("twin")) {
        throw badInput("option --exact: the description's own gravity, no twin (--twin)");
    }
    if (!exact && args.has("sample-period")) {
        throw badInput("option --sample-period: only with --exact (twin and recorded data use "
                       "every control tick)");
    }
    IdentificationData data;
    data.robot = loadRobotOption(args);
    const std::string which = args.valueOr("trajectories", "default");
    const double noise = args.number("noise", 0.0);
    if (!(noise >= 0.0)) {
        throw badInput("option --noise: must not be negative (N)");
    }
    const long seed = args.integer("seed", 1);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    for (const auto n : model::gravityParameterNames()) {
        data.names.emplace_back(n);
    }
    data.priority = identification::robotPriorityOrder(data.names);
    data.phi = Eigen::VectorXd(model::gravityParameters(data.robot->bodies));
    const std::string noiseText = noise > 0.0 ? ", with Gaussian force noise" : "";
    if (dataPath) {
        data.source = *dataPath;
        data.rhsSource = *dataPath;
        data.dataKind =
            "recorded run " + *dataPath + noiseText + ", friction of the description subtracted";
        recordedData(data, *dataPath, stackingOptions(args), noise, rng);
        return data;
    }
    if (!exact) {
        data.source = which == "default" ? std::string("the generated trajectories") : which;
        data.rhsSource = data.source;
        data.dataKind = "digital twin: friction protocol and the " +
            (which == "default" ? std::string("generated TRR trajectories")
                                : "trajectories of " + which) +
            ", measured q (encoders) and commanded tau" + noiseText;
        twinData(args, data, which, stackingOptions(args), noise, rng);
        return data;
    }
    const double samplePeriod = args.number("sample-period", 0.5);
    if (!(samplePeriod >= 0.01 && samplePeriod <= 10.0)) {
        throw badInput("option --sample-period: must be in [0.01, 10] s");
    }
    const std::vector<model::Pose> poses = trajectoryPoses(which, samplePeriod);
    data.source = which == "default" ? std::string("the generated trajectories") : which;
    data.rhsSource = data.source;
    data.dataKind = "model gravity K_G(q) Phi_G of the robot description over the " +
        (which == "default" ? std::string("generated TRR trajectories")
                            : "trajectories of " + which) +
        noiseText + " (no friction, no dynamics)";
    data.w.resize(model::kActuatorCount * static_cast<Eigen::Index>(poses.size()),
        model::kGravityParameterCount);
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const model::GravityRegressor kg = model::gravityRegressor(data.robot->geometry, poses[k]);
        if (!kg.allFinite()) {
            throw CliError(ExitCode::ComputationFailed,
                data.source + ": the gravity regressor is not finite at pose " +
                    std::to_string(k + 1) + " (a Type II singularity)");
        }
        data.w.middleRows(
            model::kActuatorCount * static_cast<Eigen::Index>(k), model::kActuatorCount) = kg;
    }
    Eigen::VectorXd t = data.w * *data.phi;
    std::normal_distribution<double> n(0.0, noise);
    for (Eigen::Index r = 0; noise > 0.0 && r < t.size(); ++r) {
        t(r) += n(rng);
    }
    data.t = t;
    return data;
}

} // namespace genu::cli::identify
