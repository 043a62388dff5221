// SPDX-License-Identifier: Apache-2.0
#include "auv/hal/posix_clock.hpp"

#include <cerrno>
#include <ctime>

namespace auv::hal {

std::uint64_t posixMonotonicNowUs() noexcept {
  timespec ts{};
  // Cannot fail for CLOCK_MONOTONIC with a valid pointer (POSIX requires the clock).
  (void)clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000U + static_cast<std::uint64_t>(ts.tv_nsec) / 1000U;
}

std::uint64_t PosixMonotonicClock::nowUs() const noexcept { return posixMonotonicNowUs(); }

void PosixMonotonicClock::sleepUntilUs(std::uint64_t deadline_us) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_us / 1000000U);
  ts.tv_nsec = static_cast<long>((deadline_us % 1000000U) * 1000U);
  // clock_nanosleep returns the error number instead of setting errno.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace auv::hal
