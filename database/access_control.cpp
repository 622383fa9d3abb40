#include "database/access_control.hpp"

#include "database/database_error.hpp"

namespace genu::database {

bool allows(Role role, Permission permission) noexcept
{
    switch (permission) {
    case Permission::ManageAccounts:
    case Permission::ViewAudit:
    case Permission::MaintainDatabase:
        return role == Role::Administrator;
    case Permission::EditClinical:
    case Permission::ViewIdentified:
        return role == Role::Therapist;
    case Permission::ViewPseudonymised:
        return role == Role::Therapist || role == Role::Researcher;
    }
    return false;
}

void requirePermission(const Actor& actor, Permission permission, const std::string& what)
{
    if (!allows(actor.role, permission)) {
        throw DatabaseError(ErrorKind::PermissionDenied,
            "user '" + actor.name + "' (" + roleName(actor.role) + ") may not " + what);
    }
}

} // namespace genu::database
