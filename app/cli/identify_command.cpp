// genu-cli identify: offline identification (design/cli.md "identify", algorithms.md steps 1-6).
// Two forms: `--regressor FILE --names ...`, the base parameters of any stacked regressor (with a
// right-hand side --rhs also their values and the relevant parameters); and the robot form. The
// robot form's data: by default the digital twin runs the friction protocol and the nine generated
// TRR trajectories (or, with --trajectories DIR, the lab's); --data FILE takes a recorded run
// (t, q13 q23 q33 q42, tau1..tau4 [, flags]); --exact takes the description's own gravity
// K_G(q) Phi_G at the trajectory poses (exact data, no twin).
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/cli/csv_table.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/robot_option.hpp"

#include "core/identification/base_parameters.hpp"
#include "core/identification/friction_identification.hpp"
#include "core/identification/identification_data.hpp"
#include "core/identification/identification_trajectories.hpp"
#include "core/identification/relevant_parameters.hpp"
#include "core/json/json_writer.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/telemetry/sample.hpp"
#include "hardware/identification_runs.hpp"
#include "hardware/paper_experiment.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace genu::cli {

namespace {

using identification::BaseParameterSet;

// Splits a comma-separated list of names; every name non-empty and unique.
std::vector<std::string> parseNames(const std::string& option, const std::string& text)
{
    std::vector<std::string> names;
    std::string current;
    auto finish = [&] {
        const auto first = current.find_first_not_of(" \t");
        const auto last = current.find_last_not_of(" \t");
        const std::string name =
            first == std::string::npos ? std::string() : current.substr(first, last - first + 1);
        if (name.empty()) {
            throw badInput(
                "option --" + option + ": name " + std::to_string(names.size() + 1) + " is empty");
        }
        if (std::find(names.begin(), names.end(), name) != names.end()) {
            throw badInput("option --" + option + ": the name '" + name + "' appears twice");
        }
        names.push_back(name);
        current.clear();
    };
    for (const char c : text) {
        if (c == ',') {
            finish();
        } else {
            current += c;
        }
    }
    finish();
    return names;
}

std::vector<int> priorityOrder(const Arguments& args, const std::vector<std::string>& names)
{
    const auto text = args.value("priority");
    if (!text) {
        std::vector<int> order;
        for (std::size_t k = 0; k < names.size(); ++k) {
            order.push_back(static_cast<int>(k));
        }
        return order;
    }
    if (*text == "robot") {
        try {
            return identification::robotPriorityOrder(names);
        } catch (const std::invalid_argument& e) {
            throw badInput(std::string("option --priority robot: ") + e.what());
        }
    }
    const std::vector<std::string> given = parseNames("priority", *text);
    if (given.size() != names.size()) {
        throw badInput("option --priority: " + std::to_string(given.size()) + " names for " +
            std::to_string(names.size()) + " parameters (every parameter once, or 'robot')");
    }
    std::vector<int> order;
    for (const std::string& name : given) {
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) {
            throw badInput("option --priority: '" + name + "' is not one of the parameter names");
        }
        order.push_back(static_cast<int>(it - names.begin()));
    }
    return order;
}

void writeTerms(json::JsonWriter& w, const identification::BaseParameter& p,
    const std::vector<std::string>& names)
{
    w.key("leading").value(names[static_cast<std::size_t>(p.leading)]);
    w.key("expression").value(identification::formatExpression(p.terms, names));
    w.key("terms").beginArray();
    for (const auto& t : p.terms) {
        w.beginObject();
        w.key("parameter").value(names[static_cast<std::size_t>(t.parameter)]);
        w.key("coefficient").value(t.coefficient);
        w.endObject();
    }
    w.endArray();
}

std::string baseName(std::size_t j) { return "B" + std::to_string(j + 1); }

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

