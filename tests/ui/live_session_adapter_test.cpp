// gui::WorkerLiveSession end to end: the session runner on the digital twin, recorded to a
// temporary SQLite clinic, driven as the session page drives it.
#include "app/gui/live_session_adapter.hpp"
#include "app/session/recorded_estimation.hpp"
#include "tests/support/daq_wiring.hpp"
#include "tests/ui/clinic_fixture.hpp"
#include "ui/reports/session_summary.hpp"

#include <gtest/gtest.h>

#include <QSqlDatabase>
#include <QSqlQuery>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <thread>

namespace genu::gui {
namespace {

using namespace std::chrono_literals;

class LiveSessionAdapterTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        clinical::PatientRecord p;
        p.mrn = "LIVE-1";
        p.givenName = "Lea";
        p.familyName = "Marín";
        p.birthDate = "1979-03-14";
        p.sex = "f";
        p.affectedSide = "right";
        p.diagnosis = "ACL reconstruction";
        p.bodyMassKg = 62.0;
        p.consent = true;
        patientId_ = clinic_.db().patients().add(clinic_.therapist(), p);
    }

    ui::LiveSetup setup(const std::string& protocol, ui::ClockMode clock = ui::ClockMode::Fast)
    {
        ui::LiveSetup s;
        s.patientId = patientId_;
        s.protocolVersionId = clinic_.db().protocols().latest(clinic_.therapist(), protocol).id;
        s.side = "right";
        s.clock = clock;
        return s;
    }

    // Polls (taking events and samples, as the page's frame timer does) until done() or a timeout,
    // which says where the session stood.
    ::testing::AssertionResult waitFor(WorkerLiveSession& live,
        const std::function<bool(const ui::LiveStatus&)>& done, std::chrono::seconds timeout = 60s)
    {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            for (const ui::LiveEvent& e : live.takeEvents()) {
                events_.push_back(e);
            }
            samplesTaken_ += live.takeSamples(buffer_);
            if (done(live.status())) {
                return ::testing::AssertionSuccess();
            }
            std::this_thread::sleep_for(5ms);
        }
        // Say where it stuck, so a failure on a loaded machine names its cause.
        const session::SessionProgress p =
            live.runner() ? live.runner()->progress() : session::SessionProgress{};
        std::string seen;
        for (const ui::LiveEvent& e : events_) {
            seen += "\n  " + std::to_string(e.t) + " " + clinical::sessionEventCodeName(e.code) +
                ": " + e.text;
        }
        return ::testing::AssertionFailure()
            << "timed out in state " << static_cast<int>(live.status().state) << " (supervisor "
            << static_cast<int>(p.state) << ", tick " << p.tick << ", t " << p.t
            << " s, holding for recording " << p.holdingForRecording
            << ") after the events:" << seen;
    }

    bool sawEvent(clinical::SessionEventCode code, const std::string& text) const
    {
        return std::any_of(events_.begin(), events_.end(), [&](const ui::LiveEvent& e) {
            return e.code == code && e.text.find(text) != std::string::npos;
        });
    }

    static bool is(const ui::LiveStatus& s, ui::LiveState state) { return s.state == state; }

    test::ClinicFixture clinic_;
    std::int64_t patientId_ = 0;
    std::vector<ui::LiveEvent> events_;
    std::array<telemetry::Sample, 512> buffer_{};
    std::size_t samplesTaken_ = 0;
};

TEST_F(LiveSessionAdapterTest, PreflightPassesForARunnableProtocolAndGivesTheReasonForARejectedOne)
{
    WorkerLiveSession live(clinic_.db(), clinic_.actor());
    const std::vector<ui::PreflightCheck> checks = live.preflight(setup("Lachman test"));
    ASSERT_GE(checks.size(), 4u);
    for (const ui::PreflightCheck& c : checks) {
        EXPECT_TRUE(c.passed) << c.name << ": " << c.detail;
    }
    // A rehearsal with a 20 kg leg overloads CF1's drives in the pivot shift.
    ui::LiveSetup overloaded = setup("Pivot shift (partial)");
    overloaded.rehearsal = true;
    overloaded.rehearsalLegMassKg = 20.0;
    const std::vector<ui::PreflightCheck> rejected = live.preflight(overloaded);
    ASSERT_FALSE(rejected.empty());
    EXPECT_FALSE(rejected.back().passed);
    EXPECT_EQ(rejected.back().name, "limits");
    EXPECT_NE(rejected.back().detail.find("rejected for this patient"), std::string::npos)
        << rejected.back().detail;
    EXPECT_THROW(live.start(overloaded), ui::ServiceError);
    EXPECT_TRUE(clinic_.db().sessions().list(clinic_.therapist(), std::nullopt).empty());
}

