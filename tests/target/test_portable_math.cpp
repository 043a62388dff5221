// SPDX-License-Identifier: Apache-2.0
// auv/core/portable_math.hpp against the double-precision <cmath> functions of the same float
// argument (the oracle), on dense grids, with the bounds stated in the header. Also the
// properties the controller relies on: signedPow(0, a) == 0 exactly, odd symmetry, constant
// results at the clamps, and no IEEE exception flag (the IEEE754 plugin is on) at the edges.
#include <cmath>
#include <cstdint>
#include <limits>

#include "auv/core/portable_math.hpp"
#include "auv/core/scalar.hpp"

#include <CppUTest/TestHarness.h>

namespace {

namespace P = auv::portable;

struct Worst {
  double err = 0.0;
  double at = 0.0;
};

/// Largest error of f against ref over n + 1 float points evenly spaced in [lo, hi]. rel:
/// relative to |ref| (for |ref| >= 1e-30), else absolute.
template <class F, class R>
Worst scan(double lo, double hi, long n, F f, R ref, bool rel) {
  Worst w;
  for (long i = 0; i <= n; ++i) {
    const float x = static_cast<float>(lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n));
    const double r = ref(static_cast<double>(x));
    double d = std::fabs(static_cast<double>(f(x)) - r);
    if (rel && std::fabs(r) >= 1e-30) d /= std::fabs(r);
    if (d > w.err) {
      w.err = d;
      w.at = x;
    }
  }
  return w;
}

void checkBelow(const Worst& w, double bound) {
  if (!(w.err <= bound)) {
    FAIL(StringFromFormat("error %.3g at x = %.9g exceeds the stated bound %.3g", w.err, w.at, bound)
             .asCharString());
  }
}

double sinD(double x) { return std::sin(x); }
double cosD(double x) { return std::cos(x); }
double expD(double x) { return std::exp(x); }
double exp2D(double x) { return std::exp2(x); }
double tanhD(double x) { return std::tanh(x); }
double log2D(double x) { return std::log2(x); }

}  // namespace

TEST_GROUP(PortableMath){};

TEST(PortableMath, SinAndCosWithinOneUlpOfOneUpToTenThousandRadians) {
  checkBelow(scan(-10.0, 10.0, 1000000, P::sin, sinD, false), 1.5e-7);
  checkBelow(scan(-10.0, 10.0, 1000000, P::cos, cosD, false), 1.5e-7);
  checkBelow(scan(-1e4, 1e4, 1000000, P::sin, sinD, false), 1.5e-7);
  checkBelow(scan(-1e4, 1e4, 1000000, P::cos, cosD, false), 1.5e-7);
}

TEST(PortableMath, SinAndCosDegradeGracefullyToOneHundredThousandRadians) {
  checkBelow(scan(-1e5, 1e5, 1000000, P::sin, sinD, false), 2e-6);
  checkBelow(scan(-1e5, 1e5, 1000000, P::cos, cosD, false), 2e-6);
}

TEST(PortableMath, SinAndCosStayBoundedForHugeArguments) {
  const float xs[] = {1e6f, -3.3e7f, 1e20f, -std::numeric_limits<float>::max(),
                      std::numeric_limits<float>::max()};
  for (float x : xs) {
    CHECK(std::fabs(P::sin(x)) <= 1.0f);
    CHECK(std::fabs(P::cos(x)) <= 1.0f);
  }
}

TEST(PortableMath, SinIsOddAndExactAtZero) {
  for (int i = 1; i < 10000; ++i) {
    const float x = 0.001f * static_cast<float>(i);
    CHECK_EQUAL(-P::sin(x), P::sin(-x));
    CHECK_EQUAL(P::cos(x), P::cos(-x));
  }
  CHECK_EQUAL(0.0f, P::sin(0.0f));
  CHECK_EQUAL(1.0f, P::cos(0.0f));
}

TEST(PortableMath, NonFiniteTrigArgumentGivesNan) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(std::isnan(P::sin(inf)));
  CHECK(std::isnan(P::cos(-inf)));
  CHECK(std::isnan(P::sin(nan)));
}

TEST(PortableMath, ExpWithinTwoUlpOverTheNormalRange) {
  checkBelow(scan(-87.0, 88.0, 1000000, P::exp, expD, true), 2.5e-7);
  checkBelow(scan(-1.0, 1.0, 1000000, P::exp, expD, true), 2.5e-7);
}

