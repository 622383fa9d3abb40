#pragma once

#include "core/telemetry/sample.hpp"

#include <cstddef>
#include <span>

namespace genu::telemetry {

// The consumer end of a sample channel, as the recorder and the GUI see it: the worker's lock-free
// ring implements it in hardware/, a test producer in tests/. Keeps the layers apart (database/ and
// ui/ never include hardware/).
class SampleSource {
public:
    virtual ~SampleSource() = default;
    // Moves up to out.size() samples, oldest first, into out; returns how many.
    virtual std::size_t drain(std::span<Sample> out) noexcept = 0;
    // Samples the producer could not publish because the channel was full (never silently lost).
    virtual std::size_t dropped() const noexcept = 0;
};

} // namespace genu::telemetry
