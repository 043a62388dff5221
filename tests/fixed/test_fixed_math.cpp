// SPDX-License-Identifier: Apache-2.0
// Math<Fixed<F>> against the double-precision functions of <cmath> on dense grids, with the
// bounds stated in fixed_math.hpp. Every reference is evaluated at the exact input value
// (x.toDouble()), so the bound is the function's own error, rounding included.
#include <cmath>
#include <cstdint>

#include "auv/core/fixed_math.hpp"
#include "contract_probe.hpp"
#include "fixed_test_support.hpp"

#include <CppUTest/TestHarness.h>

using auv::Fixed;
using auv::Q16_16;
using Q = Q16_16;
using M = auv::Math<Q>;

namespace {

constexpr double kLsb = 1.0 / 65536.0;
constexpr int32_t kOne = 65536;

double val(int32_t r) { return static_cast<double>(r) * kLsb; }
/// A double reference clipped to the format's range, as the saturating function must return.
double clipToQ(double v) {
  const double hi = Q::max().toDouble();
  const double lo = Q::min().toDouble();
  return v > hi ? hi : (v < lo ? lo : v);
}
double errLsb(Q got, double ref) { return std::fabs(got.toDouble() - ref) / kLsb; }

/// Calls fn(raw) for raw in [lo, hi] with the given step.
template <class Fn>
void sweep(int64_t lo, int64_t hi, int64_t step, Fn fn) {
  for (int64_t r = lo; r <= hi; r += step) fn(static_cast<int32_t>(r));
}

}  // namespace

TEST_GROUP(FixedQ31){};

// The Q1.31 product under every polynomial rounds to nearest (ties up), not towards -infinity:
// a truncating product biases every sin/cos/tanh term by half an internal LSB, which the
// Q16.16 results round away. Seen here at the products' last bit.
TEST(FixedQ31, ProductRoundsToNearest) {
  const int64_t half = int64_t{1} << 30;  // 0.5 in Q1.31
  LONGS_EQUAL(2, auv::fixed_detail::mulQ31(3, half));    // 1.5 -> 2
  LONGS_EQUAL(-1, auv::fixed_detail::mulQ31(-3, half));  // -1.5 -> -1
  LONGS_EQUAL(1, auv::fixed_detail::mulQ31(1, half));    // 0.5 -> 1
  LONGS_EQUAL(0, auv::fixed_detail::mulQ31(1, half - 1));
}

// The Q0.32-by-Q1.31 products of the Horner steps (the product's high word) round to nearest
// too, unsigned and signed.
TEST(FixedQ31, FractionProductsRoundToNearest) {
  const uint32_t half32 = uint32_t{1} << 31;  // 0.5 in Q0.32
  LONGS_EQUAL(2, auv::fixed_detail::mulFracU(half32, 3));      // 1.5 -> 2
  LONGS_EQUAL(1, auv::fixed_detail::mulFracU(half32, 1));      // 0.5 -> 1
  LONGS_EQUAL(0, auv::fixed_detail::mulFracU(half32 - 1, 1));  // just below 0.5 -> 0
  LONGS_EQUAL(0x7FFFFFFF, auv::fixed_detail::mulFracU(0xFFFFFFFFU, 0x7FFFFFFF));  // 2^31 - 1.5 -> 2^31 - 1
  const int32_t quarter = int32_t{1} << 30;                    // 0.25 in Q0.32
  LONGS_EQUAL(1, auv::fixed_detail::mulFracS(quarter, 2));     // 0.5 -> 1
  LONGS_EQUAL(0, auv::fixed_detail::mulFracS(quarter, -2));    // -0.5 -> 0 (half up)
  LONGS_EQUAL(-1, auv::fixed_detail::mulFracS(quarter, -3));   // -0.75 -> -1
  LONGS_EQUAL(1, auv::fixed_detail::mulFracS(quarter, 3));     // 0.75 -> 1
}

TEST_GROUP(FixedSinCos){};

TEST(FixedSinCos, WithinOneLsbForEveryInputOfOneTurn) {
  auv_test::MaxErr es;
  auv_test::MaxErr ec;
  const int64_t turn = static_cast<int64_t>(2.0 * M_PI * kOne) + 2;
  sweep(-turn, turn, 1, [&](int32_t r) {
    es.add(errLsb(M::sin(Q::fromRaw(r)), std::sin(val(r))), val(r));
    ec.add(errLsb(M::cos(Q::fromRaw(r)), std::cos(val(r))), val(r));
  });
  es.print("sin, every input in [-2pi, 2pi]");
  ec.print("cos, every input in [-2pi, 2pi]");
  CHECK(es.lsb <= 1.0);
  CHECK(ec.lsb <= 1.0);
}

