// SPDX-License-Identifier: Apache-2.0
// Fixed<F> arithmetic: exactness, round-to-nearest (ties away from zero), saturation at every
// edge, division by zero, conversions. Oracles: exact integer / long double arithmetic.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "auv/core/fixed.hpp"
#include "fixed_test_support.hpp"

#include <CppUTest/TestHarness.h>

using auv::Fixed;
using auv::Q16_16;
using auv::Q3_28;
using Q = Q16_16;

static_assert(std::numeric_limits<long double>::digits >= 64,
              "the product oracle needs a 64-bit long double mantissa");

namespace {

constexpr int32_t kMax = INT32_MAX;
constexpr int32_t kMin = INT32_MIN;
constexpr int32_t kOne = 65536;

Q raw(int32_t r) { return Q::fromRaw(r); }

int32_t clampRaw(long double v) {
  if (v >= 2147483647.0L) return kMax;
  if (v <= -2147483648.0L) return kMin;
  return static_cast<int32_t>(v);
}

/// Exact product raw: round(a*b / 2^16) half away from zero, in long double (exact: |a*b| < 2^62).
int32_t productOracle(int32_t a, int32_t b) {
  const long double p = static_cast<long double>(a) * static_cast<long double>(b) / 65536.0L;
  return clampRaw(std::round(p));
}

/// Exact quotient raw: a * 2^16 / b with C++ truncating int64 division, then rounded half away.
int32_t quotientOracle(int32_t a, int32_t b) {
  const int64_t n = int64_t{a} * 65536;
  int64_t q = n / b;
  const int64_t r = n % b;
  const int64_t abs_r = r < 0 ? -r : r;
  const int64_t abs_b = b < 0 ? -int64_t{b} : int64_t{b};
  if (2 * abs_r >= abs_b) q += ((n < 0) != (b < 0)) ? -1 : 1;
  return clampRaw(static_cast<long double>(q));
}

}  // namespace

// Compile-time use: constants of the controller are folded, no double survives to run time.
static_assert(Q::fromDouble(0.6).raw() == 39322, "0.6 * 65536 = 39321.6 rounds up");
static_assert(Q::fromDouble(-0.6).raw() == -39322, "rounding is symmetric");
static_assert(Q::fromDouble(0.5 / 65536.0).raw() == 1, "a tie rounds away from zero");
static_assert(Q::fromDouble(-0.5 / 65536.0).raw() == -1, "a negative tie rounds away from zero");
static_assert(Q::fromDouble(1e300) == Q::max() && Q::fromDouble(-1e300) == Q::min(),
              "fromDouble saturates");
static_assert((Q(2) + Q(3)) == Q(5) && (Q(2) * Q(3)) == Q(6) && (Q(6) / Q(3)) == Q(2),
              "operators are constexpr");
static_assert(!std::is_convertible<double, Q>::value && !std::is_constructible<Q, double>::value,
              "no conversion from double other than fromDouble");
static_assert(!std::is_convertible<int, Q>::value, "the integer constructor is explicit");
static_assert(std::is_trivially_copyable<Q>::value && sizeof(Q) == 4, "a plain int32");

TEST_GROUP(FixedConversions){};

TEST(FixedConversions, IntegersAreExactInsideTheRangeAndSaturateOutside) {
  LONGS_EQUAL(0, Q(0).raw());
  LONGS_EQUAL(kOne, Q(1).raw());
  LONGS_EQUAL(-kOne, Q(-1).raw());
  LONGS_EQUAL(32767 * kOne, Q(32767).raw());
  LONGS_EQUAL(kMin, Q(-32768).raw());
  CHECK(Q(32768) == Q::max());
  CHECK(Q(-32769) == Q::min());
  CHECK(Q(40000L) == Q::max());
  CHECK(Q(4000000000U) == Q::max());
  CHECK(Q(INT64_MIN) == Q::min());
  CHECK(Q3_28(7) == Q3_28::fromRaw(7 << 28));
  CHECK(Q3_28(8) == Q3_28::max());
}

