#include "app/gui/application.hpp"

#include "app/common/clinic_settings.hpp"
#include "app/common/data_locations.hpp"
#include "app/gui/demo_clinic.hpp"
#include "app/gui/live_session_adapter.hpp"
#include "app/gui/patient_service_adapter.hpp"
#include "app/gui/protocol_service_adapter.hpp"
#include "app/gui/session_history_adapter.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/robot_description_loader.hpp"
#include "hardware/realtime_thread.hpp"
#include "ui/patients/patients_page.hpp"
#include "ui/protocols/protocols_page.hpp"
#include "ui/shell/audit_page.hpp"
#include "ui/shell/first_run_dialog.hpp"
#include "ui/shell/language.hpp"
#include "ui/shell/login_dialog.hpp"
#include "ui/shell/preferences.hpp"
#include "ui/shell/settings_page.hpp"
#include "ui/shell/users_page.hpp"
#include "ui/review/review_page.hpp"
#include "ui/session/session_page.hpp"

#include <Eigen/Core>
#include <comedilib.h>
#include <dlfcn.h>
#include <sodium.h>
#include <spdlog/version.h>

#include <QApplication>
#include <QComboBox>
#include <QPushButton>
#include <QCommandLineParser>
#include <QDir>
#include <QEventLoop>
#include <QFile>
#include <QTimer>
#include <QMessageBox>

#include <cstdio>
#include <filesystem>

