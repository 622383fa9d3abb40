// Issue 7's first "Done when": a newcomer, without reading code, creates the administrator, adds a
// patient, runs a passive and an active exercise, watches the leg mass being estimated, stops,
// reviews them and exports their PDF reports (the active one's effort in its summary). The active
// exercise is the guided template, its guidance changed live (issue 15). Driven through
// gui::Application (the composition the genu binary runs, from its first start without a database)
// with what a user does: widgets found by the text on screen (labels, buttons, sidebar entries),
// typing into fields, clicks, and the modal dialogs answered as they appear. The one thing a user
// does not do: the session page runs on the fast clock, so that two exercises fit in a test.
#include "app/gui/application.hpp"
#include "tests/support/temporary_directory.hpp"
#include "ui/charts/time_series_plot.hpp"
#include "ui/session/live_charts.hpp"
#include "ui/session/session_page.hpp"
#include "ui/shell/first_run_dialog.hpp"
#include "ui/shell/main_window.hpp"

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QSettings>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace genu::gui {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kTimeoutMs = 60000; // generous: a loaded 2-core machine runs the twin slowly
constexpr int kPollMs = 20;

constexpr const char* kAdministrator = "clinic.admin";
constexpr const char* kAdministratorPassword = "the knee robot clinic 2026";
constexpr const char* kTherapist = "maria.lopez";
constexpr const char* kTherapistPassword = "flexion and extension daily";
constexpr const char* kMrn = "HCV-200001";

// A label or button text as the user reads it: without the mnemonic marks.
QString plain(QString text)
{
    return text.replace(QStringLiteral("&&"), QStringLiteral("\x01"))
        .remove(QLatin1Char('&'))
        .replace(QLatin1Char('\x01'), QLatin1Char('&'));
}

// Polls (letting the event loop run) until DONE or the timeout; never a fixed sleep.
bool waitUntil(const std::function<bool()>& done, int timeoutMs = kTimeoutMs)
{
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs);
    while (!done()) {
        if (Clock::now() > deadline) {
            return done();
        }
        QTest::qWait(kPollMs);
    }
    return true;
}

// The button under ROOT whose text reads TEXT, a shown one first.
QAbstractButton* button(QWidget* root, const QString& text)
{
    QAbstractButton* hidden = nullptr;
    for (QAbstractButton* b : root->findChildren<QAbstractButton*>()) {
        if (plain(b->text()) == text) {
            if (b->isVisible()) {
                return b;
            }
            hidden = hidden != nullptr ? hidden : b;
        }
    }
    return hidden;
}

// The field under ROOT labelled LABEL (a label with that text whose buddy is the field).
template <typename T> T* field(QWidget* root, const QString& label)
{
    for (QLabel* l : root->findChildren<QLabel*>()) {
        if (l->buddy() != nullptr && plain(l->text()).trimmed() == label) {
            if (T* f = qobject_cast<T*>(l->buddy())) {
                return f;
            }
        }
    }
    return nullptr;
}

QLabel* labelStartingWith(QWidget* root, const QString& prefix)
{
    for (QLabel* l : root->findChildren<QLabel*>()) {
        if (l->isVisible() && l->text().startsWith(prefix)) {
            return l;
        }
    }
    return nullptr;
}

QGroupBox* group(QWidget* root, const QString& title)
{
    for (QGroupBox* g : root->findChildren<QGroupBox*>()) {
        if (plain(g->title()) == title) {
            return g;
        }
    }
    return nullptr;
}

void click(QAbstractButton* b)
{
    // Near the left edge: a check box reacts on its box and text, not on the empty rest of its row.
    QTest::mouseClick(b, Qt::LeftButton, {}, QPoint(b->height() / 2, b->height() / 2));
}

void type(QLineEdit* edit, const QString& text)
{
    edit->setFocus();
    edit->selectAll();
    QTest::keyClicks(edit, text);
}

void type(QAbstractSpinBox* box, const QString& text)
{
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Tab);
}

// Picks the entry of BOX that contains TEXT, as a click in its list does.
bool choose(QComboBox* box, const QString& text)
{
    const int i = box->findText(text, Qt::MatchContains);
    if (i < 0) {
        return false;
    }
    box->setCurrentIndex(i);
    return true;
}

void clickIndex(QAbstractItemView* view, const QModelIndex& index)
{
    view->scrollTo(index);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->visualRect(index).center());
}

QStringList items(const QListWidget* list)
{
    QStringList out;
    for (int i = 0; i < list->count(); ++i) {
        out << list->item(i)->text();
    }
    return out;
}