TEST(PortableMath, ExpSaturatesWithoutRaisingFlags) {
  CHECK(std::isinf(P::exp(89.0f)));
  CHECK_EQUAL(0.0f, P::exp(-88.0f));
  CHECK_EQUAL(0.0f, P::exp(-1e30f));
  CHECK(std::isnan(P::exp(std::numeric_limits<float>::quiet_NaN())));
  // Largest argument below the overflow threshold is finite.
  CHECK(std::isfinite(P::exp(88.72283f)));
}

TEST(PortableMath, Exp2WithinBound) {
  checkBelow(scan(-125.5, 127.9, 1000000, P::exp2, exp2D, true), 2e-7);
  CHECK_EQUAL(1.0f, P::exp2(0.0f));
  CHECK_EQUAL(1024.0f, P::exp2(10.0f));
  CHECK_EQUAL(0.0f, P::exp2(-126.0f));
  CHECK(std::isinf(P::exp2(128.0f)));
}

TEST(PortableMath, TanhWithinBoundAndExactlyOneAtTheClamp) {
  checkBelow(scan(-20.0, 20.0, 1000000, P::tanh, tanhD, false), 1.5e-7);
  checkBelow(scan(-20.0, 20.0, 1000000, P::tanh, tanhD, true), 2.5e-7);
  checkBelow(scan(-1e-3, 1e-3, 100000, P::tanh, tanhD, true), 2.5e-7);
  CHECK_EQUAL(1.0f, P::tanh(9.0f));
  CHECK_EQUAL(-1.0f, P::tanh(-1e30f));
  CHECK_EQUAL(0.0f, P::tanh(0.0f));
  for (int i = 1; i < 5000; ++i) {
    const float x = 0.002f * static_cast<float>(i);
    CHECK_EQUAL(-P::tanh(x), P::tanh(-x));
  }
}

// Below 2^-5 tanh takes the polynomial's first three coefficients, and below 2^-12 returns x:
// both must be the whole polynomial's bits. Every float of the short range is checked, and
// every 13th below it down to 2^-40 (below 2^-42 the polynomial's x^3 underflows: there, and
// for the subnormals, tanh must return x without raising FE_UNDERFLOW, which the test's IEEE754
// plugin reports). A range end one binade wider, a changed coefficient, or the identity range
// left to the polynomial (through the plugin) fails here.
TEST(PortableMath, TanhIsItsWholePolynomialWhereItShortensIt) {
  auto same = [](float u, float v) { return P::detail::bitsOf(u) == P::detail::bitsOf(v); };
  auto check = [&](std::uint32_t bits) {
    const float x = P::detail::fromBits(bits);
    if (!same(P::tanh(x), P::detail::tanhPoly(x)) || !same(P::tanh(-x), P::detail::tanhPoly(-x))) {
      FAIL(StringFromFormat("x = %.9g: tanh %.9g, polynomial %.9g", static_cast<double>(x),
                            static_cast<double>(P::tanh(x)),
                            static_cast<double>(P::detail::tanhPoly(x))).asCharString());
    }
  };
  const std::uint32_t two_to_minus_40 = 0x2B800000u;
  for (std::uint32_t bits = two_to_minus_40; bits < P::detail::kTanhIdentityEndBits; bits += 13u) check(bits);
  for (std::uint32_t bits = P::detail::kTanhIdentityEndBits; bits < P::detail::kTanhShortEndBits; ++bits) {
    check(bits);
  }
  // Past the short range, up to the polynomial's end, the whole polynomial itself.
  for (std::uint32_t bits = P::detail::kTanhShortEndBits; bits < P::detail::kTanhPolyEndBits; bits += 101u) {
    check(bits);
  }
  for (std::uint32_t bits = 1u; bits < two_to_minus_40; bits = bits * 3u + 1u) {
    const float x = P::detail::fromBits(bits);
    CHECK(same(P::tanh(x), x));
    CHECK(same(P::tanh(-x), -x));
  }
  CHECK(same(P::tanh(-0.0f), -0.0f));
}

