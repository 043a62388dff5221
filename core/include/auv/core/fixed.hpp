// SPDX-License-Identifier: Apache-2.0
// Fixed<FracBits>: a signed binary fixed-point scalar on int32 with int64 intermediates.
//
// Format: a value v is stored as the int32 raw = v * 2^FracBits ("Q(31-F).F" plus sign bit).
//   Fixed<16> = Q16_16: range [-32768, 32768 - 2^-16], resolution (LSB) 2^-16 = 1.53e-5.
//   Fixed<28> = Q3_28:  range [-8, 8 - 2^-28],         resolution 2^-28 = 3.7e-9 (coefficients).
// FracBits is a compile-time constant in [1, 30]; the format of every signal is a static choice.
//
// Scaling and Overflow Behavior (every operator, unless its name says otherwise):
//   - Results are saturated: a result above the range becomes max(), below it becomes min().
//     Nothing wraps, nothing is undefined behaviour, no operation fails or traps.
//   - Rounding is to nearest, ties away from zero (the same rule as std::round and as libfixmath
//     with rounding enabled), so that (-a) * b == -(a * b) exactly when nothing saturates.
//   - Intermediates are int64; a product or a quotient is rounded once.
//   - A saturated value is still an ordinary finite value: there is no infinity and no NaN.
//     isSaturated() tells whether a value sits on a range end (a hint, not a sticky flag).
//   - The *Wrapping variants are two's-complement modular and are named so at every call site.
//
// Conversions are explicit: fromDouble() (constexpr, for compile-time constants; a run-time call
// on the target would pull in soft-float, so use it only in constant expressions there), a
// constructor from any integer type (saturating), fromRaw()/raw() and toDouble() (host-side
// inspection only). There is deliberately no constructor from double or float.
//
// No heap, no exceptions, no RTTI, no floating point in any operator.
#pragma once

#include <cstdint>
#include <type_traits>