TEST(FixedSinCos, WithinOneLsbUpToHundredRadiansAndOverTheWholeRange) {
  auv_test::MaxErr es;
  auv_test::MaxErr ec;
  sweep(-100 * kOne, 100 * kOne, 7, [&](int32_t r) {
    es.add(errLsb(M::sin(Q::fromRaw(r)), std::sin(val(r))), val(r));
    ec.add(errLsb(M::cos(Q::fromRaw(r)), std::cos(val(r))), val(r));
  });
  es.print("sin, |x| <= 100 rad, every 7th input");
  ec.print("cos, |x| <= 100 rad, every 7th input");
  auv_test::MaxErr ew;
  sweep(INT32_MIN, INT32_MAX, 4099, [&](int32_t r) {
    ew.add(errLsb(M::sin(Q::fromRaw(r)), std::sin(val(r))), val(r));
    ew.add(errLsb(M::cos(Q::fromRaw(r)), std::cos(val(r))), val(r));
  });
  ew.print("sin and cos, whole range +-32768 rad, every 4099th");
  CHECK(es.lsb <= 1.0);
  CHECK(ec.lsb <= 1.0);
  CHECK(ew.lsb <= 1.0);
  CHECK(M::sin(Q::max()).raw() == Q::fromDouble(std::sin(Q::max().toDouble())).raw() ||
        errLsb(M::sin(Q::max()), std::sin(Q::max().toDouble())) <= 1.0);
}

TEST(FixedSinCos, SinCosIsBitIdenticalToTwoCalls) {
  auto check = [](int32_t r) {
    Q s, c;
    M::sinCos(Q::fromRaw(r), s, c);
    CHECK(s == M::sin(Q::fromRaw(r)));
    CHECK(c == M::cos(Q::fromRaw(r)));
  };
  sweep(-7 * kOne, 7 * kOne, 1, check);
  sweep(INT32_MIN, INT32_MAX, 4099, check);
  check(INT32_MAX);
}

TEST(FixedSinCos, ExactValuesAtZeroAndPythagoreanIdentity) {
  CHECK(M::sin(Q(0)) == Q(0));
  CHECK(M::cos(Q(0)) == Q(1));
  auv_test::RawGen gen(11);
  for (int i = 0; i < 100000; ++i) {
    const Q x = Q::fromRaw(gen.next());
    const Q s = M::sin(x);
    const Q c = M::cos(x);
    // Each of s, c is within 1 LSB: s^2 + c^2 is within 2 (|s| + |c|) + rounding LSB of 1.
    CHECK(std::fabs((s * s + c * c).toDouble() - 1.0) <= 4.0 * kLsb);
  }
}

TEST_GROUP(FixedTanh){};

TEST(FixedTanh, WithinOneLsbAndSaturatesToPlusMinusOne) {
  auv_test::MaxErr e;
  sweep(-12 * kOne, 12 * kOne, 1, [&](int32_t r) {
    e.add(errLsb(M::tanh(Q::fromRaw(r)), std::tanh(val(r))), val(r));
  });
  e.print("tanh, every input in [-12, 12]");
  auv_test::MaxErr ew;
  sweep(INT32_MIN, INT32_MAX, 65537, [&](int32_t r) {
    ew.add(errLsb(M::tanh(Q::fromRaw(r)), std::tanh(val(r))), val(r));
  });
  ew.print("tanh, whole range");
  CHECK(e.lsb <= 1.0);
  CHECK(ew.lsb <= 1.0);
  CHECK(M::tanh(Q(0)) == Q(0));
  CHECK(M::tanh(Q(9)) == Q(1));
  CHECK(M::tanh(Q(-9)) == Q(-1));
  CHECK(M::tanh(Q::max()) == Q(1));
  CHECK(M::tanh(Q::min()) == Q(-1));
  CHECK(M::tanh(-Q::fromDouble(0.3)) == -M::tanh(Q::fromDouble(0.3)));
}

