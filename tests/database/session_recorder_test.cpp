#include "database/clinic_database.hpp"
#include "database/session_recorder.hpp"
#include "tests/database/support/database_fixture.hpp"
#include "tests/database/support/postgres_server.hpp"
#include "tests/database/support/test_sample_source.hpp"

#include <gtest/gtest.h>

#include <pthread.h>

#include <array>
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>

namespace genu::database {
namespace {

using namespace std::chrono_literals;

class SessionRecorderTest : public test::DatabaseTest {
protected:
    void SetUp() override
    {
        test::DatabaseTest::SetUp();
        if (HasFatalFailure()) {
            return;
        }
        db_ = initialise();
        therapist_ = login(*db_, "therapist", test::kTherapistPassword);
        SessionStart s;
        s.patientId = db_->patients().add(therapist_, examplePatient("MRN-REC"));
        s.protocolVersionId = db_->protocols().latest(therapist_, "Ankle rotation").id;
        s.side = "right";
        s.rateHz = 1000.0;
        s.robotDescription = "{}";
        s.softwareVersion = "test";
        s.estimator = "rls";
        s.estimatorParameters = "{}";
        s.gains = "{}";
        sessionId_ = db_->sessions().create(therapist_, s);
    }

    // Waits up to 20 s for CONDITION.
    static bool eventually(const std::function<bool()>& condition)
    {
        for (int i = 0; i < 400; ++i) {
            if (condition()) {
                return true;
            }
            std::this_thread::sleep_for(50ms);
        }
        return condition();
    }

    void expectContiguous(std::uint64_t n)
    {
        const auto samples = db_->sessions().samples(therapist_, sessionId_, {});
        ASSERT_EQ(samples.size(), n);
        for (std::size_t k = 0; k < samples.size(); ++k) {
            ASSERT_EQ(samples[k].tick, k);
            ASSERT_EQ(samples[k].t, test::makeSample(k, 1000.0).t);
        }
        EXPECT_EQ(
            db_->sessions().get(therapist_, sessionId_).samples, static_cast<std::int64_t>(n));
    }

