// genu-cli's clinic-data commands end to end (cli.md "clinic data"), on both drivers.
#include "database/clinic_database.hpp"
#include "database/session_recorder.hpp"
#include "tests/database/support/database_fixture.hpp"
#include "tests/database/support/test_sample_source.hpp"
#include "tests/support/process_runner.hpp"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace genu::database {
namespace {

class CliTest : public test::DatabaseTest {
protected:
    void SetUp() override
    {
        test::DatabaseTest::SetUp();
        url_ = settings_.driver == Driver::Sqlite ? settings_.path
                                                  : "postgresql://" + settings_.user + "@/" +
                settings_.database + "?host=" + settings_.host;
    }

    // stdout and stderr together, as a person at a terminal reads them.
    struct CliResult {
        int exitCode = -1;
        std::string output;
    };

    static CliResult cli(const std::vector<std::string>& args, const std::string& password)
    {
        test::ProcessOptions options;
        options.environment = {{"GENU_PASSWORD", password}};
        return combined(test::runCli(args, options));
    }

    static CliResult combined(const test::ProcessResult& r) { return {r.exitCode, r.out + r.err}; }

    static QJsonDocument json(const CliResult& r)
    {
        const auto newline = r.output.rfind('\n', r.output.size() - 2);
        const std::string last =
            newline == std::string::npos ? r.output : r.output.substr(newline + 1);
        return QJsonDocument::fromJson(QByteArray::fromStdString(last));
    }

