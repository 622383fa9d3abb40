// genu-cli session run end to end (cli.md "clinic data"), on both drivers: a short session on the
// digital twin with the virtual clock, then session list/show/export see it.
#include "database/clinic_database.hpp"
#include "tests/database/support/database_fixture.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/daq_wiring.hpp"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <fstream>

namespace genu::database {
namespace {

class SessionRunTest : public test::DatabaseTest {
protected:
    void SetUp() override
    {
        test::DatabaseTest::SetUp();
        url_ = settings_.driver == Driver::Sqlite ? settings_.path
                                                  : "postgresql://" + settings_.user + "@/" +
                settings_.database + "?host=" + settings_.host;
        auto db = initialise();
        const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
        db->patients().add(therapist, examplePatient("MRN-RUN"));
        // The heaviest body mass the clinic records: its 15 kg leg overloads CF1's drives.
        database::PatientRecord heavy = examplePatient("MRN-HEAVY");
        heavy.bodyMassKg = 250.0;
        db->patients().add(therapist, heavy);
    }

    struct Result {
        int exitCode = -1;
        std::string out;
        std::string err;
    };

    Result cli(std::vector<std::string> args) const
    {
        args.insert(args.end(), {"--db", url_, "--user", "therapist"});
        test::ProcessOptions options;
        options.environment = {{"GENU_PASSWORD", test::kTherapistPassword}};
        const test::ProcessResult r = test::runCli(args, options);
        return {r.exitCode, r.out, r.err};
    }

    static QJsonObject object(const Result& r)
    {
        return QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    }
    static QJsonArray array(const Result& r)
    {
        return QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).array();
    }

