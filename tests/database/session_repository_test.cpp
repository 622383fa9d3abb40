#include "database/clinic_database.hpp"
#include "database/sample_codec.hpp"
#include "database/session_recorder.hpp"
#include "tests/database/support/database_fixture.hpp"
#include "tests/database/support/test_sample_source.hpp"
#include "tests/support/session_events.hpp"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace genu::database {
namespace {

class SessionRepositoryTest : public test::DatabaseTest {
protected:
    void SetUp() override
    {
        test::DatabaseTest::SetUp();
        if (HasFatalFailure()) {
            return;
        }
        db_ = initialise();
        therapist_ = login(*db_, "therapist", test::kTherapistPassword);
        patientId_ = db_->patients().add(therapist_, examplePatient("MRN-S"));
        protocol_ = db_->protocols().latest(therapist_, "Flexion-extension with hip flexion");
    }

    SessionStart start() const
    {
        SessionStart s;
        s.patientId = patientId_;
        s.protocolVersionId = protocol_.id;
        s.side = "left";
        s.rateHz = 100.0;
        s.robotDescription = R"({"name": "CF1"})";
        s.softwareVersion = "0.1.0";
        s.estimator = "wls";
        s.estimatorParameters = R"({"S": 400})";
        s.gains = R"({"kp": [5800, 5800, 5800, 65000], "kd": [400, 400, 400, 875]})";
        return s;
    }

    // Records N samples of a session through the recorder and returns the session id.
    std::int64_t recordSession(std::uint64_t n, double rateHz)
    {
        SessionStart s = start();
        s.rateHz = rateHz;
        const std::int64_t id = db_->sessions().create(therapist_, s);
        test::TestSampleSource source;
        for (std::uint64_t k = 0; k < n; ++k) {
            source.push(test::makeSample(k, rateHz));
        }
        RecorderOptions o;
        o.period = std::chrono::milliseconds(20);
        SessionRecorder recorder(settings_, id, source, o);
        recorder.start();
        const RecorderStatistics stats = recorder.stop();
        EXPECT_EQ(stats.written, n);
        EXPECT_EQ(stats.buffered, 0u);
        EXPECT_FALSE(recorder.alarm());
        return id;
    }

    std::unique_ptr<ClinicDatabase> db_;
    Actor therapist_;
    std::int64_t patientId_ = 0;
    ProtocolVersion protocol_;
};

bool sameSample(const telemetry::Sample& a, const telemetry::Sample& b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(SampleCodec, RoundTripsEveryFieldBitForBit)
{
    std::vector<telemetry::Sample> in;
    for (std::uint64_t k = 0; k < 300; ++k) {
        in.push_back(test::makeSample(k + 12345, 1000.0));
    }
    in[7].thetaHat[7] = std::nan("");
    in[8].tau[2] = -HUGE_VAL;
    in[9].flags = 0xFFFFFFFFu;
    in[10].stage = -3;
    const QByteArray data = encodeSamples(in);
    const auto out = decodeSamples(data, kSampleEncoding, in.size());
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        ASSERT_TRUE(sameSample(in[i], out[i])) << "sample " << i;
    }
    EXPECT_LT(static_cast<std::size_t>(data.size()), in.size() * sizeof(telemetry::Sample))
        << "compresses";
}

TEST(SampleCodec, DamagedChunksAreReportedAsCorrupt)
{
    const std::vector<telemetry::Sample> in{test::makeSample(0, 100.0), test::makeSample(1, 100.0)};
    QByteArray data = encodeSamples(in);
    EXPECT_THROW(decodeSamples(data, kSampleEncoding, 3), DatabaseError);
    EXPECT_THROW(decodeSamples(data, 99, 2), DatabaseError);
    data.truncate(data.size() / 2);
    EXPECT_THROW(decodeSamples(data, kSampleEncoding, 2), DatabaseError);
}

TEST_P(SessionRepositoryTest, CreatedSessionIsRunningWithEverythingItRanWith)
{
    const std::int64_t id = db_->sessions().create(therapist_, start());
    const SessionRecord r = db_->sessions().get(therapist_, id);
    EXPECT_EQ(r.status, SessionStatus::Running);
    EXPECT_EQ(r.patient, "MRN-S");
    EXPECT_EQ(r.protocol, protocol_.name);
    EXPECT_EQ(r.protocolVersionId, protocol_.id);
    EXPECT_EQ(r.therapist, "therapist");
    EXPECT_EQ(r.robotDescription, start().robotDescription);
    EXPECT_EQ(r.gains, start().gains);
    EXPECT_EQ(r.estimatorParameters, start().estimatorParameters);
    EXPECT_EQ(r.softwareVersion, "0.1.0");
    EXPECT_TRUE(r.endedAt.empty());
    EXPECT_TRUE(db_->interruptedOnOpen().empty());
}

TEST_P(SessionRepositoryTest, CreateValidatesItsInputs)
{
    SessionStart s = start();
    s.side = "middle";
    EXPECT_THROW(db_->sessions().create(therapist_, s), DatabaseError);
    s = start();
    s.gains = "not json";
    EXPECT_THROW(db_->sessions().create(therapist_, s), DatabaseError);
    s = start();
    s.patientId = 999999;
    EXPECT_THROW(db_->sessions().create(therapist_, s), DatabaseError);
    s = start();
    s.protocolVersionId = 999999;
    EXPECT_THROW(db_->sessions().create(therapist_, s), DatabaseError);
    db_->patients().archive(therapist_, "MRN-S");
    EXPECT_THROW(db_->sessions().create(therapist_, start()), DatabaseError);
    const Actor researcher = login(*db_, "researcher", test::kResearcherPassword);
    EXPECT_THROW(db_->sessions().create(researcher, start()), DatabaseError);
}

TEST_P(SessionRepositoryTest, RecordedSamplesReadBackExactlyAndByTimeWindow)
{
    const std::int64_t id = recordSession(1234, 100.0);
    const auto all = db_->sessions().samples(therapist_, id, {});
    ASSERT_EQ(all.size(), 1234u);
    for (std::size_t k = 0; k < all.size(); ++k) {
        ASSERT_TRUE(sameSample(all[k], test::makeSample(k, 100.0))) << "tick " << k;
    }
    const auto window = db_->sessions().samples(therapist_, id, {2.5, 4.0});
    ASSERT_EQ(window.size(), 151u);
    EXPECT_EQ(window.front().tick, 250u);
    EXPECT_EQ(window.back().tick, 400u);
    EXPECT_TRUE(db_->sessions().samples(therapist_, id, {100.0, std::nullopt}).empty());
    const SessionRecord r = db_->sessions().get(therapist_, id);
    EXPECT_EQ(r.samples, 1234);
    ASSERT_TRUE(r.lastT.has_value());
    EXPECT_DOUBLE_EQ(*r.lastT, 12.33);
}

TEST_P(SessionRepositoryTest, AnEventRecordedBeforeEventCodesReadsAsUnspecifiedWithItsKindAndText)
{
    // As a Genu of schema 3 wrote it: no code, no value (migration 0004 adds both).
    const std::int64_t id = recordSession(10, 100.0);
    Query q(db_->connection(),
        QStringLiteral("INSERT INTO session_events (session_id, t, kind, priority, text, "
                       "created_at) VALUES (?, 0.5, 'alarm', 'high', 'tracking error', "
                       "'2026-01-01T00:00:00Z')"));
    q.bind(id).exec("writing an old event");
    q.finish();
    const auto events = db_->sessions().events(therapist_, id);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].code, clinical::SessionEventCode::Unspecified);
    EXPECT_EQ(events[0].value, 0);
    EXPECT_TRUE(clinical::isHighAlarm(events[0]));
    EXPECT_EQ(events[0].text, "tracking error");
}