    std::unique_ptr<ClinicDatabase> db_;
    Actor therapist_;
    std::int64_t sessionId_ = 0;
};

TEST_P(SessionRecorderTest, DrainsInBatchesWhileTheProducerRuns)
{
    test::TestSampleSource source;
    RecorderOptions o;
    o.period = 50ms;
    SessionRecorder recorder(settings_, sessionId_, source, o);
    recorder.start();
    for (std::uint64_t k = 0; k < 3000; ++k) {
        source.push(test::makeSample(k, 1000.0));
        if (k % 500 == 499) {
            std::this_thread::sleep_for(60ms);
        }
    }
    const RecorderStatistics stats = recorder.stop();
    EXPECT_EQ(stats.written, 3000u);
    EXPECT_GE(stats.batches, 3u) << "one transaction per period, not per sample or per session";
    EXPECT_EQ(stats.failedBatches, 0u);
    EXPECT_EQ(source.size(), 0u);
    expectContiguous(3000);
}

TEST_P(SessionRecorderTest, StartFailsClearlyWhenTheDatabaseIsGone)
{
    test::TestSampleSource source;
    ConnectionSettings wrong = settings_;
    wrong.path = dir_.file("no-such.db");
    wrong.database = "no_such_database";
    SessionRecorder recorder(wrong, sessionId_, source);
    EXPECT_THROW(recorder.start(), DatabaseError);
}

// The database refuses writes for a while (SQLite: another writer holds it; PostgreSQL: the
// server is stopped): the alarm rises, samples wait in memory, and everything is written, once and
// in order, when the database is back.
TEST_P(SessionRecorderTest, UnwritableDatabaseRaisesTheAlarmKeepsSamplesAndRecovers)
{
    test::TestSampleSource source;
    RecorderOptions o;
    o.period = 50ms;
    ConnectionSettings recorderSettings = settings_;
    recorderSettings.busyTimeoutMs = 50;
    std::atomic<int> raised{0};
    std::atomic<int> cleared{0};
    SessionRecorder recorder(recorderSettings, sessionId_, source, o);
    recorder.setAlarmHandler(
        [&](const std::string& message) { (message.empty() ? cleared : raised).fetch_add(1); });
    recorder.start();
    for (std::uint64_t k = 0; k < 500; ++k) {
        source.push(test::makeSample(k, 1000.0));
    }
    ASSERT_TRUE(eventually([&] { return recorder.statistics().written == 500; }));
    std::unique_ptr<Connection> blocker;
    if (GetParam() == Driver::Sqlite) {
        blocker = std::make_unique<Connection>(settings_, OpenMode::Existing);
        blocker->execute(QStringLiteral("BEGIN IMMEDIATE"), "test");
    } else {
        db_.reset();
        test::PostgresServer::instance().stop();
    }
    for (std::uint64_t k = 500; k < 2500; ++k) {
        source.push(test::makeSample(k, 1000.0));
    }
    EXPECT_TRUE(eventually([&] { return recorder.alarm(); }));
    EXPECT_TRUE(eventually([&] { return recorder.statistics().buffered == 2000; }));
    EXPECT_FALSE(recorder.lastError().empty());
    EXPECT_EQ(recorder.statistics().written, 500u);
    if (GetParam() == Driver::Sqlite) {
        blocker->execute(QStringLiteral("COMMIT"), "test");
        blocker.reset();
    } else {
        test::PostgresServer::instance().start();
        db_ = std::make_unique<ClinicDatabase>(settings_, options());
    }
    EXPECT_TRUE(eventually([&] { return !recorder.alarm(); }));
    const RecorderStatistics stats = recorder.stop();
    EXPECT_EQ(stats.written, 2500u);
    EXPECT_EQ(stats.buffered, 0u);
    EXPECT_GE(stats.failedBatches, 1u);
    EXPECT_EQ(raised.load(), 1);
    EXPECT_EQ(cleared.load(), 1);
    expectContiguous(2500);
}

TEST_P(SessionRecorderTest, FullMemoryBufferLeavesSamplesInTheRingInsteadOfDroppingThem)
{
    test::TestSampleSource source;
    RecorderOptions o;
    o.period = 20ms;
    o.maxBufferedSamples = 1000;
    ConnectionSettings recorderSettings = settings_;
    recorderSettings.busyTimeoutMs = 20;
    SessionRecorder recorder(recorderSettings, sessionId_, source, o);
    std::unique_ptr<Connection> blocker;
    if (GetParam() == Driver::Sqlite) {
        blocker = std::make_unique<Connection>(settings_, OpenMode::Existing);
    }
    recorder.start();
    if (GetParam() == Driver::Sqlite) {
        blocker->execute(QStringLiteral("BEGIN IMMEDIATE"), "test");
    } else {
        // A lock on the session row keeps the recorder's batches from committing.
        blocker = std::make_unique<Connection>(settings_, OpenMode::Existing);
        blocker->execute(QStringLiteral("BEGIN"), "test");
        blocker->execute(QString::fromStdString("SELECT * FROM sessions WHERE id = " +
                             std::to_string(sessionId_) + " FOR UPDATE"),
            "test");
    }
    for (std::uint64_t k = 0; k < 5000; ++k) {
        source.push(test::makeSample(k, 1000.0));
    }
    EXPECT_TRUE(
        eventually([&] { return recorder.alarm() && recorder.statistics().buffered == 1000; }));
    EXPECT_EQ(source.size(), 4000u) << "the rest waits in the ring, where the worker sees it fill";
    blocker->execute(QStringLiteral("COMMIT"), "test");
    blocker.reset();
    EXPECT_TRUE(eventually([&] { return recorder.statistics().written == 5000; }));
    recorder.stop();
    EXPECT_EQ(source.dropped(), 0u);
    expectContiguous(5000);
}

// The recording ring as the recorder drains it, noting which thread drains.
class NamingSampleSource final : public test::TestSampleSource {
public:
    std::size_t drain(std::span<telemetry::Sample> out) noexcept override
    {
        std::array<char, 16> name{};
        pthread_getname_np(pthread_self(), name.data(), name.size());
        {
            const std::lock_guard lock(mutex_);
            drainer_ = name;
        }
        return test::TestSampleSource::drain(out);
    }
    std::string drainer() const
    {
        const std::lock_guard lock(mutex_);
        return std::string(drainer_.data());
    }

private:
    mutable std::mutex mutex_;
    std::array<char, 16> drainer_{};
};

// `top -H` and perf find the recorder by its name.
TEST_P(SessionRecorderTest, NamesItsThreadGenuRec)
{
    NamingSampleSource source;
    RecorderOptions o;
    o.period = 20ms;
    SessionRecorder recorder(settings_, sessionId_, source, o);
    recorder.start();
    source.push(test::makeSample(0, 1000.0));
    EXPECT_TRUE(eventually([&] { return recorder.statistics().written == 1; }));
    EXPECT_EQ(source.drainer(), "genu-rec");
    EXPECT_STREQ(kRecorderThreadName, "genu-rec");
    recorder.stop();
}

GENU_DATABASE_TEST_SUITE(SessionRecorderTest);

} // namespace
} // namespace genu::database
