#include "app/common/clinic_settings.hpp"

#include <QSettings>
#include <QString>

namespace genu::app {

std::string defaultDatabaseUrl(const QSettings& settings, const DataLocations& locations)
{
    const std::string configured =
        settings.value(QString::fromUtf8(kDatabaseUrlKey)).toString().trimmed().toStdString();
    if (!configured.empty()) {
        return configured;
    }
    return locations.databaseFile().string();
}

std::string defaultDatabaseUrl()
{
    const QSettings settings(
        QString::fromUtf8(kOrganizationName), QString::fromUtf8(kApplicationName));
    return defaultDatabaseUrl(settings, dataLocations());
}

} // namespace genu::app
