// SPDX-License-Identifier: Apache-2.0
// Math<Fixed<F>>: the scalar contract of scalar.hpp for the fixed-point type, integer only.
//
// No floating-point operation happens at run time in any function here: the Cortex-M3 target
// has no FPU and its image must not contain soft-float helpers. Every polynomial coefficient and
// constant is computed at compile time (constexpr from double literals) and stored as an integer.
// Internal arithmetic is Q1.31 / Q0.32 / Q32 in int64 or uint64, so that the only error of a
// result in Q16.16 is essentially its final rounding. Those kernels (tables, polynomials, the
// sine's range reduction) are in fixed_kernels.hpp.
//
// Error bounds below are stated for F = 16 (Q16.16) against the double-precision function of
// the exact input value (x.toDouble()), measured on dense grids by tests/fixed and stated with
// margin; 1 LSB = 2^-16 = 1.53e-5. For other F the same algorithms hold for 8 <= F <= 28; the
// internal error (about 2^-30 absolute for sin/cos/tanh) then limits the bound for F > 24.
//
// Scaling and Overflow Behavior: results that do not fit the format saturate to max()/min()
// (exp, signedPow); nothing wraps. All functions are total: every input has a defined output.
#pragma once

#include <cstdint>

#include "auv/core/fixed.hpp"
#include "auv/core/fixed_kernels.hpp"
#include "auv/core/scalar.hpp"

namespace auv {

/// Math<T> for T = Fixed<F>, 8 <= F <= 28. All functions are constexpr, integer only, noexcept.
template <int F>
struct Math<Fixed<F>> {
  static_assert(F >= 8 && F <= 28, "Math<Fixed<F>> is implemented for 8 <= F <= 28");
  using T = Fixed<F>;

  /// Compile-time constants only on the target (see Fixed::fromDouble).
  static constexpr T fromDouble(double v) { return T::fromDouble(v); }
  /// Host-side inspection only.
  static constexpr double toDouble(T v) { return v.toDouble(); }

  /// sin(x), x in radians, any value of the format (to +-32768 rad in Q16.16).
  /// Bound (Q16.16): |sin(x) - std::sin(x)| <= 1 LSB for every input (measured 0.5012 LSB on
  /// every input in [-2 pi, 2 pi], 0.5014 on every 7th to +-100 rad and every 4099th to +-32768
  /// rad: the result is the correctly rounded value except within 2e-3 LSB of a tie; 0.5001 and
  /// 1e-4 with the series to theta^11 and theta^12 that every format used before).
  /// Cost: a 64-bit multiply and a SMULL for the reduction, 6 Q1.31 multiplies in Q16.16
  /// (sinCos: 10).
  static constexpr T sin(T x) {
    return T::fromRaw(toF(fixed_detail::sinCos<F>(x.raw()).sin));
  }
  /// cos(x), as sin. Bound (Q16.16): <= 1 LSB for every input (measured 0.5012 LSB in
  /// [-2 pi, 2 pi], 0.5015 on every 7th to +-100 rad).
  static constexpr T cos(T x) {
    return T::fromRaw(toF(fixed_detail::sinCos<F>(x.raw()).cos));
  }

  /// s = sin(x), c = cos(x), bit for bit as the two calls, from one range reduction.
  static constexpr void sinCos(T x, T& s, T& c) {
    const fixed_detail::SinCosQ31 sc = fixed_detail::sinCos<F>(x.raw());
    s = T::fromRaw(toF(sc.sin));
    c = T::fromRaw(toF(sc.cos));
  }

