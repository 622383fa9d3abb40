#include "database/sample_codec.hpp"

#include "database/database_error.hpp"

#include <bit>
#include <cstring>

namespace genu::database {

static_assert(std::endian::native == std::endian::little, "sample chunks are stored little-endian");

namespace {

// Channel C of the real channels (order of sampleColumnNames() after tick), for const and mutable samples.
template <class SampleType>
auto channelPointer(SampleType& s, std::size_t c) noexcept -> decltype(&s.t)
{
    if (c == 0) {
        return &s.t;
    }
    --c;
    decltype(&s.qRef) quads[] = {&s.qRef, &s.q, &s.qDot, &s.e, &s.tau, &s.pose};
    if (c < 24) {
        return &(*quads[c / 4])[c % 4];
    }
    c -= 24;
    if (c < telemetry::kMaxEstimated) {
        return &s.thetaHat[c];
    }
    return &s.sigma[c - telemetry::kMaxEstimated];
}

// Appends N values of WIDTH bytes each, byte-shuffled.
void putShuffled(QByteArray& out, const unsigned char* values, std::size_t n, std::size_t width)
{
    const auto start = static_cast<std::size_t>(out.size());
    out.resize(static_cast<qsizetype>(start + n * width));
    auto* dst = reinterpret_cast<unsigned char*>(out.data()) + start;
    for (std::size_t b = 0; b < width; ++b) {
        for (std::size_t i = 0; i < n; ++i) {
            dst[b * n + i] = values[i * width + b];
        }
    }
}

void getShuffled(const unsigned char* src, unsigned char* values, std::size_t n, std::size_t width)
{
    for (std::size_t b = 0; b < width; ++b) {
        for (std::size_t i = 0; i < n; ++i) {
            values[i * width + b] = src[b * n + i];
        }
    }
}

constexpr std::size_t kBytesPerSample = 8 + kRealChannels * 8 + 3 * 4;

} // namespace

void realChannels(const telemetry::Sample& sample, double* out) noexcept
{
    for (std::size_t c = 0; c < kRealChannels; ++c) {
        out[c] = *channelPointer(sample, c);
    }
}

const std::vector<std::string>& sampleColumnNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n{"tick", "t"};
        for (const char* group : {"q_ref", "q", "q_dot", "e", "tau"}) {
            for (int i = 1; i <= 4; ++i) {
                n.push_back(std::string(group) + std::to_string(i));
            }
        }
        for (const char* p : {"x_m", "z_m", "theta", "psi"}) {
            n.emplace_back(p);
        }
        for (const char* group : {"theta_hat", "sigma"}) {
            for (int i = 1; i <= telemetry::kMaxEstimated; ++i) {
                n.push_back(std::string(group) + std::to_string(i));
            }
        }
        for (const char* tail : {"estimated_count", "stage", "flags"}) {
            n.emplace_back(tail);
        }
        return n;
    }();
    return names;
}

QByteArray encodeSamples(std::span<const telemetry::Sample> samples)
{
    const std::size_t n = samples.size();
    QByteArray raw;
    raw.reserve(static_cast<qsizetype>(n * kBytesPerSample));
    std::vector<unsigned char> column(n * 8);
    for (std::size_t i = 0; i < n; ++i) {
        std::memcpy(&column[i * 8], &samples[i].tick, 8);
    }
    putShuffled(raw, column.data(), n, 8);
    for (std::size_t c = 0; c < kRealChannels; ++c) {
        for (std::size_t i = 0; i < n; ++i) {
            std::memcpy(&column[i * 8], channelPointer(samples[i], c), 8);
        }
        putShuffled(raw, column.data(), n, 8);
    }
    for (int field = 0; field < 3; ++field) {
        for (std::size_t i = 0; i < n; ++i) {
            const telemetry::Sample& s = samples[i];
            const void* src = field == 0 ? static_cast<const void*>(&s.estimatedCount)
                            : field == 1 ? static_cast<const void*>(&s.stage)
                                         : static_cast<const void*>(&s.flags);
            std::memcpy(&column[i * 4], src, 4);
        }
        putShuffled(raw, column.data(), n, 4);
    }
    return qCompress(raw, 1);
}

std::vector<telemetry::Sample> decodeSamples(const QByteArray& data, int encoding, std::size_t count)
{
    if (encoding != kSampleEncoding) {
        throw DatabaseError(ErrorKind::Corrupt, "sample chunk in unknown encoding " + std::to_string(encoding));
    }
    const QByteArray raw = qUncompress(data);
    if (static_cast<std::size_t>(raw.size()) != count * kBytesPerSample) {
        throw DatabaseError(ErrorKind::Corrupt, "sample chunk of " + std::to_string(count) + " samples has " +
                                                    std::to_string(raw.size()) + " bytes after decompression");
    }
    std::vector<telemetry::Sample> out(count);
    std::vector<unsigned char> column(count * 8);
    const auto* src = reinterpret_cast<const unsigned char*>(raw.constData());
    getShuffled(src, column.data(), count, 8);
    src += count * 8;
    for (std::size_t i = 0; i < count; ++i) {
        std::memcpy(&out[i].tick, &column[i * 8], 8);
    }
    for (std::size_t c = 0; c < kRealChannels; ++c) {
        getShuffled(src, column.data(), count, 8);
        src += count * 8;
        for (std::size_t i = 0; i < count; ++i) {
            std::memcpy(channelPointer(out[i], c), &column[i * 8], 8);
        }
    }
    for (int field = 0; field < 3; ++field) {
        getShuffled(src, column.data(), count, 4);
        src += count * 4;
        for (std::size_t i = 0; i < count; ++i) {
            telemetry::Sample& s = out[i];
            void* dst = field == 0 ? static_cast<void*>(&s.estimatedCount)
                      : field == 1 ? static_cast<void*>(&s.stage)
                                   : static_cast<void*>(&s.flags);
            std::memcpy(dst, &column[i * 4], 4);
        }
    }
    return out;
}

} // namespace genu::database
