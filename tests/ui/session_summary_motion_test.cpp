// The motion a session achieved, stored in its summary by the session runner (fast clock, twin,
// temporary SQLite clinic) and read back by the patient history without the recorded samples; a
// session recorded before the summary carried it still gets the same values from its samples.
#include "app/gui/session_history_adapter.hpp"
#include "app/session/session_runner.hpp"
#include "core/clinical/motion_metrics.hpp"
#include "tests/ui/clinic_fixture.hpp"
#include "ui/patients/patient_history_view.hpp"
#include "ui/patients/session_trends.hpp"

#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QSqlQuery>

#include <gtest/gtest.h>

#include <numbers>
#include <optional>

namespace genu::gui {
namespace {

constexpr double kTolerance = 1e-9;

// The real adapter, counting how often the history re-reads a recording.
class CountingSessionHistory : public DatabaseSessionHistory {
public:
    using DatabaseSessionHistory::DatabaseSessionHistory;
    std::vector<telemetry::Sample> samples(
        std::int64_t id, const clinical::TimeWindow& window) override
    {
        ++reads_;
        return DatabaseSessionHistory::samples(id, window);
    }
    int reads() const noexcept { return reads_; }

private:
    int reads_ = 0;
};

class SessionSummaryMotionTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        patient_.mrn = "MOTION-1";
        patient_.givenName = "Irene";
        patient_.familyName = "Soler";
        patient_.birthDate = "1985-09-02";
        patient_.sex = "f";
        patient_.affectedSide = "left";
        patient_.diagnosis = "ACL-deficient knee";
        patient_.bodyMassKg = 64.0;
        patient_.consent = true;
        patient_.id = clinic_.db().patients().add(clinic_.therapist(), patient_);
    }

    // One session as `genu-cli session run --fast` runs it; returns its id.
    std::int64_t run(const std::string& protocol, std::optional<double> durationS = std::nullopt)
    {
        session::SessionRunner runner(
            clinic_.db(), clinic_.therapist(), clinic_.db().connection().settings());
        session::SessionRequest request;
        request.patientId = patient_.id;
        request.protocolName = protocol;
        request.clock = session::ClockMode::Fast;
        request.durationS = durationS;
        runner.prepare(request);
        runner.start();
        runner.run();
        const session::SessionOutcome outcome = runner.finish();
        EXPECT_TRUE(outcome.sessionId.has_value());
        return outcome.sessionId.value_or(0);
    }

    clinical::SessionRecord record(std::int64_t id)
    {
        return clinic_.db().sessions().get(clinic_.therapist(), id);
    }
    std::vector<telemetry::Sample> samples(std::int64_t id)
    {
        return clinic_.db().sessions().samples(clinic_.therapist(), id, {});
    }

    static QJsonObject summaryOf(const clinical::SessionRecord& r)
    {
        return QJsonDocument::fromJson(QByteArray::fromStdString(r.summary)).object();
    }

    // The summary as the runner wrote it before it stored the motion.
    static std::string withoutMotion(const std::string& summary)
    {
        QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(summary)).object();
        o.remove(QStringLiteral("range_of_motion"));
        o.remove(QStringLiteral("lachman"));
        return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
    }

    // Rewrites a finished session's stored summary, as a clinic's database from before holds it.
    void storeSummary(std::int64_t id, const std::string& summary)
    {
        {
            QSqlDatabase db =
                QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("legacy"));
            db.setDatabaseName(QString::fromStdString(clinic_.databasePath()));
            ASSERT_TRUE(db.open());
            QSqlQuery q(db);
            ASSERT_TRUE(q.prepare(QStringLiteral("UPDATE sessions SET summary = ? WHERE id = ?")));
            q.addBindValue(QString::fromStdString(summary));
            q.addBindValue(static_cast<qlonglong>(id));
            ASSERT_TRUE(q.exec());
            EXPECT_EQ(q.numRowsAffected(), 1);
            q.finish();
            db.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("legacy"));
    }

    // What the history measures from the recording for a summary without the motion.
    ui::SessionTrendPoint fallback(
        const clinical::SessionRecord& stored, const std::vector<telemetry::Sample>& recorded)
    {
        clinical::SessionRecord old = stored;
        old.summary = withoutMotion(stored.summary);
        ui::SessionTrendPoint point = ui::trendPointOf(old);
        EXPECT_TRUE(ui::needsSamples(point));
        EXPECT_FALSE(ui::hasRange(point));
        ui::measure(point, recorded);
        return point;
    }

    static void expectSameMotion(const ui::SessionTrendPoint& a, const ui::SessionTrendPoint& b)
    {
        ASSERT_TRUE(ui::hasRange(a));
        ASSERT_TRUE(ui::hasRange(b));
        EXPECT_NEAR(*a.rangeXMm, *b.rangeXMm, kTolerance);
        EXPECT_NEAR(*a.rangeZMm, *b.rangeZMm, kTolerance);
        EXPECT_NEAR(*a.rangeThetaDeg, *b.rangeThetaDeg, kTolerance);
        EXPECT_NEAR(*a.rangePsiDeg, *b.rangePsiDeg, kTolerance);
        ASSERT_EQ(a.lachmanMm.has_value(), b.lachmanMm.has_value());
        if (a.lachmanMm) {
            EXPECT_NEAR(*a.lachmanMm, *b.lachmanMm, kTolerance);
        }
    }

    test::ClinicFixture clinic_;
    clinical::PatientRecord patient_;
};

