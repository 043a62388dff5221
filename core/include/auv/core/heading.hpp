// SPDX-License-Identifier: Apache-2.0
// Heading unwrapping: a compass heading wrapped to (-pi, pi] becomes a continuous angle, so the
// yaw channel's observer and error see no 2 pi jump when the heading crosses +-pi while the
// reference psi_d = psi0 + r t is continuous (docs/design.md section 7).
//
// Assumes the true heading changes by less than pi between two samples (at 20 Hz: below
// 62 rad/s). A measurement outside (-pi, pi] is accepted and treated by the same rule.
#pragma once

#include "auv/core/scalar.hpp"

namespace auv {

template <class T>
class HeadingUnwrapper {
 public:
  /// The first call's reference heading is clamped to +-kNearLimitRad (159 turns).
  static constexpr double kNearLimitRad = 1000.0;
  /// Turn counts up to 2^kTurnBits - 1 = 255 cover |near - psi| <= kNearLimitRad + pi.
  static constexpr int kTurnBits = 8;

  void reset() { initialised_ = false; }

  /// Returns the continuous heading. On the first call after reset() it picks the branch
  /// psi_wrapped + 2 pi k closest to near_rad (pass the reference heading), so a vehicle that
  /// starts at -179 deg with a reference at +179 deg sees a 2 deg error, not 358. The first
  /// call costs the same for any inputs (no loop over turns): the wrapped heading plus the
  /// 2 pi k within (-pi, pi] of the clamped near_rad ([-pi, pi) when the heading lies above it).
  T update(T psi_wrapped_rad, T near_rad) {
    const T pi = sc<T>(3.14159265358979323846);
    const T two_pi = kTurns.multiple[0];
    if (!initialised_) {
      T out = psi_wrapped_rad;
      const T lim = sc<T>(kNearLimitRad);
      const T target = Math<T>::clamp(near_rad, -lim, lim);
      // The branch in constant time: 2 pi 2^j, j from kTurnBits - 1 down to 0, added while the
      // heading stays more than pi short of the target (a binary search for the turn count),
      // then at most one 2 pi step each way. Only one direction moves: the other's difference
      // stays below pi throughout. The multiples are exact doublings of two_pi, so in fixed
      // point the result is the one adding two_pi turn by turn gives, bit for bit.
      for (int j = kTurnBits - 1; j >= 0; --j) {
        const T m = kTurns.multiple[j];
        if (target - out > m + pi) out = out + m;
        if (out - target > m + pi) out = out - m;
      }
      if (target - out > pi) out = out + two_pi;
      if (out - target > pi) out = out - two_pi;
      unwrapped_ = out;
      last_ = psi_wrapped_rad;
      initialised_ = true;
      return unwrapped_;
    }
    T d = psi_wrapped_rad - last_;
    if (d > pi) d = d - two_pi;
    if (d < -pi) d = d + two_pi;
    unwrapped_ = unwrapped_ + d;
    last_ = psi_wrapped_rad;
    return unwrapped_;
  }

 private:
  /// 2 pi 2^j, j = 0 .. kTurnBits - 1, by doubling the rounded 2 pi (exact in every scalar).
  struct Turns {
    T multiple[kTurnBits];
  };
  static constexpr Turns makeTurns() {
    Turns t{};
    t.multiple[0] = sc<T>(6.28318530717958647692);
    for (int j = 1; j < kTurnBits; ++j) t.multiple[j] = t.multiple[j - 1] + t.multiple[j - 1];
    return t;
  }
  // At namespace-like scope, not in update(): a local constexpr array is copied to the stack.
  static constexpr Turns kTurns = makeTurns();

  T unwrapped_{0};
  T last_{0};
  bool initialised_{false};
};

}  // namespace auv
