// SPDX-License-Identifier: Apache-2.0
// Elementary functions in plain float operations (no libm): sin, cos, tanh, exp, exp2, log2 and
// signedPow. Math<float> (scalar.hpp) uses them unless AUV_FLOAT_MATH_LIBM is defined.
//
// Why: newlib's powf/tanhf cost thousands of instructions per control step on a Cortex-M4F, and
// a libm differs from one C library to the next, so a float run on the host and on the target
// would not be bit-identical. Every function here is a fixed sequence of IEEE-754 single
// operations (+, -, *, /, compares, exact bit moves): with -ffp-contract=off and no excess
// precision (SSE on x86-64, the FPv4-SP on the M4F, soft-float on the M3) each gives the same
// bits on every target. Each runs in constant time (no data-dependent loop), which bounds the
// control step's WCET.
//
// Algorithms: Cody-Waite range reduction with a three-part pi/2 (sin, cos) or ln 2 (exp), then
// Cephes' single-precision minimax polynomials (Moshier, "Methods and Programs for Mathematical
// Functions", 1989). tanh is a polynomial below 0.625 (its first three coefficients below 2^-5,
// the same bits; x itself below 2^-12) and 1 - 2 / (exp(2|x|) + 1) above. exp2
// splits off eighths (a table of 2^(j/8)) and takes 2^f, |f| <= 1/16, from its Taylor polynomial
// to f^4; log2 takes ln m = 2 atanh((m - 1)/(m + 1)) to s^7 (one division, four terms): both are
// short because the control step spends most of its law on them (docs/timing.md).
// signedPow(x, a) = sgn(x) exp2(a log2|x|); signedPowPair(x, a, b) shares the log2 of two of them;
// signedPowComplement(x, a) gives |x|^(2-a) as x^2 / |x|^a, without a second exp2.
//
// Error bounds, measured against the double-precision function of the same float argument by
// tests/target/test_portable_math.cpp on dense grids, stated with margin (ulp = unit in the last
// place of the float result; "abs" = absolute error):
//   sin, cos   |x| <= 1e4 rad: abs <= 1.5e-7 (about 1 ulp of 1); |x| <= 1e5 rad: abs <= 2e-6;
//              beyond, the reduction loses accuracy, but any finite x gives a result within
//              [-1.0001, 1.0001]; non-finite x gives NaN.
//   exp        x in [-87, 88]: relative <= 2.5e-7 (2 ulp); x > 88.72 gives +inf; x below
//              -87.33 (result below FLT_MIN) flushes to 0; NaN gives NaN.
//   tanh       any x: abs <= 1.5e-7 and relative <= 2.5e-7; |x| >= 9 gives exactly +-1; NaN gives NaN.
//   log2       x > 0 (also subnormal): abs <= 2e-7 + 1e-7 |log2 x|; x = 0 gives -inf;
//              x < 0 or NaN gives NaN.
//   exp2       y in [-125.5, 128): relative <= 2e-7 (measured 8.7e-8).
//   signedPow  a in (0, 2), |x| in [1e-30, 1e30]: relative <= 4e-7 + 1.2e-7 |a log2|x||
//              (the exp2 argument's own rounding); exactly 0 at x = 0 (never log 0);
//              results below 2^-125.5 flush to 0; infinite x gives +-inf, NaN gives NaN.
//   signedPowComplement  |x|^(2-a): relative <= 5e-7 + 1.2e-7 max(a, 2-a) |log2|x||.
// None of the functions raises an IEEE exception flag other than inexact, for any argument:
// infinities, zeros and NaNs are returned by construction, not produced by overflow, underflow
// or invalid operations, and NaN is tested (with != or on its bits) before any ordered comparison.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>