IdentificationData regressorData(const Arguments& args, const std::string& regressorPath)
{
    for (const char* robotOnly : {"robot", "trajectories", "noise", "seed", "sample-period",
             "write-robot", "data", "exact", "twin", "repetitions", "downsample", "min-speed"}) {
        if (args.has(robotOnly)) {
            throw badInput(std::string("option --") + robotOnly +
                " is for the robot form, not with --regressor");
        }
    }
    IdentificationData data;
    data.source = regressorPath;
    data.dataKind = "regressor file";
    const CsvTable table = readCsv(regressorPath, 0);
    if (table.rows.empty()) {
        throw badInput(regressorPath + ": no data rows");
    }
    const std::size_t columns = table.rows.front().size();
    if (const auto given = args.value("names")) {
        data.names = parseNames("names", *given);
    } else if (!table.header.empty()) {
        data.names = table.header;
    } else {
        throw badInput("missing option --names (or a header line in " + regressorPath + ")");
    }
    if (data.names.size() != columns) {
        throw badInput(regressorPath + ":" + std::to_string(table.lineNumbers.front()) +
            ": the regressor has " + std::to_string(columns) + " columns but --names gives " +
            std::to_string(data.names.size()) + " names");
    }
    data.w.resize(static_cast<Eigen::Index>(table.rows.size()), static_cast<Eigen::Index>(columns));
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        for (std::size_t c = 0; c < columns; ++c) {
            data.w(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = table.rows[r][c];
        }
    }
    data.priority = priorityOrder(args, data.names);
    if (const auto rhsPath = args.value("rhs")) {
        const CsvTable rhs = readCsv(*rhsPath, 1);
        if (rhs.rows.size() != table.rows.size()) {
            throw badInput(*rhsPath + ": " + std::to_string(rhs.rows.size()) +
                " rows for a regressor of " + std::to_string(table.rows.size()) + " rows (" +
                regressorPath + ")");
        }
        Eigen::VectorXd t(static_cast<Eigen::Index>(rhs.rows.size()));
        for (std::size_t r = 0; r < rhs.rows.size(); ++r) {
            t(static_cast<Eigen::Index>(r)) = rhs.rows[r][0];
        }
        data.t = t;
        data.rhsSource = *rhsPath;
    }
    return data;
}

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

// A recorded run: t, q13, q23, q33, q42, tau1..tau4 and optionally the SampleFlag bits.
identification::RecordedRun readRecordedRun(const std::string& path)
{
    const CsvTable table = readCsv(path, 0);
    if (table.rows.empty()) {
        throw badInput(path + ": no data rows");
    }
    const std::size_t columns = table.rows.front().size();
    if (columns != 9 && columns != 10) {
        throw badInput(path + ":" + std::to_string(table.lineNumbers.front()) + ": " +
            std::to_string(columns) +
            " columns; a recorded run has 9 (t, q13, q23, q33, q42, tau1..tau4) or 10 (and flags)");
    }
    identification::RecordedRun run;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const auto& row = table.rows[r];
        identification::RecordedSample s;
        s.t = row[0];
        if (r > 0 && !(s.t > run.back().t)) {
            throw badInput(
                path + ":" + std::to_string(table.lineNumbers[r]) + ":1: time does not increase");
        }
        for (int i = 0; i < model::kActuatorCount; ++i) {
            s.q[i] = row[static_cast<std::size_t>(1 + i)];
            s.tau[i] = row[static_cast<std::size_t>(5 + i)];
        }
        if (columns == 10) {
            if (row[9] < 0.0 || row[9] != std::floor(row[9])) {
                throw badInput(path + ":" + std::to_string(table.lineNumbers[r]) +
                    ":10: flags must be a whole number >= 0");
            }
            s.flags = static_cast<std::uint32_t>(row[9]);
        }
        run.push_back(s);
    }
    return run;
}

// The twin's runs: the friction protocol, then every trajectory; T and W_G stacked with the
// friction identified from the protocol.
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

void recordedData(IdentificationData& data, const std::string& path,
    const identification::StackingOptions& stacking, double noise, std::mt19937_64& rng)
{
    identification::RecordedRun run = readRecordedRun(path);
    addNoise(run, noise, rng);
    const model::RobotDescription& d = *data.robot;
    try {
        data.stacked = identification::stackGravityData(
            d.geometry, d.limits, run, d.friction, d.drives, d.homePose, stacking);
    } catch (const std::invalid_argument& e) {
        throw badInput(path + ": " + e.what());
    }
    data.w = data.stacked->w;
    data.t = data.stacked->t;
}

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