  /// tanh(x); exactly +-1 for |x| >= (F + 2) / 2 (9 in Q16.16), where the rounded value is 1.
  /// For |x| < 0.625 (and F <= 20) an odd polynomial, x + x z P(z) with z = x^2 and P of
  /// degree 4 (the Cephes tanhf coefficients, relative error about 1e-8 there), in Q1.31 with
  /// z in Q0.32: no division (fixed_detail::tanhSmallRaw); x itself where that rounds to x.
  /// Above, (1 - e^-2|x|) / (1 + e^-2|x|) with e^-2|x| in Q32 and one exact 64-bit division by
  /// 32-bit ones (fixed_detail::divideWide()).
  /// Bound (Q16.16): |tanh(x) - std::tanh(x)| <= 1 LSB for every input (measured 0.5000 LSB
  /// on every input in [-12, 12]).
  static constexpr T tanh(T x) {
    const uint64_t a = fixed_detail::magnitude32(x.raw());
    // The polynomial's own error (about 6e-9 absolute) is under 0.01 LSB only up to F = 20.
    if constexpr (F <= 20) {
      // Where the polynomial rounds to x itself (|x| < 0.0284 in Q16.16: a sliding variable
      // near the surface, the law's common case), x without it: the same bits.
      constexpr uint32_t kIdentityEnd = fixed_detail::tanhIdentityEnd<F>();
      if (a < kIdentityEnd) return x;
    }
    if (a >= (uint64_t{F + 2} << (F - 1))) return x.raw() < 0 ? -T(1) : T(1);
    if constexpr (F <= 20) {
      if (a < (uint64_t{5} << (F - 3))) {  // |x| < 0.625
        const int32_t t = fixed_detail::tanhSmallRaw<F>(static_cast<uint32_t>(a));
        return T::fromRaw(x.raw() < 0 ? -t : t);
      }
    }
    const int64_t y = -fixed_detail::mulLog2e<F>(static_cast<int64_t>(2 * a));  // Q32, <= 0
    const uint64_t m = fixed_detail::exp2FracQ32(static_cast<uint32_t>(y & 0xFFFFFFFF));
    const int sh = static_cast<int>(-(y >> 32));  // in [0, F + 4)
    const uint64_t e = sh == 0 ? m : (m + (uint64_t{1} << (sh - 1))) >> sh;  // e^-2|x| in Q32
    const uint64_t one = uint64_t{1} << 32;
    // e^-2|x| rounds to 1: the quotient below would be 0. Returning first also bounds den
    // below 2^33, which lets the compiler fold divideWide()'s normalisation (77 instructions
    // a step on the M3).
    if (e >= one) return T();
    const uint64_t num = (one - e) << F;
    const uint64_t den = one + e;  // in [2^32, 2^33)
    const int32_t t = static_cast<int32_t>(fixed_detail::divideWide(num + den / 2U, den));
    return T::fromRaw(x.raw() < 0 ? -t : t);
  }

  /// e^x, saturating to max() above ln(max()) (10.397 in Q16.16) and 0 below half an LSB.
  /// Meant for start-up (observer gains). Computed as 2^(x log2 e), 2^frac by polynomial.
  /// Bound (Q16.16): |exp(x) - std::exp(x)| <= 1 LSB + 2e-9 e^x (e^x clipped to max()), for
  /// every input (measured 0.5 LSB + 3.6e-10 e^x on every input in [-12, 11]: 1.03 LSB near the
  /// top of the range, x = 10.26, below 0.51 LSB for x <= 3; 4.6e-10 and 1.41 LSB with the
  /// former degree-11 polynomial). The relative part is the Q0.32 table and polynomial for
  /// 2^frac; for F = 20 it reaches 0.83 LSB near the top of that format's range.
  static constexpr T exp(T x) {
    const int64_t r = x.raw();
    if (r >= (int64_t{32} << F)) return T::max();
    if (r <= -(int64_t{32} << F)) return T();
    return T::fromRaw(fixed_detail::exp2ToRaw<F>(fixed_detail::mulLog2e<F>(r)));
  }

  /// sqrt(x), correctly rounded (error <= 0.5 LSB, exact integer algorithm, checked against the
  /// correctly rounded double root on every input below 32 and every 257th above); x <= 0
  /// gives 0. Cost: a 64-bit bit-by-bit root, up to 24 iterations.
  static constexpr T sqrt(T x) {
    if (x.raw() <= 0) return T();
    const uint64_t n = static_cast<uint64_t>(x.raw()) << F;
    return T::fromRaw(static_cast<int32_t>(fixed_detail::isqrtRounded(n)));
  }

  /// log2(x) for x > 0; x <= 0 gives min() (the format's "minus infinity").
  /// Bound (Q16.16): |log2(x) - std::log2(x)| <= 1 LSB (measured 0.5000 LSB on every input in
  /// (0, 16] and every 1021st above).
  static constexpr T log2(T x) {
    if (x.raw() <= 0) return T::min();
    const int64_t l = fixed_detail::log2Q32(static_cast<uint32_t>(x.raw())) - (int64_t{F} << 32);
    return T::fromRaw(T::saturate(T::roundShift(l, 32 - F)));
  }

