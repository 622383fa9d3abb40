// `genu-cli session export --format pdf` (cli.md "clinic data"): the GUI's report, rendered
// offscreen by the CLI, whole or not at all.
#include "database/clinic_database.hpp"
#include "database/session_recorder.hpp"
#include "tests/database/support/database_fixture.hpp"
#include "tests/database/support/test_sample_source.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/session_events.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace genu::database {
namespace {

class SessionPdfExportTest : public test::DatabaseTest {
protected:
    void SetUp() override
    {
        test::DatabaseTest::SetUp();
        url_ = settings_.driver == Driver::Sqlite ? settings_.path
                                                  : "postgresql://" + settings_.user + "@/" +
                settings_.database + "?host=" + settings_.host;
        auto db = initialise();
        const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
        SessionStart s;
        s.patientId = db->patients().add(therapist, examplePatient("MRN-PDF"));
        s.protocolVersionId = db->protocols().latest(therapist, "Tibial rotation").id;
        s.side = "right";
        s.robotDescription = "{}";
        s.softwareVersion = "test";
        s.estimator = "wls";
        s.estimatorParameters = "{}";
        s.gains = "{}";
        sessionId_ = db->sessions().create(therapist, s);
        test::TestSampleSource source;
        for (std::uint64_t k = 0; k < 1000; ++k) {
            source.push(test::makeSample(k, 100.0));
        }
        SessionRecorder recorder(settings_, sessionId_, source);
        recorder.start();
        recorder.stop();
        db->sessions().addEvent(therapist, sessionId_, test::highAlarm(2.0, "tracking error"));
        db->sessions().finish(
            therapist, sessionId_, SessionStatus::Completed, R"({"repetitions": 2})");
    }

    test::ProcessResult exportPdf(const std::string& id, const std::string& output)
    {
        test::ProcessOptions options;
        options.environment = {
            {"GENU_PASSWORD", test::kTherapistPassword}, {"QT_QPA_PLATFORM", "offscreen"}};
        return test::runCli({"session", "export", "--db", url_, "--user", "therapist", "--id", id,
                                "--format", "pdf", "--output", output},
            options);
    }

    std::string url_;
    std::int64_t sessionId_ = 0;
};

TEST_P(SessionPdfExportTest, WritesAPdfReportOfSeveralPages)
{
    const std::string pdf = dir_.file("session.pdf");
    const test::ProcessResult r = exportPdf(std::to_string(sessionId_), pdf);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    std::ifstream in(pdf, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u);
    int pages = 0;
    for (auto at = bytes.find("/Type /Page"); at != std::string::npos;
         at = bytes.find("/Type /Page", at + 1)) {
        pages += bytes.compare(at + 11, 1, "s") != 0 ? 1 : 0;
    }
    EXPECT_GE(pages, 2);
    EXPECT_NE(r.err.find("pages) written to"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(pdf + ".partial"));
}

TEST_P(SessionPdfExportTest, AnUnknownSessionExitsTwoWithoutAFile)
{
    const std::string pdf = dir_.file("none.pdf");
    test::ProcessResult r = exportPdf("999", pdf);
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_FALSE(std::filesystem::exists(pdf));
    r = exportPdf("zero", pdf);
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("--id"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(pdf));
    r = exportPdf(std::to_string(sessionId_), dir_.file("no-such-directory/report.pdf"));
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_.file("no-such-directory")));
}

GENU_DATABASE_TEST_SUITE(SessionPdfExportTest);

} // namespace
} // namespace genu::database