TEST(FixedConversions, FromDoubleRoundsToNearestAndSaturates) {
  auv_test::RawGen gen(1);
  for (int i = 0; i < 200000; ++i) {
    const int32_t r = gen.next();
    const double v = static_cast<double>(r) / 65536.0;
    LONGS_EQUAL(r, Q::fromDouble(v).raw());  // exact values round-trip
    CHECK_EQUAL(v, Q::fromRaw(r).toDouble());
  }
  LONGS_EQUAL(1, Q::fromDouble(0.6 / 65536.0).raw());
  LONGS_EQUAL(0, Q::fromDouble(0.4 / 65536.0).raw());
  LONGS_EQUAL(-1, Q::fromDouble(-0.6 / 65536.0).raw());
  CHECK(Q::fromDouble(32767.99999) == Q::max());
  CHECK(Q::fromDouble(32768.0) == Q::max());
  CHECK(Q::fromDouble(-32768.0) == Q::min());
  CHECK(Q::fromDouble(-40000.0) == Q::min());
  CHECK(Q::fromDouble(std::numeric_limits<double>::infinity()) == Q::max());
  CHECK(Q::fromDouble(-std::numeric_limits<double>::infinity()) == Q::min());
  CHECK(Q::fromDouble(std::numeric_limits<double>::quiet_NaN()) == Q(0));
  CHECK(Q::fromDouble(std::numeric_limits<double>::max()) == Q::max());
}

TEST(FixedConversions, BetweenFormatsRoundsAndSaturates) {
  CHECK(Q::fromFixed(Q3_28::fromDouble(0.00125)) == Q::fromDouble(0.00125));
  CHECK(Q3_28::fromFixed(Q(3)) == Q3_28(3));
  CHECK(Q3_28::fromFixed(Q(100)) == Q3_28::max());
  CHECK(Q3_28::fromFixed(Q(-100)) == Q3_28::min());
  LONGS_EQUAL(1, Q::fromFixed(Q3_28::fromRaw(1 << 11)).raw());   // exactly half an LSB: away
  LONGS_EQUAL(-1, Q::fromFixed(Q3_28::fromRaw(-(1 << 11))).raw());
  LONGS_EQUAL(0, Q::fromFixed(Q3_28::fromRaw((1 << 11) - 1)).raw());
}

TEST_GROUP(FixedAddSub){};

TEST(FixedAddSub, SumsAreExactInRangeAndSaturateAtBothEnds) {
  auv_test::RawGen gen(2);
  for (int i = 0; i < 500000; ++i) {
    const int32_t a = gen.next();
    const int32_t b = gen.next();
    LONGS_EQUAL(clampRaw(static_cast<long double>(a) + b), (raw(a) + raw(b)).raw());
    LONGS_EQUAL(clampRaw(static_cast<long double>(a) - b), (raw(a) - raw(b)).raw());
  }
  CHECK(Q::max() + Q::epsilon() == Q::max());
  CHECK(Q::max() + Q::max() == Q::max());
  CHECK(Q::min() - Q::epsilon() == Q::min());
  CHECK(Q::min() + Q::min() == Q::min());
  CHECK(Q::max() - Q::min() == Q::max());
  CHECK(Q::min() - Q::max() == Q::min());
  CHECK(Q(0) - Q::min() == Q::max());
  LONGS_EQUAL(-1, (Q::max() + Q::min()).raw());
  CHECK(Q::max() - Q::epsilon() + Q::epsilon() == Q::max());
}

TEST(FixedAddSub, CompoundAssignmentMatchesTheOperators) {
  Q x(5);
  x += Q(3);
  CHECK(x == Q(8));
  x -= Q(10);
  CHECK(x == Q(-2));
  x *= Q(-4);
  CHECK(x == Q(8));
  x /= Q(16);
  CHECK(x == Q::fromDouble(0.5));
  x = Q::max();
  x += Q(1);
  CHECK(x == Q::max());
}

TEST(FixedAddSub, WrappingVariantsAreModular) {
  CHECK(Q::addWrapping(Q::max(), Q::epsilon()) == Q::min());
  CHECK(Q::subWrapping(Q::min(), Q::epsilon()) == Q::max());
  CHECK(Q::addWrapping(Q(2), Q(3)) == Q(5));
  CHECK(Q::subWrapping(Q(2), Q(3)) == Q(-1));
}

