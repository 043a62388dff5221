// SPDX-License-Identifier: Apache-2.0
// Debian's libfixmath (Q16.16 fix16_t, liblibfixmath.a) as a second, independent oracle.
// It rounds to nearest with ties away from zero like Fixed<16>, so the saturating arithmetic
// must agree bit for bit; its transcendental functions are less precise than ours, so those
// comparisons carry a bound = libfixmath's own measured error vs double + ours (1 LSB), stated
// per function below, and the test also reports libfixmath's own error against <cmath>.
#include <cmath>
#include <cstdint>

#include "auv/core/fixed_math.hpp"
#include "fixed_test_support.hpp"

#include <fix16.h>

#include <CppUTest/TestHarness.h>

using Q = auv::Q16_16;
using M = auv::Math<Q>;

namespace {
constexpr double kLsb = 1.0 / 65536.0;
constexpr int32_t kOne = 65536;
double val(int32_t r) { return static_cast<double>(r) * kLsb; }
double lsbDiff(int32_t a, int32_t b) {
  return std::fabs(static_cast<double>(a) - static_cast<double>(b));
}

/// Runs fn(raw) over [lo, hi] with a step; collects |ours - fix16| and |fix16 - double|.
struct Compare {
  auv_test::MaxErr ours_vs_lib;
  auv_test::MaxErr lib_vs_double;
  auv_test::MaxErr ours_vs_double;
};
}  // namespace

TEST_GROUP(LibfixmathOracle){};

TEST(LibfixmathOracle, SaturatingAddSubMulAgreeBitForBit) {
  auv_test::RawGen gen(31);
  long mul_checked = 0;
  for (int i = 0; i < 1000000; ++i) {
    const int32_t a = gen.next();
    const int32_t b = gen.next();
    LONGS_EQUAL(fix16_sadd(a, b), (Q::fromRaw(a) + Q::fromRaw(b)).raw());
    LONGS_EQUAL(fix16_ssub(a, b), (Q::fromRaw(a) - Q::fromRaw(b)).raw());
    // fix16_mul marks overflow with 0x80000000, which is also the exact result -32768; the
    // saturating fix16_smul therefore differs from Fixed only where the product is -32768 or
    // where its overflow test (on the unrounded product) disagrees; skip results at the ends.
    const Q p = Q::fromRaw(a) * Q::fromRaw(b);
    if (p.isSaturated()) continue;
    LONGS_EQUAL(fix16_smul(a, b), p.raw());
    ++mul_checked;
  }
  CHECK(mul_checked > 100000);
}

TEST(LibfixmathOracle, DivisionWithinOneLsbOfLibfixmathAndNeverFartherFromExact) {
  // Stated: |ours - fix16_sdiv| <= 1 LSB for nonzero divisors, and where they differ Fixed is the
  // one closer to the exact quotient (fix16_div's last-bit rounding is approximate for large
  // divisors: it rounds some quotients with fraction 0.47..0.5 up).
  // Differences by design: fix16_div(x, 0) returns fix16_minimum for every x (fix16_sdiv then
  // gives max for x >= 0); Fixed gives max/min by the sign of x and 0 for 0/0.
  auv_test::RawGen gen(32);
  long checked = 0;
  long differ = 0;
  for (int i = 0; i < 1000000; ++i) {
    const int32_t a = gen.next();
    const int32_t b = gen.next();
    if (b == 0) continue;
    const Q q = Q::fromRaw(a) / Q::fromRaw(b);
    if (q.isSaturated()) continue;
    const int32_t lib = fix16_sdiv(a, b);
    ++checked;
    if (lib == q.raw()) continue;
    ++differ;
    const long double exact = static_cast<long double>(a) * 65536.0L / b;
    CHECK(std::fabs(static_cast<double>(lib - q.raw())) <= 1.0);
    CHECK(std::fabs(static_cast<long double>(q.raw()) - exact) <=
          std::fabs(static_cast<long double>(lib) - exact));
  }
  std::printf("\n  [measured] div: Fixed differs from fix16_sdiv by 1 LSB in %ld of %ld quotients",
              differ, checked);
  CHECK(checked > 100000);
}

TEST(LibfixmathOracle, SqrtWithinOneLsbOfLibfixmath) {
  Compare c;
  auto check = [&](int32_t r) {
    const int32_t lib = fix16_sqrt(r);
    const int32_t ours = M::sqrt(Q::fromRaw(r)).raw();
    c.ours_vs_lib.add(lsbDiff(ours, lib), val(r));
    c.lib_vs_double.add(std::fabs(val(lib) - std::sqrt(val(r))) / kLsb, val(r));
  };
  for (int64_t r = 0; r <= (1 << 20); ++r) check(static_cast<int32_t>(r));
  for (int64_t r = 1 << 20; r <= INT32_MAX; r += 263) check(static_cast<int32_t>(r));
  c.ours_vs_lib.print("sqrt: |ours - fix16_sqrt|");
  c.lib_vs_double.print("sqrt: |fix16_sqrt - double|");
  CHECK(c.ours_vs_lib.lsb <= 1.0);
}

