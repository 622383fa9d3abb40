#pragma once

#include "core/telemetry/sample_source.hpp"

#include <cstdint>
#include <deque>
#include <mutex>

namespace genu::test {

// A test producer standing in for the worker's recording ring: a bounded queue behind a mutex
// (the real ring is lock-free; the recorder only sees the SampleSource interface).
class TestSampleSource : public telemetry::SampleSource {
public:
    explicit TestSampleSource(std::size_t capacity = 1u << 20) : capacity_(capacity) { }

    // False (and counted as dropped) when the queue is full.
    bool push(const telemetry::Sample& sample);
    std::size_t drain(std::span<telemetry::Sample> out) noexcept override;
    std::size_t dropped() const noexcept override;
    std::size_t size() const;

private:
    mutable std::mutex mutex_;
    std::deque<telemetry::Sample> queue_;
    std::size_t capacity_;
    std::size_t dropped_ = 0;
};

// Sample TICK of a session at RATEHZ with every channel filled by a distinct function of the tick,
// so that any mix-up of channels or ticks shows.
telemetry::Sample makeSample(std::uint64_t tick, double rateHz);

} // namespace genu::test
