#include "ui/shell/theme.hpp"

#include <QApplication>
#include <QFile>
#include <QPalette>
#include <QStyleFactory>

static void initialiseGenuUiResources()
{
    Q_INIT_RESOURCE(genu_ui);
    Q_INIT_RESOURCE(genu_translations);
}

namespace genu::ui {

namespace {

constexpr const char* kThemeProperty = "genuTheme";

// The full QPalette constructor derives the roles it is not given (the hint text of empty fields
// among them) from these, so that every role suits the theme.
QPalette themePalette(const QColor& window, const QColor& base, const QColor& text,
    const QColor& button, const QColor& light, const QColor& mid, const QColor& dark,
    const QColor& accent, const QColor& onAccent, const QColor& alternate, const QColor& bright,
    const QColor& disabled)
{
    QPalette p(text, button, light, dark, mid, text, bright, base, window);
    p.setColor(QPalette::AlternateBase, alternate);
    p.setColor(QPalette::ToolTipBase, button);
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::Highlight, accent);
    p.setColor(QPalette::HighlightedText, onAccent);
    p.setColor(QPalette::Link, accent);
    p.setColor(QPalette::Midlight, light.darker(108));
    p.setColor(QPalette::Disabled, QPalette::Text, disabled);
    p.setColor(QPalette::Disabled, QPalette::WindowText, disabled);
    p.setColor(QPalette::Disabled, QPalette::ButtonText, disabled);
    return p;
}

QPalette lightPalette()
{
    // A clinical teal-blue accent on cool greys.
    return themePalette(QColor(0xf4, 0xf6, 0xf8), QColor(0xff, 0xff, 0xff),
        QColor(0x1d, 0x26, 0x30), QColor(0xe9, 0xed, 0xf1), QColor(0xff, 0xff, 0xff),
        QColor(0xc3, 0xcb, 0xd2), QColor(0x9a, 0xa5, 0xae), QColor(0x0b, 0x6e, 0x99),
        QColor(0xff, 0xff, 0xff), QColor(0xee, 0xf2, 0xf5), QColor(0xc6, 0x28, 0x28),
        QColor(0x9a, 0xa5, 0xae));
}

QPalette darkPalette()
{
    return themePalette(QColor(0x1e, 0x23, 0x29), QColor(0x16, 0x1a, 0x1f),
        QColor(0xe3, 0xe8, 0xed), QColor(0x2b, 0x32, 0x3a), QColor(0x3a, 0x42, 0x4b),
        QColor(0x2a, 0x30, 0x37), QColor(0x12, 0x15, 0x19), QColor(0x3d, 0xa5, 0xd9),
        QColor(0x0d, 0x11, 0x15), QColor(0x22, 0x28, 0x2f), QColor(0xff, 0x6b, 0x6b),
        QColor(0x6b, 0x75, 0x80));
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
    application.setStyleSheet(
        sheet.open(QIODevice::ReadOnly) ? QString::fromUtf8(sheet.readAll()) : QString());
    application.setProperty(kThemeProperty, themeName(theme));
}

Theme currentTheme()
{
    const QCoreApplication* application = QCoreApplication::instance();
    const QString name = application ? application->property(kThemeProperty).toString() : QString();
    return themeFromName(name).value_or(Theme::Light);
}

} // namespace genu::ui
