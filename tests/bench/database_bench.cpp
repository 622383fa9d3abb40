// Clinic-data figures of issue 6 on SQLite: recorder throughput for a 1 kHz session with every
// channel (target >= 50x real time), database bytes per session-minute at 100 Hz and 1 kHz, and
// the time to open a patient's history of 1,000 sessions (target < 100 ms). Baseline in the same
// run: encoding the same samples without the database.
#include "database/clinic_database.hpp"
#include "database/sample_codec.hpp"
#include "database/session_recorder.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <unistd.h>

namespace {

using namespace genu;

telemetry::Sample benchSample(std::uint64_t tick, double rateHz)
{
    telemetry::Sample s;
    s.tick = tick;
    s.t = static_cast<double>(tick) / rateHz;
    for (std::size_t i = 0; i < 4; ++i) {
        const double k = static_cast<double>(i + 1);
        s.qRef[i] = 0.75 + 0.05 * std::sin(0.5 * s.t + k);
        s.q[i] = s.qRef[i] + 1e-4 * std::cos(3.0 * s.t + k);
        s.qDot[i] = 0.025 * std::cos(0.5 * s.t + k);
        s.e[i] = s.q[i] - s.qRef[i];
        s.tau[i] = 100.0 * k + 20.0 * std::sin(s.t * k);
        s.pose[i] = 0.1 * std::sin(0.3 * s.t * k);
    }
    s.estimatedCount = 1;
    s.thetaHat[0] = 3.5 + 1e-3 * s.t;
    s.sigma[0] = 0.01 / (1.0 + s.t);
    s.stage = static_cast<std::int32_t>(tick / 10000);
    return s;
}

// Hands out a pre-made session, as fast as the recorder drains it.
class PrefilledSource : public telemetry::SampleSource {
public:
    explicit PrefilledSource(std::vector<telemetry::Sample> samples) : samples_(std::move(samples)) {}
    std::size_t drain(std::span<telemetry::Sample> out) noexcept override
    {
        const std::size_t n = std::min(out.size(), samples_.size() - next_);
        std::copy_n(samples_.begin() + static_cast<std::ptrdiff_t>(next_), n, out.begin());
        next_ += n;
        return n;
    }
    std::size_t dropped() const noexcept override { return 0; }

private:
    std::vector<telemetry::Sample> samples_;
    std::size_t next_ = 0;
};

struct BenchDatabase {
    std::string dir;
    database::ConnectionSettings settings;
    std::unique_ptr<database::ClinicDatabase> db;
    database::Actor therapist;
    database::SessionStart start;

