// genu-cli identify: offline identification (design/cli.md "identify", algorithms.md steps 1-6).
// Two forms: `--regressor FILE --names ...`, the base parameters of any stacked regressor (with a
// right-hand side --rhs also their values and the relevant parameters); and the robot form. The
// robot form's data: by default the digital twin runs the friction protocol and the nine generated
// TRR trajectories (or, with --trajectories DIR, the lab's); --data FILE takes a recorded run
// (t, q13 q23 q33 q42, tau1..tau4 [, flags]); --exact takes the description's own gravity
// K_G(q) Phi_G at the trajectory poses (exact data, no twin).
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/cli/identification_data.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/robot_option.hpp"

#include "core/identification/base_parameters.hpp"
#include "core/identification/relevant_parameters.hpp"
#include "core/json/json_writer.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/telemetry/sample.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace genu::cli {

namespace {

using identification::BaseParameterSet;
using identify::IdentificationData;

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

constexpr double kCoulombShare = 0.005;
constexpr double kViscousShare = 0.05;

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
            // viscous term is off by up to 3 % and the Coulomb by 0.15 % (six twins,
            // docs/leg-mass.md): the leg-mass band carries about twice that, never less.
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
        regressorPath ? identify::regressorData(args, *regressorPath) : identify::robotData(args);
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
