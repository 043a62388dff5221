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
  void reset() { initialised_ = false; }

  /// Returns the continuous heading. On the first call after reset() it picks the branch
  /// psi_wrapped + 2 pi k closest to near_rad (pass the reference heading), so a vehicle that
  /// starts at -179 deg with a reference at +179 deg sees a 2 deg error, not 358.
  T update(T psi_wrapped_rad, T near_rad) {
    const T pi = sc<T>(3.14159265358979323846);
    const T two_pi = sc<T>(6.28318530717958647692);
    if (!initialised_) {
      T out = psi_wrapped_rad;
      // Bounded loop: |near - out| is finite; clamp keeps it short for absurd inputs.
      const T lim = sc<T>(1000.0);
      const T target = Math<T>::clamp(near_rad, -lim, lim);
      while (target - out > pi) out = out + two_pi;
      while (out - target > pi) out = out - two_pi;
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
  T unwrapped_{0};
  T last_{0};
  bool initialised_{false};
};

}  // namespace auv