TEST_F(LiveSessionAdapterTest,
    TheRealRobotChosenInTheSettingsIsCheckedBeforeTheSessionAndRehearsalsStayOnTheTwin)
{
    const std::string configuration =
        test::writeDaqWiringWithoutACard(GENU_SOURCE_DIR, clinic_.directory().file("daq.json"));
    WorkerLiveSession live(clinic_.db(), clinic_.actor());
    live.setRobot([&] { return configuration; });
    ui::LiveSetup onTheRobot = setup("Lachman test", ui::ClockMode::RealTime);
    const std::vector<ui::PreflightCheck> checks = live.preflight(onTheRobot);
    ASSERT_FALSE(checks.empty());
    EXPECT_EQ(checks.back().name, "robot connected");
    EXPECT_FALSE(checks.back().passed);
    EXPECT_NE(checks.back().detail.find("no usable DAQ card"), std::string::npos)
        << checks.back().detail;
    EXPECT_NE(checks.back().detail.find(test::kMissingDaqDevice), std::string::npos)
        << checks.back().detail;
    EXPECT_THROW(live.start(onTheRobot), ui::ServiceError);
    EXPECT_TRUE(clinic_.db().sessions().list(clinic_.therapist(), std::nullopt).empty());

    // A rehearsal needs no card: it is the twin's, whatever the settings say.
    ui::LiveSetup rehearsal = onTheRobot;
    rehearsal.rehearsal = true;
    rehearsal.rehearsalLegMassKg = 4.0;
    const std::vector<ui::PreflightCheck> rehearsed = live.preflight(rehearsal);
    for (const ui::PreflightCheck& c : rehearsed) {
        EXPECT_TRUE(c.passed) << c.name << ": " << c.detail;
    }
    EXPECT_NE(rehearsed.front().detail.find("digital twin"), std::string::npos)
        << rehearsed.front().detail;
}

TEST_F(LiveSessionAdapterTest, TheLiveSummaryShowsTheSameTrackingFiguresAsTheReview)
{
    // One number for one thing: the live summary's MAE and peak force are the tick handler's over
    // every tick; the review and the report compute theirs from the recorded samples. A pause, a
    // resume and a stop on the way, so that holds and the stop count in both.
    WorkerLiveSession live(clinic_.db(), clinic_.actor());
    live.start(setup("Flexion-extension with rotations"));
    ASSERT_TRUE(waitFor(live,
        [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running) && s.elapsedS > 3.0; }));
    live.pause();
    ASSERT_TRUE(
        waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Paused); }));
    live.resume();
    ASSERT_TRUE(
        waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running); }));
    live.stop();
    ASSERT_TRUE(
        waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Finished); }));
    EXPECT_FALSE(live.status().tracking.has_value()) << "figures only once the session is over";
    const std::optional<std::int64_t> id = live.finish();
    ASSERT_TRUE(id.has_value());
    const std::optional<clinical::RecordedTracking> shown = live.status().tracking;
    ASSERT_TRUE(shown.has_value());
    ASSERT_TRUE(shown->peakForceN.has_value());

    const clinical::SessionRecord record = clinic_.db().sessions().get(clinic_.therapist(), *id);
    const std::vector<clinical::SessionEvent> events =
        clinic_.db().sessions().events(clinic_.therapist(), *id);
    const std::vector<telemetry::Sample> samples =
        clinic_.db().sessions().samples(clinic_.therapist(), *id, {});
    const ui::SessionSummary reviewed =
        ui::summariseSession(record, events, samples, session::recordedLegMassScale(record));
    for (std::size_t j = 0; j < 4; ++j) {
        EXPECT_GT(shown->maeMm[j], 0.0);
        EXPECT_NEAR(shown->maeMm[j], reviewed.maeMm[j], 1e-9) << "actuator " << j;
        EXPECT_NEAR((*shown->peakForceN)[j], reviewed.peakForceN[j], 1e-9) << "actuator " << j;
    }
}

