#include "database/sample_codec.hpp"

#include "database/database_error.hpp"

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace genu::database {

static_assert(std::endian::native == std::endian::little, "sample chunks are stored little-endian");

namespace {

// Channel C of the real channels (order of sampleColumnNames() after tick), for const and mutable
// samples.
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
    c -= telemetry::kMaxEstimated;
    if (c < telemetry::kMaxEstimated) {
        return &s.sigma[c];
    }
    c -= telemetry::kMaxEstimated;
    if (c < 4) {
        return &s.effort[c];
    }
    return c == 4 ? &s.effortAlongPath : &s.effortAlongPathSigma;
}

// Writes N values of WIDTH bytes each (little-endian in the low bytes of VALUES) to DST,
// byte-shuffled; with delta, each XORed with its predecessor first.
void putShuffled(unsigned char* dst, const std::uint64_t* values, std::size_t n, std::size_t width,
    bool delta) noexcept
{
    std::uint64_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t v = delta ? values[i] ^ previous : values[i];
        previous = values[i];
        for (std::size_t b = 0; b < width; ++b) {
            dst[b * n + i] = static_cast<unsigned char>(v >> (8 * b));
        }
    }
}

void getShuffled(const unsigned char* src, std::uint64_t* values, std::size_t n, std::size_t width,
    bool delta) noexcept
{
    std::uint64_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t v = 0;
        for (std::size_t b = 0; b < width; ++b) {
            v |= static_cast<std::uint64_t>(src[b * n + i]) << (8 * b);
        }
        values[i] = delta ? v ^ previous : v;
        previous = values[i];
    }
}

std::uint64_t bits(double v) noexcept { return std::bit_cast<std::uint64_t>(v); }

std::uint64_t bits(std::int32_t v) noexcept { return static_cast<std::uint32_t>(v); }

std::uint64_t bits(std::uint32_t v) noexcept { return v; }

std::size_t realChannelsOf(int encoding) noexcept
{
    return encoding == kSampleEncodingWithEffort ? kRealChannels : kRealChannelsWithoutEffort;
}

std::size_t bytesPerSample(int encoding) noexcept
{
    return 8 + realChannelsOf(encoding) * 8 + 3 * 4;
}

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
        for (const char* e : {"effort_x", "effort_z", "effort_theta", "effort_psi", "effort_path",
                 "effort_path_sigma"}) {
            n.emplace_back(e);
        }
        for (const char* tail : {"estimated_count", "stage", "flags"}) {
            n.emplace_back(tail);
        }
        return n;
    }();
    return names;
}

QByteArray encodeSamples(std::span<const telemetry::Sample> samples, int encoding)
{
    if (encoding != kSampleEncodingXorDelta && encoding != kSampleEncodingWithEffort) {
        throw std::invalid_argument(
            "samples are written in encoding 2 or 3, not " + std::to_string(encoding));
    }
    const std::size_t n = samples.size();
    const std::size_t channels = realChannelsOf(encoding);
    QByteArray raw(static_cast<qsizetype>(n * bytesPerSample(encoding)), Qt::Uninitialized);
    auto* dst = reinterpret_cast<unsigned char*>(raw.data());
    std::vector<std::uint64_t> column(n);
    for (std::size_t i = 0; i < n; ++i) {
        column[i] = samples[i].tick;
    }
    putShuffled(dst, column.data(), n, 8, true);
    dst += n * 8;
    for (std::size_t c = 0; c < channels; ++c) {
        for (std::size_t i = 0; i < n; ++i) {
            column[i] = bits(*channelPointer(samples[i], c));
        }
        putShuffled(dst, column.data(), n, 8, true);
        dst += n * 8;
    }
    for (int field = 0; field < 3; ++field) {
        for (std::size_t i = 0; i < n; ++i) {
            const telemetry::Sample& s = samples[i];
            column[i] = field == 0 ? bits(s.estimatedCount)
                : field == 1       ? bits(s.stage)
                                   : bits(s.flags);
        }
        putShuffled(dst, column.data(), n, 4, true);
        dst += n * 4;
    }
    return qCompress(raw, 1);
}

std::vector<telemetry::Sample> decodeSamples(
    const QByteArray& data, int encoding, std::size_t count)
{
    if (encoding != kSampleEncodingPlain && encoding != kSampleEncodingXorDelta &&
        encoding != kSampleEncodingWithEffort) {
        throw DatabaseError(
            ErrorKind::Corrupt, "sample chunk in unknown encoding " + std::to_string(encoding));
    }
    const bool delta = encoding != kSampleEncodingPlain;
    const std::size_t channels = realChannelsOf(encoding);
    const QByteArray raw = qUncompress(data);
    if (static_cast<std::size_t>(raw.size()) != count * bytesPerSample(encoding)) {
        throw DatabaseError(ErrorKind::Corrupt,
            "sample chunk of " + std::to_string(count) + " samples has " +
                std::to_string(raw.size()) + " bytes after decompression");
    }
    std::vector<telemetry::Sample> out(count);
    std::vector<std::uint64_t> column(count);
    const auto* src = reinterpret_cast<const unsigned char*>(raw.constData());
    getShuffled(src, column.data(), count, 8, delta);
    src += count * 8;
    for (std::size_t i = 0; i < count; ++i) {
        out[i].tick = column[i];
    }
    for (std::size_t c = 0; c < channels; ++c) {
        getShuffled(src, column.data(), count, 8, delta);
        src += count * 8;
        for (std::size_t i = 0; i < count; ++i) {
            *channelPointer(out[i], c) = std::bit_cast<double>(column[i]);
        }
    }
    for (int field = 0; field < 3; ++field) {
        getShuffled(src, column.data(), count, 4, delta);
        src += count * 4;
        for (std::size_t i = 0; i < count; ++i) {
            telemetry::Sample& s = out[i];
            const auto low = static_cast<std::uint32_t>(column[i]);
            if (field == 0) {
                s.estimatedCount = static_cast<std::int32_t>(low);
            } else if (field == 1) {
                s.stage = static_cast<std::int32_t>(low);
            } else {
                s.flags = low;
            }
        }
    }
    return out;
}

} // namespace genu::database
