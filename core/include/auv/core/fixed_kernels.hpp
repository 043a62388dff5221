// SPDX-License-Identifier: Apache-2.0
// The integer kernels under Math<Fixed<F>> (fixed_math.hpp): Q1.31 / Q0.32 / Q32 products,
// exp2 and log2 from tables and short polynomials, the sine's and cosine's range reduction and
// series, the integer square root. Include fixed_math.hpp, not this file: these are its
// building blocks, and their callers there state the public bounds.
//
// Contract: every function is constexpr and noexcept and integer only (no floating-point
// operation at run time: the double arithmetic here builds tables and constants at compile time
// only). Each one is defined on the domain its comment states, and the comment gives the error
// of the result in its own format. Outside that domain nothing is promised: log2Q32(0), for one,
// counts the leading zeros of 0, which is undefined. The callers in fixed_math.hpp never leave
// the domain.
#pragma once

#include <cstdint>

#include "auv/core/fixed.hpp"

namespace auv::fixed_detail {

/// round(v * 2^s) for a constant v >= 0 (compile-time use).
constexpr uint64_t constScaled(double v, int s) {
  for (int i = 0; i < s; ++i) v *= 2.0;
  return static_cast<uint64_t>(v + 0.5);  // NOLINT(bugprone-incorrect-roundings): constexpr, see fixed.hpp
}

/// 1 / k! in Q1.31.
constexpr int64_t invFactorialQ31(int k) {
  double c = 1.0;
  for (int i = 2; i <= k; ++i) c /= i;
  return static_cast<int64_t>(constScaled(c, 31));
}

/// 1/k! in Q1.31 for k = 0..12 (v[0] and v[1] saturate at 2^31 - 1: unused), compile-time.
struct InvFactorialsQ31 {
  int32_t v[13];
};
constexpr InvFactorialsQ31 makeInvFactorialsQ31() {
  InvFactorialsQ31 t{};
  t.v[0] = t.v[1] = INT32_MAX;
  for (int k = 2; k <= 12; ++k) t.v[k] = static_cast<int32_t>(invFactorialQ31(k));
  return t;
}

/// (a * b) / 2^31 rounded, for Q1.31 operands of magnitude < 1 (so the result fits too):
/// one 32x32 -> 64-bit product (SMULL on the target), not a 64-bit one.
constexpr int32_t mulQ31(int32_t a, int32_t b) {
  return static_cast<int32_t>((mulWide(a, b) + (int64_t{1} << 30)) >> 31);
}

/// a b / 2^32 rounded, for a in Q0.32 (a fraction in [0, 1)) and b >= 0 in Q1.31: a b in
/// Q1.31. One UMULL and the rounding's add with carry, no shift (the product's high word).
constexpr uint32_t mulFracU(uint32_t a, uint32_t b) {
  return static_cast<uint32_t>((mulWideUnsigned(a, b) + (uint64_t{1} << 31)) >> 32);
}

/// a b / 2^32 rounded, for a in Q0.32 below 1/2 (so that it is a non-negative int32) and any
/// b in Q1.31: a b in Q1.31. One SMULL and the rounding's add with carry.
constexpr int32_t mulFracS(int32_t a, int32_t b) {
  return static_cast<int32_t>((mulWide(a, b) + (int64_t{1} << 31)) >> 32);
}

/// 2^f for a constant f in [0, 1) in double, compile-time only: the Taylor series of
/// e^(f ln 2) summed to the 30th term (truncation below 1e-30).
constexpr double constExp2(double f) {
  const double x = f * 0.693147180559945309417;
  double term = 1.0;
  double sum = 1.0;
  for (int k = 1; k <= 30; ++k) {
    term *= x / k;
    sum += term;
  }
  return sum;
}

/// Table of exp2FracQ32: frac[j] = (2^(j/128) - 1) in Q0.32, rounded to nearest. 512 B of flash.
struct Exp2Table {
  uint32_t frac[128];
};

constexpr Exp2Table makeExp2Table() {
  Exp2Table t{};
  for (int j = 0; j < 128; ++j) {
    t.frac[j] = static_cast<uint32_t>(constScaled(constExp2(j / 128.0) - 1.0, 32));
  }
  return t;
}

inline constexpr Exp2Table kExp2Table = makeExp2Table();
static_assert(kExp2Table.frac[0] == 0U && kExp2Table.frac[64] == 1779033704U,
              "exp2 table: 2^0 - 1 = 0, 2^(1/2) - 1 = 0.41421356237 (Q0.32)");

/// 2^f for f = fq / 2^32 in [0, 1), as Q32 in [2^32, 2^33). f = j/128 + t with j the top seven
/// bits and 0 <= t < 2^-7: 2^f = 2^(j/128) (1 + d), 2^(j/128) from a 128-entry table and
/// d = 2^t - 1 from its Taylor polynomial to t^3 (truncation < 4e-11) in 32-bit words
/// (t in Q(-7).39, coefficients in Q0.32): four 32x32 -> 64-bit products, none of 64 bits.
/// Error below 5e-10 relative (the table's rounding, the three Horner roundings and the last
/// product's, each at most half of 2^-32; measured 3.6e-10 by tests/fixed). The table's
/// 128 entries buy one Horner step fewer than 64 entries to t^4, with the same bound.
constexpr uint64_t exp2FracQ32(uint32_t fq) {
  const uint32_t j = fq >> 25;
  const uint32_t t = fq << 7;  // t in Q(-7).39: the low 25 bits of fq
  const auto mulT = [t](uint32_t q) {
    return static_cast<uint32_t>((mulWideUnsigned(t, q) + (uint64_t{1} << 38)) >> 39);
  };
  constexpr auto coef = [](int k) {  // ln(2)^k / k! in Q0.32: the Taylor coefficients of 2^t
    double c = 1.0;
    for (int i = 1; i <= k; ++i) c *= 0.693147180559945309417 / i;
    return static_cast<uint32_t>(constScaled(c, 32));
  };
  uint32_t q = coef(2) + mulT(coef(3));
  q = coef(1) + mulT(q);
  const uint32_t d = mulT(q);  // 2^t - 1 in Q0.32, below 2^25
  const uint32_t c = kExp2Table.frac[j];
  // 2^(j/128) (1 + d) = 1 + c + d + c d.
  return (uint64_t{1} << 32) + c + d + ((uint64_t{c} * d + (uint64_t{1} << 31)) >> 32);
}

/// ln(y) for 0.5 <= y <= 1 in double, compile-time only: 2 atanh(s), s = (y - 1) / (y + 1),
/// |s| <= 1/3, summed to s^61 (truncation below 1e-30).
constexpr double constLn(double y) {
  const double s = (y - 1.0) / (y + 1.0);
  const double s2 = s * s;
  double term = s;
  double sum = 0.0;
  for (int k = 1; k <= 61; k += 2) {
    sum += term / k;
    term *= s2;
  }
  return 2.0 * sum;
}

/// Table of log2Q32: the mantissa interval [1, 2) in 128 steps c_i = 1 + i/128. inv[i] is
/// 1/c_i in Q1.31 rounded up (so u * inv[i] >= 1 for u >= c_i), lg[i] = -log2(inv[i] / 2^31)
/// in Q0.32 rounded to nearest: the logarithm of the reciprocal actually used, so that the
/// rounding of inv[i] costs nothing. 1 KiB of flash.
struct Log2Table {
  uint32_t inv[128];
  uint32_t lg[128];
};

constexpr Log2Table makeLog2Table() {
  Log2Table t{};
  for (uint32_t i = 0; i < 128U; ++i) {
    const uint64_t c = 128U + i;  // c_i * 128
    const uint64_t inv = ((uint64_t{1} << 38) + c - 1U) / c;
    t.inv[i] = static_cast<uint32_t>(inv);
    const double y = static_cast<double>(inv) / 2147483648.0;  // in (0.5, 1]
    t.lg[i] = static_cast<uint32_t>(constScaled(-constLn(y) * 1.44269504088896340736, 32));
  }
  return t;
}

inline constexpr Log2Table kLog2Table = makeLog2Table();
static_assert(kLog2Table.inv[0] == (uint32_t{1} << 31) && kLog2Table.lg[0] == 0U,
              "log2 table: c_0 = 1 gives log2(2^k) exactly");

/// log2(m) for an integer m >= 1, as Q32 (integer part exact, 32 fraction bits).
/// The mantissa u in [1, 2) (normalised with one count-leading-zeros) is split as
/// u = c_i (1 + t) with c_i from a 128-entry table and 0 <= t < 2^-7; log2(1 + t) is
/// ln(1 + t) log2(e) with ln(1 + t) = t - t^2/2 + t^3/3 - t^4/4 (truncation < 6e-12) in
/// 32-bit fixed point (t in Q(-7).38, coefficients in Q1.31): only 32x32 -> 64-bit multiplies.
/// Error below 3e-10 (the table's rounding 1.2e-10 plus the final one); exact for m = 2^k.
constexpr int64_t log2Q32(uint32_t m) {
  const int k = 31 - __builtin_clz(m);
  const uint32_t x = m << (31 - k);  // u in Q1.31, [2^31, 2^32)
  const uint32_t i = (x >> 24) & 127U;
  const uint64_t p = mulWideUnsigned(x, kLog2Table.inv[i]);  // u / c_i in Q2.62, [2^62, 2^62 (1 + 2^-7))
  const uint32_t t = static_cast<uint32_t>((p - (uint64_t{1} << 62)) >> 24);  // t in Q(-7).38
  // Each step: a 32x32 -> 64-bit product of t (< 2^31) and a Q1.31 factor, rounded back.
  const auto mulT = [t](uint32_t q) {
    return static_cast<uint32_t>((uint64_t{t} * q + (uint64_t{1} << 37)) >> 38);
  };
  constexpr uint32_t kThird = static_cast<uint32_t>(constScaled(1.0 / 3.0, 31));
  const uint32_t q3 = kThird - mulT(uint32_t{1} << 29);      // 1/3 - t/4, Q1.31
  const uint32_t q2 = (uint32_t{1} << 30) - mulT(q3);         // 1/2 - t q3
  const uint32_t q1 = (uint32_t{1} << 31) - mulT(q2);         // 1 - t q2
  const uint32_t ln38 = static_cast<uint32_t>((uint64_t{t} * q1 + (uint64_t{1} << 30)) >> 31);
  constexpr uint32_t kLog2eQ31 = static_cast<uint32_t>(constScaled(1.44269504088896340736, 31));
  const uint64_t frac =
      uint64_t{kLog2Table.lg[i]} + ((mulWideUnsigned(ln38, kLog2eQ31) + (uint64_t{1} << 36)) >> 37);
  return static_cast<int64_t>(k) * (int64_t{1} << 32) + static_cast<int64_t>(frac);
}

/// round(v * log2(e)) in Q32 for v a raw Q.F value with |v| < 2^(F + 6).
template <int F>
constexpr int64_t mulLog2e(int64_t v) {
  constexpr int kS = 55 - F;  // log2(e) in Q(55-F): the product stays below 2^63
  constexpr int64_t kLog2e = static_cast<int64_t>(constScaled(1.44269504088896340736, kS));
  return Fixed<F>::roundShift(v * kLog2e, F + kS - 32);
}

/// 2^(y / 2^32) as a raw Q.F value, rounded to nearest, saturated to INT32_MAX, 0 below 0.5 LSB.
template <int F>
constexpr int32_t exp2ToRaw(int64_t y_q32) {
  // result = 2^frac * 2^e raw units, e = ip + F. The integer part ip is the high word, which
  // fits an int32 for every int64 y_q32: 32-bit compares, not 64-bit ones.
  const auto ip = static_cast<int32_t>(y_q32 >> 32);
  if (ip >= 31 - F) return INT32_MAX;
  if (ip <= -2 - F) return 0;
  const int32_t e = ip + F;
  const uint64_t m = exp2FracQ32(static_cast<uint32_t>(y_q32 & 0xFFFFFFFF));
  const int s = static_cast<int>(32 - e);  // in [2, 33]
  if (s == 2) {  // a result of 2^30 raw or more
    const uint64_t r = (m + 2U) >> 2;
    return r > uint64_t{INT32_MAX} ? INT32_MAX : static_cast<int32_t>(r);
  }
  // round(m / 2^s) on 32-bit words, the same value: with m = 4 q + b (b < 4),
  // floor((m + 2^(s-1)) / 2^s) = floor((q + 2^(s-3) + b/4) / 2^(s-2)), and b/4 < 1 cannot
  // carry the quotient past an integer. q < 2^31 and the sum < 2^32; the result < 2^31.
  // (A 64-bit shift by a variable amount is some 20 instructions on the M3, ten times a step.)
  const auto q = static_cast<uint32_t>(m >> 2);
  return static_cast<int32_t>((q + (uint32_t{1} << (s - 3))) >> (s - 2));
}

/// A coefficient c, |c| < 1, in Q1.31 rounded to nearest (compile-time use).
constexpr int32_t constQ31(double c) {
  return static_cast<int32_t>(c < 0.0 ? -static_cast<int64_t>(constScaled(-c, 31))
                                      : static_cast<int64_t>(constScaled(c, 31)));
}

/// tanhSmallRaw()'s polynomial P, top power first, in Q1.31 (computed once, at compile time:
/// tanhIdentityEnd() evaluates the polynomial thousands of times there).
struct TanhPolyQ31 {
  int32_t p[5];
};
inline constexpr TanhPolyQ31 kTanhQ31 = {{constQ31(-5.70498872745e-3), constQ31(2.06390887954e-2),
                                          constQ31(-5.37397155531e-2), constQ31(1.33314422036e-1),
                                          constQ31(-3.33332819422e-1)}};

/// tanh(a 2^-F) for a raw magnitude a below 0.625 (a < 5 2^(F-3)), F <= 20, as a raw Q.F
/// value, rounded: a + a z P(z) with z = a^2 and P of degree 4 (the Cephes tanhf coefficients,
/// relative error about 1e-8 there) in Q1.31, z in Q0.32, no division.
template <int F>
constexpr int32_t tanhSmallRaw(uint32_t a) {
  static_assert(F <= 20, "tanhSmallRaw: the polynomial's error is under 0.01 LSB up to F = 20 only");
  const auto a31 = static_cast<int32_t>(a << (31 - F));  // |x| in Q1.31, < 0.625
  // z = x^2 in Q0.32, below 0.391: a non-negative int32, so each Horner step is a product's
  // high word (mulFracS).
  const auto z = static_cast<int32_t>((mulWide(a31, a31) + (int64_t{1} << 29)) >> 30);
  int32_t p = kTanhQ31.p[0];
  p = kTanhQ31.p[1] + mulFracS(z, p);
  p = kTanhQ31.p[2] + mulFracS(z, p);
  p = kTanhQ31.p[3] + mulFracS(z, p);
  p = kTanhQ31.p[4] + mulFracS(z, p);
  const int32_t t31 = a31 + mulQ31(mulFracS(z, a31), p);  // tanh|x| in Q1.31, >= 0
  return static_cast<int32_t>((t31 + (int32_t{1} << (30 - F))) >> (31 - F));
}

/// The smallest raw magnitude a at which tanhSmallRaw<F>(a) differs from a: below it tanh
/// rounds to its argument (|x|^3 / 3 is under half an LSB; 1861, 0.0284, in Q16.16). Found at
/// compile time by evaluating the polynomial itself, so that a shortcut below it gives the
/// polynomial's bits by construction.
template <int F>
constexpr uint32_t tanhIdentityEnd() {
  uint32_t a = 0;
  while (a < (uint32_t{5} << (F - 3)) && tanhSmallRaw<F>(a) == static_cast<int32_t>(a)) ++a;
  return a;
}

constexpr uint32_t magnitude32(int32_t v) {
  return v < 0 ? 0U - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
}

struct SinCosQ31 {
  int64_t sin;  // Q1.31, in [-2^31, 2^31]
  int64_t cos;
};

/// The highest power of the Taylor series of sin (first = 1) or cos (first = 0) that Q.F needs
/// on |theta| <= pi/4: the first power left out, theta^(p+2) / (p+2)!, is below 2^-(F+6) (1/64
/// of an LSB) there. Q16.16: theta^9 for sin (the next term 1.8e-9), theta^8 for cos (2.5e-8).
/// Compile-time only.
constexpr int taylorTop(int frac_bits, int first) {
  constexpr double kQuarterPi = 0.785398163397448309616 * (1.0 + 1e-6);  // the reduction's margin
  const double limit = 1.0 / static_cast<double>(int64_t{1} << (frac_bits + 6));
  int p = first;
  double next = kQuarterPi * kQuarterPi;  // theta^(p+2) / (p+2)!, built up term by term
  if (first == 1) next = next * kQuarterPi / 6.0;
  else next = next / 2.0;
  while (next >= limit) {
    p += 2;
    next = next * kQuarterPi * kQuarterPi / ((p + 1) * (p + 2));
  }
  return p;
}

/// sin and cos of x = x_raw * 2^-F. Range reduction: the phase x / (2 pi) modulo 1 is formed
/// exactly in 64-bit modular arithmetic with 2^(64-F)/(2 pi) as the constant (error < 1e-9 rad
/// for any int32 input), then reduced to |theta| <= pi/4 around the nearest multiple of pi/2.
/// Taylor polynomials in Q1.31 to the power taylorTop() gives for F (Q16.16: theta^9 for sin,
/// theta^8 for cos; F = 28: theta^11 and theta^12): truncation below 2^-(F+6), each Horner step's
/// rounding 2^-32.
template <int F>
constexpr SinCosQ31 sinCos(int32_t x_raw) {
  constexpr uint64_t kTurnsPerRaw = constScaled(0.159154943091895335769, 64 - F);
  constexpr auto kPiQ29 = static_cast<int32_t>(constScaled(3.14159265358979323846, 29));
  const uint64_t prod = static_cast<uint64_t>(int64_t{x_raw}) * kTurnsPerRaw;  // mod 2^64
  const uint32_t phase = static_cast<uint32_t>((prod + (uint64_t{1} << 31)) >> 32);
  const uint32_t quadrant = ((phase + (uint32_t{1} << 29)) >> 30) & 3U;
  const int32_t r = static_cast<int32_t>(phase - (quadrant << 30));  // [-2^29, 2^29]
  // theta = r pi in Q1.31 (r is in 2^-32 turns), |theta| <= pi/4: every operand and partial
  // sum below is under 1 in magnitude, so the polynomials run on 32-bit words. u = theta^2 in
  // Q0.32 (below 0.62) makes each Horner step a product's high word (mulFracU).
  const auto th = static_cast<int32_t>((mulWide(r, kPiQ29) + (int64_t{1} << 28)) >> 29);
  const auto u = static_cast<uint32_t>((static_cast<uint64_t>(mulWide(th, th)) + (uint64_t{1} << 29)) >> 30);
  // theta - theta^3 g(u) and 1 - u h(u), g and h by Horner from the top power down (each
  // partial sum positive: 1/k! - u/(k+2)! > 0); the coefficients 1/k! are constants of the
  // unrolled loops.
  constexpr int kSinTop = taylorTop(F, 1);
  constexpr int kCosTop = taylorTop(F, 0);
  static_assert(kSinTop >= 3 && kSinTop <= 11 && kCosTop >= 2 && kCosTop <= 12,
                "sinCos: the Q1.31 factorials below are exact to 1/12!");
  constexpr InvFactorialsQ31 kInv = makeInvFactorialsQ31();
  auto g = static_cast<uint32_t>(kInv.v[kSinTop]);
  for (int k = kSinTop - 2; k >= 3; k -= 2) g = static_cast<uint32_t>(kInv.v[k]) - mulFracU(u, g);
  const int64_t s = th - mulQ31(th, static_cast<int32_t>(mulFracU(u, g)));
  auto h = static_cast<uint32_t>(kInv.v[kCosTop]);
  for (int k = kCosTop - 2; k >= 2; k -= 2) h = static_cast<uint32_t>(kInv.v[k]) - mulFracU(u, h);
  const int64_t c = (int64_t{1} << 31) - int64_t{mulFracU(u, h)};
  switch (quadrant) {
    case 0U: return {s, c};
    case 1U: return {c, -s};
    case 2U: return {-s, -c};
    default: return {-c, s};
  }
}

/// floor(sqrt(n)) and remainder, bit by bit (no division).
constexpr uint64_t isqrtRounded(uint64_t n) {
  uint64_t bit = uint64_t{1} << 62;
  while (bit > n) bit >>= 2;
  uint64_t rem = n;
  uint64_t root = 0;
  while (bit != 0) {
    if (rem >= root + bit) {
      rem -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return rem > root ? root + 1 : root;  // n - root^2 > root  <=>  n > (root + 1/2)^2
}

}  // namespace auv::fixed_detail
