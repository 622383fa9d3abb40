#pragma once

#include <string>
#include <vector>

namespace genu::test {

// The whole file as bytes; empty when it cannot be read (the test's own checks then fail).
std::string readTextFile(const std::string& path);

// Writes TEXT to PATH, replacing it; returns PATH.
std::string writeTextFile(const std::string& path, const std::string& text);

// The numeric CSV the CLI writes: the first line into HEADER, then one row of doubles per line.
std::vector<std::vector<double>> parseNumericCsv(const std::string& text, std::string& header);

} // namespace genu::test
