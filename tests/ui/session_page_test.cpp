// The session page: setup and pre-flight, the live view under a 1 kHz sample stream, alarms, the
// emergency stop, the summary. A synthetic LiveSession (samples computed from the wall clock, a
// bounded display ring like the worker's) drives the page for the chart and keep-up tests.
#include "app/gui/live_session_adapter.hpp"
#include "app/gui/patient_service_adapter.hpp"
#include "app/gui/protocol_service_adapter.hpp"
#include "app/session/session_runner.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/ui/clinic_fixture.hpp"
#include "ui/charts/time_series_plot.hpp"
#include "ui/services/live_session.hpp"
#include "ui/services/patient_service.hpp"
#include "ui/services/protocol_service.hpp"
#include "ui/services/service_error.hpp"
#include "ui/session/alarm_banner.hpp"
#include "ui/session/live_charts.hpp"
#include "ui/session/session_page.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QTreeWidget>

#include <gtest/gtest.h>

#include <QElapsedTimer>

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>

namespace genu::ui {
namespace {

class FakePatients final : public PatientService {
public:
    FakePatients()
    {
        clinical::PatientRecord a;
        a.id = 7;
        a.mrn = "H-007";
        a.givenName = "Ana";
        a.familyName = "Vidal";
        a.affectedSide = "right";
        clinical::PatientRecord b;
        b.id = 9;
        b.mrn = "H-009";
        b.givenName = "Joan";
        b.familyName = "Puig";
        b.affectedSide = "left";
        records_ = {a, b};
    }
    std::vector<clinical::PatientRecord> search(const clinical::PatientQuery& query) override
    {
        std::vector<clinical::PatientRecord> found;
        for (const auto& record : records_) {
            if (query.text.empty() || record.mrn.find(query.text) != std::string::npos ||
                record.familyName.find(query.text) != std::string::npos) {
                found.push_back(record);
            }
        }
        return found;
    }
    clinical::PatientRecord patient(std::int64_t id) override
    {
        for (const auto& record : records_) {
            if (record.id == id) {
                return record;
            }
        }
        throw ServiceError("no such patient");
    }
    std::int64_t add(const clinical::PatientRecord&) override { throw ServiceError("read only"); }
    void update(const clinical::PatientRecord&) override { throw ServiceError("read only"); }
    void archive(std::int64_t) override { throw ServiceError("read only"); }
    bool mayEdit() const override { return false; }

private:
    std::vector<clinical::PatientRecord> records_;
};

class FakeProtocols final : public ProtocolService {
public:
    std::vector<clinical::ProtocolVersion> list() override
    {
        return {
            protocol(21, "passive flexion", "passive"), protocol(22, "active flexion", "active")};
    }
    std::vector<clinical::ProtocolVersion> versions(const std::string&) override { return list(); }
    clinical::ProtocolVersion version(std::int64_t id) override
    {
        return id == 21 ? list()[0] : list()[1];
    }
    clinical::ProtocolVersion save(const clinical::ProtocolVersion&) override
    {
        throw ServiceError("read only");
    }
    ProtocolCheck check(
        const clinical::ProtocolVersion& version, std::optional<std::int64_t> patientId) override
    {
        ProtocolCheck check;
        check.ok = true;
        check.legMassKg = patientId ? 4.5 : 0.0;
        check.legMassSource = "last session's estimate";
        check.estimator = version.mode == "passive" ? "wls" : "rls";
        check.estimatorReason = version.mode == "passive"
            ? "passive exercise: window least squares"
            : "active exercise: recursive least squares";
        check.durationS = 60.0;
        check.repetitions = 5;
        for (int i = 0; i <= 600; ++i) {
            const double t = 0.1 * i;
            check.path.push_back(
                {t, 0.1 + 0.02 * std::sin(t), 0.7 + 0.01 * std::cos(t), 0.2 * std::sin(t), 0.0, 0});
        }
        return check;
    }
    bool mayEdit() const override { return false; }

private:
    static clinical::ProtocolVersion protocol(
        std::int64_t id, const std::string& name, const std::string& mode)
    {
        clinical::ProtocolVersion version;
        version.id = id;
        version.name = name;
        version.version = 1;
        version.origin = clinical::ProtocolOrigin::Template;
        version.exercise = "flexion-extension";
        version.mode = mode;
        version.estimator = "auto";
        version.parameters = "{}";
        return version;
    }
};

// Samples at rateHz of wall time since start(); a display ring of ringCapacity: what the GUI does
// not take in time is dropped and counted, as the worker's GUI ring does.
class SyntheticLiveSession final : public LiveSession {
public:
    double rateHz = 1000.0;
    std::uint64_t ringCapacity = 1000; // 1 s at 1 kHz
    bool preflightPasses = true;
    std::optional<LiveSetup> started;
    int emergencyStops = 0;
    int stops = 0;
    std::vector<std::uint32_t> acknowledged;
    std::vector<std::string> notes;
    std::vector<LiveEvent> pendingEvents;
    bool activeExercise = false;
    bool brakes = false;

