#include "app/cli/identification_data.hpp"

#include "app/cli/cli_error.hpp"
#include "app/cli/csv_table.hpp"

#include <string>

namespace genu::cli::identify {

namespace {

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

} // namespace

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

} // namespace genu::cli::identify
