// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the fixed-point suites: deterministic raw-value generators and an error
// accumulator that reports the measured maximum (in LSB) next to the stated bound.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

namespace auv_test {

/// Deterministic int32 raw values: half uniform over the whole int32 range, half with a random
/// magnitude of 0..31 bits (so that products and quotients often stay in range), random sign.
class RawGen {
 public:
  explicit RawGen(uint32_t seed) : rng_(seed) {}
  int32_t next() {
    const uint32_t u = static_cast<uint32_t>(rng_());
    if ((rng_() & 1U) == 0U) return static_cast<int32_t>(u);
    const int bits = static_cast<int>(rng_() % 32U);
    const int64_t mag = static_cast<int64_t>(u >> (31 - bits)) & ((int64_t{1} << bits) - 1);
    return static_cast<int32_t>((rng_() & 1U) != 0U ? -mag : mag);
  }

 private:
  std::mt19937 rng_;
};

/// Maximum absolute error in LSB and where it occurred.
struct MaxErr {
  double lsb = 0.0;
  double at = 0.0;
  long count = 0;
  void add(double err_lsb, double x) {
    ++count;
    if (err_lsb > lsb) {
      lsb = err_lsb;
      at = x;
    }
  }
  void print(const char* what) const {
    std::printf("\n  [measured] %-58s max %.4f LSB at x=%.6f (%ld points)", what, lsb, at, count);
  }
};

}  // namespace auv_test
