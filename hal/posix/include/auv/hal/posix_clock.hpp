// SPDX-License-Identifier: Apache-2.0
// IMonotonicClock on POSIX: CLOCK_MONOTONIC, absolute sleeps with clock_nanosleep(TIMER_ABSTIME)
// (retried on EINTR, so a signal never shortens a period). The SocketCAN port's deadlines and
// timestamps use the same time base.
#pragma once

#include <cstdint>

#include "auv/hal/clock.hpp"

namespace auv::hal {

class PosixMonotonicClock final : public IMonotonicClock {
 public:
  PosixMonotonicClock() noexcept = default;
  ~PosixMonotonicClock() = default;

  [[nodiscard]] std::uint64_t nowUs() const noexcept override;
  void sleepUntilUs(std::uint64_t deadline_us) noexcept override;
};

/// CLOCK_MONOTONIC in microseconds (what PosixMonotonicClock::nowUs() returns).
[[nodiscard]] std::uint64_t posixMonotonicNowUs() noexcept;

}  // namespace auv::hal