namespace auv {

// The right shift of a negative int64 must be arithmetic (implementation-defined before C++20;
// true on GCC/Clang for every target we build).
static_assert((-int64_t{3} >> 1) == -2 && (-int32_t{3} >> 1) == -2, "arithmetic right shift of signed integers required");

namespace fixed_detail {

/// floor(n / d) for d != 0 when the quotient fits 32 bits, else any value >= 2^32 (every
/// caller saturates it or rules it out). Hacker's Delight divlu: the normalised divisor's two
/// 16-bit digits, two 32-by-16-bit quotient digits, each corrected at most twice; 32-bit
/// divisions only (a 64-bit division is a libgcc call of about 280 instructions on Cortex-M3).
constexpr uint64_t divideBy32(uint64_t n, uint32_t d) noexcept {
  const uint32_t u1 = static_cast<uint32_t>(n >> 32);
  const uint32_t u0 = static_cast<uint32_t>(n);
  if (u1 >= d) return uint64_t{1} << 32;
  if (u1 == 0U) return u0 / d;
  const int sh = __builtin_clz(d);  // u1 != 0 and u1 < d: d >= 2, sh <= 30
  const uint32_t v = d << sh;
  const uint32_t vn1 = v >> 16;
  const uint32_t vn0 = v & 0xFFFFU;
  const uint32_t un32 = sh == 0 ? u1 : (u1 << sh) | (u0 >> (32 - sh));
  const uint32_t un10 = u0 << sh;
  const uint32_t un1 = un10 >> 16;
  const uint32_t un0 = un10 & 0xFFFFU;
  uint32_t q1 = un32 / vn1;
  uint32_t rhat = un32 - q1 * vn1;
  while (q1 > 0xFFFFU || q1 * vn0 > ((rhat << 16) | un1)) {
    --q1;
    rhat += vn1;
    if (rhat > 0xFFFFU) break;
  }
  const uint32_t un21 = ((un32 << 16) | un1) - q1 * v;  // modulo 2^32, as in divlu
  uint32_t q0 = un21 / vn1;
  rhat = un21 - q0 * vn1;
  while (q0 > 0xFFFFU || q0 * vn0 > ((rhat << 16) | un0)) {
    --q0;
    rhat += vn1;
    if (rhat > 0xFFFFU) break;
  }
  return (uint64_t{q1} << 16) | q0;
}

/// floor(u / v) for v >= 2^32, exactly (the quotient is below 2^32). Hacker's Delight divdu:
/// the divisor's top 32 bits give an estimate from one divideBy32() of the halved dividend
/// that is exact or one too small after its decrement; one product and compare correct it.
constexpr uint64_t divideWide(uint64_t u, uint64_t v) noexcept {
  const int n = __builtin_clzll(v);  // v >= 2^32: n <= 31
  const uint32_t v1 = static_cast<uint32_t>((v << n) >> 32);  // top bit set
  uint64_t q = (divideBy32(u >> 1, v1) << n) >> 31;  // (u >> 1) >> 32 < 2^31 <= v1: fits
  if (q != 0U) --q;
  if (u - q * v >= v) ++q;
  return q;
}

#if defined(__arm__) && defined(__GNUC__)
/// The SMULL of a and b: GCC for 32-bit Arm emits a 64-by-64-bit product (MUL, MLA, UMULL, ADD)
/// for int64_t{a} * b wherever inlining has left an operand in a register pair, so the widening
/// product is spelt out. Not constexpr (an asm statement), hence behind mulWide().
inline int64_t mulWideArm(int32_t a, int32_t b) noexcept {
  uint32_t lo = 0;
  int32_t hi = 0;
  __asm__("smull %0, %1, %2, %3" : "=&r"(lo), "=&r"(hi) : "r"(a), "r"(b));
  return static_cast<int64_t>((static_cast<uint64_t>(static_cast<uint32_t>(hi)) << 32) | lo);
}

/// The UMULL of a and b. For a constant factor GCC otherwise turns uint64_t{a} * b into a
/// chain of 64-bit shifts and adds (some 20 instructions on the M3 for 1/8! in Q1.31).
inline uint64_t mulWideUnsignedArm(uint32_t a, uint32_t b) noexcept {
  uint32_t lo = 0;
  uint32_t hi = 0;
  __asm__("umull %0, %1, %2, %3" : "=&r"(lo), "=&r"(hi) : "r"(a), "r"(b));
  return (static_cast<uint64_t>(hi) << 32) | lo;
}
#endif

/// int64_t{a} * b, exactly (|a b| <= 2^62). One SMULL on 32-bit Arm outside constant evaluation.
constexpr int64_t mulWide(int32_t a, int32_t b) noexcept {
#if defined(__arm__) && defined(__GNUC__)
  if (!__builtin_is_constant_evaluated()) return mulWideArm(a, b);
#endif
  return int64_t{a} * b;
}

/// uint64_t{a} * b, exactly. One UMULL on 32-bit Arm outside constant evaluation.
constexpr uint64_t mulWideUnsigned(uint32_t a, uint32_t b) noexcept {
#if defined(__arm__) && defined(__GNUC__)
  if (!__builtin_is_constant_evaluated()) return mulWideUnsignedArm(a, b);
#endif
  return uint64_t{a} * b;
}

}  // namespace fixed_detail

template <int FracBits>
class Fixed {
  static_assert(FracBits >= 1 && FracBits <= 30, "Fixed<F>: F must be in [1, 30]");

 public:
  static constexpr int kFracBits = FracBits;
  static constexpr int32_t kRawMax = INT32_MAX;
  static constexpr int32_t kRawMin = INT32_MIN;
  static constexpr int32_t kRawOne = int32_t{1} << FracBits;

  /// Zero.
  constexpr Fixed() noexcept : raw_(0) {}

  /// From an integer: v * 2^F, saturated to [min(), max()]. Exact when in range.
  template <class I, typename std::enable_if<std::is_integral<I>::value, int>::type = 0>
  constexpr explicit Fixed(I v) noexcept : raw_(fromInteger(v)) {}

  /// Not provided: a double must go through fromDouble(), so that every conversion is named.
  template <class D, typename std::enable_if<std::is_floating_point<D>::value, int>::type = 0>
  explicit Fixed(D) = delete;