TEST(PortableMath, Log2WithinBound) {
  auto bounded = [](double lo, double hi) {
    Worst w;
    for (long i = 0; i <= 400000; ++i) {
      const float x = static_cast<float>(std::pow(10.0, lo + (hi - lo) * static_cast<double>(i) / 400000.0));
      const double r = std::log2(static_cast<double>(x));
      const double d = std::fabs(static_cast<double>(P::log2(x)) - r) / (2e-7 + 1e-7 * std::fabs(r));
      if (d > w.err) {
        w.err = d;
        w.at = x;
      }
    }
    return w;
  };
  checkBelow(bounded(-37.9, 38.0), 1.0);
  // Subnormal arguments, built from their bits (a double -> float conversion would underflow).
  for (std::uint32_t bits = 1; bits < 0x00800000u; bits = bits * 3u + 1u) {
    const float x = P::detail::fromBits(bits);
    const double r = std::log2(static_cast<double>(x));
    CHECK(std::fabs(static_cast<double>(P::log2(x)) - r) <= 2e-7 + 1e-7 * std::fabs(r));
  }
  checkBelow(scan(0.5, 2.0, 1000000, P::log2, log2D, false), 2e-7);
  CHECK_EQUAL(0.0f, P::log2(1.0f));
  CHECK_EQUAL(-149.0f, P::log2(std::numeric_limits<float>::denorm_min()));
  CHECK(std::isinf(P::log2(0.0f)));
  CHECK(std::isnan(P::log2(-1.0f)));
}

TEST(PortableMath, SignedPowWithinBoundForTheNtsmExponents) {
  // Every exponent the paper's gains give (lambda and 2 - lambda), and the ends of (0, 2).
  const double exps[] = {15.0 / 13.0, 13.0 / 11.0, 11.0 / 9.0, 17.0 / 15.0,
                         2.0 - 15.0 / 13.0, 2.0 - 13.0 / 11.0, 2.0 - 11.0 / 9.0, 2.0 - 17.0 / 15.0,
                         0.05, 1.95};
  for (double ad : exps) {
    const float a = static_cast<float>(ad);
    Worst w;
    for (long i = 0; i <= 200000; ++i) {
      const float x = static_cast<float>(std::pow(10.0, -19.0 + 38.0 * static_cast<double>(i) / 200000.0));
      const double r = std::pow(static_cast<double>(x), static_cast<double>(a));
      if (r > 3e38 || r < 2e-38) continue;  // outside the normal float range of the result
      const double lg = std::fabs(static_cast<double>(a) * std::log2(static_cast<double>(x)));
      const double bound = 4e-7 + 1.2e-7 * lg;
      const double pos = std::fabs(static_cast<double>(P::signedPow(x, a)) - r) / r / bound;
      const double neg = std::fabs(static_cast<double>(P::signedPow(-x, a)) + r) / r / bound;
      const double d = pos > neg ? pos : neg;
      if (d > w.err) {
        w.err = d;
        w.at = x;
      }
    }
    checkBelow(w, 1.0);
  }
}

TEST(PortableMath, SignedPowIsExactlyZeroAtZeroAndKeepsTheSign) {
  CHECK_EQUAL(0.0f, P::signedPow(0.0f, 1.2f));
  CHECK_EQUAL(0.0f, P::signedPow(-0.0f, 0.8f));
  CHECK(P::signedPow(-1e-20f, 0.8f) < 0.0f);
  CHECK(P::signedPow(1e-20f, 0.8f) > 0.0f);
  CHECK_EQUAL(1.0f, P::signedPow(1.0f, 1.2f));
  CHECK_EQUAL(-1.0f, P::signedPow(-1.0f, 0.8f));
  CHECK(std::isinf(P::signedPow(-std::numeric_limits<float>::infinity(), 1.2f)));
  CHECK(std::isnan(P::signedPow(std::numeric_limits<float>::quiet_NaN(), 1.2f)));
}

TEST(PortableMath, SinCosIsBitIdenticalToTwoCalls) {
  auto same = [](float u, float v) { return P::detail::bitsOf(u) == P::detail::bitsOf(v); };
  auto check = [&](float x) {
    float s = 0.0f, c = 0.0f;
    P::sinCos(x, s, c);
    CHECK(same(s, P::sin(x)));
    CHECK(same(c, P::cos(x)));
    auv::Math<float>::sinCos(x, s, c);
    CHECK(same(s, auv::Math<float>::sin(x)));
    CHECK(same(c, auv::Math<float>::cos(x)));
  };
  for (long i = -2000000; i <= 2000000; ++i) check(1e-5f * static_cast<float>(i));
  // Down to the smallest normal float (the IEEE754 plugin fails the test on any FE_UNDERFLOW);
  // subnormals built from their bits (a double -> float conversion would underflow).
  for (long i = 0; i <= 200000; ++i) {
    const float x = static_cast<float>(std::pow(10.0, -37.0 + 75.0 * static_cast<double>(i) / 200000.0));
    check(x);
    check(-x);
  }
  for (std::uint32_t bits = 1; bits < 0x00800000u; bits = bits * 3u + 1u) {
    check(P::detail::fromBits(bits));
    check(-P::detail::fromBits(bits));
  }
  check(0.0f);
  check(-0.0f);
  check(std::numeric_limits<float>::max());
  float s = 0.0f, c = 0.0f;
  P::sinCos(std::numeric_limits<float>::infinity(), s, c);
  CHECK(std::isnan(s) && std::isnan(c));
  double ds = 0.0, dc = 0.0;
  auv::Math<double>::sinCos(0.7, ds, dc);
  CHECK_EQUAL(std::sin(0.7), ds);
  CHECK_EQUAL(std::cos(0.7), dc);
}