TEST_P(SessionRepositoryTest, FinishEventsAndListing)
{
    const std::int64_t a = recordSession(10, 100.0);
    const std::int64_t b = db_->sessions().create(therapist_, start());
    db_->sessions().addEvent(
        therapist_, a, test::annotation(0.05, "patient reports pain; \"mild\""));
    clinical::SessionEvent alarm = test::highAlarm(0.02, "tracking error");
    alarm.value = 7;
    db_->sessions().addEvent(therapist_, a, alarm);
    EXPECT_THROW(
        db_->sessions().addEvent(therapist_, a, test::annotation(-0.1, "x")), DatabaseError)
        << "a time before the session";
    db_->sessions().finish(
        therapist_, a, SessionStatus::Completed, R"({"leg_mass_kg": 3.9, "duration_s": 0.1})");
    EXPECT_THROW(db_->sessions().finish(therapist_, a, SessionStatus::Stopped, ""), DatabaseError)
        << "finished twice";
    EXPECT_THROW(
        db_->sessions().finish(therapist_, b, SessionStatus::Interrupted, ""), DatabaseError);
    db_->sessions().finish(therapist_, b, SessionStatus::Stopped, "");
    const auto events = db_->sessions().events(therapist_, a);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].kind, clinical::EventKind::Alarm);
    EXPECT_EQ(events[0].priority, clinical::AlarmPriority::High);
    EXPECT_EQ(events[0].code, clinical::SessionEventCode::SafetyLimit);
    EXPECT_EQ(events[0].value, 7);
    EXPECT_EQ(events[1].code, clinical::SessionEventCode::Annotation);
    EXPECT_EQ(events[1].text, "patient reports pain; \"mild\"");
    EXPECT_EQ(events[1].user, "therapist");
    const auto list = db_->sessions().list(therapist_, std::string("MRN-S"));
    ASSERT_EQ(list.size(), 2u);
    const SessionRecord& first = list[0].id == a ? list[0] : list[1];
    EXPECT_EQ(first.status, SessionStatus::Completed);
    ASSERT_TRUE(first.legMassKg.has_value());
    EXPECT_DOUBLE_EQ(*first.legMassKg, 3.9);
    EXPECT_FALSE(first.endedAt.empty());
    EXPECT_TRUE(db_->sessions().list(therapist_, std::string("MRN-NONE")).empty());
    const Actor researcher = login(*db_, "researcher", test::kResearcherPassword);
    const auto pseudonymous = db_->sessions().list(researcher, std::nullopt);
    ASSERT_EQ(pseudonymous.size(), 2u);
    EXPECT_EQ(pseudonymous[0].patient, PatientRepository::pseudonym(patientId_));
    EXPECT_THROW(db_->sessions().list(researcher, std::string("MRN-S")), DatabaseError);
}