    std::vector<PreflightCheck> preflight(const LiveSetup& setup) override
    {
        lastPreflight = setup;
        return {{"robot connected", true, "digital twin, homed"},
            {"limits", true, "whole path within strokes"},
            {"estimator ready", true, setup.estimator},
            {"recording ready", preflightPasses, preflightPasses ? "database open" : "disk full"}};
    }
    void start(const LiveSetup& setup) override
    {
        started = setup;
        state = LiveState::Running;
        clock.start();
    }
    void pause() override { state = LiveState::Paused; }
    void resume() override { state = LiveState::Running; }
    void stop() override
    {
        ++stops;
        state = LiveState::Finished;
    }
    void emergencyStop() override
    {
        ++emergencyStops;
        if (state == LiveState::Running) {
            state = LiveState::Holding;
        }
    }
    void acknowledge(std::uint32_t sequence) override { acknowledged.push_back(sequence); }
    void resetEstimate() override { ++estimateResets; }
    void setGuidance(double percent) override
    {
        guidanceSet.push_back(percent);
        guidancePercent = percent;
    }
    std::optional<double> guidancePercent; // a guided exercise when set
    std::vector<double> guidanceSet;
    void annotate(const std::string& text) override { notes.push_back(text); }
    int estimateResets = 0;

    std::uint64_t produced() const
    {
        return state == LiveState::Idle
            ? 0
            : static_cast<std::uint64_t>(static_cast<double>(clock.nsecsElapsed()) * 1e-9 * rateHz);
    }
    std::size_t takeSamples(std::span<telemetry::Sample> out) override
    {
        const std::uint64_t now = produced();
        if (now - delivered > ringCapacity) {
            dropped += now - delivered - ringCapacity;
            delivered = now - ringCapacity;
        }
        const std::size_t count =
            static_cast<std::size_t>(std::min<std::uint64_t>(now - delivered, out.size()));
        for (std::size_t k = 0; k < count; ++k) {
            telemetry::Sample& s = out[k];
            s = {};
            s.tick = delivered + k;
            s.t = static_cast<double>(s.tick) / rateHz;
            for (std::size_t i = 0; i < 4; ++i) {
                s.e[i] = 1e-3 * std::sin(s.t + static_cast<double>(i));
                s.tau[i] = 100.0 * std::cos(s.t + static_cast<double>(i));
            }
            s.pose = {
                0.1 + 0.02 * std::sin(s.t), 0.7 + 0.01 * std::cos(s.t), 0.2 * std::sin(s.t), 0.0};
            s.estimatedCount = 1;
            s.thetaHat[0] = 0.5 + 0.4 * (1.0 - std::exp(-s.t));
            s.sigma[0] = 0.2 * std::exp(-s.t);
            // The patient's effort along the path: 20 N sin t, defined in every other 100 ms.
            if ((s.tick / (static_cast<std::uint64_t>(rateHz) / 10)) % 2 == 0) {
                s.flags |= telemetry::kFlagEffortAlongPath;
                s.effortAlongPath = 20.0 * std::sin(s.t);
                s.effortAlongPathSigma = 1.0;
            }
        }
        delivered += count;
        return count;
    }
    std::vector<LiveEvent> takeEvents() override { return std::exchange(pendingEvents, {}); }
    LiveStatus status() const override
    {
        LiveStatus s;
        s.state = state;
        s.brakes = brakes;
        s.estimator = "wls";
        s.stageCount = 3;
        s.repetitions = 5;
        s.elapsedS = static_cast<double>(delivered) / rateHz;
        s.remainingS = 60.0 - s.elapsedS;
        s.forceLimitN = {400.0, 400.0, 400.0, 400.0};
        s.legMass.offset = 0.5;
        s.legMass.perKg = 0.1;
        s.loop.periodMs = 1000.0 / rateHz;
        s.loop.displayDropped = dropped;
        s.recording = true;
        s.activeExercise = activeExercise;
        s.guidancePercent = guidancePercent;
        // Weighed once started: what the status row and the summary show.
        if (started) {
            s.legMassKg = 4.21;
            s.legMassBandKg = 0.12;
        }
        return s;
    }
    std::optional<std::int64_t> finish() override
    {
        ++finishes;
        return started && !started->rehearsal ? std::optional<std::int64_t>(42) : std::nullopt;
    }