void writeParameter(json::JsonWriter& out, const std::string& name,
    const identification::BaseParameter& p, const IdentificationData& data,
    const std::optional<identification::LeastSquaresEstimate>& fit, Eigen::Index k)
{
    out.beginObject();
    out.key("name").value(name);
    writeTerms(out, p, data.names);
    if (fit) {
        out.key("value").value(fit->values(k));
        out.key("standard_deviation").value(fit->standardDeviations(k));
    }
    if (data.phi) {
        double v = 0.0;
        for (const auto& term : p.terms) {
            v += term.coefficient * (*data.phi)(term.parameter);
        }
        out.key("description_value").value(v);
    }
    out.endObject();
}

constexpr double kCoulombShare = 0.02;
constexpr double kViscousShare = 0.2;

// The description with the identified relevant set (name = expression, identified values) and
// friction (with the uncertainty the leg-mass band carries).
void writeRobot(const std::string& path, model::RobotDescription robot,
    const BaseParameterSet& base, const identification::RelevantSelection& selection,
    const identification::LeastSquaresEstimate& fit, const std::vector<std::string>& names,
    const std::optional<std::array<identification::FrictionFit, model::kActuatorCount>>& friction)
{
    if (friction) {
        for (std::size_t i = 0; i < robot.friction.size(); ++i) {
            const identification::FrictionFit& fitted = (*friction)[i];
            model::Friction& f = robot.friction[i];
            f.coulomb = fitted.coulomb;
            f.viscous = fitted.viscous;
            // The fit's standard deviations see only the noise of thousands of samples (hundredths
            // of a newton); on twins whose masses are 20-30 % off the description the fitted
            // viscous term is off by up to a fifth and the Coulomb by a few tenths of a percent
            // (docs/leg-mass.md). The leg-mass band carries what the fit can vouch for, not less.
            f.coulombUncertainty =
                std::max(fitted.coulombStandardDeviation, kCoulombShare * std::abs(fitted.coulomb));
            f.viscousUncertainty =
                std::max(fitted.viscousStandardDeviation, kViscousShare * std::abs(fitted.viscous));
        }
    }
    robot.relevantParameters.clear();
    for (std::size_t k = 0; k < selection.relevant.size(); ++k) {
        const auto& p = base.parameters[static_cast<std::size_t>(selection.relevant[k])];
        model::RelevantParameter r;
        r.name = identification::formatExpression(p.terms, names);
        r.leading = p.leading;
        r.terms = p.terms;
        r.hasIdentifiedValue = true;
        r.identifiedValue = fit.values(static_cast<Eigen::Index>(k));
        robot.relevantParameters.push_back(std::move(r));
    }
    OutputFile file(path);
    file.stream() << model::robotDescriptionToJson(robot);
    file.commit();
}