    std::string url_;
};

TEST_P(CliTest, ClinicWorkflowFromInitToExport)
{
    auto r = cli({"db", "init", "--db", url_, "--admin", "admin"}, test::kAdminPassword);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(json(r).object().value(QStringLiteral("protocol_templates")).toInt(), 10) << r.output;
    r = cli({"db", "init", "--db", url_, "--admin", "admin"}, test::kAdminPassword);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    ::setenv("GENU_NEW_PASSWORD", test::kTherapistPassword, 1);
    r = cli({"user", "add", "--db", url_, "--user", "admin", "--name", "therapist", "--role",
                "therapist"},
        test::kAdminPassword);
    ::unsetenv("GENU_NEW_PASSWORD");
    ASSERT_EQ(r.exitCode, 0) << r.output;

    const std::vector<std::string> add{"patient", "add", "--db", url_, "--user", "therapist",
        "--mrn", "MRN-7", "--given", "Jo", "--family", "O'Neil; DROP TABLE patients", "--birth",
        "1975-06-01", "--sex", "m", "--side=right", "--mass", "81.5", "--diagnosis",
        "ACL reconstruction"};
    r = cli(add, test::kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = cli(add, test::kTherapistPassword);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.output.find("--mrn: a patient with record number 'MRN-7' already exists"),
        std::string::npos)
        << r.output;
    std::vector<std::string> future = add;
    future[7] = "MRN-8";
    future[13] = "2999-01-01";
    r = cli(future, test::kTherapistPassword);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.output.find("--birth"), std::string::npos) << r.output;
    r = cli(add, "wrong-password-1");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.output.find("unknown user or wrong password"), std::string::npos) << r.output;

    r = cli({"patient", "list", "--db", url_, "--user", "therapist", "--json"},
        test::kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const QJsonArray patients = json(r).array();
    ASSERT_EQ(patients.size(), 1) << r.output;
    EXPECT_EQ(patients[0].toObject().value(QStringLiteral("family")).toString(),
        QStringLiteral("O'Neil; DROP TABLE patients"));
    EXPECT_EQ(
        patients[0].toObject().value(QStringLiteral("side")).toString(), QStringLiteral("right"));

    r = cli({"protocol", "list", "--db", url_, "--user", "therapist", "--json"},
        test::kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const QJsonArray protocols = json(r).array();
    ASSERT_EQ(protocols.size(), 10);
    for (const QJsonValue& p : protocols) {
        for (const char* key : {"name", "version", "exercise", "mode", "estimator"}) {
            EXPECT_TRUE(p.toObject().contains(QString::fromUtf8(key))) << key;
        }
    }

    // A session recorded through the library, as the GUI or `session run` records it.
    std::int64_t sessionId = 0;
    {
        ClinicDatabase db(settings_);
        const Actor therapist = db.users().authenticate("therapist", test::kTherapistPassword);
        SessionStart s;
        s.patientId = db.patients().get(therapist, "MRN-7").id;
        s.protocolVersionId = db.protocols().latest(therapist, "Tibial rotation").id;
        s.side = "right";
        s.robotDescription = "{}";
        s.softwareVersion = "test";
        s.estimator = "wls";
        s.estimatorParameters = "{}";
        s.gains = "{}";
        sessionId = db.sessions().create(therapist, s);
        test::TestSampleSource source;
        for (std::uint64_t k = 0; k < 500; ++k) {
            source.push(test::makeSample(k, 100.0));
        }
        SessionRecorder recorder(settings_, sessionId, source);
        recorder.start();
        recorder.stop();
        db.sessions().finish(
            therapist, sessionId, SessionStatus::Completed, R"({"leg_mass_kg": 4.1})");
    }
    const std::string id = std::to_string(sessionId);
    r = cli(
        {"session", "list", "--db", url_, "--user", "therapist", "--patient", "MRN-7", "--json"},
        test::kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const QJsonObject listed = json(r).array().at(0).toObject();
    EXPECT_EQ(listed.value(QStringLiteral("status")).toString(), QStringLiteral("completed"));
    EXPECT_EQ(listed.value(QStringLiteral("samples")).toInt(), 500);
    EXPECT_DOUBLE_EQ(listed.value(QStringLiteral("leg_mass_kg")).toVariant().toReal(), 4.1);
    r = cli({"session", "show", "--db", url_, "--user", "therapist", "--id", id, "--json"},
        test::kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(json(r).object().value(QStringLiteral("summary")).isObject()) << r.output;

    const std::string csv = dir_.file("session.csv");
    r = cli({"session", "export", "--db", url_, "--user", "therapist", "--id", id, "--format",
                "csv", "--output", csv, "--from", "1", "--to", "2"},
        test::kTherapistPassword);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(csv);
    int lines = 0;
    for (std::string line; std::getline(in, line);) {
        ++lines;
    }
    EXPECT_EQ(lines, 1 + 101);
    const std::string missing = dir_.file("none.json");
    r = cli({"session", "export", "--db", url_, "--user", "therapist", "--id", "999", "--format",
                "json", "--output", missing},
        test::kTherapistPassword);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_FALSE(std::filesystem::exists(missing));
    EXPECT_FALSE(std::filesystem::exists(missing + ".partial"));

    r = cli({"db", "check", "--db", url_, "--user", "admin"}, test::kAdminPassword);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const QJsonObject check = json(r).object();
    EXPECT_EQ(check.value(QStringLiteral("integrity")).toString(), QStringLiteral("ok"));
    EXPECT_TRUE(
        check.value(QStringLiteral("audit")).toObject().value(QStringLiteral("intact")).toBool());
    r = cli({"db", "check", "--db", url_, "--user", "therapist"}, test::kTherapistPassword);
    EXPECT_EQ(r.exitCode, 2) << "administrators only";
    r = cli({"db", "migrate", "--db", url_, "--user", "admin"}, test::kAdminPassword);
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST_P(CliTest, MissingPasswordAndBadUrlsAreBadInput)
{
    CliResult r = combined(test::runCli({"patient", "list", "--db", url_, "--user", "x"}));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.output.find("GENU_PASSWORD"), std::string::npos) << r.output;
    r = cli({"patient", "list", "--db", "postgresql://host:0/x", "--user", "x"}, "whatever-1234");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.output.find("--db"), std::string::npos) << r.output;
}

GENU_DATABASE_TEST_SUITE(CliTest);

} // namespace
} // namespace genu::database
