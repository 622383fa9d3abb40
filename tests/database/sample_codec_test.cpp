// The sample chunk encodings: the current one round-trips bit-exactly; chunks stored in encodings 1
// and 2 by earlier versions still decode (without the effort, which they did not hold).
#include "database/database_error.hpp"
#include "database/sample_codec.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace genu::database {
namespace {

std::vector<telemetry::Sample> samples(std::size_t n)
{
    std::vector<telemetry::Sample> out(n);
    for (std::size_t k = 0; k < n; ++k) {
        telemetry::Sample& s = out[k];
        s.tick = 1000 + k;
        s.t = static_cast<double>(s.tick) / 1000.0;
        for (std::size_t i = 0; i < 4; ++i) {
            s.qRef[i] = 0.7 + 0.01 * std::sin(s.t + static_cast<double>(i));
            s.q[i] = s.qRef[i] + 1e-5 * static_cast<double>(k % 7);
            s.qDot[i] = -0.02 * std::cos(s.t);
            s.e[i] = s.q[i] - s.qRef[i];
            s.tau[i] = (k % 2 == 0 ? -1.0 : 1.0) * 120.0;
            s.pose[i] = std::numeric_limits<double>::denorm_min() * static_cast<double>(k);
        }
        s.thetaHat[0] = 14.1 + 1e-3 * static_cast<double>(k);
        s.sigma[0] = k == 3 ? std::numeric_limits<double>::infinity() : -0.0;
        s.estimatedCount = 1;
        s.stage = static_cast<std::int32_t>(k / 3) - 1;
        s.flags = k % 5 == 0 ? 0xffffffffu : 4u;
        s.effort = {12.5 * std::sin(s.t), -3.0, 0.25, -0.0};
        s.effortAlongPath =
            k == 4 ? -std::numeric_limits<double>::infinity() : 20.0 * std::cos(s.t);
        s.effortAlongPathSigma = 2.0;
    }
    return out;
}

// What a chunk written before the effort was recorded gives back: the samples without it.
std::vector<telemetry::Sample> withoutEffort(std::vector<telemetry::Sample> in)
{
    for (telemetry::Sample& s : in) {
        s.effort = {};
        s.effortAlongPath = s.effortAlongPathSigma = 0.0;
    }
    return in;
}

void expectSameBits(const telemetry::Sample& a, const telemetry::Sample& b)
{
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "tick " << a.tick;
}

TEST(SampleCodec, TheCurrentEncodingRoundTripsEveryBitIncludingSignsInfinitiesAndNegativeStages)
{
    const std::vector<telemetry::Sample> in = samples(257);
    const std::vector<telemetry::Sample> out =
        decodeSamples(encodeSamples(in), kSampleEncoding, in.size());
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t k = 0; k < in.size(); ++k) {
        expectSameBits(in[k], out[k]);
    }
    EXPECT_EQ(kSampleEncoding, kSampleEncodingWithEffort);
}

TEST(SampleCodec, ChunksOfTheEarlierXorDeltaEncodingStillDecodeWithoutTheEffort)
{
    const std::vector<telemetry::Sample> in = samples(120);
    const QByteArray older = encodeSamples(in, kSampleEncodingXorDelta);
    const std::vector<telemetry::Sample> out =
        decodeSamples(older, kSampleEncodingXorDelta, in.size());
    const std::vector<telemetry::Sample> expected = withoutEffort(in);
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t k = 0; k < in.size(); ++k) {
        expectSameBits(expected[k], out[k]);
    }
    // A chunk reads only in the encoding it was written in.
    EXPECT_THROW(decodeSamples(older, kSampleEncodingWithEffort, in.size()), DatabaseError);
    EXPECT_THROW((void)encodeSamples(in, kSampleEncodingPlain), std::invalid_argument);
}

// Encoding 1 as earlier versions wrote it: plain values, byte-shuffled per column, qCompress.
QByteArray plainEncoding(const std::vector<telemetry::Sample>& in)
{
    const std::size_t n = in.size();
    QByteArray raw;
    auto put = [&](auto member, std::size_t width) {
        const auto start = static_cast<std::size_t>(raw.size());
        raw.resize(static_cast<qsizetype>(start + n * width));
        for (std::size_t i = 0; i < n; ++i) {
            unsigned char bytes[8] = {};
            member(in[i], bytes);
            for (std::size_t b = 0; b < width; ++b) {
                raw[static_cast<qsizetype>(start + b * n + i)] = static_cast<char>(bytes[b]);
            }
        }
    };
    put([](const telemetry::Sample& s, unsigned char* b) { std::memcpy(b, &s.tick, 8); }, 8);
    for (std::size_t c = 0; c < kRealChannelsWithoutEffort; ++c) {
        put(
            [c](const telemetry::Sample& s, unsigned char* b) {
                double values[kRealChannels];
                realChannels(s, values);
                std::memcpy(b, &values[c], 8);
            },
            8);
    }
    put([](const telemetry::Sample& s, unsigned char* b) { std::memcpy(b, &s.estimatedCount, 4); },
        4);
    put([](const telemetry::Sample& s, unsigned char* b) { std::memcpy(b, &s.stage, 4); }, 4);
    put([](const telemetry::Sample& s, unsigned char* b) { std::memcpy(b, &s.flags, 4); }, 4);
    return qCompress(raw, 1);
}

TEST(SampleCodec, ChunksOfTheEarlierPlainEncodingStillDecode)
{
    const std::vector<telemetry::Sample> in = samples(100);
    const std::vector<telemetry::Sample> out =
        decodeSamples(plainEncoding(in), kSampleEncodingPlain, in.size());
    const std::vector<telemetry::Sample> expected = withoutEffort(in);
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t k = 0; k < in.size(); ++k) {
        expectSameBits(expected[k], out[k]);
    }
    EXPECT_THROW(decodeSamples(plainEncoding(in), 4, in.size()), DatabaseError);
}

TEST(SampleCodec, XorDeltaStoresASmoothSessionInLessSpaceThanThePlainEncoding)
{
    const std::vector<telemetry::Sample> in = samples(200);
    EXPECT_LT(encodeSamples(in, kSampleEncodingXorDelta).size(), plainEncoding(in).size());
}

} // namespace
} // namespace genu::database
