// SPDX-License-Identifier: Apache-2.0
// POSIX clock port against the kernel's CLOCK_MONOTONIC (the oracle: clock_gettime directly).
#include <cstdint>
#include <ctime>

#include "auv/hal/posix_clock.hpp"

#include <CppUTest/TestHarness.h>

namespace {
std::uint64_t kernelNowUs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000U + static_cast<std::uint64_t>(ts.tv_nsec) / 1000U;
}
}  // namespace

TEST_GROUP(PosixMonotonicClock) {
  auv::hal::PosixMonotonicClock clock;
};

TEST(PosixMonotonicClock, ReadsClockMonotonicInMicroseconds) {
  const std::uint64_t k0 = kernelNowUs();
  const std::uint64_t c = clock.nowUs();
  const std::uint64_t k1 = kernelNowUs();
  CHECK(c >= k0);
  CHECK(c <= k1);
}

TEST(PosixMonotonicClock, NeverDecreases) {
  std::uint64_t last = clock.nowUs();
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t t = clock.nowUs();
    CHECK(t >= last);
    last = t;
  }
}

TEST(PosixMonotonicClock, SleepUntilReturnsNoEarlierThanTheDeadline) {
  const std::uint64_t deadline = clock.nowUs() + 3000;
  clock.sleepUntilUs(deadline);
  CHECK(kernelNowUs() >= deadline);
}

TEST(PosixMonotonicClock, SleepUntilAPastDeadlineReturnsAtOnce) {
  const std::uint64_t t0 = kernelNowUs();
  clock.sleepUntilUs(t0 - 1000000);
  CHECK(kernelNowUs() - t0 < 100000);
}
