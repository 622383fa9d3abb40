// genu: the clinician application (clinical.md) on the digital twin or the robot.
#include "app/common/clinic_settings.hpp"
#include "app/common/program_log.hpp"
#include "app/gui/application.hpp"

#include <QApplication>
#include <QSettings>

#include <cstdio>
#include <exception>

int main(int argc, char** argv)
{
    QApplication qt(argc, argv);
    QApplication::setOrganizationName(QString::fromUtf8(genu::app::kOrganizationName));
    QApplication::setOrganizationDomain(QString::fromUtf8(genu::app::kOrganizationDomain));
    QApplication::setApplicationName(QString::fromUtf8(genu::app::kApplicationName));
    QApplication::setApplicationVersion(QStringLiteral(GENU_VERSION));
    // The installed desktop entry's id, so that Wayland compositors match the window to its icon.
    QApplication::setDesktopFileName(QStringLiteral("es.upv.Genu"));

    genu::gui::ApplicationOptions options;
    try {
        options = genu::gui::parseApplicationOptions(QApplication::arguments());
    } catch (const genu::gui::OptionError& error) {
        std::fprintf(stderr, "genu: %s\n", error.what());
        return 2;
    }
    if (options.help) {
        std::fputs(genu::gui::applicationUsage().toLocal8Bit().constData(), stdout);
        return 0;
    }
    if (options.version) {
        std::printf("genu %s\n", GENU_VERSION);
        return 0;
    }
    genu::app::installProgramLog("genu");
    try {
        if (!options.screenshotDirectory.isEmpty()) {
            return genu::gui::renderScreenshots(qt, options);
        }
        QSettings settings(QString::fromUtf8(genu::app::kOrganizationName),
            QString::fromUtf8(genu::app::kApplicationName));
        genu::gui::Application application(qt, options, settings);
        return application.run();
    } catch (const std::exception& error) {
        std::fprintf(stderr, "genu: %s\n", error.what());
        return 3;
    }
}
