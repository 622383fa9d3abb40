// The application shell on a temporary clinic through the real account adapter: the first
// administrator, sign-in refusals and the lockout, role-dependent pages, the inactivity lock,
// the emergency-stop keys, the administrator's pages, the themes, the Spanish translation and
// `genu --screenshot`.
#include "app/gui/account_service_adapter.hpp"
#include "app/gui/application.hpp"
#include "tests/support/temporary_directory.hpp"
#include "tests/ui/clinic_fixture.hpp"
#include "ui/shell/about_page.hpp"
#include "ui/shell/audit_page.hpp"
#include "ui/shell/first_run_dialog.hpp"
#include "ui/shell/language.hpp"
#include "ui/shell/login_dialog.hpp"
#include "ui/shell/main_window.hpp"
#include "ui/shell/preferences.hpp"
#include "ui/shell/settings_page.hpp"
#include "ui/shell/theme.hpp"
#include "ui/shell/users_page.hpp"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace genu::ui {
namespace {

QApplication& qtApplication() { return *static_cast<QApplication*>(QCoreApplication::instance()); }

// The settings of one test: a temporary file, never the user's.
class TestSettings {
public:
    TestSettings()
        : settings_(QString::fromStdString(directory_.file("Genu.conf")), QSettings::IniFormat)
    {
    }
    QSettings& get() { return settings_; }

private:
    test::TemporaryDirectory directory_;
    QSettings settings_;
};

void typeInto(QLineEdit* edit, const QString& text)
{
    edit->clear();
    QTest::keyClicks(edit, text);
}

TEST(FirstRunDialog, CreatesTheAdministratorAndTheDatabaseWhenNoneExists)
{
    test::TemporaryDirectory directory;
    const std::string path = directory.file("clinic.sqlite");
    gui::SignedInActor actor;
    gui::ClinicConnection connection(
        database::ConnectionSettings::fromUrl(path), test::ClinicFixture::options());
    gui::AccountServiceAdapter accounts(connection, actor);
    ASSERT_TRUE(accounts.needsFirstAdministrator());
    EXPECT_FALSE(std::filesystem::exists(path));

    FirstRunDialog dialog(accounts);
    typeInto(dialog.nameEdit(), QStringLiteral("maria.lopez"));
    typeInto(dialog.passwordEdit(), QStringLiteral("short"));
    typeInto(dialog.confirmationEdit(), QStringLiteral("short"));
    QTest::mouseClick(dialog.createButton(), Qt::LeftButton);
    EXPECT_TRUE(dialog.message().contains(QStringLiteral("10 characters")))
        << dialog.message().toStdString();
    EXPECT_FALSE(std::filesystem::exists(path)) << "a refused password leaves no database behind";

    typeInto(dialog.passwordEdit(), QStringLiteral("a long clinic password"));
    typeInto(dialog.confirmationEdit(), QStringLiteral("a long clinic passwort"));
    QTest::mouseClick(dialog.createButton(), Qt::LeftButton);
    EXPECT_TRUE(dialog.message().contains(QStringLiteral("differ")))
        << dialog.message().toStdString();
    EXPECT_FALSE(dialog.administrator().has_value());

    typeInto(dialog.confirmationEdit(), QStringLiteral("a long clinic password"));
    QTest::mouseClick(dialog.createButton(), Qt::LeftButton);
    ASSERT_TRUE(dialog.administrator().has_value()) << dialog.message().toStdString();
    EXPECT_EQ(dialog.result(), QDialog::Accepted);
    EXPECT_EQ(dialog.administrator()->role, clinical::Role::Administrator);
    EXPECT_TRUE(actor.signedIn());
    EXPECT_FALSE(accounts.needsFirstAdministrator());
    EXPECT_TRUE(std::filesystem::exists(path));
    accounts.signOut();
    EXPECT_EQ(accounts.signIn("maria.lopez", "a long clinic password").name, "maria.lopez");
}

TEST(LoginDialog, SaysTheNameOrPasswordIsWrongWithoutSigningIn)
{
    test::ClinicFixture clinic;
    clinic.actor().signOut();
    gui::ClinicConnection connection(clinic.db());
    gui::AccountServiceAdapter accounts(connection, clinic.actor());
    LoginDialog dialog(accounts, LoginDialog::Mode::SignIn);
    dialog.show();
    typeInto(dialog.nameEdit(), QString::fromUtf8(test::ClinicFixture::kTherapistName));
    typeInto(dialog.passwordEdit(), QStringLiteral("not the password"));
    QTest::mouseClick(dialog.signInButton(), Qt::LeftButton);
    EXPECT_TRUE(dialog.message().contains(QStringLiteral("wrong")))
        << dialog.message().toStdString();
    EXPECT_FALSE(dialog.user().has_value());
    EXPECT_FALSE(clinic.actor().signedIn());
    EXPECT_TRUE(dialog.passwordEdit()->text().isEmpty());

    typeInto(dialog.passwordEdit(), QString::fromUtf8(test::ClinicFixture::kTherapistPassword));
    QTest::keyClick(dialog.passwordEdit(), Qt::Key_Return);
    ASSERT_TRUE(dialog.user().has_value()) << dialog.message().toStdString();
    EXPECT_EQ(dialog.user()->role, clinical::Role::Therapist);
    EXPECT_TRUE(clinic.actor().signedIn());
}

TEST(LoginDialog, ShowsTheLockWithItsEndAfterRepeatedFailuresEvenForTheRightPassword)
{
    test::ClinicFixture clinic;
    gui::ClinicConnection connection(clinic.db());
    gui::AccountServiceAdapter accounts(connection, clinic.actor());
    LoginDialog dialog(accounts, LoginDialog::Mode::SignIn);
    typeInto(dialog.nameEdit(), QString::fromUtf8(test::ClinicFixture::kTherapistName));
    for (int i = 0; i < database::UserRepository::kMaxFailedLogins; ++i) {
        typeInto(dialog.passwordEdit(), QStringLiteral("wrong password %1").arg(i));
        QTest::mouseClick(dialog.signInButton(), Qt::LeftButton);
    }
    EXPECT_TRUE(dialog.message().contains(QStringLiteral("locked")))
        << dialog.message().toStdString();
    typeInto(dialog.passwordEdit(), QString::fromUtf8(test::ClinicFixture::kTherapistPassword));
    QTest::mouseClick(dialog.signInButton(), Qt::LeftButton);
    EXPECT_FALSE(dialog.user().has_value());
    EXPECT_TRUE(
        dialog.message().contains(QStringLiteral("locked after too many failed sign-ins, until")))
        << dialog.message().toStdString();

    try {
        accounts.signIn(
            test::ClinicFixture::kTherapistName, test::ClinicFixture::kTherapistPassword);
        ADD_FAILURE() << "a locked account signed in";
    } catch (const SignInError& error) {
        EXPECT_EQ(error.refusal(), SignInRefusal::Locked);
        const QDateTime until = QDateTime::fromString(
            QString::fromStdString(error.lockedUntilUtc()), Qt::ISODateWithMs);
        ASSERT_TRUE(until.isValid()) << error.lockedUntilUtc();
        const qint64 minutes = QDateTime::currentDateTimeUtc().secsTo(until) / 60;
        EXPECT_GE(minutes, database::UserRepository::kLockoutMinutes - 1);
        EXPECT_LE(minutes, database::UserRepository::kLockoutMinutes);
    }
}

TEST(Application, ShowsEachRoleOnlyItsPages)
{
    test::ClinicFixture clinic;
    TestSettings settings;
    gui::Application application(qtApplication(), clinic.db(), settings.get());
    const database::Actor researcher = clinic.addUser("research.upv", clinical::Role::Researcher);

    application.signInAs(researcher);
    MainWindow& window = application.window();
    EXPECT_FALSE(window.isPageVisible(QStringLiteral("users")));
    EXPECT_FALSE(window.isPageVisible(QStringLiteral("audit")));
    EXPECT_FALSE(window.isPageVisible(QStringLiteral("settings")));
    EXPECT_TRUE(window.isPageVisible(QStringLiteral("about")));
    EXPECT_FALSE(window.showPage(QStringLiteral("users")));
    EXPECT_TRUE(window.statusText().contains(QStringLiteral("research.upv")));
    EXPECT_TRUE(window.statusText().contains(QStringLiteral("Researcher")));

    application.signInAs(clinic.administrator());
    EXPECT_TRUE(window.isPageVisible(QStringLiteral("users")));
    EXPECT_TRUE(window.showPage(QStringLiteral("users")));
    EXPECT_EQ(window.currentPageId(), QStringLiteral("users"));
    EXPECT_TRUE(window.pageIds().contains(QStringLiteral("about")));

    application.signInAs(clinic.therapist());
    EXPECT_FALSE(window.isPageVisible(QStringLiteral("users")));
    EXPECT_NE(window.currentPageId(), QStringLiteral("users"))
        << "an administrator's page stays on screen for a therapist";
}

TEST(Application, LocksAfterInactivityAndOpensAgainWithThePassword)
{
    test::ClinicFixture clinic;
    TestSettings settings;
    gui::Application application(qtApplication(), clinic.db(), settings.get());
    application.signInAs(clinic.therapist());
    application.window().show();
    application.inactivity().setTimeout(std::chrono::milliseconds(100));
    application.inactivity().restart();
    EXPECT_FALSE(application.window().isLocked());
    QTest::qWait(400);
    ASSERT_TRUE(application.window().isLocked());

    auto* form = application.window().findChild<LoginDialog*>(QStringLiteral("unlockDialog"));
    ASSERT_NE(form, nullptr);
    EXPECT_EQ(form->nameEdit()->text(), QString::fromUtf8(test::ClinicFixture::kTherapistName));
    EXPECT_TRUE(form->nameEdit()->isReadOnly());
    typeInto(form->passwordEdit(), QStringLiteral("wrong password"));
    QTest::mouseClick(form->signInButton(), Qt::LeftButton);
    EXPECT_TRUE(application.window().isLocked());
    EXPECT_FALSE(form->message().isEmpty());
    application.inactivity().setTimeout(std::chrono::minutes(10));
    typeInto(form->passwordEdit(), QString::fromUtf8(test::ClinicFixture::kTherapistPassword));
    QTest::mouseClick(form->signInButton(), Qt::LeftButton);
    EXPECT_FALSE(application.window().isLocked());
    EXPECT_TRUE(application.inactivity().counting());
    application.window().hide();
}

TEST(Application, DoesNotLockWhileThePageInhibitsTheLock)
{
    test::ClinicFixture clinic;
    TestSettings settings;
    gui::Application application(qtApplication(), clinic.db(), settings.get());
    application.signInAs(clinic.therapist());
    application.window().setLockInhibited(true);
    application.inactivity().setTimeout(std::chrono::milliseconds(50));
    application.inactivity().restart();
    QTest::qWait(250);
    EXPECT_FALSE(application.window().isLocked());
    application.window().setLockInhibited(false);
    QTest::qWait(250);
    EXPECT_TRUE(application.window().isLocked());
}

TEST(Application, SignOutShowsTheSignInFormAndAnotherUserGetsTheirPages)
{
    test::ClinicFixture clinic;
    TestSettings settings;
    gui::Application application(qtApplication(), clinic.db(), settings.get());
    application.signInAs(clinic.therapist());
    application.signOut();
    EXPECT_FALSE(clinic.actor().signedIn() && application.actor().signedIn());
    EXPECT_TRUE(application.window().isLocked());
    EXPECT_TRUE(application.window().visiblePageIds().isEmpty());
    auto* form = application.window().findChild<LoginDialog*>(QStringLiteral("loginDialog"));
    ASSERT_NE(form, nullptr);
    typeInto(form->nameEdit(), QString::fromUtf8(test::ClinicFixture::kAdministratorName));
    typeInto(form->passwordEdit(), QString::fromUtf8(test::ClinicFixture::kAdministratorPassword));
    QTest::mouseClick(form->signInButton(), Qt::LeftButton);
    EXPECT_FALSE(application.window().isLocked());
    EXPECT_TRUE(application.window().isPageVisible(QStringLiteral("users")));
}

TEST(MainWindow, EmergencyStopKeysEmitTheSignalFromAnyWidgetAndModalDialog)
{
    MainWindow window;
    auto* page = new QLineEdit();
    window.addPage(QStringLiteral("patients"), QStringLiteral("Patients"), page, {});
    window.setSignedIn(QStringLiteral("therapist"), clinical::Role::Therapist);
    QSignalSpy stops(&window, &MainWindow::emergencyStopRequested);
    QTest::keyClick(page, Qt::Key_F12);
    QTest::keyClick(page, Qt::Key_Space, Qt::ControlModifier);
    QTest::keyClick(page, Qt::Key_Space);
    EXPECT_EQ(stops.count(), 2);
    EXPECT_EQ(page->text(), QStringLiteral(" ")) << "a plain space still types";

    QDialog modal(&window);
    modal.setModal(true);
    auto* field = new QLineEdit(&modal);
    QTest::keyClick(field, Qt::Key_F12);
    EXPECT_EQ(stops.count(), 3);
    EXPECT_EQ(MainWindow::emergencyStopKeys().size(), 2);
}

TEST(MainWindow, PagesWithoutARoleAreHiddenUntilSomeoneSignsIn)
{
    MainWindow window;
    window.addPage(QStringLiteral("about"), QStringLiteral("About"), new QLabel(), {});
    EXPECT_TRUE(window.visiblePageIds().isEmpty());
    window.setSignedIn(QStringLiteral("r"), clinical::Role::Researcher);
    EXPECT_EQ(window.visiblePageIds(), QStringList{QStringLiteral("about")});
    EXPECT_EQ(window.currentPageId(), QStringLiteral("about"));
    window.setSignedOut();
    EXPECT_TRUE(window.visiblePageIds().isEmpty());
}

TEST(UsersPage, AddsDeactivatesAndUnlocksAccounts)
{
    test::ClinicFixture clinic;
    clinic.signInAsAdministrator();
    gui::ClinicConnection connection(clinic.db());
    gui::AccountServiceAdapter accounts(connection, clinic.actor());
    UsersPage page(accounts);
    page.refresh();
    EXPECT_EQ(page.table()->rowCount(), 2);

    typeInto(page.newNameEdit(), QStringLiteral("javier.ruiz"));
    page.newRoleBox()->setCurrentIndex(
        page.newRoleBox()->findData(static_cast<int>(clinical::Role::Researcher)));
    typeInto(page.newPasswordEdit(), QStringLiteral("researcher password"));
    typeInto(page.newConfirmationEdit(), QStringLiteral("researcher password"));
    QTest::mouseClick(page.addButton(), Qt::LeftButton);
    EXPECT_EQ(page.table()->rowCount(), 3) << page.message().toStdString();
    EXPECT_EQ(
        accounts.signIn("javier.ruiz", "researcher password").role, clinical::Role::Researcher);
    clinic.signInAsAdministrator();

    typeInto(page.newNameEdit(), QStringLiteral("bad name!"));
    typeInto(page.newPasswordEdit(), QStringLiteral("researcher password"));
    typeInto(page.newConfirmationEdit(), QStringLiteral("researcher password"));
    QTest::mouseClick(page.addButton(), Qt::LeftButton);
    EXPECT_TRUE(page.message().contains(QStringLiteral("may contain only")))
        << page.message().toStdString();

    ASSERT_TRUE(page.selectUser(QStringLiteral("javier.ruiz")));
    QTest::mouseClick(page.activeButton(), Qt::LeftButton);
    EXPECT_THROW(accounts.signIn("javier.ruiz", "researcher password"), SignInError);
    clinic.signInAsAdministrator();

    for (int i = 0; i < database::UserRepository::kMaxFailedLogins; ++i) {
        EXPECT_THROW(
            accounts.signIn(test::ClinicFixture::kTherapistName, "wrong password"), SignInError);
    }
    clinic.signInAsAdministrator();
    page.refresh();
    ASSERT_TRUE(page.selectUser(QString::fromUtf8(test::ClinicFixture::kTherapistName)));
    EXPECT_TRUE(page.unlockButton()->isEnabled());
    QTest::mouseClick(page.unlockButton(), Qt::LeftButton);
    EXPECT_NO_THROW(accounts.signIn(
        test::ClinicFixture::kTherapistName, test::ClinicFixture::kTherapistPassword));
    clinic.signInAsAdministrator();

    ASSERT_TRUE(page.selectUser(QString::fromUtf8(test::ClinicFixture::kTherapistName)));
    typeInto(page.resetPasswordEdit(), QStringLiteral("a new therapist password"));
    typeInto(page.resetConfirmationEdit(), QStringLiteral("a new therapist password"));
    QTest::mouseClick(page.resetButton(), Qt::LeftButton);
    EXPECT_NO_THROW(
        accounts.signIn(test::ClinicFixture::kTherapistName, "a new therapist password"));
}

TEST(AuditPage, FiltersVerifiesTheChainAndExportsWhatItShows)
{
    test::ClinicFixture clinic;
    clinic.signInAsAdministrator();
    gui::ClinicConnection connection(clinic.db());
    gui::AccountServiceAdapter accounts(connection, clinic.actor());
    AuditPage page(accounts);
    page.refresh();
    ASSERT_GT(page.table()->rowCount(), 2);
    const int all = page.table()->rowCount();

    page.actionBox()->setCurrentIndex(page.actionBox()->findData(QStringLiteral("login")));
    EXPECT_LT(page.table()->rowCount(), all);
    for (const AuditRecord& e : page.shown()) {
        EXPECT_EQ(e.action, "login");
    }
    page.actionBox()->setCurrentIndex(0);
    typeInto(page.filterEdit(), QString::fromUtf8(test::ClinicFixture::kTherapistName));
    EXPECT_GT(page.table()->rowCount(), 0);
    EXPECT_LT(page.table()->rowCount(), all);

    QTest::mouseClick(page.verifyButton(), Qt::LeftButton);
    EXPECT_TRUE(page.verdictLabel()->text().contains(QStringLiteral("intact")))
        << page.verdictLabel()->text().toStdString();

    test::TemporaryDirectory directory;
    const QString csv = QString::fromStdString(directory.file("audit.csv"));
    const std::size_t shown = page.shown().size();
    ASSERT_TRUE(page.exportTo(csv)) << page.verdictLabel()->text().toStdString();
    QFile file(csv);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().split('\n');
    EXPECT_TRUE(lines.front().startsWith("seq,at,user,action"));
    EXPECT_EQ(static_cast<std::size_t>(lines.size()), shown + 2) << "header, rows, final newline";
    const std::vector<AuditRecord> trail = accounts.auditTrail(1, 100000);
    const auto exported = std::find_if(trail.begin(), trail.end(), [&](const AuditRecord& e) {
        return e.action == "export" && e.detail.find(csv.toStdString()) != std::string::npos;
    });
    EXPECT_NE(exported, trail.end()) << "the export is itself audited";
}

TEST(AuditPage, ReportsAnAlteredChainWithTheEntry)
{
    test::ClinicFixture clinic;
    clinic.signInAsAdministrator();
    // Someone with the file bypasses the triggers and edits an entry.
    clinic.db().connection().execute(
        QStringLiteral("DROP TRIGGER IF EXISTS audit_log_no_update"), "test");
    database::Query tamper(clinic.db().connection(),
        QStringLiteral("UPDATE audit_log SET detail = 'edited' WHERE seq = 2"));
    tamper.exec("tampering");
    gui::ClinicConnection connection(clinic.db());
    gui::AccountServiceAdapter accounts(connection, clinic.actor());
    AuditPage page(accounts);
    QTest::mouseClick(page.verifyButton(), Qt::LeftButton);
    EXPECT_TRUE(page.verdictLabel()->text().contains(QStringLiteral("altered at entry #2")))
        << page.verdictLabel()->text().toStdString();
}

TEST(SettingsPage, StoresThePreferencesAndRefusesADaqBackendWithoutItsFile)
{
    TestSettings settings;
    SettingsPage page(settings.get(), QStringLiteral("/tmp/clinic.sqlite"));
    QSignalSpy changed(&page, &SettingsPage::preferencesChanged);
    page.daqButton()->setChecked(true);
    typeInto(page.daqConfigurationEdit(), QStringLiteral("/nonexistent/daq.json"));
    EXPECT_FALSE(page.save());
    EXPECT_EQ(changed.count(), 0);
    EXPECT_EQ(Preferences::load(settings.get()).backend, RobotBackend::Twin);

    page.twinButton()->setChecked(true);
    page.themeBox()->setCurrentIndex(page.themeBox()->findData(QStringLiteral("dark")));
    page.lockBox()->setValue(5);
    page.languageBox()->setCurrentIndex(page.languageBox()->findData(QStringLiteral("es")));
    EXPECT_TRUE(page.save());
    EXPECT_EQ(changed.count(), 1);
    const Preferences stored = Preferences::load(settings.get());
    EXPECT_EQ(stored.theme, Theme::Dark);
    EXPECT_EQ(stored.lockMinutes, 5);
    EXPECT_EQ(stored.language, QStringLiteral("es"));
    EXPECT_TRUE(page.message().contains(QStringLiteral("next start")));
}

TEST(Theme, SwitchesThePaletteBetweenLightAndDark)
{
    applyTheme(qtApplication(), Theme::Dark);
    EXPECT_EQ(currentTheme(), Theme::Dark);
    EXPECT_LT(QApplication::palette().color(QPalette::Window).lightness(), 80);
    EXPECT_GT(QApplication::palette().color(QPalette::WindowText).lightness(), 180);
    EXPECT_FALSE(qtApplication().styleSheet().isEmpty());
    applyTheme(qtApplication(), Theme::Light);
    EXPECT_EQ(currentTheme(), Theme::Light);
    EXPECT_GT(QApplication::palette().color(QPalette::Window).lightness(), 200);
    EXPECT_LT(QApplication::palette().color(QPalette::WindowText).lightness(), 80);
}

TEST(Language, SpanishTranslatesTheShell)
{
    ASSERT_TRUE(installLanguage(qtApplication(), QStringLiteral("es")));
    EXPECT_EQ(QCoreApplication::translate("genu::ui::MainWindow", "Sign &out"),
        QStringLiteral("Cerrar &sesión"));
    MainWindow window;
    window.setSignedIn(QStringLiteral("ana"), clinical::Role::Therapist);
    EXPECT_TRUE(window.statusText().contains(QStringLiteral("Terapeuta")))
        << window.statusText().toStdString();
    ASSERT_TRUE(installLanguage(qtApplication(), QStringLiteral("en")));
    EXPECT_EQ(QCoreApplication::translate("genu::ui::MainWindow", "Sign &out"),
        QStringLiteral("Sign &out"));
    EXPECT_FALSE(installLanguage(qtApplication(), QStringLiteral("xx")));
}

TEST(ApplicationOptions, ParsesTheOptionsAndNamesTheBadOne)
{
    const gui::ApplicationOptions o =
        gui::parseApplicationOptions({QStringLiteral("genu"), QStringLiteral("--db"),
            QStringLiteral("/tmp/x.sqlite"), QStringLiteral("--lang=es"), QStringLiteral("--theme"),
            QStringLiteral("dark"), QStringLiteral("--screenshot"), QStringLiteral("/tmp/shots")});
    EXPECT_EQ(o.databaseUrl, "/tmp/x.sqlite");
    EXPECT_EQ(o.language, QStringLiteral("es"));
    EXPECT_EQ(o.theme, Theme::Dark);
    EXPECT_EQ(o.screenshotDirectory, QStringLiteral("/tmp/shots"));
    try {
        gui::parseApplicationOptions(
            {QStringLiteral("genu"), QStringLiteral("--theme"), QStringLiteral("purple")});
        ADD_FAILURE() << "a bad theme was accepted";
    } catch (const gui::OptionError& error) {
        EXPECT_NE(std::string(error.what()).find("--theme"), std::string::npos);
    }
    EXPECT_THROW(gui::parseApplicationOptions(
                     {QStringLiteral("genu"), QStringLiteral("--lang"), QStringLiteral("fr")}),
        gui::OptionError);
    EXPECT_THROW(gui::parseApplicationOptions({QStringLiteral("genu"), QStringLiteral("--colour")}),
        gui::OptionError);
}

TEST(Screenshots, WriteEveryPageAndTheDialogsAsPicturesWithContent)
{
    test::TemporaryDirectory directory;
    gui::ApplicationOptions options;
    options.screenshotDirectory = QString::fromStdString(directory.file("shots"));
    options.screenshotSessions =
        false; // the sessions take the twin's time; the pages are what is tested
    ASSERT_EQ(gui::renderScreenshots(qtApplication(), options), 0);
    const QDir shots(options.screenshotDirectory);
    for (const QString& id :
        {QStringLiteral("first-run"), QStringLiteral("login"), QStringLiteral("users"),
            QStringLiteral("audit"), QStringLiteral("settings"), QStringLiteral("about")}) {
        const QImage image(shots.filePath(id + QStringLiteral(".png")));
        ASSERT_FALSE(image.isNull()) << id.toStdString();
        if (id != QStringLiteral("first-run") && id != QStringLiteral("login")) {
            EXPECT_EQ(image.width(), 1440) << id.toStdString();
            EXPECT_EQ(image.height(), 900) << id.toStdString();
        }
        // Text, icons and tables: many colours (anti-aliasing), not a blank window.
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 3) {
            for (int x = 0; x < image.width(); x += 3) {
                colours.insert(image.pixel(x, y));
            }
        }
        EXPECT_GT(colours.size(), 40) << id.toStdString();
    }
}

} // namespace
} // namespace genu::ui
