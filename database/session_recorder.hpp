#pragma once

#include "core/telemetry/sample_source.hpp"
#include "database/connection_settings.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace genu::database {

class Connection;

// The recorder thread's name, as `top -H`, perf and gdb show it (at most 15 bytes on Linux).
inline constexpr char kRecorderThreadName[] = "genu-rec";

struct RecorderOptions {
    // How often the ring is drained; a killed process loses at most about one period of samples
    // (architecture.md: 100-500 ms; the bound promised to the clinic is one second).
    std::chrono::milliseconds period{200};
    std::size_t samplesPerChunk = 256;
    // A backlog (after an outage, or at stop) is written in transactions of at most this many.
    std::size_t maxSamplesPerTransaction = 20000;
    // While the database is unwritable the samples wait in memory, up to this many (10 min at
    // 1 kHz); beyond it the recorder stops draining, the ring fills and the worker holds the
    // exercise (its overflow alarm): nothing is lost silently.
    std::size_t maxBufferedSamples = 600000;
    // A session without samples still proves it is alive this often (other workstations judge a
    // 'running' session by it).
    std::chrono::seconds heartbeat{5};
};

struct RecorderStatistics {
    std::uint64_t written = 0; // samples committed to the database
    std::size_t buffered = 0;  // samples drained but not yet committed
    std::size_t dropped = 0;   // samples the producer could not publish (SampleSource::dropped)
    std::uint64_t batches = 0; // committed transactions
    std::uint64_t failedBatches = 0; // transactions that failed (retried next period)
};

// The session recorder thread (architecture.md): its own thread and its own connection, drains the
// recording ring every period and writes the batch in one transaction (chunks of consecutive
// samples, database/sample_codec.hpp), keeping the session's heartbeat and sample count current.
// When a write fails (disk full, server gone) it raises the alarm, keeps the samples in memory and
// retries every period, reconnecting as needed.
class SessionRecorder {
public:
    SessionRecorder(ConnectionSettings settings, std::int64_t sessionId,
        telemetry::SampleSource& source, RecorderOptions options = {});
    ~SessionRecorder();
    SessionRecorder(const SessionRecorder&) = delete;
    SessionRecorder& operator=(const SessionRecorder&) = delete;

    // Called on the recorder thread with a one-line message each time writing starts failing and
    // once more ("") when it works again. Set before start().
    void setAlarmHandler(std::function<void(const std::string&)> handler);
    // Starts the thread; throws DatabaseError when its connection cannot be opened.
    void start();
    // Drains what is left, makes a last attempt to write it, joins the thread. Idempotent.
    RecorderStatistics stop();

    // Thread: any (atomics only; the worker polls it and holds the exercise while it is raised).
    bool alarm() const noexcept { return alarm_.load(std::memory_order_acquire); }
    RecorderStatistics statistics() const noexcept;
    std::string lastError() const;
    // After stop(): the samples that could not be written (the caller may keep them elsewhere).
    std::vector<telemetry::Sample> unwritten() const;

private:
    void run(std::promise<void>& started);
    void cycle(bool final);
    void writePending();
    void writeHeartbeat();
    void raise(const std::string& message);

    ConnectionSettings settings_;
    std::int64_t sessionId_;
    telemetry::SampleSource& source_;
    RecorderOptions options_;
    std::function<void(const std::string&)> alarmHandler_;

    std::thread thread_;
    std::mutex wakeMutex_;
    std::condition_variable wake_;
    bool stopRequested_ = false;

    // Recorder thread only.
    std::unique_ptr<Connection> connection_;
    std::vector<telemetry::Sample> pending_;
    std::vector<telemetry::Sample> scratch_;
    std::chrono::steady_clock::time_point lastHeartbeat_{};

    std::atomic<bool> alarm_{false};
    std::atomic<std::uint64_t> written_{0};
    std::atomic<std::size_t> buffered_{0};
    std::atomic<std::uint64_t> batches_{0};
    std::atomic<std::uint64_t> failedBatches_{0};
    mutable std::mutex errorMutex_;
    std::string lastError_;
};

} // namespace genu::database