TEST_F(LiveSessionAdapterTest, AFastSessionStreamsSamplesPausesResumesStopsAndFinishesRecorded)
{
    WorkerLiveSession live(clinic_.db(), clinic_.actor());
    live.start(setup("Flexion-extension with rotations"));
    ASSERT_TRUE(waitFor(live,
        [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running) && s.elapsedS > 2.0; }));
    const ui::LiveStatus running = live.status();
    EXPECT_TRUE(running.recording);
    EXPECT_EQ(running.estimator, "wls");
    EXPECT_EQ(running.estimatorReason, "passive exercise: window least squares");
    EXPECT_EQ(running.repetitions, 10);
    EXPECT_EQ(running.stageCount, 2);
    EXPECT_GT(running.remainingS, 0.0);
    EXPECT_GT(running.forceLimitN[0], 0.0);
    EXPECT_DOUBLE_EQ(running.loop.periodMs, 10.0);
    EXPECT_GT(samplesTaken_, 0u);
    const std::size_t n = live.takeSamples(buffer_);
    for (std::size_t k = 1; k < n; ++k) {
        EXPECT_EQ(buffer_[k].tick, buffer_[k - 1].tick + 1);
    }

    live.pause();
    ASSERT_TRUE(
        waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Paused); }));
    // The held leg goes on the brakes once the pause stands still, and comes off them on resume.
    ASSERT_TRUE(waitFor(
        live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Paused) && s.brakes; }));
    live.annotate("patient reports mild discomfort");
    live.resume();
    ASSERT_TRUE(waitFor(
        live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running) && !s.brakes; }));
    live.stop();
    ASSERT_TRUE(
        waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Finished); }));
    // What arrived since the last frame, as the page's endSession() takes it.
    for (const ui::LiveEvent& e : live.takeEvents()) {
        events_.push_back(e);
    }
    EXPECT_TRUE(sawEvent(clinical::SessionEventCode::Command, "pause"));
    EXPECT_TRUE(sawEvent(clinical::SessionEventCode::Command, "resume"));
    EXPECT_TRUE(sawEvent(clinical::SessionEventCode::Brakes, "brakes on"));
    EXPECT_TRUE(sawEvent(clinical::SessionEventCode::Brakes, "brakes released"));
    EXPECT_TRUE(sawEvent(clinical::SessionEventCode::Command, "stop"));
    EXPECT_TRUE(sawEvent(clinical::SessionEventCode::Stage, "stage 0: warm-up"));

    const std::optional<std::int64_t> id = live.finish();
    ASSERT_TRUE(id.has_value());
    EXPECT_EQ(live.finish(), id);
    EXPECT_EQ(live.status().state, ui::LiveState::Finished);
    EXPECT_EQ(live.status().sessionId, id);
    const clinical::SessionRecord record = clinic_.db().sessions().get(clinic_.therapist(), *id);
    EXPECT_EQ(record.status, clinical::SessionStatus::Stopped);
    // Every tick is recorded, including those the display did not take.
    EXPECT_EQ(static_cast<std::uint64_t>(record.samples), live.runner()->progress().tick + 1);
    EXPECT_GE(static_cast<std::uint64_t>(record.samples), samplesTaken_);
    EXPECT_EQ(session::recordedLegMassScale(record).perKg, live.status().legMass.perKg);
    const std::vector<clinical::SessionEvent> events =
        clinic_.db().sessions().events(clinic_.therapist(), *id);
    EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const clinical::SessionEvent& e) {
        return e.kind == clinical::EventKind::Annotation &&
            e.text == "patient reports mild discomfort";
    }));
    EXPECT_THROW(live.pause(), ui::ServiceError);
}