    QJsonArray sessions() const
    {
        const Result r = cli({"session", "list", "--json"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return array(r);
    }

    std::string url_;
};

TEST_P(SessionRunTest, AFastSessionIsRecordedCompletedWithItsSamplesEventsAndSummary)
{
    const Result run =
        cli({"session", "run", "--patient", "MRN-RUN", "--protocol", "Lachman test", "--fast"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const QJsonObject summary = object(run);
    ASSERT_FALSE(summary.isEmpty()) << run.out;
    EXPECT_EQ(summary.value("status").toString(), "completed");
    EXPECT_EQ(summary.value("repetitions").toInt(), 3);
    EXPECT_EQ(summary.value("planned_repetitions").toInt(), 3);
    EXPECT_EQ(summary.value("estimator").toString(), "wls");
    EXPECT_EQ(summary.value("clock").toString(), "fast");
    EXPECT_EQ(summary.value("overall").toObject().value("mae_mm").toArray().size(), 4);
    EXPECT_EQ(summary.value("overall").toObject().value("rv_control_n").toArray().size(), 4);
    EXPECT_TRUE(summary.value("leg_mass_kg").isDouble());
    EXPECT_TRUE(summary.value("leg_mass_sigma_kg").isDouble());
    EXPECT_FALSE(summary.value("alarms").toObject().value("emergency_stop").toBool());
    const double duration = summary.value("duration_s").toDouble();
    EXPECT_GE(duration, summary.value("planned_duration_s").toDouble());
    const int samples = summary.value("samples").toInt();
    // One sample per tick at 100 Hz, every tick recorded.
    EXPECT_NEAR(samples, duration * 100.0 + 1.0, 1.0);

    const QJsonArray listed = sessions();
    ASSERT_EQ(listed.size(), 1);
    const QJsonObject s = listed[0].toObject();
    EXPECT_EQ(s.value("status").toString(), "completed");
    EXPECT_EQ(s.value("samples").toInt(), samples);
    EXPECT_EQ(s.value("estimator").toString(), "wls");
    EXPECT_EQ(s.value("patient").toString(), "MRN-RUN");
    const std::string id = std::to_string(s.value("id").toInt());

    const Result show = cli({"session", "show", "--id", id, "--json"});
    ASSERT_EQ(show.exitCode, 0) << show.err;
    const QJsonObject shown = object(show);
    EXPECT_EQ(shown.value("summary").toObject().value("repetitions").toInt(), 3);
    // The motion the patient history plots, stored with the summary
    // (core/clinical/motion_metrics.hpp).
    EXPECT_GT(shown.value("summary")
                  .toObject()
                  .value("range_of_motion")
                  .toObject()
                  .value("x_m")
                  .toDouble(),
        0.0);
    EXPECT_GT(shown.value("summary")
                  .toObject()
                  .value("lachman")
                  .toObject()
                  .value("displacement_m")
                  .toDouble(),
        0.0);
    EXPECT_EQ(shown.value("software_version").toString().left(5), "genu ");
    {
        // Everything recorded (clinical.md): the description the worker ran with, the gains.
        ClinicDatabase db(settings_);
        const Actor therapist = login(db, "therapist", test::kTherapistPassword);
        const SessionRecord record = db.sessions().get(therapist, s.value("id").toInt());
        EXPECT_NE(record.robotDescription.find("relevant_parameters"), std::string::npos);
        EXPECT_NE(record.gains.find("kp_n_per_m"), std::string::npos);
        EXPECT_EQ(db.sessions().events(therapist, record.id).empty(), false);
    }
    EXPECT_NE(show.out.find("leg_mass_scale"), std::string::npos);
    EXPECT_NE(show.out.find("the protocol chose window least squares"), std::string::npos);
    EXPECT_NE(show.out.find("session started"), std::string::npos);
    EXPECT_NE(show.out.find("protocol completed"), std::string::npos);

    const std::string csv = dir_.file("run.csv");
    const Result exported =
        cli({"session", "export", "--id", id, "--format", "csv", "--output", csv});
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    std::ifstream in(csv);
    int lines = 0;
    for (std::string line; std::getline(in, line);) {
        ++lines;
    }
    EXPECT_EQ(lines, 1 + samples);
}

TEST_P(SessionRunTest, ADurationStopsTheSessionUnderControl)
{
    const Result run = cli({"session", "run", "--patient", "MRN-RUN", "--protocol",
        "Flexion-extension with rotations", "--fast", "--duration", "4", "--estimator", "rls"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const QJsonObject summary = object(run);
    EXPECT_EQ(summary.value("status").toString(), "stopped");
    EXPECT_EQ(summary.value("estimator").toString(), "rls");
    EXPECT_EQ(
        summary.value("estimator_reason").toString(), "the operator chose recursive least squares");
    EXPECT_EQ(summary.value("final_state").toString(), "stopped");
    // The stop decelerates along the path: the session ends a little after the 4 s.
    EXPECT_GE(summary.value("duration_s").toDouble(), 4.0);
    EXPECT_LT(summary.value("duration_s").toDouble(), 15.0);
    const QJsonArray listed = sessions();
    ASSERT_EQ(listed.size(), 1);
    EXPECT_EQ(listed[0].toObject().value("status").toString(), "stopped");
    EXPECT_GT(listed[0].toObject().value("samples").toInt(), 400);
    const Result show =
        cli({"session", "show", "--id", std::to_string(listed[0].toObject().value("id").toInt())});
    EXPECT_NE(show.out.find("the worker received stop"), std::string::npos) << show.out;
}

TEST_P(SessionRunTest, BadRequestsExitTwoNamingTheOptionAndRecordNothing)
{
    struct Case {
        std::vector<std::string> args;
        std::string expected;
    };
    const std::vector<Case> cases{
        {{"--patient", "MRN-NONE", "--protocol", "Lachman test"}, "--patient"},
        {{"--patient", "MRN-RUN", "--protocol", "No such protocol"}, "--protocol"},
        {{"--patient", "MRN-RUN", "--protocol", "Lachman test", "--estimator", "ekf"},
            "--estimator"},
        {{"--patient", "MRN-RUN", "--protocol", "Lachman test", "--backend", "daq"}, "--backend"},
        {{"--patient", "MRN-RUN", "--protocol", "Lachman test", "--duration", "-1"}, "--duration"},
        {{"--patient", "MRN-RUN", "--protocol", "Lachman test", "--fast", "--realtime"},
            "--realtime"},
        {{"--protocol", "Lachman test"}, "--patient"},
        {{"--patient", "MRN-RUN", "--protocol", "Active flexion-extension", "--patient-behaviour",
             "dancing"},
            "--patient-behaviour: 'dancing' is none of"},
        {{"--patient", "MRN-RUN", "--protocol", "Active flexion-extension", "--patient-behaviour",
             "helping:lots"},
            "--patient-behaviour: 'lots'"},
        {{"--patient", "MRN-RUN", "--protocol", "Active flexion-extension", "--patient-behaviour",
             "helping:500"},
            "--patient-behaviour: the scripted patient's force must be 0..150 N"},
        {{"--patient", "MRN-RUN", "--protocol", "Active flexion-extension", "--patient-behaviour",
             "leading:fast"},
            "--patient-behaviour: 'fast' after ':' is not a pace in mm/s"},
        {{"--patient", "MRN-RUN", "--protocol", "Active flexion-extension", "--patient-behaviour",
             "leading:500"},
            "--patient-behaviour: the scripted patient's pace must be 1..60 mm/s"},
        {{"--patient", "MRN-RUN", "--protocol", "Active flexion-extension", "--guidance", "120"},
            "--guidance: the guidance must lie in [0, 100] %"},
        {{"--patient", "MRN-RUN", "--protocol", "Lachman test", "--guidance", "50"},
            "--guidance: only an active exercise is guided"},
        {{"--patient", "MRN-RUN", "--protocol", "Lachman test", "--backend", "daq", "--trace",
             "t.csv"},
            "--trace: only with --fast on the twin"},
        // CF1 cannot carry a 250 kg patient's leg through the pivot shift: the reason is given.
        {{"--patient", "MRN-HEAVY", "--protocol", "Pivot shift (partial)"},
            "rejected for this patient"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{"session", "run"};
        if (std::find(c.args.begin(), c.args.end(), "--fast") == c.args.end()) {
            args.push_back("--fast");
        }
        args.insert(args.end(), c.args.begin(), c.args.end());
        const Result r = cli(args);
        EXPECT_EQ(r.exitCode, 2) << c.expected << ": " << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
    EXPECT_EQ(sessions().size(), 0);
}

TEST_P(SessionRunTest, TheRealRobotWithoutItsCardIsRefusedBeforeAnythingIsRecorded)
{
    const std::string configuration =
        test::writeDaqWiringWithoutACard(GENU_SOURCE_DIR, dir_.file("daq.json"));
    const Result run = cli({"session", "run", "--patient", "MRN-RUN", "--protocol", "Lachman test",
        "--backend", "daq", "--daq-config", configuration, "--realtime"});
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_NE(run.err.find("--backend: no usable DAQ card"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(test::kMissingDaqDevice), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;

    const Result misplaced = cli({"session", "run", "--patient", "MRN-RUN", "--protocol",
        "Lachman test", "--daq-config", configuration, "--fast"});
    EXPECT_EQ(misplaced.exitCode, 2) << misplaced.err;
    EXPECT_NE(misplaced.err.find("--daq-config: only with --backend daq"), std::string::npos)
        << misplaced.err;
    EXPECT_EQ(sessions().size(), 0);
}

GENU_DATABASE_TEST_SUITE(SessionRunTest);

} // namespace
} // namespace genu::database
