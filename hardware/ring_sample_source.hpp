#pragma once

// The consumer end of a worker's sample ring as the recorder and the GUI see it (SampleSource), so
// that database/ and ui/ never include hardware/.

#include "core/telemetry/sample_source.hpp"
#include "hardware/spsc_ring.hpp"

namespace genu::hardware {

class RingSampleSource final : public telemetry::SampleSource {
public:
    // The ring outlives this adapter; the adapter's owner is the ring's only consumer.
    explicit RingSampleSource(RingConsumer<telemetry::Sample> ring) noexcept : ring_(ring) { }

    std::size_t drain(std::span<telemetry::Sample> out) noexcept override
    {
        return ring_.popInto(out);
    }
    std::size_t dropped() const noexcept override
    {
        return static_cast<std::size_t>(ring_.dropped());
    }

private:
    RingConsumer<telemetry::Sample> ring_;
};

} // namespace genu::hardware