TEST_P(SessionRepositoryTest, ExportsCsvAndJsonWithFullPrecision)
{
    const std::int64_t id = recordSession(300, 100.0);
    db_->sessions().finish(therapist_, id, SessionStatus::Completed, R"({"leg_mass_kg": 4.25})");
    std::ostringstream csv;
    EXPECT_EQ(
        db_->sessions().exportSession(therapist_, id, ExportFormat::Csv, {1.0, 1.995}, csv), 100u);
    std::istringstream lines(csv.str());
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header.rfind("tick,t,q_ref1,q_ref2", 0), 0u) << header;
    std::string row;
    std::getline(lines, row);
    const telemetry::Sample expected = test::makeSample(100, 100.0);
    std::vector<std::string> cells;
    std::stringstream rowStream(row);
    for (std::string cell; std::getline(rowStream, cell, ',');) {
        cells.push_back(cell);
    }
    ASSERT_EQ(cells.size(), sampleColumnNames().size());
    EXPECT_EQ(cells[0], "100");
    EXPECT_EQ(std::stod(cells[3]), expected.qRef[1]) << "17 significant digits round-trip";
    std::ostringstream json;
    EXPECT_EQ(db_->sessions().exportSession(therapist_, id, ExportFormat::Json, {}, json), 300u);
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json.str()));
    ASSERT_TRUE(doc.isObject()) << json.str().substr(0, 300);
    const QJsonObject o = doc.object();
    EXPECT_EQ(
        o.value(QStringLiteral("session")).toObject().value(QStringLiteral("status")).toString(),
        QStringLiteral("completed"));
    EXPECT_DOUBLE_EQ(o.value(QStringLiteral("session"))
                         .toObject()
                         .value(QStringLiteral("summary"))
                         .toObject()
                         .value(QStringLiteral("leg_mass_kg"))
                         .toVariant()
                         .toReal(),
        4.25);
    EXPECT_EQ(o.value(QStringLiteral("samples")).toArray().size(), 300);
    EXPECT_EQ(o.value(QStringLiteral("columns")).toArray().size(),
        static_cast<qsizetype>(sampleColumnNames().size()));
    const Actor admin = login(*db_, "admin", test::kAdminPassword);
    int exports = 0;
    for (const AuditEntry& e : db_->audit().entries(admin, 1, 100000)) {
        exports += e.action == "export" ? 1 : 0;
    }
    EXPECT_EQ(exports, 2);
}

TEST_P(SessionRepositoryTest, RunningSessionOfALiveProcessIsNotInterrupted)
{
    const std::int64_t id = db_->sessions().create(therapist_, start());
    ClinicDatabase again(settings_, options());
    EXPECT_TRUE(again.interruptedOnOpen().empty());
    EXPECT_EQ(again.sessions().get(therapist_, id).status, SessionStatus::Running);
}

TEST_P(SessionRepositoryTest, RunningSessionOfADeadProcessIsMarkedInterruptedOnOpen)
{
    const std::int64_t id = recordSession(50, 100.0);
    // Owned by a process that no longer exists on this host.
    db_->connection().execute(
        QString::fromStdString("UPDATE sessions SET owner_process = 'other-boot:1:1' WHERE id = " +
            std::to_string(id)),
        "test");
    // And one of another workstation whose heartbeat stopped long ago.
    const std::int64_t remote = db_->sessions().create(therapist_, start());
    db_->connection().execute(
        QString::fromStdString(
            "UPDATE sessions SET owner_host = 'ws-2', heartbeat_at = '2020-01-01T00:00:00.000Z' "
            "WHERE id = " +
            std::to_string(remote)),
        "test");
    const std::int64_t fresh = db_->sessions().create(therapist_, start());
    db_->connection().execute(
        QString::fromStdString(
            "UPDATE sessions SET owner_host = 'ws-3' WHERE id = " + std::to_string(fresh)),
        "test");
    ClinicDatabase again(settings_, options());
    std::vector<std::int64_t> marked = again.interruptedOnOpen();
    std::sort(marked.begin(), marked.end());
    EXPECT_EQ(marked, (std::vector<std::int64_t>{id, remote}));
    const SessionRecord r = again.sessions().get(therapist_, id);
    EXPECT_EQ(r.status, SessionStatus::Interrupted);
    EXPECT_FALSE(r.endedAt.empty());
    EXPECT_EQ(again.sessions().samples(therapist_, id, {}).size(), 50u)
        << "data up to the crash is intact";
    EXPECT_EQ(again.sessions().get(therapist_, fresh).status, SessionStatus::Running);
}

GENU_DATABASE_TEST_SUITE(SessionRepositoryTest);

} // namespace
} // namespace genu::database
