#pragma once

// The clinic workstation's preferences (the administrator's settings page): robot backend, robot
// description, session defaults, language, theme, inactivity lock. Stored in Genu's QSettings
// (the app hands the settings object over, with app/common's identity), read at start.

#include "ui/shell/theme.hpp"

#include <QString>

class QSettings;

namespace genu::ui {

enum class RobotBackend {
    Twin, // the digital twin (development, training, rehearsal)
    Daq,  // the real robot through the DAQ cards (a hardware configuration file)
};

struct Preferences {
    RobotBackend backend = RobotBackend::Twin;
    QString daqConfiguration; // DAQ backend: its JSON configuration file
    QString robotDescription; // empty: the built-in CF1 description
    double controlRateHz = 100.0;
    QString language = QStringLiteral("en");
    Theme theme = Theme::Light;
    int lockMinutes = 10; // inactivity lock; 0 turns it off

    static constexpr double kMinRateHz = 50.0;
    static constexpr double kMaxRateHz = 1000.0;
    static constexpr int kMaxLockMinutes = 120;

    static Preferences load(const QSettings& settings);
    void save(QSettings& settings) const;
};

QString robotBackendName(RobotBackend backend); // "twin", "daq"

} // namespace genu::ui