int runIdentify(const Arguments& args)
{
    const double thresholdPercent = args.number("threshold", 95.0);
    if (!(thresholdPercent > 0.0 && thresholdPercent <= 100.0)) {
        throw badInput("option --threshold: must be in (0, 100] %");
    }
    identification::BaseParameterOptions options;
    options.nullColumnTolerance = args.number("null-tolerance", options.nullColumnTolerance);
    options.rankTolerance = args.number("rank-tolerance", options.rankTolerance);
    for (const auto& [name, value] : {std::pair{"null-tolerance", options.nullColumnTolerance},
             std::pair{"rank-tolerance", options.rankTolerance}}) {
        if (!(value > 0.0 && value < 1.0)) {
            throw badInput(std::string("option --") + name + ": must be in (0, 1)");
        }
    }
    const auto regressorPath = args.value("regressor");
    const IdentificationData data =
        regressorPath ? regressorData(args, *regressorPath) : robotData(args);
    const Eigen::MatrixXd& w = data.w;
    const std::vector<std::string>& names = data.names;

    BaseParameterSet base;
    try {
        base = identification::identifyBaseParameters(w, data.priority, options);
    } catch (const std::invalid_argument& e) {
        throw badInput(data.source + ": " + e.what());
    } catch (const std::runtime_error& e) {
        throw CliError(ExitCode::ComputationFailed, data.source + ": " + e.what());
    }

    std::optional<identification::LeastSquaresEstimate> baseFit;
    std::optional<identification::RelevantSelection> selection;
    std::optional<identification::LeastSquaresEstimate> relevantFit;
    if (data.t) {
        try {
            baseFit = identification::estimateLeastSquares(base.baseRegressor, *data.t);
            selection = identification::selectRelevantParameters(
                base.baseRegressor, baseFit->values, thresholdPercent / 100.0);
            Eigen::MatrixXd wRel(w.rows(), static_cast<Eigen::Index>(selection->relevant.size()));
            for (std::size_t k = 0; k < selection->relevant.size(); ++k) {
                wRel.col(static_cast<Eigen::Index>(k)) =
                    base.baseRegressor.col(selection->relevant[k]);
            }
            relevantFit = identification::estimateLeastSquares(wRel, *data.t);
        } catch (const std::invalid_argument& e) {
            throw badInput(data.rhsSource + ": " + e.what());
        }
    }

    json::JsonWriter out;
    out.beginObject();
    out.key("data").value(data.dataKind);
    out.key("n_parameters").value(base.parameterCount);
    out.key("parameter_names").beginArray();
    for (const std::string& n : names) {
        out.value(n);
    }
    out.endArray();
    out.key("null_parameters").beginArray();
    for (const int c : base.nullParameters) {
        out.value(names[static_cast<std::size_t>(c)]);
    }
    out.endArray();
    out.key("n_nonnull").value(base.nonNullParameters.size());
    out.key("n_rows").value(static_cast<long long>(w.rows()));
    if (data.stacked) {
        out.key("samples").value(static_cast<long long>(data.stacked->samples));
        out.key("samples_used").value(static_cast<long long>(data.stacked->samplesUsed));
        out.key("samples_near_singularity")
            .value(static_cast<long long>(
                data.stacked->samplesNearSingularity + data.stacked->samplesWithoutPose));
    }
    if (data.friction) {
        out.key("friction").beginArray();
        for (std::size_t i = 0; i < data.friction->size(); ++i) {
            const identification::FrictionFit& f = (*data.friction)[i];
            out.beginObject();
            out.key("actuator").value(static_cast<long long>(i + 1));
            out.key("coulomb").value(f.coulomb);
            out.key("coulomb_sd").value(f.coulombStandardDeviation);
            out.key("viscous").value(f.viscous);
            out.key("viscous_sd").value(f.viscousStandardDeviation);
            out.key("offset").value(f.offset);
            out.key("residual_rms").value(f.residualRms);
            out.key("samples").value(static_cast<long long>(f.samples));
            if (data.twin) {
                out.key("twin_coulomb").value(data.twin->friction[i].coulomb);
                out.key("twin_viscous").value(data.twin->friction[i].viscous);
            }
            out.endObject();
        }
        out.endArray();
    }
    out.key("rank").value(base.rank);
    out.key("cond_full").value(base.conditionFull);
    out.key("cond_base").value(base.conditionBase);
    out.key("null_tolerance").value(options.nullColumnTolerance);
    out.key("rank_tolerance").value(options.rankTolerance);
    out.key("base").beginArray();
    for (std::size_t j = 0; j < base.parameters.size(); ++j) {
        writeParameter(
            out, baseName(j), base.parameters[j], data, baseFit, static_cast<Eigen::Index>(j));
    }
    out.endArray();
    if (selection) {
        out.key("threshold_percent").value(thresholdPercent);
        out.key("influence").beginArray();
        for (const auto& p : selection->ranking) {
            out.value(100.0 * p.influence);
        }
        out.endArray();
        out.key("ranking").beginArray();
        for (const auto& p : selection->ranking) {
            out.beginObject();
            out.key("name").value(baseName(static_cast<std::size_t>(p.base)));
            out.key("contribution").value(p.contribution);
            out.key("share_percent").value(100.0 * p.share);
            out.key("cumulative_percent").value(100.0 * p.cumulativeShare);
            out.key("influence_percent").value(100.0 * p.influence);
            out.key("cond").value(p.condition);
            out.endObject();
        }
        out.endArray();
        out.key("relevant").beginArray();
        for (std::size_t k = 0; k < selection->relevant.size(); ++k) {
            const auto j = static_cast<std::size_t>(selection->relevant[k]);
            writeParameter(out, baseName(j), base.parameters[j], data, relevantFit,
                static_cast<Eigen::Index>(k));
        }
        out.endArray();
        out.key("relevant_influence_percent").value(100.0 * selection->influence);
        out.key("cond_relevant").value(relevantFit->condition);
        out.key("residual_rms").value(relevantFit->residualRms);
        out.key("residual_rms_base").value(baseFit->residualRms);
    }
    out.endObject();
    if (const auto robotPath = args.value("write-robot")) {
        // The controllers' reduced model takes at most telemetry::kMaxEstimated relevant
        // parameters: a larger set is cut to its leading ones by contribution and refitted.
        identification::RelevantSelection written = *selection;
        identification::LeastSquaresEstimate writtenFit = *relevantFit;
        if (written.relevant.size() > static_cast<std::size_t>(telemetry::kMaxEstimated)) {
            written.relevant.resize(static_cast<std::size_t>(telemetry::kMaxEstimated));
            Eigen::MatrixXd wCut(w.rows(), telemetry::kMaxEstimated);
            for (std::size_t k = 0; k < written.relevant.size(); ++k) {
                wCut.col(static_cast<Eigen::Index>(k)) =
                    base.baseRegressor.col(written.relevant[k]);
            }
            writtenFit = identification::estimateLeastSquares(wCut, *data.t);
            std::cerr << "identify: " << selection->relevant.size()
                      << " relevant parameters; the description gets the leading "
                      << telemetry::kMaxEstimated << " (the controllers' most), refitted\n";
        }
        writeRobot(*robotPath, *data.robot, base, written, writtenFit, names, data.friction);
    }
    std::cout << out.str() << "\n";
    return 0;
}

} // namespace

