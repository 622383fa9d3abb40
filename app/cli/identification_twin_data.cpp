#include "app/cli/identification_data.hpp"

#include "app/cli/cli_error.hpp"
#include "app/cli/csv_table.hpp"
#include "app/cli/robot_option.hpp"
#include "core/identification/identification_trajectories.hpp"
#include "hardware/identification_runs.hpp"
#include "hardware/paper_experiment.hpp"

#include <iostream>
#include <string>

namespace genu::cli::identify {

namespace {

// The nine trajectories as pose sequences at 100 Hz: generated, or the lab's DIR/trrK_cart.txt.
std::vector<std::vector<model::Pose>> trajectorySet(const std::string& which, int repetitions)
{
    std::vector<std::vector<model::Pose>> set;
    if (which == "default") {
        identification::IdentificationTrajectoryOptions o;
        o.repetitions = repetitions;
        for (auto& t : identification::identificationTrajectories(o)) {
            set.push_back(std::move(t.poses));
        }
        return set;
    }
    for (int k = 1; k <= 9; ++k) {
        const std::string path = which + "/trr" + std::to_string(k) + "_cart.txt";
        const CsvTable table = readCsv(path, 4);
        std::vector<model::Pose> poses;
        for (const auto& row : table.rows) {
            poses.emplace_back(row[0], row[1], row[2], row[3]);
        }
        set.push_back(std::move(poses));
    }
    return set;
}

void append(identification::StackedData& all, const identification::StackedData& part)
{
    const Eigen::Index r0 = all.w.rows();
    all.w.conservativeResize(r0 + part.w.rows(), model::kGravityParameterCount);
    all.t.conservativeResize(r0 + part.t.size());
    all.w.bottomRows(part.w.rows()) = part.w;
    all.t.tail(part.t.size()) = part.t;
    all.samples += part.samples;
    all.samplesUsed += part.samplesUsed;
    all.samplesWithoutPose += part.samplesWithoutPose;
    all.samplesNearSingularity += part.samplesNearSingularity;
}

} // namespace

void addNoise(identification::RecordedRun& run, double sigma, std::mt19937_64& rng)
{
    if (sigma <= 0.0) {
        return;
    }
    std::normal_distribution<double> n(0.0, sigma);
    for (auto& s : run) {
        for (int i = 0; i < model::kActuatorCount; ++i) {
            s.tau[i] += n(rng);
        }
    }
}

void twinData(const Arguments& args, IdentificationData& data, const std::string& which,
    const identification::StackingOptions& stacking, double noise, std::mt19937_64& rng)
{
    const model::RobotDescription& believed = *data.robot;
    data.twin = args.value("twin") ? loadRobotFile(*args.value("twin"))
                                   : hardware::calibratedTwin(believed);
    const long repetitions = args.integer("repetitions", 1);
    if (repetitions < 1 || repetitions > 10) {
        throw badInput("option --repetitions: must be in 1..10");
    }
    hardware::SimRobotSettings settings;
    settings.truth = *data.twin;
    settings.integrator = hardware::SimIntegrator::Heun;
    const hardware::TrackingGains gains = hardware::identificationGains(believed);
    const auto failed = [&](const std::string& what, const std::exception& e) {
        return CliError(ExitCode::ComputationFailed, what + ": " + e.what());
    };

    std::array<model::Friction, model::kActuatorCount> friction = believed.friction;
    try {
        const hardware::FrictionProtocol protocol = hardware::frictionProtocol(believed);
        identification::RecordedRun run =
            hardware::runOnTwin(settings, believed, protocol.path, gains);
        addNoise(run, noise, rng);
        data.friction = identification::identifyFriction(believed.geometry,
            model::gravityParameters(believed.bodies), run, protocol.segments,
            protocol.path.pose.front(), stacking.velocityHalfWindow);
    } catch (const std::exception& e) {
        throw failed("the friction protocol on the twin", e);
    }
    for (std::size_t i = 0; i < friction.size(); ++i) {
        friction[i].coulomb = (*data.friction)[i].coulomb;
        friction[i].viscous = (*data.friction)[i].viscous;
    }
    // The trajectories are tracked with the friction just identified: the description's may be far
    // off (25 N against the calibrated twin's 5 N), and at a reversal next to CF1's singularity the
    // difference, fed forward, pushes the platform along its weakly held direction until the twin
    // loses the path (the lab's TRR8 at x = -0.2 m, psi = 10 deg).
    model::RobotDescription tracked = believed;
    tracked.friction = friction;

    const std::vector<std::vector<model::Pose>> set =
        trajectorySet(which, static_cast<int>(repetitions));
    identification::StackedData all;
    all.w.resize(0, model::kGravityParameterCount);
    for (std::size_t k = 0; k < set.size(); ++k) {
        const std::string name =
            "TRR" + std::to_string(k + 1) + (which == "default" ? "" : " (" + which + ")");
        if (set[k].empty()) {
            throw badInput(name + ": no poses");
        }
        try {
            const hardware::ReferencePath path =
                hardware::poseReference(believed.geometry, set[k], 0.01);
            identification::RecordedRun run = hardware::runOnTwin(settings, tracked, path, gains);
            const auto lost =
                std::find_if(run.begin(), run.end(), [](const identification::RecordedSample& s) {
                    return (s.flags & telemetry::kFlagFault) != 0u;
                });
            if (lost != run.end()) {
                std::cerr << name << ": the twin lost the path (tracking error above "
                          << 1000.0 * gains.trackingErrorMax << " mm) at t = " << lost->t
                          << " s; the rest of this trajectory is left out\n";
            }
            addNoise(run, noise, rng);
            append(all,
                identification::stackGravityData(believed.geometry, believed.limits, run, friction,
                    believed.drives, path.pose.front(), stacking));
        } catch (const std::exception& e) {
            throw failed(name + " on the twin", e);
        }
    }
    data.w = all.w;
    data.t = all.t;
    data.stacked = std::move(all);
}

} // namespace genu::cli::identify