  /// sgn(x) |x|^a, computed as sgn(x) 2^(a log2|x|) in integer arithmetic. Exactly 0 at x = 0
  /// (no logarithm is taken); results below half an LSB are 0; results beyond the range
  /// saturate to +-max(). Defined for every a (a <= 0 included); the bound is for 0 < a < 2.
  /// Bound (Q16.16), against std::pow(|x|, a.toDouble()) clipped to the range:
  ///   |err| <= 1 LSB + 2e-9 |x|^a
  /// (measured 0.5 LSB + 4.6e-10 |x|^a for the 8 NTSM exponents of docs/design.md section 4 and a = 0.01, 0.5,
  /// 1, 1.5, 1.99: at most 0.51 LSB for |x| <= 20, 1.32 LSB where |x|^a is near 32768;
  /// with the former degree-11 exp2 polynomial, 5.5e-10 and 1.66 LSB).
  /// Cost: a table step and 5 multiplies for log2, a table step and 4 for exp2; signedPowPair
  /// shares the log2, signedPowComplement the log2 and the exponent's product.
  static constexpr T signedPow(T x, T a) {
    const int32_t xr = x.raw();
    if (xr == 0) return T();
    return powFromLog2(xr, log2Magnitude(xr), a);
  }

  /// xa = signedPow(x, a), xb = signedPow(x, b), bit for bit; one log2|x| for both.
  static constexpr void signedPowPair(T x, T a, T b, T& xa, T& xb) {
    const int32_t xr = x.raw();
    if (xr == 0) {
      xa = T();
      xb = T();
      return;
    }
    const int64_t l = log2Magnitude(xr);
    xa = powFromLog2(xr, l, a);
    xb = powFromLog2(xr, l, b);
  }

  /// xa = signedPow(x, a), xc = signedPow(x, 2 - a), bit for bit (the NTSM law's two powers).
  /// For 0 < a < 2 one log2|x| and one product a log2|x| serve both: (2 - a) log2|x| is
  /// 2 log2|x| minus it, exactly as signedPow rounds it (complementExponent()). Other a:
  /// signedPowPair(x, a, 2 - a).
  static constexpr void signedPowComplement(T x, T a, T& xa, T& xc) {
    const int32_t xr = x.raw();
    const int32_t ar = a.raw();
    if (xr == 0 || ar <= 0 || ar >= (int32_t{2} << F)) {
      signedPowPair(x, a, T(2) - a, xa, xc);
      return;
    }
    const int64_t l = log2Magnitude(xr);
    const int64_t ya = powExponent(l, ar);
    xa = signedExp2(xr, ya);
    xc = signedExp2(xr, complementExponent(l, ar, ya));
  }

  /// Saturating: abs(min()) is max().
  static constexpr T abs(T x) { return auv::abs(x); }
  static constexpr T min(T a, T b) { return b < a ? b : a; }
  static constexpr T max(T a, T b) { return a < b ? b : a; }
  static constexpr T clamp(T x, T lo, T hi) { return x < lo ? lo : (hi < x ? hi : x); }
  /// Always true: a fixed-point value has no NaN or infinity. A saturated value is finite too;
  /// see isSaturated().
  static constexpr bool isFinite(T) { return true; }
  /// True if x sits on a range end (max() or min()), i.e. possibly clipped by a saturation.
  static constexpr bool isSaturated(T x) { return x.isSaturated(); }

  /// Precise small constants (|c| < 8, LSB 3.7e-9): the helix's rates and the per-step
  /// increments, whose Q16.16 representation error would grow into millimetres of phase.
  using Coef = Fixed<28>;
  static constexpr Coef coefFromDouble(double v) { return Coef::fromDouble(v); }
  static constexpr Coef coefMul(Coef a, Coef b) { return mulMixed(a, b); }
  static constexpr Coef coefScale(Coef c, T x) { return mulMixed(c, x); }
  static constexpr T mulCoef(T x, Coef c) { return mulMixed(x, c); }
  /// k * c rounded once to Q.F, saturating; exact in k for any int32 k.
  static constexpr T mulIntCoef(int32_t k, Coef c) {
    const int64_t p = fixed_detail::mulWide(k, c.raw());
    if constexpr (F == 28) {
      return T::fromRaw(T::saturate(p));
    } else {
      return T::template fromScaled<28 - F>(p);
    }
  }
  /// 1 / x as a coefficient, rounded to nearest. |x| must be above 1/8: 1 / x must fit Q3.28.
  /// At or below (x = 0 included) a contract violation is reported, and the result saturates to
  /// the largest coefficient of x's sign (0 counting as positive).
  /// Start-up only: one 64-by-32-bit division.
  static constexpr Coef coefReciprocal(T x) {
    const int32_t r = x.raw();
    const uint32_t d = fixed_detail::magnitude32(r);
    // 2^(F - 3) is 1/8: above it, round(2^(28 + F) / d) < 2^31 (for d = 2^(F - 3) + 1 too).
    AUV_ASSERT(d > (uint32_t{1} << (F - 3)));
    if (d == 0U) return Coef::max();
    // 2^(28 + F) / |raw|: the Q3.28 raw of 1 / |x|.
    const uint64_t q = fixed_detail::divideBy32((uint64_t{1} << (28 + F)) + d / 2U, d);
    const int32_t m = q > uint64_t{INT32_MAX} ? INT32_MAX : static_cast<int32_t>(q);
    return Coef::fromRaw(r < 0 ? -m : m);
  }

