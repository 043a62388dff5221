// SPDX-License-Identifier: Apache-2.0
#include "draw.hpp"

#include <cmath>

namespace auv::sweep {

std::uint64_t mix64(std::uint64_t x) {
  // SplitMix64 (Steele, Lea, Flood 2014): its constants are the published ones.
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a 64-bit offset basis and prime
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001B3ULL;
  }
  return h;
}

std::uint64_t runSeed(std::uint64_t campaign_seed, const std::string& condition, std::uint64_t seed_index) {
  // Each input goes through the mixer before it is combined, so neighbouring seed indices and
  // conditions whose names differ in one letter give unrelated seeds.
  const std::uint64_t h = mix64(mix64(campaign_seed) ^ mix64(fnv1a64(condition)) ^ mix64(~seed_index));
  return 1 + (h >> 33);  // 31 bits: [1, 2^31]
}

double Draws::unit() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }

double Draws::uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

double Draws::normal(double mean, double std_dev) {
  const double u1 = 1.0 - unit();  // (0, 1]: log() stays finite
  const double u2 = unit();
  const double kTwoPi = 6.283185307179586;
  return mean + std_dev * std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace auv::sweep