    LiveState state = LiveState::Idle;
    QElapsedTimer clock;
    std::uint64_t delivered = 0;
    std::uint64_t dropped = 0;
    int finishes = 0;
    std::optional<LiveSetup> lastPreflight;
};

struct Page {
    FakePatients patients;
    FakeProtocols protocols;
    SyntheticLiveSession live;
    std::unique_ptr<SessionPage> page;

    Page()
    {
        page = std::make_unique<SessionPage>(live, patients, protocols);
        page->resize(1400, 900);
        page->show();
        QApplication::processEvents();
    }

    void chooseAndStart()
    {
        page->patientList()->setCurrentRow(0);
        QTest::mouseClick(page->preflightButton(), Qt::LeftButton);
        ASSERT_TRUE(page->startButton()->isEnabled());
        QTest::mouseClick(page->startButton(), Qt::LeftButton);
        ASSERT_TRUE(page->sessionActive());
    }
};

TEST(SessionPage, StartWaitsForAPassingPreflightOfTheChosenSetup)
{
    Page p;
    EXPECT_EQ(p.page->view(), SessionPage::View::Setup);
    EXPECT_FALSE(p.page->startButton()->isEnabled());
    EXPECT_FALSE(p.page->preflightButton()->isEnabled()); // no patient chosen yet
    ASSERT_EQ(p.page->patientList()->count(), 2);
    QTest::keyClicks(p.page->patientSearch(), "Puig");
    ASSERT_EQ(p.page->patientList()->count(), 1);
    p.page->patientList()->setCurrentRow(0);
    EXPECT_TRUE(p.page->preflightButton()->isEnabled());
    EXPECT_TRUE(p.page->estimatorReason()->text().contains("window least squares"));
    EXPECT_DOUBLE_EQ(p.page->rehearsalMass()->value(), 4.5); // the patient's last estimate

    p.live.preflightPasses = false;
    QTest::mouseClick(p.page->preflightButton(), Qt::LeftButton);
    ASSERT_EQ(p.page->preflightList()->topLevelItemCount(), 4);
    EXPECT_EQ(p.page->preflightList()->topLevelItem(3)->text(2), "disk full");
    EXPECT_FALSE(p.page->startButton()->isEnabled());

    p.live.preflightPasses = true;
    QTest::mouseClick(p.page->preflightButton(), Qt::LeftButton);
    EXPECT_TRUE(p.page->startButton()->isEnabled());
    ASSERT_TRUE(p.live.lastPreflight);
    EXPECT_EQ(p.live.lastPreflight->patientId, 9);
    EXPECT_EQ(p.live.lastPreflight->protocolVersionId, 21);
    EXPECT_EQ(p.live.lastPreflight->side, "left");
    EXPECT_EQ(p.live.lastPreflight->estimator, "auto");

    // Changing the setup asks for the check again.
    p.page->rehearsalBox()->setChecked(true);
    EXPECT_FALSE(p.page->startButton()->isEnabled());
    p.page->protocolBox()->setCurrentIndex(1);
    EXPECT_TRUE(p.page->estimatorReason()->text().contains("recursive least squares"));
    QTest::mouseClick(p.page->preflightButton(), Qt::LeftButton);
    ASSERT_TRUE(p.page->startButton()->isEnabled());
    QTest::mouseClick(p.page->startButton(), Qt::LeftButton);
    ASSERT_TRUE(p.live.started);
    EXPECT_TRUE(p.live.started->rehearsal);
    ASSERT_TRUE(p.live.started->rehearsalLegMassKg);
    EXPECT_DOUBLE_EQ(*p.live.started->rehearsalLegMassKg, 4.5);
    EXPECT_EQ(p.page->view(), SessionPage::View::Live);
}

TEST(SessionPage, PrepareForSelectsThePatientAndTheirSide)
{
    Page p;
    p.page->prepareFor(7);
    ASSERT_NE(p.page->patientList()->currentItem(), nullptr);
    EXPECT_TRUE(p.page->patientList()->currentItem()->text().contains("H-007"));
    EXPECT_EQ(p.page->currentSetup().side, "right");
}

TEST(SessionPage, KeepsUpWithA1kHzSampleStream)
{
    Page p;
    p.live.rateHz = 1000.0;
    p.chooseAndStart();
    QTest::qWait(2500);
    p.page->takeFrame();
    // Every sample produced was taken: the display ring (1 s) never overflowed.
    EXPECT_EQ(p.live.dropped, 0u);
    EXPECT_EQ(p.page->samplesTaken(), p.live.delivered);
    EXPECT_GE(p.page->samplesTaken(), 2000u);
    EXPECT_GE(p.page->framesTaken(), 20u); // the ~30 Hz timer ran
    // The samples arrived in the charts: the newest is drawn, decimated to the plot's columns.
    TimeSeriesPlot* tracking = p.page->charts()->trackingErrorPlot();
    const QList<QPointF> drawn = tracking->drawnPoints(0);
    ASSERT_FALSE(drawn.isEmpty());
    const double newest = static_cast<double>(p.live.delivered - 1) / 1000.0;
    EXPECT_NEAR(drawn.back().x(), newest,
        (tracking->xRange().second - tracking->xRange().first) / tracking->columns() + 1e-9);
    EXPECT_LE(drawn.size(), 2 * tracking->columns());
    EXPECT_FALSE(p.page->charts()->legMassPlot()->drawnPoints(0).isEmpty());
    EXPECT_FALSE(p.page->charts()->forcePlot()->drawnPoints(3).isEmpty());
    EXPECT_FALSE(p.page->charts()->pathPlot()->drawnPoints(1).isEmpty());
    EXPECT_FALSE(p.page->charts()->anglePlot()->drawnPoints(0).isEmpty());
    EXPECT_FALSE(p.page->charts()->anglePlot()->drawnPoints(2).isEmpty()); // the planned reference
}

TEST(SessionPage, LegMassIsPlottedInKilogramsWithItsBand)
{
    Page p;
    p.chooseAndStart();
    QTest::qWait(300);
    p.page->takeFrame();
    const QList<QPointF> mass = p.page->charts()->legMassPlot()->drawnPoints(0);
    ASSERT_FALSE(mass.isEmpty());
    // phi1 = 0.5 + 0.4 (1 - exp(-t)), offset 0.5, 0.1 per kg: 4 (1 - exp(-t)) kg.
    const QPointF last = mass.back();
    EXPECT_NEAR(last.y(), 4.0 * (1.0 - std::exp(-last.x())), 1e-9);
    EXPECT_LE(p.page->charts()->legMassPlot()->yRange().first, last.y());
}

TEST(SessionPage, AnActiveExercisePlotsThePatientsEffortWhereTheAnglesWere)
{
    Page p;
    p.chooseAndStart();
    EXPECT_TRUE(p.page->charts()->anglePlot()->isVisibleTo(p.page.get()));
    EXPECT_FALSE(p.page->charts()->effortPlot()->isVisibleTo(p.page.get()));

    Page active;
    active.live.activeExercise = true;
    active.chooseAndStart();
    QTest::qWait(300);
    active.page->takeFrame();
    TimeSeriesPlot* effort = active.page->charts()->effortPlot();
    EXPECT_TRUE(effort->isVisibleTo(active.page.get()));
    EXPECT_FALSE(active.page->charts()->anglePlot()->isVisibleTo(active.page.get()));
    const QList<QPointF> drawn = effort->drawnPoints(0);
    ASSERT_FALSE(drawn.isEmpty());
    // Only where the force along the path is defined, in newtons.
    for (const QPointF& point : drawn) {
        EXPECT_NEAR(point.y(), 20.0 * std::sin(point.x()), 1e-9);
        const auto tick = static_cast<std::uint64_t>(std::llround(point.x() * active.live.rateHz));
        EXPECT_EQ((tick / 100) % 2, 0u) << point.x();
    }
}

TEST(SessionPage, AGuidedExercisesGuidanceIsShownAndChangedLive)
{
    Page tracked;
    tracked.chooseAndStart();
    tracked.page->takeFrame();
    EXPECT_FALSE(tracked.page->guidanceSpin()->isVisibleTo(tracked.page.get()));

    Page guided;
    guided.live.activeExercise = true;
    guided.live.guidancePercent = 80.0;
    guided.chooseAndStart();
    guided.page->takeFrame();
    QSpinBox* spin = guided.page->guidanceSpin();
    ASSERT_TRUE(spin->isVisibleTo(guided.page.get()));
    EXPECT_EQ(spin->value(), 80);
    EXPECT_TRUE(guided.live.guidanceSet.empty()); // showing the session's value sends nothing
    spin->setValue(30);
    ASSERT_EQ(guided.live.guidanceSet.size(), 1u);
    EXPECT_EQ(guided.live.guidanceSet.back(), 30.0);
    guided.page->takeFrame();
    EXPECT_EQ(spin->value(), 30);
    EXPECT_EQ(guided.live.guidanceSet.size(), 1u);
    // The change is in the session's log for the therapist.
    bool logged = false;
    for (int i = 0; i < guided.page->eventLog()->count(); ++i) {
        logged = logged || guided.page->eventLog()->item(i)->text().contains("30 %");
    }
    EXPECT_TRUE(logged);
}

TEST(SessionPage, EmergencyStopButtonAndShortcutsReachTheSession)
{
    Page p;
    p.chooseAndStart();
    QTest::mouseClick(p.page->emergencyStopButton(), Qt::LeftButton);
    EXPECT_EQ(p.live.emergencyStops, 1);
    p.page->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(p.page.get()));
    QTest::keyClick(p.page->noteEdit(), Qt::Key_F12);
    EXPECT_EQ(p.live.emergencyStops, 2);
    QTest::keyClick(p.page->noteEdit(), Qt::Key_Space, Qt::ControlModifier);
    EXPECT_EQ(p.live.emergencyStops, 3);
    p.page->takeFrame();
    EXPECT_FALSE(p.page->pauseButton()->isEnabled()); // holding
    EXPECT_TRUE(p.page->endButton()->isEnabled());
    EXPECT_TRUE(p.page->emergencyStopButton()->isVisible());
}

// The therapist sees when the held leg stands on the brakes, and when it no longer does.
TEST(SessionPage, APausedHoldOnTheBrakesSaysSo)
{
    Page p;
    p.chooseAndStart();
    QTest::mouseClick(p.page->pauseButton(), Qt::LeftButton);
    p.page->takeFrame();
    EXPECT_EQ(p.page->stateLabel()->text(), "paused (holding)");
    p.live.brakes = true;
    p.page->takeFrame();
    EXPECT_EQ(p.page->stateLabel()->text(), "paused (holding); brakes on");
    p.live.brakes = false;
    QTest::mouseClick(p.page->resumeButton(), Qt::LeftButton);
    p.page->takeFrame();
    EXPECT_EQ(p.page->stateLabel()->text(), "running");
}

TEST(SessionPage, AlarmsShowByPriorityFlashAndAreAcknowledged)
{
    Page p;
    p.chooseAndStart();
    p.live.pendingEvents.push_back({1.0, AlarmPriority::Low,
        clinical::SessionEventCode::RecordingBacklog, "recorder slow", false, 1});
    p.live.pendingEvents.push_back({1.5, AlarmPriority::Medium,
        clinical::SessionEventCode::SafetyLimit, "tracking error 6 mm", true, 2});
    p.live.pendingEvents.push_back({2.0, AlarmPriority::High,
        clinical::SessionEventCode::RobotFault, "drive fault actuator 2", true, 3});
    p.page->takeFrame();
    AlarmBanner* banner = p.page->alarms();
    ASSERT_TRUE(banner->shown());
    EXPECT_EQ(banner->shown()->sequence, 3u); // the high one first
    EXPECT_EQ(alarmFlashPeriodMs(AlarmPriority::High), 500);
    EXPECT_EQ(alarmFlashPeriodMs(AlarmPriority::Low), 0);
    // High flashes at 2 Hz: within a second the banner is lit and dark.
    bool sawLit = false;
    bool sawDark = false;
    for (int i = 0; i < 40 && !(sawLit && sawDark); ++i) {
        QTest::qWait(40);
        banner->animate();
        (banner->lit() ? sawLit : sawDark) = true;
    }
    EXPECT_TRUE(sawLit);
    EXPECT_TRUE(sawDark);
    EXPECT_GE(p.page->eventLog()->count(), 4); // started + three alarms

    QTest::mouseClick(banner->acknowledgeButton(), Qt::LeftButton);
    ASSERT_EQ(p.live.acknowledged.size(), 1u);
    EXPECT_EQ(p.live.acknowledged[0], 3u);
    ASSERT_TRUE(banner->shown());
    EXPECT_EQ(banner->shown()->sequence, 2u);
    QTest::mouseClick(banner->acknowledgeButton(), Qt::LeftButton);
    EXPECT_EQ(p.live.acknowledged.back(), 2u);
    ASSERT_TRUE(banner->shown());
    EXPECT_EQ(banner->shown()->priority, AlarmPriority::Low); // steady, needs no acknowledgement
    EXPECT_FALSE(banner->acknowledgeButton()->isVisible());
    EXPECT_TRUE(
        p.page->eventLog()->item(p.page->eventLog()->count() - 1)->text().contains("acknowledged"));
}

TEST(SessionPage, AnnotationsGoToTheSessionAndTheLog)
{
    Page p;
    p.chooseAndStart();
    QTest::keyClicks(p.page->noteEdit(), "patient reports pain");
    QTest::mouseClick(p.page->noteButton(), Qt::LeftButton);
    ASSERT_EQ(p.live.notes.size(), 1u);
    EXPECT_EQ(p.live.notes[0], "patient reports pain");
    EXPECT_TRUE(p.page->noteEdit()->text().isEmpty());
    EXPECT_TRUE(p.page->eventLog()
                    ->item(p.page->eventLog()->count() - 1)
                    ->text()
                    .contains("patient reports pain"));
}

TEST(SessionPage, AFinishedSessionShowsItsSummaryAndEmitsItsId)
{
    Page p;
    QSignalSpy finished(p.page.get(), &SessionPage::sessionFinished);
    QSignalSpy active(p.page.get(), &SessionPage::sessionActiveChanged);
    p.chooseAndStart();
    QTest::qWait(200);
    QTest::mouseClick(p.page->stopButton(), Qt::LeftButton);
    EXPECT_EQ(p.live.stops, 1);
    p.page->takeFrame(); // the session reports Finished
    EXPECT_EQ(p.live.finishes, 1);
    EXPECT_EQ(p.page->view(), SessionPage::View::Summary);
    ASSERT_EQ(finished.count(), 1);
    EXPECT_EQ(finished.at(0).at(0).value<qint64>(), 42);
    ASSERT_EQ(active.count(), 2);
    EXPECT_FALSE(active.at(1).at(0).toBool());
    EXPECT_TRUE(p.page->summaryLabel()->text().contains("#42"));
    EXPECT_TRUE(p.page->summaryLabel()->text().contains("leg 4.21 kg +- 0.12 kg (weighed)"))
        << p.page->summaryLabel()->text().toStdString();
}

// The page over the application's own adapters: a temporary clinic, the session runner, the twin.
class SessionPageFlow : public ::testing::Test {
protected:
    SessionPageFlow()
        : patients_(clinic_.db().patients(), clinic_.actor()),
          protocols_(
              clinic_.db().protocols(), clinic_.db().patients(), clinic_.db().sessions(),
              [] { return model::parseRobotDescription(model::builtinRobotDescriptionJson()); },
              clinic_.actor()),
          live_(clinic_.db(), clinic_.actor())
    {
        clinical::PatientRecord p;
        p.mrn = "FLOW-1";
        p.givenName = "Marta";
        p.familyName = "Soler";
        p.birthDate = "1984-06-02";
        p.sex = "f";
        p.affectedSide = "right";
        p.diagnosis = "ACL reconstruction";
        p.bodyMassKg = 62.0;
        p.consent = true;
        patientId_ = clinic_.db().patients().add(clinic_.therapist(), p);
        page_ = std::make_unique<SessionPage>(live_, patients_, protocols_);
        page_->resize(1400, 900);
        page_->show();
        QApplication::processEvents();
    }

