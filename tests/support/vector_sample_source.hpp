#pragma once

// A recorded session handed to the recorder as fast as it drains it: the SampleSource of tests and
// benchmarks that store a pre-made list of samples.

#include "core/telemetry/sample_source.hpp"

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

namespace genu::test {

class VectorSampleSource : public telemetry::SampleSource {
public:
    explicit VectorSampleSource(std::vector<telemetry::Sample> samples)
        : samples_(std::move(samples))
    {
    }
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

} // namespace genu::test