namespace auv::portable {

namespace detail {

inline std::uint32_t bitsOf(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

inline float fromBits(std::uint32_t u) {
  float x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

inline float fabs(float x) { return fromBits(bitsOf(x) & 0x7FFFFFFFu); }

inline bool isFinite(float x) { return (bitsOf(x) & 0x7F800000u) != 0x7F800000u; }

/// The bits of |x|. For every non-NaN x they order as |x| does (IEEE 754's binary order); a NaN's
/// are above +inf's. So |x| < c for a positive float c is one integer compare (on the M4F, a
/// float compare is a VCMP and a VMRS, and its constant a load).
inline std::uint32_t magnitudeBits(float x) { return bitsOf(x) & 0x7FFFFFFFu; }

/// x rounded to the nearest integer (ties to even), as a float; exact for every finite x.
/// Adding and subtracting 1.5 * 2^23 rounds in the FPU's default mode; |x| >= 2^23 is already
/// an integer.
inline float roundToIntegral(float x) {
  constexpr float kShift = 12582912.0f;  // 1.5 * 2^23
  if (!(fabs(x) < 8388608.0f)) return x;
  return (x + kShift) - kShift;
}

/// 2^n for integer n in [-126, 127], built from the exponent bits (exact, no rounding).
inline float pow2i(std::int32_t n) {
  return fromBits(static_cast<std::uint32_t>(n + 127) << 23);
}

/// sin(r) and cos(r) for |r| <= pi/4 + 1/32 (Cephes sinf/cosf polynomials; the margin covers
/// the rounding of x * 2/pi in the range reduction).
/// Below 2^-14 the correction terms are under half an ulp of the result (sin r rounds to r, cos r
/// to 1), and for |r| below about 3e-10 they would underflow and raise FE_UNDERFLOW: returned
/// directly.
inline constexpr std::uint32_t kTinyAngleBits = 0x38800000u;  // 2^-14

/// |r| < 2^-14 (false for a NaN).
inline bool isTinyAngle(float r) { return magnitudeBits(r) < kTinyAngleBits; }

inline float sinPoly(float r) {
  if (isTinyAngle(r)) return r;
  const float z = r * r;
  return ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r + r;
}

inline float cosPoly(float r) {
  if (isTinyAngle(r)) return 1.0f;
  const float z = r * r;
  return ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z -
         0.5f * z + 1.0f;
}

/// |x| below this (0.77734375, under pi/4 by 0.008) rounds x * 2/pi to k = 0 in the reduction
/// below, which then gives r = x exactly and quadrant 0: the step's small angles (the pitch;
/// the heading and the helix's phase while they are small) take that result without the
/// reduction's arithmetic.
inline constexpr std::uint32_t kQuarterTurnBits = 0x3F470000u;

/// Range reduction x = k pi/2 + r; returns r and the quadrant k mod 4. k is the float rounding
/// of x * 2/pi, so |r| may exceed pi/4 by |x| 2^-24; r is clamped to pi/4 + 1/32 so that a
/// huge argument still gives a bounded result.
inline float reduceHalfPi(float x, std::uint32_t& quadrant) {
  // pi/2 = kC1 + kC2 + kC3: kC1 has 8 significant bits, so k * kC1 is exact for |k| < 2^16.
  constexpr float kTwoOverPi = 0.636619772367581343076f;
  constexpr float kC1 = 1.5703125f;
  constexpr float kC2 = 4.837512969970703125e-4f;
  constexpr float kC3 = 7.54978995489188216e-8f;
  constexpr float kLimit = 0.785398163397448309616f + 0.03125f;
  constexpr float kShift = 12582912.0f;  // 1.5 * 2^23
  if (magnitudeBits(x) < kQuarterTurnBits) {  // k = 0, r = x exactly
    quadrant = 0;
    return x;
  }
  if (magnitudeBits(x) < 0x46000000u) {  // |x| < 8192 = 2^13
    // Every heading, pitch and helix phase a mission has: k fits an int (its low bits are the
    // quadrant) and |r| <= pi/4 + 2^-11, inside the clamp below. The same bits as the general path.
    const float k = (x * kTwoOverPi + kShift) - kShift;
    quadrant = static_cast<std::uint32_t>(static_cast<std::int32_t>(k)) & 3u;
    return ((x - k * kC1) - k * kC2) - k * kC3;
  }
  const float k = roundToIntegral(x * kTwoOverPi);
  // k - 4 floor(k / 4), exact for every integral float k: the scalings by 4 are exact and the
  // difference of two integers of the same magnitude is exact.
  float k4 = roundToIntegral(k * 0.25f);
  if (k4 > k * 0.25f) k4 = k4 - 1.0f;
  quadrant = static_cast<std::uint32_t>(static_cast<std::int32_t>(k - 4.0f * k4));
  float r = ((x - k * kC1) - k * kC2) - k * kC3;
  if (r > kLimit) r = kLimit;
  if (r < -kLimit) r = -kLimit;
  return r;
}

/// e^r - 1 - r for |r| <= ln2 / 2, as r^2 P(r) (Cephes expf polynomial).
inline float expPolyTail(float r) {
  const float z = r * r;
  const float p = (((((1.9875691500e-4f * r + 1.3981999507e-3f) * r + 8.3334519073e-3f) * r +
                     4.1665795894e-2f) * r + 1.6666665459e-1f) * r + 5.0000001201e-1f);
  return z * p;
}

/// 2^(j/8), j = 0..7, each the float nearest (relative error <= 3e-8).
inline constexpr float kExp2Eighths[8] = {1.0f,           1.0905077326652577f, 1.189207115002721f,
                                          1.2968395546510096f, 1.4142135623730951f, 1.5422108254079407f,
                                          1.681792830507429f,  1.8340080864093424f};

/// 2^(8q + j)/8 (1 + P(f)) for y = (8q + j)/8 + f, |f| <= 1/16, |y| < 1024 (no checks: the
/// callers make them); q is returned apart so that the caller scales by 2^q. P is the Taylor
/// polynomial of 2^f - 1 to f^4 (truncation <= 1.4e-9 relative).
inline float exp2Mantissa(float y, std::int32_t& q) {
  constexpr float kShift = 12582912.0f;             // 1.5 * 2^23: rounds |y * 8| < 2^22
  const float n8 = (y * 8.0f + kShift) - kShift;    // y * 8 exact, rounded to an integer
  const float f = (y * 8.0f - n8) * 0.125f;         // exact, |f| <= 1/16
  const auto k = static_cast<std::int32_t>(n8);
  q = static_cast<std::int32_t>(static_cast<std::uint32_t>(k + 8192) >> 3) - 1024;  // floor(k / 8)
  const float t = kExp2Eighths[static_cast<std::uint32_t>(k) & 7u];
  const float p = f * (6.931471805599453e-1f +
                       f * (2.402265069591007e-1f + f * (5.5504108664821576e-2f + f * 9.618129107628477e-3f)));
  return t + t * p;
}

/// 2^y for y in [-125.5, 128) (no checks: the callers have made them). The result is never
/// subnormal: at y = -125.5, j = 4 and f = 0.
inline float exp2InRange(float y) {
  std::int32_t q = 0;
  const float m = exp2Mantissa(y, q);  // q in [-126, 128]
  if (q > 127) return m * 2.0f * pow2i(q - 1);
  return m * pow2i(q);
}

/// e0 + log2 of the positive normal finite float with bits u (no checks: the callers have made
/// them); e0 is an exact exponent offset (a subnormal's prescaling). With x = 2^e m,
/// m in [sqrt(1/2), sqrt(2)): ln m = 2 atanh(s) = 2 (s + s^3/3 + s^5/5 + s^7/7), s = (m - 1) /
/// (m + 1), |s| <= 0.1716 (truncation <= 3e-8 absolute): one division instead of a long
/// polynomial.
inline float log2Normal(std::uint32_t u, std::int32_t e0) {
  constexpr float kLog2e = 1.44269504088896341f;
  // m = x's mantissa in [1, 2); above sqrt(2) (whose float is 0x3FB504F3) it is halved and e
  // raised by one. The test on the bits (the same order as m's within one binade) and m / 2 as
  // the exponent one lower, exactly: no float compare (a VCMP and a VMRS on the M4F).
  constexpr std::uint32_t kSqrt2Mantissa = 0x003504F3u;
  std::int32_t e = e0 + static_cast<std::int32_t>((u >> 23) & 0xFFu) - 127;
  std::uint32_t m_bits = (u & 0x007FFFFFu) | 0x3F800000u;  // [1, 2)
  if ((u & 0x007FFFFFu) > kSqrt2Mantissa) {
    m_bits -= 0x00800000u;
    e += 1;
  }
  const float m = fromBits(m_bits);
  const float f = m - 1.0f;  // exact (Sterbenz)
  const float s = f / (m + 1.0f);  // m + 1 is f + 2, the same rounding of the same sum
  const float z = s * s;
  const float two_s = s + s;
  const float ln_m = two_s + two_s * z * (3.3333333333e-1f + z * (2.0e-1f + z * 1.4285714286e-1f));
  return static_cast<float>(e) + ln_m * kLog2e;
}

/// tanh below 0.625: Cephes tanhf's odd polynomial, x + x z (c0 + c1 z + ... + c4 z^4), z = x^2.
inline constexpr std::uint32_t kTanhPolyEndBits = 0x3F200000u;  // 0.625
inline constexpr float kTanhC0 = -3.33332819422e-1f;
inline constexpr float kTanhC1 = 1.33314422036e-1f;
inline constexpr float kTanhC2 = -5.37397155531e-2f;
inline constexpr float kTanhC3 = 2.06390887954e-2f;
inline constexpr float kTanhC4 = -5.70498872745e-3f;

inline float tanhPoly(float x) {
  const float z = x * x;
  return ((((kTanhC4 * z + kTanhC3) * z + kTanhC2) * z + kTanhC1) * z + kTanhC0) * z * x + x;
}

/// Below 2^-5 the polynomial's last two terms are about 1e-14 x, and its first three
/// coefficients give the same bits. Not a bound that proves it (the shorter Horner sums round
/// differently, and now and then that moves the result): checked on every float from
/// kTanhIdentityEndBits up to this end by tests/target/test_portable_math.cpp. The first float
/// where they differ is 0.0353734; 2^-5 is a compare with an immediate on the M4F.
inline constexpr std::uint32_t kTanhShortEndBits = 0x3D000000u;  // 2^-5

/// tanhPoly() without its c3 and c4 terms (the same Horner order from c2 down).
inline float tanhPolyShort(float x) {
  const float z = x * x;
  return ((kTanhC2 * z + kTanhC1) * z + kTanhC0) * z * x + x;
}

/// Below 2^-12, x^3 / 3 is under a third of an ulp of x, and the polynomial rounds to x (the
/// first float where it does not is 3.5e-4). Returned directly: for |x| below 2^-42 the
/// polynomial's x^3 would underflow and raise FE_UNDERFLOW.
inline constexpr std::uint32_t kTanhIdentityEndBits = 0x39800000u;  // 2^-12

}  // namespace detail

/// sin(x), radians. See the file comment for the error bound.
inline float sin(float x) {
  if (!detail::isFinite(x)) return std::numeric_limits<float>::quiet_NaN();
  if (detail::isTinyAngle(x)) return x;  // also keeps subnormals exact
  std::uint32_t q = 0;
  const float r = detail::reduceHalfPi(x, q);
  const float v = (q & 1u) != 0u ? detail::cosPoly(r) : detail::sinPoly(r);
  return (q & 2u) != 0u ? -v : v;
}

/// cos(x), radians. See the file comment for the error bound.
inline float cos(float x) {
  if (!detail::isFinite(x)) return std::numeric_limits<float>::quiet_NaN();
  if (detail::isTinyAngle(x)) return 1.0f;
  std::uint32_t q = 0;
  const float r = detail::reduceHalfPi(x, q);
  const float v = (q & 1u) != 0u ? detail::sinPoly(r) : detail::cosPoly(r);
  return ((q + 1u) & 2u) != 0u ? -v : v;
}

/// s = sin(x) and c = cos(x), bit for bit, with one range reduction for both.
inline void sinCos(float x, float& s, float& c) {
  // Within a quarter turn (tiny angles and zeros included: the polynomials return them as the
  // tiny-angle branch below does) quadrant 0's results, without the quadrant's selections.
  if (detail::magnitudeBits(x) < detail::kQuarterTurnBits) {
    s = detail::sinPoly(x);
    c = detail::cosPoly(x);
    return;
  }
  if (!detail::isFinite(x)) {
    s = std::numeric_limits<float>::quiet_NaN();
    c = s;
    return;
  }
  if (detail::isTinyAngle(x)) {
    s = x;
    c = 1.0f;
    return;
  }
  std::uint32_t q = 0;
  const float r = detail::reduceHalfPi(x, q);
  const float ps = detail::sinPoly(r);
  const float pc = detail::cosPoly(r);
  const float vs = (q & 1u) != 0u ? pc : ps;
  const float vc = (q & 1u) != 0u ? ps : pc;
  s = (q & 2u) != 0u ? -vs : vs;
  c = ((q + 1u) & 2u) != 0u ? -vc : vc;
}

/// e^x. See the file comment for the range and the error bound.
inline float exp(float x) {
  constexpr float kLog2e = 1.44269504088896341f;
  // ln 2 = kLn2Hi + kLn2Lo; kLn2Hi has 9 significant bits, so n * kLn2Hi is exact.
  constexpr float kLn2Hi = 0.693359375f;
  constexpr float kLn2Lo = -2.12194440e-4f;
  if (x != x) return x;
  if (x > 88.72283f) return std::numeric_limits<float>::infinity();
  if (x < -87.33654f) return 0.0f;
  const float n = detail::roundToIntegral(x * kLog2e);
  const float r = (x - n * kLn2Hi) - n * kLn2Lo;
  const float er = 1.0f + r + detail::expPolyTail(r);
  const std::int32_t ni = static_cast<std::int32_t>(n);
  // n in [-126, 128]; 2^128 is split so that the scale factor stays a normal float.
  if (ni > 127) return er * 2.0f * detail::pow2i(ni - 1);
  if (ni < -126) return er * 0.5f * detail::pow2i(ni + 1);
  return er * detail::pow2i(ni);
}

/// 2^y, relative error <= 2e-7. y >= 128 gives +inf; y < -125.5 flushes to 0 (no subnormal
/// results, so no underflow flag); NaN gives NaN.
inline float exp2(float y) {
  if (y != y) return y;
  if (y >= 128.0f) return std::numeric_limits<float>::infinity();
  if (y < -125.5f) return 0.0f;
  return detail::exp2InRange(y);
}

/// log2(x). See the file comment.
inline float log2(float x) {
  if (x != x || x < 0.0f) return std::numeric_limits<float>::quiet_NaN();
  if (x == 0.0f) return -std::numeric_limits<float>::infinity();
  if (!detail::isFinite(x)) return x;
  std::int32_t e = 0;
  if (x < 1.17549435e-38f) {  // subnormal: scale into the normal range first (exact)
    x = x * 16777216.0f;      // 2^24
    e = -24;
  }
  return detail::log2Normal(detail::bitsOf(x), e);
}

/// tanh(x). See the file comment.
inline float tanh(float x) {
  // The range tests on |x|'s bits (magnitudeBits): one integer compare each. The short
  // polynomial's range first: the law's surfaces are there in most steps.
  const std::uint32_t u = detail::magnitudeBits(x);
  const std::uint32_t sign = detail::bitsOf(x) & 0x80000000u;
  if (u < detail::kTanhShortEndBits) {
    if (u < detail::kTanhIdentityEndBits) return x;
    return detail::tanhPolyShort(x);
  }
  if (u < detail::kTanhPolyEndBits) return detail::tanhPoly(x);
  if (u >= 0x41100000u) {                // |x| >= 9, infinite or NaN
    if (u > 0x7F800000u) return x;       // NaN
    return detail::fromBits(sign | 0x3F800000u);  // +-1
  }
  // e^(2|x|) = 2^y with y = 2|x| log2(e) in [1.8, 26): inside exp2Mantissa's range and far
  // from overflow, so none of exp()'s checks.
  constexpr float kTwoLog2e = 2.88539008177792681f;
  std::int32_t q = 0;
  const float e2x = detail::exp2Mantissa(detail::fromBits(u) * kTwoLog2e, q) * detail::pow2i(q);
  const float t = 1.0f - 2.0f / (e2x + 1.0f);  // in [0.55, 1]: its sign bit is clear
  return detail::fromBits(detail::bitsOf(t) | sign);
}

/// sgn(x) |x|^a for a in (0, 2); exactly 0 at x = 0. See the file comment.
inline float signedPow(float x, float a) {
  if (x == 0.0f) return 0.0f;
  const float ax = detail::fabs(x);
  if (!detail::isFinite(ax)) return x;  // +-inf stays, NaN stays
  const float m = exp2(a * log2(ax));
  return x < 0.0f ? -m : m;
}

/// xa = signedPow(x, a) and xb = signedPow(x, b), bit for bit, with one log2|x| for both.
inline void signedPowPair(float x, float a, float b, float& xa, float& xb) {
  const float ax = detail::fabs(x);
  if (x == 0.0f || !detail::isFinite(ax)) {  // 0 stays 0 (never log 0), +-inf and NaN stay
    xa = x == 0.0f ? 0.0f : x;
    xb = xa;
    return;
  }
  const float l = log2(ax);
  const float ma = exp2(a * l);
  const float mb = exp2(b * l);
  xa = x < 0.0f ? -ma : ma;
  xb = x < 0.0f ? -mb : mb;
}

/// xa = signedPow(x, a), bit for bit, and xc = sgn(x) |x|^(2 - a), for a in (0, 2): the NTSM
/// law's two powers (control_laws.hpp). Where 2^-40 <= |x| < 2^40 (every rate error a vehicle
/// has), xc = x |x| / |x|^a: one log2 and one exp2 for both powers, and none of the checks for
/// zero, subnormal, infinite or NaN x, which that range excludes; no intermediate overflows or
/// underflows there (|x|^2 and |x|^a lie in [2^-80, 2^80]). Elsewhere signedPowPair(x, a, 2 - a).
/// Bound of xc against the exact power: relative <= 5e-7 + 1.2e-7 max(a, 2 - a) |log2|x||.
inline void signedPowComplement(float x, float a, float& xa, float& xc) {
  const std::uint32_t u = detail::bitsOf(x) & 0x7FFFFFFFu;
  // Biased exponent in [127 - 40, 127 + 39]: |x| in [2^-40, 2^40).
  if (((u >> 23) - 87u) >= 80u) {
    signedPowPair(x, a, 2.0f - a, xa, xc);
    return;
  }
  const float ax = detail::fromBits(u);
  std::int32_t q = 0;
  // The same bits as exp2InRange: a log2|x| in (-80, 80) needs no scaling beyond 2^127.
  const float ma = detail::exp2Mantissa(a * detail::log2Normal(u, 0), q) * detail::pow2i(q);
  // x |x| carries x's sign, exactly: (-a) b and (-a) / b round as -(a b) and -(a / b).
  xc = (x * ax) / ma;
  xa = x < 0.0f ? -ma : ma;
}

}  // namespace auv::portable
