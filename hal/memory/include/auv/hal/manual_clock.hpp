// SPDX-License-Identifier: Apache-2.0
// A virtual monotonic clock for tests and in-process simulation: time moves only through
// advanceUs(), setUs() or sleepUntilUs() (which jumps to the deadline instead of waiting).
#pragma once

#include <cstdint>

#include "auv/hal/clock.hpp"

namespace auv::hal {

class ManualClock final : public IMonotonicClock {
 public:
  explicit ManualClock(std::uint64_t start_us = 0) noexcept : now_us_(start_us) {}
  ~ManualClock() = default;

  [[nodiscard]] std::uint64_t nowUs() const noexcept override { return now_us_; }
  void sleepUntilUs(std::uint64_t deadline_us) noexcept override {
    if (deadline_us > now_us_) now_us_ = deadline_us;
  }
  void advanceUs(std::uint64_t dt_us) noexcept { now_us_ += dt_us; }
  /// Moves to t_us; a value in the past is ignored (the clock is monotonic).
  void setUs(std::uint64_t t_us) noexcept {
    if (t_us > now_us_) now_us_ = t_us;
  }

 private:
  std::uint64_t now_us_;
};

}  // namespace auv::hal
