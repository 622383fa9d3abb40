// A recording process killed with SIGKILL loses at most the last second, and the next open of the
// database marks its session interrupted with the data up to the crash intact.
#include "database/clinic_database.hpp"
#include "tests/database/support/database_fixture.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace genu::database {
namespace {

class CrashTest : public test::DatabaseTest { };

TEST_P(CrashTest, KilledRecorderLosesAtMostOneSecondAndIsMarkedInterrupted)
{
    std::int64_t patient = 0;
    std::int64_t protocol = 0;
    {
        auto db = initialise();
        const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
        patient = db->patients().add(therapist, examplePatient("MRN-CRASH"));
        protocol = db->protocols().latest(therapist, "Tibial rotation").id;
    }
    std::string url = settings_.path;
    if (GetParam() == Driver::Postgresql) {
        url = "postgresql://" + settings_.user + "@/" + settings_.database +
            "?host=" + settings_.host;
    }
    int out[2];
    ASSERT_EQ(::pipe(out), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::dup2(out[1], 1);
        ::close(out[0]);
        ::close(out[1]);
        ::setenv("GENU_PASSWORD", test::kTherapistPassword, 1);
        const std::string p = std::to_string(patient);
        const std::string v = std::to_string(protocol);
        ::execl(GENU_RECORDING_CHILD_PATH, GENU_RECORDING_CHILD_PATH, url.c_str(), p.c_str(),
            v.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(out[1]);
    FILE* childOut = ::fdopen(out[0], "r");
    long long sessionId = 0;
    long long startMicros = 0;
    const int fields = std::fscanf(childOut, "session %lld %lld", &sessionId, &startMicros);
    std::fclose(childOut);
    if (fields != 2) {
        ::kill(child, SIGKILL);
        ::waitpid(child, nullptr, 0);
        FAIL() << "the recording child did not start";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2700));
    const auto killedAt = std::chrono::system_clock::now();
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    const double recordedFor =
        static_cast<double>(
            std::chrono::duration_cast<std::chrono::microseconds>(killedAt.time_since_epoch())
                .count() -
            startMicros) *
        1e-6;

    ClinicDatabase db(settings_, options());
    ASSERT_EQ(db.interruptedOnOpen(), std::vector<std::int64_t>{sessionId});
    const Actor therapist = login(db, "therapist", test::kTherapistPassword);
    const SessionRecord r = db.sessions().get(therapist, sessionId);
    EXPECT_EQ(r.status, SessionStatus::Interrupted);
    const auto samples = db.sessions().samples(therapist, sessionId, {});
    ASSERT_FALSE(samples.empty());
    for (std::size_t k = 0; k < samples.size(); ++k) {
        ASSERT_EQ(samples[k].tick, k) << "no gap before the crash";
    }
    EXPECT_EQ(r.samples, static_cast<std::int64_t>(samples.size()));
    const double loss = recordedFor - samples.back().t;
    std::printf("[crash test] recorded for %.3f s, stored up to t = %.3f s: lost %.3f s (%zu "
                "samples stored)\n",
        recordedFor, samples.back().t, loss, samples.size());
    EXPECT_LE(loss, 1.0);
    EXPECT_GE(loss, 0.0);
}

GENU_DATABASE_TEST_SUITE(CrashTest);

} // namespace
} // namespace genu::database
