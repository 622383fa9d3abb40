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
// Encoding 1: the values themselves. Encoding 2: each value XORed with the previous sample's value
// of its column before the shuffle: consecutive ticks of a smooth signal share sign, exponent and
// leading mantissa bits, so whole byte planes become zero, which zlib passes at a fraction of the
// cost of coding them (recorder throughput) and stores in less space. Encoding 3 (written now):
// encoding 2 with the patient's effort (effort_x..psi, effort_path, effort_path_sigma) after
// sigma8. All three decode; the effort of a chunk in 1 or 2 reads as zero (not recorded).
inline constexpr int kSampleEncodingPlain = 1;
inline constexpr int kSampleEncodingXorDelta = 2;
inline constexpr int kSampleEncodingWithEffort = 3;
inline constexpr int kSampleEncoding = kSampleEncodingWithEffort;
// ENCODING: 2 or 3 (2 only to check that older records still read).
QByteArray encodeSamples(
    std::span<const telemetry::Sample> samples, int encoding = kSampleEncoding);
// Throws DatabaseError(Corrupt) when DATA is not a chunk of COUNT samples in ENCODING.
std::vector<telemetry::Sample> decodeSamples(
    const QByteArray& data, int encoding, std::size_t count);

// The export columns: tick, t, q_ref1..4, q1..4, q_dot1..4, e1..4, tau1..4, x_m, z_m, theta, psi,
// theta_hat1..8, sigma1..8, effort_x, effort_z, effort_theta, effort_psi, effort_path,
// effort_path_sigma, estimated_count, stage, flags.
const std::vector<std::string>& sampleColumnNames();
// The floating-point channels of a sample in the order of sampleColumnNames() after tick
// (t ... effort_path_sigma): 1 + 6*4 + 2*8 + 6 = 47 values; chunks in encodings 1 and 2 hold the
// first 41.
inline constexpr std::size_t kRealChannels = 1 + 6 * 4 + 2 * telemetry::kMaxEstimated + 6;
inline constexpr std::size_t kRealChannelsWithoutEffort = kRealChannels - 6;
void realChannels(const telemetry::Sample& sample, double* out) noexcept;

} // namespace genu::database