namespace genu::gui {

namespace {

std::vector<QCommandLineOption> optionList()
{
    return {
        {QStringLiteral("db"),
            QStringLiteral("The clinic database: a SQLite file or postgresql://... (default: the "
                           "settings' database/url, "
                           "else ~/.local/share/genu/genu.sqlite)."),
            QStringLiteral("URL")},
        {QStringLiteral("lang"),
            QStringLiteral("The language of the interface: en or es (default: the settings')."),
            QStringLiteral("LANG")},
        {QStringLiteral("theme"), QStringLiteral("light or dark (default: the settings')."),
            QStringLiteral("THEME")},
        {QStringLiteral("screenshot"),
            QStringLiteral(
                "Render every page with a demo clinic to DIR/<page>.png (1440x900) and exit."),
            QStringLiteral("DIR")},
    };
}

void addOptions(QCommandLineParser& parser)
{
    parser.setApplicationDescription(
        QStringLiteral("Genu: the clinician application of the UPV knee-rehabilitation robot."));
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
        throw OptionError(
            "unexpected argument '" + parser.positionalArguments().front().toStdString() + "'");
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
            throw OptionError(
                "--lang: expected en or es, got '" + options.language.toStdString() + "'");
        }
    }
    if (parser.isSet(QStringLiteral("theme"))) {
        options.theme = ui::themeFromName(parser.value(QStringLiteral("theme")));
        if (!options.theme) {
            throw OptionError("--theme: expected light or dark, got '" +
                parser.value(QStringLiteral("theme")).toStdString() + "'");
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
    return parser.helpText() +
        QStringLiteral("\nEmergency stop on every page: F12 or Ctrl+Space.\n");
}

Application::Application(QApplication& qt, ApplicationOptions options, QSettings& settings)
    : qt_(qt), options_(std::move(options)), settings_(settings),
      connection_(connectionFor(options_.databaseUrl), database::DatabaseOptions{}),
      accounts_(connection_, actor_)
{
    applyLook();
    wireWindow();
}

Application::Application(QApplication& qt, database::ClinicDatabase& database, QSettings& settings,
    ApplicationOptions options)
    : qt_(qt), options_(std::move(options)), settings_(settings), connection_(database),
      accounts_(connection_, actor_)
{
    applyLook();
    wireWindow();
}

Application::~Application() = default;

void Application::applyLook()
{
    const ui::Preferences preferences = ui::Preferences::load(settings_);
    ui::applyTheme(qt_, options_.theme.value_or(preferences.theme));
    ui::installLanguage(
        qt_, options_.language.isEmpty() ? preferences.language : options_.language);
    window_.setRobotBackend(robotBackendDescription());
    inactivity_.setTimeout(std::chrono::minutes(preferences.lockMinutes));
}

void Application::applyPreferences(const ui::Preferences& preferences)
{
    if (!options_.theme) {
        ui::applyTheme(qt_, preferences.theme);
    }
    inactivity_.setTimeout(std::chrono::minutes(preferences.lockMinutes));
}

void Application::wireWindow()
{
    QObject::connect(&window_, &ui::MainWindow::signOutRequested, &window_, [this] { signOut(); });
    QObject::connect(&window_, &ui::MainWindow::lockRequested, &window_, [this] { lock(); });
    QObject::connect(&inactivity_, &ui::InactivityMonitor::idle, &window_, [this] { lock(); });
}

void Application::lock()
{
    if (!actor_.signedIn() || window_.isLocked()) {
        return;
    }
    if (window_.lockInhibited()) {
        inactivity_.restart(); // a live session on screen: ask again later
        return;
    }
    inactivity_.stop();
    auto* form = new ui::LoginDialog(
        accounts_, ui::LoginDialog::Mode::Unlock, QString::fromStdString(actor_.actor().name));
    QObject::connect(form, &QDialog::accepted, &window_, [this, form] {
        window_.hideLockScreen();
        if (form->user()) {
            window_.setSignedIn(QString::fromStdString(form->user()->name), form->user()->role);
        }
        inactivity_.restart();
    });
    QObject::connect(form, &QDialog::rejected, &window_, [this, form] {
        if (form->signOutChosen()) {
            signOut();
        }
    });
    window_.showLockScreen(form);
}

QString Application::robotBackendDescription() const
{
    const ui::Preferences preferences = ui::Preferences::load(settings_);
    if (preferences.backend == ui::RobotBackend::Daq) {
        return tr("DAQ (%1)").arg(QDir::toNativeSeparators(preferences.daqConfiguration));
    }
    return tr("digital twin");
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
        QMessageBox::critical(nullptr, tr("Genu cannot open the clinic database"),
            QString::fromStdString(error.what()));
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
        addShellPages();
    }
    window_.hideLockScreen();
    window_.setSignedIn(QString::fromStdString(user.name), user.role);
    inactivity_.restart();
}

void Application::signOut()
{
    accounts_.signOut();
    inactivity_.stop();
    window_.setSignedOut();
    auto* form = new ui::LoginDialog(accounts_, ui::LoginDialog::Mode::SignIn);
    QObject::connect(form, &QDialog::accepted, &window_, [this, form] {
        if (form->user()) {
            signedIn(*form->user());
        }
    });
    QObject::connect(form, &QDialog::rejected, &qt_, &QApplication::quit);
    window_.showLockScreen(form);
}

void Application::addShellPages()
{
    using clinical::Role;
    auto* users = new ui::UsersPage(accounts_);
    window_.addPage(QStringLiteral("users"), tr("Users"), users, {Role::Administrator});
    auto* audit = new ui::AuditPage(accounts_);
    window_.addPage(QStringLiteral("audit"), tr("Audit trail"), audit, {Role::Administrator});
    auto* settings =
        new ui::SettingsPage(settings_, QString::fromStdString(connection_.settings().describe()));
    window_.addPage(QStringLiteral("settings"), tr("Settings"), settings, {Role::Administrator});
    QObject::connect(settings, &ui::SettingsPage::preferencesChanged, &window_,
        [this](const ui::Preferences& preferences) { applyPreferences(preferences); });
    window_.addPage(QStringLiteral("about"), tr("About"), new ui::AboutPage(aboutFacts()), {});
}

ui::AboutFacts Application::aboutFacts()
{
    ui::AboutFacts facts;
    facts.genuVersion = QStringLiteral(GENU_VERSION);
    facts.components.emplace_back(QStringLiteral("Qt"), QString::fromLatin1(qVersion()));
    facts.components.emplace_back(QStringLiteral("Eigen"),
        QStringLiteral("%1.%2.%3")
            .arg(EIGEN_WORLD_VERSION)
            .arg(EIGEN_MAJOR_VERSION)
            .arg(EIGEN_MINOR_VERSION));
    facts.components.emplace_back(QStringLiteral("spdlog"),
        QStringLiteral("%1.%2.%3")
            .arg(SPDLOG_VER_MAJOR)
            .arg(SPDLOG_VER_MINOR)
            .arg(SPDLOG_VER_PATCH));
    facts.components.emplace_back(
        QStringLiteral("libsodium"), QString::fromLatin1(sodium_version_string()));
    try {
        database::Connection& connection = connection_.database().connection();
        const bool sqlite = connection.driver() == database::Driver::Sqlite;
        database::Query version(connection,
            sqlite ? QStringLiteral("SELECT sqlite_version()")
                   : QStringLiteral("SHOW server_version"));
        version.exec("reading the database engine's version");
        if (version.next()) {
            facts.components.emplace_back(
                sqlite ? QStringLiteral("SQLite") : QStringLiteral("PostgreSQL"),
                QString::fromStdString(version.text(0)));
        }
    } catch (const std::exception& error) {
        facts.components.emplace_back(
            QStringLiteral("SQLite"), QString::fromStdString(error.what()));
    }
    // comedilib has no version call: its version is in the name of the shared object loaded.
    Dl_info info{};
    QString comedi = tr("not loaded");
    if (dladdr(reinterpret_cast<void*>(&comedi_open), &info) != 0 && info.dli_fname != nullptr) {
        std::error_code error;
        const std::filesystem::path file = std::filesystem::canonical(info.dli_fname, error);
        const std::string name = error ? std::string(info.dli_fname) : file.filename().string();
        const std::string::size_type so = name.find(".so.");
        comedi = so == std::string::npos ? QString::fromStdString(name)
                                         : QString::fromStdString(name.substr(so + 4));
    }
    facts.components.emplace_back(QStringLiteral("comedilib"), comedi);
    const hardware::KernelInfo kernel = hardware::detectKernel();
    facts.kernelRelease = QString::fromStdString(kernel.release);
    facts.kernelPreemption = QString::fromLatin1(hardware::kernelPreemptionName(kernel.preemption));
    facts.realtimeKernel = kernel.preemption == hardware::KernelPreemption::Realtime;
    facts.robotBackend = robotBackendDescription();
    facts.database = QString::fromStdString(connection_.settings().describe());
    return facts;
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
        std::fprintf(stderr, "genu: --screenshot: cannot create the directory %s\n",
            directory.toLocal8Bit().constData());
        return 2;
    }
    DemoClinic demo(
        options.screenshotSessions ? DemoContent::WithSessions : DemoContent::RecordsOnly);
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
        ui::LoginDialog login(application.accounts(), ui::LoginDialog::Mode::SignIn,
            QString::fromUtf8(DemoClinic::kTherapistName));
        login.setAttribute(Qt::WA_DontShowOnScreen);
        login.show();
        write(login, QStringLiteral("login"));
    }
    // Every page as a user who may see it: the therapist's pages first, then the administrator's.
    application.signInAs(demo.therapist());
    QStringList remaining = application.window().pageIds();
    if (QWidget* review = application.window().page(QStringLiteral("review"));
        review != nullptr && demo.newestSession()) {
        QMetaObject::invokeMethod(review, "showSession", Q_ARG(qint64, *demo.newestSession()));
    }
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
    // The live view, the page a therapist watches most: a passive exercise on the twin, a few
    // seconds in, as the first demo patient.
    application.signInAs(demo.therapist());
    auto* session =
        qobject_cast<ui::SessionPage*>(application.window().page(QStringLiteral("session")));
    const std::vector<clinical::PatientRecord> patients =
        demo.db().patients().search(demo.therapist(), {});
    if (session != nullptr && !patients.empty() &&
        application.window().showPage(QStringLiteral("session"))) {
        session->setClockMode(ui::ClockMode::RealTime);
        session->prepareFor(patients.front().id);
        session->protocolBox()->setCurrentIndex(session->protocolBox()->findText(
            QStringLiteral("Flexion-extension with rotations"), Qt::MatchStartsWith));
        session->preflightButton()->click();
        if (session->startButton()->isEnabled()) {
            session->startButton()->click();
            settle(8000);
            const QString path = QDir(directory).filePath(QStringLiteral("session-live.png"));
            if (application.renderPage(QStringLiteral("session"), path)) {
                written << path;
            }
            session->stopButton()->click();
            settle(1500);
            if (session->endButton()->isEnabled()) {
                session->endButton()->click();
            }
        }
    }
    for (const QString& path : written) {
        std::printf("%s\n", QDir::toNativeSeparators(path).toLocal8Bit().constData());
    }
    for (const QString& id : remaining) {
        std::fprintf(stderr, "genu: --screenshot: page '%s' was not rendered\n",
            id.toLocal8Bit().constData());
    }
    return remaining.isEmpty() ? 0 : 3;
}