TEST(FixedAddSub, NegationSaturatesOnlyAtTheMinimum) {
  CHECK(-Q::min() == Q::max());
  LONGS_EQUAL(kMin + 1, (-Q::max()).raw());
  CHECK(-Q(0) == Q(0));
  CHECK(-Q(3) == Q(-3));
  CHECK(auv::abs(Q::min()) == Q::max());
  CHECK(auv::abs(Q(-3)) == Q(3));
}

TEST_GROUP(FixedMul){};

TEST(FixedMul, ProductsAreRoundedToNearestAndSaturate) {
  auv_test::RawGen gen(3);
  for (int i = 0; i < 1000000; ++i) {
    const int32_t a = gen.next();
    const int32_t b = gen.next();
    LONGS_EQUAL(productOracle(a, b), (raw(a) * raw(b)).raw());
  }
}

TEST(FixedMul, TiesRoundAwayFromZeroSoThatNegationCommutes) {
  // 1 LSB * 0.5 is exactly half an LSB.
  LONGS_EQUAL(1, (raw(1) * raw(kOne / 2)).raw());
  LONGS_EQUAL(-1, (raw(-1) * raw(kOne / 2)).raw());
  LONGS_EQUAL(2, (raw(3) * raw(kOne / 2)).raw());   // 1.5 LSB -> 2
  LONGS_EQUAL(-2, (raw(-3) * raw(kOne / 2)).raw());
  LONGS_EQUAL(0, (raw(1) * raw(kOne / 2 - 1)).raw());  // just below the tie
  LONGS_EQUAL(0, (raw(-1) * raw(kOne / 2 - 1)).raw());
  auv_test::RawGen gen(4);
  for (int i = 0; i < 200000; ++i) {
    const Q a = raw(gen.next());
    const Q b = raw(gen.next());
    if (a == Q::min() || b == Q::min()) continue;
    const Q p = a * b;
    if (p.isSaturated()) continue;
    CHECK(-(a * b) == (-a) * b);
    CHECK(a * b == b * a);
  }
}

TEST(FixedMul, SaturatesAtEveryEdge) {
  CHECK(Q::max() * Q::max() == Q::max());
  CHECK(Q::min() * Q::min() == Q::max());
  CHECK(Q::min() * Q::max() == Q::min());
  CHECK(Q::max() * Q(-1) == -Q::max());
  CHECK(Q::min() * Q(-1) == Q::max());
  CHECK(Q::min() * Q(1) == Q::min());
  CHECK(Q(181) * Q(181) == Q(32761));
  CHECK(Q(182) * Q(182) == Q::max());
  CHECK(Q(-182) * Q(182) == Q::min());
  CHECK(Q(-128) * Q(256) == Q::min());  // exactly -32768 is representable
  CHECK(Q(128) * Q(256) == Q::max());   // +32768 is not
  CHECK(Q::max() * Q(0) == Q(0));
  CHECK(Q::epsilon() * Q::epsilon() == Q(0));
}

TEST(FixedMul, MixedFormatProductKeepsTheCoefficientPrecision) {
  // h^2/2 with h = 0.05: 82 LSB in Q16.16 (0.1 % off), 335544 LSB in Q3.28.
  constexpr double kHalfH2 = 0.05 * 0.05 / 2.0;
  constexpr Q3_28 kC = Q3_28::fromDouble(kHalfH2);
  auv_test::MaxErr mixed;
  auv_test::MaxErr plain;
  for (int32_t r = -100 * kOne; r <= 100 * kOne; r += 997) {
    const double exact = static_cast<double>(r) / 65536.0 * kHalfH2;
    mixed.add(std::fabs(auv::mulMixed(raw(r), kC).toDouble() - exact) * 65536.0, r / 65536.0);
    plain.add(std::fabs((raw(r) * Q::fromDouble(kHalfH2)).toDouble() - exact) * 65536.0,
              r / 65536.0);
  }
  mixed.print("mulMixed(x, Q3.28 h^2/2), |x|<=100 vs exact");
  plain.print("x * Q16.16 h^2/2, |x|<=100 vs exact");
  CHECK(mixed.lsb <= 0.51);  // 0.5 rounding + |x| * 2^-29 coefficient error
  CHECK(plain.lsb > 5.0);    // the reason mulMixed exists
  CHECK(auv::mulMixed(Q::max(), Q3_28(4)) == Q::max());
  CHECK(auv::mulMixed(Q::min(), Q3_28(4)) == Q::min());
}

