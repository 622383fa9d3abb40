#pragma once

#include "core/clinical/role.hpp"

#include <cstdint>
#include <string>

namespace genu::clinical {

// An account as the administrator's list shows it (never the password hash).
struct UserRecord {
    std::int64_t id = 0;
    std::string name;
    Role role = Role::Researcher;
    bool active = true;
    int failedLogins = 0;
    std::string lockedUntil; // empty when not locked
    std::string createdAt;
};

} // namespace genu::clinical