    BenchDatabase()
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "genu-bench-db-XXXXXX").string();
        dir = ::mkdtemp(pattern.data());
        settings = database::ConnectionSettings::fromUrl(dir + "/bench.db");
        database::DatabaseOptions o;
        o.passwordCost = database::PasswordCost::Minimum;
        db = database::ClinicDatabase::initialise(settings, "admin", "admin-password-1", o);
        const database::Actor admin = db->users().authenticate("admin", "admin-password-1");
        db->users().createUser(admin, "therapist", database::Role::Therapist, "therapist-password-1");
        therapist = db->users().authenticate("therapist", "therapist-password-1");
        database::PatientRecord p;
        p.mrn = "BENCH-1";
        p.givenName = "Bench";
        p.familyName = "Patient";
        p.birthDate = "1970-01-01";
        p.sex = "x";
        p.affectedSide = "left";
        start.patientId = db->patients().add(therapist, p);
        start.protocolVersionId = db->protocols().latest(therapist, "Tibial rotation").id;
        start.side = "left";
        start.robotDescription = "{}";
        start.softwareVersion = "bench";
        start.estimator = "wls";
        start.estimatorParameters = "{}";
        start.gains = "{}";
    }
    ~BenchDatabase()
    {
        db.reset();
        std::error_code ignored;
        std::filesystem::remove_all(dir, ignored);
    }
    std::uintmax_t bytes() const
    {
        std::error_code ignored;
        return std::filesystem::file_size(settings.path, ignored) + std::filesystem::file_size(settings.path + "-wal", ignored);
    }
    void checkpoint() { db->connection().execute(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"), "checkpoint"); }
};

// Baseline: the chunk encoding alone, for the same 200-sample batches.
void BM_SampleEncoding(benchmark::State& state)
{
    std::vector<telemetry::Sample> batch;
    for (std::uint64_t k = 0; k < 200; ++k) {
        batch.push_back(benchSample(k, 1000.0));
    }
    for (auto _ : state) {
        benchmark::DoNotOptimize(database::encodeSamples(batch));
    }
    state.counters["samples_per_second"] = benchmark::Counter(200.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SampleEncoding)->Unit(benchmark::kMicrosecond);

// One minute of a 1 kHz session (or 100 Hz) through the recorder (WAL, synchronous=FULL). Second
// argument 1: written as live, one transaction per 200 ms batch (bound by the commit's fsync);
// 0: a backlog, as after the recorder fell behind, in transactions of up to 20,000 samples (the
// rate at which it catches up, i.e. its throughput).
void BM_RecorderSqlite(benchmark::State& state)
{
    const double rateHz = static_cast<double>(state.range(0));
    const auto n = static_cast<std::uint64_t>(60.0 * rateHz);
    BenchDatabase b;
    b.start.rateHz = rateHz;
    std::vector<telemetry::Sample> minute;
    for (std::uint64_t k = 0; k < n; ++k) {
        minute.push_back(benchSample(k, rateHz));
    }
    double seconds = 0.0;
    double bytesPerMinute = 0.0;
    std::uint64_t sessions = 0;
    for (auto _ : state) {
        const std::int64_t id = b.db->sessions().create(b.therapist, b.start);
        b.checkpoint();
        const std::uintmax_t before = b.bytes();
        PrefilledSource source(minute);
        database::RecorderOptions o;
        o.period = std::chrono::milliseconds(1);
        if (state.range(1) == 1) {
            o.maxSamplesPerTransaction = static_cast<std::size_t>(rateHz * 0.2);
        }
        database::SessionRecorder recorder(b.settings, id, source, o);
        const auto t0 = std::chrono::steady_clock::now();
        recorder.start();
        const database::RecorderStatistics stats = recorder.stop();
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (stats.written != n) {
            state.SkipWithError("the recorder did not write every sample");
            break;
        }
        b.checkpoint();
        bytesPerMinute += static_cast<double>(b.bytes() - before);
        ++sessions;
    }
    const double samples = static_cast<double>(n * sessions);
    state.counters["samples_per_second"] = samples / seconds;
    state.counters["realtime_factor"] = (samples / rateHz) / seconds;
    state.counters["bytes_per_session_minute"] = bytesPerMinute / static_cast<double>(sessions);
}
BENCHMARK(BM_RecorderSqlite)->Args({100, 1})->Args({1000, 1})->Args({1000, 0})->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// A patient's history: the session list of one patient with 1,000 sessions.
void BM_PatientHistory1000Sessions(benchmark::State& state)
{
    BenchDatabase b;
    for (int i = 0; i < 1000; ++i) {
        const std::int64_t id = b.db->sessions().create(b.therapist, b.start);
        b.db->sessions().finish(b.therapist, id, database::SessionStatus::Completed,
                                R"({"leg_mass_kg": 4.2, "mae_mm": [0.1, 0.2, 0.3, 0.4], "duration_s": 600})");
    }
    for (auto _ : state) {
        const auto history = b.db->sessions().list(b.therapist, std::string("BENCH-1"));
        if (history.size() != 1000) {
            state.SkipWithError("history incomplete");
            break;
        }
        benchmark::DoNotOptimize(history.data());
    }
}
BENCHMARK(BM_PatientHistory1000Sessions)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