// Below the polynomial's identity end tanh returns x itself; the polynomial would give the same
// bits there (tanhIdentityEnd() is found by evaluating it), and above it tanh is the
// polynomial up to 0.625. Every input of |x| < 0.625, both signs, in Q16.16 and Q12.20.
template <int F>
void checkTanhIsItsPolynomial() {
  using QF = Fixed<F>;
  constexpr uint32_t end = auv::fixed_detail::tanhIdentityEnd<F>();
  CHECK(end > (uint32_t{1} << (F - 8)));  // above 1/256: the shortcut is not empty
  long differs = 0;
  for (uint32_t a = 0; a < (uint32_t{5} << (F - 3)); ++a) {
    const int32_t poly = auv::fixed_detail::tanhSmallRaw<F>(a);
    if (a < end) CHECK(poly == static_cast<int32_t>(a));
    if (poly != static_cast<int32_t>(a)) ++differs;
    const int32_t r = static_cast<int32_t>(a);
    if (auv::Math<QF>::tanh(QF::fromRaw(r)).raw() != poly || auv::Math<QF>::tanh(QF::fromRaw(-r)).raw() != -poly) {
      FAIL(StringFromFormat("F = %d, raw %d: tanh %d, polynomial %d", F, static_cast<int>(r),
                            static_cast<int>(auv::Math<QF>::tanh(QF::fromRaw(r)).raw()),
                            static_cast<int>(poly)).asCharString());
    }
  }
  CHECK(differs > 0);
  CHECK(auv::fixed_detail::tanhSmallRaw<F>(end) != static_cast<int32_t>(end));
}

TEST(FixedTanh, ReturnsItsArgumentExactlyWhereThePolynomialRoundsToIt) {
  CHECK_EQUAL(1861U, auv::fixed_detail::tanhIdentityEnd<16>());  // 0.0284, as the header says
  checkTanhIsItsPolynomial<16>();
  checkTanhIsItsPolynomial<20>();
}

TEST_GROUP(FixedExp){};

TEST(FixedExp, WithinStatedBoundAndSaturates) {
  // Stated: |err| <= 1 LSB + 2e-9 e^x below the saturation point.
  auv_test::MaxErr e;
  auv_test::MaxErr rel;
  sweep(-12 * kOne, 11 * kOne, 1, [&](int32_t r) {
    const double ref = std::exp(val(r));
    const double clipped = clipToQ(ref);
    const double err = errLsb(M::exp(Q::fromRaw(r)), clipped);
    e.add(err, val(r));
    rel.add((err - 0.5) * kLsb / clipped, val(r));
    CHECK(err <= 1.0 + 2e-9 * clipped / kLsb);
  });
  e.print("exp, every input in [-12, 11] (absolute)");
  std::printf("\n  [measured] exp: max (err - 0.5 LSB) / e^x = %.3g", rel.lsb);
  CHECK(M::exp(Q(0)) == Q(1));
  CHECK(M::exp(Q(11)) == Q::max());
  CHECK(M::exp(Q::max()) == Q::max());
  CHECK(M::exp(Q(-12)) == Q(0));
  CHECK(M::exp(Q::min()) == Q(0));
  // The observer's start-up constant beta = e^-0.75 (w0 = 15, h = 0.05), at compile time.
  constexpr Q kBeta = M::exp(M::fromDouble(-0.75));
  CHECK(errLsb(kBeta, std::exp(M::fromDouble(-0.75).toDouble())) <= 1.0);
}

// The Q32 kernel under exp, tanh and signedPow against 2^f in long double, on every 4093rd
// fraction of [0, 1) and both ends of each of the table's 128 intervals (t = 0 and t's largest
// value): its stated relative bound (fixed_kernels.hpp), which signedPow's and exp's relative
// terms inherit.
TEST(FixedExp, Exp2FractionWithinItsRelativeBound) {
  auv_test::MaxErr rel;  // relative error, not LSB, as exp's relative term above
  const auto check = [&rel](uint32_t fq) {
    const long double f = static_cast<long double>(fq) / 4294967296.0L;
    const long double exact = std::exp2(f);
    const long double got = static_cast<long double>(auv::fixed_detail::exp2FracQ32(fq)) / 4294967296.0L;
    rel.add(static_cast<double>(std::fabs(got - exact) / exact), static_cast<double>(f));
  };
  for (uint64_t fq = 0; fq <= 0xFFFFFFFFULL; fq += 4093U) check(static_cast<uint32_t>(fq));
  for (uint32_t j = 0; j < 128U; ++j) {
    check(j << 25);                 // the interval's first fraction: the table's value alone
    check((j << 25) | 0x1FFFFFFU);  // its last: the polynomial's largest t
  }
  std::printf("\n  [measured] exp2FracQ32: max relative error %.3g at f = %.6f", rel.lsb, rel.at);
  CHECK(rel.lsb <= 5e-10);
}

