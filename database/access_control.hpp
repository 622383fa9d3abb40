#pragma once

#include "core/clinical/role.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace genu::database {

using clinical::Role;
using clinical::roleFromName;
using clinical::roleName;

// What an operation needs. Checked in the repositories, so that every front end (GUI, CLI, scripts)
// gets the same rules.
enum class Permission {
    ManageAccounts,    // administrator: users, roles, lockouts
    ViewAudit,         // administrator: read, export and verify the audit trail
    MaintainDatabase,  // administrator: migrations
    EditClinical,      // therapist: patients, protocols, sessions, annotations
    ViewIdentified,    // therapist: patient names, record numbers, birth dates
    ViewPseudonymised, // therapist and researcher: sessions, signals, protocols without identity
};

bool allows(Role role, Permission permission) noexcept;

// A user who has logged in (UserRepository::authenticate); the repositories take it on every call.
struct Actor {
    std::int64_t userId = 0;
    std::string name;
    Role role = Role::Researcher;
};

// Throws DatabaseError(PermissionDenied) naming the user, the role and WHAT was refused.
void requirePermission(const Actor& actor, Permission permission, const std::string& what);

} // namespace genu::database
