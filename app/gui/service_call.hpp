#pragma once

#include "database/database_error.hpp"
#include "ui/services/service_error.hpp"

#include <exception>
#include <string>
#include <utility>

namespace genu::gui {

// Runs one repository call for a service adapter and turns what it throws into the ServiceError the
// pages show: a database error keeps its field (validation) and its one-line message; anything
// else says what was being done.
template <typename Function> decltype(auto) serviceCall(const char* doing, Function&& function)
{
    try {
        return std::forward<Function>(function)();
    } catch (const ui::ServiceError&) {
        throw;
    } catch (const database::DatabaseError& error) {
        throw ui::ServiceError(error.field(), error.what());
    } catch (const std::exception& error) {
        throw ui::ServiceError(std::string(doing) + ": " + error.what());
    }
}

} // namespace genu::gui
