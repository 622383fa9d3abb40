#include "app/cli/identification_data.hpp"

#include "app/cli/cli_error.hpp"
#include "app/cli/csv_table.hpp"
#include "core/identification/base_parameters.hpp"

#include <algorithm>
#include <string>

namespace genu::cli::identify {

namespace {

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

} // namespace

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

} // namespace genu::cli::identify