TEST_F(LiveSessionAdapterTest, AnEmergencyStopReachesTheWorkerWithinOneTickOnTheRealClock)
{
    WorkerLiveSession live(clinic_.db(), clinic_.actor());
    live.start(setup("Lachman test", ui::ClockMode::RealTime));
    ASSERT_TRUE(waitFor(
        live,
        [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running) && s.elapsedS > 0.7; },
        20s));
    const std::uint64_t queuedAt = live.runner()->emergencyStop();
    ASSERT_TRUE(waitFor(
        live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Holding); }, 20s));
    // The worker takes commands at the start of each tick: one queued while tick N runs acts at
    // N + 1, and the supervisor enters the emergency stop in the tick the command arrives.
    const session::SessionProgress p = live.runner()->progress();
    ASSERT_TRUE(p.emergency);
    EXPECT_GE(p.emergencyTick, queuedAt);
    EXPECT_LE(p.emergencyTick, queuedAt + 1);
    EXPECT_TRUE(sawEvent(clinical::SessionEventCode::Command, "emergency"));
    const std::optional<std::int64_t> id = live.finish();
    ASSERT_TRUE(id.has_value());
    EXPECT_EQ(clinic_.db().sessions().get(clinic_.therapist(), *id).status,
        clinical::SessionStatus::Aborted);
}

TEST_F(LiveSessionAdapterTest, TheAdaptersEmergencyStopHoldsAFastSessionAndAbortsIt)
{
    WorkerLiveSession live(clinic_.db(), clinic_.actor());
    live.start(setup("Flexion-extension with rotations"));
    ASSERT_TRUE(waitFor(live,
        [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running) && s.elapsedS > 1.0; }));
    const std::uint64_t before = live.runner()->progress().tick;
    live.emergencyStop();
    const std::uint64_t after = live.runner()->progress().tick;
    ASSERT_TRUE(
        waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Holding); }));
    const session::SessionProgress p = live.runner()->progress();
    EXPECT_GE(p.emergencyTick, before);
    EXPECT_LE(p.emergencyTick, after + 2);
    EXPECT_EQ(live.finish().has_value(), true);
    EXPECT_EQ(clinic_.db().sessions().list(clinic_.therapist(), std::nullopt).front().status,
        clinical::SessionStatus::Aborted);
}

