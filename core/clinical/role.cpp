#include "core/clinical/role.hpp"

namespace genu::clinical {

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

} // namespace genu::clinical