TEST_GROUP(FixedDiv){};

TEST(FixedDiv, QuotientsAreRoundedToNearestAndSaturate) {
  auv_test::RawGen gen(5);
  for (int i = 0; i < 1000000; ++i) {
    const int32_t a = gen.next();
    const int32_t b = gen.next();
    if (b == 0) continue;
    LONGS_EQUAL(quotientOracle(a, b), (raw(a) / raw(b)).raw());
  }
  LONGS_EQUAL(1, (raw(1) / Q(2)).raw());   // half an LSB: away from zero
  LONGS_EQUAL(-1, (raw(-1) / Q(2)).raw());
  LONGS_EQUAL(-1, (raw(1) / Q(-2)).raw());
  LONGS_EQUAL(0, (raw(1) / Q(3)).raw());
  CHECK(Q(1) / Q(3) == Q::fromDouble(1.0 / 3.0));
}

TEST(FixedDiv, SaturatesAtEveryEdge) {
  CHECK(Q::min() / Q(-1) == Q::max());
  CHECK(Q::min() / Q(1) == Q::min());
  CHECK(Q::max() / Q(-1) == -Q::max());
  CHECK(Q(1) / Q::epsilon() == Q::max());
  CHECK(Q(-1) / Q::epsilon() == Q::min());
  CHECK(Q(1) / -Q::epsilon() == Q::min());
  CHECK(Q(-1) / -Q::epsilon() == Q::max());
  CHECK(Q(-16384) / Q::fromDouble(0.5) == Q::min());  // exactly -32768
  CHECK(Q(16384) / Q::fromDouble(0.5) == Q::max());   // +32768 does not fit
  CHECK(Q::epsilon() / Q::max() == Q(0));
}

TEST(FixedDiv, DivisionByZeroSaturatesBySignOfTheDividend) {
  CHECK(Q(1) / Q(0) == Q::max());
  CHECK(Q::epsilon() / Q(0) == Q::max());
  CHECK(Q(-1) / Q(0) == Q::min());
  CHECK(Q::min() / Q(0) == Q::min());
  CHECK(Q(0) / Q(0) == Q(0));
}

// The wide division (tanh's quotient) against the compiler's 64-bit division: every divisor
// width from 33 to 64 bits, the edges of each, and dividends of every width.
TEST(FixedDiv, WideDivisionIsExactForEveryDivisorWidth) {
  using auv::fixed_detail::divideWide;
  std::mt19937_64 rng(7);
  const uint64_t kMax = ~uint64_t{0};
  for (int vbits = 33; vbits <= 64; ++vbits) {
    const uint64_t lo = uint64_t{1} << (vbits - 1);
    const uint64_t hi = vbits == 64 ? kMax : (uint64_t{1} << vbits) - 1U;
    const uint64_t divisors[] = {lo, lo + 1U, hi - 1U, hi};
    for (const uint64_t v : divisors) {
      const uint64_t dividends[] = {0U, 1U, v - 1U, v, v + 1U, kMax, kMax - v, (kMax / v) * v,
                                    (kMax / v) * v - 1U};
      for (const uint64_t u : dividends) CHECK_TRUE(divideWide(u, v) == u / v);
    }
    for (int i = 0; i < 20000; ++i) {
      const uint64_t v = lo | (rng() & (hi - lo));
      const uint64_t u = rng() >> (rng() % 64U);
      CHECK_TRUE(divideWide(u, v) == u / v);
      const uint64_t q = u / v;  // an exact multiple and the one below it
      if (q != 0U) {
        CHECK_TRUE(divideWide(q * v, v) == q);
        CHECK_TRUE(divideWide(q * v - 1U, v) == q - 1U);
      }
    }
  }
}