Command identifyCommand()
{
    return {
        {"identify",
            "offline identification: base and relevant parameters (the robot's, or of any stacked "
            "regressor)",
            {
                robotOptionSpec(),
                {"trajectories", "DIR|default",
                    "robot form: the nine trajectories run on the twin, generated (default) or the "
                    "lab's DIR/trrK_cart.txt"},
                {"twin", "FILE",
                    "robot form: the twin's own (true) description (default: the description with "
                    "the calibrated friction of `experiment`)"},
                {"repetitions", "N",
                    "robot form: forth-and-back runs of each generated trajectory on the twin "
                    "(default 1)"},
                {"data", "FILE",
                    "robot form: a recorded run instead of the twin: "
                    "t,q13,q23,q33,q42,tau1,tau2,tau3,tau4[,flags]"},
                {"downsample", "N", "twin or recorded data: every N-th sample (default 2)"},
                {"min-speed", "M/S",
                    "twin or recorded data: rows of actuators slower than this are left out "
                    "(default 0.003)"},
                {"exact", "",
                    "robot form: the description's own gravity K_G(q) Phi_G at the trajectory "
                    "poses (exact data, no twin)"},
                {"sample-period", "S",
                    "with --exact: one pose every S seconds of the trajectories (default 0.5)"},
                {"noise", "SIGMA",
                    "robot form: Gaussian noise on the recorded forces (N, default 0)"},
                {"seed", "N", "robot form: seed of the noise (default 1)"},
                {"write-robot", "FILE",
                    "robot form: write the description with the identified relevant set (and "
                    "friction) to FILE"},
                {"regressor", "FILE",
                    "stacked regressor W as CSV, one row per equation, one column per parameter"},
                {"names", "a,b,...",
                    "the parameter name of each column (default: the file's header line)"},
                {"priority", "robot|a,b,...",
                    "order in which columns are offered as leading (default: the order of the "
                    "names; "
                    "robot: algorithms.md's order of the 36 gravitational parameters)"},
                {"rhs", "FILE",
                    "right-hand side T (one column, one row per regressor row): base values, "
                    "relevant set, residual"},
                {"threshold", "PERCENT",
                    "cumulative contribution the relevant set must reach (default 95)"},
                {"null-tolerance", "X",
                    "a column is null below X times the largest column norm (default 1e-10)"},
                {"rank-tolerance", "X",
                    "singular values below X times the largest do not count (default 1e-9)"},
                {"json", "", "JSON output (the default and only format)"},
            }},
        runIdentify};
}

} // namespace genu::cli