 private:
  /// log2(|x|) in Q32 for a raw Q.F value x != 0.
  static constexpr int64_t log2Magnitude(int32_t xr) {
    return fixed_detail::log2Q32(fixed_detail::magnitude32(xr)) - (int64_t{F} << 32);
  }
  /// sgn(x) 2^(a l) for l = log2|x| in Q32 (signedPow's second half).
  static constexpr T powFromLog2(int32_t xr, int64_t l, T a) {
    return signedExp2(xr, powExponent(l, a.raw()));
  }
  /// a l in Q32, rounded to nearest (ties away from zero), for l in Q32 and a = ar 2^-F. l is
  /// split so that the product cannot overflow for any a; both halves are 32x32 -> 64-bit
  /// products (no 64-bit multiply on the target).
  static constexpr int64_t powExponent(int64_t l, int32_t ar) {
    const auto l_hi = static_cast<int32_t>(l >> 32);   // |l_hi| <= 32
    const auto l_lo = static_cast<uint32_t>(l);        // [0, 2^32)
    // ar l_lo (in [-2^63, 2^63)) as the unsigned product of ar's bits, less 2^32 l_lo for a
    // negative ar, in modular arithmetic: the signed form of that difference overflowed for
    // the most negative exponents (a = min(): UBSan).
    const auto lo = static_cast<int64_t>(uint64_t{static_cast<uint32_t>(ar)} * l_lo -
                                         (ar < 0 ? uint64_t{l_lo} << 32 : uint64_t{0}));
    return fixed_detail::mulWide(ar, l_hi) * (int64_t{1} << (32 - F)) + T::roundShift(lo, F);
  }
  /// powExponent(l, 2^(F+1) - ar), the exponent of |x|^(2 - a), from ya = powExponent(l, ar),
  /// for 0 < ar < 2^(F+1). (2 - a) l = 2 l - a l exactly, and both products' low halves
  /// ((2 - a) l_lo and a l_lo) are >= 0 and sum to 2^(F+1) l_lo, a multiple of 2^F: where
  /// a l_lo is no tie, its rounding and the other's sum to 2 l_lo. At a tie (a l_lo = (n + 1/2)
  /// 2^F) both round up, which is one more.
  static constexpr int64_t complementExponent(int64_t l, int32_t ar, int64_t ya) {
    const uint32_t low = static_cast<uint32_t>(ar) * static_cast<uint32_t>(l);  // a l_lo mod 2^32
    constexpr uint32_t kMask = (uint32_t{1} << F) - 1U;
    const bool tie = (low & kMask) == (uint32_t{1} << (F - 1));
    return 2 * l - ya + (tie ? 1 : 0);
  }
  /// sgn(x) 2^(y / 2^32) as Q.F.
  static constexpr T signedExp2(int32_t xr, int64_t y) {
    const int32_t m = fixed_detail::exp2ToRaw<F>(y);
    return T::fromRaw(xr < 0 ? -m : m);
  }
  /// Q1.31 (int64, |v| <= 2^31) to raw Q.F, rounded.
  static constexpr int32_t toF(int64_t v) {
    return static_cast<int32_t>(T::roundShift(v, 31 - F));
  }
};

/// sqrt found by argument-dependent lookup (Eigen's numext::sqrt, e.g. in norm()).
template <int F>
constexpr Fixed<F> sqrt(Fixed<F> x) {
  return Math<Fixed<F>>::sqrt(x);
}

}  // namespace auv
