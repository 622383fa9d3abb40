#pragma once

#include "app/common/data_locations.hpp"

#include <string>

class QSettings;

namespace genu::app {

// The QSettings identity of Genu: ~/.config/UPV/Genu.conf per user, /etc/xdg/UPV/Genu.conf for
// every user of a workstation (where a clinic's IT names its server).
inline constexpr const char* kOrganizationName = "UPV";
inline constexpr const char* kOrganizationDomain = "upv.es";
inline constexpr const char* kApplicationName = "Genu";
// The clinic database, as a --db URL of cli.md: a SQLite file or postgresql://...
inline constexpr const char* kDatabaseUrlKey = "database/url";

// The database a program opens when none is named: SETTINGS' database/url when set, else the
// user's SQLite file (DataLocations::databaseFile).
std::string defaultDatabaseUrl(const QSettings& settings, const DataLocations& locations);
// The same with Genu's settings and the process environment.
std::string defaultDatabaseUrl();

} // namespace genu::app
