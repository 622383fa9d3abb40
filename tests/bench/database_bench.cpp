// Clinic-data figures of issue 6: recorder throughput for a 1 kHz session with every channel
// (target >= 50x real time on SQLite), database bytes per session-minute at 100 Hz and 1 kHz, on
// SQLite and on PostgreSQL (a server the bench starts in a temporary directory, as the database
// tests do, with fsync on: its figures include the commit's flush; skipped with the reason when
// no PostgreSQL is installed), and the time to open a patient's history of 1,000 sessions (target
// < 100 ms). Baseline in the same run: encoding the same samples without the database.
#include "database/clinic_database.hpp"
#include "database/connection.hpp"
#include "database/sample_codec.hpp"
#include "database/session_recorder.hpp"
#include "tests/support/vector_sample_source.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <pwd.h>
#include <span>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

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

struct BenchDatabase {
    std::string dir;
    database::ConnectionSettings settings;
    std::unique_ptr<database::ClinicDatabase> db;
    database::Actor therapist;
    database::SessionStart start;

    // A new SQLite file in a temporary directory, or the given (empty) server database.
    explicit BenchDatabase(std::optional<database::ConnectionSettings> server = std::nullopt)
    {
        if (server) {
            settings = *server;
        } else {
            std::string pattern =
                (std::filesystem::temp_directory_path() / "genu-bench-db-XXXXXX").string();
            dir = ::mkdtemp(pattern.data());
            settings = database::ConnectionSettings::fromUrl(dir + "/bench.db");
        }
        database::DatabaseOptions o;
        o.passwordCost = database::PasswordCost::Minimum;
        db = database::ClinicDatabase::initialise(settings, "admin", "admin-password-1", o);
        const database::Actor admin = db->users().authenticate("admin", "admin-password-1");
        db->users().createUser(
            admin, "therapist", database::Role::Therapist, "therapist-password-1");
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
        if (!dir.empty()) {
            std::error_code ignored;
            std::filesystem::remove_all(dir, ignored);
        }
    }
    bool sqlite() const noexcept { return settings.driver == database::Driver::Sqlite; }
    // SQLite: the file and its WAL; PostgreSQL: the samples' table with its TOAST data and indexes.
    std::uintmax_t bytes() const
    {
        if (!sqlite()) {
            database::Query q(
                db->connection(), QStringLiteral("SELECT pg_total_relation_size('sample_chunks')"));
            q.exec("measuring the samples table");
            return q.next() ? static_cast<std::uintmax_t>(q.integer(0)) : 0;
        }
        std::error_code ignored;
        return std::filesystem::file_size(settings.path, ignored) +
            std::filesystem::file_size(settings.path + "-wal", ignored);
    }
    void checkpoint()
    {
        if (sqlite()) {
            db->connection().execute(
                QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"), "checkpoint");
        }
    }
};

// A PostgreSQL server of the bench's own: initdb + pg_ctl of the newest PostgreSQL installed, in a
// temporary directory, on a unix socket only, as the `postgres` user when run as root (PostgreSQL
// refuses root). fsync stays on, as on a clinic's server.
class BenchPostgres {
public:
    static BenchPostgres& instance()
    {
        static BenchPostgres server;
        return server;
    }
    // Why there is no server, empty when it runs.
    const std::string& unavailable() const noexcept { return unavailable_; }

    database::ConnectionSettings createDatabase()
    {
        database::ConnectionSettings admin;
        admin.driver = database::Driver::Postgresql;
        admin.host = dir_;
        admin.user = "genu";
        admin.database = "postgres";
        const std::string name = "genu_bench_" + std::to_string(++databases_);
        {
            database::Connection c(admin, database::OpenMode::Existing);
            c.execute(
                QString::fromStdString("CREATE DATABASE " + name), "creating a bench database");
        }
        admin.database = name;
        return admin;
    }

