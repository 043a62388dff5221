// SPDX-License-Identifier: Apache-2.0
// Heading unwrapping (core/include/auv/core/heading.hpp). Oracle: the true
// continuous heading in double, wrapped by std::remainder to produce the compass samples.
#include <cmath>
#include <cstdint>
#include <vector>

#include "auv/core/fixed_math.hpp"
#include "auv/core/heading.hpp"
#include "scalar_tolerance.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::HeadingUnwrapper;
using auv::test::ScalarInfo;

constexpr double kPi = 3.14159265358979323846;

// The compass: wrapped to (-pi, pi].
double compass(double psi) {
  double w = std::remainder(psi, 2 * kPi);
  if (w <= -kPi) w += 2 * kPi;
  return w;
}

// Feeds compass(true_psi[k]) and checks the output follows true_psi[k] (the first sample's
// branch is chosen near true_psi[0]).
template <class T>
void checkFollows(const std::vector<double>& true_psi, double tol) {
  HeadingUnwrapper<T> u;
  for (std::size_t k = 0; k < true_psi.size(); ++k) {
    const double out = static_cast<double>(
        u.update(static_cast<T>(compass(true_psi[k])), static_cast<T>(true_psi[0])));
    DOUBLES_EQUAL_TEXT(true_psi[k], out, tol, ScalarInfo<T>::kName);
  }
}

template <class T>
void checkCrossingPlusPiUpwards(double tol) {
  // 3.10, 3.13, then past pi: the compass reads -3.1532 + ..., i.e. -3.13 and -3.10 wrapped.
  HeadingUnwrapper<T> u;
  const double seq[] = {3.10, 3.13, -3.13, -3.10, -3.0};
  const double expected[] = {3.10, 3.13, 2 * kPi - 3.13, 2 * kPi - 3.10, 2 * kPi - 3.0};
  for (int k = 0; k < 5; ++k) {
    const double out =
        static_cast<double>(u.update(static_cast<T>(seq[k]), static_cast<T>(3.1)));
    DOUBLES_EQUAL_TEXT(expected[k], out, tol, ScalarInfo<T>::kName);
  }
}

template <class T>
void checkCrossingMinusPiDownwards(double tol) {
  HeadingUnwrapper<T> u;
  const double seq[] = {-3.10, -3.13, 3.13, 3.10, 3.0};
  const double expected[] = {-3.10, -3.13, 3.13 - 2 * kPi, 3.10 - 2 * kPi, 3.0 - 2 * kPi};
  for (int k = 0; k < 5; ++k) {
    const double out =
        static_cast<double>(u.update(static_cast<T>(seq[k]), static_cast<T>(-3.1)));
    DOUBLES_EQUAL_TEXT(expected[k], out, tol, ScalarInfo<T>::kName);
  }
}

std::vector<double> turns(double start, double step, double total) {
  std::vector<double> v;
  const long n = std::lround(std::fabs(total / step));
  for (long k = 0; k <= n; ++k) v.push_back(start + static_cast<double>(k) * step);
  return v;
}

}  // namespace

TEST_GROUP(Heading){};

// Double: each step adds (wrapped difference +- 2 pi), a few ulp of pi each; exact to 1e-12.
TEST(Heading, CrossingPlusPiUpwardsUnwrapsContinuouslyDouble) {
  checkCrossingPlusPiUpwards<double>(1e-12);
}

// Float: 2 pi in float is off by 1.7e-7 and the inputs by 1.2e-7 each: 1e-6.
TEST(Heading, CrossingPlusPiUpwardsUnwrapsContinuouslyFloat) {
  checkCrossingPlusPiUpwards<float>(1e-6);
}

TEST(Heading, CrossingMinusPiDownwardsUnwrapsContinuouslyDouble) {
  checkCrossingMinusPiDownwards<double>(1e-12);
}

TEST(Heading, CrossingMinusPiDownwardsUnwrapsContinuouslyFloat) {
  checkCrossingMinusPiDownwards<float>(1e-6);
}

// Ten full turns at 1 rad per sample (< pi, the unwrapper's assumption), both directions, and
// a slow 0.03 rad/sample turn. Accumulated rounding: ~63 additions of a few ulp of 2 pi:
// double 1e-11; float: the output grows to 63 rad (ulp 3.8e-6) and each step carries ~2 ulp
// of pi (5e-7): 1e-4.
TEST(Heading, TenFullTurnsEachWayAreFollowedWithoutSlipDouble) {
  checkFollows<double>(turns(0.2, 1.0, 20 * kPi), 1e-11);
  checkFollows<double>(turns(-0.2, -1.0, 20 * kPi), 1e-11);
  checkFollows<double>(turns(3.0, 0.03, 4 * kPi), 1e-11);
}