// Page objects of the PDF: "/Type /Page" not followed by "s" (which would be the page tree).
int pageObjects(const QByteArray& pdf)
{
    int n = 0;
    for (qsizetype at = pdf.indexOf("/Type /Page"); at >= 0;
         at = pdf.indexOf("/Type /Page", at + 1)) {
        n += pdf.mid(at + 11, 1) != "s" ? 1 : 0;
    }
    return n;
}

// Answers the next modal dialog of type T with ANSWER (a timer polls for it, since the code that
// opens it blocks in exec()); rejects it, failing, when ANSWER leaves it open.
template <typename T> class ModalAnswer {
public:
    ModalAnswer(std::string step, std::function<void(T&)> answer)
        : step_(std::move(step)), answer_(std::move(answer))
    {
        timer_.setInterval(kPollMs);
        QObject::connect(&timer_, &QTimer::timeout, [this] { poll(); });
        timer_.start();
        deadline_ = Clock::now() + std::chrono::milliseconds(kTimeoutMs);
    }
    bool answered() const noexcept { return answered_; }

private:
    void poll()
    {
        auto* dialog = qobject_cast<T*>(QApplication::activeModalWidget());
        if (dialog == nullptr) {
            if (Clock::now() > deadline_) {
                timer_.stop();
            }
            return;
        }
        timer_.stop();
        answered_ = true;
        answer_(*dialog);
        if (dialog->isVisible()) {
            ADD_FAILURE() << step_ << ": the dialog '" << dialog->windowTitle().toStdString()
                          << "' stayed open; rejected";
            dialog->reject();
        }
    }

    std::string step_;
    std::function<void(T&)> answer_;
    QTimer timer_;
    Clock::time_point deadline_;
    bool answered_ = false;
};

class NewcomerFlow {
public:
    NewcomerFlow(Application& app, const test::TemporaryDirectory& directory)
        : app_(app), directory_(directory)
    {
    }

    // Step 1 runs inside the first-run dialog's exec(); the rest once the main window shows.
    void begin()
    {
        deadline_ = Clock::now() + std::chrono::milliseconds(kTimeoutMs);
        QTimer::singleShot(0, [this] { firstRun(); });
    }

    bool completed() const noexcept { return completed_; }

private:
    ui::MainWindow& window() { return app_.window(); }

    void firstRun()
    {
        auto* dialog = qobject_cast<ui::FirstRunDialog*>(QApplication::activeModalWidget());
        if (dialog == nullptr) {
            if (Clock::now() > deadline_) {
                ADD_FAILURE()
                    << "step 1: no first-run dialog appeared on a start without a database";
                if (QWidget* other = QApplication::activeModalWidget()) {
                    other->close();
                }
                return;
            }
            QTimer::singleShot(kPollMs, [this] { firstRun(); });
            return;
        }
        createAdministrator(*dialog);
        if (dialog->isVisible()) {
            dialog->reject();
            return;
        }
        QTimer::singleShot(0, [this] { whenWindowShows(); });
    }

    void createAdministrator(ui::FirstRunDialog& dialog)
    {
        auto* name = field<QLineEdit>(&dialog, "Name:");
        auto* password = field<QLineEdit>(&dialog, "Password:");
        auto* repeat = field<QLineEdit>(&dialog, "Repeat password:");
        QAbstractButton* create = button(&dialog, "Create administrator");
        ASSERT_TRUE(name && password && repeat && create)
            << "step 1: the first-run dialog lacks a labelled field or its button";
        type(name, kAdministrator);
        type(password, kAdministratorPassword);
        type(repeat, QStringLiteral("a different sentence"));
        click(create);
        ASSERT_TRUE(dialog.isVisible()) << "step 1: two different passwords were accepted";
        ASSERT_FALSE(dialog.message().isEmpty()) << "step 1: no message says the passwords differ";
        type(repeat, kAdministratorPassword);
        click(create);
        ASSERT_FALSE(dialog.isVisible())
            << "step 1: the administrator was not created: " << dialog.message().toStdString();
    }

    void whenWindowShows()
    {
        if (!window().isVisible() || QApplication::activeModalWidget() != nullptr) {
            if (Clock::now() > deadline_) {
                ADD_FAILURE()
                    << "step 1: the main window did not show after the administrator was created";
                QCoreApplication::exit(1);
                return;
            }
            QTimer::singleShot(kPollMs, [this] { whenWindowShows(); });
            return;
        }
        script();
        // Nothing may run on: the session page ends a live session when the application closes.
        QCoreApplication::exit(0);
    }