TEST_GROUP(FixedCompare){};

TEST(FixedCompare, ComparisonsFollowTheRawOrder) {
  auv_test::RawGen gen(6);
  for (int i = 0; i < 100000; ++i) {
    const int32_t a = gen.next();
    const int32_t b = gen.next();
    CHECK_EQUAL(a < b, raw(a) < raw(b));
    CHECK_EQUAL(a <= b, raw(a) <= raw(b));
    CHECK_EQUAL(a > b, raw(a) > raw(b));
    CHECK_EQUAL(a >= b, raw(a) >= raw(b));
    CHECK_EQUAL(a == b, raw(a) == raw(b));
    CHECK_EQUAL(a != b, raw(a) != raw(b));
  }
  CHECK(Q::max().isSaturated());
  CHECK(Q::min().isSaturated());
  CHECK(!Q(0).isSaturated());
  CHECK(Q() == Q(0));
}

namespace {
// The 64-bit definitions of the three step operations, as the header states them.
template <int F>
void checkAgainstWideArithmetic(std::int32_t a, std::int32_t b) {
  using X = Fixed<F>;
  const X x = X::fromRaw(a), y = X::fromRaw(b);
  LONGS_EQUAL(X::saturate(std::int64_t{a} + b), (x + y).raw());
  LONGS_EQUAL(X::saturate(std::int64_t{a} - b), (x - y).raw());
  LONGS_EQUAL(X::saturate(X::roundShift(std::int64_t{a} * b, F)), (x * y).raw());
  // A product with a coefficient of another format (Q3.28, and Q.F with itself) rounds and
  // saturates the same way on the words (Fixed::fromScaled).
  LONGS_EQUAL(X::saturate(X::roundShift(std::int64_t{a} * b, 28)), auv::mulMixed(x, Fixed<28>::fromRaw(b)).raw());
  LONGS_EQUAL(X::saturate(X::roundShift(std::int64_t{a} * b, 12)), auv::mulMixed(x, Fixed<12>::fromRaw(b)).raw());
  LONGS_EQUAL(X::saturate(X::roundShift(std::int64_t{a} * b, 1)), auv::mulMixed(x, Fixed<1>::fromRaw(b)).raw());
  LONGS_EQUAL(X::saturate(X::roundShift(std::int64_t{a} * b, 32)), X::template fromScaled<32>(std::int64_t{a} * b).raw());
}

template <int F>
void sweepAgainstWideArithmetic() {
  const std::int32_t edges[] = {0, 1, -1, 2, -2, INT32_MAX, INT32_MIN, INT32_MAX - 1, INT32_MIN + 1,
                                1 << 15, -(1 << 15), (1 << 15) + 1, -(1 << 15) - 1, 1 << 16, -(1 << 16),
                                46341, -46341, 1 << 30, -(1 << 30), 3 << 14, -(3 << 14)};
  for (std::int32_t a : edges)
    for (std::int32_t b : edges) checkAgainstWideArithmetic<F>(a, b);
  std::uint32_t s = 0x9E3779B9u;  // xorshift32: a fixed, reproducible sequence
  for (int i = 0; i < 200000; ++i) {
    s ^= s << 13; s ^= s >> 17; s ^= s << 5;
    const std::uint32_t t = s * 2654435761u;
    // Magnitudes spread over every scale: shift the random words right by a random amount.
    const auto a = static_cast<std::int32_t>(s) >> (t & 31u);
    const auto b = static_cast<std::int32_t>(t) >> ((s >> 5) & 31u);
    checkAgainstWideArithmetic<F>(a, b);
  }
}
}  // namespace

// operator+, operator- and operator* work on 32-bit words and the product's two words; they
// give the 64-bit definition's raw value for every pair, the saturating edges included.
TEST(FixedMul, TheWordArithmeticEqualsTheWideDefinitionForEveryFormat) {
  sweepAgainstWideArithmetic<1>();
  sweepAgainstWideArithmetic<16>();
  sweepAgainstWideArithmetic<28>();
  sweepAgainstWideArithmetic<30>();
}
