// Conversions between the bus's integer fields and the controller's scalar, without double
// arithmetic on the target: each scalar gets its own exact-as-possible path.
#pragma once

#include <cstdint>

#include "auv/core/scalar.hpp"

namespace auv::app {

/// raw * 10^-4 (the bus's position and angle LSB) in scalar T.
template <class T>
struct ScalarIo {
  static T fromTenThousandths(std::int32_t raw) {
    return static_cast<T>(raw) * static_cast<T>(1e-4);
  }
  /// round(x) clamped to [lo, hi]; a non-finite x gives 0.
  static std::int32_t roundClamp(T x, std::int32_t lo, std::int32_t hi) {
    if (!Math<T>::isFinite(x)) return 0;
    if (x <= static_cast<T>(lo)) return lo;
    if (x >= static_cast<T>(hi)) return hi;
    const T h = x < T(0) ? static_cast<T>(-0.5) : static_cast<T>(0.5);
    return static_cast<std::int32_t>(x + h);
  }
  static T fromInt(std::int32_t v) { return static_cast<T>(v); }
};

}  // namespace auv::app