    void script()
    {
        const auto started = Clock::now();
        const auto lap = [&](const char* step) {
            std::printf("[ newcomer ] %s after %.1f s\n", step,
                std::chrono::duration<double>(Clock::now() - started).count());
        };
        ASSERT_EQ(window().signedInRole(), clinical::Role::Administrator)
            << "step 1: the window is not the administrator's";
        addTherapistAndSignIn();
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        lap("step 2 signed in as the therapist");
        // Sessions on the fast clock (the one thing a user does not choose): tests fit two
        // exercises.
        auto* session = qobject_cast<ui::SessionPage*>(window().page("session"));
        ASSERT_NE(session, nullptr) << "step 3: no session page";
        session->setClockMode(ui::ClockMode::Fast);

        addPatient();
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        lap("step 2 patient added");
        startSessionFromPatients();
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        const std::optional<qint64> passive =
            runExercise("step 3 (passive)", "Flexion-extension with rotations",
                {"WLS", "passive", "window least squares"}, "estimator WLS");
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        lap("step 3 passive session recorded");

        startSessionFromPatients();
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        const std::optional<qint64> active =
            runExercise("step 4 (active, guided)", "Active-assisted flexion-extension (guided)",
                {"RLS", "active", "recursive least squares"}, "estimator RLS", 20);
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        lap("step 4 active session recorded");

        reviewAndExport(*passive, *active);
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        lap("step 5 report exported");
        completed_ = true;
    }

    // The sidebar entry TITLE, clicked.
    void navigate(const std::string& step, const QString& title, const QString& pageId)
    {
        auto* navigation = window().findChild<QListWidget*>(QStringLiteral("genuNavigation"));
        ASSERT_NE(navigation, nullptr) << step << ": no sidebar";
        QListWidgetItem* entry = nullptr;
        for (int i = 0; i < navigation->count(); ++i) {
            if (!navigation->item(i)->isHidden() && navigation->item(i)->text() == title) {
                entry = navigation->item(i);
            }
        }
        ASSERT_NE(entry, nullptr) << step << ": the sidebar has no entry '" << title.toStdString()
                                  << "' for this role; it shows "
                                  << window().visiblePageIds().join(", ").toStdString();
        clickIndex(navigation, navigation->model()->index(navigation->row(entry), 0));
        ASSERT_EQ(window().currentPageId().toStdString(), pageId.toStdString())
            << step << ": clicking '" << title.toStdString() << "' did not show the page";
    }

    void addTherapistAndSignIn()
    {
        const std::string step = "step 2 (therapist account)";
        // Only a therapist runs sessions (the administrator manages accounts), so the administrator
        // adds one and hands over the workstation.
        ASSERT_FALSE(window().isPageVisible("session"))
            << step << ": the administrator sees the session page";
        navigate(step, "Users", "users");
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        QWidget* users = window().page("users");
        QGroupBox* box = group(users, "New account");
        ASSERT_NE(box, nullptr) << step << ": no 'New account' form";
        auto* name = field<QLineEdit>(box, "Name:");
        auto* role = field<QComboBox>(box, "Role:");
        auto* password = field<QLineEdit>(box, "Password:");
        auto* repeat = field<QLineEdit>(box, "Repeat:");
        QAbstractButton* add = button(box, "Add account");
        ASSERT_TRUE(name && role && password && repeat && add)
            << step << ": the new-account form lacks a labelled field";
        type(name, kTherapist);
        ASSERT_TRUE(choose(role, "Therapist")) << step << ": no therapist role";
        type(password, kTherapistPassword);
        type(repeat, kTherapistPassword);
        click(add);
        auto* message = users->findChild<QLabel*>(QStringLiteral("usersMessage"));
        ASSERT_TRUE(message && message->text().contains("added"))
            << step
            << ": the account was not added: " << (message ? message->text().toStdString() : "");

        auto* signOut = window().findChild<QToolButton*>(QStringLiteral("genuSignOutButton"));
        ASSERT_NE(signOut, nullptr) << step << ": no sign-out button";
        click(signOut);
        ASSERT_TRUE(window().isLocked()) << step << ": signing out did not show the sign-in form";
        auto* login = window().findChild<QDialog*>(QStringLiteral("loginDialog"));
        ASSERT_NE(login, nullptr) << step << ": no sign-in form";
        auto* user = field<QLineEdit>(login, "User:");
        auto* secret = field<QLineEdit>(login, "Password:");
        QAbstractButton* signIn = button(login, "Sign in");
        ASSERT_TRUE(user && secret && signIn)
            << step << ": the sign-in form lacks a labelled field";
        type(user, kTherapist);
        type(secret, kTherapistPassword);
        click(signIn);
        ASSERT_TRUE(waitUntil([&] { return !window().isLocked(); }))
            << step << ": the therapist could not sign in";
        ASSERT_EQ(window().signedInRole(), clinical::Role::Therapist) << step;
        ASSERT_TRUE(window().isPageVisible("session"))
            << step << ": the therapist does not see the session page";
    }