    ~BenchPostgres()
    {
        if (running_) {
            run(bin_ + "/pg_ctl -D " + dir_ + "/data -w -m fast stop");
        }
        if (!dir_.empty()) {
            std::error_code ignored;
            std::filesystem::remove_all(dir_, ignored);
        }
    }

private:
    BenchPostgres()
    {
        std::vector<std::string> candidates;
        std::error_code ignored;
        for (const auto& entry :
            std::filesystem::directory_iterator("/usr/lib/postgresql", ignored)) {
            if (std::filesystem::exists(entry.path() / "bin" / "initdb")) {
                candidates.push_back((entry.path() / "bin").string());
            }
        }
        if (candidates.empty()) {
            unavailable_ = "no PostgreSQL server installed (/usr/lib/postgresql/*/bin/initdb)";
            return;
        }
        std::sort(
            candidates.begin(), candidates.end(), [](const std::string& a, const std::string& b) {
                return a.size() != b.size() ? a.size() < b.size() : a < b;
            });
        bin_ = candidates.back();
        std::string pattern = "/tmp/genu-bench-pg-XXXXXX";
        if (::mkdtemp(pattern.data()) == nullptr) {
            unavailable_ = "cannot create a temporary directory";
            return;
        }
        dir_ = pattern;
        if (::geteuid() == 0) {
            const passwd* pg = ::getpwnam("postgres");
            if (pg == nullptr || ::chown(dir_.c_str(), pg->pw_uid, pg->pw_gid) != 0) {
                unavailable_ = "running as root without a `postgres` user to run the server as";
                return;
            }
        }
        if (!run(bin_ + "/initdb -D " + dir_ + "/data -U genu -A trust -E UTF8 --no-locale")) {
            unavailable_ = "initdb failed (" + dir_ + "/setup.log)";
            return;
        }
        if (!run(bin_ + "/pg_ctl -D " + dir_ + "/data -l " + dir_ +
                "/server.log -w -t 60 -o \"-k " + dir_ + " -c listen_addresses=''\" start")) {
            unavailable_ = "pg_ctl start failed (" + dir_ + "/server.log)";
            return;
        }
        running_ = true;
    }

    bool run(const std::string& command) const
    {
        const std::string as = ::geteuid() == 0 ? "/usr/sbin/runuser -u postgres -- " : "";
        return std::system((as + command + " >>" + dir_ + "/setup.log 2>&1").c_str()) == 0;
    }

    std::string bin_;
    std::string dir_;
    std::string unavailable_;
    bool running_ = false;
    int databases_ = 0;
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
    state.counters["samples_per_second"] = benchmark::Counter(
        200.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SampleEncoding)->Unit(benchmark::kMicrosecond);

// One minute of a 1 kHz session (or 100 Hz) through the recorder. Second argument 1: written as
// live, one transaction per 200 ms batch (bound by the commit's flush); 0: a backlog, as after the
// recorder fell behind, in transactions of up to 20,000 samples (the rate at which it catches up,
// i.e. its throughput).
void recorderMinute(benchmark::State& state, BenchDatabase& b)
{
    const double rateHz = static_cast<double>(state.range(0));
    const auto n = static_cast<std::uint64_t>(60.0 * rateHz);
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
        test::VectorSampleSource source(minute);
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
            return;
        }
        b.checkpoint();
        bytesPerMinute += static_cast<double>(b.bytes() - before);
        ++sessions;
    }
    const double samples = static_cast<double>(n * sessions);
    state.counters["samples_per_second"] = samples / seconds;
    state.counters["realtime_factor"] = (samples / rateHz) / seconds;
    state.counters["bytes_per_session_minute"] = bytesPerMinute / static_cast<double>(sessions);
    // The bytes' baseline: the same minute encoded without the database, in chunks of the size the
    // recorder writes (its chunk size, or a live batch when smaller; transaction ends ignored).
    const database::RecorderOptions defaults;
    const std::size_t perChunk = std::min(defaults.samplesPerChunk,
        state.range(1) == 1 ? static_cast<std::size_t>(rateHz * 0.2)
                            : defaults.maxSamplesPerTransaction);
    double encodedBytes = 0.0;
    for (std::size_t first = 0; first < minute.size(); first += perChunk) {
        encodedBytes += static_cast<double>(database::encodeSamples(
            std::span(minute).subspan(first, std::min(perChunk, minute.size() - first)))
                                                .size());
    }
    state.counters["encoded_bytes_per_session_minute"] = encodedBytes;
}

// SQLite: WAL, synchronous=FULL.
void BM_RecorderSqlite(benchmark::State& state)
{
    BenchDatabase b;
    recorderMinute(state, b);
}
BENCHMARK(BM_RecorderSqlite)
    ->Args({100, 1})
    ->Args({1000, 1})
    ->Args({1000, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

void BM_RecorderPostgresql(benchmark::State& state)
{
    BenchPostgres& server = BenchPostgres::instance();
    if (!server.unavailable().empty()) {
        state.SkipWithError(("PostgreSQL: " + server.unavailable()).c_str());
        for (auto _ : state) { }
        return;
    }
    BenchDatabase b(server.createDatabase());
    recorderMinute(state, b);
}
BENCHMARK(BM_RecorderPostgresql)
    ->Args({100, 1})
    ->Args({1000, 1})
    ->Args({1000, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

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
