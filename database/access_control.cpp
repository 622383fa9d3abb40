#include "database/access_control.hpp"

#include "database/database_error.hpp"

namespace genu::database {

std::string roleName(Role role)
{
    switch (role) {
    case Role::Administrator:
        return "administrator";
    case Role::Therapist:
        return "therapist";
    case Role::Researcher:
        return "researcher";
    }
    return "researcher";
}

std::optional<Role> roleFromName(const std::string& name)
{
    for (const Role r : {Role::Administrator, Role::Therapist, Role::Researcher}) {
        if (roleName(r) == name) {
            return r;
        }
    }
    return std::nullopt;
}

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