TEST(LibfixmathOracle, SinCosWithinStatedBoundOfLibfixmath) {
  // Stated: |ours - fix16_sin| <= 530 LSB and |ours - fix16_cos| <= 530 LSB for |x| <= 100,
  // and pointwise |ours - fix16| <= |fix16 - double| + 1 LSB (the triangle inequality with our
  // own bound). The Debian build of fix16_sin is a short polynomial with an error of up to
  // about 520 LSB (8e-3) near +-pi; its reduction modulo 2 fix16_pi (pi rounded to Q16.16)
  // adds about 2.6e-6 rad per turn. It is a coarse oracle for sin/cos: it catches gross errors
  // (a wrong quadrant, a wrong sign), the <cmath> suite the fine ones.
  Compare s;
  Compare c;
  Compare s_turn;
  for (int64_t r = -100 * kOne; r <= 100 * kOne; r += 5) {
    const int32_t x = static_cast<int32_t>(r);
    const int32_t ls = fix16_sin(x);
    const int32_t lc = fix16_cos(x);
    s.ours_vs_lib.add(lsbDiff(M::sin(Q::fromRaw(x)).raw(), ls), val(x));
    c.ours_vs_lib.add(lsbDiff(M::cos(Q::fromRaw(x)).raw(), lc), val(x));
    s.lib_vs_double.add(std::fabs(val(ls) - std::sin(val(x))) / kLsb, val(x));
    c.lib_vs_double.add(std::fabs(val(lc) - std::cos(val(x))) / kLsb, val(x));
    CHECK(lsbDiff(M::sin(Q::fromRaw(x)).raw(), ls) <=
          std::fabs(val(ls) - std::sin(val(x))) / kLsb + 1.0);
    CHECK(lsbDiff(M::cos(Q::fromRaw(x)).raw(), lc) <=
          std::fabs(val(lc) - std::cos(val(x))) / kLsb + 1.0);
    if (std::fabs(val(x)) <= M_PI) {
      s_turn.ours_vs_lib.add(lsbDiff(M::sin(Q::fromRaw(x)).raw(), ls), val(x));
      s_turn.lib_vs_double.add(std::fabs(val(ls) - std::sin(val(x))) / kLsb, val(x));
    }
  }
  s.ours_vs_lib.print("sin: |ours - fix16_sin|, |x| <= 100");
  s.lib_vs_double.print("sin: |fix16_sin - double|, |x| <= 100");
  c.ours_vs_lib.print("cos: |ours - fix16_cos|, |x| <= 100");
  c.lib_vs_double.print("cos: |fix16_cos - double|, |x| <= 100");
  s_turn.ours_vs_lib.print("sin: |ours - fix16_sin|, |x| <= pi");
  s_turn.lib_vs_double.print("sin: |fix16_sin - double|, |x| <= pi");
  CHECK(s.ours_vs_lib.lsb <= 530.0);
  CHECK(c.ours_vs_lib.lsb <= 530.0);
}

TEST(LibfixmathOracle, ExpWithinStatedBoundOfLibfixmath) {
  // Stated: |ours - fix16_exp| <= 2 LSB + 4e-5 e^x on [-10, 10]. fix16_exp's own relative
  // error reaches 2.6e-5 (e.g. 148.41005 for e^5 = 148.41316); ours is 4.6e-10.
  Compare e;
  double rel = 0.0;
  double lib_rel = 0.0;
  for (int64_t r = -10 * kOne; r <= 10 * kOne; r += 3) {
    const int32_t x = static_cast<int32_t>(r);
    const int32_t lib = fix16_exp(x);
    const int32_t ours = M::exp(Q::fromRaw(x)).raw();
    const double ref = std::exp(val(x));
    const double d = lsbDiff(ours, lib);
    e.ours_vs_lib.add(d, val(x));
    e.lib_vs_double.add(std::fabs(val(lib) - ref) / kLsb, val(x));
    rel = std::fmax(rel, (d - 2.0) * kLsb / ref);
    if (ref >= 1.0) lib_rel = std::fmax(lib_rel, std::fabs(val(lib) - ref) / ref);
    CHECK(d <= 2.0 + 4e-5 * ref / kLsb);
  }
  e.ours_vs_lib.print("exp: |ours - fix16_exp|, [-10, 10] (absolute)");
  e.lib_vs_double.print("exp: |fix16_exp - double|, [-10, 10] (absolute)");
  std::printf("\n  [measured] exp: max (|ours - fix16| - 2 LSB) / e^x = %.3g; "
              "fix16_exp relative error vs double for x >= 0: %.3g", rel, lib_rel);
}

TEST(LibfixmathOracle, Log2WithinStatedBoundOfLibfixmath) {
  // Stated: |ours - fix16_log2| <= 3 LSB for x in (0, 32768), except x = 2^-15 (raw 2), for
  // which this build of fix16_log2 returns 0 instead of -15 (a libfixmath defect; checked
  // below so that a change of the oracle is noticed). fix16_log2's own error elsewhere is up to
  // 2.3 LSB.
  Compare l;
  auto check = [&](int32_t r) {
    const int32_t lib = fix16_log2(r);
    l.ours_vs_lib.add(lsbDiff(M::log2(Q::fromRaw(r)).raw(), lib), val(r));
    l.lib_vs_double.add(std::fabs(val(lib) - std::log2(val(r))) / kLsb, val(r));
  };
  CHECK(fix16_log2(2) == 0);
  CHECK(M::log2(Q::fromRaw(2)) == Q(-15));
  check(1);
  for (int64_t r = 3; r <= (1 << 18); ++r) check(static_cast<int32_t>(r));
  for (int64_t r = 1 << 18; r <= INT32_MAX; r += 4099) check(static_cast<int32_t>(r));
  l.ours_vs_lib.print("log2: |ours - fix16_log2|");
  l.lib_vs_double.print("log2: |fix16_log2 - double|");
  CHECK(l.ours_vs_lib.lsb <= 3.0);
}
