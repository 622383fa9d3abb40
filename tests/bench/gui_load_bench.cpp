// GUI load during a live session (issue 7, "Done when"): the session page runs offscreen over the
// application's own adapters (temporary SQLite clinic, session runner, digital twin) at 100 Hz on
// the real-time clock for kMeasuredS seconds. Reported: the GUI thread's CPU time as a percentage
// of one core (CLOCK_THREAD_CPUTIME_ID over wall time), and the worker's missed deadlines and the
// display's dropped samples, with the page left alone (the baseline) and with a heavy interaction
// scripted every 100 ms (resizing, switching views, zooming a chart, grabbing the window).
#include "app/gui/live_session_adapter.hpp"
#include "app/gui/patient_service_adapter.hpp"
#include "app/gui/protocol_service_adapter.hpp"
#include "app/gui/signed_in_actor.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/robot_description_loader.hpp"
#include "database/clinic_database.hpp"
#include "ui/charts/time_series_plot.hpp"
#include "ui/session/live_charts.hpp"
#include "ui/session/session_page.hpp"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPushButton>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>

namespace genu {
namespace {

constexpr double kMeasuredS = 20.0;

QApplication& application()
{
    static int argc = 1;
    static char name[] = "genu-bench";
    static char* argv[] = {name, nullptr};
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    // Never destroyed: at exit Qt's post routines would run after Qt SQL's own statics are gone.
    static QApplication* qt = new QApplication(argc, argv);
    return *qt;
}

double threadCpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Runs the event loop for seconds as the application's exec() does (blocking until the next event,
// so an idle GUI costs nothing), calling each every 100 ms. (A processEvents() loop would spin and
// measure itself.)
template <typename Each> void runFor(double seconds, Each each)
{
    QEventLoop loop;
    QTimer every;
    QObject::connect(&every, &QTimer::timeout, &loop, [&] { each(); });
    every.start(100);
    QTimer::singleShot(static_cast<int>(1000.0 * seconds), &loop, &QEventLoop::quit);
    loop.exec();
}

enum class Interaction { None, Heavy };

void guiLoad(benchmark::State& state, Interaction interaction)
{
    application();
    for (auto _ : state) {
        QTemporaryDir directory;
        database::DatabaseOptions options;
        options.passwordCost = database::PasswordCost::Minimum;
        auto db = database::ClinicDatabase::initialise(
            database::ConnectionSettings::fromUrl(
                directory.filePath("clinic.sqlite").toStdString()),
            "admin", "admin-password-1", options);
        const database::Actor administrator = db->users().authenticate("admin", "admin-password-1");
        db->users().createUser(
            administrator, "therapist", clinical::Role::Therapist, "therapist-password-1");
        gui::SignedInActor actor;
        actor.signIn(db->users().authenticate("therapist", "therapist-password-1"));
        clinical::PatientRecord patient;
        patient.mrn = "BENCH-1";
        patient.givenName = "Lea";
        patient.familyName = "Bench";
        patient.birthDate = "1980-01-01";
        patient.sex = "f";
        patient.affectedSide = "right";
        patient.bodyMassKg = 62.0;
        patient.consent = true;
        const std::int64_t patientId = db->patients().add(actor.actor(), patient);

        gui::PatientServiceAdapter patients(db->patients(), actor);
        gui::ProtocolServiceAdapter protocols(
            db->protocols(), db->patients(), db->sessions(),
            [] { return model::parseRobotDescription(model::builtinRobotDescriptionJson()); },
            actor);
        gui::WorkerLiveSession live(*db, actor);
        QStackedWidget window; // the main window's page stack: the session page and another page
        auto* page = new ui::SessionPage(live, patients, protocols);
        auto* other = new QWidget;
        window.addWidget(page);
        window.addWidget(other);
        window.resize(1440, 900);
        window.show();
        page->setClockMode(ui::ClockMode::RealTime);
        page->setRateHz(100.0);
        page->prepareFor(patientId);
        page->protocolBox()->setCurrentIndex(
            page->protocolBox()->findText("Flexion-extension with rotations", Qt::MatchStartsWith));
        page->preflightButton()->click();
        if (!page->startButton()->isEnabled()) {
            state.SkipWithError("the pre-flight check did not pass");
            return;
        }
        page->startButton()->click();
        runFor(1.0, [] {}); // the worker settles, the charts lay out

        const ui::LiveStatus before = live.status();
        const std::uint64_t samplesBefore = page->samplesTaken();
        const double cpuBefore = threadCpuSeconds();
        QElapsedTimer wall;
        wall.start();
        int step = 0;
        runFor(kMeasuredS, [&] {
            if (interaction == Interaction::None) {
                return;
            }
            ++step;
            window.resize(step % 2 == 0 ? 1440 : 1024, step % 2 == 0 ? 900 : 700);
            ui::TimeSeriesPlot* plot = page->charts()->trackingErrorPlot();
            if (step % 3 == 0) {
                plot->setXRange(plot->xRange().first, plot->xRange().first + 2.0);
            } else {
                plot->followLatest(10.0);
            }
            window.setCurrentIndex(step % 10 == 5 ? 1 : 0);
            if (step % 5 == 0) {
                benchmark::DoNotOptimize(window.grab());
            }
        });
        const double cpu = threadCpuSeconds() - cpuBefore;
        const double seconds = 1e-3 * static_cast<double>(wall.elapsed());
        const ui::LiveStatus after = live.status();
        state.counters["gui_cpu_percent_of_core"] = 100.0 * cpu / seconds;
        state.counters["missed_deadlines"] =
            static_cast<double>(after.loop.missedDeadlines - before.loop.missedDeadlines);
        state.counters["jitter_p99_ms"] = after.loop.jitterP99Ms;
        state.counters["display_dropped"] =
            static_cast<double>(after.loop.displayDropped - before.loop.displayDropped);
        state.counters["samples_shown"] = static_cast<double>(page->samplesTaken() - samplesBefore);
        state.counters["frames_per_s"] = static_cast<double>(page->framesTaken()) / (seconds + 1.0);
        page->emergencyStop();
        runFor(2.0, [] {});
        if (page->sessionActive() && page->endButton()->isEnabled()) {
            page->endButton()->click();
        }
    }
}

BENCHMARK_CAPTURE(guiLoad, SessionPage100HzAlone, Interaction::None)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(guiLoad, SessionPage100HzHeavyInteraction, Interaction::Heavy)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

} // namespace
} // namespace genu
