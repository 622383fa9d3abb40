#include "ui/shell/preferences.hpp"

#include <QSettings>

#include <algorithm>

namespace genu::ui {

namespace {

const QString kBackend = QStringLiteral("robot/backend");
const QString kDaqConfiguration = QStringLiteral("robot/daq_configuration");
const QString kDescription = QStringLiteral("robot/description");
const QString kRate = QStringLiteral("session/control_rate_hz");
const QString kLanguage = QStringLiteral("ui/language");
const QString kTheme = QStringLiteral("ui/theme");
const QString kLock = QStringLiteral("ui/lock_minutes");

} // namespace

QString robotBackendName(RobotBackend backend)
{
    return backend == RobotBackend::Daq ? QStringLiteral("daq") : QStringLiteral("twin");
}

Preferences Preferences::load(const QSettings& settings)
{
    Preferences p;
    p.backend = settings.value(kBackend).toString() == QLatin1String("daq") ? RobotBackend::Daq
                                                                            : RobotBackend::Twin;
    p.daqConfiguration = settings.value(kDaqConfiguration).toString();
    p.robotDescription = settings.value(kDescription).toString();
    bool ok = false;
    const double rate = settings.value(kRate, p.controlRateHz).toDouble(&ok);
    p.controlRateHz = ok ? std::clamp(rate, kMinRateHz, kMaxRateHz) : p.controlRateHz;
    const QString language = settings.value(kLanguage, p.language).toString();
    p.language = language == QLatin1String("es") ? language : QStringLiteral("en");
    p.theme = themeFromName(settings.value(kTheme).toString()).value_or(Theme::Light);
    const int lock = settings.value(kLock, p.lockMinutes).toInt(&ok);
    p.lockMinutes = ok ? std::clamp(lock, 0, kMaxLockMinutes) : p.lockMinutes;
    return p;
}

void Preferences::save(QSettings& settings) const
{
    settings.setValue(kBackend, robotBackendName(backend));
    settings.setValue(kDaqConfiguration, daqConfiguration);
    settings.setValue(kDescription, robotDescription);
    settings.setValue(kRate, controlRateHz);
    settings.setValue(kLanguage, language);
    settings.setValue(kTheme, themeName(theme));
    settings.setValue(kLock, lockMinutes);
    settings.sync();
}

} // namespace genu::ui
