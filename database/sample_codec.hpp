#pragma once

#include "core/telemetry/sample.hpp"

#include <QByteArray>

#include <span>
#include <string>
#include <vector>

namespace genu::database {

// How a chunk of consecutive samples is stored in sample_chunks.data. The chunk's samples column by
// column (tick, t, q_ref1..4, ..., flags: the order of sampleColumnNames()), every column
// byte-shuffled (all first bytes, then all second bytes, ...) so that slowly varying signals and
// unused channels compress well, then zlib (qCompress, level 1: fast).
// Encoding 1: the values themselves. Encoding 2 (written now): each value XORed with the previous
// sample's value of its column before the shuffle: consecutive ticks of a smooth signal share sign,
// exponent and leading mantissa bits, so whole byte planes become zero, which zlib passes at a
// fraction of the cost of coding them (recorder throughput) and stores in less space. Both decode.
inline constexpr int kSampleEncodingPlain = 1;
inline constexpr int kSampleEncodingXorDelta = 2;
inline constexpr int kSampleEncoding = kSampleEncodingXorDelta;
QByteArray encodeSamples(std::span<const telemetry::Sample> samples);
// Throws DatabaseError(Corrupt) when DATA is not a chunk of COUNT samples in ENCODING.
std::vector<telemetry::Sample> decodeSamples(
    const QByteArray& data, int encoding, std::size_t count);

// The export columns: tick, t, q_ref1..4, q1..4, q_dot1..4, e1..4, tau1..4, x_m, z_m, theta, psi,
// theta_hat1..8, sigma1..8, estimated_count, stage, flags.
const std::vector<std::string>& sampleColumnNames();
// The floating-point channels of a sample in the order of sampleColumnNames() after tick
// (t ... sigma8): 1 + 6*4 + 2*8 = 41 values.
inline constexpr std::size_t kRealChannels = 1 + 6 * 4 + 2 * telemetry::kMaxEstimated;
void realChannels(const telemetry::Sample& sample, double* out) noexcept;

} // namespace genu::database