    void addPatient()
    {
        const std::string step = "step 2 (patient)";
        navigate(step, "Patients", "patients");
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        QWidget* patients = window().page("patients");
        QAbstractButton* add = button(patients, "New patient");
        ASSERT_TRUE(add && add->isEnabled()) << step << ": no enabled 'New patient' button";
        click(add);
        auto* mrn = field<QLineEdit>(patients, "Record number:");
        auto* given = field<QLineEdit>(patients, "Given name:");
        auto* family = field<QLineEdit>(patients, "Family name:");
        auto* birth = field<QDateEdit>(patients, "Birth date:");
        auto* sex = field<QComboBox>(patients, "Sex:");
        auto* side = field<QComboBox>(patients, "Affected side:");
        auto* diagnosis = field<QLineEdit>(patients, "Diagnosis:");
        auto* category = field<QComboBox>(patients, "Diagnosis category:");
        auto* bodyMass = field<QDoubleSpinBox>(patients, "Body mass:");
        auto* height = field<QDoubleSpinBox>(patients, "Height:");
        auto* consent = qobject_cast<QCheckBox*>(
            button(patients, "The patient gave informed consent to treatment and recording"));
        ASSERT_TRUE(mrn && given && family && birth && sex && side && diagnosis && category &&
            bodyMass && height && consent)
            << step << ": the patient form lacks a labelled field";
        ASSERT_TRUE(mrn->isVisible()) << step << ": 'New patient' did not open the form";

        // Everything but the record number: the form says what is missing and saves nothing.
        type(given, QStringLiteral("Lucia"));
        type(family, QStringLiteral("Ferrer Marti"));
        type(birth, QStringLiteral("1984-05-21"));
        ASSERT_EQ(birth->date(), QDate(1984, 5, 21))
            << step << ": typing the birth date gave " << birth->text().toStdString();
        ASSERT_TRUE(
            choose(sex, "Female") && choose(side, "Right") && choose(category, "ACL-deficient"))
            << step;
        type(diagnosis, QStringLiteral("ACL rupture, conservative treatment"));
        type(bodyMass, QStringLiteral("64.5"));
        type(height, QStringLiteral("168"));
        click(consent);
        ASSERT_TRUE(consent->isChecked()) << step << ": the consent box did not tick";
        QAbstractButton* save = button(patients, "Save");
        ASSERT_NE(save, nullptr) << step << ": no Save button";
        click(save);
        auto* mrnError = patients->findChild<QLabel*>(QStringLiteral("error_mrn"));
        ASSERT_TRUE(mrnError && mrnError->isVisible() && !mrnError->text().isEmpty())
            << step << ": no message next to the empty record number";
        ASSERT_TRUE(mrn->isVisible())
            << step << ": the form closed although the record number is missing";

        type(mrn, kMrn);
        click(save);
        auto* table = patients->findChild<QTableView*>(QStringLiteral("patientsTable"));
        ASSERT_NE(table, nullptr) << step;
        ASSERT_TRUE(table->isVisible())
            << step << ": the form did not close on Save: " << mrnError->text().toStdString();
        // One row: the refused attempt saved nothing.
        ASSERT_EQ(table->model()->rowCount(), 1)
            << step << ": the list holds another record than the one saved";
        const QModelIndex first = table->model()->index(0, 0);
        bool listed = false;
        for (int column = 0; column < table->model()->columnCount(); ++column) {
            listed =
                listed || table->model()->index(0, column).data().toString() == QLatin1String(kMrn);
        }
        ASSERT_TRUE(listed) << step << ": the list does not show " << kMrn;
        clickIndex(table, first);
    }

