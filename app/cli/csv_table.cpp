#include "app/cli/csv_table.hpp"

#include "app/cli/arguments.hpp"
#include "app/cli/cli_error.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

namespace genu::cli {

namespace {

// Splits on commas, or on runs of whitespace when the line has no comma.
std::vector<std::string> splitFields(const std::string& line)
{
    std::vector<std::string> fields;
    const bool commas = line.find(',') != std::string::npos;
    std::string current;
    bool inField = false;
    for (const char c : line) {
        const bool space = c == ' ' || c == '\t' || c == '\r';
        if (commas) {
            if (c == ',') {
                fields.push_back(current);
                current.clear();
            } else if (!space) {
                current += c;
            }
        } else if (space) {
            if (inField) {
                fields.push_back(current);
                current.clear();
                inField = false;
            }
        } else {
            current += c;
            inField = true;
        }
    }
    if (commas || inField) {
        fields.push_back(current);
    }
    return fields;
}

} // namespace

CsvTable readCsv(const std::string& path, std::size_t columns)
{
    std::ifstream in(path);
    if (!in) {
        throw badInput(path + ": cannot open the file");
    }
    CsvTable table;
    std::string line;
    int lineNumber = 0;
    bool first = true;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (const auto hash = line.find('#'); hash != std::string::npos) {
            line.resize(hash);
        }
        std::vector<std::string> fields = splitFields(line);
        if (fields.empty()) {
            continue;
        }
        const bool isHeader = first && !parseFiniteDouble(fields[0]).has_value() &&
            !fields[0].empty() &&
            (std::isalpha(static_cast<unsigned char>(fields[0][0])) || fields[0][0] == '_');
        if (first && columns == 0) {
            columns = fields.size();
        }
        first = false;
        if (fields.size() != columns) {
            // The column named is the first one missing or the first one too many.
            const std::size_t column = std::min(fields.size(), columns) + 1;
            throw badInput(path + ":" + std::to_string(lineNumber) + ":" + std::to_string(column) +
                ": expected " + std::to_string(columns) + " columns, found " +
                std::to_string(fields.size()));
        }
        if (isHeader) {
            table.header = fields;
            continue;
        }
        std::vector<double> row;
        row.reserve(fields.size());
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const auto v = parseFiniteDouble(fields[c]);
            if (!v) {
                throw badInput(path + ":" + std::to_string(lineNumber) + ":" +
                    std::to_string(c + 1) + ": '" + fields[c] + "' is not a finite number");
            }
            row.push_back(*v);
        }
        table.rows.push_back(std::move(row));
        table.lineNumbers.push_back(lineNumber);
    }
    if (in.bad()) {
        throw badInput(path + ": read error");
    }
    return table;
}

} // namespace genu::cli
