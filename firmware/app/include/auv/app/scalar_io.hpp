// SPDX-License-Identifier: Apache-2.0
// Conversions between the bus's integer fields and the controller's scalar, without double
// arithmetic on the target: each scalar gets its own exact-as-possible path.
#pragma once

#include <cstdint>
#include <type_traits>

#include "auv/core/fixed.hpp"
#include "auv/core/portable_math.hpp"
#include "auv/core/scalar.hpp"

namespace auv::app {

/// raw * 10^-4 (the bus's position and angle LSB) in scalar T.
template <class T>
struct ScalarIo {
  static T fromTenThousandths(std::int32_t raw) {
    return static_cast<T>(raw) * static_cast<T>(1e-4);
  }
  /// round(x) (ties away from zero) clamped to [lo, hi]; a non-finite x gives 0. lo <= hi, each
  /// exactly a T or rounded away from zero when converted to T, as the int32 range's ends are
  /// (every caller's bounds are: +-32767, +-(2^31 - 1), the int32 range).
  static std::int32_t roundClamp(T x, std::int32_t lo, std::int32_t hi) {
    if constexpr (std::is_same_v<T, float>) {
      // Rounding first and clamping the integer: rounding is monotonic and exact at lo and hi,
      // so this equals clamping first (the double path below). The half is x's sign on 0.5's
      // bits, the clamp integer compares: on the M4F a float compare is a VCMP, a VMRS and a
      // constant's load.
      if (!portable::detail::isFinite(x)) return 0;
      const std::uint32_t sign = portable::detail::bitsOf(x) & 0x80000000U;
      const float half = portable::detail::fromBits(sign | 0x3F000000U);
      const std::int32_t r = truncSaturated(x + half);
      return r < lo ? lo : (r > hi ? hi : r);
    } else {
      // The common case first, with two compares: a NaN fails both and takes the slow path.
      if (x > static_cast<T>(lo) && x < static_cast<T>(hi)) {
        const T h = x < T(0) ? static_cast<T>(-0.5) : static_cast<T>(0.5);
        return static_cast<std::int32_t>(x + h);
      }
      if (!Math<T>::isFinite(x)) return 0;
      return x <= static_cast<T>(lo) ? lo : hi;
    }
  }
  /// x rounded toward zero, saturated to the int32 range; x finite. One VCVT with an FPU
  /// (whose conversion saturates, and then sets the FPSCR's invalid-operation flag, which traps
  /// nothing), compares elsewhere (a C++ conversion out of range is undefined).
  static std::int32_t truncSaturated(float x) {
#if defined(__arm__) && defined(__GNUC__) && defined(__ARM_FP) && (__ARM_FP & 4)
    float r = 0.0F;
    __asm__("vcvt.s32.f32 %0, %1" : "=t"(r) : "t"(x));
    return static_cast<std::int32_t>(portable::detail::bitsOf(r));
#else
    if (x >= 2147483648.0F) return INT32_MAX;
    if (x <= -2147483648.0F) return INT32_MIN;
    return static_cast<std::int32_t>(x);
#endif
  }
  static T fromInt(std::int32_t v) { return static_cast<T>(v); }
  /// v x: fromInt(v) * x.
  static T timesInt(std::int32_t v, T x) { return static_cast<T>(v) * x; }
  /// round(x * scale) clamped to [lo, hi]; a non-finite x gives 0. scale > 0.
  static std::int32_t scaledRound(T x, std::int32_t scale, std::int32_t lo, std::int32_t hi) {
    return roundClamp(x * static_cast<T>(scale), lo, hi);
  }
};

/// Fixed point: integer paths only (the M3 image has no floating point at all).
template <int F>
struct ScalarIo<Fixed<F>> {
  using T = Fixed<F>;
  /// raw / 10^4 in Q.F, rounded to nearest, saturating.
  /// For 4 <= F <= 26 with 32-bit divisions only (one instruction on Cortex-M3, where a 64-bit
  /// division is a libgcc call): raw 2^F / 10^4 = raw 2^(F-4) / 625 and |raw| = 625 a + b give
  /// a 2^(F-4) + round(b 2^(F-4) / 625). The same result as the 64-bit quotient: no ties occur
  /// (|raw| 2^F is a multiple of 16, an odd multiple of 5000 is not).
  static T fromTenThousandths(std::int32_t raw) {
    if constexpr (F >= 4 && F <= 26) {
      const std::uint32_t mag = raw < 0 ? 0U - static_cast<std::uint32_t>(raw)
                                        : static_cast<std::uint32_t>(raw);
      const std::uint32_t a = mag / 625U;
      const std::uint32_t b = mag - a * 625U;
      const std::uint32_t frac = ((b << (F - 4)) + 312U) / 625U;  // < 2^(F-4)
      // q = a 2^(F-4) + frac fits 31 bits iff a < 2^(35-F); at a = 2^(35-F) a negative raw
      // gives exactly -2^31 = min() only if frac = 0, which saturating gives too. So one
      // compare replaces the 64-bit sum and its range check.
      if (a >= (std::uint32_t{1} << (35 - F))) return raw < 0 ? T::min() : T::max();
      const std::uint32_t q = (a << (F - 4)) + frac;
      return T::fromRaw(static_cast<std::int32_t>(raw < 0 ? 0U - q : q));
    } else {
      const std::int64_t num = std::int64_t{raw} * (std::int64_t{1} << F);
      const std::int64_t q = num >= 0 ? (num + 5000) / 10000 : -((-num + 5000) / 10000);
      return T::fromRaw(T::saturate(q));
    }
  }
  /// round(x) (ties away from zero) clamped to [lo, hi].
  static std::int32_t roundClamp(T x, std::int32_t lo, std::int32_t hi) {
    // On 32-bit words: the integer part (floor) plus the carry of the fraction and half an LSB
    // (one less for a negative x), so that no sum leaves the int32 range.
    const std::int32_t raw = x.raw();
    constexpr std::uint32_t kFracMask = (std::uint32_t{1} << F) - 1U;
    const std::uint32_t half = (std::uint32_t{1} << (F - 1)) - (static_cast<std::uint32_t>(raw) >> 31);
    const std::int32_t r =
        (raw >> F) + static_cast<std::int32_t>(((static_cast<std::uint32_t>(raw) & kFracMask) + half) >> F);
    return r < lo ? lo : (r > hi ? hi : r);
  }
  static T fromInt(std::int32_t v) { return T(v); }
  /// v x, exact, saturated: the same as fromInt(v) * x wherever fromInt(v) is exact
  /// (|v| < 2^(31-F)), whose product v 2^F x.raw() / 2^F needs no rounding. One 32-bit
  /// multiply with its overflow test instead of a widening product and its rounding.
  static T timesInt(std::int32_t v, T x) {
    std::int32_t r = 0;
    if (__builtin_mul_overflow(v, x.raw(), &r)) return (v < 0) != (x.raw() < 0) ? T::min() : T::max();
    return T::fromRaw(r);
  }
  /// round(x * scale) clamped to [lo, hi], in 64-bit integers: x * scale may not fit Q.F.
  static std::int32_t scaledRound(T x, std::int32_t scale, std::int32_t lo, std::int32_t hi) {
    const std::int64_t r = T::roundShift(std::int64_t{x.raw()} * scale, F);
    return r < lo ? lo : (r > hi ? hi : static_cast<std::int32_t>(r));
  }
};

}  // namespace auv::app