// Within a quarter of pi/2 the nearest multiple of pi/2 is 0: the reduction must give r = x
// exactly and quadrant 0 (its shortcut there, the rounded k = 0 of the general path), and past
// pi/4 quadrant 1 with r = x - pi/2 (the shortcut must end before pi/4).
TEST(PortableMath, RangeReductionIsTheIdentityWithinAQuarterTurnAndOnlyThere) {
  const std::uint32_t quarter_pi_bits = P::detail::bitsOf(0.785398163397448309616f);
  long checked = 0;
  for (std::uint32_t bits = P::detail::kTinyAngleBits; bits < quarter_pi_bits; bits += 7u) {
    for (const float x : {P::detail::fromBits(bits), -P::detail::fromBits(bits)}) {
      std::uint32_t q = 99u;
      const float r = P::detail::reduceHalfPi(x, q);
      if (P::detail::bitsOf(r) != P::detail::bitsOf(x) || q != 0u) {
        FAIL(StringFromFormat("x = %.9g: r = %.9g, quadrant %u", static_cast<double>(x),
                              static_cast<double>(r), static_cast<unsigned>(q)).asCharString());
      }
      ++checked;
    }
  }
  CHECK(checked > 1000000L);
  for (long i = 1; i <= 100000; ++i) {
    const double xd = 0.785398163397448309616 * (1.0 + 1e-6) + 0.7 * static_cast<double>(i) / 100000.0;
    const auto x = static_cast<float>(xd);
    std::uint32_t q = 99u;
    const float r = P::detail::reduceHalfPi(x, q);
    if (q != 1u || !(std::fabs(static_cast<double>(r) - (static_cast<double>(x) - 1.57079632679489661923)) < 1e-6)) {
      FAIL(StringFromFormat("x = %.9g: r = %.9g, quadrant %u", static_cast<double>(x),
                            static_cast<double>(r), static_cast<unsigned>(q)).asCharString());
    }
  }
}

TEST(PortableMath, SignedPowPairIsBitIdenticalToTwoCalls) {
  const float exps[] = {15.0f / 13.0f, 13.0f / 11.0f, 11.0f / 9.0f, 17.0f / 15.0f, 0.05f, 1.95f};
  auto same = [](float u, float v) { return P::detail::bitsOf(u) == P::detail::bitsOf(v); };
  auto check = [&](float x, float a) {
    const float b = 2.0f - a;
    float xa = 0.0f, xb = 0.0f;
    P::signedPowPair(x, a, b, xa, xb);
    CHECK(same(xa, P::signedPow(x, a)));
    CHECK(same(xb, P::signedPow(x, b)));
    float ma = 0.0f, mb = 0.0f;
    auv::Math<float>::signedPowPair(x, a, b, ma, mb);
    CHECK(same(ma, auv::Math<float>::signedPow(x, a)));
    CHECK(same(mb, auv::Math<float>::signedPow(x, b)));
  };
  for (float a : exps) {
    for (long i = 0; i <= 100000; ++i) {
      const float x = static_cast<float>(std::pow(10.0, -30.0 + 60.0 * static_cast<double>(i) / 100000.0));
      check(x, a);
      check(-x, a);
    }
    check(0.0f, a);
    check(-0.0f, a);
    check(std::numeric_limits<float>::denorm_min(), a);
    check(std::numeric_limits<float>::infinity(), a);
    check(-std::numeric_limits<float>::infinity(), a);
    float xa = 0.0f, xb = 0.0f;
    P::signedPowPair(std::numeric_limits<float>::quiet_NaN(), a, 2.0f - a, xa, xb);
    CHECK(std::isnan(xa) && std::isnan(xb));
  }
  double da = 0.0, db = 0.0;
  auv::Math<double>::signedPowPair(-0.37, 15.0 / 13.0, 2.0 - 15.0 / 13.0, da, db);
  CHECK_EQUAL(auv::Math<double>::signedPow(-0.37, 15.0 / 13.0), da);
  CHECK_EQUAL(auv::Math<double>::signedPow(-0.37, 2.0 - 15.0 / 13.0), db);
}

