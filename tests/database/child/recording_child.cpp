// The recording process of the crash test (tests/database/crash_test.cpp): logs in as a therapist,
// starts a session and records a 1 kHz producer paced by the clock until it is killed.
// Usage: genu_database_recording_child DB_PATH PATIENT_ID PROTOCOL_VERSION_ID   (password:
// GENU_PASSWORD)
#include "database/clinic_database.hpp"
#include "database/session_recorder.hpp"
#include "tests/database/support/test_sample_source.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

int main(int argc, char** argv)
{
    using namespace genu::database;
    if (argc != 4 || std::getenv("GENU_PASSWORD") == nullptr) {
        std::fprintf(
            stderr, "usage: %s DB PATIENT_ID PROTOCOL_VERSION_ID (GENU_PASSWORD set)\n", argv[0]);
        return 2;
    }
    try {
        const ConnectionSettings settings = ConnectionSettings::fromUrl(argv[1]);
        DatabaseOptions options;
        options.passwordCost = PasswordCost::Minimum;
        ClinicDatabase db(settings, options);
        const Actor therapist = db.users().authenticate("therapist", std::getenv("GENU_PASSWORD"));
        SessionStart start;
        start.patientId = std::atoll(argv[2]);
        start.protocolVersionId = std::atoll(argv[3]);
        start.side = "right";
        start.rateHz = 1000.0;
        start.robotDescription = "{}";
        start.softwareVersion = "crash-test";
        start.estimator = "rls";
        start.estimatorParameters = "{}";
        start.gains = "{}";
        const std::int64_t id = db.sessions().create(therapist, start);
        genu::test::TestSampleSource source;
        SessionRecorder recorder(settings, id, source);
        recorder.start();
        // Session time zero, on the wall clock the parent shares: the parent computes the loss from
        // it.
        const auto t0 = std::chrono::system_clock::now();
        const auto steady0 = std::chrono::steady_clock::now();
        std::printf("session %lld %lld\n", static_cast<long long>(id),
            static_cast<long long>(
                std::chrono::duration_cast<std::chrono::microseconds>(t0.time_since_epoch())
                    .count()));
        std::fflush(stdout);
        for (std::uint64_t k = 0;; ++k) {
            std::this_thread::sleep_until(steady0 + std::chrono::microseconds(1000 * k));
            source.push(genu::test::makeSample(k, 1000.0));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "recording child: %s\n", e.what());
        return 1;
    }
}