namespace {
/// exp2ToRaw's definition on 64-bit words: round(2^frac 2^(e + F) ) from the Q32 mantissa.
template <int F>
int32_t exp2ToRawReference(int64_t y_q32) {
  const int64_t e = (y_q32 >> 32) + F;
  if (e >= 31) return INT32_MAX;
  if (e <= -2) return 0;
  const uint64_t m = auv::fixed_detail::exp2FracQ32(static_cast<uint32_t>(y_q32 & 0xFFFFFFFF));
  const int s = static_cast<int>(32 - e);
  const uint64_t r = (m + (uint64_t{1} << (s - 1))) >> s;
  return r > uint64_t{INT32_MAX} ? INT32_MAX : static_cast<int32_t>(r);
}

/// Every integer part that reaches the rounding, and 4099 fractions for each (both ends too).
template <int F>
void checkExp2ToRaw() {
  for (int64_t ip = -F - 3; ip <= 31 - F; ++ip) {
    for (int64_t k = 0; k <= 4099; ++k) {
      const uint64_t frac = k == 4099 ? 0xFFFFFFFFULL : (static_cast<uint64_t>(k) * 1048573U) & 0xFFFFFFFFULL;
      const int64_t y = ip * (int64_t{1} << 32) + static_cast<int64_t>(frac);
      LONGS_EQUAL(exp2ToRawReference<F>(y), auv::fixed_detail::exp2ToRaw<F>(y));
    }
  }
  // The ends of the int64 range saturate, with no overflow on the way.
  LONGS_EQUAL(INT32_MAX, auv::fixed_detail::exp2ToRaw<F>(INT64_MAX));
  LONGS_EQUAL(0, auv::fixed_detail::exp2ToRaw<F>(INT64_MIN));
}
}  // namespace

// exp2ToRaw() rounds the Q32 mantissa on 32-bit words (no 64-bit shift by a variable amount):
// the same raw value as the 64-bit rounding, for every exponent the result can have.
TEST(FixedExp, Exp2ToRawRoundsAsThe64BitQuotient) {
  checkExp2ToRaw<16>();
  checkExp2ToRaw<8>();
  checkExp2ToRaw<20>();
  checkExp2ToRaw<28>();
}

TEST_GROUP(FixedSqrt){};

TEST(FixedSqrt, IsCorrectlyRounded) {
  auto check = [](int32_t r) {
    const double n = static_cast<double>(r) * 65536.0;  // exact, < 2^47
    // The double square root of an integer below 2^47 is never within its rounding error of a
    // half-integer, so llround() gives the correctly rounded integer root.
    LONGS_EQUAL(static_cast<long>(std::llround(std::sqrt(n))), M::sqrt(Q::fromRaw(r)).raw());
  };
  sweep(0, 1 << 21, 1, check);
  sweep(1 << 21, INT32_MAX, 257, check);
  check(INT32_MAX);
  CHECK(M::sqrt(Q(-1)) == Q(0));
  CHECK(M::sqrt(Q::min()) == Q(0));
  CHECK(M::sqrt(Q(0)) == Q(0));
  CHECK(M::sqrt(Q(9)) == Q(3));
}

TEST_GROUP(FixedLog2){};

TEST(FixedLog2, WithinOneLsb) {
  auv_test::MaxErr e;
  auto check = [&](int32_t r) {
    e.add(errLsb(M::log2(Q::fromRaw(r)), std::log2(val(r))), val(r));
  };
  sweep(1, 1 << 20, 1, check);
  sweep(1 << 20, INT32_MAX, 1021, check);
  e.print("log2, every input in (0, 16], every 1021st above");
  CHECK(e.lsb <= 1.0);
  CHECK(M::log2(Q(1)) == Q(0));
  CHECK(M::log2(Q(1024)) == Q(10));
  CHECK(M::log2(Q::epsilon()) == Q(-16));
  CHECK(M::log2(Q(0)) == Q::min());
  CHECK(M::log2(Q(-3)) == Q::min());
}

TEST_GROUP(FixedSignedPow){};