  /// The value whose raw representation is r (value r * 2^-F). Exact.
  static constexpr Fixed fromRaw(int32_t r) noexcept {
    Fixed f;
    f.raw_ = r;
    return f;
  }

  /// Round-to-nearest (ties away from zero) conversion of a double, saturating; NaN gives 0.
  /// constexpr: meant for compile-time constants (no double arithmetic then reaches the target).
  static constexpr Fixed fromDouble(double v) noexcept {
    if (v != v) return Fixed();
    // Compare before scaling, so that no huge argument overflows the double product.
    if (v >= kMaxAsDouble) return max();
    if (v <= kMinAsDouble) return min();
    const double s = v * kScale;
    // std::lround is not constexpr. Adding 0.5 misrounds only 0.5 - 2^-54 (half an LSB less
    // half a double ulp), below this format's resolution.
    return fromRaw(saturate(s >= 0.0 ? static_cast<int64_t>(s + 0.5)     // NOLINT(bugprone-incorrect-roundings)
                                     : -static_cast<int64_t>(-s + 0.5)));  // NOLINT(bugprone-incorrect-roundings)
  }

  /// Converts from another Q format: rounded to nearest (ties away from zero), saturating.
  template <int G>
  static constexpr Fixed fromFixed(Fixed<G> x) noexcept {
    const int64_t r = x.raw();
    if (G > FracBits) return fromRaw(saturate(roundShift(r, G - FracBits)));
    return fromRaw(saturate(r * (int64_t{1} << (FracBits - G > 0 ? FracBits - G : 0))));
  }

  /// Exact value as double. Host-side inspection only (tests, logs), never in the control step.
  constexpr double toDouble() const noexcept { return static_cast<double>(raw_) / kScale; }

  constexpr int32_t raw() const noexcept { return raw_; }

  static constexpr Fixed max() noexcept { return fromRaw(kRawMax); }
  static constexpr Fixed min() noexcept { return fromRaw(kRawMin); }
  /// One LSB, 2^-F.
  static constexpr Fixed epsilon() noexcept { return fromRaw(1); }

  /// True if the value is max() or min(), i.e. possibly the result of a saturation.
  constexpr bool isSaturated() const noexcept { return raw_ == kRawMax || raw_ == kRawMin; }

  /// Saturating: -min() gives max(). Otherwise exact.
  constexpr Fixed operator-() const noexcept {
    return fromRaw(raw_ == kRawMin ? kRawMax : -raw_);
  }
  constexpr Fixed operator+() const noexcept { return *this; }

  // The three operations of every step are written for a 32-bit core: a 32-bit add with its
  // overflow flag instead of a 64-bit sum and a 64-bit range check, and the product's rounding
  // and range check on the 64-bit product's words (the same results as saturate(roundShift())).