// The clinical pages, built once after the first sign-in: the database is open by then, and the
// adapters read actor_ on every call, so a later sign-in as someone else needs no rebuild.
void Application::addPages()
{
    database::ClinicDatabase& db = connection_.database();

    // The services every page shares, one object each, all acting as the signed-in user.
    auto robotDescription = [this] {
        const QString path = ui::Preferences::load(settings_).robotDescription;
        if (path.isEmpty()) {
            return model::parseRobotDescription(model::builtinRobotDescriptionJson());
        }
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) {
            throw std::runtime_error(QDir::toNativeSeparators(path).toStdString() + ": " +
                file.errorString().toStdString());
        }
        return model::parseRobotDescription(file.readAll().toStdString());
    };
    auto& patientService = keep(std::make_unique<PatientServiceAdapter>(db.patients(), actor_));
    auto& protocolService = keep(std::make_unique<ProtocolServiceAdapter>(
        db.protocols(), db.patients(), db.sessions(), robotDescription, actor_));
    auto& history = keep(std::make_unique<DatabaseSessionHistory>(
        db, actor_, settings_.value(QString::fromLatin1(ui::kClinicNameSetting)).toString()));
    auto& live = keep(std::make_unique<WorkerLiveSession>(db, actor_));
    live.setRobot([this] {
        const ui::Preferences preferences = ui::Preferences::load(settings_);
        return preferences.backend == ui::RobotBackend::Daq
            ? QDir::toNativeSeparators(preferences.daqConfiguration).toStdString()
            : std::string();
    });

    // Pages find each other by id when a navigation signal fires, so their order is the sidebar's.
    auto navigate = [this](const char* pageId, const char* slot, qint64 id) {
        if (QWidget* page = window_.page(QString::fromLatin1(pageId))) {
            QMetaObject::invokeMethod(page, slot, Q_ARG(qint64, id));
            window_.showPage(QString::fromLatin1(pageId));
        }
    };

    auto* patientsPage = new ui::PatientsPage(patientService, history);
    window_.addPage(QStringLiteral("patients"), tr("Patients"), patientsPage,
        {clinical::Role::Therapist, clinical::Role::Researcher});
    QObject::connect(patientsPage, &ui::PatientsPage::startSessionRequested, &window_,
        [navigate](qint64 patientId) { navigate("session", "prepareFor", patientId); });
    QObject::connect(patientsPage, &ui::PatientsPage::reviewSessionRequested, &window_,
        [navigate](qint64 sessionId) { navigate("review", "showSession", sessionId); });

    window_.addPage(QStringLiteral("protocols"), tr("Protocols"),
        new ui::ProtocolsPage(protocolService, patientService),
        {clinical::Role::Therapist, clinical::Role::Researcher});

    window_.addPage(QStringLiteral("review"), ui::ReviewPage::tr("Review"),
        new ui::ReviewPage(history), {clinical::Role::Therapist, clinical::Role::Researcher});

    // The live session: the window's emergency-stop keys reach it, the inactivity lock waits while
    // it runs, and a finished session opens in the review page.
    auto* sessionPage = new ui::SessionPage(live, patientService, protocolService);
    window_.addPage(QStringLiteral("session"), ui::SessionPage::tr("Session"), sessionPage,
        {clinical::Role::Therapist});
    QObject::connect(&window_, &ui::MainWindow::emergencyStopRequested, sessionPage,
        &ui::SessionPage::emergencyStop);
    QObject::connect(sessionPage, &ui::SessionPage::sessionActiveChanged, &window_,
        &ui::MainWindow::setLockInhibited);
    QObject::connect(
        sessionPage, &ui::SessionPage::sessionFinished, &window_, [this](qint64 sessionId) {
            if (QWidget* review = window_.page(QStringLiteral("review"))) {
                QMetaObject::invokeMethod(review, "showSession", Q_ARG(qint64, sessionId));
            }
        });
}

} // namespace genu::gui
