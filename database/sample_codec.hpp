#pragma once

#include "core/telemetry/sample.hpp"

#include <QByteArray>

#include <span>
#include <string>
#include <vector>

namespace genu::database {

// How a chunk of consecutive samples is stored in sample_chunks.data. Encoding 1: the chunk's
// samples column by column (tick, t, q_ref1..4, ..., flags: the order of sampleColumnNames()),
// every 8-byte column byte-shuffled (all first bytes, then all second bytes, ...) so that slowly
// varying signals and unused channels compress well, then zlib (qCompress, level 1: fast).
inline constexpr int kSampleEncoding = 1;

QByteArray encodeSamples(std::span<const telemetry::Sample> samples);
// Throws DatabaseError(Corrupt) when DATA is not a chunk of COUNT samples in ENCODING.
std::vector<telemetry::Sample> decodeSamples(const QByteArray& data, int encoding, std::size_t count);

// The export columns: tick, t, q_ref1..4, q1..4, q_dot1..4, e1..4, tau1..4, x_m, z_m, theta, psi,
// theta_hat1..8, sigma1..8, estimated_count, stage, flags.
const std::vector<std::string>& sampleColumnNames();
// The floating-point channels of a sample in the order of sampleColumnNames() after tick
// (t ... sigma8): 1 + 6*4 + 2*8 = 41 values.
inline constexpr std::size_t kRealChannels = 1 + 6 * 4 + 2 * telemetry::kMaxEstimated;
void realChannels(const telemetry::Sample& sample, double* out) noexcept;

} // namespace genu::database
