#pragma once

#include <string>
#include <vector>

namespace genu::cli {

// A numeric table read from a CSV file: optional header line, comma or whitespace separated, '#'
// comments. Every value is finite; errors name the file, line and column (exit 2).
struct CsvTable {
    std::vector<std::string> header; // empty when the file has none
    std::vector<std::vector<double>> rows;
    std::vector<int> lineNumbers; // source line of each row (1-based)
};

// columns > 0: every row must have exactly that many; 0: all rows as many as the first.
CsvTable readCsv(const std::string& path, std::size_t columns);

} // namespace genu::cli