// Acknowledge is not restart (docs/safety.md), through the GUI adapter, the runner, the worker and
// the loop: acknowledging the emergency stop's alarm holds the platform where it stopped (the
// measured actuators and the reference stand still); only Resume moves it again.
TEST_F(LiveSessionAdapterTest, AcknowledgingAnEmergencyStopNeverMovesTheRobotOnlyResumeDoes)
{
    WorkerLiveSession live(clinic_.db(), clinic_.actor());
    live.start(setup("Flexion-extension with rotations"));
    ASSERT_TRUE(waitFor(live,
        [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running) && s.elapsedS > 3.0; }));
    live.emergencyStop();
    ASSERT_TRUE(waitFor(live,
        [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Holding) && s.elapsedS > 0.0; }));
    const std::uint64_t stoppedAt = live.runner()->progress().tick;
    ASSERT_TRUE(waitFor(live,
        [&](const ui::LiveStatus&) { return live.runner()->progress().tick > stoppedAt + 100; }));
    const auto alarm = std::find_if(
        events_.rbegin(), events_.rend(), [](const ui::LiveEvent& e) { return e.sequence != 0; });
    ASSERT_NE(alarm, events_.rend()) << "the emergency stop raised no alarm to acknowledge";
    std::vector<telemetry::Sample> held;
    const std::uint64_t acknowledgedAt = live.runner()->progress().tick;
    live.acknowledge(alarm->sequence);
    ASSERT_TRUE(waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Held); }));
    const auto collect = [&](std::uint64_t ticks) {
        const std::uint64_t until = live.runner()->progress().tick + ticks;
        while (live.runner()->progress().tick < until) {
            const std::size_t n = live.takeSamples(buffer_);
            held.insert(
                held.end(), buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(n));
            std::this_thread::sleep_for(2ms);
        }
    };
    collect(300); // 3 s held
    std::erase_if(held, [&](const telemetry::Sample& x) { return x.tick < acknowledgedAt; });
    ASSERT_GT(held.size(), 100u);
    double moved = 0.0, referenceMoved = 0.0;
    for (const telemetry::Sample& x : held) {
        for (std::size_t i = 0; i < 4; ++i) {
            moved = std::max(moved, std::abs(x.q[i] - held.front().q[i]));
            referenceMoved = std::max(referenceMoved, std::abs(x.qRef[i] - held.front().qRef[i]));
        }
    }
    // The reference stands still; the measured actuators only settle in the hold (a few counts).
    EXPECT_LT(moved, 5e-4) << "the platform moved after the acknowledgement (m)";
    EXPECT_EQ(referenceMoved, 0.0) << "the reference moved after the acknowledgement (m)";
    EXPECT_EQ(live.status().state, ui::LiveState::Held);
    live.resume();
    ASSERT_TRUE(
        waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running); }));
    held.clear();
    collect(200);
    double resumed = 0.0;
    for (const telemetry::Sample& x : held) {
        for (std::size_t i = 0; i < 4; ++i) {
            resumed = std::max(resumed, std::abs(x.qRef[i] - held.front().qRef[i]));
        }
    }
    EXPECT_GT(resumed, 1e-3) << "resume did not move the robot again";
    EXPECT_TRUE(live.finish().has_value());
}

TEST_F(LiveSessionAdapterTest,
    ALockedDatabaseRaisesTheRecorderAlarmAndHoldsTheExerciseUntilItWritesAgain)
{
    WorkerLiveSession live(clinic_.db(), clinic_.actor());
    live.start(setup("Flexion-extension with rotations"));
    ASSERT_TRUE(waitFor(live,
        [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running) && s.elapsedS > 1.0; }));
    {
        // Another program holds the write lock longer than the recorder's busy timeout.
        QSqlDatabase locker =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("locker"));
        locker.setDatabaseName(QString::fromStdString(clinic_.databasePath()));
        ASSERT_TRUE(locker.open());
        QSqlQuery lock(locker);
        ASSERT_TRUE(lock.exec(QStringLiteral("BEGIN IMMEDIATE")));
        ASSERT_TRUE(waitFor(
            live, [](const ui::LiveStatus& s) { return !s.recorderAlarm.empty(); }, 60s));
        ASSERT_TRUE(waitFor(
            live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Paused); }, 20s));
        EXPECT_TRUE(live.runner()->progress().holdingForRecording);
        // No resume while the recorder cannot write.
        live.resume();
        EXPECT_FALSE(waitFor(
            live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running); }, 1s));
        ASSERT_TRUE(lock.exec(QStringLiteral("ROLLBACK")));
        lock.finish();
        locker.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("locker"));
    ASSERT_TRUE(waitFor(
        live, [](const ui::LiveStatus& s) { return s.recorderAlarm.empty(); }, 60s));
    live.resume();
    ASSERT_TRUE(waitFor(
        live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Running); }, 20s));
    live.stop();
    ASSERT_TRUE(
        waitFor(live, [](const ui::LiveStatus& s) { return is(s, ui::LiveState::Finished); }));
    EXPECT_TRUE(sawEvent(clinical::SessionEventCode::RecorderAlarm, "recording failed"));
    EXPECT_EQ(live.runner()->progress().missedDeadlines, 0u);
    const std::optional<std::int64_t> id = live.finish();
    ASSERT_TRUE(id.has_value());
    const clinical::SessionRecord record = clinic_.db().sessions().get(clinic_.therapist(), *id);
    // What waited in memory during the outage was written once the lock was gone.
    EXPECT_EQ(static_cast<std::uint64_t>(record.samples), live.runner()->progress().tick + 1);
}

} // namespace
} // namespace genu::gui