TEST_F(
    SessionSummaryMotionTest, ALachmanTestStoresTheRangeOfMotionAndTheDisplacementTheRecordingGives)
{
    const std::int64_t id = run("Lachman test");
    const clinical::SessionRecord stored = record(id);
    ASSERT_EQ(stored.status, clinical::SessionStatus::Completed);
    const std::vector<telemetry::Sample> recorded = samples(id);
    ASSERT_EQ(static_cast<std::int64_t>(recorded.size()), stored.samples);

    const QJsonObject summary = summaryOf(stored);
    const QJsonObject range = summary.value(QStringLiteral("range_of_motion")).toObject();
    for (const char* key : {"x_m", "z_m", "theta_rad", "psi_rad"}) {
        EXPECT_TRUE(range.value(QLatin1String(key)).isDouble()) << key << " in " << stored.summary;
    }
    const QJsonValue displacement =
        summary.value(QStringLiteral("lachman")).toObject().value(QStringLiteral("displacement_m"));
    ASSERT_TRUE(displacement.isDouble()) << stored.summary;

    // In SI as stored, against the one definition over the recorded samples.
    const clinical::MotionMetrics measured = clinical::motionMetricsOf(recorded);
    const std::array<double, 4> rom = measured.rangeOfMotion().value();
    EXPECT_NEAR(range.value(QStringLiteral("x_m")).toDouble(), rom[0], kTolerance);
    EXPECT_NEAR(range.value(QStringLiteral("z_m")).toDouble(), rom[1], kTolerance);
    EXPECT_NEAR(range.value(QStringLiteral("theta_rad")).toDouble(), rom[2], kTolerance);
    EXPECT_NEAR(range.value(QStringLiteral("psi_rad")).toDouble(), rom[3], kTolerance);
    EXPECT_NEAR(displacement.toDouble(), measured.lachmanDisplacement().value(), kTolerance);
    // The template pulls the tibia 6 mm forward along the anterior direction.
    EXPECT_GT(displacement.toDouble(), 0.003);
    EXPECT_LT(displacement.toDouble(), 0.009);

    // The history reads it from the summary alone, and gets what its fallback measures.
    const ui::SessionTrendPoint fromSummary = ui::trendPointOf(stored);
    EXPECT_TRUE(fromSummary.lachman);
    EXPECT_FALSE(ui::needsSamples(fromSummary));
    expectSameMotion(fromSummary, fallback(stored, recorded));
}

TEST_F(SessionSummaryMotionTest, AnExerciseStoresItsRangeOfMotionAndNoLachmanDisplacement)
{
    const std::int64_t id = run("Flexion-extension with rotations", 3.0);
    const clinical::SessionRecord stored = record(id);
    ASSERT_EQ(stored.status, clinical::SessionStatus::Stopped);
    const QJsonObject summary = summaryOf(stored);
    EXPECT_TRUE(summary.value(QStringLiteral("range_of_motion")).isObject()) << stored.summary;
    EXPECT_FALSE(summary.contains(QStringLiteral("lachman"))) << stored.summary;

    const ui::SessionTrendPoint fromSummary = ui::trendPointOf(stored);
    EXPECT_FALSE(fromSummary.lachman);
    EXPECT_FALSE(ui::needsSamples(fromSummary));
    EXPECT_GT(fromSummary.rangeXMm.value_or(0.0), 1.0); // the path moved in its first 3 s
    expectSameMotion(fromSummary, fallback(stored, samples(id)));
}

TEST_F(SessionSummaryMotionTest,
    TheHistoryPlotsTheStoredMotionWithoutReadingSamplesAndMeasuresOlderSessions)
{
    const std::int64_t id = run("Lachman test");
    const ui::SessionTrendPoint stored = ui::trendPointOf(record(id));
    {
        CountingSessionHistory history(clinic_.db(), clinic_.actor());
        ui::PatientHistoryView view(history);
        ASSERT_TRUE(view.showPatient(patient_, true));
        ASSERT_EQ(view.trend().size(), 1u);
        expectSameMotion(view.trend()[0], stored);
        EXPECT_EQ(history.reads(), 0);
    }
    // The same session as a clinic recorded it before the summary carried the motion.
    storeSummary(id, withoutMotion(record(id).summary));
    ASSERT_FALSE(ui::hasRange(ui::trendPointOf(record(id))));
    CountingSessionHistory history(clinic_.db(), clinic_.actor());
    ui::PatientHistoryView view(history);
    ASSERT_TRUE(view.showPatient(patient_, true));
    ASSERT_EQ(view.trend().size(), 1u);
    EXPECT_EQ(history.reads(), 1);
    expectSameMotion(view.trend()[0], stored);
}

} // namespace
} // namespace genu::gui