namespace {
// The NTSM exponents of docs/design.md section 4 (lambda and 2 - lambda) and the ends of (0, 2).
const double kExponents[] = {15.0 / 13.0, 2.0 - 15.0 / 13.0, 13.0 / 11.0, 2.0 - 13.0 / 11.0,
                             11.0 / 9.0,  2.0 - 11.0 / 9.0,  17.0 / 15.0, 2.0 - 17.0 / 15.0,
                             0.01,        0.5,               1.0,         1.5,
                             1.99};

double signedPowRef(double x, double a) {
  const double m = std::pow(std::fabs(x), a);
  return clipToQ(x < 0.0 ? -m : m);
}
}  // namespace

TEST(FixedSignedPow, WithinStatedBoundForTheNtsmExponents) {
  // Stated: |err| <= 1 LSB + 2e-9 |x|^a, for 0 < a < 2.
  auv_test::MaxErr small_range;
  auv_test::MaxErr whole;
  double rel_excess = 0.0;
  for (const double a_d : kExponents) {
    const Q a = Q::fromDouble(a_d);
    const double a_q = a.toDouble();  // the exponent the function really gets
    auto check = [&](int32_t r, auv_test::MaxErr& e) {
      const double ref = signedPowRef(val(r), a_q);
      const double err = errLsb(M::signedPow(Q::fromRaw(r), a), ref);
      e.add(err, val(r));
      const double excess = (err - 0.5) * kLsb / std::fabs(ref);
      if (ref != 0.0 && excess > rel_excess) rel_excess = excess;
      CHECK(err <= 1.0 + 2e-9 * std::fabs(ref) / kLsb);
    };
    sweep(-20 * kOne, 20 * kOne, 3, [&](int32_t r) { check(r, small_range); });
    sweep(INT32_MIN + 1, INT32_MAX, 65521, [&](int32_t r) { check(r, whole); });
  }
  small_range.print("signedPow, 13 exponents, |x| <= 20, every 3rd input");
  whole.print("signedPow, 13 exponents, whole range, every 65521st");
  std::printf("\n  [measured] signedPow: max (err - 0.5 LSB) / |x|^a = %.3g", rel_excess);
  CHECK(small_range.lsb <= 1.0);
}

TEST(FixedSignedPow, IsExactlyZeroAtZeroAndOddInX) {
  for (const double a_d : kExponents) {
    const Q a = Q::fromDouble(a_d);
    CHECK(M::signedPow(Q(0), a) == Q(0));
    CHECK(M::signedPow(Q(1), a) == Q(1));
    CHECK(M::signedPow(Q(-1), a) == Q(-1));
  }
  const Q lambda = Q::fromDouble(15.0 / 13.0);
  // One LSB to the power 15/13 is 0.18 LSB: it rounds to 0, no logarithm of 0 anywhere.
  CHECK(M::signedPow(Q::epsilon(), lambda) == Q(0));
  CHECK(M::signedPow(-Q::epsilon(), lambda) == Q(0));
  auv_test::RawGen gen(12);
  for (int i = 0; i < 100000; ++i) {
    const Q x = Q::fromRaw(gen.next());
    if (x == Q::min()) continue;
    CHECK(M::signedPow(-x, lambda) == -M::signedPow(x, lambda));
  }
}

TEST(FixedSignedPow, SaturatesForLargeResults) {
  CHECK(M::signedPow(Q(30000), Q::fromDouble(1.99)) == Q::max());
  CHECK(M::signedPow(Q(-30000), Q::fromDouble(1.99)) == -Q::max());
  CHECK(M::signedPow(Q::min(), Q(1)) == -Q::max());
  // a outside (0, 2) is still defined: x^0 = 1, x^-1 = 1/x.
  CHECK(M::signedPow(Q(5), Q(0)) == Q(1));
  CHECK(std::fabs(M::signedPow(Q(4), Q(-1)).toDouble() - 0.25) <= kLsb);
}

// Negative exponents are defined too (the header states no bound for them): x^-1 and x^-0.5
// follow 1/x and 1/sqrt(x) within the positive exponents' bound, on |x| in [1/4, 100].
TEST(FixedSignedPow, NegativeExponentsFollowThePower) {
  auv_test::MaxErr e;
  for (const double a_d : {-1.0, -0.5, -15.0 / 13.0}) {
    const Q a = Q::fromDouble(a_d);
    sweep(kOne / 4, 100 * kOne, 13, [&](int32_t r) {
      const double ref = std::pow(val(r), a.toDouble());
      const double err = errLsb(M::signedPow(Q::fromRaw(r), a), ref);
      e.add(err, val(r));
      CHECK(err <= 1.0 + 2e-9 * ref / kLsb);
      CHECK(M::signedPow(Q::fromRaw(-r), a) == -M::signedPow(Q::fromRaw(r), a));
    });
  }
  e.print("signedPow, a = -1, -0.5, -15/13, |x| in [1/4, 100]");
}