TEST(PortableMath, SignedPowComplementGivesSignedPowAndTheComplementWithinBound) {
  // xa is signedPow's bits; xc = sgn(x)|x|^(2-a) within 5e-7 + 1.2e-7 max(a, 2-a)|log2|x||,
  // inside the fast range (2^-40 .. 2^40) and beyond it, on both sides of both ends.
  const float exps[] = {15.0f / 13.0f, 13.0f / 11.0f, 11.0f / 9.0f, 17.0f / 15.0f, 0.05f, 1.95f};
  auto same = [](float u, float v) { return P::detail::bitsOf(u) == P::detail::bitsOf(v); };
  for (float a : exps) {
    const double ad = static_cast<double>(a);
    const double amax = ad > 2.0 - ad ? ad : 2.0 - ad;
    Worst w;
    auto check = [&](float x) {
      float xa = 0.0f, xc = 0.0f;
      P::signedPowComplement(x, a, xa, xc);
      CHECK(same(xa, P::signedPow(x, a)));
      float ma = 0.0f, mc = 0.0f;
      auv::Math<float>::signedPowComplement(x, a, ma, mc);
      CHECK(same(ma, xa) && same(mc, xc));
      const double ax = std::fabs(static_cast<double>(x));
      const double r = std::pow(ax, 2.0 - ad);
      if (r > 3e38 || r < 2e-38) return;  // outside the normal float range of the result
      const double bound = 5e-7 + 1.2e-7 * amax * std::fabs(std::log2(ax));
      const double d = std::fabs(std::fabs(static_cast<double>(xc)) - r) / r / bound;
      CHECK((xc < 0.0f) == (x < 0.0f));
      if (d > w.err) {
        w.err = d;
        w.at = x;
      }
    };
    for (long i = 0; i <= 100000; ++i) {
      const float x = static_cast<float>(std::pow(10.0, -30.0 + 60.0 * static_cast<double>(i) / 100000.0));
      check(x);
      check(-x);
    }
    for (float edge : {0x1p-40f, 0x1p40f}) {
      check(edge);
      check(std::nextafter(edge, 0.0f));
      check(-std::nextafter(edge, 1e30f));
    }
    checkBelow(w, 1.0);
    float xa = 1.0f, xc = 1.0f;
    P::signedPowComplement(0.0f, a, xa, xc);
    CHECK(xa == 0.0f && xc == 0.0f);
    P::signedPowComplement(-std::numeric_limits<float>::infinity(), a, xa, xc);
    CHECK(std::isinf(xa) && xa < 0.0f && std::isinf(xc) && xc < 0.0f);
    P::signedPowComplement(std::numeric_limits<float>::quiet_NaN(), a, xa, xc);
    CHECK(std::isnan(xa) && std::isnan(xc));
    P::signedPowComplement(std::numeric_limits<float>::denorm_min(), a, xa, xc);
    CHECK(same(xa, P::signedPow(std::numeric_limits<float>::denorm_min(), a)));
    CHECK(same(xc, P::signedPow(std::numeric_limits<float>::denorm_min(), 2.0f - a)));
  }
  double da = 0.0, dc = 0.0;
  auv::Math<double>::signedPowComplement(-0.37, 1.2, da, dc);
  CHECK_EQUAL(auv::Math<double>::signedPow(-0.37, 1.2), da);
  CHECK_EQUAL(auv::Math<double>::signedPow(-0.37, 2.0 - 1.2), dc);
}

TEST(PortableMath, MathFloatUsesThePortableFunctionsByDefault) {
#if defined(AUV_FLOAT_MATH_LIBM)
  CHECK_EQUAL(std::sin(0.7f), auv::Math<float>::sin(0.7f));
#else
  for (int i = -300; i <= 300; ++i) {
    const float x = 0.01f * static_cast<float>(i);
    CHECK_EQUAL(P::sin(x), auv::Math<float>::sin(x));
    CHECK_EQUAL(P::cos(x), auv::Math<float>::cos(x));
    CHECK_EQUAL(P::tanh(x), auv::Math<float>::tanh(x));
    CHECK_EQUAL(P::exp(x), auv::Math<float>::exp(x));
    CHECK_EQUAL(P::signedPow(x, 1.2f), auv::Math<float>::signedPow(x, 1.2f));
  }
#endif
}
