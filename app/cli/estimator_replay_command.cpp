// genu-cli estimator-replay: runs WLS (Algorithm 1) or RLS (Algorithm 2) over a recorded stream of
// control ticks, exactly as the controller would (design/cli.md, "estimator-replay").
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/cli/csv_table.hpp"
#include "app/cli/output_file.hpp"

#include "core/control/estimator_replay.hpp"
#include "core/json/json_writer.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

namespace genu::cli {

namespace {

// t, e1..e4, qd1..qd4, tauE1..tauE4, then K_E row-major (4 x EP).
constexpr std::size_t kFixedColumns = 13;

const std::vector<std::string> kWlsOptions = {"S", "et", "ct", "nt", "qpt"};
const std::vector<std::string> kRlsOptions = {"lambda", "vt", "v", "sigma0"};

double nonNegative(const Arguments& args, const std::string& name, double fallback)
{
    const double v = args.number(name, fallback);
    if (v < 0.0) {
        throw badInput("option --" + name + ": must be >= 0, got " + args.valueOr(name, ""));
    }
    return v;
}

double positive(const Arguments& args, const std::string& name, double fallback)
{
    const double v = args.number(name, fallback);
    if (!(v > 0.0)) {
        throw badInput("option --" + name + ": must be > 0, got " + args.valueOr(name, ""));
    }
    return v;
}

std::unique_ptr<control::Estimator> makeEstimator(
    const Arguments& args, const std::string& method, const Eigen::VectorXd& theta0)
{
    const int ep = static_cast<int>(theta0.size());
    const std::vector<std::string>& foreign = method == "wls" ? kRlsOptions : kWlsOptions;
    for (const std::string& name : foreign) {
        if (args.has(name)) {
            throw badInput("option --" + name + ": does not apply to --method " + method);
        }
    }
    control::ReplayEstimatorSettings settings;
    if (method == "wls") {
        settings.kind = control::EstimatorKind::WindowLeastSquares;
        control::WindowLeastSquaresOptions& o = settings.windowLeastSquares;
        const long s = args.integer("S", o.windowSize);
        if (s < ep || s > 10000000) {
            throw badInput("option --S: the window size must be a whole number from EP (" +
                std::to_string(ep) + ") to 10000000, got " + args.valueOr("S", ""));
        }
        o.windowSize = static_cast<int>(s);
        o.errorThreshold = nonNegative(args, "et", o.errorThreshold);
        o.convergenceThreshold = nonNegative(args, "ct", o.convergenceThreshold);
        o.conditionThreshold = args.number("nt", o.conditionThreshold);
        if (o.conditionThreshold < 1.0) {
            throw badInput("option --nt: the condition number threshold must be >= 1, got " +
                args.valueOr("nt", ""));
        }
        o.velocityThreshold = nonNegative(args, "qpt", o.velocityThreshold);
    } else {
        settings.kind = control::EstimatorKind::RecursiveLeastSquares;
        control::RecursiveLeastSquaresOptions& o = settings.recursiveLeastSquares;
        o.forgettingFactor = args.number("lambda", o.forgettingFactor);
        if (!(o.forgettingFactor > 0.0 && o.forgettingFactor <= 1.0)) {
            throw badInput("option --lambda: the forgetting factor must be in (0, 1], got " +
                args.valueOr("lambda", ""));
        }
        o.varianceThreshold = nonNegative(args, "vt", o.varianceThreshold);
        o.noiseCovariance = positive(args, "v", 0.01) * Eigen::Matrix4d::Identity();
        o.initialCovariance = positive(args, "sigma0", 1e-5) * Eigen::MatrixXd::Identity(ep, ep);
    }
    try {
        return control::makeReplayEstimator(settings, theta0);
    } catch (const std::invalid_argument& e) {
        throw badInput(e.what());
    }
}

int runEstimatorReplay(const Arguments& args)
{
    const std::string method = args.choice("method", {"wls", "rls"}, "");
    const std::string input = args.required("input");
    const CsvTable table = readCsv(input, 0);
    if (table.rows.empty()) {
        throw badInput(input + ": no data rows");
    }
    const std::size_t columns = table.rows.front().size();
    if (columns < kFixedColumns + 4 || (columns - kFixedColumns) % 4 != 0) {
        throw badInput(input + ":" + std::to_string(table.lineNumbers.front()) + ": " +
            std::to_string(columns) +
            " columns; expected 13 + 4 EP (t, e1..e4, qd1..qd4, tauE1..tauE4, K_E row-major)");
    }
    const auto ep = static_cast<int>((columns - kFixedColumns) / 4);
    if (ep > control::kMaxEstimatedParameters) {
        throw badInput(input + ":" + std::to_string(table.lineNumbers.front()) + ": " +
            std::to_string(columns) + " columns give EP = " + std::to_string(ep) + "; at most " +
            std::to_string(control::kMaxEstimatedParameters) + " parameters are estimated");
    }
    Eigen::VectorXd theta0 = Eigen::VectorXd::Zero(ep);
    if (const auto given = args.numbers("theta0", ep)) {
        theta0 = Eigen::Map<const Eigen::VectorXd>(given->data(), ep);
    }
    const std::unique_ptr<control::Estimator> estimator = makeEstimator(args, method, theta0);

    std::unique_ptr<OutputFile> file;
    if (const auto path = args.value("output")) {
        file = std::make_unique<OutputFile>(*path);
    }
    std::ostream& out = file ? file->stream() : std::cout;
    out << std::setprecision(17) << "t";
    for (int j = 1; j <= ep; ++j) {
        out << ",theta" << j;
    }
    out << "\n";
    control::replayEstimator(
        *estimator, table.rows.size(),
        [&](std::size_t k, control::EstimatorInput& in) {
            const std::vector<double>& row = table.rows[k];
            in.e = Eigen::Map<const Eigen::Vector4d>(row.data() + 1);
            in.q_dot = Eigen::Map<const Eigen::Vector4d>(row.data() + 5);
            in.tau_E = Eigen::Map<const Eigen::Vector4d>(row.data() + 9);
            for (int r = 0; r < 4; ++r) {
                for (int c = 0; c < ep; ++c) {
                    in.K_E(r, c) = row[kFixedColumns + static_cast<std::size_t>(r * ep + c)];
                }
            }
            return row[0];
        },
        [&](std::size_t, double t, const control::Estimator& e) {
            out << t;
            for (Eigen::Index j = 0; j < ep; ++j) {
                out << "," << e.estimate()[j];
            }
            out << "\n";
        });
    if (file) {
        file->commit();
        const control::EstimatorCounters counters = estimator->counters();
        json::JsonWriter w;
        w.beginObject();
        w.key("method").value(method);
        w.key("rows").value(table.rows.size());
        w.key("parameters").value(ep);
        w.key("theta").vector(Eigen::VectorXd(estimator->estimate()));
        const control::ParameterVector sigma = estimator->uncertainty();
        if (sigma.size() > 0) {
            w.key("sigma").vector(Eigen::VectorXd(sigma));
        }
        w.key("accepted").value(static_cast<long long>(counters.accepted));
        w.key("rejected").value(static_cast<long long>(counters.rejected));
        w.key("solves").value(static_cast<long long>(counters.solves));
        w.key("output").value(*args.value("output"));
        w.endObject();
        std::cout << w.str() << "\n";
    } else {
        out.flush();
    }
    return 0;
}

} // namespace

Command estimatorReplayCommand()
{
    return {
        {"estimator-replay",
            "replay WLS or RLS over recorded control ticks (CSV: t, e1..e4, qd1..qd4, "
            "tauE1..tauE4, K_E)",
            {
                {"method", "wls|rls", "the estimator (algorithms.md)"},
                {"input", "FILE",
                    "one row per tick: t, e1..e4, qd1..qd4, tauE1..tauE4, K11..K1EP, ..., "
                    "K41..K4EP"},
                {"output", "FILE",
                    "CSV t,theta1..thetaEP (17 significant digits); default: stdout, and a JSON "
                    "summary on stdout when given"},
                {"theta0", "v1,...", "initial estimate, EP values (default 0)"},
                {"S", "N", "WLS window size (400)"},
                {"et", "X", "WLS error threshold, m (0.001)"},
                {"ct", "X", "WLS convergence threshold (0.001)"},
                {"nt", "X", "WLS condition number threshold (400)"},
                {"qpt", "X", "WLS velocity threshold, m/s (0.001)"},
                {"lambda", "X", "RLS forgetting factor in (0, 1] (0.999)"},
                {"vt", "X", "RLS variance threshold (0.001)"},
                {"v", "X", "RLS noise covariance V = v I4 (0.01)"},
                {"sigma0", "X", "RLS initial covariance Sigma0 = sigma0 I (1e-5)"},
            }},
        runEstimatorReplay};
}

} // namespace genu::cli