TEST(FixedSignedPow, PairIsBitIdenticalToTwoCalls) {
  // The NTSM law takes sgn(x)|x|^lambda and sgn(x)|x|^(2 - lambda) from one signedPowPair.
  for (const double a_d : kExponents) {
    const Q a = Q::fromDouble(a_d);
    const Q b = Q(2) - a;
    auto check = [&](int32_t r) {
      Q xa, xb;
      M::signedPowPair(Q::fromRaw(r), a, b, xa, xb);
      CHECK(xa == M::signedPow(Q::fromRaw(r), a));
      CHECK(xb == M::signedPow(Q::fromRaw(r), b));
    };
    sweep(-20 * kOne, 20 * kOne, 7, check);
    sweep(INT32_MIN, INT32_MAX, 65521, check);
    check(0);
    check(INT32_MIN);
    check(INT32_MAX);
  }
}

// signedPowComplement derives the exponent of |x|^(2 - a) from the one of |x|^a: the same bits
// as signedPow(x, 2 - a), ties of a log2|x|'s rounding included. Every 127th exponent in (0, 2)
// meets some of those ties on the sweep below; a outside (0, 2) takes signedPowPair.
TEST(FixedSignedPow, ComplementIsBitIdenticalToTwoCalls) {
  auto check = [&](int32_t r, Q a) {
    Q xa, xc;
    M::signedPowComplement(Q::fromRaw(r), a, xa, xc);
    CHECK(xa == M::signedPow(Q::fromRaw(r), a));
    CHECK(xc == M::signedPow(Q::fromRaw(r), Q(2) - a));
  };
  for (int32_t ar = 1; ar < 2 * kOne; ar += 127) {
    const Q a = Q::fromRaw(ar);
    sweep(-20 * kOne, 20 * kOne, 4099, [&](int32_t r) { check(r, a); });
    sweep(INT32_MIN, INT32_MAX, 16777259, [&](int32_t r) { check(r, a); });
    check(0, a);
    check(INT32_MIN, a);
    check(INT32_MAX, a);
  }
  for (const double a_d : kExponents) {
    sweep(-20 * kOne, 20 * kOne, 7, [&](int32_t r) { check(r, Q::fromDouble(a_d)); });
  }
  for (const Q a : {Q(0), Q(2), Q(-1), Q(3), Q::fromRaw(2 * kOne - 1), Q::fromRaw(1), Q::max(), Q::min()}) {
    sweep(-20 * kOne, 20 * kOne, 997, [&](int32_t r) { check(r, a); });
  }
}

TEST_GROUP(FixedSmallHelpers){};

TEST(FixedSmallHelpers, AbsMinMaxClampAndFiniteness) {
  CHECK(M::abs(Q(-2)) == Q(2));
  CHECK(M::abs(Q::min()) == Q::max());
  CHECK(M::min(Q(1), Q(2)) == Q(1));
  CHECK(M::max(Q(1), Q(2)) == Q(2));
  CHECK(M::clamp(Q(5), Q(-1), Q(1)) == Q(1));
  CHECK(M::clamp(Q(-5), Q(-1), Q(1)) == Q(-1));
  CHECK(M::clamp(Q(0), Q(-1), Q(1)) == Q(0));
  CHECK(M::isFinite(Q::max()));
  CHECK(M::isSaturated(Q::max()));
  CHECK(M::isSaturated(Q(200) * Q(200)));
  CHECK(!M::isSaturated(Q(2)));
  CHECK(M::toDouble(M::fromDouble(0.25)) == 0.25);
}

TEST_GROUP(FixedCoefReciprocal){};

