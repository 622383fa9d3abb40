// genu-cli identify: offline identification (design/cli.md "identify"). This file holds the
// `--regressor FILE --names ...` form: base parameters of any stacked regressor, and with a
// right-hand side (--rhs) their least-squares values and the relevant parameters.
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/cli/csv_table.hpp"

#include "core/identification/base_parameters.hpp"
#include "core/identification/relevant_parameters.hpp"
#include "core/json/json_writer.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <iostream>
#include <optional>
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
        const std::string name = first == std::string::npos ? std::string() : current.substr(first, last - first + 1);
        if (name.empty()) {
            throw badInput("option --" + option + ": name " + std::to_string(names.size() + 1) + " is empty");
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
        throw badInput("option --priority: " + std::to_string(given.size()) + " names for " + std::to_string(names.size()) +
                       " parameters (every parameter once, or 'robot')");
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

void writeTerms(json::JsonWriter& w, const identification::BaseParameter& p, const std::vector<std::string>& names)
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

int runIdentify(const Arguments& args)
{
    const auto regressorPath = args.value("regressor");
    if (!regressorPath) {
        throw badInput("missing option --regressor: this version identifies a stacked regressor given as a file "
                       "(genu-cli identify --regressor FILE --names a,b,...)");
    }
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

    const CsvTable table = readCsv(*regressorPath, 0);
    if (table.rows.empty()) {
        throw badInput(*regressorPath + ": no data rows");
    }
    const std::size_t columns = table.rows.front().size();
    std::vector<std::string> names;
    if (const auto given = args.value("names")) {
        names = parseNames("names", *given);
    } else if (!table.header.empty()) {
        names = table.header;
    } else {
        throw badInput("missing option --names (or a header line in " + *regressorPath + ")");
    }
    if (names.size() != columns) {
        throw badInput(*regressorPath + ":" + std::to_string(table.lineNumbers.front()) + ": the regressor has " +
                       std::to_string(columns) + " columns but --names gives " + std::to_string(names.size()) + " names");
    }
    Eigen::MatrixXd w(static_cast<Eigen::Index>(table.rows.size()), static_cast<Eigen::Index>(columns));
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        for (std::size_t c = 0; c < columns; ++c) {
            w(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = table.rows[r][c];
        }
    }
    const std::vector<int> priority = priorityOrder(args, names);

    std::optional<Eigen::VectorXd> t;
    if (const auto rhsPath = args.value("rhs")) {
        const CsvTable rhs = readCsv(*rhsPath, 1);
        if (rhs.rows.size() != table.rows.size()) {
            throw badInput(*rhsPath + ": " + std::to_string(rhs.rows.size()) + " rows for a regressor of " +
                           std::to_string(table.rows.size()) + " rows (" + *regressorPath + ")");
        }
        t = Eigen::VectorXd(static_cast<Eigen::Index>(rhs.rows.size()));
        for (std::size_t r = 0; r < rhs.rows.size(); ++r) {
            (*t)(static_cast<Eigen::Index>(r)) = rhs.rows[r][0];
        }
    }

    BaseParameterSet base;
    try {
        base = identification::identifyBaseParameters(w, priority, options);
    } catch (const std::invalid_argument& e) {
        throw badInput(*regressorPath + ": " + e.what());
    } catch (const std::runtime_error& e) {
        throw CliError(ExitCode::ComputationFailed, *regressorPath + ": " + e.what());
    }

    std::optional<identification::LeastSquaresEstimate> baseFit;
    std::optional<identification::RelevantSelection> selection;
    std::optional<identification::LeastSquaresEstimate> relevantFit;
    if (t) {
        try {
            baseFit = identification::estimateLeastSquares(base.baseRegressor, *t);
            selection = identification::selectRelevantParameters(base.baseRegressor, baseFit->values, thresholdPercent / 100.0);
            Eigen::MatrixXd wRel(w.rows(), static_cast<Eigen::Index>(selection->relevant.size()));
            for (std::size_t k = 0; k < selection->relevant.size(); ++k) {
                wRel.col(static_cast<Eigen::Index>(k)) = base.baseRegressor.col(selection->relevant[k]);
            }
            relevantFit = identification::estimateLeastSquares(wRel, *t);
        } catch (const std::invalid_argument& e) {
            throw badInput(*args.value("rhs") + ": " + e.what());
        }
    }

    json::JsonWriter out;
    out.beginObject();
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
    out.key("rank").value(base.rank);
    out.key("cond_full").value(base.conditionFull);
    out.key("cond_base").value(base.conditionBase);
    out.key("null_tolerance").value(options.nullColumnTolerance);
    out.key("rank_tolerance").value(options.rankTolerance);
    out.key("base").beginArray();
    for (std::size_t j = 0; j < base.parameters.size(); ++j) {
        out.beginObject();
        out.key("name").value(baseName(j));
        writeTerms(out, base.parameters[j], names);
        if (baseFit) {
            out.key("value").value(baseFit->values(static_cast<Eigen::Index>(j)));
            out.key("standard_deviation").value(baseFit->standardDeviations(static_cast<Eigen::Index>(j)));
        }
        out.endObject();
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
            out.beginObject();
            out.key("name").value(baseName(j));
            writeTerms(out, base.parameters[j], names);
            out.key("value").value(relevantFit->values(static_cast<Eigen::Index>(k)));
            out.key("standard_deviation").value(relevantFit->standardDeviations(static_cast<Eigen::Index>(k)));
            out.endObject();
        }
        out.endArray();
        out.key("relevant_influence_percent").value(100.0 * selection->influence);
        out.key("cond_relevant").value(relevantFit->condition);
        out.key("residual_rms").value(relevantFit->residualRms);
        out.key("residual_rms_base").value(baseFit->residualRms);
    }
    out.endObject();
    std::cout << out.str() << "\n";
    return 0;
}

} // namespace

Command identifyCommand()
{
    return {{"identify",
             "offline identification: base and relevant parameters of a stacked regressor",
             {
                 {"regressor", "FILE", "stacked regressor W as CSV, one row per equation, one column per parameter"},
                 {"names", "a,b,...", "the parameter name of each column (default: the file's header line)"},
                 {"priority", "robot|a,b,...", "order in which columns are offered as leading (default: the order of the names; "
                                               "robot: algorithms.md's order of the 36 gravitational parameters)"},
                 {"rhs", "FILE", "right-hand side T (one column, one row per regressor row): base values, relevant set, residual"},
                 {"threshold", "PERCENT", "cumulative contribution the relevant set must reach (default 95)"},
                 {"null-tolerance", "X", "a column is null below X times the largest column norm (default 1e-10)"},
                 {"rank-tolerance", "X", "singular values below X times the largest do not count (default 1e-9)"},
                 {"json", "", "JSON output (the default and only format)"},
             }},
            runIdentify};
}

} // namespace genu::cli
