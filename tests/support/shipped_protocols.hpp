#pragma once

#include "core/clinical/protocol_version.hpp"
#include "core/json/json_value.hpp"

#include <string>
#include <vector>

namespace genu::test {

// One shipped protocol template (resources/protocols/*.json) as the database stores it.
struct ShippedProtocol {
    std::string file;                  // file name, e.g. "lachman.json"
    clinical::ProtocolVersion version; // name, exercise, mode, estimator, parameters (JSON text)
    json::Value parameters;            // the same parameters, parsed
};

// Every template of the source tree, by file name.
std::vector<ShippedProtocol> shippedProtocols();

} // namespace genu::test