TEST(FixedCoefReciprocal, IsCorrectlyRoundedInQ3_28AndOddInX) {
  // Every representable 1/x below 8 in magnitude: the nearest Q3.28 value (ties away from zero).
  using C = M::Coef;
  constexpr double kCoefLsb = 1.0 / 268435456.0;  // 2^-28
  double worst = 0.0;
  sweep(8193, INT32_MAX, 9973, [&](int32_t r) {
    const double ref = 1.0 / val(r);
    const C got = M::coefReciprocal(Q::fromRaw(r));
    const double e = std::fabs(got.toDouble() - ref) / kCoefLsb;
    if (e > worst) worst = e;
    CHECK(M::coefReciprocal(Q::fromRaw(-r)) == -got);
  });
  CHECK(worst <= 0.5);
  // The inertias of the paper's vehicle, as the decoupling's inverse map uses them.
  CHECK(M::coefReciprocal(Q(215)).raw() == 1248537);  // round(2^28 / 215)
  CHECK(M::coefReciprocal(Q(80)).raw() == 3355443);   // round(2^28 / 80)
  CHECK(M::coefReciprocal(Q(1)).raw() == 268435456);
}

TEST(FixedCoefReciprocal, SaturatesAtAndBelowAnEighthAndReportsIt) {
  using C = M::Coef;
  // 1/x >= 8 does not fit Q3.28: |x| <= 1/8 (raw 8192 in Q16.16) saturates, by sign, and each
  // such call is a contract violation; just above 1/8 neither.
  auv::test::ExpectContractViolations expect;
  CHECK(M::coefReciprocal(Q::fromRaw(8193)) < C::max());
  CHECK(M::coefReciprocal(Q::fromRaw(-8193)) > -C::max());
  UNSIGNED_LONGS_EQUAL(0, expect.count());
  CHECK(M::coefReciprocal(Q::fromRaw(8192)) == C::max());
  CHECK(M::coefReciprocal(Q::fromRaw(-8192)) == -C::max());
  CHECK(M::coefReciprocal(Q::fromRaw(1)) == C::max());
  CHECK(M::coefReciprocal(Q::fromRaw(-1)) == -C::max());
  CHECK(M::coefReciprocal(Q(0)) == C::max());
  UNSIGNED_LONGS_EQUAL(5, expect.count());
}

TEST_GROUP(FixedOtherFormats){};

namespace {
/// Checks Fixed<F> sin, cos, tanh, sqrt, signedPow (|x| <= 100) within 1 LSB and exp within
/// 1 LSB + 2e-9 e^x, on every step-th raw value; returns the max absolute error in LSB.
template <int F>
double maxErrorOtherFormat(int64_t step) {
  using T = Fixed<F>;
  using MT = auv::Math<T>;
  const double lsb = 1.0 / static_cast<double>(int64_t{1} << F);
  const double hi = T::max().toDouble();
  const double lo = T::min().toDouble();
  const T a = T::fromDouble(15.0 / 13.0);
  double worst = 0.0;
  auto err = [&](T got, double ref) {
    ref = ref > hi ? hi : (ref < lo ? lo : ref);
    const double e = std::fabs(got.toDouble() - ref) / lsb;
    if (e > worst) worst = e;
    return e;
  };
  for (int64_t r = INT32_MIN; r <= INT32_MAX; r += step) {
    const T x = T::fromRaw(static_cast<int32_t>(r));
    const double xd = x.toDouble();
    CHECK(err(MT::sin(x), std::sin(xd)) <= 1.0);
    CHECK(err(MT::cos(x), std::cos(xd)) <= 1.0);
    CHECK(err(MT::tanh(x), std::tanh(xd)) <= 1.0);
    if (xd > -20.0 && xd < 30.0) {
      const double ref = std::exp(xd);
      CHECK(err(MT::exp(x), ref) <= 1.0 + 2e-9 * (ref > hi ? hi : ref) / lsb);
    }
    if (xd >= 0.0) CHECK(err(MT::sqrt(x), std::sqrt(xd)) <= 1.0);
    const double p = std::pow(std::fabs(xd), a.toDouble());
    if (std::fabs(xd) < 100.0) CHECK(err(MT::signedPow(x, a), xd < 0.0 ? -p : p) <= 1.0);
  }
  return worst;
}
}  // namespace

TEST(FixedOtherFormats, TheSameAlgorithmsHoldForQ12_20AndQ20_12) {
  const double e20 = maxErrorOtherFormat<20>(4093);
  const double e12 = maxErrorOtherFormat<12>(4093);
  std::printf("\n  [measured] Fixed<20> max %.3f LSB (exp near its top); Fixed<12> max %.3f LSB",
              e20, e12);
}
