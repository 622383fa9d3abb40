#include "ui/shell/language.hpp"

#include "ui/shell/theme.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace genu::ui {

namespace {

constexpr const char* kTranslatorName = "genuTranslator";

void removeInstalled(QCoreApplication& application)
{
    for (QTranslator* translator :
        application.findChildren<QTranslator*>(QString(), Qt::FindDirectChildrenOnly)) {
        if (translator->property(kTranslatorName).toBool()) {
            QCoreApplication::removeTranslator(translator);
            delete translator;
        }
    }
}

} // namespace

QStringList availableLanguages() { return {QStringLiteral("en"), QStringLiteral("es")}; }

QString languageTitle(const QString& code)
{
    // Each language in its own words, so that a user finds theirs whatever is installed.
    if (code == QLatin1String("es")) {
        return QStringLiteral("Español");
    }
    return QStringLiteral("English");
}

bool installLanguage(QCoreApplication& application, const QString& language)
{
    initialiseResources();
    removeInstalled(application);
    if (!availableLanguages().contains(language)) {
        return false;
    }
    QLocale::setDefault(
        QLocale(language == QLatin1String("es") ? QLocale::Spanish : QLocale::English));
    auto* genu = new QTranslator(&application);
    genu->setProperty(kTranslatorName, true);
    if (!genu->load(QStringLiteral(":/i18n/genu_%1.qm").arg(language))) {
        delete genu;
        return language == QLatin1String("en");
    }
    QCoreApplication::installTranslator(genu);
    auto* qt = new QTranslator(&application);
    qt->setProperty(kTranslatorName, true);
    if (qt->load(QStringLiteral("qtbase_%1").arg(language),
            QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt);
    } else {
        delete qt;
    }
    return true;
}

} // namespace genu::ui