  /// Saturating sum. Exact when in range.
  friend constexpr Fixed operator+(Fixed a, Fixed b) noexcept {
    int32_t r = 0;
    if (__builtin_expect(__builtin_add_overflow(a.raw_, b.raw_, &r), 0)) return fromRaw(a.raw_ < 0 ? kRawMin : kRawMax);
    return fromRaw(r);
  }
  /// Saturating difference. Exact when in range.
  friend constexpr Fixed operator-(Fixed a, Fixed b) noexcept {
    int32_t r = 0;
    if (__builtin_expect(__builtin_sub_overflow(a.raw_, b.raw_, &r), 0)) return fromRaw(a.raw_ < 0 ? kRawMin : kRawMax);
    return fromRaw(r);
  }
  /// Saturating product, rounded to nearest (ties away from zero): error <= 0.5 LSB in range.
  friend constexpr Fixed operator*(Fixed a, Fixed b) noexcept {
    return fromProduct(fixed_detail::mulWide(a.raw_, b.raw_));  // |p| <= 2^62
  }
  /// A Q.2F value p (a product of two raw values, or an exact sum of such products) as Q.F:
  /// rounded to nearest (ties away from zero), saturated; the same as
  /// saturate(roundShift(p, F)) for |p| <= 2^63 - 2^F, on the 64-bit value's words.
  static constexpr Fixed fromProduct(int64_t p) noexcept { return fromScaled<FracBits>(p); }
  /// p / 2^S as Q.F, for 1 <= S <= 32: rounded to nearest (ties away from zero), saturated; the
  /// same as saturate(roundShift(p, S)) for |p| <= 2^63 - 2^S, on the 64-bit value's words (a
  /// product with a coefficient of another format, mulMixed(), has S = that format's bits).
  template <int S>
  static constexpr Fixed fromScaled(int64_t p) noexcept {
    static_assert(S >= 1 && S <= 32, "fromScaled: the shift must be in [1, 32]");
    // Ties away from zero: add half an LSB, one less for a negative p (then floor). The addend
    // as a uint32 (it is in [2^(S-1) - 1, 2^(S-1)]): a 32-bit add with carry into p.
    const uint32_t half = (uint32_t{1} << (S - 1)) - static_cast<uint32_t>(static_cast<uint64_t>(p) >> 63);
    const int64_t w = p + int64_t{half};
    const auto hi = static_cast<int32_t>(w >> 32);
    // w >> S fits 32 bits iff bits 63 .. 31 + S of w are all equal.
    // hi >> 31 is its sign (-1 or 0): an arithmetic shift, which the file's static_assert
    // requires; one compare with a shifted operand on the target.
    // cppcheck-suppress shiftTooManyBitsSigned
    if (__builtin_expect((hi >> (S - 1)) != (hi >> 31), 0)) return fromRaw(hi < 0 ? kRawMin : kRawMax);
    return fromRaw(static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(w) >> S)));
  }
  /// Saturating quotient, rounded to nearest (ties away from zero): error <= 0.5 LSB in range.
  /// Division by zero saturates: x / 0 is max() for x > 0, min() for x < 0, and 0 for x == 0.
  /// Costs two 32-bit divisions (fixed_detail::divideBy32()).
  friend constexpr Fixed operator/(Fixed a, Fixed b) noexcept {
    if (b.raw_ == 0) return a.raw_ > 0 ? max() : (a.raw_ < 0 ? min() : Fixed());
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    const uint64_t num = magnitude(a.raw_) << FracBits;
    const uint32_t den = static_cast<uint32_t>(magnitude(b.raw_));  // <= 2^31
    const uint64_t q = fixed_detail::divideBy32(num + den / 2U, den);
    if (negative) return q >= uint64_t{1} << 31 ? min() : fromRaw(-static_cast<int32_t>(q));
    return q > uint64_t{INT32_MAX} ? max() : fromRaw(static_cast<int32_t>(q));
  }

  constexpr Fixed& operator+=(Fixed b) noexcept { return *this = *this + b; }
  constexpr Fixed& operator-=(Fixed b) noexcept { return *this = *this - b; }
  constexpr Fixed& operator*=(Fixed b) noexcept { return *this = *this * b; }
  constexpr Fixed& operator/=(Fixed b) noexcept { return *this = *this / b; }

  /// Two's-complement modular sum (wraps on overflow). For phase-like quantities only.
  static constexpr Fixed addWrapping(Fixed a, Fixed b) noexcept {
    return fromRaw(wrap(static_cast<uint32_t>(a.raw_) + static_cast<uint32_t>(b.raw_)));
  }
  /// Two's-complement modular difference (wraps on overflow).
  static constexpr Fixed subWrapping(Fixed a, Fixed b) noexcept {
    return fromRaw(wrap(static_cast<uint32_t>(a.raw_) - static_cast<uint32_t>(b.raw_)));
  }

  friend constexpr bool operator==(Fixed a, Fixed b) noexcept { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Fixed a, Fixed b) noexcept { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Fixed a, Fixed b) noexcept { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Fixed a, Fixed b) noexcept { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Fixed a, Fixed b) noexcept { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Fixed a, Fixed b) noexcept { return a.raw_ >= b.raw_; }

  /// Clamps an int64 to the int32 range.
  static constexpr int32_t saturate(int64_t v) noexcept {
    return v > INT32_MAX ? kRawMax : (v < INT32_MIN ? kRawMin : static_cast<int32_t>(v));
  }
  /// v / 2^s rounded to nearest, ties away from zero; s in [1, 62], |v| < 2^63 - 2^s.
  static constexpr int64_t roundShift(int64_t v, int s) noexcept {
    const int64_t half = int64_t{1} << (s - 1);
    return v >= 0 ? (v + half) >> s : (v + (half - 1)) >> s;
  }

 private:
  static constexpr double kScale = static_cast<double>(int64_t{1} << FracBits);
  static constexpr double kMaxAsDouble = (2147483648.0 - 0.5) / kScale;
  static constexpr double kMinAsDouble = (-2147483648.0 - 0.5) / kScale;

  static constexpr uint64_t magnitude(int32_t v) noexcept {
    return v < 0 ? uint64_t{0} - static_cast<uint64_t>(int64_t{v}) : static_cast<uint64_t>(v);
  }
  static constexpr int32_t wrap(uint32_t u) noexcept {
    return u > uint32_t{INT32_MAX} ? static_cast<int32_t>(u - 2147483648U) + kRawMin
                                   : static_cast<int32_t>(u);
  }
  template <class I>
  static constexpr int32_t fromInteger(I v) noexcept {
    constexpr int32_t kIntMax = kRawMax >> FracBits;
    constexpr int32_t kIntMin = -kIntMax - 1;  // kRawMin / 2^F without shifting a negative
    if (std::is_signed<I>::value) {
      const int64_t s = static_cast<int64_t>(v);
      if (s > kIntMax) return kRawMax;
      if (s < kIntMin) return kRawMin;
      return static_cast<int32_t>(s * kRawOne);
    }
    const uint64_t u = static_cast<uint64_t>(v);
    return u > static_cast<uint64_t>(kIntMax) ? kRawMax : static_cast<int32_t>(u) * kRawOne;
  }

  int32_t raw_;
};

