#include "ui/shell/theme.hpp"

#include <QApplication>
#include <QFile>
#include <QPalette>
#include <QStyleFactory>

static void initialiseGenuUiResources()
{
    Q_INIT_RESOURCE(genu_ui);
}

namespace genu::ui {

namespace {

constexpr const char* kThemeProperty = "genuTheme";

QPalette lightPalette()
{
    QPalette p;
    const QColor window(0xf4, 0xf6, 0xf8);
    const QColor base(0xff, 0xff, 0xff);
    const QColor text(0x1d, 0x26, 0x30);
    const QColor accent(0x0b, 0x6e, 0x99); // a clinical teal-blue
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(0xee, 0xf2, 0xf5));
    p.setColor(QPalette::ToolTipBase, base);
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, QColor(0x7a, 0x86, 0x91));
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(0xe9, 0xed, 0xf1));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(0xc6, 0x28, 0x28));
    p.setColor(QPalette::Highlight, accent);
    p.setColor(QPalette::HighlightedText, QColor(0xff, 0xff, 0xff));
    p.setColor(QPalette::Link, accent);
    p.setColor(QPalette::Light, QColor(0xff, 0xff, 0xff));
    p.setColor(QPalette::Midlight, QColor(0xe1, 0xe6, 0xea));
    p.setColor(QPalette::Mid, QColor(0xc3, 0xcb, 0xd2));
    p.setColor(QPalette::Dark, QColor(0x9a, 0xa5, 0xae));
    p.setColor(QPalette::Shadow, QColor(0x5a, 0x64, 0x6e));
    p.setColor(QPalette::Disabled, QPalette::Text, QColor(0x9a, 0xa5, 0xae));
    p.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0x9a, 0xa5, 0xae));
    p.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(0x9a, 0xa5, 0xae));
    return p;
}

QPalette darkPalette()
{
    QPalette p;
    const QColor window(0x1e, 0x23, 0x29);
    const QColor base(0x16, 0x1a, 0x1f);
    const QColor text(0xe3, 0xe8, 0xed);
    const QColor accent(0x3d, 0xa5, 0xd9);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(0x22, 0x28, 0x2f));
    p.setColor(QPalette::ToolTipBase, QColor(0x2b, 0x32, 0x3a));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, QColor(0x84, 0x8f, 0x9a));
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(0x2b, 0x32, 0x3a));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(0xff, 0x6b, 0x6b));
    p.setColor(QPalette::Highlight, accent);
    p.setColor(QPalette::HighlightedText, QColor(0x0d, 0x11, 0x15));
    p.setColor(QPalette::Link, accent);
    p.setColor(QPalette::Light, QColor(0x3a, 0x42, 0x4b));
    p.setColor(QPalette::Midlight, QColor(0x33, 0x3a, 0x42));
    p.setColor(QPalette::Mid, QColor(0x2a, 0x30, 0x37));
    p.setColor(QPalette::Dark, QColor(0x12, 0x15, 0x19));
    p.setColor(QPalette::Shadow, QColor(0x05, 0x06, 0x08));
    p.setColor(QPalette::Disabled, QPalette::Text, QColor(0x6b, 0x75, 0x80));
    p.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0x6b, 0x75, 0x80));
    p.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(0x6b, 0x75, 0x80));
    return p;
}

} // namespace

void initialiseResources()
{
    static const bool done = [] {
        initialiseGenuUiResources();
        return true;
    }();
    static_cast<void>(done);
}

QString themeName(Theme theme)
{
    return theme == Theme::Dark ? QStringLiteral("dark") : QStringLiteral("light");
}

std::optional<Theme> themeFromName(const QString& name)
{
    if (name == QLatin1String("light")) {
        return Theme::Light;
    }
    if (name == QLatin1String("dark")) {
        return Theme::Dark;
    }
    return std::nullopt;
}

void applyTheme(QApplication& application, Theme theme)
{
    initialiseResources();
    application.setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
    application.setPalette(theme == Theme::Dark ? darkPalette() : lightPalette());
    QFile sheet(QStringLiteral(":/genu/genu.qss"));
    application.setStyleSheet(sheet.open(QIODevice::ReadOnly) ? QString::fromUtf8(sheet.readAll()) : QString());
    application.setProperty(kThemeProperty, themeName(theme));
}

Theme currentTheme()
{
    const QCoreApplication* application = QCoreApplication::instance();
    const QString name = application ? application->property(kThemeProperty).toString() : QString();
    return themeFromName(name).value_or(Theme::Light);
}

QColor alarmColour(AlarmPriority priority)
{
    switch (priority) {
    case AlarmPriority::High:
        return QColor(0xd3, 0x1f, 0x1f);
    case AlarmPriority::Medium:
        return QColor(0xf2, 0xc0, 0x1b);
    case AlarmPriority::Low:
        return QColor(0x1f, 0xb8, 0xd3);
    case AlarmPriority::None:
        break;
    }
    return QColor();
}

} // namespace genu::ui