    ~SessionPageFlow() override
    {
        if (page_->sessionActive()) {
            page_->emergencyStop();
            try {
                live_.finish();
            } catch (const ServiceError&) {
                // The test has failed already; the clinic goes with the fixture.
            }
        }
    }

    void choose(const QString& protocol, ClockMode clock, double rateHz)
    {
        page_->setClockMode(clock);
        page_->setRateHz(rateHz);
        page_->prepareFor(patientId_);
        const int index = page_->protocolBox()->findText(protocol, Qt::MatchStartsWith);
        ASSERT_GE(index, 0) << protocol.toStdString();
        page_->protocolBox()->setCurrentIndex(index);
        QTest::mouseClick(page_->preflightButton(), Qt::LeftButton);
        for (int i = 0; i < page_->preflightList()->topLevelItemCount(); ++i) {
            const QTreeWidgetItem* item = page_->preflightList()->topLevelItem(i);
            EXPECT_EQ(item->text(0), "pass")
                << item->text(1).toStdString() << ": " << item->text(2).toStdString();
        }
        ASSERT_TRUE(page_->startButton()->isEnabled())
            << page_->messageLabel()->text().toStdString();
    }

    void start()
    {
        QTest::mouseClick(page_->startButton(), Qt::LeftButton);
        ASSERT_TRUE(page_->sessionActive()) << page_->messageLabel()->text().toStdString();
    }

    // Lets the frame timer run until done() (or the timeout).
    bool waitFor(const std::function<bool()>& done, int timeoutMs = 60'000)
    {
        QElapsedTimer clock;
        clock.start();
        while (!done()) {
            if (clock.elapsed() > timeoutMs) {
                return false;
            }
            QTest::qWait(20);
        }
        return true;
    }

    test::ClinicFixture clinic_;
    gui::PatientServiceAdapter patients_;
    gui::ProtocolServiceAdapter protocols_;
    gui::WorkerLiveSession live_;
    std::int64_t patientId_ = 0;
    std::unique_ptr<SessionPage> page_;
};

const QString kFlexion = QStringLiteral("Flexion-extension with rotations");

TEST_F(SessionPageFlow, TheGuiRingNeverOverflowsAt1kHz)
{
    choose(kFlexion, ClockMode::RealTime, 1000.0);
    start();
    QTest::qWait(3000);
    page_->takeFrame();
    EXPECT_GE(page_->samplesTaken(), 2000u);
    EXPECT_EQ(live_.status().loop.displayDropped, 0u);
    page_->emergencyStop();
}

} // namespace
} // namespace genu::ui
