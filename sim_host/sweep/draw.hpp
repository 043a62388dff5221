// SPDX-License-Identifier: Apache-2.0
// The random draws of a sweep campaign (docs/sweep.md "Seeds and draws"): a per-run seed mixed
// from (campaign seed, condition name, seed index), a 64-bit Mersenne Twister seeded with it,
// and our own uniform and normal transforms, so that a run's draws are fixed by the C++
// standard (std::mt19937_64's output is; std::uniform_real_distribution's is not) and the same
// seed index draws the same values for every controller and every sweep point.
// Host only (sim_host): may use the standard library freely.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace auv::sweep {

/// SplitMix64's finaliser: a bijection of 64-bit words that spreads every input bit.
std::uint64_t mix64(std::uint64_t x);

/// FNV-1a (64 bit) of the bytes of text.
std::uint64_t fnv1a64(const std::string& text);

/// Largest per-run seed: 2^31, so that the seed also fits a scenario key that takes a whole
/// number read as a double or a 32-bit integer (sensors.seed).
inline constexpr std::uint64_t kRunSeedMax = std::uint64_t{1} << 31;

/// The seed of run (condition, seed_index) of a campaign, in [1, kRunSeedMax]; any inputs.
std::uint64_t runSeed(std::uint64_t campaign_seed, const std::string& condition, std::uint64_t seed_index);

/// The draws of one run, in the order the campaign lists its spreads: uniform takes one word
/// of the generator, normal two (Box-Muller, the second output discarded), so a spread's draws
/// do not depend on the kinds of the spreads after it.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : gen_(seed) {}
  /// In [0, 1): the top 53 bits of one word.
  double unit();
  /// In [lo, hi) for lo < hi (lo + (hi - lo) unit()).
  double uniform(double lo, double hi);
  /// mean + std * N(0, 1); std >= 0.
  double normal(double mean, double std_dev);

 private:
  std::mt19937_64 gen_;
};

}  // namespace auv::sweep
