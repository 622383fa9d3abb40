#include "database/session_recorder.hpp"

#include "database/connection.hpp"
#include "database/sample_codec.hpp"

#include <spdlog/spdlog.h>

#include <pthread.h>

#include <algorithm>
#include <future>

namespace genu::database {

namespace {

// A transaction of at least this many chunks is encoded on two threads.
constexpr std::size_t kParallelEncodingChunks = 8;

} // namespace

SessionRecorder::SessionRecorder(ConnectionSettings settings, std::int64_t sessionId,
    telemetry::SampleSource& source, RecorderOptions options)
    : settings_(std::move(settings)), sessionId_(sessionId), source_(source), options_(options)
{
    options_.samplesPerChunk = std::max<std::size_t>(options_.samplesPerChunk, 1);
    options_.maxSamplesPerTransaction = std::max<std::size_t>(options_.maxSamplesPerTransaction, 1);
    scratch_.resize(4096);
}

SessionRecorder::~SessionRecorder() { stop(); }

void SessionRecorder::setAlarmHandler(std::function<void(const std::string&)> handler)
{
    alarmHandler_ = std::move(handler);
}

void SessionRecorder::start()
{
    if (thread_.joinable()) {
        return;
    }
    stopRequested_ = false;
    std::promise<void> started;
    std::future<void> ready = started.get_future();
    thread_ = std::thread([this, &started] { run(started); });
    try {
        ready.get();
    } catch (...) {
        thread_.join();
        throw;
    }
}

RecorderStatistics SessionRecorder::stop()
{
    if (thread_.joinable()) {
        {
            const std::lock_guard lock(wakeMutex_);
            stopRequested_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    return statistics();
}

RecorderStatistics SessionRecorder::statistics() const noexcept
{
    RecorderStatistics s;
    s.written = written_.load();
    s.buffered = buffered_.load();
    s.dropped = source_.dropped();
    s.batches = batches_.load();
    s.failedBatches = failedBatches_.load();
    return s;
}

std::string SessionRecorder::lastError() const
{
    const std::lock_guard lock(errorMutex_);
    return lastError_;
}

std::vector<telemetry::Sample> SessionRecorder::unwritten() const
{
    if (thread_.joinable()) {
        return {};
    }
    return pending_;
}

void SessionRecorder::run(std::promise<void>& started)
{
    pthread_setname_np(pthread_self(), kRecorderThreadName);
    try {
        connection_ = std::make_unique<Connection>(settings_, OpenMode::Existing);
    } catch (...) {
        started.set_exception(std::current_exception());
        return;
    }
    started.set_value();
    lastHeartbeat_ = std::chrono::steady_clock::now();
    for (;;) {
        bool stopping = false;
        {
            std::unique_lock lock(wakeMutex_);
            wake_.wait_for(lock, options_.period, [this] { return stopRequested_; });
            stopping = stopRequested_;
        }
        cycle(stopping);
        if (stopping) {
            break;
        }
    }
    connection_.reset();
}

void SessionRecorder::cycle(bool final)
{
    // Drain everything available (at stop: up to the memory bound), oldest first.
    while (pending_.size() < options_.maxBufferedSamples) {
        const std::size_t room =
            std::min(scratch_.size(), options_.maxBufferedSamples - pending_.size());
        const std::size_t n = source_.drain(std::span<telemetry::Sample>(scratch_.data(), room));
        pending_.insert(
            pending_.end(), scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(n));
        if (n < room) {
            break;
        }
    }
    buffered_.store(pending_.size());
    const bool full = pending_.size() >= options_.maxBufferedSamples;
    try {
        if (!connection_) {
            connection_ = std::make_unique<Connection>(settings_, OpenMode::Existing);
        }
        if (!pending_.empty()) {
            writePending();
        } else if (final ||
            std::chrono::steady_clock::now() - lastHeartbeat_ >= options_.heartbeat) {
            writeHeartbeat();
        }
        if (alarm_.exchange(false)) {
            spdlog::info("session {}: recording works again ({} samples written)", sessionId_,
                written_.load());
            if (alarmHandler_) {
                alarmHandler_("");
            }
        }
    } catch (const std::exception& e) {
        failedBatches_.fetch_add(1);
        // A new connection next period: the old one may be dead (server restart) or stuck.
        connection_.reset();
        raise(std::string("session ") + std::to_string(sessionId_) + ": cannot write samples: " +
            e.what() + "; " + std::to_string(pending_.size()) + " samples kept in memory");
    }
    if (full && pending_.size() >= options_.maxBufferedSamples) {
        raise("session " + std::to_string(sessionId_) + ": the recorder's memory buffer is full (" +
            std::to_string(pending_.size()) + " samples); the recording ring is no longer drained");
    }
    buffered_.store(pending_.size());
}

void SessionRecorder::raise(const std::string& message)
{
    {
        const std::lock_guard lock(errorMutex_);
        lastError_ = message;
    }
    if (!alarm_.exchange(true, std::memory_order_acq_rel)) {
        spdlog::error("{}", message);
        if (alarmHandler_) {
            alarmHandler_(message);
        }
    }
}

void SessionRecorder::writePending()
{
    while (!pending_.empty()) {
        const std::size_t end = std::min(pending_.size(), options_.maxSamplesPerTransaction);
        // Encoding is most of the recorder's work: a backlog's chunks are encoded on two threads
        // before the transaction (catching up after an outage or at stop is what the throughput
        // figure measures); a live batch of a chunk or two stays on this thread.
        const std::size_t per = options_.samplesPerChunk;
        const std::size_t chunks = (end + per - 1) / per;
        std::vector<QByteArray> encoded(chunks);
        const auto encodeRange = [&](std::size_t from, std::size_t to) {
            for (std::size_t j = from; j < to; ++j) {
                const std::size_t first = j * per;
                encoded[j] = encodeSamples(std::span<const telemetry::Sample>(
                    pending_.data() + first, std::min(end, first + per) - first));
            }
        };
        if (chunks >= kParallelEncodingChunks) {
            auto second = std::async(std::launch::async, encodeRange, chunks / 2, chunks);
            encodeRange(0, chunks / 2);
            second.get();
        } else {
            encodeRange(0, chunks);
        }
        Transaction tx(*connection_, TransactionKind::Write);
        std::int64_t inserted = 0;
        for (std::size_t first = 0; first < end; first += per) {
            const std::size_t last = std::min(end, first + per);
            const std::span<const telemetry::Sample> chunk(pending_.data() + first, last - first);
            // A batch that committed although its acknowledgement was lost is not written twice.
            Query q(*connection_,
                QStringLiteral(
                    "INSERT INTO sample_chunks (session_id, first_tick, last_tick, sample_count, "
                    "t_start, t_end, encoding, data) VALUES (?, ?, ?, ?, ?, ?, ?, ?) "
                    "ON CONFLICT (session_id, first_tick) DO NOTHING"));
            q.bind(sessionId_)
                .bind(static_cast<std::int64_t>(chunk.front().tick))
                .bind(static_cast<std::int64_t>(chunk.back().tick))
                .bind(static_cast<std::int64_t>(chunk.size()))
                .bind(chunk.front().t)
                .bind(chunk.back().t)
                .bind(kSampleEncoding)
                .bind(encoded[first / per])
                .exec("writing samples");
            if (q.rowsAffected() == 1) {
                inserted += static_cast<std::int64_t>(chunk.size());
            }
        }
        Query s(*connection_,
            QStringLiteral("UPDATE sessions SET sample_count = sample_count + ?, last_t = ?, "
                           "heartbeat_at = ? WHERE id = ?"));
        s.bind(inserted)
            .bind(pending_[end - 1].t)
            .bind(utcNow())
            .bind(sessionId_)
            .exec("updating the session's progress");
        tx.commit();
        lastHeartbeat_ = std::chrono::steady_clock::now();
        written_.fetch_add(static_cast<std::uint64_t>(inserted));
        batches_.fetch_add(1);
        // Committed samples leave memory at once, so that a failure in a later transaction keeps
        // only what is really unwritten.
        pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(end));
        buffered_.store(pending_.size());
    }
}

void SessionRecorder::writeHeartbeat()
{
    Query s(*connection_, QStringLiteral("UPDATE sessions SET heartbeat_at = ? WHERE id = ?"));
    s.bind(utcNow()).bind(sessionId_).exec("updating the session's heartbeat");
    lastHeartbeat_ = std::chrono::steady_clock::now();
}

} // namespace genu::database
