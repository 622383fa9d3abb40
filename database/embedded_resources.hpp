#pragma once

#include <span>
#include <string_view>

namespace genu::database {

// A text file of resources/ compiled into the binary (see database/CMakeLists.txt).
struct EmbeddedResource {
    std::string_view name; // file name, e.g. "0001_accounts_and_audit.sql"
    std::string_view text;
};

// resources/migrations/*.sql, sorted by name.
std::span<const EmbeddedResource> migrationResources() noexcept;
// resources/protocols/*.json, sorted by name.
std::span<const EmbeddedResource> protocolResources() noexcept;

} // namespace genu::database