/// The default format of the controller's signals. Ranges it must hold (docs/design.md,
/// "Fixed point"): positions to +-1000 m, velocities +-10 m/s, unwrapped heading +-100 rad,
/// disturbance estimates +-100 m/s^2,
/// virtual controls +-50, thrust m U to +-20000 N (the largest: 1.6x headroom), time to a few
/// thousand s. Resolution 1.5e-5 m is 1 % of the 1.5 mm tracking-error budget. Squares of large
/// signals (a 1000 m position squared) do not fit: they saturate.
/// Two traps for the reference generator: form t = k h from the integer step count k (adding
/// h = 0.05, stored as 3277 LSB, drifts by 6e-5 s per s), and multiply t by small rates such as
/// 0.03 rad/s as a Q3.28 coefficient with mulMixed() (in Q16.16, 0.03 is 4e-5 off: 3.7 mrad of
/// phase, 37 mm on the 10 m helix, after 3000 s).
using Q16_16 = Fixed<16>;
/// Format for small constant coefficients (|c| < 8) such as h, h^2/2 and observer gains below 8.
using Q3_28 = Fixed<28>;

/// x * c with c in another Q format, result in x's format: one int64 product, one rounding
/// (to nearest, ties away from zero), saturating. Keeps the precision of small coefficients:
/// h^2/2 = 0.00125 is 82 LSB in Q16.16 (0.1 % representation error) but 335544 LSB in Q3.28.
template <int F, int G>
constexpr Fixed<F> mulMixed(Fixed<F> x, Fixed<G> c) noexcept {
  return Fixed<F>::template fromScaled<G>(fixed_detail::mulWide(x.raw(), c.raw()));
}

/// Saturating absolute value: abs(min()) is max(). Found by argument-dependent lookup (Eigen's
/// numext::abs uses it).
template <int F>
constexpr Fixed<F> abs(Fixed<F> x) noexcept {
  return x.raw() < 0 ? -x : x;
}

}  // namespace auv
