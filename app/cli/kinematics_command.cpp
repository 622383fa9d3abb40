// genu-cli kinematics: inverse or forward kinematics of a whole CSV file (design/cli.md,
// "kinematics").
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/cli/csv_table.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/robot_option.hpp"
#include "core/model/actuator_jacobian.hpp"
#include "core/model/forward_kinematics.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/singularity.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

namespace genu::cli {

namespace {

constexpr const char* kHeader =
    "q13,q23,q33,q42,xm,zm,theta,psi,det_jacobian,ots12,ots13,ots14,ots23,ots24,ots34";
// Rows named one by one on stderr when forward kinematics fails; the rest are counted.
constexpr int kNamedFailuresMax = 20;

// Full double precision: 17 significant digits read back to the same value.
void appendNumber(std::string& out, double v)
{
    char text[32];
    if (std::isnan(v)) {
        out += "NaN";
        return;
    }
    std::snprintf(text, sizeof text, "%.17g", v);
    out += text;
}

void appendRow(std::string& out, const model::ActuatorVector& q, const model::Pose& x,
    const model::SingularityIndices* s)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double values[15];
    for (int i = 0; i < 4; ++i) {
        values[i] = q[i];
        values[4 + i] = x[i];
    }
    values[8] = s != nullptr ? s->determinant : nan;
    for (std::size_t p = 0; p < 6; ++p) {
        values[9 + p] = s != nullptr ? s->otsAngles[p] * 180.0 / M_PI : nan;
    }
    for (int i = 0; i < 15; ++i) {
        if (i > 0) {
            out += ',';
        }
        appendNumber(out, values[i]);
    }
    out += '\n';
}

int runKinematics(const Arguments& arguments)
{
    arguments.required("from");
    const std::string from = arguments.choice("from", {"qind", "pose"}, "");
    const std::string input = arguments.required("input");
    const model::RobotDescription robot = loadRobotOption(arguments);
    const CsvTable table = readCsv(input, 4);
    const model::Geometry& g = robot.geometry;

    std::unique_ptr<OutputFile> file;
    if (const std::optional<std::string> output = arguments.value("output")) {
        file = std::make_unique<OutputFile>(*output);
    }
    std::string out = std::string(kHeader) + "\n";
    out.reserve(table.rows.size() * 300 + out.size());
    model::Pose warmStart = robot.homePose;
    int failures = 0;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const std::vector<double>& row = table.rows[r];
        const Eigen::Vector4d values(row[0], row[1], row[2], row[3]);
        if (from == "pose") {
            const model::SingularityIndices s = model::singularityIndices(g, robot.limits, values);
            appendRow(out, model::actuatorLengths(g, values), values, &s);
            continue;
        }
        const model::ForwardKinematicsResult fk = model::forwardKinematics(g, values, warmStart);
        if (!fk.converged) {
            if (failures < kNamedFailuresMax) {
                std::cerr << "genu-cli kinematics: " << input << ":" << table.lineNumbers[r]
                          << ": forward kinematics failed: " << model::statusText(fk.status)
                          << "\n";
            }
            ++failures;
            appendRow(out, values, fk.pose, nullptr);
            continue;
        }
        warmStart = fk.pose;
        const model::SingularityIndices s = model::singularityIndices(g, robot.limits, fk.pose);
        appendRow(out, values, fk.pose, &s);
    }
    if (file) {
        file->stream() << out;
        file->commit();
    } else {
        std::cout << out;
    }
    if (failures > 0) {
        if (failures > kNamedFailuresMax) {
            std::cerr << "genu-cli kinematics: ... and " << failures - kNamedFailuresMax
                      << " more rows\n";
        }
        std::cerr << "genu-cli kinematics: forward kinematics failed on " << failures << " of "
                  << table.rows.size() << " rows (written as NaN)\n";
        return static_cast<int>(ExitCode::ComputationFailed);
    }
    return 0;
}

} // namespace

Command kinematicsCommand()
{
    return {{"kinematics",
                "inverse or forward kinematics of a CSV file, with det J and the OTS angles (CSV)",
                {{"from", "qind|pose",
                     "what the input columns are: q13,q23,q33,q42 (m) or xm,zm,theta,psi (m, rad)"},
                    {"input", "FILE", "CSV, 4 columns, optional header, '#' comments"},
                    {"output", "FILE", "output CSV (default: stdout)"}, robotOptionSpec()}},
        runKinematics};
}

} // namespace genu::cli