    void startSessionFromPatients()
    {
        const std::string step = "step 3 (start from the patient)";
        navigate(step, "Patients", "patients");
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        QWidget* patients = window().page("patients");
        auto* table = patients->findChild<QTableView*>(QStringLiteral("patientsTable"));
        ASSERT_TRUE(table && table->model()->rowCount() == 1)
            << step << ": the patient list is not the one patient";
        clickIndex(table, table->model()->index(0, 0));
        QAbstractButton* start = button(patients, "Start session");
        ASSERT_TRUE(start && start->isEnabled())
            << step << ": no enabled 'Start session' for the selected patient";
        click(start);
        ASSERT_EQ(window().currentPageId().toStdString(), "session")
            << step << ": 'Start session' did not open the session page";
        QListWidget* list = nullptr;
        for (QListWidget* l : window().page("session")->findChildren<QListWidget*>()) {
            list = l->accessibleName() == QLatin1String("Patients") ? l : list;
        }
        ASSERT_TRUE(list && list->currentItem() && list->currentItem()->text().contains(kMrn))
            << step << ": the session page did not select the patient";
    }

    // What the live view shows, for a failure message.
    std::string describeLive(ui::SessionPage& page)
    {
        std::string out = "\n  view " + std::to_string(static_cast<int>(page.view()));
        for (QLabel* l : page.findChildren<QLabel*>()) {
            if (l->isVisible() && !l->text().isEmpty()) {
                out += "\n  label: " + l->text().left(300).toStdString();
            }
        }
        for (const QString& line : items(page.eventLog())) {
            out += "\n  event: " + line.toStdString();
        }
        const QList<QPointF> mass = page.charts()->legMassPlot()->drawnPoints(0);
        out += "\n  leg-mass points drawn: " + std::to_string(mass.size());
        if (!mass.isEmpty()) {
            out += ", last " + std::to_string(mass.back().y()) + " kg at " +
                std::to_string(mass.back().x()) + " s";
        }
        return out;
    }

    // guideTo: a guided exercise, its guidance changed live to this (%) while it runs.
    // s of session time: the guided template's weighing (its warm-up) is over by then.
    static constexpr double kPastTheWeighingS = 40.0;

    // The Guidance box of the live view, typed into as a therapist does; the worker confirms the
    // new guidance in the session's events. Then the exercise runs past the weighing.
    void changeGuidance(const std::string& step, ui::SessionPage& page, int percent)
    {
        auto* guidance = field<QSpinBox>(&page, "Guidance:");
        ASSERT_NE(guidance, nullptr) << step << ": the live view has no Guidance box";
        ASSERT_TRUE(guidance->isVisible()) << step << ": the Guidance box is hidden";
        EXPECT_EQ(guidance->value(), 50) << step << ": not the protocol's guidance";
        guidance->setFocus();
        guidance->selectAll();
        QTest::keyClicks(guidance, QString::number(percent));
        QTest::keyClick(guidance, Qt::Key_Return);
        const QString said = QStringLiteral("guidance set to %1 %").arg(percent);
        const auto confirmed = [&] {
            int lines = 0;
            for (int i = 0; i < page.eventLog()->count(); ++i) {
                lines += page.eventLog()->item(i)->text().contains(said) ? 1 : 0;
            }
            return lines >= 2; // the therapist's line and the worker's event
        };
        ASSERT_TRUE(waitUntil(confirmed)) << step << ": the session did not confirm '"
                                          << said.toStdString() << "'" << describeLive(page);
        std::printf("[ newcomer ] %s: guidance changed live to %d %%\n", step.c_str(), percent);
        // Past the weighing, the patient works at the new guidance: the effort plot draws it.
        ui::TimeSeriesPlot* effort = page.charts()->effortPlot();
        const auto working = [&] {
            const QList<QPointF> points = effort->drawnPoints(0);
            return !points.isEmpty() && points.back().x() > kPastTheWeighingS;
        };
        ASSERT_TRUE(effort->isVisible()) << step << ": the live view shows no effort plot";
        ASSERT_TRUE(waitUntil(working)) << step << ": no effort drawn after " << kPastTheWeighingS
                                        << " s" << describeLive(page);
    }

