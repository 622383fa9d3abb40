#include "app/gui/application.hpp"

#include "app/common/clinic_settings.hpp"
#include "app/common/data_locations.hpp"
#include "app/gui/demo_clinic.hpp"
#include "ui/shell/first_run_dialog.hpp"
#include "ui/shell/language.hpp"
#include "ui/shell/login_dialog.hpp"
#include "ui/shell/preferences.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QEventLoop>
#include <QTimer>
#include <QMessageBox>

#include <cstdio>
#include <filesystem>

namespace genu::gui {

namespace {

std::vector<QCommandLineOption> optionList()
{
    return {
        {QStringLiteral("db"), QStringLiteral("The clinic database: a SQLite file or postgresql://... (default: the settings' database/url, "
                                              "else ~/.local/share/genu/genu.sqlite)."),
         QStringLiteral("URL")},
        {QStringLiteral("lang"), QStringLiteral("The language of the interface: en or es (default: the settings')."), QStringLiteral("LANG")},
        {QStringLiteral("theme"), QStringLiteral("light or dark (default: the settings')."), QStringLiteral("THEME")},
        {QStringLiteral("screenshot"),
         QStringLiteral("Render every page with a demo clinic to DIR/<page>.png (1440x900) and exit."), QStringLiteral("DIR")},
    };
}

void addOptions(QCommandLineParser& parser)
{
    parser.setApplicationDescription(QStringLiteral("Genu: the clinician application of the UPV knee-rehabilitation robot."));
    parser.addHelpOption();
    parser.addVersionOption();
    for (const QCommandLineOption& option : optionList()) {
        parser.addOption(option);
    }
}

database::ConnectionSettings connectionFor(const std::string& url)
{
    if (url.empty()) {
        const app::DataLocations locations = app::dataLocations();
        const std::string fallback = app::defaultDatabaseUrl();
        if (fallback == locations.databaseFile().string()) {
            app::createPrivateDirectory(locations.dataDirectory);
        }
        return database::ConnectionSettings::fromUrl(fallback);
    }
    return database::ConnectionSettings::fromUrl(url);
}

} // namespace

ApplicationOptions parseApplicationOptions(const QStringList& arguments)
{
    QCommandLineParser parser;
    addOptions(parser);
    if (!parser.parse(arguments)) {
        throw OptionError(parser.errorText().toStdString());
    }
    if (!parser.positionalArguments().isEmpty()) {
        throw OptionError("unexpected argument '" + parser.positionalArguments().front().toStdString() + "'");
    }
    ApplicationOptions options;
    options.help = parser.isSet(QStringLiteral("help"));
    options.version = parser.isSet(QStringLiteral("version"));
    options.databaseUrl = parser.value(QStringLiteral("db")).toStdString();
    if (parser.isSet(QStringLiteral("db")) && options.databaseUrl.empty()) {
        throw OptionError("--db: give a SQLite file or a postgresql:// URL");
    }
    if (parser.isSet(QStringLiteral("lang"))) {
        options.language = parser.value(QStringLiteral("lang"));
        if (!ui::availableLanguages().contains(options.language)) {
            throw OptionError("--lang: expected en or es, got '" + options.language.toStdString() + "'");
        }
    }
    if (parser.isSet(QStringLiteral("theme"))) {
        options.theme = ui::themeFromName(parser.value(QStringLiteral("theme")));
        if (!options.theme) {
            throw OptionError("--theme: expected light or dark, got '" + parser.value(QStringLiteral("theme")).toStdString() + "'");
        }
    }
    if (parser.isSet(QStringLiteral("screenshot"))) {
        options.screenshotDirectory = parser.value(QStringLiteral("screenshot"));
        if (options.screenshotDirectory.isEmpty()) {
            throw OptionError("--screenshot: give a directory");
        }
    }
    return options;
}

QString applicationUsage()
{
    QCommandLineParser parser;
    addOptions(parser);
    return parser.helpText() + QStringLiteral("\nEmergency stop on every page: F12 or Ctrl+Space.\n");
}

Application::Application(QApplication& qt, ApplicationOptions options, QSettings& settings)
    : qt_(qt), options_(std::move(options)), settings_(settings),
      connection_(connectionFor(options_.databaseUrl), database::DatabaseOptions{}), accounts_(connection_, actor_)
{
    applyLook();
    wireWindow();
}

Application::Application(QApplication& qt, database::ClinicDatabase& database, QSettings& settings, ApplicationOptions options)
    : qt_(qt), options_(std::move(options)), settings_(settings), connection_(database), accounts_(connection_, actor_)
{
    applyLook();
    wireWindow();
}

Application::~Application() = default;

void Application::applyLook()
{
    const ui::Preferences preferences = ui::Preferences::load(settings_);
    ui::applyTheme(qt_, options_.theme.value_or(preferences.theme));
    ui::installLanguage(qt_, options_.language.isEmpty() ? preferences.language : options_.language);
    window_.setRobotBackend(robotBackendDescription());
}

void Application::wireWindow()
{
    QObject::connect(&window_, &ui::MainWindow::signOutRequested, &window_, [this] { signOut(); });
}

QString Application::robotBackendDescription() const
{
    const ui::Preferences preferences = ui::Preferences::load(settings_);
    if (preferences.backend == ui::RobotBackend::Daq) {
        return QObject::tr("DAQ (%1)").arg(QDir::toNativeSeparators(preferences.daqConfiguration));
    }
    return QObject::tr("digital twin");
}

int Application::run()
{
    try {
        if (accounts_.needsFirstAdministrator()) {
            ui::FirstRunDialog dialog(accounts_);
            if (dialog.exec() != QDialog::Accepted || !dialog.administrator()) {
                return 0;
            }
            signedIn(*dialog.administrator());
        } else {
            ui::LoginDialog dialog(accounts_, ui::LoginDialog::Mode::SignIn);
            if (dialog.exec() != QDialog::Accepted || !dialog.user()) {
                return 0;
            }
            signedIn(*dialog.user());
        }
    } catch (const ui::ServiceError& error) {
        QMessageBox::critical(nullptr, QObject::tr("Genu cannot open the clinic database"), QString::fromStdString(error.what()));
        return 3;
    }
    window_.resize(1440, 900);
    window_.show();
    return qt_.exec();
}

void Application::signedIn(const ui::SignedInUser& user)
{
    if (!pagesBuilt_) {
        pagesBuilt_ = true;
        addPages();
    }
    window_.setSignedIn(QString::fromStdString(user.name), user.role);
}

void Application::signOut()
{
    accounts_.signOut();
    window_.setSignedOut();
    window_.hide();
    ui::LoginDialog dialog(accounts_, ui::LoginDialog::Mode::SignIn);
    if (dialog.exec() != QDialog::Accepted || !dialog.user()) {
        qt_.quit();
        return;
    }
    signedIn(*dialog.user());
    window_.show();
}

void Application::signInAs(const database::Actor& actor)
{
    actor_.signIn(actor);
    signedIn({actor.userId, actor.name, actor.role});
}

namespace {

// Lets layouts settle, timers tick and charts paint before a grab.
void settle(int milliseconds)
{
    QEventLoop loop;
    QTimer::singleShot(milliseconds, &loop, &QEventLoop::quit);
    loop.exec();
}

bool saveGrab(QWidget& widget, const QString& path)
{
    settle(200);
    return widget.grab().save(path, "PNG");
}

} // namespace

bool Application::renderPage(const QString& id, const QString& path)
{
    if (!window_.isVisible()) {
        window_.setAttribute(Qt::WA_DontShowOnScreen);
        window_.resize(1440, 900);
        window_.show();
    }
    if (!window_.showPage(id)) {
        return false;
    }
    return saveGrab(window_, path);
}

int renderScreenshots(QApplication& qt, const ApplicationOptions& options)
{
    const QString directory = options.screenshotDirectory;
    if (!QDir().mkpath(directory)) {
        std::fprintf(stderr, "genu: --screenshot: cannot create the directory %s\n", directory.toLocal8Bit().constData());
        return 2;
    }
    DemoClinic demo;
    Application application(qt, demo.db(), demo.settings(), options);
    QStringList written;
    const auto write = [&](QWidget& widget, const QString& id) {
        const QString path = QDir(directory).filePath(id + QStringLiteral(".png"));
        if (saveGrab(widget, path)) {
            written << path;
        }
    };
    {
        ui::FirstRunDialog firstRun(application.accounts());
        firstRun.setAttribute(Qt::WA_DontShowOnScreen);
        firstRun.show();
        write(firstRun, QStringLiteral("first-run"));
    }
    {
        ui::LoginDialog login(application.accounts(), ui::LoginDialog::Mode::SignIn, QString::fromUtf8(DemoClinic::kTherapistName));
        login.setAttribute(Qt::WA_DontShowOnScreen);
        login.show();
        write(login, QStringLiteral("login"));
    }
    // Every page as a user who may see it: the therapist's pages first, then the administrator's.
    application.signInAs(demo.therapist());
    QStringList remaining = application.window().pageIds();
    for (const database::Actor& actor : {demo.therapist(), demo.administrator()}) {
        application.signInAs(actor);
        for (const QString& id : QStringList(remaining)) {
            const QString path = QDir(directory).filePath(id + QStringLiteral(".png"));
            if (application.renderPage(id, path)) {
                written << path;
                remaining.removeAll(id);
            }
        }
    }
    for (const QString& path : written) {
        std::printf("%s\n", QDir::toNativeSeparators(path).toLocal8Bit().constData());
    }
    for (const QString& id : remaining) {
        std::fprintf(stderr, "genu: --screenshot: page '%s' was not rendered\n", id.toLocal8Bit().constData());
    }
    return remaining.isEmpty() ? 0 : 3;
}

// ---------------------------------------------------------------------------------------------
// The pages. Each page helper adds ONE block here: its adapters (kept alive with keep()), its page,
// window_.addPage(id, title, page, roles), and its signal connections. The database is open and a
// user is signed in when this runs; actor_ is who is signed in at any time (it changes on sign-out).
// ---------------------------------------------------------------------------------------------
void Application::addPages()
{
    [[maybe_unused]] database::ClinicDatabase& db = connection_.database();
}

} // namespace genu::gui
