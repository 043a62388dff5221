// SPDX-License-Identifier: Apache-2.0
// Monotonic time for the ports and the firmware loop. One implementation per target (the POSIX
// port uses CLOCK_MONOTONIC; tests use a virtual clock that only moves when told).
#pragma once

#include <cstdint>

namespace auv::hal {

class IMonotonicClock {
 public:
  IMonotonicClock(const IMonotonicClock&) = delete;
  IMonotonicClock& operator=(const IMonotonicClock&) = delete;
  IMonotonicClock(IMonotonicClock&&) = delete;
  IMonotonicClock& operator=(IMonotonicClock&&) = delete;

  /// Microseconds since an arbitrary epoch fixed at start-up; never decreases. Cannot fail.
  [[nodiscard]] virtual std::uint64_t nowUs() const noexcept = 0;

  /// Returns once nowUs() >= deadline_us (at once if it already is). Absolute deadlines keep a
  /// periodic loop free of drift: deadline += period_us. Cannot fail; a signal does not end it
  /// early.
  virtual void sleepUntilUs(std::uint64_t deadline_us) noexcept = 0;

 protected:
  IMonotonicClock() = default;
  ~IMonotonicClock() = default;
};

}  // namespace auv::hal