    std::optional<qint64> runExercise(const std::string& step, const QString& protocol,
        const QStringList& reasonWords, const QString& liveEstimator,
        std::optional<int> guideTo = std::nullopt)
    {
        auto* page = qobject_cast<ui::SessionPage*>(window().page("session"));
        auto* protocolBox = field<QComboBox>(page, "Protocol:");
        EXPECT_NE(protocolBox, nullptr) << step << ": no protocol chooser";
        if (protocolBox == nullptr) {
            return std::nullopt;
        }
        EXPECT_TRUE(choose(protocolBox, protocol))
            << step << ": the protocol chooser has no '" << protocol.toStdString() << "'";
        QLabel* reason = labelStartingWith(page, "Automatic choice:");
        EXPECT_NE(reason, nullptr) << step << ": the estimator's automatic choice is not explained";
        if (reason == nullptr || ::testing::Test::HasFailure()) {
            return std::nullopt;
        }
        for (const QString& word : reasonWords) {
            EXPECT_TRUE(reason->text().contains(word))
                << step << ": the estimator reason '" << reason->text().toStdString()
                << "' does not say '" << word.toStdString() << "'";
        }
        QAbstractButton* preflight = button(page, "Run pre-flight check");
        QAbstractButton* start = button(page, "Start session");
        if (preflight == nullptr || start == nullptr) {
            ADD_FAILURE() << step << ": no pre-flight or start button";
            return std::nullopt;
        }
        click(preflight);
        if (!start->isEnabled()) {
            std::string checks;
            auto* list = page->findChild<QTreeWidget*>();
            for (int i = 0; list != nullptr && i < list->topLevelItemCount(); ++i) {
                const QTreeWidgetItem* item = list->topLevelItem(i);
                checks += "\n  " + item->text(0).toStdString() + " " + item->text(1).toStdString() +
                    ": " + item->text(2).toStdString();
            }
            ADD_FAILURE() << step << ": the pre-flight check did not pass:" << checks
                          << describeLive(*page);
            return std::nullopt;
        }
        click(start);
        if (page->view() != ui::SessionPage::View::Live) {
            ADD_FAILURE() << step << ": Start did not show the live view" << describeLive(*page);
            return std::nullopt;
        }

        // Watching: the samples arrive and the leg-mass plot draws a kilogram estimate.
        ui::TimeSeriesPlot* mass = page->charts()->legMassPlot();
        const auto estimated = [&] {
            const QList<QPointF> points = mass->drawnPoints(0);
            return !points.isEmpty() && std::isfinite(points.back().y()) &&
                points.back().y() >= 1.0 && points.back().y() <= 30.0;
        };
        if (!waitUntil(estimated)) {
            ADD_FAILURE() << step << ": no plausible leg-mass estimate (1..30 kg) was drawn within "
                          << kTimeoutMs / 1000 << " s" << describeLive(*page);
            return std::nullopt;
        }
        {
            const QList<QPointF> points = mass->drawnPoints(0);
            std::printf("[ newcomer ] %s: leg mass %.2f kg at t = %.1f s (first drawn %.2f kg at "
                        "%.1f s, %lld points)\n",
                step.c_str(), points.back().y(), points.back().x(), points.front().y(),
                points.front().x(), static_cast<long long>(points.size()));
            // An estimate that evolves with the exercise, not one value painted once.
            EXPECT_GT(points.back().x(), points.front().x())
                << step << ": the leg-mass plot holds a single instant";
        }
        EXPECT_GT(page->samplesTaken(), 0u) << step;
        if (guideTo) {
            changeGuidance(step, *page, *guideTo);
            if (::testing::Test::HasFatalFailure()) {
                return std::nullopt;
            }
        }
        EXPECT_FALSE(page->charts()->trackingErrorPlot()->drawnPoints(0).isEmpty())
            << step << ": no tracking error drawn";
        EXPECT_NE(labelStartingWith(page, liveEstimator), nullptr)
            << step << ": the live view does not say '" << liveEstimator.toStdString() << "'"
            << describeLive(*page);
        if (page->view() != ui::SessionPage::View::Live) {
            ADD_FAILURE() << step << ": the exercise ended before it could be stopped"
                          << describeLive(*page);
            return std::nullopt;
        }

        // Stop: the robot decelerates and holds; the session ends by itself or with End session.
        QAbstractButton* stop = button(page, "Stop");
        QAbstractButton* end = button(page, "End session");
        if (stop == nullptr || end == nullptr || !stop->isEnabled()) {
            ADD_FAILURE() << step << ": no enabled Stop button" << describeLive(*page);
            return std::nullopt;
        }
        click(stop);
        const auto summary = [&] { return page->view() == ui::SessionPage::View::Summary; };
        if (!waitUntil([&] { return summary() || end->isEnabled(); })) {
            ADD_FAILURE() << step
                          << ": after Stop the session neither ended nor offered End session"
                          << describeLive(*page);
            return std::nullopt;
        }
        if (!summary()) {
            click(end);
        }
        if (!waitUntil(summary)) {
            ADD_FAILURE() << step << ": the summary did not show after the session ended"
                          << describeLive(*page);
            return std::nullopt;
        }
        const QString text = page->summaryLabel()->text();
        const QRegularExpressionMatch saved =
            QRegularExpression(QStringLiteral("#(\\d+) \\(saved\\)")).match(text);
        if (!saved.hasMatch()) {
            ADD_FAILURE() << step << ": the summary does not say the session was saved: "
                          << text.toStdString();
            return std::nullopt;
        }
        // Stopped within seconds: a leg still being weighed is not measured, and the summary says
        // why.
        const QRegularExpressionMatch kg =
            QRegularExpression(QStringLiteral("Leg mass</b></td><td>leg ([0-9.]+) kg")).match(text);
        const bool notYet = text.contains(QStringLiteral("leg mass not measured: "));
        EXPECT_TRUE(kg.hasMatch() || notYet)
            << step << ": the summary gives no leg mass and no reason: " << text.toStdString();
        if (kg.hasMatch()) {
            const double value = kg.captured(1).toDouble();
            EXPECT_TRUE(value >= 1.0 && value <= 30.0)
                << step << ": the summary's leg mass " << value << " kg is implausible";
        }
        EXPECT_TRUE(text.contains("stopped") || text.contains("finished"))
            << step << ": " << text.toStdString();
        return saved.captured(1).toLongLong();
    }

