#pragma once

// The light and dark looks of the application: Qt's Fusion style with a palette of our own and a
// small style sheet (resources/ui/genu.qss) that uses palette roles only, so that every page that
// uses palette roles follows the theme.

#include <QString>

#include <optional>

class QApplication;

namespace genu::ui {

enum class Theme { Light, Dark };

QString themeName(Theme theme); // "light", "dark"
std::optional<Theme> themeFromName(const QString& name);
void applyTheme(QApplication& application, Theme theme);
// The theme applyTheme last set (Light before any).
Theme currentTheme();

// Makes the icons, the style sheet and the translations compiled into genu_ui available (the
// library is static: its resources need an explicit initialisation).
void initialiseResources();

} // namespace genu::ui
