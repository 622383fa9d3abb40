#pragma once

#include <optional>
#include <string>

namespace genu::clinical {

// The three roles of clinical.md "Accounts and access". The GUI shows menus by role; the
// repositories enforce what each role may do.
enum class Role { Administrator, Therapist, Researcher };

std::string roleName(Role role);
std::optional<Role> roleFromName(const std::string& name);

} // namespace genu::clinical