    void reviewAndExport(qint64 passive, qint64 active)
    {
        const std::string step = "step 5 (review)";
        navigate(step, "Review", "review");
        if (::testing::Test::HasFatalFailure()) {
            return;
        }
        QWidget* review = window().page("review");
        auto* sessions = review->findChild<QTableWidget*>(QStringLiteral("reviewSessionTable"));
        ASSERT_NE(sessions, nullptr) << step;
        std::optional<int> passiveRow;
        QStringList listed;
        for (int r = 0; r < sessions->rowCount(); ++r) {
            const QString id = sessions->item(r, 0)->text();
            listed << id;
            if (id == QString::number(passive)) {
                passiveRow = r;
            }
        }
        ASSERT_TRUE(passiveRow && listed.contains(QString::number(active)))
            << step << ": the session list shows " << listed.join(", ").toStdString()
            << ", not both sessions " << passive << " and " << active;
        for (int r = 0; r < sessions->rowCount(); ++r) {
            // Both were stopped by the therapist before their end.
            EXPECT_EQ(sessions->item(r, 3)->text().toStdString(), "stopped")
                << step << ": session " << listed[r].toStdString();
        }
        clickIndex(sessions, sessions->model()->index(*passiveRow, 1));
        auto* title = review->findChild<QLabel*>(QStringLiteral("reviewTitle"));
        ASSERT_TRUE(title && title->text().startsWith(QStringLiteral("Session %1:").arg(passive)))
            << step << ": clicking the passive session did not open it: "
            << (title ? title->text().toStdString() : "");

        QAbstractButton* report = button(review, "Report (PDF)...");
        auto* tabs = review->findChild<QTabWidget*>();
        ASSERT_TRUE(report && tabs) << step << ": no report button";
        for (int i = 0; i < tabs->count(); ++i) {
            if (tabs->widget(i)->isAncestorOf(report)) {
                QTest::mouseClick(
                    tabs->tabBar(), Qt::LeftButton, {}, tabs->tabBar()->tabRect(i).center());
            }
        }
        ASSERT_TRUE(report->isVisible() && report->isEnabled())
            << step << ": the report button is not reachable";

        exportReport(step, *review, *report, "newcomer-report.pdf");
        if (::testing::Test::HasFatalFailure()) {
            return;
        }

        // The active, guided session: the patient's effort in its summary, and in its report.
        const std::string activeStep = "step 5 (review, active)";
        int activeRow = 0;
        for (int r = 0; r < sessions->rowCount(); ++r) {
            activeRow = listed[r] == QString::number(active) ? r : activeRow;
        }
        clickIndex(sessions, sessions->model()->index(activeRow, 1));
        ASSERT_TRUE(title->text().startsWith(QStringLiteral("Session %1:").arg(active)))
            << activeStep
            << ": clicking the active session did not open it: " << title->text().toStdString();
        QString effort, guidance;
        for (QTableWidget* table : review->findChildren<QTableWidget*>()) {
            for (int r = 0; r < table->rowCount(); ++r) {
                if (table->item(r, 0) == nullptr || table->item(r, 1) == nullptr) {
                    continue;
                }
                const QString label = table->item(r, 0)->text();
                if (label == QStringLiteral("Patient effort along the path")) {
                    effort = table->item(r, 1)->text();
                } else if (label == QStringLiteral("Guidance")) {
                    guidance = table->item(r, 1)->text();
                }
            }
        }
        EXPECT_TRUE(effort.contains(QStringLiteral(" N")))
            << activeStep << ": the summary does not show the patient's effort: '"
            << effort.toStdString() << "'";
        // The template's 50 %, and the 20 % the therapist set during the session.
        EXPECT_EQ(
            guidance, QStringLiteral("50 % at the start, 20 % at the end (corridor +- 10 mm)"))
            << activeStep << ": the summary does not show the guidance";
        std::printf("[ newcomer ] %s: patient effort along the path: %s\n", activeStep.c_str(),
            effort.toStdString().c_str());
        exportReport(activeStep, *review, *report, "newcomer-active-report.pdf");
    }