TEST(Heading, TenFullTurnsEachWayAreFollowedWithoutSlipFloat) {
  checkFollows<float>(turns(0.2, 1.0, 20 * kPi), 1e-4);
  checkFollows<float>(turns(-0.2, -1.0, 20 * kPi), 1e-4);
  checkFollows<float>(turns(3.0, 0.03, 4 * kPi), 1e-4);
}

// A start at -179 deg with the reference at +179 deg sees 181 deg (a 2 deg error, not 358).
TEST(Heading, FirstSamplePicksBranchNearestTheReference) {
  const double d = kPi / 180;
  HeadingUnwrapper<double> u;
  DOUBLES_EQUAL(181 * d, u.update(-179 * d, 179 * d), 1e-12);
  u.reset();
  DOUBLES_EQUAL(-181 * d, u.update(179 * d, -179 * d), 1e-12);
  // Every hint from -10 to 10 rad by 0.13 and far away (100 rad into a run): the output is
  // the measurement plus whole turns, within pi of the hint.
  std::vector<double> hints = {100.0, -100.0, 999.0};
  for (double n = -10.0; n <= 10.0; n += 0.13) hints.push_back(n);
  for (double psi : {-3.0, -1.7, -0.5, 0.0, 0.5, 2.2, 3.0}) {
    for (double near : hints) {
      u.reset();
      const double out = u.update(psi, near);
      CHECK(std::fabs(out - near) <= kPi);
      const double turns_k = (out - psi) / (2 * kPi);
      DOUBLES_EQUAL(std::round(turns_k), turns_k, 1e-12);
    }
  }
  // And after the first sample, the hint no longer matters.
  u.reset();
  u.update(0.1, 0.0);
  DOUBLES_EQUAL(0.2, u.update(0.2, 50.0), 1e-12);
}

// The first sample's branch over the whole range the hint is clamped to (+-1000 rad, 159
// turns) and beyond it: within pi of the clamped hint, whole turns from the measurement.
template <class T>
void checkFirstSampleOverTheWholeRange(double tol) {
  using M = auv::Math<T>;
  const double lim = HeadingUnwrapper<T>::kNearLimitRad;
  for (double psi : {-3.1, -1.0, 0.0, 0.7, 3.1}) {
    for (double near = -1010.0; near <= 1010.0; near += 0.37) {
      HeadingUnwrapper<T> u;
      const double out = M::toDouble(u.update(M::fromDouble(psi), M::fromDouble(near)));
      const double hint = near > lim ? lim : (near < -lim ? -lim : near);
      CHECK(std::fabs(out - hint) <= kPi + tol);
      const double turns_k = (out - psi) / (2 * kPi);
      DOUBLES_EQUAL(std::round(turns_k), turns_k, tol);
    }
  }
}

TEST(Heading, FirstSampleOverTheWholeClampRangeDouble) { checkFirstSampleOverTheWholeRange<double>(1e-9); }
TEST(Heading, FirstSampleOverTheWholeClampRangeFloat) { checkFirstSampleOverTheWholeRange<float>(2e-4); }
TEST(Heading, FirstSampleOverTheWholeClampRangeFixed) { checkFirstSampleOverTheWholeRange<auv::Q16_16>(2e-3); }

// In fixed point the constant-time branch search gives, bit for bit, the measurement plus the
// rounded 2 pi added turn by turn until the hint is within pi (the rule it replaced).
TEST(Heading, FirstSampleInFixedPointIsTheTurnByTurnRuleBitForBit) {
  using Q = auv::Q16_16;
  const Q pi = auv::sc<Q>(kPi);
  const Q two_pi = auv::sc<Q>(2 * kPi);
  const Q lim = auv::sc<Q>(HeadingUnwrapper<Q>::kNearLimitRad);
  std::int32_t psi_raw = -205887;  // -pi .. pi and hints over +-1010 rad, dense and at the ties
  for (int i = 0; i < 200000; ++i) {
    psi_raw = static_cast<std::int32_t>((psi_raw * 1103515245LL + 12345) % 205887);
    const Q psi = Q::fromRaw(psi_raw);
    const std::int32_t near_raw = static_cast<std::int32_t>((i * 331LL) % (2 * 66191360LL) - 66191360LL);
    Q near = Q::fromRaw(near_raw);
    if (i % 3 == 0) near = psi + two_pi * Q(i % 300 - 150) + ((i & 1) != 0 ? pi : -pi);  // exact ties
    const Q target = near > lim ? lim : (near < -lim ? -lim : near);
    Q expected = psi;
    while (target - expected > pi) expected = expected + two_pi;
    while (expected - target > pi) expected = expected - two_pi;
    HeadingUnwrapper<Q> u;
    LONGS_EQUAL(expected.raw(), u.update(psi, near).raw());
  }
}

TEST(Heading, FirstSampleBranchChoiceFloat) {
  const float d = static_cast<float>(kPi / 180);
  HeadingUnwrapper<float> u;
  DOUBLES_EQUAL(181 * kPi / 180, static_cast<double>(u.update(-179 * d, 179 * d)), 1e-6);
}
