#pragma once

// The composition root of the clinician application (architecture.md): opens the clinic database
// (creating it with the first administrator on a first start), builds the service adapters over
// the database and the session runner, builds the pages and registers them in the main window,
// signs users in and out and locks the screen after inactivity.

#include "app/gui/account_service_adapter.hpp"
#include "app/gui/signed_in_actor.hpp"
#include "ui/shell/about_page.hpp"
#include "ui/shell/inactivity_monitor.hpp"
#include "ui/shell/main_window.hpp"
#include "ui/shell/preferences.hpp"
#include "ui/shell/theme.hpp"

#include <QCoreApplication>
#include <QSettings>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

class QApplication;

namespace genu::gui {

struct ApplicationOptions {
    std::string databaseUrl;        // --db URL; empty: app/common's default
    QString language;               // --lang en|es; empty: the settings' language
    std::optional<ui::Theme> theme; // --theme light|dark; none: the settings' theme
    QString screenshotDirectory;    // --screenshot DIR: render every page with demo data and exit
    bool screenshotSessions = true; // the demo clinic with sessions (false: records only, quick)
    bool help = false;              // --help
    bool version = false;           // --version
};

// Thrown for a bad command line; the message names the option.
class OptionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// ARGUMENTS as QCoreApplication::arguments() gives them (the program first); --help and --version
// are handled by the caller.
ApplicationOptions parseApplicationOptions(const QStringList& arguments);
QString applicationUsage();

// `genu --screenshot DIR`: seeds a demo clinic in a temporary directory and renders every
// registered page to DIR/<id>.png at 1440x900, with the first-run and sign-in dialogs
// (first-run.png, login.png). Prints the files written on standard output; returns the exit code.
int renderScreenshots(QApplication& qt, const ApplicationOptions& options);

class Application {
    Q_DECLARE_TR_FUNCTIONS(genu::gui::Application)

public:
    // SETTINGS: Genu's QSettings (app/common's identity); the application reads its preferences
    // from it and the settings page writes them.
    Application(QApplication& qt, ApplicationOptions options, QSettings& settings);
    // Over a database that is already open (tests, the demo clinic); the caller owns it.
    Application(QApplication& qt, database::ClinicDatabase& database, QSettings& settings,
        ApplicationOptions options = {});
    ~Application();
    Application(const Application&) = delete;
    Application& operator=(const Application&) = delete;

    // The interactive program: first run or login, the main window, the event loop. Returns the
    // exit code.
    int run();
    // Signs ACTOR in without a password (tests, screenshots of a demo clinic).
    void signInAs(const database::Actor& actor);
    // Shows page ID in the 1440x900 window and saves it to PATH; false when the page is not visible
    // to the signed-in role or the file cannot be written.
    bool renderPage(const QString& id, const QString& path);

    // After a successful sign-in: builds the pages (the first time) and shows the user's pages.
    void signedIn(const ui::SignedInUser& user);
    // Signs out and shows the sign-in form in the window (Quit there ends the program).
    void signOut();
    // Puts the lock screen over the pages (after inactivity, or the Lock button); the signed-in
    // user's password opens it again. Not while the session page inhibits the lock.
    void lock();
    ui::InactivityMonitor& inactivity() noexcept { return inactivity_; }
    // Applies what the settings page saved: the theme and the inactivity lock at once.
    void applyPreferences(const ui::Preferences& preferences);
    // The facts of the About page (versions, kernel, backend, database).
    ui::AboutFacts aboutFacts();

    ui::MainWindow& window() noexcept { return window_; }
    AccountServiceAdapter& accounts() noexcept { return accounts_; }
    SignedInActor& actor() noexcept { return actor_; }
    ClinicConnection& connection() noexcept { return connection_; }

private:
    void applyLook();
    void wireWindow();
    // The pages of every helper: each adds its block (adapters, page, addPage, connections).
    void addPages();
    // The administrator's pages and About, after the clinical pages in the sidebar.
    void addShellPages();
    QString robotBackendDescription() const;

    // Keeps an adapter alive as long as the application and returns it.
    template <typename T> T& keep(std::unique_ptr<T> object)
    {
        T& reference = *object;
        owned_.push_back(std::shared_ptr<void>(std::move(object)));
        return reference;
    }

    QApplication& qt_;
    ApplicationOptions options_;
    QSettings& settings_;
    SignedInActor actor_;
    ClinicConnection connection_;
    AccountServiceAdapter accounts_;
    // Before the window: the pages it owns use the adapters, so the window goes first.
    std::vector<std::shared_ptr<void>> owned_;
    ui::MainWindow window_;
    ui::InactivityMonitor inactivity_;
    bool pagesBuilt_ = false;
};

} // namespace genu::gui