    // The review's report button, its save dialog answered with FILE in the test's directory; the
    // report is a PDF of at least two pages.
    void exportReport(const std::string& step, QWidget& review, QAbstractButton& report,
        const std::string& fileName)
    {
        const QString path = QString::fromStdString(directory_.file(fileName));
        ModalAnswer<QFileDialog> saveAs(step + " (save dialog)", [&](QFileDialog& dialog) {
            auto* name = dialog.findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            auto* buttons = dialog.findChild<QDialogButtonBox*>(QStringLiteral("buttonBox"));
            if (name == nullptr || buttons == nullptr) {
                ADD_FAILURE() << step << ": the save dialog has no file name field or buttons";
                return;
            }
            name->setFocus();
            name->setText(path);
            click(buttons->button(QDialogButtonBox::Save));
        });
        click(&report);
        ASSERT_TRUE(saveAs.answered()) << step << ": the report button asked for no file";
        auto* message = review.findChild<QLabel*>(QStringLiteral("reviewMessage"));
        ASSERT_TRUE(message && message->text().contains("pages written"))
            << step << ": the page does not confirm the report: "
            << (message ? message->text().toStdString() : "");
        QFile file(path);
        ASSERT_TRUE(file.open(QIODevice::ReadOnly))
            << step << ": no report at " << path.toStdString();
        const QByteArray pdf = file.readAll();
        ASSERT_TRUE(pdf.startsWith("%PDF-"))
            << step << ": the report is not a PDF: " << pdf.left(16).toStdString();
        EXPECT_GE(pageObjects(pdf), 2) << step << ": the report has fewer than two pages";
    }

    Application& app_;
    const test::TemporaryDirectory& directory_;
    Clock::time_point deadline_;
    bool completed_ = false;
};

// Sets the XDG variables to a temporary directory for the test and restores them afterwards.
class XdgEnvironment {
public:
    explicit XdgEnvironment(const std::string& root)
    {
        for (const char* name : {"XDG_DATA_HOME", "XDG_STATE_HOME", "XDG_CONFIG_HOME"}) {
            saved_.push_back({name,
                qEnvironmentVariableIsSet(name) ? std::optional<QByteArray>(qgetenv(name))
                                                : std::nullopt});
            qputenv(name, QByteArray::fromStdString(root + "/" + name));
        }
    }
    ~XdgEnvironment()
    {
        for (const auto& [name, value] : saved_) {
            if (value) {
                qputenv(name, *value);
            } else {
                qunsetenv(name);
            }
        }
    }
    XdgEnvironment(const XdgEnvironment&) = delete;
    XdgEnvironment& operator=(const XdgEnvironment&) = delete;

private:
    std::vector<std::pair<const char*, std::optional<QByteArray>>> saved_;
};

TEST(NewcomerFlow,
    CreatesTheAdministratorAddsAPatientRunsAPassiveAndAnActiveExerciseReviewsAndExportsAReport)
{
    test::TemporaryDirectory directory("genu-newcomer-");
    XdgEnvironment xdg(directory.path());
    QSettings settings(QString::fromStdString(directory.file("genu.conf")), QSettings::IniFormat);
    ApplicationOptions options;
    options.databaseUrl = directory.file("genu.sqlite"); // none yet: the first start
    options.language = QStringLiteral("en");
    auto* qt = qobject_cast<QApplication*>(QCoreApplication::instance());
    ASSERT_NE(qt, nullptr);

    Application application(*qt, options, settings);
    NewcomerFlow flow(application, directory);
    flow.begin();
    const int code = application.run();
    EXPECT_EQ(code, 0);
    EXPECT_TRUE(flow.completed()) << "the flow stopped early (see the failures above)";
}

} // namespace
} // namespace genu::gui
